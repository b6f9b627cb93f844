//! A support at a node (bearing, track spring): stiffness and damping in each
//! lateral direction, with optional cross-coupled stiffness.

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

pub type Mat4 = SMatrix<f64, 4, 4>;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Support {
    pub node: usize,
    pub stiffness_longitudinal_n_m: f64,
    pub stiffness_vertical_n_m: f64,
    #[serde(default)]
    pub damping_longitudinal_n_s_m: f64,
    #[serde(default)]
    pub damping_vertical_n_s_m: f64,
    /// Force in the longitudinal direction per unit vertical displacement.
    #[serde(default)]
    pub stiffness_longitudinal_vertical_n_m: f64,
    /// Force in the vertical direction per unit longitudinal displacement.
    #[serde(default)]
    pub stiffness_vertical_longitudinal_n_m: f64,
}

impl Support {
    /// Stiffness on [u, v, α, β].
    pub fn stiffness(&self) -> Mat4 {
        let mut k = Mat4::zeros();
        k[(0, 0)] = self.stiffness_longitudinal_n_m;
        k[(1, 1)] = self.stiffness_vertical_n_m;
        k[(0, 1)] = self.stiffness_longitudinal_vertical_n_m;
        k[(1, 0)] = self.stiffness_vertical_longitudinal_n_m;
        k
    }

    /// Damping on [u, v, α, β].
    pub fn damping(&self) -> Mat4 {
        let mut c = Mat4::zeros();
        c[(0, 0)] = self.damping_longitudinal_n_s_m;
        c[(1, 1)] = self.damping_vertical_n_s_m;
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::modal::{Mode, ModalSolver, Solver};
    use crate::rotor::{assemble, Disk, Material, RotorModel, ShaftElement, U, V};

    fn spring(ku: f64, kv: f64, kuv: f64, kvu: f64, cu: f64, cv: f64) -> Support {
        Support {
            node: 0,
            stiffness_longitudinal_n_m: ku,
            stiffness_vertical_n_m: kv,
            damping_longitudinal_n_s_m: cu,
            damping_vertical_n_s_m: cv,
            stiffness_longitudinal_vertical_n_m: kuv,
            stiffness_vertical_longitudinal_n_m: kvu,
        }
    }

    #[test]
    fn cross_stiffness_is_longitudinal_force_per_vertical_displacement() {
        // The restoring force is −K q. A unit vertical displacement must give a
        // longitudinal force −k_uv (the field's doc) and a vertical one −k_v; a
        // unit longitudinal one a vertical force −k_vu. Exact: no arithmetic.
        let s = spring(1.0, 2.0, 3.0, 5.0, 7.0, 11.0);
        let k = s.stiffness();
        let f = -k * nalgebra::Vector4::new(0.0, 1.0, 0.0, 0.0);
        assert_eq!(f, nalgebra::Vector4::new(-3.0, -2.0, 0.0, 0.0));
        let f = -k * nalgebra::Vector4::new(1.0, 0.0, 0.0, 0.0);
        assert_eq!(f, nalgebra::Vector4::new(-1.0, -5.0, 0.0, 0.0));
        // Damping: one coefficient per direction on the diagonal, no cross terms.
        let c = s.damping();
        assert_eq!(c, Mat4::from_diagonal(&nalgebra::Vector4::new(7.0, 11.0, 0.0, 0.0)));
    }

    const DISK_MASS: f64 = 500.0;
    const LENGTH: f64 = 0.1;
    const OD: f64 = 0.2;

    /// A near-rigid body: a 0.1 m long, 0.2 m solid shaft of density 1 kg/m³ (its
    /// bending stiffness 12EI/L³ ≈ 2e11 N/m against supports of ~1e6 N/m) with a
    /// 500 kg disk at each end, on the same support under each end.
    fn rigid_body(s: Support) -> RotorModel {
        let disk = |node| Disk { node, mass_kg: DISK_MASS, polar_inertia_kg_m2: 20.0, diametral_inertia_kg_m2: 10.0, eccentricity_m: 0.0, unbalance_mass_kg: None };
        RotorModel {
            name: "rigid body".into(),
            material: Material { density_kg_m3: 1.0, youngs_modulus_pa: 2.1e11, poisson_ratio: 0.3 },
            shear_deformation: true,
            rotary_inertia: true,
            gyroscopic: true,
            shaft: vec![ShaftElement { length_m: LENGTH, outer_diameter_m: OD, inner_diameter_m: 0.0 }],
            disks: vec![disk(0), disk(1)],
            supports: vec![Support { node: 0, ..s }, Support { node: 1, ..s }],
            proportional_damping: None,
            modal_damping: Vec::new(),
            structural_damping_ratio: 0.0,
            notes: String::new(),
        }
    }

    /// Both disks plus the shaft, ρ π OD²/4 L with ρ = 1.
    fn total_mass() -> f64 {
        2.0 * DISK_MASS + std::f64::consts::PI * OD * OD / 4.0 * LENGTH
    }

    /// The mode whose natural frequency is nearest `hz`.
    fn nearest(modes: &[Mode], hz: f64) -> &Mode {
        modes.iter().min_by(|a, b| (a.frequency_hz - hz).abs().total_cmp(&(b.frequency_hz - hz).abs())).unwrap()
    }

    fn hz(omega_sq: f64) -> f64 {
        omega_sq.sqrt() / (2.0 * std::f64::consts::PI)
    }

    #[test]
    fn cross_coupling_orients_the_static_deflection() {
        // Vertical force F at each end of the rigid body: the translation solves
        // [[2k, 2a], [2b, 2k]] (u, v) = (0, 2F), so u = −a F / (k² − ab) and
        // v = k F / (k² − ab), u / v = −a / k (closed form); swapped fields would
        // give −b / k.
        let (k, a, b) = (1e6, 4e5, 1e5);
        let asm = assemble(&rigid_body(spring(k, k, a, b, 0.0, 0.0))).unwrap();
        let mut f = nalgebra::DVector::zeros(asm.dof());
        let force = 1e3;
        f[V] = force;
        f[4 + V] = force;
        let q = asm.stiffness.clone().lu().solve(&f).unwrap();
        let v_exact = k * force / (k * k - a * b);
        let u_exact = -a * force / (k * k - a * b);
        let mut worst: f64 = 0.0;
        for node in 0..2 {
            worst = worst.max((q[4 * node + U] - u_exact).abs() / u_exact.abs());
            worst = worst.max((q[4 * node + V] - v_exact).abs() / v_exact.abs());
        }
        // Achieved 3.1e-12 (round-off of a solve with a 2e11 N/m shaft beside 1e6 N/m supports).
        assert!(worst < 3e-11, "static deflection off by {worst:e}: {q}");
    }

    #[test]
    fn a_coupled_modes_energy_is_shared_between_the_planes() {
        // k_u ≠ k_v with cross terms: per support [[k_u, a], [b, k_v]] x = μ x has
        // μ = ((k_u + k_v) ± √((k_u − k_v)² + 4ab)) / 2 and x = (a, μ − k_u). The
        // plane's share of the mode's energy (strain + kinetic at the natural
        // frequency, rigid translation: the shaft stores none) is
        // (2 k_v + ω² m)|v|² / ((2 k_u + ω² m)|u|² + (2 k_v + ω² m)|v|²), ω² = 2μ/m.
        let (ku, kv, a, b) = (1e6, 1.5e6, 4e5, 1e5);
        let asm = assemble(&rigid_body(spring(ku, kv, a, b, 0.0, 0.0))).unwrap();
        let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 8, Solver::Full).unwrap();
        let m = total_mass();
        let root = ((ku - kv) * (ku - kv) + 4.0 * a * b).sqrt();
        for mu in [(ku + kv + root) / 2.0, (ku + kv - root) / 2.0] {
            let w2 = 2.0 * mu / m;
            let (u, v) = (a, mu - ku);
            let (eu, ev) = ((2.0 * ku + w2 * m) * u * u, (2.0 * kv + w2 * m) * v * v);
            let frac = ev / (eu + ev);
            let mode = nearest(&modes, hz(w2));
            eprintln!("{}: share {:.15} against {frac:.15}", mode.label, mode.vertical_energy_fraction);
            // Achieved 2.2e-13 (the shaft's 2e11 N/m beside the supports).
            assert!((mode.vertical_energy_fraction - frac).abs() < 2e-12, "{}: {} against {frac}", mode.label, mode.vertical_energy_fraction);
        }
    }

    #[test]
    fn cross_coupling_orients_the_mode_shapes() {
        // k_u = k_v = k with cross terms a (u per v) and b (v per u): the rigid
        // translation's eigenproblem [[k, a], [b, k]] x = μ x (per support, two
        // supports, mass m_total) has μ = k ± √(ab) and u / v = ±√(a/b) = ±2
        // (closed form). Swapped fields would give ±½; the symmetric part of K
        // alone, k ± (a+b)/2 and ±1.
        let (k, a, b) = (1e6, 4e5, 1e5);
        let asm = assemble(&rigid_body(spring(k, k, a, b, 0.0, 0.0))).unwrap();
        let solver = ModalSolver::new(&asm).unwrap();
        let m = total_mass();
        for method in [Solver::Full, Solver::Reduced(usize::MAX)] {
            for speed in [0.0, 10.0] {
                let modes = solver.modes(speed, 8, method).unwrap();
                for (mu, ratio) in [(k + (a * b).sqrt(), (a / b).sqrt()), (k - (a * b).sqrt(), -(a / b).sqrt())] {
                    let f = hz(2.0 * mu / m);
                    let mode = nearest(&modes, f);
                    let err_f = (mode.frequency_hz - f).abs() / f;
                    let r = mode.shape[U] / mode.shape[V];
                    let err_r = (r.re - ratio).abs() / ratio.abs() + r.im.abs();
                    // Achieved 2.3e-12 in frequency, 6.5e-11 in u/v (Reduced; Full 3.4e-12).
                    assert!(err_f < 2e-11, "{method:?} at {speed} rad/s: {} Hz against {f} Hz", mode.frequency_hz);
                    assert!(err_r < 7e-10, "{method:?} at {speed} rad/s: u/v = {r} against {ratio}");
                }
            }
        }
    }

    #[test]
    fn damping_acts_in_its_own_plane() {
        // Vertical dampers only (c at each end), k_u ≠ k_v: the vertical
        // translation has ζ = 2c / (2 √(2 k_v m_total)) (closed form for one
        // degree of freedom), the longitudinal one ζ = 0.
        let (ku, kv, c) = (1e6, 4e6, 2000.0);
        let asm = assemble(&rigid_body(spring(ku, kv, 0.0, 0.0, 0.0, c))).unwrap();
        let solver = ModalSolver::new(&asm).unwrap();
        let m = total_mass();
        let zeta_v = 2.0 * c / (2.0 * (2.0 * kv * m).sqrt());
        for method in [Solver::Full, Solver::Reduced(usize::MAX)] {
            let modes = solver.modes(0.0, 8, method).unwrap();
            let vert = nearest(&modes, hz(2.0 * kv / m));
            let long = nearest(&modes, hz(2.0 * ku / m));
            let err = (vert.damping_ratio - zeta_v).abs() / zeta_v;
            // Achieved 1.1e-12 relative (vertical) and |ζ| 2.1e-14 (longitudinal).
            assert!(err < 1e-11, "{method:?}: vertical ζ {} against {zeta_v}", vert.damping_ratio);
            assert!(long.damping_ratio.abs() < 2e-13, "{method:?}: longitudinal ζ {}", long.damping_ratio);
            // And it moves vertically only (achieved |u|/|v| 4.6e-13).
            assert!(vert.shape[U].norm() < 5e-12 * vert.shape[V].norm(), "{method:?}: {:?}", &vert.shape[..4]);
        }
    }
}
