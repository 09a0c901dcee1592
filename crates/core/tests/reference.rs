//! The core against the seed's own method: sympy's Kane equations and scipy's DOP853
//! (fixtures written by `tests/reference/generate.py`).

use serde::Deserialize;
use twolinks_core::integrate::{FixedMethod, MethodSettings, Tolerances, sample_trajectory};
use twolinks_core::{Model, Params, State};

#[derive(Deserialize)]
struct EquationCase {
    params: Params,
    state: State,
    mass_matrix_full: [[f64; 4]; 4],
    forcing_full: [f64; 4],
    energy: f64,
    ends: [f64; 4],
}

#[derive(Deserialize)]
struct Equations {
    cases: Vec<EquationCase>,
}

#[derive(Deserialize)]
struct Run {
    name: String,
    params: Params,
    state: State,
    duration: f64,
    t: Vec<f64>,
    y: Vec<State>,
}

#[derive(Deserialize)]
struct Trajectories {
    runs: Vec<Run>,
}

fn fixture<T: serde::de::DeserializeOwned>(name: &str) -> T {
    let path = format!(
        "{}/../../tests/reference/fixtures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Largest difference relative to the reference's own largest magnitude.
fn relative_error(ours: &[f64], reference: &[f64]) -> f64 {
    let scale = reference
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    ours.iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale
}

#[test]
fn mass_matrix_forcing_energy_and_ends_match_sympy() {
    let equations: Equations = fixture("equations");
    assert!(equations.cases.len() >= 50);
    for (index, case) in equations.cases.iter().enumerate() {
        let model = Model::new(case.params).expect("fixture params are valid");
        let mass = model.mass_matrix_full(&case.state);
        for (row, reference_row) in mass.iter().zip(&case.mass_matrix_full) {
            let error = relative_error(row, reference_row);
            assert!(
                error <= 1e-12,
                "case {index}: mass matrix row off by {error:e}"
            );
        }
        let forcing = model.forcing_full(&case.state);
        let error = relative_error(&forcing, &case.forcing_full);
        assert!(error <= 1e-12, "case {index}: forcing off by {error:e}");

        // The closed-form right-hand side is M⁻¹F of the same matrices.
        let derivative = model.derivative(&case.state);
        let m = &case.mass_matrix_full;
        let f = &case.forcing_full;
        let mf: Vec<f64> = (0..4)
            .map(|i| (0..4).map(|j| m[i][j] * derivative[j]).sum())
            .collect();
        let error = relative_error(&mf, f);
        assert!(
            error <= 1e-12,
            "case {index}: M·derivative − F off by {error:e}"
        );

        let energy = model.energy(&case.state);
        let scale =
            model.kinetic_energy(&case.state).abs() + model.potential_energy(&case.state).abs();
        assert!(
            (energy - case.energy).abs() <= 1e-12 * scale,
            "case {index}: energy {energy} vs {}",
            case.energy
        );
        let (a_end, b_end) = model.ends(&case.state);
        let error = relative_error(&[a_end.x, a_end.y, b_end.x, b_end.y], &case.ends);
        assert!(error <= 1e-12, "case {index}: ends off by {error:e}");
    }
}

/// Largest angle difference, rad, over the run's samples.
fn max_angle_error(run: &Run, settings: MethodSettings) -> f64 {
    let model = Model::new(run.params).expect("valid");
    let mut ours = Vec::new();
    sample_trajectory(
        &model,
        &run.state,
        run.duration,
        run.t.len(),
        settings,
        |t, x| ours.push((t, *x)),
    )
    .expect("integrates");
    assert_eq!(ours.len(), run.t.len());
    ours.iter()
        .zip(run.t.iter().zip(&run.y))
        .map(|((t, x), (t_ref, y_ref))| {
            assert!(
                (t - t_ref).abs() <= 1e-15 * run.duration,
                "{}: sample time {t} vs {t_ref}",
                run.name
            );
            (x[0] - y_ref[0]).abs().max((x[1] - y_ref[1]).abs())
        })
        .fold(0.0, f64::max)
}

fn runs() -> Vec<Run> {
    fixture::<Trajectories>("trajectories").runs
}

#[test]
fn dop853_reproduces_the_seed_scenario_within_1e_8_rad() {
    let seed = runs()
        .into_iter()
        .find(|run| run.name == "seed")
        .expect("seed run");
    assert_eq!(seed.params, Params::SEED);
    assert_eq!(seed.state, twolinks_core::SEED_INITIAL_STATE);
    let tolerances = Tolerances {
        rtol: 1e-12,
        atol: 1e-12,
    };
    let error = max_angle_error(&seed, MethodSettings::Dop853(tolerances));
    assert!(error <= 1e-8, "dop853 at 1e-12: {error:e} rad");
}

#[test]
fn every_method_tracks_every_reference_run() {
    let tight = Tolerances {
        rtol: 1e-12,
        atol: 1e-12,
    };
    // (settings, bound in rad). Two runs are chaotic enough to amplify 1e-12 local errors
    // to ~1e-7 over 3 s; the bounds hold ~5x over the largest error measured on any run.
    let cases = [
        (MethodSettings::Dop853(tight), 3e-7),
        (MethodSettings::Dopri5(tight), 1e-6),
        (
            MethodSettings::Fixed {
                method: FixedMethod::Rk4,
                dt_secs: 1e-4,
            },
            2e-6,
        ),
        (
            MethodSettings::Fixed {
                method: FixedMethod::Gl4,
                dt_secs: 1e-4,
            },
            2e-7,
        ),
    ];
    for run in runs() {
        for (settings, bound) in cases {
            let error = max_angle_error(&run, settings);
            assert!(
                error <= bound,
                "{}: {settings:?}: {error:e} rad (bound {bound:e})",
                run.name
            );
        }
    }
}

#[test]
fn dop853_at_the_reference_tolerance_is_scipys_dop853() {
    // Same tableau, error norm and step control as scipy: at scipy's own tolerance the two
    // agree far below what the tolerance alone would promise on these chaotic runs.
    let reference_tolerances = Tolerances {
        rtol: 1e-13,
        atol: 1e-13,
    };
    for run in runs() {
        let error = max_angle_error(&run, MethodSettings::Dop853(reference_tolerances));
        assert!(error <= 1e-9, "{}: {error:e} rad", run.name);
    }
}
