//! The seed's eleven constants, its initial state and scenario, and their validation.

use crate::error::{ParamError, ParamRule, StateError};
use crate::{STATE_NAMES, State};
use glam::DVec2;

/// The model constants, named and defaulted exactly as in the seed notebook (SI units).
///
/// Link A turns about the fixed pivot O; link B turns about the pivot p, which sits `x_p`
/// along link A. Each link's inertia is about its own centre of gravity (CG).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct Params {
    /// l_a: length of link A, m.
    pub l_a: f64,
    /// l_b: length of link B, m.
    pub l_b: f64,
    /// m_a: mass of link A, kg.
    pub m_a: f64,
    /// m_b: mass of link B, kg.
    pub m_b: f64,
    /// I_a: inertia of link A about its CG, kg·m².
    #[cfg_attr(feature = "serde", serde(rename = "I_a"))]
    pub i_a: f64,
    /// I_b: inertia of link B about its CG, kg·m².
    #[cfg_attr(feature = "serde", serde(rename = "I_b"))]
    pub i_b: f64,
    /// x_a: distance from O to CG a along A, m.
    pub x_a: f64,
    /// x_b: distance from p to CG b along B, m.
    pub x_b: f64,
    /// x_p: distance from O to the second pivot p along A, m.
    pub x_p: f64,
    /// g_x: gravity along the inertial x axis, m/s².
    pub g_x: f64,
    /// g_y: gravity along the inertial y axis, m/s² (y up, so Earth is −9.8).
    pub g_y: f64,
}

impl Params {
    /// The seed notebook's `constants` dictionary.
    pub const SEED: Self = Self {
        l_a: 0.2,
        l_b: 0.15,
        m_a: 0.1,
        m_b: 0.1,
        i_a: 5e-6,
        i_b: 5e-6,
        x_a: 0.1,
        x_b: 0.075,
        x_p: 0.2,
        g_x: 0.0,
        g_y: -9.8,
    };

    /// Names of every field, in declaration order, as spelled in parameter files.
    pub const FIELD_NAMES: [&'static str; 11] = [
        "l_a", "l_b", "m_a", "m_b", "I_a", "I_b", "x_a", "x_b", "x_p", "g_x", "g_y",
    ];

    /// Gravity as a vector in the inertial frame, m/s².
    pub fn gravity(&self) -> DVec2 {
        DVec2::new(self.g_x, self.g_y)
    }

    /// Every field with its name, in [`Self::FIELD_NAMES`] order.
    pub fn fields(&self) -> [(&'static str, f64); 11] {
        let values = [
            self.l_a, self.l_b, self.m_a, self.m_b, self.i_a, self.i_b, self.x_a, self.x_b,
            self.x_p, self.g_x, self.g_y,
        ];
        std::array::from_fn(|i| (Self::FIELD_NAMES[i], values[i]))
    }

    /// The field named `name` (spelled as in [`Self::FIELD_NAMES`]), to set it by name.
    pub fn field_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "l_a" => &mut self.l_a,
            "l_b" => &mut self.l_b,
            "m_a" => &mut self.m_a,
            "m_b" => &mut self.m_b,
            "I_a" => &mut self.i_a,
            "I_b" => &mut self.i_b,
            "x_a" => &mut self.x_a,
            "x_b" => &mut self.x_b,
            "x_p" => &mut self.x_p,
            "g_x" => &mut self.g_x,
            "g_y" => &mut self.g_y,
            _ => return None,
        })
    }

    /// Farthest any point of the links can be from O, m: link A's far end, or p plus link
    /// B's far end, whichever is farther.
    pub fn reach_m(&self) -> f64 {
        let a_far = (self.x_a - 0.5 * self.l_a)
            .abs()
            .max(self.x_a + 0.5 * self.l_a);
        let b_far = (self.x_b - 0.5 * self.l_b)
            .abs()
            .max(self.x_b + 0.5 * self.l_b);
        a_far.max(self.x_p + b_far)
    }

    /// Checks every rule; the first broken one is returned, naming its field.
    ///
    /// Rules: all finite; `l`, `m` > 0; `I` ≥ 0; `x_p` > 0; and the mass matrix positive
    /// definite at every angle. Its smallest determinant over all angles is
    /// `(I_a + m_a·x_a²)(I_b + m_b·x_b²) + m_b·x_p²·I_b`, so `I_b = x_b = 0` is rejected.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |field, rule| Err(ParamError { field, rule });
        for (field, value) in self.fields() {
            if !value.is_finite() {
                return err(field, ParamRule::NotFinite(value));
            }
        }
        for (field, value) in [
            ("l_a", self.l_a),
            ("l_b", self.l_b),
            ("m_a", self.m_a),
            ("m_b", self.m_b),
            ("x_p", self.x_p),
        ] {
            if value <= 0.0 {
                return err(field, ParamRule::NotPositive(value));
            }
        }
        for (field, value) in [("I_a", self.i_a), ("I_b", self.i_b)] {
            if value < 0.0 {
                return err(field, ParamRule::Negative(value));
            }
        }
        let inner_about_o = self.i_a + self.m_a * self.x_a * self.x_a;
        let outer_about_p = self.i_b + self.m_b * self.x_b * self.x_b;
        if outer_about_p <= 0.0 {
            return err("I_b", ParamRule::OuterLinkSingular);
        }
        let det_min = inner_about_o * outer_about_p + self.m_b * self.x_p * self.x_p * self.i_b;
        // Relative to the diagonal product, so the rule does not depend on the units chosen.
        // (All values are finite here, so plain comparisons are exact.)
        let diagonal = (inner_about_o + self.m_b * self.x_p * self.x_p) * outer_about_p;
        if det_min <= 1e-12 * diagonal {
            return err("I_b", ParamRule::SingularWhenAligned);
        }
        Ok(())
    }
}

impl Default for Params {
    fn default() -> Self {
        Self::SEED
    }
}

/// The seed's initial state: both links at 44°, at rest.
pub const SEED_INITIAL_STATE: State = [44f64.to_radians(), 44f64.to_radians(), 0.0, 0.0];

/// The seed's simulated time span, `solve_ivp(ode, [0, 1.75], …)`.
pub const SEED_DURATION_SECS: f64 = 1.75;

/// Checks that every state component is finite, naming the first that is not.
pub fn validate_state(state: &State) -> Result<(), StateError> {
    for (field, &value) in STATE_NAMES.iter().zip(state) {
        if !value.is_finite() {
            return Err(StateError { field, value });
        }
    }
    Ok(())
}
