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
    // The rotation-frequency peak grows with the eccentricity (linear: ×100 from 0.01 to 1 mm).
    assert!(low.windows(2).all(|w| w[1] > w[0]), "{low:?}");
    assert!(low[3] / low[0] > 50.0, "{low:?}");
    // The high-frequency peak sits within 1 % of the model's constant frequency
    // (the third vertical bending mode, 581.6 Hz at standstill) at every e …
    for p in &high {
        assert!((p.frequency_hz - 581.6).abs() / 581.6 < 0.01, "{p:?}");
    }
    // … and its amplitude changes far less than the f2 peak's.
    let amps: Vec<f64> = high.iter().map(|p| p.amplitude).collect();
    let spread = amps.iter().cloned().fold(f64::MIN, f64::max) / amps.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread < 1.5, "high-frequency amplitudes {amps:?}");
}
