//! Numbers typed with a decimal comma (the numeric keypads of German and French
//! phones) in the calculator's form and on the command line, and the list rule
//! for the f1 field (docs/defaults.md, "Typed numbers", "Lists").

use std::collections::BTreeMap;

use wheel_polygon_app::calculator::CalculatorInput;

fn form(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
    pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
}

#[test]
fn the_calculator_reads_decimal_commas() {
    let i = CalculatorInput::from_form(&form(&[("diameter_mm", "880,5"), ("speed_kmh", "299,5"), ("tolerance_hz", "2,5")])).unwrap();
    assert_eq!((i.diameter_mm, i.speed_kmh, i.tolerance_hz), (880.5, 299.5, 2.5));
    let i = CalculatorInput::from_form(&form(&[("frequencies_hz", "580,5; 300")])).unwrap();
    assert_eq!(i.frequencies_hz, vec![580.5, 300.0]);
    // The URL query's list keeps its meaning.
    let i = CalculatorInput::from_form(&form(&[("frequencies_hz", "580,300")])).unwrap();
    assert_eq!(i.frequencies_hz, vec![580.0, 300.0]);
    let e = CalculatorInput::from_form(&form(&[("frequencies_hz", "300,0")])).unwrap_err();
    assert_eq!(e.0[0].field, "frequencies_hz");
    assert!(e.0[0].message.ends_with("for a decimal comma, separate values with ';' (300,0;) or type 300.0"), "{}", e.0[0].message);
    let e = CalculatorInput::from_form(&form(&[("diameter_mm", "1.234,5")])).unwrap_err();
    assert_eq!(e.0[0].message, "wheel diameter must be a number between 300 and 1500 mm, got '1.234,5'");
}

#[test]
fn the_command_line_reads_decimal_commas() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheel-polygon"))
        .args(["order", "--diameter-mm", "915,0", "--speed-kmh", "300", "--frequency-hz", "580,0;"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["nearest_order"], 20);
    assert_eq!(v["frequency_hz"], 580.0);
    // `order` takes several f1 (issue 13), so its --frequency-hz follows the list rule:
    // "580,0" is 580 and 0 Hz, refused with how to type a decimal comma, never read silently.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheel-polygon"))
        .args(["order", "--diameter-mm", "915", "--speed-kmh", "300", "--frequency-hz", "580,0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("for a decimal comma, separate values with ';' (580,0;) or type 580.0"));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheel-polygon"))
        .args(["critical-speeds", "--diameter-mm", "920", "--frequency-hz", "580,5; 300"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("580.5") && text.contains("300.0"), "{text}");
}
