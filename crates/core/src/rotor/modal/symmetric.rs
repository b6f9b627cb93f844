//! The undamped standstill problem K φ = ω² M φ and the eigen solvers under the
//! state-space one: symmetric modes, state and skew eigenvalues, pencil vectors.

use super::*;

/// The undamped standstill modes, mass-normalised (Φᵀ M Φ = I), ascending ω².
pub struct StandstillBasis {
    pub omega_sq: Vec<f64>,
    pub vectors: DMatrix<f64>,
}

/// Solves K φ = ω² M φ through M = L Lᵀ: (L⁻¹ K L⁻ᵀ) y = ω² y, φ = L⁻ᵀ y.
pub fn standstill_basis(asm: &Assembled) -> Result<StandstillBasis, Errors> {
    symmetric_modes(&asm.mass, &asm.stiffness)
}

/// [`standstill_basis`] of any symmetric pair (M positive definite, K symmetric):
/// the track model's rails and the coupled wheelset–track system use it too.
pub fn symmetric_modes(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<StandstillBasis, Errors> {
    let chol = mass.clone().cholesky().ok_or_else(|| {
        err("the mass matrix is singular: every shaft element needs a positive density and section")
    })?;
    let l = chol.l();
    let linv_k = l
        .solve_lower_triangular(stiffness)
        .ok_or_else(|| err("the mass matrix could not be factorised"))?;
    let a = l
        .solve_lower_triangular(&linv_k.transpose())
        .ok_or_else(|| err("the mass matrix could not be factorised"))?;
    let a = (&a + a.transpose()) * 0.5;
    let eig = nalgebra::SymmetricEigen::try_new(a, 1e-14, MAX_ITERATIONS)
        .ok_or_else(|| err("the standstill eigenvalue solver did not converge"))?;
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    crate::sorting::sort_by(&mut order, |&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let y = DMatrix::from_fn(eig.eigenvectors.nrows(), order.len(), |r, c| eig.eigenvectors[(r, order[c])]);
    let vectors = l
        .transpose()
        .solve_upper_triangular(&y)
        .ok_or_else(|| err("the mass matrix could not be factorised"))?;
    Ok(StandstillBasis { omega_sq: order.iter().map(|&i| eig.eigenvalues[i]).collect(), vectors })
}

pub(crate) fn normalise(shape: &mut [C64]) {
    // The first component of the largest modulus (|z| of the best so far kept, not recomputed).
    let (big, _) = shape.iter().fold((C64::new(0.0, 0.0), 0.0), |(a, na), &z| {
        let nz = z.norm();
        if nz > na { (z, nz) } else { (a, na) }
    });
    if big.norm() > 0.0 {
        let s = big.conj() / (big.norm() * big.norm());
        for z in shape.iter_mut() {
            *z *= s;
        }
    }
}

/// Eigenvalues of the state matrix with positive imaginary part (one of each
/// conjugate pair), rigid-body modes dropped, ascending damped frequency, at most `want`.
pub(crate) fn state_eigenvalues(a: &DMatrix<f64>, want: usize) -> Result<Vec<C64>, Errors> {
    let schur = nalgebra::Schur::try_new(a.clone(), 1e-14, MAX_ITERATIONS)
        .ok_or_else(|| err("the eigenvalue solver did not converge for this model and speed"))?;
    let mut lambdas: Vec<C64> = schur
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.im > 0.0 && l.norm() >= RIGID_BODY_RAD_S && l.is_finite())
        .collect();
    crate::sorting::sort_by(&mut lambdas, |x, y| x.im.total_cmp(&y.im));
    lambdas.truncate(want);
    Ok(lambdas)
}

/// Eigenvalues iω of an undamped gyroscopic system in a modal basis,
/// z'' + G_r z' + Λ z = 0 with Λ = diag(ω_i²) > 0 and G_r skew. In the state
/// (Λ^½ z, z') the system matrix S = [[0, Λ^½], [−Λ^½, −G_r]] is real and
/// skew-symmetric, so its eigenvalues are ±iω and the ω² are the eigenvalues of
/// the symmetric SᵀS, each twice. A symmetric solve is several times faster
/// than the general Schur form and cannot produce spurious damping.
pub(crate) fn skew_eigenvalues(omega_sq: &[f64], gr: &DMatrix<f64>, want: usize) -> Result<(Vec<C64>, Vec<DVector<C64>>), Errors> {
    // SᵀS = [[W², W G], [−G W, W² − G²]] with W = Λ^½: one r × r product, not (2r)³.
    let r = omega_sq.len();
    let w: Vec<f64> = omega_sq.iter().map(|x| x.sqrt()).collect();
    let g2 = gr * gr;
    let mut sts = DMatrix::zeros(2 * r, 2 * r);
    for i in 0..r {
        for j in 0..r {
            sts[(i, r + j)] = w[i] * gr[(i, j)];
            sts[(r + i, j)] = -gr[(i, j)] * w[j];
            sts[(r + i, r + j)] = -g2[(i, j)];
        }
        sts[(i, i)] = omega_sq[i];
        sts[(r + i, r + i)] += omega_sq[i];
    }
    let eig = nalgebra::SymmetricEigen::try_new(sts, 1e-14, MAX_ITERATIONS)
        .ok_or_else(|| err("the eigenvalue solver did not converge for this model and speed"))?;
    let mut order: Vec<usize> = (0..2 * r).collect();
    crate::sorting::sort_by(&mut order, |&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let mut lambdas = Vec::new();
    let mut vectors = Vec::new();
    for pair in order.chunks(2) {
        let w2 = pair.iter().map(|&k| eig.eigenvalues[k]).sum::<f64>() / pair.len() as f64;
        let om = w2.max(0.0).sqrt();
        if om < RIGID_BODY_RAD_S {
            continue;
        }
        if lambdas.len() == want {
            break;
        }
        // Any y in the eigenspace of SᵀS (= −S²) for ω² gives S's eigenvector for
        // +iω as x = (S + iω) y; the displacement is z = W⁻¹ x_top.
        let y = eig.eigenvectors.column(pair[0]);
        let z = DVector::from_fn(r, |i, _| {
            let sy_top = w[i] * y[r + i];
            C64::new(sy_top, om * y[i]) / w[i]
        });
        lambdas.push(C64::new(0.0, om));
        vectors.push(z);
    }
    Ok((lambdas, vectors))
}

/// The displacement eigenvector for eigenvalue λ of the quadratic pencil
/// (λ² M + λ D + K) x = 0, by inverse iteration with λ as the shift. Working on
/// the n × n pencil rather than the 2n state space costs an eighth as much.
pub(crate) fn pencil_vector(m: &DMatrix<f64>, d: &DMatrix<f64>, k: &DMatrix<f64>, lam: C64) -> DVector<C64> {
    let n = m.nrows();
    // Nudged off exact singularity so the factorisation exists.
    let l = lam + C64::new(0.0, 1e-10 * lam.norm().max(1.0));
    let l2 = l * l;
    let q = DMatrix::from_fn(n, n, |i, j| l2 * m[(i, j)] + l * d[(i, j)] + C64::new(k[(i, j)], 0.0));
    let lu = q.lu();
    let mut x = DVector::from_fn(n, |i, _| C64::new(1.0 + (i as f64) * 1e-3, 0.0));
    for _ in 0..2 {
        let Some(y) = lu.solve(&x) else { break };
        let norm = y.norm();
        if !norm.is_finite() || norm == 0.0 {
            break;
        }
        x = y / C64::new(norm, 0.0);
    }
    x
}
