//! The many-pendulum views on the renderer: the butterfly's copies drawn with the main
//! pendulum, the chaos map computed and drawn on the GPU (WebGPU), and a CPU-coloured map
//! drawn as a picture (WebGL2, from the worker).

use crate::renderer::Renderer;
use crate::simulation::Simulation;
use twolinks_core::ensemble::{
    MAP_SIZE_MAX, MAP_SIZE_MIN, MapGravity, MapGrid, MapWindow, down_rad,
};
use twolinks_js::js_error;
use twolinks_render::Viewport;
use twolinks_render::butterfly::ButterflyCopies;
use twolinks_render::map::picture::PictureRenderer;
use twolinks_render::map::{GpuMap, MapColouring, MapLayout, MapPlacement, MapRunSpec};
use twolinks_render::offscreen::Offscreen;
use twolinks_render::pendulums::GpuPendulum;
use twolinks_render::scene::Capsule;
use twolinks_render::{Scene, View};
use wasm_bindgen::prelude::*;

fn colouring(name: &str) -> Result<MapColouring, JsError> {
    match name {
        "flip" => Ok(MapColouring::FlipTime),
        "angles" => Ok(MapColouring::Angles),
        other => Err(JsError::new(&format!(
            "the map's colouring must be \"flip\" or \"angles\" (got \"{other}\")"
        ))),
    }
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

#[wasm_bindgen]
impl Renderer {
    /// Whether this renderer's device can compute the chaos map (WebGPU: yes; WebGL2: no).
    #[wasm_bindgen(js_name = supportsCompute)]
    pub fn supports_compute(&self) -> bool {
        self.surface.supports_compute()
    }

    /// Draws `simulation` with the butterfly's copies under it: `anglesRad` holds θa, θb of
    /// each copy (rad). A different count of copies starts their traces over.
    #[wasm_bindgen(js_name = drawButterfly)]
    pub fn draw_butterfly(
        &mut self,
        simulation: &Simulation,
        #[wasm_bindgen(js_name = anglesRad)] angles_rad: &[f64],
    ) -> Result<(), JsError> {
        let copies = angles_rad.len() / 2;
        let stepper = simulation.stepper();
        let model = stepper.model();
        let butterfly = match &mut self.butterfly {
            Some(b) if b.len() == copies => b,
            slot => slot.insert(ButterflyCopies::new(copies)),
        };
        butterfly.update(model, angles_rad).map_err(js_error)?;
        let main = self.fit_main_pendulum(simulation);
        let style = self.surface.style();
        let dpr = self.surface.viewport().device_pixel_ratio;
        let Some(butterfly) = &self.butterfly else {
            return Ok(());
        };
        let mut capsules = butterfly.capsules(&self.view, dpr, &style);
        capsules.extend(main);
        self.surface
            .render_layers(&self.view, &capsules, Some(stepper.trace()));
        Ok(())
    }

    /// Forgets the copies' traces (the butterfly started over).
    #[wasm_bindgen(js_name = clearButterfly)]
    pub fn clear_butterfly(&mut self) {
        if let Some(butterfly) = &mut self.butterfly {
            butterfly.clear();
        }
        if let Some(butterfly) = &mut self.gpu_butterfly {
            butterfly.clear_traces();
        }
    }

    /// Where the maps are drawn on this canvas, CSS px: as [`map_layout`] gives it.
    #[wasm_bindgen(js_name = mapPlacement)]
    pub fn map_placement(&self) -> Vec<f64> {
        layout_numbers(self.surface.viewport())
    }

    /// Draws a CPU-coloured map: `size × size` RGBA8 sRGB pixels, top row first (the
    /// largest θb₀), in the map's square.
    #[wasm_bindgen(js_name = drawPicture)]
    pub fn draw_picture(&mut self, size: u32, rgba: &[u8]) -> Result<(), JsError> {
        let format = self.surface.format();
        let device = self.surface.device().clone();
        let queue = self.surface.queue().clone();
        let picture = self
            .picture
            .get_or_insert_with(|| PictureRenderer::new(&device, format));
        picture
            .upload(&device, &queue, size, rgba)
            .map_err(js_error)?;
        picture.prepare(&queue, MapLayout::framed(self.surface.viewport()).square);
        let picture = &*picture;
        self.surface
            .render_with(|encoder, target| picture.encode(encoder, target));
        Ok(())
    }

    /// Draws the last CPU picture again (nothing new from the worker this frame).
    #[wasm_bindgen(js_name = redrawPicture)]
    pub fn redraw_picture(&mut self) {
        let Some(picture) = &self.picture else {
            return;
        };
        picture.prepare(
            self.surface.queue(),
            MapLayout::framed(self.surface.viewport()).square,
        );
        self.surface
            .render_with(|encoder, target| picture.encode(encoder, target));
    }

    /// Starts a chaos map on the GPU for `simulation`'s model and gravity now: `size × size`
    /// starts at rest over φa ∈ [aMin, aMax], φb ∈ [bMin, bMax] (rad from down), stepped by
    /// `dtSecs`, flip times coloured up to `tMaxSecs`, gravity `"follow"` (each change acts
    /// on every pixel) or `"hold"` (the energy bound's pixels skipped). Replaces any map.
    /// Throws, naming the problem, when the device has no compute, the map does not fit it,
    /// or an argument is wrong.
    #[allow(clippy::too_many_arguments)] // the grid's four edges, one JS call
    #[wasm_bindgen(js_name = startGpuMap)]
    pub fn start_gpu_map(
        &mut self,
        simulation: &Simulation,
        size: usize,
        #[wasm_bindgen(js_name = aMinRad)] a_min_rad: f64,
        #[wasm_bindgen(js_name = aMaxRad)] a_max_rad: f64,
        #[wasm_bindgen(js_name = bMinRad)] b_min_rad: f64,
        #[wasm_bindgen(js_name = bMaxRad)] b_max_rad: f64,
        #[wasm_bindgen(js_name = dtSecs)] dt_secs: f64,
        #[wasm_bindgen(js_name = tMaxSecs)] t_max_secs: f32,
        #[wasm_bindgen(unchecked_param_type = "\"follow\" | \"hold\"")] gravity: &str,
    ) -> Result<(), JsError> {
        let gravity: MapGravity = gravity.parse().map_err(js_error)?;
        let window = MapWindow {
            phi_a_rad: [a_min_rad, a_max_rad],
            phi_b_rad: [b_min_rad, b_max_rad],
        };
        let model = simulation.stepper().model();
        let down = down_rad(model.params().gravity());
        let grid =
            MapGrid::new(size, window, down, MAP_SIZE_MIN..=MAP_SIZE_MAX).map_err(js_error)?;
        self.gpu_map = None;
        let spec = MapRunSpec {
            dt_secs,
            t_max_secs,
            gravity,
        };
        let map = GpuMap::new(
            self.surface.device(),
            self.surface.queue(),
            self.surface.format(),
            model,
            grid,
            spec,
        )
        .map_err(js_error)?;
        self.gpu_map = Some(map);
        Ok(())
    }

    /// The GPU map as shown, one pixel per cell, coloured `"flip"` or `"angles"`, drawn
    /// offscreen on this renderer's device: resolves to `size²` RGBA8 pixels, rows top (the
    /// largest φb₀) to bottom, for the page's PNG.
    #[wasm_bindgen(js_name = exportGpuMap, unchecked_return_type = "Promise<Uint8Array>")]
    pub fn export_gpu_map(&mut self, colouring_name: &str) -> Result<js_sys::Promise, JsError> {
        let colouring = colouring(colouring_name)?;
        let surface = &self.surface;
        let offscreen = self.offscreen.get_or_insert_with(|| surface.offscreen());
        let map = self.gpu_map.as_ref().ok_or_else(no_gpu_map)?;
        let renderer = map
            .renderer_for(offscreen.device(), Offscreen::FORMAT)
            .map_err(js_error)?;
        let side = u32::try_from(map.grid().size()).map_err(js_error)?;
        let viewport = Viewport {
            width_px: side,
            height_px: side,
            device_pixel_ratio: 1.0,
        };
        renderer.prepare(
            offscreen.queue(),
            MapPlacement::centred(viewport),
            colouring,
            map.down_rad(),
        );
        let pending =
            offscreen.start_drawing(viewport, |encoder, target| renderer.encode(encoder, target));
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
    #[wasm_bindgen(js_name = gpuMapFlipTimes, unchecked_return_type = "Promise<Float32Array>")]
    pub fn gpu_map_flip_times(&self) -> Result<js_sys::Promise, JsError> {
        use twolinks_render::pendulums::NEVER_FLIPS;
        let pending = self.gpu_map_ref()?.pendulums().read_back();
        Ok(wasm_bindgen_futures::future_to_promise(async move {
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
        }))
    }

    /// Gravity for the GPU map's steps to come, m/s² (a map that follows the tilt): it acts
    /// on every pixel's pendulum. Throws for a map that holds its gravity.
    #[wasm_bindgen(js_name = setGpuMapGravity)]
    pub fn set_gpu_map_gravity(&mut self, g_x: f64, g_y: f64) -> Result<(), JsError> {
        self.gpu_map_mut()?
            .set_gravity([g_x, g_y])
            .map_err(js_error)
    }

    /// Drops the GPU map (its buffers go with it).
    #[wasm_bindgen(js_name = stopGpuMap)]
    pub fn stop_gpu_map(&mut self) {
        self.gpu_map = None;
    }

    /// Brings the GPU map towards `targetSecs` within `budget` pendulum-steps (this frame's
    /// share of the GPU); returns the pendulum-steps submitted.
    #[wasm_bindgen(js_name = advanceGpuMap)]
    pub fn advance_gpu_map(
        &mut self,
        budget: f64,
        #[wasm_bindgen(js_name = targetSecs)] target_secs: f64,
    ) -> Result<f64, JsError> {
        if !(budget.is_finite() && budget >= 1.0) {
            return Err(JsError::new(&format!(
                "the map's step budget must be at least 1 pendulum-step (got {budget})"
            )));
        }
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // ≥ 1, finite
        let budget = budget.min(1e15) as u64;
        let map = self.gpu_map_mut()?;
        #[allow(clippy::cast_precision_loss)] // counts far below 2⁵³
        let done = map.advance(budget, target_secs).map_err(js_error)? as f64;
        Ok(done)
    }

    /// The GPU map's time, s.
    #[wasm_bindgen(js_name = gpuMapTimeSecs)]
    pub fn gpu_map_time_secs(&self) -> Result<f64, JsError> {
        Ok(self.gpu_map_ref()?.time_secs())
    }

    /// Starts the energy bound proves can never flip (black, not integrated).
    #[wasm_bindgen(js_name = gpuMapNeverFlipping)]
    pub fn gpu_map_never_flipping(&self) -> Result<usize, JsError> {
        Ok(self.gpu_map_ref()?.never_flipping())
    }

    /// Draws the GPU map in the map's square, coloured `"flip"` or `"angles"`.
    #[wasm_bindgen(js_name = drawGpuMap)]
    pub fn draw_gpu_map(&mut self, colouring_name: &str) -> Result<(), JsError> {
        let colouring = colouring(colouring_name)?;
        let placement = MapLayout::framed(self.surface.viewport()).square;
        let map = self.gpu_map.as_ref().ok_or_else(no_gpu_map)?;
        map.prepare(self.surface.queue(), placement, colouring);
        self.surface
            .render_with(|encoder, target| map.encode(encoder, target));
        Ok(())
    }

    /// Reads back pixel `(i, j)` (column, row): resolves to `[θa, θb, ωa, ωb, flipASecs,
    /// flipBSecs]`, negative flip times where that link has not flipped.
    #[wasm_bindgen(js_name = gpuMapPixel, unchecked_return_type = "Promise<Float64Array>")]
    pub fn gpu_map_pixel(&self, i: usize, j: usize) -> Result<js_sys::Promise, JsError> {
        let pending = self
            .gpu_map_ref()?
            .start_pixel_read(i, j)
            .map_err(js_error)?;
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let pendulums = pending
                .pendulums()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            let numbers: Vec<f64> = pendulums.first().map(pixel_numbers).unwrap_or_default();
            Ok(js_sys::Float64Array::from(numbers.as_slice()).into())
        }))
    }

    /// Reads back how many of the GPU map's pixels have flipped: resolves to a number.
    #[wasm_bindgen(js_name = gpuMapFlippedCount, unchecked_return_type = "Promise<number>")]
    pub fn gpu_map_flipped_count(&self) -> Result<js_sys::Promise, JsError> {
        let pending = self.gpu_map_ref()?.start_flipped_count_read();
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let count = pending
                .count()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            Ok(JsValue::from_f64(f64::from(count)))
        }))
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
    layout_numbers(Viewport {
        width_px: width_css,
        height_px: height_css,
        device_pixel_ratio: 1.0,
    })
}

/// The smallest picture `[width, height]`, CSS px, whose [`map_layout`] holds a `sideCss` map
/// with its legend: the page's PNG of the map.
#[wasm_bindgen(js_name = mapPictureSize)]
pub fn map_picture_size(#[wasm_bindgen(js_name = sideCss)] side_css: f32) -> Vec<f32> {
    MapLayout::picture_size_css(side_css).to_vec()
}

fn layout_numbers(viewport: Viewport) -> Vec<f64> {
    let layout = MapLayout::framed(viewport);
    let dpr = viewport.device_pixel_ratio;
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

fn no_gpu_map() -> JsError {
    JsError::new("no GPU map has been started")
}

impl Renderer {
    /// Fits the view to `simulation`'s pendulum (as `draw` does) and returns its capsules, to
    /// draw over the copies.
    pub(crate) fn fit_main_pendulum(&mut self, simulation: &Simulation) -> Vec<Capsule> {
        let stepper = simulation.stepper();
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

    fn gpu_map_ref(&self) -> Result<&GpuMap, JsError> {
        self.gpu_map.as_ref().ok_or_else(no_gpu_map)
    }

    fn gpu_map_mut(&mut self) -> Result<&mut GpuMap, JsError> {
        self.gpu_map.as_mut().ok_or_else(no_gpu_map)
    }
}
