//! The page's predicted-polygons form as a job: its fields (labels, units,
//! defaults, ranges), reading what was typed into a wear prediction, the
//! polygons at several speeds (a wear prediction and a wheel–track run per
//! speed, one speed per step so a Web Worker can report progress and be
//! cancelled), their summary rows and captions, and the speed sweep's input.
//!
//! Every error names the form key that was typed (`wear_eccentricity_mm`), which
//! is also the input's id on the page.

use std::collections::BTreeMap;

use serde::Serialize;

use super::fields::{text, Field};
use super::transient::{Contact, PeakKind, TransientReport};
use super::wear::{speeds_by_step, SweepInput};
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{POLYGONS_BUDGET, TRANSIENT_BUDGET, WEAR_BUDGET, 
    clip, Limit, BAND_WIDTH_MM, DIAMETER_MM, DISTANCE_KM, ECCENTRICITY_MM, REVOLUTIONS, ROUGHNESS_DB, SPEED_KMH,
    TRACTION_CREEPAGE, WEAR_COEFFICIENT,
};
use wheel_polygon_core::rotor::RotorModel;
use super::prediction::{WearInput, WearReport};
use wheel_polygon_core::wear::{Engine, Evolution, WearForm as LawForm};
use wheel_polygon_core::wheel_rail::Start;

/// Most speeds drawn as polygons side by side.
pub const MAX_POLYGONS: usize = 8;
/// Length of the wheel–track run beside each polygon (for its displacement
/// spectrum and time histories), s, from the steady unbalance response.
pub const SPECTRUM_RUN_S: f64 = 0.5;
/// Rail roughness of that run when the form leaves it blank, dB re 1 µm: a
/// `transient` run's default.
pub const SPECTRUM_RAIL_ROUGHNESS_DB: f64 = crate::transient::RUN_RAIL_ROUGHNESS_DB;
/// The polygons' speeds the form starts with, km/h: the paper's Figure 7.
pub const DEFAULT_SPEEDS_KMH: &str = "240, 260, 262, 335";
/// The speed sweep the form starts with: from, to, step, km/h.
pub const DEFAULT_SWEEP_KMH: (f64, f64, f64) = (240.0, 350.0, 1.0);

/// The hint beside the polygons' speeds: the list rule of [`wheel_polygon_core::limits::split_list`].
pub const SPEEDS_HINT: &str = "separated by commas; by ';' when a speed has a decimal comma (262,5; 300)";

const SPEED_STEP_KMH: Limit = Limit { what: "speed step", unit: "km/h", min: 0.0, max: 600.0, min_inclusive: false };

fn mode_name(m: Evolution) -> &'static str {
    match m {
        Evolution::Paper => "paper",
        Evolution::Feedback => "feedback",
    }
}

fn defaults(mode: Evolution) -> WearInput {
    match mode {
        Evolution::Paper => WearInput::paper(),
        Evolution::Feedback => WearInput::feedback(),
    }
}

fn opt_text(x: Option<f64>) -> String {
    x.map(text).unwrap_or_default()
}

/// The form's fields with the defaults of this evolution mode.
pub fn fields(mode: Evolution) -> Vec<Field> {
    let d = defaults(mode);
    let s = &d.simulation;
    vec![
        Field::choice("wear_mode", "Evolution", mode_name(mode), &[("paper", "Paper (no feedback)"), ("feedback", "Feedback (profile updated)")]),
        Field::choice("wear_engine", "Feedback engine", "time_domain", &[("time_domain", "Time domain (Newmark)"), ("frequency", "Frequency domain (fast, linear)")]),
        Field::number("wear_speeds_kmh", "Speeds for the polygons", &SPEED_KMH, DEFAULT_SPEEDS_KMH.into()).hint(SPEEDS_HINT).list(),
        Field::number("wear_eccentricity_mm", "Mass eccentricity per wheel", &ECCENTRICITY_MM, text(s.run.eccentricity_m * 1e3)),
        Field::number("wear_revolutions", "Revolutions simulated", &REVOLUTIONS, d.settings.revolutions.to_string())
            .hint("per step in feedback")
            .integer()
            .unit("rev"),
        Field::number("wear_distance_km", "Distance", &DISTANCE_KM, opt_text(d.distance_km)).optional("blank: the simulated revolutions only"),
        Field::number("wear_step_km", "Distance step", &DISTANCE_KM, text(d.step_km)).hint("feedback"),
        Field::number("wear_initial_roughness_db", "Initial wheel roughness per order", &ROUGHNESS_DB, opt_text(d.settings.initial_roughness_db))
            .optional("blank: round"),
        Field::number("wear_rail_roughness_db", "Rail roughness", &ROUGHNESS_DB, opt_text(s.run.rail_roughness_db)).optional("blank: smooth"),
        Field::choice("wear_form", "Wear law", "consistent", &[("consistent", "K_w F_x ξ / (ρ b_w): friction work"), ("paper_literal", "K_w F_x / (ρ b_w): as printed")]),
        Field::choice("wear_contact", "Contact patch", "paper", &[("paper", "Paper: a 10 mm, b 5 mm, C11 5.10"), ("hertz", "Hertz at the current load (300 mm rail crown)")]),
        Field::number("wear_coefficient", "Wear coefficient K_w", &WEAR_COEFFICIENT, text(d.settings.law.coefficient_kg_per_n_m)),
        Field::number("wear_band_mm", "Wear band width b_w", &BAND_WIDTH_MM, text(d.settings.law.band_width_m * 1e3)),
        Field::number("wear_traction", "Mean traction creepage", &TRACTION_CREEPAGE, text(s.run.traction_creepage)).unit("–"),
        Field::number("wear_speed_spread_kmh", "Speed spread ±", &super::prediction::SPEED_SPREAD_KMH, text(d.speed_spread_kmh)).hint("feedback; growth also averaged over it; 0: none"),
        Field::number("wear_sweep_from_kmh", "Speed sweep: from", &SPEED_KMH, text(DEFAULT_SWEEP_KMH.0)),
        Field::number("wear_sweep_to_kmh", "Speed sweep: to", &SPEED_KMH, text(DEFAULT_SWEEP_KMH.1)),
        Field::number("wear_sweep_step_kmh", "Speed sweep: step", &SPEED_STEP_KMH, text(DEFAULT_SWEEP_KMH.2)),
    ]
}

/// The form's keys.
pub fn keys() -> Vec<&'static str> {
    fields(Evolution::Paper).into_iter().map(|f| f.key).collect()
}

/// What was typed, read into a wear prediction for the calculator's wheel diameter.
#[derive(Debug, Clone, PartialEq)]
pub struct WearForm {
    /// The prediction at one speed (its speed is set per polygon or sweep speed).
    pub wear: WearInput,
    pub contact: Contact,
    /// The polygons' speeds, km/h.
    pub speeds_kmh: Vec<f64>,
}

/// Collects every field's error instead of stopping at the first.
struct Reader<'a> {
    form: &'a BTreeMap<String, String>,
    errors: Vec<Error>,
}

impl Reader<'_> {
    fn raw(&self, key: &str) -> &str {
        self.form.get(key).map(|s| s.trim()).unwrap_or("")
    }
    fn fail<T>(&mut self, e: Error, fallback: T) -> T {
        self.errors.push(e);
        fallback
    }
    fn number(&mut self, key: &str, limit: &Limit) -> f64 {
        let t = self.raw(key).to_string();
        match limit.parse(key, &t) {
            Ok(v) => v,
            Err(e) => self.fail(e, f64::NAN),
        }
    }
    fn optional(&mut self, key: &str, limit: &Limit) -> Option<f64> {
        if self.raw(key).is_empty() {
            None
        } else {
            Some(self.number(key, limit))
        }
    }
    fn whole(&mut self, key: &str, limit: &Limit) -> usize {
        let t = self.raw(key).to_string();
        match t.parse::<u64>() {
            Ok(v) => match limit.check(key, v as f64) {
                Ok(_) => v as usize,
                Err(e) => self.fail(e, 0),
            },
            Err(_) => self.fail(
                Error::new(key, format!("{} must be a whole number {}, got '{}'", limit.what, limit.range_text(), clip(&t))),
                0,
            ),
        }
    }
    fn choice<T>(&mut self, key: &str, what: &str, options: &[(&str, T)]) -> Option<T>
    where
        T: Copy,
    {
        let t = self.raw(key).to_string();
        match options.iter().find(|(name, _)| *name == t) {
            Some(&(_, v)) => Some(v),
            None => {
                let names: Vec<String> = options.iter().map(|(n, _)| format!("'{n}'")).collect();
                self.errors.push(Error::new(key, format!("{what} must be {}, got '{}'", names.join(" or "), clip(&t))));
                None
            }
        }
    }
}

/// The form key of a field the core or another job reported (`eccentricity_m`,
/// `simulation.traction_creepage`, `sweep_to_kmh`), so the page marks the input typed.
fn form_key(field: &str) -> Option<&'static str> {
    let last = field.rsplit('.').next().unwrap_or(field);
    Some(match last {
        "speed_kmh" | "speeds_kmh" => "wear_speeds_kmh",
        "eccentricity_m" | "eccentricity_mm" => "wear_eccentricity_mm",
        "revolutions" | "settle_revolutions" => "wear_revolutions",
        "distance_km" => "wear_distance_km",
        "step_km" => "wear_step_km",
        "initial_roughness_db" => "wear_initial_roughness_db",
        "rail_roughness_db" => "wear_rail_roughness_db",
        "wear_coefficient" | "coefficient_kg_per_n_m" => "wear_coefficient",
        "band_width_mm" | "band_width_m" => "wear_band_mm",
        "traction_creepage" => "wear_traction",
        "speed_spread_kmh" => "wear_speed_spread_kmh",
        "sweep_from_kmh" => "wear_sweep_from_kmh",
        "sweep_to_kmh" => "wear_sweep_to_kmh",
        "sweep_step_kmh" => "wear_sweep_step_kmh",
        "diameter_mm" => "diameter_mm",
        _ => return None,
    })
}

/// Errors from below renamed to the form's keys (fields the form has no input for
/// keep their names; the page shows those in the panel's status line).
fn in_form_terms(e: Errors) -> Errors {
    Errors(
        e.0.into_iter()
            .map(|mut x| {
                if let Some(k) = form_key(&x.field) {
                    x.field = k.to_string();
                }
                x
            })
            .collect(),
    )
}

impl WearForm {
    /// Reads the form (text per key, as typed; a missing key reads as blank) for a
    /// wheel of `diameter_mm` (the calculator's). Every bad field is reported.
    pub fn read(form: &BTreeMap<String, String>, diameter_mm: f64) -> Result<Self, Errors> {
        let mut r = Reader { form, errors: Vec::new() };
        let mode = r.choice("wear_mode", "the evolution", &[("paper", Evolution::Paper), ("feedback", Evolution::Feedback)]);
        let mut wear = defaults(mode.unwrap_or(Evolution::Paper));
        if let Err(e) = DIAMETER_MM.check("diameter_mm", diameter_mm) {
            r.errors.push(e);
        }
        wear.simulation.diameter_mm = diameter_mm;
        let engine = r.choice("wear_engine", "the feedback engine", &[("time_domain", Engine::TimeDomain), ("frequency", Engine::Frequency)]);
        wear.settings.engine = if wear.settings.mode == Evolution::Feedback { engine.unwrap_or(Engine::TimeDomain) } else { Engine::TimeDomain };
        let speeds_kmh = match wheel_polygon_core::limits::parse_numbers("wear_speeds_kmh", r.raw("wear_speeds_kmh"), &SPEED_KMH, MAX_POLYGONS, "speeds") {
            Ok(v) => v,
            Err(e) => r.fail(e, Vec::new()),
        };
        wear.simulation.run.eccentricity_m = r.number("wear_eccentricity_mm", &ECCENTRICITY_MM) * 1e-3;
        wear.settings.revolutions = r.whole("wear_revolutions", &REVOLUTIONS);
        wear.distance_km = r.optional("wear_distance_km", &DISTANCE_KM);
        if wear.settings.mode == Evolution::Feedback {
            wear.step_km = r.number("wear_step_km", &DISTANCE_KM);
            wear.speed_spread_kmh = r.number("wear_speed_spread_kmh", &super::prediction::SPEED_SPREAD_KMH);
        }
        wear.settings.initial_roughness_db = r.optional("wear_initial_roughness_db", &ROUGHNESS_DB);
        wear.simulation.run.rail_roughness_db = r.optional("wear_rail_roughness_db", &ROUGHNESS_DB);
        if let Some(f) = r.choice("wear_form", "the wear law", &[("consistent", LawForm::Consistent), ("paper_literal", LawForm::PaperLiteral)]) {
            wear.settings.law.form = f;
        }
        let contact = r.choice("wear_contact", "the contact patch", &[("paper", Contact::Paper), ("hertz", Contact::Hertz)]).unwrap_or(Contact::Paper);
        wear.settings.law.coefficient_kg_per_n_m = r.number("wear_coefficient", &WEAR_COEFFICIENT);
        wear.settings.law.band_width_m = r.number("wear_band_mm", &BAND_WIDTH_MM) * 1e-3;
        wear.simulation.run.traction_creepage = r.number("wear_traction", &TRACTION_CREEPAGE);
        // The sweep's fields are read when a sweep is asked for ([`sweep_input`]).
        if !r.errors.is_empty() {
            return Err(Errors(r.errors));
        }
        wear.simulation.run.creep = contact.creep_law(diameter_mm, wear.simulation.run.wheel_load_n).map_err(in_form_terms)?;
        // The form has no time step: the default one, refined if a small wheel at a
        // high speed needs it for the highest order (docs/hardening.md, "Time steps").
        wear.refine_time_step(&speeds_kmh);
        let mut probe = wear.clone();
        probe.simulation.speed_kmh = speeds_kmh[0];
        probe.check().map_err(in_form_terms)?;
        Ok(Self { wear, contact, speeds_kmh })
    }

    /// The wheel–track run beside the polygon at `speed_kmh`.
    fn spectrum_run(&self, speed_kmh: f64) -> super::transient::SimulationInput {
        let mut s = self.wear.simulation.clone();
        s.speed_kmh = speed_kmh;
        s.run.start = Start::SteadyUnbalance;
        s.run.duration_s = SPECTRUM_RUN_S;
        s.run.rail_roughness_db = Some(s.run.rail_roughness_db.unwrap_or(SPECTRUM_RAIL_ROUGHNESS_DB));
        s
    }
}

/// The sweep's speeds from the form's from, to and step fields, km/h.
pub fn sweep_speeds(form: &BTreeMap<String, String>) -> Result<Vec<f64>, Errors> {
    let mut r = Reader { form, errors: Vec::new() };
    let from = r.number("wear_sweep_from_kmh", &SPEED_KMH);
    let to = r.number("wear_sweep_to_kmh", &SPEED_KMH);
    let step = r.number("wear_sweep_step_kmh", &SPEED_STEP_KMH);
    if !r.errors.is_empty() {
        return Err(Errors(r.errors));
    }
    speeds_by_step(from, to, step).map_err(in_form_terms)
}

/// The speed sweep of the form for a wheel of `diameter_mm`: the sweep's fields'
/// errors and the prediction's, all at once.
pub fn sweep_input(form: &BTreeMap<String, String>, diameter_mm: f64) -> Result<SweepInput, Errors> {
    match (sweep_speeds(form), WearForm::read(form, diameter_mm)) {
        (Ok(speeds_kmh), Ok(mut w)) => {
            w.wear.refine_time_step(&speeds_kmh);
            Ok(SweepInput { speeds_kmh, wear: w.wear })
        }
        (Err(mut a), Err(b)) => {
            a.0.extend(b.0);
            Err(a)
        }
        (Err(e), _) | (_, Err(e)) => Err(e),
    }
}

/// One polygon's row of the page's table and its caption.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PolygonRow {
    pub speed_kmh: f64,
    pub rotation_frequency_hz: f64,
    /// f1/f2 with f1 the run's constant-frequency peak; None when it has none.
    pub frequency_ratio: Option<f64>,
    pub constant_frequency_hz: Option<f64>,
    pub dominant_order: u32,
    pub dominant_amplitude_um: f64,
    pub dominant_level_db: Option<f64>,
    pub mean_wear_um: f64,
    /// Feedback: the order that grows fastest (of the orders searched for the
    /// dominant one), its rate, dB per 10,000 km, and its distance to the alarm
    /// level, km; none in paper mode.
    pub fastest_order: Option<u32>,
    pub fastest_growth_db_per_10000km: Option<f64>,
    /// Its growth with every mode's structural damping at the low and high end of the
    /// published range (the report's `damping_range`), dB per 10,000 km.
    pub fastest_growth_db_per_10000km_damping_range: Option<[f64; 2]>,
    /// Its growth averaged over the speed spread (the report's `speed_spread_kmh`), dB per 10,000 km.
    pub fastest_growth_db_per_10000km_speed_spread: Option<f64>,
    pub distance_to_alarm_km: Option<f64>,
    /// False when the profile left the linear model (the amplitudes are then not a prediction).
    pub within_model: bool,
    /// Growth per distance step, the prediction's notes and lost contact, in words.
    pub notes: String,
    /// "v = 263 km/h · f1/f2 = 23.02 · N = 23 · 1.23 µm · wear × 1500".
    pub caption: String,
}

/// The polygons at every speed, with one exaggeration for all the polar plots so
/// their shapes compare.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PolygonsReport {
    pub reports: Vec<WearReport>,
    pub runs: Vec<TransientReport>,
    pub rows: Vec<PolygonRow>,
    /// Deviation × this on the polar plots.
    pub exaggeration: f64,
    /// What was run, in words: mode, law, distance, revolutions, time step.
    pub summary: String,
}

/// A number as the page's tables show it: three significant digits between 0.01
/// and 10⁴, else 1.23e5.
pub fn short(x: f64) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    let a = x.abs();
    if (0.01..1e4).contains(&a) {
        let digits = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{x:.2e}")
    }
}

/// Checks the polygons job before it runs: at each speed the prediction (its time
/// step, its work within [`WEAR_BUDGET`]) and the run beside it (within
/// [`TRANSIENT_BUDGET`]), and their work in all against [`POLYGONS_BUDGET`]
/// (docs/hardening.md, "Work per job"). The plan, made once for every speed.
fn check_job(model: &RotorModel, form: &WearForm) -> Result<wheel_polygon_core::wheel_rail::RunPlan, Errors> {
    let plan = wheel_polygon_core::wheel_rail::plan(model, form.wear.simulation.run.coordinates)?;
    let mut total = 0.0;
    for &v in &form.speeds_kmh {
        let mut w = form.wear.clone();
        w.simulation.speed_kmh = v;
        total += w.check_planned(&plan, &WEAR_BUDGET)?.operations;
        let run = form.spectrum_run(v);
        run.check_planned(&plan, &TRANSIENT_BUDGET)?;
        total += run.operations(&plan);
    }
    let what = format!("the polygons at {} speeds, each a wear prediction and a wheel–track run", form.speeds_kmh.len());
    POLYGONS_BUDGET.check("wear_speeds_kmh", total, &what, "give fewer speeds or simulate fewer revolutions")?;
    Ok(plan)
}

/// The polygons at the form's speeds, one speed per [`Polygons::step`].
pub struct Polygons {
    model: RotorModel,
    form: WearForm,
    plan: wheel_polygon_core::wheel_rail::RunPlan,
    reports: Vec<WearReport>,
    runs: Vec<TransientReport>,
}

impl Polygons {
    pub fn new(model: &RotorModel, form: WearForm) -> Result<Self, Errors> {
        model.validate()?;
        let plan = check_job(model, &form).map_err(in_form_terms)?;
        Ok(Self { model: model.clone(), form, plan, reports: Vec::new(), runs: Vec::new() })
    }

    pub fn len(&self) -> usize {
        self.form.speeds_kmh.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn done(&self) -> usize {
        self.reports.len()
    }

    /// The speed the next step computes, km/h.
    pub fn next_speed_kmh(&self) -> Option<f64> {
        self.form.speeds_kmh.get(self.done()).copied()
    }

    /// Computes the next speed's prediction and run; `progress` gets the fraction of
    /// the whole job done and may return false to stop. False once all are done.
    pub fn step(&mut self, progress: &mut dyn FnMut(f64) -> bool) -> Result<bool, Errors> {
        let Some(v) = self.next_speed_kmh() else { return Ok(false) };
        let (i, n) = (self.done() as f64, self.len() as f64);
        let mut w = self.form.wear.clone();
        w.simulation.speed_kmh = v;
        let r = super::prediction::predict_planned(&self.model, &w, &self.plan, &mut |f| progress((i + 0.8 * f) / n), true).map_err(in_form_terms)?;
        let mut t = super::transient::transient_report_planned(&self.model, &self.form.spectrum_run(v), &self.plan, &TRANSIENT_BUDGET)
            .map_err(in_form_terms)?;
        // Histories only for the first speed: they are large (one row per time step).
        if !self.runs.is_empty() {
            t.csv.clear();
        }
        self.reports.push(r);
        self.runs.push(t);
        progress((i + 1.0) / n);
        Ok(self.done() < self.len())
    }

    pub fn report(&self) -> Result<PolygonsReport, Errors> {
        let Some(first) = self.reports.first() else {
            return Err(Error::new("wear_speeds_kmh", "no polygon has been computed yet").into());
        };
        let peak = self.reports.iter().flat_map(|r| r.profile_um.iter()).fold(0.0f64, |a, v| a.max(v.abs()));
        let exaggeration = super::measured::exaggeration_for(peak, first.diameter_mm);
        let k_text = super::measured::exaggeration_text(exaggeration);
        let rows = self
            .reports
            .iter()
            .zip(&self.runs)
            .map(|(r, run)| {
                let p = run.peaks.iter().find(|p| p.kind == PeakKind::ConstantFrequency);
                let ratio = p.map(|p| p.frequency_hz / run.rotation_frequency_hz);
                let dom = r.orders.iter().find(|o| o.order == r.dominant_order);
                let growth = if r.growth.len() > 2 {
                    let steps: Vec<String> = r.growth.iter().map(|g| format!("{}: {}", g.dominant_order, short(g.dominant_amplitude_um))).collect();
                    format!("Dominant order per {} km step: {} µm.", short(r.growth[1].distance_km), steps.join(" → "))
                } else {
                    String::new()
                };
                // What a depot plans with: the fastest-growing order from the dominant
                // ones searched, its rate and its distance to the alarm.
                let fastest = r
                    .order_growth
                    .iter()
                    .filter(|o| o.order >= self.form.wear.settings.dominant_min_order)
                    .max_by(|a, b| a.growth_db_per_10000km.total_cmp(&b.growth_db_per_10000km));
                let plan = match fastest {
                    Some(o) if o.growth_db_per_10000km > 0.0 => format!(
                        "Fastest growth: order {} at {} dB per 10,000 km{}{}{}.",
                        o.order,
                        short(o.growth_db_per_10000km),
                        match (o.growth_db_per_10000km_damping_range, r.damping_range) {
                            (Some([lo, hi]), Some([zl, zh])) => format!(" ({} with {} structural damping, {} with {})", short(lo), super::prediction::percent(zl), short(hi), super::prediction::percent(zh)),
                            _ => String::new(),
                        },
                        match (o.growth_db_per_10000km_speed_spread, r.speed_spread_kmh) {
                            (Some(g), Some(s)) => format!("; {} averaged over ± {} km/h", short(g), text(s)),
                            _ => String::new(),
                        },
                        o.distance_to_alarm_km.map(|d| format!(", {} km from {} dB to the {} dB alarm", short(d), short(o.initial_level_db), short(r.alarm_level_db))).unwrap_or_default()
                    ),
                    Some(_) => "No order grows at this speed.".to_string(),
                    None => String::new(),
                };
                let within_model = r.growth.iter().all(|g| g.within_model);
                let losses = if run.contact_losses > 0 { format!("{} steps without contact", run.contact_losses) } else { String::new() };
                let notes: Vec<String> =
                    std::iter::once(growth).chain(std::iter::once(plan.clone())).chain(r.notes.iter().skip(1).cloned()).chain(std::iter::once(losses)).filter(|s| !s.is_empty()).collect();
                PolygonRow {
                    speed_kmh: r.speed_kmh,
                    rotation_frequency_hz: r.rotation_frequency_hz,
                    frequency_ratio: ratio,
                    constant_frequency_hz: p.map(|p| p.frequency_hz),
                    dominant_order: r.dominant_order,
                    dominant_amplitude_um: r.dominant_amplitude_um,
                    dominant_level_db: dom.map(|o| o.level_db),
                    mean_wear_um: r.wheels.first().map_or(0.0, |w| w.mean_wear_um),
                    fastest_order: fastest.map(|o| o.order),
                    fastest_growth_db_per_10000km: fastest.map(|o| o.growth_db_per_10000km),
                    fastest_growth_db_per_10000km_damping_range: fastest.and_then(|o| o.growth_db_per_10000km_damping_range),
                    fastest_growth_db_per_10000km_speed_spread: fastest.and_then(|o| o.growth_db_per_10000km_speed_spread),
                    distance_to_alarm_km: fastest.and_then(|o| o.distance_to_alarm_km),
                    within_model,
                    notes: notes.join(" "),
                    caption: format!(
                        "v = {} km/h · f1/f2 = {} · N = {} · {} µm · wear × {k_text}{}",
                        text(r.speed_kmh),
                        ratio.map_or("—".into(), |x| format!("{x:.2}")),
                        r.dominant_order,
                        short(r.dominant_amplitude_um),
                        if within_model { "" } else { " · outside the linear model" }
                    ),
                }
            })
            .collect();
        let mode = match first.mode {
            Evolution::Paper => "Paper mode".to_string(),
            Evolution::Feedback => format!(
                "Feedback mode ({})",
                if first.engine == Engine::Frequency { "frequency domain" } else { "time domain" }
            ),
        };
        let summary = format!(
            "{mode}: {}. Distance {} km, {} revolutions simulated per speed, time step {} s, {} modal coordinates. \
             Dominant order among orders {}–{}.",
            first.law,
            short(first.distance_km),
            first.revolutions_simulated,
            first.time_step_s,
            first.coordinates,
            self.form.wear.settings.dominant_min_order,
            first.orders.len()
        );
        Ok(PolygonsReport { reports: self.reports.clone(), runs: self.runs.clone(), rows, exaggeration, summary })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn form(mode: Evolution) -> BTreeMap<String, String> {
        fields(mode).into_iter().map(|f| (f.key.to_string(), f.default)).collect()
    }

    #[test]
    fn the_defaults_read_back_as_the_modes_defaults() {
        for mode in [Evolution::Paper, Evolution::Feedback] {
            let f = WearForm::read(&form(mode), 920.0).unwrap();
            let mut want = defaults(mode);
            want.simulation.diameter_mm = 920.0;
            assert_eq!(f.wear, want, "{mode:?}");
            assert_eq!(f.speeds_kmh, vec![240.0, 260.0, 262.0, 335.0]);
            assert_eq!(sweep_input(&form(mode), 920.0).unwrap().speeds_kmh.len(), 111);
        }
    }

    #[test]
    fn every_bad_field_is_named_by_its_form_key() {
        let mut f = form(Evolution::Feedback);
        f.insert("wear_eccentricity_mm".into(), "-3".into());
        f.insert("wear_revolutions".into(), "many".into());
        f.insert("wear_speeds_kmh".into(), "240, 700".into());
        f.insert("wear_traction".into(), "".into());
        f.insert("wear_step_km".into(), "0".into());
        f.insert("wear_mode".into(), "feedback".into());
        let e = WearForm::read(&f, 920.0).unwrap_err();
        let keys: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(keys, ["wear_speeds_kmh", "wear_eccentricity_mm", "wear_revolutions", "wear_step_km", "wear_traction"], "{e:?}");
        assert!(e.0[1].message.contains("eccentricity must be between 0 and 10 mm, got -3"), "{}", e.0[1].message);
        assert!(e.0[2].message.contains("whole number"), "{}", e.0[2].message);
        assert!(e.0[0].message.contains("speed must be between 1 and 600 km/h, got 700"), "{}", e.0[0].message);
        let too_many = BTreeMap::from([("wear_speeds_kmh".to_string(), "1,2,3,4,5,6,7,8,9".to_string())]);
        let e = WearForm::read(&too_many, 920.0).unwrap_err();
        assert!(e.0.iter().any(|x| x.field == "wear_speeds_kmh" && x.message.contains("1 to 8 speeds")), "{e:?}");
    }

    #[test]
    fn typed_decimal_commas_are_read() {
        let mut f = form(Evolution::Paper);
        f.insert("wear_speeds_kmh".into(), "262,5; 300".into());
        f.insert("wear_eccentricity_mm".into(), "0,2".into());
        f.insert("wear_band_mm".into(), "12,5".into());
        f.insert("wear_sweep_from_kmh".into(), "240,5".into());
        let w = WearForm::read(&f, 920.0).unwrap();
        assert_eq!(w.speeds_kmh, vec![262.5, 300.0]);
        assert!((w.wear.simulation.run.eccentricity_m - 2e-4).abs() < 1e-15);
        assert!((w.wear.settings.law.band_width_m - 0.0125).abs() < 1e-15);
        assert_eq!(sweep_speeds(&f).unwrap()[0], 240.5);
        // Commas separate when there is no ';': 262,5 is two speeds, and 5 km/h... is a speed.
        f.insert("wear_speeds_kmh".into(), "262,5".into());
        assert_eq!(WearForm::read(&f, 920.0).unwrap().speeds_kmh, vec![262.0, 5.0]);
        // A comma list that fails where a decimal comma may be meant says how to type one.
        f.insert("wear_speeds_kmh".into(), "300,0".into());
        let e = WearForm::read(&f, 920.0).unwrap_err();
        assert_eq!(e.0[0].field, "wear_speeds_kmh");
        assert!(e.0[0].message.ends_with("for a decimal comma, separate values with ';' (300,0;) or type 300.0"), "{}", e.0[0].message);
        f.insert("wear_speeds_kmh".into(), "240, 262,5, 335".into());
        let e = WearForm::read(&f, 920.0).unwrap_err();
        assert!(e.0[0].message.starts_with("'262,5' could be one value or two"), "{}", e.0[0].message);
        let hint = fields(Evolution::Paper).into_iter().find(|x| x.key == "wear_speeds_kmh").unwrap().hint;
        assert_eq!(hint, SPEEDS_HINT);
        assert!(hint.contains("';'"));
    }

    #[test]
    fn errors_from_the_core_and_the_sweep_name_the_form_keys() {
        let mut f = form(Evolution::Paper);
        f.insert("wear_sweep_to_kmh".into(), "200".into());
        let e = sweep_input(&f, 920.0).unwrap_err();
        assert_eq!(e.0[0].field, "wear_sweep_to_kmh", "{e:?}");
        // A bad sweep step and a bad prediction field are both reported.
        f.insert("wear_sweep_to_kmh".into(), "350".into());
        f.insert("wear_sweep_step_kmh".into(), "0".into());
        f.insert("wear_band_mm".into(), "0".into());
        let e = sweep_input(&f, 920.0).unwrap_err();
        let keys: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(keys, ["wear_sweep_step_kmh", "wear_band_mm"], "{e:?}");
        assert!(e.0[0].message.contains("speed step"), "{}", e.0[0].message);
        let mut f = form(Evolution::Feedback);
        f.insert("wear_engine".into(), "frequency".into());
        f.insert("wear_traction".into(), "0".into());
        let e = WearForm::read(&f, 920.0).unwrap_err();
        assert_eq!(e.0[0].field, "wear_traction", "{e:?}");
        assert_eq!(form_key("simulation.eccentricity_m"), Some("wear_eccentricity_mm"));
    }

    #[test]
    fn hertz_contact_sizes_the_patch_from_the_load() {
        let mut f = form(Evolution::Paper);
        f.insert("wear_contact".into(), "hertz".into());
        let w = WearForm::read(&f, 920.0).unwrap();
        let paper = WearForm::read(&form(Evolution::Paper), 920.0).unwrap();
        assert_eq!(w.contact, Contact::Hertz);
        assert_ne!(w.wear.simulation.run.creep, paper.wear.simulation.run.creep);
        assert_eq!(w.wear.simulation.run.creep, Contact::Hertz.creep_law(920.0, w.wear.simulation.run.wheel_load_n).unwrap());
    }

    #[test]
    fn the_limits_match_the_cores_caps() {
        assert_eq!(REVOLUTIONS.max as usize, wheel_polygon_core::wear::MAX_SIMULATED_REVOLUTIONS);
        assert_eq!(DISTANCE_KM.max, super::super::prediction::MAX_DISTANCE_KM);
    }

    #[test]
    fn the_job_runs_each_speed_as_a_prediction_and_a_run() {
        let model = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model();
        let mut f = form(Evolution::Paper);
        f.insert("wear_speeds_kmh".into(), "262, 300".into());
        f.insert("wear_revolutions".into(), "3".into());
        let read = WearForm::read(&f, 920.0).unwrap();
        let mut job = Polygons::new(&model, read.clone()).unwrap();
        let mut seen = Vec::new();
        assert!(job.step(&mut |x| { seen.push(x); true }).unwrap());
        assert!(!job.step(&mut |x| { seen.push(x); true }).unwrap());
        assert!(!job.step(&mut |_| true).unwrap(), "a finished job stays finished");
        assert!(seen.windows(2).all(|w| w[1] >= w[0]) && (seen[seen.len() - 1] - 1.0).abs() < 1e-12, "{seen:?}");
        let r = job.report().unwrap();
        assert_eq!(r.rows.len(), 2);
        // Each speed is the same prediction as the core's own at that speed.
        let mut w = read.wear.clone();
        w.simulation.speed_kmh = 300.0;
        let direct = super::super::prediction::predict(&model, &w).unwrap();
        assert_eq!(r.reports[1], direct);
        assert_eq!(r.rows[1].dominant_order, direct.dominant_order);
        // One exaggeration for both wheels: the larger deviation at 15 % of the radius.
        let peak = r.reports.iter().flat_map(|x| x.profile_um.iter()).fold(0.0f64, |a, v| a.max(v.abs()));
        assert!((r.exaggeration * peak - 0.15 * 460_000.0).abs() < 1e-6 * 0.15 * 460_000.0);
        assert!(r.rows[0].caption.starts_with("v = 262 km/h · f1/f2 = "), "{}", r.rows[0].caption);
        assert!(r.runs[0].csv.len() > 1000 && r.runs[1].csv.is_empty(), "histories for the first speed only");
        assert!(r.summary.starts_with("Paper mode: "), "{}", r.summary);
    }

    /// Issue 25: in feedback mode each speed's row gives the fastest order's growth with the
    /// structural damping's range too, as the report has it, and says so in its notes.
    #[test]
    fn feedback_rows_carry_the_damping_range_of_the_fastest_growth() {
        let model = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model();
        let mut f = form(Evolution::Feedback);
        f.insert("wear_speeds_kmh".into(), "263".into());
        f.insert("wear_engine".into(), "frequency".into());
        f.insert("wear_distance_km".into(), "5000".into());
        let read = WearForm::read(&f, 920.0).unwrap();
        let mut job = Polygons::new(&model, read).unwrap();
        while job.step(&mut |_| true).unwrap() {}
        let r = job.report().unwrap();
        let row = &r.rows[0];
        let order = row.fastest_order.unwrap();
        let og = &r.reports[0].order_growth[order as usize - 1];
        assert_eq!(row.fastest_growth_db_per_10000km_damping_range, og.growth_db_per_10000km_damping_range);
        let [lo, hi] = og.growth_db_per_10000km_damping_range.unwrap();
        assert!(row.notes.contains(&format!("({} with 0.1 % structural damping, {} with 2 %)", short(lo), short(hi))), "{}", row.notes);
        // And averaged over the form's speed spread (its default ± 2 km/h).
        assert_eq!(row.fastest_growth_db_per_10000km_speed_spread, og.growth_db_per_10000km_speed_spread);
        let g = og.growth_db_per_10000km_speed_spread.unwrap();
        assert!(row.notes.contains(&format!("; {} averaged over ± 2 km/h", short(g))), "{}", row.notes);
        // A spread the form cannot take is marked on its field.
        f.insert("wear_speed_spread_kmh".into(), "-1".into());
        assert_eq!(WearForm::read(&f, 920.0).unwrap_err().0[0].field, "wear_speed_spread_kmh");
    }

    #[test]
    fn short_numbers() {
        assert_eq!(short(262.0), "262");
        assert_eq!(short(0.0123), "0.0123");
        assert_eq!(short(12.3456), "12.3");
        assert_eq!(short(1.5e-5), "1.50e-5");
        assert_eq!(short(123456.0), "1.23e5");
    }
}
