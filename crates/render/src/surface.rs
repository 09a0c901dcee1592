//! A renderer presenting to a surface: in the browser, a canvas drawn by WebGPU where the
//! browser offers an adapter and by WebGL2 otherwise.

use crate::error::RenderError;
use crate::gpu::{SceneRenderer, Viewport};
use crate::offscreen::Offscreen;
use crate::scene::{Capsule, Scene};
use crate::view::View;
use twolinks_core::trace::TraceRing;

/// Which backends to try.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BackendRequest {
    /// WebGPU where the browser has an adapter, else WebGL2 (natively: whatever is built in).
    Auto,
    /// WebGL2 only (`?renderer=webgl2`).
    WebGl2,
}

impl BackendRequest {
    fn describe(self) -> &'static str {
        match self {
            Self::Auto => "WebGPU or WebGL2",
            Self::WebGl2 => "WebGL2 only",
        }
    }
}

/// The instance for `request`: with WebGPU detection for `Auto`, so a browser that defines
/// `navigator.gpu` but has no adapter still falls back to WebGL2.
pub async fn instance_for(request: BackendRequest) -> wgpu::Instance {
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
    match request {
        BackendRequest::Auto => {
            descriptor.backends = wgpu::Backends::all();
            wgpu::util::new_instance_with_webgpu_detection(descriptor).await
        }
        BackendRequest::WebGl2 => {
            descriptor.backends = wgpu::Backends::GL;
            wgpu::Instance::new(descriptor)
        }
    }
}

/// A device on `adapter` with WebGL2's floor of limits, within what the adapter offers: the
/// same limits wherever the picture is drawn.
pub async fn request_device(
    adapter: &wgpu::Adapter,
    label: &str,
) -> Result<(wgpu::Device, wgpu::Queue), RenderError> {
    let required_limits =
        wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
    let device = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some(label),
            required_limits,
            ..Default::default()
        })
        .await?;
    Ok(device)
}

/// Draws scenes into a presentable surface.
pub struct SurfaceRenderer {
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    backend: wgpu::Backend,
    viewport: Viewport,
    scene_renderer: SceneRenderer,
}

impl SurfaceRenderer {
    /// Creates the surface on `target` (a canvas in the browser) and a device that can draw on it.
    pub async fn new(
        target: impl Into<wgpu::SurfaceTarget<'static>>,
        request: BackendRequest,
        viewport: Viewport,
    ) -> Result<Self, RenderError> {
        let instance = instance_for(request).await;
        let surface = instance.create_surface(target)?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                compatible_surface: Some(&surface),
                ..Default::default()
            })
            .await
            .map_err(|source| RenderError::NoAdapter {
                backends: request.describe(),
                source,
            })?;
        let (device, queue) = request_device(&adapter, "twolinks").await?;
        let mut config = surface
            .get_default_config(
                &adapter,
                viewport.width_px.max(1),
                viewport.height_px.max(1),
            )
            .ok_or(RenderError::UnsupportedSurface)?;
        config.alpha_mode = wgpu::CompositeAlphaMode::Opaque;
        surface.configure(&device, &config);
        let scene_renderer = SceneRenderer::new(&device, config.format);
        Ok(Self {
            surface,
            device,
            queue,
            config,
            backend: adapter.get_info().backend,
            viewport,
            scene_renderer,
        })
    }

    /// The backend in use.
    pub fn backend(&self) -> wgpu::Backend {
        self.backend
    }

    /// The drawing size.
    pub fn viewport(&self) -> Viewport {
        self.viewport
    }

    /// Follows a canvas resize (or rotation, or a new device pixel ratio).
    pub fn resize(&mut self, viewport: Viewport) {
        let max_side = self.device.limits().max_texture_dimension_2d;
        let viewport = Viewport {
            width_px: viewport.width_px.clamp(1, max_side),
            height_px: viewport.height_px.clamp(1, max_side),
            ..viewport
        };
        if viewport == self.viewport {
            return;
        }
        self.viewport = viewport;
        self.config.width = viewport.width_px;
        self.config.height = viewport.height_px;
        self.surface.configure(&self.device, &self.config);
    }

    /// Draws and presents one frame; a frame the surface cannot take now is skipped.
    pub fn render(&mut self, view: &View, scene: &Scene<'_>) {
        let capsules = scene.capsules(
            view,
            self.viewport.device_pixel_ratio,
            &self.scene_renderer.style,
        );
        self.render_layers(view, &capsules, Some(scene.trace));
    }

    /// Draws and presents the starfield, an optional trace and `capsules` (device px, in
    /// order); a frame the surface cannot take now is skipped.
    pub fn render_layers(&mut self, view: &View, capsules: &[Capsule], trace: Option<&TraceRing>) {
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(texture)
            | wgpu::CurrentSurfaceTexture::Suboptimal(texture) => texture,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.device, &self.config);
                return;
            }
            wgpu::CurrentSurfaceTexture::Timeout
            | wgpu::CurrentSurfaceTexture::Occluded
            | wgpu::CurrentSurfaceTexture::Validation => return,
        };
        let target = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        self.scene_renderer.prepare_layers(
            &self.device,
            &self.queue,
            self.viewport,
            view,
            capsules,
            trace,
        );
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        self.scene_renderer.encode(&mut encoder, &target);
        self.queue.submit([encoder.finish()]);
        self.queue.present(texture);
    }

    /// Pictures in memory on this renderer's device (exports: no second graphics context,
    /// which WebGL2 could not share with the canvas anyway).
    pub fn offscreen(&self) -> Offscreen {
        Offscreen::sharing(self.device.clone(), self.queue.clone(), self.backend)
    }
}
