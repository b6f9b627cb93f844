//! The rotor model's modes and Campbell diagram as the command line and the page
//! show them: speeds in rpm or km/h at a wheel diameter, rows of plain numbers
//! and words, inputs checked with messages that name the field.

use serde::{Deserialize, Serialize};

use crate::calculator::DEFAULT_FREQUENCY_HZ;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{Limit, CAMPBELL_BUDGET, DIAMETER_MM, SPEED_KMH};
use wheel_polygon_core::rotor::modal::{self, Family, ModalSolver, ModeKey, Plane, Solver, Whirl};
use wheel_polygon_core::rotor::{assemble, Assembled, RotorModel, U, V};
use wheel_polygon_core::units::{kmh_to_m_s, mm_to_m};
use wheel_polygon_core::wheel_rail::{self, contact::CreepLaw};

/// Spin speed in rpm (either sense of rotation).
pub const SPEED_RPM: Limit = Limit { what: "spin speed", unit: "rpm", min: -100_000.0, max: 100_000.0, min_inclusive: true };
/// How many modes one request may list.
pub const MAX_MODES: usize = 60;

const RPM_PER_RAD_S: f64 = 30.0 / std::f64::consts::PI;

/// Wheel spin speed Ω = 2 v / D in rad/s for a train speed and wheel diameter.
pub fn spin_from_train(speed_kmh: f64, diameter_mm: f64) -> Result<f64, Errors> {
    SPEED_KMH.check("speed_kmh", speed_kmh)?;
    DIAMETER_MM.check("diameter_mm", diameter_mm)?;
    Ok(wheel_polygon_core::critical::angular_velocity_rad_s(kmh_to_m_s(speed_kmh), mm_to_m(diameter_mm)))
}

/// The page's wheelset panel: the modes it lists at the calculator's speed (with
/// their standstill names), and its Campbell diagram's speeds (evenly over the
/// calculator's speed range) and modes (docs/wheelset.md).
pub const PANEL_MODES: usize = 12;
pub const PANEL_CAMPBELL_SPEEDS: usize = 37;
pub const PANEL_CAMPBELL_MODES: usize = 10;
/// The panel's chart heights: the axle drawing in px, the mode shape and the
/// Campbell diagram as a fraction of their width.
pub const PANEL_AXLE_HEIGHT_PX: u32 = 260;
pub const PANEL_SHAPE_ASPECT: f64 = 0.55;
pub const PANEL_CAMPBELL_ASPECT: f64 = 0.6;

/// What the page's wheelset panel shows for one view: the calculator's operating
/// point and speed and order ranges, and the width of each chart. An order end that
/// is missing or null (the calculator's blank "from each f1") is taken from the
/// constant-frequency mode (see [`Wheelset::train_campbell_open`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PanelView {
    pub speed_kmh: f64,
    pub diameter_mm: f64,
    pub speed_min_kmh: f64,
    pub speed_max_kmh: f64,
    #[serde(default)]
    pub order_min: Option<u32>,
    #[serde(default)]
    pub order_max: Option<u32>,
    pub axle_width_px: u32,
    pub shape_width_px: u32,
    pub campbell_width_px: u32,
}

/// The panel's numbers for one view: the modes (with shapes) at the operating point
/// and the Campbell diagram over the speed range (the edge draws the charts).
pub struct Panel {
    pub modes: ModesReport,
    pub campbell: TrainCampbell,
}

/// The constant-frequency mode: the wheelset's third vertical bending (paper,
/// section 3.2). The page marks it, the Campbell diagram lists its crossings and
/// the transient run names its peak after it.
pub const CONSTANT_FREQUENCY_MODE: ModeKey = ModeKey::new(Plane::Vertical, Family::Bending, 3);

/// A mode's deflection along the axle in both planes (real, phase-aligned,
/// largest translation 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShape {
    pub node_positions_m: Vec<f64>,
    pub longitudinal: Vec<f64>,
    pub vertical: Vec<f64>,
}

/// A mode as reported: the solver's numbers and names, and optionally its shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    #[serde(flatten)]
    pub mode: modal::Mode,
    /// Whether this is the constant-frequency mode ([`CONSTANT_FREQUENCY_MODE`]).
    #[serde(default)]
    pub constant_frequency: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<ModeShape>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModesReport {
    pub model_name: String,
    pub speed_rpm: f64,
    pub speed_rad_s: f64,
    /// Whether these are the modes of the wheelset on its track (a train speed was
    /// given): the contact springs and the creep law's damper G a b C11 / v at the
    /// wheels ([`wheel_rail::on_track`]); false for the free rotor at a spin speed.
    #[serde(default)]
    pub on_track: bool,
    /// On the track: the creep damper on each wheel's longitudinal motion, N·s/m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_damping_n_s_per_m: Option<f64>,
    /// On the track: the creep law that gives it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub creep_law: Option<String>,
    /// Standstill modes in the reduced basis that gave these results.
    pub basis_modes: usize,
    pub degrees_of_freedom: usize,
    pub modes: Vec<ModeRow>,
    /// Where the constant-frequency mode's frequency comes from, in words: for the
    /// default wheelset, calibrated to the paper's beam-model value of it (581.6 Hz, its
    /// Figure 8; not a prediction of this model); for any other model, as the model computes it.
    #[serde(default)]
    pub constant_frequency_basis: String,
}

/// What the model's constant frequency rests on ([`ModesReport::constant_frequency_basis`]).
pub fn constant_frequency_basis(model: &RotorModel) -> String {
    let default = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default();
    if *model == default.model() {
        // The same wheelset with the paper's equal-diameter axle under the wheels (solved once).
        static WITHOUT: std::sync::OnceLock<String> = std::sync::OnceLock::new();
        let without = WITHOUT.get_or_init(|| {
            let paper = wheel_polygon_core::rotor::wheelset::WheelsetParameters { hub_outer_diameter_m: 0.19, ..default }.model();
            wheel_polygon_core::rotor::calibration::mode_frequency(&paper, "vertical bending 3").map(|f| format!("{f:.1} Hz")).unwrap_or_else(|_| "—".into())
        });
        format!(
            "The default wheelset's vertical bending 3 is calibrated to the paper's beam-model constant frequency (581.6 Hz at standstill, its Figure 8; \
             the paper measured 575.6–580.1 Hz on the line and found 579.56 Hz in its transient run): \
             the wheel-seat hub section's outer diameter ({:.1} mm) was chosen to put it there; without that stiffening the model gives {without}. \
             It is the paper's value carried by the model, not the model's prediction: for another wheelset, calibrate to its own measured frequency.",
            default.hub_outer_diameter_m * 1e3
        )
    } else {
        "As this model computes it; calibrate the model to a measured frequency (wheel-polygon calibrate) before reading critical speeds from it.".into()
    }
}

fn check_count(count: usize) -> Result<usize, Errors> {
    if (1..=MAX_MODES).contains(&count) {
        Ok(count)
    } else {
        Err(Error::new("count", format!("number of modes must be between 1 and {MAX_MODES}, got {count}")).into())
    }
}

/// The lowest `count` modes of `model` at spin speed `speed_rad_s`. At speed
/// each mode is named after the standstill mode it grows out of (followed by
/// MAC in LEAD_IN steps), as the Campbell diagram names them.
pub fn modes(
    model: &RotorModel,
    speed_rad_s: f64,
    count: usize,
    with_shapes: bool,
    standstill_names: bool,
) -> Result<ModesReport, Errors> {
    Wheelset::new(model.clone())?.modes(speed_rad_s, count, with_shapes, standstill_names)
}

/// A wheelset model checked and assembled once: its modes, Campbell diagrams and
/// mode shapes reuse the assembly, so one edit on the page costs one parse.
#[derive(Debug, Clone)]
pub struct Wheelset {
    model: RotorModel,
    asm: Assembled,
}

impl Wheelset {
    pub fn new(model: RotorModel) -> Result<Self, Errors> {
        let asm = assemble(&model)?;
        Ok(Self { model, asm })
    }

    pub fn model(&self) -> &RotorModel {
        &self.model
    }

    /// Axial positions of the disks (wheels, brake discs), m.
    pub fn disk_positions_m(&self) -> Vec<f64> {
        let z = self.model.node_positions_m();
        self.model.disks.iter().map(|d| z[d.node]).collect()
    }

    /// Standstill frequency of the constant-frequency mode, Hz.
    pub fn constant_frequency_hz(&self) -> Result<f64, Errors> {
        wheel_polygon_core::rotor::calibration::key_frequency_assembled(&self.asm, CONSTANT_FREQUENCY_MODE)
    }

    /// See [`modes`].
    pub fn modes(&self, speed_rad_s: f64, count: usize, with_shapes: bool, standstill_names: bool) -> Result<ModesReport, Errors> {
        let model = &self.model;
        let count = check_count(count)?;
        SPEED_RPM.check("speed_rpm", speed_rad_s * RPM_PER_RAD_S)?;
        let asm = &self.asm;
        let solver = ModalSolver::new(asm)?;
        let basis_modes = solver.converged_basis_size(speed_rad_s, count, usize::MAX)?;
        // The basis is converged once above; solving in exactly that basis gives the
        // same modes as a second convergence would.
        let mut modes = solver.modes(speed_rad_s, count, Solver::Fixed(basis_modes))?;
        if standstill_names && speed_rad_s != 0.0 {
            let steps: Vec<f64> = (0..=LEAD_IN).map(|i| speed_rad_s * i as f64 / LEAD_IN as f64).collect();
            let tracks = modal::campbell(&solver, &steps, count, Solver::Reduced(usize::MAX))?;
            for m in modes.iter_mut() {
                let nearest = tracks.iter().min_by(|a, b| {
                    let da = (a.frequencies_hz[LEAD_IN] - m.damped_frequency_hz).abs();
                    let db = (b.frequencies_hz[LEAD_IN] - m.damped_frequency_hz).abs();
                    da.total_cmp(&db)
                });
                if let Some(t) = nearest.filter(|t| (t.frequencies_hz[LEAD_IN] - m.damped_frequency_hz).abs() < 1e-4 * m.damped_frequency_hz) {
                    m.key = t.key;
                    m.label = t.label.clone();
                }
            }
        }
        Ok(ModesReport {
            model_name: model.name.clone(),
            speed_rpm: speed_rad_s * RPM_PER_RAD_S,
            speed_rad_s,
            on_track: false,
            contact_damping_n_s_per_m: None,
            creep_law: None,
            basis_modes,
            degrees_of_freedom: asm.dof(),
            modes: modes
                .iter()
                .map(|m| ModeRow {
                    shape: with_shapes.then(|| ModeShape {
                        node_positions_m: asm.node_positions_m.clone(),
                        longitudinal: m.deflection(U),
                        vertical: m.deflection(V),
                    }),
                    constant_frequency: m.key == CONSTANT_FREQUENCY_MODE,
                    mode: m.clone(),
                })
                .collect(),
            constant_frequency_basis: constant_frequency_basis(model),
        })
    }
}

/// The creep law of the modes on the track: the rail runs' default, the paper's
/// (section 4: G 7.9e10 Pa, a 10 mm, b 5 mm, C11 5.10; G a b C11 = 2.01e7 N).
pub fn track_creep_law() -> CreepLaw {
    wheel_polygon_core::wheel_rail::RunSettings::default().creep
}

/// How a report names [`track_creep_law`].
fn creep_law_text(c: &CreepLaw) -> String {
    let whose = if *c == track_creep_law() { "the rail runs' default (paper, section 4)" } else { "the run's" };
    format!(
        "Kalker's linear creep law, {whose}: G {:.3e} Pa, a {} mm, b {} mm, C11 {}; G a b C11 = {:.4e} N",
        c.shear_modulus_pa,
        c.a_m * 1e3,
        c.b_m * 1e3,
        c.c11,
        c.stiffness_n(),
    )
}

/// The lowest `count` modes of the wheelset on its track at a train speed (km/h) on
/// wheels of `diameter_mm`: the free rotor's matrices at the spin Ω = 2 v / D with the
/// creep law's damper G a b C11 / v on each wheel's longitudinal motion
/// ([`wheel_rail::on_track`], [`track_creep_law`]). Named after the standstill mode each
/// grows out of, followed from Ω = 0 with the damper of this speed.
pub fn modes_on_track(model: &RotorModel, speed_kmh: f64, diameter_mm: f64, count: usize, with_shapes: bool, standstill_names: bool) -> Result<ModesReport, Errors> {
    Wheelset::new(model.clone())?.modes_on_track(speed_kmh, diameter_mm, count, with_shapes, standstill_names)
}

/// Campbell diagram of the wheelset on its track over train speeds (km/h) at one wheel
/// diameter: at each speed the modes of [`modes_on_track`], the creep damper of that
/// speed; followed from speed to speed by MAC and named by their standstill shape.
pub fn campbell_on_track(model: &RotorModel, speeds_kmh: &[f64], diameter_mm: f64, count: usize) -> Result<CampbellReport, Errors> {
    Wheelset::new(model.clone())?.campbell_on_track(speeds_kmh, diameter_mm, count)
}

impl Wheelset {
    /// The linear wheelset on its track at a train speed, checked in km/h and mm.
    fn track_at(&self, speed_kmh: f64, diameter_mm: f64, field: &str) -> Result<wheel_rail::OnTrack, Errors> {
        SPEED_KMH.check(field, speed_kmh)?;
        DIAMETER_MM.check("diameter_mm", diameter_mm)?;
        wheel_rail::on_track(&self.model, kmh_to_m_s(speed_kmh), mm_to_m(diameter_mm), &track_creep_law())
    }

    /// See [`modes_on_track`].
    pub fn modes_on_track(&self, speed_kmh: f64, diameter_mm: f64, count: usize, with_shapes: bool, standstill_names: bool) -> Result<ModesReport, Errors> {
        self.modes_on_track_with(speed_kmh, diameter_mm, &track_creep_law(), count, with_shapes, standstill_names)
    }

    /// [`Self::modes_on_track`] with another creep law (a run's own).
    pub fn modes_on_track_with(&self, speed_kmh: f64, diameter_mm: f64, creep: &CreepLaw, count: usize, with_shapes: bool, standstill_names: bool) -> Result<ModesReport, Errors> {
        SPEED_KMH.check("speed_kmh", speed_kmh)?;
        DIAMETER_MM.check("diameter_mm", diameter_mm)?;
        let track = wheel_rail::on_track(&self.model, kmh_to_m_s(speed_kmh), mm_to_m(diameter_mm), creep)?;
        let on = Wheelset { model: self.model.clone(), asm: track.assembled };
        let mut r = on.modes(track.spin_rad_s, count, with_shapes, standstill_names)?;
        r.on_track = true;
        r.contact_damping_n_s_per_m = Some(track.contact_damping_n_s_per_m);
        r.creep_law = Some(creep_law_text(creep));
        Ok(r)
    }

    /// See [`campbell_on_track`].
    pub fn campbell_on_track(&self, speeds_kmh: &[f64], diameter_mm: f64, count: usize) -> Result<CampbellReport, Errors> {
        let count = check_count(count)?;
        if speeds_kmh.is_empty() || speeds_kmh.len() > modal::MAX_CAMPBELL_SPEEDS {
            return Err(Error::new("speeds_kmh", format!("give 1 to {} speeds, got {}", modal::MAX_CAMPBELL_SPEEDS, speeds_kmh.len())).into());
        }
        let tracks: Vec<wheel_rail::OnTrack> = speeds_kmh.iter().map(|&v| self.track_at(v, diameter_mm, "speeds_kmh")).collect::<Result<_, _>>()?;
        let solvers: Vec<ModalSolver> = tracks.iter().map(|t| ModalSolver::new(&t.assembled)).collect::<Result<_, _>>()?;
        // One basis for every speed: the larger of what converges at the slowest speed
        // (the largest damper) and at the fastest (the largest gyroscopic coupling).
        let (slow, fast) = (0, speeds_kmh.len() - 1);
        let basis = solvers[slow]
            .converged_basis_size(tracks[slow].spin_rad_s, count, usize::MAX)?
            .max(solvers[fast].converged_basis_size(tracks[fast].spin_rad_s, count, usize::MAX)?);
        // Work: the free rotor's diagram plus a standstill eigen-solve at each speed.
        let n = self.asm.dof();
        let operations = campbell_operations(n, basis, count, speeds_kmh.len() + LEAD_IN) + 10.0 * (n as f64).powi(3) * speeds_kmh.len() as f64;
        let what = format!("this Campbell diagram on the track follows {count} modes over {} speeds in a basis of {basis} modes of the {n}-DOF model", speeds_kmh.len());
        CAMPBELL_BUDGET.check("count", operations, &what, "give fewer speeds or fewer modes (--count)")?;
        // The first speed's modes, named from standstill with that speed's damper.
        let first = Wheelset { model: self.model.clone(), asm: tracks[0].assembled.clone() }.modes(tracks[0].spin_rad_s, count, false, true)?;
        let mut rows: Vec<CampbellRow> = first
            .modes
            .iter()
            .map(|m| CampbellRow { key: m.mode.key, label: m.mode.label.clone(), frequencies_hz: vec![m.mode.damped_frequency_hz], whirl: vec![m.mode.whirl], log_dec: vec![m.mode.log_dec] })
            .collect();
        let mut last: Vec<_> = first.modes.into_iter().map(|m| m.mode.shape).collect();
        for (solver, track) in solvers.iter().zip(&tracks).skip(1) {
            // A spare few candidates let a mode that crosses the top of the list be found.
            let cands = solver.modes(track.spin_rad_s, count + 4, Solver::Fixed(basis))?;
            let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(last.len() * cands.len());
            for (t, shape) in last.iter().enumerate() {
                for (c, m) in cands.iter().enumerate() {
                    pairs.push((modal::mac(shape, &m.shape), t, c));
                }
            }
            wheel_polygon_core::sorting::sort_by(&mut pairs, |a, b| b.0.total_cmp(&a.0));
            let mut assigned: Vec<Option<usize>> = vec![None; rows.len()];
            let mut taken = vec![false; cands.len()];
            for (_, t, c) in pairs {
                if assigned[t].is_none() && !taken[c] {
                    assigned[t] = Some(c);
                    taken[c] = true;
                }
            }
            for (t, a) in assigned.into_iter().enumerate() {
                let m = &cands[a.ok_or_else(|| Errors::numerical("a mode on the track could not be followed across speeds"))?];
                rows[t].frequencies_hz.push(m.damped_frequency_hz);
                rows[t].whirl.push(m.whirl);
                rows[t].log_dec.push(m.log_dec);
                last[t] = m.shape.clone();
            }
        }
        Ok(CampbellReport {
            speeds_rpm: tracks.iter().map(|t| t.spin_rad_s * RPM_PER_RAD_S).collect(),
            on_track: true,
            contact_damping_n_s_per_m: tracks.iter().map(|t| t.contact_damping_n_s_per_m).collect(),
            creep_law: Some(creep_law_text(&track_creep_law())),
            modes: rows,
        })
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellRow {
    pub key: ModeKey,
    pub label: String,
    pub frequencies_hz: Vec<f64>,
    pub whirl: Vec<Whirl>,
    pub log_dec: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellReport {
    pub speeds_rpm: Vec<f64>,
    /// Whether the modes are those of the wheelset on its track at each train speed
    /// (see [`ModesReport::on_track`]); false for the free rotor at spin speeds.
    #[serde(default)]
    pub on_track: bool,
    /// On the track: the creep damper G a b C11 / v at each speed, N·s/m (empty for the free rotor).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub contact_damping_n_s_per_m: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub creep_law: Option<String>,
    pub modes: Vec<CampbellRow>,
}

/// Parses "START:STOP:COUNT" into COUNT evenly spaced speeds (COUNT 2 … max), by
/// the rule every sweep follows ([`wheel_polygon_core::limits::parse_steps`]).
pub fn parse_sweep(field: &str, text: &str, limit: &Limit, max: usize) -> Result<Vec<f64>, Errors> {
    let example = if limit.unit == "rpm" { "0:3000:31" } else { "1:400:100" };
    Ok(wheel_polygon_core::limits::parse_steps(field, text, limit, (2, max), example, "speeds")?)
}

/// `n` evenly spaced values from `start` to `stop` inclusive.
pub fn sweep(field: &str, start: f64, stop: f64, n: usize, max: usize) -> Result<Vec<f64>, Errors> {
    if !(2..=max).contains(&n) {
        return Err(Error::new(field, format!("{field}: the number of speeds must be between 2 and {max}, got {n}")).into());
    }
    if !(start.is_finite() && stop.is_finite()) || start == stop {
        return Err(Error::new(field, format!("{field}: start and stop must differ, got {start} and {stop}")).into());
    }
    Ok((0..n).map(|i| start + (stop - start) * i as f64 / (n - 1) as f64).collect())
}

/// Steps from standstill to the first speed of a diagram that does not start at zero.
pub const LEAD_IN: usize = 8;

/// Campbell diagram over `speeds_rpm`, modes followed by MAC and named by their
/// standstill shape.
pub fn campbell(model: &RotorModel, speeds_rpm: &[f64], count: usize) -> Result<CampbellReport, Errors> {
    Wheelset::new(model.clone())?.campbell(speeds_rpm, count)
}

/// Work of a Campbell diagram, in operations (docs/hardening.md, "Work per job"):
/// the standstill eigen-solve of the `dof`-DOF model (about 10 n³) and, at each of
/// `speeds` speeds, the eigen-solve of the 2r-state reduced problem in a basis of
/// r = `basis` modes (about 2 (2r)³), each of the `count` modes' vectors (about
/// 0.6 r³) brought onto the model's DOFs and matched (about 2 n r + 2 n count).
/// The factors are fitted to release timings on this project's machine: 60 modes
/// of a 60-element model (r = 182) take 0.19 s a speed, 3.1e8 operations; 8 modes
/// of the default wheelset 0.18 ms.
pub fn campbell_operations(dof: usize, basis: usize, count: usize, speeds: usize) -> f64 {
    let (n, r, c) = (dof as f64, basis as f64, count as f64);
    10.0 * n.powi(3) + speeds as f64 * (2.0 * (2.0 * r).powi(3) + c * (0.6 * r.powi(3) + 2.0 * n * r + 2.0 * n * c))
}

impl Wheelset {
    /// See [`campbell`].
    pub fn campbell(&self, speeds_rpm: &[f64], count: usize) -> Result<CampbellReport, Errors> {
        let count = check_count(count)?;
        for &s in speeds_rpm {
            SPEED_RPM.check("speeds_rpm", s)?;
        }
        let solver = ModalSolver::new(&self.asm)?;
        // Modes keep their standstill names: when the diagram starts above zero, the
        // modes are followed up from standstill in LEAD_IN steps that are then dropped.
        let mut rad: Vec<f64> = Vec::new();
        let first = speeds_rpm.first().copied().unwrap_or(0.0);
        let lead = if first != 0.0 { LEAD_IN } else { 0 };
        rad.extend((0..lead).map(|i| first * i as f64 / lead as f64 / RPM_PER_RAD_S));
        rad.extend(speeds_rpm.iter().map(|r| r / RPM_PER_RAD_S));
        let fastest = rad.iter().fold(0.0f64, |a, w| a.max(w.abs()));
        let basis = solver.converged_basis_size(fastest, count, usize::MAX)?;
        let operations = campbell_operations(self.asm.dof(), basis, count, rad.len());
        let what = format!(
            "this Campbell diagram follows {count} modes over {} speeds in a basis of {basis} modes of the {}-DOF model",
            speeds_rpm.len(),
            self.asm.dof()
        );
        CAMPBELL_BUDGET.check("count", operations, &what, "give fewer speeds or fewer modes (--count)")?;
        let tracks = modal::campbell(&solver, &rad, count, Solver::Reduced(usize::MAX))?;
        Ok(CampbellReport {
            speeds_rpm: speeds_rpm.to_vec(),
            on_track: false,
            contact_damping_n_s_per_m: Vec::new(),
            creep_law: None,
            modes: tracks
                .into_iter()
                .map(|t| CampbellRow {
                    key: t.key,
                    label: t.label,
                    frequencies_hz: t.frequencies_hz[lead..].to_vec(),
                    whirl: t.whirl[lead..].to_vec(),
                    log_dec: t.log_dec[lead..].to_vec(),
                })
                .collect(),
        })
    }
}

/// Where the chosen mode's line meets an excitation line N · f2 on the Campbell
/// diagram: a critical speed in which the mode's own speed dependence is included.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    pub order: u32,
    pub speed_kmh: f64,
    pub frequency_hz: f64,
}

/// A Campbell diagram over train speeds at one wheel diameter, with the crossings
/// of one mode (the constant-frequency mode) with the orders' excitation lines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainCampbell {
    pub diameter_mm: f64,
    pub speeds_kmh: Vec<f64>,
    pub speeds_rpm: Vec<f64>,
    pub modes: Vec<CampbellRow>,
    /// Index into `modes` of the mode whose crossings are listed.
    pub tracked_mode: Option<usize>,
    /// The modes are those of the wheelset on its track at each speed (always, for a
    /// diagram over train speeds), with the creep damper G a b C11 / v of each speed, N·s/m.
    #[serde(default)]
    pub on_track: bool,
    #[serde(default)]
    pub contact_damping_n_s_per_m: Vec<f64>,
    pub orders: [u32; 2],
    pub crossings: Vec<Crossing>,
}

/// Campbell diagram at train speeds; crossings of the mode `track` (its
/// standstill identity) with N · v / (π D) for N in `orders`.
pub fn train_campbell(
    model: &RotorModel,
    diameter_mm: f64,
    speeds_kmh: &[f64],
    count: usize,
    orders: (u32, u32),
    track: ModeKey,
) -> Result<TrainCampbell, Errors> {
    Wheelset::new(model.clone())?.train_campbell(diameter_mm, speeds_kmh, count, orders, track)
}

impl Wheelset {
    /// See [`train_campbell`].
    /// The page's wheelset panel for one view: [`PANEL_MODES`] modes at the view's
    /// speed and diameter, and the Campbell diagram of [`PANEL_CAMPBELL_MODES`] modes at
    /// [`PANEL_CAMPBELL_SPEEDS`] speeds over its speed range.
    pub fn panel(&self, view: &PanelView) -> Result<Panel, Errors> {
        // At a train speed the wheelset is on its track (at standstill: the free rotor).
        let modes = if view.speed_kmh == 0.0 {
            self.modes(0.0, PANEL_MODES, true, true)?
        } else {
            self.modes_on_track(view.speed_kmh, view.diameter_mm, PANEL_MODES, true, true)?
        };
        // The range's ends by the calculator's names for them.
        SPEED_KMH.check("speed_min_kmh", view.speed_min_kmh)?;
        SPEED_KMH.check("speed_max_kmh", view.speed_max_kmh)?;
        let speeds = sweep("speeds_kmh", view.speed_min_kmh, view.speed_max_kmh, PANEL_CAMPBELL_SPEEDS, modal::MAX_CAMPBELL_SPEEDS)?;
        let campbell = self.train_campbell_open(view.diameter_mm, &speeds, PANEL_CAMPBELL_MODES, (view.order_min, view.order_max), CONSTANT_FREQUENCY_MODE)?;
        Ok(Panel { modes, campbell })
    }

    pub fn train_campbell(&self, diameter_mm: f64, speeds_kmh: &[f64], count: usize, orders: (u32, u32), track: ModeKey) -> Result<TrainCampbell, Errors> {
        self.train_campbell_open(diameter_mm, speeds_kmh, count, (Some(orders.0), Some(orders.1)), track)
    }

    /// [`Self::train_campbell`] with either end of the order range open (None): taken
    /// from the tracked mode, as the calculator takes a blank order from each f1: the
    /// orders whose excitation N · f2 meets the mode's frequency range over the
    /// speeds ([`wheel_polygon_core::critical::orders_crossing`]). Without a tracked mode, the
    /// default f1 ([`DEFAULT_FREQUENCY_HZ`]) stands in for it. `orders` in the
    /// result is [1, 0] (none) when no order meets it.
    pub fn train_campbell_open(&self, diameter_mm: f64, speeds_kmh: &[f64], count: usize, orders: (Option<u32>, Option<u32>), track: ModeKey) -> Result<TrainCampbell, Errors> {
        DIAMETER_MM.check("diameter_mm", diameter_mm)?;
        for (key, n) in [("order_min", orders.0), ("order_max", orders.1)] {
            if let Some(n) = n {
                wheel_polygon_core::limits::ORDER.check(key, f64::from(n))?;
            }
        }
        if speeds_kmh.len() < 2 || speeds_kmh.len() > modal::MAX_CAMPBELL_SPEEDS {
            return Err(Error::new("speeds_kmh", format!("give 2 to {} speeds, got {}", modal::MAX_CAMPBELL_SPEEDS, speeds_kmh.len())).into());
        }
        let report = self.campbell_on_track(speeds_kmh, diameter_mm, count)?;
        let rpm = report.speeds_rpm.clone();
        let tracked = report.modes.iter().position(|m| m.key == track);
        let orders = match orders {
            (Some(a), Some(b)) => (a, b),
            (a, b) => {
                let (lo, hi) = match tracked {
                    Some(t) => report.modes[t].frequencies_hz.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &f| (lo.min(f), hi.max(f))),
                    None => (DEFAULT_FREQUENCY_HZ, DEFAULT_FREQUENCY_HZ),
                };
                let (vlo, vhi) = speeds_kmh.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
                let d_m = mm_to_m(diameter_mm);
                let auto = wheel_polygon_core::critical::orders_crossing(0.5 * (lo + hi), 0.5 * (hi - lo), (d_m, d_m), (kmh_to_m_s(vlo), kmh_to_m_s(vhi)), crate::calculator::MAX_ORDERS);
                match (a.or(auto.map(|x| x.0)), b.or(auto.map(|x| x.1))) {
                    (Some(a), Some(b)) => (a, b),
                    _ => (1, 0),
                }
            }
        };
        let mut crossings = Vec::new();
        if let Some(t) = tracked {
            let f = &report.modes[t].frequencies_hz;
            let d_m = mm_to_m(diameter_mm);
            for n in orders.0..=orders.1 {
                let excite = |v_kmh: f64| f64::from(n) * wheel_polygon_core::critical::rotation_frequency_hz(kmh_to_m_s(v_kmh), d_m);
                for i in 1..speeds_kmh.len() {
                    let (v0, v1) = (speeds_kmh[i - 1], speeds_kmh[i]);
                    let (g0, g1) = (f[i - 1] - excite(v0), f[i] - excite(v1));
                    if g0 == 0.0 || g0.signum() != g1.signum() {
                        let t = if g1 == g0 { 0.0 } else { g0 / (g0 - g1) };
                        let v = v0 + t * (v1 - v0);
                        crossings.push(Crossing { order: n, speed_kmh: v, frequency_hz: excite(v) });
                    }
                }
            }
        }
        Ok(TrainCampbell {
            diameter_mm,
            speeds_kmh: speeds_kmh.to_vec(),
            speeds_rpm: rpm,
            modes: report.modes,
            tracked_mode: tracked,
            on_track: report.on_track,
            contact_damping_n_s_per_m: report.contact_damping_n_s_per_m,
            orders: [orders.0, orders.1],
            crossings,
        })
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_panel_lists_its_modes_and_campbell_diagram() {
        let w = Wheelset::new(wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model()).unwrap();
        let view = PanelView {
            speed_kmh: 300.0,
            diameter_mm: 920.0,
            speed_min_kmh: 200.0,
            speed_max_kmh: 380.0,
            order_min: Some(15),
            order_max: Some(30),
            axle_width_px: 800,
            shape_width_px: 600,
            campbell_width_px: 800,
        };
        let p = w.panel(&view).unwrap();
        assert_eq!(p.modes.modes.len(), PANEL_MODES);
        assert_eq!(p.modes.modes.iter().filter(|m| m.constant_frequency).count(), 1);
        assert_eq!(p.campbell.speeds_kmh.len(), PANEL_CAMPBELL_SPEEDS);
        assert_eq!((p.campbell.speeds_kmh[0], p.campbell.speeds_kmh[PANEL_CAMPBELL_SPEEDS - 1]), (200.0, 380.0));
        assert_eq!(p.campbell.modes.len(), PANEL_CAMPBELL_MODES);
        assert!(p.campbell.tracked_mode.is_some());
        // The operating point at 300 km/h on 920 mm wheels: Ω = 2 v / D = 181.16 rad/s.
        assert!((p.modes.speed_rad_s - 2.0 * 300.0 / 3.6 / 0.92).abs() < 1e-9);
        // Blank orders (null from the page) follow the constant-frequency mode:
        // 578-585 Hz over 200-380 km/h at 920 mm gives orders 16-30, and every
        // crossing of the typed 15-30 range is still found.
        let open: PanelView = serde_json::from_value(serde_json::json!({
            "speed_kmh": 300.0, "diameter_mm": 920.0, "speed_min_kmh": 200.0, "speed_max_kmh": 380.0,
            "order_min": null, "axle_width_px": 800, "shape_width_px": 600, "campbell_width_px": 800,
        }))
        .unwrap();
        assert_eq!((open.order_min, open.order_max), (None, None));
        let q = w.panel(&open).unwrap();
        let t = q.campbell.tracked_mode.unwrap();
        let f = &q.campbell.modes[t].frequencies_hz;
        let (lo, hi) = (f.iter().copied().fold(f64::INFINITY, f64::min), f.iter().copied().fold(0.0, f64::max));
        let expect = ((std::f64::consts::PI * 0.92 * lo / (380.0 / 3.6)).ceil() as u32, (std::f64::consts::PI * 0.92 * hi / (200.0 / 3.6)).floor() as u32);
        assert_eq!((q.campbell.orders[0], q.campbell.orders[1]), expect);
        assert_eq!(q.campbell.orders, [16, 30]);
        assert_eq!(q.campbell.crossings, p.campbell.crossings);
        let e = w.panel(&PanelView { speed_max_kmh: 700.0, ..view.clone() }).err().unwrap();
        assert_eq!(e.0[0].field, "speed_max_kmh", "{e:?}");
        assert!(e.0[0].message.ends_with("between 1 and 600 km/h, got 700"), "{e:?}");
    }

    use super::*;
    use wheel_polygon_core::rotor::wheelset::WheelsetParameters;

    #[test]
    fn train_speed_to_spin() {
        // 300 km/h on a 915 mm wheel: ω = 182.149 rad/s (paper, Table 1).
        assert!((spin_from_train(300.0, 915.0).unwrap() - 182.149).abs() < 1e-3);
        assert!(spin_from_train(300.0, 9200.0).is_err());
    }

    #[test]
    fn sweeps() {
        assert_eq!(parse_sweep("s", "0:3000:4", &SPEED_RPM, 1000).unwrap(), vec![0.0, 1000.0, 2000.0, 3000.0]);
        assert!(parse_sweep("s", "0:3000", &SPEED_RPM, 1000).is_err());
        assert!(parse_sweep("s", "0:3000:1", &SPEED_RPM, 1000).is_err());
        assert!(parse_sweep("s", "0:3000:5000", &SPEED_RPM, 1000).is_err());
        assert!(parse_sweep("s", "0:x:5", &SPEED_RPM, 1000).is_err());
    }

    #[test]
    fn crossings_are_where_the_mode_meets_the_excitation() {
        let m = WheelsetParameters::default().model();
        let speeds = sweep("s", 200.0, 380.0, 37, 1000).unwrap();
        let c = train_campbell(&m, 920.0, &speeds, 8, (15, 30), CONSTANT_FREQUENCY_MODE).unwrap();
        // At 920 mm the mode on the track (≈ 581.2 Hz) meets orders 16 … 30 between
        // 200 and 380 km/h (16 f2 = 584.4 Hz at 380 km/h); order 15 crosses above 380 km/h.
        assert!(c.on_track);
        let orders: Vec<u32> = c.crossings.iter().map(|x| x.order).collect();
        assert_eq!(orders, (16..=30).collect::<Vec<_>>());
        // Independent check: a modal solve of the wheelset on its track at the crossing
        // speed finds the mode at the crossing frequency (to the linear interpolation
        // between samples).
        for x in c.crossings.iter().filter(|x| [18, 23].contains(&x.order)) {
            let track = wheel_polygon_core::wheel_rail::on_track(&m, x.speed_kmh / 3.6, 0.92, &track_creep_law()).unwrap();
            let solver = ModalSolver::new(&track.assembled).unwrap();
            let w = spin_from_train(x.speed_kmh, 920.0).unwrap();
            let modes = solver.modes(w, 8, Solver::Reduced(usize::MAX)).unwrap();
            let near = modes.iter().map(|m| (m.damped_frequency_hz - x.frequency_hz).abs()).fold(f64::INFINITY, f64::min);
            assert!(near / x.frequency_hz < 1e-4, "{x:?}: nearest mode {near} Hz away");
            // And the order's excitation is at that frequency there: N f2 = N v / (π D),
            // written out (not the calculator's function), with v in km/h / 3.6.
            let excitation_hz = f64::from(x.order) * (x.speed_kmh / 3.6) / (std::f64::consts::PI * 0.92);
            assert!((excitation_hz - x.frequency_hz).abs() / x.frequency_hz < 1e-12, "{x:?}: N f2 = {excitation_hz} Hz");
        }
    }

    #[test]
    fn a_train_speed_puts_the_wheelset_on_its_track_and_says_so() {
        // 300 km/h on 920 mm: the creep damper G a b C11 / v = 7.9e10 × 0.01 × 0.005 × 5.10
        // / 83.33 = 2.4174e5 N·s/m (written out), the constant-frequency mode at
        // 581.24 Hz with ζ 8.3e-4 (wheel_rail's test checks it against the run's FRF);
        // the free rotor at the same spin splits into 578.65 / 584.00 Hz.
        let m = WheelsetParameters::default().model();
        let on = modes_on_track(&m, 300.0, 920.0, 12, false, true).unwrap();
        assert!(on.on_track);
        let c = on.contact_damping_n_s_per_m.unwrap();
        assert!((c - 7.9e10 * 0.01 * 0.005 * 5.10 / (300.0 / 3.6)).abs() < 1e-6, "{c}");
        assert!(on.creep_law.as_deref().unwrap().contains("C11 5.1"), "{:?}", on.creep_law);
        let v3 = on.modes.iter().find(|x| x.constant_frequency).unwrap();
        assert_eq!(v3.mode.label, "vertical bending 3");
        assert!((v3.mode.damped_frequency_hz - 581.2389).abs() < 1e-3 && v3.mode.damping_ratio < 1e-3, "{:?}", v3.mode);
        let free = modes(&m, spin_from_train(300.0, 920.0).unwrap(), 12, false, true).unwrap();
        assert!(!free.on_track && free.contact_damping_n_s_per_m.is_none());
        let f = free.modes.iter().find(|x| x.constant_frequency).unwrap().mode.damped_frequency_hz;
        assert!((f - 584.0).abs() < 0.05, "{f}");
        // The same spin as a train speed, and the speed's field named when out of range.
        assert!((on.speed_rad_s - free.speed_rad_s).abs() < 1e-12);
        assert_eq!(modes_on_track(&m, 700.0, 920.0, 12, false, true).unwrap_err().0[0].field, "speed_kmh");
        assert_eq!(modes_on_track(&m, 300.0, 92.0, 12, false, true).unwrap_err().0[0].field, "diameter_mm");
        // The Campbell diagram over train speeds: the damper of each speed.
        let camp = campbell_on_track(&m, &[200.0, 300.0], 920.0, 8).unwrap();
        assert!(camp.on_track && camp.contact_damping_n_s_per_m.len() == 2);
        assert!((camp.contact_damping_n_s_per_m[0] / camp.contact_damping_n_s_per_m[1] - 1.5).abs() < 1e-12);
        let row = camp.modes.iter().find(|r| r.key == CONSTANT_FREQUENCY_MODE).unwrap();
        // (one basis for the diagram, a converged one for the list: achieved 1.1e-4 Hz,
        // inside the solver's 1e-5 relative basis tolerance)
        assert!((row.frequencies_hz[1] - v3.mode.damped_frequency_hz).abs() < 1e-3, "{:?}", row.frequencies_hz);
        assert_eq!(campbell_on_track(&m, &[200.0, 700.0], 920.0, 8).unwrap_err().0[0].field, "speeds_kmh");
    }

    #[test]
    fn default_wheelset_report() {
        let m = WheelsetParameters::default().model();
        let r = modes(&m, 0.0, 8, true, true).unwrap();
        let v3 = r.modes.iter().find(|x| x.constant_frequency).unwrap();
        assert_eq!(v3.mode.label, "vertical bending 3");
        assert!((v3.mode.frequency_hz - 581.6).abs() < 0.1);
        let shape = v3.shape.as_ref().unwrap();
        assert_eq!(shape.vertical.len(), m.node_count());
        assert!(modes(&m, 0.0, 0, false, true).is_err());
        assert!(modes(&m, 1e9, 4, false, true).is_err());
    }

    #[test]
    fn the_default_constant_frequency_is_presented_as_calibrated() {
        // Issue 14: the default's 581.6 Hz rests on the calibrated hub section; the report
        // says so, with the calibration's number and the frequency without it (the
        // paper's equal-diameter axle: 469.3 Hz, docs/wheelset.md), and any other model's
        // frequency is the model's own.
        let d = wheel_polygon_core::rotor::wheelset::WheelsetParameters::default();
        let text = constant_frequency_basis(&d.model());
        assert!(text.contains("calibrated") && text.contains("295.4 mm") && text.contains("469.3 Hz"), "{text}");
        let other = wheel_polygon_core::rotor::wheelset::WheelsetParameters { wheel_mass_kg: 360.0, ..d }.model();
        assert!(constant_frequency_basis(&other).starts_with("As this model computes it"));
        let r = Wheelset::new(d.model()).unwrap().modes(0.0, 4, false, false).unwrap();
        assert_eq!(r.constant_frequency_basis, text);
    }
}
