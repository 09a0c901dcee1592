//! DOP853: explicit Runge–Kutta of order 8 with a 5th/3rd-order error estimate and a
//! 7th-order dense output, as scipy's `DOP853` (itself Hairer's Fortran algorithm).

use super::Rhs;
use super::adaptive::{AdaptivePair, Stages, combine, explicit_stages};
use super::dop853_coefficients::{
    A, B, D, E3, E5, INTERPOLATOR_POWER, N_STAGES, N_STAGES_EXTENDED,
};
use crate::State;
use crate::scalar::Real;

/// One DOP853 step of `h` from `y` with `k[0] = f(y)` given: fills `k[1..N_STAGES]`, returns
/// the 8th-order `y_new` and leaves `f(y_new)` in `k[N_STAGES]` (first same as last). Generic,
/// so the tangent stepper takes exactly the adaptive solver's steps in dual numbers.
#[inline(always)]
pub(crate) fn dop853_step<S: Real>(
    f: &impl Rhs<S>,
    y: &State<S>,
    h: f64,
    k: &mut Stages<S>,
) -> State<S> {
    explicit_stages(f, y, h, &A, 1..N_STAGES, k);
    let y_new = combine(y, h, &B, k);
    k[N_STAGES] = f.eval(&y_new);
    y_new
}

/// DOP853 steps of sizes the caller chooses, in any number type, keeping `f(y)` from the
/// end of one step for the start of the next.
pub(crate) struct Dop853Steps<S: Real> {
    k: Stages<S>,
}

impl<S: Real> Dop853Steps<S> {
    /// Ready to step from `y`.
    pub(crate) fn new(f: &impl Rhs<S>, y: &State<S>) -> Self {
        let mut k = [[S::splat(0.0); 4]; 16];
        k[0] = f.eval(y);
        Self { k }
    }

    /// `y ← y_new` over `h`; `N_STAGES` evaluations of `f`.
    #[inline]
    pub(crate) fn step(&mut self, f: &impl Rhs<S>, y: &mut State<S>, h: f64) {
        *y = dop853_step(f, y, h, &mut self.k);
        self.k[0] = self.k[N_STAGES];
    }
}

/// The DOP853 method (`solve_ivp(method='DOP853')`).
#[derive(Clone, Copy, Debug)]
pub struct Dop853;

impl AdaptivePair for Dop853 {
    const ERROR_ESTIMATOR_ORDER: f64 = 7.0;
    /// scipy's `F`: seven polynomial coefficients, each a state-shaped vector.
    type Dense = [State; INTERPOLATOR_POWER];

    #[inline]
    fn step(f: &impl Rhs, y: &State, h: f64, k: &mut Stages) -> (State, u64) {
        (dop853_step(f, y, h, k), N_STAGES as u64)
    }

    /// scipy's `_estimate_error_norm`: `|h|·‖e₅‖² / √((‖e₅‖² + 0.01‖e₃‖²)·n)`.
    #[inline]
    fn error_norm(k: &Stages, h: f64, scale: &State) -> f64 {
        let (mut err5, mut err3) = ([0.0; 4], [0.0; 4]);
        for j in 0..=N_STAGES {
            for i in 0..4 {
                err5[i] += E5[j] * k[j][i];
                err3[i] += E3[j] * k[j][i];
            }
        }
        let err5_norm_2: f64 = (0..4).map(|i| (err5[i] / scale[i]).powi(2)).sum();
        let err3_norm_2: f64 = (0..4).map(|i| (err3[i] / scale[i]).powi(2)).sum();
        if err5_norm_2 == 0.0 && err3_norm_2 == 0.0 {
            return 0.0;
        }
        let denominator = err5_norm_2 + 0.01 * err3_norm_2;
        h.abs() * err5_norm_2 / (denominator * 4.0).sqrt()
    }

    fn f_new(k: &Stages) -> State {
        k[N_STAGES]
    }

    fn dense(
        f: &impl Rhs,
        y_old: &State,
        y_new: &State,
        h: f64,
        k: &mut Stages,
    ) -> (Self::Dense, u64) {
        explicit_stages(f, y_old, h, &A, N_STAGES + 1..N_STAGES_EXTENDED, k);
        let (f_old, f_new) = (k[0], k[N_STAGES]);
        let delta_y: State = std::array::from_fn(|i| y_new[i] - y_old[i]);
        let mut poly = [[0.0; 4]; INTERPOLATOR_POWER];
        poly[0] = delta_y;
        poly[1] = std::array::from_fn(|i| h * f_old[i] - delta_y[i]);
        poly[2] = std::array::from_fn(|i| 2.0 * delta_y[i] - h * (f_new[i] + f_old[i]));
        for (row, d) in poly[3..].iter_mut().zip(&D) {
            for (j, &d_j) in d.iter().enumerate() {
                for i in 0..4 {
                    row[i] += d_j * k[j][i];
                }
            }
            for value in row.iter_mut() {
                *value *= h;
            }
        }
        (poly, (N_STAGES_EXTENDED - N_STAGES - 1) as u64)
    }

    /// Horner-like nesting in `θ` and `1 − θ`, as scipy's `Dop853DenseOutput`.
    fn eval(poly: &Self::Dense, y_old: &State, _h: f64, theta: f64) -> State {
        let mut y = [0.0; 4];
        for (index, coefficient) in poly.iter().rev().enumerate() {
            let factor = if index % 2 == 0 { theta } else { 1.0 - theta };
            for i in 0..4 {
                y[i] = (y[i] + coefficient[i]) * factor;
            }
        }
        std::array::from_fn(|i| y[i] + y_old[i])
    }
}
