//! The three places a person reads λ for one start agree, or differ for a reason said here:
//! the Lyapunov map's λ_T (the core's lanes, RK4), `twolinks lyapunov`'s λ_T (DOP853) and its
//! λ₁, and the butterfly's `ln(spread/ε)/t`.
//!
//! - The map and `twolinks lyapunov` compute one definition, λ_T with `δ(0) = (1, 1, 1, 1)/2` in
//!   scaled coordinates; they differ only by the integrator (RK4 at the map's step against
//!   DOP853), which a chaotic start amplifies like its own `δ`.
//! - λ₁ follows the first Gram–Schmidt vector, which starts along θa, not along `δ(0)`; the
//!   butterfly follows the farthest of K copies started ε apart in (θa, θb) and measures their
//!   angle distance only. Each is `λ₁ + ln(c)/T` for a prefactor `c` of its start and its
//!   norm, so over the same T they part by `|ln(c₁/c₂)|/T` (0.8/T for the start here), and meet
//!   as T grows.
//! - The butterfly is a measure of *finite* ε: once its spread nears a radian the copies stop
//!   parting exponentially (angles wrap), and its λ falls like `ln(π/ε)/t`. The page's
//!   butterfly read-out is λ while its spread is small.

use twolinks_core::ensemble::{Butterfly, ButterflySpec, Ensemble};
use twolinks_core::integrate::Tolerances;
use twolinks_core::lyapunov::{TangentMethod, finite_time_lyapunov, lyapunov_spectrum};
use twolinks_core::{Model, Params, State};

/// A start at rest in the chaotic band: θa 120°, θb −150° from down (the seed's down is −y).
fn chaotic_start() -> State {
    let down = -std::f64::consts::FRAC_PI_2;
    [
        down + 120f64.to_radians(),
        down - 150f64.to_radians(),
        0.0,
        0.0,
    ]
}

const DT_SECS: f64 = 1e-3;
const DOP853: TangentMethod = TangentMethod::Dop853(Tolerances {
    rtol: 1e-10,
    atol: 1e-10,
});

/// λ_T on the map's lanes (RK4 at the map's step), as the worker and `twolinks map` step it.
fn map_lambda(model: Model, start: State, t_secs: f64) -> f64 {
    let mut lanes = Ensemble::with_tangents(model, &[start], DT_SECS).expect("a valid start");
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // a few thousand steps
    let steps = (t_secs / DT_SECS).round() as u64;
    for _ in 0..steps {
        lanes.step();
    }
    lanes.finite_time_lyapunov_per_sec(0).expect("stepped")
}

/// The butterfly's λ at `t_secs`, and its spread then, rad: `copies` around `start`, ε apart.
fn butterfly_lambda(model: Model, start: State, epsilon_rad: f64, t_secs: f64) -> (f64, f64) {
    let spec = ButterflySpec {
        copies: 64,
        epsilon_rad,
    };
    let mut butterfly = Butterfly::new(model, start, spec, DT_SECS).expect("a valid butterfly");
    butterfly.advance_to(t_secs, u64::MAX).expect("it steps");
    (
        butterfly.ftle_per_sec().expect("t > 0"),
        butterfly.spread_rad(),
    )
}

fn lambda_1(model: &Model, start: &State, t_secs: f64) -> f64 {
    lyapunov_spectrum(model, start, t_secs, 0.1, DOP853)
        .expect("it runs")
        .exponents_per_sec[0]
}

#[test]
fn the_map_and_the_cli_compute_one_lambda_t() {
    let model = Model::new(Params::SEED).expect("the seed's constants are valid");
    let start = chaotic_start();
    // Before the RK4 and DOP853 orbits part (about 3 s at λ ≈ 4.5 s⁻¹ and a 1 ms step).
    let t_secs = 2.0;
    let map = map_lambda(model, start, t_secs);
    let cli = finite_time_lyapunov(&model, &start, t_secs, DOP853).expect("it runs");
    assert!(map > 1.0, "a chaotic start: λ_T {map} s⁻¹");
    assert!(
        (map - cli).abs() <= 1e-3 * cli,
        "map λ_T {map} against the CLI's {cli}"
    );
}

#[test]
fn the_largest_exponent_and_lambda_t_part_by_a_prefactor_over_t() {
    let model = Model::new(Params::SEED).expect("the seed's constants are valid");
    let start = chaotic_start();
    for t_secs in [50.0, 200.0] {
        let cli = finite_time_lyapunov(&model, &start, t_secs, DOP853).expect("it runs");
        let lambda_1 = lambda_1(&model, &start, t_secs);
        // |ln c| ≈ 0.8 for this start: the gap shrinks like 1/T.
        assert!(
            (lambda_1 - cli).abs() <= 1.5 / t_secs,
            "T {t_secs} s: λ₁ {lambda_1} against λ_T {cli}"
        );
    }
}

#[test]
fn the_butterfly_reads_lambda_while_its_spread_is_small_and_less_once_it_has_parted() {
    let model = Model::new(Params::SEED).expect("the seed's constants are valid");
    let start = chaotic_start();
    let t_secs = 2.0;
    let cli = finite_time_lyapunov(&model, &start, t_secs, DOP853).expect("it runs");
    let (ftle, spread) = butterfly_lambda(model, start, 1e-9, t_secs);
    assert!(spread < 1e-3, "still close: {spread} rad");
    assert!(
        (ftle - cli).abs() <= 2.0 / t_secs,
        "the butterfly's λ {ftle} against λ_T {cli}"
    );
    assert!((ftle - lambda_1(&model, &start, t_secs)).abs() <= 2.0 / t_secs);
    // Parted: the angles wrap, the spread stops near a radian, and λ falls like ln(π/ε)/t.
    let t_secs = 20.0;
    let cli = finite_time_lyapunov(&model, &start, t_secs, DOP853).expect("it runs");
    let (ftle, spread) = butterfly_lambda(model, start, 1e-9, t_secs);
    assert!(spread > 0.5, "parted: {spread} rad");
    assert!(
        ftle < 0.5 * cli,
        "the butterfly's λ {ftle} well under λ_T {cli} once parted"
    );
}
