//! The energy ledger: with the work of gravity changes, the hand and the damping booked,
//! `E − E₀ − W` is the integrator's own error, as small held or damped as when swinging free.

use glam::DVec2;
use twolinks_core::grab::GrabPoint;
use twolinks_core::realtime::{RealtimeConfig, RealtimeStepper};
use twolinks_core::{EnergyLedger, JointDamping, Params, SEED_INITIAL_STATE};

const FRAME_SECS: f64 = 1.0 / 60.0;

fn seed_stepper() -> RealtimeStepper {
    RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, RealtimeConfig::default())
        .expect("seed is valid")
}

/// Runs `frames` frames, calling `each_frame` before each; the largest |drift| seen, J.
fn worst_drift_j(
    stepper: &mut RealtimeStepper,
    frames: u32,
    mut each_frame: impl FnMut(&mut RealtimeStepper, u32),
    drift: impl Fn(&EnergyLedger) -> f64,
) -> f64 {
    let mut worst_j = 0.0_f64;
    for frame in 0..frames {
        each_frame(stepper, frame);
        let report = stepper.advance(FRAME_SECS).expect("finite dt");
        assert!(report.fault.is_none());
        worst_j = worst_j.max(drift(&stepper.energy_ledger()).abs());
    }
    worst_j
}

/// The free seed pendulum's worst |E − E₀| over 10 s: the integrator's error, J.
fn free_drift_j() -> f64 {
    worst_drift_j(&mut seed_stepper(), 600, |_, _| {}, EnergyLedger::drift_j)
}

/// The hand drags b′ round a circle, one sample per frame at the circle's velocity.
fn drag_round_a_circle(stepper: &mut RealtimeStepper, frame: u32) {
    let (centre_m, radius_m, rate_rad_per_s) = (DVec2::new(0.0, -0.2), 0.15, 5.0);
    let angle_rad = rate_rad_per_s * f64::from(frame) * FRAME_SECS;
    let (sin, cos) = angle_rad.sin_cos();
    let target_m = centre_m + radius_m * DVec2::new(cos, sin);
    let velocity_mps = radius_m * rate_rad_per_s * DVec2::new(-sin, cos);
    stepper.move_hand(target_m, velocity_mps).expect("finite");
}

#[test]
fn the_ledger_starts_at_the_energy_now_with_no_work() {
    let stepper = seed_stepper();
    let ledger = stepper.energy_ledger();
    assert_eq!(ledger.initial_j, stepper.energy());
    assert_eq!(ledger.total_j, ledger.kinetic_j + ledger.potential_j);
    assert_eq!(ledger.work_j(), 0.0);
    assert_eq!(ledger.drift_j(), 0.0);
}

/// The same as [`seed_stepper`] at another sub-step.
fn seed_stepper_at(substep_secs: f64) -> RealtimeStepper {
    let config = RealtimeConfig {
        substep_secs,
        ..RealtimeConfig::default()
    };
    RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, config).expect("seed is valid")
}

/// 5 s dragged round a circle by `point`, 3 s held still, 2 s free after letting go: the
/// worst |drift| and the hand's work at the end, J.
fn dragged_run(mut stepper: RealtimeStepper, point: GrabPoint) -> (f64, f64) {
    stepper.grab(point);
    let worst_j = worst_drift_j(
        &mut stepper,
        600,
        |stepper, frame| match frame {
            0..300 => drag_round_a_circle(stepper, frame),
            300 => stepper
                .move_hand(DVec2::new(0.1, -0.3), DVec2::ZERO)
                .expect("finite"),
            480 => stepper.release(),
            _ => {}
        },
        EnergyLedger::drift_j,
    );
    (worst_j, stepper.energy_ledger().work_hand_j)
}

#[test]
fn the_free_pendulums_drift_is_its_energy_error() {
    let energy_0_j = seed_stepper().energy();
    let free_j = free_drift_j();
    // Measured: 7.6e-8 J over 10 s, 3.0e-7 of E₀ = 0.255 J.
    assert!(free_j < 1e-6 * energy_0_j, "free drift {free_j:e} J");
}

#[test]
fn held_and_dragged_the_drift_stays_small_for_every_kind_of_point() {
    let energy_0_j = seed_stepper().energy();
    for point in [
        GrabPoint::AEnd,
        GrabPoint::LinkA { s_m: 0.1 },
        GrabPoint::BEnd,
        GrabPoint::LinkB { s_m: 0.1 },
    ] {
        let (worst_j, work_hand_j) = dragged_run(seed_stepper(), point);
        println!("{point:?}: drift {worst_j:e} J, hand work {work_hand_j} J");
        // The hand did far more work than the drift: the balance is not trivially small.
        assert!(work_hand_j.abs() > 1e4 * worst_j, "{point:?}");
        // Measured: 1.7e-8 J (a′), 2.3e-7 J (link A), 1.5e-6 J (b′), 9.3e-6 J (link B at
        // 0.1 m): link B whirls about a held point, a faster motion than the free swing.
        assert!(
            worst_j < 5e-5 * energy_0_j,
            "{point:?}: drift {worst_j:e} J"
        );
    }
}

#[test]
fn held_the_drift_is_the_integrators_error_shrinking_as_its_fourth_power() {
    // A bookkeeping error would not shrink with the sub-step; gl4's error shrinks as h⁴.
    let (coarse_j, _) = dragged_run(seed_stepper_at(5e-4), GrabPoint::BEnd);
    let (fine_j, _) = dragged_run(seed_stepper_at(2.5e-4), GrabPoint::BEnd);
    println!("b′ dragged: drift {coarse_j:e} J at 0.5 ms, {fine_j:e} J at 0.25 ms");
    // Measured: 1.5e-6 J and 9.5e-8 J, a ratio of 16.
    let ratio = coarse_j / fine_j;
    assert!((12.0..20.0).contains(&ratio), "ratio {ratio}");
}

#[test]
fn damped_the_drift_stays_small_and_fails_without_the_damping_term() {
    let mut stepper = seed_stepper();
    let energy_0_j = stepper.energy();
    stepper
        .set_damping(JointDamping {
            c_a: 5e-3,
            c_b: 2e-3,
        })
        .expect("valid damping");
    let mut same = stepper.clone();
    let damped_j = worst_drift_j(&mut stepper, 600, |_, _| {}, EnergyLedger::drift_j);
    // The same run with the damping's work left out of the balance.
    let without_j = worst_drift_j(
        &mut same,
        600,
        |_, _| {},
        |ledger| ledger.drift_j() + ledger.work_damping_j,
    );
    let ledger = stepper.energy_ledger();
    println!(
        "damped {damped_j:e} J, without the term {without_j:e} J, damping work {} J",
        ledger.work_damping_j
    );
    assert!(ledger.work_damping_j < 0.0);
    // Measured: 6.7e-11 J (the motion dies down, and its error with it); without the term
    // 0.62 J, all of the damping's work.
    assert!(damped_j < 1e-6 * energy_0_j, "damped drift {damped_j:e} J");
    assert!(
        without_j > 1e4 * damped_j,
        "without the damping term {without_j:e} J"
    );
    assert!(without_j > 1e5 * 1e-6 * energy_0_j);
}

#[test]
fn held_and_damped_together_the_drift_stays_small() {
    let mut stepper = seed_stepper();
    let energy_0_j = stepper.energy();
    stepper
        .set_damping(JointDamping {
            c_a: 5e-3,
            c_b: 2e-3,
        })
        .expect("valid damping");
    // Near p, the hardest point to hold: link B whirls fast about it.
    stepper.grab(GrabPoint::LinkB { s_m: 0.05 });
    let worst_j = worst_drift_j(
        &mut stepper,
        600,
        |stepper, frame| {
            if frame < 400 {
                drag_round_a_circle(stepper, frame);
            } else if frame == 400 {
                stepper.release();
            }
        },
        EnergyLedger::drift_j,
    );
    let ledger = stepper.energy_ledger();
    println!(
        "held and damped {worst_j:e} J, hand {} J, damping {} J",
        ledger.work_hand_j, ledger.work_damping_j
    );
    // Measured: 2.9e-5 J, 1.1e-4 of E₀ (1.5e-6 J at 0.25 ms sub-steps: gl4's error again).
    assert!(worst_j < 2e-4 * energy_0_j, "drift {worst_j:e} J");
}

#[test]
fn gravity_rotated_every_frame_the_drift_stays_small() {
    let mut stepper = seed_stepper();
    let energy_0_j = stepper.energy();
    let worst_j = worst_drift_j(
        &mut stepper,
        600,
        |stepper, frame| {
            let angle_rad = -std::f64::consts::FRAC_PI_2 + 0.05 * f64::from(frame);
            let (sin, cos) = angle_rad.sin_cos();
            stepper
                .set_gravity(9.8 * DVec2::new(cos, sin))
                .expect("finite gravity");
        },
        EnergyLedger::drift_j,
    );
    let ledger = stepper.energy_ledger();
    println!(
        "gravity rotated 600 times: drift {worst_j:e} J, gravity work {} J",
        ledger.work_gravity_j
    );
    assert!(ledger.work_gravity_j.abs() > 1e4 * worst_j);
    // Measured: 1.6e-7 J, 6.3e-7 of E₀.
    assert!(worst_j < 2e-6 * energy_0_j, "drift {worst_j:e} J");
}

#[test]
fn the_ledger_restarts_on_reset_set_state_and_set_params() {
    let mut stepper = seed_stepper();
    stepper.set_gravity(DVec2::new(3.0, -9.0)).expect("finite");
    stepper.advance(0.1).expect("finite dt");
    assert!(stepper.energy_ledger().work_gravity_j != 0.0);
    let restarted = |stepper: &RealtimeStepper| {
        let ledger = stepper.energy_ledger();
        ledger.work_j() == 0.0 && ledger.initial_j == stepper.energy()
    };
    stepper.set_state([0.3, 0.2, 1.0, -1.0]).expect("valid");
    assert!(restarted(&stepper));
    stepper.set_gravity(DVec2::new(0.0, -9.8)).expect("finite");
    stepper
        .set_params(Params {
            m_b: 0.2,
            ..Params::SEED
        })
        .expect("valid");
    assert!(restarted(&stepper));
    stepper.set_gravity(DVec2::new(1.0, -9.8)).expect("finite");
    stepper.reset();
    assert!(restarted(&stepper));
}
