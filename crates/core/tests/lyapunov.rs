//! Lyapunov exponents from the tangent dynamics: the tangent stepper against finite
//! differences of the flow, the spectrum's symmetries under the Hamiltonian flow (T = 1000 s
//! at the seed's start), its sum under damping against the flow's divergence, and the
//! finite-time exponent of a regular and a chaotic start.

use std::f64::consts::FRAC_PI_2;
use std::sync::OnceLock;
use twolinks_core::integrate::{
    Adaptive, Dop853, FixedMethod, MethodSettings, SolveError, Tolerances, sample_trajectory,
};
use twolinks_core::lyapunov::{
    LyapunovSpectrum, TangentFlow, TangentMethod, finite_time_lyapunov, lyapunov_spectrum,
    time_unit_secs,
};
use twolinks_core::{JointDamping, Model, Params, SEED_INITIAL_STATE, State};

const DOP853: TangentMethod = TangentMethod::Dop853(Tolerances {
    rtol: 1e-10,
    atol: 1e-10,
});
const RK4: TangentMethod = TangentMethod::Rk4 { dt_secs: 1e-3 };
/// The long runs' `T`, s: thousands of Lyapunov times at the seed's start.
const LONG_SECS: f64 = 1000.0;
const RENORM_INTERVAL_SECS: f64 = 0.1;

fn seed_model() -> Model {
    Model::new(Params::SEED).expect("the seed's constants are valid")
}

/// The seed's spectrum at the default interval, computed once for the tests that share it.
fn seed_spectrum_default() -> &'static LyapunovSpectrum {
    static SPECTRUM: OnceLock<LyapunovSpectrum> = OnceLock::new();
    SPECTRUM.get_or_init(|| seed_spectrum(RENORM_INTERVAL_SECS))
}

fn seed_spectrum(renorm_interval_secs: f64) -> LyapunovSpectrum {
    lyapunov_spectrum(
        &seed_model(),
        &SEED_INITIAL_STATE,
        LONG_SECS,
        renorm_interval_secs,
        DOP853,
    )
    .expect("integrates")
}

/// `ln det M(x)` of the speed rows' mass matrix.
fn ln_det_mass(model: &Model, x: &State) -> f64 {
    let [[m_aa, m_ab], [_, m_bb]] = model.speed_mass_matrix(x);
    (m_aa * m_bb - m_ab * m_ab).ln()
}

#[test]
fn tangents_are_the_derivative_of_the_flow() {
    let model = seed_model();
    let start = SEED_INITIAL_STATE;
    let duration_secs = 1.0;
    let direction = [0.3, -0.2, 1.1, 0.7];
    for (method, settings) in [
        (
            DOP853,
            MethodSettings::Dop853(Tolerances {
                rtol: 1e-10,
                atol: 1e-10,
            }),
        ),
        (
            RK4,
            MethodSettings::Fixed {
                method: FixedMethod::Rk4,
                dt_secs: 1e-3,
            },
        ),
    ] {
        let mut flow =
            TangentFlow::new(&model, &start, &[direction], duration_secs, method).expect("valid");
        while !flow.finished() {
            flow.step().expect("integrates");
        }
        let [tangent] = flow.tangents();
        // Central differences of the flow map itself.
        let end = |sign: f64| {
            let eps = 1e-7;
            let x0: State = std::array::from_fn(|i| start[i] + sign * eps * direction[i]);
            let mut last = x0;
            sample_trajectory(&model, &x0, duration_secs, 2, settings, |_, x| last = *x)
                .expect("integrates");
            last.map(|v| v / (2.0 * eps))
        };
        let (plus, minus) = (end(1.0), end(-1.0));
        let norm = tangent.iter().fold(0.0_f64, |acc, v| acc.max(v.abs()));
        for i in 0..4 {
            let difference = plus[i] - minus[i];
            assert!(
                (tangent[i] - difference).abs() < 1e-5 * norm,
                "{method:?}, component {i}: {} against {difference}",
                tangent[i]
            );
        }
    }
}

#[test]
fn the_dop853_tangent_stepper_steps_exactly_the_adaptive_solvers_trajectory() {
    let model = seed_model();
    let tolerances = Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    };
    let mut solver = Adaptive::<Dop853, _>::new(&model, 0.0, SEED_INITIAL_STATE, 5.0, tolerances);
    let mut flow = TangentFlow::new(
        &model,
        &SEED_INITIAL_STATE,
        &[[1.0, 0.0, 0.0, 0.0]],
        5.0,
        TangentMethod::Dop853(tolerances),
    )
    .expect("valid");
    while !flow.finished() {
        flow.step().expect("integrates");
        solver.step().expect("integrates");
        assert_eq!(flow.t_secs(), solver.t());
        assert_eq!(&flow.state(), solver.y());
    }
    assert!(solver.finished());
}

#[test]
fn the_hamiltonian_spectrum_sums_to_zero_in_opposite_pairs() {
    let model = seed_model();
    let spectrum = seed_spectrum_default();
    let [l1, l2, l3, l4] = spectrum.exponents_per_sec;
    assert!(l1 > 1.0, "{:?}", spectrum.exponents_per_sec);
    let sum = l1 + l2 + l3 + l4;
    assert!(sum.abs() < 1e-3 * l1, "sum {sum:e}, λ1 {l1}");
    assert!((l1 + l4).abs() < 0.02 * l1, "λ1 + λ4 = {:e}", l1 + l4);
    assert!((l2 + l3).abs() < 0.02 * l1, "λ2 + λ3 = {:e}", l2 + l3);
    // The sum is not zero at finite T but exactly the change of ln det M: the volume kept
    // is in (θ, p), not (θ, ω).
    let ln_det_change =
        ln_det_mass(&model, &SEED_INITIAL_STATE) - ln_det_mass(&model, &spectrum.final_state);
    assert!(
        (sum * LONG_SECS - ln_det_change).abs() < 1e-6,
        "ΣλT = {}, ln det M₀/M_T = {ln_det_change}",
        sum * LONG_SECS
    );
    // One tangent vector grows at λ1, as the finite-time exponent over the same run shows.
    let lambda_t =
        finite_time_lyapunov(&model, &SEED_INITIAL_STATE, LONG_SECS, DOP853).expect("integrates");
    assert!((lambda_t - l1).abs() < 1e-3 * l1, "λ_T {lambda_t}, λ1 {l1}");
}

#[test]
fn the_largest_exponent_does_not_depend_on_the_renormalisation_interval() {
    let l1_often = seed_spectrum_default().exponents_per_sec[0];
    let l1_seldom = seed_spectrum(10.0 * RENORM_INTERVAL_SECS).exponents_per_sec[0];
    assert!(
        (l1_often - l1_seldom).abs() < 0.01 * l1_often,
        "{l1_often} against {l1_seldom}"
    );
}

/// The damping's part of `tr J`, s⁻¹: `−((c_a + c_b)·M₄₄ + c_b·(M₃₃ + 2M₃₄))/det M`, from the
/// damping's generalised forces `D·ω` with `D = [[−c_a − c_b, c_b], [c_b, −c_b]]`: `tr(M⁻¹D)`.
fn damping_contraction_per_sec(model: &Model, x: &State) -> f64 {
    let JointDamping { c_a, c_b } = model.damping();
    let [[m_aa, m_ab], [_, m_bb]] = model.speed_mass_matrix(x);
    -((c_a + c_b) * m_bb + c_b * (m_aa + 2.0 * m_ab)) / (m_aa * m_bb - m_ab * m_ab)
}

#[test]
fn with_damping_the_sum_is_the_phase_space_contraction() {
    let mut model = seed_model();
    model
        .set_damping(JointDamping {
            c_a: 1e-5,
            c_b: 1e-5,
        })
        .expect("valid");
    let spectrum = lyapunov_spectrum(
        &model,
        &SEED_INITIAL_STATE,
        LONG_SECS,
        RENORM_INTERVAL_SECS,
        RK4,
    )
    .expect("integrates");
    // ∫ tr J dt along the same RK4 orbit: the damping's part by the step's own quadrature,
    // the rest exactly `−Δ ln det M`.
    let TangentMethod::Rk4 { dt_secs } = RK4 else {
        unreachable!("RK4 is the fixed-step method")
    };
    let mut x = SEED_INITIAL_STATE;
    let mut contraction = 0.0;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (LONG_SECS / dt_secs).ceil() as u64;
    #[allow(clippy::cast_precision_loss)]
    let h_secs = LONG_SECS / steps as f64;
    for _ in 0..steps {
        let (_, [integral]) = FixedMethod::Rk4.step_with_quadrature(&model, &mut x, h_secs, |y| {
            [damping_contraction_per_sec(&model, y)]
        });
        contraction += integral;
    }
    assert_eq!(x, spectrum.final_state, "the same orbit");
    let trace_integral = contraction + ln_det_mass(&model, &SEED_INITIAL_STATE)
        - ln_det_mass(&model, &spectrum.final_state);
    let sum: f64 = spectrum.exponents_per_sec.iter().sum();
    // Liouville: ΣλT = ln det Φ(T) = ∫ tr J dt, up to the method's error, for RK4's step map
    // keeps volume only to its order: 1.7e-5 apart here at 1 ms, 5e-7 at 0.5 ms.
    assert!(
        (sum * LONG_SECS - trace_integral).abs() < 1e-4 * trace_integral.abs(),
        "ΣλT = {}, ∫tr J dt = {trace_integral}",
        sum * LONG_SECS
    );
    // Damped, the mean contraction is of the order of its value at rest.
    let at_rest = damping_contraction_per_sec(&model, &[-FRAC_PI_2, -FRAC_PI_2, 0.0, 0.0]);
    assert!(
        sum < 0.0 && sum > 1.5 * at_rest,
        "Σλ {sum}, at rest {at_rest}"
    );
}

#[test]
fn a_start_near_rest_has_a_small_exponent_that_falls_with_t_and_the_seeds_a_large_one() {
    let model = seed_model();
    // 5.7° either side of straight down.
    let near_rest = [-FRAC_PI_2 + 0.1, -FRAC_PI_2 - 0.1, 0.0, 0.0];
    let lambdas: Vec<f64> = [50.0, 200.0, 800.0]
        .iter()
        .map(|&duration_secs| {
            finite_time_lyapunov(&model, &near_rest, duration_secs, DOP853).expect("integrates")
        })
        .collect();
    assert!(lambdas[0] < 0.2, "{lambdas:?}");
    assert!(
        lambdas[0] > lambdas[1] && lambdas[1] > lambdas[2],
        "{lambdas:?}"
    );
    let chaotic =
        finite_time_lyapunov(&model, &SEED_INITIAL_STATE, 50.0, DOP853).expect("integrates");
    assert!(chaotic > 1.0, "{chaotic}");
}

#[test]
fn without_gravity_the_time_unit_is_one_second() {
    let model = Model::new(Params {
        g_y: 0.0,
        ..Params::SEED
    })
    .expect("valid");
    assert_eq!(time_unit_secs(&model), 1.0);
    let spectrum =
        lyapunov_spectrum(&model, &[0.0, 1.0, 2.0, -1.0], 20.0, 0.1, DOP853).expect("integrates");
    assert_eq!(spectrum.time_unit_secs, 1.0);
    assert!(spectrum.exponents_per_sec.iter().all(|l| l.is_finite()));
}

#[test]
fn bad_settings_are_named() {
    let model = seed_model();
    let field = |result: Result<LyapunovSpectrum, SolveError>| match result {
        Err(SolveError::Setting(error)) => error.field,
        Err(SolveError::State(error)) => error.field,
        other => panic!("expected a refusal, got {other:?}"),
    };
    let start = SEED_INITIAL_STATE;
    assert_eq!(
        field(lyapunov_spectrum(&model, &start, -1.0, 0.1, DOP853)),
        "duration"
    );
    assert_eq!(
        field(lyapunov_spectrum(&model, &start, 1.0, 0.0, DOP853)),
        "renorm_interval"
    );
    let bad_dt = TangentMethod::Rk4 { dt_secs: f64::NAN };
    assert_eq!(
        field(lyapunov_spectrum(&model, &start, 1.0, 0.1, bad_dt)),
        "dt"
    );
    let bad_state = [0.0, f64::INFINITY, 0.0, 0.0];
    assert_eq!(
        field(lyapunov_spectrum(&model, &bad_state, 1.0, 0.1, DOP853)),
        "theta_b"
    );
}
