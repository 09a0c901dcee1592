//! `lyapunov`: the core's [`lyapunov_spectrum`] and [`finite_time_lyapunov`] of one start (the
//! core's `lyapunov` module holds the definitions), the two run side by side with the GIL
//! released. The core runs each to the end in one call, so Ctrl-C is seen only after both
//! (the duration is bounded, as `twolinks lyapunov` bounds it).

use crate::params::{PyParams, parameter_error};
use crate::simulate::solve_error;
use pyo3::prelude::*;
use twolinks_core::integrate::Tolerances;
use twolinks_core::lyapunov::{TangentMethod, finite_time_lyapunov, lyapunov_spectrum};

/// The longest run, s, as `twolinks lyapunov --duration`'s bound: about two minutes at the
/// default settings, and not interruptible.
const MAX_DURATION_SECS: f64 = 1e5;
/// Most RK4 steps one run may take, as `twolinks lyapunov`'s.
const MAX_FIXED_STEPS: f64 = 1e8;

/// λ₁ ≥ … ≥ λ₄ per s and per τ, λ_T per s, τ in s, and the renormalisations made.
type Exponents = ([f64; 4], [f64; 4], f64, f64, u64);

/// The four Lyapunov exponents of `start` (renormalised every `renorm_interval_secs`) and its
/// finite-time exponent λ_T over `duration_secs`, stepped by `method` (`"dop853"` at `rtol`,
/// `atol`, or `"rk4"` at `dt_secs`).
#[pyfunction]
#[pyo3(signature = (params, start, duration_secs, renorm_interval_secs, method, rtol, atol, dt_secs))]
#[allow(clippy::too_many_arguments)] // the CLI's flags, one each
pub fn lyapunov(
    py: Python<'_>,
    params: &Bound<'_, PyParams>,
    start: [f64; 4],
    duration_secs: f64,
    renorm_interval_secs: f64,
    method: &str,
    rtol: f64,
    atol: f64,
    dt_secs: f64,
) -> PyResult<Exponents> {
    let model = params.get().model(py)?;
    let method = match method {
        "dop853" => TangentMethod::Dop853(Tolerances { rtol, atol }),
        "rk4" => TangentMethod::Rk4 { dt_secs },
        other => {
            return Err(parameter_error(
                py,
                "method",
                format!("method must be one of dop853, rk4 (got {other:?})"),
            ));
        }
    };
    if duration_secs > MAX_DURATION_SECS {
        return Err(parameter_error(
            py,
            "duration_secs",
            format!("duration_secs must be at most {MAX_DURATION_SECS} s (got {duration_secs})"),
        ));
    }
    if matches!(method, TangentMethod::Rk4 { .. }) && duration_secs / dt_secs > MAX_FIXED_STEPS {
        return Err(parameter_error(
            py,
            "dt_secs",
            format!(
                "dt_secs {dt_secs:e} s would take more than {MAX_FIXED_STEPS:e} steps over {duration_secs} s"
            ),
        ));
    }
    // Only the spectrum checks the interval: checked here too, or λ_T would run to the end
    // before the spectrum's refusal is seen. Each call checks the rest before its first step.
    if !(renorm_interval_secs.is_finite() && renorm_interval_secs > 0.0) {
        return Err(parameter_error(
            py,
            "renorm_interval_secs",
            format!(
                "renorm_interval_secs must be a finite number > 0 (got {renorm_interval_secs})"
            ),
        ));
    }
    let (spectrum, lambda_t_per_sec) = py.detach(|| {
        rayon::join(
            || lyapunov_spectrum(&model, &start, duration_secs, renorm_interval_secs, method),
            || finite_time_lyapunov(&model, &start, duration_secs, method),
        )
    });
    let spectrum = spectrum.map_err(|e| solve_error(py, 1, 0, &e))?;
    let lambda_t_per_sec = lambda_t_per_sec.map_err(|e| solve_error(py, 1, 0, &e))?;
    Ok((
        spectrum.exponents_per_sec,
        spectrum.exponents_per_time_unit(),
        lambda_t_per_sec,
        spectrum.time_unit_secs,
        spectrum.renormalisations,
    ))
}
