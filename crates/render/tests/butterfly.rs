//! The butterfly on the GPU against the core's f64 butterfly, natively (lavapipe on a machine
//! with no GPU).

mod common;

use common::offscreen;
use twolinks_core::{Model, Params, State};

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
