//! The boundary, natively: what each binding hands the page, and the layouts the page looks
//! values up in by name.

use glam::DVec2;
use twolinks_core::{JointDamping, Params, SEED_INITIAL_STATE};
use twolinks_wasm::Pendulum;
use twolinks_wasm::snapshot::{SNAPSHOT_FIELDS, SNAPSHOT_LEN};

fn seed() -> Pendulum {
    Pendulum::with_params(Params::SEED, SEED_INITIAL_STATE).expect("the seed starts")
}

/// The snapshot's value named `name`.
fn field(values: &[f64], name: &str) -> f64 {
    let index = SNAPSHOT_FIELDS
        .iter()
        .position(|field| *field == name)
        .unwrap_or_else(|| panic!("no snapshot field {name}"));
    values[index]
}

#[test]
fn every_snapshot_field_is_named_once_with_its_unit() {
    for (i, name) in SNAPSHOT_FIELDS.iter().enumerate() {
        assert!(
            !SNAPSHOT_FIELDS[..i].contains(name),
            "{name} is named twice"
        );
        let unit = ["_secs", "_rad", "_radps", "_mps2", "_nms", "_j", "_m"];
        assert!(
            unit.iter().any(|suffix| name.ends_with(suffix)),
            "{name} says no unit"
        );
    }
}

#[test]
fn the_snapshot_holds_each_named_quantity_where_its_name_says() {
    let mut sim = seed();
    sim.apply_damping(JointDamping {
        c_a: 1e-4,
        c_b: 2e-4,
    })
    .expect("damping");
    sim.apply_gravity(DVec2::new(1.5, -9.0)).expect("gravity");
    sim.advance_frame(0.3).ok();
    sim.advance_frame(0.05).expect("a frame");
    let values = sim.snapshot();
    assert_eq!(values.len(), SNAPSHOT_LEN);

    let stepper = sim.stepper();
    let model = stepper.model();
    let x = stepper.state();
    assert_eq!(field(&values, "t_secs"), stepper.t_secs());
    assert!(field(&values, "t_secs") > 0.0, "time ran");
    assert_eq!(field(&values, "theta_a_rad"), x[0]);
    assert_eq!(field(&values, "theta_b_rad"), x[1]);
    assert_eq!(field(&values, "omega_a_radps"), x[2]);
    assert_eq!(field(&values, "omega_b_radps"), x[3]);
    assert_eq!(field(&values, "g_x_mps2"), 1.5);
    assert_eq!(field(&values, "g_y_mps2"), -9.0);
    assert_eq!(field(&values, "c_a_nms"), 1e-4);
    assert_eq!(field(&values, "c_b_nms"), 2e-4);
    assert_eq!(field(&values, "total_j"), model.energy(x));
    let ledger = stepper.energy_ledger();
    assert_eq!(field(&values, "initial_j"), ledger.initial_j);
    assert_eq!(field(&values, "work_gravity_j"), ledger.work_gravity_j);
    assert_eq!(field(&values, "work_hand_j"), ledger.work_hand_j);
    assert_eq!(field(&values, "work_damping_j"), ledger.work_damping_j);
    assert_eq!(field(&values, "drift_j"), ledger.drift_j());
    assert!(ledger.work_gravity_j != 0.0, "the gravity change did work");
    assert!(ledger.work_damping_j < 0.0, "damping took energy");
    assert_eq!(field(&values, "kinetic_j"), model.kinetic_energy(x));
    assert_eq!(field(&values, "potential_j"), model.potential_energy(x));
    let p = model.points(x);
    for (name, point) in [
        ("a_start", p.a_start),
        ("a_end", p.a_end),
        ("p", p.pivot_p),
        ("b_start", p.b_start),
        ("b_end", p.b_end),
    ] {
        assert_eq!(field(&values, &format!("{name}_x_m")), point.x, "{name} x");
        assert_eq!(field(&values, &format!("{name}_y_m")), point.y, "{name} y");
    }
    // b′ of the seed's 44°/44° start is where the links' lengths put it, not at O.
    assert!(p.b_end.length() > 0.2);
}

#[test]
fn a_refused_input_names_its_field_and_changes_nothing() {
    let mut sim = seed();
    let before = sim.snapshot();
    let error = sim
        .apply_gravity(DVec2::new(f64::NAN, -9.8))
        .expect_err("NaN gravity");
    assert_eq!(error.to_string(), "g_x must be a finite number (got NaN)");
    let error = sim
        .apply_state([0.1, f64::INFINITY, 0.0, 0.0])
        .expect_err("infinite θb");
    assert_eq!(
        error.to_string(),
        "theta_b must be a finite number (got inf)"
    );
    let error = sim
        .apply_damping(JointDamping {
            c_a: -1.0,
            c_b: 0.0,
        })
        .expect_err("negative damping");
    assert!(error.to_string().starts_with("c_a "), "{error}");
    let error = sim.advance_frame(-0.1).expect_err("negative dt");
    assert!(error.to_string().contains("frame_dt_secs"), "{error}");
    assert_eq!(sim.snapshot(), before, "nothing changed");
    let error = Pendulum::with_params(
        Params {
            m_b: 0.0,
            ..Params::SEED
        },
        SEED_INITIAL_STATE,
    )
    .err()
    .expect("m_b = 0 refused");
    assert_eq!(error.to_string(), "m_b must be > 0 (got 0)");
}

#[test]
fn a_press_on_the_outer_end_holds_it_and_a_press_elsewhere_holds_nothing() {
    let mut sim = seed();
    let b_end = sim.stepper().model().points(sim.stepper().state()).b_end;
    assert_eq!(sim.grab_at(DVec2::new(5.0, 5.0), 0.01), None);
    assert_eq!(sim.grab_at(b_end, 0.01), Some("b_end"));
    sim.move_hand(b_end + DVec2::new(0.05, 0.0), DVec2::ZERO)
        .expect("hand moves");
    let error = sim
        .move_hand(DVec2::new(f64::NAN, 0.0), DVec2::ZERO)
        .expect_err("NaN target");
    assert!(error.to_string().starts_with("x_m "), "{error}");
}

#[test]
fn posing_while_paused_puts_the_held_end_at_the_pointer_at_rest_and_keeps_time() {
    let mut sim = seed();
    sim.advance_frame(0.05).expect("a frame");
    let t_secs = sim.stepper().t_secs();
    let b_end = sim.stepper().model().points(sim.stepper().state()).b_end;
    assert_eq!(sim.grab_at(b_end, 0.01), Some("b_end"));
    // Toward O: within reach (the seed's links reach 0.35 m).
    let target = b_end + DVec2::new(-0.03, -0.04);
    sim.pose_hand(target).expect("pose");
    let values = sim.snapshot();
    let posed = DVec2::new(field(&values, "b_end_x_m"), field(&values, "b_end_y_m"));
    assert!(
        (posed - target).length() < 1e-9,
        "b′ at {posed}, not {target}"
    );
    assert_eq!(field(&values, "t_secs"), t_secs);
    assert_eq!(field(&values, "omega_a_radps"), 0.0);
    assert_eq!(field(&values, "omega_b_radps"), 0.0);
    sim.release();
    let error = sim.pose_hand(target).expect_err("nothing held");
    assert_eq!(error.to_string(), "nothing is held: grab a point first");
}
