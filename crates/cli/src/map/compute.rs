//! The map's pixels by RK4 at 1 ms in f64: each row of a tile is one [`Ensemble`] (with a
//! tangent per pixel for a Lyapunov map), a band of rows runs in parallel on every core, and the bands go to the output one after another, in
//! the order it needs (a PNG from the top), so memory holds a band, never the map.

use super::run::{MapRun, Quantity};
use super::{Cell, MapRow, RowOrder};
use crate::CliError;
use indicatif::ProgressBar;
use rayon::prelude::*;
use std::io::IsTerminal;
use std::ops::Range;
use twolinks_colour::FlipState;
use twolinks_core::ensemble::{Ensemble, MapGrid, MapWindow, can_flip, down_rad};
use twolinks_core::{Model, State};

/// The map's time step, s.
pub const DT_SECS: f64 = 1e-3;

/// The steps of [`DT_SECS`] that cover `duration_secs`.
pub fn step_count(duration_secs: f64) -> u64 {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // T/dt, positive, checked
    let steps = (duration_secs / DT_SECS).ceil() as u64;
    steps
}

/// The grid of a run: both start angles from the down of its gravity.
pub fn grid(run: &MapRun) -> Result<MapGrid, CliError> {
    MapGrid::new(
        run.size,
        MapWindow::FULL,
        down_rad(run.params.gravity()),
        1..=run.size.max(1),
    )
    .map_err(|e| CliError::new("--size", e))
}

/// Computes columns × rows of `run`'s map and hands the rows to `sink` in `order`.
pub fn compute(
    run: &MapRun,
    columns: Range<usize>,
    rows: Range<usize>,
    order: RowOrder,
    sink: &mut dyn FnMut(MapRow) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let model = run.model().map_err(|e| CliError::new("--params", e))?;
    let grid = grid(run)?;
    let progress = std::io::stderr()
        .is_terminal()
        .then(|| ProgressBar::new(rows.len() as u64));
    let steps = step_count(run.duration_secs);
    let mut ordered: Vec<usize> = rows.collect();
    if order == RowOrder::TopFirst {
        ordered.reverse();
    }
    // Enough rows per band that every core stays busy however the rows' costs differ.
    let band_rows = 8 * rayon::current_num_threads().max(1);
    for band in ordered.chunks(band_rows) {
        let computed: Vec<MapRow> = band
            .par_iter()
            .map(|&j| {
                let starts: Vec<State> = columns.clone().map(|i| grid.start(i, j)).collect();
                let pixels = match run.quantity {
                    Quantity::Flip => flip_states(
                        &model,
                        &starts,
                        steps,
                        run.duration_secs,
                        Ensemble::step_widest,
                    )
                    .into_iter()
                    .map(|flip| (flip, None))
                    .collect(),
                    Quantity::Lyapunov => lyapunov_states(
                        &model,
                        &starts,
                        steps,
                        run.duration_secs,
                        Ensemble::step_widest,
                    ),
                };
                if let Some(bar) = &progress {
                    bar.inc(1);
                }
                MapRow {
                    j,
                    theta_b0: grid.theta_b0(j),
                    cells: columns
                        .clone()
                        .zip(pixels)
                        .map(|(i, (flip, lyapunov_per_sec))| Cell {
                            i,
                            theta_a0: grid.theta_a0(i),
                            flip,
                            lyapunov_per_sec,
                        })
                        .collect(),
                }
            })
            .collect();
        for row in computed {
            sink(row)?;
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    Ok(())
}

/// What `starts` know of their first flip within `duration_secs`, by `steps` RK4 steps of 1 ms,
/// each taken by `step` (the map takes [`Ensemble::step_widest`]; the bench races it against
/// the baseline): the energy bound's pendulums are [`FlipState::Never`] and are not integrated.
pub fn flip_states(
    model: &Model,
    starts: &[State],
    steps: u64,
    duration_secs: f64,
    step: fn(&mut Ensemble),
) -> Vec<FlipState> {
    let Ok(mut ensemble) = Ensemble::new(*model, starts, DT_SECS) else {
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
/// Lyapunov exponent λ_T, s⁻¹, over the `steps` RK4 steps of 1 ms that cover it, each taken by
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
    let Ok(mut ensemble) = Ensemble::with_tangents(*model, starts, DT_SECS) else {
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
