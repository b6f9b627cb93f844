//! The rotating wheelset on the track (paper, equation 5 with the contact of
//! equation 6), integrated in time with Newmark's average-acceleration rule.
//!
//! Each wheel node that carries a track support is a contact: the support's
//! vertical spring k_R is taken out of K and acts through the contact instead,
//! F_z = k_R (f_st − v + r(θ_c)) ≥ 0 with f_st the static precompression under the
//! wheel load, v the wheel's vertical displacement and r the wheel's radius
//! deviation at the contact angle (a seeded random roughness); loss of contact is
//! allowed and counted. The longitudinal creep force is Kalker's linear law,
//! F_x = −G a b C11 ξ saturated at μ F_z, with ξ the wheel's longitudinal
//! vibration velocity over the train speed plus a mean traction creepage. Each
//! wheel disk's mass eccentricity adds the unbalance m e Ω² rotating with it.

pub mod contact;
pub mod newmark;

mod input;
mod on_track;
mod plan;
mod resonance;
mod roughness;
mod run;

pub use input::*;
pub use on_track::*;
pub use plan::*;
pub use resonance::*;
pub use roughness::*;
pub use run::*;

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::wheel_rail::contact::CreepLaw;
use crate::error::{Error, Errors};
use crate::limits::{number_text, DIAMETER_MM, SPEED_KMH};
use crate::rotor::{assemble, RotorModel, U, V};
use crate::wheel_rail::newmark::{harmonic_response, Integrator, Newmark};
use crate::units::{kmh_to_m_s, mm_to_m};
#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::wheelset::WheelsetParameters;

    /// 300 km/h on 920 mm wheels, 70 kN per wheel, smooth, the paper's contact.
    fn input(duration_s: f64) -> SimulationInput {
        SimulationInput { speed_m_s: 300.0 / 3.6, diameter_m: 0.92, run: RunSettings { duration_s, ..RunSettings::default() } }
    }

    #[test]
    fn a_plan_is_the_run_it_plans() {
        let m = WheelsetParameters::default().model();
        for coordinates in [Coordinates::default(), Coordinates::Full, Coordinates::Modal { max_frequency_hz: 1000.0 }] {
            let run = input(0.01).with(|r| r.coordinates = coordinates);
            let p = plan(&m, coordinates).unwrap();
            let track = WheelTrack::new(&m, &run).unwrap();
            assert_eq!(p.coordinates, track.coordinates(), "{coordinates:?}");
            assert_eq!(p.wheels, track.wheel_nodes().len());
            assert_eq!(p.dof, assemble(&m).unwrap().dof());
            // The highest mode kept: the standstill modes on the track below the cutoff.
            let b = crate::rotor::modal::standstill_basis(&assemble(&m).unwrap()).unwrap();
            let cutoff = match coordinates {
                Coordinates::Modal { max_frequency_hz } => max_frequency_hz,
                Coordinates::Full => DEFAULT_MODAL_CUTOFF_HZ,
            };
            let top = b.omega_sq.iter().map(|w2| w2.max(0.0).sqrt() / (2.0 * PI)).filter(|&f| f <= cutoff).fold(0.0, f64::max);
            assert_eq!(p.top_mode_hz, top);
            assert!(top > 0.0 && top <= cutoff, "{top} Hz under a {cutoff} Hz cutoff");
        }
        // The work counts (docs/hardening.md): 6 r² + 50 w a step, 100 more per wheel on rough rails; 10 n³ to set up.
        let p = RunPlan { dof: 60, coordinates: 16, wheels: 2, top_mode_hz: 2940.0 };
        assert_eq!(step_operations(&p, false), 6.0 * 256.0 + 100.0);
        assert_eq!(step_operations(&p, true), 6.0 * 256.0 + 100.0 + 200.0);
        assert_eq!(setup_operations(&p), 2.16e6);
        assert_eq!(max_time_step_s(5000.0), 2e-5);
        // A model without a wheel on the track is refused by the plan as by the run.
        let mut bare = m.clone();
        bare.supports.clear();
        assert!(plan(&bare, Coordinates::default()).is_err());
    }

    /// The frequency of the largest |H| in `lo..hi` Hz (golden-section search on a
    /// unimodal stretch) and the half-power points either side, for `h(f)` = |H|.
    fn resonance(h: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64, f64) {
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let (mut a, mut b) = (lo, hi);
        for _ in 0..80 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if h(c) > h(d) { b = d } else { a = c }
        }
        let f0 = 0.5 * (a + b);
        let half = h(f0) / 2f64.sqrt();
        let cross = |mut inside: f64, mut outside: f64| {
            for _ in 0..80 {
                let m = 0.5 * (inside + outside);
                if h(m) > half { inside = m } else { outside = m }
            }
            0.5 * (inside + outside)
        };
        (f0, cross(f0, f0 - 20.0), cross(f0, f0 + 20.0))
    }

    #[test]
    fn the_modes_on_the_track_are_the_resonances_of_the_linearised_run() {
        // The wheelset on its track at 300 km/h on 920 mm wheels (the paper's creep law:
        // G a b C11 = 2.0145e7 N, so a damper of 2.4174e5 N·s/m on each wheel's u): the
        // eigenvalues of on_track's matrices against a second method, the resonances of
        // the run's own linearised frequency response (its modal coordinates, contact
        // springs and creep dampers, WheelTrack::dynamic_stiffness): the vertical wheel
        // response to a vertical force at the wheel peaks at the lightly damped mode, and
        // its half-power width is 2 ζ f. On the paper's undamped wheelset (structural
        // damping 0), so the two modes of the pair stay apart enough for the half-power
        // width; the default's damping is checked below.
        let m = RotorModel { structural_damping_ratio: 0.0, ..WheelsetParameters::default().model() };
        let run = input(0.01);
        let linear = on_track(&m, run.speed_m_s, run.diameter_m, &run.run.creep).unwrap();
        assert!((linear.contact_damping_n_s_per_m - 7.9e10 * 0.01 * 0.005 * 5.10 / (300.0 / 3.6)).abs() < 1e-6);
        assert!((linear.spin_rad_s - 2.0 * 300.0 / 3.6 / 0.92).abs() < 1e-12);
        let solver = crate::rotor::modal::ModalSolver::new(&linear.assembled).unwrap();
        let modes = solver.modes(linear.spin_rad_s, 12, crate::rotor::modal::Solver::Reduced(usize::MAX)).unwrap();
        let near: Vec<_> = modes.iter().filter(|x| (x.damped_frequency_hz - 581.5).abs() < 3.0).collect();
        for x in &near {
            eprintln!("on the track: {:.4} Hz, ζ {:.5}, {} ({:?}, vertical share {:.3})", x.damped_frequency_hz, x.damping_ratio, x.label, x.whirl, x.vertical_energy_fraction);
        }
        assert_eq!(near.len(), 2, "the third bending pair");
        let light = near.iter().min_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio)).unwrap();
        let heavy = near.iter().max_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio)).unwrap();
        let track = WheelTrack::new(&m, &run).unwrap();
        let c = &track.contacts[0];
        let vertical = |f: f64| {
            let w = 2.0 * PI * f;
            let x = track.dynamic_stiffness(w).lu().solve(&c.row_v.map(|x| Complex::new(x, 0.0))).unwrap();
            c.row_v.iter().zip(x.iter()).map(|(a, b)| b * *a).sum::<Complex<f64>>().norm()
        };
        let (f0, f_lo, f_hi) = resonance(&vertical, 579.0, 583.0);
        let zeta = (f_hi - f_lo) / (2.0 * f0);
        eprintln!("vertical FRF: peak {f0:.4} Hz, half-power {f_lo:.4}–{f_hi:.4} Hz, ζ {zeta:.5}; eigenvalue {:.4} Hz ζ {:.5}", light.damped_frequency_hz, light.damping_ratio);
        // Achieved 581.2385 against 581.2389 Hz (4e-4 Hz: the broad mode beside it tilts
        // the peak) and ζ 8.3e-4 both, to 6e-5 relative.
        eprintln!("ζ from the half-power width / eigenvalue − 1: {:.2e}", zeta / light.damping_ratio - 1.0);
        assert!((f0 - light.damped_frequency_hz).abs() < 0.004, "{f0} Hz against {}", light.damped_frequency_hz);
        assert!((zeta / light.damping_ratio - 1.0).abs() < 6e-4, "ζ {zeta} against {}", light.damping_ratio);
        // It is the vertical one, and named so (followed from standstill it is "vertical bending 3").
        assert!(light.vertical_energy_fraction > 0.9, "{light:?}");
        // The other one carries the creep damping: the wheels' longitudinal response to a
        // longitudinal force peaks there, broad.
        let longitudinal = |f: f64| {
            let w = 2.0 * PI * f;
            let x = track.dynamic_stiffness(w).lu().solve(&c.row_u.map(|x| Complex::new(x, 0.0))).unwrap();
            c.row_u.iter().zip(x.iter()).map(|(a, b)| b * *a).sum::<Complex<f64>>().norm()
        };
        let (g0, g_lo, g_hi) = resonance(&longitudinal, 570.0, 595.0);
        let zeta_u = (g_hi - g_lo) / (2.0 * g0);
        eprintln!("longitudinal FRF: peak {g0:.4} Hz, half-power {g_lo:.4}–{g_hi:.4} Hz, ζ {zeta_u:.5}; eigenvalue {:.4} Hz ζ {:.5}", heavy.damped_frequency_hz, heavy.damping_ratio);
        // Its half-power width gives ζ 0.0266 against the eigenvalue's 0.0258 (3 %: the
        // narrow mode inside the band bends the curve; it also pulls the broad peak's
        // maximum 3.4 Hz down, so only the width is compared).
        assert!((zeta_u / heavy.damping_ratio - 1.0).abs() < 0.06, "ζ {zeta_u} against {}", heavy.damping_ratio);
        assert!(heavy.vertical_energy_fraction < 0.1 && heavy.damping_ratio > 20.0 * light.damping_ratio, "{heavy:?}");
    }


    /// Issue 25: with the sourced structural damping the on-track mode near 580 Hz at
    /// 300 km/h is damped by at least 0.3 %: the structural 0.5 %
    /// (rotor::model::SOURCED_STRUCTURAL_DAMPING_RATIO) and the creep law's 0.08 %; the
    /// paper's model (the default still) has the creep law's alone.
    #[test]
    fn with_the_sourced_damping_the_580_hz_mode_on_the_track_is_damped_by_at_least_0_3_percent() {
        let zeta_580 = |m: &RotorModel| {
            let run = input(0.01);
            let linear = on_track(m, run.speed_m_s, run.diameter_m, &run.run.creep).unwrap();
            let solver = crate::rotor::modal::ModalSolver::new(&linear.assembled).unwrap();
            let modes = solver.modes(linear.spin_rad_s, 12, crate::rotor::modal::Solver::Reduced(usize::MAX)).unwrap();
            modes.iter().filter(|x| (x.damped_frequency_hz - 581.5).abs() < 3.0 && x.vertical_energy_fraction > 0.9).map(|x| x.damping_ratio).next().unwrap()
        };
        let d = RotorModel { structural_damping_ratio: crate::rotor::model::SOURCED_STRUCTURAL_DAMPING_RATIO, ..WheelsetParameters::default().model() };
        let with = zeta_580(&d);
        let creep_only = zeta_580(&RotorModel { structural_damping_ratio: 0.0, ..d.clone() });
        eprintln!("ζ of the 580 Hz mode at 300 km/h: {with:.5} (creep law alone {creep_only:.5})");
        assert!(with >= 0.003, "{with}");
        // The structural ratio adds to the creep law's, within the pair's mixing.
        assert!((with - creep_only - crate::rotor::model::SOURCED_STRUCTURAL_DAMPING_RATIO).abs() < 5e-4, "{with} − {creep_only}");
    }
    #[test]
    fn at_rest_on_a_smooth_track_nothing_moves() {
        // Static load balanced by the precompression: the wheels stay at 0.
        let m = WheelsetParameters::default().model();
        let r = simulate(&m, &input(0.01)).unwrap();
        assert!(r.vertical_m[0].iter().all(|x| x.abs() < 1e-12));
        assert!(r.normal_force_n[0].iter().all(|f| (f - 70e3).abs() < 1e-6));
        assert_eq!(r.contact_losses, vec![0, 0]);
    }

    #[test]
    fn wheel_roughness_has_its_level_in_every_order() {
        // dB re 1 µm, rms: L = 20 log10((A/√2) / 1 µm), so A = √2 · 10^(L/20) µm; read
        // back by the order analysis (an FFT, measured.rs), a second method. Levels
        // off 0 dB, where 10^(L/10) and 10^(L/20) would agree. Achieved: 1e-13 dB.
        for (level, seed) in [(-6.0, 3), (13.5, 11), (27.0, 5)] {
            let r = Roughness::seeded(level, 40, seed);
            let a_um = 2f64.sqrt() * 10f64.powf(level / 20.0);
            assert!(r.amplitudes_m.iter().all(|a| (a * 1e6 - a_um).abs() < 1e-12 * a_um), "{level} dB");
            let p = WheelProfile::from_roughness(&r, 720);
            let um: Vec<f64> = p.radius_deviation_m.iter().map(|x| x * 1e6).collect();
            let orders = crate::measured::OrderAnalyser::new(720).orders(&um, 60, 0.0, None);
            for o in &orders[..40] {
                assert!((o.level_db - level).abs() < 1e-9, "order {}: {} dB, not {level} dB", o.order, o.level_db);
            }
            // Orders above the roughness's highest are empty.
            assert!(orders[40..].iter().all(|o| o.amplitude_um < 1e-9 * a_um));
            // The phases are the seeded ones: r = Σ A cos(nθ + φ_n).
            for (o, phi) in orders.iter().zip(&r.phases_rad) {
                let d = (o.phase_rad - phi).rem_euclid(2.0 * PI);
                assert!(d.min(2.0 * PI - d) < 1e-9, "order {}", o.order);
            }
        }
    }

    #[test]
    fn rail_roughness_has_its_rms_along_the_track() {
        // The total rms of the rail's roughness is its level: 10^(L/20) µm. Over one whole
        // period the sample rms of the lines is exactly Σ A_j²/2 (the lines are orthogonal
        // on the period's samples): achieved 1e-15 relative. The samples (made by one FFT)
        // against the direct sum of the cosines at the same x (second method; achieved
        // 4.8e-12 of the rms: the sum's arguments reach 5e4 rad, so its cosines carry
        // 1e-16 × 5e4 of round-off), and a line at every bin of the period in the band.
        for (level, seed, samples, dx) in [(-10.0, 2, 50_000, 300.0 / 3.6 * 2e-5), (8.0, 9, 1 << 16, 2e-3), (0.0, 3, 1024, 5e-3)] {
            let rail = RailRoughness::seeded(level, seed, samples, dx);
            let target_um = 10f64.powf(level / 20.0);
            let n = rail.period_samples();
            assert_eq!(n, samples);
            let rms_um = ((0..n).map(|k| rail.sample(k).powi(2)).sum::<f64>() / n as f64).sqrt() * 1e6;
            let mut worst: f64 = 0.0;
            for k in (0..n).step_by(997) {
                worst = worst.max((rail.sample(k) - rail.at(k as f64 * dx)).abs());
            }
            eprintln!("{level} dB over {:.1} m: rms {rms_um:.9} µm against {target_um:.9} µm; samples against the sum {:.1e} of the rms", rail.period_m(), worst / (target_um * 1e-6));
            assert!((rms_um / target_um - 1.0).abs() < 1e-12, "{level} dB: rms {rms_um} µm, not {target_um} µm");
            assert!(worst < 5e-11 * target_um * 1e-6, "samples against the sum: {worst} m");
            // Periodic: sample n + M is sample n.
            assert_eq!(rail.sample(7), rail.sample(7 + n));
            // Every bin j of the period whose wavelength L / j is in the band (below Nyquist) has
            // its line; the ones outside have none. The sample FFT reads each line back:
            // (2 / M) X_j = A_j e^(iφ_j) (achieved 1e-15 of the largest line).
            let (l0, l1) = RAIL_WAVELENGTHS_M;
            let period = rail.period_m();
            let x: Vec<f64> = (0..n).map(|k| rail.sample(k)).collect();
            let spec = crate::fft::RealFft::new(n).forward(&x);
            let biggest = (0..n / 2).map(|j| rail.line(j).norm()).fold(0.0, f64::max);
            for j in 1..n / 2 {
                let wavelength = period / j as f64;
                let inside = wavelength >= l0 * (1.0 - 1e-9) && wavelength <= l1 * (1.0 + 1e-9) && j <= (n - 1) / 2;
                assert_eq!(rail.line(j).norm() > 0.0, inside, "bin {j}, {wavelength} m");
                assert!((spec[j] * (2.0 / n as f64) - rail.line(j)).norm() < 1e-12 * biggest, "bin {j}");
            }
            let k = rail.wavenumbers();
            assert!(k.iter().all(|k| (2.0 * PI / l1 - 1e-9..=2.0 * PI / l0 + 1e-9).contains(k)));
            // Seeded: the same seed gives the same rail, another seed another.
            assert_eq!(rail, RailRoughness::seeded(level, seed, samples, dx));
            assert_ne!(rail.sample(5), RailRoughness::seeded(level, seed + 1, samples, dx).sample(5));
        }
    }

    #[test]
    fn saturated_creep_in_a_full_run() {
        // Traction creepage 1 %: the linear force G a b C11 ξ = 2.0e5 N is far above
        // μ F_z = 17.5 kN, so the creep force is saturated at every step: F_x = −μ F_z
        // (Kalker's law with Coulomb's limit; domain.md). With 10 dB of wheel roughness
        // the normal force varies, and the force follows it. The time average of the
        // normal force is the wheel load (no mean acceleration; achieved 0.018 %).
        let m = WheelsetParameters::default().model();
        let run = input(0.05).with(|r| { r.traction_creepage = 0.01; r.roughness_level_db = Some(10.0); r.roughness_max_order = 30; });
        let r = simulate(&m, &run).unwrap();
        assert_eq!(r.contact_losses, vec![0, 0]);
        for w in 0..2 {
            let (fz, fx) = (&r.normal_force_n[w], &r.creep_force_n[w]);
            let spread = fz.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - fz.iter().cloned().fold(f64::INFINITY, f64::min);
            assert!(spread > 1e3, "the roughness moves the normal force: {spread} N");
            for (z, x) in fz.iter().zip(fx) {
                assert!((x + 0.25 * z).abs() <= 1e-9 * z, "F_x {x} N at F_z {z} N");
            }
            // After the first 10 ms, the mean normal force is the wheel load.
            let tail = &fz[500..];
            let mean = tail.iter().sum::<f64>() / tail.len() as f64;
            eprintln!("wheel {w}: mean normal force {mean:.2} N, spread {spread:.0} N");
            assert!((mean / 70e3 - 1.0).abs() < 2e-3, "mean normal force {mean} N");
        }
        // Below saturation (ξ = 1e-4) the force is linear: −G a b C11 ξ = −2014.5 N while
        // the wheel is still at rest (the first step; then the traction sets it moving).
        let linear = simulate(&m, &input(2e-4).with(|r| r.traction_creepage = 1e-4)).unwrap();
        assert!((linear.creep_force_n[0][0] + 2014.5).abs() < 1e-6, "{:?}", &linear.creep_force_n[0][..3]);
    }

    #[test]
    fn the_linear_unbalance_response_is_the_time_domains_steady_state() {
        // Second method for the frequency engine's unbalance term: the wheels'
        // longitudinal response to the rotating unbalance m e Ω² from the linearised
        // steady solve (longitudinal_response at the spin speed) against the f2
        // component of a Newmark run, over 20 whole revolutions (Fourier coefficient
        // (2/N) Σ u_k e^(−iΩt_k)). No traction, smooth wheels and rails: the creep law
        // is then exactly the damper the linear solve uses. Achieved 3.1e-5 (the
        // trapezoidal rule's period error at f2 and the start's ringing).
        let m = WheelsetParameters::default().model();
        let run = input(1.0).with(|r| { r.eccentricity_m = 1e-4; r.duration_s = 1.0; });
        let track = WheelTrack::new(&m, &run).unwrap();
        let (_, xu) = track.longitudinal_response(track.spin_rad_s).unwrap();
        // Not at another frequency: the unbalance turns with the wheel.
        let (_, none) = track.longitudinal_response(2.0 * track.spin_rad_s).unwrap();
        assert!(none.iter().all(|x| x.norm() == 0.0));
        let per_rev = track.steps_per_revolution();
        let steps = 20 * per_rev;
        let mut state = track.initial_state();
        let mut sums = vec![Complex::new(0.0, 0.0); 2];
        let w = track.spin_rad_s;
        track
            .run(&mut state, None, steps, |s| sums[s.wheel] += Complex::from_polar(s.longitudinal_m, -w * s.time_s))
            .unwrap();
        for (i, (sum, x)) in sums.iter().zip(&xu).enumerate() {
            let fitted = sum * (2.0 / steps as f64);
            let err = (fitted.norm() - x.norm()).abs() / x.norm();
            eprintln!("wheel {i}: linear {:.6e} m, time domain {:.6e} m, {err:.2e}", x.norm(), fitted.norm());
            assert!(x.norm() > 1e-9 && err < 3e-4, "wheel {i}: {fitted} against {x}");
        }
    }

    #[test]
    fn a_continued_run_is_the_same_run() {
        // Second method for the run's state hand-over (the feedback loop continues one
        // run from step to step): 2 × 400 steps continued against 800 in one go, with
        // roughness, unbalance and traction so every term moves: equal to round-off.
        let m = WheelsetParameters::default().model();
        let run = input(1.0).with(|r| { r.eccentricity_m = 1e-4; r.traction_creepage = 1e-4; r.roughness_level_db = Some(5.0); });
        let track = WheelTrack::new(&m, &run).unwrap();
        let collect = |state: &mut RunState, steps: usize, out: &mut Vec<(f64, f64, f64)>| {
            track.run(state, None, steps, |s| if s.wheel == 0 { out.push((s.time_s, s.vertical_m, s.creep_force_n)) }).unwrap();
        };
        let (mut once, mut twice) = (Vec::new(), Vec::new());
        collect(&mut track.initial_state(), 800, &mut once);
        let mut state = track.initial_state();
        collect(&mut state, 400, &mut twice);
        collect(&mut state, 400, &mut twice);
        assert_eq!(once.len(), twice.len());
        for (a, b) in once.iter().zip(&twice) {
            // Achieved 2e-18 m on a micrometre, 1.1e-9 N on 1.9 kN (with the prewarped
            // stiffness; 3e-11 N before).
            assert!((a.0 - b.0).abs() < 1e-15 && (a.1 - b.1).abs() <= 1e-16 && (a.2 - b.2).abs() <= 3e-9, "{a:?} against {b:?}");
        }
    }

    #[test]
    fn on_track_checks_its_own_rolling_and_contact() {
        // Called directly (as the application's on-track modes and Campbell diagram do
        // after their own checks in km/h and mm), it refuses what a run refuses, naming
        // the SI field: no speed, a 100 mm wheel, no friction (surviving mutants).
        let m = WheelsetParameters::default().model();
        let paper = CreepLaw::paper();
        assert!(on_track(&m, 300.0 / 3.6, 0.92, &paper).is_ok());
        assert_eq!(on_track(&m, 0.0, 0.92, &paper).unwrap_err().0[0].field, "speed_m_s");
        assert_eq!(on_track(&m, 300.0 / 3.6, 0.1, &paper).unwrap_err().0[0].field, "diameter_m");
        let slippery = CreepLaw { friction: 0.0, ..paper };
        assert_eq!(on_track(&m, 300.0 / 3.6, 0.92, &slippery).unwrap_err().0[0].field, "creep");
    }

    #[test]
    fn inputs_are_checked() {
        let m = WheelsetParameters::default().model();
        let ok = input(0.5);
        for bad in [
            SimulationInput { speed_m_s: f64::NAN, ..ok.clone() },
            SimulationInput { speed_m_s: 200.0, ..ok.clone() },
            SimulationInput { diameter_m: 0.2, ..ok.clone() },
            ok.with(|r| r.time_step_s = 0.0),
            ok.with(|r| r.duration_s = 1e9),
            ok.with(|r| r.eccentricity_m = -1.0),
            ok.with(|r| { r.duration_s = 20.0; r.time_step_s = 1e-7; }),
        ] {
            assert!(simulate(&m, &bad).is_err());
        }
        // The application's bounds converted pass: 600 km/h, 300 and 1500 mm.
        for (v, d) in [(kmh_to_m_s(600.0), mm_to_m(300.0)), (1e-3, mm_to_m(1500.0))] {
            assert!(check_input(&SimulationInput { speed_m_s: v, diameter_m: d, ..ok.clone() }).is_ok());
        }
        assert_eq!(check_input(&SimulationInput { speed_m_s: -1.0, ..ok }).unwrap_err().0[0].field, "speed_m_s");
    }

    #[test]
    fn a_wheel_on_a_support_without_vertical_stiffness_is_no_contact() {
        // The contacts are the wheel disks on a support with a vertical spring; a spring of
        // zero stiffness holds nothing up, so with every one zero there is no wheel on the track.
        let mut m = WheelsetParameters::default().model();
        let (_, found) = contacts_of(&m).unwrap();
        assert_eq!(found.len(), 2, "the default wheelset stands on two wheels");
        let first = found[0].0;
        for s in m.supports.iter_mut().filter(|s| s.node == first) {
            s.stiffness_vertical_n_m = 0.0;
        }
        let (_, found) = contacts_of(&m).unwrap();
        assert_eq!(found.len(), 1, "the wheel on a zero spring is not a contact");
        for s in m.supports.iter_mut() {
            s.stiffness_vertical_n_m = 0.0;
        }
        assert_eq!(contacts_of(&m).unwrap_err().0[0].field, "model");
    }

    #[test]
    fn each_run_field_is_refused_just_outside_its_range_and_named() {
        let ok = input(0.5);
        let field = |i: &SimulationInput| check_run(i).err().map(|e| e.0[0].field.clone());
        assert_eq!(field(&ok), None);
        type Make = Box<dyn Fn(f64) -> SimulationInput>;
        let with = |f: fn(&mut SimulationInput, f64)| -> Make {
            Box::new(move |x| {
                let mut i = input(0.5);
                f(&mut i, x);
                i
            })
        };
        // (field named, the input with x in it, values just outside the range and NaN,
        // values on its bounds): the first refused naming the field, the second never for it.
        let cases: Vec<(&str, Make, Vec<f64>, Vec<f64>)> = vec![
            ("duration_s", with(|i, x| i.run.duration_s = x), vec![0.0, -1.0, 20.000001, f64::NAN], vec![1e-9, 20.0]),
            ("time_step_s", with(|i, x| i.run.time_step_s = x), vec![0.99e-7, -1.0, 1.0001e-3, f64::NAN], vec![1e-7, 1e-3]),
            ("eccentricity_m", with(|i, x| i.run.eccentricity_m = x), vec![-1e-12, 0.0100001, f64::NAN], vec![0.0, 0.01]),
            ("wheel_load_n", with(|i, x| i.run.wheel_load_n = x), vec![0.0, -1.0, 500_000.1, f64::NAN], vec![1e-9, 500_000.0]),
            ("traction_creepage", with(|i, x| i.run.traction_creepage = x), vec![0.1000001, -0.1000001, f64::NAN, f64::INFINITY], vec![0.1, -0.1, 0.0]),
            ("roughness_level_db", with(|i, x| i.run.roughness_level_db = Some(x)), vec![-60.001, 40.001, f64::NAN], vec![-60.0, 40.0]),
            ("rail_roughness_db", with(|i, x| i.run.rail_roughness_db = Some(x)), vec![-60.001, 40.001, f64::NAN], vec![-60.0, 40.0]),
            ("roughness_max_order", with(|i, x| i.run.roughness_max_order = x as u32), vec![0.0, f64::from(crate::measured::MAX_ORDER) + 1.0], vec![1.0, f64::from(crate::measured::MAX_ORDER)]),
            ("creep", with(|i, x| i.run.creep.shear_modulus_pa = x), vec![0.0, -1.0, f64::NAN], vec![1.0]),
            ("creep", with(|i, x| i.run.creep.a_m = x), vec![0.0, 0.1, f64::NAN], vec![1e-6, 0.0999]),
            ("creep", with(|i, x| i.run.creep.b_m = x), vec![0.0, 0.1, f64::NAN], vec![1e-6, 0.0999]),
            ("creep", with(|i, x| i.run.creep.c11 = x), vec![0.0, 100.0, f64::NAN], vec![1e-6, 99.9]),
            ("creep", with(|i, x| i.run.creep.friction = x), vec![0.0, 1.0000001, f64::NAN], vec![1e-6, 1.0]),
            ("creep", with(|i, x| i.run.creep.hertz_reference_load_n = Some(x)), vec![0.0, 500_000.1, f64::NAN], vec![1e-9, 500_000.0]),
            ("coordinates", with(|i, x| i.run.coordinates = Coordinates::Modal { max_frequency_hz: x }), vec![99.99, 100_000.1, f64::NAN], vec![100.0, 1e5]),
        ];
        for (name, make, bad, good) in &cases {
            for &x in bad {
                assert_eq!(field(&make(x)).as_deref(), Some(*name), "{name} = {x}");
            }
            for &x in good {
                // A bound may fail a later rule, never its own.
                assert_eq!(field(&make(x)), None, "{name} = {x}");
            }
        }
    }
}
