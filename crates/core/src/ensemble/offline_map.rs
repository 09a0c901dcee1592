//! The offline map's pixels (`twolinks map` and the Python package's `flip_map`): each start
//! at rest stepped by RK4 at [`offline_map_dt_secs`] in f64 until its first flip, the starts
//! the energy bound rules out never integrated; or, for a Lyapunov map, every start stepped to
//! T with a tangent beside it. One definition, so both give the same numbers.

use super::{Ensemble, can_flip, map_step_secs};
use crate::{Model, State};
use twolinks_colour::FlipState;

/// The offline map's longest time step, s (the page's is [`super::MAP_DT_SECS`]).
pub const OFFLINE_MAP_DT_SECS: f64 = 1e-3;

/// The offline map's step for `model`, s: [`OFFLINE_MAP_DT_SECS`], or a whole fraction of it
/// for links faster than the seed's ([`map_step_secs`]).
pub fn offline_map_dt_secs(model: &Model) -> f64 {
    map_step_secs(model, OFFLINE_MAP_DT_SECS)
}

/// The steps of [`offline_map_dt_secs`] that cover `duration_secs` (finite and > 0).
pub fn offline_map_steps(model: &Model, duration_secs: f64) -> u64 {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // T/dt, positive, checked
    let steps = (duration_secs / offline_map_dt_secs(model)).ceil() as u64;
    steps
}

/// What `starts` know of their first flip within `duration_secs`, by `steps` RK4 steps of
/// [`offline_map_dt_secs`], each taken by `step` (the map takes [`Ensemble::step_widest`]; the
/// CLI's bench races it against the baseline): the energy bound's pendulums are
/// [`FlipState::Never`] and are not integrated.
pub fn flip_states(
    model: &Model,
    starts: &[State],
    steps: u64,
    duration_secs: f64,
    step: fn(&mut Ensemble),
) -> Vec<FlipState> {
    let Ok(mut ensemble) = Ensemble::new(*model, starts, offline_map_dt_secs(model)) else {
        // The grid's starts are finite by construction.
        return vec![FlipState::NotYet; starts.len()];
    };
    ensemble.retire_unreachable();
    let mut reachable = vec![false; starts.len()];
    for &i in ensemble.live() {
        reachable[i] = true;
    }
    for _ in 0..steps {
        if ensemble.live().is_empty() {
            break;
        }
        step(&mut ensemble);
        ensemble.retire_flipped();
    }
    ensemble
        .flips()
        .iter()
        .zip(reachable)
        .map(|(flip, reachable)| match flip {
            Some(f) if f.time_secs <= duration_secs => FlipState::At(f.time_secs),
            _ if reachable => FlipState::NotYet,
            _ => FlipState::Never,
        })
        .collect()
}

/// What `starts` know of their first flip within `duration_secs` and their finite-time
/// Lyapunov exponent λ_T, s⁻¹, over the `steps` RK4 steps of [`offline_map_dt_secs`] that cover it, each taken by
/// `step` with a tangent vector beside every state: no pendulum is retired, the energy
/// bound's included (their λ_T is the regular end of the map), and those are
/// [`FlipState::Never`] as in [`flip_states`].
pub fn lyapunov_states(
    model: &Model,
    starts: &[State],
    steps: u64,
    duration_secs: f64,
    step: fn(&mut Ensemble),
) -> Vec<(FlipState, Option<f64>)> {
    let Ok(mut ensemble) = Ensemble::with_tangents(*model, starts, offline_map_dt_secs(model))
    else {
        // The grid's starts are finite by construction.
        return vec![(FlipState::NotYet, None); starts.len()];
    };
    for _ in 0..steps {
        step(&mut ensemble);
    }
    ensemble
        .flips()
        .iter()
        .zip(starts)
        .enumerate()
        .map(|(index, (flip, start))| {
            let flip = match flip {
                Some(f) if f.time_secs <= duration_secs => FlipState::At(f.time_secs),
                _ if can_flip(model, start) => FlipState::NotYet,
                _ => FlipState::Never,
            };
            (flip, ensemble.finite_time_lyapunov_per_sec(index))
        })
        .collect()
}
