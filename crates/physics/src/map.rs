//! `MapRun`: one chaos map run on the CPU (a grid of starts at rest, measured from the
//! down of the gravity it starts under; gravity then follows the tilt or is held).

use crate::whole_in;
use glam::DVec2;
use twolinks_core::ensemble::{
    Colouring, CpuMap, MAP_SIZE_MAX, MAP_SIZE_MIN, MapGravity, MapGrid, MapWindow, down_rad,
};
use twolinks_core::{Model, Params};
use twolinks_js::js_error;
use twolinks_js::params_from_js;
use wasm_bindgen::prelude::*;

/// One map run: create a new one to change the window, size or parameters (or the gravity
/// of a map that holds it).
#[wasm_bindgen]
pub struct MapRun {
    map: CpuMap,
}

/// The Rust side of each binding, callable natively.
impl MapRun {
    /// A `size`² map over the window (angles from down) under `params` (gravity included),
    /// stepped by `dt_secs`, its gravity following or held.
    pub fn with_params(
        params: Params,
        size: f64,
        phi_a_rad: [f64; 2],
        phi_b_rad: [f64; 2],
        dt_secs: f64,
        gravity: MapGravity,
    ) -> Result<Self, String> {
        let size = whole_in("the map size", size, MAP_SIZE_MIN..=MAP_SIZE_MAX)?;
        let window = MapWindow {
            phi_a_rad,
            phi_b_rad,
        };
        let down = down_rad(params.gravity());
        let grid = MapGrid::new(size, window, down, MAP_SIZE_MIN..=MAP_SIZE_MAX)
            .map_err(|e| e.to_string())?;
        let model = Model::new(params).map_err(|e| e.to_string())?;
        let map = CpuMap::new(model, grid, dt_secs, gravity).map_err(|e| e.to_string())?;
        Ok(Self { map })
    }

    /// The map.
    pub fn map(&self) -> &CpuMap {
        &self.map
    }

    /// Colours into `rgba` by `colouring` (`flip` or `angles`).
    pub fn colour_into(
        &self,
        rgba: &mut [u8],
        colouring: &str,
        t_max_secs: f64,
    ) -> Result<(), String> {
        let colouring = match colouring {
            "flip" => Colouring::FlipTime { t_max_secs },
            "angles" => Colouring::Angles,
            other => {
                return Err(format!(
                    "the map's colouring must be \"flip\" or \"angles\" (got \"{other}\")"
                ));
            }
        };
        self.map.colour(colouring, rgba).map_err(|e| e.to_string())
    }
}

#[wasm_bindgen]
impl MapRun {
    /// Seed parameters for missing keys; unknown keys, non-numbers, a size outside 16..=2048
    /// or not whole, an empty window, a bad step and a gravity mode other than `"follow"` or
    /// `"hold"` are refused with the rule named.
    #[wasm_bindgen(constructor)]
    #[allow(clippy::too_many_arguments)] // the JS constructor's positional numbers
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
        size: f64,
        #[wasm_bindgen(js_name = thetaAMin)] theta_a_min: f64,
        #[wasm_bindgen(js_name = thetaAMax)] theta_a_max: f64,
        #[wasm_bindgen(js_name = thetaBMin)] theta_b_min: f64,
        #[wasm_bindgen(js_name = thetaBMax)] theta_b_max: f64,
        #[wasm_bindgen(js_name = dtSecs)] dt_secs: f64,
        #[wasm_bindgen(unchecked_param_type = "\"follow\" | \"hold\"")] gravity: &str,
    ) -> Result<MapRun, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        let gravity: MapGravity = gravity.parse().map_err(js_error)?;
        Self::with_params(
            params,
            size,
            [theta_a_min, theta_a_max],
            [theta_b_min, theta_b_max],
            dt_secs,
            gravity,
        )
        .map_err(js_error)
    }

    /// Gravity for the steps to come, m/s²: it acts on every cell's pendulum. Refused for a
    /// map that holds its gravity, and for a non-finite component.
    #[wasm_bindgen(js_name = setGravity)]
    pub fn set_gravity(&mut self, g_x: f64, g_y: f64) -> Result<(), JsError> {
        self.map
            .set_gravity(DVec2::new(g_x, g_y))
            .map_err(|e| js_error(e.to_string()))
    }

    /// Takes `steps` steps of dt for every cell the energy bound did not skip.
    pub fn advance(&mut self, steps: u32) {
        self.map.advance(u64::from(steps));
    }

    /// Map time so far, s.
    #[wasm_bindgen(getter, js_name = tSecs)]
    pub fn t_secs(&self) -> f64 {
        self.map.t_secs()
    }

    /// Cells a side.
    #[wasm_bindgen(getter)]
    pub fn size(&self) -> usize {
        self.map.grid().size()
    }

    /// Cells in all.
    #[wasm_bindgen(getter)]
    pub fn len(&self) -> usize {
        self.map.len()
    }

    /// Whether the map has no cells (never).
    #[wasm_bindgen(getter, js_name = isEmpty)]
    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    /// Cells stepped per step (those not skipped).
    #[wasm_bindgen(getter, js_name = liveCount)]
    pub fn live_count(&self) -> usize {
        self.map.live_count()
    }

    /// Cells that have flipped.
    #[wasm_bindgen(getter, js_name = flippedCount)]
    pub fn flipped_count(&self) -> usize {
        self.map.flipped_count()
    }

    /// Cells the energy bound proved never flip (not integrated, black).
    #[wasm_bindgen(getter, js_name = skippedCount)]
    pub fn skipped_count(&self) -> usize {
        self.map.skipped_count()
    }

    /// The picture into `rgbaOut` (`size²·4` bytes, top row = largest θb): `colouring` is
    /// `"flip"` (viridis over [0, tMaxSecs], black for no flip) or `"angles"`.
    pub fn colour(
        &self,
        #[wasm_bindgen(js_name = rgbaOut)] rgba_out: &mut [u8],
        #[wasm_bindgen(unchecked_param_type = "\"flip\" | \"angles\"")] colouring: &str,
        #[wasm_bindgen(js_name = tMaxSecs)] t_max_secs: f64,
    ) -> Result<(), JsError> {
        self.colour_into(rgba_out, colouring, t_max_secs)
            .map_err(js_error)
    }

    /// Every cell's first flip time (s) into `out` at `j·size + i`: NaN where none yet, −1 where
    /// the energy bound proves none ever.
    #[wasm_bindgen(js_name = flipTimes)]
    pub fn flip_times(&self, out: &mut [f32]) -> Result<(), JsError> {
        self.map.flip_times_f32(out).map_err(js_error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn run(size: f64) -> Result<MapRun, String> {
        MapRun::with_params(
            Params::SEED,
            size,
            [-PI, PI],
            [-PI, PI],
            1e-3,
            MapGravity::Hold,
        )
    }

    #[test]
    fn a_map_steps_and_colours() {
        let mut run = run(16.0).expect("valid");
        run.advance(1500);
        assert!(run.flipped_count() > 0);
        assert!((run.t_secs() - 1.5).abs() < 1e-9);
        let mut rgba = vec![0_u8; 16 * 16 * 4];
        run.colour_into(&mut rgba, "flip", 10.0).expect("ok");
        run.colour_into(&mut rgba, "angles", 10.0).expect("ok");
        let refused = run
            .colour_into(&mut rgba, "hue", 10.0)
            .expect_err("unknown");
        assert!(refused.contains("\"hue\""), "{refused}");
    }

    #[test]
    fn bad_input_is_named() {
        assert_eq!(
            run(20.5).err().as_deref(),
            Some("the map size must be a whole number from 16 to 2048 (got 20.5)")
        );
        assert!(run(8.0).is_err());
        assert!(run(f64::NAN).is_err());
        let hold = MapGravity::Hold;
        let flat = MapRun::with_params(Params::SEED, 16.0, [1.0, 1.0], [-PI, PI], 1e-3, hold);
        assert!(flat.err().unwrap_or_default().contains("θa"));
        let dt = MapRun::with_params(Params::SEED, 16.0, [-PI, PI], [-PI, PI], -1.0, hold);
        assert!(dt.err().unwrap_or_default().contains("dt_secs"));
        let params = Params {
            m_b: 0.0,
            ..Params::SEED
        };
        let bad = MapRun::with_params(params, 16.0, [-PI, PI], [-PI, PI], 1e-3, hold);
        assert_eq!(bad.err().as_deref(), Some("m_b must be > 0 (got 0)"));
        assert_eq!(
            "tilt"
                .parse::<MapGravity>()
                .err()
                .map(|e| e.to_string())
                .as_deref(),
            Some("the map's gravity must be \"follow\" or \"hold\" (got \"tilt\")")
        );
    }
}
