//! The command line's refusals as a user meets them (issue 12, "Messages"): every
//! bad input gives one line on stderr starting `wheel-polygon: `, exit status 2, a
//! readable length, and names only options the command has (as its `--help`
//! lists them) or the file and the field in it. The class is tested over many bad
//! inputs of every command, not only the examples.

use crate::common;

use std::collections::BTreeSet;
use std::path::PathBuf;

use common::run;

/// A fresh directory for this test's files.
fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wp-messages-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The long options `wheel-polygon COMMAND --help` lists.
fn options_of(command: &str) -> BTreeSet<String> {
    let (code, out, _) = run(&[command, "--help"]);
    assert_eq!(code, 0, "{command} --help");
    out.lines()
        .filter_map(|l| l.trim_start().strip_prefix("-h, ").or(Some(l.trim_start())))
        .filter(|l| l.starts_with("--"))
        .map(|l| l.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-')).next().unwrap_or_default().to_string())
        .collect()
}

/// Every `--word` in `text`.
fn dashed_words(text: &str) -> Vec<String> {
    let mut words = Vec::new();
    let b: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i + 2 < b.len() {
        if b[i] == '-' && b[i + 1] == '-' && (i == 0 || !b[i - 1].is_ascii_alphanumeric() && b[i - 1] != '-') && b[i + 2].is_ascii_alphabetic() {
            let mut j = i + 2;
            while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == '-') {
                j += 1;
            }
            words.push(b[i..j].iter().collect());
            i = j;
        } else {
            i += 1;
        }
    }
    words
}

/// The arguments for a failure message, each cut to 60 characters.
fn shown(args: &[&str]) -> Vec<String> {
    args.iter().map(|a| a.chars().take(60).collect()).collect()
}

/// Checks one refusal against the contract and returns its message.
fn refused(full: &[&str]) -> String {
    let (code, out, err) = run(full);
    let args = shown(full);
    let err: String = err.chars().take(3000).collect();
    assert_eq!(code, 2, "{args:?} should be refused with status 2: {err}");
    assert!(out.is_empty(), "{args:?} printed on stdout: {out}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    let line = err.trim_end();
    assert!(line.starts_with("wheel-polygon: "), "{args:?}: {line}");
    assert!(line.chars().count() <= 2400, "{args:?}: {} characters", line.chars().count());
    let command = full[0];
    let known = options_of(command);
    for word in dashed_words(line) {
        // An unknown option the user typed may be echoed (by its start, when long).
        let typed = full.iter().any(|a| a.starts_with(word.as_str()));
        assert!(known.contains(&word) || typed, "{args:?}: the message names {word}, which '{command}' does not have ({known:?}): {line}");
    }
    line.to_string()
}

fn model(d: &std::path::Path, name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let (_, out, _) = run(&["default-model"]);
    let mut m: serde_json::Value = serde_json::from_str(&out).unwrap();
    edit(&mut m);
    let p = d.join(name);
    std::fs::write(&p, serde_json::to_string(&m).unwrap()).unwrap();
    p.to_str().unwrap().to_string()
}

fn file(d: &std::path::Path, name: &str, text: &str) -> String {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn every_refusal_is_one_line_naming_only_options_the_command_has() {
    let d = dir("class");
    let good = model(&d, "good.json", |_| {});
    let bad = model(&d, "bad.json", |m| {
        m["disks"][0]["mass_kg"] = serde_json::json!(-1.0);
        m["shaft"][0]["length_m"] = serde_json::json!(0.0);
    });
    let short = file(&d, "short.csv", "angle_deg,deviation_um\n0,1\n");
    let header = file(&d, "header.csv", "x,y\n1,2\n");
    let fleet = file(&d, "fleet.csv", "wheel_id,diameter_mm,speed_kmh\nA,abc,300\nB,880,-5\n");
    let records = file(&d, "records.csv", "diameter_mm,speed_kmh,order\n880,300,x\n");
    let not_json = file(&d, "not.json", "{\"name\": 1}");
    let cases: Vec<Vec<&str>> = vec![
        vec!["order", "--diameter-mm", "abc"],
        vec!["order", "--diameter-mm", "1e308"],
        vec!["order", "--diameter-mm", "880", "--speed-kmh", "-3"],
        vec!["order", "--frequency-hz", "NaN"],
        vec!["order", "--bogus", "1"],
        vec!["critical-speeds", "--tolerance-hz", "-1"],
        vec!["critical-speeds", "--speed-range-kmh", "300-100"],
        vec!["critical-diameters", "--diameter-range-mm", "x"],
        vec!["estimate-frequency", "--records", &records],
        vec!["estimate-frequency", "--records", "/nonexistent/records.csv"],
        vec!["modes", &bad],
        vec!["modes", &not_json],
        vec!["modes", &good, "--count", "0"],
        vec!["modes", &good, "--speed-kmh", "300"],
        vec!["modes", "/nonexistent/model.json"],
        vec!["campbell", &good, "--speeds-rpm", "1:0:5"],
        vec!["campbell", &bad],
        vec!["calibrate", &good, "--parameter", "/disks/0/mass_kg", "--range", "1:2", "--target-hz", "-5"],
        vec!["calibrate", &good, "--parameter", "/nope", "--range", "1:2", "--target-hz", "580"],
        vec!["calibrate", &good],
        vec!["spectrum", &short],
        vec!["spectrum", &header],
        vec!["spectrum", &short, "--max-order", "0"],
        vec!["spectrum", "/nonexistent/profile.csv"],
        vec!["spectrum"],
        vec!["fleet", &fleet],
        vec!["fleet", &header, "--frequency-hz", "0"],
        vec!["transient", &good, "--speed-kmh", "300", "--time-step-s", "1"],
        vec!["transient", &good, "--speed-kmh", "300", "--duration-s", "NaN"],
        vec!["transient", &bad, "--speed-kmh", "300"],
        vec!["transient", &good, "--speed-kmh", "300", "--eccentricity-mm", "11"],
        vec!["transient", &good, "--speed-kmh", "300", "--wheel-load-kn", "0"],
        vec!["wear", &good, "--speed-kmh", "300", "--time-step-s", "NaN"],
        vec!["wear", &good, "--speed-kmh", "300", "--revolutions", "0"],
        vec!["wear", &good, "--speed-kmh", "300", "--max-order", "0"],
        vec!["wear", &good, "--speed-kmh", "300", "--mode", "nonsense"],
        vec!["wear", &bad, "--speed-kmh", "300"],
        vec!["wear", &good],
        vec!["wear-sweep", &good, "--speeds-kmh", "300:200:10"],
        vec!["wear-sweep", &good, "--speeds-kmh", "200:300:10", "--distance-km", "-1"],
    ];
    for args in &cases {
        refused(args);
    }
}

#[test]
fn a_model_file_problem_is_named_by_the_file_and_its_field_path() {
    let d = dir("model");
    let bad = model(&d, "bad.json", |m| {
        m["disks"][0]["mass_kg"] = serde_json::json!(-1.0);
        m["shaft"][0]["length_m"] = serde_json::json!(0.0);
    });
    for command in ["modes", "campbell", "wear", "transient"] {
        let line = refused(&[command, &bad, "--speed-kmh", "300"][..if command == "modes" || command == "campbell" { 2 } else { 4 }]);
        assert!(line.contains("disks[0].mass_kg") && line.contains("shaft[0].length_m"), "{command}: {line}");
        assert!(line.contains("bad.json"), "{command}: {line}");
        assert!(!line.contains("--disks") && !line.contains("--shaft") && !line.contains("--model"), "{command}: {line}");
    }
}

#[test]
fn a_value_that_is_not_a_number_is_answered_with_the_options_range() {
    let d = dir("nan");
    let good = model(&d, "good.json", |_| {});
    let line = refused(&["wear", &good, "--speed-kmh", "300", "--time-step-s", "NaN"]);
    assert!(line.contains("--time-step-s") && line.contains("NaN"), "{line}");
    assert!(line.contains("between 1e-7 and 0.001 s"), "the range: {line}");
    let line = refused(&["wear", &good, "--speed-kmh", "300", "--max-order", "many"]);
    assert!(line.contains("--max-order must be a whole number, got 'many'"), "{line}");
    assert!(line.contains("1 to 120"), "the range: {line}");
    let line = refused(&["modes", &good, "--count", "many"]);
    assert!(line.contains("--count: number of modes must be a whole number between 1 and 60, got 'many'"), "{line}");
}

#[test]
fn long_echoes_and_long_error_lists_are_cut() {
    // A 100 kB option name is echoed by its start only.
    let long = format!("--{}", "x".repeat(100_000));
    let line = refused(&["order", &long, "1"]);
    assert!(line.chars().count() < 600, "{} characters", line.chars().count());
    // A file with many bad lines lists five problems and counts the rest.
    let d = dir("many");
    let mut text = String::from("wheel_id,diameter_mm,speed_kmh\n");
    for i in 0..50 {
        text.push_str(&format!("W{i},bad,300\n"));
    }
    let fleet = file(&d, "fleet.csv", &text);
    let line = refused(&["fleet", &fleet]);
    assert!(line.contains("more"), "the rest counted: {line}");
    assert!(line.matches("line ").count() <= 6, "{line}");
    assert!(line.chars().count() < 2400, "{} characters", line.chars().count());
}

#[test]
fn help_of_a_command_is_its_help_not_an_unknown_option() {
    for command in ["order", "wear", "spectrum", "fleet", "campbell"] {
        let (code, out, err) = run(&[command, "--help"]);
        assert_eq!(code, 0, "{command}: {err}");
        assert!(out.contains("Usage: wheel-polygon"), "{command}: {out}");
    }
}

/// The long options of `command` that take a number, by their value's name in `--help`.
fn numeric_options(command: &str) -> Vec<String> {
    const NUMERIC: [&str; 13] = ["<MM>", "<KMH>", "<HZ>", "<S>", "<K>", "<N>", "<DB>", "<XI>", "<KM>", "<KN>", "<RPM>", "<M>", "<ORDER>"];
    let (_, out, _) = run(&[command, "--help"]);
    out.lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let option = words.find(|w| w.starts_with("--"))?;
            let value = words.next()?;
            NUMERIC.contains(&value).then(|| option.to_string())
        })
        .collect()
}

#[test]
fn every_number_option_answers_a_non_number_with_its_range() {
    let d = dir("ranges");
    let good = model(&d, "good.json", |_| {});
    let mut profile = String::from("angle_deg,deviation_um\n");
    for i in 0..360 {
        profile.push_str(&format!("{i},{}\n", (f64::from(i).to_radians() * 20.0).sin() * 10.0));
    }
    let profile = file(&d, "profile.csv", &profile);
    let fleet = file(&d, "fleet.csv", "wheel_id,diameter_mm,speed_kmh\nA,880,300\n");
    // (command, valid arguments, the options tested with them: all when empty)
    let bases: Vec<(&str, Vec<&str>, Vec<&str>)> = vec![
        ("order", vec!["--diameter-mm", "880", "--speed-kmh", "300"], vec![]),
        ("critical-speeds", vec!["--diameter-mm", "880"], vec![]),
        ("critical-diameters", vec!["--speed-kmh", "300"], vec![]),
        ("modes", vec![&good, "--speed-kmh", "300", "--diameter-mm", "880"], vec!["--speed-kmh", "--diameter-mm", "--count"]),
        ("modes", vec![&good], vec!["--speed-rpm"]),
        ("campbell", vec![&good, "--speeds-kmh", "250:300:3", "--diameter-mm", "880"], vec![]),
        ("spectrum", vec![&profile], vec![]),
        ("fleet", vec![&fleet], vec![]),
        ("transient", vec![&good, "--speed-kmh", "300"], vec![]),
        ("wear", vec![&good, "--speed-kmh", "300"], vec![]),
        ("wear-sweep", vec![&good, "--speeds-kmh", "250:300:6"], vec![]),
    ];
    let range = |line: &str| {
        let l = line.to_lowercase();
        l.contains(" to ") || l.contains("between") || l.contains("at most") || l.contains("within") || l.contains("up to")
    };
    let mut missing = Vec::new();
    let mut checked = 0;
    for (command, base, only) in &bases {
        for option in numeric_options(command) {
            if !only.is_empty() && !only.contains(&option.as_str()) {
                continue;
            }
            let mut args: Vec<&str> = vec![command];
            // The base's own value of this option is dropped, so the bad one is the only one.
            let mut i = 0;
            while i < base.len() {
                if base[i] == option {
                    i += 2;
                } else {
                    args.push(base[i]);
                    i += 1;
                }
            }
            args.push(&option);
            args.push("abc");
            let line = refused(&args);
            checked += 1;
            if !line.contains(&option) || !range(&line) {
                missing.push(format!("{command} {option}: {line}"));
            }
        }
    }
    assert!(checked >= 30, "only {checked} number options found");
    assert!(missing.is_empty(), "{} messages without the option or its range:\n{}", missing.len(), missing.join("\n"));
}

/// One tolerance rule (issue 24): every command that takes `--tolerance-hz` refuses a
/// tolerance at or above the lowest f1 it widens, naming the option, and accepts one
/// just below it. Before, `order` refused it and `critical-speeds`, `critical-diameters`
/// and `fleet` accepted it (every band then started at 0 km/h).
#[test]
fn every_command_refuses_a_tolerance_at_or_above_f1() {
    let d = dir("tolerance");
    let fleet = file(&d, "fleet.csv", "wheel_id,diameter_mm,speed_kmh\nA,880,300\n");
    let commands: Vec<Vec<&str>> = vec![
        vec!["order", "--diameter-mm", "880", "--speed-kmh", "300"],
        vec!["critical-speeds", "--diameter-mm", "920"],
        vec!["critical-diameters", "--speed-kmh", "300"],
        vec!["plan-turning", "--diameter-mm", "880", "--speed-kmh", "300", "--min-cut-mm", "6"],
        vec!["fleet", &fleet],
    ];
    for base in &commands {
        for (f1, tol) in [("100", "100"), ("100", "150"), ("150", "150,5")] {
            let mut args = base.clone();
            args.extend(["--frequency-hz", f1, "--tolerance-hz", tol]);
            let (code, _, err) = run(&args);
            assert_eq!(code, 2, "{args:?} was accepted");
            assert!(err.starts_with("wheel-polygon: --tolerance-hz: ") && err.contains("smaller than the constant frequency"), "{args:?}: {err}");
        }
        let mut ok = base.clone();
        ok.extend(["--frequency-hz", "100", "--tolerance-hz", "99,5"]);
        let (code, _, err) = run(&ok);
        assert_eq!(code, 0, "{ok:?}: {err}");
    }
}

/// One list rule (issue 24): `580,300` is two constant frequencies for every command.
/// `order` and `critical-speeds` take the two; `fleet`, which ranks against one f1,
/// refuses them with how to type a decimal comma, where it used to read 580.3 Hz.
#[test]
fn the_same_frequency_text_means_the_same_in_every_command() {
    let d = dir("list-rule");
    let fleet = file(&d, "fleet.csv", "wheel_id,diameter_mm,speed_kmh\nA,880,300\n");
    let v = common::json(&["critical-speeds", "--diameter-mm", "920", "--frequency-hz", "580,300", "--orders", "20-21"]);
    let f1: std::collections::BTreeSet<String> = v["critical_speeds"].as_array().unwrap().iter().map(|r| r["frequency_hz"].to_string()).collect();
    assert_eq!(f1.len(), 2, "{v}");
    let (code, _, err) = run(&["fleet", &fleet, "--frequency-hz", "580,300"]);
    assert_eq!(code, 2);
    assert!(err.starts_with("wheel-polygon: --frequency-hz: give one constant frequency, got 2") && err.contains("580.300"), "{err}");
    for ok in ["580,3;", "580.3"] {
        let v = common::json(&["fleet", &fleet, "--frequency-hz", ok]);
        assert_eq!(v["frequency_hz"], 580.3, "{ok}");
    }
}
