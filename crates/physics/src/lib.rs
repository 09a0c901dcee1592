//! The worker's handle on TwoLinks' many-pendulum CPU path: the chaos map ([`MapRun`]), the
//! butterfly ([`ButterflyRun`]), chaos by energy ([`ChaosByEnergyRun`]) and the Poincaré
//! section ([`SectionRun`]) over `twolinks-core`'s ensembles, and a stepping loop
//! ([`ensemble_steps`]) and an RK4 run ([`rk4_steps`]) for the benchmark page. No wgpu: this
//! wasm is small and is built twice (`scripts/build-wasm.sh`): `physics-simd` with
//! `+simd128` (the core's f64x2 lanes) and `physics-scalar` for browsers without wasm SIMD.
//!
//! Each JavaScript method is a thin shim over a Rust method that returns a `String` error, so
//! the boundary is tested natively; the shims turn those into JS `Error`s with the same words.

mod bench;
mod butterfly;
mod chaos_by_energy;
mod map;
mod section;

pub use bench::{ensemble_steps, ensemble_steps_native, rk4_steps};
pub use butterfly::ButterflyRun;
pub use chaos_by_energy::ChaosByEnergyRun;
pub use map::MapRun;
pub use section::{CROSSING_VALUES, SectionRun, section_step_secs};
pub use twolinks_js::panic_message;

use twolinks_core::Decimal;

/// `value` as a whole number in `range`, or the message naming `what`.
fn whole_in(
    what: &str,
    value: f64,
    range: std::ops::RangeInclusive<usize>,
) -> Result<usize, String> {
    #[allow(clippy::cast_precision_loss)] // small limits, exact
    let (min, max) = (*range.start() as f64, *range.end() as f64);
    if value.fract() == 0.0 && (min..=max).contains(&value) {
        // Whole and within a usize range (checked just above).
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        return Ok(value as usize);
    }
    Err(format!(
        "{what} must be a whole number from {} to {} (got {})",
        range.start(),
        range.end(),
        Decimal(value)
    ))
}
