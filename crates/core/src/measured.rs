//! Order analysis of a wheel's radius around its circumference: the shared
//! core of the measured-wheel job and the wear prediction. A profile sampled on
//! a uniform grid of M points gives per order n the Fourier coefficient
//! c_n = (1/M) Σ r_k e^(−i n θ_k), the zero-to-peak amplitude A_n = 2|c_n|, the
//! phase (r = A cos(nθ + φ)) and the level L_n = 20 log10((A_n/√2) / 1 µm) in dB
//! re 1 µm (rms convention). Profiles here are in µm, the unit of every
//! published roughness and out-of-roundness level.

use std::f64::consts::PI;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::fft::RealFft;

/// Points per revolution of the uniform grid (0.5°) when the samples are not
/// already uniform; uniformly spaced samples are used as they are (exact).
pub const GRID_POINTS: usize = 720;
/// Highest order that can be asked for: below the default grid's Nyquist order.
pub const MAX_ORDER: u32 = (GRID_POINTS / 2 - 1) as u32;
/// Levels are not reported below this, dB re 1 µm (a zero amplitude has no level).
pub const LEVEL_FLOOR_DB: f64 = -120.0;
/// One order of the spectrum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderLevel {
    pub order: u32,
    /// Zero-to-peak amplitude, µm.
    pub amplitude_um: f64,
    /// φ in r = A cos(nθ + φ), rad.
    pub phase_rad: f64,
    /// 20 log10((A/√2) / 1 µm): rms convention, dB re 1 µm.
    pub level_db: f64,
    /// Wavelength on the tread π D / n, mm (when the diameter is known).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wavelength_mm: Option<f64>,
}

/// A one-third-octave wavelength band.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BandLevel {
    /// Centre 10^(k/10) mm; edges at 10^(±1/20) of it.
    pub centre_mm: f64,
    pub low_mm: f64,
    pub high_mm: f64,
    /// Orders whose wavelength lies in the band.
    pub orders: [u32; 2],
    /// 10 log10(Σ (A_n/√2)² / 1 µm²), dB re 1 µm.
    pub level_db: f64,
}

/// dB re 1 µm of an rms value in µm, floored.
pub fn level_db(rms_um: f64) -> f64 {
    if rms_um > 0.0 {
        (20.0 * rms_um.log10()).max(LEVEL_FLOOR_DB)
    } else {
        LEVEL_FLOOR_DB
    }
}

/// Wavelength of order `order` on the tread of a wheel of this diameter, π D / n, mm.
pub fn wavelength_mm(diameter_mm: f64, order: u32) -> f64 {
    PI * diameter_mm / f64::from(order)
}

/// A real FFT of one grid size, planned once and reused ("plan once, run many").
pub struct OrderAnalyser {
    fft: RealFft,
    points: usize,
}

impl OrderAnalyser {
    pub fn new(points: usize) -> Self {
        Self { fft: RealFft::new(points), points }
    }

    /// Orders 1 … max_order of a mean-free profile on a uniform grid whose first
    /// point sits at `offset_deg`.
    pub fn orders(&self, profile_um: &[f64], max_order: u32, offset_deg: f64, diameter_mm: Option<f64>) -> Vec<OrderLevel> {
        // Lengths match by construction; a mismatch would give zeros, never a panic.
        let out = self.fft.forward(profile_um);
        let m = self.points as f64;
        let top = (self.points.saturating_sub(1) / 2) as u32;
        (1..=max_order.min(top))
            .map(|n| {
                // Samples at θ_k = θ0 + 2πk/M: c_n = e^(−i n θ0) × DFT_n / M.
                let shift = Complex::from_polar(1.0, -f64::from(n) * offset_deg.to_radians());
                order_level(n, out[n as usize] * shift / m, diameter_mm)
            })
            .collect()
    }
}

/// Order `n`'s line from its Fourier coefficient `c` (r = Σ 2|c_n| cos(nθ + arg c_n)), µm.
pub fn order_level(n: u32, c: Complex<f64>, diameter_mm: Option<f64>) -> OrderLevel {
    let a = 2.0 * c.norm();
    OrderLevel {
        order: n,
        amplitude_um: a,
        phase_rad: c.arg(),
        level_db: level_db(a / std::f64::consts::SQRT_2),
        wavelength_mm: diameter_mm.map(|d| wavelength_mm(d, n)),
    }
}

/// Fourier coefficients c_1 … c_max_order of one revolution's samples as they are,
/// (place on the wheel in degrees, 0 ≤ θ < 360, sorted; value), evenly spaced or not:
/// the trapezoidal rule of c_n = (1/2π) ∮ r(θ) e^(−i n θ) dθ on the samples' own
/// positions, each sample weighted by half the angle between its two neighbours (the
/// turn closes the list), after the weighted mean is taken off.
///
/// On evenly spaced samples this is the DFT, exactly. On uneven ones its error is that
/// of the trapezoidal rule, small wherever the samples resolve the profile; nothing folds
/// down from above a coarser grid's Nyquist order, as it does when uneven samples are
/// interpolated onto a grid and transformed (issue 25: 4 mm roughness read as a polygon of
/// order 720 − k). Content above the samples' own resolution cannot be told apart by any
/// method; the measured-wheel job refuses orders its samples cannot resolve.
/// Orders 1 … `max_order` of revolutions of uneven samples (each as
/// [`coefficients_of_samples`] takes them): each revolution's coefficients, averaged,
/// as the average of the revolutions' profiles would give them.
pub fn orders_of_revolutions(revolutions: &[Vec<(f64, f64)>], max_order: u32, diameter_mm: Option<f64>) -> Vec<OrderLevel> {
    let mut sum = vec![Complex::new(0.0, 0.0); max_order as usize];
    for r in revolutions {
        for (c, x) in sum.iter_mut().zip(coefficients_of_samples(r, max_order)) {
            *c += x;
        }
    }
    let k = revolutions.len().max(1) as f64;
    sum.iter().enumerate().map(|(i, &c)| order_level(i as u32 + 1, c / k, diameter_mm)).collect()
}

pub fn coefficients_of_samples(samples: &[(f64, f64)], max_order: u32) -> Vec<Complex<f64>> {
    let k = samples.len();
    if k == 0 {
        return vec![Complex::new(0.0, 0.0); max_order as usize];
    }
    let turn = 2.0 * PI;
    let th: Vec<f64> = samples.iter().map(|p| p.0.to_radians()).collect();
    let weights: Vec<f64> = (0..k)
        .map(|i| {
            let next = if i + 1 < k { th[i + 1] } else { th[0] + turn };
            let prev = if i > 0 { th[i - 1] } else { th[k - 1] - turn };
            0.5 * (next - prev)
        })
        .collect();
    let total: f64 = weights.iter().sum();
    let mean = samples.iter().zip(&weights).map(|(p, w)| p.1 * w).sum::<f64>() / total;
    // w_k (r_k − r̄) e^(−i n θ_k) for n = 1, 2, …: one complex product per sample and order.
    let step: Vec<Complex<f64>> = th.iter().map(|&t| Complex::from_polar(1.0, -t)).collect();
    let mut term: Vec<Complex<f64>> = samples.iter().zip(&weights).map(|(p, w)| Complex::new((p.1 - mean) * w, 0.0)).collect();
    (1..=max_order)
        .map(|_| {
            let mut c = Complex::new(0.0, 0.0);
            for (t, z) in term.iter_mut().zip(&step) {
                *t *= z;
                c += *t;
            }
            c / total
        })
        .collect()
}

/// Periodic linear interpolation of (angle°, value) samples of one revolution
/// onto the uniform grid θ_k = 360° k / M.
pub fn resample(samples: &mut [(f64, f64)]) -> Vec<f64> {
    crate::sorting::sort_by(samples, |a, b| a.0.total_cmp(&b.0));
    let n = samples.len();
    let mut out = Vec::with_capacity(GRID_POINTS);
    let mut j = 0; // samples[j] is the last sample at or before the grid angle
    for k in 0..GRID_POINTS {
        let th = 360.0 * k as f64 / GRID_POINTS as f64;
        while j + 1 < n && samples[j + 1].0 <= th {
            j += 1;
        }
        let (a, b) = if th < samples[0].0 {
            // Before the first sample: between the last (one turn back) and the first.
            (samples[n - 1], samples[0])
        } else {
            (samples[j], samples[(j + 1) % n])
        };
        let (ta, mut tb) = (a.0, b.0);
        let th_eff = if th < ta { th + 360.0 } else { th };
        if tb <= ta {
            tb += 360.0;
        }
        let t = if tb > ta { (th_eff - ta) / (tb - ta) } else { 0.0 };
        out.push(a.1 + t * (b.1 - a.1));
    }
    out
}

pub fn bands(orders_all: &[OrderLevel], diameter_mm: f64) -> Vec<BandLevel> {
    let circ = PI * diameter_mm;
    let mut out = Vec::new();
    // Centres 10^(k/10) mm from about 1 mm to 10 m; a band no order's wavelength
    // falls in is left out.
    for k in 0..=40 {
        let centre = 10f64.powf(f64::from(k) / 10.0);
        let (low, high) = (centre * 10f64.powf(-0.05), centre * 10f64.powf(0.05));
        let inside: Vec<&OrderLevel> = orders_all
            .iter()
            .filter(|o| {
                let l = circ / f64::from(o.order);
                l >= low && l < high
            })
            .collect();
        if inside.is_empty() {
            continue;
        }
        let energy: f64 = inside.iter().map(|o| (o.amplitude_um / std::f64::consts::SQRT_2).powi(2)).sum();
        out.push(BandLevel {
            centre_mm: centre,
            low_mm: low,
            high_mm: high,
            orders: [inside.iter().map(|o| o.order).min().unwrap_or(0), inside.iter().map(|o| o.order).max().unwrap_or(0)],
            level_db: level_db(energy.sqrt()),
        });
    }
    out
}


#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (xorshift), so the tests need no crate.
    fn jitter(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    #[test]
    fn on_evenly_spaced_samples_the_coefficients_are_the_dft() {
        let m = 96;
        let r: Vec<f64> = (0..m).map(|k| {
            let t = 2.0 * PI * k as f64 / m as f64;
            7.0 * (5.0 * t + 0.3).cos() + 2.0 * (17.0 * t - 1.1).cos() + 0.5 * (40.0 * t).sin()
        }).collect();
        let samples: Vec<(f64, f64)> = r.iter().enumerate().map(|(k, &v)| (360.0 * k as f64 / m as f64, v)).collect();
        let c = coefficients_of_samples(&samples, 47);
        let fft = OrderAnalyser::new(m).orders(&r, 47, 0.0, None);
        for (n, o) in fft.iter().enumerate() {
            let l = order_level(n as u32 + 1, c[n], None);
            assert!((l.amplitude_um - o.amplitude_um).abs() < 1e-12, "order {}: {} vs {}", n + 1, l.amplitude_um, o.amplitude_um);
            if o.amplitude_um > 1e-9 {
                assert!((l.phase_rad - o.phase_rad).abs() < 1e-12);
            }
        }
        assert!((fft[4].amplitude_um - 7.0).abs() < 1e-12 && (fft[16].amplitude_um - 2.0).abs() < 1e-12);
    }

    /// 4096 jittered samples of a 30 µm 23-lobe polygon with 5 µm of 4 mm-wavelength
    /// roughness (order 722 on a 920 mm wheel): the samples resolve order 722, so it
    /// folds onto no low order, while a 720-point grid's linear interpolation (the old
    /// reader) shows it as order 720 − 722 → 2 and its neighbours.
    #[test]
    fn uneven_dense_samples_show_no_folded_roughness() {
        let k = 4096;
        let mut seed = 0x9e37_79b9_7f4a_7c15;
        let mut samples: Vec<(f64, f64)> = (0..k)
            .map(|i| {
                let deg = (360.0 * (i as f64 + 0.4 * jitter(&mut seed)) / k as f64).rem_euclid(360.0);
                let t = deg.to_radians();
                (deg, 30.0 * (23.0 * t + 0.4).cos() + 5.0 * (722.0 * t + 1.0).cos())
            })
            .collect();
        crate::sorting::sort_by(&mut samples, |a, b| a.0.total_cmp(&b.0));
        let c = coefficients_of_samples(&samples, 359);
        let a = |n: usize| 2.0 * c[n - 1].norm();
        assert!((a(23) - 30.0).abs() < 0.05, "order 23 reads {}", a(23));
        let worst = (1..=359).filter(|&n| n != 23).map(a).fold(0.0, f64::max);
        assert!(worst < 0.1, "a low order shows {worst} µm that is not in the profile");
        // The old way: interpolate onto 720 points, then transform.
        let grid = resample(&mut samples.clone());
        let old = OrderAnalyser::new(GRID_POINTS).orders(&grid, 359, 0.0, None);
        let old_worst = old.iter().filter(|o| o.order != 23).map(|o| o.amplitude_um).fold(0.0, f64::max);
        assert!(old_worst > 0.5, "the interpolated grid folds the roughness down ({old_worst} µm)");
    }

    /// Samples three times as dense on one half of the wheel as on the other: each weighs
    /// by the angle it stands for, so the dense half does not count three times.
    #[test]
    fn uneven_density_is_weighted_by_the_angle_each_sample_covers() {
        let f = |deg: f64| 10.0 * (5.0 * deg.to_radians() + 0.3).cos() + 3.0 * (2.0 * deg.to_radians()).sin();
        let mut samples: Vec<(f64, f64)> = (0..600).map(|i| 180.0 * i as f64 / 600.0).chain((0..200).map(|i| 180.0 + 180.0 * i as f64 / 200.0)).map(|d| (d, f(d))).collect();
        crate::sorting::sort_by(&mut samples, |a, b| a.0.total_cmp(&b.0));
        let o = orders_of_revolutions(&[samples], 10, Some(920.0));
        assert!((o[4].amplitude_um - 10.0).abs() < 2e-3 && (o[4].phase_rad - 0.3).abs() < 1e-3, "{:?}", o[4]);
        assert!((o[1].amplitude_um - 3.0).abs() < 2e-3, "{:?}", o[1]);
        assert!(o.iter().filter(|x| x.order != 5 && x.order != 2).all(|x| x.amplitude_um < 2e-3), "{o:?}");
        assert!((o[4].wavelength_mm.unwrap() - PI * 920.0 / 5.0).abs() < 1e-9);
    }

    /// The orders of several revolutions are those of their average profile, whatever
    /// places each revolution was sampled at.
    #[test]
    fn revolutions_are_averaged_coefficient_by_coefficient() {
        let rev = |amp: f64, n: usize, start: f64| -> Vec<(f64, f64)> {
            (0..n).map(|i| { let d = start + 360.0 * i as f64 / n as f64; (d, amp * (7.0 * d.to_radians() - 1.0).cos()) }).collect()
        };
        let o = orders_of_revolutions(&[rev(10.0, 90, 0.0), rev(6.0, 77, 1.3)], 12, None);
        assert!((o[6].amplitude_um - 8.0).abs() < 1e-9 && (o[6].phase_rad + 1.0).abs() < 1e-9, "{:?}", o[6]);
        assert!(o[6].wavelength_mm.is_none());
        assert!(orders_of_revolutions(&[], 3, None).iter().all(|x| x.amplitude_um == 0.0));
    }

    /// A grid whose first point is not at 0°: the phase refers to θ = 0 all the same.
    #[test]
    fn the_grid_offset_turns_the_phase_back_to_zero_degrees() {
        let m = 72;
        let r: Vec<f64> = (0..m).map(|k| (30.0 + 360.0 * k as f64 / m as f64).to_radians()).map(|t| 4.0 * (5.0 * t + 0.7).cos()).collect();
        let o = OrderAnalyser::new(m).orders(&r, 10, 30.0, None);
        assert!((o[4].amplitude_um - 4.0).abs() < 1e-12 && (o[4].phase_rad - 0.7).abs() < 1e-12, "{:?}", o[4]);
    }

    #[test]
    fn a_constant_and_an_empty_revolution_have_no_orders() {
        let samples: Vec<(f64, f64)> = [0.0, 10.0, 95.0, 180.5, 300.0].iter().map(|&a| (a, 4.0)).collect();
        assert!(coefficients_of_samples(&samples, 10).iter().all(|c| c.norm() < 1e-12));
        assert!(coefficients_of_samples(&[], 3).iter().all(|c| c.norm() == 0.0));
    }
}
