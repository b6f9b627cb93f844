//! The wheelsets standing on the track: a coupled modal analysis (paper, section 5,
//! Table 3).
//!
//! Coordinates: every wheelset's own DOFs (its rotor model, or its four rigid-body
//! motions when the wheelset is rigid), then each rail's modes on its fasteners
//! below the track's cutoff (component mode synthesis: the rails' own matrices are
//! diagonal in them). At each wheel a vertical contact spring joins the wheel's
//! vertical motion to the rail's at the contact point (on the rail head, off the
//! rail's centre line by half the difference of the rail-centre and rolling-circle
//! distances, so the wheel's load also twists the rail), and an optional lateral
//! spring joins the wheel's contact point, which moves axially by −R α as the wheel
//! tilts, to the rail head's lateral motion v − h φ. A rigid track keeps the
//! wheelsets only, the contact springs then to ground: the wheelset's own model.
//!
//! The mass matrix is block diagonal between wheelsets and rails, so a mode's
//! kinetic energy splits exactly between them ([`CoupledMode::wheelset_energy_fraction`]).

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::{Rail, RailModes, TrackModel, LAT, RAIL_DOF, TWIST, VERT};
use crate::error::{Error, Errors};
use crate::rotor::modal::{self, ModalSolver, Solver, StandstillBasis};
use crate::rotor::{assemble, Assembled, RotorModel, ALPHA, BETA, DOF_PER_NODE, U, V};

type C64 = Complex<f64>;

/// Which parts are flexible (the columns of the paper's Table 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Case {
    /// Flexible wheelsets on the flexible track.
    #[default]
    Flexible,
    /// Flexible wheelsets, the rails held still (the contact springs to ground).
    RigidTrack,
    /// The wheelsets move as rigid bodies on the flexible track.
    RigidWheelset,
}

/// How the wheels turn.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rotation {
    /// Wheel spin, rad/s (gyroscopic coupling of the wheelsets).
    pub spin_rad_s: f64,
    /// When rolling: the creep law's linear part G a b C11 / v as a damper on each
    /// wheel's longitudinal motion, N·s/m (0 for spin alone, as the paper's
    /// rotating modal analysis).
    pub contact_damping_n_s_per_m: f64,
}

/// One coupled mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoupledMode {
    /// Undamped natural frequency |λ| / 2π, Hz.
    pub frequency_hz: f64,
    pub damped_frequency_hz: f64,
    pub damping_ratio: f64,
    /// Shares of the kinetic energy in the wheelsets and in the rails (sum 1).
    pub wheelset_energy_fraction: f64,
    pub track_energy_fraction: f64,
    /// Named parts holding at least [`PART_SHARE`] of the kinetic energy, largest first.
    pub parts: Vec<ModePart>,
    /// "wheelset 1 vertical bending 3 + rail lateral bending 8"; unique in a solve.
    pub label: String,
    /// Shapes for drawing, phase-aligned with the largest motion.
    #[serde(skip)]
    pub shape: CoupledShape,
}

/// A named part of a coupled mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModePart {
    /// "wheelset 1", "wheelsets 1 and 2", "left rail", "rails".
    pub body: String,
    /// The part's own mode: "vertical bending 3", "rail lateral bending 8".
    pub mode: String,
    /// Its share of the coupled mode's kinetic energy.
    pub energy_fraction: f64,
}

/// Real deflections of a mode along each wheelset's axle and each rail.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CoupledShape {
    /// Per wheelset: (vertical, longitudinal) at its nodes.
    pub wheelsets: Vec<(Vec<f64>, Vec<f64>)>,
    /// Per rail (left, right): (vertical, lateral) at the rail nodes.
    pub rails: Vec<(Vec<f64>, Vec<f64>)>,
}

/// A part below this share of a mode's kinetic energy is not named.
pub const PART_SHARE: f64 = 0.1;
/// A wheelset part is named by its own mode when that mode holds at least this
/// share of the part's kinetic energy; otherwise by the two largest.
pub const OWN_MODE_SHARE: f64 = 0.5;
/// Most coordinates a coupled solve may have.
pub const MAX_COORDINATES: usize = 900;
/// Reduced basis of the damped or rotating solve: the standstill coupled modes up to
/// this multiple of the highest wanted one.
pub const COUPLED_BASIS_FACTOR: f64 = 6.0;

/// The coupled system, assembled once for a track, wheelset model and case.
pub struct Coupled {
    pub case: Case,
    pub mass: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// Fastener and model damping (without the rolling contact's).
    pub damping: DMatrix<f64>,
    /// Per unit spin.
    pub gyroscopic: DMatrix<f64>,
    /// Coordinates of each wheelset's block: first index and its transformation to
    /// the wheelset's DOFs (identity when flexible).
    wheelset_blocks: Vec<(usize, DMatrix<f64>)>,
    /// Coordinates of each rail's modal block: first index, count.
    rail_blocks: Vec<(usize, usize)>,
    /// Longitudinal DOF of every wheel in coupled coordinates' rows (for the creep damper).
    wheel_longitudinal: Vec<DVector<f64>>,
    wheelset_asm: Assembled,
    wheelset_own: Vec<crate::rotor::modal::Mode>,
    rail_modes: RailModes,
    rail: Rail,
}

/// K += c v vᵀ (plain loops: one small function instead of a generic outer product
/// in the page's module).
fn add_outer(k: &mut DMatrix<f64>, v: &DVector<f64>, c: f64) {
    let n = v.len();
    for j in 0..n {
        if v[j] == 0.0 {
            continue;
        }
        for i in 0..n {
            k[(i, j)] += c * v[i] * v[j];
        }
    }
}

/// Copies `small` into `big` at (at, at).
fn put(big: &mut DMatrix<f64>, at: usize, small: &DMatrix<f64>) {
    for j in 0..small.ncols() {
        for i in 0..small.nrows() {
            big[(at + i, at + j)] = small[(i, j)];
        }
    }
}

/// A real matrix times a complex vector, as two real sums.
fn real_times(a: &DMatrix<f64>, z: &DVector<C64>) -> DVector<C64> {
    let mut x = DVector::from_element(a.nrows(), C64::new(0.0, 0.0));
    for (j, zj) in z.iter().enumerate() {
        for i in 0..a.nrows() {
            let p = a[(i, j)];
            x[i].re += p * zj.re;
            x[i].im += p * zj.im;
        }
    }
    x
}

fn err(field: &str, m: String) -> Errors {
    Error::new(field, m).into()
}

/// The four rigid-body motions of a wheelset (vertical, roll, longitudinal, yaw)
/// on its DOFs, about the middle of its axle.
fn rigid_motions(asm: &Assembled) -> DMatrix<f64> {
    let z = &asm.node_positions_m;
    let zc = 0.5 * (z[0] + z[z.len() - 1]);
    let n = asm.dof();
    let mut t = DMatrix::zeros(n, 4);
    for (i, zi) in z.iter().enumerate() {
        let d = zi - zc;
        t[(i * DOF_PER_NODE + V, 0)] = 1.0;
        // α = −dv/dz: a roll α0 has v = −α0 (z − zc), α = α0.
        t[(i * DOF_PER_NODE + V, 1)] = -d;
        t[(i * DOF_PER_NODE + ALPHA, 1)] = 1.0;
        t[(i * DOF_PER_NODE + U, 2)] = 1.0;
        // β = du/dz: a yaw β0 has u = β0 (z − zc), β = β0.
        t[(i * DOF_PER_NODE + U, 3)] = d;
        t[(i * DOF_PER_NODE + BETA, 3)] = 1.0;
    }
    t
}

impl Coupled {
    /// Assembles the wheelsets of `model` on `track` for `case`; `wheel_radius_m`
    /// is the lever of the wheel's tilt at the contact (lateral coupling).
    pub fn new(model: &RotorModel, track: &TrackModel, case: Case, wheel_radius_m: f64) -> Result<Self, Errors> {
        track.validate()?;
        // The one wheel-diameter range of every job ([`crate::limits::DIAMETER_MM`], in mm
        // as people type it); before, this solve had its own, 400–1400 mm.
        crate::limits::DIAMETER_MM.check(crate::limits::DIAMETER_FIELD, 2000.0 * wheel_radius_m)?;
        let (free, found) = crate::rotor::contacts::contacts_of(model)?;
        if found.len() != 2 {
            return Err(err("model", format!("the coupled analysis needs a wheelset with two wheels on track supports, the model has {}", found.len())));
        }
        let own_asm = assemble(model)?;
        // The reduced solver, as the page's wheelset panel uses (at standstill it is the exact
        // symmetric solve; Solver::Full would bring a general inverse into the page's module).
        let wheelset_own = ModalSolver::new(&own_asm)?.modes(0.0, 24, Solver::Reduced(usize::MAX))?;
        let mut asm = assemble(&free)?;
        if model.damps_modes() {
            // The model's own modes on its supports (the matrix takes them undamped).
            asm.damping += crate::rotor::assembly::modal_damping_matrix(&own_asm, &model.modal_damping, model.structural_damping_ratio)?;
        }
        let rail = Rail::new(track)?;
        let rail_modes = rail.modes()?;
        let w_cut = 2.0 * PI * track.rail_mode_cutoff_hz;
        let kept: Vec<usize> = (0..rail_modes.omega_sq.len()).filter(|&j| rail_modes.omega_sq[j] <= w_cut * w_cut).collect();
        let sets = track.wheelsets as usize;
        let t_w = match case {
            Case::RigidWheelset => rigid_motions(&asm),
            _ => DMatrix::identity(asm.dof(), asm.dof()),
        };
        let nw = t_w.ncols();
        let rails_on = case != Case::RigidTrack;
        let nr = if rails_on { kept.len() } else { 0 };
        let total = sets * nw + 2 * nr;
        if total > MAX_COORDINATES {
            return Err(Error::limit("rail_mode_cutoff_hz", format!("the coupled system would have {total} coordinates, at most {MAX_COORDINATES}: lower rail_mode_cutoff_hz")).into());
        }
        let mut m = DMatrix::zeros(total, total);
        let mut k = DMatrix::zeros(total, total);
        let mut c = DMatrix::zeros(total, total);
        let mut g = DMatrix::zeros(total, total);
        let proj = |a: &DMatrix<f64>| t_w.transpose() * a * &t_w;
        let (mw, kw, cw, gw) = (proj(&asm.mass), proj(&asm.stiffness), proj(&asm.damping), proj(&asm.gyroscopic));
        let mut wheelset_blocks = Vec::new();
        for s in 0..sets {
            let at = s * nw;
            put(&mut m, at, &mw);
            put(&mut k, at, &kw);
            put(&mut c, at, &cw);
            put(&mut g, at, &gw);
            wheelset_blocks.push((at, t_w.clone()));
        }
        let mut rail_blocks = Vec::new();
        let phi = DMatrix::from_fn(rail.mass.nrows(), nr, |r, j| rail_modes.vectors[(r, kept[j])]);
        if rails_on {
            let cr = phi.transpose() * &rail.damping * &phi;
            for side in 0..2 {
                let at = sets * nw + side * nr;
                for (j, &mode) in kept.iter().enumerate() {
                    m[(at + j, at + j)] = 1.0;
                    k[(at + j, at + j)] = rail_modes.omega_sq[mode];
                }
                put(&mut c, at, &cr);
                rail_blocks.push((at, nr));
            }
        }
        // The contact point on the rail head: off the centre line towards the track
        // centre by e, above the centroid by h.
        let wheel_z: Vec<f64> = found.iter().map(|f| asm.node_positions_m[f.0]).collect();
        let e = 0.5 * (track.rail_centre_distance_m - (wheel_z[1] - wheel_z[0]).abs());
        let h = track.rail.height_m - track.rail.centroid_height_m;
        let xs = track.wheel_positions_m();
        let mut wheel_longitudinal = Vec::new();
        for s in 0..sets {
            let rail_node = rail.node_at(xs[s]).ok_or_else(|| Errors::numerical("a wheel is not at a rail node"))?;
            for (side, &(node, k_track, _)) in found.iter().enumerate() {
                // The left rail is the one under the model's first wheel; its y (towards
                // the track centre) is the axle's +z, the right rail's is −z.
                let toward_centre = if side == 0 { 1.0 } else { -1.0 };
                let row = |dof: usize| -> DVector<f64> {
                    let mut r = DVector::zeros(total);
                    for j in 0..nw {
                        r[s * nw + j] = t_w[(node * DOF_PER_NODE + dof, j)];
                    }
                    r
                };
                let mut vertical = row(V);
                let mut lateral = row(ALPHA);
                lateral.iter_mut().for_each(|x| *x *= -wheel_radius_m * toward_centre);
                if rails_on {
                    let (at, _) = rail_blocks[side];
                    for j in 0..nr {
                        let p = |d: usize| phi[(rail_node * RAIL_DOF + d, j)];
                        vertical[at + j] -= p(VERT) + e * p(TWIST);
                        lateral[at + j] -= p(LAT) - h * p(TWIST);
                    }
                }
                let kv = track.contact_vertical_stiffness_n_m.unwrap_or(k_track);
                add_outer(&mut k, &vertical, kv);
                if track.contact_lateral_stiffness_n_m > 0.0 {
                    add_outer(&mut k, &lateral, track.contact_lateral_stiffness_n_m);
                }
                wheel_longitudinal.push(row(U));
            }
        }
        Ok(Self { case, mass: m, stiffness: k, damping: c, gyroscopic: g, wheelset_blocks, rail_blocks, wheel_longitudinal, wheelset_asm: asm, wheelset_own, rail_modes, rail })
    }

    pub fn coordinates(&self) -> usize {
        self.mass.nrows()
    }

    /// Rail modes kept per rail (0 on a rigid track).
    pub fn rail_modes_kept(&self) -> usize {
        self.rail_blocks.first().map(|b| b.1).unwrap_or(0)
    }

    /// The rail's own modes (for reports).
    pub fn rail_modes(&self) -> &RailModes {
        &self.rail_modes
    }

    /// The wheelset's own modes, on its track springs (rigid track).
    pub fn wheelset_modes(&self) -> &[crate::rotor::modal::Mode] {
        &self.wheelset_own
    }

    /// Rail node positions, m.
    pub fn rail_nodes_m(&self) -> &[f64] {
        &self.rail.nodes_m
    }

    /// The `count` modes nearest `around_hz` (by undamped frequency), ascending.
    pub fn modes(&self, rotation: &Rotation, around_hz: f64, count: usize) -> Result<Vec<CoupledMode>, Errors> {
        if !(rotation.spin_rad_s.is_finite() && rotation.spin_rad_s.abs() <= 1e4) {
            return Err(err("speed_rad_s", format!("wheel spin must be between −10000 and 10000 rad/s, got {}", rotation.spin_rad_s)));
        }
        if !(around_hz.is_finite() && around_hz > 0.0 && around_hz <= 5000.0) {
            return Err(err("around_hz", format!("the frequency to list modes around must be above 0 and at most 5000 Hz, got {around_hz}")));
        }
        let n = self.coordinates();
        let count = count.clamp(1, n);
        let mut damping = self.damping.clone();
        if rotation.contact_damping_n_s_per_m > 0.0 {
            for r in &self.wheel_longitudinal {
                add_outer(&mut damping, r, rotation.contact_damping_n_s_per_m);
            }
        }
        let StandstillBasis { omega_sq, vectors } = modal::symmetric_modes(&self.mass, &self.stiffness)?;
        let elastic: Vec<usize> = (0..n).filter(|&j| omega_sq[j].max(0.0).sqrt() >= modal::RIGID_BODY_RAD_S).collect();
        let target = 2.0 * PI * around_hz;
        // The count standstill modes nearest the target: their top sets the basis.
        let mut near = elastic.clone();
        crate::sorting::sort_by(&mut near, |&a, &b| (omega_sq[a].sqrt() - target).abs().total_cmp(&(omega_sq[b].sqrt() - target).abs()));
        near.truncate(count);
        let top = near.iter().map(|&j| omega_sq[j].sqrt()).fold(0.0, f64::max);
        let simple = rotation.spin_rad_s == 0.0 && modal::is_zero(&damping);
        let mut pairs: Vec<(C64, DVector<C64>)> = Vec::new();
        if simple {
            for &j in &near {
                pairs.push((C64::new(0.0, omega_sq[j].sqrt()), DVector::from_fn(n, |i, _| C64::new(vectors[(i, j)], 0.0))));
            }
        } else {
            let basis: Vec<usize> = elastic.iter().copied().filter(|&j| omega_sq[j].sqrt() <= COUPLED_BASIS_FACTOR * top).collect();
            let phi = DMatrix::from_fn(n, basis.len(), |r, c| vectors[(r, basis[c])]);
            let w2: Vec<f64> = basis.iter().map(|&j| omega_sq[j]).collect();
            let gr = phi.transpose() * &self.gyroscopic * &phi * rotation.spin_rad_s;
            let (ev, zs): (Vec<C64>, Vec<DVector<C64>>) = if modal::is_zero(&damping) {
                modal::skew_eigenvalues(&w2, &gr, basis.len())?
            } else {
                let cr = phi.transpose() * &damping * &phi + &gr;
                let kr = DMatrix::from_diagonal(&DVector::from_vec(w2.clone()));
                let ev = modal::state_eigenvalues(&modal::state_matrix(&(-&kr), &(-&cr)), basis.len())?;
                let mr = DMatrix::identity(basis.len(), basis.len());
                let zs = ev.iter().map(|&l| modal::pencil_vector(&mr, &cr, &kr, l)).collect();
                (ev, zs)
            };
            let mut all: Vec<(C64, DVector<C64>)> =
                ev.into_iter().zip(zs).map(|(l, z)| (l, real_times(&phi, &z))).collect();
            crate::sorting::sort_by(&mut all, |a, b| (a.0.norm() - target).abs().total_cmp(&(b.0.norm() - target).abs()));
            all.truncate(count);
            pairs = all;
        }
        crate::sorting::sort_by(&mut pairs, |a, b| a.0.norm().total_cmp(&b.0.norm()));
        let mut modes: Vec<CoupledMode> = pairs.into_iter().map(|(l, x)| self.describe(l, x)).collect();
        // Unique labels: a repeated composition gets its rank, " (2)", " (3)" …
        let mut seen: Vec<(String, u32)> = Vec::new();
        for m in &mut modes {
            match seen.iter_mut().find(|(l, _)| *l == m.label) {
                Some((_, r)) => {
                    *r += 1;
                    m.label = format!("{} ({})", m.label, r);
                }
                None => seen.push((m.label.clone(), 1)),
            }
        }
        Ok(modes)
    }

    fn describe(&self, lambda: C64, mut x: DVector<C64>) -> CoupledMode {
        let wn = lambda.norm();
        let zeta = if wn > 0.0 { -lambda.re / wn + 0.0 } else { 0.0 };
        // Phase-align with the largest coordinate.
        let big = x.iter().fold(C64::new(0.0, 0.0), |a, &z| if z.norm() > a.norm() { z } else { a });
        if big.norm() > 0.0 {
            let s = big.conj() / big.norm();
            x.iter_mut().for_each(|z| *z *= s);
        }
        // Kinetic energy xᴴ M x per block (M is block diagonal).
        let block_energy = |at: usize, len: usize| -> f64 {
            let mut e = 0.0;
            for i in at..at + len {
                for j in at..at + len {
                    e += (x[i].conj() * x[j]).re * self.mass[(i, j)];
                }
            }
            e.max(0.0)
        };
        let ws: Vec<f64> = self.wheelset_blocks.iter().map(|(at, t)| block_energy(*at, t.ncols())).collect();
        let rs: Vec<f64> = self.rail_blocks.iter().map(|&(at, len)| block_energy(at, len)).collect();
        let total = ws.iter().sum::<f64>() + rs.iter().sum::<f64>();
        let total = if total > 0.0 { total } else { 1.0 };
        let mut parts: Vec<ModePart> = Vec::new();
        // Wheelsets: each part's physical shape projected on the wheelset's own modes.
        let own: Vec<Option<String>> = self
            .wheelset_blocks
            .iter()
            .map(|(at, t)| {
                let q = DVector::from_fn(t.ncols(), |i, _| x[at + i]);
                let u = real_times(t, &q);
                self.own_wheelset_mode(&u)
            })
            .collect();
        let mut used = vec![false; ws.len()];
        for s in 0..ws.len() {
            if used[s] || ws[s] / total < PART_SHARE {
                continue;
            }
            let mut bodies = vec![s];
            for t in s + 1..ws.len() {
                if !used[t] && ws[t] / total >= PART_SHARE && own[t] == own[s] {
                    bodies.push(t);
                }
            }
            for &b in &bodies {
                used[b] = true;
            }
            let body = if bodies.len() == 1 {
                if ws.len() == 1 { "wheelset".to_string() } else { format!("wheelset {}", s + 1) }
            } else {
                "wheelsets 1 and 2".to_string()
            };
            let mode = own[s].clone().unwrap_or_else(|| if self.case == Case::RigidWheelset { "rigid".into() } else { "mixed".into() });
            parts.push(ModePart { body, mode, energy_fraction: bodies.iter().map(|&b| ws[b]).sum::<f64>() / total });
        }
        // Rails: their coordinates are the rail's own modes; the one with the most energy names each.
        let top_rail = |side: usize| -> Option<usize> {
            let (at, len) = self.rail_blocks[side];
            (0..len).max_by(|&a, &b| x[at + a].norm_sqr().total_cmp(&x[at + b].norm_sqr()))
        };
        let rail_names: Vec<Option<String>> = (0..rs.len()).map(|side| top_rail(side).map(|j| self.rail_modes.label(j))).collect();
        if rs.len() == 2 && rs.iter().all(|&e| e / total >= PART_SHARE) && rail_names[0] == rail_names[1] {
            parts.push(ModePart { body: "rails".into(), mode: rail_names[0].clone().unwrap_or_default(), energy_fraction: (rs[0] + rs[1]) / total });
        } else {
            for (side, &e) in rs.iter().enumerate() {
                if e / total >= PART_SHARE {
                    let body = if side == 0 { "left rail" } else { "right rail" };
                    parts.push(ModePart { body: body.into(), mode: rail_names[side].clone().unwrap_or_default(), energy_fraction: e / total });
                }
            }
        }
        crate::sorting::sort_by(&mut parts, |a, b| b.energy_fraction.total_cmp(&a.energy_fraction));
        let label = parts
            .iter()
            .map(|p| if p.mode.starts_with("rail ") { p.mode.replacen("rail", &p.body, 1) } else { format!("{} {}", p.body, p.mode) })
            .collect::<Vec<_>>()
            .join(" + ");
        let wf = ws.iter().sum::<f64>() / total;
        let shape = self.shape(&x);
        CoupledMode {
            frequency_hz: wn / (2.0 * PI),
            damped_frequency_hz: lambda.im / (2.0 * PI),
            damping_ratio: zeta,
            wheelset_energy_fraction: wf,
            track_energy_fraction: 1.0 - wf,
            parts,
            label,
            shape,
        }
    }

    /// The wheelset's own mode holding most of a wheelset motion's kinetic energy
    /// (mass-weighted projection on its modes on the track springs).
    fn own_wheelset_mode(&self, u: &DVector<C64>) -> Option<String> {
        let m = &self.wheelset_asm.mass;
        let um = real_times(m, u);
        let total: f64 = u.iter().zip(um.iter()).map(|(a, b)| (a.conj() * b).re).sum();
        if !(total > 0.0) {
            return None;
        }
        let mut shares: Vec<(f64, &str)> = self
            .wheelset_own
            .iter()
            .map(|mode| {
                // Own shapes are real at standstill; normalise by φᵀ M φ.
                let phi: Vec<f64> = mode.shape.iter().map(|z| z.re).collect();
                let mut pm = C64::new(0.0, 0.0);
                let mut pmp = 0.0;
                for i in 0..phi.len() {
                    let mut row = 0.0;
                    for j in 0..phi.len() {
                        row += m[(i, j)] * phi[j];
                    }
                    pm += u[i] * row;
                    pmp += phi[i] * row;
                }
                (pm.norm_sqr() / (pmp * total), mode.label.as_str())
            })
            .collect();
        crate::sorting::sort_by(&mut shares, |a, b| b.0.total_cmp(&a.0));
        let (first, second) = (shares.first()?, shares.get(1));
        if first.0 >= OWN_MODE_SHARE {
            Some(first.1.to_string())
        } else {
            second.map(|s| format!("{} / {}", first.1, s.1)).or(Some(first.1.to_string()))
        }
    }

    fn shape(&self, x: &DVector<C64>) -> CoupledShape {
        let mut out = CoupledShape::default();
        for (at, t) in &self.wheelset_blocks {
            let q = DVector::from_fn(t.ncols(), |i, _| x[at + i].re);
            let u = t * q;
            let nodes = u.len() / DOF_PER_NODE;
            out.wheelsets.push(((0..nodes).map(|i| u[i * DOF_PER_NODE + V]).collect(), (0..nodes).map(|i| u[i * DOF_PER_NODE + U]).collect()));
        }
        for &(at, len) in &self.rail_blocks {
            let nodes = self.rail.nodes_m.len();
            let mut vert = vec![0.0; nodes];
            let mut lat = vec![0.0; nodes];
            for j in 0..len {
                let q = x[at + j].re;
                for i in 0..nodes {
                    vert[i] += self.rail_modes.vectors[(i * RAIL_DOF + VERT, j)] * q;
                    lat[i] += self.rail_modes.vectors[(i * RAIL_DOF + LAT, j)] * q;
                }
            }
            out.rails.push((vert, lat));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::wheelset::WheelsetParameters;

    /// Each column of `rigid_motions` moves the wheelset as a rigid body (bounce, roll,
    /// lateral, yaw): the beam's elastic forces K t vanish for the model without supports.
    #[test]
    fn the_rigid_motions_strain_nothing() {
        let mut m = WheelsetParameters::default().model();
        m.supports.clear();
        let asm = assemble(&m).unwrap();
        let t = rigid_motions(&asm);
        let k = &asm.stiffness;
        for c in 0..4 {
            let col = t.column(c);
            let f = k * col;
            assert!(col.norm() > 1.0, "column {c} is empty");
            assert!(f.norm() < 1e-6 * k.norm() * col.norm(), "column {c}: |K t| = {:e}", f.norm());
        }
        // Bounce and lateral are unit translations; roll and yaw unit rotations.
        assert!((t[(V, 0)] - 1.0).abs() < 1e-15 && (t[(ALPHA, 1)] - 1.0).abs() < 1e-15);
        assert!((t[(U, 2)] - 1.0).abs() < 1e-15 && (t[(BETA, 3)] - 1.0).abs() < 1e-15);
    }
}
