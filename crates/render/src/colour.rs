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

/// Horner coefficients `c₀…c₆` (per sRGB channel) of Matt Zucker's public-domain degree-6 fit
/// of matplotlib's `viridis`, within about one 8-bit step of the table everywhere.
const VIRIDIS_COEFFS: [[f32; 3]; 7] = [
    [0.277_727_33, 0.005_407_344_5, 0.334_099_8],
    [0.105_093_04, 1.404_613_5, 1.384_590_1],
    [-0.330_861_83, 0.214_847_56, 0.095_095_165],
    [-4.634_230_6, -5.799_101, -19.332_441],
    [6.228_27, 14.179_933, 56.690_55],
    [4.776_385, -13.745_145, -65.353_035],
    [-5.435_456, 4.645_852_6, 26.312_435],
];

/// matplotlib's `viridis`, perceptually uniform (dark purple at 0, through blue and green, to
/// yellow at 1), sRGB; the flip-time map's colours. The shader's `viridis` is [`viridis_wgsl`].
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

/// The WGSL `fn viridis(x: f32) -> vec3<f32>`, the same polynomial as [`viridis`] with its
/// coefficients written out.
pub fn viridis_wgsl() -> String {
    let rows: Vec<String> = VIRIDIS_COEFFS
        .iter()
        .map(|[r, g, b]| format!("    vec3<f32>({r:?}, {g:?}, {b:?}),"))
        .collect();
    format!(
        "// Generated from colour.rs: matplotlib's 'viridis' as a degree-6 polynomial.
const VIRIDIS_COEFFS = array<vec3<f32>, 7>(
{}
);

fn viridis(x: f32) -> vec3<f32> {{
    let u = clamp(x, 0.0, 1.0);
    var c = vec3<f32>(0.0);
    for (var i = 6; i >= 0; i--) {{
        c = c * u + VIRIDIS_COEFFS[i];
    }}
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}}
",
        rows.join("\n")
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
    use super::{rainbow, viridis};

    #[test]
    fn viridis_runs_from_purple_through_teal_to_yellow_like_matplotlib() {
        let close = |a: [f32; 3], b: [f32; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 0.02);
        // matplotlib's table at entries 0, 128 and 255.
        assert!(close(viridis(0.0), [0.267_004, 0.004_874, 0.329_415]));
        assert!(close(
            viridis(128.0 / 255.0),
            [0.127_568, 0.566_949, 0.550_556]
        ));
        assert!(close(viridis(1.0), [0.993_248, 0.906_157, 0.143_936]));
        assert_eq!(viridis(2.0), viridis(1.0));
        let wgsl = super::viridis_wgsl();
        assert!(wgsl.contains("fn viridis(") && wgsl.contains("26.312435"));
    }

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
