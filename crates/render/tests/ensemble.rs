//! The compute ensemble against the core's f32 integrator, natively (lavapipe on a machine with
//! no GPU): the same RK4 steps from the same starts, and the same first flips.

use std::f32::consts::PI;
use std::time::Instant;
use twolinks_core::ensemble::flip_fraction;
use twolinks_core::integrate::rk4_step;
use twolinks_core::{Model, Params, State};
use twolinks_render::Viewport;
use twolinks_render::colour::{FlipState, flip_time_srgb8};
use twolinks_render::map::{GpuMap, MapColouring, MapPlacement, MapRenderer, MapRunSpec};
use twolinks_render::offscreen::Offscreen;
use twolinks_render::pendulums::{
    GpuPendulum, GpuPendulums, ModelConstants, NO_FLIP, PendulumsError,
};

/// The step of every run here, s: twice the page's real-time substep.
const DT_SECS: f64 = 1e-3;

/// A device with compute, or `None` (and why, on stderr) where this machine has no adapter.
fn offscreen() -> Option<Offscreen> {
    match pollster::block_on(Offscreen::new()) {
        Ok(offscreen) => {
            assert!(
                offscreen.supports_compute(),
                "the {} adapter offers no compute",
                twolinks_render::backend_name(offscreen.backend())
            );
            Some(offscreen)
        }
        Err(e) => {
            eprintln!(
                "skipped: no native adapter ({e}); scripts/setup.sh installs Mesa's lavapipe"
            );
            None
        }
    }
}

/// `side × side` starts at rest over [−π, π]² (θa across, θb down), cell centres.
#[allow(clippy::cast_precision_loss)] // small grid indices
fn grid(side: usize) -> Vec<State<f32>> {
    let at = |i: usize| -PI + 2.0 * PI * (i as f32 + 0.5) / side as f32;
    (0..side * side)
        .map(|k| [at(k % side), at(k / side), 0.0, 0.0])
        .collect()
}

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

#[test]
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // colour bytes
fn the_flip_map_draws_each_pendulums_first_flip_on_log_viridis_and_grey_where_none_yet() {
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed is valid");
    let side = 32;
    let starts = grid(side);
    let mut gpu = GpuPendulums::new(
        offscreen.device(),
        offscreen.queue(),
        &ModelConstants::of(&model),
        &starts,
    )
    .expect("ensemble");
    gpu.step(1500, DT_SECS).expect("steps");
    let t_max_secs = 1.5;
    let cells = u32::try_from(side).expect("small");
    let map = MapRenderer::new(
        offscreen.device(),
        Offscreen::FORMAT,
        &gpu,
        [cells, cells],
        t_max_secs,
    )
    .expect("map");
    let wrong = MapRenderer::new(offscreen.device(), Offscreen::FORMAT, &gpu, [3, 5], 1.0);
    assert!(matches!(wrong, Err(PendulumsError::GridMismatch { .. })));
    // Two pixels per cell, so each cell's pixels are its own.
    let viewport = Viewport {
        width_px: 2 * cells,
        height_px: 2 * cells,
        device_pixel_ratio: 1.0,
    };
    map.prepare(
        offscreen.queue(),
        MapPlacement::centred(viewport),
        MapColouring::FlipTime,
        gpu.constants().theta_down_rad(),
    );
    let pixels = offscreen
        .start_drawing(viewport, |encoder, target| map.encode(encoder, target))
        .wait()
        .expect("picture");
    // Kept under target/ for a person to look at (best effort: the checks below are the test).
    let mut ppm = format!("P6 {0} {0} 255\n", 2 * cells).into_bytes();
    ppm.extend(pixels.chunks(4).flat_map(|p| [p[0], p[1], p[2]]));
    let _ = std::fs::write(
        std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("flip-map.ppm"),
        ppm,
    );
    let pendulums = gpu.read_back().wait().expect("read back");
    let (mut black, mut coloured) = (0, 0);
    for (k, p) in pendulums.iter().enumerate() {
        let (column, row) = (k % side, k / side);
        let wanted = match p.first_flip_secs() {
            Some(t) => {
                coloured += 1;
                flip_time_srgb8(FlipState::At(f64::from(t)), f64::from(t_max_secs))
            }
            None => {
                black += 1;
                flip_time_srgb8(FlipState::NotYet, f64::from(t_max_secs))
            }
        };
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            // Row 0 at the bottom.
            let i = 4 * ((2 * (side - 1 - row) + dy) * 2 * side + 2 * column + dx);
            let got = &pixels[i..i + 3];
            assert!(
                got.iter().zip(wanted).all(|(&g, w)| g.abs_diff(w) <= 2),
                "cell ({column}, {row}), flip {:?} s: drawn {got:?}, viridis {wanted:?}",
                p.flip_secs
            );
        }
    }
    eprintln!("flip map: {coloured} cells flipped, {black} black");
    assert!(
        coloured > 100 && black > 100,
        "{coloured} flipped, {black} not"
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

#[test]
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // colour bytes
fn the_gpu_map_skips_starts_that_cannot_flip_counts_flips_and_reads_back_one_pixel() {
    use twolinks_core::ensemble::{MapGravity, MapGrid, MapWindow, can_flip, down_rad};
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed is valid");
    let side = 24;
    let down = down_rad(Params::SEED.gravity());
    let grid = MapGrid::new(side, MapWindow::FULL, down, 16..=2048).expect("grid");
    let spec = MapRunSpec {
        dt_secs: 2.0 * DT_SECS,
        t_max_secs: 2.0,
        gravity: MapGravity::Hold,
    };
    let mut map = GpuMap::new(
        offscreen.device(),
        offscreen.queue(),
        Offscreen::FORMAT,
        &model,
        grid,
        spec,
    )
    .expect("map");
    let refused = map.set_gravity([1.0, -9.8]).expect_err("held");
    assert!(
        refused.to_string().contains("holds its gravity"),
        "{refused}"
    );
    let following = GpuMap::new(
        offscreen.device(),
        offscreen.queue(),
        Offscreen::FORMAT,
        &model,
        grid,
        MapRunSpec {
            gravity: MapGravity::Follow,
            ..spec
        },
    )
    .expect("map");
    assert_eq!(
        following.never_flipping(),
        0,
        "a following map integrates every start"
    );
    let never = grid
        .starts()
        .iter()
        .filter(|x| !can_flip(&model, x))
        .count();
    assert_eq!(map.never_flipping(), never);
    assert!(
        never > 0 && never < side * side,
        "{never} of the seed's starts never flip"
    );
    assert_eq!(map.start_flipped_count_read().wait().expect("count"), 0);
    map.set_band_pendulums(4 * 24);
    assert_eq!(map.bands(), 6);
    // A budget of a third of the map per call: bands move in turn, the map's time is the
    // slowest band's.
    let cells = (side * side) as u64;
    let mut calls = 0;
    while map.time_secs() < 1.5 - 1e-9 {
        let done = map.advance(cells * 100 / 3, 1.5).expect("steps");
        assert!(
            done > 0 && done <= cells * 100 / 3 + cells,
            "{done} pendulum-steps"
        );
        calls += 1;
    }
    assert!(
        calls >= 22,
        "{calls} calls of a third of 100 steps of the map each, for 750 steps"
    );
    assert_eq!(map.advance(cells, 1.5).expect("nothing to do"), 0);
    let pendulums = map.pendulums().read_back().wait().expect("read back");
    let flipped = pendulums
        .iter()
        .filter(|p| p.first_flip_secs().is_some())
        .count();
    assert_eq!(
        map.start_flipped_count_read().wait().expect("count") as usize,
        flipped
    );
    assert!(flipped > 50, "{flipped} flipped in 1.5 s");
    for (k, p) in pendulums.iter().enumerate() {
        let start = grid.starts()[k];
        if !can_flip(&model, &start) {
            // Never integrated: still at its start, at rest.
            assert_eq!(p.state, start.map(|v| v as f32), "pixel {k}");
            assert!(p.first_flip_secs().is_none());
        }
    }
    // One pixel back, by (i, j): column i, row j.
    let (i, j) = (5, 17);
    let one = map
        .start_pixel_read(i, j)
        .expect("in range")
        .wait()
        .expect("pixel");
    assert_eq!(one, vec![pendulums[j * side + i]]);
    assert!(map.start_pixel_read(side, 0).is_err());

    // The angle colouring: the shader's formula is twolinks_colour::angle_colour.
    let viewport = Viewport {
        width_px: u32::try_from(side).expect("small"),
        height_px: u32::try_from(side).expect("small"),
        device_pixel_ratio: 1.0,
    };
    map.prepare(
        offscreen.queue(),
        MapPlacement::centred(viewport),
        MapColouring::Angles,
    );
    let pixels = offscreen
        .start_drawing(viewport, |encoder, target| map.encode(encoder, target))
        .wait()
        .expect("picture");
    let theta_down = ModelConstants::of(&model).theta_down_rad() as f32;
    for (k, p) in pendulums.iter().enumerate().step_by(37) {
        let (column, row) = (k % side, k / side);
        let phi = [0, 1].map(|l| p.state[l] - theta_down + p.phi_offset_rad[l]);
        let wanted = twolinks_colour::to_srgb8(twolinks_colour::angle_colour(phi[0], phi[1]));
        let at = 4 * ((side - 1 - row) * side + column);
        let got = &pixels[at..at + 3];
        assert!(
            got.iter().zip(wanted).all(|(&g, w)| g.abs_diff(w) <= 3),
            "cell ({column}, {row}): drawn {got:?}, angle colour {wanted:?}"
        );
    }
}

#[test]
fn a_cpu_picture_is_drawn_cell_for_cell_with_its_top_row_at_the_top() {
    use twolinks_render::map::picture::{PictureError, PictureRenderer};
    let Some(offscreen) = offscreen() else { return };
    let mut picture = PictureRenderer::new(offscreen.device(), Offscreen::FORMAT);
    let side = 4_u32;
    // Texel (x, y) from the top-left: red = 60·x, green = 60·y.
    let rgba: Vec<u8> = (0..side * side)
        .flat_map(|k| {
            let (x, y) = (k % side, k / side);
            [
                u8::try_from(60 * x).expect("small"),
                u8::try_from(60 * y).expect("small"),
                7,
                255,
            ]
        })
        .collect();
    let short = picture.upload(offscreen.device(), offscreen.queue(), side, &rgba[..8]);
    assert_eq!(
        short,
        Err(PictureError::Length {
            side,
            expected: 64,
            got: 8
        })
    );
    picture
        .upload(offscreen.device(), offscreen.queue(), side, &rgba)
        .expect("upload");
    // A wide target: the square in the middle, black either side.
    let viewport = Viewport {
        width_px: 16,
        height_px: 8,
        device_pixel_ratio: 1.0,
    };
    picture.prepare(offscreen.queue(), MapPlacement::centred(viewport));
    let pixels = offscreen
        .start_drawing(viewport, |encoder, target| picture.encode(encoder, target))
        .wait()
        .expect("picture");
    let at = |x: usize, y: usize| &pixels[4 * (y * 16 + x)..4 * (y * 16 + x) + 3];
    assert_eq!(at(0, 0), [0, 0, 0], "left of the square");
    assert_eq!(at(15, 7), [0, 0, 0], "right of the square");
    for (x, y) in [(0_usize, 0_usize), (3, 0), (0, 3), (2, 1)] {
        // Texel (x, y) covers target pixels 4 + 2x.., 2y..
        let got = at(4 + 2 * x + 1, 2 * y + 1);
        let wanted = [
            u8::try_from(60 * x).expect("small"),
            u8::try_from(60 * y).expect("small"),
            7,
        ];
        assert!(
            got.iter().zip(wanted).all(|(&g, w)| g.abs_diff(w) <= 1),
            "texel ({x}, {y}): drawn {got:?}, uploaded {wanted:?}"
        );
    }
}

#[test]
#[allow(clippy::cast_possible_truncation)] // px in f32
fn the_gpu_butterfly_steps_draws_and_spreads_as_the_cores_f64_butterfly() {
    use twolinks_core::ensemble::{BUTTERFLY_DT_SECS, Butterfly, ButterflySpec};
    use twolinks_render::View;
    use twolinks_render::butterfly::gpu::{GpuButterfly, GpuButterflyError};
    use twolinks_render::scene::Style;

    let Some(offscreen) = offscreen() else { return };
    let (device, queue) = (offscreen.device(), offscreen.queue());
    let model = Model::new(Params::SEED).expect("seed");
    // A violent start, ε large enough for f32 to carry: the spread grows within the second.
    let twin: State = [2.0, 2.5, 0.0, 0.0];
    let spec = ButterflySpec {
        copies: 48,
        epsilon_rad: 1e-3,
    };
    let gravity = model.params().gravity().to_array();
    let mut cpu = Butterfly::new(model, twin, spec, BUTTERFLY_DT_SECS).expect("cpu");
    let mut gpu = GpuButterfly::new(device, queue, &model, &twin, spec).expect("gpu");
    let view = View::fit(600.0, 600.0, model.params().reach_m());
    let style = Style::default();

    gpu.prepare(&view, 1.0, &style);
    let spread0 = gpu.start_spread_read().wait().expect("spread");
    assert!(
        (f64::from(spread0) - 1e-3).abs() < 1e-6,
        "starts at ε: {spread0}"
    );
    // The first frame has no trace segment: its capsule is clear.
    let first = gpu.read_capsules().expect("capsules");
    assert_eq!(first.len(), 3 * 48);
    assert!(first.iter().step_by(3).all(|c| c.colour[3] == 0.0));

    let t_secs = 0.8;
    assert_eq!(
        gpu.advance_to(t_secs, gravity, 100_000).expect("steps"),
        800
    );
    assert_eq!(
        gpu.advance_to(t_secs, gravity, 100_000).expect("steps"),
        0,
        "there already"
    );
    cpu.advance_to(t_secs, u64::MAX).expect("cpu steps");
    gpu.prepare(&view, 1.0, &style);
    let spread = f64::from(gpu.start_spread_read().wait().expect("spread"));
    let cpu_spread = cpu.spread_rad();
    assert!(
        cpu_spread > 3e-3,
        "the start is chaotic enough: {cpu_spread}"
    );
    assert!(
        (spread - cpu_spread).abs() < 0.02 * cpu_spread,
        "GPU spread {spread} against the core's {cpu_spread}"
    );

    // Each copy's links where Model::points puts them for the core's angles; the trace runs
    // from the first frame's outer end to this one's.
    let capsules = gpu.read_capsules().expect("capsules");
    let start_ends: Vec<[f32; 2]> = first.iter().skip(2).step_by(3).map(|c| c.p1_px).collect();
    let px = |p: glam::DVec2| {
        let css = view.to_css(p);
        [css.x as f32, css.y as f32]
    };
    let gap = |a: [f32; 2], b: [f32; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    for k in 0..48 {
        let points = model.points(&[cpu.theta_a()[k + 1], cpu.theta_b()[k + 1], 0.0, 0.0]);
        let [trace, link_a, link_b] = [0, 1, 2].map(|i| capsules[3 * k + i]);
        assert!(
            gap(link_a.p0_px, px(points.a_start)) < 0.5,
            "copy {k} link A"
        );
        assert!(
            gap(link_a.p1_px, px(points.a_end)) < 0.5,
            "copy {k} link A end"
        );
        assert!(
            gap(link_b.p1_px, px(points.b_end)) < 0.5,
            "copy {k} outer end"
        );
        assert_eq!(
            trace.p0_px, start_ends[k],
            "copy {k}: the trace starts at the last end"
        );
        assert_eq!(trace.p1_px, link_b.p1_px);
        assert!(trace.colour[3] > 0.0 && link_a.colour == link_b.colour);
    }
    // Rainbow by index: the first copy purple-blue, the last red.
    assert!(capsules[1].colour[2] > capsules[1].colour[0]);
    assert!(capsules[3 * 47 + 1].colour[0] > capsules[3 * 47 + 1].colour[2]);

    let refused = GpuButterfly::new(
        device,
        queue,
        &model,
        &twin,
        ButterflySpec {
            copies: 100_001,
            epsilon_rad: 1e-3,
        },
    )
    .err()
    .expect("too many copies");
    assert!(matches!(refused, GpuButterflyError::Spec(_)));
    assert_eq!(
        refused.to_string(),
        "the butterfly's copies must be a whole number from 1 to 100000 (got 100001)"
    );
}

/// A turn of gravity while the map runs acts on every pixel's pendulum alike on the GPU (f32)
/// and in the core's map (f64): the flips after it agree where they come early, and the
/// pixels the turn itself brings over are flipped at the turn.
#[test]
#[allow(clippy::cast_precision_loss)] // small counts
fn a_turn_of_gravity_mid_run_flips_the_same_pixels_on_the_gpu_as_in_the_core() {
    use glam::DVec2;
    use twolinks_core::ensemble::{FlipMap, MapGravity, MapGrid, MapWindow, down_rad};
    let Some(offscreen) = offscreen() else { return };
    let model = Model::new(Params::SEED).expect("seed is valid");
    let side = 32;
    let down = down_rad(Params::SEED.gravity());
    let grid = MapGrid::new(side, MapWindow::FULL, down, 16..=2048).expect("grid");
    let dt_secs = 2e-3;
    let spec = MapRunSpec {
        dt_secs,
        t_max_secs: 2.0,
        gravity: MapGravity::Follow,
    };
    let mut gpu = GpuMap::new(
        offscreen.device(),
        offscreen.queue(),
        Offscreen::FORMAT,
        &model,
        grid,
        spec,
    )
    .expect("map");
    let mut cpu = FlipMap::new(model, grid, dt_secs, MapGravity::Follow).expect("map");
    let (turn_secs, end_secs) = (0.4, 1.0);
    let cells = (side * side) as u64;
    while gpu.time_secs() < turn_secs - 1e-9 {
        gpu.advance(cells * 1000, turn_secs).expect("steps");
    }
    cpu.advance(200);
    // 60° counter-clockwise, |g| kept: far past any wobble.
    let turn = 60_f64.to_radians();
    let g = Params::SEED.gravity();
    let turned = DVec2::new(
        g.x * turn.cos() - g.y * turn.sin(),
        g.x * turn.sin() + g.y * turn.cos(),
    );
    gpu.set_gravity([turned.x, turned.y]).expect("follows");
    cpu.set_gravity(turned).expect("follows");
    while gpu.time_secs() < end_secs - 1e-9 {
        gpu.advance(cells * 1000, end_secs).expect("steps");
    }
    cpu.advance(300);
    let read = gpu.pendulums().read_back().wait().expect("read back");
    let (mut after_turn, mut agree, mut at_turn) = (0, 0, 0);
    for (k, p) in read.iter().enumerate() {
        let core = cpu.ensemble().flips()[k].map(|f| f.time_secs);
        let Some(t) = core else { continue };
        if t < turn_secs - 1e-9 || t > end_secs - 0.2 {
            continue;
        }
        after_turn += 1;
        if (t - turn_secs).abs() < 1e-9 {
            at_turn += 1;
        }
        let gpu_first = p.first_flip_secs().map(f64::from);
        if gpu_first.is_some_and(|g| (g - t).abs() < 0.01) {
            agree += 1;
        }
    }
    eprintln!(
        "after a 60° turn: {agree} of {after_turn} early flips agree ({at_turn} at the turn)"
    );
    assert!(
        after_turn > 50,
        "only {after_turn} pixels flipped after the turn"
    );
    assert!(
        at_turn > 0,
        "a turn that brings a link over is a flip at the turn"
    );
    assert!(
        agree as f64 >= 0.9 * after_turn as f64,
        "only {agree} of {after_turn} flips after the turn agree within 10 ms"
    );
}
