//! Typed errors for what a user can get wrong. Each names the field and the rule it broke.

use thiserror::Error;

use crate::Decimal;

/// The rule a parameter broke.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum ParamRule {
    /// NaN or infinite.
    #[error("must be a finite number (got {})", Decimal(*.0))]
    NotFinite(f64),
    /// Zero or negative where only a positive value is physical.
    #[error("must be > 0 (got {})", Decimal(*.0))]
    NotPositive(f64),
    /// Negative where zero is the smallest physical value.
    #[error("must be >= 0 (got {})", Decimal(*.0))]
    Negative(f64),
    /// A count below its minimum.
    #[error("must be at least {minimum} (got {got})")]
    BelowMinimum {
        /// Smallest allowed.
        minimum: usize,
        /// Given.
        got: usize,
    },
    /// A list of times that goes back.
    #[error("must be in increasing order")]
    NotIncreasing,
    /// The outer link has no inertia about its own pivot: `I_b + m_b·x_b² = 0`.
    #[error("gives a singular mass matrix: the outer link needs I_b > 0 or x_b != 0")]
    OuterLinkSingular,
    /// `M` loses rank when the links align: `(I_a + m_a·x_a²)·I_b = 0` with `I_b + m_b·x_b² > 0`.
    #[error(
        "gives a mass matrix that is singular when the links align: I_b and I_a + m_a*x_a^2 must not both be 0"
    )]
    SingularWhenAligned,
}

/// A parameter that failed validation; `field` is the seed's symbol (`"l_a"`, `"I_b"`, …).
#[derive(Clone, Copy, Debug, PartialEq, Error)]
#[error("{field} {rule}")]
pub struct ParamError {
    /// The parameter's name, spelled as in the seed and the JSON parameter files.
    pub field: &'static str,
    /// What was wrong with it.
    pub rule: ParamRule,
}

/// A state component that is not a finite number.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
#[error("{field} must be a finite number (got {value})", value = Decimal(*.value))]
pub struct StateError {
    /// `theta_a`, `theta_b`, `omega_a` or `omega_b`.
    pub field: &'static str,
    /// The rejected value.
    pub value: f64,
}
