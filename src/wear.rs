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
use crate::profile::{OrderAnalyser, OrderLevel};
use crate::rotor::RotorModel;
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

    fn check(&self) -> Result<(), Errors> {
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

/// Complex Fourier coefficients R_n of r(θ) = Σ Re(R_n e^(i n θ)), n = 1 … max_order.
fn fourier(profile_m: &[f64], max_order: u32) -> Vec<Complex<f64>> {
    let m = profile_m.len() as f64;
    (1..=max_order)
        .map(|n| {
            let c: Complex<f64> = profile_m
                .iter()
                .enumerate()
                .map(|(k, r)| Complex::from_polar(*r, -(n as f64) * 2.0 * PI * k as f64 / m))
                .sum();
            c * (2.0 / m)
        })
        .collect()
}

fn synthesise(coeffs: &[Complex<f64>], bins: usize) -> Vec<f64> {
    (0..bins)
        .map(|k| {
            let th = 2.0 * PI * k as f64 / bins as f64;
            coeffs.iter().enumerate().map(|(i, c)| (c * Complex::from_polar(1.0, (i + 1) as f64 * th)).re).sum()
        })
        .collect()
}

/// The linearised wear growth of each order at one speed: the wear per passage
/// W_i,n = Σ_j A_ij,n R_j,n (+ the unbalance's share at order 1) for profile
/// coefficients R_j,n.
///
/// A profile harmonic Re(R e^(i n θ)) under a contact angle θ = −Ω t pushes the
/// wheel with k_R Re(R̄ e^(i ω t)), ω = n Ω; the wheel's longitudinal response X
/// gives the creepage ξ' = Re(i ω X e^(i ω t)) / v and, about the mean creepage ξ0,
/// the wear β ξ' (β = dΔr/dξ); mapped back onto θ its coefficient is
/// β (−i ω / v) X̄.
pub struct Growth {
    /// a[n-1][i][j].
    a: Vec<Vec<Vec<Complex<f64>>>>,
    /// Order-1 wear of each wheel from the unbalance.
    unbalance: Vec<Complex<f64>>,
    /// Uniform wear per passage from the mean creepage, m.
    mean_m: f64,
}

impl Growth {
    pub fn new(track: &WheelTrack, law: &WearLaw, max_order: u32) -> Result<Self, Errors> {
        let input = track.input();
        let c = input.creep.stiffness_n();
        let xi0 = input.traction_creepage;
        let beta = law.slope_m(c, xi0);
        let v = track.speed_m_s;
        let k_r: Vec<f64> = track.contact_stiffness();
        let mut a = Vec::with_capacity(max_order as usize);
        let mut unbalance = Vec::new();
        for n in 1..=max_order {
            let w = n as f64 * track.spin_rad_s;
            let (h, xu) = track.longitudinal_response(w)?;
            let factor = Complex::new(0.0, -w / v) * beta;
            a.push(h.iter().map(|row| row.iter().zip(&k_r).map(|(hij, k)| factor * hij.conj() * *k).collect()).collect());
            if n == 1 {
                unbalance = xu.iter().map(|x| factor * x.conj()).collect();
            }
        }
        Ok(Self { a, unbalance, mean_m: law.depth_m(-c * xi0, xi0) })
    }

    /// Wear per passage for profile coefficients [wheel][order-1], and the uniform part per wheel.
    pub fn wear_per_passage(&self, coeffs: &[Vec<Complex<f64>>]) -> (Vec<Vec<Complex<f64>>>, Vec<f64>) {
        let nw = coeffs.len();
        let mut out = vec![vec![Complex::new(0.0, 0.0); self.a.len()]; nw];
        for (n, an) in self.a.iter().enumerate() {
            for i in 0..nw {
                out[i][n] = (0..nw).map(|j| an[i][j] * coeffs[j][n]).sum();
                if n == 0 {
                    out[i][0] += self.unbalance[i];
                }
            }
        }
        (out, vec![self.mean_m; nw])
    }

    /// Advances the coefficients [wheel][order-1] by `passages` passages exactly.
    pub fn advance(&self, coeffs: &mut [Vec<Complex<f64>>], passages: f64) {
        let nw = coeffs.len();
        for (n, an) in self.a.iter().enumerate() {
            let mut b = nalgebra::DMatrix::<Complex<f64>>::zeros(nw + 1, nw + 1);
            for i in 0..nw {
                for j in 0..nw {
                    b[(i, j)] = -an[i][j] * passages;
                }
                if n == 0 {
                    b[(i, nw)] = -self.unbalance[i] * passages;
                }
            }
            // Keep the exponential finite (and nalgebra's Padé solve well posed): a
            // growth beyond e^500 is frozen there; the report already says that
            // anything above LINEAR_LIMIT_UM is outside the model.
            let norm = b.iter().map(|z| z.norm()).fold(0.0, f64::max);
            if !norm.is_finite() {
                continue;
            }
            if norm > 500.0 {
                b *= Complex::new(500.0 / norm, 0.0);
            }
            let e = expm(&b);
            let old: Vec<Complex<f64>> = (0..nw).map(|j| coeffs[j][n]).collect();
            for i in 0..nw {
                let c = (0..nw).map(|j| e[(i, j)] * old[j]).sum::<Complex<f64>>() + e[(i, nw)];
                // Bounded so that numbers stay finite however far the run goes.
                coeffs[i][n] = if c.norm() > AMPLITUDE_BOUND_M { c * (AMPLITUDE_BOUND_M / c.norm()) } else { c };
            }
        }
    }
}

/// e^B by scaling and squaring with a Taylor series (‖B / 2^s‖ ≤ 1/2, 18 terms:
/// truncation below 1e-22 relative). Small matrices only (wheels + 1 on a side).
fn expm(b: &nalgebra::DMatrix<Complex<f64>>) -> nalgebra::DMatrix<Complex<f64>> {
    let n = b.nrows();
    let norm = (0..n).map(|i| b.row(i).iter().map(|z| z.norm()).sum::<f64>()).fold(0.0, f64::max);
    let s = if norm > 0.5 { (norm / 0.5).log2().ceil() as i32 } else { 0 };
    let a = b * Complex::new(0.5f64.powi(s), 0.0);
    let id = nalgebra::DMatrix::<Complex<f64>>::identity(n, n);
    let (mut term, mut sum) = (id.clone(), id);
    for k in 1..=18 {
        term = &term * &a * Complex::new(1.0 / k as f64, 0.0);
        sum += &term;
    }
    for _ in 0..s {
        sum = &sum * &sum;
    }
    sum
}

/// A sweep's inputs: speeds START:STOP:COUNT and one wear prediction per speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepInput {
    pub speeds_kmh: Vec<f64>,
    pub wear: WearInput,
}

/// Most speeds in one sweep.
pub const MAX_SWEEP_SPEEDS: usize = 400;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepReport {
    pub speeds_kmh: Vec<f64>,
    pub dominant_order: Vec<u32>,
    pub dominant_amplitude_um: Vec<f64>,
    /// Amplitude of orders 1 … max_order at each speed (first wheel), µm: the heat map.
    pub amplitudes_um: Vec<Vec<f64>>,
    pub max_order: u32,
    pub diameter_mm: f64,
    pub mode: Evolution,
    pub engine: Engine,
    pub law: String,
    pub distance_km: f64,
    pub notes: Vec<String>,
}

/// Speeds from "START:STOP:COUNT" (km/h).
pub fn parse_speed_range(text: &str) -> Result<Vec<f64>, Errors> {
    let parts: Vec<&str> = text.split(':').collect();
    let err = || bad("speeds_kmh", format!("speeds must be START:STOP:COUNT in km/h, for example 240:350:111, got '{}'", crate::limits::clip(text)));
    if parts.len() != 3 {
        return Err(err());
    }
    let a: f64 = parts[0].trim().parse().map_err(|_| err())?;
    let b: f64 = parts[1].trim().parse().map_err(|_| err())?;
    let n: usize = parts[2].trim().parse().map_err(|_| err())?;
    if n == 0 || n > MAX_SWEEP_SPEEDS {
        return Err(bad("speeds_kmh", format!("a sweep has 1 to {MAX_SWEEP_SPEEDS} speeds, got {n}")));
    }
    if !(a.is_finite() && b.is_finite()) || b < a {
        return Err(bad("speeds_kmh", format!("the sweep must run from a lower to a higher speed, got {a} to {b} km/h")));
    }
    Ok(if n == 1 { vec![a] } else { (0..n).map(|k| a + (b - a) * k as f64 / (n - 1) as f64).collect() })
}

/// Speeds from `from_kmh` to `to_kmh` every `step_kmh` (the last one included when it lands on `to_kmh`).
pub fn speeds_by_step(from_kmh: f64, to_kmh: f64, step_kmh: f64) -> Result<Vec<f64>, Errors> {
    crate::limits::SPEED_KMH.check("sweep_from_kmh", from_kmh)?;
    crate::limits::SPEED_KMH.check("sweep_to_kmh", to_kmh)?;
    if to_kmh <= from_kmh {
        return Err(bad("sweep_to_kmh", format!("the sweep must end above where it starts ({from_kmh} km/h), got {to_kmh} km/h")));
    }
    if !(step_kmh.is_finite() && step_kmh > 0.0) {
        return Err(bad("sweep_step_kmh", format!("the speed step must be above 0 km/h, got {step_kmh}")));
    }
    let n = ((to_kmh - from_kmh) / step_kmh + 1e-9).floor() as usize + 1;
    if n > MAX_SWEEP_SPEEDS {
        return Err(bad("sweep_step_kmh", format!("{n} speeds is more than the {MAX_SWEEP_SPEEDS} a sweep may have: lengthen the step")));
    }
    Ok((0..n).map(|k| from_kmh + step_kmh * k as f64).collect())
}

/// Predicted profiles side by side: `angle_deg`, then one column per prediction.
pub fn profiles_csv(reports: &[WearReport]) -> Result<String, Errors> {
    let Some(first) = reports.first() else { return Err(bad("reports", "no predictions to export")) };
    let m = first.profile_um.len();
    if reports.iter().any(|r| r.profile_um.len() != m) {
        return Err(bad("reports", "the predictions have different numbers of bins"));
    }
    let mut out = String::from("angle_deg");
    for r in reports {
        out.push_str(&format!(",deviation_um_{:.1}kmh_{}", r.speed_kmh, match r.mode { Evolution::Paper => "paper", Evolution::Feedback => "feedback" }));
    }
    out.push('\n');
    for k in 0..m {
        out.push_str(&format!("{:.4}", 360.0 * k as f64 / m as f64));
        for r in reports {
            out.push_str(&format!(",{:.6e}", r.profile_um[k]));
        }
        out.push('\n');
    }
    Ok(out)
}

/// A sweep as CSV: speed, dominant order, its amplitude, and every order's amplitude (µm).
pub fn sweep_csv(r: &SweepReport) -> String {
    let mut out = String::from("speed_kmh,dominant_order,dominant_amplitude_um");
    for n in 1..=r.max_order {
        out.push_str(&format!(",order{n}_amplitude_um"));
    }
    out.push('\n');
    for i in 0..r.dominant_order.len() {
        out.push_str(&format!("{:.3},{},{:.6e}", r.speeds_kmh[i], r.dominant_order[i], r.dominant_amplitude_um[i]));
        for a in &r.amplitudes_um[i] {
            out.push_str(&format!(",{a:.6e}"));
        }
        out.push('\n');
    }
    out
}

/// A wear sweep that runs one speed per call, so a Web Worker can report
/// progress and be cancelled between speeds.
pub struct Sweep {
    model: RotorModel,
    input: SweepInput,
    next: usize,
    report: SweepReport,
}

impl Sweep {
    pub fn new(model: &RotorModel, input: &SweepInput) -> Result<Self, Errors> {
        let n = input.speeds_kmh.len();
        if n == 0 || n > MAX_SWEEP_SPEEDS {
            return Err(bad("speeds_kmh", format!("a sweep has 1 to {MAX_SWEEP_SPEEDS} speeds, got {n}")));
        }
        for &v in &input.speeds_kmh {
            crate::limits::SPEED_KMH.check("speeds_kmh", v)?;
        }
        model.validate()?;
        input.wear.check()?;
        let w = &input.wear;
        Ok(Self {
            model: model.clone(),
            input: input.clone(),
            next: 0,
            report: SweepReport {
                speeds_kmh: input.speeds_kmh.clone(),
                dominant_order: Vec::with_capacity(n),
                dominant_amplitude_um: Vec::with_capacity(n),
                amplitudes_um: Vec::with_capacity(n),
                max_order: w.max_order,
                diameter_mm: w.simulation.diameter_mm,
                mode: w.mode,
                engine: if w.mode == Evolution::Paper { Engine::TimeDomain } else { w.engine },
                law: w.law.describe(),
                distance_km: 0.0,
                notes: Vec::new(),
            },
        })
    }

    pub fn len(&self) -> usize {
        self.input.speeds_kmh.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn done(&self) -> usize {
        self.next
    }

    /// Computes the next speed; false once every speed is done.
    pub fn step(&mut self) -> Result<bool, Errors> {
        let Some(&v) = self.input.speeds_kmh.get(self.next) else { return Ok(false) };
        let mut w = self.input.wear.clone();
        w.simulation.speed_kmh = v;
        let r = predict(&self.model, &w)?;
        self.report.dominant_order.push(r.dominant_order);
        self.report.dominant_amplitude_um.push(r.dominant_amplitude_um);
        self.report.amplitudes_um.push(r.orders.iter().map(|o| o.amplitude_um).collect());
        self.report.distance_km = r.distance_km;
        for n in r.notes.into_iter() {
            // Notes that hold at every speed once, the others with their speed.
            let general = n.starts_with("frequency-domain growth") || n.starts_with("Δr =");
            let note = if general { n } else { format!("{v:.1} km/h: {n}") };
            if self.report.notes.len() < 20 && !self.report.notes.contains(&note) {
                self.report.notes.push(note);
            }
        }
        self.next += 1;
        Ok(self.next < self.len())
    }

    pub fn report(&self) -> &SweepReport {
        &self.report
    }
}

/// Runs a whole sweep.
pub fn sweep(model: &RotorModel, input: &SweepInput) -> Result<SweepReport, Errors> {
    let mut s = Sweep::new(model, input)?;
    while s.step()? {}
    Ok(s.report.clone())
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
        let c = crate::contact::CreepLaw::paper().stiffness_n();
        assert!((c * WEAR_TRACTION_CREEPAGE * WEAR_TRACTION_CREEPAGE - 0.42).abs() < 0.005);
        let literal = WearLaw { form: WearForm::PaperLiteral, ..law };
        assert!((literal.depth_m(-100.0, 1e-4) / law.depth_m(-100.0, 1e-4) - 1e4).abs() < 1e-6);
    }

    #[test]
    fn matrix_exponential_of_known_cases() {
        use nalgebra::DMatrix;
        // Diagonal: e^(−3), e^(2i); a nilpotent block: e^[[0,1],[0,0]] = [[1,1],[0,1]].
        let d = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![Complex::new(-3.0, 0.0), Complex::new(0.0, 2.0)]));
        let e = expm(&d);
        assert!((e[(0, 0)].re - (-3.0f64).exp()).abs() < 1e-15);
        assert!((e[(1, 1)] - Complex::from_polar(1.0, 2.0)).norm() < 1e-14);
        let nil = DMatrix::from_row_slice(2, 2, &[Complex::new(0.0, 0.0), Complex::new(1.0, 0.0), Complex::new(0.0, 0.0), Complex::new(0.0, 0.0)]);
        let e = expm(&nil);
        assert!((e[(0, 1)].re - 1.0).abs() < 1e-15 && (e[(0, 0)].re - 1.0).abs() < 1e-15);
        // Large norm: e^(−400) stays finite and tiny; a rotation by 300 rad stays on the unit circle.
        let big = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![Complex::new(-400.0, 0.0), Complex::new(0.0, 300.0)]));
        let e = expm(&big);
        assert!(e[(0, 0)].norm() < 1e-150 && (e[(1, 1)] - Complex::from_polar(1.0, 300.0)).norm() < 1e-9);
    }

    #[test]
    fn fourier_round_trip() {
        let p: Vec<f64> = (0..720).map(|k| 2e-6 * (23.0 * 2.0 * PI * k as f64 / 720.0 + 0.3).cos()).collect();
        let c = fourier(&p, 60);
        assert!((c[22].norm() - 2e-6).abs() < 1e-15 && (c[22].arg() - 0.3).abs() < 1e-9);
        let back = synthesise(&c, 720);
        assert!(back.iter().zip(&p).all(|(a, b)| (a - b).abs() < 1e-15));
    }

    #[test]
    fn sweep_ranges_parse() {
        assert_eq!(parse_speed_range("240:350:111").unwrap().len(), 111);
        assert_eq!(parse_speed_range("240:350:111").unwrap()[1], 241.0);
        for bad in ["240:350", "350:240:10", "a:b:c", "240:350:0", "240:350:100000"] {
            assert!(parse_speed_range(bad).is_err(), "{bad}");
        }
    }
}
