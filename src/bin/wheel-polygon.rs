//! The `wheel-polygon` command-line tool: the same core as the web page, with
//! JSON on stdout. Bad input gives one line on stderr naming the option and its
//! allowed range, and exit status 2.

use std::collections::BTreeMap;
use std::io::Write;
use std::process::ExitCode;

use serde::Serialize;
use wheel_polygon::calculator;
use wheel_polygon::limits::{
    parse_frequencies, parse_range, InputError, InputErrors, Limit, DIAMETER_MM, FREQUENCY_HZ,
    ORDER, SPEED_KMH, TOLERANCE_HZ,
};

const USAGE: &str = "\
wheel-polygon: critical speeds and diameters of polygonal wheel wear (JSON on stdout)

USAGE:
  wheel-polygon order --diameter-mm D --speed-kmh V [--frequency-hz F]
  wheel-polygon critical-speeds --diameter-mm D [--frequency-hz F[,F…]] [--orders 15-30] [--tolerance-hz 5]
  wheel-polygon critical-diameters --speed-kmh V [--frequency-hz F[,F…]] [--diameter-range-mm 830-920] [--tolerance-hz 5]
  wheel-polygon estimate-frequency --records FILE.csv      (header diameter_mm,speed_kmh,order)

Defaults: --frequency-hz 580 (the paper's constant frequency), --tolerance-hz 5,
--orders 15-30, --diameter-range-mm 830-920 (the paper's wheel life).
Errors: one line on stderr, exit status 2.";

/// A complaint for the user, already worded, and the exit status 2.
struct Failure(String);

impl From<InputErrors> for Failure {
    fn from(e: InputErrors) -> Self {
        let parts: Vec<String> = e.0.iter().map(option_message).collect();
        Failure(parts.join("; "))
    }
}

impl From<InputError> for Failure {
    fn from(e: InputError) -> Self {
        Failure(option_message(&e))
    }
}

/// "--diameter-mm: wheel diameter must be …" from a field-named error.
fn option_message(e: &InputError) -> String {
    format!("--{}: {}", e.field.replace('_', "-"), e.message)
}

/// Options given as `--name value`, each allowed once.
struct Options {
    command: &'static str,
    values: BTreeMap<String, String>,
}

impl Options {
    fn parse(command: &'static str, allowed: &[&str], args: &[String]) -> Result<Self, Failure> {
        let mut values = BTreeMap::new();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let Some(name) = a.strip_prefix("--") else {
                return Err(Failure(format!(
                    "unexpected argument '{a}' for '{command}' (see wheel-polygon --help)"
                )));
            };
            let (name, inline) = match name.split_once('=') {
                Some((n, v)) => (n, Some(v.to_string())),
                None => (name, None),
            };
            if !allowed.contains(&name) {
                let list: Vec<String> = allowed.iter().map(|o| format!("--{o}")).collect();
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
        Ok(Self { command, values })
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

fn run(args: &[String]) -> Result<(), Failure> {
    let Some(cmd) = args.first() else {
        return Err(Failure("no command given (order, critical-speeds, critical-diameters, estimate-frequency; see --help)".into()));
    };
    let rest = &args[1..];
    match cmd.as_str() {
        "order" => cmd_order(rest),
        "critical-speeds" => cmd_critical_speeds(rest),
        "critical-diameters" => cmd_critical_diameters(rest),
        "estimate-frequency" => cmd_estimate(rest),
        "help" | "--help" | "-h" => {
            let _ = writeln!(std::io::stdout(), "{USAGE}");
            Ok(())
        }
        "--version" | "-V" => {
            let _ = writeln!(std::io::stdout(), "wheel-polygon {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        other => Err(Failure(format!(
            "unknown command '{other}' (order, critical-speeds, critical-diameters, estimate-frequency; see --help)"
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
