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
//!
//! One file per evolution engine: `paper.rs` (the paper's mode), `time_domain.rs`
//! and `frequency.rs` (the feedback loop's two engines); `law.rs` is the wear
//! law. This file holds the input and its checks, what the engines share (the
//! mapping of each time step's wear onto the bins, the order analysis of a
//! profile, the distance steps) and the prediction they add up to.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};
use crate::measured::{OrderAnalyser, OrderLevel};
use crate::rotor::RotorModel;
use crate::wheel_rail::{ContactSample, Roughness, SimulationInput, WheelProfile, WheelTrack};

mod frequency;
mod law;
mod paper;
mod time_domain;

pub use frequency::{DrivingMode, Growth};
pub use law::{WearForm, WearLaw};

/// Most bins.
pub const MAX_BINS: usize = 4096;
/// Most revolutions simulated in one run.
pub const MAX_SIMULATED_REVOLUTIONS: usize = 400;
/// Most distance steps of the feedback loop.
pub const MAX_STEPS: usize = 200;
/// Longest distance, m (2 million km: about 6 reprofiling intervals of a high-speed wheel).
pub const MAX_DISTANCE_M: f64 = 2.0e9;
/// The frequency engine holds an order's amplitude at this bound, m: the wheel
/// would leave the rail near the static contact deflection (3.5 mm under 70 kN
/// on 20 MN/m), long before; the linear growth means nothing there.
pub const AMPLITUDE_BOUND_M: f64 = 1e-3;
/// Highest order reported.
pub const MAX_ORDER: u32 = 120;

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

/// A wear prediction's inputs, in SI: the run, the distances and the
/// [`WearSettings`]. The application's `app::wear::WearInput` embeds the same
/// settings beside the run and the distances in the units people type (km/h, mm,
/// km), with each mode's defaults, and converts to this.
#[derive(Debug, Clone, PartialEq)]
pub struct WearInput {
    /// The mode, engine, law, bins, revolutions and orders.
    pub settings: WearSettings,
    /// The wheel–track run: speed, diameter, time step, excitation, contact.
    pub simulation: SimulationInput,
    /// Distance run, m. Paper mode: the simulated revolutions' wear is repeated
    /// to this distance; None there means the simulated revolutions alone.
    pub distance_m: Option<f64>,
    /// Feedback: the distance step, m.
    pub step_m: f64,
}

impl WearInput {
    /// This prediction with other settings (`change` edits a copy of them).
    pub fn with(&self, change: impl FnOnce(&mut WearSettings)) -> Self {
        let mut s = self.clone();
        change(&mut s.settings);
        s
    }
}

/// Angular bins around the circumference by default (0.5°).
pub const DEFAULT_BINS: usize = 720;

/// A wear prediction's settings that have no unit to convert: the same in the
/// core and in the application's JSON (flattened there). The default is the
/// paper mode's (docs/wear.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WearSettings {
    pub mode: Evolution,
    pub engine: Engine,
    pub law: WearLaw,
    pub bins: usize,
    /// Revolutions simulated and mapped (paper mode), or simulated per distance step (feedback).
    pub revolutions: usize,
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
    /// Feedback, frequency engine: the modes whose motion wears the wheel (names of
    /// the run's modal coordinates, as `Growth::restricted` takes them); empty: all.
    pub modes_in_loop: Vec<String>,
}

impl Default for WearSettings {
    fn default() -> Self {
        Self {
            mode: Evolution::Paper,
            engine: Engine::TimeDomain,
            law: WearLaw::default(),
            bins: DEFAULT_BINS,
            revolutions: 20,
            settle_revolutions: 1,
            initial_roughness_db: None,
            max_order: 60,
            dominant_min_order: 10,
            modes_in_loop: Vec::new(),
        }
    }
}

/// Mean traction creepage of the wear runs: makes the mean friction work F_x ξ
/// = G a b C11 ξ0² = 0.42 N that domain.md's 0.05 mm per 10,000 km rests on.
pub const WEAR_TRACTION_CREEPAGE: f64 = 1.444e-4;

impl WearInput {
    /// Checks the whole input in SI (fields named as in this type). The
    /// application checks the quantities it takes in other units first, in its
    /// units, and calls the unit-free parts below in the same order.
    pub fn check(&self) -> Result<(), Errors> {
        self.settings.law.check()?;
        crate::wheel_rail::check_input(&self.simulation.with(|r| r.duration_s = 1.0))?;
        self.check_runs()?;
        self.check_distance()?;
        self.check_engine()?;
        self.check_orders()
    }

    /// Bins, revolutions simulated and settling revolutions.
    pub fn check_runs(&self) -> Result<(), Errors> {
        if !(16..=MAX_BINS).contains(&self.settings.bins) {
            return Err(bad("bins", format!("angular bins must be 16 to {MAX_BINS}, got {}", self.settings.bins)));
        }
        if self.settings.revolutions == 0 || self.settings.revolutions > MAX_SIMULATED_REVOLUTIONS {
            return Err(bad("revolutions", format!("revolutions simulated must be 1 to {MAX_SIMULATED_REVOLUTIONS}, got {}", self.settings.revolutions)));
        }
        if self.settings.settle_revolutions > MAX_SIMULATED_REVOLUTIONS {
            return Err(bad("settle_revolutions", format!("settling revolutions must be at most {MAX_SIMULATED_REVOLUTIONS}, got {}", self.settings.settle_revolutions)));
        }
        Ok(())
    }

    /// The distance, m, and in feedback the distance step, m, and the number of steps.
    pub fn check_distance(&self) -> Result<(), Errors> {
        if let Some(d) = self.distance_m {
            if !(d.is_finite() && d > 0.0 && d <= MAX_DISTANCE_M) {
                return Err(bad("distance_m", format!("distance must be above 0 and at most {MAX_DISTANCE_M} m, got {d}")));
            }
        }
        if self.settings.mode == Evolution::Feedback {
            if !(self.step_m.is_finite() && self.step_m > 0.0) {
                return Err(bad("step_m", format!("distance step must be above 0 m, got {}", self.step_m)));
            }
            let steps = (self.distance_m.unwrap_or(self.step_m) / self.step_m).ceil();
            if steps > MAX_STEPS as f64 {
                return Err(Error::limit("step_m", format!("{steps} distance steps is more than the {MAX_STEPS} allowed: lengthen the step or shorten the distance")).into());
            }
        }
        Ok(())
    }

    /// The frequency engine needs a mean traction creepage.
    pub fn check_engine(&self) -> Result<(), Errors> {
        if !self.settings.modes_in_loop.is_empty() && !(self.settings.mode == Evolution::Feedback && self.settings.engine == Engine::Frequency) {
            return Err(bad("modes_in_loop", "restricting the loop to chosen modes needs the feedback mode's frequency engine (the time domain wears with every mode)"));
        }
        if self.settings.modes_in_loop.len() > crate::rotor::model::MAX_MODAL_DAMPING {
            return Err(bad("modes_in_loop", format!("at most {} modes in the loop, got {}", crate::rotor::model::MAX_MODAL_DAMPING, self.settings.modes_in_loop.len())));
        }
        if self.settings.mode == Evolution::Feedback && self.settings.engine == Engine::Frequency && self.simulation.run.traction_creepage == 0.0 {
            return Err(bad("traction_creepage", "the frequency-domain growth needs a mean traction creepage: with none, wear is quadratic in the vibration (use the time domain)"));
        }
        Ok(())
    }

    /// The initial roughness and the orders analysed.
    pub fn check_orders(&self) -> Result<(), Errors> {
        if let Some(l) = self.settings.initial_roughness_db {
            if !(l.is_finite() && (-60.0..=40.0).contains(&l)) {
                return Err(bad("initial_roughness_db", format!("initial roughness must be between -60 and 40 dB re 1 µm, got {l}")));
            }
        }
        if self.settings.dominant_min_order == 0 || self.settings.dominant_min_order > self.settings.max_order {
            return Err(bad("dominant_min_order", format!("the lowest order searched for the dominant one must be 1 to the highest order {}, got {}", self.settings.max_order, self.settings.dominant_min_order)));
        }
        if self.settings.max_order == 0 || self.settings.max_order > MAX_ORDER || self.settings.max_order as usize >= self.settings.bins / 2 {
            return Err(bad("max_order", format!("highest order must be 1 to {} (and below half the bins), got {}", MAX_ORDER.min(self.settings.bins as u32 / 2 - 1), self.settings.max_order)));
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
    /// Orders 1 … max_order (without wavelengths: the application adds them in its unit).
    pub orders: Vec<OrderLevel>,
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    /// Mean radius worn off, µm.
    pub mean_wear_um: f64,
}

/// The first wheel's profile after each distance step (feedback), or after the run (paper).
#[derive(Debug, Clone, PartialEq)]
pub struct GrowthStep {
    /// Distance run, m.
    pub distance_m: f64,
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    /// Amplitude of orders 1 … max_order of the first wheel, µm.
    pub amplitudes_um: Vec<f64>,
    /// Feedback: the vibration creepage the profiles make (every order's, summed,
    /// the largest wheel's) over the mean creepage ([`Growth::creepage_ratio`]).
    /// Above 1 the linear growth is no longer a prediction: the loop stops there.
    pub creepage_ratio: Option<f64>,
}

impl GrowthStep {
    fn with_creepage_ratio(self, ratio: f64) -> Self {
        Self { creepage_ratio: Some(ratio), ..self }
    }

    /// Whether the step is within the linear model (always, where no ratio is known).
    pub fn within_model(&self) -> bool {
        self.creepage_ratio.is_none_or(|r| r <= 1.0)
    }
}

/// A prediction at one speed: the worn wheels, the growth, and what the run
/// did. The application's report adds its units and notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    pub rotation_frequency_hz: f64,
    pub mode: Evolution,
    /// The engine that ran (the time domain in paper mode).
    pub engine: Engine,
    pub wheels: Vec<WheelWear>,
    pub growth: Vec<GrowthStep>,
    /// Distance run, m.
    pub distance_m: f64,
    pub revolutions_simulated: usize,
    pub time_step_s: f64,
    /// Degrees of freedom integrated.
    pub coordinates: usize,
    /// Time steps in which a wheel left the rail, all wheels.
    pub contact_losses: usize,
    /// Paper mode: how many times the simulated revolutions' wear was taken off
    /// to reach the distance (1: once, as simulated; always 1 in feedback).
    pub repeated: f64,
    /// Feedback: each order's (1 … max_order) fastest linear growth, per metre
    /// rolled (the largest real part of the eigenvalues of −A_n over the
    /// distance of one passage; negative: the order wears away). Empty in paper mode.
    pub growth_rates_per_m: Vec<f64>,
    /// Feedback: the mode that drives each growing order most ([`Growth::driving_mode`]).
    pub driving_modes: Vec<Option<DrivingMode>>,
    /// Feedback: the distance asked for, m, when the loop stopped before it
    /// because the linear model's limit was passed ([`GrowthStep::creepage_ratio`]).
    pub stopped_short_of_m: Option<f64>,
}

/// Revolutions of a wheel of diameter `diameter_m` in `distance_m`.
pub fn revolutions_in(distance_m: f64, diameter_m: f64) -> f64 {
    distance_m / (PI * diameter_m)
}

/// Adds one step's wear to the bin under the contact: the step rolls over the
/// fraction Ω Δt M / 2π of a bin, so a bin gains one passage per revolution.
///
/// Only the departure from a uniform depth `base_m` per passage is binned (the
/// mean creepage's wear, known exactly): time steps fall on the grid with a
/// spacing that is not a whole fraction of it, so a binned uniform wear comes
/// back with spurious orders (up to 1.3e-3 of the mean wear per order with the
/// whole depth binned); the uniform part is counted apart, exactly.
struct Bins {
    wear_m: Vec<Vec<f64>>,
    weight: f64,
    base_m: f64,
}

impl Bins {
    fn new(wheels: usize, bins: usize, spin_rad_s: f64, dt: f64, base_m: f64) -> Self {
        Self { wear_m: vec![vec![0.0; bins]; wheels], weight: spin_rad_s * dt * bins as f64 / (2.0 * PI), base_m }
    }
    /// The profile is read at the grid angles kΔ by linear interpolation
    /// (`WheelProfile::at`), so the wear is deposited on the same grid with the
    /// same weights (linear, "cloud in cell"): a passage at θ = (k + t)Δ puts
    /// (1 − t) of its wear on point k and t on point k + 1. Depositing a whole
    /// bin's wear at point k would place it half a bin early (a phase error of
    /// nπ/M at order n).
    fn add(&mut self, s: &ContactSample, depth_m: f64) {
        let wear = &mut self.wear_m[s.wheel];
        let m = wear.len();
        let x = s.angle_rad.rem_euclid(2.0 * PI) / (2.0 * PI) * m as f64;
        let k = (x.floor() as usize).min(m - 1);
        let t = (x - k as f64).clamp(0.0, 1.0);
        let d = (depth_m - self.base_m) * self.weight;
        wear[k] += d * (1.0 - t);
        wear[(k + 1) % m] += d * t;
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
        .map(|w| match input.settings.initial_roughness_db {
            Some(l) => WheelProfile::from_roughness(
                &Roughness::seeded(l, input.simulation.run.roughness_max_order, input.simulation.run.seed.wrapping_add(w as u64)),
                input.settings.bins,
            ),
            None => WheelProfile { radius_deviation_m: vec![0.0; input.settings.bins] },
        })
        .collect()
}

/// Progress of a long computation: called with the fraction done (0 … 1); return
/// false to stop (the computation then ends with an error saying so).
pub type Progress<'a> = &'a mut dyn FnMut(f64) -> bool;

/// Predicts the wheels' profiles at one speed.
pub fn predict(model: &RotorModel, input: &WearInput) -> Result<Prediction, Errors> {
    predict_with_progress(model, input, &mut |_| true)
}

/// What an evolution engine shares with the others: the input, the prepared
/// wheel–track run and the order analysis of a profile.
struct Context<'a> {
    input: &'a WearInput,
    track: &'a WheelTrack,
    /// Wheel rolling-circle diameter, m.
    diameter_m: f64,
    /// Time steps in one revolution.
    per_rev: usize,
    analyser: OrderAnalyser,
}

impl Context<'_> {
    /// A profile (m) without its mean, µm; its mean, µm; its orders.
    fn orders_of(&self, profile_m: &[f64]) -> (Vec<f64>, f64, Vec<OrderLevel>) {
        let (p_um, mean_um) = mean_free_um(profile_m);
        let o = self.analyser.orders(&p_um, self.input.settings.max_order, 0.0, None);
        (p_um, mean_um, o)
    }

    /// The growth record of the first wheel's profile after `distance_m`.
    fn step_record(&self, distance_m: f64, profile_m: &[f64]) -> GrowthStep {
        let (_, _, o) = self.orders_of(profile_m);
        let (n, a) = dominant(&o, self.input.settings.dominant_min_order);
        GrowthStep { distance_m, dominant_order: n, dominant_amplitude_um: a, amplitudes_um: o.iter().map(|x| x.amplitude_um).collect(), creepage_ratio: None }
    }

    /// Wear of one time step at one wheel, m per passage.
    fn depth_m(&self, s: &ContactSample) -> f64 {
        self.input.settings.law.depth_m(s.creep_force_n, s.creepage)
    }

    /// Wear per passage of a wheel rolling steadily at the static load and the
    /// mean creepage, m: the uniform part of every passage's wear.
    fn base_depth_m(&self) -> f64 {
        let sim = &self.input.simulation;
        let xi0 = sim.run.traction_creepage;
        self.input.settings.law.depth_m(sim.run.creep.force_n(xi0, sim.run.wheel_load_n), xi0)
    }

    /// Empty bins for this run.
    fn bins(&self, wheels: usize) -> Bins {
        Bins::new(wheels, self.input.settings.bins, self.track.spin_rad_s, self.track.time_step_s(), self.base_depth_m())
    }
}

/// What an evolution engine hands back, besides the profiles it wore.
struct Evolved {
    growth: Vec<GrowthStep>,
    /// Feedback: each order's fastest growth per passage ([`Growth::rates`]); empty in paper mode.
    rates_per_passage: Vec<f64>,
    /// Feedback: each order's driving mode ([`Growth::driving_modes`]); empty in paper mode.
    driving_modes: Vec<Option<DrivingMode>>,
    /// Mean radius worn off each wheel, m (kept out of the profiles).
    mean_worn_m: Vec<f64>,
    distance_m: f64,
    revolutions_simulated: usize,
    contact_losses: usize,
    /// See [`Prediction::repeated`].
    repeated: f64,
}

/// The feedback loop's distance steps: the distance to run, m, and how many steps.
fn feedback_steps(input: &WearInput) -> (f64, usize) {
    let total_m = input.distance_m.unwrap_or(input.step_m);
    (total_m, (total_m / input.step_m).ceil().max(1.0) as usize)
}

/// Takes each wheel's binned wear, `scale` times over, off its profile, all but
/// its mean: a uniform wear only shrinks the rolling radius, which the run does
/// not feel, so it is counted in `mean_worn_m` (per wheel, m) and the profile
/// the next step rolls on keeps its mean. Left in, the mean would start every
/// step with a jump k_R Δr of the contact force (≈ 500 N for 25 µm) that rings
/// the lightly damped modes and wears their orders whatever the profile.
/// `base_m`: a uniform wear on top of `wear_m` (see [`Bins`]), counted in the mean only.
fn take_off(profiles: &mut [WheelProfile], mean_worn_m: &mut [f64], wear_m: &[Vec<f64>], base_m: f64, scale: f64) {
    for ((p, w), worn) in profiles.iter_mut().zip(wear_m).zip(mean_worn_m.iter_mut()) {
        let mean = w.iter().sum::<f64>() / w.len().max(1) as f64;
        for (r, d) in p.radius_deviation_m.iter_mut().zip(w) {
            *r -= (d - mean) * scale;
        }
        *worn += (mean + base_m) * scale;
    }
}

/// As [`predict`], calling `progress` with the fraction done (false cancels).
pub fn predict_with_progress(model: &RotorModel, input: &WearInput, progress: Progress) -> Result<Prediction, Errors> {
    input.check()?;
    let track = WheelTrack::new(model, &input.simulation)?;
    let nodes = track.wheel_nodes();
    let cx = Context {
        input,
        track: &track,
        diameter_m: 2.0 * track.radius_m,
        per_rev: track.steps_per_revolution(),
        analyser: OrderAnalyser::new(input.settings.bins),
    };
    let mut profiles = initial_profiles(input, nodes.len());
    let engine = if input.settings.mode == Evolution::Paper { Engine::TimeDomain } else { input.settings.engine };
    let evolved = match (input.settings.mode, engine) {
        (Evolution::Paper, _) => paper::evolve(&cx, &mut profiles, progress)?,
        (Evolution::Feedback, Engine::TimeDomain) => time_domain::evolve(&cx, &mut profiles, progress)?,
        (Evolution::Feedback, Engine::Frequency) => frequency::evolve(&cx, &mut profiles)?,
    };
    let wheels: Vec<WheelWear> = profiles
        .iter()
        .zip(&nodes)
        .zip(&evolved.mean_worn_m)
        .map(|((p, &node), worn_m)| {
            let (p_um, _, o) = cx.orders_of(&p.radius_deviation_m);
            let (n, a) = dominant(&o, input.settings.dominant_min_order);
            WheelWear { node, profile_um: p_um, orders: o, dominant_order: n, dominant_amplitude_um: a, mean_wear_um: worn_m * 1e6 }
        })
        .collect();
    Ok(Prediction {
        rotation_frequency_hz: track.spin_rad_s / (2.0 * PI),
        mode: input.settings.mode,
        engine,
        wheels,
        growth: evolved.growth,
        distance_m: evolved.distance_m,
        revolutions_simulated: evolved.revolutions_simulated,
        time_step_s: track.time_step_s(),
        coordinates: track.coordinates(),
        contact_losses: evolved.contact_losses,
        repeated: evolved.repeated,
        growth_rates_per_m: evolved.rates_per_passage.iter().map(|r| r / (PI * cx.diameter_m)).collect(),
        driving_modes: evolved.driving_modes,
        stopped_short_of_m: (input.settings.mode == Evolution::Feedback && evolved.distance_m < feedback_steps(input).0 * (1.0 - 1e-12)).then(|| feedback_steps(input).0),
    })
}

fn cancelled() -> Errors {
    Error::cancelled().into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_collect_one_passage_per_revolution() {
        // A constant depth d per step: the weight Ω Δt M / 2π makes each bin gain d per
        // revolution, whatever the bin count (closed form: a revolution is 2π / (Ω Δt)
        // steps spread over M bins). A bin holds a whole number of steps, so it is off by
        // at most one step's share, M Ω Δt / 2π; the sum is exact to round-off.
        let (spin, dt): (f64, f64) = (2.0 * PI * 25.0, 2e-5);
        let steps = (1.0 / 25.0 / dt).round() as usize;
        for m in [16, 360, 1000] {
            let mut b = Bins::new(1, m, spin, dt, 0.0);
            for k in 0..steps {
                let angle = (spin * k as f64 * dt).rem_euclid(2.0 * PI);
                let s = ContactSample { wheel: 0, time_s: k as f64 * dt, angle_rad: angle, vertical_m: 0.0, longitudinal_m: 0.0, normal_force_n: 0.0, creep_force_n: 0.0, creepage: 0.0 };
                b.add(&s, 1e-9);
            }
            let share = m as f64 / steps as f64;
            for w in &b.wear_m[0] {
                assert!((w / 1e-9 - 1.0).abs() <= share * (1.0 + 1e-9), "{m} bins: {w}");
            }
            let total: f64 = b.wear_m[0].iter().sum();
            assert!((total / (m as f64 * 1e-9) - 1.0).abs() < 1e-12, "{m} bins: {total}");
        }
        // Revolutions in a distance: d / (π D).
        assert!((revolutions_in(1000.0, 0.92) - 1000.0 / (PI * 0.92)).abs() < 1e-12);
        // The dominant order is the largest from the lowest order searched on.
        let o = |order: u32, a: f64| OrderLevel { order, amplitude_um: a, phase_rad: 0.0, level_db: 0.0, wavelength_mm: None };
        let orders = [o(1, 9.0), o(2, 1.0), o(3, 4.0), o(4, 2.0)];
        assert_eq!(dominant(&orders, 2), (3, 4.0));
        assert_eq!(dominant(&orders, 1), (1, 9.0));
        assert_eq!(dominant(&orders, 5), (0, 0.0));
    }

    #[test]
    fn binned_wear_has_the_phase_of_the_passages() {
        // A depth d(θ) = 1 + cos(n θ + φ) per passage, deposited over one revolution
        // (2e-5 s steps at 25 Hz), reads back at order n with phase φ and amplitude 1
        // when the grid is read as `WheelProfile::at` reads it; the uniform part
        // given as the base leaves no spurious orders. Before: bin k took the wear of
        // [kΔ, (k+1)Δ), half a bin early, a phase error of n π / M (0.1 rad at order
        // 23 on 720 bins). Achieved: phase within 1e-6 rad, amplitude 1.3e-5 off the
        // smoothing below.
        let (spin, dt): (f64, f64) = (2.0 * PI * 25.0, 2e-5);
        let steps = (1.0 / 25.0 / dt).round() as usize;
        let (n, phi, m) = (23u32, 0.7f64, 720usize);
        let mut b = Bins::new(1, m, spin, dt, 1.0);
        for k in 0..steps {
            let angle = (-spin * k as f64 * dt).rem_euclid(2.0 * PI);
            let s = ContactSample { wheel: 0, time_s: k as f64 * dt, angle_rad: angle, vertical_m: 0.0, longitudinal_m: 0.0, normal_force_n: 0.0, creep_force_n: 0.0, creepage: 0.0 };
            b.add(&s, 1.0 + (n as f64 * angle + phi).cos());
        }
        let c = frequency::fourier(&b.wear_m[0], 60);
        let got = c[n as usize - 1];
        eprintln!("order {n}: {:.6} at {:.6} rad", got.norm(), got.arg());
        // The hat weights smooth order n by sinc²(n π / M) (0.99667 at order 23; the
        // linear read of the grid does the same on the way back).
        let x = n as f64 * PI / m as f64;
        let smoothing = (x.sin() / x).powi(2);
        assert!((got.arg() - phi).abs() < 1e-3 && (got.norm() - smoothing).abs() < 1e-3, "{got} against {smoothing}");
        let spurious = c.iter().enumerate().filter(|(i, _)| *i != n as usize - 1).map(|(_, z)| z.norm()).fold(0.0, f64::max);
        assert!(spurious < 1e-3, "{spurious:e}");
        // An angle a hair below 0: its remainder modulo 2π rounds to 2π itself, so
        // θ / 2π × M is M, which the grid does not have; the passage lands on the last
        // point and wraps onto point 0.
        let mut edge = Bins::new(1, m, spin, dt, 0.0);
        let below = -1e-20;
        assert_eq!(f64::rem_euclid(below, 2.0 * PI), 2.0 * PI, "the edge case exists");
        let s = ContactSample { wheel: 0, time_s: 0.0, angle_rad: below, vertical_m: 0.0, longitudinal_m: 0.0, normal_force_n: 0.0, creep_force_n: 0.0, creepage: 0.0 };
        edge.add(&s, 1.0);
        let w = &edge.wear_m[0];
        assert!((w[m - 1] + w[0] - edge.weight).abs() < 1e-15 && w[1..m - 1].iter().all(|x| *x == 0.0), "{:?}", (w[0], w[m - 1]));
    }
}
