//! The wheelset model's files and editing tables (no solving: the `Wheelset` handle
//! in the full module solves), and the size and decoding checks of every uploaded file.

use super::*;
use wheel_polygon_app::files::JsonFile;
use wheel_polygon_app::model_table::{self, ModelTable};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;

/// Named starting points for the wheelset panel: `{id, name, table}` each.
#[wasm_bindgen(js_name = wheelsetPresets)]
pub fn wheelset_presets() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Preset {
        id: &'static str,
        name: &'static str,
        table: ModelTable,
    }
    let d = WheelsetParameters::default();
    let mut plain = WheelsetParameters { hub_outer_diameter_m: d.axle_outer_diameter_m, ..d }.model();
    plain.name = "Paper's equal-diameter axle, no hub stiffening".into();
    let mut trailer = WheelsetParameters { brake_disc_count: 3, ..d }.model();
    trailer.name = "Trailer axle: default with three 115 kg brake discs".into();
    to_js(&[
        Preset { id: "default", name: "Paper's wheelset, calibrated to 581.6 Hz (default)", table: ModelTable::from_model(&d.model()) },
        Preset { id: "equal-diameter", name: "Paper's equal-diameter axle (no hub stiffening)", table: ModelTable::from_model(&plain) },
        Preset { id: "trailer", name: "Trailer axle with three brake discs", table: ModelTable::from_model(&trailer) },
    ])
}

/// Column headings and units of the editing tables.
#[wasm_bindgen(js_name = modelColumns)]
pub fn model_columns() -> Result<JsValue, JsValue> {
    to_js(&model_table::columns())
}

/// Reads a model file (JSON: its bytes or its text) into the editing table; errors name the field.
#[wasm_bindgen(js_name = modelTableFromJson)]
pub fn model_table_from_json(text: JsValue) -> Result<JsValue, JsValue> {
    let bytes = file_arg(text)?;
    let m = model_table::read_model_file(&bytes).map_err(errs)?;
    to_js(&ModelTable::from_model(&m))
}

/// Throws the module's message when a model file of this many bytes is too large
/// to read (the page checks before reading the file).
#[wasm_bindgen(js_name = checkModelFileSize)]
pub fn check_model_file_size(bytes: f64) -> Result<(), JsValue> {
    wheel_polygon_core::limits::check_model_file_size(bytes).map_err(|e| errs(e.into()))
}

/// Throws the module's message when a profile, fleet or field-records file (CSV)
/// of this many bytes is too large to read. `kind` is `"profile"` (when not
/// given), `"fleet"` or `"records"`: the file's field, which the error carries.
#[wasm_bindgen(js_name = checkTableFileSize)]
pub fn check_table_file_size(bytes: f64, kind: JsValue) -> Result<(), JsValue> {
    let kind = if kind.is_undefined() || kind.is_null() { "profile".to_string() } else { text_arg("kind", kind)? };
    let what = match kind.as_str() {
        "profile" => "the profile",
        "fleet" => "the fleet",
        "records" => "the field records",
        other => {
            return Err(js_error(
                &Error::new("kind", format!("the file kind must be 'profile', 'fleet' or 'records', got '{}'", wheel_polygon_core::limits::clip(other))).into(),
            ))
        }
    };
    wheel_polygon_app::table::check_size(&kind, what, bytes).map_err(|e| errs(e.into()))
}

/// A table file's bytes (a Uint8Array) as text, decoded as the readers decode
/// them (UTF-8 with or without a byte-order mark, UTF-16, Windows-1252), for the
/// page's editable fleet box. `kind` as [`check_table_file_size`]'s.
#[wasm_bindgen(js_name = decodeTableFile)]
pub fn decode_table_file(bytes: JsValue, kind: JsValue) -> Result<String, JsValue> {
    let kind = if kind.is_undefined() || kind.is_null() { "profile".to_string() } else { text_arg("kind", kind)? };
    let bytes = file_arg(bytes)?;
    let (field, what) = match kind.as_str() {
        "fleet" => ("fleet", "fleet"),
        "records" => ("records", "field records"),
        _ => ("profile", "profile"),
    };
    let (text, _) = wheel_polygon_app::table::decode(field, what, &bytes).map_err(errs)?;
    Ok(text.into_owned())
}

/// The editing table as a model file (JSON text, SI units) to save.
#[wasm_bindgen(js_name = modelJsonFromTable)]
pub fn model_json_from_table(table: JsValue) -> Result<String, JsValue> {
    Ok(table_from_js(table)?.to_json())
}
