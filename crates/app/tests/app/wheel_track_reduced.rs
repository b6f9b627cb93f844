//! The fast path of the wheel–track run — the standstill modes up to 3 kHz as
//! coordinates — against every degree of freedom of the model.
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::spectrum::{amplitude_spectrum, peak_between};
use wheel_polygon_app::transient::SimulationInput;
use wheel_polygon_core::wheel_rail::{simulate, Coordinates, Start};

#[test]
fn modal_coordinates_reproduce_the_full_model() {
    let model = WheelsetParameters::default().model();
    // A start from rest rings every mode; unbalance, rail roughness and a saturating
    // mean creepage load the run as hard as the wear runs do.
    let input = SimulationInput { speed_kmh: 300.0, ..SimulationInput::default().with(|r| { r.duration_s = 0.25; r.eccentricity_m = 1e-4; r.rail_roughness_db = Some(0.0); r.traction_creepage = 1.444e-4; r.start = Start::Rest; }) }
    .to_core();
    let full = simulate(&model, &input.with(|r| r.coordinates = Coordinates::Full)).unwrap();
    let fast = simulate(&model, &input).unwrap();
    assert_eq!(full.coordinates, 60);
    assert!(fast.coordinates < 24, "{} modes kept", fast.coordinates);
    for w in 0..2 {
        for (name, a, b) in [
            ("vertical", &full.vertical_m[w], &fast.vertical_m[w]),
            ("longitudinal", &full.longitudinal_m[w], &fast.longitudinal_m[w]),
            ("creep force", &full.creep_force_n[w], &fast.creep_force_n[w]),
        ] {
            let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let worst = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            eprintln!("wheel {w} {name}: max {scale:.3e}, worst difference {worst:.3e}");
            // Achieved: 1.5e-4 of the largest value for both displacements, 6.9e-3 for the
            // creep force (it follows the wheel's longitudinal velocity, which the kept
            // modes reproduce less closely than the displacement).
            let bound = if name == "creep force" { 1e-2 } else { 1.5e-3 };
            assert!(worst < bound * scale, "wheel {w} {name}: {worst:e} against {scale:e}");
        }
        // The constant-frequency peak: same frequency, same height.
        let (sa, sb) = (amplitude_spectrum(&full.vertical_m[w], full.time_step_s).unwrap(), amplitude_spectrum(&fast.vertical_m[w], fast.time_step_s).unwrap());
        let (pa, pb) = (peak_between(&sa, 500.0, 700.0).unwrap(), peak_between(&sb, 500.0, 700.0).unwrap());
        eprintln!("peak {:.4} / {:.4} Hz, amplitude ratio {:.3e}", pa.frequency_hz, pb.frequency_hz, pb.amplitude / pa.amplitude - 1.0);
        // Achieved: 3e-4 Hz and 1.2e-5 of the height.
        assert!((pa.frequency_hz - pb.frequency_hz).abs() < 3e-3 && (pa.amplitude - pb.amplitude).abs() < 1.2e-4 * pa.amplitude, "{pa:?} {pb:?}");
    }
}
