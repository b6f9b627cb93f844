//! The measured-profile commands of the command-line contract.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

use serde_json::Value;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_wheel-polygon")).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

fn write(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("wp-cli-profile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn spectrum_form() {
    // One revolution at 1°: 20 µm at order 18 and 2 µm at order 5.
    let rows: Vec<String> = (0..360)
        .map(|k| {
            let th = (k as f64).to_radians();
            format!("{k},{}", 20.0 * (18.0 * th).cos() + 2.0 * (5.0 * th).sin())
        })
        .collect();
    let path = write("one.csv", &format!("angle_deg,deviation_um\n{}\n", rows.join("\n")));
    let (code, out, err) = run(&["spectrum", &path, "--max-order", "30", "--diameter-mm", "920"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let orders = v["orders"].as_array().unwrap();
    assert_eq!(orders.len(), 30);
    let o18 = &orders[17];
    assert!((o18["amplitude_um"].as_f64().unwrap() - 20.0).abs() < 1e-6);
    // 20 µm amplitude = 14.14 µm rms = 23.01 dB re 1 µm.
    assert!((o18["level_db"].as_f64().unwrap() - 23.0103).abs() < 1e-3);
    assert!(o18["phase_rad"].is_number());
    assert_eq!(v["revolutions"], 1);
    assert!(v["runout_um"].as_f64().unwrap() > 39.0);
    assert!(v["bands"].as_array().unwrap().iter().all(|b| b["centre_mm"].is_number() && b["level_db"].is_number()));
    assert!(v["tracks"][0].get("profile_um").is_none());
    let (code, out, _) = run(&["spectrum", &path, "--alarms", "15-20: 20"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["exceedances"][0]["order"], 18);
}

#[test]
fn fleet_form() {
    let path = write("fleet.csv", "wheel_id,diameter_mm,speed_kmh\nfar,895,300\non,915,300\n");
    let (code, out, err) = run(&["fleet", &path, "--frequency-hz", "580"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let w = v["wheels"].as_array().unwrap();
    assert_eq!(w[0]["wheel_id"], "on");
    for key in ["order", "detuning_orders", "next_critical_diameter_mm", "risk"] {
        assert!(w[0][key].is_number(), "{key}");
    }
    // 895 mm at 300 km/h wears into order 19's line at 868.95 mm.
    assert!((w[1]["next_critical_diameter_mm"].as_f64().unwrap() - 868.949).abs() < 1e-3);
}

#[test]
fn errors_are_one_line_exit_2() {
    let bad = write("bad.csv", "angle_deg,deviation_um\n0,1\n1,x\n");
    let badfleet = write("badfleet.csv", "wheel_id,diameter_mm,speed_kmh\nA,915,-3\n");
    for (args, want) in [
        (vec!["spectrum", bad.as_str()], "line 3: column 'deviation_um': 'x' is not a number"),
        (vec!["spectrum", bad.as_str(), "--max-order", "9999"], "--max-order must be between 1 and 359"),
        (vec!["spectrum"], "needs a profile file"),
        (vec!["fleet", badfleet.as_str()], "line 2: speed must be between 1 and 600"),
        (vec!["fleet", badfleet.as_str(), "--frequency-hz", "0"], "--frequency-hz"),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}
