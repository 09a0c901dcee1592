//! A hand holding the pendulum, as a pointer drives it: picking, following, letting go.

use glam::DVec2;
use twolinks_core::grab::GrabPoint;
use twolinks_core::realtime::{HandError, RealtimeConfig, RealtimeStepper};
use twolinks_core::{Params, SEED_INITIAL_STATE};

const FRAME_SECS: f64 = 1.0 / 60.0;

fn seed_stepper() -> RealtimeStepper {
    RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, RealtimeConfig::default())
        .expect("seed is valid")
}

fn b_end(stepper: &RealtimeStepper) -> DVec2 {
    stepper.model().points(stepper.state()).b_end
}

#[test]
fn a_press_picks_the_nearest_end_then_a_link_body_then_nothing() {
    let stepper = seed_stepper();
    let points = stepper.model().points(stepper.state());
    let near_b = points.b_end + DVec2::new(0.005, 0.0);
    assert_eq!(stepper.pick(near_b, 0.02), Some(GrabPoint::BEnd));
    assert_eq!(stepper.pick(points.a_end, 0.02), Some(GrabPoint::AEnd));
    let middle_of_a = 0.5 * (points.a_start + points.a_end);
    match stepper.pick(middle_of_a, 0.01) {
        Some(GrabPoint::LinkA { s_m }) => assert!((s_m - 0.1).abs() < 1e-12, "s = {s_m}"),
        other => panic!("expected link A, got {other:?}"),
    }
    assert_eq!(stepper.pick(DVec2::new(-0.3, 0.3), 0.02), None);
    assert_eq!(stepper.pick(DVec2::NAN, 0.02), None);
}

#[test]
fn the_held_outer_end_follows_the_hand_while_the_pendulum_keeps_moving() {
    let mut stepper = seed_stepper();
    stepper.grab(GrabPoint::BEnd);
    let target = DVec2::new(0.1, -0.25);
    stepper.move_hand(target, DVec2::ZERO).expect("finite");
    for _ in 0..60 {
        stepper.advance(FRAME_SECS).expect("finite dt");
    }
    let miss_m = b_end(&stepper).distance(target);
    // Gravity sags the held point by a few mm (g/ω_n² = 2.7 mm, more where it is heavy).
    assert!(miss_m < 0.006, "b′ is {miss_m} m from the hand");
    assert!(stepper.t_secs() > 0.99, "time went on while held");
}

#[test]
fn letting_go_leaves_the_pendulum_with_the_hands_velocity() {
    let mut stepper = seed_stepper();
    stepper.grab(GrabPoint::BEnd);
    let start = b_end(&stepper);
    let velocity = DVec2::new(-0.6, -0.3);
    // The hand sweeps b′ along a straight line for half a second, one sample per frame.
    for frame in 0..30 {
        let t = f64::from(frame) * FRAME_SECS;
        stepper
            .move_hand(start + velocity * t, velocity)
            .expect("finite");
        stepper.advance(FRAME_SECS).expect("finite dt");
    }
    stepper.release();
    assert!(stepper.hand().is_none());
    let params = stepper.model().params();
    let (_, jacobian) = GrabPoint::BEnd.kinematics(params, stepper.state());
    let b_velocity = jacobian * DVec2::new(stepper.state()[2], stepper.state()[3]);
    assert!(
        (b_velocity - velocity).length() < 0.1 * velocity.length(),
        "b′ moves at {b_velocity} m/s, the hand at {velocity} m/s"
    );
    let energy_after_release = stepper.energy();
    for _ in 0..60 {
        stepper.advance(FRAME_SECS).expect("finite dt");
    }
    assert!(
        (stepper.energy() - energy_after_release).abs()
            < 1e-6 * energy_after_release.abs().max(1.0),
        "free again: energy holds"
    );
}

#[test]
fn a_hand_beyond_reach_or_on_aligned_links_stays_finite() {
    let mut stepper = seed_stepper();
    stepper.grab(GrabPoint::BEnd);
    // 2 m away: the links stretch out straight toward it, a singular Jacobian.
    stepper
        .move_hand(DVec2::new(2.0, 0.0), DVec2::ZERO)
        .expect("finite");
    for _ in 0..120 {
        let report = stepper.advance(FRAME_SECS).expect("finite dt");
        assert!(report.fault.is_none());
    }
    let [theta_a, theta_b, ..] = *stepper.state();
    assert!(stepper.state().iter().all(|v| v.is_finite()));
    assert!(
        theta_a.cos() > 0.99 && theta_b.cos() > 0.99,
        "stretched toward +x: {theta_a}, {theta_b}"
    );
}

#[test]
fn a_bad_hand_move_is_refused_and_changes_nothing() {
    let mut stepper = seed_stepper();
    assert_eq!(
        stepper.move_hand(DVec2::ZERO, DVec2::ZERO),
        Err(HandError::NotHeld)
    );
    stepper.grab(GrabPoint::LinkB { s_m: 0.1 });
    let before = *stepper.hand().expect("held");
    let error = stepper
        .move_hand(DVec2::new(0.0, f64::NAN), DVec2::ZERO)
        .expect_err("NaN refused");
    assert_eq!(error.to_string(), "y_m must be a finite number (got NaN)");
    assert_eq!(*stepper.hand().expect("still held"), before);
    stepper.reset();
    assert!(stepper.hand().is_none(), "reset lets go");
}
