//! The chaos map's grid, asked by the page rather than restated: where a cell starts, and
//! whether a window is still resolved in f32 (the GPU's precision).

use twolinks_core::ensemble::{MAP_SIZE_MAX, MAP_SIZE_MIN, MapGrid, MapWindow};
use wasm_bindgen::prelude::*;

fn grid(
    size: usize,
    a_min_rad: f64,
    a_max_rad: f64,
    b_min_rad: f64,
    b_max_rad: f64,
) -> Result<MapGrid, JsError> {
    let window = MapWindow {
        theta_a_rad: [a_min_rad, a_max_rad],
        theta_b_rad: [b_min_rad, b_max_rad],
    };
    MapGrid::new(size, window, MAP_SIZE_MIN..=MAP_SIZE_MAX)
        .map_err(|e| JsError::new(&e.to_string()))
}

/// The start `[θa₀, θb₀]` (rad, at rest) of column `i`, row `j` of a `size`-cell map over
/// θa ∈ [aMin, aMax], θb ∈ [bMin, bMax]; throws for a bad grid or a cell outside it.
#[allow(clippy::too_many_arguments)] // the window's four edges and the cell
#[wasm_bindgen(js_name = mapCellStart)]
pub fn map_cell_start(
    size: usize,
    #[wasm_bindgen(js_name = aMinRad)] a_min_rad: f64,
    #[wasm_bindgen(js_name = aMaxRad)] a_max_rad: f64,
    #[wasm_bindgen(js_name = bMinRad)] b_min_rad: f64,
    #[wasm_bindgen(js_name = bMaxRad)] b_max_rad: f64,
    i: usize,
    j: usize,
) -> Result<Vec<f64>, JsError> {
    let grid = grid(size, a_min_rad, a_max_rad, b_min_rad, b_max_rad)?;
    if i >= size || j >= size {
        return Err(JsError::new(&format!(
            "pixel ({i}, {j}) is outside the {size} × {size} map"
        )));
    }
    Ok(vec![grid.theta_a0(i), grid.theta_b0(j)])
}

/// Whether f32 still tells neighbouring cells of a `size`-cell map over this window apart.
#[wasm_bindgen(js_name = mapWindowResolves)]
pub fn map_window_resolves(
    size: usize,
    #[wasm_bindgen(js_name = aMinRad)] a_min_rad: f64,
    #[wasm_bindgen(js_name = aMaxRad)] a_max_rad: f64,
    #[wasm_bindgen(js_name = bMinRad)] b_min_rad: f64,
    #[wasm_bindgen(js_name = bMaxRad)] b_max_rad: f64,
) -> bool {
    grid(size, a_min_rad, a_max_rad, b_min_rad, b_max_rad)
        .is_ok_and(|grid| grid.window().f32_resolves(size))
}
