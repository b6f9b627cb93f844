//! The files people keep and exchange: the wheelset model and the track, JSON text
//! in SI units, as the command line writes them and the page saves them; and the
//! calibration parameters named as those files name them (JSON pointers such as
//! `/disks/0/mass_kg`, or a field of the default wheelset's parameters). The core
//! knows the model and the track as types; their text is the application's.

use serde::de::DeserializeOwned;
use serde::Serialize;

use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::rotor::calibration::{calibrate_with, Calibration};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::rotor::RotorModel;
use wheel_polygon_core::track::TrackModel;

/// A type kept as a JSON file: read with the first JSON problem's line and column and
/// then the type's own checks, written pretty-printed.
pub trait JsonFile: Sized + Serialize + DeserializeOwned {
    fn from_json(text: &str) -> Result<Self, Errors>;

    fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

impl JsonFile for RotorModel {
    /// Parses a model file, reporting the first JSON problem with its line and column.
    fn from_json(text: &str) -> Result<Self, Errors> {
        wheel_polygon_core::limits::check_model_file_size(text.len() as f64)?;
        let m: RotorModel = serde_json::from_str(text)
            .map_err(|e| Errors::from(Error::new("model", format!("model file is not valid: {e}"))))?;
        m.validate()?;
        Ok(m)
    }
}

impl JsonFile for TrackModel {
    fn from_json(text: &str) -> Result<Self, Errors> {
        let t: Self = serde_json::from_str(text).map_err(|e| bad("track", format!("the track file is not valid: {e}")))?;
        t.validate()?;
        Ok(t)
    }
}

fn fail(msg: String) -> Errors {
    Errors::numerical(msg)
}

/// A rejected input: `parameter`, `track`, ….
fn bad(field: &str, msg: String) -> Errors {
    Error::new(field, msg).into()
}

/// Sets every pointer in the model to `value`.
pub fn with_value(model: &RotorModel, pointers: &[String], value: f64) -> Result<RotorModel, Errors> {
    let mut json = serde_json::to_value(model).map_err(|e| fail(format!("model cannot be edited: {e}")))?;
    for p in pointers {
        let slot = json.pointer_mut(p).ok_or_else(|| bad("parameter", format!("the model has no parameter '{p}'")))?;
        if !slot.is_number() {
            return Err(bad("parameter", format!("'{p}' is not a number in the model")));
        }
        *slot = serde_json::json!(value);
    }
    let m: RotorModel = serde_json::from_value(json).map_err(|e| fail(format!("model cannot be edited: {e}")))?;
    m.validate()?;
    Ok(m)
}

/// Tunes the model-file values at `pointers` (all set to one value).
pub fn calibrate(
    model: &RotorModel,
    pointers: &[String],
    label: &str,
    target_hz: f64,
    low: f64,
    high: f64,
) -> Result<Calibration, Errors> {
    if pointers.is_empty() {
        return Err(bad("parameter", "name at least one parameter to tune".into()));
    }
    calibrate_with(|x| with_value(model, pointers, x), &pointers.join(", "), label, target_hz, low, high)
}

/// Tunes one field of the default wheelset's parameters (e.g. "hub_outer_diameter_m").
pub fn calibrate_wheelset(
    params: &WheelsetParameters,
    field: &str,
    label: &str,
    target_hz: f64,
    low: f64,
    high: f64,
) -> Result<(WheelsetParameters, Calibration), Errors> {
    let base = serde_json::to_value(params).map_err(|e| fail(format!("parameters cannot be edited: {e}")))?;
    if !base.get(field).is_some_and(|v| v.is_f64()) {
        let names: Vec<&str> = base
            .as_object()
            .map(|o| o.iter().filter(|(_, v)| v.is_f64()).map(|(k, _)| k.as_str()).collect())
            .unwrap_or_default();
        return Err(bad("parameter", format!("'{field}' is not a tunable wheelset parameter (tunable: {})", names.join(", "))));
    }
    let with = |x: f64| -> Result<WheelsetParameters, Errors> {
        let mut v = base.clone();
        v[field] = serde_json::json!(x);
        serde_json::from_value(v).map_err(|e| fail(format!("parameters cannot be edited: {e}")))
    };
    let cal = calibrate_with(|x| Ok(with(x)?.model()), field, label, target_hz, low, high)?;
    Ok((with(cal.value)?, cal))
}

#[cfg(test)]
mod file_tests {
    use super::*;

    /// A model file to read and write: the default wheelset's (the core's own tests
    /// keep a tiny model of their own for its checks).
    fn model() -> RotorModel {
        WheelsetParameters::default().model()
    }

    #[test]
    fn json_round_trip_and_unknown_fields() {
        let m = model();
        assert_eq!(RotorModel::from_json(&m.to_json()).unwrap(), m);
        let bad = m.to_json().replacen("\"name\"", "\"colour\": 1, \"name\"", 1);
        let e = RotorModel::from_json(&bad).unwrap_err();
        assert!(e.to_string().contains("unknown field `colour`"), "{e}");
    }

    #[test]
    fn the_model_file_reader_refuses_what_the_model_refuses() {
        // Moved from the core's density test (docs/hardening.md): the reader runs the
        // model's own checks before any solve.
        for density in [1e-300, 0.5, 0.0, -1.0, f64::NAN] {
            let mut m = model();
            m.material.density_kg_m3 = density;
            assert!(RotorModel::from_json(&m.to_json()).is_err());
        }
    }

    #[test]
    fn kinds_and_zero_damping_print_as_the_reports_promise() {
        // Moved from the core's tests of the error kinds and of the undamped mode's +0.
        let j = serde_json::to_value(Error::limit("x", "m")).unwrap();
        assert_eq!(j["kind"], "limit_exceeded");
        // The paper's undamped wheelset (structural damping 0: the default damps every mode).
        let undamped_model = wheel_polygon_core::rotor::RotorModel { structural_damping_ratio: 0.0, ..WheelsetParameters::default().model() };
        let asm = wheel_polygon_core::rotor::assemble(&undamped_model).unwrap();
        let modes = wheel_polygon_core::rotor::modal::ModalSolver::new(&asm).unwrap().modes(0.0, 6, wheel_polygon_core::rotor::modal::Solver::Full).unwrap();
        let undamped: Vec<_> = modes.iter().filter(|m| m.damping_ratio == 0.0).collect();
        assert!(!undamped.is_empty(), "the default wheelset has an undamped mode at standstill");
        for mode in undamped {
            let json = serde_json::to_string(mode).unwrap();
            assert!(json.contains("\"damping_ratio\":0.0") && json.contains("\"log_dec\":0.0"), "{json}");
        }
    }

    #[test]
    fn the_track_file_reads_back_as_written() {
        let t = TrackModel::default();
        assert_eq!(TrackModel::from_json(&t.to_json()).unwrap(), t);
    }
}

/// The core calibration's own tests, moved here with the parameter naming they use.
#[cfg(test)]
mod tests {
    use super::*;
    use wheel_polygon_core::error::ErrorKind;
    use wheel_polygon_core::rotor::modal::{nodal_points, ModalSolver, Plane, Solver};
    use wheel_polygon_core::rotor::{assemble, V};

    const FIELD: &str = "hub_outer_diameter_m";
    /// Bounds of the hub diameter: "vertical bending 3" runs from 552.9 to 606.4 Hz.
    const BOUNDS: (f64, f64) = (0.25, 0.40);

    /// The standstill frequency of the third vertical bending mode found by its
    /// shape (vertical, two nodal points, not the labels the calibration uses),
    /// confirmed by a second eigen solve: the nearest eigenvalue of M⁻¹K by a
    /// general Schur form.
    fn third_vertical_bending_hz(model: &RotorModel) -> f64 {
        let asm = assemble(model).unwrap();
        let modes = ModalSolver::new(&asm).unwrap().modes(0.0, 16, Solver::Full).unwrap();
        let vertical: Vec<_> = modes
            .iter()
            .filter(|m| m.plane == Plane::Vertical && nodal_points(&m.deflection(V)) == 2)
            .collect();
        let f = vertical[0].frequency_hz;
        let a = asm.mass.clone().try_inverse().unwrap() * &asm.stiffness;
        let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
        let nearest = nalgebra::Schur::new(a)
            .complex_eigenvalues()
            .iter()
            .map(|l| (l.re - w2).abs() / w2)
            .fold(f64::INFINITY, f64::min);
        // Achieved 6.7e-12 in ω² between the two solves (printed once).
        assert!(nearest < 6.7e-11, "the general solve is {nearest:e} away from {f} Hz");
        f
    }

    #[test]
    fn calibration_moves_vertical_bending_3_to_560_and_600_hz() {
        let p = WheelsetParameters::default();
        let default_hz = third_vertical_bending_hz(&p.model());
        for target in [560.0, 600.0] {
            let (tuned, cal) = calibrate_wheelset(&p, FIELD, "vertical bending 3", target, BOUNDS.0, BOUNDS.1).unwrap();
            let f = third_vertical_bending_hz(&tuned.model());
            // The bisection stops when the mode is within 1e-7 of the target (the
            // calibration's tolerance): achieved 2.6e-5 Hz at 560, 3.5e-5 Hz at 600 Hz.
            assert!((f - target).abs() <= 1e-7 * target, "{target} Hz: the tuned model's mode is at {f} Hz");
            assert!(BOUNDS.0 < cal.value && cal.value < BOUNDS.1, "{}", cal.value);
            // The field and nothing else changed; the model returned is the tuned one.
            assert_eq!(tuned, WheelsetParameters { hub_outer_diameter_m: cal.value, ..p });
            assert_eq!(cal.model, tuned.model());
            // A stiffer seat raises the mode: below the default for 560 Hz, above for 600 Hz.
            assert_eq!(cal.value > p.hub_outer_diameter_m, target > default_hz);
        }
    }

    #[test]
    fn a_target_out_of_reach_is_an_error_naming_the_field() {
        let p = WheelsetParameters::default();
        for target in [520.0, 620.0] {
            let e = calibrate_wheelset(&p, FIELD, "vertical bending 3", target, BOUNDS.0, BOUNDS.1).unwrap_err();
            assert_eq!(e.0.len(), 1);
            let e = &e.0[0];
            assert_eq!((e.kind, e.field.as_str()), (ErrorKind::BadInput, "range"));
            assert!(e.message.contains(FIELD) && e.message.contains(&format!("cannot reach {target} Hz")), "{}", e.message);
            assert!(e.message.contains("between 0.25 and 0.4"), "{}", e.message);
        }
    }

    #[test]
    fn calibration_inputs_are_checked_and_the_bisection_counts_its_steps() {
        let p = WheelsetParameters::default();
        for (target, low, high, field) in [
            (0.0, BOUNDS.0, BOUNDS.1, "target_hz"),
            (-5.0, BOUNDS.0, BOUNDS.1, "target_hz"),
            (f64::NAN, BOUNDS.0, BOUNDS.1, "target_hz"),
            (560.0, BOUNDS.1, BOUNDS.0, "range"),
            (560.0, BOUNDS.0, BOUNDS.0, "range"),
            (560.0, f64::NEG_INFINITY, BOUNDS.1, "range"),
        ] {
            let e = calibrate_wheelset(&p, FIELD, "vertical bending 3", target, low, high).unwrap_err();
            assert_eq!(e.0[0].field, field, "{target} {low} {high}: {e}");
        }
        // Bisection halves the bracket each step. To bring the mode within 1e-7 of 570 Hz
        // the hub diameter must be known to about 1e-7 × 570 Hz / (357 Hz/m, the mode's
        // slope over the bounds) = 1.6e-7 m, from a 0.15 m bracket: about 20 halvings
        // (fewer only if a midpoint lands on the target early).
        let (_, cal) = calibrate_wheelset(&p, FIELD, "vertical bending 3", 570.0, BOUNDS.0, BOUNDS.1).unwrap();
        assert!((10..=25).contains(&cal.steps), "{} steps", cal.steps);
    }
}

/// What the constant frequency is calibrated to (issue 25, item 5): the paper gives two
/// values for its wheelset, and a depot has its own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum F1Target {
    /// The paper's beam-model value for the third vertical bending mode, 581.6 Hz at
    /// standstill (section 3; the default wheelset is calibrated to it).
    PaperModal,
    /// The paper's transient value, 579.56 Hz, the wheelset rolling on its track at
    /// 300 km/h (section 4): its Figure 7 speeds (262.2 and 335.0 km/h for 23 and 18
    /// lobes on 920 mm wheels) follow from it.
    PaperTransient,
    /// A measured value: at standstill (a hammer test) or rolling on the track at a speed
    /// (from service data), km/h, on wheels of the default diameter.
    Measured { frequency_hz: f64, on_track_kmh: Option<f64> },
}

/// The paper's beam-model constant frequency, Hz (standstill).
pub const PAPER_MODAL_HZ: f64 = 581.6;
/// The paper's transient constant frequency, Hz (rolling at [`PAPER_TRANSIENT_KMH`]).
pub const PAPER_TRANSIENT_HZ: f64 = 579.56;
/// The speed of the paper's transient analysis, km/h.
pub const PAPER_TRANSIENT_KMH: f64 = 300.0;

impl F1Target {
    /// The frequency and where it holds: None at standstill, or the speed on the track.
    pub fn frequency_hz(&self) -> (f64, Option<f64>) {
        match *self {
            F1Target::PaperModal => (PAPER_MODAL_HZ, None),
            F1Target::PaperTransient => (PAPER_TRANSIENT_HZ, Some(PAPER_TRANSIENT_KMH)),
            F1Target::Measured { frequency_hz, on_track_kmh } => (frequency_hz, on_track_kmh),
        }
    }

    /// In words, for reports.
    pub fn words(&self) -> String {
        match *self {
            F1Target::PaperModal => format!("the paper's beam-model value, {PAPER_MODAL_HZ} Hz at standstill"),
            F1Target::PaperTransient => format!("the paper's transient value, {PAPER_TRANSIENT_HZ} Hz rolling on the track at {PAPER_TRANSIENT_KMH} km/h (its Figure 7 speeds follow it)"),
            F1Target::Measured { frequency_hz, on_track_kmh: None } => format!("a measured value, {} Hz at standstill", crate::fields::text(frequency_hz)),
            F1Target::Measured { frequency_hz, on_track_kmh: Some(v) } => format!("a measured value, {} Hz rolling on the track at {} km/h", crate::fields::text(frequency_hz), crate::fields::text(v)),
        }
    }
}

/// A calibration to a named target: the tuned model, and the mode's frequency where the
/// target holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetCalibration {
    #[serde(flatten)]
    pub calibration: Calibration,
    /// The target in words.
    pub target: String,
    /// The mode's frequency where the target holds, Hz: at standstill, or (a target on
    /// the track) its damped frequency rolling at that speed on 920 mm wheels with the
    /// paper's creep law.
    pub frequency_at_target_hz: f64,
}

/// The constant-frequency mode's damped frequency on the track at `speed_kmh`, Hz.
fn on_track_hz(model: &RotorModel, speed_kmh: f64) -> Result<f64, Errors> {
    let w = crate::wheelset::Wheelset::new(model.clone())?;
    let r = w.modes_on_track_with(speed_kmh, crate::track::DEFAULT_DIAMETER_MM, &crate::wheelset::track_creep_law(), 12, false, true)?;
    r.modes
        .iter()
        .find(|m| m.constant_frequency)
        .map(|m| m.mode.damped_frequency_hz)
        .ok_or_else(|| Errors::numerical("the model has no constant-frequency mode on the track to calibrate"))
}

/// Tunes `pointers` (in LOW…HIGH) so the constant-frequency mode meets `target`. A target
/// on the track is met by tuning the standstill frequency and correcting it by the
/// track's shift (the creep damper and the gyroscopic split move the mode by a fraction
/// of a hertz) until the rolling mode is within 1e-3 Hz (a few rounds).
pub fn calibrate_to(model: &RotorModel, pointers: &[String], target: F1Target, low: f64, high: f64) -> Result<TargetCalibration, Errors> {
    let label = crate::wheelset::CONSTANT_FREQUENCY_MODE.to_string();
    let (f, at) = target.frequency_hz();
    let Some(speed) = at else {
        let calibration = calibrate(model, pointers, &label, f, low, high)?;
        let frequency_at_target_hz = calibration.frequency_hz;
        return Ok(TargetCalibration { calibration, target: target.words(), frequency_at_target_hz });
    };
    wheel_polygon_core::limits::SPEED_KMH.check("on_track_kmh", speed)?;
    let mut standstill = f;
    for _ in 0..6 {
        let calibration = calibrate(model, pointers, &label, standstill, low, high)?;
        let rolling = on_track_hz(&calibration.model, speed)?;
        if (rolling - f).abs() < 1e-3 {
            return Ok(TargetCalibration { calibration, target: target.words(), frequency_at_target_hz: rolling });
        }
        standstill += f - rolling;
    }
    Err(Errors::numerical(format!("the mode on the track did not settle within 1e-3 Hz of {f} Hz in 6 rounds")))
}
