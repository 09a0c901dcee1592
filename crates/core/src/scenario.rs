//! The seed notebook's runs, as its figures draw them: the icon's run is `solve_ivp` RK45 at
//! `rtol = 1e-9` with no `t_eval`, so its samples are the solver's own steps.

use crate::Decimal;
use crate::error::StateError;
use crate::integrate::{Adaptive, Dopri5, IntegrationError, Tolerances};
use crate::params::validate_state;
use crate::{Model, State};
use glam::DVec2;
use thiserror::Error;

/// The seed's `solve_ivp(ode, [0, 1.75], q0 + u0, rtol=1e-9)`, atol at scipy's default.
pub const SEED_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-9,
    atol: 1e-6,
};

/// The link ends at one step of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndsSample {
    /// Simulated time, s.
    pub t_secs: f64,
    /// a′, the inner link's end, m.
    pub a_end_m: DVec2,
    /// b′, the outer link's end, m.
    pub b_end_m: DVec2,
}

/// A seed run that could not be made.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum SeedRunError {
    /// The run's length is not a finite number > 0.
    #[error("duration_secs must be a finite number > 0 (got {})", Decimal(*.0))]
    Duration(f64),
    /// The initial state.
    #[error(transparent)]
    State(#[from] StateError),
    /// The solver gave up.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// The link ends at every accepted step of the seed's run from `state` over `duration_secs`
/// (the initial state included): `solve_ivp` RK45 with no `t_eval`, so markers drawn from it
/// sit at the solver's steps, as in the seed's scatter plots. Our dopri5 is a port of scipy's
/// driver and takes the same steps.
pub fn seed_run(
    model: &Model,
    state: State,
    duration_secs: f64,
) -> Result<Vec<EndsSample>, SeedRunError> {
    // A NaN end would never be reached.
    if !(duration_secs.is_finite() && duration_secs > 0.0) {
        return Err(SeedRunError::Duration(duration_secs));
    }
    validate_state(&state)?;
    let sample = |t_secs: f64, x: &State| {
        let (a_end_m, b_end_m) = model.ends(x);
        EndsSample {
            t_secs,
            a_end_m,
            b_end_m,
        }
    };
    let mut solver = Adaptive::<Dopri5, _>::new(model, 0.0, state, duration_secs, SEED_TOLERANCES);
    let mut samples = vec![sample(0.0, &state)];
    while !solver.finished() {
        solver.step()?;
        samples.push(sample(solver.t(), solver.y()));
    }
    Ok(samples)
}
