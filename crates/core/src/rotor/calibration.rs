//! Calibration: tune one parameter of a rotor model so that a chosen mode hits a
//! target frequency (for instance the measured constant frequency of a fleet).
//!
//! The parameter is named by one or more JSON pointers into the model file
//! (e.g. "/disks/0/mass_kg", or the four wheel-seat elements' outer diameters),
//! all set to the same value; the mode by its label ("vertical bending 3").
//! The search is a bisection inside a bracket, so it always ends.

use serde::Serialize;

use crate::error::{Error, Errors};
use crate::rotor::modal::{ModalSolver, ModeKey, Solver};
use crate::rotor::wheelset::WheelsetParameters;
use crate::rotor::{assemble, Assembled, RotorModel};

/// Bisection steps at most; each halves the bracket.
pub const MAX_STEPS: usize = 60;
/// How many modes are searched for the label.
pub const MODES_SEARCHED: usize = 24;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Calibration {
    pub value: f64,
    pub frequency_hz: f64,
    pub steps: usize,
    pub model: RotorModel,
}

fn fail(msg: String) -> Errors {
    Errors::numerical(msg)
}

/// A rejected calibration input: `parameter`, `range`, `mode` or `target_hz`.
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

/// Frequency (Hz, at standstill) of the lowest mode whose label is `label`.
pub fn mode_frequency(model: &RotorModel, label: &str) -> Result<f64, Errors> {
    let key = parse_mode(label)?;
    key_frequency(model, key)
}

/// A mode named as people write it ("vertical bending 3"), as its key.
pub fn parse_mode(label: &str) -> Result<ModeKey, Errors> {
    ModeKey::parse(label).ok_or_else(|| {
        bad(
            "mode",
            format!(
                "a mode is named by plane, family and order, for example 'vertical bending 3' or 'longitudinal disk rocking 1', got '{}'",
                crate::limits::clip(label)
            ),
        )
    })
}

/// Frequency (Hz, at standstill) of the lowest mode with this key.
pub fn key_frequency(model: &RotorModel, key: ModeKey) -> Result<f64, Errors> {
    key_frequency_assembled(&assemble(model)?, key)
}

/// [`key_frequency`] of a model already assembled.
pub fn key_frequency_assembled(asm: &Assembled, key: ModeKey) -> Result<f64, Errors> {
    let label = key.to_string();
    let modes = ModalSolver::new(asm)?.modes(0.0, MODES_SEARCHED, Solver::Reduced(usize::MAX))?;
    modes.iter().find(|m| m.key == key).map(|m| m.frequency_hz).ok_or_else(|| {
        let labels: Vec<String> = modes.iter().map(|m| format!("{} ({:.1} Hz)", m.label, m.frequency_hz)).collect();
        bad("mode", format!("no mode labelled '{label}' among the lowest {MODES_SEARCHED}: {}", labels.join(", ")))
    })
}

/// Finds the value in [low, high] for which mode `label` of the model built by
/// `build(value)` sits at `target_hz`. `name` names the parameter in messages.
pub fn calibrate_with(
    build: impl Fn(f64) -> Result<RotorModel, Errors>,
    name: &str,
    label: &str,
    target_hz: f64,
    low: f64,
    high: f64,
) -> Result<Calibration, Errors> {
    if !(target_hz.is_finite() && target_hz > 0.0) {
        return Err(bad("target_hz", format!("target frequency must be above 0 Hz, got {target_hz}")));
    }
    if !(low.is_finite() && high.is_finite() && low < high) {
        return Err(bad("range", format!("the search range must be two finite values, low < high, got {low} … {high}")));
    }
    let f = |x: f64| -> Result<f64, Errors> { mode_frequency(&build(x)?, label) };
    let (mut a, mut b) = (low, high);
    let (mut fa, fb) = (f(a)? - target_hz, f(b)? - target_hz);
    if fa.signum() == fb.signum() {
        return Err(bad("range", format!(
            "'{label}' cannot reach {target_hz} Hz with {name} between {low} and {high}: it runs from {:.2} to {:.2} Hz",
            fa + target_hz,
            fb + target_hz
        )));
    }
    let mut steps = 0;
    while steps < MAX_STEPS && (b - a).abs() > 1e-12 * b.abs().max(1e-300) {
        steps += 1;
        let mid = 0.5 * (a + b);
        let fm = f(mid)? - target_hz;
        if fm.abs() < 1e-7 * target_hz {
            a = mid;
            b = mid;
            break;
        }
        if fm.signum() == fa.signum() {
            a = mid;
            fa = fm;
        } else {
            b = mid;
        }
    }
    let value = 0.5 * (a + b);
    let model = build(value)?;
    let frequency_hz = mode_frequency(&model, label)?;
    // A label can pass from one mode to another as the parameter moves; then the
    // frequency jumps and bisection ends beside the target instead of on it.
    if (frequency_hz - target_hz).abs() > 1e-3 * target_hz {
        return Err(bad("range", format!(
            "'{label}' changes shape as {name} varies between {low} and {high}: the closest reached is {frequency_hz:.2} Hz; narrow the range"
        )));
    }
    Ok(Calibration { value, frequency_hz, steps, model })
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
mod tests {
    use super::*;
    use crate::error::ErrorKind;
    use crate::rotor::modal::{nodal_points, Plane};
    use crate::rotor::V;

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
