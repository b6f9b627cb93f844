//! The Track Worker's jobs: the wheelsets' coupled modes on the flexible track, the
//! section's panel with every mode's shape, and the paper's Table 3.

use super::*;
use super::track::{track_from_js, track_form_from_js};
use wheel_polygon_app::track as app_track;
use wheel_polygon_app::track_panel;

/// The coupled modes of the wheelset table's model on the track (its JSON text) for
/// `input` (`{case, speed_kmh, speed_rad_s, diameter_mm, count, around_hz, shapes}`,
/// all optional), as the command line's `coupled-modes` prints them.
#[wasm_bindgen(js_name = coupledModes)]
pub fn coupled_modes(table: JsValue, track_json: JsValue, input: JsValue) -> Result<JsValue, JsValue> {
    let input: app_track::CoupledModesInput = strict_from_js("input", "coupled-modes input", input)?;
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

/// The track's vertical point receptance for the Track section's receptance form,
/// drawn for a box `width_px` wide: `{report, svg, csv}` (as `track-receptance`).
#[wasm_bindgen(js_name = trackReceptance)]
pub fn track_receptance(track_json: JsValue, form: JsValue, width_px: f64) -> Result<JsValue, JsValue> {
    let map = form_keys_from_js(form, &track_panel::RECEPTANCE_FORM_KEYS)?;
    let t = track_from_js(track_json)?;
    let report = track_panel::receptance_of_form(&t, &map).map_err(errs)?;
    let (w, h) = wheel_polygon_app::plot::chart_box(width_px, wheel_polygon_app::plot::receptance::RECEPTANCE_ASPECT);
    let svg = wheel_polygon_app::plot::receptance::receptance_svg(&report, w, h).map_err(errs)?;
    #[derive(Serialize)]
    struct Out {
        csv: String,
        report: app_track::ReceptanceReport,
        svg: String,
    }
    to_js(&Out { csv: report.to_csv(), report, svg })
}
