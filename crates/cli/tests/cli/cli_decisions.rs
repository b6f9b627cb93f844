//! Issue 13: the decisions on the command line (`order`'s action line,
//! `plan-turning`), each number checked against the closed form of the paper's
//! rule, v_N = π D f1 / N (bands for f1 ± tolerance), or a brute-force scan.
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use std::f64::consts::PI;

use serde_json::Value;

/// Order N's band of speeds at D for f1 ± tol, km/h.
fn speed_band(d_mm: f64, f: f64, tol: f64, n: f64) -> (f64, f64) {
    (3.6 * PI * d_mm * 1e-3 * (f - tol) / n, 3.6 * PI * d_mm * 1e-3 * (f + tol) / n)
}
/// Order N's band of diameters at v for f1 ± tol, mm: (small end, large end).
fn diameter_band(v_kmh: f64, f: f64, tol: f64, n: f64) -> (f64, f64) {
    (1e3 * n * v_kmh / 3.6 / (PI * (f + tol)), 1e3 * n * v_kmh / 3.6 / (PI * (f - tol)))
}
/// On a band: some N with |f1 − N f2| ≤ tol.
fn on(d_mm: f64, v_kmh: f64, f: f64, tol: f64) -> bool {
    let f2 = v_kmh / 3.6 / (PI * d_mm * 1e-3);
    let n = (f / f2).round().max(1.0);
    (f - n * f2).abs() <= tol
}
fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn the_issue_example_880_mm_at_300_kmh() {
    let v = common::json(&["order", "--diameter-mm", "880", "--speed-kmh", "300", "--diameter-wear-mm-per-100000km", "2"]);
    assert_eq!(v["status"], "near");
    let avoid = v["avoid_speeds_kmh"].as_array().unwrap();
    assert_eq!(avoid.len(), 2);
    let (lo, hi) = speed_band(880.0, 580.0, 5.0, 19.0);
    assert_eq!(avoid[0]["order"], 19);
    assert!(close(num(&avoid[0]["from_kmh"]), lo, 1e-9) && close(num(&avoid[0]["to_kmh"]), hi, 1e-9));
    assert!(close(lo, 301.2, 0.05) && close(hi, 306.4, 0.05));
    assert!(close(num(&v["speed_margin_kmh"]), lo - 300.0, 1e-9) && close(lo - 300.0, 1.2, 0.05));
    let (lo20, hi20) = speed_band(880.0, 580.0, 5.0, 20.0);
    assert_eq!(avoid[1]["order"], 20);
    assert!(close(num(&avoid[1]["from_kmh"]), lo20, 1e-9) && close(num(&avoid[1]["to_kmh"]), hi20, 1e-9));
    assert!(close(lo20, 286.1, 0.05) && close(hi20, 291.1, 0.05));
    let next = &v["next_band"];
    assert_eq!(next["order"], 19);
    let enters = diameter_band(300.0, 580.0, 5.0, 19.0).1;
    assert!(close(num(&next["enters_at_diameter_mm"]), enters, 1e-9) && close(enters, 876.5, 0.05));
    assert!(close(num(&next["diameter_wear_mm"]), 880.0 - enters, 1e-9));
    assert!(close(num(&v["distance_to_next_band_km"]), (880.0 - enters) / 2.0 * 1e5, 1e-6));
    let s = v["sentence"].as_str().unwrap();
    assert!(s.contains("1.2 km/h below the 19-lobe band") && s.contains("876.5 mm: 3.5 mm of wear, about 175,000 km"), "{s}");
    // The band's centre is 868.9 mm; the band begins 3.5 mm below the wheel, not 11 mm.
    assert!(close(1e3 * 19.0 * 300.0 / 3.6 / (PI * 580.0), 868.9, 0.05));
}

#[test]
fn action_lines_agree_with_the_closed_form_on_many_wheels() {
    for (d, speed, freqs, tol) in [
        (880.0, 300.0, "580", 5.0),
        (915.0, 250.0, "580,300", 2.0),
        (850.0, 330.0, "585.5", 8.0),
        (905.0, 200.0, "616,50", 0.5),
        (831.0, 280.0, "580", 5.0),
        (862.0, 304.0, "580", 5.0),
    ] {
        let args = [
            "order", "--diameter-mm", &d.to_string(), "--speed-kmh", &speed.to_string(), "--frequency-hz", freqs,
            "--tolerance-hz", &tol.to_string(),
        ];
        let v = common::json(&args);
        let lines = v["per_frequency"].as_array().unwrap();
        assert_eq!(lines.len(), freqs.split(',').count());
        assert_eq!(lines[0]["status"], v["status"]);
        for line in lines {
            let f = num(&line["frequency_hz"]);
            let is_on = on(d, speed, f, tol);
            assert_eq!(line["status"] == "on", is_on, "{d} {speed} {f}");
            let m = num(&line["order"]);
            for b in line["avoid_speeds_kmh"].as_array().unwrap() {
                let n = num(&b["order"]);
                let (lo, hi) = speed_band(d, f, tol, n);
                assert!(close(num(&b["from_kmh"]), lo, 1e-9) && close(num(&b["to_kmh"]), hi, 1e-9));
                match b["side"].as_str().unwrap() {
                    // The nearest band wholly above: the next lower order's band starts below v.
                    "above" => assert!(lo > speed && speed_band(d, f, tol, n + 1.0).0 <= speed, "{b}"),
                    "below" => assert!(hi < speed && speed_band(d, f, tol, n - 1.0).1 >= speed, "{b}"),
                    _ => assert!(lo <= speed && speed <= hi && (n - m).abs() < 2.0, "{b}"),
                }
            }
            // Next band: the first diameter below, scanned in 1 µm steps, that is on a band.
            let mut x = match line["in_band"].as_object() {
                Some(b) => num(&b["leaves_at_diameter_mm"]) - 1e-3,
                None => d,
            };
            while x >= 830.0 && !on(x, speed, f, tol) {
                x -= 1e-3;
            }
            match line["next_band"].as_object() {
                Some(n) => {
                    let e = num(&n["enters_at_diameter_mm"]);
                    assert!(close(e, x, 1.1e-3), "{d} {speed} {f}: {e} vs scan {x}");
                    assert!(close(e, diameter_band(speed, f, tol, num(&n["order"])).1, 1e-9));
                }
                None => assert!(x < 830.0 + 1e-3),
            }
            // Life: the share of 830–920 mm inside bands, by a 10 µm scan.
            let steps = 9_000;
            let inside = (0..steps).filter(|i| on(830.0 + (f64::from(*i) + 0.5) * 0.01, speed, f, tol)).count();
            let frac = num(&line["life"]["in_band_fraction"]);
            assert!(close(frac, inside as f64 / f64::from(steps), 2e-4), "{d} {speed} {f}: {frac}");
        }
    }
}

#[test]
fn plan_turning_matches_a_brute_force_scan_and_its_rule() {
    let v = common::json(&[
        "plan-turning", "--diameter-mm", "880", "--speed-kmh", "300,250", "--frequency-hz", "580,600", "--min-cut-mm", "4",
        "--max-extra-cut-mm", "15", "--step-mm", "0.5", "--diameter-wear-mm-per-100000km", "1.2",
    ]);
    let cands = v["candidates"].as_array().unwrap();
    assert_eq!(cands.len(), 31);
    let any_on = |x: f64| [300.0, 250.0].iter().any(|&s| [580.0, 600.0].iter().any(|&f| on(x, s, f, 5.0)));
    for c in cands {
        let d = num(&c["diameter_mm"]);
        let mut x = d;
        while x >= 830.0 && !any_on(x) {
            x -= 1e-3;
        }
        let clear = (d - x.max(830.0)).max(0.0);
        assert!(close(num(&c["clear_wear_mm"]), clear, 1.1e-3), "{d}: {} vs {clear}", c["clear_wear_mm"]);
        assert_eq!(c["status"] == "on", any_on(d));
        assert!(close(num(&c["cut_mm"]), 880.0 - d, 1e-9));
        assert!(close(num(&c["clear_distance_km"]), num(&c["clear_wear_mm"]) / 1.2 * 1e5, 1e-6));
    }
    // pays-back: the first deeper cut whose gain is at least its extra cut.
    let w0 = num(&cands[0]["clear_wear_mm"]);
    let want = cands
        .iter()
        .find(|c| num(&c["extra_cut_mm"]) > 0.0 && num(&c["clear_wear_mm"]) - w0 >= num(&c["extra_cut_mm"]))
        .unwrap_or(&cands[0]);
    assert_eq!(v["recommended"]["diameter_mm"], want["diameter_mm"]);
    assert_eq!(v["recommended"]["rule"], "pays-back");
    let most = common::json(&[
        "plan-turning", "--diameter-mm", "880", "--speed-kmh", "300,250", "--frequency-hz", "580,600", "--min-cut-mm", "4",
        "--max-extra-cut-mm", "15", "--rule", "most-clear",
    ]);
    let best = most["candidates"].as_array().unwrap().iter().map(|c| num(&c["clear_wear_mm"])).fold(0.0, f64::max);
    let chosen = most["candidates"].as_array().unwrap().iter().find(|c| c["diameter_mm"] == most["recommended"]["diameter_mm"]).unwrap();
    assert_eq!(num(&chosen["clear_wear_mm"]), best);
}

#[test]
fn bad_decision_options_name_the_option_and_range() {
    for (args, want) in [
        (vec!["order", "--diameter-mm", "880", "--speed-kmh", "300", "--limit-mm", "930"], "--limit-mm: limit diameter must be smaller than the new-wheel diameter (920 mm)"),
        (vec!["order", "--diameter-mm", "880", "--speed-kmh", "300", "--diameter-wear-mm-per-100000km", "0"], "--diameter-wear-mm-per-100000km: diameter wear rate must be above 0 and at most 100 mm per 100,000 km"),
        (vec!["order", "--diameter-mm", "880", "--speed-kmh", "300", "--new-mm", "2000"], "--new-mm: wheel diameter must be between 300 and 1500 mm"),
        (vec!["plan-turning", "--diameter-mm", "880", "--min-cut-mm", "2"], "--speed-kmh is missing"),
        (vec!["plan-turning", "--diameter-mm", "880", "--speed-kmh", "300"], "--min-cut-mm is missing"),
        (vec!["plan-turning", "--diameter-mm", "880", "--speed-kmh", "300", "--min-cut-mm", "2", "--rule", "deep"], "--rule: rule must be one of pays-back, most-clear, min-cut"),
        (vec!["plan-turning", "--diameter-mm", "880", "--speed-kmh", "300", "--min-cut-mm", "2", "--step-mm", "0"], "--step-mm: candidate step must be between 0.01 and 50 mm"),
        (vec!["plan-turning", "--diameter-mm", "880", "--speed-kmh", "300,0", "--min-cut-mm", "2"], "--speed-kmh"),
    ] {
        let (code, _, err) = common::run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}
