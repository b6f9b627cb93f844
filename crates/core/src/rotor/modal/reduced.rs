//! The modal solver: the state-space problem at speed in a reduced basis of
//! standstill modes (or whole), planned once per model.

use super::*;

/// The first reduced basis holds the modes up to this multiple of the highest
/// wanted frequency; it is doubled until the wanted eigenvalues settle.
pub const BASIS_CUTOFF_FACTOR: f64 = 4.0;

/// A reduced basis is accepted when doubling it moves no wanted eigenvalue by
/// more than this fraction (the issue asks for 1e-4 against the full solve).
pub const BASIS_TOLERANCE: f64 = 1e-5;
/// Modes above this multiple of the highest wanted one never enter the basis:
/// very stiff supports put their own modes there, and with them ω² of 1e16
/// beside ω² of 1e5 in one matrix.
pub const BASIS_CAP_FACTOR: f64 = 100.0;

/// Eigenvalues in a reduced basis, with their basis-coordinate vectors when the
/// solve gave them, and the projected damping-plus-gyroscopic matrix.
struct Reduced {
    ev: Vec<C64>,
    vectors: Option<Vec<DVector<C64>>>,
    cr: DMatrix<f64>,
}

/// A model's modal solver: the standstill basis is computed once, and reused
/// at every speed.
pub struct ModalSolver<'a> {
    asm: &'a Assembled,
    basis: StandstillBasis,
    /// Φᵀ G Φ and Φᵀ C Φ on the whole basis, projected once.
    gyroscopic_modal: DMatrix<f64>,
    damping_modal: DMatrix<f64>,
    /// Φᵀ K_a Φ of the antisymmetric part K_a = (K − Kᵀ)/2 (cross-coupled
    /// supports with k_uv ≠ k_vu); None when K is symmetric. The basis solves the
    /// symmetric part, so Φᵀ K Φ = Λ + Φᵀ K_a Φ.
    stiffness_skew_modal: Option<DMatrix<f64>>,
}

impl<'a> ModalSolver<'a> {
    pub fn new(asm: &'a Assembled) -> Result<Self, Errors> {
        let basis = standstill_basis(asm)?;
        let phi = &basis.vectors;
        let gyroscopic_modal = phi.transpose() * &asm.gyroscopic * phi;
        let damping_modal = phi.transpose() * &asm.damping * phi;
        let skew = (&asm.stiffness - asm.stiffness.transpose()) * 0.5;
        let stiffness_skew_modal = (!is_zero(&skew)).then(|| phi.transpose() * skew * phi);
        Ok(Self { asm, basis, gyroscopic_modal, damping_modal, stiffness_skew_modal })
    }

    /// Φᵣᵀ K Φᵣ for the lowest r basis modes: Λ, plus the antisymmetric part of K if any.
    fn reduced_stiffness(&self, r: usize) -> DMatrix<f64> {
        let mut kr = DMatrix::from_diagonal(&DVector::from_fn(r, |i, _| self.basis.omega_sq[i]));
        if let Some(ka) = &self.stiffness_skew_modal {
            kr += ka.view((0, 0), (r, r));
        }
        kr
    }

    /// Φᵣᵀ (C + Ω G) Φᵣ for the lowest r basis modes.
    fn projected(&self, speed_rad_s: f64, r: usize) -> DMatrix<f64> {
        self.damping_modal.view((0, 0), (r, r)) + self.gyroscopic_modal.view((0, 0), (r, r)) * speed_rad_s
    }

    /// Size of a reduced basis: at most `max_modes`, at least `count` + 8 (or all),
    /// and no mode above BASIS_CUTOFF_FACTOR times the count-th elastic mode.
    pub fn basis_size(&self, count: usize, max_modes: usize) -> usize {
        let n = self.basis.omega_sq.len();
        let elastic: Vec<usize> =
            (0..n).filter(|&i| self.basis.omega_sq[i].max(0.0).sqrt() >= RIGID_BODY_RAD_S).collect();
        let top = elastic.get(count.saturating_sub(1)).or(elastic.last()).copied().unwrap_or(n - 1);
        let cutoff = BASIS_CUTOFF_FACTOR * self.basis.omega_sq[top].max(0.0).sqrt();
        let below = (0..n).filter(|&i| self.basis.omega_sq[i].max(0.0).sqrt() <= cutoff).count();
        below.min(max_modes).max((top + 9).min(n)).min(n)
    }

    /// Eigenvalues in a basis of the lowest `r` standstill modes.
    fn reduced_eigenvalues(&self, speed_rad_s: f64, r: usize, count: usize) -> Result<Reduced, Errors> {
        let cr = self.projected(speed_rad_s, r);
        let undamped = is_zero(&self.asm.damping)
            && self.stiffness_skew_modal.is_none()
            && self.basis.omega_sq[..r].iter().all(|&w2| w2 > 0.0);
        if undamped {
            let (ev, z) = skew_eigenvalues(&self.basis.omega_sq[..r], &cr, count)?;
            Ok(Reduced { ev, vectors: Some(z), cr })
        } else {
            let kr = self.reduced_stiffness(r);
            let ev = state_eigenvalues(&state_matrix(&(-&kr), &(-&cr)), count)?;
            Ok(Reduced { ev, vectors: None, cr })
        }
    }

    /// Eigenpairs in a basis of the lowest `r` standstill modes, vectors on the
    /// model's DOFs (from the skew solve, or by inverse iteration on the pencil).
    fn reduced_pairs(&self, r: usize, red: Reduced) -> Vec<(C64, Vec<C64>)> {
        match red.vectors {
            Some(z) => red.ev.into_iter().zip(z).map(|(l, z)| (l, self.on_dofs(&z))).collect(),
            None => {
                let kr = self.reduced_stiffness(r);
                let mr = DMatrix::identity(r, r);
                red.ev.into_iter().map(|l| (l, self.on_dofs(&pencil_vector(&mr, &red.cr, &kr, l)))).collect()
            }
        }
    }

    /// Φᵣ z: basis coordinates to the model's DOFs. Φ is real, so the real and
    /// imaginary parts are two real sums, in the order of the columns.
    fn on_dofs(&self, z: &DVector<C64>) -> Vec<C64> {
        let phi = &self.basis.vectors;
        let n = phi.nrows();
        let mut x = vec![C64::new(0.0, 0.0); n];
        for (j, zj) in z.iter().enumerate() {
            let col = &phi.as_slice()[j * n..(j + 1) * n];
            for (xi, &p) in x.iter_mut().zip(col) {
                xi.re += p * zj.re;
                xi.im += p * zj.im;
            }
        }
        x
    }

    /// Grows the basis from `basis_size` (by half each time) until growing it no
    /// longer moves any wanted eigenvalue by BASIS_TOLERANCE; returns the basis size, the
    /// eigenvalues in it and the projected damping-plus-gyroscopic matrix.
    fn converge(&self, speed_rad_s: f64, count: usize, max_modes: usize) -> Result<(usize, Reduced), Errors> {
        let cap = self.basis_cap(count).min(max_modes.max(1));
        let mut r = self.basis_size(count, max_modes).min(cap);
        let mut red = self.reduced_eigenvalues(speed_rad_s, r, count)?;
        loop {
            let r2 = (r + (r / 2).max(8)).min(cap);
            if r2 <= r {
                return Ok((r, red));
            }
            let red2 = self.reduced_eigenvalues(speed_rad_s, r2, count)?;
            let change = red
                .ev
                .iter()
                .zip(&red2.ev)
                .map(|(a, b)| (a - b).norm() / b.norm())
                .fold(if red.ev.len() == red2.ev.len() { 0.0 } else { f64::INFINITY }, f64::max);
            if change < BASIS_TOLERANCE {
                // The smaller basis is within the tolerance of the larger one: keep it
                // (its error is about `change`, ten times inside the 1e-4 bound).
                return Ok((r, red));
            }
            (r, red) = (r2, red2);
        }
    }

    /// The basis size `modes` would settle on at this speed (for reports and tests).
    pub fn converged_basis_size(&self, speed_rad_s: f64, count: usize, max_modes: usize) -> Result<usize, Errors> {
        Ok(self.converge(speed_rad_s, count, max_modes)?.0)
    }

    /// Largest basis used: modes up to BASIS_CAP_FACTOR times the count-th elastic mode.
    fn basis_cap(&self, count: usize) -> usize {
        let n = self.basis.omega_sq.len();
        let w: Vec<f64> = self.basis.omega_sq.iter().map(|x| x.max(0.0).sqrt()).collect();
        let elastic: Vec<usize> = (0..n).filter(|&i| w[i] >= RIGID_BODY_RAD_S).collect();
        let top = elastic.get(count.saturating_sub(1)).or(elastic.last()).copied().unwrap_or(n - 1);
        (0..n).filter(|&i| w[i] <= BASIS_CAP_FACTOR * w[top]).count().max((top + 1).min(n))
    }

    /// The lowest `count` modes at spin speed `speed_rad_s`.
    pub fn modes(&self, speed_rad_s: f64, count: usize, solver: Solver) -> Result<Vec<Mode>, Errors> {
        let mut modes: Vec<Mode> = self.motions(speed_rad_s, count, solver)?.into_iter().map(|m| describe(self.asm, m)).collect();
        number_by_rank(&mut modes);
        Ok(modes)
    }

    /// The eigenvalues, whirl and shapes of [`ModalSolver::modes`], without naming the modes.
    pub(super) fn motions(&self, speed_rad_s: f64, count: usize, solver: Solver) -> Result<Vec<Motion>, Errors> {
        if !speed_rad_s.is_finite() || speed_rad_s.abs() > 1e5 {
            return Err(Error::new("speed", format!("spin speed must be finite and at most 1e5 rad/s, got {speed_rad_s}")).into());
        }
        let asm = self.asm;
        let n = asm.dof();
        let count = count.clamp(1, n);
        if speed_rad_s == 0.0 && is_zero(&asm.damping) && self.stiffness_skew_modal.is_none() {
            // Undamped standstill with a symmetric K: the symmetric solution is exact.
            // A double root cut by `count` is taken whole, rotated into the planes,
            // then cut.
            let om = &self.basis.omega_sq;
            let mut picked: Vec<usize> = (0..om.len()).filter(|&j| om[j].max(0.0).sqrt() >= RIGID_BODY_RAD_S).collect();
            let mut end = count.min(picked.len());
            while end > 0 && end < picked.len() && (om[picked[end]] - om[picked[end - 1]]).abs() <= DOUBLE_ROOT_TOLERANCE * om[picked[end - 1]].abs() {
                end += 1;
            }
            picked.truncate(end);
            let w2: Vec<f64> = picked.iter().map(|&j| om[j]).collect();
            let mut shapes: Vec<Vec<C64>> =
                picked.iter().map(|&j| self.basis.vectors.column(j).iter().map(|&x| C64::new(x, 0.0)).collect()).collect();
            into_planes(asm, &w2, &mut shapes);
            let out = w2.iter().zip(shapes).take(count).map(|(&w2, shape)| Motion::new(C64::new(0.0, w2.sqrt()), shape)).collect();
            return Ok(out);
        }
        let pairs = match solver {
            Solver::Full => {
                let cg = &asm.damping + &asm.gyroscopic * speed_rad_s;
                let minv = asm.mass.clone().try_inverse().ok_or_else(|| err("the mass matrix is singular"))?;
                let a = state_matrix(&(-&minv * &asm.stiffness), &(-&minv * &cg));
                state_eigenvalues(&a, count)?
                    .into_iter()
                    .map(|l| (l, pencil_vector(&asm.mass, &cg, &asm.stiffness, l).iter().copied().collect()))
                    .collect::<Vec<_>>()
            }
            Solver::Reduced(max) => {
                let (r, red) = self.converge(speed_rad_s, count, max)?;
                self.reduced_pairs(r, red)
            }
            Solver::Fixed(r) => {
                let r = r.clamp(count.min(n), self.basis_cap(count).max(count.min(n)));
                let red = self.reduced_eigenvalues(speed_rad_s, r, count)?;
                self.reduced_pairs(r, red)
            }
        };
        Ok(pairs.into_iter().map(|(l, x)| Motion::new(l, x)).collect())
    }
}
