//! Replays the kept fuzz corpus (fuzz/corpus/TARGET/) and every crash
//! reproducer (fuzz/regressions/TARGET/) through the harnesses in
//! `wheel_polygon_app::fuzzing`, so plain `cargo test` checks them without nightly
//! or cargo-fuzz (docs/hardening.md). A harness that panics fails the test and
//! names the file.
#![cfg(not(target_arch = "wasm32"))]

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use wheel_polygon_app::fuzzing;
use wheel_polygon_app::files::JsonFile;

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
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz").join(kind);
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
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus").join(target);
        assert!(!files(&dir).is_empty(), "no corpus files in {}", dir.display());
    }
    eprintln!("{n} corpus files replayed");
}

#[test]
fn regressions_replay_without_panics() {
    let n = replay("regressions");
    // The folder holds the fuzz-found inputs below: none found means they went missing.
    assert!(n >= FIXES.len(), "only {n} regression files replayed, {} expected", FIXES.len());
    eprintln!("{n} regression files replayed");
}

/// Every fuzz-found fix (docs/hardening.md), pinned: the kept input, the field its
/// reader must name, and a word of the message.
const FIXES: [(&str, &str, &str); 1] = [
    // A density of 1e-300 kg/m³ passed "above 0" and sent every state-space solve to the
    // Schur iteration's 10,000-sweep cap (3.7 s per harness run): now at least 1 kg/m³.
    ("model_file/density-1e-300.json", "material.density_kg_m3", "kg/m³"),
];

#[test]
fn fuzz_found_fixes_stay_fixed() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/regressions");
    for (file, field, word) in FIXES {
        let text = std::fs::read_to_string(root.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let errors = match file.split('/').next() {
            Some("model_file") => wheel_polygon_core::rotor::RotorModel::from_json(&text).err(),
            other => panic!("no reader for {other:?}"),
        };
        let errors = errors.unwrap_or_else(|| panic!("{file} is read without an error again"));
        assert!(
            errors.0.iter().any(|e| e.field == field && e.message.contains(word)),
            "{file}: expected an error on {field} saying {word:?}, got {errors}"
        );
    }
    // The limit's edge: 1 kg/m³ is allowed, just below it is not.
    let mut m = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model();
    m.material.density_kg_m3 = 1.0;
    assert!(m.validate().is_ok());
    m.material.density_kg_m3 = 0.999;
    assert_eq!(m.validate().unwrap_err().0[0].field, "material.density_kg_m3");
}
