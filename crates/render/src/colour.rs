//! Colours of the picture, authored in sRGB, and the seed's rainbow colour map.

/// An sRGB colour with straight alpha, components in 0..=1.
pub type Rgba = [f32; 4];

/// matplotlib's `rainbow` map, which the seed's trace uses (`cmap='rainbow'`): purple at 0,
/// through blue, cyan, green and yellow, to red at 1. (The same formula is in the shader.)
pub fn rainbow(x: f32) -> [f32; 3] {
    let u = x.clamp(0.0, 1.0);
    let pi = std::f32::consts::PI;
    [
        (2.0 * u - 0.5).abs().min(1.0),
        (pi * u).sin().clamp(0.0, 1.0),
        (0.5 * pi * u).cos().clamp(0.0, 1.0),
    ]
}

/// Link A, the inner link: pale steel.
pub const LINK_A: Rgba = [0.78, 0.82, 0.9, 1.0];
/// Link B, the outer link: warm amber.
pub const LINK_B: Rgba = [0.96, 0.68, 0.3, 1.0];
/// The fixed pivot O.
pub const PIVOT_O: Rgba = [0.93, 0.94, 0.97, 1.0];
/// The second pivot p, a dark pin on the links.
pub const PIVOT_P: Rgba = [0.12, 0.13, 0.18, 1.0];
/// The gravity arrow.
pub const GRAVITY_ARROW: Rgba = [0.55, 0.85, 1.0, 0.9];

#[cfg(test)]
mod tests {
    use super::rainbow;

    #[test]
    fn rainbow_runs_from_purple_through_green_to_red_like_matplotlib() {
        let close = |a: [f32; 3], b: [f32; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-3);
        assert!(close(rainbow(0.0), [0.5, 0.0, 1.0]));
        // matplotlib: rainbow(0.5) = (0.503922, 0.999981, 0.704926) on its 256-entry table.
        assert!(close(
            rainbow(0.5),
            [0.5, 1.0, std::f32::consts::FRAC_1_SQRT_2]
        ));
        assert!(close(rainbow(1.0), [1.0, 0.0, 0.0]));
        assert_eq!(rainbow(-3.0), rainbow(0.0));
    }
}
