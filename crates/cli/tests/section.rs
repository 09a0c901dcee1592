//! `twolinks section` end to end: the CSV's columns and its points on the energy, a point
//! re-integrated from its (θb, p_b) alone meeting the next, λ_T low near the least energy and
//! high past the flip energy, the PNG, the SVG, and bad input.

mod common;

use common::{temp, twolinks, written};
use twolinks_core::section::{SECTION_TOLERANCES, Section, SectionPoint};
use twolinks_core::{Model, Params};

/// The run both figure tests draw: six orbits of a hundred crossings at −0.15 J.
const FIGURE_RUN: [&str; 7] = [
    "section",
    "--energy",
    "-0.15",
    "--orbits",
    "6",
    "--crossings",
    "100",
];

/// One CSV row: orbit, crossing, t, θb, p_b, E, λ_T.
#[derive(Clone, Copy, Debug)]
struct Row {
    orbit: usize,
    crossing: usize,
    t_secs: f64,
    theta_b_rad: f64,
    p_b: f64,
    energy_j: f64,
    lyapunov_per_s: f64,
}

fn section_csv(args: &[&str], name: &str) -> Vec<Row> {
    let out = temp(name);
    let path = out.to_str().expect("UTF-8 temp path");
    let mut all = vec!["section"];
    all.extend(args);
    all.extend(["--format", "csv", "--out", path]);
    let output = twolinks(&all);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = std::fs::read_to_string(&out).expect("the section was written");
    let _ = std::fs::remove_file(&out);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("orbit,crossing,t_secs,theta_b_rad,p_b,energy_j,lyapunov_per_s")
    );
    lines
        .map(|line| {
            let v: Vec<&str> = line.split(',').collect();
            let n = |i: usize| v[i].parse::<f64>().expect("a number");
            Row {
                orbit: v[0].parse().expect("an orbit"),
                crossing: v[1].parse().expect("a crossing"),
                t_secs: n(2),
                theta_b_rad: n(3),
                p_b: n(4),
                energy_j: n(5),
                lyapunov_per_s: n(6),
            }
        })
        .collect()
}

/// The seed's well depth, G·(q_a + q_b), J: what energy errors are measured against.
const WELL_DEPTH_J: f64 = 9.8 * (0.03 + 0.0075);

#[test]
fn every_point_is_at_the_energy_numbered_by_orbit_and_crossing() {
    let rows = section_csv(
        &["--energy", "-0.1", "--orbits", "4", "--crossings", "30"],
        "energy.csv",
    );
    assert_eq!(rows.len(), 4 * 30);
    for (index, row) in rows.iter().enumerate() {
        assert_eq!((row.orbit, row.crossing), (index / 30, index % 30 + 1));
        assert!((row.energy_j + 0.1).abs() / WELL_DEPTH_J < 1e-9, "{row:?}");
        assert!(row.theta_b_rad > -std::f64::consts::PI && row.theta_b_rad <= std::f64::consts::PI);
        assert_eq!(row.lyapunov_per_s, rows[row.orbit * 30].lyapunov_per_s);
    }
}

#[test]
fn a_point_rebuilt_from_its_row_alone_returns_at_the_next_row() {
    let rows = section_csv(
        &["--energy", "-0.1", "--orbits", "2", "--crossings", "10"],
        "rebuilt.csv",
    );
    let section = Section::new(&Model::new(Params::SEED).expect("valid"), -0.1).expect("valid");
    for pair in rows.windows(2).filter(|p| p[0].orbit == p[1].orbit) {
        let point = SectionPoint {
            theta_b_rad: pair[0].theta_b_rad,
            p_b: pair[0].p_b,
        };
        // ωa, ωb rebuilt from E: the start is off by the energy's error (~1e-11) and its steps
        // differ; one return (under a second at λ ≈ 2.5 s⁻¹) grows that a few hundred times.
        let state = section.state_at(point).expect("a row is on the section");
        assert!(state[2] > 0.0);
        let next = section
            .orbit(point, 1, 100.0, SECTION_TOLERANCES)
            .expect("the orbit runs")
            .crossings[0];
        assert!((next.t_secs - (pair[1].t_secs - pair[0].t_secs)).abs() < 1e-7);
        assert!(
            (next.point.theta_b_rad - pair[1].theta_b_rad).abs() < 1e-7,
            "{pair:?}"
        );
        assert!((next.point.p_b - pair[1].p_b).abs() < 1e-9);
    }
}

#[test]
fn near_the_least_energy_orbits_are_regular_and_past_the_flip_energy_chaotic() {
    let low = section_csv(
        &["--energy", "-0.35", "--orbits", "4", "--crossings", "150"],
        "low.csv",
    );
    for row in low.iter().filter(|r| r.crossing == 150) {
        // λ_T of a regular orbit falls as ln(T)/T.
        assert!(
            row.lyapunov_per_s < 2.0 * row.t_secs.ln() / row.t_secs,
            "{row:?}"
        );
    }
    let high = section_csv(
        &["--energy", "0", "--orbits", "6", "--crossings", "150"],
        "high.csv",
    );
    let chaotic = high
        .iter()
        .filter(|r| r.crossing == 1 && r.lyapunov_per_s > 1.0)
        .count();
    assert!(chaotic >= 3, "{chaotic} of 6 orbits with λ_T > 1 s⁻¹");
}

#[test]
fn the_png_is_a_figure_with_points_in_the_lyapunov_colours() {
    let (output, out) = written(&FIGURE_RUN, "section.png");
    let summary = String::from_utf8_lossy(&output.stdout);
    assert!(
        summary.starts_with("6 orbits, 600 crossings at E = -0.15 J"),
        "{summary}"
    );
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&out).expect("the PNG was written"),
    ));
    let mut reader = decoder.read_info().expect("a PNG");
    let mut pixels = vec![0; reader.output_buffer_size().expect("a size")];
    let info = reader.next_frame(&mut pixels).expect("its pixels");
    let _ = std::fs::remove_file(&out);
    assert!(
        info.width > 900 && info.height > 900,
        "{}x{}",
        info.width,
        info.height
    );
    let colours: std::collections::HashSet<[u8; 3]> =
        pixels.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    // The figure's ground, its ink, the plot's light ground and points off the viridis map.
    for colour in [
        twolinks_colour::FIGURE_BACKGROUND_SRGB,
        twolinks_colour::FIGURE_INK_SRGB,
    ] {
        assert!(colours.contains(&colour), "{colour:?}");
    }
    assert!(colours.contains(&twolinks_colour::SECTION_GROUND_SRGB));
    let viridis: Vec<[u8; 3]> = (0..=64)
        .map(|k| twolinks_colour::to_srgb8(twolinks_colour::viridis(k as f32 / 64.0)))
        .collect();
    assert!(colours.iter().filter(|c| viridis.contains(c)).count() > 3);
}

#[test]
fn the_svg_is_the_pngs_figure_with_its_words_as_text_and_every_point_a_circle() {
    let mut figures = Vec::new();
    for (format, name) in [("png", "twin.png"), ("svg", "section.svg")] {
        let mut args = FIGURE_RUN.to_vec();
        args.extend(["--format", format]);
        let (_, out) = written(&args, name);
        figures.push(std::fs::read(&out).expect("written"));
        let _ = std::fs::remove_file(&out);
    }
    let info = png::Decoder::new(std::io::Cursor::new(&figures[0]))
        .read_info()
        .expect("a PNG")
        .info()
        .clone();
    let svg = String::from_utf8(figures[1].clone()).expect("UTF-8");
    assert!(
        svg.starts_with(&format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\"",
            info.width, info.height
        )),
        "{svg:.200}"
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    for words in [
        ">Poincaré section at E = −0.15 J, the seed's links</text>",
        "(θa = down, ωa &gt; 0); 6 orbits, up to 100 passes each, g = (0, −9.8) m/s²</text>",
        ">θb from down (°)</text>",
        ">p_b (J·s)</text>",
        ">0 s⁻¹</text>",
        ">λ_T of the point's orbit (finite-time Lyapunov exponent)</text>",
    ] {
        assert!(svg.contains(words), "{words} is not in the SVG");
    }
    assert!(
        svg.contains(">−") && svg.contains("</text>"),
        "negative ticks with a minus sign"
    );
    assert!(svg.contains("rotate(-90 "), "p_b's title reads upwards");
    assert_eq!(
        svg.matches("<text ").count(),
        svg.matches("</text>").count()
    );
    // The PNG's 600 points, each a circle.
    assert_eq!(svg.matches("<circle ").count(), 600);
}

#[test]
fn bad_input_is_one_line_naming_the_flag() {
    let out = temp("bad.csv");
    let path = out.to_str().expect("UTF-8 temp path");
    for (args, expected) in [
        (
            vec!["--energy", "-1", "--out", path],
            "twolinks: --energy: must be above -0.3675 J, the least energy at which link A passes through down (got -1 J)",
        ),
        (
            vec!["--energy", "nan", "--out", path],
            "twolinks: --energy: must be a finite number (got nan)",
        ),
        (
            vec!["--energy", "0", "--orbits", "0", "--out", path],
            "twolinks: --orbits: must be a whole number from 1 to 10000 (got 0)",
        ),
        (
            vec!["--energy", "0", "--crossings", "x", "--out", path],
            "twolinks: --crossings: must be a whole number from 1 to 100000 (got x)",
        ),
        (
            vec!["--energy", "0", "--max-duration", "-3", "--out", path],
            "twolinks: --max-duration: must be > 0 (got -3)",
        ),
        (
            vec!["--out", path],
            "twolinks: --energy: required (the orbits' energy, J)",
        ),
        (
            vec!["--energy", "0"],
            "twolinks: --out: required (the file to write)",
        ),
        (
            vec!["--energy", "0", "--format", "gif", "--out", path],
            "twolinks: --format: expected png, svg or csv (got gif)",
        ),
    ] {
        let mut all = vec!["section"];
        all.extend(&args);
        let output = twolinks(&all);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert_eq!(
            String::from_utf8_lossy(&output.stderr),
            format!("{expected}\n")
        );
        assert!(!out.exists(), "{args:?} wrote a file");
    }
}
