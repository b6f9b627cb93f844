//! Rigid disk at a node (a wheel, a brake disc): mass, diametral and polar
//! inertia, and a mass eccentricity for the unbalance force m e Ω², where m is
//! the mass that carries the eccentricity ([`Disk::unbalance_mass_kg`]).

use std::f64::consts::PI;

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

pub type Mat4 = SMatrix<f64, 4, 4>;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Disk {
    pub node: usize,
    pub mass_kg: f64,
    pub polar_inertia_kg_m2: f64,
    pub diametral_inertia_kg_m2: f64,
    #[serde(default)]
    pub eccentricity_m: f64,
    /// The mass whose centre sits `eccentricity_m` off the axis, kg, when it is more
    /// than the disk's own: a wheel whose hub ring is modelled as part of the axle
    /// (the default wheelset: the rigid disk is 286.8 kg, the wheel that is out of
    /// balance 350 kg). None: the disk's mass.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unbalance_mass_kg: Option<f64>,
}

impl Disk {
    /// A uniform annular disk from its drawing: width, bore and outer diameter
    /// (ROSS's DiskElement.from_geometry): m = ρ π w (OD² − ID²)/4,
    /// Ip = m (OD² + ID²)/8, Id = Ip/2 + m w²/12.
    pub fn from_geometry(node: usize, density_kg_m3: f64, width_m: f64, inner_diameter_m: f64, outer_diameter_m: f64) -> Self {
        let m = density_kg_m3 * PI * width_m * (outer_diameter_m.powi(2) - inner_diameter_m.powi(2)) / 4.0;
        let ip = m * (outer_diameter_m.powi(2) + inner_diameter_m.powi(2)) / 8.0;
        let id = ip / 2.0 + m * width_m.powi(2) / 12.0;
        Self { node, mass_kg: m, polar_inertia_kg_m2: ip, diametral_inertia_kg_m2: id, eccentricity_m: 0.0, unbalance_mass_kg: None }
    }

    /// The mass of the unbalance m e Ω², kg: `unbalance_mass_kg`, or the disk's mass.
    pub fn unbalance_mass_kg(&self) -> f64 {
        self.unbalance_mass_kg.unwrap_or(self.mass_kg)
    }

    /// Mass matrix on [u, v, α, β].
    pub fn mass(&self) -> Mat4 {
        Mat4::from_diagonal(&nalgebra::Vector4::new(
            self.mass_kg,
            self.mass_kg,
            self.diametral_inertia_kg_m2,
            self.diametral_inertia_kg_m2,
        ))
    }

    /// Gyroscopic matrix per unit spin speed: G[α, β] = Ip, G[β, α] = −Ip.
    pub fn gyroscopic(&self) -> Mat4 {
        let mut g = Mat4::zeros();
        g[(2, 3)] = self.polar_inertia_kg_m2;
        g[(3, 2)] = -self.polar_inertia_kg_m2;
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_geometry_matches_ross() {
        // ROSS DiskElement.from_geometry(0, steel, 0.07, 0.05, 0.28): Ip = 0.32956362…,
        // m = 32.58972765, Id = 0.17808928 (rotor-validation-cases.json, case B).
        let d = Disk::from_geometry(0, 7810.0, 0.07, 0.05, 0.28);
        assert!((d.mass_kg - 32.58972765304033).abs() < 1e-9);
        assert!((d.polar_inertia_kg_m2 - 0.32956362089137037).abs() < 1e-12);
        assert!((d.diametral_inertia_kg_m2 - 0.17808928257067666).abs() < 1e-12);
    }
}
