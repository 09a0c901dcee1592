//! The section as a PNG: the points on a light square, θb from down across and p_b up, each
//! coloured by its orbit's λ_T on the Lyapunov map's viridis (linear from 0), the energy's
//! boundary `|p_b| = √(2·M₄₄·(E − V))` drawn round them, with a title, ticked axes and a colour
//! bar. The words, ticks and bar are the chaos map's legend shapes ([`crate::map::legend`]).

use super::SectionRun;
use crate::CliError;
use crate::font;
use crate::font::Align;
use crate::map::Output;
use crate::map::legend::{ColourBar, Layout, MapBlock, Metrics};
use twolinks_colour::{
    FIGURE_INK_SRGB, SECTION_BOUNDARY_SRGB, SECTION_GROUND_SRGB, degree_ticks, lyapunov_fraction,
    lyapunov_srgb8, number_label, round_ticks, round_ticks_from_zero,
};

/// The plot's side, px.
const PLOT_PX: usize = 800;

#[allow(clippy::cast_precision_loss)] // a picture's coordinates
fn f(value: usize) -> f64 {
    value as f64
}

#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
fn px(value: f64) -> usize {
    value.round().max(0.0) as usize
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

    /// The plot's pixel (x across, y down) of a point, fractional.
    fn pixel(&self, theta_b_rad: f64, p_b: f64) -> (f64, f64) {
        let [t0, t1] = self.theta_b_rad;
        let [p0, p1] = self.p_b;
        (
            (theta_b_rad - t0) / (t1 - t0) * f(PLOT_PX),
            (p1 - p_b) / (p1 - p0) * f(PLOT_PX),
        )
    }
}

/// The points drawn into the plot's pixels, RGB, row by row from the top.
fn plot_pixels(run: &SectionRun, window: &Window, top_per_sec: f64) -> Vec<u8> {
    let mut rgb = SECTION_GROUND_SRGB.repeat(PLOT_PX * PLOT_PX);
    let mut dot = |x: f64, y: f64, radius: f64, colour: [u8; 3]| {
        // A dot's pixels: a few px wide, within the plot or just past its edge.
        #[allow(clippy::cast_possible_truncation)]
        let (reach, cx, cy) = (radius.ceil() as i64, x.floor() as i64, y.floor() as i64);
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                let (px_x, px_y) = (cx + dx, cy + dy);
                #[allow(clippy::cast_precision_loss)]
                let (ddx, ddy) = (px_x as f64 + 0.5 - x, px_y as f64 + 0.5 - y);
                if ddx * ddx + ddy * ddy > radius * radius {
                    continue;
                }
                let (Ok(ux), Ok(uy)) = (usize::try_from(px_x), usize::try_from(px_y)) else {
                    continue;
                };
                if ux < PLOT_PX && uy < PLOT_PX {
                    let at = 3 * (uy * PLOT_PX + ux);
                    rgb[at..at + 3].copy_from_slice(&colour);
                }
            }
        }
    };
    // The boundary first, a fine curve of dots.
    let [t0, t1] = window.theta_b_rad;
    let samples = 8 * PLOT_PX;
    for k in 0..=samples {
        let theta_b_rad = t0 + (t1 - t0) * f(k) / f(samples);
        let limit = run.section.p_b_limit(theta_b_rad);
        if limit > 0.0 {
            for p_b in [limit, -limit] {
                let (x, y) = window.pixel(theta_b_rad, p_b);
                dot(x, y, 0.8, SECTION_BOUNDARY_SRGB);
            }
        }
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
        let colour = lyapunov_srgb8(Some(orbit.lyapunov_per_sec), top_per_sec);
        for crossing in &orbit.crossings {
            let (x, y) = window.pixel(crossing.point.theta_b_rad, crossing.point.p_b);
            dot(x, y, 1.3, colour);
        }
    }
    rgb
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

/// Lays the figure out and writes it to `out`.
#[allow(clippy::too_many_lines)] // one layout, read top to bottom
pub fn write_png(run: &SectionRun, out: Output) -> Result<(), CliError> {
    let metrics = Metrics { text_px: 15.0 };
    let t = metrics.text_px;
    let (ascent, descent) = font::extent_px(t);
    #[allow(clippy::cast_precision_loss)] // a glyph's height
    let digit_px = -font::rasterise("0", t).top as f64;
    let (line, tick, gap, margin) = (
        metrics.line_px(),
        metrics.tick_px(),
        metrics.gap_px(),
        metrics.margin_px(),
    );
    let line_height = px(ascent + descent);
    let window = Window::of(run);
    let top_per_sec = run.lyapunov_range_per_sec().1.max(1e-3);
    let mut layout = Layout::new(metrics);
    let [title, subtitle] = titles(run);
    layout.text(&title, f(margin), f(margin) + ascent, Align::Start, false);
    layout.text(
        &subtitle,
        f(margin),
        f(margin + line_height) + ascent + 0.2 * t,
        Align::Start,
        false,
    );
    let y0 = margin + 2 * line_height + px(1.1 * t);
    let p_ticks = round_ticks(window.p_b[0], window.p_b[1]);
    let widest = p_ticks
        .iter()
        .map(|&p| font::width_px(&number_label(p), t))
        .fold(0.0, f64::max);
    let x0 = margin + line_height + px(0.6 * t) + px(widest) + gap + tick + line;
    layout.frame(x0, y0, PLOT_PX, PLOT_PX);
    // θb across.
    let tick_top = y0 + PLOT_PX + line;
    let label_baseline = f(tick_top + tick + gap) + digit_px;
    for deg in degree_ticks(window.theta_b_rad[0], window.theta_b_rad[1]) {
        let (x, _) = window.pixel(deg.to_radians(), 0.0);
        let x = f(x0) + x;
        layout.rect(
            px(x).saturating_sub(line / 2),
            tick_top,
            line,
            tick,
            FIGURE_INK_SRGB,
        );
        layout.text(&number_label(deg), x, label_baseline, Align::Middle, false);
    }
    let axis_title = "θb from down (°)";
    layout.text(
        axis_title,
        f(x0) + 0.5 * f(PLOT_PX),
        label_baseline + descent + f(px(0.5 * t)) + ascent,
        Align::Middle,
        false,
    );
    // p_b up.
    let tick_left = x0 - line - tick;
    for p in p_ticks {
        let (_, y) = window.pixel(0.0, p);
        let y = f(y0) + y;
        layout.rect(
            tick_left,
            px(y).saturating_sub(line / 2),
            tick,
            line,
            FIGURE_INK_SRGB,
        );
        layout.text(
            &number_label(p),
            f(tick_left - gap),
            y + 0.5 * digit_px,
            Align::End,
            false,
        );
    }
    layout.text(
        "p_b (J·s)",
        f(margin) + ascent,
        f(y0) + 0.5 * f(PLOT_PX),
        Align::Middle,
        true,
    );
    // λ_T's bar, right of the plot, with its heading beside it.
    let bar_x = x0 + PLOT_PX + line + px(1.5 * t);
    let bar_width = metrics.bar_width_px();
    layout.frame(bar_x, y0, bar_width, PLOT_PX);
    layout.bar(bar_x, y0, bar_width, PLOT_PX);
    let bar = ColourBar {
        x: bar_x,
        y: y0,
        width: bar_width,
        height: PLOT_PX,
        digit_px,
    };
    let mut labels: Vec<(f64, String)> = round_ticks_from_zero(top_per_sec)
        .into_iter()
        .map(|lambda| {
            (
                bar.at(lyapunov_fraction(lambda, top_per_sec)),
                format!("{} s⁻¹", number_label(lambda)),
            )
        })
        .collect();
    labels.push((bar.at(1.0), format!("{} s⁻¹", number_label(top_per_sec))));
    bar.right_labels(&mut layout, labels);
    let heading_x = layout.right() + px(0.8 * t);
    layout.text(
        "λ_T of the point's orbit (finite-time Lyapunov exponent)",
        f(heading_x) + ascent,
        f(y0) + 0.5 * f(PLOT_PX),
        Align::Middle,
        true,
    );
    let canvas = layout.into_canvas(
        margin,
        Some(MapBlock {
            x: x0,
            y: y0,
            size: PLOT_PX,
        }),
    );
    let pixels = plot_pixels(run, &window, top_per_sec);
    let mut image = vec![0_u8; 3 * canvas.width * canvas.height];
    for (y, row) in image.chunks_exact_mut(3 * canvas.width).enumerate() {
        let plot_row = y
            .checked_sub(y0)
            .filter(|&r| r < PLOT_PX)
            .map(|r| &pixels[3 * r * PLOT_PX..3 * (r + 1) * PLOT_PX]);
        canvas.row(y, plot_row, row);
    }
    let subject = out.subject().to_owned();
    let side = |n: usize| u32::try_from(n).map_err(|e| CliError::new(&subject, e));
    let mut encoder = png::Encoder::new(out, side(canvas.width)?, side(canvas.height)?);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|e| CliError::new(&subject, e))?;
    writer
        .write_image_data(&image)
        .map_err(|e| CliError::new(&subject, e))?;
    writer.finish().map_err(|e| CliError::new(&subject, e))
}
