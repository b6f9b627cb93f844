//! The files depot staff bring, as spreadsheets export them: each kind (profile,
//! fleet, field records) from Excel or LibreOffice in a German or French locale
//! (';' between columns, decimal commas, quotes, a byte-order mark, CRLF, a units
//! row, trailing empty columns) reads to the same numbers as the plain CSV; a
//! file that fails on every line gives a short answer with its likely cause.

use wheel_polygon_app::calculator::estimate_csv;
use wheel_polygon_app::measured::{parse_csv as profile_csv, spectrum};
use wheel_polygon_app::{fleet, records, table};
use wheel_polygon_core::error::Errors;

/// 720 samples, 0.5° apart, of a 20-lobed wheel (14 µm) on a 1.5 µm offset,
/// as (angle, deviation) with the deviation rounded to 0.1 µm.
fn samples() -> Vec<(f64, f64)> {
    (0..720)
        .map(|k| {
            let a = k as f64 * 0.5;
            (a, ((1.5 + 14.0 * (20.0 * a.to_radians()).cos()) * 10.0).round() / 10.0)
        })
        .collect()
}

/// A number with a decimal comma, as a German spreadsheet writes it.
fn de(x: f64) -> String {
    format!("{x:.1}").replace('.', ",")
}

fn plain_profile() -> String {
    let rows: String = samples().iter().map(|(a, d)| format!("{a},{d}\n")).collect();
    format!("angle_deg,deviation_um\n{rows}")
}

/// The report's text (what the page and the command line show) and its checks:
/// at most five line errors, the count, the cause, under `field`, short.
fn short_answer(e: &Errors, field: &str, more: usize) -> String {
    let text = e.to_string();
    assert!(e.0.iter().all(|x| x.field == field), "{e:?}");
    let lines = e.0.iter().filter(|x| x.message.starts_with("line ")).count();
    assert_eq!(lines, table::MAX_LINE_ERRORS, "{text}");
    assert_eq!(e.0[table::MAX_LINE_ERRORS].message, format!("… and {more} more lines with errors"));
    assert!(e.0.last().unwrap().message.starts_with("Likely cause: "), "{text}");
    assert_eq!(e.0.len(), table::MAX_LINE_ERRORS + 2, "{text}");
    assert!(text.len() < 1000, "{} characters: {text}", text.len());
    text
}

#[test]
fn a_german_profile_export_reads_as_the_plain_file() {
    let plain = profile_csv(plain_profile(), None).unwrap();
    // The file: ';' and decimal commas.
    let rows: String = samples().iter().map(|(a, d)| format!("{};{}\n", de(*a), de(*d))).collect();
    let semicolons = profile_csv(format!("angle_deg;deviation_um\n{rows}"), None).unwrap();
    assert_eq!(semicolons.angles_deg, plain.angles_deg);
    assert_eq!(semicolons.deviations_um, plain.deviations_um);
    assert_eq!((semicolons.angles_deg[1], semicolons.deviations_um[0][0]), (0.5, 15.5));
    // LibreOffice with every option a depot may meet: BOM, CRLF, quoted header with
    // units, a units row, quoted cells, trailing empty columns, an empty row.
    let rows: String = samples().iter().map(|(a, d)| format!("\"{}\";\"{}\";;\r\n", de(*a), de(*d))).collect();
    let text = format!("\u{feff}\"Angle [°]\";\"Deviation [µm]\";;\r\n\"[°]\";\"[µm]\";;\r\n;;;\r\n{rows}");
    let office = profile_csv(&text, None).unwrap();
    assert_eq!(office.angles_deg, plain.angles_deg);
    assert_eq!(office.deviations_um, plain.deviations_um);
    assert!(office.notes.iter().any(|n| n.starts_with("line 2 ([°] [µm]) is read as a units row")), "{:?}", office.notes);
    // Tab-separated (Excel's "Text (tab delimited)"), with decimal commas.
    let rows: String = samples().iter().map(|(a, d)| format!("{}\t{}\n", de(*a), de(*d))).collect();
    let tabs = profile_csv(format!("angle_deg\tdeviation_um\n{rows}"), None).unwrap();
    assert_eq!(tabs.deviations_um, plain.deviations_um);
    // The same spectrum: order 20 at 14 µm.
    let (s, p) = (spectrum(&office, 30, Some(920.0)).unwrap(), spectrum(&plain, 30, Some(920.0)).unwrap());
    assert_eq!((s.orders.clone(), s.bands.clone(), s.runout_um), (p.orders, p.bands, p.runout_um));
    assert!((s.orders[19].amplitude_um - 14.0).abs() < 0.05, "{}", s.orders[19].amplitude_um);
}

#[test]
fn a_german_fleet_export_reads_as_the_plain_file() {
    let plain = fleet::parse_csv("wheel_id,diameter_mm,speed_kmh,measured_order,measured_level_db\nA-01,915,300,20,18.5\nB-12,862.5,300,,\n").unwrap();
    let text = "\u{feff}Wheel ID;Diameter [mm];Speed [km/h];Measured order;Measured level [dB];;\r\n;mm;km/h;;dB;;\r\n\"A-01\";915;300;20;18,5;;\r\n\"B-12\";862,5;300;;;;\r\n";
    let office = fleet::parse_csv(text).unwrap();
    assert_eq!(office, plain);
    assert_eq!(office[1].diameter_mm, 862.5);
    let tabs = fleet::parse_csv("wheel_id\tdiameter_mm\tspeed_kmh\nA-01\t915\t300\n").unwrap();
    assert_eq!((tabs[0].wheel_id.as_str(), tabs[0].diameter_mm), ("A-01", 915.0));
}

#[test]
fn a_german_records_export_reads_as_the_plain_file() {
    let plain = records::parse_csv("records", "diameter_mm,speed_kmh,order\n915.5,300,20\n875,300,19\n").unwrap();
    let office = records::parse_csv("records", "\u{feff}Diameter (mm);Speed (km/h);Order\r\nmm;km/h;\r\n915,5;300;20\r\n875;300,0;19\r\n").unwrap();
    assert_eq!(office, plain);
    assert_eq!(
        estimate_csv("diameter_mm;speed_kmh;order\n915,5;300;20\n").unwrap(),
        estimate_csv("diameter_mm,speed_kmh,order\n915.5,300,20\n").unwrap()
    );
}

#[test]
fn a_profile_failing_on_all_720_lines_gives_five_errors_the_count_and_the_cause() {
    // Decimal commas in a comma file: every number cut in two.
    let rows: String = samples().iter().map(|(a, d)| format!("{},{}\n", de(*a), de(*d))).collect();
    let e = profile_csv(format!("angle_deg,deviation_um\n{rows}"), None).unwrap_err();
    let text = short_answer(&e, "profile", 715);
    assert!(e.0[0].message.starts_with("line 2: expected 2 values (angle_deg,deviation_um) separated by ',', found 4"), "{text}");
    assert!(text.contains("decimal commas and commas between the columns"), "{text}");
    // Thousands separators in a ';' file.
    let rows: String = (0..720).map(|k| format!("{};1.234,5\n", k)).collect();
    let e = profile_csv(format!("angle_deg;deviation_um\n{rows}"), None).unwrap_err();
    let text = short_answer(&e, "profile", 715);
    assert!(e.0[0].message.starts_with("line 2: column 'deviation_um': '1.234,5' is not a number"), "{text}");
    assert!(text.contains("thousands separator"), "{text}");
    // Units in the cells.
    let rows: String = (0..720).map(|k| format!("{k};1,5 µm\n")).collect();
    let text = short_answer(&profile_csv(format!("angle_deg;deviation_um\n{rows}"), None).unwrap_err(), "profile", 715);
    assert!(text.contains("unit after the number ('1,5 µm' in column 'deviation_um')"), "{text}");
}

#[test]
fn fleet_and_records_files_that_fail_give_the_same_short_answer() {
    let rows: String = (0..720).map(|k| format!("W{k};n/a;300\n")).collect();
    let e = fleet::parse_csv(format!("wheel_id;diameter_mm;speed_kmh\n{rows}")).unwrap_err();
    let text = short_answer(&e, "fleet", 715);
    assert!(e.0[0].message.starts_with("line 2: wheel diameter must be a number"), "{text}");
    assert!(text.contains("column 'diameter_mm' holds text"), "{text}");
    let rows: String = (0..720).map(|k| format!("{},5,300,20\n", 830 + k % 90)).collect();
    let e = records::parse_csv("records", format!("diameter_mm,speed_kmh,order\n{rows}")).unwrap_err();
    let text = short_answer(&e, "records", 715);
    assert!(text.contains("decimal commas"), "{text}");
}

#[test]
fn a_header_that_is_missing_or_misspelt_is_named() {
    let rows: String = samples().iter().map(|(a, d)| format!("{a},{d}\n")).collect();
    let e = profile_csv(&rows, None).unwrap_err();
    assert_eq!(e.0.len(), 2, "{e}");
    assert!(e.0[1].message.contains("no header line"), "{e}");
    let e = fleet::parse_csv("wheel_id,diamter_mm,speed_kmh\nA,915,300\n").unwrap_err();
    assert!(e.0[1].message.contains("misspelt column name: 'diamter_mm' for 'diameter_mm'?"), "{e}");
    assert!(e.to_string().len() < 400);
}

/// The structural damping ratio in a model file: read and written as given, the paper's 0
/// when left out (and then not written), and a value out of range named by its field.
#[test]
fn a_model_file_carries_its_structural_damping_ratio() {
    use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
    use wheel_polygon_app::files::JsonFile;
    use wheel_polygon_core::rotor::RotorModel;
    let plain = WheelsetParameters::default().model().to_json();
    assert!(!plain.contains("structural_damping_ratio"), "the paper's 0 is not written");
    assert_eq!(RotorModel::from_json(&plain).unwrap().structural_damping_ratio, 0.0);
    let damped = plain.replacen("\"name\":", "\"structural_damping_ratio\": 0.005,\n  \"name\":", 1);
    let m = RotorModel::from_json(&damped).unwrap();
    assert_eq!(m.structural_damping_ratio, 0.005);
    assert!(m.to_json().contains("\"structural_damping_ratio\": 0.005"), "{}", m.to_json());
    let bad = plain.replacen("\"name\":", "\"structural_damping_ratio\": 0.9,\n  \"name\":", 1);
    let e = RotorModel::from_json(&bad).unwrap_err();
    assert!(e.0.iter().any(|x| x.field == "structural_damping_ratio"), "{e}");
}
