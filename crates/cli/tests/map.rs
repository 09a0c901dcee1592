//! `twolinks map` end to end: the CSV's shape and grid, bad input, tiles joined, the flip
//! times against an adaptive DOP853 reference with dense output, and the PNG's pixels and
//! legend.

use std::f64::consts::PI;
mod common;

use common::{temp, twolinks, twolinks_ok};
use std::path::PathBuf;
use twolinks_colour::{
    FIGURE_FRAME_SRGB, FIGURE_INK_SRGB, FlipState, flip_time_fraction, flip_time_srgb8,
};
use twolinks_core::ensemble::can_flip;
use twolinks_core::integrate::{Adaptive, Dop853, Tolerances};
use twolinks_core::{Model, Params, State};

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
    // A tile's CSV starts with its run's comment line.
    let mut lines = text.lines().skip_while(|line| line.starts_with('#'));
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
    let (text, rows) = map_csv(&["map", "--size", "8", "--duration", "1"], "shape.csv");
    // A whole map's CSV starts with its header, as the page's tests read it.
    assert!(text.starts_with("i,j,theta_a0,theta_b0,flip_time\n"));
    assert_eq!(rows.len(), 64);
    // Angles from down (−π/2 under the seed's gravity), written as absolute θ.
    let down = -0.5 * PI;
    for (n, &(i, j, a, b, t)) in rows.iter().enumerate() {
        assert_eq!((i, j), (n % 8, n / 8));
        #[allow(clippy::cast_precision_loss)]
        let expected = |k: usize| down - PI + (k as f64 + 0.5) * 2.0 * PI / 8.0;
        assert!((a - expected(i)).abs() < 1e-15 && (b - expected(j)).abs() < 1e-15);
        assert!(t.is_none_or(|t| (0.0..=1.0).contains(&t)));
    }
    assert!(rows.iter().any(|r| r.4.is_some()) && rows.iter().any(|r| r.4.is_none()));
    // The middle four hang nearly straight down: they never flip.
    for (i, j) in [(3, 3), (4, 4), (3, 4), (4, 3)] {
        assert_eq!(rows[8 * j + i].4, None, "({i}, {j})");
    }
}

#[test]
fn the_grid_turns_with_gravity() {
    let (_, rows) = map_csv(
        &[
            "map",
            "--size",
            "5",
            "--duration",
            "0.01",
            "--gravity",
            "9.8,0",
        ],
        "turned.csv",
    );
    // Gravity along +x: down is θ = 0, the middle cell's start.
    let middle = rows[5 * 2 + 2];
    assert!(
        middle.2.abs() < 1e-15 && middle.3.abs() < 1e-15,
        "{middle:?}"
    );
}

#[test]
fn bad_input_exits_2_with_one_named_line() {
    for (args, start) in [
        (
            vec!["map", "--size", "0", "--out", "x.png"],
            "twolinks: --size: must be a whole number from 1 to 65536",
        ),
        (
            vec!["map", "--size", "70000", "--out", "x.png"],
            "twolinks: --size: must be a whole number from 1 to 65536",
        ),
        (
            vec!["map", "--size", "5000", "--out", "x.png"],
            "twolinks: --size: one job computes at most 4096x4096 pixels",
        ),
        (
            vec![
                "map", "--size", "8194", "--tile", "0,0,2", "--format", "csv", "--out", "x.csv",
            ],
            "twolinks: --tile: one job computes at most 4096x4096 pixels",
        ),
        (
            vec![
                "map", "--size", "8", "--bare", "--format", "csv", "--out", "x.csv",
            ],
            "twolinks: --bare: needs --format png",
        ),
        (
            vec![
                "map",
                "--join",
                "a.csv",
                "--duration",
                "30",
                "--out",
                "x.csv",
            ],
            "twolinks: --duration: cannot be combined with --join",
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
            "twolinks: --format: expected png, svg, csv or tiles",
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
        (
            vec!["map", "--size", "8", "--quantity", "foo", "--out", "x.png"],
            "twolinks: --quantity: expected flip or lyapunov",
        ),
        (
            vec![
                "map",
                "--join",
                "a.csv",
                "--quantity",
                "lyapunov",
                "--out",
                "x.csv",
            ],
            "twolinks: --quantity: cannot be combined with --join",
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
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains(": overlaps "), "{stderr}");

    let missing: Vec<&str> = ["map", "--join"]
        .into_iter()
        .chain(tiles[1..].iter().map(String::as_str))
        .chain(["--format", "csv", "--out", "x.csv"])
        .collect();
    let output = twolinks(&missing);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.starts_with("twolinks: --join: tile 0,0,3 of the 6x6 map is missing"),
        "{stderr}"
    );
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

/// Makes `twolinks map … --tile I,J,K --format csv` and returns the tile's path.
fn tile_file(size: &str, duration: &str, tile: &str, name: &str) -> String {
    let path = temp(name);
    let path_text = path.to_str().expect("UTF-8").to_owned();
    twolinks_ok(&[
        "map",
        "--size",
        size,
        "--duration",
        duration,
        "--tile",
        tile,
        "--format",
        "csv",
        "--out",
        &path_text,
    ]);
    path_text
}

/// Decodes an RGB PNG: width, height and the pixels row by row from the top.
fn decode_png(path: &std::path::Path) -> (usize, usize, Vec<[u8; 3]>) {
    let file = std::fs::File::open(path).expect("the PNG was written");
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .expect("a PNG");
    let mut bytes = vec![0; reader.output_buffer_size().expect("a size")];
    let info = reader.next_frame(&mut bytes).expect("a frame");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let pixels = bytes[..info.buffer_size()]
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    (info.width as usize, info.height as usize, pixels)
}

/// Runs `twolinks map ARGS --out PATH` to a PNG and decodes it.
fn map_png(args: &[&str], name: &str) -> (usize, usize, Vec<[u8; 3]>) {
    let out = temp(name);
    let mut all = args.to_vec();
    all.extend(["--out", out.to_str().expect("UTF-8")]);
    twolinks_ok(&all);
    let decoded = decode_png(&out);
    let _ = std::fs::remove_file(&out);
    decoded
}

/// What each CSV row knows of its flip, as the PNG colours it: "never" where the energy bound
/// rules a start out, "not yet" for the other empty flip times.
fn flip_state(model: &Model, row: &MapRow) -> FlipState {
    match row.4 {
        Some(t) => FlipState::At(t),
        None if can_flip(model, &[row.2, row.3, 0.0, 0.0]) => FlipState::NotYet,
        None => FlipState::Never,
    }
}

#[test]
fn the_bare_png_is_the_csv_coloured_one_pixel_per_cell() {
    let n = 24;
    let run = ["map", "--size", "24", "--duration", "2"];
    let (_, rows) = map_csv(&run, "bare.csv");
    let (width, height, pixels) = map_png(&[&run[..], &["--bare"]].concat(), "bare.png");
    assert_eq!((width, height), (n, n));
    let model = Model::new(Params::SEED).expect("seed params");
    let mut states = [0; 3];
    for row in &rows {
        let state = flip_state(&model, row);
        states[match state {
            FlipState::At(_) => 0,
            FlipState::NotYet => 1,
            FlipState::Never => 2,
        }] += 1;
        // θb₀ up: row j is image row N − 1 − j.
        let pixel = pixels[(n - 1 - row.1) * n + row.0];
        assert_eq!(
            pixel,
            flip_time_srgb8(state, 2.0),
            "pixel ({}, {})",
            row.0,
            row.1
        );
    }
    // Flipped, not yet and never all occur, and read differently.
    assert!(states.iter().all(|&count| count > 0), "{states:?}");
}

/// Where `block` (w × w pixels) sits in `image`, if it does.
fn find_block(
    image: &(usize, usize, Vec<[u8; 3]>),
    block: &[[u8; 3]],
    w: usize,
) -> Option<(usize, usize)> {
    let (width, height, pixels) = image;
    (0..=height - w)
        .flat_map(|y| (0..=width - w).map(move |x| (x, y)))
        .find(|&(x, y)| {
            (0..w).all(|r| {
                pixels[(y + r) * width + x..(y + r) * width + x + w] == block[r * w..(r + 1) * w]
            })
        })
}

/// Text and tick marks: light grey to white (viridis's yellow has little blue).
fn light(p: [u8; 3]) -> bool {
    p.iter().all(|&c| c > 200)
}

#[test]
fn the_png_holds_the_map_unchanged_with_labelled_axes_and_colour_bar() {
    let run = ["map", "--size", "48", "--duration", "2"];
    let n = 48;
    let bare = map_png(&[&run[..], &["--bare"]].concat(), "plain.png");
    let picture = map_png(&run, "legend.png");
    let (width, height, pixels) = &picture;
    assert!(*width > n && *height > n, "{width}x{height}");
    let (x0, y0) = find_block(&picture, &bare.2, n).expect("the map's pixels, as one block");
    let at = |x: usize, y: usize| pixels[y * width + x];
    // Tick labels under the map (θa) and left of it (θb).
    let under = (y0 + n + 2..*height).any(|y| (x0..x0 + n).any(|x| light(at(x, y))));
    let left = (y0..y0 + n).any(|y| (0..x0.saturating_sub(2)).any(|x| light(at(x, y))));
    assert!(under && left, "axis labels: under {under}, left {left}");
    // Right of the map: the colour bar's viridis and its labels in seconds.
    let right: Vec<[u8; 3]> = (y0..y0 + n)
        .flat_map(|y| (x0 + n + 2..*width).map(move |x| (x, y)))
        .map(|(x, y)| at(x, y))
        .collect();
    let top = flip_time_srgb8(FlipState::At(2.0), 2.0);
    assert!(right.contains(&top), "the colour bar's top colour");
    assert!(right.iter().any(|&p| light(p)), "the colour bar's labels");
    // The swatches' colours are in the picture outside the map too, and the background is
    // neither of them.
    for state in [FlipState::NotYet, FlipState::Never] {
        let colour = flip_time_srgb8(state, 2.0);
        let outside = (0..*height)
            .flat_map(|y| (0..*width).map(move |x| (x, y)))
            .filter(|&(x, y)| !(x0..x0 + n).contains(&x) || !(y0..y0 + n).contains(&y))
            .any(|(x, y)| at(x, y) == colour);
        assert!(outside, "{state:?}'s swatch");
        assert_ne!(at(0, 0), colour, "the background is not {state:?}");
    }
}

#[test]
fn no_tenth_of_the_colour_bar_holds_most_of_the_flips() {
    let (_, rows) = map_csv(&["map", "--size", "128", "--duration", "10"], "spread.csv");
    let mut tenths = [0_usize; 10];
    for row in &rows {
        if let Some(t) = row.4 {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let tenth = ((flip_time_fraction(t, 10.0) * 10.0) as usize).min(9);
            tenths[tenth] += 1;
        }
    }
    let flipped: usize = tenths.iter().sum();
    eprintln!("flipped pixels by tenth of the colour bar: {tenths:?} of {flipped}");
    assert!(flipped > 0);
    #[allow(clippy::cast_precision_loss)]
    let largest_share = *tenths.iter().max().unwrap_or(&0) as f64 / flipped as f64;
    assert!(
        largest_share <= 0.4,
        "{largest_share:.2} of the flips in one tenth: {tenths:?}"
    );
}

#[test]
fn joined_tiles_are_coloured_by_their_own_run_and_other_runs_are_refused() {
    // Made with --duration 3 and joined without it: coloured against 3 s, not the default.
    let tiles: Vec<String> = (0..4)
        .map(|n| {
            tile_file(
                "8",
                "3",
                &format!("{},{},2", n % 2, n / 2),
                &format!("run-{n}.csv"),
            )
        })
        .collect();
    let direct = map_png(
        &["map", "--size", "8", "--duration", "3", "--bare"],
        "direct.png",
    );
    let mut join: Vec<&str> = vec!["map", "--join"];
    join.extend(tiles.iter().map(String::as_str));
    let joined = map_png(&[&join[..], &["--bare"]].concat(), "joined.png");
    assert_eq!(joined, direct);
    let first = std::fs::read_to_string(&tiles[0]).expect("a tile");
    assert!(
        first.starts_with(
            "# twolinks map quantity=flip size=8 duration_secs=3.0 gravity=0.0,-9.8 tile=0,0,2 params={"
        ),
        "{first}"
    );

    let other_duration = tile_file("8", "2", "1,1,2", "run-other.csv");
    let other_size = tile_file("10", "3", "1,1,2", "run-size.csv");
    let other_gravity = {
        let path = temp("run-gravity.csv");
        let text = path.to_str().expect("UTF-8").to_owned();
        let output = twolinks(&[
            "map",
            "--size",
            "8",
            "--duration",
            "3",
            "--gravity",
            "0,-3.7",
            "--tile",
            "1,1,2",
            "--format",
            "csv",
            "--out",
            &text,
        ]);
        assert_eq!(output.status.code(), Some(0));
        text
    };
    for (odd, words) in [
        (
            &other_duration,
            "from another run: duration_secs=2.0, not 3.0",
        ),
        (&other_size, "a tile of a 10x10 map, not 8x8"),
        (
            &other_gravity,
            "from another run: gravity=0.0,-3.7, not 0.0,-9.8",
        ),
    ] {
        let args: Vec<&str> = [
            "map", "--join", &tiles[0], &tiles[1], &tiles[2], odd, "--out", "x.png",
        ]
        .to_vec();
        let output = twolinks(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with(&format!("twolinks: --join {odd}: {words}")),
            "{stderr}"
        );
    }
    for path in tiles
        .iter()
        .chain([&other_duration, &other_size, &other_gravity])
    {
        let _ = std::fs::remove_file(path);
    }
}

#[test]
fn a_tile_of_a_map_beyond_one_job_is_computed() {
    // 8192² is past one job's 4096², but its tile of 16×16 is 512².
    let path = tile_file("8192", "0.001", "15,0,16", "big-tile.csv");
    let text = std::fs::read_to_string(&path).expect("written");
    let _ = std::fs::remove_file(&path);
    let mut lines = text.lines();
    assert!(
        lines
            .next()
            .is_some_and(|l| l.starts_with("# twolinks map quantity=flip size=8192 "))
    );
    assert_eq!(lines.next(), Some("i,j,theta_a0,theta_b0,flip_time"));
    assert_eq!(lines.clone().count(), 512 * 512);
    assert!(
        lines.next().is_some_and(|l| l.starts_with("7680,0,")),
        "{text:.200}"
    );
}

#[test]
fn the_tile_pyramid_holds_the_map_at_its_deepest_zoom_and_halves_it_above() {
    let run = ["map", "--size", "300", "--duration", "0.05"];
    let (_, _, bare) = map_png(&[&run[..], &["--bare"]].concat(), "pyramid-bare.png");
    let dir = temp("pyramid");
    let output = twolinks(
        &[
            &run[..],
            &["--format", "tiles", "--out", dir.to_str().expect("UTF-8")],
        ]
        .concat(),
    );
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let rgba = |path: PathBuf| {
        let file = std::fs::File::open(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut reader = png::Decoder::new(std::io::BufReader::new(file))
            .read_info()
            .expect("a PNG");
        let mut bytes = vec![0; reader.output_buffer_size().expect("a size")];
        let info = reader.next_frame(&mut bytes).expect("a frame");
        assert_eq!(
            (info.width, info.height, info.color_type),
            (256, 256, png::ColorType::Rgba)
        );
        bytes
    };
    // 300 cells: zoom 1 is 2×2 tiles of one cell a pixel, zoom 0 one tile of the map halved.
    for (x, y) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
        let tile = rgba(dir.join(format!("1/{x}/{y}.png")));
        for (tx, ty) in [(0, 0), (43, 255), (255, 17)] {
            let (mx, my) = (256 * x + tx, 256 * y + ty);
            let pixel = &tile[4 * (256 * ty + tx)..4 * (256 * ty + tx) + 4];
            if mx < 300 && my < 300 {
                assert_eq!(
                    pixel[..3],
                    bare[300 * my + mx],
                    "tile 1/{x}/{y} at ({tx}, {ty})"
                );
                assert_eq!(pixel[3], 255);
            } else {
                assert_eq!(
                    pixel[3], 0,
                    "outside the map, tile 1/{x}/{y} at ({tx}, {ty})"
                );
            }
        }
    }
    let top = rgba(dir.join("0/0/0.png"));
    assert_eq!(top[3], 255);
    assert_eq!(top[4 * (256 * 200 + 200) + 3], 0, "beyond the halved map");
    assert!(dir.join("legend.png").is_file() && dir.join("tiles.json").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Rows of the title: those above the first frame (the map's and the bar's tops) holding
/// text's ink, a pixel more than half way from the background to the light grey text.
fn title_ink_rows(image: &(usize, usize, Vec<[u8; 3]>)) -> usize {
    let (width, _, pixels) = image;
    let background = pixels[0];
    let rows: Vec<&[[u8; 3]]> = pixels.chunks_exact(*width).collect();
    let first_frame = rows
        .iter()
        .position(|row| row.contains(&FIGURE_FRAME_SRGB))
        .expect("a framed map");
    let inked = |p: &[u8; 3]| {
        p.iter()
            .zip(background)
            .zip(FIGURE_INK_SRGB)
            .all(|((&c, b), i)| u16::from(c) * 2 > u16::from(b) + u16::from(i))
    };
    rows[..first_frame]
        .iter()
        .filter(|row| row.iter().any(inked))
        .count()
}

#[test]
fn the_title_is_as_large_a_share_of_a_big_map_as_of_a_small_one() {
    let mut shares = Vec::new();
    for size in [256_usize, 2048] {
        let side = size.to_string();
        let picture = map_png(
            &["map", "--size", &side, "--duration", "0.01"],
            &format!("title-{size}.png"),
        );
        let ink = title_ink_rows(&picture);
        #[allow(clippy::cast_precision_loss)]
        let share = ink as f64 / size as f64;
        eprintln!("{size}²: the title is {ink} px tall, {share:.4} of the side");
        assert!(ink >= 10, "{size}²: the title is {ink} px tall");
        assert!(
            share >= 0.01,
            "{size}²: the title is {share:.4} of the side"
        );
        shares.push(share);
    }
    // The small map's text is at its floor, so it is the larger share.
    assert!(shares[0] >= shares[1], "{shares:?}");
}

#[test]
fn the_svg_is_the_png_figure_as_vector_graphics_with_the_map_inside() {
    use base64::Engine;
    let run = ["map", "--size", "40", "--duration", "2"];
    let (_, _, bare) = map_png(&[&run[..], &["--bare"]].concat(), "svg-bare.png");
    let (width, height, _) = map_png(&run, "svg-twin.png");
    let out = temp("figure.svg");
    let mut args = run.to_vec();
    args.extend(["--format", "svg", "--out", out.to_str().expect("UTF-8")]);
    twolinks_ok(&args);
    let svg = std::fs::read_to_string(&out).expect("the SVG was written");
    let _ = std::fs::remove_file(&out);
    assert!(
        svg.starts_with(&format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\""
        )),
        "{svg:.200}"
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    // The labels are text, with their symbols.
    for words in [
        ">first flip time, T = 2 s, g = (0, −9.8) m/s²</text>",
        ">θa from down (°)</text>",
        ">θb from down (°)</text>",
        ">−180</text>",
        ">10τ</text>",
        ">2 s</text>",
        ">never (energy bound)</text>",
    ] {
        assert!(svg.contains(words), "{words} is not in the SVG");
    }
    assert!(svg.contains("rotate(-90 "), "θb's title reads upwards");
    // The map inside is the bare PNG, pixel for pixel.
    let data = svg
        .split("href=\"data:image/png;base64,")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .expect("the map as a PNG data URL");
    let png_bytes = base64::engine::general_purpose::STANDARD
        .decode(data)
        .expect("base64");
    let inner = temp("svg-inner.png");
    std::fs::write(&inner, png_bytes).expect("written");
    let (w, h, pixels) = decode_png(&inner);
    let _ = std::fs::remove_file(&inner);
    assert_eq!((w, h), (40, 40));
    assert_eq!(pixels, bare);
}

/// One Lyapunov CSV line: `(i, j, flip time, λ_T)`.
type LyapunovRow = (usize, usize, Option<f64>, f64);

/// Runs `twolinks map ARGS --quantity lyapunov --format csv` into `name`; returns its first
/// line and its pixels.
fn lyapunov_csv(args: &[&str], name: &str) -> (String, Vec<LyapunovRow>) {
    let path = temp(name);
    let mut all = args.to_vec();
    all.extend(["--quantity", "lyapunov", "--format", "csv", "--out"]);
    all.push(path.to_str().expect("UTF-8"));
    twolinks_ok(&all);
    let text = std::fs::read_to_string(&path).expect("the CSV was written");
    let _ = std::fs::remove_file(&path);
    let mut lines = text.lines();
    let first = lines.next().expect("a first line").to_owned();
    let rows = lines
        .filter(|line| !line.starts_with('i'))
        .map(|line| {
            let fields: Vec<&str> = line.split(',').collect();
            assert_eq!(fields.len(), 6, "{line}");
            let flip = (!fields[4].is_empty()).then(|| fields[4].parse().expect("a time"));
            (
                fields[0].parse().expect("i"),
                fields[1].parse().expect("j"),
                flip,
                fields[5].parse().expect("λ_T"),
            )
        })
        .collect();
    (first, rows)
}

#[test]
fn a_lyapunov_map_has_the_lambda_column_beside_the_flip_times_and_sane_values() {
    let args = ["map", "--size", "9", "--duration", "5"];
    let (header, rows) = lyapunov_csv(&args, "lyapunov.csv");
    assert_eq!(header, "i,j,theta_a0,theta_b0,flip_time,lyapunov_per_s");
    assert_eq!(rows.len(), 81);
    // The flip times are the flip map's, to the bit: the tangent leaves the states alone.
    let (_, flips) = map_csv(&args, "flips-beside-lyapunov.csv");
    for ((i, j, flip, lambda), (fi, fj, .., flip_map)) in rows.iter().zip(&flips) {
        assert_eq!((i, j), (fi, fj));
        assert_eq!(flip, flip_map, "({i}, {j})");
        assert!(
            lambda.is_finite() && (-1.0..20.0).contains(lambda),
            "({i}, {j}): {lambda}"
        );
    }
    // The middle pixel hangs straight down; the flipping ones are chaotic.
    let middle = rows
        .iter()
        .find(|r| (r.0, r.1) == (4, 4))
        .expect("the middle");
    assert!(middle.3 < 0.5, "λ_T at rest: {}", middle.3);
    let flipping: Vec<f64> = rows.iter().filter(|r| r.2.is_some()).map(|r| r.3).collect();
    let median = {
        let mut sorted = flipping.clone();
        sorted.sort_by(f64::total_cmp);
        sorted[sorted.len() / 2]
    };
    assert!(
        median > 1.0,
        "the flipping pixels' median λ_T is {median} s⁻¹"
    );
}

#[test]
fn lyapunov_tiles_join_into_the_whole_map_and_a_flip_tile_is_refused() {
    let args = ["map", "--size", "6", "--duration", "1"];
    let (_, whole) = lyapunov_csv(&args, "lyapunov-whole.csv");
    let mut tiles = Vec::new();
    for n in 0..4 {
        let tile = format!("{},{},2", n % 2, n / 2);
        let name = format!("lyapunov-tile-{n}.csv");
        let path = temp(&name);
        let mut all = args.to_vec();
        all.extend(["--tile", &tile, "--quantity", "lyapunov", "--format", "csv"]);
        all.extend(["--out", path.to_str().expect("UTF-8")]);
        twolinks_ok(&all);
        let text = std::fs::read_to_string(&path).expect("the tile");
        assert!(
            text.starts_with("# twolinks map quantity=lyapunov size=6 "),
            "{text}"
        );
        tiles.push(path.to_str().expect("UTF-8").to_owned());
    }
    let joined = temp("lyapunov-joined.csv");
    let mut join = vec!["map", "--join"];
    join.extend(tiles.iter().map(String::as_str));
    join.extend(["--format", "csv", "--out", joined.to_str().expect("UTF-8")]);
    twolinks_ok(&join);
    let text = std::fs::read_to_string(&joined).expect("joined");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("i,j,theta_a0,theta_b0,flip_time,lyapunov_per_s")
    );
    let joined_lambdas: Vec<f64> = lines
        .map(|line| line.rsplit(',').next().expect("λ").parse().expect("λ"))
        .collect();
    let whole_lambdas: Vec<f64> = whole.iter().map(|r| r.3).collect();
    assert_eq!(joined_lambdas, whole_lambdas);
    // A flip map's tile in the place of one of them.
    let flip_tile = tile_file("6", "1", "1,1,2", "flip-among-lyapunov.csv");
    let mut mixed = vec!["map", "--join"];
    mixed.extend(tiles[..3].iter().map(String::as_str));
    mixed.extend([flip_tile.as_str(), "--format", "csv", "--out", "x.csv"]);
    let output = twolinks(&mixed);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with(&format!(
            "twolinks: --join {flip_tile}: a tile of a flip map, not lyapunov"
        )),
        "{stderr}"
    );
    for path in tiles.iter().map(String::as_str).chain([flip_tile.as_str()]) {
        let _ = std::fs::remove_file(path);
    }
    let _ = std::fs::remove_file(joined);
}

#[test]
fn the_lyapunov_png_is_coloured_by_lambda_and_titled_so() {
    let args = ["map", "--size", "8", "--duration", "2"];
    let (_, rows) = lyapunov_csv(&args, "lyapunov-colours.csv");
    let mut bare = args.to_vec();
    bare.extend(["--quantity", "lyapunov", "--bare"]);
    let (width, height, pixels) = map_png(&bare, "lyapunov-bare.png");
    assert_eq!((width, height), (8, 8));
    let model = Model::new(Params::SEED).expect("seed");
    let tau = twolinks_core::lyapunov::time_unit_secs(&model);
    let top = twolinks_colour::LYAPUNOV_TOP_PER_SWING / tau;
    for (i, j, _, lambda) in rows {
        let expected = twolinks_colour::lyapunov_srgb8(Some(lambda), top);
        assert_eq!(pixels[(7 - j) * 8 + i], expected, "({i}, {j})");
    }
    let svg = temp("lyapunov.svg");
    let mut figure = args.to_vec();
    figure.extend([
        "--quantity",
        "lyapunov",
        "--format",
        "svg",
        "--out",
        svg.to_str().expect("UTF-8"),
    ]);
    twolinks_ok(&figure);
    let text = std::fs::read_to_string(&svg).expect("the SVG");
    let _ = std::fs::remove_file(&svg);
    assert!(
        text.contains("finite-time Lyapunov exponent, T = 2 s, g = (0, −9.8) m/s²"),
        "the title"
    );
    assert!(text.contains(" s⁻¹</text>") && text.contains("/τ</text>"));
}
