//! The wheel on the track: `transient` (one run at one speed), `wear` (the
//! polygon a run wears) and `wear-sweep` (the same over a speed range), mapped
//! onto [`wheel_polygon_app::transient`] and [`wheel_polygon_app::wear`].

use std::fmt::Display;

use clap::Args;
use wheel_polygon_app::transient::{
    eccentricity_m_from_mm, transient_report_with_progress, wheel_load_n_from_kn, Contact, SimulationInput, RUN_ECCENTRICITY_MM, RUN_RAIL_ROUGHNESS_DB,
};
use wheel_polygon_app::wear::{self as app_wear, WearInput};
use wheel_polygon_core::limits::{ALARM_DB, 
    DIAMETER_MM, DISTANCE_KM, DURATION_S, ECCENTRICITY_MM, REVOLUTIONS, ROUGHNESS_DB, SPEED_KMH, TIME_STEP_S, TRACTION_CREEPAGE, WHEEL_LOAD_KN,
};
use wheel_polygon_core::wear;

use crate::common::{emit, model, optional, required, to_json, whole, with_default, Failure};

// Declared here rather than in main.rs, which this change leaves alone.
#[path = "progress.rs"]
mod progress;
use progress::Progress;

const CONTACT_HELP: &str =
    "Contact patch: 'paper' (a 10 mm, b 5 mm, C11 5.10) or 'hertz' (from the wheel load) [default: paper]";

/// `--contact`, through the application layer's parser; paper when not given.
fn contact(text: Option<&str>) -> Result<Contact, Failure> {
    Ok(match text {
        Some(t) => Contact::parse("contact", t)?,
        None => Contact::Paper,
    })
}

#[derive(Args)]
pub struct Transient {
    /// The wheelset model file (JSON, SI units)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    #[arg(long, value_name = "KMH", allow_hyphen_values = true, help = format!("Train speed, km/h ({}) [required]", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Wheel diameter, mm ({})", DIAMETER_MM.help_range()), SimulationInput::default().diameter_mm))]
    diameter_mm: Option<String>,
    #[arg(long, value_name = "S", allow_hyphen_values = true,
          help = with_default(&format!("Simulated time, s ({})", DURATION_S.help_range()), SimulationInput::default().run.duration_s))]
    duration_s: Option<String>,
    #[arg(long, value_name = "S", allow_hyphen_values = true,
          help = with_default(&format!("Integration time step, s ({})", TIME_STEP_S.help_range()), format!("{:e}", SimulationInput::default().run.time_step_s)))]
    time_step_s: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Wheel eccentricity (unbalance), mm ({})", ECCENTRICITY_MM.help_range()), RUN_ECCENTRICITY_MM))]
    eccentricity_mm: Option<String>,
    #[arg(long, value_name = "DB", allow_hyphen_values = true,
          help = with_default("Rail roughness level per order, dB re 1 µm", RUN_RAIL_ROUGHNESS_DB))]
    rail_roughness_db: Option<String>,
    #[arg(long, value_name = "KN", allow_hyphen_values = true,
          help = with_default(&format!("Static wheel load, kN ({})", WHEEL_LOAD_KN.help_range()), SimulationInput::default().run.wheel_load_n * 1e-3))]
    wheel_load_kn: Option<String>,
    #[arg(long, value_name = "paper|hertz", allow_hyphen_values = true, help = CONTACT_HELP)]
    contact: Option<String>,
    /// Also write the time histories (displacements, contact and creep forces of each wheel) to this CSV file
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    csv: Option<String>,
    /// Roll on the flexible track of the paper's section 5 instead of the contact springs alone: a track file (JSON, `wheel-polygon default-track`; its pads need damping) or 'paper' (the paper's track with published pad damping)
    #[arg(long, value_name = "TRACK.json|paper")]
    track: Option<String>,
}

impl Transient {
    pub fn run(&self) -> Result<(), Failure> {
        let model = model("transient", self.model.as_deref())?;
        let d = SimulationInput::transient_run();
        let mut input = SimulationInput {
            speed_kmh: required("transient", "speed-kmh", &SPEED_KMH, self.speed_kmh.as_deref())?,
            diameter_mm: optional("diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref(), d.diameter_mm)?,
            ..d.clone()
        };
        let r = &mut input.run;
        r.duration_s = optional("duration-s", &DURATION_S, self.duration_s.as_deref(), d.run.duration_s)?;
        r.time_step_s = optional("time-step-s", &TIME_STEP_S, self.time_step_s.as_deref(), d.run.time_step_s)?;
        r.eccentricity_m = eccentricity_m_from_mm(optional("eccentricity-mm", &ECCENTRICITY_MM, self.eccentricity_mm.as_deref(), RUN_ECCENTRICITY_MM)?)?;
        r.rail_roughness_db = Some(optional("rail-roughness-db", &ROUGHNESS_DB, self.rail_roughness_db.as_deref(), d.run.rail_roughness_db.unwrap_or(RUN_RAIL_ROUGHNESS_DB))?);
        r.wheel_load_n = wheel_load_n_from_kn(optional("wheel-load-kn", &WHEEL_LOAD_KN, self.wheel_load_kn.as_deref(), d.run.wheel_load_n * 1e-3)?)?;
        input.run.creep = contact(self.contact.as_deref())?.creep_law(input.diameter_mm, input.run.wheel_load_n)?;
        let mut progress = Progress::new(format!("wheel–track run at {} km/h", input.speed_kmh));
        let report = match self.track.as_deref() {
            Some("paper") => wheel_polygon_app::transient::transient_report_on_track(&model, &input, &wheel_polygon_core::track::TrackModel::for_runs(), &mut |f| { progress.update(f); })?,
            Some(path) => {
                let track = crate::track::track(Some(path))?;
                wheel_polygon_app::transient::transient_report_on_track(&model, &input, &track, &mut |f| { progress.update(f); })?
            }
            None => transient_report_with_progress(&model, &input, &mut |f| {
                progress.update(f);
            })?,
        };
        drop(progress);
        if let Some(path) = self.csv.as_deref() {
            std::fs::write(path, report.csv.as_bytes()).map_err(|e| Failure(format!("--csv: cannot write '{path}': {e}")))?;
        }
        let mut out = to_json(&report)?;
        if let Some(obj) = out.as_object_mut() {
            obj.remove("csv");
            obj.remove("spectrum");
        }
        emit(&out)
    }
}

/// A default that depends on `--mode`: "X", or "X in paper mode, Y in feedback mode".
fn by_mode<T: Display + PartialEq>(value: impl Fn(&WearInput) -> T) -> String {
    let (p, f) = (value(&WearInput::paper()), value(&WearInput::feedback()));
    if p == f {
        p.to_string()
    } else {
        format!("{p} in paper mode, {f} in feedback mode")
    }
}

fn or_none(x: Option<f64>) -> String {
    x.map_or("none".to_string(), |v| v.to_string())
}

/// The options `wear` and `wear-sweep` share: everything of a wear prediction but its speed.
#[derive(Args)]
pub struct WearOptions {
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Wheel diameter, mm ({})", DIAMETER_MM.help_range()), by_mode(|w| w.simulation.diameter_mm)))]
    diameter_mm: Option<String>,
    /// How the polygon evolves: 'paper' (one run's wear, the paper's method) or 'feedback' (the worn profile fed back, step by step) [default: paper]
    #[arg(long, value_name = "paper|feedback", allow_hyphen_values = true)]
    mode: Option<String>,
    /// Growth computed in the 'time' domain (simulated revolutions) or the 'frequency' domain (feedback mode) [default: time]
    #[arg(long, value_name = "time|frequency", allow_hyphen_values = true)]
    engine: Option<String>,
    #[arg(long, value_name = "KM", allow_hyphen_values = true,
          help = with_default("Distance run, km; in paper mode instead of --revolutions", by_mode(|w| or_none(w.distance_km))))]
    distance_km: Option<String>,
    #[arg(long, value_name = "K", allow_hyphen_values = true,
          help = with_default("Wheel revolutions simulated (per step in feedback mode); in paper mode instead of --distance-km", by_mode(|w| w.settings.revolutions)))]
    revolutions: Option<String>,
    #[arg(long, value_name = "KM", allow_hyphen_values = true,
          help = with_default("Distance between profile updates in feedback mode, km", by_mode(|w| w.step_km)))]
    step_km: Option<String>,
    /// Wear law: 'consistent' (K_w F_x ξ / ρ b_w) or 'paper' (K_w F_x / ρ b_w, as printed) [default: consistent]
    #[arg(long, value_name = "consistent|paper", allow_hyphen_values = true)]
    wear_form: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Wheel eccentricity (unbalance), mm ({})", ECCENTRICITY_MM.help_range()), by_mode(|w| w.simulation.run.eccentricity_m * 1e3)))]
    eccentricity_mm: Option<String>,
    #[arg(long, value_name = "S", allow_hyphen_values = true,
          help = with_default(&format!("Integration time step, s ({}, and at least 10 steps per period of the highest mode kept and per lobe of --max-order; the default is made finer when a small wheel at a high speed needs it)", TIME_STEP_S.help_range()), by_mode(|w| format!("{:e}", w.simulation.run.time_step_s))))]
    time_step_s: Option<String>,
    #[arg(long, value_name = "DB", allow_hyphen_values = true,
          help = with_default(&format!("Initial wheel roughness per order, dB re 1 µm ({})", ROUGHNESS_DB.help_range()), by_mode(|w| or_none(w.settings.initial_roughness_db))))]
    initial_roughness_db: Option<String>,
    #[arg(long, value_name = "XI", allow_hyphen_values = true,
          help = with_default("Mean longitudinal traction creepage, dimensionless (within ±0.1)", by_mode(|w| format!("{:e}", w.simulation.run.traction_creepage))))]
    traction_creepage: Option<String>,
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          help = with_default(&format!("Highest polygon order reported (1 to {})", wheel_polygon_core::wear::MAX_ORDER), by_mode(|w| w.settings.max_order)))]
    max_order: Option<String>,
    #[arg(long, value_name = "DB", allow_hyphen_values = true,
          help = with_default("Rail roughness level per order, dB re 1 µm", by_mode(|w| or_none(w.simulation.run.rail_roughness_db))))]
    rail_roughness_db: Option<String>,
    #[arg(long, value_name = "DB", allow_hyphen_values = true,
          help = with_default(&format!("Feedback mode: the alarm level each order's growth is timed to (distance_to_alarm_km), dB re 1 µm ({}); the default is an example, set the operator's own", ALARM_DB.help_range()), by_mode(|w| w.alarm_level_db)))]
    alarm_db: Option<String>,
    #[arg(long, value_name = "KMH", allow_hyphen_values = true,
          help = with_default(&format!("Feedback mode: each growth rate is also averaged over the speed ± this spread, km/h ({}; 0: none); a stated assumption, set the line's own", wheel_polygon_app::wear::SPEED_SPREAD_KMH.help_range()), by_mode(|w| w.speed_spread_kmh)))]
    speed_spread_kmh: Option<String>,
    #[arg(long, value_name = "NAMES", allow_hyphen_values = true,
          help = "Feedback mode, frequency engine: only these modes' motion wears the wheel, names separated by commas as the report's driving_mode gives them (e.g. 'vertical bending 3,longitudinal bending 3') [default: every mode]")]
    modes_in_loop: Option<String>,
    #[arg(long, value_name = "paper|hertz", allow_hyphen_values = true, help = CONTACT_HELP)]
    contact: Option<String>,
}

impl WearOptions {
    /// A wear prediction's input (at the default speed): the mode's defaults, then the options.
    pub fn input(&self) -> Result<WearInput, Failure> {
        let mut w = match self.mode.as_deref().unwrap_or("paper") {
            "paper" => WearInput::paper(),
            "feedback" => WearInput::feedback(),
            other => return Err(Failure(format!("--mode must be 'paper' or 'feedback', got '{other}'"))),
        };
        w.settings.engine = match self.engine.as_deref() {
            None | Some("time") => wear::Engine::TimeDomain,
            Some("frequency") => wear::Engine::Frequency,
            Some(other) => return Err(Failure(format!("--engine must be 'time' or 'frequency', got '{other}'"))),
        };
        w.settings.law.form = match self.wear_form.as_deref() {
            None | Some("consistent") => wear::WearForm::Consistent,
            Some("paper") => wear::WearForm::PaperLiteral,
            Some(other) => {
                return Err(Failure(format!(
                    "--wear-form must be 'consistent' (K_w F_x ξ / ρ b_w) or 'paper' (K_w F_x / ρ b_w), got '{other}'"
                )))
            }
        };
        if self.distance_km.is_some() && self.revolutions.is_some() && w.settings.mode == wear::Evolution::Paper {
            return Err(Failure::new("give --distance-km or --revolutions, not both"));
        }
        w.simulation.diameter_mm = optional("diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref(), w.simulation.diameter_mm)?;
        if let Some(d) = self.distance_km.as_deref() {
            w.distance_km = Some(DISTANCE_KM.parse("distance-km", d)?);
        }
        if let Some(k) = self.revolutions.as_deref() {
            w.settings.revolutions = REVOLUTIONS.parse_integer("revolutions", k)? as usize;
            if w.settings.mode == wear::Evolution::Paper {
                w.distance_km = None;
            }
        }
        if let Some(s) = self.step_km.as_deref() {
            w.step_km = DISTANCE_KM.parse("step-km", s)?;
        }
        if let Some(e) = self.eccentricity_mm.as_deref() {
            w.simulation.run.eccentricity_m = eccentricity_m_from_mm(ECCENTRICITY_MM.parse("eccentricity-mm", e)?)?;
        }
        if let Some(dt) = self.time_step_s.as_deref() {
            w.simulation.run.time_step_s = TIME_STEP_S.parse("time-step-s", dt)?;
        }
        if let Some(l) = self.initial_roughness_db.as_deref() {
            w.settings.initial_roughness_db = Some(ROUGHNESS_DB.parse("initial-roughness-db", l)?);
        }
        if let Some(l) = self.rail_roughness_db.as_deref() {
            w.simulation.run.rail_roughness_db = Some(ROUGHNESS_DB.parse("rail-roughness-db", l)?);
        }
        if let Some(x) = self.traction_creepage.as_deref() {
            w.simulation.run.traction_creepage = TRACTION_CREEPAGE.parse("traction-creepage", x)?;
        }
        if let Some(m) = self.modes_in_loop.as_deref() {
            w.settings.modes_in_loop = m.split(',').map(|x| x.trim().to_string()).filter(|x| !x.is_empty()).collect();
            if w.settings.modes_in_loop.is_empty() {
                return Err(Failure::new("--modes-in-loop: give mode names separated by commas, like 'vertical bending 3,longitudinal bending 3'"));
            }
        }
        if let Some(s) = self.speed_spread_kmh.as_deref() {
            w.speed_spread_kmh = wheel_polygon_app::wear::SPEED_SPREAD_KMH.parse("speed-spread-kmh", s)?;
        }
        if let Some(l) = self.alarm_db.as_deref() {
            w.alarm_level_db = wheel_polygon_core::limits::ALARM_DB.parse("alarm-db", l)?;
        }
        if let Some(n) = whole("max-order", self.max_order.as_deref())? {
            w.settings.max_order = n.min(u32::MAX as usize) as u32;
        }
        w.simulation.run.creep =
            contact(self.contact.as_deref())?.creep_law(w.simulation.diameter_mm, w.simulation.run.wheel_load_n)?;
        Ok(w)
    }
}

#[derive(Args)]
pub struct Wear {
    /// The wheelset model file (JSON, SI units)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    #[arg(long, value_name = "KMH", allow_hyphen_values = true, help = format!("Train speed, km/h ({}) [required]", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[command(flatten)]
    options: WearOptions,
}

impl Wear {
    pub fn run(&self) -> Result<(), Failure> {
        let model = model("wear", self.model.as_deref())?;
        let mut w = self.options.input()?;
        w.simulation.speed_kmh = required("wear", "speed-kmh", &SPEED_KMH, self.speed_kmh.as_deref())?;
        if self.options.time_step_s.is_none() {
            w.refine_time_step(&[w.simulation.speed_kmh]);
        }
        let mut progress = Progress::new(format!("wear at {} km/h", w.simulation.speed_kmh));
        let report = app_wear::predict_with_progress(&model, &w, &mut |f| progress.update(f))?;
        drop(progress);
        emit(&report)
    }
}

#[derive(Args)]
pub struct WearSweep {
    /// The wheelset model file (JSON, SI units)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true,
          help = format!("Train speeds, km/h: COUNT (1 to {}) evenly spaced from START up to STOP, e.g. 240:350:111 [required]", app_wear::MAX_SWEEP_SPEEDS))]
    speeds_kmh: Option<String>,
    #[command(flatten)]
    options: WearOptions,
}

impl WearSweep {
    pub fn run(&self) -> Result<(), Failure> {
        let model = model("wear-sweep", self.model.as_deref())?;
        let wear = self.options.input()?;
        let text = self.speeds_kmh.as_deref().ok_or_else(|| {
            Failure::new("--speeds-kmh is missing: 'wear-sweep' needs START:STOP:COUNT in km/h, for example 240:350:111")
        })?;
        let speeds_kmh = app_wear::parse_speed_range(text)?;
        let mut wear = wear;
        if self.options.time_step_s.is_none() {
            wear.refine_time_step(&speeds_kmh);
        }
        let mut sweep = app_wear::Sweep::new(&model, &app_wear::SweepInput { speeds_kmh, wear })?;
        let mut progress = Progress::new(format!("wear sweep of {} speeds", sweep.len()));
        while sweep.step()? {
            progress.update(sweep.done() as f64 / sweep.len() as f64);
        }
        drop(progress);
        emit(sweep.report())
    }
}
