//! The wheels' and the rails' roughness: seeded, reproducible on every platform.

use super::*;

/// Uniform numbers in [0, 1) from a seed: Marsaglia's xorshift64 (13, 7, 17),
/// the top 53 bits. Reproducible on every platform, which is all the roughness needs.
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed | 1;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A wheel's radius deviation around its circumference: Σ A_n cos(n θ + φ_n).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Roughness {
    pub amplitudes_m: Vec<f64>,
    pub phases_rad: Vec<f64>,
}

impl Roughness {
    /// Orders 1 … max_order at one level (dB re 1 µm, rms) with seeded random phases.
    pub fn seeded(level_db: f64, max_order: u32, seed: u64) -> Self {
        let a = 1e-6 * 10f64.powf(level_db / 20.0) * std::f64::consts::SQRT_2;
        let mut next = uniform(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        Self { amplitudes_m: vec![a; max_order as usize], phases_rad: (0..max_order).map(|_| 2.0 * PI * next()).collect() }
    }

    pub fn at(&self, theta: f64) -> f64 {
        self.amplitudes_m.iter().zip(&self.phases_rad).enumerate().map(|(i, (a, p))| a * ((i + 1) as f64 * theta + p).cos()).sum()
    }
}

/// Wavelength range of the rails' random roughness, m.
pub const RAIL_WAVELENGTHS_M: (f64, f64) = (0.01, 1.0);
/// Shortest period of the rails' roughness, samples: a run shorter than this rolls
/// over the first part of a rail this long.
pub const RAIL_MIN_PERIOD_SAMPLES: usize = 1024;

/// A rail's random roughness along the track, periodic over L = M Δx (M samples Δx
/// apart): one cosine A_j cos(2π j x / L + φ_j) at EVERY wavenumber 2π j / L whose
/// wavelength lies in [`RAIL_WAVELENGTHS_M`] (and below the sampling's Nyquist limit),
/// A_j² ∝ 1/j (equal power in equal wavelength ratios, the spectrum the 400 log-uniform
/// components of the former roughness had on average), seeded random phases, total rms
/// at the given level. A run whose duration is the period sees a line at every bin of
/// its spectrum (resolution 1/T), so the response is broadband at that resolution and a
/// mode is not read off the nearest line (docs/transient.md).
///
/// Generated once by one real FFT (a discrete Hartley transform of the lines, [`Self::seeded`])
/// and read per time step by index: O(1) a step.
#[derive(Debug, Clone, PartialEq)]
pub struct RailRoughness {
    /// One period, m, at x = n Δx.
    samples_m: Vec<f64>,
    dx_m: f64,
    /// The first line's index j (lines j0, j0 + 1, …).
    first_line: usize,
    amplitudes_m: Vec<f64>,
    phases: Vec<f64>,
}

impl RailRoughness {
    /// `period_samples` samples (at least 3) `dx_m` apart; the level in dB re 1 µm (rms).
    pub fn seeded(level_db: f64, seed: u64, period_samples: usize, dx_m: f64) -> Self {
        let m = period_samples.max(3);
        let rms = 1e-6 * 10f64.powf(level_db / 20.0);
        let period = m as f64 * dx_m;
        let (l0, l1) = RAIL_WAVELENGTHS_M;
        let nyquist = (m - 1) / 2;
        let j0 = ((period / l1 - 1e-9).ceil().max(1.0) as usize).min(nyquist);
        let j1 = ((period / l0 + 1e-9).floor() as usize).clamp(j0, nyquist);
        let total: f64 = (j0..=j1).map(|j| 1.0 / j as f64).sum();
        // Σ A_j² / 2 = rms².
        let amplitudes_m: Vec<f64> = (j0..=j1).map(|j| rms * (2.0 / (j as f64 * total)).sqrt()).collect();
        let mut next = uniform(seed.wrapping_mul(0xD1B5_4A32_D192_ED03));
        let phases: Vec<f64> = (j0..=j1).map(|_| 2.0 * PI * next()).collect();
        // x_n = Σ_j a_j cos(2π j n / M) + b_j sin(2π j n / M), a = A cos φ, b = −A sin φ, is
        // the Hartley transform Σ_k h_k cas(2π k n / M) of h_j = (a + b)/2, h_(M−j) = (a − b)/2;
        // from the forward real FFT X of h: x_n = Re X_n − Im X_n (n ≤ M/2), and
        // Re X_(M−n) + Im X_(M−n) above (X_n = conj X_(M−n)).
        let mut h = vec![0.0; m];
        for (i, (a, p)) in amplitudes_m.iter().zip(&phases).enumerate() {
            let j = j0 + i;
            let (ca, cb) = (a * p.cos(), -a * p.sin());
            h[j] = 0.5 * (ca + cb);
            h[m - j] = 0.5 * (ca - cb);
        }
        let x = crate::fft::RealFft::new(m).forward(&h);
        let samples_m = (0..m).map(|n| if n <= m / 2 { x[n].re - x[n].im } else { x[m - n].re + x[m - n].im }).collect();
        Self { samples_m, dx_m, first_line: j0, amplitudes_m, phases }
    }

    /// The period L, m.
    pub fn period_m(&self) -> f64 {
        self.samples_m.len() as f64 * self.dx_m
    }

    /// Samples in one period.
    pub fn period_samples(&self) -> usize {
        self.samples_m.len()
    }

    /// The roughness at sample n (x = n Δx, periodic), m.
    pub fn sample(&self, n: usize) -> f64 {
        self.samples_m[n % self.samples_m.len()]
    }

    /// The sum of the lines at any x, m (the samples' second method).
    pub fn at(&self, x_m: f64) -> f64 {
        let k = 2.0 * PI / self.period_m();
        self.amplitudes_m.iter().zip(&self.phases).enumerate().map(|(i, (a, p))| a * (k * (self.first_line + i) as f64 * x_m + p).cos()).sum()
    }

    /// Line j's complex amplitude A_j e^(iφ_j) (zero outside the band), m: the
    /// roughness is Re Σ_j A_j e^(iφ_j) e^(2πi j x / L).
    pub fn line(&self, j: usize) -> Complex<f64> {
        match j.checked_sub(self.first_line).filter(|&i| i < self.amplitudes_m.len()) {
            Some(i) => Complex::from_polar(self.amplitudes_m[i], self.phases[i]),
            None => Complex::new(0.0, 0.0),
        }
    }

    /// The lines' wavenumbers 2π j / L, rad/m.
    pub fn wavenumbers(&self) -> Vec<f64> {
        let k = 2.0 * PI / self.period_m();
        (0..self.amplitudes_m.len()).map(|i| k * (self.first_line + i) as f64).collect()
    }
}

/// The rails of a run (None on smooth rails): one [`RailRoughness`] per wheel on the
/// track (`wheels`), seeds `seed + 1000 + wheel`, periodic over the run's duration (at
/// least [`RAIL_MIN_PERIOD_SAMPLES`] time steps), sampled at the distance of one time step.
pub fn rails_of(input: &SimulationInput, wheels: usize) -> Option<Vec<RailRoughness>> {
    let period = ((input.run.duration_s / input.run.time_step_s).round() as usize).max(RAIL_MIN_PERIOD_SAMPLES);
    let dx = input.speed_m_s * input.run.time_step_s;
    input
        .run.rail_roughness_db
        .map(|l| (0..wheels).map(|w| RailRoughness::seeded(l, input.run.seed.wrapping_add(1000 + w as u64), period, dx)).collect())
}
