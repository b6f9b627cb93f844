//! The wear law (paper, equation 2; ../shared/reference/domain.md, "Wear-work
//! model"): the depth one contact passage removes, Δr = K_w F_x ξ / (ρ b_w), or
//! the paper's literal K_w F_x / (ρ b_w), and its slope in the creepage for the
//! linearised growth of the frequency engine.

use serde::{Deserialize, Serialize};

use super::bad;
use crate::error::Errors;

/// Which form of equation (2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WearForm {
    /// Δr = K_w F_x ξ / (ρ b_w): the friction work per metre rolled (domain.md).
    #[default]
    Consistent,
    /// Δr = K_w F_x / (ρ b_w), as equation (2) is printed.
    PaperLiteral,
}

/// The wear law's constants. Defaults: docs/wear.md.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WearLaw {
    pub form: WearForm,
    /// K_w, kg/(N·m).
    pub coefficient_kg_per_n_m: f64,
    /// b_w, m.
    pub band_width_m: f64,
    /// ρ, kg/m³.
    pub density_kg_m3: f64,
}

impl Default for WearLaw {
    fn default() -> Self {
        Self { form: WearForm::Consistent, coefficient_kg_per_n_m: 5.3e-9, band_width_m: 0.020, density_kg_m3: 7860.0 }
    }
}

impl WearLaw {
    /// Depth worn per passage for creep force F_x and creepage ξ, m.
    pub fn depth_m(&self, creep_force_n: f64, creepage: f64) -> f64 {
        let k = self.coefficient_kg_per_n_m / (self.density_kg_m3 * self.band_width_m);
        match self.form {
            WearForm::Consistent => k * (creep_force_n * creepage).abs(),
            WearForm::PaperLiteral => k * creep_force_n.abs(),
        }
    }

    /// d(depth)/dξ about a mean creepage ξ0 in the linear creep range (creep stiffness C = G a b C11).
    pub(super) fn slope_m(&self, creep_stiffness_n: f64, xi0: f64) -> f64 {
        let k = self.coefficient_kg_per_n_m / (self.density_kg_m3 * self.band_width_m);
        match self.form {
            WearForm::Consistent => 2.0 * k * creep_stiffness_n * xi0,
            WearForm::PaperLiteral => k * creep_stiffness_n * xi0.signum(),
        }
    }

    /// Checks the constants in SI (fields named as in this type); the
    /// application checks them first with the page's field names.
    pub fn check(&self) -> Result<(), Errors> {
        let ok = |x: f64, lo: f64, hi: f64| x.is_finite() && x > lo && x <= hi;
        if !ok(self.coefficient_kg_per_n_m, 0.0, 1e-3) {
            return Err(bad("coefficient_kg_per_n_m", format!("wear coefficient K_w must be above 0 and at most 1e-3 kg/(N·m), got {}", self.coefficient_kg_per_n_m)));
        }
        if !ok(self.band_width_m, 0.0, 0.2) {
            return Err(bad("band_width_m", format!("wear band width must be above 0 and at most 0.2 m, got {} m", self.band_width_m)));
        }
        if !ok(self.density_kg_m3, 100.0, 30000.0) {
            return Err(bad("density_kg_m3", format!("density must be between 100 and 30000 kg/m³, got {}", self.density_kg_m3)));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wear::{revolutions_in, WEAR_TRACTION_CREEPAGE};

    #[test]
    fn the_law_gives_domain_mds_wear_rate() {
        // domain.md: F_x ξ = 0.42 N, K_w 5.3e-9, b_w 20 mm → about 0.05 mm per 10,000 km on 920 mm.
        let law = WearLaw::default();
        let per_passage = law.depth_m(0.42, 1.0);
        let per_10000_km = per_passage * revolutions_in(10_000e3, 0.92);
        assert!((per_10000_km * 1e3 - 0.05).abs() < 0.005, "{} mm", per_10000_km * 1e3);
        // The default mean creepage makes that friction work.
        let c = crate::wheel_rail::contact::CreepLaw::paper().stiffness_n();
        assert!((c * WEAR_TRACTION_CREEPAGE * WEAR_TRACTION_CREEPAGE - 0.42).abs() < 0.005);
        let literal = WearLaw { form: WearForm::PaperLiteral, ..law };
        assert!((literal.depth_m(-100.0, 1e-4) / law.depth_m(-100.0, 1e-4) - 1e4).abs() < 1e-6);
    }
}
