//! The colour maps of TwoLinks, in sRGB: the seed's rainbow (the trace), viridis (flip times)
//! and the angle colouring of the chaos map. The constants are [`maps`]'s; the renderer hands
//! them to its shaders when it makes their pipelines, and the core's CPU map, the worker and the
//! CLI's PNG call these functions.
//!
//! Also what a map's figure shares with the page: its palette and text size ([`maps`]'s
//! `FIGURE_*`), its axis ticks and its number labels ([`ticks`]), and its legend's words and
//! scales ([`legend`]).

pub mod legend;
pub mod maps;
pub mod ticks;

pub use maps::*;
pub use ticks::{degree_ticks, number_label, round_ticks};

/// matplotlib's `rainbow` map, which the seed's trace uses (`cmap='rainbow'`): purple at 0,
/// through blue, cyan, green and yellow, to red at 1.
pub fn rainbow(x: f32) -> [f32; 3] {
    let u = x.clamp(0.0, 1.0);
    [
        (RAINBOW_RED_SLOPE * u + RAINBOW_RED_OFFSET).abs(),
        (RAINBOW_GREEN_RATE_RAD * u).sin(),
        (RAINBOW_BLUE_RATE_RAD * u).cos(),
    ]
    .map(|c| c.clamp(0.0, 1.0))
}

/// matplotlib's `viridis`, perceptually uniform (dark purple at 0, through blue and green, to
/// yellow at 1); the flip-time map's colours.
pub fn viridis(x: f32) -> [f32; 3] {
    let u = x.clamp(0.0, 1.0);
    std::array::from_fn(|c| {
        VIRIDIS_COEFFS
            .iter()
            .rev()
            .fold(0.0, |acc, row| acc * u + row[c])
            .clamp(0.0, 1.0)
    })
}

/// The second colouring of the chaos map, by the links' angles from down `φa`, `φb` (rad):
/// red rises as link A swings up (0 hanging, 1 inverted), green as link B does, and blue says
/// which side link A is on. The shader's `angle_colour` (render's map/common.wgsl) is the same formula.
pub fn angle_colour(phi_a_rad: f32, phi_b_rad: f32) -> [f32; 3] {
    [
        0.5 - 0.5 * phi_a_rad.cos(),
        0.5 - 0.5 * phi_b_rad.cos(),
        0.5 + 0.5 * phi_a_rad.sin(),
    ]
}

/// A colour in 0..=1 as 8-bit sRGB.
pub fn to_srgb8(rgb: [f32; 3]) -> [u8; 3] {
    // In 0..=255 after the clamp, so the cast keeps the value.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    rgb.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// What a chaos-map pixel knows of its first flip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FlipState {
    /// A link flipped at this time, s.
    At(f64),
    /// No flip yet (it may come later).
    NotYet,
    /// None ever: the energy bound proves that no link can reach its top.
    Never,
}

/// The lowest flip time the colouring tells apart, s: `t_max_secs / 10^FLIP_TIME_DECADES`.
pub fn flip_time_min_secs(t_max_secs: f64) -> f64 {
    t_max_secs / 10_f64.powf(f64::from(FLIP_TIME_DECADES))
}

/// Where flip time `t_secs` sits on the colour map, 0..=1: `1 + log10(t / T) / DECADES`,
/// clamped (the shaders' `flip_time_fraction`, the same f32 operations).
pub fn flip_time_fraction(t_secs: f64, t_max_secs: f64) -> f32 {
    // A ratio of times loses nothing visible in f32, and the shaders compute in f32.
    #[allow(clippy::cast_possible_truncation)]
    let ratio = (t_secs / t_max_secs) as f32;
    (1.0 + ratio.ln() / (FLIP_TIME_DECADES * std::f32::consts::LN_10)).clamp(0.0, 1.0)
}

/// A flip-time pixel: viridis on the log scale of [`flip_time_fraction`] (later flips saturate
/// at yellow, earlier at purple), [`NOT_YET_SRGB`] before a flip, [`NEVER_SRGB`] for none ever.
pub fn flip_time_srgb8(flip: FlipState, t_max_secs: f64) -> [u8; 3] {
    match flip {
        FlipState::At(t) => to_srgb8(viridis(flip_time_fraction(t, t_max_secs))),
        FlipState::NotYet => to_srgb8(NOT_YET_SRGB),
        FlipState::Never => to_srgb8(NEVER_SRGB),
    }
}

/// Tick marks for a flip-time colour bar topped at `t_max_secs`: the 1-2-5 times (s) within
/// `[flip_time_min_secs, t_max_secs]`, increasing, with both ends.
pub fn flip_time_ticks_secs(t_max_secs: f64) -> Vec<f64> {
    let t_min = flip_time_min_secs(t_max_secs);
    let mut ticks = vec![t_min];
    let mut decade = 10_f64.powf(t_min.log10().floor());
    while decade <= t_max_secs {
        for step in [1.0, 2.0, 5.0] {
            let t = step * decade;
            // Within a part in a million of an end counts as that end.
            if t > t_min * (1.0 + 1e-6) && t < t_max_secs * (1.0 - 1e-6) {
                ticks.push(t);
            }
        }
        decade *= 10.0;
    }
    ticks.push(t_max_secs);
    ticks
}

/// Where a finite-time Lyapunov exponent `λ_T` (s⁻¹) sits on the colour map, 0..=1:
/// `λ_T / top_per_sec`, linear (λ is already the logarithm of a growth, per second), clamped,
/// so a negative λ_T (a tangent that shrank) is at the dark end with zero.
pub fn lyapunov_fraction(lambda_per_sec: f64, top_per_sec: f64) -> f32 {
    // A share of a colour bar needs no more than f32.
    #[allow(clippy::cast_possible_truncation)]
    let fraction = (lambda_per_sec / top_per_sec) as f32;
    fraction.clamp(0.0, 1.0)
}

/// A Lyapunov pixel: viridis by [`lyapunov_fraction`]; [`NOT_YET_SRGB`] where there is no
/// finite `λ_T`.
pub fn lyapunov_srgb8(lambda_per_sec: Option<f64>, top_per_sec: f64) -> [u8; 3] {
    match lambda_per_sec {
        Some(lambda) if lambda.is_finite() => {
            to_srgb8(viridis(lyapunov_fraction(lambda, top_per_sec)))
        }
        _ => to_srgb8(NOT_YET_SRGB),
    }
}

/// Tick marks for a Lyapunov colour bar over `[0, top]`: multiples of the 1-2-5 step that
/// gives three to five of them, increasing, from 0 (the ends themselves are not added).
pub fn round_ticks_from_zero(top: f64) -> Vec<f64> {
    if !(top.is_finite() && top > 0.0) {
        return Vec::new();
    }
    let power = 10_f64.powf((top / 4.0).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&step| top / step < 5.0)
        .unwrap_or(10.0 * power);
    // Counted in whole steps, each rounded to the step's decimals.
    let count = (top / step * (1.0 + 1e-9)).floor();
    let unit = 10_f64.powf((1.0 - step.log10().floor()).clamp(0.0, 20.0));
    (0..)
        .map(f64::from)
        .take_while(|&k| k <= count)
        .map(|k| (k * step * unit).round() / unit)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lyapunov_exponents_are_coloured_linearly_from_zero() {
        assert_eq!(lyapunov_fraction(-0.3, 6.0), 0.0);
        assert!((lyapunov_fraction(3.0, 6.0) - 0.5).abs() < 1e-7);
        assert_eq!(lyapunov_fraction(9.0, 6.0), 1.0);
        assert_eq!(lyapunov_srgb8(Some(6.0), 6.0), to_srgb8(viridis(1.0)));
        assert_eq!(lyapunov_srgb8(None, 6.0), to_srgb8(NOT_YET_SRGB));
        assert_eq!(lyapunov_srgb8(Some(f64::NAN), 6.0), to_srgb8(NOT_YET_SRGB));
        assert_eq!(round_ticks_from_zero(5.77), [0.0, 2.0, 4.0]);
        assert_eq!(round_ticks_from_zero(0.75), [0.0, 0.2, 0.4, 0.6]);
        assert_eq!(round_ticks_from_zero(4.0), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert!(round_ticks_from_zero(0.0).is_empty());
    }

    #[test]
    fn viridis_runs_from_dark_purple_to_yellow() {
        assert_eq!(to_srgb8(viridis(0.0)), [71, 1, 85]);
        let top = to_srgb8(viridis(1.0));
        assert!(top[0] > 240 && top[1] > 220 && top[2] < 50, "{top:?}");
        assert_eq!(flip_time_srgb8(FlipState::Never, 10.0), [0, 0, 0]);
        assert_eq!(flip_time_srgb8(FlipState::At(20.0), 10.0), top);
    }

    #[test]
    fn flip_times_are_coloured_by_their_logarithm() {
        assert_eq!(flip_time_fraction(10.0, 10.0), 1.0);
        assert!((flip_time_fraction(1.0, 10.0) - 0.5).abs() < 1e-6);
        assert!(flip_time_fraction(0.1, 10.0).abs() < 1e-6);
        assert_eq!(flip_time_fraction(0.001, 10.0), 0.0);
        assert!((flip_time_min_secs(10.0) - 0.1).abs() < 1e-12);
        // Each decade takes the same share of the colour bar.
        let share = flip_time_fraction(5.0, 10.0) - flip_time_fraction(0.5, 10.0);
        assert!((share - 0.5).abs() < 1e-6, "{share}");
    }

    #[test]
    fn not_yet_and_never_are_told_apart_from_each_other_and_from_viridis() {
        let not_yet = flip_time_srgb8(FlipState::NotYet, 10.0);
        let never = flip_time_srgb8(FlipState::Never, 10.0);
        assert_ne!(not_yet, never);
        let distance = |a: [u8; 3], b: [u8; 3]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (f32::from(*x) - f32::from(y)).powi(2))
                .sum::<f32>()
                .sqrt()
        };
        for k in 0..=100 {
            let v = to_srgb8(viridis(k as f32 / 100.0));
            assert!(
                distance(v, not_yet) > 40.0,
                "viridis({k}%) {v:?} is near not-yet"
            );
            assert!(
                distance(v, never) > 40.0,
                "viridis({k}%) {v:?} is near never"
            );
        }
    }

    #[test]
    fn the_ticks_run_one_two_five_between_the_ends() {
        let ticks = flip_time_ticks_secs(10.0);
        let expected = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0];
        assert_eq!(ticks.len(), expected.len(), "{ticks:?}");
        for (t, e) in ticks.iter().zip(expected) {
            assert!((t - e).abs() < 1e-9 * e, "{ticks:?}");
        }
        let ticks = flip_time_ticks_secs(30.0);
        assert!(
            (ticks[0] - 0.3).abs() < 1e-9 && ticks.last() == Some(&30.0),
            "{ticks:?}"
        );
        assert!(ticks.windows(2).all(|w| w[0] < w[1]), "{ticks:?}");
    }

    #[test]
    fn angle_colour_is_dark_red_free_when_hanging_and_red_inverted() {
        let hanging = angle_colour(0.0, 0.0);
        assert!(hanging[0] < 1e-6 && hanging[1] < 1e-6);
        let inverted = angle_colour(std::f32::consts::PI, 0.0);
        assert!((inverted[0] - 1.0).abs() < 1e-6);
    }
}
