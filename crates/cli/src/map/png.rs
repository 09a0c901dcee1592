//! The map as an RGB PNG, streamed: the canvas's rows are encoded as the map's rows arrive
//! from the top (θb₀ up, the CPU map's `image_row`), so memory holds one row whatever the
//! size. Pixels are coloured by their run's quantity ([`PixelColours`]: flip times on viridis
//! by their logarithm, "not yet" grey and "never" black, the page's colouring; or λ_T on
//! viridis, linear).

use super::legend::Canvas;
use super::{MapRow, Output, PixelColours};
use crate::CliError;
use std::io::Write;

/// The colours of one map row, RGB.
pub fn row_rgb(row: &MapRow, colours: PixelColours, rgb: &mut Vec<u8>) {
    rgb.clear();
    for cell in &row.cells {
        rgb.extend_from_slice(&colours.srgb8(cell));
    }
}

/// Encodes a canvas row by row into `W` (a file, or the SVG's data URL); map rows are pushed
/// top first.
pub struct PngWriter<W: Write + 'static = Output> {
    writer: png::StreamWriter<'static, W>,
    canvas: Canvas,
    colours: PixelColours,
    next_y: usize,
    row: Vec<u8>,
    map_rgb: Vec<u8>,
    subject: String,
}

fn encode_error(subject: &str, error: impl std::fmt::Display) -> CliError {
    CliError::new(subject, error)
}

impl PngWriter {
    /// Writes the header and the canvas down to the map's first row.
    pub fn new(out: Output, canvas: Canvas, colours: PixelColours) -> Result<Self, CliError> {
        let subject = out.subject().to_owned();
        Self::into_writer(out, subject, canvas, colours)
    }
}

impl<W: Write + 'static> PngWriter<W> {
    /// As [`PngWriter::new`], into any writer; `subject` names it in errors.
    pub fn into_writer(
        out: W,
        subject: String,
        canvas: Canvas,
        colours: PixelColours,
    ) -> Result<Self, CliError> {
        let side = |n: usize| u32::try_from(n).map_err(|e| encode_error(&subject, e));
        let mut encoder = png::Encoder::new(out, side(canvas.width)?, side(canvas.height)?);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let writer = encoder
            .write_header()
            .and_then(png::Writer::into_stream_writer)
            .map_err(|e| encode_error(&subject, e))?;
        let mut this = Self {
            writer,
            row: vec![0; 3 * canvas.width],
            canvas,
            colours,
            next_y: 0,
            map_rgb: Vec::new(),
            subject,
        };
        let first_map_row = this.canvas.map.map_or(this.canvas.height, |block| block.y);
        this.rows_until(first_map_row)?;
        Ok(this)
    }

    fn rows_until(&mut self, end_y: usize) -> Result<(), CliError> {
        while self.next_y < end_y {
            self.canvas.row(self.next_y, None, &mut self.row);
            self.writer
                .write_all(&self.row)
                .map_err(|e| encode_error(&self.subject, e))?;
            self.next_y += 1;
        }
        Ok(())
    }

    /// The map's next row from the top.
    pub fn map_row(&mut self, row: &MapRow) -> Result<(), CliError> {
        row_rgb(row, self.colours, &mut self.map_rgb);
        self.canvas
            .row(self.next_y, Some(&self.map_rgb), &mut self.row);
        self.writer
            .write_all(&self.row)
            .map_err(|e| encode_error(&self.subject, e))?;
        self.next_y += 1;
        Ok(())
    }

    /// The rest of the canvas, then the file's end.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.rows_until(self.canvas.height)?;
        let subject = self.subject.clone();
        self.writer.finish().map_err(|e| encode_error(&subject, e))
    }
}
