//! The picture around the map: a title, both axes with degree ticks, the colour bar on its log
//! scale with ticks in seconds and in swing times τ, and the "not yet" and "never" swatches,
//! on a dark background that is neither of those two. The map's own pixels are never scaled
//! or touched: they sit as one block inside a thin frame.
//!
//! The picture is a list of shapes drawn one row at a time ([`Canvas::row`]), so a PNG of any
//! size is written as a stream, the map's rows arriving as they are computed or read.

use super::run::MapRun;
use font8x8::{BASIC_FONTS, GREEK_FONTS, LATIN_FONTS, UnicodeFonts};
use twolinks_colour::{
    FlipState, flip_time_fraction, flip_time_min_secs, flip_time_srgb8, flip_time_ticks_secs,
    to_srgb8, viridis,
};

/// The background: dark blue-grey, neither "never" black nor "not yet" grey.
pub const BACKGROUND_SRGB: [u8; 3] = [24, 30, 46];
/// Text, ticks and frames.
pub const INK_SRGB: [u8; 3] = [232, 232, 236];
/// The frame around the map and the swatches.
const FRAME_SRGB: [u8; 3] = [150, 156, 170];
/// Glyphs are 8×8 cells of the bitmap font, scaled by a whole number.
const GLYPH_PX: usize = 8;

/// One shape of the picture.
#[derive(Clone, Debug)]
enum Shape {
    Rect {
        x: usize,
        y: usize,
        width: usize,
        height: usize,
        rgb: [u8; 3],
    },
    /// A line of text with its top-left corner at (x, y), or for `vertical` text turned a
    /// quarter anticlockwise (read upwards), its bottom-left corner at (x, y).
    Text {
        x: usize,
        y: usize,
        scale: usize,
        glyphs: Vec<[u8; 8]>,
        vertical: bool,
    },
    /// The colour bar: viridis from 1 at the top to 0 at the bottom.
    Bar {
        x: usize,
        y: usize,
        width: usize,
        height: usize,
    },
}

/// Where the map's block sits in a canvas.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MapBlock {
    /// Left column, px.
    pub x: usize,
    /// Top row, px.
    pub y: usize,
    /// Cells a side.
    pub size: usize,
}

/// A picture to be drawn row by row.
#[derive(Clone, Debug)]
pub struct Canvas {
    /// Width, px.
    pub width: usize,
    /// Height, px.
    pub height: usize,
    /// The map's block, if the picture holds the map.
    pub map: Option<MapBlock>,
    shapes: Vec<Shape>,
}

/// A full-height θ: the font's is x-height, too like an `e` at small scales.
const THETA_GLYPH: [u8; 8] = [0x1C, 0x36, 0x63, 0x7F, 0x63, 0x36, 0x1C, 0x00];

/// The glyph of `c`, from the font's basic Latin, Latin-1 and Greek; `?` for any other.
fn glyph(c: char) -> [u8; 8] {
    if c == 'θ' {
        return THETA_GLYPH;
    }
    BASIC_FONTS
        .get(c)
        .or_else(|| LATIN_FONTS.get(c))
        .or_else(|| GREEK_FONTS.get(c))
        .or_else(|| BASIC_FONTS.get('?'))
        .unwrap_or([0; 8])
}

fn text_shape(x: usize, y: usize, scale: usize, text: &str, vertical: bool) -> Shape {
    Shape::Text {
        x,
        y,
        scale,
        glyphs: text.chars().map(glyph).collect(),
        vertical,
    }
}

/// Width of `text` in px at `scale`.
fn text_px(text: &str, scale: usize) -> usize {
    text.chars().count() * GLYPH_PX * scale
}

/// The glyph scale for a map of `size` cells: labels stay readable beside small maps and
/// stay a fixed size beside huge ones.
pub fn glyph_scale(size: usize) -> usize {
    match size {
        0..128 => 1,
        128..1024 => 2,
        1024..2048 => 3,
        _ => 4,
    }
}

/// A number for a label: three significant digits, no trailing zeros (`0.1`, `10`, `-9.8`).
pub fn number_label(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{}", if value == 0.0 { 0.0 } else { value });
    }
    #[allow(clippy::cast_possible_truncation)] // a decade exponent
    let digits = 2 - value.abs().log10().floor() as i32;
    let unit = 10_f64.powi(digits);
    let rounded = (value * unit).round() / unit;
    format!("{rounded}")
}

/// Keeps the labels (centre, text), from the lowest centre up, that do not come within `gap`
/// of the one kept before, each `extent` long.
fn spaced<T>(mut labels: Vec<(f64, T)>, extent: impl Fn(&T) -> f64, gap: f64) -> Vec<(f64, T)> {
    labels.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut kept: Vec<(f64, T)> = Vec::new();
    let mut last_end = f64::NEG_INFINITY;
    for (centre, label) in labels {
        let half = 0.5 * extent(&label);
        if centre - half >= last_end + gap {
            last_end = centre + half;
            kept.push((centre, label));
        }
    }
    kept
}

#[allow(
    clippy::cast_precision_loss,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
fn px(value: f64) -> usize {
    value.round().max(0.0) as usize
}

/// The degree ticks of an axis `length_px` long: all five where their labels fit apart,
/// else the ends and the middle, else the middle alone.
fn degree_ticks(length_px: usize, label_px: impl Fn(&str) -> f64, gap: f64) -> Vec<(f64, String)> {
    #[allow(clippy::cast_precision_loss)]
    let along = |deg: i32| (f64::from(deg) + 180.0) / 360.0 * length_px as f64;
    for choice in [&[-180, -90, 0, 90, 180][..], &[-180, 0, 180], &[0]] {
        let labels: Vec<(f64, String)> =
            choice.iter().map(|&d| (along(d), d.to_string())).collect();
        let count = labels.len();
        let kept = spaced(labels, |t| label_px(t), gap);
        if kept.len() == count {
            return kept;
        }
    }
    Vec::new()
}

/// The title line: what the colours mean and the run they come from.
pub fn title(run: &MapRun) -> String {
    format!(
        "first flip time, T = {} s, g = ({}, {}) m/s²",
        number_label(run.duration_secs),
        number_label(run.params.g_x),
        number_label(run.params.g_y)
    )
}

impl Canvas {
    /// The map alone: one pixel per cell, nothing else.
    pub fn bare(size: usize) -> Self {
        Self {
            width: size,
            height: size,
            map: Some(MapBlock { x: 0, y: 0, size }),
            shapes: Vec::new(),
        }
    }

    /// The map of `run` with its axes, colour bar, swatches and title; `swing_time_secs` is τ.
    pub fn with_legend(run: &MapRun, swing_time_secs: Option<f64>) -> Self {
        Self::compose(run, swing_time_secs, Some(run.size))
    }

    /// The legend without a map: title, colour bar and swatches (beside a tile pyramid).
    pub fn legend_only(run: &MapRun, swing_time_secs: Option<f64>) -> Self {
        Self::compose(run, swing_time_secs, None)
    }

    #[allow(clippy::too_many_lines)] // one layout, read top to bottom
    fn compose(run: &MapRun, swing_time_secs: Option<f64>, map_size: Option<usize>) -> Self {
        let scale = glyph_scale(map_size.unwrap_or(256));
        let g = GLYPH_PX * scale;
        let half = g / 2;
        let frame = scale.div_ceil(2);
        #[allow(clippy::cast_precision_loss)] // a few pixels
        let half_px = half as f64;
        let mut shapes = Vec::new();
        let title = title(run);
        shapes.push(text_shape(g, g, scale, &title, false));
        let y0 = 3 * g;
        // Left of the map: the vertical axis title, then the tick labels (up to "-180").
        let x0 = if map_size.is_some() { 8 * g } else { g };
        let size = map_size.unwrap_or(0);
        let mut bottom = y0;
        let mut right = g + text_px(&title, scale);
        if let Some(size) = map_size {
            shapes.push(Shape::Rect {
                x: x0 - frame,
                y: y0 - frame,
                width: size + 2 * frame,
                height: size + 2 * frame,
                rgb: FRAME_SRGB,
            });
            // The frame is drawn first and the map over its middle.
            // θa across, under the map.
            let tick_top = y0 + size + frame;
            let label_y = tick_top + half + half / 2;
            #[allow(clippy::cast_precision_loss)]
            let label_px = |t: &str| text_px(t, scale) as f64;
            for (along, label) in degree_ticks(size, label_px, half_px) {
                #[allow(clippy::cast_precision_loss)]
                let x = x0 as f64 + along;
                let tick_x = px(x).min(x0 + size).saturating_sub(scale / 2);
                shapes.push(Shape::Rect {
                    x: tick_x,
                    y: tick_top,
                    width: scale,
                    height: half,
                    rgb: INK_SRGB,
                });
                let width = text_px(&label, scale);
                shapes.push(text_shape(
                    px(x - width as f64 / 2.0),
                    label_y,
                    scale,
                    &label,
                    false,
                ));
            }
            let axis_title = "θa from down (°)";
            let axis_y = label_y + g + half;
            let title_x = (x0 + size / 2)
                .saturating_sub(text_px(axis_title, scale) / 2)
                .max(g);
            shapes.push(text_shape(title_x, axis_y, scale, axis_title, false));
            bottom = bottom.max(axis_y + g);
            right = right.max(title_x + text_px(axis_title, scale));
            // θb up, left of the map.
            let tick_left = x0 - frame - half;
            #[allow(clippy::cast_precision_loss)]
            let line_px = |_: &str| g as f64;
            for (along, label) in degree_ticks(size, line_px, half_px) {
                #[allow(clippy::cast_precision_loss)]
                let y = (y0 + size) as f64 - along;
                let tick_y = px(y).min(y0 + size).saturating_sub(scale / 2);
                shapes.push(Shape::Rect {
                    x: tick_left,
                    y: tick_y,
                    width: half,
                    height: scale,
                    rgb: INK_SRGB,
                });
                let width = text_px(&label, scale);
                shapes.push(text_shape(
                    tick_left.saturating_sub(scale + width),
                    px(y - g as f64 / 2.0),
                    scale,
                    &label,
                    false,
                ));
            }
            let axis_title = "θb from down (°)";
            let length = text_px(axis_title, scale);
            let below = (y0 + size / 2 + length / 2).max(y0 + length);
            shapes.push(text_shape(g, below, scale, axis_title, true));
            bottom = bottom.max(below);
        }
        // The colour bar, right of the map, with τ marks on its left and seconds on its right.
        let bar_x = if map_size.is_some() {
            x0 + size + frame + 6 * g
        } else {
            x0 + 5 * g
        };
        let bar_width = 2 * g;
        let bar_height = size.max(14 * g);
        let bar_y = y0;
        shapes.push(Shape::Rect {
            x: bar_x - frame,
            y: bar_y - frame,
            width: bar_width + 2 * frame,
            height: bar_height + 2 * frame,
            rgb: FRAME_SRGB,
        });
        shapes.push(Shape::Bar {
            x: bar_x,
            y: bar_y,
            width: bar_width,
            height: bar_height,
        });
        #[allow(clippy::cast_precision_loss)]
        let bar_at = |t: f64| {
            bar_y as f64
                + (1.0 - f64::from(flip_time_fraction(t, run.duration_secs)))
                    * (bar_height - 1) as f64
        };
        let labels = flip_time_ticks_secs(run.duration_secs)
            .into_iter()
            .map(|t| (bar_at(t), format!("{} s", number_label(t))))
            .collect();
        let label_x = bar_x + bar_width + frame + half + scale;
        let mut widest = 0;
        for (y, label) in spaced(labels, |_| g as f64, scale as f64) {
            shapes.push(Shape::Rect {
                x: bar_x + bar_width + frame,
                y: px(y).saturating_sub(scale / 2),
                width: half,
                height: scale,
                rgb: INK_SRGB,
            });
            shapes.push(text_shape(
                label_x,
                px(y - g as f64 / 2.0),
                scale,
                &label,
                false,
            ));
            widest = widest.max(text_px(&label, scale));
        }
        right = right.max(label_x + widest);
        if let Some(tau) = swing_time_secs {
            let t_min = flip_time_min_secs(run.duration_secs);
            let marks = [(1.0, "τ"), (10.0, "10τ"), (100.0, "100τ")]
                .into_iter()
                .filter(|&(k, _)| (t_min..=run.duration_secs).contains(&(k * tau)))
                .map(|(k, label)| (bar_at(k * tau), label))
                .collect();
            for (y, label) in spaced(marks, |_| g as f64, scale as f64) {
                let mark_x = bar_x - frame - half;
                shapes.push(Shape::Rect {
                    x: mark_x,
                    y: px(y).saturating_sub(scale / 2),
                    width: half + frame + bar_width / 4,
                    height: scale,
                    rgb: INK_SRGB,
                });
                let width = text_px(label, scale);
                shapes.push(text_shape(
                    mark_x.saturating_sub(scale + width),
                    px(y - g as f64 / 2.0),
                    scale,
                    label,
                    false,
                ));
            }
        }
        // The swatches, under the bar.
        let swatch_y = bar_y + bar_height + frame + g;
        for (row, (state, label)) in [
            (FlipState::NotYet, "not yet"),
            (FlipState::Never, "never (energy bound)"),
        ]
        .into_iter()
        .enumerate()
        {
            let y = swatch_y + row * (g + half);
            shapes.push(Shape::Rect {
                x: bar_x - frame,
                y: y - frame,
                width: g + 2 * frame,
                height: g + 2 * frame,
                rgb: FRAME_SRGB,
            });
            shapes.push(Shape::Rect {
                x: bar_x,
                y,
                width: g,
                height: g,
                rgb: flip_time_srgb8(state, run.duration_secs),
            });
            let x = bar_x + g + g;
            shapes.push(text_shape(x, y, scale, label, false));
            right = right.max(x + text_px(label, scale));
            bottom = bottom.max(y + g);
        }
        Self {
            width: right + g,
            height: bottom + g,
            map: map_size.map(|size| MapBlock { x: x0, y: y0, size }),
            shapes,
        }
    }

    /// Draws canvas row `y` into `rgb` (3 bytes a pixel, `width` pixels); `map_row` is the map's
    /// image row at this height (its RGB), where the map is.
    pub fn row(&self, y: usize, map_row: Option<&[u8]>, rgb: &mut [u8]) {
        for pixel in rgb.chunks_exact_mut(3) {
            pixel.copy_from_slice(&BACKGROUND_SRGB);
        }
        let mut fill = |x: usize, width: usize, colour: [u8; 3]| {
            let end = (x + width).min(self.width);
            for pixel in rgb[3 * x.min(end)..3 * end].chunks_exact_mut(3) {
                pixel.copy_from_slice(&colour);
            }
        };
        for shape in &self.shapes {
            match shape {
                Shape::Rect {
                    x,
                    y: top,
                    width,
                    height,
                    rgb: colour,
                } => {
                    if (*top..top + height).contains(&y) {
                        fill(*x, *width, *colour);
                    }
                }
                Shape::Bar {
                    x,
                    y: top,
                    width,
                    height,
                } => {
                    if (*top..top + height).contains(&y) {
                        #[allow(clippy::cast_precision_loss)]
                        let fraction = 1.0 - (y - top) as f32 / (height - 1).max(1) as f32;
                        fill(*x, *width, to_srgb8(viridis(fraction)));
                    }
                }
                Shape::Text {
                    x,
                    y: anchor,
                    scale,
                    glyphs,
                    vertical: false,
                } => {
                    let cell = GLYPH_PX * scale;
                    if !(*anchor..anchor + cell).contains(&y) {
                        continue;
                    }
                    let bits = (y - anchor) / scale;
                    for (k, glyph) in glyphs.iter().enumerate() {
                        for column in 0..GLYPH_PX {
                            if glyph[bits] >> column & 1 == 1 {
                                fill(x + k * cell + column * scale, *scale, INK_SRGB);
                            }
                        }
                    }
                }
                Shape::Text {
                    x,
                    y: anchor,
                    scale,
                    glyphs,
                    vertical: true,
                } => {
                    let cell = GLYPH_PX * scale;
                    let length = glyphs.len() * cell;
                    if y >= *anchor || y + length < *anchor {
                        continue;
                    }
                    // Up from the anchor: glyph k, and within it the glyph's column.
                    let up = anchor - 1 - y;
                    let (k, column) = (up / cell, (up % cell) / scale);
                    if let Some(glyph) = glyphs.get(k) {
                        for (row, bits) in glyph.iter().enumerate() {
                            if bits >> column & 1 == 1 {
                                fill(x + row * scale, *scale, INK_SRGB);
                            }
                        }
                    }
                }
            }
        }
        if let (Some(block), Some(map_row)) = (self.map, map_row)
            && (block.y..block.y + block.size).contains(&y)
        {
            rgb[3 * block.x..3 * (block.x + block.size)].copy_from_slice(map_row);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use twolinks_core::Params;

    #[test]
    fn labels_are_short_numbers() {
        assert_eq!(number_label(0.1), "0.1");
        assert_eq!(number_label(10.0), "10");
        assert_eq!(number_label(-9.8), "-9.8");
        assert_eq!(number_label(0.0), "0");
        assert_eq!(number_label(0.3 * 3.0), "0.9");
    }

    #[test]
    fn the_legend_surrounds_the_map_without_covering_it() {
        for size in [4, 63, 256, 2000] {
            let run = MapRun {
                size,
                duration_secs: 10.0,
                params: Params::SEED,
            };
            let canvas = Canvas::with_legend(&run, Some(0.13));
            let block = canvas.map.expect("the map is in it");
            assert!(block.x + size < canvas.width && block.y + size < canvas.height);
            let map_row = vec![7_u8; 3 * size];
            let mut rgb = vec![0; 3 * canvas.width];
            canvas.row(block.y, Some(&map_row), &mut rgb);
            assert_eq!(&rgb[3 * block.x..3 * (block.x + size)], &map_row[..]);
            // Some text is light somewhere.
            let lit = (0..canvas.height).any(|y| {
                canvas.row(y, Some(&map_row), &mut rgb);
                rgb.chunks_exact(3).any(|p| p == INK_SRGB)
            });
            assert!(lit);
        }
    }
}
