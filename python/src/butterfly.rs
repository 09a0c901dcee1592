//! `butterfly`: the core's [`Butterfly`] (a twin and K copies ε away in the angle plane,
//! stepped together by RK4 at [`BUTTERFLY_DT_SECS`]), its spread recorded after every step.

use crate::params::{PyParams, parameter_error};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use twolinks_core::ensemble::{BUTTERFLY_DT_SECS, Butterfly, ButterflyError, ButterflySpec};

/// Times, s, and the spread at each, rad.
type Series<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// The longest run, s: its series hold one sample per 1 ms step (10⁷ samples, 160 MB).
const MAX_DURATION_SECS: f64 = 1e4;

/// Steps between two chances for Python to raise a pending `KeyboardInterrupt`.
const STEPS_PER_CHECK: u64 = 1000;

/// The times `t = k·dt`, k = 0…⌈T/dt⌉, s, and the spread at each, rad: the largest wrapped
/// angle distance `√(Δθa² + Δθb²)` of a copy from the twin.
#[pyfunction]
#[pyo3(signature = (params, start, copies, epsilon_rad, duration_secs))]
pub fn butterfly<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    start: [f64; 4],
    copies: usize,
    epsilon_rad: f64,
    duration_secs: f64,
) -> PyResult<Series<'py>> {
    let model = params.get().model(py)?;
    if !(duration_secs.is_finite() && duration_secs > 0.0 && duration_secs <= MAX_DURATION_SECS) {
        return Err(parameter_error(
            py,
            "duration_secs",
            format!(
                "duration_secs must be a finite number > 0 and at most {MAX_DURATION_SECS} (got {duration_secs})"
            ),
        ));
    }
    let spec = ButterflySpec {
        copies,
        epsilon_rad,
    };
    let mut butterfly =
        Butterfly::new(model, start, spec, BUTTERFLY_DT_SECS).map_err(|e| refusal(py, &e))?;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // T/dt, positive, checked
    let steps = (duration_secs / BUTTERFLY_DT_SECS).ceil() as u64;
    let mut times_secs = vec![butterfly.t_secs()];
    let mut spread_rad = vec![butterfly.spread_rad()];
    let mut done = 0;
    while done < steps {
        let chunk = STEPS_PER_CHECK.min(steps - done);
        let (t, spread) = py.detach(|| {
            let (mut t, mut spread) = (Vec::new(), Vec::new());
            for k in done + 1..=done + chunk {
                #[allow(clippy::cast_precision_loss)] // step counts far below 2^52
                let target_secs = k as f64 * BUTTERFLY_DT_SECS;
                // One step: the target is finite, and a whole step away.
                let _ = butterfly.advance_to(target_secs, 1);
                t.push(butterfly.t_secs());
                spread.push(butterfly.spread_rad());
            }
            (t, spread)
        });
        times_secs.extend(t);
        spread_rad.extend(spread);
        done += chunk;
        py.check_signals()?;
    }
    Ok((times_secs.into_pyarray(py), spread_rad.into_pyarray(py)))
}

/// The core's refusal, naming the argument.
fn refusal(py: Python<'_>, error: &ButterflyError) -> PyErr {
    let field = match error {
        ButterflyError::Copies { .. } => "copies",
        ButterflyError::Epsilon(_) => "epsilon_rad",
        ButterflyError::TargetTime(_) => "duration_secs",
        ButterflyError::Ensemble(_) => "theta0",
    };
    parameter_error(py, field, error.to_string())
}
