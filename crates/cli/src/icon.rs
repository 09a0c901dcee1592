//! `twolinks icon`: the seed notebook's icon figure, rendered natively and offscreen by
//! `twolinks-render` (a GPU, or Mesa's lavapipe without one) and written as a PNG.
//!
//! The run is the seed's own ([`seed_run`]): `solve_ivp` RK45 at `rtol = 1e-9` with no
//! `t_eval`, so the markers sit at the solver's steps. The page's icon view draws the same.

use crate::CliError;
use crate::args::{ScenarioArgs, seconds_up_to, whole_number_in};
use clap::Args;
use clap::builder::{OsStringValueParser, TypedValueParser};
use std::path::PathBuf;
use twolinks_core::scenario::seed_run;
use twolinks_core::{Model, Params, SEED_DURATION_SECS, State};
use twolinks_render::icon::{ICON_MAX_DURATION_SECS, icon_capsules, icon_view, icon_viewport};
use twolinks_render::offscreen::Offscreen;

/// The seed's figure: 6.4 in at 160 dpi.
const DEFAULT_SIZE_PX: u32 = 1024;
const MIN_SIZE_PX: u32 = 16;
const MAX_SIZE_PX: u32 = 8192;

/// `twolinks icon`'s flags, each value parsed; [`IconArgs::check`] checks them together.
#[derive(Args)]
pub struct IconArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Seconds simulated, 0 < T ≤ 60 [default: 1.75, the seed's]
    #[arg(
        long = "duration",
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = seconds_up_to(ICON_MAX_DURATION_SECS)
    )]
    duration_secs: Option<f64>,
    /// Side of the square image, 16 to 8192 pixels [default: 1024, the seed's 6.4 in at 160 dpi]
    #[arg(
        long = "size",
        value_name = "PX",
        allow_hyphen_values = true,
        value_parser = whole_number_in("whole number of pixels", MIN_SIZE_PX, MAX_SIZE_PX)
    )]
    size_px: Option<u32>,
    /// Where to write the PNG (required)
    #[arg(
        long,
        value_name = "FILE.png",
        allow_hyphen_values = true,
        value_parser = OsStringValueParser::new().map(PathBuf::from)
    )]
    out: Option<PathBuf>,
}

/// A fully checked `icon` invocation.
pub struct IconRun {
    params: Params,
    state: State,
    duration_secs: f64,
    side_px: u32,
    out: PathBuf,
}

impl IconArgs {
    /// Checks every flag; nothing runs until all are good.
    pub fn check(&self) -> Result<IconRun, CliError> {
        let params = self.scenario.params()?;
        let state = self.scenario.state();
        let duration_secs = self.duration_secs.unwrap_or(SEED_DURATION_SECS);
        let side_px = self.size_px.unwrap_or(DEFAULT_SIZE_PX);
        let out = self
            .out
            .clone()
            .ok_or_else(|| CliError::new("--out", "missing: where to write the PNG"))?;
        Ok(IconRun {
            params,
            state,
            duration_secs,
            side_px,
            out,
        })
    }
}

impl IconRun {
    /// Integrates, renders and writes the PNG; returns a one-line summary.
    pub fn execute(&self) -> Result<String, CliError> {
        let model = Model::new(self.params).map_err(|e| CliError::new("--params", e))?;
        let samples = seed_run(&model, self.state, self.duration_secs)
            .map_err(|e| CliError::new("--state", e))?;
        let side = self.side_px;
        let capsules = icon_capsules(&samples, side, side);
        let mut offscreen = pollster::block_on(Offscreen::new()).map_err(|e| {
            CliError::new(
                "icon",
                format!("{e} (install Mesa's lavapipe: scripts/setup.sh)"),
            )
        })?;
        let pixels = offscreen
            .render_layers(icon_viewport(side), &icon_view(side, side), &capsules, None)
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
