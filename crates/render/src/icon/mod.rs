//! The TwoLinks icon, as the seed notebook's last figure composes it: over a starfield, the
//! inner end's path in pale yellow with markers shrinking with height (the outline of the
//! moon's shadow), a dark green-tinted disk at the pivot (the shadow itself), and the outer
//! end's path in the rainbow colour map by time with markers growing with time; square, ±0.4 m.
//!
//! The seed's calls, reproduced in pixels (`figsize=(6.4, 6.4), dpi=160`, axes at
//! `[-0.01, -0.01, 1.01, 1.01]`, marker `s` = area in pt²):
//! `scatter(inner, s=42*(0.2 - y_inner), c=(252, 229, 112)/255)`,
//! `scatter(0, 0, s=5.3e4, c=(0.03, 0.07, 0.05))`,
//! `scatter(outer, s=8*t*3.14, c=t, cmap='rainbow')`.
//!
//! The run itself is the core's ([`twolinks_core::scenario::seed_run`]); this module draws it.

use crate::colour::{Rgba, rainbow};
use crate::scene::Capsule;
use crate::view::{View, Viewport};
use glam::DVec2;
use thiserror::Error;
use twolinks_core::scenario::{EndsSample, SeedRunError, seed_run};
use twolinks_core::{Decimal, JointDamping, Model, Params, State};

/// Half the side of the square the seed frames, m (`xlim = ylim = [-0.4, 0.4]`).
pub const ICON_HALF_SIDE_M: f64 = 0.4;
/// The seed's figure side in pixels (6.4 in × 160 dpi); marker sizes scale from it.
pub const SEED_FIGURE_PX: f64 = 1024.0;
/// The axes span 1.02 figure widths (`set_position([-0.01, -0.01, 1.01, 1.01])`).
const AXES_SPAN_OF_FIGURE: f64 = 1.02;
/// matplotlib points per inch over the seed's dpi: pixels per point at 1024 px.
const PX_PER_PT_AT_SEED_SIZE: f64 = 160.0 / 72.0;

/// The seed writes π as `3.14` in `s=8*sol.t*3.14`; kept, so the markers match its figure.
#[allow(clippy::approx_constant)]
const SEED_PI: f64 = 3.14;

/// The inner path's colour, (252, 229, 112) / 255.
pub const INNER_PATH: Rgba = [252.0 / 255.0, 229.0 / 255.0, 112.0 / 255.0, 1.0];
/// The moon's shadow at the pivot, (0.03, 0.07, 0.05).
pub const MOON_SHADOW: Rgba = [0.03, 0.07, 0.05, 1.0];

/// Longest run drawn, s: markers beyond a minute pile up into a solid disk.
pub const ICON_MAX_DURATION_SECS: f64 = 60.0;
/// The starfield is sized for a 512 CSS px canvas: bigger pictures scale it up.
const STARFIELD_CSS_SIDE_PX: f64 = 512.0;

/// A square picture of `side_px`, its starfield scaled as on a 512 px canvas.
pub fn icon_viewport(side_px: u32) -> Viewport {
    Viewport {
        width_px: side_px,
        height_px: side_px,
        device_pixel_ratio: f64::from(side_px) / STARFIELD_CSS_SIDE_PX,
    }
}

/// The icon's framing on a `width_px × height_px` target: the seed's square (±0.4 m across
/// its axes) as large as fits, O at the centre. Values are target pixels.
pub fn icon_view(width_px: u32, height_px: u32) -> View {
    let side = f64::from(width_px.min(height_px));
    View {
        origin_css: DVec2::new(0.5 * f64::from(width_px), 0.5 * f64::from(height_px)),
        px_per_m_css: AXES_SPAN_OF_FIGURE * side / (2.0 * ICON_HALF_SIDE_M),
    }
}

/// The markers of the three scatter calls, in drawing order, for a `width_px × height_px`
/// target (the seed's square centred in it; markers scale with the square).
#[allow(clippy::cast_possible_truncation)] // pixel values fit f32
pub fn icon_capsules(samples: &[EndsSample], width_px: u32, height_px: u32) -> Vec<Capsule> {
    let view = icon_view(width_px, height_px);
    let side_px = width_px.min(height_px);
    let px_per_pt = PX_PER_PT_AT_SEED_SIZE * f64::from(side_px) / SEED_FIGURE_PX;
    // A scatter marker of area `s` pt² is a disk of diameter √s pt.
    let radius_px = |area_pt2: f64| (0.5 * area_pt2.max(0.0).sqrt() * px_per_pt) as f32;
    let disk = |at_m: DVec2, radius_px: f32, colour: Rgba| {
        let p = view.to_css(at_m);
        let p = [p.x as f32, p.y as f32];
        Capsule {
            p0_px: p,
            p1_px: p,
            radius_px,
            colour,
        }
    };
    let t_end = samples
        .iter()
        .map(|s| s.t_secs)
        .fold(0.0_f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut capsules = Vec::with_capacity(2 * samples.len() + 1);
    capsules.extend(
        samples
            .iter()
            .map(|s| disk(s.a_end_m, radius_px(42.0 * (0.2 - s.a_end_m.y)), INNER_PATH)),
    );
    capsules.push(disk(DVec2::ZERO, radius_px(5.3e4), MOON_SHADOW));
    capsules.extend(samples.iter().map(|s| {
        let [r, g, b] = rainbow((s.t_secs / t_end) as f32);
        disk(
            s.b_end_m,
            radius_px(8.0 * s.t_secs * SEED_PI),
            [r, g, b, 1.0],
        )
    }));
    capsules
}

/// Exported icon sides, px: from a favicon to twice the seed's figure.
pub const EXPORT_MIN_SIDE_PX: u32 = 16;
/// See [`EXPORT_MIN_SIDE_PX`].
pub const EXPORT_MAX_SIDE_PX: u32 = 2048;

/// Why the icon could not be composed, drawn or exported (the page shows these words).
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum IconError {
    /// The run's length is out of range.
    #[error(
        "icon run must be > 0 and at most {max} s (got {})",
        Decimal(*.0),
        max = Decimal(ICON_MAX_DURATION_SECS)
    )]
    Duration(f64),
    /// The seed's run did not integrate.
    #[error("the icon's run failed: {0}")]
    Run(#[from] SeedRunError),
    /// Drawing before anything was composed.
    #[error("no icon to draw: composeIcon first")]
    NothingToDraw,
    /// Exporting before anything was composed.
    #[error("no icon to export: composeIcon first")]
    NothingToExport,
    /// The exported side is out of range.
    #[error(
        "icon side must be {min} to {max} px (got {0})",
        min = EXPORT_MIN_SIDE_PX,
        max = EXPORT_MAX_SIDE_PX
    )]
    ExportSide(u32),
}

/// What a composed icon was made from: the run is redone only when one of these changed.
#[derive(Clone, Copy, Debug, PartialEq)]
struct IconKey {
    params: Params,
    damping: JointDamping,
    initial_state: State,
    duration_secs: f64,
}

/// The seed's icon run as last composed, and its markers for the last target size.
#[derive(Clone, Debug)]
struct IconPicture {
    key: IconKey,
    samples: Vec<EndsSample>,
    capsules: Vec<Capsule>,
    /// The `(width, height)` the capsules are for; `(0, 0)` before the first draw.
    capsules_size_px: (u32, u32),
}

/// The icon figure of a pendulum: its run, composed when the pendulum's constants, damping,
/// initial state or the run's length change, and its markers, kept for one target size.
#[derive(Clone, Debug, Default)]
pub struct IconComposer {
    picture: Option<IconPicture>,
}

impl IconComposer {
    /// Nothing composed yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Composes the seed's icon run for `model` (its constants, gravity and damping now)
    /// from `initial_state` over `duration_secs` (RK45, rtol 1e-9, as the seed integrates),
    /// unless the last picture was made from the same; returns its samples per path. On error
    /// the last picture stays.
    pub fn compose(
        &mut self,
        model: &Model,
        initial_state: State,
        duration_secs: f64,
    ) -> Result<usize, IconError> {
        let key = IconKey {
            params: *model.params(),
            damping: model.damping(),
            initial_state,
            duration_secs,
        };
        if let Some(picture) = &self.picture
            && picture.key == key
        {
            return Ok(picture.samples.len());
        }
        if !(duration_secs > 0.0 && duration_secs <= ICON_MAX_DURATION_SECS) {
            return Err(IconError::Duration(duration_secs));
        }
        let samples = seed_run(model, initial_state, duration_secs)?;
        let count = samples.len();
        self.picture = Some(IconPicture {
            key,
            samples,
            capsules: Vec::new(),
            capsules_size_px: (0, 0),
        });
        Ok(count)
    }

    /// The composed run's samples, if any.
    pub fn samples(&self) -> Option<&[EndsSample]> {
        self.picture
            .as_ref()
            .map(|picture| picture.samples.as_slice())
    }

    /// The markers for a `width_px × height_px` target, made again only when the size changed.
    pub fn capsules_for(&mut self, width_px: u32, height_px: u32) -> Result<&[Capsule], IconError> {
        let picture = self.picture.as_mut().ok_or(IconError::NothingToDraw)?;
        let size = (width_px, height_px);
        if picture.capsules_size_px != size {
            picture.capsules = icon_capsules(&picture.samples, width_px, height_px);
            picture.capsules_size_px = size;
        }
        Ok(&picture.capsules)
    }

    /// The markers for an exported `side_px` square, side in
    /// [`EXPORT_MIN_SIDE_PX`]..=[`EXPORT_MAX_SIDE_PX`].
    pub fn export_capsules(&self, side_px: u32) -> Result<Vec<Capsule>, IconError> {
        if !(EXPORT_MIN_SIDE_PX..=EXPORT_MAX_SIDE_PX).contains(&side_px) {
            return Err(IconError::ExportSide(side_px));
        }
        let picture = self.picture.as_ref().ok_or(IconError::NothingToExport)?;
        Ok(icon_capsules(&picture.samples, side_px, side_px))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markers_follow_the_seeds_sizes_and_order() {
        let samples = [
            EndsSample {
                t_secs: 0.0,
                a_end_m: DVec2::new(0.0, -0.2),
                b_end_m: DVec2::new(0.1, -0.3),
            },
            EndsSample {
                t_secs: 1.75,
                a_end_m: DVec2::new(0.0, 0.2),
                b_end_m: DVec2::new(-0.1, -0.3),
            },
        ];
        let capsules = icon_capsules(&samples, 1024, 1024);
        assert_eq!(capsules.len(), 5);
        // Inner markers: s = 42·(0.2 − y): 16.8 pt² at the bottom, nothing at the top.
        let bottom = 0.5 * 16.8_f64.sqrt() * 160.0 / 72.0;
        assert!((f64::from(capsules[0].radius_px) - bottom).abs() < 1e-4);
        assert_eq!(capsules[1].radius_px, 0.0);
        // The shadow: s = 5.3e4 pt², about 0.2 m in radius at the seed's framing.
        let shadow_m = f64::from(capsules[2].radius_px) / icon_view(1024, 1024).px_per_m_css;
        assert!((shadow_m - 0.2).abs() < 0.01, "shadow radius {shadow_m} m");
        // Outer markers: rainbow by time, growing with it.
        assert_eq!(&capsules[3].colour[..3], &rainbow(0.0));
        assert_eq!(&capsules[4].colour[..3], &rainbow(1.0));
        assert!(capsules[4].radius_px > capsules[3].radius_px);
    }

    #[test]
    fn a_wide_target_centres_the_seeds_square() {
        let samples = [EndsSample {
            t_secs: 1.0,
            a_end_m: DVec2::new(0.0, -0.2),
            b_end_m: DVec2::new(0.3, 0.0),
        }];
        let square = icon_capsules(&samples, 600, 600);
        let wide = icon_capsules(&samples, 1000, 600);
        for (s, w) in square.iter().zip(&wide) {
            assert_eq!(w.p0_px[0], s.p0_px[0] + 200.0);
            assert_eq!(w.p0_px[1], s.p0_px[1]);
            assert_eq!(w.radius_px, s.radius_px);
        }
    }

    fn seed_model() -> Model {
        Model::new(Params::SEED).expect("seed")
    }

    #[test]
    fn the_composer_runs_again_only_when_its_inputs_change() {
        let mut composer = IconComposer::new();
        let model = seed_model();
        let state = twolinks_core::SEED_INITIAL_STATE;
        let count = composer.compose(&model, state, 1.75).expect("composes");
        assert_eq!(composer.samples().map(<[_]>::len), Some(count));
        let first = composer.samples().expect("composed").as_ptr();
        assert_eq!(composer.compose(&model, state, 1.75), Ok(count));
        assert_eq!(composer.samples().expect("composed").as_ptr(), first);
        // Each input, changed, composes again.
        let mut damped = model;
        damped
            .set_damping(JointDamping {
                c_a: 0.01,
                c_b: 0.0,
            })
            .expect("valid");
        let mut tilted = model;
        tilted.set_gravity(DVec2::new(1.0, -9.8)).expect("finite");
        for (model, state, duration_secs) in [
            (damped, state, 1.75),
            (tilted, state, 1.75),
            (model, [0.5, 0.5, 0.0, 0.0], 1.75),
            (model, state, 1.0),
        ] {
            let before = composer.samples().expect("composed").to_vec();
            composer
                .compose(&model, state, duration_secs)
                .expect("composes");
            assert_ne!(composer.samples().expect("composed"), before.as_slice());
        }
    }

    #[test]
    fn a_bad_run_length_is_refused_in_the_pages_words_and_the_last_picture_stays() {
        let mut composer = IconComposer::new();
        let model = seed_model();
        let state = twolinks_core::SEED_INITIAL_STATE;
        let count = composer.compose(&model, state, 1.75).expect("composes");
        for duration_secs in [0.0, -1.0, 61.0, f64::NAN, f64::INFINITY] {
            let error = composer
                .compose(&model, state, duration_secs)
                .expect_err("out of range");
            assert_eq!(
                error.to_string(),
                format!("icon run must be > 0 and at most 60 s (got {duration_secs})")
            );
        }
        assert_eq!(composer.samples().map(<[_]>::len), Some(count));
        let error = composer
            .compose(&model, [f64::NAN, 0.0, 0.0, 0.0], 1.0)
            .expect_err("NaN state");
        assert!(
            error.to_string().starts_with("the icon's run failed: "),
            "{error}"
        );
    }

    #[test]
    fn capsules_are_kept_per_size_and_exports_are_checked() {
        let mut composer = IconComposer::new();
        assert_eq!(
            composer.capsules_for(100, 100),
            Err(IconError::NothingToDraw)
        );
        assert_eq!(
            composer.export_capsules(512).map(|c| c.len()),
            Err(IconError::NothingToExport)
        );
        assert_eq!(
            IconError::NothingToDraw.to_string(),
            "no icon to draw: composeIcon first"
        );
        assert_eq!(
            IconError::NothingToExport.to_string(),
            "no icon to export: composeIcon first"
        );
        let count = composer
            .compose(&seed_model(), twolinks_core::SEED_INITIAL_STATE, 1.75)
            .expect("composes");
        let small = composer.capsules_for(300, 200).expect("composed").to_vec();
        assert_eq!(small.len(), 2 * count + 1);
        let kept = composer.capsules_for(300, 200).expect("composed").as_ptr();
        assert_eq!(
            composer.capsules_for(300, 200).expect("composed").as_ptr(),
            kept
        );
        let large = composer.capsules_for(600, 400).expect("composed").to_vec();
        assert_ne!(large, small);
        let samples = composer.samples().expect("composed").to_vec();
        assert_eq!(large, icon_capsules(&samples, 600, 400));
        for side_px in [0, 15, 2049] {
            let error = composer.export_capsules(side_px).expect_err("out of range");
            assert_eq!(
                error.to_string(),
                format!("icon side must be 16 to 2048 px (got {side_px})")
            );
        }
        assert_eq!(
            composer.export_capsules(16).expect("in range"),
            icon_capsules(&samples, 16, 16)
        );
        assert!(composer.export_capsules(2048).is_ok());
    }
}
