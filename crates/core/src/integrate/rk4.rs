//! Classic 4th-order Runge–Kutta, fixed step: the integrator of the TwoLinks phone apps.

use super::Rhs;
use crate::State;
use crate::model::Model;
use crate::scalar::{Real, axpy};

/// One RK4 step of `h_secs`: `x ← x + h/6·(k₁ + 2k₂ + 2k₃ + k₄)`.
#[inline(always)]
pub fn rk4_step<S: Real>(f: &impl Rhs<S>, x: &mut State<S>, h_secs: f64) {
    let h = S::splat(h_secs);
    let half_h = S::splat(0.5 * h_secs);
    let k1 = f.eval(x);
    let k2 = f.eval(&axpy(x, half_h, &k1));
    let k3 = f.eval(&axpy(x, half_h, &k2));
    let k4 = f.eval(&axpy(x, h, &k3));
    let sixth_h = S::splat(h_secs / 6.0);
    let two = S::splat(2.0);
    for i in 0..4 {
        x[i] = x[i] + sixth_h * (k1[i] + two * (k2[i] + k3[i]) + k4[i]);
    }
}

/// One RK4 step of `h_secs` for every state in `states`, all under the same model.
pub fn rk4_step_batch(model: &Model, states: &mut [State], h_secs: f64) {
    for x in states {
        rk4_step(model, x, h_secs);
    }
}
