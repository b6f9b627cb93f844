//! The axle drawn to scale: shaft sections as their outline (axial position and
//! radius in mm, equal scales), disks as bars at their nodes, supports as
//! triangles with their vertical stiffness, node numbers above.
//!
//! Labels are centred on what they name and never overlap: a support's or disk's
//! label that would touch another moves a row further out, node numbers are
//! thinned (the first and last always kept). The title is the model's name with
//! "axle to scale", shortened to the name and then set smaller to fit the width.

use plotters::prelude::*;

use super::{check_size, draw_error, fit_title, place_labels, run_priority, text_box, thin_labels, LabelBox};
use wheel_polygon_core::error::Errors;
use wheel_polygon_core::rotor::RotorModel;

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
        let margin = 10;
        let (title, title_px) = fit_title(&[&format!("{} — axle to scale", model.name), &model.name], 16, w - 2 * margin);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", title_px))
            .margin(margin)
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
        let (xr, _) = chart.plotting_area().get_pixel_range();
        let (left, right) = (f64::from(xr.start), f64::from(xr.end));
        // A label centred on pixel x with its top at y, kept inside the plot's width.
        let centred = |text: &str, size: u32, (x, y): (i32, i32)| {
            let (tw, th) = text_box(text, size);
            LabelBox { x: (f64::from(x) - tw / 2.0).min(right - tw).max(left), y: f64::from(y), w: tw, h: th }
        };
        // Labels with the places they may take, best first.
        let mut stacked: Vec<(String, RGBColor, Vec<LabelBox>)> = Vec::new();
        // A support's label may move a row down (up to two) to clear the others.
        let rows = |b: LabelBox| (0..3).map(|r| LabelBox { y: b.y + f64::from(r) * (b.h + 1.0), ..b }).collect::<Vec<_>>();
        let blue = RGBColor(0, 114, 178);
        for d in &model.disks {
            let x = z[d.node];
            // Bar height grows with the disk's mass (cube root), at least twice the
            // shaft, and stays inside the plot below the node numbers.
            let hgt = (rmax * 2.0).max(rmax * 0.9 * d.mass_kg.max(1.0).cbrt()).min(0.75 * y_half);
            chart
                .draw_series(std::iter::once(Rectangle::new([(x - 0.006 * length, -hgt), (x + 0.006 * length, hgt)], blue.mix(0.8).filled())))
                .map_err(draw_error)?;
            // The mass beside the bar (right, else left), between the shaft and the bar's top.
            let text = format!("{:.0} kg", d.mass_kg);
            let (tw, th) = text_box(&text, 12);
            let (px, py) = chart.backend_coord(&(x + 0.006 * length, 0.5 * (hgt + rmax * 1.1)));
            let (bx, _) = chart.backend_coord(&(x - 0.006 * length, 0.0));
            let y = f64::from(py) - th / 2.0;
            let beside = vec![
                LabelBox { x: f64::from(px) + 3.0, y, w: tw, h: th },
                LabelBox { x: f64::from(bx) - 3.0 - tw, y, w: tw, h: th },
            ];
            stacked.push((text, blue, beside.into_iter().filter(|b| b.x >= left && b.x + b.w <= right).collect()));
        }
        let red = RGBColor(213, 94, 0);
        for s in &model.supports {
            let x = z[s.node];
            let top = -rmax * 1.05;
            let tri = vec![(x, top), (x - 0.02 * length, top - rmax * 0.8), (x + 0.02 * length, top - rmax * 0.8)];
            chart.draw_series(std::iter::once(Polygon::new(tri, red.mix(0.8).filled()))).map_err(draw_error)?;
            let label = if s.stiffness_vertical_n_m >= 1e11 { "pinned".to_string() } else { format!("{:.0} MN/m", s.stiffness_vertical_n_m * 1e-6) };
            let (px, py) = chart.backend_coord(&(x, top - rmax * 0.8));
            let b = centred(&label, 12, (px, py + 3));
            stacked.push((label, red, rows(b)));
        }
        let candidates: Vec<Vec<LabelBox>> = stacked.iter().map(|l| l.2.clone()).collect();
        let order: Vec<usize> = (0..stacked.len()).collect();
        let placed = place_labels(&candidates, &order, &[], 2.0);
        for &(k, b) in &placed {
            let (text, colour, _) = &stacked[k];
            // On a white ground, so a label over a disk's bar still reads.
            root.draw(&Rectangle::new([(b.x as i32 - 1, b.y as i32), ((b.x + b.w) as i32 + 1, (b.y + b.h) as i32)], WHITE.mix(0.8).filled()))
                .map_err(draw_error)?;
            root.draw(&Text::new(text.clone(), (b.x.round() as i32, b.y.round() as i32), ("sans-serif", 12).into_font().color(colour)))
                .map_err(draw_error)?;
        }
        // Node numbers along the top, thinned where they would touch.
        let nodes: Vec<LabelBox> = z.iter().enumerate().map(|(i, &x)| centred(&i.to_string(), 10, chart.backend_coord(&(x, y_half * 0.85)))).collect();
        let blocked: Vec<LabelBox> = placed.iter().map(|p| p.1).collect();
        for i in thin_labels(&nodes, &run_priority(nodes.len(), None), &blocked, 2.0) {
            let b = nodes[i];
            root.draw(&Text::new(i.to_string(), (b.x.round() as i32, b.y.round() as i32), ("sans-serif", 10).into_font().color(&RGBColor(90, 90, 90))))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}
