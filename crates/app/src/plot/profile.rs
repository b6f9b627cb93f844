//! Charts of a measured profile: the wheel as a polar plot with the deviation
//! exaggerated by a stated factor, the deviation over angle, and the order
//! spectrum as bars with the predicted orders and the alarm levels marked.

use std::f64::consts::PI;

use plotters::prelude::*;

use super::{order_axes, svg_with_legend, check_size, draw_error, fit_title, text_box, Dash, Legend, SeriesStyle, Swatch, CRITICAL};
use wheel_polygon_core::error::{Error, Errors};
use crate::measured::{exceedances, Alarm, OrderLevel, PredictedOrder};
pub use crate::measured::{exaggeration_for, exaggeration_text};

fn check_profile(profile_um: &[f64]) -> Result<(), Errors> {
    if profile_um.len() < 8 || profile_um.iter().any(|v| !v.is_finite()) {
        return Err(Error::new("profile", "the profile needs at least 8 finite points").into());
    }
    Ok(())
}

/// The wheel's outline, deviation × `exaggeration` on a unit circle.
/// `exaggeration` None chooses one that makes the largest deviation 15 % of the radius.
pub fn polar_svg(profile_um: &[f64], diameter_mm: f64, exaggeration: Option<f64>, width_px: u32) -> Result<(String, f64), Errors> {
    polar_svg_titled(profile_um, diameter_mm, exaggeration, "Measured profile", width_px)
}

/// As `polar_svg`, with the caption's first words given ("… , deviation × k" follows).
pub fn polar_svg_titled(profile_um: &[f64], diameter_mm: f64, exaggeration: Option<f64>, title: &str, width_px: u32) -> Result<(String, f64), Errors> {
    check_profile(profile_um)?;
    let (w, _) = check_size(width_px, width_px)?;
    let radius_um = diameter_mm * 500.0;
    let peak = profile_um.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let k = exaggeration.unwrap_or_else(|| exaggeration_for(peak, diameter_mm));
    if !(k.is_finite() && k > 0.0) {
        return Err(Error::new("exaggeration", "the exaggeration factor must be a positive number").into());
    }
    let n = profile_um.len();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, w)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let k_text = exaggeration_text(k);
        let (caption, caption_px) = fit_title(&[&format!("{title}, deviation × {k_text}"), &format!("{title}, × {k_text}")], 15, w - 24);
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", caption_px))
            .margin(12)
            .build_cartesian_2d(-1.25..1.25, -1.25..1.25)
            .map_err(draw_error)?;
        let grey = RGBColor(190, 190, 190);
        chart
            .draw_series(LineSeries::new((0..=360).map(|i| { let t = f64::from(i).to_radians(); (t.cos(), t.sin()) }), grey.stroke_width(1)))
            .map_err(draw_error)?;
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|i| {
                let t = 2.0 * PI * (i % n) as f64 / n as f64;
                let r = 1.0 + k * profile_um[i % n] / radius_um;
                (r * t.cos(), r * t.sin())
            })
            .collect();
        chart.draw_series(LineSeries::new(pts, RGBColor(0, 114, 178).stroke_width(2))).map_err(draw_error)?;
        for (deg, label) in [(0.0, "0°"), (90.0, "90°"), (180.0, "180°"), (270.0, "270°")] {
            let t: f64 = f64::to_radians(deg);
            chart
                .draw_series(std::iter::once(Text::new(label, (1.15 * t.cos() - 0.05, 1.15 * t.sin()), ("sans-serif", 12))))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok((svg, k))
}

/// Deviation over the angle, µm.
pub fn line_svg(profile_um: &[f64], width_px: u32, height_px: u32) -> Result<String, Errors> {
    check_profile(profile_um)?;
    let (w, h) = check_size(width_px, height_px)?;
    let n = profile_um.len();
    let peak = profile_um.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-3) * 1.1;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (title, title_px) = fit_title(&["Radial deviation around the wheel", "Radial deviation"], 15, w - 20);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", title_px))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..360.0, -peak..peak)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("Angle (°)")
            .y_desc("Deviation (µm)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 12))
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(draw_error)?;
        chart
            .draw_series(LineSeries::new((0..n).map(|i| (360.0 * i as f64 / n as f64, profile_um[i])), RGBColor(0, 114, 178).stroke_width(2)))
            .map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

/// The order spectrum as bars (dB re 1 µm, rms): a bar above the operator's alarm
/// for its order (the lowest alarm covering it, as [`exceedances`] decides) in the
/// critical colour, the others in the normal one; the alarm levels as steps,
/// each labelled just above its line; the predicted orders marked with a
/// triangle above their bar and a label. A legend below the plot names the four,
/// so the document is taller than `height_px` by its row(s).
pub fn spectrum_svg(orders: &[OrderLevel], predicted: &[PredictedOrder], alarms: &[Alarm], width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let top = orders.last().map(|o| o.order).unwrap_or(1);
    if orders.is_empty() || orders.iter().any(|o| !o.level_db.is_finite()) || alarms.iter().any(|a| !a.level_db.is_finite()) {
        return Err(Error::new("orders", "no finite order levels to draw").into());
    }
    let over: Vec<u32> = exceedances(orders, alarms).iter().map(|e| e.order).collect();
    let hi = orders.iter().map(|o| o.level_db).fold(0.0f64, f64::max).max(alarms.iter().map(|a| a.level_db).fold(0.0, f64::max)) + 6.0;
    let lo = -20.0;
    let blue = RGBColor(0, 114, 178);
    let amber = RGBColor(230, 159, 0);
    let ink = RGBColor(40, 40, 40);
    let mut entries = vec![("level".to_string(), Swatch::Block(blue.mix(0.85)))];
    if !alarms.is_empty() {
        entries.push(("over your alarm".to_string(), Swatch::Block(CRITICAL.mix(0.85))));
        entries.push(("your alarm level".to_string(), Swatch::Line(SeriesStyle { colour: (amber.0, amber.1, amber.2), dash: Dash::Solid }, 2)));
    }
    if !predicted.is_empty() {
        entries.push(("predicted order".to_string(), Swatch::Marker(ink)));
    }
    let legend = Legend::new(entries, 11, w);
    svg_with_legend(w, h, &legend, |root, upper| {
        let mut chart = order_axes(upper, &["Order spectrum, level in dB re 1 µm (rms)", "Order spectrum, dB re 1 µm (rms)"], top, lo..hi, "Level (dB re 1 µm)")?;
        chart
            .draw_series(orders.iter().map(|o| {
                let x = f64::from(o.order);
                let c = if over.contains(&o.order) { CRITICAL } else { blue };
                Rectangle::new([(x - 0.35, lo), (x + 0.35, o.level_db.clamp(lo, hi))], c.mix(0.85).filled())
            }))
            .map_err(draw_error)?;
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        for p in predicted.iter().filter(|p| p.order <= top) {
            let level = orders.iter().find(|o| o.order == p.order).map_or(lo, |o| o.level_db.clamp(lo, hi));
            chart
                .draw_series([EmptyElement::at((f64::from(p.order), level)) + Polygon::new(vec![(-5, -10), (5, -10), (0, -3)], ink.filled())])
                .map_err(draw_error)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("predicted N={}", p.order),
                    (f64::from(p.order) + 0.4, hi - 3.0),
                    ("sans-serif", 12).into_font().color(&ink),
                )))
                .map_err(draw_error)?;
        }
        // Each alarm's line, and its label standing on it (bottom 3 px above the
        // line), inside the plot, on a white ground where a bar runs behind it.
        for a in alarms {
            let (x0, x1) = (f64::from(a.order_min) - 0.5, f64::from(a.order_max.min(top)) + 0.5);
            let level = a.level_db.clamp(lo, hi);
            chart.draw_series(LineSeries::new([(x0, level), (x1, level)], amber.stroke_width(2))).map_err(draw_error)?;
            let text = format!("alarm {} dB", a.level_db);
            let (tw, th) = text_box(&text, 11);
            let (px, py) = chart.backend_coord(&(x0, level));
            let x = (px + 2).min(xr.end - tw as i32).max(xr.start);
            let y = (py - 3 - th as i32).max(yr.start);
            root.draw(&Rectangle::new([(x - 1, y + 2), (x + tw as i32 + 1, y + th as i32)], WHITE.mix(0.75).filled())).map_err(draw_error)?;
            root.draw(&Text::new(text, (x, y), ("sans-serif", 11).into_font().color(&RGBColor(150, 100, 0)))).map_err(draw_error)?;
        }
        Ok(xr.start)
    })
}
