//! The command line's `default-track` and `coupled-modes` (issue 15).

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_wheel-polygon")).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

fn files() -> (String, String) {
    let dir = std::env::temp_dir().join(format!("wp-cli-track-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (_, model, _) = run(&["default-model"]);
    let (code, track, _) = run(&["default-track"]);
    assert_eq!(code, 0);
    let m = dir.join("model.json");
    let t = dir.join("track.json");
    std::fs::write(&m, model).unwrap();
    std::fs::write(&t, track).unwrap();
    (m.to_string_lossy().into(), t.to_string_lossy().into())
}

#[test]
fn coupled_modes_prints_the_modes_with_energy_shares_and_labels() {
    let (model, track) = files();
    let (code, out, err) = run(&["coupled-modes", &model, "--track", &track, "--count", "8"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    for m in modes {
        for k in ["frequency_hz", "damped_frequency_hz", "damping_ratio", "wheelset_energy_fraction", "track_energy_fraction"] {
            assert!(m[k].is_number(), "{k}");
        }
        assert!(!m["label"].as_str().unwrap().is_empty());
    }
    // Around the wheelset's constant frequency (581.6 Hz): its bending 3 pair is listed.
    assert!(modes.iter().any(|m| m["label"].as_str().unwrap().contains("vertical bending 3")));
    let (code, out, _) = run(&["coupled-modes", &model, "--case", "rigid-track", "--speed-rad-s", "180", "--count", "4"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["case"], "rigid_track");
    assert!(v["rotation"].as_str().unwrap().contains("180"));
    let (code, out, _) = run(&["coupled-modes", &model, "--table3"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["columns"].as_array().unwrap().len(), 4);
}

#[test]
fn coupled_modes_refuses_bad_input_naming_the_option() {
    let (model, track) = files();
    let (code, _, err) = run(&["coupled-modes", &model, "--speed-rad-s", "9000"]);
    assert_eq!(code, 2);
    assert!(err.contains("--speed-rad-s") && err.contains("2000"), "{err}");
    let (code, _, err) = run(&["coupled-modes", &model, "--count", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--count"), "{err}");
    let (code, _, err) = run(&["coupled-modes", &model, "--speed-kmh", "300", "--speed-rad-s", "10"]);
    assert_eq!(code, 2, "{err}");
    let bad = std::path::Path::new(&track).with_file_name("bad-track.json");
    std::fs::write(&bad, std::fs::read_to_string(&track).unwrap().replace("\"wheelsets\": 2", "\"wheelsets\": 5")).unwrap();
    let (code, _, err) = run(&["coupled-modes", &model, "--track", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("wheelsets"), "{err}");
    let (code, _, err) = run(&["coupled-modes"]);
    assert_eq!(code, 2);
    assert!(err.contains("model file"), "{err}");
}

#[test]
fn transient_rolls_on_the_flexible_track() {
    let (model, track) = files();
    let (code, out, err) = run(&["transient", &model, "--speed-kmh", "300", "--duration-s", "0.2", "--track", "paper"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let f = &v["flexible_track"];
    // v / s = (300 / 3.6) / 0.625 = 133.33 Hz.
    assert!((f["sleeper_passing_hz"].as_f64().unwrap() - 133.333_333).abs() < 1e-3);
    assert!(f["sleeper_passing_force_n"].as_f64().unwrap() > 10.0);
    // The default track file is the paper's undamped one: a run refuses it, naming the field.
    let (code, _, err) = run(&["transient", &model, "--speed-kmh", "300", "--track", &track]);
    assert_eq!(code, 2);
    assert!(err.contains("fastener.vertical_damping_n_s_m"), "{err}");
    let (code, out, _) = run(&["transient", &model, "--speed-kmh", "300", "--duration-s", "0.05"]);
    assert_eq!(code, 0);
    assert!(!out.contains("flexible_track"));
}
