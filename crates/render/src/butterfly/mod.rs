//! The butterfly's copies as capsules: each copy's two links, thin and translucent in its own
//! rainbow colour (by index), and a short trace of its outer end. The main pendulum is drawn
//! over them as usual ([`crate::Scene`]). [`gpu`]: the same copies stepped and drawn on the GPU.

pub mod gpu;

use crate::colour::{Rgba, rainbow};
use crate::scene::{Capsule, Style};
use crate::view::View;
use glam::DVec2;
use twolinks_core::Model;

/// The most trace points a copy keeps.
pub const TRAIL_MAX_POINTS: usize = 16;
/// Trace segments drawn per frame over all copies at most: many copies get shorter traces, so
/// 10⁴ copies still upload a few MB per frame rather than tens.
pub const TRAIL_SEGMENT_BUDGET: usize = 20_000;
/// A copy's links are this fraction of the main pendulum's width.
pub(crate) const COPY_LINK_WIDTH_FRACTION: f32 = 0.35;
/// Opacity of a copy's links; their trace fades from this to nothing.
pub(crate) const COPY_ALPHA: f32 = 0.55;

/// What the butterfly refuses to draw.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum ButterflyError {
    /// The angles do not hold two values per copy.
    #[error("{copies} copies need {expected} angles (θa, θb each), got {got}")]
    Angles {
        /// Copies drawn.
        copies: usize,
        /// 2·copies.
        expected: usize,
        /// What came.
        got: usize,
    },
}

/// The copies' latest link points and their outer ends' recent path.
pub struct ButterflyCopies {
    copies: usize,
    points_per_trail: usize,
    /// `copies × points_per_trail` outer ends, m, a ring per copy.
    trails: Vec<DVec2>,
    /// The latest ends of each copy's links: a_start, a′, b_start, b′.
    links: Vec<[DVec2; 4]>,
    /// Ring slot of the newest point, and points filled so far.
    head: usize,
    filled: usize,
}

impl ButterflyCopies {
    /// Room for `copies` copies, none drawn yet.
    pub fn new(copies: usize) -> Self {
        let points_per_trail =
            (TRAIL_SEGMENT_BUDGET / copies.max(1) + 1).clamp(2, TRAIL_MAX_POINTS);
        Self {
            copies,
            points_per_trail,
            trails: vec![DVec2::ZERO; copies * points_per_trail],
            links: vec![[DVec2::ZERO; 4]; copies],
            head: 0,
            filled: 0,
        }
    }

    /// Copies drawn.
    pub fn len(&self) -> usize {
        self.copies
    }

    /// Whether there are no copies.
    pub fn is_empty(&self) -> bool {
        self.copies == 0
    }

    /// Forgets the traces (a new start).
    pub fn clear(&mut self) {
        self.filled = 0;
    }

    /// Takes the copies' present angles, `[θa, θb]` per copy (rad), and adds a trace point each.
    pub fn update(&mut self, model: &Model, angles_rad: &[f64]) -> Result<(), ButterflyError> {
        if angles_rad.len() != 2 * self.copies {
            return Err(ButterflyError::Angles {
                copies: self.copies,
                expected: 2 * self.copies,
                got: angles_rad.len(),
            });
        }
        self.head = (self.head + 1) % self.points_per_trail;
        self.filled = (self.filled + 1).min(self.points_per_trail);
        for (k, pair) in angles_rad.chunks_exact(2).enumerate() {
            let p = model.points(&[pair[0], pair[1], 0.0, 0.0]);
            self.links[k] = [p.a_start, p.a_end, p.b_start, p.b_end];
            self.trails[k * self.points_per_trail + self.head] = p.b_end;
        }
        Ok(())
    }

    /// The copies' traces and links, device px, to draw under the main pendulum.
    #[allow(clippy::cast_possible_truncation, clippy::cast_precision_loss)] // px in f32
    pub fn capsules(&self, view: &View, device_pixel_ratio: f64, style: &Style) -> Vec<Capsule> {
        if self.filled == 0 {
            return Vec::new();
        }
        let dpr = device_pixel_ratio as f32;
        let px = |p_m: DVec2| {
            let p = view.to_css(p_m) * device_pixel_ratio;
            [p.x as f32, p.y as f32]
        };
        let link_radius_px = style.link_radius_css * COPY_LINK_WIDTH_FRACTION * dpr;
        let trace_radius_px = style.trace_radius_css[0] * dpr;
        let n = self.points_per_trail;
        let mut capsules = Vec::with_capacity(self.copies * (n + 1));
        for k in 0..self.copies {
            let [r, g, b] = rainbow(k as f32 / (self.copies.max(2) - 1) as f32);
            let colour = |alpha: f32| -> Rgba { [r, g, b, alpha] };
            let ring = &self.trails[k * n..(k + 1) * n];
            // Oldest to newest, fading in.
            for age in (1..self.filled).rev() {
                let newer = ring[(self.head + n - age + 1) % n];
                let older = ring[(self.head + n - age) % n];
                let fade = 1.0 - age as f32 / n as f32;
                capsules.push(Capsule {
                    p0_px: px(older),
                    p1_px: px(newer),
                    radius_px: trace_radius_px,
                    colour: colour(COPY_ALPHA * fade),
                });
            }
            let [a0, a1, b0, b1] = self.links[k];
            for (p0, p1) in [(a0, a1), (b0, b1)] {
                capsules.push(Capsule {
                    p0_px: px(p0),
                    p1_px: px(p1),
                    radius_px: link_radius_px,
                    colour: colour(COPY_ALPHA),
                });
            }
        }
        capsules
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use twolinks_core::Params;

    #[test]
    fn copies_become_links_and_traces_and_bad_angles_are_refused() {
        let model = Model::new(Params::SEED).expect("seed");
        let mut copies = ButterflyCopies::new(3);
        let view = View::fit(400.0, 400.0, model.params().reach_m());
        assert!(copies.capsules(&view, 1.0, &Style::default()).is_empty());
        let angles = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
        copies.update(&model, &angles).expect("six angles");
        assert_eq!(copies.capsules(&view, 1.0, &Style::default()).len(), 3 * 2);
        copies.update(&model, &angles).expect("six angles");
        // One trace segment each now.
        assert_eq!(copies.capsules(&view, 1.0, &Style::default()).len(), 3 * 3);
        let refused = copies
            .update(&model, &angles[..4])
            .expect_err("four angles");
        assert_eq!(
            refused.to_string(),
            "3 copies need 6 angles (θa, θb each), got 4"
        );
    }

    #[test]
    fn many_copies_get_short_traces() {
        assert_eq!(ButterflyCopies::new(100).points_per_trail, TRAIL_MAX_POINTS);
        assert_eq!(ButterflyCopies::new(10_000).points_per_trail, 3);
    }
}
