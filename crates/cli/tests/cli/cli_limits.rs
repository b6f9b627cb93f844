//! Issue 12's runaway jobs, coarse time steps, tiny speeds and messages in the
//! wrong unit, as the command line meets them: each is refused before any work
//! (fast: the unrefused runs took 18 s to 6 min, or gigabytes), with exit status
//! 2 and one line on stderr that names the option typed and gives the estimate
//! and the limit, or the allowed range (docs/hardening.md, "Work per job").
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use std::time::{Duration, Instant};

use common::{model_file, run};

/// Most time a refusal may take (debug build, a loaded machine): the refused jobs
/// themselves would take from 18 s to minutes natively in release.
const FAST: Duration = Duration::from_secs(10);

/// Runs `args`, expecting a refusal: exit status 2, nothing on stdout, one line on
/// stderr holding each of `want`, and quick. The line, for further checks.
fn refused(args: &[&str], want: &[&str]) -> String {
    let t = Instant::now();
    let (code, out, err) = run(args);
    let took = t.elapsed();
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?} wrote {} bytes on stdout", out.len());
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("wheel-polygon: "), "{err}");
    for w in want {
        assert!(err.contains(w), "{args:?}: '{w}' not in: {err}");
    }
    assert!(took < FAST, "{args:?} took {took:?} to be refused");
    assert!(err.len() < 600, "{args:?}: a {}-character message", err.len());
    err
}

/// A copy of the default wheelset with its 14 shaft elements cut into 60 (the
/// model file's limit), disks and supports at the same places.
fn sixty_element_model(tag: &str) -> String {
    let path = model_file(tag);
    let mut m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let shaft = m["shaft"].as_array().unwrap().clone();
    assert_eq!(shaft.len(), 14);
    let mut pieces = vec![4usize; 14];
    for p in pieces.iter_mut().step_by(4) {
        *p += 1;
    }
    assert_eq!(pieces.iter().sum::<usize>(), 60);
    let mut node = vec![0usize];
    let mut out = Vec::new();
    for (e, &k) in shaft.iter().zip(&pieces) {
        for _ in 0..k {
            let mut piece = e.clone();
            piece["length_m"] = (e["length_m"].as_f64().unwrap() / k as f64).into();
            out.push(piece);
        }
        node.push(node.last().unwrap() + k);
    }
    m["shaft"] = out.into();
    for list in ["disks", "supports"] {
        for item in m[list].as_array_mut().unwrap() {
            let n = item["node"].as_u64().unwrap() as usize;
            item["node"] = node[n].into();
        }
    }
    let path60 = path.replace("wheelset.json", "wheelset60.json");
    std::fs::write(&path60, m.to_string()).unwrap();
    path60
}

#[test]
fn a_feedback_run_over_a_million_km_is_refused_with_its_estimate() {
    let m = model_file("limits-feedback");
    let args = ["wear", &m, "--speed-kmh", "263", "--mode", "feedback", "--distance-km", "1e6", "--revolutions", "400"];
    let e = refused(&args, &["--revolutions: ", "wheel revolutions", "operations", "more than the 4.00e9", "frequency engine"]);
    // The revolutions the run would integrate: 10 settling and 400 at each of 200 steps.
    assert!(e.contains("80,010 wheel revolutions"), "{e}");
}

#[test]
fn a_campbell_diagram_of_1000_speeds_and_60_modes_on_60_elements_is_refused() {
    let m = sixty_element_model("limits-campbell");
    refused(
        &["campbell", &m, "--speeds-rpm", "0:3000:1000", "--count", "60"],
        &["--count: ", "Campbell diagram", "60 modes over 1000 speeds", "operations", "more than the 8.00e9", "fewer speeds"],
    );
}

#[test]
fn the_readme_sweep_in_the_time_domain_is_refused_and_points_at_the_frequency_engine() {
    let m = model_file("limits-sweep");
    refused(
        &["wear-sweep", &m, "--speeds-kmh", "240:350:111", "--mode", "feedback"],
        &["--speeds-kmh: ", "111 speeds", "operations", "more than the 1.60e10", "--engine frequency"],
    );
}

#[test]
fn slow_and_finely_stepped_wear_runs_are_refused() {
    let m = model_file("limits-slow");
    refused(&["wear", &m, "--speed-kmh", "1"], &["--speed-kmh: ", "at 1 km/h", "time steps", "more than the 4.00e9"]);
    refused(&["wear", &m, "--speed-kmh", "262", "--time-step-s", "1e-7"], &["--time-step-s: ", "time steps", "more than the 4.00e9"]);
}

#[test]
fn time_steps_that_cannot_resolve_the_modes_or_the_orders_are_refused() {
    let m = model_file("limits-step");
    // 1 ms puts the modes kept (up to 2940 Hz) far above the Nyquist frequency.
    refused(&["wear", &m, "--speed-kmh", "262", "--time-step-s", "1e-3"], &["--time-step-s: ", "time step must be at most", "Hz", "got 0.001"]);
    // 600 km/h on a 300 mm wheel: order 60 passes at 10.6 kHz, 5 steps per lobe at
    // the default step (once reported as "order 45, 317 µm"). Typed, it is refused...
    let e = refused(
        &["wear", &m, "--speed-kmh", "600", "--diameter-mm", "300", "--time-step-s", "2e-5"],
        &["--time-step-s: ", "order 60", "analyse orders up to 28"],
    );
    assert!(e.contains("steps per period"), "{e}");
    // ... and the default is made fine enough.
    let v = common::json(&["wear", &m, "--speed-kmh", "600", "--diameter-mm", "300"]);
    let dt = v["time_step_s"].as_f64().unwrap();
    assert!(dt <= 1.0 / (10.0 * 60.0 * 600.0 / 3.6 / (std::f64::consts::PI * 0.3)), "{dt}");
    // A transient run at about 6 steps per revolution.
    refused(
        &["transient", &m, "--speed-kmh", "600", "--diameter-mm", "300", "--time-step-s", "1e-3"],
        &["--time-step-s: ", "time step must be at most", "the highest mode kept"],
    );
}

#[test]
fn tiny_speeds_are_below_the_minimum_speed_not_overflowing_orders() {
    for v in ["1e-6", "1e-308", "0.0001", "0.999"] {
        let e = refused(&["order", "--diameter-mm", "915", "--speed-kmh", v], &["--speed-kmh: ", "between 1 and 600 km/h"]);
        assert!(!e.contains("4294967295"), "{e}");
    }
    let e = refused(&["order", "--diameter-mm", "915", "--speed-kmh", "1e-308"], &["got 1e-308"]);
    assert!(e.len() < 120, "{e}");
    // Critical diameters at crawling speeds: 1.36 GB of rows, 1.1 GB of JSON before.
    for v in ["1e-3", "0.0001"] {
        refused(
            &["critical-diameters", "--speed-kmh", v, "--frequency-hz", "5000", "--diameter-range-mm", "300-1500"],
            &["--speed-kmh: ", "between 1 and 600 km/h"],
        );
    }
    // At the minimum speed the table would still hold 67,859 rows.
    refused(
        &["critical-diameters", "--speed-kmh", "1", "--frequency-hz", "5000", "--diameter-range-mm", "300-1500"],
        &["--diameter-range-mm: ", "67,859 critical diameters", "more than the 1,600"],
    );
}

#[test]
fn a_fleet_wheel_at_a_tiny_speed_is_refused_not_ranked_first() {
    let dir = std::env::temp_dir().join(format!("wp-cli-{}-limits-fleet", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("fleet.csv");
    std::fs::write(&path, "wheel_id,diameter_mm,speed_kmh\nA,915,300\nB,915,1e-300\n").unwrap();
    refused(&["fleet", path.to_str().unwrap(), "--frequency-hz", "580"], &["line 3", "between 1 and 600 km/h"]);
}

#[test]
fn options_are_checked_in_the_unit_typed() {
    let m = model_file("limits-units");
    let e = refused(&["transient", &m, "--speed-kmh", "300", "--eccentricity-mm", "11"], &["--eccentricity-mm: ", "between 0 and 10 mm", "got 11"]);
    assert!(!e.contains("0.011") && !e.contains(" m,") && !e.contains("--eccentricity-m:"), "{e}");
    let e = refused(&["wear", &m, "--speed-kmh", "262", "--eccentricity-mm", "11"], &["--eccentricity-mm: ", "between 0 and 10 mm"]);
    assert!(!e.contains("0.011"), "{e}");
    let e = refused(&["transient", &m, "--speed-kmh", "300", "--wheel-load-kn", "0"], &["--wheel-load-kn: ", "above 0 and at most 500 kN", "got 0"]);
    assert!(!e.contains(" N") && !e.contains("--wheel-load-n"), "{e}");
    refused(&["wear", &m, "--speed-kmh", "262", "--time-step-s", "NaN"], &["--time-step-s: ", "between 1e-7 and 0.001 s", "got NaN"]);
    refused(&["transient", &m, "--speed-kmh", "300", "--duration-s", "x"], &["--duration-s: ", "above 0 and at most 20 s"]);
    // Every wear option gives its range, and echoes a huge value compactly.
    for (option, value, range) in [
        ("--distance-km", "NaN", "above 0 and at most 2000000 km"),
        ("--step-km", "-1", "above 0 and at most 2000000 km"),
        ("--traction-creepage", "1e308", "between -0.1 and 0.1, got 1e308"),
        ("--rail-roughness-db", "1e308", "between -60 and 40 dB re 1 µm, got 1e308"),
        ("--initial-roughness-db", "x", "between -60 and 40 dB re 1 µm"),
        ("--revolutions", "2.5", "whole number between 1 and 400"),
    ] {
        refused(&["wear", &m, "--speed-kmh", "262", "--mode", "feedback", option, value], &[&format!("{option}: "), range]);
    }
}

#[test]
fn orders_take_one_order_or_a_range_and_say_so() {
    let (code, out, err) = run(&["critical-speeds", "--diameter-mm", "920", "--frequency-hz", "580", "--orders", "15"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v["critical_speeds"].as_array().unwrap();
    assert_eq!(rows.len(), 1);
    assert_eq!(rows[0]["order"], 15);
    let e = refused(&["critical-speeds", "--diameter-mm", "920", "--orders", "x"], &["--orders: ", "between 1 and 200", "like 15-30"]);
    assert!(!e.contains("()"), "{e}");
    refused(&["critical-speeds", "--diameter-mm", "920", "--orders", "15.5"], &["--orders: ", "whole numbers", "like 15-30"]);
    let e = refused(&["critical-diameters", "--speed-kmh", "300", "--diameter-range-mm", "900"], &["--diameter-range-mm: ", "like 830-920 mm", "between 300 and 1500 mm"]);
    assert!(!e.contains("()"), "{e}");
}

#[test]
fn huge_values_are_echoed_compactly() {
    let e = refused(&["order", "--diameter-mm", "1e308", "--speed-kmh", "300"], &["--diameter-mm: ", "between 300 and 1500 mm", "got 1e308"]);
    assert!(e.len() < 120, "{e}");
    let e = refused(&["order", "--diameter-mm", "915", "--speed-kmh", "-1e300"], &["--speed-kmh: ", "got -1e300"]);
    assert!(e.len() < 120, "{e}");
}
