//! Property tests (proptest) of the physics core: the critical-speed rule, the
//! assembled rotor matrices, energy conservation of the undamped Newmark rule,
//! the order analysis of a pure cosine, and mesh refinement from above
//! (docs/hardening.md). Case counts are kept small so the file runs in well under
//! a minute in the dev profile.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use proptest::prelude::*;
use wheel_polygon_core::critical::critical_speed_m_s;
use wheel_polygon_core::rotor::modal::{ModalSolver, Solver};
use wheel_polygon_core::measured::OrderAnalyser;
use wheel_polygon_core::rotor::model::ProportionalDamping;
use wheel_polygon_core::rotor::{assemble, Disk, Material, RotorModel, ShaftElement, Support};
use wheel_polygon_core::wheel_rail::newmark::{Integrator, Newmark};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Largest |A − Aᵀ| (or |A + Aᵀ| when `skew`) relative to the largest |A|.
fn asymmetry(a: &DMatrix<f64>, skew: bool) -> f64 {
    let sign = if skew { 1.0 } else { -1.0 };
    let big = a.amax();
    if big == 0.0 {
        return 0.0;
    }
    let mut worst: f64 = 0.0;
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            worst = worst.max((a[(i, j)] + sign * a[(j, i)]).abs());
        }
    }
    worst / big
}

fn support(node: usize, kx: f64, ky: f64, cx: f64, cy: f64) -> Support {
    Support {
        node,
        stiffness_longitudinal_n_m: kx,
        stiffness_vertical_n_m: ky,
        damping_longitudinal_n_s_m: cx,
        damping_vertical_n_s_m: cy,
        stiffness_longitudinal_vertical_n_m: 0.0,
        stiffness_vertical_longitudinal_n_m: 0.0,
    }
}

prop_compose! {
    fn material()(density in 1000.0..20000.0f64, e_log in 9.0..12.0f64, nu in 0.0..0.49f64) -> Material {
        Material { density_kg_m3: density, youngs_modulus_pa: 10f64.powf(e_log), poisson_ratio: nu }
    }
}

prop_compose! {
    fn element()(length in 0.02..1.0f64, od in 0.02..0.5f64, bore in 0.0..0.9f64) -> ShaftElement {
        ShaftElement { length_m: length, outer_diameter_m: od, inner_diameter_m: bore * od }
    }
}

/// A random valid rotor: 2–20 elements, up to 4 disks and 4 supports anywhere,
/// random effects and proportional damping. Half the supports have cross-coupled
/// stiffness k_uv = s₁ √(k_u k_v), k_vu = s₂ √(k_u k_v) with s₁, s₂ in [−1, 1]: K is
/// then not symmetric, but each support's symmetric part [[k_u, (k_uv + k_vu)/2],
/// [(k_uv + k_vu)/2, k_v]] stays positive semidefinite, so the symmetric part of K
/// does too.
fn rotor_model() -> impl Strategy<Value = RotorModel> {
    (material(), prop::collection::vec(element(), 2..=20), any::<[bool; 3]>(), prop::option::of((0.0..10.0f64, 0.0..1e-4f64)))
        .prop_flat_map(|(material, shaft, fx, damping)| {
            let nodes = shaft.len() + 1;
            let disk = (0..nodes, 0.0..1000.0f64, 0.0..50.0f64, 0.0..50.0f64).prop_map(|(node, m, ip, id)| Disk {
                node,
                mass_kg: m,
                polar_inertia_kg_m2: ip,
                diametral_inertia_kg_m2: id,
                eccentricity_m: 0.0,
                unbalance_mass_kg: None,
            });
            let cross = prop_oneof![Just((0.0, 0.0)), (-1.0..=1.0f64, -1.0..=1.0f64)];
            let sup = (0..nodes, 0.0..12.0f64, 0.0..12.0f64, 0.0..1e4f64, 0.0..1e4f64, cross).prop_map(
                |(node, kx, ky, cx, cy, (s1, s2))| {
                    let (kx, ky) = (10f64.powf(kx), 10f64.powf(ky));
                    let scale = (kx * ky).sqrt();
                    Support {
                        stiffness_longitudinal_vertical_n_m: s1 * scale,
                        stiffness_vertical_longitudinal_n_m: s2 * scale,
                        ..support(node, kx, ky, cx, cy)
                    }
                },
            );
            (
                Just((material, shaft, fx, damping)),
                prop::collection::vec(disk, 0..=4),
                prop::collection::vec(sup, 0..=4),
            )
        })
        .prop_map(|((material, shaft, fx, damping), disks, supports)| RotorModel {
            name: "property".into(),
            material,
            shear_deformation: fx[0],
            rotary_inertia: fx[1],
            gyroscopic: fx[2],
            shaft,
            disks,
            supports,
            proportional_damping: damping
                .map(|(a, b)| ProportionalDamping { mass_coefficient_per_s: a, stiffness_coefficient_s: b }),
            modal_damping: Vec::new(),
            structural_damping_ratio: 0.0,
            notes: String::new(),
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    /// v_N N / (π D) = f1: the critical speed puts exactly N wear peaks on a turn.
    #[test]
    fn critical_speed_inverts(d in 0.3..=1.5f64, f1 in 10.0..=5000.0f64, n in 1u32..=100) {
        let v = critical_speed_m_s(d, f1, n);
        let back = v * f64::from(n) / (PI * d);
        prop_assert!(rel(back, f1) <= 1e-12, "D {d}, f1 {f1}, N {n}: {back}");
    }

    /// A pure cosine A cos(nθ + φ) on 720 points has amplitude A and phase φ at
    /// order n and nothing at any other order.
    #[test]
    fn cosine_profile_has_one_order(a in 0.01..1000.0f64, n in 1u32..=60, phi in -PI..PI) {
        let points = 720;
        let profile: Vec<f64> =
            (0..points).map(|k| a * (f64::from(n) * 2.0 * PI * k as f64 / points as f64 + phi).cos()).collect();
        let orders = OrderAnalyser::new(points).orders(&profile, 60, 0.0, None);
        prop_assert_eq!(orders.len(), 60);
        for o in &orders {
            if o.order == n {
                prop_assert!(rel(o.amplitude_um, a) <= 1e-9, "order {n}: {} vs {a}", o.amplitude_um);
                let dphi = (o.phase_rad - phi + PI).rem_euclid(2.0 * PI) - PI;
                prop_assert!(dphi.abs() <= 1e-9, "order {n}: phase {} vs {phi}", o.phase_rad);
            } else {
                prop_assert!(o.amplitude_um < 1e-9 * a, "order {} of a pure order {n}: {}", o.order, o.amplitude_um);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// M and C symmetric, M positive definite, G skew; K's antisymmetric part is
    /// exactly the supports' (k_uv − k_vu)/2 at their nodes' (u, v) entries and zero
    /// elsewhere (the shaft's u–v entries are zero and its K symmetric, so the sums
    /// come out exact: achieved 0), and K's symmetric part positive semidefinite.
    #[test]
    fn assembled_matrices_are_well_formed(model in rotor_model()) {
        let asm = assemble(&model).expect("a valid model assembles");
        prop_assert!(asymmetry(&asm.mass, false) <= 1e-12, "M asymmetric: {}", asymmetry(&asm.mass, false));
        let n = asm.dof();
        let (mut kuv, mut kvu) = (vec![0.0; n / 4], vec![0.0; n / 4]);
        for s in &model.supports {
            kuv[s.node] += s.stiffness_longitudinal_vertical_n_m;
            kvu[s.node] += s.stiffness_vertical_longitudinal_n_m;
        }
        let mut want = DMatrix::zeros(n, n);
        for node in 0..n / 4 {
            want[(4 * node, 4 * node + 1)] = (kuv[node] - kvu[node]) / 2.0;
            want[(4 * node + 1, 4 * node)] = -(kuv[node] - kvu[node]) / 2.0;
        }
        let antisymmetric = (&asm.stiffness - asm.stiffness.transpose()) * 0.5;
        prop_assert!(antisymmetric == want, "K's antisymmetric part off by {:e}", (&antisymmetric - &want).amax());
        prop_assert!(asymmetry(&asm.damping, false) <= 1e-12, "C asymmetric: {}", asymmetry(&asm.damping, false));
        prop_assert!(asymmetry(&asm.gyroscopic, true) <= 1e-12, "G not skew: {}", asymmetry(&asm.gyroscopic, true));
        prop_assert!(asm.mass.clone().cholesky().is_some(), "M is not positive definite");
        let k = (&asm.stiffness + asm.stiffness.transpose()) * 0.5;
        let eig = SymmetricEigen::new(k).eigenvalues;
        let (lo, hi) = (eig.min(), eig.max());
        prop_assert!(hi > 0.0);
        prop_assert!(lo >= -1e-9 * hi, "K has eigenvalue {lo} (largest {hi})");
    }

    /// Doubling the elements of a uniform hollow shaft on stiff supports never
    /// raises its lowest four standstill frequencies (the finite elements converge
    /// from above).
    #[test]
    fn mesh_refinement_lowers_frequencies(
        n in 2usize..=12,
        length in 0.5..3.0f64,
        od in 0.05..0.3f64,
        bore in 0.0..0.8f64,
        k_log in 8.0..11.0f64,
        shear in any::<bool>(),
        rotary in any::<bool>(),
        material in material(),
    ) {
        let frequencies = |elements: usize| -> Vec<f64> {
            let model = RotorModel {
                name: "uniform".into(),
                material,
                shear_deformation: shear,
                rotary_inertia: rotary,
                gyroscopic: true,
                shaft: vec![
                    ShaftElement { length_m: length / elements as f64, outer_diameter_m: od, inner_diameter_m: bore * od };
                    elements
                ],
                disks: vec![],
                supports: vec![
                    support(0, 10f64.powf(k_log), 10f64.powf(k_log), 0.0, 0.0),
                    support(elements, 10f64.powf(k_log), 10f64.powf(k_log), 0.0, 0.0),
                ],
                proportional_damping: None,
                modal_damping: Vec::new(),
                structural_damping_ratio: 0.0,
                notes: String::new(),
            };
            let asm = assemble(&model).unwrap();
            let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 4, Solver::Full).unwrap();
            modes.iter().map(|m| m.frequency_hz).collect()
        };
        let (coarse, fine) = (frequencies(n), frequencies(2 * n));
        prop_assert_eq!(coarse.len(), 4);
        prop_assert_eq!(fine.len(), 4);
        for (k, (c, f)) in coarse.iter().zip(&fine).enumerate() {
            prop_assert!(*f <= c * (1.0 + 1e-9), "mode {}: {n} elements {c} Hz, {} elements {f} Hz", k + 1, 2 * n);
        }
    }

    /// The average-acceleration rule conserves ½vᵀMv + ½qᵀKq of an undamped,
    /// unloaded spring–mass chain.
    #[test]
    fn undamped_newmark_conserves_energy(
        masses in prop::collection::vec(0.5..5.0f64, 2..=6),
        springs in prop::collection::vec(1e3..1e5f64, 7),
        q0 in prop::collection::vec(-1e-2..1e-2f64, 6),
        v0 in prop::collection::vec(-1.0..1.0f64, 6),
        dt_log in -4.0..-2.0f64,
    ) {
        let n = masses.len();
        let m = DMatrix::from_diagonal(&DVector::from_vec(masses.clone()));
        // Ground — m0 — m1 — … — m(n−1), springs[i] left of mass i, springs[n] to ground at the right end.
        let mut k = DMatrix::zeros(n, n);
        for (i, &s) in springs.iter().take(n).enumerate() {
            k[(i, i)] += s;
            if i > 0 {
                k[(i - 1, i - 1)] += s;
                k[(i - 1, i)] -= s;
                k[(i, i - 1)] -= s;
            }
        }
        k[(n - 1, n - 1)] += springs[n];
        let q = DVector::from_iterator(n, q0.iter().copied().take(n));
        let v = DVector::from_iterator(n, v0.iter().copied().take(n));
        let energy = |q: &DVector<f64>, v: &DVector<f64>| 0.5 * v.dot(&(&m * v)) + 0.5 * q.dot(&(&k * q));
        let e0 = energy(&q, &v);
        prop_assume!(e0 > 0.0);
        let integ = Integrator::new(&m, &DMatrix::zeros(n, n), &k, Newmark::average_acceleration(10f64.powf(dt_log))).unwrap();
        let mut worst: f64 = 0.0;
        let mut last = 0;
        integ
            .run(q, v, 2000, |_, _, _, f| f.fill(0.0), |s| {
                worst = worst.max(rel(energy(s.displacement, s.velocity), e0));
                last = s.step;
            })
            .unwrap();
        prop_assert_eq!(last, 2000);
        prop_assert!(worst <= 1e-9, "energy drifted by {worst} relative");
    }
}
