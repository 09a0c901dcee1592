//! The chaos map's grid of starts. Both start angles are measured from "down", the direction
//! `δ = atan2(g_y, g_x)` of the gravity the map starts under, so the rest pose is the middle of
//! the full window: column `i` and row `j` of an `N × N` grid start at rest at
//! `φa₀ = a_min + (i + ½)·(a_max − a_min)/N` and `φb₀ = b_min + (j + ½)·(b_max − b_min)/N`,
//! which in the seed's absolute conventions is `θa₀ = δ + φa₀`, `θb₀ = δ + φb₀`. The full window
//! `φ ∈ [−π, π]²` is `twolinks map`'s grid; zooming narrows the window. A pure turn of gravity
//! turns every start with it, so the picture does not change. Pendulums are stored row by row:
//! index `j·N + i`.

use crate::Decimal;
use crate::{Model, State};
use std::f64::consts::PI;
use thiserror::Error;

/// A rectangle of start angles from down, rad: `phi_a_rad = [min, max]` (φa₀),
/// `phi_b_rad = [min, max]` (φb₀).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapWindow {
    /// φa₀ at the left and right edges, rad.
    pub phi_a_rad: [f64; 2],
    /// φb₀ at the bottom and top edges, rad.
    pub phi_b_rad: [f64; 2],
}

impl MapWindow {
    /// Both angles over [−π, π]: every start.
    pub const FULL: Self = Self {
        phi_a_rad: [-PI, PI],
        phi_b_rad: [-PI, PI],
    };

    /// The window of half-width `half_width_rad` (both axes) about `centre_rad = [θa, θb]`.
    pub fn around(centre_rad: [f64; 2], half_width_rad: f64) -> Self {
        Self {
            phi_a_rad: [
                centre_rad[0] - half_width_rad,
                centre_rad[0] + half_width_rad,
            ],
            phi_b_rad: [
                centre_rad[1] - half_width_rad,
                centre_rad[1] + half_width_rad,
            ],
        }
    }

    /// The centre `[θa, θb]`, rad.
    pub fn centre_rad(&self) -> [f64; 2] {
        [
            0.5 * (self.phi_a_rad[0] + self.phi_a_rad[1]),
            0.5 * (self.phi_b_rad[0] + self.phi_b_rad[1]),
        ]
    }

    /// Whether `f32` starts still tell neighbouring cells of an `size`-cell grid apart, measured
    /// from `down_rad`: the spacing must span at least [`F32_RESOLVED_ULPS`] units in the last
    /// place of the largest absolute angle `δ + φ` (the GPU integrates those in `f32`).
    pub fn f32_resolves(&self, size: usize, down_rad: f64) -> bool {
        self.resolves(size, down_rad, f64::from(f32::EPSILON))
    }

    /// [`Self::f32_resolves`] for `f64` starts (the CPU integrates in `f64`): the deepest any
    /// map goes.
    pub fn f64_resolves(&self, size: usize, down_rad: f64) -> bool {
        self.resolves(size, down_rad, f64::EPSILON)
    }

    /// Whether cells a side of `size` span at least [`F32_RESOLVED_ULPS`] units of relative
    /// precision `epsilon` at the largest absolute angle.
    fn resolves(&self, size: usize, down_rad: f64, epsilon: f64) -> bool {
        #[allow(clippy::cast_precision_loss)] // size ≤ a few thousand
        let cells = size as f64;
        let edges = [self.phi_a_rad, self.phi_b_rad];
        edges.iter().all(|&[min, max]| {
            let largest = (down_rad + min)
                .abs()
                .max((down_rad + max).abs())
                .max(f64::MIN_POSITIVE);
            let ulp = largest * epsilon;
            (max - min) / cells >= F32_RESOLVED_ULPS * ulp
        })
    }
}

/// The smallest map the page draws, cells a side.
pub const MAP_SIZE_MIN: usize = 16;
/// The largest map the page draws, cells a side (`twolinks map` goes further, offline).
pub const MAP_SIZE_MAX: usize = 2048;
/// The largest map the page picks by itself where WebGPU computes it (a size not asked for
/// refines up to it while the device keeps a quarter of real time).
pub const MAP_SIZE_GPU_DEFAULT: usize = 1024;
/// The largest map the page picks by itself where the CPU (a worker) computes it.
pub const MAP_SIZE_CPU_DEFAULT: usize = 256;
/// The page's longest map step, s: for the seed's links RK4 at 2 ms keeps early flips within
/// a few 1e-5 s of 1 ms steps ([`map_step_secs`] shortens it for faster links).
pub const MAP_DT_SECS: f64 = 2e-3;

/// The fastest rate a map's longest step is good for, rad/s: the seed's links' `ω_max` at the
/// potential's maximum under 9.81 m/s² (111.7 rad/s). There the CLI's 1 ms gives λ_T at 2 s
/// within 5 % of DOP853's for 1012 of a 32² map's 1024 pixels and no flip of another kind;
/// at |g| = 50 m/s² (`ω_max` 252 rad/s) 1 ms gives 500 of 1024 and the page's 2 ms changes
/// 14 flips' kind.
pub const MAP_FASTEST_RATE_RAD_PER_SEC: f64 = 112.0;

/// A map's RK4 step, s: `longest_dt_secs` (the CLI's 1 ms, the page's 2 ms) split into the
/// fewest equal parts that keep the fastest rate its starts can reach within
/// [`MAP_FASTEST_RATE_RAD_PER_SEC`]'s turn per step. A map's starts are at rest, so their
/// highest energy is the potential's maximum (both links up); the rate is chaos by energy's
/// bound there ([`crate::chaos_by_energy::step_for_turn_secs`]). The seed's links keep the
/// longest step; |g| = 50 m/s² takes a third of it. Without gravity: the longest step.
pub fn map_step_secs(model: &Model, longest_dt_secs: f64) -> f64 {
    let Ok(marks) = crate::chaos_by_energy::energy_marks(model) else {
        return longest_dt_secs;
    };
    let good_for_secs = crate::chaos_by_energy::step_for_turn_secs(
        model,
        marks.maximum_j,
        longest_dt_secs,
        MAP_FASTEST_RATE_RAD_PER_SEC * longest_dt_secs,
    );
    // A whole number of steps fills each longest step, so durations of whole milliseconds
    // end on a step.
    longest_dt_secs / (longest_dt_secs / good_for_secs).ceil()
}
/// The flip time at the top of the page's viridis (yellow), s: `twolinks map`'s default T.
pub const MAP_T_MAX_SECS: f64 = 10.0;

/// Cells closer than this many units in the last place (of `f32` on the GPU, `f64` on the
/// CPU) are not told apart (the map stops zooming there).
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
        "the map window's {axis} must run from a finite angle to a larger one (got {min} to {max})",
        min = Decimal(*.min),
        max = Decimal(*.max)
    )]
    Window {
        /// `θa` or `θb`.
        axis: &'static str,
        /// The lower edge, rad.
        min: f64,
        /// The upper edge, rad.
        max: f64,
    },
    /// The direction of down is not a finite angle.
    #[error("the map's down direction must be a finite angle (got {})", Decimal(*.0))]
    Down(f64),
}

/// The direction of down for `gravity`, `δ = atan2(g_y, g_x)`, rad; zero gravity has none, and
/// its maps are measured from the screen's down, `−π/2`.
pub fn down_rad(gravity: glam::DVec2) -> f64 {
    if gravity == glam::DVec2::ZERO {
        -0.5 * PI
    } else {
        gravity.y.atan2(gravity.x)
    }
}

/// An `size × size` grid of starts at rest over `window`, its angles measured from `down_rad`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapGrid {
    size: usize,
    window: MapWindow,
    down_rad: f64,
}

impl MapGrid {
    /// A grid of `size` cells a side, `min_size..=max_size`, over `window` (angles from down),
    /// down along `down_rad` (see [`down_rad`]).
    pub fn new(
        size: usize,
        window: MapWindow,
        down_rad: f64,
        size_range: std::ops::RangeInclusive<usize>,
    ) -> Result<Self, GridError> {
        if !size_range.contains(&size) {
            return Err(GridError::Size {
                min: *size_range.start(),
                max: *size_range.end(),
                got: size,
            });
        }
        for (axis, [min, max]) in [("θa", window.phi_a_rad), ("θb", window.phi_b_rad)] {
            if !(min.is_finite() && max.is_finite() && max > min) {
                return Err(GridError::Window { axis, min, max });
            }
        }
        if !down_rad.is_finite() {
            return Err(GridError::Down(down_rad));
        }
        Ok(Self {
            size,
            window,
            down_rad,
        })
    }

    /// Cells along each side.
    pub fn size(&self) -> usize {
        self.size
    }

    /// The window of start angles.
    pub fn window(&self) -> MapWindow {
        self.window
    }

    /// The direction the angles are measured from, rad.
    pub fn down_rad(&self) -> f64 {
        self.down_rad
    }

    /// φa₀ of column `i`: link A's start angle from down, rad.
    pub fn phi_a0(&self, i: usize) -> f64 {
        cell_centre(self.window.phi_a_rad, i, self.size)
    }

    /// φb₀ of row `j`: link B's start angle from down, rad.
    pub fn phi_b0(&self, j: usize) -> f64 {
        cell_centre(self.window.phi_b_rad, j, self.size)
    }

    /// θa₀ of column `i`, rad, the seed's absolute convention: `δ + φa₀`.
    pub fn theta_a0(&self, i: usize) -> f64 {
        self.down_rad + self.phi_a0(i)
    }

    /// θb₀ of row `j`, rad, the seed's absolute convention: `δ + φb₀`.
    pub fn theta_b0(&self, j: usize) -> f64 {
        self.down_rad + self.phi_b0(j)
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

    const SEED_DOWN: f64 = -0.5 * PI;

    #[test]
    fn the_full_grid_is_the_cli_grid_with_the_rest_pose_in_the_middle() {
        let grid = MapGrid::new(4, MapWindow::FULL, SEED_DOWN, 1..=8).expect("valid");
        let phi = |k: usize| -PI + (k as f64 + 0.5) * 2.0 * PI / 4.0;
        for k in 0..4 {
            assert_eq!(grid.phi_a0(k), phi(k));
            assert_eq!(grid.theta_a0(k), SEED_DOWN + phi(k));
            assert_eq!(grid.theta_b0(k), SEED_DOWN + phi(k));
        }
        let theta = |k: usize| SEED_DOWN + phi(k);
        assert_eq!(grid.starts()[4 + 1], [theta(1), theta(1), 0.0, 0.0]);
        assert_eq!(grid.starts()[1], [theta(1), theta(0), 0.0, 0.0]);
        // An odd grid's middle cell hangs straight down.
        let odd = MapGrid::new(5, MapWindow::FULL, SEED_DOWN, 1..=8).expect("valid");
        assert!((odd.theta_a0(2) - SEED_DOWN).abs() < 1e-15);
        assert!((odd.theta_b0(2) - SEED_DOWN).abs() < 1e-15);
        assert_eq!(down_rad(glam::DVec2::new(0.0, -9.8)), SEED_DOWN);
        assert_eq!(down_rad(glam::DVec2::ZERO), SEED_DOWN);
        assert_eq!(down_rad(glam::DVec2::new(9.8, 0.0)), 0.0);
    }

    #[test]
    fn bad_sizes_and_windows_are_named() {
        let size = MapGrid::new(9, MapWindow::FULL, SEED_DOWN, 16..=2048).expect_err("too small");
        assert_eq!(
            size.to_string(),
            "the map size must be a whole number from 16 to 2048 (got 9)"
        );
        let flat = MapWindow {
            phi_a_rad: [1.0, 1.0],
            ..MapWindow::FULL
        };
        let window = MapGrid::new(16, flat, SEED_DOWN, 16..=2048).expect_err("no width");
        assert!(window.to_string().contains("θa"), "{window}");
        let down = MapGrid::new(16, MapWindow::FULL, f64::NAN, 16..=2048).expect_err("NaN");
        assert!(down.to_string().contains("down"), "{down}");
    }

    #[test]
    fn f32_stops_resolving_narrow_windows() {
        assert!(MapWindow::FULL.f32_resolves(2048, SEED_DOWN));
        assert!(MapWindow::around([1.0, 2.0], 1e-3).f32_resolves(1024, SEED_DOWN));
        assert!(!MapWindow::around([1.0, 2.0], 1e-5).f32_resolves(1024, SEED_DOWN));
        // f64 goes some nine decades deeper.
        assert!(MapWindow::around([1.0, 2.0], 1e-5).f64_resolves(1024, SEED_DOWN));
        assert!(MapWindow::around([1.0, 2.0], 1e-11).f64_resolves(1024, SEED_DOWN));
        assert!(!MapWindow::around([1.0, 2.0], 1e-13).f64_resolves(1024, SEED_DOWN));
    }
}
