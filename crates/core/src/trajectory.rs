//! One row of a recorded run, as the CLI prints it and the browser downloads it: the one
//! definition of the trajectory's columns and their units.

use crate::{Model, State};

/// The columns of a trajectory row, also the JSON keys of each sample: t (s), the state
/// (rad, rad/s), the total energy (J), then a′ and b′ (m from O, y up).
pub const TRAJECTORY_COLUMNS: [&str; 10] = [
    "t", "theta_a", "theta_b", "omega_a", "omega_b", "energy", "xa_end", "ya_end", "xb_end",
    "yb_end",
];

/// The row of [`TRAJECTORY_COLUMNS`] for state `x` at `t_secs`.
pub fn trajectory_row(model: &Model, t_secs: f64, x: &State) -> [f64; 10] {
    let (a_end, b_end) = model.ends(x);
    [
        t_secs,
        x[0],
        x[1],
        x[2],
        x[3],
        model.energy(x),
        a_end.x,
        a_end.y,
        b_end.x,
        b_end.y,
    ]
}
