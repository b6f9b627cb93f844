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
