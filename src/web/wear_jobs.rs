//! The wear Worker's jobs: `PolygonsJob` and `WearSweep` (one speed per `step`, so the
//! Worker reports progress and the page can cancel), and the one-call wear and transient runs.

use super::*;
use super::wear::wear_form_from_js;
use wheel_polygon_app::polygons;
use wheel_polygon_app::wear as app_wear;

/// The defaults of a wear mode ("paper" or "feedback"), to fill the page's form.
#[wasm_bindgen(js_name = wearDefaults)]
pub fn wear_defaults(mode: JsValue) -> Result<JsValue, JsValue> {
    let mode = &text_arg("mode", mode)?;
    match mode.as_str() {
        "paper" => to_js(&app_wear::WearInput::paper()),
        "feedback" => to_js(&app_wear::WearInput::feedback()),
        other => Err(js_error(&Error::new("mode", format!("the wear mode must be 'paper' or 'feedback', got '{}'", wheel_polygon_core::limits::clip(other))).into())),
    }
}

fn wear_input_from_js(input: JsValue) -> Result<app_wear::WearInput, JsValue> {
    strict_from_js("wear", "wear input", input)
}

/// One wear prediction on the wheelset table's model. `progress(fraction)` is
/// called as the run advances (a Web Worker posts it to the page).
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
#[wasm_bindgen(js_name = transientRun)]
pub fn transient_run(table: JsValue, input: JsValue) -> Result<JsValue, JsValue> {
    let m = table_from_js(table)?;
    let s: wheel_polygon_app::transient::SimulationInput = strict_from_js("simulation", "simulation input", input)?;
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

/// Speeds from text "START:STOP:COUNT" or the page's from/to/step in km/h.
#[wasm_bindgen(js_name = sweepSpeeds)]
pub fn sweep_speeds(from_kmh: f64, to_kmh: f64, step_kmh: f64) -> Result<Vec<f64>, JsValue> {
    app_wear::speeds_by_step(from_kmh, to_kmh, step_kmh).map_err(errs)
}

/// Kalker creep from Hertz (equations 7–8) for the paper's wheel profile on a
/// 300 mm rail crown at this wheel diameter and load; a and b then follow the
/// current normal force. The page puts it in `simulation.creep`.
#[wasm_bindgen(js_name = hertzCreep)]
pub fn hertz_creep(diameter_mm: f64, wheel_load_n: f64) -> Result<JsValue, JsValue> {
    wheel_polygon_core::limits::DIAMETER_MM.check("diameter_mm", diameter_mm).map_err(|e| errs(e.into()))?;
    to_js(&wheel_polygon_core::wheel_rail::contact::CreepLaw::hertz_default(diameter_mm * 0.5e-3, wheel_load_n).map_err(errs)?)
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
