//! Classic 4th-order Runge–Kutta, fixed step: the integrator of the TwoLinks phone apps.

use super::Rhs;
use crate::State;
use crate::model::Model;
use crate::scalar::{Real, axpy};

/// One RK4 step of `h_secs`: `x ← x + h/6·(k₁ + 2k₂ + 2k₃ + k₄)`.
#[inline(always)]
pub fn rk4_step<S: Real>(f: &impl Rhs<S>, x: &mut State<S>, h_secs: f64) {
    rk4_step_with_stages(f, x, h_secs);
}

/// [`rk4_step`], also returning its four stage points `Y₁…Y₄`; a quantity `W' = P(x)` stepped
/// with the state is then `W ← W + h/6·(P(Y₁) + 2P(Y₂) + 2P(Y₃) + P(Y₄))`.
#[inline(always)]
pub fn rk4_step_with_stages<S: Real>(
    f: &impl Rhs<S>,
    x: &mut State<S>,
    h_secs: f64,
) -> [State<S>; 4] {
    let h = S::splat(h_secs);
    let half_h = S::splat(0.5 * h_secs);
    let y1 = *x;
    let k1 = f.eval(&y1);
    let y2 = axpy(x, half_h, &k1);
    let k2 = f.eval(&y2);
    let y3 = axpy(x, half_h, &k2);
    let k3 = f.eval(&y3);
    let y4 = axpy(x, h, &k3);
    let k4 = f.eval(&y4);
    let sixth_h = S::splat(h_secs / 6.0);
    let two = S::splat(2.0);
    for i in 0..4 {
        x[i] = x[i] + sixth_h * (k1[i] + two * (k2[i] + k3[i]) + k4[i]);
    }
    [y1, y2, y3, y4]
}

/// One RK4 step of `h_secs` for every state in `states`, all under the same model.
pub fn rk4_step_batch(model: &Model, states: &mut [State], h_secs: f64) {
    for x in states {
        rk4_step(model, x, h_secs);
    }
}
