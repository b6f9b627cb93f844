//! The wasm-bindgen edge: converts JavaScript values to the core's types and
//! back with serde-wasm-bindgen, and turns every rejected input into a JS
//! `Error` whose message a depot user understands. Nothing here panics on user
//! input: a panic would trap the module and leave the page dead.
//!
//! Errors thrown to JavaScript are `Error` objects with an extra `errors`
//! property: an array of `{kind, field, message}`, one per problem, so a form can
//! mark each bad field, and a `kind` (`bad_input`, `limit_exceeded`, `numerical`,
//! `cancelled`).

//!
//! One file per panel or handle. The page's main thread loads the module built
//! without the `full` feature (`wasm-pack build --release`: the calculator, the
//! measured wheel, the fleet, the planner, every form's check and every chart of a
//! Worker's result); the Workers and embedding pages load the one built with it
//! (`wheel_polygon_full.js`), which adds the solving handles and jobs (`wheelset`,
//! `wear_jobs`, `track_jobs`) and the one-call forms of the API.

use std::collections::BTreeMap;

use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use wheel_polygon_app::model_table::ModelTable;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::rotor::RotorModel;

mod calculator;
mod fleet;
mod measured;
mod model;
mod track;
mod wear;
#[cfg(feature = "full")]
mod track_jobs;
#[cfg(feature = "full")]
mod wear_jobs;
#[cfg(feature = "full")]
mod wheelset;

// The browser tests (src/browser_tests.rs) call every export as `web::name`.
#[cfg(test)]
pub(crate) use {calculator::*, fleet::*, measured::*, model::*, track::*, wear::*};
#[cfg(all(test, feature = "full"))]
pub(crate) use {track_jobs::*, wear_jobs::*, wheelset::*};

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

/// The keys an input object of type `T` may carry: those of `T`'s default written
/// out, so the type is the one list of its fields.
#[cfg(feature = "full")]
fn keys_of<T: Serialize + Default>() -> Vec<String> {
    match serde_json::to_value(T::default()) {
        Ok(serde_json::Value::Object(m)) => m.into_iter().map(|(k, _)| k).collect(),
        _ => Vec::new(),
    }
}

/// Reads a JS object as `T`, each key checked against [`keys_of`] first (the
/// error names the misspelt field).
#[cfg(feature = "full")]
fn strict_from_js<T: Serialize + Default + DeserializeOwned>(field: &str, what: &str, value: JsValue) -> Result<T, JsValue> {
    let keys = keys_of::<T>();
    reject_unknown_keys(&value, &keys.iter().map(String::as_str).collect::<Vec<_>>(), &format!("the {what}"))?;
    from_js(field, what, value)
}

/// serde-wasm-bindgen reads only the fields a struct names, so `deny_unknown_fields`
/// does not reach JS objects: check the keys here so a misspelt field is reported,
/// not silently replaced by its default.
#[cfg(feature = "full")]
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
    form_keys_from_js(value, &wheel_polygon_app::calculator::FORM_KEYS)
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

/// The size `[width_px, height_px]` to draw a chart at in a box `available_px` wide,
/// its height `aspect` × its width: always a size the charts accept.
#[wasm_bindgen(js_name = chartBox)]
pub fn chart_box(available_px: f64, aspect: f64) -> Vec<u32> {
    let (w, h) = wheel_polygon_app::plot::chart_box(available_px, aspect);
    vec![w, h]
}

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
