//! A hand holding one point of the pendulum: the point is pulled toward a moving target by
//! a critically damped spring acting in the point's own operational space, so it follows the
//! target with the same time constant whatever the links weigh, while the rest of the
//! pendulum keeps swinging. Letting go leaves the pendulum with the velocity it has, which is
//! the hand's.
//!
//! For a point `r(θa, θb)` with Jacobian `J = [∂r/∂θa ∂r/∂θb]` (2×2), the hand asks for the
//! point acceleration `a* = ω_n²·(r* − r) + 2ζω_n·(v* − J·ω)` and applies the generalised
//! forces `Q = Jᵀ·Λ·a*`, where `Λ = (J·M₂⁻¹·Jᵀ + ε·I)⁻¹` is the point's effective mass
//! (regularised by `ε`, relative to its trace, so aligned links stay finite).

use crate::State;
use crate::integrate::Rhs;
use crate::model::Model;
use crate::params::Params;
use glam::{DMat2, DVec2};

/// Natural frequency of the hand's spring, rad/s: a 17 ms time constant, slow enough for
/// 0.5 ms sub-steps (ω_n·h = 0.03), stiff enough that gravity sags the held point by only
/// about `g/ω_n²` ≈ 3 mm.
pub const GRAB_NATURAL_FREQUENCY_RAD_PER_S: f64 = 60.0;

/// Damping ratio of the hand's spring: critical, so the point settles without ringing.
pub const GRAB_DAMPING_RATIO: f64 = 1.0;

/// Regularisation of the effective mass, relative to the trace of `J·M₂⁻¹·Jᵀ`.
const EFFECTIVE_MASS_REGULARISATION: f64 = 1e-2;

/// Which point of the pendulum is held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GrabPoint {
    /// a′, the outer end of link A.
    AEnd,
    /// b′, the outer end of link B.
    BEnd,
    /// A point of link A, `s_m` along Â from O.
    LinkA {
        /// Distance from O along Â, m.
        s_m: f64,
    },
    /// A point of link B, `s_m` along B̂ from p.
    LinkB {
        /// Distance from p along B̂, m.
        s_m: f64,
    },
}

impl GrabPoint {
    /// The name the bindings use: `a_end`, `b_end`, `link_a`, `link_b`.
    pub fn name(self) -> &'static str {
        match self {
            Self::AEnd => "a_end",
            Self::BEnd => "b_end",
            Self::LinkA { .. } => "link_a",
            Self::LinkB { .. } => "link_b",
        }
    }

    /// `(on link B, distance along the link from its pivot)`, m.
    fn link_offset(self, params: &Params) -> (bool, f64) {
        match self {
            Self::AEnd => (false, params.x_a + 0.5 * params.l_a),
            Self::BEnd => (true, params.x_b + 0.5 * params.l_b),
            Self::LinkA { s_m } => (false, s_m),
            Self::LinkB { s_m } => (true, s_m),
        }
    }

    /// The point's position `r` and Jacobian `J` (columns `∂r/∂θa`, `∂r/∂θb`) at `x`.
    pub fn kinematics(self, params: &Params, x: &State) -> (DVec2, DMat2) {
        let (on_b, s_m) = self.link_offset(params);
        let (sin_a, cos_a) = x[0].sin_cos();
        let (a_hat, a_perp) = (DVec2::new(cos_a, sin_a), DVec2::new(-sin_a, cos_a));
        if on_b {
            let (sin_b, cos_b) = x[1].sin_cos();
            let (b_hat, b_perp) = (DVec2::new(cos_b, sin_b), DVec2::new(-sin_b, cos_b));
            let r = params.x_p * a_hat + s_m * b_hat;
            (r, DMat2::from_cols(params.x_p * a_perp, s_m * b_perp))
        } else {
            (s_m * a_hat, DMat2::from_cols(s_m * a_perp, DVec2::ZERO))
        }
    }
}

impl GrabPoint {
    /// The link angles `(θa, θb)` that put this point at `target_m`, or, out of reach, at the
    /// reachable point nearest it (the links stretched or folded toward it): inverse
    /// kinematics from the pose `x`. Of the two solutions for a point of link B, the one
    /// nearer `x`'s angles is taken, so a small move of the target never flips the elbow; for
    /// a point of link A, θb stays. Angles come back within π of `x`'s, so they do not jump
    /// by turns. `target_m` must be finite.
    pub fn pose_toward(self, params: &Params, x: &State, target_m: DVec2) -> [f64; 2] {
        let [theta_a_0, theta_b_0, ..] = *x;
        let (on_b, s_m) = self.link_offset(params);
        // The pivot p itself is a point of link A at x_p.
        let (on_b, s_m) = if on_b && s_m == 0.0 {
            (false, params.x_p)
        } else {
            (on_b, s_m)
        };
        let near = |angle_rad: f64, old_rad: f64| old_rad + wrap_rad(angle_rad - old_rad);
        if !on_b {
            // A circle of radius |s| about O: point Â (or −Â for s < 0) at the target.
            let toward = target_m * s_m.signum();
            if s_m == 0.0 || toward == DVec2::ZERO {
                return [theta_a_0, theta_b_0];
            }
            return [near(toward.y.atan2(toward.x), theta_a_0), theta_b_0];
        }
        // Two links from O: x_p along Â, then |s| along û = sign(s)·B̂. Reachable: the
        // annulus |x_p − |s|| ≤ d ≤ x_p + |s|.
        let (l_1, l_2) = (params.x_p, s_m.abs());
        let (r_0, _) = self.kinematics(params, x);
        let distance_m = target_m.length();
        let direction = if distance_m > 0.0 {
            target_m / distance_m
        } else {
            r_0.normalize_or(DVec2::new(theta_a_0.cos(), theta_a_0.sin()))
        };
        // max/min, not clamp: clamp's check of its bounds would panic on a NaN one, and its
        // message brings std's float formatting into the wasm.
        let reach_m = distance_m.max((l_1 - l_2).abs()).min(l_1 + l_2);
        let reached_m = reach_m * direction;
        let psi_rad = direction.y.atan2(direction.x);
        // Law of cosines at O: the angle between Â and the target.
        let alpha_rad = if reach_m > 0.0 {
            ((l_1 * l_1 + reach_m * reach_m - l_2 * l_2) / (2.0 * l_1 * reach_m))
                .clamp(-1.0, 1.0)
                .acos()
        } else {
            // |s| = x_p and the target at O: any θa folds the point onto O; keep θa.
            psi_rad - theta_a_0
        };
        let b_offset_rad = if s_m < 0.0 { std::f64::consts::PI } else { 0.0 };
        let solution = |theta_a_rad: f64| {
            let theta_a_rad = near(theta_a_rad, theta_a_0);
            let along_b = reached_m - l_1 * DVec2::new(theta_a_rad.cos(), theta_a_rad.sin());
            let theta_b_rad = near(along_b.y.atan2(along_b.x) - b_offset_rad, theta_b_0);
            [theta_a_rad, theta_b_rad]
        };
        let (first, second) = (solution(psi_rad + alpha_rad), solution(psi_rad - alpha_rad));
        let moved = |[a, b]: [f64; 2]| (a - theta_a_0).powi(2) + (b - theta_b_0).powi(2);
        if moved(second) < moved(first) {
            second
        } else {
            first
        }
    }
}

/// `angle_rad` wrapped into [−π, π).
fn wrap_rad(angle_rad: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (angle_rad + PI).rem_euclid(TAU) - PI
}

/// Finds what a press at `position_m` within `radius_m` holds: the nearer link end first
/// (b′ wins a tie), else the nearer link body; `None` when the press is on the background.
pub fn pick(model: &Model, x: &State, position_m: DVec2, radius_m: f64) -> Option<GrabPoint> {
    if !(position_m.is_finite() && radius_m.is_finite() && radius_m > 0.0) {
        return None;
    }
    let points = model.points(x);
    let ends = [
        (GrabPoint::BEnd, points.b_end),
        (GrabPoint::AEnd, points.a_end),
    ];
    let nearest_end = ends
        .into_iter()
        .map(|(grab, at)| (grab, at.distance(position_m)))
        .filter(|&(_, distance)| distance <= radius_m)
        .min_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((grab, _)) = nearest_end {
        return Some(grab);
    }
    let links = [
        (true, points.pivot_p, points.b_start, points.b_end),
        (false, DVec2::ZERO, points.a_start, points.a_end),
    ];
    links
        .into_iter()
        .filter_map(|(on_b, pivot, start, end)| {
            let axis = (end - start).normalize_or_zero();
            let along_m = (position_m - start)
                .dot(axis)
                .max(0.0)
                .min(start.distance(end));
            let closest = start + along_m * axis;
            let distance = closest.distance(position_m);
            let s_m = (closest - pivot).dot(axis);
            let grab = if on_b {
                GrabPoint::LinkB { s_m }
            } else {
                GrabPoint::LinkA { s_m }
            };
            (distance <= radius_m).then_some((grab, distance))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(grab, _)| grab)
}

/// Where the hand is: the target point and its velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hand {
    /// What is held.
    pub point: GrabPoint,
    /// Where the hand is, m.
    pub target_m: DVec2,
    /// How fast the hand moves, m/s.
    pub target_velocity_mps: DVec2,
}

/// The model with a hand holding one of its points: the right-hand side stepped while held.
#[derive(Clone, Copy, Debug)]
pub struct HeldModel<'a> {
    /// The free pendulum.
    pub model: &'a Model,
    /// The hand, at this sub-step.
    pub hand: Hand,
}

impl HeldModel<'_> {
    /// The hand's generalised forces `Q = Jᵀ·Λ·a*` at `x`, N·m.
    pub fn hand_forces(&self, x: &State) -> [f64; 2] {
        let params = self.model.params();
        let (r, jacobian) = self.hand.point.kinematics(params, x);
        let omega = DVec2::new(x[2], x[3]);
        let velocity = jacobian * omega;
        let omega_n = GRAB_NATURAL_FREQUENCY_RAD_PER_S;
        let wanted_acceleration = omega_n * omega_n * (self.hand.target_m - r)
            + 2.0 * GRAB_DAMPING_RATIO * omega_n * (self.hand.target_velocity_mps - velocity);
        let [[m_aa, m_ab], [_, m_bb]] = self.model.speed_mass_matrix(x);
        let mass_inverse =
            DMat2::from_cols(DVec2::new(m_aa, m_ab), DVec2::new(m_ab, m_bb)).inverse();
        let mobility = jacobian * mass_inverse * jacobian.transpose();
        let epsilon = EFFECTIVE_MASS_REGULARISATION * (mobility.x_axis.x + mobility.y_axis.y);
        let effective_mass = (mobility + DMat2::from_diagonal(DVec2::splat(epsilon))).inverse();
        let q = jacobian.transpose() * (effective_mass * wanted_acceleration);
        [q.x, q.y]
    }
}

impl HeldModel<'_> {
    /// Power of the hand at `x`, W: `Q·ω`, its generalised forces dotted with `(ωa, ωb)`.
    pub fn hand_power(&self, x: &State) -> f64 {
        let [q_a, q_b] = self.hand_forces(x);
        q_a * x[2] + q_b * x[3]
    }
}

impl Rhs for HeldModel<'_> {
    #[inline]
    fn eval(&self, x: &State) -> State {
        self.model.derivative_with_forces(x, self.hand_forces(x))
    }
}
