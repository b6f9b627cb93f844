//! A mode's deflection along the axle in both planes.

use plotters::prelude::*;

use super::{check_size, draw_error, fit_title};
use wheel_polygon_core::error::{Error, Errors};
use crate::wheelset::ModeRow;

pub fn mode_shape_svg(mode: &ModeRow, disk_positions_m: &[f64], width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let shape = mode.shape.as_ref().ok_or_else(|| Error::new("mode", "this mode was computed without its shape"))?;
    let z: Vec<f64> = shape.node_positions_m.iter().map(|x| x * 1e3).collect();
    if z.len() < 2 || shape.vertical.len() != z.len() || shape.longitudinal.len() != z.len() {
        return Err(Error::new("mode", "the mode shape does not match the model's nodes").into());
    }
    let length = z[z.len() - 1];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        // The title fits the width: without the whirl, then without the frequency.
        let (label, f) = (&mode.mode.label, mode.mode.damped_frequency_hz);
        let margin = 10;
        let (title, title_px) = fit_title(
            &[&format!("{label} — {f:.1} Hz ({})", whirl_word(mode)), &format!("{label} — {f:.1} Hz"), label],
            16,
            w - 2 * margin,
        );
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", title_px))
            .margin(margin)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..length, -1.1..1.1)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("Axial position (mm)")
            .y_desc("Deflection (normalised)")
            .label_style(("sans-serif", 12))
            .x_label_formatter(&|v| format!("{v:.0}"))
            // The tick at 0 lands at −1e-16 from −1.1 + 0.2 k: "0.0", not "-0.0".
            .y_label_formatter(&|v: &f64| format!("{:.1}", if v.abs() < 1e-9 { 0.0 } else { *v }))
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(draw_error)?;
        for &p in disk_positions_m {
            let x = p * 1e3;
            chart.draw_series(LineSeries::new([(x, -1.1), (x, 1.1)], RGBColor(200, 200, 200).stroke_width(1))).map_err(draw_error)?;
        }
        chart.draw_series(LineSeries::new([(0.0, 0.0), (length, 0.0)], BLACK.stroke_width(1))).map_err(draw_error)?;
        let vert = RGBColor(0, 114, 178);
        let long = RGBColor(213, 94, 0);
        chart
            .draw_series(LineSeries::new(z.iter().copied().zip(shape.vertical.iter().copied()), vert.stroke_width(3)))
            .map_err(draw_error)?
            .label("vertical")
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], vert.stroke_width(3)));
        chart
            .draw_series(LineSeries::new(z.iter().copied().zip(shape.longitudinal.iter().copied()), long.stroke_width(2)))
            .map_err(draw_error)?
            .label("longitudinal")
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], long.stroke_width(2)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

fn whirl_word(m: &ModeRow) -> &'static str {
    match m.mode.whirl {
        wheel_polygon_core::rotor::modal::Whirl::Forward => "forward whirl",
        wheel_polygon_core::rotor::modal::Whirl::Backward => "backward whirl",
        wheel_polygon_core::rotor::modal::Whirl::Mixed => "mixed whirl",
    }
}
