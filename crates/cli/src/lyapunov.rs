//! `twolinks lyapunov`: the four Lyapunov exponents of one start and its finite-time exponent
//! λ_T (the core's `lyapunov` module holds the definitions), checked before anything runs.

use crate::CliError;
use crate::args::{ScenarioArgs, number, numbers, positive, seconds_up_to};
use clap::Args;
use std::fmt::Write;
use twolinks_core::integrate::Tolerances;
use twolinks_core::lyapunov::{
    LyapunovSpectrum, TangentMethod, finite_time_lyapunov, lyapunov_spectrum,
};
use twolinks_core::{JointDamping, Model, Params, State};

const DEFAULT_DURATION_SECS: f64 = 1000.0;
/// Longest `--duration`, s: about two minutes at the default settings.
const MAX_DURATION_SECS: f64 = 1e5;
/// Looser than `simulate`'s 1e-12: the exponents are a property of the chaotic sea, not of
/// one trajectory, and 1e-12 costs 1.6× the time for the same statistics.
const DEFAULT_TOLERANCE: f64 = 1e-10;
/// The chaos map's step, s.
const DEFAULT_DT_SECS: f64 = 1e-3;
/// Most RK4 steps one run may take (a few minutes with four tangent vectors).
const MAX_FIXED_STEPS: f64 = 1e8;
const DEFAULT_RENORM_INTERVAL_SECS: f64 = 0.1;

/// `--method`: how the state and its tangent vectors are stepped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodName {
    /// Adaptive DOP853, the step control on the state alone.
    Dop853,
    /// Fixed-step RK4.
    Rk4,
}

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// A table for a person.
    Text,
    /// `name,per_sec,per_tau`, one row per exponent.
    Csv,
}

/// `--damping C_A,C_B`: joint damping the core accepts (finite, ≥ 0).
fn damping(text: &str) -> Result<JointDamping, String> {
    let [c_a, c_b] = numbers::<2>(text, "C_A,C_B", number)?;
    let damping = JointDamping { c_a, c_b };
    damping.validate().map_err(|error| error.to_string())?;
    Ok(damping)
}

/// `twolinks lyapunov`'s flags, each value parsed; [`LyapunovArgs::check`] checks them together.
#[derive(Args)]
pub struct LyapunovArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Seconds integrated, 0 < T ≤ 1e5 [default: 1000]
    #[arg(
        long = "duration",
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = seconds_up_to(MAX_DURATION_SECS)
    )]
    duration_secs: Option<f64>,
    /// Seconds between Gram–Schmidt renormalisations of the four tangent vectors [default: 0.1]
    #[arg(
        long = "renorm-interval",
        value_name = "S",
        allow_hyphen_values = true,
        value_parser = positive
    )]
    renorm_interval_secs: Option<f64>,
    /// Viscous joint damping, N·m·s/rad: c_a at O, c_b at p on ωb − ωa [default: 0,0]
    #[arg(
        long,
        value_name = "C_A,C_B",
        allow_hyphen_values = true,
        value_parser = damping
    )]
    damping: Option<JointDamping>,
    /// Integrator: adaptive dop853 or fixed-step rk4 [default: dop853]
    #[arg(long, value_name = "dop853|rk4")]
    method: Option<MethodName>,
    /// Relative tolerance of dop853 [default: 1e-10]
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = positive)]
    rtol: Option<f64>,
    /// Absolute tolerance of dop853 [default: 1e-10]
    #[arg(long, value_name = "A", allow_hyphen_values = true, value_parser = positive)]
    atol: Option<f64>,
    /// Step of rk4, s [default: 1e-3]
    #[arg(
        long = "dt",
        value_name = "H",
        allow_hyphen_values = true,
        value_parser = positive
    )]
    dt_secs: Option<f64>,
    /// Output [default: text]
    ///
    /// text: a table with each exponent per s and per τ; csv: the header
    /// name,per_sec,per_tau, then lambda_1 … lambda_4 and lambda_T.
    #[arg(long, value_name = "text|csv", verbatim_doc_comment)]
    format: Option<Format>,
}

/// A fully checked `lyapunov` invocation.
pub struct LyapunovRun {
    params: Params,
    damping: JointDamping,
    state: State,
    duration_secs: f64,
    renorm_interval_secs: f64,
    method: TangentMethod,
    format: Format,
}

impl LyapunovArgs {
    /// Checks every flag; nothing is computed or printed until all are good.
    pub fn check(&self) -> Result<LyapunovRun, CliError> {
        let duration_secs = self.duration_secs.unwrap_or(DEFAULT_DURATION_SECS);
        let method = match self.method.unwrap_or(MethodName::Dop853) {
            MethodName::Dop853 => {
                if self.dt_secs.is_some() {
                    return Err(CliError::new(
                        "--dt",
                        "applies to rk4; dop853 takes --rtol and --atol",
                    ));
                }
                TangentMethod::Dop853(Tolerances {
                    rtol: self.rtol.unwrap_or(DEFAULT_TOLERANCE),
                    atol: self.atol.unwrap_or(DEFAULT_TOLERANCE),
                })
            }
            MethodName::Rk4 => {
                for (flag, given) in [("--rtol", self.rtol), ("--atol", self.atol)] {
                    if given.is_some() {
                        return Err(CliError::new(
                            flag,
                            "applies to dop853, not the fixed-step rk4",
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
                TangentMethod::Rk4 { dt_secs }
            }
        };
        Ok(LyapunovRun {
            params: self.scenario.params()?,
            damping: self.damping.unwrap_or_default(),
            state: self.scenario.state(),
            duration_secs,
            renorm_interval_secs: self
                .renorm_interval_secs
                .unwrap_or(DEFAULT_RENORM_INTERVAL_SECS),
            method,
            format: self.format.unwrap_or(Format::Text),
        })
    }
}

impl LyapunovRun {
    /// Computes the spectrum and λ_T and renders them; on failure nothing is printed.
    pub fn execute(&self) -> Result<String, CliError> {
        let mut model =
            Model::new(self.params).map_err(|error| CliError::new("--params", error))?;
        model
            .set_damping(self.damping)
            .map_err(|error| CliError::new("--damping", error))?;
        let failed = |error| CliError::new("lyapunov", error);
        let spectrum = lyapunov_spectrum(
            &model,
            &self.state,
            self.duration_secs,
            self.renorm_interval_secs,
            self.method,
        )
        .map_err(failed)?;
        let lambda_t_per_sec =
            finite_time_lyapunov(&model, &self.state, self.duration_secs, self.method)
                .map_err(failed)?;
        Ok(match self.format {
            Format::Text => self.text(&model, &spectrum, lambda_t_per_sec),
            Format::Csv => csv(&spectrum, lambda_t_per_sec),
        })
    }

    fn text(&self, model: &Model, spectrum: &LyapunovSpectrum, lambda_t_per_sec: f64) -> String {
        let tau_secs = spectrum.time_unit_secs;
        let [theta_a, theta_b, omega_a, omega_b] = self.state;
        let method = match self.method {
            TangentMethod::Dop853(Tolerances { rtol, atol }) => {
                format!("dop853 at rtol {rtol:e}, atol {atol:e}")
            }
            TangentMethod::Rk4 { dt_secs } => format!("rk4 at dt {dt_secs} s"),
        };
        let JointDamping { c_a, c_b } = self.damping;
        let mut text = format!(
            "Lyapunov exponents of (θa, θb, ωa, ωb) = ({theta_a}, {theta_b}, {omega_a}, {omega_b}) \
             over T = {} s\n{method}, damping c_a = {c_a}, c_b = {c_b} N·m·s/rad, Gram–Schmidt \
             every {} s ({} times)\n",
            self.duration_secs, self.renorm_interval_secs, spectrum.renormalisations
        );
        let unit = match model.swing_time_secs() {
            Some(_) => "the swing time",
            None => "no gravity, so no swing time: 1 s",
        };
        let _ = writeln!(text, "τ = {tau_secs:.6} s ({unit})\n");
        let _ = writeln!(text, "{:<5} {:>12} {:>12}", "", "per s", "per τ");
        let rows = spectrum
            .exponents_per_sec
            .iter()
            .enumerate()
            .map(|(i, &lambda)| (format!("λ{}", i + 1), lambda));
        for (name, lambda) in rows.chain([("λ_T".to_owned(), lambda_t_per_sec)]) {
            let _ = writeln!(text, "{name:<5} {lambda:>12.6} {:>12.6}", lambda * tau_secs);
        }
        let sum: f64 = spectrum.exponents_per_sec.iter().sum();
        let _ = writeln!(
            text,
            "\nΣλ = {sum:.3e} s⁻¹. λ_T = (1/T)·ln(‖δ(T)‖/‖δ(0)‖), δ(0) = (1, 1, 1, 1)/2 in \
             (θa, θb, τ·ωa, τ·ωb)."
        );
        text
    }
}

/// `name,per_sec,per_tau`: the four exponents, then λ_T; shortest round-trip numbers.
fn csv(spectrum: &LyapunovSpectrum, lambda_t_per_sec: f64) -> String {
    let tau_secs = spectrum.time_unit_secs;
    let mut text = String::from("name,per_sec,per_tau\n");
    let names = ["lambda_1", "lambda_2", "lambda_3", "lambda_4", "lambda_T"];
    let values = spectrum.exponents_per_sec.iter().chain([&lambda_t_per_sec]);
    for (name, lambda) in names.iter().zip(values) {
        let _ = writeln!(text, "{name},{lambda:?},{:?}", lambda * tau_secs);
    }
    text
}
