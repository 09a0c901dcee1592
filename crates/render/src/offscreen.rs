//! Rendering into memory: natively (a real GPU, or Mesa's lavapipe on a machine without one) for
//! tests and pictures written to files, and in the browser for exported pictures, on the
//! canvas renderer's own device ([`crate::SurfaceRenderer::offscreen`]).
//!
//! Reading back is split in two so nothing is borrowed while the GPU works:
//! [`Offscreen::start_layers`] records and submits, and the [`PendingPicture`] it returns is
//! awaited ([`PendingPicture::pixels`], in the browser) or waited on ([`PendingPicture::wait`],
//! natively).

use crate::device::{built_backends_name, instance, request_device, supports_compute};
use crate::error::RenderError;
use crate::readback::Readback;
#[cfg(not(target_arch = "wasm32"))]
use crate::scene::Scene;
use crate::scene::{Capsule, SceneRenderer};
use crate::view::{View, Viewport};
use twolinks_core::trace::TraceRing;

/// The texture format of offscreen pictures: 8-bit sRGB, straight RGBA bytes out.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Row pitch the GPU copies with.
const ROW_ALIGNMENT: u32 = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;

/// A picture submitted to the GPU and being copied back.
pub struct PendingPicture {
    readback: Readback,
    width_px: u32,
    padded_row_bytes: u32,
}

impl PendingPicture {
    /// The pixels once the copy is done: rows top to bottom, sRGB RGBA8 (straight alpha,
    /// opaque). For the browser, where the map resolves on its own (WebGPU) or at the next
    /// submit (WebGL2, which the canvas's frames provide; in a hidden tab it waits for them).
    /// Natively nothing drives the map while this waits: use [`Self::wait`].
    pub async fn pixels(self) -> Result<Vec<u8>, RenderError> {
        let buffer = self
            .readback
            .mapped()
            .await
            .map_err(RenderError::Readback)?;
        Self::unpad(&buffer, self.width_px, self.padded_row_bytes)
    }

    /// Blocks until the copy is done (native only: the browser cannot block).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn wait(self) -> Result<Vec<u8>, RenderError> {
        let buffer = self.readback.wait().map_err(RenderError::Readback)?;
        Self::unpad(&buffer, self.width_px, self.padded_row_bytes)
    }

    fn unpad(
        readback: &wgpu::Buffer,
        width_px: u32,
        padded_row_bytes: u32,
    ) -> Result<Vec<u8>, RenderError> {
        let slice = readback.slice(..);
        let mapped = slice
            .get_mapped_range()
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let row_bytes = (width_px * 4) as usize;
        let pixels = mapped
            .chunks(padded_row_bytes as usize)
            .flat_map(|row| &row[..row_bytes])
            .copied()
            .collect();
        drop(mapped);
        readback.unmap();
        Ok(pixels)
    }
}

/// A device and a scene renderer drawing into a texture that is read back.
pub struct Offscreen {
    device: wgpu::Device,
    queue: wgpu::Queue,
    backend: wgpu::Backend,
    /// The adapter [`Offscreen::new`] picked; `None` on a shared device.
    adapter_info: Option<wgpu::AdapterInfo>,
    scene_renderer: SceneRenderer,
}

impl Offscreen {
    /// The texture format of the pictures: 8-bit sRGB, straight RGBA bytes out.
    pub const FORMAT: wgpu::TextureFormat = FORMAT;

    /// Any adapter the platform offers (lavapipe counts).
    pub async fn new() -> Result<Self, RenderError> {
        let instance = instance().await;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions::default())
            .await
            .map_err(|source| RenderError::NoAdapter {
                backends: built_backends_name(),
                source,
            })?;
        let (device, queue) = request_device(&adapter, "twolinks offscreen").await?;
        let info = adapter.get_info();
        let backend = info.backend;
        Ok(Self {
            adapter_info: Some(info),
            ..Self::sharing(device, queue, backend)
        })
    }

    /// Pictures on an existing device (the canvas renderer's, so the browser needs no second
    /// graphics context).
    pub fn sharing(device: wgpu::Device, queue: wgpu::Queue, backend: wgpu::Backend) -> Self {
        let scene_renderer = SceneRenderer::new(&device, FORMAT);
        Self {
            device,
            queue,
            backend,
            adapter_info: None,
            scene_renderer,
        }
    }

    /// The backend in use.
    pub fn backend(&self) -> wgpu::Backend {
        self.backend
    }

    /// The adapter's name, driver and kind, where this offscreen requested its own device
    /// (which GPU, or lavapipe, a benchmark ran on).
    pub fn adapter_info(&self) -> Option<&wgpu::AdapterInfo> {
        self.adapter_info.as_ref()
    }

    /// Whether this device can run the compute kernels (not on WebGL2).
    pub fn supports_compute(&self) -> bool {
        supports_compute(&self.device.limits())
    }

    /// The device, to share with other GPU work (the map, the butterfly).
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The device's queue.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// Draws `scene` at `viewport` and returns its pixels (native: blocks until done).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn render(
        &mut self,
        viewport: Viewport,
        view: &View,
        scene: &Scene<'_>,
    ) -> Result<Vec<u8>, RenderError> {
        let capsules = scene.capsules(
            view,
            viewport.device_pixel_ratio,
            &self.scene_renderer.style,
        );
        self.render_layers(viewport, view, &capsules, Some(scene.trace))
    }

    /// [`Self::start_layers`], then waits for the pixels (native: blocks until done).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn render_layers(
        &mut self,
        viewport: Viewport,
        view: &View,
        capsules: &[Capsule],
        trace: Option<&TraceRing>,
    ) -> Result<Vec<u8>, RenderError> {
        self.start_layers(viewport, view, capsules, trace).wait()
    }

    /// Draws the starfield, an optional trace and `capsules` (device px) into a new texture,
    /// and starts copying it back.
    pub fn start_layers(
        &mut self,
        viewport: Viewport,
        view: &View,
        capsules: &[Capsule],
        trace: Option<&TraceRing>,
    ) -> PendingPicture {
        self.scene_renderer.prepare_layers(
            &self.device,
            &self.queue,
            viewport,
            view,
            capsules,
            trace,
        );
        let renderer = &self.scene_renderer;
        self.start_drawing(viewport, |encoder, target| renderer.encode(encoder, target))
    }

    /// Lets `draw` record into a new texture of `viewport`'s size (this picture format,
    /// [`Self::FORMAT`]), and starts copying it back: any renderer's pictures, the map's
    /// included.
    pub fn start_drawing(
        &self,
        viewport: Viewport,
        draw: impl FnOnce(&mut wgpu::CommandEncoder, &wgpu::TextureView),
    ) -> PendingPicture {
        let (width, height) = (viewport.width_px.max(1), viewport.height_px.max(1));
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let target = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let padded_row = (width * 4).div_ceil(ROW_ALIGNMENT) * ROW_ALIGNMENT;
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("offscreen"),
            });
        draw(&mut encoder, &target);
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        self.queue.submit([encoder.finish()]);
        PendingPicture {
            readback: Readback::start(&self.device, readback),
            width_px: width,
            padded_row_bytes: padded_row,
        }
    }
}
