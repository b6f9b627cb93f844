//! The command line's help and its own parse errors: every command's `--help`
//! (stdout, exit 0) names each of its options; an unknown option, a missing
//! value or a repeated option is one line on stderr naming the option, exit 2.
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::run;

const WEAR_OPTIONS: &[&str] = &[
    "--diameter-mm",
    "--mode",
    "--engine",
    "--distance-km",
    "--revolutions",
    "--step-km",
    "--wear-form",
    "--eccentricity-mm",
    "--time-step-s",
    "--initial-roughness-db",
    "--traction-creepage",
    "--max-order",
    "--rail-roughness-db",
    "--contact",
    "--speed-spread-kmh",
];

/// Each command with the options (and positional file) its help must describe.
fn commands() -> Vec<(&'static str, Vec<&'static str>)> {
    let with_wear = |first: &'static str| {
        let mut v = vec!["MODEL.json", first];
        v.extend(WEAR_OPTIONS);
        v
    };
    vec![
        ("order", vec!["--diameter-mm", "--speed-kmh", "--frequency-hz"]),
        ("critical-speeds", vec!["--diameter-mm", "--frequency-hz", "--orders", "--speed-range-kmh", "--tolerance-hz"]),
        ("critical-diameters", vec!["--speed-kmh", "--frequency-hz", "--diameter-range-mm", "--tolerance-hz"]),
        ("estimate-frequency", vec!["--records"]),
        ("default-model", vec![]),
        ("modes", vec!["MODEL.json", "--speed-rpm", "--speed-kmh", "--diameter-mm", "--count", "--shapes"]),
        ("campbell", vec!["MODEL.json", "--speeds-rpm", "--speeds-kmh", "--diameter-mm", "--count"]),
        ("calibrate", vec!["MODEL.json", "--parameter", "--range", "--mode", "--target-hz", "--target", "--on-track-kmh"]),
        ("spectrum", vec!["PROFILE.csv", "--max-order", "--diameter-mm", "--alarms"]),
        ("fleet", vec!["FLEET.csv", "--frequency-hz"]),
        ("track-receptance", vec!["TRACK.json", "--position", "--frequencies-hz", "--csv"]),
        (
            "transient",
            vec![
                "MODEL.json",
                "--speed-kmh",
                "--diameter-mm",
                "--duration-s",
                "--time-step-s",
                "--eccentricity-mm",
                "--rail-roughness-db",
                "--wheel-load-kn",
                "--contact",
                "--csv",
            ],
        ),
        ("wear", with_wear("--speed-kmh")),
        ("wear-sweep", with_wear("--speeds-kmh")),
    ]
}

#[test]
fn top_level_help_lists_every_command() {
    for args in [&["--help"][..], &["-h"], &["help"]] {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?}: {err}");
        for (name, _) in commands() {
            assert!(out.contains(&format!("  {name} ")), "{args:?} does not list {name}:\n{out}");
        }
    }
}

#[test]
fn version() {
    for flag in ["--version", "-V"] {
        let (code, out, _) = run(&[flag]);
        assert_eq!(code, 0);
        assert_eq!(out, format!("wheel-polygon {}\n", env!("CARGO_PKG_VERSION")));
    }
    assert_eq!(run(&["--version"]).1, "wheel-polygon 0.1.0\n");
}

#[test]
fn every_command_help_describes_each_option() {
    for (name, options) in commands() {
        for args in [vec![name, "--help"], vec!["help", name]] {
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{args:?}: {err}");
            assert!(err.is_empty(), "{args:?}: {err}");
            assert!(out.contains(&format!("wheel-polygon {name}")), "{args:?}: no usage line\n{out}");
            for o in &options {
                // The option and some words about it, on its line or (for a long
                // option, as clap lays it out) the next.
                let lines: Vec<&str> = out.lines().collect();
                let at = lines
                    .iter()
                    .position(|l| l.trim_start().starts_with(o) || l.trim_start().starts_with(&format!("[{o}]")))
                    .unwrap_or_else(|| panic!("{args:?}: {o} missing from\n{out}"));
                let described = match lines[at].trim().split_once("  ") {
                    Some((_, words)) => words.trim().to_string(),
                    None => lines.get(at + 1).map(|l| l.trim()).filter(|l| !l.starts_with('-')).unwrap_or("").to_string(),
                };
                assert!(described.split_whitespace().count() >= 3, "{args:?}: {o} is not described: {}", lines[at]);
            }
        }
    }
}

#[test]
fn option_defaults_and_units_are_in_the_help() {
    let (_, out, _) = run(&["order", "--help"]);
    assert!(out.contains("[default: 580]") && out.contains("mm") && out.contains("km/h"), "{out}");
    let (_, out, _) = run(&["critical-diameters", "--help"]);
    assert!(out.contains("[default: 830-920]") && out.contains("[default: 5]"), "{out}");
    let (_, out, _) = run(&["critical-speeds", "--help"]);
    assert!(out.contains("[default: 200-380]") && out.contains("reaches --speed-range-kmh]"), "{out}");
    let (_, out, _) = run(&["modes", "--help"]);
    assert!(out.contains("[default: 10]"), "{out}");
    let (_, out, _) = run(&["transient", "--help"]);
    assert!(out.contains("[default: 920]") && out.contains("[default: 70]") && out.contains("[default: paper]"), "{out}");
    let (_, out, _) = run(&["wear", "--help"]);
    assert!(out.contains("10000 in paper mode, 50000 in feedback mode"), "{out}");
}

fn one_line_exit_2(args: &[&str], wants: &[&str]) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?}: stdout {out}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("wheel-polygon: "), "{args:?}: {err}");
    for w in wants {
        assert!(err.contains(w), "{args:?}: {err} does not say {w}");
    }
}

#[test]
fn unknown_options_are_one_line_naming_the_option() {
    let cases: &[(&[&str], &[&str])] = &[
        (&["order", "--diameter-mm", "915", "--speed-kmh", "300", "--color", "red"], &["unknown option --color", "'order'", "--frequency-hz"]),
        (&["critical-speeds", "--diamter-mm", "920"], &["unknown option --diamter-mm", "--diameter-mm"]),
        (&["modes", "wheelset.json", "--colour=red"], &["unknown option --colour", "'modes'", "--shapes"]),
        (&["wear", "wheelset.json", "--speed-kmh", "300", "--fast"], &["unknown option --fast", "--contact"]),
        (&["wear-sweep", "wheelset.json", "--speed-kmh", "300"], &["unknown option --speed-kmh", "--speeds-kmh"]),
        (&["default-model", "--pretty"], &["unknown option --pretty"]),
        (&["--color"], &["unknown option --color"]),
        (&["order", "915"], &["unexpected argument '915'", "'order'"]),
        (&["spectrum", "a.csv", "b.csv"], &["unexpected argument 'b.csv'"]),
    ];
    for (args, wants) in cases {
        one_line_exit_2(args, wants);
    }
}

#[test]
fn missing_and_repeated_values_are_one_line_naming_the_option() {
    let cases: &[(&[&str], &[&str])] = &[
        (&["order", "--speed-kmh", "300", "--diameter-mm"], &["--diameter-mm: a value is missing", "wheel-polygon order --help"]),
        (&["critical-diameters", "--speed-kmh"], &["--speed-kmh: a value is missing"]),
        (&["campbell", "wheelset.json", "--speeds-rpm"], &["--speeds-rpm: a value is missing"]),
        (&["transient", "wheelset.json", "--speed-kmh", "300", "--contact"], &["--contact: a value is missing"]),
        (&["estimate-frequency", "--records"], &["--records: a value is missing"]),
        (&["order", "--diameter-mm", "915", "--diameter-mm", "920"], &["--diameter-mm is given twice"]),
    ];
    for (args, wants) in cases {
        one_line_exit_2(args, wants);
    }
}

#[test]
fn negative_and_inline_values_reach_the_validators() {
    one_line_exit_2(&["order", "--diameter-mm", "-915", "--speed-kmh", "300"], &["--diameter-mm: wheel diameter", "got -915"]);
    one_line_exit_2(&["order", "--diameter-mm=915", "--speed-kmh=-3"], &["--speed-kmh: speed must be between 1 and 600", "got -3"]);
    let (code, out, err) = run(&["order", "--diameter-mm=915", "--speed-kmh=300"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"nearest_order\": 20"), "{out}");
}

/// One source per range (issue 24): the help states each shared quantity's range as
/// `limits` gives it, and no source file of the command line types it again.
#[test]
fn help_ranges_are_written_from_the_limits() {
    use wheel_polygon_core::limits::{ALARM_DB, DIAMETER_MM, ROUGHNESS_DB, SPEED_KMH, TOLERANCE_HZ};
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut text = String::new();
    for e in std::fs::read_dir(&src).unwrap() {
        text.push_str(&std::fs::read_to_string(e.unwrap().path()).unwrap());
    }
    for (limit, command) in [(DIAMETER_MM, "order"), (SPEED_KMH, "order"), (TOLERANCE_HZ, "order"), (ROUGHNESS_DB, "wear"), (ALARM_DB, "wear")] {
        let range = limit.help_range();
        // As a whole range: "0 to 200" is not in "-2000 to 2000".
        let typed = text.match_indices(&range).any(|(at, _)| {
            let before = text[..at].chars().next_back().is_some_and(|c| c.is_ascii_digit() || c == '-' || c == '.');
            let after = text[at + range.len()..].chars().next().is_some_and(|c| c.is_ascii_digit());
            !before && !after
        });
        assert!(!typed, "crates/cli/src types the {} range '{range}': write it from limits", limit.what);
        let (code, out, _) = run(&[command, "--help"]);
        assert_eq!(code, 0);
        assert!(out.contains(&format!("({range}")), "{command} --help does not state the {} range {range}", limit.what);
    }
}
