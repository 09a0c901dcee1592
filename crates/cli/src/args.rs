//! What every command's flags share: one parse of the whole command line, with clap's errors
//! in the CLI's one-line form; the scenario flags `simulate` and `icon` share; and the typed
//! value parsers of the flags.
//!
//! A value parser calls the core's parser or check where there is one, so clap refuses a bad
//! value in the CLI's words (`--duration: must be > 0 (got -1)`). Checks that involve several
//! flags (`--dt` with an adaptive method, `--bare` without PNG) are the commands' own, once
//! clap is done. The commands depend on this module, never the reverse; main.rs joins them.

use crate::CliError;
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Args, Parser};
use std::ffi::OsString;
use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use twolinks_core::{Params, SEED_INITIAL_STATE, State, validate_state};

/// What the command line asked for.
pub enum Parsed<C> {
    /// A command to check and run.
    Run(C),
    /// `--help` or `--version`: the text to print on stdout, and nothing else to do.
    Print(String),
}

/// Parses the whole command line (`args[0]` is the program) as `C`; bad input becomes one line.
pub fn parse<C: Parser>(args: Vec<OsString>) -> Result<Parsed<C>, CliError> {
    // Clap's error does not say which command it came from: the first word does.
    let word = args.get(1).map(|word| word.to_string_lossy().into_owned());
    match C::try_parse_from(args) {
        Ok(cli) => Ok(Parsed::Run(cli)),
        Err(error)
            if matches!(
                error.kind(),
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion
            ) =>
        {
            Ok(Parsed::Print(error.to_string()))
        }
        Err(error) => Err(one_line(&error, word.as_deref(), &C::command())),
    }
}

/// `items` as `a, b or c`.
fn or_list(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => (*one).to_owned(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// Clap's error as the CLI's `subject: reason` (clap's own is several lines, with usage).
/// `word` is the command line's first word, `cli` the parser's commands.
fn one_line(error: &clap::Error, word: Option<&str>, cli: &clap::Command) -> CliError {
    let context = |kind| match error.get(kind) {
        Some(ContextValue::String(text)) => Some(text.as_str()),
        _ => None,
    };
    let commands: Vec<&str> = cli.get_subcommands().map(clap::Command::get_name).collect();
    let unknown_command = format!(
        "unknown command (expected {}; see --help)",
        or_list(&commands)
    );
    // Clap names an option with its value, `--duration <T>`; the CLI names the flag alone.
    let flag = context(ContextKind::InvalidArg)
        .map(|arg| arg.split_once(' ').map_or(arg, |(flag, _)| flag));
    // `twolinks --bogus`: a flag where the command should be.
    let flag_for_command = flag.is_some_and(|flag| flag.starts_with('-')) && flag == word;
    match (error.kind(), flag) {
        (ErrorKind::UnknownArgument, Some(arg)) if flag_for_command => {
            CliError::new(arg, unknown_command)
        }
        (ErrorKind::UnknownArgument, Some(arg)) if arg.starts_with('-') => {
            CliError::new(arg, "unknown flag (see twolinks --help)")
        }
        (ErrorKind::UnknownArgument, Some(arg)) => CliError::new(arg, "unexpected argument"),
        // A value parser's refusal, in its own words.
        (ErrorKind::ValueValidation, Some(flag)) => match std::error::Error::source(error) {
            Some(reason) => CliError::new(flag, reason),
            None => CliError::new(flag, "bad value"),
        },
        // A value outside a list of names, or none at all.
        (ErrorKind::InvalidValue, Some(flag)) => {
            match (
                context(ContextKind::InvalidValue).filter(|value| !value.is_empty()),
                error.get(ContextKind::ValidValue),
            ) {
                (Some(value), Some(ContextValue::Strings(valid))) => {
                    let valid: Vec<&str> = valid.iter().map(String::as_str).collect();
                    CliError::new(flag, format!("expected {} (got {value})", or_list(&valid)))
                }
                _ => CliError::new(flag, "missing value"),
            }
        }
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
            unknown_command,
        ),
        (ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand, _) => {
            CliError::new(
                "command",
                format!(
                    "missing command (expected {}; see --help)",
                    or_list(&commands)
                ),
            )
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
    params: Option<PathBuf>,
    /// Initial angles and angular velocities [default: the seed's 44°,44° at rest]
    ///
    /// In rad and rad/s; angles from +x, counter-clockwise.
    #[arg(long, value_name = "θa,θb,ωa,ωb", allow_hyphen_values = true, value_parser = state)]
    state: Option<State>,
}

impl ScenarioArgs {
    /// `--params FILE.json`, or the seed's constants.
    pub fn params(&self) -> Result<Params, CliError> {
        read_params_or_seed(self.params.as_deref())
    }

    /// `--state θa,θb,ωa,ωb`, or the seed's initial state.
    pub fn state(&self) -> State {
        self.state.unwrap_or(SEED_INITIAL_STATE)
    }
}

/// A finite number.
pub fn number(text: &str) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    if !value.is_finite() {
        return Err(format!("must be a finite number (got {text})"));
    }
    Ok(value)
}

/// A number > 0.
pub fn positive(text: &str) -> Result<f64, String> {
    let value = number(text)?;
    if value <= 0.0 {
        return Err(format!("must be > 0 (got {text})"));
    }
    Ok(value)
}

/// A duration: a number of seconds > 0 and at most `max_secs`.
pub fn seconds_up_to(
    max_secs: f64,
) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |text| {
        let duration_secs = positive(text)?;
        if duration_secs > max_secs {
            return Err(format!(
                "must be at most {max_secs} s (got {duration_secs})"
            ));
        }
        Ok(duration_secs)
    }
}

/// A whole number from `min` to `max`; `what` names it in the message ("whole number of
/// pixels").
pub fn whole_number_in<T>(
    what: &'static str,
    min: T,
    max: T,
) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static
where
    T: FromStr + PartialOrd + Display + Copy + Send + Sync + 'static,
{
    move |text| {
        text.trim()
            .parse::<T>()
            .ok()
            .filter(|n| (min..=max).contains(n))
            .ok_or_else(|| format!("must be a {what} from {min} to {max} (got {text})"))
    }
}

/// `N` comma-separated numbers, named `names` (`GX,GY`) in the message when the count is
/// wrong, each read by `read`.
pub fn numbers<const N: usize>(
    text: &str,
    names: &str,
    read: impl Fn(&str) -> Result<f64, String>,
) -> Result<[f64; N], String> {
    let parts: Vec<&str> = text.split(',').collect();
    let parts: [&str; N] = parts.as_slice().try_into().map_err(|_| {
        format!(
            "expected {N} comma-separated numbers {names} (got {})",
            parts.len()
        )
    })?;
    let mut values = [0.0; N];
    for (value, part) in values.iter_mut().zip(parts) {
        *value = read(part)?;
    }
    Ok(values)
}

/// `θa,θb,ωa,ωb`, a state the core accepts (its check names a component that is not finite).
fn state(text: &str) -> Result<State, String> {
    let read = |part: &str| {
        part.trim()
            .parse::<f64>()
            .map_err(|_| format!("`{part}` is not a number"))
    };
    let state = numbers::<4>(text, "θa,θb,ωa,ωb", read)?;
    validate_state(&state).map_err(|error| error.to_string())?;
    Ok(state)
}

/// `--params FILE.json` when given, else the seed's constants.
pub fn read_params_or_seed(path: Option<&Path>) -> Result<Params, CliError> {
    path.map_or(Ok(Params::SEED), read_params)
}

fn read_params(path: &Path) -> Result<Params, CliError> {
    let subject = format!("--params {}", path.display());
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
