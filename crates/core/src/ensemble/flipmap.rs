//! The chaos map on the CPU: one pendulum per cell of a [`MapGrid`], stepped together, each
//! cell's first flip time kept, and the picture coloured into an RGBA8 buffer.
//!
//! Gravity is constant during one map run (the page starts the map over when gravity moves),
//! so the starts the energy bound proves can never flip are retired before the first step and
//! never integrated ("skipped"). Flipped cells keep stepping: the angle colouring shows them.
//!
//! The image has the grid's row `j` at image row `N − 1 − j` (θb up, as `twolinks map`'s PNG:
//! the top row is the largest θb₀), column `i` at image column `i`.

use super::{Ensemble, EnsembleError, MapGrid};
use crate::Model;
use thiserror::Error;

/// The image row of grid row `j` in an `size`-row picture: θb up, so the top row (0) is the
/// largest θb₀. The CPU map's RGBA and `twolinks map`'s PNG both place rows by it.
pub fn image_row(size: usize, j: usize) -> usize {
    size - 1 - j
}

/// How the map's cells are coloured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Colouring {
    /// By the time of the first flip on viridis over `[0, t_max_secs]` (later flips
    /// saturate); black where none has happened, skipped cells included.
    FlipTime {
        /// The time that maps to the top of the colour map, s (> 0).
        t_max_secs: f64,
    },
    /// By the links' present angles from down (`angle_colour`); skipped cells, which are not
    /// integrated, are black.
    Angles,
}

/// What a flip map refuses.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum FlipMapError {
    /// The ensemble refused the step (or a start).
    #[error(transparent)]
    Ensemble(#[from] EnsembleError),
    /// An output buffer has the wrong length.
    #[error("the map's {what} buffer must hold {expected} values (got {got})")]
    BufferLength {
        /// Which buffer: `rgba` or `flip times`.
        what: &'static str,
        /// Values needed.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// The flip-time colouring's top is not a finite time > 0.
    #[error("the flip-time colouring's t_max_secs must be a finite number > 0 (got {0})")]
    TimeMax(f64),
}

/// One pendulum per grid cell, started at rest at the cell's angles, with its first flip.
#[derive(Clone, Debug)]
pub struct FlipMap {
    grid: MapGrid,
    ensemble: Ensemble,
    /// `skipped[index]`: the energy bound retired this cell before any step.
    skipped: Vec<bool>,
    skipped_count: usize,
}

impl FlipMap {
    /// The map of `grid` under `model` (its gravity held for the whole run), stepped by
    /// `dt_secs`; cells that can never flip are retired at once.
    pub fn new(model: Model, grid: MapGrid, dt_secs: f64) -> Result<Self, FlipMapError> {
        let mut ensemble = Ensemble::new(model, &grid.starts(), dt_secs)?;
        ensemble.retire_unreachable();
        let mut skipped = vec![true; ensemble.len()];
        for &i in ensemble.live() {
            skipped[i] = false;
        }
        let skipped_count = ensemble.len() - ensemble.live().len();
        Ok(Self {
            grid,
            ensemble,
            skipped,
            skipped_count,
        })
    }

    /// The grid of starts.
    pub fn grid(&self) -> &MapGrid {
        &self.grid
    }

    /// The ensemble (index `j·N + i`).
    pub fn ensemble(&self) -> &Ensemble {
        &self.ensemble
    }

    /// Cells in all, N².
    pub fn len(&self) -> usize {
        self.ensemble.len()
    }

    /// Whether the map has no cells (never: a grid has at least one).
    pub fn is_empty(&self) -> bool {
        self.ensemble.is_empty()
    }

    /// Map time so far, s.
    pub fn t_secs(&self) -> f64 {
        self.ensemble.t_secs()
    }

    /// Takes `steps` steps of dt for every cell not skipped.
    pub fn advance(&mut self, steps: u64) {
        for _ in 0..steps {
            self.ensemble.step();
        }
    }

    /// Steps one cell takes per step of [`Self::advance`]: the cells not skipped.
    pub fn live_count(&self) -> usize {
        self.ensemble.live().len()
    }

    /// Cells that have flipped so far.
    pub fn flipped_count(&self) -> usize {
        self.ensemble.flips().iter().flatten().count()
    }

    /// Cells the energy bound proved can never flip, which are not integrated.
    pub fn skipped_count(&self) -> usize {
        self.skipped_count
    }

    /// Whether cell `index` was skipped (false past the end).
    pub fn is_skipped(&self, index: usize) -> bool {
        self.skipped.get(index).copied().unwrap_or(false)
    }

    /// Cell `(i, j)`'s first flip time, s, if it has flipped (`None` past the grid too).
    pub fn flip_secs(&self, i: usize, j: usize) -> Option<f64> {
        let size = self.grid.size();
        if i >= size || j >= size {
            return None;
        }
        self.ensemble.flips()[j * size + i].map(|flip| flip.time_secs)
    }

    /// Every cell's first flip time, s, at index `j·N + i`, NaN where none (f32: the page's
    /// resolution, and half the transfer).
    pub fn flip_times_f32(&self, out: &mut [f32]) -> Result<(), FlipMapError> {
        check_length("flip times", self.len(), out.len())?;
        for (slot, flip) in out.iter_mut().zip(self.ensemble.flips()) {
            // A time in seconds keeps far more than the page shows in f32.
            #[allow(clippy::cast_possible_truncation)]
            let secs = flip.map_or(f32::NAN, |f| f.time_secs as f32);
            *slot = secs;
        }
        Ok(())
    }

    /// The picture as RGBA8 (alpha 255), `N·N·4` bytes, row `j` at image row `N − 1 − j`.
    pub fn colour(&self, colouring: Colouring, rgba: &mut [u8]) -> Result<(), FlipMapError> {
        let size = self.grid.size();
        check_length("rgba", 4 * self.len(), rgba.len())?;
        if let Colouring::FlipTime { t_max_secs } = colouring
            && !(t_max_secs.is_finite() && t_max_secs > 0.0)
        {
            return Err(FlipMapError::TimeMax(t_max_secs));
        }
        let flips = self.ensemble.flips();
        for (row, out_row) in rgba.chunks_exact_mut(4 * size).enumerate() {
            // image_row is its own inverse.
            let j = image_row(size, row);
            for (i, pixel) in out_row.chunks_exact_mut(4).enumerate() {
                let index = j * size + i;
                let rgb = if self.skipped[index] {
                    [0, 0, 0]
                } else {
                    match colouring {
                        Colouring::FlipTime { t_max_secs } => twolinks_colour::flip_time_srgb8(
                            flips[index].map(|f| f.time_secs),
                            t_max_secs,
                        ),
                        Colouring::Angles => {
                            let [phi_a, phi_b] = self.ensemble.phi(index).unwrap_or([0.0; 2]);
                            // Colours need no more than f32.
                            #[allow(clippy::cast_possible_truncation)]
                            let colour = twolinks_colour::angle_colour(phi_a as f32, phi_b as f32);
                            twolinks_colour::to_srgb8(colour)
                        }
                    }
                };
                pixel.copy_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
            }
        }
        Ok(())
    }
}

fn check_length(what: &'static str, expected: usize, got: usize) -> Result<(), FlipMapError> {
    if expected == got {
        Ok(())
    } else {
        Err(FlipMapError::BufferLength {
            what,
            expected,
            got,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;
    use crate::ensemble::MapWindow;

    fn small_map() -> FlipMap {
        let model = Model::new(Params::SEED).expect("seed");
        let grid = MapGrid::new(16, MapWindow::FULL, 1..=64).expect("grid");
        FlipMap::new(model, grid, 1e-3).expect("map")
    }

    #[test]
    fn the_map_skips_unreachable_cells_and_flips_some() {
        let mut map = small_map();
        assert_eq!(map.len(), 256);
        assert!(map.skipped_count() > 0 && map.skipped_count() < 256);
        assert_eq!(map.live_count() + map.skipped_count(), 256);
        assert_eq!(map.flipped_count(), 0);
        map.advance(2000);
        assert!((map.t_secs() - 2.0).abs() < 1e-9);
        let flipped = map.flipped_count();
        assert!(flipped > 10, "{flipped} flipped in 2 s");
        let mut times = vec![0.0_f32; 256];
        map.flip_times_f32(&mut times).expect("length");
        assert_eq!(times.iter().filter(|t| !t.is_nan()).count(), flipped);
        for (index, t) in times.iter().enumerate() {
            if map.is_skipped(index) {
                assert!(t.is_nan(), "a skipped cell never flips");
            }
        }
        assert!(map.flip_times_f32(&mut [0.0; 3]).is_err());
    }

    #[test]
    #[allow(clippy::cast_possible_truncation)] // colours in f32, as the map computes them
    fn the_image_has_theta_b_up_and_matches_the_colour_maps() {
        let mut map = small_map();
        map.advance(1500);
        let mut rgba = vec![0_u8; 256 * 4];
        map.colour(Colouring::FlipTime { t_max_secs: 10.0 }, &mut rgba)
            .expect("length");
        let size = 16;
        for j in 0..size {
            for i in 0..size {
                let offset = 4 * ((size - 1 - j) * size + i);
                let expected = twolinks_colour::flip_time_srgb8(map.flip_secs(i, j), 10.0);
                assert_eq!(&rgba[offset..offset + 3], &expected, "cell ({i}, {j})");
                assert_eq!(rgba[offset + 3], 255);
            }
        }
        map.colour(Colouring::Angles, &mut rgba).expect("length");
        // The top-left image pixel is cell (0, N−1).
        let index = (size - 1) * size;
        if !map.is_skipped(index) {
            let [a, b] = map.ensemble().phi(index).expect("in range");
            let expected =
                twolinks_colour::to_srgb8(twolinks_colour::angle_colour(a as f32, b as f32));
            assert_eq!(&rgba[..3], &expected);
        }
        let refused = map
            .colour(Colouring::FlipTime { t_max_secs: 0.0 }, &mut rgba)
            .expect_err("t_max");
        assert!(refused.to_string().contains("t_max_secs"), "{refused}");
        let short = map
            .colour(Colouring::Angles, &mut rgba[..4])
            .expect_err("short");
        assert_eq!(
            short.to_string(),
            "the map's rgba buffer must hold 1024 values (got 4)"
        );
    }
}
