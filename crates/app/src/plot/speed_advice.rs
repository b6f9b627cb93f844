//! The fleet's speed advice as a chart: for each candidate cruise speed, the
//! wheels on, near and clear of a band stacked as bars (speed across, wheels up),
//! the best speed and the fleet's median speed marked and labelled
//! (docs/measured.md, "Fleet speed advice").

use plotters::prelude::*;

use super::{svg_with_legend, check_size, draw_error, fit_title, text_box, Dash, LabelBox, Legend, SeriesStyle, Swatch, CRITICAL, SERIES_COLOURS};
use crate::fleet::SpeedAdvice;
use wheel_polygon_core::error::{Error, Errors};

/// The height a page draws the chart at for a width: 0.5 × width.
pub const ASPECT: f64 = 0.5;

const NEAR: RGBColor = RGBColor(230, 159, 0);
fn clear_colour() -> RGBColor {
    let (r, g, b) = SERIES_COLOURS[2];
    RGBColor(r, g, b)
}
const BEST: SeriesStyle = SeriesStyle { colour: (0, 0, 0), dash: Dash::Solid };
const MEDIAN: SeriesStyle = SeriesStyle { colour: (0, 114, 178), dash: Dash::Dashed };

fn kmh(x: f64) -> String {
    crate::fields::text((x * 10.0).round() / 10.0)
}

/// The chart of `a` at `width_px` × `height_px` (the legend below adds to the height).
pub fn speed_advice_svg(a: &SpeedAdvice, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let n = a.rows.len();
    if n == 0 || a.rows.windows(2).any(|p| !(p[1].speed_kmh > p[0].speed_kmh)) || a.rows.iter().any(|r| !r.speed_kmh.is_finite()) {
        return Err(Error::new("speed_advice", "no candidate speeds to draw (the speeds must rise)").into());
    }
    let total = a.rows.iter().map(|r| r.wheels_on + r.wheels_near + r.wheels_clear).max().unwrap_or(0).max(1) as f64;
    let (v0, v1) = (a.rows[0].speed_kmh, a.rows[n - 1].speed_kmh);
    // Each bar as wide as the spacing (10 km/h for a single speed), a small gap between.
    let step = if n > 1 { (v1 - v0) / (n - 1) as f64 } else { 10.0 };
    let half = 0.5 * step;
    let (x0, x1) = ((v0 - half).min(a.median_speed_kmh - half), (v1 + half).max(a.median_speed_kmh + half));
    let margin = 10;
    let legend = Legend::new(
        vec![
            ("on a band".to_string(), Swatch::Block(CRITICAL.to_rgba())),
            ("near a band".to_string(), Swatch::Block(NEAR.to_rgba())),
            ("clear".to_string(), Swatch::Block(clear_colour().to_rgba())),
            (format!("best {} km/h", kmh(a.best_speed_kmh)), Swatch::Line(BEST, 2)),
            (format!("fleet median {} km/h", kmh(a.median_speed_kmh)), Swatch::Line(MEDIAN, 2)),
        ],
        12,
        w,
    );
    let (title, title_px) = fit_title(
        &[
            &format!("Wheels on, near and clear of a band by cruise speed (f1 = {} ± {} Hz)", a.frequency_hz, a.tolerance_hz),
            &format!("Wheels on a band by speed, f1 = {} Hz", a.frequency_hz),
            "Wheels on a band by speed",
        ],
        16,
        w - 2 * margin,
    );
    svg_with_legend(w, h, &legend, |_, upper| {
        let mut chart = ChartBuilder::on(upper)
            .caption(title, ("sans-serif", title_px))
            .margin(margin)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(x0..x1, 0.0..total * 1.12)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_desc("Cruise speed (km/h)")
            .y_desc("Wheels")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| if v.fract().abs() < 1e-9 { format!("{v:.0}") } else { String::new() })
            .label_style(("sans-serif", 12))
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(draw_error)?;
        let gap = 0.08 * step;
        for r in &a.rows {
            let (l, rt) = (r.speed_kmh - half + gap, r.speed_kmh + half - gap);
            let on = r.wheels_on as f64;
            let near = on + r.wheels_near as f64;
            let clear = near + r.wheels_clear as f64;
            for (lo, hi, c) in [(0.0, on, CRITICAL), (on, near, NEAR), (near, clear, clear_colour())] {
                if hi > lo {
                    chart.draw_series(std::iter::once(Rectangle::new([(l, lo), (rt, hi)], c.mix(0.9).filled()))).map_err(draw_error)?;
                }
            }
        }
        // The marks: the median dashed, the best solid, each labelled at the top.
        let top = total * 1.12;
        MEDIAN.draw(&mut chart, [(a.median_speed_kmh, 0.0), (a.median_speed_kmh, top)], 2)?;
        BEST.draw(&mut chart, [(a.best_speed_kmh, 0.0), (a.best_speed_kmh, top)], 2)?;
        let plot = chart.plotting_area();
        let (px0, px1) = (plot.get_pixel_range().0.start as f64, plot.get_pixel_range().0.end as f64);
        let mut placed: Vec<LabelBox> = Vec::new();
        for (text, x, colour) in [
            (format!("best {} km/h", kmh(a.best_speed_kmh)), a.best_speed_kmh, RGBColor(0, 0, 0)),
            (format!("median {} km/h", kmh(a.median_speed_kmh)), a.median_speed_kmh, MEDIAN.rgb()),
        ] {
            let (tw, th) = text_box(&text, 12);
            let (cx, cy) = chart.backend_coord(&(x, top));
            // Right of the line if it fits, else left; a row lower if the other label is there.
            let right = f64::from(cx) + 4.0;
            let bx = if right + tw <= px1 { right } else { (f64::from(cx) - 4.0 - tw).max(px0) };
            let mut b = LabelBox { x: bx, y: f64::from(cy) + 2.0, w: tw, h: th };
            while placed.iter().any(|p| p.overlaps(&b, 2.0)) {
                b.y += th + 2.0;
            }
            placed.push(b);
            upper
                .draw(&Rectangle::new([(b.x as i32 - 1, b.y as i32), ((b.x + b.w) as i32 + 1, (b.y + b.h) as i32)], WHITE.mix(0.85).filled()))
                .map_err(draw_error)?;
            upper
                .draw(&Text::new(text, (b.x.round() as i32, b.y.round() as i32), ("sans-serif", 12).into_font().color(&colour)))
                .map_err(draw_error)?;
        }
        let (lx, _) = chart.backend_coord(&(x0, 0.0));
        Ok(lx)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fleet::{speed_advice, SpeedGrid, WheelInput};

    fn advice(grid: &str) -> SpeedAdvice {
        let wheels: Vec<WheelInput> = (0..40)
            .map(|i| WheelInput { wheel_id: format!("W{i}"), diameter_mm: 830.0 + 2.25 * i as f64, speed_kmh: 300.0, measured_order: None, measured_level_db: None })
            .collect();
        speed_advice(&wheels, 580.0, 5.0, SpeedGrid::parse(grid).unwrap()).unwrap()
    }

    #[test]
    fn the_chart_has_its_bars_marks_and_words() {
        let a = advice("200:350:31");
        let svg = speed_advice_svg(&a, 800, 400).unwrap();
        assert!(svg.contains("Cruise speed (km/h)") && svg.contains("Wheels"));
        assert!(svg.contains(&format!("best {} km/h", kmh(a.best_speed_kmh))), "the best speed labelled");
        assert!(svg.contains("median 300 km/h") && svg.contains("on a band") && svg.contains("near a band") && svg.contains("clear"));
        // One rectangle per non-empty segment at least (plus the frame and legend).
        let segments: usize = a.rows.iter().map(|r| [r.wheels_on, r.wheels_near, r.wheels_clear].iter().filter(|&&c| c > 0).count()).sum();
        assert!(svg.matches("<rect").count() >= segments, "{} < {segments}", svg.matches("<rect").count());
        // Narrow, one speed, and bad sizes.
        assert!(speed_advice_svg(&a, 360, 200).is_ok());
        assert!(speed_advice_svg(&advice("300"), 600, 300).is_ok());
        assert_eq!(speed_advice_svg(&a, 100, 400).unwrap_err().0[0].field, "width_px");
        let mut bad = a.clone();
        bad.rows.reverse();
        assert!(speed_advice_svg(&bad, 800, 400).is_err());
    }
}
