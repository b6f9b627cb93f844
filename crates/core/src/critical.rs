//! The "constant frequency and integer multiple" rule of polygonal wheel wear
//! (paper, section 2; ../shared/reference/domain.md).
//!
//! A wheel of rolling-circle diameter D running at speed v turns at
//! f2 = v / (π D). A vibration at a fixed frequency f1 leaves m = f1 / f2 wear
//! peaks per revolution (equation 3); when m is a whole number N the peaks fall on
//! the same places every turn and an N-lobed polygon grows. Everything here is SI:
//! metres, metres per second, hertz.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

/// Wheel rotation frequency f2 = v / (π D), Hz.
pub fn rotation_frequency_hz(speed_m_s: f64, diameter_m: f64) -> f64 {
    speed_m_s / (PI * diameter_m)
}

/// Wheel angular velocity ω = 2 v / D, rad/s.
pub fn angular_velocity_rad_s(speed_m_s: f64, diameter_m: f64) -> f64 {
    2.0 * speed_m_s / diameter_m
}

/// Where an operating point sits relative to the integer orders. The application's
/// order report embeds it as it is (`app::calculator::OrderReport`), with the inputs
/// in the units people typed beside it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrderAnalysis {
    pub frequency_hz: f64,
    pub rotation_frequency_hz: f64,
    pub angular_velocity_rad_s: f64,
    /// m = f1 / f2, wear peaks per revolution.
    pub order: f64,
    /// N, the whole number nearest to m (at least 1).
    pub nearest_order: u32,
    /// m − N, in orders.
    pub detuning_orders: f64,
    /// f1 − N f2: how far the constant frequency is from the nearest order's passing frequency.
    pub detuning_hz: f64,
    /// N · f2, the frequency at which an N-lobed polygon excites the wheel, Hz.
    pub passing_frequency_hz: f64,
}

/// The polygon order at one operating point (equation 3 with f2 = v / (π D)).
pub fn analyse_order(diameter_m: f64, speed_m_s: f64, frequency_hz: f64) -> OrderAnalysis {
    let f2 = rotation_frequency_hz(speed_m_s, diameter_m);
    let order = frequency_hz / f2;
    let nearest = order.round().max(1.0);
    OrderAnalysis {
        frequency_hz,
        rotation_frequency_hz: f2,
        angular_velocity_rad_s: angular_velocity_rad_s(speed_m_s, diameter_m),
        order,
        nearest_order: nearest as u32,
        detuning_orders: order - nearest,
        detuning_hz: frequency_hz - nearest * f2,
        passing_frequency_hz: nearest * f2,
    }
}

/// Critical speed for order N: v_N = π D f1 / N, m/s.
pub fn critical_speed_m_s(diameter_m: f64, frequency_hz: f64, order: u32) -> f64 {
    PI * diameter_m * frequency_hz / f64::from(order)
}

/// Critical diameter for order N at speed v: D_N = N v / (π f1), m.
pub fn critical_diameter_m(speed_m_s: f64, frequency_hz: f64, order: u32) -> f64 {
    f64::from(order) * speed_m_s / (PI * frequency_hz)
}

/// Constant frequency implied by an observed polygon: f1 = N v / (π D) (equation 4), Hz.
pub fn implied_frequency_hz(diameter_m: f64, speed_m_s: f64, order: u32) -> f64 {
    f64::from(order) * rotation_frequency_hz(speed_m_s, diameter_m)
}

/// A critical speed and the band of speeds whose N-th passing frequency lies
/// within f1 ± tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalSpeed {
    pub order: u32,
    pub frequency_hz: f64,
    pub speed_m_s: f64,
    /// [v_lo, v_hi] = π D (f1 ∓ tol) / N.
    pub band_m_s: (f64, f64),
}

/// Critical speeds at one diameter for each order in `orders` (ascending order,
/// so descending speed).
pub fn critical_speeds(
    diameter_m: f64,
    frequency_hz: f64,
    tolerance_hz: f64,
    orders: std::ops::RangeInclusive<u32>,
) -> Vec<CriticalSpeed> {
    orders
        .filter(|&n| n >= 1)
        .map(|n| CriticalSpeed {
            order: n,
            frequency_hz,
            speed_m_s: critical_speed_m_s(diameter_m, frequency_hz, n),
            band_m_s: (
                critical_speed_m_s(diameter_m, (frequency_hz - tolerance_hz).max(0.0), n),
                critical_speed_m_s(diameter_m, frequency_hz + tolerance_hz, n),
            ),
        })
        .collect()
}

/// The orders whose band of critical lines, v = π D (f1 ± tol) / N, crosses the
/// window `diameter_m` (low, high) × `speed_m_s` (low, high): N from
/// ⌈π D_low (f1 − tol) / v_high⌉ to ⌊π D_high (f1 + tol) / v_low⌋, at least 1 and
/// at most `max_order`. None when no order's band reaches the window (or a
/// number is NaN).
pub fn orders_crossing(
    frequency_hz: f64,
    tolerance_hz: f64,
    diameter_m: (f64, f64),
    speed_m_s: (f64, f64),
    max_order: u32,
) -> Option<(u32, u32)> {
    let lo = PI * diameter_m.0 * (frequency_hz - tolerance_hz).max(0.0) / speed_m_s.1;
    let hi = PI * diameter_m.1 * (frequency_hz + tolerance_hz) / speed_m_s.0;
    if lo.is_nan() || hi.is_nan() {
        return None;
    }
    // A zero lowest speed reaches every order: hi = ∞ is cut to max_order.
    let lo = lo.ceil().max(1.0);
    let hi = hi.floor().min(f64::from(max_order));
    (lo <= hi).then(|| (lo as u32, hi as u32))
}

/// A critical diameter and the band of diameters whose N-th passing frequency
/// lies within f1 ± tolerance at the given speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalDiameter {
    pub order: u32,
    pub frequency_hz: f64,
    pub diameter_m: f64,
    /// [D_lo, D_hi] = N v / (π (f1 ± tol)).
    pub band_m: (f64, f64),
}

/// How many orders have their critical diameter D_N = N v / (π f1) within
/// [min_diameter_m, max_diameter_m] at this speed: the rows
/// [`critical_diameters`] would return, counted without making them (as f64: at a
/// tiny speed the count exceeds any integer type).
pub fn critical_diameter_count(speed_m_s: f64, frequency_hz: f64, min_diameter_m: f64, max_diameter_m: f64) -> f64 {
    let step = critical_diameter_m(speed_m_s, frequency_hz, 1);
    let n_lo = (min_diameter_m / step).ceil().max(1.0);
    let n_hi = (max_diameter_m / step).floor();
    if !(n_lo.is_finite() && n_hi.is_finite()) {
        // A zero speed or a NaN: as many orders as there are numbers.
        return f64::INFINITY;
    }
    (n_hi - n_lo + 1.0).max(0.0)
}

/// Critical diameters at one speed for the orders whose D_N lies in
/// [min_diameter_m, max_diameter_m], largest diameter first: the order in
/// which a wearing wheel meets them, new to limit.
pub fn critical_diameters(
    speed_m_s: f64,
    frequency_hz: f64,
    tolerance_hz: f64,
    min_diameter_m: f64,
    max_diameter_m: f64,
) -> Vec<CriticalDiameter> {
    // D_N grows linearly with N: only orders between these bounds can qualify.
    let step = critical_diameter_m(speed_m_s, frequency_hz, 1);
    let n_lo = (min_diameter_m / step).ceil().max(1.0) as u32;
    let n_hi = (max_diameter_m / step).floor().max(0.0) as u32;
    let mut out: Vec<CriticalDiameter> = (n_lo..=n_hi)
        .map(|n| {
            let hi_f = frequency_hz + tolerance_hz;
            let lo_f = (frequency_hz - tolerance_hz).max(f64::MIN_POSITIVE);
            CriticalDiameter {
                order: n,
                frequency_hz,
                diameter_m: critical_diameter_m(speed_m_s, frequency_hz, n),
                band_m: (
                    critical_diameter_m(speed_m_s, hi_f, n),
                    critical_diameter_m(speed_m_s, lo_f, n),
                ),
            }
        })
        .filter(|c| c.diameter_m >= min_diameter_m && c.diameter_m <= max_diameter_m)
        .collect();
    crate::sorting::sort_by(&mut out, |a, b| b.diameter_m.total_cmp(&a.diameter_m));
    out
}

/// Order N's band of speeds at one diameter: the speeds at which N f2 lies within
/// f1 ± tolerance, [π D (f1 − tol) / N, π D (f1 + tol) / N], m/s.
pub fn speed_band_m_s(diameter_m: f64, frequency_hz: f64, tolerance_hz: f64, order: u32) -> (f64, f64) {
    (
        critical_speed_m_s(diameter_m, (frequency_hz - tolerance_hz).max(0.0), order),
        critical_speed_m_s(diameter_m, frequency_hz + tolerance_hz, order),
    )
}

/// Order N's band of diameters at one speed: the diameters at which N f2 lies
/// within f1 ± tolerance, [N v / (π (f1 + tol)), N v / (π (f1 − tol))], m (the
/// upper end infinite when the tolerance reaches f1).
pub fn diameter_band_m(speed_m_s: f64, frequency_hz: f64, tolerance_hz: f64, order: u32) -> (f64, f64) {
    // A tolerance reaching f1 divides by zero: the upper end is +∞.
    (
        critical_diameter_m(speed_m_s, frequency_hz + tolerance_hz, order),
        critical_diameter_m(speed_m_s, (frequency_hz - tolerance_hz).max(0.0), order),
    )
}

/// The band of f1 ± tolerance a wheel of `diameter_m` at `speed_m_s` enters next as it
/// wears: the largest order N whose band's large end N v / (π (f1 − tol)) lies below
/// the diameter, N = ⌈π D (f1 − tol) / v⌉ − 1, with that end, m. None when no band lies
/// below, or f1 − tol ≤ 0. O(1): the fleet table asks it of every wheel.
pub fn next_band_below(diameter_m: f64, speed_m_s: f64, frequency_hz: f64, tolerance_hz: f64) -> Option<(u32, f64)> {
    let lo_f = frequency_hz - tolerance_hz;
    if lo_f <= 0.0 {
        return None;
    }
    let guess = (PI * diameter_m * lo_f / speed_m_s).ceil() - 1.0;
    // At an exact edge the rounding can leave the guess one order high (its large end
    // reaching the diameter), never more: one step back is the whole correction.
    let n = if guess >= 1.0 && diameter_band_m(speed_m_s, frequency_hz, tolerance_hz, guess as u32).1 >= diameter_m { guess - 1.0 } else { guess };
    (n >= 1.0).then(|| (n as u32, diameter_band_m(speed_m_s, frequency_hz, tolerance_hz, n as u32).1))
}

/// The lowest and highest order whose band of diameters at this speed reaches
/// [min_diameter_m, max_diameter_m]: ⌈π D_min (f1 − tol) / v⌉ … ⌊π D_max (f1 + tol) / v⌋,
/// at least 1; None when no order's band does (or a number is not finite).
pub fn diameter_band_orders(speed_m_s: f64, frequency_hz: f64, tolerance_hz: f64, min_diameter_m: f64, max_diameter_m: f64) -> Option<(u32, u32)> {
    let lo = PI * min_diameter_m * (frequency_hz - tolerance_hz).max(0.0) / speed_m_s;
    let hi = PI * max_diameter_m * (frequency_hz + tolerance_hz) / speed_m_s;
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    // Below order 1 (hi < 1) the range is empty: n_hi = 0 < n_lo.
    let (n_lo, n_hi) = (lo.ceil().max(1.0), hi.floor());
    (n_lo <= n_hi).then_some((n_lo as u32, n_hi as u32))
}

/// The orders whose band of diameters at this speed ([`diameter_band_m`]) reaches
/// [min_diameter_m, max_diameter_m], with their bands, largest diameter first (the
/// order in which a wearing wheel meets them): N from ⌈π D_min (f1 − tol) / v⌉ to
/// ⌊π D_max (f1 + tol) / v⌋, at least 1. Bounded by the caller: there are about
/// π (D_max (f1 + tol) − D_min (f1 − tol)) / v of them.
pub fn diameter_bands(
    speed_m_s: f64,
    frequency_hz: f64,
    tolerance_hz: f64,
    min_diameter_m: f64,
    max_diameter_m: f64,
) -> Vec<(u32, (f64, f64))> {
    let Some((n_lo, n_hi)) = diameter_band_orders(speed_m_s, frequency_hz, tolerance_hz, min_diameter_m, max_diameter_m) else {
        return Vec::new();
    };
    (n_lo..=n_hi)
        .rev()
        // The window is exact (tested against a brute force over N): every band reaches the range.
        .map(|n| (n, diameter_band_m(speed_m_s, frequency_hz, tolerance_hz, n)))
        .collect()
}

/// One field observation: a polygon of `order` lobes found on a wheel of this
/// diameter running at this speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldRecord {
    pub diameter_m: f64,
    pub speed_m_s: f64,
    pub order: u32,
}

/// f1 estimated from field records: the implied frequency of each record, their
/// mean and their sample standard deviation (n − 1; none for a single record, which
/// has no spread to measure).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyEstimate {
    pub frequency_hz: f64,
    pub std_hz: Option<f64>,
    pub per_record_hz: Vec<f64>,
}

/// Estimates the constant frequency from field records; `None` for no records.
pub fn estimate_frequency(records: &[FieldRecord]) -> Option<FrequencyEstimate> {
    if records.is_empty() {
        return None;
    }
    let per: Vec<f64> = records
        .iter()
        .map(|r| implied_frequency_hz(r.diameter_m, r.speed_m_s, r.order))
        .collect();
    let n = per.len() as f64;
    let mean = per.iter().sum::<f64>() / n;
    let std = (per.len() > 1).then(|| (per.iter().map(|f| (f - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt());
    Some(FrequencyEstimate {
        frequency_hz: mean,
        std_hz: std,
        per_record_hz: per,
    })
}

#[cfg(test)]
mod next_band_tests {
    use super::*;

    #[test]
    fn the_next_band_below_is_the_largest_order_a_scan_finds() {
        // Second method: every order from 1 up, the largest whose band's large end lies
        // below the diameter. Exact agreement over a grid of diameters, speeds and f1.
        for d_mm in (300..=1500).step_by(37) {
            for v_kmh in [1.0, 37.0, 120.0, 262.0, 300.0, 350.0, 600.0] {
                for (f, tol) in [(580.0, 5.0), (300.0, 0.0), (60.0, 59.5), (5000.0, 200.0)] {
                    let (d, v) = (f64::from(d_mm) * 1e-3, v_kmh / 3.6);
                    let scan = (1..200_000u32).take_while(|&n| diameter_band_m(v, f, tol, n).1 < d).last();
                    let got = next_band_below(d, v, f, tol);
                    assert_eq!(got.map(|g| g.0), scan, "{d_mm} mm, {v_kmh} km/h, {f} ± {tol} Hz");
                    if let Some((n, end)) = got {
                        assert_eq!(end, diameter_band_m(v, f, tol, n).1);
                        assert!(end < d && diameter_band_m(v, f, tol, n + 1).1 >= d);
                    }
                }
            }
        }
        assert_eq!(next_band_below(0.92, 80.0, 5.0, 5.0), None, "f1 − tol = 0");
        // On an exact edge (the large end equal to the diameter) that band is not below.
        let edge = diameter_band_m(80.0, 580.0, 5.0, 20).1;
        assert_eq!(next_band_below(edge, 80.0, 580.0, 5.0).map(|g| g.0), Some(19));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_count_of_critical_diameters_is_the_rows_made() {
        for (v, f, lo, hi) in [(300.0 / 3.6, 580.0, 0.83, 0.92), (1.0 / 3.6, 50.0, 0.3, 1.5), (100.0, 5000.0, 0.9, 0.91), (600.0 / 3.6, 50.0, 0.3, 0.31)] {
            let n = critical_diameters(v, f, 0.0, lo, hi).len();
            assert_eq!(critical_diameter_count(v, f, lo, hi), n as f64, "{v} m/s, {f} Hz");
        }
        assert_eq!(critical_diameter_count(0.0, 580.0, 0.83, 0.92), f64::INFINITY);
        assert_eq!(critical_diameter_count(f64::NAN, 580.0, 0.83, 0.92), f64::INFINITY);
        assert!(critical_diameter_count(1e-300, 5000.0, 0.3, 1.5) > 1e300);
    }
    use crate::units::kmh_to_m_s;

    #[test]
    fn rotation_and_angular_velocity_are_consistent() {
        // ω = 2π f2 must hold for any v, D.
        let (v, d) = (kmh_to_m_s(300.0), 0.915);
        let f2 = rotation_frequency_hz(v, d);
        assert!((angular_velocity_rad_s(v, d) - 2.0 * PI * f2).abs() < 1e-9);
    }

    #[test]
    fn critical_speed_and_diameter_invert_each_other() {
        for n in 1..60 {
            let v = critical_speed_m_s(0.92, 580.0, n);
            assert!((critical_diameter_m(v, 580.0, n) - 0.92).abs() < 1e-12);
            let a = analyse_order(0.92, v, 580.0);
            assert_eq!(a.nearest_order, n);
            assert!(a.detuning_orders.abs() < 1e-9);
        }
    }

    #[test]
    fn bands_contain_the_line_and_widen_with_tolerance() {
        let c = critical_speeds(0.92, 580.0, 5.0, 18..=18)[0];
        assert!(c.band_m_s.0 < c.speed_m_s && c.speed_m_s < c.band_m_s.1);
        // Width 2 π D tol / N.
        assert!((c.band_m_s.1 - c.band_m_s.0 - 2.0 * PI * 0.92 * 5.0 / 18.0).abs() < 1e-9);
        let d = critical_diameters(kmh_to_m_s(300.0), 580.0, 5.0, 0.83, 0.92);
        for x in &d {
            assert!(x.band_m.0 < x.diameter_m && x.diameter_m < x.band_m.1);
        }
    }

    #[test]
    fn a_tolerance_reaching_f1_leaves_the_diameter_band_open_above() {
        let (lo, hi) = diameter_band_m(300.0 / 3.6, 5.0, 5.0, 3);
        assert_eq!(hi, f64::INFINITY);
        assert!((lo - 3.0 * 300.0 / 3.6 / (PI * 10.0)).abs() < 1e-12);
        assert_eq!(diameter_band_m(300.0 / 3.6, 5.0, 7.0, 3).1, f64::INFINITY);
    }

    #[test]
    fn the_band_orders_are_exactly_those_whose_band_reaches_the_range() {
        // Brute force over N: band [N v / (π (f1 + tol)), N v / (π (f1 − tol))] meets [a, b].
        for &(v_kmh, f, tol, a, b) in &[(300.0, 580.0, 5.0, 0.83, 0.92), (120.0, 300.0, 2.0, 0.8, 0.9), (250.0, 616.0, 12.0, 0.86, 0.861), (600.0, 50.0, 0.5, 0.3, 0.31)] {
            let v = v_kmh / 3.6;
            let meets: Vec<u32> = (1..5000).filter(|&n| {
                let (lo, hi) = diameter_band_m(v, f, tol, n);
                hi >= a && lo <= b
            }).collect();
            let want = (!meets.is_empty()).then(|| (meets[0], *meets.last().unwrap()));
            assert_eq!(diameter_band_orders(v, f, tol, a, b), want, "{v_kmh} {f} {tol}");
            let got: Vec<u32> = diameter_bands(v, f, tol, a, b).iter().map(|x| x.0).rev().collect();
            assert_eq!(got, meets);
        }
        assert_eq!(diameter_band_orders(0.0, 580.0, 5.0, 0.83, 0.92), None);
        // Either end not a finite number: no orders (not all of them up to u32::MAX).
        assert_eq!(diameter_band_orders(80.0, 580.0, 5.0, f64::NAN, 0.92), None);
        assert_eq!(diameter_band_orders(80.0, 580.0, 5.0, 0.83, f64::INFINITY), None);
        // A band below order 1 reaches no range: 0.3 mm at 300 km/h and 5 Hz.
        assert_eq!(diameter_band_orders(300.0 / 3.6, 5.0, 0.0, 0.0001, 0.0003), None);
    }

    #[test]
    fn empty_records_give_none() {
        assert!(estimate_frequency(&[]).is_none());
    }

    #[test]
    fn one_record_has_no_spread_and_two_have_the_closed_form_one() {
        // f = N v / (π D): 20 × (300/3.6) / (π 0.88) = 602.9 Hz.
        let a = FieldRecord { diameter_m: 0.88, speed_m_s: 300.0 / 3.6, order: 20 };
        let one = estimate_frequency(&[a]).unwrap();
        assert_eq!(one.std_hz, None);
        assert!((one.frequency_hz - 20.0 * 300.0 / 3.6 / (PI * 0.88)).abs() < 1e-9);
        // Two records: the sample standard deviation (n − 1) is |f1 − f2| / √2.
        let b = FieldRecord { order: 19, ..a };
        let two = estimate_frequency(&[a, b]).unwrap();
        let (fa, fb) = (two.per_record_hz[0], two.per_record_hz[1]);
        assert!((two.std_hz.unwrap() - (fa - fb).abs() / 2f64.sqrt()).abs() < 1e-9);
        assert!((two.frequency_hz - (fa + fb) / 2.0).abs() < 1e-9);
    }
}
