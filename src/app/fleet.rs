//! The fleet table: many wheels (`wheel_id,diameter_mm,speed_kmh`, optional
//! `measured_order`, `measured_level_db`), each with its current polygon order,
//! its detuning from the nearest whole order, the next critical diameter it will
//! wear into at its speed, and a risk score to rank them (docs/measured.md, "Fleet table").

use serde::{Deserialize, Serialize};

use crate::critical::{analyse_order, critical_diameter_m};
use crate::error::{Error, Errors};
use crate::limits::{clip, Limit, DIAMETER_MM, FREQUENCY_HZ, ORDER, SPEED_KMH};
use crate::app::table;
use crate::units::{kmh_to_m_s, m_to_mm, mm_to_m};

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
    /// 0 … 100, see `risk`.
    pub risk: f64,
    pub measured_order: Option<u32>,
    pub measured_level_db: Option<f64>,
}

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

/// One wheel's row at constant frequency `frequency_hz`.
pub fn evaluate(w: &WheelInput, frequency_hz: f64) -> WheelRow {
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
    let mut seen: std::collections::HashMap<String, u64> = std::collections::HashMap::new();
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
    /// In the fleet's order ([`rank`]).
    pub wheels: Vec<WheelRow>,
}

/// Every wheel at one constant frequency, in the fleet's order ([`rank`]).
pub fn fleet(wheels: &[WheelInput], frequency_hz: f64) -> Result<FleetReport, Errors> {
    FREQUENCY_HZ.check("frequency_hz", frequency_hz)?;
    let mut rows: Vec<WheelRow> = wheels.iter().map(|w| evaluate(w, frequency_hz)).collect();
    rows.sort_by(rank);
    Ok(FleetReport { frequency_hz, wheels: rows })
}

/// A sorted, filtered slice of the fleet for display.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FleetView {
    pub frequency_hz: f64,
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
                _ => Some(risk_key(w.risk) as f64),
            }
        };
        let directed = |o: std::cmp::Ordering| if descending { o.reverse() } else { o };
        // The rows are in the fleet's order already: a stable sort keeps it for ties.
        if key == "wheel_id" {
            rows.sort_by(|a, b| directed(a.wheel_id.cmp(&b.wheel_id)));
        } else {
            rows.sort_by(|a, b| match (num(a), num(b)) {
                (Some(x), Some(y)) => directed(x.total_cmp(&y)),
                (Some(_), None) => std::cmp::Ordering::Less,
                (None, Some(_)) => std::cmp::Ordering::Greater,
                (None, None) => std::cmp::Ordering::Equal,
            });
        }
        FleetView {
            frequency_hz: self.frequency_hz,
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
        let head = format!("# fleet at f1 = {} Hz; risk 0-100 (docs/measured.md)\n", self.frequency_hz);
        let mut w = csv_core::WriterBuilder::new().comment(Some(b'#')).build();
        let mut out = head.into_bytes();
        let o = |x: Option<f64>| x.map(|v| format!("{v:.2}")).unwrap_or_default();
        let n = |x: Option<u32>| x.map(|v| v.to_string()).unwrap_or_default();
        let mut rows: Vec<[String; 12]> = vec![[
            "wheel_id", "diameter_mm", "speed_kmh", "order", "nearest_order", "detuning_orders", "next_critical_diameter_mm",
            "next_critical_order", "margin_mm", "risk", "measured_order", "measured_level_db",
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
        let f = FleetReport { frequency_hz: 580.0, wheels: rows };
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
