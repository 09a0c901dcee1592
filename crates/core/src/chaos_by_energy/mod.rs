//! Chaos by energy: the share of the energy surface `H = E` whose starts are chaotic, energy
//! by energy, for the undamped pendulum under constant gravity.
//!
//! **Starts.** At each energy `E`, `M` starts are drawn uniformly on `H = E` with respect to
//! the microcanonical (Liouville) measure ([`surface`]'s derivation: θ with density
//! `∝ √det M(θ)` on `{V(θ) < E}`, the momentum uniform in angle on the ellipse `T = E − V`),
//! by a seeded [`SplitMix64`] whose seed is the caller's mixed with `E`'s bits: an energy's
//! starts do not depend on the other energies asked for, so a grid computed in slices, or
//! one energy asked alone, gives the same numbers.
//!
//! **Chaotic.** Each start's finite-time Lyapunov exponent `λ_T` over `T` is
//! [`crate::lyapunov`]'s (`δ(0) = (1, 1, 1, 1)/2` in `(θa, θb, τ·ωa, τ·ωb)`), stepped by the
//! ensemble's RK4 tangent lanes ([`Ensemble::with_tangents`]) at the offline map's 1 ms, or
//! shorter where the energy allows fast turns ([`step_for_energy_secs`]: no angle turns more
//! than [`MAX_TURN_PER_STEP_RAD`] in a step). RK4 at 1 ms fakes chaos at high energy: a seed
//! start at 11.5 J whose λ_T over 50 s is 0.15 s⁻¹ by DOP853 (rtol 1e-10) gets 3.3 s⁻¹ at 1 ms
//! and 0.13 s⁻¹ at 0.25 ms. A start is
//! chaotic when `λ_T > λ_c`, the caller's threshold. The chaotic fraction at `E` is the share
//! of its `M` starts that are, with the binomial standard error `√(f(1 − f)/M)` (zero at
//! `f = 0` or 1: read it as "fewer than about 1/M").
//!
//! **The default threshold** ([`default_threshold_per_sec`]) is `λ_c = 2·ln(T/τ)/T`. A regular
//! (quasi-periodic) orbit's tangent grows at most linearly, `‖δ(t)‖ ≈ 1 + s·t/τ` with a shear `s`
//! of order one, so its `λ_T ≈ ln(s·T/τ)/T`: the map legend's regular end `ln(T)/T`, with `T`
//! counted in the pendulum's own time unit τ rather than in seconds. Twice that leaves room
//! for shears up to `T/τ`; a chaotic orbit's `λ_T` tends to a constant of order `1/τ`, far
//! above it once `T ≫ τ`.
//!
//! **Marks** ([`EnergyMarks`]): the potential's minimum `V_min = −G·(|q_a| + |q_b|)` (the rest
//! pose, both links hanging down, for positive moments), the energies `V_B` and `V_A` at which
//! the outer and the inner link can first stand over its pivot (the energy bound's,
//! [`crate::ensemble::link_flip_energies`]: below `V_A` link A never passes over O, below `V_B`
//! link B never passes over p), and the potential's maximum `V_max = G·(|q_a| + |q_b|)` (both
//! up): above it every pose is reachable.
//!
//! Nothing here spawns threads: [`chaos_at_energy`] is one energy, [`lyapunov_of_starts`] one
//! batch; callers spread energies or batches over their threads.
//!
//! ```
//! use twolinks_core::chaos_by_energy::{ChaosSettings, chaos_at_energy, energy_marks};
//! use twolinks_core::{Model, Params};
//!
//! let model = Model::new(Params::SEED)?;
//! let marks = energy_marks(&model)?;
//! let settings = ChaosSettings::new(16, 5.0);
//! // Just above the minimum every start is a small oscillation: regular.
//! let low = chaos_at_energy(&model, marks.minimum_j + 0.01, &settings)?;
//! assert_eq!(low.chaotic, 0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod surface;

pub use surface::SplitMix64;

use crate::Decimal;
use crate::ensemble::{Ensemble, OFFLINE_MAP_DT_SECS, link_flip_energies};
use crate::lyapunov::time_unit_secs;
use crate::{Model, State};
use surface::{Well, draw_starts};
use thiserror::Error;

/// The seed [`ChaosSettings::new`] takes: the CLI's and the Python package's default.
pub const DEFAULT_SEED: u64 = 0x7477_6f6c_696e_6b73; // "twolinks"

/// What chaos by energy refuses, each naming the quantity it concerns.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum ChaosError {
    /// No gravity: no well, no energy scale.
    #[error("gravity must not be zero: without it there is no potential well to fill")]
    NoGravity,
    /// An energy that is not a finite number.
    #[error("energy must be a finite number (got {})", Decimal(*.0))]
    EnergyNotFinite(f64),
    /// An energy below the potential's minimum: its surface is empty.
    #[error("energy {} J is below the potential's minimum {} J (the rest pose)", Decimal(*.energy_j), Decimal(*.minimum_j))]
    BelowMinimum {
        /// Asked for, J.
        energy_j: f64,
        /// `V_min`, J.
        minimum_j: f64,
    },
    /// No starts asked for.
    #[error("samples must be at least 1 (got 0)")]
    NoSamples,
    /// A duration that is not finite and > 0.
    #[error("duration must be a finite number > 0 (got {})", Decimal(*.0))]
    Duration(f64),
    /// A threshold that is not a finite number.
    #[error("threshold must be a finite number (got {})", Decimal(*.0))]
    Threshold(f64),
    /// The rejection sampler found too few points (a mass matrix near singularity).
    #[error("at energy {} J only {accepted} starts were accepted in {proposals} proposals", Decimal(*.energy_j))]
    SamplingStalled {
        /// The energy, J.
        energy_j: f64,
        /// Starts drawn before giving up.
        accepted: usize,
        /// Proposals made.
        proposals: u64,
    },
    /// A start's λ_T came out non-finite: RK4 at 1 ms blew up at this energy.
    #[error("at energy {} J a start's λ_T is not finite (RK4 at 1 ms diverged)", Decimal(*.0))]
    NotFinite(f64),
}

/// The energies that shape the curve, J (the module's "Marks").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyMarks {
    /// `V_min`: the rest pose, both links hanging (at the well's bottom), J.
    pub minimum_j: f64,
    /// `V_A`: the least energy at which link A (inner, about O) can stand over its pivot, J.
    pub inner_flip_j: f64,
    /// `V_B`: the least energy at which link B (outer, about p) can stand over its pivot, J.
    pub outer_flip_j: f64,
    /// `V_max`: both links up; above it every pose is reachable, J.
    pub maximum_j: f64,
}

/// The marks of `model` under its gravity; [`ChaosError::NoGravity`] without gravity.
pub fn energy_marks(model: &Model) -> Result<EnergyMarks, ChaosError> {
    if model.params().gravity().length() == 0.0 {
        return Err(ChaosError::NoGravity);
    }
    let well = Well::of(model);
    let (inner_flip_j, outer_flip_j) = link_flip_energies(model);
    Ok(EnergyMarks {
        minimum_j: well.minimum_j(),
        inner_flip_j,
        outer_flip_j,
        maximum_j: well.maximum_j(),
    })
}

/// `λ_c = 2·ln(T/τ)/T`, s⁻¹: the default threshold (the module's justification), with `T/τ`
/// taken as at least 2 so that a run of a swing or less still has a positive threshold.
pub fn default_threshold_per_sec(model: &Model, duration_secs: f64) -> f64 {
    let swings = (duration_secs / time_unit_secs(model)).max(2.0);
    2.0 * swings.ln() / duration_secs
}

/// How many starts, how long, and what counts as chaotic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChaosSettings {
    /// `M`: starts per energy.
    pub samples: usize,
    /// `T`, s.
    pub duration_secs: f64,
    /// `λ_c`, s⁻¹: a start is chaotic when `λ_T > λ_c`; `None`: [`default_threshold_per_sec`].
    pub threshold_per_sec: Option<f64>,
    /// The generator's seed, mixed with each energy's bits.
    pub seed: u64,
}

impl ChaosSettings {
    /// `samples` starts per energy over `duration_secs`, the default threshold and seed.
    pub fn new(samples: usize, duration_secs: f64) -> Self {
        Self {
            samples,
            duration_secs,
            threshold_per_sec: None,
            seed: DEFAULT_SEED,
        }
    }

    /// The threshold in force for `model`, s⁻¹.
    pub fn threshold_for(&self, model: &Model) -> f64 {
        self.threshold_per_sec
            .unwrap_or_else(|| default_threshold_per_sec(model, self.duration_secs))
    }

    /// Checks the counts and numbers.
    pub fn validate(&self) -> Result<(), ChaosError> {
        if self.samples == 0 {
            return Err(ChaosError::NoSamples);
        }
        if !(self.duration_secs.is_finite() && self.duration_secs > 0.0) {
            return Err(ChaosError::Duration(self.duration_secs));
        }
        if let Some(threshold) = self.threshold_per_sec
            && !threshold.is_finite()
        {
            return Err(ChaosError::Threshold(threshold));
        }
        Ok(())
    }
}

/// One energy's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyChaos {
    /// `E`, J.
    pub energy_j: f64,
    /// `M`, starts drawn.
    pub samples: usize,
    /// Starts with `λ_T > λ_c`.
    pub chaotic: usize,
    /// `f = chaotic / M`.
    pub chaotic_fraction: f64,
    /// `√(f(1 − f)/M)`.
    pub standard_error: f64,
    /// The mean `λ_T` of the `M` starts, s⁻¹.
    pub mean_lyapunov_per_sec: f64,
    /// `λ_c` used, s⁻¹.
    pub threshold_per_sec: f64,
}

/// The generator of `energy_j`'s starts: `seed` and the energy's bits, mixed.
fn energy_rng(seed: u64, energy_j: f64) -> SplitMix64 {
    let mut mixer = SplitMix64::new(seed ^ energy_j.to_bits().rotate_left(29));
    SplitMix64::new(mixer.next_u64())
}

/// Checks `energy_j` against the model's well.
fn checked_well(model: &Model, energy_j: f64) -> Result<Well, ChaosError> {
    let marks = energy_marks(model)?;
    if !energy_j.is_finite() {
        return Err(ChaosError::EnergyNotFinite(energy_j));
    }
    if energy_j < marks.minimum_j {
        return Err(ChaosError::BelowMinimum {
            energy_j,
            minimum_j: marks.minimum_j,
        });
    }
    Ok(Well::of(model))
}

/// `samples` starts on `H = energy_j`, drawn from the microcanonical measure with the
/// generator of `seed` and `energy_j` (the module's "Starts").
pub fn energy_surface_starts(
    model: &Model,
    energy_j: f64,
    samples: usize,
    seed: u64,
) -> Result<Vec<State>, ChaosError> {
    let well = checked_well(model, energy_j)?;
    draw_starts(
        model,
        &well,
        energy_j,
        samples,
        &mut energy_rng(seed, energy_j),
    )
}

/// The most any angle turns in one RK4 step, rad: RK4's λ_T agrees with DOP853's at this turn
/// (the tests check a start at 11.5 J), and 1 ms keeps it below this up to about the middle of
/// the seed's well.
pub const MAX_TURN_PER_STEP_RAD: f64 = 0.04;

/// The RK4 step at `energy_j`, s: [`OFFLINE_MAP_DT_SECS`], or shorter so that the fastest any
/// angle can turn at this energy turns it at most [`MAX_TURN_PER_STEP_RAD`] a step
/// ([`step_for_turn_secs`]).
pub fn step_for_energy_secs(model: &Model, energy_j: f64) -> f64 {
    step_for_turn_secs(model, energy_j, OFFLINE_MAP_DT_SECS, MAX_TURN_PER_STEP_RAD)
}

/// `ω_max`, rad/s: the fastest any angle can turn at `energy_j`; `None` without gravity (no
/// well to measure the energy from). With all of `K = E − V_min` kinetic,
/// `|ωᵢ| ≤ √(2K·(M⁻¹)ᵢᵢ)`, and `(M⁻¹)ᵢᵢ` is largest where `det M` is smallest (the links
/// aligned): `ω_max = √(2K·max(M₃₃, M₄₄)/det M_min)`.
pub fn fastest_rate_rad_per_sec(model: &Model, energy_j: f64) -> Option<f64> {
    let marks = energy_marks(model).ok()?;
    let [[m_aa, m_ab], [_, m_bb]] = model.speed_mass_matrix(&[0.0; 4]);
    let det_min = m_aa * m_bb - m_ab * m_ab;
    let kinetic_j = (energy_j - marks.minimum_j).max(0.0);
    Some((2.0 * kinetic_j * m_aa.max(m_bb) / det_min).sqrt())
}

/// The RK4 step at `energy_j`, s: `longest_dt_secs`, or shorter so that
/// [`fastest_rate_rad_per_sec`] turns an angle at most `max_turn_rad` a step (without gravity,
/// `longest_dt_secs`).
pub fn step_for_turn_secs(
    model: &Model,
    energy_j: f64,
    longest_dt_secs: f64,
    max_turn_rad: f64,
) -> f64 {
    match fastest_rate_rad_per_sec(model, energy_j) {
        Some(omega_max) if omega_max * longest_dt_secs > max_turn_rad => max_turn_rad / omega_max,
        _ => longest_dt_secs,
    }
}

/// `count` energies evenly spaced from `first_j` to `last_j`, J: `A + k·(B − A)/(N − 1)`, the
/// last exactly `B` (the CLI's `--energies A:B:N`, the page's curve).
pub fn evenly_spaced_energies_j(first_j: f64, last_j: f64, count: usize) -> Vec<f64> {
    #[allow(clippy::cast_precision_loss)] // a curve's energies, far below 2^52
    let last = count.saturating_sub(1).max(1) as f64;
    (0..count)
        .map(|k| {
            if k + 1 == count {
                last_j
            } else {
                #[allow(clippy::cast_precision_loss)]
                let k = k as f64;
                first_j + k * (last_j - first_j) / last
            }
        })
        .collect()
}

/// The finite-time Lyapunov exponent `λ_T`, s⁻¹, of each of `starts` over `duration_secs`,
/// by RK4 tangent lanes (the widest the CPU has) in equal steps of at most `max_dt_secs`;
/// `None` where a start's `λ_T` is not finite.
pub fn lyapunov_of_starts(
    model: &Model,
    starts: &[State],
    duration_secs: f64,
    max_dt_secs: f64,
) -> Vec<Option<f64>> {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // T/dt, positive, checked
    let steps = (duration_secs / max_dt_secs).ceil().max(1.0) as u64;
    #[allow(clippy::cast_precision_loss)] // far below 2^52 steps
    let dt_secs = duration_secs / steps as f64;
    let Ok(mut ensemble) = Ensemble::with_tangents(*model, starts, dt_secs) else {
        return vec![None; starts.len()];
    };
    for _ in 0..steps {
        ensemble.step_widest();
    }
    (0..starts.len())
        .map(|i| {
            ensemble
                .finite_time_lyapunov_per_sec(i)
                .filter(|l| l.is_finite())
        })
        .collect()
}

/// `f`, its standard error and the mean of `lambdas_per_sec` against `threshold_per_sec`.
pub fn summarise(energy_j: f64, lambdas_per_sec: &[f64], threshold_per_sec: f64) -> EnergyChaos {
    let samples = lambdas_per_sec.len();
    let chaotic = lambdas_per_sec
        .iter()
        .filter(|&&l| l > threshold_per_sec)
        .count();
    #[allow(clippy::cast_precision_loss)] // counts of starts
    let (m, k) = (samples as f64, chaotic as f64);
    let fraction = if samples == 0 { f64::NAN } else { k / m };
    EnergyChaos {
        energy_j,
        samples,
        chaotic,
        chaotic_fraction: fraction,
        standard_error: (fraction * (1.0 - fraction) / m).sqrt(),
        mean_lyapunov_per_sec: lambdas_per_sec.iter().sum::<f64>() / m,
        threshold_per_sec,
    }
}

/// Chaos at one energy: `settings.samples` starts on `H = energy_j`, their `λ_T`, and the
/// share above the threshold (the module's definitions).
pub fn chaos_at_energy(
    model: &Model,
    energy_j: f64,
    settings: &ChaosSettings,
) -> Result<EnergyChaos, ChaosError> {
    settings.validate()?;
    let starts = energy_surface_starts(model, energy_j, settings.samples, settings.seed)?;
    let dt_secs = step_for_energy_secs(model, energy_j);
    let lambdas = lyapunov_of_starts(model, &starts, settings.duration_secs, dt_secs)
        .into_iter()
        .collect::<Option<Vec<f64>>>()
        .ok_or(ChaosError::NotFinite(energy_j))?;
    Ok(summarise(energy_j, &lambdas, settings.threshold_for(model)))
}

#[cfg(test)]
mod tests;
