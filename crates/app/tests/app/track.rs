//! The track of the paper's section 5 and the wheelsets coupled to it (issue 15),
//! against closed forms and a second method.

use std::f64::consts::PI;

use wheel_polygon_core::rotor::modal::{ModalSolver, Solver};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::rotor::{assemble, ALPHA};
use wheel_polygon_core::track::coupled::{Case, Coupled, Rotation};
use wheel_polygon_core::track::{Rail, RailFamily, RailEnds, TrackModel, VERT};
use wheel_polygon_app::files::JsonFile;

/// Lower root of the Timoshenko (shear and rotary inertia) frequency equation of a
/// simply supported beam, mode n (Timoshenko 1921; e.g. Han, Benaroya & Wei, JSV 225,
/// 1999, eq. for the simply supported case):
/// (ρ² I / κG) ω⁴ − (ρA + ρI k² (1 + E/κG)) ω² + E I k⁴ = 0, k = nπ/L.
fn timoshenko_ss_hz(e: f64, g: f64, kappa: f64, rho: f64, a: f64, i: f64, l: f64, n: u32) -> f64 {
    let k = n as f64 * PI / l;
    let qa = rho * rho * i / (kappa * g);
    let qb = rho * a + rho * i * k * k * (1.0 + e / (kappa * g));
    let qc = e * i * k.powi(4);
    let w2 = (qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    w2.sqrt() / (2.0 * PI)
}

fn bare_rail(element_m: f64) -> TrackModel {
    let mut t = TrackModel::default();
    t.fastener.vertical_stiffness_n_m = 0.0;
    t.fastener.lateral_stiffness_n_m = 0.0;
    t.rail_ends = RailEnds::Pinned;
    t.element_length_m = element_m;
    t
}

fn family_hz(t: &TrackModel, fam: RailFamily) -> Vec<f64> {
    let m = Rail::new(t).unwrap().modes().unwrap();
    (0..m.omega_sq.len()).filter(|&j| m.family[j] == fam).map(|j| m.frequency_hz(j)).collect()
}

/// Worst relative error of the first six vertical, lateral and twist modes of the
/// bare, pinned rail meshed at `element_m`, against the closed forms.
fn simply_supported_errors(element_m: f64) -> [f64; 3] {
    let t = bare_rail(element_m);
    let r = t.rail;
    let (e, g, rho, l) = (r.youngs_modulus_pa, r.shear_modulus_pa(), r.density_kg_m3(), t.length_m);
    let vertical = family_hz(&t, RailFamily::VerticalBending);
    let lateral = family_hz(&t, RailFamily::LateralBending);
    let twist = family_hz(&t, RailFamily::Torsion);
    let mut worst = [0.0f64; 3];
    for n in 1..=6u32 {
        let fv = timoshenko_ss_hz(e, g, r.shear_coefficient_vertical, rho, r.area_m2, r.second_moment_vertical_m4, l, n);
        let fl = timoshenko_ss_hz(e, g, r.shear_coefficient_lateral, rho, r.area_m2, r.second_moment_lateral_m4, l, n);
        let ft = n as f64 / (2.0 * l) * (g * r.torsion_constant_m4 / (rho * (r.second_moment_vertical_m4 + r.second_moment_lateral_m4))).sqrt();
        for (k, (fe, fc)) in [(vertical[n as usize - 1], fv), (lateral[n as usize - 1], fl), (twist[n as usize - 1], ft)].into_iter().enumerate() {
            worst[k] = worst[k].max((fe - fc).abs() / fc);
        }
    }
    worst
}

#[test]
fn a_simply_supported_rail_has_the_timoshenko_closed_form_frequencies() {
    // The rail alone, ends pinned, no fasteners: vertical and lateral bending and St
    // Venant twist against their closed forms, the first six modes of each, at the
    // default 0.1 m elements and at 0.05 m. Achieved: vertical 5.0e-4 → 1.3e-4, lateral
    // 1.1e-4 → 2.8e-5 (second order: the element's rotary inertia on the static shape
    // functions), twist 1.6e-4 → 2.7e-5 (the mean mass matrix).
    let coarse = simply_supported_errors(0.1);
    let fine = simply_supported_errors(0.05);
    eprintln!("simply supported rail, worst relative error at 0.1 m {coarse:?}, at 0.05 m {fine:?}");
    for k in 0..3 {
        assert!(coarse[k] < 6e-4, "{coarse:?}");
        assert!(fine[k] < coarse[k] / 3.5, "{k}: {coarse:?} → {fine:?}");
    }
}

/// The rail's mode whose motion at the sleepers is the smallest share of its largest:
/// the pinned–pinned mode (a half wave in every span).
fn pinned_pinned_hz(t: &TrackModel, vertical: bool) -> f64 {
    let rail = Rail::new(t).unwrap();
    let m = rail.modes().unwrap();
    let sleepers: Vec<usize> = t.sleepers().iter().map(|&x| rail.node_at(x).unwrap()).collect();
    let dof = if vertical { VERT } else { wheel_polygon_core::track::LAT };
    let fam = if vertical { RailFamily::VerticalBending } else { RailFamily::LateralBending };
    let nodes = rail.nodes_m.len();
    let mut best = (f64::MAX, 0.0);
    for j in (0..m.omega_sq.len()).filter(|&j| m.family[j] == fam && m.frequency_hz(j) < 3000.0) {
        let w: Vec<f64> = (0..nodes).map(|i| m.vectors[(i * 5 + dof, j)]).collect();
        let top = w.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let at = sleepers.iter().fold(0.0f64, |a, &i| a.max(w[i].abs()));
        if at / top < best.0 {
            best = (at / top, m.frequency_hz(j));
        }
    }
    best.1
}

#[test]
fn the_pinned_pinned_frequency_of_the_rail_on_stiff_supports_is_one_span_simply_supported() {
    // The rail held every 625 mm by very stiff, narrow supports: its pinned–pinned mode
    // is the simply supported span's first mode (Timoshenko closed form above, L the
    // spacing). Achieved: vertical 1,037.3 Hz against 1,056.3 Hz (−1.8 %), lateral
    // 505.5 Hz against 510.4 Hz (−1.0 %): the mode of a finite rail with free ends nearest
    // the infinite rail's band edge, on supports 10 mm wide. (Published
    // measured values for a 60 kg rail at 0.6–0.65 m were not retrievable here;
    // docs/track.md.)
    let mut t = TrackModel::default();
    t.fastener.width_m = 0.01;
    t.fastener.vertical_stiffness_n_m = 1e11;
    t.fastener.lateral_stiffness_n_m = 1e11;
    t.element_length_m = 0.025;
    let r = t.rail;
    let (e, g, rho, s) = (r.youngs_modulus_pa, r.shear_modulus_pa(), r.density_kg_m3(), t.sleeper_spacing_m);
    let fv = timoshenko_ss_hz(e, g, r.shear_coefficient_vertical, rho, r.area_m2, r.second_moment_vertical_m4, s, 1);
    let fl = timoshenko_ss_hz(e, g, r.shear_coefficient_lateral, rho, r.area_m2, r.second_moment_lateral_m4, s, 1);
    let (pv, pl) = (pinned_pinned_hz(&t, true), pinned_pinned_hz(&t, false));
    eprintln!("pinned-pinned: vertical {pv:.1} Hz (closed form {fv:.1}), lateral {pl:.1} Hz (closed form {fl:.1})");
    assert!((pv - fv).abs() / fv < 0.025, "vertical {pv} against {fv}");
    assert!((pl - fl).abs() / fl < 0.015, "lateral {pl} against {fl}");
}

fn own_modes(model: &wheel_polygon_core::rotor::RotorModel, spin: f64, count: usize) -> Vec<f64> {
    let asm = assemble(model).unwrap();
    ModalSolver::new(&asm).unwrap().modes(spin, count, Solver::Full).unwrap().iter().map(|m| m.frequency_hz).collect()
}

#[test]
fn on_a_rigid_track_the_coupled_analysis_gives_the_wheelsets_own_modes() {
    // Issue 15: within 1e-6. The wheelset's own solve (rotor assembly, ModalSolver,
    // Solver::Full) against the coupled one (its own assembly, contact springs to the
    // held rails, symmetric solve; the gyroscopic state-space solve at 180 rad/s).
    // Achieved: 9e-13 at standstill, 3.2e-7 at 180 rad/s (the coupled solve's basis of
    // its standstill modes up to COUPLED_BASIS_FACTOR times the highest wanted).
    let model = WheelsetParameters::default().model();
    for (spin, sets) in [(0.0, 1u32), (0.0, 2), (180.0, 1)] {
        let track = TrackModel { wheelsets: sets, ..TrackModel::default() };
        let c = Coupled::new(&model, &track, Case::RigidTrack, 0.46).unwrap();
        let coupled: Vec<f64> = c.modes(&Rotation { spin_rad_s: spin, contact_damping_n_s_per_m: 0.0 }, 581.6, 8 * sets as usize).unwrap().iter().map(|m| m.frequency_hz).collect();
        let own = own_modes(&model, spin, 24);
        let mut worst = 0.0f64;
        for f in &coupled {
            let nearest = own.iter().map(|o| (o - f).abs() / o).fold(f64::MAX, f64::min);
            worst = worst.max(nearest);
        }
        // Each own mode appears once per wheelset.
        for o in own.iter().filter(|o| coupled.iter().any(|f| (f - **o).abs() < 1e-6 * **o)) {
            assert_eq!(coupled.iter().filter(|f| (**f - o).abs() < 1e-6 * o).count(), sets as usize, "{o} Hz at {spin} rad/s");
        }
        eprintln!("rigid track, {sets} wheelset(s), {spin} rad/s: worst {worst:.1e}");
        assert!(worst < 1e-6, "{worst}");
    }
}

#[test]
fn the_lateral_contact_acts_on_the_wheels_tilt_through_the_radius() {
    // A lateral contact spring k on a rigid track holds the contact point, which moves
    // −R α as the wheel tilts: the same as a rotational spring R² k on α at each wheel
    // added to the rotor's own matrices (a second assembly). Achieved 1e-13.
    let model = WheelsetParameters::default().model();
    let (k, r) = (5e8, 0.46);
    let track = TrackModel { wheelsets: 1, contact_lateral_stiffness_n_m: k, ..TrackModel::default() };
    let c = Coupled::new(&model, &track, Case::RigidTrack, r).unwrap();
    let coupled: Vec<f64> = c.modes(&Rotation { spin_rad_s: 0.0, contact_damping_n_s_per_m: 0.0 }, 400.0, 10).unwrap().iter().map(|m| m.frequency_hz).collect();
    let mut asm = assemble(&model).unwrap();
    for node in [2usize, 12] {
        asm.stiffness[(node * 4 + ALPHA, node * 4 + ALPHA)] += r * r * k;
    }
    let own: Vec<f64> = ModalSolver::new(&asm).unwrap().modes(0.0, 24, Solver::Full).unwrap().iter().map(|m| m.frequency_hz).collect();
    let worst = coupled.iter().map(|f| own.iter().map(|o| (o - f).abs() / o).fold(f64::MAX, f64::min)).fold(0.0, f64::max);
    eprintln!("lateral contact: worst {worst:.1e}");
    assert!(worst < 1e-9, "{worst}");
    // And it moves the vertical bending modes (the tilt is restrained): no mode is left
    // at the free wheelset's 581.613 Hz.
    assert!(coupled.iter().all(|f| (f - 581.613).abs() > 1.0 || (f - 581.264).abs() < 0.01), "{coupled:?}");
}

fn near_580(track: &TrackModel, case: Case) -> Vec<f64> {
    let model = WheelsetParameters::default().model();
    let c = Coupled::new(&model, track, case, 0.46).unwrap();
    c.modes(&Rotation { spin_rad_s: 0.0, contact_damping_n_s_per_m: 0.0 }, 580.0, 8).unwrap().iter().map(|m| m.frequency_hz).collect()
}

#[test]
fn the_coupled_modes_converge_in_rail_modes_and_rail_mesh() {
    // The flexible case's eight modes nearest 580 Hz: the default (0.1 m elements, rail
    // modes below 3 kHz) against 0.05 m and against rail modes below 8 kHz. Achieved:
    // mesh 4.3e-4 (the rail's lateral bending–torsion 10, 593.73 → 593.91 Hz; the
    // wheelsets' modes 2e-7), cutoff 1.1e-5.
    let base = near_580(&TrackModel::default(), Case::Flexible);
    let fine = near_580(&TrackModel { element_length_m: 0.05, ..TrackModel::default() }, Case::Flexible);
    let more = near_580(&TrackModel { rail_mode_cutoff_hz: 8000.0, ..TrackModel::default() }, Case::Flexible);
    let d = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).abs() / y).fold(0.0, f64::max);
    eprintln!("mesh {:.1e}, cutoff {:.1e}", d(&base, &fine), d(&base, &more));
    assert!(d(&base, &fine) < 6e-4, "{base:?} {fine:?}");
    assert!(d(&base, &more) < 2e-5, "{base:?} {more:?}");
}

#[test]
fn the_paper_s_table_3_findings_hold() {
    // Paper, section 5: with both flexible, several coupled modes between 565 and 592
    // Hz; with the wheelset rigid, track modes in its 519.4–648.97 Hz band. Achieved: 4
    // modes (the wheelsets' bending 3 pairs) and eight rail modes 541.3–634.6 Hz.
    let model = WheelsetParameters::default().model();
    let r = wheel_polygon_app::track::table3(&model, &TrackModel::default()).unwrap();
    eprintln!("{:#?}", r.columns.iter().map(|c| (&c.case, &c.product_hz)).collect::<Vec<_>>());
    assert!(r.modes_565_to_592_hz[2] >= 3, "{:?}", r.modes_565_to_592_hz);
    assert!(r.columns[0].product_hz.iter().all(|f| (519.4..=648.97).contains(f)), "{:?}", r.columns[0].product_hz);
    // Rotation at 180 rad/s moves no mode of the flexible case by more than the
    // gyroscopic split of the wheelset's own bending 3 (±2.7 Hz): achieved 2.64 Hz.
    let split = r.columns[3].product_hz.iter().zip(&r.columns[2].product_hz).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(split < 3.0, "{split}");
}

#[test]
fn energy_fractions_split_the_kinetic_energy_between_wheelsets_and_rails() {
    let model = WheelsetParameters::default().model();
    let track = TrackModel::default();
    for case in [Case::Flexible, Case::RigidTrack, Case::RigidWheelset] {
        let c = Coupled::new(&model, &track, case, 0.46).unwrap();
        for m in c.modes(&Rotation { spin_rad_s: 0.0, contact_damping_n_s_per_m: 0.0 }, 580.0, 12).unwrap() {
            assert!((m.wheelset_energy_fraction + m.track_energy_fraction - 1.0).abs() < 1e-12);
            match case {
                Case::RigidTrack => assert!((m.wheelset_energy_fraction - 1.0).abs() < 1e-12),
                // The journals are held (the paper's bearing constraints), so a rigid
                // wheelset barely moves below its 5 kHz rigid-body modes.
                Case::RigidWheelset => assert!(m.wheelset_energy_fraction < 1e-3, "{}", m.wheelset_energy_fraction),
                Case::Flexible => {}
            }
            assert!(!m.label.is_empty());
        }
    }
    // Labels are unique in a solve.
    let c = Coupled::new(&model, &track, Case::Flexible, 0.46).unwrap();
    let modes = c.modes(&Rotation { spin_rad_s: 0.0, contact_damping_n_s_per_m: 0.0 }, 580.0, 30).unwrap();
    let mut labels: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
    labels.sort();
    let n = labels.len();
    labels.dedup();
    assert_eq!(labels.len(), n);
    // A repeated composition is ranked from 2 ("X", "X (2)", "X (3)" …) after the mode it repeats.
    let ranked: Vec<(usize, &str, u32)> = modes
        .iter()
        .enumerate()
        .filter_map(|(i, m)| m.label.rsplit_once(" (").and_then(|(b, r)| r.strip_suffix(')')?.parse().ok().map(|r| (i, b, r))))
        .collect();
    assert!(!ranked.is_empty(), "no repeated composition among {n} modes: the test needs one");
    for (i, base, r) in ranked {
        assert!(r >= 2, "{base} ranked {r}");
        let earlier = modes[..i].iter().filter(|m| m.label == base || m.label.starts_with(&format!("{base} ("))).count();
        assert_eq!(earlier as u32, r - 1, "{base} ({r})");
    }
}

#[test]
fn rolling_adds_the_creep_damping_and_damps_the_longitudinal_modes() {
    // With the creep damper (G a b C11 / v) on the wheels' longitudinal motion, the
    // longitudinal bending 3 pair is damped as on the wheelset alone (wheel_rail::on_track:
    // ζ ≈ 0.026 at 300 km/h); the vertical ones barely.
    let model = WheelsetParameters::default().model();
    let track = TrackModel { wheelsets: 1, ..TrackModel::default() };
    let input = wheel_polygon_app::track::CoupledModesInput { speed_kmh: Some(300.0), count: 6, ..Default::default() };
    let r = wheel_polygon_app::track::coupled_modes(&model, &track, &input).unwrap();
    let most = r.modes.iter().map(|m| m.damping_ratio).fold(0.0, f64::max);
    eprintln!("{:#?}", r.modes.iter().map(|m| (m.frequency_hz, m.damping_ratio, &m.label)).collect::<Vec<_>>());
    assert!(most > 0.01, "{most}");
}

#[test]
fn bad_track_fields_are_named() {
    let t = TrackModel { wheelsets: 3, ..TrackModel::default() };
    let e = t.validate().unwrap_err();
    assert_eq!(e.0[0].field, "wheelsets");
    let t = TrackModel { element_length_m: 0.001, ..TrackModel::default() };
    assert_eq!(t.validate().unwrap_err().0[0].field, "element_length_m");
    let e = TrackModel::from_json("{\"length_m\": 6}").unwrap_err();
    assert_eq!(e.0[0].field, "track");
    let model = WheelsetParameters::default().model();
    let input = wheel_polygon_app::track::CoupledModesInput { count: 0, ..Default::default() };
    let e = wheel_polygon_app::track::coupled_modes(&model, &TrackModel::default(), &input).unwrap_err();
    assert_eq!(e.0[0].field, "count");
    let input = wheel_polygon_app::track::CoupledModesInput { speed_kmh: Some(300.0), speed_rad_s: Some(100.0), ..Default::default() };
    assert!(wheel_polygon_app::track::coupled_modes(&model, &TrackModel::default(), &input).is_err());
}

/// One diameter range (issue 24): the coupled solve takes every wheel the calculator
/// takes, 300 to 1500 mm; it had its own 400–1400 mm range, so a 350 mm wheel passed the
/// application's check and was refused by the core's.
#[test]
fn the_coupled_solve_takes_the_calculators_diameter_range() {
    let model = WheelsetParameters::default().model();
    let track = TrackModel::default();
    for d in [300.0, 350.0, 1450.0, 1500.0] {
        assert!(wheel_polygon_app::track::coupled_system(&model, &track, Case::Flexible, d).is_ok(), "{d} mm");
    }
    for d in [299.0, 1501.0] {
        let e = wheel_polygon_app::track::coupled_system(&model, &track, Case::Flexible, d).err().expect("refused");
        assert_eq!(e.0[0].field, "diameter_mm");
        assert!(e.0[0].message.contains("between 300 and 1500 mm"), "{e}");
    }
    // The core's own check is the same range, named the same.
    let e = wheel_polygon_core::track::coupled::Coupled::new(&model, &track, Case::Flexible, 0.5 * 0.299).err().expect("refused");
    assert_eq!(e.0[0].field, "diameter_mm");
    assert!(e.0[0].message.contains("between 300 and 1500 mm"), "{e}");
    assert!(wheel_polygon_core::track::coupled::Coupled::new(&model, &track, Case::Flexible, 0.5 * 0.350).is_ok());
}

/// The mode the page shows first is chosen by the module (issue 24: no decision in the
/// page's JavaScript): the largest smaller share of wheelsets and track.
#[test]
fn the_report_names_the_most_coupled_mode() {
    let model = WheelsetParameters::default().model();
    let input = wheel_polygon_app::track::CoupledModesInput::default();
    let r = wheel_polygon_app::track::coupled_modes(&model, &TrackModel::default(), &input).unwrap();
    let share = |i: usize| r.modes[i].wheelset_energy_fraction.min(r.modes[i].track_energy_fraction);
    assert!(r.modes.len() > 1);
    for i in 0..r.modes.len() {
        assert!(share(r.most_coupled) >= share(i), "mode {i} is more coupled than {}", r.most_coupled);
    }
    assert!((0..r.most_coupled).all(|i| share(i) < share(r.most_coupled)), "the first of equals");
}

#[test]
fn the_receptance_peaks_at_the_pinned_pinned_mode_of_the_finite_rail() {
    // Issue 25: the paper's track with its pads damped (7.5e4 N·s/m, as the runs take
    // it): the mid-span receptance on 30 m of rail peaks within 2 % of the 6 m rail's
    // pinned–pinned mode (the mode with the least motion at the sleepers; 1,045.8 Hz),
    // and the peak converges with the mesh (0.1 m against 0.05 m elements, 15 m of
    // rail). Achieved: 1,061.5 Hz (+1.5 %), 1,056.0 Hz at 0.05 m (0.5 % apart). Over a
    // sleeper the same frequency is no peak: the rail there hardly moves in that mode.
    use wheel_polygon_core::track::receptance::{receptance_on, receptance_track, vertical_receptance};
    use wheel_polygon_core::track::WheelPosition;
    let t = TrackModel::for_runs();
    let pp = pinned_pinned_hz(&t, true);
    let f: Vec<f64> = (0..=1000).map(|i| 800.0 + 0.5 * i as f64).collect();
    let peak_of = |r: &[wheel_polygon_core::track::receptance::ReceptancePoint]| r.iter().fold((0.0, 0.0), |best, p| if p.receptance_m_per_n > best.1 { (p.frequency_hz, p.receptance_m_per_n) } else { best });
    let peak = peak_of(&vertical_receptance(&t, WheelPosition::MidSpan, &f).unwrap());
    let fine = peak_of(&receptance_on(&receptance_track(&TrackModel { element_length_m: 0.05, ..t.clone() }, WheelPosition::MidSpan, 15.0), &f).unwrap());
    eprintln!("receptance peak {:.1} Hz ({:.2e} m/N; {:.1} Hz at 0.05 m), the finite rail's pinned–pinned mode {pp:.1} Hz: {:+.2} %", peak.0, peak.1, fine.0, 100.0 * (peak.0 - pp) / pp);
    assert!((peak.0 - pp).abs() / pp < 0.02, "peak {} Hz against {pp} Hz", peak.0);
    assert!((peak.0 - fine.0).abs() / fine.0 < 0.01, "mesh: {} against {} Hz", peak.0, fine.0);
    let over = vertical_receptance(&t, WheelPosition::OverSleeper, &f).unwrap();
    let over_peak = peak_of(&over);
    assert!(over_peak.1 < peak.1, "over a sleeper {:.2e} against mid-span {:.2e}", over_peak.1, peak.1);
    eprintln!("over a sleeper: largest {:.2e} m/N at {:.1} Hz", over_peak.1, over_peak.0);
}
