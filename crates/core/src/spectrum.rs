//! Amplitude spectra of sampled time histories: a Hann window, a real FFT
//! ([`crate::fft`]), single-sided amplitudes corrected for the window's coherent gain,
//! and the largest peaks with their frequencies refined by parabolic
//! interpolation of the log amplitude.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};
use crate::fft::RealFft;

/// Most samples in one spectrum.
pub const MAX_SAMPLES: usize = 1 << 24;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    pub frequency_step_hz: f64,
    /// Single-sided amplitude per bin (same unit as the signal).
    pub amplitude: Vec<f64>,
}

impl Spectrum {
    pub fn frequency_hz(&self, bin: usize) -> f64 {
        bin as f64 * self.frequency_step_hz
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    pub frequency_hz: f64,
    pub amplitude: f64,
}

/// The amplitude spectrum of `signal` sampled every `dt_s` seconds, mean removed,
/// Hann-windowed: a sinusoid of amplitude A reads A at its bin.
pub fn amplitude_spectrum(signal: &[f64], dt_s: f64) -> Result<Spectrum, Errors> {
    let n = signal.len();
    if !(16..=MAX_SAMPLES).contains(&n) {
        return Err(Error::new("signal", format!("a spectrum needs 16 to {MAX_SAMPLES} samples, got {n}")).into());
    }
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(Error::new("time_step_s", format!("the sample interval must be above 0 s, got {dt_s}")).into());
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let w = |k: usize| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos();
    let gain: f64 = (0..n).map(w).sum::<f64>() / n as f64; // 0.5 for Hann
    let input: Vec<f64> = signal.iter().enumerate().map(|(k, x)| (x - mean) * w(k)).collect();
    let out = RealFft::new(n).forward(&input);
    let scale = 2.0 / (n as f64 * gain);
    Ok(Spectrum { frequency_step_hz: 1.0 / (n as f64 * dt_s), amplitude: out.iter().map(|c| c.norm() * scale).collect() })
}

/// The largest local maximum of the spectrum between `f_lo` and `f_hi`, its
/// frequency refined by a parabola through the log amplitudes of three bins.
pub fn peak_between(s: &Spectrum, f_lo: f64, f_hi: f64) -> Option<Peak> {
    let lo = ((f_lo / s.frequency_step_hz).floor() as usize).max(1);
    let hi = ((f_hi / s.frequency_step_hz).ceil() as usize).min(s.amplitude.len().saturating_sub(2));
    let k = (lo..=hi).filter(|&k| s.amplitude[k] >= s.amplitude[k - 1] && s.amplitude[k] >= s.amplitude[k + 1]).max_by(|&a, &b| s.amplitude[a].total_cmp(&s.amplitude[b]))?;
    let (a, b, c) = (s.amplitude[k - 1].max(1e-300).ln(), s.amplitude[k].max(1e-300).ln(), s.amplitude[k + 1].max(1e-300).ln());
    let denom = a - 2.0 * b + c;
    let p = if denom.abs() > 0.0 { (0.5 * (a - c) / denom).clamp(-0.5, 0.5) } else { 0.0 };
    Some(Peak { frequency_hz: (k as f64 + p) * s.frequency_step_hz, amplitude: (b - 0.25 * (a - c) * p).exp() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_reads_its_amplitude_and_frequency() {
        // 3 µm at 30 Hz plus 0.2 µm at 581.6 Hz, 1 s at 20 kHz.
        let dt = 5e-5;
        let x: Vec<f64> = (0..20_000)
            .map(|k| {
                let t = k as f64 * dt;
                3e-6 * (2.0 * std::f64::consts::PI * 30.0 * t).sin() + 0.2e-6 * (2.0 * std::f64::consts::PI * 581.6 * t).cos()
            })
            .collect();
        let s = amplitude_spectrum(&x, dt).unwrap();
        let p = peak_between(&s, 20.0, 40.0).unwrap();
        // On a bin (30 whole periods in 1 s): exact but for round-off (achieved 1.5e-12 Hz, 3e-11).
        assert!((p.frequency_hz - 30.0).abs() < 1e-10 && (p.amplitude - 3e-6).abs() / 3e-6 < 3e-10, "{p:?}");
        let q = peak_between(&s, 500.0, 700.0).unwrap();
        // Off-bin: the Hann window's scalloping loss is at most 15 %; the parabola refines it
        // (achieved 0.012 Hz and 2.5 %).
        assert!((q.frequency_hz - 581.6).abs() < 0.1, "{q:?}");
        assert!((q.amplitude - 0.2e-6).abs() / 0.2e-6 < 0.05, "{q:?}");
        // A band that starts on the big peak's skirt: its edge bin is larger than the
        // small peak but not a local maximum, so the small peak is the answer.
        let r = peak_between(&s, 31.5, 700.0).unwrap();
        assert!((r.frequency_hz - 581.6).abs() < 0.1, "{r:?}");
        assert!(amplitude_spectrum(&x[..4], dt).is_err());
    }
}
