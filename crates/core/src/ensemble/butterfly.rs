//! The butterfly: the main pendulum's "twin" and K copies started a hair away from it, all
//! stepped together under one gravity, to show how fast chaos pulls neighbours apart.
//!
//! Index 0 is the twin (the main pendulum's start, unperturbed). Copy `k = 1..=K` starts at the
//! twin's state with `(ε·cos(2πk/K), ε·sin(2πk/K))` added to `(θa, θb)`, its rates unchanged:
//! the copies ring the twin at distance ε in the angle plane, every direction sampled.
//!
//! The spread is the largest angle distance of a copy from the twin,
//! `√(Δθa² + Δθb²)` with each `Δ` wrapped into (−π, π]; it starts at ε. The finite-time
//! Lyapunov exponent estimate is `ln(spread/ε)/t`.

use super::{Ensemble, EnsembleError, wrap_pi};
use crate::Decimal;
use crate::{Model, State};
use glam::DVec2;
use std::f64::consts::TAU;
use thiserror::Error;

/// The most copies the CPU path steps.
pub const BUTTERFLY_MAX_COPIES_CPU: usize = 10_000;
/// The most copies the GPU path steps: 3.2 MB of states and 10.8 MB of capsules on the GPU.
pub const BUTTERFLY_MAX_COPIES_GPU: usize = 100_000;
/// The copies a butterfly starts with when nothing else is asked.
pub const BUTTERFLY_DEFAULT_COPIES: usize = 100;
/// The largest distance of a copy's start from the twin, rad: beyond it the copies are no
/// longer "a hair away", they are simply other starts.
pub const BUTTERFLY_MAX_EPSILON_RAD: f64 = 0.1;
/// The copies' distance from the twin when nothing else is asked, rad.
pub const BUTTERFLY_DEFAULT_EPSILON_RAD: f64 = 1e-6;
/// The page's RK4 step for the copies, s. RK4 loses energy steadily (docs/BENCHMARKS.md, the
/// seed's run: 18 % an hour at 1 ms, about 2⁵ times faster at 2 ms, visible within a minute);
/// the twin and every copy share the step, so the spread measures chaos, not the step.
pub const BUTTERFLY_DT_SECS: f64 = 1e-3;

/// How many copies and how far from the twin they start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ButterflySpec {
    /// K, the copies besides the twin: 1..=[`BUTTERFLY_MAX_COPIES_CPU`].
    pub copies: usize,
    /// ε, each copy's start distance from the twin in (θa, θb), rad: in
    /// (0, [`BUTTERFLY_MAX_EPSILON_RAD`]].
    pub epsilon_rad: f64,
}

impl Default for ButterflySpec {
    fn default() -> Self {
        Self {
            copies: BUTTERFLY_DEFAULT_COPIES,
            epsilon_rad: BUTTERFLY_DEFAULT_EPSILON_RAD,
        }
    }
}

/// What a butterfly refuses.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum ButterflyError {
    /// K is not a whole number in range (kept as the number given, which may be fractional).
    #[error("the butterfly's copies must be a whole number from 1 to {max} (got {got})", got = Decimal(*.got))]
    Copies {
        /// What was asked.
        got: f64,
        /// The most copies this path steps.
        max: usize,
    },
    /// ε is not a finite number in range.
    #[error(
        "the butterfly's epsilon_rad must be a finite number > 0 and at most {max} (got {})",
        Decimal(*.0),
        max = Decimal(BUTTERFLY_MAX_EPSILON_RAD)
    )]
    Epsilon(f64),
    /// The target time is not finite.
    #[error("the butterfly's target time must be a finite number of seconds (got {})", Decimal(*.0))]
    TargetTime(f64),
    /// The ensemble refused the start, the step or the gravity.
    #[error(transparent)]
    Ensemble(#[from] EnsembleError),
}

impl ButterflySpec {
    /// The spec from numbers as JavaScript gives them, for the CPU path: `copies` must be a
    /// whole number up to [`BUTTERFLY_MAX_COPIES_CPU`].
    pub fn from_numbers(copies: f64, epsilon_rad: f64) -> Result<Self, ButterflyError> {
        Self::from_numbers_up_to(copies, epsilon_rad, BUTTERFLY_MAX_COPIES_CPU)
    }

    /// The spec from numbers, for a path that steps at most `max_copies` copies.
    pub fn from_numbers_up_to(
        copies: f64,
        epsilon_rad: f64,
        max_copies: usize,
    ) -> Result<Self, ButterflyError> {
        #[allow(clippy::cast_precision_loss)] // ≤ 10⁵ is exact
        let max = max_copies as f64;
        if !(copies.fract() == 0.0 && (1.0..=max).contains(&copies)) {
            return Err(ButterflyError::Copies {
                got: copies,
                max: max_copies,
            });
        }
        // Whole and within 1..=max (checked just above), so the cast is exact.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let spec = Self {
            copies: copies as usize,
            epsilon_rad,
        };
        spec.validate_up_to(max_copies)?;
        Ok(spec)
    }

    /// Checks both rules for the CPU path, naming the one broken.
    pub fn validate(&self) -> Result<(), ButterflyError> {
        self.validate_up_to(BUTTERFLY_MAX_COPIES_CPU)
    }

    /// Checks both rules for a path that steps at most `max_copies` copies.
    pub fn validate_up_to(&self, max_copies: usize) -> Result<(), ButterflyError> {
        if !(1..=max_copies).contains(&self.copies) {
            #[allow(clippy::cast_precision_loss)] // a count shown in a message
            return Err(ButterflyError::Copies {
                got: self.copies as f64,
                max: max_copies,
            });
        }
        let eps = self.epsilon_rad;
        if !(eps.is_finite() && eps > 0.0 && eps <= BUTTERFLY_MAX_EPSILON_RAD) {
            return Err(ButterflyError::Epsilon(eps));
        }
        Ok(())
    }

    /// The starts: the twin first, then copy k = 1..=K on the ring of radius ε.
    pub fn starts(&self, twin: &State) -> Vec<State> {
        let mut starts = Vec::with_capacity(self.copies + 1);
        starts.push(*twin);
        #[allow(clippy::cast_precision_loss)] // ≤ 10⁵
        let count = self.copies as f64;
        for k in 1..=self.copies {
            #[allow(clippy::cast_precision_loss)] // ≤ 10⁵
            let angle_rad = TAU * k as f64 / count;
            let (sin, cos) = angle_rad.sin_cos();
            starts.push([
                twin[0] + self.epsilon_rad * cos,
                twin[1] + self.epsilon_rad * sin,
                twin[2],
                twin[3],
            ]);
        }
        starts
    }
}

/// How far one [`Butterfly::advance_to`] call got.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ButterflyAdvance {
    /// Steps of dt taken.
    pub steps: u64,
    /// Whether the target was reached (false: `max_steps` ran out first).
    pub reached: bool,
}

/// The twin and its K copies, stepped together by fixed-step RK4.
#[derive(Clone, Debug)]
pub struct Butterfly {
    ensemble: Ensemble,
    spec: ButterflySpec,
}

impl Butterfly {
    /// The twin at `start` and `spec.copies` copies around it under `model`, stepped by `dt_secs`.
    pub fn new(
        model: Model,
        start: State,
        spec: ButterflySpec,
        dt_secs: f64,
    ) -> Result<Self, ButterflyError> {
        spec.validate()?;
        // The twin's own state is checked by the ensemble as start 0, before any copy.
        let ensemble = Ensemble::new(model, &spec.starts(&start), dt_secs)?;
        Ok(Self { ensemble, spec })
    }

    /// The spec it was started with.
    pub fn spec(&self) -> ButterflySpec {
        self.spec
    }

    /// The ensemble: index 0 the twin, then the copies.
    pub fn ensemble(&self) -> &Ensemble {
        &self.ensemble
    }

    /// Pendulums in all: the twin and K copies.
    pub fn len(&self) -> usize {
        self.ensemble.len()
    }

    /// Never: there is always the twin.
    pub fn is_empty(&self) -> bool {
        self.ensemble.is_empty()
    }

    /// Time stepped so far, s.
    pub fn t_secs(&self) -> f64 {
        self.ensemble.t_secs()
    }

    /// Steps by dt until `t_secs() ≥ target_secs − dt/2` (the nearest whole step), at most
    /// `max_steps` steps in this call; a target in the past takes no step.
    pub fn advance_to(
        &mut self,
        target_secs: f64,
        max_steps: u64,
    ) -> Result<ButterflyAdvance, ButterflyError> {
        if !target_secs.is_finite() {
            return Err(ButterflyError::TargetTime(target_secs));
        }
        let half_dt = 0.5 * self.ensemble.dt_secs();
        let mut steps = 0;
        while self.ensemble.t_secs() < target_secs - half_dt {
            if steps == max_steps {
                return Ok(ButterflyAdvance {
                    steps,
                    reached: false,
                });
            }
            self.ensemble.step();
            steps += 1;
        }
        Ok(ButterflyAdvance {
            steps,
            reached: true,
        })
    }

    /// Replaces gravity for all of them, m/s².
    pub fn set_gravity(&mut self, gravity: DVec2) -> Result<(), ButterflyError> {
        Ok(self.ensemble.set_gravity(gravity)?)
    }

    /// θa of every pendulum (twin first), rad.
    pub fn theta_a(&self) -> &[f64] {
        self.ensemble.theta_a()
    }

    /// θb of every pendulum (twin first), rad.
    pub fn theta_b(&self) -> &[f64] {
        self.ensemble.theta_b()
    }

    /// The largest angle distance of a copy from the twin, rad: `√(Δθa² + Δθb²)`, each `Δ`
    /// wrapped into (−π, π] (a whole turn apart is the same pose).
    pub fn spread_rad(&self) -> f64 {
        let (theta_a, theta_b) = (self.theta_a(), self.theta_b());
        let (twin_a, twin_b) = (theta_a[0], theta_b[0]);
        theta_a
            .iter()
            .zip(theta_b)
            .skip(1)
            .map(|(&a, &b)| wrap_pi(a - twin_a).hypot(wrap_pi(b - twin_b)))
            // f64::max skips a NaN operand: a copy gone non-finite does not hide the rest.
            .fold(0.0, f64::max)
    }

    /// The finite-time Lyapunov exponent estimate `ln(spread/ε)/t`, 1/s; `None` at t = 0 or
    /// while the spread is 0.
    pub fn ftle_per_sec(&self) -> Option<f64> {
        let t = self.t_secs();
        let spread = self.spread_rad();
        (t > 0.0 && spread > 0.0).then(|| (spread / self.spec.epsilon_rad).ln() / t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Params, SEED_INITIAL_STATE};

    fn seed_model() -> Model {
        Model::new(Params::SEED).expect("the seed's params are valid")
    }

    /// The seed's 44°/44° start is not violent; the near-chaotic preset's (inverted-ish) is.
    const CHAOTIC_START: State = [2.0, 2.5, 0.0, 0.0];

    #[test]
    fn the_spread_starts_at_epsilon_and_grows_on_a_chaotic_start() {
        let spec = ButterflySpec {
            copies: 16,
            epsilon_rad: 1e-6,
        };
        let mut butterfly = Butterfly::new(seed_model(), CHAOTIC_START, spec, 1e-3).expect("ok");
        assert_eq!(butterfly.len(), 17);
        assert!((butterfly.spread_rad() - 1e-6).abs() < 1e-12);
        assert_eq!(butterfly.ftle_per_sec(), None);
        let report = butterfly.advance_to(3.0, u64::MAX).expect("finite");
        assert_eq!(report.steps, 3000);
        assert!(report.reached);
        let spread = butterfly.spread_rad();
        assert!(spread > 1e-3, "spread after 3 s: {spread:e}");
        let ftle = butterfly.ftle_per_sec().expect("t > 0");
        assert!(ftle > 1.0, "FTLE {ftle}");
    }

    #[test]
    fn advance_stops_at_max_steps_and_resumes() {
        let mut butterfly = Butterfly::new(
            seed_model(),
            SEED_INITIAL_STATE,
            ButterflySpec::default(),
            1e-3,
        )
        .expect("ok");
        let first = butterfly.advance_to(0.1, 40).expect("finite");
        assert_eq!((first.steps, first.reached), (40, false));
        let rest = butterfly.advance_to(0.1, 1000).expect("finite");
        assert_eq!((rest.steps, rest.reached), (60, true));
        assert!((butterfly.t_secs() - 0.1).abs() < 1e-9);
        assert_eq!(butterfly.advance_to(0.05, 1000).expect("past").steps, 0);
        assert!(butterfly.advance_to(f64::NAN, 1).is_err());
    }

    #[test]
    fn the_copies_are_distinct_and_on_the_ring() {
        let spec = ButterflySpec {
            copies: 1000,
            epsilon_rad: 1e-3,
        };
        let starts = spec.starts(&SEED_INITIAL_STATE);
        assert_eq!(starts.len(), 1001);
        assert_eq!(starts[0], SEED_INITIAL_STATE);
        let mut seen: Vec<(u64, u64)> = starts
            .iter()
            .map(|x| (x[0].to_bits(), x[1].to_bits()))
            .collect();
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen.len(), 1001, "every start distinct");
        for x in &starts[1..] {
            let d = (x[0] - starts[0][0]).hypot(x[1] - starts[0][1]);
            assert!((d - 1e-3).abs() < 1e-12);
            assert_eq!(&x[2..], &starts[0][2..]);
        }
    }

    #[test]
    fn refusals_are_named() {
        let copies = ButterflySpec::from_numbers(20_000.0, 1e-6).expect_err("too many");
        assert_eq!(
            copies.to_string(),
            "the butterfly's copies must be a whole number from 1 to 10000 (got 20000)"
        );
        assert!(ButterflySpec::from_numbers(2.5, 1e-6).is_err());
        assert!(ButterflySpec::from_numbers(0.0, 1e-6).is_err());
        assert!(ButterflySpec::from_numbers(f64::NAN, 1e-6).is_err());
        let eps = ButterflySpec::from_numbers(10.0, 0.5).expect_err("too far");
        assert!(eps.to_string().contains("epsilon_rad"), "{eps}");
        assert!(ButterflySpec::from_numbers(10.0, 0.0).is_err());
        assert!(ButterflySpec::from_numbers(10.0, f64::INFINITY).is_err());
        let dt = Butterfly::new(
            seed_model(),
            SEED_INITIAL_STATE,
            ButterflySpec::default(),
            0.0,
        )
        .expect_err("dt");
        assert!(dt.to_string().contains("dt_secs"), "{dt}");
        let state = Butterfly::new(
            seed_model(),
            [f64::NAN, 0.0, 0.0, 0.0],
            ButterflySpec::default(),
            1e-3,
        )
        .expect_err("NaN start");
        assert!(state.to_string().contains("theta_a"), "{state}");
        assert_eq!(
            ButterflySpec::from_numbers(100.0, 1e-6).expect("ok"),
            ButterflySpec::default()
        );
    }
}
