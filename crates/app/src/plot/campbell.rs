//! The Campbell diagram over train speed: each mode's damped frequency, the
//! excitation lines N · f2 of the chosen orders, and the crossings of the
//! constant-frequency mode with them marked as critical speeds.
//!
//! The legend stands outside the plot: beside it on the right when the chart is
//! wide enough ([`SIDE_LEGEND_MIN_WIDTH_PX`]), the column takes at most a third
//! of it and the entries fit its height,
//! otherwise below it in as many columns as fit, the document growing by its
//! rows. Each mode has its own colour and dash ([`super::series_style`]).

use std::f64::consts::PI;

use plotters::prelude::*;

use super::{check_size, draw_error, fit_title, run_priority, series_style, text_box, thin_labels, LabelBox, Legend, Swatch, CRITICAL};
use crate::wheelset::TrainCampbell;
use wheel_polygon_core::error::{Error, Errors};

/// The narrowest chart that gets its legend beside the plot, px.
pub const SIDE_LEGEND_MIN_WIDTH_PX: u32 = 900;
/// Type sizes: legend, excitation-line and crossing labels, px.
const LEGEND_PX: u32 = 12;
const LABEL_PX: u32 = 11;
/// Least space between two labels, px.
const LABEL_GAP_PX: f64 = 2.0;

/// Draws the Campbell diagram: the plot `width_px` × `height_px` (less a column on
/// the right for the legend on a wide chart), or, with the legend below, a
/// document taller than `height_px` by the legend's rows.
pub fn campbell_svg(c: &TrainCampbell, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let (v0, v1) = match (c.speeds_kmh.first(), c.speeds_kmh.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        _ => return Err(Error::new("speeds_kmh", "the Campbell diagram needs rising speeds").into()),
    };
    let fmax = c.modes.iter().flat_map(|m| m.frequencies_hz.iter().copied()).fold(0.0, f64::max) * 1.08;
    let fmax = if fmax.is_finite() && fmax > 0.0 { fmax } else { 1.0 };
    let d_m = c.diameter_mm * 1e-3;
    let f2 = |v: f64| v / 3.6 / (PI * d_m);
    let width_of = |i: usize| if Some(i) == c.tracked_mode { 3 } else { 2 };
    let mut legend = Legend::new(
        c.modes.iter().enumerate().map(|(i, m)| (m.label.clone(), Swatch::Line(series_style(i), width_of(i)))).collect(),
        LEGEND_PX,
        w,
    );
    let margin = 12u32;
    // Beside the plot only when the column leaves the plot most of the width.
    let side = w >= SIDE_LEGEND_MIN_WIDTH_PX && 3 * legend.column_width() <= w && {
        let mut one = legend.clone();
        one.fit(0);
        one.height() + 2 * margin <= h
    };
    let (plot_w, total_h) = if side {
        legend.fit(0);
        (w - legend.column_width(), h)
    } else {
        (w, h + legend.height())
    };
    // Room on the right for the excitation lines' labels where they leave the plot.
    let order_label_w = text_box(&format!("{}×", c.orders[1].max(c.orders[0])), LABEL_PX).0.ceil() as u32 + 4;
    let (title, title_px) = fit_title(&[&format!("Campbell diagram at D = {} mm", c.diameter_mm), &format!("Campbell, D = {} mm", c.diameter_mm)], 18, plot_w.saturating_sub(2 * margin));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, total_h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (main, legend_area) = if side { root.split_horizontally(plot_w) } else { root.split_vertically(h) };
        let mut chart = ChartBuilder::on(&main)
            .caption(title, ("sans-serif", title_px))
            .margin(margin)
            .margin_right(margin.max(order_label_w))
            .x_label_area_size(46)
            .y_label_area_size(60)
            .build_cartesian_2d(v0..v1, 0.0..fmax)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("Speed (km/h)")
            .y_desc("Frequency (Hz)")
            .label_style(("sans-serif", 13))
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|f| format!("{f:.0}"))
            .axis_desc_style(("sans-serif", 14))
            .max_light_lines(1)
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(draw_error)?;
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        // Excitation lines N · f2, labelled where they leave the plot: beside the
        // right edge, or under the top edge; labels thinned so none overlaps.
        let grey = RGBColor(150, 150, 150);
        let mut order_labels: Vec<(String, LabelBox)> = Vec::new();
        for n in c.orders[0]..=c.orders[1] {
            let nf = |v: f64| f64::from(n) * f2(v);
            let v_end = if nf(v1) > fmax { (fmax / (f64::from(n) * f2(1.0))).min(v1) } else { v1 };
            if v_end <= v0 {
                continue;
            }
            chart.draw_series(LineSeries::new([(v0, nf(v0)), (v_end, nf(v_end))], grey.stroke_width(1))).map_err(draw_error)?;
            let text = format!("{n}×");
            let (tw, th) = text_box(&text, LABEL_PX);
            let (px, py) = chart.backend_coord(&(v_end, nf(v_end)));
            let (px, py) = (f64::from(px), f64::from(py));
            let b = if v_end < v1 {
                LabelBox { x: (px - tw / 2.0).max(f64::from(xr.start)), y: f64::from(yr.start) + 2.0, w: tw, h: th }
            } else {
                LabelBox { x: px + 3.0, y: (py - th / 2.0).max(f64::from(yr.start)), w: tw, h: th }
            };
            order_labels.push((text, b));
        }
        let boxes: Vec<LabelBox> = order_labels.iter().map(|l| l.1).collect();
        let kept_orders = thin_labels(&boxes, &run_priority(boxes.len(), None), &[], LABEL_GAP_PX);
        for &k in &kept_orders {
            let (text, b) = &order_labels[k];
            root.draw(&Text::new(text.clone(), (b.x.round() as i32, b.y.round() as i32), ("sans-serif", LABEL_PX).into_font().color(&grey)))
                .map_err(draw_error)?;
        }
        for (i, m) in c.modes.iter().enumerate() {
            series_style(i).draw(&mut chart, c.speeds_kmh.iter().copied().zip(m.frequencies_hz.iter().copied()), width_of(i))?;
        }
        // Crossings: a circle each, and its order below-left of it where that
        // label clears the others (lowest and highest order first).
        let mut crossing_labels: Vec<(String, LabelBox)> = Vec::new();
        let mut sorted: Vec<&crate::wheelset::Crossing> = c.crossings.iter().collect();
        wheel_polygon_core::sorting::sort_by_key(&mut sorted, |x| x.order);
        for x in &sorted {
            chart
                .draw_series([EmptyElement::at((x.speed_kmh, x.frequency_hz)) + Circle::new((0, 0), 5, CRITICAL.stroke_width(2))])
                .map_err(draw_error)?;
            let text = format!("N={}", x.order);
            let (tw, th) = text_box(&text, LABEL_PX);
            let (px, py) = chart.backend_coord(&(x.speed_kmh, x.frequency_hz));
            crossing_labels.push((text, LabelBox { x: f64::from(px) - 8.0, y: f64::from(py) + 8.0, w: tw, h: th }));
        }
        let boxes: Vec<LabelBox> = crossing_labels.iter().map(|l| l.1).collect();
        let blocked: Vec<LabelBox> = kept_orders.iter().map(|&k| order_labels[k].1).collect();
        for k in thin_labels(&boxes, &run_priority(boxes.len(), None), &blocked, LABEL_GAP_PX) {
            let (text, b) = &crossing_labels[k];
            root.draw(&Text::new(text.clone(), (b.x.round() as i32, b.y.round() as i32), ("sans-serif", LABEL_PX).into_font().color(&CRITICAL)))
                .map_err(draw_error)?;
        }
        if side {
            // Beside the plot, its rows from the plot's top.
            let top = yr.start.max(0);
            let (_, below_top) = legend_area.split_vertically(top as u32);
            legend.draw(&below_top, 8)?;
        } else {
            legend.draw(&legend_area, xr.start)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wheelset::CampbellRow;
    use wheel_polygon_core::rotor::modal::{Family, ModeKey, Plane, Whirl};

    fn diagram(labels: &[String]) -> TrainCampbell {
        TrainCampbell {
            diameter_mm: 920.0,
            speeds_kmh: vec![200.0, 300.0, 380.0],
            speeds_rpm: vec![1000.0, 1500.0, 1900.0],
            modes: labels
                .iter()
                .enumerate()
                .map(|(i, l)| CampbellRow {
                    key: ModeKey::new(Plane::Vertical, Family::Bending, i as u32 + 1),
                    label: l.clone(),
                    frequencies_hz: vec![100.0 * (i + 1) as f64; 3],
                    whirl: vec![Whirl::Forward; 3],
                    log_dec: vec![0.0; 3],
                })
                .collect(),
            tracked_mode: None,
            on_track: true,
            contact_damping_n_s_per_m: vec![2.4e5; 3],
            orders: [15, 30],
            crossings: Vec::new(),
        }
    }

    #[test]
    fn the_legend_goes_below_when_its_column_would_crowd_the_plot() {
        // A diagram read back from JSON may carry any label: a very long one keeps
        // the legend below, and nothing panics.
        let long = vec!["a".repeat(400), "b".to_string()];
        let svg = campbell_svg(&diagram(&long), 1000, 600).unwrap();
        let height: u32 = svg.split("height=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        assert!(height > 600, "legend below: {height}");
        // Short labels at 1000 px: beside the plot, the document as tall as asked.
        let short = vec!["vertical bending 1".to_string(), "vertical bending 2".to_string()];
        let svg = campbell_svg(&diagram(&short), 1000, 600).unwrap();
        assert!(svg.starts_with("<svg width=\"1000\" height=\"600\""), "{}", &svg[..60]);
        // No modes at all: an empty legend, still a chart.
        assert!(campbell_svg(&diagram(&[]), 360, 216).is_ok());
    }
}
