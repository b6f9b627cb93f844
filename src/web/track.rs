//! The Track section on the page's main thread: the track file, the form and its check
//! (the coupled solve runs in its Worker: `track_jobs`).

use super::*;
use wheel_polygon_app::files::JsonFile;
use wheel_polygon_app::track as app_track;
use wheel_polygon_app::track_panel;

pub(super) fn track_from_js(track_json: JsValue) -> Result<wheel_polygon_core::track::TrackModel, JsValue> {
    let bytes = file_arg(track_json).map_err(|_| js_error(&Error::new("track", "the track must be given as its JSON text or bytes").into()))?;
    app_track::read_track_file(&bytes).map_err(errs)
}

/// The paper's section 5 track (60 kg rails on fasteners every 625 mm, a bogie of
/// two wheelsets 2.5 m apart) as a track file (JSON text, SI units).
#[wasm_bindgen(js_name = defaultTrackJson)]
pub fn default_track_json() -> String {
    wheel_polygon_core::track::TrackModel::default().to_json()
}

/// Reads a track file (its bytes or text), checks it and gives it back as the
/// module writes it; errors name the file's fields (`track.fastener.width_m` …).
#[wasm_bindgen(js_name = trackJsonFromFile)]
pub fn track_json_from_file(file: JsValue) -> Result<String, JsValue> {
    wheel_polygon_core::limits::check_model_file_size(js_sys::Reflect::get(&file, &JsValue::from_str("length")).ok().and_then(|l| l.as_f64()).unwrap_or(0.0)).map_err(|e| errs(e.into()))?;
    Ok(track_from_js(file)?.to_json())
}

/// The Track section's fields (`track_case`, `track_rotation`, `track_speed_rad_s`, `track_count`).
#[wasm_bindgen(js_name = trackFields)]
pub fn track_fields() -> Result<JsValue, JsValue> {
    to_js(&track_panel::fields())
}

/// The receptance form's fields (`track_receptance_position`, `track_receptance_hz`).
#[wasm_bindgen(js_name = receptanceFields)]
pub fn receptance_fields() -> Result<JsValue, JsValue> {
    to_js(&track_panel::receptance_fields())
}

pub(super) fn track_form_from_js(form: JsValue, speed_kmh: Option<f64>, diameter_mm: Option<f64>) -> Result<app_track::CoupledModesInput, JsValue> {
    let map = form_keys_from_js(form, &track_panel::FORM_KEYS)?;
    track_panel::read_form(&map, speed_kmh, diameter_mm).map_err(errs)
}

/// Checks the Track section's form (the calculator's speed and diameter beside it)
/// without solving, so the page marks a bad field before starting the Worker.
#[wasm_bindgen(js_name = checkTrackForm)]
pub fn check_track_form(form: JsValue, speed_kmh: Option<f64>, diameter_mm: Option<f64>) -> Result<(), JsValue> {
    track_form_from_js(form, speed_kmh, diameter_mm).map(drop)
}
