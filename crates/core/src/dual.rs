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

/// `value + Σ tangent[j]·εⱼ`: a number and its derivatives along `N` directions. `S` is the
/// number type of both parts: `f64` for one start, or a lane type ([`crate::lanes`]) for
/// several starts stepped in lock-step, each lane carrying its own value and tangent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize, S = f64> {
    /// The number itself.
    pub value: S,
    /// Its derivative along each of the `N` directions.
    pub tangent: [S; N],
}

impl<const N: usize, S: Real> Dual<N, S> {
    /// A value with the given derivatives.
    #[inline(always)]
    pub fn new(value: S, tangent: [S; N]) -> Self {
        Self { value, tangent }
    }

    /// A constant: every derivative zero.
    #[inline(always)]
    pub fn constant(value: S) -> Self {
        Self::new(value, std::array::from_fn(|_| S::splat(0.0)))
    }

    /// `self` with each tangent component `d` replaced by `df·d`: the chain rule for a
    /// function of one argument whose derivative at `self.value` is `df`.
    #[inline(always)]
    fn chain(self, value: S, df: S) -> Self {
        // `from_fn`, not `map`, which is not always inlined: a call out of a caller compiled
        // for AVX2 (the ensemble's widest lanes) runs on the baseline's registers.
        Self::new(value, std::array::from_fn(|j| df * self.tangent[j]))
    }
}

impl<const N: usize, S: Real> Add for Dual<N, S> {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        Self::new(
            self.value + other.value,
            std::array::from_fn(|j| self.tangent[j] + other.tangent[j]),
        )
    }
}

impl<const N: usize, S: Real> Sub for Dual<N, S> {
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
impl<const N: usize, S: Real> Mul for Dual<N, S> {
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
impl<const N: usize, S: Real> Div for Dual<N, S> {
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

impl<const N: usize, S: Real> Neg for Dual<N, S> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.value, std::array::from_fn(|j| -self.tangent[j]))
    }
}

/// As many numbers per value as `S`: the lane methods mirror `S`'s on the value part.
impl<const N: usize, S: Real> Real for Dual<N, S> {
    const EPSILON: f64 = S::EPSILON;
    const LANES: usize = S::LANES;
    type Mask = S::Mask;

    #[inline(always)]
    fn splat(value: f64) -> Self {
        Self::constant(S::splat(value))
    }
    /// `sin′ = cos`, `cos′ = −sin`.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (sin, cos) = self.value.sin_cos();
        (self.chain(sin, cos), self.chain(cos, -sin))
    }
    /// Both values through `S`'s own pair kernel, so they match it bit for bit.
    #[inline(always)]
    fn sin_cos_pair(x: [Self; 2]) -> ([Self; 2], [Self; 2]) {
        let (sin, cos) = S::sin_cos_pair([x[0].value, x[1].value]);
        (
            [x[0].chain(sin[0], cos[0]), x[1].chain(sin[1], cos[1])],
            [x[0].chain(cos[0], -sin[0]), x[1].chain(cos[1], -sin[1])],
        )
    }
    /// `|x|′ = sign(x)·x′`, taking the sign of zero (and of NaN) as `+1` (`|x|` has no
    /// derivative at 0).
    #[inline(always)]
    fn abs(self) -> Self {
        let sign = S::select(self.value.lt(S::splat(0.0)), S::splat(-1.0), S::splat(1.0));
        self.chain(self.value.abs(), sign)
    }
    /// The largest of `|value|` and every `|tangent|`, over the lanes: an iteration
    /// (Gauss–Legendre's stages) has converged only when its derivatives have too.
    #[inline(always)]
    fn max_abs(self) -> f64 {
        // `f64::max` skips a NaN operand, as the lanes do.
        self.tangent
            .iter()
            .fold(self.value.max_abs(), |acc, d| acc.max(d.max_abs()))
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        self.value.all_finite() && self.tangent.iter().all(|d| d.all_finite())
    }
    /// A constant from the first values.
    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        Self::constant(S::load(values))
    }
    /// The value; the tangent is not stored.
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        self.value.store(out);
    }
    #[inline(always)]
    fn lt(self, other: Self) -> S::Mask {
        self.value.lt(other.value)
    }
    #[inline(always)]
    fn select(mask: S::Mask, a: Self, b: Self) -> Self {
        Self::new(
            S::select(mask, a.value, b.value),
            std::array::from_fn(|j| S::select(mask, a.tangent[j], b.tangent[j])),
        )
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
        let (a, b): (Dual<1>, Dual<1>) = (Dual::new(1.0, [5.0]), Dual::new(2.0, [-9.0]));
        assert!(a.lt(b) && !b.lt(a));
        assert_eq!(Dual::select(false, a, b), b);
        assert_eq!(b.max_abs(), 9.0);
        assert!(!Dual::new(0.0, [f64::NAN]).all_finite());
        let mut out = [0.0];
        Dual::<1>::load(&[4.5]).store(&mut out);
        assert_eq!(out, [4.5]);
    }

    #[test]
    fn over_lanes_each_lane_is_its_own_dual_number() {
        use crate::lanes::F64x4;
        let xs = [-2.0, 0.0, 0.7, 3.0];
        let lanes = Dual::<1, F64x4>::new(F64x4::from_array(xs), [F64x4::splat(1.0)]);
        let f = |u: Dual<1, F64x4>| (u * u).sin_cos().0 / (u.abs() + Dual::splat(1.0));
        let g = |u: Dual<1>| (u * u).sin_cos().0 / (u.abs() + Dual::splat(1.0));
        let out = f(lanes);
        for (lane, x) in xs.into_iter().enumerate() {
            let one = g(variable(x));
            assert_eq!(out.value.to_array()[lane], one.value, "lane {lane}");
            assert_eq!(
                out.tangent[0].to_array()[lane],
                one.tangent[0],
                "lane {lane}"
            );
        }
        let chosen = Dual::select(lanes.lt(Dual::splat(0.5)), Dual::splat(9.0), lanes);
        assert_eq!(chosen.value.to_array(), [9.0, 9.0, 0.7, 3.0]);
        assert_eq!(chosen.tangent[0].to_array(), [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(lanes.max_abs(), 3.0);
    }
}
