//! What the page reads of a pendulum each frame, as one array of named numbers. The names,
//! with their units, are the one definition of its layout: the page's wrapper
//! (`web/src/wasm/pendulum.ts`) looks each value up by name once, from `constants()`.

use twolinks_core::JointDamping;
use twolinks_core::realtime::RealtimeStepper;

/// How many numbers a snapshot holds.
pub const SNAPSHOT_LEN: usize = 27;

/// The name of each number of [`snapshot_values`], in order.
pub const SNAPSHOT_FIELDS: [&str; SNAPSHOT_LEN] = [
    "t_secs",
    "theta_a_rad",
    "theta_b_rad",
    "omega_a_radps",
    "omega_b_radps",
    "g_x_mps2",
    "g_y_mps2",
    "c_a_nms",
    "c_b_nms",
    "total_j",
    "kinetic_j",
    "potential_j",
    "initial_j",
    "work_gravity_j",
    "work_hand_j",
    "work_damping_j",
    "drift_j",
    "a_start_x_m",
    "a_start_y_m",
    "a_end_x_m",
    "a_end_y_m",
    "p_x_m",
    "p_y_m",
    "b_start_x_m",
    "b_start_y_m",
    "b_end_x_m",
    "b_end_y_m",
];

/// The pendulum now: time, state, gravity, damping, energies with the work ledger (E₀ and the
/// work of gravity changes, the hand and damping since it started), and the links' points (m
/// from O, y up), in [`SNAPSHOT_FIELDS`] order.
pub fn snapshot_values(stepper: &RealtimeStepper) -> [f64; SNAPSHOT_LEN] {
    let model = stepper.model();
    let x = stepper.state();
    let [theta_a, theta_b, omega_a, omega_b] = *x;
    let gravity = model.params().gravity();
    let JointDamping { c_a, c_b } = model.damping();
    let ledger = stepper.energy_ledger();
    let p = model.points(x);
    [
        stepper.t_secs(),
        theta_a,
        theta_b,
        omega_a,
        omega_b,
        gravity.x,
        gravity.y,
        c_a,
        c_b,
        ledger.total_j,
        ledger.kinetic_j,
        ledger.potential_j,
        ledger.initial_j,
        ledger.work_gravity_j,
        ledger.work_hand_j,
        ledger.work_damping_j,
        ledger.drift_j(),
        p.a_start.x,
        p.a_start.y,
        p.a_end.x,
        p.a_end.y,
        p.pivot_p.x,
        p.pivot_p.y,
        p.b_start.x,
        p.b_start.y,
        p.b_end.x,
        p.b_end.y,
    ]
}

/// The names of `Renderer.framing()`'s numbers: where the pivot O is on the canvas (CSS px from
/// its top-left, y down) and the scale, CSS px per metre.
pub const FRAMING_FIELDS: [&str; 3] = ["origin_x_css", "origin_y_css", "px_per_m_css"];
