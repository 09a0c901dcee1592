//! The chaos map's grid of starts: column `i` and row `j` of an `N × N` grid start at rest at
//! `θa₀ = a_min + (i + ½)·(a_max − a_min)/N` and `θb₀ = b_min + (j + ½)·(b_max − b_min)/N`
//! (rad, the seed's conventions). The full window `[−π, π]²` is `twolinks map`'s grid; zooming
//! narrows the window. Pendulums are stored row by row: index `j·N + i`.

use crate::State;
use std::f64::consts::PI;
use thiserror::Error;

/// A rectangle of start angles, rad: `theta_a_rad = [min, max]`, `theta_b_rad = [min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapWindow {
    /// θa₀ at the left and right edges, rad.
    pub theta_a_rad: [f64; 2],
    /// θb₀ at the bottom and top edges, rad.
    pub theta_b_rad: [f64; 2],
}

impl MapWindow {
    /// Both angles over [−π, π]: every start.
    pub const FULL: Self = Self {
        theta_a_rad: [-PI, PI],
        theta_b_rad: [-PI, PI],
    };

    /// The window of half-width `half_width_rad` (both axes) about `centre_rad = [θa, θb]`.
    pub fn around(centre_rad: [f64; 2], half_width_rad: f64) -> Self {
        Self {
            theta_a_rad: [
                centre_rad[0] - half_width_rad,
                centre_rad[0] + half_width_rad,
            ],
            theta_b_rad: [
                centre_rad[1] - half_width_rad,
                centre_rad[1] + half_width_rad,
            ],
        }
    }

    /// The centre `[θa, θb]`, rad.
    pub fn centre_rad(&self) -> [f64; 2] {
        [
            0.5 * (self.theta_a_rad[0] + self.theta_a_rad[1]),
            0.5 * (self.theta_b_rad[0] + self.theta_b_rad[1]),
        ]
    }

    /// Whether `f32` starts still tell neighbouring cells of an `size`-cell grid apart: the
    /// spacing must span at least [`F32_RESOLVED_ULPS`] units in the last place of the
    /// largest angle (the GPU integrates in `f32`).
    pub fn f32_resolves(&self, size: usize) -> bool {
        #[allow(clippy::cast_precision_loss)] // size ≤ a few thousand
        let cells = size as f64;
        let edges = [self.theta_a_rad, self.theta_b_rad];
        edges.iter().all(|&[min, max]| {
            let largest = min.abs().max(max.abs()).max(f64::MIN_POSITIVE);
            let ulp = largest * f64::from(f32::EPSILON);
            (max - min) / cells >= F32_RESOLVED_ULPS * ulp
        })
    }
}

/// The smallest map the page draws, cells a side.
pub const MAP_SIZE_MIN: usize = 16;
/// The largest map the page draws, cells a side (`twolinks map` goes further, offline).
pub const MAP_SIZE_MAX: usize = 2048;
/// The page's map size where WebGPU computes it.
pub const MAP_SIZE_GPU_DEFAULT: usize = 1024;
/// The page's map size where the CPU (a worker) computes it.
pub const MAP_SIZE_CPU_DEFAULT: usize = 256;
/// The page's map step, s: RK4 at 2 ms keeps early flips within a few 1e-5 s of 1 ms steps.
pub const MAP_DT_SECS: f64 = 2e-3;
/// The flip time at the top of the page's viridis (yellow), s: `twolinks map`'s default T.
pub const MAP_T_MAX_SECS: f64 = 10.0;

/// Cells closer than this many `f32` units in the last place are not told apart (the map
/// stops zooming there).
pub const F32_RESOLVED_ULPS: f64 = 4.0;

/// What a grid refuses.
#[derive(Debug, Error, PartialEq)]
pub enum GridError {
    /// The size is outside the allowed range.
    #[error("the map size must be a whole number from {min} to {max} (got {got})")]
    Size {
        /// Smallest allowed.
        min: usize,
        /// Largest allowed.
        max: usize,
        /// Asked for.
        got: usize,
    },
    /// An edge of the window is not finite, or an axis has no width.
    #[error(
        "the map window's {axis} must run from a finite angle to a larger one (got {min} to {max})"
    )]
    Window {
        /// `θa` or `θb`.
        axis: &'static str,
        /// The lower edge, rad.
        min: f64,
        /// The upper edge, rad.
        max: f64,
    },
}

/// An `size × size` grid of starts at rest over `window`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapGrid {
    size: usize,
    window: MapWindow,
}

impl MapGrid {
    /// A grid of `size` cells a side, `min_size..=max_size`, over `window`.
    pub fn new(
        size: usize,
        window: MapWindow,
        size_range: std::ops::RangeInclusive<usize>,
    ) -> Result<Self, GridError> {
        if !size_range.contains(&size) {
            return Err(GridError::Size {
                min: *size_range.start(),
                max: *size_range.end(),
                got: size,
            });
        }
        for (axis, [min, max]) in [("θa", window.theta_a_rad), ("θb", window.theta_b_rad)] {
            if !(min.is_finite() && max.is_finite() && max > min) {
                return Err(GridError::Window { axis, min, max });
            }
        }
        Ok(Self { size, window })
    }

    /// Cells along each side.
    pub fn size(&self) -> usize {
        self.size
    }

    /// The window of start angles.
    pub fn window(&self) -> MapWindow {
        self.window
    }

    /// θa₀ of column `i`, rad.
    pub fn theta_a0(&self, i: usize) -> f64 {
        cell_centre(self.window.theta_a_rad, i, self.size)
    }

    /// θb₀ of row `j`, rad.
    pub fn theta_b0(&self, j: usize) -> f64 {
        cell_centre(self.window.theta_b_rad, j, self.size)
    }

    /// The start of column `i`, row `j`: at rest.
    pub fn start(&self, i: usize, j: usize) -> State {
        [self.theta_a0(i), self.theta_b0(j), 0.0, 0.0]
    }

    /// Every start, row by row (index `j·size + i`).
    pub fn starts(&self) -> Vec<State> {
        (0..self.size)
            .flat_map(|j| (0..self.size).map(move |i| (i, j)))
            .map(|(i, j)| self.start(i, j))
            .collect()
    }
}

/// The centre of cell `k` of `n` across `[min, max]`.
fn cell_centre([min, max]: [f64; 2], k: usize, n: usize) -> f64 {
    #[allow(clippy::cast_precision_loss)] // k, n ≤ a few thousand
    let (k, n) = (k as f64, n as f64);
    min + (k + 0.5) * (max - min) / n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_full_grid_is_the_cli_grid() {
        let grid = MapGrid::new(4, MapWindow::FULL, 1..=8).expect("valid");
        let expected = |k: usize| -PI + (k as f64 + 0.5) * 2.0 * PI / 4.0;
        for k in 0..4 {
            assert_eq!(grid.theta_a0(k), expected(k));
            assert_eq!(grid.theta_b0(k), expected(k));
        }
        assert_eq!(grid.starts()[4 + 1], [expected(1), expected(1), 0.0, 0.0]);
        assert_eq!(grid.starts()[1], [expected(1), expected(0), 0.0, 0.0]);
    }

    #[test]
    fn bad_sizes_and_windows_are_named() {
        let size = MapGrid::new(9, MapWindow::FULL, 16..=2048).expect_err("too small");
        assert_eq!(
            size.to_string(),
            "the map size must be a whole number from 16 to 2048 (got 9)"
        );
        let flat = MapWindow {
            theta_a_rad: [1.0, 1.0],
            ..MapWindow::FULL
        };
        let window = MapGrid::new(16, flat, 16..=2048).expect_err("no width");
        assert!(window.to_string().contains("θa"), "{window}");
    }

    #[test]
    fn f32_stops_resolving_narrow_windows() {
        assert!(MapWindow::FULL.f32_resolves(2048));
        assert!(MapWindow::around([1.0, 2.0], 1e-3).f32_resolves(1024));
        assert!(!MapWindow::around([1.0, 2.0], 1e-5).f32_resolves(1024));
    }
}
