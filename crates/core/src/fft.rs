//! Forward FFT of real samples: X_k = Σ_j x_j e^(−2πi jk/N) for k = 0 … N/2, the
//! transform behind the order analysis ([`crate::measured`]) and the spectra
//! ([`crate::spectrum`]).
//!
//! Natively this is realfft's planner: rustfft picks mixed-radix, Rader,
//! Good–Thomas or SIMD kernels per length, and the command line's outputs (the
//! golden files) stay exactly what they were. The wasm build uses
//! [`CompactRealFft`] instead: an iterative radix-2 FFT for powers of two and
//! Bluestein's algorithm over it for every other length (exact for any length).
//! It is a few kilobytes of code where rustfft's planner links in all its kernels
//! (about 160 KB of the module before this change, docs/architecture.md "Size
//! budget"). Both agree with a direct DFT to about 1e-15 of the largest
//! coefficient (tests below), so the page and the command line differ at most in
//! the last digits; they already did, since natively rustfft uses AVX kernels.

use nalgebra::Complex;

type C = Complex<f64>;

/// A forward real FFT of one length, planned once and reused.
pub struct RealFft {
    len: usize,
    #[cfg(not(target_arch = "wasm32"))]
    plan: std::sync::Arc<dyn realfft::RealToComplex<f64>>,
    #[cfg(target_arch = "wasm32")]
    plan: CompactRealFft,
}

impl RealFft {
    pub fn new(len: usize) -> Self {
        #[cfg(not(target_arch = "wasm32"))]
        let plan = realfft::RealFftPlanner::<f64>::new().plan_fft_forward(len);
        #[cfg(target_arch = "wasm32")]
        let plan = CompactRealFft::new(len);
        Self { len, plan }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// X_0 … X_{N/2} of `input` (N = [`Self::len`] samples; any other length
    /// gives zeros, never a panic).
    pub fn forward(&self, input: &[f64]) -> Vec<C> {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let mut scratch = input.to_vec();
            let mut out = self.plan.make_output_vec();
            let _ = self.plan.process(&mut scratch, &mut out);
            out
        }
        #[cfg(target_arch = "wasm32")]
        self.plan.forward(input)
    }
}

/// e^(−2πi j/n), the angle reduced to one turn before the sine and cosine.
fn twiddle(j: usize, n: usize) -> C {
    let a = -2.0 * std::f64::consts::PI * ((j % n) as f64 / n as f64);
    C::new(a.cos(), a.sin())
}

/// In-place complex FFT of one power-of-two length (1 included): iterative
/// radix-2, decimation in time.
struct Pow2Fft {
    len: usize,
    /// e^(−2πi j/len), j < len/2.
    twiddles: Vec<C>,
}

impl Pow2Fft {
    fn new(len: usize) -> Self {
        debug_assert!(len.is_power_of_two());
        Self { len, twiddles: (0..len / 2).map(|j| twiddle(j, len)).collect() }
    }

    fn process(&self, buf: &mut [C]) {
        let n = self.len;
        if n <= 1 {
            return;
        }
        let shift = usize::BITS - n.trailing_zeros();
        for i in 0..n {
            let j = i.reverse_bits() >> shift;
            if i < j {
                buf.swap(i, j);
            }
        }
        let mut half = 1;
        while half < n {
            let stride = n / (2 * half);
            for block in buf.chunks_exact_mut(2 * half) {
                let (lo, hi) = block.split_at_mut(half);
                for (k, (a, b)) in lo.iter_mut().zip(hi.iter_mut()).enumerate() {
                    let t = *b * self.twiddles[k * stride];
                    *b = *a - t;
                    *a += t;
                }
            }
            half *= 2;
        }
    }
}

/// In-place complex FFT of any length.
enum ComplexFft {
    Pow2(Pow2Fft),
    /// Bluestein: with w_j = e^(−πi j²/n), X_k = w_k Σ_j (x_j w_j) conj(w_(k−j)), a
    /// convolution done with power-of-two FFTs of length m ≥ 2n − 1.
    Bluestein {
        /// w_j, j < n.
        chirp: Vec<C>,
        /// FFT of conj(w) laid out circularly over m points, scaled by 1/m.
        kernel: Vec<C>,
        inner: Pow2Fft,
    },
}

impl ComplexFft {
    fn new(n: usize) -> Self {
        if n.is_power_of_two() {
            return Self::Pow2(Pow2Fft::new(n));
        }
        let m = (2 * n - 1).next_power_of_two();
        // j² mod 2n exactly, so the angle π j²/n stays within one turn.
        let chirp: Vec<C> = (0..n).map(|j| twiddle(((j as u128 * j as u128) % (2 * n as u128)) as usize, 2 * n)).collect();
        let inner = Pow2Fft::new(m);
        let mut kernel = vec![C::new(0.0, 0.0); m];
        kernel[0] = chirp[0].conj();
        for j in 1..n {
            kernel[j] = chirp[j].conj();
            kernel[m - j] = chirp[j].conj();
        }
        inner.process(&mut kernel);
        let scale = 1.0 / m as f64;
        for k in kernel.iter_mut() {
            *k *= scale;
        }
        Self::Bluestein { chirp, kernel, inner }
    }

    fn process(&self, buf: &mut [C]) {
        match self {
            Self::Pow2(f) => f.process(buf),
            Self::Bluestein { chirp, kernel, inner } => {
                let mut work = vec![C::new(0.0, 0.0); inner.len];
                for ((w, x), c) in work.iter_mut().zip(buf.iter()).zip(chirp) {
                    *w = x * c;
                }
                inner.process(&mut work);
                // The inverse FFT as conj(FFT(conj(·))); the 1/m is in the kernel.
                for (w, k) in work.iter_mut().zip(kernel) {
                    *w = (*w * k).conj();
                }
                inner.process(&mut work);
                for ((x, w), c) in buf.iter_mut().zip(&work).zip(chirp) {
                    *x = w.conj() * c;
                }
            }
        }
    }
}

/// The real FFT the wasm build uses (see the module's notes); compiled on every
/// target so that the native tests check it.
pub struct CompactRealFft {
    len: usize,
    inner: ComplexFft,
    /// e^(−2πi k/N), k < N/2 (even N only).
    twiddles: Vec<C>,
}

impl CompactRealFft {
    pub fn new(len: usize) -> Self {
        if len % 2 == 0 && len > 0 {
            let h = len / 2;
            Self { len, inner: ComplexFft::new(h), twiddles: (0..h).map(|k| twiddle(k, len)).collect() }
        } else {
            Self { len, inner: ComplexFft::new(len.max(1)), twiddles: Vec::new() }
        }
    }

    /// X_0 … X_{N/2} (zeros when `input` is not N samples).
    pub fn forward(&self, input: &[f64]) -> Vec<C> {
        let n = self.len;
        let mut out = vec![C::new(0.0, 0.0); n / 2 + 1];
        if input.len() != n || n == 0 {
            return out;
        }
        if n % 2 == 1 {
            let mut z: Vec<C> = input.iter().map(|&x| C::new(x, 0.0)).collect();
            self.inner.process(&mut z);
            out.copy_from_slice(&z[..n / 2 + 1]);
            return out;
        }
        // Even N = 2h: z_j = x_2j + i x_(2j+1); its length-h FFT Z splits into the
        // even samples' E_k = (Z_k + conj Z_(h−k))/2 and the odd ones'
        // O_k = (Z_k − conj Z_(h−k))/(2i); X_k = E_k + e^(−2πi k/N) O_k.
        let h = n / 2;
        let mut z: Vec<C> = input.chunks_exact(2).map(|p| C::new(p[0], p[1])).collect();
        self.inner.process(&mut z);
        out[0] = C::new(z[0].re + z[0].im, 0.0);
        out[h] = C::new(z[0].re - z[0].im, 0.0);
        for k in 1..h {
            let (a, b) = (z[k], z[h - k].conj());
            let e = (a + b) * 0.5;
            let o = (a - b) * C::new(0.0, -0.5);
            out[k] = e + self.twiddles[k] * o;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A direct DFT with exact angle reduction (jk mod N) and compensated sums.
    fn dft(x: &[f64]) -> Vec<C> {
        let n = x.len();
        (0..=n / 2)
            .map(|k| {
                let (mut re, mut im) = (Neumaier::default(), Neumaier::default());
                for (j, &v) in x.iter().enumerate() {
                    let w = twiddle((j * k) % n, n);
                    re.add(v * w.re);
                    im.add(v * w.im);
                }
                C::new(re.sum(), im.sum())
            })
            .collect()
    }

    #[derive(Default)]
    struct Neumaier {
        s: f64,
        c: f64,
    }

    impl Neumaier {
        fn add(&mut self, v: f64) {
            let t = self.s + v;
            self.c += if self.s.abs() >= v.abs() { (self.s - t) + v } else { (v - t) + self.s };
            self.s = t;
        }
        fn sum(&self) -> f64 {
            self.s + self.c
        }
    }

    /// A reproducible signal: a mean, two sinusoids and pseudo-random noise.
    fn signal(n: usize) -> Vec<f64> {
        let mut state = 0x2545_f491_4f6c_dd1d_u64 ^ n as u64;
        (0..n)
            .map(|j| {
                state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
                let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                let t = j as f64 / n as f64;
                0.3 + (2.0 * std::f64::consts::PI * 23.0 * t).sin() + 0.01 * (2.0 * std::f64::consts::PI * 97.0 * t).cos() + noise
            })
            .collect()
    }

    /// max_k |a_k − b_k| / max_k |b_k|.
    fn error(a: &[C], b: &[C]) -> f64 {
        assert_eq!(a.len(), b.len());
        let top = b.iter().map(|c| c.norm()).fold(0.0, f64::max);
        a.iter().zip(b).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / top
    }

    const LENGTHS: [usize; 16] = [1, 2, 3, 4, 7, 16, 97, 100, 360, 720, 999, 1000, 1024, 1031, 2048, 4001];

    // Achieved on x86_64, largest over the lengths above: 6.8e-16 for the compact
    // FFT and 5.9e-16 for realfft against the direct DFT, 6.3e-16 between them.
    const TOLERANCE: f64 = 1e-15;

    #[test]
    fn compact_fft_matches_a_direct_dft() {
        for n in LENGTHS {
            let x = signal(n);
            let e = error(&CompactRealFft::new(n).forward(&x), &dft(&x));
            assert!(e < TOLERANCE, "N = {n}: relative error {e:e}");
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn realfft_forward(x: &[f64]) -> Vec<C> {
        let plan = realfft::RealFftPlanner::<f64>::new().plan_fft_forward(x.len());
        let (mut scratch, mut out) = (x.to_vec(), plan.make_output_vec());
        plan.process(&mut scratch, &mut out).unwrap();
        out
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn compact_fft_matches_realfft() {
        for n in LENGTHS {
            let x = signal(n);
            let reference = realfft_forward(&x);
            assert!(error(&dft(&x), &reference) < TOLERANCE, "N = {n}: realfft against the DFT");
            let e = error(&CompactRealFft::new(n).forward(&x), &reference);
            assert!(e < TOLERANCE, "N = {n}: relative difference {e:e}");
        }
        // Spectrum lengths of transient runs, too long for the direct DFT.
        for n in [16_384, 20_000, 30_002] {
            let x = signal(n);
            let reference = realfft_forward(&x);
            let e = error(&CompactRealFft::new(n).forward(&x), &reference);
            assert!(e < TOLERANCE, "N = {n}: relative difference {e:e}");
        }
    }

    #[test]
    fn real_fft_gives_zeros_for_a_wrong_length() {
        assert_eq!(RealFft::new(8).forward(&[1.0; 7]), vec![C::new(0.0, 0.0); 5]);
        assert_eq!(CompactRealFft::new(8).forward(&[1.0; 7]), vec![C::new(0.0, 0.0); 5]);
        assert_eq!(CompactRealFft::new(0).forward(&[]), vec![C::new(0.0, 0.0)]);
        // A plan knows its length.
        assert!(RealFft::new(0).is_empty() && !RealFft::new(8).is_empty());
        assert_eq!(RealFft::new(8).len(), 8);
    }

    #[test]
    fn a_sinusoid_lands_in_its_bin() {
        let n = 360;
        let x: Vec<f64> = (0..n).map(|j| 2.0 * (2.0 * std::f64::consts::PI * 5.0 * j as f64 / n as f64).cos()).collect();
        let out = CompactRealFft::new(n).forward(&x);
        assert!((out[5].re - n as f64).abs() < 1e-12 && out[5].im.abs() < 1e-12, "{:?}", out[5]);
        assert!(out.iter().enumerate().filter(|&(k, _)| k != 5).all(|(_, c)| c.norm() < 1e-12));
    }
}
