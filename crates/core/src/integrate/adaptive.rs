//! The adaptive driver shared by Dormand–Prince 5(4) and DOP853: scipy's `RungeKutta` step
//! control (`scipy/integrate/_ivp/rk.py`), line for line, so that for the same tolerances our
//! steps are the steps scipy's `solve_ivp` takes.

use super::Rhs;
use crate::Decimal;
use crate::State;
use crate::scalar::Real;
use thiserror::Error;

/// Stage storage: up to 16 derivatives (DOP853's extended tableau); pairs use what they need.
/// `S` is the number type stepped: `f64`, or dual numbers for the tangent stepper.
pub type Stages<S = f64> = [State<S>; 16];

/// Relative and absolute tolerance, as `solve_ivp(rtol=…, atol=…)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, in the state's own units.
    pub atol: f64,
}

/// Why an adaptive integration stopped before its end.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum IntegrationError {
    /// The step size fell below ten ulps of `t` (scipy's "Required step size is less than spacing between numbers").
    #[error("step size became too small at t = {t_secs} s", t_secs = Decimal(*.t_secs))]
    StepTooSmall {
        /// Time reached, s.
        t_secs: f64,
    },
    /// The state stopped being finite.
    #[error("the state became non-finite at t = {t_secs} s", t_secs = Decimal(*.t_secs))]
    NonFinite {
        /// Time of the last finite state, s.
        t_secs: f64,
    },
}

/// Counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Steps accepted.
    pub accepted: u64,
    /// Steps rejected and retried smaller.
    pub rejected: u64,
}

/// An embedded Runge–Kutta pair with a continuous extension.
pub trait AdaptivePair {
    /// Order of the error estimator (step-size exponent `−1/(order + 1)`).
    const ERROR_ESTIMATOR_ORDER: f64;
    /// Dense-output coefficients of one step.
    type Dense: Copy;

    /// Fills `k[1..]` from `k[0] = f(y)` and returns the step's new state; the pair's FSAL row
    /// receives `f(y_new)`. Returns the RHS evaluations made.
    fn step(f: &impl Rhs, y: &State, h: f64, k: &mut Stages) -> (State, u64);
    /// The pair's RMS error norm of the step just taken, with `scale = atol + max(|y|,|y_new|)·rtol`.
    fn error_norm(k: &Stages, h: f64, scale: &State) -> f64;
    /// The new derivative `f(y_new)` left in `k` by [`Self::step`].
    fn f_new(k: &Stages) -> State;
    /// Builds the interpolant of the accepted step `y_old → y_new` over `h`. Returns it and the
    /// extra RHS evaluations it needed.
    fn dense(
        f: &impl Rhs,
        y_old: &State,
        y_new: &State,
        h: f64,
        k: &mut Stages,
    ) -> (Self::Dense, u64);
    /// Evaluates the interpolant at the step fraction `theta ∈ [0, 1]`.
    fn eval(dense: &Self::Dense, y_old: &State, h: f64, theta: f64) -> State;
}

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

/// RMS norm, scipy's `common.norm`.
#[inline]
pub(crate) fn rms(v: &State) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / 4.0).sqrt()
}

/// An adaptive integration from `t0` to `t_bound`, advanced one accepted step at a time.
pub struct Adaptive<P: AdaptivePair, F: Rhs> {
    f: F,
    tolerances: Tolerances,
    t_bound: f64,
    t: f64,
    y: State,
    t_old: f64,
    y_old: State,
    h_previous: f64,
    h_abs: f64,
    /// `f(y)` at the current point (scipy's `self.f`); copied into `k[0]` as each step begins.
    f_y: State,
    k: Stages,
    dense: Option<P::Dense>,
    stats: StepStats,
}

impl<P: AdaptivePair, F: Rhs> Adaptive<P, F> {
    /// Starts at `(t0, y0)`; the first step is chosen as scipy's `select_initial_step`.
    pub fn new(f: F, t0: f64, y0: State, t_bound: f64, tolerances: Tolerances) -> Self {
        let f_y = f.eval(&y0);
        let mut solver = Self {
            f,
            tolerances,
            t_bound,
            t: t0,
            y: y0,
            t_old: t0,
            y_old: y0,
            h_previous: 0.0,
            h_abs: 0.0,
            f_y,
            k: [[0.0; 4]; 16],
            dense: None,
            stats: StepStats {
                rhs_evaluations: 1,
                ..StepStats::default()
            },
        };
        solver.h_abs = solver.initial_step();
        solver
    }

    /// Hairer, Nørsett & Wanner's initial step (II.4), as scipy computes it.
    fn initial_step(&mut self) -> f64 {
        let interval = (self.t_bound - self.t).abs();
        if interval == 0.0 {
            return 0.0;
        }
        let Tolerances { rtol, atol } = self.tolerances;
        let (y0, f0) = (self.y, self.f_y);
        let scale: State = std::array::from_fn(|i| atol + y0[i].abs() * rtol);
        let d0 = rms(&std::array::from_fn(|i| y0[i] / scale[i]));
        let d1 = rms(&std::array::from_fn(|i| f0[i] / scale[i]));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        }
        .min(interval);
        let y1: State = std::array::from_fn(|i| y0[i] + h0 * f0[i]);
        let f1 = self.f.eval(&y1);
        self.stats.rhs_evaluations += 1;
        let d2 = rms(&std::array::from_fn(|i| (f1[i] - f0[i]) / scale[i])) / h0;
        let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / (P::ERROR_ESTIMATOR_ORDER + 1.0))
        };
        (100.0 * h0).min(h1).min(interval)
    }

    /// Takes one accepted step (retrying smaller steps as needed), never past `t_bound`.
    pub fn step(&mut self) -> Result<(), IntegrationError> {
        let Tolerances { rtol, atol } = self.tolerances;
        let exponent = -1.0 / (P::ERROR_ESTIMATOR_ORDER + 1.0);
        let t = self.t;
        let min_step = 10.0 * (t.next_up() - t).abs();
        let mut h_abs = self.h_abs.max(min_step);
        let mut step_rejected = false;
        loop {
            if h_abs < min_step {
                return Err(IntegrationError::StepTooSmall { t_secs: t });
            }
            let t_new = (t + h_abs).min(self.t_bound);
            let h = t_new - t;
            h_abs = h.abs();
            self.k[0] = self.f_y;
            let (y_new, evaluations) = P::step(&self.f, &self.y, h, &mut self.k);
            self.stats.rhs_evaluations += evaluations;
            let scale: State =
                std::array::from_fn(|i| atol + self.y[i].abs().max(y_new[i].abs()) * rtol);
            let error_norm = P::error_norm(&self.k, h, &scale);
            if error_norm < 1.0 {
                let mut factor = if error_norm == 0.0 {
                    MAX_FACTOR
                } else {
                    MAX_FACTOR.min(SAFETY * error_norm.powf(exponent))
                };
                if step_rejected {
                    factor = factor.min(1.0);
                }
                self.h_abs = h_abs * factor;
                self.h_previous = h;
                self.t_old = t;
                self.y_old = self.y;
                self.t = t_new;
                self.y = y_new;
                self.f_y = P::f_new(&self.k);
                self.dense = None;
                self.stats.accepted += 1;
                return Ok(());
            }
            if !y_new.iter().all(|v| v.is_finite()) && h_abs * MIN_FACTOR < min_step {
                return Err(IntegrationError::NonFinite { t_secs: t });
            }
            // A NaN norm compares false in `max`, so a non-finite trial shrinks by MIN_FACTOR.
            h_abs *= MIN_FACTOR.max(SAFETY * error_norm.powf(exponent));
            step_rejected = true;
            self.stats.rejected += 1;
        }
    }

    /// The state on the last accepted step at `t_secs ∈ [t_old, t]`, by the pair's dense output.
    pub fn dense_at(&mut self, t_secs: f64) -> State {
        if t_secs == self.t {
            return self.y;
        }
        let dense = match self.dense {
            Some(dense) => dense,
            None => {
                let (dense, evaluations) =
                    P::dense(&self.f, &self.y_old, &self.y, self.h_previous, &mut self.k);
                self.stats.rhs_evaluations += evaluations;
                self.dense = Some(dense);
                dense
            }
        };
        let theta = (t_secs - self.t_old) / self.h_previous;
        P::eval(&dense, &self.y_old, self.h_previous, theta)
    }

    /// Time reached, s.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// State reached.
    pub fn y(&self) -> &State {
        &self.y
    }

    /// Whether `t_bound` has been reached.
    pub fn finished(&self) -> bool {
        self.t >= self.t_bound
    }

    /// Counters so far.
    pub fn stats(&self) -> StepStats {
        self.stats
    }
}

/// Explicit stages `k[s] = f(y + h·Σ_{j<s} a[s][j]·k[j])` for `s` in `stages`.
#[inline(always)]
pub(crate) fn explicit_stages<S: Real, const W: usize>(
    f: &impl Rhs<S>,
    y: &State<S>,
    h: f64,
    a: &[[f64; W]],
    stages: std::ops::Range<usize>,
    k: &mut Stages<S>,
) {
    let h = S::splat(h);
    for s in stages {
        let mut dy = [S::splat(0.0); 4];
        for (j, &a_sj) in a[s][..s].iter().enumerate() {
            let a_sj = S::splat(a_sj);
            for i in 0..4 {
                dy[i] = dy[i] + a_sj * k[j][i];
            }
        }
        k[s] = f.eval(&std::array::from_fn(|i| y[i] + h * dy[i]));
    }
}

/// `y + h·Σ_j b[j]·k[j]`.
#[inline(always)]
pub(crate) fn combine<S: Real>(y: &State<S>, h: f64, b: &[f64], k: &Stages<S>) -> State<S> {
    let mut sum = [S::splat(0.0); 4];
    for (j, &b_j) in b.iter().enumerate() {
        let b_j = S::splat(b_j);
        for i in 0..4 {
            sum[i] = sum[i] + b_j * k[j][i];
        }
    }
    let h = S::splat(h);
    std::array::from_fn(|i| y[i] + h * sum[i])
}
