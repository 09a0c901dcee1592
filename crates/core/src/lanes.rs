//! Lane types: several pendulums stepped in lock-step through one [`Real`].
//!
//! - [`Lanes<N>`]: `N` values in a plain array, every operation a loop over the lanes that the
//!   compiler auto-vectorises on native targets (SSE2/AVX/NEON).
//! - [`F64x2`]: two lanes; wasm's `simd128` intrinsics when the build enables that feature
//!   (`target_arch = "wasm32"`, `target_feature = "simd128"`), otherwise `Lanes<2>`.
//! - [`F64x4`]: four lanes, `Lanes<4>`, the native default of [`crate::ensemble`].
//! - [`F64x2x2`]: four lanes in two `simd128` registers on wasm with that feature (the
//!   ensemble's lanes there: two independent chains per operation), otherwise `Lanes<4>`.
//!
//! `sin_cos` goes through [`crate::trig::sin_cos_lanes`], the same kernel as the scalar path, so
//! each lane computes exactly what `f64` would: lanes agree with scalar code to round-off.

use crate::scalar::Real;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// `N` `f64` lanes in an array; the portable lane type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const N: usize>(pub [f64; N]);

/// Four `f64` lanes (portable; vectorised by the compiler).
pub type F64x4 = Lanes<4>;

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
/// Two `f64` lanes; `simd128` registers on wasm builds with that feature.
pub type F64x2 = Lanes<2>;

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
/// Four `f64` lanes; two `simd128` registers on wasm builds with that feature.
pub type F64x2x2 = Lanes<4>;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub use simd128::{F64x2, F64x2x2, Mask2};

impl<const N: usize> Lanes<N> {
    /// The lanes from an array.
    #[inline(always)]
    pub fn from_array(values: [f64; N]) -> Self {
        Self(values)
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> [f64; N] {
        self.0
    }
}

macro_rules! lanewise_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const N: usize> $trait for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                Self(std::array::from_fn(|i| self.0[i] $op other.0[i]))
            }
        }
    };
}

lanewise_op!(Add, add, +);
lanewise_op!(Sub, sub, -);
lanewise_op!(Mul, mul, *);
lanewise_op!(Div, div, /);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(self.0.map(|x| -x))
    }
}

impl<const N: usize> Real for Lanes<N> {
    const EPSILON: f64 = f64::EPSILON;
    const LANES: usize = N;
    type Mask = [bool; N];

    #[inline(always)]
    fn splat(value: f64) -> Self {
        Self([value; N])
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (sin, cos) = crate::trig::sin_cos_lanes(self.0);
        (Self(sin), Self(cos))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn max_abs(self) -> f64 {
        // `f64::max` skips a NaN operand.
        self.0.iter().fold(0.0, |acc, x| acc.max(x.abs()))
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        self.0.iter().all(|x| x.is_finite())
    }
    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        Self(std::array::from_fn(|i| values[i]))
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[..N].copy_from_slice(&self.0);
    }
    #[inline(always)]
    fn lt(self, other: Self) -> [bool; N] {
        std::array::from_fn(|i| self.0[i] < other.0[i])
    }
    #[inline(always)]
    fn select(mask: [bool; N], a: Self, b: Self) -> Self {
        Self(std::array::from_fn(
            |i| if mask[i] { a.0[i] } else { b.0[i] },
        ))
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd128 {
    use crate::scalar::Real;
    use core::arch::wasm32::{
        f64x2, f64x2_abs, f64x2_add, f64x2_div, f64x2_extract_lane, f64x2_lt, f64x2_mul, f64x2_neg,
        f64x2_splat, f64x2_sub, i64x2_all_true, v128, v128_bitselect,
    };
    use std::ops::{Add, Div, Mul, Neg, Sub};

    /// Two `f64` lanes in one `simd128` register.
    #[derive(Clone, Copy, Debug)]
    pub struct F64x2(v128);

    /// The lane-wise truth of an `F64x2` comparison: all ones or all zeros per lane.
    #[derive(Clone, Copy, Debug)]
    pub struct Mask2(v128);

    impl F64x2 {
        /// The lanes from an array.
        #[inline(always)]
        pub fn from_array(values: [f64; 2]) -> Self {
            Self(f64x2(values[0], values[1]))
        }

        /// The lanes as an array.
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            [
                f64x2_extract_lane::<0>(self.0),
                f64x2_extract_lane::<1>(self.0),
            ]
        }
    }

    // Each operation on one register, and on each of two.
    macro_rules! simd_op {
        ($trait:ident, $method:ident, $intrinsic:ident) => {
            impl $trait for F64x2 {
                type Output = Self;
                #[inline(always)]
                fn $method(self, other: Self) -> Self {
                    Self($intrinsic(self.0, other.0))
                }
            }
            impl $trait for F64x2x2 {
                type Output = Self;
                #[inline(always)]
                fn $method(self, other: Self) -> Self {
                    Self([
                        $intrinsic(self.0[0], other.0[0]),
                        $intrinsic(self.0[1], other.0[1]),
                    ])
                }
            }
        };
    }

    simd_op!(Add, add, f64x2_add);
    simd_op!(Sub, sub, f64x2_sub);
    simd_op!(Mul, mul, f64x2_mul);
    simd_op!(Div, div, f64x2_div);

    impl Neg for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            Self(f64x2_neg(self.0))
        }
    }

    impl Real for F64x2 {
        const EPSILON: f64 = f64::EPSILON;
        const LANES: usize = 2;
        type Mask = Mask2;

        #[inline(always)]
        fn splat(value: f64) -> Self {
            Self(f64x2_splat(value))
        }
        #[inline(always)]
        fn sin_cos(self) -> (Self, Self) {
            let (sin, cos) = crate::trig::sin_cos_lanes(self.to_array());
            (Self::from_array(sin), Self::from_array(cos))
        }
        #[inline(always)]
        fn sin_cos_pair(x: [Self; 2]) -> ([Self; 2], [Self; 2]) {
            // Both angles of both pendulums through one four-lane kernel.
            let ([a0, a1], [b0, b1]) = (x[0].to_array(), x[1].to_array());
            let (s, c) = crate::trig::sin_cos_lanes([a0, a1, b0, b1]);
            (
                [
                    Self::from_array([s[0], s[1]]),
                    Self::from_array([s[2], s[3]]),
                ],
                [
                    Self::from_array([c[0], c[1]]),
                    Self::from_array([c[2], c[3]]),
                ],
            )
        }
        #[inline(always)]
        fn abs(self) -> Self {
            Self(f64x2_abs(self.0))
        }
        #[inline(always)]
        fn max_abs(self) -> f64 {
            let [a, b] = self.to_array();
            a.abs().max(b.abs()).max(0.0)
        }
        #[inline(always)]
        fn all_finite(self) -> bool {
            // |x| < ∞ is false for NaN and ±∞ alike.
            i64x2_all_true(f64x2_lt(f64x2_abs(self.0), f64x2_splat(f64::INFINITY)))
        }
        #[inline(always)]
        fn load(values: &[f64]) -> Self {
            Self(f64x2(values[0], values[1]))
        }
        #[inline(always)]
        fn store(self, out: &mut [f64]) {
            out[..2].copy_from_slice(&self.to_array());
        }
        #[inline(always)]
        fn lt(self, other: Self) -> Mask2 {
            Mask2(f64x2_lt(self.0, other.0))
        }
        #[inline(always)]
        fn select(mask: Mask2, a: Self, b: Self) -> Self {
            Self(v128_bitselect(a.0, b.0, mask.0))
        }
    }

    /// Four `f64` lanes in two `simd128` registers: each operation is two independent
    /// instructions, so the latency-bound right-hand side keeps the vector units busy (V8
    /// schedules little, and one register's chain alone leaves them waiting).
    #[derive(Clone, Copy, Debug)]
    pub struct F64x2x2([v128; 2]);

    impl Neg for F64x2x2 {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            Self([f64x2_neg(self.0[0]), f64x2_neg(self.0[1])])
        }
    }

    impl F64x2x2 {
        /// The lanes as an array.
        #[inline(always)]
        pub fn to_array(self) -> [f64; 4] {
            let ([a, b], [c, d]) = (F64x2(self.0[0]).to_array(), F64x2(self.0[1]).to_array());
            [a, b, c, d]
        }

        /// The lanes from an array.
        #[inline(always)]
        pub fn from_array(values: [f64; 4]) -> Self {
            Self::load(&values)
        }
    }

    impl Real for F64x2x2 {
        const EPSILON: f64 = f64::EPSILON;
        const LANES: usize = 4;
        type Mask = [Mask2; 2];

        #[inline(always)]
        fn splat(value: f64) -> Self {
            Self([f64x2_splat(value); 2])
        }
        #[inline(always)]
        fn sin_cos(self) -> (Self, Self) {
            if let Some(([s0, s1], [c0, c1])) = crate::trig::sin_cos_f64x2(self.0) {
                return (Self([s0, s1]), Self([c0, c1]));
            }
            let (sin, cos) = crate::trig::sin_cos_lanes_cold(self.to_array());
            (Self::from_array(sin), Self::from_array(cos))
        }
        #[inline(always)]
        fn sin_cos_pair(x: [Self; 2]) -> ([Self; 2], [Self; 2]) {
            // Both angles of all four pendulums through the register kernel, interleaved.
            let [[a0, a1], [b0, b1]] = [x[0].0, x[1].0];
            if let Some(([sa0, sa1, sb0, sb1], [ca0, ca1, cb0, cb1])) =
                crate::trig::sin_cos_f64x2([a0, a1, b0, b1])
            {
                return (
                    [Self([sa0, sa1]), Self([sb0, sb1])],
                    [Self([ca0, ca1]), Self([cb0, cb1])],
                );
            }
            let ([a0, a1, a2, a3], [b0, b1, b2, b3]) = (x[0].to_array(), x[1].to_array());
            let (s, c) = crate::trig::sin_cos_lanes_cold([a0, a1, a2, a3, b0, b1, b2, b3]);
            let split = |v: [f64; 8]| {
                [
                    Self::from_array([v[0], v[1], v[2], v[3]]),
                    Self::from_array([v[4], v[5], v[6], v[7]]),
                ]
            };
            (split(s), split(c))
        }
        #[inline(always)]
        fn abs(self) -> Self {
            Self([f64x2_abs(self.0[0]), f64x2_abs(self.0[1])])
        }
        #[inline(always)]
        fn max_abs(self) -> f64 {
            F64x2(self.0[0]).max_abs().max(F64x2(self.0[1]).max_abs())
        }
        #[inline(always)]
        fn all_finite(self) -> bool {
            F64x2(self.0[0]).all_finite() && F64x2(self.0[1]).all_finite()
        }
        #[inline(always)]
        fn load(values: &[f64]) -> Self {
            Self([f64x2(values[0], values[1]), f64x2(values[2], values[3])])
        }
        #[inline(always)]
        fn store(self, out: &mut [f64]) {
            out[..4].copy_from_slice(&self.to_array());
        }
        #[inline(always)]
        fn lt(self, other: Self) -> [Mask2; 2] {
            [
                F64x2(self.0[0]).lt(F64x2(other.0[0])),
                F64x2(self.0[1]).lt(F64x2(other.0[1])),
            ]
        }
        #[inline(always)]
        fn select(mask: [Mask2; 2], a: Self, b: Self) -> Self {
            Self([
                F64x2::select(mask[0], F64x2(a.0[0]), F64x2(b.0[0])).0,
                F64x2::select(mask[1], F64x2(a.0[1]), F64x2(b.0[1])).0,
            ])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{F64x2, F64x4};
    use crate::integrate::rk4_step;
    use crate::scalar::Real;
    use crate::{Model, Params, State};

    #[test]
    fn lanes_step_exactly_as_scalar() {
        let model = Model::new(Params::SEED).expect("the seed's params are valid");
        let starts: [State; 4] = [
            [0.3, -1.2, 0.5, 2.0],
            [2.9, 3.1, -4.0, 0.1],
            [-1.0, 0.7, 0.0, 0.0],
            [1.5, -2.5, 9.0, -7.0],
        ];
        let mut scalar = starts;
        let mut x4: State<F64x4> =
            std::array::from_fn(|k| F64x4::from_array(std::array::from_fn(|i| starts[i][k])));
        let mut x2: State<F64x2> =
            std::array::from_fn(|k| F64x2::from_array([starts[0][k], starts[1][k]]));
        for _ in 0..2000 {
            for x in &mut scalar {
                rk4_step(&model, x, 1e-3);
            }
            rk4_step(&model, &mut x4, 1e-3);
            rk4_step(&model, &mut x2, 1e-3);
        }
        for k in 0..4 {
            let lanes4 = x4[k].to_array();
            let lanes2 = x2[k].to_array();
            for i in 0..4 {
                assert!(
                    (lanes4[i] - scalar[i][k]).abs() <= 1e-12,
                    "lane {i}, component {k}"
                );
            }
            for i in 0..2 {
                assert!(
                    (lanes2[i] - scalar[i][k]).abs() <= 1e-12,
                    "lane {i}, component {k}"
                );
            }
        }
    }

    #[test]
    fn compare_select_load_store() {
        let a = F64x4::from_array([1.0, 5.0, f64::NAN, -2.0]);
        let b = F64x4::splat(0.0);
        assert_eq!(a.lt(b), [false, false, false, true]);
        let chosen = F64x4::select(a.lt(b), b, a);
        assert_eq!(chosen.to_array()[3], 0.0);
        assert_eq!(chosen.to_array()[1], 5.0);
        let mut out = [0.0; 5];
        F64x4::load(&[1.0, 2.0, 3.0, 4.0, 9.0]).store(&mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 0.0]);
        assert_eq!(a.max_abs(), 5.0);
        assert!(!a.all_finite());
        let two = F64x2::load(&[3.0, -4.0]);
        assert_eq!(two.abs().max_abs(), 4.0);
        assert_eq!(
            F64x2::select(two.lt(F64x2::splat(0.0)), F64x2::splat(0.0), two).to_array(),
            [3.0, 0.0]
        );
    }
}
