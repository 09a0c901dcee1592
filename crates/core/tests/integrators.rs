//! Each integrator on problems whose answers are known, and energy under constant gravity.

use twolinks_core::integrate::{
    Adaptive, Dop853, Dopri5, FixedMethod, GL4_MAX_ITERATIONS, MethodSettings, Rhs, Tolerances,
    gauss_legendre_step, rk4_step, sample_trajectory, sample_trajectory_at,
};
use twolinks_core::{Model, Params, SEED_INITIAL_STATE, State};

/// Two uncoupled harmonic oscillators, θ̈ = −ω²θ: exact solution known.
struct Oscillators;

impl Rhs for Oscillators {
    fn eval(&self, x: &State) -> State {
        [x[2], x[3], -x[0], -4.0 * x[1]]
    }
}

fn exact(t: f64) -> State {
    [t.cos(), (2.0 * t).cos(), -t.sin(), -2.0 * (2.0 * t).sin()]
}

fn max_error(a: &State, b: &State) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

#[test]
fn fixed_step_methods_converge_at_fourth_order() {
    for method in [FixedMethod::Rk4, FixedMethod::Gl4] {
        let error_at = |h: f64| {
            let mut x = exact(0.0);
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let steps = (2.0 / h).round() as usize;
            for _ in 0..steps {
                method.step(&Oscillators, &mut x, h);
            }
            max_error(&x, &exact(2.0))
        };
        let ratio = error_at(0.02) / error_at(0.01);
        assert!(
            (13.0..19.0).contains(&ratio),
            "{}: halving h divided the error by {ratio}",
            method.name()
        );
    }
}

#[test]
fn adaptive_methods_meet_their_tolerance_with_dense_output_between_steps() {
    let tolerances = Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    };
    let mut dopri5 = Adaptive::<Dopri5, _>::new(Oscillators, 0.0, exact(0.0), 10.0, tolerances);
    let mut dop853 = Adaptive::<Dop853, _>::new(Oscillators, 0.0, exact(0.0), 10.0, tolerances);
    let mut checked = 0;
    while !dop853.finished() {
        let t_before = dop853.t();
        dop853.step().expect("smooth problem");
        let t_mid = 0.5 * (t_before + dop853.t());
        assert!(
            max_error(&dop853.dense_at(t_mid), &exact(t_mid)) < 1e-8,
            "dop853 dense at {t_mid}"
        );
        checked += 1;
    }
    while !dopri5.finished() {
        let t_before = dopri5.t();
        dopri5.step().expect("smooth problem");
        let t_mid = 0.5 * (t_before + dopri5.t());
        assert!(
            max_error(&dopri5.dense_at(t_mid), &exact(t_mid)) < 1e-7,
            "dopri5 dense at {t_mid}"
        );
    }
    assert!(checked > 5);
    assert_eq!(dop853.t(), 10.0);
    assert!(max_error(dop853.y(), &exact(10.0)) < 1e-8);
    assert!(max_error(dopri5.y(), &exact(10.0)) < 1e-8);
    // The 8th-order method needs far fewer evaluations for the same tolerance.
    assert!(dop853.stats().rhs_evaluations < dopri5.stats().rhs_evaluations);
}

/// Largest relative energy error over `duration` under constant gravity from `x0`.
fn energy_error(model: &Model, x0: &State, duration: f64, settings: MethodSettings) -> f64 {
    let energy_0 = model.energy(x0);
    let scale = model.kinetic_energy(x0).abs() + model.potential_energy(x0).abs();
    let mut worst = 0.0_f64;
    sample_trajectory(model, x0, duration, 2001, settings, |_, x| {
        worst = worst.max((model.energy(x) - energy_0).abs() / scale);
    })
    .expect("integrates");
    worst
}

#[test]
fn energy_is_conserved_by_every_integrator_with_stated_bounds() {
    let model = Model::new(Params::SEED).expect("valid");
    let sideways = Model::new(Params {
        g_x: 7.0,
        g_y: -3.0,
        ..Params::SEED
    })
    .expect("valid");
    let tolerances = Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    };
    // (settings, bound): measured worst over 20 s on these two runs was 3.7e-9, 9.3e-9, 5.7e-7
    // and 6.7e-7; each bound sits about 3x above.
    let cases = [
        (MethodSettings::Dop853(tolerances), 1e-8),
        (MethodSettings::Dopri5(tolerances), 3e-8),
        (
            MethodSettings::Fixed {
                method: FixedMethod::Rk4,
                dt_secs: 2.5e-4,
            },
            3e-6,
        ),
        (
            MethodSettings::Fixed {
                method: FixedMethod::Gl4,
                dt_secs: 5e-4,
            },
            3e-6,
        ),
    ];
    for (model, x0) in [
        (&model, SEED_INITIAL_STATE),
        (&sideways, [0.3, 2.0, 1.0, -3.0]),
    ] {
        for (settings, bound) in cases {
            let error = energy_error(model, &x0, 20.0, settings);
            assert!(
                error <= bound,
                "{settings:?}: relative energy error {error:e} > {bound:e}"
            );
        }
    }
}

#[test]
fn gauss_legendre_keeps_energy_bounded_where_rk4_drifts() {
    // Same step, same 120 s: RK4 loses energy steadily, the symplectic method does not.
    let model = Model::new(Params::SEED).expect("valid");
    let energy_0 = model.energy(&SEED_INITIAL_STATE);
    let run = |method: FixedMethod| {
        let mut x = SEED_INITIAL_STATE;
        for _ in 0..120_000 {
            method.step(&model, &mut x, 1e-3);
        }
        (model.energy(&x) - energy_0).abs() / energy_0
    };
    let (gl4, rk4) = (run(FixedMethod::Gl4), run(FixedMethod::Rk4));
    assert!(gl4 < 1e-4 && rk4 > 10.0 * gl4, "gl4 {gl4:e}, rk4 {rk4:e}");
}

#[test]
fn batch_and_f32_lanes_step_like_the_single_f64_path() {
    let model = Model::new(Params::SEED).expect("valid");
    let mut batch = vec![SEED_INITIAL_STATE; 3];
    twolinks_core::integrate::rk4_step_batch(&model, &mut batch, 1e-3);
    let mut single = SEED_INITIAL_STATE;
    rk4_step(&model, &mut single, 1e-3);
    assert!(batch.iter().all(|x| *x == single));
    // gl4 in f32 lanes, one step from each state of a 4 s f64 run: converged at f32's
    // round-off in a few iterations (a threshold at f64's kept some running to the cap), and
    // as near the f64 step as f32 can be.
    let mut x = SEED_INITIAL_STATE;
    let (mut worst_iterations, mut worst_error) = (0, 0.0_f64);
    for _ in 0..4000 {
        #[allow(clippy::cast_possible_truncation)] // f32 lanes are the point
        let mut lanes: [f32; 4] = x.map(|v| v as f32);
        let start = lanes.map(f64::from);
        worst_iterations = worst_iterations.max(gauss_legendre_step(&model, &mut lanes, 1e-3));
        let mut reference = start;
        gauss_legendre_step(&model, &mut reference, 1e-3);
        for (lane, value) in lanes.iter().zip(reference) {
            let error = (f64::from(*lane) - value).abs() / (1.0 + value.abs());
            worst_error = worst_error.max(error / f64::from(f32::EPSILON));
        }
        gauss_legendre_step(&model, &mut x, 1e-3);
    }
    println!("f32 lanes: at most {worst_iterations} iterations, {worst_error} f32 epsilons off");
    assert!(
        worst_iterations <= GL4_MAX_ITERATIONS / 4,
        "f32 lanes took {worst_iterations} iterations"
    );
    assert!(worst_error < 16.0, "f32 lanes {worst_error} epsilons off");
}

#[test]
fn samples_at_given_times_equal_the_evenly_spaced_samples_bit_for_bit() {
    let model = Model::new(Params::SEED).expect("seed");
    let tolerances = Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    };
    let fixed = MethodSettings::Fixed {
        method: FixedMethod::Rk4,
        dt_secs: 1e-3,
    };
    for settings in [MethodSettings::Dop853(tolerances), fixed] {
        let mut even = Vec::new();
        sample_trajectory(&model, &SEED_INITIAL_STATE, 1.75, 8, settings, |t, x| {
            even.push((t, *x));
        })
        .expect("runs");
        let times: Vec<f64> = even.iter().map(|(t, _)| *t).collect();
        let mut given = Vec::new();
        sample_trajectory_at(&model, &SEED_INITIAL_STATE, &times, settings, |t, x| {
            given.push((t, *x));
        })
        .expect("runs");
        assert_eq!(given, even, "{settings:?}");
        // A repeated time and a start later than 0 sample the same trajectory.
        let mut repeated = Vec::new();
        let later = [times[2], times[2], times[7]];
        sample_trajectory_at(&model, &SEED_INITIAL_STATE, &later, settings, |_, x| {
            repeated.push(*x);
        })
        .expect("runs");
        assert_eq!(repeated[0], repeated[1]);
        let scale = if matches!(settings, MethodSettings::Fixed { .. }) {
            1e-6
        } else {
            1e-8
        };
        assert!(max_error(&repeated[2], &even[7].1) < scale, "{settings:?}");
    }
}

#[test]
fn sample_times_that_go_back_or_are_not_finite_are_refused_by_name() {
    let model = Model::new(Params::SEED).expect("seed");
    let settings = MethodSettings::Dop853(Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    });
    let refuse = |times: &[f64]| {
        sample_trajectory_at(&model, &SEED_INITIAL_STATE, times, settings, |_, _| {})
            .expect_err("refused")
            .to_string()
    };
    assert_eq!(
        refuse(&[0.0, 1.0, 0.5]),
        "times must be in increasing order"
    );
    assert_eq!(
        refuse(&[0.0, f64::NAN]),
        "times must be a finite number (got NaN)"
    );
    assert_eq!(refuse(&[-1.0, 1.0]), "times must be >= 0 (got -1)");
    assert_eq!(refuse(&[0.0, 0.0]), "times must be > 0 (got 0)");
    assert_eq!(refuse(&[]), "times must be > 0 (got 0)");
}
