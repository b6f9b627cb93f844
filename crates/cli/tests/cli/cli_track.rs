//! The command line's `default-track`, `coupled-modes` (issue 15) and `track-receptance` (issue 25).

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

#[test]
fn track_receptance_prints_the_receptance_with_its_peaks_and_csv() {
    let (_, track) = files();
    let csv = std::env::temp_dir().join(format!("wp-receptance-{}.csv", std::process::id()));
    let (code, out, err) = run(&["track-receptance", "--frequencies-hz", "100:1500:15", "--csv", csv.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 15);
    assert_eq!(points[0]["frequency_hz"], 100.0);
    assert_eq!(points[14]["frequency_hz"], 1500.0);
    for p in points {
        let (r, ph) = (p["receptance_m_per_n"].as_f64().unwrap(), p["phase_rad"].as_f64().unwrap());
        assert!(r > 1e-11 && r < 1e-6 && (-std::f64::consts::PI..=0.0).contains(&ph), "{p}");
    }
    assert_eq!(v["position"], "mid_span");
    assert_eq!(v["rail_length_m"], 30.0);
    // By default the paper's track, its undamped pads given a run's damping (and said
    // so): its pinned–pinned peak near 1.05 kHz.
    assert_eq!(v["pad_damping_n_s_m"], 7.5e4);
    assert!(v["note"].as_str().unwrap().contains("undamped"), "{}", v["note"]);
    let pp = v["peaks"][0]["frequency_hz"].as_f64().unwrap();
    assert!((1000.0..=1100.0).contains(&pp), "{pp}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("frequency_hz,receptance_m_per_n,phase_rad\n100,"), "{}", &text[..60]);
    assert_eq!(text.lines().count(), 16);
    // A track file (the undamped paper track) and the other position.
    let (code, out, err) = run(&["track-receptance", &track, "--position", "over-sleeper", "--frequencies-hz", "580:580:1"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!((v["position"].as_str(), v["points"].as_array().unwrap().len()), (Some("over_sleeper"), 1));
    // Refusals name the option and its range.
    for (args, want) in [
        (vec!["--frequencies-hz", "1500:100:15"], "--frequencies-hz: the frequencies must rise from START to STOP"),
        (vec!["--frequencies-hz", "0:100:15"], "--frequencies-hz: frequency must be between 1 and 5000 Hz"),
        (vec!["--frequencies-hz", "10:100:5000"], "--frequencies-hz: the number of frequencies must be between 1 and 2000"),
        (vec!["--frequencies-hz", "10-100"], "--frequencies-hz: give START:STOP:COUNT in Hz"),
        (vec!["--position", "middle"], "invalid value 'middle' for '--position"),
    ] {
        let mut a = vec!["track-receptance"];
        a.extend(args.iter().copied());
        let (code, _, err) = run(&a);
        assert_eq!(code, 2, "{a:?}");
        assert!(err.contains(want), "{a:?}: {err}");
    }
}
