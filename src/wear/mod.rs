//! Wear around the wheel's circumference (paper, equation 2 and section 4.2;
//! ../shared/reference/domain.md, "Wear-work model").
//!
//! Every contact passage removes Δr(θ) = K_w F_x ξ / (ρ b_w) at the contact angle
//! θ (the friction work per metre rolled, F_x ξ, turned into a depth over the
//! wear band b_w); the paper's literal K_w F_x / (ρ b_w) is an option. The
//! circumference is split into M angular bins; each time step of the wheel–track
//! run adds its wear to the bin under the contact, weighted by the fraction of a
//! bin it rolls over, so a bin collects one passage's wear per revolution.
//!
//! Two ways of letting the profile evolve:
//! - `Paper`: one transient run (from rest, as the paper's) mapped onto the
//!   circumference and accumulated revolution after revolution, without feedback;
//! - `Feedback`: simulate some revolutions, scale their wear to a distance step,
//!   take it off the profile, which then excites the next step. The loop runs in
//!   the time domain, or through the linearised order-by-order growth (the fast
//!   path, `Engine::Frequency`), tested against the time domain in tests/wear.rs.

use std::f64::consts::PI;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};
use crate::measured::{OrderAnalyser, OrderLevel};
use crate::rotor::RotorModel;
mod frequency;
pub use frequency::Growth;
use frequency::{fourier, synthesise};

use crate::wheel_rail::{ContactSample, Roughness, SimulationInput, Start, WheelProfile, WheelTrack};

/// Angular bins around the circumference by default (0.5°).
pub const DEFAULT_BINS: usize = 720;
/// Most bins.
pub const MAX_BINS: usize = 4096;
/// Most revolutions simulated in one run.
pub const MAX_SIMULATED_REVOLUTIONS: usize = 400;
/// Most distance steps of the feedback loop.
pub const MAX_STEPS: usize = 200;
/// Longest distance, km (about 6 reprofiling intervals of a high-speed wheel).
pub const MAX_DISTANCE_KM: f64 = 2.0e6;
/// Above this amplitude (µm) the report says that the linear model no longer holds.
pub const LINEAR_LIMIT_UM: f64 = 100.0;
/// The frequency engine holds an order's amplitude at this bound, m: the wheel
/// would leave the rail near the static contact deflection (3.5 mm under 70 kN
/// on 20 MN/m), long before; the linear growth means nothing there.
pub const AMPLITUDE_BOUND_M: f64 = 1e-3;
/// Highest order reported.
pub const MAX_ORDER: u32 = 120;

/// Which form of equation (2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WearForm {
    /// Δr = K_w F_x ξ / (ρ b_w): the friction work per metre rolled (domain.md).
    #[default]
    Consistent,
    /// Δr = K_w F_x / (ρ b_w), as equation (2) is printed.
    PaperLiteral,
}

/// How the profile evolves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Evolution {
    /// One run's wear accumulated revolution after revolution, no feedback.
    #[default]
    Paper,
    /// Wear taken off the profile every distance step, the new profile excites the next.
    Feedback,
}

/// How the feedback loop computes each step's wear.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Engine {
    /// Simulate revolutions with Newmark and map the wear onto the bins.
    #[default]
    TimeDomain,
    /// The linearised steady response order by order (small profile, unsaturated
    /// creep, no loss of contact): fast, for sweeps.
    Frequency,
}

/// The wear law's constants. Defaults: docs/wear.md.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WearLaw {
    pub form: WearForm,
    /// K_w, kg/(N·m).
    pub coefficient_kg_per_n_m: f64,
    /// b_w, m.
    pub band_width_m: f64,
    /// ρ, kg/m³.
    pub density_kg_m3: f64,
}

impl Default for WearLaw {
    fn default() -> Self {
        Self { form: WearForm::Consistent, coefficient_kg_per_n_m: 5.3e-9, band_width_m: 0.020, density_kg_m3: 7860.0 }
    }
}

impl WearLaw {
    /// Depth worn per passage for creep force F_x and creepage ξ, m.
    pub fn depth_m(&self, creep_force_n: f64, creepage: f64) -> f64 {
        let k = self.coefficient_kg_per_n_m / (self.density_kg_m3 * self.band_width_m);
        match self.form {
            WearForm::Consistent => k * (creep_force_n * creepage).abs(),
            WearForm::PaperLiteral => k * creep_force_n.abs(),
        }
    }

    /// d(depth)/dξ about a mean creepage ξ0 in the linear creep range (creep stiffness C = G a b C11).
    fn slope_m(&self, creep_stiffness_n: f64, xi0: f64) -> f64 {
        let k = self.coefficient_kg_per_n_m / (self.density_kg_m3 * self.band_width_m);
        match self.form {
            WearForm::Consistent => 2.0 * k * creep_stiffness_n * xi0,
            WearForm::PaperLiteral => k * creep_stiffness_n * xi0.signum(),
        }
    }

    pub fn describe(&self) -> String {
        let f = match self.form {
            WearForm::Consistent => "Δr = K_w F_x ξ / (ρ b_w) (friction work per metre rolled)",
            WearForm::PaperLiteral => "Δr = K_w F_x / (ρ b_w) (equation 2 as printed)",
        };
        format!(
            "{f}, K_w = {:.3e} kg/(N·m), b_w = {} mm, ρ = {} kg/m³",
            self.coefficient_kg_per_n_m,
            self.band_width_m * 1e3,
            self.density_kg_m3
        )
    }

    fn check(&self) -> Result<(), Errors> {
        let ok = |x: f64, lo: f64, hi: f64| x.is_finite() && x > lo && x <= hi;
        if !ok(self.coefficient_kg_per_n_m, 0.0, 1e-3) {
            return Err(bad("wear_coefficient", format!("wear coefficient K_w must be above 0 and at most 1e-3 kg/(N·m), got {}", self.coefficient_kg_per_n_m)));
        }
        if !ok(self.band_width_m, 0.0, 0.2) {
            return Err(bad("band_width_mm", format!("wear band width must be above 0 and at most 200 mm, got {} mm", self.band_width_m * 1e3)));
        }
        if !ok(self.density_kg_m3, 100.0, 30000.0) {
            return Err(bad("density", format!("density must be between 100 and 30000 kg/m³, got {}", self.density_kg_m3)));
        }
        Ok(())
    }
}

/// A wear prediction's inputs. `WearInput::paper()` and `WearInput::feedback()`
/// give each mode's defaults (docs/wear.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WearInput {
    pub mode: Evolution,
    pub engine: Engine,
    pub law: WearLaw,
    /// The wheel–track run: speed, diameter, time step, excitation, contact.
    pub simulation: SimulationInput,
    pub bins: usize,
    /// Distance run, km. Paper mode: the simulated revolutions' wear is repeated
    /// to this distance; None there means the simulated revolutions alone.
    pub distance_km: Option<f64>,
    /// Revolutions simulated and mapped (paper mode), or simulated per distance step (feedback).
    pub revolutions: usize,
    /// Feedback: the distance step, km.
    pub step_km: f64,
    /// Feedback (time domain): revolutions run before wear is counted, to let the
    /// response to the profile settle.
    pub settle_revolutions: usize,
    /// Level of each order of the wheels' initial roughness (orders 1 … simulation's
    /// roughness_max_order), dB re 1 µm rms; None: round wheels.
    pub initial_roughness_db: Option<f64>,
    pub max_order: u32,
    /// The dominant order is the largest of orders `dominant_min_order` … max_order:
    /// high-order polygons; the low orders (eccentricity, ovality, run-out) are
    /// in the spectrum but not candidates.
    pub dominant_min_order: u32,
}

impl Default for WearInput {
    fn default() -> Self {
        Self::paper()
    }
}

/// Mean traction creepage of the wear runs: makes the mean friction work F_x ξ
/// = G a b C11 ξ0² = 0.42 N that domain.md's 0.05 mm per 10,000 km rests on.
pub const WEAR_TRACTION_CREEPAGE: f64 = 1.444e-4;

impl WearInput {
    /// The paper's procedure: a transient run from zero initial conditions — the
    /// wheelset undeflected, the wheel load and the unbalance (0.1 mm on each
    /// wheel) switched on at t = 0 — on smooth wheels and rails. The start rings
    /// every mode; the first revolution, in which most of them die out, is not
    /// mapped; the next 20 are. The lightly damped third vertical bending mode
    /// keeps ringing through them: that is the constant-frequency vibration whose
    /// wear lands on the same places every revolution only when f1/f2 is whole.
    /// Their wear is repeated to 10,000 km (no feedback).
    pub fn paper() -> Self {
        Self {
            mode: Evolution::Paper,
            engine: Engine::TimeDomain,
            law: WearLaw::default(),
            simulation: SimulationInput {
                eccentricity_m: 1e-4,
                traction_creepage: WEAR_TRACTION_CREEPAGE,
                start: Start::Rest,
                ..SimulationInput::default()
            },
            bins: DEFAULT_BINS,
            distance_km: Some(10_000.0),
            revolutions: 20,
            step_km: 5000.0,
            settle_revolutions: 1,
            initial_roughness_db: None,
            max_order: 60,
            dominant_min_order: 10,
        }
    }

    /// The long-term loop: wheels with a seeded 0 dB re 1 µm roughness per order
    /// (orders 1 … 60), 50,000 km in steps of 5,000 km, 8 revolutions counted per
    /// step after 10 to settle, starting from the steady unbalance response.
    pub fn feedback() -> Self {
        Self {
            mode: Evolution::Feedback,
            distance_km: Some(50_000.0),
            revolutions: 8,
            settle_revolutions: 10,
            initial_roughness_db: Some(0.0),
            simulation: SimulationInput { start: Start::SteadyUnbalance, ..Self::paper().simulation },
            ..Self::paper()
        }
    }

    pub fn check(&self) -> Result<(), Errors> {
        self.law.check()?;
        crate::wheel_rail::check_input(&SimulationInput { duration_s: 1.0, ..self.simulation.clone() })?;
        if !(16..=MAX_BINS).contains(&self.bins) {
            return Err(bad("bins", format!("angular bins must be 16 to {MAX_BINS}, got {}", self.bins)));
        }
        if self.revolutions == 0 || self.revolutions > MAX_SIMULATED_REVOLUTIONS {
            return Err(bad("revolutions", format!("revolutions simulated must be 1 to {MAX_SIMULATED_REVOLUTIONS}, got {}", self.revolutions)));
        }
        if self.settle_revolutions > MAX_SIMULATED_REVOLUTIONS {
            return Err(bad("settle_revolutions", format!("settling revolutions must be at most {MAX_SIMULATED_REVOLUTIONS}, got {}", self.settle_revolutions)));
        }
        if let Some(d) = self.distance_km {
            if !(d.is_finite() && d > 0.0 && d <= MAX_DISTANCE_KM) {
                return Err(bad("distance_km", format!("distance must be above 0 and at most {MAX_DISTANCE_KM} km, got {d}")));
            }
        }
        if self.mode == Evolution::Feedback {
            if !(self.step_km.is_finite() && self.step_km > 0.0) {
                return Err(bad("step_km", format!("distance step must be above 0 km, got {}", self.step_km)));
            }
            let steps = (self.distance_km.unwrap_or(self.step_km) / self.step_km).ceil();
            if steps > MAX_STEPS as f64 {
                return Err(Error::limit("step_km", format!("{steps} distance steps is more than the {MAX_STEPS} allowed: lengthen the step or shorten the distance")).into());
            }
            if self.engine == Engine::Frequency && self.simulation.traction_creepage == 0.0 {
                return Err(bad("traction_creepage", "the frequency-domain growth needs a mean traction creepage: with none, wear is quadratic in the vibration (use the time domain)"));
            }
        }
        if let Some(l) = self.initial_roughness_db {
            if !(l.is_finite() && (-60.0..=40.0).contains(&l)) {
                return Err(bad("initial_roughness_db", format!("initial roughness must be between -60 and 40 dB re 1 µm, got {l}")));
            }
        }
        if self.dominant_min_order == 0 || self.dominant_min_order > self.max_order {
            return Err(bad("dominant_min_order", format!("the lowest order searched for the dominant one must be 1 to the highest order {}, got {}", self.max_order, self.dominant_min_order)));
        }
        if self.max_order == 0 || self.max_order > MAX_ORDER || self.max_order as usize >= self.bins / 2 {
            return Err(bad("max_order", format!("highest order must be 1 to {} (and below half the bins), got {}", MAX_ORDER.min(self.bins as u32 / 2 - 1), self.max_order)));
        }
        Ok(())
    }
}

fn bad(field: &str, msg: impl Into<String>) -> Errors {
    Error::new(field, msg).into()
}

/// One wheel's predicted profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelWear {
    pub node: usize,
    /// Radius deviation on the bins, mean removed, µm (worn places negative).
    pub profile_um: Vec<f64>,
    pub orders: Vec<OrderLevel>,
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    /// Mean radius worn off, µm.
    pub mean_wear_um: f64,
}

/// The profile after each distance step (feedback), or after the run (paper).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GrowthStep {
    pub distance_km: f64,
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    /// Amplitude of orders 1 … max_order of the first wheel, µm.
    pub amplitudes_um: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WearReport {
    pub speed_kmh: f64,
    pub diameter_mm: f64,
    pub rotation_frequency_hz: f64,
    pub mode: Evolution,
    pub engine: Engine,
    pub law: String,
    /// First wheel (the command line's contract).
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    pub orders: Vec<OrderLevel>,
    pub profile_um: Vec<f64>,
    pub wheels: Vec<WheelWear>,
    pub growth: Vec<GrowthStep>,
    pub distance_km: f64,
    pub revolutions_simulated: usize,
    pub time_step_s: f64,
    pub coordinates: usize,
    pub contact_losses: usize,
    pub notes: Vec<String>,
}

/// Revolutions of the wheel in `distance_km`.
pub fn revolutions_in(distance_km: f64, diameter_m: f64) -> f64 {
    distance_km * 1e3 / (PI * diameter_m)
}

/// Adds one step's wear to the bin under the contact: the step rolls over the
/// fraction Ω Δt M / 2π of a bin, so a bin gains one passage per revolution.
struct Bins {
    wear_m: Vec<Vec<f64>>,
    weight: f64,
}

impl Bins {
    fn new(wheels: usize, bins: usize, spin_rad_s: f64, dt: f64) -> Self {
        Self { wear_m: vec![vec![0.0; bins]; wheels], weight: spin_rad_s * dt * bins as f64 / (2.0 * PI) }
    }
    fn add(&mut self, s: &ContactSample, depth_m: f64) {
        let m = self.wear_m[s.wheel].len();
        let k = ((s.angle_rad / (2.0 * PI) * m as f64) as usize).min(m - 1);
        self.wear_m[s.wheel][k] += depth_m * self.weight;
    }
}

fn dominant(orders: &[OrderLevel], min_order: u32) -> (u32, f64) {
    orders.iter().filter(|o| o.order >= min_order).max_by(|a, b| a.amplitude_um.total_cmp(&b.amplitude_um)).map(|o| (o.order, o.amplitude_um)).unwrap_or((0, 0.0))
}

fn mean_free_um(profile_m: &[f64]) -> (Vec<f64>, f64) {
    let mean = profile_m.iter().sum::<f64>() / profile_m.len() as f64;
    (profile_m.iter().map(|x| (x - mean) * 1e6).collect(), mean * 1e6)
}

/// The wheels' initial profiles: seeded roughness per wheel (seed, seed + 1, …), or round.
fn initial_profiles(input: &WearInput, wheels: usize) -> Vec<WheelProfile> {
    (0..wheels)
        .map(|w| match input.initial_roughness_db {
            Some(l) => WheelProfile::from_roughness(
                &Roughness::seeded(l, input.simulation.roughness_max_order, input.simulation.seed.wrapping_add(w as u64)),
                input.bins,
            ),
            None => WheelProfile { radius_deviation_m: vec![0.0; input.bins] },
        })
        .collect()
}

/// Progress of a long computation: called with the fraction done (0 … 1); return
/// false to stop (the computation then ends with an error saying so).
pub type Progress<'a> = &'a mut dyn FnMut(f64) -> bool;

/// Predicts the wheels' profiles at one speed.
pub fn predict(model: &RotorModel, input: &WearInput) -> Result<WearReport, Errors> {
    predict_with_progress(model, input, &mut |_| true)
}

pub fn predict_with_progress(model: &RotorModel, input: &WearInput, progress: Progress) -> Result<WearReport, Errors> {
    input.check()?;
    let track = WheelTrack::new(model, &input.simulation)?;
    let nodes = track.wheel_nodes();
    let nw = nodes.len();
    let diameter_m = 2.0 * track.radius_m;
    let per_rev = track.steps_per_revolution();
    let analyser = OrderAnalyser::new(input.bins);
    let orders_of = |p_m: &[f64]| {
        let (p_um, mean_um) = mean_free_um(p_m);
        let o = analyser.orders(&p_um, input.max_order, 0.0, Some(input.simulation.diameter_mm));
        (p_um, mean_um, o)
    };
    let step_record = |distance_km: f64, profile_m: &[f64]| {
        let (_, _, o) = orders_of(profile_m);
        let (n, a) = dominant(&o, input.dominant_min_order);
        GrowthStep { distance_km, dominant_order: n, dominant_amplitude_um: a, amplitudes_um: o.iter().map(|x| x.amplitude_um).collect() }
    };
    let mut notes = vec![input.law.describe()];
    let mut losses = 0usize;
    let mut simulated = 0usize;
    let mut growth = Vec::new();
    let mut profiles = initial_profiles(input, nw);
    let initial_mean: Vec<f64> = profiles.iter().map(|p| mean_free_um(&p.radius_deviation_m).1).collect();
    let distance_km;
    match input.mode {
        Evolution::Paper => {
            // One run from the input's start, its wear mapped onto the bins.
            let mut bins = Bins::new(nw, input.bins, track.spin_rad_s, track.time_step_s());
            let mut state = track.initial_state();
            let chunk = per_rev;
            let skip = per_rev * input.settle_revolutions;
            if skip > 0 {
                losses += track.run(&mut state, Some(&profiles), skip, |_| {})?.iter().sum::<usize>();
            }
            let total = per_rev * input.revolutions;
            let mut done = 0;
            while done < total {
                let n = chunk.min(total - done);
                let l = track.run(&mut state, Some(&profiles), n, |s| bins.add(s, input.law.depth_m(s.creep_force_n, s.creepage)))?;
                losses += l.iter().sum::<usize>();
                done += n;
                if !progress(done as f64 / total as f64) {
                    return Err(cancelled());
                }
            }
            simulated = input.settle_revolutions + input.revolutions;
            let scale = match input.distance_km {
                Some(d) => revolutions_in(d, diameter_m) / input.revolutions as f64,
                None => 1.0,
            };
            distance_km = input.distance_km.unwrap_or(input.revolutions as f64 * PI * diameter_m / 1e3);
            if scale != 1.0 {
                notes.push(format!(
                    "paper mode: the wear of {} simulated revolutions is repeated {:.4e} times to reach {} km (no feedback)",
                    input.revolutions, scale, distance_km
                ));
            }
            for (p, w) in profiles.iter_mut().zip(&bins.wear_m) {
                for (r, d) in p.radius_deviation_m.iter_mut().zip(w) {
                    *r -= d * scale;
                }
            }
            growth.push(step_record(distance_km, &profiles[0].radius_deviation_m));
        }
        Evolution::Feedback => {
            let total_km = input.distance_km.unwrap_or(input.step_km);
            let steps = (total_km / input.step_km).ceil().max(1.0) as usize;
            growth.push(step_record(0.0, &profiles[0].radius_deviation_m));
            match input.engine {
                Engine::TimeDomain => {
                    let mut state = track.initial_state();
                    let settle = per_rev * input.settle_revolutions;
                    let work = settle + steps * per_rev * input.revolutions;
                    if settle > 0 {
                        losses += track.run(&mut state, Some(&profiles), settle, |_| {})?.iter().sum::<usize>();
                    }
                    simulated += input.settle_revolutions;
                    let mut done_steps = settle;
                    let mut km = 0.0;
                    for _ in 0..steps {
                        let step = input.step_km.min(total_km - km);
                        let mut bins = Bins::new(nw, input.bins, track.spin_rad_s, track.time_step_s());
                        for _ in 0..input.revolutions {
                            losses += track
                                .run(&mut state, Some(&profiles), per_rev, |s| bins.add(s, input.law.depth_m(s.creep_force_n, s.creepage)))?
                                .iter()
                                .sum::<usize>();
                            simulated += 1;
                            done_steps += per_rev;
                            if !progress(done_steps as f64 / work as f64) {
                                return Err(cancelled());
                            }
                        }
                        let scale = revolutions_in(step, diameter_m) / input.revolutions as f64;
                        for (p, w) in profiles.iter_mut().zip(&bins.wear_m) {
                            for (r, d) in p.radius_deviation_m.iter_mut().zip(w) {
                                *r -= d * scale;
                            }
                        }
                        km += step;
                        growth.push(step_record(km, &profiles[0].radius_deviation_m));
                    }
                    distance_km = km;
                }
                Engine::Frequency => {
                    let g = Growth::new(&track, &input.law, input.max_order)?;
                    let mut coeffs: Vec<Vec<Complex<f64>>> = profiles.iter().map(|p| fourier(&p.radius_deviation_m, input.max_order)).collect();
                    let mut mean_wear = vec![0.0; nw];
                    let mut km = 0.0;
                    // Each distance step advances every order exactly: the linear law
                    // dR/dP = −A R − u over P passages is R ← e^(−A P) R − (…) u,
                    // the exponential of the augmented matrix [[−A P, −u P], [0, 0]].
                    for _ in 0..steps {
                        let step = input.step_km.min(total_km - km);
                        let passages = revolutions_in(step, diameter_m);
                        g.advance(&mut coeffs, passages);
                        for m in mean_wear.iter_mut() {
                            *m += g.mean_m * passages;
                        }
                        km += step;
                        // The orders' amplitudes are the coefficients' magnitudes.
                        let amplitudes_um: Vec<f64> = coeffs[0].iter().map(|c| c.norm() * 1e6).collect();
                        let (n, a) = amplitudes_um
                            .iter()
                            .enumerate()
                            .filter(|(i, _)| *i as u32 + 1 >= input.dominant_min_order)
                            .max_by(|x, y| x.1.total_cmp(y.1))
                            .map(|(i, a)| (i as u32 + 1, *a))
                            .unwrap_or((0, 0.0));
                        growth.push(GrowthStep { distance_km: km, dominant_order: n, dominant_amplitude_um: a, amplitudes_um });
                    }
                    for (p, c) in profiles.iter_mut().zip(&coeffs) {
                        p.radius_deviation_m = synthesise(c, input.bins);
                    }
                    for (p, m) in profiles.iter_mut().zip(&mean_wear) {
                        for r in p.radius_deviation_m.iter_mut() {
                            *r -= m;
                        }
                    }
                    notes.push("frequency-domain growth: linearised about the static state (unsaturated creep, no loss of contact); orders above the highest order are not followed".into());
                    distance_km = km;
                }
            }
        }
    }
    let wheels: Vec<WheelWear> = profiles
        .iter()
        .zip(&nodes)
        .zip(&initial_mean)
        .map(|((p, &node), m0)| {
            let (p_um, mean_um, o) = orders_of(&p.radius_deviation_m);
            let (n, a) = dominant(&o, input.dominant_min_order);
            WheelWear { node, profile_um: p_um, orders: o, dominant_order: n, dominant_amplitude_um: a, mean_wear_um: m0 - mean_um }
        })
        .collect();
    if input.mode == Evolution::Feedback && input.engine == Engine::TimeDomain {
        if let Some(w) = growth.windows(2).map(|w| (w[1].dominant_amplitude_um - w[0].dominant_amplitude_um).abs() / w[0].dominant_amplitude_um.max(1e-12)).reduce(f64::max) {
            if w > 0.5 {
                notes.push(format!("the dominant order changed by up to {:.0} % in one distance step: shorten the step for an accurate growth", w * 100.0));
            }
        }
    }
    if let Some(top) = growth.last().filter(|g| g.dominant_amplitude_um > LINEAR_LIMIT_UM) {
        notes.push(format!(
            "order {} has grown to {:.3e} µm: beyond about {LINEAR_LIMIT_UM} µm the linear contact and creep of this model no longer hold, read the growth as a warning, not an amplitude",
            top.dominant_order, top.dominant_amplitude_um
        ));
    }
    if losses > 0 {
        notes.push(format!("the wheels left the rail in {losses} time steps (contact force clipped to zero)"));
    }
    let first = wheels[0].clone();
    Ok(WearReport {
        speed_kmh: input.simulation.speed_kmh,
        diameter_mm: input.simulation.diameter_mm,
        rotation_frequency_hz: track.spin_rad_s / (2.0 * PI),
        mode: input.mode,
        engine: if input.mode == Evolution::Paper { Engine::TimeDomain } else { input.engine },
        law: input.law.describe(),
        dominant_order: first.dominant_order,
        dominant_amplitude_um: first.dominant_amplitude_um,
        orders: first.orders,
        profile_um: first.profile_um,
        wheels,
        growth,
        distance_km,
        revolutions_simulated: simulated,
        time_step_s: track.time_step_s(),
        coordinates: track.coordinates(),
        contact_losses: losses,
        notes,
    })
}

fn cancelled() -> Errors {
    Error::cancelled().into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_law_gives_domain_mds_wear_rate() {
        // domain.md: F_x ξ = 0.42 N, K_w 5.3e-9, b_w 20 mm → about 0.05 mm per 10,000 km on 920 mm.
        let law = WearLaw::default();
        let per_passage = law.depth_m(0.42, 1.0);
        let per_10000_km = per_passage * revolutions_in(10_000.0, 0.92);
        assert!((per_10000_km * 1e3 - 0.05).abs() < 0.005, "{} mm", per_10000_km * 1e3);
        // The default mean creepage makes that friction work.
        let c = crate::wheel_rail::contact::CreepLaw::paper().stiffness_n();
        assert!((c * WEAR_TRACTION_CREEPAGE * WEAR_TRACTION_CREEPAGE - 0.42).abs() < 0.005);
        let literal = WearLaw { form: WearForm::PaperLiteral, ..law };
        assert!((literal.depth_m(-100.0, 1e-4) / law.depth_m(-100.0, 1e-4) - 1e4).abs() < 1e-6);
    }
}
