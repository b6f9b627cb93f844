//! Charts, drawn with plotters into SVG strings. One module per chart; each is a
//! function from checked inputs to an SVG document.
//!
//! On wasm32 plotters measures text through the browser's canvas, so these run on
//! a page's main thread only (not in a Web Worker, not under Node). Natively the
//! text is placed with plotters' built-in estimate, which is enough for tests.

pub mod axle;
pub mod campbell;
pub mod danger_map;
pub mod mode_shape;
pub mod profile;
pub mod wear;

use crate::error::{Error, Errors};

/// Wraps a plotters drawing failure as an input error the page can show.
pub(crate) fn draw_error<E: std::error::Error + Send + Sync>(e: plotters::drawing::DrawingAreaErrorKind<E>) -> Errors {
    Errors::numerical(format!("the chart could not be drawn: {e}"))
}

/// Smallest and largest chart sides accepted, in pixels.
pub const MIN_SIDE_PX: u32 = 200;
pub const MAX_SIDE_PX: u32 = 4000;

/// Widest chart the page draws, px (wider screens get it centred at this size).
pub const PAGE_MAX_WIDTH_PX: u32 = 1200;
/// Narrowest chart the page draws, px: a narrower box (a phone, a slim embed) shows it
/// scaled down, its text still laid out for 360 px.
pub const PAGE_MIN_WIDTH_PX: u32 = 360;

/// The size to draw a chart at in a box `available_px` wide with height `aspect` ×
/// width: the width within [`PAGE_MIN_WIDTH_PX`] … [`PAGE_MAX_WIDTH_PX`], the height within
/// the accepted sides, so a narrow phone or embed still gets a chart the charts accept
/// (the SVG is then scaled to its box). Bad numbers give the smallest chart.
pub fn chart_box(available_px: f64, aspect: f64) -> (u32, u32) {
    let (lo, hi) = (PAGE_MIN_WIDTH_PX as f64, PAGE_MAX_WIDTH_PX as f64);
    let w = if available_px.is_finite() { available_px.round().clamp(lo, hi) } else { lo };
    let a = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
    let h = (w * a).round().clamp(MIN_SIDE_PX as f64, MAX_SIDE_PX as f64);
    (w as u32, h as u32)
}

/// Checks a requested chart size.
pub fn check_size(width_px: u32, height_px: u32) -> Result<(u32, u32), Error> {
    for (field, v) in [("width_px", width_px), ("height_px", height_px)] {
        if !(MIN_SIDE_PX..=MAX_SIDE_PX).contains(&v) {
            return Err(Error::new(
                field,
                format!(
                    "chart size must be between {MIN_SIDE_PX} and {MAX_SIDE_PX} pixels, got {v}"
                ),
            ));
        }
    }
    Ok((width_px, height_px))
}

/// Colours for successive constant frequencies (colour-blind-safe Okabe–Ito set).
pub(crate) const SERIES_COLOURS: [(u8, u8, u8); 6] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (204, 121, 167),
    (230, 159, 0),
    (86, 180, 233),
];

/// Clips a polygon to the axis-aligned box [x0, x1] × [y0, y1] (Sutherland–Hodgman).
pub(crate) fn clip_polygon(
    poly: &[(f64, f64)],
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
) -> Vec<(f64, f64)> {
    type Edge = (fn(f64, f64, f64) -> bool, bool, f64);
    // (inside test, clips x (true) or y (false), boundary value)
    let edges: [Edge; 4] = [
        (|x, _, b| x >= b, true, x0),
        (|x, _, b| x <= b, true, x1),
        (|_, y, b| y >= b, false, y0),
        (|_, y, b| y <= b, false, y1),
    ];
    let mut out: Vec<(f64, f64)> = poly.to_vec();
    for (inside, on_x, b) in edges {
        let input = std::mem::take(&mut out);
        let n = input.len();
        for i in 0..n {
            let cur = input[i];
            let prev = input[(i + n - 1) % n];
            let cin = inside(cur.0, cur.1, b);
            let pin = inside(prev.0, prev.1, b);
            let cross = || {
                if on_x {
                    let t = (b - prev.0) / (cur.0 - prev.0);
                    (b, prev.1 + t * (cur.1 - prev.1))
                } else {
                    let t = (b - prev.1) / (cur.1 - prev.1);
                    (prev.0 + t * (cur.0 - prev.0), b)
                }
            };
            if cin {
                if !pin {
                    out.push(cross());
                }
                out.push(cur);
            } else if pin {
                out.push(cross());
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_a_square_by_a_box() {
        let sq = [(-1.0, -1.0), (2.0, -1.0), (2.0, 2.0), (-1.0, 2.0)];
        let c = clip_polygon(&sq, 0.0, 1.0, 0.0, 1.0);
        // The unit square: area 1 by the shoelace formula.
        let area: f64 = (0..c.len())
            .map(|i| {
                let (a, b) = (c[i], c[(i + 1) % c.len()]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            / 2.0;
        assert!((area.abs() - 1.0).abs() < 1e-12, "{c:?}");
        assert!(clip_polygon(&sq, 5.0, 6.0, 5.0, 6.0).is_empty());
    }

    #[test]
    fn sizes_are_bounded() {
        assert!(check_size(800, 500).is_ok());
        assert!(check_size(0, 500).is_err());
        assert!(check_size(800, 100_000).is_err());
    }
}
