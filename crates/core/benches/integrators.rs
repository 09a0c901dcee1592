//! Criterion benches of the core: `cargo bench -p twolinks-core` (or `scripts/bench.sh`).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use twolinks_core::integrate::{
    MethodSettings, Tolerances, gauss_legendre_step, rk4_step, rk4_step_batch, sample_trajectory,
};
use twolinks_core::realtime::{RealtimeConfig, RealtimeStepper};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, SEED_INITIAL_STATE};

fn steps(c: &mut Criterion) {
    let model = Model::new(Params::SEED).expect("seed params are valid");
    let x0 = SEED_INITIAL_STATE;
    c.bench_function("rhs", |b| b.iter(|| model.derivative(black_box(&x0))));
    c.bench_function("rk4_step_1ms", |b| {
        let mut x = x0;
        b.iter(|| rk4_step(&model, black_box(&mut x), 1e-3));
    });
    c.bench_function("gl4_step_1ms", |b| {
        let mut x = x0;
        b.iter(|| gauss_legendre_step(&model, black_box(&mut x), 1e-3));
    });
    c.bench_function("rk4_step_batch_1024", |b| {
        let mut states = vec![x0; 1024];
        b.iter(|| rk4_step_batch(&model, black_box(&mut states), 1e-3));
    });
}

fn seed_scenario(c: &mut Criterion) {
    let model = Model::new(Params::SEED).expect("seed params are valid");
    let mut group = c.benchmark_group("seed_scenario_101_samples");
    for (name, settings) in [
        (
            "dop853_1e-10",
            MethodSettings::Dop853(Tolerances {
                rtol: 1e-10,
                atol: 1e-10,
            }),
        ),
        (
            "dop853_1e-7",
            MethodSettings::Dop853(Tolerances {
                rtol: 1e-7,
                atol: 1e-7,
            }),
        ),
        (
            "dopri5_1e-7",
            MethodSettings::Dopri5(Tolerances {
                rtol: 1e-7,
                atol: 1e-7,
            }),
        ),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut last = [0.0; 4];
                sample_trajectory(
                    &model,
                    &SEED_INITIAL_STATE,
                    SEED_DURATION_SECS,
                    101,
                    settings,
                    |_, x| last = *x,
                )
                .expect("integrates");
                last
            });
        });
    }
    group.finish();
}

fn realtime_frame(c: &mut Criterion) {
    let mut stepper =
        RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, RealtimeConfig::default())
            .expect("seed params are valid");
    c.bench_function("realtime_advance_60hz_frame", |b| {
        b.iter(|| stepper.advance(black_box(1.0 / 60.0)).expect("finite dt"));
    });
}

criterion_group!(benches, steps, seed_scenario, realtime_frame);
criterion_main!(benches);
