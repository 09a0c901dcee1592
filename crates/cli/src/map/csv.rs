//! The map as CSV, `i,j,theta_a0,theta_b0,flip_time`, one line per pixel in increasing j, then
//! i. The angles are the seed's absolute θ (rad), so a line can be integrated as it is; the
//! flip time is in s, empty for none within T (not yet, or never). A tile's CSV starts with the
//! comment line of its run ([`super::run`]); a whole map's starts with the header.

use super::{MapRow, Output};
use crate::CliError;
use twolinks_colour::FlipState;

/// The CSV's header.
pub const HEADER: &str = "i,j,theta_a0,theta_b0,flip_time";

/// Writes rows as they come (in increasing j).
pub struct CsvWriter {
    out: Output,
    line: String,
}

impl CsvWriter {
    /// Starts the file: `comment` (a tile's run line) if any, then the header.
    pub fn new(mut out: Output, comment: Option<&str>) -> Result<Self, CliError> {
        if let Some(comment) = comment {
            out.write(format!("{comment}\n").as_bytes())?;
        }
        out.write(format!("{HEADER}\n").as_bytes())?;
        Ok(Self {
            out,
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
            self.line.push('\n');
        }
        self.out.write(self.line.as_bytes())
    }

    /// Flushes the file.
    pub fn finish(self) -> Result<(), CliError> {
        self.out.finish()
    }
}

/// One CSV line read back: `(i, j, θa₀, θb₀, flip time)`; `None` if it is not one.
pub fn parse_line(line: &str) -> Option<(usize, usize, f64, f64, Option<f64>)> {
    let mut fields = line.split(',');
    let i = fields.next()?.parse().ok()?;
    let j = fields.next()?.parse().ok()?;
    let theta_a0 = fields.next()?.parse().ok()?;
    let theta_b0 = fields.next()?.parse().ok()?;
    let flip = fields.next()?;
    if fields.next().is_some() {
        return None;
    }
    let flip = if flip.is_empty() {
        None
    } else {
        Some(flip.parse().ok().filter(|t: &f64| t.is_finite())?)
    };
    Some((i, j, theta_a0, theta_b0, flip))
}
