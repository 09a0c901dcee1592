//! Where the map and its legend go on a target: the map's square ([`MapPlacement`]), and the
//! frame round it with room for the axes and the colour bar ([`MapLayout`]). No GPU here: the
//! page lays out its legend and its PNG by the same numbers (`twolinks-wasm`'s `mapLayout`).

use crate::view::Viewport;

/// Where the map lies on the target: a square, device px from the top-left.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapPlacement {
    /// The square's top-left corner, px.
    pub origin_px: [f32; 2],
    /// Its side, px.
    pub side_px: f32,
}

impl MapPlacement {
    /// The largest square centred in `viewport`.
    #[allow(clippy::cast_precision_loss)] // pixel sizes fit f32
    pub fn centred(viewport: Viewport) -> Self {
        let (w, h) = (viewport.width_px as f32, viewport.height_px as f32);
        let side_px = w.min(h);
        Self {
            origin_px: [0.5 * (w - side_px), 0.5 * (h - side_px)],
            side_px,
        }
    }
}

/// Room the map's legend takes beside the square, CSS px: the θb axis at its left, the θa axis
/// under it, the colour bar's strip at its right or below (whichever leaves the larger map).
pub const LEGEND_AXIS_LEFT_CSS: f32 = 44.0;
/// The θa axis under the square, CSS px.
pub const LEGEND_AXIS_BOTTOM_CSS: f32 = 36.0;
/// The colour bar's strip when it stands at the right, CSS px wide.
pub const LEGEND_STRIP_RIGHT_CSS: f32 = 112.0;
/// The colour bar's strip when it lies below, CSS px high.
pub const LEGEND_STRIP_BELOW_CSS: f32 = 64.0;
/// Space kept clear at the target's edges, CSS px.
pub const LEGEND_PAD_CSS: f32 = 8.0;
/// A square smaller than this, CSS px, is drawn without a legend (the largest centred square).
pub const LEGEND_MIN_SIDE_CSS: f32 = 96.0;

/// The map's frame on a target: its square, and the strip beside it for the colour bar (empty
/// when the target is too small for a legend). The axes sit in the margins left of and under
/// the square, outside the map's pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapLayout {
    /// The map's square, device px.
    pub square: MapPlacement,
    /// The colour bar's strip `[left, top, width, height]`, device px; zero-sized for none.
    pub strip_px: [f32; 4],
    /// Whether the strip stands at the right of the square (else it lies below).
    pub strip_right: bool,
}

impl MapLayout {
    /// The smallest picture, CSS px `[width, height]`, whose [`Self::framed`] layout holds a
    /// `side_css` map with its legend (the strip at the right): an exported PNG's size.
    pub fn picture_size_css(side_css: f32) -> [f32; 2] {
        [
            LEGEND_AXIS_LEFT_CSS + side_css + LEGEND_STRIP_RIGHT_CSS + LEGEND_PAD_CSS,
            side_css + LEGEND_AXIS_BOTTOM_CSS + LEGEND_PAD_CSS,
        ]
    }

    /// The largest square that leaves room for the axes and the colour bar in `viewport`,
    /// with the strip where the square comes out larger; the plain centred square when even
    /// that would be under [`LEGEND_MIN_SIDE_CSS`].
    pub fn framed(viewport: Viewport) -> Self {
        Self::framed_clear_of(viewport, [0.0, 0.0])
    }

    /// As [`Self::framed`], kept clear of the target's top-left corner `[width, height]`, CSS
    /// px, that the page covers with its read-out: the frame goes under the corner or right of
    /// it, whichever leaves the larger map.
    pub fn framed_clear_of(viewport: Viewport, covered_css: [f32; 2]) -> Self {
        let (w, h) = viewport.css_size();
        #[allow(clippy::cast_possible_truncation)] // CSS sizes in f32
        let (w, h) = (w as f32, h as f32);
        let [covered_w, covered_h] =
            covered_css.map(|v| if v.is_finite() { v.max(0.0) } else { 0.0 });
        let under = Self::framed_in(
            viewport,
            [0.0, covered_h.min(h), w, (h - covered_h).max(0.0)],
        );
        let beside = Self::framed_in(
            viewport,
            [covered_w.min(w), 0.0, (w - covered_w).max(0.0), h],
        );
        let best = match (under, beside) {
            (Some(a), Some(b)) => Some(if b.square.side_px > a.square.side_px {
                b
            } else {
                a
            }),
            (a, b) => a.or(b),
        };
        best.unwrap_or_else(|| Self {
            square: MapPlacement::centred(viewport),
            strip_px: [0.0; 4],
            strip_right: w >= h,
        })
    }

    /// The framed layout inside `area` `[left, top, width, height]`, CSS px, of the target;
    /// `None` when the square would be under [`LEGEND_MIN_SIDE_CSS`].
    #[allow(clippy::cast_possible_truncation)] // a pixel ratio in f32
    fn framed_in(viewport: Viewport, area: [f32; 4]) -> Option<Self> {
        let dpr = viewport.device_pixel_ratio as f32;
        let [area_left, area_top, w, h] = area;
        let free_w = w - LEGEND_AXIS_LEFT_CSS - LEGEND_PAD_CSS;
        let free_h = h - LEGEND_AXIS_BOTTOM_CSS - LEGEND_PAD_CSS;
        let side_right = (free_w - LEGEND_STRIP_RIGHT_CSS).min(free_h);
        let side_below = free_w.min(free_h - LEGEND_STRIP_BELOW_CSS);
        let strip_right = side_right >= side_below;
        let side = side_right.max(side_below).floor();
        if side < LEGEND_MIN_SIDE_CSS {
            return None;
        }
        // The whole frame (axes, square, strip) centred in the area.
        let (frame_w, frame_h) = if strip_right {
            (
                LEGEND_AXIS_LEFT_CSS + side + LEGEND_STRIP_RIGHT_CSS,
                side + LEGEND_AXIS_BOTTOM_CSS,
            )
        } else {
            (
                LEGEND_AXIS_LEFT_CSS + side,
                side + LEGEND_AXIS_BOTTOM_CSS + LEGEND_STRIP_BELOW_CSS,
            )
        };
        let left = area_left + ((w - frame_w) / 2.0).floor() + LEGEND_AXIS_LEFT_CSS;
        let top = area_top + ((h - frame_h) / 2.0).floor();
        let strip = if strip_right {
            [left + side, top, LEGEND_STRIP_RIGHT_CSS, side]
        } else {
            [
                left,
                top + side + LEGEND_AXIS_BOTTOM_CSS,
                side,
                LEGEND_STRIP_BELOW_CSS,
            ]
        };
        Some(Self {
            square: MapPlacement {
                origin_px: [left * dpr, top * dpr],
                side_px: side * dpr,
            },
            strip_px: strip.map(|v| v * dpr),
            strip_right,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn viewport(width_css: u32, height_css: u32, dpr: f64) -> Viewport {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // small sizes
        let px = |css: u32| (f64::from(css) * dpr).round() as u32;
        Viewport {
            width_px: px(width_css),
            height_px: px(height_css),
            device_pixel_ratio: dpr,
        }
    }

    /// The square, its axes' margins and the strip lie inside the target and apart.
    #[allow(clippy::cast_possible_truncation, clippy::cast_precision_loss)] // small pixel sizes
    fn check(layout: &MapLayout, v: Viewport) {
        let dpr = v.device_pixel_ratio as f32;
        let [x, y] = layout.square.origin_px;
        let side = layout.square.side_px;
        assert!(x >= LEGEND_AXIS_LEFT_CSS * dpr - 0.5, "{layout:?}");
        assert!(y + side + LEGEND_AXIS_BOTTOM_CSS * dpr <= v.height_px as f32 + 0.5);
        let [sx, sy, sw, sh] = layout.strip_px;
        assert!(sx + sw <= v.width_px as f32 + 0.5 && sy + sh <= v.height_px as f32 + 0.5);
        if layout.strip_right {
            assert!(
                sx >= x + side - 0.5,
                "the strip starts right of the map: {layout:?}"
            );
        } else {
            assert!(
                sy >= y + side + LEGEND_AXIS_BOTTOM_CSS * dpr - 0.5,
                "{layout:?}"
            );
        }
    }

    #[test]
    fn the_legend_sits_beside_the_map_at_the_right_on_a_desktop_and_below_on_a_phone() {
        let desktop = viewport(1280, 720, 1.0);
        let wide = MapLayout::framed(desktop);
        assert!(wide.strip_right);
        check(&wide, desktop);
        assert!(wide.square.side_px > 600.0, "{wide:?}");
        let phone = viewport(390, 520, 3.0);
        let tall = MapLayout::framed(phone);
        assert!(!tall.strip_right);
        check(&tall, phone);
        assert!(tall.square.side_px > 300.0 * 3.0, "{tall:?}");
    }

    #[test]
    fn an_exported_picture_frames_the_map_at_its_size() {
        for side in [512.0_f32, 640.0, 1024.0] {
            let [w, h] = MapLayout::picture_size_css(side);
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // whole px
            let layout = MapLayout::framed(Viewport {
                width_px: w as u32,
                height_px: h as u32,
                device_pixel_ratio: 1.0,
            });
            assert_eq!(layout.square.side_px, side, "{layout:?}");
            assert!(layout.strip_right);
        }
    }

    #[test]
    fn the_map_and_its_legend_keep_clear_of_the_corner_the_read_out_covers() {
        let desktop = viewport(768, 800, 1.0);
        let covered = [300.0_f32, 130.0];
        let layout = MapLayout::framed_clear_of(desktop, covered);
        check(&layout, desktop);
        let [x, y] = layout.square.origin_px;
        // The θb axis's labels stand left of the square, in its margin: clear of the corner
        // as well, so the frame starts under it or right of it.
        assert!(
            y >= covered[1] || x - LEGEND_AXIS_LEFT_CSS >= covered[0],
            "{layout:?}"
        );
        assert!(layout.square.side_px > 500.0, "{layout:?}");
        // A landscape phone keeps the larger map by standing right of the read-out.
        let landscape = viewport(844, 390, 3.0);
        let beside = MapLayout::framed_clear_of(landscape, covered);
        check(&beside, landscape);
        assert!(
            beside.square.origin_px[0] / 3.0 - LEGEND_AXIS_LEFT_CSS >= covered[0] - 0.5,
            "{beside:?}"
        );
        // Nothing covered is the plain framed layout.
        assert_eq!(
            MapLayout::framed_clear_of(desktop, [0.0, 0.0]),
            MapLayout::framed(desktop)
        );
    }

    #[test]
    fn a_target_too_small_for_a_legend_gets_the_plain_centred_square() {
        let tiny = viewport(120, 80, 1.0);
        let layout = MapLayout::framed(tiny);
        assert_eq!(layout.square, MapPlacement::centred(tiny));
        assert_eq!(layout.strip_px, [0.0; 4]);
    }
}
