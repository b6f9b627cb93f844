//! Golden output: the JSON of every command-line example in the README, and the
//! one-line message of a set of rejected inputs, as recorded in `tests/golden/`:
//! messages byte for byte; reports with every number rounded to six significant
//! digits and every list of more than 12 numbers as its summary (count, first, last,
//! min, max, mean), so a file holds what a reviewer reads, not thousands of raw
//! floats (re-recorded this way once, issue 24). A refactor must leave them identical; a change that an issue
//! asks for is recorded again with `GOLDEN_UPDATE=1 cargo test --test golden` and
//! shows up in the diff of `tests/golden/*.out` for review.
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// (name, arguments) with `{model}`, `{records}`, `{wheel}`, `{fleet}` and `{csv}`
/// standing for the files the README's examples name.
const CASES: &[(&str, &[&str])] = &[
    ("order", &["order", "--diameter-mm", "915", "--speed-kmh", "300", "--frequency-hz", "580"]),
    ("order-action", &["order", "--diameter-mm", "880", "--speed-kmh", "300", "--diameter-wear-mm-per-100000km", "2"]),
    ("plan-turning", &["plan-turning", "--diameter-mm", "880", "--speed-kmh", "300,250", "--min-cut-mm", "6", "--max-extra-cut-mm", "20"]),
    ("critical-speeds", &["critical-speeds", "--diameter-mm", "920", "--frequency-hz", "580", "--orders", "15-30"]),
    ("critical-speeds-two-f1", &["critical-speeds", "--diameter-mm", "920", "--frequency-hz", "580,300", "--tolerance-hz", "2"]),
    (
        "critical-diameters",
        &["critical-diameters", "--speed-kmh", "300", "--frequency-hz", "580", "--diameter-range-mm", "830-920"],
    ),
    ("estimate-frequency", &["estimate-frequency", "--records", "{records}"]),
    ("default-model", &["default-model"]),
    ("modes", &["modes", "{model}", "--speed-kmh", "300", "--diameter-mm", "920", "--count", "10"]),
    ("modes-standstill-shapes", &["modes", "{model}", "--count", "4", "--shapes"]),
    ("campbell", &["campbell", "{model}", "--speeds-rpm", "0:3000:31", "--count", "8"]),
    ("campbell-kmh", &["campbell", "{model}", "--speeds-kmh", "0:400:21", "--diameter-mm", "920", "--count", "6"]),
    (
        "calibrate",
        &[
            "calibrate",
            "{model}",
            "--parameter",
            "/disks/0/mass_kg,/disks/1/mass_kg",
            "--range",
            "250:320",
            "--mode",
            "vertical bending 3",
            "--target-hz",
            "577",
        ],
    ),
    (
        "calibrate-paper-transient",
        &[
            "calibrate",
            "{model}",
            "--range",
            "0.25:0.32",
            "--target",
            "paper-transient",
            "--parameter",
            "/shaft/1/outer_diameter_m,/shaft/2/outer_diameter_m,/shaft/11/outer_diameter_m,/shaft/12/outer_diameter_m",
        ],
    ),
    ("track-receptance", &["track-receptance", "--position", "mid-span", "--frequencies-hz", "200:1400:13"]),
    ("spectrum", &["spectrum", "{wheel}", "--diameter-mm", "915", "--max-order", "60", "--alarms", "15-30: 20"]),
    ("fleet", &["fleet", "{fleet}", "--frequency-hz", "580"]),
    ("transient", &["transient", "{model}", "--speed-kmh", "312.2", "--eccentricity-mm", "0.5", "--csv", "{csv}"]),
    ("transient-hertz", &["transient", "{model}", "--speed-kmh", "262", "--duration-s", "0.2", "--contact", "hertz"]),
    ("wear-paper", &["wear", "{model}", "--speed-kmh", "262"]),
    ("wear-feedback", &["wear", "{model}", "--speed-kmh", "263", "--mode", "feedback", "--distance-km", "50000"]),
    (
        "wear-feedback-frequency",
        &["wear", "{model}", "--speed-kmh", "300", "--mode", "feedback", "--engine", "frequency", "--step-km", "2000"],
    ),
    (
        "wear-sweep",
        &["wear-sweep", "{model}", "--speeds-kmh", "240:350:111", "--mode", "feedback", "--engine", "frequency"],
    ),
    // Rejected inputs: one line on stderr, exit status 2.
    ("error-diameter", &["order", "--diameter-mm", "9200", "--speed-kmh", "300"]),
    ("error-speed-missing", &["order", "--diameter-mm", "915"]),
    ("error-plan-cut", &["plan-turning", "--diameter-mm", "835", "--speed-kmh", "300", "--min-cut-mm", "6"]),
    ("error-frequency-list", &["critical-speeds", "--diameter-mm", "920", "--frequency-hz", "580,x"]),
    ("error-tolerance", &["critical-speeds", "--diameter-mm", "920", "--tolerance-hz", "600"]),
    ("error-orders", &["critical-speeds", "--diameter-mm", "920", "--orders", "15.5-30"]),
    ("error-range", &["critical-diameters", "--speed-kmh", "300", "--diameter-range-mm", "100-920"]),
    ("error-count", &["modes", "{model}", "--count", "0"]),
    ("error-sweep", &["campbell", "{model}", "--speeds-rpm", "0:3000:1"]),
    ("error-max-order", &["spectrum", "{wheel}", "--max-order", "400"]),
    ("error-wear-mode", &["wear", "{model}", "--speed-kmh", "262", "--mode", "fast"]),
    ("error-wear-step", &["wear", "{model}", "--speed-kmh", "262", "--time-step-s", "0"]),
    ("error-contact", &["transient", "{model}", "--speed-kmh", "262", "--contact", "soft"]),
    ("error-calibrate-mode", &["calibrate", "{model}", "--parameter", "/disks/0/mass_kg", "--range", "250:320", "--mode", "torsion 9", "--target-hz", "577"]),
];

fn expand(arg: &str, model: &str, csv: &str) -> String {
    let d = dir();
    let file = |n: &str| d.join(n).to_str().unwrap().to_string();
    arg.replace("{model}", model)
        .replace("{records}", &file("records.csv"))
        .replace("{wheel}", &file("wheel.csv"))
        .replace("{fleet}", &file("fleet.csv"))
        .replace("{csv}", csv)
}

/// Six significant digits.
fn round6(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.5e}").parse().unwrap()
}

/// Lists longer than this are recorded as their summary.
const LONG_LIST: usize = 12;

/// A JSON number token (the whole trimmed text, or the value after `"key": `).
fn number(t: &str) -> Option<f64> {
    let t = t.trim().trim_end_matches(',');
    (!t.is_empty() && t.bytes().all(|c| c.is_ascii_digit() || b"+-.eE".contains(&c))).then(|| t.parse().ok()).flatten()
}

/// A pretty-printed report as recorded, its field order kept: each number with a
/// fraction or exponent to six significant digits, each list of more than
/// [`LONG_LIST`] numbers as one line {n, first, last, min, max, mean}.
fn summarise(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::with_capacity(lines.len());
    let round_token = |t: &str| -> String {
        let comma = if t.ends_with(',') { "," } else { "" };
        let core = t.trim_end_matches(',');
        match number(core) {
            Some(x) if core.contains(['.', 'e', 'E']) => format!("{}{comma}", serde_json::json!(round6(x))),
            _ => t.to_string(),
        }
    };
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        if line.trim_end().ends_with('[') {
            let mut j = i + 1;
            let mut xs = Vec::new();
            while j < lines.len() {
                match number(lines[j]) {
                    Some(x) => xs.push(x),
                    None => break,
                }
                j += 1;
            }
            let close = lines.get(j).map(|l| l.trim());
            if xs.len() > LONG_LIST && matches!(close, Some("]") | Some("],")) {
                let (min, max) = xs.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &e| (lo.min(e), hi.max(e)));
                let summary = serde_json::json!({"n": xs.len(), "first": round6(xs[0]), "last": round6(xs[xs.len() - 1]),
                    "min": round6(min), "max": round6(max), "mean": round6(xs.iter().sum::<f64>() / xs.len() as f64)});
                let head = line.trim_end().trim_end_matches('[');
                let comma = if close == Some("],") { "," } else { "" };
                out.push(format!("{head}{summary}{comma}"));
                i = j + 1;
                continue;
            }
        }
        // A value after "key": , or a number alone on its line.
        let new = match line.find("\": ") {
            Some(k) => format!("{}{}", &line[..k + 3], round_token(&line[k + 3..])),
            None => {
                let indent = &line[..line.len() - line.trim_start().len()];
                format!("{indent}{}", round_token(line.trim_start()))
            }
        };
        out.push(new);
        i += 1;
    }
    let mut s = out.join("\n");
    if text.ends_with('\n') {
        s.push('\n');
    }
    s
}

/// A CSV line with each number rounded as [`summarise`] rounds them.
fn round_csv_line(line: &str) -> String {
    line.split(',')
        .map(|c| match c.parse::<f64>() {
            Ok(x) if c.contains('.') || c.contains('e') => round6(x).to_string(),
            _ => c.to_string(),
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// What a case printed, as it is recorded: the exit status, then stdout (a report,
/// summarised) or the stderr line, with the machine's file paths made neutral.
fn record(code: i32, out: &str, err: &str, model: &str) -> String {
    let d = dir();
    let neutral = |s: &str| s.replace(model, "MODEL.json").replace(d.to_str().unwrap(), "GOLDEN");
    let out = summarise(out);
    format!("exit {code}\n{}{}", neutral(&out), neutral(err))
}

#[test]
fn readme_examples_and_messages_are_unchanged() {
    let model = common::model_file("golden");
    let csv = Path::new(&model).with_file_name("histories.csv").to_str().unwrap().to_string();
    let update = std::env::var_os("GOLDEN_UPDATE").is_some();
    let mut changed = Vec::new();
    for (name, args) in CASES {
        let args: Vec<String> = args.iter().map(|a| expand(a, &model, &csv)).collect();
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = common::run(&refs);
        let mut got = record(code, &out, &err, &model);
        if *name == "transient" {
            // The histories file the example writes is part of its output.
            let text = std::fs::read_to_string(&csv).unwrap();
            let head: Vec<String> = text.lines().take(40).map(round_csv_line).collect();
            got.push_str(&format!("--- {} lines of CSV, first 40:\n{}\n", text.lines().count(), head.join("\n")));
        }
        let path = dir().join(format!("{name}.out"));
        if update {
            std::fs::write(&path, &got).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{name}: no golden file {path:?}"));
        if want != got {
            let line = want.lines().zip(got.lines()).position(|(a, b)| a != b).unwrap_or(0);
            changed.push(format!(
                "{name}: first difference at line {}:\n  was: {}\n  now: {}",
                line + 1,
                want.lines().nth(line).unwrap_or(""),
                got.lines().nth(line).unwrap_or("")
            ));
        }
    }
    assert!(changed.is_empty(), "output changed:\n{}", changed.join("\n"));
}
