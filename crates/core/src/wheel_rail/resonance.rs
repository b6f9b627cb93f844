//! A resonance read off a run's response: a rational fit of the response spectrum
//! near a guess (Sanathanan–Koerner iterations).

use super::*;

/// A resonance identified from a run's response ([`identify_resonance`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Resonance {
    /// The pole's damped frequency, Hz (the run's stiffness is prewarped,
    /// `newmark::prewarped_stiffness`, so the integrated pole is the model's).
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// Spectrum bins fitted.
    pub bins: usize,
}

/// The narrowest half-band [`identify_resonance`] is given by the application, Hz;
/// wider than four times this it fits two poles.
pub const FIT_MIN_HALF_BAND_HZ: f64 = 4.0;

/// Sanathanan–Koerner re-weightings of [`identify_resonance`]'s fit.
const SK_ITERATIONS: usize = 6;
/// Degrees by which the numerator of the start's free decay in [`identify_resonance`]
/// exceeds the poles': the modes outside the band ring down from t = 0 too, and their
/// decay across the band is not the band's pole shape (with 0, a 1 s run with brake
/// discs fitted 0.24 Hz high; with 2, 0.04 Hz; docs/transient.md). Used when the band
/// has at least twice as many bins as unknowns.
const EXTRA_FREE: usize = 2;

/// The resonance near `guess_hz` (as the physical model has it) in a run's response
/// `response` (one sample per step from t = 0, at least one rail period long): a
/// single-pole fit of its DFT over the first period M of the rails (rectangular window,
/// so the periodic forced part is exactly H(f_j) R(f_j) at every bin, no leakage) with
/// the rails' known lines as inputs:
///
///   Y_j (γ + i (f_j − f_d)) = Σ_w (g_w + h_w δ_j) R_w,j + a + b δ_j,  δ_j = f_j − f_c,
///
/// linear least squares in the complex unknowns σ = γ + i (f_c − f_d), g, h, a, b over
/// the bins within `half_band_hz` (at least ±6 bins) of the guess (the free term a + b δ
/// is in fact of degree P + EXTRA_FREE in δ for P poles). a + b δ take up the
/// start's free decay (exactly a / (γ + i(f − f_d)) over a whole period) and what
/// leaks from lines off the bins (the unbalance, the wheels' orders); g, h a slowly
/// varying background. The integrator is Newmark's average acceleration on a
/// prewarped stiffness (`newmark::prewarped_stiffness`): its modes ring at the
/// model's frequencies, so the fitted f_d needs no mapping back. None on smooth rails
/// with nothing ringing, when the run is shorter than a period, or when the fit's pole falls outside the band.
pub fn identify_resonance(input: &SimulationInput, wheels: usize, response: &[f64], guess_hz: f64, half_band_hz: f64) -> Option<Resonance> {
    let dt = input.run.time_step_s;
    let rails = rails_of(input, wheels);
    let m = ((input.run.duration_s / dt).round() as usize).max(RAIL_MIN_PERIOD_SAMPLES);
    if response.len() < m || !(guess_hz.is_finite() && guess_hz > 0.0 && guess_hz < 0.45 / dt) {
        return None;
    }
    let df = 1.0 / (m as f64 * dt);
    let fc = guess_hz;
    let half = half_band_hz.max(6.0 * df);
    let (j0, j1) = (((fc - half) / df).floor().max(1.0) as usize, ((fc + half) / df).ceil() as usize);
    if j1 >= m / 2 {
        return None;
    }
    let y = crate::fft::RealFft::new(m).forward(&response[..m]);
    let inputs: Vec<&RailRoughness> = rails.as_ref().map(|r| r.iter().collect()).unwrap_or_default();
    // Poles fitted: one, or two when the band is wide (a mode wider than the default
    // band has, on a wheelset with brake discs, its partner of the pair inside it).
    let poles = if half > 4.0 * FIT_MIN_HALF_BAND_HZ { 2 } else { 1 };
    let rows = j1 - j0 + 1;
    // The free decay's extra terms only where the bins outnumber the unknowns twice over
    // (a 0.2 s run has 13 bins across its band: there they would fit the noise).
    let base = poles + (poles + 1) * inputs.len() + poles + 1;
    let free_terms = if rows >= 2 * (base + EXTRA_FREE) { poles + 1 + EXTRA_FREE } else { poles + 1 };
    let unknowns = base - (poles + 1) + free_terms;
    if rows < unknowns + 2 {
        return None;
    }
    type C = Complex<f64>;
    // In s = i δ / half: Σ_(k<P) p_k s^k Y_j − N(s) = −s^P Y_j, N of degree P in s per input.
    let mut a = DMatrix::<C>::zeros(rows, unknowns);
    let mut rhs = DVector::<C>::zeros(rows);
    for (r, j) in (j0..=j1).enumerate() {
        let sv = C::new(0.0, (j as f64 * df - fc) / half);
        let pow = |k: usize| sv.powu(k as u32);
        let mut c = 0;
        for k in 0..poles {
            a[(r, c)] = y[j] * pow(k);
            c += 1;
        }
        for rail in &inputs {
            let line = rail.line(j);
            for k in 0..=poles {
                a[(r, c)] = -line * pow(k);
                c += 1;
            }
        }
        for k in 0..free_terms {
            a[(r, c)] = -pow(k);
            c += 1;
        }
        rhs[r] = -pow(poles) * y[j];
    }
    // Levy's linearised fit weighs each bin by |D(s_j)|, the denominator, which biases
    // the poles when two modes overlap; Sanathanan–Koerner iterations (IEEE Trans.
    // Automatic Control 8, 1963) divide each row by the last |D(s_j)| so that the
    // weights tend to one on the true residual.
    let svals: Vec<C> = (j0..=j1).map(|j| C::new(0.0, (j as f64 * df - fc) / half)).collect();
    let mut weights = vec![1.0; rows];
    let mut p: Vec<C> = Vec::new();
    for _ in 0..SK_ITERATIONS {
        let mut aw = a.clone();
        let mut bw = rhs.clone();
        for (r, w) in weights.iter().enumerate() {
            aw.row_mut(r).scale_mut(*w);
            bw[r] *= *w;
        }
        // Columns scaled to unit norm, for the conditioning.
        let scale: Vec<f64> = (0..unknowns).map(|c| aw.column(c).norm().max(1e-300)).collect();
        for (c, sc) in scale.iter().enumerate() {
            aw.column_mut(c).unscale_mut(*sc);
        }
        // Least squares by the normal equations (the columns are scaled to unit norm, so
        // AᴴA is well conditioned enough for the fit; a complex SVD would add some 8 kB
        // to the page's module for no gain in the fitted frequency).
        let ah = aw.adjoint();
        let x = (&ah * &aw).lu().solve(&(&ah * &bw))?;
        p = (0..poles).map(|k| x[k] / scale[k]).collect();
        let d: Vec<f64> = svals.iter().map(|sv| (sv.powu(poles as u32) + p.iter().enumerate().map(|(k, pk)| pk * sv.powu(k as u32)).sum::<C>()).norm()).collect();
        let top = d.iter().cloned().fold(0.0, f64::max);
        if !(top > 0.0) || d.iter().any(|x| !x.is_finite()) {
            break;
        }
        weights = d.iter().map(|x| top / x.max(1e-12 * top)).collect();
    }
    let roots: Vec<C> = if poles == 1 {
        vec![-p[0]]
    } else {
        let d = (p[1] * p[1] - p[0] * 4.0).sqrt();
        vec![(-p[1] + d) * 0.5, (-p[1] - d) * 0.5]
    };
    // δ = −i s half: the pole's f_d = f_c + Re δ and γ = Im δ (> 0 for a decaying mode);
    // the one nearest the guess.
    let (fd, gamma) = roots
        .iter()
        .map(|s| {
            let delta = C::new(0.0, -half) * s;
            (fc + delta.re, delta.im)
        })
        .filter(|&(fd, g)| g > 0.0 && fd.is_finite() && (fd - fc).abs() <= half)
        .min_by(|a, b| (a.0 - fc).abs().total_cmp(&(b.0 - fc).abs()))?;
    // ζ = γ / |pole|.
    Some(Resonance { frequency_hz: fd, damping_ratio: gamma / (gamma * gamma + fd * fd).sqrt(), bins: rows })
}
