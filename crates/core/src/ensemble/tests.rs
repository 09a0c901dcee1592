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
