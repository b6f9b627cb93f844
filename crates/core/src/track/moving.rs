//! The rails a wheel–track run rolls along: each rail of the track closed on itself
//! over a whole number of sleeper spacings (a ring, so a run of any length stays on
//! it and every span is like every other), vertical bending only, in its modes on
//! the fasteners. A wheel at x loads the rail's modes through their shapes at x, so
//! the track under a rolling wheel stiffens over each sleeper and softens between
//! them: the sleeper-passing frequency v / s.
//!
//! Each rail mode is integrated on its own (the modes are uncoupled but for the
//! fasteners' damping, of which the diagonal is kept) by the same average-acceleration
//! rule as the wheelset, with its frequency prewarped likewise. The contact force
//! couples them to the wheelset one step late, as the run treats its other contact
//! corrections (docs/track.md, "The transient on the flexible track").

use nalgebra::DMatrix;

use super::TrackModel;
use crate::error::{Error, Errors};
use crate::rotor::modal::symmetric_modes;
use crate::rotor::shaft::{plane_mass, plane_rotary, plane_stiffness};

/// Spans of the ring when not told: 16 × 625 mm = 10 m, longer than the lowest
/// bending wavelength that matters near the constant frequency (1.9 m vertically at 580 Hz).
pub const DEFAULT_RING_SPANS: usize = 16;
/// Most spans of a ring.
pub const MAX_RING_SPANS: usize = 64;

/// One rail as a ring on its fasteners, in its vertical modes.
#[derive(Debug, Clone)]
pub struct RailRing {
    pub length_m: f64,
    pub spacing_m: f64,
    /// Node positions, m; the ring closes from the last node back to 0.
    pub nodes_m: Vec<f64>,
    /// Kept modes: ω² (rad²/s²), the prewarped ω² the rule integrates, and 2 ζ ω from
    /// the fasteners' damping (the diagonal of Φᵀ C Φ).
    pub omega_sq: Vec<f64>,
    omega_sq_run: Vec<f64>,
    damping: Vec<f64>,
    /// Mass-normalised shapes on the ring's DOFs [w, θ] per node (θ = dw/dx).
    shapes: DMatrix<f64>,
    time_step_s: f64,
}

/// The state of one rail's modes.
#[derive(Debug, Clone, PartialEq)]
pub struct RailState {
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
}


impl RailRing {
    /// The rail of `track` closed over `spans` sleeper spacings, its vertical modes
    /// below the track's cutoff, for a run at `time_step_s`.
    pub fn new(track: &TrackModel, spans: usize, time_step_s: f64) -> Result<Self, Errors> {
        track.validate()?;
        if !(2..=MAX_RING_SPANS).contains(&spans) {
            return Err(Error::new("ring_spans", format!("the rail ring must have between 2 and {MAX_RING_SPANS} spans, got {spans}")).into());
        }
        let s = track.sleeper_spacing_m;
        let length = spans as f64 * s;
        let half = 0.5 * track.fastener.width_m;
        // Sleepers at (k + ½) s: the run starts mid-span.
        let mut breaks = vec![0.0, length];
        for k in 0..spans {
            let x = (k as f64 + 0.5) * s;
            breaks.extend([x - half, x, x + half]);
        }
        crate::sorting::sort_by(&mut breaks, |a, b| a.total_cmp(b));
        breaks.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let mut nodes = vec![0.0];
        for w in breaks.windows(2) {
            let n = ((w[1] - w[0]) / track.element_length_m).ceil().max(1.0) as usize;
            for k in 1..=n {
                nodes.push(w[0] + (w[1] - w[0]) * k as f64 / n as f64);
            }
        }
        // The last node (x = L) is the first: the ring has one node fewer than the list.
        let ring_nodes = nodes.len() - 1;
        let n = 2 * ring_nodes;
        let r = &track.rail;
        let (e, g, rho) = (r.youngs_modulus_pa, r.shear_modulus_pa(), r.density_kg_m3());
        let i = r.second_moment_vertical_m4;
        let kf = track.fastener.vertical_stiffness_n_m / track.fastener.width_m;
        let cf = track.fastener.vertical_damping_n_s_m / track.fastener.width_m;
        let mut m = DMatrix::zeros(n, n);
        let mut k = DMatrix::zeros(n, n);
        let mut c = DMatrix::zeros(n, n);
        for el in 0..ring_nodes {
            let l = nodes[el + 1] - nodes[el];
            let phi = 12.0 * e * i / (r.shear_coefficient_vertical * g * r.area_m2 * l * l);
            let ke = plane_stiffness(e * i, phi, l);
            let me = plane_mass(rho * r.area_m2 * l, phi, l) + plane_rotary(rho * i, phi, l);
            let b = (el + 1) % ring_nodes;
            let idx = [2 * el, 2 * el + 1, 2 * b, 2 * b + 1];
            let mid = 0.5 * (nodes[el] + nodes[el + 1]);
            let under = (0..spans).any(|kk| (mid - (kk as f64 + 0.5) * s).abs() < half);
            // The fastener's foundation over this element (the straight rail's own matrix).
            let gram = if under { super::hermite_gram(l) } else { nalgebra::SMatrix::<f64, 4, 4>::zeros() };
            for a in 0..4 {
                for bb in 0..4 {
                    k[(idx[a], idx[bb])] += ke[(a, bb)] + kf * gram[(a, bb)];
                    m[(idx[a], idx[bb])] += me[(a, bb)];
                    c[(idx[a], idx[bb])] += cf * gram[(a, bb)];
                }
            }
        }
        let basis = symmetric_modes(&m, &k)?;
        let w_cut = 2.0 * std::f64::consts::PI * track.rail_mode_cutoff_hz;
        let keep: Vec<usize> = (0..basis.omega_sq.len()).filter(|&j| basis.omega_sq[j] <= w_cut * w_cut).collect();
        let shapes = basis.vectors.select_columns(&keep);
        let omega_sq: Vec<f64> = keep.iter().map(|&j| basis.omega_sq[j]).collect();
        let cr = shapes.transpose() * &c * &shapes;
        let damping = (0..keep.len()).map(|j| cr[(j, j)]).collect();
        let dt = time_step_s;
        // Prewarped as the wheelset's stiffness is (newmark::prewarped_stiffness).
        let omega_sq_run = omega_sq
            .iter()
            .map(|&w2: &f64| {
                let w = w2.max(0.0).sqrt();
                if w * dt < 2.0 { (2.0 / dt * (0.5 * w * dt).tan()).powi(2) } else { w2 }
            })
            .collect();
        Ok(Self { length_m: length, spacing_m: s, nodes_m: nodes[..ring_nodes].to_vec(), omega_sq, omega_sq_run, damping, shapes, time_step_s: dt })
    }

    pub fn modes(&self) -> usize {
        self.omega_sq.len()
    }

    /// Each mode's vertical displacement at `x_m` along the ring (any x: taken modulo
    /// the ring's length), by the elements' Hermite interpolation.
    pub fn shape_at(&self, x_m: f64, out: &mut [f64]) {
        let x = x_m.rem_euclid(self.length_m);
        let nn = self.nodes_m.len();
        // The element holding x (the nodes ascend; the last element closes the ring).
        let el = match self.nodes_m.binary_search_by(|p| p.total_cmp(&x)) {
            Ok(i) => i.min(nn - 1),
            Err(i) => i - 1,
        };
        let (xa, xb) = (self.nodes_m[el], if el + 1 < nn { self.nodes_m[el + 1] } else { self.length_m });
        let l = xb - xa;
        let h = super::hermite(((x - xa) / l).clamp(0.0, 1.0), l);
        let b = (el + 1) % nn;
        for (j, o) in out.iter_mut().enumerate() {
            *o = h[0] * self.shapes[(2 * el, j)] + h[1] * self.shapes[(2 * el + 1, j)] + h[2] * self.shapes[(2 * b, j)] + h[3] * self.shapes[(2 * b + 1, j)];
        }
    }

    /// The rail's static deflection under a downward force `f_n` at `x_m`, m (up positive),
    /// from its kept modes.
    pub fn static_deflection_m(&self, x_m: f64, f_n: f64) -> f64 {
        let mut p = vec![0.0; self.modes()];
        self.shape_at(x_m, &mut p);
        -f_n * p.iter().zip(&self.omega_sq).map(|(a, w2)| a * a / w2).sum::<f64>()
    }

    /// The rail at rest under a downward force `f_n` at `x_m`.
    pub fn static_state(&self, x_m: f64, f_n: f64) -> RailState {
        let mut p = vec![0.0; self.modes()];
        self.shape_at(x_m, &mut p);
        let q = p.iter().zip(&self.omega_sq_run).map(|(a, w2)| -f_n * a / w2).collect();
        RailState { q, v: vec![0.0; self.modes()], a: vec![0.0; self.modes()] }
    }

    /// The rail's vertical displacement at `x_m` in `state`, m.
    pub fn displacement_m(&self, state: &RailState, shape: &[f64]) -> f64 {
        state.q.iter().zip(shape).map(|(q, p)| q * p).sum()
    }

    /// Advances `state` one step under a downward force `f_n` acting where the modes
    /// have `shape` (average acceleration, each mode on its own).
    pub fn step(&self, state: &mut RailState, shape: &[f64], f_n: f64) {
        let dt = self.time_step_s;
        for j in 0..self.modes() {
            let (k, c) = (self.omega_sq_run[j], self.damping[j]);
            let (q, v, a) = (state.q[j], state.v[j], state.a[j]);
            let f = -f_n * shape[j];
            let a_new = (f - c * (v + 0.5 * dt * a) - k * (q + dt * v + 0.25 * dt * dt * a)) / (1.0 + 0.5 * c * dt + 0.25 * k * dt * dt);
            state.v[j] = v + 0.5 * dt * (a + a_new);
            state.q[j] = q + dt * v + 0.25 * dt * dt * (a + a_new);
            state.a[j] = a_new;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn between_nodes_the_shapes_are_the_finer_rings_at_its_nodes() {
        // A second method for the interpolation: the static flexibility Σ φ_k(x)² / ω_k² at
        // the 0.05 m ring's nodes that lie inside the 0.1 m ring's elements (there by its
        // Hermite interpolation), against the 0.05 m ring at those nodes, every mode kept.
        // Achieved: 4.5e-3 (the two meshes' own difference).
        let mut t = TrackModel::for_runs();
        t.rail_mode_cutoff_hz = 50000.0;
        t.element_length_m = 0.1;
        let coarse = RailRing::new(&t, 4, 2e-5).unwrap();
        t.element_length_m = 0.05;
        let fine = RailRing::new(&t, 4, 2e-5).unwrap();
        let inside: Vec<f64> = fine.nodes_m.iter().copied().filter(|x| coarse.nodes_m.iter().all(|n| (n - x).abs() > 1e-3)).collect();
        assert!(inside.len() > 20, "{}", inside.len());
        let mut worst = 0.0f64;
        for x in inside {
            let (a, b) = (coarse.static_deflection_m(x, 1.0), fine.static_deflection_m(x, 1.0));
            worst = worst.max((a - b).abs() / b.abs());
        }
        eprintln!("interpolated static flexibility against the finer ring: {worst:.1e}");
        assert!(worst < 6e-3, "{worst}");
    }

    #[test]
    fn the_interpolated_shapes_are_smooth_across_nodes_and_around_the_ring() {
        // Hermite interpolation is C¹: at every node (and where the ring closes, x = L ≡ 0)
        // the slopes from either side agree, and they equal the mode's nodal slope. A slope
        // term of the wrong sign breaks both (2.0 of the largest slope). Achieved 1.1e-4 of the
        // largest slope (finite differences of 1 µm).
        let t = TrackModel::for_runs();
        let ring = RailRing::new(&t, 4, 2e-5).unwrap();
        let m = ring.modes();
        let at = |x: f64| {
            let mut p = vec![0.0; m];
            ring.shape_at(x, &mut p);
            p
        };
        let d = 1e-6;
        let top = (0..m).map(|j| (0..ring.nodes_m.len()).map(|i| ring.shapes[(2 * i + 1, j)].abs()).fold(0.0, f64::max)).collect::<Vec<_>>();
        let mut worst = 0.0f64;
        for (i, &x) in ring.nodes_m.iter().enumerate() {
            let (l, c, r) = (at(x - d), at(x), at(x + d));
            for j in 0..m {
                let (sl, sr) = ((c[j] - l[j]) / d, (r[j] - c[j]) / d);
                let nodal = ring.shapes[(2 * i + 1, j)];
                worst = worst.max((sl - sr).abs() / top[j]).max((0.5 * (sl + sr) - nodal).abs() / top[j]);
            }
        }
        eprintln!("slope mismatch across nodes: {worst:.1e} of the largest");
        assert!(worst < 1e-3, "{worst}");
    }
}
