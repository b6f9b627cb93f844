//! The default wheelset (paper, Table 2, plus the choices in docs/wheelset.md)
//! and its third vertical bending mode near the paper's 581.6 Hz (section 5).
//! The default was calibrated to 581.6 Hz (HUB_OUTER_DIAMETER_M), so a check that
//! it gives 581.6 Hz documents that calibration and guards against regressions;
//! it validates nothing. The calibration itself is tested against other targets
//! in rotor::calibration's unit tests and below.
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon_app::files::{calibrate, calibrate_wheelset};
use wheel_polygon_core::rotor::calibration::mode_frequency;
use wheel_polygon_core::rotor::modal::{ModalSolver, Plane, Solver};
use wheel_polygon_core::rotor::wheelset::{WheelsetParameters, HUB_OUTER_DIAMETER_M};
use wheel_polygon_core::rotor::{assemble, V};

#[test]
fn default_documents_its_calibration_to_581_6_hz_found_by_shape() {
    let model = WheelsetParameters::default().model();
    let asm = assemble(&model).unwrap();
    let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 16, Solver::Full).unwrap();
    // By shape: the third vertical mode whose deflection bends the axle (not a
    // disk-rocking mode), with two nodal points between the journals.
    let bending: Vec<_> =
        modes.iter().filter(|m| m.plane == Plane::Vertical && m.label.contains("bending")).collect();
    let third = bending[2];
    assert_eq!(third.label, "vertical bending 3");
    assert_eq!(wheel_polygon_core::rotor::modal::nodal_points(&third.deflection(V)), 2);
    assert_eq!(third.nodal_points, 2);
    // Circular by construction (a regression pin, not a validation): the default's
    // hub diameter was calibrated to put this mode at 581.6 Hz, rounded to 0.1 mm;
    // it sits at 581.613 Hz (0.013 Hz off; the 0.1 Hz bound is the rounding's reach).
    assert!((third.frequency_hz - 581.6).abs() < 0.1, "{}", third.frequency_hz);
    // Symmetric about the middle of the axle: both wheels move alike.
    let d = third.deflection(V);
    let n = d.len();
    for i in 0..n / 2 {
        assert!((d[i] - d[n - 1 - i]).abs() < 1e-6, "not symmetric at node {i}");
    }
}

#[test]
fn paper_equal_diameter_axle_gives_469_hz() {
    // Without the hub (the paper's equal-diameter axle) and a 350 kg wheel with
    // Id 23, Ip 45 kg·m², the mode sits near 469 Hz (domain.md: "468, 469").
    let p = WheelsetParameters { hub_outer_diameter_m: 0.19, ..Default::default() };
    let f = mode_frequency(&p.model(), "vertical bending 3").unwrap();
    assert!((f - 469.0).abs() < 1.5, "{f}");
}

#[test]
fn hub_mass_is_moved_not_counted_twice() {
    // Axle 392.43 kg (case G: 200.63 kg/m × 1.956 m) plus two 350 kg wheels: the
    // hub ring in the seat sections is taken out of the wheel disks. (Published
    // wheelsets weigh 1.65–2.4 t with axle boxes, discs and gears, which this
    // model leaves out; domain.md.)
    let m = WheelsetParameters::default().model();
    let total: f64 = m.shaft.iter().map(|e| e.mass_kg(&m.material)).sum::<f64>()
        + m.disks.iter().map(|d| d.mass_kg).sum::<f64>();
    assert!((total - (392.4322 + 700.0)).abs() < 0.01, "{total}");
}

#[test]
fn default_hub_diameter_is_what_calibration_finds_for_581_6_hz() {
    // How HUB_OUTER_DIAMETER_M was made (circular by design: it documents the
    // constant's origin). Achieved 3.0e-5 m from the constant, rounded to 0.1 mm.
    let (_, cal) = calibrate_wheelset(&WheelsetParameters::default(), "hub_outer_diameter_m", "vertical bending 3", 581.6, 0.25, 0.32).unwrap();
    assert!((cal.value - HUB_OUTER_DIAMETER_M).abs() < 5e-5, "{}", cal.value);
}

/// The lowest vertical mode with two nodal points, by shape (not by label).
fn third_vertical_bending_hz(model: &wheel_polygon_core::rotor::RotorModel) -> f64 {
    let asm = assemble(model).unwrap();
    let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 16, Solver::Full).unwrap();
    modes
        .iter()
        .find(|m| m.plane == Plane::Vertical && wheel_polygon_core::rotor::modal::nodal_points(&m.deflection(V)) == 2)
        .unwrap()
        .frequency_hz
}

#[test]
fn calibration_to_a_measured_577_hz_on_the_parameters_and_on_the_model_file() {
    // 577 Hz, the paper's Table 1 mean. The tuned model is solved again and the
    // mode found by its shape; the bisection stops within 1e-7 of the target
    // (achieved 2.1e-5 Hz on the hub, 4.5e-5 Hz on the disk masses; bound 5.8e-5 Hz).
    let p = WheelsetParameters::default();
    let (tuned, cal) = calibrate_wheelset(&p, "hub_outer_diameter_m", "vertical bending 3", 577.0, 0.25, 0.32).unwrap();
    let f = third_vertical_bending_hz(&tuned.model());
    assert!((f - 577.0).abs() <= 1e-7 * 577.0, "{f}");
    assert!(tuned.hub_outer_diameter_m < HUB_OUTER_DIAMETER_M && tuned.hub_outer_diameter_m == cal.value);
    // On the model file: the wheel disk masses, both at once (a heavier wheel lowers the mode).
    let ptrs = vec!["/disks/0/mass_kg".to_string(), "/disks/1/mass_kg".to_string()];
    let base = p.model();
    let cal = calibrate(&base, &ptrs, "vertical bending 3", 577.0, 250.0, 320.0).unwrap();
    let f = third_vertical_bending_hz(&cal.model);
    assert!((f - 577.0).abs() <= 1e-7 * 577.0, "{f}");
    assert!(cal.value > base.disks[0].mass_kg && (250.0..320.0).contains(&cal.value), "{}", cal.value);
    assert_eq!((cal.model.disks[0].mass_kg, cal.model.disks[1].mass_kg), (cal.value, cal.value));
    // Out of reach: a clear message naming the parameter, not a wrong answer.
    let e = calibrate_wheelset(&p, "hub_outer_diameter_m", "vertical bending 3", 900.0, 0.25, 0.32).unwrap_err();
    assert!(e.to_string().contains("cannot reach 900 Hz with hub_outer_diameter_m"), "{e}");
    let e = calibrate_wheelset(&p, "colour", "vertical bending 3", 577.0, 0.0, 1.0).unwrap_err();
    assert!(e.to_string().contains("not a tunable"), "{e}");
}

/// The constant-frequency mode ("vertical bending 3") of the wheelset on its track at a
/// train speed on 920 mm wheels, Hz.
fn on_track_f1(model: &wheel_polygon_core::rotor::RotorModel, speed_kmh: f64) -> f64 {
    let r = wheel_polygon_app::wheelset::modes_on_track(model, speed_kmh, 920.0, 12, false, true).unwrap();
    assert!(r.on_track);
    r.modes.iter().find(|m| m.constant_frequency).expect("the constant-frequency mode").mode.damped_frequency_hz
}

#[test]
fn on_the_track_the_order_23_crossing_is_where_the_feedback_grows_order_23() {
    // Issue 14, item 5. The Campbell diagram over train speeds is of the wheelset on its
    // track (contact springs and the creep damper G a b C11 / v of each speed). Its
    // crossing of order 23 against a second method: v_23 solved from 23 v / (π D) =
    // f1_on_track(v) by bisection with a modal solve at each trial speed (not the
    // diagram's interpolation). And against a third: the frequency engine's growth of
    // order 23 over 50,000 km (the feedback wear, which uses the same linearised track),
    // whose band of growth is under 2 km/h wide; the free rotor's crossing (the
    // gyroscopic split, no creep damping) falls outside it.
    use wheel_polygon_app::wheelset::{sweep, train_campbell, CONSTANT_FREQUENCY_MODE};
    let model = WheelsetParameters::default().model();
    let f1 = on_track_f1(&model, 300.0);
    eprintln!("on the track at 300 km/h: vertical bending 3 at {f1:.4} Hz");
    assert!((f1 - 581.2389).abs() < 1e-3, "the eigenvalue of wheel_rail's test, {f1} Hz");
    let speeds = sweep("s", 200.0, 380.0, 37, 1000).unwrap();
    let c = train_campbell(&model, 920.0, &speeds, 10, (23, 23), CONSTANT_FREQUENCY_MODE).unwrap();
    assert!(c.on_track && c.contact_damping_n_s_per_m.len() == 37);
    let crossing = c.crossings.iter().find(|x| x.order == 23).expect("order 23 crosses").speed_kmh;
    let excite = |v: f64| 23.0 * (v / 3.6) / (std::f64::consts::PI * 0.92);
    let (mut lo, mut hi) = (255.0, 270.0);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if excite(mid) < on_track_f1(&model, mid) { lo = mid } else { hi = mid }
    }
    let v23 = 0.5 * (lo + hi);
    // The free rotor's crossing, as `campbell --speeds-rpm` gives it: the forward branch.
    let free_f1 = |v: f64| {
        let w = 2.0 * v / 3.6 / 0.92;
        wheel_polygon_app::wheelset::Wheelset::new(model.clone()).unwrap().modes(w, 12, false, true).unwrap()
            .modes.iter().find(|m| m.constant_frequency).unwrap().mode.damped_frequency_hz
    };
    let (mut flo, mut fhi) = (255.0, 270.0);
    for _ in 0..30 {
        let mid = 0.5 * (flo + fhi);
        if excite(mid) < free_f1(mid) { flo = mid } else { fhi = mid }
    }
    let v23_free = 0.5 * (flo + fhi);
    eprintln!("order 23: diagram {crossing:.4} km/h, bisection {v23:.4} km/h, free rotor {v23_free:.4} km/h");
    // The feedback's growth of order 23 over 50,000 km, every 0.1 km/h around it.
    use wheel_polygon_app::wear::{sweep as wear_sweep, SweepInput, WearInput};
    let around: Vec<f64> = (0..=60).map(|i| (v23 - 3.0) + 0.1 * i as f64).collect();
    let s = wear_sweep(&model, &SweepInput { speeds_kmh: around.clone(), wear: WearInput::feedback().with(|r| r.engine = wheel_polygon_core::wear::Engine::Frequency) }).unwrap();
    let g23: Vec<f64> = s.growth_db_per_10000km.iter().map(|g| g[22]).collect();
    let gmax = g23.iter().cloned().fold(f64::MIN, f64::max);
    // The band of growth: the speeds at which order 23 grows at least half as fast as
    // at its fastest (issue 14: the loop now stops at the linear model's limit, so the
    // growth rate, not an amplitude held at a bound, says where; achieved 43.5 dB per
    // 10,000 km at its fastest, the band 262.89–263.09 km/h).
    let band: Vec<f64> = around.iter().zip(&g23).filter(|(_, &g)| g >= 0.5 * gmax).map(|(v, _)| *v).collect();
    let (b0, b1) = (band[0], band[band.len() - 1]);
    eprintln!("feedback order 23: {gmax:.2} dB per 10,000 km at its fastest, half of it at {b0:.2}–{b1:.2} km/h");
    assert!(gmax > 20.0 && b1 - b0 < 2.0, "{g23:?}");
    // The diagram's crossing against the bisection: achieved 1e-5 km/h (the mode's
    // frequency is nearly linear in v over the 5 km/h between the diagram's speeds).
    assert!((crossing - v23).abs() < 1e-3, "{crossing} against {v23} km/h");
    // Inside the band of growth (within the sweep's 0.1 km/h spacing) ...
    assert!(crossing > b0 - 0.1 && crossing < b1 + 0.1, "on the track {crossing} km/h, growth at {b0}–{b1} km/h");
    // ... where the free rotor's is 1.07 km/h above it, outside.
    assert!(v23_free > b1 + 0.5, "free rotor {v23_free} km/h, growth at {b0}–{b1} km/h");
}

#[test]
fn mode_names_are_unique_and_follow_frequency_with_a_heavier_wheel() {
    // Issue 14: with 400 kg wheels the old names (nodal points plus one) gave two
    // "vertical bending 3" rows, at 570.1 Hz and at 1997.7 Hz (a mode whose deflection
    // has two nodal points by the 10 % threshold, above bending 4's three). Names are
    // now ranks within plane and family: unique, rising with frequency, and the third
    // vertical bending mode is the one the default names so (581.6 Hz with 350 kg).
    // Independent check of "third": counting the modes by shape, as the test above
    // does, the third vertical mode that bends the axle with two nodal points.
    for (mass, f1) in [(350.0, 581.6), (400.0, 570.1)] {
        let p = WheelsetParameters { wheel_mass_kg: mass, ..WheelsetParameters::default() };
        let asm = assemble(&p.model()).unwrap();
        // As many modes as calibration searches (calibration::MODES_SEARCHED).
        let modes = ModalSolver::new(&asm).unwrap().modes(0.0, wheel_polygon_core::rotor::calibration::MODES_SEARCHED, Solver::Full).unwrap();
        let mut keys: Vec<_> = modes.iter().map(|m| m.key).collect();
        keys.sort_by_key(|k| (k.plane as u8, k.family as u8, k.order));
        keys.dedup();
        assert_eq!(keys.len(), modes.len(), "{mass} kg: a name repeats: {:?}", modes.iter().map(|m| &m.label).collect::<Vec<_>>());
        let named: Vec<_> = modes.iter().filter(|m| m.label == "vertical bending 3").collect();
        assert_eq!(named.len(), 1, "{mass} kg");
        // 581.613 and 570.074 Hz: the default's calibration (0.1 Hz rounding) and, for
        // 400 kg, docs/wheelset.md's sensitivity (+50 kg: about −11.5 Hz).
        assert!((named[0].frequency_hz - f1).abs() < 0.1, "{mass} kg: {}", named[0].frequency_hz);
        assert_eq!(named[0].nodal_points, 2, "{mass} kg");
        let by_shape: Vec<_> = modes.iter().filter(|m| m.plane == Plane::Vertical && m.label.contains("bending")).collect();
        assert_eq!(by_shape[2].frequency_hz, named[0].frequency_hz);
        // The calibration's look-up finds the same mode.
        assert_eq!(mode_frequency(&p.model(), "vertical bending 3").unwrap(), named[0].frequency_hz);
    }
}

#[test]
fn the_unbalance_is_the_whole_wheel_mass_times_e_omega_squared() {
    // The wheel that is out of balance weighs 350 kg (hub, web and rim); the rigid disk
    // is 286.8 kg because the hub ring's 63.2 kg is an axle section (docs/wheelset.md).
    // Issue 14: the unbalance took the disk's 286.8 kg, 18 % low. Second method: the
    // steady unbalance response solved directly here, (K − Ω²M + iΩ(C + ΩG)) x = f on
    // every DOF, with the track springs in K, the creep law's damper G a b C11 / v on
    // each wheel's longitudinal DOF and f = 350 kg × e × Ω² written out (longitudinal
    // real, vertical −i: the force turning with the wheel), against the wheel–track
    // model's `longitudinal_response` at the spin speed in full coordinates.
    use nalgebra::{Complex, DMatrix, DVector};
    use wheel_polygon_core::wheel_rail::contact::CreepLaw;
    use wheel_polygon_core::wheel_rail::{Coordinates, RunSettings, SimulationInput, WheelTrack};
    let p = WheelsetParameters::default();
    let model = p.model();
    let (hub, _, _) = p.hub_share();
    for d in &model.disks {
        assert!((d.mass_kg - (350.0 - hub)).abs() < 1e-9 && (d.mass_kg - 286.8).abs() < 0.05, "{}", d.mass_kg);
        assert_eq!(d.unbalance_mass_kg(), 350.0);
    }
    let (v, diameter, e) = (300.0 / 3.6, 0.92, 1e-4);
    let creep = CreepLaw::paper();
    let input = SimulationInput { speed_m_s: v, diameter_m: diameter, run: RunSettings { duration_s: 0.01, eccentricity_m: e, creep, coordinates: Coordinates::Full, ..RunSettings::default() } };
    let track = WheelTrack::new(&model, &input).unwrap();
    let omega = v / (0.5 * diameter);
    let (_, u) = track.longitudinal_response(omega).unwrap();

    let asm = assemble(&model).unwrap();
    let n = asm.dof();
    let mut d = &asm.damping + &asm.gyroscopic * omega;
    let wheels = p.wheel_nodes();
    for &w in &wheels {
        d[(w * 4, w * 4)] += creep.stiffness_n() / v;
    }
    let z = DMatrix::from_fn(n, n, |i, j| Complex::new(asm.stiffness[(i, j)] - omega * omega * asm.mass[(i, j)], omega * d[(i, j)]));
    let fe = 350.0 * e * omega * omega;
    let mut f = DVector::from_element(n, Complex::new(0.0, 0.0));
    for &w in &wheels {
        f[w * 4] = Complex::new(fe, 0.0);
        f[w * 4 + 1] = Complex::new(0.0, -fe);
    }
    let x = z.lu().solve(&f).unwrap();
    let mut worst: f64 = 0.0;
    for (k, &w) in wheels.iter().enumerate() {
        worst = worst.max((u[k] - x[w * 4]).norm() / x[w * 4].norm());
    }
    eprintln!("unbalance response against the direct solve with 350 kg: {worst:.1e} ({:.4e} m)", x[wheels[0] * 4].norm());
    // Achieved exactly 0 (printed once: the same equations, so what this checks is the
    // force, 350 kg × e Ω²); 1e-12 leaves room for round-off. The disk's 286.8 kg
    // would be 18 % off.
    assert!(worst < 1e-12, "{worst:e}");
}

/// Issue 25: 581.6 Hz is the paper's beam-model value (its Figure 8), not a measurement;
/// the paper measured 575.6–580.1 Hz (its Table 1) and 579.56 Hz in its transient run.
#[test]
fn the_constant_frequency_basis_names_581_6_hz_as_the_papers_model_value() {
    let text = wheel_polygon_app::wheelset::constant_frequency_basis(&wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model());
    assert!(text.contains("beam-model constant frequency (581.6 Hz"), "{text}");
    assert!(text.contains("575.6–580.1 Hz") && text.contains("579.56 Hz"), "{text}");
    assert!(!text.contains("measured constant frequency (581.6"), "{text}");
}
