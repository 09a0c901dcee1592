//! The browser's handle on TwoLinks: every `#[wasm_bindgen]` item of the project, kept thin.
//! The physics is `twolinks-core`, the drawing `twolinks-render`; this crate converts
//! JavaScript values at the boundary and turns typed errors into JS `Error`s with the same
//! words the CLI prints. The boundary is documented in this crate's README.

#[cfg(target_arch = "wasm32")]
mod butterfly;
mod constants;
#[cfg(target_arch = "wasm32")]
mod map;
mod map_grid;
mod pendulum;
#[cfg(target_arch = "wasm32")]
mod renderer;
pub mod snapshot;

#[cfg(target_arch = "wasm32")]
pub use butterfly::GpuButterfly;
pub use constants::constants;
#[cfg(target_arch = "wasm32")]
pub use map::GpuMap;
pub use map_grid::{map_cell_start, map_window_resolves};
pub use pendulum::Pendulum;
#[cfg(target_arch = "wasm32")]
pub use renderer::Renderer;
pub use twolinks_js::panic_message;

#[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
const BOUNDARY_TYPES_TS: &str = r#"
/** What a press holds. */
export type GrabTarget = "b_end" | "a_end" | "link_b" | "link_a";
/** Which backend a renderer uses. */
export type Backend = "webgpu" | "webgl2";
"#;
