//! The benchmark page's WASM side: the same RK4 the TypeScript comparison runs, and the
//! ensemble's stepping loop. It lives in this crate (the worker's wasm), not in crates/wasm,
//! so the page's renderer build does not carry a bench-only export to its first frame; the
//! bench page times them in both physics builds.

use twolinks_core::ensemble::{Ensemble, MapGrid, MapWindow, down_rad};
use twolinks_core::integrate::rk4_step;
use twolinks_core::{Model, Params, State};
use twolinks_js::params_from_js;
use wasm_bindgen::prelude::*;

/// Takes `steps` RK4 steps of `dt_secs` from `[θa, θb, ωa, ωb]` under `params` (seed values
/// for missing keys) and returns the final state, so the page can check both implementations
/// agree before it compares their speed.
#[wasm_bindgen(js_name = rk4Steps)]
pub fn rk4_steps(
    #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
    state: &[f64],
    steps: u32,
    dt_secs: f64,
) -> Result<Vec<f64>, JsError> {
    let model = Model::new(params_from_js(params, Params::SEED)?)
        .map_err(|e| JsError::new(&e.to_string()))?;
    let mut x: State = state
        .try_into()
        .map_err(|_| JsError::new("state must hold 4 numbers: thetaA, thetaB, omegaA, omegaB"))?;
    for _ in 0..steps {
        rk4_step(&model, &mut x, dt_secs);
    }
    Ok(x.to_vec())
}

/// The largest benchmark ensemble: 2¹⁶ pendulums (a 256² map).
const BENCH_MAX_COUNT: usize = 65_536;

/// Steps `count` pendulums of the full map's grid (seed parameters, at rest; none retired, so
/// every step steps all) `steps` times by 1 ms; returns the pendulum-steps done. The page
/// times the call (the clock is JavaScript's).
#[wasm_bindgen(js_name = ensembleSteps)]
pub fn ensemble_steps(count: u32, steps: u32) -> Result<f64, JsError> {
    ensemble_steps_native(count as usize, steps).map_err(twolinks_js::js_error)
}

/// [`ensemble_steps`] without JavaScript.
pub fn ensemble_steps_native(count: usize, steps: u32) -> Result<f64, String> {
    if !(1..=BENCH_MAX_COUNT).contains(&count) {
        return Err(format!(
            "the benchmark ensemble must hold 1 to {BENCH_MAX_COUNT} pendulums (got {count})"
        ));
    }
    let side = count.isqrt() + usize::from(count.isqrt().pow(2) < count);
    let grid = MapGrid::new(
        side,
        MapWindow::FULL,
        down_rad(Params::SEED.gravity()),
        1..=BENCH_MAX_COUNT,
    )
    .map_err(|e| e.to_string())?;
    let starts = &grid.starts()[..count];
    let model = Model::new(Params::SEED).map_err(|e| e.to_string())?;
    let mut ensemble = Ensemble::new(model, starts, 1e-3).map_err(|e| e.to_string())?;
    for _ in 0..steps {
        ensemble.step();
    }
    #[allow(clippy::cast_precision_loss)] // < 2⁵³
    Ok(count as f64 * f64::from(steps))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_benchmark_counts_its_steps_and_refuses_a_bad_count() {
        assert_eq!(ensemble_steps_native(10, 3), Ok(30.0));
        assert!(ensemble_steps_native(0, 3).is_err());
        assert!(ensemble_steps_native(BENCH_MAX_COUNT + 1, 1).is_err());
    }
}
