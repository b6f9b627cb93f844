//! Wheel–rail contact: Hertz's contact ellipse (paper, equations 7–8) and
//! Kalker's linear creep force with saturation (equation 6). SI units.
//!
//! Geometry: x is the rolling direction, y lateral. The wheel's principal radii
//! are its rolling radius (x) and its tread's transverse radius (y, infinite for a
//! straight cone); the rail's are infinite along x and its crown radius in y.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};

/// Complete elliptic integrals K(e) and E(e) of modulus e (0 ≤ e < 1), by the
/// arithmetic–geometric mean (converges quadratically; at most 30 steps).
pub fn elliptic_k_e(e: f64) -> (f64, f64) {
    let (mut a, mut g) = (1.0f64, (1.0 - e * e).max(0.0).sqrt());
    let mut c = e;
    let mut sum = 0.5 * c * c;
    let mut pow = 0.5;
    for _ in 0..30 {
        if (a - g).abs() <= 1e-16 * a {
            break;
        }
        let a1 = 0.5 * (a + g);
        let g1 = (a * g).sqrt();
        c = 0.5 * (a - g);
        pow *= 2.0;
        sum += pow * c * c;
        a = a1;
        g = g1;
    }
    let k = PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// Principal radii of curvature of both bodies, m (f64::INFINITY for flat).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactGeometry {
    /// Wheel rolling radius (x).
    pub wheel_rolling_radius_m: f64,
    /// Wheel tread transverse radius (y).
    pub wheel_transverse_radius_m: f64,
    /// Rail longitudinal radius (x), infinite on straight track.
    pub rail_longitudinal_radius_m: f64,
    /// Rail crown radius (y).
    pub rail_crown_radius_m: f64,
}

/// Elastic constants of the two bodies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactMaterial {
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
}

/// The Hertz contact ellipse under a normal load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HertzContact {
    /// Semi-axis in the rolling direction, m.
    pub a_m: f64,
    /// Lateral semi-axis, m.
    pub b_m: f64,
    /// Peak pressure 3 F / (2 π a b), Pa.
    pub peak_pressure_pa: f64,
    /// Eccentricity of the ellipse √(1 − (minor/major)²).
    pub eccentricity: f64,
}

fn curvature(r: f64) -> f64 {
    if r.is_infinite() {
        0.0
    } else {
        1.0 / r
    }
}

/// Hertz's ellipse for a normal force `normal_force_n` (equations 7–8 of the paper):
/// a = m_c [3π (δ1 + δ2) F / (2 β)]^(1/3), b = n_c [·]^(1/3), with
/// m_c = [2 E(e) / (π (1 − e²))]^(1/3), n_c = [2 E(e) √(1 − e²) / π]^(1/3),
/// δ_i = (1 − ν_i²) / (π E_i), β the sum of the four principal curvatures, and the
/// eccentricity e from the ratio of the relative curvatures A (x) and B (y).
pub fn hertz(
    geometry: &ContactGeometry,
    wheel: &ContactMaterial,
    rail: &ContactMaterial,
    normal_force_n: f64,
) -> Result<HertzContact, Errors> {
    let bad = |m: String| Errors::from(Error::new("contact", m));
    if !(normal_force_n.is_finite() && normal_force_n > 0.0 && normal_force_n < 1e7) {
        return Err(bad(format!("normal force must be above 0 and below 1e7 N, got {normal_force_n}")));
    }
    for (name, r) in [
        ("wheel rolling radius", geometry.wheel_rolling_radius_m),
        ("wheel transverse radius", geometry.wheel_transverse_radius_m),
        ("rail longitudinal radius", geometry.rail_longitudinal_radius_m),
        ("rail crown radius", geometry.rail_crown_radius_m),
    ] {
        if r.is_nan() || r <= 0.0 {
            return Err(bad(format!("{name} must be above 0 m (infinite for flat), got {r}")));
        }
    }
    for m in [wheel, rail] {
        if !(m.youngs_modulus_pa.is_finite() && m.youngs_modulus_pa > 0.0 && (0.0..0.5).contains(&m.poisson_ratio)) {
            return Err(bad("Young's modulus must be positive and Poisson's ratio in 0 … 0.5".into()));
        }
    }
    // Relative curvatures along x and y (principal axes aligned).
    let ax = 0.5 * (curvature(geometry.wheel_rolling_radius_m) + curvature(geometry.rail_longitudinal_radius_m));
    let by = 0.5 * (curvature(geometry.wheel_transverse_radius_m) + curvature(geometry.rail_crown_radius_m));
    if ax <= 0.0 || by <= 0.0 {
        return Err(bad("both directions need a curvature: the bodies would touch along a line".into()));
    }
    let beta = 2.0 * (ax + by);
    // The major semi-axis lies along the direction of the smaller curvature.
    let ratio = ax.max(by) / ax.min(by);
    // Solve ratio = [(1/k²) E − K] / [K − E], k = minor/major, e² = 1 − k², by bisection in e.
    let f = |e: f64| {
        let (k_int, e_int) = elliptic_k_e(e);
        let k2 = 1.0 - e * e;
        (e_int / k2 - k_int) / (k_int - e_int) - ratio
    };
    let e = if (ratio - 1.0).abs() < 1e-12 {
        0.0
    } else {
        let (mut lo, mut hi) = (1e-9, 1.0 - 1e-12);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let (_, e_int) = elliptic_k_e(e);
    let m_c = (2.0 * e_int / (PI * (1.0 - e * e))).cbrt();
    let n_c = (2.0 * e_int * (1.0 - e * e).sqrt() / PI).cbrt();
    let delta = |m: &ContactMaterial| (1.0 - m.poisson_ratio.powi(2)) / (PI * m.youngs_modulus_pa);
    let core = (3.0 * PI * (delta(wheel) + delta(rail)) * normal_force_n / (2.0 * beta)).cbrt();
    let (major, minor) = (m_c * core, n_c * core);
    let (a, b) = if ax <= by { (major, minor) } else { (minor, major) };
    Ok(HertzContact { a_m: a, b_m: b, peak_pressure_pa: 3.0 * normal_force_n / (2.0 * PI * a * b), eccentricity: e })
}

/// Kalker's table of C11 (Kalker, "Three-dimensional elastic bodies in rolling
/// contact", 1990, Appendix E, Table E3; reproduced in Johnson, "Contact Mechanics",
/// Table 8.2), a the contact ellipse's semi-axis along the rolling direction, b the
/// lateral one. Columns: g = a/b = 0.1, 0.2 … 1.0 (the ellipse long across the
/// rail), then g = b/a = 0.9, 0.8 … 0.1 (long along it); rows ν = 0, 0.25, 0.5. The
/// values were checked against a public wheel–rail code's transcription of the same
/// table (its `kalker_coefficient_table` longitudinal rows, found with this project's
/// code search); domain.md's nine values (a/b = 0.5, 1, 2) are among them.
pub const KALKER_C11: [[f64; 19]; 3] = [
    [2.51, 2.59, 2.68, 2.78, 2.88, 2.98, 3.09, 3.19, 3.29, 3.40, 3.51, 3.65, 3.82, 4.06, 4.37, 4.84, 5.57, 6.96, 10.7],
    [3.31, 3.37, 3.44, 3.53, 3.62, 3.72, 3.81, 3.91, 4.01, 4.12, 4.22, 4.36, 4.54, 4.78, 5.10, 5.57, 6.34, 7.78, 11.7],
    [4.85, 4.81, 4.80, 4.82, 4.83, 4.91, 4.97, 5.05, 5.12, 5.20, 5.30, 5.42, 5.58, 5.80, 6.11, 6.57, 7.34, 8.82, 12.9],
];
/// The Poisson ratios of [`KALKER_C11`]'s rows.
pub const KALKER_POISSON: [f64; 3] = [0.0, 0.25, 0.5];

/// Kalker's longitudinal creepage coefficient C11 from [`KALKER_C11`], linear in
/// the table's own variable: in g = a/b for a/b ≤ 1 and in g = b/a for a/b ≥ 1
/// (steps of 0.1 either way), and in ν between its rows. Refused outside the table
/// (a/b from 0.1 to 10, ν from 0 to 0.5): beyond a/b = 10 C11 grows without bound
/// and an end value would be an invention.
pub fn kalker_c11(a_over_b: f64, poisson_ratio: f64) -> Result<f64, Errors> {
    if !(a_over_b.is_finite() && (0.1..=10.0).contains(&a_over_b)) {
        return Err(Error::new("contact", format!("Kalker's table covers a/b from 0.1 to 10, the contact ellipse has a/b = {a_over_b}")).into());
    }
    if !(poisson_ratio.is_finite() && (0.0..=0.5).contains(&poisson_ratio)) {
        return Err(Error::new("contact", format!("Kalker's table covers Poisson's ratio 0 to 0.5, got {poisson_ratio}")).into());
    }
    // Position along the 19 columns: column k ≤ 9 is g = a/b = 0.1 (k + 1), column
    // 9 + j is g = b/a = 1 − 0.1 j; linear in g within each half.
    let x = if a_over_b <= 1.0 { 10.0 * a_over_b - 1.0 } else { 9.0 + 10.0 * (1.0 - 1.0 / a_over_b) };
    let i = (x.floor() as usize).min(17);
    let t = x - i as f64;
    let along = |row: &[f64; 19]| row[i] + (row[i + 1] - row[i]) * t;
    let j = if poisson_ratio <= KALKER_POISSON[1] { 0 } else { 1 };
    let u = (poisson_ratio - KALKER_POISSON[j]) / (KALKER_POISSON[j + 1] - KALKER_POISSON[j]);
    Ok(along(&KALKER_C11[j]) * (1.0 - u) + along(&KALKER_C11[j + 1]) * u)
}

/// Kalker's linear longitudinal creep force F_x = −G a b C11 ξ, saturated at μ F_z.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CreepLaw {
    pub shear_modulus_pa: f64,
    /// Contact semi-axes at the reference load (or always, without one).
    pub a_m: f64,
    pub b_m: f64,
    pub c11: f64,
    pub friction: f64,
    /// When set, a and b follow Hertz with the current normal force: both scale as
    /// (F_z / F_ref)^(1/3), so G a b C11 as (F_z / F_ref)^(2/3) (a/b and C11 stay).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hertz_reference_load_n: Option<f64>,
}

impl CreepLaw {
    /// The paper's section 4: G 7.9e10 Pa, a 10 mm, b 5 mm, C11 5.10, μ 0.25.
    pub fn paper() -> Self {
        Self { shear_modulus_pa: 7.9e10, a_m: 0.010, b_m: 0.005, c11: 5.10, friction: 0.25, hertz_reference_load_n: None }
    }

    /// Contact from Hertz (equations 7–8) at `load_n` for the geometry and
    /// materials, C11 from Kalker's table at the ellipse's a/b, G = E / 2(1 + ν) of
    /// the wheel; a and b then follow the current load.
    pub fn hertz(
        geometry: &ContactGeometry,
        wheel: &ContactMaterial,
        rail: &ContactMaterial,
        load_n: f64,
        friction: f64,
    ) -> Result<Self, Errors> {
        let h = hertz(geometry, wheel, rail, load_n)?;
        Ok(Self {
            shear_modulus_pa: wheel.youngs_modulus_pa / (2.0 * (1.0 + wheel.poisson_ratio)),
            a_m: h.a_m,
            b_m: h.b_m,
            c11: kalker_c11(h.a_m / h.b_m, wheel.poisson_ratio)?,
            friction,
            hertz_reference_load_n: Some(load_n),
        })
    }

    /// The paper's wheel (920 mm) on a 300 mm rail crown, steel (domain.md), at a load.
    pub fn hertz_default(wheel_radius_m: f64, load_n: f64) -> Result<Self, Errors> {
        let g = ContactGeometry {
            wheel_rolling_radius_m: wheel_radius_m,
            wheel_transverse_radius_m: f64::INFINITY,
            rail_longitudinal_radius_m: f64::INFINITY,
            rail_crown_radius_m: 0.30,
        };
        let steel = ContactMaterial { youngs_modulus_pa: 2.059e11, poisson_ratio: 0.3 };
        Self::hertz(&g, &steel, &steel, load_n, 0.25)
    }

    /// G a b C11 at the reference load, N per unit creepage.
    pub fn stiffness_n(&self) -> f64 {
        self.shear_modulus_pa * self.a_m * self.b_m * self.c11
    }

    /// G a b C11 under the normal force F_z.
    pub fn stiffness_at_n(&self, normal_force_n: f64) -> f64 {
        match self.hertz_reference_load_n {
            Some(f_ref) if f_ref > 0.0 => self.stiffness_n() * (normal_force_n.max(0.0) / f_ref).powf(2.0 / 3.0),
            _ => self.stiffness_n(),
        }
    }

    /// Creep force for creepage ξ under normal force F_z ≥ 0 (zero without contact).
    pub fn force_n(&self, creepage: f64, normal_force_n: f64) -> f64 {
        if normal_force_n.is_nan() || normal_force_n <= 0.0 {
            return 0.0;
        }
        let linear = -self.stiffness_at_n(normal_force_n) * creepage;
        let limit = self.friction * normal_force_n;
        linear.clamp(-limit, limit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elliptic_integrals_known_values() {
        // K(0) = E(0) = π/2; K(1/√2) = 1.854074677, E(1/√2) = 1.350643881 (Abramowitz & Stegun 17.3).
        let (k, e) = elliptic_k_e(0.0);
        assert!((k - PI / 2.0).abs() < 1e-14 && (e - PI / 2.0).abs() < 1e-14);
        let (k, e) = elliptic_k_e(std::f64::consts::FRAC_1_SQRT_2);
        assert!((k - 1.854_074_677).abs() < 1e-8, "{k}");
        assert!((e - 1.350_643_881).abs() < 1e-8, "{e}");
    }

    #[test]
    fn hertz_for_the_papers_wheel_on_a_300_mm_crown() {
        // domain.md: 920 mm wheel, rail crown 300 mm, 70 kN: a ≈ 6.4 mm, b ≈ 4.8 mm, p0 ≈ 1.1 GPa.
        let g = ContactGeometry {
            wheel_rolling_radius_m: 0.46,
            wheel_transverse_radius_m: f64::INFINITY,
            rail_longitudinal_radius_m: f64::INFINITY,
            rail_crown_radius_m: 0.30,
        };
        let steel = ContactMaterial { youngs_modulus_pa: 2.059e11, poisson_ratio: 0.3 };
        let h = hertz(&g, &steel, &steel, 70e3).unwrap();
        assert!((h.a_m * 1e3 - 6.4).abs() < 0.1, "a = {} mm", h.a_m * 1e3);
        assert!((h.b_m * 1e3 - 4.8).abs() < 0.1, "b = {} mm", h.b_m * 1e3);
        assert!((h.peak_pressure_pa / 1e9 - 1.1).abs() < 0.05, "p0 = {} GPa", h.peak_pressure_pa / 1e9);
        // Sphere on a flat reduces to a = (3 F R (1 − ν²) / (2 E))^(1/3).
        let s = ContactGeometry {
            wheel_rolling_radius_m: 0.1,
            wheel_transverse_radius_m: 0.1,
            rail_longitudinal_radius_m: f64::INFINITY,
            rail_crown_radius_m: f64::INFINITY,
        };
        let h = hertz(&s, &steel, &steel, 1e3).unwrap();
        let exact = (3.0f64 * 1e3 * 0.1 * (1.0 - 0.09) / (2.0 * 2.059e11)).cbrt();
        assert!((h.a_m - exact).abs() / exact < 1e-9 && (h.b_m - exact).abs() / exact < 1e-9);
        assert!(hertz(&g, &steel, &steel, -1.0).is_err());
        assert!(hertz(&g, &steel, &steel, f64::NAN).is_err());
    }

    #[test]
    fn kalker_c11_is_the_table_at_its_points_and_linear_in_g_between() {
        // Every tabulated point (Kalker 1990, Table E3 / Johnson, Table 8.2), written
        // out here as printed, not read from KALKER_C11: g = a/b 0.1 … 1, then b/a 0.9 … 0.1.
        let printed: [(f64, [f64; 3]); 19] = [
            (0.1, [2.51, 3.31, 4.85]), (0.2, [2.59, 3.37, 4.81]), (0.3, [2.68, 3.44, 4.80]), (0.4, [2.78, 3.53, 4.82]),
            (0.5, [2.88, 3.62, 4.83]), (0.6, [2.98, 3.72, 4.91]), (0.7, [3.09, 3.81, 4.97]), (0.8, [3.19, 3.91, 5.05]),
            (0.9, [3.29, 4.01, 5.12]), (1.0, [3.40, 4.12, 5.20]), (1.0 / 0.9, [3.51, 4.22, 5.30]), (1.0 / 0.8, [3.65, 4.36, 5.42]),
            (1.0 / 0.7, [3.82, 4.54, 5.58]), (1.0 / 0.6, [4.06, 4.78, 5.80]), (1.0 / 0.5, [4.37, 5.10, 6.11]),
            (1.0 / 0.4, [4.84, 5.57, 6.57]), (1.0 / 0.3, [5.57, 6.34, 7.34]), (1.0 / 0.2, [6.96, 7.78, 8.82]), (1.0 / 0.1, [10.7, 11.7, 12.9]),
        ];
        let mut worst: f64 = 0.0;
        for (ab, row) in printed {
            for (nu, c) in [0.0, 0.25, 0.5].into_iter().zip(row) {
                worst = worst.max((kalker_c11(ab, nu).unwrap() - c).abs());
            }
        }
        // Achieved exactly 0 (printed once); 1e-15 leaves room for the round-off of
        // g = 1 / (1 / 0.7) and the like.
        assert!(worst <= 1e-15, "{worst:e}");
        // The paper's contact (a 10 mm, b 5 mm, steel ν ≈ 0.25): the table's b/a = 0.5
        // entry is 5.10, the paper's section 4 C11 (ContactLaw::paper keeps 5.10).
        assert_eq!(kalker_c11(2.0, 0.25).unwrap(), 5.10);
        // Midway in g between neighbours: their mean (linear in g, not in a/b).
        // a/b = 0.55: (2.88 + 2.98)/2 = 2.93 at ν = 0; b/a = 0.75 (a/b = 1.333…):
        // (4.36 + 4.54)/2 = 4.45 at ν = 0.25; ν = 0.375 at a/b = 1: (4.12 + 5.20)/2.
        assert!((kalker_c11(0.55, 0.0).unwrap() - 2.93).abs() < 1e-12);
        assert!((kalker_c11(1.0 / 0.75, 0.25).unwrap() - 4.45).abs() < 1e-12);
        assert!((kalker_c11(1.0, 0.375).unwrap() - 4.66).abs() < 1e-12);
        // The Hertz default's ellipse (a/b ≈ 1.33, ν = 0.3) sits between b/a = 0.8 and
        // 0.7 and ν 0.25 and 0.5: within their four values. The old 3 × 3 table,
        // linear in ln(a/b) over 1 … 2, gave 4.52 at (1.333, 0.25), 1.6 % above the
        // full table's 4.45.
        let c = kalker_c11(1.33, 0.3).unwrap();
        assert!(c > 4.36 && c < 5.58, "{c}");
        // Outside the table: refused, naming the contact.
        for (ab, nu) in [(0.09, 0.25), (10.5, 0.25), (f64::NAN, 0.25), (1.0, -0.1), (1.0, 0.6), (1.0, f64::INFINITY)] {
            let e = kalker_c11(ab, nu).unwrap_err();
            assert!(e.to_string().contains("Kalker"), "{e}");
        }
    }

    #[test]
    fn kalker_table_and_the_papers_creep_stiffness() {
        // Paper, section 4: G a b C11 = 7.9e10 × 0.01 × 0.005 × 5.10 ≈ 2.0e7 N.
        let law = CreepLaw::paper();
        assert!((law.stiffness_n() - 2.0145e7).abs() < 1.0);
        // Linear below saturation, μ F_z above it, zero without contact.
        assert!((law.force_n(1e-4, 70e3) + 2014.5).abs() < 1e-6);
        assert_eq!(law.force_n(0.01, 70e3), -0.25 * 70e3);
        assert_eq!(law.force_n(-0.01, 70e3), 0.25 * 70e3);
        assert_eq!(law.force_n(0.01, 0.0), 0.0);
    }

    #[test]
    fn hertz_creep_follows_the_load() {
        // domain.md: 920 mm wheel, 300 mm crown, 70 kN: a ≈ 6.4, b ≈ 4.8 mm; C11 from the
        // table at a/b ≈ 1.33 and ν = 0.3; G = E / 2.6.
        let law = CreepLaw::hertz_default(0.46, 70e3).unwrap();
        assert!((law.a_m * 1e3 - 6.4).abs() < 0.1 && (law.b_m * 1e3 - 4.8).abs() < 0.1);
        assert!((law.shear_modulus_pa - 2.059e11 / 2.6).abs() < 1.0);
        assert_eq!(law.c11, kalker_c11(law.a_m / law.b_m, 0.3).unwrap());
        assert!(law.c11 > 4.36 && law.c11 < 5.58, "{}", law.c11);
        // Hertz: a b ∝ F^(2/3), so doubling the load raises the creep stiffness by 2^(2/3).
        let direct = CreepLaw::hertz_default(0.46, 140e3).unwrap();
        assert!((law.stiffness_at_n(140e3) / direct.stiffness_n() - 1.0).abs() < 1e-9);
        assert!((law.stiffness_at_n(140e3) / law.stiffness_n() - 2f64.powf(2.0 / 3.0)).abs() < 1e-12);
        assert!(CreepLaw::hertz_default(0.46, -1.0).is_err());
    }
}
