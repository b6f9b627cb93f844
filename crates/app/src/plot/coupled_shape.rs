//! A coupled mode's shape (the wheelset on the flexible track, section 5 of the
//! paper): above, each wheelset's vertical and longitudinal deflection along its
//! axle; below, each rail's vertical and lateral deflection along the track, with
//! the wheels and sleepers marked. One scale for both panels (the mode's largest
//! deflection is 1), so how much the rails move beside the axle shows.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{check_size, draw_error, fit_title, series_style, Legend, SeriesStyle, Swatch};
use crate::track::CoupledModeRow;
use crate::track_panel::ShapeGeometry;
use wheel_polygon_core::error::{Error, Errors};

/// The shape of `mode` (a row computed with its shape) at `geometry`'s places, as SVG;
/// the legend below the plot makes it taller than `height_px` by its rows (as the other
/// charts with a legend below).
pub fn coupled_shape_svg(mode: &CoupledModeRow, geometry: &ShapeGeometry, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let shape = mode.shape.as_ref().ok_or_else(|| Error::new("mode", "this mode was computed without its shape"))?;
    let axle = &geometry.axle_nodes_m;
    let rail = &geometry.rail_nodes_m;
    let fits = |v: &[f64], n: usize| v.len() == n && v.iter().all(|x| x.is_finite());
    if axle.len() < 2 || rail.len() < 2 || shape.wheelsets.iter().any(|(a, b)| !fits(a, axle.len()) || !fits(b, axle.len())) || shape.rails.iter().any(|(a, b)| !fits(a, rail.len()) || !fits(b, rail.len())) {
        return Err(Error::new("mode", "the mode shape does not match the model's nodes").into());
    }
    let largest = shape
        .wheelsets
        .iter()
        .chain(shape.rails.iter())
        .flat_map(|(a, b)| a.iter().chain(b.iter()))
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    let scale = if largest > 0.0 { 1.0 / largest } else { 1.0 };

    let sides = ["left", "right"];
    let mut names: Vec<String> = Vec::new();
    for i in 0..shape.wheelsets.len() {
        let who = if shape.wheelsets.len() > 1 { format!("wheelset {} ", i + 1) } else { String::new() };
        names.push(format!("{who}vertical"));
        names.push(format!("{who}longitudinal"));
    }
    for i in 0..shape.rails.len() {
        let side = sides.get(i).copied().unwrap_or("rail");
        names.push(format!("{side} rail vertical"));
        names.push(format!("{side} rail lateral"));
    }
    let legend = Legend::new(names.iter().enumerate().map(|(k, n)| (n.clone(), Swatch::Line(series_style(k), 2))).collect(), 11, w);
    let mut svg = String::new();
    {
        let all = SVGBackend::with_string(&mut svg, (w, h + legend.height())).into_drawing_area();
        all.fill(&WHITE).map_err(draw_error)?;
        let (root, below) = all.split_vertically(h);
        legend.draw(&below, 10)?;
        let margin = 10;
        let f = mode.damped_frequency_hz;
        let (title, title_px) = fit_title(&[&format!("{} — {f:.1} Hz", mode.label), &format!("{f:.1} Hz coupled mode")], 16, w - 2 * margin);
        let root = root.titled(&title, ("sans-serif", title_px)).map_err(draw_error)?;
        let (top, bottom) = root.split_vertically((h as f64 * 0.42) as u32);

        let wheelset_series: Vec<&[f64]> = shape.wheelsets.iter().flat_map(|(v, l)| [v.as_slice(), l.as_slice()]).collect();
        panel(&top, axle, &wheelset_series, scale, "Axle position (m)", &[], &[], 0)?;
        let rail_series: Vec<&[f64]> = shape.rails.iter().flat_map(|(v, l)| [v.as_slice(), l.as_slice()]).collect();
        panel(&bottom, rail, &rail_series, scale, "Along the track (m)", &geometry.wheel_positions_m, &geometry.sleepers_m, wheelset_series.len())?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

/// One panel: the series against `x`, scaled by `scale`, with wheel positions as
/// grey lines and sleepers as ticks on the zero line; styles start at `first_style`.
#[allow(clippy::too_many_arguments)]
fn panel(area: &DrawingArea<SVGBackend<'_>, Shift>, x: &[f64], series: &[&[f64]], scale: f64, x_desc: &str, wheels_m: &[f64], sleepers_m: &[f64], first_style: usize) -> Result<(), Errors> {
    let (x0, x1) = (x[0], x[x.len() - 1]);
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(46)
        .build_cartesian_2d(x0..x1, -1.1..1.1)
        .map_err(draw_error)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("Deflection (normalised)")
        .label_style(("sans-serif", 12))
        .x_label_formatter(&|v| format!("{v:.2}"))
        .y_label_formatter(&|v: &f64| format!("{:.1}", if v.abs() < 1e-9 { 0.0 } else { *v }))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(draw_error)?;
    for &p in wheels_m {
        chart.draw_series(LineSeries::new([(p, -1.1), (p, 1.1)], RGBColor(170, 170, 170).stroke_width(2))).map_err(draw_error)?;
    }
    chart.draw_series(LineSeries::new([(x0, 0.0), (x1, 0.0)], BLACK.stroke_width(1))).map_err(draw_error)?;
    for &s in sleepers_m {
        chart.draw_series(LineSeries::new([(s, -0.06), (s, 0.06)], RGBColor(90, 90, 90).stroke_width(2))).map_err(draw_error)?;
    }
    for (k, values) in series.iter().enumerate() {
        let style: SeriesStyle = series_style(first_style + k);
        style.draw(&mut chart, x.iter().copied().zip(values.iter().map(|v| v * scale)), 2)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use wheel_polygon_core::track::coupled::CoupledShape;

    #[test]
    fn draws_axles_and_rails_with_units() {
        let axle: Vec<f64> = (0..5).map(|i| 0.5 * i as f64).collect();
        let rail: Vec<f64> = (0..11).map(|i| 0.6 * i as f64).collect();
        let mode = CoupledModeRow {
            frequency_hz: 581.0,
            damped_frequency_hz: 581.0,
            damping_ratio: 0.0,
            wheelset_energy_fraction: 0.7,
            track_energy_fraction: 0.3,
            label: "wheelset 1 vertical bending 3 + rails vertical bending 8".into(),
            parts: vec![],
            shape: Some(CoupledShape {
                wheelsets: vec![(axle.iter().map(|x| x.sin()).collect(), vec![0.0; 5])],
                rails: vec![(rail.iter().map(|x| 0.1 * x.cos()).collect(), vec![0.0; 11]); 2],
            }),
        };
        let g = ShapeGeometry { axle_nodes_m: axle, rail_nodes_m: rail, wheel_positions_m: vec![3.0], sleepers_m: vec![0.3, 0.9, 1.5] };
        let svg = coupled_shape_svg(&mode, &g, 600, 480).unwrap();
        for t in ["Axle position (m)", "Along the track (m)", "left rail vertical", "right rail lateral", "581.0 Hz"] {
            assert!(svg.contains(t), "{t}");
        }
        let mut bad = mode.clone();
        bad.shape.as_mut().unwrap().rails[0].0.pop();
        assert!(coupled_shape_svg(&bad, &g, 600, 480).is_err());
    }
}
