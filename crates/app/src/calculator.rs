//! The critical-speed calculator as people use it: inputs in the units they type
//! (mm, km/h, Hz), validated all at once, and a report in the same units.
//!
//! The command-line tool and the web page both go through this module, so the
//! field names here (`diameter_mm`, `speed_kmh`, …) are the interface: they are
//! the JSON keys, the page's URL query keys and the CLI's output keys.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use wheel_polygon_core::critical::{self, OrderAnalysis};
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{check_frequencies, check_tolerance, count_text, number_text, parse_frequencies, Limit, DIAMETER_MM, FREQUENCY_HZ, MAX_CRITICAL_DIAMETER_ROWS, ORDER, SPEED_KMH, TOLERANCE_HZ, WEAR_RATE_MM_PER_100000KM};
use crate::decisions::{self, Action, WheelLife};
use crate::records::{self, RecordInput};
use wheel_polygon_core::units::{kmh_to_m_s, m_s_to_kmh, m_to_mm, mm_to_m};

pub use super::decisions::NEAR_FACTOR;

/// The paper's constant frequency f1 (the third vertical bending mode), Hz: the
/// default wherever a user gives none (calculator, command line, fleet table).
pub const DEFAULT_FREQUENCY_HZ: f64 = 580.0;

/// Everything the calculator page asks for. Defaults are the paper's wheelset
/// (D = 920 mm new, 830 mm limit, f1 = 580 Hz) at 300 km/h; see docs/defaults.md.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CalculatorInput {
    /// Current wheel rolling-circle diameter.
    pub diameter_mm: f64,
    /// Cruise speed.
    pub speed_kmh: f64,
    /// One or more constant frequencies f1.
    pub frequencies_hz: Vec<f64>,
    /// Diameter of a new wheel (start of life).
    pub diameter_new_mm: f64,
    /// Last diameter before the wheel is scrapped (end of life).
    pub diameter_limit_mm: f64,
    /// Speed range drawn on the danger map.
    pub speed_min_kmh: f64,
    pub speed_max_kmh: f64,
    /// Orders listed in the critical-speed table and drawn on the map. None (a blank
    /// field, the default) takes each f1's own orders: those whose band crosses the
    /// map (see [`window_orders`]); a given end replaces that end for every f1.
    pub order_min: Option<u32>,
    pub order_max: Option<u32>,
    /// Half-width of the band around each f1 that counts as critical.
    pub tolerance_hz: f64,
    /// Diameter wear per 100,000 km, mm: turns wear to the next band into distance.
    /// None (blank, the default): no distance is given.
    pub diameter_wear_mm_per_100000km: Option<f64>,
}

impl Default for CalculatorInput {
    fn default() -> Self {
        Self {
            diameter_mm: 920.0,
            speed_kmh: 300.0,
            frequencies_hz: vec![DEFAULT_FREQUENCY_HZ],
            diameter_new_mm: 920.0,
            diameter_limit_mm: 830.0,
            speed_min_kmh: 200.0,
            speed_max_kmh: 380.0,
            order_min: None,
            order_max: None,
            tolerance_hz: 5.0,
            diameter_wear_mm_per_100000km: None,
        }
    }
}

/// The most orders listed for one f1: the highest order accepted anywhere
/// ([`ORDER`]), so a table has at most this many rows per f1.
pub const MAX_ORDERS: u32 = ORDER.max as u32;

/// The orders whose band f1 ± tolerance crosses the window `diameter_mm` (low,
/// high) × `speed_kmh` (low, high), as (lowest, highest): on the danger map, the
/// bands that show. N runs from ⌈π D_low (f1 − tol) / v_high⌉ to
/// ⌊π D_high (f1 + tol) / v_low⌋, within 1 … [`MAX_ORDERS`]; None when no band
/// reaches the window. For the paper's window (830–920 mm, 200–380 km/h, ±5 Hz):
/// 15–30 at 580 Hz, 8–15 at 300 Hz.
pub fn window_orders(frequency_hz: f64, tolerance_hz: f64, diameter_mm: (f64, f64), speed_kmh: (f64, f64)) -> Option<(u32, u32)> {
    critical::orders_crossing(
        frequency_hz,
        tolerance_hz,
        (mm_to_m(diameter_mm.0), mm_to_m(diameter_mm.1)),
        (kmh_to_m_s(speed_kmh.0), kmh_to_m_s(speed_kmh.1)),
        MAX_ORDERS,
    )
}

/// The orders shown for one f1: the critical-speed table's rows and the map's bands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrderSpan {
    pub frequency_hz: f64,
    pub order_min: u32,
    pub order_max: u32,
}

/// Each f1's orders, in the order of `frequencies_hz`: `typed` (lowest, highest),
/// each end None to take it from `auto(f1)`. An f1 with no order (`auto` finds
/// none where an end is needed, or the range is empty) has no span.
fn order_spans(frequencies_hz: &[f64], typed: (Option<u32>, Option<u32>), auto: impl Fn(f64) -> Option<(u32, u32)>) -> Vec<OrderSpan> {
    frequencies_hz
        .iter()
        .filter_map(|&f| {
            let (lo, hi) = match typed {
                (Some(a), Some(b)) => (a, b),
                (a, b) => {
                    let w = auto(f);
                    (a.or(w.map(|w| w.0))?, b.or(w.map(|w| w.1))?)
                }
            };
            (lo <= hi).then_some(OrderSpan { frequency_hz: f, order_min: lo, order_max: hi })
        })
        .collect()
}

/// The keys of [`CalculatorInput`] as they appear in a form or URL query.
pub const FORM_KEYS: [&str; 11] = [
    "diameter_mm",
    "speed_kmh",
    "frequencies_hz",
    "diameter_new_mm",
    "diameter_limit_mm",
    "speed_min_kmh",
    "speed_max_kmh",
    "order_min",
    "order_max",
    "tolerance_hz",
    "diameter_wear_mm_per_100000km",
];

/// The calculator form's fields, in [`FORM_KEYS`]'s order, with the defaults.
pub fn fields() -> Vec<super::fields::Field> {
    use super::fields::Field;
    let d = CalculatorInput::default().to_form();
    let f = |key: &'static str, label: &'static str, limit: &Limit| Field::number(key, label, limit, d[key].clone());
    let lobes = Limit { unit: "lobes", ..ORDER };
    vec![
        f("diameter_mm", "Wheel diameter", &DIAMETER_MM),
        f("speed_kmh", "Cruise speed", &SPEED_KMH),
        Field { default: d["frequencies_hz"].replace(',', ", "), ..f("frequencies_hz", "f1, one or more", &FREQUENCY_HZ).hint("separated by commas; by ';' when a value has a decimal comma: 580,5; 300").list() },
        f("diameter_new_mm", "New", &DIAMETER_MM),
        f("diameter_limit_mm", "Limit", &DIAMETER_MM),
        f("speed_min_kmh", "Speed from", &SPEED_KMH),
        f("speed_max_kmh", "to", &SPEED_KMH),
        f("order_min", "Orders from", &lobes).integer().optional("blank: from each f1"),
        f("order_max", "to", &lobes).integer().optional("blank: from each f1"),
        f("tolerance_hz", "Tolerance ±", &TOLERANCE_HZ),
        f("diameter_wear_mm_per_100000km", "Diameter wear", &WEAR_RATE_MM_PER_100000KM).optional("blank: no distances"),
    ]
}

struct Collector(Vec<Error>);

impl Collector {
    fn take<T>(&mut self, r: Result<T, Error>, fallback: T) -> T {
        r.unwrap_or_else(|e| {
            self.0.push(e);
            fallback
        })
    }
    fn push(&mut self, field: &str, msg: String) {
        self.0.push(Error::new(field, msg));
    }
    fn finish<T>(self, v: T) -> Result<T, Errors> {
        if self.0.is_empty() {
            Ok(v)
        } else {
            Err(Errors(self.0))
        }
    }
}

impl CalculatorInput {
    /// Reads the page's form (or URL query): text for each key, missing keys take
    /// their defaults, other keys are ignored. Every bad field is reported.
    pub fn from_form(form: &BTreeMap<String, String>) -> Result<Self, Errors> {
        let d = Self::default();
        let mut c = Collector(Vec::new());
        let num = |c: &mut Collector, key: &str, lim: &Limit, dflt: f64| match form.get(key) {
            Some(t) => c.take(lim.parse(key, t), dflt),
            None => dflt,
        };
        // A blank order means "from each f1".
        let order = |c: &mut Collector, key: &str| match form.get(key).map(|t| t.trim()) {
            Some(t) if !t.is_empty() => c.take(ORDER.parse_integer(key, t).map(Some), None),
            _ => None,
        };
        let input = Self {
            diameter_mm: num(&mut c, "diameter_mm", &DIAMETER_MM, d.diameter_mm),
            speed_kmh: num(&mut c, "speed_kmh", &SPEED_KMH, d.speed_kmh),
            frequencies_hz: match form.get("frequencies_hz") {
                Some(t) => c.take(
                    parse_frequencies("frequencies_hz", t),
                    d.frequencies_hz.clone(),
                ),
                None => d.frequencies_hz.clone(),
            },
            diameter_new_mm: num(&mut c, "diameter_new_mm", &DIAMETER_MM, d.diameter_new_mm),
            diameter_limit_mm: num(
                &mut c,
                "diameter_limit_mm",
                &DIAMETER_MM,
                d.diameter_limit_mm,
            ),
            speed_min_kmh: num(&mut c, "speed_min_kmh", &SPEED_KMH, d.speed_min_kmh),
            speed_max_kmh: num(&mut c, "speed_max_kmh", &SPEED_KMH, d.speed_max_kmh),
            order_min: order(&mut c, "order_min"),
            order_max: order(&mut c, "order_max"),
            tolerance_hz: num(&mut c, "tolerance_hz", &TOLERANCE_HZ, d.tolerance_hz),
            diameter_wear_mm_per_100000km: match form.get("diameter_wear_mm_per_100000km").map(|t| t.trim()) {
                Some(t) if !t.is_empty() => c.take(WEAR_RATE_MM_PER_100000KM.parse("diameter_wear_mm_per_100000km", t).map(Some), None),
                _ => None,
            },
        };
        let input = c.finish(input)?;
        input.validate()?;
        Ok(input)
    }

    /// The form (URL query) that reproduces this input; a blank order is "".
    pub fn to_form(&self) -> BTreeMap<String, String> {
        let freqs: Vec<String> = self.frequencies_hz.iter().map(|f| f.to_string()).collect();
        let vals = [
            self.diameter_mm.to_string(),
            self.speed_kmh.to_string(),
            freqs.join(","),
            self.diameter_new_mm.to_string(),
            self.diameter_limit_mm.to_string(),
            self.speed_min_kmh.to_string(),
            self.speed_max_kmh.to_string(),
            self.order_min.map(|n| n.to_string()).unwrap_or_default(),
            self.order_max.map(|n| n.to_string()).unwrap_or_default(),
            self.tolerance_hz.to_string(),
            self.diameter_wear_mm_per_100000km.map(|r| r.to_string()).unwrap_or_default(),
        ];
        FORM_KEYS.iter().map(|k| k.to_string()).zip(vals).collect()
    }

    /// Checks every value and the relations between them.
    pub fn validate(&self) -> Result<(), Errors> {
        let mut c = Collector(Vec::new());
        c.take(
            DIAMETER_MM.check("diameter_mm", self.diameter_mm).map(drop),
            (),
        );
        c.take(SPEED_KMH.check("speed_kmh", self.speed_kmh).map(drop), ());
        let freqs = c.take(
            check_frequencies("frequencies_hz", &self.frequencies_hz),
            Vec::new(),
        );
        c.take(
            DIAMETER_MM
                .check("diameter_new_mm", self.diameter_new_mm)
                .map(drop),
            (),
        );
        c.take(
            DIAMETER_MM
                .check("diameter_limit_mm", self.diameter_limit_mm)
                .map(drop),
            (),
        );
        c.take(
            SPEED_KMH
                .check("speed_min_kmh", self.speed_min_kmh)
                .map(drop),
            (),
        );
        c.take(
            SPEED_KMH
                .check("speed_max_kmh", self.speed_max_kmh)
                .map(drop),
            (),
        );
        for (key, n) in [("order_min", self.order_min), ("order_max", self.order_max)] {
            if let Some(n) = n {
                c.take(ORDER.check(key, f64::from(n)).map(drop), ());
            }
        }
        c.take(check_tolerance("tolerance_hz", self.tolerance_hz, &freqs).map(drop), ());
        if let Some(r) = self.diameter_wear_mm_per_100000km {
            c.take(WEAR_RATE_MM_PER_100000KM.check("diameter_wear_mm_per_100000km", r).map(drop), ());
        }
        if c.0.is_empty() {
            if self.diameter_limit_mm >= self.diameter_new_mm {
                c.push(
                    "diameter_limit_mm",
                    format!(
                        "limit diameter must be smaller than the new-wheel diameter ({} mm), got {} mm",
                        number_text(self.diameter_new_mm), number_text(self.diameter_limit_mm)
                    ),
                );
            }
            if self.speed_min_kmh >= self.speed_max_kmh {
                c.push(
                    "speed_max_kmh",
                    format!(
                        "highest speed must be above the lowest speed ({} km/h), got {} km/h",
                        number_text(self.speed_min_kmh), number_text(self.speed_max_kmh)
                    ),
                );
            }
            if let (Some(lo), Some(hi)) = (self.order_min, self.order_max) {
                if lo > hi {
                    c.push(
                        "order_max",
                        format!("highest order must be at least the lowest order ({lo}), got {hi}"),
                    );
                }
            }
            if self.diameter_limit_mm < self.diameter_new_mm {
                if let Err(e) = check_diameter_rows("speed_kmh", self.speed_kmh, &freqs, (self.diameter_limit_mm, self.diameter_new_mm)) {
                    c.0.push(e);
                }
            }
        }
        c.finish(())
    }
}

impl CalculatorInput {
    /// The orders shown for each f1 (see the fields' doc): the typed ends, the rest
    /// from [`window_orders`] over the map's window.
    pub fn orders(&self) -> Vec<OrderSpan> {
        order_spans(&self.frequencies_hz, (self.order_min, self.order_max), |f| {
            window_orders(f, self.tolerance_hz, (self.diameter_limit_mm, self.diameter_new_mm), (self.speed_min_kmh, self.speed_max_kmh))
        })
    }
}

/// The order at one operating point: the CLI's `order` answer. The core's analysis as
/// it is, after the diameter and speed as they were typed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderReport {
    pub diameter_mm: f64,
    pub speed_kmh: f64,
    #[serde(flatten)]
    pub analysis: OrderAnalysis,
}

impl OrderReport {
    fn from_analysis(diameter_mm: f64, speed_kmh: f64, a: &OrderAnalysis) -> Self {
        Self { diameter_mm, speed_kmh, analysis: *a }
    }
}

/// Order analysis with the inputs checked.
pub fn order(
    diameter_mm: f64,
    speed_kmh: f64,
    frequency_hz: f64,
) -> Result<OrderReport, Errors> {
    let mut c = Collector(Vec::new());
    c.take(DIAMETER_MM.check("diameter_mm", diameter_mm).map(drop), ());
    c.take(SPEED_KMH.check("speed_kmh", speed_kmh).map(drop), ());
    c.take(
        FREQUENCY_HZ.check("frequency_hz", frequency_hz).map(drop),
        (),
    );
    c.finish(())?;
    let a = critical::analyse_order(mm_to_m(diameter_mm), kmh_to_m_s(speed_kmh), frequency_hz);
    Ok(OrderReport::from_analysis(diameter_mm, speed_kmh, &a))
}

/// What the CLI's `order` is asked: one operating point, each f1, and the wheel's life.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderInput {
    pub diameter_mm: f64,
    pub speed_kmh: f64,
    /// One or more constant frequencies f1.
    pub frequency_hz: Vec<f64>,
    pub tolerance_hz: f64,
    /// The wheel's new and limit diameters (its life).
    pub new_mm: f64,
    pub limit_mm: f64,
    pub diameter_wear_mm_per_100000km: Option<f64>,
}

impl Default for OrderInput {
    fn default() -> Self {
        let c = CalculatorInput::default();
        Self {
            diameter_mm: c.diameter_mm,
            speed_kmh: c.speed_kmh,
            frequency_hz: c.frequencies_hz,
            tolerance_hz: c.tolerance_hz,
            new_mm: c.diameter_new_mm,
            limit_mm: c.diameter_limit_mm,
            diameter_wear_mm_per_100000km: None,
        }
    }
}

/// The order at one operating point for one f1 and what to do about it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderLine {
    #[serde(flatten)]
    pub order: OrderReport,
    #[serde(flatten)]
    pub action: Action,
}

/// The CLI's `order` answer: the first f1's line at the top level (as `order`
/// always answered), every f1's line in `per_frequency`, and the life asked about.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderAnswer {
    #[serde(flatten)]
    pub first: OrderLine,
    pub new_mm: f64,
    pub limit_mm: f64,
    pub diameter_wear_mm_per_100000km: Option<f64>,
    pub per_frequency: Vec<OrderLine>,
}

/// The order, status, speeds to avoid, wear to the next band and life for each f1,
/// with every input checked (the field names are the CLI's options).
pub fn order_action(input: &OrderInput) -> Result<OrderAnswer, Errors> {
    let mut c = Collector(Vec::new());
    c.take(DIAMETER_MM.check("diameter_mm", input.diameter_mm).map(drop), ());
    c.take(SPEED_KMH.check("speed_kmh", input.speed_kmh).map(drop), ());
    let freqs = c.take(check_frequencies("frequency_hz", &input.frequency_hz), Vec::new());
    c.take(check_tolerance("tolerance_hz", input.tolerance_hz, &freqs).map(drop), ());
    c.take(DIAMETER_MM.check("new_mm", input.new_mm).map(drop), ());
    c.take(DIAMETER_MM.check("limit_mm", input.limit_mm).map(drop), ());
    if let Some(r) = input.diameter_wear_mm_per_100000km {
        c.take(WEAR_RATE_MM_PER_100000KM.check("diameter_wear_mm_per_100000km", r).map(drop), ());
    }
    if c.0.is_empty() {
        if input.limit_mm >= input.new_mm {
            c.push("limit_mm", format!("limit diameter must be smaller than the new-wheel diameter ({} mm), got {} mm", number_text(input.new_mm), number_text(input.limit_mm)));
        } else if let Err(e) = check_diameter_rows("speed_kmh", input.speed_kmh, &freqs, (input.limit_mm, input.new_mm.max(input.diameter_mm))) {
            c.0.push(e);
        }
    }
    c.finish(())?;
    let life = WheelLife { new_mm: input.new_mm, limit_mm: input.limit_mm, rate_mm_per_100000km: input.diameter_wear_mm_per_100000km };
    let lines: Vec<OrderLine> = freqs
        .iter()
        .map(|&f| {
            let a = critical::analyse_order(mm_to_m(input.diameter_mm), kmh_to_m_s(input.speed_kmh), f);
            OrderLine {
                order: OrderReport::from_analysis(input.diameter_mm, input.speed_kmh, &a),
                action: decisions::action(input.diameter_mm, input.speed_kmh, f, input.tolerance_hz, life),
            }
        })
        .collect();
    Ok(OrderAnswer {
        first: lines[0].clone(),
        new_mm: input.new_mm,
        limit_mm: input.limit_mm,
        diameter_wear_mm_per_100000km: input.diameter_wear_mm_per_100000km,
        per_frequency: lines,
    })
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticalSpeedRow {
    pub order: u32,
    pub frequency_hz: f64,
    pub speed_kmh: f64,
    /// [low, high] speeds at which N f2 lies within f1 ± tolerance.
    pub band_kmh: [f64; 2],
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticalDiameterRow {
    pub order: u32,
    pub frequency_hz: f64,
    pub diameter_mm: f64,
    /// [small, large] diameters at which N f2 lies within f1 ± tolerance.
    pub band_mm: [f64; 2],
}

fn speed_rows(diameter_mm: f64, spans: &[OrderSpan], tol: f64) -> Vec<CriticalSpeedRow> {
    let mut rows: Vec<CriticalSpeedRow> = spans
        .iter()
        .flat_map(|s| critical::critical_speeds(mm_to_m(diameter_mm), s.frequency_hz, tol, s.order_min..=s.order_max))
        .map(|c| CriticalSpeedRow {
            order: c.order,
            frequency_hz: c.frequency_hz,
            speed_kmh: m_s_to_kmh(c.speed_m_s),
            band_kmh: [m_s_to_kmh(c.band_m_s.0), m_s_to_kmh(c.band_m_s.1)],
        })
        .collect();
    wheel_polygon_core::sorting::sort_by(&mut rows, |a, b| {
        a.frequency_hz
            .total_cmp(&b.frequency_hz)
            .reverse()
            .then(a.order.cmp(&b.order))
    });
    rows
}

/// Refuses a critical-diameter table of more than [`MAX_CRITICAL_DIAMETER_ROWS`]
/// rows, counted before any is made: at a low speed or a high frequency a range of
/// diameters holds a critical diameter for each of thousands of orders (D_N =
/// N v / (π f1) are v / (π f1) apart), far more than anyone reads. `field` names
/// what the error is put on.
pub fn check_diameter_rows(field: &str, speed_kmh: f64, freqs: &[f64], range_mm: (f64, f64)) -> Result<(), Error> {
    let v = kmh_to_m_s(speed_kmh);
    let (d0, d1) = (mm_to_m(range_mm.0.min(range_mm.1)), mm_to_m(range_mm.0.max(range_mm.1)));
    let rows: f64 = freqs.iter().map(|&f| critical::critical_diameter_count(v, f, d0, d1)).sum();
    if rows <= MAX_CRITICAL_DIAMETER_ROWS as f64 {
        return Ok(());
    }
    let fmax = freqs.iter().fold(0.0f64, |a, &f| a.max(f));
    Err(Error::limit(
        field,
        format!(
            "at {} km/h and up to {} Hz the diameters from {} to {} mm hold about {} critical diameters (orders up to {}), more than the {} a table may list; narrow the diameter range or give a higher speed",
            crate::fields::text(speed_kmh),
            crate::fields::text(fmax),
            crate::fields::text(range_mm.0.min(range_mm.1)),
            crate::fields::text(range_mm.0.max(range_mm.1)),
            count_text(rows),
            count_text((fmax / critical::rotation_frequency_hz(v, d1)).floor()),
            count_text(MAX_CRITICAL_DIAMETER_ROWS as f64)
        ),
    ))
}

fn diameter_rows(
    speed_kmh: f64,
    freqs: &[f64],
    tol: f64,
    range_mm: (f64, f64),
) -> Vec<CriticalDiameterRow> {
    let mut rows: Vec<CriticalDiameterRow> = freqs
        .iter()
        .flat_map(|&f| {
            critical::critical_diameters(
                kmh_to_m_s(speed_kmh),
                f,
                tol,
                mm_to_m(range_mm.0),
                mm_to_m(range_mm.1),
            )
        })
        .map(|c| CriticalDiameterRow {
            order: c.order,
            frequency_hz: c.frequency_hz,
            diameter_mm: m_to_mm(c.diameter_m),
            band_mm: [m_to_mm(c.band_m.0), m_to_mm(c.band_m.1)],
        })
        .collect();
    wheel_polygon_core::sorting::sort_by(&mut rows, |a, b| b.diameter_mm.total_cmp(&a.diameter_mm));
    rows
}

fn check_orders(c: &mut Collector, orders: (u32, u32)) {
    c.take(ORDER.check("orders", f64::from(orders.0)).map(drop), ());
    c.take(ORDER.check("orders", f64::from(orders.1)).map(drop), ());
    if orders.0 > orders.1 {
        c.push(
            "orders",
            format!(
                "order range must run from low to high, got {}-{}",
                orders.0, orders.1
            ),
        );
    }
}

/// A critical-speed table: each f1's orders and the rows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticalSpeeds {
    pub orders: Vec<OrderSpan>,
    pub critical_speeds: Vec<CriticalSpeedRow>,
}

/// Critical speeds at one diameter for the orders `orders.0 ..= orders.1`, or,
/// with `orders` None, for each f1 the orders whose band at this diameter reaches
/// `speed_range_kmh` (low, high; see [`window_orders`]).
pub fn critical_speeds(
    diameter_mm: f64,
    frequencies_hz: &[f64],
    tolerance_hz: f64,
    orders: Option<(u32, u32)>,
    speed_range_kmh: (f64, f64),
) -> Result<CriticalSpeeds, Errors> {
    let mut c = Collector(Vec::new());
    c.take(DIAMETER_MM.check("diameter_mm", diameter_mm).map(drop), ());
    let freqs = c.take(
        check_frequencies("frequency_hz", frequencies_hz),
        Vec::new(),
    );
    c.take(check_tolerance("tolerance_hz", tolerance_hz, &freqs).map(drop), ());
    match orders {
        Some(o) => check_orders(&mut c, o),
        None => {
            for v in [speed_range_kmh.0, speed_range_kmh.1] {
                c.take(SPEED_KMH.check("speed_range_kmh", v).map(drop), ());
            }
        }
    }
    c.finish(())?;
    let (vlo, vhi) = if speed_range_kmh.0 <= speed_range_kmh.1 { speed_range_kmh } else { (speed_range_kmh.1, speed_range_kmh.0) };
    let spans = order_spans(&freqs, (orders.map(|o| o.0), orders.map(|o| o.1)), |f| {
        window_orders(f, tolerance_hz, (diameter_mm, diameter_mm), (vlo, vhi))
    });
    Ok(CriticalSpeeds { critical_speeds: speed_rows(diameter_mm, &spans, tolerance_hz), orders: spans })
}

/// Critical diameters at one speed within `range_mm` (low, high), largest first.
pub fn critical_diameters(
    speed_kmh: f64,
    frequencies_hz: &[f64],
    tolerance_hz: f64,
    range_mm: (f64, f64),
) -> Result<Vec<CriticalDiameterRow>, Errors> {
    let mut c = Collector(Vec::new());
    c.take(SPEED_KMH.check("speed_kmh", speed_kmh).map(drop), ());
    let freqs = c.take(
        check_frequencies("frequency_hz", frequencies_hz),
        Vec::new(),
    );
    c.take(check_tolerance("tolerance_hz", tolerance_hz, &freqs).map(drop), ());
    c.take(
        DIAMETER_MM.check("diameter_range_mm", range_mm.0).map(drop),
        (),
    );
    c.take(
        DIAMETER_MM.check("diameter_range_mm", range_mm.1).map(drop),
        (),
    );
    c.finish(())?;
    let (lo, hi) = if range_mm.0 <= range_mm.1 {
        range_mm
    } else {
        (range_mm.1, range_mm.0)
    };
    check_diameter_rows("diameter_range_mm", speed_kmh, &freqs, (lo, hi))?;
    Ok(diameter_rows(speed_kmh, &freqs, tolerance_hz, (lo, hi)))
}

pub use super::decisions::Status;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    #[serde(flatten)]
    pub order: OrderReport,
    pub status: Status,
    /// The plain-language verdict shown on the page.
    pub text: String,
    /// Critical speed of the nearest order at the current diameter.
    pub nearest_critical_speed_kmh: f64,
    /// The next critical diameter below the current one at the cruise speed, if
    /// any lies above the limit diameter, with its order.
    pub next_critical_diameter_mm: Option<f64>,
    pub next_critical_order: Option<u32>,
    /// What to do: speeds to avoid, wear to the next band, the wheel's life (app::decisions).
    pub action: Action,
}

fn verdict(input: &CalculatorInput, f1: f64) -> Verdict {
    let d_m = mm_to_m(input.diameter_mm);
    let v = kmh_to_m_s(input.speed_kmh);
    let a = critical::analyse_order(d_m, v, f1);
    let n = a.nearest_order;
    let off_hz = a.detuning_hz.abs();
    let tol = input.tolerance_hz;
    let status = super::decisions::status_of(off_hz, tol);
    let passing = format!("{n} × f2 = {:.1} Hz", a.passing_frequency_hz);
    let text = match status {
        Status::On => format!(
            "order {:.1} — on the critical line for {n} lobes: {passing} is within ±{tol} Hz of {f1} Hz, so a {n}-lobed polygon can grow fast",
            a.order
        ),
        Status::Near => format!(
            "order {:.1} — near the critical line for {n} lobes: {passing} is {off_hz:.1} Hz from {f1} Hz (tolerance ±{tol} Hz)",
            a.order
        ),
        Status::Clear => {
            let (lo, hi) = (a.order.floor() as u32, a.order.ceil() as u32);
            format!(
                "order {:.1} — between the critical lines for {lo} and {hi} lobes: {passing} is {off_hz:.1} Hz from {f1} Hz, wear peaks wander and even out",
                a.order
            )
        }
    };
    let next = critical::critical_diameters(v, f1, 0.0, mm_to_m(input.diameter_limit_mm), d_m)
        .into_iter()
        .find(|c| c.diameter_m < d_m - 1e-9);
    Verdict {
        order: OrderReport::from_analysis(input.diameter_mm, input.speed_kmh, &a),
        status,
        text,
        nearest_critical_speed_kmh: m_s_to_kmh(critical::critical_speed_m_s(d_m, f1, n)),
        next_critical_diameter_mm: next.map(|c| m_to_mm(c.diameter_m)),
        next_critical_order: next.map(|c| c.order),
        action: decisions::action(
            input.diameter_mm,
            input.speed_kmh,
            f1,
            tol,
            WheelLife { new_mm: input.diameter_new_mm, limit_mm: input.diameter_limit_mm, rate_mm_per_100000km: input.diameter_wear_mm_per_100000km },
        ),
    }
}

/// Everything the calculator page shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalculatorReport {
    pub input: CalculatorInput,
    /// The URL query that reproduces this view.
    pub query: String,
    pub verdicts: Vec<Verdict>,
    /// The orders listed and drawn for each f1 (an f1 with none has no entry).
    pub orders: Vec<OrderSpan>,
    pub critical_speeds: Vec<CriticalSpeedRow>,
    pub critical_diameters: Vec<CriticalDiameterRow>,
}

/// Runs the whole calculator on checked input.
pub fn calculate(input: &CalculatorInput) -> Result<CalculatorReport, Errors> {
    input.validate()?;
    let freqs = &input.frequencies_hz;
    let orders = input.orders();
    Ok(CalculatorReport {
        input: input.clone(),
        query: to_query(&input.to_form()),
        verdicts: freqs.iter().map(|&f| verdict(input, f)).collect(),
        critical_speeds: speed_rows(input.diameter_mm, &orders, input.tolerance_hz),
        orders,
        critical_diameters: diameter_rows(
            input.speed_kmh,
            freqs,
            input.tolerance_hz,
            (input.diameter_limit_mm, input.diameter_new_mm),
        ),
    })
}

fn to_query(form: &BTreeMap<String, String>) -> String {
    // Values are numbers, commas and dots only: nothing needs escaping but the comma.
    // A blank field (an order from each f1) is left out: a missing key means the same.
    FORM_KEYS
        .iter()
        .filter_map(|k| {
            form.get(*k)
                .filter(|v| !v.is_empty())
                .map(|v| format!("{k}={}", v.replace(',', "%2C")))
        })
        .collect::<Vec<_>>()
        .join("&")
}

impl CalculatorReport {
    /// The critical-speed table as CSV (km/h, two decimals).
    pub fn critical_speeds_csv(&self) -> String {
        let orders: Vec<String> = self.orders.iter().map(|o| format!("{}-{} at {} Hz", o.order_min, o.order_max, o.frequency_hz)).collect();
        let mut s = format!(
            "# critical speeds at D = {} mm, tolerance ±{} Hz, orders {}; at_cruise_speed: the band holds the cruise speed ({} km/h) or is the nearest above or below it (docs/decisions.md)\n{}frequency_hz,order,speed_kmh,band_low_kmh,band_high_kmh,at_cruise_speed\n",
            self.input.diameter_mm,
            self.input.tolerance_hz,
            if orders.is_empty() { "none".to_string() } else { orders.join(", ") },
            self.input.speed_kmh,
            self.status_lines()
        );
        for r in &self.critical_speeds {
            let side = self
                .verdicts
                .iter()
                .filter(|v| v.order.analysis.frequency_hz == r.frequency_hz)
                .flat_map(|v| v.action.avoid_speeds_kmh.iter())
                .find(|b| b.order == r.order)
                .map_or("", |b| match b.side {
                    decisions::Side::Contains => "holds",
                    decisions::Side::Above => "nearest above",
                    decisions::Side::Below => "nearest below",
                });
            s.push_str(&format!(
                "{},{},{:.2},{:.2},{:.2},{side}\n",
                r.frequency_hz, r.order, r.speed_kmh, r.band_kmh[0], r.band_kmh[1]
            ));
        }
        s
    }

    /// "# status at 880 mm, 300 km/h: 580 Hz near\n": each f1's status, as the verdict.
    fn status_lines(&self) -> String {
        let each: Vec<String> = self.verdicts.iter().map(|v| format!("{} Hz {}", v.order.analysis.frequency_hz, v.status.word())).collect();
        format!("# status at {} mm, {} km/h: {}\n", self.input.diameter_mm, self.input.speed_kmh, each.join(", "))
    }

    /// The critical-diameter table as CSV (mm, two decimals).
    pub fn critical_diameters_csv(&self) -> String {
        let mut s = format!(
            "# critical diameters at v = {} km/h between {} and {} mm, tolerance ±{} Hz; at_diameter: the band holds the wheel's diameter ({} mm) or is the next it wears into (docs/decisions.md)\n{}frequency_hz,order,diameter_mm,band_low_mm,band_high_mm,at_diameter\n",
            self.input.speed_kmh, self.input.diameter_limit_mm, self.input.diameter_new_mm, self.input.tolerance_hz, self.input.diameter_mm,
            self.status_lines()
        );
        for r in &self.critical_diameters {
            let d = self.input.diameter_mm;
            let next = self.verdicts.iter().any(|v| {
                v.order.analysis.frequency_hz == r.frequency_hz && v.action.next_band.as_ref().is_some_and(|n| n.order == r.order)
            });
            let mark = if r.band_mm[0] <= d && d <= r.band_mm[1] { "holds" } else if next { "next" } else { "" };
            s.push_str(&format!(
                "{},{},{:.2},{:.2},{:.2},{mark}\n",
                r.frequency_hz, r.order, r.diameter_mm, r.band_mm[0], r.band_mm[1]
            ));
        }
        s
    }
}

/// One record with the constant frequency it implies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordEstimate {
    pub diameter_mm: f64,
    pub speed_kmh: f64,
    pub order: u32,
    pub frequency_hz: f64,
}

/// f1 estimated from field records (the CLI's `estimate-frequency` answer).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EstimateReport {
    /// Mean of the per-record frequencies.
    pub frequency_hz: f64,
    /// Sample standard deviation (n − 1); null for one record, which has no spread.
    pub std_hz: Option<f64>,
    pub records: Vec<RecordEstimate>,
}

/// Estimates f1 from checked records.
pub fn estimate(records: &[RecordInput]) -> Result<EstimateReport, Errors> {
    if records.is_empty() {
        return Err(Error::new(
            "records",
            "give at least one field record (diameter_mm, speed_kmh, order)",
        )
        .into());
    }
    if records.len() > crate::table::MAX_ROWS {
        return Err(Error::new(
            "records",
            format!(
                "at most {} field records at once, got {}",
                crate::table::MAX_ROWS,
                records.len()
            ),
        )
        .into());
    }
    let mut c = Collector(Vec::new());
    for (i, r) in records.iter().enumerate() {
        c.take(r.validate("records", &format!("record {}: ", i + 1)), ());
    }
    c.finish(())?;
    let si: Vec<_> = records.iter().map(|r| r.to_si()).collect();
    let est = critical::estimate_frequency(&si).expect("records are not empty");
    Ok(EstimateReport {
        frequency_hz: est.frequency_hz,
        std_hz: est.std_hz,
        records: records
            .iter()
            .zip(&est.per_record_hz)
            .map(|(r, &f)| RecordEstimate {
                diameter_mm: r.diameter_mm,
                speed_kmh: r.speed_kmh,
                order: r.order,
                frequency_hz: f,
            })
            .collect(),
    })
}

/// Parses a records CSV and estimates f1 from it.
pub fn estimate_csv(text: &str) -> Result<EstimateReport, Errors> {
    let recs = records::parse_csv("records", text)?;
    estimate(&recs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_critical_diameter_table_is_counted_before_it_is_made() {
        // The README's table: orders 19 and 20. At the minimum speed and 5000 Hz, 67,859: refused.
        assert_eq!(critical_diameters(300.0, &[580.0], 5.0, (830.0, 920.0)).unwrap().len(), 2);
        let e = critical_diameters(1.0, &[5000.0], 5.0, (300.0, 1500.0)).unwrap_err();
        assert_eq!(e.0[0].field, "diameter_range_mm");
        assert!(e.0[0].message.contains("67,859 critical diameters") && e.0[0].message.contains("1,600"), "{}", e.0[0].message);
        // Eight frequencies of 200 orders each is the largest table allowed.
        assert!(check_diameter_rows("f", 300.0, &[580.0; 8], (300.0, 1500.0)).is_ok());
        // The calculator refuses the same on its cruise speed, with every other error.
        let slow = CalculatorInput { speed_kmh: 1.0, frequencies_hz: vec![5000.0], ..Default::default() };
        let e = slow.validate().unwrap_err();
        assert!(e.0.iter().any(|x| x.field == "speed_kmh" && x.message.contains("critical diameters")), "{e:?}");
        assert!(CalculatorInput::default().validate().is_ok());
    }

    #[test]
    fn the_fields_are_the_form_keys_and_read_back_as_the_defaults() {
        let f = fields();
        assert_eq!(f.iter().map(|x| x.key).collect::<Vec<_>>(), FORM_KEYS);
        let form: BTreeMap<String, String> = f.iter().map(|x| (x.key.to_string(), x.default.clone())).collect();
        assert_eq!(CalculatorInput::from_form(&form).unwrap(), CalculatorInput::default());
        assert_eq!(f[0].range, "between 300 and 1500 mm");
        assert!(f[7].integer && f[7].unit == "lobes");
        // The order range starts blank: each f1's own orders.
        assert!(f[7].optional && f[8].optional && f[7].default.is_empty() && f[8].default.is_empty());
    }

    fn form(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    #[test]
    fn form_round_trip() {
        let i = CalculatorInput {
            frequencies_hz: vec![580.0, 300.0],
            ..Default::default()
        };
        assert_eq!(CalculatorInput::from_form(&i.to_form()).unwrap(), i);
        assert_eq!(
            CalculatorInput::from_form(&BTreeMap::new()).unwrap(),
            CalculatorInput::default()
        );
    }

    #[test]
    fn form_reports_every_bad_field() {
        let e = CalculatorInput::from_form(&form(&[
            ("diameter_mm", "9200"),
            ("speed_kmh", "x"),
            ("tolerance_hz", "-1"),
        ]))
        .unwrap_err();
        let fields: Vec<&str> = e.0.iter().map(|e| e.field.as_str()).collect();
        assert_eq!(fields, vec!["diameter_mm", "speed_kmh", "tolerance_hz"]);
        assert_eq!(
            e.0[0].message,
            "wheel diameter must be between 300 and 1500 mm, got 9200"
        );
    }

    #[test]
    fn cross_field_checks() {
        let bad = |pairs: &[(&str, &str)], field: &str| {
            let e = CalculatorInput::from_form(&form(pairs)).unwrap_err();
            assert_eq!(e.0[0].field, field, "{e}");
        };
        bad(&[("diameter_limit_mm", "930")], "diameter_limit_mm");
        bad(
            &[("speed_min_kmh", "400"), ("speed_max_kmh", "300")],
            "speed_max_kmh",
        );
        bad(&[("order_min", "30"), ("order_max", "20")], "order_max");
        bad(
            &[("frequencies_hz", "50"), ("tolerance_hz", "60")],
            "tolerance_hz",
        );
    }

    /// Whether order `n`'s band for `f` ± `tol` reaches the window (D mm, v km/h),
    /// checked at the window's edges: the band's speeds at a diameter D are
    /// π D (f ∓ tol) / N, rising with D.
    fn band_reaches(f: f64, tol: f64, n: u32, d: (f64, f64), v: (f64, f64)) -> bool {
        let speed = |dd: f64, ff: f64| std::f64::consts::PI * dd * 1e-3 * ff / f64::from(n) * 3.6;
        speed(d.0, f - tol) <= v.1 && speed(d.1, f + tol) >= v.0
    }

    #[test]
    fn window_orders_are_the_bands_that_reach_the_window() {
        let (d, v) = ((830.0, 920.0), (200.0, 380.0));
        assert_eq!(window_orders(580.0, 5.0, d, v), Some((15, 30)));
        assert_eq!(window_orders(300.0, 5.0, d, v), Some((8, 15)));
        for (f, tol) in [(580.0, 5.0), (300.0, 5.0), (50.0, 0.0), (2000.0, 20.0)] {
            let (lo, hi) = window_orders(f, tol, d, v).unwrap();
            assert!((lo..=hi).all(|n| band_reaches(f, tol, n, d, v)), "{f} Hz: {lo}-{hi}");
            assert!(lo == 1 || !band_reaches(f, tol, lo - 1, d, v), "{f} Hz: {} also reaches", lo - 1);
            assert!(hi == MAX_ORDERS || !band_reaches(f, tol, hi + 1, d, v), "{f} Hz: {} also reaches", hi + 1);
        }
        // A slow window on a high f1: capped at the highest order.
        assert_eq!(window_orders(5000.0, 0.0, (1400.0, 1500.0), (1.0, 600.0)).map(|o| o.1), Some(MAX_ORDERS));
        // A window between two lines: no order.
        assert_eq!(window_orders(580.0, 0.0, (915.0, 916.0), (298.0, 299.0)), None);
    }

    #[test]
    fn orders_follow_each_f1_unless_typed() {
        let two = CalculatorInput { frequencies_hz: vec![580.0, 300.0], ..Default::default() };
        let r = calculate(&two).unwrap();
        let spans: Vec<(f64, u32, u32)> = r.orders.iter().map(|o| (o.frequency_hz, o.order_min, o.order_max)).collect();
        assert_eq!(spans, vec![(580.0, 15, 30), (300.0, 8, 15)]);
        let at = |f: f64| r.critical_speeds.iter().filter(|x| x.frequency_hz == f).map(|x| x.order).collect::<Vec<_>>();
        assert_eq!(at(580.0), (15..=30).collect::<Vec<_>>());
        assert_eq!(at(300.0), (8..=15).collect::<Vec<_>>());
        // v_10 at 300 Hz and 920 mm: π 0.92 m 300 Hz / 10 = 86.708 m/s = 312.15 km/h.
        let v10 = r.critical_speeds.iter().find(|x| x.frequency_hz == 300.0 && x.order == 10).unwrap();
        assert!((v10.speed_kmh - 312.149).abs() < 0.001, "{v10:?}");
        assert!(r.critical_speeds_csv().starts_with("# critical speeds at D = 920 mm, tolerance ±5 Hz, orders 15-30 at 580 Hz, 8-15 at 300 Hz; at_cruise_speed:"));
        // A typed range applies to every f1; one typed end replaces that end only.
        let typed = CalculatorInput { order_min: Some(10), order_max: Some(20), ..two.clone() };
        assert!(typed.orders().iter().all(|o| (o.order_min, o.order_max) == (10, 20)));
        let low = CalculatorInput { order_min: Some(10), ..two.clone() };
        assert_eq!(low.orders().iter().map(|o| (o.order_min, o.order_max)).collect::<Vec<_>>(), vec![(10, 30), (10, 15)]);
        // A typed end past an f1's own range leaves that f1 without orders.
        let high = CalculatorInput { order_min: Some(20), ..two };
        assert_eq!(high.orders().len(), 1);
    }

    #[test]
    fn blank_orders_read_as_from_each_f1_and_stay_out_of_the_query() {
        let i = CalculatorInput::from_form(&form(&[("order_min", " "), ("order_max", "")])).unwrap();
        assert_eq!((i.order_min, i.order_max), (None, None));
        let r = calculate(&i).unwrap();
        assert!(!r.query.contains("order_"), "{}", r.query);
        let i = CalculatorInput::from_form(&form(&[("order_min", "12")])).unwrap();
        assert_eq!((i.order_min, i.order_max), (Some(12), None));
        let q = calculate(&i).unwrap().query;
        assert!(q.contains("order_min=12") && !q.contains("order_max"), "{q}");
        assert_eq!(CalculatorInput::from_form(&i.to_form()).unwrap(), i);
        let e = CalculatorInput::from_form(&form(&[("order_max", "12.5")])).unwrap_err();
        assert_eq!(e.0[0].field, "order_max");
        // The typed JSON takes null or a missing key as blank, a number as typed.
        let j: CalculatorInput = serde_json::from_str(r#"{"order_min": null, "order_max": 25}"#).unwrap();
        assert_eq!((j.order_min, j.order_max), (None, Some(25)));
    }

    #[test]
    fn critical_speeds_take_orders_from_a_speed_range() {
        // 920 mm, 200–380 km/h, ±2 Hz: 580 Hz → 16–30 (order 15 runs at 402 km/h), 300 Hz → 9–15.
        let t = critical_speeds(920.0, &[580.0, 300.0], 2.0, None, (200.0, 380.0)).unwrap();
        let spans: Vec<(u32, u32)> = t.orders.iter().map(|o| (o.order_min, o.order_max)).collect();
        assert_eq!(spans, vec![(16, 30), (9, 15)]);
        assert!(t.critical_speeds.iter().all(|r| r.band_kmh[1] >= 200.0 && r.band_kmh[0] <= 380.0));
        assert_eq!(t.critical_speeds.len(), 15 + 7);
        let t = critical_speeds(920.0, &[580.0, 300.0], 2.0, Some((15, 30)), (200.0, 380.0)).unwrap();
        assert_eq!(t.critical_speeds.len(), 32);
        assert!(critical_speeds(920.0, &[580.0], 2.0, None, (0.0, 380.0)).is_err());
    }

    #[test]
    fn verdicts_follow_the_tolerance() {
        // 915 mm at 300 km/h: m = 20.007, 20 f2 = 579.8 Hz, 0.2 Hz from 580 Hz.
        let r = calculate(&CalculatorInput {
            diameter_mm: 915.0,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(r.verdicts[0].status, Status::On);
        assert!(
            r.verdicts[0]
                .text
                .starts_with("order 20.0 — on the critical line for 20 lobes"),
            "{}",
            r.verdicts[0].text
        );
        // 895 mm: m = 19.57, 20 f2 = 592.8 Hz, far from both lines.
        let r = calculate(&CalculatorInput {
            diameter_mm: 895.0,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(r.verdicts[0].status, Status::Clear);
        assert!(
            r.verdicts[0]
                .text
                .contains("between the critical lines for 19 and 20 lobes"),
            "{}",
            r.verdicts[0].text
        );
        // 905 mm: 20 f2 = 586.2 Hz, 6.2 Hz off: near with ±5 Hz, critical with ±7 Hz.
        let r = calculate(&CalculatorInput {
            diameter_mm: 905.0,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(r.verdicts[0].status, Status::Near);
        let r = calculate(&CalculatorInput {
            diameter_mm: 905.0,
            tolerance_hz: 7.0,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(r.verdicts[0].status, Status::On);
    }

    #[test]
    fn next_critical_diameter_is_below_the_current_one() {
        // At 300 km/h and 580 Hz, D_19 = 868.95 mm is the next line below 900 mm.
        let r = calculate(&CalculatorInput {
            diameter_mm: 900.0,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(r.verdicts[0].next_critical_order, Some(19));
        assert!((r.verdicts[0].next_critical_diameter_mm.unwrap() - 868.95).abs() < 0.01);
    }

    #[test]
    fn csv_exports_have_headers_and_rows() {
        let r = calculate(&CalculatorInput::default()).unwrap();
        let s = r.critical_speeds_csv();
        assert!(s.contains("\nfrequency_hz,order,speed_kmh,band_low_kmh,band_high_kmh,at_cruise_speed\n"));
        assert_eq!(s.lines().filter(|l| l.starts_with("580,")).count(), 16);
        // 920 mm at 300 km/h: order 20's band holds the cruise speed, 19 and 21 are the nearest.
        assert!(s.contains("# status at 920 mm, 300 km/h: 580 Hz on\n"), "{s}");
        assert!(s.lines().any(|l| l.starts_with("580,20,") && l.ends_with(",holds")), "{s}");
        assert!(s.lines().any(|l| l.starts_with("580,19,") && l.ends_with(",nearest above")), "{s}");
        assert!(s.lines().any(|l| l.starts_with("580,21,") && l.ends_with(",nearest below")), "{s}");
        let d = r.critical_diameters_csv();
        assert!(d.lines().any(|l| l.starts_with("580,20,914.68,") && l.ends_with(",holds")), "{d}");
        assert!(d.lines().any(|l| l.starts_with("580,19,") && l.ends_with(",next")), "{d}");
        assert!(
            r.critical_diameters_csv().contains("580,20,914.68,"),
            "{}",
            r.critical_diameters_csv()
        );
    }
}
