//! The benchmark page's WASM side: the same RK4 the TypeScript comparison runs. It lives in
//! this crate (the worker's wasm), not in crates/wasm, so the page's renderer build does not
//! carry a bench-only export to its first frame; the bench page times it in `physics-scalar`.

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
