//! `sin` and `cos` together, inlined and branch-free for the angles a pendulum reaches.
//!
//! The right-hand side needs `sin_cos` of both angles on every evaluation; libm's `sincos`
//! is an opaque call that dominated its cost. This is fdlibm's method (as in musl): reduce by
//! `π/2` with a three-part Cody–Waite constant, then its degree-13 `sin` and degree-14 `cos`
//! kernels on `[−π/4, π/4]`, then pick the quadrant. Within 1 ulp of the true value for
//! `|x| ≤ 2^19·π/2`; beyond that (an hour of fast spinning is ~10⁵ rad) it defers to libm.

/// Largest `|x|` reduced here: `n·PIO2_1` stays exact for `|n| < 2^20`.
const REDUCTION_LIMIT: f64 = 8.0e5;
/// `2/π`.
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
/// `π/2` in three parts: 33 bits, the next 33 bits, the rest (fdlibm's `pio2_1`, `pio2_2`, `pio2_3`).
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
/// Adding then subtracting `1.5·2⁵²` rounds to the nearest integer without a libm call.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_006_8e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;

const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// `(sin x, cos x)`.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ([s], [c]) = sin_cos_lanes([x]);
    (s, c)
}

/// `(sin, cos)` of each lane, written lane-wise so the compiler can vectorise it (two angles
/// of one pendulum, or many pendulums).
#[inline(always)]
pub fn sin_cos_lanes<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    if !x.iter().all(|v| v.abs() <= REDUCTION_LIMIT) {
        // Huge or non-finite: libm's exact reduction and NaN handling.
        let pairs = x.map(f64::sin_cos);
        return (pairs.map(|p| p.0), pairs.map(|p| p.1));
    }
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for i in 0..N {
        let shifted = x[i] * INV_PIO2 + ROUND_MAGIC;
        let n = shifted - ROUND_MAGIC;
        // The low mantissa bits of `shifted` hold n mod 4.
        let quadrant = shifted.to_bits();
        // `n·PIO2_1` is exact and `x − n·PIO2_1` too for these `n`; the two small parts are
        // summed beside it, which keeps the dependency chain short.
        let r = (x[i] - n * PIO2_1) - (n * PIO2_2 + n * PIO2_3);
        // Estrin's scheme rather than Horner's: the same polynomials, half the latency.
        let z = r * r;
        let z2 = z * z;
        let z4 = z2 * z2;
        let sin_poly = (S1 + z * S2) + z2 * (S3 + z * S4) + z4 * (S5 + z * S6);
        let sin_r = r + (z * r) * sin_poly;
        let tail = z * ((C1 + z * C2) + z2 * C3) + z4 * ((C4 + z * C5) + z2 * C6);
        let half_z = 0.5 * z;
        let one_minus = 1.0 - half_z;
        let cos_r = one_minus + (((1.0 - one_minus) - half_z) + z * tail);
        // Odd quadrants swap sin and cos; quadrants 2, 3 negate sin; 1, 2 negate cos.
        let swap = 0_u64.wrapping_sub(quadrant & 1);
        let (sin_bits, cos_bits) = (sin_r.to_bits(), cos_r.to_bits());
        let sin_q = (sin_bits & !swap) | (cos_bits & swap);
        let cos_q = (cos_bits & !swap) | (sin_bits & swap);
        sin[i] = f64::from_bits(sin_q ^ ((quadrant & 2) << 62));
        cos[i] = f64::from_bits(cos_q ^ (((quadrant + 1) & 2) << 62));
    }
    (sin, cos)
}

/// [`sin_cos_lanes`] kept out of line, for the lane types' rare path (an angle beyond the
/// reduction, or not finite): inlined at every call site, it made most of the worker's wasm.
#[cold]
#[inline(never)]
pub fn sin_cos_lanes_cold<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    sin_cos_lanes(x)
}

/// [`sin_cos_lanes`] on `N` `simd128` registers of two lanes each, every step taken for all
/// registers before the next, so their chains interleave (V8 schedules little). The same
/// operations in the same order as the scalar kernel, so each lane is bit for bit what it
/// gives (wasm has no fused multiply-add to round differently). `None` when a lane is beyond
/// the reduction (huge or non-finite): the caller then takes the scalar path and its libm
/// fallback.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
#[allow(clippy::type_complexity)]
pub fn sin_cos_f64x2<const N: usize>(
    x: [core::arch::wasm32::v128; N],
) -> Option<([core::arch::wasm32::v128; N], [core::arch::wasm32::v128; N])> {
    use core::arch::wasm32::{
        f64x2_abs, f64x2_add as add, f64x2_le, f64x2_mul as mul, f64x2_splat as splat,
        f64x2_sub as sub, i64x2_add, i64x2_all_true, i64x2_neg, i64x2_shl, i64x2_splat, v128,
        v128_and, v128_bitselect, v128_xor,
    };
    #[inline(always)]
    fn each<const N: usize>(f: impl Fn(usize) -> v128) -> [v128; N] {
        std::array::from_fn(f)
    }
    let limit = splat(REDUCTION_LIMIT);
    if !x
        .iter()
        .all(|&v| i64x2_all_true(f64x2_le(f64x2_abs(v), limit)))
    {
        return None;
    }
    let shifted: [v128; N] = each(|i| add(mul(x[i], splat(INV_PIO2)), splat(ROUND_MAGIC)));
    let n: [v128; N] = each(|i| sub(shifted[i], splat(ROUND_MAGIC)));
    let r: [v128; N] = each(|i| {
        sub(
            sub(x[i], mul(n[i], splat(PIO2_1))),
            add(mul(n[i], splat(PIO2_2)), mul(n[i], splat(PIO2_3))),
        )
    });
    let z: [v128; N] = each(|i| mul(r[i], r[i]));
    let z2: [v128; N] = each(|i| mul(z[i], z[i]));
    let z4: [v128; N] = each(|i| mul(z2[i], z2[i]));
    let linear = |i: usize, c0: f64, c1: f64| add(splat(c0), mul(z[i], splat(c1)));
    let sin_poly: [v128; N] = each(|i| {
        add(
            add(linear(i, S1, S2), mul(z2[i], linear(i, S3, S4))),
            mul(z4[i], linear(i, S5, S6)),
        )
    });
    let sin_r: [v128; N] = each(|i| add(r[i], mul(mul(z[i], r[i]), sin_poly[i])));
    let tail: [v128; N] = each(|i| {
        add(
            mul(z[i], add(linear(i, C1, C2), mul(z2[i], splat(C3)))),
            mul(z4[i], add(linear(i, C4, C5), mul(z2[i], splat(C6)))),
        )
    });
    let half_z: [v128; N] = each(|i| mul(splat(0.5), z[i]));
    let one_minus: [v128; N] = each(|i| sub(splat(1.0), half_z[i]));
    let cos_r: [v128; N] = each(|i| {
        let small = sub(sub(splat(1.0), one_minus[i]), half_z[i]);
        add(one_minus[i], add(small, mul(z[i], tail[i])))
    });
    // The low mantissa bits of `shifted` hold n mod 4, as in the scalar kernel.
    // Odd quadrants swap sin and cos; quadrants 2, 3 negate sin; 1, 2 negate cos.
    let swap: [v128; N] = each(|i| i64x2_neg(v128_and(shifted[i], i64x2_splat(1))));
    let two = i64x2_splat(2);
    let sin = each(|i| {
        let sin_q = v128_bitselect(cos_r[i], sin_r[i], swap[i]);
        v128_xor(sin_q, i64x2_shl(v128_and(shifted[i], two), 62))
    });
    let cos = each(|i| {
        let cos_q = v128_bitselect(sin_r[i], cos_r[i], swap[i]);
        let quadrant_1 = i64x2_add(shifted[i], i64x2_splat(1));
        v128_xor(cos_q, i64x2_shl(v128_and(quadrant_1, two), 62))
    });
    Some((sin, cos))
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / f64::EPSILON.max(b.abs() * f64::EPSILON)
    }

    #[test]
    fn matches_libm_within_a_few_ulps_over_the_reduced_range() {
        let mut worst = 0.0_f64;
        let mut x = -7.9e5_f64;
        // A walk that visits small, medium and large angles and all quadrants.
        while x < 7.9e5 {
            let (s, c) = sin_cos(x);
            worst = worst.max(ulps(s, x.sin())).max(ulps(c, x.cos()));
            x += 0.618_033_988_749_894_8 + x.abs() * 1e-4;
        }
        for i in -20_000..20_000 {
            let x = f64::from(i) * 1e-3;
            let (s, c) = sin_cos(x);
            worst = worst.max(ulps(s, x.sin())).max(ulps(c, x.cos()));
        }
        assert!(
            worst <= 4.0,
            "worst error {worst} ulps (of max(1, |value|))"
        );
    }

    #[test]
    fn quadrant_boundaries_and_specials() {
        for k in -40..40 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15,
                "x = {x}"
            );
        }
        assert!(sin_cos(f64::NAN).0.is_nan());
        assert!(sin_cos(f64::INFINITY).1.is_nan());
        let (s, c) = sin_cos(1e12);
        assert_eq!((s, c), 1e12_f64.sin_cos());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
