//! The modal solver's own guarantees: the reduced basis against the full
//! state-space solve (the rotor issue's 0.01 % bound), matrix structure, and
//! mode tracking by shape in the Campbell diagram.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::DVector;
use wheel_polygon_core::rotor::modal::{campbell, mac, ModalSolver, Plane, Solver, Whirl};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::rotor::{assemble, RotorModel, Support};

#[test]
fn reduced_basis_matches_full_state_space_within_0_01_percent() {
    // The paper's undamped wheelset (structural damping 0): at standstill a damped
    // degenerate pair has no whirl to compare.
    let asm = assemble(&RotorModel { structural_damping_ratio: 0.0, ..WheelsetParameters::default().model() }).unwrap();
    let s = ModalSolver::new(&asm).unwrap();
    let mut worst: f64 = 0.0;
    for w in [0.0, 50.0, 181.16, 300.0, 400.0] {
        let full = s.modes(w, 12, Solver::Full).unwrap();
        let red = s.modes(w, 12, Solver::Reduced(usize::MAX)).unwrap();
        assert_eq!(full.len(), 12);
        for (a, b) in full.iter().zip(&red) {
            worst = worst.max((a.damped_frequency_hz - b.damped_frequency_hz).abs() / a.damped_frequency_hz);
            assert_eq!(a.whirl, b.whirl, "whirl at {w} rad/s, {} Hz", a.damped_frequency_hz);
        }
    }
    assert!(worst < 1e-4, "worst relative difference {worst:e}");
    // In practice far below the bound: achieved 1.7e-6.
    assert!(worst < 1e-5, "worst relative difference {worst:e}");
}

#[test]
fn track_dampers_give_first_order_modal_damping_and_reduced_matches_full() {
    // Dampers of 5e4 N·s/m beside the track springs. The damped problem goes
    // through the general (Schur) path, reduced and full. On the paper's undamped
    // wheelset (structural damping 0), so the dampers are the only damping.
    let mut m = RotorModel { structural_damping_ratio: 0.0, ..WheelsetParameters::default().model() };
    let undamped = assemble(&m).unwrap();
    for s in m.supports.iter_mut().filter(|s| s.stiffness_vertical_n_m == 20e6) {
        s.damping_vertical_n_s_m = 5e4;
    }
    let asm = assemble(&m).unwrap();
    let s = ModalSolver::new(&asm).unwrap();

    // At standstill, against an independent value: Rayleigh's first-order modal
    // damping ζ ≈ φᵀCφ / (2 ω φᵀMφ) from the undamped model's real modes (exact
    // as ζ → 0; here the modes are well separated within each plane and the
    // planes do not couple at standstill). Achieved 3.8e-4 relative (vertical
    // bending 4); the longitudinal modes, which the vertical dampers cannot
    // reach, have |ζ| ≤ 8.4e-14.
    let reference = ModalSolver::new(&undamped).unwrap().modes(0.0, 12, Solver::Full).unwrap();
    for method in [Solver::Full, Solver::Reduced(usize::MAX)] {
        let damped = s.modes(0.0, 12, method).unwrap();
        assert_eq!(damped.len(), 12);
        for (d, u) in damped.iter().zip(&reference) {
            assert_eq!(d.key, u.key, "{method:?}");
            let phi = DVector::from_iterator(u.shape.len(), u.shape.iter().map(|z| z.re));
            let omega = 2.0 * std::f64::consts::PI * u.frequency_hz;
            let first_order = (phi.transpose() * &asm.damping * &phi)[(0, 0)]
                / (2.0 * omega * (phi.transpose() * &asm.mass * &phi)[(0, 0)]);
            match u.plane {
                Plane::Vertical => assert!(
                    (d.damping_ratio - first_order).abs() < 3.8e-3 * first_order,
                    "{method:?} {}: ζ {} against first order {first_order}",
                    u.label,
                    d.damping_ratio
                ),
                _ => assert!(d.damping_ratio.abs() < 1e-12, "{method:?} {}: ζ {}", u.label, d.damping_ratio),
            }
        }
    }

    // At 300 km/h the planes couple; the reduced basis against the full state
    // space, both Schur solves of the same model: achieved 3.3e-7 relative in
    // frequency and 1.7e-6 in log dec (of 0.014–0.12).
    let full = s.modes(181.16, 8, Solver::Full).unwrap();
    let red = s.modes(181.16, 8, Solver::Reduced(usize::MAX)).unwrap();
    assert_eq!(full.len(), 8);
    for (a, b) in full.iter().zip(&red) {
        assert_eq!(a.key, b.key);
        assert!((a.damped_frequency_hz - b.damped_frequency_hz).abs() / a.damped_frequency_hz < 3.3e-6, "{a:?} {b:?}");
        assert!((a.log_dec - b.log_dec).abs() < 1.7e-5, "{}: {} vs {}", a.label, a.log_dec, b.log_dec);
    }
}

#[test]
fn assembled_matrices_have_their_structure() {
    let mut model = WheelsetParameters::default().model();
    model.supports.push(Support {
        node: 7,
        stiffness_longitudinal_n_m: 1e6,
        stiffness_vertical_n_m: 2e6,
        damping_longitudinal_n_s_m: 10.0,
        damping_vertical_n_s_m: 20.0,
        stiffness_longitudinal_vertical_n_m: 0.0,
        stiffness_vertical_longitudinal_n_m: 0.0,
    });
    let a = assemble(&model).unwrap();
    let n = a.dof();
    let scale = |m: &nalgebra::DMatrix<f64>| m.amax();
    assert!((&a.mass - a.mass.transpose()).amax() <= 1e-12 * scale(&a.mass));
    assert!((&a.stiffness - a.stiffness.transpose()).amax() <= 1e-12 * scale(&a.stiffness));
    assert!((&a.gyroscopic + a.gyroscopic.transpose()).amax() <= 1e-12 * scale(&a.gyroscopic));
    assert!(a.mass.clone().cholesky().is_some(), "M positive definite");
    let k_eig = a.stiffness.clone().symmetric_eigenvalues();
    assert!(k_eig.iter().all(|&x| x > -1e-6 * k_eig.amax()), "K positive semidefinite");
    assert_eq!(n, 4 * model.node_count());
}

#[test]
fn campbell_tracks_by_shape_not_by_order() {
    // Each track's shape must change little from one speed to the next (MAC), and
    // the tracked frequency must be one the full solve finds at that speed.
    let asm = assemble(&WheelsetParameters::default().model()).unwrap();
    let s = ModalSolver::new(&asm).unwrap();
    let speeds: Vec<f64> = (0..40).map(|i| i as f64 * 10.0).collect();
    let tracks = campbell(&s, &speeds, 10, Solver::Reduced(usize::MAX)).unwrap();
    for t in &tracks {
        assert_eq!(t.frequencies_hz.len(), speeds.len());
        assert!(t.mac[1..].iter().all(|&m| m > 0.5), "{}: MAC {:?}", t.label, t.mac);
    }
    let v3 = tracks.iter().find(|t| t.label == "vertical bending 3").unwrap();
    assert_eq!(*v3.whirl.last().unwrap(), Whirl::Forward);
    // And tracking agrees with the full solve at the last speed.
    let full = s.modes(390.0, 10, Solver::Full).unwrap();
    let last = *v3.frequencies_hz.last().unwrap();
    assert!(full.iter().any(|m| (m.damped_frequency_hz - last).abs() / last < 1e-5));
}

#[test]
fn mac_of_a_shape_with_itself_is_one_and_with_an_orthogonal_one_zero() {
    use nalgebra::Complex;
    let a = vec![Complex::new(1.0, 0.0), Complex::new(0.0, 1.0)];
    let b = vec![Complex::new(0.0, 2.0), Complex::new(-2.0, 0.0)];
    let c = vec![Complex::new(1.0, 0.0), Complex::new(0.0, -1.0)];
    assert!((mac(&a, &b) - 1.0).abs() < 1e-12); // same shape, other scale and phase
    assert!(mac(&a, &c).abs() < 1e-12);
}
