//! The wheel–track run at one speed, as the `transient` command and the page's
//! predicted-polygons panel report it: the named peaks of the first wheel's
//! vertical displacement, its spectrum, contact losses and the time histories as
//! CSV. The contact choice (`paper` or `hertz`) is made here for every edge.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Errors};
use crate::limits::clip;
use crate::app::wheelset::CONSTANT_FREQUENCY_MODE;
use crate::rotor::RotorModel;
use crate::wheel_rail::contact::CreepLaw;
use crate::wheel_rail::{simulate, SimulationInput};

/// How the contact patch is sized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Contact {
    /// The paper's section 4: a = 10 mm, b = 5 mm, C11 = 5.10.
    Paper,
    /// Hertz at the static wheel load (equations 7–8), following the current load.
    Hertz,
}

impl Contact {
    /// `paper` or `hertz`, as typed; `field` names the option or form field.
    pub fn parse(field: &str, text: &str) -> Result<Self, Errors> {
        match text.trim() {
            "paper" => Ok(Contact::Paper),
            "hertz" => Ok(Contact::Hertz),
            other => Err(Error::new(
                field,
                format!("contact must be 'paper' (a 10 mm, b 5 mm, C11 5.10) or 'hertz' (from the wheel load), got '{}'", clip(other)),
            )
            .into()),
        }
    }

    /// The creep law for a wheel of this diameter under this static load.
    pub fn creep_law(self, diameter_mm: f64, wheel_load_n: f64) -> Result<CreepLaw, Errors> {
        match self {
            Contact::Paper => Ok(CreepLaw::paper()),
            Contact::Hertz => {
                crate::limits::DIAMETER_MM.check("diameter_mm", diameter_mm)?;
                CreepLaw::hertz_default(diameter_mm * 0.5e-3, wheel_load_n)
            }
        }
    }
}

/// One displacement spectrum to draw: its label, bin width and amplitudes (m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectrumLine {
    pub label: String,
    pub frequency_step_hz: f64,
    pub amplitude_m: Vec<f64>,
}

/// A spectral peak with its name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedPeak {
    pub frequency_hz: f64,
    pub amplitude_m: f64,
    /// What the peak is, for code; `name` is for people.
    pub kind: PeakKind,
    pub name: String,
}

/// The peaks a run names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PeakKind {
    /// The rotation frequency f2.
    Rotation,
    /// Near the model's constant-frequency mode at standstill.
    ConstantFrequency,
    /// The largest peak above 5 f2, when the model has no constant-frequency mode.
    HighFrequency,
}

/// The command line's `transient` answer: the named peaks of the left wheel's
/// vertical displacement, contact losses, and the histories as CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransientReport {
    pub rotation_frequency_hz: f64,
    pub time_step_s: f64,
    pub steps: usize,
    pub peaks: Vec<NamedPeak>,
    pub contact_losses: usize,
    /// The first wheel's vertical displacement spectrum up to SPECTRUM_MAX_HZ.
    pub spectrum: SpectrumLine,
    pub csv: String,
}

/// Highest frequency kept in a report's spectrum, Hz.
pub const SPECTRUM_MAX_HZ: f64 = 2000.0;

/// Runs the simulation and names the peaks of the first wheel's vertical
/// displacement: the rotation frequency f2, and the constant frequency (the
/// largest peak within ±10 % of the model's constant-frequency mode, or the
/// largest above 5 f2 when the model has no such mode).
pub fn transient_report(model: &RotorModel, input: &SimulationInput) -> Result<TransientReport, Errors> {
    let r = simulate(model, input)?;
    let s = crate::spectrum::amplitude_spectrum(&r.vertical_m[0], r.time_step_s)?;
    let f2 = r.rotation_frequency_hz;
    let mut peaks = Vec::new();
    if let Some(p) = crate::spectrum::peak_between(&s, 0.8 * f2, 1.2 * f2) {
        peaks.push(NamedPeak { frequency_hz: p.frequency_hz, amplitude_m: p.amplitude, kind: PeakKind::Rotation, name: "rotation frequency f2".into() });
    }
    let mode = crate::rotor::calibration::key_frequency(model, CONSTANT_FREQUENCY_MODE).ok();
    let (lo, hi, kind, name) = match mode {
        Some(f) => (0.9 * f, 1.1 * f, PeakKind::ConstantFrequency, format!("constant frequency ({CONSTANT_FREQUENCY_MODE}, {f:.1} Hz at standstill)")),
        None => (5.0 * f2, 0.45 / r.time_step_s, PeakKind::HighFrequency, "largest high-frequency peak".to_string()),
    };
    if let Some(p) = crate::spectrum::peak_between(&s, lo, hi) {
        peaks.push(NamedPeak { frequency_hz: p.frequency_hz, amplitude_m: p.amplitude, kind, name });
    }
    let mut csv = String::from("time_s");
    for (w, node) in r.wheel_nodes.iter().enumerate() {
        csv.push_str(&format!(",wheel{w}_node{node}_vertical_m,wheel{w}_longitudinal_m,wheel{w}_normal_force_n,wheel{w}_creep_force_n"));
    }
    csv.push('\n');
    for k in 0..r.vertical_m[0].len() {
        csv.push_str(&format!("{:.6e}", k as f64 * r.time_step_s));
        for w in 0..r.wheel_nodes.len() {
            csv.push_str(&format!(
                ",{:.6e},{:.6e},{:.6e},{:.6e}",
                r.vertical_m[w][k], r.longitudinal_m[w][k], r.normal_force_n[w][k], r.creep_force_n[w][k]
            ));
        }
        csv.push('\n');
    }
    let keep = ((SPECTRUM_MAX_HZ / s.frequency_step_hz).ceil() as usize + 1).min(s.amplitude.len());
    let spectrum = SpectrumLine {
        label: format!("{:.0} km/h", input.speed_kmh),
        frequency_step_hz: s.frequency_step_hz,
        amplitude_m: s.amplitude[..keep].to_vec(),
    };
    Ok(TransientReport {
        spectrum,
        rotation_frequency_hz: f2,
        time_step_s: r.time_step_s,
        steps: r.vertical_m[0].len() - 1,
        peaks,
        contact_losses: r.contact_losses.iter().sum(),
        csv,
    })
}

