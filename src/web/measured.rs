//! A measured wheel's out-of-roundness: its form, spectrum, alarms and charts.

use super::*;
use wheel_polygon_app::calculator::CalculatorInput;
use wheel_polygon_app::measured as profile;

/// The measured-wheel form's fields (label, unit, default, range), the wheel's
/// diameter starting at `diameter_mm` (the calculator's; when not given, its default).
#[wasm_bindgen(js_name = measuredFields)]
pub fn measured_fields(diameter_mm: Option<f64>) -> Result<JsValue, JsValue> {
    let d = diameter_mm.unwrap_or(CalculatorInput::default().diameter_mm);
    let d = wheel_polygon_core::limits::DIAMETER_MM.check("diameter_mm", d).map_err(|e| js_error(&e.into()))?;
    to_js(&profile::fields(d))
}

/// Reads a measured profile (the CSV file's bytes or text, never uploaded) with the measured-wheel form
/// (`profile_diameter_mm`, `profile_max_order`, `profile_alarms`, as typed) and
/// returns its spectrum, the calculator's predicted orders for this wheel (`form`
/// is the calculator's form), the alarms and their exceedances, and the charts as
/// SVG. Errors name the form's keys.
#[wasm_bindgen(js_name = measuredWheel)]
pub fn measured_wheel(text: JsValue, profile_form: JsValue, form: JsValue, width_px: u32) -> Result<JsValue, JsValue> {
    let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(errs)?;
    measured_wheel_for(text, profile_form, &input, width_px)
}

/// [`measured_wheel`] for a calculator input already read (the `Calculator` handle's).
pub(super) fn measured_wheel_for(text: JsValue, profile_form: JsValue, input: &CalculatorInput, width_px: u32) -> Result<JsValue, JsValue> {
    let text = file_arg(text)?;
    let keys = [profile::FORM_DIAMETER, profile::FORM_MAX_ORDER, profile::FORM_ALARMS];
    let pf = profile::ProfileForm::read(&form_keys_from_js(profile_form, &keys)?).map_err(errs)?;
    measured_out(&text, &pf, input, width_px)
}

/// [`measured_wheel`] with the diameter, highest order and alarms as separate
/// arguments (numbers or text), as the module has always taken them.
#[cfg(feature = "full")]
#[wasm_bindgen(js_name = measuredProfile)]
pub fn measured_profile(text: JsValue, diameter_mm: JsValue, max_order: JsValue, alarms: JsValue, form: JsValue, width_px: u32) -> Result<JsValue, JsValue> {
    let text = file_arg(text)?;
    let alarms = text_arg("alarms", alarms)?;
    let o = js_sys::Object::new();
    for (k, v) in [(profile::FORM_DIAMETER, diameter_mm), (profile::FORM_MAX_ORDER, max_order), (profile::FORM_ALARMS, JsValue::from_str(&alarms))] {
        js_sys::Reflect::set(&o, &JsValue::from_str(k), &v).map_err(|_| js_error(&Error::new(k, "cannot read the value").into()))?;
    }
    let pf = profile::ProfileForm::read(&form_keys_from_js(o.into(), &[profile::FORM_DIAMETER, profile::FORM_MAX_ORDER, profile::FORM_ALARMS])?)
        .map_err(errs)?;
    let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(errs)?;
    measured_out(&text, &pf, &input, width_px)
}

fn measured_out(text: &[u8], pf: &profile::ProfileForm, input: &CalculatorInput, width_px: u32) -> Result<JsValue, JsValue> {
    let a = profile::analyse(text, pf, input).map_err(errs)?;
    let p = &a.spectrum.tracks[0].profile_um;
    let (polar, exaggeration) = wheel_polygon_app::plot::profile::polar_svg(p, pf.diameter_mm, None, width_px.min(700)).map_err(errs)?;
    // Sizes the charts accept at any box width (a phone's 360 px too): the page's chart box.
    let (line_w, line_h) = wheel_polygon_app::plot::chart_box(f64::from(width_px), profile::LINE_ASPECT);
    let line = wheel_polygon_app::plot::profile::line_svg(p, line_w, line_h).map_err(errs)?;
    let (bars_w, bars_h) = wheel_polygon_app::plot::chart_box(f64::from(width_px), profile::SPECTRUM_ASPECT);
    let bars = wheel_polygon_app::plot::profile::spectrum_svg(&a.spectrum.orders, &a.predicted, &a.alarms, bars_w, bars_h).map_err(errs)?;
    #[derive(Serialize)]
    struct Out<'a> {
        diameter_mm: f64,
        spectrum: &'a profile::SpectrumReport,
        predicted: &'a [profile::PredictedOrder],
        alarms: &'a [profile::Alarm],
        exceedances: &'a [profile::Exceedance],
        orders_csv: &'a str,
        polar_svg: String,
        exaggeration: f64,
        line_svg: String,
        spectrum_svg: String,
    }
    to_js(&Out {
        diameter_mm: pf.diameter_mm,
        spectrum: &a.spectrum,
        predicted: &a.predicted,
        alarms: &a.alarms,
        exceedances: &a.exceedances,
        orders_csv: &a.orders_csv,
        polar_svg: polar,
        exaggeration,
        line_svg: line,
        spectrum_svg: bars,
    })
}
