//! The rotor commands of the command-line contract (rotor-model issue).
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::{json, model_file, run};

#[test]
fn default_model_is_the_papers_wheelset() {
    let m = json(&["default-model"]);
    // Paper, Table 2: steel 2.059e11 Pa, 7860 kg/m³, ν 0.3; axle OD 190 / ID 60 mm.
    assert_eq!(m["material"]["youngs_modulus_pa"], 2.059e11);
    assert_eq!(m["material"]["density_kg_m3"], 7860.0);
    assert_eq!(m["shaft"][0]["outer_diameter_m"], 0.19);
    assert_eq!(m["shaft"][0]["inner_diameter_m"], 0.06);
    let total: f64 = m["shaft"].as_array().unwrap().iter().map(|e| e["length_m"].as_f64().unwrap()).sum();
    assert!((total - 1.956).abs() < 1e-12, "journal distance {total}");
    // Track 20 MN/m under each wheel.
    let track: Vec<f64> = m["supports"].as_array().unwrap().iter().map(|s| s["stiffness_vertical_n_m"].as_f64().unwrap()).collect();
    assert_eq!(track.iter().filter(|&&k| k == 20e6).count(), 2);
}

#[test]
fn modes_at_standstill_and_at_speed() {
    let path = model_file("rotor-modes");
    let v = json(&["modes", &path, "--count", "8"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    let f: Vec<f64> = modes.iter().map(|m| m["damped_frequency_hz"].as_f64().unwrap()).collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "ascending: {f:?}");
    let v3 = modes.iter().find(|m| m["label"] == "vertical bending 3").unwrap();
    assert!((v3["frequency_hz"].as_f64().unwrap() - 581.6).abs() < 0.1);
    assert_eq!(v3["plane"], "vertical");
    for key in ["frequency_hz", "damped_frequency_hz", "log_dec", "whirl", "plane", "label"] {
        assert!(!v3[key].is_null(), "{key}");
    }
    // 300 km/h on a 920 mm wheel: Ω = 181.16 rad/s = 1729.95 rpm, the wheelset on its
    // track (contact springs, the creep damper G a b C11 / v = 2.4174e5 N·s/m, written
    // out): the pair is 581.24 Hz (vertical, ζ 8e-4) and 581.76 Hz (ζ 0.026).
    let v = json(&["modes", &path, "--speed-kmh", "300", "--diameter-mm", "920", "--count", "6"]);
    assert!((v["speed_rpm"].as_f64().unwrap() - 1729.945).abs() < 1e-2);
    assert_eq!(v["on_track"], true);
    assert!((v["contact_damping_n_s_per_m"].as_f64().unwrap() - 7.9e10 * 0.01 * 0.005 * 5.10 / (300.0 / 3.6)).abs() < 1e-6);
    assert!(v["creep_law"].as_str().unwrap().contains("Kalker"));
    let m = v["modes"].as_array().unwrap();
    let v3 = m.iter().find(|x| x["label"] == "vertical bending 3").unwrap();
    let on = v3["damped_frequency_hz"].as_f64().unwrap();
    assert!((on - 581.24).abs() < 0.01 && v3["damping_ratio"].as_f64().unwrap() < 1e-3, "{v3}");
    // With --speed-rpm it is the free rotor: the gyroscopic split into backward and
    // forward whirl about 581.6 Hz.
    let free = json(&["modes", &path, "--speed-rpm", "1729.945", "--count", "6"]);
    assert_eq!(free["on_track"], false);
    assert!(free["contact_damping_n_s_per_m"].is_null());
    let m = free["modes"].as_array().unwrap();
    assert_eq!(m[4]["whirl"], "backward");
    assert_eq!(m[5]["whirl"], "forward");
    let (b, fw) = (m[4]["damped_frequency_hz"].as_f64().unwrap(), m[5]["damped_frequency_hz"].as_f64().unwrap());
    assert!(b < 581.6 && fw > 581.6 && (575.0..590.0).contains(&b) && (575.0..590.0).contains(&fw), "{b} {fw}");
    assert!(b < on && on < fw, "{b} < {on} < {fw}");
    let shapes = json(&["modes", &path, "--count", "2", "--shapes"]);
    assert_eq!(shapes["modes"][0]["shape"]["vertical"].as_array().unwrap().len(), 15);
}

#[test]
fn campbell_follows_modes() {
    let path = model_file("rotor-campbell");
    let v = json(&["campbell", &path, "--speeds-rpm", "0:3000:7", "--count", "6"]);
    assert_eq!(v["speeds_rpm"].as_array().unwrap().len(), 7);
    let tracks = v["modes"].as_array().unwrap();
    assert_eq!(tracks.len(), 6);
    let v3 = tracks.iter().find(|t| t["label"] == "vertical bending 3").unwrap();
    let f: Vec<f64> = v3["frequencies_hz"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((f[0] - 581.6).abs() < 0.1);
    // Followed by shape: the forward branch rises with speed.
    assert!(f.windows(2).all(|w| w[1] > w[0]), "{f:?}");
    assert_eq!(v3["whirl"][6], "forward");
    let kmh = json(&["campbell", &path, "--speeds-kmh", "100:350:3", "--diameter-mm", "920", "--count", "2"]);
    assert!((kmh["speeds_rpm"][2].as_f64().unwrap() - 2018.27).abs() < 0.01);
    // Train speeds put the wheelset on its track: the creep damper G a b C11 / v of each speed.
    assert_eq!(kmh["on_track"], true);
    let c: Vec<f64> = kmh["contact_damping_n_s_per_m"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(c.len(), 3);
    assert!((c[0] - 7.9e10 * 0.01 * 0.005 * 5.10 / (100.0 / 3.6)).abs() < 1e-6, "{c:?}");
    assert_eq!(v["on_track"], false);
}

#[test]
fn calibrate_to_a_measured_frequency() {
    let path = model_file("rotor-calibrate");
    let v = json(&[
        "calibrate", &path, "--parameter", "/disks/0/mass_kg,/disks/1/mass_kg", "--range", "250:320",
        "--mode", "vertical bending 3", "--target-hz", "577",
    ]);
    assert!((v["frequency_hz"].as_f64().unwrap() - 577.0).abs() < 0.01);
    assert_eq!(v["model"]["disks"][0]["mass_kg"], v["value"]);
}

#[test]
fn calibrate_to_a_named_or_a_rolling_target() {
    // Issue 25 item 5: the paper's transient f1 (579.56 Hz rolling at 300 km/h) and a
    // measured value on the track, each met by the rolling mode to 1e-3 Hz, the report
    // naming its target; the wheel seats are tuned.
    let path = model_file("rotor-calibrate-target");
    let hubs = "/shaft/1/outer_diameter_m,/shaft/2/outer_diameter_m,/shaft/11/outer_diameter_m,/shaft/12/outer_diameter_m";
    let v = json(&["calibrate", &path, "--parameter", hubs, "--range", "0.25:0.32", "--target", "paper-transient"]);
    assert!((v["frequency_at_target_hz"].as_f64().unwrap() - 579.56).abs() < 1e-3, "{}", v["frequency_at_target_hz"]);
    assert!(v["target"].as_str().unwrap().contains("paper's transient value"));
    assert!((v["frequency_hz"].as_f64().unwrap() - 579.95).abs() < 0.05, "standstill {}", v["frequency_hz"]);
    assert_eq!(v["model"]["shaft"][1]["outer_diameter_m"], v["value"]);
    let v = json(&["calibrate", &path, "--parameter", hubs, "--range", "0.25:0.32", "--target-hz", "578", "--on-track-kmh", "250"]);
    assert!((v["frequency_at_target_hz"].as_f64().unwrap() - 578.0).abs() < 1e-3);
    assert!(v["target"].as_str().unwrap().contains("578 Hz rolling on the track at 250 km/h"), "{}", v["target"]);
    let v = json(&["calibrate", &path, "--parameter", hubs, "--range", "0.25:0.32", "--target", "paper-modal"]);
    assert!((v["frequency_hz"].as_f64().unwrap() - 581.6).abs() < 1e-3);
    for (args, want) in [
        (vec!["--target", "paper"], "--target must be 'paper-modal' or 'paper-transient'"),
        (vec!["--target", "paper-modal", "--target-hz", "580"], "leave out --target-hz"),
        (vec!["--target-hz", "580", "--on-track-kmh", "900"], "--on-track-kmh: speed must be between 1 and 600 km/h"),
    ] {
        let mut a = vec!["calibrate", path.as_str(), "--parameter", hubs, "--range", "0.25:0.32"];
        a.extend(args.iter().copied());
        let (code, _, err) = run(&a);
        assert_eq!(code, 2, "{a:?}");
        assert!(err.contains(want), "{a:?}: {err}");
    }
}

#[test]
fn rotor_errors_are_one_line_exit_2() {
    let path = model_file("rotor-errors");
    let dir = std::path::Path::new(&path).parent().unwrap();
    let bad = dir.join("bad.json");
    let write = |text: &str| std::fs::write(&bad, text).unwrap();
    let bad_s = bad.to_str().unwrap();
    let base = std::fs::read_to_string(&path).unwrap();
    let cases: Vec<(String, Vec<&str>, &str)> = vec![
        (base.replacen("\"name\"", "\"colour\": \"red\", \"name\"", 1), vec!["modes", bad_s], "unknown field `colour`"),
        (base.replacen("\"node\": 2,", "\"node\": 99,", 1), vec!["modes", bad_s], "node must be between 0 and 14"),
        (base.replacen("\"inner_diameter_m\": 0.06", "\"inner_diameter_m\": 0.5", 1), vec!["modes", bad_s], "must be smaller than the outer diameter"),
        (base.replacen("\"length_m\": ", "\"length_m\": -", 1), vec!["modes", bad_s], "shaft[0].length_m"),
        ("{".into(), vec!["modes", bad_s], "model file is not valid"),
        (base.clone(), vec!["modes", bad_s, "--count", "500"], "between 1 and 60"),
        (base.clone(), vec!["modes", bad_s, "--speed-kmh", "300"], "--diameter-mm is missing"),
        (base.clone(), vec!["campbell", bad_s, "--speeds-rpm", "0:100"], "START:STOP:COUNT"),
        (base.clone(), vec!["campbell", bad_s, "--speeds-rpm", "0:100:5000"], "between 2 and 1000"),
        (base.clone(), vec!["calibrate", bad_s, "--parameter", "/nope", "--range", "1:2", "--target-hz", "577"], "no parameter '/nope'"),
        (base.clone(), vec!["modes", "/nonexistent.json"], "cannot read model file"),
    ];
    for (text, args, want) in cases {
        write(&text);
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn transient_form() {
    // f2 = 30 Hz (312.2 km/h on 920 mm), e = 0.5 mm, 0.2 s: named peaks at f2 and
    // near the model's constant frequency (paper, Figure 6: 579.56 Hz).
    let path = model_file("rotor-transient");
    let csv = std::path::Path::new(&path).with_file_name("hist.csv");
    let v = json(&[
        "transient", &path, "--speed-kmh", "312.2", "--duration-s", "0.2", "--eccentricity-mm", "0.5",
        "--csv", csv.to_str().unwrap(),
    ]);
    // f2 = v / (π D) = (312.2 / 3.6) / (π 0.92) = 30.00494 Hz (closed form; achieved 7e-15 Hz).
    let f2 = 312.2 / 3.6 / (std::f64::consts::PI * 0.92);
    assert!((v["rotation_frequency_hz"].as_f64().unwrap() - f2).abs() < 1e-9 * f2);
    let peaks = v["peaks"].as_array().unwrap();
    assert_eq!(peaks[0]["name"], "rotation frequency f2");
    // The interpolated spectral peak: achieved 6.5e-4 Hz from f2.
    assert!((peaks[0]["frequency_hz"].as_f64().unwrap() - f2).abs() < 6.5e-3, "{}", peaks[0]["frequency_hz"]);
    assert!(peaks[1]["name"].as_str().unwrap().starts_with("constant frequency"));
    // Against the eigen solution (581.6 Hz at standstill): the 0.2 s run's bins are
    // 1 / 0.2 s = 5 Hz wide, and at this speed the mode is a backward/forward pair
    // (578.5 / 584.1 Hz from `modes`) about one bin apart, which the run cannot
    // resolve, so the bound is one bin. Achieved 584.89 Hz, 3.3 Hz off.
    assert!((peaks[1]["frequency_hz"].as_f64().unwrap() - 581.6).abs() <= 1.0 / 0.2, "{}", peaks[1]["frequency_hz"]);
    assert_eq!(v["contact_losses"], 0);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("time_s,wheel0_node2_vertical_m"));
    assert_eq!(text.lines().count(), 10_002);
    let (code, _, err) = run(&["transient", &path, "--speed-kmh", "300", "--time-step-s", "1"]);
    assert_eq!(code, 2);
    assert!(err.contains("time step must be between"), "{err}");
}

#[test]
fn modes_and_campbell_take_cross_coupled_supports() {
    // Friswell Ex. 5.9.4 as ROSS's rotor_example6(6) (tests/rotor_validation.rs, case I):
    // the model file's cross terms k_xy = 5e5 N/m (stiffness_longitudinal_vertical_n_m)
    // go through `modes` and `campbell` to the state-space solve. ROSS 2.3.0 at 4000 rpm:
    // 14.16489501 Hz damped with log dec −0.1685937004 (a growing mode), 13.39716387 Hz
    // with +0.140481859. Achieved 4e-10 in the library test; the CLI prints the same numbers.
    let disk = |node: usize, od: f64| {
        let d = wheel_polygon_core::rotor::Disk::from_geometry(node, 7810.0, 0.07, 0.05, od);
        serde_json::json!({"node": node, "mass_kg": d.mass_kg, "polar_inertia_kg_m2": d.polar_inertia_kg_m2,
                           "diametral_inertia_kg_m2": d.diametral_inertia_kg_m2})
    };
    let bearing = |node: usize| serde_json::json!({"node": node, "stiffness_longitudinal_n_m": 1e6, "stiffness_vertical_n_m": 1e6,
                                                    "stiffness_longitudinal_vertical_n_m": 5e5});
    let model = serde_json::json!({
        "name": "Friswell 5.9.4", "material": {"density_kg_m3": 7810.0, "youngs_modulus_pa": 2.11e11, "poisson_ratio": 2.11e11 / (2.0 * 8.12e10) - 1.0},
        "shear_deformation": true, "rotary_inertia": true, "gyroscopic": true,
        "shaft": vec![serde_json::json!({"length_m": 0.25, "outer_diameter_m": 0.05, "inner_diameter_m": 0.0}); 6],
        "disks": [disk(2, 0.28), disk(4, 0.35)], "supports": [bearing(0), bearing(6)]
    });
    let dir = std::env::temp_dir().join(format!("wp-cli-{}-cross", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("friswell-5-9-4.json");
    std::fs::write(&path, model.to_string()).unwrap();
    let path = path.to_str().unwrap();
    // Eight modes: their converged basis is the whole 28-DOF model. (With --count 2 the
    // basis stops at 18 modes, capped at BASIS_CAP_FACTOR times the second mode, and the
    // lowest pair is 2.9e-5 low: inside the reduced solve's 1e-4 bound, not ROSS's 1e-6.)
    let v = json(&["modes", path, "--speed-rpm", "4000", "--count", "8"]);
    let m = v["modes"].as_array().unwrap();
    let got: Vec<(f64, f64)> = m.iter().map(|x| (x["damped_frequency_hz"].as_f64().unwrap(), x["log_dec"].as_f64().unwrap())).collect();
    for ((f, d), (fr, dr)) in got.iter().zip([(13.39716387, 0.140481859), (14.16489501, -0.1685937004)]) {
        assert!((f - fr).abs() < 1e-6 * fr && (d - dr).abs() < 1e-6, "{got:?}");
    }
    let c = json(&["campbell", path, "--speeds-rpm", "0:4000:5", "--count", "8"]);
    let last: Vec<f64> = c["modes"].as_array().unwrap().iter().map(|t| t["log_dec"][4].as_f64().unwrap()).collect();
    assert!(last.iter().any(|&d| (d + 0.1685937004).abs() < 1e-6), "{last:?}");
}
