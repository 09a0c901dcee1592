//! `twolinks chaos-by-energy` end to end: the CSV's lines and columns against the core, the
//! curve's shape for the seed's links (no chaos at the bottom of the well, mostly chaos
//! between the flip energies), the PNG, the SVG, and bad input named by its flag.

mod common;

use common::{temp, twolinks, written};
use twolinks_core::chaos_by_energy::{ChaosSettings, chaos_at_energy, energy_marks};
use twolinks_core::{Model, Params};

/// Runs the command to a CSV and returns its `#` lines, header and rows.
fn csv(args: &[&str], name: &str) -> (Vec<String>, String, Vec<Vec<f64>>) {
    let out = temp(name);
    let path = out.to_str().expect("UTF-8 temp path");
    let mut all = vec!["chaos-by-energy"];
    all.extend(args);
    all.extend(["--format", "csv", "--out", path]);
    let output = twolinks(&all);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let summary = String::from_utf8_lossy(&output.stdout);
    assert!(summary.contains("energies x"), "{summary}");
    let text = std::fs::read_to_string(&out).expect("the CSV was written");
    let _ = std::fs::remove_file(&out);
    let comments: Vec<String> = text
        .lines()
        .take_while(|line| line.starts_with('#'))
        .map(str::to_owned)
        .collect();
    let mut lines = text.lines().skip(comments.len());
    let header = lines.next().expect("a header").to_owned();
    let rows = lines
        .map(|line| {
            line.split(',')
                .map(|field| field.parse().expect("a number"))
                .collect()
        })
        .collect();
    (comments, header, rows)
}

#[test]
fn the_csv_has_a_row_per_energy_in_the_cores_numbers_with_the_marks_above() {
    let (comments, header, rows) = csv(
        &[
            "--energies",
            "-0.3675:0.2:3",
            "--samples",
            "24",
            "--duration",
            "5",
        ],
        "columns.csv",
    );
    assert_eq!(
        header,
        "energy_j,samples,chaotic,chaotic_fraction,standard_error,mean_lyapunov_per_s"
    );
    assert_eq!(comments.len(), 2, "{comments:?}");
    assert!(
        comments[0].contains("samples=24 duration_s=5"),
        "{comments:?}"
    );
    assert!(
        comments[1].starts_with("# marks_j: minimum=-0.367")
            && comments[1].contains("outer_flip=-0.2205"),
        "{comments:?}"
    );
    assert_eq!(rows.len(), 3);
    for (row, energy_j) in rows.iter().zip([-0.3675, -0.08375, 0.2]) {
        assert!((row[0] - energy_j).abs() < 1e-15, "{rows:?}");
    }
    let model = Model::new(Params::SEED).expect("valid");
    for row in &rows {
        assert_eq!(row.len(), 6);
        assert_eq!(row[1], 24.0);
        let core = chaos_at_energy(&model, row[0], &ChaosSettings::new(24, 5.0)).expect("runs");
        #[allow(clippy::cast_precision_loss)]
        let chaotic = core.chaotic as f64;
        assert_eq!(row[2], chaotic);
        assert_eq!(row[3], core.chaotic_fraction);
        assert_eq!(row[4], core.standard_error);
        assert_eq!(row[5], core.mean_lyapunov_per_sec);
    }
}

#[test]
fn the_seeds_links_are_regular_at_the_bottom_and_mostly_chaotic_between_the_flip_energies() {
    let marks = energy_marks(&Model::new(Params::SEED).expect("valid")).expect("gravity");
    // From just above the minimum to between V_B and V_A.
    let grid = format!("{}:0:2", marks.minimum_j + 0.01);
    let (_, _, rows) = csv(
        &["--energies", &grid, "--samples", "48", "--duration", "20"],
        "shape.csv",
    );
    assert_eq!(rows[0][3], 0.0, "{rows:?}");
    assert!(rows[1][3] > 0.5, "{rows:?}");
}

/// A run small enough for a figure's test.
const SMALL_RUN: [&str; 7] = [
    "chaos-by-energy",
    "--energies",
    "-0.36:0.5:4",
    "--samples",
    "8",
    "--duration",
    "2",
];

#[test]
fn the_png_is_a_figure_of_the_plots_size() {
    let (_, out) = written(&SMALL_RUN, "plot.png");
    let file = std::fs::File::open(&out).expect("the PNG was written");
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let reader = decoder.read_info().expect("a PNG");
    let info = reader.info();
    assert!(info.width >= 800 && info.height >= 500, "{info:?}");
    let _ = std::fs::remove_file(&out);
}

#[test]
fn the_svg_is_the_figure_with_its_words_as_text() {
    let mut args = SMALL_RUN.to_vec();
    args.extend(["--format", "svg"]);
    let (_, out) = written(&args, "plot.svg");
    let svg = std::fs::read_to_string(&out).expect("the SVG was written");
    let _ = std::fs::remove_file(&out);
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1200\" height=\"800\""),
        "{svg:.200}"
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    for words in [
        ">Chaotic share of the energy surface, g = (0, −9.8) m/s²: λ_T &gt; ",
        "kg·m², I_b 5e−6 kg·m², x_a 0.1 m, x_b 0.075 m, x_p 0.2 m</text>",
        ">energy (J)</text>",
        ">chaotic fraction</text>",
        ">0.2</text>",
        ">0</text>",
        ">minimum: the rest pose</text>",
        ">outer link B can first flip</text>",
        ">inner link A can first flip</text>",
        ">maximum: both links up</text>",
        ">energies where the well changes</text>",
    ] {
        assert!(svg.contains(words), "{words} is not in the SVG");
    }
    assert!(
        svg.contains("rotate(-90 "),
        "the fraction's title reads upwards"
    );
    assert_eq!(
        svg.matches("<text ").count(),
        svg.matches("</text>").count()
    );
    // The band, translucent under the curve, and the curve through every energy.
    assert!(svg.contains("fill-opacity=\"0.349\""), "the band");
}

/// Runs the command with `args`, which must fail with exit 2 and one line naming `flag`.
fn refused(args: &[&str], flag: &str, reason: &str) {
    let out = temp("refused.csv");
    let path = out.to_str().expect("UTF-8 temp path");
    let mut all = vec!["chaos-by-energy"];
    all.extend(args);
    all.extend(["--out", path]);
    let output = twolinks(&all);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with(&format!("twolinks: {flag}")),
        "{args:?}: {stderr}"
    );
    assert!(stderr.contains(reason), "{args:?}: {stderr}");
    assert!(!out.exists(), "nothing is written for bad input");
}

#[test]
fn bad_input_is_refused_in_one_line_naming_the_flag() {
    let rest = ["--samples", "4", "--duration", "1"];
    fn with(energies: &'static str) -> Vec<&'static str> {
        let mut args = vec!["--energies", energies];
        args.extend(["--samples", "4", "--duration", "1"]);
        args
    }
    refused(&with("0.5:0.1:4"), "--energies", "A must be below B");
    refused(&with("0.1:0.1:4"), "--energies", "A must be below B");
    refused(
        &with("-0.3:0.1:1"),
        "--energies",
        "N must be a whole number",
    );
    refused(&with("-0.3:0.1"), "--energies", "expected A:B:N");
    refused(&with("x:0.1:4"), "--energies", "`x` is not a number");
    refused(
        &with("-1:0.1:4"),
        "--energies",
        "below the potential's minimum",
    );
    refused(
        &["--energies", "-0.3:0.1:4", "--duration", "1"],
        "--samples",
        "required",
    );
    refused(
        &[
            "--energies",
            "-0.3:0.1:4",
            "--samples",
            "0",
            "--duration",
            "1",
        ],
        "--samples",
        "whole number from 1",
    );
    refused(
        &["--energies", "-0.3:0.1:4", "--samples", "4"],
        "--duration",
        "required",
    );
    refused(&rest, "--energies", "required");
    let mut negative_threshold = with("-0.3:0.1:4");
    negative_threshold.extend(["--threshold", "-1"]);
    refused(&negative_threshold, "--threshold", "must be > 0");
    let mut weightless = with("-0.3:0.1:4");
    weightless.extend(["--gravity", "0,0"]);
    refused(&weightless, "--gravity", "gravity must not be zero");
}
