//! `MapRun`: one chaos map run on the CPU (a grid of starts at rest, measured from the
//! down of the gravity it starts under; gravity then follows the tilt or is held), computing
//! either each start's first flip time or its finite-time Lyapunov exponent `λ_T` (the core's
//! `CpuMap`, tangents in the ensemble's lanes for the latter).

use crate::whole_in;
use glam::DVec2;
use twolinks_core::ensemble::{
    Colouring, CpuMap, MAP_SIZE_MAX, MAP_SIZE_MIN, MapColouring, MapGravity, MapGrid, MapQuantity,
    MapWindow, UnknownMapColouring, down_rad,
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
    /// A `size`² flip-time map over the window (angles from down) under `params` (gravity
    /// included), stepped by `dt_secs`, its gravity following or held.
    pub fn with_params(
        params: Params,
        size: f64,
        phi_a_rad: [f64; 2],
        phi_b_rad: [f64; 2],
        dt_secs: f64,
        gravity: MapGravity,
    ) -> Result<Self, String> {
        Self::with_quantity(
            params,
            size,
            [phi_a_rad, phi_b_rad],
            dt_secs,
            gravity,
            MapQuantity::FlipTime,
        )
    }

    /// [`Self::with_params`] computing `quantity`, over the window `[φa range, φb range]`.
    pub fn with_quantity(
        params: Params,
        size: f64,
        [phi_a_rad, phi_b_rad]: [[f64; 2]; 2],
        dt_secs: f64,
        gravity: MapGravity,
        quantity: MapQuantity,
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
        let map = CpuMap::with_quantity(model, grid, dt_secs, gravity, quantity)
            .map_err(|e| e.to_string())?;
        Ok(Self { map })
    }

    /// The map.
    pub fn map(&self) -> &CpuMap {
        &self.map
    }

    /// Colours into `rgba` by `colouring` (`flip`, `angles`, or for a Lyapunov map
    /// `lyapunov`, topped at the map's own [`CpuMap::lyapunov_top_per_sec`]).
    pub fn colour_into(
        &self,
        rgba: &mut [u8],
        colouring: &str,
        t_max_secs: f64,
    ) -> Result<(), String> {
        let colouring = match colouring
            .parse()
            .map_err(|e: UnknownMapColouring| e.to_string())?
        {
            MapColouring::FlipTime => Colouring::FlipTime { t_max_secs },
            MapColouring::Angles => Colouring::Angles,
            MapColouring::Lyapunov => Colouring::Lyapunov {
                top_per_sec: self.map.lyapunov_top_per_sec(),
            },
        };
        self.map.colour(colouring, rgba).map_err(|e| e.to_string())
    }
}

#[wasm_bindgen]
impl MapRun {
    /// Seed parameters for missing keys; unknown keys, non-numbers, a size outside 16..=2048
    /// or not whole, an empty window, a bad step, a gravity mode other than `"follow"` or
    /// `"hold"` and a quantity other than `"flip"` (left out: the default) or `"lyapunov"`
    /// are refused with the rule named.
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
        #[wasm_bindgen(unchecked_optional_param_type = "\"flip\" | \"lyapunov\"")] quantity: Option<
            String,
        >,
    ) -> Result<MapRun, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        let gravity: MapGravity = gravity.parse().map_err(js_error)?;
        let quantity: MapQuantity = quantity
            .as_deref()
            .unwrap_or("flip")
            .parse()
            .map_err(js_error)?;
        Self::with_quantity(
            params,
            size,
            [[theta_a_min, theta_a_max], [theta_b_min, theta_b_max]],
            dt_secs,
            gravity,
            quantity,
        )
        .map_err(js_error)
    }

    /// What the map computes: `"flip"` or `"lyapunov"`.
    #[wasm_bindgen(getter, unchecked_return_type = "\"flip\" | \"lyapunov\"")]
    pub fn quantity(&self) -> String {
        match self.map.quantity() {
            MapQuantity::FlipTime => "flip",
            MapQuantity::Lyapunov => "lyapunov",
        }
        .to_owned()
    }

    /// The exponent at the top of the `"lyapunov"` colouring (yellow), s⁻¹: 0.75 per swing
    /// time τ of the map's start, as `twolinks map --quantity lyapunov` colours.
    #[wasm_bindgen(getter, js_name = lyapunovTopPerSec)]
    pub fn lyapunov_top_per_sec(&self) -> f64 {
        self.map.lyapunov_top_per_sec()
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
    /// `"flip"` (viridis over [0, tMaxSecs], black for no flip), `"angles"`, or for a
    /// Lyapunov map `"lyapunov"` (viridis over [0, lyapunovTopPerSec]; tMaxSecs unused).
    pub fn colour(
        &self,
        #[wasm_bindgen(js_name = rgbaOut)] rgba_out: &mut [u8],
        #[wasm_bindgen(unchecked_param_type = "\"flip\" | \"angles\" | \"lyapunov\"")]
        colouring: &str,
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

    /// Every cell's finite-time Lyapunov exponent λ_T over the map's time so far (s⁻¹) into
    /// `out` at `j·size + i`: NaN before the first step. Throws for a flip-time map.
    #[wasm_bindgen(js_name = lyapunovExponents)]
    pub fn lyapunov_exponents(&self, out: &mut [f32]) -> Result<(), JsError> {
        self.map.lyapunov_f32(out).map_err(js_error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;
    use twolinks_core::ensemble::{
        Ensemble, MAP_DT_SECS, OFFLINE_MAP_DT_SECS, lyapunov_states, offline_map_steps,
    };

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

    fn lyapunov_run(
        size: f64,
        window_deg: [[f64; 2]; 2],
        gravity: MapGravity,
        dt_secs: f64,
    ) -> MapRun {
        MapRun::with_quantity(
            Params::SEED,
            size,
            window_deg.map(|range| range.map(f64::to_radians)),
            dt_secs,
            gravity,
            MapQuantity::Lyapunov,
        )
        .expect("valid")
    }

    fn exponents(run: &MapRun) -> Vec<f32> {
        let mut out = vec![0.0_f32; run.len()];
        run.map().lyapunov_f32(&mut out).expect("a Lyapunov map");
        out
    }

    /// The worker's λ_T of the sampled pixels of `run` (at `duration_secs`) and
    /// `twolinks map --quantity lyapunov`'s (1 ms steps) on the same starts.
    fn worker_and_cli(run: &MapRun, duration_secs: f64) -> Vec<(f64, f64)> {
        let model = Model::new(Params::SEED).expect("seed");
        let starts = run.map().grid().starts();
        let sampled: Vec<usize> = (0..starts.len()).step_by(7).collect();
        let sampled_starts: Vec<_> = sampled.iter().map(|&k| starts[k]).collect();
        let cli = lyapunov_states(
            &model,
            &sampled_starts,
            offline_map_steps(&model, duration_secs),
            duration_secs,
            Ensemble::step_widest,
        );
        sampled
            .iter()
            .zip(cli)
            .map(|(&k, (_, cli_lambda))| {
                let worker = run.map().lyapunov_per_sec(k).expect("stepped");
                (worker, cli_lambda.expect("every start is stepped"))
            })
            .collect()
    }

    /// The worker's lanes give the λ_T of `twolinks map --quantity lyapunov` on the same
    /// starts at the same step; at the page's 2 ms the chaotic pixels' trajectories part from
    /// the 1 ms ones (the step's error grows as e^(λT)), and the map's mean stays.
    #[test]
    fn the_workers_lyapunov_map_agrees_with_the_clis_at_two_seconds() {
        let duration_secs = 2.0;
        let window = [[-180.0, 180.0]; 2];
        let mut run = lyapunov_run(16.0, window, MapGravity::Hold, OFFLINE_MAP_DT_SECS);
        assert_eq!(
            run.skipped_count(),
            0,
            "a Lyapunov map integrates every start"
        );
        assert!(
            exponents(&run).iter().all(|l| l.is_nan()),
            "none before a step"
        );
        run.advance(2000);
        assert!((run.t_secs() - duration_secs).abs() < 1e-9);
        let mut worst = 0.0_f64;
        for (k, (worker, cli)) in worker_and_cli(&run, duration_secs).into_iter().enumerate() {
            let relative = (worker - cli).abs() / cli.abs();
            worst = worst.max(relative);
            assert!(
                relative < 1e-4,
                "sample {k}: worker {worker} s⁻¹, CLI {cli} s⁻¹ ({relative:e} apart)"
            );
        }
        eprintln!("at the CLI's 1 ms: worst relative difference {worst:e}");
        let mut page = lyapunov_run(16.0, window, MapGravity::Hold, MAP_DT_SECS);
        page.advance(1000);
        let pairs = worker_and_cli(&page, duration_secs);
        #[allow(clippy::cast_precision_loss)] // a few dozen
        let mean =
            |pick: fn(&(f64, f64)) -> f64| pairs.iter().map(pick).sum::<f64>() / pairs.len() as f64;
        let (worker_mean, cli_mean) = (mean(|p| p.0), mean(|p| p.1));
        eprintln!(
            "at the page's 2 ms: mean λ_T {worker_mean} s⁻¹ against the CLI's {cli_mean} s⁻¹"
        );
        assert!((worker_mean - cli_mean).abs() < 0.03 * cli_mean);
        let mut rgba = vec![0_u8; 16 * 16 * 4];
        run.colour_into(&mut rgba, "lyapunov", 10.0).expect("ok");
        let top = run.lyapunov_top_per_sec();
        // Image row 0 is the top grid row, 15.
        let lambda = run.map().lyapunov_per_sec(15 * 16).expect("stepped");
        assert_eq!(
            rgba[..3],
            twolinks_colour::lyapunov_srgb8(Some(lambda), top)
        );
        let flip = run_flip_refuses_lyapunov();
        assert!(flip.contains("flip times"), "{flip}");
    }

    fn run_flip_refuses_lyapunov() -> String {
        let run = run(16.0).expect("valid");
        let mut out = vec![0.0_f32; 256];
        let mut rgba = vec![0_u8; 256 * 4];
        assert!(run.colour_into(&mut rgba, "lyapunov", 10.0).is_err());
        run.map()
            .lyapunov_f32(&mut out)
            .expect_err("a flip map")
            .to_string()
    }

    /// Starts near rest hanging down are regular (λ_T small, and falling as T grows, as
    /// ln(linear growth)/T does); starts with both links high are chaotic.
    #[test]
    fn lyapunov_exponents_are_small_near_down_and_large_in_the_chaotic_band() {
        let (hold, dt) = (MapGravity::Hold, MAP_DT_SECS);
        let mut down = lyapunov_run(16.0, [[-10.0, 10.0]; 2], hold, dt);
        let mut band = lyapunov_run(16.0, [[100.0, 140.0], [140.0, 180.0]], hold, dt);
        let mut down_by_time = Vec::new();
        for steps in [5_000, 10_000, 10_000] {
            down.advance(steps);
            band.advance(steps);
            down_by_time.push(exponents(&down));
        }
        assert!((down.t_secs() - 50.0).abs() < 1e-9);
        let max = |v: &[f32]| v.iter().copied().fold(f32::MIN, f32::max);
        let near_down = &down_by_time[2];
        eprintln!("near down: λ_50 up to {} s⁻¹", max(near_down));
        assert!(
            max(near_down) < 0.2,
            "λ_50 near down up to {}",
            max(near_down)
        );
        // Each pixel's λ_T wobbles as its tangent turns; the largest of them falls.
        let [t10, t30, t50] = [0, 1, 2].map(|n| max(&down_by_time[n]));
        eprintln!("near down: largest λ_T {t10}, {t30}, {t50} s⁻¹ at 10, 30, 50 s");
        assert!(
            t10 > t30 && t30 > t50,
            "largest λ_T {t10}, {t30}, {t50} s⁻¹ at 10, 30, 50 s"
        );
        let chaotic = exponents(&band);
        let mut sorted = chaotic.clone();
        sorted.sort_by(f32::total_cmp);
        eprintln!(
            "band: λ_50 from {} to {} s⁻¹, median {}",
            sorted[0], sorted[255], sorted[128]
        );
        assert!(sorted[0] > 1.0, "{sorted:?}");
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
        assert_eq!(
            "chaos"
                .parse::<MapQuantity>()
                .err()
                .map(|e| e.to_string())
                .as_deref(),
            Some("the map's quantity must be \"flip\" or \"lyapunov\" (got \"chaos\")")
        );
    }
}
