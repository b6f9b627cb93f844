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
    for name in ["binaryen", "playwright-core"] {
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
