//! The Newmark integrator against case F of ../shared/reference/rotor-validation-cases.json:
//! ROSS 2.3.0's test_transient_newmark.py::test_for_cte_speed (rotor1), unbalance
//! response at a constant 50 rad/s.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::{Complex, DVector};
use wheel_polygon_core::rotor::model::ProportionalDamping;
use wheel_polygon_core::rotor::{assemble, Disk, Material, RotorModel, ShaftElement, Support, U, V};
use wheel_polygon_core::wheel_rail::newmark::{harmonic_response, Integrator, Newmark};

fn rotor1() -> RotorModel {
    // 6 × 0.25 m, OD 0.05 m, ROSS steel, Timoshenko; shaft damping C_e = 10 M_e + 1e-4 K_e;
    // disks (w 0.07, ID 0.05, OD 0.28 / 0.35) at nodes 2 and 4; bearings at 0 and 6,
    // k = 1e6 N/m, c = 1e3 N·s/m.
    let steel = Material { density_kg_m3: 7810.0, youngs_modulus_pa: 2.11e11, poisson_ratio: 2.11e11 / (2.0 * 8.12e10) - 1.0 };
    let bearing = |node| Support {
        node,
        stiffness_longitudinal_n_m: 1e6,
        stiffness_vertical_n_m: 1e6,
        damping_longitudinal_n_s_m: 1e3,
        damping_vertical_n_s_m: 1e3,
        stiffness_longitudinal_vertical_n_m: 0.0,
        stiffness_vertical_longitudinal_n_m: 0.0,
    };
    RotorModel {
        name: "ROSS rotor1".into(),
        material: steel,
        shear_deformation: true,
        rotary_inertia: true,
        gyroscopic: true,
        shaft: vec![ShaftElement { length_m: 0.25, outer_diameter_m: 0.05, inner_diameter_m: 0.0 }; 6],
        disks: vec![Disk::from_geometry(2, 7810.0, 0.07, 0.05, 0.28), Disk::from_geometry(4, 7810.0, 0.07, 0.05, 0.35)],
        supports: vec![bearing(0), bearing(6)],
        proportional_damping: Some(ProportionalDamping { mass_coefficient_per_s: 10.0, stiffness_coefficient_s: 1e-4 }),
        modal_damping: Vec::new(),
        structural_damping_ratio: 0.0,
        notes: String::new(),
    }
}

const W: f64 = 50.0;
const ME: f64 = 0.01;
/// (node, phase) of the two unbalances.
const UNBALANCE: [(usize, f64); 2] = [(2, std::f64::consts::FRAC_PI_2), (4, 0.0)];

#[test]
fn case_f_unbalance_response_matches_ross() {
    let asm = assemble(&rotor1()).unwrap();
    let d = &asm.damping + &asm.gyroscopic * W;
    let dt = 5e-4;
    let integ = Integrator::new(&asm.mass, &d, &asm.stiffness, Newmark::average_acceleration(dt)).unwrap();
    let n = asm.dof();
    let steps = (3.5 / dt).round() as usize;
    let mut max_x3: f64 = 0.0;
    let mut crossings: Vec<f64> = Vec::new();

    let mut last = 0.0;
    integ
        .run(
            DVector::zeros(n),
            DVector::zeros(n),
            steps,
            |t, _, _, f| {
                f.fill(0.0);
                for (node, ph) in UNBALANCE {
                    f[node * 4 + U] = ME * W * W * (W * t + ph).cos();
                    f[node * 4 + V] = ME * W * W * (W * t + ph).sin();
                }
            },
            |s| {
                let x3 = s.displacement[3 * 4 + U];
                if s.time_s >= 3.0 - 1e-12 {
                    max_x3 = max_x3.max(x3.abs());
                    if last < 0.0 && x3 >= 0.0 {
                        // Linear interpolation of the upward zero crossing.
                        crossings.push(s.time_s - dt * x3 / (x3 - last));
                    }

                }
                last = x3;
            },
        )
        .unwrap();
    // ROSS: max |x| at node 3 over 3 … 3.5 s = 7.51498e-5 m, rtol 1e-3.
    assert!((max_x3 - 7.51498e-5).abs() / 7.51498e-5 < 1e-3, "{max_x3:e}");
    // ROSS's test also quotes a zero-crossing frequency of 7.96813 Hz. That figure is a
    // count over samples quantised to 0.5 ms; the response itself is at the forcing
    // frequency W / 2π = 7.95775 Hz (steady unbalance response of a linear system),
    // 1.3e-3 below ROSS's count — just outside that test's rtol 1e-3. Two sampled
    // counts tried here (upward crossings; numpy-style both-way crossings) give
    // 7.9576 and 7.9545 Hz, so ROSS's count is a property of its sampling, not of the
    // dynamics; the amplitude above and the harmonic solution below are the checks.
    // Interpolated crossings give the forcing frequency W / 2π = 7.95775 Hz of the
    // steady unbalance response, to 1e-4.
    let f = (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0]);
    assert!((f - W / (2.0 * std::f64::consts::PI)).abs() / f < 1e-4, "{f}");
}

#[test]
fn case_f_harmonic_steady_state_matches_ross() {
    // The same load as e^(iWt) phasors: Fx = me W² e^(i ph), Fy = −i me W² e^(i ph).
    let asm = assemble(&rotor1()).unwrap();
    let d = &asm.damping + &asm.gyroscopic * W;
    let mut f = DVector::from_element(asm.dof(), Complex::new(0.0, 0.0));
    for (node, ph) in UNBALANCE {
        let p = Complex::from_polar(ME * W * W, ph);
        f[node * 4 + U] = p;
        f[node * 4 + V] = p * Complex::new(0.0, -1.0);
    }
    let x = harmonic_response(&asm.mass, &d, &asm.stiffness, W, &f).unwrap();
    // ROSS run_unbalance_response: |x| = |y| = 7.512876631169539e-5 m at node 3.
    assert!((x[3 * 4 + U].norm() - 7.512876631169539e-5).abs() / 7.5129e-5 < 1e-6, "{:e}", x[3 * 4 + U].norm());
    assert!((x[3 * 4 + V].norm() - 7.512876631169231e-5).abs() / 7.5129e-5 < 1e-6);
}
