use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
fn b(c: &mut Criterion) {
    c.bench_function("fast_sin_cos", |b| b.iter(|| twolinks_core::trig::sin_cos(black_box(0.7679))));
    c.bench_function("libm_sin_cos", |b| b.iter(|| black_box(0.7679f64).sin_cos()));
    c.bench_function("fast_pair", |b| b.iter(|| twolinks_core::trig::sin_cos_lanes(black_box([0.7679, 2.1]))));
    c.bench_function("div", |b| b.iter(|| 1.0 / black_box(0.7679f64)));
}
criterion_group!(g, b);
criterion_main!(g);
