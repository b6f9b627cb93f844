//! The danger map: wheel diameter (new → limit) along x, speed along y, one
//! shaded band per integer order N where N · f2 lies within f1 ± tolerance,
//! labelled "N=…", and the operating point marked.
//!
//! In (D, v) the critical line v_N = π D f1 / N is a straight line through the
//! origin, so each band is a wedge between two such lines, clipped to the window.

use std::f64::consts::PI;

use plotters::prelude::*;

use super::{svg_with_legend, check_size, clip_polygon, CRITICAL, draw_error, fit_title, place_labels, runs_priority, text_box, LabelBox, Legend, Swatch, SERIES_COLOURS};
use crate::calculator::CalculatorInput;
use wheel_polygon_core::error::Errors;

/// Speed in km/h on order N's line at diameter `d_mm` for frequency `f_hz`.
fn line_kmh(d_mm: f64, f_hz: f64, n: u32) -> f64 {
    3.6 * PI * (d_mm * 1e-3) * f_hz / f64::from(n)
}

/// One band as drawn: its order, frequency and clipped outline in (D mm, v km/h).
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    pub order: u32,
    pub frequency_hz: f64,
    pub outline: Vec<(f64, f64)>,
    /// Where the label sits on the visible part of the centre line: its middle for
    /// one f1; with several, the i-th f1's labels at (i + 1) / (count + 1) of the way
    /// from the new wheel to the limit, so the families' labels stand apart.
    pub label_at: Option<(f64, f64)>,
}

/// The bands visible in the window of `input` (diameter range × speed range),
/// for each f1's orders ([`CalculatorInput::orders`]).
pub fn bands(input: &CalculatorInput) -> Vec<Band> {
    let (dl, dn) = (input.diameter_limit_mm, input.diameter_new_mm);
    let (vmin, vmax) = (input.speed_min_kmh, input.speed_max_kmh);
    let tol = input.tolerance_hz;
    let mut out = Vec::new();
    let count = input.frequencies_hz.len();
    for span in input.orders() {
        let f = span.frequency_hz;
        let fi = input.frequencies_hz.iter().position(|&x| x == f).unwrap_or(0);
        let along = (fi + 1) as f64 / (count + 1) as f64;
        for n in span.order_min..=span.order_max {
            let lo = |d| line_kmh(d, (f - tol).max(0.0), n);
            let hi = |d| line_kmh(d, f + tol, n);
            let wedge = [(dn, lo(dn)), (dl, lo(dl)), (dl, hi(dl)), (dn, hi(dn))];
            let outline = clip_polygon(&wedge, dl, dn, vmin, vmax);
            // Visible part of the centre line v = k D.
            let k = line_kmh(1.0, f, n);
            let (a, b) = ((vmin / k).max(dl), (vmax / k).min(dn));
            let label_at = (a < b).then(|| {
                let d = b - along * (b - a);
                (d, k * d)
            });
            if outline.len() >= 3 || label_at.is_some() {
                out.push(Band {
                    order: n,
                    frequency_hz: f,
                    outline,
                    label_at,
                });
            }
        }
    }
    out
}


/// Type size of the band labels and the operating point's label, px.
const LABEL_PX: u32 = 14;
/// Least space between two labels, px.
const LABEL_GAP_PX: f64 = 2.0;

/// Draws the danger map for checked input as an SVG document `width_px` wide: the
/// map `height_px` tall and its legend (one entry per f1) below it, so the document
/// is taller than `height_px` by the legend's rows. Band labels that would overlap
/// another label are left out (see [`super::thin_labels`]).
pub fn danger_map_svg(
    input: &CalculatorInput,
    width_px: u32,
    height_px: u32,
) -> Result<String, Errors> {
    input.validate()?;
    let (w, h) = check_size(width_px, height_px)?;
    let bands = bands(input);
    let (dl, dn) = (input.diameter_limit_mm, input.diameter_new_mm);
    let (vmin, vmax) = (input.speed_min_kmh, input.speed_max_kmh);
    let life = if (vmin..=vmax).contains(&input.speed_kmh) {
        crate::decisions::life(dn, dl, input.speed_kmh, &input.frequencies_hz, input.tolerance_hz)
    } else {
        crate::decisions::Life { new_mm: dn, limit_mm: dl, speed_kmh: input.speed_kmh, bands: Vec::new(), in_band_fraction: 0.0 }
    };
    let colour_of = |fi: usize| {
        let (r, g, b) = SERIES_COLOURS[fi % SERIES_COLOURS.len()];
        RGBColor(r, g, b)
    };
    let legend = Legend::new(
        input
            .frequencies_hz
            .iter()
            .enumerate()
            .map(|(fi, f)| (format!("f1 = {f} Hz ± {} Hz", input.tolerance_hz), Swatch::Block(colour_of(fi).mix(0.5))))
            .chain(
                // The wheel's life at the cruise speed, its stretches inside bands marked.
                (!life.bands.is_empty())
                    .then(|| (format!("life at {} km/h inside a band ({:.0}%)", crate::fields::text(input.speed_kmh), 100.0 * life.in_band_fraction), Swatch::Block(CRITICAL.mix(0.9))))
                    .into_iter(),
            )
            .collect(),
        LABEL_PX,
        w,
    );
    let margin = 12;
    let (title, title_px) = fit_title(&["Danger map: critical speed bands by wheel diameter", "Critical speed bands"], 20, w - 2 * margin);
    svg_with_legend(w, h, &legend, |root, upper| {
        // x is −D so that the axis runs from the new wheel (left) to the limit (right).
        let mut chart = ChartBuilder::on(upper)
            .caption(title, ("sans-serif", title_px))
            .margin(margin)
            .x_label_area_size(52)
            .y_label_area_size(64)
            .build_cartesian_2d(-dn..-dl, vmin..vmax)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("Wheel diameter (mm), new → limit")
            .y_desc("Speed (km/h)")
            .x_label_formatter(&|x| format!("{:.0}", -x))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .max_light_lines(1)
            .light_line_style(RGBColor(240, 240, 240))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(draw_error)?;
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        let plot = LabelBox { x: f64::from(xr.start), y: f64::from(yr.start), w: f64::from(xr.end - xr.start), h: f64::from(yr.end - yr.start) };

        for (fi, &f) in input.frequencies_hz.iter().enumerate() {
            let colour = colour_of(fi);
            chart
                .draw_series(bands.iter().filter(|b| b.frequency_hz == f && b.outline.len() >= 3).map(|b| {
                    let pts: Vec<(f64, f64)> = b.outline.iter().map(|&(d, v)| (-d, v)).collect();
                    let shade = if b.order % 2 == 0 { 0.30 } else { 0.20 };
                    Polygon::new(pts, colour.mix(shade).filled())
                }))
                .map_err(draw_error)?;
            for b in bands.iter().filter(|b| b.frequency_hz == f) {
                let k = line_kmh(1.0, f, b.order);
                let seg = [(dn, k * dn), (dl, k * dl)];
                let clipped = clip_polygon(&[seg[0], seg[1], seg[1]], dl, dn, vmin, vmax);
                if clipped.len() >= 2 {
                    chart
                        .draw_series(LineSeries::new(
                            clipped.iter().map(|&(d, v)| (-d, v)),
                            colour.stroke_width(1),
                        ))
                        .map_err(draw_error)?;
                }
            }
        }

        // Cruise speed across the wheel's life, and the operating point with its
        // label beside it (to its left near the right edge, below it near the top).
        let (d, v) = (input.diameter_mm, input.speed_kmh);
        if (vmin..=vmax).contains(&v) {
            chart
                .draw_series(LineSeries::new(
                    [(-dn, v), (-dl, v)],
                    RGBColor(90, 90, 90).stroke_width(1),
                ))
                .map_err(draw_error)?;
            for b in &life.bands {
                chart
                    .draw_series(LineSeries::new([(-b.from_diameter_mm, v), (-b.to_diameter_mm, v)], CRITICAL.stroke_width(5)))
                    .map_err(draw_error)?;
            }
        }
        let mut blocked = Vec::new();
        if (dl..=dn).contains(&d) && (vmin..=vmax).contains(&v) {
            let text = format!("{d} mm, {v} km/h");
            let (tw, th) = text_box(&text, LABEL_PX);
            let (px, py) = chart.backend_coord(&(-d, v));
            let (px, py) = (f64::from(px), f64::from(py));
            let x = if px + 10.0 + tw <= plot.x + plot.w { px + 10.0 } else { (px - 10.0 - tw).max(plot.x) };
            let y = if py - 20.0 >= plot.y { py - 20.0 } else { py + 8.0 };
            let label = LabelBox { x, y, w: tw, h: th };
            chart
                .draw_series([EmptyElement::at((-d, v)) + Circle::new((0, 0), 6, BLACK.stroke_width(2))])
                .map_err(draw_error)?;
            root.draw(&Text::new(text, (x.round() as i32, y.round() as i32), ("sans-serif", LABEL_PX))).map_err(draw_error)?;
            // The circle too, so no band label hides the point.
            blocked.push(LabelBox { x: px - 8.0, y: py - 8.0, w: 16.0, h: 16.0 });
            blocked.push(label);
        }

        // Band labels: each at its place on its centre line (`Band::label_at`),
        // moved inside the plot if it would stick out, and thinned so none overlaps
        // another: per f1 the lowest and highest order and the order nearest the
        // operating point first, then every other order, then the rest. Those
        // first three may also move along their line to find room.
        let mut labels = Vec::new();
        let mut candidates: Vec<Vec<LabelBox>> = Vec::new();
        let mut runs = Vec::new();
        for (fi, &f) in input.frequencies_hz.iter().enumerate() {
            let m = f * std::f64::consts::PI * (d * 1e-3) / (v / 3.6);
            let mine: Vec<&Band> = bands.iter().filter(|b| b.frequency_hz == f && b.label_at.is_some()).collect();
            let favourite = (0..mine.len()).min_by(|&i, &j| (f64::from(mine[i].order) - m).abs().total_cmp(&(f64::from(mine[j].order) - m).abs()));
            let anchors = super::run_stages(mine.len(), favourite)[0].clone();
            let mut idx = Vec::new();
            for (i, b) in mine.iter().enumerate() {
                let text = format!("N={}", b.order);
                let (tw, th) = text_box(&text, LABEL_PX);
                let place = |(bd, bv): (f64, f64)| {
                    let (px, py) = chart.backend_coord(&(-bd, bv));
                    let x = f64::from(px).min(plot.x + plot.w - tw).max(plot.x);
                    let y = f64::from(py).min(plot.y + plot.h - th).max(plot.y);
                    LabelBox { x, y, w: tw, h: th }
                };
                let mut options = vec![place(b.label_at.unwrap_or_default())];
                if anchors.contains(&i) {
                    // The visible part of the centre line v = k D, D from lo to hi.
                    let k = line_kmh(1.0, f, b.order);
                    let (lo, hi) = ((vmin / k).max(dl), (vmax / k).min(dn));
                    options.extend([0.15, 0.3, 0.5, 0.7, 0.85].map(|t| place((hi - t * (hi - lo), k * (hi - t * (hi - lo))))));
                }
                idx.push(labels.len());
                labels.push((text, fi));
                candidates.push(options);
            }
            runs.push((idx, favourite));
        }
        for (k, b) in place_labels(&candidates, &runs_priority(&runs), &blocked, LABEL_GAP_PX) {
            let (text, fi) = &labels[k];
            root.draw(&Text::new(
                text.clone(),
                (b.x.round() as i32, b.y.round() as i32),
                ("sans-serif", LABEL_PX).into_font().color(&colour_of(*fi).mix(0.95)),
            ))
            .map_err(draw_error)?;
        }
        Ok(plot.x as i32)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_window_has_the_expected_orders() {
        // 920 → 830 mm, 200–380 km/h, 580 ± 5 Hz: v_N spans 5438/N … 6035/N km/h,
        // so orders 15 (362–402 km/h) to 30 (181–201 km/h) all reach the window.
        let input = CalculatorInput::default();
        let orders: Vec<u32> = bands(&input).iter().map(|b| b.order).collect();
        assert_eq!(orders, (15..=30).collect::<Vec<_>>());
        // Order 20's centre line passes 300 km/h at D_20 = 914.68 mm: the label lies on it.
        let b20 = bands(&input).into_iter().find(|b| b.order == 20).unwrap();
        let (d, v) = b20.label_at.unwrap();
        assert!((v - line_kmh(d, 580.0, 20)).abs() < 1e-9);
    }

    #[test]
    fn a_second_f1_brings_its_own_orders() {
        // 300 Hz in the same window: v_N spans 2813/N … 3122/N km/h, so orders 8
        // (352–390 km/h) to 15 (188–208 km/h) reach it.
        let input = CalculatorInput { frequencies_hz: vec![580.0, 300.0], ..Default::default() };
        let orders = |f: f64| bands(&input).iter().filter(|b| b.frequency_hz == f).map(|b| b.order).collect::<Vec<_>>();
        assert_eq!(orders(580.0), (15..=30).collect::<Vec<_>>());
        assert_eq!(orders(300.0), (8..=15).collect::<Vec<_>>());
        assert!(bands(&input).iter().all(|b| b.outline.len() >= 3));
        // A typed range is used as typed for both: 300 Hz's orders 18-20 run below
        // 200 km/h (156-173 km/h at 920 mm), so only 580 Hz's bands show.
        let typed = CalculatorInput { order_min: Some(18), order_max: Some(20), ..input };
        assert_eq!(bands(&typed).iter().map(|b| b.order).collect::<Vec<_>>(), vec![18, 19, 20]);
    }

    #[test]
    fn svg_carries_labels_axes_and_point() {
        let svg = danger_map_svg(&CalculatorInput::default(), 1000, 600).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..60]);
        // 1000 px wide: room for every label.
        for n in 15..=30 {
            assert!(svg.contains(&format!("\nN={n}\n")), "N={n} missing");
        }
        assert!(svg.contains("Speed (km/h)"));
        assert!(svg.contains("Wheel diameter (mm), new → limit"));
        assert!(svg.contains("920 mm, 300 km/h"));
        assert!(svg.contains("f1 = 580 Hz ± 5 Hz"));
        assert!(svg.contains("Danger map: critical speed bands by wheel diameter"));
        // 380 px: the lowest and highest orders and the one at the operating point
        // (m = 20.1) stay, some others go; the short title.
        let svg = danger_map_svg(&CalculatorInput::default(), 380, 228).unwrap();
        for n in [15, 20, 30] {
            assert!(svg.contains(&format!("\nN={n}\n")), "N={n} missing");
        }
        assert!((15..=30).any(|n| !svg.contains(&format!("\nN={n}\n"))));
        assert!(svg.contains("\nCritical speed bands\n"));
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        let bad = CalculatorInput {
            speed_min_kmh: f64::NAN,
            ..Default::default()
        };
        assert!(danger_map_svg(&bad, 800, 500).is_err());
        assert!(danger_map_svg(&CalculatorInput::default(), 10, 500).is_err());
    }
}
