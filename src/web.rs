//! The wasm-bindgen edge: converts JavaScript values to the core's types and
//! back with serde-wasm-bindgen, and turns every rejected input into a JS
//! `Error` whose message a depot user understands. Nothing here panics on user
//! input: a panic would trap the module and leave the page dead.
//!
//! Errors thrown to JavaScript are `Error` objects with an extra `errors`
//! property: an array of `{kind, field, message}`, one per problem, so a form can
//! mark each bad field, and a `kind` (`bad_input`, `limit_exceeded`, `numerical`,
//! `cancelled`).

use std::collections::BTreeMap;

use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use wheel_polygon_app::calculator::{self, CalculatorInput};
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_app::plot::danger_map;
#[cfg(feature = "extras")]
use wheel_polygon_app::records::RecordInput;

/// A panic is a bug: its message and place go to the console, where a report can
/// quote them (the module traps after it, docs/architecture.md "Errors").
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| web_sys::console::error_1(&JsValue::from_str(&info.to_string()))));
}

fn js_error(e: &Errors) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    if let Ok(list) = to_js(&e.0) {
        let _ = js_sys::Reflect::set(&err, &JsValue::from_str("errors"), &list);
    }
    if let Ok(kind) = to_js(&e.kind()) {
        let _ = js_sys::Reflect::set(&err, &JsValue::from_str("kind"), &kind);
    }
    err.into()
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| {
            js_sys::Error::new(&format!(
                "internal error: result could not be converted: {e}"
            ))
            .into()
        })
}

fn from_js<T: DeserializeOwned>(field: &str, what: &str, value: JsValue) -> Result<T, JsValue> {
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| js_error(&Error::new(field, format!("{what} is not valid: {e}")).into()))
}

/// serde-wasm-bindgen reads only the fields a struct names, so `deny_unknown_fields`
/// does not reach JS objects: check the keys here so a misspelt field is reported,
/// not silently replaced by its default.
#[cfg(feature = "extras")]
fn reject_unknown_keys(value: &JsValue, allowed: &[&str], what: &str) -> Result<(), JsValue> {
    if !value.is_object() || js_sys::Array::is_array(value) {
        return Ok(()); // the deserializer reports the wrong type
    }
    let keys = js_sys::Object::keys(&js_sys::Object::from(value.clone()));
    for k in keys.iter() {
        let k = k.as_string().unwrap_or_default();
        if !allowed.contains(&k.as_str()) {
            return Err(js_error(
                &Error::new(
                    &k,
                    format!(
                        "{what} has an unknown field '{}' (known: {})",
                        wheel_polygon_core::limits::clip(&k),
                        allowed.join(", ")
                    ),
                )
                .into(),
            ));
        }
    }
    Ok(())
}

/// Reads the calculator's form: an object of strings (numbers are accepted and turned to text).
fn form_from_js(value: JsValue) -> Result<BTreeMap<String, String>, JsValue> {
    form_keys_from_js(value, &calculator::FORM_KEYS)
}

/// Reads a page form with these keys; other keys are ignored.
fn form_keys_from_js(value: JsValue, keys: &[&str]) -> Result<BTreeMap<String, String>, JsValue> {
    if !value.is_object() || value.is_null() || js_sys::Array::is_array(&value) {
        return Err(js_error(
            &Error::new("form", "the form must be an object of field names to text").into(),
        ));
    }
    let mut form = BTreeMap::new();
    for &key in keys {
        let v = js_sys::Reflect::get(&value, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
        if v.is_undefined() || v.is_null() {
            continue;
        }
        let text = if let Some(s) = v.as_string() {
            s
        } else if let Some(n) = v.as_f64() {
            // NaN and infinities become text the parser rejects with a message.
            format!("{n}")
        } else {
            return Err(js_error(
                &Error::new(key, format!("{key} must be text or a number")).into(),
            ));
        };
        if text.len() > 10_000 {
            return Err(js_error(
                &Error::new(
                    key,
                    format!("{key} is too long ({} characters)", text.len()),
                )
                .into(),
            ));
        }
        form.insert(key.to_string(), text);
    }
    Ok(form)
}

/// A number as typed, by the rule of every field (`limits::parse_number`: a
/// decimal point or one decimal comma, `0,5`), for the page's own number cells (the
/// wheelset's editing tables); a JS number as it is; NaN for anything else, so the
/// model's checks name the cell.
#[wasm_bindgen(js_name = parseNumber)]
pub fn parse_number(text: JsValue) -> f64 {
    match text.as_string() {
        Some(t) => wheel_polygon_core::limits::parse_number(&t).unwrap_or(f64::NAN),
        None => text.as_f64().unwrap_or(f64::NAN),
    }
}

/// The library version, for the page footer and bug reports.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// The default calculator input (the paper's wheelset at 300 km/h).
#[cfg(feature = "extras")]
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

#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn calculate(input: JsValue) -> Result<JsValue, JsValue> {
    reject_unknown_keys(&input, &calculator::FORM_KEYS, "calculator input")?;
    let input: CalculatorInput = from_js("input", "calculator input", input)?;
    to_js(&calculator::calculate(&input).map_err(|e| js_error(&e))?)
}

/// Runs the calculator on the page's form (an object of strings keyed like the URL query).
#[wasm_bindgen(js_name = calculateForm)]
pub fn calculate_form(form: JsValue) -> Result<JsValue, JsValue> {
    let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(|e| js_error(&e))?;
    to_js(&calculator::calculate(&input).map_err(|e| js_error(&e))?)
}

/// The size `[width_px, height_px]` to draw a chart at in a box `available_px` wide,
/// its height `aspect` × its width: always a size the charts accept.
#[wasm_bindgen(js_name = chartBox)]
pub fn chart_box(available_px: f64, aspect: f64) -> Vec<u32> {
    let (w, h) = wheel_polygon_app::plot::chart_box(available_px, aspect);
    vec![w, h]
}

/// The danger map for the page's form, as an SVG document.
#[wasm_bindgen(js_name = dangerMapSvg)]
pub fn danger_map_svg(form: JsValue, width_px: f64, height_px: f64) -> Result<String, JsValue> {
    let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(|e| js_error(&e))?;
    let px = |field: &str, v: f64| -> Result<u32, JsValue> {
        if v.is_finite() && v >= 0.0 && v <= f64::from(u32::MAX) && v.fract() == 0.0 {
            Ok(v as u32)
        } else {
            Err(js_error(
                &Error::new(
                    field,
                    format!("chart size must be a whole number of pixels, got {v}"),
                )
                .into(),
            ))
        }
    };
    danger_map::danger_map_svg(
        &input,
        px("width_px", width_px)?,
        px("height_px", height_px)?,
    )
    .map_err(|e| js_error(&e))
}

/// The two tables as CSV text: `{critical_speeds_csv, critical_diameters_csv}`.
#[wasm_bindgen(js_name = tablesCsv)]
pub fn tables_csv(form: JsValue) -> Result<JsValue, JsValue> {
    let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(|e| js_error(&e))?;
    let r = calculator::calculate(&input).map_err(|e| js_error(&e))?;
    #[derive(Serialize)]
    struct Csv {
        critical_speeds_csv: String,
        critical_diameters_csv: String,
    }
    to_js(&Csv {
        critical_speeds_csv: r.critical_speeds_csv(),
        critical_diameters_csv: r.critical_diameters_csv(),
    })
}

/// The re-profiling planner's fields (as [`calculator_fields`]).
#[wasm_bindgen(js_name = planFields)]
pub fn plan_fields() -> Result<JsValue, JsValue> {
    to_js(&wheel_polygon_app::turning::fields())
}

fn plan_of(calc_form: JsValue, plan_form: JsValue) -> Result<wheel_polygon_app::turning::PlanReport, JsValue> {
    let calc = CalculatorInput::from_form(&form_from_js(calc_form)?).map_err(|e| js_error(&e))?;
    let plan = form_keys_from_js(plan_form, &wheel_polygon_app::turning::FORM_KEYS)?;
    let input = wheel_polygon_app::turning::PlanInput::from_forms(&calc, &plan).map_err(|e| js_error(&e))?;
    wheel_polygon_app::turning::plan(&input).map_err(|e| js_error(&e))
}

/// The re-profiling plan for the calculator's wheel (its form) and the planner's
/// form: `{candidates, recommended, input, csv}`.
#[wasm_bindgen(js_name = planTurning)]
pub fn plan_turning(calc_form: JsValue, plan_form: JsValue) -> Result<JsValue, JsValue> {
    let r = plan_of(calc_form, plan_form)?;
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
pub fn turning_svg(calc_form: JsValue, plan_form: JsValue, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    let r = plan_of(calc_form, plan_form)?;
    wheel_polygon_app::plot::turning::turning_svg(&r, width_px, height_px).map_err(|e| js_error(&e))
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
#[cfg(feature = "extras")]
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

// ---- Wheelset rotor model ------------------------------------------------

use wheel_polygon_app::model_table::{self, ModelTable};
use wheel_polygon_app::wheelset as modes_report;
use wheel_polygon_app::plot::{axle, campbell as campbell_plot, mode_shape};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::rotor::RotorModel;

/// A text argument from JavaScript. wasm-bindgen's own `&str` conversion misbehaves
/// on non-strings (it can corrupt the module's heap), so text arrives as a JsValue.
fn text_arg(field: &str, value: JsValue) -> Result<String, JsValue> {
    let what = if field == "text" { "the file's text".to_string() } else { field.replace('_', " ") };
    value.as_string().ok_or_else(|| js_error(&Error::new(field, format!("{what} must be text (a string)")).into()))
}

/// A file's content from JavaScript: its bytes (a Uint8Array or ArrayBuffer, as
/// `new Uint8Array(await file.arrayBuffer())` gives them, so the reader decodes
/// UTF-16 and Windows-1252 itself) or its text (a string, read as UTF-8).
fn file_arg(value: JsValue) -> Result<Vec<u8>, JsValue> {
    if let Some(t) = value.as_string() {
        return Ok(t.into_bytes());
    }
    if value.is_instance_of::<js_sys::Uint8Array>() {
        return Ok(js_sys::Uint8Array::from(value).to_vec());
    }
    if value.is_instance_of::<js_sys::ArrayBuffer>() {
        return Ok(js_sys::Uint8Array::new(&value).to_vec());
    }
    Err(js_error(&Error::new("text", "the file must be given as its bytes (a Uint8Array) or its text (a string)").into()))
}

/// A list of numbers from JavaScript (an Array or Float64Array), at most `max` long.
fn numbers_arg(field: &str, value: JsValue, max: usize) -> Result<Vec<f64>, JsValue> {
    let bad = |m: String| js_error(&Error::new(field, m).into());
    let len = js_sys::Reflect::get(&value, &JsValue::from_str("length")).ok().and_then(|l| l.as_f64());
    match len {
        Some(n) if value.is_object() && n <= max as f64 => {}
        Some(n) if value.is_object() => return Err(bad(format!("{} has {n} entries; at most {max} are allowed", field.replace('_', " ")))),
        _ => return Err(bad(format!("{} must be a list of numbers", field.replace('_', " ")))),
    }
    from_js(field, &field.replace('_', " "), value)
}

fn errs(e: Errors) -> JsValue {
    js_error(&e)
}

fn table_from_js(value: JsValue) -> Result<RotorModel, JsValue> {
    let t: ModelTable = from_js("model", "wheelset table", value)?;
    t.to_model().map_err(errs)
}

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

/// The axle drawn to scale, as SVG.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = axleSvg)]
pub fn axle_svg(table: JsValue, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    axle::axle_svg(&table_from_js(table)?, width_px, height_px).map_err(errs)
}

/// Modes at a train speed and wheel diameter (`speed_kmh` 0 for standstill), with
/// shapes; `standstill_names` names each mode after the standstill mode it grows
/// out of (costs a few more solves).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = wheelsetModes)]
pub fn wheelset_modes(table: JsValue, speed_kmh: f64, diameter_mm: f64, count: u32, standstill_names: bool) -> Result<JsValue, JsValue> {
    let m = table_from_js(table)?;
    // At a train speed the wheelset is on its track (app::wheelset::modes_on_track).
    if speed_kmh == 0.0 {
        to_js(&modes_report::modes(&m, 0.0, count as usize, true, standstill_names).map_err(errs)?)
    } else {
        to_js(&modes_report::modes_on_track(&m, speed_kmh, diameter_mm, count as usize, true, standstill_names).map_err(errs)?)
    }
}

/// A wheelset model held in the module: the table is parsed, validated and
/// assembled once per edit, then its drawing, modes, mode shapes and Campbell
/// diagram reuse it (call `free()` when replaced).
#[wasm_bindgen(js_name = Wheelset)]
pub struct WheelsetHandle {
    inner: modes_report::Wheelset,
    /// The last `modes()` and `campbell()` results, which `modeShapeSvg` and
    /// `campbellSvg` draw (the module keeps them rather than reading them back from
    /// JavaScript: a reader of each report would cost the page's module ≈ 11 KB).
    last_modes: std::cell::RefCell<Option<modes_report::ModesReport>>,
    last_campbell: std::cell::RefCell<Option<modes_report::TrainCampbell>>,
}

#[wasm_bindgen(js_class = Wheelset)]
impl WheelsetHandle {
    /// From the editing table; errors name the table cell (`disks[0].node`).
    #[wasm_bindgen(constructor)]
    pub fn new(table: JsValue) -> Result<WheelsetHandle, JsValue> {
        Ok(WheelsetHandle { inner: modes_report::Wheelset::new(table_from_js(table)?).map_err(errs)?, last_modes: Default::default(), last_campbell: Default::default() })
    }

    /// The axle drawn to scale, as SVG.
    #[wasm_bindgen(js_name = axleSvg)]
    pub fn axle_svg(&self, width_px: u32, height_px: u32) -> Result<String, JsValue> {
        axle::axle_svg(self.inner.model(), width_px, height_px).map_err(errs)
    }

    /// Modes at a train speed (0 for standstill) and wheel diameter, with shapes;
    /// the constant-frequency mode has `constant_frequency: true`.
    pub fn modes(&self, speed_kmh: f64, diameter_mm: f64, count: u32, standstill_names: bool) -> Result<JsValue, JsValue> {
        // At a train speed the wheelset is on its track (app::wheelset::modes_on_track).
        let r = if speed_kmh == 0.0 {
            self.inner.modes(0.0, count as usize, true, standstill_names).map_err(errs)?
        } else {
            self.inner.modes_on_track(speed_kmh, diameter_mm, count as usize, true, standstill_names).map_err(errs)?
        };
        let out = to_js(&r);
        *self.last_modes.borrow_mut() = Some(r);
        out
    }

    /// The shape of mode `index` (0 for the first row) of the last `modes()` as SVG.
    #[wasm_bindgen(js_name = modeShapeSvg)]
    pub fn mode_shape_svg(&self, index: u32, width_px: u32, height_px: u32) -> Result<String, JsValue> {
        let last = self.last_modes.borrow();
        let rows = last.as_ref().map(|r| r.modes.as_slice()).unwrap_or(&[]);
        let row = rows.get(index as usize).ok_or_else(|| {
            js_error(&Error::new("index", format!("mode index must be below the {} modes of the last modes() call, got {index}", rows.len())).into())
        })?;
        mode_shape::mode_shape_svg(row, &self.inner.disk_positions_m(), width_px, height_px).map_err(errs)
    }

    /// Campbell diagram at train speeds with the constant-frequency mode's crossings.
    #[allow(clippy::too_many_arguments)]
    pub fn campbell(&self, diameter_mm: f64, speed_min_kmh: f64, speed_max_kmh: f64, count_speeds: u32, mode_count: u32, order_min: u32, order_max: u32) -> Result<JsValue, JsValue> {
        let speeds = modes_report::sweep("speeds_kmh", speed_min_kmh, speed_max_kmh, count_speeds as usize, wheel_polygon_core::rotor::modal::MAX_CAMPBELL_SPEEDS).map_err(errs)?;
        let c = self
            .inner
            .train_campbell(diameter_mm, &speeds, mode_count as usize, (order_min, order_max), modes_report::CONSTANT_FREQUENCY_MODE)
            .map_err(errs)?;
        let out = to_js(&c);
        *self.last_campbell.borrow_mut() = Some(c);
        out
    }

    /// The last `campbell()` diagram as SVG.
    #[wasm_bindgen(js_name = campbellSvg)]
    pub fn campbell_svg(&self, width_px: u32, height_px: u32) -> Result<String, JsValue> {
        let last = self.last_campbell.borrow();
        let c = last.as_ref().ok_or_else(|| js_error(&Error::new("campbell", "call campbell() before campbellSvg()").into()))?;
        campbell_plot::campbell_svg(c, width_px, height_px).map_err(errs)
    }

    /// Everything the page's wheelset panel shows for `view` (the calculator's
    /// `speed_kmh`, `diameter_mm`, `speed_min_kmh`, `speed_max_kmh`, `order_min`,
    /// `order_max`, and each chart's width: `axle_width_px`, `shape_width_px`,
    /// `campbell_width_px`): `{axleSvg, modes, shapeSvgs, campbell, campbellSvg}`.
    pub fn panel(&self, view: JsValue) -> Result<JsValue, JsValue> {
        let view: modes_report::PanelView = from_js("view", "wheelset panel view", view)?;
        // The widths are checked before any work, each named as the view names it.
        for (k, v) in [("axle_width_px", view.axle_width_px), ("shape_width_px", view.shape_width_px), ("campbell_width_px", view.campbell_width_px)] {
            wheel_polygon_app::plot::check_size(v, wheel_polygon_app::plot::MIN_SIDE_PX).map_err(|e| js_error(&Error { field: k.to_string(), ..e }.into()))?;
        }
        let p = self.inner.panel(&view).map_err(errs)?;
        let axle_svg = axle::axle_svg(self.inner.model(), view.axle_width_px, modes_report::PANEL_AXLE_HEIGHT_PX).map_err(errs)?;
        let disks = self.inner.disk_positions_m();
        let shape_h = wheel_polygon_app::plot::chart_box(view.shape_width_px as f64, modes_report::PANEL_SHAPE_ASPECT).1;
        let shape_svgs = p
            .modes
            .modes
            .iter()
            .map(|m| mode_shape::mode_shape_svg(m, &disks, view.shape_width_px, shape_h))
            .collect::<Result<Vec<String>, Errors>>()
            .map_err(errs)?;
        let campbell_h = wheel_polygon_app::plot::chart_box(view.campbell_width_px as f64, modes_report::PANEL_CAMPBELL_ASPECT).1;
        let campbell_svg = campbell_plot::campbell_svg(&p.campbell, view.campbell_width_px, campbell_h).map_err(errs)?;
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct Out<'a> {
            axle_svg: String,
            modes: &'a modes_report::ModesReport,
            shape_svgs: Vec<String>,
            campbell: &'a modes_report::TrainCampbell,
            campbell_svg: String,
        }
        to_js(&Out { axle_svg, modes: &p.modes, shape_svgs, campbell: &p.campbell, campbell_svg })
    }

    /// The model file (JSON text, SI units) to save.
    #[wasm_bindgen(js_name = modelJson)]
    pub fn model_json(&self) -> String {
        self.inner.model().to_json()
    }

    /// Standstill frequency of the constant-frequency mode, Hz.
    #[wasm_bindgen(js_name = constantFrequencyHz)]
    pub fn constant_frequency_hz(&self) -> Result<f64, JsValue> {
        self.inner.constant_frequency_hz().map_err(errs)
    }
}

/// Campbell diagram over `count_speeds` speeds from `speed_min_kmh` to
/// `speed_max_kmh` at `diameter_mm`, with the crossings of the mode labelled
/// `track_label` with the orders `order_min` … `order_max`.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = wheelsetCampbell)]
#[allow(clippy::too_many_arguments)]
pub fn wheelset_campbell(
    table: JsValue,
    diameter_mm: f64,
    speed_min_kmh: f64,
    speed_max_kmh: f64,
    count_speeds: u32,
    mode_count: u32,
    order_min: u32,
    order_max: u32,
    track_label: JsValue,
) -> Result<JsValue, JsValue> {
    let track_label = &text_arg("track_label", track_label)?;
    let m = table_from_js(table)?;
    let speeds = modes_report::sweep("speeds_kmh", speed_min_kmh, speed_max_kmh, count_speeds as usize, wheel_polygon_core::rotor::modal::MAX_CAMPBELL_SPEEDS)
        .map_err(errs)?;
    let track = wheel_polygon_core::rotor::calibration::parse_mode(track_label).map_err(|e| errs(e.at("track_label")))?;
    let c = modes_report::train_campbell(&m, diameter_mm, &speeds, mode_count as usize, (order_min, order_max), track)
        .map_err(errs)?;
    to_js(&c)
}

// ---- Measured out-of-roundness and the fleet table --------------------------

use wheel_polygon_app::fleet;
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
    let text = file_arg(text)?;
    let keys = [profile::FORM_DIAMETER, profile::FORM_MAX_ORDER, profile::FORM_ALARMS];
    let pf = profile::ProfileForm::read(&form_keys_from_js(profile_form, &keys)?).map_err(errs)?;
    measured_out(&text, &pf, form, width_px)
}

/// [`measured_wheel`] with the diameter, highest order and alarms as separate
/// arguments (numbers or text), as the module has always taken them.
#[cfg(feature = "extras")]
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
    measured_out(&text, &pf, form, width_px)
}

fn measured_out(text: &[u8], pf: &profile::ProfileForm, form: JsValue, width_px: u32) -> Result<JsValue, JsValue> {
    let input = CalculatorInput::from_form(&form_from_js(form)?).map_err(errs)?;
    let a = profile::analyse(text, pf, &input).map_err(errs)?;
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
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = fleetTable)]
pub fn fleet_table(text: JsValue, frequency_hz: f64) -> Result<JsValue, JsValue> {
    let text = &file_arg(text)?;
    let wheels = fleet::parse_csv(text).map_err(errs)?;
    to_js(&fleet::fleet(&wheels, frequency_hz).map_err(errs)?)
}

/// The fleet table as CSV text for export.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = fleetCsv)]
pub fn fleet_csv(text: JsValue, frequency_hz: f64) -> Result<String, JsValue> {
    let text = &file_arg(text)?;
    let wheels = fleet::parse_csv(text).map_err(errs)?;
    Ok(fleet::fleet(&wheels, frequency_hz).map_err(errs)?.to_csv())
}

// ---- Transient run and wear (the wear worker calls these; charts on the main thread) ----

use wheel_polygon_app::plot::wear as wear_plot;
use wheel_polygon_core::wear;
use wheel_polygon_app::wear as app_wear;

/// The defaults of a wear mode ("paper" or "feedback"), to fill the page's form.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = wearDefaults)]
pub fn wear_defaults(mode: JsValue) -> Result<JsValue, JsValue> {
    let mode = &text_arg("mode", mode)?;
    match mode.as_str() {
        "paper" => to_js(&app_wear::WearInput::paper()),
        "feedback" => to_js(&app_wear::WearInput::feedback()),
        other => Err(js_error(&Error::new("mode", format!("the wear mode must be 'paper' or 'feedback', got '{}'", wheel_polygon_core::limits::clip(other))).into())),
    }
}

#[cfg(feature = "extras")]
fn wear_input_from_js(input: JsValue) -> Result<app_wear::WearInput, JsValue> {
    reject_unknown_keys(
        &input,
        &["mode", "engine", "law", "simulation", "bins", "distance_km", "revolutions", "step_km", "settle_revolutions", "initial_roughness_db", "max_order", "dominant_min_order"],
        "the wear input",
    )?;
    from_js("wear", "wear input", input)
}

/// One wear prediction on the wheelset table's model. `progress(fraction)` is
/// called as the run advances (a Web Worker posts it to the page).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = wearPredict)]
pub fn wear_predict(table: JsValue, input: JsValue, progress: &js_sys::Function) -> Result<JsValue, JsValue> {
    let m = table_from_js(table)?;
    let w = wear_input_from_js(input)?;
    let r = app_wear::predict_with_progress(&m, &w, &mut |f| {
        let _ = progress.call1(&JsValue::NULL, &JsValue::from_f64(f));
        true
    })
    .map_err(errs)?;
    to_js(&r)
}

/// The wheel–track run at one speed: named peaks, the first wheel's vertical
/// displacement spectrum and the histories as CSV.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = transientRun)]
pub fn transient_run(table: JsValue, input: JsValue) -> Result<JsValue, JsValue> {
    let m = table_from_js(table)?;
    reject_unknown_keys(
        &input,
        &["speed_kmh", "diameter_mm", "duration_s", "time_step_s", "eccentricity_m", "wheel_load_n", "traction_creepage", "roughness_level_db", "roughness_max_order", "rail_roughness_db", "seed", "creep", "start", "coordinates"],
        "the simulation input",
    )?;
    let s: wheel_polygon_app::transient::SimulationInput = from_js("simulation", "simulation input", input)?;
    to_js(&wheel_polygon_app::transient::transient_report(&m, &s).map_err(errs)?)
}

/// A speed sweep run one speed per `step()`, so the worker can report progress
/// and the page can cancel between speeds.
#[wasm_bindgen]
pub struct WearSweep {
    inner: app_wear::Sweep,
}

#[wasm_bindgen]
impl WearSweep {
    /// `speeds_kmh` is an array of speeds; `input` a wear input (its speed is replaced).
    #[cfg(feature = "extras")]
    #[wasm_bindgen(constructor)]
    pub fn new(table: JsValue, input: JsValue, speeds_kmh: JsValue) -> Result<WearSweep, JsValue> {
    let speeds_kmh = numbers_arg("speeds_kmh", speeds_kmh, app_wear::MAX_SWEEP_SPEEDS)?;
        let m = table_from_js(table)?;
        let w = wear_input_from_js(input)?;
        let inner = app_wear::Sweep::new(&m, &app_wear::SweepInput { speeds_kmh, wear: w }).map_err(errs)?;
        Ok(WearSweep { inner })
    }

    /// Computes the next speed; false once all are done.
    pub fn step(&mut self) -> Result<bool, JsValue> {
        self.inner.step().map_err(errs)
    }

    pub fn done(&self) -> usize {
        self.inner.done()
    }

    pub fn len(&self) -> usize {
        self.inner.len()
    }

    pub fn report(&self) -> Result<JsValue, JsValue> {
        to_js(self.inner.report())
    }
}

/// Speeds from text "START:STOP:COUNT" or the page's from/to/step in km/h.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = sweepSpeeds)]
pub fn sweep_speeds(from_kmh: f64, to_kmh: f64, step_kmh: f64) -> Result<Vec<f64>, JsValue> {
    app_wear::speeds_by_step(from_kmh, to_kmh, step_kmh).map_err(errs)
}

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

/// The standstill frequency of the model's mode with this label, Hz.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = modelModeFrequency)]
pub fn model_mode_frequency(table: JsValue, label: JsValue) -> Result<f64, JsValue> {
    let label = &text_arg("label", label)?;
    wheel_polygon_core::rotor::calibration::mode_frequency(&table_from_js(table)?, label).map_err(errs)
}

/// Kalker creep from Hertz (equations 7–8) for the paper's wheel profile on a
/// 300 mm rail crown at this wheel diameter and load; a and b then follow the
/// current normal force. The page puts it in `simulation.creep`.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = hertzCreep)]
pub fn hertz_creep(diameter_mm: f64, wheel_load_n: f64) -> Result<JsValue, JsValue> {
    wheel_polygon_core::limits::DIAMETER_MM.check("diameter_mm", diameter_mm).map_err(|e| errs(e.into()))?;
    to_js(&wheel_polygon_core::wheel_rail::contact::CreepLaw::hertz_default(diameter_mm * 0.5e-3, wheel_load_n).map_err(errs)?)
}

// ---- The predicted-polygons form (app::polygons) ----

use wheel_polygon_app::polygons;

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

fn wear_form_from_js(form: JsValue, diameter_mm: f64) -> Result<polygons::WearForm, JsValue> {
    let map = form_keys_from_js(form, &polygons::keys())?;
    polygons::WearForm::read(&map, diameter_mm).map_err(errs)
}

/// The polygons at the form's speeds (`form`: the predicted-polygons form's text
/// by key) on the wheelset table's model, one speed per `step(progress)`.
#[wasm_bindgen]
pub struct PolygonsJob {
    inner: polygons::Polygons,
}

#[wasm_bindgen]
impl PolygonsJob {
    #[wasm_bindgen(constructor)]
    pub fn new(table: JsValue, form: JsValue, diameter_mm: f64) -> Result<PolygonsJob, JsValue> {
        let read = wear_form_from_js(form, diameter_mm)?;
        let m = table_from_js(table)?;
        Ok(PolygonsJob { inner: polygons::Polygons::new(&m, read).map_err(errs)? })
    }

    /// Computes the next speed; `progress(fraction of the whole job)` is called as
    /// it advances. False once all are done.
    pub fn step(&mut self, progress: &js_sys::Function) -> Result<bool, JsValue> {
        self.inner
            .step(&mut |f| {
                let _ = progress.call1(&JsValue::NULL, &JsValue::from_f64(f));
                true
            })
            .map_err(errs)
    }

    /// The speed the next step computes, km/h (undefined when done).
    #[wasm_bindgen(js_name = nextSpeedKmh)]
    pub fn next_speed_kmh(&self) -> Option<f64> {
        self.inner.next_speed_kmh()
    }

    pub fn done(&self) -> usize {
        self.inner.done()
    }

    pub fn len(&self) -> usize {
        self.inner.len()
    }

    /// `{reports, runs, rows, exaggeration, summary}`.
    pub fn report(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.report().map_err(errs)?)
    }
}

#[wasm_bindgen(js_class = WearSweep)]
impl WearSweep {
    /// The sweep of the predicted-polygons form (its from, to and step fields).
    #[wasm_bindgen(js_name = fromForm)]
    pub fn from_form(table: JsValue, form: JsValue, diameter_mm: f64) -> Result<WearSweep, JsValue> {
        let map = form_keys_from_js(form, &polygons::keys())?;
        let input = polygons::sweep_input(&map, diameter_mm).map_err(errs)?;
        let m = table_from_js(table)?;
        Ok(WearSweep { inner: app_wear::Sweep::new(&m, &input).map_err(errs)? })
    }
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

// ---- The wheelsets on the paper's flexible track (app::track; the page's Track section) ----

use wheel_polygon_app::track as app_track;
use wheel_polygon_app::track_panel;
use wheel_polygon_app::files::JsonFile;

fn track_from_js(track_json: JsValue) -> Result<wheel_polygon_core::track::TrackModel, JsValue> {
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

fn track_form_from_js(form: JsValue, speed_kmh: Option<f64>, diameter_mm: Option<f64>) -> Result<app_track::CoupledModesInput, JsValue> {
    let map = form_keys_from_js(form, &track_panel::FORM_KEYS)?;
    track_panel::read_form(&map, speed_kmh, diameter_mm).map_err(errs)
}

/// Checks the Track section's form (the calculator's speed and diameter beside it)
/// without solving, so the page marks a bad field before starting the Worker.
#[wasm_bindgen(js_name = checkTrackForm)]
pub fn check_track_form(form: JsValue, speed_kmh: Option<f64>, diameter_mm: Option<f64>) -> Result<(), JsValue> {
    track_form_from_js(form, speed_kmh, diameter_mm).map(drop)
}

/// The coupled modes of the wheelset table's model on the track (its JSON text) for
/// `input` (`{case, speed_kmh, speed_rad_s, diameter_mm, count, around_hz, shapes}`,
/// all optional), as the command line's `coupled-modes` prints them.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = coupledModes)]
pub fn coupled_modes(table: JsValue, track_json: JsValue, input: JsValue) -> Result<JsValue, JsValue> {
    reject_unknown_keys(&input, &["case", "speed_kmh", "speed_rad_s", "diameter_mm", "count", "around_hz", "shapes"], "the coupled-modes input")?;
    let input: app_track::CoupledModesInput = from_js("input", "coupled-modes input", input)?;
    let m = table_from_js(table)?;
    let t = track_from_js(track_json)?;
    to_js(&app_track::coupled_modes(&m, &t, &input).map_err(errs)?)
}

/// The Track section's job: the coupled modes for its form (the calculator's
/// `speed_kmh` and `diameter_mm` beside it), with every mode's shape drawn for a box
/// `shape_width_px` wide: `{report, shapeSvgs, solveMs}` (the report without the
/// shapes themselves).
#[wasm_bindgen(js_name = coupledPanel)]
pub fn coupled_panel(table: JsValue, track_json: JsValue, form: JsValue, speed_kmh: Option<f64>, diameter_mm: Option<f64>, shape_width_px: f64) -> Result<JsValue, JsValue> {
    let input = track_form_from_js(form, speed_kmh, diameter_mm)?;
    let m = table_from_js(table)?;
    let t = track_from_js(track_json)?;
    let (w, h) = wheel_polygon_app::plot::chart_box(shape_width_px, track_panel::SHAPE_ASPECT);
    let t0 = js_sys::Date::now();
    let mut report = app_track::coupled_modes(&m, &t, &input).map_err(errs)?;
    let solve_ms = js_sys::Date::now() - t0;
    let geometry = track_panel::ShapeGeometry::new(m.node_positions_m(), &report);
    let mut shape_svgs = Vec::with_capacity(report.modes.len());
    for row in &report.modes {
        shape_svgs.push(wheel_polygon_app::plot::coupled_shape::coupled_shape_svg(row, &geometry, w, h).map_err(errs)?);
    }
    for row in &mut report.modes {
        row.shape = None;
    }
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Out {
        report: app_track::CoupledModesReport,
        shape_svgs: Vec<String>,
        solve_ms: f64,
    }
    to_js(&Out { report, shape_svgs, solve_ms })
}

/// The paper's Table 3 beside the product's four cases for the wheelset table's
/// model on the track (its JSON text).
#[wasm_bindgen(js_name = table3)]
pub fn table3(table: JsValue, track_json: JsValue) -> Result<JsValue, JsValue> {
    let m = table_from_js(table)?;
    let t = track_from_js(track_json)?;
    to_js(&app_track::table3(&m, &t).map_err(errs)?)
}
