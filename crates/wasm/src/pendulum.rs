//! `Pendulum`: one pendulum stepped in real time, with its trace and the hand that grabs it.
//! Each JavaScript method is a thin shim over a Rust method of the same name (tested natively
//! in `tests/boundary.rs`); the shims only convert values and errors.

use crate::snapshot::snapshot_values;
use glam::DVec2;
use twolinks_core::grab::GrabPoint;
use twolinks_core::realtime::{
    AdvanceError, ConfigError, HandError, RealtimeConfig, RealtimeStepper,
};
use twolinks_core::{JointDamping, ParamError, Params, State, StateError};
use twolinks_js::{js_error, params_from_js, params_to_js};
use wasm_bindgen::prelude::*;

/// The handle JavaScript holds on one pendulum. Methods that can refuse input throw an
/// `Error` naming the field; on error nothing changes.
#[wasm_bindgen]
pub struct Pendulum {
    stepper: RealtimeStepper,
    last_fault: Option<String>,
}

/// The Rust side of each binding, callable natively.
impl Pendulum {
    /// A pendulum with `params` at `state`, t = 0, undamped.
    pub fn with_params(params: Params, state: State) -> Result<Self, ConfigError> {
        let stepper = RealtimeStepper::new(params, state, RealtimeConfig::default())?;
        Ok(Self {
            stepper,
            last_fault: None,
        })
    }

    /// The stepper, for the renderer binding and the tests.
    pub fn stepper(&self) -> &RealtimeStepper {
        &self.stepper
    }

    /// Advances by one frame; a sub-step that went non-finite is kept as the last fault.
    pub fn advance_frame(&mut self, frame_dt_secs: f64) -> Result<u32, AdvanceError> {
        let report = self.stepper.advance(frame_dt_secs)?;
        if let Some(fault) = report.fault {
            self.last_fault = Some(fault.to_string());
        }
        Ok(report.substeps)
    }

    /// Sets gravity, m/s² (y up).
    pub fn apply_gravity(&mut self, gravity_mps2: DVec2) -> Result<(), ParamError> {
        self.stepper.set_gravity(gravity_mps2)
    }

    /// Sets the joint damping, N·m·s/rad.
    pub fn apply_damping(&mut self, damping: JointDamping) -> Result<(), ParamError> {
        self.stepper.set_damping(damping)
    }

    /// Jumps to `state`; time and trace go on.
    pub fn apply_state(&mut self, state: State) -> Result<(), StateError> {
        self.stepper.set_state(state)
    }

    /// Grabs what lies within `radius_m` of `point_m`; the name of what is held.
    pub fn grab_at(&mut self, point_m: DVec2, radius_m: f64) -> Option<&'static str> {
        let point = self.stepper.pick(point_m, radius_m)?;
        self.stepper.grab(point);
        Some(point.name())
    }

    /// Poses the pendulum by the held point (inverse kinematics), at rest; time stays.
    pub fn pose_hand(&mut self, target_m: DVec2) -> Result<(), HandError> {
        self.stepper.pose_held(target_m)
    }

    /// Moves the hand to `target_m` moving at `velocity_mps`.
    pub fn move_hand(&mut self, target_m: DVec2, velocity_mps: DVec2) -> Result<(), HandError> {
        self.stepper.move_hand(target_m, velocity_mps)
    }
}

#[wasm_bindgen]
impl Pendulum {
    /// A pendulum with `params` (seed values for missing keys) at `(θa, θb, ωa, ωb)`, t = 0.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
        theta_a: f64,
        theta_b: f64,
        omega_a: f64,
        omega_b: f64,
    ) -> Result<Pendulum, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        Self::with_params(params, [theta_a, theta_b, omega_a, omega_b]).map_err(js_error)
    }

    /// Advances by one animation frame of `frame_dt_secs` (already scaled by the time rate);
    /// returns the sub-steps taken.
    pub fn advance(&mut self, frame_dt_secs: f64) -> Result<u32, JsError> {
        self.advance_frame(frame_dt_secs).map_err(js_error)
    }

    /// The message of the last sub-step that went non-finite and was undone, if any.
    #[wasm_bindgen(js_name = lastFault)]
    pub fn last_fault(&self) -> Option<String> {
        self.last_fault.clone()
    }

    /// Sets gravity, m/s² (y up).
    #[wasm_bindgen(js_name = setGravity)]
    pub fn set_gravity(&mut self, g_x: f64, g_y: f64) -> Result<(), JsError> {
        self.apply_gravity(DVec2::new(g_x, g_y)).map_err(js_error)
    }

    /// Replaces the keys given (the rest stay as they are); state, time and trace go on.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
    ) -> Result<(), JsError> {
        let params = params_from_js(params, *self.stepper.model().params())?;
        self.stepper.set_params(params).map_err(js_error)
    }

    /// The parameters in use, keyed by the seed's symbols.
    #[wasm_bindgen(unchecked_return_type = "ParamsObject")]
    pub fn params(&self) -> JsValue {
        params_to_js(self.stepper.model().params())
    }

    /// The pendulum's natural time unit under the gravity in use, s: `τ = √(L/|g|)` with `L`
    /// the length of the simple pendulum link A swings as (`Model::swing_time_secs`); NaN
    /// without gravity.
    #[wasm_bindgen(js_name = swingTimeSecs)]
    pub fn swing_time_secs(&self) -> f64 {
        self.stepper.model().swing_time_secs().unwrap_or(f64::NAN)
    }

    /// Jumps to `(θa, θb, ωa, ωb)`; time and trace go on.
    #[wasm_bindgen(js_name = setState)]
    pub fn set_state(
        &mut self,
        theta_a: f64,
        theta_b: f64,
        omega_a: f64,
        omega_b: f64,
    ) -> Result<(), JsError> {
        self.apply_state([theta_a, theta_b, omega_a, omega_b])
            .map_err(js_error)
    }

    /// Back to the initial state at t = 0 with an empty trace; lets go of a grab.
    pub fn reset(&mut self) {
        self.stepper.reset();
        self.last_fault = None;
    }

    /// Empties the trace.
    #[wasm_bindgen(js_name = clearTrace)]
    pub fn clear_trace(&mut self) {
        self.stepper.clear_trace();
    }

    /// Sets the joint damping, N·m·s/rad (`c_a` at O, `c_b` at p).
    #[wasm_bindgen(js_name = setDamping)]
    pub fn set_damping(&mut self, c_a: f64, c_b: f64) -> Result<(), JsError> {
        self.apply_damping(JointDamping { c_a, c_b })
            .map_err(js_error)
    }

    /// The pendulum now, as the numbers `constants().snapshotFields` names, in that order.
    pub fn snapshot(&self) -> Vec<f64> {
        snapshot_values(&self.stepper).to_vec()
    }

    /// Grabs what lies within `radius_m` of `(x_m, y_m)`: `"b_end"`, `"a_end"`, `"link_b"`,
    /// `"link_a"`, or nothing (the press is on the background).
    #[wasm_bindgen(unchecked_return_type = "GrabTarget | undefined")]
    pub fn grab(&mut self, x_m: f64, y_m: f64, radius_m: f64) -> Option<String> {
        self.grab_at(DVec2::new(x_m, y_m), radius_m)
            .map(str::to_owned)
    }

    /// Moves the hand to `(x_m, y_m)` moving at `(vx_mps, vy_mps)`.
    #[wasm_bindgen(js_name = moveGrab)]
    pub fn move_grab(
        &mut self,
        x_m: f64,
        y_m: f64,
        vx_mps: f64,
        vy_mps: f64,
    ) -> Result<(), JsError> {
        self.move_hand(DVec2::new(x_m, y_m), DVec2::new(vx_mps, vy_mps))
            .map_err(js_error)
    }

    /// Poses the pendulum while time stands still: θa, θb are set so the held point is at
    /// `(x_m, y_m)` (or as near as the links reach), the pose nearest the one before, at rest;
    /// `t` does not change. Throws if nothing is held or a number is not finite.
    #[wasm_bindgen(js_name = poseGrab)]
    pub fn pose_grab(&mut self, x_m: f64, y_m: f64) -> Result<(), JsError> {
        self.pose_hand(DVec2::new(x_m, y_m)).map_err(js_error)
    }

    /// Lets go: the pendulum keeps the velocity the hand gave it.
    pub fn release(&mut self) {
        self.stepper.release();
    }

    /// What is held, if anything.
    #[wasm_bindgen(unchecked_return_type = "GrabTarget | undefined")]
    pub fn grabbed(&self) -> Option<String> {
        self.stepper
            .hand()
            .map(|hand| GrabPoint::name(hand.point).to_owned())
    }
}
