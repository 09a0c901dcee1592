//! Integrators for `ẋ = f(x)` on the 4-component state, all allocation-free per step.
//!
//! | method | kind | order | use |
//! |---|---|---|---|
//! | [`rk4_step`] | explicit, fixed step | 4 | what the phone apps use |
//! | [`gauss_legendre_step`] (`gl4`) | implicit, fixed step, symplectic | 4 | long real-time runs: energy error stays bounded |
//! | [`Adaptive`] with [`Dopri5`] | explicit, adaptive 5(4) | 5 | scipy's `RK45`, same error norm and step control |
//! | [`Adaptive`] with [`Dop853`] | explicit, adaptive 8(5,3), dense output | 8 | reference-grade trajectories |
//!
//! The fixed-step methods are generic over [`Real`](crate::Real), so they step many pendulums
//! in SIMD lanes as readily as one.

mod adaptive;
mod dop853;
mod dop853_coefficients;
mod dopri5;
mod gauss_legendre;
mod rk4;
mod sample;

pub use adaptive::{Adaptive, AdaptivePair, IntegrationError, StepStats, Tolerances};
pub use dop853::Dop853;
pub(crate) use dop853::Dop853Steps;
pub use dopri5::Dopri5;
pub use gauss_legendre::{
    GL4_MAX_ITERATIONS, gauss_legendre_step, gauss_legendre_step_with_stages,
};
pub use rk4::{rk4_step, rk4_step_batch, rk4_step_with_stages};
pub(crate) use sample::positive;
pub use sample::{Method, MethodSettings, SolveError, sample_trajectory, sample_trajectory_at};

use crate::State;
use crate::scalar::Real;

/// A right-hand side `ẋ = f(x)`. A trait rather than a closure so that the integrators
/// inline the model's equations into their stage loops (measured: a closure stayed an
/// out-of-line call in the adaptive driver, costing about a third of its time).
pub trait Rhs<S: Real = f64> {
    /// `f(x)`.
    fn eval(&self, x: &State<S>) -> State<S>;
}

impl<S: Real, R: Rhs<S>> Rhs<S> for &R {
    #[inline(always)]
    fn eval(&self, x: &State<S>) -> State<S> {
        (**self).eval(x)
    }
}

impl<S: Real> Rhs<S> for crate::Model {
    #[inline(always)]
    fn eval(&self, x: &State<S>) -> State<S> {
        self.derivative(x)
    }
}

/// A fixed-step integrator, chosen at run time (the real-time stepper and the CLI).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FixedMethod {
    /// Classic 4th-order Runge–Kutta.
    Rk4,
    /// 2-stage Gauss–Legendre, order 4, symplectic.
    Gl4,
}

impl FixedMethod {
    /// Advances `x` by one step of `h_secs` under `f`; returns the RHS evaluations it took.
    #[inline]
    pub fn step(self, f: &impl Rhs, x: &mut State, h_secs: f64) -> u32 {
        match self {
            Self::Rk4 => {
                rk4_step(f, x, h_secs);
                4
            }
            Self::Gl4 => 1 + 2 * gauss_legendre_step(f, x, h_secs),
        }
    }

    /// [`step`](Self::step), also integrating `W' = P(x)` over the step by the method's own
    /// quadrature at its stage points (as if `W` were more state components), so `W` is as
    /// accurate as the state. Returns `(RHS evaluations, ∫P dt)`.
    #[inline]
    pub fn step_with_quadrature<const N: usize>(
        self,
        f: &impl Rhs,
        x: &mut State,
        h_secs: f64,
        power: impl Fn(&State) -> [f64; N],
    ) -> (u32, [f64; N]) {
        match self {
            Self::Rk4 => {
                let [y1, y2, y3, y4] = rk4_step_with_stages(f, x, h_secs);
                let (p1, p2, p3, p4) = (power(&y1), power(&y2), power(&y3), power(&y4));
                let sixth_h = h_secs / 6.0;
                let integral =
                    std::array::from_fn(|i| sixth_h * (p1[i] + 2.0 * (p2[i] + p3[i]) + p4[i]));
                (4, integral)
            }
            Self::Gl4 => {
                let (iterations, [y1, y2]) = gauss_legendre_step_with_stages(f, x, h_secs);
                let (p1, p2) = (power(&y1), power(&y2));
                let half_h = 0.5 * h_secs;
                (
                    1 + 2 * iterations,
                    std::array::from_fn(|i| half_h * (p1[i] + p2[i])),
                )
            }
        }
    }

    /// The name the CLI and the bindings use.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rk4 => "rk4",
            Self::Gl4 => "gl4",
        }
    }
}
