//! What a run takes besides the model (in SI), and its checks.

use super::*;
use crate::limits::{DURATION_S, ROUGHNESS_DB, TIME_STEP_S, TRACTION_CREEPAGE, WHEEL_LOAD_KN};

/// Everything a run needs besides the model, in SI: the rolling (speed and
/// diameter) and the [`RunSettings`]. The application's
/// `app::transient::SimulationInput` embeds the same settings beside the speed in
/// km/h and the diameter in mm, and converts to this.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationInput {
    /// Train speed, m/s.
    pub speed_m_s: f64,
    /// Wheel rolling-circle diameter, m.
    pub diameter_m: f64,
    /// Duration, time step, excitation, contact and coordinates.
    pub run: RunSettings,
}

/// A run's settings that have no unit to convert: the same in the core, in the
/// application's JSON (flattened beside `speed_kmh` and `diameter_mm`) and on the
/// command line. The defaults are docs/transient.md's (the wear prediction's run).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RunSettings {
    pub duration_s: f64,
    pub time_step_s: f64,
    /// Mass eccentricity of every wheel disk, m (replaces the model's values).
    pub eccentricity_m: f64,
    /// Static load on each wheel, N.
    pub wheel_load_n: f64,
    /// Mean traction creepage (0 for coasting).
    pub traction_creepage: f64,
    /// Level of the wheels' initial roughness per order, dB re 1 µm (rms); None: smooth.
    pub roughness_level_db: Option<f64>,
    /// Highest order of that roughness.
    pub roughness_max_order: u32,
    /// Rms of the rails' random roughness, dB re 1 µm; None: smooth rails. A
    /// continuous spectrum of wavelengths (RAIL_WAVELENGTHS_M), so it excites every
    /// frequency, not only whole multiples of the rotation frequency.
    pub rail_roughness_db: Option<f64>,
    pub seed: u64,
    pub creep: CreepLaw,
    pub start: Start,
    pub coordinates: Coordinates,
}

impl Default for RunSettings {
    fn default() -> Self {
        Self {
            duration_s: 0.5,
            time_step_s: 2e-5,
            eccentricity_m: 0.0,
            wheel_load_n: 70e3,
            traction_creepage: 0.0,
            roughness_level_db: None,
            roughness_max_order: 60,
            rail_roughness_db: None,
            seed: 1,
            creep: CreepLaw::paper(),
            start: Start::SteadyUnbalance,
            coordinates: Coordinates::default(),
        }
    }
}

impl SimulationInput {
    /// This run with other settings (`change` edits a copy of them).
    pub fn with(&self, change: impl FnOnce(&mut RunSettings)) -> Self {
        let mut s = self.clone();
        change(&mut s.run);
        s
    }
}

/// How the wheel–track run begins.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// From the steady unbalance response: the wheelset has been turning for a while.
    #[default]
    SteadyUnbalance,
    /// From rest and undeflected, the wheel loads and the unbalance switched on at
    /// t = 0, as the paper's transient analysis does: the start rings every mode.
    Rest,
}

/// Which coordinates the run integrates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Coordinates {
    /// Every degree of freedom of the model.
    Full,
    /// The standstill modes (with the track springs in place) up to a frequency:
    /// the fast path, validated against `Full` in tests/wheel_track_reduced.rs.
    Modal { max_frequency_hz: f64 },
}

impl Default for Coordinates {
    fn default() -> Self {
        Coordinates::Modal { max_frequency_hz: DEFAULT_MODAL_CUTOFF_HZ }
    }
}

/// Highest standstill mode kept by default in the modal coordinates, Hz: five
/// times the constant frequency, so the wheels' static flexibility is kept too.
pub const DEFAULT_MODAL_CUTOFF_HZ: f64 = 3000.0;

pub(super) fn bad(field: &str, msg: String) -> Errors {
    Error::new(field, msg).into()
}

/// Checks the parts of the input that every run needs.
pub fn check_input(input: &SimulationInput) -> Result<(), Errors> {
    check_rolling(input)?;
    check_run(input)
}

/// Checks the speed and the diameter, in SI, against the application's limits
/// converted (so whatever passes those in km/h and mm passes here). The
/// application checks them first, in its units and with its field names.
pub fn check_rolling(input: &SimulationInput) -> Result<(), Errors> {
    let v_max = kmh_to_m_s(SPEED_KMH.max);
    let v = input.speed_m_s;
    if !(v.is_finite() && v > 0.0 && v <= v_max) {
        return Err(bad("speed_m_s", format!("speed must be above 0 and at most {v_max:.2} m/s, got {v}")));
    }
    let (d_min, d_max) = (mm_to_m(DIAMETER_MM.min), mm_to_m(DIAMETER_MM.max));
    let d = input.diameter_m;
    if !(d.is_finite() && d >= d_min && d <= d_max) {
        return Err(bad("diameter_m", format!("wheel diameter must be between {d_min:.2} and {d_max:.2} m, got {d}")));
    }
    Ok(())
}

/// Checks everything but the speed and the diameter: duration, time step,
/// excitation, contact and coordinates (fields named as in the input).
pub fn check_run(input: &SimulationInput) -> Result<(), Errors> {
    let input = &input.run;
    // The ranges are the limits' (crate::limits), in their units; the fields are the SI ones.
    DURATION_S.check("duration_s", input.duration_s)?;
    TIME_STEP_S.check("time_step_s", input.time_step_s)?;
    if !(input.eccentricity_m.is_finite() && (0.0..=0.01).contains(&input.eccentricity_m)) {
        return Err(bad("eccentricity_m", format!("eccentricity must be between 0 and 0.01 m, got {} m", number_text(input.eccentricity_m))));
    }
    WHEEL_LOAD_KN.check("wheel_load_n", input.wheel_load_n * 1e-3)?;
    TRACTION_CREEPAGE.check("traction_creepage", input.traction_creepage)?;
    for (name, level) in [("roughness_level_db", input.roughness_level_db), ("rail_roughness_db", input.rail_roughness_db)] {
        if let Some(l) = level {
            ROUGHNESS_DB.check(name, l)?;
        }
    }
    if input.roughness_max_order == 0 || input.roughness_max_order > crate::measured::MAX_ORDER {
        return Err(bad("roughness_max_order", format!("roughness orders must be 1 to {}, got {}", crate::measured::MAX_ORDER, input.roughness_max_order)));
    }
    let c = &input.creep;
    if !(c.shear_modulus_pa.is_finite() && c.shear_modulus_pa > 0.0 && c.a_m > 0.0 && c.a_m < 0.1 && c.b_m > 0.0 && c.b_m < 0.1
        && c.c11.is_finite() && c.c11 > 0.0 && c.c11 < 100.0 && c.friction.is_finite() && c.friction > 0.0 && c.friction <= 1.0)
    {
        return Err(bad("creep", "contact parameters must be positive: G, a and b below 0.1 m, C11 below 100, friction 0 … 1".into()));
    }
    if let Some(f) = c.hertz_reference_load_n {
        if !(f.is_finite() && f > 0.0 && f <= 5e5) {
            return Err(bad("creep", format!("the Hertz reference load must be above 0 and at most 500 kN, got {} N", number_text(f))));
        }
    }
    if let Coordinates::Modal { max_frequency_hz } = input.coordinates {
        if !(max_frequency_hz.is_finite() && (100.0..=1e5).contains(&max_frequency_hz)) {
            return Err(bad("coordinates", format!("the highest mode kept must be between 100 and 100000 Hz, got {}", number_text(max_frequency_hz))));
        }
    }
    Ok(())
}

/// A run input that passes every check, for checking one part of another.
pub(super) fn rolling_only() -> SimulationInput {
    SimulationInput {
        speed_m_s: 1.0,
        diameter_m: 0.92,
        run: RunSettings { duration_s: 1.0, time_step_s: 1e-5, wheel_load_n: 1.0, roughness_max_order: 1, coordinates: Coordinates::Full, ..RunSettings::default() },
    }
}
