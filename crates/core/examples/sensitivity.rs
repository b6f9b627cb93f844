//! Prints how far each wheelset choice moves the third vertical bending mode
//! (the table in docs/wheelset.md): `cargo run --release -p wheel-polygon-core --example sensitivity`.
use wheel_polygon_core::rotor::calibration::mode_frequency;
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;

fn main() {
    let base = WheelsetParameters::default();
    let f0 = mode_frequency(&base.model(), "vertical bending 3").unwrap();
    println!("default: {f0:.2} Hz");
    let cases: Vec<(&str, WheelsetParameters)> = vec![
        ("no hub stiffening (hub OD = axle OD 190 mm, the paper's equal-diameter axle)", WheelsetParameters { hub_outer_diameter_m: 0.19, ..base }),
        ("hub OD 280 mm", WheelsetParameters { hub_outer_diameter_m: 0.28, ..base }),
        ("hub OD 310 mm", WheelsetParameters { hub_outer_diameter_m: 0.31, ..base }),
        ("hub length 180 mm", WheelsetParameters { hub_length_m: 0.18, ..base }),
        ("hub length 220 mm", WheelsetParameters { hub_length_m: 0.22, ..base }),
        ("wheel mass 330 kg", WheelsetParameters { wheel_mass_kg: 330.0, ..base }),
        ("wheel mass 370 kg", WheelsetParameters { wheel_mass_kg: 370.0, ..base }),
        ("wheel diametral inertia 18 kg·m²", WheelsetParameters { wheel_diametral_inertia_kg_m2: 18.0, ..base }),
        ("wheel diametral inertia 28 kg·m²", WheelsetParameters { wheel_diametral_inertia_kg_m2: 28.0, ..base }),
        ("track vertical 10 MN/m", WheelsetParameters { track_stiffness_vertical_n_m: 10e6, ..base }),
        ("track vertical 40 MN/m", WheelsetParameters { track_stiffness_vertical_n_m: 40e6, ..base }),
        ("track longitudinal 20 MN/m (vertical mode)", WheelsetParameters { track_stiffness_longitudinal_n_m: 20e6, ..base }),
        ("journal supports 1e10 N/m", WheelsetParameters { journal_stiffness_n_m: 1e10, ..base }),
        ("journal supports 1e9 N/m (a roller bearing's order)", WheelsetParameters { journal_stiffness_n_m: 1e9, ..base }),
        ("three 115 kg brake discs", WheelsetParameters { brake_disc_count: 3, ..base }),
        ("mesh: 16 elements between the seats", WheelsetParameters { elements_between_seats: 16, elements_journal_to_seat: 2, ..base }),
    ];
    for (name, p) in cases {
        match mode_frequency(&p.model(), "vertical bending 3") {
            Ok(f) => println!("| {name} | {f:.1} Hz | {:+.1} Hz |", f - f0),
            Err(e) => println!("| {name} | — | {e} |"),
        }
    }
}
