//! The wheel–track run on the flexible track of the paper's section 5 (issue 15):
//! the wheel rolls along rails on discrete supports.

use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::track::TrackModel;
use wheel_polygon_core::wheel_rail::{self, Coordinates, RunSettings, SimulationInput};

fn input(duration_s: f64, dt: f64) -> SimulationInput {
    SimulationInput { speed_m_s: 300.0 / 3.6, diameter_m: 0.92, run: RunSettings { duration_s, time_step_s: dt, roughness_max_order: 1, coordinates: Coordinates::Full, ..RunSettings::default() } }
}

use wheel_polygon_app::transient::amplitude_at_hz as amplitude_at;

fn damped() -> TrackModel {
    TrackModel::for_runs()
}

/// The rail under the run made stiff: fasteners of 1e11 N/m, I = 1e-3 m⁴ and A = 2e-2 m²
/// (the validation's ends), its lowest ring mode 2.67 kHz.
fn stiff() -> TrackModel {
    let mut t = damped();
    t.fastener.vertical_stiffness_n_m = 1e11;
    t.rail.second_moment_vertical_m4 = 1e-3;
    t.rail.area_m2 = 2e-2;
    t
}

#[test]
fn on_a_stiff_rail_the_run_is_the_spring_tracks() {
    // Where the two should agree: a rail that barely moves. With the unbalance (0.1 mm)
    // and rough rails (0 dB), 0.2 s at 300 km/h. Achieved: the wheel's vertical motion
    // within 7.1e-4 of the spring track's (rms of the difference over rms), the normal
    // force's deviation from the load within 1.24e-2.
    let model = WheelsetParameters::default().model();
    let mut inp = input(0.2, 2e-5);
    inp.run.eccentricity_m = 1e-4;
    inp.run.rail_roughness_db = Some(0.0);
    let a = wheel_rail::simulate_on_track_with_progress(&model, &inp, &stiff(), 16, &mut |_| {}).unwrap();
    let b = wheel_rail::simulate(&model, &inp).unwrap();
    assert!(a.rail_modes > 0 && b.rail_modes == 0);
    let rel = |x: &[f64], y: &[f64], base: f64| {
        let (mut d, mut s) = (0.0, 0.0);
        for (p, q) in x.iter().zip(y) {
            d += (p - q) * (p - q);
            s += (q - base) * (q - base);
        }
        (d / s).sqrt()
    };
    let dv = rel(&a.vertical_m[0], &b.vertical_m[0], 0.0);
    let df = rel(&a.normal_force_n[0], &b.normal_force_n[0], 70e3);
    eprintln!("stiff rail against the spring track: vertical {dv:.2e}, force {df:.2e}");
    assert!(dv < 1.5e-3 && df < 2.5e-2, "{dv} {df}");
}

#[test]
fn at_low_speed_the_sleeper_passing_force_is_the_quasi_static_one() {
    // At 30 km/h the sleepers pass at 13.3 Hz, far below the rail's bounce on its pads
    // (≈ 116 Hz): the force follows the static deflection of the rail under the wheel,
    // g(x), in series with the contact spring k_R and the wheel's own compliance c_w
    // (the wheelset model with its journals held, both wheels loaded):
    // F(x) = W (1 + k_R (c_w + g(x0))) / (1 + k_R (c_w + g(x))), a second method.
    // Achieved: 90.94 N against 92.16 N at v/s (−1.3 %).
    use wheel_polygon_core::rotor::{assemble, V};
    let model = WheelsetParameters::default().model();
    let track = damped();
    let mut inp = input(1.0, 2e-5);
    inp.speed_m_s = 30.0 / 3.6;
    let run = wheel_rail::simulate_on_track_with_progress(&model, &inp, &track, 16, &mut |_| {}).unwrap();
    let fs = inp.speed_m_s / track.sleeper_spacing_m;
    let simulated = amplitude_at(&run.normal_force_n[0], inp.run.time_step_s, fs);
    let free = WheelsetParameters { track_stiffness_vertical_n_m: 0.0, ..WheelsetParameters::default() }.model();
    let asm = assemble(&free).unwrap();
    let mut f = nalgebra::DVector::zeros(asm.dof());
    f[2 * 4 + V] = 1.0;
    f[12 * 4 + V] = 1.0;
    let cw = asm.stiffness.clone().lu().solve(&f).unwrap()[2 * 4 + V];
    let ring = wheel_polygon_core::track::moving::RailRing::new(&track, 16, inp.run.time_step_s).unwrap();
    let (kr, w) = (20e6, 70e3);
    let g = |x: f64| -ring.static_deflection_m(x, 1.0);
    let n = 400;
    let dx = track.sleeper_spacing_m / n as f64;
    let fx: Vec<f64> = (0..n).map(|k| w * (1.0 + kr * (cw + g(0.0))) / (1.0 + kr * (cw + g(k as f64 * dx)))).collect();
    let quasi = amplitude_at(&fx, dx, 1.0 / track.sleeper_spacing_m);
    eprintln!("30 km/h: sleeper-passing force {simulated:.2} N, quasi-static {quasi:.2} N (c_w {cw:.3e} m/N)");
    assert!((simulated - quasi).abs() / quasi < 0.03, "{simulated} against {quasi}");
}

#[test]
fn the_sleeper_passing_frequency_appears_and_converges() {
    // 300 km/h, smooth wheels and rails: on the flexible track the normal force has a
    // line at v / s = 133.3 Hz (and 2 v / s), none on the spring track. Converged in the
    // time step (2e-5 → 1e-5 s) and in the ring (16 → 32 spans). Achieved: 80.29 N,
    // 80.19 N at 1e-5 s (0.13 %), 80.52 N on 32 spans (0.3 %); 4.6 N at 0.77 v / s (the
    // start's decay).
    let model = WheelsetParameters::default().model();
    let track = damped();
    let fs = 300.0 / 3.6 / track.sleeper_spacing_m;
    let at = |dt: f64, spans: usize| {
        let inp = input(0.3, dt);
        let r = wheel_rail::simulate_on_track_with_progress(&model, &inp, &track, spans, &mut |_| {}).unwrap();
        (amplitude_at(&r.normal_force_n[0], dt, fs), amplitude_at(&r.normal_force_n[0], dt, 0.77 * fs))
    };
    let (base, off) = at(2e-5, 16);
    let (fine, _) = at(1e-5, 16);
    let (long, _) = at(2e-5, 32);
    let spring = wheel_rail::simulate(&model, &input(0.3, 2e-5)).unwrap();
    let none = amplitude_at(&spring.normal_force_n[0], 2e-5, fs);
    eprintln!("v/s line {base:.3} N (off the line {off:.3} N; spring track {none:.2e} N); dt/2 {fine:.3} N; 32 spans {long:.3} N");
    assert!(base > 10.0 * off, "{base} {off}");
    assert!(none < 1e-3 * base);
    assert!((fine - base).abs() / base < 5e-3, "{base} {fine}");
    assert!((long - base).abs() / base < 1e-2, "{base} {long}");
}

#[test]
fn a_run_on_undamped_pads_is_refused_naming_the_field() {
    let model = WheelsetParameters::default().model();
    let e = wheel_rail::simulate_on_track_with_progress(&model, &input(0.01, 2e-5), &TrackModel::default(), 16, &mut |_| {}).unwrap_err();
    assert_eq!(e.0[0].field, "fastener.vertical_damping_n_s_m");
    let e = wheel_rail::simulate_on_track_with_progress(&model, &input(0.01, 2e-5), &damped(), 1, &mut |_| {}).unwrap_err();
    assert_eq!(e.0[0].field, "ring_spans");
}

#[test]
fn with_the_track_file_s_own_contact_the_fit_is_compared_with_that_contact_s_mode() {
    // Issue 25 item 5 (a bug): with a Hertz contact (1.3e9 N/m) in the track file, the
    // `transient --track` report compared its fit with the wheelset's mode on its own
    // 20 MN/m spring (581.24 Hz, ζ 0.083 %). It now takes the constant-frequency mode of one
    // wheelset on that track through that contact, rolling at the run's speed (the coupled
    // modes: 586.26 Hz, ζ 2.17 %). The fit (584.24 Hz, ζ 2.44 %) lies within 0.5 % of it in
    // frequency and 25 % in damping; against the old reference its damping was 33 times
    // off. With the model's own spring the reference is the wheelset's on-track mode.
    use wheel_polygon_app::track::{coupled_modes, CoupledModesInput};
    use wheel_polygon_app::transient::{transient_report_on_track, SimulationInput as Run};
    let model = WheelsetParameters::default().model();
    let mut hertz = damped();
    hertz.contact_vertical_stiffness_n_m = Some(1.3e9);
    let run = Run::transient_run();
    let r = transient_report_on_track(&model, &run, &hertz, &mut |_| {}).unwrap();
    let c = r.constant_frequency.unwrap();
    let one = TrackModel { wheelsets: 1, ..hertz.clone() };
    let coupled = coupled_modes(&model, &one, &CoupledModesInput { speed_kmh: Some(300.0), count: 12, ..CoupledModesInput::default() }).unwrap();
    let m = coupled.modes.iter().find(|m| (m.damped_frequency_hz - c.on_track_mode_hz).abs() < 1e-9).expect("the reference is a coupled mode");
    assert!(m.label.contains("wheelset vertical bending 3"), "{}", m.label);
    assert!((m.damping_ratio - c.on_track_damping_ratio).abs() < 1e-12);
    assert!(c.on_track_mode_hz > 584.0 && c.on_track_damping_ratio > 0.01, "{c:?}");
    let (fit, zeta) = (c.response_fit_hz.unwrap(), c.response_fit_damping_ratio.unwrap());
    eprintln!("Hertz contact: reference {:.2} Hz ζ {:.2} %, fit {fit:.2} Hz ζ {:.2} %", c.on_track_mode_hz, 100.0 * c.on_track_damping_ratio, 100.0 * zeta);
    assert!((fit - c.on_track_mode_hz).abs() < 0.005 * c.on_track_mode_hz, "{fit} against {}", c.on_track_mode_hz);
    assert!((zeta - c.on_track_damping_ratio).abs() < 0.25 * c.on_track_damping_ratio, "{zeta} against {}", c.on_track_damping_ratio);
    assert!(r.peaks.iter().any(|p| p.name.contains("through the track file's contact")), "{:?}", r.peaks.iter().map(|p| &p.name).collect::<Vec<_>>());
    // The model's own spring: the wheelset's on-track mode, as before.
    let own = transient_report_on_track(&model, &Run { run: RunSettings { duration_s: 0.2, ..run.run.clone() }, ..run.clone() }, &damped(), &mut |_| {}).unwrap();
    assert!((own.constant_frequency.unwrap().on_track_mode_hz - 581.2389).abs() < 1e-3);
}
