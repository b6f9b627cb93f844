//! Wear around the circumference against the paper's Figure 7 (section 4.2), in
//! both evolution modes, and the fast frequency-domain growth against the time
//! domain it stands in for.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use wheel_polygon_core::rotor::calibration::mode_frequency;
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::rotor::RotorModel;
use wheel_polygon_app::transient::SimulationInput;
use wheel_polygon_app::wear::{parse_speed_range, predict, sweep, SweepInput, SweepReport, WearInput};
use wheel_polygon_core::wear::Engine;

fn model() -> RotorModel {
    WheelsetParameters::default().model()
}

/// v_N = π D f1 / N in km/h.
fn critical_kmh(d_m: f64, f1: f64, n: u32) -> f64 {
    PI * d_m * f1 / n as f64 * 3.6
}

fn at(r: &SweepReport, kmh: f64) -> usize {
    r.speeds_kmh.iter().position(|&v| (v - kmh).abs() < 1e-9).unwrap()
}

/// The largest dominant amplitude within ±2 % of a speed, and where.
fn peak_near(r: &SweepReport, kmh: f64) -> (f64, usize) {
    (0..r.speeds_kmh.len())
        .filter(|&i| (r.speeds_kmh[i] - kmh).abs() <= 0.02 * kmh)
        .map(|i| (r.dominant_amplitude_um[i], i))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap()
}

fn print(r: &SweepReport) {
    for i in 0..r.speeds_kmh.len() {
        eprintln!("{:6.1} km/h: order {:2} {:.3e} µm", r.speeds_kmh[i], r.dominant_order[i], r.dominant_amplitude_um[i]);
    }
}

#[test]
fn figure_7_in_the_paper_mode() {
    // Paper, Figure 7: D = 920 mm; 262 km/h gives a 23-lobed and 335 km/h an
    // 18-lobed polygon; at 240 and 260 km/h the wear evens out. The issue's
    // reading: the sweep over 240–350 km/h peaks within 2 % of every v_N, and at
    // 240 and 260 km/h the dominant amplitude is below a third of its value at the
    // nearest critical speed.
    let m = model();
    let f1 = mode_frequency(&m, "vertical bending 3").unwrap();
    let r = sweep(&m, &SweepInput { speeds_kmh: parse_speed_range("240:350:111").unwrap(), wear: WearInput::paper() }).unwrap();
    print(&r);
    assert_eq!(r.dominant_order[at(&r, 262.0)], 23);
    assert_eq!(r.dominant_order[at(&r, 335.0)], 18);
    // Every critical speed in the range has a peak of its own order within 2 %.
    let mut median = r.dominant_amplitude_um.clone();
    median.sort_by(f64::total_cmp);
    let median = median[median.len() / 2];
    let mut peaks = Vec::new();
    for n in 18..=25 {
        let v = critical_kmh(0.92, f1, n);
        let (a, i) = peak_near(&r, v);
        eprintln!("N = {n}: v_N = {v:.1} km/h, peak {a:.3e} µm at {} km/h, order {}", r.speeds_kmh[i], r.dominant_order[i]);
        assert_eq!(r.dominant_order[i], n, "order at the peak near v_{n}");
        assert!((r.speeds_kmh[i] - v).abs() / v < 0.02);
        assert!(a > 3.0 * median, "the peak near v_{n} ({a:e}) stands out of the median {median:e}");
        peaks.push((v, a));
    }
    // … and every local maximum that stands out lies within 2 % of a critical speed.
    for i in 1..r.speeds_kmh.len() - 1 {
        let a = r.dominant_amplitude_um[i];
        if a > 3.0 * median && a >= r.dominant_amplitude_um[i - 1] && a >= r.dominant_amplitude_um[i + 1] {
            let v = r.speeds_kmh[i];
            assert!(peaks.iter().any(|(vn, _)| (v - vn).abs() / vn < 0.02), "a peak at {v} km/h far from every v_N");
        }
    }
    // 240 km/h lies nearest v_25, 260 km/h nearest v_23.
    for (v, n) in [(240.0, 25), (260.0, 23)] {
        let (a_crit, _) = peak_near(&r, critical_kmh(0.92, f1, n));
        let a = r.dominant_amplitude_um[at(&r, v)];
        eprintln!("{v} km/h: {a:.3e} µm = {:.2} of the peak at v_{n}", a / a_crit);
        assert!(a < a_crit / 3.0, "{v} km/h: {a:e} against {a_crit:e} at v_{n}");
    }
}

#[test]
fn figure_7_in_the_feedback_mode_and_where_it_departs() {
    // The long-term loop (frequency-domain engine, 50,000 km in 5,000 km steps,
    // 0 dB re 1 µm initial roughness). docs/wear.md records what this test checks:
    // the polygons of the paper grow, but only in a band far narrower than the
    // paper's, and the 760–790 Hz disk-rocking modes grow orders of their own.
    let m = model();
    let f1 = mode_frequency(&m, "vertical bending 3").unwrap();
    let wear = WearInput::feedback().with(|r| r.engine = Engine::Frequency);
    let r = sweep(&m, &SweepInput { speeds_kmh: parse_speed_range("240:350:111").unwrap(), wear }).unwrap();
    print(&r);
    let initial_um = 1.0 * std::f64::consts::SQRT_2; // 0 dB rms per order
    for n in [18, 23] {
        // Order N dominates at the grid's speed next to v_N. (Until issue 25 the test took the
        // largest headline within ±2 % of v_N; the headline is now the last step within the
        // linear model, so a fast-growing order that leaves the model after 10,000 km shows
        // less than a slow one that stays in it for 50,000 km: amplitudes at different
        // distances are not compared any more.)
        let v_n = critical_kmh(0.92, f1, n);
        let i = (0..r.speeds_kmh.len())
            .filter(|&k| (r.speeds_kmh[k] - v_n).abs() <= 1.0)
            .find(|&k| r.dominant_order[k] == n)
            .unwrap_or_else(|| panic!("order {n} dominates at no speed within 1 km/h of v_N = {v_n:.2} km/h"));
        let a = r.dominant_amplitude_um[i];
        // It grows until the linear model's limit stops the loop (vibration creepage
        // above the mean creepage, well before 50,000 km).
        assert!(a > 10.0 * initial_um, "order {n} grows at its critical speed: {a:e} µm");
        // Within ±2 % of v_N, the band in which order N dominates is at most 2 km/h wide.
        let v_n = critical_kmh(0.92, f1, n);
        let band: Vec<f64> = (0..r.speeds_kmh.len())
            .filter(|&k| (r.speeds_kmh[k] - v_n).abs() <= 0.02 * v_n && r.dominant_order[k] == n && r.dominant_amplitude_um[k] > 10.0 * initial_um)
            .map(|k| r.speeds_kmh[k])
            .collect();
        assert!(band.len() <= 2, "order {n} dominates at {band:?}");
    }
    // Departure from the paper: 262 km/h (0.4 % below v_23) is not 23-lobed here;
    // the growth is set by the third vertical bending's damping (ζ ≈ 0.1 %), a band
    // well under 1 km/h wide.
    assert_ne!(r.dominant_order[at(&r, 262.0)], 23);
    // At 240 and 260 km/h the paper's orders (25, 23) stay below a third of their
    // growth at the critical speed; but the dominant order there comes from other
    // modes (order 10 at 240 km/h: 231 Hz; orders 30–33: the 760–790 Hz disk
    // rocking), which the paper's criterion does not see.
    for (v, n) in [(240.0, 25u32), (260.0, 23)] {
        let order_n = |i: usize| r.amplitudes_um[i][n as usize - 1];
        // Where order N itself is largest within ±2 % of v_N.
        let v_n = critical_kmh(0.92, f1, n);
        let i_crit = (0..r.speeds_kmh.len())
            .filter(|&i| (r.speeds_kmh[i] - v_n).abs() <= 0.02 * v_n)
            .max_by(|&a, &b| order_n(a).total_cmp(&order_n(b)))
            .unwrap();
        assert!(order_n(at(&r, v)) < order_n(i_crit) / 3.0, "{v} km/h: order {n} {} against {}", order_n(at(&r, v)), order_n(i_crit));
        assert_ne!(r.dominant_order[at(&r, v)], n);
    }
}

/// Orders 10 … 60 of what one distance step took off the first wheel, µm.
fn worn_orders(input: &WearInput) -> Vec<f64> {
    let r = predict(&model(), input).unwrap();
    let g = &r.growth;
    // Amplitudes change by the wear's projection; compare the wear itself through
    // the profile's change in each order (phases kept by the report's profile).
    let before = wheel_polygon_core::wheel_rail::WheelProfile::from_roughness(
        &wheel_polygon_core::wheel_rail::Roughness::seeded(input.settings.initial_roughness_db.unwrap(), input.simulation.run.roughness_max_order, input.simulation.run.seed),
        input.settings.bins,
    );
    let mean = before.radius_deviation_m.iter().sum::<f64>() / input.settings.bins as f64;
    let diff: Vec<f64> = r.profile_um.iter().zip(&before.radius_deviation_m).map(|(a, b)| a - (b - mean) * 1e6).collect();
    let o = wheel_polygon_core::measured::OrderAnalyser::new(input.settings.bins).orders(&diff, 60, 0.0, None);
    assert_eq!(g.len(), 2);
    o[9..].iter().map(|x| x.amplitude_um).collect()
}

#[test]
fn frequency_domain_growth_matches_the_time_domain() {
    // One 200 km step at two speeds (one off every critical speed, one at v_22):
    // the wear the linearised order-by-order growth predicts against the Newmark
    // run mapped onto the bins, after 40 revolutions of settling. The time step is
    // 5e-6 s: at 2e-5 s the trapezoidal rule's period error, (ω Δt)²/12 = 0.04 %,
    // moves the third vertical bending by 0.26 Hz, half its resonance width.
    for kmh in [300.0, 275.0] {
        let base = WearInput { distance_km: Some(200.0), step_km: 200.0, ..WearInput::feedback().with(|r| { r.settle_revolutions = 40; r.revolutions = 8; }) };
        let mut time = base.clone();
        time.simulation.speed_kmh = kmh;
        time.simulation.run.time_step_s = 5e-6;
        let freq = time.with(|r| r.engine = Engine::Frequency);
        let (t, f) = (worn_orders(&time), worn_orders(&freq));
        let top = f.iter().cloned().fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for (k, (a, b)) in t.iter().zip(&f).enumerate() {
            // Orders that carry at least a tenth of the largest wear agree within 12 %.
            // Achieved: 11.9 % (order 28 at 300 km/h, 0.21 of the largest), 5.6 % at v_22; it
            // was 9.6 % while the unbalance took the 286.8 kg disk instead of the 350 kg
            // wheel (issue 14): the unbalance's 22 % larger vibration makes the
            // quadratic term below larger. This
            // is the linearisation's own error, not noise: the frequency engine keeps the
            // wear's term linear in the vibration creepage (2 K C ξ0 ξ') and drops the
            // quadratic C ξ'², whose products of orders land on other orders. Settling
            // longer (120 revolutions) moves it the other way (11 %), so the bound is the
            // method's accuracy, stated in docs/wear.md, not a margin over the run's.
            if *b > 0.1 * top {
                worst = worst.max((a - b).abs() / b);
                eprintln!("{kmh} km/h order {}: time {a:.4e} µm, frequency {b:.4e} µm", k + 10);
            }
        }
        assert!(worst < 0.12, "{kmh} km/h: worst relative difference {worst}");
    }
}

#[test]
fn paper_mode_distance_repeats_what_simulating_longer_gives() {
    // Second method for the repetition to a distance: 10 simulated revolutions
    // repeated to 40 revolutions' distance against simulating the 40, on the steady
    // unbalance response (round wheels, smooth rails, no traction, a whole number of
    // steps per revolution). The mean radius worn agrees (achieved 1.6e-6); the
    // ripple around it (1e-6 of the mean) does not repeat exactly, because the
    // lightly damped modes still ring after the steady start, so it is not compared.
    let m = model();
    let steady = WearInput { simulation: SimulationInput { speed_kmh: 3.6 * PI * 0.92 / (2000.0 * 2e-5), ..WearInput::paper().simulation.with(|r| { r.time_step_s = 2e-5; r.traction_creepage = 0.0; r.start = wheel_polygon_core::wheel_rail::Start::SteadyUnbalance; }) }, ..WearInput::paper().with(|r| r.settle_revolutions = 0) };
    let forty = PI * 0.92 * 40.0 / 1e3;
    let repeated = predict(&m, &WearInput { distance_km: Some(forty), ..steady.with(|r| r.revolutions = 10) }).unwrap();
    let simulated = predict(&m, &WearInput { distance_km: None, ..steady.with(|r| r.revolutions = 40) }).unwrap();
    let (a, b) = (repeated.wheels[0].mean_wear_um, simulated.wheels[0].mean_wear_um);
    assert!(b > 0.0 && (a / b - 1.0).abs() < 2e-5, "{a} µm against {b} µm");
    // Without feedback the wear is linear in the distance: twice the distance, twice
    // every bin and every order (achieved 1e-15).
    let base = WearInput { simulation: SimulationInput { speed_kmh: 263.0, ..WearInput::paper().simulation }, ..WearInput::paper() };
    let far = predict(&m, &base).unwrap();
    let half = predict(&m, &WearInput { distance_km: Some(5_000.0), ..base.clone() }).unwrap();
    assert_eq!(far.dominant_order, 23);
    for (x, y) in far.profile_um.iter().zip(&half.profile_um) {
        assert!((x - 2.0 * y).abs() < 1e-12 * far.dominant_amplitude_um, "{x} against 2 × {y}");
    }
    assert!((far.wheels[0].mean_wear_um / half.wheels[0].mean_wear_um - 2.0).abs() < 1e-12);
    assert!(far.notes.iter().any(|n| n.contains("repeated")));
}

/// K_w / (ρ b_w) × C ξ0² × d / (π D): the mean radius a run at the mean creepage
/// alone wears off over `distance_m`, m (equation 2 as domain.md writes it, with
/// Kalker's linear creep force C ξ0 at the mean creepage ξ0; no vibration).
fn closed_form_mean_wear_m(input: &WearInput, distance_m: f64) -> f64 {
    let law = input.settings.law;
    let c = input.simulation.run.creep.stiffness_n();
    let xi0 = input.simulation.run.traction_creepage;
    law.coefficient_kg_per_n_m / (law.density_kg_m3 * law.band_width_m) * c * xi0 * xi0 * distance_m / (PI * input.simulation.diameter_mm * 1e-3)
}

#[test]
fn mean_wear_is_the_friction_work_rolled_over_the_distance() {
    // Paper mode at 263 km/h over 10,000 km. Second method: the same run through
    // wheel_rail::simulate, its contact samples averaged directly (no bins, no
    // repetition): each passage wears K_w F_x ξ / (ρ b_w), and 10,000 km is
    // d / (π D) revolutions.
    let m = model();
    let input = WearInput { simulation: SimulationInput { speed_kmh: 263.0, ..WearInput::paper().simulation }, ..WearInput::paper() };
    let report = predict(&m, &input).unwrap();
    // The paper's procedure: 1 revolution let go, 20 mapped.
    assert_eq!((input.settings.settle_revolutions, input.settings.revolutions, report.revolutions_simulated), (1, 20, 21));
    let core = input.to_core();
    let dt = report.time_step_s;
    let per_rev = (1.0 / report.rotation_frequency_hz / dt).round() as usize;
    let (skip, n) = (per_rev * input.settings.settle_revolutions, per_rev * input.settings.revolutions);
    let run = wheel_polygon_core::wheel_rail::simulate(&m, &core.simulation.with(|r| r.duration_s = (skip + n) as f64 * dt)).unwrap();
    let law = input.settings.law;
    let d_m = 10_000e3;
    let revs = d_m / (PI * 0.92);
    for w in 0..2 {
        let fx = &run.creep_force_n[w][skip..skip + n];
        let xi = &run.creepage[w][skip..skip + n];
        let work = fx.iter().zip(xi).map(|(f, x)| (f * x).abs()).sum::<f64>() / n as f64;
        let direct_um = law.coefficient_kg_per_n_m / (law.density_kg_m3 * law.band_width_m) * work * revs * 1e6;
        let got = report.wheels[w].mean_wear_um;
        eprintln!("wheel {w}: mean wear {got:.4} µm, direct {direct_um:.4} µm, mean F_x ξ {work:.4} N");
        // Achieved 4e-5 (the bins count Ω Δt per step, the revolution is a whole number of steps).
        assert!((got / direct_um - 1.0).abs() < 4e-4, "wheel {w}: {got} µm against {direct_um} µm");
    }
    // The mean creepage alone wears 49.0 µm (C ξ0² = 0.42 N, domain.md's 0.05 mm per
    // 10,000 km); the vibration adds C var(ξ), never takes off.
    let closed = closed_form_mean_wear_m(&input, d_m) * 1e6;
    eprintln!("closed form without vibration {closed:.4} µm");
    assert!((closed - 49.0).abs() < 0.05, "{closed}");
    assert!(report.wheels[0].mean_wear_um > closed);
}

#[test]
fn feedback_takes_the_wear_off_the_wheel() {
    // Each engine of the feedback loop over 2 × 5,000 km at 300 km/h (away from the
    // critical speeds, so the profile stays inside the linear model: at 263 km/h the
    // vibration creepage passes the mean creepage and its square adds 16 % to the
    // mean): the mean radius goes down by about the mean creepage's closed-form wear
    // (the vibration adds a little), never up.
    let m = model();
    let base = WearInput { simulation: SimulationInput { speed_kmh: 300.0, ..WearInput::feedback().simulation }, distance_km: Some(10_000.0), step_km: 5_000.0, ..WearInput::feedback().with(|r| { r.revolutions = 4; r.settle_revolutions = 4; }) };
    let closed = closed_form_mean_wear_m(&base, 10_000e3) * 1e6;
    for engine in [Engine::TimeDomain, Engine::Frequency] {
        let r = predict(&m, &base.with(|r| r.engine = engine)).unwrap();
        for w in &r.wheels {
            let excess = w.mean_wear_um / closed - 1.0;
            eprintln!("{engine:?}: mean wear {:.6} µm, closed form {closed:.6} µm, excess {excess:.3e}", w.mean_wear_um);
            match engine {
                // The Newmark run's vibration adds C var(ξ): achieved +0.14 %.
                Engine::TimeDomain => assert!(excess > 0.0 && excess < 0.02, "{engine:?}: {} µm", w.mean_wear_um),
                // The linearised growth wears the mean creepage's share exactly (achieved 1e-15).
                Engine::Frequency => assert!(excess.abs() < 1e-13, "{engine:?}: {} µm", w.mean_wear_um),
            }
        }
        // Two steps of 5,000 km: the growth is recorded at 0, 5,000 and 10,000 km.
        let at: Vec<f64> = r.growth.iter().map(|g| g.distance_km).collect();
        assert_eq!(at, [0.0, 5_000.0, 10_000.0], "{engine:?}");
        assert_eq!(r.distance_km, 10_000.0);
    }
}

#[test]
fn wear_inputs_are_checked() {
    let m = model();
    let mut bad = WearInput::paper();
    bad.settings.bins = 3;
    assert!(predict(&m, &bad).is_err());
    let mut bad = WearInput::feedback();
    bad.step_km = 1.0;
    let e = predict(&m, &bad).unwrap_err().to_string();
    assert!(e.contains("200"), "{e}");
    let mut bad = WearInput::feedback();
    bad.settings.engine = Engine::Frequency;
    bad.simulation.run.traction_creepage = 0.0;
    assert!(predict(&m, &bad).unwrap_err().to_string().contains("traction creepage"));
    let mut bad = WearInput::paper();
    bad.settings.law.band_width_m = f64::NAN;
    assert!(predict(&m, &bad).is_err());
    let mut bad = WearInput::paper();
    bad.settings.revolutions = 100_000;
    assert!(predict(&m, &bad).unwrap_err().to_string().contains("400"));
}

/// Issue 25: at 336 km/h the feedback loop leaves the linear model after 10,000 km
/// (the vibration creepage 3.9 times the mean at 15,000 km); the headline was that
/// step's 122.7 µm. It is now the last step within the model, and says where it is.
#[test]
fn the_headline_is_never_from_a_step_outside_the_model() {
    let wear = WearInput { simulation: SimulationInput { speed_kmh: 336.0, ..WearInput::feedback().simulation }, ..WearInput::feedback().with(|r| r.engine = Engine::Frequency) };
    let r = predict(&model(), &wear).unwrap();
    let outside = r.growth.iter().position(|g| !g.within_model).expect("this run leaves the linear model");
    assert!(outside > 0);
    let last = &r.growth[outside - 1];
    assert_eq!((r.dominant_order, r.dominant_amplitude_um, r.dominant_at_km), (last.dominant_order, last.dominant_amplitude_um, last.distance_km));
    assert!(r.dominant_amplitude_um < r.growth[outside].dominant_amplitude_um);
    assert!(r.notes.iter().any(|n| n.contains("last step within the model")), "{:?}", r.notes);
    // Within the model to the end, the headline is the end of the run.
    let short = WearInput { distance_km: Some(5_000.0), step_km: 5_000.0, ..wear };
    let r = predict(&model(), &short).unwrap();
    assert!(r.growth.iter().all(|g| g.within_model));
    assert_eq!((r.dominant_amplitude_um, r.dominant_at_km), (r.wheels[0].dominant_amplitude_um, r.distance_km));
}

/// Both engines search the dominant order from `dominant_min_order` up, in every growth
/// step (issue 25: the frequency engine's search was left untested).
#[test]
fn every_growth_step_searches_the_dominant_order_from_the_lowest_order_asked() {
    for min in [2, 30] {
        let wear = WearInput::feedback().with(|r| { r.engine = Engine::Frequency; r.dominant_min_order = min; });
        let r = predict(&model(), &wear).unwrap();
        for g in &r.growth {
            let (n, a) = g.amplitudes_um.iter().enumerate().skip(min as usize - 1).fold((0, f64::MIN), |b, (i, &a)| if a > b.1 { (i as u32 + 1, a) } else { b });
            assert_eq!((g.dominant_order, g.dominant_amplitude_um), (n, a), "min {min}, {} km", g.distance_km);
        }
        // Orders below the lowest asked are larger at the start (the run-out orders):
        // the search must skip them.
        let g0 = &r.growth[0];
        if min == 30 {
            assert!(g0.amplitudes_um[..29].iter().any(|&x| x > g0.dominant_amplitude_um), "{:?}", &g0.amplitudes_um[..29]);
        }
    }
}

/// Issue 25: every feedback growth rate and distance to the alarm comes with the structural
/// damping's published range (0.1 % and 2 %, `STRUCTURAL_DAMPING_RANGE`), and the report
/// names the damping it used. The range's rates are those of a prediction with that damping
/// (a second run, to 1e-9), and more damping never grows an order faster.
#[test]
fn growth_rates_come_with_the_damping_range_and_the_report_names_its_damping() {
    use wheel_polygon_core::rotor::model::STRUCTURAL_DAMPING_RANGE;
    let f1 = mode_frequency(&model(), "vertical bending 3").unwrap();
    let v23 = critical_kmh(0.92, f1, 23);
    let wear = WearInput { distance_km: Some(5_000.0), simulation: SimulationInput { speed_kmh: v23, ..WearInput::feedback().simulation }, ..WearInput::feedback().with(|r| r.engine = Engine::Frequency) };
    let r = predict(&model(), &wear).unwrap();
    assert_eq!(r.damping_range, Some([STRUCTURAL_DAMPING_RANGE.0, STRUCTURAL_DAMPING_RANGE.1]));
    assert!(r.damping.contains("structural damping ζ = 0 %") && r.damping.contains("(the paper's: none)") && r.damping.contains("N·s/m"), "{}", r.damping);
    for (z, k) in [(STRUCTURAL_DAMPING_RANGE.0, 0), (STRUCTURAL_DAMPING_RANGE.1, 1)] {
        let damped = predict(&RotorModel { structural_damping_ratio: z, ..model() }, &wear).unwrap();
        assert!(damped.damping.contains(&format!("ζ = {} %", z * 100.0)), "{}", damped.damping);
        for (o, d) in r.order_growth.iter().zip(&damped.order_growth) {
            let range = o.growth_db_per_10000km_damping_range.unwrap();
            assert!((range[k] - d.growth_db_per_10000km).abs() < 1e-9 * (1.0 + d.growth_db_per_10000km.abs()), "order {} at ζ {z}: {} vs {}", o.order, range[k], d.growth_db_per_10000km);
            assert_eq!(o.distance_to_alarm_km_damping_range.unwrap()[k], d.distance_to_alarm_km, "order {}", o.order);
        }
    }
    let o23 = &r.order_growth[22];
    let [lo, hi] = o23.growth_db_per_10000km_damping_range.unwrap();
    eprintln!("order 23 at v_23 = {v23:.2} km/h: {:.2} dB per 10,000 km undamped, {lo:.2} at 0.1 %, {hi:.2} at 2 %", o23.growth_db_per_10000km);
    assert!(o23.growth_db_per_10000km > lo && lo > hi, "{} {lo} {hi}", o23.growth_db_per_10000km);
    assert!(hi < 0.25 * o23.growth_db_per_10000km, "2 % damping leaves order 23 {hi} of {} dB", o23.growth_db_per_10000km);
    // Paper mode has no growth rates, so no range; the damping is still named.
    let p = predict(&model(), &WearInput::paper().with(|r| { r.revolutions = 2; r.settle_revolutions = 1; })).unwrap();
    assert!(p.damping_range.is_none() && p.damping.contains("structural damping"));
}

#[test]
fn growth_over_a_speed_spread_is_the_mean_of_the_growth_at_each_speed() {
    // Issue 25 item 6. Feedback, frequency engine, 920 mm, at the critical speed of
    // order 23: the rate averaged over ±2 km/h (41 speeds, trapezoidal) against a second,
    // finer average made here from 61 separate predictions without a spread (the public
    // API, one speed each): equal within 0.5 % (achieved: 4.107 against 4.107 dB, 1e-4). Order 23's band is far
    // narrower than the spread, so its mean is far below its peak, and nearly the same
    // with the spread's centre 0.5 km/h away (the band stays inside it).
    let f1 = mode_frequency(&model(), "vertical bending 3").unwrap();
    let v23 = critical_kmh(0.92, f1, 23);
    let at = |v: f64, spread: f64| WearInput { distance_km: Some(5_000.0), speed_spread_kmh: spread, simulation: SimulationInput { speed_kmh: v, ..WearInput::feedback().simulation }, ..WearInput::feedback().with(|r| r.engine = Engine::Frequency) };
    let r = predict(&model(), &at(v23, 2.0)).unwrap();
    assert_eq!(r.speed_spread_kmh, Some(2.0));
    assert!(r.notes.iter().any(|n| n.contains("± 2 km/h")), "{:?}", r.notes);
    let spread23 = r.order_growth[22].growth_db_per_10000km_speed_spread.unwrap();
    let n = 61;
    let fine: f64 = (0..n)
        .map(|k| {
            let v = v23 - 2.0 + 4.0 * k as f64 / (n - 1) as f64;
            let g = predict(&model(), &at(v, 0.0)).unwrap().order_growth[22].growth_db_per_10000km;
            g * if k == 0 || k == n - 1 { 0.5 } else { 1.0 } / (n - 1) as f64
        })
        .sum();
    let peak = r.order_growth[22].growth_db_per_10000km;
    eprintln!("order 23 at {v23:.2} km/h: {peak:.2} dB per 10,000 km at the speed, {spread23:.3} over ±2 km/h (41 speeds), {fine:.3} (61 speeds): {:+.2} %", 100.0 * (spread23 - fine) / fine);
    assert!((spread23 - fine).abs() < 0.005 * fine.abs(), "{spread23} against {fine}");
    assert!(spread23 < 0.2 * peak && spread23 > 0.0, "{spread23} of {peak}");
    let shifted = predict(&model(), &at(v23 + 0.5, 2.0)).unwrap().order_growth[22].growth_db_per_10000km_speed_spread.unwrap();
    assert!((shifted - spread23).abs() < 0.05 * spread23, "{shifted} against {spread23}");
    // The distance to the alarm follows the averaged rate.
    let o = &r.order_growth[22];
    let want = (r.alarm_level_db - o.initial_level_db) / spread23 * 10_000.0;
    assert!((o.distance_to_alarm_km_speed_spread.unwrap() - want).abs() < 1e-6 * want, "{:?} against {want}", o.distance_to_alarm_km_speed_spread);
    // No spread, or paper mode: no averaged rates; a spread out of range is refused by name.
    let none = predict(&model(), &at(v23, 0.0)).unwrap();
    assert!(none.speed_spread_kmh.is_none() && none.order_growth.iter().all(|o| o.growth_db_per_10000km_speed_spread.is_none()));
    let paper = predict(&model(), &WearInput { speed_spread_kmh: 2.0, ..WearInput::paper().with(|r| { r.revolutions = 2; r.settle_revolutions = 1; }) }).unwrap();
    assert!(paper.speed_spread_kmh.is_none() && paper.order_growth.is_empty());
    let e = predict(&model(), &at(v23, 25.0)).unwrap_err();
    assert_eq!(e.0[0].field, "speed_spread_kmh");
    assert!(e.0[0].message.contains("between 0 and 20 km/h"), "{}", e.0[0].message);
}

#[test]
fn calibrated_to_the_paper_s_transient_f1_the_feedback_mode_gives_figure_7_s_lobes_at_its_speeds() {
    // Issue 25 item 5. The paper's Figure 7 speeds, 262.2 and 335.0 km/h for 23 and 18
    // lobes on 920 mm wheels, follow its transient value 579.56 Hz (π D f1 / N), not its
    // beam-model 581.6 Hz. Calibrated to the transient value (the wheel-seat sections'
    // diameter tuned so the mode rolling at 300 km/h is 579.56 Hz, to 1e-3 Hz), the
    // feedback mode (frequency engine, 5,000 km) grows 23 and 18 lobes fastest there; the
    // default wheelset (581.6 Hz at standstill, 581.24 Hz rolling) grows other orders at
    // those speeds. Achieved: printed.
    use wheel_polygon_app::files::{calibrate_to, F1Target, PAPER_TRANSIENT_HZ};
    use wheel_polygon_core::rotor::wheelset::HUB_OUTER_DIAMETER_M;
    let m = model();
    let hubs: Vec<String> = m.shaft.iter().enumerate().filter(|(_, s)| s.outer_diameter_m == HUB_OUTER_DIAMETER_M).map(|(i, _)| format!("/shaft/{i}/outer_diameter_m")).collect();
    assert_eq!(hubs.len(), 4, "{hubs:?}");
    let cal = calibrate_to(&m, &hubs, F1Target::PaperTransient, 0.25, 0.32).unwrap();
    assert!((cal.frequency_at_target_hz - PAPER_TRANSIENT_HZ).abs() < 1e-3, "{}", cal.frequency_at_target_hz);
    assert!(cal.target.contains("579.56 Hz rolling on the track at 300 km/h"), "{}", cal.target);
    let run = |model: &RotorModel, v: f64| {
        let w = WearInput { distance_km: Some(5_000.0), speed_spread_kmh: 0.0, simulation: SimulationInput { speed_kmh: v, ..WearInput::feedback().simulation }, ..WearInput::feedback().with(|r| r.engine = Engine::Frequency) };
        let r = predict(model, &w).unwrap();
        let fastest = r.order_growth.iter().filter(|o| o.order >= 10).max_by(|a, b| a.growth_db_per_10000km.total_cmp(&b.growth_db_per_10000km)).unwrap().order;
        (r.dominant_order, fastest)
    };
    let (t23, t18) = (run(&cal.calibration.model, 262.2), run(&cal.calibration.model, 335.0));
    let (d23, d18) = (run(&m, 262.2), run(&m, 335.0));
    eprintln!("hub {:.2} mm, standstill {:.2} Hz, rolling {:.3} Hz: at 262.2 / 335.0 km/h dominant {t23:?} / {t18:?}; the default wheelset {d23:?} / {d18:?}", 1e3 * cal.calibration.value, cal.calibration.frequency_hz, cal.frequency_at_target_hz);
    assert_eq!((t23, t18), ((23, 23), (18, 18)));
    assert!(d23.1 != 23 && d18.1 != 18, "{d23:?} {d18:?}");
    // The paper's modal target is the default wheelset's own calibration.
    let modal = calibrate_to(&m, &hubs, F1Target::PaperModal, 0.25, 0.32).unwrap();
    assert!((modal.calibration.value - HUB_OUTER_DIAMETER_M).abs() < 2e-4, "{}", modal.calibration.value);
}
