//! Rendering into memory, natively (a real GPU, or Mesa's lavapipe on a machine without one):
//! for tests and for pictures written to files.

use crate::error::RenderError;
use crate::gpu::{SceneRenderer, Viewport};
use crate::scene::{Capsule, Scene};
use crate::surface::{BackendRequest, instance_for, request_device};
use crate::view::View;
use twolinks_core::trace::TraceRing;

/// The texture format of offscreen pictures: 8-bit sRGB, straight RGBA bytes out.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Row pitch the GPU copies with.
const ROW_ALIGNMENT: u32 = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;

/// A device and a scene renderer drawing into a texture that is read back.
pub struct Offscreen {
    device: wgpu::Device,
    queue: wgpu::Queue,
    backend: wgpu::Backend,
    scene_renderer: SceneRenderer,
}

impl Offscreen {
    /// Any adapter the platform offers (lavapipe counts).
    pub async fn new() -> Result<Self, RenderError> {
        let instance = instance_for(BackendRequest::Auto).await;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions::default())
            .await
            .map_err(|source| RenderError::NoAdapter {
                backends: "any native backend",
                source,
            })?;
        let (device, queue) = request_device(&adapter, "twolinks offscreen").await?;
        let scene_renderer = SceneRenderer::new(&device, FORMAT);
        Ok(Self {
            device,
            queue,
            backend: adapter.get_info().backend,
            scene_renderer,
        })
    }

    /// The backend in use.
    pub fn backend(&self) -> wgpu::Backend {
        self.backend
    }

    /// The scene renderer, to change its style.
    pub fn scene_renderer_mut(&mut self) -> &mut SceneRenderer {
        &mut self.scene_renderer
    }

    /// Draws `scene` at `viewport` and returns its pixels: rows top to bottom, sRGB RGBA8.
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

    /// Draws the starfield, an optional trace and `capsules` (device px), and returns the
    /// pixels: rows top to bottom, sRGB RGBA8 (straight alpha, opaque).
    pub fn render_layers(
        &mut self,
        viewport: Viewport,
        view: &View,
        capsules: &[Capsule],
        trace: Option<&TraceRing>,
    ) -> Result<Vec<u8>, RenderError> {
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
        self.scene_renderer.prepare_layers(
            &self.device,
            &self.queue,
            viewport,
            view,
            capsules,
            trace,
        );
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
        self.scene_renderer.encode(&mut encoder, &target);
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
        let slice = readback.slice(..);
        let (sender, receiver) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            // The receiver outlives the poll below; a send error cannot happen.
            let _ = sender.send(result);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        receiver
            .recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let mapped = slice
            .get_mapped_range()
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let row_bytes = (width * 4) as usize;
        let pixels = mapped
            .chunks(padded_row as usize)
            .flat_map(|row| &row[..row_bytes])
            .copied()
            .collect();
        drop(mapped);
        readback.unmap();
        Ok(pixels)
    }
}
