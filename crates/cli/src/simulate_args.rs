//! `twolinks simulate`: its flags, checked before anything runs.

use crate::CliError;
use crate::output::{Format, Sample};
use twolinks_core::integrate::{
    FixedMethod, Method, MethodSettings, Tolerances, sample_trajectory,
};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, SEED_INITIAL_STATE, State, validate_state};

/// Largest `--samples`: the output is built in memory before it is printed.
const MAX_SAMPLES: usize = 10_000_000;
const DEFAULT_TOLERANCE: f64 = 1e-12;
/// Longest `--duration`, s (about 12 days simulated): longer runs would not finish.
const MAX_DURATION_SECS: f64 = 1e6;
/// Most fixed steps one run may take (about a minute of rk4).
const MAX_FIXED_STEPS: f64 = 1e9;
const DEFAULT_DT_SECS: f64 = 1e-4;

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

const FLAGS: [&str; 9] = [
    "--params",
    "--state",
    "--duration",
    "--method",
    "--rtol",
    "--atol",
    "--dt",
    "--samples",
    "--format",
];

/// Parses `--flag value` and `--flag=value` pairs of the `allowed` flags; each at most once.
fn flag_values(
    args: &[String],
    allowed: &[&'static str],
) -> Result<Vec<(&'static str, String)>, CliError> {
    let mut values: Vec<(&'static str, String)> = Vec::new();
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        let (name, inline_value) = match arg.split_once('=') {
            Some((name, value)) => (name, Some(value.to_owned())),
            None => (arg.as_str(), None),
        };
        let Some(&flag) = allowed.iter().find(|&&flag| flag == name) else {
            let reason = if arg.starts_with('-') {
                "unknown flag (see twolinks --help)"
            } else {
                "unexpected argument"
            };
            return Err(CliError::new(arg.as_str(), reason));
        };
        let value = match inline_value {
            Some(value) => value,
            None => rest
                .next()
                .cloned()
                .ok_or_else(|| CliError::new(flag, "missing value"))?,
        };
        if values.iter().any(|(seen, _)| *seen == flag) {
            return Err(CliError::new(flag, "given more than once"));
        }
        values.push((flag, value));
    }
    Ok(values)
}

/// The `--flag value` pairs of one command, checked against its flags, looked up by name:
/// what `simulate` and `icon` share (the scenario flags and their defaults).
pub struct Flags(Vec<(&'static str, String)>);

impl Flags {
    /// Parses `args` with the `allowed` flags (see [`flag_values`]).
    pub fn parse(args: &[String], allowed: &[&'static str]) -> Result<Self, CliError> {
        flag_values(args, allowed).map(Self)
    }

    /// The value given for `flag`, if any.
    pub fn get(&self, flag: &str) -> Option<&str> {
        self.0
            .iter()
            .find(|(name, _)| *name == flag)
            .map(|(_, value)| value.as_str())
    }

    /// `flag` as a number > 0, or `default` when absent.
    pub fn positive_or(&self, flag: &str, default: f64) -> Result<f64, CliError> {
        self.get(flag).map_or(Ok(default), |v| positive(flag, v))
    }

    /// `--params FILE.json`, or the seed's constants.
    pub fn params(&self) -> Result<Params, CliError> {
        self.get("--params")
            .map(read_params)
            .transpose()
            .map(|params| params.unwrap_or(Params::SEED))
    }

    /// `--state θa,θb,ωa,ωb`, or the seed's initial state.
    pub fn state(&self) -> Result<State, CliError> {
        self.get("--state")
            .map(parse_state)
            .transpose()
            .map(|state| state.unwrap_or(SEED_INITIAL_STATE))
    }
}

pub fn number(flag: &str, text: &str) -> Result<f64, CliError> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| CliError::new(flag, format!("`{text}` is not a number")))?;
    if !value.is_finite() {
        return Err(CliError::new(
            flag,
            format!("must be a finite number (got {text})"),
        ));
    }
    Ok(value)
}

fn positive(flag: &str, text: &str) -> Result<f64, CliError> {
    let value = number(flag, text)?;
    if value <= 0.0 {
        return Err(CliError::new(flag, format!("must be > 0 (got {text})")));
    }
    Ok(value)
}

fn parse_state(text: &str) -> Result<State, CliError> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 4 {
        return Err(CliError::new(
            "--state",
            format!(
                "expected 4 comma-separated numbers θa,θb,ωa,ωb (got {})",
                parts.len()
            ),
        ));
    }
    let mut state = [0.0; 4];
    for (slot, part) in state.iter_mut().zip(&parts) {
        *slot = part
            .trim()
            .parse()
            .map_err(|_| CliError::new("--state", format!("`{part}` is not a number")))?;
    }
    validate_state(&state).map_err(|error| CliError::new("--state", error))?;
    Ok(state)
}

fn read_params(path: &str) -> Result<Params, CliError> {
    let subject = format!("--params {path}");
    let text = std::fs::read_to_string(path).map_err(|error| CliError::new(&subject, error))?;
    // serde would also accept an array for a struct; a parameter file is an object of named values.
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|error| CliError::new(&subject, error))?;
    if !value.is_object() {
        return Err(CliError::new(
            &subject,
            "expected a JSON object such as {\"l_a\": 0.2}",
        ));
    }
    let deserializer = &mut serde_json::Deserializer::from_str(&text);
    let params: Params = serde_path_to_error::deserialize(deserializer).map_err(|error| {
        let path = error.path().to_string();
        let inner = error.into_inner();
        if path == "." {
            CliError::new(&subject, inner)
        } else {
            CliError::new(&subject, format!("{path}: {inner}"))
        }
    })?;
    params
        .validate()
        .map_err(|error| CliError::new(&subject, error))?;
    Ok(params)
}

/// Checks every flag; nothing is computed or printed until all are good.
pub fn parse(args: &[String]) -> Result<SimulateRun, CliError> {
    let flags = Flags::parse(args, &FLAGS)?;
    let get = |flag: &str| flags.get(flag);
    let positive_flag = |flag: &str, default: f64| flags.positive_or(flag, default);
    let params = flags.params()?;
    let state = flags.state()?;
    let duration_secs = positive_flag("--duration", SEED_DURATION_SECS)?;
    if duration_secs > MAX_DURATION_SECS {
        return Err(CliError::new(
            "--duration",
            format!("must be at most {MAX_DURATION_SECS:e} s (got {duration_secs:e})"),
        ));
    }
    let method = match get("--method") {
        None => Method::Dop853,
        Some(name) => Method::from_name(name).ok_or_else(|| {
            let known: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
            CliError::new(
                "--method",
                format!(
                    "unknown method `{name}` (expected one of {})",
                    known.join(", ")
                ),
            )
        })?,
    };
    let settings = if method.is_fixed_step() {
        for flag in ["--rtol", "--atol"] {
            if get(flag).is_some() {
                return Err(CliError::new(
                    flag,
                    format!(
                        "applies to dop853 and dopri5, not the fixed-step {}",
                        method.name()
                    ),
                ));
            }
        }
        let dt_secs = positive_flag("--dt", DEFAULT_DT_SECS)?;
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
        if get("--dt").is_some() {
            return Err(CliError::new(
                "--dt",
                format!(
                    "applies to rk4 and gl4; {} takes --rtol and --atol",
                    method.name()
                ),
            ));
        }
        let rtol = positive_flag("--rtol", DEFAULT_TOLERANCE)?;
        let atol = positive_flag("--atol", DEFAULT_TOLERANCE)?;
        let tolerances = Tolerances { rtol, atol };
        if method == Method::Dopri5 {
            MethodSettings::Dopri5(tolerances)
        } else {
            MethodSettings::Dop853(tolerances)
        }
    };
    let samples = match get("--samples") {
        None => 101,
        Some(text) => {
            let count: usize = text.trim().parse().map_err(|_| {
                CliError::new("--samples", format!("`{text}` is not a whole number"))
            })?;
            if count < 2 {
                return Err(CliError::new(
                    "--samples",
                    format!("must be at least 2 (got {count})"),
                ));
            }
            if count > MAX_SAMPLES {
                return Err(CliError::new(
                    "--samples",
                    format!("must be at most {MAX_SAMPLES} (got {count})"),
                ));
            }
            count
        }
    };
    let format = match get("--format") {
        None | Some("csv") => Format::Csv,
        Some("json") => Format::Json,
        Some(other) => {
            return Err(CliError::new(
                "--format",
                format!("unknown format `{other}` (expected csv or json)"),
            ));
        }
    };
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
