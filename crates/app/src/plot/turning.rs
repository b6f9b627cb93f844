//! The re-profiling planner's chart: clear wear (diameter wear until the wheel
//! enters a band) against the cut, one bar per candidate coloured by its status,
//! the recommended candidate marked.

use plotters::prelude::*;

use super::{svg_with_legend, check_size, draw_error, fit_title, Legend, Swatch, CRITICAL};
use crate::decisions::Status;
use crate::turning::PlanReport;
use wheel_polygon_core::error::{Error, Errors};

/// The colour of a status: on red, near orange, clear green (Okabe–Ito).
pub(crate) fn status_colour(s: Status) -> RGBColor {
    match s {
        Status::On => CRITICAL,
        Status::Near => RGBColor(230, 159, 0),
        Status::Clear => RGBColor(0, 158, 115),
    }
}

/// Clear wear against cut for a plan, as an SVG document `width_px` wide: the chart
/// `height_px` tall and the legend below it.
pub fn turning_svg(r: &PlanReport, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let c = &r.candidates;
    if c.is_empty() {
        return Err(Error::new("candidates", "no candidate diameter to draw").into());
    }
    let x0 = c[0].cut_mm;
    let x1 = c[c.len() - 1].cut_mm;
    let step = if c.len() > 1 { (x1 - x0) / (c.len() - 1) as f64 } else { 1.0 };
    let (xa, xb) = (x0 - step / 2.0, x1 + step / 2.0);
    let top = c.iter().map(|k| k.clear_wear_mm).fold(0.0, f64::max).max(1.0) * 1.15;
    let legend = Legend::new(
        [Status::On, Status::Near, Status::Clear]
            .iter()
            .map(|&s| (format!("{} a band", match s { Status::On => "on", Status::Near => "near", Status::Clear => "clear of" }), Swatch::Block(status_colour(s).mix(0.85))))
            .collect(),
        13,
        w,
    );
    svg_with_legend(w, h, &legend, |_, upper| {
        let (title, title_px) = fit_title(&["Re-profiling: clear wear after each cut", "Clear wear after each cut"], 17, w - 24);
        let mut chart = ChartBuilder::on(upper)
            .caption(title, ("sans-serif", title_px))
            .margin(12)
            .x_label_area_size(46)
            .y_label_area_size(60)
            .build_cartesian_2d(xa..xb, 0.0..top)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("Cut (mm of diameter)")
            .y_desc("Clear wear (mm of diameter)")
            .x_label_formatter(&|v| format!("{v:.1}"))
            .y_label_formatter(&|v| if top < 10.0 { format!("{v:.1}") } else { format!("{v:.0}") })
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(draw_error)?;
        let half = step * 0.4;
        chart
            .draw_series(c.iter().map(|k| {
                let (a, b) = (k.cut_mm - half, k.cut_mm + half);
                // A candidate on a band has no clear wear: a thin red mark at 0 shows it.
                let y = if k.clear_wear_mm > 0.0 { k.clear_wear_mm } else { top * 0.01 };
                Rectangle::new([(a, 0.0), (b, y)], status_colour(k.status).mix(0.85).filled())
            }))
            .map_err(draw_error)?;
        let rec = &r.recommended;
        if let Some(k) = c.iter().find(|k| k.diameter_mm == rec.diameter_mm) {
            let y = k.clear_wear_mm;
            chart
                .draw_series([Rectangle::new([(k.cut_mm - half, 0.0), (k.cut_mm + half, y.max(top * 0.01))], BLACK.stroke_width(2))])
                .map_err(draw_error)?;
            let text = format!("turn to {:.1} mm", k.diameter_mm);
            let (px, _) = chart.backend_coord(&(k.cut_mm, y));
            let (tw, _) = super::text_box(&text, 13);
            let (xr, _) = chart.plotting_area().get_pixel_range();
            // The label above the bar, kept inside the plot.
            let x = (f64::from(px) - tw / 2.0).clamp(f64::from(xr.start), f64::from(xr.end) - tw);
            let (_, py) = chart.backend_coord(&(k.cut_mm, (y + top * 0.04).min(top * 0.93)));
            upper.draw(&Text::new(text, (x.round() as i32, py - 14), ("sans-serif", 13))).map_err(draw_error)?;
        }
        Ok(12)
    })
}
