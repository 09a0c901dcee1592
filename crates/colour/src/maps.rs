//! The colour maps' constants: the one definition, which the functions of this crate and the
//! renderer's shaders (as override constants and a uniform table) both use.
//!
//! The rainbow map: red `|RED_SLOPE·u + RED_OFFSET|`, green `sin(GREEN_RATE·u)`, blue
//! `cos(BLUE_RATE·u)`, each clamped to 0..=1.

/// The rainbow's red: `|RED_SLOPE·u + RED_OFFSET|`.
pub const RAINBOW_RED_SLOPE: f32 = 2.0;
/// The rainbow's red offset.
pub const RAINBOW_RED_OFFSET: f32 = -0.5;
/// The rainbow's green: `sin(GREEN_RATE·u)`.
pub const RAINBOW_GREEN_RATE_RAD: f32 = std::f32::consts::PI;
/// The rainbow's blue: `cos(BLUE_RATE·u)`.
pub const RAINBOW_BLUE_RATE_RAD: f32 = std::f32::consts::FRAC_PI_2;

/// Horner coefficients `c₀…c₆` (per sRGB channel) of Matt Zucker's public-domain degree-6 fit
/// of matplotlib's `viridis`, within about one 8-bit step of the table everywhere.
pub const VIRIDIS_COEFFS: [[f32; 3]; 7] = [
    [0.277_727_33, 0.005_407_344_5, 0.334_099_8],
    [0.105_093_04, 1.404_613_5, 1.384_590_1],
    [-0.330_861_83, 0.214_847_56, 0.095_095_165],
    [-4.634_230_6, -5.799_101, -19.332_441],
    [6.228_27, 14.179_933, 56.690_55],
    [4.776_385, -13.745_145, -65.353_035],
    [-5.435_456, 4.645_852_6, 26.312_435],
];

/// Decades of flip time the flip-time colouring spans below its top `T`: flip times are placed
/// on viridis by `log10(t)` over `[T / 10^DECADES, T]`, earlier ones at its dark end.
pub const FLIP_TIME_DECADES: f32 = 2.0;
/// The top of the Lyapunov colouring (yellow), per swing time: `λ_T·τ` = 0.75, 5.8 s⁻¹ at
/// the seed's τ = 0.13 s, over the chaotic band's λ_T (about 1 to 4 s⁻¹ there over 20 s) so
/// that band spreads over most of viridis; larger values saturate.
pub const LYAPUNOV_TOP_PER_SWING: f64 = 0.75;
/// "Not flipped yet": a neutral grey, none of viridis's hues.
pub const NOT_YET_SRGB: [f32; 3] = [0.3, 0.3, 0.3];
/// "Never: the energy bound proves it cannot flip": black.
pub const NEVER_SRGB: [f32; 3] = [0.0, 0.0, 0.0];

/// A Poincaré section's ground (the CLI's PNG and the page's section): light, so the dark end
/// of viridis (the regular orbits) shows.
pub const SECTION_GROUND_SRGB: [u8; 3] = [246, 246, 248];
/// The energy's boundary round a section's points.
pub const SECTION_BOUNDARY_SRGB: [u8; 3] = [120, 124, 136];

/// A map's figure (the CLI's PNG and SVG, the page's exported PNG): its background, dark
/// blue-grey, neither "never" black nor "not yet" grey.
pub const FIGURE_BACKGROUND_SRGB: [u8; 3] = [24, 30, 46];
/// The figure's text, tick marks and axis lines.
pub const FIGURE_INK_SRGB: [u8; 3] = [232, 232, 236];
/// The frame round the map and the swatches.
pub const FIGURE_FRAME_SRGB: [u8; 3] = [150, 156, 170];
/// The figure's text (its em) as a share of the map's side, so a big map seen whole reads as a
/// small one does at its own size; tick lengths, lines and gaps follow the text.
pub const FIGURE_TEXT_SHARE_OF_SIDE: f64 = 0.016;
/// The figure's smallest text, px: readable beside the smallest maps.
pub const FIGURE_MIN_TEXT_PX: f64 = 12.0;
