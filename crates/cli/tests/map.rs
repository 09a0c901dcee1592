//! `twolinks map` end to end: the CSV's shape and grid, bad input, tiles joined, and the flip
//! times against an adaptive DOP853 reference with dense output.

use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::{Command, Output};
use twolinks_core::integrate::{Adaptive, Dop853, Tolerances};
use twolinks_core::{Model, Params, State};

fn twolinks(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_twolinks"))
        .args(args)
        .output()
        .expect("the twolinks binary starts")
}

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("twolinks-map-test-{}-{name}", std::process::id()))
}

/// One CSV row: `(i, j, θa₀, θb₀, flip time)`.
type MapRow = (usize, usize, f64, f64, Option<f64>);

/// Runs a map to a CSV and returns its rows `(i, j, θa₀, θb₀, flip time)`.
fn map_csv(args: &[&str], name: &str) -> (String, Vec<MapRow>) {
    let out = temp(name);
    let path = out.to_str().expect("UTF-8 temp path");
    let mut all = args.to_vec();
    all.extend(["--format", "csv", "--out", path]);
    let output = twolinks(&all);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(output.stderr.is_empty());
    let text = std::fs::read_to_string(&out).expect("the map was written");
    let _ = std::fs::remove_file(&out);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("i,j,theta_a0,theta_b0,flip_time"));
    let rows = lines
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            assert_eq!(f.len(), 5, "{line}");
            (
                f[0].parse().expect("i"),
                f[1].parse().expect("j"),
                f[2].parse().expect("theta_a0"),
                f[3].parse().expect("theta_b0"),
                (!f[4].is_empty()).then(|| f[4].parse().expect("flip_time")),
            )
        })
        .collect();
    (text, rows)
}

#[test]
fn a_small_map_has_the_grid_and_one_row_per_pixel() {
    let (_, rows) = map_csv(&["map", "--size", "8", "--duration", "1"], "shape.csv");
    assert_eq!(rows.len(), 64);
    for (n, &(i, j, a, b, t)) in rows.iter().enumerate() {
        assert_eq!((i, j), (n % 8, n / 8));
        #[allow(clippy::cast_precision_loss)]
        let expected = |k: usize| -PI + (k as f64 + 0.5) * 2.0 * PI / 8.0;
        assert!((a - expected(i)).abs() < 1e-15 && (b - expected(j)).abs() < 1e-15);
        assert!(t.is_none_or(|t| (0.0..=1.0).contains(&t)));
    }
    assert!(rows.iter().any(|r| r.4.is_some()) && rows.iter().any(|r| r.4.is_none()));
}

#[test]
fn bad_input_exits_2_with_one_named_line() {
    for (args, start) in [
        (
            vec!["map", "--size", "0", "--out", "x.png"],
            "twolinks: --size: must be a whole number from 1 to 4096",
        ),
        (
            vec!["map", "--size", "5000", "--out", "x.png"],
            "twolinks: --size: must be a whole number from 1 to 4096",
        ),
        (vec!["map", "--size", "8"], "twolinks: --out: required"),
        (
            vec!["map", "--size", "8", "--duration", "-1", "--out", "x.png"],
            "twolinks: --duration: must be > 0",
        ),
        (
            vec!["map", "--size", "8", "--gravity", "1", "--out", "x.png"],
            "twolinks: --gravity: expected 2",
        ),
        (
            vec!["map", "--size", "8", "--format", "bmp", "--out", "x.png"],
            "twolinks: --format: expected png or csv",
        ),
        (
            vec![
                "map", "--size", "8", "--tile", "2,0,2", "--format", "csv", "--out", "x.csv",
            ],
            "twolinks: --tile: needs 1 <= K",
        ),
        (
            vec!["map", "--size", "8", "--tile", "0,0,2", "--out", "x.png"],
            "twolinks: --tile: needs --format csv",
        ),
        (
            vec!["map", "--join", "no-such-tile.csv", "--out", "x.csv"],
            "twolinks: --join no-such-tile.csv:",
        ),
    ] {
        let output = twolinks(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(output.stdout.is_empty(), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with(start), "{args:?}: {stderr}");
    }
}

#[test]
fn tiles_joined_equal_the_whole_map_and_overlaps_are_refused() {
    let (whole, _) = map_csv(&["map", "--size", "6", "--duration", "1"], "whole.csv");
    let mut tiles = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            let (text, _) = map_csv(
                &[
                    "map",
                    "--size",
                    "6",
                    "--duration",
                    "1",
                    "--tile",
                    &format!("{i},{j},3"),
                ],
                "tile.csv",
            );
            let path = temp(&format!("tile-{i}-{j}.csv"));
            std::fs::write(&path, text).expect("written");
            tiles.push(path.to_str().expect("UTF-8").to_owned());
        }
    }
    let mut args = vec!["map", "--join"];
    args.extend(tiles.iter().map(String::as_str));
    let (joined, _) = map_csv(&args, "joined.csv");
    assert_eq!(joined, whole);

    let mut overlap = vec!["map", "--join", tiles[0].as_str()];
    overlap.extend(tiles.iter().map(String::as_str));
    overlap.extend(["--format", "csv", "--out", "x.csv"]);
    let output = twolinks(&overlap);
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("is in more than one tile"));

    let missing: Vec<&str> = ["map", "--join"]
        .into_iter()
        .chain(tiles[1..].iter().map(String::as_str))
        .chain(["--format", "csv", "--out", "x.csv"])
        .collect();
    let output = twolinks(&missing);
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("is in no tile"));
    for tile in tiles {
        let _ = std::fs::remove_file(tile);
    }
}

/// The first time `|φ|` reaches π by DOP853 (rtol = atol = 1e-12), located on its dense output.
fn reference_flip_secs(model: &Model, start: State, duration_secs: f64) -> Option<f64> {
    let down = model.params().g_y.atan2(model.params().g_x);
    let wrap = |x: f64| x - 2.0 * PI * ((x + PI) / (2.0 * PI)).floor();
    let offsets = [
        wrap(start[0] - down) - start[0],
        wrap(start[1] - down) - start[1],
    ];
    let over = |x: &State| (0..2).any(|k| (x[k] + offsets[k]).abs() >= PI);
    let tolerances = Tolerances {
        rtol: 1e-12,
        atol: 1e-12,
    };
    let mut solver = Adaptive::<Dop853, _>::new(model, 0.0, start, duration_secs, tolerances);
    let mut t_old = 0.0;
    while !solver.finished() {
        solver.step().expect("the reference integrates");
        if over(solver.y()) {
            let (mut lo, mut hi) = (t_old, solver.t());
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if over(&solver.dense_at(mid)) {
                    hi = mid
                } else {
                    lo = mid
                }
            }
            return Some(hi);
        }
        t_old = solver.t();
    }
    None
}

#[test]
fn flip_times_agree_with_dop853_within_a_millisecond() {
    let (_, rows) = map_csv(&["map", "--size", "16", "--duration", "2"], "accuracy.csv");
    let model = Model::new(Params::SEED).expect("seed params");
    let (mut worst, mut compared) = (0.0_f64, 0);
    for &(_, _, a, b, t) in &rows {
        let reference = reference_flip_secs(&model, [a, b, 0.0, 0.0], 2.0);
        match (t, reference) {
            (Some(t), Some(r)) => {
                worst = worst.max((t - r).abs());
                compared += 1;
            }
            // A flip near the end can fall either side of T.
            (Some(t), None) | (None, Some(t)) => assert!(t > 1.99, "flip at {t} s in one only"),
            (None, None) => {}
        }
    }
    eprintln!("{compared} flips before 2 s, worst |t − t_dop853| = {worst:e} s");
    assert!(compared > 50);
    assert!(worst < 1e-3, "worst {worst:e} s");
}
