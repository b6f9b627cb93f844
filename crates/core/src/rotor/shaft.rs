//! Timoshenko beam element of a hollow circular shaft, lateral motion only
//! (Friswell et al., Dynamics of Rotating Machines, 2010, ch. 5; the same
//! matrices as ROSS's ShaftElement). 8 × 8 matrices on [u0, v0, α0, β0, u1, v1, α1, β1].

use std::f64::consts::PI;

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};


pub type Mat8 = SMatrix<f64, 8, 8>;


/// The shaft's material (isotropic, linear elastic).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    pub density_kg_m3: f64,
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
}

impl Material {
    /// G = E / (2 (1 + ν)), Pa.
    pub fn shear_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))
    }
}

/// Which effects the element includes (the model file's switches).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Effects {
    pub shear_deformation: bool,
    pub rotary_inertia: bool,
    pub gyroscopic: bool,
}

/// One shaft element: a hollow cylinder between two consecutive nodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftElement {
    pub length_m: f64,
    pub outer_diameter_m: f64,
    #[serde(default)]
    pub inner_diameter_m: f64,
}

/// Cowper's shear coefficient of a hollow circular section (Cowper 1966):
/// κ = 6 (1 + ν)(1 + m²)² / ((7 + 6ν)(1 + m²)² + (20 + 12ν) m²), m = ID / OD.
pub fn cowper_shear_coefficient(outer_diameter_m: f64, inner_diameter_m: f64, poisson_ratio: f64) -> f64 {
    let m = inner_diameter_m / outer_diameter_m;
    let m2 = m * m;
    let a = (1.0 + m2).powi(2);
    6.0 * (1.0 + poisson_ratio) * a / ((7.0 + 6.0 * poisson_ratio) * a + (20.0 + 12.0 * poisson_ratio) * m2)
}

impl ShaftElement {
    /// Cross-section area, m².
    pub fn area_m2(&self) -> f64 {
        PI * (self.outer_diameter_m.powi(2) - self.inner_diameter_m.powi(2)) / 4.0
    }

    /// Diametral second moment of area, m⁴.
    pub fn second_moment_m4(&self) -> f64 {
        PI * (self.outer_diameter_m.powi(4) - self.inner_diameter_m.powi(4)) / 64.0
    }

    /// Mass, kg.
    pub fn mass_kg(&self, mat: &Material) -> f64 {
        mat.density_kg_m3 * self.area_m2() * self.length_m
    }

    /// Shear parameter φ = 12 E I / (κ G A L²); zero without shear deformation.
    pub fn shear_parameter(&self, mat: &Material, fx: Effects) -> f64 {
        if !fx.shear_deformation {
            return 0.0;
        }
        let kappa = cowper_shear_coefficient(self.outer_diameter_m, self.inner_diameter_m, mat.poisson_ratio);
        12.0 * mat.youngs_modulus_pa * self.second_moment_m4()
            / (kappa * mat.shear_modulus_pa() * self.area_m2() * self.length_m.powi(2))
    }

    /// Stiffness matrix.
    pub fn stiffness(&self, mat: &Material, fx: Effects) -> Mat8 {
        let phi = self.shear_parameter(mat, fx);
        both_planes(&plane_stiffness(mat.youngs_modulus_pa * self.second_moment_m4(), phi, self.length_m))
    }

    /// Consistent mass matrix: translational inertia, plus rotary inertia if enabled.
    pub fn mass(&self, mat: &Material, fx: Effects) -> Mat8 {
        let phi = self.shear_parameter(mat, fx);
        let mut mx = plane_mass(self.mass_kg(mat), phi, self.length_m);
        if fx.rotary_inertia {
            mx += self.rotary(mat, phi);
        }
        both_planes(&mx)
    }

    /// Rotary inertia of one plane ([`plane_rotary`]).
    fn rotary(&self, mat: &Material, phi: f64) -> Mat4 {
        plane_rotary(mat.density_kg_m3 * self.second_moment_m4(), phi, self.length_m)
    }

    /// Gyroscopic matrix per unit spin speed (skew-symmetric); zero if disabled.
    /// The polar inertia per length is 2 ρ I, so with R the rotary inertia of one
    /// plane and T = diag(1, −1, 1, −1) (α = −dv/dz): G[x, y] = 2 R T, G[y, x] = −2 T R.
    pub fn gyroscopic(&self, mat: &Material, fx: Effects) -> Mat8 {
        let mut g = Mat8::zeros();
        if !fx.gyroscopic {
            return g;
        }
        let r = self.rotary(mat, self.shear_parameter(mat, fx));
        let t = flip();
        let gxy = r * t * 2.0;
        let gyx = -(t * r) * 2.0;
        for i in 0..4 {
            for j in 0..4 {
                g[(X[i], Y[j])] = gxy[(i, j)];
                g[(Y[i], X[j])] = gyx[(i, j)];
            }
        }
        g
    }
}

pub type Mat4 = SMatrix<f64, 4, 4>;

/// One plane of a Timoshenko beam element (Friswell et al. 2010, ch. 5): the
/// stiffness on [w0, θ0, w1, θ1] with θ = dw/dz, for bending stiffness `ei` (N·m²),
/// shear parameter `phi` = 12 E I / (κ G A L²) and length `l`. The rail of the track
/// model uses the same element in its vertical and lateral planes.
pub fn plane_stiffness(ei: f64, phi: f64, l: f64) -> Mat4 {
    let (a, b, c, d) = (12.0, 6.0 * l, (4.0 + phi) * l * l, (2.0 - phi) * l * l);
    #[rustfmt::skip]
    let kx = Mat4::from_row_slice(&[
          a,   b,  -a,   b,
          b,   c,  -b,   d,
         -a,  -b,   a,  -b,
          b,   d,  -b,   c,
    ]);
    kx * (ei / (l.powi(3) * (1.0 + phi)))
}

/// The consistent translational mass of one plane, element mass `mass_kg`.
pub fn plane_mass(mass_kg: f64, phi: f64, l: f64) -> Mat4 {
    let p2 = phi * phi;
    let m1 = 312.0 + 588.0 * phi + 280.0 * p2;
    let m2 = (44.0 + 77.0 * phi + 35.0 * p2) * l;
    let m3 = 108.0 + 252.0 * phi + 140.0 * p2;
    let m4 = -(26.0 + 63.0 * phi + 35.0 * p2) * l;
    let m5 = (8.0 + 14.0 * phi + 7.0 * p2) * l * l;
    let m6 = -(6.0 + 14.0 * phi + 7.0 * p2) * l * l;
    #[rustfmt::skip]
    let mx = Mat4::from_row_slice(&[
         m1,  m2,  m3,  m4,
         m2,  m5, -m4,  m6,
         m3, -m4,  m1, -m2,
         m4,  m6, -m2,  m5,
    ]);
    mx * (mass_kg / (840.0 * (1.0 + phi).powi(2)))
}

/// Rotary inertia of one plane, ρ I ∫ N_βᵀ N_β dz on [w0, θ0, w1, θ1] with θ = dw/dz,
/// for `rho_i` = ρ I (kg·m).
pub fn plane_rotary(rho_i: f64, phi: f64, l: f64) -> Mat4 {
    let s1 = 36.0;
    let s2 = (3.0 - 15.0 * phi) * l;
    let s3 = (4.0 + 5.0 * phi + 10.0 * phi * phi) * l * l;
    let s4 = (-1.0 - 5.0 * phi + 5.0 * phi * phi) * l * l;
    #[rustfmt::skip]
    let r = Mat4::from_row_slice(&[
         s1,  s2, -s1,  s2,
         s2,  s3, -s2,  s4,
        -s1, -s2,  s1, -s2,
         s2,  s4, -s2,  s3,
    ]);
    r * (rho_i / (30.0 * l * (1.0 + phi).powi(2)))
}


/// Element DOFs of the longitudinal plane (u0, β0, u1, β1), β = du/dz.
const X: [usize; 4] = [0, 3, 4, 7];
/// Element DOFs of the vertical plane (v0, α0, v1, α1), α = −dv/dz.
const Y: [usize; 4] = [1, 2, 5, 6];

fn flip() -> Mat4 {
    Mat4::from_diagonal(&nalgebra::Vector4::new(1.0, -1.0, 1.0, -1.0))
}

/// Places a one-plane matrix (on [w0, θ0, w1, θ1], θ = dw/dz) in both planes:
/// as it is for (u, β), and as T A T for (v, α) since α = −dv/dz.
fn both_planes(a: &Mat4) -> Mat8 {
    let t = flip();
    let ay = t * a * t;
    let mut m = Mat8::zeros();
    for i in 0..4 {
        for j in 0..4 {
            m[(X[i], X[j])] = a[(i, j)];
            m[(Y[i], Y[j])] = ay[(i, j)];
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Case G's axle section (rotor-validation-cases.json): OD 190 / ID 60 mm,
    /// E 2.059e11 Pa, ρ 7860 kg/m³, ν 0.3.
    const OD: f64 = 0.19;
    const ID: f64 = 0.06;
    const A: f64 = 0.02552544031041707;
    const I: f64 = 6.333499877022236e-05;
    const KAPPA: f64 = 0.7258521284731193;
    const E: f64 = 2.059e11;
    const G_SHEAR: f64 = 79192307692.3077;
    const RHO: f64 = 7860.0;

    fn axle() -> (ShaftElement, Material) {
        (
            ShaftElement { length_m: 0.25, outer_diameter_m: OD, inner_diameter_m: ID },
            Material { density_kg_m3: RHO, youngs_modulus_pa: E, poisson_ratio: 0.3 },
        )
    }

    fn effects(shear: bool, rotary: bool) -> Effects {
        Effects { shear_deformation: shear, rotary_inertia: rotary, gyroscopic: true }
    }

    /// The lateral stiffness on [u0, v0, α0, β0, u1, v1, α1, β1] from the
    /// one-plane entries a (force per translation), b (force per rotation), c
    /// (moment per own rotation), d (moment per the other end's rotation): the
    /// (u, β) plane as in the textbook (β = du/dz), the (v, α) plane with the sign
    /// of b flipped (α = −dv/dz).
    #[rustfmt::skip]
    fn lateral(a: f64, b: f64, c: f64, d: f64) -> [[f64; 8]; 8] {
        [
            [  a, 0.0, 0.0,   b,  -a, 0.0, 0.0,   b],
            [0.0,   a,  -b, 0.0, 0.0,  -a,  -b, 0.0],
            [0.0,  -b,   c, 0.0, 0.0,   b,   d, 0.0],
            [  b, 0.0, 0.0,   c,  -b, 0.0, 0.0,   d],
            [ -a, 0.0, 0.0,  -b,   a, 0.0, 0.0,  -b],
            [0.0,  -a,   b, 0.0, 0.0,   a,   b, 0.0],
            [0.0,  -b,   d, 0.0, 0.0,   b,   c, 0.0],
            [  b, 0.0, 0.0,   d,  -b, 0.0, 0.0,   c],
        ]
    }

    fn worst_relative(k: &Mat8, want: &[[f64; 8]; 8]) -> f64 {
        let scale = want.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut worst: f64 = 0.0;
        for i in 0..8 {
            for j in 0..8 {
                worst = worst.max((k[(i, j)] - want[i][j]).abs() / scale);
            }
        }
        worst
    }

    #[test]
    fn euler_bernoulli_stiffness_has_the_textbook_entries() {
        // Shear off: 12EI/L³, 6EI/L², 4EI/L, 2EI/L (Friswell et al. 2010, eq. 5.53).
        let (e, mat) = axle();
        let l = e.length_m;
        let ei = E * I;
        let want = lateral(12.0 * ei / l.powi(3), 6.0 * ei / l.powi(2), 4.0 * ei / l, 2.0 * ei / l);
        for rotary in [false, true] {
            let worst = worst_relative(&e.stiffness(&mat, effects(false, rotary)), &want);
            // Achieved 0 (case G's I and the code's π(OD⁴ − ID⁴)/64 agree to the bit).
            assert!(worst < 1e-15, "Euler–Bernoulli stiffness off by {worst:e}");
        }
    }

    #[test]
    fn timoshenko_stiffness_divides_by_one_plus_phi() {
        // φ = 12EI/(κGAL²) with case G's κ, A, I, G; then 12, 6L, (4 + φ)L², (2 − φ)L²
        // times EI/(L³(1 + φ)) (Friswell et al. 2010, eq. 5.69).
        let (e, mat) = axle();
        let l = e.length_m;
        let phi = 12.0 * E * I / (KAPPA * G_SHEAR * A * l * l);
        let got = e.shear_parameter(&mat, effects(true, true));
        // Achieved 0.
        assert!((got - phi).abs() / phi < 1e-15, "φ = {got}, closed form {phi}");
        assert_eq!(e.shear_parameter(&mat, effects(false, true)), 0.0);
        let s = E * I / (l.powi(3) * (1.0 + phi));
        let want = lateral(12.0 * s, 6.0 * l * s, (4.0 + phi) * l * l * s, (2.0 - phi) * l * l * s);
        let worst = worst_relative(&e.stiffness(&mat, effects(true, true)), &want);
        // Achieved 0.
        assert!(worst < 1e-15, "Timoshenko stiffness off by {worst:e}");
    }

    /// The element's DOF vectors of a rigid motion: translation by one metre, or a
    /// tilt of one radian about the element's middle, in one plane.
    fn rigid(plane_u: bool, tilt: bool, l: f64) -> nalgebra::SVector<f64, 8> {
        let mut q = nalgebra::SVector::<f64, 8>::zeros();
        let (w, th, sign) = if plane_u { (0, 3, 1.0) } else { (1, 2, -1.0) };
        if tilt {
            // u = (z − L/2) β with β = 1; v = −(z − L/2) α with α = 1.
            q[w] = -sign * l / 2.0;
            q[w + 4] = sign * l / 2.0;
            q[th] = 1.0;
            q[th + 4] = 1.0;
        } else {
            q[w] = 1.0;
            q[w + 4] = 1.0;
        }
        q
    }

    #[test]
    fn consistent_mass_has_the_rigid_body_inertias() {
        // A rigid translation carries the element's mass ρAL; a rigid tilt about the
        // middle ρAL³/12 (translation) plus ρIL (rotary inertia), in both planes and
        // with or without shear (closed forms of a uniform bar).
        let (e, mat) = axle();
        let l = e.length_m;
        let mut worst: f64 = 0.0;
        for shear in [false, true] {
            for rotary in [false, true] {
                let m = e.mass(&mat, effects(shear, rotary));
                for plane_u in [true, false] {
                    let q = rigid(plane_u, false, l);
                    let mass = (q.transpose() * m * q)[(0, 0)];
                    worst = worst.max((mass - RHO * A * l).abs() / (RHO * A * l));
                    let q = rigid(plane_u, true, l);
                    let tilt = (q.transpose() * m * q)[(0, 0)];
                    let want = RHO * A * l.powi(3) / 12.0 + if rotary { RHO * I * l } else { 0.0 };
                    worst = worst.max((tilt - want).abs() / want);
                }
            }
        }
        // (The translation's qᵀ M q is the sum of the translational block's entries.)
        // Achieved 4.3e-16.
        assert!(worst < 4e-15, "rigid-body inertia off by {worst:e}");
    }

    #[test]
    fn gyroscopic_is_skew_and_spins_the_polar_inertia() {
        // Skew-symmetric; zero on rigid translations; on rigid tilts α = 1 and β = 1
        // it gives +Ip of the element, Ip = ρ J L = 2 ρ I L, with the sign of a
        // disk's G[α, β] = +Ip (the conventions of rotor-validation-cases.json).
        let (e, mat) = axle();
        let l = e.length_m;
        for shear in [false, true] {
            let g = e.gyroscopic(&mat, effects(shear, true));
            assert_eq!(g, -g.transpose());
            let (tu, tv) = (rigid(true, false, l), rigid(false, false, l));
            let (bu, av) = (rigid(true, true, l), rigid(false, true, l));
            let moment = (av.transpose() * g * bu)[(0, 0)];
            let ip = 2.0 * RHO * I * l;
            // Achieved 1.1e-16.
            assert!((moment - ip).abs() / ip < 1e-15, "shear {shear}: αᵀ G β = {moment}, 2ρIL = {ip}");
            assert!((tv.transpose() * g * tu)[(0, 0)].abs() < 1e-14 * ip);
            assert!((av.transpose() * g * tu)[(0, 0)].abs() < 1e-14 * ip);
            // Proportional to ρ: twice the density, twice the matrix, exactly.
            let heavy = Material { density_kg_m3: 2.0 * RHO, ..mat };
            assert_eq!(e.gyroscopic(&heavy, effects(shear, true)), g * 2.0);
        }
        let off = Effects { gyroscopic: false, ..effects(true, true) };
        assert_eq!(e.gyroscopic(&mat, off), Mat8::zeros());
    }
}
