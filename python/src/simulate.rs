//! `simulate`: the core's [`sample_trajectory_at`] from each start, at the given times, the
//! starts in parallel (rayon) with the GIL released.

use crate::params::{PyParams, from_param_error, integration_error, parameter_error};
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use rayon::prelude::*;
use twolinks_core::integrate::{
    FixedMethod, Method, MethodSettings, SolveError, Tolerances, sample_trajectory_at,
};
use twolinks_core::{Model, State};

/// The integrator named `method` with its settings (tolerances for the adaptive ones, the
/// step for the fixed ones).
fn settings(
    py: Python<'_>,
    method: &str,
    rtol: f64,
    atol: f64,
    dt_secs: f64,
) -> PyResult<MethodSettings> {
    let Some(method) = Method::from_name(method) else {
        let known: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        return Err(parameter_error(
            py,
            "method",
            format!(
                "method must be one of {} (got {method:?})",
                known.join(", ")
            ),
        ));
    };
    let tolerances = Tolerances { rtol, atol };
    let settings = match method {
        Method::Dop853 => MethodSettings::Dop853(tolerances),
        Method::Dopri5 => MethodSettings::Dopri5(tolerances),
        Method::Rk4 => MethodSettings::Fixed {
            method: FixedMethod::Rk4,
            dt_secs,
        },
        Method::Gl4 => MethodSettings::Fixed {
            method: FixedMethod::Gl4,
            dt_secs,
        },
    };
    settings.validate().map_err(|e| from_param_error(py, &e))?;
    Ok(settings)
}

/// One start's samples into `states` (its four rows of `m` times, one after another) and
/// `energies_j` (`m`); returns the right-hand-side evaluations.
fn run_into(
    model: &Model,
    start: &State,
    times_secs: &[f64],
    settings: MethodSettings,
    states: &mut [f64],
    energies_j: &mut [f64],
) -> Result<u64, SolveError> {
    let m = times_secs.len();
    let mut sample = 0;
    let stats = sample_trajectory_at(model, start, times_secs, settings, |_t, x| {
        for (row, value) in x.iter().enumerate() {
            states[row * m + sample] = *value;
        }
        energies_j[sample] = model.energy(x);
        sample += 1;
    })?;
    Ok(stats.rhs_evaluations)
}

/// How long one batch chunk should take, s: the GIL is taken between chunks to let Python
/// raise a pending `KeyboardInterrupt`, and a chunk's last start leaves the other cores idle.
const CHUNK_SECS: f64 = 0.05;

/// The states `(n, 4, m)` at the `m` times from each of the `n` starts `(θa, θb, ωa, ωb)`,
/// their energies `(n, m)`, J, and each run's right-hand-side evaluations `(n,)`.
#[pyfunction]
#[pyo3(signature = (params, starts, t_eval, method, rtol, atol, dt_secs))]
#[allow(clippy::too_many_arguments, clippy::type_complexity)] // scipy's arguments, one each
pub fn simulate<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    starts: PyReadonlyArray2<'py, f64>,
    t_eval: PyReadonlyArray1<'py, f64>,
    method: &str,
    rtol: f64,
    atol: f64,
    dt_secs: f64,
) -> PyResult<(
    Bound<'py, PyArray3<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<u64>>,
)> {
    let model = params.get().model(py)?;
    let settings = settings(py, method, rtol, atol, dt_secs)?;
    let shape = starts.as_array().shape().to_vec();
    if shape[1] != 4 {
        return Err(parameter_error(
            py,
            "theta0",
            format!("starts must have shape (n, 4) (got {shape:?})"),
        ));
    }
    let starts: Vec<State> = starts
        .as_array()
        .rows()
        .into_iter()
        .map(|row| [row[0], row[1], row[2], row[3]])
        .collect();
    let times_secs: Vec<f64> = t_eval.as_array().to_vec();
    let (n, m) = (starts.len(), times_secs.len());
    if m == 0 {
        return Err(parameter_error(
            py,
            "t_eval",
            "t_eval must be a non-empty 1-D sequence of times (got none)",
        ));
    }
    let mut states = vec![0.0; n * 4 * m];
    let mut energies = vec![0.0; n * m];
    let mut rhs_evaluations = vec![0_u64; n];
    if n == 1 {
        // One start: on this thread, no hand-over to the pool and back.
        rhs_evaluations[0] = py
            .detach(|| {
                run_into(
                    &model,
                    &starts[0],
                    &times_secs,
                    settings,
                    &mut states,
                    &mut energies,
                )
            })
            .map_err(|error| solve_error(py, n, 0, &error))?;
    } else if n > 1 {
        // Chunks sized to last about CHUNK_SECS by the last one's pace, a few starts a core
        // to begin with.
        let threads = rayon::current_num_threads().max(1);
        let mut chunk = threads;
        let mut first = 0;
        while first < n {
            let last = (first + chunk).min(n);
            let began = std::time::Instant::now();
            let done: Result<(), (usize, SolveError)> = py.detach(|| {
                states[first * 4 * m..last * 4 * m]
                    .par_chunks_mut(4 * m)
                    .zip(energies[first * m..last * m].par_chunks_mut(m))
                    .zip(&mut rhs_evaluations[first..last])
                    .zip(&starts[first..last])
                    .enumerate()
                    .try_for_each(|(k, (((states, energies), evaluations), start))| {
                        *evaluations =
                            run_into(&model, start, &times_secs, settings, states, energies)
                                .map_err(|e| (first + k, e))?;
                        Ok(())
                    })
            });
            done.map_err(|(index, error)| solve_error(py, n, index, &error))?;
            py.check_signals()?;
            #[allow(clippy::cast_precision_loss)] // a chunk's starts, far below 2^52
            let secs_per_start = began.elapsed().as_secs_f64() / (last - first) as f64;
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped below
            let paced = (CHUNK_SECS * threads as f64 / secs_per_start.max(1e-9)) as usize;
            chunk = paced.clamp(threads, 1 << 16);
            first = last;
        }
    }
    let states = Array3::from_shape_vec((n, 4, m), states).map_err(shape_bug)?;
    let energies = Array2::from_shape_vec((n, m), energies).map_err(shape_bug)?;
    Ok((
        states.into_pyarray(py),
        energies.into_pyarray(py),
        rhs_evaluations.into_pyarray(py),
    ))
}

/// A failed run, naming the argument and, in a batch, the start (`theta0[3]: theta_b …`).
pub fn solve_error(py: Python<'_>, count: usize, index: usize, error: &SolveError) -> PyErr {
    let at = |argument: &str| {
        if count > 1 {
            format!("{argument}[{index}]")
        } else {
            argument.to_owned()
        }
    };
    match error {
        SolveError::Setting(error) => from_param_error(py, error),
        SolveError::State(error) => {
            let argument = if error.field.starts_with("theta") {
                "theta0"
            } else {
                "omega0"
            };
            parameter_error(py, argument, format!("{}: {error}", at(argument)))
        }
        SolveError::Integration(error) => {
            integration_error(py, format!("{}: {error}", at("start")))
        }
    }
}

/// The arrays are built with the lengths their shapes say; a mismatch is a bug here.
fn shape_bug(error: numpy::ndarray::ShapeError) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(format!("twolinks internal error: {error}"))
}
