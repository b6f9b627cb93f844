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

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::wheel_rail::contact::CreepLaw;
use crate::error::{Error, Errors};
use crate::limits::{number_text, DIAMETER_MM, SPEED_KMH};
use crate::rotor::{assemble, RotorModel, U, V};
use crate::wheel_rail::newmark::{harmonic_response, Integrator, Newmark};
use crate::units::{kmh_to_m_s, mm_to_m};

/// Everything a run needs besides the model, in SI. The application's
/// `app::transient::SimulationInput` is the same run in the units people type
/// (km/h, mm), with the defaults of docs/transient.md, and converts to this.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationInput {
    /// Train speed, m/s.
    pub speed_m_s: f64,
    /// Wheel rolling-circle diameter, m.
    pub diameter_m: f64,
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
    pub start: Start,
    pub coordinates: Coordinates,
}

/// Uniform numbers in [0, 1) from a seed: Marsaglia's xorshift64 (13, 7, 17),
/// the top 53 bits. Reproducible on every platform, which is all the roughness needs.
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed | 1;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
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
        let mut next = uniform(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        Self { amplitudes_m: vec![a; max_order as usize], phases_rad: (0..max_order).map(|_| 2.0 * PI * next()).collect() }
    }

    pub fn at(&self, theta: f64) -> f64 {
        self.amplitudes_m.iter().zip(&self.phases_rad).enumerate().map(|(i, (a, p))| a * ((i + 1) as f64 * theta + p).cos()).sum()
    }
}

/// Wavelength range of the rails' random roughness, m.
pub const RAIL_WAVELENGTHS_M: (f64, f64) = (0.01, 1.0);
/// Shortest period of the rails' roughness, samples: a run shorter than this rolls
/// over the first part of a rail this long.
pub const RAIL_MIN_PERIOD_SAMPLES: usize = 1024;

/// A rail's random roughness along the track, periodic over L = M Δx (M samples Δx
/// apart): one cosine A_j cos(2π j x / L + φ_j) at EVERY wavenumber 2π j / L whose
/// wavelength lies in [`RAIL_WAVELENGTHS_M`] (and below the sampling's Nyquist limit),
/// A_j² ∝ 1/j (equal power in equal wavelength ratios, the spectrum the 400 log-uniform
/// components of the former roughness had on average), seeded random phases, total rms
/// at the given level. A run whose duration is the period sees a line at every bin of
/// its spectrum (resolution 1/T), so the response is broadband at that resolution and a
/// mode is not read off the nearest line (docs/transient.md).
///
/// Generated once by one real FFT (a discrete Hartley transform of the lines, [`Self::seeded`])
/// and read per time step by index: O(1) a step.
#[derive(Debug, Clone, PartialEq)]
pub struct RailRoughness {
    /// One period, m, at x = n Δx.
    samples_m: Vec<f64>,
    dx_m: f64,
    /// The first line's index j (lines j0, j0 + 1, …).
    first_line: usize,
    amplitudes_m: Vec<f64>,
    phases: Vec<f64>,
}

impl RailRoughness {
    /// `period_samples` samples (at least 3) `dx_m` apart; the level in dB re 1 µm (rms).
    pub fn seeded(level_db: f64, seed: u64, period_samples: usize, dx_m: f64) -> Self {
        let m = period_samples.max(3);
        let rms = 1e-6 * 10f64.powf(level_db / 20.0);
        let period = m as f64 * dx_m;
        let (l0, l1) = RAIL_WAVELENGTHS_M;
        let nyquist = (m - 1) / 2;
        let j0 = ((period / l1 - 1e-9).ceil().max(1.0) as usize).min(nyquist);
        let j1 = ((period / l0 + 1e-9).floor() as usize).clamp(j0, nyquist);
        let total: f64 = (j0..=j1).map(|j| 1.0 / j as f64).sum();
        // Σ A_j² / 2 = rms².
        let amplitudes_m: Vec<f64> = (j0..=j1).map(|j| rms * (2.0 / (j as f64 * total)).sqrt()).collect();
        let mut next = uniform(seed.wrapping_mul(0xD1B5_4A32_D192_ED03));
        let phases: Vec<f64> = (j0..=j1).map(|_| 2.0 * PI * next()).collect();
        // x_n = Σ_j a_j cos(2π j n / M) + b_j sin(2π j n / M), a = A cos φ, b = −A sin φ, is
        // the Hartley transform Σ_k h_k cas(2π k n / M) of h_j = (a + b)/2, h_(M−j) = (a − b)/2;
        // from the forward real FFT X of h: x_n = Re X_n − Im X_n (n ≤ M/2), and
        // Re X_(M−n) + Im X_(M−n) above (X_n = conj X_(M−n)).
        let mut h = vec![0.0; m];
        for (i, (a, p)) in amplitudes_m.iter().zip(&phases).enumerate() {
            let j = j0 + i;
            let (ca, cb) = (a * p.cos(), -a * p.sin());
            h[j] = 0.5 * (ca + cb);
            h[m - j] = 0.5 * (ca - cb);
        }
        let x = crate::fft::RealFft::new(m).forward(&h);
        let samples_m = (0..m).map(|n| if n <= m / 2 { x[n].re - x[n].im } else { x[m - n].re + x[m - n].im }).collect();
        Self { samples_m, dx_m, first_line: j0, amplitudes_m, phases }
    }

    /// The period L, m.
    pub fn period_m(&self) -> f64 {
        self.samples_m.len() as f64 * self.dx_m
    }

    /// Samples in one period.
    pub fn period_samples(&self) -> usize {
        self.samples_m.len()
    }

    /// The roughness at sample n (x = n Δx, periodic), m.
    pub fn sample(&self, n: usize) -> f64 {
        self.samples_m[n % self.samples_m.len()]
    }

    /// The sum of the lines at any x, m (the samples' second method).
    pub fn at(&self, x_m: f64) -> f64 {
        let k = 2.0 * PI / self.period_m();
        self.amplitudes_m.iter().zip(&self.phases).enumerate().map(|(i, (a, p))| a * (k * (self.first_line + i) as f64 * x_m + p).cos()).sum()
    }

    /// Line j's complex amplitude A_j e^(iφ_j) (zero outside the band), m: the
    /// roughness is Re Σ_j A_j e^(iφ_j) e^(2πi j x / L).
    pub fn line(&self, j: usize) -> Complex<f64> {
        match j.checked_sub(self.first_line).filter(|&i| i < self.amplitudes_m.len()) {
            Some(i) => Complex::from_polar(self.amplitudes_m[i], self.phases[i]),
            None => Complex::new(0.0, 0.0),
        }
    }

    /// The lines' wavenumbers 2π j / L, rad/m.
    pub fn wavenumbers(&self) -> Vec<f64> {
        let k = 2.0 * PI / self.period_m();
        (0..self.amplitudes_m.len()).map(|i| k * (self.first_line + i) as f64).collect()
    }
}

/// The rails of a run (None on smooth rails): one [`RailRoughness`] per wheel on the
/// track (`wheels`), seeds `seed + 1000 + wheel`, periodic over the run's duration (at
/// least [`RAIL_MIN_PERIOD_SAMPLES`] time steps), sampled at the distance of one time step.
pub fn rails_of(input: &SimulationInput, wheels: usize) -> Option<Vec<RailRoughness>> {
    let period = ((input.duration_s / input.time_step_s).round() as usize).max(RAIL_MIN_PERIOD_SAMPLES);
    let dx = input.speed_m_s * input.time_step_s;
    input
        .rail_roughness_db
        .map(|l| (0..wheels).map(|w| RailRoughness::seeded(l, input.seed.wrapping_add(1000 + w as u64), period, dx)).collect())
}

/// A resonance identified from a run's response ([`identify_resonance`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Resonance {
    /// The pole's damped frequency, Hz (the run's stiffness is prewarped,
    /// `newmark::prewarped_stiffness`, so the integrated pole is the model's).
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// Spectrum bins fitted.
    pub bins: usize,
}

/// The narrowest half-band [`identify_resonance`] is given by the application, Hz;
/// wider than four times this it fits two poles.
pub const FIT_MIN_HALF_BAND_HZ: f64 = 4.0;

/// Sanathanan–Koerner re-weightings of [`identify_resonance`]'s fit.
const SK_ITERATIONS: usize = 6;
/// Degrees by which the numerator of the start's free decay in [`identify_resonance`]
/// exceeds the poles': the modes outside the band ring down from t = 0 too, and their
/// decay across the band is not the band's pole shape (with 0, a 1 s run with brake
/// discs fitted 0.24 Hz high; with 2, 0.04 Hz; docs/transient.md). Used when the band
/// has at least twice as many bins as unknowns.
const EXTRA_FREE: usize = 2;

/// The resonance near `guess_hz` (as the physical model has it) in a run's response
/// `response` (one sample per step from t = 0, at least one rail period long): a
/// single-pole fit of its DFT over the first period M of the rails (rectangular window,
/// so the periodic forced part is exactly H(f_j) R(f_j) at every bin, no leakage) with
/// the rails' known lines as inputs:
///
///   Y_j (γ + i (f_j − f_d)) = Σ_w (g_w + h_w δ_j) R_w,j + a + b δ_j,  δ_j = f_j − f_c,
///
/// linear least squares in the complex unknowns σ = γ + i (f_c − f_d), g, h, a, b over
/// the bins within `half_band_hz` (at least ±6 bins) of the guess (the free term a + b δ
/// is in fact of degree P + EXTRA_FREE in δ for P poles). a + b δ take up the
/// start's free decay (exactly a / (γ + i(f − f_d)) over a whole period) and what
/// leaks from lines off the bins (the unbalance, the wheels' orders); g, h a slowly
/// varying background. The integrator is Newmark's average acceleration on a
/// prewarped stiffness (`newmark::prewarped_stiffness`): its modes ring at the
/// model's frequencies, so the fitted f_d needs no mapping back. None on smooth rails
/// with nothing ringing, when the run is shorter than a period, or when the fit's pole falls outside the band.
pub fn identify_resonance(input: &SimulationInput, wheels: usize, response: &[f64], guess_hz: f64, half_band_hz: f64) -> Option<Resonance> {
    let dt = input.time_step_s;
    let rails = rails_of(input, wheels);
    let m = ((input.duration_s / dt).round() as usize).max(RAIL_MIN_PERIOD_SAMPLES);
    if response.len() < m || !(guess_hz.is_finite() && guess_hz > 0.0 && guess_hz < 0.45 / dt) {
        return None;
    }
    let df = 1.0 / (m as f64 * dt);
    let fc = guess_hz;
    let half = half_band_hz.max(6.0 * df);
    let (j0, j1) = (((fc - half) / df).floor().max(1.0) as usize, ((fc + half) / df).ceil() as usize);
    if j1 >= m / 2 {
        return None;
    }
    let y = crate::fft::RealFft::new(m).forward(&response[..m]);
    let inputs: Vec<&RailRoughness> = rails.as_ref().map(|r| r.iter().collect()).unwrap_or_default();
    // Poles fitted: one, or two when the band is wide (a mode wider than the default
    // band has, on a wheelset with brake discs, its partner of the pair inside it).
    let poles = if half > 4.0 * FIT_MIN_HALF_BAND_HZ { 2 } else { 1 };
    let rows = j1 - j0 + 1;
    // The free decay's extra terms only where the bins outnumber the unknowns twice over
    // (a 0.2 s run has 13 bins across its band: there they would fit the noise).
    let base = poles + (poles + 1) * inputs.len() + poles + 1;
    let free_terms = if rows >= 2 * (base + EXTRA_FREE) { poles + 1 + EXTRA_FREE } else { poles + 1 };
    let unknowns = base - (poles + 1) + free_terms;
    if rows < unknowns + 2 {
        return None;
    }
    type C = Complex<f64>;
    // In s = i δ / half: Σ_(k<P) p_k s^k Y_j − N(s) = −s^P Y_j, N of degree P in s per input.
    let mut a = DMatrix::<C>::zeros(rows, unknowns);
    let mut rhs = DVector::<C>::zeros(rows);
    for (r, j) in (j0..=j1).enumerate() {
        let sv = C::new(0.0, (j as f64 * df - fc) / half);
        let pow = |k: usize| sv.powu(k as u32);
        let mut c = 0;
        for k in 0..poles {
            a[(r, c)] = y[j] * pow(k);
            c += 1;
        }
        for rail in &inputs {
            let line = rail.line(j);
            for k in 0..=poles {
                a[(r, c)] = -line * pow(k);
                c += 1;
            }
        }
        for k in 0..free_terms {
            a[(r, c)] = -pow(k);
            c += 1;
        }
        rhs[r] = -pow(poles) * y[j];
    }
    // Levy's linearised fit weighs each bin by |D(s_j)|, the denominator, which biases
    // the poles when two modes overlap; Sanathanan–Koerner iterations (IEEE Trans.
    // Automatic Control 8, 1963) divide each row by the last |D(s_j)| so that the
    // weights tend to one on the true residual.
    let svals: Vec<C> = (j0..=j1).map(|j| C::new(0.0, (j as f64 * df - fc) / half)).collect();
    let mut weights = vec![1.0; rows];
    let mut p: Vec<C> = Vec::new();
    for _ in 0..SK_ITERATIONS {
        let mut aw = a.clone();
        let mut bw = rhs.clone();
        for (r, w) in weights.iter().enumerate() {
            aw.row_mut(r).scale_mut(*w);
            bw[r] *= *w;
        }
        // Columns scaled to unit norm, for the conditioning.
        let scale: Vec<f64> = (0..unknowns).map(|c| aw.column(c).norm().max(1e-300)).collect();
        for (c, sc) in scale.iter().enumerate() {
            aw.column_mut(c).unscale_mut(*sc);
        }
        // Least squares by the normal equations (the columns are scaled to unit norm, so
        // AᴴA is well conditioned enough for the fit; a complex SVD would add some 8 kB
        // to the page's module for no gain in the fitted frequency).
        let ah = aw.adjoint();
        let x = (&ah * &aw).lu().solve(&(&ah * &bw))?;
        p = (0..poles).map(|k| x[k] / scale[k]).collect();
        let d: Vec<f64> = svals.iter().map(|sv| (sv.powu(poles as u32) + p.iter().enumerate().map(|(k, pk)| pk * sv.powu(k as u32)).sum::<C>()).norm()).collect();
        let top = d.iter().cloned().fold(0.0, f64::max);
        if !(top > 0.0) || d.iter().any(|x| !x.is_finite()) {
            break;
        }
        weights = d.iter().map(|x| top / x.max(1e-12 * top)).collect();
    }
    let roots: Vec<C> = if poles == 1 {
        vec![-p[0]]
    } else {
        let d = (p[1] * p[1] - p[0] * 4.0).sqrt();
        vec![(-p[1] + d) * 0.5, (-p[1] - d) * 0.5]
    };
    // δ = −i s half: the pole's f_d = f_c + Re δ and γ = Im δ (> 0 for a decaying mode);
    // the one nearest the guess.
    let (fd, gamma) = roots
        .iter()
        .map(|s| {
            let delta = C::new(0.0, -half) * s;
            (fc + delta.re, delta.im)
        })
        .filter(|&(fd, g)| g > 0.0 && fd.is_finite() && (fd - fc).abs() <= half)
        .min_by(|a, b| (a.0 - fc).abs().total_cmp(&(b.0 - fc).abs()))?;
    // ζ = γ / |pole|.
    Some(Resonance { frequency_hz: fd, damping_ratio: gamma / (gamma * gamma + fd * fd).sqrt(), bins: rows })
}

/// How the wheel–track run begins.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// From the steady unbalance response: the wheelset has been turning for a while.
    #[default]
    SteadyUnbalance,
    /// From rest and undeflected, the wheel loads and the unbalance switched on at
    /// t = 0, as the paper's transient analysis does: the start rings every mode.
    Rest,
}

/// Which coordinates the run integrates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Coordinates {
    /// Every degree of freedom of the model.
    Full,
    /// The standstill modes (with the track springs in place) up to a frequency:
    /// the fast path, validated against `Full` in tests/wheel_track_reduced.rs.
    Modal { max_frequency_hz: f64 },
}

impl Default for Coordinates {
    fn default() -> Self {
        Coordinates::Modal { max_frequency_hz: DEFAULT_MODAL_CUTOFF_HZ }
    }
}

/// Highest standstill mode kept by default in the modal coordinates, Hz: five
/// times the constant frequency, so the wheels' static flexibility is kept too.
pub const DEFAULT_MODAL_CUTOFF_HZ: f64 = 3000.0;

/// Histories at the contact wheels, one sample per step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationResult {
    pub rotation_frequency_hz: f64,
    pub spin_rad_s: f64,
    pub time_step_s: f64,
    pub wheel_nodes: Vec<usize>,
    /// `[wheel][step]`, m.
    pub vertical_m: Vec<Vec<f64>>,
    pub longitudinal_m: Vec<Vec<f64>>,
    /// `[wheel][step]`, N.
    pub normal_force_n: Vec<Vec<f64>>,
    pub creep_force_n: Vec<Vec<f64>>,
    /// Creepage ξ per wheel and step.
    pub creepage: Vec<Vec<f64>>,
    /// Steps in which a wheel left the rail (F_z clipped to 0), per wheel.
    pub contact_losses: Vec<usize>,
    /// Degrees of freedom integrated (modes kept, or the model's DOFs).
    pub coordinates: usize,
    /// Rail modes under each wheel on the flexible track (0 on the spring track).
    pub rail_modes: usize,
}

fn bad(field: &str, msg: String) -> Errors {
    Error::new(field, msg).into()
}

/// Checks the parts of the input that every run needs.
pub fn check_input(input: &SimulationInput) -> Result<(), Errors> {
    check_rolling(input)?;
    check_run(input)
}

/// Checks the speed and the diameter, in SI, against the application's limits
/// converted (so whatever passes those in km/h and mm passes here). The
/// application checks them first, in its units and with its field names.
pub fn check_rolling(input: &SimulationInput) -> Result<(), Errors> {
    let v_max = kmh_to_m_s(SPEED_KMH.max);
    let v = input.speed_m_s;
    if !(v.is_finite() && v > 0.0 && v <= v_max) {
        return Err(bad("speed_m_s", format!("speed must be above 0 and at most {v_max:.2} m/s, got {v}")));
    }
    let (d_min, d_max) = (mm_to_m(DIAMETER_MM.min), mm_to_m(DIAMETER_MM.max));
    let d = input.diameter_m;
    if !(d.is_finite() && d >= d_min && d <= d_max) {
        return Err(bad("diameter_m", format!("wheel diameter must be between {d_min:.2} and {d_max:.2} m, got {d}")));
    }
    Ok(())
}

/// Checks everything but the speed and the diameter: duration, time step,
/// excitation, contact and coordinates (fields named as in the input).
pub fn check_run(input: &SimulationInput) -> Result<(), Errors> {
    if !(input.duration_s.is_finite() && input.duration_s > 0.0 && input.duration_s <= 20.0) {
        return Err(bad("duration_s", format!("duration must be above 0 and at most 20 s, got {}", number_text(input.duration_s))));
    }
    if !(input.time_step_s.is_finite() && input.time_step_s >= 1e-7 && input.time_step_s <= 1e-3) {
        return Err(bad("time_step_s", format!("time step must be between 1e-7 and 1e-3 s, got {}", number_text(input.time_step_s))));
    }
    if !(input.eccentricity_m.is_finite() && (0.0..=0.01).contains(&input.eccentricity_m)) {
        return Err(bad("eccentricity_m", format!("eccentricity must be between 0 and 0.01 m, got {} m", number_text(input.eccentricity_m))));
    }
    if !(input.wheel_load_n.is_finite() && input.wheel_load_n > 0.0 && input.wheel_load_n <= 5e5) {
        return Err(bad("wheel_load_n", format!("wheel load must be above 0 and at most 500000 N, got {} N", number_text(input.wheel_load_n))));
    }
    if !(input.traction_creepage.is_finite() && input.traction_creepage.abs() <= 0.1) {
        return Err(bad("traction_creepage", format!("traction creepage must be within ±0.1, got {}", number_text(input.traction_creepage))));
    }
    for (name, level) in [("roughness_level_db", input.roughness_level_db), ("rail_roughness_db", input.rail_roughness_db)] {
        if let Some(l) = level {
            if !(l.is_finite() && (-60.0..=40.0).contains(&l)) {
                return Err(bad(name, format!("roughness level must be between -60 and 40 dB re 1 µm, got {}", number_text(l))));
            }
        }
    }
    if input.roughness_max_order == 0 || input.roughness_max_order > crate::measured::MAX_ORDER {
        return Err(bad("roughness_max_order", format!("roughness orders must be 1 to {}, got {}", crate::measured::MAX_ORDER, input.roughness_max_order)));
    }
    let c = &input.creep;
    if !(c.shear_modulus_pa.is_finite() && c.shear_modulus_pa > 0.0 && c.a_m > 0.0 && c.a_m < 0.1 && c.b_m > 0.0 && c.b_m < 0.1
        && c.c11.is_finite() && c.c11 > 0.0 && c.c11 < 100.0 && c.friction.is_finite() && c.friction > 0.0 && c.friction <= 1.0)
    {
        return Err(bad("creep", "contact parameters must be positive: G, a and b below 0.1 m, C11 below 100, friction 0 … 1".into()));
    }
    if let Some(f) = c.hertz_reference_load_n {
        if !(f.is_finite() && f > 0.0 && f <= 5e5) {
            return Err(bad("creep", format!("the Hertz reference load must be above 0 and at most 500 kN, got {} N", number_text(f))));
        }
    }
    if let Coordinates::Modal { max_frequency_hz } = input.coordinates {
        if !(max_frequency_hz.is_finite() && (100.0..=1e5).contains(&max_frequency_hz)) {
            return Err(bad("coordinates", format!("the highest mode kept must be between 100 and 100000 Hz, got {}", number_text(max_frequency_hz))));
        }
    }
    Ok(())
}

/// The model with the track's vertical springs taken out at the wheels, and the
/// contacts found: (node, contact spring k_R, wheel mass) for every node with a
/// wheel disk and a support; the support's vertical spring becomes k_R.
/// (node, contact spring k_R, wheel mass) of each wheel on the track.
pub(crate) type Found = Vec<(usize, f64, f64)>;

pub(crate) fn contacts_of(model: &RotorModel) -> Result<(RotorModel, Found), Errors> {
    model.validate()?;
    let mut free = model.clone();
    // The modal damping belongs to the model's own modes (with the track springs in
    // place); the run adds it back from those (see WheelTrack::new).
    free.modal_damping.clear();
    let mut found: Found = Vec::new();
    for s in free.supports.iter_mut() {
        if let Some(d) = model.disks.iter().find(|d| d.node == s.node) {
            if s.stiffness_vertical_n_m > 0.0 {
                found.push((s.node, s.stiffness_vertical_n_m, d.unbalance_mass_kg()));
                s.stiffness_vertical_n_m = 0.0;
            }
        }
    }
    if found.is_empty() {
        return Err(bad("model", "the model has no wheel on a track support (a disk and a support at one node)".into()));
    }
    Ok((free, found))
}

/// The wheelset on the track as a linear model at one train speed: the model's
/// M, C, G, K (the track's vertical springs under the wheels are the contact
/// springs k_R), with the creep law's linear part, a damper G a b C11 / v, added
/// on each wheel's longitudinal DOF. This is the linear part every rail run
/// integrates ([`WheelTrack::new`] builds its matrices from it); the modal solver
/// gives the modes of the wheelset on its track from it.
#[derive(Debug, Clone)]
pub struct OnTrack {
    /// The assembled matrices, the creep dampers in `damping`.
    pub assembled: crate::rotor::Assembled,
    /// Wheel spin Ω = 2 v / D, rad/s.
    pub spin_rad_s: f64,
    /// The creep damper G a b C11 / v on each wheel's longitudinal DOF, N·s/m.
    pub contact_damping_n_s_per_m: f64,
    /// The wheel nodes that carry it (the contacts).
    pub wheel_nodes: Vec<usize>,
}

/// The creep law's linear part at a train speed: the damper G a b C11 / v, N·s/m
/// (F_x = −G a b C11 u̇ / v for the wheel's longitudinal vibration velocity u̇).
pub fn contact_damping_n_s_per_m(creep: &CreepLaw, speed_m_s: f64) -> f64 {
    creep.stiffness_n() / speed_m_s
}

/// [`OnTrack`] for `model` at `speed_m_s` on wheels of `diameter_m` with `creep`
/// (speed and diameter checked as a run checks them, fields `speed_m_s` and `diameter_m`).
pub fn on_track(model: &RotorModel, speed_m_s: f64, diameter_m: f64, creep: &CreepLaw) -> Result<OnTrack, Errors> {
    check_rolling(&SimulationInput { speed_m_s, diameter_m, ..rolling_only() })?;
    check_run(&SimulationInput { creep: *creep, ..rolling_only() })?;
    let (_, found) = contacts_of(model)?;
    let mut assembled = assemble(model)?;
    let c = contact_damping_n_s_per_m(creep, speed_m_s);
    for &(node, _, _) in &found {
        assembled.damping[(node * 4 + U, node * 4 + U)] += c;
    }
    Ok(OnTrack { assembled, spin_rad_s: crate::critical::angular_velocity_rad_s(speed_m_s, diameter_m), contact_damping_n_s_per_m: c, wheel_nodes: found.iter().map(|f| f.0).collect() })
}

/// A run input that passes every check, for checking one part of another.
fn rolling_only() -> SimulationInput {
    SimulationInput {
        speed_m_s: 1.0,
        diameter_m: 0.92,
        duration_s: 1.0,
        time_step_s: 1e-5,
        eccentricity_m: 0.0,
        wheel_load_n: 1.0,
        traction_creepage: 0.0,
        roughness_level_db: None,
        roughness_max_order: 1,
        rail_roughness_db: None,
        seed: 1,
        creep: CreepLaw::paper(),
        start: Start::SteadyUnbalance,
        coordinates: Coordinates::Full,
    }
}

/// The standstill modes kept below `max_frequency_hz` (indices into ω², at least 4).
fn kept_modes(omega_sq: &[f64], max_frequency_hz: f64) -> Result<Vec<usize>, Errors> {
    let w_max = 2.0 * PI * max_frequency_hz;
    let keep: Vec<usize> = (0..omega_sq.len()).filter(|&j| omega_sq[j] <= w_max * w_max).collect();
    if keep.len() < 4 {
        return Err(bad("coordinates", format!("only {} modes lie below {max_frequency_hz} Hz: keep more", keep.len())));
    }
    Ok(keep)
}

/// What a run's cost and its time step's accuracy depend on, known before it
/// starts and the same at every speed (the coordinates are standstill modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunPlan {
    /// The model's degrees of freedom.
    pub dof: usize,
    /// Coordinates integrated: the modes kept, or every DOF.
    pub coordinates: usize,
    /// Wheels on the track (contacts).
    pub wheels: usize,
    /// The highest frequency the run's coordinates must resolve, Hz: the highest
    /// standstill mode kept; with full coordinates the modes up to
    /// [`DEFAULT_MODAL_CUTOFF_HZ`] (the others are carried, bounded and stable under
    /// the average-acceleration rule, but are not what a run is read for).
    pub top_mode_hz: f64,
}

/// Steps per period of the highest frequency a run must resolve. Newmark's
/// average-acceleration rule lengthens a period T by (ω Δt)² / 12
/// (`newmark::tests::undamped_oscillator_keeps_its_energy_and_frequency`): at 10
/// steps per period, (2π/10)² / 12 = 3.3 % at the highest frequency, 0.12 % at a
/// mode a fifth as high (the constant frequency under the 3000 Hz modal cutoff).
pub const STEPS_PER_PERIOD: f64 = 10.0;

/// The largest time step that resolves `frequency_hz` with [`STEPS_PER_PERIOD`], s.
pub fn max_time_step_s(frequency_hz: f64) -> f64 {
    1.0 / (STEPS_PER_PERIOD * frequency_hz)
}

/// The plan of a run of `model` in these coordinates (one standstill eigen-solve
/// of the wheelset on its track, as [`WheelTrack::new`] makes).
pub fn plan(model: &RotorModel, coordinates: Coordinates) -> Result<RunPlan, Errors> {
    let (_, found) = contacts_of(model)?;
    let on_track = assemble(model)?;
    let dof = on_track.dof();
    let b = crate::rotor::modal::standstill_basis(&on_track)?;
    let hz = |w2: f64| w2.max(0.0).sqrt() / (2.0 * PI);
    let (coordinates, top_mode_hz) = match coordinates {
        Coordinates::Full => {
            let top = b.omega_sq.iter().map(|&w2| hz(w2)).filter(|&f| f <= DEFAULT_MODAL_CUTOFF_HZ).fold(0.0, f64::max);
            (dof, top)
        }
        Coordinates::Modal { max_frequency_hz } => {
            let keep = kept_modes(&b.omega_sq, max_frequency_hz)?;
            (keep.len(), keep.iter().map(|&j| hz(b.omega_sq[j])).fold(0.0, f64::max))
        }
    };
    Ok(RunPlan { dof, coordinates, wheels: found.len(), top_mode_hz })
}

/// Work of one time step in these coordinates, in operations (multiply-adds): the
/// integrator's products and solve with the r × r matrices (about 6 r²), each
/// wheel's contact (about 50) and, on rough rails, the rail's roughness per
/// wheel: a sample read, and its share of the one FFT that made the rail (about
/// 5 log2 M for M samples, so 100 for runs up to 2^20 steps). Measured natively
/// (release, this project's machine): 0.9 µs per step at 16 coordinates on smooth
/// rails, about 1.6e9 operations per second (docs/hardening.md).
pub fn step_operations(plan: &RunPlan, rough_rails: bool) -> f64 {
    let r = plan.coordinates as f64;
    let w = plan.wheels as f64;
    6.0 * r * r + 50.0 * w + if rough_rails { 100.0 * w } else { 0.0 }
}

/// Work of preparing a run ([`WheelTrack::new`]), in operations: the standstill
/// eigen-solve of the n-DOF wheelset and its projections, about 10 n³.
pub fn setup_operations(plan: &RunPlan) -> f64 {
    10.0 * (plan.dof as f64).powi(3)
}

/// A wheel–rail contact: the wheel node, its contact spring and the rows of the
/// coordinate basis at its longitudinal (u) and vertical (v) DOFs.
struct Contact {
    node: usize,
    k_r: f64,
    mass: f64,
    row_u: DVector<f64>,
    row_v: DVector<f64>,
}

/// One step at one wheel, as the wear integration sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSample {
    pub wheel: usize,
    pub time_s: f64,
    /// Angle of the contact point on the wheel, 0 … 2π (it runs backwards as the wheel turns).
    pub angle_rad: f64,
    pub vertical_m: f64,
    pub longitudinal_m: f64,
    pub normal_force_n: f64,
    pub creep_force_n: f64,
    pub creepage: f64,
}

/// The state of a run, to continue it later.
#[derive(Debug, Clone)]
pub struct RunState {
    pub time_s: f64,
    q: DVector<f64>,
    v: DVector<f64>,
    /// Each wheel's rail on the flexible track (empty on the spring track).
    rails: Vec<crate::track::moving::RailState>,
}

/// The steady response of a run's coordinates to the wheels' profile harmonics
/// (linearised: contact springs in K, the unsaturated creep law as a damper):
/// for order n at ω = n Ω and wheel j, the coordinates' complex amplitude per
/// metre of a harmonic Re(R e^(i n θ)) on wheel j, which pushes with k_R R̄ e^(i ω t).
pub struct ProfileResponse {
    per_order: Vec<(f64, Vec<DVector<Complex<f64>>>)>,
}

impl ProfileResponse {
    /// Moves `state` onto the steady response to a change `delta` of the wheels'
    /// profiles (`[wheel][order-1]` coefficients, m) at the state's time. A wheel's
    /// profile changes over hours of running, so its response is always steady;
    /// a run that takes a distance step's wear off at once would otherwise start
    /// the next revolutions on the old profile's response and ring toward the new
    /// one for about 1/(ζ ω) (0.3 s at the constant frequency, ζ ≈ 0.1 %), lagging
    /// the wear behind the profile.
    pub fn shift(&self, state: &mut RunState, delta: &[Vec<Complex<f64>>]) {
        let t = state.time_s;
        for (n, (w, x)) in self.per_order.iter().enumerate() {
            let e = Complex::from_polar(1.0, w * t);
            for (xj, dj) in x.iter().zip(delta) {
                let Some(r) = dj.get(n) else { continue };
                let a = r.conj() * e;
                for ((q, v), xi) in state.q.iter_mut().zip(state.v.iter_mut()).zip(xj.iter()) {
                    let z = xi * a;
                    *q += z.re;
                    *v += (Complex::new(0.0, *w) * z).re;
                }
            }
        }
    }
}

/// A wheel's radius deviation on a uniform grid of angles, m: the wheel's
/// current profile, read by linear interpolation at the contact angle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelProfile {
    pub radius_deviation_m: Vec<f64>,
}

impl WheelProfile {
    pub fn at(&self, angle_rad: f64) -> f64 {
        let m = self.radius_deviation_m.len();
        if m == 0 {
            return 0.0;
        }
        let x = angle_rad.rem_euclid(2.0 * PI) / (2.0 * PI) * m as f64;
        let i = (x.floor() as usize).min(m - 1);
        let t = x - i as f64;
        self.radius_deviation_m[i] * (1.0 - t) + self.radius_deviation_m[(i + 1) % m] * t
    }

    /// The seeded roughness sampled on `bins` angles.
    pub fn from_roughness(r: &Roughness, bins: usize) -> Self {
        Self { radius_deviation_m: (0..bins).map(|k| r.at(2.0 * PI * k as f64 / bins as f64)).collect() }
    }
}

/// The wheelset on the track at one speed, prepared once and run as often as
/// needed ("plan once, run many"): contacts found, coordinates chosen, the
/// effective stiffness factorised.
pub struct WheelTrack {
    input: SimulationInput,
    pub speed_m_s: f64,
    pub spin_rad_s: f64,
    pub radius_m: f64,
    contacts: Vec<Contact>,
    integ: Integrator,
    /// Model DOFs → coordinates: q = Φ η (Φ = I for full coordinates).
    basis: DMatrix<f64>,
    /// Steady unbalance response in the coordinates (displacement, velocity).
    steady: (DVector<f64>, DVector<f64>),
    rails: Option<Vec<RailRoughness>>,
    /// The projected M, C + Ω G and K (without the contact springs), for the
    /// frequency-domain response.
    reduced: (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>),
    /// The static deflection under the wheel loads, in the coordinates.
    loaded: DVector<f64>,
    /// Modal coordinates: each coordinate's standstill mode on the track (its
    /// name and frequency, Hz); empty for full coordinates.
    coordinate_modes: Vec<(String, f64)>,
    /// The flexible track's rails under the wheels (None: the contact springs stand on
    /// rigid ground, the paper's section 3).
    flexible: Option<FlexibleRails>,
}

/// The rails of the paper's section 5 under a run: each wheel on its own rail ring
/// ([`crate::track::moving::RailRing`]; the two rails are alike, so one ring's modes
/// serve both).
#[derive(Debug, Clone)]
struct FlexibleRails {
    ring: crate::track::moving::RailRing,
    /// Where the wheels stand at t = 0 along the ring, m (mid-span).
    start_m: f64,
    /// The rail's static deflection under the wheel load where the run starts, m: the
    /// contact's preload is measured from it, so the run starts in equilibrium.
    offset_m: f64,
}

impl WheelTrack {
    pub fn new(model: &RotorModel, input: &SimulationInput) -> Result<Self, Errors> {
        check_input(input)?;
        let (free, found) = contacts_of(model)?;
        let mut asm = assemble(&free)?;
        if !model.modal_damping.is_empty() {
            let own = assemble(&RotorModel { modal_damping: Vec::new(), ..model.clone() })?;
            asm.damping += crate::rotor::assembly::modal_damping_matrix(&own, &model.modal_damping)?;
        }
        let n = asm.dof();
        let speed_m_s = input.speed_m_s;
        let radius_m = 0.5 * input.diameter_m;
        let omega = crate::critical::angular_velocity_rad_s(speed_m_s, input.diameter_m);
        let d_full = &asm.damping + &asm.gyroscopic * omega;
        // The linear wheelset on its track: contact springs in K, creep dampers in C.
        let linear = on_track(model, speed_m_s, input.diameter_m, &input.creep)?;
        let track_asm = &linear.assembled;
        let mut coordinate_modes = Vec::new();
        let basis = match input.coordinates {
            Coordinates::Full => DMatrix::identity(n, n),
            Coordinates::Modal { max_frequency_hz } => {
                // Mass-normalised standstill modes of the wheelset on its track springs.
                let b = crate::rotor::modal::standstill_basis(track_asm)?;
                let keep = kept_modes(&b.omega_sq, max_frequency_hz)?;
                // Each coordinate's name: the standstill mode of the same frequency.
                let mut undamped = track_asm.clone();
                undamped.damping.fill(0.0);
                let named = crate::rotor::modal::ModalSolver::new(&undamped)?.modes(0.0, keep.len(), crate::rotor::modal::Solver::Reduced(usize::MAX))?;
                coordinate_modes = keep
                    .iter()
                    .map(|&j| {
                        let f = b.omega_sq[j].max(0.0).sqrt() / (2.0 * PI);
                        let name = named
                            .iter()
                            .min_by(|a, c| (a.frequency_hz - f).abs().total_cmp(&(c.frequency_hz - f).abs()))
                            .filter(|m| (m.frequency_hz - f).abs() <= 1e-6 * f.max(1.0))
                            .map(|m| m.label.clone())
                            .unwrap_or_else(|| format!("rigid-body mode at {f:.2} Hz"));
                        (name, f)
                    })
                    .collect();
                b.vectors.select_columns(&keep)
            }
        };
        let project = |a: &DMatrix<f64>| basis.transpose() * a * &basis;
        let reduced = (project(&asm.mass), project(&d_full), project(&asm.stiffness));
        // Integrated: the contact's linear part in K (k_R) and D (G a b C11 / v).
        let mut k_lin = reduced.2.clone();
        let mut d_lin = reduced.1.clone();
        let damper = linear.contact_damping_n_s_per_m;
        for &(node, k_r, _) in &found {
            let (ru, rv) = (basis.row(node * 4 + U), basis.row(node * 4 + V));
            k_lin += rv.transpose() * rv * k_r;
            d_lin += ru.transpose() * ru * damper;
        }
        // Prewarped so that the rule's period error does not move the modes (see
        // newmark::prewarped_stiffness); the frequency-domain response uses K as it is.
        let k_lin = crate::wheel_rail::newmark::prewarped_stiffness(&reduced.0, &k_lin, input.time_step_s);
        let integ = Integrator::new(&reduced.0, &d_lin, &k_lin, Newmark::average_acceleration(input.time_step_s))?;
        let contacts: Vec<Contact> = found
            .iter()
            .map(|&(node, k_r, mass)| Contact {
                node,
                k_r,
                mass,
                row_u: basis.row(node * 4 + U).transpose(),
                row_v: basis.row(node * 4 + V).transpose(),
            })
            .collect();
        // The steady unbalance response of the run as it is integrated (its coordinates,
        // the contact's linear part, the prewarped K), so that a steady start starts
        // exactly steady; the creep law acts as a damper G a b C11 / v on each wheel's
        // longitudinal motion.
        let e = input.eccentricity_m;
        let r = basis.ncols();
        let steady = if e > 0.0 {
            let mut fu = DVector::from_element(r, Complex::new(0.0, 0.0));
            for c in &contacts {
                let fe = c.mass * e * omega * omega;
                for i in 0..r {
                    fu[i] += Complex::new(c.row_u[i] * fe, -c.row_v[i] * fe);
                }
            }
            let x = harmonic_response(&reduced.0, &d_lin, &k_lin, omega, &fu)?;
            (x.map(|z| z.re), x.map(|z| -omega * z.im))
        } else {
            (DVector::zeros(r), DVector::zeros(r))
        };
        // Static deflection under the wheel loads (contact springs in K): a start
        // from rest begins undeflected, this far from equilibrium.
        let loaded = {
            let mut f = DVector::zeros(n);
            for c in &contacts {
                f[c.node * 4 + V] = input.wheel_load_n;
            }
            let x = track_asm.stiffness.clone().lu().solve(&f).ok_or_else(|| Errors::numerical("the wheelset on its track is not held: check the supports"))?;
            let mp = &asm.mass * &basis;
            let gram = (basis.transpose() * &mp).lu();
            gram.solve(&(mp.transpose() * x)).unwrap_or_else(|| DVector::zeros(r))
        };
        // The static deflection under the mean creep force (the traction, −G a b C11 ξ0
        // on each wheel at the static load): a steady run is already deflected by it;
        // starting without it would apply the whole traction at t = 0 as a step that
        // rings the wheelset's modes.
        let steady = if input.traction_creepage != 0.0 {
            let mut f = DVector::zeros(r);
            for c in &contacts {
                f.axpy(input.creep.force_n(input.traction_creepage, input.wheel_load_n), &c.row_u, 1.0);
            }
            let eta = k_lin.clone().lu().solve(&f).ok_or_else(|| Errors::numerical("the wheelset on its track is not held: check the supports"))?;
            (steady.0 + eta, steady.1)
        } else {
            steady
        };
        let rails = rails_of(input, contacts.len());
        Ok(Self { input: input.clone(), speed_m_s, spin_rad_s: omega, radius_m, contacts, integ, basis, steady, rails, reduced, loaded, coordinate_modes, flexible: None })
    }

    /// The run on the flexible track of `track` (paper, section 5): each wheel rolls
    /// along its rail, closed into a ring of `ring_spans` sleeper spacings, whose
    /// vertical modes the contact force loads where the wheel is. The contact spring is
    /// the track's `contact_vertical_stiffness_n_m` or, without one, the model's own
    /// track spring, as in the coupled modes (docs/track.md).
    pub fn on_flexible_track(model: &RotorModel, input: &SimulationInput, track: &crate::track::TrackModel, ring_spans: usize) -> Result<Self, Errors> {
        track.validate()?;
        if track.fastener.vertical_damping_n_s_m <= 0.0 {
            return Err(bad(
                "fastener.vertical_damping_n_s_m",
                format!("a wheel–track run needs damped rail pads (fastener.vertical_damping_n_s_m is 0): an undamped rail rings on without end; published pads: {:e} N·s/m (Zhai et al. 2004)", crate::track::RUN_FASTENER_DAMPING_N_S_M),
            ));
        }
        let mut model = model.clone();
        if let Some(k) = track.contact_vertical_stiffness_n_m {
            let (_, found) = contacts_of(&model)?;
            for s in model.supports.iter_mut().filter(|s| found.iter().any(|f| f.0 == s.node)) {
                s.stiffness_vertical_n_m = k;
            }
        }
        let mut run = Self::new(&model, input)?;
        let ring = crate::track::moving::RailRing::new(track, ring_spans, input.time_step_s)?;
        let start_m = 0.0;
        let rest = ring.static_state(start_m, input.wheel_load_n);
        let mut shape = vec![0.0; ring.modes()];
        ring.shape_at(start_m, &mut shape);
        let offset_m = ring.displacement_m(&rest, &shape);
        run.flexible = Some(FlexibleRails { ring, start_m, offset_m });
        Ok(run)
    }

    /// Rail modes per rail under the run (0 on the spring track).
    pub fn rail_modes(&self) -> usize {
        self.flexible.as_ref().map(|f| f.ring.modes()).unwrap_or(0)
    }

    pub fn input(&self) -> &SimulationInput {
        &self.input
    }

    /// The linearised steady response at angular frequency `w` about the static
    /// state: contact springs in K, the unsaturated creep law as a damper
    /// G a b C11 / v on each wheel's longitudinal motion. Returns `h[i][j]`, the
    /// longitudinal displacement of wheel i per newton of vertical force at wheel j
    /// (complex amplitudes of e^(i w t)), and the longitudinal displacement of each
    /// wheel under the rotating unbalance when `w` is the spin speed.
    pub fn longitudinal_response(&self, w: f64) -> Result<(Vec<Vec<Complex<f64>>>, Vec<Complex<f64>>), Errors> {
        let r = self.reduced.0.nrows();
        let lu = self.dynamic_stiffness(w).lu();
        let solve = |rhs: DVector<Complex<f64>>| {
            lu.solve(&rhs).ok_or_else(|| Errors::numerical(format!("the wheelset on its track is singular at {:.1} Hz", w / (2.0 * PI))))
        };
        let u_of = |x: &DVector<Complex<f64>>| -> Vec<Complex<f64>> {
            self.contacts.iter().map(|c| c.row_u.iter().zip(x.iter()).map(|(a, b)| b * *a).sum()).collect()
        };
        let mut h = vec![vec![Complex::new(0.0, 0.0); self.contacts.len()]; self.contacts.len()];
        for (j, c) in self.contacts.iter().enumerate() {
            let x = solve(c.row_v.map(|x| Complex::new(x, 0.0)))?;
            for (i, u) in u_of(&x).into_iter().enumerate() {
                h[i][j] = u;
            }
        }
        let e = self.input.eccentricity_m;
        let unbalance = if e > 0.0 && (w - self.spin_rad_s).abs() <= 1e-9 * w.abs().max(1.0) {
            let mut f = DVector::from_element(r, Complex::new(0.0, 0.0));
            for c in &self.contacts {
                let fe = c.mass * e * w * w;
                for i in 0..r {
                    f[i] += Complex::new(c.row_u[i] * fe, -c.row_v[i] * fe);
                }
            }
            u_of(&solve(f)?)
        } else {
            vec![Complex::new(0.0, 0.0); self.contacts.len()]
        };
        Ok((h, unbalance))
    }

    /// Modal coordinates: each coordinate's standstill mode on the track, its name
    /// and frequency, Hz (empty for full coordinates).
    pub fn coordinate_modes(&self) -> &[(String, f64)] {
        &self.coordinate_modes
    }

    /// The longitudinal displacement of each wheel, coordinate by coordinate, under
    /// profile harmonics Re(r_j e^(i n θ)) on the wheels at ω = n Ω: u`[i][m]` =
    /// (row of wheel i's U)_m z_m with z the coordinates' steady response; their
    /// sum over m is the wheel's displacement. In modal coordinates, each m is a mode's share.
    pub fn longitudinal_by_coordinate(&self, w: f64, r: &[Complex<f64>]) -> Result<Vec<Vec<Complex<f64>>>, Errors> {
        let lu = self.dynamic_stiffness(w).lu();
        let mut f = DVector::from_element(self.basis.ncols(), Complex::new(0.0, 0.0));
        for (c, rj) in self.contacts.iter().zip(r) {
            f += c.row_v.map(|x| Complex::new(x * c.k_r, 0.0)) * rj.conj();
        }
        let z = lu.solve(&f).ok_or_else(|| Errors::numerical(format!("the wheelset on its track is singular at {:.1} Hz", w / (2.0 * PI))))?;
        Ok(self.contacts.iter().map(|c| c.row_u.iter().zip(z.iter()).map(|(a, b)| b * *a).collect()).collect())
    }

    /// The steady response of the coordinates to each wheel's profile harmonics
    /// 1 … max_order, for [`ProfileResponse::shift`].
    pub fn profile_response(&self, max_order: u32) -> Result<ProfileResponse, Errors> {
        let mut per_order = Vec::with_capacity(max_order as usize);
        for n in 1..=max_order {
            let w = n as f64 * self.spin_rad_s;
            let lu = self.dynamic_stiffness(w).lu();
            let x: Result<Vec<DVector<Complex<f64>>>, Errors> = self
                .contacts
                .iter()
                .map(|c| {
                    lu.solve(&c.row_v.map(|x| Complex::new(x * c.k_r, 0.0)))
                        .ok_or_else(|| Errors::numerical(format!("the wheelset on its track is singular at {:.1} Hz", w / (2.0 * PI))))
                })
                .collect();
            per_order.push((w, x?));
        }
        Ok(ProfileResponse { per_order })
    }

    /// K − w² M + i w D of the linearised wheelset on its track in the run's
    /// coordinates: contact springs in K, creep dampers G a b C11 / v in D.
    fn dynamic_stiffness(&self, w: f64) -> DMatrix<Complex<f64>> {
        let (m, d, k) = &self.reduced;
        let r = m.nrows();
        let creep_damper = contact_damping_n_s_per_m(&self.input.creep, self.speed_m_s);
        let mut z = DMatrix::from_fn(r, r, |i, j| Complex::new(k[(i, j)] - w * w * m[(i, j)], w * d[(i, j)]));
        for c in &self.contacts {
            for i in 0..r {
                for j in 0..r {
                    z[(i, j)] += Complex::new(c.k_r * c.row_v[i] * c.row_v[j], w * creep_damper * c.row_u[i] * c.row_u[j]);
                }
            }
        }
        z
    }

    pub fn wheel_nodes(&self) -> Vec<usize> {
        self.contacts.iter().map(|c| c.node).collect()
    }

    /// Each contact's spring k_R, N/m.
    pub fn contact_stiffness(&self) -> Vec<f64> {
        self.contacts.iter().map(|c| c.k_r).collect()
    }

    pub fn coordinates(&self) -> usize {
        self.basis.ncols()
    }

    pub fn time_step_s(&self) -> f64 {
        self.input.time_step_s
    }

    /// Steps in one revolution of the wheel (rounded).
    pub fn steps_per_revolution(&self) -> usize {
        (2.0 * PI / self.spin_rad_s / self.input.time_step_s).round().max(1.0) as usize
    }

    /// The state at t = 0 set by `input.start`.
    pub fn initial_state(&self) -> RunState {
        let r = self.basis.ncols();
        let rails = match &self.flexible {
            Some(f) => vec![f.ring.static_state(f.start_m, self.input.wheel_load_n); self.contacts.len()],
            None => Vec::new(),
        };
        match self.input.start {
            Start::SteadyUnbalance => RunState { time_s: 0.0, q: self.steady.0.clone(), v: self.steady.1.clone(), rails },
            Start::Rest => RunState { time_s: 0.0, q: -self.loaded.clone(), v: DVector::zeros(r), rails },
        }
    }

    /// Integrates `steps` steps from `state` (which it advances), with each wheel's
    /// radius profile (None: the input's seeded roughness, or a smooth wheel), and
    /// hands every step at every wheel to `sink` (a continued run does not repeat
    /// the step it starts from). Returns the contact losses per wheel.
    ///
    /// The contact's linear part (spring k_R, creep damper G a b C11 / v) sits in
    /// the integrated matrices, so in contact the loads are known in advance:
    /// k_R r(θ) vertically, −G a b C11 ξ0 longitudinally. Only loss of contact
    /// and creep saturation are corrected explicitly, from the state one step
    /// earlier. The samples are the contact quantities at each step's own state.
    pub fn run(
        &self,
        state: &mut RunState,
        profiles: Option<&[WheelProfile]>,
        steps: usize,
        mut sink: impl FnMut(&ContactSample),
    ) -> Result<Vec<usize>, Errors> {
        let input = &self.input;
        let omega = self.spin_rad_s;
        let v = self.speed_m_s;
        let e = input.eccentricity_m;
        let t0 = state.time_s;
        let dt = input.time_step_s;
        let nw = self.contacts.len();
        if let Some(p) = profiles {
            if p.len() != nw {
                return Err(bad("profiles", format!("the model has {nw} wheels on the track, {} profiles were given", p.len())));
            }
        }
        let rough = input.roughness_level_db.map(|l| Roughness::seeded(l, input.roughness_max_order, input.seed));
        let damper = contact_damping_n_s_per_m(&input.creep, v);
        // The track's total roughness under each wheel at the current step (set by
        // the force evaluation, read by the observer of the same step).
        let now: Vec<std::cell::Cell<f64>> = (0..nw).map(|_| std::cell::Cell::new(0.0)).collect();
        let losses: Vec<std::cell::Cell<usize>> = (0..nw).map(|_| std::cell::Cell::new(0)).collect();
        let wheel_at = |w: usize, angle: f64| match profiles {
            Some(p) => p[w].at(angle),
            None => rough.as_ref().map(|rg| rg.at(angle)).unwrap_or(0.0),
        };
        // On the flexible track: the rail's displacement under each wheel less the
        // static one the preload is measured from (set by the force evaluation after it
        // advances the rails, read by the observer of the same step).
        let rail_now: Vec<std::cell::Cell<f64>> = (0..nw).map(|_| std::cell::Cell::new(0.0)).collect();
        let rails = std::cell::RefCell::new(std::mem::take(&mut state.rails));
        let mut shape = vec![0.0; self.rail_modes()];
        if let Some(fl) = &self.flexible {
            for (w, rs) in rails.borrow().iter().enumerate() {
                fl.ring.shape_at(fl.start_m + v * t0, &mut shape);
                rail_now[w].set(fl.ring.displacement_m(rs, &shape) - fl.offset_m);
            }
        }
        let contact = |c: &Contact, vert: f64, vel_u: f64, r: f64| {
            let fz = (c.k_r * (input.wheel_load_n / c.k_r - vert + r)).max(0.0);
            let xi = input.traction_creepage + vel_u / v;
            (fz, input.creep.force_n(xi, fz), xi)
        };
        let mut last = (state.q.clone(), state.v.clone());
        let first = t0 == 0.0;
        self.integ.run(
            state.q.clone(),
            state.v.clone(),
            steps,
            |t_rel, q, qd, f| {
                f.fill(0.0);
                let t = t0 + t_rel;
                let theta = omega * t;
                // The contact point's angle on the wheel runs backwards as the wheel turns.
                let angle = (-theta).rem_euclid(2.0 * PI);
                for (w, c) in self.contacts.iter().enumerate() {
                    // The rail under the wheel: sample n at x = n v Δt.
                    let r = wheel_at(w, angle) + self.rails.as_ref().map(|rl| rl[w].sample((t / dt).round() as usize)).unwrap_or(0.0);
                    now[w].set(r);
                    // The rail under the wheel (one step late, as the other corrections).
                    let (vert, vel_u) = (c.row_v.dot(q), c.row_u.dot(qd));
                    let (fz, fx, _) = contact(c, vert, vel_u, r + rail_now[w].get());
                    if let (Some(fl), true) = (&self.flexible, t_rel > 0.0) {
                        // Advance the rail under this force to the step being taken, and
                        // read it where the wheel will be.
                        fl.ring.shape_at(fl.start_m + v * t, &mut shape);
                        let mut rs = rails.borrow_mut();
                        fl.ring.step(&mut rs[w], &shape, fz);
                        rail_now[w].set(fl.ring.displacement_m(&rs[w], &shape) - fl.offset_m);
                    }
                    if fz == 0.0 {
                        losses[w].set(losses[w].get() + 1);
                    }
                    // Unbalance rotating with the wheel.
                    let fe = c.mass * e * omega * omega;
                    // Contact forces less their linear part, which the matrices carry.
                    let fu = fe * theta.cos() + fx + damper * vel_u;
                    let fv = fe * theta.sin() + fz - input.wheel_load_n + c.k_r * vert;
                    f.axpy(fu, &c.row_u, 1.0);
                    f.axpy(fv, &c.row_v, 1.0);
                }
            },
            |s| {
                if s.step == steps {
                    last = (s.displacement.clone(), s.velocity.clone());
                }
                if s.step == 0 && !first {
                    return;
                }
                let t = t0 + s.time_s;
                let angle = (-omega * t).rem_euclid(2.0 * PI);
                for (w, c) in self.contacts.iter().enumerate() {
                    let (vert, vel_u) = (c.row_v.dot(s.displacement), c.row_u.dot(s.velocity));
                    let (fz, fx, xi) = contact(c, vert, vel_u, now[w].get() + rail_now[w].get());
                    sink(&ContactSample {
                        wheel: w,
                        time_s: t,
                        angle_rad: angle,
                        vertical_m: vert,
                        longitudinal_m: c.row_u.dot(s.displacement),
                        normal_force_n: fz,
                        creep_force_n: fx,
                        creepage: xi,
                    });
                }
            },
        )?;
        state.time_s = t0 + steps as f64 * dt;
        (state.q, state.v) = last;
        state.rails = rails.into_inner();
        Ok(losses.iter().map(|l| l.get()).collect())
    }
}

/// Runs the transient simulation and records the histories at the wheels.
pub fn simulate(model: &RotorModel, input: &SimulationInput) -> Result<SimulationResult, Errors> {
    simulate_with_progress(model, input, &mut |_| {})
}

/// As [`simulate`], calling `progress` with the fraction of the steps done every
/// 4096 steps (the run itself is the same).
pub fn simulate_with_progress(model: &RotorModel, input: &SimulationInput, progress: &mut dyn FnMut(f64)) -> Result<SimulationResult, Errors> {
    check_input(input)?;
    let steps = (input.duration_s / input.time_step_s).round() as usize;
    if steps > 2_000_000 {
        return Err(Error::limit("duration_s", format!("{steps} time steps is more than the 2000000 allowed: shorten the run or lengthen the step")).into());
    }
    let track = WheelTrack::new(model, input)?;
    record(&track, input, steps, progress)
}

/// [`simulate_with_progress`] on the flexible track of `track` ([`WheelTrack::on_flexible_track`]).
pub fn simulate_on_track_with_progress(
    model: &RotorModel,
    input: &SimulationInput,
    track: &crate::track::TrackModel,
    ring_spans: usize,
    progress: &mut dyn FnMut(f64),
) -> Result<SimulationResult, Errors> {
    check_input(input)?;
    let steps = (input.duration_s / input.time_step_s).round() as usize;
    if steps > 2_000_000 {
        return Err(Error::limit("duration_s", format!("{steps} time steps is more than the 2000000 allowed: shorten the run or lengthen the step")).into());
    }
    let run = WheelTrack::on_flexible_track(model, input, track, ring_spans)?;
    record(&run, input, steps, progress)
}

/// Runs `track` for `steps` steps from its initial state and records the histories.
fn record(track: &WheelTrack, input: &SimulationInput, steps: usize, progress: &mut dyn FnMut(f64)) -> Result<SimulationResult, Errors> {
    let nw = track.contacts.len();
    let mut out = SimulationResult {
        rotation_frequency_hz: track.spin_rad_s / (2.0 * PI),
        spin_rad_s: track.spin_rad_s,
        time_step_s: input.time_step_s,
        wheel_nodes: track.wheel_nodes(),
        vertical_m: vec![Vec::with_capacity(steps + 1); nw],
        longitudinal_m: vec![Vec::with_capacity(steps + 1); nw],
        normal_force_n: vec![Vec::with_capacity(steps + 1); nw],
        creep_force_n: vec![Vec::with_capacity(steps + 1); nw],
        creepage: vec![Vec::with_capacity(steps + 1); nw],
        contact_losses: vec![0; nw],
        coordinates: track.coordinates(),
        rail_modes: track.rail_modes(),
    };
    let mut state = track.initial_state();
    let mut samples = 0usize;
    out.contact_losses = track.run(&mut state, None, steps, |s| {
        if s.wheel == 0 {
            samples += 1;
            if samples % 4096 == 0 {
                progress(samples as f64 / (steps + 1) as f64);
            }
        }
        out.vertical_m[s.wheel].push(s.vertical_m);
        out.longitudinal_m[s.wheel].push(s.longitudinal_m);
        out.normal_force_n[s.wheel].push(s.normal_force_n);
        out.creep_force_n[s.wheel].push(s.creep_force_n);
        out.creepage[s.wheel].push(s.creepage);
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::wheelset::WheelsetParameters;

    /// 300 km/h on 920 mm wheels, 70 kN per wheel, smooth, the paper's contact.
    fn input(duration_s: f64) -> SimulationInput {
        SimulationInput {
            speed_m_s: 300.0 / 3.6,
            diameter_m: 0.92,
            duration_s,
            time_step_s: 2e-5,
            eccentricity_m: 0.0,
            wheel_load_n: 70e3,
            traction_creepage: 0.0,
            roughness_level_db: None,
            roughness_max_order: 60,
            rail_roughness_db: None,
            seed: 1,
            creep: CreepLaw::paper(),
            start: Start::SteadyUnbalance,
            coordinates: Coordinates::default(),
        }
    }

    #[test]
    fn a_plan_is_the_run_it_plans() {
        let m = WheelsetParameters::default().model();
        for coordinates in [Coordinates::default(), Coordinates::Full, Coordinates::Modal { max_frequency_hz: 1000.0 }] {
            let run = SimulationInput { coordinates, ..input(0.01) };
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
        // its half-power width is 2 ζ f.
        let m = WheelsetParameters::default().model();
        let run = input(0.01);
        let linear = on_track(&m, run.speed_m_s, run.diameter_m, &run.creep).unwrap();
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
        let run = SimulationInput { traction_creepage: 0.01, roughness_level_db: Some(10.0), roughness_max_order: 30, ..input(0.05) };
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
        let linear = simulate(&m, &SimulationInput { traction_creepage: 1e-4, ..input(2e-4) }).unwrap();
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
        let run = SimulationInput { eccentricity_m: 1e-4, duration_s: 1.0, ..input(1.0) };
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
        let run = SimulationInput { eccentricity_m: 1e-4, traction_creepage: 1e-4, roughness_level_db: Some(5.0), ..input(1.0) };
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
            SimulationInput { time_step_s: 0.0, ..ok.clone() },
            SimulationInput { duration_s: 1e9, ..ok.clone() },
            SimulationInput { eccentricity_m: -1.0, ..ok.clone() },
            SimulationInput { duration_s: 20.0, time_step_s: 1e-7, ..ok.clone() },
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
            ("duration_s", with(|i, x| i.duration_s = x), vec![0.0, -1.0, 20.000001, f64::NAN], vec![1e-9, 20.0]),
            ("time_step_s", with(|i, x| i.time_step_s = x), vec![0.99e-7, -1.0, 1.0001e-3, f64::NAN], vec![1e-7, 1e-3]),
            ("eccentricity_m", with(|i, x| i.eccentricity_m = x), vec![-1e-12, 0.0100001, f64::NAN], vec![0.0, 0.01]),
            ("wheel_load_n", with(|i, x| i.wheel_load_n = x), vec![0.0, -1.0, 500_000.1, f64::NAN], vec![1e-9, 500_000.0]),
            ("traction_creepage", with(|i, x| i.traction_creepage = x), vec![0.1000001, -0.1000001, f64::NAN, f64::INFINITY], vec![0.1, -0.1, 0.0]),
            ("roughness_level_db", with(|i, x| i.roughness_level_db = Some(x)), vec![-60.001, 40.001, f64::NAN], vec![-60.0, 40.0]),
            ("rail_roughness_db", with(|i, x| i.rail_roughness_db = Some(x)), vec![-60.001, 40.001, f64::NAN], vec![-60.0, 40.0]),
            ("roughness_max_order", with(|i, x| i.roughness_max_order = x as u32), vec![0.0, f64::from(crate::measured::MAX_ORDER) + 1.0], vec![1.0, f64::from(crate::measured::MAX_ORDER)]),
            ("creep", with(|i, x| i.creep.shear_modulus_pa = x), vec![0.0, -1.0, f64::NAN], vec![1.0]),
            ("creep", with(|i, x| i.creep.a_m = x), vec![0.0, 0.1, f64::NAN], vec![1e-6, 0.0999]),
            ("creep", with(|i, x| i.creep.b_m = x), vec![0.0, 0.1, f64::NAN], vec![1e-6, 0.0999]),
            ("creep", with(|i, x| i.creep.c11 = x), vec![0.0, 100.0, f64::NAN], vec![1e-6, 99.9]),
            ("creep", with(|i, x| i.creep.friction = x), vec![0.0, 1.0000001, f64::NAN], vec![1e-6, 1.0]),
            ("creep", with(|i, x| i.creep.hertz_reference_load_n = Some(x)), vec![0.0, 500_000.1, f64::NAN], vec![1e-9, 500_000.0]),
            ("coordinates", with(|i, x| i.coordinates = Coordinates::Modal { max_frequency_hz: x }), vec![99.99, 100_000.1, f64::NAN], vec![100.0, 1e5]),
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
