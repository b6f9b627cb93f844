//! The rotor charts render with the labels a reader needs (native SVG; the
//! browser test renders them into the DOM).
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon_app::wheelset::{modes, sweep, train_campbell};
use wheel_polygon_app::plot::{axle::axle_svg, campbell::campbell_svg, mode_shape::mode_shape_svg};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;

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
    // The axis reads −1.0 … 1.0 in steps, with "0.0" at zero (it said "-0.0").
    assert!(t.contains(&"0.0".to_string()) && !t.contains(&"-0.0".to_string()), "{t:?}");
    let mut no_shape = v3.clone();
    no_shape.shape = None;
    assert!(mode_shape_svg(&no_shape, &disks, 800, 360).is_err());
}

#[test]
fn campbell_marks_crossings_and_orders() {
    let m = WheelsetParameters::default().model();
    let speeds = sweep("s", 200.0, 380.0, 19, 1000).unwrap();
    let c = train_campbell(&m, 920.0, &speeds, 8, (17, 30), wheel_polygon_app::wheelset::CONSTANT_FREQUENCY_MODE).unwrap();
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
    /// Set for a rotated text (the y axis's description).
    rotated: bool,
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
                rotated: attr(tag, "transform").is_some(),
                text: rest
                    .split("</text>")
                    .next()
                    .unwrap_or("")
                    .trim()
                    .replace("&apos;", "'")
                    .replace("&quot;", "\"")
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&amp;", "&"),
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
    use wheel_polygon_app::calculator::CalculatorInput;
    use wheel_polygon_app::plot::danger_map::danger_map_svg;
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

/// A `<polyline>`: stroke colour, width and points.
#[derive(Debug, Clone)]
struct SvgLine {
    stroke: String,
    width: String,
    points: Vec<(f64, f64)>,
}

fn svg_polylines(svg: &str) -> Vec<SvgLine> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|t| {
            let tag = t.split('>').next()?;
            let points = attr(tag, "points")?
                .split_whitespace()
                .filter_map(|p| p.split_once(',').and_then(|(x, y)| Some((x.parse().ok()?, y.parse().ok()?))))
                .collect();
            Some(SvgLine { stroke: attr(tag, "stroke")?.to_string(), width: attr(tag, "stroke-width").unwrap_or("1").to_string(), points })
        })
        .collect()
}

/// The plot rectangle (left, top, right, bottom) as the mesh lines span it.
fn mesh_rect(svg: &str) -> (f64, f64, f64, f64) {
    let mut r = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for t in svg.split("<line").skip(1) {
        let tag = t.split('>').next().unwrap();
        let n = |k: &str| attr(tag, k).unwrap().parse::<f64>().unwrap();
        for (x, y) in [(n("x1"), n("y1")), (n("x2"), n("y2"))] {
            r = (r.0.min(x), r.1.min(y), r.2.max(x), r.3.max(y));
        }
    }
    assert!(r.0 < r.2 && r.1 < r.3, "no mesh lines");
    r
}

/// A text's width by the metrics plotters lays text out with, at the size it was
/// laid out at (the SVG's font-size × 1.24).
fn layout_width(t: &SvgText) -> f64 {
    use plotters::style::IntoFont;
    ("sans-serif", t.font_px * 1.24).into_font().box_size(&t.text).unwrap().0 as f64
}

#[test]
fn campbell_legend_stands_outside_the_plot_and_every_mode_looks_different() {
    let m = WheelsetParameters::default().model();
    let speeds = sweep("s", 200.0, 380.0, 37, 1000).unwrap();
    let c = train_campbell(&m, 920.0, &speeds, 10, (15, 30), wheel_polygon_app::wheelset::CONSTANT_FREQUENCY_MODE).unwrap();
    assert_eq!(c.modes.len(), 10);
    let labels: Vec<&str> = c.modes.iter().map(|m| m.label.as_str()).collect();
    for (w, h) in [(360, 216), (450, 270), (768, 461), (1000, 600), (1200, 720)] {
        let svg = campbell_svg(&c, w, h).unwrap();
        let plot = mesh_rect(&svg);
        let texts = svg_texts(&svg);
        let lines = svg_polylines(&svg);
        let mut looks = Vec::new();
        for label in &labels {
            let t = texts.iter().find(|t| t.text == *label).unwrap_or_else(|| panic!("{w} px: {label} missing"));
            let b = drawn_box(t, layout_width(t));
            assert!(!overlap(b, plot), "{w} px: legend entry {label} at {b:?} lies on the plot {plot:?}");
            assert!(b.0 >= 0.0 && b.2 <= w as f64, "{w} px: {label} sticks out: {b:?}");
            // Its sample: the line pieces in the 34 px left of the words, on their row.
            let mid = 0.5 * (b.1 + b.3);
            let sample: Vec<&SvgLine> = lines
                .iter()
                .filter(|l| l.points.iter().all(|&(x, y)| (t.x - 34.0..t.x).contains(&x) && (y - mid).abs() <= 6.0))
                .collect();
            assert!(!sample.is_empty(), "{w} px: no sample for {label}");
            assert!(sample.iter().all(|l| l.stroke == sample[0].stroke && l.width == sample[0].width));
            // Colour, width and the number of dashes in the sample: solid is one piece.
            looks.push((sample[0].stroke.clone(), sample[0].width.clone(), sample.len()));
        }
        for i in 0..looks.len() {
            for j in i + 1..looks.len() {
                assert_ne!(looks[i], looks[j], "{w} px: {} and {} look the same", labels[i], labels[j]);
            }
        }
        // Wide charts put the legend beside the plot, narrow ones below it.
        let t = texts.iter().find(|t| t.text == labels[0]).unwrap();
        if w >= 1000 {
            assert!(t.x > plot.2, "{w} px: legend not beside the plot");
        } else {
            assert!(t.y > plot.3, "{w} px: legend not below the plot");
        }
    }
}

/// Every chart the crate draws, at `w` px wide (heights as the page asks for them).
fn every_chart(w: u32) -> Vec<(&'static str, String)> {
    use wheel_polygon_app::calculator::CalculatorInput;
    use wheel_polygon_app::measured::{analyse, ProfileForm};
    use wheel_polygon_app::transient::SpectrumLine;
    use wheel_polygon_app::wear::SweepReport;
    use wheel_polygon_app::plot::{chart_box, danger_map, profile, wear};
    let (bw, bh) = chart_box(w as f64, 0.6);
    let m = WheelsetParameters::default().model();
    let speeds = sweep("s", 200.0, 380.0, 37, 1000).unwrap();
    let camp = train_campbell(&m, 920.0, &speeds, 10, (15, 30), wheel_polygon_app::wheelset::CONSTANT_FREQUENCY_MODE).unwrap();
    let r = modes(&m, 0.0, 12, true, true).unwrap();
    let disks: Vec<f64> = m.disks.iter().map(|d| m.node_positions_m()[d.node]).collect();
    let wheel = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../cli/tests/golden/wheel.csv")).unwrap();
    let form = [("profile_diameter_mm".to_string(), "915".to_string())].into_iter().collect();
    let a = analyse(&wheel, &ProfileForm::read(&form).unwrap(), &CalculatorInput::default()).unwrap();
    let p = &a.spectrum.tracks[0].profile_um;
    let two = CalculatorInput { frequencies_hz: vec![580.0, 300.0], ..Default::default() };
    // A sweep over 240-350 km/h with a ridge along order 23, and three spectra.
    let n_speeds = 12;
    let sweep_report = SweepReport {
        speeds_kmh: (0..n_speeds).map(|i| 240.0 + 10.0 * i as f64).collect(),
        dominant_order: vec![23; n_speeds],
        dominant_amplitude_um: vec![1.0; n_speeds],
        amplitudes_um: (0..n_speeds).map(|i| (1..=40).map(|o| 1e-3 * (1.0 + i as f64) / (1.0 + (o as f64 - 23.0).abs())).collect()).collect(),
        max_order: 40,
        dominant_min_order: 5,
        diameter_mm: 920.0,
        mode: wheel_polygon_core::wear::Evolution::Feedback,
        engine: Default::default(),
        law: String::new(),
        distance_km: 50000.0,
        notes: Vec::new(),
        // The second speed left the linear model: its column is grey.
        within_model: (0..n_speeds).map(|i| i != 1).collect(),
        distance_run_km: vec![50000.0; n_speeds],
        growth_db_per_10000km: Vec::new(),
    };
    let lines: Vec<SpectrumLine> = (0..3)
        .map(|k| SpectrumLine {
            label: format!("{} km/h", 250 + 25 * k),
            frequency_step_hz: 2.0,
            amplitude_m: (0..600).map(|b| 1e-7 / (1.0 + (b as f64 - 290.0 - 10.0 * k as f64).abs())).collect(),
        })
        .collect();
    vec![
        ("danger map", danger_map::danger_map_svg(&CalculatorInput::default(), bw, bh).unwrap()),
        ("danger map, two f1", danger_map::danger_map_svg(&two, bw, bh).unwrap()),
        ("Campbell", campbell_svg(&camp, bw, bh).unwrap()),
        ("axle", axle_svg(&m, w, 260).unwrap()),
        ("mode shape", mode_shape_svg(&r.modes[r.modes.len() - 1], &disks, w, chart_box(w as f64, 0.55).1).unwrap()),
        ("polar", profile::polar_svg(p, 915.0, None, w.min(700)).unwrap().0),
        ("deviation", profile::line_svg(p, w, w / 3 + 120).unwrap()),
        ("order spectrum", profile::spectrum_svg(&a.spectrum.orders, &a.predicted, &a.alarms, w, (w / 2).max(200)).unwrap()),
        ("wear orders", wear::orders_svg(&a.spectrum.orders, 20, "Order spectrum at 262 km/h (left wheel)", w, 420).unwrap()),
        ("wear sweep", wear::sweep_map_svg(&sweep_report, 580.0, 5, w, chart_box(w as f64, 0.55).1).unwrap()),
        ("spectra", wear::spectra_svg(&lines, 1000.0, w, (w as f64 * 0.6) as u32).unwrap()),
    ]
}

#[test]
fn the_wear_map_greys_a_speed_outside_the_model() {
    // Issue 14: a feedback speed whose profile passed the linear model's limit is not
    // drawn as a prediction: its cells (orders 5 … 40, 36 of them) are grey, and the
    // legend says what grey means.
    let svg = every_chart(800).into_iter().find(|(n, _)| *n == "wear sweep").unwrap().1;
    let grey = svg_rects(&svg).iter().filter(|r| r.4.eq_ignore_ascii_case("#969696")).count();
    assert_eq!(grey, 36 + 1, "{grey} grey rectangles");
    assert!(svg_texts(&svg).iter().any(|t| t.text == "the model"));
}

#[test]
fn at_360_px_every_title_and_label_fits_the_chart() {
    for (name, svg) in every_chart(360) {
        let size = |k: &str| attr(svg.split('>').next().unwrap(), k).unwrap().parse::<f64>().unwrap();
        let (w, h) = (size("width"), size("height"));
        let texts = svg_texts(&svg);
        // The title is drawn first, centred.
        let title = &texts[0];
        assert_eq!(title.anchor, "middle", "{name}: {title:?}");
        let tw = layout_width(title);
        assert!(tw <= w, "{name}: title '{}' is {tw} px wide in a {w} px chart", title.text);
        for t in &texts {
            let width = layout_width(t);
            if t.rotated {
                // Turned a quarter about its anchor: it spans y ± width / 2.
                assert!(t.y - width / 2.0 >= -0.5 && t.y + width / 2.0 <= h + 0.5, "{name}: '{}' is cut off at the top or bottom", t.text);
            } else {
                let b = drawn_box(t, width);
                assert!(b.0 >= -0.5 && b.2 <= w + 0.5, "{name}: '{}' at {:.1}..{:.1} is cut off in {w} px", t.text, b.0, b.2);
            }
        }
    }
}

/// `<rect>` elements: left, top, width, height and fill.
fn svg_rects(svg: &str) -> Vec<(f64, f64, f64, f64, String)> {
    svg.split("<rect")
        .skip(1)
        .filter_map(|t| {
            let tag = t.split('>').next()?;
            let n = |k: &str| attr(tag, k).and_then(|v| v.parse::<f64>().ok());
            Some((n("x")?, n("y")?, n("width")?, n("height")?, attr(tag, "fill")?.to_string()))
        })
        .collect()
}

/// 30 orders with levels spread over −5 … 25 dB, three alarms (two overlapping:
/// the lower one applies) and a predicted order.
fn spectrum_case() -> (Vec<wheel_polygon_core::measured::OrderLevel>, Vec<wheel_polygon_app::measured::Alarm>, Vec<wheel_polygon_app::measured::PredictedOrder>) {
    use wheel_polygon_app::measured::{parse_alarms, Alarm, PredictedOrder};
    let orders = (1..=30u32)
        .map(|o| wheel_polygon_core::measured::OrderLevel { order: o, amplitude_um: 1.0, phase_rad: 0.0, level_db: f64::from((o * 7) % 31) - 5.0, wavelength_mm: None })
        .collect();
    let alarms: Vec<Alarm> = parse_alarms("1-10: 10; 11-30: 15; 20-25: 8").unwrap();
    let predicted = vec![PredictedOrder { order: 20, frequency_hz: 580.0, exact_order: 20.1, status: wheel_polygon_app::calculator::Status::On }];
    (orders, alarms, predicted)
}

#[test]
fn spectrum_bars_over_their_alarm_are_critical_and_the_others_normal() {
    use wheel_polygon_app::plot::profile::spectrum_svg;
    let (orders, alarms, predicted) = spectrum_case();
    // Over the alarm: above the lowest level of the alarms that cover the order.
    let alarm_of = |o: u32| alarms.iter().filter(|a| (a.order_min..=a.order_max).contains(&o)).map(|a| a.level_db).fold(f64::INFINITY, f64::min);
    let expected: Vec<u32> = orders.iter().filter(|o| o.level_db > alarm_of(o.order)).map(|o| o.order).collect();
    assert_eq!(expected, vec![3, 4, 7, 8, 12, 13, 17, 20, 21, 22, 25, 26, 30]);
    // Order 20 (11 dB) is under the 15 dB alarm but over 20-25's 8 dB; order 24 sits on it (8 dB).
    assert_eq!((orders[19].level_db, orders[23].level_db), (11.0, 8.0));
    for (w, h) in [(360, 200), (800, 400)] {
        let svg = spectrum_svg(&orders, &predicted, &alarms, w, h).unwrap();
        let (left, top, right, bottom) = mesh_rect(&svg);
        let bars: Vec<(u32, String)> = svg_rects(&svg)
            .into_iter()
            .filter(|r| r.4 == "#B3261E" || r.4 == "#0072B2")
            .filter(|r| r.1 >= top - 0.5 && r.1 + r.3 <= bottom + 0.5)
            .map(|r| (((r.0 + r.2 / 2.0 - left) / (right - left) * 31.0).round() as u32, r.4))
            .collect();
        assert_eq!(bars.len(), 30, "{w} px: {bars:?}");
        for (order, fill) in &bars {
            let want = if expected.contains(order) { "#B3261E" } else { "#0072B2" };
            assert_eq!(fill, want, "{w} px: order {order}");
        }
        // The legend names the critical colour, below the plot.
        let texts = svg_texts(&svg);
        let t = texts.iter().find(|t| t.text == "over your alarm").expect("legend entry");
        assert!(t.y > bottom, "{w} px: the legend lies on the plot");
        let swatch = svg_rects(&svg).into_iter().find(|r| r.4 == "#B3261E" && r.1 > bottom && r.0 < t.x && (r.1 - t.y).abs() < 12.0);
        assert!(swatch.is_some(), "{w} px: no critical swatch beside 'over your alarm'");
    }
}

#[test]
fn spectrum_alarm_labels_stand_above_their_lines() {
    use wheel_polygon_app::plot::profile::spectrum_svg;
    let (orders, alarms, predicted) = spectrum_case();
    for (w, h) in [(360, 200), (450, 225), (1000, 500)] {
        let svg = spectrum_svg(&orders, &predicted, &alarms, w, h).unwrap();
        let (_, top, _, bottom) = mesh_rect(&svg);
        let texts = svg_texts(&svg);
        let lines: Vec<SvgLine> = svg_polylines(&svg).into_iter().filter(|l| l.stroke == "#E69F00" && l.points.iter().all(|p| p.1 < bottom)).collect();
        assert_eq!(lines.len(), alarms.len(), "{w} px");
        for a in &alarms {
            let t = texts.iter().find(|t| t.text == format!("alarm {} dB", a.level_db)).unwrap();
            let b = drawn_box(t, layout_width(t));
            // Its own line: the one its left end sits over.
            let line = lines
                .iter()
                .filter(|l| l.points[0].0 - 3.0 <= b.0 && b.0 < l.points[1].0)
                .min_by(|p, q| (p.points[0].1 - b.3).abs().total_cmp(&(q.points[0].1 - b.3).abs()))
                .unwrap_or_else(|| panic!("{w} px: no line under '{}'", t.text));
            let y = line.points[0].1;
            // Above the 2 px line, not struck through by it, and inside the plot.
            assert!(b.3 <= y - 1.0, "{w} px: '{}' bottom {:.1} reaches its line at {y}", t.text, b.3);
            assert!(b.3 >= y - 20.0, "{w} px: '{}' floats far from its line", t.text);
            assert!(b.1 >= top - 1.0, "{w} px: '{}' sticks out of the plot", t.text);
        }
    }
}
