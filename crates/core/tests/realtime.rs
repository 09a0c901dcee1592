//! The per-frame stepper as the browser drives it.

use glam::DVec2;
use twolinks_core::realtime::{AdvanceError, RealtimeConfig, RealtimeStepper};
use twolinks_core::{JointDamping, Params, SEED_INITIAL_STATE};

fn seed_stepper() -> RealtimeStepper {
    RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, RealtimeConfig::default())
        .expect("seed is valid")
}

fn finite(stepper: &RealtimeStepper) -> bool {
    stepper.state().iter().all(|v| v.is_finite()) && stepper.energy().is_finite()
}

#[test]
fn a_hidden_tab_frame_of_10_s_is_capped_not_caught_up() {
    let mut stepper = seed_stepper();
    let report = stepper.advance(10.0).expect("finite dt");
    let max_frame = stepper.config().max_frame_secs;
    assert!(finite(&stepper));
    assert!(
        (stepper.t_secs() - max_frame).abs() <= stepper.config().substep_secs,
        "t = {}",
        stepper.t_secs()
    );
    assert!((report.dropped_secs - (10.0 - max_frame)).abs() < 1e-12);
    assert!(report.fault.is_none());
}

#[test]
fn sixty_hz_frames_advance_simulated_time_with_wall_time() {
    let mut stepper = seed_stepper();
    for _ in 0..600 {
        stepper.advance(1.0 / 60.0).expect("finite dt");
    }
    assert!(
        (stepper.t_secs() - 10.0).abs() <= stepper.config().substep_secs,
        "t = {}",
        stepper.t_secs()
    );
}

#[test]
fn energy_holds_under_constant_gravity_over_a_minute_of_frames() {
    let mut stepper = seed_stepper();
    let energy_0 = stepper.energy();
    let mut worst = 0.0_f64;
    for frame in 0..3600 {
        // Uneven frame times, as a real browser delivers them.
        let dt = if frame % 7 == 0 {
            1.0 / 30.0
        } else {
            1.0 / 60.0
        };
        stepper.advance(dt).expect("finite dt");
        worst = worst.max((stepper.energy() - energy_0).abs() / energy_0);
    }
    // gl4 at 0.5 ms: the error stays bounded near 1e-6 on this violent scenario (the drift table
    // in docs/BENCHMARKS.md).
    assert!(worst < 3e-6, "relative energy error reached {worst:e}");
}

#[test]
fn gravity_flipping_every_frame_stays_finite() {
    let mut stepper = seed_stepper();
    for frame in 0..2000 {
        let g = if frame % 2 == 0 {
            DVec2::new(0.0, -9.8)
        } else {
            DVec2::new(9.8, 9.8)
        };
        stepper.set_gravity(g).expect("finite gravity");
        let report = stepper
            .advance(if frame % 100 == 0 { 5.0 } else { 1.0 / 60.0 })
            .expect("finite dt");
        assert!(report.fault.is_none(), "frame {frame}: {report:?}");
        assert!(finite(&stepper), "frame {frame}: {:?}", stepper.state());
    }
}

#[test]
fn a_step_that_overflows_keeps_the_last_good_state_and_says_so() {
    let mut stepper = seed_stepper();
    stepper.advance(0.05).expect("finite dt");
    let before = *stepper.state();
    let t_before = stepper.t_secs();
    stepper
        .set_gravity(DVec2::new(1e307, -1e307))
        .expect("finite, if absurd");
    let report = stepper.advance(1.0 / 60.0).expect("finite dt");
    let fault = report.fault.expect("the overflow is reported");
    assert_eq!(*stepper.state(), before);
    assert_eq!(stepper.t_secs(), t_before);
    assert_eq!(fault.t_secs, t_before);
    // Back to sane gravity, it runs on from there.
    stepper.set_gravity(DVec2::new(0.0, -9.8)).expect("finite");
    let report = stepper.advance(1.0 / 60.0).expect("finite dt");
    assert!(report.fault.is_none() && report.substeps > 0 && finite(&stepper));
}

#[test]
fn bad_inputs_are_refused_and_change_nothing() {
    let mut stepper = seed_stepper();
    stepper.advance(0.1).expect("finite dt");
    let state = *stepper.state();
    for dt in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            stepper.advance(dt),
            Err(AdvanceError::InvalidFrameDt(_))
        ));
    }
    let error = stepper
        .set_gravity(DVec2::new(f64::NAN, 0.0))
        .expect_err("NaN gravity");
    assert_eq!(error.field, "g_x");
    let error = stepper
        .set_params(Params {
            l_b: -1.0,
            ..Params::SEED
        })
        .expect_err("negative length");
    assert_eq!(error.field, "l_b");
    let error = stepper
        .set_state([0.0, f64::INFINITY, 0.0, 0.0])
        .expect_err("infinite angle");
    assert_eq!(error.field, "theta_b");
    let error = stepper
        .set_damping(JointDamping {
            c_a: -0.1,
            c_b: 0.0,
        })
        .expect_err("negative damping");
    assert_eq!(error.field, "c_a");
    assert_eq!(*stepper.state(), state);
    assert_eq!(stepper.model().params().gravity(), DVec2::new(0.0, -9.8));
    assert_eq!(stepper.model().params().l_b, Params::SEED.l_b);
}

#[test]
fn damping_drains_energy_and_the_pendulum_settles_hanging_down() {
    let mut stepper = seed_stepper();
    stepper
        .set_damping(JointDamping {
            c_a: 5e-3,
            c_b: 2e-3,
        })
        .expect("valid damping");
    let mut energy = stepper.energy();
    for _ in 0..60 {
        for _ in 0..30 {
            stepper.advance(1.0 / 60.0).expect("finite dt");
        }
        let now = stepper.energy();
        assert!(now <= energy + 1e-12, "energy rose from {energy} to {now}");
        energy = now;
    }
    let [theta_a, theta_b, omega_a, omega_b] = *stepper.state();
    let down = -std::f64::consts::FRAC_PI_2;
    let wrapped = |angle: f64| {
        (angle - down + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI
    };
    assert!(
        wrapped(theta_a).abs() < 0.05 && wrapped(theta_b).abs() < 0.05,
        "{theta_a} {theta_b}"
    );
    assert!(omega_a.abs() < 0.1 && omega_b.abs() < 0.1);
}

#[test]
fn the_trace_follows_the_outer_end_and_stays_bounded() {
    // One point per sub-step, so the newest point is the current outer end.
    let substep_secs = RealtimeConfig::default().substep_secs;
    let config = RealtimeConfig {
        trace_capacity: 100,
        trace_interval_secs: substep_secs,
        ..RealtimeConfig::default()
    };
    let mut stepper =
        RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, config).expect("valid");
    for _ in 0..120 {
        stepper.advance(1.0 / 60.0).expect("finite dt");
    }
    let trace = stepper.trace();
    assert_eq!(trace.len(), 100);
    let latest = trace.latest().expect("points");
    let (_, b_end) = stepper.model().ends(stepper.state());
    assert!((latest.x_m - b_end.x).abs() < 1e-12 && (latest.y_m - b_end.y).abs() < 1e-12);
    let times: Vec<f64> = trace.iter().map(|p| p.t_secs).collect();
    assert!(
        times.windows(2).all(|w| w[1] > w[0]),
        "oldest first, strictly increasing"
    );
    let spacing = times[1] - times[0];
    assert!(
        (spacing - config.trace_interval_secs).abs() < 1e-9,
        "spacing {spacing}"
    );
    stepper.clear_trace();
    assert_eq!(stepper.trace().len(), 1);
    stepper.reset();
    assert_eq!(*stepper.state(), SEED_INITIAL_STATE);
    assert_eq!(stepper.t_secs(), 0.0);
}
