//! `sin_cos`: the inlined fdlibm kernels against libm (`cargo bench -p twolinks-core --bench trig`).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn sin_cos(c: &mut Criterion) {
    c.bench_function("trig_sin_cos_one", |b| {
        b.iter(|| twolinks_core::trig::sin_cos(black_box(0.7679)))
    });
    c.bench_function("trig_sin_cos_pair", |b| {
        b.iter(|| twolinks_core::trig::sin_cos_lanes(black_box([0.7679, 2.1])));
    });
    c.bench_function("libm_sin_cos_one", |b| {
        b.iter(|| black_box(0.7679_f64).sin_cos())
    });
}

criterion_group!(benches, sin_cos);
criterion_main!(benches);
