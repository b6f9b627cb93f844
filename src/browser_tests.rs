//! Browser tests of the exported API (wasm-bindgen-test in headless Chromium):
//! `wasm-pack test --headless --chrome --mode no-install`.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;
use crate::web;

wasm_bindgen_test_configure!(run_in_browser);

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

fn num(v: &JsValue, key: &str) -> f64 {
    get(v, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

fn form(pairs: &[(&str, &str)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_str(v)).unwrap();
    }
    o.into()
}

fn error_message(e: &JsValue) -> String {
    assert!(e.is_instance_of::<js_sys::Error>(), "not an Error: {e:?}");
    get(e, "message").as_string().unwrap()
}

#[wasm_bindgen_test]
fn order_matches_table_1() {
    let r = web::order(915.0, 300.0, 580.0).unwrap();
    assert!((num(&r, "order") - 20.0069).abs() < 1e-4);
    assert_eq!(num(&r, "nearest_order"), 20.0);
    assert!((num(&r, "rotation_frequency_hz") - 28.990).abs() < 1e-3);
}

#[wasm_bindgen_test]
fn calculate_form_gives_tables_and_query() {
    let r = web::calculate_form(form(&[
        ("diameter_mm", "920"),
        ("speed_kmh", "262"),
        ("frequencies_hz", "580"),
    ]))
    .unwrap();
    let speeds = Array::from(&get(&r, "critical_speeds"));
    assert_eq!(speeds.length(), 16);
    let n23 = speeds.iter().find(|row| num(row, "order") == 23.0).unwrap();
    assert!((num(&n23, "speed_kmh") - 262.386).abs() < 1e-3);
    let verdicts = Array::from(&get(&r, "verdicts"));
    let v = verdicts.get(0);
    assert_eq!(get(&v, "status").as_string().unwrap(), "on");
    assert!(get(&v, "text")
        .as_string()
        .unwrap()
        .starts_with("order 23.0 — on the critical line for 23 lobes"));
    assert!(get(&r, "query")
        .as_string()
        .unwrap()
        .contains("speed_kmh=262"));
}

#[wasm_bindgen_test]
fn the_verdict_carries_the_action_line() {
    // Issue 13's example: 880 mm at 300 km/h, 580 ± 5 Hz, 2 mm per 100,000 km.
    let r = web::calculate_form(form(&[("diameter_mm", "880"), ("diameter_wear_mm_per_100000km", "2")])).unwrap();
    let v = Array::from(&get(&r, "verdicts")).get(0);
    let a = get(&v, "action");
    assert_eq!(get(&a, "status").as_string().unwrap(), "near");
    let next = get(&a, "next_band");
    // N v / (π (f1 − tol)) for N = 19 at 300 km/h and 575 Hz.
    let enters = 1e3 * 19.0 * 300.0 / 3.6 / (std::f64::consts::PI * 575.0);
    assert!((num(&next, "enters_at_diameter_mm") - enters).abs() < 1e-9);
    assert!((num(&a, "distance_to_next_band_km") - (880.0 - enters) / 2.0 * 1e5).abs() < 1e-6);
    assert!(get(&a, "sentence").as_string().unwrap().starts_with("880 mm at 300 km/h: near, 1.2 km/h below the 19-lobe band."));
    // A wear rate out of range names its field.
    let e = web::calculate_form(form(&[("diameter_wear_mm_per_100000km", "0")])).unwrap_err();
    assert!(error_message(&e).contains("diameter wear rate must be above 0"));
}

#[wasm_bindgen_test]
fn the_planner_recommends_and_draws() {
    let calc = || form(&[("diameter_mm", "880")]);
    let plan = || form(&[("min_cut_mm", "6"), ("max_extra_cut_mm", "20")]);
    let r = web::plan_turning(calc(), plan()).unwrap();
    assert_eq!(Array::from(&get(&r, "candidates")).length(), 41);
    assert_eq!(num(&get(&r, "recommended"), "diameter_mm"), 861.5);
    assert!(get(&r, "csv").as_string().unwrap().contains("874.00,6.00,0.00,on,19"));
    assert!(web::turning_svg(calc(), plan(), 700, 300).unwrap().starts_with("<svg"));
    let e = web::plan_turning(calc(), form(&[("step_mm", "0")])).unwrap_err();
    assert!(error_message(&e).contains("candidate step must be between 0.01 and 50 mm"));
}

#[wasm_bindgen_test]
fn typed_calculate_and_defaults() {
    let d = web::default_input().unwrap();
    assert_eq!(num(&d, "diameter_mm"), 920.0);
    let r = web::calculate(d).unwrap();
    let diam = Array::from(&get(&r, "critical_diameters"));
    assert_eq!(diam.length(), 2);
    assert!((num(&diam.get(0), "diameter_mm") - 914.684).abs() < 1e-3);
}

#[wasm_bindgen_test]
fn bad_input_is_a_js_error_with_fields_and_the_module_lives_on() {
    let e =
        web::calculate_form(form(&[("diameter_mm", "9200"), ("speed_kmh", "abc")])).unwrap_err();
    assert!(error_message(&e).contains("wheel diameter must be between 300 and 1500 mm, got 9200"));
    let errors = Array::from(&get(&e, "errors"));
    assert_eq!(errors.length(), 2);
    assert_eq!(
        get(&errors.get(0), "field").as_string().unwrap(),
        "diameter_mm"
    );
    assert_eq!(
        get(&errors.get(1), "field").as_string().unwrap(),
        "speed_kmh"
    );
    for bad in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
        assert!(web::order(bad, 300.0, 580.0).is_err());
        assert!(web::order(915.0, bad, 580.0).is_err());
        assert!(web::order(915.0, 300.0, bad).is_err());
    }
    assert!(web::calculate_form(JsValue::NULL).is_err());
    assert!(web::calculate_form(JsValue::from_str("x")).is_err());
    assert!(web::calculate(JsValue::from_str("x")).is_err());
    let unknown = Object::new();
    Reflect::set(&unknown, &"bogus".into(), &1.into()).unwrap();
    assert!(error_message(&web::calculate(unknown.into()).unwrap_err()).contains("bogus"));
    assert!(web::estimate_frequency_csv(t("")).is_err());
    assert!(error_message(
        &web::estimate_frequency_csv(t("diameter_mm,speed_kmh,order\n915,x,20\n")).unwrap_err()
    )
    .contains("line 2"));
    assert!(web::danger_map_svg(form(&[]), f64::NAN, 400.0).is_err());
    assert!(web::danger_map_svg(form(&[]), 100_000.0, 400.0).is_err());
    // Still answering correctly afterwards: no trap.
    assert!((num(&web::order(915.0, 300.0, 580.0).unwrap(), "order") - 20.0069).abs() < 1e-4);
}

fn t(text: &str) -> JsValue {
    JsValue::from_str(text)
}

#[wasm_bindgen_test]
fn estimate_from_records() {
    let r = web::estimate_frequency_csv(t(
        "diameter_mm,speed_kmh,order\n915,300,20\n875,300,19\n830,300,18\n",
    ))
    .unwrap();
    assert!((num(&r, "frequency_hz") - 577.016).abs() < 1e-3);
    assert!((num(&r, "std_hz") - 2.438).abs() < 1e-3);
}

#[wasm_bindgen_test]
fn danger_map_renders_into_the_dom_with_order_labels() {
    // 1000 px wide: room for every order's label (narrower charts leave some out).
    let svg = web::danger_map_svg(form(&[]), 1000.0, 600.0).unwrap();
    let document = web_sys::window().unwrap().document().unwrap();
    let holder = document.create_element("div").unwrap();
    holder.set_inner_html(&svg);
    document.body().unwrap().append_child(&holder).unwrap();
    let texts = holder.query_selector_all("svg text").unwrap();
    let mut labels = Vec::new();
    for i in 0..texts.length() {
        labels.push(
            texts
                .get(i)
                .unwrap()
                .text_content()
                .unwrap_or_default()
                .trim()
                .to_string(),
        );
    }
    for n in 15..=30 {
        assert!(
            labels.contains(&format!("N={n}")),
            "N={n} missing from {labels:?}"
        );
    }
    assert!(labels.iter().any(|l| l == "Speed (km/h)"));
    assert!(labels.iter().any(|l| l == "920 mm, 300 km/h"));
    let svg_el = holder.query_selector("svg").unwrap().unwrap();
    assert_eq!(svg_el.get_attribute("width").as_deref(), Some("1000"));
    assert!(holder.query_selector_all("svg polygon").unwrap().length() >= 16);
    holder.remove();
}

#[wasm_bindgen_test]
fn tables_csv_export() {
    let t = web::tables_csv(form(&[])).unwrap();
    let s = get(&t, "critical_speeds_csv").as_string().unwrap();
    assert!(s.contains("frequency_hz,order,speed_kmh,band_low_kmh,band_high_kmh,at_cruise_speed"));
    assert!(s.contains("\n580,23,262.39,"));
}

fn default_table() -> JsValue {
    let presets = Array::from(&web::wheelset_presets().unwrap());
    get(&presets.get(0), "table")
}

#[wasm_bindgen_test]
fn wheelset_modes_in_the_browser() {
    let table = default_table();
    let r = web::wheelset_modes(table.clone(), 0.0, 920.0, 8, true).unwrap();
    let modes = Array::from(&get(&r, "modes"));
    let v3 = modes.iter().find(|m| get(m, "label").as_string().as_deref() == Some("vertical bending 3")).unwrap();
    // docs/wheelset.md: the default is calibrated to the paper's 581.6 Hz.
    assert!((num(&v3, "frequency_hz") - 581.6).abs() < 0.1);
    // The Wheelset handle draws a row of its last modes().
    let handle = web::WheelsetHandle::new(table.clone()).unwrap();
    let own = Array::from(&get(&handle.modes(0.0, 920.0, 12, true).unwrap(), "modes"));
    let index = (0..own.length()).find(|&i| get(&own.get(i), "label").as_string().as_deref() == Some("vertical bending 3")).unwrap();
    let _ = v3;
    let svg = handle.mode_shape_svg(index, 700, 380).unwrap();
    assert!(svg.contains("vertical bending 3 — 581.6 Hz"));
    assert!(handle.mode_shape_svg(99, 700, 380).is_err());
    // Hostile values: errors, and the module answers afterwards.
    assert!(web::wheelset_modes(table.clone(), f64::NAN, 920.0, 8, true).is_err());
    assert!(web::wheelset_modes(table.clone(), 300.0, -1.0, 8, true).is_err());
    assert!(web::wheelset_modes(table.clone(), 0.0, 920.0, 0, true).is_err());
    assert!(web::wheelset_modes(JsValue::NULL, 0.0, 920.0, 8, true).is_err());
    assert!(web::model_table_from_json(t("{")).is_err());
    assert!(error_message(&web::model_table_from_json(t("{\"name\":1}")).unwrap_err()).contains("model file is not valid"));
    assert!(web::wheelset_modes(table, 0.0, 920.0, 8, true).is_ok());
}

#[wasm_bindgen_test]
fn the_wheelset_panel_in_one_call() {
    let w = web::WheelsetHandle::new(default_table()).unwrap();
    let view = |axle: u32| {
        let o = js_sys::Object::new();
        for (k, v) in [("speed_kmh", 300.0), ("diameter_mm", 920.0), ("speed_min_kmh", 200.0), ("speed_max_kmh", 380.0),
            ("order_min", 15.0), ("order_max", 30.0), ("axle_width_px", axle as f64), ("shape_width_px", 600.0), ("campbell_width_px", 800.0)] {
            js_sys::Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_f64(v)).unwrap();
        }
        JsValue::from(o)
    };
    let p = w.panel(view(800)).unwrap();
    let modes = Array::from(&get(&get(&p, "modes"), "modes"));
    assert_eq!(modes.length(), 12);
    assert_eq!(Array::from(&get(&p, "shapeSvgs")).length(), 12);
    assert_eq!(Array::from(&get(&get(&p, "campbell"), "speeds_kmh")).length(), 37);
    assert!(get(&p, "campbellSvg").as_string().unwrap().starts_with("<svg"));
    assert!(get(&p, "axleSvg").as_string().unwrap().contains("height=\"260\""));
    // A width out of range is named as the view names it, before any work.
    let e = w.panel(view(5)).unwrap_err();
    let field = get(&Array::from(&get(&e, "errors")).get(0), "field").as_string().unwrap();
    assert_eq!(field, "axle_width_px");
    assert!(w.panel(JsValue::NULL).is_err());
}

#[wasm_bindgen_test]
fn campbell_renders_into_the_dom_with_crossings() {
    let table = default_table();
    let c = web::wheelset_campbell(table, 920.0, 200.0, 380.0, 19, 8, 17, 30, t("vertical bending 3")).unwrap();
    let crossings = Array::from(&get(&c, "crossings"));
    assert_eq!(crossings.length(), 14);
    let _ = c;
    let handle = web::WheelsetHandle::new(default_table()).unwrap();
    assert!(handle.campbell_svg(900, 540).is_err(), "before campbell()");
    handle.campbell(920.0, 200.0, 380.0, 19, 8, 17, 30).unwrap();
    let svg = handle.campbell_svg(900, 540).unwrap();
    let document = web_sys::window().unwrap().document().unwrap();
    let holder = document.create_element("div").unwrap();
    holder.set_inner_html(&svg);
    document.body().unwrap().append_child(&holder).unwrap();
    let texts = holder.query_selector_all("svg text").unwrap();
    let labels: Vec<String> =
        (0..texts.length()).map(|i| texts.get(i).unwrap().text_content().unwrap_or_default().trim().to_string()).collect();
    assert!(labels.iter().any(|l| l == "N=18"), "{labels:?}");
    assert!(labels.iter().any(|l| l == "vertical bending 3"));
    holder.remove();
    assert!(web::wheelset_campbell(default_table(), 920.0, 200.0, 380.0, 1, 8, 17, 30, t("x")).is_err());
}

#[wasm_bindgen_test]
fn measured_profile_and_fleet_in_the_browser() {
    let mut csv = String::from("angle_deg,deviation_um\n");
    for k in 0..360 {
        let th = (k as f64).to_radians();
        csv.push_str(&format!("{k},{}\n", 30.0 * (18.0 * th).cos()));
    }
    let r = web::measured_profile(t(&csv), JsValue::from_f64(920.0), JsValue::from_f64(40.0), t("15-25: 20"), form(&[]), 700).unwrap();
    let orders = Array::from(&get(&get(&r, "spectrum"), "orders"));
    assert!((num(&orders.get(17), "amplitude_um") - 30.0).abs() < 1e-6);
    assert_eq!(Array::from(&get(&r, "exceedances")).length(), 1);
    let document = web_sys::window().unwrap().document().unwrap();
    let holder = document.create_element("div").unwrap();
    holder.set_inner_html(&get(&r, "spectrum_svg").as_string().unwrap());
    assert!(holder.text_content().unwrap().contains("Order (lobes per revolution)"));
    // Hostile inputs give errors, and the module still answers.
    assert!(error_message(&web::measured_profile(t("angle_deg,deviation_um\n0,x\n"), JsValue::from_f64(920.0), JsValue::from_f64(40.0), t(""), form(&[]), 700).unwrap_err())
        .contains("line 2"));
    assert!(web::measured_profile(t(&csv), JsValue::from_f64(f64::NAN), JsValue::from_f64(40.0), t(""), form(&[]), 700).is_err());
    assert!(web::measured_profile(t(&csv), JsValue::from_f64(920.0), JsValue::from_f64(0.0), t(""), form(&[]), 700).is_err());
    assert!(web::measured_profile(t(&csv), JsValue::from_f64(920.0), JsValue::from_f64(40.0), t("garbage"), form(&[]), 700).is_err());
    assert!(web::measured_profile(t(&csv), JsValue::from_f64(920.0), JsValue::from_f64(40.0), t(""), JsValue::NULL, 700).is_err());
    let f = web::fleet_table(t("wheel_id,diameter_mm,speed_kmh\nA,915,300\n"), 580.0).unwrap();
    assert_eq!(Array::from(&get(&f, "wheels")).length(), 1);
    assert!(web::fleet_table(t("wheel_id,diameter_mm,speed_kmh\nA,915,300\n"), f64::INFINITY).is_err());
    assert!(web::fleet_table(t(""), 580.0).is_err());
    assert!(web::measured_profile(t(&csv), JsValue::from_f64(920.0), JsValue::from_f64(40.0), t(""), form(&[]), 700).is_ok());
    // The form as typed: every bad field named by its key, and the page's default alarms.
    let pf = |pairs: &[(&str, &str)]| {
        let o = js_sys::Object::new();
        for (k, v) in pairs {
            js_sys::Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_str(v)).unwrap();
        }
        JsValue::from(o)
    };
    let r = web::measured_wheel(t(&csv), pf(&[("profile_diameter_mm", "920"), ("profile_max_order", "40")]), form(&[]), 700).unwrap();
    assert_eq!(num(&r, "diameter_mm"), 920.0);
    assert_eq!(Array::from(&get(&r, "alarms")).length(), 2, "the default alarms");
    let e = web::measured_wheel(t(&csv), pf(&[("profile_diameter_mm", ""), ("profile_max_order", "x"), ("profile_alarms", "1-2")]), form(&[]), 700)
        .unwrap_err();
    let fields: Vec<String> = Array::from(&get(&e, "errors")).iter().map(|x| get(&x, "field").as_string().unwrap()).collect();
    assert_eq!(fields, ["profile_diameter_mm", "profile_max_order", "profile_alarms"]);
    let catalogue = Array::from(&web::measured_fields(Some(915.0)).unwrap());
    assert_eq!(get(&catalogue.get(0), "default").as_string().unwrap(), "915");
    assert!(web::measured_fields(Some(f64::NAN)).is_err());
    // A fleet without a frequency is ranked at the calculator's default f1.
    let ft = web::FleetTable::new(t("wheel_id,diameter_mm,speed_kmh\nA,915,300\n"), None, None).unwrap();
    let v = ft.view(t("risk"), true, t(""), 10).unwrap();
    assert_eq!((num(&v, "frequency_hz"), num(&v, "high_risk")), (580.0, 80.0));
}

#[wasm_bindgen_test]
fn files_that_fail_tell_the_page_and_the_fleet_has_one_order() {
    // A fleet file with no wheel is an error under `fleet`, not an empty table.
    let e = web::FleetTable::new(t("wheel_id,diameter_mm,speed_kmh\n"), Some(580.0), None).err().unwrap();
    let errors = Array::from(&get(&e, "errors"));
    assert_eq!(get(&errors.get(0), "field").as_string().unwrap(), "fleet");
    assert!(error_message(&e).contains("no wheels"));
    // A German export reads; a broken 720-line file gives the short answer.
    let ft = web::FleetTable::new(t("wheel_id;diameter_mm;speed_kmh\nA;915,5;300\n"), Some(580.0), None).unwrap();
    assert_eq!(num(&Array::from(&get(&ft.view(t("risk"), true, t(""), 10).unwrap(), "rows")).get(0), "diameter_mm"), 915.5);
    let rows: String = (0..720).map(|k| format!("W{k},{},5,300\n", 830 + k % 90)).collect();
    let e = web::FleetTable::new(t(&format!("wheel_id,diameter_mm,speed_kmh\n{rows}")), Some(580.0), None).err().unwrap();
    let errors = Array::from(&get(&e, "errors"));
    assert_eq!(errors.length(), 7);
    assert!(errors.iter().all(|x| get(&x, "field").as_string().unwrap() == "fleet"));
    assert_eq!(get(&errors.get(5), "message").as_string().unwrap(), "… and 715 more lines with errors");
    assert!(error_message(&e).len() < 1000);
    // Ties at risk 100: the view the page shows and the CSV in one order, least wear left first.
    let text = "wheel_id,diameter_mm,speed_kmh,measured_order,measured_level_db\nfar,915,300,20,60\nnear,914.8,300,20,60\nmid,914.9,300,20,60\n";
    let ft = web::FleetTable::new(t(text), Some(580.0), None).unwrap();
    let view: Vec<String> = Array::from(&get(&ft.view(t("risk"), true, t(""), 10).unwrap(), "rows")).iter().map(|r| get(&r, "wheel_id").as_string().unwrap()).collect();
    let csv = ft.csv();
    let exported: Vec<&str> = csv.lines().skip(2).map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(view, exported);
    assert_eq!(view, ["near", "mid", "far"]);
    // The size check names the file's field.
    let e = web::check_table_file_size(1e9, t("fleet")).unwrap_err();
    assert_eq!(get(&Array::from(&get(&e, "errors")).get(0), "field").as_string().unwrap(), "fleet");
    assert!(error_message(&e).starts_with("the fleet file is 1000000000 bytes"));
    assert!(web::check_table_file_size(1e9, JsValue::UNDEFINED).is_err());
    assert!(web::check_table_file_size(10.0, JsValue::UNDEFINED).is_ok());
    assert!(web::check_table_file_size(10.0, t("x")).is_err());
    // The editing tables' cells read by the fields' rule.
    assert_eq!(web::parse_number(t("0,5")), 0.5);
    assert_eq!(web::parse_number(t(" 1.25 ")), 1.25);
    assert_eq!(web::parse_number(JsValue::from_f64(3.0)), 3.0);
    assert!(web::parse_number(t("1.234,5")).is_nan() && web::parse_number(JsValue::NULL).is_nan());
    // A model file with a decimal comma names it.
    let json = web::model_json_from_table(default_table()).unwrap().replacen("\"poisson_ratio\": 0.3", "\"poisson_ratio\": 0,3", 1);
    assert!(error_message(&web::model_table_from_json(t(&json)).unwrap_err()).contains("decimal comma"));
}

#[wasm_bindgen_test]
fn the_fleet_advises_a_speed_and_draws_it() {
    // Two wheels at 290 and 310 km/h (median 300) with a zero tolerance: no candidate
    // has a wheel on a band, so the best speed is the one nearest the median.
    let text = "wheel_id,diameter_mm,speed_kmh\na,880.3,290\nb,861.7,310\n";
    let mut ft = web::FleetTable::new(t(text), Some(580.0), Some(0.0)).unwrap();
    assert!(ft.speed_advice_svg(800.0).is_err(), "no advice asked for yet");
    let a = ft.speed_advice(form(&[("advice_from_kmh", "200"), ("advice_to_kmh", "400"), ("advice_count", "3")])).unwrap();
    assert_eq!((num(&a, "best_speed_kmh"), num(&a, "median_speed_kmh"), num(&a, "tolerance_hz")), (300.0, 300.0, 0.0));
    assert_eq!(Array::from(&get(&a, "rows")).length(), 3);
    assert!(get(&a, "text").as_string().unwrap().starts_with("Fewest wheels on a band at 300 km/h: 0 on"));
    let svg = ft.speed_advice_svg(390.0).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("best 300 km/h"));
    assert_eq!(ft.speed_advice_csv().unwrap().lines().count(), 5);
    // Each bad field under its key; the last advice goes.
    let e = ft.speed_advice(form(&[("advice_from_kmh", "fast"), ("advice_count", "0")])).err().unwrap();
    let fields: Vec<String> = Array::from(&get(&e, "errors")).iter().map(|x| get(&x, "field").as_string().unwrap()).collect();
    assert_eq!(fields, ["advice_from_kmh", "advice_count"]);
    assert!(ft.speed_advice_csv().is_err());
    assert_eq!(Array::from(&web::fleet_advice_fields().unwrap()).length(), 3);
}
