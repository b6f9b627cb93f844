//! Measured out-of-roundness against a synthetic profile of known harmonics
//! (the measured-profile issue's acceptance case) and the conventions of
//! ../shared/reference/domain.md.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use wheel_polygon_app::measured::{parse_csv, spectrum};

/// A small deterministic generator (xorshift), so the test needs no crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// 50 µm at order 3 and a 20 dB order 20 (10 µm rms = 14.142 µm amplitude), two
/// revolutions at 0.5°, ±0.2 µm uniform noise, rows shuffled, a second track.
fn synthetic() -> String {
    let a20 = 10.0 * std::f64::consts::SQRT_2;
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut rows: Vec<String> = (0..1440)
        .map(|k| {
            let deg = k as f64 * 0.5;
            let th = deg.to_radians();
            let r = 50.0 * (3.0 * th + 0.4).cos() + a20 * (20.0 * th - 1.1).cos() + 0.4 * (rng.next() - 0.5);
            let second = 5.0 * (7.0 * th).cos();
            format!("{deg},{r:.4},{second:.4}")
        })
        .collect();
    // Shuffle (Fisher–Yates with the same generator).
    for i in (1..rows.len()).rev() {
        let j = (rng.next() * (i + 1) as f64) as usize;
        rows.swap(i, j);
    }
    format!("angle_deg,deviation_um,track_b_um\n{}\n", rows.join("\n"))
}

#[test]
fn known_harmonics_come_back_within_half_a_percent_and_a_tenth_of_a_db() {
    let p = parse_csv(synthetic(), None).unwrap();
    let s = spectrum(&p, 60, Some(920.0)).unwrap();
    assert_eq!(s.revolutions, 2);
    assert_eq!(s.orders.len(), 60);
    let o3 = &s.orders[2];
    let o20 = &s.orders[19];
    assert!((o3.amplitude_um - 50.0).abs() / 50.0 < 0.005, "order 3: {}", o3.amplitude_um);
    assert!((o20.level_db - 20.0).abs() < 0.1, "order 20: {} dB", o20.level_db);
    assert!((o20.amplitude_um - 14.142).abs() / 14.142 < 0.005);
    // Phases: r = A cos(nθ + φ).
    assert!((o3.phase_rad - 0.4).abs() < 0.01, "{}", o3.phase_rad);
    assert!((o20.phase_rad + 1.1).abs() < 0.01, "{}", o20.phase_rad);
    // Everything else is noise, far below.
    assert!(s.orders.iter().filter(|o| o.order != 3 && o.order != 20).all(|o| o.amplitude_um < 0.1));
    // Run-out of the averaged profile: at most 2 × (50 + 14.1) µm.
    assert!(s.runout_um > 100.0 && s.runout_um < 128.3, "{}", s.runout_um);
    // Second track: 5 µm at order 7.
    assert!((s.tracks[1].orders[6].amplitude_um - 5.0).abs() < 0.01);
    // Wavelength of order 20 on a 920 mm wheel: π D / 20 = 144.5 mm.
    assert!((o20.wavelength_mm.unwrap() - PI * 920.0 / 20.0).abs() < 1e-9);
}

#[test]
fn one_third_octave_bands_hold_the_orders_domain_md_names() {
    // domain.md: on a 920 mm wheel the 158 mm band holds orders 17–20 and the
    // 126 mm band orders 21–25.
    let p = parse_csv(synthetic(), None).unwrap();
    let s = spectrum(&p, 60, Some(920.0)).unwrap();
    let band = |c: f64| s.bands.iter().find(|b| (b.centre_mm - c).abs() / c < 0.01).unwrap();
    assert_eq!(band(158.5).orders, [17, 20]);
    assert_eq!(band(125.9).orders, [21, 25]);
    // The 158 mm band carries order 20's energy: 20 dB (plus a little noise).
    assert!((band(158.5).level_db - 20.0).abs() < 0.05, "{}", band(158.5).level_db);
    for b in &s.bands {
        assert!((b.high_mm / b.centre_mm - 10f64.powf(0.05)).abs() < 1e-12);
    }
}

#[test]
fn arc_length_positions_need_and_use_the_diameter() {
    let d = 920.0;
    let rows: Vec<String> = (0..720)
        .map(|k| {
            let th = 2.0 * PI * k as f64 / 720.0;
            format!("{},{}", th / (2.0 * PI) * PI * d, 8.0 * (18.0 * th).cos())
        })
        .collect();
    let text = format!("arc_mm,deviation_um\n{}\n", rows.join("\n"));
    assert!(parse_csv(&text, None).unwrap_err().to_string().contains("give the wheel diameter"));
    let s = spectrum(&parse_csv(&text, Some(d)).unwrap(), 30, Some(d)).unwrap();
    assert!((s.orders[17].amplitude_um - 8.0).abs() < 1e-6);
}

#[test]
fn malformed_files_give_line_numbered_errors() {
    let cases = [
        ("", "empty"),
        ("angle_deg\n0\n", "no deviation column"),
        ("deviation_um,x\n1,2\n", "position column 'angle_deg', 'angle_rad' or 'arc_mm'"),
        ("angle_deg,deviation_um\n0,1\n1,abc\n", "line 3: column 'deviation_um': 'abc' is not a number"),
        ("angle_deg,deviation_um\n0,1\n1\n", "line 3: expected 2 values"),
        ("angle_deg,deviation_um\n0,1\n5,2\n5,3\n", "line 4: position 5 repeats line 3"),
        // −180 … 180 exports are read (docs/inputs.md); below −360° is not a place on a revolution.
        ("angle_deg,deviation_um\n0,1\n-365,2\n", "line 3: position -365° is outside -360° … 36000°"),
        ("angle_deg,deviation_um\n0,\n", "line 2: column 'deviation_um' is empty"),
        ("angle_deg,deviation_um\n0,1\n90,2\n180,1\n", "revolution 1 has 3 samples"),
    ];
    for (text, want) in cases {
        let r = parse_csv(text, None).and_then(|p| spectrum(&p, 60, None));
        let e = r.unwrap_err().to_string();
        assert!(e.contains(want), "{text:?}: {e}");
    }
}

#[test]
fn a_closing_point_at_360_degrees_belongs_to_the_first_revolution() {
    let mut rows: Vec<String> = (0..=720).map(|k| format!("{},{}", k as f64 * 0.5, 3.0 * (5.0 * (k as f64 * 0.5).to_radians()).cos())).collect();
    rows.push(String::new());
    let s = spectrum(&parse_csv(format!("angle_deg,deviation_um\n{}", rows.join("\n")), None).unwrap(), 10, None).unwrap();
    assert_eq!(s.revolutions, 1);
    assert!(s.notes.iter().any(|n| n.contains("closes revolution 1")));
    assert!((s.orders[4].amplitude_um - 3.0).abs() < 1e-9);
}

/// Issue 25, "a spectrum that cannot invent polygons": a 920 mm wheel measured at 4096
/// samples per turn with 4 mm-wavelength roughness (orders 718–726, 5 µm in all) and,
/// when `polygon_um` > 0, a 23-lobe polygon of that amplitude; `revolutions` turns, the
/// positions written in `unit` to `decimals` places, `jitter` (a fraction of a step) moving
/// each sample off its even place before it is written.
fn rough_profile(polygon_um: f64, revolutions: usize, unit: &str, decimals: usize, jitter: f64) -> String {
    let d = 920.0;
    let k = 4096;
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let rows: Vec<String> = (0..k * revolutions)
        .map(|i| {
            let deg = 360.0 * (i as f64 + jitter * (rng.next() - 0.5)) / k as f64;
            let th = deg.to_radians();
            let rough: f64 = (718..=726).map(|n| 5.0 / 9.0 * (f64::from(n) * th + 0.7 * f64::from(n)).cos()).sum();
            let r = polygon_um * (23.0 * th + 0.4).cos() + rough;
            let pos = match unit {
                "angle_deg" => deg,
                "angle_rad" => th,
                _ => th / (2.0 * PI) * PI * d, // arc_mm
            };
            format!("{pos:.decimals$},{r:.4}")
        })
        .collect();
    format!("{unit},deviation_um\n{}\n", rows.join("\n"))
}

#[test]
fn roughness_alone_shows_no_polygon_however_the_positions_are_written() {
    for (unit, decimals, jitter) in [("angle_deg", 4, 0.0), ("angle_deg", 6, 0.6), ("angle_rad", 5, 0.0), ("arc_mm", 2, 0.0), ("arc_mm", 4, 0.3)] {
        let p = parse_csv(rough_profile(0.0, 1, unit, decimals, jitter), Some(920.0)).unwrap();
        let s = spectrum(&p, 60, Some(920.0)).unwrap();
        let worst = s.orders.iter().map(|o| o.amplitude_um).fold(0.0, f64::max);
        assert!(worst < 0.2, "{unit} to {decimals} places, jitter {jitter}: order up to 60 shows {worst} µm ({:?})", s.notes);
    }
}

#[test]
fn a_30_um_polygon_under_roughness_reads_30_um_within_1_um() {
    for revolutions in [1, 3] {
        for (unit, decimals, jitter) in [("angle_deg", 4, 0.0), ("angle_deg", 6, 0.6), ("angle_rad", 4, 0.0), ("angle_rad", 6, 0.4), ("arc_mm", 2, 0.0)] {
            let p = parse_csv(rough_profile(30.0, revolutions, unit, decimals, jitter), Some(920.0)).unwrap();
            let s = spectrum(&p, 60, Some(920.0)).unwrap();
            let o23 = s.orders[22].amplitude_um;
            assert!((o23 - 30.0).abs() < 1.0, "{revolutions} turns, {unit} to {decimals} places, jitter {jitter}: order 23 reads {o23} µm");
            let worst = s.orders.iter().filter(|o| o.order != 23).map(|o| o.amplitude_um).fold(0.0, f64::max);
            assert!(worst < 0.3, "{unit}: another order shows {worst} µm");
        }
    }
}

/// Evenly spaced samples written in radians to 3 decimals (720 per turn: the rounding is
/// up to 5.7 % of a step) count as uniform, and order 60 is not attenuated.
#[test]
fn evenly_spaced_positions_rounded_as_written_count_as_uniform() {
    let rows: Vec<String> = (0..720)
        .map(|k| {
            let th = 2.0 * PI * k as f64 / 720.0;
            format!("{th:.3},{:.5}", 10.0 * (60.0 * th).cos() + 4.0 * (7.0 * th).sin())
        })
        .collect();
    let s = spectrum(&parse_csv(format!("angle_rad,deviation_um\n{}\n", rows.join("\n")), None).unwrap(), 60, None).unwrap();
    assert!(s.notes.iter().any(|n| n.contains("uniform (720 per revolution)")), "{:?}", s.notes);
    assert!((s.orders[59].amplitude_um - 10.0).abs() < 0.05, "order 60: {}", s.orders[59].amplitude_um);
    assert!((s.orders[6].amplitude_um - 4.0).abs() < 0.02, "order 7: {}", s.orders[6].amplitude_um);
}

/// The worst case of the old reader: 5 µm of roughness at order 697 (4.1 mm on a 920 mm
/// wheel) folds onto order 720 − 697 = 23 of a 720-point grid, the calculator's 23 lobes at
/// 262 km/h: it read as a 4.5 µm polygon. Evenly spaced (angles to 4 decimals) and jittered
/// samples now show nothing there.
#[test]
fn roughness_at_720_minus_23_is_not_read_as_23_lobes() {
    for jitter in [0.0, 0.5] {
        let mut rng = Rng(7);
        let rows: Vec<String> = (0..4096)
            .map(|i| {
                let deg = 360.0 * (i as f64 + jitter * (rng.next() - 0.5)) / 4096.0;
                format!("{deg:.4},{:.4}", 5.0 * (697.0 * deg.to_radians() + 1.0).cos())
            })
            .collect();
        let s = spectrum(&parse_csv(format!("angle_deg,deviation_um\n{}\n", rows.join("\n")), None).unwrap(), 60, Some(920.0)).unwrap();
        assert!(s.orders[22].amplitude_um < 0.05, "jitter {jitter}: order 23 reads {} µm", s.orders[22].amplitude_um);
    }
}
