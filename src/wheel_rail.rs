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

use std::f64::consts::PI;

use nalgebra::{Complex, DVector};
use serde::{Deserialize, Serialize};

use crate::contact::CreepLaw;
use crate::limits::{InputError, InputErrors, DIAMETER_MM, SPEED_KMH};
use crate::rotor::{assemble, RotorModel, U, V};
use crate::transient::{harmonic_response, Integrator, Newmark};
use crate::units::{kmh_to_m_s, mm_to_m};

/// Everything a run needs besides the model. Defaults: docs/transient.md.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationInput {
    pub speed_kmh: f64,
    pub diameter_mm: f64,
    pub duration_s: f64,
    pub time_step_s: f64,
    /// Mass eccentricity of every wheel disk, m (replaces the model's values).
    pub eccentricity_m: f64,
    /// Static load on each wheel, N.
    pub wheel_load_n: f64,
    /// Mean traction creepage (0 for coasting).
    pub traction_creepage: f64,
    /// Level of the wheels' initial roughness per order, dB re 1 µm (rms); None: smooth.
    pub roughness_level_db: Option<f64>,
    /// Highest order of that roughness.
    pub roughness_max_order: u32,
    /// Rms of the rails' random roughness, dB re 1 µm; None: smooth rails. A
    /// continuous spectrum of wavelengths (RAIL_WAVELENGTHS_M), so it excites every
    /// frequency, not only whole multiples of the rotation frequency.
    pub rail_roughness_db: Option<f64>,
    pub seed: u64,
    pub creep: CreepLaw,
}

impl Default for SimulationInput {
    fn default() -> Self {
        Self {
            speed_kmh: 300.0,
            diameter_mm: 920.0,
            duration_s: 0.5,
            time_step_s: 2e-5,
            eccentricity_m: 0.0,
            wheel_load_n: 70e3,
            traction_creepage: 0.0,
            roughness_level_db: None,
            roughness_max_order: 60,
            rail_roughness_db: None,
            seed: 1,
            creep: CreepLaw::paper(),
        }
    }
}

/// A wheel's radius deviation around its circumference: Σ A_n cos(n θ + φ_n).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Roughness {
    pub amplitudes_m: Vec<f64>,
    pub phases_rad: Vec<f64>,
}

impl Roughness {
    /// Orders 1 … max_order at one level (dB re 1 µm, rms) with seeded random phases.
    pub fn seeded(level_db: f64, max_order: u32, seed: u64) -> Self {
        let a = 1e-6 * 10f64.powf(level_db / 20.0) * std::f64::consts::SQRT_2;
        let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        Self { amplitudes_m: vec![a; max_order as usize], phases_rad: (0..max_order).map(|_| 2.0 * PI * next()).collect() }
    }

    pub fn at(&self, theta: f64) -> f64 {
        self.amplitudes_m.iter().zip(&self.phases_rad).enumerate().map(|(i, (a, p))| a * ((i + 1) as f64 * theta + p).cos()).sum()
    }
}

/// Wavelength range of the rails' random roughness, m (log-uniform components).
pub const RAIL_WAVELENGTHS_M: (f64, f64) = (0.01, 1.0);
/// Components of the rails' random roughness.
pub const RAIL_COMPONENTS: usize = 400;

/// A rail's random roughness along the track: Σ A cos(k_j x + φ_j) with
/// log-uniform wavelengths and seeded random phases, total rms at the given level.
#[derive(Debug, Clone, PartialEq)]
pub struct RailRoughness {
    amplitude_m: f64,
    wavenumbers: Vec<f64>,
    phases: Vec<f64>,
}

impl RailRoughness {
    pub fn seeded(level_db: f64, seed: u64) -> Self {
        let rms = 1e-6 * 10f64.powf(level_db / 20.0);
        let mut s = seed.wrapping_mul(0xD1B5_4A32_D192_ED03) | 1;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let (l0, l1) = RAIL_WAVELENGTHS_M;
        let mut wavenumbers = Vec::with_capacity(RAIL_COMPONENTS);
        let mut phases = Vec::with_capacity(RAIL_COMPONENTS);
        for _ in 0..RAIL_COMPONENTS {
            let lambda = l0 * (l1 / l0).powf(next());
            wavenumbers.push(2.0 * PI / lambda);
            phases.push(2.0 * PI * next());
        }
        // N components of amplitude A have rms A √(N/2).
        Self { amplitude_m: rms / (RAIL_COMPONENTS as f64 / 2.0).sqrt(), wavenumbers, phases }
    }

    pub fn at(&self, x_m: f64) -> f64 {
        self.amplitude_m * self.wavenumbers.iter().zip(&self.phases).map(|(k, p)| (k * x_m + p).cos()).sum::<f64>()
    }
}

/// Histories at the contact wheels, one sample per step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationResult {
    pub rotation_frequency_hz: f64,
    pub spin_rad_s: f64,
    pub time_step_s: f64,
    pub wheel_nodes: Vec<usize>,
    /// [wheel][step], m.
    pub vertical_m: Vec<Vec<f64>>,
    pub longitudinal_m: Vec<Vec<f64>>,
    /// [wheel][step], N.
    pub normal_force_n: Vec<Vec<f64>>,
    pub creep_force_n: Vec<Vec<f64>>,
    /// Creepage ξ per wheel and step.
    pub creepage: Vec<Vec<f64>>,
    /// Steps in which a wheel left the rail (F_z clipped to 0), per wheel.
    pub contact_losses: Vec<usize>,
}

fn bad(field: &str, msg: String) -> InputErrors {
    InputError::new(field, msg).into()
}

/// Runs the transient simulation.
pub fn simulate(model: &RotorModel, input: &SimulationInput) -> Result<SimulationResult, InputErrors> {
    SPEED_KMH.check("speed_kmh", input.speed_kmh)?;
    DIAMETER_MM.check("diameter_mm", input.diameter_mm)?;
    if !(input.duration_s.is_finite() && input.duration_s > 0.0 && input.duration_s <= 20.0) {
        return Err(bad("duration_s", format!("duration must be above 0 and at most 20 s, got {}", input.duration_s)));
    }
    if !(input.time_step_s.is_finite() && input.time_step_s >= 1e-7 && input.time_step_s <= 1e-3) {
        return Err(bad("time_step_s", format!("time step must be between 1e-7 and 1e-3 s, got {}", input.time_step_s)));
    }
    let steps = (input.duration_s / input.time_step_s).round() as usize;
    if steps > 2_000_000 {
        return Err(bad("duration_s", format!("{steps} time steps is more than the 2000000 allowed: shorten the run or lengthen the step")));
    }
    if !(input.eccentricity_m.is_finite() && (0.0..=0.01).contains(&input.eccentricity_m)) {
        return Err(bad("eccentricity_m", format!("eccentricity must be between 0 and 10 mm, got {} m", input.eccentricity_m)));
    }
    if !(input.wheel_load_n.is_finite() && input.wheel_load_n > 0.0 && input.wheel_load_n <= 5e5) {
        return Err(bad("wheel_load_n", format!("wheel load must be above 0 and at most 500 kN, got {} N", input.wheel_load_n)));
    }
    if !(input.traction_creepage.is_finite() && input.traction_creepage.abs() <= 0.1) {
        return Err(bad("traction_creepage", format!("traction creepage must be within ±0.1, got {}", input.traction_creepage)));
    }
    model.validate()?;
    // Contacts: nodes with a wheel disk and a support; the support's vertical
    // spring becomes the contact spring k_R.
    let mut m = model.clone();
    let mut contacts: Vec<(usize, f64, f64)> = Vec::new(); // (node, k_R, disk mass)
    for s in m.supports.iter_mut() {
        if let Some(d) = model.disks.iter().find(|d| d.node == s.node) {
            if s.stiffness_vertical_n_m > 0.0 {
                contacts.push((s.node, s.stiffness_vertical_n_m, d.mass_kg));
                s.stiffness_vertical_n_m = 0.0;
            }
        }
    }
    if contacts.is_empty() {
        return Err(bad("model", "the model has no wheel on a track support (a disk and a support at one node)".into()));
    }
    let asm = assemble(&m)?;
    let v = kmh_to_m_s(input.speed_kmh);
    let radius = 0.5 * mm_to_m(input.diameter_mm);
    let omega = v / radius;
    let d = &asm.damping + &asm.gyroscopic * omega;
    let integ = Integrator::new(&asm.mass, &d, &asm.stiffness, Newmark::average_acceleration(input.time_step_s))?;
    let rough = input.roughness_level_db.map(|l| Roughness::seeded(l, input.roughness_max_order, input.seed));
    let rails: Option<Vec<RailRoughness>> = input
        .rail_roughness_db
        .map(|l| (0..contacts.len()).map(|w| RailRoughness::seeded(l, input.seed.wrapping_add(1000 + w as u64))).collect());
    let n = asm.dof();
    let nw = contacts.len();
    let mut out = SimulationResult {
        rotation_frequency_hz: omega / (2.0 * PI),
        spin_rad_s: omega,
        time_step_s: input.time_step_s,
        wheel_nodes: contacts.iter().map(|c| c.0).collect(),
        vertical_m: vec![Vec::with_capacity(steps + 1); nw],
        longitudinal_m: vec![Vec::with_capacity(steps + 1); nw],
        normal_force_n: vec![Vec::with_capacity(steps + 1); nw],
        creep_force_n: vec![Vec::with_capacity(steps + 1); nw],
        creepage: vec![Vec::with_capacity(steps + 1); nw],
        contact_losses: vec![0; nw],
    };
    // Start from the steady unbalance response (the wheelset has been turning for a
    // long time), so the run's transient comes from the track, not from switching the
    // unbalance on. It is solved with the contact springs in K, as they act in contact.
    let e = input.eccentricity_m;
    let (q0, v0) = if e > 0.0 {
        let full = assemble(model)?;
        let mut fu = DVector::from_element(n, Complex::new(0.0, 0.0));
        for &(node, _, mass) in &contacts {
            let fe = mass * e * omega * omega;
            fu[node * 4 + U] = Complex::new(fe, 0.0);
            fu[node * 4 + V] = Complex::new(0.0, -fe);
        }
        let x = harmonic_response(&full.mass, &(&full.damping + &full.gyroscopic * omega), &full.stiffness, omega, &fu)?;
        (x.map(|z| z.re), x.map(|z| -omega * z.im))
    } else {
        (DVector::zeros(n), DVector::zeros(n))
    };
    let mut losses = vec![0usize; nw];
    let (mut hist_fz, mut hist_fx, mut hist_xi) = (out.normal_force_n.clone(), out.creep_force_n.clone(), out.creepage.clone());
    integ.run(
        q0,
        v0,
        steps,
        |t, q, qd, f| {
            f.fill(0.0);
            let theta = omega * t;
            for (w, &(node, k_r, mass)) in contacts.iter().enumerate() {
                let (iu, iv) = (node * 4 + U, node * 4 + V);
                // Unbalance rotating with the wheel.
                let fe = mass * e * omega * omega;
                f[iu] += fe * theta.cos();
                f[iv] += fe * theta.sin();
                // Wheel load and the contact spring; the contact point's angle on the
                // wheel runs backwards as the wheel turns.
                let r = rough.as_ref().map(|rg| rg.at(-theta)).unwrap_or(0.0)
                    + rails.as_ref().map(|rl| rl[w].at(v * t)).unwrap_or(0.0);
                let f_st = input.wheel_load_n / k_r;
                let fz = (k_r * (f_st - q[iv] + r)).max(0.0);
                if fz == 0.0 {
                    losses[w] += 1;
                }
                f[iv] += fz - input.wheel_load_n;
                let xi = input.traction_creepage + qd[iu] / v;
                let fx = input.creep.force_n(xi, fz);
                f[iu] += fx;
                // Recorded as applied (the contact uses the state of the step before).
                hist_fz[w].push(fz);
                hist_fx[w].push(fx);
                hist_xi[w].push(xi);
            }
        },
        |s| {
            for (w, &(node, _, _)) in contacts.iter().enumerate() {
                out.vertical_m[w].push(s.displacement[node * 4 + V]);
                out.longitudinal_m[w].push(s.displacement[node * 4 + U]);
            }
        },
    )?;
    out.contact_losses = losses;
    (out.normal_force_n, out.creep_force_n, out.creepage) = (hist_fz, hist_fx, hist_xi);
    Ok(out)
}

/// A spectral peak with its name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedPeak {
    pub frequency_hz: f64,
    pub amplitude_m: f64,
    pub name: String,
}

/// The command line's `transient` answer: the named peaks of the left wheel's
/// vertical displacement, contact losses, and the histories as CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransientReport {
    pub rotation_frequency_hz: f64,
    pub time_step_s: f64,
    pub steps: usize,
    pub peaks: Vec<NamedPeak>,
    pub contact_losses: usize,
    pub csv: String,
}

/// Runs the simulation and names the peaks of the first wheel's vertical
/// displacement: the rotation frequency f2, and the constant frequency (the
/// largest peak within ±10 % of the model's "vertical bending 3" mode, or the
/// largest above 5 f2 when the model has no such mode).
pub fn transient_report(model: &RotorModel, input: &SimulationInput) -> Result<TransientReport, InputErrors> {
    let r = simulate(model, input)?;
    let s = crate::spectrum::amplitude_spectrum(&r.vertical_m[0], r.time_step_s)?;
    let f2 = r.rotation_frequency_hz;
    let mut peaks = Vec::new();
    if let Some(p) = crate::spectrum::peak_between(&s, 0.8 * f2, 1.2 * f2) {
        peaks.push(NamedPeak { frequency_hz: p.frequency_hz, amplitude_m: p.amplitude, name: "rotation frequency f2".into() });
    }
    let mode = crate::calibration::mode_frequency(model, "vertical bending 3").ok();
    let (lo, hi, name) = match mode {
        Some(f) => (0.9 * f, 1.1 * f, format!("constant frequency (vertical bending 3, {f:.1} Hz at standstill)")),
        None => (5.0 * f2, 0.45 / r.time_step_s, "largest high-frequency peak".to_string()),
    };
    if let Some(p) = crate::spectrum::peak_between(&s, lo, hi) {
        peaks.push(NamedPeak { frequency_hz: p.frequency_hz, amplitude_m: p.amplitude, name });
    }
    let mut csv = String::from("time_s");
    for (w, node) in r.wheel_nodes.iter().enumerate() {
        csv.push_str(&format!(",wheel{w}_node{node}_vertical_m,wheel{w}_longitudinal_m,wheel{w}_normal_force_n,wheel{w}_creep_force_n"));
    }
    csv.push('\n');
    for k in 0..r.vertical_m[0].len() {
        csv.push_str(&format!("{:.6e}", k as f64 * r.time_step_s));
        for w in 0..r.wheel_nodes.len() {
            csv.push_str(&format!(
                ",{:.6e},{:.6e},{:.6e},{:.6e}",
                r.vertical_m[w][k], r.longitudinal_m[w][k], r.normal_force_n[w][k], r.creep_force_n[w][k]
            ));
        }
        csv.push('\n');
    }
    Ok(TransientReport {
        rotation_frequency_hz: f2,
        time_step_s: r.time_step_s,
        steps: r.vertical_m[0].len() - 1,
        peaks,
        contact_losses: r.contact_losses.iter().sum(),
        csv,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::wheelset::WheelsetParameters;

    #[test]
    fn at_rest_on_a_smooth_track_nothing_moves() {
        // Static load balanced by the precompression: the wheels stay at 0.
        let m = WheelsetParameters::default().model();
        let r = simulate(&m, &SimulationInput { duration_s: 0.01, ..Default::default() }).unwrap();
        assert!(r.vertical_m[0].iter().all(|x| x.abs() < 1e-12));
        assert!(r.normal_force_n[0].iter().all(|f| (f - 70e3).abs() < 1e-6));
        assert_eq!(r.contact_losses, vec![0, 0]);
    }

    #[test]
    fn inputs_are_checked() {
        let m = WheelsetParameters::default().model();
        for bad in [
            SimulationInput { speed_kmh: f64::NAN, ..Default::default() },
            SimulationInput { time_step_s: 0.0, ..Default::default() },
            SimulationInput { duration_s: 1e9, ..Default::default() },
            SimulationInput { eccentricity_m: -1.0, ..Default::default() },
            SimulationInput { duration_s: 20.0, time_step_s: 1e-7, ..Default::default() },
        ] {
            assert!(simulate(&m, &bad).is_err());
        }
    }
}
