//! Replays the kept fuzz corpus (fuzz/corpus/TARGET/) and every crash
//! reproducer (fuzz/regressions/TARGET/) through the harnesses in
//! `wheel_polygon::fuzzing`, so plain `cargo test` checks them without nightly
//! or cargo-fuzz (docs/hardening.md). A harness that panics fails the test and
//! names the file.
#![cfg(not(target_arch = "wasm32"))]

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use wheel_polygon::fuzzing;

type Harness = fn(&[u8]);

const TARGETS: [(&str, Harness); 5] = [
    ("model_file", fuzzing::model_file),
    ("profile_csv", fuzzing::profile_csv),
    ("records_csv", fuzzing::records_csv),
    ("fleet_csv", fuzzing::fleet_csv),
    ("wear_input_json", fuzzing::wear_input_json),
];

fn files(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut out: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.is_file()).collect();
    out.sort();
    out
}

fn replay(kind: &str) -> usize {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz").join(kind);
    let mut failures = Vec::new();
    let mut count = 0;
    for (target, harness) in TARGETS {
        for file in files(&root.join(target)) {
            let data = std::fs::read(&file).unwrap();
            count += 1;
            if catch_unwind(AssertUnwindSafe(|| harness(&data))).is_err() {
                failures.push(file.display().to_string());
            }
        }
    }
    assert!(failures.is_empty(), "harness panicked on: {failures:#?}");
    count
}

#[test]
fn corpus_replays_without_panics() {
    let n = replay("corpus");
    // Every target keeps a corpus: an empty one means the files went missing.
    for (target, _) in TARGETS {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus").join(target);
        assert!(!files(&dir).is_empty(), "no corpus files in {}", dir.display());
    }
    eprintln!("{n} corpus files replayed");
}

#[test]
fn regressions_replay_without_panics() {
    let n = replay("regressions");
    eprintln!("{n} regression files replayed");
}
