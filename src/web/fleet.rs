//! The `FleetTable` handle: a fleet parsed and ranked once, its views, CSV and speed advice.

use super::*;
use wheel_polygon_app::fleet;

/// A fleet held in the module (parsed and ranked once); the page asks it for
/// sorted, filtered views, the CSV and the speed advice, so 10,000 wheels never
/// cross to JavaScript.
#[wasm_bindgen]
pub struct FleetTable {
    wheels: Vec<fleet::WheelInput>,
    report: fleet::FleetReport,
    advice: Option<fleet::SpeedAdvice>,
}

#[wasm_bindgen]
impl FleetTable {
    /// Parses and ranks a fleet CSV at constant frequency `frequency_hz`, each
    /// wheel's status against f1 ± `tolerance_hz` (when not given, the calculator's
    /// defaults).
    #[wasm_bindgen(constructor)]
    pub fn new(text: JsValue, frequency_hz: Option<f64>, tolerance_hz: Option<f64>) -> Result<FleetTable, JsValue> {
        let text = &file_arg(text)?;
        let wheels = fleet::parse_csv(text).map_err(errs)?;
        let f1 = frequency_hz.unwrap_or(wheel_polygon_app::calculator::DEFAULT_FREQUENCY_HZ);
        let tol = tolerance_hz.unwrap_or(fleet::DEFAULT_TOLERANCE_HZ);
        let report = fleet::fleet_at(&wheels, f1, tol).map_err(errs)?;
        Ok(FleetTable { wheels, report, advice: None })
    }

    /// At most `limit` rows (≤ 10,000) matching `filter`, sorted by `key`.
    pub fn view(&self, key: JsValue, descending: bool, filter: JsValue, limit: u32) -> Result<JsValue, JsValue> {
        let key = &text_arg("key", key)?;
        let filter = &text_arg("filter", filter)?;
        to_js(&self.report.view(key, descending, wheel_polygon_core::limits::clip(filter).trim_end_matches('…'), (limit as usize).min(10_000)))
    }

    /// All wheels as CSV.
    pub fn csv(&self) -> String {
        self.report.to_csv()
    }

    /// The speed advice (`SpeedAdvice`: rows of wheels on, near and clear per
    /// speed, the best speed, the sentence) for the speed-advice form (`form`: its
    /// text by key, `advice_from_kmh`, `advice_to_kmh`, `advice_count`; errors name
    /// them), at the fleet's f1 and tolerance. Kept for `speedAdviceSvg` and
    /// `speedAdviceCsv`.
    #[wasm_bindgen(js_name = speedAdvice)]
    pub fn speed_advice(&mut self, form: JsValue) -> Result<JsValue, JsValue> {
        self.advice = None;
        let map = form_keys_from_js(form, &[fleet::FORM_FROM, fleet::FORM_TO, fleet::FORM_COUNT])?;
        let grid = fleet::read_advice_form(&map).map_err(errs)?;
        let a = fleet::speed_advice(&self.wheels, self.report.frequency_hz, self.report.tolerance_hz, grid).map_err(errs)?;
        let out = to_js(&a);
        self.advice = Some(a);
        out
    }

    /// The last speed advice as a chart for a box `available_px` wide (the page's
    /// chart box; the legend adds to the height).
    #[wasm_bindgen(js_name = speedAdviceSvg)]
    pub fn speed_advice_svg(&self, available_px: f64) -> Result<String, JsValue> {
        let a = self.advice.as_ref().ok_or_else(|| js_error(&Error::new("speed_advice", "no speed advice yet: ask for one first").into()))?;
        let (w, h) = wheel_polygon_app::plot::chart_box(available_px, fleet::ADVICE_CHART_ASPECT);
        wheel_polygon_app::plot::speed_advice::speed_advice_svg(a, w, h).map_err(errs)
    }

    /// The last speed advice's rows as CSV.
    #[wasm_bindgen(js_name = speedAdviceCsv)]
    pub fn speed_advice_csv(&self) -> Result<String, JsValue> {
        let a = self.advice.as_ref().ok_or_else(|| js_error(&Error::new("speed_advice", "no speed advice yet: ask for one first").into()))?;
        Ok(fleet::speed_advice_csv(a))
    }
}

/// The speed-advice form's fields (label, unit, default, range).
#[wasm_bindgen(js_name = fleetAdviceFields)]
pub fn fleet_advice_fields() -> Result<JsValue, JsValue> {
    to_js(&fleet::advice_fields())
}

/// The fleet table from CSV text at constant frequency `frequency_hz`, ranked by risk.
#[cfg(feature = "full")]
#[wasm_bindgen(js_name = fleetTable)]
pub fn fleet_table(text: JsValue, frequency_hz: f64) -> Result<JsValue, JsValue> {
    let text = &file_arg(text)?;
    let wheels = fleet::parse_csv(text).map_err(errs)?;
    to_js(&fleet::fleet(&wheels, frequency_hz).map_err(errs)?)
}

/// The fleet table as CSV text for export.
#[cfg(feature = "full")]
#[wasm_bindgen(js_name = fleetCsv)]
pub fn fleet_csv(text: JsValue, frequency_hz: f64) -> Result<String, JsValue> {
    let text = &file_arg(text)?;
    let wheels = fleet::parse_csv(text).map_err(errs)?;
    Ok(fleet::fleet(&wheels, frequency_hz).map_err(errs)?.to_csv())
}
