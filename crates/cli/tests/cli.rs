//! End-to-end tests of the `twolinks` binary: what a user sees on stdout, stderr and in the
//! exit status when running `simulate`, `bench` and `--help`, with good and with bad input.
//!
//! Only the built binary is exercised (through `std::process::Command`); no library code of
//! the CLI is called directly. Nothing here measures time.

mod common;

use common::twolinks;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The CSV header `simulate` must print, in this exact order.
const HEADER: &str = "t,theta_a,theta_b,omega_a,omega_b,energy,xa_end,ya_end,xb_end,yb_end";

/// The columns of [`HEADER`], also the JSON keys of each sample.
const COLUMNS: [&str; 10] = [
    "t", "theta_a", "theta_b", "omega_a", "omega_b", "energy", "xa_end", "ya_end", "xb_end",
    "yb_end",
];

/// 44° in radians as Rust's shortest round-trip form prints it (the seed's initial angles).
const SEED_ANGLE_TEXT: &str = "0.767944870877505";

/// Runs the binary with `args` and returns what it did.
/// Runs the binary, requires exit status 0 and an empty stderr, and returns stdout.
fn twolinks_ok(args: &[&str]) -> String {
    let output = twolinks(args);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        output.status.code(),
        Some(0),
        "twolinks {args:?} failed; stderr:\n{stderr}"
    );
    assert!(
        stderr.is_empty(),
        "twolinks {args:?} succeeded but wrote to stderr:\n{stderr}"
    );
    String::from_utf8(output.stdout).expect("stdout is UTF-8")
}

/// A file under the system temp dir, unique to this process and call, removed when dropped.
struct TempFile(PathBuf);

impl TempFile {
    fn with_contents(contents: &str) -> Self {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        // The name holds no parameter name, so a message naming the file cannot name a field by accident.
        let path =
            std::env::temp_dir().join(format!("twolinks-cli-test-{}-{n}.json", std::process::id()));
        std::fs::write(&path, contents).expect("the temp file can be written");
        Self(path)
    }

    fn path(&self) -> &str {
        self.0.to_str().expect("the temp path is UTF-8")
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// One CSV data row: the text of each field and its value.
struct Row {
    texts: Vec<String>,
    values: [f64; 10],
}

/// Parses `simulate`'s CSV, checking the header, the field count and that every field is an
/// `f64` whose `{:?}` form is the text itself (shortest round-trip formatting).
fn parse_csv(text: &str) -> Vec<Row> {
    assert!(text.ends_with('\n'), "the CSV ends with a newline");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HEADER), "CSV header");
    lines
        .enumerate()
        .map(|(line_index, line)| {
            let texts: Vec<String> = line.split(',').map(str::to_owned).collect();
            assert_eq!(texts.len(), 10, "row {line_index} has 10 fields: {line}");
            let mut values = [0.0; 10];
            for ((slot, field), column) in values.iter_mut().zip(&texts).zip(COLUMNS) {
                let value: f64 = field.parse().unwrap_or_else(|_| {
                    panic!("row {line_index} {column}: `{field}` is not an f64")
                });
                assert!(
                    value.is_finite(),
                    "row {line_index} {column}: `{field}` is not finite"
                );
                assert_eq!(
                    format!("{value:?}"),
                    *field,
                    "row {line_index} {column}: `{field}` is not in shortest round-trip form"
                );
                *slot = value;
            }
            Row { texts, values }
        })
        .collect()
}

/// The value of `key` in a JSON object, as an `f64`.
fn number_at(value: &serde_json::Value, key: &str) -> f64 {
    value
        .get(key)
        .and_then(serde_json::Value::as_f64)
        .unwrap_or_else(|| panic!("`{key}` is a number in {value}"))
}

/// The numbers of every sample in `simulate --format json`'s output, read from the JSON text
/// itself with `str::parse::<f64>` (correctly rounded), so that comparisons with the CSV are
/// exact whatever precision serde_json's own float parser has. Relies on the compact form the
/// CLI prints: `"samples":[{"t":0.0,"theta_a":…},…]` with the keys in [`COLUMNS`] order.
fn json_sample_numbers(text: &str) -> Vec<[f64; 10]> {
    let start = text
        .find("\"samples\":[")
        .expect("the JSON has a samples array")
        + "\"samples\":[".len();
    let end = start + text[start..].find(']').expect("the samples array ends");
    let body = &text[start..end];
    let body = body
        .strip_prefix('{')
        .and_then(|b| b.strip_suffix('}'))
        .expect("samples are objects");
    body.split("},{")
        .enumerate()
        .map(|(index, object)| {
            let pairs: Vec<&str> = object.split(',').collect();
            assert_eq!(pairs.len(), 10, "sample {index} has 10 keys: {object}");
            let mut values = [0.0; 10];
            for ((slot, pair), column) in values.iter_mut().zip(pairs).zip(COLUMNS) {
                let (key, number) = pair.split_once(':').expect("a key: value pair");
                assert_eq!(key, format!("\"{column}\""), "sample {index}: key order");
                *slot = number.parse().unwrap_or_else(|_| {
                    panic!("sample {index} {column}: `{number}` is not an f64")
                });
            }
            values
        })
        .collect()
}

/// Final (θa, θb) of a two-sample run with the extra `args`.
fn final_angles(args: &[&str]) -> (f64, f64) {
    let mut full = vec!["simulate", "--samples", "2"];
    full.extend_from_slice(args);
    let rows = parse_csv(&twolinks_ok(&full));
    assert_eq!(rows.len(), 2);
    (rows[1].values[1], rows[1].values[2])
}

#[test]
fn default_simulate_prints_the_seed_scenario_as_csv() {
    let rows = parse_csv(&twolinks_ok(&["simulate"]));
    assert_eq!(rows.len(), 101, "101 samples by default");

    let first = &rows[0];
    assert_eq!(first.values[0], 0.0, "first t is 0");
    assert_eq!(first.texts[1], SEED_ANGLE_TEXT, "theta_a starts at 44°");
    assert_eq!(first.texts[2], SEED_ANGLE_TEXT, "theta_b starts at 44°");
    assert_eq!(first.values[1], 44f64.to_radians());
    assert_eq!(first.values[2], 44f64.to_radians());
    assert_eq!(
        (first.values[3], first.values[4]),
        (0.0, 0.0),
        "the links start at rest"
    );

    let last = &rows[100];
    assert_eq!(last.values[0], 1.75, "last t is exactly the seed's 1.75 s");
    assert_eq!(last.texts[0], "1.75");

    for pair in rows.windows(2) {
        assert!(pair[1].values[0] > pair[0].values[0], "t increases");
    }

    let energy_0 = first.values[5];
    assert!(energy_0.abs() > 0.0);
    for (index, row) in rows.iter().enumerate() {
        let relative = (row.values[5] - energy_0).abs() / energy_0.abs();
        assert!(
            relative <= 1e-9,
            "energy at row {index} differs from the start by {relative:e} (relative)"
        );
    }
}

#[test]
fn json_has_the_same_numbers_as_csv() {
    let csv_rows = parse_csv(&twolinks_ok(&["simulate"]));
    let json_text = twolinks_ok(&["simulate", "--format", "json"]);
    let document: serde_json::Value =
        serde_json::from_str(&json_text).expect("the JSON output parses");
    let object = document.as_object().expect("the JSON output is an object");
    for key in ["method", "params", "state", "duration", "samples"] {
        assert!(
            object.contains_key(key),
            "the JSON output has `{key}`: {json_text:.300}"
        );
    }
    assert_eq!(document["method"], "dop853");
    assert_eq!(document["duration"].as_f64(), Some(1.75));
    let samples = document["samples"].as_array().expect("samples is an array");
    assert_eq!(samples.len(), csv_rows.len());
    for sample in samples {
        let keys: Vec<&str> = sample
            .as_object()
            .expect("a sample is an object")
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(keys, COLUMNS, "sample keys, in column order");
    }

    let json_rows = json_sample_numbers(&json_text);
    assert_eq!(json_rows.len(), csv_rows.len());
    for (index, (json_row, csv_row)) in json_rows.iter().zip(&csv_rows).enumerate() {
        for ((json_value, csv_value), column) in json_row.iter().zip(&csv_row.values).zip(COLUMNS) {
            assert_eq!(
                json_value.to_bits(),
                csv_value.to_bits(),
                "sample {index} {column}: {json_value} vs {csv_value}"
            );
        }
    }
}

#[test]
fn samples_duration_and_state_flags_shape_the_run() {
    let rows = parse_csv(&twolinks_ok(&[
        "simulate",
        "--samples",
        "2",
        "--duration",
        "0.5",
    ]));
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0].values[0], 0.0);
    assert_eq!(rows[1].values[0], 0.5);

    let rows = parse_csv(&twolinks_ok(&["simulate", "--state", "0.1,0.2,0.3,0.4"]));
    assert_eq!(rows.len(), 101);
    assert_eq!(&rows[0].values[1..5], &[0.1, 0.2, 0.3, 0.4]);
    assert_eq!(&rows[0].texts[1..5], &["0.1", "0.2", "0.3", "0.4"]);

    // `--flag=value` is the same as `--flag value`.
    let inline = twolinks_ok(&["simulate", "--samples=2", "--duration=0.5"]);
    assert_eq!(
        inline,
        twolinks_ok(&["simulate", "--samples", "2", "--duration", "0.5"])
    );
}

#[test]
fn partial_params_file_takes_the_seed_for_missing_keys() {
    let file = TempFile::with_contents(r#"{"l_b": 0.3, "g_x": 1.5}"#);
    let json_text = twolinks_ok(&["simulate", "--params", file.path(), "--format", "json"]);
    let document: serde_json::Value =
        serde_json::from_str(&json_text).expect("the JSON output parses");
    let params = &document["params"];
    let expected = [
        ("l_a", 0.2),
        ("l_b", 0.3),
        ("m_a", 0.1),
        ("m_b", 0.1),
        ("I_a", 5e-6),
        ("I_b", 5e-6),
        ("x_a", 0.1),
        ("x_b", 0.075),
        ("x_p", 0.2),
        ("g_x", 1.5),
        ("g_y", -9.8),
    ];
    assert_eq!(
        params.as_object().expect("params is an object").len(),
        expected.len(),
        "params: {params}"
    );
    for (key, value) in expected {
        assert_eq!(number_at(params, key), value, "params.{key}");
    }

    let changed = json_sample_numbers(&json_text);
    let default = json_sample_numbers(&twolinks_ok(&["simulate", "--format", "json"]));
    assert_eq!(changed.len(), default.len());
    assert_eq!(changed[0][1..5], default[0][1..5], "same initial state");
    let (changed_last, default_last) = (changed[changed.len() - 1], default[default.len() - 1]);
    assert_ne!(
        changed_last[1], default_last[1],
        "g_x changes where link A ends up"
    );
    assert_ne!(changed_last[8], default_last[8], "xb_end changes");
}

#[test]
fn all_methods_agree_on_the_seed_scenario() {
    let runs = [
        ("rk4", final_angles(&["--method", "rk4", "--dt", "1e-4"])),
        ("gl4", final_angles(&["--method", "gl4"])),
        ("dopri5", final_angles(&["--method", "dopri5"])),
        ("dop853", final_angles(&["--method", "dop853"])),
    ];
    for (name_a, (theta_a_1, theta_b_1)) in runs {
        for (name_b, (theta_a_2, theta_b_2)) in runs {
            let difference = (theta_a_1 - theta_a_2)
                .abs()
                .max((theta_b_1 - theta_b_2).abs());
            assert!(
                difference <= 1e-6,
                "{name_a} and {name_b} end {difference:e} rad apart"
            );
        }
    }
    // And the default method is dop853.
    assert_eq!(final_angles(&[]), runs[3].1);
}

/// What a bad-input case should do: exit 2, print nothing on stdout, one line on stderr that
/// names `name`. Returns a description of everything it did wrong (empty when it behaved).
fn bad_input_problems(args: &[&str], name: &str, strip_from_stderr: Option<&str>) -> Vec<String> {
    let output = twolinks(args);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    let mut problems = Vec::new();
    if output.status.code() != Some(2) {
        problems.push(format!(
            "exit status {:?}, expected 2",
            output.status.code()
        ));
    }
    if !stdout.is_empty() {
        problems.push(format!(
            "printed {} bytes on stdout: {:.200}",
            stdout.len(),
            stdout
        ));
    }
    let line_count = stderr.lines().count();
    if line_count != 1 || !stderr.ends_with('\n') || stderr.trim().is_empty() {
        problems.push(format!(
            "stderr should be exactly one line, got {line_count}: {stderr:?}"
        ));
    }
    if stderr.contains("panicked") {
        problems.push(format!("panicked: {stderr:?}"));
    }
    // The temp file's path is removed first, so only the message itself can name the field.
    let message = match strip_from_stderr {
        Some(path) => stderr.replace(path, "<FILE>"),
        None => stderr.to_string(),
    };
    if !message.contains(name) {
        problems.push(format!("stderr does not name `{name}`: {stderr:?}"));
    }
    problems
}

#[test]
fn bad_flags_exit_2_with_one_line_naming_the_flag() {
    let cases: &[(&[&str], &str)] = &[
        (&["simulate", "--duration", "-1"], "--duration"),
        (&["simulate", "--duration", "0"], "--duration"),
        (&["simulate", "--duration", "nan"], "--duration"),
        (&["simulate", "--duration", "abc"], "--duration"),
        (&["simulate", "--state", "1,2,3"], "--state"),
        (&["simulate", "--state", "1,x,0,0"], "--state"),
        (&["simulate", "--state", "1,2,3,inf"], "--state"),
        (&["simulate", "--method", "foo"], "--method"),
        (&["simulate", "--samples", "1"], "--samples"),
        (&["simulate", "--samples", "2.5"], "--samples"),
        (&["simulate", "--rtol", "0"], "--rtol"),
        (&["simulate", "--atol", "-1e-9"], "--atol"),
        (&["simulate", "--dt", "0", "--method", "rk4"], "--dt"),
        // dop853 (the default) is adaptive: --dt does not apply to it.
        (&["simulate", "--dt", "1e-3"], "--dt"),
        (&["simulate", "--method", "rk4", "--rtol", "1e-6"], "--rtol"),
        (&["simulate", "--format", "xml"], "--format"),
        (&["simulate", "--bogus"], "--bogus"),
        (
            &["simulate", "--duration", "1", "--duration", "2"],
            "--duration",
        ),
        (&["simulate", "--duration"], "--duration"),
        (
            &["simulate", "--params", "/definitely/missing.json"],
            "--params",
        ),
        (&["frobnicate"], "frobnicate"),
        (&[], "twolinks"),
    ];
    let mut failures = Vec::new();
    for (args, name) in cases {
        let problems = bad_input_problems(args, name, None);
        if !problems.is_empty() {
            failures.push(format!(
                "twolinks {}: {}",
                args.join(" "),
                problems.join("; ")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} bad-flag case(s) misbehaved:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn bad_params_files_exit_2_with_one_line_naming_the_field() {
    let cases: &[(&str, &str)] = &[
        (r#"{"l_z": 1}"#, "l_z"),
        (r#"{"m_a": "heavy"}"#, "m_a"),
        (r#"{"l_a": -0.1}"#, "l_a"),
        (r#"{"m_b": 0}"#, "m_b"),
        (r#"{"I_a": -1e-6}"#, "I_a"),
        (r#"{"I_b": 0, "x_b": 0}"#, "I_b"),
        (r#"{"x_p": 0}"#, "x_p"),
        ("[1, 2]", "--params"),
        (r#"{"l_a": }"#, "--params"),
        (r#"{"l_a": 1e999}"#, "--params"),
    ];
    let mut failures = Vec::new();
    for (contents, name) in cases {
        let file = TempFile::with_contents(contents);
        let problems = bad_input_problems(
            &["simulate", "--params", file.path()],
            name,
            Some(file.path()),
        );
        if !problems.is_empty() {
            failures.push(format!("params file {contents}: {}", problems.join("; ")));
        }
    }
    assert!(
        failures.is_empty(),
        "{} bad-params case(s) misbehaved:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn help_mentions_both_commands() {
    let stdout = twolinks_ok(&["--help"]);
    assert!(
        stdout.contains("simulate"),
        "--help mentions simulate:\n{stdout}"
    );
    assert!(stdout.contains("bench"), "--help mentions bench:\n{stdout}");
}

#[test]
fn quick_bench_prints_its_figures() {
    // The GPU figure opens a native adapter; lavapipe prints a harmless XDG_RUNTIME_DIR line.
    let output = twolinks(&["bench", "--quick"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "stderr:\n{stderr}");
    assert!(
        stderr.lines().all(|line| line.contains("XDG_RUNTIME_DIR")),
        "nothing on stderr but lavapipe's line:\n{stderr}"
    );
    let stdout = String::from_utf8(output.stdout).expect("stdout is UTF-8");
    assert!(
        stdout.lines().any(|line| line.contains("rk4 step")),
        "a line with `rk4 step`:\n{stdout}"
    );
    assert!(
        stdout.lines().any(|line| line.contains("drift")),
        "a line with `drift`:\n{stdout}"
    );
    for path in [
        "scalar rk4_step::<f64>",
        "ensemble f64 lanes",
        "ensemble F64x2 lanes",
        "ensemble F64x4 lanes",
        "gpu kernel f32",
    ] {
        assert!(
            stdout.lines().any(|line| line.contains(path)
                && (line.contains("pendulum-steps/s") || line.contains("skipped: "))),
            "a figure (or a reason to skip) for `{path}`:\n{stdout}"
        );
    }
    // The map's rows by both steppings: the same flips, and how much faster the widest is.
    assert!(
        stdout
            .lines()
            .any(|line| line.contains("Ensemble::step_widest") && line.contains("x the baseline")),
        "the map's rows by the widest lanes, against the baseline:\n{stdout}"
    );
    assert!(
        stdout
            .lines()
            .any(|line| line.contains("the same map") && line.contains(" 0 pixels differ in kind")),
        "both steppings make the same map:\n{stdout}"
    );
}

#[test]
fn bench_rejects_unknown_flags() {
    let problems = bad_input_problems(&["bench", "--nope"], "--nope", None);
    assert!(
        problems.is_empty(),
        "twolinks bench --nope: {}",
        problems.join("; ")
    );
}

#[test]
fn runs_that_could_never_finish_are_refused_up_front() {
    for (args, flag) in [
        (
            &[
                "simulate",
                "--duration",
                "1e300",
                "--method",
                "rk4",
                "--samples",
                "2",
            ][..],
            "--duration",
        ),
        (
            &[
                "simulate",
                "--duration",
                "1e5",
                "--method",
                "rk4",
                "--dt",
                "1e-6",
            ][..],
            "--dt",
        ),
    ] {
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_twolinks"))
            .args(args)
            .output()
            .expect("runs");
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(output.stdout.is_empty());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(flag), "{stderr}");
    }
}

#[test]
fn help_of_each_command_exits_0_and_lists_its_flags() {
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--help"],
            &["simulate", "icon", "bench", "--help", "--version"],
        ),
        (&["help"], &["simulate", "icon", "bench"]),
        (
            &["simulate", "--help"],
            &[
                "--params",
                "--state",
                "--duration",
                "--method",
                "--rtol",
                "--atol",
                "--dt",
                "--samples",
                "--format",
            ],
        ),
        (
            &["icon", "--help"],
            &["--params", "--state", "--duration", "--size", "--out"],
        ),
        (
            &["bench", "--help"],
            &["--quick", "--seed-pipeline-secs", "--seed-pipeline-error"],
        ),
        // The short form and the help command list the same flags.
        (&["simulate", "-h"], &["--duration", "--method", "--format"]),
        (&["help", "icon"], &["--size", "--out"]),
    ];
    for (args, flags) in cases {
        let stdout = twolinks_ok(args);
        for flag in *flags {
            assert!(
                stdout.contains(flag),
                "twolinks {} does not list {flag}:\n{stdout}",
                args.join(" ")
            );
        }
    }
    // The long help keeps the value formats and defaults the flags have always had.
    let simulate = twolinks_ok(&["simulate", "--help"]);
    for text in [
        "θa,θb,ωa,ωb",
        "dop853|dopri5|rk4|gl4",
        "csv|json",
        "1e-12",
        "101",
    ] {
        assert!(
            simulate.contains(text),
            "simulate --help names {text}:\n{simulate}"
        );
    }
}

#[test]
fn version_goes_to_stdout_with_status_0() {
    let stdout = twolinks_ok(&["--version"]);
    assert!(stdout.starts_with("twolinks "), "{stdout}");
}

#[test]
fn each_command_names_the_flag_of_an_unknown_flag_a_missing_value_and_a_bad_value() {
    let cases: &[(&[&str], &str)] = &[
        (&["--nope"], "--nope"),
        (&["simulate", "--nope"], "--nope"),
        (&["simulate", "--nope=1"], "--nope"),
        (&["simulate", "--samples"], "--samples"),
        (&["simulate", "--samples", "many"], "--samples"),
        (&["icon", "--nope", "--out", "never.png"], "--nope"),
        (&["icon", "--size"], "--size"),
        (&["icon", "--out"], "--out"),
        (&["icon", "--size", "big", "--out", "never.png"], "--size"),
        (&["bench", "--nope"], "--nope"),
        (&["bench", "--seed-pipeline-secs"], "--seed-pipeline-secs"),
        (
            &[
                "bench",
                "--seed-pipeline-secs",
                "slow",
                "--seed-pipeline-error",
                "1e-6",
            ],
            "--seed-pipeline-secs",
        ),
        (&["bench", "--quick=yes"], "--quick"),
        (&["bench", "--quick", "--quick=yes"], "--quick"),
    ];
    let mut failures = Vec::new();
    for (args, name) in cases {
        let problems = bad_input_problems(args, name, None);
        if !problems.is_empty() {
            failures.push(format!(
                "twolinks {}: {}",
                args.join(" "),
                problems.join("; ")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} case(s) misbehaved:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// `lyapunov --format csv`'s rows: `(name, per_sec, per_tau)`.
fn lyapunov_csv_rows(text: &str) -> Vec<(String, f64, f64)> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("name,per_sec,per_tau"), "{text}");
    lines
        .map(|line| {
            let fields: Vec<&str> = line.split(',').collect();
            assert_eq!(fields.len(), 3, "{line}");
            let number = |field: &str| field.parse::<f64>().expect("a number");
            (fields[0].to_owned(), number(fields[1]), number(fields[2]))
        })
        .collect()
}

#[test]
fn lyapunov_prints_the_spectrum_and_lambda_t_as_text_and_csv() {
    let run = ["lyapunov", "--duration", "20"];
    let rows = lyapunov_csv_rows(&twolinks_ok(&[&run[..], &["--format", "csv"]].concat()));
    let names: Vec<&str> = rows.iter().map(|(name, ..)| name.as_str()).collect();
    assert_eq!(
        names,
        ["lambda_1", "lambda_2", "lambda_3", "lambda_4", "lambda_T"]
    );
    let per_sec: Vec<f64> = rows.iter().map(|&(_, value, _)| value).collect();
    assert!(per_sec[..4].is_sorted_by(|a, b| a >= b), "{per_sec:?}");
    // The seed's start is chaotic, and one vector grows at λ1.
    assert!(per_sec[0] > 1.0 && (per_sec[4] - per_sec[0]).abs() < 0.05 * per_sec[0]);
    // Per τ is per s times the one swing time.
    let tau_secs = rows[0].2 / rows[0].1;
    assert!((tau_secs - 0.130_475).abs() < 1e-6, "{tau_secs}");
    for (name, value, per_tau) in &rows {
        assert!(
            (per_tau - value * tau_secs).abs() <= 1e-12 * value.abs(),
            "{name}"
        );
    }
    // The text table: the same numbers, rounded to six decimals.
    let text = twolinks_ok(&run);
    let table: Vec<(String, f64)> = text
        .lines()
        .filter(|line| line.starts_with('λ'))
        .map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            (fields[0].to_owned(), fields[1].parse().expect("a number"))
        })
        .collect();
    assert_eq!(table.len(), 5, "{text}");
    for ((name, value), (_, csv_value, _)) in table.iter().zip(&rows) {
        assert!(
            (value - csv_value).abs() <= 5e-7,
            "{name}: {value} against {csv_value}"
        );
    }
    assert_eq!(table[4].0, "λ_T");

    let cases: &[(&[&str], &str)] = &[
        (&["lyapunov", "--duration", "0"], "--duration"),
        (
            &["lyapunov", "--renorm-interval", "-1"],
            "--renorm-interval",
        ),
        (&["lyapunov", "--damping", "1e-4"], "--damping"),
        (&["lyapunov", "--damping", "-1,0"], "--damping"),
        (&["lyapunov", "--method", "gl4"], "--method"),
        (&["lyapunov", "--dt", "1e-3"], "--dt"),
        (&["lyapunov", "--method", "rk4", "--atol", "1e-9"], "--atol"),
        (&["lyapunov", "--format", "json"], "--format"),
        (&["lyapunov", "--state", "0,0,0"], "--state"),
        (&["lyapunov", "--bogus"], "--bogus"),
    ];
    for (args, name) in cases {
        let problems = bad_input_problems(args, name, None);
        assert!(
            problems.is_empty(),
            "twolinks {}: {problems:?}",
            args.join(" ")
        );
    }
    let help = twolinks_ok(&["lyapunov", "--help"]);
    for flag in ["--renorm-interval", "--damping", "--format", "text|csv"] {
        assert!(help.contains(flag), "lyapunov --help names {flag}:\n{help}");
    }
}
