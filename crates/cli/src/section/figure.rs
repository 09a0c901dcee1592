//! The section as a PNG or an SVG: the points on a light square, θb from down across and p_b up, each
//! coloured by its orbit's λ_T on the Lyapunov map's viridis (linear from 0), the energy's
//! boundary `|p_b| = √(2·M₄₄·(E − V))` drawn round them, with a title, ticked axes and a colour
//! bar. plotters lays out the axes and the scatter on the figures' recording backend, and the
//! bar is the chaos map's ([`crate::map::plotting::ColourBar`]).

use super::SectionRun;
use crate::CliError;
use crate::font;
use crate::font::Align;
use crate::map::Output;
use crate::map::legend::{Canvas, Metrics, Shape, px};
use crate::map::plotting::{
    ColourBar, FigureFormat, Shapes, ink, text_shape, text_style, ticked, write_figure,
};
use plotters::prelude::*;
use twolinks_colour::legend::{BarMark, BarScale, LYAPUNOV_BAR_TITLE, per_second_label};
use twolinks_colour::{
    FIGURE_FRAME_SRGB, SECTION_BOUNDARY_SRGB, SECTION_GROUND_SRGB, degree_ticks, lyapunov_fraction,
    lyapunov_srgb8, number_label, round_ticks, round_ticks_from_zero,
};

/// The plot's side, px.
const PLOT_PX: usize = 800;

#[allow(clippy::cast_precision_loss)] // a picture's coordinates
fn f(value: usize) -> f64 {
    value as f64
}

/// The plot's window: θb from down, rad, and p_b, J·s.
struct Window {
    theta_b_rad: [f64; 2],
    p_b: [f64; 2],
}

impl Window {
    fn of(run: &SectionRun) -> Self {
        let (theta_b_rad, p_b) = run.section.plot_window();
        Self { theta_b_rad, p_b }
    }
}

/// The figure's title lines.
fn titles(run: &SectionRun) -> [String; 2] {
    let params = run.section.model().params();
    [
        format!(
            "Poincaré section at E = {} J, {}",
            number_label(run.section.energy_j()),
            run.params_name
        ),
        format!(
            "a point each time link A passes straight down swinging forward (θa = down, ωa > 0); {} orbits, up to {} passes each, g = ({}, {}) m/s²",
            run.orbits.len(),
            run.crossings,
            number_label(params.g_x),
            number_label(params.g_y)
        ),
    ]
}

/// Lays the figure out and writes it to `out` as `format`.
#[allow(clippy::too_many_lines)] // one layout, read top to bottom
pub fn write(run: &SectionRun, format: FigureFormat, out: Output) -> Result<(), CliError> {
    let metrics = Metrics { text_px: 15.0 };
    let t = metrics.text_px;
    let (ascent, descent) = font::extent_px(t);
    let (line, tick, gap, margin) = (
        metrics.line_px(),
        metrics.tick_px(),
        metrics.gap_px(),
        metrics.margin_px(),
    );
    let line_height = px(ascent + descent);
    let window = Window::of(run);
    let top_per_sec = run.lyapunov_range_per_sec().1.max(1e-3);
    let shapes = Shapes::default();
    let [title, subtitle] = titles(run);
    shapes.push(text_shape(
        &title,
        t,
        (f(margin), f(margin) + ascent),
        Align::Start,
        false,
    ));
    shapes.push(text_shape(
        &subtitle,
        t,
        (f(margin), f(margin + line_height) + ascent + 0.2 * t),
        Align::Start,
        false,
    ));
    let y0 = margin + 2 * line_height + px(1.1 * t);
    let p_ticks = round_ticks(window.p_b[0], window.p_b[1]);
    let widest = p_ticks
        .iter()
        .map(|&p| font::width_px(&number_label(p), t))
        .fold(0.0, f64::max);
    let axis_tick = tick + line;
    let y_room = 2 * axis_tick + px(widest) + px(0.6 * t) + line_height;
    let x_room = 2 * axis_tick + 2 * line_height + px(0.5 * t);
    let x0 = margin + y_room;
    // The bar's scale: λ_T from 0, its top labelled too.
    let mut right: Vec<BarMark> = round_ticks_from_zero(top_per_sec)
        .into_iter()
        .map(|lambda| BarMark {
            fraction: f64::from(lyapunov_fraction(lambda, top_per_sec)),
            label: per_second_label(lambda),
        })
        .collect();
    right.push(BarMark {
        fraction: 1.0,
        label: per_second_label(top_per_sec),
    });
    let widest_right = right
        .iter()
        .map(|m| font::width_px(&m.label, t))
        .fold(0.0, f64::max);
    let scale = BarScale {
        title: LYAPUNOV_BAR_TITLE,
        right,
        left: Vec::new(),
        regular: None,
        top_per_tau: None,
    };
    let bar = ColourBar {
        x: x0 + PLOT_PX + line + px(1.5 * t),
        y: y0,
        width: metrics.bar_width_px(),
        height: PLOT_PX,
        text_px: t,
        tick_px: tick,
        line_px: line,
        left_room_px: 0,
        right_room_px: px(widest_right) + 2 * tick + gap,
    };
    let room = (
        bar.x + bar.width + bar.right_room_px + 3 * line_height + margin,
        y0 + PLOT_PX + x_room + margin,
    );
    // The plot's frame and ground, the points over it.
    shapes.push(Shape::Rect {
        x: x0 - line,
        y: y0 - line,
        width: PLOT_PX + 2 * line,
        height: PLOT_PX + 2 * line,
        rgb: FIGURE_FRAME_SRGB,
    });
    shapes.push(Shape::Rect {
        x: x0,
        y: y0,
        width: PLOT_PX,
        height: PLOT_PX,
        rgb: SECTION_GROUND_SRGB,
    });
    let to_i32 = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
    let area = shapes.area(room.0, room.1).shrink(
        (to_i32(x0 - y_room), to_i32(y0)),
        (to_i32(y_room + PLOT_PX), to_i32(PLOT_PX + x_room)),
    );
    let [t0, t1] = window.theta_b_rad.map(f64::to_degrees);
    let [p0, p1] = window.p_b;
    let mut builder = ChartBuilder::on(&area);
    builder
        .set_label_area_size(LabelAreaPosition::Left, to_i32(y_room))
        .set_label_area_size(LabelAreaPosition::Bottom, to_i32(x_room));
    let plotted = builder.build_cartesian_2d(
        ticked(
            t0..t1,
            degree_ticks(window.theta_b_rad[0], window.theta_b_rad[1]),
        ),
        ticked(p0..p1, p_ticks),
    );
    if let Ok(mut chart) = plotted {
        let label = |v: &f64| number_label(*v);
        let _ = chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(64)
            .y_labels(64)
            .x_label_formatter(&label)
            .y_label_formatter(&label)
            .label_style(text_style(t))
            .axis_style(ShapeStyle {
                color: ink().to_rgba(),
                filled: true,
                stroke_width: u32::try_from(line).unwrap_or(1),
            })
            .set_all_tick_mark_size(to_i32(axis_tick))
            .draw();
        // The energy's boundary first, a fine curve above and below.
        let samples = 2 * PLOT_PX;
        let boundary_colour = RGBColor(
            SECTION_BOUNDARY_SRGB[0],
            SECTION_BOUNDARY_SRGB[1],
            SECTION_BOUNDARY_SRGB[2],
        );
        for sign in [1.0, -1.0] {
            let mut piece: Vec<(f64, f64)> = Vec::new();
            for k in 0..=samples {
                let theta_b_rad = window.theta_b_rad[0]
                    + (window.theta_b_rad[1] - window.theta_b_rad[0]) * f(k) / f(samples);
                let limit = run.section.p_b_limit(theta_b_rad);
                if limit > 0.0 {
                    piece.push((theta_b_rad.to_degrees(), sign * limit));
                } else if !piece.is_empty() {
                    let _ = chart
                        .draw_series(LineSeries::new(std::mem::take(&mut piece), boundary_colour));
                }
            }
            let _ = chart.draw_series(LineSeries::new(piece, boundary_colour));
        }
        // Chaotic orbits first, so the regular ones' curves lie on top of the sea.
        let mut order: Vec<usize> = (0..run.orbits.len()).collect();
        order.sort_by(|&a, &b| {
            run.orbits[b]
                .lyapunov_per_sec
                .total_cmp(&run.orbits[a].lyapunov_per_sec)
        });
        for index in order {
            let orbit = &run.orbits[index];
            let [r, g, b] = lyapunov_srgb8(Some(orbit.lyapunov_per_sec), top_per_sec);
            let inside = orbit.crossings.iter().filter(|c| {
                (t0..=t1).contains(&c.point.theta_b_rad.to_degrees())
                    && (p0..=p1).contains(&c.point.p_b)
            });
            let _ = chart.draw_series(inside.map(|c| {
                Circle::new(
                    (c.point.theta_b_rad.to_degrees(), c.point.p_b),
                    1,
                    RGBColor(r, g, b).filled(),
                )
            }));
        }
    }
    shapes.push(text_shape(
        "θb from down (°)",
        t,
        (f(x0) + 0.5 * f(PLOT_PX), f(y0 + PLOT_PX + x_room) - descent),
        Align::Middle,
        false,
    ));
    shapes.push(text_shape(
        "p_b (J·s)",
        t,
        (f(margin) + ascent, f(y0) + 0.5 * f(PLOT_PX)),
        Align::Middle,
        true,
    ));
    // λ_T's bar, right of the plot (the chaos map's bar), with its heading beside it.
    bar.draw(&shapes, room, &scale);
    let heading_x = bar.x + bar.width + bar.right_room_px + px(0.8 * t);
    shapes.push(text_shape(
        "λ_T of the point's orbit (finite-time Lyapunov exponent)",
        t,
        (f(heading_x) + ascent, f(y0) + 0.5 * f(PLOT_PX)),
        Align::Middle,
        true,
    ));
    let canvas = Canvas::from_shapes(shapes.take(), margin, None);
    write_figure(&canvas, format, &title, out)
}
