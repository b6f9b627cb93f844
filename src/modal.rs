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
//! decrement, whirl, plane, bending order and a label such as
//! "vertical bending 3". A Campbell diagram follows modes across speeds by
//! shape similarity (MAC).

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::limits::{InputError, InputErrors};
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

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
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
    /// Nodal points of the deflection in the dominant plane, plus one.
    pub bending_order: u32,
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
    /// A basis of this many lowest undamped standstill modes (at most n).
    Reduced(usize),
}

fn err(msg: impl Into<String>) -> InputErrors {
    InputError::new("model", msg).into()
}

/// The undamped standstill modes, mass-normalised (Φᵀ M Φ = I), ascending ω².
pub struct StandstillBasis {
    pub omega_sq: Vec<f64>,
    pub vectors: DMatrix<f64>,
}

/// Solves K φ = ω² M φ through M = L Lᵀ: (L⁻¹ K L⁻ᵀ) y = ω² y, φ = L⁻ᵀ y.
pub fn standstill_basis(asm: &Assembled) -> Result<StandstillBasis, InputErrors> {
    let chol = asm.mass.clone().cholesky().ok_or_else(|| {
        err("the mass matrix is singular: every shaft element needs a positive density and section")
    })?;
    let l = chol.l();
    let linv_k = l
        .solve_lower_triangular(&asm.stiffness)
        .ok_or_else(|| err("the mass matrix could not be factorised"))?;
    let a = l
        .solve_lower_triangular(&linv_k.transpose())
        .ok_or_else(|| err("the mass matrix could not be factorised"))?;
    let a = (&a + a.transpose()) * 0.5;
    let eig = nalgebra::SymmetricEigen::try_new(a, 1e-14, MAX_ITERATIONS)
        .ok_or_else(|| err("the standstill eigenvalue solver did not converge"))?;
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let y = DMatrix::from_fn(eig.eigenvectors.nrows(), order.len(), |r, c| eig.eigenvectors[(r, order[c])]);
    let vectors = l
        .transpose()
        .solve_upper_triangular(&y)
        .ok_or_else(|| err("the mass matrix could not be factorised"))?;
    Ok(StandstillBasis { omega_sq: order.iter().map(|&i| eig.eigenvalues[i]).collect(), vectors })
}

fn normalise(shape: &mut [C64]) {
    let big = shape.iter().copied().fold(C64::new(0.0, 0.0), |a, z| if z.norm() > a.norm() { z } else { a });
    if big.norm() > 0.0 {
        let s = big.conj() / (big.norm() * big.norm());
        for z in shape.iter_mut() {
            *z *= s;
        }
    }
}

/// Eigenvalues and (displacement) eigenvectors of the state matrix `a` whose
/// upper half of the state is the displacement; conjugates and rigid-body
/// modes dropped, ascending damped frequency, at most `count + extra`.
fn state_space_modes(a: &DMatrix<f64>, want: usize) -> Result<Vec<(C64, DVector<C64>)>, InputErrors> {
    let n2 = a.nrows();
    let schur = nalgebra::Schur::try_new(a.clone(), 1e-14, MAX_ITERATIONS)
        .ok_or_else(|| err("the eigenvalue solver did not converge for this model and speed"))?;
    let mut lambdas: Vec<C64> = schur
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.im > 0.0 && l.norm() >= RIGID_BODY_RAD_S && l.is_finite())
        .collect();
    lambdas.sort_by(|x, y| x.im.total_cmp(&y.im));
    lambdas.truncate(want);
    let ac: DMatrix<C64> = a.map(|x| C64::new(x, 0.0));
    let mut out = Vec::with_capacity(lambdas.len());
    for lam in lambdas {
        // Inverse iteration with the eigenvalue as shift, nudged off exact singularity.
        let shift = lam + C64::new(0.0, 1e-10 * lam.norm().max(1.0));
        let mut m = ac.clone();
        for i in 0..n2 {
            m[(i, i)] -= shift;
        }
        let lu = m.lu();
        let mut x = DVector::from_fn(n2, |i, _| C64::new(1.0 + (i as f64) * 1e-3, 0.0));
        for _ in 0..3 {
            let Some(y) = lu.solve(&x) else { break };
            let norm = y.norm();
            if !norm.is_finite() || norm == 0.0 {
                break;
            }
            x = y / C64::new(norm, 0.0);
        }
        out.push((lam, x));
    }
    Ok(out)
}

fn describe(asm: &Assembled, lambda: C64, mut shape: Vec<C64>) -> Mode {
    normalise(&mut shape);
    let wn = lambda.norm();
    let zeta = if wn > 0.0 { -lambda.re / wn } else { 0.0 };
    let log_dec = if zeta.abs() < 1.0 { 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt() } else { f64::INFINITY };
    let nodes = shape.len() / DOF_PER_NODE;

    // Whirl from the orbit of each node that moves: x ẏ − y ẋ ∝ −|u||v| sin(arg v − arg u).
    let orbit: Vec<f64> =
        (0..nodes).map(|i| (shape[i * 4 + U].norm_sqr() + shape[i * 4 + V].norm_sqr()).sqrt()).collect();
    let biggest = orbit.iter().copied().fold(0.0, f64::max);
    let (mut fwd, mut bwd) = (0, 0);
    for i in 0..nodes {
        if orbit[i] < MOVING_NODE_FRACTION * biggest {
            continue;
        }
        let (u, v) = (shape[i * 4 + U], shape[i * 4 + V]);
        let mut d = v.arg() - u.arg();
        while d > PI {
            d -= 2.0 * PI;
        }
        while d <= -PI {
            d += 2.0 * PI;
        }
        // ROSS's rule: 0 < d < π is backward, anything else forward.
        if d > 0.0 && d < PI {
            bwd += 1;
        } else {
            fwd += 1;
        }
    }
    let whirl = match (fwd, bwd) {
        (_, 0) => Whirl::Forward,
        (0, _) => Whirl::Backward,
        _ => Whirl::Mixed,
    };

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
        bending_order: 0,
        label: String::new(),
        shape,
    };
    let dir = if frac >= 0.5 { V } else { U };
    mode.bending_order = nodal_points(&mode.deflection(dir)) + 1;
    // Kinetic energy in the disks' tilting (α, β at disk nodes with diametral inertia)
    // against the whole: above one half, the mode is the disks rocking on the shaft.
    let kinetic = |r: usize| -> f64 {
        (0..asm.dof()).map(|c| (mode.shape[r].conj() * mode.shape[c]).re * asm.mass[(r, c)]).sum::<f64>()
    };
    let total: f64 = (0..asm.dof()).map(kinetic).sum();
    let rocking: f64 = asm.disk_nodes.iter().flat_map(|&i| [i * 4 + ALPHA, i * 4 + BETA]).map(|r| {
        mode.shape[r].norm_sqr() * asm.disk_tilt_inertia[r / 4]
    }).sum();
    mode.label = if total > 0.0 && rocking / total > 0.5 {
        format!("{} disk rocking {}", plane.word(), mode.bending_order)
    } else {
        format!("{} bending {}", plane.word(), mode.bending_order)
    };
    mode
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

fn is_zero(m: &DMatrix<f64>) -> bool {
    m.iter().all(|&x| x == 0.0)
}

/// The state matrix [[0, s I], [P / s, Q]] for q'' = P q + Q q', in the state
/// (q, q'/s). The scale s = √‖P‖ keeps both off-diagonal blocks of the same
/// size, so the eigenvalues (unchanged by this similarity) come out accurate even
/// when stiff supports make ‖P‖ huge.
fn state_matrix(p: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    let n = p.nrows();
    let s = p.amax().sqrt().max(1.0);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).copy_from(&(DMatrix::identity(n, n) * s));
    a.view_mut((n, 0), (n, n)).copy_from(&(p / s));
    a.view_mut((n, n), (n, n)).copy_from(q);
    a
}

/// Basis modes above this multiple of the highest wanted frequency are left out of
/// a reduced basis: they barely change the wanted modes, and very stiff supports
/// would otherwise put ω² of 1e16 beside ω² of 1e5 in one matrix.
pub const BASIS_CUTOFF_FACTOR: f64 = 20.0;

/// A model's modal solver: the standstill basis is computed once, and reused
/// at every speed.
pub struct ModalSolver<'a> {
    asm: &'a Assembled,
    basis: StandstillBasis,
}

impl<'a> ModalSolver<'a> {
    pub fn new(asm: &'a Assembled) -> Result<Self, InputErrors> {
        Ok(Self { asm, basis: standstill_basis(asm)? })
    }

    /// Size of a reduced basis: at most `max_modes`, at least `count` + 4 (or all),
    /// and no mode above BASIS_CUTOFF_FACTOR times the count-th elastic mode.
    pub fn basis_size(&self, count: usize, max_modes: usize) -> usize {
        let n = self.basis.omega_sq.len();
        let elastic: Vec<usize> =
            (0..n).filter(|&i| self.basis.omega_sq[i].max(0.0).sqrt() >= RIGID_BODY_RAD_S).collect();
        let top = elastic.get(count.saturating_sub(1)).or(elastic.last()).copied().unwrap_or(n - 1);
        let cutoff = BASIS_CUTOFF_FACTOR * self.basis.omega_sq[top].max(0.0).sqrt();
        let below = (0..n).filter(|&i| self.basis.omega_sq[i].max(0.0).sqrt() <= cutoff).count();
        below.min(max_modes).max((top + 5).min(n)).min(n)
    }

    /// The lowest `count` modes at spin speed `speed_rad_s`.
    pub fn modes(&self, speed_rad_s: f64, count: usize, solver: Solver) -> Result<Vec<Mode>, InputErrors> {
        if !speed_rad_s.is_finite() || speed_rad_s.abs() > 1e5 {
            return Err(InputError::new("speed", format!("spin speed must be finite and at most 1e5 rad/s, got {speed_rad_s}")).into());
        }
        let asm = self.asm;
        let n = asm.dof();
        let count = count.clamp(1, n);
        if speed_rad_s == 0.0 && is_zero(&asm.damping) {
            // Undamped standstill: the symmetric solution is exact.
            let out = self
                .basis
                .omega_sq
                .iter()
                .enumerate()
                .filter(|(_, &w2)| w2.max(0.0).sqrt() >= RIGID_BODY_RAD_S)
                .take(count)
                .map(|(j, &w2)| {
                    let shape: Vec<C64> = self.basis.vectors.column(j).iter().map(|&x| C64::new(x, 0.0)).collect();
                    describe(asm, C64::new(0.0, w2.sqrt()), shape)
                })
                .collect();
            return Ok(out);
        }
        let cg = &asm.damping + &asm.gyroscopic * speed_rad_s;
        let pairs = match solver {
            Solver::Full => {
                let minv = asm.mass.clone().try_inverse().ok_or_else(|| err("the mass matrix is singular"))?;
                let a = state_matrix(&(-&minv * &asm.stiffness), &(-&minv * &cg));
                state_space_modes(&a, count)?
                    .into_iter()
                    .map(|(l, x)| (l, x.rows(0, n).into_owned()))
                    .collect::<Vec<_>>()
            }
            Solver::Reduced(r) => {
                let r = self.basis_size(count, r);
                let phi = self.basis.vectors.columns(0, r);
                let cr = phi.transpose() * &cg * phi;
                let kr = DMatrix::from_diagonal(&DVector::from_fn(r, |i, _| -self.basis.omega_sq[i]));
                let a = state_matrix(&kr, &(-cr));
                let phic: DMatrix<C64> = phi.map(|x| C64::new(x, 0.0));
                state_space_modes(&a, count)?
                    .into_iter()
                    .map(|(l, z)| (l, &phic * z.rows(0, r)))
                    .collect::<Vec<_>>()
            }
        };
        Ok(pairs.into_iter().map(|(l, x)| describe(asm, l, x.iter().copied().collect())).collect())
    }
}

/// Modal assurance criterion |aᴴ b|² / ((aᴴ a)(bᴴ b)) of two shapes.
pub fn mac(a: &[C64], b: &[C64]) -> f64 {
    let ab: C64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let bb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

/// One mode followed across the speeds of a Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellTrack {
    /// The label at the first speed.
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
) -> Result<Vec<CampbellTrack>, InputErrors> {
    if speeds_rad_s.is_empty() || speeds_rad_s.len() > MAX_CAMPBELL_SPEEDS {
        return Err(InputError::new(
            "speeds",
            format!("a Campbell diagram needs 1 to {MAX_CAMPBELL_SPEEDS} speeds, got {}", speeds_rad_s.len()),
        )
        .into());
    }
    let first = solver.modes(speeds_rad_s[0], count, method)?;
    let mut tracks: Vec<CampbellTrack> = first
        .iter()
        .map(|m| CampbellTrack {
            label: m.label.clone(),
            frequencies_hz: vec![m.damped_frequency_hz],
            whirl: vec![m.whirl],
            log_dec: vec![m.log_dec],
            mac: vec![1.0],
        })
        .collect();
    let mut last: Vec<Vec<C64>> = first.into_iter().map(|m| m.shape).collect();
    // A few spare candidates let a mode that crosses the top of the list be found.
    let spare = count + 4;
    for &w in &speeds_rad_s[1..] {
        let cands = solver.modes(w, spare, method)?;
        let mut taken = vec![false; cands.len()];
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (t, shape) in last.iter().enumerate() {
            for (c, m) in cands.iter().enumerate() {
                pairs.push((mac(shape, &m.shape), t, c));
            }
        }
        pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut assigned: Vec<Option<(usize, f64)>> = vec![None; tracks.len()];
        for (score, t, c) in pairs {
            if assigned[t].is_none() && !taken[c] {
                assigned[t] = Some((c, score));
                taken[c] = true;
            }
        }
        for (t, a) in assigned.into_iter().enumerate() {
            let (c, score) = a.ok_or_else(|| err("a mode could not be followed across speeds"))?;
            let m = &cands[c];
            tracks[t].frequencies_hz.push(m.damped_frequency_hz);
            tracks[t].whirl.push(m.whirl);
            tracks[t].log_dec.push(m.log_dec);
            tracks[t].mac.push(score);
            last[t] = m.shape.clone();
        }
    }
    Ok(tracks)
}
