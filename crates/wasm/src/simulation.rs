//! `Simulation`: one pendulum stepped in real time, with its trace and the hand that grabs it.

use crate::params::{params_from_js, params_to_js};
use glam::DVec2;
use twolinks_core::grab::GrabPoint;
use twolinks_core::realtime::{RealtimeConfig, RealtimeStepper};
use twolinks_core::{JointDamping, Params};
use wasm_bindgen::prelude::*;

fn js_error(error: impl std::fmt::Display) -> JsError {
    JsError::new(&error.to_string())
}

/// The handle JavaScript holds on one pendulum. Methods that can refuse input throw an
/// `Error` naming the field; on error nothing changes.
#[wasm_bindgen]
pub struct Simulation {
    stepper: RealtimeStepper,
    last_fault: Option<String>,
    dropped_secs_total: f64,
}

impl Simulation {
    /// The stepper, for the renderer binding.
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
    pub(crate) fn stepper(&self) -> &RealtimeStepper {
        &self.stepper
    }
}

#[wasm_bindgen]
impl Simulation {
    /// A pendulum with `params` (seed values for missing keys) at `(θa, θb, ωa, ωb)`, t = 0.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
        theta_a: f64,
        theta_b: f64,
        omega_a: f64,
        omega_b: f64,
    ) -> Result<Simulation, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        let stepper = RealtimeStepper::new(
            params,
            [theta_a, theta_b, omega_a, omega_b],
            RealtimeConfig::default(),
        )
        .map_err(js_error)?;
        Ok(Self {
            stepper,
            last_fault: None,
            dropped_secs_total: 0.0,
        })
    }

    /// Advances by one animation frame of `frame_dt_secs` (already scaled by the time rate);
    /// returns the sub-steps taken.
    pub fn advance(&mut self, frame_dt_secs: f64) -> Result<u32, JsError> {
        let report = self.stepper.advance(frame_dt_secs).map_err(js_error)?;
        self.dropped_secs_total += report.dropped_secs;
        if let Some(fault) = report.fault {
            self.last_fault = Some(fault.to_string());
        }
        Ok(report.substeps)
    }

    /// The message of the last sub-step that went non-finite and was undone, if any.
    #[wasm_bindgen(js_name = lastFault)]
    pub fn last_fault(&self) -> Option<String> {
        self.last_fault.clone()
    }

    /// Frame time dropped by the long-frame cap since creation, s.
    #[wasm_bindgen(js_name = droppedSecs)]
    pub fn dropped_secs(&self) -> f64 {
        self.dropped_secs_total
    }

    /// Sets gravity, m/s² (y up).
    #[wasm_bindgen(js_name = setGravity)]
    pub fn set_gravity(&mut self, g_x: f64, g_y: f64) -> Result<(), JsError> {
        self.stepper
            .set_gravity(DVec2::new(g_x, g_y))
            .map_err(js_error)
    }

    /// `[g_x, g_y]`, m/s².
    pub fn gravity(&self) -> Vec<f64> {
        self.stepper.model().params().gravity().to_array().to_vec()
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

    /// Jumps to `(θa, θb, ωa, ωb)`; time and trace go on.
    #[wasm_bindgen(js_name = setState)]
    pub fn set_state(
        &mut self,
        theta_a: f64,
        theta_b: f64,
        omega_a: f64,
        omega_b: f64,
    ) -> Result<(), JsError> {
        self.stepper
            .set_state([theta_a, theta_b, omega_a, omega_b])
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
        self.stepper
            .set_damping(JointDamping { c_a, c_b })
            .map_err(js_error)
    }

    /// `[c_a, c_b]`.
    pub fn damping(&self) -> Vec<f64> {
        let JointDamping { c_a, c_b } = self.stepper.model().damping();
        vec![c_a, c_b]
    }

    /// `[t, θa, θb, ωa, ωb]`: s, rad, rad, rad/s, rad/s.
    pub fn state(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(5);
        out.push(self.stepper.t_secs());
        out.extend_from_slice(self.stepper.state());
        out
    }

    /// Total energy, J (the CLI's `energy` column).
    pub fn energy(&self) -> f64 {
        self.stepper.energy()
    }

    /// `[total, kinetic, potential]` energy, J, of the current state (pivot O as zero).
    pub fn energies(&self) -> Vec<f64> {
        let model = self.stepper.model();
        let x = self.stepper.state();
        let kinetic_j = model.kinetic_energy(x);
        let potential_j = model.potential_energy(x);
        vec![kinetic_j + potential_j, kinetic_j, potential_j]
    }

    /// `[O, a_start, a′, p, b_start, b′]` as x, y pairs, m from O.
    pub fn points(&self) -> Vec<f64> {
        let p = self.stepper.model().points(self.stepper.state());
        [
            DVec2::ZERO,
            p.a_start,
            p.a_end,
            p.pivot_p,
            p.b_start,
            p.b_end,
        ]
        .iter()
        .flat_map(|v| v.to_array())
        .collect()
    }

    /// Farthest any point of the links can be from O, m.
    #[wasm_bindgen(js_name = reachM)]
    pub fn reach_m(&self) -> f64 {
        self.stepper.model().params().reach_m()
    }

    /// Grabs what lies within `radius_m` of `(x_m, y_m)`: `"b_end"`, `"a_end"`, `"link_b"`,
    /// `"link_a"`, or nothing (the press is on the background).
    #[wasm_bindgen(unchecked_return_type = "GrabTarget | undefined")]
    pub fn grab(&mut self, x_m: f64, y_m: f64, radius_m: f64) -> Option<String> {
        let point = self.stepper.pick(DVec2::new(x_m, y_m), radius_m)?;
        self.stepper.grab(point);
        Some(point.name().to_owned())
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
        self.stepper
            .move_hand(DVec2::new(x_m, y_m), DVec2::new(vx_mps, vy_mps))
            .map_err(js_error)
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

    /// A zero-copy view of the trace ring: `[x_m, y_m, t_secs]` × capacity, valid and stale
    /// points alike (see `traceHead`, `traceLen`). Any later call into the module may grow
    /// its memory and detach the view: create it again each frame.
    #[wasm_bindgen(js_name = traceView)]
    pub fn trace_view(&self) -> js_sys::Float64Array {
        let (raw, _) = self.stepper.trace().raw();
        let flat: &[f64] = bytemuck::cast_slice(raw);
        // SAFETY: the view aliases wasm memory that lives as long as `self`; it is documented
        // as invalid after any further call, which is when memory could move or grow.
        #[allow(unsafe_code)]
        unsafe {
            js_sys::Float64Array::view(flat)
        }
    }

    /// Index the next trace point will be written to.
    #[wasm_bindgen(js_name = traceHead)]
    pub fn trace_head(&self) -> usize {
        let (raw, start) = self.stepper.trace().raw();
        (start + self.stepper.trace().len()) % raw.len()
    }

    /// Trace points held; the oldest is at `(traceHead − traceLen) mod capacity`.
    #[wasm_bindgen(js_name = traceLen)]
    pub fn trace_len(&self) -> usize {
        self.stepper.trace().len()
    }

    /// Trace points the ring can hold.
    #[wasm_bindgen(js_name = traceCapacity)]
    pub fn trace_capacity(&self) -> usize {
        self.stepper.trace().capacity()
    }
}
