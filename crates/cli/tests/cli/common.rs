//! Helpers shared by the command-line tests: run the binary, read its JSON, write
//! the default model file.
#![allow(dead_code)]

use std::process::Command;

use serde_json::Value;

pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_wheel-polygon")).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

pub fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

/// The default wheelset written to a fresh temporary directory named after `tag`.
pub fn model_file(tag: &str) -> String {
    let dir = std::env::temp_dir().join(format!("wp-cli-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("wheelset.json");
    let (code, out, _) = run(&["default-model"]);
    assert_eq!(code, 0);
    std::fs::write(&path, out).unwrap();
    path.to_str().unwrap().to_string()
}
