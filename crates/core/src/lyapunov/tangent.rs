//! The tangent stepper: the state and `K` tangent vectors stepped together, in dual numbers.
//!
//! Each tangent vector `δ` obeys the variational equation `δ̇ = J(x)·δ`, `J = ∂f/∂x`. Rather
//! than integrating that equation beside the state, the stepper runs the integrator itself on
//! `State<Dual<K>>`: the result is the derivative of the integrator's own step map, which is
//! the same Runge–Kutta method applied to the variational equation (the two commute), with
//! `J·δ` from [`Model::derivative`] exact to round-off.

use crate::State;
use crate::dual::Dual;
use crate::integrate::{
    Adaptive, Dop853, Dop853Steps, IntegrationError, SolveError, Tolerances, positive, rk4_step,
};
use crate::model::Model;
use crate::params::validate_state;
use crate::scalar::all_finite4;

/// How the tangent stepper steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TangentMethod {
    /// DOP853 with scipy's step control on the state alone: the steps are exactly those of
    /// [`Adaptive`] on the same start, and the tangents follow them.
    Dop853(Tolerances),
    /// Classic RK4 at a fixed step of at most `dt_secs` (the duration split into equal steps).
    Rk4 {
        /// Largest step, s.
        dt_secs: f64,
    },
}

impl TangentMethod {
    /// Checks `dt` or `rtol`/`atol` are finite and > 0.
    pub fn validate(&self) -> Result<(), crate::ParamError> {
        match *self {
            Self::Dop853(tolerances) => {
                positive("rtol", tolerances.rtol)?;
                positive("atol", tolerances.atol)
            }
            Self::Rk4 { dt_secs } => positive("dt", dt_secs),
        }
    }
}

/// What steps the pendulum: the adaptive solver (in `f64`, choosing each step) with the dual
/// numbers retracing its accepted steps, or fixed RK4 steps.
enum Stepper<'m, const K: usize> {
    Dop853 {
        solver: Box<Adaptive<Dop853, &'m Model>>,
        steps: Box<Dop853Steps<Dual<K>>>,
    },
    Rk4 {
        h_secs: f64,
        steps_taken: u64,
        steps_total: u64,
    },
}

/// A start and `K` tangent vectors at it, stepped from `t = 0` to `duration_secs`.
pub struct TangentFlow<'m, const K: usize> {
    model: &'m Model,
    /// Component `i` of the state is `x[i].value`; of tangent `j`, `x[i].tangent[j]`.
    x: State<Dual<K>>,
    t_secs: f64,
    duration_secs: f64,
    stepper: Stepper<'m, K>,
}

impl<'m, const K: usize> TangentFlow<'m, K> {
    /// Starts at `start` with the tangent vectors `tangents` (in the state's own units).
    pub fn new(
        model: &'m Model,
        start: &State,
        tangents: &[State; K],
        duration_secs: f64,
        method: TangentMethod,
    ) -> Result<Self, SolveError> {
        positive("duration", duration_secs)?;
        method.validate()?;
        validate_state(start)?;
        let x = std::array::from_fn(|i| Dual::new(start[i], tangents.map(|delta| delta[i])));
        let stepper = match method {
            TangentMethod::Dop853(tolerances) => Stepper::Dop853 {
                solver: Box::new(Adaptive::new(model, 0.0, *start, duration_secs, tolerances)),
                steps: Box::new(Dop853Steps::new(model, &x)),
            },
            TangentMethod::Rk4 { dt_secs } => {
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                // ≥ 1, and the CLI bounds duration/dt
                let steps_total = (duration_secs / dt_secs).ceil().max(1.0) as u64;
                #[allow(clippy::cast_precision_loss)] // far below 2^52 steps
                let h_secs = duration_secs / steps_total as f64;
                Stepper::Rk4 {
                    h_secs,
                    steps_taken: 0,
                    steps_total,
                }
            }
        };
        Ok(Self {
            model,
            x,
            t_secs: 0.0,
            duration_secs,
            stepper,
        })
    }

    /// Takes one step (DOP853: one accepted step), never past the duration.
    pub fn step(&mut self) -> Result<(), IntegrationError> {
        let t_old = self.t_secs;
        match &mut self.stepper {
            Stepper::Dop853 { solver, steps } => {
                solver.step()?;
                // The solver's own `h`, recovered exactly: `t_new − t` is how it formed it.
                let h = solver.t() - t_old;
                steps.step(self.model, &mut self.x, h);
                self.t_secs = solver.t();
            }
            Stepper::Rk4 {
                h_secs,
                steps_taken,
                steps_total,
            } => {
                rk4_step(self.model, &mut self.x, *h_secs);
                *steps_taken += 1;
                #[allow(clippy::cast_precision_loss)] // as in `new`
                let fraction = *steps_taken as f64 / *steps_total as f64;
                self.t_secs = self.duration_secs * fraction;
            }
        }
        if !all_finite4(&self.x) {
            return Err(IntegrationError::NonFinite { t_secs: t_old });
        }
        Ok(())
    }

    /// Whether the duration has been reached.
    pub fn finished(&self) -> bool {
        self.t_secs >= self.duration_secs
    }

    /// Time reached, s.
    pub fn t_secs(&self) -> f64 {
        self.t_secs
    }

    /// The state reached.
    pub fn state(&self) -> State {
        self.x.map(|component| component.value)
    }

    /// The tangent vectors reached, in the state's own units.
    pub fn tangents(&self) -> [State; K] {
        std::array::from_fn(|j| self.x.map(|component| component.tangent[j]))
    }

    /// Replaces the tangent vectors (a renormalisation); the state is left as it is.
    pub fn set_tangents(&mut self, tangents: &[State; K]) {
        for (i, component) in self.x.iter_mut().enumerate() {
            component.tangent = tangents.map(|delta| delta[i]);
        }
        if let Stepper::Dop853 { steps, .. } = &mut self.stepper {
            // The carried `f(y)` holds `J·δ` of the old tangents.
            **steps = Dop853Steps::new(self.model, &self.x);
        }
    }
}
