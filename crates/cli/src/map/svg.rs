//! The map as an SVG, for papers: the legend's shapes as vector graphics (its labels as text,
//! set in DejaVu Sans where the reader has it), and the map's pixels as a PNG inside it, one
//! pixel a cell, drawn unsmoothed. Streamed like the PNG: the map's rows are encoded into the
//! image's base64 data URL as they arrive. The figures without a map (the section, the
//! chaos-by-energy curve) are their shapes alone ([`write_figure`]).

use super::legend::{Canvas, Shape, title};
use super::png::PngWriter;
use super::run::MapRunSpec;
use super::{MapRow, Output, PixelColours};
use crate::CliError;
use crate::font::{Align, Label, SVG_FONT_FAMILY};
use base64::engine::general_purpose::STANDARD;
use base64::write::EncoderWriter;
use std::cell::RefCell;
use std::fmt::Write as _;
use std::io::Write;
use std::rc::Rc;
use twolinks_colour::{FIGURE_BACKGROUND_SRGB, FIGURE_INK_SRGB, number_label, to_srgb8, viridis};

/// Stops of the colour bar's gradient: viridis is smooth, and 65 keep it within a level of
/// the PNG's bar.
const GRADIENT_STOPS: u16 = 65;

/// The base64 encoder into the file, shared so the SVG's end can be written once the PNG
/// inside it is finished.
#[derive(Clone)]
struct DataUrl(Rc<RefCell<EncoderWriter<'static, base64::engine::GeneralPurpose, Output>>>);

impl Write for DataUrl {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().write(bytes)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.0.borrow_mut().flush()
    }
}

/// Writes the SVG as the map's rows arrive, top first.
pub struct SvgWriter {
    png: PngWriter<DataUrl>,
    data_url: DataUrl,
    subject: String,
}

fn hex(rgb: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2])
}

/// An opacity attribute, none for an opaque shape.
fn opacity(alpha: u8, attribute: &str) -> String {
    if alpha == 255 {
        String::new()
    } else {
        format!(
            " {attribute}=\"{}\"",
            number_label(f64::from(alpha) / 255.0)
        )
    }
}

/// `value` px, with at most two decimals.
fn coordinate(value: f64) -> String {
    let rounded = (value * 100.0).round() / 100.0;
    format!("{rounded}")
}

/// Text as SVG character data.
fn escaped(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn text_element(label: &Label) -> String {
    let anchor = match label.align {
        Align::Start => "start",
        Align::Middle => "middle",
        Align::End => "end",
    };
    let (x, y) = (coordinate(label.x), coordinate(label.y));
    let turn = if label.vertical {
        format!(" transform=\"rotate(-90 {x} {y})\"")
    } else {
        String::new()
    };
    format!(
        "<text x=\"{x}\" y=\"{y}\" font-size=\"{}\" text-anchor=\"{anchor}\"{turn}>{}</text>\n",
        coordinate(label.em_px),
        escaped(&label.text)
    )
}

/// Everything but the map's pixels, and the start of the image that holds them.
fn head(canvas: &Canvas, run: &MapRunSpec) -> String {
    let mut svg = shapes_svg(
        canvas,
        &format!("TwoLinks chaos map, {0}×{0}: {1}", run.size, title(run)),
    );
    if let Some(block) = canvas.map {
        let _ = write!(
            svg,
            "<image x=\"{}\" y=\"{}\" width=\"{2}\" height=\"{2}\" preserveAspectRatio=\"none\" \
             image-rendering=\"pixelated\" style=\"image-rendering:pixelated\" \
             href=\"data:image/png;base64,",
            block.x, block.y, block.size
        );
    }
    svg
}

/// A figure without a map (a section, the chaos-by-energy curve): its shapes as SVG, to `out`.
pub fn write_figure(mut out: Output, canvas: &Canvas, title: &str) -> Result<(), CliError> {
    let mut svg = shapes_svg(canvas, title);
    svg.push_str("</svg>\n");
    out.write(svg.as_bytes())?;
    out.finish()
}

/// The SVG's opening, titled `title`, and the canvas's shapes, its text last and on top.
fn shapes_svg(canvas: &Canvas, title: &str) -> String {
    let (width, height) = (canvas.width, canvas.height);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\">\n<title>{}</title>\n",
        escaped(title)
    );
    svg.push_str("<defs><linearGradient id=\"colour-bar\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">");
    for k in 0..GRADIENT_STOPS {
        let fraction = f32::from(k) / f32::from(GRADIENT_STOPS - 1);
        let _ = write!(
            svg,
            "<stop offset=\"{}\" stop-color=\"{}\"/>",
            number_label(f64::from(fraction)),
            hex(to_srgb8(viridis(fraction)))
        );
    }
    svg.push_str("</linearGradient></defs>\n");
    let _ = writeln!(
        svg,
        "<rect width=\"{width}\" height=\"{height}\" fill=\"{}\"/>",
        hex(FIGURE_BACKGROUND_SRGB)
    );
    let mut texts = String::new();
    for shape in canvas.shapes() {
        match shape {
            Shape::Rect {
                x,
                y,
                width,
                height,
                rgb,
            } => {
                let _ = writeln!(
                    svg,
                    "<rect x=\"{x}\" y=\"{y}\" width=\"{width}\" height=\"{height}\" fill=\"{}\"/>",
                    hex(*rgb)
                );
            }
            Shape::Bar {
                x,
                y,
                width,
                height,
            } => {
                let _ = writeln!(
                    svg,
                    "<rect x=\"{x}\" y=\"{y}\" width=\"{width}\" height=\"{height}\" fill=\"url(#colour-bar)\"/>"
                );
            }
            Shape::Line {
                from,
                to,
                width_px,
                rgb,
                alpha,
            } => {
                let _ = writeln!(
                    svg,
                    "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"{}/>",
                    coordinate(from[0]),
                    coordinate(from[1]),
                    coordinate(to[0]),
                    coordinate(to[1]),
                    hex(*rgb),
                    coordinate(*width_px),
                    opacity(*alpha, "stroke-opacity")
                );
            }
            Shape::Dot {
                x,
                y,
                radius_px,
                rgb,
            } => {
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>",
                    coordinate(*x),
                    coordinate(*y),
                    coordinate(*radius_px + 0.5),
                    hex(*rgb)
                );
            }
            Shape::Polygon { points, rgb, alpha } => {
                let corners: Vec<String> = points
                    .iter()
                    .map(|p| format!("{},{}", coordinate(p[0]), coordinate(p[1])))
                    .collect();
                let _ = writeln!(
                    svg,
                    "<polygon points=\"{}\" fill=\"{}\"{}/>",
                    corners.join(" "),
                    hex(*rgb),
                    opacity(*alpha, "fill-opacity")
                );
            }
            Shape::Text { label, .. } => texts.push_str(&text_element(label)),
        }
    }
    let _ = write!(
        svg,
        "<g font-family=\"{SVG_FONT_FAMILY}\" fill=\"{}\">\n{texts}</g>\n",
        hex(FIGURE_INK_SRGB)
    );
    svg
}

impl SvgWriter {
    /// Writes the legend and opens the map's image; `canvas` lays out the picture of `run`.
    pub fn new(mut out: Output, canvas: &Canvas, run: &MapRunSpec) -> Result<Self, CliError> {
        let subject = out.subject().to_owned();
        out.write(head(canvas, run).as_bytes())?;
        let data_url = DataUrl(Rc::new(RefCell::new(EncoderWriter::new(out, &STANDARD))));
        let size = canvas.map.map_or(0, |block| block.size);
        let png = PngWriter::into_writer(
            data_url.clone(),
            subject.clone(),
            Canvas::bare(size),
            PixelColours::of(run),
        )?;
        Ok(Self {
            png,
            data_url,
            subject,
        })
    }

    /// The map's next row from the top.
    pub fn map_row(&mut self, row: &MapRow) -> Result<(), CliError> {
        self.png.map_row(row)
    }

    /// Closes the image and the SVG.
    pub fn finish(self) -> Result<(), CliError> {
        let Self {
            png,
            data_url,
            subject,
        } = self;
        png.finish()?;
        let mut encoder = Rc::try_unwrap(data_url.0)
            .map_err(|_| CliError::new(&subject, "the map's image is still being written"))?
            .into_inner();
        let mut out = encoder.finish().map_err(|e| CliError::new(&subject, e))?;
        out.write(b"\"/>\n</svg>\n")?;
        out.finish()
    }
}
