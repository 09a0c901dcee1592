//! `ChaosByEnergyRun`: the page's chaos by energy (the core's `chaos_by_energy` holds every
//! definition), computed a batch of starts at a time so that the worker answers often, and
//! refined pass by pass: each pass adds a batch of starts to every energy, so a coarse curve
//! comes first. Each start's `λ_T` is kept, so a new threshold re-reads them without stepping.
//!
//! The starts of energy `E` after `n` passes are the first `n·batch` of the core's draw for
//! `E` and the seed (the draw takes its generator's numbers in order), and `λ_T` of a start does
//! not depend on its lane neighbours: a finished run's fractions are `chaos_at_energy`'s.

use crate::whole_in;
use twolinks_core::chaos_by_energy::{
    ChaosError, DEFAULT_SEED, EnergyMarks, default_threshold_per_sec, energy_marks,
    energy_surface_starts, evenly_spaced_energies_j, lyapunov_of_starts, step_for_energy_secs,
    summarise,
};
use twolinks_core::lyapunov::time_unit_secs;
use twolinks_core::{Decimal, Model, Params};
use twolinks_js::{js_error, params_from_js};
use wasm_bindgen::prelude::*;

/// Most energies on the curve.
pub const ENERGIES_MAX: usize = 200;
/// Most starts per energy.
pub const SAMPLES_MAX: usize = 10_000;
/// Most starts per batch (one job of the worker).
pub const BATCH_MAX: usize = 1_000;
/// Longest `T`, s.
pub const DURATION_MAX_SECS: f64 = 100.0;
/// The values per energy [`ChaosByEnergyRun::curve_rows`] gives.
pub const CURVE_COLUMNS: usize = 6;

/// One chaos-by-energy run: create a new one to change the parameters, energies, samples or T.
#[wasm_bindgen]
pub struct ChaosByEnergyRun {
    model: Model,
    marks: EnergyMarks,
    energies_j: Vec<f64>,
    samples: usize,
    batch: usize,
    duration_secs: f64,
    /// Each energy's `λ_T` so far, s⁻¹, in the order of its draw.
    lambdas_per_sec: Vec<Vec<f64>>,
    /// The next (pass, energy) to compute, counted pass-major.
    next_job: usize,
}

/// The Rust side of each binding, callable natively.
impl ChaosByEnergyRun {
    /// `count` energies from `from_j` (the potential's minimum if `None`) to `to_j` (the
    /// maximum plus the well's depth if `None`: past both flip energies), both included,
    /// `samples` starts each in batches of `batch`, each over `duration_secs`.
    pub fn with_params(
        params: Params,
        [from_j, to_j]: [Option<f64>; 2],
        count: f64,
        samples: f64,
        batch: f64,
        duration_secs: f64,
    ) -> Result<Self, String> {
        let count = whole_in("the number of energies", count, 2..=ENERGIES_MAX)?;
        let samples = whole_in("samples", samples, 1..=SAMPLES_MAX)?;
        let batch = whole_in("the batch", batch, 1..=BATCH_MAX)?;
        if !(duration_secs.is_finite() && duration_secs > 0.0 && duration_secs <= DURATION_MAX_SECS)
        {
            return Err(format!(
                "T must be > 0 and at most {} s (got {})",
                Decimal(DURATION_MAX_SECS),
                Decimal(duration_secs)
            ));
        }
        let model = Model::new(params).map_err(|e| e.to_string())?;
        let marks = energy_marks(&model).map_err(|e| e.to_string())?;
        let from_j = from_j.unwrap_or(marks.minimum_j);
        let to_j = to_j.unwrap_or(2.0 * marks.maximum_j - marks.minimum_j);
        for (name, value) in [("from", from_j), ("to", to_j)] {
            if !value.is_finite() {
                return Err(format!(
                    "energy {name} must be a number, J (got {})",
                    Decimal(value)
                ));
            }
        }
        if from_j < marks.minimum_j {
            return Err(format!(
                "energy from ({} J) is below the potential's minimum {} J: that surface is empty",
                Decimal(from_j),
                Decimal(marks.minimum_j)
            ));
        }
        if to_j <= from_j {
            return Err(format!(
                "energy to ({} J) must be above energy from ({} J): the range is empty",
                Decimal(to_j),
                Decimal(from_j)
            ));
        }
        let energies_j = evenly_spaced_energies_j(from_j, to_j, count);
        Ok(Self {
            model,
            marks,
            energies_j,
            samples,
            batch,
            duration_secs,
            lambdas_per_sec: vec![Vec::new(); count],
            next_job: 0,
        })
    }

    /// The jobs in all: a batch of each energy per pass.
    fn jobs(&self) -> usize {
        self.energies_j.len() * self.samples.div_ceil(self.batch)
    }

    /// Computes the next job: one batch of one energy's starts. False once all are done.
    pub fn step_job(&mut self) -> Result<bool, String> {
        if self.next_job >= self.jobs() {
            return Ok(false);
        }
        let count = self.energies_j.len();
        let (pass, k) = (self.next_job / count, self.next_job % count);
        let energy_j = self.energies_j[k];
        let first = pass * self.batch;
        let last = (first + self.batch).min(self.samples);
        let starts = energy_surface_starts(&self.model, energy_j, last, DEFAULT_SEED)
            .map_err(|e| e.to_string())?;
        let dt_secs = step_for_energy_secs(&self.model, energy_j);
        let lambdas =
            lyapunov_of_starts(&self.model, &starts[first..], self.duration_secs, dt_secs)
                .into_iter()
                .collect::<Option<Vec<f64>>>()
                .ok_or_else(|| ChaosError::NotFinite(energy_j).to_string())?;
        self.lambdas_per_sec[k].extend(lambdas);
        self.next_job += 1;
        Ok(true)
    }

    /// Each energy with a start so far, as [`CURVE_COLUMNS`] numbers: `E` (J), `M`, the
    /// chaotic count, `f`, its standard error and the mean `λ_T` (s⁻¹), against
    /// `threshold_per_sec` (the default `2·ln(T/τ)/T` if `None`).
    pub fn curve_rows(&self, threshold_per_sec: Option<f64>) -> Result<Vec<f64>, String> {
        let threshold = match threshold_per_sec {
            None => self.default_threshold_per_sec(),
            Some(value) if value.is_finite() && value >= 0.0 => value,
            Some(value) => {
                return Err(format!(
                    "the threshold must be a number ≥ 0 s⁻¹ (got {})",
                    Decimal(value)
                ));
            }
        };
        let mut rows = Vec::with_capacity(CURVE_COLUMNS * self.energies_j.len());
        for (&energy_j, lambdas) in self.energies_j.iter().zip(&self.lambdas_per_sec) {
            if lambdas.is_empty() {
                continue;
            }
            let chaos = summarise(energy_j, lambdas, threshold);
            #[allow(clippy::cast_precision_loss)] // counts of starts
            rows.extend([
                chaos.energy_j,
                chaos.samples as f64,
                chaos.chaotic as f64,
                chaos.chaotic_fraction,
                chaos.standard_error,
                chaos.mean_lyapunov_per_sec,
            ]);
        }
        Ok(rows)
    }

    /// The marks (the core's).
    pub fn marks(&self) -> EnergyMarks {
        self.marks
    }
}

#[wasm_bindgen]
impl ChaosByEnergyRun {
    /// Seed parameters for missing keys (gravity included); `fromJ`/`toJ` undefined for the
    /// default range; a bad count, range, sample count or T is refused with its field named.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
        #[wasm_bindgen(js_name = fromJ)] from_j: Option<f64>,
        #[wasm_bindgen(js_name = toJ)] to_j: Option<f64>,
        energies: f64,
        samples: f64,
        batch: f64,
        #[wasm_bindgen(js_name = durationSecs)] duration_secs: f64,
    ) -> Result<ChaosByEnergyRun, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        Self::with_params(
            params,
            [from_j, to_j],
            energies,
            samples,
            batch,
            duration_secs,
        )
        .map_err(js_error)
    }

    /// Computes up to `jobs` batches; returns how many it computed (fewer once all are done).
    pub fn step(&mut self, jobs: u32) -> Result<u32, JsError> {
        let mut done = 0;
        while done < jobs && self.step_job().map_err(js_error)? {
            done += 1;
        }
        Ok(done)
    }

    /// [`Self::curve_rows`] for JavaScript: `thresholdPerSec` undefined for the default.
    pub fn curve(
        &self,
        #[wasm_bindgen(js_name = thresholdPerSec)] threshold_per_sec: Option<f64>,
    ) -> Result<Vec<f64>, JsError> {
        self.curve_rows(threshold_per_sec).map_err(js_error)
    }

    /// The default threshold `2·ln(T/τ)/T`, s⁻¹.
    #[wasm_bindgen(getter, js_name = defaultThresholdPerSec)]
    pub fn default_threshold_per_sec(&self) -> f64 {
        default_threshold_per_sec(&self.model, self.duration_secs)
    }

    /// τ, the swing time, s.
    #[wasm_bindgen(getter, js_name = swingTimeSecs)]
    pub fn swing_time_secs(&self) -> f64 {
        time_unit_secs(&self.model)
    }

    /// `V_min`, J.
    #[wasm_bindgen(getter, js_name = minimumJ)]
    pub fn minimum_j(&self) -> f64 {
        self.marks.minimum_j
    }

    /// `V_B`: the outer link can first stand over its pivot, J.
    #[wasm_bindgen(getter, js_name = outerFlipJ)]
    pub fn outer_flip_j(&self) -> f64 {
        self.marks.outer_flip_j
    }

    /// `V_A`: the inner link can first stand over its pivot, J.
    #[wasm_bindgen(getter, js_name = innerFlipJ)]
    pub fn inner_flip_j(&self) -> f64 {
        self.marks.inner_flip_j
    }

    /// `V_max`, both links up, J.
    #[wasm_bindgen(getter, js_name = maximumJ)]
    pub fn maximum_j(&self) -> f64 {
        self.marks.maximum_j
    }

    /// The curve's energies, J.
    #[wasm_bindgen(getter, js_name = energiesJ)]
    pub fn energies_j(&self) -> Vec<f64> {
        self.energies_j.clone()
    }

    /// Starts integrated so far.
    #[wasm_bindgen(getter, js_name = startsDone)]
    pub fn starts_done(&self) -> usize {
        self.lambdas_per_sec.iter().map(Vec::len).sum()
    }

    /// Starts in all: samples × energies.
    #[wasm_bindgen(getter, js_name = startsTotal)]
    pub fn starts_total(&self) -> usize {
        self.samples * self.energies_j.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use twolinks_core::chaos_by_energy::{ChaosSettings, chaos_at_energy};

    #[test]
    fn a_finished_run_gives_the_cores_fractions_for_the_same_seed_and_samples() {
        let samples = 12;
        let duration_secs = 3.0;
        let mut run = ChaosByEnergyRun::with_params(
            Params::SEED,
            [Some(-0.30), Some(0.2)],
            4.0,
            12.0,
            5.0,
            duration_secs,
        )
        .expect("valid");
        // The first pass gives a coarse curve: one batch at every energy.
        for _ in 0..4 {
            assert_eq!(run.step_job(), Ok(true));
        }
        let coarse = run.curve_rows(None).expect("threshold");
        assert_eq!(coarse.len(), 4 * CURVE_COLUMNS);
        assert!(coarse.chunks(CURVE_COLUMNS).all(|row| row[1] == 5.0));
        while run.step_job().expect("finite") {}
        assert_eq!(run.starts_done(), 48);
        let model = Model::new(Params::SEED).expect("seed");
        for threshold in [None, Some(0.5), Some(3.0)] {
            let rows = run.curve_rows(threshold).expect("threshold");
            for (row, &energy_j) in rows.chunks(CURVE_COLUMNS).zip(&run.energies_j) {
                let settings = ChaosSettings {
                    threshold_per_sec: threshold,
                    ..ChaosSettings::new(samples, duration_secs)
                };
                let core = chaos_at_energy(&model, energy_j, &settings).expect("core");
                #[allow(clippy::cast_precision_loss)]
                let expected = [
                    core.energy_j,
                    core.samples as f64,
                    core.chaotic as f64,
                    core.chaotic_fraction,
                    core.standard_error,
                    core.mean_lyapunov_per_sec,
                ];
                assert_eq!(row, expected, "at {energy_j} J, threshold {threshold:?}");
            }
        }
        // The curve is not trivially flat: regular at the bottom, chaotic higher up.
        let rows = run.curve_rows(None).expect("threshold");
        assert_eq!(rows[3], 0.0);
        assert!(rows[3 * CURVE_COLUMNS + 3] > 0.5, "{rows:?}");
    }

    #[test]
    fn the_default_range_runs_from_the_minimum_past_both_flip_energies() {
        let run = ChaosByEnergyRun::with_params(Params::SEED, [None, None], 24.0, 8.0, 8.0, 10.0)
            .expect("valid");
        let marks = run.marks();
        assert_eq!(run.energies_j[0], marks.minimum_j);
        let top = run.energies_j[23];
        assert!(top > marks.maximum_j && top > marks.inner_flip_j);
    }

    #[test]
    fn bad_input_is_refused_by_its_field() {
        let run = |range: [Option<f64>; 2], samples: f64, duration_secs: f64| {
            ChaosByEnergyRun::with_params(Params::SEED, range, 8.0, samples, 4.0, duration_secs)
                .err()
                .unwrap_or_default()
        };
        assert!(
            run([Some(0.1), Some(0.1)], 8.0, 5.0)
                .starts_with("energy to (0.1 J) must be above energy from (0.1 J)")
        );
        assert!(run([Some(-1.0), None], 8.0, 5.0).starts_with("energy from (-1 J) is below"));
        assert!(run([None, Some(f64::NAN)], 8.0, 5.0).starts_with("energy to must be a number"));
        assert!(run([None, None], 0.0, 5.0).starts_with("samples must be a whole number"));
        assert!(run([None, None], 8.0, -1.0).starts_with("T must be > 0"));
        let ok = ChaosByEnergyRun::with_params(Params::SEED, [None, None], 4.0, 2.0, 2.0, 1.0)
            .expect("valid");
        assert_eq!(
            ok.curve_rows(Some(-1.0)).err().as_deref(),
            Some("the threshold must be a number ≥ 0 s⁻¹ (got -1)")
        );
        assert!(ok.curve_rows(Some(f64::NAN)).is_err());
    }
}
