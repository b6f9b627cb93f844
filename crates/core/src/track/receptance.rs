//! The track's vertical point receptance: the rail head's displacement per unit
//! force, w/F (m/N), at a point of the rail, harmonic in time. It is the track's
//! dynamic flexibility seen by a wheel: resonances where the track is easy to move
//! (the rail bouncing on its pads; the pinned–pinned mode, a half wave between
//! sleepers), anti-resonances where it is hard.
//!
//! The rail is the track file's (Timoshenko beam on discrete damped fasteners), made
//! [`RECEPTANCE_LENGTH_M`] long with free ends so that waves die out before they come
//! back (tested: the receptance changes by less than [`END_EFFECT`] from 24 m to 30 m
//! on the damped track). The vertical motion of a rail does not couple with its
//! lateral and twist motion, so only the rail's vertical plane is solved: two
//! unknowns per node, each element joining two nodes, which makes the dynamic
//! stiffness K + iωC − ω²M block tridiagonal. It is solved by block elimination in
//! O(nodes) per frequency (checked against a dense LU of the same matrices).

use nalgebra::{Complex, Matrix2, Vector2};
use serde::{Deserialize, Serialize};

use super::{Rail, RailEnds, TrackModel, WheelPosition, MAX_RAIL_NODES, RAIL_DOF, VERT, VERT_SLOPE};
use crate::error::{Error, Errors};

type C64 = Complex<f64>;

/// Length of the rail the receptance is computed on, m (the longest track file allowed).
pub const RECEPTANCE_LENGTH_M: f64 = 30.0;
/// Most frequencies of one receptance (bounds the work of one job).
pub const MAX_RECEPTANCE_FREQUENCIES: usize = 2000;
/// The relative change of the receptance from a 24 m to a 30 m rail on the damped
/// track at most (tested): what "the ends do not matter" means here.
pub const END_EFFECT: f64 = 0.02;

/// The receptance at one frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReceptancePoint {
    pub frequency_hz: f64,
    /// |w/F|, m/N.
    pub receptance_m_per_n: f64,
    /// The displacement's phase behind the force, rad (0 below the first resonance,
    /// towards −π above it).
    pub phase_rad: f64,
}

/// The vertical blocks of one rail's matrices: node i's 2 × 2 block and its
/// coupling to node i + 1.
struct Blocks {
    diagonal: Vec<[Matrix2<f64>; 3]>,
    upper: Vec<[Matrix2<f64>; 3]>,
}

/// M, C, K of the rail's vertical plane (w, dw/dx per node) as blocks.
fn vertical_blocks(rail: &Rail) -> Blocks {
    let nodes = rail.nodes_m.len();
    let at = |i: usize, a: usize| i * RAIL_DOF + [VERT, VERT_SLOPE][a];
    let mats = [&rail.mass, &rail.damping, &rail.stiffness];
    let block = |i: usize, j: usize| mats.map(|m| Matrix2::from_fn(|a, b| m[(at(i, a), at(j, b))]));
    Blocks { diagonal: (0..nodes).map(|i| block(i, i)).collect(), upper: (0..nodes.saturating_sub(1)).map(|i| block(i, i + 1)).collect() }
}

fn dynamic(b: &[Matrix2<f64>; 3], omega: f64) -> Matrix2<C64> {
    Matrix2::from_fn(|i, j| C64::new(b[2][(i, j)] - omega * omega * b[0][(i, j)], omega * b[1][(i, j)]))
}

/// w at node `at` for a unit vertical force there, by block elimination of the
/// block-tridiagonal dynamic stiffness (symmetric: the lower blocks are the upper
/// ones transposed).
fn solve_blocks(blocks: &Blocks, at: usize, omega: f64) -> Result<C64, Errors> {
    let n = blocks.diagonal.len();
    let singular = || Errors::numerical(format!("the track's dynamic stiffness is singular at {:.1} Hz", omega / std::f64::consts::TAU));
    let upper: Vec<Matrix2<C64>> = blocks.upper.iter().map(|b| dynamic(b, omega)).collect();
    // The inverse of each eliminated diagonal block, kept for the back substitution.
    let mut inverses: Vec<Matrix2<C64>> = Vec::with_capacity(n);
    let mut rhs: Vec<Vector2<C64>> = Vec::with_capacity(n);
    for i in 0..n {
        let mut d = dynamic(&blocks.diagonal[i], omega);
        let mut f = if i == at { Vector2::new(C64::new(1.0, 0.0), C64::new(0.0, 0.0)) } else { Vector2::zeros() };
        if i > 0 {
            let l = upper[i - 1].transpose() * inverses[i - 1];
            d -= l * upper[i - 1];
            f -= l * rhs[i - 1];
        }
        inverses.push(d.try_inverse().ok_or_else(singular)?);
        rhs.push(f);
    }
    let mut u = inverses[n - 1] * rhs[n - 1];
    for i in (at..n - 1).rev() {
        u = inverses[i] * (rhs[i] - upper[i] * u);
    }
    Ok(u[0])
}

/// The rail the receptance is computed on: the track's rail, fasteners and mesh,
/// one wheel position at its middle (mid-span or over a sleeper), free ends,
/// `length_m` long.
pub fn receptance_track(track: &TrackModel, position: WheelPosition, length_m: f64) -> TrackModel {
    TrackModel { length_m, wheelsets: 1, wheel_position: position, rail_ends: RailEnds::Free, ..track.clone() }
}

/// The track's vertical point receptance at `position` for each of `frequencies_hz`
/// (each above 0), on [`receptance_track`] of [`RECEPTANCE_LENGTH_M`].
pub fn vertical_receptance(track: &TrackModel, position: WheelPosition, frequencies_hz: &[f64]) -> Result<Vec<ReceptancePoint>, Errors> {
    // The track file's own checks before its rail is meshed 30 m long.
    track.validate()?;
    let long = receptance_track(track, position, RECEPTANCE_LENGTH_M);
    check_nodes(long.mesh().len(), track.element_length_m)?;
    receptance_on(&long, frequencies_hz)
}

/// The receptance rail's node count against [`MAX_RAIL_NODES`], in words that name
/// the track file's element length (the user's rail is shorter than the one solved).
fn check_nodes(nodes: usize, element_length_m: f64) -> Result<(), Errors> {
    if nodes > MAX_RAIL_NODES {
        return Err(Error::limit(
            "element_length_m",
            format!("the receptance is solved on {RECEPTANCE_LENGTH_M} m of rail, which at element_length_m = {} m has {nodes} nodes, more than {MAX_RAIL_NODES}: use elements of 0.1 m or longer", crate::limits::number_text(element_length_m)),
        )
        .into());
    }
    Ok(())
}

/// The vertical point receptance at the wheel position of `track` as it is.
pub fn receptance_on(track: &TrackModel, frequencies_hz: &[f64]) -> Result<Vec<ReceptancePoint>, Errors> {
    if frequencies_hz.is_empty() || frequencies_hz.len() > MAX_RECEPTANCE_FREQUENCIES {
        return Err(Error::limit("frequencies_hz", format!("give 1 to {MAX_RECEPTANCE_FREQUENCIES} frequencies, got {}", frequencies_hz.len())).into());
    }
    if let Some(f) = frequencies_hz.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        return Err(Error::new("frequencies_hz", format!("every frequency must be above 0 Hz, got {}", crate::limits::number_text(*f))).into());
    }
    let rail = Rail::new(track)?;
    let at = rail.node_at(track.wheel_positions_m()[0]).ok_or_else(|| Errors::numerical("the wheel position is not a node of the rail's mesh"))?;
    let blocks = vertical_blocks(&rail);
    frequencies_hz
        .iter()
        .map(|&f| {
            let w = solve_blocks(&blocks, at, std::f64::consts::TAU * f)?;
            Ok(ReceptancePoint { frequency_hz: f, receptance_m_per_n: w.norm(), phase_rad: w.arg() })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;
    use crate::rotor::shaft::{plane_mass, plane_stiffness};
    use crate::track::hermite_gram;
    use std::f64::consts::TAU;

    /// The dense solve of the same vertical matrices: nalgebra's LU of the complex
    /// dynamic stiffness (the second method the block elimination is checked by).
    fn dense(rail: &Rail, at: usize, omega: f64) -> C64 {
        let idx: Vec<usize> = (0..rail.nodes_m.len()).flat_map(|i| [i * RAIL_DOF + VERT, i * RAIL_DOF + VERT_SLOPE]).collect();
        let n = idx.len();
        let d = DMatrix::from_fn(n, n, |i, j| {
            let (a, b) = (idx[i], idx[j]);
            C64::new(rail.stiffness[(a, b)] - omega * omega * rail.mass[(a, b)], omega * rail.damping[(a, b)])
        });
        let mut f = nalgebra::DVector::zeros(n);
        f[2 * at] = C64::new(1.0, 0.0);
        d.lu().solve(&f).unwrap()[2 * at]
    }

    #[test]
    fn block_elimination_equals_a_dense_solve_of_the_same_track() {
        // The damped paper track, 6 m, over a sleeper and mid-span, through the
        // resonances (rail on pads near 200-300 Hz, pinned–pinned near 1 kHz).
        // Achieved: 1e-12 relative.
        for position in [WheelPosition::MidSpan, WheelPosition::OverSleeper] {
            let t = receptance_track(&TrackModel::for_runs(), position, 6.0);
            let rail = Rail::new(&t).unwrap();
            let at = rail.node_at(t.wheel_positions_m()[0]).unwrap();
            let blocks = vertical_blocks(&rail);
            for f in [10.0, 150.0, 250.0, 580.0, 1000.0, 1100.0, 2500.0] {
                let (a, b) = (solve_blocks(&blocks, at, TAU * f).unwrap(), dense(&rail, at, TAU * f));
                assert!((a - b).norm() / b.norm() < 1e-9, "{position:?} {f} Hz: {a} against {b}");
            }
        }
    }

    #[test]
    fn a_beam_on_a_continuous_foundation_has_the_closed_form_receptance() {
        // Euler–Bernoulli beam on a damped Winkler foundation (the rail's EI and mass,
        // 20 MN/m per 0.625 m, 7.5e4 N·s/m per 0.625 m), 60 m long, force at the
        // middle. Infinite beam: w/F = 1 / (8 EI β³), β⁴ = (k + iωc − mω²)/(4 EI), the
        // root with positive real part (Grassie et al., J. Mech. Eng. Sci. 24 (1982)).
        // The finite model is assembled from the rail's element matrices and solved by
        // the same elimination. Achieved: 1.0e-5 (the mesh: 0.05 m elements).
        let r = crate::track::RailSection::chn60();
        let (ei, m) = (r.youngs_modulus_pa * r.second_moment_vertical_m4, r.mass_per_length_kg_m);
        let (k, c) = (20e6 / 0.625, 7.5e4 / 0.625);
        let (len, el) = (60.0, 0.05);
        let n_el = (len / el) as usize;
        let nodes = n_el + 1;
        let (mut mm, mut cc, mut kk) = (DMatrix::zeros(nodes * RAIL_DOF, nodes * RAIL_DOF), DMatrix::zeros(nodes * RAIL_DOF, nodes * RAIL_DOF), DMatrix::zeros(nodes * RAIL_DOF, nodes * RAIL_DOF));
        let (ke, me, ge) = (plane_stiffness(ei, 0.0, el), plane_mass(m * el, 0.0, el), hermite_gram(el));
        for e in 0..n_el {
            let idx = [e * RAIL_DOF + VERT, e * RAIL_DOF + VERT_SLOPE, (e + 1) * RAIL_DOF + VERT, (e + 1) * RAIL_DOF + VERT_SLOPE];
            for a in 0..4 {
                for b in 0..4 {
                    kk[(idx[a], idx[b])] += ke[(a, b)] + k * ge[(a, b)];
                    mm[(idx[a], idx[b])] += me[(a, b)];
                    cc[(idx[a], idx[b])] += c * ge[(a, b)];
                }
            }
        }
        let rail = Rail { nodes_m: (0..nodes).map(|i| i as f64 * el).collect(), mass: mm, damping: cc, stiffness: kk, free_dofs: vec![] };
        let blocks = vertical_blocks(&rail);
        let mut worst: f64 = 0.0;
        for f in [5.0, 50.0, 100.0, 200.0, 300.0, 500.0, 800.0, 1200.0, 2000.0] {
            let w = TAU * f;
            let s = C64::new(k - m * w * w, w * c);
            let beta = (s / (4.0 * ei)).powf(0.25);
            let closed = 1.0 / (8.0 * ei * beta.powi(3));
            let fe = solve_blocks(&blocks, n_el / 2, w).unwrap();
            let e = (fe - closed).norm() / closed.norm();
            worst = worst.max(e);
            assert!(e < 1e-4, "{f} Hz: {fe} against {closed} ({e:.2e})");
        }
        eprintln!("continuous foundation: worst {worst:.1e}");
    }

    #[test]
    fn the_rail_is_long_enough_that_its_ends_do_not_matter() {
        // The damped paper track at 24 m and at 30 m of rail, both positions, 20 Hz to
        // 3 kHz: the receptance changes by less than END_EFFECT. Achieved: 3.4e-3.
        let f: Vec<f64> = (0..60).map(|i| 20.0 + 50.0 * i as f64).collect();
        let mut worst: f64 = 0.0;
        for position in [WheelPosition::MidSpan, WheelPosition::OverSleeper] {
            let long = vertical_receptance(&TrackModel::for_runs(), position, &f).unwrap();
            let short = receptance_on(&receptance_track(&TrackModel::for_runs(), position, 24.0), &f).unwrap();
            for (a, b) in long.iter().zip(&short) {
                let e = (a.receptance_m_per_n - b.receptance_m_per_n).abs() / a.receptance_m_per_n;
                worst = worst.max(e);
                assert!(e < END_EFFECT, "{position:?} {} Hz: {e:.2e}", a.frequency_hz);
            }
        }
        eprintln!("24 m against 30 m: worst {worst:.1e}");
        assert!(worst > 0.0, "the two lengths gave the same numbers: is the length used?");
    }

    #[test]
    fn the_receptance_is_the_static_flexibility_at_low_frequency_and_passive() {
        // At 0.01 Hz the receptance is the track's static deflection under a unit load,
        // the same as a static solve K w = F (the damping's share is ω c / k ≈ 2e-4, so
        // its effect on the magnitude is 3e-8; achieved 2e-8); the
        // phase of a passive track lies in [−π, 0] at every frequency.
        let t = receptance_track(&TrackModel::for_runs(), WheelPosition::OverSleeper, RECEPTANCE_LENGTH_M);
        let rail = Rail::new(&t).unwrap();
        let at = rail.node_at(t.wheel_positions_m()[0]).unwrap();
        let stat = dense(&rail, at, 0.0).re;
        let low = vertical_receptance(&TrackModel::for_runs(), WheelPosition::OverSleeper, &[0.01]).unwrap()[0];
        assert!((low.receptance_m_per_n - stat).abs() / stat < 1e-6, "{} against {stat}", low.receptance_m_per_n);
        let f: Vec<f64> = (1..=200).map(|i| 15.0 * i as f64).collect();
        for p in vertical_receptance(&TrackModel::for_runs(), WheelPosition::MidSpan, &f).unwrap() {
            assert!(p.phase_rad <= 1e-12 && p.phase_rad >= -std::f64::consts::PI, "{} Hz: {}", p.frequency_hz, p.phase_rad);
        }
    }

    #[test]
    fn bad_frequencies_are_refused_by_name() {
        let t = TrackModel::for_runs();
        let fine = TrackModel { element_length_m: 0.02, ..t.clone() };
        let e = vertical_receptance(&fine, WheelPosition::MidSpan, &[100.0]).unwrap_err();
        assert_eq!(e.0[0].field, "element_length_m");
        assert!(e.0[0].message.contains("30 m of rail"), "{}", e.0[0].message);
        for f in [vec![], vec![0.0], vec![f64::NAN], vec![-5.0], vec![1.0; MAX_RECEPTANCE_FREQUENCIES + 1]] {
            assert_eq!(vertical_receptance(&t, WheelPosition::MidSpan, &f).unwrap_err().0[0].field, "frequencies_hz", "{:?}", &f[..f.len().min(2)]);
        }
    }

    #[test]
    fn the_force_acts_at_the_middle_of_a_free_rail_at_the_position_asked() {
        // Whatever the track file holds (a bogie, clamped ends, the other position), the
        // receptance rail has one force point at its middle, free ends, at the position asked.
        let file = TrackModel { rail_ends: RailEnds::Clamped, wheel_position: WheelPosition::OverSleeper, ..TrackModel::for_runs() };
        assert_eq!(file.wheelsets, 2);
        for position in [WheelPosition::MidSpan, WheelPosition::OverSleeper] {
            let t = receptance_track(&file, position, RECEPTANCE_LENGTH_M);
            assert_eq!((t.wheel_positions_m(), t.rail_ends, t.wheel_position), (vec![15.0], RailEnds::Free, position));
            let on_sleeper = t.sleepers().iter().any(|x| (x - 15.0).abs() < 1e-9);
            assert_eq!(on_sleeper, position == WheelPosition::OverSleeper);
        }
        // Clamped ends 15 m away change nothing measurable; the position does: at the
        // pinned–pinned resonance mid-span moves most.
        let at = |p| vertical_receptance(&file, p, &[1061.5]).unwrap()[0].receptance_m_per_n;
        assert!(at(WheelPosition::MidSpan) > 2.0 * at(WheelPosition::OverSleeper));
        let free = vertical_receptance(&TrackModel::for_runs(), WheelPosition::MidSpan, &[20.0, 1061.5]).unwrap();
        let clamped = vertical_receptance(&file, WheelPosition::MidSpan, &[20.0, 1061.5]).unwrap();
        assert_eq!(free, clamped);
    }

    #[test]
    fn the_bounds_are_inclusive() {
        // MAX_RECEPTANCE_FREQUENCIES frequencies and a 30 m rail of MAX_RAIL_NODES nodes are allowed.
        let t = TrackModel::for_runs();
        let f: Vec<f64> = (1..=MAX_RECEPTANCE_FREQUENCIES).map(|i| i as f64).collect();
        assert_eq!(vertical_receptance(&t, WheelPosition::MidSpan, &f).unwrap().len(), MAX_RECEPTANCE_FREQUENCIES);
        // (No spacing and element length mesh 30 m into exactly MAX_RAIL_NODES: the counts
        // jump by a bay's worth, so the count's check is tested on its own.)
        assert!(check_nodes(MAX_RAIL_NODES, 0.1).is_ok());
        assert_eq!(check_nodes(MAX_RAIL_NODES + 1, 0.1).unwrap_err().0[0].field, "element_length_m");
    }
}
