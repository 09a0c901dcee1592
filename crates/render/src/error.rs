//! What can stop a renderer from starting, in words a page can show.

use thiserror::Error;

/// A renderer that could not be created.
#[derive(Debug, Error)]
pub enum RenderError {
    /// The canvas could not become a wgpu surface.
    #[error("the canvas cannot be drawn on by WebGPU or WebGL2: {0}")]
    Surface(#[from] wgpu::CreateSurfaceError),
    /// No adapter of the requested backends exists here.
    #[error("no graphics adapter is available ({backends}): {source}")]
    NoAdapter {
        /// What was asked for, in words.
        backends: &'static str,
        /// wgpu's reason.
        source: wgpu::RequestAdapterError,
    },
    /// The adapter refused a device.
    #[error("the graphics adapter refused a device: {0}")]
    Device(#[from] wgpu::RequestDeviceError),
    /// The surface offers no format or present mode for this adapter.
    #[error("the canvas surface is not supported by the chosen adapter")]
    UnsupportedSurface,
    /// Reading a rendered picture back failed.
    #[error("reading the picture back from the GPU failed: {0}")]
    Readback(String),
}
