//! The calculator against the source paper ("Generation and Evolution Conditions
//! of Polygonal Wear of High-Speed Wheel", Shock and Vibration 2021; copy in
//! ../shared/reference/paper-polygonal-wear.txt) and domain.md beside it.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use wheel_polygon_app::calculator::{self, CalculatorInput, Status};
use wheel_polygon_core::critical::{analyse_order, critical_speed_m_s, estimate_frequency, FieldRecord};
use wheel_polygon_core::units::{kmh_to_m_s, m_s_to_kmh};

/// Paper, Table 1: field data of an EMU at 300 km/h, (D mm, order N, ω rad/s, f2 Hz, printed f1 Hz).
const TABLE_1: [(f64, u32, f64, f64, f64); 3] = [
    (915.0, 20, 182.1, 29.0, 580.1),
    (875.0, 19, 190.5, 30.3, 576.3),
    (830.0, 18, 200.8, 32.0, 575.6),
];

fn record(d_mm: f64, n: u32) -> FieldRecord {
    FieldRecord {
        diameter_m: d_mm / 1000.0,
        speed_m_s: kmh_to_m_s(300.0),
        order: n,
    }
}

#[test]
fn table_1_exact_frequencies() {
    // f1 = N v / (π D) computed exactly: 579.8 / 576.0 / 575.3 Hz (domain.md), to 0.05 Hz.
    let expected = [579.8, 576.0, 575.3];
    let recs: Vec<FieldRecord> = TABLE_1.iter().map(|r| record(r.0, r.1)).collect();
    let est = estimate_frequency(&recs).unwrap();
    for (f, e) in est.per_record_hz.iter().zip(expected) {
        assert!((f - e).abs() < 0.05, "{f} vs {e}");
    }
    // Mean and sample standard deviation of the three.
    assert!(
        (est.frequency_hz - 577.016).abs() < 0.001,
        "{}",
        est.frequency_hz
    );
    let std = est.std_hz.unwrap();
    assert!((std - 2.438).abs() < 0.001, "{std}");
}

#[test]
fn table_1_omega_and_f2_columns() {
    // The paper's ω = 2v/D and f2 = v/(πD) columns, to their printed rounding (0.05).
    for (d, n, omega, f2, _) in TABLE_1 {
        let a = analyse_order(d / 1000.0, kmh_to_m_s(300.0), 580.0);
        assert!(
            (a.angular_velocity_rad_s - omega).abs() < 0.05,
            "ω at {d}: {}",
            a.angular_velocity_rad_s
        );
        assert!(
            (a.rotation_frequency_hz - f2).abs() < 0.05,
            "f2 at {d}: {}",
            a.rotation_frequency_hz
        );
        let _ = n;
    }
}

#[test]
fn table_1_printed_values_came_from_pi_equal_3_14() {
    // The paper prints 580.1 / 576.3 / 575.6 Hz, 0.3 Hz above the exact values. The
    // foundation issue attributes this to rounding ω first; that does not reproduce
    // them (ω rounded to 0.1 rad/s gives 579.6 / 576.1 / 575.2 Hz). Computing with
    // π ≈ 3.14 reproduces all three to the printed digit, so that is what the
    // paper did. The product uses the exact π.
    let v = kmh_to_m_s(300.0);
    // The paper's rounded π, deliberately not the constant.
    #[allow(clippy::approx_constant)]
    const PAPER_PI: f64 = 3.14;
    for (d, n, _, _, printed) in TABLE_1 {
        let with_3_14 = f64::from(n) * v / (PAPER_PI * d / 1000.0);
        assert!(
            (with_3_14 - printed).abs() < 0.05,
            "π=3.14 at {d}: {with_3_14} vs {printed}"
        );
        let omega_rounded = (2.0 * v / (d / 1000.0) * 10.0).round() / 10.0;
        let with_rounded_omega = f64::from(n) * omega_rounded / (2.0 * PI);
        assert!(
            (with_rounded_omega - printed).abs() > 0.05,
            "rounded ω reproduces {printed} at {d}"
        );
        let exact = f64::from(n) * v / (PI * d / 1000.0);
        assert!((printed - exact - 0.3).abs() < 0.05, "offset at {d}");
    }
}

#[test]
fn figure_7_orders() {
    // Paper, Figure 7 (D = 920 mm): N = 25.22, 23.2, 23, 18 at 240, 260, 262, 335 km/h.
    // With f1 = 580 … 581.6 Hz the orders fall in the ranges the issue states.
    let cases = [
        (240.0, 25.1, 25.25),
        (260.0, 23.2, 23.3),
        (262.0, 23.0, 23.1),
        (335.0, 18.0, 18.1),
    ];
    for (v, lo, hi) in cases {
        for f1 in [580.0, 581.6] {
            let m = analyse_order(0.920, kmh_to_m_s(v), f1).order;
            assert!(m >= lo && m <= hi, "{v} km/h, {f1} Hz: m = {m}");
        }
    }
    // The paper's printed 25.22 at 240 km/h matches f1 = 581.6 Hz (25.21).
    assert!((analyse_order(0.920, kmh_to_m_s(240.0), 581.6).order - 25.22).abs() < 0.01);
}

#[test]
fn figure_7_critical_speeds() {
    // v_N = π D f1 / N: 262.4 km/h for N = 23 and 335.3 km/h for N = 18 at 580 Hz,
    // the speeds at which the paper shows 23- and 18-lobed wheels.
    assert!((m_s_to_kmh(critical_speed_m_s(0.920, 580.0, 23)) - 262.39).abs() < 0.01);
    assert!((m_s_to_kmh(critical_speed_m_s(0.920, 580.0, 18)) - 335.27).abs() < 0.01);
    // With a ±2 Hz tolerance the verdict is "critical" at 262 and 335 km/h
    // (N f2 = 579.1 and 579.5 Hz) and not at 240 and 260 km/h (576.6 and 574.7 Hz),
    // the paper's polygon / even-wear split. With the default ±5 Hz, 240 km/h
    // counts as critical: it lies in order 25's band (v_25 = 241.4 km/h, band
    // 239.3–243.5 km/h). The tolerance states how well f1 is known, not how
    // narrow the growth band is; the transient model sets the latter.
    let at = |v: f64, tol: f64| {
        let input = CalculatorInput {
            speed_kmh: v,
            tolerance_hz: tol,
            ..Default::default()
        };
        calculator::calculate(&input).unwrap().verdicts[0].clone()
    };
    assert_eq!(at(262.0, 2.0).status, Status::On);
    assert_eq!(at(335.0, 2.0).status, Status::On);
    assert_ne!(at(240.0, 2.0).status, Status::On);
    assert_eq!(at(260.0, 2.0).status, Status::Clear);
    assert_eq!(at(240.0, 5.0).status, Status::On);
    assert!((at(240.0, 5.0).nearest_critical_speed_kmh - 241.40).abs() < 0.01);
}

#[test]
fn section_2_3_wheel_life_at_300_kmh() {
    // At 300 km/h and f1 = 577 Hz (Table 1's mean) the critical diameters are 919.4,
    // 873.5 and 827.5 mm for orders 20, 19, 18: the three high-wear periods the paper
    // reports at 915, 875 and 830 mm, each within 1 %.
    let rows = calculator::critical_diameters(300.0, &[577.0], 5.0, (825.0, 920.0)).unwrap();
    let orders: Vec<u32> = rows.iter().map(|r| r.order).collect();
    assert_eq!(orders, vec![20, 19, 18]);
    for (row, d) in rows.iter().zip([915.0, 875.0, 830.0]) {
        // Each measured diameter lies within 1 % of its order's critical diameter.
        assert!((row.diameter_mm - d).abs() / d < 0.01, "{row:?}");
    }
}

#[test]
fn several_frequencies() {
    // domain.md: f1 is an input, possibly several (580 and 300 Hz).
    let r = calculator::calculate(&CalculatorInput {
        frequencies_hz: vec![580.0, 300.0],
        ..Default::default()
    })
    .unwrap();
    assert_eq!(r.verdicts.len(), 2);
    // 300 Hz at 920 mm, 300 km/h: m = 300 / 28.83 = 10.41.
    assert!(
        (r.verdicts[1].order.analysis.order - 10.406).abs() < 0.01,
        "{}",
        r.verdicts[1].order.analysis.order
    );
    // Each f1 lists its own orders on the map: 15-30 at 580 Hz, 8-15 at 300 Hz.
    let orders = |f: f64| r.critical_speeds.iter().filter(|c| c.frequency_hz == f).map(|c| c.order).collect::<Vec<_>>();
    assert_eq!(orders(580.0), (15..=30).collect::<Vec<_>>());
    assert_eq!(orders(300.0), (8..=15).collect::<Vec<_>>());
}
