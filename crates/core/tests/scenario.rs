//! The seed's icon run: the solver's own steps, accurate to its tolerance.

use twolinks_core::integrate::{MethodSettings, Tolerances, sample_trajectory};
use twolinks_core::scenario::{SeedRunError, seed_run};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, SEED_INITIAL_STATE};

#[test]
fn the_seed_run_samples_each_step_from_the_start_to_the_end() {
    let model = Model::new(Params::SEED).expect("seed");
    let samples = seed_run(&model, SEED_INITIAL_STATE, SEED_DURATION_SECS).expect("runs");
    let first = samples.first().expect("samples");
    let (a_end_0, b_end_0) = model.ends(&SEED_INITIAL_STATE);
    assert_eq!(
        (first.t_secs, first.a_end_m, first.b_end_m),
        (0.0, a_end_0, b_end_0)
    );
    let last = samples.last().expect("samples");
    assert_eq!(last.t_secs, SEED_DURATION_SECS);
    assert!(samples.windows(2).all(|w| w[1].t_secs > w[0].t_secs));
    // Far fewer samples than a fixed 1 ms grid: the solver's steps, not a sampling grid.
    assert!(
        samples.len() > 20 && samples.len() < 1000,
        "{} samples",
        samples.len()
    );
    // a′ stays on its circle.
    let a_reach_m = Params::SEED.x_a + 0.5 * Params::SEED.l_a;
    assert!(
        samples
            .iter()
            .all(|s| (s.a_end_m.length() - a_reach_m).abs() < 1e-12)
    );
    // The end agrees with a tight DOP853 run to about the run's tolerance.
    let mut reference = SEED_INITIAL_STATE;
    let tight = MethodSettings::Dop853(Tolerances {
        rtol: 1e-12,
        atol: 1e-12,
    });
    sample_trajectory(
        &model,
        &SEED_INITIAL_STATE,
        SEED_DURATION_SECS,
        2,
        tight,
        |_, x| reference = *x,
    )
    .expect("reference runs");
    let miss_m = last.b_end_m.distance(model.ends(&reference).1);
    assert!(miss_m < 1e-5, "b′ at the end is {miss_m:e} m off");
}

#[test]
fn a_bad_duration_or_state_is_refused() {
    let model = Model::new(Params::SEED).expect("seed");
    for duration_secs in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let error = seed_run(&model, SEED_INITIAL_STATE, duration_secs).expect_err("bad");
        assert!(matches!(error, SeedRunError::Duration(_)), "{error}");
    }
    let error = seed_run(&model, [0.0, f64::NAN, 0.0, 0.0], 1.0).expect_err("NaN θb");
    assert!(error.to_string().contains("theta_b"), "{error}");
}
