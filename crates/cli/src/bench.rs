//! `twolinks bench`: the core's figures on this machine, for a person to read. Criterion
//! (`cargo bench -p twolinks-core`) gives the statistically careful versions of the first
//! lines; this command adds the accuracy and energy-drift figures that need long runs, and the
//! ensemble's pendulum-steps per second by path (scalar, lanes, GPU kernel).

mod ensemble;
mod map;

use crate::CliError;
use crate::args::positive;
use clap::Args;
use std::hint::black_box;
use std::time::{Duration, Instant};
use twolinks_core::integrate::{
    FixedMethod, MethodSettings, Tolerances, gauss_legendre_step, rk4_step, sample_trajectory,
};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, SEED_INITIAL_STATE, State};

/// Median wall time of `repeats` runs of `work`.
fn median_time(repeats: usize, mut work: impl FnMut()) -> Duration {
    let mut times: Vec<Duration> = (0..repeats)
        .map(|_| {
            let start = Instant::now();
            work();
            start.elapsed()
        })
        .collect();
    times.sort();
    times[times.len() / 2]
}

fn seed_samples(model: &Model, settings: MethodSettings) -> Vec<State> {
    let mut states = Vec::with_capacity(101);
    // The seed scenario always integrates: its parameters and state are valid.
    let _ = sample_trajectory(
        model,
        &SEED_INITIAL_STATE,
        SEED_DURATION_SECS,
        101,
        settings,
        |_, x| states.push(*x),
    );
    states
}

fn max_angle_error(states: &[State], reference: &[State]) -> f64 {
    states
        .iter()
        .zip(reference)
        .map(|(x, r)| (x[0] - r[0]).abs().max((x[1] - r[1]).abs()))
        .fold(0.0, f64::max)
}

/// Relative energy change after `duration_secs` from the seed state under constant gravity,
/// its largest excursion on the way (checked every 1000 steps), and the CPU time per simulated second.
fn energy_drift(
    model: &Model,
    method: FixedMethod,
    substep_secs: f64,
    duration_secs: f64,
) -> (f64, f64, f64) {
    let mut x = SEED_INITIAL_STATE;
    let energy_0 = model.energy(&x);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (duration_secs / substep_secs).round() as u64;
    let mut largest = 0.0_f64;
    let start = Instant::now();
    for step in 0..steps {
        if step % 1000 == 0 {
            largest = largest.max((model.energy(&x) - energy_0).abs());
        }
        method.step(model, &mut x, substep_secs);
    }
    let cpu_secs = start.elapsed().as_secs_f64();
    let drift = (model.energy(&x) - energy_0).abs();
    (
        drift / energy_0.abs(),
        largest.max(drift) / energy_0.abs(),
        cpu_secs / duration_secs,
    )
}

fn adaptive_drift(model: &Model, settings: MethodSettings, duration_secs: f64) -> (f64, f64) {
    let energy_0 = model.energy(&SEED_INITIAL_STATE);
    let mut last = SEED_INITIAL_STATE;
    let start = Instant::now();
    let _ = sample_trajectory(
        model,
        &SEED_INITIAL_STATE,
        duration_secs,
        2,
        settings,
        |_, x| last = *x,
    );
    let cpu_secs = start.elapsed().as_secs_f64();
    (
        (model.energy(&last) - energy_0).abs() / energy_0.abs(),
        cpu_secs / duration_secs,
    )
}

/// The seed pipeline's own figures, measured by `scripts/bench.sh` in the same run.
struct SeedPipeline {
    secs: f64,
    angle_error_rad: f64,
}

/// `twolinks bench`'s flags as given; repeating one keeps its last value.
#[derive(Args)]
#[command(args_override_self = true)]
pub struct BenchArgs {
    /// Short runs: 20,000 steps instead of 1,000,000, 60 s of drift instead of an hour,
    /// 4,096 pendulums in runs of 0.3 s instead of 16,384 in runs of 1 s, 8 of the map's
    /// rows once instead of 64 five times, the tangent's cost on 4 rows for 0.5 s once
    /// instead of 16 for 10 s three times, and the whole map at 64² over 2 s once instead of
    /// 512² over 10 s three times
    #[arg(long)]
    quick: bool,
    /// The seed pipeline's time for the seed scenario, s (with --seed-pipeline-error)
    ///
    /// Measured by scripts/bench.sh; adds a comparison to each method's line.
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = positive)]
    seed_pipeline_secs: Option<f64>,
    /// The seed pipeline's angle error, rad (with --seed-pipeline-secs)
    ///
    /// Against scipy's DOP853 at rtol = atol = 1e-13, as scripts/bench.sh measures it.
    #[arg(long, value_name = "E", allow_hyphen_values = true, value_parser = positive)]
    seed_pipeline_error: Option<f64>,
}

impl BenchArgs {
    fn seed_pipeline(&self) -> Result<Option<SeedPipeline>, CliError> {
        match (self.seed_pipeline_secs, self.seed_pipeline_error) {
            (Some(secs), Some(angle_error_rad)) => Ok(Some(SeedPipeline {
                secs,
                angle_error_rad,
            })),
            (None, None) => Ok(None),
            _ => Err(CliError::new(
                "--seed-pipeline-secs",
                "give both --seed-pipeline-secs and --seed-pipeline-error",
            )),
        }
    }
}

/// Checks the flags, then measures and prints as it goes.
pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    let quick = args.quick;
    let seed_pipeline = args.seed_pipeline()?;
    let model = Model::new(Params::SEED).map_err(|error| CliError::new("bench", error))?;
    // --quick is a look in a few seconds (the CLI's tests run it): shorter runs, rougher figures.
    let (step_count, repeats, drift_secs) = if quick {
        (20_000, 3, 20.0)
    } else {
        (1_000_000, 9, 3600.0)
    };
    // The ensemble: pixels along the map's side, the least time of a timed run, and runs.
    let (ensemble_side, ensemble_min_secs, ensemble_repeats) =
        if quick { (64, 0.1, 3) } else { (128, 1.0, 5) };

    println!(
        "twolinks bench: the seed's model on this machine{}",
        if quick { " (--quick: short runs)" } else { "" }
    );
    let per_step_ns = |work: &mut dyn FnMut()| {
        median_time(repeats, work).as_secs_f64() * 1e9 / f64::from(step_count)
    };
    let mut x = SEED_INITIAL_STATE;
    let rhs_ns = per_step_ns(&mut || {
        for _ in 0..step_count {
            black_box(model.derivative(black_box(&x)));
        }
    });
    let rk4_ns = per_step_ns(&mut || {
        for _ in 0..step_count {
            rk4_step(&model, black_box(&mut x), 1e-3);
        }
    });
    let mut x = SEED_INITIAL_STATE;
    let gl4_ns = per_step_ns(&mut || {
        for _ in 0..step_count {
            gauss_legendre_step(&model, black_box(&mut x), 1e-3);
        }
    });
    println!("right-hand side            {rhs_ns:8.1} ns per evaluation");
    println!("rk4 step (h = 1 ms)        {rk4_ns:8.1} ns per step");
    println!("gl4 step (h = 1 ms)        {gl4_ns:8.1} ns per step");

    let reference = seed_samples(
        &model,
        MethodSettings::Dop853(Tolerances {
            rtol: 1e-13,
            atol: 1e-13,
        }),
    );
    println!(
        "seed scenario, 1.75 s, 101 samples (angle error against dop853 at rtol = atol = 1e-13):"
    );
    for (name, settings) in [
        (
            "dop853 rtol=atol=1e-10",
            MethodSettings::Dop853(Tolerances {
                rtol: 1e-10,
                atol: 1e-10,
            }),
        ),
        (
            "dop853 rtol=atol=1e-7",
            MethodSettings::Dop853(Tolerances {
                rtol: 1e-7,
                atol: 1e-7,
            }),
        ),
        (
            "dopri5 rtol=atol=1e-7",
            MethodSettings::Dopri5(Tolerances {
                rtol: 1e-7,
                atol: 1e-7,
            }),
        ),
        (
            "rk4 dt=1e-4",
            MethodSettings::Fixed {
                method: FixedMethod::Rk4,
                dt_secs: 1e-4,
            },
        ),
    ] {
        let micros = median_time(repeats * 5, || {
            black_box(seed_samples(&model, settings));
        })
        .as_secs_f64()
            * 1e6;
        let error = max_angle_error(&seed_samples(&model, settings), &reference);
        let comparison = seed_pipeline.as_ref().map_or(String::new(), |seed| {
            let verdict = if error < seed.angle_error_rad {
                "more accurate"
            } else {
                "LESS accurate"
            };
            format!(
                "   {:6.0}x the seed pipeline's speed, {verdict}",
                seed.secs * 1e6 / micros
            )
        });
        println!("  {name:26} {micros:8.1} µs   angle error {error:.1e} rad{comparison}");
    }
    if let Some(seed) = &seed_pipeline {
        println!(
            "  seed pipeline (sympy lambdify + solve_ivp RK45 rtol=1e-9) {:8.1} µs   angle error {:.1e} rad (against scipy DOP853 at 1e-13)",
            seed.secs * 1e6,
            seed.angle_error_rad
        );
    }

    println!("relative energy drift after {drift_secs} s simulated, seed state, constant gravity:");
    for method in [FixedMethod::Gl4, FixedMethod::Rk4] {
        for substep_secs in [2e-3, 1e-3, 5e-4, 2.5e-4] {
            let (drift, largest, cpu_per_sim) =
                energy_drift(&model, method, substep_secs, drift_secs);
            println!(
                "  {:3} sub-step {:6.3} ms   drift {drift:.1e}   largest {largest:.1e}   {:7.3} ms CPU per simulated s",
                method.name(),
                substep_secs * 1e3,
                cpu_per_sim * 1e3
            );
        }
    }
    for (name, settings) in [
        (
            "dop853 rtol=atol=1e-10",
            MethodSettings::Dop853(Tolerances {
                rtol: 1e-10,
                atol: 1e-10,
            }),
        ),
        (
            "dopri5 rtol=atol=1e-10",
            MethodSettings::Dopri5(Tolerances {
                rtol: 1e-10,
                atol: 1e-10,
            }),
        ),
    ] {
        let (drift, cpu_per_sim) = adaptive_drift(&model, settings, drift_secs);
        println!(
            "  {name:26}   drift {drift:.1e}   {:7.3} ms CPU per simulated s",
            cpu_per_sim * 1e3
        );
    }
    ensemble::run(&model, ensemble_side, ensemble_min_secs, ensemble_repeats)?;
    let (map_row_stride, map_repeats) = if quick { (64, 1) } else { (8, 5) };
    map::run(map_row_stride, map_repeats)?;
    let (tangent_row_stride, tangent_steps, tangent_repeats) = if quick {
        (128, 500, 1)
    } else {
        (32, 10_000, 3)
    };
    map::tangent_cost(tangent_row_stride, tangent_steps, tangent_repeats)?;
    let (whole_size, whole_duration_secs, whole_repeats) =
        if quick { (64, 2.0, 1) } else { (512, 10.0, 3) };
    map::whole(whole_size, whole_duration_secs, whole_repeats)
}
