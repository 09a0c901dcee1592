//! The CSV and JSON that `simulate` prints. Floats are written as the shortest decimal that
//! parses back to the same `f64`.

use std::fmt::Write;
use twolinks_core::integrate::{Method, MethodSettings};
use twolinks_core::{Model, Params, State};

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Header line, then one line per sample.
    Csv,
    /// One object with the run's settings and its samples.
    Json,
}

/// The CSV columns, also the JSON keys of each sample.
pub use twolinks_core::TRAJECTORY_COLUMNS as COLUMNS;

/// One output row: t, the state, E, then a′ and b′.
pub struct Sample([f64; 10]);

impl Sample {
    pub fn new(model: &Model, t_secs: f64, x: &State) -> Self {
        Self(twolinks_core::trajectory_row(model, t_secs, x))
    }
}

pub fn csv(samples: &[Sample]) -> String {
    let mut text = COLUMNS.join(",");
    text.push('\n');
    for Sample(row) in samples {
        for (index, value) in row.iter().enumerate() {
            if index > 0 {
                text.push(',');
            }
            // `{:?}` is Rust's shortest round-trip form (exponent only for very small or large).
            let _ = write!(text, "{value:?}");
        }
        text.push('\n');
    }
    text
}

pub fn json(
    method: Method,
    params: &Params,
    state: &State,
    duration_secs: f64,
    settings: &MethodSettings,
    samples: &[Sample],
) -> String {
    let rows: Vec<serde_json::Map<String, serde_json::Value>> = samples
        .iter()
        .map(|Sample(row)| {
            COLUMNS
                .iter()
                .zip(row)
                .map(|(key, value)| ((*key).to_owned(), (*value).into()))
                .collect()
        })
        .collect();
    let mut document = serde_json::json!({
        "method": method.name(),
        "params": params,
        "state": state,
        "duration": duration_secs,
        "samples": rows,
    });
    match *settings {
        MethodSettings::Fixed { dt_secs, .. } => document["dt"] = dt_secs.into(),
        MethodSettings::Dopri5(tolerances) | MethodSettings::Dop853(tolerances) => {
            document["rtol"] = tolerances.rtol.into();
            document["atol"] = tolerances.atol.into();
        }
    }
    let mut text = document.to_string();
    text.push('\n');
    text
}
