use super::*;
use crate::Params;
use crate::integrate::Tolerances;
use crate::lyapunov::{TangentMethod, finite_time_lyapunov};
use std::f64::consts::{PI, TAU};

fn seed() -> Model {
    Model::new(Params::SEED).expect("the seed's constants are valid")
}

/// `x` wrapped into [−π, π).
fn wrap(x: f64) -> f64 {
    (x + PI).rem_euclid(TAU) - PI
}

#[test]
fn the_seeds_marks_are_its_well_and_its_energy_bound() {
    let marks = energy_marks(&seed()).expect("gravity");
    // q_a = 0.1·0.1 + 0.1·0.2 = 0.03 kg·m, q_b = 0.1·0.075 = 0.0075 kg·m, G = 9.8 m/s².
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(marks.minimum_j, -9.8 * 0.0375), "{marks:?}");
    assert!(close(marks.maximum_j, 9.8 * 0.0375), "{marks:?}");
    assert!(close(marks.inner_flip_j, 9.8 * 0.0225), "{marks:?}");
    assert!(close(marks.outer_flip_j, -9.8 * 0.0225), "{marks:?}");
    // The minimum is the rest pose hanging down.
    let rest = [-PI / 2.0, -PI / 2.0, 0.0, 0.0];
    assert!(close(seed().energy(&rest), marks.minimum_j));
}

#[test]
fn every_start_lies_on_its_energy_surface_to_round_off() {
    let model = seed();
    let marks = energy_marks(&model).expect("gravity");
    let scale_j = marks.maximum_j - marks.minimum_j;
    for energy_j in [
        marks.minimum_j,
        marks.minimum_j + 1e-6,
        -0.3,
        0.0,
        0.3,
        0.5,
        3.0,
    ] {
        let starts = energy_surface_starts(&model, energy_j, 500, 7).expect("starts");
        assert_eq!(starts.len(), 500);
        for start in &starts {
            let error_j = (model.energy(start) - energy_j).abs();
            assert!(
                error_j < 1e-14 * scale_j.max(energy_j.abs()) * 10.0,
                "E = {energy_j} J: {start:?} has {} J",
                model.energy(start)
            );
        }
    }
}

/// The density the draw should follow over (φa, φb) from down, on an `n`×`n` grid of cell
/// centres: `√det M` where `V < E`, else 0.
fn expected_density(model: &Model, energy_j: f64, n: usize) -> Vec<Vec<f64>> {
    let down = -PI / 2.0;
    #[allow(clippy::cast_precision_loss)]
    let at = |k: usize| -PI + (k as f64 + 0.5) * TAU / n as f64;
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let x = [down + at(i), down + at(j), 0.0, 0.0];
                    if model.potential_energy(&x) >= energy_j {
                        return 0.0;
                    }
                    let [[a, b], [_, c]] = model.speed_mass_matrix(&x);
                    (a * c - b * b).sqrt()
                })
                .collect()
        })
        .collect()
}

/// Pearson's χ² of `counts` against `expected` shares (summing to 1), over bins with any.
fn chi_squared(counts: &[usize], expected: &[f64]) -> f64 {
    #[allow(clippy::cast_precision_loss)]
    let total = counts.iter().sum::<usize>() as f64;
    counts
        .iter()
        .zip(expected)
        .filter(|(_, e)| **e > 0.0)
        .map(|(&c, &e)| {
            #[allow(clippy::cast_precision_loss)]
            let c = c as f64;
            (c - total * e).powi(2) / (total * e)
        })
        .sum()
}

/// Counts of `values` in `bins` equal bins over [−π, π).
fn histogram(values: impl Iterator<Item = f64>, bins: usize) -> Vec<usize> {
    let mut counts = vec![0; bins];
    for value in values {
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            clippy::cast_precision_loss
        )]
        let bin = (((wrap(value) + PI) / TAU * bins as f64) as usize).min(bins - 1);
        counts[bin] += 1;
    }
    counts
}

#[test]
fn the_angles_follow_the_root_of_the_mass_matrix_determinant_where_v_is_below_e() {
    let model = seed();
    let bins = 12;
    let fine = 24 * bins;
    // One energy where the well bounds the angles (link A cannot flip, link B can), one above
    // the top where every pose is allowed and only √det M shapes the draw.
    for energy_j in [0.0, 0.6] {
        let starts = energy_surface_starts(&model, energy_j, 40_000, 11).expect("starts");
        let density = expected_density(&model, energy_j, fine);
        let total: f64 = density.iter().flatten().sum();
        // φa's marginal, and the links' angle θa − θb (on which det M depends).
        let phi_a_share: Vec<f64> = (0..bins)
            .map(|b| density[b * 24..(b + 1) * 24].iter().flatten().sum::<f64>() / total)
            .collect();
        let phi_a = histogram(starts.iter().map(|x| x[0] + PI / 2.0), bins);
        let mut relative_share = vec![0.0; bins];
        for (i, column) in density.iter().enumerate() {
            for (j, weight) in column.iter().enumerate() {
                #[allow(clippy::cast_precision_loss)]
                let relative = TAU * (i as f64 - j as f64) / fine as f64;
                let bin = histogram(std::iter::once(relative + 1e-9), bins)
                    .iter()
                    .position(|&c| c == 1)
                    .expect("one bin");
                relative_share[bin] += weight / total;
            }
        }
        let relative = histogram(starts.iter().map(|x| x[0] - x[1]), bins);
        // 11 degrees of freedom: χ² above 40 has a chance under 1e-4 (a fixed seed besides).
        let chi_phi_a = chi_squared(&phi_a, &phi_a_share);
        let chi_relative = chi_squared(&relative, &relative_share);
        assert!(
            chi_phi_a < 40.0,
            "E = {energy_j}: χ² {chi_phi_a}, {phi_a:?}"
        );
        assert!(chi_relative < 40.0, "E = {energy_j}: χ² {chi_relative}");
        // The test can tell: a draw uniform in θ would be far off the weighted shares.
        let uniform = vec![1.0 / 12.0; bins];
        if energy_j > 0.5 {
            assert!(chi_squared(&relative, &uniform) > 1000.0);
        }
        assert!(
            starts.iter().all(|x| model.potential_energy(x) < energy_j),
            "E = {energy_j}"
        );
    }
}

#[test]
fn the_momentum_is_uniform_in_angle_on_its_ellipse() {
    // With p = L·u, u's angle is uniform: ½|u|² = T and u₁ = √M₃₃·ωa + (M₃₄/√M₃₃)·ωb, so
    // cos²(angle) = u₁²/(2T) has the mean ½ of a uniform angle, and u₁ is as often > 0 as < 0.
    let model = seed();
    let starts = energy_surface_starts(&model, 0.1, 20_000, 3).expect("starts");
    let mut cos2_sum = 0.0;
    let mut positive = 0_usize;
    for x in &starts {
        let [[a, b], _] = model.speed_mass_matrix(x);
        let u_1 = a.sqrt() * x[2] + b / a.sqrt() * x[3];
        let kinetic_j = model.kinetic_energy(x);
        cos2_sum += u_1 * u_1 / (2.0 * kinetic_j);
        positive += usize::from(u_1 > 0.0);
    }
    #[allow(clippy::cast_precision_loss)]
    let n = starts.len() as f64;
    // Standard errors: √(1/8n) ≈ 0.0025 for the mean of cos², √(n/4) ≈ 71 for the count.
    assert!((cos2_sum / n - 0.5).abs() < 0.012, "{}", cos2_sum / n);
    #[allow(clippy::cast_precision_loss)]
    let off = (positive as f64 - n / 2.0).abs();
    assert!(off < 360.0, "{positive} of {n}");
}

#[test]
fn the_same_seed_and_energy_give_the_same_starts_and_another_seed_others() {
    let model = seed();
    let a = energy_surface_starts(&model, -0.1, 50, 5).expect("starts");
    let b = energy_surface_starts(&model, -0.1, 50, 5).expect("starts");
    let c = energy_surface_starts(&model, -0.1, 50, 6).expect("starts");
    assert_eq!(a, b);
    assert_ne!(a, c);
    // The first starts of a longer draw are the shorter draw's.
    let longer = energy_surface_starts(&model, -0.1, 80, 5).expect("starts");
    assert_eq!(a[..], longer[..50]);
}

#[test]
fn the_lanes_lambda_is_dop853s_on_the_same_starts() {
    let model = seed();
    // Short enough that RK4 at 1 ms and DOP853 at 1e-11 still follow one orbit: chaos
    // amplifies RK4's step error by e^(λT), and λ reaches 3 s⁻¹ here (over 2 s the two
    // part by 0.7 %).
    let duration_secs = 1.0;
    let starts = energy_surface_starts(&model, -0.1, 12, 2).expect("starts");
    let mut worst = 0.0_f64;
    let dt_secs = step_for_energy_secs(&model, -0.1);
    assert!(dt_secs < 1e-3 && dt_secs > 5e-4, "{dt_secs}");
    let lanes = lyapunov_of_starts(&model, &starts, duration_secs, dt_secs);
    let method = TangentMethod::Dop853(Tolerances {
        rtol: 1e-11,
        atol: 1e-11,
    });
    for (start, lane) in starts.iter().zip(lanes) {
        let lane = lane.expect("finite");
        let reference =
            finite_time_lyapunov(&model, start, duration_secs, method).expect("integrates");
        let off = (lane - reference).abs() / (reference.abs() + 0.1);
        worst = worst.max(off);
        assert!(off < 0.01, "{start:?}: lanes {lane}, dop853 {reference}");
    }
    println!("largest relative difference {worst:e}");
}

#[test]
fn at_high_energy_the_shortened_step_keeps_regular_orbits_regular() {
    // Both links turning fast: 11.5 J, regular by DOP853 (λ_T 0.15 s⁻¹ over 50 s)
    // but chaotic-looking by RK4 at 1 ms (3.3 s⁻¹).
    let model = seed();
    let start = [-1.0, 2.0, 30.0, -120.0];
    let energy_j = model.energy(&start);
    let duration_secs = 50.0;
    let method = TangentMethod::Dop853(Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    });
    let reference = finite_time_lyapunov(&model, &start, duration_secs, method).expect("runs");
    let dt_secs = step_for_energy_secs(&model, energy_j);
    let lanes = lyapunov_of_starts(&model, &[start], duration_secs, dt_secs)[0].expect("finite");
    let threshold = default_threshold_per_sec(&model, duration_secs);
    assert!(reference < threshold, "{reference}");
    assert!(
        lanes < threshold,
        "dt {dt_secs} s: {lanes} against {reference}"
    );
    let coarse = lyapunov_of_starts(&model, &[start], duration_secs, 1e-3)[0].expect("finite");
    assert!(
        coarse > threshold,
        "the test tells the steps apart: {coarse}"
    );
}

#[test]
fn no_start_near_the_minimum_is_chaotic() {
    let model = seed();
    let marks = energy_marks(&model).expect("gravity");
    let settings = ChaosSettings::new(64, 20.0);
    for energy_j in [marks.minimum_j, marks.minimum_j + 0.02] {
        let low = chaos_at_energy(&model, energy_j, &settings).expect("runs");
        assert_eq!(low.chaotic, 0, "{low:?}");
        assert_eq!(low.chaotic_fraction, 0.0);
        assert!(low.mean_lyapunov_per_sec < low.threshold_per_sec, "{low:?}");
    }
}

#[test]
fn most_starts_between_the_flip_energies_are_chaotic_for_the_seeds_links() {
    let model = seed();
    let marks = energy_marks(&model).expect("gravity");
    let between = 0.5 * (marks.outer_flip_j + marks.inner_flip_j);
    let result = chaos_at_energy(&model, between, &ChaosSettings::new(64, 20.0)).expect("runs");
    assert_eq!(result.samples, 64);
    assert!(result.chaotic_fraction > 0.5, "{result:?}");
    assert!(result.standard_error > 0.0 && result.standard_error < 0.07);
    assert!(result.mean_lyapunov_per_sec > 1.0, "{result:?}");
}

#[test]
fn the_summary_counts_above_the_threshold_with_the_binomial_error() {
    let result = summarise(1.0, &[0.1, 0.2, 3.0, 4.0], 0.5);
    assert_eq!(result.chaotic, 2);
    assert_eq!(result.chaotic_fraction, 0.5);
    assert!((result.standard_error - 0.25).abs() < 1e-15);
    assert!((result.mean_lyapunov_per_sec - 1.825).abs() < 1e-15);
}

#[test]
fn the_default_threshold_is_twice_the_regular_growth_in_swing_times() {
    let model = seed();
    let tau = crate::lyapunov::time_unit_secs(&model);
    let threshold = default_threshold_per_sec(&model, 100.0);
    assert!((threshold - 2.0 * (100.0 / tau).ln() / 100.0).abs() < 1e-15);
}

#[test]
fn bad_requests_are_refused_by_name() {
    let model = seed();
    let marks = energy_marks(&model).expect("gravity");
    let below = chaos_at_energy(&model, marks.minimum_j - 0.01, &ChaosSettings::new(4, 1.0));
    assert!(
        matches!(below, Err(ChaosError::BelowMinimum { .. })),
        "{below:?}"
    );
    let message = below.expect_err("refused").to_string();
    assert!(
        message.contains("below the potential's minimum"),
        "{message}"
    );
    assert_eq!(
        chaos_at_energy(&model, 0.0, &ChaosSettings::new(0, 1.0)),
        Err(ChaosError::NoSamples)
    );
    assert_eq!(
        chaos_at_energy(&model, 0.0, &ChaosSettings::new(4, -1.0)),
        Err(ChaosError::Duration(-1.0))
    );
    assert!(matches!(
        chaos_at_energy(&model, f64::NAN, &ChaosSettings::new(4, 1.0)),
        Err(ChaosError::EnergyNotFinite(_))
    ));
    let weightless = Model::new(Params {
        g_y: 0.0,
        ..Params::SEED
    })
    .expect("valid");
    assert_eq!(energy_marks(&weightless), Err(ChaosError::NoGravity));
}

#[test]
fn a_grid_of_energies_runs_from_its_first_to_exactly_its_last() {
    let energies_j = super::evenly_spaced_energies_j(-0.3675, 3.0, 46);
    assert_eq!(energies_j.len(), 46);
    assert_eq!(energies_j[0], -0.3675);
    assert_eq!(energies_j[45], 3.0);
    let step_j = (3.0 + 0.3675) / 45.0;
    for pair in energies_j.windows(2) {
        assert!((pair[1] - pair[0] - step_j).abs() < 1e-12, "{pair:?}");
    }
}
