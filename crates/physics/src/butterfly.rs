//! `ButterflyRun`: the twin and its K copies, stepped to the page's time under its gravity.

use glam::DVec2;
use twolinks_core::ensemble::{Butterfly, ButterflySpec};
use twolinks_core::{Model, Params};
use twolinks_js::js_error;
use twolinks_js::params_from_js;
use wasm_bindgen::prelude::*;

/// The most steps one `advanceTo` takes when the caller names no cap: a tab that slept for
/// minutes does not freeze the worker catching up.
pub const DEFAULT_MAX_STEPS_PER_ADVANCE: u32 = 100_000;

/// One butterfly run: create a new one to change the start, the copies or ε.
#[wasm_bindgen]
pub struct ButterflyRun {
    butterfly: Butterfly,
}

/// The Rust side of each binding, callable natively.
impl ButterflyRun {
    /// The twin at `start` with `copies` copies ε away, under `params`, stepped by `dt_secs`.
    pub fn with_params(
        params: Params,
        start: [f64; 4],
        copies: f64,
        epsilon_rad: f64,
        dt_secs: f64,
    ) -> Result<Self, String> {
        let spec = ButterflySpec::from_numbers(copies, epsilon_rad).map_err(|e| e.to_string())?;
        let model = Model::new(params).map_err(|e| e.to_string())?;
        let butterfly = Butterfly::new(model, start, spec, dt_secs).map_err(|e| e.to_string())?;
        Ok(Self { butterfly })
    }

    /// The butterfly.
    pub fn butterfly(&self) -> &Butterfly {
        &self.butterfly
    }

    /// Steps to `t_secs` (at most `max_steps`); the steps taken.
    pub fn advance_to_secs(&mut self, t_secs: f64, max_steps: u32) -> Result<u32, String> {
        let report = self
            .butterfly
            .advance_to(t_secs, u64::from(max_steps))
            .map_err(|e| e.to_string())?;
        // At most max_steps, a u32.
        Ok(u32::try_from(report.steps).unwrap_or(max_steps))
    }

    /// The angles into `out`: `[θa, θb]` per pendulum, twin first.
    pub fn angles_into(&self, out: &mut [f64]) -> Result<(), String> {
        let count = self.butterfly.len();
        if out.len() != 2 * count {
            return Err(format!(
                "the butterfly's angles buffer must hold {} values (got {})",
                2 * count,
                out.len()
            ));
        }
        let pairs = self
            .butterfly
            .theta_a()
            .iter()
            .zip(self.butterfly.theta_b());
        for (slot, (&a, &b)) in out.chunks_exact_mut(2).zip(pairs) {
            slot[0] = a;
            slot[1] = b;
        }
        Ok(())
    }
}

#[wasm_bindgen]
impl ButterflyRun {
    /// Seed parameters for missing keys; a bad start, K (a whole number 1..=10⁴), ε
    /// (0 < ε ≤ 0.1 rad) or step is refused with the rule named.
    #[wasm_bindgen(constructor)]
    #[allow(clippy::too_many_arguments)] // the JS constructor's positional numbers
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
        #[wasm_bindgen(js_name = thetaA)] theta_a: f64,
        #[wasm_bindgen(js_name = thetaB)] theta_b: f64,
        #[wasm_bindgen(js_name = omegaA)] omega_a: f64,
        #[wasm_bindgen(js_name = omegaB)] omega_b: f64,
        copies: f64,
        #[wasm_bindgen(js_name = epsilonRad)] epsilon_rad: f64,
        #[wasm_bindgen(js_name = dtSecs)] dt_secs: f64,
    ) -> Result<ButterflyRun, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        let start = [theta_a, theta_b, omega_a, omega_b];
        Self::with_params(params, start, copies, epsilon_rad, dt_secs).map_err(js_error)
    }

    /// Steps until `tSecs` (to the nearest step), at most `maxSteps` (100 000 if not given)
    /// in this call; returns the steps taken (`tSecs` tells whether it got there).
    #[wasm_bindgen(js_name = advanceTo)]
    pub fn advance_to(
        &mut self,
        #[wasm_bindgen(js_name = tSecs)] t_secs: f64,
        #[wasm_bindgen(js_name = maxSteps)] max_steps: Option<u32>,
    ) -> Result<u32, JsError> {
        let cap = max_steps.unwrap_or(DEFAULT_MAX_STEPS_PER_ADVANCE);
        self.advance_to_secs(t_secs, cap).map_err(js_error)
    }

    /// Gravity for all of them from now on, m/s² (physics axes, y up).
    #[wasm_bindgen(js_name = setGravity)]
    pub fn set_gravity(&mut self, gx: f64, gy: f64) -> Result<(), JsError> {
        self.butterfly
            .set_gravity(DVec2::new(gx, gy))
            .map_err(js_error)
    }

    /// `[θa, θb]` of every pendulum into `out` (`2·len` values), twin first, rad.
    pub fn angles(&self, out: &mut [f64]) -> Result<(), JsError> {
        self.angles_into(out).map_err(js_error)
    }

    /// The largest angle distance of a copy from the twin, rad.
    #[wasm_bindgen(getter, js_name = spreadRad)]
    pub fn spread_rad(&self) -> f64 {
        self.butterfly.spread_rad()
    }

    /// `ln(spread/ε)/t`, 1/s; NaN at t = 0 or while the spread is 0.
    #[wasm_bindgen(getter, js_name = ftlePerSec)]
    pub fn ftle_per_sec(&self) -> f64 {
        self.butterfly.ftle_per_sec().unwrap_or(f64::NAN)
    }

    /// Time stepped so far, s.
    #[wasm_bindgen(getter, js_name = tSecs)]
    pub fn t_secs(&self) -> f64 {
        self.butterfly.t_secs()
    }

    /// Pendulums in all: the twin and the copies.
    #[wasm_bindgen(getter)]
    pub fn len(&self) -> usize {
        self.butterfly.len()
    }

    /// Whether there are none (never: there is the twin).
    #[wasm_bindgen(getter, js_name = isEmpty)]
    pub fn is_empty(&self) -> bool {
        self.butterfly.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use twolinks_core::SEED_INITIAL_STATE;

    #[test]
    fn a_butterfly_steps_and_hands_out_its_angles() {
        let mut run = ButterflyRun::with_params(Params::SEED, SEED_INITIAL_STATE, 4.0, 1e-6, 1e-3)
            .expect("valid");
        assert_eq!(run.len(), 5);
        assert!(run.ftle_per_sec().is_nan());
        assert_eq!(run.advance_to_secs(0.5, 100), Ok(100));
        assert_eq!(run.advance_to_secs(0.5, 1000), Ok(400));
        let mut angles = vec![0.0; 10];
        run.angles_into(&mut angles).expect("length");
        assert_eq!(angles[0], run.butterfly().theta_a()[0]);
        assert_eq!(angles[9], run.butterfly().theta_b()[4]);
        assert!(run.angles_into(&mut [0.0; 3]).is_err());
        assert!(run.spread_rad() > 0.0);
    }

    #[test]
    fn bad_input_is_named() {
        let copies =
            ButterflyRun::with_params(Params::SEED, SEED_INITIAL_STATE, 20_000.0, 1e-6, 1e-3);
        assert_eq!(
            copies.err().as_deref(),
            Some("the butterfly's copies must be a whole number from 1 to 10000 (got 20000)")
        );
        let start =
            ButterflyRun::with_params(Params::SEED, [0.0, f64::NAN, 0.0, 0.0], 4.0, 1e-6, 1e-3);
        assert!(start.err().unwrap_or_default().contains("theta_b"));
    }
}
