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
        let l = self.length_m;
        let (a, b, c, d) = (12.0, 6.0 * l, (4.0 + phi) * l * l, (2.0 - phi) * l * l);
        #[rustfmt::skip]
        let kx = Mat4::from_row_slice(&[
              a,   b,  -a,   b,
              b,   c,  -b,   d,
             -a,  -b,   a,  -b,
              b,   d,  -b,   c,
        ]);
        both_planes(&(kx * (mat.youngs_modulus_pa * self.second_moment_m4() / (l.powi(3) * (1.0 + phi)))))
    }

    /// Consistent mass matrix: translational inertia, plus rotary inertia if enabled.
    pub fn mass(&self, mat: &Material, fx: Effects) -> Mat8 {
        let phi = self.shear_parameter(mat, fx);
        let l = self.length_m;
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
        let mut mx = mx * (self.mass_kg(mat) / (840.0 * (1.0 + phi).powi(2)));
        if fx.rotary_inertia {
            mx += self.rotary(mat, phi);
        }
        both_planes(&mx)
    }

    /// Rotary inertia of one plane, ρ I ∫ N_βᵀ N_β dz on [w0, θ0, w1, θ1] with θ = dw/dz.
    fn rotary(&self, mat: &Material, phi: f64) -> Mat4 {
        let l = self.length_m;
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
        r * (mat.density_kg_m3 * self.second_moment_m4() / (30.0 * l * (1.0 + phi).powi(2)))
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

type Mat4 = SMatrix<f64, 4, 4>;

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
