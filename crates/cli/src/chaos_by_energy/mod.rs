//! `twolinks chaos-by-energy`: the chaotic fraction of the energy surface at each energy of a
//! grid (the core's `chaos_by_energy` holds the definitions), energies spread over every core,
//! written as CSV or as a figure, PNG or SVG ([`plot`]).

mod plot;

use crate::CliError;
use crate::args::{positive, read_params_or_seed, seconds_up_to, whole_number_in};
use crate::map::Output;
use crate::map::plotting::FigureFormat;
use clap::Args;
use clap::builder::{OsStringValueParser, TypedValueParser};
use indicatif::ProgressBar;
use rayon::prelude::*;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::PathBuf;
use twolinks_core::chaos_by_energy::{
    ChaosSettings, DEFAULT_SEED, EnergyChaos, EnergyMarks, chaos_at_energy, energy_marks,
    evenly_spaced_energies_j,
};
use twolinks_core::{Model, Params};

/// Longest `--duration`, s: a thousand starts at 1e4 s are about an hour of one core.
const MAX_DURATION_SECS: f64 = 1e4;
/// Most starts per energy.
const MAX_SAMPLES: usize = 1_000_000;
/// Most energies in the grid.
const MAX_ENERGIES: usize = 10_000;

/// `--energies A:B:N`: N energies from A to B J, both included.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyGrid {
    /// A, J.
    pub first_j: f64,
    /// B, J.
    pub last_j: f64,
    /// N ≥ 2.
    pub count: usize,
}

impl EnergyGrid {
    /// The N energies, J: `A + k·(B − A)/(N − 1)`, the last exactly B.
    pub fn energies_j(&self) -> Vec<f64> {
        evenly_spaced_energies_j(self.first_j, self.last_j, self.count)
    }
}

/// Parses `A:B:N`.
fn energy_grid(text: &str) -> Result<EnergyGrid, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b, n] = parts.as_slice() else {
        return Err(format!(
            "expected A:B:N (from A to B J in N energies, e.g. -0.37:1.5:40; got {text})"
        ));
    };
    let first_j = crate::args::number(a)?;
    let last_j = crate::args::number(b)?;
    let count = whole_number_in("whole number of energies", 2, MAX_ENERGIES)(n)
        .map_err(|reason| format!("N {reason}"))?;
    if first_j >= last_j {
        return Err(format!(
            "A must be below B (got A = {first_j} J, B = {last_j} J)"
        ));
    }
    Ok(EnergyGrid {
        first_j,
        last_j,
        count,
    })
}

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Format {
    Png,
    Svg,
    Csv,
}

/// `twolinks chaos-by-energy`'s flags, each value parsed; [`ChaosByEnergyArgs::run`] checks
/// them together.
#[derive(Args)]
pub struct ChaosByEnergyArgs {
    /// Energies from A to B J in N steps, both included (A < B, N ≥ 2, A at least the
    /// potential's minimum); required
    #[arg(long, value_name = "A:B:N", allow_hyphen_values = true, value_parser = energy_grid)]
    energies: Option<EnergyGrid>,
    /// Starts drawn on each energy surface (microcanonical measure), 1 to 1000000; required
    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = whole_number_in("whole number", 1, MAX_SAMPLES)
    )]
    samples: Option<usize>,
    /// Seconds each start is integrated for its λ_T, 0 < T ≤ 1e4; required
    #[arg(
        long = "duration",
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = seconds_up_to(MAX_DURATION_SECS)
    )]
    duration_secs: Option<f64>,
    /// A start is chaotic when λ_T exceeds this, s⁻¹ [default: 2·ln(T/τ)/T, twice a regular
    /// orbit's λ_T ≈ ln(T/τ)/T, τ the swing time]
    #[arg(
        long = "threshold",
        value_name = "λ",
        allow_hyphen_values = true,
        value_parser = positive
    )]
    threshold_per_sec: Option<f64>,
    /// The model's parameters as a JSON object [default: the seed's]
    #[arg(long, value_name = "FILE.json", allow_hyphen_values = true)]
    params: Option<PathBuf>,
    /// Gravity, m/s² [default: the parameters' g_x, g_y]
    #[arg(long, value_name = "GX,GY", allow_hyphen_values = true, value_parser = crate::map::gravity)]
    gravity: Option<[f64; 2]>,
    /// The sampler's seed, a whole number [default: 8392298942044203891]
    #[arg(long, value_name = "S", value_parser = whole_number_in("whole number", 0, u64::MAX))]
    seed: Option<u64>,
    /// Output format [default: png]: png (the fraction against energy with its standard error,
    /// the minimum and the flip energies marked), svg (the same figure as vector graphics, its
    /// labels as text) or csv
    #[arg(long, value_name = "png|svg|csv")]
    format: Option<Format>,
    /// Where to write it; required
    #[arg(
        long,
        value_name = "FILE",
        allow_hyphen_values = true,
        value_parser = OsStringValueParser::new().map(PathBuf::from)
    )]
    out: Option<PathBuf>,
}

/// A fully checked run.
pub struct ChaosByEnergyRun {
    /// The model's constants, gravity as given.
    pub params: Params,
    /// The grid.
    pub grid: EnergyGrid,
    /// Starts, T, threshold, seed.
    pub settings: ChaosSettings,
    /// The marks of the model.
    pub marks: EnergyMarks,
    format: Format,
    out: PathBuf,
}

impl ChaosByEnergyArgs {
    /// Checks every flag together; nothing runs until all are good.
    pub fn check(&self) -> Result<ChaosByEnergyRun, CliError> {
        let out = self
            .out
            .clone()
            .ok_or_else(|| CliError::new("--out", "required (the file to write)"))?;
        let grid = self.energies.ok_or_else(|| {
            CliError::new(
                "--energies",
                "required (A:B:N: from A to B J in N energies)",
            )
        })?;
        let samples = self.samples.ok_or_else(|| {
            CliError::new(
                "--samples",
                "required (starts drawn on each energy surface)",
            )
        })?;
        let duration_secs = self.duration_secs.ok_or_else(|| {
            CliError::new("--duration", "required (seconds integrated per start)")
        })?;
        let mut params = read_params_or_seed(self.params.as_deref())?;
        if let Some([g_x, g_y]) = self.gravity {
            params.g_x = g_x;
            params.g_y = g_y;
        }
        let model = Model::new(params).map_err(|error| CliError::new("--params", error))?;
        let flag = if self.gravity.is_some() {
            "--gravity"
        } else {
            "--params"
        };
        let marks = energy_marks(&model).map_err(|error| CliError::new(flag, error))?;
        if grid.first_j < marks.minimum_j {
            return Err(CliError::new(
                "--energies",
                format!(
                    "A = {} J is below the potential's minimum {} J (the rest pose, both links hanging)",
                    grid.first_j, marks.minimum_j
                ),
            ));
        }
        let settings = ChaosSettings {
            samples,
            duration_secs,
            threshold_per_sec: self.threshold_per_sec,
            seed: self.seed.unwrap_or(DEFAULT_SEED),
        };
        Ok(ChaosByEnergyRun {
            params,
            grid,
            settings,
            marks,
            format: self.format.unwrap_or(Format::Png),
            out,
        })
    }
}

impl ChaosByEnergyRun {
    /// The model of the run.
    fn model(&self) -> Result<Model, CliError> {
        Model::new(self.params).map_err(|error| CliError::new("--params", error))
    }

    /// Computes every energy on every core and writes the output; returns a summary line.
    pub fn execute(&self) -> Result<String, CliError> {
        let model = self.model()?;
        let energies = self.grid.energies_j();
        let started = std::time::Instant::now();
        let progress = std::io::stderr()
            .is_terminal()
            .then(|| ProgressBar::new(energies.len() as u64));
        let results: Vec<EnergyChaos> = energies
            .par_iter()
            .map(|&energy_j| {
                let result = chaos_at_energy(&model, energy_j, &self.settings);
                if let Some(bar) = &progress {
                    bar.inc(1);
                }
                result
            })
            .collect::<Result<_, _>>()
            .map_err(|error| CliError::new("--energies", error))?;
        if let Some(bar) = progress {
            bar.finish_and_clear();
        }
        let seconds = started.elapsed().as_secs_f64();
        let figure =
            |format| plot::write(self, &model, &results, format, Output::create(&self.out)?);
        match self.format {
            Format::Csv => {
                let mut out = Output::create(&self.out)?;
                out.write(self.csv(&model, &results).as_bytes())?;
                out.finish()?;
            }
            Format::Png => figure(FigureFormat::Png)?,
            Format::Svg => figure(FigureFormat::Svg)?,
        }
        let peak = results
            .iter()
            .max_by(|a, b| a.chaotic_fraction.total_cmp(&b.chaotic_fraction));
        let peak = peak.map_or(String::new(), |p| {
            format!(
                ", chaotic fraction at most {:.3} (at {} J)",
                p.chaotic_fraction, p.energy_j
            )
        });
        Ok(format!(
            "{} energies x {} starts over {} s in {seconds:.1} s on {} threads{peak}",
            results.len(),
            self.settings.samples,
            self.settings.duration_secs,
            rayon::current_num_threads()
        ))
    }

    /// The CSV: `#` lines with the run and its marks, then one row per energy.
    fn csv(&self, model: &Model, results: &[EnergyChaos]) -> String {
        let mut text = String::new();
        let p = &self.params;
        let _ = writeln!(
            text,
            "# twolinks chaos-by-energy: samples={} duration_s={} threshold_per_s={} seed={} g=({},{})",
            self.settings.samples,
            self.settings.duration_secs,
            self.settings.threshold_for(model),
            self.settings.seed,
            p.g_x,
            p.g_y
        );
        let _ = writeln!(
            text,
            "# marks_j: minimum={} outer_flip={} inner_flip={} maximum={}",
            self.marks.minimum_j,
            self.marks.outer_flip_j,
            self.marks.inner_flip_j,
            self.marks.maximum_j
        );
        text.push_str(HEADER);
        text.push('\n');
        for r in results {
            let _ = writeln!(
                text,
                "{},{},{},{},{},{}",
                r.energy_j,
                r.samples,
                r.chaotic,
                r.chaotic_fraction,
                r.standard_error,
                r.mean_lyapunov_per_sec
            );
        }
        text
    }
}

/// The CSV's columns: J, count, count, 1, 1, s⁻¹.
pub const HEADER: &str =
    "energy_j,samples,chaotic,chaotic_fraction,standard_error,mean_lyapunov_per_s";
