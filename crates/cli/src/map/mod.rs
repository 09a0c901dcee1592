//! `twolinks map`: the flip-time map. Every pixel is a start at rest, `θa₀` along the columns
//! and `θb₀` along the rows, integrated by RK4 until a link first passes over its pivot.
//!
//! Column `i` starts at `θa₀ = −π + (i + ½)·2π/N`, row `j` at `θb₀ = −π + (j + ½)·2π/N`.
//! Pixels the energy bound rules out are not integrated. The rows run in parallel.

use crate::CliError;
use crate::args::{number, positive_or};
use clap::Args;
use clap::builder::{OsStringValueParser, TypedValueParser};
use indicatif::ProgressBar;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::PathBuf;
use twolinks_colour::flip_time_srgb8;
use twolinks_core::ensemble::{Ensemble, MapGrid, MapWindow, image_row};
use twolinks_core::{Model, State};

/// The largest `--size`: 4096² pixels of 10 s is already hours of one core.
pub const MAX_SIZE: usize = 4096;
const DEFAULT_DURATION_SECS: f64 = 10.0;
const DT_SECS: f64 = 1e-3;
/// The CSV's header.
pub const HEADER: &str = "i,j,theta_a0,theta_b0,flip_time";

/// `twolinks map`'s flags as given, each checked by [`MapArgs::check`].
#[derive(Args)]
pub struct MapArgs {
    /// Pixels along each side, 1 to 4096
    #[arg(long = "size", value_name = "N", allow_hyphen_values = true)]
    size: Option<String>,
    /// Seconds simulated per pixel, T > 0 [default: 10]
    #[arg(long = "duration", value_name = "T", allow_hyphen_values = true)]
    duration_secs: Option<String>,
    /// The model's parameters as a JSON object [default: the seed's]
    #[arg(long, value_name = "FILE.json", allow_hyphen_values = true)]
    params: Option<String>,
    /// Gravity, m/s² [default: the parameters' g_x, g_y]
    #[arg(long, value_name = "GX,GY", allow_hyphen_values = true)]
    gravity: Option<String>,
    /// Output format, png or csv [default: png]
    #[arg(long, value_name = "png|csv")]
    format: Option<String>,
    /// Compute only tile (I, J) of K×K tiles (CSV only)
    #[arg(long, value_name = "I,J,K")]
    tile: Option<String>,
    /// Stitch tile CSVs into one map instead of computing
    #[arg(long, value_name = "TILE.csv", num_args = 1..)]
    join: Vec<String>,
    /// Where to write the map (required)
    #[arg(
        long,
        value_name = "FILE",
        allow_hyphen_values = true,
        value_parser = OsStringValueParser::new().map(PathBuf::from)
    )]
    out: Option<PathBuf>,
}

#[derive(Clone, Copy, PartialEq)]
enum Format {
    Png,
    Csv,
}

/// One pixel: its grid indices, start angles and first flip time (s) if within T.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pixel {
    i: usize,
    j: usize,
    theta_a0: f64,
    theta_b0: f64,
    flip_time_secs: Option<f64>,
}

impl MapArgs {
    /// Checks every flag, then computes (or joins) and writes the map; returns a summary line.
    pub fn run(&self) -> Result<String, CliError> {
        let out = self
            .out
            .clone()
            .ok_or_else(|| CliError::new("--out", "required (the file to write)"))?;
        let format = match self.format.as_deref() {
            None | Some("png") => Format::Png,
            Some("csv") => Format::Csv,
            Some(other) => {
                return Err(CliError::new(
                    "--format",
                    format!("expected png or csv (got {other})"),
                ));
            }
        };
        let duration_secs = positive_or(
            "--duration",
            self.duration_secs.as_deref(),
            DEFAULT_DURATION_SECS,
        )?;
        if !self.join.is_empty() {
            for (flag, given) in [
                ("--size", self.size.is_some()),
                ("--tile", self.tile.is_some()),
                ("--params", self.params.is_some()),
                ("--gravity", self.gravity.is_some()),
            ] {
                if given {
                    return Err(CliError::new(flag, "cannot be combined with --join"));
                }
            }
            let (size, pixels) = join(&self.join)?;
            write(&out, format, size, duration_secs, &pixels)?;
            return Ok(format!(
                "joined {} tiles into a {size}x{size} map",
                self.join.len()
            ));
        }
        let size = self
            .size
            .as_deref()
            .ok_or_else(|| CliError::new("--size", "required (pixels along each side)"))?;
        let size = size
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (1..=MAX_SIZE).contains(n))
            .ok_or_else(|| {
                CliError::new(
                    "--size",
                    format!("must be a whole number from 1 to {MAX_SIZE} (got {size})"),
                )
            })?;
        let mut params = crate::args::read_params_or_seed(self.params.as_deref())?;
        if let Some(text) = self.gravity.as_deref() {
            let parts: Vec<&str> = text.split(',').collect();
            let [g_x, g_y] = parts.as_slice() else {
                return Err(CliError::new(
                    "--gravity",
                    format!(
                        "expected 2 comma-separated numbers GX,GY (got {})",
                        parts.len()
                    ),
                ));
            };
            params.g_x = number("--gravity", g_x)?;
            params.g_y = number("--gravity", g_y)?;
        }
        let model = Model::new(params).map_err(|error| CliError::new("--params", error))?;
        let tile = self
            .tile
            .as_deref()
            .map(|text| parse_tile(text, size))
            .transpose()?;
        if tile.is_some() && format != Format::Csv {
            return Err(CliError::new(
                "--tile",
                "needs --format csv (tiles are joined with --join)",
            ));
        }
        let (columns, rows) = tile.unwrap_or((0..size, 0..size));
        let pixels = compute(&model, size, duration_secs, columns, rows);
        write(&out, format, size, duration_secs, &pixels)?;
        let flipped = pixels.iter().filter(|p| p.flip_time_secs.is_some()).count();
        Ok(format!(
            "{} pixels, {flipped} flip within {duration_secs} s",
            pixels.len()
        ))
    }
}

/// `I,J,K`: the column and row ranges of tile (I, J) of K×K.
fn parse_tile(
    text: &str,
    size: usize,
) -> Result<(std::ops::Range<usize>, std::ops::Range<usize>), CliError> {
    let parts: Option<Vec<usize>> = text.split(',').map(|p| p.trim().parse().ok()).collect();
    let Some([i, j, k]) = parts
        .as_deref()
        .and_then(|p| <[usize; 3]>::try_from(p).ok())
    else {
        return Err(CliError::new(
            "--tile",
            format!("expected 3 whole numbers I,J,K (got {text})"),
        ));
    };
    if k == 0 || k > size || i >= k || j >= k {
        return Err(CliError::new(
            "--tile",
            format!("needs 1 <= K <= --size and I, J < K (got {text})"),
        ));
    }
    let range = |t: usize| (t * size / k)..((t + 1) * size / k);
    Ok((range(i), range(j)))
}

/// Integrates every pixel of the given columns and rows, each row an ensemble, rows in parallel.
fn compute(
    model: &Model,
    size: usize,
    duration_secs: f64,
    columns: std::ops::Range<usize>,
    rows: std::ops::Range<usize>,
) -> Vec<Pixel> {
    // The size was checked against MAX_SIZE; the full window is valid.
    let Ok(grid) = MapGrid::new(size, MapWindow::FULL, 1..=MAX_SIZE) else {
        return Vec::new();
    };
    let progress = std::io::stderr()
        .is_terminal()
        .then(|| ProgressBar::new(rows.len() as u64));
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // T/dt, positive, checked
    let steps = (duration_secs / DT_SECS).ceil() as u64;
    let rows: Vec<Vec<Pixel>> = rows
        .into_par_iter()
        .map(|j| {
            let starts: Vec<State> = columns.clone().map(|i| grid.start(i, j)).collect();
            let row = flip_times(model, &starts, steps, duration_secs);
            if let Some(bar) = &progress {
                bar.inc(1);
            }
            columns
                .clone()
                .zip(starts.iter().zip(row))
                .map(|(i, (start, flip_time_secs))| Pixel {
                    i,
                    j,
                    theta_a0: start[0],
                    theta_b0: start[1],
                    flip_time_secs,
                })
                .collect()
        })
        .collect();
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    rows.into_iter().flatten().collect()
}

/// First flip times within `duration_secs` of `starts`, by `steps` RK4 steps of 1 ms.
fn flip_times(model: &Model, starts: &[State], steps: u64, duration_secs: f64) -> Vec<Option<f64>> {
    let Ok(mut ensemble) = Ensemble::new(*model, starts, DT_SECS) else {
        // The grid's starts are finite by construction.
        return vec![None; starts.len()];
    };
    ensemble.retire_unreachable();
    for _ in 0..steps {
        if ensemble.live().is_empty() {
            break;
        }
        ensemble.step();
        ensemble.retire_flipped();
    }
    ensemble
        .flips()
        .iter()
        .map(|flip| flip.map(|f| f.time_secs).filter(|&t| t <= duration_secs))
        .collect()
}

fn csv(pixels: &[Pixel]) -> String {
    let mut text = String::with_capacity(48 * (pixels.len() + 1));
    text.push_str(HEADER);
    text.push('\n');
    for p in pixels {
        let flip = p
            .flip_time_secs
            .map(|t| format!("{t:?}"))
            .unwrap_or_default();
        text.push_str(&format!(
            "{},{},{:?},{:?},{flip}\n",
            p.i, p.j, p.theta_a0, p.theta_b0
        ));
    }
    text
}

/// The map as an RGB PNG: column i left to right, row j bottom to top (θb₀ up, the CPU map's
/// `image_row`), flip time over [0, T] on viridis, black where no flip: the page's colouring
/// (twolinks-colour, as `FlipMap::colour`).
fn png_bytes(size: usize, duration_secs: f64, pixels: &[Pixel]) -> Result<Vec<u8>, String> {
    let mut rgb = vec![0_u8; 3 * size * size];
    for p in pixels {
        let offset = 3 * (image_row(size, p.j) * size + p.i);
        rgb[offset..offset + 3].copy_from_slice(&flip_time_srgb8(p.flip_time_secs, duration_secs));
    }
    let side = u32::try_from(size).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, side, side);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&rgb).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(bytes)
}

fn write(
    out: &PathBuf,
    format: Format,
    size: usize,
    duration_secs: f64,
    pixels: &[Pixel],
) -> Result<(), CliError> {
    let subject = format!("--out {}", out.display());
    let bytes = match format {
        Format::Csv => csv(pixels).into_bytes(),
        Format::Png => {
            png_bytes(size, duration_secs, pixels).map_err(|e| CliError::new(&subject, e))?
        }
    };
    std::fs::write(out, bytes).map_err(|error| CliError::new(&subject, error))
}

/// Reads tile CSVs and checks they cover an N×N grid exactly once; returns N and the pixels.
fn join(paths: &[String]) -> Result<(usize, Vec<Pixel>), CliError> {
    let mut pixels: BTreeMap<(usize, usize), Pixel> = BTreeMap::new();
    for path in paths {
        let subject = format!("--join {path}");
        let text = std::fs::read_to_string(path).map_err(|e| CliError::new(&subject, e))?;
        let mut lines = text.lines();
        if lines.next() != Some(HEADER) {
            return Err(CliError::new(
                &subject,
                format!("expected the header {HEADER}"),
            ));
        }
        for (n, line) in lines.enumerate() {
            let bad = || {
                CliError::new(
                    &subject,
                    format!("line {}: expected i,j,theta_a0,theta_b0,flip_time", n + 2),
                )
            };
            let fields: Vec<&str> = line.split(',').collect();
            let [i, j, a, b, t] = fields.as_slice() else {
                return Err(bad());
            };
            let flip_time_secs = if t.is_empty() {
                None
            } else {
                Some(t.parse().map_err(|_| bad())?)
            };
            let pixel = Pixel {
                i: i.parse().map_err(|_| bad())?,
                j: j.parse().map_err(|_| bad())?,
                theta_a0: a.parse().map_err(|_| bad())?,
                theta_b0: b.parse().map_err(|_| bad())?,
                flip_time_secs,
            };
            if pixels.insert((pixel.j, pixel.i), pixel).is_some() {
                return Err(CliError::new(
                    &subject,
                    format!("pixel ({}, {}) is in more than one tile", pixel.i, pixel.j),
                ));
            }
        }
    }
    let size = pixels.keys().map(|&(j, i)| i.max(j) + 1).max().unwrap_or(0);
    if size == 0 || size > MAX_SIZE {
        return Err(CliError::new(
            "--join",
            format!("the tiles hold no map of 1 to {MAX_SIZE} pixels a side"),
        ));
    }
    for j in 0..size {
        for i in 0..size {
            if !pixels.contains_key(&(j, i)) {
                return Err(CliError::new(
                    "--join",
                    format!("pixel ({i}, {j}) of the {size}x{size} map is in no tile"),
                ));
            }
        }
    }
    Ok((size, pixels.into_values().collect()))
}
