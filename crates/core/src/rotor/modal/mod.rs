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

mod campbell;
mod key;
mod reduced;
mod shape;
mod symmetric;

pub use campbell::*;
pub use key::*;
pub use reduced::*;
pub use shape::*;
pub use symmetric::*;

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
