//! The rotor model's modes and Campbell diagram as the command line and the page
//! show them: speeds in rpm or km/h at a wheel diameter, rows of plain numbers
//! and words, inputs checked with messages that name the field.

use serde::{Deserialize, Serialize};

use crate::limits::{InputError, InputErrors, Limit, DIAMETER_MM, SPEED_KMH};
use crate::modal::{self, ModalSolver, Plane, Solver, Whirl};
use crate::rotor::{assemble, RotorModel, U, V};
use crate::units::{kmh_to_m_s, mm_to_m};

/// Spin speed in rpm (either sense of rotation).
pub const SPEED_RPM: Limit = Limit { what: "spin speed", unit: "rpm", min: -100_000.0, max: 100_000.0, min_inclusive: true };
/// How many modes one request may list.
pub const MAX_MODES: usize = 60;

const RPM_PER_RAD_S: f64 = 30.0 / std::f64::consts::PI;

/// Wheel spin speed Ω = 2 v / D in rad/s for a train speed and wheel diameter.
pub fn spin_from_train(speed_kmh: f64, diameter_mm: f64) -> Result<f64, InputErrors> {
    SPEED_KMH.check("speed_kmh", speed_kmh)?;
    DIAMETER_MM.check("diameter_mm", diameter_mm)?;
    Ok(2.0 * kmh_to_m_s(speed_kmh) / mm_to_m(diameter_mm))
}

/// A mode's deflection along the axle in both planes (real, phase-aligned,
/// largest translation 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShape {
    pub node_positions_m: Vec<f64>,
    pub longitudinal: Vec<f64>,
    pub vertical: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    pub frequency_hz: f64,
    pub damped_frequency_hz: f64,
    pub damping_ratio: f64,
    pub log_dec: f64,
    pub whirl: Whirl,
    pub plane: Plane,
    pub vertical_energy_fraction: f64,
    pub bending_order: u32,
    pub label: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<ModeShape>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModesReport {
    pub model_name: String,
    pub speed_rpm: f64,
    pub speed_rad_s: f64,
    /// Standstill modes in the reduced basis that gave these results.
    pub basis_modes: usize,
    pub degrees_of_freedom: usize,
    pub modes: Vec<ModeRow>,
}

fn check_count(count: usize) -> Result<usize, InputErrors> {
    if (1..=MAX_MODES).contains(&count) {
        Ok(count)
    } else {
        Err(InputError::new("count", format!("number of modes must be between 1 and {MAX_MODES}, got {count}")).into())
    }
}

/// The lowest `count` modes of `model` at spin speed `speed_rad_s`.
pub fn modes(model: &RotorModel, speed_rad_s: f64, count: usize, with_shapes: bool) -> Result<ModesReport, InputErrors> {
    let count = check_count(count)?;
    SPEED_RPM.check("speed_rpm", speed_rad_s * RPM_PER_RAD_S)?;
    let asm = assemble(model)?;
    let solver = ModalSolver::new(&asm)?;
    let basis_modes = solver.converged_basis_size(speed_rad_s, count, usize::MAX)?;
    let modes = solver.modes(speed_rad_s, count, Solver::Reduced(usize::MAX))?;
    Ok(ModesReport {
        model_name: model.name.clone(),
        speed_rpm: speed_rad_s * RPM_PER_RAD_S,
        speed_rad_s,
        basis_modes,
        degrees_of_freedom: asm.dof(),
        modes: modes
            .iter()
            .map(|m| ModeRow {
                frequency_hz: m.frequency_hz,
                damped_frequency_hz: m.damped_frequency_hz,
                damping_ratio: m.damping_ratio,
                log_dec: m.log_dec,
                whirl: m.whirl,
                plane: m.plane,
                vertical_energy_fraction: m.vertical_energy_fraction,
                bending_order: m.bending_order,
                label: m.label.clone(),
                shape: with_shapes.then(|| ModeShape {
                    node_positions_m: asm.node_positions_m.clone(),
                    longitudinal: m.deflection(U),
                    vertical: m.deflection(V),
                }),
            })
            .collect(),
    })
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellRow {
    pub label: String,
    pub frequencies_hz: Vec<f64>,
    pub whirl: Vec<Whirl>,
    pub log_dec: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellReport {
    pub speeds_rpm: Vec<f64>,
    pub modes: Vec<CampbellRow>,
}

/// Parses "START:STOP:COUNT" into COUNT evenly spaced values (COUNT 2 … max).
pub fn parse_sweep(field: &str, text: &str, limit: &Limit, max: usize) -> Result<Vec<f64>, InputErrors> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let bad = || InputErrors::from(InputError::new(field, format!("{field} must look like START:STOP:COUNT, got '{}'", crate::limits::clip(text))));
    if parts.len() != 3 {
        return Err(bad());
    }
    let start = limit.parse(field, parts[0])?;
    let stop = limit.parse(field, parts[1])?;
    let n: usize = parts[2].parse().map_err(|_| bad())?;
    sweep(field, start, stop, n, max)
}

/// `n` evenly spaced values from `start` to `stop` inclusive.
pub fn sweep(field: &str, start: f64, stop: f64, n: usize, max: usize) -> Result<Vec<f64>, InputErrors> {
    if !(2..=max).contains(&n) {
        return Err(InputError::new(field, format!("{field}: the number of speeds must be between 2 and {max}, got {n}")).into());
    }
    if !(start.is_finite() && stop.is_finite()) || start == stop {
        return Err(InputError::new(field, format!("{field}: start and stop must differ, got {start} and {stop}")).into());
    }
    Ok((0..n).map(|i| start + (stop - start) * i as f64 / (n - 1) as f64).collect())
}

/// Campbell diagram over `speeds_rpm`, modes followed by MAC.
pub fn campbell(model: &RotorModel, speeds_rpm: &[f64], count: usize) -> Result<CampbellReport, InputErrors> {
    let count = check_count(count)?;
    for &s in speeds_rpm {
        SPEED_RPM.check("speeds_rpm", s)?;
    }
    let asm = assemble(model)?;
    let solver = ModalSolver::new(&asm)?;
    let rad: Vec<f64> = speeds_rpm.iter().map(|r| r / RPM_PER_RAD_S).collect();
    let tracks = modal::campbell(&solver, &rad, count, Solver::Reduced(usize::MAX))?;
    Ok(CampbellReport {
        speeds_rpm: speeds_rpm.to_vec(),
        modes: tracks
            .into_iter()
            .map(|t| CampbellRow { label: t.label, frequencies_hz: t.frequencies_hz, whirl: t.whirl, log_dec: t.log_dec })
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::wheelset::WheelsetParameters;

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
    fn default_wheelset_report() {
        let m = WheelsetParameters::default().model();
        let r = modes(&m, 0.0, 8, true).unwrap();
        let v3 = r.modes.iter().find(|x| x.label == "vertical bending 3").unwrap();
        assert!((v3.frequency_hz - 581.6).abs() < 0.1);
        let shape = v3.shape.as_ref().unwrap();
        assert_eq!(shape.vertical.len(), m.node_count());
        assert!(modes(&m, 0.0, 0, false).is_err());
        assert!(modes(&m, 1e9, 4, false).is_err());
    }
}
