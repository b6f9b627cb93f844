//! One wear prediction as a user job: its input in the units people type (the
//! run's speed in km/h and diameter in mm, distances in km), each mode's
//! defaults, validation whose errors name the fields the page and the command
//! line use, and the report with its notes. The physics ([`wheel_polygon_core::wear`]) takes
//! the same input in SI. Sweeps, speed lists and the CSV exports are in
//! [`super::wear`], which re-exports this module's types.

use serde::{Deserialize, Serialize};

use crate::transient::SimulationInput;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::measured::{wavelength_mm, OrderLevel};
use wheel_polygon_core::rotor::model::{PAPER_STRUCTURAL_DAMPING_RATIO, STRUCTURAL_DAMPING_RANGE};
use wheel_polygon_core::rotor::RotorModel;
use wheel_polygon_core::units::{km_to_m, m_to_km};
use wheel_polygon_core::wear::{self, Engine, Evolution, WearSettings, Progress, WearForm, WearLaw, WheelWear, MAX_STEPS, WEAR_TRACTION_CREEPAGE};
use wheel_polygon_core::wheel_rail::{self, RunPlan, Start};
use wheel_polygon_core::limits::{count_text, number_text, Budget, SWEEP_BUDGET, WEAR_BUDGET};

/// Longest distance, km (about 6 reprofiling intervals of a high-speed wheel).
pub const MAX_DISTANCE_KM: f64 = wear::MAX_DISTANCE_M / 1e3;

fn bad(field: &str, msg: impl Into<String>) -> Errors {
    Error::new(field, msg).into()
}

/// A wear prediction's inputs, as the page and the command line give them: the
/// core's [`WearSettings`] (flattened into the same JSON object), the run in km/h
/// and mm, the distances in km and the alarm level. `WearInput::paper()` and
/// `WearInput::feedback()` give each mode's defaults (docs/wear.md);
/// [`WearInput::to_core`] the core's [`wear::WearInput`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WearInput {
    /// Mode, engine, law, bins, revolutions and orders, as the core takes them.
    #[serde(flatten)]
    pub settings: WearSettings,
    /// The wheel–track run: speed, diameter, time step, excitation, contact.
    pub simulation: SimulationInput,
    /// Distance run, km. Paper mode: the simulated revolutions' wear is repeated
    /// to this distance; None there means the simulated revolutions alone.
    pub distance_km: Option<f64>,
    /// Feedback: the distance step, km.
    pub step_km: f64,
    /// Feedback: the level an order's growth is timed to, dB re 1 µm (the
    /// operator's alarm; the default 20 dB = 14.1 µm amplitude is an example,
    /// domain.md: no published alarm level exists).
    pub alarm_level_db: f64,
    /// Feedback: the train's speed spread about `speed_kmh`, km/h (± this much, every
    /// speed in between equally often); each growth rate is also given averaged over it.
    /// 0: none. A stated assumption, not a published figure (docs/defaults.md).
    pub speed_spread_kmh: f64,
}

/// The default speed spread, ± km/h: a stated assumption (no published figure for how
/// closely a high-speed train holds its cruise speed was found; docs/defaults.md).
pub const DEFAULT_SPEED_SPREAD_KMH: f64 = 2.0;
/// The speed spread's range, km/h.
pub const SPEED_SPREAD_KMH: wheel_polygon_core::limits::Limit =
    wheel_polygon_core::limits::Limit { what: "speed spread", unit: "km/h", min: 0.0, max: 20.0, min_inclusive: true };
/// Speeds the spread is sampled at (evenly, ends included): 0.1 km/h apart at the
/// default ±2 km/h, finer than the 0.28 km/h a critical speed's growth band spans.
pub const SPEED_SPREAD_POINTS: usize = 41;

/// The default alarm level of [`WearInput::alarm_level_db`], dB re 1 µm: an example.
pub const EXAMPLE_ALARM_DB: f64 = 20.0;

impl Default for WearInput {
    fn default() -> Self {
        Self::paper()
    }
}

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
            settings: WearSettings::default(),
            simulation: SimulationInput::default().with(|r| {
                r.eccentricity_m = 1e-4;
                r.traction_creepage = WEAR_TRACTION_CREEPAGE;
                r.start = Start::Rest;
            }),
            distance_km: Some(10_000.0),
            step_km: 5000.0,
            alarm_level_db: EXAMPLE_ALARM_DB,
            speed_spread_kmh: DEFAULT_SPEED_SPREAD_KMH,
        }
    }

    /// The long-term loop: wheels with a seeded 0 dB re 1 µm roughness per order
    /// (orders 1 … 60), 50,000 km in steps of 5,000 km, 8 revolutions counted per
    /// step after 10 to settle, starting from the steady unbalance response.
    pub fn feedback() -> Self {
        let paper = Self::paper();
        Self {
            settings: WearSettings { mode: Evolution::Feedback, revolutions: 8, settle_revolutions: 10, initial_roughness_db: Some(0.0), ..paper.settings },
            distance_km: Some(50_000.0),
            simulation: paper.simulation.with(|r| r.start = Start::SteadyUnbalance),
            ..paper
        }
    }

    /// This prediction with other settings (`change` edits a copy of them).
    pub fn with(&self, change: impl FnOnce(&mut WearSettings)) -> Self {
        let mut s = self.clone();
        change(&mut s.settings);
        s
    }

    /// The same prediction in SI for the core: the run converted, km → m.
    pub fn to_core(&self) -> wear::WearInput {
        wear::WearInput {
            settings: self.settings.clone(),
            simulation: self.simulation.to_core(),
            distance_m: self.distance_km.map(km_to_m),
            step_m: km_to_m(self.step_km),
        }
    }

    /// Checks the input in the order the fields are read, each error naming the
    /// field as the page and the command line call it (`speed_kmh`,
    /// `band_width_mm`, `step_km`, `bins`, …); what has no unit of its own is
    /// checked by the core's own checks. The core accepts whatever passes here.
    pub fn check(&self) -> Result<(), Errors> {
        check_law(&self.settings.law)?;
        self.simulation.with(|r| r.duration_s = 1.0).check()?;
        if let Some(l) = self.settings.initial_roughness_db {
            wheel_polygon_core::limits::ROUGHNESS_DB.check("initial_roughness_db", l)?;
        }
        let core = self.to_core();
        core.check_runs()?;
        if let Some(d) = self.distance_km {
            if !(d.is_finite() && d > 0.0 && d <= MAX_DISTANCE_KM) {
                return Err(bad("distance_km", format!("distance must be above 0 and at most {MAX_DISTANCE_KM} km, got {}", number_text(d))));
            }
        }
        if self.settings.mode == Evolution::Feedback {
            if !(self.step_km.is_finite() && self.step_km > 0.0) {
                return Err(bad("step_km", format!("distance step must be above 0 km, got {}", number_text(self.step_km))));
            }
            let steps = (self.distance_km.unwrap_or(self.step_km) / self.step_km).ceil();
            if steps > MAX_STEPS as f64 {
                return Err(Error::limit("step_km", format!("{} distance steps is more than the {MAX_STEPS} allowed: lengthen the step or shorten the distance", count_text(steps))).into());
            }
        }
        wheel_polygon_core::limits::ALARM_DB.check("alarm_level_db", self.alarm_level_db)?;
        SPEED_SPREAD_KMH.check("speed_spread_kmh", self.speed_spread_kmh)?;
        core.check_engine()?;
        core.check_orders()
    }

    /// The engine that runs: the time domain in paper mode.
    pub fn engine_run(&self) -> Engine {
        if self.settings.mode == Evolution::Paper { Engine::TimeDomain } else { self.settings.engine }
    }

    /// Distance steps of the feedback loop (1 in paper mode), as the core counts them.
    pub fn distance_steps(&self) -> f64 {
        match self.settings.mode {
            Evolution::Paper => 1.0,
            Evolution::Feedback => (self.distance_km.unwrap_or(self.step_km) / self.step_km).ceil().max(1.0),
        }
    }

    /// Wheel revolutions the run integrates: settling and counted ones, over every
    /// distance step in the time-domain feedback loop; none in the frequency engine.
    pub fn revolutions_run(&self) -> f64 {
        let (settle, revs) = (self.settings.settle_revolutions as f64, self.settings.revolutions as f64);
        match (self.settings.mode, self.engine_run()) {
            (Evolution::Paper, _) => settle + revs,
            (Evolution::Feedback, Engine::TimeDomain) => settle + self.distance_steps() * revs,
            (Evolution::Feedback, Engine::Frequency) => 0.0,
        }
    }

    /// Rotation frequency f2 = v / (π D) of the run, Hz.
    pub fn rotation_frequency_hz(&self) -> f64 {
        wheel_polygon_core::critical::rotation_frequency_hz(wheel_polygon_core::units::kmh_to_m_s(self.simulation.speed_kmh), wheel_polygon_core::units::mm_to_m(self.simulation.diameter_mm))
    }

    /// Time steps in one revolution, as the run rounds them.
    pub fn steps_per_revolution(&self) -> f64 {
        (1.0 / (self.rotation_frequency_hz() * self.simulation.run.time_step_s)).round().max(1.0)
    }

    /// The default time step made fine enough for the highest order asked at the
    /// fastest of `speeds_kmh` (each lobe of order max_order with
    /// [`wheel_rail::STEPS_PER_PERIOD`] steps, docs/hardening.md, "Time steps"),
    /// rounded down to three significant digits; unchanged when it already is, or
    /// in the frequency engine. For a step nobody typed (the page has no field for
    /// it, the command line's default): a step that was typed is checked instead
    /// and refused when too coarse. The new step, if it changed.
    pub fn refine_time_step(&mut self, speeds_kmh: &[f64]) -> Option<f64> {
        if self.engine_run() != Engine::TimeDomain {
            return None;
        }
        let fastest = speeds_kmh.iter().fold(0.0f64, |a, &v| a.max(v));
        let f2 = wheel_polygon_core::critical::rotation_frequency_hz(wheel_polygon_core::units::kmh_to_m_s(fastest), wheel_polygon_core::units::mm_to_m(self.simulation.diameter_mm));
        let need = wheel_rail::max_time_step_s(f64::from(self.settings.max_order) * f2);
        if !(need.is_finite() && need > 0.0) || self.simulation.run.time_step_s <= need {
            return None;
        }
        let e = 10f64.powf(need.log10().floor() - 2.0);
        let dt = ((need / e).floor() * e).max(wheel_polygon_core::limits::TIME_STEP_S.min);
        self.simulation.run.time_step_s = dt;
        Some(dt)
    }

    /// The work of this prediction in a run planned as `plan`, estimated before it
    /// starts (docs/hardening.md, "Work per job").
    pub fn work(&self, plan: &RunPlan) -> WearWork {
        let time_steps = self.steps_per_revolution() * self.revolutions_run();
        let rough = self.simulation.run.rail_roughness_db.is_some();
        let mut operations = wheel_rail::setup_operations(plan) + time_steps * wheel_rail::step_operations(plan, rough);
        if self.engine_run() == Engine::Frequency {
            // Per order: a complex r × r factorisation and one solve per wheel; per
            // distance step and order, a matrix exponential of (wheels + 1)²; the
            // Fourier analysis and synthesis of each wheel's profile.
            let (r, w, n) = (plan.coordinates as f64, plan.wheels as f64, self.settings.max_order as f64);
            operations += n * (3.0 * r.powi(3) + 10.0 * r * r * (w + 1.0))
                + self.distance_steps() * n * 200.0 * (w + 1.0).powi(3)
                + 16.0 * self.settings.bins as f64 * n * w;
        }
        WearWork { time_steps, operations }
    }

    /// The field whose value makes this prediction's work largest, against the
    /// mode's defaults: the one a refusal names.
    fn work_field(&self) -> &'static str {
        let d = match self.settings.mode {
            Evolution::Paper => Self::paper(),
            Evolution::Feedback => Self::feedback(),
        };
        let s = &self.simulation;
        let speed = (d.simulation.speed_kmh / s.speed_kmh) * (s.diameter_mm / d.simulation.diameter_mm);
        let step = d.simulation.run.time_step_s / s.run.time_step_s;
        let revs = (self.settings.revolutions as f64 + self.settings.settle_revolutions as f64) / (d.settings.revolutions as f64 + d.settings.settle_revolutions as f64);
        let distance = self.distance_steps() / d.distance_steps();
        let candidates = [("speed_kmh", speed), ("time_step_s", step), ("revolutions", revs), ("distance_km", distance)];
        candidates.iter().fold(("revolutions", 0.0), |best, c| if c.1 > best.1 { *c } else { best }).0
    }

    /// Checks the time step and the work of this prediction against `plan` (made
    /// once per model: [`wheel_rail::plan`]) and `budget`; the work on success.
    pub fn check_planned(&self, plan: &RunPlan, budget: &Budget) -> Result<WearWork, Errors> {
        if self.engine_run() == Engine::TimeDomain {
            crate::transient::check_time_step(
                self.simulation.run.time_step_s,
                plan,
                Some((self.settings.max_order, self.rotation_frequency_hz(), self.settings.dominant_min_order)),
            )?;
        }
        let w = self.work(plan);
        let what = match self.engine_run() {
            Engine::TimeDomain => format!(
                "this wear prediction at {} km/h integrates {} wheel revolutions of {} time steps each ({} steps of {} coordinates)",
                crate::fields::text(self.simulation.speed_kmh),
                count_text(self.revolutions_run()),
                count_text(self.steps_per_revolution()),
                count_text(w.time_steps),
                plan.coordinates
            ),
            Engine::Frequency => format!(
                "this wear prediction at {} km/h follows {} orders over {} distance steps",
                crate::fields::text(self.simulation.speed_kmh),
                self.settings.max_order,
                count_text(self.distance_steps())
            ),
        };
        let advice = match (self.settings.mode, self.engine_run()) {
            (Evolution::Feedback, Engine::TimeDomain) => {
                "simulate fewer revolutions per step, take fewer distance steps (a longer step or a shorter distance), a larger time step or a higher speed, or use the frequency engine"
            }
            _ => "simulate fewer revolutions, or use a larger time step or a higher speed",
        };
        budget.check(self.work_field(), w.operations, &what, advice)?;
        Ok(w)
    }

    /// Checks the input ([`WearInput::check`]), plans the run on `model` and checks
    /// the time step and the work against [`WEAR_BUDGET`], before anything runs.
    pub fn check_job(&self, model: &RotorModel) -> Result<RunPlan, Errors> {
        self.check()?;
        let plan = wheel_rail::plan(model, self.simulation.run.coordinates)?;
        self.check_planned(&plan, &WEAR_BUDGET)?;
        Ok(plan)
    }

    /// A distance from the core in km: as typed when it is the distance asked for.
    fn km(&self, distance_m: f64) -> f64 {
        match self.distance_km {
            Some(d) if km_to_m(d) == distance_m => d,
            _ => m_to_km(distance_m),
        }
    }

    /// The report of the core's prediction for this input.
    pub fn report(&self, p: wear::Prediction) -> WearReport {
        let d_mm = self.simulation.diameter_mm;
        let with_wavelengths = |mut orders: Vec<OrderLevel>| {
            for o in orders.iter_mut() {
                o.wavelength_mm = Some(wavelength_mm(d_mm, o.order));
            }
            orders
        };
        let wheels: Vec<WheelWear> = p.wheels.into_iter().map(|w| WheelWear { orders: with_wavelengths(w.orders), ..w }).collect();
        let growth: Vec<GrowthStep> = p
            .growth
            .into_iter()
            .map(|g| GrowthStep {
                distance_km: self.km(g.distance_m),
                dominant_order: g.dominant_order,
                dominant_amplitude_um: g.dominant_amplitude_um,
                within_model: g.within_model(),
                creepage_ratio: g.creepage_ratio,
                amplitudes_um: g.amplitudes_um,
            })
            .collect();
        let mut order_growth = order_growth(&p.growth_rates_per_m, &growth, self.alarm_level_db);
        for (o, d) in order_growth.iter_mut().zip(&p.driving_modes) {
            if let Some(d) = d {
                o.driving_mode = Some(d.label.clone());
                o.driving_mode_hz = Some(d.frequency_hz);
                o.driving_share = Some(d.share);
            }
        }
        let distance_km = self.km(p.distance_m);
        let mut notes = vec![describe_law(&self.settings.law)];
        match (p.mode, p.engine) {
            (Evolution::Paper, _) if p.repeated != 1.0 => notes.push(format!(
                "paper mode: the wear of {} simulated revolutions is repeated {:.4e} times to reach {} km (no feedback)",
                self.settings.revolutions, p.repeated, distance_km
            )),
            (Evolution::Feedback, Engine::Frequency) => notes.push(
                "frequency-domain growth: linearised about the static state (unsaturated creep, no loss of contact); orders above the highest order are not followed".into(),
            ),
            (Evolution::Feedback, Engine::TimeDomain) => {
                let change = growth
                    .windows(2)
                    .map(|w| (w[1].dominant_amplitude_um - w[0].dominant_amplitude_um).abs() / w[0].dominant_amplitude_um.max(1e-12))
                    .reduce(f64::max);
                if let Some(w) = change.filter(|w| *w > 0.5) {
                    notes.push(format!("the dominant order changed by up to {:.0} % in one distance step: shorten the step for an accurate growth", w * 100.0));
                }
            }
            _ => {}
        }
        if !self.settings.modes_in_loop.is_empty() {
            notes.push(format!(
                "only the motion of {} wears the wheel here (the wheelset still responds with every mode); the paper's criterion looks at the constant frequency alone",
                self.settings.modes_in_loop.join(", ")
            ));
        }
        if let Some(top) = growth.iter().find(|g| !g.within_model) {
            notes.push(format!(
                "outside the model from {} km: the vibration creepage reached {:.1} times the mean creepage (order {} at {:.3e} µm), so the creepage changes sign once a revolution and the linear wear law no longer holds; the loop stops there{}",
                top.distance_km,
                top.creepage_ratio.unwrap_or(0.0),
                top.dominant_order,
                top.dominant_amplitude_um,
                p.stopped_short_of_m.map(|d| format!(" ({} km asked for)", self.km(d))).unwrap_or_default()
            ));
        }
        let losses = p.contact_losses;
        if losses > 0 {
            notes.push(format!("the wheels left the rail in {losses} time steps (contact force clipped to zero)"));
        }
        let first = wheels[0].clone();
        let (dominant_order, dominant_amplitude_um, dominant_at_km) = match headline_step(&growth) {
            Some(g) => (g.dominant_order, g.dominant_amplitude_um, g.distance_km),
            None => (first.dominant_order, first.dominant_amplitude_um, distance_km),
        };
        if dominant_at_km != distance_km {
            notes.push(format!(
                "the dominant order and amplitude reported (order {dominant_order}, {dominant_amplitude_um:.3e} µm) are the last step within the model, at {dominant_at_km} km; the profile and orders are the run's end"
            ));
        }
        WearReport {
            speed_kmh: self.simulation.speed_kmh,
            diameter_mm: d_mm,
            rotation_frequency_hz: p.rotation_frequency_hz,
            mode: p.mode,
            engine: p.engine,
            law: describe_law(&self.settings.law),
            dominant_order,
            dominant_amplitude_um,
            dominant_at_km,
            damping: String::new(),
            damping_range: None,
            speed_spread_kmh: None,
            orders: first.orders,
            profile_um: first.profile_um,
            wheels,
            growth,
            distance_km,
            revolutions_simulated: p.revolutions_simulated,
            time_step_s: p.time_step_s,
            coordinates: p.coordinates,
            contact_losses: losses,
            alarm_level_db: self.alarm_level_db,
            order_growth,
            notes,
        }
    }
}

/// The step a report's headline is from: the headline is never from a step outside the
/// linear model (issue 25), so when the loop left it, the last step within it; none when
/// every step stayed within (the headline is then the run's end).
pub(crate) fn headline_step(growth: &[GrowthStep]) -> Option<&GrowthStep> {
    if growth.iter().all(|g| g.within_model) {
        return None;
    }
    growth.iter().rev().find(|g| g.within_model)
}

/// Decibels per neper of amplitude: 20 log10(e).
const DB_PER_NEPER: f64 = 8.685889638065037;

/// Each order's growth rate and the distance to the alarm level, from the
/// core's rates per metre and the first wheel's amplitudes at the start.
fn order_growth(rates_per_m: &[f64], growth: &[GrowthStep], alarm_db: f64) -> Vec<OrderGrowth> {
    let Some(first) = growth.first() else { return Vec::new() };
    rates_per_m
        .iter()
        .zip(&first.amplitudes_um)
        .enumerate()
        .map(|(i, (&rate, &a0))| {
            let db_per_10000km = rate * 1e7 * DB_PER_NEPER;
            // Amplitude (zero to peak) to the rms level of domain.md.
            let level0 = wheel_polygon_core::measured::level_db(a0 / std::f64::consts::SQRT_2);
            OrderGrowth {
                order: i as u32 + 1,
                growth_db_per_10000km: db_per_10000km,
                initial_level_db: level0,
                distance_to_alarm_km: to_alarm_km(level0, alarm_db, db_per_10000km),
                growth_db_per_10000km_damping_range: None,
                distance_to_alarm_km_damping_range: None,
                growth_db_per_10000km_speed_spread: None,
                distance_to_alarm_km_speed_spread: None,
                driving_mode: None,
                driving_mode_hz: None,
                driving_share: None,
            }
        })
        .collect()
}

/// Distance for an order at `level0_db` growing at `db_per_10000km` to reach `alarm_db`, km
/// (0: already above it; none: it does not grow).
fn to_alarm_km(level0_db: f64, alarm_db: f64, db_per_10000km: f64) -> Option<f64> {
    if level0_db >= alarm_db {
        Some(0.0)
    } else if db_per_10000km > 0.0 && level0_db.is_finite() {
        Some((alarm_db - level0_db) / db_per_10000km * 1e4)
    } else {
        None
    }
}

/// How fast one order grows in the linear model, and when it reaches the alarm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderGrowth {
    pub order: u32,
    /// The order's fastest growth, dB per 10,000 km (negative: it wears away).
    pub growth_db_per_10000km: f64,
    /// The first wheel's level of the order at the start, dB re 1 µm (rms).
    pub initial_level_db: f64,
    /// Distance for the order to grow from there to the alarm level at that
    /// rate, km (0: already above it; none: it does not grow). A linear-model
    /// figure: growth past the model's limit is not predicted.
    pub distance_to_alarm_km: Option<f64>,
    /// The same growth rate with every mode's structural damping at the low and the high
    /// end of its published range (`WearReport::damping_range`), dB per 10,000 km, by the
    /// frequency engine: how much of the growth rests on the damping. None in paper mode.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub growth_db_per_10000km_damping_range: Option<[f64; 2]>,
    /// The distance to the alarm at those two growth rates, km.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance_to_alarm_km_damping_range: Option<[Option<f64>; 2]>,
    /// The growth rate averaged over the speed spread (`WearReport::speed_spread_kmh`),
    /// dB per 10,000 km, by the frequency engine: a train never holds one speed to the
    /// 0.3 km/h a critical band spans. None in paper mode or without a spread.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub growth_db_per_10000km_speed_spread: Option<f64>,
    /// The distance to the alarm at that averaged rate, km.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance_to_alarm_km_speed_spread: Option<f64>,
    /// The mode that drives the order's growth most (the wheelset's standstill mode
    /// on the track, as named by the modal solver), its frequency, Hz, and its share
    /// of the growth rate; none when the order does not grow.
    pub driving_mode: Option<String>,
    pub driving_mode_hz: Option<f64>,
    pub driving_share: Option<f64>,
}

/// Checks the wear law's constants; the fields are the page's
/// (`wear_coefficient`, `band_width_mm`, `density`).
pub fn check_law(law: &WearLaw) -> Result<(), Errors> {
    let ok = |x: f64, lo: f64, hi: f64| x.is_finite() && x > lo && x <= hi;
    if !ok(law.coefficient_kg_per_n_m, 0.0, 1e-3) {
        return Err(bad("wear_coefficient", format!("wear coefficient K_w must be above 0 and at most 1e-3 kg/(N·m), got {}", number_text(law.coefficient_kg_per_n_m))));
    }
    if !ok(law.band_width_m, 0.0, 0.2) {
        return Err(bad("band_width_mm", format!("wear band width must be above 0 and at most 200 mm, got {} mm", number_text(law.band_width_m * 1e3))));
    }
    if !ok(law.density_kg_m3, 100.0, 30000.0) {
        return Err(bad("density", format!("density must be between 100 and 30000 kg/m³, got {}", number_text(law.density_kg_m3))));
    }
    Ok(())
}

/// The wear law in words, with its constants (K_w, b_w in mm, ρ).
pub fn describe_law(law: &WearLaw) -> String {
    let f = match law.form {
        WearForm::Consistent => "Δr = K_w F_x ξ / (ρ b_w) (friction work per metre rolled)",
        WearForm::PaperLiteral => "Δr = K_w F_x / (ρ b_w) (equation 2 as printed)",
    };
    format!("{f}, K_w = {:.3e} kg/(N·m), b_w = {} mm, ρ = {} kg/m³", law.coefficient_kg_per_n_m, law.band_width_m * 1e3, law.density_kg_m3)
}

/// The profile after each distance step (feedback), or after the run (paper).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GrowthStep {
    pub distance_km: f64,
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    /// Amplitude of orders 1 … max_order of the first wheel, µm.
    pub amplitudes_um: Vec<f64>,
    /// Feedback: the vibration creepage over the mean creepage (see the core's
    /// `GrowthStep::creepage_ratio`); none in paper mode.
    pub creepage_ratio: Option<f64>,
    /// False once the ratio passes 1: outside the linear model, not a prediction.
    pub within_model: bool,
}

/// One prediction as the page and the command line show it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WearReport {
    pub speed_kmh: f64,
    pub diameter_mm: f64,
    pub rotation_frequency_hz: f64,
    pub mode: Evolution,
    /// The engine that ran (the time domain in paper mode).
    pub engine: Engine,
    pub law: String,
    /// First wheel (the command line's contract): the dominant order and its amplitude at
    /// `dominant_at_km`, the end of the run, or the last step within the linear model
    /// when the loop left it (a step outside the model is not a prediction).
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    /// The distance the headline (`dominant_order`, `dominant_amplitude_um`) refers to, km.
    #[serde(default)]
    pub dominant_at_km: f64,
    /// The damping the run used, in words: the model's structural damping ratio, any mode
    /// given its own, and the creep law's damper at this speed.
    #[serde(default)]
    pub damping: String,
    /// The structural damping ratios the growth rates are also given at (low, high), when
    /// they are (feedback mode).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_range: Option<[f64; 2]>,
    /// The speed spread the growth rates are also averaged over, ± km/h, when they are.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_spread_kmh: Option<f64>,
    /// The first wheel's orders and profile at the end of the run (past the model when
    /// the loop left it: the growth steps say where).
    pub orders: Vec<OrderLevel>,
    pub profile_um: Vec<f64>,
    pub wheels: Vec<WheelWear>,
    pub growth: Vec<GrowthStep>,
    pub distance_km: f64,
    pub revolutions_simulated: usize,
    pub time_step_s: f64,
    pub coordinates: usize,
    pub contact_losses: usize,
    /// The alarm level the orders' growth is timed to, dB re 1 µm.
    pub alarm_level_db: f64,
    /// Feedback: each order's growth rate and distance to the alarm; empty in paper mode.
    pub order_growth: Vec<OrderGrowth>,
    pub notes: Vec<String>,
}

/// Checks a sweep of `wear` over `speeds_kmh` before it runs: each speed's time
/// step and work ([`WearInput::check_planned`] against [`WEAR_BUDGET`]) and the
/// sweep's work in all against [`SWEEP_BUDGET`]. The plan, made once for every speed.
pub fn check_sweep(model: &RotorModel, wear: &WearInput, speeds_kmh: &[f64]) -> Result<RunPlan, Errors> {
    let plan = wheel_rail::plan(model, wear.simulation.run.coordinates)?;
    let mut total = 0.0;
    let mut steps = 0.0;
    for &v in speeds_kmh {
        let mut w = wear.clone();
        w.simulation.speed_kmh = v;
        let work = w.check_planned(&plan, &WEAR_BUDGET)?;
        total += work.operations;
        steps += work.time_steps;
    }
    let what = match wear.engine_run() {
        Engine::TimeDomain => format!(
            "this sweep of {} speeds integrates {} time steps of {} coordinates in all",
            speeds_kmh.len(),
            count_text(steps),
            plan.coordinates
        ),
        Engine::Frequency => format!("this sweep of {} speeds follows {} orders at each", speeds_kmh.len(), wear.settings.max_order),
    };
    let advice = match (wear.settings.mode, wear.engine_run()) {
        (Evolution::Feedback, Engine::TimeDomain) => "sweep fewer speeds, or use the frequency engine (--engine frequency)",
        _ => "sweep fewer speeds or simulate fewer revolutions",
    };
    SWEEP_BUDGET.check("speeds_kmh", total, &what, advice)?;
    Ok(plan)
}

/// A prediction's work, estimated before it runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WearWork {
    /// Time steps integrated (none in the frequency engine).
    pub time_steps: f64,
    /// Operations in all, setup included (docs/hardening.md, "Work per job").
    pub operations: f64,
}

/// Predicts the wheels' profiles at one speed.
pub fn predict(model: &RotorModel, input: &WearInput) -> Result<WearReport, Errors> {
    predict_with_progress(model, input, &mut |_| true)
}

/// As [`predict`], calling `progress` with the fraction done (false cancels).
/// The job is checked first ([`WearInput::check_job`]): a time step too coarse for
/// the run or work above [`WEAR_BUDGET`] is refused before anything runs.
pub fn predict_with_progress(model: &RotorModel, input: &WearInput, progress: Progress) -> Result<WearReport, Errors> {
    input.check_job(model)?;
    let p = wear::predict_with_progress(model, &input.to_core(), progress)?;
    with_damping(model, input, input.report(p), true)
}

/// The report with the damping it used named and, in feedback mode when `range`, each
/// order's growth rate and distance to the alarm at the ends of the structural damping's
/// published range ([`STRUCTURAL_DAMPING_RANGE`]), by the frequency engine over one
/// distance step (the rates are the linear model's, independent of the distance).
fn with_damping(model: &RotorModel, input: &WearInput, mut r: WearReport, range: bool) -> Result<WearReport, Errors> {
    let named: Vec<String> = model.modal_damping.iter().map(|d| format!("{} {}", d.mode, percent(d.damping_ratio))).collect();
    let creep = wheel_rail::contact_damping_n_s_per_m(&input.simulation.run.creep, wheel_polygon_core::units::kmh_to_m_s(input.simulation.speed_kmh));
    r.damping = format!(
        "structural damping ζ = {} on each of the wheelset's lowest modes{}{}; the creep law's damper {creep:.4e} N·s/m on each wheel at {} km/h",
        percent(model.structural_damping_ratio),
        if model.structural_damping_ratio == PAPER_STRUCTURAL_DAMPING_RATIO { " (the paper's: none)" } else { "" },
        if named.is_empty() { String::new() } else { format!(", {} of their own", named.join(", ")) },
        input.simulation.speed_kmh
    );
    if !range || input.settings.mode != Evolution::Feedback || r.order_growth.is_empty() {
        return Ok(r);
    }
    let (lo, hi) = STRUCTURAL_DAMPING_RANGE;
    let mut core = input.to_core();
    core.settings.engine = Engine::Frequency;
    core.distance_m = Some(core.step_m);
    let mut rates = Vec::with_capacity(2);
    for z in [lo, hi] {
        let m = RotorModel { structural_damping_ratio: z, ..model.clone() };
        rates.push(wear::predict_with_progress(&m, &core, &mut |_| true)?.growth_rates_per_m);
    }
    for (i, o) in r.order_growth.iter_mut().enumerate() {
        let db = [rates[0][i] * 1e7 * DB_PER_NEPER, rates[1][i] * 1e7 * DB_PER_NEPER];
        o.growth_db_per_10000km_damping_range = Some(db);
        o.distance_to_alarm_km_damping_range = Some(db.map(|d| to_alarm_km(o.initial_level_db, r.alarm_level_db, d)));
    }
    r.damping_range = Some([lo, hi]);
    r.notes.push(format!(
        "growth rates and distances to the alarm are also given with every mode's structural damping at {} and {} (the published range, docs/defaults.md), by the frequency engine",
        percent(lo),
        percent(hi)
    ));
    with_speed_spread(model, input, r)
}

/// The mean of a function sampled at evenly spaced points, ends included, by the
/// trapezoidal rule (exact for a straight line); the one value for one point.
pub fn trapezoid_mean(values: &[f64]) -> f64 {
    match values.len() {
        0 => f64::NAN,
        1 => values[0],
        n => (values.iter().sum::<f64>() - 0.5 * (values[0] + values[n - 1])) / (n - 1) as f64,
    }
}

/// The speeds a spread of ±`spread_kmh` about `speed_kmh` is sampled at
/// ([`SPEED_SPREAD_POINTS`], evenly, ends included), each within the speed's limit.
pub fn spread_speeds_kmh(speed_kmh: f64, spread_kmh: f64) -> Vec<f64> {
    let n = SPEED_SPREAD_POINTS;
    (0..n)
        .map(|k| (speed_kmh - spread_kmh + 2.0 * spread_kmh * k as f64 / (n - 1) as f64).clamp(wheel_polygon_core::limits::SPEED_KMH.min, wheel_polygon_core::limits::SPEED_KMH.max))
        .collect()
}

/// Each order's growth rate averaged over the speed spread (every speed in
/// ±spread equally often: the trapezoidal mean of the rates at
/// [`spread_speeds_kmh`]), by the frequency engine over one step. Growth per distance
/// adds up over the speeds a wheel runs at, so the mean of the rates is the rate.
fn with_speed_spread(model: &RotorModel, input: &WearInput, mut r: WearReport) -> Result<WearReport, Errors> {
    // Paper mode has no growth rates (order_growth is empty).
    if input.speed_spread_kmh <= 0.0 || r.order_growth.is_empty() {
        return Ok(r);
    }
    let mut rates = Vec::with_capacity(SPEED_SPREAD_POINTS);
    for v in spread_speeds_kmh(input.simulation.speed_kmh, input.speed_spread_kmh) {
        let at = WearInput { simulation: SimulationInput { speed_kmh: v, ..input.simulation.clone() }, ..input.clone() };
        let mut core = at.to_core();
        core.settings.engine = Engine::Frequency;
        core.distance_m = Some(core.step_m);
        rates.push(wear::predict_with_progress(model, &core, &mut |_| true)?.growth_rates_per_m);
    }
    let mean: Vec<f64> = (0..r.order_growth.len()).map(|i| trapezoid_mean(&rates.iter().map(|x| x[i]).collect::<Vec<_>>())).collect();
    for (o, g) in r.order_growth.iter_mut().zip(&mean) {
        let db = g * 1e7 * DB_PER_NEPER;
        o.growth_db_per_10000km_speed_spread = Some(db);
        o.distance_to_alarm_km_speed_spread = to_alarm_km(o.initial_level_db, r.alarm_level_db, db);
    }
    r.speed_spread_kmh = Some(input.speed_spread_kmh);
    r.notes.push(format!(
        "growth rates and distances to the alarm are also given averaged over {} ± {} km/h (every speed between equally often; a stated spread, not a published one), by the frequency engine",
        crate::fields::text(input.simulation.speed_kmh),
        crate::fields::text(input.speed_spread_kmh)
    ));
    Ok(r)
}

/// A damping ratio as people write it, "0.5 %".
pub(crate) fn percent(z: f64) -> String {
    format!("{} %", number_text(z * 100.0))
}

/// As [`predict_with_progress`] for a job planned once for several speeds (a
/// sweep, the polygons): the input checked against `plan` and [`WEAR_BUDGET`].
/// `damping_range`: also give each growth rate at the ends of the damping's range (the
/// polygons do; a sweep, which would run three times as long, does not).
pub(crate) fn predict_planned(model: &RotorModel, input: &WearInput, plan: &RunPlan, progress: Progress, damping_range: bool) -> Result<WearReport, Errors> {
    input.check()?;
    input.check_planned(plan, &WEAR_BUDGET)?;
    let p = wear::predict_with_progress(model, &input.to_core(), progress)?;
    with_damping(model, input, input.report(p), damping_range)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spread_is_sampled_evenly_and_averaged_by_the_trapezoidal_rule() {
        // Exact for a straight line; the ends count half.
        assert_eq!(trapezoid_mean(&[0.0, 1.0, 2.0, 3.0, 4.0]), 2.0);
        assert_eq!(trapezoid_mean(&[1.0, 0.0, 0.0, 0.0, 1.0]), 0.25);
        assert_eq!(trapezoid_mean(&[0.0, 0.0, 4.0]), 1.0);
        assert_eq!(trapezoid_mean(&[7.0]), 7.0);
        assert!(trapezoid_mean(&[]).is_nan());
        let s = spread_speeds_kmh(263.0, 2.0);
        assert_eq!(s.len(), SPEED_SPREAD_POINTS);
        assert_eq!((s[0], s[SPEED_SPREAD_POINTS - 1]), (261.0, 265.0));
        assert!(s.windows(2).all(|w| (w[1] - w[0] - 0.1).abs() < 1e-9), "{s:?}");
        // Within the speed's limits at its ends.
        assert_eq!(spread_speeds_kmh(599.0, 2.0)[SPEED_SPREAD_POINTS - 1], 600.0);
        assert_eq!(spread_speeds_kmh(2.0, 2.0)[0], 1.0);
    }

    #[test]
    fn the_estimated_steps_are_the_steps_the_engine_takes() {
        let model = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model();
        let plan = wheel_rail::plan(&model, WearInput::paper().simulation.run.coordinates).unwrap();
        let paper = WearInput { distance_km: None, ..WearInput::paper().with(|r| { r.revolutions = 2; r.settle_revolutions = 1; }) };
        let mut feedback = WearInput::feedback();
        feedback.settings.revolutions = 1;
        feedback.settings.settle_revolutions = 1;
        feedback.distance_km = Some(3.0 * feedback.step_km);
        for (mut w, speed) in [(paper, 300.0), (feedback, 350.0)] {
            w.simulation.speed_kmh = speed;
            let est = w.check_planned(&plan, &WEAR_BUDGET).unwrap();
            let r = predict(&model, &w).unwrap();
            let track = wheel_rail::WheelTrack::new(&model, &w.simulation.to_core()).unwrap();
            assert_eq!(est.time_steps, (r.revolutions_simulated * track.steps_per_revolution()) as f64, "{:?}", w.settings.mode);
            assert_eq!(w.revolutions_run(), r.revolutions_simulated as f64);
            assert_eq!(plan.coordinates, r.coordinates);
        }
        // The frequency engine integrates no time steps.
        let mut f = WearInput::feedback();
        f.settings.engine = Engine::Frequency;
        assert_eq!(f.work(&plan).time_steps, 0.0);
        assert!(f.work(&plan).operations > 0.0);
    }

    #[test]
    fn a_default_step_is_refined_for_the_highest_order_and_then_passes() {
        let model = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model();
        let plan = wheel_rail::plan(&model, WearInput::paper().simulation.run.coordinates).unwrap();
        let mut w = WearInput::paper();
        w.simulation.speed_kmh = 262.0;
        assert_eq!(w.refine_time_step(&[262.0]), None, "the paper's case is resolved already");
        // 600 km/h on a 300 mm wheel: order 60 passes at 10.6 kHz.
        w.simulation.speed_kmh = 600.0;
        w.simulation.diameter_mm = 300.0;
        assert_eq!(w.check_planned(&plan, &WEAR_BUDGET).unwrap_err().0[0].field, "time_step_s");
        let dt = w.refine_time_step(&[600.0]).unwrap();
        assert!(dt <= 9.43e-6 && dt > 9.3e-6, "{dt}");
        assert!(w.check_planned(&plan, &WEAR_BUDGET).is_ok());
        assert_eq!(w.refine_time_step(&[600.0]), None);
    }

    #[test]
    fn the_defaults_fit_their_budgets_and_the_issue_cases_do_not() {
        let model = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model();
        let plan = wheel_rail::plan(&model, WearInput::paper().simulation.run.coordinates).unwrap();
        let at = |mut w: WearInput, v: f64| {
            w.simulation.speed_kmh = v;
            w
        };
        for w in [at(WearInput::paper(), 262.0), at(WearInput::feedback(), 263.0)] {
            let ops = w.check_planned(&plan, &WEAR_BUDGET).unwrap().operations;
            assert!(ops < WEAR_BUDGET.max_operations / 4.0, "{ops:e}");
        }
        let mut fb = at(WearInput::feedback(), 263.0);
        fb.distance_km = Some(50_000.0);
        assert!(fb.check_planned(&plan, &WEAR_BUDGET).is_ok(), "the README's feedback run");
        fb.distance_km = Some(1e6);
        fb.settings.revolutions = 400;
        let e = fb.check_planned(&plan, &WEAR_BUDGET).unwrap_err();
        assert_eq!(e.0[0].field, "revolutions");
        let e = at(WearInput::paper(), 1.0).check_planned(&plan, &WEAR_BUDGET).unwrap_err();
        assert_eq!(e.0[0].field, "speed_kmh");
        // The README's sweep: in the frequency engine within the budget, not in the time domain.
        let speeds = crate::wear::parse_speed_range("240:350:111").unwrap();
        let mut sweep = WearInput::feedback();
        sweep.settings.engine = Engine::Frequency;
        assert!(check_sweep(&model, &sweep, &speeds).is_ok());
        sweep.settings.engine = Engine::TimeDomain;
        assert_eq!(check_sweep(&model, &sweep, &speeds).unwrap_err().0[0].field, "speeds_kmh");
        // The page's default sweep (paper mode, 111 speeds) at the largest wheel.
        let mut page = WearInput::paper();
        page.simulation.diameter_mm = 1500.0;
        assert!(check_sweep(&model, &page, &speeds).is_ok());
    }

    #[test]
    fn defaults_convert_to_si() {
        for w in [WearInput::paper(), WearInput::feedback()] {
            let c = w.to_core();
            assert_eq!(c.distance_m, w.distance_km.map(|d| d * 1e3));
            assert_eq!(c.step_m, 5e6);
            assert_eq!(c.simulation.diameter_m, 0.92);
            assert!((c.simulation.speed_m_s - 300.0 / 3.6).abs() < 1e-12);
            assert!(w.check().is_ok() && c.check().is_ok());
        }
        assert_eq!(km_to_m(MAX_DISTANCE_KM), wear::MAX_DISTANCE_M);
    }

    #[test]
    fn the_json_is_in_the_units_people_type() {
        let j = serde_json::to_value(WearInput::feedback()).unwrap();
        let keys: Vec<&str> = j.as_object().unwrap().keys().map(String::as_str).collect();
        for k in ["mode", "engine", "law", "simulation", "bins", "distance_km", "revolutions", "step_km", "settle_revolutions", "initial_roughness_db", "max_order", "dominant_min_order", "alarm_level_db", "modes_in_loop", "speed_spread_kmh"] {
            assert!(keys.contains(&k), "{k} missing from {keys:?}");
        }
        assert_eq!(keys.len(), 15);
        assert_eq!((j["distance_km"].as_f64(), j["step_km"].as_f64()), (Some(50_000.0), Some(5000.0)));
        assert_eq!((j["simulation"]["speed_kmh"].as_f64(), j["simulation"]["diameter_mm"].as_f64()), (Some(300.0), Some(920.0)));
        assert_eq!(serde_json::from_value::<WearInput>(j).unwrap(), WearInput::feedback());
        // Partial input takes the defaults; SI names are not the interface.
        let w: WearInput = serde_json::from_str(r#"{"simulation": {"speed_kmh": 263}, "step_km": 100}"#).unwrap();
        assert_eq!((w.simulation.speed_kmh, w.simulation.diameter_mm, w.step_km), (263.0, 920.0, 100.0));
        assert!(serde_json::from_str::<WearInput>(r#"{"step_m": 100}"#).is_err());
        assert!(serde_json::from_str::<WearInput>(r#"{"simulation": {"speed_m_s": 80}}"#).is_err());
    }

    #[test]
    fn errors_name_the_fields_people_type() {
        let field = |w: WearInput| w.check().unwrap_err().0[0].field.clone();
        let p = WearInput::paper();
        assert_eq!(field(WearInput { simulation: SimulationInput { speed_kmh: 700.0, ..p.simulation.clone() }, ..p.clone() }), "speed_kmh");
        assert_eq!(field(WearInput { simulation: SimulationInput { diameter_mm: 9200.0, ..p.simulation.clone() }, ..p.clone() }), "diameter_mm");
        assert_eq!(field(WearInput { distance_km: Some(-1.0), ..p.clone() }), "distance_km");
        assert_eq!(field(WearInput { step_km: 1.0, ..WearInput::feedback() }), "step_km");
        assert_eq!(field(p.with(|r| r.law = WearLaw { band_width_m: 1.0, ..p.settings.law })), "band_width_mm");
        // The law is checked before the run, as before the core took SI.
        let both = WearInput { simulation: SimulationInput { speed_kmh: -1.0, ..p.simulation.clone() }, ..p.with(|r| r.law = WearLaw { density_kg_m3: 1.0, ..p.settings.law }) };
        assert_eq!(field(both), "density");
        assert_eq!(field(p.with(|r| r.bins = 3)), "bins");
    }
}

/// The core's own check of its SI input, reached with the application's defaults
/// (moved here from the core, which has no defaults of the application's).
#[cfg(test)]
mod core_checks {
    use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
    use wheel_polygon_core::wear::*;

    /// The application's paper-mode input in SI, the core's own entry point.
    fn paper() -> WearInput {
        crate::wear::WearInput::paper().to_core()
    }

    #[test]
    fn the_core_checks_its_own_input() {
        // Called directly (as the benches and the fuzz harness do), the core refuses what
        // the application would, naming its SI field; nothing is simulated first.
        let m = WheelsetParameters::default().model();
        let feedback = crate::wear::WearInput::feedback().to_core();
        let cases: Vec<(WearInput, &str)> = vec![
            (paper().with(|r| r.bins = 8), "bins"),
            (paper().with(|r| r.bins = MAX_BINS + 1), "bins"),
            (paper().with(|r| r.revolutions = 0), "revolutions"),
            (paper().with(|r| r.revolutions = MAX_SIMULATED_REVOLUTIONS + 1), "revolutions"),
            (paper().with(|r| r.settle_revolutions = MAX_SIMULATED_REVOLUTIONS + 1), "settle_revolutions"),
            (WearInput { distance_m: Some(0.0), ..paper() }, "distance_m"),
            (WearInput { distance_m: Some(MAX_DISTANCE_M * 1.01), ..paper() }, "distance_m"),
            (WearInput { distance_m: Some(f64::NAN), ..paper() }, "distance_m"),
            (WearInput { step_m: 0.0, ..feedback.clone() }, "step_m"),
            (WearInput { distance_m: Some(1e6), step_m: 1e6 / (MAX_STEPS as f64 + 0.5), ..feedback.clone() }, "step_m"),
            (
                WearInput { simulation: feedback.simulation.with(|r| r.traction_creepage = 0.0), ..feedback.with(|r| r.engine = Engine::Frequency) },
                "traction_creepage",
            ),
            (paper().with(|r| r.initial_roughness_db = Some(41.0)), "initial_roughness_db"),
            (paper().with(|r| r.initial_roughness_db = Some(f64::INFINITY)), "initial_roughness_db"),
            (paper().with(|r| r.dominant_min_order = 0), "dominant_min_order"),
            (paper().with(|r| r.max_order = MAX_ORDER + 1), "max_order"),
            (paper().with(|r| { r.bins = 64; r.max_order = 32; r.dominant_min_order = 2; }), "max_order"),
            (paper().with(|r| r.law = WearLaw { band_width_m: 0.0, ..WearLaw::default() }), "band_width_m"),
            (WearInput { simulation: paper().simulation.with(|r| r.time_step_s = 0.0), ..paper() }, "time_step_s"),
        ];
        for (input, field) in cases {
            let e = predict(&m, &input).unwrap_err();
            assert_eq!(e.0[0].field, field, "{e}");
        }
        // The edges that are allowed: exactly MAX_STEPS steps, 16 and MAX_BINS bins, the
        // highest order just below half the bins, -60 and 40 dB.
        for ok in [
            WearInput { distance_m: Some(1e6), step_m: 1e6 / MAX_STEPS as f64, ..feedback.clone() },
            paper().with(|r| { r.bins = 16; r.max_order = 7; r.dominant_min_order = 2; }),
            paper().with(|r| r.bins = MAX_BINS),
            paper().with(|r| { r.bins = 64; r.max_order = 31; r.dominant_min_order = 2; }),
            paper().with(|r| r.initial_roughness_db = Some(-60.0)),
            paper().with(|r| r.initial_roughness_db = Some(40.0)),
            paper().with(|r| { r.revolutions = MAX_SIMULATED_REVOLUTIONS; r.settle_revolutions = MAX_SIMULATED_REVOLUTIONS; }),
            // The run's own duration is not the wear's input: the revolutions set it.
            WearInput { simulation: paper().simulation.with(|r| r.duration_s = 0.0), ..paper() },
        ] {
            assert!(ok.check().is_ok(), "{:?}", ok.check());
        }
    }

}
