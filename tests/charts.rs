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

/// One `<text>` element of an SVG as plotters writes it.
#[derive(Debug, Clone)]
struct SvgText {
    x: f64,
    y: f64,
    /// The drawn size (plotters writes its layout size / 1.24).
    font_px: f64,
    anchor: String,
    fill: String,
    text: String,
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    tag[start..].split('"').next()
}

fn svg_texts(svg: &str) -> Vec<SvgText> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let (tag, rest) = t.split_once('>')?;
            let num = |n: &str| attr(tag, n).and_then(|v| v.parse::<f64>().ok());
            Some(SvgText {
                x: num("x")?,
                y: num("y")?,
                font_px: num("font-size")?,
                anchor: attr(tag, "text-anchor").unwrap_or("start").to_string(),
                fill: attr(tag, "fill").unwrap_or("").to_string(),
                text: rest.split("</text>").next().unwrap_or("").trim().to_string(),
            })
        })
        .collect()
}

/// Helvetica advance widths (per 1000 em) of the characters of "N=…" labels: the
/// drawn font's (Arial, Liberation Sans) widths too.
fn order_label_width(text: &str, font_px: f64) -> f64 {
    text.chars()
        .map(|c| match c {
            'N' => 722.0,
            '=' => 584.0,
            '0'..='9' => 556.0,
            _ => panic!("unexpected character {c:?} in {text:?}"),
        })
        .sum::<f64>()
        * font_px
        / 1000.0
}

/// The drawn box of a top-anchored text (`dy="0.76em"`): left, top, right, bottom,
/// from the font's bounding box (0.931 em above the baseline, 0.225 below).
fn drawn_box(t: &SvgText, width: f64) -> (f64, f64, f64, f64) {
    let left = match t.anchor.as_str() {
        "middle" => t.x - width / 2.0,
        "end" => t.x - width,
        _ => t.x,
    };
    let baseline = t.y + 0.76 * t.font_px;
    (left, baseline - 0.931 * t.font_px, left + width, baseline + 0.225 * t.font_px)
}

fn overlap(a: (f64, f64, f64, f64), b: (f64, f64, f64, f64)) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

#[test]
fn danger_map_band_labels_never_overlap_at_phone_and_tablet_widths() {
    use wheel_polygon::app::calculator::CalculatorInput;
    use wheel_polygon::plot::danger_map::danger_map_svg;
    let one = CalculatorInput::default();
    let two = CalculatorInput { frequencies_hz: vec![580.0, 300.0], ..Default::default() };
    for input in [&one, &two] {
        for w in [360, 380, 450, 1000] {
            let svg = danger_map_svg(input, w, (w as f64 * 0.6) as u32).unwrap();
            let labels: Vec<SvgText> = svg_texts(&svg).into_iter().filter(|t| t.text.starts_with("N=")).collect();
            assert!(labels.len() >= 3, "{w} px: {labels:?}");
            let boxes: Vec<_> = labels.iter().map(|t| drawn_box(t, order_label_width(&t.text, t.font_px))).collect();
            for i in 0..boxes.len() {
                for j in i + 1..boxes.len() {
                    assert!(!overlap(boxes[i], boxes[j]), "{w} px, {:?}: {} overlaps {}", input.frequencies_hz, labels[i].text, labels[j].text);
                }
                // Inside the chart.
                assert!(boxes[i].0 >= 0.0 && boxes[i].2 <= w as f64, "{w} px: {} sticks out", labels[i].text);
            }
            // Both families labelled when there are two.
            let families: std::collections::BTreeSet<&str> = labels.iter().map(|t| t.fill.as_str()).collect();
            assert_eq!(families.len(), input.frequencies_hz.len(), "{w} px: {families:?}");
        }
    }
}
