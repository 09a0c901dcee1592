//! The number type the right-hand side and the fixed-step integrators are generic over, so the
//! same code steps one pendulum in `f64` or many at once in SIMD lanes (the lane types are in
//! [`crate::lanes`]). Monomorphised for `f64`, it costs nothing over plain `f64` code.
//!
//! Lanes are moved in and out of a `Real` through slices of `f64` ([`Real::load`],
//! [`Real::store`]) rather than a fixed-size array, so code generic over `Real` can gather
//! from structure-of-arrays storage without knowing the width; [`Real::lt`] and
//! [`Real::select`] give lane-wise branches without leaving the lanes.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A real number, or a bundle of them stepped in lock-step.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The type's machine epsilon (the gap from 1 to the next number), as `f64`: where an
    /// iteration in this type has reached round-off.
    const EPSILON: f64;
    /// The same value in every lane.
    fn splat(value: f64) -> Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
    /// `sin_cos` of two values at once (the two link angles), vectorised where the type allows.
    #[inline(always)]
    fn sin_cos_pair(x: [Self; 2]) -> ([Self; 2], [Self; 2]) {
        let ((s0, c0), (s1, c1)) = (x[0].sin_cos(), x[1].sin_cos());
        ([s0, s1], [c0, c1])
    }
    /// `|x|`, lane-wise.
    fn abs(self) -> Self;
    /// The largest `|lane|`, as `f64`: for convergence tests (NaN lanes are skipped).
    fn max_abs(self) -> f64;
    /// Whether every lane is finite.
    fn all_finite(self) -> bool;

    /// How many numbers one value carries (1 for `f64` and `f32`).
    const LANES: usize;
    /// The lane-wise truth of a comparison.
    type Mask: Copy;
    /// The first [`Self::LANES`] values of `values` (the caller's slice is at least that long).
    fn load(values: &[f64]) -> Self;
    /// Writes the lanes into the first [`Self::LANES`] slots of `out`.
    fn store(self, out: &mut [f64]);
    /// `self < other`, lane-wise (false where either is NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `if mask { a } else { b }`, lane-wise.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
}

impl Real for f64 {
    const EPSILON: f64 = f64::EPSILON;
    #[inline(always)]
    fn splat(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        crate::trig::sin_cos(self)
    }
    #[inline(always)]
    fn sin_cos_pair(x: [Self; 2]) -> ([Self; 2], [Self; 2]) {
        crate::trig::sin_cos_lanes(x)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn max_abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        self.is_finite()
    }
    const LANES: usize = 1;
    type Mask = bool;
    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        values[0]
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[0] = self;
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask { a } else { b }
    }
}

impl Real for f32 {
    const EPSILON: f64 = f32::EPSILON as f64;
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)] // f32 lanes are chosen for speed over precision
    fn splat(value: f64) -> Self {
        value as f32
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f32::sin_cos(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    #[inline(always)]
    fn max_abs(self) -> f64 {
        f64::from(f32::abs(self))
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        self.is_finite()
    }
    const LANES: usize = 1;
    type Mask = bool;
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)] // as `splat`
    fn load(values: &[f64]) -> Self {
        values[0] as f32
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[0] = f64::from(self);
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask { a } else { b }
    }
}

/// `y + h·k`, component-wise.
#[inline(always)]
pub(crate) fn axpy<S: Real>(y: &[S; 4], h: S, k: &[S; 4]) -> [S; 4] {
    [
        y[0] + h * k[0],
        y[1] + h * k[1],
        y[2] + h * k[2],
        y[3] + h * k[3],
    ]
}

/// Whether every component of a state-shaped vector is finite.
#[inline(always)]
pub(crate) fn all_finite4<S: Real>(v: &[S; 4]) -> bool {
    v[0].all_finite() && v[1].all_finite() && v[2].all_finite() && v[3].all_finite()
}
