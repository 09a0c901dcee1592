//! The 2-stage Gauss–Legendre collocation method: implicit, order 4, A-stable and symplectic,
//! so for this Hamiltonian system (constant gravity, no damping) its energy error stays
//! bounded instead of drifting. Its stage equations are solved by fixed-point iteration to
//! round-off; for the real-time sub-step that takes a handful of iterations.

use super::Rhs;
use crate::State;
use crate::scalar::{Real, all_finite4, axpy};

/// `√3/6`, from the Gauss–Legendre nodes `c = ½ ∓ √3/6`.
const SQRT3_OVER_6: f64 = 0.288_675_134_594_812_9;
const A11: f64 = 0.25;
const A12: f64 = 0.25 - SQRT3_OVER_6;
const A21: f64 = 0.25 + SQRT3_OVER_6;
const A22: f64 = 0.25;

/// Below this many epsilons of the number type, an update that stops shrinking is round-off
/// (about 1e-13 in `f64`).
const STALL_EPSILONS: f64 = 450.0;

/// Fixed-point iterations allowed per step before the last iterate is taken as it is.
pub const GL4_MAX_ITERATIONS: u32 = 40;

/// One Gauss–Legendre step of `h_secs`; returns the fixed-point iterations it took.
///
/// Solves `k₁ = f(x + h(a₁₁k₁ + a₁₂k₂))`, `k₂ = f(x + h(a₂₁k₁ + a₂₂k₂))`, then
/// `x ← x + h/2·(k₁ + k₂)`. Iteration stops when the stage update, relative to each
/// component's size, reaches round-off of `S` ([`Real::EPSILON`]) or stops shrinking.
#[inline]
pub fn gauss_legendre_step<S: Real>(f: &impl Rhs<S>, x: &mut State<S>, h_secs: f64) -> u32 {
    gauss_legendre_step_with_stages(f, x, h_secs).0
}

/// [`gauss_legendre_step`], also returning the two stage points `Y₁, Y₂` the final stage
/// derivatives were evaluated at. A quantity `W' = P(x)` stepped with the state is then
/// `W ← W + h/2·(P(Y₁) + P(Y₂))`: the same method applied to `(x, W)`, as if `W` were a fifth
/// component.
#[inline]
pub fn gauss_legendre_step_with_stages<S: Real>(
    f: &impl Rhs<S>,
    x: &mut State<S>,
    h_secs: f64,
) -> (u32, [State<S>; 2]) {
    let h = S::splat(h_secs);
    let (a11, a12, a21, a22) = (S::splat(A11), S::splat(A12), S::splat(A21), S::splat(A22));
    let one = S::splat(1.0);
    let mut k1 = f.eval(x);
    let mut k2 = k1;
    let (mut stage1, mut stage2) = (*x, *x);
    let mut previous_change = f64::INFINITY;
    let mut iterations = 0;
    while iterations < GL4_MAX_ITERATIONS {
        iterations += 1;
        let y1: State<S> = std::array::from_fn(|i| x[i] + h * (a11 * k1[i] + a12 * k2[i]));
        let y2: State<S> = std::array::from_fn(|i| x[i] + h * (a21 * k1[i] + a22 * k2[i]));
        let (next1, next2) = (f.eval(&y1), f.eval(&y2));
        let mut change = 0.0_f64;
        for i in 0..4 {
            let scale = one + x[i].abs();
            change = change
                .max((h * (next1[i] - k1[i]) / scale).max_abs())
                .max((h * (next2[i] - k2[i]) / scale).max_abs());
        }
        (k1, k2) = (next1, next2);
        (stage1, stage2) = (y1, y2);
        // Thresholds in the lanes' own precision: f32 never gets to f64's round-off.
        let converged = change <= 2.0 * S::EPSILON;
        // Round-off has been reached once the update stops shrinking at this size.
        let stalled = change >= previous_change && change <= STALL_EPSILONS * S::EPSILON;
        if converged || stalled || !all_finite4(&k1) {
            break;
        }
        previous_change = change;
    }
    let half_h = S::splat(0.5 * h_secs);
    let sum: State<S> = std::array::from_fn(|i| k1[i] + k2[i]);
    *x = axpy(x, half_h, &sum);
    (iterations, [stage1, stage2])
}
