//! Many pendulums under one gravity, stepped together through SIMD lanes, each watched for the
//! first time a link passes over its pivot (a "flip").
//!
//! States live in structure-of-arrays form (`θa`, `θb`, `ωa`, `ωb` each a `Vec<f64>`); a step
//! gathers [`Real::LANES`] pendulums into one lane value, takes one RK4 step of `dt_secs`
//! with [`rk4_step`], and scatters them back; a scalar `rk4_step::<f64>` takes the tail. Every
//! lane computes exactly what the scalar step would.
//!
//! # Flips
//!
//! "Down" is the direction of the gravity in force, at angle `δ = atan2(g_y, g_x)`; a link's
//! angle from down is `φ = θ − δ` (`θa` for link A, the absolute `θb` for link B). Each `φ` is
//! followed continuously: it starts wrapped into (−π, π] and then moves with `θ`, which the
//! integrator never wraps. A link flips when `|φ|` reaches π. The time within the step is found
//! on the cubic Hermite interpolant of `θ` through `(θ, ω)` at both ends of the step (`ω = θ̇`),
//! by bisection to round-off, so it is not rounded to the step.
//!
//! When gravity turns, `δ` is taken to turn the short way (by the change of direction wrapped
//! into (−π, π]), and every `φ` shifts by minus that turn at once: `φ` stays continuous in the
//! pendulum's motion and follows the direction of gravity continuously for turns under π. A
//! shift that takes `|φ|` to π or beyond is a flip at the time of the change (link A is
//! reported if both cross). Zero gravity has no direction: `δ` keeps its last value.
//!
//! # Finite-time Lyapunov exponents
//!
//! An ensemble made by [`Ensemble::with_tangents`] steps one tangent vector `δ` beside each
//! state, for the finite-time exponent `λ_T` of [`crate::lyapunov`] (one definition: `δ` in
//! scaled coordinates `(θa, θb, τ·ωa, τ·ωb)`, `δ(0) = (1, 1, 1, 1)/2`, `τ` the start's
//! [`crate::lyapunov::time_unit_secs`]). Each step runs the same RK4 on dual numbers over the
//! lanes ([`Dual`]`<1, L>`): the value part is the plain step, bit for bit, so the states and
//! the flips are those of an ensemble without tangents, and the tangent part is the derivative
//! of that step, as [`crate::lyapunov::finite_time_lyapunov`] steps it with
//! [`TangentMethod::Rk4`](crate::lyapunov::TangentMethod::Rk4). Every
//! [`TANGENT_RESCALE_CHECK_STEPS`] steps a `δ` nearing overflow or underflow is rescaled by a
//! power of two, which is exact.

mod bound;
mod butterfly;
mod grid;
mod map;
mod offline_map;

pub use bound::{can_flip, flip_energy_threshold, link_flip_energies};
pub use butterfly::{
    BUTTERFLY_DEFAULT_COPIES, BUTTERFLY_DEFAULT_EPSILON_RAD, BUTTERFLY_DT_SECS,
    BUTTERFLY_MAX_COPIES_CPU, BUTTERFLY_MAX_COPIES_GPU, BUTTERFLY_MAX_EPSILON_RAD, Butterfly,
    ButterflyAdvance, ButterflyError, ButterflySpec,
};
pub use grid::{
    F32_RESOLVED_ULPS, GridError, MAP_DT_SECS, MAP_FASTEST_RATE_RAD_PER_SEC, MAP_SIZE_CPU_DEFAULT,
    MAP_SIZE_GPU_DEFAULT, MAP_SIZE_MAX, MAP_SIZE_MIN, MAP_T_MAX_SECS, MapGrid, MapWindow, down_rad,
    map_step_secs,
};
pub use map::{
    Colouring, CpuMap, CpuMapError, MapColouring, MapGravity, MapQuantity, UnknownMapColouring,
    UnknownMapGravity, UnknownMapQuantity, image_row, lyapunov_top_per_sec,
};
pub use offline_map::{
    OFFLINE_MAP_DT_SECS, flip_states, lyapunov_states, offline_map_dt_secs, offline_map_steps,
};

use crate::Decimal;
use crate::dual::Dual;
use crate::error::{ParamError, StateError};
use crate::integrate::rk4_step;
use crate::params::validate_state;
use crate::scalar::Real;
use crate::{Model, State};
use glam::DVec2;
use std::f64::consts::{PI, TAU};
use thiserror::Error;

/// The lane type [`Ensemble::step`] uses: four lanes in two `simd128` registers on wasm with
/// that feature, four auto-vectorised lanes otherwise.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub type NativeLanes = crate::lanes::F64x2x2;
/// The lane type [`Ensemble::step`] uses: four lanes in two `simd128` registers on wasm with
/// that feature, four auto-vectorised lanes otherwise.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
pub type NativeLanes = crate::lanes::F64x4;

/// The lane type [`Ensemble::step_widest`] uses where the CPU has AVX2 and FMA: two 256-bit
/// registers per value, two independent chains per operation; or one 512-bit register where it
/// has AVX-512 (sixteen lanes there spilled to the stack and ran slower than eight).
pub type WideLanes = crate::lanes::Lanes<8>;

/// Widest lane type the gather buffers hold; wider types are stepped one pendulum at a time.
const MAX_LANES: usize = 16;
/// Bisection halvings of the step when locating a flip: past `f64` resolution of a step.
const FLIP_BISECTIONS: u32 = 64;
/// Steps between checks of the tangents' norms: a norm of `2^256` (the rescale threshold)
/// needs λ above 700 s⁻¹ to overflow in 64 steps of 1 ms, and checking every step would cost
/// a pass over the arrays per step.
pub const TANGENT_RESCALE_CHECK_STEPS: u32 = 64;

/// One of the two links.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Link {
    /// Link A, about the fixed pivot O.
    A,
    /// Link B, about the pivot p.
    B,
}

/// The first flip of one pendulum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flip {
    /// When `|φ|` of the link reached π, s from the ensemble's start.
    pub time_secs: f64,
    /// Which link flipped first.
    pub link: Link,
}

/// What an ensemble refuses.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum EnsembleError {
    /// The time step is not a finite number > 0.
    #[error("dt_secs must be a finite number > 0 (got {})", Decimal(*.0))]
    TimeStep(f64),
    /// A start state has a non-finite component.
    #[error("start {index}: {error}")]
    State {
        /// Which start, from 0.
        index: usize,
        /// The component and its value.
        error: StateError,
    },
    /// A gravity component is not finite.
    #[error(transparent)]
    Gravity(#[from] ParamError),
    /// Gravity changed after [`Ensemble::retire_unreachable`], whose proof assumed it constant.
    #[error("gravity cannot change after pendulums were retired by the energy bound")]
    GravityAfterEnergyRetire,
}

/// N pendulums under one model, stepped together by fixed-step RK4, with their first flips.
#[derive(Clone, Debug)]
pub struct Ensemble {
    model: Model,
    dt_secs: f64,
    t_secs: f64,
    theta_a: Vec<f64>,
    theta_b: Vec<f64>,
    omega_a: Vec<f64>,
    omega_b: Vec<f64>,
    /// `φ = θ − down_rad + offset`: the offsets put each start's `φ` in (−π, π].
    offset_a: Vec<f64>,
    offset_b: Vec<f64>,
    /// δ, followed continuously across gravity changes.
    down_rad: f64,
    flips: Vec<Option<Flip>>,
    /// 1 while pendulum `i` has not flipped, 0 once it has: lanes of flipped pendulums then
    /// skip the flip search (a map keeps stepping them, most of its cells in time).
    watching: Vec<f64>,
    /// Indices of the pendulums still stepped, in increasing order.
    live: Vec<usize>,
    energy_retired: bool,
    /// The tangent vectors, for an ensemble made by [`Ensemble::with_tangents`].
    tangents: Option<Box<Tangents>>,
}

/// One tangent vector `δ` per pendulum, in the state's own units, structure of arrays.
#[derive(Clone, Debug)]
struct Tangents {
    /// `δ`'s components `(δθa, δθb, δωa, δωb)`, each a column over the pendulums.
    delta: [Vec<f64>; 4],
    /// `‖δ‖ = ‖stored δ‖ · 2^(256 · rescales)`.
    rescales: Vec<i32>,
    /// How a step is taken: [`step_tangents`].
    step: fn(&mut Ensemble, usize),
    /// `τ`, s, of the scaled coordinates: the start's gravity's.
    tau_secs: f64,
    steps_since_check: u32,
}

impl Tangents {
    /// Rescales the `δ` of `live` pendulums that near overflow or underflow.
    fn rescale(&mut self, live: &[usize]) {
        for &i in live {
            let delta = std::array::from_fn(|k| self.delta[k][i]);
            let norm = crate::lyapunov::scaled_norm(&delta, self.tau_secs);
            if let Some((factor, count)) = crate::lyapunov::rescale(norm) {
                for column in &mut self.delta {
                    column[i] *= factor;
                }
                self.rescales[i] += count;
            }
        }
    }
}

/// One RK4 step of `x` and of its tangent `delta`: the step on dual numbers, whose value part
/// is [`rk4_step`] on `x` bit for bit and whose tangent part is that step's derivative.
#[inline(always)]
fn rk4_tangent_step<L: Real>(model: &Model, x: &mut State<L>, delta: &mut State<L>, h_secs: f64) {
    let mut dual: State<Dual<1, L>> = [
        Dual::new(x[0], [delta[0]]),
        Dual::new(x[1], [delta[1]]),
        Dual::new(x[2], [delta[2]]),
        Dual::new(x[3], [delta[3]]),
    ];
    rk4_step(model, &mut dual, h_secs);
    *x = [dual[0].value, dual[1].value, dual[2].value, dual[3].value];
    *delta = [
        dual[0].tangent[0],
        dual[1].tangent[0],
        dual[2].tangent[0],
        dual[3].tangent[0],
    ];
}

/// The vector instructions [`Ensemble::step_widest`] steps with on this CPU, widest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WidestLanes {
    /// 512-bit registers: a [`WideLanes`] value in one.
    Avx512,
    /// 256-bit registers with fused multiply-add: a [`WideLanes`] value in two.
    Avx2Fma,
    /// This CPU's baseline: [`NativeLanes`].
    Baseline,
}

impl WidestLanes {
    /// What this CPU has (checked each call; a caller that asks often keeps the answer).
    pub fn detected() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx512f") && has!("avx512vl") && has!("avx512dq") && has!("avx512bw") {
                return Self::Avx512;
            }
            if has!("avx2") && has!("fma") {
                return Self::Avx2Fma;
            }
        }
        Self::Baseline
    }

    /// How many pendulums a step takes together.
    pub fn lanes(self) -> usize {
        match self {
            Self::Avx512 | Self::Avx2Fma => WideLanes::LANES,
            Self::Baseline => NativeLanes::LANES,
        }
    }

    /// Its name, for a benchmark's line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Avx512 => "AVX-512",
            Self::Avx2Fma => "AVX2 + FMA",
            Self::Baseline => "this CPU's baseline",
        }
    }
}

/// How many pendulums [`Ensemble::step_widest`] steps together on this CPU: [`WideLanes`]'
/// where it has AVX2 and FMA or AVX-512, else [`NativeLanes`]'.
pub fn widest_lanes() -> usize {
    WidestLanes::detected().lanes()
}

/// The clones [`Ensemble::step_widest`] picks from on x86-64, widest first: each body is
/// compiled for its target's features, which are detected once; the inlined step then runs on
/// the clone's registers.
#[cfg(target_arch = "x86_64")]
#[multiversion::multiversion(targets(
    "x86_64+avx+avx2+fma+avx512f+avx512vl+avx512dq+avx512bw",
    "x86_64+avx+avx2+fma"
))]
fn step_widest_x86(ensemble: &mut Ensemble) {
    // Chosen as the clone is compiled, not at each call.
    multiversion::target::match_target! {
        "x86_64+avx2+fma" => ensemble.step_lanes::<WideLanes>(),
        _ => ensemble.step_lanes::<NativeLanes>(),
    }
}

/// The tangent steps of [`Ensemble::step_widest`] on x86-64, cloned as [`step_widest_x86`] is,
/// through [`NativeLanes`] in every clone: a dual number over four lanes fills the two 256-bit
/// registers a plain [`WideLanes`] value does. One over eight spilled to the stack, with
/// AVX-512 too, and cost 3–7× the plain step instead of about 2×.
#[cfg(target_arch = "x86_64")]
#[multiversion::multiversion(targets(
    "x86_64+avx+avx2+fma+avx512f+avx512vl+avx512dq+avx512bw",
    "x86_64+avx+avx2+fma"
))]
fn step_tangents_widest_x86(ensemble: &mut Ensemble) {
    ensemble.step_lanes_with::<NativeLanes, true>();
}

/// An ensemble with tangents steps here, `width` the lanes its caller asked for (1, 2, 4, or
/// more for the widest): reached only through the pointer [`Ensemble::with_tangents`] stores,
/// so a program that never makes one carries none of this code.
#[cfg(not(target_arch = "wasm32"))]
fn step_tangents(ensemble: &mut Ensemble, width: usize) {
    match width {
        1 => ensemble.step_lanes_with::<f64, true>(),
        2 => ensemble.step_lanes_with::<crate::lanes::Lanes<2>, true>(),
        4 => ensemble.step_lanes_with::<NativeLanes, true>(),
        #[cfg(target_arch = "x86_64")]
        _ => step_tangents_widest_x86(ensemble),
        #[cfg(not(target_arch = "x86_64"))]
        _ => ensemble.step_lanes_with::<NativeLanes, true>(),
    }
}

/// The tangent steps on wasm (the page's worker): [`NativeLanes`] whatever width was asked,
/// which gives the same results at every width, so the module carries one copy of the dual
/// RK4 step instead of three (the SIMD build: 261 KB against 466 KB with three).
#[cfg(target_arch = "wasm32")]
fn step_tangents(ensemble: &mut Ensemble, _width: usize) {
    ensemble.step_lanes_with::<NativeLanes, true>();
}

/// `x` wrapped into (−π, π].
fn wrap_pi(x: f64) -> f64 {
    let r = x - TAU * ((x + PI) / TAU).floor();
    if r <= -PI { r + TAU } else { r }
}

/// The direction of gravity, or `None` for zero gravity.
fn down_angle(gravity: DVec2) -> Option<f64> {
    (gravity != DVec2::ZERO).then(|| gravity.y.atan2(gravity.x))
}

/// Where within a step of `h_secs` the Hermite interpolant of `θ` takes `φ` to ±π, as a
/// fraction of the step, given `φ = θ + shift`; `None` when `|φ|` stays below π at the end.
/// `theta` and `omega` are one link's angle and rate at the step's two ends. The flip search
/// of every CPU path (the module's "Flips"); the GPU kernel's is tested against it.
pub fn flip_fraction(theta: [f64; 2], omega: [f64; 2], shift: f64, h_secs: f64) -> Option<f64> {
    let (phi_0, phi_1) = (theta[0] + shift, theta[1] + shift);
    if phi_1.abs() < PI {
        return None;
    }
    if phi_0.abs() >= PI {
        return Some(0.0);
    }
    let target = PI.copysign(phi_1);
    let gap = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = s3 - 2.0 * s2 + s;
        let h01 = -2.0 * s3 + 3.0 * s2;
        let h11 = s3 - s2;
        h00 * theta[0] + h10 * h_secs * omega[0] + h01 * theta[1] + h11 * h_secs * omega[1] + shift
            - target
    };
    // gap(0) and gap(1) have opposite signs (or gap(1) = 0): bisect the bracket.
    let (mut lo, mut hi) = (0.0, 1.0);
    let lo_sign = gap(0.0) < 0.0;
    for _ in 0..FLIP_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if (gap(mid) < 0.0) == lo_sign {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

impl Ensemble {
    /// Starts every state in `starts` at t = 0 under `model`, to be stepped by `dt_secs`.
    pub fn new(model: Model, starts: &[State], dt_secs: f64) -> Result<Self, EnsembleError> {
        if !(dt_secs.is_finite() && dt_secs > 0.0) {
            return Err(EnsembleError::TimeStep(dt_secs));
        }
        for (index, start) in starts.iter().enumerate() {
            validate_state(start).map_err(|error| EnsembleError::State { index, error })?;
        }
        let down_rad = down_rad(model.params().gravity());
        let offset = |theta: f64| wrap_pi(theta - down_rad) - (theta - down_rad);
        Ok(Self {
            model,
            dt_secs,
            t_secs: 0.0,
            theta_a: starts.iter().map(|x| x[0]).collect(),
            theta_b: starts.iter().map(|x| x[1]).collect(),
            omega_a: starts.iter().map(|x| x[2]).collect(),
            omega_b: starts.iter().map(|x| x[3]).collect(),
            offset_a: starts.iter().map(|x| offset(x[0])).collect(),
            offset_b: starts.iter().map(|x| offset(x[1])).collect(),
            down_rad,
            flips: vec![None; starts.len()],
            watching: vec![1.0; starts.len()],
            live: (0..starts.len()).collect(),
            energy_retired: false,
            tangents: None,
        })
    }

    /// [`Self::new`], each pendulum with a tangent vector for its finite-time Lyapunov
    /// exponent (the module's "Finite-time Lyapunov exponents").
    pub fn with_tangents(
        model: Model,
        starts: &[State],
        dt_secs: f64,
    ) -> Result<Self, EnsembleError> {
        let mut ensemble = Self::new(model, starts, dt_secs)?;
        let tau_secs = crate::lyapunov::time_unit_secs(&model);
        let delta_0 = crate::lyapunov::finite_time_delta_0(tau_secs);
        ensemble.tangents = Some(Box::new(Tangents {
            delta: delta_0.map(|component| vec![component; starts.len()]),
            rescales: vec![0; starts.len()],
            tau_secs,
            step: step_tangents,
            steps_since_check: 0,
        }));
        Ok(ensemble)
    }

    /// Whether the ensemble steps tangent vectors ([`Self::with_tangents`]).
    pub fn has_tangents(&self) -> bool {
        self.tangents.is_some()
    }

    /// Pendulum `index`'s finite-time Lyapunov exponent over the time stepped so far,
    /// `λ_t = (1/t)·ln(‖δ(t)‖/‖δ(0)‖)`, s⁻¹ ([`crate::lyapunov`]'s definition); `None` without
    /// tangents, before the first step, past the end, or once the pendulum was retired (its
    /// tangent stopped with it).
    pub fn finite_time_lyapunov_per_sec(&self, index: usize) -> Option<f64> {
        let tangents = self.tangents.as_deref()?;
        if self.t_secs <= 0.0 || self.live.binary_search(&index).is_err() {
            return None;
        }
        let delta = std::array::from_fn(|k| tangents.delta[k][index]);
        let norm = crate::lyapunov::scaled_norm(&delta, tangents.tau_secs);
        Some(crate::lyapunov::ln_growth(norm, tangents.rescales[index]) / self.t_secs)
    }

    /// Number of pendulums.
    pub fn len(&self) -> usize {
        self.theta_a.len()
    }

    /// Whether the ensemble has no pendulums.
    pub fn is_empty(&self) -> bool {
        self.theta_a.is_empty()
    }

    /// The model, with the gravity in force.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Time stepped so far, s.
    pub fn t_secs(&self) -> f64 {
        self.t_secs
    }

    /// The fixed step, s.
    pub fn dt_secs(&self) -> f64 {
        self.dt_secs
    }

    /// θa of every pendulum, rad.
    pub fn theta_a(&self) -> &[f64] {
        &self.theta_a
    }

    /// θb of every pendulum, rad.
    pub fn theta_b(&self) -> &[f64] {
        &self.theta_b
    }

    /// ωa of every pendulum, rad/s.
    pub fn omega_a(&self) -> &[f64] {
        &self.omega_a
    }

    /// ωb of every pendulum, rad/s.
    pub fn omega_b(&self) -> &[f64] {
        &self.omega_b
    }

    /// Pendulum `index`'s state `(θa, θb, ωa, ωb)`, or `None` past the end.
    pub fn state(&self, index: usize) -> Option<State> {
        (index < self.len()).then(|| {
            [
                self.theta_a[index],
                self.theta_b[index],
                self.omega_a[index],
                self.omega_b[index],
            ]
        })
    }

    /// Pendulum `index`'s unwrapped angles from down `(φa, φb)`, rad, or `None` past the end.
    pub fn phi(&self, index: usize) -> Option<[f64; 2]> {
        (index < self.len()).then(|| {
            [
                self.theta_a[index] - self.down_rad + self.offset_a[index],
                self.theta_b[index] - self.down_rad + self.offset_b[index],
            ]
        })
    }

    /// The first flip of every pendulum, `None` where none has happened.
    pub fn flips(&self) -> &[Option<Flip>] {
        &self.flips
    }

    /// Indices of the pendulums still stepped (all, until one of the `retire_*` calls).
    pub fn live(&self) -> &[usize] {
        &self.live
    }

    /// Stops stepping the pendulums that have flipped: their states stay as they were at the
    /// end of the step that found the flip, and the rest step on faster.
    pub fn retire_flipped(&mut self) {
        let flips = &self.flips;
        self.live.retain(|&i| flips[i].is_none());
    }

    /// Stops stepping the pendulums the energy bound proves can never flip ([`can_flip`]).
    /// The proof needs constant gravity, so [`Self::set_gravity`] is refused afterwards.
    pub fn retire_unreachable(&mut self) {
        let before = self.live.len();
        let live = std::mem::take(&mut self.live);
        self.live = live
            .into_iter()
            .filter(|&i| self.flips[i].is_some() || can_flip(&self.model, &self.state_unchecked(i)))
            .collect();
        self.energy_retired |= self.live.len() < before;
    }

    fn state_unchecked(&self, i: usize) -> State {
        [
            self.theta_a[i],
            self.theta_b[i],
            self.omega_a[i],
            self.omega_b[i],
        ]
    }

    /// Replaces gravity for the steps to come, m/s². States are unchanged; the angles from down
    /// shift as the module describes, and a shift that brings a link over is a flip now.
    pub fn set_gravity(&mut self, gravity: DVec2) -> Result<(), EnsembleError> {
        if self.energy_retired && gravity != self.model.params().gravity() {
            return Err(EnsembleError::GravityAfterEnergyRetire);
        }
        self.model.set_gravity(gravity)?;
        if let Some(down) = down_angle(gravity) {
            self.down_rad += wrap_pi(down - self.down_rad);
        }
        for n in 0..self.live.len() {
            let i = self.live[n];
            if self.flips[i].is_some() {
                continue;
            }
            let phi_a = self.theta_a[i] - self.down_rad + self.offset_a[i];
            let phi_b = self.theta_b[i] - self.down_rad + self.offset_b[i];
            let link = if phi_a.abs() >= PI {
                Some(Link::A)
            } else if phi_b.abs() >= PI {
                Some(Link::B)
            } else {
                None
            };
            if let Some(link) = link {
                self.record_flip(i, self.t_secs, link);
            }
        }
        Ok(())
    }

    /// One RK4 step of `dt_secs` for every live pendulum, [`NativeLanes`] at a time.
    pub fn step(&mut self) {
        self.step_lanes::<NativeLanes>();
    }

    /// [`Self::step`] with the widest lanes the CPU it runs on has ([`WidestLanes`]):
    /// [`WideLanes`] compiled for AVX-512, or for AVX2 and FMA (checked once, at the first
    /// call; [`NativeLanes`] in those registers for an ensemble with tangents), else
    /// [`Self::step`]. Each lane computes what [`Self::step`] computes, in the same order of
    /// operations (Rust never fuses a multiply and an add by itself), so they agree bit for bit.
    pub fn step_widest(&mut self) {
        #[cfg(target_arch = "x86_64")]
        {
            step_widest_x86(self);
        }
        #[cfg(not(target_arch = "x86_64"))]
        self.step();
    }

    /// [`Self::step`] through the lane type `L` (any [`Real`]; `f64` steps one at a time).
    /// Inlined so that a caller compiled for more CPU features steps with them. With tangents,
    /// a lane type of `L`'s width steps them (the same results at every width).
    #[inline(always)]
    pub fn step_lanes<L: Real>(&mut self) {
        if let Some(step) = self.tangents.as_ref().map(|tangents| tangents.step) {
            step(self, L::LANES);
        } else {
            self.step_lanes_with::<L, false>();
        }
    }

    /// [`Self::step_lanes`], the tangents stepped too when `TANGENTS` (a constant, so the plain
    /// steps carry no tangent code).
    #[inline(always)]
    fn step_lanes_with<L: Real, const TANGENTS: bool>(&mut self) {
        let live = std::mem::take(&mut self.live);
        let width = L::LANES;
        let lane_count = if width <= MAX_LANES { width } else { 1 };
        let mut chunks = live.chunks_exact(lane_count);
        for chunk in &mut chunks {
            if lane_count == 1 {
                self.step_one::<TANGENTS>(chunk[0]);
            } else if chunk[lane_count - 1] - chunk[0] == lane_count - 1 {
                // Consecutive pendulums (all of them, unless some were retired): straight from
                // and to the arrays, no gather.
                self.step_run::<L, TANGENTS>(chunk[0]);
            } else {
                self.step_gathered::<L, TANGENTS>(chunk);
            }
        }
        // The last few in lanes too, padded: a map's row is a few hundred pendulums, so one
        // at a time they would cost as much as a tenth of its step.
        let remainder = chunks.remainder();
        if !remainder.is_empty() {
            self.step_gathered::<L, TANGENTS>(remainder);
        }
        if TANGENTS && let Some(tangents) = &mut self.tangents {
            tangents.steps_since_check += 1;
            if tangents.steps_since_check >= TANGENT_RESCALE_CHECK_STEPS {
                tangents.rescale(&live);
                tangents.steps_since_check = 0;
            }
        }
        self.live = live;
        self.t_secs += self.dt_secs;
    }

    /// One step of the `L::LANES` pendulums from `first` on, loaded from and stored to the
    /// arrays directly.
    #[inline(always)]
    fn step_run<L: Real, const TANGENTS: bool>(&mut self, first: usize) {
        let range = first..first + L::LANES;
        let old: State<L> = [
            L::load(&self.theta_a[range.clone()]),
            L::load(&self.theta_b[range.clone()]),
            L::load(&self.omega_a[range.clone()]),
            L::load(&self.omega_b[range.clone()]),
        ];
        let mut x = old;
        if TANGENTS && let Some(tangents) = &mut self.tangents {
            let mut delta: State<L> =
                std::array::from_fn(|k| L::load(&tangents.delta[k][range.clone()]));
            rk4_tangent_step(&self.model, &mut x, &mut delta, self.dt_secs);
            for (component, column) in delta.iter().zip(&mut tangents.delta) {
                component.store(&mut column[range.clone()]);
            }
        } else {
            rk4_step(&self.model, &mut x, self.dt_secs);
        }
        x[0].store(&mut self.theta_a[range.clone()]);
        x[1].store(&mut self.theta_b[range.clone()]);
        x[2].store(&mut self.omega_a[range.clone()]);
        x[3].store(&mut self.omega_b[range.clone()]);
        let offsets = [
            L::load(&self.offset_a[range.clone()]),
            L::load(&self.offset_b[range.clone()]),
        ];
        let watching = L::load(&self.watching[range.clone()]);
        self.search_lanes(range, &old, &x, offsets, watching);
    }

    /// One step of the pendulums `chunk` (at most `L::LANES` of them, not consecutive),
    /// gathered into lanes and scattered back. Lanes past the chunk's end hold a pendulum at
    /// rest, watched by no one and stored nowhere.
    #[inline(always)]
    fn step_gathered<L: Real, const TANGENTS: bool>(&mut self, chunk: &[usize]) {
        let mut old = [[0.0; MAX_LANES]; 4];
        let mut offsets = [[0.0; MAX_LANES]; 2];
        let mut watching = [0.0; MAX_LANES];
        for (lane, &i) in chunk.iter().enumerate() {
            old[0][lane] = self.theta_a[i];
            old[1][lane] = self.theta_b[i];
            old[2][lane] = self.omega_a[i];
            old[3][lane] = self.omega_b[i];
            offsets[0][lane] = self.offset_a[i];
            offsets[1][lane] = self.offset_b[i];
            watching[lane] = self.watching[i];
        }
        let old: State<L> = std::array::from_fn(|k| L::load(&old[k]));
        let mut x = old;
        if TANGENTS && let Some(tangents) = &mut self.tangents {
            let mut gathered = [[0.0; MAX_LANES]; 4];
            for (lanes, column) in gathered.iter_mut().zip(&tangents.delta) {
                for (lane, &i) in chunk.iter().enumerate() {
                    lanes[lane] = column[i];
                }
            }
            let mut delta: State<L> = std::array::from_fn(|k| L::load(&gathered[k]));
            rk4_tangent_step(&self.model, &mut x, &mut delta, self.dt_secs);
            for k in 0..4 {
                delta[k].store(&mut gathered[k]);
            }
            for (lanes, column) in gathered.iter().zip(&mut tangents.delta) {
                for (lane, &i) in chunk.iter().enumerate() {
                    column[i] = lanes[lane];
                }
            }
        } else {
            rk4_step(&self.model, &mut x, self.dt_secs);
        }
        let mut new = [[0.0; MAX_LANES]; 4];
        for k in 0..4 {
            x[k].store(&mut new[k]);
        }
        for (lane, &i) in chunk.iter().enumerate() {
            self.theta_a[i] = new[0][lane];
            self.theta_b[i] = new[1][lane];
            self.omega_a[i] = new[2][lane];
            self.omega_b[i] = new[3][lane];
        }
        let offsets = offsets.map(|o| L::load(&o));
        self.search_lanes(chunk.iter().copied(), &old, &x, offsets, L::load(&watching));
    }

    /// The flip search of the pendulums `indices` (one per lane, from the first) stepped from
    /// `old` to `new`, run only if a lane still watched reached |φ| ≥ π on a link: most steps
    /// of most pendulums cross nothing.
    #[inline(always)]
    fn search_lanes<L: Real>(
        &mut self,
        indices: impl Iterator<Item = usize>,
        old: &State<L>,
        new: &State<L>,
        offsets: [L; 2],
        watching: L,
    ) {
        // The same sums as `search_flip` (φ = θ + (offset − δ)), so the two agree bit for bit.
        let down = L::splat(self.down_rad);
        let (pi, zero, one) = (L::splat(PI), L::splat(0.0), L::splat(1.0));
        let reached = (L::select((new[0] + (offsets[0] - down)).abs().lt(pi), zero, one)
            + L::select((new[1] + (offsets[1] - down)).abs().lt(pi), zero, one))
            * watching;
        // 0 only when every lane still watched stays below π on both links (NaN counts as
        // reached).
        if reached.max_abs() == 0.0 {
            return;
        }
        let mut before = [[0.0; MAX_LANES]; 4];
        let mut after = [[0.0; MAX_LANES]; 4];
        for k in 0..4 {
            old[k].store(&mut before[k]);
            new[k].store(&mut after[k]);
        }
        for (lane, i) in indices.enumerate() {
            let b = std::array::from_fn(|k| before[k][lane]);
            let a = std::array::from_fn(|k| after[k][lane]);
            self.search_flip(i, &b, &a);
        }
    }

    /// The scalar step of pendulum `i`.
    fn step_one<const TANGENTS: bool>(&mut self, i: usize) {
        let before = self.state_unchecked(i);
        let mut after = before;
        if TANGENTS && let Some(tangents) = &mut self.tangents {
            let mut delta = std::array::from_fn(|k| tangents.delta[k][i]);
            rk4_tangent_step::<f64>(&self.model, &mut after, &mut delta, self.dt_secs);
            for (component, column) in delta.iter().zip(&mut tangents.delta) {
                column[i] = *component;
            }
        } else {
            rk4_step::<f64>(&self.model, &mut after, self.dt_secs);
        }
        self.theta_a[i] = after[0];
        self.theta_b[i] = after[1];
        self.omega_a[i] = after[2];
        self.omega_b[i] = after[3];
        self.search_flip(i, &before, &after);
    }

    /// Looks for pendulum `i`'s first flip in its step from `before` to `after`.
    fn search_flip(&mut self, i: usize, before: &State, after: &State) {
        if self.flips[i].is_some() {
            return;
        }
        let h = self.dt_secs;
        let shift_a = self.offset_a[i] - self.down_rad;
        let shift_b = self.offset_b[i] - self.down_rad;
        let flip_a = flip_fraction([before[0], after[0]], [before[2], after[2]], shift_a, h);
        let flip_b = flip_fraction([before[1], after[1]], [before[3], after[3]], shift_b, h);
        let (fraction, link) = match (flip_a, flip_b) {
            (None, None) => return,
            (Some(a), None) => (a, Link::A),
            (None, Some(b)) => (b, Link::B),
            (Some(a), Some(b)) if a <= b => (a, Link::A),
            (Some(_), Some(b)) => (b, Link::B),
        };
        self.record_flip(i, self.t_secs + fraction * h, link);
    }

    /// Pendulum `i`'s first flip, at `time_secs`.
    fn record_flip(&mut self, i: usize, time_secs: f64, link: Link) {
        self.flips[i] = Some(Flip { time_secs, link });
        self.watching[i] = 0.0;
    }
}

#[cfg(test)]
mod tests;
