//! The picture, rendered natively offscreen (lavapipe on a machine with no GPU) and checked
//! pixel by pixel where a user would look: the sky, the links, the rainbow trace.

use glam::DVec2;
use twolinks_core::realtime::{RealtimeConfig, RealtimeStepper};
use twolinks_core::{Params, SEED_INITIAL_STATE};
use twolinks_render::Viewport;
use twolinks_render::colour::{self, rainbow};
use twolinks_render::device::DeviceLoss;
use twolinks_render::offscreen::Offscreen;
use twolinks_render::{Scene, View};

const SIDE_PX: u32 = 400;

struct Picture {
    pixels: Vec<u8>,
    view: View,
}

impl Picture {
    fn at(&self, p_m: DVec2) -> [f32; 3] {
        let p = self.view.to_css(p_m);
        self.pixel(p.x, p.y)
    }

    /// The pixel within 2 px of `p_m` closest to `wanted` (a thin line may miss a pixel centre).
    fn nearest_to(&self, p_m: DVec2, wanted: [f32; 3]) -> [f32; 3] {
        let p = self.view.to_css(p_m);
        let distance = |c: [f32; 3]| {
            c.iter()
                .zip(wanted)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f32::max)
        };
        (-2..=2)
            .flat_map(|dy| (-2..=2).map(move |dx| (f64::from(dx), f64::from(dy))))
            .map(|(dx, dy)| self.pixel(p.x + dx, p.y + dy))
            .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
            .unwrap_or_default()
    }

    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    fn pixel(&self, x: f64, y: f64) -> [f32; 3] {
        let (x, y) = (x.round() as usize, y.round() as usize);
        let i = 4 * (y * SIDE_PX as usize + x);
        std::array::from_fn(|c| f32::from(self.pixels[i + c]) / 255.0)
    }
}

/// Keeps the picture under target/ for a person to look at when a check fails.
fn save_ppm(pixels: &[u8], name: &str) {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let mut ppm = format!("P6 {SIDE_PX} {SIDE_PX} 255\n").into_bytes();
    ppm.extend(pixels.chunks(4).flat_map(|p| [p[0], p[1], p[2]]));
    // Best effort: the checks below are the test.
    let _ = std::fs::write(dir.join(name), ppm);
}

fn close(a: [f32; 3], b: [f32; 3], tolerance: f32) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance)
}

fn render_seed_after(seconds: u32) -> (Picture, RealtimeStepper, &'static str) {
    let mut stepper =
        RealtimeStepper::new(Params::SEED, SEED_INITIAL_STATE, RealtimeConfig::default())
            .expect("seed is valid");
    for _ in 0..seconds * 60 {
        stepper.advance(1.0 / 60.0).expect("finite dt");
    }
    let mut offscreen = pollster::block_on(Offscreen::new()).unwrap_or_else(|e| {
        panic!("no native adapter ({e}); scripts/setup.sh installs Mesa's lavapipe")
    });
    let backend = twolinks_render::backend_name(offscreen.backend());
    let reach_m = 0.35;
    let view = View::fit(f64::from(SIDE_PX), f64::from(SIDE_PX), reach_m);
    let scene = Scene {
        points: stepper.model().points(stepper.state()),
        gravity_mps2: stepper.model().params().gravity(),
        reach_m,
        trace: stepper.trace(),
    };
    let viewport = Viewport {
        width_px: SIDE_PX,
        height_px: SIDE_PX,
        device_pixel_ratio: 1.0,
    };
    let pixels = offscreen.render(viewport, &view, &scene).expect("rendered");
    assert_eq!(pixels.len(), (4 * SIDE_PX * SIDE_PX) as usize);
    save_ppm(&pixels, &format!("offscreen-seed-{seconds}s.ppm"));
    (Picture { pixels, view }, stepper, backend)
}

#[test]
fn the_seed_scene_shows_sky_stars_links_and_a_rainbow_trace() {
    let (picture, stepper, backend) = render_seed_after(3);
    assert_eq!(backend, "vulkan");

    // A dark sky with stars: most pixels are dark, some are bright.
    let luminance: Vec<f32> = picture
        .pixels
        .chunks(4)
        .map(|p| (f32::from(p[0]) + f32::from(p[1]) + f32::from(p[2])) / (3.0 * 255.0))
        .collect();
    let dark = luminance.iter().filter(|&&l| l < 0.15).count();
    let bright_stars = luminance.iter().filter(|&&l| l > 0.5).count();
    assert!(
        dark > luminance.len() / 2,
        "{dark} dark pixels of {}",
        luminance.len()
    );
    assert!(bright_stars > 50, "{bright_stars} bright pixels");

    // The links in their colours, at their midpoints.
    let points = stepper.model().points(stepper.state());
    let link_a = picture.at(0.5 * (points.a_start + points.a_end));
    let link_b = picture.at(0.5 * (points.b_start + points.b_end));
    let rgb = |c: colour::Rgba| [c[0], c[1], c[2]];
    assert!(
        close(link_a, rgb(colour::LINK_A), 0.03),
        "link A drawn as {link_a:?}"
    );
    assert!(
        close(link_b, rgb(colour::LINK_B), 0.03),
        "link B drawn as {link_b:?}"
    );

    // The trace: red near its newest end (just behind b′, which the link covers) and the
    // rainbow's purple-blue at its oldest; many hues in between.
    let trace: Vec<_> = stepper.trace().iter().copied().collect();
    let oldest = trace.first().expect("trace");
    let oldest_colour = picture.nearest_to(DVec2::new(oldest.x_m, oldest.y_m), rainbow(0.0));
    assert!(
        close(oldest_colour, rainbow(0.0), 0.12),
        "oldest trace point drawn as {oldest_colour:?}, rainbow(0) = {:?}",
        rainbow(0.0)
    );
    let mut hues_seen = [false; 6];
    for pixel in picture.pixels.chunks(4) {
        let [r, g, b] = [pixel[0], pixel[1], pixel[2]].map(|c| f32::from(c) / 255.0);
        let (max, min) = (r.max(g).max(b), r.min(g).min(b));
        if max > 0.6 && max - min > 0.5 {
            let hue = if max == r {
                ((g - b) / (max - min)).rem_euclid(6.0)
            } else if max == g {
                (b - r) / (max - min) + 2.0
            } else {
                (r - g) / (max - min) + 4.0
            };
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let sector = (hue.floor() as usize).min(5);
            hues_seen[sector] = true;
        }
    }
    assert!(
        hues_seen.iter().filter(|&&seen| seen).count() >= 5,
        "saturated hue sectors seen: {hues_seen:?}"
    );
}

#[test]
fn a_cleared_trace_leaves_only_the_sky_where_it_was() {
    let (before, mut stepper, _) = render_seed_after(2);
    let oldest = *stepper.trace().iter().next().expect("trace");
    let at = DVec2::new(oldest.x_m, oldest.y_m);
    let drawn = before.nearest_to(at, rainbow(0.0));
    assert!(
        drawn.iter().any(|&c| c > 0.3),
        "the trace is drawn at first: {drawn:?}"
    );
    stepper.clear_trace();
    let mut offscreen = pollster::block_on(Offscreen::new()).expect("adapter");
    let scene = Scene {
        points: stepper.model().points(stepper.state()),
        gravity_mps2: stepper.model().params().gravity(),
        reach_m: 0.35,
        trace: stepper.trace(),
    };
    let viewport = Viewport {
        width_px: SIDE_PX,
        height_px: SIDE_PX,
        device_pixel_ratio: 1.0,
    };
    let pixels = offscreen
        .render(viewport, &before.view, &scene)
        .expect("rendered");
    let after = Picture {
        pixels,
        view: before.view,
    };
    let colour = after.nearest_to(at, rainbow(0.0));
    assert!(
        colour.iter().all(|&c| c < 0.25),
        "sky after clearing, got {colour:?}"
    );
}

#[test]
fn a_destroyed_device_is_reported_lost_in_words() {
    let offscreen = pollster::block_on(Offscreen::new()).expect("adapter");
    let loss = DeviceLoss::watch(offscreen.device());
    assert_eq!(loss.reason(), None, "a working device is not lost");
    offscreen.device().destroy();
    // The callback runs when the device is next polled.
    let _ = offscreen.device().poll(wgpu::PollType::wait_indefinitely());
    let reason = loss.reason().expect("the loss is reported");
    assert!(
        reason.starts_with("the device was destroyed"),
        "in words: {reason}"
    );
}
