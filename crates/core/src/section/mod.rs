//! Poincaré sections of the undamped pendulum at one energy: where an orbit pierces the
//! surface "link A hangs straight down, swinging forward".
//!
//! **The surface.** `φa = θa − δ = 0` (mod 2π) with `ωa > 0`, `δ = atan2(g_y, g_x)` the
//! direction of the gravity in force ([`crate::ensemble::down_rad`]: −π/2 without gravity).
//!
//! **A point** of the section is `(φb, p_b)`: link B's angle from down, `φb = θb − δ` wrapped
//! to (−π, π], and `p_b = ∂T/∂ωb = M₃₄·ωa + M₄₄·ωb`, J·s (kg·m²/s), the momentum conjugate to
//! θb. In `(θb, p_b)` the return map keeps areas (it is symplectic), so a regular orbit draws a
//! closed curve and a chaotic one a sea of dots whose density means something.
//!
//! **From a point to a state** ([`Section::state_at`]): on the surface `M₃₄ = m_b·x_p·x_b·cos φb`,
//! and with `ωb = (p_b − M₃₄·ωa)/M₄₄` the energy is
//! `E = V(0, φb) + p_b²/(2M₄₄) + ½·(M₃₃ − M₃₄²/M₄₄)·ωa²`, so
//! `ωa = √(2·(E − V(0, φb) − p_b²/(2M₄₄)) / (M₃₃ − M₃₄²/M₄₄))`. A point is allowed at `E` when
//! the bracket is > 0: `|p_b| < √(2·M₄₄·(E − V(0, φb)))`. The section has points only for
//! `E` above its least potential, `V = −G·(q_a + |q_b|)` ([`Section::least_energy_j`]).
//!
//! **Crossings** are located on each step that passes the surface, never taken as the step's
//! end: the integrator's own interpolant over that step is solved for `θa = δ + 2πn` (a step
//! whose `⌊φa/2π⌋` rises by one passed the surface forwards). DOP853 ([`Section::orbit`]) uses
//! its 7th-order dense output, as accurate as its steps, so a crossing is as good as the run;
//! Hénon's trick (stepping with θa as the time) would need a second right-hand side and a
//! second stepper for one point per swing. The RK4 path ([`Rk4Sections`]) re-steps the step
//! that passed the surface in 16 sub-steps and solves the cubic Hermite interpolant (from the
//! state and `ẋ` at both ends) of the sub-step that passes it: over the whole 2 ms step that
//! interpolant is off by up to 1e-4 of the well's depth where link B whips round, over a
//! sub-step by about 1e-9. Between crossings it projects each step back onto the energy.
//!
//! **λ_T** of an orbit is [`crate::lyapunov::finite_time_lyapunov`]'s: `δ(0) = (1, 1, 1, 1)/2` in
//! the scaled coordinates `(θa, θb, τ·ωa, τ·ωb)`, over `T`, the time the orbit ran (to its last
//! crossing, or to the run's duration limit).
//!
//! **Energy error** is measured against `max(|E|, G·(|q_a| + |q_b|))`, the depth of the potential
//! well: `E` itself passes through zero inside the interesting range.
//!
//! ```
//! use twolinks_core::section::{Section, SECTION_TOLERANCES};
//! use twolinks_core::{Model, Params};
//!
//! let model = Model::new(Params::SEED)?;
//! let section = Section::new(&model, -0.2)?;
//! let seeds = section.seeds(4)?;
//! let orbit = section.orbit(seeds[0], 10, 100.0, SECTION_TOLERANCES)?;
//! assert_eq!(orbit.crossings.len(), 10);
//! for crossing in &orbit.crossings {
//!     assert!(section.energy_error(&crossing.state) < 1e-9);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod dop853;
mod rk4;
#[cfg(test)]
mod tests;

pub use dop853::SECTION_TOLERANCES;
pub use rk4::{Rk4Crossing, Rk4Sections};

use crate::State;
use crate::decimal::Decimal;
use crate::ensemble::down_rad;
use crate::error::{ParamError, ParamRule};
use crate::integrate::{IntegrationError, SolveError};
use crate::model::Model;
use std::f64::consts::PI;
use thiserror::Error;

/// Why a section could not be computed; each names the argument at fault.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum SectionError {
    /// A number that is NaN or infinite.
    #[error("{argument} must be a finite number (got {})", Decimal(*.value))]
    NotFinite {
        /// `energy`, `theta_b`, `p_b`, …
        argument: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// An energy at which link A cannot pass through down.
    #[error(
        "energy must be above {} J, the least energy at which link A passes through down (got {} J)",
        Decimal(*.least_j),
        Decimal(*.energy_j)
    )]
    EnergyTooLow {
        /// Asked for, J.
        energy_j: f64,
        /// The section's least potential, J.
        least_j: f64,
    },
    /// A point `(θb, p_b)` that the energy does not reach.
    #[error(
        "(theta_b, p_b) = ({} rad, {} J·s) is not on the section at {} J: |p_b| must be below {} J·s there",
        Decimal(*.theta_b_rad),
        Decimal(*.p_b),
        Decimal(*.energy_j),
        Decimal(*.p_b_limit)
    )]
    NotAllowed {
        /// θb from down, rad.
        theta_b_rad: f64,
        /// p_b, J·s.
        p_b: f64,
        /// E, J.
        energy_j: f64,
        /// The largest |p_b| at that θb (0 where the potential alone is above E), J·s.
        p_b_limit: f64,
    },
    /// Damping spends the energy that fixes the section.
    #[error("the section needs an undamped pendulum (got c_a = {}, c_b = {})", Decimal(*.c_a), Decimal(*.c_b))]
    Damped {
        /// N·m·s/rad.
        c_a: f64,
        /// N·m·s/rad.
        c_b: f64,
    },
    /// A count or setting that broke its rule (`orbits`, `crossings`, `dt`, `max_duration`, …).
    #[error(transparent)]
    Setting(#[from] ParamError),
    /// The integrator failed part-way through an orbit.
    #[error("orbit {orbit}: {error}")]
    Integration {
        /// The orbit, from zero.
        orbit: usize,
        /// What failed.
        error: IntegrationError,
    },
}

impl SectionError {
    /// A [`SolveError`] of orbit `orbit`, as a section error.
    fn of_solve(orbit: usize, error: SolveError) -> Self {
        match error {
            SolveError::Setting(error) => Self::Setting(error),
            SolveError::State(error) => Self::NotFinite {
                argument: error.field,
                value: error.value,
            },
            SolveError::Integration(error) => Self::Integration { orbit, error },
        }
    }
}

/// Checks `value` is finite, naming `argument` if not.
fn finite(argument: &'static str, value: f64) -> Result<f64, SectionError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SectionError::NotFinite { argument, value })
    }
}

/// Checks a count is at least one, naming `argument` if not.
pub(crate) fn at_least_one(argument: &'static str, count: usize) -> Result<(), SectionError> {
    if count == 0 {
        return Err(SectionError::Setting(ParamError {
            field: argument,
            rule: ParamRule::BelowMinimum {
                minimum: 1,
                got: count,
            },
        }));
    }
    Ok(())
}

/// `angle` wrapped to (−π, π], rad.
pub fn wrap_rad(angle_rad: f64) -> f64 {
    let turned = angle_rad.rem_euclid(2.0 * PI);
    if turned > PI {
        turned - 2.0 * PI
    } else {
        turned
    }
}

/// A point of the section: link B's angle from down and its conjugate momentum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionPoint {
    /// φb = θb − δ, wrapped to (−π, π], rad.
    pub theta_b_rad: f64,
    /// p_b = M₃₄·ωa + M₄₄·ωb, J·s.
    pub p_b: f64,
}

/// One pass of an orbit through the section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// When, s from the orbit's start.
    pub t_secs: f64,
    /// Where on the section.
    pub point: SectionPoint,
    /// The full state there (θa absolute, = δ + 2πn to the integrator's accuracy).
    pub state: State,
}

/// An orbit's passes through the section after its start, and its `λ_T`.
#[derive(Clone, Debug, PartialEq)]
pub struct Orbit {
    /// The seed it started from (on the section, at `t = 0`; not among `crossings`).
    pub start: SectionPoint,
    /// Its crossings, in time order.
    pub crossings: Vec<Crossing>,
    /// `T`, s: the time it ran (its last crossing's, or the duration limit).
    pub duration_secs: f64,
    /// λ_T over `T`, s⁻¹.
    pub lyapunov_per_sec: f64,
}

/// The surface of section at one energy of one (undamped) model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    model: Model,
    energy_j: f64,
    down_rad: f64,
    /// `G = |g|`, m/s².
    gravity: f64,
    /// `q_a = m_a x_a + m_b x_p`, `q_b = m_b x_b`, kg·m.
    q_a: f64,
    q_b: f64,
    /// `M₃₃`, `M₄₄` and the amplitude `m_b x_p x_b` of `M₃₄`, kg·m².
    m_aa: f64,
    m_bb: f64,
    k_ab: f64,
}

impl Section {
    /// The section of `model` at `energy_j`; refuses damping, a non-finite energy and one at
    /// or below [`Self::least_energy_j`].
    pub fn new(model: &Model, energy_j: f64) -> Result<Self, SectionError> {
        let damping = model.damping();
        if damping.c_a != 0.0 || damping.c_b != 0.0 {
            return Err(SectionError::Damped {
                c_a: damping.c_a,
                c_b: damping.c_b,
            });
        }
        finite("energy", energy_j)?;
        let params = model.params();
        let section = Self {
            model: *model,
            energy_j,
            down_rad: down_rad(params.gravity()),
            gravity: params.gravity().length(),
            q_a: params.m_a * params.x_a + params.m_b * params.x_p,
            q_b: params.m_b * params.x_b,
            m_aa: params.i_a
                + params.m_a * params.x_a * params.x_a
                + params.m_b * params.x_p * params.x_p,
            m_bb: params.i_b + params.m_b * params.x_b * params.x_b,
            k_ab: params.m_b * params.x_p * params.x_b,
        };
        let least_j = section.least_potential_j();
        if energy_j <= least_j {
            return Err(SectionError::EnergyTooLow { energy_j, least_j });
        }
        Ok(section)
    }

    /// The least energy of the section of `model`, J: `V` at `φa = 0` is `−G·(q_a + q_b·cos φb)`,
    /// least `−G·(q_a + |q_b|)` (the potential's minimum when `q_a > 0`, as for any link A whose
    /// centre of mass is past O). A section exists only above it.
    pub fn least_energy_j(model: &Model) -> f64 {
        let params = model.params();
        let q_a = params.m_a * params.x_a + params.m_b * params.x_p;
        let q_b = params.m_b * params.x_b;
        -params.gravity().length() * (q_a + q_b.abs())
    }

    fn least_potential_j(&self) -> f64 {
        -self.gravity * (self.q_a + self.q_b.abs())
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// E, J.
    pub fn energy_j(&self) -> f64 {
        self.energy_j
    }

    /// δ, rad: the direction of down the angles are measured from.
    pub fn down_rad(&self) -> f64 {
        self.down_rad
    }

    /// `V(φa = 0, φb)`, J.
    fn potential_on_surface_j(&self, theta_b_rad: f64) -> f64 {
        -self.gravity * (self.q_a + self.q_b * theta_b_rad.cos())
    }

    /// The largest `|p_b|` on the section at `φb = theta_b_rad`, J·s: `√(2·M₄₄·(E − V(0, φb)))`,
    /// or 0 where the potential alone is at or above E.
    pub fn p_b_limit(&self, theta_b_rad: f64) -> f64 {
        let above = self.energy_j - self.potential_on_surface_j(theta_b_rad);
        (2.0 * self.m_bb * above.max(0.0)).sqrt()
    }

    /// The state on the surface at `point`: `θa = δ`, `θb = δ + φb`, `ωa > 0` and `ωb` from
    /// `E` and `p_b` (see the module's equations). Refuses a point the energy does not reach.
    pub fn state_at(&self, point: SectionPoint) -> Result<State, SectionError> {
        let SectionPoint { theta_b_rad, p_b } = point;
        finite("theta_b", theta_b_rad)?;
        finite("p_b", p_b)?;
        let m_ab = self.k_ab * theta_b_rad.cos();
        let kinetic_a_j = self.energy_j
            - self.potential_on_surface_j(theta_b_rad)
            - p_b * p_b / (2.0 * self.m_bb);
        if kinetic_a_j.is_nan() || kinetic_a_j <= 0.0 {
            return Err(SectionError::NotAllowed {
                theta_b_rad,
                p_b,
                energy_j: self.energy_j,
                p_b_limit: self.p_b_limit(theta_b_rad),
            });
        }
        // M₃₃ − M₃₄²/M₄₄ = det M / M₄₄ > 0 for every valid model.
        let reduced_m_aa = self.m_aa - m_ab * m_ab / self.m_bb;
        let omega_a = (2.0 * kinetic_a_j / reduced_m_aa).sqrt();
        let omega_b = (p_b - m_ab * omega_a) / self.m_bb;
        Ok([self.down_rad, self.down_rad + theta_b_rad, omega_a, omega_b])
    }

    /// `p_b = M₃₄·ωa + M₄₄·ωb` of any state, J·s.
    pub fn p_b(&self, state: &State) -> f64 {
        let m_ab = self.k_ab * (state[0] - state[1]).cos();
        m_ab * state[2] + self.m_bb * state[3]
    }

    /// The section point of a state on the surface: `(θb − δ` wrapped, `p_b)`.
    pub fn point_of(&self, state: &State) -> SectionPoint {
        SectionPoint {
            theta_b_rad: wrap_rad(state[1] - self.down_rad),
            p_b: self.p_b(state),
        }
    }

    /// φa of a state, unwrapped, rad.
    fn phi_a(&self, state: &State) -> f64 {
        state[0] - self.down_rad
    }

    /// How many whole turns `φa` has made, `⌊φa/2π⌋`: it rises by one as a step crosses the
    /// surface forwards.
    fn turns(&self, state: &State) -> f64 {
        (self.phi_a(state) / (2.0 * PI)).floor()
    }

    /// The energy the errors are measured against, J: `max(|E|, G·(|q_a| + |q_b|))`.
    pub fn energy_scale_j(&self) -> f64 {
        self.energy_j
            .abs()
            .max(self.gravity * (self.q_a.abs() + self.q_b.abs()))
    }

    /// `|E(state) − E|` relative to [`Self::energy_scale_j`].
    pub fn energy_error(&self, state: &State) -> f64 {
        (self.model.energy(state) - self.energy_j).abs() / self.energy_scale_j()
    }

    /// Where on the section link B can be: `(φc, w)`, the φb of the lowest potential (0, or π
    /// for `q_b < 0`) and the half-width around it where `V(0, φb) < E` (π where it is
    /// everywhere), rad.
    pub fn theta_b_reach_rad(&self) -> (f64, f64) {
        let centre_rad = if self.q_b < 0.0 { PI } else { 0.0 };
        let half_width_rad = if self.gravity * self.q_b.abs() > 0.0 {
            // V(0, φb) < E ⇔ cos(φb − φc) > −(E + G·q_a)/(G·|q_b|).
            let least_cos =
                -(self.energy_j + self.gravity * self.q_a) / (self.gravity * self.q_b.abs());
            if least_cos <= -1.0 {
                PI
            } else {
                least_cos.acos()
            }
        } else {
            PI
        };
        (centre_rad, half_width_rad)
    }

    /// The largest `|p_b|` anywhere on the section, J·s.
    pub fn p_b_max(&self) -> f64 {
        self.p_b_limit(self.theta_b_reach_rad().0)
    }

    /// What a picture of the section shows: `(θb range, p_b range)`, rad from down and J·s.
    /// Links confined near down get a window round their reach, else the whole circle; p_b a
    /// little past its largest, so the boundary shows.
    pub fn plot_window(&self) -> ([f64; 2], [f64; 2]) {
        let (centre_rad, half_rad) = self.theta_b_reach_rad();
        let theta_b_rad = if centre_rad == 0.0 && half_rad < 0.8 * PI {
            let half = (1.08 * half_rad).min(PI);
            [-half, half]
        } else {
            [-PI, PI]
        };
        let p = 1.06 * self.p_b_max();
        (theta_b_rad, [-p, p])
    }

    /// `orbits` seeds spread over the region of the section the energy allows, deterministic:
    /// the R2 low-discrepancy sequence (Roberts, the plastic number's powers) over the box
    /// `[φc − w, φc + w] × [−P, P]` that holds the region (φc the lowest potential's φb, w the
    /// half-width where `V(0, φb) < E`, P the largest `p_b`), each kept if the energy allows it
    /// with a margin, so seeds fill the region at an even density.
    pub fn seeds(&self, orbits: usize) -> Result<Vec<SectionPoint>, SectionError> {
        at_least_one("orbits", orbits)?;
        let (centre_rad, half_width_rad) = self.theta_b_reach_rad();
        let p_max = self.p_b_limit(centre_rad);
        // 1/g and 1/g² for g the plastic number, the root of x³ = x + 1.
        const PLASTIC: f64 = 1.324_717_957_244_746;
        let (a1, a2) = (1.0 / PLASTIC, 1.0 / (PLASTIC * PLASTIC));
        let mut seeds = Vec::with_capacity(orbits);
        let mut n = 0_u64;
        while seeds.len() < orbits {
            n += 1;
            #[allow(clippy::cast_precision_loss)] // far below 2^52 draws
            let k = n as f64;
            let (u, v) = ((0.5 + a1 * k).fract(), (0.5 + a2 * k).fract());
            let theta_b_rad = wrap_rad(centre_rad + half_width_rad * (2.0 * u - 1.0));
            let p_b = p_max * (2.0 * v - 1.0);
            // A seed right at the boundary would start with ωa ≈ 0, tangent to the surface.
            if p_b.abs() < 0.999 * self.p_b_limit(theta_b_rad) {
                seeds.push(SectionPoint { theta_b_rad, p_b });
            }
        }
        Ok(seeds)
    }
}
