//! The predicted-polygons panel on the page's main thread: its form and check, and the
//! charts and CSV of the results its Worker sends back (the jobs are in `wear_jobs`).

use super::*;
use wheel_polygon_app::measured as profile;
use wheel_polygon_app::plot::wear as wear_plot;
use wheel_polygon_app::polygons;
use wheel_polygon_app::wear as app_wear;
use wheel_polygon_core::wear;

/// The worn wheel as a polar plot; `exaggeration` 0 chooses one. Returns
/// `{svg, exaggeration}` so several wheels can share one factor.
#[wasm_bindgen(js_name = wearPolarSvg)]
pub fn wear_polar_svg(profile_um: JsValue, diameter_mm: f64, exaggeration: f64, title: JsValue, width_px: u32) -> Result<JsValue, JsValue> {
    let title = &text_arg("title", title)?;
    let profile_um = numbers_arg("profile_um", profile_um, wear::MAX_BINS)?;
    let k = if exaggeration == 0.0 { None } else { Some(exaggeration) };
    let (svg, k) = wheel_polygon_app::plot::profile::polar_svg_titled(&profile_um, diameter_mm, k, &wheel_polygon_core::limits::clip(title), width_px).map_err(errs)?;
    #[derive(Serialize)]
    struct Out {
        svg: String,
        exaggeration: f64,
        exaggeration_text: String,
    }
    to_js(&Out { svg, exaggeration: k, exaggeration_text: wheel_polygon_app::plot::profile::exaggeration_text(k) })
}

/// A prediction's order spectrum (its `orders` and `dominant_order`).
#[wasm_bindgen(js_name = wearOrdersSvg)]
pub fn wear_orders_svg(orders: JsValue, dominant_order: u32, caption: JsValue, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    let caption = &text_arg("caption", caption)?;
    let o: Vec<profile::OrderLevel> = from_js("orders", "order spectrum", orders)?;
    wear_plot::orders_svg(&o, dominant_order, &wheel_polygon_core::limits::clip(caption), width_px, height_px).map_err(errs)
}

/// The sweep's heat map with v_N = π D f1 / N drawn on it.
#[wasm_bindgen(js_name = wearSweepSvg)]
pub fn wear_sweep_svg(sweep: JsValue, f1_hz: f64, min_order: u32, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    let r: app_wear::SweepReport = from_js("sweep", "speed sweep", sweep)?;
    wear_plot::sweep_map_svg(&r, f1_hz, min_order, width_px, height_px).map_err(errs)
}

/// Displacement spectra (the `spectrum` of several `transientRun` results).
#[wasm_bindgen(js_name = displacementSpectraSvg)]
pub fn displacement_spectra_svg(lines: JsValue, max_frequency_hz: f64, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    let l: Vec<wheel_polygon_app::transient::SpectrumLine> = from_js("spectra", "spectra", lines)?;
    wear_plot::spectra_svg(&l, max_frequency_hz, width_px, height_px).map_err(errs)
}

/// Predicted profiles as CSV: angle and each prediction's deviation in µm.
#[wasm_bindgen(js_name = wearProfilesCsv)]
pub fn wear_profiles_csv(reports: JsValue) -> Result<String, JsValue> {
    let r: Vec<app_wear::WearReport> = from_js("reports", "wear predictions", reports)?;
    app_wear::profiles_csv(&r).map_err(errs)
}

/// The sweep as CSV: speed, dominant order and amplitude, every order's amplitude.
#[wasm_bindgen(js_name = wearSweepCsv)]
pub fn wear_sweep_csv(sweep: JsValue) -> Result<String, JsValue> {
    let r: app_wear::SweepReport = from_js("sweep", "speed sweep", sweep)?;
    Ok(app_wear::sweep_csv(&r))
}

fn wear_mode_arg(mode: JsValue) -> Result<wear::Evolution, JsValue> {
    match text_arg("mode", mode)?.as_str() {
        "paper" => Ok(wear::Evolution::Paper),
        "feedback" => Ok(wear::Evolution::Feedback),
        other => Err(js_error(&Error::new("wear_mode", format!("the wear mode must be 'paper' or 'feedback', got '{}'", wheel_polygon_core::limits::clip(other))).into())),
    }
}

/// The predicted-polygons form's fields with this mode's (`paper` or `feedback`) defaults.
#[wasm_bindgen(js_name = wearFields)]
pub fn wear_fields(mode: JsValue) -> Result<JsValue, JsValue> {
    to_js(&polygons::fields(wear_mode_arg(mode)?))
}

pub(super) fn wear_form_from_js(form: JsValue, diameter_mm: f64) -> Result<polygons::WearForm, JsValue> {
    let map = form_keys_from_js(form, &polygons::keys())?;
    polygons::WearForm::read(&map, diameter_mm).map_err(errs)
}

/// Checks the predicted-polygons form without running it (the page calls this
/// before starting a worker, so a bad field is marked at once).
#[wasm_bindgen(js_name = checkWearForm)]
pub fn check_wear_form(form: JsValue, diameter_mm: f64, sweep: bool) -> Result<(), JsValue> {
    if sweep {
        let map = form_keys_from_js(form, &polygons::keys())?;
        polygons::sweep_input(&map, diameter_mm).map_err(errs)?;
    } else {
        wear_form_from_js(form, diameter_mm)?;
    }
    Ok(())
}
