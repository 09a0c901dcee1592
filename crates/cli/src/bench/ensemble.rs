//! The ensemble section of `twolinks bench`: pendulum-steps per second of one piece of work,
//! RK4 at h = 1 ms from the map's grid of starts at rest, by the scalar step, by the core's
//! ensemble in each lane type, and by the GPU kernel. Each path is first checked against the
//! scalar one after a few steps, so the race is the same work.

use crate::CliError;
use std::hint::black_box;
use std::time::Instant;
use twolinks_core::ensemble::{Ensemble, WidestLanes};
use twolinks_core::ensemble::{MapGrid, MapWindow, down_rad};
use twolinks_core::integrate::rk4_step;
use twolinks_core::lanes::F64x2;
use twolinks_core::{Model, State};
use twolinks_render::offscreen::Offscreen;
use twolinks_render::pendulums::{GpuPendulums, ModelConstants};

/// The map's step, s.
const DT_SECS: f64 = 1e-3;
/// Steps taken before timing, to compare every path with the scalar one.
const CHECK_STEPS: u32 = 10;
/// The lanes compute what the scalar step does, to round-off.
const LANES_TOLERANCE: f64 = 1e-12;
/// The kernel is f32: after 10 steps from rest it is a few 1e-6 from f64 (rad, rad/s), f32's
/// own rounding; a wrong kernel is far beyond this.
const GPU_TOLERANCE: f64 = 1e-4;

/// The map's starts for `side × side` pixels under `model`'s gravity: φa₀ from down along the
/// columns, φb₀ along the rows.
fn map_starts(model: &Model, side: usize) -> Vec<State> {
    let down = down_rad(model.params().gravity());
    MapGrid::new(side, MapWindow::FULL, down, 1..=side.max(1))
        .map(|grid| grid.starts())
        .unwrap_or_default()
}

/// Runs `run(steps)` with steps growing until one run lasts `min_secs`, then `repeats − 1`
/// more runs of as many steps; the median run's steps per second (the machine is shared).
/// The calibrating runs also warm the caches and the GPU.
fn steps_per_sec<E>(
    min_secs: f64,
    repeats: usize,
    mut run: impl FnMut(u32) -> Result<(), E>,
) -> Result<f64, E> {
    let mut timed = |steps: u32| -> Result<f64, E> {
        let start = Instant::now();
        run(steps)?;
        Ok(start.elapsed().as_secs_f64())
    };
    let mut steps = 4_u32;
    let mut rates = loop {
        let secs = timed(steps)?;
        if secs >= min_secs {
            break vec![f64::from(steps) / secs];
        }
        // A quarter over the estimate, so the next run is most likely long enough.
        let grow = (1.25 * min_secs / secs.max(1e-9)).ceil().clamp(2.0, 1000.0);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // within 2..=1000
        let grow = grow as u32;
        steps = steps.saturating_mul(grow);
    };
    for _ in 1..repeats {
        rates.push(f64::from(steps) / timed(steps)?);
    }
    rates.sort_by(f64::total_cmp);
    Ok(rates[rates.len() / 2])
}

/// Largest gap between two lists of states, over every component; infinite where a value is
/// not a number (which `f64::max` would skip).
fn largest_gap(a: impl Iterator<Item = State>, b: &[State]) -> f64 {
    a.zip(b)
        .flat_map(|(x, y)| (0..4).map(move |k| (x[k] - y[k]).abs()))
        .map(|gap| if gap.is_nan() { f64::INFINITY } else { gap })
        .fold(0.0, f64::max)
}

fn figure_line(name: &str, pendulum_steps_per_sec: f64, scalar: f64, note: &str) {
    println!(
        "  {name:32} {:8.2} M pendulum-steps/s   {:5.2}x the scalar path   {note}",
        pendulum_steps_per_sec * 1e-6,
        pendulum_steps_per_sec / scalar
    );
}

/// One way of stepping the core ensemble, and what the bench's line calls it.
struct EnsembleStep<'a> {
    name: &'static str,
    step: fn(&mut Ensemble),
    how: &'a str,
}

/// The core ensemble stepped by `stepper`, checked against `reference` after [`CHECK_STEPS`],
/// then timed, and its line printed.
fn ensemble_figure(
    stepper: &EnsembleStep,
    model: &Model,
    starts: &[State],
    reference: &[State],
    (min_secs, repeats): (f64, usize),
    scalar_per_sec: f64,
) -> Result<(), CliError> {
    let EnsembleStep { name, step, how } = *stepper;
    let mut ensemble =
        Ensemble::new(*model, starts, DT_SECS).map_err(|error| CliError::new("bench", error))?;
    for _ in 0..CHECK_STEPS {
        step(&mut ensemble);
    }
    let gap = largest_gap(
        (0..ensemble.len()).filter_map(|i| ensemble.state(i)),
        reference,
    );
    if gap > LANES_TOLERANCE {
        return Err(CliError::new(
            "bench",
            format!("{name} is {gap:.1e} from the scalar path after {CHECK_STEPS} steps"),
        ));
    }
    let per_sec = steps_per_sec(min_secs, repeats, |steps| {
        for _ in 0..steps {
            step(&mut ensemble);
        }
        Ok::<(), CliError>(())
    })?;
    black_box(ensemble.theta_a());
    #[allow(clippy::cast_precision_loss)] // a few thousand pendulums
    let per_sec = per_sec * starts.len() as f64;
    figure_line(
        name,
        per_sec,
        scalar_per_sec,
        &format!("gap {gap:.1e}, {how}"),
    );
    Ok(())
}

/// The GPU kernel on an offscreen device: its pendulum-steps per second, its largest gap after
/// [`CHECK_STEPS`] and which adapter ran it; `Err` says why it was skipped.
fn gpu_figure(
    model: &Model,
    starts: &[State],
    reference: &[State],
    (min_secs, repeats): (f64, usize),
) -> Result<(f64, f64, String), String> {
    let offscreen =
        pollster::block_on(Offscreen::new()).map_err(|e| format!("no adapter ({e})"))?;
    let backend = twolinks_render::backend_name(offscreen.backend());
    let adapter = offscreen.adapter_info().map_or_else(
        || backend.to_owned(),
        |info| {
            format!(
                "{backend}, {}, device type {:?}",
                info.name, info.device_type
            )
        },
    );
    if !offscreen.supports_compute() {
        return Err(format!("the {adapter} adapter offers no compute"));
    }
    #[allow(clippy::cast_possible_truncation)] // the kernel is f32
    let starts_f32: Vec<State<f32>> = starts.iter().map(|x| x.map(|v| v as f32)).collect();
    let mut gpu = GpuPendulums::new(
        offscreen.device(),
        offscreen.queue(),
        &ModelConstants::of(model),
        &starts_f32,
    )
    .map_err(|e| format!("{adapter}: {e}"))?;
    gpu.step(CHECK_STEPS, DT_SECS)
        .map_err(|e| format!("{adapter}: {e}"))?;
    let read = gpu
        .read_back()
        .wait()
        .map_err(|e| format!("{adapter}: {e}"))?;
    let gap = largest_gap(read.iter().map(|p| p.state.map(f64::from)), reference);
    if gap > GPU_TOLERANCE {
        return Err(format!(
            "{adapter}: the kernel is {gap:.1e} from the scalar path after {CHECK_STEPS} steps"
        ));
    }
    // The read-back waits for the GPU, so each timed run ends with its steps done.
    let per_sec = steps_per_sec(min_secs, repeats, |steps| {
        gpu.step(steps, DT_SECS)?;
        gpu.read_back().wait().map(|_| ())
    })
    .map_err(|e| format!("{adapter}: {e}"))?;
    #[allow(clippy::cast_precision_loss)] // a few thousand pendulums
    Ok((per_sec * starts.len() as f64, gap, adapter))
}

/// One scalar step of every pendulum, one pendulum at a time.
fn scalar_step_all(model: &Model, states: &mut [State]) {
    for x in states {
        rk4_step::<f64>(model, x, DT_SECS);
    }
}

/// Measures and prints the section: `side × side` pendulums, each figure the median of
/// `repeats` runs of at least `min_secs`.
pub fn run(model: &Model, side: usize, min_secs: f64, repeats: usize) -> Result<(), CliError> {
    let timing = (min_secs, repeats);
    let starts = map_starts(model, side);
    println!(
        "ensemble: {} starts at rest over [-π, π]² ({side}x{side}, as twolinks map builds them), rk4 h = 1 ms, each path checked against the scalar one after {CHECK_STEPS} steps:",
        starts.len()
    );
    let mut scalar = starts.clone();
    let step_all = |states: &mut [State]| scalar_step_all(model, states);
    for _ in 0..CHECK_STEPS {
        step_all(&mut scalar);
    }
    let reference = scalar.clone();
    let scalar_per_sec = steps_per_sec(min_secs, repeats, |steps| {
        for _ in 0..steps {
            step_all(black_box(&mut scalar));
        }
        Ok::<(), CliError>(())
    })?;
    #[allow(clippy::cast_precision_loss)] // a few thousand pendulums
    let scalar_per_sec = scalar_per_sec * starts.len() as f64;
    figure_line(
        "scalar rk4_step::<f64>, 1 thread",
        scalar_per_sec,
        scalar_per_sec,
        "(the reference)",
    );
    let (starts, reference) = (starts.as_slice(), reference.as_slice());
    let widest = format!("Ensemble::step_widest, {}", WidestLanes::detected().name());
    let steppers = [
        EnsembleStep {
            name: "ensemble f64 lanes, 1 thread",
            step: Ensemble::step_lanes::<f64>,
            how: "step_lanes",
        },
        EnsembleStep {
            name: "ensemble F64x2 lanes, 1 thread",
            step: Ensemble::step_lanes::<F64x2>,
            how: "step_lanes",
        },
        EnsembleStep {
            name: "ensemble F64x4 lanes, 1 thread",
            step: Ensemble::step,
            how: "Ensemble::step (the baseline)",
        },
        EnsembleStep {
            name: "ensemble widest lanes, 1 thread",
            step: Ensemble::step_widest,
            how: &widest,
        },
    ];
    for stepper in &steppers {
        ensemble_figure(stepper, model, starts, reference, timing, scalar_per_sec)?;
    }
    match gpu_figure(model, starts, reference, timing) {
        Ok((per_sec, gap, adapter)) => {
            figure_line(
                "gpu kernel f32",
                per_sec,
                scalar_per_sec,
                &format!("gap {gap:.1e}, on {adapter}"),
            );
        }
        Err(reason) => println!("  {:32} skipped: {reason}", "gpu kernel f32"),
    }
    Ok(())
}
