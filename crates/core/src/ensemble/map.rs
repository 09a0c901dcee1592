//! The chaos map on the CPU: one pendulum per cell of a [`MapGrid`], stepped together, each
//! cell's first flip time kept, and the picture coloured into an RGBA8 buffer.
//!
//! A map's gravity either follows the tilt ([`MapGravity::Follow`]: each change acts on every
//! cell's pendulum, as on the live pendulum, and every cell is integrated, since a turn of
//! gravity does work on every pendulum and the energy bound holds only while gravity is
//! constant) or is held for the run ([`MapGravity::Hold`]: the starts the energy bound proves
//! can never flip are retired before the first step and never integrated, "skipped"). Flipped
//! cells keep stepping: the angle colouring shows them.
//!
//! A map computes one [`MapQuantity`], chosen when it starts: the first flip time, or the
//! finite-time Lyapunov exponent `λ_T` ([`crate::lyapunov`]'s definition), for which the
//! ensemble steps a tangent beside each state ([`Ensemble::with_tangents`]) and no cell is
//! skipped, held gravity or not (as `twolinks map --quantity lyapunov`: the energy bound's
//! cells are the regular end of the map).
//!
//! The image has the grid's row `j` at image row `N − 1 − j` (θb up, as `twolinks map`'s PNG:
//! the top row is the largest θb₀), column `i` at image column `i`.

use super::{Ensemble, EnsembleError, MapGrid};
use crate::Decimal;
use crate::Model;
use crate::lyapunov::time_unit_secs;
use glam::DVec2;
use thiserror::Error;
use twolinks_colour::FlipState;

/// How a map's gravity may move while it runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapGravity {
    /// Gravity follows the tilt: a change acts on every cell's pendulum, all of them integrated.
    Follow,
    /// Gravity is held for the run: cells the energy bound proves can never flip are skipped.
    Hold,
}

/// A gravity mode other than `follow` or `hold` (the names the page's link and bindings use).
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("the map's gravity must be \"follow\" or \"hold\" (got \"{0}\")")]
pub struct UnknownMapGravity(pub String);

impl std::str::FromStr for MapGravity {
    type Err = UnknownMapGravity;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        match name {
            "follow" => Ok(Self::Follow),
            "hold" => Ok(Self::Hold),
            other => Err(UnknownMapGravity(other.to_owned())),
        }
    }
}

/// What a map's cells compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapQuantity {
    /// The first flip time of either link.
    FlipTime,
    /// The finite-time Lyapunov exponent `λ_T`, s⁻¹, over the time stepped so far (each cell's
    /// first flip is still found).
    Lyapunov,
}

/// A quantity other than `flip` or `lyapunov` (the names the bindings and `twolinks map
/// --quantity` use).
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("the map's quantity must be \"flip\" or \"lyapunov\" (got \"{0}\")")]
pub struct UnknownMapQuantity(pub String);

impl std::str::FromStr for MapQuantity {
    type Err = UnknownMapQuantity;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        match name {
            "flip" => Ok(Self::FlipTime),
            "lyapunov" => Ok(Self::Lyapunov),
            other => Err(UnknownMapQuantity(other.to_owned())),
        }
    }
}

/// How a map's pixels are painted, by name: the time to the first flip (`flip`), the links'
/// present angles (`angles`), or λ_T (`lyapunov`, a Lyapunov map's). [`Colouring`] is one
/// with its scale.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapColouring {
    /// Time to the first flip, viridis on a log scale; grey for none yet, black for never.
    FlipTime,
    /// The links' present angles from down.
    Angles,
    /// The finite-time Lyapunov exponent so far, viridis from 0 to the top; grey before the
    /// first step (a [`MapQuantity::Lyapunov`] map's).
    Lyapunov,
}

/// A colouring other than `flip`, `angles` or `lyapunov` (the names the bindings use).
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("the map's colouring must be \"flip\", \"angles\" or \"lyapunov\" (got \"{0}\")")]
pub struct UnknownMapColouring(pub String);

impl std::str::FromStr for MapColouring {
    type Err = UnknownMapColouring;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        match name {
            "flip" => Ok(Self::FlipTime),
            "angles" => Ok(Self::Angles),
            "lyapunov" => Ok(Self::Lyapunov),
            other => Err(UnknownMapColouring(other.to_owned())),
        }
    }
}

/// The top of a Lyapunov map's colours (yellow), s⁻¹, for `model`'s start:
/// `twolinks_colour::LYAPUNOV_TOP_PER_SWING` per `τ` ([`time_unit_secs`]), as `twolinks map`
/// colours it.
pub fn lyapunov_top_per_sec(model: &Model) -> f64 {
    twolinks_colour::LYAPUNOV_TOP_PER_SWING / time_unit_secs(model)
}

/// The image row of grid row `j` in an `size`-row picture: θb up, so the top row (0) is the
/// largest θb₀. The CPU map's RGBA and `twolinks map`'s PNG both place rows by it.
pub fn image_row(size: usize, j: usize) -> usize {
    size - 1 - j
}

/// How the map's cells are coloured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Colouring {
    /// By the time of the first flip on viridis, on the log scale of
    /// `twolinks_colour::flip_time_fraction` topped at `t_max_secs`; grey where none has
    /// happened yet, black for the cells the energy bound skipped.
    FlipTime {
        /// The time that maps to the top of the colour map, s (> 0).
        t_max_secs: f64,
    },
    /// By the links' present angles from down (`angle_colour`); skipped cells, which are not
    /// integrated, are black.
    Angles,
    /// By `λ_T` on viridis, linear from 0 to `top_per_sec` (`twolinks_colour::lyapunov_srgb8`),
    /// grey before the first step; only for a [`MapQuantity::Lyapunov`] map.
    Lyapunov {
        /// The exponent that maps to the top of the colour map, s⁻¹ (> 0); a map's own is
        /// [`CpuMap::lyapunov_top_per_sec`].
        top_per_sec: f64,
    },
}

/// What the CPU map refuses.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum CpuMapError {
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
    #[error("the flip-time colouring's t_max_secs must be a finite number > 0 (got {})", Decimal(*.0))]
    TimeMax(f64),
    /// Gravity was changed on a map that holds its gravity.
    #[error("this map holds its gravity (its energy bound needs it constant): start a new map")]
    GravityHeld,
    /// The Lyapunov colouring's top is not a finite exponent > 0.
    #[error("the Lyapunov colouring's top_per_sec must be a finite number > 0 (got {})", Decimal(*.0))]
    LyapunovTop(f64),
    /// Lyapunov exponents asked of a map that computes flip times.
    #[error(
        "this map computes flip times, not Lyapunov exponents: start one with the quantity \"lyapunov\""
    )]
    NotLyapunov,
}

/// One pendulum per grid cell, started at rest at the cell's angles, with its first flip.
#[derive(Clone, Debug)]
pub struct CpuMap {
    grid: MapGrid,
    ensemble: Ensemble,
    /// `skipped[index]`: the energy bound retired this cell before any step.
    skipped: Vec<bool>,
    skipped_count: usize,
    gravity: MapGravity,
    quantity: MapQuantity,
    lyapunov_top_per_sec: f64,
}

impl CpuMap {
    /// The flip-time map of `grid` under `model` and its gravity, stepped by `dt_secs`; under
    /// [`MapGravity::Hold`] the cells that can never flip are retired at once.
    pub fn new(
        model: Model,
        grid: MapGrid,
        dt_secs: f64,
        gravity: MapGravity,
    ) -> Result<Self, CpuMapError> {
        Self::with_quantity(model, grid, dt_secs, gravity, MapQuantity::FlipTime)
    }

    /// [`Self::new`] computing `quantity`: a [`MapQuantity::Lyapunov`] map steps a tangent
    /// beside every cell and retires none.
    pub fn with_quantity(
        model: Model,
        grid: MapGrid,
        dt_secs: f64,
        gravity: MapGravity,
        quantity: MapQuantity,
    ) -> Result<Self, CpuMapError> {
        let starts = grid.starts();
        let mut ensemble = match quantity {
            MapQuantity::FlipTime => Ensemble::new(model, &starts, dt_secs)?,
            MapQuantity::Lyapunov => Ensemble::with_tangents(model, &starts, dt_secs)?,
        };
        if gravity == MapGravity::Hold && quantity == MapQuantity::FlipTime {
            ensemble.retire_unreachable();
        }
        let mut skipped = vec![true; ensemble.len()];
        for &i in ensemble.live() {
            skipped[i] = false;
        }
        let skipped_count = ensemble.len() - ensemble.live().len();
        let lyapunov_top_per_sec = lyapunov_top_per_sec(&model);
        Ok(Self {
            lyapunov_top_per_sec,
            grid,
            ensemble,
            skipped,
            skipped_count,
            gravity,
            quantity,
        })
    }

    /// Whether the map's gravity follows the tilt or is held.
    pub fn gravity_mode(&self) -> MapGravity {
        self.gravity
    }

    /// What the map's cells compute.
    pub fn quantity(&self) -> MapQuantity {
        self.quantity
    }

    /// The top of this map's Lyapunov colours, s⁻¹ ([`lyapunov_top_per_sec`] of its start's
    /// model: `τ` is the start's, as the tangents' scaled coordinates are).
    pub fn lyapunov_top_per_sec(&self) -> f64 {
        self.lyapunov_top_per_sec
    }

    /// Cell `index`'s `λ_T` over the time stepped so far, s⁻¹: `None` for a flip-time map,
    /// before the first step, and past the end.
    pub fn lyapunov_per_sec(&self, index: usize) -> Option<f64> {
        self.ensemble.finite_time_lyapunov_per_sec(index)
    }

    /// Every cell's `λ_T` over the time stepped so far, s⁻¹, at index `j·N + i`: NaN before
    /// the first step (f32, as [`Self::flip_times_f32`]). Refused for a flip-time map.
    pub fn lyapunov_f32(&self, out: &mut [f32]) -> Result<(), CpuMapError> {
        if self.quantity != MapQuantity::Lyapunov {
            return Err(CpuMapError::NotLyapunov);
        }
        check_length("Lyapunov exponents", self.len(), out.len())?;
        for (index, slot) in out.iter_mut().enumerate() {
            // An exponent in s⁻¹ needs no more than the page shows in f32.
            #[allow(clippy::cast_possible_truncation)]
            let lambda = self.lyapunov_per_sec(index).map_or(f32::NAN, |l| l as f32);
            *slot = lambda;
        }
        Ok(())
    }

    /// Gravity from the next step on, m/s², acting on every cell's pendulum (a turn moves each
    /// cell's "down" with it, and a turn that brings a link over is a flip now). Refused when
    /// the map holds its gravity.
    pub fn set_gravity(&mut self, gravity: DVec2) -> Result<(), CpuMapError> {
        if gravity == self.ensemble.model().params().gravity() {
            return Ok(());
        }
        if self.gravity == MapGravity::Hold {
            return Err(CpuMapError::GravityHeld);
        }
        self.ensemble.set_gravity(gravity)?;
        Ok(())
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

    /// Every cell's first flip time, s, at index `j·N + i`: NaN where none yet, −1 where the
    /// energy bound proves none ever (f32: the page's resolution, and half the transfer).
    pub fn flip_times_f32(&self, out: &mut [f32]) -> Result<(), CpuMapError> {
        check_length("flip times", self.len(), out.len())?;
        let cells = self.ensemble.flips().iter().zip(&self.skipped);
        for (slot, (flip, &skipped)) in out.iter_mut().zip(cells) {
            // A time in seconds keeps far more than the page shows in f32.
            #[allow(clippy::cast_possible_truncation)]
            let secs = match flip {
                Some(f) => f.time_secs as f32,
                None if skipped => -1.0,
                None => f32::NAN,
            };
            *slot = secs;
        }
        Ok(())
    }

    /// The picture as RGBA8 (alpha 255), `N·N·4` bytes, row `j` at image row `N − 1 − j`.
    pub fn colour(&self, colouring: Colouring, rgba: &mut [u8]) -> Result<(), CpuMapError> {
        let size = self.grid.size();
        check_length("rgba", 4 * self.len(), rgba.len())?;
        if let Colouring::FlipTime { t_max_secs } = colouring
            && !(t_max_secs.is_finite() && t_max_secs > 0.0)
        {
            return Err(CpuMapError::TimeMax(t_max_secs));
        }
        if let Colouring::Lyapunov { top_per_sec } = colouring {
            if self.quantity != MapQuantity::Lyapunov {
                return Err(CpuMapError::NotLyapunov);
            }
            if !(top_per_sec.is_finite() && top_per_sec > 0.0) {
                return Err(CpuMapError::LyapunovTop(top_per_sec));
            }
        }
        let flips = self.ensemble.flips();
        for (row, out_row) in rgba.chunks_exact_mut(4 * size).enumerate() {
            // image_row is its own inverse.
            let j = image_row(size, row);
            for (i, pixel) in out_row.chunks_exact_mut(4).enumerate() {
                let index = j * size + i;
                let rgb = match colouring {
                    Colouring::FlipTime { t_max_secs } => {
                        let flip = match flips[index] {
                            Some(flip) => FlipState::At(flip.time_secs),
                            None if self.skipped[index] => FlipState::Never,
                            None => FlipState::NotYet,
                        };
                        twolinks_colour::flip_time_srgb8(flip, t_max_secs)
                    }
                    Colouring::Angles if self.skipped[index] => [0, 0, 0],
                    Colouring::Angles => {
                        let [phi_a, phi_b] = self.ensemble.phi(index).unwrap_or([0.0; 2]);
                        // Colours need no more than f32.
                        #[allow(clippy::cast_possible_truncation)]
                        let colour = twolinks_colour::angle_colour(phi_a as f32, phi_b as f32);
                        twolinks_colour::to_srgb8(colour)
                    }
                    Colouring::Lyapunov { top_per_sec } => {
                        twolinks_colour::lyapunov_srgb8(self.lyapunov_per_sec(index), top_per_sec)
                    }
                };
                pixel.copy_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
            }
        }
        Ok(())
    }
}

fn check_length(what: &'static str, expected: usize, got: usize) -> Result<(), CpuMapError> {
    if expected == got {
        Ok(())
    } else {
        Err(CpuMapError::BufferLength {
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
    use crate::ensemble::{MapWindow, can_flip, down_rad};
    use std::f64::consts::PI;

    fn grid(size: usize, gravity: DVec2) -> MapGrid {
        MapGrid::new(size, MapWindow::FULL, down_rad(gravity), 1..=64).expect("grid")
    }

    fn small_map(gravity: MapGravity) -> CpuMap {
        let model = Model::new(Params::SEED).expect("seed");
        CpuMap::new(model, grid(16, Params::SEED.gravity()), 1e-3, gravity).expect("map")
    }

    #[test]
    fn a_held_map_skips_unreachable_cells_and_flips_some() {
        let mut map = small_map(MapGravity::Hold);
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
        assert_eq!(times.iter().filter(|t| **t >= 0.0).count(), flipped);
        for (index, t) in times.iter().enumerate() {
            if map.is_skipped(index) {
                assert_eq!(*t, -1.0, "a skipped cell never flips");
            } else if map.ensemble().flips()[index].is_none() {
                assert!(t.is_nan(), "not yet");
            }
        }
        assert!(map.flip_times_f32(&mut [0.0; 3]).is_err());
        let refused = map.set_gravity(DVec2::new(1.0, -9.8)).expect_err("held");
        assert!(
            refused.to_string().contains("holds its gravity"),
            "{refused}"
        );
    }

    #[test]
    fn the_rest_pose_is_the_middle_and_a_pure_turn_of_gravity_leaves_the_picture() {
        let seed = Model::new(Params::SEED).expect("seed");
        // Gravity turned by 60° about the pivot, |g| kept.
        let turn = 60_f64.to_radians();
        let g = Params::SEED.gravity();
        let turned_g = DVec2::new(
            g.x * turn.cos() - g.y * turn.sin(),
            g.x * turn.sin() + g.y * turn.cos(),
        );
        let mut turned_params = Params::SEED;
        turned_params.g_x = turned_g.x;
        turned_params.g_y = turned_g.y;
        let turned = Model::new(turned_params).expect("turned");
        let mut a = CpuMap::new(seed, grid(16, g), 1e-3, MapGravity::Hold).expect("map");
        let mut b = CpuMap::new(turned, grid(16, turned_g), 1e-3, MapGravity::Hold).expect("map");
        // The middle four cells sit at rest, hanging down: never flipped.
        for (i, j) in [(7, 7), (8, 8), (7, 8), (8, 7)] {
            assert!(a.is_skipped(j * 16 + i), "cell ({i}, {j}) hangs near rest");
        }
        a.advance(1500);
        b.advance(1500);
        for j in 0..16 {
            for i in 0..16 {
                let (ta, tb) = (a.flip_secs(i, j), b.flip_secs(i, j));
                match (ta, tb) {
                    (Some(x), Some(y)) => assert!((x - y).abs() < 1e-6, "({i}, {j}): {x} vs {y}"),
                    (None, None) => {}
                    // Chaos may put a late flip either side of the end.
                    (Some(t), None) | (None, Some(t)) => assert!(t > 1.0, "({i}, {j}) at {t}"),
                }
            }
        }
    }

    #[test]
    fn a_cell_the_energy_bound_skips_can_flip_once_gravity_turns() {
        let model = Model::new(Params::SEED).expect("seed");
        let g = Params::SEED.gravity();
        let mut map = CpuMap::new(model, grid(32, g), 1e-3, MapGravity::Follow).expect("map");
        assert_eq!(
            map.skipped_count(),
            0,
            "a map that follows gravity integrates every cell"
        );
        let held = CpuMap::new(model, grid(32, g), 1e-3, MapGravity::Hold).expect("map");
        let skipped: Vec<usize> = (0..map.len()).filter(|&k| held.is_skipped(k)).collect();
        assert!(!skipped.is_empty());
        for &k in &skipped {
            let start = map.ensemble().state(k).expect("in range");
            assert!(!can_flip(&model, &start));
        }
        // Turn gravity by 60° at once: every pendulum is now 60° from its down, with energy to
        // spare, and some of those the bound had ruled out flip.
        let turn = 60_f64.to_radians();
        map.set_gravity(DVec2::new(9.8 * turn.sin(), -9.8 * turn.cos()))
            .expect("follows");
        map.advance(3000);
        let flipped_after_turn = skipped
            .iter()
            .filter(|&&k| map.ensemble().flips()[k].is_some())
            .count();
        assert!(
            flipped_after_turn > 0,
            "none of the {} cells the bound skipped flipped after a 60° turn",
            skipped.len()
        );
        assert!(map.t_secs() > 2.9 && PI > 3.0);
    }

    #[test]
    #[allow(clippy::cast_possible_truncation)] // colours in f32, as the map computes them
    fn the_image_has_theta_b_up_and_matches_the_colour_maps() {
        let mut map = small_map(MapGravity::Hold);
        map.advance(1500);
        let mut rgba = vec![0_u8; 256 * 4];
        map.colour(Colouring::FlipTime { t_max_secs: 10.0 }, &mut rgba)
            .expect("length");
        let size = 16;
        let mut seen = [false; 3];
        for j in 0..size {
            for i in 0..size {
                let offset = 4 * ((size - 1 - j) * size + i);
                let index = j * size + i;
                let state = match map.flip_secs(i, j) {
                    Some(t) => FlipState::At(t),
                    None if map.is_skipped(index) => FlipState::Never,
                    None => FlipState::NotYet,
                };
                seen[match state {
                    FlipState::At(_) => 0,
                    FlipState::NotYet => 1,
                    FlipState::Never => 2,
                }] = true;
                let expected = twolinks_colour::flip_time_srgb8(state, 10.0);
                assert_eq!(&rgba[offset..offset + 3], &expected, "cell ({i}, {j})");
                assert_eq!(rgba[offset + 3], 255);
            }
        }
        assert_eq!(seen, [true; 3], "flipped, not yet and never all appear");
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
