//! The calculator's exports: its form and fields, the danger map, the tables as CSV, the
//! re-profiling planner, one operating point and f1 from field records.

use super::*;
use wheel_polygon_app::calculator::{self, CalculatorInput};
use wheel_polygon_app::plot::danger_map;
#[cfg(feature = "full")]
use wheel_polygon_app::records::RecordInput;

/// The default calculator input (the paper's wheelset at 300 km/h).
#[cfg(feature = "full")]
#[wasm_bindgen(js_name = defaultInput)]
pub fn default_input() -> Result<JsValue, JsValue> {
    to_js(&CalculatorInput::default())
}

/// Runs the calculator on a typed input object
/// (`{diameter_mm, speed_kmh, frequencies_hz: [...], …}`; missing fields take defaults).
/// The calculator form's fields: `[{key, label, hint, unit, default, min, max,
/// range, optional, integer, choices}]`, in the form's order.
#[wasm_bindgen(js_name = calculatorFields)]
pub fn calculator_fields() -> Result<JsValue, JsValue> {
    to_js(&calculator::fields())
}

#[cfg(feature = "full")]
#[wasm_bindgen]
pub fn calculate(input: JsValue) -> Result<JsValue, JsValue> {
    reject_unknown_keys(&input, &calculator::FORM_KEYS, "calculator input")?;
    let input: CalculatorInput = from_js("input", "calculator input", input)?;
    to_js(&calculator::calculate(&input).map_err(|e| js_error(&e))?)
}

/// The calculator's form read and checked once, with its report: the danger map,
/// the tables, the re-profiling plan and the measured wheel's spectrum all come from
/// this handle, so one keystroke is parsed and checked once (docs/architecture.md,
/// "How a page value travels"). The free functions below take the form each time,
/// for embedders that keep no handle.
#[wasm_bindgen]
pub struct Calculator {
    input: CalculatorInput,
    report: calculator::CalculatorReport,
}

fn chart_px(field: &str, v: f64) -> Result<u32, JsValue> {
    if v.is_finite() && v >= 0.0 && v <= f64::from(u32::MAX) && v.fract() == 0.0 {
        Ok(v as u32)
    } else {
        Err(js_error(&Error::new(field, format!("chart size must be a whole number of pixels, got {v}")).into()))
    }
}

#[wasm_bindgen]
impl Calculator {
    /// Reads and checks the page's form (an object of strings keyed like the URL
    /// query) and runs the calculator on it.
    #[wasm_bindgen(constructor)]
    pub fn new(form: JsValue) -> Result<Calculator, JsValue> {
        let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(|e| js_error(&e))?;
        let report = calculator::calculate(&input).map_err(|e| js_error(&e))?;
        Ok(Calculator { input, report })
    }

    /// The report: verdicts, both tables and the checked input.
    pub fn report(&self) -> Result<JsValue, JsValue> {
        to_js(&self.report)
    }

    /// The danger map as an SVG document.
    #[wasm_bindgen(js_name = dangerMapSvg)]
    pub fn danger_map_svg(&self, width_px: f64, height_px: f64) -> Result<String, JsValue> {
        danger_map::danger_map_svg(&self.input, chart_px("width_px", width_px)?, chart_px("height_px", height_px)?).map_err(|e| js_error(&e))
    }

    /// The two tables as CSV text: `{critical_speeds_csv, critical_diameters_csv}`.
    #[wasm_bindgen(js_name = tablesCsv)]
    pub fn tables_csv(&self) -> Result<JsValue, JsValue> {
        #[derive(Serialize)]
        struct Csv {
            critical_speeds_csv: String,
            critical_diameters_csv: String,
        }
        to_js(&Csv { critical_speeds_csv: self.report.critical_speeds_csv(), critical_diameters_csv: self.report.critical_diameters_csv() })
    }

    /// The re-profiling plan for this wheel and the planner's form: `{candidates,
    /// recommended, input, csv}`.
    #[wasm_bindgen(js_name = planTurning)]
    pub fn plan_turning(&self, plan_form: JsValue) -> Result<JsValue, JsValue> {
        let r = self.plan(plan_form)?;
        #[derive(Serialize)]
        struct Out {
            #[serde(flatten)]
            report: wheel_polygon_app::turning::PlanReport,
            csv: String,
        }
        to_js(&Out { csv: r.to_csv(), report: r })
    }

    /// The planner's chart (clear wear against cut) as an SVG document.
    #[wasm_bindgen(js_name = turningSvg)]
    pub fn turning_svg(&self, plan_form: JsValue, width_px: u32, height_px: u32) -> Result<String, JsValue> {
        wheel_polygon_app::plot::turning::turning_svg(&self.plan(plan_form)?, width_px, height_px).map_err(|e| js_error(&e))
    }

    /// A measured wheel's spectrum beside this calculator's prediction, as
    /// [`super::measured_wheel`] gives it.
    #[wasm_bindgen(js_name = measuredWheel)]
    pub fn measured_wheel(&self, text: JsValue, profile_form: JsValue, width_px: u32) -> Result<JsValue, JsValue> {
        super::measured::measured_wheel_for(text, profile_form, &self.input, width_px)
    }
}

impl Calculator {
    fn plan(&self, plan_form: JsValue) -> Result<wheel_polygon_app::turning::PlanReport, JsValue> {
        let plan = form_keys_from_js(plan_form, &wheel_polygon_app::turning::FORM_KEYS)?;
        let input = wheel_polygon_app::turning::PlanInput::from_forms(&self.input, &plan).map_err(|e| js_error(&e))?;
        wheel_polygon_app::turning::plan(&input).map_err(|e| js_error(&e))
    }
}

/// Runs the calculator on the page's form (an object of strings keyed like the URL query).
#[wasm_bindgen(js_name = calculateForm)]
pub fn calculate_form(form: JsValue) -> Result<JsValue, JsValue> {
    Calculator::new(form)?.report()
}

/// The danger map for the page's form, as an SVG document.
#[wasm_bindgen(js_name = dangerMapSvg)]
pub fn danger_map_svg(form: JsValue, width_px: f64, height_px: f64) -> Result<String, JsValue> {
    Calculator::new(form)?.danger_map_svg(width_px, height_px)
}

/// The two tables as CSV text: `{critical_speeds_csv, critical_diameters_csv}`.
#[wasm_bindgen(js_name = tablesCsv)]
pub fn tables_csv(form: JsValue) -> Result<JsValue, JsValue> {
    Calculator::new(form)?.tables_csv()
}

/// The re-profiling planner's fields (as [`calculator_fields`]).
#[wasm_bindgen(js_name = planFields)]
pub fn plan_fields() -> Result<JsValue, JsValue> {
    to_js(&wheel_polygon_app::turning::fields())
}

/// The re-profiling plan for the calculator's wheel (its form) and the planner's
/// form: `{candidates, recommended, input, csv}`.
#[wasm_bindgen(js_name = planTurning)]
pub fn plan_turning(calc_form: JsValue, plan_form: JsValue) -> Result<JsValue, JsValue> {
    Calculator::new(calc_form)?.plan_turning(plan_form)
}

/// The planner's chart (clear wear against cut) as an SVG document.
#[wasm_bindgen(js_name = turningSvg)]
pub fn turning_svg(calc_form: JsValue, plan_form: JsValue, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    Calculator::new(calc_form)?.turning_svg(plan_form, width_px, height_px)
}

/// The order at one operating point.
#[wasm_bindgen]
pub fn order(diameter_mm: f64, speed_kmh: f64, frequency_hz: f64) -> Result<JsValue, JsValue> {
    to_js(&calculator::order(diameter_mm, speed_kmh, frequency_hz).map_err(|e| js_error(&e))?)
}

/// f1 estimated from field records given as CSV text or bytes (header `diameter_mm,speed_kmh,order`).
#[wasm_bindgen(js_name = estimateFrequencyCsv)]
pub fn estimate_frequency_csv(text: JsValue) -> Result<JsValue, JsValue> {
    let bytes = file_arg(text)?;
    let (text, _) = wheel_polygon_app::table::decode("records", "field records", &bytes).map_err(|e| js_error(&e))?;
    to_js(&calculator::estimate_csv(&text).map_err(|e| js_error(&e))?)
}

/// f1 estimated from an array of records `[{diameter_mm, speed_kmh, order}, …]`.
#[cfg(feature = "full")]
#[wasm_bindgen(js_name = estimateFrequency)]
pub fn estimate_frequency(records: JsValue) -> Result<JsValue, JsValue> {
    if js_sys::Array::is_array(&records) {
        let arr = js_sys::Array::from(&records);
        if arr.length() as usize > wheel_polygon_app::table::MAX_ROWS {
            return Err(js_error(
                &Error::new(
                    "records",
                    format!(
                        "at most {} field records at once, got {}",
                        wheel_polygon_app::table::MAX_ROWS,
                        arr.length()
                    ),
                )
                .into(),
            ));
        }
        for r in arr.iter() {
            reject_unknown_keys(&r, &["diameter_mm", "speed_kmh", "order"], "a field record")?;
        }
    }
    let records: Vec<RecordInput> = from_js("records", "field records", records)?;
    to_js(&calculator::estimate(&records).map_err(|e| js_error(&e))?)
}
