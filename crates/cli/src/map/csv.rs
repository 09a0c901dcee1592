//! The map as CSV, `i,j,theta_a0,theta_b0,flip_time`, one line per pixel in increasing j, then
//! i; a Lyapunov map adds `lyapunov_per_s`, λ_T in s⁻¹. The angles are the seed's absolute θ
//! (rad), so a line can be integrated as it is; the flip time is in s, empty for none within T
//! (not yet, or never). A tile's CSV starts with the comment line of its run ([`super::run`]);
//! a whole map's starts with the header.

use super::run::Quantity;
use super::{MapRow, Output};
use crate::CliError;
use twolinks_colour::FlipState;

/// The CSV's header for a map of `quantity`.
pub fn header(quantity: Quantity) -> &'static str {
    match quantity {
        Quantity::Flip => "i,j,theta_a0,theta_b0,flip_time",
        Quantity::Lyapunov => "i,j,theta_a0,theta_b0,flip_time,lyapunov_per_s",
    }
}

/// Writes rows as they come (in increasing j).
pub struct CsvWriter {
    out: Output,
    quantity: Quantity,
    line: String,
}

impl CsvWriter {
    /// Starts the file: `comment` (a tile's run line) if any, then the header of `quantity`.
    pub fn new(
        mut out: Output,
        comment: Option<&str>,
        quantity: Quantity,
    ) -> Result<Self, CliError> {
        if let Some(comment) = comment {
            out.write(format!("{comment}\n").as_bytes())?;
        }
        out.write(format!("{}\n", header(quantity)).as_bytes())?;
        Ok(Self {
            out,
            quantity,
            line: String::new(),
        })
    }

    /// One row's lines.
    pub fn row(&mut self, row: &MapRow) -> Result<(), CliError> {
        use std::fmt::Write as _;
        self.line.clear();
        for cell in &row.cells {
            // Writing to a String cannot fail.
            let _ = write!(
                self.line,
                "{},{},{:?},{:?},",
                cell.i, row.j, cell.theta_a0, row.theta_b0
            );
            if let FlipState::At(t) = cell.flip {
                let _ = write!(self.line, "{t:?}");
            }
            if self.quantity == Quantity::Lyapunov {
                self.line.push(',');
                if let Some(lambda) = cell.lyapunov_per_sec {
                    let _ = write!(self.line, "{lambda:?}");
                }
            }
            self.line.push('\n');
        }
        self.out.write(self.line.as_bytes())
    }

    /// Flushes the file.
    pub fn finish(self) -> Result<(), CliError> {
        self.out.finish()
    }
}

/// One CSV line read back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CsvPixel {
    /// Column.
    pub i: usize,
    /// Row.
    pub j: usize,
    /// θa₀, rad.
    pub theta_a0: f64,
    /// θb₀, rad.
    pub theta_b0: f64,
    /// The flip time within T, s.
    pub flip_secs: Option<f64>,
    /// λ_T, s⁻¹ (a Lyapunov map's).
    pub lyapunov_per_sec: Option<f64>,
}

/// One line of a `quantity` map's CSV read back; `None` if it is not one.
pub fn parse_line(line: &str, quantity: Quantity) -> Option<CsvPixel> {
    let mut fields = line.split(',');
    let i = fields.next()?.parse().ok()?;
    let j = fields.next()?.parse().ok()?;
    let theta_a0 = fields.next()?.parse().ok()?;
    let theta_b0 = fields.next()?.parse().ok()?;
    let flip_secs = optional_finite(fields.next()?)?;
    let lyapunov_per_sec = match quantity {
        Quantity::Flip => None,
        Quantity::Lyapunov => optional_finite(fields.next()?)?,
    };
    if fields.next().is_some() {
        return None;
    }
    Some(CsvPixel {
        i,
        j,
        theta_a0,
        theta_b0,
        flip_secs,
        lyapunov_per_sec,
    })
}

/// An empty field as `Some(None)`, a finite number as `Some(Some(x))`, anything else `None`.
fn optional_finite(field: &str) -> Option<Option<f64>> {
    if field.is_empty() {
        return Some(None);
    }
    field.parse().ok().filter(|x: &f64| x.is_finite()).map(Some)
}
