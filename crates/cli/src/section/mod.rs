//! `twolinks section`: a Poincaré section of the pendulum at one energy (the core's
//! `section` module holds the definitions): seeds spread over the region the energy allows,
//! each orbit run by DOP853 through its next K passes of "link A straight down, swinging
//! forward", every pass located on the step's dense output, each orbit's λ_T beside it. The
//! orbits run in parallel; [`figure`] draws the PNG or SVG.

mod figure;

use crate::CliError;
use crate::args::{number, numbers, seconds_up_to, whole_number_in};
use crate::map::Output;
use crate::map::plotting::FigureFormat;
use clap::Args;
use clap::builder::{OsStringValueParser, TypedValueParser};
use rayon::prelude::*;
use std::io::Write;
use std::path::PathBuf;
use twolinks_core::Model;
use twolinks_core::section::{Orbit, SECTION_TOLERANCES, Section, SectionError};

const DEFAULT_ORBITS: usize = 40;
const MAX_ORBITS: usize = 10_000;
const DEFAULT_CROSSINGS: usize = 300;
const MAX_CROSSINGS: usize = 100_000;
/// Each orbit's cap, s: a few hundred swings of the seed's links take a few hundred seconds.
const DEFAULT_MAX_DURATION_SECS: f64 = 3600.0;
const MAX_MAX_DURATION_SECS: f64 = 1e5;

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// The figure.
    Png,
    /// The figure as vector graphics.
    Svg,
    /// One row per crossing.
    Csv,
}

/// `twolinks section`'s flags, each value parsed; [`SectionArgs::run`] checks them together.
#[derive(Args)]
pub struct SectionArgs {
    /// The energy of every orbit, J (required; above the section's least, −G·(q_a + |q_b|))
    #[arg(long = "energy", value_name = "E", allow_hyphen_values = true, value_parser = number)]
    energy_j: Option<f64>,
    /// Orbits, 1 to 10000, seeded over the region of (θb, p_b) the energy allows [default: 40]
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = whole_number_in("whole number", 1, MAX_ORBITS))]
    orbits: Option<usize>,
    /// Passes through the section recorded per orbit, 1 to 100000 [default: 300]
    #[arg(long, value_name = "K", allow_hyphen_values = true, value_parser = whole_number_in("whole number", 1, MAX_CROSSINGS))]
    crossings: Option<usize>,
    /// The model's parameters as a JSON object [default: the seed's]
    #[arg(long, value_name = "FILE.json", allow_hyphen_values = true)]
    params: Option<PathBuf>,
    /// Gravity, m/s² [default: the parameters' g_x, g_y]
    #[arg(long, value_name = "GX,GY", allow_hyphen_values = true, value_parser = gravity)]
    gravity: Option<[f64; 2]>,
    /// Seconds an orbit may run before it stops short of K crossings, at most 1e5 [default: 3600]
    #[arg(long = "max-duration", value_name = "S", allow_hyphen_values = true, value_parser = seconds_up_to(MAX_MAX_DURATION_SECS))]
    max_duration_secs: Option<f64>,
    /// Output [default: png]: png (the section, points coloured by their orbit's λ_T), svg (the
    /// same figure as vector graphics, its labels as text) or csv
    /// (orbit,crossing,t_secs,theta_b_rad,p_b,energy_j,lyapunov_per_s)
    #[arg(long, value_name = "png|svg|csv")]
    format: Option<Format>,
    /// Where to write it (required)
    #[arg(long, value_name = "FILE", allow_hyphen_values = true, value_parser = OsStringValueParser::new().map(PathBuf::from))]
    out: Option<PathBuf>,
}

/// `--gravity GX,GY`, m/s².
fn gravity(text: &str) -> Result<[f64; 2], String> {
    numbers::<2>(text, "GX,GY", number)
}

/// The CSV's columns.
pub const COLUMNS: &str = "orbit,crossing,t_secs,theta_b_rad,p_b,energy_j,lyapunov_per_s";

/// What a section run made, for the figure's words.
pub struct SectionRun {
    /// The section computed.
    pub section: Section,
    /// Its orbits, in seed order.
    pub orbits: Vec<Orbit>,
    /// The parameters' name: `the seed's links`, or the parameter file's stem.
    pub params_name: String,
    /// K asked for.
    pub crossings: usize,
}

impl SectionArgs {
    /// Checks every flag, computes the orbits and writes them; returns a summary line.
    pub fn run(&self) -> Result<String, CliError> {
        let energy_j = self
            .energy_j
            .ok_or_else(|| CliError::new("--energy", "required (the orbits' energy, J)"))?;
        let out = self
            .out
            .clone()
            .ok_or_else(|| CliError::new("--out", "required (the file to write)"))?;
        let mut params = crate::args::read_params_or_seed(self.params.as_deref())?;
        if let Some([g_x, g_y]) = self.gravity {
            params.g_x = g_x;
            params.g_y = g_y;
        }
        let model = Model::new(params).map_err(|error| CliError::new("--params", error))?;
        let section = Section::new(&model, energy_j).map_err(|error| match error {
            SectionError::EnergyTooLow { least_j, .. } => CliError::new(
                "--energy",
                format!(
                    // To a nanojoule: −0.3675, not its sum's rounding −0.3675000000000001.
                    "must be above {} J, the least energy at which link A passes through down (got {energy_j} J)",
                    (least_j * 1e9).round() / 1e9
                ),
            ),
            other => CliError::new("--energy", other),
        })?;
        let orbits = self.orbits.unwrap_or(DEFAULT_ORBITS);
        let crossings = self.crossings.unwrap_or(DEFAULT_CROSSINGS);
        let max_duration_secs = self.max_duration_secs.unwrap_or(DEFAULT_MAX_DURATION_SECS);
        let format = self.format.unwrap_or(Format::Png);
        let seeds = section
            .seeds(orbits)
            .map_err(|error| CliError::new("--orbits", error))?;
        let computed: Vec<Orbit> = seeds
            .par_iter()
            .enumerate()
            .map(|(index, &seed)| {
                section
                    .orbit(seed, crossings, max_duration_secs, SECTION_TOLERANCES)
                    .map_err(|error| error.for_orbit(index))
            })
            .collect::<Result<_, _>>()
            .map_err(|error| CliError::new("section", error))?;
        let params_name = self.params.as_deref().map_or_else(
            || "the seed's links".to_owned(),
            |path| {
                path.file_stem().map_or_else(
                    || path.display().to_string(),
                    |stem| stem.to_string_lossy().into_owned(),
                )
            },
        );
        let run = SectionRun {
            section,
            orbits: computed,
            params_name,
            crossings,
        };
        match format {
            Format::Csv => write_csv(&run, Output::create(&out)?)?,
            Format::Png => figure::write(&run, FigureFormat::Png, Output::create(&out)?)?,
            Format::Svg => figure::write(&run, FigureFormat::Svg, Output::create(&out)?)?,
        }
        Ok(run.summary())
    }
}

impl SectionRun {
    /// One line: what ran, the λ_T range and the worst energy error.
    fn summary(&self) -> String {
        let points: usize = self.orbits.iter().map(|o| o.crossings.len()).sum();
        let short = self
            .orbits
            .iter()
            .filter(|o| o.crossings.len() < self.crossings)
            .count();
        let (lowest, highest) = self.lyapunov_range_per_sec();
        let worst = self
            .orbits
            .iter()
            .flat_map(|o| &o.crossings)
            .map(|c| self.section.energy_error(&c.state))
            .fold(0.0, f64::max);
        let short = if short > 0 {
            format!(" ({short} stopped at --max-duration)")
        } else {
            String::new()
        };
        format!(
            "{} orbits, {points} crossings at E = {} J{short}; λ_T from {lowest:.3} to {highest:.3} s⁻¹; energy off by at most {worst:.1e} of max(|E|, the well's depth)",
            self.orbits.len(),
            self.section.energy_j()
        )
    }

    /// The least and greatest λ_T of the orbits, s⁻¹.
    pub fn lyapunov_range_per_sec(&self) -> (f64, f64) {
        self.orbits
            .iter()
            .map(|o| o.lyapunov_per_sec)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), l| {
                (lo.min(l), hi.max(l))
            })
    }
}

/// The CSV: [`COLUMNS`], one row per crossing, orbits in seed order; floats as the shortest
/// decimal that parses back to the same `f64`.
fn write_csv(run: &SectionRun, mut out: Output) -> Result<(), CliError> {
    let mut text = String::with_capacity(1 << 16);
    text.push_str(COLUMNS);
    text.push('\n');
    let model = run.section.model();
    for (index, orbit) in run.orbits.iter().enumerate() {
        for (k, crossing) in orbit.crossings.iter().enumerate() {
            use std::fmt::Write as _;
            let _ = writeln!(
                text,
                "{index},{},{},{},{},{},{}",
                k + 1,
                crossing.t_secs,
                crossing.point.theta_b_rad,
                crossing.point.p_b,
                model.energy(&crossing.state),
                orbit.lyapunov_per_sec
            );
        }
        if text.len() > 1 << 20 {
            out.write(text.as_bytes())?;
            text.clear();
        }
    }
    out.write(text.as_bytes())?;
    out.flush().map_err(|e| CliError::new(out.subject(), e))?;
    out.finish()
}
