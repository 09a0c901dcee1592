//! `twolinks`: the seed's double pendulum from the command line.
//!
//! ```text
//! twolinks simulate [--params FILE.json] [--state θa,θb,ωa,ωb] [--duration T]
//!                   [--method dop853|dopri5|rk4|gl4] [--rtol R] [--atol A] [--dt H]
//!                   [--samples N] [--format csv|json]
//! twolinks icon [--params FILE.json] [--state θa,θb,ωa,ωb] [--duration T] [--size PX] --out FILE.png
//! twolinks bench [--quick]
//! ```
//! Bad input exits with status 2 and one line on stderr naming the flag and the reason.

mod bench;
mod icon;
mod output;
mod simulate_args;

use std::io::Write;
use std::process::ExitCode;

const USAGE: &str = "\
usage: twolinks simulate [--params FILE.json] [--state θa,θb,ωa,ωb] [--duration T]
                         [--method dop853|dopri5|rk4|gl4] [--rtol R] [--atol A] [--dt H]
                         [--samples N] [--format csv|json]
       twolinks icon [--params FILE.json] [--state θa,θb,ωa,ωb] [--duration T] [--size PX]
                     --out FILE.png
       twolinks bench [--quick]

simulate   integrates the seed notebook's double pendulum and prints N samples evenly spaced
           over [0, T], both ends included. With no flags: the seed's scenario (its constants,
           44°/44° at rest, g = (0, -9.8), 1.75 s, 101 samples, dop853 at rtol = atol = 1e-12).
           --params   JSON object with any of l_a l_b m_a m_b I_a I_b x_a x_b x_p g_x g_y
                      (SI units); a missing key takes the seed's value
           --state    initial θa,θb,ωa,ωb in rad and rad/s, angles from +x counter-clockwise
           --rtol --atol  tolerances of dop853 and dopri5 (default 1e-12 each)
           --dt       largest step of rk4 and gl4, s (default 1e-4)
icon       renders the seed notebook's icon figure (the link ends' paths over a starfield,
           ±0.4 m) to a square PNG, natively and offscreen; --size default 1024, --duration
           default 1.75 s, markers at the seed's RK45 (rtol 1e-9) steps
bench      measures the core on this machine and prints the figures (--quick: shorter runs)";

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
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("simulate") => simulate_args::parse(&args[1..]).and_then(|run| {
            let text = run.execute()?;
            write_stdout(&text);
            Ok(())
        }),
        Some("icon") => icon::parse(&args[1..]).and_then(|run| {
            let summary = run.execute()?;
            write_stdout(&format!("{summary}\n"));
            Ok(())
        }),
        Some("bench") => bench::run(&args[1..]),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(CliError::new(
            other,
            "unknown command (expected simulate, icon or bench; see --help)",
        )),
        None => Err(CliError::new(
            "command",
            "missing command (expected simulate, icon or bench; see --help)",
        )),
    };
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
