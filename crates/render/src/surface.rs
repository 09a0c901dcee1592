//! The scene presented on a canvas: a [`Surface`] (the device and its canvas, [`crate::device`])
//! with the [`SceneRenderer`] that draws one pendulum's frame into it.

use crate::device::{Surface, supports_compute};
use crate::error::RenderError;
use crate::offscreen::Offscreen;
use crate::scene::{Capsule, Scene, SceneRenderer, Style};
use crate::view::{View, Viewport};
use twolinks_core::trace::TraceRing;

/// Draws scenes into a presentable surface.
pub struct SurfaceRenderer {
    surface: Surface,
    scene_renderer: SceneRenderer,
}

impl SurfaceRenderer {
    /// Creates the surface on `target` (a canvas in the browser) and a device that can draw on it.
    pub async fn new(
        target: impl Into<wgpu::SurfaceTarget<'static>>,
        viewport: Viewport,
    ) -> Result<Self, RenderError> {
        let surface = Surface::new(target, viewport).await?;
        let scene_renderer = SceneRenderer::new(surface.device(), surface.format());
        Ok(Self {
            surface,
            scene_renderer,
        })
    }

    /// Why the device was lost (a driver reset, the browser reclaiming it, [`Self::destroy_device`]),
    /// once it has been: from then on nothing it draws or computes is kept.
    pub fn device_lost(&self) -> Option<String> {
        self.surface.device_lost()
    }

    /// Destroys the device, as a driver reset would (the test of recovery); the loss is
    /// reported through [`Self::device_lost`] once the backend has processed it.
    pub fn destroy_device(&self) {
        self.surface.destroy_device();
    }

    /// The backend in use.
    pub fn backend(&self) -> wgpu::Backend {
        self.surface.backend()
    }

    /// Whether this renderer's device can run the compute kernels (not on WebGL2).
    pub fn supports_compute(&self) -> bool {
        supports_compute(&self.surface.device().limits())
    }

    /// The device, to share with other GPU work (the map, the butterfly).
    pub fn device(&self) -> &wgpu::Device {
        self.surface.device()
    }

    /// The device's queue.
    pub fn queue(&self) -> &wgpu::Queue {
        self.surface.queue()
    }

    /// The drawing size.
    pub fn viewport(&self) -> Viewport {
        self.surface.viewport()
    }

    /// Follows a canvas resize (or rotation, or a new device pixel ratio).
    pub fn resize(&mut self, viewport: Viewport) {
        self.surface.resize(viewport);
    }

    /// Draws and presents one frame; a frame the surface cannot take now is skipped.
    pub fn render(&mut self, view: &View, scene: &Scene<'_>) {
        let capsules = scene.capsules(
            view,
            self.surface.viewport().device_pixel_ratio,
            &self.scene_renderer.style,
        );
        self.render_layers(view, &capsules, Some(scene.trace));
    }

    /// Draws and presents the starfield, an optional trace and `capsules` (device px, in
    /// order); a frame the surface cannot take now is skipped.
    pub fn render_layers(&mut self, view: &View, capsules: &[Capsule], trace: Option<&TraceRing>) {
        self.render_layers_over(view, capsules, trace, None);
    }

    /// As [`Self::render_layers`], with `under`'s capsules, an instance buffer on this device
    /// and its count, drawn over the trace and under `capsules`.
    pub fn render_layers_over(
        &mut self,
        view: &View,
        capsules: &[Capsule],
        trace: Option<&TraceRing>,
        under: Option<(&wgpu::Buffer, u32)>,
    ) {
        let (device, queue) = (self.surface.device().clone(), self.surface.queue().clone());
        let viewport = self.surface.viewport();
        let scene_renderer = &mut self.scene_renderer;
        self.surface.render_with(|encoder, target| {
            scene_renderer.prepare_layers(&device, &queue, viewport, view, capsules, trace);
            scene_renderer.encode_over(encoder, target, under);
        });
    }

    /// Draws and presents whatever `encode` records into the frame's texture (the chaos map);
    /// a frame the surface cannot take now is skipped.
    pub fn render_with(
        &mut self,
        encode: impl FnOnce(&mut wgpu::CommandEncoder, &wgpu::TextureView),
    ) {
        self.surface.render_with(encode);
    }

    /// The look of the drawn parts.
    pub fn style(&self) -> Style {
        self.scene_renderer.style
    }

    /// The texture formats frames are drawn in.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.surface.format()
    }

    /// Pictures in memory on this renderer's device (exports: no second graphics context,
    /// which WebGL2 could not share with the canvas anyway).
    pub fn offscreen(&self) -> Offscreen {
        Offscreen::sharing(
            self.surface.device().clone(),
            self.surface.queue().clone(),
            self.surface.backend(),
        )
    }
}
