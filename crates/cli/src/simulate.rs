//! `twolinks simulate`: its flags, checked before anything runs.

use crate::CliError;
use crate::args::{ScenarioArgs, positive, seconds_up_to, whole_number_in};
use crate::output::{Format, Sample};
use clap::Args;
use twolinks_core::integrate::{
    FixedMethod, Method, MethodSettings, Tolerances, sample_trajectory,
};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, State};

/// Largest `--samples`: the output is built in memory before it is printed.
const MAX_SAMPLES: usize = 10_000_000;
const DEFAULT_TOLERANCE: f64 = 1e-12;
/// Longest `--duration`, s (about 12 days simulated): longer runs would not finish.
const MAX_DURATION_SECS: f64 = 1e6;
/// Most fixed steps one run may take (about a minute of rk4).
const MAX_FIXED_STEPS: f64 = 1e9;
const DEFAULT_DT_SECS: f64 = 1e-4;
const DEFAULT_SAMPLES: usize = 101;
/// Fewest `--samples`: both ends of [0, T].
const MIN_SAMPLES: usize = 2;

/// `--method`: a name the core knows.
fn method(name: &str) -> Result<Method, String> {
    Method::from_name(name).ok_or_else(|| {
        let known: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        format!(
            "unknown method `{name}` (expected one of {})",
            known.join(", ")
        )
    })
}

/// `twolinks simulate`'s flags, each value parsed; [`SimulateArgs::check`] checks them together.
#[derive(Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Seconds simulated, 0 < T ≤ 1e6 [default: 1.75, the seed's]
    #[arg(
        long = "duration",
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = seconds_up_to(MAX_DURATION_SECS)
    )]
    duration_secs: Option<f64>,
    /// Integrator: adaptive dop853 or dopri5, or fixed-step rk4 or gl4 [default: dop853]
    #[arg(
        long,
        value_name = "dop853|dopri5|rk4|gl4",
        allow_hyphen_values = true,
        value_parser = method
    )]
    method: Option<Method>,
    /// Relative tolerance of dop853 and dopri5 [default: 1e-12]
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = positive)]
    rtol: Option<f64>,
    /// Absolute tolerance of dop853 and dopri5 [default: 1e-12]
    #[arg(long, value_name = "A", allow_hyphen_values = true, value_parser = positive)]
    atol: Option<f64>,
    /// Largest step of rk4 and gl4, s [default: 1e-4]
    #[arg(
        long = "dt",
        value_name = "H",
        allow_hyphen_values = true,
        value_parser = positive
    )]
    dt_secs: Option<f64>,
    /// Samples printed, from t = 0 to T inclusive, at least 2 [default: 101]
    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = whole_number_in("whole number", MIN_SAMPLES, MAX_SAMPLES)
    )]
    samples: Option<usize>,
    /// Output [default: csv]
    ///
    /// csv: a header line, then one line per sample; json: one object with the run's
    /// settings and its samples.
    #[arg(long, value_name = "csv|json", verbatim_doc_comment)]
    format: Option<Format>,
}

/// A fully checked `simulate` invocation.
pub struct SimulateRun {
    params: Params,
    state: State,
    duration_secs: f64,
    method: Method,
    settings: MethodSettings,
    samples: usize,
    format: Format,
}

impl SimulateArgs {
    /// Checks every flag; nothing is computed or printed until all are good.
    pub fn check(&self) -> Result<SimulateRun, CliError> {
        let params = self.scenario.params()?;
        let state = self.scenario.state();
        let duration_secs = self.duration_secs.unwrap_or(SEED_DURATION_SECS);
        let method = self.method.unwrap_or(Method::Dop853);
        let settings = if method.is_fixed_step() {
            for (flag, given) in [("--rtol", self.rtol), ("--atol", self.atol)] {
                if given.is_some() {
                    return Err(CliError::new(
                        flag,
                        format!(
                            "applies to dop853 and dopri5, not the fixed-step {}",
                            method.name()
                        ),
                    ));
                }
            }
            let dt_secs = self.dt_secs.unwrap_or(DEFAULT_DT_SECS);
            if duration_secs / dt_secs > MAX_FIXED_STEPS {
                return Err(CliError::new(
                    "--dt",
                    format!(
                        "{dt_secs} s would take more than {MAX_FIXED_STEPS:e} steps over {duration_secs} s"
                    ),
                ));
            }
            let fixed = if method == Method::Rk4 {
                FixedMethod::Rk4
            } else {
                FixedMethod::Gl4
            };
            MethodSettings::Fixed {
                method: fixed,
                dt_secs,
            }
        } else {
            if self.dt_secs.is_some() {
                return Err(CliError::new(
                    "--dt",
                    format!(
                        "applies to rk4 and gl4; {} takes --rtol and --atol",
                        method.name()
                    ),
                ));
            }
            let tolerances = Tolerances {
                rtol: self.rtol.unwrap_or(DEFAULT_TOLERANCE),
                atol: self.atol.unwrap_or(DEFAULT_TOLERANCE),
            };
            if method == Method::Dopri5 {
                MethodSettings::Dopri5(tolerances)
            } else {
                MethodSettings::Dop853(tolerances)
            }
        };
        let samples = self.samples.unwrap_or(DEFAULT_SAMPLES);
        let format = self.format.unwrap_or(Format::Csv);
        Ok(SimulateRun {
            params,
            state,
            duration_secs,
            method,
            settings,
            samples,
            format,
        })
    }
}

impl SimulateRun {
    /// Integrates and renders the whole output; on failure nothing is printed.
    pub fn execute(&self) -> Result<String, CliError> {
        let model = Model::new(self.params).map_err(|error| CliError::new("--params", error))?;
        let mut samples = Vec::with_capacity(self.samples);
        sample_trajectory(
            &model,
            &self.state,
            self.duration_secs,
            self.samples,
            self.settings,
            |t, x| {
                samples.push(Sample::new(&model, t, x));
            },
        )
        .map_err(|error| CliError::new("simulate", error))?;
        Ok(match self.format {
            Format::Csv => crate::output::csv(&samples),
            Format::Json => crate::output::json(
                self.method,
                &self.params,
                &self.state,
                self.duration_secs,
                &self.settings,
                &samples,
            ),
        })
    }
}
