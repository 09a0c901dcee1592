//! The GPU's many-pendulum kernel against the core, natively (lavapipe on a machine with no
//! GPU): the same RK4 steps from the same starts as the core's f32 integrator, and the same
//! first flips as the core's flip search.

mod common;

use common::{DT_SECS, grid, offscreen};
use std::time::Instant;
use twolinks_core::ensemble::flip_fraction;
use twolinks_core::integrate::rk4_step;
use twolinks_core::{Model, Params, State};
use twolinks_render::pendulums::{
    GpuPendulum, GpuPendulums, ModelConstants, NO_FLIP, PendulumsError,
};

/// The core's RK4 in f32, each step searched for flips by the core's flip search (in f64, on
/// the f32 states): the reference for `steps` steps taken in dispatches of `per_dispatch`.
fn cpu_run(
    model: &Model,
    start: &GpuPendulum,
    steps: u32,
    per_dispatch: u32,
    time_secs: &mut f64,
) -> GpuPendulum {
    let theta_down = ModelConstants::of(model).theta_down_rad();
    let mut p = *start;
    let mut left = steps;
    let mut t = *time_secs;
    while left > 0 {
        let chunk = left.min(per_dispatch);
        for i in 0..chunk {
            let x0 = p.state;
            rk4_step::<f32>(model, &mut p.state, DT_SECS);
            let t_step = t + f64::from(i) * DT_SECS;
            for link in 0..2 {
                if p.flip_secs[link] >= 0.0 {
                    continue;
                }
                let shift = f64::from(p.phi_offset_rad[link]) - theta_down;
                let theta = [x0[link], p.state[link]].map(f64::from);
                let omega = [x0[link + 2], p.state[link + 2]].map(f64::from);
                if let Some(fraction) = flip_fraction(theta, omega, shift, DT_SECS) {
                    #[allow(clippy::cast_possible_truncation)] // the kernel's f32 times
                    let flip_secs = (t_step + fraction * DT_SECS) as f32;
                    p.flip_secs[link] = flip_secs;
                }
            }
        }
        t += f64::from(chunk) * DT_SECS;
        left -= chunk;
    }
    *time_secs = t;
    p
}

fn max_angle_and_rate_gaps(gpu: &[GpuPendulum], cpu: &[GpuPendulum]) -> (f32, f32) {
    gpu.iter()
        .zip(cpu)
        .fold((0.0, 0.0), |(angle, rate), (g, c)| {
            let d: Vec<f32> = (0..4).map(|i| (g.state[i] - c.state[i]).abs()).collect();
            (angle.max(d[0]).max(d[1]), rate.max(d[2]).max(d[3]))
        })
}

#[test]
fn gpu_steps_match_the_cores_f32_rk4_step_by_step() {
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed is valid");
    let starts = grid(20);
    let mut gpu = GpuPendulums::new(
        offscreen.device(),
        offscreen.queue(),
        &ModelConstants::of(&model),
        &starts,
    )
    .expect("ensemble");
    // Short dispatches, so the split and the per-dispatch step times are exercised too.
    gpu.steps_per_dispatch = 7;
    let theta_down = ModelConstants::of(&model).theta_down_rad();
    let mut cpu: Vec<GpuPendulum> = starts
        .iter()
        .map(|&x| GpuPendulum::start(x, theta_down))
        .collect();
    let mut cpu_time = 0.0;
    // Checkpoints after 1, 10 and 100 steps. The kernel performs the core's operations in its
    // order, so what differs is the GPU's sin/cos (an ulp or two) and any fused multiply-adds
    // its compiler forms: about 1e-7 rad per step, grown by the fast starts' sensitivity. The
    // tolerances are a few times that, and below the gap between the core's f32 and f64 runs
    // (printed): the GPU may be as far from the f32 run as f32 rounding itself is.
    let mut done = 0;
    for (upto, angle_tol_rad, rate_tol_radps) in
        [(1, 1e-6, 1e-5), (10, 2e-6, 5e-5), (100, 2e-5, 5e-4)]
    {
        let steps = upto - done;
        gpu.step(steps, DT_SECS).expect("steps");
        let mut t_after = cpu_time;
        for p in &mut cpu {
            t_after = cpu_time;
            *p = cpu_run(&model, p, steps, gpu.steps_per_dispatch, &mut t_after);
        }
        cpu_time = t_after;
        done = upto;
        let read = gpu.read_back().wait().expect("read back");
        let (angle, rate) = max_angle_and_rate_gaps(&read, &cpu);
        // For scale: how far f32 rounding alone takes the core's RK4 from its f64 run.
        let f64_gap_rad = starts
            .iter()
            .zip(&cpu)
            .map(|(x, c)| {
                let mut y = x.map(f64::from);
                for _ in 0..upto {
                    rk4_step::<f64>(&model, &mut y, DT_SECS);
                }
                (0..2)
                    .map(|i| (y[i] - f64::from(c.state[i])).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        let identical = read
            .iter()
            .zip(&cpu)
            .filter(|(g, c)| g.state == c.state)
            .count();
        eprintln!(
            "after {upto} steps: GPU vs CPU f32 max |Δθ| = {angle:e} rad, max |Δω| = \
             {rate:e} rad/s, {identical}/{} bit-identical; CPU f32 vs f64 max |Δθ| = \
             {f64_gap_rad:e} rad",
            starts.len()
        );
        assert!(
            angle <= angle_tol_rad,
            "after {upto} steps |Δθ| = {angle:e} rad"
        );
        assert!(
            rate <= rate_tol_radps,
            "after {upto} steps |Δω| = {rate:e} rad/s"
        );
    }
    assert!((gpu.time_secs() - 100.0 * DT_SECS).abs() < 1e-12);
    // One picked pendulum reads the same as the whole read.
    let all = gpu.read_back().wait().expect("read back");
    let one = gpu
        .start_read(123..124)
        .expect("in range")
        .wait()
        .expect("read");
    assert_eq!(one, vec![all[123]]);
}

#[test]
#[allow(clippy::cast_possible_truncation)] // the kernel's f32 step
fn gpu_flip_times_match_the_cpus_where_the_flip_is_robust() {
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed is valid");
    let constants = ModelConstants::of(&model);
    let theta_down = constants.theta_down_rad();
    let starts = grid(20);
    let steps = 2000; // 2 s
    let mut gpu = GpuPendulums::new(offscreen.device(), offscreen.queue(), &constants, &starts)
        .expect("ensemble");
    gpu.step(steps, DT_SECS).expect("steps");
    let read = gpu.read_back().wait().expect("read back");
    let h = DT_SECS as f32;

    let cpu = |x: State<f32>| {
        let start = GpuPendulum::start(x, theta_down);
        cpu_run(&model, &start, steps, gpu.steps_per_dispatch, &mut 0.0)
    };
    let (mut robust, mut robust_flips, mut all_agree) = (0, 0, 0);
    let mut worst_gap_secs: f32 = 0.0;
    for (x, g) in starts.iter().zip(&read) {
        let c = cpu(*x);
        // Robust: nudging the start by 1e-5 rad either way moves no link's flip by a step.
        let nudged = [1e-5_f32, -1e-5].map(|d| cpu([x[0] + d, x[1] + d, 0.0, 0.0]));
        let robust_here = nudged.iter().all(|n| {
            (0..2).all(|l| {
                (n.flip_secs[l] < 0.0) == (c.flip_secs[l] < 0.0)
                    && (n.flip_secs[l] - c.flip_secs[l]).abs() <= h
            })
        });
        let agree = (0..2).all(|l| {
            (g.flip_secs[l] < 0.0) == (c.flip_secs[l] < 0.0)
                && (g.flip_secs[l] - c.flip_secs[l]).abs() <= h
        });
        all_agree += usize::from(agree);
        if !robust_here {
            continue;
        }
        robust += 1;
        if c.flip_secs.iter().any(|&t| t >= 0.0) {
            robust_flips += 1;
        }
        for l in 0..2 {
            if c.flip_secs[l] >= 0.0 {
                worst_gap_secs = worst_gap_secs.max((g.flip_secs[l] - c.flip_secs[l]).abs());
            }
        }
        assert!(
            agree,
            "start {x:?}: GPU flips {:?} s, CPU {:?} s",
            g.flip_secs, c.flip_secs
        );
    }
    eprintln!(
        "flips: {all_agree}/{} starts agree within a step; {robust} robust, {robust_flips} of \
         them flip; worst robust gap {worst_gap_secs:e} s (step {h:e} s)",
        starts.len()
    );
    assert!(robust > starts.len() / 2, "only {robust} robust starts");
    assert!(robust_flips >= 20, "only {robust_flips} robust starts flip");
    // Near the top (θa = θb ≈ π/2, just off straight up) both links go over almost at once.
    assert!(read.iter().any(|p| p.flip_secs != [NO_FLIP; 2]));
}

#[test]
fn a_device_without_compute_is_refused_by_name() {
    let Some(offscreen) = offscreen() else { return };
    drop(offscreen);
    let instance = pollster::block_on(twolinks_render::device::instance());
    let adapter =
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .expect("an adapter, as above");
    // WebGL2's limits: no storage buffers, no compute.
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits:
            wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        ..Default::default()
    }))
    .expect("device");
    let model = Model::new(Params::SEED).expect("seed");
    let error = GpuPendulums::new(&device, &queue, &ModelConstants::of(&model), &grid(2))
        .err()
        .expect("refused");
    assert!(matches!(error, PendulumsError::NoCompute { .. }), "{error}");
    assert!(
        error
            .to_string()
            .contains("compute shaders and storage buffers")
    );
}

/// Pendulum-steps per second on this machine's adapter (prints; run with `--ignored --nocapture`).
#[test]
#[ignore = "a measurement, not a check"]
#[allow(clippy::cast_precision_loss)]
fn throughput() {
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed");
    let starts = grid(256);
    let mut gpu = GpuPendulums::new(
        offscreen.device(),
        offscreen.queue(),
        &ModelConstants::of(&model),
        &starts,
    )
    .expect("ensemble");
    // Warm up: the pipeline's first use compiles it on some drivers.
    gpu.step(1, DT_SECS).expect("steps");
    let _ = gpu.start_read(0..1).expect("range").wait();
    let steps = 960;
    let t0 = Instant::now();
    gpu.step(steps, DT_SECS).expect("steps");
    let _ = gpu.start_read(0..1).expect("range").wait();
    let secs = t0.elapsed().as_secs_f64();
    let rate = starts.len() as f64 * f64::from(steps) / secs;
    eprintln!(
        "{} pendulums × {steps} steps in {secs:.3} s: {rate:.3e} pendulum-steps/s",
        starts.len()
    );
}

/// The first flip of each start of `starts` (f64) by the core's ensemble, the CPU map's stepper.
fn core_first_flips(model: &Model, starts: &[State], steps: u32) -> Vec<Option<f64>> {
    let mut ensemble =
        twolinks_core::ensemble::Ensemble::new(*model, starts, DT_SECS).expect("ensemble");
    for _ in 0..steps {
        ensemble.step();
    }
    ensemble
        .flips()
        .iter()
        .map(|flip| flip.map(|f| f.time_secs))
        .collect()
}

#[test]
#[allow(clippy::cast_possible_truncation)] // the kernel's f32 starts
fn gpu_first_flips_match_the_cores_f64_map_where_the_flip_is_robust() {
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed is valid");
    let side = 16;
    let steps = 2000; // 2 s
    // The map's grid in f64 (the CLI's), and the same starts in f32 for the kernel.
    let at = |i: usize| {
        #[allow(clippy::cast_precision_loss)] // small grid indices
        let (i, n) = (i as f64, side as f64);
        -std::f64::consts::PI + 2.0 * std::f64::consts::PI * (i + 0.5) / n
    };
    let starts: Vec<State> = (0..side * side)
        .map(|k| [at(k % side), at(k / side), 0.0, 0.0])
        .collect();
    let starts_f32: Vec<State<f32>> = starts.iter().map(|x| x.map(|v| v as f32)).collect();
    let mut gpu = GpuPendulums::new(
        offscreen.device(),
        offscreen.queue(),
        &ModelConstants::of(&model),
        &starts_f32,
    )
    .expect("ensemble");
    gpu.step(steps, DT_SECS).expect("steps");
    let read = gpu.read_back().wait().expect("read back");

    let cpu = core_first_flips(&model, &starts, steps);
    // Robust: nudging the start by ±1e-5 rad (far above f32's rounding of it) moves the first
    // flip by less than a step, or leaves it absent.
    let nudged: Vec<Vec<Option<f64>>> = [1e-5, -1e-5]
        .iter()
        .map(|d| {
            let moved: Vec<State> = starts
                .iter()
                .map(|x| [x[0] + d, x[1] + d, 0.0, 0.0])
                .collect();
            core_first_flips(&model, &moved, steps)
        })
        .collect();
    let same = |a: Option<f64>, b: Option<f64>, tolerance_secs: f64| match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => (a - b).abs() <= tolerance_secs,
        _ => false,
    };
    let (mut robust, mut robust_flips) = (0, 0);
    let mut worst_gap_secs: f64 = 0.0;
    for (k, (g, c)) in read.iter().zip(&cpu).enumerate() {
        if !nudged.iter().all(|n| same(n[k], *c, DT_SECS)) {
            continue;
        }
        robust += 1;
        let gpu_first = g.first_flip_secs().map(f64::from);
        // Half a step: a flip time rounded to the step, not located within it, would fail.
        assert!(
            same(gpu_first, *c, 0.5 * DT_SECS),
            "start {:?}: GPU's first flip {gpu_first:?} s, the core's {c:?} s",
            starts[k]
        );
        if let (Some(g), Some(c)) = (gpu_first, c) {
            robust_flips += 1;
            worst_gap_secs = worst_gap_secs.max((g - c).abs());
        }
    }
    eprintln!(
        "GPU (f32) against the core's map (f64): {robust} of {} starts robust, {robust_flips} of \
         them flip; worst gap {worst_gap_secs:e} s",
        starts.len()
    );
    assert!(robust > starts.len() / 2, "only {robust} robust starts");
    assert!(robust_flips >= 20, "only {robust_flips} robust starts flip");
}
