//! scratch
use std::time::Instant;
use twolinks_core::integrate::*;
use twolinks_core::*;
fn main() {
    latency();
    let model = Model::new(Params::SEED).unwrap();
    for samples in [2usize, 101] {
        for tol in [1e-7, 1e-10] {
            let s = MethodSettings::Dop853(Tolerances { rtol: tol, atol: tol });
            let mut stats = None;
            let start = Instant::now();
            for _ in 0..1000 {
                stats = Some(sample_trajectory(&model, &SEED_INITIAL_STATE, 1.75, samples, s, |_, _| {}).unwrap());
            }
            println!("samples {samples} tol {tol}: {:?} {:?}/run", stats, start.elapsed() / 1000);
        }
    }
}
#[allow(dead_code)]
pub fn latency() {
    let model = Model::new(Params::SEED).unwrap();
    let mut x = SEED_INITIAL_STATE;
    let n = 10_000_000;
    let start = Instant::now();
    for _ in 0..n {
        let d = model.derivative(&x);
        x = [x[0] + 1e-9 * d[2], x[1] + 1e-9 * d[3], d[2] * 1e-30 + x[2], x[3]];
    }
    println!("rhs latency {:?} {:?}", start.elapsed() / n, x);
    let start = Instant::now();
    let mut y = 0.3f64;
    for _ in 0..n {
        let (s, c) = twolinks_core::trig::sin_cos(y);
        y = 0.3 + (s + c) * 1e-20;
    }
    println!("sincos latency {:?} {y}", start.elapsed() / n);
}
