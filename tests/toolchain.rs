//! The pinned tool manifest (wasm-pack.toml) must agree with what the build uses:
//! wasm-bindgen-cli must equal the wasm-bindgen in Cargo.lock (a mismatch fails at
//! bind time), and binaryen / playwright-core must equal package.json's pins.
#![cfg(not(target_arch = "wasm32"))]

use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p))
        .unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn manifest() -> toml::Table {
    read("wasm-pack.toml")
        .parse()
        .expect("wasm-pack.toml parses")
}

fn tool(m: &toml::Table, name: &str) -> String {
    m["tools"][name]
        .as_str()
        .unwrap_or_else(|| panic!("tools.{name} missing"))
        .to_string()
}

fn lock_version(krate: &str) -> String {
    let lock: toml::Table = read("Cargo.lock").parse().unwrap();
    let pkgs = lock["package"].as_array().unwrap();
    let found: Vec<&str> = pkgs
        .iter()
        .filter(|p| p["name"].as_str() == Some(krate))
        .map(|p| p["version"].as_str().unwrap())
        .collect();
    assert_eq!(found.len(), 1, "{krate} in Cargo.lock: {found:?}");
    found[0].to_string()
}

#[test]
fn wasm_bindgen_cli_matches_cargo_lock() {
    assert_eq!(
        tool(&manifest(), "wasm-bindgen-cli"),
        lock_version("wasm-bindgen")
    );
}

#[test]
fn npm_pins_match_package_json() {
    let m = manifest();
    let pkg = read("package.json");
    for name in ["binaryen", "playwright-core", "axe-core"] {
        let want = format!("\"{name}\": \"{}\"", tool(&m, name));
        assert!(pkg.contains(&want), "package.json must pin {want}");
    }
}

#[test]
fn build_settings_are_present() {
    let m = manifest();
    assert_eq!(m["build"]["target"].as_str(), Some("web"));
    assert_eq!(m["build"]["out-dir"].as_str(), Some("www/pkg"));
    assert!(tool(&m, "wasm-pack").split('.').count() == 3);
}

/// The shipped module is a plain `wasm-pack build --release`: Cargo's release profile is
/// size-optimised with LTO, wasm-opt's arguments are wasm-pack's release ones, and the
/// native command line has a speed profile of its own (`--profile native`).
#[test]
fn release_is_the_shipped_module_and_native_has_a_speed_profile() {
    let cargo: toml::Table = read("Cargo.toml").parse().unwrap();
    let profiles = cargo["profile"].as_table().expect("[profile] in Cargo.toml");
    assert_eq!(profiles["release"]["opt-level"].as_str(), Some("z"));
    assert_eq!(profiles["release"]["lto"].as_bool(), Some(true));
    assert_eq!(profiles["native"]["inherits"].as_str(), Some("release"));
    assert_eq!(profiles["native"]["opt-level"].as_integer(), Some(3));
    assert_eq!(profiles["bench"]["opt-level"].as_integer(), Some(3));
    assert_eq!(cargo["lib"]["crate-type"].as_array().map(|a| a.len()), Some(1), "a cdylib alone, or cargo skips LTO");
    let args = cargo["package"]["metadata"]["wasm-pack"]["profile"]["release"]["wasm-opt"]
        .as_array()
        .expect("[package.metadata.wasm-pack.profile.release] wasm-opt");
    assert!(args.iter().any(|a| a.as_str() == Some("-Oz")), "{args:?}");
    let build = read("scripts/build.sh");
    assert!(build.contains("wasm-pack --quiet build --release --target"), "scripts/build.sh is wasm-pack's release build");
    let line = build.lines().find(|l| l.starts_with("wasm-pack ")).expect("the wasm-pack line");
    assert!(!line.contains("--profile"), "scripts/build.sh names no other profile: {line}");
}
