//! The rotor model as the page's editing tables show it: lengths in mm,
//! stiffness in MN/m, damping in kN·s/m, Young's modulus in GPa. Converting here
//! keeps the page's JavaScript free of units; `to_model` checks everything.

use serde::{Deserialize, Serialize};

use crate::table;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::clip;
use wheel_polygon_core::rotor::model::ProportionalDamping;
use wheel_polygon_core::rotor::{Disk, Material, RotorModel, ShaftElement, Support};
use crate::files::JsonFile;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftRow {
    pub length_mm: f64,
    pub outer_diameter_mm: f64,
    pub inner_diameter_mm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiskRow {
    pub node: usize,
    pub mass_kg: f64,
    pub polar_inertia_kg_m2: f64,
    pub diametral_inertia_kg_m2: f64,
    pub eccentricity_mm: f64,
    /// Kept as it is: the table does not edit it ([`Disk::unbalance_mass_kg`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unbalance_mass_kg: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportRow {
    pub node: usize,
    pub stiffness_longitudinal_mn_m: f64,
    pub stiffness_vertical_mn_m: f64,
    pub damping_longitudinal_kn_s_m: f64,
    pub damping_vertical_kn_s_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelTable {
    pub name: String,
    pub density_kg_m3: f64,
    pub youngs_modulus_gpa: f64,
    pub poisson_ratio: f64,
    pub shear_deformation: bool,
    pub rotary_inertia: bool,
    pub gyroscopic: bool,
    pub shaft: Vec<ShaftRow>,
    pub disks: Vec<DiskRow>,
    pub supports: Vec<SupportRow>,
    /// Kept as they are: the tables do not edit them.
    #[serde(default)]
    pub cross_coupling_n_m: Vec<[f64; 2]>,
    #[serde(default)]
    pub proportional_damping: Option<ProportionalDamping>,
    /// Damping of chosen modes, carried through the table as the model file has it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub modal_damping: Vec<wheel_polygon_core::rotor::model::ModalDamping>,
    /// The structural damping ratio of each mode, carried as the model file has it (a
    /// table without it takes the paper's 0, as a model file does).
    #[serde(default = "structural_default", skip_serializing_if = "is_structural_default")]
    pub structural_damping_ratio: f64,
    #[serde(default)]
    pub notes: String,
}

fn structural_default() -> f64 {
    wheel_polygon_core::rotor::model::PAPER_STRUCTURAL_DAMPING_RATIO
}

fn is_structural_default(z: &f64) -> bool {
    *z == structural_default()
}

/// Column headings with units, for each table, in the order of the fields.
pub fn columns() -> serde_json::Value {
    serde_json::json!({
        "shaft": [["length_mm", "Length", "mm"], ["outer_diameter_mm", "Outer Ø", "mm"], ["inner_diameter_mm", "Inner Ø", "mm"]],
        "disks": [["node", "Node", ""], ["mass_kg", "Mass", "kg"], ["polar_inertia_kg_m2", "Polar inertia", "kg·m²"],
                  ["diametral_inertia_kg_m2", "Diametral inertia", "kg·m²"], ["eccentricity_mm", "Eccentricity", "mm"]],
        "supports": [["node", "Node", ""], ["stiffness_vertical_mn_m", "Vertical stiffness", "MN/m"],
                     ["stiffness_longitudinal_mn_m", "Longitudinal stiffness", "MN/m"],
                     ["damping_vertical_kn_s_m", "Vertical damping", "kN·s/m"],
                     ["damping_longitudinal_kn_s_m", "Longitudinal damping", "kN·s/m"]]
    })
}

impl ModelTable {
    pub fn from_model(m: &RotorModel) -> Self {
        Self {
            name: m.name.clone(),
            density_kg_m3: m.material.density_kg_m3,
            youngs_modulus_gpa: m.material.youngs_modulus_pa * 1e-9,
            poisson_ratio: m.material.poisson_ratio,
            shear_deformation: m.shear_deformation,
            rotary_inertia: m.rotary_inertia,
            gyroscopic: m.gyroscopic,
            shaft: m
                .shaft
                .iter()
                .map(|e| ShaftRow {
                    length_mm: e.length_m * 1e3,
                    outer_diameter_mm: e.outer_diameter_m * 1e3,
                    inner_diameter_mm: e.inner_diameter_m * 1e3,
                })
                .collect(),
            disks: m
                .disks
                .iter()
                .map(|d| DiskRow {
                    node: d.node,
                    mass_kg: d.mass_kg,
                    polar_inertia_kg_m2: d.polar_inertia_kg_m2,
                    diametral_inertia_kg_m2: d.diametral_inertia_kg_m2,
                    eccentricity_mm: d.eccentricity_m * 1e3,
                    unbalance_mass_kg: d.unbalance_mass_kg,
                })
                .collect(),
            supports: m
                .supports
                .iter()
                .map(|s| SupportRow {
                    node: s.node,
                    stiffness_longitudinal_mn_m: s.stiffness_longitudinal_n_m * 1e-6,
                    stiffness_vertical_mn_m: s.stiffness_vertical_n_m * 1e-6,
                    damping_longitudinal_kn_s_m: s.damping_longitudinal_n_s_m * 1e-3,
                    damping_vertical_kn_s_m: s.damping_vertical_n_s_m * 1e-3,
                })
                .collect(),
            cross_coupling_n_m: m
                .supports
                .iter()
                .map(|s| [s.stiffness_longitudinal_vertical_n_m, s.stiffness_vertical_longitudinal_n_m])
                .collect(),
            proportional_damping: m.proportional_damping,
            modal_damping: m.modal_damping.clone(),
            structural_damping_ratio: m.structural_damping_ratio,
            notes: m.notes.clone(),
        }
    }

    /// Back to a model file in SI units, checked.
    pub fn to_model(&self) -> Result<RotorModel, Errors> {
        let m = RotorModel {
            name: self.name.clone(),
            material: Material {
                density_kg_m3: self.density_kg_m3,
                youngs_modulus_pa: self.youngs_modulus_gpa * 1e9,
                poisson_ratio: self.poisson_ratio,
            },
            shear_deformation: self.shear_deformation,
            rotary_inertia: self.rotary_inertia,
            gyroscopic: self.gyroscopic,
            shaft: self
                .shaft
                .iter()
                .map(|r| ShaftElement {
                    length_m: r.length_mm * 1e-3,
                    outer_diameter_m: r.outer_diameter_mm * 1e-3,
                    inner_diameter_m: r.inner_diameter_mm * 1e-3,
                })
                .collect(),
            disks: self
                .disks
                .iter()
                .map(|r| Disk {
                    node: r.node,
                    mass_kg: r.mass_kg,
                    polar_inertia_kg_m2: r.polar_inertia_kg_m2,
                    diametral_inertia_kg_m2: r.diametral_inertia_kg_m2,
                    eccentricity_m: r.eccentricity_mm * 1e-3,
                    unbalance_mass_kg: r.unbalance_mass_kg,
                })
                .collect(),
            supports: self
                .supports
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let cross = self.cross_coupling_n_m.get(i).copied().unwrap_or([0.0, 0.0]);
                    Support {
                        node: r.node,
                        stiffness_longitudinal_n_m: r.stiffness_longitudinal_mn_m * 1e6,
                        stiffness_vertical_n_m: r.stiffness_vertical_mn_m * 1e6,
                        damping_longitudinal_n_s_m: r.damping_longitudinal_kn_s_m * 1e3,
                        damping_vertical_n_s_m: r.damping_vertical_kn_s_m * 1e3,
                        stiffness_longitudinal_vertical_n_m: cross[0],
                        stiffness_vertical_longitudinal_n_m: cross[1],
                    }
                })
                .collect(),
            proportional_damping: self.proportional_damping,
            modal_damping: self.modal_damping.clone(),
            structural_damping_ratio: self.structural_damping_ratio,
            notes: self.notes.clone(),
        };
        m.validate().map_err(in_table_terms)?;
        Ok(m)
    }
}

/// Reads a wheelset model file (JSON, SI units; [`RotorModel::from_json`]) with
/// the short answer of a failed file ([`table::capped`]): at most
/// [`table::MAX_LINE_ERRORS`] problems and the count of the rest, and, when the
/// JSON does not parse on a line with a number written with a decimal comma
/// (`"length_m": 0,5`), that cause. Every error's field is the model's path
/// (`shaft[3].length_m`) or `model`.
///
/// The file's bytes (or text) are decoded as the tables' are ([`table::decode`]):
/// UTF-8 with or without a byte-order mark, UTF-16 with one; at most
/// [`wheel_polygon_core::limits::MAX_MODEL_FILE_BYTES`].
pub fn read_model_file(bytes: impl AsRef<[u8]>) -> Result<RotorModel, Errors> {
    let bytes = bytes.as_ref();
    wheel_polygon_core::limits::check_model_file_size(bytes.len() as f64)?;
    let (text, _) = table::decode("model", "model", bytes)?;
    let text: &str = &text;
    RotorModel::from_json(text).map_err(|e| {
        let mut e = table::capped("model", "model", e);
        if let Err(json) = serde_json::from_str::<serde_json::Value>(text) {
            let line = text.lines().nth(json.line().saturating_sub(1)).unwrap_or("");
            // The line without its quoted names and text.
            let bare: String = line.split('"').step_by(2).collect::<Vec<_>>().join(" ");
            if table::has_digit_comma_digit(&bare) {
                e.0.push(Error::new(
                    "model",
                    format!(
                        "Likely cause: a number with a decimal comma on line {} ('{}'): numbers in a model file take a decimal point (0.5, not 0,5).",
                        json.line(),
                        clip(line.trim())
                    ),
                ));
            }
        }
        e
    })
}

/// The table's column key for a model file's field: `shaft[3].length_m` →
/// `shaft[3].length_mm`, `supports[1].stiffness_vertical_n_m` → `…_mn_m`, so the
/// page marks the cell that was typed.
pub fn table_field(field: &str) -> String {
    const SUFFIXES: [(&str, &str); 4] = [("_n_s_m", "_kn_s_m"), ("_n_m", "_mn_m"), ("_pa", "_gpa"), ("_m", "_mm")];
    let (head, last) = field.rsplit_once('.').unwrap_or(("", field));
    let renamed = match last {
        "polar_inertia_kg_m2" | "diametral_inertia_kg_m2" | "density_kg_m3" => last.to_string(),
        _ => SUFFIXES
            .iter()
            .find_map(|(from, to)| last.strip_suffix(from).map(|stem| format!("{stem}{to}")))
            .unwrap_or_else(|| last.to_string()),
    };
    if head.is_empty() {
        renamed
    } else {
        format!("{head}.{renamed}")
    }
}

fn in_table_terms(e: Errors) -> Errors {
    Errors(
        e.0.into_iter()
            .map(|mut x| {
                let t = table_field(&x.field);
                if t != x.field {
                    if let Some(rest) = x.message.strip_prefix(&format!("{}:", x.field)) {
                        x.message = format!("{t}:{rest}");
                    }
                    x.field = t;
                }
                x
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use wheel_polygon_core::rotor::wheelset::WheelsetParameters;

    /// The default wheelset with every field the table carries set, each to a
    /// value of its own, so that a swapped or mis-scaled column shows.
    fn full_model() -> RotorModel {
        let mut m = WheelsetParameters::default().model();
        m.name = "round trip".into();
        m.notes = "every field set".into();
        m.material.poisson_ratio = 0.29;
        m.shear_deformation = false;
        m.rotary_inertia = true;
        m.gyroscopic = false;
        m.proportional_damping = Some(wheel_polygon_core::rotor::model::ProportionalDamping { mass_coefficient_per_s: 1.5, stiffness_coefficient_s: 2.5e-6 });
        for (i, d) in m.disks.iter_mut().enumerate() {
            d.eccentricity_m = 1e-5 * (i + 1) as f64;
            d.unbalance_mass_kg = Some(340.0 + i as f64);
        }
        for (i, s) in m.supports.iter_mut().enumerate() {
            let k = (i + 1) as f64;
            s.stiffness_longitudinal_n_m = 11e6 * k;
            s.stiffness_vertical_n_m = 23e6 * k;
            s.damping_longitudinal_n_s_m = 3.1e3 * k;
            s.damping_vertical_n_s_m = 4.7e3 * k;
            s.stiffness_longitudinal_vertical_n_m = 1.3e5 * k;
            s.stiffness_vertical_longitudinal_n_m = -2.9e5 * k;
        }
        m
    }

    /// Every number of two models' JSON agrees to `rel`, every other value exactly.
    fn same(a: &serde_json::Value, b: &serde_json::Value, path: &str, rel: f64) {
        use serde_json::Value as V;
        match (a, b) {
            (V::Number(x), V::Number(y)) => {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                assert!((x - y).abs() <= rel * x.abs().max(y.abs()), "{path}: {x} against {y}");
            }
            (V::Object(x), V::Object(y)) => {
                assert_eq!(x.keys().collect::<Vec<_>>(), y.keys().collect::<Vec<_>>(), "{path}");
                for (k, v) in x {
                    same(v, &y[k], &format!("{path}.{k}"), rel);
                }
            }
            (V::Array(x), V::Array(y)) => {
                assert_eq!(x.len(), y.len(), "{path}");
                for (i, (u, v)) in x.iter().zip(y).enumerate() {
                    same(u, v, &format!("{path}[{i}]"), rel);
                }
            }
            _ => assert_eq!(a, b, "{path}"),
        }
    }

    #[test]
    fn round_trip_keeps_every_field_of_the_model() {
        let m = full_model();
        let back = ModelTable::from_model(&m).to_model().unwrap();
        // Scaling by 1e3 and back costs at most a few ulps (achieved 2.2e-16).
        same(&serde_json::to_value(&m).unwrap(), &serde_json::to_value(&back).unwrap(), "model", 1e-15);
    }

    #[test]
    fn the_table_shows_each_quantity_in_its_unit() {
        // By definition: 1 mm = 1e-3 m, 1 GPa = 1e9 Pa, 1 MN/m = 1e6 N/m, 1 kN·s/m = 1e3 N·s/m.
        let m = full_model();
        let t = ModelTable::from_model(&m);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(t.youngs_modulus_gpa, 205.9), "{}", t.youngs_modulus_gpa);
        assert!(close(t.shaft[0].length_mm, m.shaft[0].length_m * 1000.0));
        assert!(close(t.shaft[0].outer_diameter_mm, m.shaft[0].outer_diameter_m * 1000.0));
        assert!(close(t.disks[1].eccentricity_mm, 0.02));
        let s = &t.supports[1];
        assert!(close(s.stiffness_longitudinal_mn_m, 22.0) && close(s.stiffness_vertical_mn_m, 46.0), "{s:?}");
        assert!(close(s.damping_longitudinal_kn_s_m, 6.2) && close(s.damping_vertical_kn_s_m, 9.4), "{s:?}");
        assert_eq!(t.cross_coupling_n_m[1], [2.6e5, -5.8e5]);
        // And typed values come back in SI: 2.5 kN·s/m is 2500 N·s/m.
        let mut t = t;
        t.supports[0].damping_vertical_kn_s_m = 2.5;
        t.supports[0].damping_longitudinal_kn_s_m = 0.5;
        t.supports[0].stiffness_vertical_mn_m = 30.0;
        t.disks[0].eccentricity_mm = 0.25;
        t.shaft[0].inner_diameter_mm = 12.5;
        let back = t.to_model().unwrap();
        assert!(close(back.supports[0].damping_vertical_n_s_m, 2500.0) && close(back.supports[0].damping_longitudinal_n_s_m, 500.0));
        assert!(close(back.supports[0].stiffness_vertical_n_m, 30e6));
        assert!(close(back.disks[0].eccentricity_m, 2.5e-4));
        assert!(close(back.shaft[0].inner_diameter_m, 0.0125));
    }

    #[test]
    fn errors_name_the_tables_columns() {
        for (core, table) in [
            ("shaft[3].length_m", "shaft[3].length_mm"),
            ("shaft[0].inner_diameter_m", "shaft[0].inner_diameter_mm"),
            ("disks[1].eccentricity_m", "disks[1].eccentricity_mm"),
            ("disks[1].polar_inertia_kg_m2", "disks[1].polar_inertia_kg_m2"),
            ("supports[0].stiffness_vertical_n_m", "supports[0].stiffness_vertical_mn_m"),
            ("supports[0].damping_longitudinal_n_s_m", "supports[0].damping_longitudinal_kn_s_m"),
            ("youngs_modulus_pa", "youngs_modulus_gpa"),
            ("density_kg_m3", "density_kg_m3"),
            ("disks[0].node", "disks[0].node"),
        ] {
            assert_eq!(table_field(core), table, "{core}");
        }
        let mut t = ModelTable::from_model(&WheelsetParameters::default().model());
        t.shaft[2].length_mm = -1.0;
        let e = t.to_model().unwrap_err();
        assert_eq!(e.0[0].field, "shaft[2].length_mm");
        assert!(e.0[0].message.starts_with("shaft[2].length_mm: "), "{}", e.0[0].message);
        // Every column of the tables is a key the renaming can produce.
        let cols = columns();
        let v = serde_json::to_value(&t).unwrap();
        for table in ["shaft", "disks", "supports"] {
            for c in cols[table].as_array().unwrap() {
                assert!(v[table][0].get(c[0].as_str().unwrap()).is_some(), "{table} {c}");
            }
        }
    }

    #[test]
    fn a_model_file_that_fails_gives_a_short_answer() {
        let mut m = WheelsetParameters::default().model();
        for s in m.shaft.iter_mut() {
            s.length_m = -1.0;
        }
        let e = read_model_file(m.to_json()).unwrap_err();
        assert_eq!(e.0.len(), table::MAX_LINE_ERRORS + 1, "{e}");
        assert_eq!(e.0[0].field, "shaft[0].length_m");
        assert_eq!(e.0[5].message, format!("… and {} more problems in the model file", m.shaft.len() - 5));
        // A decimal comma in the JSON: the parser's position and the cause.
        let text = WheelsetParameters::default().model().to_json().replacen("\"poisson_ratio\": 0.3", "\"poisson_ratio\": 0,3", 1);
        assert!(text.contains("0,3"));
        let e = read_model_file(&text).unwrap_err();
        assert!(e.0[0].message.starts_with("model file is not valid"), "{e}");
        assert!(e.0[1].message.starts_with("Likely cause: a number with a decimal comma on line "), "{e}");
        assert!(e.0.iter().all(|x| x.field == "model"));
        assert!(read_model_file(WheelsetParameters::default().model().to_json()).is_ok());
    }

    #[test]
    fn bad_rows_are_reported() {
        let mut t = ModelTable::from_model(&WheelsetParameters::default().model());
        t.disks[0].node = 99;
        assert!(t.to_model().unwrap_err().to_string().contains("disks[0].node"));
    }
}
