//! `SectionRun`: the page's Poincaré section at one energy, stepped in the worker. The core's
//! [`Rk4Sections`] steps the orbits (RK4 at the page's step, each step projected back onto the
//! energy, each crossing located by re-stepping and interpolating the step that passed the
//! surface, the tangent of `λ_T` in the same dual-number lanes); this keeps every orbit's
//! crossings, adds orbits a click asks for, and paints the picture: the points on the light
//! ground of `twolinks section`'s figure, θb from down across and p_b up over
//! [`Section::plot_window`], each coloured by its orbit's `λ_T` on the Lyapunov map's viridis
//! (linear from 0 to the largest `λ_T` so far, rounded up), the energy's boundary round them.

use crate::whole_in;
use twolinks_colour::{SECTION_BOUNDARY_SRGB, SECTION_GROUND_SRGB, lyapunov_srgb8};
use twolinks_core::chaos_by_energy::step_for_energy_secs;
use twolinks_core::ensemble::lyapunov_top_per_sec;
use twolinks_core::lyapunov::time_unit_secs;
use twolinks_core::section::{Rk4Sections, Section, SectionPoint};
use twolinks_core::{Model, Params};
use twolinks_js::{js_error, params_from_js};
use wasm_bindgen::prelude::*;

/// The page's step at `energy_j`, s: chaos by energy's, 1 ms, or shorter where the energy lets
/// an angle turn fast (no angle turns more than 0.04 rad a step), so that with the projection
/// onto the energy every crossing stays within 1e-6 of the well's depth (at 2 ms the seed's
/// own energy, 0.255 J, drifted by 3.5e-3 of it in 40 crossings, 7 % on the page, measured).
pub fn section_step_secs(model: &Model, energy_j: f64) -> f64 {
    step_for_energy_secs(model, energy_j)
}
/// The most orbits a run starts with.
pub const SECTION_ORBITS_MAX: usize = 2000;
/// The most crossings kept per orbit.
pub const SECTION_CROSSINGS_MAX: usize = 10_000;
/// The most orbits a click may add to a run.
pub const SECTION_ADDED_MAX: usize = 100;
/// The largest picture, px a side.
pub const SECTION_PICTURE_MAX_PX: usize = 2048;
/// Values per crossing in [`SectionRun::advance_slice`]'s answer.
pub const CROSSING_VALUES: usize = 5;

/// One kept crossing: where, and the energy of the state the integrator was at there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeptCrossing {
    /// s from the orbit's start.
    pub t_secs: f64,
    pub point: SectionPoint,
    /// E of the located state, J.
    pub energy_j: f64,
}

/// One section run: create a new one to change the energy, the orbits or the links.
#[wasm_bindgen]
pub struct SectionRun {
    section: Section,
    /// The seeds' batch first, then one batch for each orbit a click added (its own clock).
    batches: Vec<Rk4Sections>,
    /// Each orbit's start and the crossings it has made, up to `crossings_max`.
    starts: Vec<SectionPoint>,
    kept: Vec<Vec<KeptCrossing>>,
    crossings_max: usize,
    dt_secs: f64,
}

/// The Rust side of each binding, callable natively.
impl SectionRun {
    /// `orbits` orbits from the core's seeds at `energy_j` of `params`' links, each to make
    /// `crossings` crossings, stepped by `dt_secs` (`None`: [`section_step_secs`]).
    pub fn with_params(
        params: Params,
        energy_j: f64,
        orbits: f64,
        crossings: f64,
        dt_secs: Option<f64>,
    ) -> Result<Self, String> {
        let orbits = whole_in("the section's orbits", orbits, 1..=SECTION_ORBITS_MAX)?;
        let crossings_max = whole_in(
            "the section's crossings",
            crossings,
            1..=SECTION_CROSSINGS_MAX,
        )?;
        let model = Model::new(params).map_err(|e| e.to_string())?;
        let section = Section::new(&model, energy_j).map_err(|e| e.to_string())?;
        let dt_secs = dt_secs.unwrap_or_else(|| section_step_secs(&model, energy_j));
        let starts = section.seeds(orbits).map_err(|e| e.to_string())?;
        let batch = Rk4Sections::new(&section, &starts, dt_secs).map_err(|e| e.to_string())?;
        Ok(Self {
            section,
            batches: vec![batch],
            kept: vec![Vec::new(); starts.len()],
            starts,
            crossings_max,
            dt_secs,
        })
    }

    /// The section.
    pub fn section(&self) -> &Section {
        &self.section
    }

    /// Orbit `orbit`'s crossings so far.
    pub fn kept(&self, orbit: usize) -> Option<&[KeptCrossing]> {
        self.kept.get(orbit).map(Vec::as_slice)
    }

    /// Which batch holds `orbit`, and where in it.
    fn batch_of(&self, orbit: usize) -> (usize, usize) {
        let seeds = self.batches[0].len();
        if orbit < seeds {
            (0, orbit)
        } else {
            (1 + orbit - seeds, 0)
        }
    }

    /// Whether every orbit has made its crossings.
    pub fn done(&self) -> bool {
        self.kept.iter().all(|k| k.len() >= self.crossings_max)
    }

    /// Steps every batch with an orbit still short of its crossings by `steps` steps; the new
    /// crossings, [`CROSSING_VALUES`] each: orbit, θb (rad from down), p_b (J·s), E (J), t (s).
    pub fn advance_slice(&mut self, steps: u32) -> Result<Vec<f64>, String> {
        let mut found = Vec::new();
        let seeds = self.batches[0].len();
        for (index, batch) in self.batches.iter_mut().enumerate() {
            let first = if index == 0 { 0 } else { seeds + index - 1 };
            let orbits = first..first + batch.len();
            if self.kept[orbits]
                .iter()
                .all(|k| k.len() >= self.crossings_max)
            {
                continue;
            }
            for crossing in batch.advance(steps).map_err(|e| e.to_string())? {
                let orbit = first + crossing.orbit;
                let kept = &mut self.kept[orbit];
                if kept.len() >= self.crossings_max {
                    continue;
                }
                let energy_j = self.section.model().energy(&crossing.state);
                kept.push(KeptCrossing {
                    t_secs: crossing.t_secs,
                    point: crossing.point,
                    energy_j,
                });
                #[allow(clippy::cast_precision_loss)] // orbit counts are small
                found.extend([
                    orbit as f64,
                    crossing.point.theta_b_rad,
                    crossing.point.p_b,
                    energy_j,
                    crossing.t_secs,
                ]);
            }
        }
        Ok(found)
    }

    /// Adds an orbit from `(θb, p_b)` (rad from down, J·s) on the section, stepped from now
    /// on its own clock; returns its index. Refuses a point the energy does not reach.
    pub fn add_orbit_at(&mut self, theta_b_rad: f64, p_b: f64) -> Result<usize, String> {
        if self.batches.len() > SECTION_ADDED_MAX {
            return Err(format!(
                "a section takes at most {SECTION_ADDED_MAX} added orbits: start it again for more"
            ));
        }
        let start = SectionPoint { theta_b_rad, p_b };
        let batch =
            Rk4Sections::new(&self.section, &[start], self.dt_secs).map_err(|e| e.to_string())?;
        self.batches.push(batch);
        self.starts.push(start);
        self.kept.push(Vec::new());
        Ok(self.starts.len() - 1)
    }

    /// The full state at a point of the section (θa = down, ωa > 0), rad from +x and rad/s.
    pub fn state_at_point(&self, theta_b_rad: f64, p_b: f64) -> Result<[f64; 4], String> {
        self.section
            .state_at(SectionPoint { theta_b_rad, p_b })
            .map_err(|e| e.to_string())
    }

    /// Each orbit's `λ_T` so far, s⁻¹ (NaN before its first step).
    pub fn lyapunov_per_sec_all(&self) -> Vec<f64> {
        (0..self.starts.len())
            .map(|orbit| {
                let (batch, index) = self.batch_of(orbit);
                self.batches[batch]
                    .lyapunov_per_sec(index)
                    .unwrap_or(f64::NAN)
            })
            .collect()
    }

    /// The picture into `rgba` (`side`² RGBA, top row first): the boundary, then the points,
    /// the most chaotic orbits first so the regular curves lie on top of the sea.
    pub fn paint(&self, rgba: &mut [u8], side: usize) -> Result<(), String> {
        let side = whole_in(
            "the section's picture side",
            f64_of(side),
            16..=SECTION_PICTURE_MAX_PX,
        )?;
        if rgba.len() != 4 * side * side {
            return Err(format!(
                "the section's picture must hold {} bytes (got {})",
                4 * side * side,
                rgba.len()
            ));
        }
        for pixel in rgba.chunks_exact_mut(4) {
            pixel[..3].copy_from_slice(&SECTION_GROUND_SRGB);
            pixel[3] = 255;
        }
        let ([t0, t1], [p0, p1]) = self.section.plot_window();
        let scale = f64_of(side);
        let at = |theta_b_rad: f64, p_b: f64| {
            (
                (theta_b_rad - t0) / (t1 - t0) * scale,
                (p1 - p_b) / (p1 - p0) * scale,
            )
        };
        // Dots a few pixels wide at any side, as the CLI's 800-px figure draws them.
        let (boundary_radius, point_radius) = (scale / 1000.0, scale / 620.0);
        let mut dot = |(x, y): (f64, f64), radius: f64, colour: [u8; 3]| {
            let radius = radius.max(0.7);
            let reach = radius.ceil();
            let mut dy = -reach;
            while dy <= reach {
                let mut dx = -reach;
                while dx <= reach {
                    let (px, py) = ((x + dx).floor(), (y + dy).floor());
                    let (ddx, ddy) = (px + 0.5 - x, py + 0.5 - y);
                    if ddx * ddx + ddy * ddy <= radius * radius
                        && (0.0..scale).contains(&px)
                        && (0.0..scale).contains(&py)
                    {
                        // Within the picture (checked just above).
                        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                        let index = 4 * (py as usize * side + px as usize);
                        rgba[index..index + 3].copy_from_slice(&colour);
                    }
                    dx += 1.0;
                }
                dy += 1.0;
            }
        };
        let samples = 8 * side;
        for k in 0..=samples {
            let theta_b_rad = t0 + (t1 - t0) * f64_of(k) / f64_of(samples);
            let limit = self.section.p_b_limit(theta_b_rad);
            if limit > 0.0 {
                dot(
                    at(theta_b_rad, limit),
                    boundary_radius,
                    SECTION_BOUNDARY_SRGB,
                );
                dot(
                    at(theta_b_rad, -limit),
                    boundary_radius,
                    SECTION_BOUNDARY_SRGB,
                );
            }
        }
        let top_per_sec = self.lyapunov_top_per_sec();
        let lambdas = self.lyapunov_per_sec_all();
        let mut order: Vec<usize> = (0..self.starts.len()).collect();
        order.sort_by(|&a, &b| lambdas[b].total_cmp(&lambdas[a]));
        for orbit in order {
            let colour = lyapunov_srgb8(Some(lambdas[orbit]), top_per_sec);
            for crossing in &self.kept[orbit] {
                dot(
                    at(crossing.point.theta_b_rad, crossing.point.p_b),
                    point_radius,
                    colour,
                );
            }
        }
        Ok(())
    }

    /// The top of the colouring, s⁻¹: the largest `λ_T` so far rounded up to 1, 2, 2.5 or 5
    /// times a power of ten (as `twolinks section` tops its bar at the run's largest), so the
    /// sea and the islands of any energy spread over viridis and the bar changes seldom;
    /// before any `λ_T`, the Lyapunov map's 0.75 per τ.
    pub fn lyapunov_top_per_sec(&self) -> f64 {
        let largest = self
            .lyapunov_per_sec_all()
            .into_iter()
            .filter(|l| l.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        if largest <= 0.0 || !largest.is_finite() {
            return lyapunov_top_per_sec(self.section.model());
        }
        let power = 10_f64.powf(largest.log10().floor());
        let step = [1.0, 2.0, 2.5, 5.0, 10.0]
            .into_iter()
            .find(|&m| m * power >= largest)
            .unwrap_or(10.0);
        step * power
    }
}

#[allow(clippy::cast_precision_loss)] // picture sizes and counts, exact
fn f64_of(value: usize) -> f64 {
    value as f64
}

#[wasm_bindgen]
impl SectionRun {
    /// Seed parameters for missing keys, stepped at [`section_step_secs`]; an energy at or
    /// below the section's least, orbits (1..=2000) or crossings (1..=10⁴) not whole or out of
    /// range, or damping is refused with the rule named.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<ParamsObject>")] params: &JsValue,
        #[wasm_bindgen(js_name = energyJ)] energy_j: f64,
        orbits: f64,
        crossings: f64,
    ) -> Result<SectionRun, JsError> {
        let params = params_from_js(params, Params::SEED)?;
        Self::with_params(params, energy_j, orbits, crossings, None).map_err(js_error)
    }

    /// Steps every orbit still short of its crossings `steps` times; the new crossings, five
    /// numbers each: orbit, θb (rad from down), p_b (J·s), E (J), t (s).
    pub fn advance(&mut self, steps: u32) -> Result<Vec<f64>, JsError> {
        self.advance_slice(steps).map_err(js_error)
    }

    /// Adds an orbit from `(thetaBRad, pB)` on the section; its index. Refuses a point the
    /// energy does not reach, naming the largest |p_b| there.
    #[wasm_bindgen(js_name = addOrbit)]
    pub fn add_orbit(
        &mut self,
        #[wasm_bindgen(js_name = thetaBRad)] theta_b_rad: f64,
        #[wasm_bindgen(js_name = pB)] p_b: f64,
    ) -> Result<usize, JsError> {
        self.add_orbit_at(theta_b_rad, p_b).map_err(js_error)
    }

    /// `[θa, θb, ωa, ωb]` at a point of the section: rad from +x, rad/s.
    #[wasm_bindgen(js_name = stateAt)]
    pub fn state_at(
        &self,
        #[wasm_bindgen(js_name = thetaBRad)] theta_b_rad: f64,
        #[wasm_bindgen(js_name = pB)] p_b: f64,
    ) -> Result<Vec<f64>, JsError> {
        self.state_at_point(theta_b_rad, p_b)
            .map(|state| state.to_vec())
            .map_err(js_error)
    }

    /// Each orbit's λ_T so far, s⁻¹ (NaN before its first step).
    #[wasm_bindgen(js_name = lyapunovExponents)]
    pub fn lyapunov_exponents(&self) -> Vec<f64> {
        self.lyapunov_per_sec_all()
    }

    /// The picture, `side`² RGBA8 sRGB, top row first (the largest p_b).
    pub fn picture(&self, rgba: &mut [u8], side: usize) -> Result<(), JsError> {
        self.paint(rgba, side).map_err(js_error)
    }

    /// The plot's window: `[θb min, θb max, p_b min, p_b max]`, rad from down and J·s.
    #[wasm_bindgen(getter)]
    pub fn window(&self) -> Vec<f64> {
        let ([t0, t1], [p0, p1]) = self.section.plot_window();
        vec![t0, t1, p0, p1]
    }

    /// The largest |p_b| on the section at `thetaBRad` (rad from down), J·s.
    #[wasm_bindgen(js_name = pBLimit)]
    pub fn p_b_limit(&self, #[wasm_bindgen(js_name = thetaBRad)] theta_b_rad: f64) -> f64 {
        self.section.p_b_limit(theta_b_rad)
    }

    /// E, J.
    #[wasm_bindgen(getter, js_name = energyJ)]
    pub fn energy_j(&self) -> f64 {
        self.section.energy_j()
    }

    /// The section's least energy for these links, J.
    #[wasm_bindgen(getter, js_name = leastEnergyJ)]
    pub fn least_energy_j(&self) -> f64 {
        Section::least_energy_j(self.section.model())
    }

    /// The error scale of the energy, J: `max(|E|, G·(|q_a| + |q_b|))`.
    #[wasm_bindgen(getter, js_name = energyScaleJ)]
    pub fn energy_scale_j(&self) -> f64 {
        self.section.energy_scale_j()
    }

    /// λ_T at the top of the colouring (yellow) now, s⁻¹ (it rises with the largest λ_T).
    #[wasm_bindgen(getter, js_name = lyapunovTopPerSec)]
    pub fn top_per_sec(&self) -> f64 {
        self.lyapunov_top_per_sec()
    }

    /// The pendulum's time unit τ, s.
    #[wasm_bindgen(getter, js_name = tauSecs)]
    pub fn tau_secs(&self) -> f64 {
        time_unit_secs(self.section.model())
    }

    /// Each orbit's start, `[θb, p_b]` after another (rad from down, J·s): the seeds, then the
    /// points added.
    #[wasm_bindgen(getter)]
    pub fn starts(&self) -> Vec<f64> {
        self.starts
            .iter()
            .flat_map(|start| [start.theta_b_rad, start.p_b])
            .collect()
    }

    /// Orbits in all, seeds and added.
    #[wasm_bindgen(getter)]
    pub fn orbits(&self) -> usize {
        self.starts.len()
    }

    /// Crossings each orbit makes.
    #[wasm_bindgen(getter, js_name = crossingsMax)]
    pub fn crossings_max(&self) -> usize {
        self.crossings_max
    }

    /// Whether every orbit has made its crossings.
    #[wasm_bindgen(getter, js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.done()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps `run` until every orbit has made its crossings; every crossing found.
    fn run_out(run: &mut SectionRun) -> Vec<f64> {
        let mut found = Vec::new();
        while !run.done() {
            found.extend(run.advance_slice(500).expect("the slice runs"));
        }
        found
    }

    #[test]
    fn every_point_is_at_the_energy_and_each_orbit_stops_at_its_crossings() {
        // Near the bottom, the sea's energy, past the flip energies, the seed's own (0.255 J),
        // and links whipping round.
        for energy_j in [-0.3, -0.25, 0.0, 0.255_29, 1.0] {
            let mut run =
                SectionRun::with_params(Params::SEED, energy_j, 8.0, 40.0, None).expect("valid");
            let found = run_out(&mut run);
            assert_eq!(found.len(), 8 * 40 * CROSSING_VALUES);
            let scale = run.section().energy_scale_j();
            for crossing in found.chunks_exact(CROSSING_VALUES) {
                let error = (crossing[3] - energy_j).abs() / scale;
                assert!(error < 1e-6, "{energy_j} J: {crossing:?} is {error:e} off");
            }
            for orbit in 0..8 {
                assert_eq!(run.kept(orbit).map(<[_]>::len), Some(40));
            }
            assert!(run.lyapunov_per_sec_all().iter().all(|l| l.is_finite()));
        }
    }

    #[test]
    fn a_point_started_again_from_its_coordinates_returns_at_the_orbits_next_point() {
        for energy_j in [-0.3, -0.2] {
            let mut run =
                SectionRun::with_params(Params::SEED, energy_j, 4.0, 12.0, None).expect("valid");
            run_out(&mut run);
            for orbit in 0..4 {
                let kept = run.kept(orbit).expect("orbit").to_vec();
                for k in [0, 5, 10] {
                    let (here, next) = (kept[k], kept[k + 1]);
                    let added = run
                        .add_orbit_at(here.point.theta_b_rad, here.point.p_b)
                        .expect("on the section");
                    while run.kept(added).is_some_and(<[_]>::is_empty) {
                        run.advance_slice(50).expect("the slice runs");
                    }
                    let again = run.kept(added).expect("added")[0];
                    let label = format!("{energy_j} J, orbit {orbit}, crossing {k}");
                    assert!(
                        (again.t_secs - (next.t_secs - here.t_secs)).abs() < 1e-5,
                        "{label}: {again:?} against {next:?}"
                    );
                    assert!(
                        (again.point.theta_b_rad - next.point.theta_b_rad).abs() < 1e-4,
                        "{label}: {again:?} against {next:?}"
                    );
                    assert!(
                        (again.point.p_b - next.point.p_b).abs() < 1e-6,
                        "{label}: {again:?} against {next:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn an_added_orbit_starts_on_the_section_at_the_energy() {
        let mut run = SectionRun::with_params(Params::SEED, -0.25, 2.0, 5.0, None).expect("valid");
        let state = run.state_at_point(0.3, 0.001).expect("allowed");
        assert!((run.section().model().energy(&state) + 0.25).abs() < 1e-12);
        assert!(state[2] > 0.0);
        assert!((state[0] - run.section().down_rad()).abs() < 1e-15);
        assert_eq!(run.add_orbit_at(0.3, 0.001), Ok(2));
        assert_eq!(run.lyapunov_per_sec_all().len(), 3);
        let far = run.add_orbit_at(0.3, 10.0).expect_err("beyond the energy");
        assert!(far.contains("is not on the section at -0.25 J"), "{far}");
    }

    #[test]
    fn the_picture_has_the_ground_the_boundary_and_the_points() {
        let mut run = SectionRun::with_params(Params::SEED, -0.25, 6.0, 30.0, None).expect("valid");
        let side = 200;
        let mut rgba = vec![0; 4 * side * side];
        run.paint(&mut rgba, side).expect("fits");
        let count = |rgba: &[u8], colour: [u8; 3]| {
            rgba.chunks_exact(4).filter(|p| p[..3] == colour).count()
        };
        let boundary = count(&rgba, SECTION_BOUNDARY_SRGB);
        assert!(boundary > side, "{boundary}");
        assert_eq!(count(&rgba, SECTION_GROUND_SRGB) + boundary, side * side);
        run_out(&mut run);
        run.paint(&mut rgba, side).expect("fits");
        let points =
            side * side - count(&rgba, SECTION_GROUND_SRGB) - count(&rgba, SECTION_BOUNDARY_SRGB);
        assert!(points > 100, "{points}");
        assert!(run.paint(&mut rgba, 100).is_err());
    }

    #[test]
    fn bad_input_is_named() {
        let message = |result: Result<SectionRun, String>| result.err().unwrap_or_default();
        let low = message(SectionRun::with_params(Params::SEED, -1.0, 4.0, 4.0, None));
        assert!(low.starts_with("energy must be above -0.3675"), "{low}");
        let nan = message(SectionRun::with_params(
            Params::SEED,
            f64::NAN,
            4.0,
            4.0,
            None,
        ));
        assert!(nan.starts_with("energy must be a finite number"), "{nan}");
        let orbits = message(SectionRun::with_params(Params::SEED, 0.0, 0.0, 4.0, None));
        assert_eq!(
            orbits,
            "the section's orbits must be a whole number from 1 to 2000 (got 0)"
        );
        let crossings = message(SectionRun::with_params(Params::SEED, 0.0, 4.0, 2.5, None));
        assert!(crossings.starts_with("the section's crossings must be a whole number"));
    }
}
