//! The seed's equations of motion, derived by Kane's method, in closed form.
//!
//! Unit vectors of the link frames: `Â = (cos θa, sin θa)`, `B̂ = (cos θb, sin θb)`.
//! Points from O: `r_a = x_a·Â`, `r_p = x_p·Â`, `r_b = x_p·Â + x_b·B̂`, and the link ends
//! `a′ = r_a + (l_a/2)·Â`, `b′ = r_b + (l_b/2)·B̂`.
//!
//! With generalised speeds `ωa = θ̇a`, `ωb = θ̇b`, the partial velocities are
//! `∂v_a/∂ωa = x_a·Â⊥`, `∂v_b/∂ωa = x_p·Â⊥`, `∂v_b/∂ωb = x_b·B̂⊥` (`⊥`: rotated +90°), so
//! Kane's `F_r + F_r* = 0` gives `M·ẋ = F` with the state `x = (θa, θb, ωa, ωb)`:
//!
//! ```text
//!     ⎡1  0  0                        0                       ⎤
//! M = ⎢0  1  0                        0                       ⎥
//!     ⎢0  0  I_a + m_a x_a² + m_b x_p²  m_b x_p x_b cos(θa − θb) ⎥
//!     ⎣0  0  m_b x_p x_b cos(θa − θb)  I_b + m_b x_b²            ⎦
//!
//! F = ⎡ωa                                                                  ⎤
//!     ⎢ωb                                                                  ⎥
//!     ⎢(m_a x_a + m_b x_p)(g_y cos θa − g_x sin θa) + m_b x_p x_b ωb² sin(θb − θa) ⎥
//!     ⎣m_b x_b (g_y cos θb − g_x sin θb) − m_b x_p x_b ωa² sin(θb − θa)          ⎦
//! ```
//!
//! Optional viscous joint damping (not in the seed, zero by default) adds the generalised
//! forces `−c_a·ωa + c_b·(ωb − ωa)` and `−c_b·(ωb − ωa)` to the last two rows.

use crate::State;
use crate::error::{ParamError, ParamRule};
use crate::params::Params;
use crate::scalar::Real;
use glam::DVec2;

/// Viscous damping at the two joints, N·m·s/rad: `c_a` at O, `c_b` at p (on the relative rate).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointDamping {
    /// c_a: torque per rad/s of ωa at the fixed pivot O.
    pub c_a: f64,
    /// c_b: torque per rad/s of ωb − ωa at the pivot p.
    pub c_b: f64,
}

impl JointDamping {
    /// Checks both coefficients are finite and ≥ 0.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (field, value) in [("c_a", self.c_a), ("c_b", self.c_b)] {
            if !value.is_finite() {
                return Err(ParamError {
                    field,
                    rule: ParamRule::NotFinite(value),
                });
            }
            if value < 0.0 {
                return Err(ParamError {
                    field,
                    rule: ParamRule::Negative(value),
                });
            }
        }
        Ok(())
    }
}

/// Points of the pendulum in the inertial frame, m, from the fixed pivot O.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkPoints {
    /// The inner end of link A: `(x_a − l_a/2)·Â` (O itself for the seed's links).
    pub a_start: DVec2,
    /// a′: the outer end of link A.
    pub a_end: DVec2,
    /// p: the second pivot.
    pub pivot_p: DVec2,
    /// The inner end of link B: `r_p + (x_b − l_b/2)·B̂`.
    pub b_start: DVec2,
    /// b′: the outer end of link B, whose path is the rainbow trace.
    pub b_end: DVec2,
}

/// Validated parameters with the constant groups of the equations precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Model {
    params: Params,
    damping: JointDamping,
    /// `M₃₃ = I_a + m_a x_a² + m_b x_p²`.
    m_aa: f64,
    /// `M₄₄ = I_b + m_b x_b²`.
    m_bb: f64,
    /// `m_b x_p x_b`: amplitude of the coupling `M₃₄ = m_b x_p x_b cos(θa − θb)`.
    k_ab: f64,
    /// `m_a x_a + m_b x_p`: first moment of mass about O acting through link A.
    q_a: f64,
    /// `m_b x_b`: first moment of link B about p.
    q_b: f64,
}

impl Model {
    /// Validates `params` (see [`Params::validate`]) and builds the model, undamped.
    pub fn new(params: Params) -> Result<Self, ParamError> {
        params.validate()?;
        let Params {
            m_a,
            m_b,
            i_a,
            i_b,
            x_a,
            x_b,
            x_p,
            ..
        } = params;
        Ok(Self {
            params,
            damping: JointDamping::default(),
            m_aa: i_a + m_a * x_a * x_a + m_b * x_p * x_p,
            m_bb: i_b + m_b * x_b * x_b,
            k_ab: m_b * x_p * x_b,
            q_a: m_a * x_a + m_b * x_p,
            q_b: m_b * x_b,
        })
    }

    /// The parameters the model was built from (gravity as last set).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The pendulum's natural time unit, s: `τ = √(L/|g|)` with `L = m_aa/q_a`, the length of
    /// the simple pendulum that swings as link A does with link B's mass at its pivot (for two
    /// simple links of length l and equal masses, L = l: Heyl's `√(l/g)`). `None` without
    /// gravity.
    pub fn swing_time_secs(&self) -> Option<f64> {
        let g = self.params.gravity().length();
        (g > 0.0).then(|| (self.m_aa / (self.q_a * g)).sqrt())
    }

    /// Replaces gravity, m/s² in the inertial frame; rejects non-finite components.
    pub fn set_gravity(&mut self, gravity: DVec2) -> Result<(), ParamError> {
        for (field, value) in [("g_x", gravity.x), ("g_y", gravity.y)] {
            if !value.is_finite() {
                return Err(ParamError {
                    field,
                    rule: ParamRule::NotFinite(value),
                });
            }
        }
        self.params.g_x = gravity.x;
        self.params.g_y = gravity.y;
        Ok(())
    }

    /// The joint damping in use.
    pub fn damping(&self) -> JointDamping {
        self.damping
    }

    /// Sets the joint damping; rejects negative or non-finite coefficients.
    pub fn set_damping(&mut self, damping: JointDamping) -> Result<(), ParamError> {
        damping.validate()?;
        self.damping = damping;
        Ok(())
    }

    /// The full 4×4 mass matrix `M(x)` of `M·ẋ = F` (the seed's `kane.mass_matrix_full`).
    pub fn mass_matrix_full(&self, x: &State) -> [[f64; 4]; 4] {
        let [[m_aa, m_ab], [_, m_bb]] = self.speed_mass_matrix(x);
        [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, m_aa, m_ab],
            [0.0, 0.0, m_ab, m_bb],
        ]
    }

    /// The full forcing vector `F(x)` of `M·ẋ = F` (the seed's `kane.forcing_full`), damping included.
    pub fn forcing_full(&self, x: &State) -> State {
        let [theta_a, theta_b, omega_a, omega_b] = *x;
        let (sin_a, cos_a) = theta_a.sin_cos();
        let (sin_b, cos_b) = theta_b.sin_cos();
        let sin_ba = (theta_b - theta_a).sin();
        let [f_a, f_b] = self.speed_forcing(sin_a, cos_a, sin_b, cos_b, sin_ba, omega_a, omega_b);
        [omega_a, omega_b, f_a, f_b]
    }

    /// The last two rows of `F`, from the angles' sines and cosines.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the terms of one equation, passed as computed
    fn speed_forcing<S: Real>(
        &self,
        sin_a: S,
        cos_a: S,
        sin_b: S,
        cos_b: S,
        sin_ba: S,
        omega_a: S,
        omega_b: S,
    ) -> [S; 2] {
        let (g_x, g_y) = (S::splat(self.params.g_x), S::splat(self.params.g_y));
        let k_ab = S::splat(self.k_ab);
        let (c_a, c_b) = (S::splat(self.damping.c_a), S::splat(self.damping.c_b));
        let joint_p_torque = c_b * (omega_b - omega_a);
        let f_a = S::splat(self.q_a) * (g_y * cos_a - g_x * sin_a)
            + k_ab * omega_b * omega_b * sin_ba
            - c_a * omega_a
            + joint_p_torque;
        let f_b = S::splat(self.q_b) * (g_y * cos_b - g_x * sin_b)
            - k_ab * omega_a * omega_a * sin_ba
            - joint_p_torque;
        [f_a, f_b]
    }

    /// The state derivative `ẋ = M⁻¹·F`, the right-hand side every integrator steps.
    ///
    /// The lower 2×2 block is solved by Cramer's rule; `cos(θa − θb)` and `sin(θb − θa)` are
    /// formed from the angles' own sines and cosines, so one call costs two `sin_cos`.
    #[inline(always)]
    pub fn derivative<S: Real>(&self, x: &State<S>) -> State<S> {
        self.derivative_forced(x, None)
    }

    /// `ẋ = M⁻¹·(F + Q)` with extra generalised forces `Q = (Q_a, Q_b)`, N·m, on the two speed
    /// rows: how a hand holding a point of the pendulum acts (see [`crate::grab`]).
    pub fn derivative_with_forces(&self, x: &State, q: [f64; 2]) -> State {
        self.derivative_forced(x, Some(q))
    }

    /// Both of the above; `q` is known at each call site, so `None` costs nothing.
    #[inline(always)]
    fn derivative_forced<S: Real>(&self, x: &State<S>, q: Option<[S; 2]>) -> State<S> {
        let [theta_a, theta_b, omega_a, omega_b] = *x;
        let ([sin_a, sin_b], [cos_a, cos_b]) = S::sin_cos_pair([theta_a, theta_b]);
        let cos_ab = cos_a * cos_b + sin_a * sin_b;
        let sin_ba = sin_b * cos_a - cos_b * sin_a;
        let [mut f_a, mut f_b] =
            self.speed_forcing(sin_a, cos_a, sin_b, cos_b, sin_ba, omega_a, omega_b);
        if let Some([q_a, q_b]) = q {
            f_a = f_a + q_a;
            f_b = f_b + q_b;
        }
        let (m_aa, m_bb) = (S::splat(self.m_aa), S::splat(self.m_bb));
        let m_ab = S::splat(self.k_ab) * cos_ab;
        let inv_det = S::splat(1.0) / (m_aa * m_bb - m_ab * m_ab);
        [
            omega_a,
            omega_b,
            (m_bb * f_a - m_ab * f_b) * inv_det,
            (m_aa * f_b - m_ab * f_a) * inv_det,
        ]
    }

    /// The lower 2×2 block of `M` at `x`: `[[M₃₃, M₃₄], [M₃₄, M₄₄]]`.
    pub fn speed_mass_matrix(&self, x: &State) -> [[f64; 2]; 2] {
        let m_ab = self.k_ab * (x[0] - x[1]).cos();
        [[self.m_aa, m_ab], [m_ab, self.m_bb]]
    }

    /// Kinetic energy `T = ½(M₃₃ωa² + 2M₃₄ωaωb + M₄₄ωb²)`, J.
    pub fn kinetic_energy(&self, x: &State) -> f64 {
        let [theta_a, theta_b, omega_a, omega_b] = *x;
        let m_ab = self.k_ab * (theta_a - theta_b).cos();
        0.5 * (self.m_aa * omega_a * omega_a
            + 2.0 * m_ab * omega_a * omega_b
            + self.m_bb * omega_b * omega_b)
    }

    /// Potential energy `V = −(m_a g·r_a + m_b g·r_b)`, J, zero with both CGs at O's height.
    pub fn potential_energy(&self, x: &State) -> f64 {
        let g = self.params.gravity();
        let (sin_a, cos_a) = x[0].sin_cos();
        let (sin_b, cos_b) = x[1].sin_cos();
        -(self.q_a * g.dot(DVec2::new(cos_a, sin_a)) + self.q_b * g.dot(DVec2::new(cos_b, sin_b)))
    }

    /// Power of the joint damping torques at `x`, W (≤ 0): `−c_a·ωa² − c_b·(ωb − ωa)²`, their
    /// generalised forces dotted with `(ωa, ωb)`.
    pub fn damping_power(&self, x: &State) -> f64 {
        let [_, _, omega_a, omega_b] = *x;
        let relative = omega_b - omega_a;
        -self.damping.c_a * omega_a * omega_a - self.damping.c_b * relative * relative
    }

    /// Total energy `E = T + V`, J; constant under constant gravity without damping.
    pub fn energy(&self, x: &State) -> f64 {
        self.kinetic_energy(x) + self.potential_energy(x)
    }

    /// The link ends `(a′, b′)`, m.
    pub fn ends(&self, x: &State) -> (DVec2, DVec2) {
        let points = self.points(x);
        (points.a_end, points.b_end)
    }

    /// Every drawn point of the pendulum, m.
    pub fn points(&self, x: &State) -> LinkPoints {
        let Params {
            l_a,
            l_b,
            x_a,
            x_b,
            x_p,
            ..
        } = self.params;
        let (sin_a, cos_a) = x[0].sin_cos();
        let (sin_b, cos_b) = x[1].sin_cos();
        let (a_hat, b_hat) = (DVec2::new(cos_a, sin_a), DVec2::new(cos_b, sin_b));
        let pivot_p = x_p * a_hat;
        LinkPoints {
            a_start: (x_a - 0.5 * l_a) * a_hat,
            a_end: (x_a + 0.5 * l_a) * a_hat,
            pivot_p,
            b_start: pivot_p + (x_b - 0.5 * l_b) * b_hat,
            b_end: pivot_p + (x_b + 0.5 * l_b) * b_hat,
        }
    }
}
