//! The chaos map's step against DOP853 at T = 2 s: a map's starts are at rest, so its fastest
//! rates are those of the potential's maximum (both links up), and they grow as √|g|. Under a
//! strong gravity the map's step follows them (`map_step_secs`); the seed's keeps its own.

use std::f64::consts::PI;
use twolinks_colour::FlipState;
use twolinks_core::ensemble::{
    CpuMap, Ensemble, MAP_DT_SECS, MapGravity, MapGrid, MapQuantity, MapWindow,
    OFFLINE_MAP_DT_SECS, down_rad, flip_states, lyapunov_states, map_step_secs,
    offline_map_dt_secs, offline_map_steps,
};
use twolinks_core::integrate::{Adaptive, Dop853, Tolerances};
use twolinks_core::lyapunov::{TangentMethod, finite_time_lyapunov};
use twolinks_core::{Model, Params, State};

const DURATION_SECS: f64 = 2.0;
/// `twolinks lyapunov`'s default tolerances.
const REFERENCE: Tolerances = Tolerances {
    rtol: 1e-10,
    atol: 1e-10,
};

fn model_under(g_mps2: f64) -> Model {
    Model::new(Params {
        g_x: 0.0,
        g_y: -g_mps2,
        ..Params::SEED
    })
    .expect("valid")
}

/// The first time DOP853 takes either link over its pivot (`|θ − down| = π`) within T, on
/// its dense output.
fn dop853_flip_secs(model: &Model, start: &State, down: f64) -> Option<f64> {
    let over = |x: &State| (x[0] - down).abs() >= PI || (x[1] - down).abs() >= PI;
    let mut solver: Adaptive<Dop853, &Model> =
        Adaptive::new(model, 0.0, *start, DURATION_SECS, REFERENCE);
    while !solver.finished() {
        let t_before = solver.t();
        solver.step().expect("DOP853 steps");
        if over(solver.y()) {
            let (mut lo, mut hi) = (t_before, solver.t());
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if over(&solver.dense_at(mid)) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
    }
    None
}

/// How a map's λ_T and flips compare with DOP853's on the same starts.
#[derive(Debug)]
struct Agreement {
    /// The map's mean λ_T against DOP853's, relative.
    mean_relative: f64,
    /// Pixels whose λ_T is within 5 % of DOP853's, as a share.
    within_5_percent: f64,
    /// Pixels that flip by one and not the other within T.
    flips_of_another_kind: usize,
    /// Flips both see more than 1 ms apart, as a share of those flips.
    flips_off_by_1_ms: f64,
}

#[allow(clippy::cast_precision_loss)] // a thousand pixels
fn agreement(map: &[(Option<f64>, f64)], reference: &[(Option<f64>, f64)]) -> Agreement {
    let n = map.len() as f64;
    let mean = |v: &[(Option<f64>, f64)]| v.iter().map(|p| p.1).sum::<f64>() / n;
    let within = map
        .iter()
        .zip(reference)
        .filter(|(m, r)| ((m.1 - r.1) / r.1).abs() < 0.05)
        .count();
    let kinds = map
        .iter()
        .zip(reference)
        .filter(|(m, r)| m.0.is_some() != r.0.is_some())
        .count();
    let both: Vec<f64> = map
        .iter()
        .zip(reference)
        .filter_map(|(m, r)| Some((m.0? - r.0?).abs()))
        .collect();
    Agreement {
        mean_relative: (mean(map) - mean(reference)) / mean(reference),
        within_5_percent: within as f64 / n,
        flips_of_another_kind: kinds,
        flips_off_by_1_ms: both.iter().filter(|&&d| d > 1e-3).count() as f64 / both.len() as f64,
    }
}

/// The page's map (the worker's f64 lanes) at `dt_secs`: each pixel's flip and λ_T at T.
fn page_map(model: &Model, grid: MapGrid, dt_secs: f64) -> Vec<(Option<f64>, f64)> {
    let mut map = CpuMap::with_quantity(
        *model,
        grid,
        dt_secs,
        MapGravity::Hold,
        MapQuantity::Lyapunov,
    )
    .expect("valid");
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // a few thousand steps
    map.advance((DURATION_SECS / dt_secs).round() as u64);
    assert!((map.t_secs() - DURATION_SECS).abs() < 1e-9);
    let size = grid.size();
    (0..size * size)
        .map(|k| {
            let flip = map.flip_secs(k % size, k / size);
            (flip, map.lyapunov_per_sec(k).expect("stepped"))
        })
        .collect()
}

#[test]
fn the_seeds_map_keeps_its_steps_and_a_strong_gravity_takes_a_third_of_them() {
    for g_mps2 in [9.8, 9.81] {
        let seed = model_under(g_mps2);
        assert_eq!(map_step_secs(&seed, MAP_DT_SECS), MAP_DT_SECS);
        assert_eq!(offline_map_dt_secs(&seed), OFFLINE_MAP_DT_SECS);
        assert_eq!(offline_map_steps(&seed, 10.0), 10_000);
    }
    let strong = model_under(50.0);
    assert!((map_step_secs(&strong, MAP_DT_SECS) - MAP_DT_SECS / 3.0).abs() < 1e-18);
    assert!((offline_map_dt_secs(&strong) - OFFLINE_MAP_DT_SECS / 3.0).abs() < 1e-18);
    assert_eq!(offline_map_steps(&strong, DURATION_SECS), 6000);
    let weightless = model_under(0.0);
    assert_eq!(map_step_secs(&weightless, MAP_DT_SECS), MAP_DT_SECS);
}

/// A 32² map of the seed's links under |g| = 50 m/s² (rates 2.26× the seed's, τ = 58 ms):
/// at the fixed 2 ms the page's map read 11 % too high a mean λ_T and 14 pixels flipped where
/// DOP853's did not (or the other way); at the step that follows the energy both the page's
/// and `twolinks map`'s agree with DOP853 as the seed's map does at its own steps.
#[test]
fn a_strong_gravity_maps_lyapunov_exponents_and_flips_agree_with_dop853_at_two_seconds() {
    let model = model_under(50.0);
    let down = down_rad(model.params().gravity());
    let grid = MapGrid::new(32, MapWindow::FULL, down, 16..=2048).expect("grid");
    let starts = grid.starts();
    let reference: Vec<(Option<f64>, f64)> = starts
        .iter()
        .map(|start| {
            let lambda = finite_time_lyapunov(
                &model,
                start,
                DURATION_SECS,
                TangentMethod::Dop853(REFERENCE),
            )
            .expect("DOP853 integrates");
            (dop853_flip_secs(&model, start, down), lambda)
        })
        .collect();

    let page = agreement(
        &page_map(&model, grid, map_step_secs(&model, MAP_DT_SECS)),
        &reference,
    );
    eprintln!("the page's map at its step: {page:?}");
    assert!(page.mean_relative.abs() < 0.03, "{page:?}");
    assert_eq!(page.flips_of_another_kind, 0, "{page:?}");
    assert!(page.flips_off_by_1_ms < 0.01, "{page:?}");

    let steps = offline_map_steps(&model, DURATION_SECS);
    let lyapunov = lyapunov_states(&model, &starts, steps, DURATION_SECS, Ensemble::step_widest);
    let flips = flip_states(&model, &starts, steps, DURATION_SECS, Ensemble::step_widest);
    let cli: Vec<(Option<f64>, f64)> = lyapunov
        .iter()
        .zip(&flips)
        .map(|((_, lambda), flip)| {
            let flip = match flip {
                FlipState::At(t) => Some(*t),
                _ => None,
            };
            (flip, lambda.expect("every start is stepped"))
        })
        .collect();
    let cli = agreement(&cli, &reference);
    eprintln!("twolinks map at its step: {cli:?}");
    assert!(cli.mean_relative.abs() < 0.03, "{cli:?}");
    assert_eq!(cli.flips_of_another_kind, 0, "{cli:?}");
    assert!(cli.flips_off_by_1_ms < 0.01, "{cli:?}");
    // Per pixel, chaos parts any two integrations by 2 s (DOP853 at 1e-12 parts from 1e-10 on
    // a few pixels); at 1 ms half the pixels were more than 5 % off.
    assert!(cli.within_5_percent > 0.7, "{cli:?}");

    // The page's fixed step, for contrast: the check tells it apart.
    let fixed = agreement(&page_map(&model, grid, MAP_DT_SECS), &reference);
    eprintln!("the page's map at a fixed 2 ms: {fixed:?}");
    assert!(
        fixed.mean_relative > 0.05 && fixed.flips_of_another_kind > 0,
        "{fixed:?}"
    );
}
