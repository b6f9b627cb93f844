//! Issue 12's reader examples through the command line: each answer right, or
//! refused with exit status 2 and one line on stderr naming the file or option
//! and the allowed range (docs/inputs.md).
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::Value;

fn run_in(args: &[&std::ffi::OsStr], stdin: Option<&[u8]>) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_wheel-polygon"))
        .args(args)
        .stdin(if stdin.is_some() { Stdio::piped() } else { Stdio::null() })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(bytes) = stdin {
        // A reader that stops early closes the pipe: not a test failure.
        let _ = child.stdin.take().unwrap().write_all(bytes);
    }
    let out = child.wait_with_output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn run(args: &[&str]) -> (i32, String, String) {
    let a: Vec<&std::ffi::OsStr> = args.iter().map(std::ffi::OsStr::new).collect();
    run_in(&a, None)
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

/// The one line of a refusal (exit status 2), checked for the words it must hold.
fn refused(args: &[&str], words: &[&str]) -> String {
    let (code, out, err) = run(args);
    one_line(code, &out, &err, args, words)
}

fn one_line(code: i32, out: &str, err: &str, args: &[&str], words: &[&str]) -> String {
    assert_eq!(code, 2, "{args:?}: exit {code}, stdout {out}, stderr {err}");
    assert!(out.is_empty(), "{args:?}: stdout {out}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("wheel-polygon: "), "{err}");
    assert!(err.len() < 2000, "{args:?}: {} bytes: {err}", err.len());
    for w in words {
        assert!(err.contains(w), "{args:?}: no '{w}' in: {err}");
    }
    err.to_string()
}

/// The line errors a refusal lists ("PATH: line 2: …; line 3: …").
fn shown_lines(e: &str) -> usize {
    e.matches("; line ").count() + usize::from(e.contains(": line "))
}

struct Dir(PathBuf);

impl Dir {
    fn new(name: &str) -> Dir {
        let d = std::env::temp_dir().join(format!("wp-cli-inputs-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        Dir(d)
    }
    fn file(&self, name: &str, bytes: impl AsRef<[u8]>) -> String {
        let p = self.0.join(name);
        std::fs::write(&p, bytes).unwrap();
        p.to_str().unwrap().to_string()
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// 10 µm at order 20, one sample per degree from `a0`, as `row(angle_deg, µm)` writes it.
fn profile(header: &str, degrees: impl Iterator<Item = i32>, row: impl Fn(f64, f64) -> String) -> String {
    let mut s = format!("{header}\n");
    for a in degrees {
        let a = f64::from(a);
        s.push_str(&row(a, 10.0 * (20.0 * a.to_radians()).cos()));
        s.push('\n');
    }
    s
}

fn order(v: &Value, n: u64) -> f64 {
    v["orders"].as_array().unwrap().iter().find(|o| o["order"] == n).unwrap()["amplitude_um"].as_f64().unwrap()
}

fn data(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../app/tests/data").join(name).to_str().unwrap().to_string()
}

#[test]
fn columns_are_chosen_by_name_and_units_convert() {
    let d = Dir::new("columns");
    // Before: 5.76 µm with 359 µm run-out (the sample number read as the deviation).
    let f = d.file("sample.csv", profile("sample,angle_deg,deviation_um", 0..360, |a, v| format!("{},{a},{v}", a as i32)));
    let v = json(&["spectrum", &f, "--max-order", "30"]);
    assert!((order(&v, 20) - 10.0).abs() < 1e-6, "{v}");
    assert!((v["runout_um"].as_f64().unwrap() - 20.0).abs() < 1e-6);
    assert!(v["notes"].to_string().contains("'sample' is ignored"));
    // Before: 46.2 µm (the angle read as the deviation).
    let c = std::f64::consts::PI * 915.0;
    let f = d.file("arc.csv", profile("arc_mm,angle_deg,deviation_um", 0..360, |a, v| format!("{},{a},{v}", a / 360.0 * c)));
    let v = json(&["spectrum", &f, "--max-order", "30"]);
    assert!((order(&v, 20) - 10.0).abs() < 1e-6, "{v}");
    // Before: read as µm, 1000× too small.
    let f = d.file("mm.csv", profile("angle_deg,deviation_mm", 0..360, |a, v| format!("{a},{}", v / 1000.0)));
    let v = json(&["spectrum", &f, "--max-order", "30"]);
    assert!((order(&v, 20) - 10.0).abs() < 1e-9, "{v}");
    // Radians named as such, and units in brackets.
    let f = d.file("rad.csv", profile("Angle [rad];Deviation (µm)", 0..360, |a, v| format!("{};{}", a.to_radians(), v).replace('.', ",")));
    let v = json(&["spectrum", &f, "--max-order", "30"]);
    assert!((order(&v, 20) - 10.0).abs() < 1e-9, "{v}");
    // −180 … 180 and a device's overlap to 365°.
    for (name, range) in [("pm180.csv", -180..180), ("overlap.csv", 0..366)] {
        let f = d.file(name, profile("angle_deg,deviation_um", range, |a, v| format!("{a},{v}")));
        let v = json(&["spectrum", &f, "--max-order", "30"]);
        assert!((order(&v, 20) - 10.0).abs() < 1e-9, "{name}: {v}");
        assert_eq!(v["revolutions"], 1, "{name}");
    }
    // A deviation column without a unit is refused, not guessed.
    let f = d.file("nounit.csv", profile("angle_deg,deviation", 0..360, |a, v| format!("{a},{v}")));
    refused(&["spectrum", &f], &["'deviation' has no unit", "deviation_um", "deviation_mm"]);
}

#[test]
fn a_profile_that_does_not_cover_a_revolution_is_refused() {
    let d = Dir::new("coverage");
    let f = d.file("half.csv", profile("angle_deg,deviation_um", 0..180, |a, v| format!("{a},{v}")));
    refused(&["spectrum", &f, "--max-order", "30"], &["half.csv", "does not cover the wheel", "179° of 360°", "no gap wider than 6°"]);
    let f = d.file("gap.csv", profile("angle_deg,deviation_um", (0..360).filter(|a| !(100..160).contains(a)), |a, v| format!("{a},{v}")));
    refused(&["spectrum", &f, "--max-order", "30"], &["gap.csv", "largest gap is 61°", "from 99° to 160°", "orders up to 2 only"]);
    // Radians in a degrees column: 0 … 6.28°.
    let f = d.file("radasdeg.csv", profile("angle_deg,deviation_um", 0..360, |a, v| format!("{},{v}", a.to_radians())));
    refused(&["spectrum", &f, "--max-order", "30"], &["are they radians? name the column angle_rad"]);
    // Arc lengths with too large a diameter.
    let c = std::f64::consts::PI * 915.0;
    let f = d.file("arc.csv", profile("arc_mm,deviation_um", 0..360, |a, v| format!("{},{v}", a / 360.0 * c)));
    json(&["spectrum", &f, "--diameter-mm", "915", "--max-order", "30"]);
    refused(&["spectrum", &f, "--diameter-mm", "1200", "--max-order", "30"], &["does not cover the wheel", "at the diameter given, 1200 mm", "check the diameter"]);
    // Arc lengths beyond the circumference of the diameter given: a second, partial revolution.
    refused(&["spectrum", &f, "--diameter-mm", "600", "--max-order", "30"], &["187.475° past 1 whole revolution", "more than a measuring device's overlap (45° at most)", "one revolution is 1884.9556 mm: check the diameter"]);
}

#[test]
fn an_alarm_beyond_the_analysed_orders_is_refused() {
    let d = Dir::new("alarms");
    let f = d.file("p.csv", profile("angle_deg,deviation_um", 0..360, |a, v| format!("{a},{v}")));
    // Before: no exceedance although order 20 is at 17 dB.
    refused(&["spectrum", &f, "--max-order", "10", "--alarms", "15-30: 0"], &["--alarms", "orders 15-30", "--max-order 10", "1-10", "at least 30"]);
    let v = json(&["spectrum", &f, "--max-order", "30", "--alarms", "15-30: 0"]);
    assert_eq!(v["exceedances"][0]["order"], 20, "{v}");
}

#[test]
fn huge_values_and_repeated_positions_are_refused() {
    let d = Dir::new("values");
    // Before: a round wheel at −120 dB.
    let f = d.file("big.csv", profile("angle_deg,deviation_um", 0..360, |a, _| format!("{a},{}", if a as i32 % 2 == 0 { "1e308" } else { "-1e308" })));
    let e = refused(&["spectrum", &f], &["big.csv", "line 2:", "within ±10 mm (±10000 µm), got 1e308 µm", "… and 355 more lines with errors"]);
    assert_eq!(shown_lines(&e), 5, "{e}");
    // Before: the second row dropped silently.
    let mut text = profile("angle_deg,deviation_um", 0..360, |a, v| format!("{a},{v}"));
    text.insert_str("angle_deg,deviation_um\n".len(), "-0,3\n");
    let f = d.file("dup.csv", text);
    refused(&["spectrum", &f], &["dup.csv", "line 3: position 0 repeats line 2"]);
}

#[test]
fn many_failed_lines_give_five_a_count_and_the_likely_cause() {
    let d = Dir::new("cause");
    let f = d.file("de.csv", profile("angle_deg,deviation_um", 0..360, |a, v| format!("{a},{v:.3}").replace('.', ",")));
    let e = refused(&["spectrum", &f], &["de.csv", "line 2:", "… and", "more lines with errors", "decimal commas and commas between the columns"]);
    assert_eq!(shown_lines(&e), 5, "{e}");
}

#[test]
fn fleet_ids_are_kept_whole_unescaped_and_apart() {
    let d = Dir::new("fleet");
    let a = format!("{}-1", "A".repeat(57));
    let b = format!("{}-2", "A".repeat(57));
    let f = d.file("f.csv", format!("wheel_id,diameter_mm,speed_kmh\n\"Coach 12, axle 1 \"\"left\"\"\",905,250\n{a},880,200\n{b},881,200\n"));
    // Before: "expected 3 values, found 4"; IDs cut to 40 characters; "" kept.
    let v = json(&["fleet", &f]);
    let ids: Vec<&str> = v["wheels"].as_array().unwrap().iter().map(|w| w["wheel_id"].as_str().unwrap()).collect();
    assert!(ids.contains(&"Coach 12, axle 1 \"left\""), "{ids:?}");
    assert!(ids.contains(&a.as_str()) && ids.contains(&b.as_str()), "{ids:?}");
    let long = "W".repeat(101);
    let f = d.file("long.csv", format!("wheel_id,diameter_mm,speed_kmh\n{long},880,200\n"));
    refused(&["fleet", &f], &["long.csv", "line 2", "101 characters long; the limit is 100"]);
    // The spreadsheet corpus: Windows-1252, ';', decimal commas; UTF-16 tab text.
    let plain = json(&["fleet", &data("fleet-plain.csv")]);
    for name in ["fleet-excel-de.csv", "fleet-unicode-text.txt"] {
        assert_eq!(json(&["fleet", &data(name)]), plain, "{name}");
    }
}

#[test]
fn a_records_file_with_a_duplicated_column_is_refused() {
    let d = Dir::new("records");
    let f = d.file("r.csv", "diameter_mm,speed_kmh,order,Order\n915,300,20,21\n900,300,20,20\n");
    refused(&["estimate-frequency", "--records", &f], &["--records", "r.csv", "columns 3 ('order') and 4 ('order') both name 'order'"]);
    let plain = json(&["estimate-frequency", "--records", &data("records-plain.csv")]);
    assert_eq!(json(&["estimate-frequency", "--records", &data("records-excel-de.csv")]), plain);
}

#[test]
fn standard_input_a_bom_and_the_corpus_read() {
    let profile_bytes = std::fs::read(data("profile-unicode-text.txt")).unwrap();
    let (code, out, err) = run_in(&["spectrum".as_ref(), "-".as_ref()], Some(&profile_bytes));
    assert_eq!(code, 0, "{err}");
    let from_file = json(&["spectrum", &data("profile-plain.csv")]);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["orders"], from_file["orders"]);
    let fleet = std::fs::read(data("fleet-excel-de.csv")).unwrap();
    let (code, out, err) = run_in(&["fleet".as_ref(), "-".as_ref()], Some(&fleet));
    assert_eq!(code, 0, "{err}");
    assert_eq!(serde_json::from_str::<Value>(&out).unwrap(), json(&["fleet", &data("fleet-plain.csv")]));
    // A model file with UTF-8's byte-order mark (Windows Notepad), by path and on standard input.
    let (_, model, _) = run(&["default-model"]);
    let d = Dir::new("bom");
    let mut bom = b"\xEF\xBB\xBF".to_vec();
    bom.extend_from_slice(model.as_bytes());
    let f = d.file("model.json", &bom);
    let v = json(&["modes", &f, "--count", "2"]);
    assert!(v.to_string().contains("frequency_hz"), "{v}");
    let (code, _, err) = run_in(&["modes".as_ref(), "-".as_ref(), "--count".as_ref(), "2".as_ref()], Some(&bom));
    assert_eq!(code, 0, "{err}");
}

#[test]
fn files_are_read_only_up_to_their_limit() {
    let d = Dir::new("limits");
    // A 3 GB sparse file: refused at once (before: 12 s and 3.1 GB read).
    let p = d.0.join("sparse.csv");
    std::fs::File::create(&p).unwrap().set_len(3_000_000_000).unwrap();
    let t = std::time::Instant::now();
    refused(&["fleet", p.to_str().unwrap()], &["sparse.csv", "larger than 10485760 bytes (10 MiB), the limit"]);
    assert!(t.elapsed().as_secs_f64() < 5.0, "{:?}", t.elapsed());
    if Path::new("/dev/zero").exists() {
        refused(&["estimate-frequency", "--records", "/dev/zero"], &["--records", "/dev/zero", "10 MiB"]);
        refused(&["spectrum", "/dev/zero"], &["/dev/zero", "10 MiB"]);
        refused(&["modes", "/dev/zero"], &["/dev/zero", "the limit"]);
    }
    // Standard input is bounded too.
    let big = vec![b'1'; 10 * 1024 * 1024 + 10];
    let (code, out, err) = run_in(&["fleet".as_ref(), "-".as_ref()], Some(&big));
    one_line(code, &out, &err, &["fleet", "-"], &["standard input", "10 MiB"]);
}

#[cfg(unix)]
#[test]
fn a_file_name_that_is_not_utf8_opens() {
    use std::os::unix::ffi::OsStrExt;
    let d = Dir::new("name");
    let name = std::ffi::OsStr::from_bytes(b"fleet-\xe4\xf6.csv");
    let p = d.0.join(name);
    if std::fs::write(&p, std::fs::read(data("fleet-plain.csv")).unwrap()).is_err() {
        return; // A file system that takes only UTF-8 names cannot hold the case.
    }
    // Before: "No such file or directory".
    let (code, out, err) = run_in(&["fleet".as_ref(), p.as_os_str()], None);
    assert_eq!(code, 0, "{err}");
    assert_eq!(serde_json::from_str::<Value>(&out).unwrap(), json(&["fleet", &data("fleet-plain.csv")]));
    let mut opt = std::ffi::OsString::from("--records=");
    let r = d.0.join(std::ffi::OsStr::from_bytes(b"rec-\xe4.csv"));
    std::fs::write(&r, std::fs::read(data("records-plain.csv")).unwrap()).unwrap();
    opt.push(r.as_os_str());
    let (code, _, err) = run_in(&["estimate-frequency".as_ref(), opt.as_os_str()], None);
    assert_eq!(code, 0, "{err}");
}
