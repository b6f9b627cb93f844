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
