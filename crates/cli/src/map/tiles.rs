//! `--format tiles`: the map as a zoomable pyramid of 256-px PNG tiles, `OUT/z/x/y.png` with
//! y from the top (the layout Leaflet's `L.tileLayer('{z}/{x}/{y}.png')` and OpenSeadragon
//! read), `legend.png` beside them and `tiles.json` saying the size and the zooms. At the
//! deepest zoom one tile pixel is one map cell; each zoom out halves the picture, a pixel the
//! mean of four. Tiles are RGBA: outside the map they are transparent. Rows arrive from the
//! top, and each zoom holds one band of 256 rows, so memory is about 2 × 256 rows of the map's
//! width (4 bytes a pixel), never the map.

use super::png::row_rgb;
use super::{MapRow, Output, PixelColours};
use crate::CliError;
use std::path::{Path, PathBuf};

/// Tile side, px.
pub const TILE_PX: usize = 256;

/// One zoom's band of rows waiting to be cut into tiles.
struct Level {
    zoom: u32,
    /// The map's width at this zoom, px (the rest of the band is transparent).
    map_width: usize,
    /// Tiles across at this zoom.
    tiles_across: usize,
    /// 256 rows of `tiles_across · 256` RGBA pixels.
    band: Vec<u8>,
    rows_in_band: usize,
    band_index: usize,
    /// A row waiting for its partner, to be halved into the next zoom.
    pending: Option<Vec<u8>>,
}

/// Writes the pyramid as rows arrive, top first.
pub struct TileWriter {
    dir: PathBuf,
    colours: PixelColours,
    /// Deepest zoom first.
    levels: Vec<Level>,
    rgb: Vec<u8>,
}

/// The deepest zoom for a map of `size` cells: 256·2^z ≥ size.
pub fn max_zoom(size: usize) -> u32 {
    let mut zoom = 0;
    while TILE_PX << zoom < size {
        zoom += 1;
    }
    zoom
}

impl TileWriter {
    /// Starts the pyramid in `dir` (created) for a map of `size` cells.
    pub fn new(dir: &Path, size: usize, colours: PixelColours) -> Result<Self, CliError> {
        let subject = format!("--out {}", dir.display());
        std::fs::create_dir_all(dir).map_err(|e| CliError::new(&subject, e))?;
        let deepest = max_zoom(size);
        let levels = (0..=deepest)
            .rev()
            .map(|zoom| {
                let map_width = size.div_ceil(1 << (deepest - zoom));
                let tiles_across = map_width.div_ceil(TILE_PX);
                Level {
                    zoom,
                    map_width,
                    tiles_across,
                    band: vec![0; 4 * TILE_PX * tiles_across * TILE_PX],
                    rows_in_band: 0,
                    band_index: 0,
                    pending: None,
                }
            })
            .collect();
        let json = format!(
            "{{\"size\": {size}, \"tile_px\": {TILE_PX}, \"min_zoom\": 0, \"max_zoom\": {deepest}, \"y\": \"from the top\"}}\n"
        );
        std::fs::write(dir.join("tiles.json"), json).map_err(|e| CliError::new(&subject, e))?;
        Ok(Self {
            dir: dir.to_owned(),
            colours,
            levels,
            rgb: Vec::new(),
        })
    }

    /// The map's next row from the top.
    pub fn map_row(&mut self, row: &MapRow) -> Result<(), CliError> {
        row_rgb(row, self.colours, &mut self.rgb);
        let rgba: Vec<u8> = self
            .rgb
            .chunks_exact(3)
            .flat_map(|p| [p[0], p[1], p[2], 255])
            .collect();
        self.push(0, rgba)
    }

    fn push(&mut self, level: usize, rgba: Vec<u8>) -> Result<(), CliError> {
        let halved = {
            let dir = self.dir.clone();
            let this = &mut self.levels[level];
            let start = 4 * this.rows_in_band * this.tiles_across * TILE_PX;
            this.band[start..start + rgba.len()].copy_from_slice(&rgba);
            this.rows_in_band += 1;
            if this.rows_in_band == TILE_PX {
                write_band(&dir, this)?;
            }
            match this.pending.take() {
                None => {
                    this.pending = Some(rgba);
                    None
                }
                Some(upper) => Some(halve(&upper, &rgba, this.map_width)),
            }
        };
        if let Some(halved) = halved
            && level + 1 < self.levels.len()
        {
            self.push(level + 1, halved)?;
        }
        Ok(())
    }

    /// Flushes the last rows of every zoom.
    pub fn finish(mut self) -> Result<(), CliError> {
        for level in 0..self.levels.len() {
            if let Some(upper) = self.levels[level].pending.take() {
                let lower = vec![0; upper.len()];
                let halved = halve(&upper, &lower, self.levels[level].map_width);
                if level + 1 < self.levels.len() {
                    self.push(level + 1, halved)?;
                }
            }
            let dir = self.dir.clone();
            let this = &mut self.levels[level];
            if this.rows_in_band > 0 {
                write_band(&dir, this)?;
            }
        }
        Ok(())
    }
}

/// Two rows of `width` pixels into one of `width.div_ceil(2)`: each pixel the mean of a 2×2
/// block, weighted by alpha (transparent pixels add no colour).
fn halve(upper: &[u8], lower: &[u8], width: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(4 * width.div_ceil(2));
    for x in (0..width).step_by(2) {
        let mut sum = [0_u32; 4];
        for row in [upper, lower] {
            for dx in 0..2 {
                if x + dx < width {
                    let p = &row[4 * (x + dx)..4 * (x + dx) + 4];
                    let alpha = u32::from(p[3]);
                    for c in 0..3 {
                        sum[c] += u32::from(p[c]) * alpha;
                    }
                    sum[3] += alpha;
                }
            }
        }
        // Means of bytes are bytes.
        #[allow(clippy::cast_possible_truncation)]
        let mean = |c: usize| {
            (sum[c] + sum[3] / 2)
                .checked_div(sum[3])
                .map_or(0, |v| v as u8)
        };
        #[allow(clippy::cast_possible_truncation)]
        let pixel = [mean(0), mean(1), mean(2), ((sum[3] + 2) / 4) as u8];
        out.extend_from_slice(&pixel);
    }
    out
}

/// Cuts a level's band into its tiles and writes them; the band starts over, transparent.
fn write_band(dir: &Path, level: &mut Level) -> Result<(), CliError> {
    let row_bytes = 4 * level.tiles_across * TILE_PX;
    for x in 0..level.tiles_across {
        let folder = dir.join(level.zoom.to_string()).join(x.to_string());
        let subject = format!("--out {}", folder.display());
        std::fs::create_dir_all(&folder).map_err(|e| CliError::new(&subject, e))?;
        let mut pixels = Vec::with_capacity(4 * TILE_PX * TILE_PX);
        for y in 0..TILE_PX {
            let start = y * row_bytes + 4 * x * TILE_PX;
            pixels.extend_from_slice(&level.band[start..start + 4 * TILE_PX]);
        }
        let path = folder.join(format!("{}.png", level.band_index));
        let out = Output::create(&path)?;
        let side = u32::try_from(TILE_PX).unwrap_or(256);
        let mut encoder = png::Encoder::new(out, side, side);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let subject = format!("--out {}", path.display());
        let mut writer = encoder
            .write_header()
            .map_err(|e| CliError::new(&subject, e))?;
        writer
            .write_image_data(&pixels)
            .map_err(|e| CliError::new(&subject, e))?;
        writer.finish().map_err(|e| CliError::new(&subject, e))?;
    }
    level.band.fill(0);
    level.rows_in_band = 0;
    level.band_index += 1;
    Ok(())
}
