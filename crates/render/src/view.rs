//! The mapping between the physics plane (metres from the pivot O, y up) and the canvas
//! (CSS pixels from its top-left corner, y down), fitted so the whole reach of the links shows.

use glam::DVec2;

/// Fraction of the canvas's shorter side the links' reach may span from O: room is left for
/// the trace's width and the gravity arrow.
const REACH_FRACTION_OF_HALF_SIDE: f64 = 0.86;

/// Metres ↔ CSS pixels for one canvas size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Where O is drawn, CSS px from the canvas's top-left.
    pub origin_css: DVec2,
    /// CSS pixels per metre.
    pub px_per_m_css: f64,
}

impl View {
    /// O at the canvas centre, scaled so a circle of `reach_m` around it fits.
    pub fn fit(css_width: f64, css_height: f64, reach_m: f64) -> Self {
        let half_side_css = 0.5 * css_width.min(css_height).max(1.0);
        let reach_m = if reach_m.is_finite() && reach_m > 0.0 {
            reach_m
        } else {
            1.0
        };
        Self {
            origin_css: DVec2::new(0.5 * css_width, 0.5 * css_height),
            px_per_m_css: REACH_FRACTION_OF_HALF_SIDE * half_side_css / reach_m,
        }
    }

    /// A point of the physics plane on the canvas, CSS px.
    pub fn to_css(&self, p_m: DVec2) -> DVec2 {
        self.origin_css + DVec2::new(p_m.x, -p_m.y) * self.px_per_m_css
    }

    /// A canvas point in the physics plane, m.
    pub fn to_m(&self, p_css: DVec2) -> DVec2 {
        let d = (p_css - self.origin_css) / self.px_per_m_css;
        DVec2::new(d.x, -d.y)
    }
}

/// A canvas or texture size in device pixels with its device pixel ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// Width, px.
    pub width_px: u32,
    /// Height, px.
    pub height_px: u32,
    /// Device pixels per CSS pixel.
    pub device_pixel_ratio: f64,
}

impl Viewport {
    /// The size in CSS pixels.
    pub fn css_size(&self) -> (f64, f64) {
        (
            f64::from(self.width_px) / self.device_pixel_ratio,
            f64::from(self.height_px) / self.device_pixel_ratio,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reach_fits_the_shorter_side_and_the_mapping_round_trips() {
        let view = View::fit(800.0, 600.0, 0.35);
        assert_eq!(view.origin_css, DVec2::new(400.0, 300.0));
        let top = view.to_css(DVec2::new(0.0, 0.35));
        assert!(
            top.y > 0.0 && top.y < 300.0,
            "reach above O stays on the canvas: {top}"
        );
        let p_m = DVec2::new(0.12, -0.3);
        assert!((view.to_m(view.to_css(p_m)) - p_m).length() < 1e-12);
        assert!(
            view.to_css(DVec2::new(0.0, 0.1)).y < 300.0,
            "y up is drawn upward"
        );
    }
}
