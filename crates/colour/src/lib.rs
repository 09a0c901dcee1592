//! The colour maps of TwoLinks, in sRGB: the seed's rainbow (the trace), viridis (flip times)
//! and the angle colouring of the chaos map. The renderer's shaders are written from the same
//! constants (`twolinks-render`'s build.rs); the worker's CPU map and the CLI's PNG call these.

include!("maps.rs");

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
/// which side link A is on. The shader's `angle_colour` (flipmap.wgsl) is the same formula.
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

/// A flip-time pixel: viridis over `[0, t_max_secs]` (later flips saturate at yellow), black
/// where there is no flip.
pub fn flip_time_srgb8(flip_secs: Option<f64>, t_max_secs: f64) -> [u8; 3] {
    match flip_secs {
        // A fraction in 0..=1 loses nothing visible in f32.
        #[allow(clippy::cast_possible_truncation)]
        Some(t) => to_srgb8(viridis((t / t_max_secs) as f32)),
        None => [0, 0, 0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_runs_from_dark_purple_to_yellow() {
        assert_eq!(to_srgb8(viridis(0.0)), [71, 1, 85]);
        let top = to_srgb8(viridis(1.0));
        assert!(top[0] > 240 && top[1] > 220 && top[2] < 50, "{top:?}");
        assert_eq!(flip_time_srgb8(None, 10.0), [0, 0, 0]);
        assert_eq!(flip_time_srgb8(Some(20.0), 10.0), top);
    }

    #[test]
    fn angle_colour_is_dark_red_free_when_hanging_and_red_inverted() {
        let hanging = angle_colour(0.0, 0.0);
        assert!(hanging[0] < 1e-6 && hanging[1] < 1e-6);
        let inverted = angle_colour(std::f32::consts::PI, 0.0);
        assert!((inverted[0] - 1.0).abs() < 1e-6);
    }
}
