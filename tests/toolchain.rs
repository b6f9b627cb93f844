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

/// scripts/build.sh builds with wasm-pack.toml's [build] profile: a size-optimised
/// Cargo profile of its own, whose wasm-opt arguments wasm-pack reads from
/// `[package.metadata.wasm-pack.profile.custom]` (any `--profile NAME`), while the
/// native release profile stays optimised for speed.
#[test]
fn wasm_profile_is_for_size_and_native_release_for_speed() {
    let m = manifest();
    let profile = m["build"]["profile"].as_str().expect("build.profile");
    let cargo: toml::Table = read("Cargo.toml").parse().unwrap();
    let profiles = cargo["profile"].as_table().expect("[profile] in Cargo.toml");
    assert_eq!(profiles["release"]["opt-level"].as_integer(), Some(3));
    assert!(!["dev", "release", "profiling"].contains(&profile), "{profile} is one of wasm-pack's own flags");
    let p = profiles.get(profile).unwrap_or_else(|| panic!("[profile.{profile}] missing in Cargo.toml"));
    assert_eq!(p["inherits"].as_str(), Some("release"));
    assert_eq!(p["opt-level"].as_str(), Some("z"));
    let args = cargo["package"]["metadata"]["wasm-pack"]["profile"]["custom"]["wasm-opt"]
        .as_array()
        .expect("[package.metadata.wasm-pack.profile.custom] wasm-opt");
    assert!(args.iter().any(|a| a.as_str() == Some("-Oz")), "{args:?}");
}
