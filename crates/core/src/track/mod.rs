//! The track of the paper's section 5: two rails of finite length, each a
//! Timoshenko beam bending vertically and laterally and twisting (St Venant), held
//! at every sleeper by a fastener of finite width (an elastic foundation under the
//! rail foot over that width: vertical, lateral and rotational stiffness and
//! damping) on rigid sleepers. The wheelsets stand on it in [`coupled`].
//!
//! Degrees of freedom per rail node, in this order: v (lateral, towards the track
//! centre), ψ = dv/dx, w (vertical, up), θ = dw/dx, φ (twist about the rail's axis,
//! the centroid's line). A point of the section at height z above the centroid and
//! y towards the track centre moves laterally by v − z φ and vertically by w + y φ.
//! The two rails are mirror images, so one rail's matrices serve both.
//!
//! Every default is in docs/track.md with its source and its effect.

pub mod coupled;
pub mod moving;
pub mod receptance;

use nalgebra::{DMatrix, SMatrix};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};
use crate::rotor::modal::{symmetric_modes, StandstillBasis};
use crate::rotor::shaft::{plane_mass, plane_rotary, plane_stiffness};

/// Degrees of freedom per rail node.
pub const RAIL_DOF: usize = 5;
pub const LAT: usize = 0;
pub const LAT_SLOPE: usize = 1;
pub const VERT: usize = 2;
pub const VERT_SLOPE: usize = 3;
pub const TWIST: usize = 4;

/// The rail's cross-section and steel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RailSection {
    pub mass_per_length_kg_m: f64,
    pub area_m2: f64,
    /// Second moment about the horizontal axis (vertical bending), m⁴.
    pub second_moment_vertical_m4: f64,
    /// Second moment about the vertical axis (lateral bending), m⁴.
    pub second_moment_lateral_m4: f64,
    /// St Venant torsion constant, m⁴.
    pub torsion_constant_m4: f64,
    /// Timoshenko shear coefficients of the two planes.
    pub shear_coefficient_vertical: f64,
    pub shear_coefficient_lateral: f64,
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
    /// Rail height and the centroid's height above the foot, m.
    pub height_m: f64,
    pub centroid_height_m: f64,
    /// Width of the foot, m (sets the fastener's rotational stiffness).
    pub foot_width_m: f64,
}

/// How the rail ends are held.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RailEnds {
    /// Nothing holds them (the segment simply ends past its last fastener).
    #[default]
    Free,
    /// Lateral, vertical and twist held, slopes free.
    Pinned,
    /// Every degree of freedom held.
    Clamped,
}

/// Where the wheels stand relative to the sleepers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WheelPosition {
    /// Halfway between two sleepers.
    #[default]
    MidSpan,
    /// Over a sleeper's centre.
    OverSleeper,
}

/// One fastener (rail pad and clip) under the rail foot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fastener {
    /// Length of rail it holds, m (paper: 170 mm).
    pub width_m: f64,
    /// Per fastener, N/m (paper: 20 MN/m vertical).
    pub vertical_stiffness_n_m: f64,
    pub lateral_stiffness_n_m: f64,
    /// Per fastener, N·s/m.
    pub vertical_damping_n_s_m: f64,
    pub lateral_damping_n_s_m: f64,
}

/// The track file (`default-track` prints it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackModel {
    #[serde(default)]
    pub name: String,
    pub rail: RailSection,
    /// Length of each rail, m (paper: 6.0 m).
    pub length_m: f64,
    /// Sleeper spacing, m (paper: 625 mm).
    pub sleeper_spacing_m: f64,
    pub fastener: Fastener,
    #[serde(default)]
    pub rail_ends: RailEnds,
    /// Distance between the two rails' centre lines, m.
    pub rail_centre_distance_m: f64,
    /// Wheelsets on the track: 1, or 2 (a bogie).
    pub wheelsets: u32,
    /// Fixed wheelbase of the bogie, m (paper: 2.5 m).
    pub wheelbase_m: f64,
    #[serde(default)]
    pub wheel_position: WheelPosition,
    /// The vertical wheel–rail contact spring, N/m; none: the wheelset model's own
    /// track spring under each wheel (docs/track.md says why).
    #[serde(default)]
    pub contact_vertical_stiffness_n_m: Option<f64>,
    /// The lateral wheel–rail contact spring, N/m (0: no lateral coupling).
    #[serde(default)]
    pub contact_lateral_stiffness_n_m: f64,
    /// Longest rail element, m.
    pub element_length_m: f64,
    /// Rail modes kept in the coupled solve: those below this frequency, Hz.
    pub rail_mode_cutoff_hz: f64,
}

impl RailSection {
    /// The Chinese 60 kg/m rail (docs/track.md gives the sources).
    pub fn chn60() -> Self {
        Self {
            mass_per_length_kg_m: 60.64,
            area_m2: 77.45e-4,
            second_moment_vertical_m4: 3217e-8,
            second_moment_lateral_m4: 524e-8,
            torsion_constant_m4: 210.4e-8,
            shear_coefficient_vertical: 0.5329,
            shear_coefficient_lateral: 0.5,
            youngs_modulus_pa: 2.059e11,
            poisson_ratio: 0.3,
            height_m: 0.176,
            centroid_height_m: 0.0809,
            foot_width_m: 0.150,
        }
    }

    pub fn density_kg_m3(&self) -> f64 {
        self.mass_per_length_kg_m / self.area_m2
    }

    pub fn shear_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))
    }
}

impl Default for TrackModel {
    fn default() -> Self {
        Self {
            name: "paper section 5: 60 kg rail, 6.0 m, sleepers every 625 mm, fasteners 170 mm wide, 20 MN/m".into(),
            rail: RailSection::chn60(),
            length_m: 6.0,
            sleeper_spacing_m: 0.625,
            fastener: Fastener {
                width_m: 0.170,
                vertical_stiffness_n_m: 20e6,
                lateral_stiffness_n_m: 30e6,
                vertical_damping_n_s_m: 0.0,
                lateral_damping_n_s_m: 0.0,
            },
            rail_ends: RailEnds::Free,
            rail_centre_distance_m: 1.505,
            wheelsets: 2,
            wheelbase_m: 2.5,
            wheel_position: WheelPosition::MidSpan,
            contact_vertical_stiffness_n_m: None,
            contact_lateral_stiffness_n_m: 0.0,
            element_length_m: 0.1,
            rail_mode_cutoff_hz: 3000.0,
        }
    }
}

fn bad(field: &str, msg: String) -> Errors {
    Error::new(field, msg).into()
}

fn in_range(field: &str, x: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Errors> {
    if x.is_finite() && x >= lo && x <= hi {
        Ok(())
    } else {
        Err(bad(field, format!("{field} must be between {lo} and {hi} {unit}, got {x}")))
    }
}

/// Most rail nodes a track may have (bounds the work of one solve).
pub const MAX_RAIL_NODES: usize = 400;

/// The rail pads' vertical damping a wheel–track run takes when the track file has
/// none, N·s/m per fastener: Zhai, Wang & Lin, JSV 270 (2004) (docs/track.md).
pub const RUN_FASTENER_DAMPING_N_S_M: f64 = 7.5e4;

impl TrackModel {
    /// The paper's track for a wheel–track run: [`TrackModel::default`] (undamped, as the
    /// paper's modal analysis) with the pads' vertical damping [`RUN_FASTENER_DAMPING_N_S_M`]:
    /// an undamped rail would ring on without end.
    pub fn for_runs() -> Self {
        let mut t = Self::default();
        t.fastener.vertical_damping_n_s_m = RUN_FASTENER_DAMPING_N_S_M;
        t.name = format!("{}; pads damped at {RUN_FASTENER_DAMPING_N_S_M:e} N·s/m (Zhai et al. 2004) for a run", t.name);
        t
    }

    /// Checks every field against its allowed range, naming it.
    pub fn validate(&self) -> Result<(), Errors> {
        let r = &self.rail;
        in_range("rail.mass_per_length_kg_m", r.mass_per_length_kg_m, 10.0, 100.0, "kg/m")?;
        in_range("rail.area_m2", r.area_m2, 1e-3, 2e-2, "m²")?;
        in_range("rail.second_moment_vertical_m4", r.second_moment_vertical_m4, 1e-7, 1e-3, "m⁴")?;
        in_range("rail.second_moment_lateral_m4", r.second_moment_lateral_m4, 1e-7, 1e-3, "m⁴")?;
        in_range("rail.torsion_constant_m4", r.torsion_constant_m4, 1e-8, 1e-4, "m⁴")?;
        in_range("rail.shear_coefficient_vertical", r.shear_coefficient_vertical, 0.1, 1.0, "")?;
        in_range("rail.shear_coefficient_lateral", r.shear_coefficient_lateral, 0.1, 1.0, "")?;
        in_range("rail.youngs_modulus_pa", r.youngs_modulus_pa, 1e10, 1e12, "Pa")?;
        in_range("rail.poisson_ratio", r.poisson_ratio, 0.0, 0.49, "")?;
        in_range("rail.height_m", r.height_m, 0.05, 0.4, "m")?;
        in_range("rail.centroid_height_m", r.centroid_height_m, 0.01, r.height_m, "m")?;
        in_range("rail.foot_width_m", r.foot_width_m, 0.05, 0.3, "m")?;
        in_range("rail.density", r.density_kg_m3(), 1000.0, 20000.0, "kg/m³ (mass per length over area)")?;
        in_range("length_m", self.length_m, 1.0, 30.0, "m")?;
        in_range("sleeper_spacing_m", self.sleeper_spacing_m, 0.3, 1.5, "m")?;
        let f = &self.fastener;
        in_range("fastener.width_m", f.width_m, 0.01, 0.9 * self.sleeper_spacing_m, "m")?;
        in_range("fastener.vertical_stiffness_n_m", f.vertical_stiffness_n_m, 0.0, 1e11, "N/m")?;
        in_range("fastener.lateral_stiffness_n_m", f.lateral_stiffness_n_m, 0.0, 1e11, "N/m")?;
        in_range("fastener.vertical_damping_n_s_m", f.vertical_damping_n_s_m, 0.0, 1e7, "N·s/m")?;
        in_range("fastener.lateral_damping_n_s_m", f.lateral_damping_n_s_m, 0.0, 1e7, "N·s/m")?;
        in_range("rail_centre_distance_m", self.rail_centre_distance_m, 0.5, 2.5, "m")?;
        if !(self.wheelsets == 1 || self.wheelsets == 2) {
            return Err(bad("wheelsets", format!("wheelsets must be 1 or 2 (a bogie), got {}", self.wheelsets)));
        }
        in_range("wheelbase_m", self.wheelbase_m, 1.0, 4.0, "m")?;
        if self.wheelsets == 2 && self.wheelbase_m > self.length_m - self.sleeper_spacing_m {
            return Err(bad("wheelbase_m", format!("wheelbase_m ({} m) must leave at least one sleeper spacing of rail ({} m long)", self.wheelbase_m, self.length_m)));
        }
        if let Some(k) = self.contact_vertical_stiffness_n_m {
            in_range("contact_vertical_stiffness_n_m", k, 1e5, 1e11, "N/m")?;
        }
        in_range("contact_lateral_stiffness_n_m", self.contact_lateral_stiffness_n_m, 0.0, 1e11, "N/m")?;
        in_range("element_length_m", self.element_length_m, 0.005, 0.2, "m")?;
        in_range("rail_mode_cutoff_hz", self.rail_mode_cutoff_hz, 1000.0, 50000.0, "Hz")?;
        if self.sleepers().is_empty() {
            return Err(bad("length_m", "the rail is too short to hold a fastener".into()));
        }
        let nodes = self.mesh().len();
        if nodes > MAX_RAIL_NODES {
            return Err(Error::limit("element_length_m", format!("the rail would have {nodes} nodes, at most {MAX_RAIL_NODES}: use longer elements or a shorter rail")).into());
        }
        Ok(())
    }

    /// The wheels' positions along the rail, m: one wheelset at the middle, or a
    /// bogie centred on it.
    pub fn wheel_positions_m(&self) -> Vec<f64> {
        let c = 0.5 * self.length_m;
        if self.wheelsets == 2 {
            vec![c - 0.5 * self.wheelbase_m, c + 0.5 * self.wheelbase_m]
        } else {
            vec![c]
        }
    }

    /// Sleeper centres, m: spaced evenly about the middle of the rail so that the
    /// first wheel stands mid-span or over a sleeper, each fastener wholly on the rail.
    pub fn sleepers(&self) -> Vec<f64> {
        let s = self.sleeper_spacing_m;
        let x0 = self.wheel_positions_m()[0] + if self.wheel_position == WheelPosition::MidSpan { 0.5 * s } else { 0.0 };
        let half = 0.5 * self.fastener.width_m;
        let k_lo = ((half - x0) / s).ceil() as i64;
        let k_hi = ((self.length_m - half - x0) / s).floor() as i64;
        (k_lo..=k_hi).map(|k| x0 + k as f64 * s).filter(|x| *x >= half - 1e-12 && *x <= self.length_m - half + 1e-12).collect()
    }

    /// Node positions along the rail, m: the ends, every fastener's edges and
    /// centre, every wheel, then elements no longer than `element_length_m`.
    pub fn mesh(&self) -> Vec<f64> {
        let mut breaks = vec![0.0, self.length_m];
        let half = 0.5 * self.fastener.width_m;
        for x in self.sleepers() {
            breaks.extend([x - half, x, x + half]);
        }
        breaks.extend(self.wheel_positions_m());
        crate::sorting::sort_by(&mut breaks, |a, b| a.total_cmp(b));
        breaks.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let mut nodes = vec![breaks[0]];
        for w in breaks.windows(2) {
            let n = ((w[1] - w[0]) / self.element_length_m).ceil().max(1.0) as usize;
            for k in 1..=n {
                nodes.push(w[0] + (w[1] - w[0]) * k as f64 / n as f64);
            }
        }
        nodes
    }
}

type Mat6 = SMatrix<f64, 6, 6>;

/// 4-point Gauss–Legendre rule on [0, 1].
const GAUSS: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_9),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_1),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_1),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_9),
];

/// Hermite shape functions on [0, l] at ξ = x/l, for [w0, θ0, w1, θ1].
pub(crate) fn hermite(xi: f64, l: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [1.0 - 3.0 * x2 + 2.0 * x3, l * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, l * (x3 - x2)]
}

/// ∫ Bᵀ B dx of an elastic foundation under the foot over one element, on
/// [v0, ψ0, φ0, v1, ψ1, φ1] for the lateral spring acting at the foot, v + h φ (h the
/// centroid's height above the foot), per unit foundation stiffness per length.
fn foot_lateral(l: f64, h: f64) -> Mat6 {
    let mut k = Mat6::zeros();
    for (xi, wt) in GAUSS {
        let n = hermite(xi, l);
        let b = [n[0], n[1], h * (1.0 - xi), n[2], n[3], h * xi];
        for i in 0..6 {
            for j in 0..6 {
                k[(i, j)] += wt * l * b[i] * b[j];
            }
        }
    }
    k
}

/// ∫ Nᵀ N dx of the vertical (Hermite) field over one element, on [w0, θ0, w1, θ1].
pub(crate) fn hermite_gram(l: f64) -> SMatrix<f64, 4, 4> {
    let mut k = SMatrix::<f64, 4, 4>::zeros();
    for (xi, wt) in GAUSS {
        let n = hermite(xi, l);
        for i in 0..4 {
            for j in 0..4 {
                k[(i, j)] += wt * l * n[i] * n[j];
            }
        }
    }
    k
}

/// One rail on its fasteners: M, C, K on [`RAIL_DOF`] per node (ends not yet held).
#[derive(Debug, Clone)]
pub struct Rail {
    pub nodes_m: Vec<f64>,
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// DOFs left free by the end conditions.
    pub free_dofs: Vec<usize>,
}

impl Rail {
    /// Assembles one rail of `track`.
    pub fn new(track: &TrackModel) -> Result<Self, Errors> {
        track.validate()?;
        let r = &track.rail;
        let nodes = track.mesh();
        let n = nodes.len() * RAIL_DOF;
        let mut m = DMatrix::zeros(n, n);
        let mut c = DMatrix::zeros(n, n);
        let mut k = DMatrix::zeros(n, n);
        let (e, g, rho) = (r.youngs_modulus_pa, r.shear_modulus_pa(), r.density_kg_m3());
        let f = &track.fastener;
        let half = 0.5 * f.width_m;
        let sleepers = track.sleepers();
        // Per length under a fastener: vertical and lateral, and the twist the pad's
        // vertical stiffness resists over the foot's width (k b² / 12 for a uniform pad).
        let kv = f.vertical_stiffness_n_m / f.width_m;
        let kl = f.lateral_stiffness_n_m / f.width_m;
        let cv = f.vertical_damping_n_s_m / f.width_m;
        let cl = f.lateral_damping_n_s_m / f.width_m;
        let b2 = r.foot_width_m * r.foot_width_m / 12.0;
        for (el, w) in nodes.windows(2).enumerate() {
            let l = w[1] - w[0];
            let at = el * RAIL_DOF;
            let planes = [
                ([LAT, LAT_SLOPE], r.second_moment_lateral_m4, r.shear_coefficient_lateral),
                ([VERT, VERT_SLOPE], r.second_moment_vertical_m4, r.shear_coefficient_vertical),
            ];
            for (d, i, kappa) in planes {
                let phi = 12.0 * e * i / (kappa * g * r.area_m2 * l * l);
                let ke = plane_stiffness(e * i, phi, l);
                let me = plane_mass(rho * r.area_m2 * l, phi, l) + plane_rotary(rho * i, phi, l);
                let idx = [at + d[0], at + d[1], at + RAIL_DOF + d[0], at + RAIL_DOF + d[1]];
                for a in 0..4 {
                    for b in 0..4 {
                        k[(idx[a], idx[b])] += ke[(a, b)];
                        m[(idx[a], idx[b])] += me[(a, b)];
                    }
                }
            }
            // St Venant twist: G J / l, and the polar inertia ρ (I_v + I_l) l / 12 [5 1; 1 5],
            // the mean of the consistent and lumped matrices, whose frequencies converge
            // as h⁴ on linear elements rather than h² (Krieg & Key 1973).
            let gj = g * r.torsion_constant_m4 / l;
            let jp = rho * (r.second_moment_vertical_m4 + r.second_moment_lateral_m4) * l / 12.0;
            let tw = [at + TWIST, at + RAIL_DOF + TWIST];
            for a in 0..2 {
                for b in 0..2 {
                    let sgn = if a == b { 1.0 } else { -1.0 };
                    k[(tw[a], tw[b])] += gj * sgn;
                    m[(tw[a], tw[b])] += jp * if a == b { 5.0 } else { 1.0 };
                }
            }
            // The element lies under a fastener when its middle does.
            let mid = 0.5 * (w[0] + w[1]);
            if sleepers.iter().any(|s| (mid - s).abs() < half) {
                let lat = foot_lateral(l, r.centroid_height_m);
                let lidx = [at + LAT, at + LAT_SLOPE, at + TWIST, at + RAIL_DOF + LAT, at + RAIL_DOF + LAT_SLOPE, at + RAIL_DOF + TWIST];
                for a in 0..6 {
                    for b in 0..6 {
                        k[(lidx[a], lidx[b])] += kl * lat[(a, b)];
                        c[(lidx[a], lidx[b])] += cl * lat[(a, b)];
                    }
                }
                let ver = hermite_gram(l);
                let vidx = [at + VERT, at + VERT_SLOPE, at + RAIL_DOF + VERT, at + RAIL_DOF + VERT_SLOPE];
                for a in 0..4 {
                    for b in 0..4 {
                        k[(vidx[a], vidx[b])] += kv * ver[(a, b)];
                        c[(vidx[a], vidx[b])] += cv * ver[(a, b)];
                    }
                }
                for a in 0..2 {
                    for b in 0..2 {
                        // The same mean matrix as the twist's inertia (a foundation on
                        // the twist acts as a negative inertia in its eigenproblem).
                        let v = l / 12.0 * if a == b { 5.0 } else { 1.0 };
                        k[(tw[a], tw[b])] += kv * b2 * v;
                        c[(tw[a], tw[b])] += cv * b2 * v;
                    }
                }
            }
        }
        let last = nodes.len() - 1;
        let held: Vec<usize> = match track.rail_ends {
            RailEnds::Free => vec![],
            RailEnds::Pinned => [0, last].iter().flat_map(|&nd| [LAT, VERT, TWIST].map(|d| nd * RAIL_DOF + d)).collect(),
            RailEnds::Clamped => [0, last].iter().flat_map(|&nd| (0..RAIL_DOF).map(move |d| nd * RAIL_DOF + d)).collect(),
        };
        let free_dofs = (0..n).filter(|i| !held.contains(i)).collect();
        Ok(Self { nodes_m: nodes, mass: m, damping: c, stiffness: k, free_dofs })
    }

    /// The node at `x_m` (a mesh node by construction for wheels and fasteners).
    pub fn node_at(&self, x_m: f64) -> Option<usize> {
        self.nodes_m.iter().position(|x| (x - x_m).abs() < 1e-9)
    }

    /// The rail's undamped modes on its fasteners, mass-normalised, on all DOFs (held
    /// ones zero). The vertical plane and the lateral–twist motion do not couple in
    /// a rail alone (the section is symmetric about its vertical axis), so each is
    /// solved apart: two small problems instead of one large one.
    pub fn modes(&self) -> Result<RailModes, Errors> {
        let n = self.mass.nrows();
        let mut omega_sq = Vec::new();
        let mut columns: Vec<(RailMotion, Vec<f64>)> = Vec::new();
        for (motion, dofs) in [(RailMotion::Vertical, vec![VERT, VERT_SLOPE]), (RailMotion::LateralTwist, vec![LAT, LAT_SLOPE, TWIST])] {
            let idx: Vec<usize> = self.free_dofs.iter().copied().filter(|i| dofs.contains(&(i % RAIL_DOF))).collect();
            let sub = |a: &DMatrix<f64>| DMatrix::from_fn(idx.len(), idx.len(), |i, j| a[(idx[i], idx[j])]);
            let StandstillBasis { omega_sq: w2, vectors } = symmetric_modes(&sub(&self.mass), &sub(&self.stiffness))?;
            for (j, w) in w2.iter().enumerate() {
                let mut full = vec![0.0; n];
                for (i, &d) in idx.iter().enumerate() {
                    full[d] = vectors[(i, j)];
                }
                omega_sq.push(*w);
                columns.push((motion, full));
            }
        }
        let mut order: Vec<usize> = (0..omega_sq.len()).collect();
        crate::sorting::sort_by(&mut order, |&a, &b| omega_sq[a].total_cmp(&omega_sq[b]));
        let vectors = DMatrix::from_fn(n, order.len(), |r, c| columns[order[c]].1[r]);
        let motion = order.iter().map(|&j| columns[j].0).collect();
        let omega_sq = order.iter().map(|&j| omega_sq[j]).collect();
        let mut rm = RailModes { omega_sq, vectors, motion, family: Vec::new(), order: Vec::new() };
        rm.name(self);
        Ok(rm)
    }
}

/// Which motion a rail mode belongs to (the two uncoupled problems).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RailMotion {
    Vertical,
    LateralTwist,
}

/// A rail mode's kind, for its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RailFamily {
    VerticalBending,
    LateralBending,
    /// Lateral bending and twist together (neither holds nine tenths of the kinetic energy).
    LateralBendingTorsion,
    Torsion,
}

impl RailFamily {
    pub fn words(self) -> &'static str {
        match self {
            RailFamily::VerticalBending => "vertical bending",
            RailFamily::LateralBending => "lateral bending",
            RailFamily::LateralBendingTorsion => "lateral bending–torsion",
            RailFamily::Torsion => "torsion",
        }
    }
}

/// One rail's modes, ascending: ω², mass-normalised shapes on the rail's DOFs, and
/// each mode's family and rank within it (1 for the lowest), as the wheelset's modes
/// are numbered.
#[derive(Debug, Clone)]
pub struct RailModes {
    pub omega_sq: Vec<f64>,
    pub vectors: DMatrix<f64>,
    pub motion: Vec<RailMotion>,
    pub family: Vec<RailFamily>,
    pub order: Vec<u32>,
}

/// A lateral–twist mode is lateral bending (or torsion) when that part holds at
/// least this share of its kinetic energy.
pub const RAIL_FAMILY_FRACTION: f64 = 0.9;

impl RailModes {
    fn name(&mut self, rail: &Rail) {
        let n = self.vectors.nrows();
        let mut seen: Vec<(RailFamily, u32)> = Vec::new();
        for j in 0..self.omega_sq.len() {
            let fam = match self.motion[j] {
                RailMotion::Vertical => RailFamily::VerticalBending,
                RailMotion::LateralTwist => {
                    let x = self.vectors.column(j);
                    let part = |keep: &dyn Fn(usize) -> bool| -> f64 {
                        let mut e = 0.0;
                        for a in (0..n).filter(|&a| keep(a % RAIL_DOF)) {
                            for b in (0..n).filter(|&b| keep(b % RAIL_DOF)) {
                                e += x[a] * rail.mass[(a, b)] * x[b];
                            }
                        }
                        e
                    };
                    let lat = part(&|d| d == LAT || d == LAT_SLOPE);
                    let tw = part(&|d| d == TWIST);
                    let share = lat / (lat + tw).max(1e-300);
                    if share >= RAIL_FAMILY_FRACTION {
                        RailFamily::LateralBending
                    } else if share <= 1.0 - RAIL_FAMILY_FRACTION {
                        RailFamily::Torsion
                    } else {
                        RailFamily::LateralBendingTorsion
                    }
                }
            };
            let rank = match seen.iter_mut().find(|(f, _)| *f == fam) {
                Some((_, r)) => {
                    *r += 1;
                    *r
                }
                None => {
                    seen.push((fam, 1));
                    1
                }
            };
            self.family.push(fam);
            self.order.push(rank);
        }
    }

    pub fn frequency_hz(&self, j: usize) -> f64 {
        self.omega_sq[j].max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
    }

    /// "rail lateral bending 8".
    pub fn label(&self, j: usize) -> String {
        format!("rail {} {}", self.family[j].words(), self.order[j])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_track_is_valid_and_puts_nodes_at_wheels_and_fasteners() {
        let t = TrackModel::default();
        t.validate().unwrap();
        let rail = Rail::new(&t).unwrap();
        for x in t.wheel_positions_m() {
            assert!(rail.node_at(x).is_some(), "wheel at {x}");
        }
        // Mid-span: the wheels are halfway between two sleepers.
        let s = t.sleepers();
        for x in t.wheel_positions_m() {
            let d = s.iter().map(|y| (y - x).abs()).fold(f64::MAX, f64::min);
            assert!((d - 0.3125).abs() < 1e-9, "{d}");
        }
        assert_eq!(s.len(), 10);
        let t2 = TrackModel { wheel_position: WheelPosition::OverSleeper, ..t.clone() };
        assert_eq!(t2.sleepers().len(), 9);
    }
}
