//! The chaos map on the canvas: [`GpuMap`], one map run computed and drawn on the GPU
//! (WebGPU), made by `Renderer.startGpuMap`; the CPU-coloured map's picture from the worker
//! (WebGL2, `Renderer.drawPicture`); and where the map and its legend go (`mapLayout`).

use crate::pendulum::Pendulum;
use crate::renderer::Renderer;
use twolinks_core::Decimal;
use twolinks_core::ensemble::{
    MAP_SIZE_MAX, MAP_SIZE_MIN, MapGravity, MapGrid, MapQuantity, MapWindow, down_rad,
};
use twolinks_js::js_error;
use twolinks_render::Viewport;
use twolinks_render::map::picture::PictureRenderer;
use twolinks_render::map::{MapColouring, MapLayout, MapPlacement, MapRunSpec};
use twolinks_render::offscreen::Offscreen;
use twolinks_render::pendulums::{GpuPendulum, NEVER_FLIPS};
use wasm_bindgen::prelude::*;

fn colouring(name: &str) -> Result<MapColouring, JsError> {
    name.parse().map_err(js_error)
}

/// Pixel `(i, j)` of the GPU map as `[θa, θb, ωa, ωb, flip_a_secs, flip_b_secs]` (negative
/// flip times: none yet).
fn pixel_numbers(p: &GpuPendulum) -> Vec<f64> {
    p.state
        .iter()
        .chain(&p.flip_secs)
        .map(|&v| f64::from(v))
        .collect()
}

/// One chaos map run on the renderer's GPU device: its pendulums, their pipelines and
/// buffers, made when it starts and freed with it (`free()`).
#[wasm_bindgen]
pub struct GpuMap {
    run: twolinks_render::map::GpuMap,
}

#[wasm_bindgen]
impl Renderer {
    /// Whether this renderer's device can compute the chaos map (WebGPU: yes; WebGL2: no).
    #[wasm_bindgen(js_name = supportsCompute)]
    pub fn supports_compute(&self) -> bool {
        self.surface.supports_compute()
    }

    /// Starts a chaos map on the GPU for `pendulum`'s model and gravity now: `size × size`
    /// starts at rest over φa ∈ [aMin, aMax], φb ∈ [bMin, bMax] (rad from down), stepped by
    /// `dtSecs`, flip times coloured up to `tMaxSecs`, gravity `"follow"` (each change acts
    /// on every pixel) or `"hold"` (the energy bound's pixels skipped), computing `quantity`:
    /// `"flip"` (left out: the default) or `"lyapunov"` (a tangent beside every pixel's state
    /// for its finite-time Lyapunov exponent, no pixel skipped). Throws, naming the problem,
    /// when the device has no compute, the map does not fit it, or an argument is wrong.
    #[allow(clippy::too_many_arguments)] // the grid's four edges, one JS call
    #[wasm_bindgen(js_name = startGpuMap)]
    pub fn start_gpu_map(
        &self,
        pendulum: &Pendulum,
        size: usize,
        #[wasm_bindgen(js_name = aMinRad)] a_min_rad: f64,
        #[wasm_bindgen(js_name = aMaxRad)] a_max_rad: f64,
        #[wasm_bindgen(js_name = bMinRad)] b_min_rad: f64,
        #[wasm_bindgen(js_name = bMaxRad)] b_max_rad: f64,
        #[wasm_bindgen(js_name = dtSecs)] dt_secs: f64,
        #[wasm_bindgen(js_name = tMaxSecs)] t_max_secs: f32,
        #[wasm_bindgen(unchecked_param_type = "\"follow\" | \"hold\"")] gravity: &str,
        #[wasm_bindgen(unchecked_optional_param_type = "\"flip\" | \"lyapunov\"")] quantity: Option<
            String,
        >,
    ) -> Result<GpuMap, JsError> {
        let gravity: MapGravity = gravity.parse().map_err(js_error)?;
        let quantity: MapQuantity = quantity
            .as_deref()
            .unwrap_or("flip")
            .parse()
            .map_err(js_error)?;
        let window = MapWindow {
            phi_a_rad: [a_min_rad, a_max_rad],
            phi_b_rad: [b_min_rad, b_max_rad],
        };
        let model = pendulum.stepper().model();
        let down = down_rad(model.params().gravity());
        let grid =
            MapGrid::new(size, window, down, MAP_SIZE_MIN..=MAP_SIZE_MAX).map_err(js_error)?;
        let spec = MapRunSpec {
            dt_secs,
            t_max_secs,
            gravity,
            quantity,
        };
        let run = twolinks_render::map::GpuMap::new(
            self.surface.device(),
            self.surface.queue(),
            self.surface.format(),
            model,
            grid,
            spec,
        )
        .map_err(js_error)?;
        Ok(GpuMap { run })
    }

    /// Where the maps are drawn on this canvas, CSS px: as [`map_layout`] gives it, clear of
    /// the corner the page covers.
    #[wasm_bindgen(js_name = mapPlacement)]
    pub fn map_placement(&self) -> Vec<f64> {
        layout_numbers(
            self.map_layout(),
            self.surface.viewport().device_pixel_ratio,
        )
    }

    /// Keeps the map and its legend clear of the canvas's top-left corner, `widthCss ×
    /// heightCss`, that the page covers with its read-out (0 × 0: nothing covered).
    #[wasm_bindgen(js_name = setCoveredCorner)]
    pub fn set_covered_corner(
        &mut self,
        #[wasm_bindgen(js_name = widthCss)] width_css: f32,
        #[wasm_bindgen(js_name = heightCss)] height_css: f32,
    ) {
        self.covered_css = [width_css, height_css];
    }

    /// The map's frame on this canvas.
    pub(crate) fn map_layout(&self) -> MapLayout {
        MapLayout::framed_clear_of(self.surface.viewport(), self.covered_css)
    }

    /// Draws a CPU-coloured map: `size × size` RGBA8 sRGB pixels, top row first (the
    /// largest θb₀), in the map's square.
    #[wasm_bindgen(js_name = drawPicture)]
    pub fn draw_picture(&mut self, size: u32, rgba: &[u8]) -> Result<(), JsError> {
        let placement = self.map_layout().square;
        let format = self.surface.format();
        let device = self.surface.device().clone();
        let queue = self.surface.queue().clone();
        let picture = self
            .picture
            .get_or_insert_with(|| PictureRenderer::new(&device, format));
        picture
            .upload(&device, &queue, size, rgba)
            .map_err(js_error)?;
        picture.prepare(&queue, placement);
        let picture = &*picture;
        self.surface
            .render_with(|encoder, target| picture.encode(encoder, target));
        Ok(())
    }

    /// Draws the last CPU picture again (nothing new from the worker this frame).
    #[wasm_bindgen(js_name = redrawPicture)]
    pub fn redraw_picture(&mut self) {
        let placement = self.map_layout().square;
        let Some(picture) = &self.picture else {
            return;
        };
        picture.prepare(self.surface.queue(), placement);
        self.surface
            .render_with(|encoder, target| picture.encode(encoder, target));
    }
}

#[wasm_bindgen]
impl GpuMap {
    /// Gravity for the steps to come, m/s² (a map that follows the tilt): it acts on every
    /// pixel's pendulum. Throws for a map that holds its gravity.
    #[wasm_bindgen(js_name = setGravity)]
    pub fn set_gravity(&mut self, g_x: f64, g_y: f64) -> Result<(), JsError> {
        self.run.set_gravity([g_x, g_y]).map_err(js_error)
    }

    /// Brings the map towards `targetSecs` within `budget` pendulum-steps (this frame's share
    /// of the GPU); returns the pendulum-steps submitted.
    pub fn advance(
        &mut self,
        budget: f64,
        #[wasm_bindgen(js_name = targetSecs)] target_secs: f64,
    ) -> Result<f64, JsError> {
        if !(budget.is_finite() && budget >= 1.0) {
            return Err(JsError::new(&format!(
                "the map's step budget must be at least 1 pendulum-step (got {})",
                Decimal(budget)
            )));
        }
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // ≥ 1, finite
        let budget = budget.min(1e15) as u64;
        #[allow(clippy::cast_precision_loss)] // counts far below 2⁵³
        let done = self.run.advance(budget, target_secs).map_err(js_error)? as f64;
        Ok(done)
    }

    /// The map's time, s (every pixel has reached it).
    #[wasm_bindgen(js_name = timeSecs)]
    pub fn time_secs(&self) -> f64 {
        self.run.time_secs()
    }

    /// What the map computes: `"flip"` or `"lyapunov"`.
    #[wasm_bindgen(getter, unchecked_return_type = "\"flip\" | \"lyapunov\"")]
    pub fn quantity(&self) -> String {
        match self.run.quantity() {
            MapQuantity::FlipTime => "flip",
            MapQuantity::Lyapunov => "lyapunov",
        }
        .to_owned()
    }

    /// The exponent at the top of the `"lyapunov"` colouring (yellow), s⁻¹: 0.75 per swing
    /// time τ of the map's start (0 for a flip-time map).
    #[wasm_bindgen(getter, js_name = lyapunovTopPerSec)]
    pub fn lyapunov_top_per_sec(&self) -> f64 {
        f64::from(self.run.lyapunov_top_per_sec())
    }

    /// Starts the energy bound proves can never flip (black, not integrated).
    #[wasm_bindgen(js_name = neverFlipping)]
    pub fn never_flipping(&self) -> usize {
        self.run.never_flipping()
    }

    /// Draws the map in `renderer`'s map square, coloured `"flip"`, `"angles"` or (a
    /// Lyapunov map) `"lyapunov"`.
    pub fn draw(&self, renderer: &mut Renderer, colouring_name: &str) -> Result<(), JsError> {
        let colouring = colouring(colouring_name)?;
        self.run.check_colouring(colouring).map_err(js_error)?;
        let placement = renderer.map_layout().square;
        let surface = &mut renderer.surface;
        self.run.prepare(surface.queue(), placement, colouring);
        surface.render_with(|encoder, target| self.run.encode(encoder, target));
        Ok(())
    }

    /// The map as shown, one pixel per cell, coloured as [`Self::draw`] colours it, drawn
    /// offscreen on `renderer`'s device: resolves to `size²` RGBA8 pixels, rows top (the
    /// largest φb₀) to bottom, for the page's PNG.
    #[wasm_bindgen(unchecked_return_type = "Promise<Uint8Array>")]
    pub fn export(
        &self,
        renderer: &mut Renderer,
        colouring_name: &str,
    ) -> Result<js_sys::Promise, JsError> {
        let colouring = colouring(colouring_name)?;
        self.run.check_colouring(colouring).map_err(js_error)?;
        let offscreen = renderer.offscreen();
        let drawer = self
            .run
            .renderer_for(offscreen.device(), Offscreen::FORMAT)
            .map_err(js_error)?;
        let side = u32::try_from(self.run.grid().size()).map_err(js_error)?;
        let viewport = Viewport {
            width_px: side,
            height_px: side,
            device_pixel_ratio: 1.0,
        };
        drawer.prepare(
            offscreen.queue(),
            MapPlacement::centred(viewport),
            colouring,
            self.run.down_rad(),
        );
        let pending =
            offscreen.start_drawing(viewport, |encoder, target| drawer.encode(encoder, target));
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let pixels = pending
                .pixels()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            Ok(js_sys::Uint8Array::from(pixels.as_slice()).into())
        }))
    }

    /// Reads back every pixel's first flip: resolves to `size²` times (s) at `j·size + i`, NaN
    /// where none yet, −1 where the energy bound proves none ever (a held map's skipped pixels).
    #[wasm_bindgen(js_name = flipTimes, unchecked_return_type = "Promise<Float32Array>")]
    pub fn flip_times(&self) -> js_sys::Promise {
        let pending = self.run.pendulums().read_back();
        wasm_bindgen_futures::future_to_promise(async move {
            let pendulums = pending
                .pendulums()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            let times: Vec<f32> = pendulums
                .iter()
                .map(|p| {
                    if p.flip_secs[0] == NEVER_FLIPS {
                        -1.0
                    } else {
                        p.first_flip_secs().unwrap_or(f32::NAN)
                    }
                })
                .collect();
            Ok(js_sys::Float32Array::from(times.as_slice()).into())
        })
    }

    /// Reads back every pixel's finite-time Lyapunov exponent λ_T over the map's time so far:
    /// resolves to `size²` exponents (s⁻¹) at `j·size + i`, NaN before a pixel's first step.
    /// Throws for a flip-time map.
    #[wasm_bindgen(
        js_name = lyapunovExponents,
        unchecked_return_type = "Promise<Float32Array>"
    )]
    pub fn lyapunov_exponents(&self) -> Result<js_sys::Promise, JsError> {
        let pending = self.run.start_tangent_read().map_err(js_error)?;
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let tangents = pending
                .tangents()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            let exponents: Vec<f32> = tangents
                .iter()
                .map(|t| t.lyapunov_per_sec().unwrap_or(f32::NAN))
                .collect();
            Ok(js_sys::Float32Array::from(exponents.as_slice()).into())
        }))
    }

    /// Reads back pixel `(i, j)` (column, row): resolves to `[θa, θb, ωa, ωb, flipASecs,
    /// flipBSecs]`, negative flip times where that link has not flipped, and for a Lyapunov
    /// map a seventh number, its λ_T so far (s⁻¹; NaN before the first step).
    #[wasm_bindgen(unchecked_return_type = "Promise<Float64Array>")]
    pub fn pixel(&self, i: usize, j: usize) -> Result<js_sys::Promise, JsError> {
        let pending = self.run.start_pixel_read(i, j).map_err(js_error)?;
        let tangent = match self.run.quantity() {
            MapQuantity::FlipTime => None,
            MapQuantity::Lyapunov => {
                Some(self.run.start_pixel_tangent_read(i, j).map_err(js_error)?)
            }
        };
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let pendulums = pending
                .pendulums()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            let mut numbers: Vec<f64> = pendulums.first().map(pixel_numbers).unwrap_or_default();
            if let Some(tangent) = tangent {
                let tangents = tangent
                    .tangents()
                    .await
                    .map_err(|e| JsValue::from(js_error(e)))?;
                let lambda = tangents.first().and_then(|t| t.lyapunov_per_sec());
                numbers.push(lambda.map_or(f64::NAN, f64::from));
            }
            Ok(js_sys::Float64Array::from(numbers.as_slice()).into())
        }))
    }

    /// Reads back how many of the map's pixels have flipped: resolves to a number.
    #[wasm_bindgen(js_name = flippedCount, unchecked_return_type = "Promise<number>")]
    pub fn flipped_count(&self) -> js_sys::Promise {
        let pending = self.run.start_flipped_count_read();
        wasm_bindgen_futures::future_to_promise(async move {
            let count = pending
                .count()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            Ok(JsValue::from_f64(f64::from(count)))
        })
    }
}

/// The map's frame on a `widthCss × heightCss` target (CSS px, as on a canvas of that size):
/// `[left, top, side]` of the square, then the colour bar's strip `[left, top, width,
/// height]` (zero-sized: no legend fits), and 1 when the strip stands at the right of the
/// square, 0 when it lies below. The page draws its legend, and lays out its PNG, by it.
#[wasm_bindgen(js_name = mapLayout)]
pub fn map_layout(
    #[wasm_bindgen(js_name = widthCss)] width_css: u32,
    #[wasm_bindgen(js_name = heightCss)] height_css: u32,
) -> Vec<f64> {
    let picture = Viewport {
        width_px: width_css,
        height_px: height_css,
        device_pixel_ratio: 1.0,
    };
    layout_numbers(MapLayout::framed(picture), 1.0)
}

/// The smallest picture `[width, height]`, CSS px, whose [`map_layout`] holds a `sideCss` map
/// with its legend: the page's PNG of the map.
#[wasm_bindgen(js_name = mapPictureSize)]
pub fn map_picture_size(#[wasm_bindgen(js_name = sideCss)] side_css: f32) -> Vec<f32> {
    MapLayout::picture_size_css(side_css).to_vec()
}

fn layout_numbers(layout: MapLayout, dpr: f64) -> Vec<f64> {
    let [x, y, w, h] = layout.strip_px;
    let square = &layout.square;
    let mut numbers: Vec<f64> = [
        square.origin_px[0],
        square.origin_px[1],
        square.side_px,
        x,
        y,
        w,
        h,
    ]
    .map(|px| f64::from(px) / dpr)
    .to_vec();
    numbers.push(if layout.strip_right { 1.0 } else { 0.0 });
    numbers
}
