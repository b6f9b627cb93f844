//! Charts, drawn with plotters into SVG strings. One module per chart; each is a
//! function from checked inputs to an SVG document.
//!
//! On wasm32 plotters measures text through the browser's canvas, so these run on
//! a page's main thread only (not in a Web Worker, not under Node). Natively the
//! text is placed with plotters' built-in estimate, which is enough for tests.

pub mod axle;
pub mod campbell;
pub mod danger_map;
pub mod coupled_shape;
pub mod mode_shape;
pub mod profile;
pub mod receptance;
pub mod speed_advice;
pub mod turning;
pub mod wear;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use wheel_polygon_core::error::{Error, Errors};

/// A chart `w × h` px with `legend` below it, as an SVG document. `draw` gets the
/// whole area (for labels placed in pixels) and the chart's upper part, draws the
/// chart and returns the x at which the legend's entries start.
pub(crate) fn svg_with_legend(
    w: u32,
    h: u32,
    legend: &Legend,
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>, &DrawingArea<SVGBackend<'_>, Shift>) -> Result<i32, Errors>,
) -> Result<String, Errors> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h + legend.height())).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (upper, lower) = root.split_vertically(h);
        let x = draw(&root, &upper)?;
        legend.draw(&lower, x)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

/// The axes of an order spectrum on `area`: orders 0 … `top_order` + 1 along, the
/// level in dB re 1 µm (`levels_db`, axis named `level_desc`) up, under the first of
/// `titles` that fits.
pub(crate) fn order_axes<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    titles: &[&str],
    top_order: u32,
    levels_db: std::ops::Range<f64>,
    level_desc: &str,
) -> Result<ChartContext<'a, SVGBackend<'b>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>, Errors> {
    let (title, title_px) = fit_title(titles, 15, area.dim_in_pixel().0 - 20);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", title_px))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..f64::from(top_order) + 1.0, levels_db)
        .map_err(draw_error)?;
    chart
        .configure_mesh()
        .x_desc("Order (lobes per revolution)")
        .y_desc(level_desc)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(("sans-serif", 12))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(draw_error)?;
    Ok(chart)
}

/// The mesh of a spectrum with a logarithmic level axis: "Frequency (Hz)" along,
/// `level_desc` up, the levels' labels as powers of ten.
pub(crate) fn log_spectrum_mesh(
    chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::combinators::LogCoord<f64>>>,
    level_desc: &str,
) -> Result<(), Errors> {
    chart
        .configure_mesh()
        .x_desc("Frequency (Hz)")
        .y_desc(level_desc)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style(("sans-serif", 12))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(draw_error)
}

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

/// Colours for successive series: the Okabe–Ito colour-blind-safe set without its
/// yellow (too pale on white), black last.
pub(crate) const SERIES_COLOURS: [(u8, u8, u8); 7] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (204, 121, 167),
    (230, 159, 0),
    (86, 180, 233),
    (0, 0, 0),
];

/// The critical colour: bars over an alarm, crossings on the Campbell diagram.
pub(crate) const CRITICAL: RGBColor = RGBColor(179, 38, 30);

/// How a line series is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dash {
    Solid,
    /// 8 px on, 4 px off.
    Dashed,
    /// 2 px on, 3 px off.
    Dotted,
}

/// A line series' look: colour and dash.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct SeriesStyle {
    pub colour: (u8, u8, u8),
    pub dash: Dash,
}

/// The style of series `i`: colours cycle through `SERIES_COLOURS` and dashes
/// through solid, dashed, dotted at the same time, so the first 21 series all differ
/// and neighbours differ in both colour and dash (a reader who cannot tell two
/// colours apart still sees the dash).
pub fn series_style(i: usize) -> SeriesStyle {
    const DASHES: [Dash; 3] = [Dash::Solid, Dash::Dashed, Dash::Dotted];
    SeriesStyle { colour: SERIES_COLOURS[i % SERIES_COLOURS.len()], dash: DASHES[i % DASHES.len()] }
}

impl SeriesStyle {
    pub(crate) fn rgb(&self) -> RGBColor {
        RGBColor(self.colour.0, self.colour.1, self.colour.2)
    }

    /// Draws `points` (data coordinates) in this style.
    pub(crate) fn draw<X, Y, I>(&self, chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>, points: I, width: u32) -> Result<(), Errors>
    where
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
        I: IntoIterator<Item = (f64, f64)>,
    {
        let pts: Vec<(f64, f64)> = points.into_iter().collect();
        let stroke = self.rgb().stroke_width(width);
        match self.dash {
            Dash::Solid => chart.draw_series(LineSeries::new(pts, stroke)).map(drop),
            Dash::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 4, stroke)).map(drop),
            Dash::Dotted => chart.draw_series(DashedLineSeries::new(pts, 2, 3, stroke)).map(drop),
        }
        .map_err(draw_error)
    }

    /// Draws a legend sample of this style from `(x, y)` to `(x + len, y)`, pixels.
    fn draw_sample(&self, area: &DrawingArea<SVGBackend<'_>, Shift>, (x, y): (i32, i32), len: i32, width: u32) -> Result<(), Errors> {
        let stroke = self.rgb().stroke_width(width);
        let pts = [(x, y), (x + len, y)];
        match self.dash {
            Dash::Solid => area.draw(&PathElement::new(pts, stroke)),
            Dash::Dashed => area.draw(&DashedPathElement::new(pts, 8, 4, stroke)),
            Dash::Dotted => area.draw(&DashedPathElement::new(pts, 2, 3, stroke)),
        }
        .map_err(draw_error)
    }
}

/// The layout box of `text` at `size` px sans-serif, (width, height) in px: the
/// estimate plotters itself lays text out with (bundled font metrics, the same on
/// wasm32 and natively), a generous 0.6 em per character should it fail.
pub fn text_box(text: &str, size: u32) -> (f64, f64) {
    match ("sans-serif", size).into_font().box_size(text) {
        Ok((w, h)) => (f64::from(w), f64::from(h)),
        Err(_) => (0.6 * f64::from(size) * text.chars().count() as f64, 1.2 * f64::from(size)),
    }
}

/// A label's box on the chart, px: left, top, width, height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabelBox {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl LabelBox {
    /// Whether the two boxes, each grown by `gap` / 2 on every side, share any area.
    pub fn overlaps(&self, other: &LabelBox, gap: f64) -> bool {
        self.x < other.x + other.w + gap
            && other.x < self.x + self.w + gap
            && self.y < other.y + other.h + gap
            && other.y < self.y + self.h + gap
    }
}

/// Which labels to draw so that none overlaps another: the labels are tried in
/// `priority` order (indices into `boxes`; others are never drawn) and each is kept
/// when it clears, by `gap` px, every label kept before it and every box in
/// `blocked` (a legend, another text). Returns the kept indices, ascending. A box
/// that is not finite is never kept.
pub fn thin_labels(boxes: &[LabelBox], priority: &[usize], blocked: &[LabelBox], gap: f64) -> Vec<usize> {
    let candidates: Vec<Vec<LabelBox>> = boxes.iter().map(|b| vec![*b]).collect();
    place_labels(&candidates, priority, blocked, gap).into_iter().map(|(i, _)| i).collect()
}

/// [`thin_labels`] with several places to try for each label: `candidates[i]`
/// lists label i's boxes, best first, and the first one clear of everything placed
/// so far is taken. Returns (index, box taken), by index.
pub fn place_labels(candidates: &[Vec<LabelBox>], priority: &[usize], blocked: &[LabelBox], gap: f64) -> Vec<(usize, LabelBox)> {
    let mut kept: Vec<(usize, LabelBox)> = Vec::new();
    for &i in priority {
        let Some(options) = candidates.get(i) else { continue };
        if kept.iter().any(|&(k, _)| k == i) {
            continue;
        }
        let clear = |b: &LabelBox| {
            [b.x, b.y, b.w, b.h].iter().all(|v| v.is_finite())
                && blocked.iter().chain(kept.iter().map(|(_, k)| k)).all(|o| !b.overlaps(o, gap))
        };
        if let Some(b) = options.iter().find(|b| clear(b)) {
            kept.push((i, *b));
        }
    }
    wheel_polygon_core::sorting::sort_by_key(&mut kept, |&(i, _)| i);
    kept
}

/// One run's labels (orders low to high, `n` of them) in three stages: the first,
/// the last and `favourite` (the one nearest the operating point); every other one
/// from the first; the rest.
pub(crate) fn run_stages(n: usize, favourite: Option<usize>) -> [Vec<usize>; 3] {
    let mut anchors: Vec<usize> = Vec::with_capacity(3);
    for i in [Some(0), n.checked_sub(1), favourite].into_iter().flatten() {
        if i < n && !anchors.contains(&i) {
            anchors.push(i);
        }
    }
    let rest = |start: usize| (start..n).step_by(2).filter(|i| !anchors.contains(i)).collect::<Vec<_>>();
    let (even, odd) = (rest(0), rest(1));
    [anchors, even, odd]
}

/// The order to try `n` labels of one run (orders low to high) in for
/// [`thin_labels`]: the first and the last, then `favourite` (the one nearest the
/// operating point), then every other one from the first, then the rest.
pub fn run_priority(n: usize, favourite: Option<usize>) -> Vec<usize> {
    run_stages(n, favourite).concat()
}

/// [`run_priority`] for several runs at once (`runs`: each run's label indices, low
/// order to high, and its favourite's position in the run): every run's anchors,
/// then every run's every-other labels, then the rest, taking the runs in turn
/// within each stage so that no run crowds out the next.
pub fn runs_priority(runs: &[(Vec<usize>, Option<usize>)]) -> Vec<usize> {
    let stages: Vec<[Vec<usize>; 3]> = runs.iter().map(|(idx, fav)| run_stages(idx.len(), *fav)).collect();
    let mut out = Vec::new();
    for stage in 0..3 {
        let longest = stages.iter().map(|s| s[stage].len()).max().unwrap_or(0);
        for k in 0..longest {
            for (s, (idx, _)) in stages.iter().zip(runs) {
                if let Some(&i) = s[stage].get(k) {
                    out.push(idx[i]);
                }
            }
        }
    }
    out
}

/// The smallest type a title is set in, px.
pub const MIN_TITLE_PX: u32 = 11;

/// A chart title that fits `width_px` (the drawing area inside the chart's
/// margins): the first of `titles` (longest first) that fits at `size` px, else the
/// last (shortest) at the largest smaller size from [`MIN_TITLE_PX`] up that fits,
/// else the last cut short with "…" at [`MIN_TITLE_PX`].
pub fn fit_title(titles: &[&str], size: u32, width_px: u32) -> (String, u32) {
    let fits = |t: &str, s: u32| text_box(t, s).0 <= f64::from(width_px);
    let Some(last) = titles.last() else { return (String::new(), size) };
    if let Some(t) = titles.iter().find(|t| fits(t, size)) {
        return (t.to_string(), size);
    }
    let min = MIN_TITLE_PX.min(size);
    if let Some(s) = (min..size).rev().find(|&s| fits(last, s)) {
        return (last.to_string(), s);
    }
    // The longest prefix that fits with its ellipsis (widths grow with the prefix:
    // a binary search, so a very long name costs a few measurements, not one per character).
    let chars: Vec<char> = last.chars().collect();
    let cut = |n: usize| format!("{}…", chars[..n].iter().collect::<String>().trim_end());
    let (mut lo, mut hi) = (0usize, chars.len());
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        if fits(&cut(mid), min) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    let t = cut(lo);
    if fits(&t, min) {
        (t, min)
    } else {
        (String::new(), min)
    }
}

/// What a legend entry shows beside its words.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Swatch {
    /// A line in a series' style and width.
    Line(SeriesStyle, u32),
    /// A filled block (a band, a bar).
    Block(RGBAColor),
    /// A small downward triangle (a marker above a bar).
    Marker(RGBColor),
}

/// A legend laid out outside the plot: entries in columns of equal width, filled
/// row by row.
#[derive(Debug, Clone)]
pub(crate) struct Legend {
    entries: Vec<(String, Swatch)>,
    font_px: u32,
    /// One column's width and one row's height, px.
    col_w: u32,
    row_h: u32,
    cols: u32,
}

/// Sample length and the gaps around it in a legend entry, px.
const SAMPLE_PX: i32 = 24;
const SAMPLE_GAP_PX: i32 = 6;
const ENTRY_GAP_PX: u32 = 14;
/// Space above and below a legend's rows, and to its left when it stands beside the plot.
const LEGEND_PAD_PX: u32 = 8;

impl Legend {
    /// A legend of `entries` in `font_px` type, laid out to fit `width_px` (as many
    /// columns as fit, at least one).
    /// When one column is all that fits, a type 1 px smaller is used if that makes two.
    pub(crate) fn new(entries: Vec<(String, Swatch)>, font_px: u32, width_px: u32) -> Self {
        let at = |font_px: u32| {
            let widest = entries.iter().map(|(t, _)| text_box(t, font_px).0).fold(0.0, f64::max);
            let col_w = (f64::from(SAMPLE_PX + SAMPLE_GAP_PX) + widest).ceil() as u32 + ENTRY_GAP_PX;
            let row_h = (text_box("Ag", font_px).1.ceil() as u32).max(12) + 6;
            let mut l = Self { entries: entries.clone(), font_px, col_w, row_h, cols: 1 };
            l.fit(width_px);
            l
        };
        let l = at(font_px);
        if l.cols == 1 && entries.len() > 1 && font_px > 10 {
            let smaller = at(font_px - 1);
            if smaller.cols > 1 {
                return smaller;
            }
        }
        l
    }

    /// Lays the entries out in as many columns as fit `width_px`.
    pub(crate) fn fit(&mut self, width_px: u32) {
        let usable = width_px.saturating_sub(2 * LEGEND_PAD_PX) + ENTRY_GAP_PX;
        self.cols = (usable / self.col_w).clamp(1, (self.entries.len() as u32).max(1));
    }

    pub(crate) fn rows(&self) -> u32 {
        (self.entries.len() as u32).div_ceil(self.cols)
    }

    /// Height the legend takes, px (0 for no entries).
    pub(crate) fn height(&self) -> u32 {
        if self.entries.is_empty() {
            0
        } else {
            self.rows() * self.row_h + 2 * LEGEND_PAD_PX
        }
    }

    /// Width of one column, the legend's width when it stands beside the plot.
    pub(crate) fn column_width(&self) -> u32 {
        self.col_w + 2 * LEGEND_PAD_PX
    }

    /// Width of the entries as laid out, px.
    pub(crate) fn width(&self) -> u32 {
        (self.cols * self.col_w).saturating_sub(ENTRY_GAP_PX)
    }

    /// Draws the legend into `area`, its rows from the top, starting `left` px in
    /// (or further left, so that it ends inside the area).
    pub(crate) fn draw(&self, area: &DrawingArea<SVGBackend<'_>, Shift>, left: i32) -> Result<(), Errors> {
        let room = area.dim_in_pixel().0 as i32 - self.width() as i32 - LEGEND_PAD_PX as i32;
        let left = left.min(room).max(LEGEND_PAD_PX as i32);
        let font = ("sans-serif", self.font_px).into_font().color(&RGBColor(40, 40, 40));
        let text_h = text_box("Ag", self.font_px).1 as i32;
        for (k, (label, swatch)) in self.entries.iter().enumerate() {
            let (col, row) = (k as u32 % self.cols, k as u32 / self.cols);
            let x = left + (col * self.col_w) as i32;
            let top = (LEGEND_PAD_PX + row * self.row_h) as i32;
            let mid = top + text_h / 2;
            match *swatch {
                Swatch::Line(style, width) => style.draw_sample(area, (x, mid), SAMPLE_PX, width)?,
                Swatch::Block(c) => area.draw(&Rectangle::new([(x + 2, mid - 5), (x + SAMPLE_PX - 2, mid + 5)], c.filled())).map_err(draw_error)?,
                Swatch::Marker(c) => area
                    .draw(&Polygon::new(vec![(x + SAMPLE_PX / 2 - 5, mid - 4), (x + SAMPLE_PX / 2 + 5, mid - 4), (x + SAMPLE_PX / 2, mid + 4)], c.filled()))
                    .map_err(draw_error)?,
            }
            area.draw(&Text::new(label.clone(), (x + SAMPLE_PX + SAMPLE_GAP_PX, top), font.clone())).map_err(draw_error)?;
        }
        Ok(())
    }
}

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

    /// A column of `n` labels 40 px wide and 16 px tall, `step` px apart downwards.
    fn column(n: usize, x: f64, step: f64) -> Vec<LabelBox> {
        (0..n).map(|i| LabelBox { x, y: 10.0 + step * i as f64, w: 40.0, h: 16.0 }).collect()
    }

    fn no_two_overlap(boxes: &[LabelBox], kept: &[usize]) -> bool {
        kept.iter().all(|&a| kept.iter().all(|&b| a == b || !boxes[a].overlaps(&boxes[b], 0.0)))
    }

    #[test]
    fn thinning_keeps_the_ends_and_every_other_label() {
        // 16 labels 10 px apart, 16 px tall: each overlaps its neighbours, not the next but one.
        let boxes = column(16, 0.0, 10.0);
        let kept = thin_labels(&boxes, &run_priority(16, None), &[], 2.0);
        assert!(no_two_overlap(&boxes, &kept), "{kept:?}");
        assert_eq!(kept.first(), Some(&0));
        assert_eq!(kept.last(), Some(&15));
        // 0, 2, …, 12 then 15 (14 touches 15 within the 2 px gap).
        assert_eq!(kept, vec![0, 2, 4, 6, 8, 10, 12, 15]);
        // Spaced out, all are kept.
        let wide = column(16, 0.0, 20.0);
        assert_eq!(thin_labels(&wide, &run_priority(16, None), &[], 2.0), (0..16).collect::<Vec<_>>());
    }

    #[test]
    fn thinning_keeps_the_favourite_and_clears_blocked_boxes() {
        let boxes = column(16, 0.0, 10.0);
        // Label 5 nearest the operating point: kept, so 4 and 6 go.
        let kept = thin_labels(&boxes, &run_priority(16, Some(5)), &[], 2.0);
        assert!(kept.contains(&5) && !kept.contains(&4) && !kept.contains(&6), "{kept:?}");
        assert!(no_two_overlap(&boxes, &kept));
        // A legend over labels 0-2 pushes them out, and the first label left is kept.
        let legend = LabelBox { x: 0.0, y: 0.0, w: 100.0, h: 40.0 };
        let kept = thin_labels(&boxes, &run_priority(16, None), &[legend], 2.0);
        assert!(kept.iter().all(|&i| !boxes[i].overlaps(&legend, 2.0)), "{kept:?}");
        assert_eq!(kept.first(), Some(&4), "3 lies within the gap below the legend");
        // A box that is not finite is never kept; indices out of range are skipped.
        let mut bad = column(3, 0.0, 30.0);
        bad[1].x = f64::NAN;
        assert_eq!(thin_labels(&bad, &[0, 1, 2, 7], &[], 2.0), vec![0, 2]);
    }

    #[test]
    fn two_runs_share_the_space() {
        // Family A: 10 labels 20 px apart, none overlapping. Family B: two labels on
        // top of A's 3rd and 6th. Taking A whole first would leave B nothing; in turns,
        // B's ends come before A's every-other labels.
        let mut boxes = column(10, 0.0, 20.0);
        boxes.push(LabelBox { x: 20.0, y: 52.0, ..boxes[0] });
        boxes.push(LabelBox { x: 20.0, y: 112.0, ..boxes[0] });
        let runs = vec![((0..10).collect::<Vec<_>>(), None), (vec![10, 11], None)];
        let p = runs_priority(&runs);
        assert_eq!(&p[..4], &[0, 10, 9, 11], "anchors of both runs first");
        let mut sorted = p.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..12).collect::<Vec<_>>(), "every label tried once");
        let kept = thin_labels(&boxes, &p, &[], 2.0);
        assert!(no_two_overlap(&boxes, &kept));
        assert!(kept.contains(&10) && kept.contains(&11), "{kept:?}");
        assert_eq!(kept.len(), 10, "A loses the two under B: {kept:?}");
        // A run after another in plain order loses its labels.
        let plain: Vec<usize> = run_priority(10, None).into_iter().chain([10, 11]).collect();
        assert!(!thin_labels(&boxes, &plain, &[], 2.0).contains(&10));
    }

    #[test]
    fn a_label_with_other_places_moves_instead_of_going() {
        // Two labels on one spot: the second has a place further down and takes it.
        let a = LabelBox { x: 0.0, y: 0.0, w: 40.0, h: 16.0 };
        let moved = LabelBox { y: 30.0, ..a };
        let placed = place_labels(&[vec![a], vec![a, moved]], &[0, 1], &[], 2.0);
        assert_eq!(placed, vec![(0, a), (1, moved)]);
        // Without the second place it is left out.
        assert_eq!(place_labels(&[vec![a], vec![a]], &[0, 1], &[], 2.0), vec![(0, a)]);
    }

    #[test]
    fn run_priority_lists_each_label_once() {
        assert_eq!(run_priority(0, None), Vec::<usize>::new());
        assert_eq!(run_priority(1, Some(0)), vec![0]);
        assert_eq!(run_priority(6, Some(3)), vec![0, 5, 3, 2, 4, 1]);
        assert_eq!(run_priority(6, Some(9)), vec![0, 5, 2, 4, 1, 3]);
    }

    #[test]
    fn titles_fit_or_shrink_or_are_cut() {
        let long = "Danger map: critical speed bands by wheel diameter";
        let short = "Critical speed bands";
        assert_eq!(fit_title(&[long, short], 20, 976), (long.to_string(), 20));
        assert_eq!(fit_title(&[long, short], 20, 336), (short.to_string(), 20));
        // Narrower than the short title at 20 px: a smaller size.
        let (t, s) = fit_title(&[long, short], 20, 150);
        assert_eq!(t, short);
        assert!(s < 20 && s >= MIN_TITLE_PX && text_box(&t, s).0 <= 150.0, "{s}");
        // Too narrow for any size: cut with an ellipsis, still within the width.
        let (t, s) = fit_title(&[long, short], 20, 60);
        assert!(t.ends_with('…') && s == MIN_TITLE_PX && text_box(&t, s).0 <= 60.0, "{t}");
        // The longest cut that fits: one more character would not.
        let kept = t.trim_end_matches('…').chars().count();
        let longer: String = short.chars().take(kept + 1).collect();
        assert!(text_box(&format!("{}…", longer.trim_end()), s).0 > 60.0, "{t}");
        // A megabyte of name is cut as quickly.
        let huge = "x".repeat(1 << 20);
        let (t, _) = fit_title(&[&huge], 16, 300);
        assert!(t.ends_with('…') && text_box(&t, MIN_TITLE_PX).0 <= 300.0);
    }

    #[test]
    fn series_styles_differ_for_21_series() {
        let styles: Vec<SeriesStyle> = (0..21).map(series_style).collect();
        for (i, a) in styles.iter().enumerate() {
            assert!(styles[i + 1..].iter().all(|b| b != a), "series {i} repeats");
        }
        // Neighbours differ in dash as well as colour.
        assert!(styles.windows(2).all(|p| p[0].dash != p[1].dash && p[0].colour != p[1].colour));
    }

    #[test]
    fn sizes_are_bounded() {
        assert!(check_size(800, 500).is_ok());
        assert!(check_size(0, 500).is_err());
        assert!(check_size(800, 100_000).is_err());
    }
}
