//! The rotor finite-element code against public reference results
//! (../shared/reference/rotor-validation-cases.json): ROSS 2.3.0's test suite
//! and user guide (petrobras/ross) for Friswell et al., "Dynamics of Rotating
//! Machines" (2010), and closed-form Timoshenko solutions for the paper's axle.
//! The reference numbers are copied here with their case letter.
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon::rotor::modal::{ModalSolver, Solver, Whirl};
use wheel_polygon::rotor::shaft::{cowper_shear_coefficient, Effects};
use wheel_polygon::rotor::{assemble, Disk, Material, RotorModel, ShaftElement, Support};

/// ROSS's steel: ρ 7810 kg/m³, E 2.11e11 Pa, G 8.12e10 Pa (so ν = E/2G − 1).
fn ross_steel() -> Material {
    Material { density_kg_m3: 7810.0, youngs_modulus_pa: 2.11e11, poisson_ratio: 2.11e11 / (2.0 * 8.12e10) - 1.0 }
}

fn support(node: usize, k: f64) -> Support {
    Support {
        node,
        stiffness_longitudinal_n_m: k,
        stiffness_vertical_n_m: k,
        damping_longitudinal_n_s_m: 0.0,
        damping_vertical_n_s_m: 0.0,
        stiffness_longitudinal_vertical_n_m: 0.0,
        stiffness_vertical_longitudinal_n_m: 0.0,
    }
}

fn rotor(material: Material, shaft: Vec<ShaftElement>, disks: Vec<Disk>, supports: Vec<Support>, shear: bool) -> RotorModel {
    RotorModel {
        name: "reference".into(),
        material,
        shear_deformation: shear,
        rotary_inertia: true,
        gyroscopic: true,
        shaft,
        disks,
        supports,
        proportional_damping: None,
        notes: String::new(),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn rpm(r: f64) -> f64 {
    r * std::f64::consts::PI / 30.0
}

#[test]
fn case_a_element_matrices() {
    // Case A: L 0.25 m, OD 0.05 m solid, ROSS steel, Timoshenko with rotary inertia;
    // ROSS's test asserts 5 decimals on the scaled arrays.
    let e = ShaftElement { length_m: 0.25, outer_diameter_m: 0.05, inner_diameter_m: 0.0 };
    let mat = ross_steel();
    let fx = Effects { shear_deformation: true, rotary_inertia: true, gyroscopic: true };
    assert!((e.shear_parameter(&mat, fx) - 0.08795566).abs() < 1e-8);
    assert!((e.area_m2() - 0.00196349).abs() < 1e-8);
    assert!((e.second_moment_m4() - 3.06796157e-07).abs() < 1e-15);
    let k_over_1e7: [[f64; 8]; 8] = [
        [4.56964, 0.0, 0.0, 0.57121, -4.56964, 0.0, 0.0, 0.57121],
        [0.0, 4.56964, -0.57121, 0.0, 0.0, -4.56964, -0.57121, 0.0],
        [0.0, -0.57121, 0.09729, 0.0, 0.0, 0.57121, 0.04551, 0.0],
        [0.57121, 0.0, 0.0, 0.09729, -0.57121, 0.0, 0.0, 0.04551],
        [-4.56964, 0.0, 0.0, -0.57121, 4.56964, 0.0, 0.0, -0.57121],
        [0.0, -4.56964, 0.57121, 0.0, 0.0, 4.56964, 0.57121, 0.0],
        [0.0, -0.57121, 0.04551, 0.0, 0.0, 0.57121, 0.09729, 0.0],
        [0.57121, 0.0, 0.0, 0.04551, -0.57121, 0.0, 0.0, 0.09729],
    ];
    let m: [[f64; 8]; 8] = [
        [1.42051, 0.0, 0.0, 0.04932, 0.49635, 0.0, 0.0, -0.03055],
        [0.0, 1.42051, -0.04932, 0.0, 0.0, 0.49635, 0.03055, 0.0],
        [0.0, -0.04932, 0.00231, 0.0, 0.0, -0.03055, -0.00178, 0.0],
        [0.04932, 0.0, 0.0, 0.00231, 0.03055, 0.0, 0.0, -0.00178],
        [0.49635, 0.0, 0.0, 0.03055, 1.42051, 0.0, 0.0, -0.04932],
        [0.0, 0.49635, -0.03055, 0.0, 0.0, 1.42051, 0.04932, 0.0],
        [0.0, 0.03055, -0.00178, 0.0, 0.0, 0.04932, 0.00231, 0.0],
        [-0.03055, 0.0, 0.0, -0.00178, -0.04932, 0.0, 0.0, 0.00231],
    ];
    let g_times_1e3: [[f64; 8]; 8] = [
        [0.0, 19.43344, -0.22681, 0.0, 0.0, -19.43344, -0.22681, 0.0],
        [-19.43344, 0.0, 0.0, -0.22681, 19.43344, 0.0, 0.0, -0.22681],
        [0.22681, 0.0, 0.0, 0.1524, -0.22681, 0.0, 0.0, -0.04727],
        [0.0, 0.22681, -0.1524, 0.0, 0.0, -0.22681, 0.04727, 0.0],
        [0.0, -19.43344, 0.22681, 0.0, 0.0, 19.43344, 0.22681, 0.0],
        [19.43344, 0.0, 0.0, 0.22681, -19.43344, 0.0, 0.0, 0.22681],
        [0.22681, 0.0, 0.0, -0.04727, -0.22681, 0.0, 0.0, 0.1524],
        [0.0, 0.22681, 0.04727, 0.0, 0.0, -0.22681, -0.1524, 0.0],
    ];
    let (kk, mm, gg) = (e.stiffness(&mat, fx), e.mass(&mat, fx), e.gyroscopic(&mat, fx));
    for i in 0..8 {
        for j in 0..8 {
            // assert_almost_equal(decimal=5): |x − y| < 1.5e-5 on the scaled values.
            assert!((kk[(i, j)] / 1e7 - k_over_1e7[i][j]).abs() < 1.5e-5, "K[{i}][{j}] = {}", kk[(i, j)] / 1e7);
            assert!((mm[(i, j)] - m[i][j]).abs() < 1.5e-5, "M[{i}][{j}] = {}", mm[(i, j)]);
            assert!((gg[(i, j)] * 1e3 - g_times_1e3[i][j]).abs() < 1.5e-5, "G[{i}][{j}] = {}", gg[(i, j)] * 1e3);
        }
    }
    // Euler–Bernoulli fixture (no shear, no rotary inertia): K11 = 4.97157e7, M11 = 1.42395.
    let eb = Effects { shear_deformation: false, rotary_inertia: false, gyroscopic: true };
    assert!((e.stiffness(&mat, eb)[(0, 0)] / 1e7 - 4.97157).abs() < 1.5e-5);
    assert!((e.mass(&mat, eb)[(0, 0)] - 1.42395).abs() < 1.5e-5);
}

#[test]
fn cowper_coefficient_of_the_paper_axle() {
    // Case G: κ = 0.7258521284731193 for OD 190 / ID 60 mm, ν = 0.3.
    assert!((cowper_shear_coefficient(0.19, 0.06, 0.3) - 0.7258521284731193).abs() < 1e-12);
}

fn friswell_two_disk() -> RotorModel {
    // Case B: Friswell Ex. 5.9.1, 6 × 0.25 m, OD 0.05 m; disks at nodes 2 and 4; bearings 1e6 N/m.
    let shaft = vec![ShaftElement { length_m: 0.25, outer_diameter_m: 0.05, inner_diameter_m: 0.0 }; 6];
    let disks = vec![
        Disk { node: 2, mass_kg: 32.58972765304033, polar_inertia_kg_m2: 0.32956362089137037, diametral_inertia_kg_m2: 0.17808928257067666, eccentricity_m: 0.0 },
        Disk { node: 4, mass_kg: 51.5252611115262, polar_inertia_kg_m2: 0.8050822048675967, diametral_inertia_kg_m2: 0.42358058405433824, eccentricity_m: 0.0 },
    ];
    rotor(ross_steel(), shaft, disks, vec![support(0, 1e6), support(6, 1e6)], true)
}

#[test]
fn case_b_friswell_two_disk_rotor() {
    let asm = assemble(&friswell_two_disk()).unwrap();
    let solver = ModalSolver::new(&asm).unwrap();
    // 0 rpm (lateral, 6 elements), Hz.
    let at0 = [13.7921, 13.7921, 43.6582, 43.6582, 114.0801, 114.0801, 169.684];
    let modes = solver.modes(0.0, 7, Solver::Full).unwrap();
    for (m, f) in modes.iter().zip(at0) {
        assert!(rel(m.frequency_hz, f) < 1e-5, "{} vs {f}", m.frequency_hz);
    }
    // 4000 rpm with whirl, both solvers.
    let at4000 = [
        (13.5902, Whirl::Backward),
        (13.9731, Whirl::Forward),
        (40.0728, Whirl::Backward),
        (46.9051, Whirl::Forward),
        (95.5215, Whirl::Backward),
        (131.6331, Whirl::Forward),
        (165.3613, Whirl::Backward),
    ];
    for method in [Solver::Full, Solver::Reduced(28)] {
        let modes = solver.modes(rpm(4000.0), 7, method).unwrap();
        assert_eq!(modes.len(), 7);
        for (m, (f, w)) in modes.iter().zip(at4000) {
            assert!(rel(m.damped_frequency_hz, f) < 1e-5, "{method:?}: {} vs {f}", m.damped_frequency_hz);
            assert_eq!(m.whirl, w, "{method:?} at {f} Hz");
            assert!(m.log_dec.abs() < 1e-6);
        }
    }
    // ROSS's own test: ω_n in rad/s at rtol 1e-3, torsional 650.41 left out.
    let ross_rad_s = [85.39, 87.8, 251.78, 294.71, 600.18];
    let modes = solver.modes(rpm(4000.0), 5, Solver::Full).unwrap();
    for (m, w) in modes.iter().zip(ross_rad_s) {
        assert!(rel(m.frequency_hz * 2.0 * std::f64::consts::PI, w) < 1e-3);
    }
}

#[test]
fn case_b_with_48_elements() {
    // Same rotor on 48 elements (disks at nodes 16 and 32): ROSS's lateral_48el results.
    let mut m = friswell_two_disk();
    m.shaft = vec![ShaftElement { length_m: 1.5 / 48.0, outer_diameter_m: 0.05, inner_diameter_m: 0.0 }; 48];
    m.disks[0].node = 16;
    m.disks[1].node = 32;
    m.supports = vec![support(0, 1e6), support(48, 1e6)];
    let asm = assemble(&m).unwrap();
    let solver = ModalSolver::new(&asm).unwrap();
    let at4000 = [13.59015, 13.97314, 40.07211, 46.9039, 95.50598, 131.56687, 165.26767];
    for (md, f) in solver.modes(rpm(4000.0), 7, Solver::Reduced(40)).unwrap().iter().zip(at4000) {
        assert!(rel(md.damped_frequency_hz, f) < 1e-5, "{} vs {f}", md.damped_frequency_hz);
    }
}

fn paper_axle(n: usize, supports: Vec<Support>) -> RotorModel {
    // Case G: the paper's hollow axle, OD 190 / ID 60 mm, 1.956 m, E 2.059e11, ρ 7860, ν 0.3.
    let shaft = vec![ShaftElement { length_m: 1.956 / n as f64, outer_diameter_m: 0.19, inner_diameter_m: 0.06 }; n];
    let mat = Material { density_kg_m3: 7860.0, youngs_modulus_pa: 2.059e11, poisson_ratio: 0.3 };
    rotor(mat, shaft, vec![], supports, true)
}

/// The first three distinct bending frequencies in one plane (each appears twice).
fn first_three(model: &RotorModel) -> [f64; 3] {
    let asm = assemble(model).unwrap();
    let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 6, Solver::Full).unwrap();
    let f: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
    for pair in f.chunks(2) {
        // The 1e15 N/m pins leave the two planes equal to about 1e-8.
        assert!(rel(pair[0], pair[1]) < 1e-7, "planes differ: {pair:?}");
    }
    [f[0], f[2], f[4]]
}

#[test]
fn case_g_axle_fe_matches_reference_fe_and_converges_to_exact_timoshenko() {
    // Exact Timoshenko (Cowper κ) for the axle: pinned and free-free, Hz.
    let exact_pinned = [103.17808396424108, 396.4755636718987, 841.0951018039353];
    let exact_free = [230.48601676235373, 603.9448704075172, 1109.8632232114587];
    // Reference 4-DOF Cowper FE (independent code and ROSS agree), per element count.
    let fe: [(usize, [f64; 3], [f64; 3]); 4] = [
        (4, [231.258703, 614.878401, 1141.984788], [103.262041, 401.017069, 881.183134]),
        (8, [230.657864, 606.874367, 1127.083853], [103.194347, 397.381788, 849.540572]),
        (16, [230.527011, 604.662243, 1114.206406], [103.181826, 396.686547, 843.080634]),
        (40, [230.492481, 604.058723, 1110.556682], [103.17864, 396.508227, 841.405329]),
    ];
    let mut prev_err = [f64::INFINITY; 6];
    for (n, free_ref, pinned_ref) in fe {
        let free = first_three(&paper_axle(n, vec![]));
        // Pinned ends as supports of 1e15 N/m (rigid compared with the axle's ~1e9 N/m).
        let pinned = first_three(&paper_axle(n, vec![support(0, 1e15), support(n, 1e15)]));
        for k in 0..3 {
            // 1e-5: the reference pins are exact constraints, ours 1e15 N/m springs.
            assert!(rel(free[k], free_ref[k]) < 1e-5, "{n} el free-free mode {}: {} vs {}", k + 1, free[k], free_ref[k]);
            assert!(rel(pinned[k], pinned_ref[k]) < 1e-5, "{n} el pinned mode {}: {} vs {}", k + 1, pinned[k], pinned_ref[k]);
            // Mesh convergence: from above, monotonically, toward the exact solution.
            let ef = free[k] - exact_free[k];
            let ep = pinned[k] - exact_pinned[k];
            assert!(ef > 0.0 && ep > 0.0, "{n} el: FE must be stiffer than exact");
            assert!(ef < prev_err[k] && ep < prev_err[3 + k], "{n} el: error did not fall");
            prev_err[k] = ef;
            prev_err[3 + k] = ep;
        }
    }
    // 40 elements: within 0.07 % of exact for the first three modes in both cases.
    for k in 0..3 {
        assert!(prev_err[k] / exact_free[k] < 7e-4);
        assert!(prev_err[3 + k] / exact_pinned[k] < 7e-4);
    }
}

fn hollow_disk_pinned(n: usize, shear: bool) -> RotorModel {
    // Case H: Friswell Ex. 5.8.1, L 1.2 m, OD 0.08 / ID 0.03 m, central disk, pinned by 1e15 N/m.
    let shaft = vec![ShaftElement { length_m: 1.2 / n as f64, outer_diameter_m: 0.08, inner_diameter_m: 0.03 }; n];
    let disk = Disk { node: n / 2, mass_kg: 75.37409625457549, polar_inertia_kg_m2: 1.5677812020951705, diametral_inertia_kg_m2: 0.8240901190500255, eccentricity_m: 0.0 };
    let mut m = rotor(ross_steel(), shaft, vec![disk], vec![support(0, 1e15), support(n, 1e15)], shear);
    // ROSS's Euler–Bernoulli element has no rotary inertia either (case A's "eb" fixture).
    m.rotary_inertia = shear;
    m
}

#[test]
fn case_h_hollow_shaft_with_central_disk() {
    let cases: [(usize, bool, [f64; 6], [f64; 6]); 4] = [
        (6, true, [55.0838, 55.0838, 300.387, 300.387, 756.0453, 756.0453], [55.0521, 55.1154, 269.3495, 334.0191, 755.4068, 756.6842]),
        (20, true, [55.0834, 55.0834, 300.2864, 300.2864, 751.7191, 751.7191], [55.0517, 55.115, 269.2878, 333.8569, 751.0877, 752.3508]),
        (6, false, [55.4698, 55.4698, 302.8349, 302.8349, 804.0835, 804.0835], [55.4373, 55.5023, 271.5571, 336.8762, 803.2903, 804.8774]),
        (20, false, [55.4697, 55.4697, 302.8047, 302.8047, 802.5136, 802.5136], [55.4371, 55.5022, 271.5384, 336.8282, 801.7203, 803.3077]),
    ];
    for (n, shear, at0, at3000) in cases {
        let asm = assemble(&hollow_disk_pinned(n, shear)).unwrap();
        let solver = ModalSolver::new(&asm).unwrap();
        for (m, f) in solver.modes(0.0, 6, Solver::Full).unwrap().iter().zip(at0) {
            assert!(rel(m.frequency_hz, f) < 2e-6, "{n} el, shear {shear}, 0 rpm: {} vs {f}", m.frequency_hz);
        }
        for (m, f) in solver.modes(rpm(3000.0), 6, Solver::Reduced(4 * n)).unwrap().iter().zip(at3000) {
            assert!(rel(m.damped_frequency_hz, f) < 2e-6, "{n} el, shear {shear}, 3000 rpm: {} vs {f}", m.damped_frequency_hz);
        }
    }
    // The disk's gyroscopic moment splits the second pair into backward and forward whirl.
    let asm = assemble(&hollow_disk_pinned(6, true)).unwrap();
    let modes = ModalSolver::new(&asm).unwrap().modes(rpm(3000.0), 6, Solver::Reduced(24)).unwrap();
    assert_eq!(modes[2].whirl, Whirl::Backward);
    assert_eq!(modes[3].whirl, Whirl::Forward);
}
