//! The butterfly on the canvas: the worker's copies drawn under the main pendulum
//! (`Renderer.drawButterfly`), and [`GpuButterfly`], copies stepped and drawn on the
//! renderer's GPU device (WebGPU) for more than the worker steps, made by
//! `Renderer.startGpuButterfly`.

use crate::pendulum::Pendulum;
use crate::renderer::Renderer;
use twolinks_core::ensemble::{BUTTERFLY_MAX_COPIES_GPU, ButterflySpec};
use twolinks_js::js_error;
use twolinks_render::butterfly::ButterflyCopies;
use wasm_bindgen::prelude::*;

/// Steps one frame may take, 0.1 s of copies' time (the stepper's longest frame): a GPU that
/// cannot keep up lets the copies fall behind rather than stall the page.
const MAX_STEPS_PER_FRAME: u32 = 100;

/// The butterfly's copies on the GPU: their states, traces, pipelines and buffers, made when
/// they start and freed with them (`free()`).
#[wasm_bindgen]
pub struct GpuButterfly {
    copies: twolinks_render::butterfly::gpu::GpuButterfly,
}

#[wasm_bindgen]
impl Renderer {
    /// Draws `pendulum` with the butterfly's copies under it: `anglesRad` holds θa, θb of
    /// each copy (rad). A different count of copies starts their traces over.
    #[wasm_bindgen(js_name = drawButterfly)]
    pub fn draw_butterfly(
        &mut self,
        pendulum: &Pendulum,
        #[wasm_bindgen(js_name = anglesRad)] angles_rad: &[f64],
    ) -> Result<(), JsError> {
        let copies = angles_rad.len() / 2;
        let stepper = pendulum.stepper();
        let model = stepper.model();
        let butterfly = match &mut self.butterfly {
            Some(b) if b.len() == copies => b,
            slot => slot.insert(ButterflyCopies::new(copies)),
        };
        butterfly.update(model, angles_rad).map_err(js_error)?;
        let main = self.fit_main_pendulum(pendulum);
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

    /// Forgets the drawn copies' traces (the butterfly started over).
    #[wasm_bindgen(js_name = clearButterfly)]
    pub fn clear_butterfly(&mut self) {
        if let Some(butterfly) = &mut self.butterfly {
            butterfly.clear();
        }
    }

    /// Starts `copies` copies within `epsilonRad` of `pendulum`'s present state on the GPU
    /// (up to `BUTTERFLY_MAX_COPIES_GPU`); refuses by name.
    #[wasm_bindgen(js_name = startGpuButterfly)]
    pub fn start_gpu_butterfly(
        &self,
        pendulum: &Pendulum,
        copies: f64,
        #[wasm_bindgen(js_name = epsilonRad)] epsilon_rad: f64,
    ) -> Result<GpuButterfly, JsError> {
        let spec = ButterflySpec::from_numbers_up_to(copies, epsilon_rad, BUTTERFLY_MAX_COPIES_GPU)
            .map_err(js_error)?;
        let stepper = pendulum.stepper();
        let copies = twolinks_render::butterfly::gpu::GpuButterfly::new(
            self.surface.device(),
            self.surface.queue(),
            stepper.model(),
            stepper.state(),
            spec,
        )
        .map_err(js_error)?;
        Ok(GpuButterfly { copies })
    }
}

#[wasm_bindgen]
impl GpuButterfly {
    /// Steps the copies toward `elapsedSecs` (the main pendulum's time since they started)
    /// under `pendulum`'s gravity now; returns the steps taken (fewer when far behind).
    pub fn advance(
        &mut self,
        pendulum: &Pendulum,
        #[wasm_bindgen(js_name = elapsedSecs)] elapsed_secs: f64,
    ) -> Result<u32, JsError> {
        let gravity = pendulum.stepper().model().params().gravity().to_array();
        self.copies
            .advance_to(elapsed_secs, gravity, MAX_STEPS_PER_FRAME)
            .map_err(js_error)
    }

    /// The copies' time since they started, s.
    #[wasm_bindgen(js_name = timeSecs)]
    pub fn time_secs(&self) -> f64 {
        self.copies.time_secs()
    }

    /// Draws `pendulum` on `renderer` with the copies under it.
    pub fn draw(&mut self, renderer: &mut Renderer, pendulum: &Pendulum) {
        let main = renderer.fit_main_pendulum(pendulum);
        let dpr = renderer.surface.viewport().device_pixel_ratio;
        let style = renderer.surface.style();
        let view = renderer.view;
        self.copies.prepare(&view, dpr, &style);
        renderer.surface.render_layers_over(
            &view,
            &main,
            Some(pendulum.stepper().trace()),
            Some(self.copies.capsules()),
        );
    }

    /// Reads back the copies' spread, the largest angle distance from the twin: resolves to
    /// radians.
    #[wasm_bindgen(unchecked_return_type = "Promise<number>")]
    pub fn spread(&self) -> js_sys::Promise {
        let pending = self.copies.start_spread_read();
        wasm_bindgen_futures::future_to_promise(async move {
            let spread = pending
                .spread_rad()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            Ok(JsValue::from_f64(f64::from(spread)))
        })
    }

    /// Forgets the copies' traces (the butterfly started over).
    #[wasm_bindgen(js_name = clearTraces)]
    pub fn clear_traces(&mut self) {
        self.copies.clear_traces();
    }
}
