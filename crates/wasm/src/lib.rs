//! The browser's handle on TwoLinks: every `#[wasm_bindgen]` item of the project, kept thin.
//! The physics is `twolinks-core`, the drawing `twolinks-render`; this crate converts
//! JavaScript values at the boundary and turns typed errors into JS `Error`s with the same
//! words the CLI prints. The boundary is documented in this crate's README.

mod constants;
#[cfg(target_arch = "wasm32")]
mod gpu_butterfly;
#[cfg(target_arch = "wasm32")]
mod many;
mod map_grid;
mod panic;
mod params;
#[cfg(target_arch = "wasm32")]
mod renderer;
mod simulation;
pub mod snapshot;

pub use constants::constants;
pub use map_grid::{map_cell_start, map_window_resolves};
pub use panic::panic_message;
#[cfg(target_arch = "wasm32")]
pub use renderer::Renderer;
pub use simulation::Simulation;
