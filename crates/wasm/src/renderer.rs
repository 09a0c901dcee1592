//! `Renderer`: the picture of a `Simulation` on a canvas, through WebGPU or WebGL2.

use crate::simulation::Simulation;
use twolinks_render::gpu::Viewport;
use twolinks_render::{BackendRequest, Scene, SurfaceRenderer, View, backend_name};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Draws a simulation on one canvas.
#[wasm_bindgen]
pub struct Renderer {
    surface: SurfaceRenderer,
    view: View,
}

#[wasm_bindgen]
impl Renderer {
    /// Starts drawing on `canvas`: `request` is `"auto"` (WebGPU where the browser has an
    /// adapter, else WebGL2) or `"webgl2"`. Rejects with the reason in words.
    pub async fn create(
        canvas: HtmlCanvasElement,
        #[wasm_bindgen(unchecked_param_type = "BackendRequest")] request: String,
    ) -> Result<Renderer, JsError> {
        let request = match request.as_str() {
            "auto" => BackendRequest::Auto,
            "webgl2" => BackendRequest::WebGl2,
            other => {
                return Err(JsError::new(&format!(
                    "renderer must be \"auto\" or \"webgl2\" (got \"{other}\")"
                )));
            }
        };
        let viewport = Viewport {
            width_px: canvas.width().max(1),
            height_px: canvas.height().max(1),
            device_pixel_ratio: 1.0,
        };
        let surface = SurfaceRenderer::new(wgpu::SurfaceTarget::Canvas(canvas), request, viewport)
            .await
            .map_err(|e| JsError::new(&e.to_string()))?;
        let (css_width, css_height) = viewport.css_size();
        Ok(Self {
            surface,
            view: View::fit(css_width, css_height, 1.0),
        })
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

    /// Draws the simulation's current state, trace and gravity.
    pub fn draw(&mut self, simulation: &Simulation) {
        let stepper = simulation.stepper();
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

    /// `[origin_x_css, origin_y_css, px_per_m_css]` of the last frame: O's place on the canvas
    /// (CSS px from its top-left, y down) and the scale.
    pub fn view(&self) -> Vec<f64> {
        vec![
            self.view.origin_css.x,
            self.view.origin_css.y,
            self.view.px_per_m_css,
        ]
    }
}
