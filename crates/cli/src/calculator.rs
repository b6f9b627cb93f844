//! The critical-speed calculator: `order`, `critical-speeds`,
//! `critical-diameters` and `estimate-frequency`, mapped onto
//! [`wheel_polygon_app::calculator`] with its defaults.

use clap::Args;
use serde::Serialize;
use wheel_polygon_app::calculator::{self, CalculatorInput, OrderInput, DEFAULT_FREQUENCY_HZ};
use wheel_polygon_app::turning::{self, PlanInput, Rule, CUT_MM, STEP_MM};
use wheel_polygon_core::limits::{parse_frequencies, parse_numbers, parse_order_range, parse_range, DIAMETER_MM, SPEED_KMH, TOLERANCE_HZ, WEAR_RATE_MM_PER_100000KM};

use crate::common::{emit, optional, required, with_default, Failure};

#[derive(Args)]
pub struct Order {
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel rolling-circle diameter, mm ({}) [required]", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    #[arg(long, value_name = "KMH", allow_hyphen_values = true, help = format!("Train speed, km/h ({}) [required]", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[arg(long, value_name = "HZ[,HZ...]", allow_hyphen_values = true, help = frequencies_help())]
    frequency_hz: Option<String>,
    #[arg(long, value_name = "HZ", allow_hyphen_values = true, help = tolerance_help())]
    tolerance_hz: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Diameter of the new wheel, the start of its life, mm ({})", DIAMETER_MM.help_range()), CalculatorInput::default().diameter_new_mm))]
    new_mm: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Limit diameter, the end of the wheel's life, mm ({}, below --new-mm)", DIAMETER_MM.help_range()), CalculatorInput::default().diameter_limit_mm))]
    limit_mm: Option<String>,
    /// Diameter wear per 100,000 km, mm (above 0, at most 100): gives the distance to the next band [default: none]
    #[arg(long = "diameter-wear-mm-per-100000km", value_name = "MM", allow_hyphen_values = true)]
    diameter_wear_mm_per_100000km: Option<String>,
}

/// An optional wear rate, checked against its limit.
fn wear_rate(text: Option<&str>) -> Result<Option<f64>, Failure> {
    match text {
        Some(t) => Ok(Some(WEAR_RATE_MM_PER_100000KM.parse("diameter-wear-mm-per-100000km", t)?)),
        None => Ok(None),
    }
}

impl Order {
    pub fn run(&self) -> Result<(), Failure> {
        let d = OrderInput::default();
        let input = OrderInput {
            diameter_mm: required("order", "diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref())?,
            speed_kmh: required("order", "speed-kmh", &SPEED_KMH, self.speed_kmh.as_deref())?,
            frequency_hz: frequencies(self.frequency_hz.as_deref())?,
            tolerance_hz: optional("tolerance-hz", &TOLERANCE_HZ, self.tolerance_hz.as_deref(), d.tolerance_hz)?,
            new_mm: optional("new-mm", &DIAMETER_MM, self.new_mm.as_deref(), d.new_mm)?,
            limit_mm: optional("limit-mm", &DIAMETER_MM, self.limit_mm.as_deref(), d.limit_mm)?,
            diameter_wear_mm_per_100000km: wear_rate(self.diameter_wear_mm_per_100000km.as_deref())?,
        };
        emit(&calculator::order_action(&input)?)
    }
}

#[derive(Args)]
pub struct PlanTurning {
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel rolling-circle diameter before turning, mm ({}) [required]", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    #[arg(long, value_name = "KMH[,KMH...]", allow_hyphen_values = true, help = format!("Cruise speeds of the line, km/h, comma-separated (up to 8, each {}): all count together [required]", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[arg(long, value_name = "HZ[,HZ...]", allow_hyphen_values = true, help = frequencies_help())]
    frequency_hz: Option<String>,
    #[arg(long, value_name = "HZ", allow_hyphen_values = true, help = tolerance_help())]
    tolerance_hz: Option<String>,
    /// The cut that removes the wheel's defects, mm of diameter (0 to 100) [required]
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    min_cut_mm: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Deepest extra cut tried beyond the minimum, mm of diameter ({})", wheel_polygon_app::turning::CUT_MM.help_range()), PlanInput::default().max_extra_cut_mm))]
    max_extra_cut_mm: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Step between candidate diameters, mm ({}; at most 1,001 candidates)", wheel_polygon_app::turning::STEP_MM.help_range()), PlanInput::default().step_mm))]
    step_mm: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true,
          help = with_default(&format!("Limit diameter, mm ({}): no candidate below it", DIAMETER_MM.help_range()), PlanInput::default().limit_mm))]
    limit_mm: Option<String>,
    /// Diameter wear per 100,000 km, mm (above 0, at most 100): gives clear distances [default: none]
    #[arg(long = "diameter-wear-mm-per-100000km", value_name = "MM", allow_hyphen_values = true)]
    diameter_wear_mm_per_100000km: Option<String>,
    /// How the recommended diameter is chosen: pays-back (the smallest extra cut that buys at least as much clear wear as it costs), most-clear, min-cut [default: pays-back]
    #[arg(long, value_name = "RULE")]
    rule: Option<String>,
}

impl PlanTurning {
    pub fn run(&self) -> Result<(), Failure> {
        let d = PlanInput::default();
        let speeds = match self.speed_kmh.as_deref() {
            Some(t) => parse_numbers("speed-kmh", t, &SPEED_KMH, turning::MAX_SPEEDS, "cruise speeds")?,
            None => return Err(Failure::new(&format!("--speed-kmh is missing: 'plan-turning' needs the cruise speeds ({} km/h, comma-separated)", SPEED_KMH.help_range()))),
        };
        let input = PlanInput {
            diameter_mm: required("plan-turning", "diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref())?,
            speed_kmh: speeds,
            frequency_hz: frequencies(self.frequency_hz.as_deref())?,
            tolerance_hz: optional("tolerance-hz", &TOLERANCE_HZ, self.tolerance_hz.as_deref(), d.tolerance_hz)?,
            min_cut_mm: required("plan-turning", "min-cut-mm", &CUT_MM, self.min_cut_mm.as_deref())?,
            max_extra_cut_mm: optional("max-extra-cut-mm", &CUT_MM, self.max_extra_cut_mm.as_deref(), d.max_extra_cut_mm)?,
            step_mm: optional("step-mm", &STEP_MM, self.step_mm.as_deref(), d.step_mm)?,
            limit_mm: optional("limit-mm", &DIAMETER_MM, self.limit_mm.as_deref(), d.limit_mm)?,
            diameter_wear_mm_per_100000km: wear_rate(self.diameter_wear_mm_per_100000km.as_deref())?,
            rule: match self.rule.as_deref() {
                Some(t) => Rule::parse("rule", t)?,
                None => d.rule,
            },
        };
        emit(&turning::plan(&input)?)
    }
}

/// One or more constant frequencies, or the calculator's default.
fn frequencies(text: Option<&str>) -> Result<Vec<f64>, Failure> {
    match text {
        Some(t) => Ok(parse_frequencies("frequency-hz", t)?),
        None => Ok(CalculatorInput::default().frequencies_hz),
    }
}

fn frequencies_help() -> String {
    with_default("Constant frequencies f1, Hz, comma-separated, or separated by ';' when they have decimal commas (up to 8, each above 0 and at most 5000)", DEFAULT_FREQUENCY_HZ)
}

fn tolerance_help() -> String {
    with_default(
        &format!("Half-width of the band around each f1 that counts as critical, Hz ({})", TOLERANCE_HZ.help_range()),
        CalculatorInput::default().tolerance_hz,
    )
}

#[derive(Args)]
pub struct CriticalSpeeds {
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel rolling-circle diameter, mm ({}) [required]", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    #[arg(long, value_name = "HZ[,HZ...]", allow_hyphen_values = true, help = frequencies_help())]
    frequency_hz: Option<String>,
    #[arg(long, value_name = "N-M", allow_hyphen_values = true, help = with_default(
        "Polygon orders listed for every f1, whole numbers from-to like 15-30, or one order (1 to 200)",
        "each f1's orders whose critical speed band at this diameter reaches --speed-range-kmh",
    ))]
    orders: Option<String>,
    #[arg(long, value_name = "MIN-MAX", allow_hyphen_values = true, help = {
        let d = CalculatorInput::default();
        with_default(
            &format!("Speeds searched for each f1's orders when --orders is not given, km/h, from-to ({}; the danger map's range)", SPEED_KMH.help_range()),
            format!("{}-{}", d.speed_min_kmh, d.speed_max_kmh),
        )
    })]
    speed_range_kmh: Option<String>,
    #[arg(long, value_name = "HZ", allow_hyphen_values = true, help = tolerance_help())]
    tolerance_hz: Option<String>,
}

impl CriticalSpeeds {
    pub fn run(&self) -> Result<(), Failure> {
        let defaults = CalculatorInput::default();
        let d = required("critical-speeds", "diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref())?;
        let freqs = frequencies(self.frequency_hz.as_deref())?;
        let tol = optional("tolerance-hz", &TOLERANCE_HZ, self.tolerance_hz.as_deref(), defaults.tolerance_hz)?;
        let orders = match self.orders.as_deref() {
            Some(t) => Some(parse_order_range("orders", t)?),
            None => None,
        };
        let speeds = match self.speed_range_kmh.as_deref() {
            Some(t) => parse_range(&SPEED_KMH, "speed-range-kmh", "speed range", t)?,
            None => (defaults.speed_min_kmh, defaults.speed_max_kmh),
        };
        #[derive(Serialize)]
        struct Out {
            diameter_mm: f64,
            tolerance_hz: f64,
            /// The speeds searched, when the orders come from them.
            #[serde(skip_serializing_if = "Option::is_none")]
            speed_range_kmh: Option<[f64; 2]>,
            #[serde(flatten)]
            table: calculator::CriticalSpeeds,
        }
        let table = calculator::critical_speeds(d, &freqs, tol, orders, speeds)?;
        let speed_range_kmh = orders.is_none().then_some([speeds.0, speeds.1]);
        emit(&Out { diameter_mm: d, tolerance_hz: tol, speed_range_kmh, table })
    }
}

#[derive(Args)]
pub struct CriticalDiameters {
    #[arg(long, value_name = "KMH", allow_hyphen_values = true, help = format!("Train speed, km/h ({}) [required]", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[arg(long, value_name = "HZ[,HZ...]", allow_hyphen_values = true, help = frequencies_help())]
    frequency_hz: Option<String>,
    #[arg(long, value_name = "MIN-MAX", allow_hyphen_values = true, help = {
        let d = CalculatorInput::default();
        with_default(
            &format!("Wheel diameters searched, mm, from-to ({}; the default is the paper's wheel life, scrapping limit to new)", DIAMETER_MM.help_range()),
            format!("{}-{}", d.diameter_limit_mm, d.diameter_new_mm),
        )
    })]
    diameter_range_mm: Option<String>,
    #[arg(long, value_name = "HZ", allow_hyphen_values = true, help = tolerance_help())]
    tolerance_hz: Option<String>,
}

impl CriticalDiameters {
    pub fn run(&self) -> Result<(), Failure> {
        let defaults = CalculatorInput::default();
        let v = required("critical-diameters", "speed-kmh", &SPEED_KMH, self.speed_kmh.as_deref())?;
        let freqs = frequencies(self.frequency_hz.as_deref())?;
        let tol = optional("tolerance-hz", &TOLERANCE_HZ, self.tolerance_hz.as_deref(), defaults.tolerance_hz)?;
        let range = match self.diameter_range_mm.as_deref() {
            Some(t) => parse_range(&DIAMETER_MM, "diameter-range-mm", "diameter range", t)?,
            None => (defaults.diameter_limit_mm, defaults.diameter_new_mm),
        };
        #[derive(Serialize)]
        struct Out {
            speed_kmh: f64,
            tolerance_hz: f64,
            diameter_range_mm: [f64; 2],
            critical_diameters: Vec<calculator::CriticalDiameterRow>,
        }
        let rows = calculator::critical_diameters(v, &freqs, tol, range)?;
        emit(&Out { speed_kmh: v, tolerance_hz: tol, diameter_range_mm: [range.0, range.1], critical_diameters: rows })
    }
}

#[derive(Args)]
pub struct EstimateFrequency {
    /// Field records: a CSV file with the header diameter_mm,speed_kmh,order (mm, km/h, lobes), or - for standard input [required]
    #[arg(long, value_name = "FILE.csv", allow_hyphen_values = true)]
    records: Option<String>,
}

impl EstimateFrequency {
    pub fn run(&self) -> Result<(), Failure> {
        let path = self.records.as_deref().ok_or_else(|| {
            Failure::new("--records is missing: give a CSV file with the header diameter_mm,speed_kmh,order")
        })?;
        let bytes = crate::common::read_limited("--records: ", "field records", path, wheel_polygon_app::table::MAX_BYTES)?;
        let (text, _) = wheel_polygon_app::table::decode("records", "field records", &bytes)
            .map_err(|e| Failure(format!("--records: {path}: {e}")))?;
        let report = calculator::estimate_csv(&text).map_err(|e| Failure(format!("--records: {path}: {e}")))?;
        emit(&report)
    }
}
