//! `twolinks icon`: the seed notebook's icon figure, rendered natively and offscreen by
//! `twolinks-render` (a GPU, or Mesa's lavapipe without one) and written as a PNG.
//!
//! The run is the seed's own: `solve_ivp` RK45 at `rtol = 1e-9` (scipy's default
//! `atol = 1e-6`) with no `t_eval`, so the markers sit at the solver's steps, as in the seed's
//! scatter plots. Our dopri5 is a port of scipy's driver and takes the same steps.

use crate::CliError;
use crate::simulate_args::Flags;
use std::path::PathBuf;
use twolinks_core::integrate::{Adaptive, Dopri5, Tolerances};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, State};
use twolinks_render::gpu::Viewport;
use twolinks_render::icon::{IconSample, icon_capsules, icon_view};
use twolinks_render::offscreen::Offscreen;

const FLAGS: [&str; 5] = ["--params", "--state", "--duration", "--size", "--out"];
/// The seed's figure: 6.4 in at 160 dpi.
const DEFAULT_SIZE_PX: u32 = 1024;
const MIN_SIZE_PX: u32 = 16;
const MAX_SIZE_PX: u32 = 8192;
/// Longest run drawn, s: markers beyond a minute pile up into a solid disk.
const MAX_DURATION_SECS: f64 = 60.0;
/// The seed's `solve_ivp(ode, [0, 1.75], q0 + u0, rtol=1e-9)`, atol at scipy's default.
const SEED_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-9,
    atol: 1e-6,
};
/// The starfield is sized for a 512 CSS px canvas: bigger pictures scale it up.
const STARFIELD_CSS_SIDE_PX: f64 = 512.0;

/// A fully checked `icon` invocation.
pub struct IconRun {
    params: Params,
    state: State,
    duration_secs: f64,
    side_px: u32,
    out: PathBuf,
}

/// Checks every flag; nothing runs until all are good.
pub fn parse(args: &[String]) -> Result<IconRun, CliError> {
    let flags = Flags::parse(args, &FLAGS)?;
    let params = flags.params()?;
    let state = flags.state()?;
    let duration_secs = flags.positive_or("--duration", SEED_DURATION_SECS)?;
    if duration_secs > MAX_DURATION_SECS {
        return Err(CliError::new(
            "--duration",
            format!("must be at most {MAX_DURATION_SECS} s (got {duration_secs})"),
        ));
    }
    let side_px = match flags.get("--size") {
        None => DEFAULT_SIZE_PX,
        Some(text) => text
            .trim()
            .parse::<u32>()
            .ok()
            .filter(|px| (MIN_SIZE_PX..=MAX_SIZE_PX).contains(px))
            .ok_or_else(|| {
                CliError::new(
                    "--size",
                    format!("must be a whole number of pixels from {MIN_SIZE_PX} to {MAX_SIZE_PX} (got {text})"),
                )
            })?,
    };
    let out = flags
        .get("--out")
        .map(PathBuf::from)
        .ok_or_else(|| CliError::new("--out", "missing: where to write the PNG"))?;
    Ok(IconRun {
        params,
        state,
        duration_secs,
        side_px,
        out,
    })
}

impl IconRun {
    /// Integrates, renders and writes the PNG; returns a one-line summary.
    pub fn execute(&self) -> Result<String, CliError> {
        let model = Model::new(self.params).map_err(|e| CliError::new("--params", e))?;
        let samples = seed_steps(&model, self.state, self.duration_secs)?;
        let side = self.side_px;
        let capsules = icon_capsules(&samples, side);
        let mut offscreen = pollster::block_on(Offscreen::new()).map_err(|e| {
            CliError::new(
                "icon",
                format!("{e} (install Mesa's lavapipe: scripts/setup.sh)"),
            )
        })?;
        let viewport = Viewport {
            width_px: side,
            height_px: side,
            device_pixel_ratio: f64::from(side) / STARFIELD_CSS_SIDE_PX,
        };
        let pixels = offscreen
            .render_layers(viewport, &icon_view(side), &capsules, None)
            .map_err(|e| CliError::new("icon", e))?;
        write_png(&self.out, side, &pixels)?;
        Ok(format!(
            "wrote {} ({side}×{side} px, {} samples over {} s)",
            self.out.display(),
            samples.len(),
            self.duration_secs
        ))
    }
}

/// The link ends at every accepted step of the seed's RK45 run (initial state included).
fn seed_steps(
    model: &Model,
    state: State,
    duration_secs: f64,
) -> Result<Vec<IconSample>, CliError> {
    let sample = |t_secs: f64, x: &State| {
        let (a_end_m, b_end_m) = model.ends(x);
        IconSample {
            t_secs,
            a_end_m,
            b_end_m,
        }
    };
    let mut solver = Adaptive::<Dopri5, _>::new(model, 0.0, state, duration_secs, SEED_TOLERANCES);
    let mut samples = vec![sample(0.0, &state)];
    while !solver.finished() {
        solver.step().map_err(|e| CliError::new("--state", e))?;
        samples.push(sample(solver.t(), solver.y()));
    }
    Ok(samples)
}

fn write_png(path: &std::path::Path, side_px: u32, rgba: &[u8]) -> Result<(), CliError> {
    let subject = format!("--out {}", path.display());
    let file = std::fs::File::create(path).map_err(|e| CliError::new(&subject, e))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), side_px, side_px);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    let mut writer = encoder
        .write_header()
        .map_err(|e| CliError::new(&subject, e))?;
    writer
        .write_image_data(rgba)
        .map_err(|e| CliError::new(&subject, e))?;
    writer.finish().map_err(|e| CliError::new(&subject, e))
}
