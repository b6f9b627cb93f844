//! Charts of a wear prediction: the worn wheel as a polar plot (reusing the
//! measured profile's), its order spectrum, the speed sweep as a heat map of
//! order level over speed with the critical speeds v_N drawn on it, and the
//! wheel's vertical displacement spectra across speeds.

use std::f64::consts::PI;

use plotters::prelude::*;

use super::{log_spectrum_mesh, order_axes, svg_with_legend, check_size, draw_error, fit_title, run_priority, series_style, text_box, thin_labels, LabelBox, Legend, Swatch};
use wheel_polygon_core::error::{Error, Errors};
use crate::transient::SpectrumLine;
use wheel_polygon_core::measured::OrderLevel;
use crate::wear::SweepReport;

/// Levels below this, relative to the chart's largest, are drawn at the floor, dB.
pub const DYNAMIC_RANGE_DB: f64 = 60.0;

fn db(amplitude_um: f64) -> f64 {
    wheel_polygon_core::measured::level_db(amplitude_um / std::f64::consts::SQRT_2)
}

/// Viridis, five stops, t in 0 … 1.
fn viridis(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [(68.0, 1.0, 84.0), (59.0, 82.0, 139.0), (33.0, 145.0, 140.0), (94.0, 201.0, 98.0), (253.0, 231.0, 37.0)];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 } * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The order spectrum of a predicted profile: level in dB re 1 µm (rms) per
/// order, the dominant order marked. The level axis follows the data (wear after a
/// few revolutions is far below 1 µm).
pub fn orders_svg(orders: &[OrderLevel], dominant_order: u32, caption: &str, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    if orders.is_empty() || orders.iter().any(|o| !o.level_db.is_finite()) {
        return Err(Error::new("orders", "no finite order levels to draw").into());
    }
    let top = orders.iter().map(|o| o.order).max().unwrap_or(1);
    let hi = orders.iter().map(|o| o.level_db).fold(f64::MIN, f64::max) + 6.0;
    let lo = hi - DYNAMIC_RANGE_DB - 6.0;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let mut chart = order_axes(&root, &[caption], top, lo..hi, "Level (dB re 1 µm, rms)")?;
        let blue = RGBColor(0, 114, 178);
        let red = RGBColor(179, 38, 30);
        chart
            .draw_series(orders.iter().map(|o| {
                let x = f64::from(o.order);
                let c = if o.order == dominant_order { red } else { blue };
                Rectangle::new([(x - 0.35, lo), (x + 0.35, o.level_db.max(lo))], c.mix(0.85).filled())
            }))
            .map_err(draw_error)?;
        if let Some(o) = orders.iter().find(|o| o.order == dominant_order) {
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("N = {}", o.order),
                    (f64::from(o.order) + 0.6, (o.level_db + 1.0).min(hi - 2.0)),
                    ("sans-serif", 12).into_font().color(&red),
                )))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

/// The sweep as a heat map: speed across, order up, colour the order's level in
/// dB re 1 µm (rms, the top DYNAMIC_RANGE_DB shown); the curve f1/f2 over speed
/// and a circle at each critical speed v_N = π D f1 / N where it meets order N.
/// The heat map's colour for a speed outside the linear model (not a prediction).
const OUTSIDE_GREY: RGBColor = RGBColor(150, 150, 150);

pub fn sweep_map_svg(r: &SweepReport, f1_hz: f64, min_order: u32, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let n = r.speeds_kmh.len();
    if n < 2 || r.amplitudes_um.len() != n {
        return Err(Error::new("sweep", "the heat map needs a sweep of at least two speeds").into());
    }
    if !(f1_hz.is_finite() && f1_hz > 0.0) {
        return Err(Error::new("frequency_hz", format!("f1 must be above 0 Hz, got {f1_hz}")).into());
    }
    let top = r.max_order;
    let min_order = min_order.clamp(1, top);
    let (v0, v1) = (r.speeds_kmh[0], r.speeds_kmh[n - 1]);
    if !(v1 > v0) {
        return Err(Error::new("sweep", "the heat map needs rising speeds").into());
    }
    let levels: Vec<Vec<f64>> = r.amplitudes_um.iter().map(|row| row.iter().map(|a| db(*a)).collect()).collect();
    let within = |i: usize| r.within_model.get(i).copied().unwrap_or(true);
    let hi = levels
        .iter()
        .enumerate()
        .filter(|(i, _)| within(*i) || !(0..n).any(within))
        .flat_map(|(_, row)| row.iter().skip(min_order as usize - 1))
        .copied()
        .fold(f64::MIN, f64::max);
    let lo = hi - DYNAMIC_RANGE_DB;
    let half = 0.5 * (v1 - v0) / (n - 1) as f64;
    let d_m = r.diameter_mm * 1e-3;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (main, legend) = root.split_horizontally(w.saturating_sub(90));
        let mode = match r.mode {
            wheel_polygon_core::wear::Evolution::Paper => "paper",
            wheel_polygon_core::wear::Evolution::Feedback => "feedback",
        };
        let (title, title_px) = fit_title(
            &[
                &format!("Predicted wear by order and speed, D = {} mm ({mode} mode)", r.diameter_mm),
                &format!("Predicted wear, D = {} mm ({mode})", r.diameter_mm),
                &format!("Wear, D = {} mm ({mode})", r.diameter_mm),
            ],
            15,
            w.saturating_sub(90) - 20,
        );
        let mut chart = ChartBuilder::on(&main)
            .caption(title, ("sans-serif", title_px))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d((v0 - half)..(v1 + half), (f64::from(min_order) - 0.5)..(f64::from(top) + 0.5))
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("Speed (km/h)")
            .y_desc("Order (lobes)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(draw_error)?;
        // The floor colour under the cells, so anti-aliased seams do not show.
        chart
            .draw_series(std::iter::once(Rectangle::new([(v0 - half, f64::from(min_order) - 0.5), (v1 + half, f64::from(top) + 0.5)], viridis(0.0).filled())))
            .map_err(draw_error)?;
        let mut cells = Vec::with_capacity(n * top as usize);
        for (i, row) in levels.iter().enumerate() {
            let v = r.speeds_kmh[i];
            let (x0, x1) = (if i == 0 { v - half } else { 0.5 * (r.speeds_kmh[i - 1] + v) }, if i + 1 == n { v + half } else { 0.5 * (v + r.speeds_kmh[i + 1]) });
            // A speed whose profile left the linear model is not a prediction: grey.
            let within = r.within_model.get(i).copied().unwrap_or(true);
            for (k, l) in row.iter().enumerate().skip(min_order as usize - 1) {
                let y = (k + 1) as f64;
                let colour = if within { viridis((l - lo) / DYNAMIC_RANGE_DB) } else { OUTSIDE_GREY };
                cells.push(Rectangle::new([(x0, y - 0.5), (x1, y + 0.5)], colour.filled()));
            }
        }
        chart.draw_series(cells).map_err(draw_error)?;
        // f1 / f2 over speed, and the critical speeds on it.
        let white = RGBColor(255, 255, 255);
        let m_of = |v: f64| f1_hz * PI * d_m / (v / 3.6);
        let pts: Vec<(f64, f64)> = (0..=200).map(|i| v0 + (v1 - v0) * f64::from(i) / 200.0).map(|v| (v, m_of(v))).filter(|(_, m)| *m >= f64::from(min_order) - 0.5 && *m <= f64::from(top) + 0.5).collect();
        chart.draw_series(LineSeries::new(pts, white.stroke_width(1))).map_err(draw_error)?;
        // A circle at each critical speed, its label above-right of it where that
        // clears the other labels (lowest and highest order first) and stays in the plot.
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        let mut labels: Vec<(String, LabelBox)> = Vec::new();
        for order in min_order..=top {
            let v_n = PI * d_m * f1_hz / f64::from(order) * 3.6;
            if v_n >= v0 && v_n <= v1 {
                chart
                    .draw_series([EmptyElement::at((v_n, f64::from(order))) + Circle::new((0, 0), 5, white.stroke_width(2))])
                    .map_err(draw_error)?;
                let text = format!("v{} = {:.0}", order, v_n);
                let (tw, th) = text_box(&text, 11);
                let (px, py) = chart.backend_coord(&(v_n, f64::from(order)));
                let x = (f64::from(px) + 6.0).min(f64::from(xr.end) - tw).max(f64::from(xr.start));
                let y = (f64::from(py) - 14.0).max(f64::from(yr.start));
                labels.push((text, LabelBox { x, y, w: tw, h: th }));
            }
        }
        let boxes: Vec<LabelBox> = labels.iter().map(|l| l.1).collect();
        for k in thin_labels(&boxes, &run_priority(boxes.len(), None), &[], 2.0) {
            let (text, b) = &labels[k];
            main.draw(&Text::new(text.clone(), (b.x.round() as i32, b.y.round() as i32), ("sans-serif", 11).into_font().color(&white)))
                .map_err(draw_error)?;
        }
        // Colour legend.
        let steps = 40;
        let lh = h as i32 - 80;
        for s in 0..steps {
            let t = f64::from(s) / f64::from(steps - 1);
            let y = 40 + ((1.0 - t) * f64::from(lh - lh / steps)) as i32;
            legend.draw(&Rectangle::new([(20, y), (40, y + lh / steps + 1)], viridis(t).filled())).map_err(draw_error)?;
        }
        let style = ("sans-serif", 11).into_font();
        legend.draw(&Text::new(format!("{hi:.0}"), (44, 36), style.clone())).map_err(draw_error)?;
        legend.draw(&Text::new(format!("{lo:.0}"), (44, 40 + lh - 12), style.clone())).map_err(draw_error)?;
        legend.draw(&Text::new("dB re 1 µm", (8, 18), style.clone())).map_err(draw_error)?;
        if r.within_model.iter().any(|w| !w) {
            legend.draw(&Rectangle::new([(4, h as i32 - 30), (16, h as i32 - 18)], OUTSIDE_GREY.filled())).map_err(draw_error)?;
            legend.draw(&Text::new("outside", (20, h as i32 - 32), style.clone())).map_err(draw_error)?;
            legend.draw(&Text::new("the model", (20, h as i32 - 20), style)).map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

/// Spectra of the wheel's vertical displacement at several speeds, one line
/// each (its own colour and dash, [`super::series_style`]), amplitude in µm on a
/// log axis up to `max_frequency_hz`; the legend below the plot, the document
/// taller than `height_px` by its rows.
pub fn spectra_svg(lines: &[SpectrumLine], max_frequency_hz: f64, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    if lines.is_empty() || lines.len() > 12 {
        return Err(Error::new("spectra", "draw 1 to 12 spectra").into());
    }
    if !(max_frequency_hz.is_finite() && max_frequency_hz > 1.0) {
        return Err(Error::new("max_frequency_hz", "the frequency axis must reach above 1 Hz").into());
    }
    for l in lines {
        if !(l.frequency_step_hz.is_finite() && l.frequency_step_hz > 0.0) || l.amplitude_m.iter().any(|a| !a.is_finite()) {
            return Err(Error::new("spectra", "a spectrum has a bad bin width or amplitude").into());
        }
    }
    let visible = |l: &SpectrumLine| {
        l.amplitude_m.iter().enumerate().skip(1).filter(|(k, _)| *k as f64 * l.frequency_step_hz <= max_frequency_hz).map(|(k, a)| (k as f64 * l.frequency_step_hz, a * 1e6)).collect::<Vec<_>>()
    };
    let all: Vec<Vec<(f64, f64)>> = lines.iter().map(visible).collect();
    let top = all.iter().flatten().map(|p| p.1).fold(0.0, f64::max).max(1e-12) * 3.0;
    let bottom = top * 1e-7;
    let legend = Legend::new(lines.iter().enumerate().map(|(i, l)| (l.label.clone(), Swatch::Line(series_style(i), 2))).collect(), 11, w);
    svg_with_legend(w, h, &legend, |_, upper| {
        let (title, title_px) = fit_title(
            &["Left wheel's vertical displacement spectrum (Hann window)", "Left wheel's vertical displacement spectrum", "Displacement spectrum"],
            15,
            w - 20,
        );
        let mut chart = ChartBuilder::on(upper)
            .caption(title, ("sans-serif", title_px))
            .margin(10)
            // Room for the last frequency's tick label, centred on the right edge.
            .margin_right(22)
            .x_label_area_size(40)
            .y_label_area_size(65)
            .build_cartesian_2d(0.0..max_frequency_hz, (bottom..top).log_scale())
            .map_err(draw_error)?;
        log_spectrum_mesh(&mut chart, "Amplitude (µm)")?;
        for (i, pts) in all.into_iter().enumerate() {
            series_style(i).draw(&mut chart, pts.into_iter().map(|(f, a)| (f, a.max(bottom))), 1)?;
        }
        let (xr, _) = chart.plotting_area().get_pixel_range();
        Ok(xr.start)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_run_from_purple_to_yellow() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }
}
