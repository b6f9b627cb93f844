//! The axle drawn to scale: shaft sections as their outline (axial position and
//! radius in mm, equal scales), disks as bars at their nodes, supports as
//! triangles with their vertical stiffness, node numbers below.

use plotters::prelude::*;

use super::{check_size, draw_error};
use crate::error::Errors;
use crate::rotor::RotorModel;

pub fn axle_svg(model: &RotorModel, width_px: u32, height_px: u32) -> Result<String, Errors> {
    model.validate()?;
    let (w, h) = check_size(width_px, height_px)?;
    let z: Vec<f64> = model.node_positions_m().iter().map(|x| x * 1e3).collect();
    let length = *z.last().unwrap_or(&1.0);
    let rmax = model.shaft.iter().map(|e| e.outer_diameter_m * 500.0).fold(0.0, f64::max).max(1.0);
    // Equal scales: the y range follows the drawing's aspect ratio.
    let plot_w = f64::from(w) - 70.0;
    let plot_h = f64::from(h) - 70.0;
    let x_span = length * 1.08;
    let y_half = (x_span * plot_h / plot_w / 2.0).max(rmax * 2.2);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{} — axle to scale", model.name), ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(50)
            .build_cartesian_2d(-0.04 * length..1.04 * length, -y_half..y_half)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("Axial position (mm)")
            .y_desc("Radius (mm)")
            .label_style(("sans-serif", 12))
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()
            .map_err(draw_error)?;
        let steel = RGBColor(120, 130, 140);
        for (i, e) in model.shaft.iter().enumerate() {
            let (ro, ri) = (e.outer_diameter_m * 500.0, e.inner_diameter_m * 500.0);
            for (a, b) in [(ri, ro), (-ro, -ri)] {
                chart
                    .draw_series(std::iter::once(Rectangle::new([(z[i], a), (z[i + 1], b)], steel.mix(0.55).filled())))
                    .map_err(draw_error)?;
            }
        }
        let blue = RGBColor(0, 114, 178);
        for d in &model.disks {
            let x = z[d.node];
            // Bar height grows with the disk's mass (cube root), at least twice the shaft.
            let hgt = (rmax * 2.0).max(rmax * 0.9 * d.mass_kg.max(1.0).cbrt());
            chart
                .draw_series(std::iter::once(Rectangle::new([(x - 0.006 * length, -hgt), (x + 0.006 * length, hgt)], blue.mix(0.8).filled())))
                .map_err(draw_error)?;
            chart
                .draw_series(std::iter::once(Text::new(format!("{:.0} kg", d.mass_kg), (x, hgt * 1.05), ("sans-serif", 12).into_font().color(&blue))))
                .map_err(draw_error)?;
        }
        let red = RGBColor(213, 94, 0);
        for s in &model.supports {
            let x = z[s.node];
            let top = -rmax * 1.05;
            let tri = vec![(x, top), (x - 0.02 * length, top - rmax * 0.8), (x + 0.02 * length, top - rmax * 0.8)];
            chart.draw_series(std::iter::once(Polygon::new(tri, red.mix(0.8).filled()))).map_err(draw_error)?;
            let label = if s.stiffness_vertical_n_m >= 1e11 { "pinned".to_string() } else { format!("{:.0} MN/m", s.stiffness_vertical_n_m * 1e-6) };
            chart
                .draw_series(std::iter::once(Text::new(label, (x, top - rmax * 1.5), ("sans-serif", 12).into_font().color(&red))))
                .map_err(draw_error)?;
        }
        for (i, &x) in z.iter().enumerate() {
            chart
                .draw_series(std::iter::once(Text::new(format!("{i}"), (x, y_half * 0.85), ("sans-serif", 10).into_font().color(&RGBColor(90, 90, 90)))))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}
