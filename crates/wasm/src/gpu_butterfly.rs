//! The butterfly on the GPU (WebGPU), for more copies than the worker steps: the renderer
//! holds the copies on its own device, steps them to the main pendulum's time, and draws them
//! from there under it.

use crate::renderer::Renderer;
use crate::simulation::Simulation;
use twolinks_core::ensemble::{BUTTERFLY_MAX_COPIES_GPU, ButterflySpec};
use twolinks_js::js_error;
use twolinks_render::butterfly::gpu::GpuButterfly;
use wasm_bindgen::prelude::*;

/// Steps one frame may take, 0.1 s of copies' time (the stepper's longest frame): a GPU that
/// cannot keep up lets the copies fall behind rather than stall the page.
const MAX_STEPS_PER_FRAME: u32 = 100;

#[wasm_bindgen]
impl Renderer {
    /// Starts `copies` copies within `epsilonRad` of `simulation`'s present state on the GPU
    /// (up to `BUTTERFLY_MAX_COPIES_GPU`), replacing any running; refuses by name.
    #[wasm_bindgen(js_name = startGpuButterfly)]
    pub fn start_gpu_butterfly(
        &mut self,
        simulation: &Simulation,
        copies: f64,
        #[wasm_bindgen(js_name = epsilonRad)] epsilon_rad: f64,
    ) -> Result<(), JsError> {
        let spec = ButterflySpec::from_numbers_up_to(copies, epsilon_rad, BUTTERFLY_MAX_COPIES_GPU)
            .map_err(js_error)?;
        let stepper = simulation.stepper();
        let butterfly = GpuButterfly::new(
            self.surface.device(),
            self.surface.queue(),
            stepper.model(),
            stepper.state(),
            spec,
        )
        .map_err(js_error)?;
        self.gpu_butterfly = Some(butterfly);
        Ok(())
    }

    /// Steps the copies toward `elapsedSecs` (the main pendulum's time since they started)
    /// under `simulation`'s gravity now; returns the steps taken (fewer when far behind).
    #[wasm_bindgen(js_name = advanceGpuButterfly)]
    pub fn advance_gpu_butterfly(
        &mut self,
        simulation: &Simulation,
        #[wasm_bindgen(js_name = elapsedSecs)] elapsed_secs: f64,
    ) -> Result<u32, JsError> {
        let gravity = simulation.stepper().model().params().gravity().to_array();
        self.gpu_butterfly_mut()?
            .advance_to(elapsed_secs, gravity, MAX_STEPS_PER_FRAME)
            .map_err(js_error)
    }

    /// The GPU copies' time since they started, s (NaN when none run).
    #[wasm_bindgen(js_name = gpuButterflyTimeSecs)]
    pub fn gpu_butterfly_time_secs(&self) -> f64 {
        self.gpu_butterfly
            .as_ref()
            .map_or(f64::NAN, GpuButterfly::time_secs)
    }

    /// Draws `simulation` with the GPU copies under it.
    #[wasm_bindgen(js_name = drawGpuButterfly)]
    pub fn draw_gpu_butterfly(&mut self, simulation: &Simulation) -> Result<(), JsError> {
        let main = self.fit_main_pendulum(simulation);
        let dpr = self.surface.viewport().device_pixel_ratio;
        let style = self.surface.style();
        let view = self.view;
        let butterfly = self.gpu_butterfly.as_mut().ok_or_else(no_gpu_butterfly)?;
        butterfly.prepare(&view, dpr, &style);
        let under = butterfly.capsules();
        self.surface.render_layers_over(
            &view,
            &main,
            Some(simulation.stepper().trace()),
            Some(under),
        );
        Ok(())
    }

    /// Reads back the GPU copies' spread, the largest angle distance from the twin: resolves
    /// to radians.
    #[wasm_bindgen(js_name = gpuButterflySpread, unchecked_return_type = "Promise<number>")]
    pub fn gpu_butterfly_spread(&self) -> Result<js_sys::Promise, JsError> {
        let pending = self
            .gpu_butterfly
            .as_ref()
            .ok_or_else(no_gpu_butterfly)?
            .start_spread_read();
        Ok(wasm_bindgen_futures::future_to_promise(async move {
            let spread = pending
                .spread_rad()
                .await
                .map_err(|e| JsValue::from(js_error(e)))?;
            Ok(JsValue::from_f64(f64::from(spread)))
        }))
    }

    /// Stops the GPU copies and frees their buffers.
    #[wasm_bindgen(js_name = stopGpuButterfly)]
    pub fn stop_gpu_butterfly(&mut self) {
        self.gpu_butterfly = None;
    }
}

fn no_gpu_butterfly() -> JsError {
    JsError::new("no GPU butterfly has been started")
}

impl Renderer {
    fn gpu_butterfly_mut(&mut self) -> Result<&mut GpuButterfly, JsError> {
        self.gpu_butterfly.as_mut().ok_or_else(no_gpu_butterfly)
    }
}
