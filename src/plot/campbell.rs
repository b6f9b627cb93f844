//! The Campbell diagram over train speed: each mode's damped frequency, the
//! excitation lines N · f2 of the chosen orders, and the crossings of the
//! constant-frequency mode with them marked as critical speeds.

use std::f64::consts::PI;

use plotters::prelude::*;

use super::{check_size, draw_error, SERIES_COLOURS};
use crate::error::{Error, Errors};
use crate::app::wheelset::TrainCampbell;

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
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("Campbell diagram at D = {} mm", c.diameter_mm), ("sans-serif", 18))
            .margin(12)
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
        // Excitation lines N · f2, labelled where they leave the plot.
        let grey = RGBColor(150, 150, 150);
        for n in c.orders[0]..=c.orders[1] {
            let nf = |v: f64| f64::from(n) * f2(v);
            let v_end = if nf(v1) > fmax { (fmax / (f64::from(n) * f2(1.0))).min(v1) } else { v1 };
            if v_end <= v0 {
                continue;
            }
            chart.draw_series(LineSeries::new([(v0, nf(v0)), (v_end, nf(v_end))], grey.stroke_width(1))).map_err(draw_error)?;
            chart
                .draw_series(std::iter::once(Text::new(format!("{n}×"), (v_end, nf(v_end)), ("sans-serif", 11).into_font().color(&grey))))
                .map_err(draw_error)?;
        }
        for (i, m) in c.modes.iter().enumerate() {
            let (r, g, b) = SERIES_COLOURS[i % SERIES_COLOURS.len()];
            let colour = RGBColor(r, g, b);
            let width = if Some(i) == c.tracked_mode { 3 } else { 2 };
            chart
                .draw_series(LineSeries::new(c.speeds_kmh.iter().copied().zip(m.frequencies_hz.iter().copied()), colour.stroke_width(width)))
                .map_err(draw_error)?
                .label(m.label.clone())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], colour.stroke_width(width)));
        }
        let mark = RGBColor(179, 38, 30);
        for x in &c.crossings {
            chart
                .draw_series([EmptyElement::at((x.speed_kmh, x.frequency_hz))
                    + Circle::new((0, 0), 5, mark.stroke_width(2))
                    + Text::new(format!("N={}", x.order), (-8, 8), ("sans-serif", 11).into_font().color(&mark))])
                .map_err(draw_error)?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(180, 180, 180))
            .label_font(("sans-serif", 11))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}
