//! The paper's Figures 5–6 (section 4.1): at f2 = 30 Hz and eccentricity 0.01,
//! 0.1, 0.5 and 1 mm, the spectrum of the left wheel's vertical displacement has
//! a peak at f2 that grows with e, and a high-frequency peak within 1 % of the
//! model's constant frequency whose amplitude changes far less with e.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use wheel_polygon::rotor::wheelset::WheelsetParameters;
use wheel_polygon::spectrum::{amplitude_spectrum, peak_between};
use wheel_polygon::app::transient::SimulationInput;
use wheel_polygon::wheel_rail::simulate;

#[test]
fn figures_5_and_6_unbalance_and_constant_frequency() {
    let model = WheelsetParameters::default().model();
    // f2 = 30 Hz on a 920 mm wheel: v = π D f2 = 312.2 km/h.
    let speed_kmh = PI * 0.92 * 30.0 * 3.6;
    let mut low = Vec::new();
    let mut high = Vec::new();
    for e_mm in [0.01, 0.1, 0.5, 1.0] {
        let input = SimulationInput {
            speed_kmh,
            diameter_mm: 920.0,
            duration_s: 0.5,
            time_step_s: 2e-5,
            eccentricity_m: e_mm * 1e-3,
            rail_roughness_db: Some(0.0),
            ..Default::default()
        };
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
    let f1 = wheel_polygon::rotor::calibration::mode_frequency(&model, "vertical bending 3").unwrap();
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
