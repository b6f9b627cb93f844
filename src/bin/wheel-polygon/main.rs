//! The `wheel-polygon` command-line tool: the same core as the web page, with
//! JSON on stdout. Bad input gives one line on stderr naming the option and its
//! allowed range, and exit status 2.

use std::collections::BTreeMap;
use std::io::Write;
use std::process::ExitCode;

use serde::Serialize;
use wheel_polygon::app::calculator;
use wheel_polygon::app::fleet;
use wheel_polygon::app::measured as profile;
use wheel_polygon::wear;
use wheel_polygon::app::wear as app_wear;
use wheel_polygon::app::wheelset::{self as modes_report, MAX_MODES, SPEED_RPM};
use wheel_polygon::rotor::wheelset::WheelsetParameters;
use wheel_polygon::rotor::RotorModel;
use wheel_polygon::error::{Error, Errors};
use wheel_polygon::limits::{parse_frequencies, parse_range, Limit, DIAMETER_MM, FREQUENCY_HZ, ORDER, SPEED_KMH, TOLERANCE_HZ};

const USAGE: &str = "\
wheel-polygon: critical speeds and diameters of polygonal wheel wear (JSON on stdout)

USAGE:
  wheel-polygon order --diameter-mm D --speed-kmh V [--frequency-hz F]
  wheel-polygon critical-speeds --diameter-mm D [--frequency-hz F[,F…]] [--orders 15-30] [--tolerance-hz 5]
  wheel-polygon critical-diameters --speed-kmh V [--frequency-hz F[,F…]] [--diameter-range-mm 830-920] [--tolerance-hz 5]
  wheel-polygon estimate-frequency --records FILE.csv      (header diameter_mm,speed_kmh,order)
  wheel-polygon default-model                               (the paper's wheelset as a model file)
  wheel-polygon modes MODEL.json [--speed-rpm R | --speed-kmh V --diameter-mm D] [--count 10] [--shapes]
  wheel-polygon campbell MODEL.json --speeds-rpm START:STOP:COUNT [--count 10]
  wheel-polygon campbell MODEL.json --speeds-kmh START:STOP:COUNT --diameter-mm D [--count 10]
  wheel-polygon spectrum PROFILE.csv [--max-order 60] [--diameter-mm D] [--alarms '15-25: 20; 1-5: 30']
                          (columns angle_deg or arc_mm, then deviation_um and any further tracks in µm)
  wheel-polygon fleet FLEET.csv --frequency-hz F     (columns wheel_id,diameter_mm,speed_kmh
                          [,measured_order,measured_level_db])
  wheel-polygon transient MODEL.json --speed-kmh V [--diameter-mm 920] [--duration-s 0.5] [--time-step-s 2e-5]
                          [--eccentricity-mm 0.1] [--rail-roughness-db 0] [--wheel-load-kn 70] [--contact paper|hertz] [--csv FILE]
  wheel-polygon wear MODEL.json --speed-kmh V [--diameter-mm 920] [--mode paper|feedback]
                          [--distance-km L | --revolutions K] [--step-km 5000] [--engine time|frequency]
                          [--wear-form consistent|paper] [--eccentricity-mm 0.1] [--initial-roughness-db 0]
                          [--traction-creepage 1.444e-4] [--time-step-s 2e-5] [--max-order 60] [--contact paper|hertz]
  wheel-polygon wear-sweep MODEL.json --speeds-kmh START:STOP:COUNT [the options of wear]
  wheel-polygon calibrate MODEL.json --parameter /disks/0/mass_kg[,/disks/1/mass_kg] --range LOW:HIGH
                          --mode 'vertical bending 3' --target-hz 577       (prints the tuned model)

Defaults: --frequency-hz 580 (the paper's constant frequency), --tolerance-hz 5,
--orders 15-30, --diameter-range-mm 830-920 (the paper's wheel life).
Errors: one line on stderr, exit status 2.";

/// A complaint for the user, already worded, and the exit status 2.
struct Failure(String);

impl From<Errors> for Failure {
    fn from(e: Errors) -> Self {
        let parts: Vec<String> = e.0.iter().map(option_message).collect();
        Failure(parts.join("; "))
    }
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure(option_message(&e))
    }
}

/// "--diameter-mm: wheel diameter must be …" from a field-named error.
/// A failure that is not one input's (a solver, a cancelled run) names no option.
fn option_message(e: &Error) -> String {
    if e.field.is_empty() {
        e.message.clone()
    } else {
        format!("--{}: {}", e.field.replace('_', "-"), e.message)
    }
}

/// Options given as `--name value`, each allowed once; flags (no value) and at
/// most one positional argument (a file) where the command takes them.
struct Options {
    command: &'static str,
    values: BTreeMap<String, String>,
    positional: Option<String>,
}

impl Options {
    fn parse(command: &'static str, allowed: &[&str], args: &[String]) -> Result<Self, Failure> {
        Self::parse_with(command, allowed, &[], false, args)
    }

    fn parse_with(
        command: &'static str,
        allowed: &[&str],
        flags: &[&str],
        takes_file: bool,
        args: &[String],
    ) -> Result<Self, Failure> {
        let mut values = BTreeMap::new();
        let mut positional = None;
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if let Some(flag) = a.strip_prefix("--").filter(|f| flags.contains(f)) {
                values.insert(flag.to_string(), "true".to_string());
                continue;
            }
            let Some(name) = a.strip_prefix("--") else {
                if takes_file && positional.is_none() {
                    positional = Some(a.clone());
                    continue;
                }
                return Err(Failure(format!(
                    "unexpected argument '{a}' for '{command}' (see wheel-polygon --help)"
                )));
            };
            let (name, inline) = match name.split_once('=') {
                Some((n, v)) => (n, Some(v.to_string())),
                None => (name, None),
            };
            if !allowed.contains(&name) {
                let list: Vec<String> = allowed.iter().chain(flags).map(|o| format!("--{o}")).collect();
                return Err(Failure(format!(
                    "unknown option --{name} for '{command}' (options: {})",
                    list.join(", ")
                )));
            }
            let value = match inline {
                Some(v) => v,
                None => it
                    .next()
                    .cloned()
                    .ok_or_else(|| Failure(format!("--{name}: a value is missing")))?,
            };
            if values.insert(name.to_string(), value).is_some() {
                return Err(Failure(format!("--{name} is given twice")));
            }
        }
        Ok(Self { command, values, positional })
    }

    /// The model file named on the command line, read and checked.
    fn model(&self) -> Result<RotorModel, Failure> {
        let path = self.positional.as_deref().ok_or_else(|| {
            Failure(format!("'{}' needs a model file (wheel-polygon default-model > wheelset.json makes one)", self.command))
        })?;
        let bytes = std::fs::read(path).map_err(|e| Failure(format!("cannot read model file '{path}': {e}")))?;
        let text = String::from_utf8(bytes).map_err(|_| Failure(format!("model file '{path}' is not UTF-8 text")))?;
        RotorModel::from_json(&text).map_err(|e| {
            let parts: Vec<String> = e.0.iter().map(|x| x.message.clone()).collect();
            Failure(format!("{path}: {}", parts.join("; ")))
        })
    }

    fn count(&self) -> Result<usize, Failure> {
        match self.text("count") {
            Some(t) => t.trim().parse::<usize>().map_err(|_| {
                Failure(format!("--count: number of modes must be a whole number between 1 and {MAX_MODES}, got '{t}'"))
            }),
            None => Ok(10),
        }
    }

    fn text(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(String::as_str)
    }

    fn required(&self, name: &str, limit: &Limit) -> Result<f64, Failure> {
        match self.text(name) {
            Some(t) => Ok(limit.parse(name, t)?),
            None => Err(Failure(format!(
                "--{name} is missing: '{}' needs the {} ({})",
                self.command,
                limit.what,
                limit.range_text()
            ))),
        }
    }

    fn optional(&self, name: &str, limit: &Limit, default: f64) -> Result<f64, Failure> {
        match self.text(name) {
            Some(t) => Ok(limit.parse(name, t)?),
            None => Ok(default),
        }
    }

    fn frequencies(&self) -> Result<Vec<f64>, Failure> {
        match self.text("frequency-hz") {
            Some(t) => Ok(parse_frequencies("frequency-hz", t)?),
            None => Ok(vec![580.0]),
        }
    }
}

fn emit<T: Serialize>(value: &T) -> Result<(), Failure> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| Failure(format!("cannot write JSON: {e}")))?;
    let mut out = std::io::stdout().lock();
    // A closed pipe (`| head`) is not an error worth a message.
    let _ = writeln!(out, "{text}");
    Ok(())
}

fn cmd_order(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse("order", &["diameter-mm", "speed-kmh", "frequency-hz"], args)?;
    let d = o.required("diameter-mm", &DIAMETER_MM)?;
    let v = o.required("speed-kmh", &SPEED_KMH)?;
    let f = o.optional("frequency-hz", &FREQUENCY_HZ, 580.0)?;
    emit(&calculator::order(d, v, f)?)
}

fn cmd_critical_speeds(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse(
        "critical-speeds",
        &["diameter-mm", "frequency-hz", "orders", "tolerance-hz"],
        args,
    )?;
    let d = o.required("diameter-mm", &DIAMETER_MM)?;
    let freqs = o.frequencies()?;
    let tol = o.optional("tolerance-hz", &TOLERANCE_HZ, 5.0)?;
    let orders = match o.text("orders") {
        Some(t) => {
            let (a, b) = parse_range(&ORDER, "orders", "order range", t)?;
            if a.fract() != 0.0 || b.fract() != 0.0 {
                return Err(Failure(format!(
                    "--orders: order range must be whole numbers like 15-30, got {t}"
                )));
            }
            (a as u32, b as u32)
        }
        None => (15, 30),
    };
    #[derive(Serialize)]
    struct Out {
        diameter_mm: f64,
        tolerance_hz: f64,
        critical_speeds: Vec<calculator::CriticalSpeedRow>,
    }
    let rows = calculator::critical_speeds(d, &freqs, tol, orders)?;
    emit(&Out {
        diameter_mm: d,
        tolerance_hz: tol,
        critical_speeds: rows,
    })
}

fn cmd_critical_diameters(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse(
        "critical-diameters",
        &[
            "speed-kmh",
            "frequency-hz",
            "diameter-range-mm",
            "tolerance-hz",
        ],
        args,
    )?;
    let v = o.required("speed-kmh", &SPEED_KMH)?;
    let freqs = o.frequencies()?;
    let tol = o.optional("tolerance-hz", &TOLERANCE_HZ, 5.0)?;
    let range = match o.text("diameter-range-mm") {
        Some(t) => parse_range(&DIAMETER_MM, "diameter-range-mm", "diameter range", t)?,
        None => (830.0, 920.0),
    };
    #[derive(Serialize)]
    struct Out {
        speed_kmh: f64,
        tolerance_hz: f64,
        diameter_range_mm: [f64; 2],
        critical_diameters: Vec<calculator::CriticalDiameterRow>,
    }
    let rows = calculator::critical_diameters(v, &freqs, tol, range)?;
    emit(&Out {
        speed_kmh: v,
        tolerance_hz: tol,
        diameter_range_mm: [range.0, range.1],
        critical_diameters: rows,
    })
}

fn cmd_estimate(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse("estimate-frequency", &["records"], args)?;
    let path = o.text("records").ok_or_else(|| {
        Failure(
            "--records is missing: give a CSV file with the header diameter_mm,speed_kmh,order"
                .into(),
        )
    })?;
    let bytes = std::fs::read(path)
        .map_err(|e| Failure(format!("--records: cannot read '{path}': {e}")))?;
    let text = String::from_utf8(bytes)
        .map_err(|_| Failure(format!("--records: '{path}' is not UTF-8 text")))?;
    let report = calculator::estimate_csv(&text)
        .map_err(|e| Failure(format!("--records: {path}: {}", e)))?;
    emit(&report)
}

fn cmd_default_model(args: &[String]) -> Result<(), Failure> {
    Options::parse("default-model", &[], args)?;
    let _ = writeln!(std::io::stdout().lock(), "{}", WheelsetParameters::default().model().to_json());
    Ok(())
}

/// Spin speed from --speed-rpm, or --speed-kmh with --diameter-mm; standstill if neither.
fn spin(o: &Options) -> Result<f64, Failure> {
    match (o.text("speed-rpm"), o.text("speed-kmh")) {
        (Some(_), Some(_)) => Err(Failure("give --speed-rpm or --speed-kmh with --diameter-mm, not both".into())),
        (Some(t), None) => Ok(SPEED_RPM.parse("speed-rpm", t)? * std::f64::consts::PI / 30.0),
        (None, Some(t)) => {
            let v = SPEED_KMH.parse("speed-kmh", t)?;
            let d = o.required("diameter-mm", &DIAMETER_MM)?;
            Ok(modes_report::spin_from_train(v, d)?)
        }
        (None, None) => Ok(0.0),
    }
}

fn cmd_modes(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse_with("modes", &["speed-rpm", "speed-kmh", "diameter-mm", "count"], &["shapes"], true, args)?;
    let model = o.model()?;
    let w = spin(&o)?;
    emit(&modes_report::modes(&model, w, o.count()?, o.text("shapes").is_some(), true)?)
}

fn cmd_campbell(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse_with("campbell", &["speeds-rpm", "speeds-kmh", "diameter-mm", "count"], &[], true, args)?;
    let model = o.model()?;
    let max = wheel_polygon::rotor::modal::MAX_CAMPBELL_SPEEDS;
    let speeds_rpm = match (o.text("speeds-rpm"), o.text("speeds-kmh")) {
        (Some(t), None) => modes_report::parse_sweep("speeds-rpm", t, &SPEED_RPM, max)?,
        (None, Some(t)) => {
            let d = o.required("diameter-mm", &DIAMETER_MM)?;
            let kmh = modes_report::parse_sweep("speeds-kmh", t, &SPEED_KMH, max)?;
            kmh.iter()
                .map(|&v| Ok(modes_report::spin_from_train(v, d)? * 30.0 / std::f64::consts::PI))
                .collect::<Result<Vec<f64>, Errors>>()?
        }
        _ => return Err(Failure("give --speeds-rpm START:STOP:COUNT, or --speeds-kmh START:STOP:COUNT with --diameter-mm".into())),
    };
    emit(&modes_report::campbell(&model, &speeds_rpm, o.count()?)?)
}

fn cmd_calibrate(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse_with("calibrate", &["parameter", "range", "mode", "target-hz"], &[], true, args)?;
    let model = o.model()?;
    let pointers: Vec<String> = o
        .text("parameter")
        .ok_or_else(|| Failure("--parameter is missing: name the value to tune as a JSON pointer, e.g. /disks/0/mass_kg".into()))?
        .split(',')
        .map(|p| p.trim().to_string())
        .collect();
    let range = o.text("range").ok_or_else(|| Failure("--range is missing: give LOW:HIGH for the tuned value".into()))?;
    let (lo, hi) = range
        .split_once(':')
        .and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)))
        .ok_or_else(|| Failure(format!("--range must be LOW:HIGH, got '{range}'")))?;
    let label = o.text("mode").unwrap_or("vertical bending 3");
    let target = o.required("target-hz", &FREQUENCY_HZ)?;
    let cal = wheel_polygon::rotor::calibration::calibrate(&model, &pointers, label, target, lo, hi)?;
    emit(&cal)
}

/// Reads the file named as the command's positional argument.
fn read_text(o: &Options, what: &str) -> Result<(String, String), Failure> {
    let path = o.positional.clone().ok_or_else(|| Failure(format!("'{}' needs a {what} file", o.command)))?;
    let bytes = std::fs::read(&path).map_err(|e| Failure(format!("cannot read {what} file '{path}': {e}")))?;
    let text = String::from_utf8(bytes).map_err(|_| Failure(format!("{what} file '{path}' is not UTF-8 text")))?;
    Ok((path, text))
}

fn with_path(path: &str, e: Errors) -> Failure {
    let parts: Vec<String> = e.0.iter().map(|x| x.message.clone()).collect();
    Failure(format!("{path}: {}", parts.join("; ")))
}

fn cmd_spectrum(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse_with("spectrum", &["max-order", "diameter-mm", "alarms"], &[], true, args)?;
    let max_order = match o.text("max-order") {
        Some(t) => t.trim().parse::<u32>().map_err(|_| {
            Failure(format!("--max-order must be a whole number between 1 and {}, got '{t}'", profile::MAX_ORDER))
        })?,
        None => 60,
    };
    if !(1..=profile::MAX_ORDER).contains(&max_order) {
        return Err(Failure(format!("--max-order must be between 1 and {}, got {max_order}", profile::MAX_ORDER)));
    }
    let diameter = match o.text("diameter-mm") {
        Some(t) => Some(DIAMETER_MM.parse("diameter-mm", t)?),
        None => None,
    };
    let (path, text) = read_text(&o, "profile")?;
    let measured = profile::parse_csv(&text, diameter).map_err(|e| with_path(&path, e))?;
    let report = profile::spectrum(&measured, max_order, diameter)?;
    let mut out = serde_json::to_value(&report).map_err(|e| Failure(format!("cannot write JSON: {e}")))?;
    // The resampled profiles (720 points a track) stay out of the command line's answer.
    if let Some(tracks) = out.get_mut("tracks").and_then(|t| t.as_array_mut()) {
        for t in tracks {
            if let Some(obj) = t.as_object_mut() {
                obj.remove("profile_um");
            }
        }
    }
    if let Some(a) = o.text("alarms") {
        let alarms = profile::parse_alarms(a)?;
        out["alarms"] = serde_json::to_value(&alarms).unwrap_or_default();
        out["exceedances"] = serde_json::to_value(profile::exceedances(&report.orders, &alarms)).unwrap_or_default();
    }
    emit(&out)
}

fn cmd_fleet(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse_with("fleet", &["frequency-hz"], &[], true, args)?;
    let (path, text) = read_text(&o, "fleet")?;
    let f = o.optional("frequency-hz", &FREQUENCY_HZ, 580.0)?;
    let wheels = fleet::parse_csv(&text).map_err(|e| with_path(&path, e))?;
    emit(&fleet::fleet(&wheels, f)?)
}

fn cmd_transient(args: &[String]) -> Result<(), Failure> {
    let o = Options::parse_with(
        "transient",
        &["speed-kmh", "diameter-mm", "duration-s", "time-step-s", "eccentricity-mm", "rail-roughness-db", "wheel-load-kn", "contact", "csv"],
        &[],
        true,
        args,
    )?;
    let model = o.model()?;
    let num = |name: &str, default: f64| -> Result<f64, Failure> {
        match o.text(name) {
            Some(t) => t.trim().parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| Failure(format!("--{name} must be a number, got '{t}'"))),
            None => Ok(default),
        }
    };
    let d = wheel_polygon::wheel_rail::SimulationInput::default();
    let input = wheel_polygon::wheel_rail::SimulationInput {
        speed_kmh: o.required("speed-kmh", &SPEED_KMH)?,
        diameter_mm: o.optional("diameter-mm", &DIAMETER_MM, d.diameter_mm)?,
        duration_s: num("duration-s", d.duration_s)?,
        time_step_s: num("time-step-s", d.time_step_s)?,
        eccentricity_m: num("eccentricity-mm", 0.1)? * 1e-3,
        rail_roughness_db: Some(num("rail-roughness-db", 0.0)?),
        wheel_load_n: num("wheel-load-kn", d.wheel_load_n * 1e-3)? * 1e3,
        ..d
    };
    let mut input = input;
    input.creep = contact_law(&o, input.diameter_mm, input.wheel_load_n, input.creep)?;
    let report = wheel_polygon::app::transient::transient_report(&model, &input)?;
    if let Some(path) = o.text("csv") {
        std::fs::write(path, report.csv.as_bytes()).map_err(|e| Failure(format!("--csv: cannot write '{path}': {e}")))?;
    }
    let mut out = serde_json::to_value(&report).map_err(|e| Failure(format!("cannot write JSON: {e}")))?;
    if let Some(obj) = out.as_object_mut() {
        obj.remove("csv");
        obj.remove("spectrum");
    }
    emit(&out)
}

/// Options shared by `wear` and `wear-sweep`.
const WEAR_OPTIONS: [&str; 14] = [
    "contact",
    "diameter-mm",
    "mode",
    "engine",
    "distance-km",
    "revolutions",
    "step-km",
    "wear-form",
    "eccentricity-mm",
    "time-step-s",
    "initial-roughness-db",
    "traction-creepage",
    "max-order",
    "rail-roughness-db",
];

fn number(o: &Options, name: &str) -> Result<Option<f64>, Failure> {
    match o.text(name) {
        Some(t) => t
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .map(Some)
            .ok_or_else(|| Failure(format!("--{name} must be a number, got '{t}'"))),
        None => Ok(None),
    }
}

fn whole(o: &Options, name: &str) -> Result<Option<usize>, Failure> {
    match o.text(name) {
        Some(t) => t.trim().parse::<usize>().map(Some).map_err(|_| Failure(format!("--{name} must be a whole number, got '{t}'"))),
        None => Ok(None),
    }
}

/// `--contact paper` (the paper's a, b, C11) or `hertz` (Hertz at the wheel load, following the current load).
fn contact_law(o: &Options, diameter_mm: f64, load_n: f64, paper: wheel_polygon::wheel_rail::contact::CreepLaw) -> Result<wheel_polygon::wheel_rail::contact::CreepLaw, Failure> {
    match o.text("contact") {
        None | Some("paper") => Ok(paper),
        Some("hertz") => Ok(wheel_polygon::wheel_rail::contact::CreepLaw::hertz_default(diameter_mm * 0.5e-3, load_n)?),
        Some(other) => Err(Failure(format!("--contact must be 'paper' (a 10 mm, b 5 mm, C11 5.10) or 'hertz' (from the wheel load), got '{other}'"))),
    }
}

/// A wear prediction's input from the command line: the mode's defaults, then the options.
fn wear_input(o: &Options) -> Result<wear::WearInput, Failure> {
    let mut w = match o.text("mode").unwrap_or("paper") {
        "paper" => wear::WearInput::paper(),
        "feedback" => wear::WearInput::feedback(),
        other => return Err(Failure(format!("--mode must be 'paper' or 'feedback', got '{other}'"))),
    };
    w.engine = match o.text("engine") {
        None | Some("time") => wear::Engine::TimeDomain,
        Some("frequency") => wear::Engine::Frequency,
        Some(other) => return Err(Failure(format!("--engine must be 'time' or 'frequency', got '{other}'"))),
    };
    w.law.form = match o.text("wear-form") {
        None | Some("consistent") => wear::WearForm::Consistent,
        Some("paper") => wear::WearForm::PaperLiteral,
        Some(other) => return Err(Failure(format!("--wear-form must be 'consistent' (K_w F_x ξ / ρ b_w) or 'paper' (K_w F_x / ρ b_w), got '{other}'"))),
    };
    if o.text("distance-km").is_some() && o.text("revolutions").is_some() && w.mode == wear::Evolution::Paper {
        return Err(Failure("give --distance-km or --revolutions, not both".into()));
    }
    w.simulation.diameter_mm = o.optional("diameter-mm", &DIAMETER_MM, w.simulation.diameter_mm)?;
    if let Some(d) = number(o, "distance-km")? {
        w.distance_km = Some(d);
    }
    if let Some(k) = whole(o, "revolutions")? {
        w.revolutions = k;
        if w.mode == wear::Evolution::Paper {
            w.distance_km = None;
        }
    }
    if let Some(s) = number(o, "step-km")? {
        w.step_km = s;
    }
    if let Some(e) = number(o, "eccentricity-mm")? {
        w.simulation.eccentricity_m = e * 1e-3;
    }
    if let Some(dt) = number(o, "time-step-s")? {
        w.simulation.time_step_s = dt;
    }
    if let Some(l) = number(o, "initial-roughness-db")? {
        w.initial_roughness_db = Some(l);
    }
    if let Some(l) = number(o, "rail-roughness-db")? {
        w.simulation.rail_roughness_db = Some(l);
    }
    if let Some(x) = number(o, "traction-creepage")? {
        w.simulation.traction_creepage = x;
    }
    if let Some(n) = whole(o, "max-order")? {
        w.max_order = n.min(u32::MAX as usize) as u32;
    }
    w.simulation.creep = contact_law(o, w.simulation.diameter_mm, w.simulation.wheel_load_n, w.simulation.creep)?;
    Ok(w)
}

fn cmd_wear(args: &[String]) -> Result<(), Failure> {
    let mut allowed = vec!["speed-kmh"];
    allowed.extend(WEAR_OPTIONS);
    let o = Options::parse_with("wear", &allowed, &[], true, args)?;
    let model = o.model()?;
    let mut w = wear_input(&o)?;
    w.simulation.speed_kmh = o.required("speed-kmh", &SPEED_KMH)?;
    emit(&wear::predict(&model, &w)?)
}

fn cmd_wear_sweep(args: &[String]) -> Result<(), Failure> {
    let mut allowed = vec!["speeds-kmh"];
    allowed.extend(WEAR_OPTIONS);
    let o = Options::parse_with("wear-sweep", &allowed, &[], true, args)?;
    let model = o.model()?;
    let wear = wear_input(&o)?;
    let text = o.text("speeds-kmh").ok_or_else(|| Failure("--speeds-kmh is missing: 'wear-sweep' needs START:STOP:COUNT in km/h, for example 240:350:111".into()))?;
    let speeds_kmh = app_wear::parse_speed_range(text)?;
    emit(&app_wear::sweep(&model, &app_wear::SweepInput { speeds_kmh, wear })?)
}

fn run(args: &[String]) -> Result<(), Failure> {
    let Some(cmd) = args.first() else {
        return Err(Failure("no command given (order, critical-speeds, critical-diameters, estimate-frequency, default-model, modes, campbell, calibrate, spectrum, fleet, transient, wear, wear-sweep; see --help)".into()));
    };
    let rest = &args[1..];
    match cmd.as_str() {
        "order" => cmd_order(rest),
        "critical-speeds" => cmd_critical_speeds(rest),
        "critical-diameters" => cmd_critical_diameters(rest),
        "estimate-frequency" => cmd_estimate(rest),
        "default-model" => cmd_default_model(rest),
        "modes" => cmd_modes(rest),
        "campbell" => cmd_campbell(rest),
        "calibrate" => cmd_calibrate(rest),
        "spectrum" => cmd_spectrum(rest),
        "transient" => cmd_transient(rest),
        "wear" => cmd_wear(rest),
        "wear-sweep" => cmd_wear_sweep(rest),
        "fleet" => cmd_fleet(rest),
        "help" | "--help" | "-h" => {
            let _ = writeln!(std::io::stdout(), "{USAGE}");
            Ok(())
        }
        "--version" | "-V" => {
            let _ = writeln!(std::io::stdout(), "wheel-polygon {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        other => Err(Failure(format!(
            "unknown command '{other}' (order, critical-speeds, critical-diameters, estimate-frequency, default-model, modes, campbell, calibrate, spectrum, fleet, transient, wear, wear-sweep; see --help)"
        ))),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(msg)) => {
            // One line, whatever the message holds.
            let _ = writeln!(
                std::io::stderr(),
                "wheel-polygon: {}",
                msg.replace('\n', " ")
            );
            ExitCode::from(2)
        }
    }
}
