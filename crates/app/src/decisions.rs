//! What a depot decides from the rule of the paper: whether a wheel runs on, near
//! or clear of a band, which speeds it must avoid, how much wear until it runs into
//! the next band, and how much of its life it spends inside bands
//! (docs/decisions.md).
//!
//! The words mean the same everywhere (the calculator's verdict, the CLI's `order`,
//! `plan-turning` and `fleet`, the CSV exports, the page and the embed); they are
//! defined here once:
//!
//! - a **band** of order N is the set of operating points where N f2 lies within
//!   f1 ± tolerance: speeds π D (f1 ∓ tol) / N at a diameter, diameters
//!   N v / (π (f1 ± tol)) at a speed;
//! - **on**: inside a band, |f1 − N f2| ≤ tol for the nearest order N;
//! - **near**: outside every band but tol < |f1 − N f2| ≤ [`NEAR_FACTOR`] · tol;
//! - **clear**: farther than that from every band;
//! - **diameter wear**: the reduction of the rolling-circle diameter, mm; a wheel
//!   wears from its new diameter towards its limit, so it meets bands of ever
//!   lower order at a constant speed.
//!
//! Everything is in the units people type (mm, km/h, Hz); the closed forms are in
//! [`wheel_polygon_core::critical`], in SI.

use serde::{Deserialize, Serialize};

use wheel_polygon_core::critical::{self, analyse_order};
use wheel_polygon_core::units::{kmh_to_m_s, m_s_to_kmh, m_to_mm, mm_to_m};

/// How many tolerances away from a band's centre line still counts as "near" it:
/// a point within tol of N f2 is on the band, within 2 tol near it. Not from the
/// paper: a product choice, documented in docs/decisions.md.
pub const NEAR_FACTOR: f64 = 2.0;

/// How an operating point stands against one constant frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Farther than [`NEAR_FACTOR`] tolerances from every band's centre line.
    Clear,
    /// Outside every band, within [`NEAR_FACTOR`] tolerances of a centre line.
    Near,
    /// Inside a band: N f2 within f1 ± tolerance, an N-lobed polygon grows fast.
    On,
}

impl Status {
    /// The word used on the page, in the CLI and in the exports.
    pub fn word(self) -> &'static str {
        match self {
            Status::On => "on",
            Status::Near => "near",
            Status::Clear => "clear",
        }
    }
}

/// The status of a point whose nearest passing frequency N f2 is `off_hz` from f1.
pub fn status_of(off_hz: f64, tolerance_hz: f64) -> Status {
    if off_hz <= tolerance_hz {
        Status::On
    } else if off_hz <= NEAR_FACTOR * tolerance_hz {
        Status::Near
    } else {
        Status::Clear
    }
}

/// The status of a wheel of `diameter_mm` at `speed_kmh` against f1 ± tolerance.
pub fn status_at(diameter_mm: f64, speed_kmh: f64, frequency_hz: f64, tolerance_hz: f64) -> Status {
    let a = analyse_order(mm_to_m(diameter_mm), kmh_to_m_s(speed_kmh), frequency_hz);
    status_of(a.detuning_hz.abs(), tolerance_hz)
}

/// Where a band of speeds lies against the cruise speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The cruise speed is inside the band.
    Contains,
    /// The band lies above the cruise speed.
    Above,
    /// The band lies below the cruise speed.
    Below,
}

/// A band of speeds to avoid at the wheel's diameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedBand {
    pub order: u32,
    pub frequency_hz: f64,
    pub from_kmh: f64,
    pub to_kmh: f64,
    pub side: Side,
    /// How far the cruise speed is from the band's nearest edge, km/h; 0 inside it.
    pub margin_kmh: f64,
}

/// Most bands listed as containing the cruise speed: bands overlap only at orders
/// above f1 / (2 tol) (57 at 580 ± 5 Hz), where the nearest three say enough.
pub const MAX_CONTAINING_BANDS: usize = 3;

/// The bands of speeds to avoid at `diameter_mm` for f1 ± tolerance: those that
/// contain `speed_kmh` (the nearest [`MAX_CONTAINING_BANDS`]), and the nearest band
/// wholly below it and wholly above it; nearest first.
pub fn avoid_speeds(diameter_mm: f64, speed_kmh: f64, frequency_hz: f64, tolerance_hz: f64) -> Vec<SpeedBand> {
    let d = mm_to_m(diameter_mm);
    let f2 = critical::rotation_frequency_hz(kmh_to_m_s(speed_kmh), d);
    let band = |n: u32| {
        let (a, b) = critical::speed_band_m_s(d, frequency_hz, tolerance_hz, n);
        (m_s_to_kmh(a), m_s_to_kmh(b))
    };
    let make = |n: u32| {
        let (lo, hi) = band(n);
        let (side, margin) = if speed_kmh < lo {
            (Side::Above, lo - speed_kmh)
        } else if speed_kmh > hi {
            (Side::Below, speed_kmh - hi)
        } else {
            (Side::Contains, 0.0)
        };
        SpeedBand { order: n, frequency_hz, from_kmh: lo, to_kmh: hi, side, margin_kmh: margin }
    };
    // The orders whose band contains v run from ⌈(f1 − tol) / f2⌉ to ⌊(f1 + tol) / f2⌋;
    // the band above is the order just below them, the band below the order just above.
    let m = frequency_hz / f2;
    let m_lo = ((frequency_hz - tolerance_hz).max(0.0) / f2).ceil().max(1.0);
    let m_hi = ((frequency_hz + tolerance_hz) / f2).floor();
    let mut out = Vec::new();
    if m_lo <= m_hi {
        let centre = m.round().clamp(m_lo, m_hi);
        let mut inside: Vec<u32> = Vec::new();
        let span = MAX_CONTAINING_BANDS as f64;
        let (a, b) = ((centre - span).max(m_lo), (centre + span).min(m_hi));
        let mut n = a;
        while n <= b {
            inside.push(n as u32);
            n += 1.0;
        }
        wheel_polygon_core::sorting::sort_by(&mut inside, |&x, &y| (f64::from(x) - m).abs().total_cmp(&(f64::from(y) - m).abs()));
        out.extend(inside.into_iter().take(MAX_CONTAINING_BANDS).map(make).filter(|b| b.side == Side::Contains));
    }
    // Guard the edges against rounding: step until the band truly lies outside.
    let mut above = m_lo - 1.0;
    while above >= 1.0 && band(above as u32).0 <= speed_kmh {
        above -= 1.0;
    }
    if above >= 1.0 {
        out.push(make(above as u32));
    }
    let mut below = m_hi.max(0.0) + 1.0;
    while band(below as u32).1 >= speed_kmh {
        below += 1.0;
    }
    out.push(make(below as u32));
    wheel_polygon_core::sorting::sort_by(&mut out, |x, y| x.margin_kmh.total_cmp(&y.margin_kmh).then(x.order.cmp(&y.order)));
    out
}

/// A band of diameters at one speed, as a wearing wheel meets it: it enters at the
/// large end and leaves at the small end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiameterBand {
    pub order: u32,
    pub frequency_hz: f64,
    /// The band's large end, where a wearing wheel enters it, mm.
    pub from_diameter_mm: f64,
    /// The band's small end, where it leaves, mm.
    pub to_diameter_mm: f64,
}

/// The bands of diameters at `speed_kmh` that reach [low_mm, high_mm], largest
/// first, not clipped. The caller bounds their number
/// ([`crate::calculator::check_diameter_rows`]).
pub fn diameter_bands(speed_kmh: f64, frequency_hz: f64, tolerance_hz: f64, low_mm: f64, high_mm: f64) -> Vec<DiameterBand> {
    critical::diameter_bands(kmh_to_m_s(speed_kmh), frequency_hz, tolerance_hz, mm_to_m(low_mm), mm_to_m(high_mm))
        .into_iter()
        .map(|(n, (a, b))| DiameterBand { order: n, frequency_hz, from_diameter_mm: m_to_mm(b), to_diameter_mm: m_to_mm(a) })
        .collect()
}

/// The band a wearing wheel is in now, and where it leaves it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InBand {
    pub order: u32,
    pub frequency_hz: f64,
    pub leaves_at_diameter_mm: f64,
    /// Diameter wear until it leaves the band, mm.
    pub diameter_wear_mm: f64,
}

/// The next band a wearing wheel enters, below its current diameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NextBand {
    pub order: u32,
    pub frequency_hz: f64,
    pub enters_at_diameter_mm: f64,
    /// Diameter wear until it enters, mm (the diameter now minus the band's large end).
    pub diameter_wear_mm: f64,
}

/// Where a wheel of `diameter_mm`, wearing at `speed_kmh`, stands against the bands
/// down to `limit_mm`: the band it is in (if any) and the next band it enters below
/// its diameter (None when none starts before the limit).
pub fn wear_ahead(diameter_mm: f64, speed_kmh: f64, frequency_hz: f64, tolerance_hz: f64, limit_mm: f64) -> (Option<InBand>, Option<NextBand>) {
    let bands = diameter_bands(speed_kmh, frequency_hz, tolerance_hz, limit_mm.min(diameter_mm), diameter_mm);
    wear_ahead_in(&bands, diameter_mm, limit_mm)
}

/// [`wear_ahead`] on bands already made (largest first).
pub fn wear_ahead_in(bands: &[DiameterBand], diameter_mm: f64, limit_mm: f64) -> (Option<InBand>, Option<NextBand>) {
    // Bands sorted by order, largest first: both ends fall along the list. Where
    // bands overlap (orders above f1 / (2 tol)) the wheel leaves a run of them at
    // once: it stays "in band" until the last overlapping band ends.
    let idx = bands.partition_point(|b| b.from_diameter_mm >= diameter_mm);
    let first = bands[..idx].iter().position(|b| b.to_diameter_mm <= diameter_mm);
    let mut after = idx;
    let inside = first.map(|j| {
        let mut leave = diameter_mm;
        let mut order = &bands[j];
        for (k, b) in bands.iter().enumerate().skip(j) {
            if b.from_diameter_mm < leave && k >= idx {
                break;
            }
            if b.to_diameter_mm < leave {
                leave = b.to_diameter_mm;
                order = b;
            }
            after = k + 1;
        }
        InBand { order: order.order, frequency_hz: order.frequency_hz, leaves_at_diameter_mm: leave, diameter_wear_mm: diameter_mm - leave }
    });
    let next = bands.get(after).filter(|b| b.from_diameter_mm >= limit_mm).map(|b| NextBand {
        order: b.order,
        frequency_hz: b.frequency_hz,
        enters_at_diameter_mm: b.from_diameter_mm,
        diameter_wear_mm: diameter_mm - b.from_diameter_mm,
    });
    (inside, next)
}

/// The diameter wear a wheel of `diameter_mm` runs clear of every band of `bands`
/// (largest first) before it enters one, or before the limit: 0 inside a band.
/// The second value is true when no band starts before the limit.
pub fn clear_wear_in(bands: &[DiameterBand], diameter_mm: f64, limit_mm: f64) -> (f64, bool) {
    let (inside, next) = wear_ahead_in(bands, diameter_mm, limit_mm);
    clear_wear_of(inside.as_ref(), next.as_ref(), diameter_mm, limit_mm)
}

/// [`clear_wear_in`] from a [`wear_ahead_in`] answer already made.
pub fn clear_wear_of(inside: Option<&InBand>, next: Option<&NextBand>, diameter_mm: f64, limit_mm: f64) -> (f64, bool) {
    match (inside, next) {
        (Some(_), _) => (0.0, false),
        (None, Some(n)) => (n.diameter_wear_mm, false),
        (None, None) => ((diameter_mm - limit_mm).max(0.0), true),
    }
}

/// The diameter wear a wheel of `diameter_mm` at `speed_kmh` runs before it enters
/// a band of f1 ± tolerance (0 when it is on one), with that band's order: the core's
/// closed form ([`critical::next_band_below`]) in mm (None: no band lies below).
pub fn band_wear(diameter_mm: f64, speed_kmh: f64, frequency_hz: f64, tolerance_hz: f64) -> (f64, Option<u32>) {
    if status_at(diameter_mm, speed_kmh, frequency_hz, tolerance_hz) == Status::On {
        let a = analyse_order(mm_to_m(diameter_mm), kmh_to_m_s(speed_kmh), frequency_hz);
        return (0.0, Some(a.nearest_order));
    }
    if frequency_hz - tolerance_hz <= 0.0 {
        return (0.0, None);
    }
    match critical::next_band_below(mm_to_m(diameter_mm), kmh_to_m_s(speed_kmh), frequency_hz, tolerance_hz) {
        Some((n, end_m)) => (diameter_mm - m_to_mm(end_m), Some(n)),
        None => (diameter_mm.max(0.0), None),
    }
}

/// The bands a wheel crosses over its life at one speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Life {
    pub new_mm: f64,
    pub limit_mm: f64,
    pub speed_kmh: f64,
    /// Each band's stretch of the life, clipped to new → limit, largest first.
    pub bands: Vec<DiameterBand>,
    /// The share of the diameter wear from new to limit spent inside bands, 0 … 1
    /// (overlapping bands counted once).
    pub in_band_fraction: f64,
}

/// The bands between `new_mm` and `limit_mm` at `speed_kmh` for each f1 of
/// `frequencies_hz` (together: the fraction counts a stretch inside any band once).
pub fn life(new_mm: f64, limit_mm: f64, speed_kmh: f64, frequencies_hz: &[f64], tolerance_hz: f64) -> Life {
    let mut bands: Vec<DiameterBand> = frequencies_hz
        .iter()
        .flat_map(|&f| diameter_bands(speed_kmh, f, tolerance_hz, limit_mm, new_mm))
        .map(|b| DiameterBand { from_diameter_mm: b.from_diameter_mm.min(new_mm), to_diameter_mm: b.to_diameter_mm.max(limit_mm), ..b })
        .collect();
    wheel_polygon_core::sorting::sort_by(&mut bands, |a, b| b.from_diameter_mm.total_cmp(&a.from_diameter_mm).then(a.frequency_hz.total_cmp(&b.frequency_hz)));
    Life { new_mm, limit_mm, speed_kmh, in_band_fraction: covered(&bands) / (new_mm - limit_mm), bands }
}

/// The length of the union of the bands' stretches (sorted by large end, largest first), mm.
fn covered(bands: &[DiameterBand]) -> f64 {
    let mut total = 0.0;
    let mut low = f64::INFINITY;
    for b in bands {
        let (hi, lo) = (b.from_diameter_mm.min(low), b.to_diameter_mm);
        if hi > lo {
            total += hi - lo;
        }
        low = low.min(lo);
    }
    total
}

/// Diameter wear in mm at `rate_mm_per_100000km` as distance run, km.
pub fn distance_km(diameter_wear_mm: f64, rate_mm_per_100000km: f64) -> f64 {
    diameter_wear_mm / rate_mm_per_100000km * 100_000.0
}

/// The whole number of km/h at or below `x` (a band's low end said outward).
fn down(x: f64) -> String {
    format!("{}", x.floor() as i64)
}
/// The whole number of km/h at or above `x` (a band's high end said outward).
fn up(x: f64) -> String {
    format!("{}", x.ceil() as i64)
}

/// "175,000": a distance rounded to the nearest 1,000 km, thousands separated.
pub fn km_text(km: f64) -> String {
    let k = (km / 1000.0).round() as i64;
    if k == 0 {
        return format!("{:.0}", km.round());
    }
    let s = (k * 1000).to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// A band's speeds as said: rounded outward to whole km/h, so the range said
/// covers the band ("301–307 km/h (19 lobes)").
pub fn speed_band_text(b: &SpeedBand) -> String {
    format!("{}–{} km/h ({} lobes)", down(b.from_kmh), up(b.to_kmh), b.order)
}

/// The action line for one f1: what to do at this operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Action {
    pub tolerance_hz: f64,
    pub status: Status,
    /// How far the cruise speed is from the nearest band's edge, km/h (0 inside one).
    pub speed_margin_kmh: f64,
    /// The band containing the cruise speed (if any) and the nearest band below and above it.
    pub avoid_speeds_kmh: Vec<SpeedBand>,
    /// The band the wheel is in now, at the cruise speed.
    pub in_band: Option<InBand>,
    /// The next band the wheel enters as it wears at the cruise speed, before the limit.
    pub next_band: Option<NextBand>,
    /// With a wear rate: the distance until the wheel enters `next_band`, km.
    pub distance_to_next_band_km: Option<f64>,
    /// The wheel's life at the cruise speed for this f1.
    pub life: Life,
    /// The plain sentence the page leads with.
    pub sentence: String,
}

/// The wheel's life, and the wear rate that turns diameter wear into distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelLife {
    pub new_mm: f64,
    pub limit_mm: f64,
    pub rate_mm_per_100000km: Option<f64>,
}

/// The action line at a checked operating point (diameter within the life).
pub fn action(diameter_mm: f64, speed_kmh: f64, frequency_hz: f64, tolerance_hz: f64, w: WheelLife) -> Action {
    let a = analyse_order(mm_to_m(diameter_mm), kmh_to_m_s(speed_kmh), frequency_hz);
    let status = status_of(a.detuning_hz.abs(), tolerance_hz);
    let avoid = avoid_speeds(diameter_mm, speed_kmh, frequency_hz, tolerance_hz);
    let (in_band, next_band) = wear_ahead(diameter_mm, speed_kmh, frequency_hz, tolerance_hz, w.limit_mm);
    let distance = match (&next_band, w.rate_mm_per_100000km) {
        (Some(n), Some(r)) => Some(distance_km(n.diameter_wear_mm, r)),
        _ => None,
    };
    let life = life(w.new_mm, w.limit_mm, speed_kmh, &[frequency_hz], tolerance_hz);
    let margin = avoid.first().map_or(0.0, |b| b.margin_kmh);
    let sentence = sentence(diameter_mm, speed_kmh, status, &avoid, in_band.as_ref(), next_band.as_ref(), w);
    Action {
        tolerance_hz,
        status,
        speed_margin_kmh: margin,
        avoid_speeds_kmh: avoid,
        in_band,
        next_band,
        distance_to_next_band_km: distance,
        life,
        sentence,
    }
}

fn one(x: f64) -> String {
    crate::fields::text((x * 10.0).round() / 10.0)
}

fn sentence(d: f64, v: f64, status: Status, avoid: &[SpeedBand], in_band: Option<&InBand>, next: Option<&NextBand>, w: WheelLife) -> String {
    let mut s = format!("{} mm at {} km/h: ", one(d), one(v));
    match avoid.first() {
        Some(b) if b.side == Side::Contains => s += &format!("on the {}-lobe band, a {}-lobed polygon can grow fast.", b.order, b.order),
        Some(b) => {
            let where_ = if b.side == Side::Above { "below" } else { "above" };
            s += &format!("{}, {} km/h {where_} the {}-lobe band.", status.word(), one(b.margin_kmh), b.order);
        }
        None => s += status.word(),
    }
    let listed: Vec<String> = avoid.iter().map(speed_band_text).collect();
    match listed.len() {
        0 => {}
        1 => s += &format!(" Avoid {}.", listed[0]),
        n => s += &format!(" Avoid {} and {}.", listed[..n - 1].join(", "), listed[n - 1]),
    }
    let wear = |mm: f64| match w.rate_mm_per_100000km {
        Some(r) => format!("{} mm of wear, about {} km at {} mm per 100,000 km", one(mm), km_text(distance_km(mm, r)), crate::fields::text(r)),
        None => format!("{} mm of wear", one(mm)),
    };
    if let Some(b) = in_band {
        s += &format!(" The wheel leaves the {}-lobe band at {} mm: {}.", b.order, one(b.leaves_at_diameter_mm), wear(b.diameter_wear_mm));
    }
    match next {
        Some(n) => s += &format!(" The wheel enters the {}-lobe band at {} mm: {}.", n.order, one(n.enters_at_diameter_mm), wear(n.diameter_wear_mm)),
        None if d < w.limit_mm => s += &format!(" The wheel is below its limit diameter ({} mm).", one(w.limit_mm)),
        None => s += &format!(" No further band starts before the limit diameter ({} mm) at this speed.", one(w.limit_mm)),
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// v_N = π D f1 / N in km/h.
    fn v_kmh(d_mm: f64, f: f64, n: u32) -> f64 {
        3.6 * PI * d_mm * 1e-3 * f / f64::from(n)
    }
    /// D_N = N v / (π f1) in mm.
    fn d_mm(v_kmh: f64, f: f64, n: u32) -> f64 {
        1e3 * f64::from(n) * v_kmh / 3.6 / (PI * f)
    }

    #[test]
    fn the_issue_example_880_mm_at_300_kmh() {
        let w = WheelLife { new_mm: 920.0, limit_mm: 830.0, rate_mm_per_100000km: Some(2.0) };
        let a = action(880.0, 300.0, 580.0, 5.0, w);
        // 19 × f2 = 572.7 Hz, 7.3 Hz from 580: outside the ±5 Hz band, inside ±10 Hz.
        assert_eq!(a.status, Status::Near);
        let b19 = &a.avoid_speeds_kmh[0];
        assert_eq!((b19.order, b19.side), (19, Side::Above));
        assert!((b19.from_kmh - v_kmh(880.0, 575.0, 19)).abs() < 1e-9);
        assert!((b19.to_kmh - v_kmh(880.0, 585.0, 19)).abs() < 1e-9);
        assert!((b19.from_kmh - 301.2).abs() < 0.05, "{}", b19.from_kmh);
        assert!((a.speed_margin_kmh - 1.2).abs() < 0.05);
        let b20 = &a.avoid_speeds_kmh[1];
        assert_eq!((b20.order, b20.side), (20, Side::Below));
        assert!((b20.from_kmh - v_kmh(880.0, 575.0, 20)).abs() < 1e-9 && (b20.to_kmh - 291.1).abs() < 0.05);
        assert_eq!(a.avoid_speeds_kmh.len(), 2);
        let n = a.next_band.as_ref().unwrap();
        assert_eq!(n.order, 19);
        assert!((n.enters_at_diameter_mm - d_mm(300.0, 575.0, 19)).abs() < 1e-9);
        assert!((n.enters_at_diameter_mm - 876.5).abs() < 0.05);
        assert!((n.diameter_wear_mm - 3.5).abs() < 0.05);
        assert!((a.distance_to_next_band_km.unwrap() - n.diameter_wear_mm / 2.0 * 1e5).abs() < 1e-6);
        assert!(a.in_band.is_none());
        assert!(a.sentence.starts_with("880 mm at 300 km/h: near, 1.2 km/h below the 19-lobe band."), "{}", a.sentence);
        assert!(a.sentence.contains("Avoid 301–307 km/h (19 lobes) and 286–292 km/h (20 lobes)."), "{}", a.sentence);
        assert!(a.sentence.contains("enters the 19-lobe band at 876.5 mm: 3.5 mm of wear, about 175,000 km at 2 mm per 100,000 km."), "{}", a.sentence);
    }

    #[test]
    fn a_point_inside_a_band_is_on_and_leaves_at_its_small_end() {
        // 301.2 … 306.4 km/h is order 19's band at 880 mm: 304 km/h is inside.
        let w = WheelLife { new_mm: 920.0, limit_mm: 830.0, rate_mm_per_100000km: None };
        let a = action(880.0, 304.0, 580.0, 5.0, w);
        assert_eq!(a.status, Status::On);
        assert_eq!(a.avoid_speeds_kmh[0].side, Side::Contains);
        assert_eq!(a.avoid_speeds_kmh[0].order, 19);
        assert_eq!(a.speed_margin_kmh, 0.0);
        assert_eq!(a.avoid_speeds_kmh.len(), 3);
        let sides: Vec<Side> = a.avoid_speeds_kmh.iter().map(|b| b.side).collect();
        assert!(sides.contains(&Side::Above) && sides.contains(&Side::Below));
        let ib = a.in_band.unwrap();
        assert_eq!(ib.order, 19);
        assert!((ib.leaves_at_diameter_mm - d_mm(304.0, 585.0, 19)).abs() < 1e-9);
        // The next band after it is order 18's, entered at its large end.
        let n = a.next_band.unwrap();
        assert_eq!(n.order, 18);
        assert!((n.enters_at_diameter_mm - d_mm(304.0, 575.0, 18)).abs() < 1e-9);
        assert!(a.sentence.contains("on the 19-lobe band"), "{}", a.sentence);
    }

    #[test]
    fn status_at_agrees_with_the_speed_bands_on_a_grid() {
        for &(f, tol) in &[(580.0, 5.0), (300.0, 2.0), (616.0, 12.0), (50.0, 0.5)] {
            for d in [830.0, 861.3, 880.0, 915.0] {
                let mut v = 150.0;
                while v < 400.0 {
                    let inside = avoid_speeds(d, v, f, tol).iter().any(|b| b.side == Side::Contains);
                    assert_eq!(status_at(d, v, f, tol) == Status::On, inside, "{d} mm {v} km/h {f}±{tol}");
                    // The nearest bands above and below are the neighbours of the orders that contain v.
                    for b in avoid_speeds(d, v, f, tol) {
                        match b.side {
                            Side::Above => assert!(b.from_kmh > v && v_kmh(d, f - tol, b.order - 1) > b.from_kmh),
                            Side::Below => assert!(b.to_kmh < v && v_kmh(d, f + tol, b.order + 1) < b.to_kmh),
                            Side::Contains => assert!(b.from_kmh <= v && v <= b.to_kmh),
                        }
                    }
                    v += 0.37;
                }
            }
        }
    }

    #[test]
    fn next_band_matches_a_fine_scan_of_diameters() {
        for &(v, f, tol) in &[(300.0, 580.0, 5.0), (250.0, 580.0, 5.0), (350.0, 585.0, 2.0), (200.0, 300.0, 10.0)] {
            let mut d = 920.0;
            while d > 835.0 {
                let (inside, next) = wear_ahead(d, v, f, tol, 830.0);
                assert_eq!(inside.is_some(), status_at(d, v, f, tol) == Status::On, "{d} {v}");
                // Scan down from the end of the current band, in 1 µm steps.
                let mut x = inside.as_ref().map_or(d, |b| b.leaves_at_diameter_mm - 1e-3);
                while x >= 830.0 && status_at(x, v, f, tol) != Status::On {
                    x -= 1e-3;
                }
                match next {
                    Some(n) => assert!((n.enters_at_diameter_mm - x).abs() < 1.1e-3, "{d} {v} {f}: {} vs {x}", n.enters_at_diameter_mm),
                    None => assert!(x < 830.0 + 1e-3),
                }
                d -= 7.3;
            }
        }
    }

    #[test]
    fn life_fraction_is_the_share_inside_bands() {
        let l = life(920.0, 830.0, 300.0, &[580.0], 5.0);
        // A scan of 0.001 mm steps.
        let steps = 90_000;
        let inside = (0..steps).filter(|i| status_at(830.0 + (f64::from(*i) + 0.5) * 1e-3, 300.0, 580.0, 5.0) == Status::On).count();
        assert!((l.in_band_fraction - inside as f64 / f64::from(steps)).abs() < 1e-4, "{}", l.in_band_fraction);
        for b in &l.bands {
            assert!(b.from_diameter_mm <= 920.0 && b.to_diameter_mm >= 830.0 && b.from_diameter_mm > b.to_diameter_mm);
        }
        // Two f1s whose bands overlap count the overlap once.
        let two = life(920.0, 830.0, 300.0, &[580.0, 582.0], 5.0);
        assert!(two.in_band_fraction < 2.0 * l.in_band_fraction && two.in_band_fraction > l.in_band_fraction);
    }

    #[test]
    fn band_wear_in_closed_form_is_wear_ahead() {
        for &(v, f, tol) in &[(300.0, 580.0, 5.0), (250.0, 580.0, 5.0), (120.0, 300.0, 2.0), (200.0, 300.0, 10.0)] {
            let mut d = 919.7;
            while d > 700.0 {
                let (wear, order) = band_wear(d, v, f, tol);
                match wear_ahead(d, v, f, tol, 300.0) {
                    (Some(_), _) => assert_eq!(wear, 0.0, "{d} {v} {f}"),
                    (None, Some(n)) => {
                        assert!((wear - n.diameter_wear_mm).abs() < 1e-9, "{d} {v} {f}: {wear} vs {}", n.diameter_wear_mm);
                        assert_eq!(order, Some(n.order));
                    }
                    (None, None) => assert_eq!(order, None),
                }
                d -= 3.7;
            }
        }
    }

    #[test]
    fn km_text_rounds_to_thousands() {
        assert_eq!(km_text(174_987.0), "175,000");
        assert_eq!(km_text(1_234_567.0), "1,235,000");
        assert_eq!(km_text(400.0), "400");
        assert_eq!(km_text(12_345.0), "12,000");
    }
}
