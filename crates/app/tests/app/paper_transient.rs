//! The paper's Figures 5–6 (section 4.1): at f2 = 30 Hz and eccentricity 0.01,
//! 0.1, 0.5 and 1 mm, the spectrum of the left wheel's vertical displacement has
//! a peak at f2 that grows with e, and a high-frequency peak within 1 % of the
//! model's constant frequency whose amplitude changes far less with e.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::spectrum::{amplitude_spectrum, peak_between};
use wheel_polygon_app::transient::SimulationInput;
use wheel_polygon_core::wheel_rail::simulate;

#[test]
fn figures_5_and_6_unbalance_and_constant_frequency() {
    let model = WheelsetParameters::default().model();
    // f2 = 30 Hz on a 920 mm wheel: v = π D f2 = 312.2 km/h.
    let speed_kmh = PI * 0.92 * 30.0 * 3.6;
    let mut low = Vec::new();
    let mut high = Vec::new();
    for e_mm in [0.01, 0.1, 0.5, 1.0] {
        let input = SimulationInput { speed_kmh, diameter_mm: 920.0, ..SimulationInput::default().with(|r| { r.duration_s = 0.5; r.time_step_s = 2e-5; r.eccentricity_m = e_mm * 1e-3; r.rail_roughness_db = Some(0.0); }) };
        let r = simulate(&model, &input.to_core()).unwrap();
        assert!((r.rotation_frequency_hz - 30.0).abs() < 1e-9);
        let s = amplitude_spectrum(&r.vertical_m[0], r.time_step_s).unwrap();
        let p2 = peak_between(&s, 25.0, 35.0).unwrap();
        let p1 = peak_between(&s, 500.0, 700.0).unwrap();
        eprintln!("e = {e_mm} mm: f2 peak {:.2} Hz {:.3e} m; high peak {:.1} Hz {:.3e} m; losses {:?}",
            p2.frequency_hz, p2.amplitude, p1.frequency_hz, p1.amplitude, r.contact_losses);
        assert!((p2.frequency_hz - 30.0).abs() < 0.6, "{p2:?}");
        low.push(p2.amplitude);
        high.push(p1);
    }
    // The model is linear while the wheels keep contact (no losses above), and the
    // unbalance force m e Ω² is linear in e: the rotation-frequency peak per mm of
    // eccentricity is the same at every e (achieved: the four agree to 4.9e-7; the
    // rails' roughness adds its own small share at 30 Hz).
    let per_mm: Vec<f64> = low.iter().zip([0.01, 0.1, 0.5, 1.0]).map(|(a, e)| a / e).collect();
    let ratio = per_mm.iter().cloned().fold(f64::MIN, f64::max) / per_mm.iter().cloned().fold(f64::MAX, f64::min);
    eprintln!("f2 peak per mm {per_mm:?}: spread {:.2e}", ratio - 1.0);
    assert!(ratio - 1.0 < 5e-6, "{low:?}");
    // The high-frequency peak sits at the model's constant frequency (the third vertical
    // bending mode at standstill, from the modal solver): within 1 %, because the track
    // springs under the wheels shift it (achieved: 580.3 Hz against 581.6 Hz, 0.22 %).
    let f1 = wheel_polygon_core::rotor::calibration::mode_frequency(&model, "vertical bending 3").unwrap();
    for p in &high {
        assert!((p.frequency_hz - f1).abs() / f1 < 0.01, "{p:?} against {f1} Hz");
    }
    // … and its amplitude does not depend on e: it rings from the rails' roughness, the
    // unbalance excites only f2; achieved: the four agree to 5.3e-6, the f2 peak's
    // leakage into the band).
    let amps: Vec<f64> = high.iter().map(|p| p.amplitude).collect();
    let spread = amps.iter().cloned().fold(f64::MIN, f64::max) / amps.iter().cloned().fold(f64::MAX, f64::min);
    eprintln!("high peak spread {:.2e}", spread - 1.0);
    assert!(spread - 1.0 < 5e-5, "high-frequency amplitudes {amps:?}");
}

#[test]
fn the_constant_frequency_is_the_mode_on_the_track_not_a_roughness_line() {
    // Issue 14, item 4. The rails' roughness has a line at every bin of the run (1/T), so
    // the reported constant frequency is fitted to the response's resonance (a single-pole
    // fit with the rails' lines as inputs, wheel_rail::identify_resonance), not read off the
    // nearest line. Against a second method, the modal solve of the wheelset on its track
    // at the run's speed (wheel_rail::on_track; itself checked against the run's FRF):
    // within 0.2 Hz for runs of 1, 2 and 4 s at 300 km/h, at 312.2 km/h (f2 = 30 Hz, the
    // paper's Figure 6) and with three brake discs (a trailer axle, mode near 420 Hz).
    use wheel_polygon_app::transient::{transient_report, PeakKind};
    let plain = WheelsetParameters::default().model();
    let discs = WheelsetParameters { brake_disc_count: 3, ..WheelsetParameters::default() }.model();
    let f2_30 = PI * 0.92 * 30.0 * 3.6;
    for (what, model, speed_kmh, duration_s) in [
        ("300 km/h, 1 s", &plain, 300.0, 1.0),
        ("300 km/h, 2 s", &plain, 300.0, 2.0),
        ("300 km/h, 4 s", &plain, 300.0, 4.0),
        ("312.2 km/h, 1 s", &plain, f2_30, 1.0),
        ("312.2 km/h, 4 s", &plain, f2_30, 4.0),
        ("three brake discs, 300 km/h, 1 s", &discs, 300.0, 1.0),
        ("three brake discs, 300 km/h, 2 s", &discs, 300.0, 2.0),
        ("three brake discs, 300 km/h, 4 s", &discs, 300.0, 4.0),
    ] {
        let input = SimulationInput { speed_kmh, ..SimulationInput::transient_run().with(|r| r.duration_s = duration_s) };
        let r = transient_report(model, &input).unwrap();
        let c = r.constant_frequency.clone().expect("the model has the mode");
        let fit = c.response_fit_hz.expect("a fit on rough rails");
        let peak = r.peaks.iter().find(|p| p.kind == PeakKind::ConstantFrequency).unwrap();
        eprintln!(
            "{what}: on the track {:.4} Hz (ζ {:.2e}); fitted {fit:.4} Hz (ζ {:.2e}); Hann peak {:.3} Hz",
            c.on_track_mode_hz, c.on_track_damping_ratio, c.response_fit_damping_ratio.unwrap(), c.spectrum_peak_hz.unwrap()
        );
        assert_eq!(peak.frequency_hz, fit, "the reported constant frequency is the fit");
        // Achieved on the plain wheelset 0.0018–0.0026 Hz (the mode is 0.96 Hz wide). With
        // three brake discs the on-track pair is 413.9 Hz (ζ 0.016) and 425.8 Hz (ζ 0.019),
        // both coupled and overlapping (13 and 16 Hz wide); the two-pole fit with
        // Sanathanan–Koerner weights and a free-decay numerator two degrees above the
        // poles' lands 0.037 (1 s), 0.026 (2 s) and 0.015 Hz (4 s) below the modal solve
        // (docs/transient.md). Issue 14 asks for 0.2 Hz.
        let bound = if what.starts_with("three brake discs") { 0.05 } else { 0.005 };
        assert!((fit - c.on_track_mode_hz).abs() < bound, "{what}: fitted {fit} Hz against {} Hz on the track", c.on_track_mode_hz);
    }
}
