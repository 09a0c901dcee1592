//! Colours of the picture, authored in sRGB, and the seed's rainbow colour map.

/// An sRGB colour with straight alpha, components in 0..=1.
pub type Rgba = [f32; 4];

/// The rainbow map's constants: red `|RED_SLOPE·u + RED_OFFSET|`, green `sin(GREEN_RATE·u)`,
/// blue `cos(BLUE_RATE·u)`, each clamped to 0..=1. The shader's copy is generated from these.
const RAINBOW_RED_SLOPE: f32 = 2.0;
const RAINBOW_RED_OFFSET: f32 = -0.5;
const RAINBOW_GREEN_RATE_RAD: f32 = std::f32::consts::PI;
const RAINBOW_BLUE_RATE_RAD: f32 = std::f32::consts::FRAC_PI_2;

/// matplotlib's `rainbow` map, which the seed's trace uses (`cmap='rainbow'`): purple at 0,
/// through blue, cyan, green and yellow, to red at 1. The shader's `rainbow` is
/// [`rainbow_wgsl`], written from the same constants.
pub fn rainbow(x: f32) -> [f32; 3] {
    let u = x.clamp(0.0, 1.0);
    [
        (RAINBOW_RED_SLOPE * u + RAINBOW_RED_OFFSET).abs(),
        (RAINBOW_GREEN_RATE_RAD * u).sin(),
        (RAINBOW_BLUE_RATE_RAD * u).cos(),
    ]
    .map(|c| c.clamp(0.0, 1.0))
}

/// The WGSL `fn rainbow(x: f32) -> vec3<f32>`, the same map as [`rainbow`] with its
/// constants written out (`{:?}` prints an `f32` exactly, so the shader gets the same ones).
pub fn rainbow_wgsl() -> String {
    format!(
        "// Generated from colour.rs: matplotlib's 'rainbow' colour map (the seed's cmap).
const RAINBOW_RED_SLOPE: f32 = {RAINBOW_RED_SLOPE:?};
const RAINBOW_RED_OFFSET: f32 = {RAINBOW_RED_OFFSET:?};
const RAINBOW_GREEN_RATE_RAD: f32 = {RAINBOW_GREEN_RATE_RAD:?};
const RAINBOW_BLUE_RATE_RAD: f32 = {RAINBOW_BLUE_RATE_RAD:?};

fn rainbow(x: f32) -> vec3<f32> {{
    let u = clamp(x, 0.0, 1.0);
    let c = vec3<f32>(
        abs(RAINBOW_RED_SLOPE * u + RAINBOW_RED_OFFSET),
        sin(RAINBOW_GREEN_RATE_RAD * u),
        cos(RAINBOW_BLUE_RATE_RAD * u),
    );
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}}
"
    )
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

    #[test]
    fn the_shaders_rainbow_is_written_from_the_same_constants() {
        let wgsl = super::rainbow_wgsl();
        // Each constant as the shader reads it parses back to the Rust value, bit for bit.
        for (name, value) in [
            ("RAINBOW_RED_SLOPE", super::RAINBOW_RED_SLOPE),
            ("RAINBOW_RED_OFFSET", super::RAINBOW_RED_OFFSET),
            ("RAINBOW_GREEN_RATE_RAD", super::RAINBOW_GREEN_RATE_RAD),
            ("RAINBOW_BLUE_RATE_RAD", super::RAINBOW_BLUE_RATE_RAD),
        ] {
            let line = wgsl
                .lines()
                .find(|line| line.starts_with(&format!("const {name}: f32 = ")))
                .unwrap_or_else(|| panic!("{name} missing from the shader"));
            let literal = line
                .rsplit(' ')
                .next()
                .and_then(|l| l.strip_suffix(';'))
                .expect("a literal");
            let parsed: f32 = literal.parse().expect("a number");
            assert_eq!(parsed.to_bits(), value.to_bits(), "{name}");
        }
        // The hand-written shader no longer has its own copy.
        let scene = include_str!("shaders/scene.wgsl");
        assert!(!scene.contains("fn rainbow(") && !scene.contains("3.14159"));
        assert!(scene.contains("rainbow(age)"));
    }
}
