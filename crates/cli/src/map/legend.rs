//! The picture around the map: a title, both axes with degree ticks, and the colour bar: for
//! flip times on its log scale with ticks in seconds and in swing times τ, and the "not yet"
//! and "never" swatches; for λ_T linear from 0 (λ is already a logarithm: of the tangent's
//! growth, per second), ticks in s⁻¹ and per τ, and the regular end `λ_T ≲ ln(T)/T` marked
//! across it. The words and scales are the page's legend's ([`twolinks_colour::legend`]). All on
//! a dark background that is neither "never" nor "not yet". The map's own pixels are never
//! scaled or touched: they sit as one block inside a thin frame.
//!
//! Every size comes from one rule ([`Metrics`]): text is a fixed share of the map's side, never
//! under a floor, and tick lengths, line widths, gaps and the colour bar's width follow the text.
//! So a 8192² map seen whole on a screen reads as a 512² map does at its own size.
//!
//! plotters lays the axes and the colour bar out ([`super::plotting`]), recorded as a list of
//! shapes that is drawn one row at a time ([`Canvas::row`]), so a PNG of any size is written as
//! a stream, the map's rows arriving as they are computed or read; the SVG writer
//! ([`super::svg`]) writes the same shapes as vector graphics.

use super::plotting::{ColourBar, Shapes, digit_height_px, spaced, text_shape, text_style, ticked};
use super::run::{MapRunSpec, Quantity};
use crate::font::{self, Align, Coverage, Label, blend_ink_row, ink_box};
use plotters::prelude::*;
use twolinks_colour::legend::{
    BarScale, NEVER_LABEL, NOT_YET_LABEL, THETA_A_AXIS_TITLE, THETA_B_AXIS_TITLE, flip_bar,
    lyapunov_bar,
};
use twolinks_colour::{
    FIGURE_BACKGROUND_SRGB, FIGURE_FRAME_SRGB, FIGURE_INK_SRGB, FlipState, degree_ticks,
    flip_time_srgb8, number_label, to_srgb8, viridis,
};

/// The legend's sizes, all from the text's: px.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// The text's em, px.
    pub text_px: f64,
}

impl Metrics {
    /// Text's share of the map's side (the page's exported PNG follows the same rule).
    pub const TEXT_SHARE_OF_SIDE: f64 = twolinks_colour::FIGURE_TEXT_SHARE_OF_SIDE;
    /// The smallest text, px: readable beside the smallest maps.
    pub const MIN_TEXT_PX: f64 = twolinks_colour::FIGURE_MIN_TEXT_PX;
    /// The text of a legend without a map (a tile pyramid's, for a viewer's corner), px.
    pub const CORNER_TEXT_PX: f64 = 14.0;

    /// The legend of a map `side_px` a side.
    pub fn for_map(side_px: usize) -> Self {
        #[allow(clippy::cast_precision_loss)] // a side of at most 65536
        let share = Self::TEXT_SHARE_OF_SIDE * side_px as f64;
        Self {
            text_px: share.max(Self::MIN_TEXT_PX),
        }
    }

    /// The legend alone, whatever the map's size.
    pub fn for_corner() -> Self {
        Self {
            text_px: Self::CORNER_TEXT_PX,
        }
    }

    /// `share` of the text's size, in whole px, at least one.
    fn of_text(self, share: f64) -> usize {
        px(share * self.text_px).max(1)
    }

    /// Frames and tick marks, px wide.
    pub fn line_px(self) -> usize {
        self.of_text(1.0 / 12.0)
    }

    /// A tick mark's length, px.
    pub fn tick_px(self) -> usize {
        self.of_text(0.45)
    }

    /// The space between a tick mark and its label, px.
    pub fn gap_px(self) -> usize {
        self.of_text(0.35)
    }

    /// The colour bar's width, px.
    pub fn bar_width_px(self) -> usize {
        self.of_text(1.5)
    }

    /// The margin round the picture, px.
    pub fn margin_px(self) -> usize {
        self.of_text(1.0)
    }
}

/// One shape of the picture.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A filled rectangle, px.
    Rect {
        /// Left.
        x: usize,
        /// Top.
        y: usize,
        /// Width.
        width: usize,
        /// Height.
        height: usize,
        /// Its colour.
        rgb: [u8; 3],
    },
    /// The colour bar: viridis from 1 at the top to 0 at the bottom.
    Bar {
        /// Left.
        x: usize,
        /// Top.
        y: usize,
        /// Width.
        width: usize,
        /// Height.
        height: usize,
    },
    /// A straight line, anti-aliased, its ends' centres in px.
    Line {
        /// One end.
        from: [f64; 2],
        /// The other.
        to: [f64; 2],
        /// Across, px.
        width_px: f64,
        /// Its colour.
        rgb: [u8; 3],
        /// Its opacity, 0..=255.
        alpha: u8,
    },
    /// A filled disc, anti-aliased: a scatter's point.
    Dot {
        /// Centre across, px.
        x: f64,
        /// Centre down, px.
        y: f64,
        /// Radius, px.
        radius_px: f64,
        /// Its colour.
        rgb: [u8; 3],
    },
    /// A filled polygon (a band, a translucent backing), its corners in px.
    Polygon {
        /// Corners, in order.
        points: Vec<[f64; 2]>,
        /// Its colour.
        rgb: [u8; 3],
        /// Its opacity, 0..=255.
        alpha: u8,
    },
    /// Text in [`FIGURE_INK_SRGB`], with its ink rasterised once for the rows.
    Text {
        /// What and where.
        label: Label,
        /// Its ink's left, px.
        ink_x: i64,
        /// Its ink's top, px.
        ink_y: i64,
        /// Its ink.
        ink: Coverage,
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

#[allow(
    clippy::cast_precision_loss,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
pub(crate) fn px(value: f64) -> usize {
    value.round().max(0.0) as usize
}

#[allow(clippy::cast_precision_loss)] // a picture's coordinates
fn f(value: usize) -> f64 {
    value as f64
}

/// The degree ticks of the whole circle on an axis `length_px` long, the page's
/// ([`degree_ticks`]): all where their labels fit apart, else every other, else the middle alone.
fn axis_ticks_deg(length_px: usize, label_px: impl Fn(&str) -> f64, gap: f64) -> Vec<f64> {
    let ticks_deg = degree_ticks(-std::f64::consts::PI, std::f64::consts::PI);
    let along = |deg: f64| (deg + 180.0) / 360.0 * f(length_px);
    let every_other: Vec<f64> = ticks_deg.iter().copied().step_by(2).collect();
    for choice in [&ticks_deg[..], &every_other, &[0.0]] {
        let labels: Vec<(f64, String)> = choice
            .iter()
            .map(|&d| (along(d), number_label(d)))
            .collect();
        let count = labels.len();
        if spaced(labels, |t| label_px(t), gap).len() == count {
            return choice.to_vec();
        }
    }
    Vec::new()
}

/// The title line: what the colours mean and the run they come from.
pub fn title(run: &MapRunSpec) -> String {
    let quantity = match run.quantity {
        Quantity::Flip => "first flip time",
        Quantity::Lyapunov => "finite-time Lyapunov exponent",
    };
    format!(
        "{quantity}, T = {} s, g = ({}, {}) m/s²",
        number_label(run.duration_secs),
        number_label(run.params.g_x),
        number_label(run.params.g_y)
    )
}

/// How far right and down the shapes reach, px.
fn extent(shapes: &[Shape]) -> (usize, usize) {
    let (mut right, mut bottom) = (0.0_f64, 0.0_f64);
    let mut reach = |x: f64, y: f64| {
        right = right.max(x);
        bottom = bottom.max(y);
    };
    for shape in shapes {
        match shape {
            Shape::Rect {
                x,
                y,
                width,
                height,
                ..
            }
            | Shape::Bar {
                x,
                y,
                width,
                height,
            } => reach(f(x + width), f(y + height)),
            Shape::Line {
                from, to, width_px, ..
            } => reach(from[0].max(to[0]) + width_px, from[1].max(to[1]) + width_px),
            Shape::Dot {
                x, y, radius_px, ..
            } => reach(x + radius_px + 1.0, y + radius_px + 1.0),
            Shape::Polygon { points, .. } => {
                for p in points {
                    reach(p[0], p[1]);
                }
            }
            Shape::Text {
                ink_x, ink_y, ink, ..
            } => {
                let [_, _, r, b] = ink_box(*ink_x, *ink_y, ink);
                #[allow(clippy::cast_precision_loss)] // a picture's coordinates
                reach(r.max(0) as f64, b.max(0) as f64);
            }
        }
    }
    (px(right.ceil()), px(bottom.ceil()))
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
    pub fn with_legend(run: &MapRunSpec, swing_time_secs: Option<f64>) -> Self {
        Self::compose(
            run,
            swing_time_secs,
            Some(run.size),
            Metrics::for_map(run.size),
        )
    }

    /// The legend without a map, sized for a viewer's corner: title, colour bar and swatches
    /// (beside a tile pyramid).
    pub fn legend_only(run: &MapRunSpec, swing_time_secs: Option<f64>) -> Self {
        Self::compose(run, swing_time_secs, None, Metrics::for_corner())
    }

    /// The shapes, in drawing order.
    pub fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// The picture of `shapes`, `margin` px beyond their reach, with `map`'s block.
    pub fn from_shapes(shapes: Vec<Shape>, margin: usize, map: Option<MapBlock>) -> Self {
        let (right, bottom) = extent(&shapes);
        Self {
            width: right + margin,
            height: bottom + margin,
            map,
            shapes,
        }
    }

    #[allow(clippy::too_many_lines)] // one layout, read top to bottom
    fn compose(
        run: &MapRunSpec,
        swing_time_secs: Option<f64>,
        map_size: Option<usize>,
        metrics: Metrics,
    ) -> Self {
        let t = metrics.text_px;
        let (ascent, descent) = font::extent_px(t);
        let digit_px = digit_height_px(t);
        let (line, tick, gap, margin) = (
            metrics.line_px(),
            metrics.tick_px(),
            metrics.gap_px(),
            metrics.margin_px(),
        );
        let line_height = px(ascent + descent);
        let shapes = Shapes::default();
        shapes.push(text_shape(
            &title(run),
            t,
            (f(margin), f(margin) + ascent),
            Align::Start,
            false,
        ));
        // The bar's heading has a line of its own between the title and the map's top.
        let y0 = margin + 2 * line_height + px(1.2 * t);
        let size = map_size.unwrap_or(0);
        let width_of = |text: &str| font::width_px(text, t);
        // plotters puts a tick's label twice the tick's length from the axis.
        let axis_tick = tick + line;
        let widest_degrees = degree_ticks(-std::f64::consts::PI, std::f64::consts::PI)
            .into_iter()
            .map(|d| width_of(&number_label(d)))
            .fold(0.0, f64::max);
        let y_room = 2 * axis_tick + px(widest_degrees) + px(0.6 * t) + line_height;
        let x_room = 2 * axis_tick + 2 * line_height + px(0.5 * t);
        let x0 = if map_size.is_some() {
            margin + y_room
        } else {
            margin
        };
        let scale = match run.quantity {
            Quantity::Flip => flip_bar(run.duration_secs, swing_time_secs),
            Quantity::Lyapunov => lyapunov_bar(
                run.lyapunov_top_per_sec(),
                run.duration_secs,
                swing_time_secs,
            ),
        };
        let widest = |marks: &[twolinks_colour::legend::BarMark]| {
            marks.iter().map(|m| width_of(&m.label)).fold(0.0, f64::max)
        };
        let left_room = if scale.left.is_empty() {
            0
        } else {
            px(widest(&scale.left)) + 2 * tick + gap
        };
        let right_room = px(widest(&scale.right)) + 2 * tick + gap;
        let bar_x = if map_size.is_some() {
            // Clear of the map, and of the θa axis's title under a map narrower than it.
            let map_right = x0 + size + line + px(1.2 * t);
            let axis_title_right =
                px(f(x0) + 0.5 * f(size) + 0.5 * width_of(THETA_A_AXIS_TITLE) + 0.6 * t);
            map_right.max(axis_title_right) + left_room
        } else {
            margin + left_room
        };
        let bar_width = metrics.bar_width_px();
        let bar_height = size.max(px(14.0 * t));
        // Room enough for everything; the canvas is cut to what is drawn.
        let room = (
            bar_x + bar_width + right_room + px(40.0 * t),
            y0 + bar_height + x_room + px(10.0 * t),
        );
        if let Some(size) = map_size {
            // The frame first, the map over its middle.
            shapes.push(Shape::Rect {
                x: x0 - line,
                y: y0 - line,
                width: size + 2 * line,
                height: size + 2 * line,
                rgb: FIGURE_FRAME_SRGB,
            });
            let label_gap = 0.5 * t;
            let across = axis_ticks_deg(size, width_of, label_gap);
            let up = axis_ticks_deg(size, |_| digit_px, label_gap);
            let to_i32 = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
            let area = shapes.area(room.0, room.1).shrink(
                (to_i32(x0 - y_room), to_i32(y0)),
                (to_i32(y_room + size), to_i32(size + x_room)),
            );
            let mut builder = ChartBuilder::on(&area);
            builder
                .set_label_area_size(LabelAreaPosition::Left, to_i32(y_room))
                .set_label_area_size(LabelAreaPosition::Bottom, to_i32(x_room));
            if let Ok(mut chart) =
                builder.build_cartesian_2d(ticked(-180.0..180.0, across), ticked(-180.0..180.0, up))
            {
                let degrees = |d: &f64| number_label(*d);
                let _ = chart
                    .configure_mesh()
                    .disable_mesh()
                    .x_labels(64)
                    .y_labels(64)
                    .x_label_formatter(&degrees)
                    .y_label_formatter(&degrees)
                    .label_style(text_style(t))
                    .axis_style(ShapeStyle {
                        color: super::plotting::ink().to_rgba(),
                        filled: true,
                        stroke_width: u32::try_from(line).unwrap_or(1),
                    })
                    .set_all_tick_mark_size(to_i32(axis_tick))
                    .draw();
            }
            // The axes' titles: θa centred under the map, θb up its left, centred on the map
            // or starting at its top beside a map shorter than the words.
            shapes.push(text_shape(
                THETA_A_AXIS_TITLE,
                t,
                (f(x0) + 0.5 * f(size), f(y0 + size + x_room) - descent),
                Align::Middle,
                false,
            ));
            let middle = f(size).max(width_of(THETA_B_AXIS_TITLE));
            shapes.push(text_shape(
                THETA_B_AXIS_TITLE,
                t,
                (f(margin) + ascent, f(y0) + 0.5 * middle),
                Align::Middle,
                true,
            ));
        }
        let bar = ColourBar {
            x: bar_x,
            y: y0,
            width: bar_width,
            height: bar_height,
            text_px: t,
            tick_px: tick,
            line_px: line,
            left_room_px: left_room,
            right_room_px: right_room,
        };
        bar.draw(&shapes, room, &scale);
        shapes.push(text_shape(
            scale.title,
            t,
            (f(bar_x), f(y0) - 0.5 * t - descent),
            Align::Start,
            false,
        ));
        under_the_bar(&shapes, &bar, &scale, run, metrics);
        Self::from_shapes(
            shapes.take(),
            margin,
            map_size.map(|size| MapBlock { x: x0, y: y0, size }),
        )
    }

    /// Draws canvas row `y` into `rgb` (3 bytes a pixel, `width` pixels); `map_row` is the map's
    /// image row at this height (its RGB), where the map is.
    pub fn row(&self, y: usize, map_row: Option<&[u8]>, rgb: &mut [u8]) {
        for pixel in rgb.chunks_exact_mut(3) {
            pixel.copy_from_slice(&FIGURE_BACKGROUND_SRGB);
        }
        let width = self.width;
        let fill = |rgb: &mut [u8], x: usize, span: usize, colour: [u8; 3]| {
            let end = (x + span).min(width);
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
                        fill(rgb, *x, *width, *colour);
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
                        fill(rgb, *x, *width, to_srgb8(viridis(fraction)));
                    }
                }
                Shape::Line {
                    from,
                    to,
                    width_px,
                    rgb: colour,
                    alpha,
                } => line_row(rgb, width, y, [*from, *to], *width_px, *colour, *alpha),
                Shape::Dot {
                    x,
                    y: centre_y,
                    radius_px,
                    rgb: colour,
                } => dot_row(rgb, width, y, [*x, *centre_y], *radius_px, *colour),
                Shape::Polygon {
                    points,
                    rgb: colour,
                    alpha,
                } => polygon_row(rgb, width, y, points, *colour, *alpha),
                Shape::Text { .. } => {}
            }
        }
        for shape in &self.shapes {
            if let Shape::Text {
                ink_x, ink_y, ink, ..
            } = shape
            {
                blend_ink_row(rgb, width, y, *ink_x, *ink_y, ink);
            }
        }
        if let (Some(block), Some(map_row)) = (self.map, map_row)
            && (block.y..block.y + block.size).contains(&y)
        {
            rgb[3 * block.x..3 * (block.x + block.size)].copy_from_slice(map_row);
        }
    }
}

/// Mixes `colour` into pixel `x` of `rgb` by `coverage` (0..=1) of `alpha` (0..=255).
fn blend(rgb: &mut [u8], x: usize, colour: [u8; 3], coverage: f64, alpha: u8) {
    let a = coverage.clamp(0.0, 1.0) * f64::from(alpha) / 255.0;
    if a <= 0.0 {
        return;
    }
    for (channel, c) in rgb[3 * x..3 * x + 3].iter_mut().zip(colour) {
        let mixed = f64::from(*channel) * (1.0 - a) + f64::from(c) * a;
        // A weighted mean of two bytes is a byte.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let byte = mixed.round().clamp(0.0, 255.0) as u8;
        *channel = byte;
    }
}

/// The columns `lo..hi` (px, fractional) clipped to a row `width` px wide.
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to the row
fn columns(lo: f64, hi: f64, width: usize) -> std::ops::Range<usize> {
    let end = f(width);
    (lo.floor().clamp(0.0, end) as usize)..(hi.ceil().clamp(0.0, end) as usize)
}

/// Row `y` of a line `width_px` across between the ends' centres, anti-aliased by the pixel
/// centres' distance from it.
fn line_row(
    rgb: &mut [u8],
    width: usize,
    y: usize,
    [from, to]: [[f64; 2]; 2],
    width_px: f64,
    colour: [u8; 3],
    alpha: u8,
) {
    let half = 0.5 * width_px + 0.5;
    let cy = f(y) + 0.5;
    if cy < from[1].min(to[1]) - half || cy > from[1].max(to[1]) + half {
        return;
    }
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let length_sq = (dx * dx + dy * dy).max(1e-12);
    for x in columns(from[0].min(to[0]) - half, from[0].max(to[0]) + half, width) {
        let cx = f(x) + 0.5;
        let along = (((cx - from[0]) * dx + (cy - from[1]) * dy) / length_sq).clamp(0.0, 1.0);
        let distance = (cx - from[0] - along * dx).hypot(cy - from[1] - along * dy);
        blend(rgb, x, colour, half - distance, alpha);
    }
}

/// Row `y` of a filled disc, anti-aliased by the pixel centres' distance from its edge.
fn dot_row(
    rgb: &mut [u8],
    width: usize,
    y: usize,
    [x0, y0]: [f64; 2],
    radius: f64,
    colour: [u8; 3],
) {
    let reach = radius + 0.5;
    let dy = f(y) + 0.5 - y0;
    if dy.abs() > reach {
        return;
    }
    for x in columns(x0 - reach, x0 + reach, width) {
        let distance = (f(x) + 0.5 - x0).hypot(dy);
        blend(rgb, x, colour, reach - distance, 255);
    }
}

/// Row `y` of a filled polygon: the pixels whose centres it holds (even-odd).
fn polygon_row(
    rgb: &mut [u8],
    width: usize,
    y: usize,
    points: &[[f64; 2]],
    colour: [u8; 3],
    alpha: u8,
) {
    let cy = f(y) + 0.5;
    let mut crossings: Vec<f64> = Vec::new();
    for (k, a) in points.iter().enumerate() {
        let b = points[(k + 1) % points.len()];
        if (a[1] <= cy) != (b[1] <= cy) {
            crossings.push(a[0] + (cy - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
        }
    }
    crossings.sort_by(f64::total_cmp);
    for span in crossings.chunks_exact(2) {
        for x in columns(span[0] - 0.5, span[1] - 0.5, width) {
            blend(rgb, x, colour, 1.0, alpha);
        }
    }
}

/// Under the bar: the "not yet" and "never" swatches of a flip map, or the key of the regular
/// end's line and the top per τ of a Lyapunov map.
fn under_the_bar(
    shapes: &Shapes,
    bar: &ColourBar,
    scale: &BarScale,
    run: &MapRunSpec,
    metrics: Metrics,
) {
    let t = metrics.text_px;
    let line = metrics.line_px();
    let digit_px = digit_height_px(t);
    let swatch = px(t);
    let first_y = bar.y + bar.height + line + px(0.8 * t);
    let mut keys: Vec<(Vec<Shape>, String)> = Vec::new();
    let framed = |colour: [u8; 3]| {
        vec![
            Shape::Rect {
                x: 0,
                y: 0,
                width: swatch + 2 * line,
                height: swatch + 2 * line,
                rgb: FIGURE_FRAME_SRGB,
            },
            Shape::Rect {
                x: line,
                y: line,
                width: swatch,
                height: swatch,
                rgb: colour,
            },
        ]
    };
    match run.quantity {
        Quantity::Flip => {
            for (state, label) in [
                (FlipState::NotYet, NOT_YET_LABEL),
                (FlipState::Never, NEVER_LABEL),
            ] {
                let colour = flip_time_srgb8(state, run.duration_secs);
                keys.push((framed(colour), label.to_owned()));
            }
        }
        Quantity::Lyapunov => {
            if let Some(regular) = &scale.regular {
                let mut key = framed(to_srgb8(viridis(0.0)));
                key.push(Shape::Rect {
                    x: line,
                    y: line + swatch / 2 - line.max(2) / 2,
                    width: swatch,
                    height: line.max(2),
                    rgb: FIGURE_INK_SRGB,
                });
                keys.push((key, regular.label.clone()));
            }
            if let Some(top) = &scale.top_per_tau {
                keys.push((Vec::new(), top.clone()));
            }
        }
    }
    for (row, (key, label)) in keys.into_iter().enumerate() {
        let y = first_y + row * px(1.6 * t);
        let (x, key_y) = (bar.x - line, y - line);
        for shape in key {
            if let Shape::Rect {
                x: dx,
                y: dy,
                width,
                height,
                rgb,
            } = shape
            {
                shapes.push(Shape::Rect {
                    x: x + dx,
                    y: key_y + dy,
                    width,
                    height,
                    rgb,
                });
            }
        }
        shapes.push(text_shape(
            &label,
            t,
            (
                f(bar.x + swatch + px(0.6 * t)),
                f(y) + 0.5 * (f(swatch) + digit_px),
            ),
            Align::Start,
            false,
        ));
    }
}

#[cfg(test)]
mod tests;
