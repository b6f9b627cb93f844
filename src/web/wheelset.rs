//! The `Wheelset` handle (the wheelset panel's Worker): the model assembled once per
//! edit, its drawing, modes, shapes and Campbell diagram; and the one-call forms of them.

use super::*;
use wheel_polygon_app::files::JsonFile;
use wheel_polygon_app::plot::{axle, campbell as campbell_plot, mode_shape};
use wheel_polygon_app::wheelset as modes_report;

/// The axle drawn to scale, as SVG.
#[wasm_bindgen(js_name = axleSvg)]
pub fn axle_svg(table: JsValue, width_px: u32, height_px: u32) -> Result<String, JsValue> {
    axle::axle_svg(&table_from_js(table)?, width_px, height_px).map_err(errs)
}

/// Modes at a train speed and wheel diameter (`speed_kmh` 0 for standstill), with
/// shapes; `standstill_names` names each mode after the standstill mode it grows
/// out of (costs a few more solves).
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

/// The standstill frequency of the model's mode with this label, Hz.
#[wasm_bindgen(js_name = modelModeFrequency)]
pub fn model_mode_frequency(table: JsValue, label: JsValue) -> Result<f64, JsValue> {
    let label = &text_arg("label", label)?;
    wheel_polygon_core::rotor::calibration::mode_frequency(&table_from_js(table)?, label).map_err(errs)
}
