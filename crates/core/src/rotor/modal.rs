//! Modal analysis of the assembled rotor: the undamped standstill problem
//! K φ = ω² M φ (symmetric, through a Cholesky factor of M), and at spin speed Ω
//! the damped gyroscopic problem through its first-order (state-space) form
//! A = [[0, I], [−M⁻¹K, −M⁻¹(C + Ω G)]], with eigenvectors by inverse iteration.
//!
//! By default the state-space problem is solved in a reduced basis: the lowest
//! undamped standstill modes, built once per model and reused at every speed
//! ("plan once, run many"). `Solver::Full` solves the whole state space; the
//! tests bound the difference on the modes shown.
//!
//! For each mode: natural and damped frequency, damping ratio, logarithmic
//! decrement, whirl, plane, family, nodal points and a name such as
//! "vertical bending 3", numbered by rank within its plane and family in one
//! solve (so unique in it). A Campbell diagram follows modes across speeds by
//! shape similarity (MAC).

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};
use crate::rotor::{Assembled, ALPHA, BETA, DOF_PER_NODE, U, V};

type C64 = Complex<f64>;

/// Eigenvalues below this magnitude are rigid-body modes and are left out, rad/s.
pub const RIGID_BODY_RAD_S: f64 = 0.1;
/// Iteration cap of every eigen solver (nalgebra's QR / Schur sweeps).
pub const MAX_ITERATIONS: usize = 10_000;
/// A node takes part in the whirl verdict when its orbit is at least this
/// fraction of the largest orbit.
pub const MOVING_NODE_FRACTION: f64 = 0.05;
/// A plane holding at least this fraction of the modal energy names the mode.
pub const PLANE_ENERGY_FRACTION: f64 = 0.9;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    Forward,
    Backward,
    Mixed,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plane {
    Vertical,
    Longitudinal,
    Coupled,
}

impl Plane {
    fn word(self) -> &'static str {
        match self {
            Plane::Vertical => "vertical",
            Plane::Longitudinal => "longitudinal",
            Plane::Coupled => "coupled",
        }
    }
}

/// The kind of deflection a mode has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// The shaft bends; the disks follow.
    Bending,
    /// Most kinetic energy in the disks' tilting.
    DiskRocking,
}

/// A mode's identity: plane, family and order, as it is at standstill; at speed a
/// mode keeps the key of the standstill mode it grows out of. The order is the
/// mode's rank by frequency among the modes of its plane and family in one solve
/// (1 for the lowest), so no two modes of a solve share a key and the numbers grow
/// with frequency; the nodal points are reported beside it ([`Mode::nodal_points`]).
/// Code compares keys, never display names; the display name ("vertical bending 3")
/// is [`ModeKey`]'s `Display`, and `parse` reads it back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct ModeKey {
    pub plane: Plane,
    pub family: Family,
    pub order: u32,
}

impl ModeKey {
    pub const fn new(plane: Plane, family: Family, order: u32) -> Self {
        Self { plane, family, order }
    }

    /// Reads a display name such as "vertical bending 3" or "longitudinal disk rocking 1".
    pub fn parse(text: &str) -> Option<Self> {
        let words: Vec<&str> = text.split_whitespace().collect();
        let (plane, rest) = words.split_first()?;
        let plane = match plane.to_ascii_lowercase().as_str() {
            "vertical" => Plane::Vertical,
            "longitudinal" => Plane::Longitudinal,
            "coupled" => Plane::Coupled,
            _ => return None,
        };
        let (order, family) = rest.split_last()?;
        let family = match family.join(" ").to_ascii_lowercase().as_str() {
            "bending" => Family::Bending,
            "disk rocking" => Family::DiskRocking,
            _ => return None,
        };
        let order: u32 = order.parse().ok().filter(|n| *n >= 1)?;
        Some(Self { plane, family, order })
    }
}

impl std::fmt::Display for ModeKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let family = match self.family {
            Family::Bending => "bending",
            Family::DiskRocking => "disk rocking",
        };
        write!(f, "{} {family} {}", self.plane.word(), self.order)
    }
}

/// One mode of the rotor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Undamped natural frequency |λ| / 2π, Hz.
    pub frequency_hz: f64,
    /// Damped frequency Im λ / 2π, Hz.
    pub damped_frequency_hz: f64,
    pub damping_ratio: f64,
    /// Logarithmic decrement 2π ζ / √(1 − ζ²).
    pub log_dec: f64,
    pub whirl: Whirl,
    pub plane: Plane,
    /// Share of the modal energy in the vertical plane (v, α), 0 … 1.
    pub vertical_energy_fraction: f64,
    /// Nodal points of the deflection in the dominant plane (sign changes along the
    /// axle, see [`nodal_points`]). Reported beside the name, not part of it.
    pub nodal_points: u32,
    /// The mode's identity (at speed: of the standstill mode it grows out of).
    pub key: ModeKey,
    /// Display name of `key`, for people; never compared.
    pub label: String,
    /// Complex shape on the model's DOFs, largest component 1 with zero phase.
    #[serde(skip)]
    pub shape: Vec<C64>,
}

impl Mode {
    /// Real deflection along the axle in one direction (U or V), phase-aligned
    /// with the largest translation of the mode.
    pub fn deflection(&self, dir: usize) -> Vec<f64> {
        let nodes = self.shape.len() / DOF_PER_NODE;
        let mut best = C64::new(0.0, 0.0);
        for i in 0..nodes {
            for d in [U, V] {
                let z = self.shape[i * DOF_PER_NODE + d];
                if z.norm() > best.norm() {
                    best = z;
                }
            }
        }
        let rot = if best.norm() > 0.0 { best.conj() / best.norm() } else { C64::new(1.0, 0.0) };
        (0..nodes).map(|i| (self.shape[i * DOF_PER_NODE + dir] * rot).re).collect()
    }
}

/// Which state-space solve to use at speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// The whole 2n state space.
    Full,
    /// A basis of the lowest undamped standstill modes, grown until the wanted
    /// eigenvalues settle (at most this many modes; `usize::MAX` for no limit).
    Reduced(usize),
    /// A basis of exactly this many modes (capped), no convergence check: for
    /// many speeds with a size found once by `converged_basis_size`.
    Fixed(usize),
}

fn err(msg: impl Into<String>) -> Errors {
    Errors::numerical(msg)
}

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

/// What a Campbell diagram needs of a mode at every speed: its eigenvalue, its
/// whirl and its normalised shape (for the MAC). The rest of [`Mode`] (plane,
/// family, order, name) is only needed where a track starts.
struct Motion {
    lambda: C64,
    whirl: Whirl,
    shape: Vec<C64>,
}

impl Motion {
    fn new(lambda: C64, mut shape: Vec<C64>) -> Self {
        normalise(&mut shape);
        let whirl = whirl(&shape);
        Self { lambda, whirl, shape }
    }

    fn damped_frequency_hz(&self) -> f64 {
        self.lambda.im / (2.0 * PI)
    }

    /// Damping ratio and logarithmic decrement 2π ζ / √(1 − ζ²).
    fn damping(&self) -> (f64, f64) {
        let wn = self.lambda.norm();
        let zeta = if wn > 0.0 { -self.lambda.re / wn } else { 0.0 };
        let log_dec = if zeta.abs() < 1.0 { 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt() } else { f64::INFINITY };
        // An undamped mode has Re λ = +0.0 exactly, so −Re λ / |λ| is −0.0: adding +0.0
        // makes it +0.0 (IEEE 754: −0 + +0 = +0), which prints as 0, not "-0.0".
        (zeta + 0.0, log_dec + 0.0)
    }
}

/// Whirl of a normalised shape from the orbit of each node that moves:
/// x ẏ − y ẋ ∝ −|u||v| sin(arg v − arg u).
fn whirl(shape: &[C64]) -> Whirl {
    let nodes = shape.len() / DOF_PER_NODE;
    let orbit: Vec<f64> =
        (0..nodes).map(|i| (shape[i * 4 + U].norm_sqr() + shape[i * 4 + V].norm_sqr()).sqrt()).collect();
    let biggest = orbit.iter().copied().fold(0.0, f64::max);
    let (mut fwd, mut bwd) = (0, 0);
    for i in 0..nodes {
        if orbit[i] < MOVING_NODE_FRACTION * biggest {
            continue;
        }
        let (u, v) = (shape[i * 4 + U], shape[i * 4 + V]);
        // ROSS's rule on d = arg v − arg u wrapped to (−π, π]: 0 < d < π is backward,
        // anything else forward. sin d has the sign of Im(v ū) = |u||v| sin d, so the
        // test needs no angles (it was two atan2 per node and candidate).
        if (v * u.conj()).im > 0.0 {
            bwd += 1;
        } else {
            fwd += 1;
        }
    }
    match (fwd, bwd) {
        (_, 0) => Whirl::Forward,
        (0, _) => Whirl::Backward,
        _ => Whirl::Mixed,
    }
}

fn describe(asm: &Assembled, motion: Motion) -> Mode {
    let (zeta, log_dec) = motion.damping();
    let Motion { lambda, whirl, shape } = motion;
    let wn = lambda.norm();
    let nodes = shape.len() / DOF_PER_NODE;

    // Plane by modal energy (strain + kinetic at the natural frequency).
    let energy = |dofs: [usize; 2]| -> f64 {
        let idx: Vec<usize> = (0..nodes).flat_map(|i| dofs.map(|d| i * 4 + d)).collect();
        let mut e = 0.0;
        for &r in &idx {
            for &c in &idx {
                let w = asm.stiffness[(r, c)] + wn * wn * asm.mass[(r, c)];
                e += (shape[r].conj() * shape[c]).re * w;
            }
        }
        e.max(0.0)
    };
    let e_vert = energy([V, ALPHA]);
    let e_long = energy([U, BETA]);
    let frac = if e_vert + e_long > 0.0 { e_vert / (e_vert + e_long) } else { 0.5 };
    let plane = if frac >= PLANE_ENERGY_FRACTION {
        Plane::Vertical
    } else if frac <= 1.0 - PLANE_ENERGY_FRACTION {
        Plane::Longitudinal
    } else {
        Plane::Coupled
    };

    let mut mode = Mode {
        frequency_hz: wn / (2.0 * PI),
        damped_frequency_hz: lambda.im / (2.0 * PI),
        damping_ratio: zeta,
        log_dec,
        whirl,
        plane,
        vertical_energy_fraction: frac,
        nodal_points: 0,
        key: ModeKey::new(plane, Family::Bending, 1),
        label: String::new(),
        shape,
    };
    let dir = if frac >= 0.5 { V } else { U };
    mode.nodal_points = nodal_points(&mode.deflection(dir));
    // Kinetic energy in the disks' tilting (α, β at disk nodes with diametral inertia)
    // against the whole: above one half, the mode is the disks rocking on the shaft.
    let kinetic = |r: usize| -> f64 {
        (0..asm.dof()).map(|c| (mode.shape[r].conj() * mode.shape[c]).re * asm.mass[(r, c)]).sum::<f64>()
    };
    let total: f64 = (0..asm.dof()).map(kinetic).sum();
    let rocking: f64 = asm.disk_nodes.iter().flat_map(|&i| [i * 4 + ALPHA, i * 4 + BETA]).map(|r| {
        mode.shape[r].norm_sqr() * asm.disk_tilt_inertia[r / 4]
    }).sum();
    let family = if total > 0.0 && rocking / total > 0.5 { Family::DiskRocking } else { Family::Bending };
    // The order is set by `number_by_rank` once the whole solve is described.
    mode.key = ModeKey::new(plane, family, 1);
    mode
}

/// Numbers the modes of one solve: within each plane and family, 1, 2, 3 … in
/// ascending damped frequency (ties in list order), and names them. A solve lists
/// the lowest modes, so asking for more modes never renumbers the lower ones.
fn number_by_rank(modes: &mut [Mode]) {
    let mut by_frequency: Vec<usize> = (0..modes.len()).collect();
    crate::sorting::sort_by(&mut by_frequency, |&a, &b| modes[a].damped_frequency_hz.total_cmp(&modes[b].damped_frequency_hz));
    let mut seen: Vec<((Plane, Family), u32)> = Vec::new();
    for i in by_frequency {
        let kind = (modes[i].key.plane, modes[i].key.family);
        let rank = match seen.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, n)) => {
                *n += 1;
                *n
            }
            None => {
                seen.push((kind, 1));
                1
            }
        };
        modes[i].key.order = rank;
        modes[i].label = modes[i].key.to_string();
    }
}

/// Two standstill eigenvalues this close (relative, in ω²) are one double root.
pub const DOUBLE_ROOT_TOLERANCE: f64 = 1e-8;

/// Rotates each multiple root's modes into the planes. An isotropic rotor's modes
/// come in equal pairs, and any combination of a pair is a mode: the symmetric
/// solver returns an arbitrary one, often half vertical and half longitudinal. The
/// combinations that diagonalise the vertical energy Φᵀ W_v Φ (W_v = K + ω² M on the
/// vertical DOFs v, α) within the pair are the ones with the most and the least
/// vertical energy (pure planes when the planes do not couple); an orthogonal
/// rotation keeps them mass-normalised and K-orthogonal.
fn into_planes(asm: &Assembled, omega_sq: &[f64], shapes: &mut [Vec<C64>]) {
    let n = asm.dof();
    let vertical: Vec<usize> = (0..n).filter(|r| r % DOF_PER_NODE == V || r % DOF_PER_NODE == ALPHA).collect();
    let mut start = 0;
    while start < omega_sq.len() {
        let mut end = start + 1;
        while end < omega_sq.len() && (omega_sq[end] - omega_sq[start]).abs() <= DOUBLE_ROOT_TOLERANCE * omega_sq[start].abs() {
            end += 1;
        }
        let k = end - start;
        if k > 1 {
            let w2 = omega_sq[start];
            let e = DMatrix::from_fn(k, k, |a, b| {
                let (x, y) = (&shapes[start + a], &shapes[start + b]);
                let mut sum = 0.0;
                for &r in &vertical {
                    for &c in &vertical {
                        sum += x[r].re * y[c].re * (asm.stiffness[(r, c)] + w2 * asm.mass[(r, c)]);
                    }
                }
                sum
            });
            let e = (&e + e.transpose()) * 0.5;
            if let Some(eig) = nalgebra::SymmetricEigen::try_new(e, 1e-14, MAX_ITERATIONS) {
                let mut cols: Vec<usize> = (0..k).collect();
                // The most vertical first.
                crate::sorting::sort_by(&mut cols, |&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
                let old: Vec<Vec<C64>> = shapes[start..end].to_vec();
                for (slot, &c) in cols.iter().enumerate() {
                    let mut x = vec![C64::new(0.0, 0.0); n];
                    for (a, shape) in old.iter().enumerate() {
                        let q = eig.eigenvectors[(a, c)];
                        for (xi, z) in x.iter_mut().zip(shape) {
                            *xi += z * q;
                        }
                    }
                    shapes[start + slot] = x;
                }
            }
        }
        start = end;
    }
}

/// Deflections below this fraction of the largest do not count as a side of a
/// nodal point (keeps round-off and near-still supports from adding nodes).
pub const NODAL_THRESHOLD: f64 = 0.1;

/// Sign changes along the axle, ignoring nodes that barely move (the nodal
/// points of the deflection).
pub fn nodal_points(w: &[f64]) -> u32 {
    let big = w.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut last = 0.0;
    let mut changes = 0;
    for &x in w {
        if x.abs() < NODAL_THRESHOLD * big {
            continue;
        }
        if last != 0.0 && x.signum() != last {
            changes += 1;
        }
        last = x.signum();
    }
    changes
}

pub(crate) fn is_zero(m: &DMatrix<f64>) -> bool {
    m.iter().all(|&x| x == 0.0)
}

/// The state matrix [[0, s I], [P / s, Q]] for q'' = P q + Q q', in the state
/// (q, q'/s). The scale s = √‖P‖ keeps both off-diagonal blocks of the same
/// size, so the eigenvalues (unchanged by this similarity) come out accurate even
/// when stiff supports make ‖P‖ huge.
pub(crate) fn state_matrix(p: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    let n = p.nrows();
    let s = p.amax().sqrt().max(1.0);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).copy_from(&(DMatrix::identity(n, n) * s));
    a.view_mut((n, 0), (n, n)).copy_from(&(p / s));
    a.view_mut((n, n), (n, n)).copy_from(q);
    a
}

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
    fn motions(&self, speed_rad_s: f64, count: usize, solver: Solver) -> Result<Vec<Motion>, Errors> {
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

/// Modal assurance criterion |aᴴ b|² / ((aᴴ a)(bᴴ b)) of two shapes.
pub fn mac(a: &[C64], b: &[C64]) -> f64 {
    mac_with_norms(a, norm_sqr(a), b, norm_sqr(b))
}

/// aᴴ a.
fn norm_sqr(a: &[C64]) -> f64 {
    a.iter().map(|x| x.norm_sqr()).sum()
}

/// [`mac`] with aᴴ a and bᴴ b given (a Campbell diagram compares every shape many times).
fn mac_with_norms(a: &[C64], aa: f64, b: &[C64], bb: f64) -> f64 {
    let ab: C64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

/// One mode followed across the speeds of a Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellTrack {
    /// The mode's identity at the first speed.
    pub key: ModeKey,
    /// Its display name.
    pub label: String,
    pub frequencies_hz: Vec<f64>,
    pub whirl: Vec<Whirl>,
    pub log_dec: Vec<f64>,
    /// MAC between the shape at each speed and at the previous one (1 at the first).
    pub mac: Vec<f64>,
}

/// Most speeds in one Campbell diagram.
pub const MAX_CAMPBELL_SPEEDS: usize = 1000;

/// Damped frequencies of the lowest `count` modes over `speeds_rad_s`, each mode
/// followed from speed to speed by the best MAC match (not by sort order).
pub fn campbell(
    solver: &ModalSolver,
    speeds_rad_s: &[f64],
    count: usize,
    method: Solver,
) -> Result<Vec<CampbellTrack>, Errors> {
    if speeds_rad_s.is_empty() || speeds_rad_s.len() > MAX_CAMPBELL_SPEEDS {
        return Err(Error::new(
            "speeds",
            format!("a Campbell diagram needs 1 to {MAX_CAMPBELL_SPEEDS} speeds, got {}", speeds_rad_s.len()),
        )
        .into());
    }
    // A spare few candidates let a mode that crosses the top of the list be found.
    let spare = count + 4;
    // Plan once: the basis that converges at the fastest speed serves them all.
    let method = match method {
        Solver::Reduced(max) => {
            let fastest = speeds_rad_s.iter().fold(0.0f64, |a, w| a.max(w.abs()));
            Solver::Fixed(solver.converged_basis_size(fastest, count, max)?)
        }
        other => other,
    };
    let first = solver.modes(speeds_rad_s[0], count, method)?;
    let mut tracks: Vec<CampbellTrack> = first
        .iter()
        .map(|m| CampbellTrack {
            key: m.key,
            label: m.label.clone(),
            frequencies_hz: vec![m.damped_frequency_hz],
            whirl: vec![m.whirl],
            log_dec: vec![m.log_dec],
            mac: vec![1.0],
        })
        .collect();
    // Each track's last shape with its squared norm (the MAC's denominator).
    let mut last: Vec<(Vec<C64>, f64)> = first.into_iter().map(|m| { let n = norm_sqr(&m.shape); (m.shape, n) }).collect();
    for &w in &speeds_rad_s[1..] {
        // Past the first speed only the eigenvalue, whirl and shape are reported or
        // compared: the candidates are not named.
        let cands = solver.motions(w, spare, method)?;
        let cand_norms: Vec<f64> = cands.iter().map(|m| norm_sqr(&m.shape)).collect();
        let mut taken = vec![false; cands.len()];
        let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(last.len() * cands.len());
        for (t, (shape, aa)) in last.iter().enumerate() {
            for (c, m) in cands.iter().enumerate() {
                pairs.push((mac_with_norms(shape, *aa, &m.shape, cand_norms[c]), t, c));
            }
        }
        crate::sorting::sort_by(&mut pairs, |a, b| b.0.total_cmp(&a.0));
        let mut assigned: Vec<Option<(usize, f64)>> = vec![None; tracks.len()];
        for (score, t, c) in pairs {
            if assigned[t].is_none() && !taken[c] {
                assigned[t] = Some((c, score));
                taken[c] = true;
            }
        }
        let mut cands: Vec<Option<Motion>> = cands.into_iter().map(Some).collect();
        for (t, a) in assigned.into_iter().enumerate() {
            let (c, score) = a.ok_or_else(|| err("a mode could not be followed across speeds"))?;
            let m = cands[c].take().expect("each candidate is assigned once");
            tracks[t].frequencies_hz.push(m.damped_frequency_hz());
            tracks[t].whirl.push(m.whirl);
            tracks[t].log_dec.push(m.damping().1);
            tracks[t].mac.push(score);
            last[t] = (m.shape, cand_norms[c]);
        }
    }
    Ok(tracks)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_are_scaled_to_their_largest_component() {
        // The documented convention: the largest component is 1 with zero phase, so two
        // solvers' shapes of one mode compare directly. On the default wheelset, every
        // solver, at standstill and at speed (achieved 1e-15). A symmetric mode has two
        // components of almost equal size; the convention picks the larger.
        let m = crate::rotor::wheelset::WheelsetParameters::default().model();
        let asm = crate::rotor::assemble(&m).unwrap();
        let solver = ModalSolver::new(&asm).unwrap();
        for (speed, how) in [(0.0, Solver::Full), (180.0, Solver::Full), (180.0, Solver::Reduced(usize::MAX))] {
            for mode in solver.modes(speed, 6, how).unwrap() {
                let big = mode.shape.iter().map(|z| z.norm()).fold(0.0, f64::max);
                let first = mode.shape.iter().find(|z| z.norm() == big).unwrap();
                assert!((big - 1.0).abs() < 1e-12 && (first - C64::new(1.0, 0.0)).norm() < 1e-12, "{speed} rad/s {how:?} {}: {first}", mode.label);
            }
        }
    }

    #[test]
    fn mode_names_read_back() {
        // Every plane, family and order: the display name parses to the same key, in any
        // letter case; names that are not a mode's are refused.
        for plane in [Plane::Vertical, Plane::Longitudinal, Plane::Coupled] {
            for family in [Family::Bending, Family::DiskRocking] {
                for order in [1, 3, 12] {
                    let key = ModeKey::new(plane, family, order);
                    let name = key.to_string();
                    assert_eq!(ModeKey::parse(&name), Some(key), "{name}");
                    assert_eq!(ModeKey::parse(&name.to_uppercase()), Some(key), "{name}");
                }
            }
        }
        assert_eq!(ModeKey::parse("vertical bending 3").map(|k| (k.plane, k.family, k.order)), Some((Plane::Vertical, Family::Bending, 3)));
        assert_eq!(ModeKey::parse("longitudinal disk rocking 1").map(|k| (k.plane, k.family)), Some((Plane::Longitudinal, Family::DiskRocking)));
        for bad in ["", "vertical", "vertical bending", "lateral bending 3", "vertical twisting 3", "vertical bending three", "vertical bending 0"] {
            assert_eq!(ModeKey::parse(bad), None, "{bad:?}");
        }
    }

    /// A shape of `nodes` nodes with each node's (u, v); the rotations are zero.
    fn shape(uv: &[(C64, C64)]) -> Vec<C64> {
        let mut s = vec![C64::new(0.0, 0.0); uv.len() * DOF_PER_NODE];
        for (i, &(u, v)) in uv.iter().enumerate() {
            s[i * DOF_PER_NODE + U] = u;
            s[i * DOF_PER_NODE + V] = v;
        }
        s
    }

    /// One node with diagonal M, K, C on [u, v, α, β] and a disk's gyroscopic
    /// coupling Ip between α and β: four uncoupled single-degree-of-freedom
    /// oscillators at standstill, with closed-form eigenvalues.
    fn one_node(m: [f64; 4], k: [f64; 4], c: [f64; 4], ip: f64) -> Assembled {
        let diag = |x: [f64; 4]| DMatrix::from_diagonal(&DVector::from_row_slice(&x));
        let mut g = DMatrix::zeros(4, 4);
        g[(ALPHA, BETA)] = ip;
        g[(BETA, ALPHA)] = -ip;
        Assembled {
            mass: diag(m),
            damping: diag(c),
            gyroscopic: g,
            stiffness: diag(k),
            node_positions_m: vec![0.0],
            disk_nodes: vec![0],
            disk_tilt_inertia: vec![m[ALPHA]],
        }
    }

    const METHODS: [Solver; 3] = [Solver::Full, Solver::Reduced(usize::MAX), Solver::Fixed(4)];

    #[test]
    fn undamped_frequencies_are_sqrt_k_over_m() {
        // ω = √(k/m) per degree of freedom: 10, 20, 30, 40 rad/s (closed form).
        let asm = one_node([0.5, 2.0, 3.0, 0.7], [50.0, 800.0, 2700.0, 1120.0], [0.0; 4], 0.0);
        let solver = ModalSolver::new(&asm).unwrap();
        let mut worst: f64 = 0.0;
        for method in METHODS {
            // At standstill (the symmetric shortcut) and at speed (no Ip: the same
            // frequencies through the state-space paths).
            for speed in [0.0, 100.0] {
                let modes = solver.modes(speed, 4, method).unwrap();
                assert_eq!(modes.len(), 4);
                for (mode, w) in modes.iter().zip([10.0, 20.0, 30.0, 40.0]) {
                    let f = w / (2.0 * PI);
                    worst = worst.max((mode.frequency_hz - f).abs() / f);
                    worst = worst.max((mode.damped_frequency_hz - f).abs() / f);
                    // Achieved |ζ| 1.3e-16.
                    assert!(mode.damping_ratio.abs() < 1.3e-15, "{method:?}: {mode:?}");
                }
            }
        }
        // Achieved 9.8e-16 (printed once).
        assert!(worst < 1e-14, "{worst:e}");
    }

    #[test]
    fn damping_ratio_and_log_dec_of_one_damped_mode() {
        // m u'' + c u' + k u = 0 with c = 2 ζ √(k m), ζ = 0.3: λ = −ζω ± iω√(1 − ζ²),
        // ζ = c / (2√(km)), δ = 2πζ / √(1 − ζ²) (closed forms; ζ = 0.3 is large
        // enough that δ ≈ 2πζ would be off by 5 %). The others stay undamped.
        let (m, k, zeta): (f64, f64, f64) = (2.0, 800.0, 0.3);
        let c = 2.0 * zeta * (k * m).sqrt();
        let asm = one_node([0.5, m, 3.0, 0.7], [50.0, k, 2700.0, 1120.0], [0.0, c, 0.0, 0.0], 0.0);
        let solver = ModalSolver::new(&asm).unwrap();
        let w = (k / m).sqrt();
        let log_dec = 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt();
        let mut worst: f64 = 0.0;
        for method in METHODS {
            let modes = solver.modes(0.0, 4, method).unwrap();
            // Sorted by damped frequency: 10, 20 √(1 − ζ²) = 19.08, 30, 40 rad/s.
            let d = &modes[1];
            worst = worst.max((d.frequency_hz - w / (2.0 * PI)).abs() / (w / (2.0 * PI)));
            worst = worst.max((d.damped_frequency_hz - w * (1.0 - zeta * zeta).sqrt() / (2.0 * PI)).abs() / (w / (2.0 * PI)));
            worst = worst.max((d.damping_ratio - zeta).abs() / zeta);
            worst = worst.max((d.log_dec - log_dec).abs() / log_dec);
            let others = d.shape[U].norm().max(d.shape[ALPHA].norm()).max(d.shape[BETA].norm());
            // Only v moves (achieved 8.9e-19 of |v|).
            assert!(others < 1e-17 * d.shape[V].norm(), "{method:?}: {:?}", d.shape);
            for other in [&modes[0], &modes[2], &modes[3]] {
                // Achieved |ζ| 2.4e-16.
                assert!(other.damping_ratio.abs() < 2.4e-15, "{method:?}: {other:?}");
            }
        }
        // Achieved 7.0e-16 (printed once).
        assert!(worst < 7e-15, "{worst:e}");
    }

    #[test]
    fn gyroscopic_moment_splits_the_tilt_mode() {
        // A rigid disk on a tilting spring k_t: Id α'' + Ω Ip β' + k_t α = 0,
        // Id β'' − Ω Ip α' + k_t β = 0 gives Id ω² ∓ Ω Ip ω − k_t = 0, so
        // ω = (±Ω Ip + √(Ω² Ip² + 4 Id k_t)) / (2 Id) (closed form): 61.8 and
        // 161.8 rad/s at Ω = 50 rad/s; the translations stay at √(k/m) = 200 rad/s.
        let (id, ip, kt, omega): (f64, f64, f64, f64) = (0.5, 1.0, 5000.0, 50.0);
        let asm = one_node([25.0, 25.0, id, id], [1e6, 1e6, kt, kt], [0.0; 4], ip);
        let solver = ModalSolver::new(&asm).unwrap();
        let root = (omega * omega * ip * ip + 4.0 * id * kt).sqrt();
        let want = [(root - omega * ip) / (2.0 * id), (root + omega * ip) / (2.0 * id), 200.0, 200.0];
        let mut worst: f64 = 0.0;
        for method in METHODS {
            let modes = solver.modes(omega, 4, method).unwrap();
            for (mode, w) in modes.iter().zip(want) {
                let f = w / (2.0 * PI);
                worst = worst.max((mode.damped_frequency_hz - f).abs() / f);
            }
            // Without spin the pair meets at √(k_t / Id) = 100 rad/s.
            let still = solver.modes(0.0, 2, method).unwrap();
            for mode in &still {
                worst = worst.max((mode.frequency_hz - 100.0 / (2.0 * PI)).abs() / (100.0 / (2.0 * PI)));
            }
        }
        // Achieved 2.2e-15 (printed once).
        assert!(worst < 2.2e-14, "{worst:e}");
    }

    #[test]
    fn antisymmetric_cross_stiffness_destabilises_one_of_a_pair() {
        // A circulatory pair, K = [[k, a], [−a, k]] on (u, v) with mass m: λ² m = −(k ± i a),
        // so λ = i √((k ± i a)/m): both at |λ| = ((k² + a²)^½ / m)^½, with
        // ζ = ± sin(½ atan(a/k)), one damped and one growing (closed form; the
        // classic destabilising cross-coupled bearing). Needs the antisymmetric
        // part of K, which the symmetric standstill basis alone does not carry.
        let (m, k, a): (f64, f64, f64) = (1.0, 1e4, 2e3);
        let mut asm = one_node([m, m, 1e-2, 1e-2], [k, k, 1e4, 1e4], [0.0; 4], 0.0);
        asm.stiffness[(U, V)] = a;
        asm.stiffness[(V, U)] = -a;
        let solver = ModalSolver::new(&asm).unwrap();
        let wn = (k.hypot(a) / m).sqrt();
        let zeta = (0.5 * (a / k).atan()).sin();
        let mut worst: f64 = 0.0;
        for method in METHODS {
            for speed in [0.0, 30.0] {
                let modes = solver.modes(speed, 2, method).unwrap();
                let mut z: Vec<f64> = modes.iter().map(|md| md.damping_ratio).collect();
                z.sort_by(f64::total_cmp);
                for md in &modes {
                    worst = worst.max((md.frequency_hz * 2.0 * PI - wn).abs() / wn);
                }
                worst = worst.max((z[0] + zeta).abs() / zeta).max((z[1] - zeta).abs() / zeta);
            }
        }
        // Achieved 5.5e-14 (printed once).
        assert!(worst < 5e-13, "{worst:e}");
    }

    #[test]
    fn zero_damping_is_plus_zero() {
        // Undamped at standstill, λ = +0 + iω exactly, so −Re λ / |λ| = −0.0, which
        // serde printed as "-0.0". Now +0.0 (sign bit clear) and printed "0.0".
        let asm = one_node([0.5, 2.0, 3.0, 0.7], [50.0, 800.0, 2700.0, 1120.0], [0.0; 4], 0.0);
        let solver = ModalSolver::new(&asm).unwrap();
        for mode in solver.modes(0.0, 4, Solver::Full).unwrap() {
            assert!(mode.damping_ratio == 0.0 && mode.damping_ratio.is_sign_positive(), "{}", mode.damping_ratio);
            assert!(mode.log_dec == 0.0 && mode.log_dec.is_sign_positive(), "{}", mode.log_dec);
            // Its JSON (app::files tests): "damping_ratio":0.0, not -0.0.
        }
        // A damped mode keeps its sign: +ζ decaying (closed form in the test above).
        let damped = one_node([0.5, 2.0, 3.0, 0.7], [50.0, 800.0, 2700.0, 1120.0], [0.0, 24.0, 0.0, 0.0], 0.0);
        let modes = ModalSolver::new(&damped).unwrap().modes(0.0, 4, Solver::Full).unwrap();
        assert!(modes.iter().any(|m| m.damping_ratio > 0.0));
    }

    #[test]
    fn names_are_ranks_within_plane_and_family() {
        // Four uncoupled oscillators (10, 20, 30, 40 rad/s: u, v, α, β, closed form).
        // u and v are the two planes' translations; α and β tilt the node's "disk"
        // (disk_tilt_inertia is set), so they are disk rocking. Each plane's lowest of a
        // family is 1, and every name appears once.
        let asm = one_node([0.5, 2.0, 3.0, 0.7], [50.0, 800.0, 2700.0, 1120.0], [0.0; 4], 0.0);
        let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 4, Solver::Full).unwrap();
        let names: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(names, ["longitudinal bending 1", "vertical bending 1", "vertical disk rocking 1", "longitudinal disk rocking 1"]);
        // Ranks by frequency whatever the list's order: a list out of order is numbered
        // by frequency, and the nodal points stay as they were.
        let mut shuffled = vec![modes[1].clone(), modes[0].clone(), modes[1].clone()];
        shuffled[0].damped_frequency_hz = 50.0;
        shuffled[0].nodal_points = 7;
        number_by_rank(&mut shuffled);
        let names: Vec<&str> = shuffled.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(names, ["vertical bending 2", "longitudinal bending 1", "vertical bending 1"]);
        assert_eq!(shuffled[0].nodal_points, 7);
    }

    /// ROSS's rule: with d = arg v − arg u, 0 < d < π is backward, anything else forward.
    #[test]
    fn whirl_follows_the_phase_of_v_behind_u() {
        let one = C64::new(1.0, 0.0);
        let (lag, lead) = (C64::new(0.0, -1.0), C64::new(0.0, 1.0));
        assert_eq!(whirl(&shape(&[(one, lag), (one * 2.0, lag * 2.0)])), Whirl::Forward);
        assert_eq!(whirl(&shape(&[(one, lead), (one * 2.0, lead * 2.0)])), Whirl::Backward);
        assert_eq!(whirl(&shape(&[(one, lag), (one, lead)])), Whirl::Mixed);
        // d = 0 and d = π (a planar orbit, in phase or in antiphase) count as forward.
        assert_eq!(whirl(&shape(&[(one, one), (one, -one)])), Whirl::Forward);
        // One plane only (u = 0): no orbit area, forward as in ROSS.
        assert_eq!(whirl(&shape(&[(C64::new(0.0, 0.0), one)])), Whirl::Forward);
        // d just above 0 and just below π are backward; just below 0 forward.
        let at = |d: f64| C64::from_polar(1.0, d);
        assert_eq!(whirl(&shape(&[(one, at(1e-6))])), Whirl::Backward);
        assert_eq!(whirl(&shape(&[(one, at(PI - 1e-6))])), Whirl::Backward);
        assert_eq!(whirl(&shape(&[(one, at(-1e-6))])), Whirl::Forward);
        // A rotated u with the same lag: the rule reads the difference of phases.
        assert_eq!(whirl(&shape(&[(at(2.0), at(2.0 - 0.5))])), Whirl::Forward);
        assert_eq!(whirl(&shape(&[(at(-3.0), at(-3.0 + 0.5))])), Whirl::Backward);
        // Each node's own u and v: two nodes of different phase, both lagging.
        assert_eq!(whirl(&shape(&[(one, lag), (at(2.0), at(2.0 - 0.5)), (at(-2.5), at(-2.5 - 1.0))])), Whirl::Forward);
        // A node moving less than MOVING_NODE_FRACTION of the largest orbit is not counted.
        assert_eq!(whirl(&shape(&[(one, lag), (one * 0.01, lead * 0.01)])), Whirl::Forward);
        assert_eq!(whirl(&shape(&[(one, lag), (one * 0.2, lead * 0.2)])), Whirl::Mixed);
    }
}
