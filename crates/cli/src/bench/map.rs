//! The map section of `twolinks bench`: the work of `twolinks map --size 512 --duration 10` on
//! a sample of its rows, by the map's own code, once with the baseline lanes and once with the
//! widest this CPU has, on one thread. A map's time is the sum of its rows', so the ratio of
//! the samples is the map's. Then the tangent's cost ([`tangent_cost`]): a Lyapunov map's
//! pixel-step against a flip map's, on the same rows and the same lanes.

use crate::CliError;
use crate::map::compute::{self, flip_states, step_count};
use crate::map::run::{MapRunSpec, Quantity};
use std::time::{Duration, Instant};
use twolinks_colour::FlipState;
use twolinks_core::ensemble::{Ensemble, NativeLanes, WidestLanes, widest_lanes};
use twolinks_core::{Params, Real, State};

/// The map measured: `twolinks map --size 512 --duration 10`.
const SIZE: usize = 512;
const DURATION_SECS: f64 = 10.0;

/// Times the map's rows every `row_stride`th by each stepping, `repeats` times in turn (the
/// machine is shared), and prints the medians and how far the two maps differ.
pub fn run(row_stride: usize, repeats: usize) -> Result<(), CliError> {
    let map = MapRunSpec {
        quantity: Quantity::Flip,
        size: SIZE,
        duration_secs: DURATION_SECS,
        params: Params::SEED,
    };
    let model = map.model().map_err(|e| CliError::new("bench", e))?;
    let grid = compute::grid(&map)?;
    let steps = step_count(&model, DURATION_SECS);
    let rows: Vec<Vec<State>> = (0..SIZE)
        .step_by(row_stride)
        .map(|j| (0..SIZE).map(|i| grid.start(i, j)).collect())
        .collect();
    println!(
        "map: {} of the {SIZE} rows of twolinks map --size {SIZE} --duration {DURATION_SECS} (one in {row_stride}), each an ensemble stepped as the map steps it, 1 thread:",
        rows.len()
    );
    let compute = |step: fn(&mut Ensemble)| -> (Duration, Vec<FlipState>) {
        let start = Instant::now();
        let flips = rows
            .iter()
            .flat_map(|starts| flip_states(&model, starts, steps, DURATION_SECS, step))
            .collect();
        (start.elapsed(), flips)
    };
    let (mut baseline_times, mut widest_times) = (Vec::new(), Vec::new());
    let (mut baseline, mut widest) = (Vec::new(), Vec::new());
    for _ in 0..repeats.max(1) {
        let (time, flips) = compute(Ensemble::step);
        baseline_times.push(time);
        baseline = flips;
        let (time, flips) = compute(Ensemble::step_widest);
        widest_times.push(time);
        widest = flips;
    }
    let median = |times: &mut Vec<Duration>| {
        times.sort();
        times[times.len() / 2].as_secs_f64()
    };
    let (baseline_secs, widest_secs) = (median(&mut baseline_times), median(&mut widest_times));
    let (flipped, worst_gap_secs, disagreeing) = compare(&baseline, &widest);
    println!(
        "  {:42} {baseline_secs:7.3} s",
        format!(
            "Ensemble::step, {} lanes (the baseline)",
            NativeLanes::LANES
        )
    );
    println!(
        "  {:42} {widest_secs:7.3} s   {:5.2}x the baseline",
        format!(
            "Ensemble::step_widest, {} lanes, {}",
            widest_lanes(),
            WidestLanes::detected().name()
        ),
        baseline_secs / widest_secs
    );
    println!(
        "  the same map: {flipped} of {} pixels flip in both, flip times within {worst_gap_secs:.1e} s, {disagreeing} pixels differ in kind",
        baseline.len()
    );
    Ok(())
}

/// Pixels flipped in both, the largest gap of their flip times, s, and the pixels whose kind
/// (flipped, not yet, never) differs.
fn compare(a: &[FlipState], b: &[FlipState]) -> (usize, f64, usize) {
    let (mut flipped, mut worst, mut disagreeing) = (0, 0.0_f64, 0);
    for pair in a.iter().zip(b) {
        match pair {
            (FlipState::At(x), FlipState::At(y)) => {
                flipped += 1;
                worst = worst.max((x - y).abs());
            }
            (FlipState::NotYet, FlipState::NotYet) | (FlipState::Never, FlipState::Never) => {}
            _ => disagreeing += 1,
        }
    }
    (flipped, worst, disagreeing)
}

/// The most a Lyapunov map's pixel-step may cost, in flip-map pixel-steps on the same lanes.
const TANGENT_COST_TARGET: f64 = 2.5;

/// Times `steps` steps of the map's rows every `row_stride`th, every pixel live (nothing
/// retired, so both count the same pixel-steps), once as a flip map steps them and once with
/// the Lyapunov map's tangents, both by [`Ensemble::step_widest`], `repeats` times in turn;
/// prints each one's time per pixel-step and their ratio.
pub fn tangent_cost(row_stride: usize, steps: u64, repeats: usize) -> Result<(), CliError> {
    let map = MapRunSpec {
        quantity: Quantity::Lyapunov,
        size: SIZE,
        duration_secs: DURATION_SECS,
        params: Params::SEED,
    };
    let model = map.model().map_err(|e| CliError::new("bench", e))?;
    let grid = compute::grid(&map)?;
    let rows: Vec<Vec<State>> = (0..SIZE)
        .step_by(row_stride)
        .map(|j| (0..SIZE).map(|i| grid.start(i, j)).collect())
        .collect();
    #[allow(clippy::cast_precision_loss)] // far below 2^52 pixel-steps
    let pixel_steps = (rows.len() * SIZE) as f64 * steps as f64;
    let time = |with_tangents: bool| -> Result<Duration, CliError> {
        let start = Instant::now();
        for starts in &rows {
            let made = if with_tangents {
                Ensemble::with_tangents(model, starts, twolinks_core::ensemble::OFFLINE_MAP_DT_SECS)
            } else {
                Ensemble::new(model, starts, twolinks_core::ensemble::OFFLINE_MAP_DT_SECS)
            };
            let mut ensemble = made.map_err(|e| CliError::new("bench", e))?;
            for _ in 0..steps {
                ensemble.step_widest();
            }
            std::hint::black_box(&ensemble);
        }
        Ok(start.elapsed())
    };
    let (mut flip_times, mut tangent_times) = (Vec::new(), Vec::new());
    for _ in 0..repeats.max(1) {
        flip_times.push(time(false)?);
        tangent_times.push(time(true)?);
    }
    let median_ns = |times: &mut Vec<Duration>| {
        times.sort();
        times[times.len() / 2].as_secs_f64() * 1e9 / pixel_steps
    };
    let (flip_ns, tangent_ns) = (median_ns(&mut flip_times), median_ns(&mut tangent_times));
    println!(
        "map tangent: {} rows of --size {SIZE} for {steps} steps, every pixel live, Ensemble::step_widest, 1 thread:",
        rows.len()
    );
    println!("  {:42} {flip_ns:7.2} ns per pixel-step", "flip map");
    let ratio = tangent_ns / flip_ns;
    let verdict = if ratio <= TANGENT_COST_TARGET {
        "✔"
    } else {
        "✘"
    };
    println!(
        "  {:42} {tangent_ns:7.2} ns per pixel-step   {ratio:5.2}x the flip map (target ≤ {TANGENT_COST_TARGET}x {verdict})",
        "lyapunov map (state and tangent)",
    );
    Ok(())
}

/// CPU time this process has used so far, user + system, s: `/proc/self/stat`'s utime and
/// stime, in the kernel's fixed 100 ticks a second. `None` where there is no procfs.
fn process_cpu_secs() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command's name, which is in parentheses and may hold spaces.
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks = |k: usize| fields.get(k)?.parse::<u64>().ok();
    #[allow(clippy::cast_precision_loss)] // ticks of a process's life, far below 2^52
    let secs = (ticks(11)? + ticks(12)?) as f64 / 100.0;
    Some(secs)
}

/// The whole `twolinks map --size SIZE --duration T` as the command runs it (every core, the
/// PNG with its legend written to a file in the temporary folder), `repeats` times: prints the
/// median wall time, the map's pixel-steps (size² × T/dt, the retired and skipped ones
/// counted as the map's) per second of it, and the CPU time per pixel-step with the cores
/// kept busy, (user + system) / wall.
pub fn whole(size: usize, duration_secs: f64, repeats: usize) -> Result<(), CliError> {
    use clap::{Args, FromArgMatches};
    let out = std::env::temp_dir().join(format!("twolinks-bench-map-{}.png", std::process::id()));
    let argv = [
        "map".to_owned(),
        format!("--size={size}"),
        format!("--duration={duration_secs}"),
        format!("--out={}", out.display()),
    ];
    let matches = crate::map::MapArgs::augment_args(clap::Command::new("map"))
        .try_get_matches_from(argv)
        .map_err(|e| CliError::new("bench", e))?;
    let args =
        crate::map::MapArgs::from_arg_matches(&matches).map_err(|e| CliError::new("bench", e))?;
    let mut runs: Vec<(f64, Option<f64>)> = Vec::new();
    let mut summary = String::new();
    for _ in 0..repeats.max(1) {
        let cpu_before = process_cpu_secs();
        let start = Instant::now();
        summary = args.run()?;
        let wall_secs = start.elapsed().as_secs_f64();
        let cpu_secs = cpu_before.zip(process_cpu_secs()).map(|(a, b)| b - a);
        runs.push((wall_secs, cpu_secs));
    }
    let _ = std::fs::remove_file(&out);
    runs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (wall_secs, cpu_secs) = runs[runs.len() / 2];
    let seed = twolinks_core::Model::new(Params::SEED).map_err(|e| CliError::new("bench", e))?;
    #[allow(clippy::cast_precision_loss)] // far below 2^52 pixel-steps
    let pixel_steps = (size * size) as f64 * step_count(&seed, duration_secs) as f64;
    println!(
        "map, whole: twolinks map --size {size} --duration {duration_secs} (PNG), {} threads, median of {}: {summary}",
        rayon::current_num_threads(),
        runs.len()
    );
    let cpu = cpu_secs.map_or_else(
        || "CPU time unknown here (no /proc)".to_owned(),
        |cpu| {
            format!(
                "{cpu:.3} s CPU, {:.2} ns CPU per pixel-step, {:.2} of the cores busy",
                cpu * 1e9 / pixel_steps,
                cpu / wall_secs
            )
        },
    );
    println!(
        "  {wall_secs:7.3} s wall   {:6.1} M pixel-steps/s   {cpu}",
        pixel_steps / wall_secs / 1e6
    );
    Ok(())
}
