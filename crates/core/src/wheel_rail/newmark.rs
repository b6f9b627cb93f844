//! Newmark-β time integration of M q'' + D q' + K q = F(t, q, q') for the rotor
//! at constant speed (D = C + Ω G). The average-acceleration rule (β = 1/4,
//! γ = 1/2) is unconditionally stable and conserves the energy of an undamped
//! linear system. The effective stiffness K̂ = K + γ/(βΔt) D + 1/(βΔt²) M is
//! factorised once and reused every step ("plan once, run many").
//!
//! This module is the integrator only; the wheel–rail contact and the wear
//! that feed F are the transient-simulation issue's next steps.

use nalgebra::{DMatrix, DVector, LU};

use crate::error::{Error, Errors};

/// Most time steps in one run (bounds memory and time).
pub const MAX_STEPS: usize = 20_000_000;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    pub beta: f64,
    pub gamma: f64,
    pub time_step_s: f64,
}

impl Newmark {
    /// The average-acceleration (trapezoidal) rule.
    pub fn average_acceleration(time_step_s: f64) -> Self {
        Self { beta: 0.25, gamma: 0.5, time_step_s }
    }
}

fn err(field: &str, msg: impl Into<String>) -> Errors {
    Error::new(field, msg).into()
}

/// State after a step.
pub struct State<'a> {
    pub step: usize,
    pub time_s: f64,
    pub displacement: &'a DVector<f64>,
    pub velocity: &'a DVector<f64>,
    pub acceleration: &'a DVector<f64>,
}

/// A linear system prepared for one time step: its effective stiffness factorised once.
pub struct Integrator {
    scheme: Newmark,
    m: DMatrix<f64>,
    d: DMatrix<f64>,
    k: DMatrix<f64>,
    khat: LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl Integrator {
    pub fn new(m: &DMatrix<f64>, d: &DMatrix<f64>, k: &DMatrix<f64>, scheme: Newmark) -> Result<Self, Errors> {
        let dt = scheme.time_step_s;
        if !(dt.is_finite() && dt > 0.0 && dt <= 1.0) {
            return Err(err("time_step_s", format!("time step must be above 0 and at most 1 s, got {dt}")));
        }
        if !(scheme.beta > 0.0 && scheme.beta <= 0.5 && scheme.gamma >= 0.5 && scheme.gamma <= 1.0) {
            return Err(err("newmark", "Newmark parameters must satisfy 0 < β ≤ 1/2 and 1/2 ≤ γ ≤ 1"));
        }
        let n = m.nrows();
        if m.ncols() != n || d.shape() != (n, n) || k.shape() != (n, n) {
            return Err(Errors::numerical("M, D and K must be square and of one size"));
        }
        let khat = k + d * (scheme.gamma / (scheme.beta * dt)) + m * (1.0 / (scheme.beta * dt * dt));
        let lu = khat.lu();
        if !lu.is_invertible() {
            return Err(Errors::numerical("the effective stiffness is singular: check the model's masses and supports"));
        }
        Ok(Self { scheme, m: m.clone(), d: d.clone(), k: k.clone(), khat: lu })
    }

    /// Integrates `steps` steps from rest-or-given initial state. `force(t, q, q', f)`
    /// fills the load at time t (it may depend on the state, as a contact force
    /// does: the state passed is the last one, an explicit treatment); `observe`
    /// sees every state, step 0 included.
    pub fn run(
        &self,
        q0: DVector<f64>,
        v0: DVector<f64>,
        steps: usize,
        mut force: impl FnMut(f64, &DVector<f64>, &DVector<f64>, &mut DVector<f64>),
        mut observe: impl FnMut(State),
    ) -> Result<(), Errors> {
        if steps > MAX_STEPS {
            return Err(Error::limit("steps", format!("at most {MAX_STEPS} time steps in one run, got {steps}")).into());
        }
        let n = self.m.nrows();
        let Newmark { beta, gamma, time_step_s: dt } = self.scheme;
        let (mut q, mut v) = (q0, v0);
        let mut f = DVector::zeros(n);
        force(0.0, &q, &v, &mut f);
        let rhs0 = &f - &self.d * &v - &self.k * &q;
        let mut a = self.m.clone().lu().solve(&rhs0).ok_or_else(|| Errors::numerical("the mass matrix is singular"))?;
        observe(State { step: 0, time_s: 0.0, displacement: &q, velocity: &v, acceleration: &a });
        let (a0, a1, a2) = (1.0 / (beta * dt * dt), 1.0 / (beta * dt), 1.0 / (2.0 * beta) - 1.0);
        let (b0, b1, b2) = (gamma / (beta * dt), gamma / beta - 1.0, dt * (gamma / (2.0 * beta) - 1.0));
        for step in 1..=steps {
            let t = step as f64 * dt;
            force(t, &q, &v, &mut f);
            let mass_part = &q * a0 + &v * a1 + &a * a2;
            let damp_part = &q * b0 + &v * b1 + &a * b2;
            let rhs = &f + &self.m * mass_part + &self.d * damp_part;
            let q_new = self.khat.solve(&rhs).ok_or_else(|| Errors::numerical("the effective stiffness is singular"))?;
            let a_new = (&q_new - &q) * a0 - &v * a1 - &a * a2;
            let v_new = &v + (&a * (1.0 - gamma) + &a_new * gamma) * dt;
            (q, v, a) = (q_new, v_new, a_new);
            if !q.iter().all(|x| x.is_finite()) {
                return Err(Errors::numerical(format!("the simulation diverged at t = {t} s")));
            }
            observe(State { step, time_s: t, displacement: &q, velocity: &v, acceleration: &a });
        }
        Ok(())
    }
}

/// The stiffness whose average-acceleration solution oscillates at the
/// frequencies of K itself ("prewarping", as for the bilinear transform in
/// digital filters): the rule turns an undamped mode ω into ω̄ with
/// tan(ω̄ Δt / 2) = ω Δt / 2, a period (ω Δt)² / 12 too long (0.26 Hz at 581 Hz
/// and 2e-5 s, half the constant frequency's resonance width); each mode of
/// (K, M) is moved to ω' = (2/Δt) tan(ω Δt / 2), which the rule turns back into
/// ω. Modes with ω Δt ≥ 2 (fewer than π steps a period, not resolved anyway) and
/// non-positive ones are left as they are; a K that is not symmetric (cross-coupled
/// supports) or an M that is not definite is returned unchanged.
pub fn prewarped_stiffness(m: &DMatrix<f64>, k: &DMatrix<f64>, dt: f64) -> DMatrix<f64> {
    let n = m.nrows();
    let scale = k.iter().fold(0.0f64, |a, x| a.max(x.abs())).max(f64::MIN_POSITIVE);
    if (k - k.transpose()).iter().any(|x| x.abs() > 1e-12 * scale) {
        return k.clone();
    }
    let Some(chol) = m.clone().cholesky() else { return k.clone() };
    let l = chol.l();
    let Some(l_inv) = l.clone().try_inverse() else { return k.clone() };
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let warped = DVector::from_fn(n, |i, _| {
        let lam = eig.eigenvalues[i];
        let w = lam.max(0.0).sqrt();
        if lam > 0.0 && w * dt < 2.0 {
            let w2 = 2.0 / dt * (0.5 * w * dt).tan();
            w2 * w2
        } else {
            lam
        }
    });
    let v = &eig.eigenvectors;
    let aw = v * DMatrix::from_diagonal(&warped) * v.transpose();
    let kw = &l * aw * l.transpose();
    (&kw + kw.transpose()) * 0.5
}

/// Steady harmonic response X of (K − w² M + i w D) X = F to a load F e^(i w t).
pub fn harmonic_response(
    m: &DMatrix<f64>,
    d: &DMatrix<f64>,
    k: &DMatrix<f64>,
    w: f64,
    f: &DVector<nalgebra::Complex<f64>>,
) -> Result<DVector<nalgebra::Complex<f64>>, Errors> {
    use nalgebra::Complex;
    let n = m.nrows();
    let z = DMatrix::from_fn(n, n, |i, j| Complex::new(k[(i, j)] - w * w * m[(i, j)], w * d[(i, j)]));
    z.lu().solve(f).ok_or_else(|| Errors::numerical(format!("the system is singular at {w} rad/s (undamped resonance)")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undamped_oscillator_keeps_its_energy_and_frequency() {
        // m = 1, k = (2π · 10)²: 10 Hz. Average acceleration conserves energy exactly
        // for a linear undamped system; the period lengthens by O((ω Δt)²).
        let w: f64 = 2.0 * std::f64::consts::PI * 10.0;
        let m = DMatrix::from_element(1, 1, 1.0);
        let k = DMatrix::from_element(1, 1, w * w);
        let d = DMatrix::zeros(1, 1);
        let dt = 1e-4;
        let integ = Integrator::new(&m, &d, &k, Newmark::average_acceleration(dt)).unwrap();
        let e0 = 0.5 * w * w * 1e-6;
        let mut worst: f64 = 0.0;
        let mut crossings = Vec::new();
        let mut last = 1e-3;
        integ
            .run(DVector::from_element(1, 1e-3), DVector::zeros(1), 10_000, |_, _, _, f| f[0] = 0.0, |s| {
                let (q, v) = (s.displacement[0], s.velocity[0]);
                worst = worst.max(((0.5 * v * v + 0.5 * w * w * q * q) - e0).abs() / e0);
                if last > 0.0 && q <= 0.0 {
                    crossings.push(s.time_s);
                }
                last = q;
            })
            .unwrap();
        assert!(worst < 1e-10, "energy drift {worst:e}");
        let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        // Period error of the trapezoidal rule: ω Δt)² / 12 = 3.3e-5 here.
        assert!((period * 10.0 - 1.0).abs() < 1e-4, "{period}");
    }

    #[test]
    fn bad_steps_are_errors() {
        let m = DMatrix::from_element(1, 1, 1.0);
        assert!(Integrator::new(&m, &m, &m, Newmark::average_acceleration(0.0)).is_err());
        assert!(Integrator::new(&m, &m, &m, Newmark::average_acceleration(f64::NAN)).is_err());
        // One step more than the limit is refused before anything runs.
        let integ = Integrator::new(&m, &m, &m, Newmark::average_acceleration(1e-3)).unwrap();
        let mut ran = false;
        let e = integ.run(DVector::zeros(1), DVector::zeros(1), MAX_STEPS + 1, |_, _, _, _| ran = true, |_| ()).unwrap_err();
        assert_eq!(e.0[0].field, "steps");
        assert!(!ran);
    }

    #[test]
    fn damped_oscillator_follows_the_exact_solution() {
        // m = 1, 10 Hz, ζ = 0.05, q(0) = 1 mm, at rest: q(t) = q0 e^(−ζωt) (cos ω_d t +
        // ζ ω / ω_d sin ω_d t), ω_d = ω √(1 − ζ²) (closed form). Two Newmark rules, both
        // second order: the average acceleration (β = 1/4) and the linear acceleration
        // (β = 1/6, which weights the damping term by Δt (γ/2β − 1) = Δt / 2).
        // Achieved over 1 s at Δt = 1e-4: 2.4e-5 and 1.2e-5 of q0.
        let (w, zeta, q0): (f64, f64, f64) = (2.0 * std::f64::consts::PI * 10.0, 0.05, 1e-3);
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let m = DMatrix::from_element(1, 1, 1.0);
        let k = DMatrix::from_element(1, 1, w * w);
        let d = DMatrix::from_element(1, 1, 2.0 * zeta * w);
        let dt = 1e-4;
        for (scheme, bound) in [(Newmark::average_acceleration(dt), 2e-4), (Newmark { beta: 1.0 / 6.0, gamma: 0.5, time_step_s: dt }, 1e-4)] {
            let integ = Integrator::new(&m, &d, &k, scheme).unwrap();
            let mut worst: f64 = 0.0;
            integ
                .run(DVector::from_element(1, q0), DVector::zeros(1), 10_000, |_, _, _, f| f[0] = 0.0, |s| {
                    let t = s.time_s;
                    let exact = q0 * (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
                    worst = worst.max((s.displacement[0] - exact).abs() / q0);
                })
                .unwrap();
            eprintln!("β = {}: worst {worst:.2e} of q0", scheme.beta);
            assert!(worst < bound, "β = {}: {worst:e}", scheme.beta);
        }
    }

    #[test]
    fn prewarped_stiffness_keeps_the_period() {
        // One undamped oscillator at 581 Hz, 2e-5 s: the rule alone lengthens the period
        // by (ω Δt)² / 12 (0.044 %, 0.26 Hz); with the prewarped stiffness the zero
        // crossings over 0.1 s give 581 Hz back (closed form: the discrete rotation
        // angle 2 atan(ω' Δt / 2) = ω Δt). Achieved 2e-7 Hz, against 0.258 Hz unwarped.
        let (f, dt) = (581.0f64, 2e-5f64);
        let w = 2.0 * std::f64::consts::PI * f;
        let m = DMatrix::from_element(1, 1, 1.0);
        let d = DMatrix::zeros(1, 1);
        let k = DMatrix::from_element(1, 1, w * w);
        let measured = |k: &DMatrix<f64>| {
            let integ = Integrator::new(&m, &d, k, Newmark::average_acceleration(dt)).unwrap();
            let mut up: Vec<f64> = Vec::new();
            let mut last = 0.0f64;
            integ.run(DVector::from_element(1, 0.0), DVector::from_element(1, 1.0), 5000, |_, _, _, f| f.fill(0.0), |s| {
                let x = s.displacement[0];
                if s.step > 0 && last < 0.0 && x >= 0.0 {
                    up.push(s.time_s - dt * x / (x - last));
                }
                last = x;
            }).unwrap();
            (up.len() - 1) as f64 / (up[up.len() - 1] - up[0])
        };
        let plain = measured(&k);
        let warped = measured(&prewarped_stiffness(&m, &k, dt));
        eprintln!("plain {plain} Hz, prewarped {warped} Hz");
        assert!((plain - f).abs() > 0.2 && (warped - f).abs() < 1e-3, "{plain} {warped}");
        // A non-symmetric K is returned as it is.
        let skew = DMatrix::from_row_slice(2, 2, &[1.0, 0.5, -0.5, 1.0]);
        assert_eq!(prewarped_stiffness(&DMatrix::identity(2, 2), &skew, dt), skew);
    }
}
