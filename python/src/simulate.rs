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

/// One start's samples: the state's four rows over the times, the energy, the RHS evaluations.
struct Run {
    rows: [Vec<f64>; 4],
    energy_j: Vec<f64>,
    rhs_evaluations: u64,
}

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

fn run(
    model: &Model,
    start: &State,
    times_secs: &[f64],
    settings: MethodSettings,
) -> Result<Run, SolveError> {
    let mut rows: [Vec<f64>; 4] = std::array::from_fn(|_| Vec::with_capacity(times_secs.len()));
    let mut energy_j = Vec::with_capacity(times_secs.len());
    let stats = sample_trajectory_at(model, start, times_secs, settings, |_t, x| {
        for (row, value) in rows.iter_mut().zip(x) {
            row.push(*value);
        }
        energy_j.push(model.energy(x));
    })?;
    Ok(Run {
        rows,
        energy_j,
        rhs_evaluations: stats.rhs_evaluations,
    })
}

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
    // Chunks of a few starts a core, so Ctrl-C lands between them on a long batch.
    let chunk = 4 * rayon::current_num_threads().max(1);
    let mut runs = Vec::with_capacity(starts.len());
    for (first, group) in (0..starts.len()).step_by(chunk).zip(starts.chunks(chunk)) {
        let done: Result<Vec<Run>, (usize, SolveError)> = py.detach(|| {
            group
                .par_iter()
                .enumerate()
                .map(|(k, start)| {
                    run(&model, start, &times_secs, settings).map_err(|e| (first + k, e))
                })
                .collect()
        });
        runs.extend(done.map_err(|(index, error)| solve_error(py, starts.len(), index, &error))?);
        py.check_signals()?;
    }
    let (n, m) = (runs.len(), times_secs.len());
    let mut states = Vec::with_capacity(n * 4 * m);
    let mut energies = Vec::with_capacity(n * m);
    let mut rhs_evaluations = Vec::with_capacity(n);
    for run in runs {
        for row in run.rows {
            states.extend(row);
        }
        energies.extend(run.energy_j);
        rhs_evaluations.push(run.rhs_evaluations);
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
