//! Assembly of the global matrices from the elements that own them.

use nalgebra::{DMatrix, DVector, SMatrix};

use super::{RotorModel, DOF_PER_NODE};
use crate::error::Errors;

/// Global matrices of M q'' + (C + Ω G) q' + K q = F, on 4 DOF per node.
#[derive(Debug, Clone)]
pub struct Assembled {
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    /// Per unit spin speed (rad/s); skew-symmetric.
    pub gyroscopic: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// Axial position of each node, m.
    pub node_positions_m: Vec<f64>,
    /// Nodes carrying a disk, and the diametral inertia of the disks at each node.
    pub disk_nodes: Vec<usize>,
    pub disk_tilt_inertia: Vec<f64>,
}

impl Assembled {
    pub fn dof(&self) -> usize {
        self.mass.nrows()
    }
}

fn add<const N: usize>(global: &mut DMatrix<f64>, first_dof: usize, local: &SMatrix<f64, N, N>) {
    for i in 0..N {
        for j in 0..N {
            global[(first_dof + i, first_dof + j)] += local[(i, j)];
        }
    }
}

/// Validates the model and assembles M, C, G, K.
pub fn assemble(model: &RotorModel) -> Result<Assembled, Errors> {
    model.validate()?;
    let n = model.node_count() * DOF_PER_NODE;
    let fx = model.effects();
    let mat = &model.material;
    let mut m = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    let mut g = DMatrix::zeros(n, n);
    let mut k = DMatrix::zeros(n, n);
    let prop = model.proportional_damping.unwrap_or_default();
    for (i, e) in model.shaft.iter().enumerate() {
        let at = i * DOF_PER_NODE;
        let me = e.mass(mat, fx);
        let ke = e.stiffness(mat, fx);
        add(&mut m, at, &me);
        add(&mut k, at, &ke);
        add(&mut g, at, &e.gyroscopic(mat, fx));
        if prop != Default::default() {
            add(&mut c, at, &(me * prop.mass_coefficient_per_s + ke * prop.stiffness_coefficient_s));
        }
    }
    let mut tilt = vec![0.0; model.node_count()];
    for d in &model.disks {
        tilt[d.node] += d.diametral_inertia_kg_m2;
        let at = d.node * DOF_PER_NODE;
        add(&mut m, at, &d.mass());
        if fx.gyroscopic {
            add(&mut g, at, &d.gyroscopic());
        }
    }
    for s in &model.supports {
        let at = s.node * DOF_PER_NODE;
        add(&mut k, at, &s.stiffness());
        add(&mut c, at, &s.damping());
    }
    let mut disk_nodes: Vec<usize> = model.disks.iter().map(|d| d.node).collect();
    crate::sorting::sort_by(&mut disk_nodes, usize::cmp);
    disk_nodes.dedup();
    let mut asm = Assembled {
        mass: m,
        damping: c,
        gyroscopic: g,
        stiffness: k,
        node_positions_m: model.node_positions_m(),
        disk_nodes,
        disk_tilt_inertia: tilt,
    };
    if model.damps_modes() {
        asm.damping += modal_damping_matrix(&asm, &model.modal_damping, model.structural_damping_ratio)?;
    }
    Ok(asm)
}

/// C of the model's modal damping ([`crate::rotor::model::ModalDamping`]) and its
/// structural damping ratio `structural`: for each of the lowest
/// [`crate::rotor::calibration::MODES_SEARCHED`] modes of the undamped standstill solve of
/// `asm`, M φ (2 ζ ω / φᵀ M φ) φᵀ M with ζ the ratio its name is given, else `structural`.
/// Modes above those stay undamped.
/// The wheel–track run calls it with the model as assembled on its supports, so that
/// its modes are the model's whatever the run then takes out of K.
pub fn modal_damping_matrix(asm: &Assembled, modal: &[crate::rotor::model::ModalDamping], structural: f64) -> Result<DMatrix<f64>, Errors> {
    use crate::rotor::calibration::MODES_SEARCHED;
    use crate::rotor::modal::{ModalSolver, Solver};
    let n = asm.dof();
    let mut c = DMatrix::zeros(n, n);
    if modal.is_empty() && structural == 0.0 {
        return Ok(c);
    }
    let mut undamped = asm.clone();
    undamped.damping.fill(0.0);
    let modes = ModalSolver::new(&undamped)?.modes(0.0, MODES_SEARCHED, Solver::Reduced(usize::MAX))?;
    for (i, d) in modal.iter().enumerate() {
        if !modes.iter().any(|m| m.label == d.mode) {
            let names: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
            return Err(crate::error::Error::new(
                &format!("modal_damping[{i}].mode"),
                format!("modal_damping[{i}].mode: the model has no mode '{}' among its lowest {MODES_SEARCHED}: {}", d.mode, names.join(", ")),
            )
            .into());
        }
    }
    for mode in &modes {
        let zeta = modal.iter().find(|d| d.mode == mode.label).map_or(structural, |d| d.damping_ratio);
        if zeta == 0.0 {
            continue;
        }
        let phi = DVector::from_iterator(n, mode.shape.iter().map(|z| z.re));
        let mphi = &asm.mass * &phi;
        let mu = phi.dot(&mphi);
        if !(mu > 0.0) {
            return Err(Errors::numerical(format!("the mode '{}' has no mass: it cannot be damped", mode.label)));
        }
        let w = 2.0 * std::f64::consts::PI * mode.frequency_hz;
        c += &mphi * mphi.transpose() * (2.0 * zeta * w / mu);
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::model::ProportionalDamping;
    use crate::rotor::{Disk, Material, ShaftElement, Support, ALPHA, BETA, U, V};
    use std::f64::consts::PI;

    const E: f64 = 2.0e11;
    const RHO: f64 = 7800.0;
    /// Two different elements: (length, outer, inner diameter), m.
    const E1: (f64, f64, f64) = (0.3, 0.10, 0.0);
    const E2: (f64, f64, f64) = (0.2, 0.08, 0.02);

    /// Euler–Bernoulli (no shear, no rotary inertia), so the entries have closed forms.
    fn two_elements() -> RotorModel {
        let el = |(l, od, id): (f64, f64, f64)| ShaftElement { length_m: l, outer_diameter_m: od, inner_diameter_m: id };
        let material = Material { density_kg_m3: RHO, youngs_modulus_pa: E, poisson_ratio: 0.3 };
        RotorModel { shear_deformation: false, rotary_inertia: false, ..crate::rotor::model::free_shaft("two elements", material, vec![el(E1), el(E2)]) }
    }

    /// EI and ρA of an element, from π(OD⁴ − ID⁴)/64 and π(OD² − ID²)/4.
    fn ei_rho_a((_, od, id): (f64, f64, f64)) -> (f64, f64) {
        (E * PI * (od.powi(4) - id.powi(4)) / 64.0, RHO * PI * (od * od - id * id) / 4.0)
    }

    fn dof(node: usize, d: usize) -> usize {
        node * DOF_PER_NODE + d
    }

    /// Largest |A − B| outside node `node`'s 4 × 4 block, and that block of A − B.
    fn difference_at(a: &DMatrix<f64>, b: &DMatrix<f64>, node: usize) -> (f64, SMatrix<f64, 4, 4>) {
        let d = a - b;
        let mut outside: f64 = 0.0;
        for i in 0..d.nrows() {
            for j in 0..d.ncols() {
                if i / DOF_PER_NODE != node || j / DOF_PER_NODE != node {
                    outside = outside.max(d[(i, j)].abs());
                }
            }
        }
        (outside, d.fixed_view::<4, 4>(node * DOF_PER_NODE, node * DOF_PER_NODE).into_owned())
    }

    #[test]
    fn sizes_are_four_dof_per_node() {
        let mut m = two_elements();
        for elements in [1, 2, 5] {
            m.shaft = vec![m.shaft[0]; elements];
            let a = assemble(&m).unwrap();
            let n = 4 * (elements + 1);
            for x in [&a.mass, &a.damping, &a.gyroscopic, &a.stiffness] {
                assert_eq!((x.nrows(), x.ncols()), (n, n));
            }
            assert_eq!(a.dof(), n);
            assert_eq!(a.node_positions_m.len(), elements + 1);
            assert!((a.node_positions_m[elements] - elements as f64 * E1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn elements_add_up_at_their_shared_node() {
        // Node 1 is element 1's right end and element 2's left end: its entries are
        // the sums of the two elements' Euler–Bernoulli entries (12EI/L³, 6EI/L²,
        // 4EI/L; consistent mass 156 ρAL/420 and 4 ρAL³/420), node 0 has element 1's
        // alone, and nodes 0 and 2 do not touch.
        let a = assemble(&two_elements()).unwrap();
        let ((l1, ..), (l2, ..)) = (E1, E2);
        let ((ei1, ra1), (ei2, ra2)) = (ei_rho_a(E1), ei_rho_a(E2));
        let (k, m) = (&a.stiffness, &a.mass);
        let checks = [
            (k[(dof(1, U), dof(1, U))], 12.0 * ei1 / l1.powi(3) + 12.0 * ei2 / l2.powi(3)),
            (k[(dof(1, V), dof(1, V))], 12.0 * ei1 / l1.powi(3) + 12.0 * ei2 / l2.powi(3)),
            (k[(dof(1, BETA), dof(1, BETA))], 4.0 * ei1 / l1 + 4.0 * ei2 / l2),
            (k[(dof(1, ALPHA), dof(1, ALPHA))], 4.0 * ei1 / l1 + 4.0 * ei2 / l2),
            // β = du/dz: −6EI/L² from the element on the left, +6EI/L² from the right.
            (k[(dof(1, U), dof(1, BETA))], -6.0 * ei1 / l1.powi(2) + 6.0 * ei2 / l2.powi(2)),
            // α = −dv/dz: the opposite signs.
            (k[(dof(1, V), dof(1, ALPHA))], 6.0 * ei1 / l1.powi(2) - 6.0 * ei2 / l2.powi(2)),
            (k[(dof(0, U), dof(0, U))], 12.0 * ei1 / l1.powi(3)),
            (k[(dof(2, U), dof(2, U))], 12.0 * ei2 / l2.powi(3)),
            (k[(dof(0, U), dof(1, U))], -12.0 * ei1 / l1.powi(3)),
            (k[(dof(1, U), dof(2, U))], -12.0 * ei2 / l2.powi(3)),
            (m[(dof(1, U), dof(1, U))], 156.0 / 420.0 * (ra1 * l1 + ra2 * l2)),
            (m[(dof(1, BETA), dof(1, BETA))], 4.0 / 420.0 * (ra1 * l1.powi(3) + ra2 * l2.powi(3))),
            (m[(dof(0, V), dof(0, V))], 156.0 / 420.0 * ra1 * l1),
        ];
        for (i, (got, want)) in checks.iter().enumerate() {
            // Achieved 1.4e-15 relative at worst (printed once).
            assert!((got - want).abs() / want.abs() < 1.4e-14, "check {i}: {got} against {want}");
        }
        for x in [k, m] {
            for i in 0..4 {
                for j in 0..4 {
                    assert_eq!(x[(dof(0, i), dof(2, j))], 0.0);
                }
            }
        }
        // The planes are not coupled by the shaft.
        assert_eq!(k[(dof(1, U), dof(1, V))], 0.0);
        assert_eq!(m[(dof(1, U), dof(1, V))], 0.0);
    }

    #[test]
    fn a_disk_lands_on_its_node() {
        let bare = two_elements();
        let disk = Disk { node: 1, mass_kg: 30.0, polar_inertia_kg_m2: 0.7, diametral_inertia_kg_m2: 0.4, eccentricity_m: 0.0, unbalance_mass_kg: None };
        let b = assemble(&bare).unwrap();
        let want = SMatrix::<f64, 4, 4>::from_diagonal(&nalgebra::Vector4::new(30.0, 30.0, 0.4, 0.4));
        for node in [1, 2] {
            let a = assemble(&RotorModel { disks: vec![Disk { node, ..disk }], ..bare.clone() }).unwrap();
            let (outside, m) = difference_at(&a.mass, &b.mass, node);
            assert_eq!(outside, 0.0, "a disk's mass outside its node {node}");
            // Achieved 1.2e-16 of the disk's mass (the shaft's entry added and taken off again).
            assert!((m - want).amax() <= 1e-15 * 30.0, "node {node}: {m}");
        }
        // Gyroscopic: G[α, β] = +Ip, G[β, α] = −Ip at the node, nothing else.
        let single = RotorModel { disks: vec![disk], ..bare.clone() };
        let a = assemble(&single).unwrap();
        let (outside, g) = difference_at(&a.gyroscopic, &b.gyroscopic, 1);
        assert_eq!(outside, 0.0);
        let mut want = SMatrix::<f64, 4, 4>::zeros();
        want[(ALPHA, BETA)] = 0.7;
        want[(BETA, ALPHA)] = -0.7;
        assert_eq!(g, want);
        assert_eq!(a.stiffness, b.stiffness);
        assert_eq!((a.disk_nodes.clone(), a.disk_tilt_inertia.clone()), (vec![1], vec![0.0, 0.4, 0.0]));
        // Without the gyroscopic effect, no disk term either.
        let off = assemble(&RotorModel { gyroscopic: false, ..single }).unwrap();
        assert_eq!(off.gyroscopic, DMatrix::zeros(12, 12));
    }

    #[test]
    fn a_support_lands_on_its_node() {
        let bare = two_elements();
        let s = Support {
            node: 2,
            stiffness_longitudinal_n_m: 1e6,
            stiffness_vertical_n_m: 2e6,
            damping_longitudinal_n_s_m: 30.0,
            damping_vertical_n_s_m: 40.0,
            stiffness_longitudinal_vertical_n_m: 5e5,
            stiffness_vertical_longitudinal_n_m: -7e5,
        };
        let (a, b) = (assemble(&RotorModel { supports: vec![s], ..bare.clone() }).unwrap(), assemble(&bare).unwrap());
        let (outside, k) = difference_at(&a.stiffness, &b.stiffness, 2);
        assert_eq!(outside, 0.0);
        #[rustfmt::skip]
        let want = SMatrix::<f64, 4, 4>::from_row_slice(&[
            1e6, 5e5, 0.0, 0.0,
            -7e5, 2e6, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0,
        ]);
        // Achieved 0 (the shaft's u–v entries are zero, its diagonal comes back exactly).
        assert!((k - want).amax() <= 1e-15 * 2e6, "{k}");
        let (outside, c) = difference_at(&a.damping, &b.damping, 2);
        assert_eq!(outside, 0.0);
        assert_eq!(c, SMatrix::<f64, 4, 4>::from_diagonal(&nalgebra::Vector4::new(30.0, 40.0, 0.0, 0.0)));
        assert_eq!(a.mass, b.mass);
    }

    #[test]
    fn proportional_damping_is_alpha_m_plus_beta_k_of_the_shaft() {
        // C = α M_shaft + β K_shaft (Rayleigh damping of the shaft elements, the
        // model file's definition), plus the supports' dampers; the disks' mass and
        // the supports' stiffness take no part.
        let (alpha, beta) = (3.0, 2e-5);
        let shaft_only = assemble(&two_elements()).unwrap();
        let s = Support {
            node: 0,
            stiffness_longitudinal_n_m: 1e7,
            stiffness_vertical_n_m: 1e7,
            damping_longitudinal_n_s_m: 50.0,
            damping_vertical_n_s_m: 60.0,
            stiffness_longitudinal_vertical_n_m: 0.0,
            stiffness_vertical_longitudinal_n_m: 0.0,
        };
        let disk = Disk { node: 1, mass_kg: 30.0, polar_inertia_kg_m2: 0.7, diametral_inertia_kg_m2: 0.4, eccentricity_m: 0.0, unbalance_mass_kg: None };
        let model = RotorModel {
            disks: vec![disk],
            supports: vec![s],
            proportional_damping: Some(ProportionalDamping { mass_coefficient_per_s: alpha, stiffness_coefficient_s: beta }),
            modal_damping: Vec::new(),
            structural_damping_ratio: 0.0,
            ..two_elements()
        };
        let a = assemble(&model).unwrap();
        let mut want = &shaft_only.mass * alpha + &shaft_only.stiffness * beta;
        want[(dof(0, U), dof(0, U))] += 50.0;
        want[(dof(0, V), dof(0, V))] += 60.0;
        let worst = (&a.damping - &want).amax() / want.amax();
        // Achieved 2.7e-18 of the largest entry.
        assert!(worst < 3e-17, "{worst:e}");
    }

    #[test]
    fn modal_damping_damps_its_mode_only() {
        // Closed form: C = M φ (2 ζ ω / φᵀMφ) φᵀ M gives the mode φ the damping ratio ζ
        // (φᵀCφ / φᵀMφ = 2 ζ ω) and every other standstill mode none (M-orthogonal).
        // The default wheelset, ζ = 1 % on "vertical bending 3" (581.6 Hz); the damped
        // solve (Full) reads it back. Achieved 4e-13 on ζ, other modes below 1e-12.
        use crate::rotor::model::ModalDamping;
        use crate::rotor::modal::{ModalSolver, Solver};
        let base = RotorModel { structural_damping_ratio: 0.0, ..crate::rotor::wheelset::WheelsetParameters::default().model() };
        let model = RotorModel { modal_damping: vec![ModalDamping { mode: "vertical bending 3".into(), damping_ratio: 0.01 }], ..base.clone() };
        let asm = assemble(&model).unwrap();
        let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 12, Solver::Full).unwrap();
        let mut worst_other: f64 = 0.0;
        let mut found = false;
        for m in &modes {
            if m.label == "vertical bending 3" {
                found = true;
                assert!((m.damping_ratio - 0.01).abs() < 1e-9, "{}", m.damping_ratio);
                assert!((m.frequency_hz - 581.6).abs() < 0.1, "{}", m.frequency_hz);
            } else {
                worst_other = worst_other.max(m.damping_ratio.abs());
            }
        }
        assert!(found && worst_other < 1e-9, "{worst_other:e}");
        // A name the model does not have, a ratio out of range, a name given twice.
        let named = |mode: &str, z: f64| RotorModel { modal_damping: vec![ModalDamping { mode: mode.into(), damping_ratio: z }], ..base.clone() };
        let e = assemble(&named("vertical bending 30", 0.01)).unwrap_err();
        assert!(e.0[0].field == "modal_damping[0].mode" && e.to_string().contains("no mode 'vertical bending 30'"), "{e}");
        let e = assemble(&named("vertical bending 3", 0.7)).unwrap_err();
        assert_eq!(e.0[0].field, "modal_damping[0].damping_ratio", "{e}");
        let e = assemble(&named("bending", 0.01)).unwrap_err();
        assert!(e.to_string().contains("is not a mode name"), "{e}");
        let twice = RotorModel { modal_damping: vec![ModalDamping { mode: "vertical bending 3".into(), damping_ratio: 0.01 }; 2], ..base.clone() };
        assert!(assemble(&twice).unwrap_err().to_string().contains("given twice"));
    }

    #[test]
    fn the_structural_ratio_damps_each_of_the_lowest_modes_and_a_named_mode_keeps_its_own() {
        // The same closed form: every one of the lowest MODES_SEARCHED standstill modes reads
        // back ζ = 0.5 % in the damped solve, and the mode given its own ratio reads that.
        use crate::rotor::model::{ModalDamping, SOURCED_STRUCTURAL_DAMPING_RATIO as STRUCTURAL_DAMPING_RATIO};
        use crate::rotor::modal::{ModalSolver, Solver};
        let base = RotorModel { structural_damping_ratio: STRUCTURAL_DAMPING_RATIO, ..crate::rotor::wheelset::WheelsetParameters::default().model() };
        let model = RotorModel { modal_damping: vec![ModalDamping { mode: "vertical bending 3".into(), damping_ratio: 0.02 }], ..base.clone() };
        let modes = ModalSolver::new(&assemble(&model).unwrap()).unwrap().modes(0.0, 16, Solver::Full).unwrap();
        assert_eq!(modes.len(), 16);
        for m in &modes {
            let want = if m.label == "vertical bending 3" { 0.02 } else { STRUCTURAL_DAMPING_RATIO };
            assert!((m.damping_ratio - want).abs() < 1e-9, "{}: ζ = {}", m.label, m.damping_ratio);
        }
        let e = assemble(&RotorModel { structural_damping_ratio: -0.1, ..base.clone() }).unwrap_err();
        assert_eq!(e.0[0].field, "structural_damping_ratio", "{e}");
        // 0 is the paper's undamped model: no damping matrix at all.
        let undamped = RotorModel { structural_damping_ratio: 0.0, ..base };
        assert!(!undamped.damps_modes());
        assert!(assemble(&undamped).unwrap().damping.iter().all(|&x| x == 0.0));
    }
}
