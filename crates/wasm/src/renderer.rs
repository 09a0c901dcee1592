//! `Renderer`: the picture of a `Pendulum` on a canvas, through WebGPU or WebGL2.

use crate::pendulum::Pendulum;
use twolinks_render::Viewport;
use twolinks_render::butterfly::ButterflyCopies;
use twolinks_render::icon::{IconComposer, icon_view, icon_viewport};
use twolinks_render::map::picture::PictureRenderer;
use twolinks_render::offscreen::Offscreen;
use twolinks_render::scene::Capsule;
use twolinks_render::{Scene, SurfaceRenderer, View, backend_name};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Draws a pendulum on one canvas: the scene and the icon. The GPU map and butterfly are
/// handles of their own (`startGpuMap`, `startGpuButterfly`: map.rs, butterfly.rs), made on
/// this renderer's device when their mode starts.
#[wasm_bindgen]
pub struct Renderer {
    pub(crate) surface: SurfaceRenderer,
    pub(crate) view: View,
    icon: IconComposer,
    /// Created at the first export (its pipelines cost a few ms).
    pub(crate) offscreen: Option<Offscreen>,
    /// The worker's butterfly copies as drawn, while it shows (butterfly.rs).
    pub(crate) butterfly: Option<ButterflyCopies>,
    /// The CPU map's picture renderer, from its first picture (map.rs).
    pub(crate) picture: Option<PictureRenderer>,
    /// The canvas's top-left corner the page covers with its read-out, CSS px `[width,
    /// height]`: the map and its legend keep clear of it (map.rs).
    pub(crate) covered_css: [f32; 2],
}

#[wasm_bindgen]
impl Renderer {
    /// Starts drawing on `canvas` with this build's backend (WebGPU in the WebGPU build,
    /// WebGL2 in the WebGL2 build). Rejects with the reason in words.
    pub async fn create(canvas: HtmlCanvasElement) -> Result<Renderer, JsError> {
        let viewport = Viewport {
            width_px: canvas.width().max(1),
            height_px: canvas.height().max(1),
            device_pixel_ratio: 1.0,
        };
        let surface = SurfaceRenderer::new(wgpu::SurfaceTarget::Canvas(canvas), viewport)
            .await
            .map_err(|e| JsError::new(&e.to_string()))?;
        let (css_width, css_height) = viewport.css_size();
        Ok(Self {
            surface,
            view: View::fit(css_width, css_height, 1.0),
            icon: IconComposer::new(),
            offscreen: None,
            butterfly: None,
            picture: None,
            covered_css: [0.0; 2],
        })
    }

    /// Why the GPU device was lost, once it has been; until `recover`, nothing should be drawn.
    #[wasm_bindgen(js_name = deviceLost)]
    pub fn device_lost(&self) -> Option<String> {
        self.surface.device_lost()
    }

    /// Destroys the GPU device, as a driver reset would: for the test of recovery.
    #[wasm_bindgen(js_name = loseDevice)]
    pub fn lose_device(&self) {
        self.surface.destroy_device();
    }

    /// Draws from now on through `fresh`'s device (created on the same canvas after a loss).
    /// The view, the drawing size and the composed icon stay; what lived on the lost device (the
    /// copies' traces, the CPU map's texture, the export target) is dropped and made again on
    /// first use. A `GpuMap` or `GpuButterfly` of the lost device is the page's to free.
    pub fn recover(&mut self, fresh: Renderer) {
        let viewport = self.surface.viewport();
        let icon = std::mem::take(&mut self.icon);
        *self = Renderer {
            view: self.view,
            icon,
            covered_css: self.covered_css,
            ..fresh
        };
        self.surface.resize(viewport);
    }

    /// `"webgpu"` or `"webgl2"`.
    #[wasm_bindgen(unchecked_return_type = "Backend")]
    pub fn backend(&self) -> String {
        backend_name(self.surface.backend()).to_owned()
    }

    /// Follows the canvas's CSS size and the device pixel ratio (resize, rotation, zoom).
    pub fn resize(&mut self, css_width: f64, css_height: f64, device_pixel_ratio: f64) {
        let dpr = if device_pixel_ratio.is_finite() && device_pixel_ratio > 0.0 {
            device_pixel_ratio
        } else {
            1.0
        };
        let to_px = |css: f64| {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            // clamped to the texture limit by the surface
            let px = (css * dpr).round().clamp(1.0, 16384.0) as u32;
            px
        };
        self.surface.resize(Viewport {
            width_px: to_px(css_width),
            height_px: to_px(css_height),
            device_pixel_ratio: dpr,
        });
    }

    /// Draws the pendulum's current state, trace and gravity.
    pub fn draw(&mut self, pendulum: &Pendulum) {
        let stepper = pendulum.stepper();
        let params = stepper.model().params();
        let (css_width, css_height) = self.surface.viewport().css_size();
        self.view = View::fit(css_width, css_height, params.reach_m());
        let scene = Scene {
            points: stepper.model().points(stepper.state()),
            gravity_mps2: params.gravity(),
            reach_m: params.reach_m(),
            trace: stepper.trace(),
        };
        self.surface.render(&self.view, &scene);
    }

    /// Where the last frame put the pivot O and at what scale, as the numbers
    /// `constants().framingFields` names (CSS px from the canvas's top-left, y down; px per m).
    pub fn framing(&self) -> Vec<f64> {
        vec![
            self.view.origin_css.x,
            self.view.origin_css.y,
            self.view.px_per_m_css,
        ]
    }

    /// Composes the seed notebook's icon figure for `pendulum`'s run: its parameters, gravity
    /// and joint damping now, from its initial state, over `durationSecs`, integrated as the seed does
    /// (RK45, rtol 1e-9). Only recomputed when one of those changed. Returns the markers per
    /// path. A bad duration or a failed run throws, and the last picture stays.
    #[wasm_bindgen(js_name = composeIcon)]
    pub fn compose_icon(
        &mut self,
        pendulum: &Pendulum,
        #[wasm_bindgen(js_name = durationSecs)] duration_secs: f64,
    ) -> Result<usize, JsError> {
        let stepper = pendulum.stepper();
        self.icon
            .compose(stepper.model(), *stepper.initial_state(), duration_secs)
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// Draws the composed icon on the canvas: the seed's square, as large as fits, centred.
    #[wasm_bindgen(js_name = drawIcon)]
    pub fn draw_icon(&mut self) -> Result<(), JsError> {
        let viewport = self.surface.viewport();
        let size = (viewport.width_px, viewport.height_px);
        let capsules = self
            .icon
            .capsules_for(size.0, size.1)
            .map_err(|e| JsError::new(&e.to_string()))?;
        // The capsules are in device px; the view is kept in CSS px, as `view()` reports it,
        // so pointer steering aims at the icon's pivot.
        let view_px = icon_view(size.0, size.1);
        let dpr = viewport.device_pixel_ratio;
        self.view = View {
            origin_css: view_px.origin_css / dpr,
            px_per_m_css: view_px.px_per_m_css / dpr,
        };
        self.surface.render_layers(&self.view, capsules, None);
        Ok(())
    }

    /// The composed icon as a `sidePx` square picture, drawn offscreen on this renderer's
    /// device: resolves to its RGBA8 pixels, rows top to bottom (sRGB, opaque), for the page to
    /// encode as PNG. Throws if nothing was composed or the side is out of range.
    #[wasm_bindgen(js_name = exportIcon, unchecked_return_type = "Promise<Uint8Array>")]
    pub fn export_icon(
        &mut self,
        #[wasm_bindgen(js_name = sidePx)] side_px: u32,
    ) -> Result<js_sys::Promise, JsError> {
        let capsules = self
            .icon
            .export_capsules(side_px)
            .map_err(|e| JsError::new(&e.to_string()))?;
        let pending = self.offscreen().start_layers(
            icon_viewport(side_px),
            &icon_view(side_px, side_px),
            &capsules,
            None,
        );
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let pixels = pending
                .pixels()
                .await
                .map_err(|e| JsValue::from(JsError::new(&e.to_string())))?;
            Ok(js_sys::Uint8Array::from(pixels.as_slice()).into())
        }))
    }
}

impl Renderer {
    /// The offscreen target on this renderer's device, made at the first export (its pipelines
    /// cost a few ms).
    pub(crate) fn offscreen(&mut self) -> &mut Offscreen {
        let surface = &self.surface;
        self.offscreen.get_or_insert_with(|| surface.offscreen())
    }

    /// Fits the view to `pendulum` (as `draw` does) and returns its capsules, to
    /// draw over the copies.
    pub(crate) fn fit_main_pendulum(&mut self, pendulum: &Pendulum) -> Vec<Capsule> {
        let stepper = pendulum.stepper();
        let model = stepper.model();
        let params = model.params();
        let viewport = self.surface.viewport();
        let (css_width, css_height) = viewport.css_size();
        self.view = View::fit(css_width, css_height, params.reach_m());
        let scene = Scene {
            points: model.points(stepper.state()),
            gravity_mps2: params.gravity(),
            reach_m: params.reach_m(),
            trace: stepper.trace(),
        };
        scene.capsules(
            &self.view,
            viewport.device_pixel_ratio,
            &self.surface.style(),
        )
    }
}
