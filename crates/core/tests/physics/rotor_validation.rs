//! The rotor finite-element code against public reference results
//! (../shared/reference/rotor-validation-cases.json): ROSS 2.3.0's test suite
//! and user guide (petrobras/ross) for Friswell et al., "Dynamics of Rotating
//! Machines" (2010), and closed-form Timoshenko solutions for the paper's axle.
//! The reference numbers are copied here with their case letter.
#![cfg(not(target_arch = "wasm32"))]

use wheel_polygon_core::rotor::modal::{ModalSolver, Solver, Whirl};
use wheel_polygon_core::rotor::shaft::{cowper_shear_coefficient, Effects};
use wheel_polygon_core::rotor::{assemble, Disk, Material, RotorModel, ShaftElement, Support};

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
        modal_damping: Vec::new(),
        structural_damping_ratio: 0.0,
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
        Disk { node: 2, mass_kg: 32.58972765304033, polar_inertia_kg_m2: 0.32956362089137037, diametral_inertia_kg_m2: 0.17808928257067666, eccentricity_m: 0.0, unbalance_mass_kg: None },
        Disk { node: 4, mass_kg: 51.5252611115262, polar_inertia_kg_m2: 0.8050822048675967, diametral_inertia_kg_m2: 0.42358058405433824, eccentricity_m: 0.0, unbalance_mass_kg: None },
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
    let disk = Disk { node: n / 2, mass_kg: 75.37409625457549, polar_inertia_kg_m2: 1.5677812020951705, diametral_inertia_kg_m2: 0.8240901190500255, eccentricity_m: 0.0, unbalance_mass_kg: None };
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

/// Case I: Friswell et al. (2010), Example 5.9.4 (p. 210), as ROSS's
/// `ross/tests/test_examples.py::rotor_example6`: the 5.9.1 rotor (case B) on
/// cross-coupled bearings k_xx = k_yy = 1e6, k_xy = 5e5, k_yx = 0 N/m at both ends.
/// ROSS's bearing matrix is [[k_xx, k_xy], [k_yx, k_yy]] on (x, y) with the
/// restoring force −K q, and ROSS's (x, y) are our (u, v) (the JSON's
/// `_conventions`), so k_xy is our `stiffness_longitudinal_vertical_n_m` (force in u
/// per unit v) and k_yx our `stiffness_vertical_longitudinal_n_m`. The other
/// assignment gives the same frequencies with every log dec's sign flipped, so the
/// log decs below check the convention.
fn friswell_cross_coupled(c: f64) -> RotorModel {
    let mut m = friswell_two_disk();
    for s in m.supports.iter_mut() {
        s.stiffness_longitudinal_vertical_n_m = 5e5;
        s.stiffness_vertical_longitudinal_n_m = 0.0;
        s.damping_longitudinal_n_s_m = c;
        s.damping_vertical_n_s_m = c;
    }
    m
}

/// (ω_n / 2π, ω_d / 2π in Hz, log dec) of the lowest eight lateral modes, from ROSS
/// 2.3.0 (`pip install ross-rotordynamics==2.3.0`, Python 3.11, plotly < 6):
/// `rotor_example6(6)` with the bearings' `cxx`, `cyy`, `cxy`, `cyx` set as named,
/// `run_modal(speed, num_modes=24)`, `wn`, `wd`, `log_dec`; ROSS's torsional mode
/// (103.5156 Hz, its 6-DOF nodes) left out. 6 elements, as case B.
type RossModes = [(f64, f64, f64); 8];

/// Undamped, 4000 rpm: every pair splits into a decaying and a growing mode (the
/// cross-coupled bearing's destabilising circulatory force).
const EX6_4000: RossModes = [
    (13.40051205, 13.39716387, 0.140481859),
    (14.16999334, 14.16489501, -0.1685937004),
    (39.22233704, 39.12127475, 0.4519217435),
    (47.91936213, 47.84713853, -0.3453586022),
    (94.66846396, 94.51531595, 0.3578288119),
    (132.7419131, 132.5127731, -0.3696614042),
    (163.5716677, 163.5259191, 0.1486349371),
    (175.0760482, 175.0050595, -0.1789814756),
];
/// c_xx = c_yy = 100 N·s/m, 0 rpm.
const EX6_DAMPED_0: RossModes = [
    (13.79219269, 13.79217234, 0.01079147736),
    (13.79219277, 13.79217244, 0.01078931011),
    (43.66224478, 43.6605455, 0.05543534707),
    (43.66225753, 43.66055824, 0.05543539033),
    (114.0982144, 114.0802943, 0.1113720078),
    (114.0983082, 114.0803881, 0.1113719567),
    (169.6857527, 169.6623356, 0.1043959821),
    (169.6857557, 169.6623428, 0.1043865324),
];
/// c_xx = c_yy = 100 N·s/m, 4000 rpm: still one growing mode in each pair.
const EX6_DAMPED_4000: RossModes = [
    (13.40166841, 13.39777732, 0.1514416368),
    (14.1684604, 14.16398245, -0.1580070109),
    (39.28023876, 39.14957051, 0.5137815256),
    (47.85883552, 47.80554834, -0.296748183),
    (94.85149642, 94.60531849, 0.4535696492),
    (132.5386346, 132.4378277, -0.2451978314),
    (163.5345001, 163.4101125, 0.2452034483),
    (175.1251108, 175.1145212, -0.06910020696),
];
/// c_xx = c_yy = 100, c_xy = 50, c_yx = −20 N·s/m (cross damping, c_xy ≠ c_yx), 0 rpm.
const EX6_CROSS_DAMPED_0: RossModes = [
    (13.73585109, 13.73560422, 0.03767072225),
    (13.84878702, 13.84874985, -0.01455646684),
    (43.15137461, 43.14153449, 0.1342060799),
    (44.17919653, 44.17902846, -0.01733171068),
    (112.4034363, 112.3427811, 0.2064975644),
    (115.8149224, 115.8142231, 0.02183579503),
    (167.6778338, 167.6137633, 0.1737442331),
    (171.7140693, 171.7111247, 0.03679705985),
];
/// The same at 4000 rpm.
const EX6_CROSS_DAMPED_4000: RossModes = [
    (13.39596569, 13.39197197, 0.1534594845),
    (14.17551006, 14.17100171, -0.1585032596),
    (39.18645473, 39.05465351, 0.5166355476),
    (47.96554934, 47.91319102, -0.2938182755),
    (94.41963177, 94.17477061, 0.4533876134),
    (133.4247359, 133.3273825, -0.2401541068),
    (162.9204083, 162.7927393, 0.2488886978),
    (175.9545835, 175.9433664, -0.07095056527),
];

/// Worst relative difference of ω_n and ω_d and worst absolute difference of the
/// log dec against ROSS for the Full, Fixed(`fixed`) and Reduced solvers, in that
/// order; each solver's growing modes (log dec < 0) must be where ROSS has them.
fn against_ross(asm: &wheel_polygon_core::rotor::Assembled, speed_rpm: f64, want: &RossModes, fixed: usize) -> [(f64, f64); 3] {
    let solver = ModalSolver::new(asm).unwrap();
    let mut worst = [(0.0f64, 0.0f64); 3];
    for (w, method) in worst.iter_mut().zip([Solver::Full, Solver::Fixed(fixed), Solver::Reduced(usize::MAX)]) {
        let modes = solver.modes(rpm(speed_rpm), 8, method).unwrap();
        assert_eq!(modes.len(), 8, "{method:?}");
        for (m, &(wn, wd, ld)) in modes.iter().zip(want) {
            w.0 = w.0.max(rel(m.frequency_hz, wn)).max(rel(m.damped_frequency_hz, wd));
            w.1 = w.1.max((m.log_dec - ld).abs());
            if ld.abs() > 1e-3 {
                assert_eq!(m.log_dec < 0.0, ld < 0.0, "{method:?} {speed_rpm} rpm {wd} Hz: log dec {} against ROSS's {ld}", m.log_dec);
            }
        }
    }
    worst
}

/// The worst of the three rows of [`against_ross`] (a basis of the whole model: all solvers alike).
fn either(w: [(f64, f64); 3]) -> (f64, f64) {
    w.iter().fold((0.0, 0.0), |a, b| (a.0.max(b.0), a.1.max(b.1)))
}

#[test]
fn case_i_friswell_cross_coupled_bearings() {
    let asm = assemble(&friswell_cross_coupled(0.0)).unwrap();
    // At standstill each bearing's K = [[k, a], [0, k]] is triangular: its
    // eigenvalues are those of the isotropic bearing, so the frequencies are case B's
    // (Friswell 5.9.1 via ROSS: 13.7921, 43.6582, 114.0801, 169.684 Hz), each pair a
    // defective double root (ROSS gives log decs of ±5.8e-7 there: round-off of
    // order √ε on a double root).
    let solver = ModalSolver::new(&asm).unwrap();
    let case_b = [13.7921, 13.7921, 43.6582, 43.6582, 114.0801, 114.0801, 169.684, 169.684];
    for method in [Solver::Full, Solver::Reduced(usize::MAX), Solver::Fixed(28)] {
        for (m, f) in solver.modes(0.0, 8, method).unwrap().iter().zip(case_b) {
            assert!(rel(m.frequency_hz, f) < 1e-5, "{method:?}: {} vs {f}", m.frequency_hz);
            assert!(m.log_dec.abs() < 1e-5, "{method:?} {f} Hz: log dec {}", m.log_dec);
        }
    }
    // ROSS's runs, 6 elements as in case B (28 DOF, so Fixed(28) is the whole basis).
    // Achieved 3.9e-10 relative on ω_n and ω_d and 1e-10 on the log dec (printed once).
    let close = |(f, d): (f64, f64), what: &str| {
        eprintln!("case I {what}: frequencies {f:.1e}, log dec {d:.1e}");
        assert!(f < 4e-9 && d < 1e-9, "{what}: frequencies {f:e}, log dec {d:e}");
    };
    close(either(against_ross(&asm, 4000.0, &EX6_4000, 28)), "undamped, 4000 rpm");
    let damped = assemble(&friswell_cross_coupled(100.0)).unwrap();
    close(either(against_ross(&damped, 4000.0, &EX6_DAMPED_4000, 28)), "damped, 4000 rpm");
    // At standstill the damped pairs are still nearly double roots (ROSS's pairs differ
    // by 6e-9 relative): there both codes resolve them only to round-off amplified
    // by the near-defective root, achieved 3.6e-7 on the frequencies and 9.2e-6 on
    // the log decs of 0.011 … 0.111.
    let (f, d) = either(against_ross(&damped, 0.0, &EX6_DAMPED_0, 28));
    eprintln!("case I damped, 0 rpm: frequencies {f:.1e}, log dec {d:.1e}");
    assert!(f < 3.6e-6 && d < 9.2e-5, "damped, 0 rpm: frequencies {f:e}, log dec {d:e}");
    // Cross damping c_xy = 50, c_yx = −20 N·s/m: the model file has no such field, so
    // it goes into the assembled damping matrix (C[u, v] = c_xy, C[v, u] = c_yx, as
    // ROSS's [[c_xx, c_xy], [c_yx, c_yy]]). It separates the pairs even at standstill,
    // where one of the lowest pair grows.
    let mut cross = damped.clone();
    for node in [0, 6] {
        cross.damping[(node * 4, node * 4 + 1)] += 50.0;
        cross.damping[(node * 4 + 1, node * 4)] += -20.0;
    }
    close(either(against_ross(&cross, 0.0, &EX6_CROSS_DAMPED_0, 28)), "cross-damped, 0 rpm");
    close(either(against_ross(&cross, 4000.0, &EX6_CROSS_DAMPED_4000, 28)), "cross-damped, 4000 rpm");
}

/// ROSS 2.3.0, `rotor_example6(48)` (the element count of ROSS's own test), undamped,
/// 4000 rpm, as [`RossModes`].
const EX6_48_4000: RossModes = [
    (13.40049748, 13.39714931, 0.1404815433),
    (14.16997585, 14.16487755, -0.1685932507),
    (39.22171722, 39.1206626, 0.4519081062),
    (47.91813398, 47.84591726, -0.3453465441),
    (94.65303725, 94.49999403, 0.3577352922),
    (132.6756472, 132.4470794, -0.3692907617),
    (163.4813991, 163.4358782, 0.1483053508),
    (174.9420803, 174.8715558, -0.1784634154),
];

#[test]
fn case_i_with_48_elements_and_the_published_table() {
    // Friswell's table for Example 5.9.4 at 4000 rpm reads 11.66, 14.80, 33.97, 49.19,
    // 97.97, 126.61 Hz. ROSS's own model of it does not give these (13.40, 14.17,
    // 39.22, 47.92, 94.65, 132.68 Hz with 48 elements, above); its test passes
    // because `pytest.approx(wn, 1)` is a relative tolerance of 1, i.e. 100 %. The
    // bearing data behind the published table must differ from ROSS's example (with
    // k_yx = k_xy = 5e5 the first pair would be 11.65 / 14.79 Hz, the rest not), so
    // the test checks against ROSS's computed numbers, which are the same model.
    let mut m = friswell_cross_coupled(0.0);
    m.shaft = vec![ShaftElement { length_m: 1.5 / 48.0, outer_diameter_m: 0.05, inner_diameter_m: 0.0 }; 48];
    m.disks[0].node = 16;
    m.disks[1].node = 32;
    m.supports[1].node = 48;
    let asm = assemble(&m).unwrap();
    // Full: achieved 1.5e-8 on the frequencies, 2.2e-8 on the log dec. The reduced
    // bases (Fixed(196) is capped at BASIS_CAP_FACTOR: 2.0e-6 and 2.7e-6; Reduced,
    // converged: 7.1e-6 and 8.9e-6) within BASIS_TOLERANCE, 1e-5.
    let [(f, d), (ff, df), (fr, dr)] = against_ross(&asm, 4000.0, &EX6_48_4000, 196);
    eprintln!("case I, 48 elements: full {f:.1e}, {d:.1e}; fixed {ff:.1e}, {df:.1e}; reduced {fr:.1e}, {dr:.1e}");
    assert!(f < 1.5e-7 && d < 2.2e-7, "full: frequencies {f:e}, log dec {d:e}");
    for (f, d) in [(ff, df), (fr, dr)] {
        assert!(f < 1e-5 && d < 1e-5, "reduced: frequencies {f:e}, log dec {d:e}");
    }
}

#[test]
fn case_j_friswell_overhung_rotor_names_follow_frequency() {
    // Friswell Ex. 5.9.9 (p. 218) as ROSS's `rotor_example2(6)`: 1.5 m shaft of 6
    // elements, OD 0.05 m, the OD 0.35 m disk at its free end (node 6), bearings of
    // 10 MN/m at nodes 0 and 4. ROSS's test at 0 rpm: ω_n = 90.14, 630.73, 830.43
    // rad/s (pairs), rtol 1e-3. Issue 14: the old names called the 14.35 Hz mode
    // "bending 2" and the 100.4 Hz mode "bending 1" (nodal points plus one, where the
    // overhung disk's mode has one node over the bearing and the next none by the 10 %
    // threshold). Ranks: bending 1, 2, 3 in ascending frequency, each plane.
    let shaft = vec![ShaftElement { length_m: 0.25, outer_diameter_m: 0.05, inner_diameter_m: 0.0 }; 6];
    let disk = Disk::from_geometry(6, 7810.0, 0.07, 0.05, 0.35);
    let m = rotor(ross_steel(), shaft, vec![disk], vec![support(0, 1e7), support(4, 1e7)], true);
    let asm = assemble(&m).unwrap();
    let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 8, Solver::Full).unwrap();
    let mut worst: f64 = 0.0;
    for (md, w) in modes.iter().zip([90.14, 90.14, 630.73, 630.73, 830.43, 830.43]) {
        worst = worst.max(rel(md.frequency_hz * 2.0 * std::f64::consts::PI, w));
    }
    // Achieved 3.4e-5: ROSS's numbers are rounded to 0.01 rad/s, 5.5e-5 of 90.14.
    eprintln!("case J: {worst:.1e}");
    assert!(worst < 1e-4, "{worst:e}");
    let names: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(
        names,
        [
            "vertical bending 1", "longitudinal bending 1", "vertical bending 2", "longitudinal bending 2",
            "vertical disk rocking 1", "longitudinal disk rocking 1", "vertical bending 3", "longitudinal bending 3"
        ]
    );
    // The nodal points are reported as they are: 1 for the lowest pair, 0 for the next.
    assert_eq!(modes.iter().map(|m| m.nodal_points).collect::<Vec<_>>()[..4], [1, 1, 0, 0]);
}

#[test]
fn case_b_names_are_unique_and_in_the_planes() {
    // Friswell 5.9.1 (case B) is isotropic: every frequency is a double root, and any
    // combination of a pair is a mode. Issue 14: the solver's arbitrary combination at
    // 169.68 Hz was half and half, "coupled bending 2" twice. Each pair is now rotated
    // into the planes (all vertical energy in one, none in the other: the planes do
    // not couple at standstill) and numbered by rank.
    let asm = assemble(&friswell_two_disk()).unwrap();
    let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 8, Solver::Full).unwrap();
    let names: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
    let mut want = Vec::new();
    for k in 1..=4 {
        want.push(format!("vertical bending {k}"));
        want.push(format!("longitudinal bending {k}"));
    }
    assert_eq!(names, want);
    let (mut worst, mut split): (f64, f64) = (0.0, 0.0);
    for pair in modes.chunks(2) {
        worst = worst.max(1.0 - pair[0].vertical_energy_fraction).max(pair[1].vertical_energy_fraction);
        split = split.max(rel(pair[0].frequency_hz, pair[1].frequency_hz));
    }
    // Achieved 2.6e-24 off the pure planes, pairs equal to 1.4e-12 (printed once).
    eprintln!("case B planes: {worst:.1e}, pairs split {split:.1e}");
    assert!(worst < 1e-15, "{worst:e}");
    assert!(split < 1.4e-11, "{split:e}");
}
