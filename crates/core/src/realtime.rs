//! The stepper the browser calls once per animation frame: a fixed internal sub-step fed by
//! an accumulator, a cap on long frames, gravity and damping settable between frames, a guard
//! against non-finite steps, the outer end's trace in a ring buffer, and an energy ledger
//! (the work of the hand, the damping and gravity changes, each integrated by the stepping
//! method's own quadrature). No allocation per frame.

use crate::Decimal;
use crate::State;
use crate::energy::EnergyLedger;
use crate::error::{ParamError, StateError};
use crate::grab::{GrabPoint, Hand, HeldModel, pick};
use crate::integrate::FixedMethod;
use crate::model::{JointDamping, Model};
use crate::params::{Params, validate_state};
use crate::trace::TraceRing;
use glam::DVec2;
use thiserror::Error;

/// How the real-time stepper integrates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealtimeConfig {
    /// The integrator of each sub-step.
    pub method: FixedMethod,
    /// Internal sub-step, s. The default, 0.5 ms with `gl4`, was chosen by measurement
    /// (`twolinks bench`, docs/BENCHMARKS.md): on the seed's violent scenario its energy error
    /// stays bounded below 1e-6 over an hour (1 ms: ~1e-5; rk4 at 0.5 ms drifts to ~5e-3) for
    /// about 0.6 ms of CPU per simulated second natively.
    pub substep_secs: f64,
    /// Longest frame honoured, s; the rest of a longer frame (a hidden tab) is dropped, not
    /// caught up.
    pub max_frame_secs: f64,
    /// Trace points kept.
    pub trace_capacity: usize,
    /// Simulated time between trace points, s (rounded to whole sub-steps).
    pub trace_interval_secs: f64,
}

impl Default for RealtimeConfig {
    fn default() -> Self {
        Self {
            method: FixedMethod::Gl4,
            substep_secs: 5e-4,
            max_frame_secs: 0.1,
            trace_capacity: 4096,
            trace_interval_secs: 2e-3,
        }
    }
}

/// A sub-step that went non-finite; the state was put back to the last good one.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
#[error("a step at t = {t_secs} s went non-finite; kept the last good state", t_secs = Decimal(*.t_secs))]
pub struct StepFault {
    /// Simulated time of the last good state, s.
    pub t_secs: f64,
}

/// A frame time that cannot be honoured.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum AdvanceError {
    /// Negative, NaN or infinite.
    #[error("frame_dt_secs must be a finite number >= 0 (got {})", Decimal(*.0))]
    InvalidFrameDt(f64),
}

/// A setting of the stepper that broke its rule.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum ConfigError {
    /// A parameter or the initial state.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The initial state.
    #[error(transparent)]
    State(#[from] StateError),
    /// A field of [`RealtimeConfig`].
    #[error("{field} must be a finite number > 0 (got {value})", value = Decimal(*.value))]
    Config {
        /// Its name.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
}

/// What one [`RealtimeStepper::advance`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AdvanceReport {
    /// Sub-steps taken.
    pub substeps: u32,
    /// Frame time beyond `max_frame_secs` that was dropped, s.
    pub dropped_secs: f64,
    /// Set when a sub-step went non-finite and was undone.
    pub fault: Option<StepFault>,
}

/// One pendulum, stepped in real time.
#[derive(Clone, Debug)]
pub struct RealtimeStepper {
    model: Model,
    config: RealtimeConfig,
    initial_state: State,
    state: State,
    t_secs: f64,
    accumulator_secs: f64,
    substeps_per_trace_point: u32,
    substeps_since_trace_point: u32,
    trace: TraceRing,
    hand: Option<Hand>,
    /// Simulated time since the hand last moved, s: the target is carried on at the hand's
    /// velocity for up to [`HAND_EXTRAPOLATION_SECS`] between pointer samples.
    secs_since_hand_moved: f64,
    /// E₀ and the work done since; the parts of the energy now are filled in when read.
    ledger: EnergyLedger,
}

/// How long a held point is carried on at the hand's last velocity without a new sample, s.
pub const HAND_EXTRAPOLATION_SECS: f64 = 0.1;

/// A hand move that cannot be honoured.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum HandError {
    /// A component of the target or its velocity is NaN or infinite.
    #[error("{field} must be a finite number (got {value})", value = Decimal(*.value))]
    NotFinite {
        /// `x_m`, `y_m`, `vx_mps` or `vy_mps`.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// Nothing is held.
    #[error("nothing is held: grab a point first")]
    NotHeld,
}

impl RealtimeStepper {
    /// A stepper at `initial_state`, t = 0, undamped, with an empty trace.
    pub fn new(
        params: Params,
        initial_state: State,
        config: RealtimeConfig,
    ) -> Result<Self, ConfigError> {
        let model = Model::new(params)?;
        validate_state(&initial_state)?;
        for (field, value) in [
            ("substep_secs", config.substep_secs),
            ("max_frame_secs", config.max_frame_secs),
            ("trace_interval_secs", config.trace_interval_secs),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ConfigError::Config { field, value });
            }
        }
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to [1, 1e6]
        let substeps_per_trace_point = (config.trace_interval_secs / config.substep_secs)
            .round()
            .clamp(1.0, 1e6) as u32;
        let mut stepper = Self {
            model,
            config,
            initial_state,
            state: initial_state,
            t_secs: 0.0,
            accumulator_secs: 0.0,
            substeps_per_trace_point,
            substeps_since_trace_point: 0,
            trace: TraceRing::new(config.trace_capacity),
            hand: None,
            secs_since_hand_moved: 0.0,
            ledger: EnergyLedger::default(),
        };
        stepper.record_trace_point();
        stepper.restart_energy_ledger();
        Ok(stepper)
    }

    /// Advances by one animation frame of `frame_dt_secs` wall time (already scaled by any
    /// time rate), capped at `max_frame_secs`. Whole sub-steps are taken; the remainder waits
    /// in the accumulator for the next frame.
    pub fn advance(&mut self, frame_dt_secs: f64) -> Result<AdvanceReport, AdvanceError> {
        if !(frame_dt_secs.is_finite() && frame_dt_secs >= 0.0) {
            return Err(AdvanceError::InvalidFrameDt(frame_dt_secs));
        }
        let honoured_secs = frame_dt_secs.min(self.config.max_frame_secs);
        let mut report = AdvanceReport {
            dropped_secs: frame_dt_secs - honoured_secs,
            ..AdvanceReport::default()
        };
        let h = self.config.substep_secs;
        self.accumulator_secs += honoured_secs;
        while self.accumulator_secs >= h {
            self.accumulator_secs -= h;
            let last_good = self.state;
            let method = self.config.method;
            let model = &self.model;
            // The work of each sub-step, by the method's own quadrature at its stage points.
            let (work_hand_j, work_damping_j) = match self.hand_now() {
                Some(hand) => {
                    let held = HeldModel { model, hand };
                    let (_, [hand_j, damping_j]) =
                        method.step_with_quadrature(&held, &mut self.state, h, |y| {
                            [held.hand_power(y), model.damping_power(y)]
                        });
                    (hand_j, damping_j)
                }
                // Undamped, the power is exactly 0: one path for both keeps the wasm small.
                None => {
                    let (_, [damping_j]) =
                        method.step_with_quadrature(model, &mut self.state, h, |y| {
                            [model.damping_power(y)]
                        });
                    (0.0, damping_j)
                }
            };
            self.secs_since_hand_moved += h;
            if !self.state.iter().all(|v| v.is_finite()) {
                self.state = last_good;
                self.accumulator_secs = 0.0;
                report.fault = Some(StepFault {
                    t_secs: self.t_secs,
                });
                break;
            }
            self.ledger.work_hand_j += work_hand_j;
            self.ledger.work_damping_j += work_damping_j;
            self.t_secs += h;
            report.substeps += 1;
            self.substeps_since_trace_point += 1;
            if self.substeps_since_trace_point >= self.substeps_per_trace_point {
                self.record_trace_point();
            }
        }
        Ok(report)
    }

    /// The hand at this sub-step, its target carried on at its velocity since the last move.
    fn hand_now(&self) -> Option<Hand> {
        self.hand.map(|hand| Hand {
            target_m: hand.target_m
                + hand.target_velocity_mps
                    * self.secs_since_hand_moved.min(HAND_EXTRAPOLATION_SECS),
            ..hand
        })
    }

    /// What a press at `position_m` (m, from O) within `radius_m` would hold, if anything.
    pub fn pick(&self, position_m: DVec2, radius_m: f64) -> Option<GrabPoint> {
        pick(&self.model, &self.state, position_m, radius_m)
    }

    /// Holds `point` where it is now, at rest in the hand; the pendulum keeps being stepped.
    pub fn grab(&mut self, point: GrabPoint) {
        let (target_m, _) = point.kinematics(self.model.params(), &self.state);
        self.hand = Some(Hand {
            point,
            target_m,
            target_velocity_mps: DVec2::ZERO,
        });
        self.secs_since_hand_moved = 0.0;
    }

    /// Moves the hand to `target_m` (m, from O), moving at `velocity_mps`.
    pub fn move_hand(&mut self, target_m: DVec2, velocity_mps: DVec2) -> Result<(), HandError> {
        for (field, value) in [
            ("x_m", target_m.x),
            ("y_m", target_m.y),
            ("vx_mps", velocity_mps.x),
            ("vy_mps", velocity_mps.y),
        ] {
            if !value.is_finite() {
                return Err(HandError::NotFinite { field, value });
            }
        }
        let hand = self.hand.as_mut().ok_or(HandError::NotHeld)?;
        hand.target_m = target_m;
        hand.target_velocity_mps = velocity_mps;
        self.secs_since_hand_moved = 0.0;
        Ok(())
    }

    /// Poses the pendulum (while paused, typically) by inverse kinematics: θa, θb are set so
    /// the held point is at `target_m` (m, from O), or as near as it reaches (see
    /// [`GrabPoint::pose_toward`]), at rest; time goes on from where it was, the hand holds
    /// the point where it now is, and the trace and the energy ledger restart at the pose.
    /// On error nothing changes.
    pub fn pose_held(&mut self, target_m: DVec2) -> Result<(), HandError> {
        for (field, value) in [("x_m", target_m.x), ("y_m", target_m.y)] {
            if !value.is_finite() {
                return Err(HandError::NotFinite { field, value });
            }
        }
        let hand = self.hand.as_mut().ok_or(HandError::NotHeld)?;
        let params = self.model.params();
        let [theta_a, theta_b] = hand.point.pose_toward(params, &self.state, target_m);
        self.state = [theta_a, theta_b, 0.0, 0.0];
        let (at_m, _) = hand.point.kinematics(params, &self.state);
        hand.target_m = at_m;
        hand.target_velocity_mps = DVec2::ZERO;
        self.secs_since_hand_moved = 0.0;
        self.clear_trace();
        self.restart_energy_ledger();
        Ok(())
    }

    /// Lets go: the pendulum swings on with the velocity the hand gave it.
    pub fn release(&mut self) {
        self.hand = None;
    }

    /// The hand, while something is held.
    pub fn hand(&self) -> Option<&Hand> {
        self.hand.as_ref()
    }

    fn record_trace_point(&mut self) {
        self.substeps_since_trace_point = 0;
        let (_, b_end) = self.model.ends(&self.state);
        self.trace.push(b_end, self.t_secs);
    }

    /// Sets gravity, m/s² in the inertial frame (y up); effective from the next sub-step. The
    /// jump of the potential energy at the state now is booked as gravity's work.
    pub fn set_gravity(&mut self, gravity: DVec2) -> Result<(), ParamError> {
        let before_j = self.model.potential_energy(&self.state);
        self.model.set_gravity(gravity)?;
        self.ledger.work_gravity_j += self.model.potential_energy(&self.state) - before_j;
        Ok(())
    }

    /// Sets the joint damping.
    pub fn set_damping(&mut self, damping: JointDamping) -> Result<(), ParamError> {
        self.model.set_damping(damping)
    }

    /// Replaces the model constants (gravity included), keeping state, time and trace; the
    /// energy ledger restarts (new constants are not work). On error nothing changes.
    pub fn set_params(&mut self, params: Params) -> Result<(), ParamError> {
        let damping = self.model.damping();
        let mut model = Model::new(params)?;
        model.set_damping(damping)?;
        self.model = model;
        self.restart_energy_ledger();
        Ok(())
    }

    /// Jumps to `state` (time and trace go on; the energy ledger restarts). On error nothing
    /// changes.
    pub fn set_state(&mut self, state: State) -> Result<(), StateError> {
        validate_state(&state)?;
        self.state = state;
        self.restart_energy_ledger();
        Ok(())
    }

    /// Back to the initial state at t = 0 with an empty trace and a new energy ledger, let go;
    /// model and gravity are kept.
    pub fn reset(&mut self) {
        self.hand = None;
        self.state = self.initial_state;
        self.t_secs = 0.0;
        self.accumulator_secs = 0.0;
        self.trace.clear();
        self.record_trace_point();
        self.restart_energy_ledger();
    }

    /// Starts the energy ledger afresh: E₀ = E now, no work done.
    fn restart_energy_ledger(&mut self) {
        self.ledger = EnergyLedger {
            initial_j: self.model.energy(&self.state),
            ..EnergyLedger::default()
        };
    }

    /// The energy now, E₀ and the work done since the ledger started (at construction,
    /// `reset`, `set_state`, `set_params` or `pose_held`); see [`EnergyLedger::drift_j`].
    pub fn energy_ledger(&self) -> EnergyLedger {
        let kinetic_j = self.model.kinetic_energy(&self.state);
        let potential_j = self.model.potential_energy(&self.state);
        EnergyLedger {
            total_j: kinetic_j + potential_j,
            kinetic_j,
            potential_j,
            ..self.ledger
        }
    }

    /// Empties the trace, keeping the current point as its start.
    pub fn clear_trace(&mut self) {
        self.trace.clear();
        self.record_trace_point();
    }

    /// The state the run starts from, and `reset` returns to.
    pub fn initial_state(&self) -> &State {
        &self.initial_state
    }

    /// The current state `(θa, θb, ωa, ωb)`.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Simulated time, s.
    pub fn t_secs(&self) -> f64 {
        self.t_secs
    }

    /// Total energy of the current state, J.
    pub fn energy(&self) -> f64 {
        self.model.energy(&self.state)
    }

    /// The model in use.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The configuration in use.
    pub fn config(&self) -> &RealtimeConfig {
        &self.config
    }

    /// The outer end's recent path.
    pub fn trace(&self) -> &TraceRing {
        &self.trace
    }
}
