//! A map made on many machines: its 4×4 tiles through GNU parallel (as `docs/map-cluster.md`
//! runs them), and through the Slurm script's tile arithmetic (`docs/slurm-map.sh tile`, one
//! array task at a time), joined, equal byte for byte to the map made whole.

use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_twolinks");
const RUN: [&str; 4] = ["--size", "18", "--duration", "1"];

fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("twolinks-cluster-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temp folder");
    dir
}

fn run_ok(command: &mut Command) {
    let output = command.output().expect("the command starts");
    assert!(
        output.status.success(),
        "{command:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

/// The whole map's CSV, and the CSV joined from every `tile-*.csv` in `dir`.
fn whole_and_joined(dir: &Path) -> (Vec<u8>, Vec<u8>) {
    let whole = dir.join("whole.csv");
    run_ok(
        Command::new(BIN)
            .arg("map")
            .args(RUN)
            .args(["--format", "csv", "--out"])
            .arg(&whole),
    );
    let mut tiles: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("the folder")
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| {
            path.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("tile-"))
        })
        .collect();
    tiles.sort();
    assert_eq!(tiles.len(), 16, "{tiles:?}");
    let joined = dir.join("joined.csv");
    run_ok(
        Command::new(BIN)
            .args(["map", "--join"])
            .args(&tiles)
            .args(["--format", "csv", "--out"])
            .arg(&joined),
    );
    let read = |path: &Path| std::fs::read(path).expect("written");
    (read(&whole), read(&joined))
}

#[test]
fn tiles_made_by_gnu_parallel_join_into_the_whole_map() {
    if Command::new("parallel").arg("--version").output().is_err() {
        eprintln!("skipped: GNU parallel is not installed (apt-get install -y parallel)");
        return;
    }
    let dir = folder("parallel");
    let out = format!("{}/tile-{{1}}-{{2}}.csv", dir.display());
    let mut parallel = Command::new("parallel");
    parallel
        .args(["--will-cite", "--halt", "now,fail=1", "-j", "4", BIN, "map"])
        .args(RUN)
        .args(["--tile", "{1},{2},4", "--format", "csv", "--out", &out])
        .args([":::", "0", "1", "2", "3", ":::", "0", "1", "2", "3"]);
    run_ok(&mut parallel);
    let (whole, joined) = whole_and_joined(&dir);
    assert!(whole.len() > 18 * 18 * 20);
    assert!(
        joined == whole,
        "the joined CSV differs from the whole map's"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_slurm_scripts_array_tasks_are_the_tiles_of_the_map() {
    let dir = folder("slurm");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/slurm-map.sh");
    for task in 0..16 {
        run_ok(
            Command::new("bash")
                .arg(&script)
                .arg("tile")
                .env("SLURM_ARRAY_TASK_ID", task.to_string())
                .env("SIZE", RUN[1])
                .env("DURATION", RUN[3])
                .env("K", "4")
                .env("OUT", &dir)
                .env("TWOLINKS", BIN),
        );
    }
    let (whole, joined) = whole_and_joined(&dir);
    assert!(
        joined == whole,
        "the joined CSV differs from the whole map's"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
