//! The numbers the page validates against before it asks (Rust owns them), and the benchmark's
//! stepping loop.

use js_sys::{Object, Reflect};
use twolinks_core::ensemble::{
    BUTTERFLY_DEFAULT_COPIES, BUTTERFLY_DEFAULT_EPSILON_RAD, BUTTERFLY_MAX_COPIES_CPU,
    BUTTERFLY_MAX_EPSILON_RAD, Ensemble, MAP_DT_SECS, MAP_SIZE_CPU_DEFAULT, MAP_SIZE_MAX,
    MAP_SIZE_MIN, MAP_T_MAX_SECS, MapGrid, MapWindow, down_rad,
};
use twolinks_core::{Model, Params};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const LIMITS_TS: &str = r#"
/** What `physicsLimits()` returns: the CPU path's limits and defaults (radians, cells). */
export interface PhysicsLimits {
  butterflyMaxCopies: number;
  butterflyDefaultCopies: number;
  butterflyMaxEpsilonRad: number;
  butterflyDefaultEpsilonRad: number;
  mapSizeMin: number;
  mapSizeMax: number;
  mapSizeDefault: number;
  /** The map's RK4 step, s. */
  mapDtSecs: number;
  /** The flip time at the top of the map's viridis, s. */
  mapTMaxSecs: number;
  /** Whether this build steps two f64 lanes per wasm simd128 instruction. */
  simd: boolean;
}
"#;

fn set(object: &Object, key: &str, value: f64) {
    // Setting a data property on a fresh plain object cannot fail.
    let _ = Reflect::set(object, &JsValue::from_str(key), &JsValue::from_f64(value));
}

/// The CPU path's limits and defaults, as a plain object.
#[wasm_bindgen(js_name = physicsLimits, unchecked_return_type = "PhysicsLimits")]
#[allow(clippy::cast_precision_loss)] // small counts, exact
pub fn physics_limits() -> JsValue {
    let object = Object::new();
    set(
        &object,
        "butterflyMaxCopies",
        BUTTERFLY_MAX_COPIES_CPU as f64,
    );
    set(
        &object,
        "butterflyDefaultCopies",
        BUTTERFLY_DEFAULT_COPIES as f64,
    );
    set(&object, "butterflyMaxEpsilonRad", BUTTERFLY_MAX_EPSILON_RAD);
    set(
        &object,
        "butterflyDefaultEpsilonRad",
        BUTTERFLY_DEFAULT_EPSILON_RAD,
    );
    set(&object, "mapSizeMin", MAP_SIZE_MIN as f64);
    set(&object, "mapSizeMax", MAP_SIZE_MAX as f64);
    set(&object, "mapSizeDefault", MAP_SIZE_CPU_DEFAULT as f64);
    set(&object, "mapDtSecs", MAP_DT_SECS);
    set(&object, "mapTMaxSecs", MAP_T_MAX_SECS);
    let simd = cfg!(all(target_arch = "wasm32", target_feature = "simd128"));
    let _ = Reflect::set(
        &object,
        &JsValue::from_str("simd"),
        &JsValue::from_bool(simd),
    );
    object.into()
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
