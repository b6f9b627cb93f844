//! A mode from its shape: whirl, plane by energy, family, nodal points, numbering.

use super::*;

/// What a Campbell diagram needs of a mode at every speed: its eigenvalue, its
/// whirl and its normalised shape (for the MAC). The rest of [`Mode`] (plane,
/// family, order, name) is only needed where a track starts.
pub(super) struct Motion {
    pub(super) lambda: C64,
    pub(super) whirl: Whirl,
    pub(super) shape: Vec<C64>,
}

impl Motion {
    pub(super) fn new(lambda: C64, mut shape: Vec<C64>) -> Self {
        normalise(&mut shape);
        let whirl = whirl(&shape);
        Self { lambda, whirl, shape }
    }

    pub(super) fn damped_frequency_hz(&self) -> f64 {
        self.lambda.im / (2.0 * PI)
    }

    /// Damping ratio and logarithmic decrement 2π ζ / √(1 − ζ²).
    pub(super) fn damping(&self) -> (f64, f64) {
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
pub(super) fn whirl(shape: &[C64]) -> Whirl {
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

pub(super) fn describe(asm: &Assembled, motion: Motion) -> Mode {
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
pub(super) fn number_by_rank(modes: &mut [Mode]) {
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
pub(super) fn into_planes(asm: &Assembled, omega_sq: &[f64], shapes: &mut [Vec<C64>]) {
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
