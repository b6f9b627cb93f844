//! The wear commands of the command-line contract (transient/wear issue).
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::{json, model_file, run};

#[test]
fn wear_form() {
    let path = model_file("wear-wear");
    // The paper mode at 263 km/h (the model's v_23): a 23-lobed polygon.
    let v = json(&["wear", &path, "--speed-kmh", "263"]);
    assert_eq!(v["dominant_order"], 23);
    let orders = v["orders"].as_array().unwrap();
    assert_eq!(orders.len(), 60);
    assert_eq!(orders[0]["order"], 1);
    for o in orders {
        assert!(o["amplitude_um"].as_f64().unwrap() >= 0.0 && o["level_db"].as_f64().is_some());
    }
    assert_eq!(v["profile_um"].as_array().unwrap().len(), 720);
    // The largest order ≥ 10 is the dominant one, and its level is 20 log10(A/√2).
    let a = orders[22]["amplitude_um"].as_f64().unwrap();
    assert_eq!(v["dominant_amplitude_um"].as_f64().unwrap(), a);
    assert!((orders[22]["level_db"].as_f64().unwrap() - 20.0 * (a / 2f64.sqrt()).log10()).abs() < 1e-9);
    // Distance or revolutions; the feedback mode with the fast engine.
    // By default the 20 mapped revolutions are repeated to 10,000 km; --revolutions alone maps just them.
    assert_eq!(v["distance_km"], 10000.0);
    let run = json(&["wear", &path, "--speed-kmh", "263", "--revolutions", "20"]);
    let scale = 10_000e3 / (std::f64::consts::PI * 0.92) / 20.0;
    assert!((a / run["dominant_amplitude_um"].as_f64().unwrap() / scale - 1.0).abs() < 1e-9);
    let few = json(&["wear", &path, "--speed-kmh", "263", "--revolutions", "5"]);
    assert_eq!(few["revolutions_simulated"], 6);
    let fb = json(&["wear", &path, "--speed-kmh", "300", "--mode", "feedback", "--engine", "frequency", "--distance-km", "10000", "--step-km", "2000"]);
    assert_eq!(fb["mode"], "feedback");
    assert_eq!(fb["growth"].as_array().unwrap().len(), 6);
    // Each order's growth rate and the distance to the alarm (issue 14): the alarm is
    // the option's, and moving it 10 dB up moves every growing order's distance by
    // 10 dB / its rate × 10,000 km.
    let at = |alarm: &str| json(&["wear", &path, "--speed-kmh", "263.1", "--mode", "feedback", "--engine", "frequency", "--alarm-db", alarm]);
    let (a20, a30) = (at("20"), at("30"));
    assert_eq!(a30["alarm_level_db"], 30.0);
    let o23 = |v: &serde_json::Value| v["order_growth"][22].clone();
    let rate = o23(&a20)["growth_db_per_10000km"].as_f64().unwrap();
    let (d20, d30) = (o23(&a20)["distance_to_alarm_km"].as_f64().unwrap(), o23(&a30)["distance_to_alarm_km"].as_f64().unwrap());
    assert!(rate > 20.0 && ((d30 - d20) - 10.0 / rate * 1e4).abs() < 1e-6 * d30, "{rate} {d20} {d30}");
    // Past the linear model's limit the loop stops, and the last step says so.
    let steps = a20["growth"].as_array().unwrap();
    assert_eq!(steps.last().unwrap()["within_model"], false);
    assert!(steps.len() < 11, "stopped before 50,000 km");
    // Contact from Hertz at the wheel load: a ≈ 6.4 mm, b ≈ 4.8 mm at 70 kN instead of 10 × 5 mm.
    let hertz = json(&["wear", &path, "--speed-kmh", "263", "--contact", "hertz"]);
    assert_eq!(hertz["dominant_order"], 23);
    let literal = json(&["wear", &path, "--speed-kmh", "263", "--wear-form", "paper"]);
    assert!(literal["law"].as_str().unwrap().contains("as printed"));
}

#[test]
fn wear_sweep_form() {
    let path = model_file("wear-sweep");
    let v = json(&["wear-sweep", &path, "--speeds-kmh", "262:264:3"]);
    assert_eq!(v["speeds_kmh"], serde_json::json!([262.0, 263.0, 264.0]));
    let orders = v["dominant_order"].as_array().unwrap();
    assert_eq!(orders[1], 23);
    let amps: Vec<f64> = v["dominant_amplitude_um"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(amps[1] > amps[0] && amps[1] > amps[2], "{amps:?}");
    let fb = json(&["wear-sweep", &path, "--speeds-kmh", "240:350:12", "--mode", "feedback", "--engine", "frequency"]);
    assert_eq!(fb["dominant_order"].as_array().unwrap().len(), 12);
}

#[test]
fn wear_errors_are_one_line_with_status_2() {
    let path = model_file("wear-errors");
    for (args, says) in [
        (vec!["wear", &path], "--speed-kmh is missing"),
        (vec!["wear", &path, "--speed-kmh", "9000"], "speed"),
        (vec!["wear", &path, "--speed-kmh", "300", "--mode", "fast"], "--mode"),
        (vec!["wear", &path, "--speed-kmh", "300", "--engine", "gpu"], "--engine"),
        (vec!["wear", &path, "--speed-kmh", "300", "--distance-km", "10", "--revolutions", "3"], "not both"),
        (vec!["wear", &path, "--speed-kmh", "300", "--revolutions", "100000"], "400"),
        (vec!["wear", &path, "--speed-kmh", "300", "--distance-km", "-5"], "distance"),
        (vec!["wear", &path, "--speed-kmh", "300", "--mode", "feedback", "--step-km", "1"], "200"),
        (vec!["wear", &path, "--speed-kmh", "300", "--time-step-s", "abc"], "number"),
        (vec!["wear", "/nonexistent.json", "--speed-kmh", "300"], "cannot read"),
        (vec!["wear-sweep", &path, "--speeds-kmh", "350:240:3"], "--speeds-kmh: the speeds must rise from START to STOP"),
        (vec!["wear-sweep", &path, "--speeds-kmh", "240:350:100000"], "400"),
        (vec!["wear-sweep", &path], "--speeds-kmh is missing"),
        (vec!["wear", &path, "--speed-kmh", "300", "--contact", "rigid"], "--contact"),
        (vec!["wear", &path, "--speed-kmh", "300", "--mode", "feedback", "--alarm-db", "150"], "--alarm-db"),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}
