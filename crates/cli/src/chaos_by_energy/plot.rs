//! The chaos-by-energy figure: the chaotic fraction against energy, a band of ±1 binomial
//! standard error round it, the potential's minimum and maximum and the energies at which each
//! link can first flip marked as labelled vertical lines, the run in the title. plotters lays out
//! the axes (our round ticks), the band, the curve and the marks on the figures' recording
//! backend ([`crate::map::plotting`]); the text is the map legend's ([`crate::font`]), in the
//! figures' colours, and the shapes are written as a PNG or an SVG.

use super::ChaosByEnergyRun;
use crate::CliError;
use crate::font::{self, Align};
use crate::map::Output;
use crate::map::legend::Canvas;
use crate::map::plotting::{
    FigureFormat, Shapes, ink, text_shape, text_style, ticked, write_figure,
};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters_backend::FontTransform;
use plotters_backend::text_anchor::{HPos, Pos, VPos};
use twolinks_colour::{
    FIGURE_BACKGROUND_SRGB, FIGURE_FRAME_SRGB, number_label, round_ticks, to_srgb8, viridis,
};
use twolinks_core::Model;
use twolinks_core::chaos_by_energy::EnergyChaos;

const WIDTH_PX: usize = 1200;
const HEIGHT_PX: usize = 800;
const TEXT_PX: f64 = 17.0;
/// The plot area: left, top, right, bottom, px.
const AREA: [i32; 4] = [96, 92, 1170, 676];
/// The fraction axis runs a little past 0 and 1 so the curve at either end stays clear of the
/// frame.
const FRACTION_RANGE: [f64; 2] = [-0.03, 1.05];
/// The energy marks' dashes.
const MARK_SRGB: [u8; 3] = [236, 150, 90];
/// A dash and the gap after it, px.
const DASH_PX: (u32, u32) = (8, 6);

fn colour([r, g, b]: [u8; 3]) -> RGBColor {
    RGBColor(r, g, b)
}

#[allow(clippy::cast_precision_loss)] // a picture's coordinates
fn f(value: i32) -> f64 {
    f64::from(value)
}

#[allow(clippy::cast_possible_truncation)] // a label's length in px
fn whole_px(value: f64) -> i32 {
    value.round() as i32
}

/// The colour of the curve, its band and its marks.
fn curve_srgb() -> [u8; 3] {
    to_srgb8(viridis(0.8))
}

/// A constant for the title: three significant digits, as `3.33e−4` for small ones.
fn constant_label(value: f64) -> String {
    if value != 0.0 && value.abs() < 1e-3 {
        let exponent = value.abs().log10().floor();
        let mantissa = value / 10_f64.powf(exponent);
        format!("{}e{}", number_label(mantissa), number_label(exponent))
    } else {
        number_label(value)
    }
}

/// The run's link constants for the title's second line.
fn params_line(run: &ChaosByEnergyRun) -> String {
    let p = &run.params;
    let n = constant_label;
    format!(
        "links: l_a {} m, l_b {} m, m_a {} kg, m_b {} kg, I_a {} kg·m², I_b {} kg·m², x_a {} m, x_b {} m, x_p {} m",
        n(p.l_a),
        n(p.l_b),
        n(p.m_a),
        n(p.m_b),
        n(p.i_a),
        n(p.i_b),
        n(p.x_a),
        n(p.x_b),
        n(p.x_p),
    )
}

/// The title lines: what is counted and how, and the links' constants.
fn titles(run: &ChaosByEnergyRun, model: &Model) -> [String; 2] {
    [
        format!(
            "Chaotic share of the energy surface, g = ({}, {}) m/s²: λ_T > {} s⁻¹ over T = {} s, {} starts per energy",
            number_label(run.params.g_x),
            number_label(run.params.g_y),
            number_label(run.settings.threshold_for(model)),
            number_label(run.settings.duration_secs),
            run.settings.samples
        ),
        params_line(run),
    ]
}

/// The figure of `results` (in the grid's order), written to `out` as `format`.
#[allow(clippy::too_many_lines)] // one figure, read top to bottom
pub fn write(
    run: &ChaosByEnergyRun,
    model: &Model,
    results: &[EnergyChaos],
    format: FigureFormat,
    out: Output,
) -> Result<(), CliError> {
    let shapes = Shapes::default();
    let [left, top, right, bottom] = AREA;
    let (lo_j, hi_j) = (run.grid.first_j, run.grid.last_j);
    let pad_j = 0.02 * (hi_j - lo_j);
    let (x_min, x_max) = (lo_j - pad_j, hi_j + pad_j);
    let [f0, f1] = FRACTION_RANGE;
    let curve = colour(curve_srgb());
    let mark = colour(MARK_SRGB);
    let frame = colour(FIGURE_FRAME_SRGB);
    let background = colour(FIGURE_BACKGROUND_SRGB);
    let [title, subtitle] = titles(run, model);
    shapes.push(text_shape(
        &title,
        TEXT_PX,
        (20.0, 30.0),
        Align::Start,
        false,
    ));
    shapes.push(text_shape(
        &subtitle,
        TEXT_PX,
        (20.0, 56.0),
        Align::Start,
        false,
    ));
    let root = shapes.area(WIDTH_PX, HEIGHT_PX);
    // The chart's label areas are the room left and below the plot area, which is AREA exactly.
    let (y_room, x_room) = (left, 40);
    let area = root
        .clone()
        .shrink((0, top), (right - left + y_room, bottom - top + x_room));
    let mut builder = ChartBuilder::on(&area);
    builder
        .set_label_area_size(LabelAreaPosition::Left, y_room)
        .set_label_area_size(LabelAreaPosition::Bottom, x_room);
    let fraction_ticks: Vec<f64> = (0..=5).map(|k| 0.2 * f64::from(k)).collect();
    let plotted = builder.build_cartesian_2d(
        ticked(x_min..x_max, round_ticks(x_min, x_max)),
        ticked(f0..f1, fraction_ticks),
    );
    if let Ok(mut chart) = plotted {
        let label = |v: &f64| number_label(*v);
        // A third of the frame's colour on the ground, opaque: crisp one-pixel lines.
        let faint = RGBColor(
            FIGURE_FRAME_SRGB[0] / 3 + FIGURE_BACKGROUND_SRGB[0] * 2 / 3,
            FIGURE_FRAME_SRGB[1] / 3 + FIGURE_BACKGROUND_SRGB[1] * 2 / 3,
            FIGURE_FRAME_SRGB[2] / 3 + FIGURE_BACKGROUND_SRGB[2] * 2 / 3,
        );
        let _ = chart
            .configure_mesh()
            .x_labels(64)
            .y_labels(64)
            .x_label_formatter(&label)
            .y_label_formatter(&label)
            .label_style(text_style(TEXT_PX))
            .bold_line_style(faint.stroke_width(1))
            .light_line_style(TRANSPARENT)
            .axis_style(ink().stroke_width(2))
            .set_all_tick_mark_size(7)
            .draw();
        // The energies where the well changes, each labelled up its line.
        let marks: Vec<(f64, &str)> = [
            (run.marks.minimum_j, "minimum: the rest pose"),
            (run.marks.outer_flip_j, "outer link B can first flip"),
            (run.marks.inner_flip_j, "inner link A can first flip"),
            (run.marks.maximum_j, "maximum: both links up"),
        ]
        .into_iter()
        .filter(|(energy_j, _)| (x_min..=x_max).contains(energy_j))
        .collect();
        for &(energy_j, _) in &marks {
            let _ = chart.draw_series(DashedLineSeries::new(
                [(energy_j, f1), (energy_j, f0)],
                DASH_PX.0,
                DASH_PX.1,
                mark.stroke_width(2),
            ));
        }
        // The band of ±1 standard error: along the top edge and back along the bottom.
        let band: Vec<(f64, f64)> = results
            .iter()
            .map(|r| (r.energy_j, r.chaotic_fraction + r.standard_error))
            .chain(
                results
                    .iter()
                    .rev()
                    .map(|r| (r.energy_j, r.chaotic_fraction - r.standard_error)),
            )
            .collect();
        let _ = chart.draw_series(std::iter::once(Polygon::new(
            band,
            curve.mix(0.35).filled(),
        )));
        let _ = chart.draw_series(LineSeries::new(
            results.iter().map(|r| (r.energy_j, r.chaotic_fraction)),
            curve.stroke_width(3),
        ));
        let _ = chart.draw_series(results.iter().map(|r| {
            EmptyElement::at((r.energy_j, r.chaotic_fraction))
                + Rectangle::new([(-3, -3), (3, 3)], curve.filled())
        }));
        // The frame, over the band's edges and the axes' lines (drawn just outside the plot).
        let _ = root.draw(&Rectangle::new(
            [(left - 1, top - 1), (right - 1, bottom)],
            frame.stroke_width(2),
        ));
        // The marks' labels up their lines from the plot's bottom, on a backing so the curve never
        // hides them.
        let turned = text_style(TEXT_PX)
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Left, VPos::Bottom));
        for (energy_j, words) in marks {
            let length = whole_px(font::width_px(words, TEXT_PX));
            let _ = chart.draw_series(std::iter::once(
                EmptyElement::at((energy_j, f0))
                    + Rectangle::new(
                        [(-24, -15 - length), (-3, -9)],
                        background.mix(0.8).filled(),
                    )
                    + Text::new(words.to_owned(), (-3, -12), turned.clone()),
            ));
        }
    }
    // The key, under the axis's title, clear of every curve.
    let (key_x, key_y) = (left, bottom + 84);
    let _ = root.draw(&Rectangle::new(
        [(key_x, key_y), (key_x + 35, key_y + 17)],
        curve.mix(0.35).filled(),
    ));
    let _ = root.draw(&PathElement::new(
        [(key_x, key_y + 9), (key_x + 36, key_y + 9)],
        curve.stroke_width(3),
    ));
    let _ = root.draw(&Rectangle::new(
        [(key_x + 15, key_y + 6), (key_x + 21, key_y + 12)],
        curve.filled(),
    ));
    let key_text = "share of starts with λ_T above the threshold, band ±1 standard error";
    let text_x = f(key_x + 48);
    shapes.push(text_shape(
        key_text,
        TEXT_PX,
        (text_x, f(key_y + 15)),
        Align::Start,
        false,
    ));
    let second_x = key_x + 48 + whole_px(font::width_px(key_text, TEXT_PX)) + 40;
    let _ = root.draw(&DashedPathElement::new(
        [(second_x + 18, key_y - 2), (second_x + 18, key_y + 20)],
        DASH_PX.0,
        DASH_PX.1,
        mark.stroke_width(2),
    ));
    shapes.push(text_shape(
        "energies where the well changes",
        TEXT_PX,
        (f(second_x + 36), f(key_y + 15)),
        Align::Start,
        false,
    ));
    shapes.push(text_shape(
        "energy (J)",
        TEXT_PX,
        (0.5 * f(left + right), f(bottom + 62)),
        Align::Middle,
        false,
    ));
    shapes.push(text_shape(
        "chaotic fraction",
        TEXT_PX,
        (34.0, 0.5 * f(top + bottom)),
        Align::Middle,
        true,
    ));
    // The figure is its fixed size, however far the title's words reach.
    let mut canvas = Canvas::from_shapes(shapes.take(), 0, None);
    canvas.width = WIDTH_PX;
    canvas.height = HEIGHT_PX;
    write_figure(&canvas, format, &title, out)
}

#[cfg(test)]
mod tests {
    use super::constant_label;

    #[test]
    fn small_constants_read_as_three_digits_and_a_power_of_ten() {
        assert_eq!(constant_label(5e-6), "5e−6");
        assert_eq!(constant_label(0.1 * 0.04 / 12.0), "3.33e−4");
        assert_eq!(constant_label(0.075), "0.075");
    }
}
