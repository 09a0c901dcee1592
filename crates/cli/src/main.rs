//! `twolinks`: the seed's double pendulum from the command line.
//!
//! ```text
//! twolinks simulate [--params FILE.json] [--state θa,θb,ωa,ωb] [--duration T]
//!                   [--method dop853|dopri5|rk4|gl4] [--rtol R] [--atol A] [--dt H]
//!                   [--samples N] [--format csv|json]
//! twolinks icon [--params FILE.json] [--state θa,θb,ωa,ωb] [--duration T] [--size PX] --out FILE.png
//! twolinks map --size N [--duration T] [--params FILE.json] [--gravity GX,GY]
//!              [--format png|csv|tiles] [--bare] [--tile I,J,K] --out FILE
//! twolinks map --join TILE.csv... [--format png|csv|tiles] [--bare] --out FILE
//! twolinks bench [--quick] [--seed-pipeline-secs S --seed-pipeline-error E]
//! ```
//! `twolinks <COMMAND> --help` explains each flag (the parsing is clap's, in `args`). Bad
//! input exits with status 2 and one line on stderr naming the flag and the reason.

mod args;
mod bench;
mod icon;
mod map;
mod output;
mod simulate;

use args::{Command, Parsed};
use std::io::Write;
use std::process::ExitCode;

/// A command-line error: the flag (or file) it concerns and what was wrong, on one line.
#[derive(Debug, thiserror::Error)]
#[error("{subject}: {reason}")]
pub struct CliError {
    subject: String,
    reason: String,
}

impl CliError {
    fn new(subject: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        Self {
            subject: subject.into(),
            reason: reason.to_string(),
        }
    }
}

fn main() -> ExitCode {
    let result = args::parse(std::env::args_os().collect()).and_then(|parsed| match parsed {
        Parsed::Print(text) => {
            write_stdout(&text);
            Ok(())
        }
        Parsed::Run(Command::Simulate(args)) => args.check().and_then(|run| {
            let text = run.execute()?;
            write_stdout(&text);
            Ok(())
        }),
        Parsed::Run(Command::Icon(args)) => args.check().and_then(|run| {
            let summary = run.execute()?;
            write_stdout(&format!("{summary}\n"));
            Ok(())
        }),
        Parsed::Run(Command::Bench(args)) => bench::run(&args),
        Parsed::Run(Command::Map(args)) => args.run().map(|summary| {
            write_stdout(&format!("{summary}\n"));
        }),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("twolinks: {error}");
            ExitCode::from(2)
        }
    }
}

/// Writes the whole output at once; a closed pipe (`| head`) ends quietly.
fn write_stdout(text: &str) {
    let mut stdout = std::io::stdout().lock();
    if let Err(error) = stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
        && error.kind() != std::io::ErrorKind::BrokenPipe
    {
        eprintln!("twolinks: writing output: {error}");
        std::process::exit(1);
    }
}
