//! The fleet table: many wheels (`wheel_id,diameter_mm,speed_kmh`, optional
//! `measured_order`, `measured_level_db`), each with its current polygon order,
//! its detuning from the nearest whole order, the next critical diameter it will
//! wear into at its speed, and a risk score to rank them (docs/measured.md, "Fleet table").

use serde::{Deserialize, Serialize};

use crate::decisions::{status_at, status_of, Status};
use wheel_polygon_core::critical::{analyse_order, critical_diameter_m};
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{check_tolerance, clip, count_text, Limit, DIAMETER_MM, FREQUENCY_HZ, ORDER, SPEED_KMH};
use crate::table;
use wheel_polygon_core::units::{kmh_to_m_s, m_to_mm, mm_to_m};

/// Most wheels in one table.
pub const MAX_WHEELS: usize = 100_000;
/// Longest wheel ID kept, characters. A longer one is refused, never cut: two
/// wheels cut to one ID would be one wheel in the ranking and the export.
pub const MAX_WHEEL_ID_CHARS: usize = 100;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelInput {
    pub wheel_id: String,
    pub diameter_mm: f64,
    pub speed_kmh: f64,
    pub measured_order: Option<u32>,
    pub measured_level_db: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelRow {
    pub wheel_id: String,
    pub diameter_mm: f64,
    pub speed_kmh: f64,
    /// m = f1 / f2.
    pub order: f64,
    pub nearest_order: u32,
    /// m − N.
    pub detuning_orders: f64,
    /// The next D_N = N v / (π f1) below the current diameter, with N = ⌊m⌋.
    pub next_critical_diameter_mm: Option<f64>,
    pub next_critical_order: Option<u32>,
    /// Wear left before that diameter, mm.
    pub margin_mm: Option<f64>,
    /// Diameter wear until the wheel enters a band at its speed (the band's large end,
    /// f1 ± tolerance), 0 on a band (app::decisions, as `order`'s next band), mm.
    pub band_wear_mm: f64,
    /// 0 … 100, see `risk`.
    pub risk: f64,
    pub measured_order: Option<u32>,
    pub measured_level_db: Option<f64>,
    /// On, near or clear of a band at the wheel's own diameter and speed, against
    /// the fleet's f1 ± tolerance ([`crate::decisions::status_at`]).
    pub status: Status,
}

/// The tolerance a fleet is judged with when none is given, Hz: the calculator's
/// default ([`crate::calculator::CalculatorInput`]'s `tolerance_hz`).
pub const DEFAULT_TOLERANCE_HZ: f64 = 5.0;

/// Risk at and above which the page marks a wheel's row: a wheel within 0.1 order
/// of a critical line (docs/measured.md, "Fleet table").
pub const HIGH_RISK: f64 = 80.0;

/// Risk score, 0 … 100 (a product choice, docs/measured.md, "Fleet table"):
/// 100 × (1 − 2 |m − N|) says how close the wheel runs to a critical line (100
/// on it, 0 half-way between two); a measured polygon of the predicted order N
/// adds its level above 0 dB re 1 µm, two points per dB, up to 100.
pub fn risk(detuning_orders: f64, nearest_order: u32, measured_order: Option<u32>, measured_level_db: Option<f64>) -> f64 {
    let proximity = 100.0 * (1.0 - 2.0 * detuning_orders.abs()).clamp(0.0, 1.0);
    let evidence = match (measured_order, measured_level_db) {
        (Some(n), Some(l)) if n == nearest_order => 2.0 * l.max(0.0),
        _ => 0.0,
    };
    (proximity + evidence).min(100.0)
}

/// One wheel's row at constant frequency `frequency_hz`, its status against
/// f1 ± [`DEFAULT_TOLERANCE_HZ`].
pub fn evaluate(w: &WheelInput, frequency_hz: f64) -> WheelRow {
    evaluate_at(w, frequency_hz, DEFAULT_TOLERANCE_HZ)
}

/// One wheel's row at constant frequency `frequency_hz`, its status against
/// f1 ± `tolerance_hz`.
pub fn evaluate_at(w: &WheelInput, frequency_hz: f64, tolerance_hz: f64) -> WheelRow {
    let d = mm_to_m(w.diameter_mm);
    let v = kmh_to_m_s(w.speed_kmh);
    let a = analyse_order(d, v, frequency_hz);
    // As the wheel wears, m = π D f1 / v falls: the next whole order below m.
    let n_next = if a.order.fract() == 0.0 { a.order as u32 - 1 } else { a.order.floor() as u32 };
    let next = (n_next >= 1).then(|| critical_diameter_m(v, frequency_hz, n_next));
    WheelRow {
        wheel_id: w.wheel_id.clone(),
        diameter_mm: w.diameter_mm,
        speed_kmh: w.speed_kmh,
        order: a.order,
        nearest_order: a.nearest_order,
        detuning_orders: a.detuning_orders,
        next_critical_diameter_mm: next.map(m_to_mm),
        next_critical_order: next.map(|_| n_next),
        margin_mm: next.map(|dn| m_to_mm(d - dn)),
        risk: risk(a.detuning_orders, a.nearest_order, w.measured_order, w.measured_level_db),
        measured_order: w.measured_order,
        measured_level_db: w.measured_level_db,
        // decisions::status_at on the analysis already made.
        status: status_of(a.detuning_hz.abs(), tolerance_hz),
        band_wear_mm: crate::decisions::band_wear(w.diameter_mm, w.speed_kmh, frequency_hz, tolerance_hz).0,
    }
}

/// The header a fleet file is asked for in messages.
pub const HEADER: &str = "wheel_id,diameter_mm,speed_kmh (optional: measured_order,measured_level_db)";

/// The measured level a fleet file may give, dB re 1 µm.
const MEASURED_LEVEL_DB: Limit = Limit { what: "measured level", unit: "dB", min: -60.0, max: 100.0, min_inclusive: true };

/// Parses a fleet CSV file's bytes (or text), a spreadsheet's export too
/// ([`table`]): the columns by name in any order, the wheel ID kept whole (at most
/// [`MAX_WHEEL_ID_CHARS`] characters, quotes and commas in it as RFC 4180 writes
/// them), a wheel ID given twice an error naming both lines. A file that fails, or
/// holds no wheel, is an error under the field `fleet`: at most
/// [`table::MAX_LINE_ERRORS`] line errors, the count of the rest and the likely cause.
pub fn parse_csv(bytes: impl AsRef<[u8]>) -> Result<Vec<WheelInput>, Errors> {
    let field = "fleet";
    let (t, mut problems) = table::parse(field, "fleet", bytes)?;
    let cols = t.require(&["wheel_id", "diameter_mm", "speed_kmh"], HEADER)?;
    let (iid, idm, iv) = (cols[0], cols[1], cols[2]);
    let io = t.column("measured_order")?;
    let il = t.column("measured_level_db")?;
    if t.rows.len() > MAX_WHEELS {
        return Err(Error::limit(field, format!("at most {MAX_WHEELS} wheels at once, got {}", t.rows.len())).into());
    }
    let mut out = Vec::with_capacity(t.rows.len());
    let mut seen: std::collections::BTreeMap<String, u64> = std::collections::BTreeMap::new();
    for row in &t.rows {
        let id = row.cells[iid].trim();
        if id.is_empty() {
            problems.line(row.line, "wheel_id is empty");
            continue;
        }
        let chars = id.chars().count();
        if chars > MAX_WHEEL_ID_CHARS {
            problems.line(row.line, format!("wheel_id '{}' is {chars} characters long; the limit is {MAX_WHEEL_ID_CHARS}", clip(id)));
            continue;
        }
        if id.chars().any(char::is_control) {
            problems.line(row.line, format!("wheel_id '{}' holds a line break, a tab or another control character: one line of text per ID", clip(&id.escape_debug().to_string())));
            continue;
        }
        if let Some(first) = seen.get(id) {
            problems.line(row.line, format!("wheel_id '{}' is given twice (lines {first} and {}): each wheel once", clip(id), row.line));
            continue;
        }
        seen.insert(id.to_string(), row.line);
        let opt = |i: Option<usize>| i.filter(|&i| !row.cells[i].is_empty());
        let read = || -> Result<WheelInput, (usize, Error)> {
            Ok(WheelInput {
                wheel_id: id.to_string(),
                diameter_mm: DIAMETER_MM.parse(field, &row.cells[idm]).map_err(|e| (idm, e))?,
                speed_kmh: SPEED_KMH.parse(field, &row.cells[iv]).map_err(|e| (iv, e))?,
                measured_order: opt(io).map(|i| ORDER.parse_integer(field, &row.cells[i]).map_err(|e| (i, e))).transpose()?,
                measured_level_db: opt(il).map(|i| MEASURED_LEVEL_DB.parse(field, &row.cells[i]).map_err(|e| (i, e))).transpose()?,
            })
        };
        match read() {
            Ok(w) => out.push(w),
            Err((i, e)) => problems.cell(row.line, &t.columns[i], &row.cells[i], e.message),
        }
    }
    problems.finish(&t)?;
    if out.is_empty() {
        return Err(Error::new(field, format!("the fleet file has a header but no wheels: give one row per wheel under {HEADER}")).into());
    }
    Ok(out)
}

/// The order of the fleet everywhere (the report, the page's table, the CSV
/// export): highest risk first, ties by least wear left (margin_mm; a wheel with
/// no next critical diameter last), then by wheel id. Risk is compared to one
/// decimal, as the export prints it, so that no two rows the export shows at the
/// same risk are out of wear order.
pub fn rank(a: &WheelRow, b: &WheelRow) -> std::cmp::Ordering {
    risk_key(b.risk).cmp(&risk_key(a.risk)).then_with(|| by_margin(a, b)).then_with(|| a.wheel_id.cmp(&b.wheel_id))
}

fn risk_key(risk: f64) -> i64 {
    (risk * 10.0).round() as i64
}

/// Least wear left first, no next critical diameter last.
fn by_margin(a: &WheelRow, b: &WheelRow) -> std::cmp::Ordering {
    match (a.margin_mm, b.margin_mm) {
        (Some(x), Some(y)) => x.total_cmp(&y),
        (Some(_), None) => std::cmp::Ordering::Less,
        (None, Some(_)) => std::cmp::Ordering::Greater,
        (None, None) => std::cmp::Ordering::Equal,
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FleetReport {
    pub frequency_hz: f64,
    /// The half-width of the bands each wheel's `status` is judged against, Hz.
    pub tolerance_hz: f64,
    /// In the fleet's order ([`rank`]).
    pub wheels: Vec<WheelRow>,
}

/// Every wheel at one constant frequency, in the fleet's order ([`rank`]), each
/// status against f1 ± [`DEFAULT_TOLERANCE_HZ`].
pub fn fleet(wheels: &[WheelInput], frequency_hz: f64) -> Result<FleetReport, Errors> {
    fleet_at(wheels, frequency_hz, DEFAULT_TOLERANCE_HZ)
}

/// Every wheel at one constant frequency, in the fleet's order ([`rank`]), each
/// status against f1 ± `tolerance_hz`.
pub fn fleet_at(wheels: &[WheelInput], frequency_hz: f64, tolerance_hz: f64) -> Result<FleetReport, Errors> {
    check_band(frequency_hz, tolerance_hz)?;
    let mut rows: Vec<WheelRow> = wheels.iter().map(|w| evaluate_at(w, frequency_hz, tolerance_hz)).collect();
    wheel_polygon_core::sorting::sort_by(&mut rows, rank);
    Ok(FleetReport { frequency_hz, tolerance_hz, wheels: rows })
}

/// Checks f1 and its tolerance, both errors at once.
fn check_band(frequency_hz: f64, tolerance_hz: f64) -> Result<(), Errors> {
    let f1 = FREQUENCY_HZ.check("frequency_hz", frequency_hz);
    let checked: &[f64] = if f1.is_ok() { &[frequency_hz] } else { &[] };
    let errors: Vec<Error> = [f1.err(), check_tolerance("tolerance_hz", tolerance_hz, checked).err()].into_iter().flatten().collect();
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Errors(errors))
    }
}

/// A sorted, filtered slice of the fleet for display.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FleetView {
    pub frequency_hz: f64,
    pub tolerance_hz: f64,
    /// Rows at or above this risk are marked on the page ([`HIGH_RISK`]).
    pub high_risk: f64,
    pub total: usize,
    pub matched: usize,
    pub rows: Vec<WheelRow>,
}

impl FleetReport {
    /// Rows whose id contains `filter` (case-insensitive), sorted by `key` (a
    /// WheelRow field name; unknown keys sort by risk), at most `limit`. Rows equal
    /// in `key` keep the fleet's order ([`rank`]) in either direction, and a wheel
    /// without a next critical diameter sorts last by it, so `view("risk", true,
    /// …)` is the report's and the CSV export's order.
    pub fn view(&self, key: &str, descending: bool, filter: &str, limit: usize) -> FleetView {
        let f = filter.trim().to_lowercase();
        let mut rows: Vec<&WheelRow> =
            self.wheels.iter().filter(|w| f.is_empty() || w.wheel_id.to_lowercase().contains(&f)).collect();
        let num = |w: &WheelRow| -> Option<f64> {
            match key {
                "diameter_mm" => Some(w.diameter_mm),
                "speed_kmh" => Some(w.speed_kmh),
                "order" => Some(w.order),
                "detuning_orders" => Some(w.detuning_orders),
                "next_critical_diameter_mm" => w.next_critical_diameter_mm,
                "margin_mm" => w.margin_mm,
                "band_wear_mm" => Some(w.band_wear_mm),
                _ => Some(risk_key(w.risk) as f64),
            }
        };
        let directed = |o: std::cmp::Ordering| if descending { o.reverse() } else { o };
        // The rows are in the fleet's order already: a stable sort keeps it for ties.
        if key == "wheel_id" {
            wheel_polygon_core::sorting::sort_by(&mut rows, |a, b| directed(a.wheel_id.cmp(&b.wheel_id)));
        } else {
            wheel_polygon_core::sorting::sort_by(&mut rows, |a, b| match (num(a), num(b)) {
                (Some(x), Some(y)) => directed(x.total_cmp(&y)),
                (Some(_), None) => std::cmp::Ordering::Less,
                (None, Some(_)) => std::cmp::Ordering::Greater,
                (None, None) => std::cmp::Ordering::Equal,
            });
        }
        FleetView {
            frequency_hz: self.frequency_hz,
            tolerance_hz: self.tolerance_hz,
            high_risk: HIGH_RISK,
            total: self.wheels.len(),
            matched: rows.len(),
            rows: rows.into_iter().take(limit).cloned().collect(),
        }
    }

    /// All wheels as CSV, in the fleet's order ([`rank`]), written by `csv-core`,
    /// the `csv` crate's RFC 4180 writer (an ID with a comma, a quote or a '#' is quoted),
    /// so that [`parse_csv`] reads it back to the same wheels: the diameter, the
    /// speed and the measured level at full precision.
    pub fn to_csv(&self) -> String {
        let head = format!(
            "# fleet at f1 = {} Hz; risk 0-100; status on/near/clear of a band at f1 +/- {} Hz (docs/measured.md)\n",
            self.frequency_hz, self.tolerance_hz
        );
        let mut w = csv_core::WriterBuilder::new().comment(Some(b'#')).build();
        let mut out = head.into_bytes();
        let o = |x: Option<f64>| x.map(|v| format!("{v:.2}")).unwrap_or_default();
        let n = |x: Option<u32>| x.map(|v| v.to_string()).unwrap_or_default();
        let mut rows: Vec<[String; 14]> = vec![[
            "wheel_id", "diameter_mm", "speed_kmh", "order", "nearest_order", "detuning_orders", "next_critical_diameter_mm",
            "next_critical_order", "margin_mm", "risk", "measured_order", "measured_level_db", "status", "band_wear_mm",
        ]
        .map(String::from)];
        for x in &self.wheels {
            rows.push([
                x.wheel_id.clone(),
                x.diameter_mm.to_string(),
                x.speed_kmh.to_string(),
                format!("{:.3}", x.order),
                x.nearest_order.to_string(),
                format!("{:.3}", x.detuning_orders),
                o(x.next_critical_diameter_mm),
                n(x.next_critical_order),
                o(x.margin_mm),
                format!("{:.1}", x.risk),
                n(x.measured_order),
                x.measured_level_db.map(|v| v.to_string()).unwrap_or_default(),
                x.status.word().to_string(),
                format!("{:.2}", x.band_wear_mm),
            ]);
        }
        for r in &rows {
            for (i, cell) in r.iter().enumerate() {
                if i > 0 {
                    write_all(&mut out, |buf| w.delimiter(buf));
                }
                let mut input = cell.as_bytes();
                write_all(&mut out, |buf| {
                    let (res, nin, nout) = w.field(input, buf);
                    input = &input[nin..];
                    (res, nout)
                });
            }
            write_all(&mut out, |buf| w.terminator(buf));
        }
        write_all(&mut out, |buf| w.finish(buf));
        // UTF-8 in (the IDs and numbers), UTF-8 out: the writer only adds quotes and delimiters.
        String::from_utf8_lossy(&out).into_owned()
    }
}

/// Runs one `csv_core::Writer` step into `out` until it has written all it had.
fn write_all(out: &mut Vec<u8>, mut step: impl FnMut(&mut [u8]) -> (csv_core::WriteResult, usize)) {
    let mut buf = [0u8; 256];
    loop {
        let (res, n) = step(&mut buf);
        out.extend_from_slice(&buf[..n]);
        if res == csv_core::WriteResult::InputEmpty {
            return;
        }
    }
}

// ---- Speed advice: how many wheels run on a band at each candidate cruise speed ----

/// Most candidate speeds in one speed advice (0.25 km/h steps over 150 km/h).
pub const MAX_ADVICE_SPEEDS: usize = 601;
/// Most wheel × speed evaluations one speed advice may do: 20 million, 100,000
/// wheels ([`MAX_WHEELS`]) at 200 speeds; about 0.6 s natively (0.44 s measured
/// for 151 speeds; docs/measured.md, "Fleet speed advice").
pub const MAX_ADVICE_EVALUATIONS: usize = 20_000_000;
/// The field (and, on the command line, the option `--speeds-kmh`) of the speeds.
pub const SPEEDS_FIELD: &str = "speeds_kmh";

/// Candidate cruise speeds: `count` speeds evenly spaced from `from_kmh` to
/// `to_kmh` inclusive (with count 1, `from_kmh` alone).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedGrid {
    pub from_kmh: f64,
    pub to_kmh: f64,
    pub count: usize,
}

impl SpeedGrid {
    /// Reads "A:B:N" by the rule every START:STOP:COUNT follows
    /// ([`wheel_polygon_core::limits::parse_steps`]: a decimal comma in A or B is read, N from 1
    /// to [`MAX_ADVICE_SPEEDS`], B above A unless N is 1, then A alone), or one
    /// speed "A".
    pub fn parse(text: &str) -> Result<SpeedGrid, Errors> {
        let t = text.trim();
        if !t.contains(':') {
            let v = SPEED_KMH.parse(SPEEDS_FIELD, t).map_err(|e| {
                Error::new(SPEEDS_FIELD, format!("{}; give FROM:TO:COUNT like 200:350:31, or one speed", e.message))
            })?;
            return Ok(SpeedGrid { from_kmh: v, to_kmh: v, count: 1 });
        }
        let v = wheel_polygon_core::limits::parse_steps(SPEEDS_FIELD, t, &SPEED_KMH, (1, MAX_ADVICE_SPEEDS), "200:350:31", "speeds")?;
        Ok(SpeedGrid { from_kmh: v[0], to_kmh: v[v.len() - 1], count: v.len() })
    }

    /// Checks a grid given as numbers (the page's three fields): each speed within
    /// [`SPEED_KMH`], count 1 to [`MAX_ADVICE_SPEEDS`], `to_kmh` above `from_kmh`
    /// unless count is 1. Errors name the page form's keys ([`FORM_FROM`],
    /// [`FORM_TO`], [`FORM_COUNT`]).
    pub fn checked(from_kmh: f64, to_kmh: f64, count: f64) -> Result<SpeedGrid, Errors> {
        let mut errors = Vec::new();
        let (f_from, f_to, f_count) = (FORM_FROM, FORM_TO, FORM_COUNT);
        if let Err(e) = SPEED_KMH.check(f_from, from_kmh) {
            errors.push(e);
        }
        let whole = count.is_finite() && count.fract() == 0.0 && (1.0..=MAX_ADVICE_SPEEDS as f64).contains(&count);
        if !whole {
            errors.push(Error::new(
                f_count,
                format!("the number of speeds must be a whole number between 1 and {MAX_ADVICE_SPEEDS}, got {}", wheel_polygon_core::limits::number_text(count)),
            ));
        }
        if !(whole && count == 1.0) {
            if let Err(e) = SPEED_KMH.check(f_to, to_kmh) {
                errors.push(e);
            } else if errors.is_empty() && to_kmh <= from_kmh {
                errors.push(Error::new(
                    f_to,
                    format!(
                        "the speeds must rise from FROM to TO, got {} to {} km/h (for one speed, give 1 speed)",
                        wheel_polygon_core::limits::number_text(from_kmh),
                        wheel_polygon_core::limits::number_text(to_kmh)
                    ),
                ));
            }
        }
        if !errors.is_empty() {
            return Err(Errors(errors));
        }
        let count = count as usize;
        Ok(SpeedGrid { from_kmh, to_kmh: if count == 1 { from_kmh } else { to_kmh }, count })
    }

    /// The speeds, km/h, rising.
    pub fn speeds_kmh(&self) -> Vec<f64> {
        if self.count <= 1 {
            return vec![self.from_kmh];
        }
        // As every START:STOP:COUNT is spaced ([`wheel_polygon_core::limits::parse_steps`]).
        let (a, b, n) = (self.from_kmh, self.to_kmh, self.count);
        (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect()
    }
}

/// The page's speed-advice form: its keys (the inputs' ids and the `field` of their errors).
pub const FORM_FROM: &str = "advice_from_kmh";
pub const FORM_TO: &str = "advice_to_kmh";
pub const FORM_COUNT: &str = "advice_count";
/// The speeds the page's form starts with: 200 to 350 km/h in 5 km/h steps.
pub const DEFAULT_ADVICE_GRID: SpeedGrid = SpeedGrid { from_kmh: 200.0, to_kmh: 350.0, count: 31 };
/// The chart's height over its width (the page's chart box, [`crate::plot::chart_box`]).
pub const ADVICE_CHART_ASPECT: f64 = 0.45;

/// The number of speeds as a limit people type against.
const ADVICE_COUNT: Limit = Limit { what: "number of speeds", unit: "", min: 1.0, max: MAX_ADVICE_SPEEDS as f64, min_inclusive: true };

/// The speed-advice form's fields (label, unit, default, range).
pub fn advice_fields() -> Vec<crate::fields::Field> {
    use crate::fields::{text, Field};
    let g = DEFAULT_ADVICE_GRID;
    vec![
        Field::number(FORM_FROM, "From", &SPEED_KMH, text(g.from_kmh)),
        Field::number(FORM_TO, "to", &SPEED_KMH, text(g.to_kmh)),
        Field::number(FORM_COUNT, "Speeds", &ADVICE_COUNT, g.count.to_string()).integer().unit("speeds"),
    ]
}

/// Reads the speed-advice form's text by key (a missing key is its default; a
/// decimal comma is read), every bad field reported by its key.
pub fn read_advice_form(form: &std::collections::BTreeMap<String, String>) -> Result<SpeedGrid, Errors> {
    let g = DEFAULT_ADVICE_GRID;
    let mut errors = Vec::new();
    let mut num = |key: &str, limit: &Limit, default: f64| match form.get(key) {
        None => default,
        Some(t) => limit.parse(key, t).unwrap_or_else(|e| {
            errors.push(e);
            f64::NAN
        }),
    };
    let from = num(FORM_FROM, &SPEED_KMH, g.from_kmh);
    let to = num(FORM_TO, &SPEED_KMH, g.to_kmh);
    let count = match form.get(FORM_COUNT) {
        None => g.count as f64,
        Some(t) => ADVICE_COUNT.parse_integer(FORM_COUNT, t).map(f64::from).unwrap_or_else(|e| {
            errors.push(e);
            f64::NAN
        }),
    };
    if !errors.is_empty() {
        return Err(Errors(errors));
    }
    SpeedGrid::checked(from, to, count)
}

/// How many wheels, each at its own diameter, would run on, near or clear of a
/// band at one cruise speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedAdviceRow {
    pub speed_kmh: f64,
    pub wheels_on: usize,
    pub wheels_near: usize,
    pub wheels_clear: usize,
}

/// The speed advice of a fleet (docs/measured.md, "Fleet speed advice").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedAdvice {
    pub frequency_hz: f64,
    pub tolerance_hz: f64,
    /// The median of the wheels' own speeds (an even count: the mean of the middle two), km/h.
    pub median_speed_kmh: f64,
    pub wheels: usize,
    /// One row per candidate speed, rising.
    pub rows: Vec<SpeedAdviceRow>,
    /// The candidate with the fewest wheels on a band; ties to the speed nearest
    /// the median, then to the lower speed ([`best_row`]).
    pub best_speed_kmh: f64,
    /// The plain sentence: "Fewest wheels on a band at 276 km/h: 0 on, 3 near, 20 clear (fleet median 300 km/h)."
    pub text: String,
}

/// The median of `values` (not empty): the middle one, or the mean of the middle two.
pub fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    wheel_polygon_core::sorting::sort_by(&mut v, f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The index of the best row of `rows` (not empty, speeds rising): fewest wheels
/// on a band; among those, the speed nearest `median_kmh`; two equally near (to
/// 1e-9 km/h), the lower.
pub fn best_row(rows: &[SpeedAdviceRow], median_kmh: f64) -> usize {
    let mut best = 0;
    for (i, r) in rows.iter().enumerate().skip(1) {
        let b = &rows[best];
        let (dr, db) = ((r.speed_kmh - median_kmh).abs(), (b.speed_kmh - median_kmh).abs());
        let better = r.wheels_on < b.wheels_on
            || (r.wheels_on == b.wheels_on && (dr < db - 1e-9 || ((dr - db).abs() <= 1e-9 && r.speed_kmh < b.speed_kmh)));
        if better {
            best = i;
        }
    }
    best
}

/// For each candidate cruise speed of `speeds`, how many of `wheels` (each at its
/// own diameter) would run on, near or clear of a band of f1 ± `tolerance_hz`
/// ([`crate::decisions::status_at`]), and the best speed ([`best_row`]).
/// Refused above [`MAX_ADVICE_EVALUATIONS`] wheels × speeds.
pub fn speed_advice(wheels: &[WheelInput], frequency_hz: f64, tolerance_hz: f64, speeds: SpeedGrid) -> Result<SpeedAdvice, Errors> {
    check_band(frequency_hz, tolerance_hz)?;
    if wheels.is_empty() {
        return Err(Error::new("fleet", format!("the speed advice needs at least one wheel: give one row per wheel under {HEADER}")).into());
    }
    let grid = SpeedGrid::checked(speeds.from_kmh, speeds.to_kmh, speeds.count as f64)?;
    let work = wheels.len().saturating_mul(grid.count);
    if work > MAX_ADVICE_EVALUATIONS {
        return Err(Error::limit(
            SPEEDS_FIELD,
            format!(
                "{} wheels at {} speeds are {} evaluations, more than the {} one speed advice may take; give at most {} speeds for this fleet",
                count_text(wheels.len() as f64),
                grid.count,
                count_text(work as f64),
                count_text(MAX_ADVICE_EVALUATIONS as f64),
                (MAX_ADVICE_EVALUATIONS / wheels.len()).min(MAX_ADVICE_SPEEDS)
            ),
        )
        .into());
    }
    let rows: Vec<SpeedAdviceRow> = grid
        .speeds_kmh()
        .into_iter()
        .map(|v| {
            let mut row = SpeedAdviceRow { speed_kmh: v, wheels_on: 0, wheels_near: 0, wheels_clear: 0 };
            for w in wheels {
                match status_at(w.diameter_mm, v, frequency_hz, tolerance_hz) {
                    Status::On => row.wheels_on += 1,
                    Status::Near => row.wheels_near += 1,
                    Status::Clear => row.wheels_clear += 1,
                }
            }
            row
        })
        .collect();
    let speeds_now: Vec<f64> = wheels.iter().map(|w| w.speed_kmh).collect();
    let median_speed_kmh = median(&speeds_now);
    let b = rows[best_row(&rows, median_speed_kmh)];
    let one = |x: f64| crate::fields::text((x * 10.0).round() / 10.0);
    let text = format!(
        "Fewest wheels on a band at {} km/h: {} on, {} near, {} clear (fleet median {} km/h).",
        one(b.speed_kmh),
        b.wheels_on,
        b.wheels_near,
        b.wheels_clear,
        one(median_speed_kmh)
    );
    Ok(SpeedAdvice { frequency_hz, tolerance_hz, median_speed_kmh, wheels: wheels.len(), rows, best_speed_kmh: b.speed_kmh, text })
}

/// The speed advice's rows as CSV: a comment line with f1, the tolerance, the
/// median and the best speed, then `speed_kmh,wheels_on,wheels_near,wheels_clear`.
pub fn speed_advice_csv(a: &SpeedAdvice) -> String {
    let mut out = format!(
        "# speed advice at f1 = {} Hz +/- {} Hz for {} wheels; fleet median {} km/h; best {} km/h (docs/measured.md)\nspeed_kmh,wheels_on,wheels_near,wheels_clear\n",
        a.frequency_hz, a.tolerance_hz, a.wheels, a.median_speed_kmh, a.best_speed_kmh
    );
    for r in &a.rows {
        let v = crate::fields::text((r.speed_kmh * 1e6).round() / 1e6);
        out += &format!("{v},{},{},{}\n", r.wheels_on, r.wheels_near, r.wheels_clear);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wheel(id: &str, d: f64, v: f64) -> WheelInput {
        WheelInput { wheel_id: id.into(), diameter_mm: d, speed_kmh: v, measured_order: None, measured_level_db: None }
    }

    #[test]
    fn table_1_wheels() {
        // 915 mm at 300 km/h and 580 Hz: m = 20.007, on order 20's line; wearing, it
        // crosses that line's exact diameter D_20 = 914.68 mm next.
        let r = evaluate(&wheel("a", 915.0, 300.0), 580.0);
        assert_eq!(r.nearest_order, 20);
        assert!((r.next_critical_diameter_mm.unwrap() - 914.68).abs() < 0.01);
        assert!(r.risk > 98.0);
        // 895 mm: m = 19.57, next critical D_19 = 868.95 mm, 26.05 mm of wear away.
        let r = evaluate(&wheel("b", 895.0, 300.0), 580.0);
        assert_eq!(r.next_critical_order, Some(19));
        assert!((r.margin_mm.unwrap() - 26.05).abs() < 0.01);
        assert!(r.risk < 90.0);
    }

    #[test]
    fn ranking_and_errors() {
        let f = fleet(&[wheel("far", 895.0, 300.0), wheel("on", 915.0, 300.0)], 580.0).unwrap();
        assert_eq!(f.wheels[0].wheel_id, "on");
        let e = parse_csv("wheel_id,diameter_mm,speed_kmh\nA,915,300\nB,9200,300\n").unwrap_err();
        assert!(e.to_string().starts_with("line 3: wheel diameter must be between 300 and 1500 mm"), "{e}");
        assert!(parse_csv("wheel,diameter_mm,speed_kmh\nA,915,300\n").is_err());
        let ok = parse_csv("wheel_id,diameter_mm,speed_kmh,measured_order,measured_level_db\nA,915,300,20,12\nB,900,300,,\n").unwrap();
        assert_eq!(ok[0].measured_order, Some(20));
        assert_eq!(ok[1].measured_level_db, None);
        // Measured evidence of the predicted order raises the risk.
        assert!(evaluate(&ok[0], 580.0).risk >= evaluate(&wheel("A", 915.0, 300.0), 580.0).risk);
    }
}

#[cfg(test)]
mod view_tests {
    use super::*;

    /// 23 wheels at risk 100 (a measured polygon of the predicted order, 60 dB),
    /// their wear left all different but for two equal wheels, and two others.
    fn ties_at_100() -> FleetReport {
        let mut wheels: Vec<WheelInput> = (0..23)
            .map(|i| {
                let d = 830.0 + 3.7 * ((i * 7) % 23) as f64;
                let order = evaluate(&WheelInput { wheel_id: String::new(), diameter_mm: d, speed_kmh: 300.0, measured_order: None, measured_level_db: None }, 580.0).nearest_order;
                WheelInput { wheel_id: format!("T{i:02}"), diameter_mm: d, speed_kmh: 300.0, measured_order: Some(order), measured_level_db: Some(60.0) }
            })
            .collect();
        wheels.push(WheelInput { wheel_id: "S-b".into(), ..wheels[4].clone() });
        wheels.push(WheelInput { wheel_id: "S-a".into(), ..wheels[4].clone() });
        wheels.push(WheelInput { wheel_id: "low".into(), diameter_mm: 895.0, speed_kmh: 300.0, measured_order: None, measured_level_db: None });
        fleet(&wheels, 580.0).unwrap()
    }

    #[test]
    fn ties_at_risk_100_list_the_least_wear_left_first_in_the_view_and_the_csv() {
        let f = ties_at_100();
        let at_100 = f.wheels.iter().filter(|w| w.risk == 100.0).count();
        assert_eq!(at_100, 25);
        let v = f.view("risk", true, "", 1000);
        let view_ids: Vec<&str> = v.rows.iter().map(|w| w.wheel_id.as_str()).collect();
        let csv = f.to_csv();
        let csv_ids: Vec<&str> = csv.lines().skip(2).map(|l| l.split(',').next().unwrap()).collect();
        assert_eq!(view_ids, csv_ids, "the page's view and the export in one order");
        let margins: Vec<f64> = v.rows[..at_100].iter().map(|w| w.margin_mm.unwrap()).collect();
        assert!(margins.windows(2).all(|m| m[0] <= m[1]), "least wear left first: {margins:?}");
        assert!(margins[0] < margins[at_100 - 1]);
        // Equal wheels by id; the lower risk after every wheel at 100.
        let i = view_ids.iter().position(|&id| id == "S-a").unwrap();
        assert_eq!(view_ids[i + 1], "S-b");
        assert_eq!(*view_ids.last().unwrap(), "low");
        // Filtering and the limit keep the order.
        let t = f.view("risk", true, "t", 5);
        let first: Vec<&str> = view_ids.iter().copied().filter(|id| id.starts_with('T')).take(5).collect();
        assert_eq!(t.rows.iter().map(|w| w.wheel_id.as_str()).collect::<Vec<_>>(), first);
        // Ascending risk: the low wheel first, ties still least wear left first.
        let up = f.view("risk", false, "", 1000);
        assert_eq!(up.rows[0].wheel_id, "low");
        assert_eq!(up.rows[1].wheel_id, v.rows[0].wheel_id);
        // By wear left either way; by risk the rank compares one decimal.
        let by_margin = f.view("margin_mm", false, "", 1000);
        assert!(by_margin.rows.windows(2).all(|w| w[0].margin_mm <= w[1].margin_mm));
        assert_eq!(risk_key(99.96), risk_key(100.0));
    }

    #[test]
    fn a_wheel_without_a_next_critical_diameter_sorts_last_by_it() {
        let mut rows = ties_at_100().wheels;
        rows[0].margin_mm = None;
        rows[0].next_critical_diameter_mm = None;
        let id = rows[0].wheel_id.clone();
        let f = FleetReport { frequency_hz: 580.0, tolerance_hz: DEFAULT_TOLERANCE_HZ, wheels: rows };
        for desc in [false, true] {
            assert_eq!(f.view("margin_mm", desc, "", 1000).rows.last().unwrap().wheel_id, id);
            assert_eq!(f.view("next_critical_diameter_mm", desc, "", 1000).rows.last().unwrap().wheel_id, id);
        }
    }

    #[test]
    fn a_fleet_file_that_fails_or_is_empty_is_an_error() {
        let e = parse_csv("wheel_id,diameter_mm,speed_kmh\n# none yet\n").unwrap_err();
        assert_eq!(e.0[0].field, "fleet");
        assert!(e.0[0].message.contains("header but no wheels"), "{e}");
        let e = parse_csv("wheel_id,diameter_mm,speed_kmh\n,915,300\n").unwrap_err();
        assert_eq!(e.0[0].message, "line 2: wheel_id is empty");
        let e = parse_csv("Wheel;Diameter [mm];Speed [km/h]\nA;915;300\n").unwrap_err();
        assert!(e.0[0].message.starts_with("line 1: the header has no column 'wheel_id' (found: wheel;diameter [mm];speed [km/h])"), "{e}");
    }

    #[test]
    fn views_sort_filter_and_limit() {
        let wheels: Vec<WheelInput> = (0..50)
            .map(|i| WheelInput { wheel_id: format!("W{i:02}"), diameter_mm: 830.0 + i as f64, speed_kmh: 300.0, measured_order: None, measured_level_db: None })
            .collect();
        let f = fleet(&wheels, 580.0).unwrap();
        let v = f.view("diameter_mm", true, "", 5);
        assert_eq!((v.total, v.matched, v.rows.len()), (50, 50, 5));
        assert_eq!(v.rows[0].diameter_mm, 879.0);
        let v = f.view("wheel_id", false, "w1", 100);
        assert_eq!(v.matched, 10);
        assert_eq!(v.rows[0].wheel_id, "W10");
        let v = f.view("risk", true, "", 3);
        assert!(v.rows[0].risk >= v.rows[1].risk && v.rows[1].risk >= v.rows[2].risk);
    }
}

#[cfg(test)]
mod advice_tests {
    use super::*;
    use std::f64::consts::PI;

    /// A deterministic fleet: `n` wheels, diameters 830 … 920 mm and speeds 200 … 350
    /// km/h from a linear congruential generator (Knuth's MMIX constants).
    fn generated(n: usize) -> Vec<WheelInput> {
        let mut state: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = move || {
            state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|i| WheelInput {
                wheel_id: format!("G{i:04}"),
                diameter_mm: 830.0 + 90.0 * next(),
                speed_kmh: 200.0 + 150.0 * next(),
                measured_order: None,
                measured_level_db: None,
            })
            .collect()
    }

    /// The closed form, counted directly: f2 = v / (π D); on when some whole N ≥ 1
    /// has |f1 − N f2| ≤ tol, near when not on and the nearest N f2 is within 2 tol.
    fn direct(d_mm: f64, v_kmh: f64, f1: f64, tol: f64) -> Status {
        let f2 = (v_kmh / 3.6) / (PI * d_mm / 1000.0);
        let top = ((f1 + 2.0 * tol) / f2).ceil() as u32 + 1;
        let off = (1..=top).map(|n| (f1 - f64::from(n) * f2).abs()).fold(f64::INFINITY, f64::min);
        if off <= tol {
            Status::On
        } else if off <= 2.0 * tol {
            Status::Near
        } else {
            Status::Clear
        }
    }

    fn row(v: f64, on: usize) -> SpeedAdviceRow {
        SpeedAdviceRow { speed_kmh: v, wheels_on: on, wheels_near: 0, wheels_clear: 10 - on }
    }

    #[test]
    fn the_advice_of_a_generated_fleet_matches_a_direct_count() {
        let wheels = generated(500);
        for &(f1, tol) in &[(580.0, 5.0), (300.0, 2.0), (616.0, 12.0)] {
            let grid = SpeedGrid::parse("200:350:151").unwrap();
            let a = speed_advice(&wheels, f1, tol, grid).unwrap();
            eprintln!("# generated fleet of 500 wheels at {f1} ± {tol} Hz, 200:350:151: {}", a.text);
            assert_eq!(a.rows.len(), 151);
            for (i, r) in a.rows.iter().enumerate() {
                let v = 200.0 + i as f64;
                assert!((r.speed_kmh - v).abs() < 1e-9, "{}", r.speed_kmh);
                let (mut on, mut near, mut clear) = (0, 0, 0);
                for w in &wheels {
                    match direct(w.diameter_mm, v, f1, tol) {
                        Status::On => on += 1,
                        Status::Near => near += 1,
                        Status::Clear => clear += 1,
                    }
                }
                assert_eq!((r.wheels_on, r.wheels_near, r.wheels_clear), (on, near, clear), "{f1} ± {tol} Hz at {v} km/h");
            }
            // The best speed: no speed has fewer on; those with as few are no nearer the median.
            let m = median(&wheels.iter().map(|w| w.speed_kmh).collect::<Vec<_>>());
            assert!((a.median_speed_kmh - m).abs() < 1e-12);
            let fewest = a.rows.iter().map(|r| r.wheels_on).min().unwrap();
            let best = a.rows.iter().find(|r| r.speed_kmh == a.best_speed_kmh).unwrap();
            assert_eq!(best.wheels_on, fewest);
            let nearest = a.rows.iter().filter(|r| r.wheels_on == fewest).map(|r| (r.speed_kmh - m).abs()).fold(f64::INFINITY, f64::min);
            assert!(((best.speed_kmh - m).abs() - nearest).abs() < 1e-9);
            assert!(a.text.starts_with(&format!("Fewest wheels on a band at {} km/h: {fewest} on,", crate::fields::text((best.speed_kmh * 10.0).round() / 10.0))), "{}", a.text);
        }
    }

    #[test]
    fn the_medians_of_odd_and_even_fleets() {
        assert_eq!(median(&[300.0, 200.0, 250.0]), 250.0);
        assert_eq!(median(&[300.0, 200.0, 250.0, 320.0]), 275.0);
        assert_eq!(median(&[42.0]), 42.0);
    }

    #[test]
    fn the_best_speed_takes_the_fewest_wheels_on_then_the_median_then_the_lower() {
        // Fewest on wins wherever it lies.
        let rows = [row(200.0, 3), row(250.0, 1), row(300.0, 2), row(350.0, 1)];
        assert_eq!(best_row(&rows, 310.0), 3, "1 on at 250 and 350: 350 is nearer the median 310");
        assert_eq!(best_row(&rows, 200.0), 1, "250 nearer 200 than 350");
        // Equally near the median: the lower speed.
        assert_eq!(best_row(&rows, 300.0), 1, "250 and 350 both 50 km/h from 300");
        let even = [row(250.0, 0), row(350.0, 0)];
        assert_eq!(best_row(&even, 300.0), 0);
        let reversed_tie = [row(290.0, 0), row(300.0, 5), row(310.0, 0)];
        assert_eq!(best_row(&reversed_tie, 300.0), 0);
        // End to end: two wheels at 290 and 310 (median 300) with a zero tolerance, so
        // no candidate has a wheel on a band; 250 and 350 are equally near: 250.
        let wheels = vec![
            WheelInput { wheel_id: "a".into(), diameter_mm: 880.3, speed_kmh: 290.0, measured_order: None, measured_level_db: None },
            WheelInput { wheel_id: "b".into(), diameter_mm: 861.7, speed_kmh: 310.0, measured_order: None, measured_level_db: None },
        ];
        let a = speed_advice(&wheels, 580.0, 0.0, SpeedGrid::parse("250:350:2").unwrap()).unwrap();
        assert!(a.rows.iter().all(|r| r.wheels_on == 0), "{:?}", a.rows);
        assert_eq!((a.median_speed_kmh, a.best_speed_kmh), (300.0, 250.0));
        let a = speed_advice(&wheels, 580.0, 0.0, SpeedGrid::parse("200:400:3").unwrap()).unwrap();
        assert_eq!(a.best_speed_kmh, 300.0);
        assert_eq!(a.text, "Fewest wheels on a band at 300 km/h: 0 on, 0 near, 2 clear (fleet median 300 km/h).");
    }

    #[test]
    fn speed_grids_parse_and_refuse() {
        assert_eq!(SpeedGrid::parse("200:350:31").unwrap(), SpeedGrid { from_kmh: 200.0, to_kmh: 350.0, count: 31 });
        assert_eq!(SpeedGrid::parse(" 262,5 : 300 : 2 ").unwrap(), SpeedGrid { from_kmh: 262.5, to_kmh: 300.0, count: 2 });
        assert_eq!(SpeedGrid::parse("300").unwrap(), SpeedGrid { from_kmh: 300.0, to_kmh: 300.0, count: 1 });
        assert_eq!(SpeedGrid::parse("300:300:1").unwrap().speeds_kmh(), vec![300.0]);
        assert_eq!(SpeedGrid::parse("200:350:601").unwrap().speeds_kmh()[600], 350.0);
        let g = SpeedGrid::parse("200:350:7").unwrap().speeds_kmh();
        assert_eq!(g, vec![200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0]);
        let msg = |t: &str| {
            let e = SpeedGrid::parse(t).unwrap_err();
            assert_eq!(e.0[0].field, SPEEDS_FIELD, "{t}");
            e.0[0].message.clone()
        };
        assert!(msg("350:200:3").contains("must rise"), "{}", msg("350:200:3"));
        assert!(msg("300:300:2").contains("must rise"));
        assert!(msg("200:350:0").contains("between 1 and 601"), "{}", msg("200:350:0"));
        assert!(msg("200:350:602").contains("between 1 and 601"));
        assert!(msg("200:350:2.5").contains("whole number from 1 to 601"), "{}", msg("200:350:2.5"));
        assert!(msg("0:350:3").contains("speed must be between 1 and 600 km/h, got 0"), "{}", msg("0:350:3"));
        assert!(msg("200:700:3").contains("between 1 and 600 km/h"));
        assert!(msg("200:350").contains("START:STOP:COUNT"), "{}", msg("200:350"));
        assert!(msg("fast").contains("FROM:TO:COUNT"), "{}", msg("fast"));
        assert!(msg("").contains("missing"), "{}", msg(""));
        // As numbers (the page): each problem under its own part.
        let e = SpeedGrid::checked(0.0, 700.0, 0.5).unwrap_err();
        let fields: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(fields, vec![FORM_FROM, FORM_COUNT, FORM_TO]);
        let e = SpeedGrid::checked(300.0, 250.0, 3.0).unwrap_err();
        assert_eq!(e.0[0].field, FORM_TO);
        assert!(e.0[0].message.contains("must rise"));
        assert_eq!(SpeedGrid::checked(300.0, f64::NAN, 1.0).unwrap(), SpeedGrid { from_kmh: 300.0, to_kmh: 300.0, count: 1 });
        assert!(SpeedGrid::checked(200.0, 350.0, f64::INFINITY).is_err());
        // The page's form: text by key, decimal commas, each error under its key.
        let form = |pairs: &[(&str, &str)]| pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect::<std::collections::BTreeMap<_, _>>();
        assert_eq!(read_advice_form(&form(&[])).unwrap(), DEFAULT_ADVICE_GRID);
        assert_eq!(read_advice_form(&form(&[(FORM_FROM, "262,5"), (FORM_TO, "300"), (FORM_COUNT, "4")])).unwrap(), SpeedGrid { from_kmh: 262.5, to_kmh: 300.0, count: 4 });
        let e = read_advice_form(&form(&[(FORM_FROM, "fast"), (FORM_TO, ""), (FORM_COUNT, "2,5")])).unwrap_err();
        assert_eq!(e.0.iter().map(|x| x.field.as_str()).collect::<Vec<_>>(), vec![FORM_FROM, FORM_TO, FORM_COUNT]);
        assert!(e.0[0].message.contains("between 1 and 600 km/h"), "{}", e.0[0].message);
        assert!(e.0[2].message.contains("between 1 and 601"), "{}", e.0[2].message);
        assert_eq!(advice_fields().iter().map(|f| f.key).collect::<Vec<_>>(), vec![FORM_FROM, FORM_TO, FORM_COUNT]);
    }

    #[test]
    fn the_advice_refuses_too_much_work_and_bad_bands() {
        let one = WheelInput { wheel_id: "a".into(), diameter_mm: 880.0, speed_kmh: 300.0, measured_order: None, measured_level_db: None };
        let many: Vec<WheelInput> = (0..MAX_WHEELS).map(|i| WheelInput { wheel_id: format!("W{i}"), ..one.clone() }).collect();
        let e = speed_advice(&many, 580.0, 5.0, SpeedGrid { from_kmh: 200.0, to_kmh: 350.0, count: 601 }).unwrap_err();
        assert_eq!(e.0[0].field, SPEEDS_FIELD);
        assert!(e.0[0].message.contains("100,000 wheels at 601 speeds are 60.100 million evaluations, more than the 20 million"), "{}", e.0[0].message);
        assert!(e.0[0].message.ends_with("give at most 200 speeds for this fleet"), "{}", e.0[0].message);
        assert!(speed_advice(&many[..100], 580.0, 5.0, SpeedGrid { from_kmh: 200.0, to_kmh: 350.0, count: 601 }).is_ok());
        let e = speed_advice(&[one.clone()], 0.0, -1.0, SpeedGrid { from_kmh: 200.0, to_kmh: 350.0, count: 3 }).unwrap_err();
        assert_eq!(e.0.iter().map(|x| x.field.as_str()).collect::<Vec<_>>(), vec!["frequency_hz", "tolerance_hz"]);
        assert_eq!(speed_advice(&[], 580.0, 5.0, SpeedGrid { from_kmh: 200.0, to_kmh: 350.0, count: 3 }).unwrap_err().0[0].field, "fleet");
        assert!(speed_advice(&[one], 580.0, 5.0, SpeedGrid { from_kmh: 350.0, to_kmh: 200.0, count: 3 }).is_err());
    }

    #[test]
    fn each_wheel_has_its_status_in_the_report_and_the_export() {
        let wheels = generated(200);
        let r = fleet_at(&wheels, 580.0, 5.0).unwrap();
        assert_eq!(r.tolerance_hz, 5.0);
        for w in &r.wheels {
            assert_eq!(w.status, direct(w.diameter_mm, w.speed_kmh, 580.0, 5.0), "{}", w.wheel_id);
        }
        let counts = |s: Status| r.wheels.iter().filter(|w| w.status == s).count();
        assert!(counts(Status::On) > 0 && counts(Status::Near) > 0 && counts(Status::Clear) > 0);
        // The default tolerance is the calculator's.
        assert_eq!(DEFAULT_TOLERANCE_HZ, crate::calculator::CalculatorInput::default().tolerance_hz);
        assert_eq!(fleet(&wheels, 580.0).unwrap(), r);
        let csv = r.to_csv();
        let mut lines = csv.lines().skip(1);
        assert!(lines.next().unwrap().ends_with(",measured_level_db,status,band_wear_mm"));
        for (line, w) in lines.zip(&r.wheels) {
            assert!(line.ends_with(&format!(",{},{:.2}", w.status.word(), w.band_wear_mm)), "{line}");
            // On a band no wear is left before it; off one, some.
            assert_eq!(w.band_wear_mm == 0.0, w.status == Status::On, "{line}");
        }
        assert_eq!(parse_csv(&csv).unwrap().len(), 200);
        // The speed advice's export: the header and one line per speed.
        let a = speed_advice(&wheels, 580.0, 5.0, SpeedGrid::parse("200:350:31").unwrap()).unwrap();
        let out = speed_advice_csv(&a);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines[1], "speed_kmh,wheels_on,wheels_near,wheels_clear");
        assert_eq!(lines.len(), 33);
        let r5 = a.rows[5];
        assert_eq!(lines[7], format!("225,{},{},{}", r5.wheels_on, r5.wheels_near, r5.wheels_clear));
    }
}
