//! The track's vertical point receptance: |w/F| in m/N on a logarithmic axis over
//! frequency, its peaks marked (the rail bouncing on its pads; at mid-span the
//! pinned–pinned resonance).

use plotters::prelude::*;

use super::{check_size, draw_error, fit_title, log_spectrum_mesh};
use crate::track::ReceptanceReport;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::track::WheelPosition;

/// The chart's height over its width.
pub const RECEPTANCE_ASPECT: f64 = 0.5;

/// The receptance of `r` as an SVG document.
pub fn receptance_svg(r: &ReceptanceReport, width_px: u32, height_px: u32) -> Result<String, Errors> {
    let (w, h) = check_size(width_px, height_px)?;
    let p = &r.points;
    if p.len() < 2 || p.iter().any(|x| !(x.receptance_m_per_n.is_finite() && x.receptance_m_per_n > 0.0)) {
        return Err(Error::new("points", "the receptance needs at least two positive, finite points to draw").into());
    }
    let (f0, f1) = (p[0].frequency_hz, p[p.len() - 1].frequency_hz);
    let lo = p.iter().map(|x| x.receptance_m_per_n).fold(f64::MAX, f64::min);
    let hi = p.iter().map(|x| x.receptance_m_per_n).fold(0.0, f64::max);
    // At least one decade, a little room above and below.
    let (lo, hi) = (lo.min(hi / 10.0) / 1.5, hi * 1.5);
    let place = match r.position {
        WheelPosition::MidSpan => "mid-span",
        WheelPosition::OverSleeper => "over a sleeper",
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let long = format!("Track receptance {place}: rail head displacement per unit force");
        let short = format!("Track receptance, {place}");
        let (title, title_px) = fit_title(&[&long, &short, "Track receptance"], 15, w - 20);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", title_px))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(62)
            .build_cartesian_2d(f0..f1, (lo..hi).log_scale())
            .map_err(draw_error)?;
        log_spectrum_mesh(&mut chart, "Receptance (m/N)")?;
        let blue = RGBColor(0, 114, 178);
        chart.draw_series(LineSeries::new(p.iter().map(|x| (x.frequency_hz, x.receptance_m_per_n)), blue.stroke_width(2))).map_err(draw_error)?;
        for k in r.peaks.iter().take(3) {
            chart.draw_series(std::iter::once(Circle::new((k.frequency_hz, k.receptance_m_per_n), 4, RGBColor(179, 38, 30).filled()))).map_err(draw_error)?;
            chart
                .draw_series(std::iter::once(Text::new(format!("{:.0} Hz", k.frequency_hz), (k.frequency_hz, k.receptance_m_per_n * 1.15), ("sans-serif", 12))))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use wheel_polygon_core::track::TrackModel;

    #[test]
    fn the_chart_has_its_axes_and_peaks_and_refuses_what_it_cannot_draw() {
        let r = crate::track::receptance(&TrackModel::default(), WheelPosition::MidSpan, "50:1500:30", "f").unwrap();
        let svg = receptance_svg(&r, 700, 350).unwrap();
        for words in ["Receptance (m/N)", "Frequency (Hz)", "Track receptance", &format!("{:.0} Hz", r.peaks[0].frequency_hz)] {
            assert!(svg.contains(words), "{words} missing");
        }
        let one = crate::track::receptance(&TrackModel::default(), WheelPosition::MidSpan, "50:50:1", "f").unwrap();
        assert_eq!(receptance_svg(&one, 700, 350).unwrap_err().0[0].field, "points");
        assert!(receptance_svg(&r, 10, 10).is_err());
    }
}
