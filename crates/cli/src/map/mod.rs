//! `twolinks map`: the flip-time map, or the finite-time Lyapunov map. Every pixel is a start
//! at rest, integrated by RK4 at 1 ms until a link first passes over its pivot (`--quantity
//! flip`), or over all of T with a tangent vector beside it for its `λ_T` (`--quantity
//! lyapunov`, the core's `Ensemble::with_tangents`), its flip time noted on the way.
//!
//! Both start angles are measured from the downward direction of the gravity in force, so the
//! rest pose (both links hanging) is the middle of the map: column `i` starts at
//! `φa₀ = −π + (i + ½)·2π/N` from down, row `j` at `φb₀ = −π + (j + ½)·2π/N`; the CSV writes
//! them as the seed's absolute angles `θ = δ + φ`, `δ = atan2(g_y, g_x)`. Pixels the energy
//! bound rules out are not integrated ("never") in a flip map; those with no flip within T are
//! "not yet".
//!
//! The modules: [`compute`] the pixels, [`csv`], [`png`] and [`svg`] (with [`legend`] laid out
//! in [`crate::font`]) the outputs, [`tiles`] the zoomable pyramid, [`run`] what made a map, [`join`]
//! the tiles stitched.

pub mod compute;
mod csv;
mod join;
pub(crate) mod legend;
pub(crate) mod plotting;
mod png;
pub mod run;
mod svg;
mod tiles;

use crate::CliError;
use crate::args::{number, numbers, positive, whole_number_in};
use clap::Args;
use clap::builder::{OsStringValueParser, TypedValueParser};
use join::JoinedTiles;
use legend::Canvas;
use run::{MapRunSpec, Quantity, Tile};
use std::io::{BufWriter, Write};
use std::ops::Range;
use std::path::{Path, PathBuf};
use twolinks_colour::FlipState;

/// The largest map: tiled, 65536² pixels (2^32, as many as u32 pixel counts hold).
pub const MAX_SIZE: usize = 65536;
/// The most pixels one process computes: a tile of 4096², already hours of one core at 10 s.
pub const MAX_JOB_PIXELS: usize = 4096 * 4096;
/// The side of the largest map one process computes whole.
pub const MAX_JOB_SIDE: usize = 4096;
const DEFAULT_DURATION_SECS: f64 = 10.0;

/// `twolinks map`'s flags, each value parsed; [`MapArgs::run`] checks them together.
#[derive(Args)]
pub struct MapArgs {
    /// What the pixels show [default: flip]: flip (the first flip time; the energy bound's
    /// pixels are not integrated) or lyapunov (the finite-time Lyapunov exponent λ_T over T,
    /// s⁻¹, every pixel integrated; the CSV adds a lyapunov_per_s column and still fills
    /// flip_time, and the pictures are coloured by λ_T)
    #[arg(long, value_name = "flip|lyapunov")]
    quantity: Option<Quantity>,
    /// Pixels along each side, 1 to 4096, or up to 65536 with --tile
    #[arg(
        long = "size",
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = whole_number_in("whole number", 1, MAX_SIZE)
    )]
    size: Option<usize>,
    /// Seconds simulated per pixel, T > 0 [default: 10]
    #[arg(
        long = "duration",
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = positive
    )]
    duration_secs: Option<f64>,
    /// The model's parameters as a JSON object [default: the seed's]
    #[arg(long, value_name = "FILE.json", allow_hyphen_values = true)]
    params: Option<PathBuf>,
    /// Gravity, m/s² [default: the parameters' g_x, g_y]
    #[arg(long, value_name = "GX,GY", allow_hyphen_values = true, value_parser = gravity)]
    gravity: Option<[f64; 2]>,
    /// Output format [default: png]: png (the map, one pixel a cell, with its axes and colour
    /// bar, their text 1.6 % of the map's side and never under 12 px, so a big map seen whole
    /// reads like a small one), svg (the same figure as vector graphics, the map's pixels
    /// inside it), csv, or tiles (a folder of 256-px tiles z/x/y.png and a legend.png)
    #[arg(long, value_name = "png|svg|csv|tiles")]
    format: Option<Format>,
    /// PNG: only the map's pixels, one per cell, no axes or legend
    #[arg(long)]
    bare: bool,
    /// Compute only tile (I, J) of K×K, from zero, K at most N (CSV only)
    #[arg(long, value_name = "I,J,K", value_parser = tile)]
    tile: Option<Tile>,
    /// Stitch tile CSVs into one map instead of computing (their run comes from the tiles)
    #[arg(long, value_name = "TILE.csv", num_args = 1..)]
    join: Vec<PathBuf>,
    /// Where to write the map (a folder for --format tiles; required)
    #[arg(
        long,
        value_name = "FILE",
        allow_hyphen_values = true,
        value_parser = OsStringValueParser::new().map(PathBuf::from)
    )]
    out: Option<PathBuf>,
}

/// `--format`.
#[derive(Clone, Copy, PartialEq, clap::ValueEnum)]
enum Format {
    Png,
    Svg,
    Csv,
    Tiles,
}

/// The order rows are needed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowOrder {
    /// Increasing j (θb₀ up): the CSV.
    BottomFirst,
    /// Decreasing j: an image, from its top.
    TopFirst,
}

/// One pixel of a row: its column, its θa₀ (rad, absolute) and what it knows of its flip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// Column, from zero.
    pub i: usize,
    /// θa₀ = δ + φa₀, rad.
    pub theta_a0: f64,
    /// Its first flip within T, or not yet, or never.
    pub flip: FlipState,
    /// Its finite-time Lyapunov exponent λ_T, s⁻¹, in a Lyapunov map.
    pub lyapunov_per_sec: Option<f64>,
}

/// How a run's pixels are coloured: flip times on viridis by their logarithm ("not yet" grey,
/// "never" black), or λ_T on viridis, linear from 0 to the run's top.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelColours {
    quantity: Quantity,
    duration_secs: f64,
    lyapunov_top_per_sec: f64,
}

impl PixelColours {
    /// The colouring of `run`'s pixels.
    pub fn of(run: &MapRunSpec) -> Self {
        Self {
            quantity: run.quantity,
            duration_secs: run.duration_secs,
            lyapunov_top_per_sec: run.lyapunov_top_per_sec(),
        }
    }

    /// One pixel's colour, sRGB.
    pub fn srgb8(&self, cell: &Cell) -> [u8; 3] {
        match self.quantity {
            Quantity::Flip => twolinks_colour::flip_time_srgb8(cell.flip, self.duration_secs),
            Quantity::Lyapunov => {
                twolinks_colour::lyapunov_srgb8(cell.lyapunov_per_sec, self.lyapunov_top_per_sec)
            }
        }
    }
}

/// One row of a map (or of a tile's columns).
#[derive(Clone, Debug, PartialEq)]
pub struct MapRow {
    /// Row, from zero (θb₀ increases with j).
    pub j: usize,
    /// θb₀ = δ + φb₀, rad.
    pub theta_b0: f64,
    /// Its pixels, in increasing i.
    pub cells: Vec<Cell>,
}

/// A file being written, named in its errors by `--out PATH`.
pub struct Output {
    subject: String,
    writer: BufWriter<std::fs::File>,
}

impl Output {
    /// Creates (or truncates) `path`.
    pub fn create(path: &Path) -> Result<Self, CliError> {
        let subject = format!("--out {}", path.display());
        let file = std::fs::File::create(path).map_err(|e| CliError::new(&subject, e))?;
        Ok(Self {
            subject,
            writer: BufWriter::with_capacity(1 << 20, file),
        })
    }

    /// `--out PATH`.
    pub fn subject(&self) -> &str {
        &self.subject
    }

    /// Writes all of `bytes`.
    pub fn write(&mut self, bytes: &[u8]) -> Result<(), CliError> {
        self.writer
            .write_all(bytes)
            .map_err(|e| CliError::new(&self.subject, e))
    }

    /// Flushes what is buffered.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.writer
            .flush()
            .map_err(|e| CliError::new(&self.subject, e))
    }
}

impl Write for Output {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        self.writer.write(bytes)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.writer.flush()
    }
}

/// Where the rows come from: computed here, or read from tiles.
enum Source {
    Compute {
        run: MapRunSpec,
        columns: Range<usize>,
        rows: Range<usize>,
    },
    Join(JoinedTiles),
}

impl Source {
    fn run(&self) -> &MapRunSpec {
        match self {
            Self::Compute { run, .. } => run,
            Self::Join(tiles) => &tiles.run,
        }
    }

    fn for_each_row(
        &self,
        order: RowOrder,
        sink: &mut dyn FnMut(MapRow) -> Result<(), CliError>,
    ) -> Result<(), CliError> {
        match self {
            Self::Compute { run, columns, rows } => {
                compute::compute(run, columns.clone(), rows.clone(), order, sink)
            }
            Self::Join(tiles) => tiles.for_each_row(order, sink),
        }
    }
}

impl MapArgs {
    /// Checks every flag, then computes (or joins) and writes the map; returns a summary line.
    pub fn run(&self) -> Result<String, CliError> {
        let out = self
            .out
            .clone()
            .ok_or_else(|| CliError::new("--out", "required (the file to write)"))?;
        let format = self.format.unwrap_or(Format::Png);
        if self.bare && format != Format::Png {
            return Err(CliError::new("--bare", "needs --format png"));
        }
        let (source, tile) = if self.join.is_empty() {
            self.computed()?
        } else {
            for (flag, given) in [
                ("--size", self.size.is_some()),
                ("--quantity", self.quantity.is_some()),
                ("--tile", self.tile.is_some()),
                ("--duration", self.duration_secs.is_some()),
                ("--params", self.params.is_some()),
                ("--gravity", self.gravity.is_some()),
            ] {
                if given {
                    return Err(CliError::new(
                        flag,
                        "cannot be combined with --join (the tiles say how they were made)",
                    ));
                }
            }
            (Source::Join(JoinedTiles::open(&self.join)?), None)
        };
        if tile.is_some() && format != Format::Csv {
            return Err(CliError::new(
                "--tile",
                "needs --format csv (tiles are joined with --join)",
            ));
        }
        let run = *source.run();
        let (mut pixels, mut flipped) = (0_usize, 0_usize);
        let mut lambda_range_per_sec = [f64::INFINITY, f64::NEG_INFINITY];
        let mut count = |row: &MapRow| {
            pixels += row.cells.len();
            flipped += row
                .cells
                .iter()
                .filter(|c| matches!(c.flip, FlipState::At(_)))
                .count();
            for lambda in row.cells.iter().filter_map(|c| c.lyapunov_per_sec) {
                lambda_range_per_sec[0] = lambda_range_per_sec[0].min(lambda);
                lambda_range_per_sec[1] = lambda_range_per_sec[1].max(lambda);
            }
        };
        match format {
            Format::Csv => {
                let comment = tile.map(|tile| run.comment_line(tile));
                let mut writer =
                    csv::CsvWriter::new(Output::create(&out)?, comment.as_deref(), run.quantity)?;
                source.for_each_row(RowOrder::BottomFirst, &mut |row| {
                    count(&row);
                    writer.row(&row)
                })?;
                writer.finish()?;
            }
            Format::Png => {
                let canvas = if self.bare {
                    Canvas::bare(run.size)
                } else {
                    let tau = run.model().ok().and_then(|m| m.swing_time_secs());
                    Canvas::with_legend(&run, tau)
                };
                let mut writer =
                    png::PngWriter::new(Output::create(&out)?, canvas, PixelColours::of(&run))?;
                source.for_each_row(RowOrder::TopFirst, &mut |row| {
                    count(&row);
                    writer.map_row(&row)
                })?;
                writer.finish()?;
            }
            Format::Svg => {
                let tau = run.model().ok().and_then(|m| m.swing_time_secs());
                let canvas = Canvas::with_legend(&run, tau);
                let mut writer = svg::SvgWriter::new(Output::create(&out)?, &canvas, &run)?;
                source.for_each_row(RowOrder::TopFirst, &mut |row| {
                    count(&row);
                    writer.map_row(&row)
                })?;
                writer.finish()?;
            }
            Format::Tiles => {
                let mut writer = tiles::TileWriter::new(&out, run.size, PixelColours::of(&run))?;
                source.for_each_row(RowOrder::TopFirst, &mut |row| {
                    count(&row);
                    writer.map_row(&row)
                })?;
                writer.finish()?;
                let tau = run.model().ok().and_then(|m| m.swing_time_secs());
                let legend = Canvas::legend_only(&run, tau);
                let writer = png::PngWriter::new(
                    Output::create(&out.join("legend.png"))?,
                    legend,
                    PixelColours::of(&run),
                )?;
                writer.finish()?;
            }
        }
        let lambdas = match run.quantity {
            Quantity::Flip => String::new(),
            Quantity::Lyapunov => format!(
                ", λ_T from {:.3} to {:.3} s⁻¹",
                lambda_range_per_sec[0], lambda_range_per_sec[1]
            ),
        };
        let summary = match source {
            Source::Join(_) => format!(
                "joined {} tiles into a {size}x{size} map, {flipped} flip within {} s{lambdas}",
                self.join.len(),
                run.duration_secs,
                size = run.size
            ),
            Source::Compute { .. } => format!(
                "{pixels} pixels, {flipped} flip within {} s{lambdas}",
                run.duration_secs
            ),
        };
        Ok(summary)
    }

    /// The run and the part of it to compute, from the flags.
    fn computed(&self) -> Result<(Source, Option<Tile>), CliError> {
        let duration_secs = self.duration_secs.unwrap_or(DEFAULT_DURATION_SECS);
        let size = self
            .size
            .ok_or_else(|| CliError::new("--size", "required (pixels along each side)"))?;
        let mut params = crate::args::read_params_or_seed(self.params.as_deref())?;
        if let Some([g_x, g_y]) = self.gravity {
            params.g_x = g_x;
            params.g_y = g_y;
        }
        twolinks_core::Model::new(params).map_err(|error| CliError::new("--params", error))?;
        let tile = self.tile;
        if let Some(Tile { i, j, k }) = tile
            && (k == 0 || k > size || i >= k || j >= k)
        {
            return Err(CliError::new(
                "--tile",
                format!("needs 1 <= K <= --size and I, J < K (got {i},{j},{k})"),
            ));
        }
        let (columns, rows) = tile.map_or((0..size, 0..size), |tile| {
            (tile.columns(size), tile.rows(size))
        });
        if columns.len() * rows.len() > MAX_JOB_PIXELS {
            let flag = if tile.is_some() { "--tile" } else { "--size" };
            return Err(CliError::new(
                flag,
                format!(
                    "one job computes at most {MAX_JOB_SIDE}x{MAX_JOB_SIDE} pixels (this is {}x{}); split the map with --tile I,J,K, K >= {}",
                    columns.len(),
                    rows.len(),
                    size.div_ceil(MAX_JOB_SIDE)
                ),
            ));
        }
        let run = MapRunSpec {
            quantity: self.quantity.unwrap_or(Quantity::Flip),
            size,
            duration_secs,
            params,
        };
        Ok((Source::Compute { run, columns, rows }, tile))
    }
}

/// `--gravity GX,GY`, m/s².
pub fn gravity(text: &str) -> Result<[f64; 2], String> {
    numbers::<2>(text, "GX,GY", number)
}

/// `--tile I,J,K`: tile (I, J) of K×K, each from zero (that K is at most the map's size is
/// checked with `--size`).
fn tile(text: &str) -> Result<Tile, String> {
    let parts: Option<Vec<usize>> = text.split(',').map(|p| p.trim().parse().ok()).collect();
    let Some([i, j, k]) = parts
        .as_deref()
        .and_then(|p| <[usize; 3]>::try_from(p).ok())
    else {
        return Err(format!("expected 3 whole numbers I,J,K (got {text})"));
    };
    Ok(Tile { i, j, k })
}
