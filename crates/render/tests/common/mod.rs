//! What the GPU tests share: a device with compute (lavapipe on a machine with no GPU), the
//! step of their runs and a grid of starts.

// Each test binary includes this module and uses a part of it.
#![allow(dead_code)]

use std::f32::consts::PI;
use twolinks_core::State;
use twolinks_render::offscreen::Offscreen;

/// The step of every run here, s: twice the page's real-time substep.
pub const DT_SECS: f64 = 1e-3;

/// A device with compute, or `None` (and why, on stderr) where this machine has no adapter.
pub fn offscreen() -> Option<Offscreen> {
    match pollster::block_on(Offscreen::new()) {
        Ok(offscreen) => {
            assert!(
                offscreen.supports_compute(),
                "the {} adapter offers no compute",
                twolinks_render::backend_name(offscreen.backend())
            );
            Some(offscreen)
        }
        Err(e) => {
            eprintln!(
                "skipped: no native adapter ({e}); scripts/setup.sh installs Mesa's lavapipe"
            );
            None
        }
    }
}

/// `side × side` starts at rest over [−π, π]² (θa across, θb down), cell centres.
#[allow(clippy::cast_precision_loss)] // small grid indices
pub fn grid(side: usize) -> Vec<State<f32>> {
    let at = |i: usize| -PI + 2.0 * PI * (i as f32 + 0.5) / side as f32;
    (0..side * side)
        .map(|k| [at(k % side), at(k / side), 0.0, 0.0])
        .collect()
}
