//! The frequency engine of the feedback mode: the wear growth linearised order
//! by order about the steady rolling state, advanced exactly over a distance
//! step by a matrix exponential (scaling and squaring).

use std::f64::consts::PI;

use nalgebra::Complex;

use super::{feedback_steps, revolutions_in, Context, Evolved, GrowthStep, WearLaw, AMPLITUDE_BOUND_M};
use crate::error::Errors;
use crate::wheel_rail::{WheelProfile, WheelTrack};

/// The feedback loop through the linearised growth: every order of every
/// wheel's profile advanced exactly over each distance step, the uniform wear
/// from the mean creepage added; no time steps.
pub(super) fn evolve(cx: &Context, profiles: &mut [WheelProfile]) -> Result<Evolved, Errors> {
    let input = cx.input;
    let (total_m, steps) = feedback_steps(input);
    let g = Growth::restricted(cx.track, &input.settings.law, input.settings.max_order, &input.settings.modes_in_loop)?;
    let mut coeffs: Vec<Vec<Complex<f64>>> = profiles.iter().map(|p| fourier(&p.radius_deviation_m, input.settings.max_order)).collect();
    let mut growth = vec![cx.step_record(0.0, &profiles[0].radius_deviation_m).with_creepage_ratio(g.creepage_ratio(&coeffs))];
    let mut mean_wear = vec![0.0; profiles.len()];
    let mut run_m = 0.0;
    // Each distance step advances every order exactly: the linear law
    // dR/dP = −A R − u over P passages is R ← e^(−A P) R − (…) u,
    // the exponential of the augmented matrix [[−A P, −u P], [0, 0]].
    for _ in 0..steps {
        let step = input.step_m.min(total_m - run_m);
        let passages = revolutions_in(step, cx.diameter_m);
        g.advance(&mut coeffs, passages);
        for m in mean_wear.iter_mut() {
            *m += g.mean_m * passages;
        }
        run_m += step;
        // The orders' amplitudes are the coefficients' magnitudes.
        let amplitudes_um: Vec<f64> = coeffs[0].iter().map(|c| c.norm() * 1e6).collect();
        let (n, a) = amplitudes_um
            .iter()
            .enumerate()
            .filter(|(i, _)| *i as u32 + 1 >= input.settings.dominant_min_order)
            .max_by(|x, y| x.1.total_cmp(y.1))
            .map(|(i, a)| (i as u32 + 1, *a))
            .unwrap_or((0, 0.0));
        let ratio = g.creepage_ratio(&coeffs);
        growth.push(GrowthStep { distance_m: run_m, dominant_order: n, dominant_amplitude_um: a, amplitudes_um, creepage_ratio: Some(ratio) });
        if ratio > 1.0 {
            break;
        }
    }
    for (p, c) in profiles.iter_mut().zip(&coeffs) {
        p.radius_deviation_m = synthesise(c, input.settings.bins);
    }
    Ok(Evolved { rates_per_passage: g.rates(), driving_modes: g.driving_modes(), growth, mean_worn_m: mean_wear, distance_m: run_m, revolutions_simulated: 0, contact_losses: 0, repeated: 1.0 })
}

/// Complex Fourier coefficients R_n of r(θ) = Σ Re(R_n e^(i n θ)), n = 1 … max_order.
pub(super) fn fourier(profile_m: &[f64], max_order: u32) -> Vec<Complex<f64>> {
    let m = profile_m.len() as f64;
    (1..=max_order)
        .map(|n| {
            let c: Complex<f64> = profile_m
                .iter()
                .enumerate()
                .map(|(k, r)| Complex::from_polar(*r, -(n as f64) * 2.0 * PI * k as f64 / m))
                .sum();
            c * (2.0 / m)
        })
        .collect()
}

pub(super) fn synthesise(coeffs: &[Complex<f64>], bins: usize) -> Vec<f64> {
    (0..bins)
        .map(|k| {
            let th = 2.0 * PI * k as f64 / bins as f64;
            coeffs.iter().enumerate().map(|(i, c)| (c * Complex::from_polar(1.0, (i + 1) as f64 * th)).re).sum()
        })
        .collect()
}

/// The linearised wear growth of each order at one speed: the wear per passage
/// W_i,n = Σ_j A_ij,n R_j,n (+ the unbalance's share at order 1) for profile
/// coefficients R_j,n.
///
/// A profile harmonic Re(R e^(i n θ)) under a contact angle θ = −Ω t pushes the
/// wheel with k_R Re(R̄ e^(i ω t)), ω = n Ω; the wheel's longitudinal response X
/// gives the creepage ξ' = Re(i ω X e^(i ω t)) / v and, about the mean creepage ξ0,
/// the wear β ξ' (β = dΔr/dξ); mapped back onto θ its coefficient is
/// β (−i ω / v) X̄.
pub struct Growth {
    /// a[n-1][i][j].
    a: Vec<Vec<Vec<Complex<f64>>>>,
    /// Order-1 wear of each wheel from the unbalance.
    unbalance: Vec<Complex<f64>>,
    /// Uniform wear per passage from the mean creepage, m.
    pub(super) mean_m: f64,
    /// β = dΔr/dξ, m per passage per unit creepage: a wear coefficient W_i,n is
    /// the vibration creepage amplitude |ξ'_i,n| times |β|.
    beta_m: f64,
    /// The mean creepage ξ0 the law is linearised about.
    mean_creepage: f64,
    /// Per order: the mode that drives its fastest growth most, when the order grows
    /// (see [`Growth::driving_mode`]).
    drivers: Vec<Option<DrivingMode>>,
}

/// The mode that contributes most to an order's growth.
#[derive(Debug, Clone, PartialEq)]
pub struct DrivingMode {
    /// The standstill mode on the track (the run's modal coordinate).
    pub label: String,
    pub frequency_hz: f64,
    /// Its share of the order's growth rate (the shares of all coordinates sum to 1;
    /// one above 1 means others hold the growth back).
    pub share: f64,
}

/// The eigenvalue of largest real part of a 1 × 1 or 2 × 2 complex matrix, with its eigenvector.
fn leading_eigenpair(m: &[Vec<Complex<f64>>]) -> Option<(Complex<f64>, Vec<Complex<f64>>)> {
    match m.len() {
        1 => Some((m[0][0], vec![Complex::new(1.0, 0.0)])),
        2 => {
            let (a, b, c, d) = (m[0][0], m[0][1], m[1][0], m[1][1]);
            let half = (a + d) * 0.5;
            let root = (half * half - (a * d - b * c)).sqrt();
            let lam = [half + root, half - root].into_iter().max_by(|x, y| x.re.total_cmp(&y.re))?;
            // (b, λ − a) solves the first row; (λ − d, c) the second: the larger one.
            let (v1, v2) = (vec![b, lam - a], vec![lam - d, c]);
            let n = |v: &Vec<Complex<f64>>| v.iter().map(|z| z.norm_sqr()).sum::<f64>();
            let v = if n(&v1) >= n(&v2) { v1 } else { v2 };
            if n(&v) > 0.0 {
                Some((lam, v))
            } else {
                // A multiple of the identity: any vector; the first wheel's.
                Some((lam, vec![Complex::new(1.0, 0.0), Complex::new(0.0, 0.0)]))
            }
        }
        _ => None,
    }
}

impl Growth {
    pub fn new(track: &WheelTrack, law: &WearLaw, max_order: u32) -> Result<Self, Errors> {
        Self::restricted(track, law, max_order, &[])
    }

    /// As [`Growth::new`], the creepage (and so the wear) counted only from the
    /// longitudinal motion of the modes named in `modes` (the run's modal
    /// coordinates; all when empty): the wheelset still responds with every mode,
    /// but only these modes' share of each wheel's displacement wears it. The
    /// paper's criterion looks at the constant frequency alone; this is that loop.
    /// The unbalance's order-1 wear is kept whole.
    pub fn restricted(track: &WheelTrack, law: &WearLaw, max_order: u32, modes: &[String]) -> Result<Self, Errors> {
        let chosen: Vec<usize> = {
            let names = track.coordinate_modes();
            let mut chosen = Vec::with_capacity(modes.len());
            for (i, m) in modes.iter().enumerate() {
                match names.iter().position(|(n, _)| n == m) {
                    Some(k) => chosen.push(k),
                    None => {
                        let known: Vec<&str> = names.iter().map(|(n, _)| n.as_str()).collect();
                        return Err(super::bad(
                            "modes_in_loop",
                            format!("modes_in_loop[{i}]: the run has no mode '{m}'; its modes are {}", if known.is_empty() { "none (full coordinates)".to_string() } else { known.join(", ") }),
                        ));
                    }
                }
            }
            chosen
        };
        let input = track.input();
        let c = input.run.creep.stiffness_n();
        let xi0 = input.run.traction_creepage;
        let beta = law.slope_m(c, xi0);
        let v = track.speed_m_s;
        let k_r: Vec<f64> = track.contact_stiffness();
        let mut a: Vec<Vec<Vec<Complex<f64>>>> = Vec::with_capacity(max_order as usize);
        let mut unbalance = Vec::new();
        let mut drivers = Vec::with_capacity(max_order as usize);
        let names = track.coordinate_modes();
        for n in 1..=max_order {
            let w = n as f64 * track.spin_rad_s;
            let (h, xu) = track.longitudinal_response(w)?;
            let factor = Complex::new(0.0, -w / v) * beta;
            let an: Vec<Vec<Complex<f64>>> = if chosen.is_empty() {
                h.iter().map(|row| row.iter().zip(&k_r).map(|(hij, k)| factor * hij.conj() * *k).collect()).collect()
            } else {
                // Column j: a unit profile harmonic on wheel j, the chosen modes' share of
                // each wheel's displacement (k_R included).
                let nw = k_r.len();
                let mut an = vec![vec![Complex::new(0.0, 0.0); nw]; nw];
                for j in 0..nw {
                    let mut r = vec![Complex::new(0.0, 0.0); nw];
                    r[j] = Complex::new(1.0, 0.0);
                    let u = track.longitudinal_by_coordinate(w, &r)?;
                    for i in 0..nw {
                        let x: Complex<f64> = chosen.iter().map(|&m| u[i][m]).sum();
                        an[i][j] = factor * x.conj();
                    }
                }
                an
            };
            if n == 1 {
                unbalance = xu.iter().map(|x| factor * x.conj()).collect();
            }
            // Which mode drives the growth: along the growing eigenvector v of −A_n the
            // rate λ = vᴴ(−A_n v) / vᴴv is a sum over the run's modal coordinates m,
            // λ_m = −Σ_i v̄_i factor conj(u_im) / vᴴv, u_im the mode's share of wheel i's
            // longitudinal displacement; the largest Re λ_m drives it.
            let minus: Vec<Vec<Complex<f64>>> = an.iter().map(|row| row.iter().map(|z| -z).collect()).collect();
            let driver = match (names.is_empty(), leading_eigenpair(&minus)) {
                (false, Some((lam, vec))) if lam.re > 0.0 => {
                    let u = track.longitudinal_by_coordinate(w, &vec)?;
                    let vv: f64 = vec.iter().map(|z| z.norm_sqr()).sum();
                    let counted = |m: usize| chosen.is_empty() || chosen.contains(&m);
                    let shares: Vec<f64> = (0..names.len())
                        .map(|m| if counted(m) { (0..vec.len()).map(|i| -(vec[i].conj() * factor * u[i][m].conj())).sum::<Complex<f64>>().re / vv } else { f64::NEG_INFINITY })
                        .collect();
                    shares
                        .iter()
                        .enumerate()
                        .max_by(|x, y| x.1.total_cmp(y.1))
                        .map(|(m, s)| DrivingMode { label: names[m].0.clone(), frequency_hz: names[m].1, share: s / lam.re })
                }
                _ => None,
            };
            drivers.push(driver);
            a.push(an);
        }
        Ok(Self { a, unbalance, mean_m: law.depth_m(-c * xi0, xi0), beta_m: beta, mean_creepage: xi0, drivers })
    }

    /// The linear law's wear per passage, A_n R_n (+ u at order 1), of profile
    /// coefficients `[wheel][order-1]`, m.
    pub fn wear_per_passage(&self, coeffs: &[Vec<Complex<f64>>]) -> Vec<Vec<Complex<f64>>> {
        let nw = coeffs.len();
        (0..nw)
            .map(|i| {
                self.a
                    .iter()
                    .enumerate()
                    .map(|(n, an)| (0..nw).map(|j| an[i][j] * coeffs[j][n]).sum::<Complex<f64>>() + if n == 0 { self.unbalance[i] } else { Complex::new(0.0, 0.0) })
                    .collect()
            })
            .collect()
    }

    /// [`Growth::rate_per_passage`] of orders 1 … max_order (0 where the eigen-solve fails).
    /// Empty without a mean creepage: the wear is then quadratic in the vibration and
    /// the linear law has no rates (zeros would read as "nothing grows").
    pub fn rates(&self) -> Vec<f64> {
        if self.mean_creepage == 0.0 {
            return Vec::new();
        }
        (1..=self.a.len() as u32).map(|n| self.rate_per_passage(n).unwrap_or(0.0)).collect()
    }

    /// The mode that drives order `order`'s growth most, and its share of the rate;
    /// None when the order does not grow or the run's coordinates are not modal.
    pub fn driving_mode(&self, order: u32) -> Option<&DrivingMode> {
        self.drivers.get(order as usize - 1)?.as_ref()
    }

    /// [`Growth::driving_mode`] of orders 1 … max_order.
    pub fn driving_modes(&self) -> Vec<Option<DrivingMode>> {
        self.drivers.clone()
    }

    /// Orders followed (1 … this).
    pub fn orders(&self) -> usize {
        self.a.len()
    }

    /// The fastest growth of order `order` (1-based), per passage: the largest real
    /// part of the eigenvalues of −A_n (the profile of every wheel together grows
    /// as e^(λ P) along that eigenvector). Negative: the order wears away.
    pub fn rate_per_passage(&self, order: u32) -> Option<f64> {
        let an = self.a.get(order as usize - 1)?;
        let minus: Vec<Vec<Complex<f64>>> = an.iter().map(|row| row.iter().map(|z| -z).collect()).collect();
        if let Some((lam, _)) = leading_eigenpair(&minus) {
            return Some(lam.re);
        }
        // More than two wheels on the track: the real 2n × 2n form [[Re, −Im], [Im, Re]]
        // has the eigenvalues λ and λ̄ (the same real parts), by the real solver the
        // modal code already uses (no complex Schur in the page's module).
        let nw = an.len();
        let m = nalgebra::DMatrix::<f64>::from_fn(2 * nw, 2 * nw, |i, j| {
            let z = minus[i % nw][j % nw];
            match (i < nw, j < nw) {
                (true, true) | (false, false) => z.re,
                (true, false) => -z.im,
                (false, true) => z.im,
            }
        });
        Some(m.complex_eigenvalues().iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max))
    }

    /// The vibration creepage each order of these profile coefficients
    /// (`[wheel][order-1]`) makes, the largest over the wheels: |(A_n R_n)_i| / |β|
    /// (the unbalance's order 1 included). The linear creep assumption holds while
    /// their sum stays below the mean creepage (see [`Growth::creepage_ratio`]).
    pub fn creepage_amplitudes(&self, coeffs: &[Vec<Complex<f64>>]) -> Vec<f64> {
        let w = self.wear_per_passage(coeffs);
        let beta = self.beta_m.abs().max(f64::MIN_POSITIVE);
        (0..self.a.len()).map(|n| w.iter().map(|wi| wi[n].norm()).fold(0.0, f64::max) / beta).collect()
    }

    /// The largest vibration creepage these coefficients can add up to (the sum of
    /// every order's, [`Growth::creepage_amplitudes`]) over the mean creepage ξ0:
    /// at 1 the creepage ξ0 + ξ' reaches zero once a revolution, the wear
    /// |F_x ξ| is no longer linear in ξ' (its square is as large as the linear
    /// term's half) and the linear growth stops being a prediction.
    pub fn creepage_ratio(&self, coeffs: &[Vec<Complex<f64>>]) -> f64 {
        self.creepage_amplitudes(coeffs).iter().sum::<f64>() / self.mean_creepage.abs().max(f64::MIN_POSITIVE)
    }

    /// A_n: wear coefficient per passage of wheel i per profile coefficient of wheel j.
    pub fn matrix(&self, order: u32) -> Vec<Vec<Complex<f64>>> {
        self.a[order as usize - 1].clone()
    }

    /// Advances the coefficients `[wheel][order-1]` by `passages` passages exactly.
    pub fn advance(&self, coeffs: &mut [Vec<Complex<f64>>], passages: f64) {
        self.advance_forced(coeffs, passages, None, true);
    }

    /// As [`Growth::advance`], with an extra wear per passage `forcing`
    /// ([wheel][order-1], m) held over the step: dR/dP = −A R − u − g, solved
    /// exactly for constant g (the exponential integrator of the time-domain
    /// engine, whose g is what the linear law leaves out). `bound`: hold amplitudes
    /// at [`AMPLITUDE_BOUND_M`].
    pub(super) fn advance_forced(&self, coeffs: &mut [Vec<Complex<f64>>], passages: f64, forcing: Option<&[Vec<Complex<f64>>]>, bound: bool) {
        let nw = coeffs.len();
        for (n, an) in self.a.iter().enumerate() {
            let mut b = nalgebra::DMatrix::<Complex<f64>>::zeros(nw + 1, nw + 1);
            for i in 0..nw {
                for j in 0..nw {
                    b[(i, j)] = -an[i][j] * passages;
                }
                let g = forcing.map(|f| f[i][n]).unwrap_or(Complex::new(0.0, 0.0));
                let u = if n == 0 { self.unbalance[i] } else { Complex::new(0.0, 0.0) };
                b[(i, nw)] = -(u + g) * passages;
            }
            // Keep the exponential finite (and nalgebra's Padé solve well posed): a
            // growth beyond e^500 is frozen there; the report already says that
            // the loop stops at the linear model's limit long before (creepage ratio 1).
            let norm = b.iter().map(|z| z.norm()).fold(0.0, f64::max);
            if !norm.is_finite() {
                continue;
            }
            if norm > 500.0 {
                b *= Complex::new(500.0 / norm, 0.0);
            }
            let e = expm(&b);
            let old: Vec<Complex<f64>> = (0..nw).map(|j| coeffs[j][n]).collect();
            for i in 0..nw {
                let c = (0..nw).map(|j| e[(i, j)] * old[j]).sum::<Complex<f64>>() + e[(i, nw)];
                // Bounded so that numbers stay finite however far the run goes.
                coeffs[i][n] = if bound && c.norm() > AMPLITUDE_BOUND_M { c * (AMPLITUDE_BOUND_M / c.norm()) } else { c };
            }
        }
    }
}

/// e^B by scaling and squaring with a Taylor series (‖B / 2^s‖ ≤ 1/2, 18 terms:
/// truncation below 1e-22 relative). Small matrices only (wheels + 1 on a side).
fn expm(b: &nalgebra::DMatrix<Complex<f64>>) -> nalgebra::DMatrix<Complex<f64>> {
    let n = b.nrows();
    let norm = (0..n).map(|i| b.row(i).iter().map(|z| z.norm()).sum::<f64>()).fold(0.0, f64::max);
    let s = if norm > 0.5 { (norm / 0.5).log2().ceil() as i32 } else { 0 };
    let a = b * Complex::new(0.5f64.powi(s), 0.0);
    let id = nalgebra::DMatrix::<Complex<f64>>::identity(n, n);
    let (mut term, mut sum) = (id.clone(), id);
    for k in 1..=18 {
        term = &term * &a * Complex::new(1.0 / k as f64, 0.0);
        sum += &term;
    }
    for _ in 0..s {
        sum = &sum * &sum;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrix_exponential_of_known_cases() {
        use nalgebra::DMatrix;
        // Diagonal: e^(−3), e^(2i); a nilpotent block: e^[[0,1],[0,0]] = [[1,1],[0,1]].
        let d = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![Complex::new(-3.0, 0.0), Complex::new(0.0, 2.0)]));
        let e = expm(&d);
        assert!((e[(0, 0)].re - (-3.0f64).exp()).abs() < 1e-15);
        assert!((e[(1, 1)] - Complex::from_polar(1.0, 2.0)).norm() < 1e-14);
        let nil = DMatrix::from_row_slice(2, 2, &[Complex::new(0.0, 0.0), Complex::new(1.0, 0.0), Complex::new(0.0, 0.0), Complex::new(0.0, 0.0)]);
        let e = expm(&nil);
        assert!((e[(0, 1)].re - 1.0).abs() < 1e-15 && (e[(0, 0)].re - 1.0).abs() < 1e-15);
        // Large norm: e^(−400) stays finite and tiny; a rotation by 300 rad stays on the unit circle.
        let big = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![Complex::new(-400.0, 0.0), Complex::new(0.0, 300.0)]));
        let e = expm(&big);
        assert!(e[(0, 0)].norm() < 1e-150 && (e[(1, 1)] - Complex::from_polar(1.0, 300.0)).norm() < 1e-9);
    }

    #[test]
    fn fourier_round_trip() {
        let p: Vec<f64> = (0..720).map(|k| 2e-6 * (23.0 * 2.0 * PI * k as f64 / 720.0 + 0.3).cos()).collect();
        let c = fourier(&p, 60);
        assert!((c[22].norm() - 2e-6).abs() < 1e-15 && (c[22].arg() - 0.3).abs() < 1e-9);
        let back = synthesise(&c, 720);
        assert!(back.iter().zip(&p).all(|(a, b)| (a - b).abs() < 1e-15));
    }

    #[test]
    fn leading_eigenpair_of_small_complex_matrices() {
        // [[1+i, 2], [0.5i, −1]]: eigenvalues from the characteristic polynomial written
        // out, λ² − tr λ + det = 0; the pair returned satisfies M v = λ v to round-off.
        let c = |re: f64, im: f64| Complex::new(re, im);
        let m = vec![vec![c(1.0, 1.0), c(2.0, 0.0)], vec![c(0.0, 0.5), c(-1.0, 0.0)]];
        let (tr, det) = (m[0][0] + m[1][1], m[0][0] * m[1][1] - m[0][1] * m[1][0]);
        let disc = (tr * tr - det * 4.0).sqrt();
        let roots = [(tr + disc) * 0.5, (tr - disc) * 0.5];
        let best = roots.iter().max_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
        let (lam, v) = leading_eigenpair(&m).unwrap();
        assert!((lam - best).norm() < 1e-14, "{lam} against {best}");
        for i in 0..2 {
            let mv = m[i][0] * v[0] + m[i][1] * v[1];
            assert!((mv - lam * v[i]).norm() < 1e-13, "row {i}");
        }
        // A multiple of the identity (two uncoupled equal wheels): λ and a unit vector.
        let id = vec![vec![c(2.0, 1.0), c(0.0, 0.0)], vec![c(0.0, 0.0), c(2.0, 1.0)]];
        let (lam, v) = leading_eigenpair(&id).unwrap();
        assert!((lam - c(2.0, 1.0)).norm() < 1e-15 && (v[0].norm() - 1.0).abs() < 1e-15);
        assert!(leading_eigenpair(&vec![vec![c(0.0, 0.0); 3]; 3]).is_none());
    }
}
