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
                let c = out[n as usize] * shift / m;
                let a = 2.0 * c.norm();
                OrderLevel {
                    order: n,
                    amplitude_um: a,
                    phase_rad: c.arg(),
                    level_db: level_db(a / std::f64::consts::SQRT_2),
                    wavelength_mm: diameter_mm.map(|d| wavelength_mm(d, n)),
                }
            })
            .collect()
    }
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

