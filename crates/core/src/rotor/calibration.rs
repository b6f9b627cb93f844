//! Calibration: tune one parameter of a rotor model so that a chosen mode hits a
//! target frequency (for instance the measured constant frequency of a fleet).
//!
//! The parameter is a function from its value to the model ([`calibrate_with`]);
//! the application names it as people do (JSON pointers into the model file, a
//! field of the default wheelset's parameters). The mode is named by its label
//! ("vertical bending 3"). The search is a bisection inside a bracket, so it always
//! ends.

use serde::Serialize;

use crate::error::{Error, Errors};
use crate::rotor::modal::{ModalSolver, ModeKey, Solver};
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

/// A rejected calibration input: `parameter`, `range`, `mode` or `target_hz`.
fn bad(field: &str, msg: String) -> Errors {
    Error::new(field, msg).into()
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
