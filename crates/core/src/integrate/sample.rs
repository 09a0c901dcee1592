//! A trajectory sampled at evenly spaced times, by any of the integrators: what
//! `twolinks simulate` prints and what the reference tests compare.

use super::adaptive::{Adaptive, IntegrationError, StepStats, Tolerances};
use super::{Dop853, Dopri5, FixedMethod};
use crate::State;
use crate::error::{ParamError, ParamRule, StateError};
use crate::model::Model;
use crate::params::validate_state;
use thiserror::Error;

/// An integrator, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Fixed-step classic Runge–Kutta.
    Rk4,
    /// Fixed-step 2-stage Gauss–Legendre (symplectic).
    Gl4,
    /// Adaptive Dormand–Prince 5(4), scipy's RK45.
    Dopri5,
    /// Adaptive DOP853 with dense output.
    Dop853,
}

impl Method {
    /// Every method, in the order the CLI lists them.
    pub const ALL: [Self; 4] = [Self::Dop853, Self::Dopri5, Self::Rk4, Self::Gl4];

    /// The CLI's spelling.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rk4 => "rk4",
            Self::Gl4 => "gl4",
            Self::Dopri5 => "dopri5",
            Self::Dop853 => "dop853",
        }
    }

    /// Parses the CLI's spelling.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|method| method.name() == name)
    }

    /// Whether it takes a fixed step (`--dt`) rather than tolerances (`--rtol`, `--atol`).
    pub fn is_fixed_step(self) -> bool {
        matches!(self, Self::Rk4 | Self::Gl4)
    }
}

/// An integrator with its settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MethodSettings {
    /// A fixed-step method; each sample interval is split into equal steps of at most `dt_secs`.
    Fixed {
        /// Which one.
        method: FixedMethod,
        /// Largest step, s.
        dt_secs: f64,
    },
    /// Dormand–Prince 5(4).
    Dopri5(Tolerances),
    /// DOP853.
    Dop853(Tolerances),
}

/// Why a trajectory (or its Lyapunov exponents, [`crate::lyapunov`]) could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum SolveError {
    /// A setting (`duration`, `samples`, `dt`, `rtol`, `atol`, `renorm_interval`) broke its rule.
    #[error(transparent)]
    Setting(#[from] ParamError),
    /// The initial state is not finite.
    #[error(transparent)]
    State(#[from] StateError),
    /// The integrator failed part-way.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// Checks `value` is finite and > 0, naming `field` if not.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<(), ParamError> {
    if !value.is_finite() {
        Err(ParamError {
            field,
            rule: ParamRule::NotFinite(value),
        })
    } else if value <= 0.0 {
        Err(ParamError {
            field,
            rule: ParamRule::NotPositive(value),
        })
    } else {
        Ok(())
    }
}

impl MethodSettings {
    /// Checks `dt` or `rtol`/`atol` are finite and > 0.
    pub fn validate(&self) -> Result<(), ParamError> {
        match *self {
            Self::Fixed { dt_secs, .. } => positive("dt", dt_secs),
            Self::Dopri5(tolerances) | Self::Dop853(tolerances) => {
                positive("rtol", tolerances.rtol)?;
                positive("atol", tolerances.atol)
            }
        }
    }
}

/// Integrates from `x0` over `[0, duration_secs]` and calls `emit(t, x)` at `samples` evenly
/// spaced times, both ends included. Adaptive methods reach the sample times by dense output,
/// fixed-step methods by splitting each interval into equal steps no longer than `dt`.
pub fn sample_trajectory(
    model: &Model,
    x0: &State,
    duration_secs: f64,
    samples: usize,
    settings: MethodSettings,
    emit: impl FnMut(f64, &State),
) -> Result<StepStats, SolveError> {
    positive("duration", duration_secs)?;
    if samples < 2 {
        let rule = ParamRule::BelowMinimum {
            minimum: 2,
            got: samples,
        };
        return Err(ParamError {
            field: "samples",
            rule,
        }
        .into());
    }
    #[allow(clippy::cast_precision_loss)] // sample counts stay far below 2^52
    let sample_time = |i: usize| {
        if i == samples - 1 {
            duration_secs
        } else {
            duration_secs * i as f64 / (samples - 1) as f64
        }
    };
    sample_at(model, x0, samples, sample_time, settings, emit)
}

/// Integrates from `x0` at t = 0 and calls `emit(t, x)` at each of `times_secs` (scipy's
/// `t_eval`): finite, ≥ 0, in increasing order (repeats allowed), the last > 0. Each sample is
/// reached as in [`sample_trajectory`], which is this with evenly spaced times.
pub fn sample_trajectory_at(
    model: &Model,
    x0: &State,
    times_secs: &[f64],
    settings: MethodSettings,
    emit: impl FnMut(f64, &State),
) -> Result<StepStats, SolveError> {
    let field = "times";
    for &t in times_secs {
        if !t.is_finite() {
            let rule = ParamRule::NotFinite(t);
            return Err(ParamError { field, rule }.into());
        }
        if t < 0.0 {
            let rule = ParamRule::Negative(t);
            return Err(ParamError { field, rule }.into());
        }
    }
    if times_secs.windows(2).any(|pair| pair[1] < pair[0]) {
        let rule = ParamRule::NotIncreasing;
        return Err(ParamError { field, rule }.into());
    }
    positive(field, times_secs.last().copied().unwrap_or(0.0))?;
    sample_at(
        model,
        x0,
        times_secs.len(),
        |i| times_secs[i],
        settings,
        emit,
    )
}

/// The samples at `sample_time(0..samples)`: non-decreasing, from ≥ 0 to a last time > 0.
fn sample_at(
    model: &Model,
    x0: &State,
    samples: usize,
    sample_time: impl Fn(usize) -> f64,
    settings: MethodSettings,
    mut emit: impl FnMut(f64, &State),
) -> Result<StepStats, SolveError> {
    settings.validate()?;
    validate_state(x0)?;
    // The samples at t = 0 are the start itself.
    let mut first = 0;
    while first < samples && sample_time(first) == 0.0 {
        emit(0.0, x0);
        first += 1;
    }
    let duration_secs = sample_time(samples - 1);
    match settings {
        MethodSettings::Fixed { method, dt_secs } => {
            let mut x = *x0;
            let mut stats = StepStats::default();
            let mut t_from = 0.0;
            for i in first..samples {
                let t_to = sample_time(i);
                if t_to > t_from {
                    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                    // ≥ 1, bounded by duration/dt
                    let steps = ((t_to - t_from) / dt_secs).ceil().max(1.0) as u64;
                    #[allow(clippy::cast_precision_loss)]
                    let h = (t_to - t_from) / steps as f64;
                    for _ in 0..steps {
                        stats.rhs_evaluations += u64::from(method.step(model, &mut x, h));
                    }
                    if !x.iter().all(|v| v.is_finite()) {
                        return Err(IntegrationError::NonFinite { t_secs: t_from }.into());
                    }
                    stats.accepted += steps;
                }
                emit(t_to, &x);
                t_from = t_to;
            }
            Ok(stats)
        }
        MethodSettings::Dopri5(tolerances) => {
            let solver = Adaptive::<Dopri5, _>::new(model, 0.0, *x0, duration_secs, tolerances);
            run_adaptive(solver, first, samples, sample_time, emit)
        }
        MethodSettings::Dop853(tolerances) => {
            let solver = Adaptive::<Dop853, _>::new(model, 0.0, *x0, duration_secs, tolerances);
            run_adaptive(solver, first, samples, sample_time, emit)
        }
    }
}

fn run_adaptive<P: super::AdaptivePair, F: super::Rhs>(
    mut solver: Adaptive<P, F>,
    first: usize,
    samples: usize,
    sample_time: impl Fn(usize) -> f64,
    mut emit: impl FnMut(f64, &State),
) -> Result<StepStats, SolveError> {
    let mut next = first;
    while next < samples {
        solver.step()?;
        while next < samples
            && (sample_time(next) <= solver.t() || next == samples - 1 && solver.finished())
        {
            let t = sample_time(next);
            let x = solver.dense_at(t);
            emit(t, &x);
            next += 1;
        }
    }
    Ok(solver.stats())
}
