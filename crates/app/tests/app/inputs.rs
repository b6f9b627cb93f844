//! Files as spreadsheets and measuring devices write them (tests/data/, made by
//! tests/data/make.py) read to the same numbers as the plain file; tables written
//! by the `csv` crate from random valid data read back equal; the fleet reads its
//! own export back unchanged (docs/inputs.md).
#![cfg(not(target_arch = "wasm32"))]

use std::path::Path;

use proptest::prelude::*;
use wheel_polygon_app::{fleet, measured, records};

fn data(name: &str) -> Vec<u8> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The spectrum of a profile file (orders 1-30; arc lengths on a 915 mm wheel).
fn spectrum(name: &str) -> measured::SpectrumReport {
    let d = name.contains("arc").then_some(915.0);
    let p = measured::parse_csv(data(name), d).unwrap_or_else(|e| panic!("{name}: {e}"));
    measured::spectrum(&p, 30, d).unwrap_or_else(|e| panic!("{name}: {e}"))
}

const PROFILES: [&str; 11] = [
    "profile-excel-de.csv",
    "profile-unicode-text.txt",
    "profile-utf16be.csv",
    "profile-utf8-bom.csv",
    "profile-cr.csv",
    "profile-quoted.csv",
    "profile-columns.csv",
    "profile-radians-mm.csv",
    "profile-pm180.csv",
    "profile-overlap.csv",
    "profile-arc-915.csv",
];

#[test]
fn the_plain_profile_holds_the_orders_it_was_made_of() {
    // make.py: 5 µm at order 3, 10 µm at order 20, 2 µm at order 27, rounded to 0.1 nm.
    let s = spectrum("profile-plain.csv");
    assert_eq!((s.samples, s.revolutions), (180, 1));
    for o in &s.orders {
        let want = match o.order {
            3 => 5.0,
            20 => 10.0,
            27 => 2.0,
            _ => 0.0,
        };
        assert!((o.amplitude_um - want).abs() < 1e-4, "order {}: {} µm, want {want}", o.order, o.amplitude_um);
    }
    let phase3 = s.orders.iter().find(|o| o.order == 3).unwrap().phase_rad;
    assert!((phase3 - 0.4).abs() < 1e-4, "phase of order 3: {phase3}");
}

#[test]
fn every_spreadsheet_shape_reads_to_the_plain_files_numbers() {
    let plain = spectrum("profile-plain.csv");
    for name in PROFILES {
        let s = spectrum(name);
        assert_eq!(s.revolutions, 1, "{name}");
        assert_eq!(s.orders.len(), plain.orders.len(), "{name}");
        // Conversions (radians, mm, arc lengths) round at 1e-12 of the value.
        for (a, b) in s.orders.iter().zip(&plain.orders) {
            assert_eq!(a.order, b.order, "{name}");
            assert!((a.amplitude_um - b.amplitude_um).abs() < 1e-9, "{name} order {}: {} vs {}", a.order, a.amplitude_um, b.amplitude_um);
            if b.amplitude_um > 1.0 {
                assert!((a.phase_rad - b.phase_rad).abs() < 1e-9, "{name} order {}: phase {} vs {}", a.order, a.phase_rad, b.phase_rad);
            }
        }
        assert!((s.runout_um - plain.runout_um).abs() < 1e-9, "{name}: run-out {} vs {}", s.runout_um, plain.runout_um);
    }
}

#[test]
fn what_the_reader_did_is_noted() {
    let notes = |name: &str| spectrum(name).notes.join(" | ");
    assert!(notes("profile-excel-de.csv").contains("Windows-1252"), "{}", notes("profile-excel-de.csv"));
    assert!(notes("profile-unicode-text.txt").contains("UTF-16 (little-endian)"));
    assert!(notes("profile-utf16be.csv").contains("UTF-16 (big-endian)"));
    assert!(notes("profile-quoted.csv").contains("units row"));
    assert!(notes("profile-columns.csv").contains("'sample' is ignored"));
    assert!(notes("profile-radians-mm.csv").contains("in mm: read as µm"));
    assert!(notes("profile-overlap.csv").contains("dropped"));
}

#[test]
fn fleets_and_records_read_to_the_plain_files_values() {
    let plain = fleet::parse_csv(data("fleet-plain.csv")).unwrap();
    assert_eq!(plain.len(), 4);
    assert_eq!(plain[0].wheel_id, "Tz 401 \"Süd\", axle 1");
    assert_eq!(plain[1].wheel_id, "Tz 401 Süd, axle 2");
    assert_eq!(plain[3].wheel_id, "Wagen 12 ä links");
    assert_eq!(plain[1].diameter_mm, 880.25);
    for name in ["fleet-excel-de.csv", "fleet-unicode-text.txt"] {
        assert_eq!(fleet::parse_csv(data(name)).unwrap_or_else(|e| panic!("{name}: {e}")), plain, "{name}");
    }
    let plain = records::parse_csv("records", data("records-plain.csv")).unwrap();
    assert_eq!(plain.len(), 5);
    assert_eq!(plain[2].diameter_mm, 880.5);
    for name in ["records-excel-de.csv", "records-tab-bom.csv"] {
        assert_eq!(records::parse_csv("records", data(name)).unwrap_or_else(|e| panic!("{name}: {e}")), plain, "{name}");
    }
}

#[test]
fn the_fleet_reads_its_own_export_back_unchanged() {
    let wheels = fleet::parse_csv(data("fleet-plain.csv")).unwrap();
    let report = fleet::fleet(&wheels, 580.0).unwrap();
    let back = fleet::parse_csv(report.to_csv()).unwrap();
    let mut want = wheels.clone();
    // The export is in the fleet's order (by risk).
    want.sort_by_key(|w| report.wheels.iter().position(|r| r.wheel_id == w.wheel_id));
    assert_eq!(back, want);
    assert_eq!(fleet::fleet(&back, 580.0).unwrap(), report);
}

#[test]
fn long_wheel_ids_are_kept_whole_and_apart() {
    let a = format!("{}-1", "A".repeat(60));
    let b = format!("{}-2", "A".repeat(60));
    let text = format!("wheel_id,diameter_mm,speed_kmh\n{a},880,200\n{b},881,200\n");
    let w = fleet::parse_csv(text).unwrap();
    assert_eq!((w[0].wheel_id.as_str(), w[1].wheel_id.as_str()), (a.as_str(), b.as_str()));
    let r = fleet::fleet(&w, 580.0).unwrap();
    assert!(r.to_csv().contains(&a) && r.to_csv().contains(&b));
    // Longer than the limit: refused with the limit, never cut.
    let long = "W".repeat(fleet::MAX_WHEEL_ID_CHARS + 1);
    let e = fleet::parse_csv(format!("wheel_id,diameter_mm,speed_kmh\n{long},880,200\n")).unwrap_err().to_string();
    assert!(e.contains(&format!("the limit is {}", fleet::MAX_WHEEL_ID_CHARS)), "{e}");
    // The same ID twice is an error naming both lines.
    let e = fleet::parse_csv("wheel_id,diameter_mm,speed_kmh\nx,880,200\nx,881,200\n").unwrap_err().to_string();
    assert!(e.contains("lines 2 and 3"), "{e}");
}

/// A wheel ID as people write them: letters, digits, spaces, and the characters
/// CSV must quote (comma, semicolon, quote, '#'), no space at either end.
fn wheel_id() -> impl Strategy<Value = String> {
    "[A-Za-z0-9äöüµ#,;\"'. -]{0,30}[A-Za-z0-9äöü\",;#]".prop_map(|s| s.trim().to_string()).prop_filter("not empty", |s| !s.is_empty())
}

fn write(delimiter: u8, header: &[&str], rows: &[Vec<String>]) -> Vec<u8> {
    let mut w = csv::WriterBuilder::new().delimiter(delimiter).from_writer(Vec::new());
    w.write_record(header).unwrap();
    for r in rows {
        w.write_record(r).unwrap();
    }
    w.into_inner().unwrap()
}

/// A number as a spreadsheet with decimal commas writes it (';' or tab files).
fn cell(x: f64, delimiter: u8) -> String {
    if delimiter == b',' { x.to_string() } else { x.to_string().replace('.', ",") }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn a_fleet_written_by_the_csv_crate_reads_back_equal(
        wheels in prop::collection::vec((wheel_id(), 300.0f64..1500.0, 1.0f64..500.0, prop::option::of((1u32..100, -60.0f64..100.0))), 1..20),
        delimiter in prop::sample::select(vec![b',', b';', b'\t']),
    ) {
        let mut seen = std::collections::HashSet::new();
        let wheels: Vec<_> = wheels.into_iter().filter(|w| seen.insert(w.0.clone())).collect();
        let rows: Vec<Vec<String>> = wheels.iter().map(|(id, d, v, m)| vec![
            id.clone(), cell(*d, delimiter), cell(*v, delimiter),
            m.map(|m| m.0.to_string()).unwrap_or_default(), m.map(|m| cell(m.1, delimiter)).unwrap_or_default(),
        ]).collect();
        let bytes = write(delimiter, &["wheel_id", "diameter_mm", "speed_kmh", "measured_order", "measured_level_db"], &rows);
        let back = fleet::parse_csv(&bytes).map_err(|e| TestCaseError::fail(format!("{e}\n{}", String::from_utf8_lossy(&bytes))))?;
        prop_assert_eq!(back.len(), wheels.len());
        for (b, (id, d, v, m)) in back.iter().zip(&wheels) {
            prop_assert_eq!(&b.wheel_id, id);
            prop_assert_eq!((b.diameter_mm, b.speed_kmh), (*d, *v));
            prop_assert_eq!(b.measured_order, m.map(|m| m.0));
            prop_assert_eq!(b.measured_level_db, m.map(|m| m.1));
        }
        // And the fleet's own export of them reads back to the same wheels.
        let report = fleet::fleet(&back, 580.0).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let again = fleet::parse_csv(report.to_csv()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(again.len(), back.len());
        for w in &again {
            prop_assert!(back.contains(w), "{:?} not in the input", w);
        }
    }

    #[test]
    fn records_and_profiles_written_by_the_csv_crate_read_back_equal(
        recs in prop::collection::vec((300.0f64..1500.0, 1.0f64..500.0, 1u32..100), 1..20),
        devs in prop::collection::vec(-1000.0f64..1000.0, 36..72),
        delimiter in prop::sample::select(vec![b',', b';', b'\t']),
        quote_all in any::<bool>(),
    ) {
        let rows: Vec<Vec<String>> = recs.iter().map(|(d, v, o)| vec![cell(*d, delimiter), cell(*v, delimiter), o.to_string()]).collect();
        let bytes = write(delimiter, &["diameter_mm", "speed_kmh", "order"], &rows);
        let back = records::parse_csv("records", &bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let want: Vec<records::RecordInput> = recs.iter().map(|&(diameter_mm, speed_kmh, order)| records::RecordInput { diameter_mm, speed_kmh, order }).collect();
        prop_assert_eq!(back, want);

        let n = devs.len();
        let angles: Vec<f64> = (0..n).map(|i| 360.0 * i as f64 / n as f64).collect();
        let mut w = csv::WriterBuilder::new()
            .delimiter(delimiter)
            .quote_style(if quote_all { csv::QuoteStyle::Always } else { csv::QuoteStyle::Necessary })
            .from_writer(Vec::new());
        w.write_record(["angle_deg", "deviation_um"]).unwrap();
        for (a, d) in angles.iter().zip(&devs) {
            w.write_record([cell(*a, delimiter), cell(*d, delimiter)]).unwrap();
        }
        let p = measured::parse_csv(w.into_inner().unwrap(), None).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&p.angles_deg, &angles);
        prop_assert_eq!(&p.deviations_um[0], &devs);
    }
}
