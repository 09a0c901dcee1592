//! plotters drawing onto the figures' shape list: [`Recorder`] is a plotters `DrawingBackend`
//! that keeps each call as a [`Shape`] (lines along an axis as rectangles, other lines, dots,
//! polygons, text with its anchor) instead of painting pixels, and answers plotters' text
//! measurements from our font ([`crate::font`]). plotters lays out the axes, ticks, colour bars
//! and series; the PNG writer then draws the shapes a row at a time (any size in a few MB, the
//! map's pixels streamed into the room left for them) and the SVG writer as vector graphics;
//! a figure without a map is written whole by [`write_figure`].

use super::Output;
use super::legend::{Canvas, Shape};
use crate::CliError;
use crate::font::{self, Align, Label};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform,
};
use std::cell::RefCell;
use std::rc::Rc;
use twolinks_colour::FIGURE_INK_SRGB;
use twolinks_colour::legend::BarScale;

/// The recorder never fails: it only keeps what it is told.
#[derive(Debug)]
pub struct NeverFails;

impl std::fmt::Display for NeverFails {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the figure's recorder cannot fail")
    }
}

impl std::error::Error for NeverFails {}

type Drawn = Result<(), DrawingErrorKind<NeverFails>>;

/// A plotters backend that records the figure's shapes, `width` × `height` px.
pub struct Recorder {
    width: u32,
    height: u32,
    shapes: Rc<RefCell<Vec<Shape>>>,
}

/// The shapes a [`Recorder`] keeps, read back after plotters is done.
#[derive(Clone, Default)]
pub struct Shapes(Rc<RefCell<Vec<Shape>>>);

impl Shapes {
    /// A recorder for a picture `width` × `height` px, as a plotters drawing area.
    pub fn area(&self, width: usize, height: usize) -> DrawingArea<Recorder, Shift> {
        let side = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        Recorder {
            width: side(width),
            height: side(height),
            shapes: Rc::clone(&self.0),
        }
        .into_drawing_area()
    }

    /// One more shape, drawn after those before it.
    pub fn push(&self, shape: Shape) {
        self.0.borrow_mut().push(shape);
    }

    /// Everything recorded, in drawing order.
    pub fn take(&self) -> Vec<Shape> {
        std::mem::take(&mut self.0.borrow_mut())
    }
}

fn rgb(color: BackendColor) -> [u8; 3] {
    [color.rgb.0, color.rgb.1, color.rgb.2]
}

#[allow(clippy::cast_sign_loss)] // clamped at zero first
fn at_least_zero(value: i32) -> usize {
    value.max(0) as usize
}

/// A plotters colour as opacity 0..=255.
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to a byte
fn opacity(color: BackendColor) -> u8 {
    (color.alpha.clamp(0.0, 1.0) * 255.0).round() as u8
}

impl Recorder {
    fn push(&self, shape: Shape) {
        self.shapes.borrow_mut().push(shape);
    }

    /// A filled box covering pixels `x0..=x1`, `y0..=y1`.
    fn fill_box(&self, (x0, y0): BackendCoord, (x1, y1): BackendCoord, color: BackendColor) {
        let (left, right) = (x0.min(x1), x0.max(x1));
        let (top, bottom) = (y0.min(y1), y0.max(y1));
        let (width, height) = (
            at_least_zero(right - left + 1),
            at_least_zero(bottom - top + 1),
        );
        if opacity(color) == 255 {
            self.push(Shape::Rect {
                x: at_least_zero(left),
                y: at_least_zero(top),
                width,
                height,
                rgb: rgb(color),
            });
        } else {
            let (l, t) = (f64::from(left), f64::from(top));
            let (r, b) = (f64::from(right + 1), f64::from(bottom + 1));
            self.push(Shape::Polygon {
                points: vec![[l, t], [r, t], [r, b], [l, b]],
                rgb: rgb(color),
                alpha: opacity(color),
            });
        }
    }
}

impl DrawingBackend for Recorder {
    type ErrorType = NeverFails;

    fn get_size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    fn ensure_prepared(&mut self) -> Drawn {
        Ok(())
    }

    fn present(&mut self) -> Drawn {
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Drawn {
        if color.alpha > 0.0 {
            self.fill_box(point, point, color);
        }
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Drawn {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let width = i32::try_from(style.stroke_width().max(1)).unwrap_or(1);
        // Lines along an axis (axes, ticks, frames) stay crisp: whole pixels, `width` across.
        let before = (width - 1) / 2;
        let after = width - 1 - before;
        if from.1 == to.1 {
            self.fill_box((from.0, from.1 - before), (to.0, to.1 + after), color);
        } else if from.0 == to.0 {
            self.fill_box((from.0 - before, from.1), (to.0 + after, to.1), color);
        } else {
            let centre = |(x, y): BackendCoord| [f64::from(x) + 0.5, f64::from(y) + 0.5];
            self.push(Shape::Line {
                from: centre(from),
                to: centre(to),
                width_px: f64::from(width),
                rgb: rgb(color),
                alpha: opacity(color),
            });
        }
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Drawn {
        let color = style.color();
        if fill {
            self.fill_box(upper_left, bottom_right, color);
            return Ok(());
        }
        let (l, t) = upper_left;
        let (r, b) = bottom_right;
        for (from, to) in [
            ((l, t), (r, t)),
            ((l, b), (r, b)),
            ((l, t), (l, b)),
            ((r, t), (r, b)),
        ] {
            self.draw_line(from, to, style)?;
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Drawn {
        let points: Vec<BackendCoord> = path.into_iter().collect();
        for pair in points.windows(2) {
            self.draw_line(pair[0], pair[1], style)?;
        }
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        _fill: bool,
    ) -> Drawn {
        let color = style.color();
        self.push(Shape::Dot {
            x: f64::from(center.0) + 0.5,
            y: f64::from(center.1) + 0.5,
            radius_px: f64::from(radius),
            rgb: rgb(color),
        });
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Drawn {
        let color = style.color();
        self.push(Shape::Polygon {
            points: vert
                .into_iter()
                .map(|(x, y)| [f64::from(x) + 0.5, f64::from(y) + 0.5])
                .collect(),
            rgb: rgb(color),
            alpha: opacity(color),
        });
        Ok(())
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Drawn {
        let em_px = style.size();
        let (ascent, descent) = font::extent_px(em_px);
        let anchor = style.anchor();
        let align = match anchor.h_pos {
            HPos::Left => Align::Start,
            HPos::Center => Align::Middle,
            HPos::Right => Align::End,
        };
        // How far below the anchor the baseline is (across it, for turned text).
        let below = match anchor.v_pos {
            VPos::Top => ascent,
            // Centred on the digits, as a tick's label should be.
            VPos::Center => 0.5 * digit_height_px(em_px),
            VPos::Bottom => -descent,
        };
        let (x, y) = (f64::from(pos.0), f64::from(pos.1));
        let (x, y, vertical) = match style.transform() {
            // Turned to read upwards: its top faces left.
            FontTransform::Rotate270 => (x + below, y, true),
            _ => (x, y + below, false),
        };
        self.push(text_shape(text, em_px, (x, y), align, vertical));
        Ok(())
    }

    fn estimate_text_size<TStyle: BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), DrawingErrorKind<NeverFails>> {
        let (ascent, descent) = font::extent_px(style.size());
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // a label's px
        let size = |v: f64| v.ceil().max(0.0) as u32;
        Ok((
            size(font::width_px(text, style.size())),
            size(ascent + descent),
        ))
    }

    fn blit_bitmap(&mut self, _pos: BackendCoord, _size: (u32, u32), _src: &[u8]) -> Drawn {
        // The map's pixels never pass through plotters: they are streamed into their block.
        Ok(())
    }
}

/// A line of text at `em_px`, anchored on its baseline at (x, y) px (turned to read upwards
/// for `vertical`), with its ink rasterised once for the rows.
pub fn text_shape(
    text: &str,
    em_px: f64,
    (x, y): (f64, f64),
    align: Align,
    vertical: bool,
) -> Shape {
    let label = Label {
        text: text.to_owned(),
        em_px,
        x,
        y,
        align,
        vertical,
    };
    let (ink_x, ink_y, ink) = label.ink();
    Shape::Text {
        label,
        ink_x,
        ink_y,
        ink,
    }
}

/// A linear axis over `range` ticked at `ticks` alone: plotters draws the ticks we choose (the
/// page's), never its own.
pub struct Ticked {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

/// An axis over `range` with our `ticks`.
pub fn ticked(range: std::ops::Range<f64>, ticks: Vec<f64>) -> Ticked {
    Ticked {
        linear: range.into(),
        ticks,
    }
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, _hint: Hint) -> Vec<f64> {
        self.ticks.clone()
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

/// The height of a digit's ink above the baseline at `em_px`, px.
pub fn digit_height_px(em_px: f64) -> f64 {
    #[allow(clippy::cast_precision_loss)] // a glyph's height
    let height = -font::rasterise("0", em_px).top as f64;
    height
}

/// The figures' text style at `em_px`, in [`FIGURE_INK_SRGB`].
pub fn text_style(em_px: f64) -> TextStyle<'static> {
    let [r, g, b] = FIGURE_INK_SRGB;
    ("sans-serif", em_px).into_font().color(&RGBColor(r, g, b))
}

/// The ink as a plotters colour.
pub fn ink() -> RGBColor {
    let [r, g, b] = FIGURE_INK_SRGB;
    RGBColor(r, g, b)
}

/// Keeps the marks (position along an axis, label), from the lowest position up, that do not
/// come within `gap` px of the one kept before, each `extent` px long.
pub fn spaced<T>(mut marks: Vec<(f64, T)>, extent: impl Fn(&T) -> f64, gap: f64) -> Vec<(f64, T)> {
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut kept: Vec<(f64, T)> = Vec::new();
    let mut last_end = f64::NEG_INFINITY;
    for (centre, mark) in marks {
        let half = 0.5 * extent(&mark);
        if centre - half >= last_end + gap {
            last_end = centre + half;
            kept.push((centre, mark));
        }
    }
    kept
}

/// Where a colour bar sits and how its marks are drawn, px.
pub struct ColourBar {
    /// Left.
    pub x: usize,
    /// Top.
    pub y: usize,
    /// Width.
    pub width: usize,
    /// Height.
    pub height: usize,
    /// The text's em.
    pub text_px: f64,
    /// Tick marks' length.
    pub tick_px: usize,
    /// Lines' width.
    pub line_px: usize,
    /// Room for the labels on the left (0: none) and on the right.
    pub left_room_px: usize,
    /// Room for the labels on the right.
    pub right_room_px: usize,
}

impl ColourBar {
    /// The height of `fraction` (0 at the bottom, 1 at the top) on the bar, px.
    pub fn at(&self, fraction: f64) -> f64 {
        #[allow(clippy::cast_precision_loss)] // a picture's coordinates
        let (y, height) = (self.y as f64, self.height as f64);
        y + (1.0 - fraction) * (height - 1.0)
    }

    /// Draws the bar of `scale`: its gradient in a frame, its right ticks and left marks laid out
    /// by a plotters chart over the bar's fractions (the marks our own, spaced so no two labels
    /// meet), and the regular end's line across it.
    pub fn draw(&self, shapes: &Shapes, canvas: (usize, usize), scale: &BarScale) {
        let area = shapes.area(canvas.0, canvas.1);
        let line = self.line_px;
        shapes.push(Shape::Rect {
            x: self.x.saturating_sub(line),
            y: self.y.saturating_sub(line),
            width: self.width + 2 * line,
            height: self.height + 2 * line,
            rgb: twolinks_colour::FIGURE_FRAME_SRGB,
        });
        shapes.push(Shape::Bar {
            x: self.x,
            y: self.y,
            width: self.width,
            height: self.height,
        });
        let digit = digit_height_px(self.text_px);
        let gap = 0.4 * self.text_px;
        let keep = |marks: &[twolinks_colour::legend::BarMark]| -> Vec<(f64, String)> {
            let placed = marks
                .iter()
                .map(|m| (self.at(m.fraction), m.label.clone()))
                .collect();
            spaced(placed, |_| digit, gap)
        };
        let right = keep(&scale.right);
        let left = keep(&scale.left);
        // The chart's plotting area is the bar; its label areas are the rooms either side, the
        // frame's line outside it.
        let left_room = if left.is_empty() {
            0
        } else {
            self.left_room_px
        };
        let to_i32 = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
        let chart_area = area.shrink(
            (
                to_i32(self.x.saturating_sub(line + left_room)),
                to_i32(self.y),
            ),
            (
                to_i32(left_room + 2 * line + self.width + self.right_room_px),
                to_i32(self.height),
            ),
        );
        let chart_area = chart_area.margin(0, 0, to_i32(line), to_i32(line));
        let height = self.height;
        let y_of = move |px_y: f64| {
            #[allow(clippy::cast_precision_loss)]
            let h = (height - 1).max(1) as f64;
            1.0 - px_y / h
        };
        let fractions = |marks: &[(f64, String)]| {
            marks
                .iter()
                .map(|(p, _)| y_of(p - f64::from(to_i32(self.y))))
                .collect::<Vec<f64>>()
        };
        let label_of = |marks: Vec<(f64, String)>| {
            move |value: &f64| {
                marks
                    .iter()
                    .find(|(p, _)| (y_of(*p - f64::from(to_i32(self.y))) - value).abs() < 1e-9)
                    .map(|(_, label)| label.clone())
                    .unwrap_or_default()
            }
        };
        let mut builder = ChartBuilder::on(&chart_area);
        builder
            .set_label_area_size(LabelAreaPosition::Left, to_i32(left_room))
            .set_label_area_size(LabelAreaPosition::Right, to_i32(self.right_room_px));
        let right_points = fractions(&right);
        let left_points = fractions(&left);
        let Ok(chart) =
            builder.build_cartesian_2d(ticked(0.0..1.0, Vec::new()), ticked(0.0..1.0, left_points))
        else {
            return;
        };
        // The seconds (or s⁻¹) on a second scale of the same bar, on its right.
        let mut chart =
            chart.set_secondary_coord(ticked(0.0..1.0, Vec::new()), ticked(0.0..1.0, right_points));
        let axis_style = ShapeStyle {
            color: ink().to_rgba(),
            filled: true,
            stroke_width: u32::try_from(line).unwrap_or(1),
        };
        let style = text_style(self.text_px);
        let tick = to_i32(self.tick_px);
        let left_labels = label_of(left);
        let right_labels = label_of(right);
        if left_room > 0 {
            let _ = chart
                .configure_mesh()
                .disable_mesh()
                .disable_x_axis()
                .y_labels(64)
                .y_label_formatter(&left_labels)
                .label_style(style.clone())
                .axis_style(axis_style)
                .set_tick_mark_size(LabelAreaPosition::Left, tick)
                .draw();
        }
        let _ = chart
            .configure_secondary_axes()
            .y_labels(64)
            .y_label_formatter(&right_labels)
            .label_style(style)
            .axis_style(axis_style)
            .set_tick_mark_size(LabelAreaPosition::Right, tick)
            .draw();
        if let Some(regular) = &scale.regular {
            shapes.push(Shape::Rect {
                x: self.x,
                y: crate::map::legend::px(self.at(regular.fraction)).saturating_sub(line / 2),
                width: self.width,
                height: line.max(2),
                rgb: FIGURE_INK_SRGB,
            });
        }
    }
}

/// How a figure without a map is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureFormat {
    /// Pixels, as the figure's rows are drawn.
    Png,
    /// Vector graphics, the text as text ([`super::svg::write_figure`]).
    Svg,
}

/// Writes `canvas` (a figure with no map inside) to `out` as `format`; `title` names the SVG.
pub fn write_figure(
    canvas: &Canvas,
    format: FigureFormat,
    title: &str,
    mut out: Output,
) -> Result<(), CliError> {
    match format {
        FigureFormat::Svg => super::svg::write_figure(out, canvas, title),
        FigureFormat::Png => {
            let subject = out.subject().to_owned();
            let failed = |e: &dyn std::fmt::Display| CliError::new(&subject, e);
            let side = |n: usize| u32::try_from(n).map_err(|e| failed(&e));
            let (width, height) = (side(canvas.width)?, side(canvas.height)?);
            // Borrowed, so the file's buffer is flushed and its errors reported at the end.
            let mut encoder = png::Encoder::new(&mut out, width, height);
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            let mut writer = encoder.write_header().map_err(|e| failed(&e))?;
            // A figure is a few MB whole; only the map, of any size, needs streaming.
            let mut image = vec![0_u8; 3 * canvas.width * canvas.height];
            for (y, row) in image.chunks_exact_mut(3 * canvas.width).enumerate() {
                canvas.row(y, None, row);
            }
            writer.write_image_data(&image).map_err(|e| failed(&e))?;
            writer.finish().map_err(|e| failed(&e))?;
            out.finish()
        }
    }
}
