//! The paper's wheelset (Table 2) as a rotor model, with the values the paper
//! leaves out as named, documented parameters (docs/wheelset.md).

use serde::{Deserialize, Serialize};

use super::model::RotorModel;
use super::shaft::Material;
use super::{Disk, ShaftElement, Support};

/// Everything that defines the default wheelset. Paper values are marked; the
/// others are sourced in docs/wheelset.md with their effect on the frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WheelsetParameters {
    /// Axle outer diameter, m (paper, Table 2: 190 mm).
    pub axle_outer_diameter_m: f64,
    /// Axle bore, m (paper, Table 2: 60 mm).
    pub axle_inner_diameter_m: f64,
    /// Journal centre distance, m (paper, Table 2: 1956 mm).
    pub journal_distance_m: f64,
    /// Rolling-circle distance, m (paper, Table 2: 1493 mm).
    pub rolling_circle_distance_m: f64,
    /// Track stiffness under each wheel, vertical, N/m (paper, Table 2: 20 MN/m).
    pub track_stiffness_vertical_n_m: f64,
    /// Track stiffness under each wheel, longitudinal, N/m.
    pub track_stiffness_longitudinal_n_m: f64,
    /// Journal support stiffness in both directions, N/m ("hinged": very stiff).
    pub journal_stiffness_n_m: f64,
    /// The whole wheel (hub, web, rim), kg and kg·m².
    pub wheel_mass_kg: f64,
    pub wheel_polar_inertia_kg_m2: f64,
    pub wheel_diametral_inertia_kg_m2: f64,
    /// Axle-mounted brake discs, spaced evenly between the wheels.
    pub brake_disc_count: u32,
    pub brake_disc_mass_kg: f64,
    pub brake_disc_polar_inertia_kg_m2: f64,
    pub brake_disc_diametral_inertia_kg_m2: f64,
    /// Length of the wheel hub on its seat, centred on the rolling circle, m.
    pub hub_length_m: f64,
    /// Outer diameter of the hub, m. The press-fitted hub bends with the axle, so
    /// the seat is an axle section of this diameter; the hub's own mass and
    /// inertia are taken out of the rigid wheel disk so nothing is counted twice.
    /// Equal to the axle diameter, it leaves the hub out (the paper's
    /// equal-diameter axle).
    pub hub_outer_diameter_m: f64,
    /// Elements between a journal and its wheel seat, and between the wheel seats
    /// (each wheel seat has two).
    pub elements_journal_to_seat: u32,
    pub elements_between_seats: u32,
    /// Steel (paper, Table 2): 7860 kg/m³, 2.059e11 Pa, 0.3.
    pub density_kg_m3: f64,
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
}

/// The hub diameter that puts the third vertical bending mode at the paper's
/// 581.6 Hz, found with `calibration::calibrate` (tests/wheelset.rs repeats it).
pub const HUB_OUTER_DIAMETER_M: f64 = 0.2954;

impl Default for WheelsetParameters {
    fn default() -> Self {
        Self {
            axle_outer_diameter_m: 0.190,
            axle_inner_diameter_m: 0.060,
            journal_distance_m: 1.956,
            rolling_circle_distance_m: 1.493,
            track_stiffness_vertical_n_m: 20e6,
            track_stiffness_longitudinal_n_m: 0.0,
            journal_stiffness_n_m: 1e12,
            wheel_mass_kg: 350.0,
            wheel_polar_inertia_kg_m2: 45.0,
            wheel_diametral_inertia_kg_m2: 23.0,
            brake_disc_count: 0,
            brake_disc_mass_kg: 115.0,
            brake_disc_polar_inertia_kg_m2: 7.0,
            brake_disc_diametral_inertia_kg_m2: 3.6,
            hub_length_m: 0.20,
            hub_outer_diameter_m: HUB_OUTER_DIAMETER_M,
            elements_journal_to_seat: 1,
            elements_between_seats: 8,
            density_kg_m3: 7860.0,
            youngs_modulus_pa: 2.059e11,
            poisson_ratio: 0.3,
        }
    }
}

impl WheelsetParameters {
    /// Node numbers of the left and right wheel.
    pub fn wheel_nodes(&self) -> [usize; 2] {
        let a = self.elements_journal_to_seat.max(1) as usize;
        let b = self.elements_between_seats.max(1) as usize;
        [a + 1, a + 3 + b]
    }

    /// Mass, polar and diametral inertia of the hub ring that the seat section adds
    /// beyond the plain axle (a tube from the axle's to the hub's diameter).
    pub fn hub_share(&self) -> (f64, f64, f64) {
        let (ro, ri, l) = (0.5 * self.hub_outer_diameter_m, 0.5 * self.axle_outer_diameter_m, self.hub_length_m);
        let m = self.density_kg_m3 * std::f64::consts::PI * (ro * ro - ri * ri) * l;
        let ip = 0.5 * m * (ro * ro + ri * ri);
        let id = m * (3.0 * (ro * ro + ri * ri) + l * l) / 12.0;
        (m, ip, id)
    }

    /// Builds the rotor model: journal, wheel seat (two elements, the wheel at its
    /// middle node), the axle body between the seats, wheel seat, journal.
    pub fn model(&self) -> RotorModel {
        let a = self.elements_journal_to_seat.max(1) as usize;
        let b = self.elements_between_seats.max(1) as usize;
        let seat = self.hub_length_m;
        let overhang = 0.5 * (self.journal_distance_m - self.rolling_circle_distance_m) - 0.5 * seat;
        let body = self.rolling_circle_distance_m - seat;
        let section = |len: f64, od: f64| ShaftElement {
            length_m: len,
            outer_diameter_m: od,
            inner_diameter_m: self.axle_inner_diameter_m,
        };
        let od = self.axle_outer_diameter_m;
        let sd = self.hub_outer_diameter_m;
        let mut shaft = Vec::new();
        shaft.extend(std::iter::repeat_n(section(overhang / a as f64, od), a));
        shaft.extend(std::iter::repeat_n(section(seat / 2.0, sd), 2));
        shaft.extend(std::iter::repeat_n(section(body / b as f64, od), b));
        shaft.extend(std::iter::repeat_n(section(seat / 2.0, sd), 2));
        shaft.extend(std::iter::repeat_n(section(overhang / a as f64, od), a));
        let last = shaft.len();
        let [w0, w1] = self.wheel_nodes();
        let (hub_m, hub_ip, hub_id) = self.hub_share();
        let wheel = |node| Disk {
            node,
            mass_kg: self.wheel_mass_kg - hub_m,
            polar_inertia_kg_m2: self.wheel_polar_inertia_kg_m2 - hub_ip,
            diametral_inertia_kg_m2: self.wheel_diametral_inertia_kg_m2 - hub_id,
            eccentricity_m: 0.0,
            // The whole wheel (hub, web, rim) is what is out of balance, not the
            // disk left after the hub ring moved into the axle.
            unbalance_mass_kg: Some(self.wheel_mass_kg),
        };
        let mut disks = vec![wheel(w0), wheel(w1)];
        let n = self.brake_disc_count as usize;
        for k in 0..n {
            // Evenly spaced between the wheels, on the nearest node.
            let pos = (w0 + 1) as f64 + (k as f64 + 1.0) * b as f64 / (n as f64 + 1.0);
            disks.push(Disk {
                node: pos.round() as usize,
                mass_kg: self.brake_disc_mass_kg,
                polar_inertia_kg_m2: self.brake_disc_polar_inertia_kg_m2,
                diametral_inertia_kg_m2: self.brake_disc_diametral_inertia_kg_m2,
                eccentricity_m: 0.0,
                unbalance_mass_kg: None,
            });
        }
        let journal = |node| Support {
            node,
            stiffness_longitudinal_n_m: self.journal_stiffness_n_m,
            stiffness_vertical_n_m: self.journal_stiffness_n_m,
            damping_longitudinal_n_s_m: 0.0,
            damping_vertical_n_s_m: 0.0,
            stiffness_longitudinal_vertical_n_m: 0.0,
            stiffness_vertical_longitudinal_n_m: 0.0,
        };
        let track = |node| Support {
            node,
            stiffness_longitudinal_n_m: self.track_stiffness_longitudinal_n_m,
            stiffness_vertical_n_m: self.track_stiffness_vertical_n_m,
            damping_longitudinal_n_s_m: 0.0,
            damping_vertical_n_s_m: 0.0,
            stiffness_longitudinal_vertical_n_m: 0.0,
            stiffness_vertical_longitudinal_n_m: 0.0,
        };
        RotorModel {
            name: "High-speed wheelset after the paper's Table 2".into(),
            material: Material {
                density_kg_m3: self.density_kg_m3,
                youngs_modulus_pa: self.youngs_modulus_pa,
                poisson_ratio: self.poisson_ratio,
            },
            shear_deformation: true,
            rotary_inertia: true,
            gyroscopic: true,
            shaft,
            disks,
            supports: vec![journal(0), track(w0), track(w1), journal(last)],
            proportional_damping: None,
            modal_damping: Vec::new(),
            structural_damping_ratio: crate::rotor::model::PAPER_STRUCTURAL_DAMPING_RATIO,
            notes: "Axle, journals, rolling circles, track stiffness and steel from the paper's Table 2; wheel and \
                    brake-disc masses and inertias and the support model are documented choices (docs/wheelset.md)."
                .into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brake_discs_are_evenly_spaced_between_the_wheels() {
        // n discs divide the span between the wheel seats into n + 1 equal parts: disc k
        // sits at z_w0 + (k + 1)(z_w1 − z_w0)/(n + 1), on the nearest node (within half an
        // element of it).
        for n in [1u32, 2, 3] {
            let p = WheelsetParameters { brake_disc_count: n, ..WheelsetParameters::default() };
            let m = p.model();
            let z: Vec<f64> = std::iter::once(0.0).chain(m.shaft.iter().scan(0.0, |z, e| { *z += e.length_m; Some(*z) })).collect();
            let [w0, w1] = p.wheel_nodes();
            let discs: Vec<&Disk> = m.disks.iter().filter(|d| d.mass_kg == p.brake_disc_mass_kg).collect();
            assert_eq!(discs.len(), n as usize);
            for (k, d) in discs.iter().enumerate() {
                let want = z[w0] + (k as f64 + 1.0) * (z[w1] - z[w0]) / (f64::from(n) + 1.0);
                let half = m.shaft[d.node.min(m.shaft.len() - 1)].length_m / 2.0 + m.shaft[d.node.saturating_sub(1)].length_m / 2.0;
                assert!((z[d.node] - want).abs() <= half, "{n} discs, disc {k}: node at {} m, wanted {want} m", z[d.node]);
            }
        }
    }
}
