//! `flip_map`: `twolinks map`'s pixels (the core's [`flip_states`], one row of starts at a
//! time), computed in bands of rows on every core with the GIL released; between bands it
//! reports progress and lets Python raise a pending `KeyboardInterrupt`.

use crate::params::{PyParams, parameter_error};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use rayon::prelude::*;
use twolinks_colour::FlipState;
use twolinks_core::State;
use twolinks_core::ensemble::{
    Ensemble, MapGrid, MapWindow, down_rad, flip_states, offline_map_steps,
};

/// The largest map side one call computes: `twolinks map`'s largest untiled job.
pub const MAP_SIZE_MAX: usize = 4096;

/// Pixels per band, above the one row a core: the bands are where `KeyboardInterrupt` lands.
const BAND_PIXELS: usize = 16_384;

/// A pixel's flip time as a float: the time, s; NaN for "not yet within the duration";
/// +∞ for "never" (the energy bound proves no link can reach its top).
fn flip_time_secs(flip: FlipState) -> f64 {
    match flip {
        FlipState::At(t) => t,
        FlipState::NotYet => f64::NAN,
        FlipState::Never => f64::INFINITY,
    }
}

/// The flip times `(size, size)`, indexed `[j, i]` (row j: θb₀, column i: θa₀), s; the
/// columns' θa₀ and the rows' θb₀ (the seed's absolute angles, rad); and down, rad.
/// `window_rad` is `((φa_min, φa_max), (φb_min, φb_max))` from down (default: ±π both);
/// `gravity` replaces the params' `(g_x, g_y)`; `progress(rows)` is called after each band.
#[pyfunction]
#[pyo3(signature = (params, size, duration_secs, window_rad=None, gravity=None, progress=None))]
#[allow(clippy::type_complexity)] // the three arrays and down, as one tuple for Python
pub fn flip_map<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyParams>,
    size: usize,
    duration_secs: f64,
    window_rad: Option<((f64, f64), (f64, f64))>,
    gravity: Option<(f64, f64)>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<(
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    f64,
)> {
    let mut chosen = *params.get();
    if let Some((g_x, g_y)) = gravity {
        chosen.params.g_x = g_x;
        chosen.params.g_y = g_y;
    }
    let model = chosen.model(py)?;
    if !(duration_secs.is_finite() && duration_secs > 0.0) {
        return Err(parameter_error(
            py,
            "duration_secs",
            format!("duration_secs must be a finite number > 0 (got {duration_secs})"),
        ));
    }
    let window = window_rad.map_or(MapWindow::FULL, |(a, b)| MapWindow {
        phi_a_rad: [a.0, a.1],
        phi_b_rad: [b.0, b.1],
    });
    let down = down_rad(model.params().gravity());
    let grid = MapGrid::new(size, window, down, 1..=MAP_SIZE_MAX).map_err(|error| {
        let field = if !(1..=MAP_SIZE_MAX).contains(&size) {
            "size"
        } else {
            "window_deg"
        };
        parameter_error(py, field, error.to_string())
    })?;
    let steps = offline_map_steps(&model, duration_secs);
    let mut flip_times = Array2::from_elem((size, size), f64::NAN);
    // As `twolinks map`, enough rows per band that every core stays busy, but a band of at most
    // BAND_PIXELS (a second or so at T = 10 s on two cores), so Ctrl-C lands soon on big maps.
    let threads = rayon::current_num_threads().max(1);
    let band_rows = (8 * threads).min(BAND_PIXELS / size).max(threads);
    let rows: Vec<usize> = (0..size).collect();
    for band in rows.chunks(band_rows) {
        let computed: Vec<Vec<FlipState>> = py.detach(|| {
            band.par_iter()
                .map(|&j| {
                    let starts: Vec<State> = (0..size).map(|i| grid.start(i, j)).collect();
                    flip_states(&model, &starts, steps, duration_secs, Ensemble::step_widest)
                })
                .collect()
        });
        for (&j, row) in band.iter().zip(computed) {
            for (i, flip) in row.into_iter().enumerate() {
                flip_times[[j, i]] = flip_time_secs(flip);
            }
        }
        if let Some(progress) = &progress {
            progress.call1((band.len(),))?;
        }
        py.check_signals()?;
    }
    let theta_a0: Vec<f64> = (0..size).map(|i| grid.theta_a0(i)).collect();
    let theta_b0: Vec<f64> = (0..size).map(|j| grid.theta_b0(j)).collect();
    Ok((
        flip_times.into_pyarray(py),
        theta_a0.into_pyarray(py),
        theta_b0.into_pyarray(py),
        down,
    ))
}
