//! The TwoLinks picture, drawn with wgpu: a deterministic starfield, the two links as rounded
//! bars with their pivots, the outer end's trace in the seed's rainbow colours growing thicker
//! with time, and a gravity arrow at the pivot.
//!
//! Everything is one kind of primitive, an antialiased capsule (a segment with a radius,
//! shaded by distance in the fragment stage), so lines have real width on every backend.
//! The trace lives on the GPU as a mirror of the core's ring buffer; only new points are
//! uploaded each frame. Capsules are instanced, so many pendulums cost one draw.
//!
//! - [`view`]: metres ↔ CSS pixels, fitted to the canvas.
//! - [`colour`]: the rainbow colour map and the palette.
//! - [`scene`]: what one frame shows, and the capsules it becomes.
//! - [`gpu`]: pipelines and buffers, target-agnostic ([`gpu::SceneRenderer`]).
//! - [`surface`]: a presentable surface (a browser canvas, WebGPU or WebGL2).
//! - [`icon`]: the seed notebook's icon figure: the capsules of its run (the core's
//!   `scenario::seed_run`).
//! - [`offscreen`]: render to memory, for tests, files and the page's exported pictures.
//! - [`ensemble`]: many pendulums stepped in a compute shader (WebGPU and Vulkan, not WebGL2),
//!   with each link's first flip time, and [`flipmap`]: those times drawn as the chaos map
//!   ([`flipmap::GpuFlipMap`]); [`picture`]: a map coloured on the CPU, for WebGL2.
//! - [`butterfly`]: the butterfly's copies and their short traces as capsules.

/// A shader of `src/shaders/` as the binaries carry it: build.rs writes it without its comments
/// and indentation (the sources keep them for people).
macro_rules! shader {
    ($file:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/shaders/", $file))
    };
}

pub mod butterfly;
pub mod colour;
pub mod ensemble;
pub mod error;
pub mod flipmap;
pub mod gpu;
pub mod gpu_butterfly;
pub mod icon;
pub mod offscreen;
pub mod picture;
mod readback;
pub mod scene;
pub mod surface;
pub mod view;

pub use error::RenderError;
pub use gpu::SceneRenderer;
pub use scene::Scene;
pub use surface::SurfaceRenderer;
pub use view::View;

/// Which graphics API a renderer ended up on, as the page reports it.
pub fn backend_name(backend: wgpu::Backend) -> &'static str {
    match backend {
        wgpu::Backend::BrowserWebGpu => "webgpu",
        wgpu::Backend::Gl => "webgl2",
        wgpu::Backend::Vulkan => "vulkan",
        wgpu::Backend::Metal => "metal",
        wgpu::Backend::Dx12 => "dx12",
        wgpu::Backend::Noop => "noop",
    }
}
