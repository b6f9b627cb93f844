//! The rotor model file (JSON, SI units) and its validation. The page saves and
//! loads the same file; `wheel-polygon default-model` prints the default one.
//!
//! Node i is the left end of shaft element i; nodes run 0 … number of elements.

use serde::{Deserialize, Serialize};

use super::shaft::{Effects, Material};
use super::{Disk, ShaftElement, Support};
use crate::error::{Error, Errors};
use crate::limits::Limit;

/// Most shaft elements a model may have: 60 elements are 244 degrees of freedom,
/// whose solve takes about 0.1 s natively (100 elements took 0.4 s), so the page
/// stays responsive; the reference cases need at most 48 and the default wheelset 14.
pub const MAX_ELEMENTS: usize = 60;

/// Rayleigh damping of the shaft elements: C_e = α M_e + β K_e.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProportionalDamping {
    /// α, 1/s.
    pub mass_coefficient_per_s: f64,
    /// β, s.
    pub stiffness_coefficient_s: f64,
}

/// The damping of one of the model's modes, as a ratio of critical: the mode is the
/// model's own undamped standstill mode of that name (as the modal solver names it,
/// "vertical bending 3"), found among the lowest
/// [`crate::rotor::calibration::MODES_SEARCHED`]. Added to C as
/// M φ (2 ζ ω / φᵀ M φ) φᵀ M, which damps that mode at ζ and leaves the other
/// standstill modes' damping as it was (they are M-orthogonal to φ).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalDamping {
    pub mode: String,
    pub damping_ratio: f64,
}

/// Most modes given their own damping.
pub const MAX_MODAL_DAMPING: usize = 24;

/// A sourced structural damping ratio of a wheelset's modes: 0.5 %. Secondary sources
/// (../shared/reference/domain.md, "Damping"; neither read in full): measured ratios below 2 %
/// for the first torsion and bending modes (Chaar, KTH thesis TRITA AVE 2007:17, §2.1) and
/// 0.1–1.0 % for wheelset modes (Jin et al., Proc. IMechE F 230(3), 2016). The paper gives none,
/// and zero is not defensible (the creep law alone damps the 580 Hz mode by ζ ≈ 0.08 % at
/// 300 km/h), but the default model keeps the paper's 0 ([`PAPER_STRUCTURAL_DAMPING_RATIO`])
/// until the growth it predicts is re-validated on damped modes (issue 25; docs/defaults.md).
pub const SOURCED_STRUCTURAL_DAMPING_RATIO: f64 = 0.005;
/// The paper's structural damping: none. The default model's and a model file's without the field.
pub const PAPER_STRUCTURAL_DAMPING_RATIO: f64 = 0.0;
/// The range of the structural damping ratio every feedback growth rate is also reported
/// for (low, high): the ends of the published range above.
pub const STRUCTURAL_DAMPING_RANGE: (f64, f64) = (0.001, 0.02);

fn default_structural_damping() -> f64 {
    PAPER_STRUCTURAL_DAMPING_RATIO
}

fn is_paper_structural_damping(z: &f64) -> bool {
    *z == PAPER_STRUCTURAL_DAMPING_RATIO
}

fn yes() -> bool {
    true
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorModel {
    pub name: String,
    pub material: Material,
    #[serde(default = "yes")]
    pub shear_deformation: bool,
    #[serde(default = "yes")]
    pub rotary_inertia: bool,
    #[serde(default = "yes")]
    pub gyroscopic: bool,
    pub shaft: Vec<ShaftElement>,
    #[serde(default)]
    pub disks: Vec<Disk>,
    #[serde(default)]
    pub supports: Vec<Support>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub proportional_damping: Option<ProportionalDamping>,
    /// Damping of chosen modes, which then take it instead of the structural ratio.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub modal_damping: Vec<ModalDamping>,
    /// Structural damping ratio of each of the model's lowest modes on its supports (the
    /// modes `modal_damping` names take theirs): the paper's 0 when a model file leaves it
    /// out; [`SOURCED_STRUCTURAL_DAMPING_RATIO`] is the published value.
    #[serde(default = "default_structural_damping", skip_serializing_if = "is_paper_structural_damping")]
    pub structural_damping_ratio: f64,
    /// Free text: where the numbers come from.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub notes: String,
}

// At least 1 kg/m³: fuzzing found that 1e-300 passes "above 0" and drives every
// solve at speed to the eigen solver's iteration cap (docs/hardening.md).
const DENSITY: Limit = Limit { what: "density", unit: "kg/m³", min: 1.0, max: 1e5, min_inclusive: true };
const YOUNGS: Limit = Limit { what: "Young's modulus", unit: "Pa", min: 0.0, max: 1e13, min_inclusive: false };
const POISSON: Limit = Limit { what: "Poisson's ratio", unit: "", min: 0.0, max: 0.499, min_inclusive: true };
const LENGTH: Limit = Limit { what: "length", unit: "m", min: 0.0, max: 100.0, min_inclusive: false };
const OUTER: Limit = Limit { what: "outer diameter", unit: "m", min: 0.0, max: 10.0, min_inclusive: false };
const INNER: Limit = Limit { what: "inner diameter", unit: "m", min: 0.0, max: 10.0, min_inclusive: true };
const MASS: Limit = Limit { what: "mass", unit: "kg", min: 0.0, max: 1e6, min_inclusive: true };
const INERTIA: Limit = Limit { what: "inertia", unit: "kg·m²", min: 0.0, max: 1e6, min_inclusive: true };
const ECCENTRICITY: Limit = Limit { what: "eccentricity", unit: "m", min: 0.0, max: 0.1, min_inclusive: true };
const STIFFNESS: Limit = Limit { what: "stiffness", unit: "N/m", min: 0.0, max: 1e16, min_inclusive: true };
const CROSS_STIFFNESS: Limit = Limit { what: "cross-coupled stiffness", unit: "N/m", min: -1e16, max: 1e16, min_inclusive: true };
const DAMPING: Limit = Limit { what: "damping", unit: "N·s/m", min: 0.0, max: 1e12, min_inclusive: true };
const ALPHA: Limit = Limit { what: "mass-proportional damping α", unit: "1/s", min: 0.0, max: 1e4, min_inclusive: true };
const BETA: Limit = Limit { what: "stiffness-proportional damping β", unit: "s", min: 0.0, max: 1.0, min_inclusive: true };
const MODAL_ZETA: Limit = Limit { what: "modal damping ratio", unit: "", min: 0.0, max: 0.5, min_inclusive: true };

/// Checks one value; the message starts with the field's path in the file.
fn check(errors: &mut Vec<Error>, field: String, limit: &Limit, value: f64) {
    if let Err(e) = limit.check(&field, value) {
        errors.push(Error::new(&field, format!("{field}: {}", e.message)));
    }
}

impl RotorModel {
    pub fn effects(&self) -> Effects {
        Effects {
            shear_deformation: self.shear_deformation,
            rotary_inertia: self.rotary_inertia,
            gyroscopic: self.gyroscopic,
        }
    }

    pub fn node_count(&self) -> usize {
        self.shaft.len() + 1
    }

    /// Axial position of each node from node 0, m.
    pub fn node_positions_m(&self) -> Vec<f64> {
        let mut z = vec![0.0];
        for e in &self.shaft {
            z.push(z.last().copied().unwrap_or(0.0) + e.length_m);
        }
        z
    }

    /// Checks every number and every node reference; all problems are reported.
    /// Whether the model damps its modes (structurally or by name): the assembly then adds
    /// their damping matrix ([`crate::rotor::assembly::modal_damping_matrix`]).
    pub fn damps_modes(&self) -> bool {
        self.structural_damping_ratio > 0.0 || !self.modal_damping.is_empty()
    }

    pub fn validate(&self) -> Result<(), Errors> {
        let mut e = Vec::new();
        let m = &self.material;
        check(&mut e, "material.density_kg_m3".into(), &DENSITY, m.density_kg_m3);
        check(&mut e, "material.youngs_modulus_pa".into(), &YOUNGS, m.youngs_modulus_pa);
        check(&mut e, "material.poisson_ratio".into(), &POISSON, m.poisson_ratio);
        if self.shaft.is_empty() {
            e.push(Error::new("shaft", "shaft: the model needs at least one shaft element"));
        }
        if self.shaft.len() > MAX_ELEMENTS {
            e.push(Error::new(
                "shaft",
                format!("shaft: at most {MAX_ELEMENTS} shaft elements, got {}", self.shaft.len()),
            ));
        }
        for (i, s) in self.shaft.iter().enumerate().take(MAX_ELEMENTS + 1) {
            check(&mut e, format!("shaft[{i}].length_m"), &LENGTH, s.length_m);
            check(&mut e, format!("shaft[{i}].outer_diameter_m"), &OUTER, s.outer_diameter_m);
            check(&mut e, format!("shaft[{i}].inner_diameter_m"), &INNER, s.inner_diameter_m);
            if s.inner_diameter_m.is_finite() && s.outer_diameter_m.is_finite() && s.inner_diameter_m >= s.outer_diameter_m {
                e.push(Error::new(
                    &format!("shaft[{i}].inner_diameter_m"),
                    format!(
                        "shaft[{i}].inner_diameter_m: inner diameter ({} m) must be smaller than the outer diameter ({} m)",
                        s.inner_diameter_m, s.outer_diameter_m
                    ),
                ));
            }
        }
        let nodes = self.node_count();
        let node_ok = |e: &mut Vec<Error>, field: String, node: usize| {
            if node >= nodes {
                e.push(Error::new(
                    &field,
                    format!("{field}: node must be between 0 and {} (the model has {nodes} nodes), got {node}", nodes - 1),
                ));
            }
        };
        for (i, d) in self.disks.iter().enumerate() {
            node_ok(&mut e, format!("disks[{i}].node"), d.node);
            check(&mut e, format!("disks[{i}].mass_kg"), &MASS, d.mass_kg);
            check(&mut e, format!("disks[{i}].polar_inertia_kg_m2"), &INERTIA, d.polar_inertia_kg_m2);
            check(&mut e, format!("disks[{i}].diametral_inertia_kg_m2"), &INERTIA, d.diametral_inertia_kg_m2);
            check(&mut e, format!("disks[{i}].eccentricity_m"), &ECCENTRICITY, d.eccentricity_m);
            if let Some(m) = d.unbalance_mass_kg {
                check(&mut e, format!("disks[{i}].unbalance_mass_kg"), &MASS, m);
            }
        }
        for (i, s) in self.supports.iter().enumerate() {
            node_ok(&mut e, format!("supports[{i}].node"), s.node);
            for (name, limit, v) in [
                ("stiffness_longitudinal_n_m", &STIFFNESS, s.stiffness_longitudinal_n_m),
                ("stiffness_vertical_n_m", &STIFFNESS, s.stiffness_vertical_n_m),
                ("damping_longitudinal_n_s_m", &DAMPING, s.damping_longitudinal_n_s_m),
                ("damping_vertical_n_s_m", &DAMPING, s.damping_vertical_n_s_m),
                ("stiffness_longitudinal_vertical_n_m", &CROSS_STIFFNESS, s.stiffness_longitudinal_vertical_n_m),
                ("stiffness_vertical_longitudinal_n_m", &CROSS_STIFFNESS, s.stiffness_vertical_longitudinal_n_m),
            ] {
                check(&mut e, format!("supports[{i}].{name}"), limit, v);
            }
        }
        if let Some(p) = self.proportional_damping {
            check(&mut e, "proportional_damping.mass_coefficient_per_s".into(), &ALPHA, p.mass_coefficient_per_s);
            check(&mut e, "proportional_damping.stiffness_coefficient_s".into(), &BETA, p.stiffness_coefficient_s);
        }
        if self.modal_damping.len() > MAX_MODAL_DAMPING {
            e.push(Error::new("modal_damping", format!("modal_damping: at most {MAX_MODAL_DAMPING} modes, got {}", self.modal_damping.len())));
        }
        check(&mut e, "structural_damping_ratio".into(), &MODAL_ZETA, self.structural_damping_ratio);
        for (i, d) in self.modal_damping.iter().enumerate() {
            check(&mut e, format!("modal_damping[{i}].damping_ratio"), &MODAL_ZETA, d.damping_ratio);
            if crate::rotor::modal::ModeKey::parse(&d.mode).is_none() {
                e.push(Error::new(
                    &format!("modal_damping[{i}].mode"),
                    format!("modal_damping[{i}].mode: '{}' is not a mode name (like 'vertical bending 3' or 'longitudinal disk rocking 1')", d.mode),
                ));
            } else if self.modal_damping[..i].iter().any(|o| o.mode == d.mode) {
                e.push(Error::new(&format!("modal_damping[{i}].mode"), format!("modal_damping[{i}].mode: '{}' is given twice", d.mode)));
            }
        }
        if e.is_empty() {
            Ok(())
        } else {
            Err(Errors(e))
        }
    }
}

/// A free shaft for the crate's tests: Timoshenko elements, gyroscopic, no disks,
/// supports or damping.
#[cfg(test)]
pub(crate) fn free_shaft(name: &str, material: Material, shaft: Vec<ShaftElement>) -> RotorModel {
    RotorModel {
        name: name.into(),
        material,
        shear_deformation: true,
        rotary_inertia: true,
        gyroscopic: true,
        shaft,
        disks: vec![],
        supports: vec![],
        proportional_damping: None,
        modal_damping: Vec::new(),
        structural_damping_ratio: 0.0,
        notes: String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny() -> RotorModel {
        let steel = Material { density_kg_m3: 7810.0, youngs_modulus_pa: 2.11e11, poisson_ratio: 0.3 };
        free_shaft("t", steel, vec![ShaftElement { length_m: 0.5, outer_diameter_m: 0.05, inner_diameter_m: 0.0 }; 2])
    }

    #[test]
    fn element_count_is_bounded() {
        let mut m = tiny();
        m.shaft = vec![m.shaft[0]; MAX_ELEMENTS + 1];
        let e = m.validate().unwrap_err();
        assert!(e.to_string().contains("at most 60 shaft elements, got 61"), "{e}");
        m.shaft.truncate(MAX_ELEMENTS);
        assert!(m.validate().is_ok());
    }

    #[test]
    fn bad_values_name_their_field() {
        let mut m = tiny();
        m.shaft[1].inner_diameter_m = 0.06;
        m.shaft[0].length_m = -1.0;
        m.disks.push(Disk { node: 7, mass_kg: 1.0, polar_inertia_kg_m2: 0.0, diametral_inertia_kg_m2: 0.0, eccentricity_m: 0.0, unbalance_mass_kg: None });
        let e = m.validate().unwrap_err();
        let fields: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(fields, vec!["shaft[0].length_m", "shaft[1].inner_diameter_m", "disks[0].node"]);
        assert!(e.0[2].message.contains("between 0 and 2"), "{}", e.0[2].message);
    }

    #[test]
    fn density_below_one_kg_per_m3_is_refused() {
        // Regression of a fuzz-found fix (docs/hardening.md): 1e-300 kg/m³ passed
        // "above 0" and drove every solve at speed to the eigen solver's 10,000
        // sweeps. The limit is 1 kg/m³, inclusive.
        for density in [1e-300, 0.5, 0.0, -1.0, f64::NAN] {
            let mut m = tiny();
            m.material.density_kg_m3 = density;
            let e = m.validate().unwrap_err();
            assert_eq!(e.0.len(), 1, "{e}");
            assert_eq!(e.0[0].field, "material.density_kg_m3");
            assert!(e.0[0].message.starts_with("material.density_kg_m3: density must be"), "{}", e.0[0].message);
        }
        for density in [1.0, 7810.0, 1e5] {
            let mut m = tiny();
            m.material.density_kg_m3 = density;
            assert!(m.validate().is_ok(), "{density}");
        }
        let mut m = tiny();
        m.material.density_kg_m3 = 1.0000001e5;
        assert_eq!(m.validate().unwrap_err().0[0].field, "material.density_kg_m3");
    }
}
