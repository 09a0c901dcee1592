//! `Renderer`: the picture of a `Simulation` on a canvas, through WebGPU or WebGL2.

use crate::simulation::Simulation;
use twolinks_core::scenario::{EndsSample, seed_run};
use twolinks_core::{JointDamping, Params, State};
use twolinks_render::gpu::Viewport;
use twolinks_render::icon::{ICON_MAX_DURATION_SECS, icon_capsules, icon_view, icon_viewport};
use twolinks_render::offscreen::Offscreen;
use twolinks_render::scene::Capsule;
use twolinks_render::{Scene, SurfaceRenderer, View, backend_name};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Exported icon sides, px: from a favicon to twice the seed's figure.
const EXPORT_MIN_SIDE_PX: u32 = 16;
const EXPORT_MAX_SIDE_PX: u32 = 2048;

/// Draws a simulation on one canvas.
#[wasm_bindgen]
pub struct Renderer {
    surface: SurfaceRenderer,
    view: View,
    icon: Option<IconPicture>,
    /// Created at the first export (its pipelines cost a few ms).
    offscreen: Option<Offscreen>,
}

/// The seed's icon run as last composed, and what it was composed from.
struct IconPicture {
    params: Params,
    damping: JointDamping,
    initial_state: State,
    duration_secs: f64,
    samples: Vec<EndsSample>,
    /// Markers for the canvas at `capsules_size_px`.
    capsules: Vec<Capsule>,
    capsules_size_px: (u32, u32),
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
            icon: None,
            offscreen: None,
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

    /// Composes the seed notebook's icon figure for `simulation`'s run: its parameters, gravity
    /// and joint damping now, from its initial state, over `durationSecs`, integrated as the seed does
    /// (RK45, rtol 1e-9). Only recomputed when one of those changed. Returns the markers per
    /// path. A bad duration or a failed run throws, and the last picture stays.
    #[wasm_bindgen(js_name = composeIcon)]
    pub fn compose_icon(
        &mut self,
        simulation: &Simulation,
        #[wasm_bindgen(js_name = durationSecs)] duration_secs: f64,
    ) -> Result<usize, JsError> {
        let stepper = simulation.stepper();
        let params = *stepper.model().params();
        let damping = stepper.model().damping();
        let initial_state = *stepper.initial_state();
        if let Some(icon) = &self.icon
            && icon.params == params
            && icon.damping == damping
            && icon.initial_state == initial_state
            && icon.duration_secs == duration_secs
        {
            return Ok(icon.samples.len());
        }
        if !(duration_secs > 0.0 && duration_secs <= ICON_MAX_DURATION_SECS) {
            return Err(JsError::new(&format!(
                "icon run must be > 0 and at most {ICON_MAX_DURATION_SECS} s (got {duration_secs})"
            )));
        }
        let samples = seed_run(stepper.model(), initial_state, duration_secs)
            .map_err(|e| JsError::new(&format!("the icon's run failed: {e}")))?;
        let count = samples.len();
        self.icon = Some(IconPicture {
            params,
            damping,
            initial_state,
            duration_secs,
            samples,
            capsules: Vec::new(),
            capsules_size_px: (0, 0),
        });
        Ok(count)
    }

    /// Draws the composed icon on the canvas: the seed's square, as large as fits, centred.
    #[wasm_bindgen(js_name = drawIcon)]
    pub fn draw_icon(&mut self) -> Result<(), JsError> {
        let viewport = self.surface.viewport();
        let size = (viewport.width_px, viewport.height_px);
        let Some(icon) = self.icon.as_mut() else {
            return Err(JsError::new("no icon to draw: composeIcon first"));
        };
        if icon.capsules_size_px != size {
            icon.capsules = icon_capsules(&icon.samples, size.0, size.1);
            icon.capsules_size_px = size;
        }
        // The capsules are in device px; the view is kept in CSS px, as `view()` reports it,
        // so pointer steering aims at the icon's pivot.
        let view_px = icon_view(size.0, size.1);
        let dpr = viewport.device_pixel_ratio;
        self.view = View {
            origin_css: view_px.origin_css / dpr,
            px_per_m_css: view_px.px_per_m_css / dpr,
        };
        self.surface.render_layers(&self.view, &icon.capsules, None);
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
        if !(EXPORT_MIN_SIDE_PX..=EXPORT_MAX_SIDE_PX).contains(&side_px) {
            return Err(JsError::new(&format!(
                "icon side must be {EXPORT_MIN_SIDE_PX} to {EXPORT_MAX_SIDE_PX} px (got {side_px})"
            )));
        }
        let Some(icon) = self.icon.as_ref() else {
            return Err(JsError::new("no icon to export: composeIcon first"));
        };
        let capsules = icon_capsules(&icon.samples, side_px, side_px);
        let surface = &self.surface;
        let offscreen = self.offscreen.get_or_insert_with(|| surface.offscreen());
        let pending = offscreen.start_layers(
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
