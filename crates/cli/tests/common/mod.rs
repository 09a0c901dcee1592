//! What the CLI's end-to-end tests share: the binary run with arguments, a temporary file's
//! path, and a run that must write its `--out`.
// Each test file uses some of these.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// The `twolinks` binary run with `args`.
pub fn twolinks(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_twolinks"))
        .args(args)
        .output()
        .expect("the twolinks binary starts")
}

/// `twolinks ARGS`, which must succeed.
pub fn twolinks_ok(args: &[&str]) -> Output {
    let output = twolinks(args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// A temporary file's path, `name` within this test file and this process.
pub fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!(
        "twolinks-{}-test-{}-{name}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ))
}

/// Runs `args` with `--out` a temporary file called `name`, which must succeed; its output
/// and the file's path.
pub fn written(args: &[&str], name: &str) -> (Output, PathBuf) {
    let out = temp(name);
    let mut all = args.to_vec();
    all.extend(["--out", out.to_str().expect("UTF-8 temp path")]);
    (twolinks_ok(&all), out)
}
