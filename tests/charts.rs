//! The rotor charts render with the labels a reader needs (native SVG; the
//! browser test renders them into the DOM).
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon::app::wheelset::{modes, sweep, train_campbell};
use wheel_polygon::plot::{axle::axle_svg, campbell::campbell_svg, mode_shape::mode_shape_svg};
use wheel_polygon::rotor::wheelset::WheelsetParameters;

fn texts(svg: &str) -> Vec<String> {
    svg.split("<text").skip(1).filter_map(|t| t.split_once('>').map(|(_, r)| r.split("</text>").next().unwrap_or("").trim().to_string())).collect()
}

#[test]
fn axle_drawing_names_supports_and_disks() {
    let m = WheelsetParameters::default().model();
    let t = texts(&axle_svg(&m, 900, 300).unwrap());
    assert_eq!(t.iter().filter(|x| *x == "pinned").count(), 2);
    assert_eq!(t.iter().filter(|x| *x == "20 MN/m").count(), 2);
    // Wheel disks: 350 kg less the 63.2 kg hub ring that the seat section carries.
    assert_eq!(t.iter().filter(|x| *x == "287 kg").count(), 2, "{t:?}");
    assert!(t.contains(&"Axial position (mm)".to_string()));
}

#[test]
fn mode_shape_plot_is_titled_with_label_and_frequency() {
    let m = WheelsetParameters::default().model();
    let r = modes(&m, 0.0, 8, true, true).unwrap();
    let v3 = r.modes.iter().find(|x| x.mode.label == "vertical bending 3").unwrap();
    let disks: Vec<f64> = m.disks.iter().map(|d| m.node_positions_m()[d.node]).collect();
    let t = texts(&mode_shape_svg(v3, &disks, 800, 360).unwrap());
    assert!(t.iter().any(|x| x.starts_with("vertical bending 3 — 581.6 Hz")), "{t:?}");
    assert!(t.contains(&"vertical".to_string()) && t.contains(&"longitudinal".to_string()));
    let mut no_shape = v3.clone();
    no_shape.shape = None;
    assert!(mode_shape_svg(&no_shape, &disks, 800, 360).is_err());
}

#[test]
fn campbell_marks_crossings_and_orders() {
    let m = WheelsetParameters::default().model();
    let speeds = sweep("s", 200.0, 380.0, 19, 1000).unwrap();
    let c = train_campbell(&m, 920.0, &speeds, 8, (17, 30), wheel_polygon::app::wheelset::CONSTANT_FREQUENCY_MODE).unwrap();
    let t = texts(&campbell_svg(&c, 900, 560).unwrap());
    let n18 = c.crossings.iter().find(|x| x.order == 18).unwrap();
    assert!((330.0..345.0).contains(&n18.speed_kmh), "{n18:?}");
    assert!(t.contains(&"N=18".to_string()), "{t:?}");
    assert!(t.contains(&"18×".to_string()));
    assert!(t.contains(&"vertical bending 3".to_string()));
    assert!(t.contains(&"Speed (km/h)".to_string()) && t.contains(&"Frequency (Hz)".to_string()));
}
