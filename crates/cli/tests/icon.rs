//! `twolinks icon` as a user runs it: a real PNG of the asked size, the seed's figure in it
//! (a dark starry sky, the moon's shadow at the pivot, the pale yellow inner path) and the
//! outer path's colours following the rainbow along the run.

use std::path::PathBuf;
use std::process::Command;
use twolinks_core::integrate::{Adaptive, Dopri5, Tolerances};
use twolinks_core::{Model, Params, SEED_DURATION_SECS, SEED_INITIAL_STATE};

const SIDE_PX: u32 = 768;

struct Picture {
    rgba: Vec<u8>,
    side: u32,
}

impl Picture {
    fn read(path: &PathBuf) -> Self {
        let decoder = png::Decoder::new(std::io::BufReader::new(
            std::fs::File::open(path).expect("the PNG exists"),
        ));
        let mut reader = decoder.read_info().expect("a valid PNG header");
        let mut rgba = vec![0; reader.output_buffer_size().expect("sized")];
        let info = reader.next_frame(&mut rgba).expect("a valid PNG image");
        assert_eq!((info.width, info.height), (SIDE_PX, SIDE_PX));
        assert_eq!(info.color_type, png::ColorType::Rgba);
        Self {
            rgba,
            side: info.width,
        }
    }

    /// The pixel at `p_m` in the seed's framing (±0.4 m over 1.02 figure widths).
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    fn at_m(&self, x_m: f64, y_m: f64) -> [f32; 3] {
        let side = f64::from(self.side);
        let px_per_m = 1.02 * side / 0.8;
        let x = (0.5 * side + x_m * px_per_m).round() as usize;
        let y = (0.5 * side - y_m * px_per_m).round() as usize;
        let i = 4 * (y * self.side as usize + x);
        std::array::from_fn(|c| f32::from(self.rgba[i + c]) / 255.0)
    }
}

/// matplotlib's `rainbow` at `x` in [0, 1].
fn rainbow(x: f32) -> [f32; 3] {
    let pi = std::f32::consts::PI;
    [
        (2.0 * x - 0.5).abs().min(1.0),
        (pi * x).sin().max(0.0),
        (0.5 * pi * x).cos().max(0.0),
    ]
}

fn distance(a: [f32; 3], b: [f32; 3]) -> f32 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

fn render_seed_icon(name: &str) -> Picture {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let output = Command::new(env!("CARGO_BIN_EXE_twolinks"))
        .args(["icon", "--size", &SIDE_PX.to_string(), "--out"])
        .arg(&out)
        .output()
        .expect("the twolinks binary starts");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(
        output.status.code(),
        Some(0),
        "twolinks icon failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(stdout.starts_with("wrote "), "summary: {stdout}");
    Picture::read(&out)
}

#[test]
#[allow(clippy::cast_possible_truncation)] // time fractions in [0, 1] as f32
fn the_icon_is_the_seeds_figure_with_a_rainbow_along_the_outer_path() {
    let picture = render_seed_icon("seed-icon.png");

    // Sky: mostly dark, with stars; the pivot covered by the moon's shadow (0.03, 0.07, 0.05).
    let dark = picture
        .rgba
        .chunks(4)
        .filter(|p| p.iter().take(3).all(|&c| c < 50))
        .count();
    assert!(
        dark > (SIDE_PX * SIDE_PX / 2) as usize,
        "{dark} dark pixels"
    );
    assert!(distance(picture.at_m(0.0, -0.05), [0.03, 0.07, 0.05]) < 0.02);

    // The seed's steps: RK45 at rtol 1e-9, scipy's atol, no t_eval.
    let model = Model::new(Params::SEED).expect("seed");
    let tolerances = Tolerances {
        rtol: 1e-9,
        atol: 1e-6,
    };
    let mut solver = Adaptive::<Dopri5, _>::new(
        &model,
        0.0,
        SEED_INITIAL_STATE,
        SEED_DURATION_SECS,
        tolerances,
    );
    let mut steps = Vec::new();
    while !solver.finished() {
        solver.step().expect("the seed's run integrates");
        steps.push((solver.t(), *solver.y()));
    }

    // The inner path at the bottom of its circle, where its markers are largest: pale yellow.
    let lowest = steps
        .iter()
        .map(|(_, x)| model.ends(x).0)
        .min_by(|a, b| a.y.total_cmp(&b.y))
        .expect("steps");
    let yellow = [252.0 / 255.0, 229.0 / 255.0, 112.0 / 255.0];
    assert!(distance(picture.at_m(lowest.x, lowest.y), yellow) < 0.1);

    // Along the outer path, each marker's colour is the rainbow at its time, or at a later
    // time where a later marker covers it: the hue never runs backward.
    let mut checked = 0;
    let mut on_time = 0;
    for (t, x) in &steps {
        let fraction = (*t / SEED_DURATION_SECS) as f32;
        // s = 8·t·π pt²: markers of the first 0.3 s are under 1.5 px in radius here, blended
        // with the sky by antialiasing.
        if *t < 0.3 {
            continue;
        }
        let b_end = model.ends(x).1;
        let colour = picture.at_m(b_end.x, b_end.y);
        let (best_fraction, miss) = (0..=200)
            .map(|i| i as f32 / 200.0)
            .map(|f| (f, distance(rainbow(f), colour)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("grid");
        checked += 1;
        assert!(
            miss < 0.12 && best_fraction >= fraction - 0.04,
            "at t = {t:.3} s b′ is drawn {colour:?}, the rainbow at {best_fraction} (expected ≥ {fraction})"
        );
        if (best_fraction - fraction).abs() < 0.04 {
            on_time += 1;
        }
    }
    assert!(checked > 200, "{checked} markers checked");
    assert!(
        on_time * 10 > checked * 7,
        "{on_time} of {checked} markers show their own time"
    );
}

#[test]
fn bad_icon_flags_are_named_and_nothing_is_written() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("never.png");
    let _ = std::fs::remove_file(&out);
    for (args, message) in [
        (
            vec!["--size", "7"],
            "--size: must be a whole number of pixels from 16 to 8192 (got 7)",
        ),
        (vec!["--duration", "-1"], "--duration: must be > 0 (got -1)"),
        (
            vec!["--duration", "600"],
            "--duration: must be at most 60 s (got 600)",
        ),
        (
            vec!["--colour", "red"],
            "--colour: unknown flag (see twolinks --help)",
        ),
    ] {
        let output = Command::new(env!("CARGO_BIN_EXE_twolinks"))
            .arg("icon")
            .args(&args)
            .arg("--out")
            .arg(&out)
            .output()
            .expect("starts");
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert_eq!(
            String::from_utf8_lossy(&output.stderr).trim(),
            format!("twolinks: {message}")
        );
        assert!(!out.exists(), "{args:?} wrote a file");
    }
    let output = Command::new(env!("CARGO_BIN_EXE_twolinks"))
        .args(["icon", "--size", "64"])
        .output()
        .expect("starts");
    assert_eq!(
        String::from_utf8_lossy(&output.stderr).trim(),
        "twolinks: --out: missing: where to write the PNG"
    );
}
