//! Dual numbers: a value with `N` tangent components, so that code generic over [`Real`]
//! computes its own directional derivatives as it runs (forward-mode differentiation).
//!
//! `Dual { value: x, tangent: [ẋ₁ … ẋ_N] }` stands for `x + Σ ẋⱼ·εⱼ` with `εᵢεⱼ = 0`; every
//! operation applies the chain rule to each tangent component. [`Model::derivative`] run on
//! `State<Dual<N>>` with `x = x₀ + Σ vⱼ·εⱼ` returns `f(x₀) + Σ (J(x₀)·vⱼ)·εⱼ`: the Jacobian
//! `J = ∂f/∂x` applied to `N` vectors at once, exact to round-off, with no hand-written
//! Jacobian and no finite differences.
//!
//! The value part is computed by exactly the operations `f64` code performs (the same
//! [`crate::trig`] kernel for `sin_cos`), so it equals the `f64` result bit for bit: a
//! tangent stepper steps the same trajectory as the plain one.
//!
//! [`Model::derivative`]: crate::Model::derivative

use crate::scalar::Real;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// `value + Σ tangent[j]·εⱼ`: a number and its derivatives along `N` directions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// The number itself.
    pub value: f64,
    /// Its derivative along each of the `N` directions.
    pub tangent: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// A value with the given derivatives.
    #[inline(always)]
    pub fn new(value: f64, tangent: [f64; N]) -> Self {
        Self { value, tangent }
    }

    /// A constant: every derivative zero.
    #[inline(always)]
    pub fn constant(value: f64) -> Self {
        Self::new(value, [0.0; N])
    }

    /// `self` with each tangent component `d` replaced by `df·d`: the chain rule for a
    /// function of one argument whose derivative at `self.value` is `df`.
    #[inline(always)]
    fn chain(self, value: f64, df: f64) -> Self {
        Self::new(value, self.tangent.map(|d| df * d))
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        Self::new(
            self.value + other.value,
            std::array::from_fn(|j| self.tangent[j] + other.tangent[j]),
        )
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        Self::new(
            self.value - other.value,
            std::array::from_fn(|j| self.tangent[j] - other.tangent[j]),
        )
    }
}

// The product and quotient rules use `+`, `−` and `*` on the parts by design.
#[allow(clippy::suspicious_arithmetic_impl)]
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    /// `(uv)′ = u′v + uv′`.
    #[inline(always)]
    fn mul(self, other: Self) -> Self {
        Self::new(
            self.value * other.value,
            std::array::from_fn(|j| self.tangent[j] * other.value + self.value * other.tangent[j]),
        )
    }
}

#[allow(clippy::suspicious_arithmetic_impl)]
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    /// `(u/v)′ = (u′ − (u/v)·v′)/v`.
    #[inline(always)]
    fn div(self, other: Self) -> Self {
        let quotient = self.value / other.value;
        Self::new(
            quotient,
            std::array::from_fn(|j| (self.tangent[j] - quotient * other.tangent[j]) / other.value),
        )
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.value, self.tangent.map(|d| -d))
    }
}

/// One number per value, as `f64`: the lane methods mirror `f64`'s on the value part.
impl<const N: usize> Real for Dual<N> {
    const EPSILON: f64 = f64::EPSILON;
    const LANES: usize = 1;
    type Mask = bool;

    #[inline(always)]
    fn splat(value: f64) -> Self {
        Self::constant(value)
    }
    /// `sin′ = cos`, `cos′ = −sin`.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (sin, cos) = crate::trig::sin_cos(self.value);
        (self.chain(sin, cos), self.chain(cos, -sin))
    }
    /// Both values through `f64`'s two-lane kernel, so they match it bit for bit.
    #[inline(always)]
    fn sin_cos_pair(x: [Self; 2]) -> ([Self; 2], [Self; 2]) {
        let (sin, cos) = crate::trig::sin_cos_lanes([x[0].value, x[1].value]);
        (
            [x[0].chain(sin[0], cos[0]), x[1].chain(sin[1], cos[1])],
            [x[0].chain(cos[0], -sin[0]), x[1].chain(cos[1], -sin[1])],
        )
    }
    /// `|x|′ = sign(x)·x′`, taking the sign of `+0` as `+1` (`|x|` has no derivative at 0).
    #[inline(always)]
    fn abs(self) -> Self {
        self.chain(self.value.abs(), self.value.signum())
    }
    /// The largest of `|value|` and every `|tangent|`: an iteration (Gauss–Legendre's stages)
    /// has converged only when its derivatives have too.
    #[inline(always)]
    fn max_abs(self) -> f64 {
        // `f64::max` skips a NaN operand, as `f64`'s lanes do.
        self.tangent
            .iter()
            .fold(self.value.abs(), |acc, d| acc.max(d.abs()))
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        self.value.is_finite() && self.tangent.iter().all(|d| d.is_finite())
    }
    /// A constant from the first value.
    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        Self::constant(values[0])
    }
    /// The value; the tangent is not stored.
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[0] = self.value;
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self.value < other.value
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask { a } else { b }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `x` as a variable along direction 0 of 1.
    fn variable(x: f64) -> Dual<1> {
        Dual::new(x, [1.0])
    }

    #[test]
    fn arithmetic_gives_the_exact_derivative_of_a_polynomial_and_a_quotient() {
        // f(x) = (3x² − x)/(x + 2): f′ = ((6x − 1)(x + 2) − (3x² − x))/(x + 2)².
        for x in [-1.5, 0.0, 0.25, 3.0] {
            let u = variable(x);
            let f = (Dual::splat(3.0) * u * u - u) / (u + Dual::splat(2.0));
            let exact = ((6.0 * x - 1.0) * (x + 2.0) - (3.0 * x * x - x)) / ((x + 2.0) * (x + 2.0));
            assert_eq!(f.value, (3.0 * x * x - x) / (x + 2.0));
            assert!((f.tangent[0] - exact).abs() <= 4.0 * f64::EPSILON * exact.abs().max(1.0));
            assert_eq!((-u).tangent, [-1.0]);
        }
    }

    #[test]
    fn sin_cos_and_abs_follow_their_derivative_rules() {
        for x in [-7.0, -0.3, 0.0, 1.0, 2.5] {
            let (sin, cos) = variable(x).sin_cos();
            let (sin_f64, cos_f64) = crate::trig::sin_cos(x);
            assert_eq!((sin.value, cos.value), (sin_f64, cos_f64));
            assert_eq!((sin.tangent[0], cos.tangent[0]), (cos_f64, -sin_f64));
            // The chain rule through sin(x²): 2x·cos(x²).
            let (sin_sq, _) = (variable(x) * variable(x)).sin_cos();
            assert_eq!(sin_sq.tangent[0], crate::trig::sin_cos(x * x).1 * (2.0 * x));
        }
        let pair = Dual::sin_cos_pair([variable(0.4), Dual::new(-2.0, [3.0])]);
        assert_eq!(pair.0[1].tangent[0], 3.0 * crate::trig::sin_cos(-2.0).1);
        assert_eq!(variable(-2.0).abs(), Dual::new(2.0, [-1.0]));
        assert_eq!(variable(2.0).abs(), Dual::new(2.0, [1.0]));
    }

    #[test]
    fn several_directions_are_carried_independently() {
        // f(x, y) = x·y + y/x at (2, 3): ∂f/∂x = y − y/x², ∂f/∂y = x + 1/x.
        let x = Dual::new(2.0, [1.0, 0.0]);
        let y = Dual::new(3.0, [0.0, 1.0]);
        let f = x * y + y / x;
        assert_eq!(f.value, 7.5);
        assert_eq!(f.tangent, [3.0 - 0.75, 2.5]);
    }

    #[test]
    fn lane_methods_mirror_f64_on_the_value() {
        let (a, b) = (Dual::new(1.0, [5.0]), Dual::new(2.0, [-9.0]));
        assert!(a.lt(b) && !b.lt(a));
        assert_eq!(Dual::select(false, a, b), b);
        assert_eq!(b.max_abs(), 9.0);
        assert!(!Dual::new(0.0, [f64::NAN]).all_finite());
        let mut out = [0.0];
        Dual::<1>::load(&[4.5]).store(&mut out);
        assert_eq!(out, [4.5]);
    }
}
