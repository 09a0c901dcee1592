//! The double pendulum of the seed notebook (`double-trouble-pendulum`): two compound links
//! in a vertical plane, gravity `(g_x, g_y)` as a vector in the inertial frame, equations of
//! motion by Kane's method, and the integrators that step them.
//!
//! Conventions, exactly the seed's: state `x = (θa, θb, ωa, ωb)`, angles in radians measured
//! from the inertial +x axis counter-clockwise, rates in rad/s, SI units throughout.
//!
//! - [`Params`]: the eleven constants with the seed's names and defaults, validated into
//!   a [`Model`] that evaluates the mass matrix, forcing, energy and link ends.
//! - [`integrate`]: fixed-step RK4 and Gauss–Legendre, adaptive Dormand–Prince 5(4) and
//!   DOP853 with dense output, and [`integrate::sample_trajectory`] that ties them to sample times.
//! - [`realtime`]: the per-animation-frame stepper the browser calls, with its trace buffer.
//!
//! No web, rendering or wasm-bindgen code lives here; the crate builds and tests natively.

pub mod error;
pub mod integrate;
pub mod model;
pub mod params;
pub mod realtime;
pub mod scalar;
pub mod trace;
pub mod trig;

pub use error::{ParamError, ParamRule, StateError};
pub use model::{JointDamping, LinkPoints, Model};
pub use params::{Params, SEED_DURATION_SECS, SEED_INITIAL_STATE, validate_state};
pub use scalar::Real;

/// Full state in the seed's order `(θa, θb, ωa, ωb)`: rad, rad, rad/s, rad/s.
pub type State<S = f64> = [S; 4];

/// Names of the state components, in order, as the CLI and the bindings spell them.
pub const STATE_NAMES: [&str; 4] = ["theta_a", "theta_b", "omega_a", "omega_b"];
