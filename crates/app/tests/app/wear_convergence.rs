//! The feedback loop's two engines against each other, and the time domain's
//! convergence in time step and in distance step (issue 14, item 2). The second
//! method for the time domain is the frequency engine: the same wheelset on the
//! same track linearised about the steady rolling state and advanced exactly
//! (src/wear/frequency.rs); the time domain integrates the wheel–track run with
//! Newmark and bins the wear of every time step.
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon_app::transient::SimulationInput;
use wheel_polygon_app::wear::{predict, WearInput, WearReport};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::wear::Engine;

/// The linear regime: −40 dB re 1 µm per order, no eccentricity (so every order
/// starts at 0.014 µm and the unbalance adds no order-1 wear), 50,000 km in 5,000 km steps.
fn linear(speed_kmh: f64, engine: Engine) -> WearInput {
    let f = WearInput::feedback();
    WearInput { simulation: SimulationInput { speed_kmh, ..f.simulation.with(|r| r.eccentricity_m = 0.0) }, ..f.with(|r| { r.engine = engine; r.initial_roughness_db = Some(-40.0); }) }
}

fn run(input: &WearInput) -> WearReport {
    predict(&WheelsetParameters::default().model(), input).unwrap()
}

/// Order n's amplitude of the first wheel after each step, µm.
fn history(r: &WearReport, n: u32) -> Vec<f64> {
    r.growth.iter().map(|g| g.amplitudes_um[n as usize - 1]).collect()
}

#[test]
fn the_two_engines_agree_on_growth_near_and_away_from_critical_speeds() {
    // Near the critical speeds of the default wheelset (v_23 = 263.1, v_18 = 336.2
    // km/h, where the order grows fastest), between them (300 km/h: order 8 from the
    // 231 Hz mode) and just off one (335 km/h). Over the whole default distance, or
    // to the model's limit where the profile passes it (both engines stop at the
    // same step): every step of the order that grows fastest, and the whole spectrum
    // at the end. Achieved: worst step 2.4 % (order 18, 335 km/h, the time step's residual period
    // error), spectrum 2.2 %.
    let mut worst_step: f64 = 0.0;
    let mut worst_spectrum: f64 = 0.0;
    for (v, n) in [(263.1, 23u32), (300.0, 8), (335.0, 18), (336.2, 18)] {
        let time = run(&linear(v, Engine::TimeDomain));
        let freq = run(&linear(v, Engine::Frequency));
        assert_eq!(time.growth.len(), freq.growth.len(), "{v} km/h: both stop at the same step");
        // Each step's creepage ratio (the linear model's gauge) is the same in both.
        for (a, b) in time.growth.iter().zip(&freq.growth) {
            let (ra, rb) = (a.creepage_ratio.expect("time domain ratio"), b.creepage_ratio.expect("frequency ratio"));
            assert!((ra / rb - 1.0).abs() < 0.03 && a.within_model == b.within_model, "{v} km/h at {} km: {ra} against {rb}", a.distance_km);
        }
        let (a, b) = (history(&time, n), history(&freq, n));
        for (x, y) in a.iter().zip(&b) {
            worst_step = worst_step.max((x / y - 1.0).abs());
        }
        // The order grows (it is the one the speed is for): at least 6 dB over the run.
        assert!(b.last().unwrap() / b[0] > 2.0, "{v} km/h: order {n} {b:?}");
        let (ta, fa) = (&time.growth.last().unwrap().amplitudes_um, &freq.growth.last().unwrap().amplitudes_um);
        let top = fa.iter().cloned().fold(0.0, f64::max);
        // Orders carrying at least a tenth of the largest.
        for (x, y) in ta.iter().zip(fa) {
            if *y > 0.1 * top {
                worst_spectrum = worst_spectrum.max((x / y - 1.0).abs());
            }
        }
        eprintln!("{v} km/h order {n}: time {a:.4?}\n   frequency {b:.4?}");
    }
    eprintln!("worst step {worst_step:.2e}, spectrum {worst_spectrum:.2e}");
    assert!(worst_step < 0.03 && worst_spectrum < 0.04, "{worst_step:e} {worst_spectrum:e}");
}

#[test]
fn the_time_domain_converges_in_time_step_and_distance_step() {
    // 335 km/h, order 18 after 50,000 km. Before this fixes: 81 / 44 / 38 µm
    // at 2e-5 / 1e-5 / 5e-6 s and 1.35 / 0.24 / 0.13 µm with 5,000 / 1,000 / 250 km
    // steps (issue 14). Achieved: 0.05693 / 0.05742 / 0.05754 µm in time step (the
    // prewarped stiffness leaves the damping's and the gyroscopic coupling's share
    // of the period error, 1.1 %), and 5,000 km against 2,500 km steps within 0.5 %.
    let at = |dt: f64, step_km: f64| {
        let mut input = linear(335.0, Engine::TimeDomain);
        input.simulation.run.time_step_s = dt;
        input.step_km = step_km;
        *history(&run(&input), 18).last().unwrap()
    };
    let by_dt: Vec<f64> = [2e-5, 1e-5, 5e-6].iter().map(|&dt| at(dt, 5000.0)).collect();
    eprintln!("order 18 by time step: {by_dt:?}");
    // Converging: each halving moves it less than the last, and 2e-5 s is within 1.5 % of 5e-6 s.
    assert!((by_dt[1] - by_dt[2]).abs() < (by_dt[0] - by_dt[1]).abs());
    assert!((by_dt[0] / by_dt[2] - 1.0).abs() < 0.015, "{by_dt:?}");
    let coarse = by_dt[0];
    let fine = at(2e-5, 2500.0);
    eprintln!("order 18 by distance step: 5000 km {coarse}, 2500 km {fine}");
    assert!((coarse / fine - 1.0).abs() < 0.008, "{coarse} against {fine}");
}

#[test]
fn each_order_reports_its_growth_rate_and_the_distance_to_the_alarm() {
    // At v_23 = 263.1 km/h order 23 grows fastest. Its rate (the eigenvalue of the
    // linearised law) against the growth the frequency engine integrates over the
    // first step (the profile is not yet on the growing eigenvector, so the
    // two differ by the other eigenvector's share: achieved 26.98 against 26.1 dB
    // per 10,000 km), and the distance to the 20 dB example alarm from 0 dB against
    // (20 − 0) / rate × 10,000 km, written out.
    let input = WearInput::feedback().with(|r| r.engine = Engine::Frequency);
    let input = WearInput { simulation: SimulationInput { speed_kmh: 263.1, ..input.simulation.clone() }, ..input };
    let r = run(&input);
    let fastest = r.order_growth.iter().max_by(|a, b| a.growth_db_per_10000km.total_cmp(&b.growth_db_per_10000km)).unwrap();
    assert_eq!(fastest.order, 23);
    let a = history(&r, 23);
    let integrated = 20.0 * (a[2] / a[0]).log10();
    eprintln!("order 23: {:.2} dB per 10,000 km, integrated {integrated:.2}", fastest.growth_db_per_10000km);
    assert!((fastest.growth_db_per_10000km - integrated).abs() < 1.5, "{fastest:?} against {integrated}");
    let to_alarm = fastest.distance_to_alarm_km.unwrap();
    let expected = (r.alarm_level_db - fastest.initial_level_db) / fastest.growth_db_per_10000km * 1e4;
    assert!((to_alarm - expected).abs() < 1e-6 * expected && (fastest.initial_level_db - 0.0).abs() < 0.01, "{fastest:?}");
    // The loop stopped where the model's limit was passed, and says so.
    assert!(r.growth.last().map(|g| !g.within_model).unwrap_or(false));
    assert!(r.growth[..r.growth.len() - 1].iter().all(|g| g.within_model));
    assert!(r.notes.iter().any(|n| n.contains("outside the model from 10000 km")), "{:?}", r.notes);
    // An order that wears away has no distance to the alarm.
    assert!(r.order_growth.iter().filter(|o| o.growth_db_per_10000km < 0.0).all(|o| o.distance_to_alarm_km.is_none()));
}

#[test]
fn each_growing_order_names_the_mode_that_drives_it() {
    // Issue 14: the feedback winner at most speeds is not the constant frequency's
    // order. The driving mode is the modal coordinate with the largest share of the
    // growth rate along the growing eigenvector; it must sit where the order excites
    // the wheelset, n f2 (an independent number: the speed and the diameter), within a
    // few of the modes' half-widths. Achieved (frequency engine, 0 dB, 50,000 km):
    // 263.1 km/h order 23 by longitudinal bending 3 at 581.3 Hz (23 f2 = 581.6 Hz on the
    // 920 mm wheel), share 1.25 (its vertical twin holds a quarter back); 300 km/h order
    // 8 by bending 2 at 229.1 Hz (8 f2 = 230.7 Hz), order 27 by disk rocking at 772.8 Hz
    // (778.5 Hz); 240 km/h order 10 by bending 2 (230.7 Hz).
    for (v, n, family, tol_hz) in [(263.1, 23u32, "bending 3", 1.0), (300.0, 8, "bending 2", 3.0), (300.0, 27, "disk rocking", 8.0), (240.0, 10, "bending 2", 3.0)] {
        let input = WearInput::feedback().with(|r| r.engine = Engine::Frequency);
        let input = WearInput { simulation: SimulationInput { speed_kmh: v, ..input.simulation.clone() }, ..input };
        let r = run(&input);
        let o = &r.order_growth[n as usize - 1];
        let f2 = v / 3.6 / (std::f64::consts::PI * 0.92);
        let label = o.driving_mode.clone().unwrap_or_default();
        let hz = o.driving_mode_hz.unwrap_or(f64::NAN);
        eprintln!("{v} km/h order {n}: {label} at {hz:.1} Hz, share {:?}, n f2 = {:.1} Hz", o.driving_share, n as f64 * f2);
        assert!(o.growth_db_per_10000km > 0.0 && label.contains(family), "{v} km/h order {n}: {o:?}");
        assert!((hz - n as f64 * f2).abs() < tol_hz, "{v} km/h order {n}: {hz} Hz against {} Hz", n as f64 * f2);
        assert!(o.driving_share.unwrap() > 0.5, "{o:?}");
    }
    // An order that wears away names no mode.
    let r = run(&WearInput::feedback().with(|r| r.engine = Engine::Frequency));
    assert!(r.order_growth.iter().filter(|o| o.growth_db_per_10000km <= 0.0).all(|o| o.driving_mode.is_none()));
}

#[test]
fn modal_damping_lowers_and_widens_the_growth_peak() {
    // Issue 14: damping per mode. At resonance a mode's response, and with it the growth
    // rate of the order it drives, goes as 1/ζ and its half-power band as ζ (a single
    // mode, closed form). On the track the third bending pair's damping is the creep
    // law's alone, ζ ≈ 8.3e-4 (vertical, issue 14 item 5); adding as much again to both
    // of the pair (the model's `modal_damping`) doubles the vertical mode's damping, so a
    // single mode would halve the peak growth of order 23 and double the band where it
    // grows at least half as fast. The growth goes through the pair (the vertical force
    // excites the vertical mode, the gyroscopic coupling its longitudinal twin, which
    // makes the creepage), so both move further than one mode's: achieved peak ×0.39,
    // band ×2.43 (every 0.02 km/h around v_23); the test holds them to at least the
    // single mode's factor and within reason of it.
    use wheel_polygon_app::wear::{sweep, SweepInput};
    use wheel_polygon_core::rotor::model::ModalDamping;
    let base = WheelsetParameters::default().model();
    let damped = wheel_polygon_core::rotor::RotorModel {
        modal_damping: ["vertical bending 3", "longitudinal bending 3"].iter().map(|m| ModalDamping { mode: m.to_string(), damping_ratio: 8.3e-4 }).collect(),
        ..base.clone()
    };
    let speeds: Vec<f64> = (0..=100).map(|i| 262.0 + 0.02 * i as f64).collect();
    let wear = WearInput { distance_km: Some(5000.0), ..WearInput::feedback().with(|r| r.engine = Engine::Frequency) };
    let peak_and_band = |m: &wheel_polygon_core::rotor::RotorModel| {
        let s = sweep(m, &SweepInput { speeds_kmh: speeds.clone(), wear: wear.clone() }).unwrap();
        let g: Vec<f64> = s.growth_db_per_10000km.iter().map(|g| g[22]).collect();
        let top = g.iter().cloned().fold(f64::MIN, f64::max);
        let inside: Vec<f64> = speeds.iter().zip(&g).filter(|(_, &x)| x >= 0.5 * top).map(|(v, _)| *v).collect();
        (top, inside[inside.len() - 1] - inside[0] + 0.02)
    };
    let (p0, b0) = peak_and_band(&base);
    let (p1, b1) = peak_and_band(&damped);
    eprintln!("order 23: peak {p0:.2} → {p1:.2} dB per 10,000 km (×{:.2}), band {b0:.2} → {b1:.2} km/h (×{:.2})", p1 / p0, b1 / b0);
    assert!(p1 / p0 < 0.55 && p1 / p0 > 0.3, "peak ×{}", p1 / p0);
    assert!(b1 / b0 > 1.8 && b1 / b0 < 3.0, "band ×{}", b1 / b0);
}

#[test]
fn the_loop_restricted_to_chosen_modes() {
    // Issue 14: the paper's criterion looks at the constant frequency alone. With only
    // the third bending pair's motion wearing the wheel: (1) at 263.1 km/h order 23's
    // growth is the full loop's times the pair's share of it (the shares add up to the
    // rate, so a second way to the same number; achieved 33.75 against 26.98 × 1.251 =
    // 33.74 dB per 10,000 km); (2) at 300 km/h order 8, which bending 2 at 229 Hz drives
    // in the full loop (11.6 dB per 10,000 km), no longer grows (achieved 0.005).
    let pair = vec!["vertical bending 3".to_string(), "longitudinal bending 3".to_string()];
    let at = |v: f64, modes: Vec<String>| {
        let input = WearInput::feedback().with(|r| { r.engine = Engine::Frequency; r.modes_in_loop = modes; });
        run(&WearInput { simulation: SimulationInput { speed_kmh: v, ..input.simulation.clone() }, ..input })
    };
    let full = at(263.1, Vec::new());
    let o = &full.order_growth[22];
    let only = at(263.1, vec!["longitudinal bending 3".to_string()]);
    let expected = o.growth_db_per_10000km * o.driving_share.unwrap();
    let got = only.order_growth[22].growth_db_per_10000km;
    eprintln!("order 23: full {:.2}, share {:.3}, restricted {got:.2} (expected {expected:.2})", o.growth_db_per_10000km, o.driving_share.unwrap());
    assert_eq!(o.driving_mode.as_deref(), Some("longitudinal bending 3"));
    assert!((got / expected - 1.0).abs() < 0.01, "{got} against {expected}");
    assert!(only.notes.iter().any(|n| n.starts_with("only the motion of longitudinal bending 3 wears the wheel")), "{:?}", only.notes);
    let (f300, p300) = (at(300.0, Vec::new()), at(300.0, pair));
    let (g_full, g_pair) = (f300.order_growth[7].growth_db_per_10000km, p300.order_growth[7].growth_db_per_10000km);
    eprintln!("order 8 at 300 km/h: full {g_full:.3}, pair only {g_pair:.4}");
    assert!(g_full > 10.0 && g_pair.abs() < 0.05, "{g_full} {g_pair}");
    // Refused: a name the run does not have, and the time domain.
    let input = WearInput::feedback().with(|r| { r.engine = Engine::Frequency; r.modes_in_loop = vec!["vertical bending 33".into()]; });
    let e = predict(&WheelsetParameters::default().model(), &input).unwrap_err();
    assert!(e.0[0].field == "modes_in_loop" && e.to_string().contains("vertical bending 3"), "{e}");
    let input = WearInput::feedback().with(|r| r.modes_in_loop = vec!["vertical bending 3".into()]);
    assert_eq!(predict(&WheelsetParameters::default().model(), &input).unwrap_err().0[0].field, "modes_in_loop");
    // At most 24 names (the edge allowed, one more refused, before anything runs).
    let names = |n: usize| (0..n).map(|i| format!("vertical bending {}", i + 1)).collect::<Vec<_>>();
    let core = |n: usize| WearInput::feedback().with(|r| { r.engine = Engine::Frequency; r.modes_in_loop = names(n); }).to_core();
    assert!(core(24).check_engine().is_ok());
    assert_eq!(core(25).check_engine().unwrap_err().0[0].field, "modes_in_loop");
}

#[test]
fn without_a_mean_creepage_no_linear_rates_are_reported() {
    // Coasting (ξ0 = 0): the wear is quadratic in the vibration, only the time domain
    // follows it, and the linear law has no growth rates; the report lists none rather
    // than zeros that would read as "nothing grows".
    let f = WearInput::feedback();
    let input = WearInput {
        distance_km: Some(5000.0),
        simulation: f.simulation.with(|r| r.traction_creepage = 0.0),
        ..f
    };
    let r = run(&input);
    assert!(r.order_growth.is_empty(), "{:?}", &r.order_growth[..2.min(r.order_growth.len())]);
    assert_eq!(r.growth.len(), 2);
}
