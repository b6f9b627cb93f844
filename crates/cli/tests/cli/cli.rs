//! The command-line contract of the foundation issue: exact forms, JSON fields,
//! one-line errors with exit status 2.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

use serde_json::Value;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_wheel-polygon"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn close(v: &Value, x: f64, tol: f64) -> bool {
    (v.as_f64().unwrap() - x).abs() <= tol
}

#[test]
fn order_form() {
    let v = json(&[
        "order",
        "--diameter-mm",
        "915",
        "--speed-kmh",
        "300",
        "--frequency-hz",
        "580",
    ]);
    // Table 1, first row: ω 182.1 rad/s, f2 29.0 Hz, order 20.
    assert!(close(&v["rotation_frequency_hz"], 28.990, 0.001));
    assert!(close(&v["angular_velocity_rad_s"], 182.149, 0.001));
    assert!(close(&v["order"], 20.0069, 0.0001));
    assert_eq!(v["nearest_order"], 20);
    assert!(close(&v["detuning_orders"], 0.0069, 0.0001));
    assert!(close(&v["passing_frequency_hz"], 579.799, 0.001));
}

#[test]
fn critical_speeds_form() {
    let v = json(&[
        "critical-speeds",
        "--diameter-mm",
        "920",
        "--frequency-hz",
        "580",
        "--orders",
        "15-30",
    ]);
    let rows = v["critical_speeds"].as_array().unwrap();
    assert_eq!(rows.len(), 16);
    assert_eq!(rows[0]["order"], 15);
    // v_N = π D f1 / N: 262.39 km/h at N = 23, 335.27 km/h at N = 18.
    let at = |n: u64| rows.iter().find(|r| r["order"] == n).unwrap();
    assert!(close(&at(23)["speed_kmh"], 262.386, 0.001));
    assert!(close(&at(18)["speed_kmh"], 335.271, 0.001));
    // ±5 Hz band: π D (f1 ± 5) / N.
    assert!(close(
        &at(18)["band_kmh"][0],
        335.271 * 575.0 / 580.0,
        0.001
    ));
    assert!(close(
        &at(18)["band_kmh"][1],
        335.271 * 585.0 / 580.0,
        0.001
    ));
}

#[test]
fn critical_diameters_form() {
    let v = json(&[
        "critical-diameters",
        "--speed-kmh",
        "300",
        "--frequency-hz",
        "580",
        "--diameter-range-mm",
        "830-920",
    ]);
    let rows = v["critical_diameters"].as_array().unwrap();
    // D_N = N v / (π f1): 914.68 mm (N 20) and 868.95 mm (N 19); D_18 = 823.2 mm is past the limit.
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["order"], 20);
    assert!(close(&rows[0]["diameter_mm"], 914.684, 0.001));
    assert!(close(&rows[1]["diameter_mm"], 868.949, 0.001));
    assert!(close(
        &rows[0]["band_mm"][0],
        914.684 * 580.0 / 585.0,
        0.001
    ));
    assert!(close(
        &rows[0]["band_mm"][1],
        914.684 * 580.0 / 575.0,
        0.001
    ));
}

#[test]
fn estimate_frequency_form() {
    let dir = std::env::temp_dir().join(format!("wp-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("table1.csv");
    std::fs::write(
        &path,
        "diameter_mm,speed_kmh,order\n915,300,20\n875,300,19\n830,300,18\n",
    )
    .unwrap();
    let v = json(&["estimate-frequency", "--records", path.to_str().unwrap()]);
    assert!(close(&v["frequency_hz"], 577.016, 0.001));
    assert!(close(&v["std_hz"], 2.438, 0.001));
    let recs = v["records"].as_array().unwrap();
    assert_eq!(recs.len(), 3);
    // One record has no spread: null, not a measured 0 Hz.
    let one = dir.join("one-record.csv");
    std::fs::write(&one, "diameter_mm,speed_kmh,order\n915,300,20\n").unwrap();
    let w = json(&["estimate-frequency", "--records", one.to_str().unwrap()]);
    assert!(w["std_hz"].is_null(), "{w}");
    assert!(close(&w["frequency_hz"], 579.80, 0.005), "{w}");
    for (r, f) in recs.iter().zip([579.80, 575.99, 575.26]) {
        assert!(close(&r["frequency_hz"], f, 0.005), "{r}");
        assert!(
            r["diameter_mm"].is_number() && r["speed_kmh"].is_number() && r["order"].is_number()
        );
    }
    std::fs::write(
        &path,
        "diameter_mm,speed_kmh,order\n915,300,20\n875,fast,19\n",
    )
    .unwrap();
    let (code, out, err) = run(&["estimate-frequency", "--records", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(err.contains("line 3: speed must be a number"), "{err}");
    std::fs::write(&path, "").unwrap();
    let (code, _, err) = run(&["estimate-frequency", "--records", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("empty"), "{err}");
    std::fs::write(&path, "diameter_mm,speed_kmh\n915,300\n").unwrap();
    let (code, _, err) = run(&["estimate-frequency", "--records", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("line 1") && err.contains("'order'"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_one_line_exit_2_naming_field_and_range() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["order", "--diameter-mm", "9200", "--speed-kmh", "300"],
            "--diameter-mm: wheel diameter must be between 300 and 1500 mm, got 9200",
        ),
        (
            &["order", "--diameter-mm", "250", "--speed-kmh", "300"],
            "between 300 and 1500 mm, got 250",
        ),
        (
            &["order", "--diameter-mm", "abc", "--speed-kmh", "300"],
            "--diameter-mm: wheel diameter must be a number between 300 and 1500 mm",
        ),
        (
            &["order", "--diameter-mm", "915", "--speed-kmh", "NaN"],
            "--speed-kmh: speed must be between 1 and 600 km/h, got NaN",
        ),
        (
            &["order", "--diameter-mm", "915", "--speed-kmh", "0"],
            "--speed-kmh: speed must be between 1 and 600 km/h, got 0",
        ),
        (
            &["order", "--diameter-mm", "915", "--speed-kmh", "-300"],
            "got -300",
        ),
        (
            &["order", "--diameter-mm", "-915", "--speed-kmh", "300"],
            "got -915",
        ),
        (
            &[
                "order",
                "--diameter-mm",
                "915",
                "--speed-kmh",
                "300",
                "--frequency-hz",
                "inf",
            ],
            "--frequency-hz: constant frequency",
        ),
        (&["order", "--speed-kmh", "300"], "--diameter-mm is missing"),
        (
            &["order", "--diameter-mm"],
            "--diameter-mm: a value is missing",
        ),
        (
            &[
                "critical-speeds",
                "--diameter-mm",
                "920",
                "--orders",
                "30-15x",
            ],
            "--orders",
        ),
        (
            &[
                "critical-speeds",
                "--diameter-mm",
                "920",
                "--orders",
                "0-15",
            ],
            "--orders: polygon order must be between 1 and 200",
        ),
        (
            &[
                "critical-diameters",
                "--speed-kmh",
                "300",
                "--diameter-range-mm",
                "830",
            ],
            "--diameter-range-mm",
        ),
        (
            &[
                "critical-diameters",
                "--speed-kmh",
                "300",
                "--diameter-range-mm",
                "100-920",
            ],
            "between 300 and 1500 mm, got 100",
        ),
        (
            &["estimate-frequency", "--records", "/nonexistent/file.csv"],
            "--records: cannot read",
        ),
        (&["estimate-frequency"], "--records is missing"),
        (
            &[
                "order",
                "--diameter-mm",
                "915",
                "--speed-kmh",
                "300",
                "--color",
                "red",
            ],
            "unknown option --color",
        ),
        (&["frobnicate"], "unknown command 'frobnicate'"),
        (&[], "no command given"),
    ];
    for (args, want) in cases {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}: stdout {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn help_and_version() {
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("critical-diameters"));
    let (code, out, _) = run(&["--version"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("wheel-polygon "));
}

/// `fleet --speeds-kmh FROM:TO:COUNT`: the speed advice of a generated fleet against
/// a direct count of the closed form (on: some whole N with |f1 − N v/(π D)| ≤ tol;
/// near: not on and the nearest within 2 tol), each wheel's status the same rule.
#[test]
fn fleet_speed_advice_matches_a_direct_count() {
    use std::f64::consts::PI;
    let dir = std::env::temp_dir().join(format!("wp-cli-advice-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("fleet.csv");
    // 120 wheels: diameters 830 … 920 mm, speeds 250 … 320 km/h, by a simple deterministic rule.
    let wheels: Vec<(f64, f64)> = (0..120).map(|i| (830.0 + (i * 37 % 91) as f64 + 0.25, 250.0 + (i * 13 % 71) as f64)).collect();
    let mut text = String::from("wheel_id,diameter_mm,speed_kmh\n");
    for (i, (d, v)) in wheels.iter().enumerate() {
        text += &format!("W{i:03},{d},{v}\n");
    }
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let status = |d: f64, v: f64, f1: f64, tol: f64| {
        let f2 = v / 3.6 / (PI * d / 1000.0);
        let off = (1..=((f1 + 2.0 * tol) / f2).ceil() as u32 + 1).map(|n| (f1 - f64::from(n) * f2).abs()).fold(f64::INFINITY, f64::min);
        if off <= tol { "on" } else if off <= 2.0 * tol { "near" } else { "clear" }
    };
    let old = json(&["fleet", p]);
    assert!(old.get("speed_advice").is_none());
    assert_eq!(old["tolerance_hz"], 5.0);
    for w in old["wheels"].as_array().unwrap() {
        let (d, v) = (w["diameter_mm"].as_f64().unwrap(), w["speed_kmh"].as_f64().unwrap());
        assert_eq!(w["status"], status(d, v, 580.0, 5.0), "{w}");
    }
    let v = json(&["fleet", p, "--frequency-hz", "580", "--tolerance-hz", "3", "--speeds-kmh", "200:350:16"]);
    assert_eq!(v["tolerance_hz"], 3.0);
    let a = &v["speed_advice"];
    assert_eq!((a["frequency_hz"].as_f64(), a["tolerance_hz"].as_f64(), a["wheels"].as_u64()), (Some(580.0), Some(3.0), Some(120)));
    let rows = a["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 16);
    for (k, r) in rows.iter().enumerate() {
        let speed = 200.0 + 10.0 * k as f64;
        assert!(close(&r["speed_kmh"], speed, 1e-9));
        let count = |s: &str| wheels.iter().filter(|(d, _)| status(*d, speed, 580.0, 3.0) == s).count() as u64;
        assert_eq!(
            (r["wheels_on"].as_u64(), r["wheels_near"].as_u64(), r["wheels_clear"].as_u64()),
            (Some(count("on")), Some(count("near")), Some(count("clear"))),
            "{speed} km/h"
        );
    }
    // The median of 120 speeds: the mean of the 60th and 61st.
    let mut speeds: Vec<f64> = wheels.iter().map(|w| w.1).collect();
    speeds.sort_by(f64::total_cmp);
    let median = 0.5 * (speeds[59] + speeds[60]);
    assert!(close(&a["median_speed_kmh"], median, 1e-12));
    let fewest = rows.iter().map(|r| r["wheels_on"].as_u64().unwrap()).min().unwrap();
    let best = rows
        .iter()
        .filter(|r| r["wheels_on"].as_u64() == Some(fewest))
        .map(|r| r["speed_kmh"].as_f64().unwrap())
        .min_by(|x, y| (x - median).abs().total_cmp(&(y - median).abs()).then(x.total_cmp(y)))
        .unwrap();
    assert!(close(&a["best_speed_kmh"], best, 1e-9));
    assert!(a["text"].as_str().unwrap().starts_with(&format!("Fewest wheels on a band at {best} km/h: {fewest} on,")), "{}", a["text"]);
    // Refusals name the option and its range.
    for (args, words) in [
        (vec!["--speeds-kmh", "350:200:3"], "must rise"),
        (vec!["--speeds-kmh", "200:350:700"], "between 1 and 601"),
        (vec!["--speeds-kmh", "200:900:3"], "between 1 and 600 km/h"),
        (vec!["--tolerance-hz", "500"], "between 0 and 200 Hz"),
    ] {
        let mut all = vec!["fleet", p];
        all.extend(args.iter().copied());
        let (code, out, err) = run(&all);
        assert_eq!(code, 2, "{all:?}: {out}");
        assert!(err.contains(args[0]) && err.contains(words) && err.lines().count() == 1, "{all:?}: {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
