//! The command line as clap reads it: the commands, the scenario flags `simulate` and `icon`
//! share, the checks their values share, and clap's errors in the CLI's one-line form.
//!
//! Every value is taken as text and checked after clap is done, by the command it belongs
//! to: the messages stay in the CLI's words (`--duration: must be > 0 (got -1)`), and a
//! command line with several mistakes reports the same one whatever order the flags came in.

use crate::CliError;
use crate::bench::BenchArgs;
use crate::icon::IconArgs;
use crate::map::MapArgs;
use crate::simulate::SimulateArgs;
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Args, Parser, Subcommand};
use std::ffi::OsString;
use twolinks_core::{Params, SEED_INITIAL_STATE, State, validate_state};

const MISSING_COMMAND: &str = "missing command (expected simulate, icon, map or bench; see --help)";
const UNKNOWN_COMMAND: &str = "unknown command (expected simulate, icon, map or bench; see --help)";

/// The seed notebook's double pendulum from the command line
#[derive(Parser)]
#[command(
    name = "twolinks",
    version,
    after_help = "Each command's flags: twolinks <COMMAND> --help.\n\
        Bad input exits with status 2 and one line on stderr naming the flag and the reason."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// Help texts are wrapped by hand (verbatim): clap wraps only with a terminal-size dependency.
/// One `twolinks` command with its flags, not yet checked.
#[derive(Subcommand)]
pub enum Command {
    /// Integrate the double pendulum and print N samples evenly spaced over [0, T]
    ///
    /// Both ends of [0, T] are included. With no flags: the seed notebook's scenario (its
    /// constants, 44°/44° at rest, g = (0, -9.8), 1.75 s, 101 samples, dop853 at
    /// rtol = atol = 1e-12).
    #[command(verbatim_doc_comment)]
    Simulate(SimulateArgs),
    /// Render the seed notebook's icon figure to a square PNG, natively and offscreen
    ///
    /// The link ends' paths over a starfield, ±0.4 m, with markers at the seed's RK45
    /// (rtol 1e-9) steps. Rendering uses the GPU, or Mesa's lavapipe without one.
    // Clap's usage would show --out as optional: it is checked after the other flags.
    #[command(
        verbatim_doc_comment,
        override_usage = "twolinks icon [OPTIONS] --out <FILE.png>"
    )]
    Icon(IconArgs),
    /// Measure the core on this machine and print the figures
    Bench(BenchArgs),
    /// Map the first flip time over a grid of starts at rest, φa₀ by φb₀
    ///
    /// Both start angles are measured from the downward direction of the gravity in force, so
    /// the rest pose is in the middle: column i starts at φa₀ = -π + (i + ½)·2π/N from down, row
    /// j likewise at φb₀. RK4 at 1 ms; a flip is a link passing over its pivot.
    /// CSV: i,j,theta_a0,theta_b0,flip_time (θ absolute, rad from +x; s, empty when none).
    /// PNG: flip time on viridis by its logarithm over [T/100, T], θb₀ up, with axes and a colour
    /// bar (--bare: the pixels only); grey "not yet" (no flip within T), black "never" (the
    /// energy bound rules it out). One job computes at most 4096² pixels: `--tile I,J,K`
    /// computes tile (I, J) of K×K (CSV, from zero, up to --size 65536); `--join TILE.csv...`
    /// stitches them by the run each tile records. --format tiles: a folder of 256-px z/x/y.png.
    #[command(
        verbatim_doc_comment,
        override_usage = "twolinks map --size N [OPTIONS] --out FILE\n       twolinks map --join TILE.csv... [--format png|csv|tiles] [--bare] --out FILE"
    )]
    Map(MapArgs),
}

/// What the command line asked for.
pub enum Parsed {
    /// A command to check and run.
    Run(Command),
    /// `--help` or `--version`: the text to print on stdout, and nothing else to do.
    Print(String),
}

/// Parses the whole command line (`args[0]` is the program); bad input becomes one line.
pub fn parse(args: Vec<OsString>) -> Result<Parsed, CliError> {
    // Clap's error does not say which command it came from: the first word does.
    let command = args.get(1).map(|word| word.to_string_lossy().into_owned());
    match Cli::try_parse_from(args) {
        Ok(cli) => Ok(Parsed::Run(cli.command)),
        Err(error)
            if matches!(
                error.kind(),
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion
            ) =>
        {
            Ok(Parsed::Print(error.to_string()))
        }
        Err(error) => Err(one_line(&error, command.as_deref())),
    }
}

/// Clap's error as the CLI's `subject: reason` (clap's own is several lines, with usage).
/// `command` is the command line's first word.
fn one_line(error: &clap::Error, command: Option<&str>) -> CliError {
    let context = |kind| match error.get(kind) {
        Some(ContextValue::String(text)) => Some(text.as_str()),
        _ => None,
    };
    // Clap names an option with its value, `--duration <T>`; the CLI names the flag alone.
    let flag = context(ContextKind::InvalidArg)
        .map(|arg| arg.split_once(' ').map_or(arg, |(flag, _)| flag));
    // `twolinks --bogus`: a flag where the command should be.
    let flag_for_command = flag.is_some_and(|flag| flag.starts_with('-')) && flag == command;
    match (error.kind(), flag) {
        (ErrorKind::UnknownArgument, Some(arg)) if flag_for_command => {
            CliError::new(arg, UNKNOWN_COMMAND)
        }
        // Bench's message lists its flags.
        (ErrorKind::UnknownArgument, Some(arg)) if command == Some("bench") => CliError::new(
            arg,
            "unknown bench flag (expected --quick, --seed-pipeline-secs S, --seed-pipeline-error E)",
        ),
        (ErrorKind::UnknownArgument, Some(arg)) if arg.starts_with('-') => {
            CliError::new(arg, "unknown flag (see twolinks --help)")
        }
        (ErrorKind::UnknownArgument, Some(arg)) => CliError::new(arg, "unexpected argument"),
        // Without a value parser of clap's own, its only invalid value is a missing one.
        (ErrorKind::InvalidValue, Some(flag)) => CliError::new(flag, "missing value"),
        // `--quick=yes`: a switch given a value.
        (ErrorKind::TooManyValues, Some(flag)) => CliError::new(
            flag,
            format!(
                "takes no value (got {})",
                context(ContextKind::InvalidValue).unwrap_or_default()
            ),
        ),
        // No flags conflict with each other: clap reports a repeated flag as a conflict.
        (ErrorKind::ArgumentConflict, Some(flag)) => CliError::new(flag, "given more than once"),
        (ErrorKind::InvalidSubcommand, _) => CliError::new(
            context(ContextKind::InvalidSubcommand).unwrap_or("command"),
            UNKNOWN_COMMAND,
        ),
        (ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand, _) => {
            CliError::new("command", MISSING_COMMAND)
        }
        // Anything else (a value that is not UTF-8, say): clap's own first line.
        _ => {
            let text = error.to_string();
            let first = text.lines().next().unwrap_or_default();
            CliError::new("command line", first.trim_start_matches("error: "))
        }
    }
}

/// The scenario flags of `simulate` and `icon`: the model's parameters and the initial state.
#[derive(Args)]
pub struct ScenarioArgs {
    /// The model's parameters [default: the seed's]
    ///
    /// A JSON object with any of l_a l_b m_a m_b I_a I_b x_a x_b x_p g_x g_y (SI units);
    /// a missing key takes the seed's value.
    #[arg(
        long,
        value_name = "FILE.json",
        allow_hyphen_values = true,
        verbatim_doc_comment
    )]
    params: Option<String>,
    /// Initial angles and angular velocities [default: the seed's 44°,44° at rest]
    ///
    /// In rad and rad/s; angles from +x, counter-clockwise.
    #[arg(long, value_name = "θa,θb,ωa,ωb", allow_hyphen_values = true)]
    state: Option<String>,
}

impl ScenarioArgs {
    /// `--params FILE.json`, or the seed's constants.
    pub fn params(&self) -> Result<Params, CliError> {
        self.params
            .as_deref()
            .map(read_params)
            .transpose()
            .map(|params| params.unwrap_or(Params::SEED))
    }

    /// `--state θa,θb,ωa,ωb`, or the seed's initial state.
    pub fn state(&self) -> Result<State, CliError> {
        self.state
            .as_deref()
            .map(parse_state)
            .transpose()
            .map(|state| state.unwrap_or(SEED_INITIAL_STATE))
    }
}

/// `text` as a finite number.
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

/// `text` as a number > 0.
pub fn positive(flag: &str, text: &str) -> Result<f64, CliError> {
    let value = number(flag, text)?;
    if value <= 0.0 {
        return Err(CliError::new(flag, format!("must be > 0 (got {text})")));
    }
    Ok(value)
}

/// `flag`'s value as a number > 0, or `default` when the flag was not given.
pub fn positive_or(flag: &str, text: Option<&str>, default: f64) -> Result<f64, CliError> {
    text.map_or(Ok(default), |text| positive(flag, text))
}

/// A duration flag: positive, `default_secs` when absent, and at most `max_secs`.
pub fn duration_or(
    flag: &str,
    text: Option<&str>,
    default_secs: f64,
    max_secs: f64,
) -> Result<f64, CliError> {
    let duration_secs = positive_or(flag, text, default_secs)?;
    if duration_secs > max_secs {
        return Err(CliError::new(
            flag,
            format!("must be at most {max_secs} s (got {duration_secs})"),
        ));
    }
    Ok(duration_secs)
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

/// `--params FILE.json` when given, else the seed's constants.
pub fn read_params_or_seed(path: Option<&str>) -> Result<Params, CliError> {
    path.map_or(Ok(Params::SEED), read_params)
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
