//! Posing the held point by inverse kinematics, as a paused pendulum is dragged into place.

use glam::DVec2;
use std::f64::consts::{FRAC_PI_2, TAU};
use twolinks_core::grab::GrabPoint;
use twolinks_core::realtime::{HandError, RealtimeConfig, RealtimeStepper};
use twolinks_core::{Params, SEED_INITIAL_STATE};

fn seed_stepper() -> RealtimeStepper {
    RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, RealtimeConfig::default())
        .expect("seed is valid")
}

fn held_at(stepper: &RealtimeStepper) -> DVec2 {
    let hand = stepper.hand().expect("held");
    hand.point
        .kinematics(stepper.model().params(), stepper.state())
        .0
}

/// Every kind of point, with its link (`true`: B) and distance from that link's pivot, m.
fn points() -> [(GrabPoint, bool, f64); 6] {
    let p = Params::SEED;
    [
        (GrabPoint::AEnd, false, p.x_a + 0.5 * p.l_a),
        (GrabPoint::LinkA { s_m: 0.07 }, false, 0.07),
        (GrabPoint::BEnd, true, p.x_b + 0.5 * p.l_b),
        (GrabPoint::LinkB { s_m: 0.12 }, true, 0.12),
        (GrabPoint::LinkB { s_m: -0.03 }, true, -0.03),
        // p itself: a point of link A at x_p.
        (GrabPoint::LinkB { s_m: 0.0 }, false, p.x_p),
    ]
}

/// Radii the point reaches, `(nearest, farthest)`, m.
fn reach_m(on_b: bool, s_m: f64) -> (f64, f64) {
    let x_p = Params::SEED.x_p;
    if on_b {
        ((x_p - s_m.abs()).abs(), x_p + s_m.abs())
    } else {
        (s_m.abs(), s_m.abs())
    }
}

#[test]
fn every_kind_of_point_reaches_reachable_targets() {
    for (point, on_b, s_m) in points() {
        let (near_m, far_m) = reach_m(on_b, s_m);
        for i in 0..24 {
            let angle_rad = TAU * f64::from(i) / 24.0 + 0.1;
            let fraction = f64::from(i % 5) / 4.0;
            let radius_m = near_m + fraction * (far_m - near_m);
            let target_m = radius_m * DVec2::new(angle_rad.cos(), angle_rad.sin());
            let mut stepper = seed_stepper();
            stepper.grab(point);
            let theta_b_before = stepper.state()[1];
            stepper.pose_held(target_m).expect("held, finite");
            let miss_m = held_at(&stepper).distance(target_m);
            assert!(miss_m < 1e-9, "{point:?} to {target_m}: {miss_m:e} m off");
            if !on_b {
                assert_eq!(stepper.state()[1], theta_b_before, "{point:?}: θb kept");
            }
        }
    }
}

#[test]
fn out_of_reach_targets_give_the_nearest_reachable_point() {
    for (point, on_b, s_m) in points() {
        let (near_m, far_m) = reach_m(on_b, s_m);
        for (radius_m, expected_m) in [(1.0, far_m), (0.5 * near_m, near_m)] {
            for angle_rad in [-2.0, 0.3, 2.5] {
                let direction = DVec2::new(f64::cos(angle_rad), f64::sin(angle_rad));
                let mut stepper = seed_stepper();
                stepper.grab(point);
                stepper.pose_held(radius_m * direction).expect("held");
                let miss_m = held_at(&stepper).distance(expected_m * direction);
                assert!(
                    miss_m < 1e-9,
                    "{point:?} toward {radius_m} m: {miss_m:e} m off"
                );
            }
        }
    }
}

#[test]
fn of_the_two_solutions_the_one_nearer_the_pose_before_is_taken() {
    // Elbow bent either way: the target where b′ already is leaves either pose as it was.
    for bend_rad in [0.6, -0.6] {
        let mut stepper = seed_stepper();
        let pose = [-FRAC_PI_2 + bend_rad, -FRAC_PI_2 - bend_rad, 0.0, 0.0];
        stepper.set_state(pose).expect("valid");
        stepper.grab(GrabPoint::BEnd);
        let at_m = held_at(&stepper);
        stepper.pose_held(at_m).expect("held");
        for (now, before) in stepper.state().iter().zip(pose) {
            assert!(
                (now - before).abs() < 1e-12,
                "{:?} vs {pose:?}",
                stepper.state()
            );
        }
    }
    // A target moved in 1 mm steps round a circle: the angles move a little each step and
    // the elbow never flips.
    let mut stepper = seed_stepper();
    stepper.grab(GrabPoint::BEnd);
    let elbow = |stepper: &RealtimeStepper| (stepper.state()[1] - stepper.state()[0]).sin();
    stepper.pose_held(DVec2::new(0.0, -0.3)).expect("held");
    let side = elbow(&stepper).signum();
    for step in 0..2000 {
        let angle_rad = -FRAC_PI_2 + TAU * f64::from(step) / 2000.0;
        let target_m = 0.3 * DVec2::new(angle_rad.cos(), angle_rad.sin());
        let before = *stepper.state();
        stepper.pose_held(target_m).expect("held");
        let after = *stepper.state();
        let change_rad = (after[0] - before[0])
            .abs()
            .max((after[1] - before[1]).abs());
        assert!(change_rad < 0.02, "step {step}: {before:?} → {after:?}");
        assert_eq!(
            elbow(&stepper).signum(),
            side,
            "step {step}: the elbow flipped"
        );
    }
}

#[test]
fn a_pose_is_at_rest_keeps_time_and_restarts_the_trace_and_the_ledger() {
    let mut stepper = seed_stepper();
    for _ in 0..30 {
        stepper.advance(1.0 / 60.0).expect("finite dt");
    }
    let t_secs = stepper.t_secs();
    stepper.grab(GrabPoint::BEnd);
    let target_m = DVec2::new(0.25, 0.1);
    stepper.pose_held(target_m).expect("held");
    let [_, _, omega_a, omega_b] = *stepper.state();
    assert_eq!((omega_a, omega_b), (0.0, 0.0));
    assert_eq!(stepper.t_secs(), t_secs);
    assert_eq!(stepper.trace().len(), 1);
    let ledger = stepper.energy_ledger();
    assert_eq!((ledger.initial_j, ledger.work_j()), (stepper.energy(), 0.0));
    let hand = stepper.hand().expect("still held");
    assert!(hand.target_m.distance(target_m) < 1e-9);
    assert_eq!(hand.target_velocity_mps, DVec2::ZERO);

    // Held, it stays there (gravity sags it a few mm); let go, it falls from rest.
    stepper.advance(0.1).expect("finite dt");
    assert!(held_at(&stepper).distance(target_m) < 0.006);
    stepper.pose_held(target_m).expect("held");
    let pose = *stepper.state();
    stepper.release();
    let substeps = stepper.advance(0.05).expect("finite dt").substeps;
    // As a free pendulum started at rest in that pose.
    let mut free = seed_stepper();
    free.set_state(pose).expect("valid");
    let h_secs = free.config().substep_secs;
    free.advance((f64::from(substeps) + 0.5) * h_secs)
        .expect("finite dt");
    for (posed, started) in stepper.state().iter().zip(free.state()) {
        assert!((posed - started).abs() < 1e-12, "{posed} vs {started}");
    }
    assert!(stepper.energy_ledger().drift_j().abs() < 1e-9);
}

#[test]
fn bad_poses_are_refused_and_change_nothing() {
    let mut stepper = seed_stepper();
    stepper.advance(0.1).expect("finite dt");
    let state = *stepper.state();
    assert_eq!(
        stepper.pose_held(DVec2::new(0.1, 0.1)),
        Err(HandError::NotHeld)
    );
    stepper.grab(GrabPoint::AEnd);
    let hand = *stepper.hand().expect("held");
    let error = stepper
        .pose_held(DVec2::new(0.1, f64::NAN))
        .expect_err("NaN");
    assert!(matches!(error, HandError::NotFinite { field: "y_m", .. }));
    let error = stepper
        .pose_held(DVec2::new(f64::INFINITY, 0.0))
        .expect_err("infinite");
    assert!(matches!(error, HandError::NotFinite { field: "x_m", .. }));
    assert_eq!(*stepper.state(), state);
    assert_eq!(*stepper.hand().expect("held"), hand);
}
