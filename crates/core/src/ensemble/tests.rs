use super::*;
use crate::Params;
use crate::lanes::F64x2;

fn seed_model() -> Model {
    Model::new(Params::SEED).expect("the seed's params are valid")
}

/// A small deterministic generator (xorshift64*), uniform in [lo, hi).
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        #[allow(clippy::cast_precision_loss)] // 53 bits fit an f64 exactly
        let unit = bits as f64 / (1_u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    fn state(&mut self) -> State {
        [
            self.uniform(-PI, PI),
            self.uniform(-PI, PI),
            self.uniform(-10.0, 10.0),
            self.uniform(-10.0, 10.0),
        ]
    }
}

#[test]
fn every_lane_matches_the_scalar_step() {
    let model = seed_model();
    let mut rng = Rng(0x1234_5678_9abc_def1);
    // 37: a tail for both widths.
    let starts: Vec<State> = (0..37).map(|_| rng.state()).collect();
    let mut native = Ensemble::new(model, &starts, 1e-3).expect("valid");
    let mut pairs = native.clone();
    let mut scalar = starts.clone();
    for _ in 0..1000 {
        native.step();
        pairs.step_lanes::<F64x2>();
        for x in &mut scalar {
            rk4_step::<f64>(&model, x, 1e-3);
        }
    }
    let mut worst = 0.0_f64;
    for (i, x) in scalar.iter().enumerate() {
        for ensemble in [&native, &pairs] {
            let lane = ensemble.state(i).expect("in range");
            for k in 0..4 {
                worst = worst.max((lane[k] - x[k]).abs());
            }
        }
    }
    assert!(worst <= 1e-12, "worst lane difference {worst:e}");
    assert!((native.t_secs() - 1.0).abs() < 1e-9);
}

/// Starts on a coarse grid that flip within `within_secs` at 1 ms.
fn flipping_starts(within_secs: f64) -> Vec<State> {
    let model = seed_model();
    let starts: Vec<State> = (0..8)
        .flat_map(|i| {
            (0..8).map(move |j| {
                [
                    -PI + (f64::from(i) + 0.5) * PI / 4.0,
                    -PI + (f64::from(j) + 0.5) * PI / 4.0,
                    0.0,
                    0.0,
                ]
            })
        })
        .collect();
    let mut ensemble = Ensemble::new(model, &starts, 1e-3).expect("valid");
    while ensemble.t_secs() < within_secs {
        ensemble.step();
    }
    starts
        .iter()
        .zip(ensemble.flips())
        .filter_map(|(x, flip)| flip.map(|_| *x))
        .collect()
}

#[test]
fn flips_land_in_their_step_and_agree_with_a_fine_step() {
    let model = seed_model();
    let starts = flipping_starts(2.0);
    assert!(starts.len() >= 10, "only {} starts flip", starts.len());
    let dt_secs = 1e-3;
    let mut coarse = Ensemble::new(model, &starts, dt_secs).expect("valid");
    let mut worst = 0.0_f64;
    let mut checked = 0;
    while coarse.t_secs() < 2.5 {
        let t_before = coarse.t_secs();
        let before: Vec<State> = (0..starts.len())
            .map(|i| coarse.state(i).expect("in range"))
            .collect();
        let seen: Vec<bool> = coarse.flips().iter().map(Option::is_some).collect();
        coarse.step();
        for (i, (flip, was)) in coarse.flips().iter().zip(seen).enumerate() {
            let (Some(flip), false) = (flip, was) else {
                continue;
            };
            assert!(
                flip.time_secs >= t_before && flip.time_secs <= coarse.t_secs(),
                "flip at {} s outside its step [{t_before}, {}]",
                flip.time_secs,
                coarse.t_secs()
            );
            // The same step again in 64 steps of dt/64: the crossing the cubic should find.
            let mut fine = Ensemble::new(model, &[before[i]], dt_secs / 64.0).expect("valid");
            for _ in 0..64 {
                fine.step();
            }
            let reference = fine.flips()[0].expect("the fine steps flip in the same step");
            assert_eq!(reference.link, flip.link);
            worst = worst.max((t_before + reference.time_secs - flip.time_secs).abs());
            checked += 1;
        }
    }
    eprintln!("{checked} flips, worst |t(dt) − t(dt/64)| within the step = {worst:e} s");
    assert_eq!(checked, starts.len());
    assert!(worst < 1e-6, "worst flip-time difference {worst:e} s");
}

#[test]
fn starts_below_the_energy_bound_never_flip_and_the_bound_is_tight() {
    let model = seed_model();
    let threshold = flip_energy_threshold(&model);
    let mut rng = Rng(42);
    let mut below = Vec::new();
    while below.len() < 16 {
        let x = [
            rng.uniform(-PI, PI),
            rng.uniform(-PI, PI),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-3.0, 3.0),
        ];
        if !can_flip(&model, &x) {
            assert!(model.energy(&x) < threshold);
            below.push(x);
        }
    }
    let mut ensemble = Ensemble::new(model, &below, 1e-3).expect("valid");
    for _ in 0..20_000 {
        ensemble.step();
    }
    assert!(ensemble.flips().iter().all(Option::is_none));

    // The seed's bound is link B standing up over a hanging link A: V_B = G·(q_b − q_a). At
    // rest 0.01 rad short of that pose the start is below it; a push towards it lifts it over.
    let down = -0.5 * PI;
    let short = [down, down + PI - 0.01, 0.0, 0.0];
    assert!(!can_flip(&model, &short));
    let pushed = [down, down + PI - 0.01, 0.0, 0.3];
    assert!(can_flip(&model, &pushed));
    let excess = model.energy(&pushed) - threshold;
    assert!(
        excess > 0.0 && excess < 1e-4 * threshold.abs(),
        "excess {excess:e} J"
    );
    let mut ensemble = Ensemble::new(model, &[short, pushed], 1e-3).expect("valid");
    for _ in 0..2_000 {
        ensemble.step();
    }
    assert_eq!(ensemble.flips()[0], None);
    let flip = ensemble.flips()[1].expect("the pushed start flips");
    assert_eq!(flip.link, Link::B);
}

#[test]
fn gravity_changed_mid_run_keeps_states_continuous() {
    let mut model = seed_model();
    let mut rng = Rng(7);
    let starts: Vec<State> = (0..6)
        .map(|_| {
            [
                rng.uniform(-0.5, 0.5) - 0.5 * PI,
                rng.uniform(-0.5, 0.5) - 0.5 * PI,
                0.0,
                0.0,
            ]
        })
        .collect();
    let mut ensemble = Ensemble::new(model, &starts, 1e-3).expect("valid");
    let mut scalar = starts.clone();
    for _ in 0..300 {
        ensemble.step();
        for x in &mut scalar {
            rk4_step::<f64>(&model, x, 1e-3);
        }
    }
    let states_before: Vec<State> = (0..6)
        .map(|i| ensemble.state(i).expect("in range"))
        .collect();
    let phi_before: Vec<[f64; 2]> = (0..6).map(|i| ensemble.phi(i).expect("in range")).collect();
    // Gravity turned 30° counter-clockwise: "down" turns with it, so φ drops by 30°.
    let turn = PI / 6.0;
    let gravity = DVec2::from_angle(turn).rotate(model.params().gravity());
    ensemble.set_gravity(gravity).expect("finite gravity");
    model.set_gravity(gravity).expect("finite gravity");
    for i in 0..6 {
        assert_eq!(ensemble.state(i), Some(states_before[i]));
        let phi = ensemble.phi(i).expect("in range");
        for link in 0..2 {
            assert!((phi[link] - (phi_before[i][link] - turn)).abs() < 1e-12);
        }
    }
    for _ in 0..300 {
        ensemble.step();
        for x in &mut scalar {
            rk4_step::<f64>(&model, x, 1e-3);
        }
    }
    for (i, x) in scalar.iter().enumerate() {
        let lane = ensemble.state(i).expect("in range");
        assert!((0..4).all(|k| (lane[k] - x[k]).abs() <= 1e-12));
    }
    assert!(ensemble.set_gravity(DVec2::new(f64::NAN, 0.0)).is_err());
}

#[test]
fn gravity_turning_past_a_link_is_a_flip_now() {
    let model = seed_model();
    // Link A at rest 0.9π from down, link B straight down.
    let start = [-0.5 * PI + 0.9 * PI, -0.5 * PI, 0.0, 0.0];
    let mut ensemble = Ensemble::new(model, &[start], 1e-3).expect("valid");
    ensemble.step();
    // Turning gravity 0.2π clockwise lifts A's φ from 0.9π to 1.1π.
    let gravity = DVec2::from_angle(-0.2 * PI).rotate(model.params().gravity());
    ensemble.set_gravity(gravity).expect("finite gravity");
    let flip = ensemble.flips()[0].expect("flipped by the turn");
    assert_eq!(flip.link, Link::A);
    assert!((flip.time_secs - 1e-3).abs() < 1e-15);
}

#[test]
fn retiring_by_energy_refuses_a_gravity_change_and_bad_input_is_named() {
    let model = seed_model();
    let mut ensemble = Ensemble::new(
        model,
        &[[-0.5 * PI, -0.5 * PI, 0.0, 0.0], [1.5, 1.5, 0.0, 0.0]],
        1e-3,
    )
    .expect("valid");
    ensemble.retire_unreachable();
    assert_eq!(ensemble.live(), &[1]);
    assert_eq!(
        ensemble.set_gravity(DVec2::new(1.0, -9.8)),
        Err(EnsembleError::GravityAfterEnergyRetire)
    );
    assert_eq!(
        Ensemble::new(model, &[], 0.0)
            .expect_err("refused")
            .to_string(),
        "dt_secs must be a finite number > 0 (got 0)"
    );
    let error = Ensemble::new(model, &[[0.0, f64::NAN, 0.0, 0.0]], 1e-3).expect_err("refused");
    assert_eq!(
        error.to_string(),
        "start 0: theta_b must be a finite number (got NaN)"
    );
}

#[test]
fn wrap_pi_is_half_open() {
    assert_eq!(wrap_pi(PI), PI);
    assert_eq!(wrap_pi(-PI), PI);
    assert!((wrap_pi(3.0 * PI + 0.5) - (-PI + 0.5)).abs() < 1e-12);
    assert!((wrap_pi(-0.25) + 0.25).abs() < 1e-15);
}

#[test]
fn the_widest_lanes_step_and_flip_as_the_baseline_does() {
    let model = seed_model();
    let down = down_rad(model.params().gravity());
    // 55 starts, one in 52 of a 53² map (a diagonal sweep): six runs of eight lanes and a tail.
    let grid = MapGrid::new(53, MapWindow::FULL, down, 1..=53).expect("a valid grid");
    let starts: Vec<State> = grid.starts().into_iter().step_by(52).collect();
    let mut baseline = Ensemble::new(model, &starts, 1e-3).expect("valid");
    let mut widest = baseline.clone();
    baseline.step();
    widest.step_widest();
    for i in 0..starts.len() {
        let (a, b) = (
            baseline.state(i).expect("in range"),
            widest.state(i).expect("in range"),
        );
        for k in 0..4 {
            assert!(
                (a[k] - b[k]).abs() <= 1e-14,
                "start {i}, component {k}: {a:?} against {b:?}"
            );
        }
    }
    // The widest retires its flipped pendulums as a map does, so its lanes are gathered from
    // the gaps and its tail padded; the baseline steps every lane straight from the arrays.
    for _ in 1..2000 {
        baseline.step();
        widest.step_widest();
        widest.retire_flipped();
    }
    let flipped = baseline
        .flips()
        .iter()
        .filter(|flip| flip.is_some())
        .count();
    assert!(flipped > 0, "some of the starts flip within 2 s");
    for (i, (a, b)) in baseline.flips().iter().zip(widest.flips()).enumerate() {
        match (a, b) {
            (Some(a), Some(b)) => assert!(
                (a.time_secs - b.time_secs).abs() <= 1e-6 && a.link == b.link,
                "start {i}: {a:?} against {b:?}"
            ),
            (None, None) => {}
            _ => panic!("start {i} flips in one and not the other: {a:?} against {b:?}"),
        }
    }
}

/// Every start's λ_T from an ensemble with tangents, stepped `steps` times by `step`.
fn lanes_lyapunov(starts: &[State], steps: u64, step: fn(&mut Ensemble)) -> Vec<f64> {
    let mut ensemble = Ensemble::with_tangents(seed_model(), starts, 1e-3).expect("valid");
    for _ in 0..steps {
        step(&mut ensemble);
    }
    (0..starts.len())
        .map(|i| {
            ensemble
                .finite_time_lyapunov_per_sec(i)
                .expect("stepped and live")
        })
        .collect()
}

/// The starts at rest a grid's cell apart on both links, within `half_width_deg` of down.
fn starts_near_down(half_width_deg: f64) -> Vec<State> {
    let down = down_rad(seed_model().params().gravity());
    let window = MapWindow::around([0.0, 0.0], half_width_deg.to_radians());
    MapGrid::new(3, window, down, 1..=3)
        .expect("a valid grid")
        .starts()
}

#[test]
fn tangents_leave_the_states_and_flips_as_they_are_and_agree_across_lane_widths() {
    let model = seed_model();
    let mut rng = Rng(0x5eed);
    // 37: runs of eight lanes, of four and two, and a tail for each.
    let starts: Vec<State> = (0..37).map(|_| rng.state()).collect();
    let mut plain = Ensemble::new(model, &starts, 1e-3).expect("valid");
    let mut native = Ensemble::with_tangents(model, &starts, 1e-3).expect("valid");
    let (mut widest, mut pairs, mut scalar) = (native.clone(), native.clone(), native.clone());
    // Past one rescale check, and with a gap in the lanes: the gathered path too.
    for step in 0..300 {
        plain.step();
        native.step();
        widest.step_widest();
        pairs.step_lanes::<F64x2>();
        scalar.step_lanes::<f64>();
        if step == 100 {
            for ensemble in [
                &mut plain,
                &mut native,
                &mut widest,
                &mut pairs,
                &mut scalar,
            ] {
                ensemble.retire_flipped();
                ensemble.live.retain(|&i| i != 5);
            }
        }
    }
    assert!(plain.flips().iter().any(Option::is_some));
    for i in 0..starts.len() {
        assert_eq!(native.state(i), plain.state(i), "start {i}: the value part");
        assert_eq!(native.flips()[i], plain.flips()[i], "start {i}");
        let lambda = native.finite_time_lyapunov_per_sec(i);
        for other in [&widest, &pairs, &scalar] {
            assert_eq!(other.state(i), native.state(i), "start {i}");
            assert_eq!(
                other.finite_time_lyapunov_per_sec(i).map(f64::to_bits),
                lambda.map(f64::to_bits),
                "start {i}: λ by another lane width"
            );
        }
        assert_eq!(lambda.is_some(), native.live().contains(&i), "start {i}");
    }
    assert_eq!(plain.finite_time_lyapunov_per_sec(0), None, "no tangents");
}

#[test]
fn the_lanes_lambda_is_the_single_start_rk4_tangent_flow_s() {
    use crate::lyapunov::{TangentMethod, finite_time_lyapunov};
    let model = seed_model();
    let mut starts = starts_near_down(10.0);
    starts.truncate(2);
    starts.extend(flipping_starts(2.0).into_iter().take(3));
    let duration_secs = 5.0;
    let lanes = lanes_lyapunov(&starts, 5000, Ensemble::step_widest);
    for (start, lambda) in starts.iter().zip(lanes) {
        let single = finite_time_lyapunov(
            &model,
            start,
            duration_secs,
            TangentMethod::Rk4 { dt_secs: 1e-3 },
        )
        .expect("integrates");
        let relative = ((lambda - single) / single).abs();
        assert!(
            relative <= 1e-9,
            "{start:?}: λ_T {lambda} s⁻¹ in lanes, {single} s⁻¹ alone ({relative:e})"
        );
    }
}

#[test]
fn near_down_the_exponent_is_small_and_falls_with_t_and_in_the_chaotic_band_it_is_large() {
    let near_down = starts_near_down(10.0);
    let at_20_secs = lanes_lyapunov(&near_down, 20_000, Ensemble::step_widest);
    let at_50_secs = lanes_lyapunov(&near_down, 50_000, Ensemble::step_widest);
    eprintln!("within 10° of down: λ_20 {at_20_secs:?}, λ_50 {at_50_secs:?} s⁻¹");
    for (start, late) in near_down.iter().zip(&at_50_secs) {
        assert!(*late < 0.2, "{start:?}: λ_50 = {late} s⁻¹");
    }
    // A regular orbit's ‖δ‖ grows about linearly and breathes as it goes round, so one start's
    // λ_T may rise for a while; the largest, which bounds them all, falls as ln(T)/T does.
    let largest = |lambdas: &[f64]| lambdas.iter().copied().fold(f64::MIN, f64::max);
    let (early, late) = (largest(&at_20_secs), largest(&at_50_secs));
    assert!(
        late < early,
        "the largest λ_20 = {early}, λ_50 = {late} s⁻¹"
    );
    assert!(late < 50_f64.ln() / 50.0, "λ_50 = {late} s⁻¹ over ln(T)/T");
    // Starts that flip within 2 s are in the chaotic band.
    let chaotic: Vec<State> = flipping_starts(2.0).into_iter().step_by(4).collect();
    let lambdas = lanes_lyapunov(&chaotic, 20_000, Ensemble::step_widest);
    eprintln!("flipping within 2 s: λ_20 {lambdas:?} s⁻¹");
    for (start, lambda) in chaotic.iter().zip(lambdas) {
        assert!(lambda > 1.0, "{start:?}: λ_20 = {lambda} s⁻¹");
    }
}
