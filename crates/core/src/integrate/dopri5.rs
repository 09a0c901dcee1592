//! Dormand–Prince 5(4) with Shampine's quartic dense output: scipy's `RK45`, same tableau.

use super::Rhs;
use super::adaptive::{AdaptivePair, Stages, combine, explicit_stages, rms};
use crate::State;

/// The Dormand–Prince 5(4) pair (`solve_ivp(method='RK45')`).
#[derive(Clone, Copy, Debug)]
pub struct Dopri5;

const N_STAGES: usize = 6;
/// Rows 1–5 of the tableau (row 0 is empty).
const A: [[f64; 5]; N_STAGES] = [
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
];
const B: [f64; N_STAGES] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
const E: [f64; N_STAGES + 1] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// Dense output: `y(θ) = y_old + h·Σ_j (Kᵀ·P)[:, j]·θ^(j+1)`, Shampine's optimal `c₆`.
const P: [[f64; 4]; N_STAGES + 1] = [
    [
        1.0,
        -8048581381.0 / 2820520608.0,
        8663915743.0 / 2820520608.0,
        -12715105075.0 / 11282082432.0,
    ],
    [0.0, 0.0, 0.0, 0.0],
    [
        0.0,
        131558114200.0 / 32700410799.0,
        -68118460800.0 / 10900136933.0,
        87487479700.0 / 32700410799.0,
    ],
    [
        0.0,
        -1754552775.0 / 470086768.0,
        14199869525.0 / 1410260304.0,
        -10690763975.0 / 1880347072.0,
    ],
    [
        0.0,
        127303824393.0 / 49829197408.0,
        -318862633887.0 / 49829197408.0,
        701980252875.0 / 199316789632.0,
    ],
    [
        0.0,
        -282668133.0 / 205662961.0,
        2019193451.0 / 616988883.0,
        -1453857185.0 / 822651844.0,
    ],
    [
        0.0,
        40617522.0 / 29380423.0,
        -110615467.0 / 29380423.0,
        69997945.0 / 29380423.0,
    ],
];

impl AdaptivePair for Dopri5 {
    const ERROR_ESTIMATOR_ORDER: f64 = 4.0;
    /// `Q = Kᵀ·P`, indexed `[power][component]`.
    type Dense = [State; 4];

    #[inline]
    fn step(f: &impl Rhs, y: &State, h: f64, k: &mut Stages) -> (State, u64) {
        explicit_stages(f, y, h, &A, 1..N_STAGES, k);
        let y_new = combine(y, h, &B, k);
        k[N_STAGES] = f.eval(&y_new);
        (y_new, N_STAGES as u64)
    }

    #[inline]
    fn error_norm(k: &Stages, h: f64, scale: &State) -> f64 {
        let mut err = [0.0; 4];
        for (j, &e_j) in E.iter().enumerate() {
            for i in 0..4 {
                err[i] += e_j * k[j][i];
            }
        }
        rms(&std::array::from_fn(|i| err[i] * h / scale[i]))
    }

    fn f_new(k: &Stages) -> State {
        k[N_STAGES]
    }

    fn dense(
        _f: &impl Rhs,
        _y_old: &State,
        _y_new: &State,
        _h: f64,
        k: &mut Stages,
    ) -> (Self::Dense, u64) {
        let mut q = [[0.0; 4]; 4];
        for (s, p_s) in P.iter().enumerate() {
            for (power, &p) in p_s.iter().enumerate() {
                for i in 0..4 {
                    q[power][i] += k[s][i] * p;
                }
            }
        }
        (q, 0)
    }

    fn eval(q: &Self::Dense, y_old: &State, h: f64, theta: f64) -> State {
        let mut y = *y_old;
        let mut theta_power = theta;
        for q_j in q {
            for i in 0..4 {
                y[i] += h * q_j[i] * theta_power;
            }
            theta_power *= theta;
        }
        y
    }
}
