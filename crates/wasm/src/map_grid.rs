//! The chaos map's grid, asked by the page rather than restated: where a cell starts, and
//! whether a window is still resolved in f32 (the GPU's precision).

use twolinks_core::ensemble::{MAP_SIZE_MAX, MAP_SIZE_MIN, MapGrid, MapWindow};
use wasm_bindgen::prelude::*;

fn grid(size: usize, window: [f64; 4], down_rad: f64) -> Result<MapGrid, JsError> {
    let [a_min_rad, a_max_rad, b_min_rad, b_max_rad] = window;
    let window = MapWindow {
        phi_a_rad: [a_min_rad, a_max_rad],
        phi_b_rad: [b_min_rad, b_max_rad],
    };
    MapGrid::new(size, window, down_rad, MAP_SIZE_MIN..=MAP_SIZE_MAX)
        .map_err(|e| JsError::new(&e.to_string()))
}

/// The direction of down for gravity `(gX, gY)`, rad: the angle the map's grid is measured
/// from (zero gravity: the screen's down).
#[wasm_bindgen(js_name = mapDownRad)]
pub fn map_down_rad(
    #[wasm_bindgen(js_name = gX)] g_x: f64,
    #[wasm_bindgen(js_name = gY)] g_y: f64,
) -> f64 {
    twolinks_core::ensemble::down_rad(glam::DVec2::new(g_x, g_y))
}

/// The start `[θa₀, θb₀]` (rad, the seed's absolute angles, at rest) of column `i`, row `j`
/// of a `size`-cell map over φa ∈ [aMin, aMax], φb ∈ [bMin, bMax] (rad from down, down
/// along `downRad`); throws for a bad grid or a cell outside it.
#[allow(clippy::too_many_arguments)] // the window's four edges, down and the cell
#[wasm_bindgen(js_name = mapCellStart)]
pub fn map_cell_start(
    size: usize,
    #[wasm_bindgen(js_name = aMinRad)] a_min_rad: f64,
    #[wasm_bindgen(js_name = aMaxRad)] a_max_rad: f64,
    #[wasm_bindgen(js_name = bMinRad)] b_min_rad: f64,
    #[wasm_bindgen(js_name = bMaxRad)] b_max_rad: f64,
    #[wasm_bindgen(js_name = downRad)] down_rad: f64,
    i: usize,
    j: usize,
) -> Result<Vec<f64>, JsError> {
    let grid = grid(size, [a_min_rad, a_max_rad, b_min_rad, b_max_rad], down_rad)?;
    if i >= size || j >= size {
        return Err(JsError::new(&format!(
            "pixel ({i}, {j}) is outside the {size} × {size} map"
        )));
    }
    Ok(vec![grid.theta_a0(i), grid.theta_b0(j)])
}

/// Whether `bits`-bit floats (32: the GPU's, 64: the CPU's) still tell neighbouring cells of
/// a `size`-cell map over this window (rad from down, down along `downRad`) apart.
#[allow(clippy::too_many_arguments)] // the window's four edges, down and the precision
#[wasm_bindgen(js_name = mapWindowResolves)]
pub fn map_window_resolves(
    size: usize,
    #[wasm_bindgen(js_name = aMinRad)] a_min_rad: f64,
    #[wasm_bindgen(js_name = aMaxRad)] a_max_rad: f64,
    #[wasm_bindgen(js_name = bMinRad)] b_min_rad: f64,
    #[wasm_bindgen(js_name = bMaxRad)] b_max_rad: f64,
    #[wasm_bindgen(js_name = downRad)] down_rad: f64,
    #[wasm_bindgen(unchecked_param_type = "32 | 64")] bits: u32,
) -> bool {
    grid(size, [a_min_rad, a_max_rad, b_min_rad, b_max_rad], down_rad).is_ok_and(|grid| {
        let window = grid.window();
        if bits == 64 {
            window.f64_resolves(size, down_rad)
        } else {
            window.f32_resolves(size, down_rad)
        }
    })
}

/// The RK4 step of a map under `params` (gravity included), s: the page's 2 ms, or a whole
/// fraction of it for links faster than the seed's (the core's `map_step_secs`); throws
/// naming a bad parameter.
#[wasm_bindgen(js_name = mapStepSecs)]
pub fn map_step_secs(
    #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
) -> Result<f64, JsError> {
    use twolinks_core::ensemble::MAP_DT_SECS;
    let params = twolinks_js::params_from_js(params, twolinks_core::Params::SEED)?;
    let model = twolinks_core::Model::new(params).map_err(twolinks_js::js_error)?;
    Ok(twolinks_core::ensemble::map_step_secs(&model, MAP_DT_SECS))
}
