//! The plan of a run: the coordinates kept, the largest stable time step, the work.

use super::*;

/// The standstill modes kept below `max_frequency_hz` (indices into ω², at least 4).
pub(super) fn kept_modes(omega_sq: &[f64], max_frequency_hz: f64) -> Result<Vec<usize>, Errors> {
    let w_max = 2.0 * PI * max_frequency_hz;
    let keep: Vec<usize> = (0..omega_sq.len()).filter(|&j| omega_sq[j] <= w_max * w_max).collect();
    if keep.len() < 4 {
        return Err(bad("coordinates", format!("only {} modes lie below {max_frequency_hz} Hz: keep more", keep.len())));
    }
    Ok(keep)
}

/// What a run's cost and its time step's accuracy depend on, known before it
/// starts and the same at every speed (the coordinates are standstill modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunPlan {
    /// The model's degrees of freedom.
    pub dof: usize,
    /// Coordinates integrated: the modes kept, or every DOF.
    pub coordinates: usize,
    /// Wheels on the track (contacts).
    pub wheels: usize,
    /// The highest frequency the run's coordinates must resolve, Hz: the highest
    /// standstill mode kept; with full coordinates the modes up to
    /// [`DEFAULT_MODAL_CUTOFF_HZ`] (the others are carried, bounded and stable under
    /// the average-acceleration rule, but are not what a run is read for).
    pub top_mode_hz: f64,
}

/// Steps per period of the highest frequency a run must resolve. Newmark's
/// average-acceleration rule lengthens a period T by (ω Δt)² / 12
/// (`newmark::tests::undamped_oscillator_keeps_its_energy_and_frequency`): at 10
/// steps per period, (2π/10)² / 12 = 3.3 % at the highest frequency, 0.12 % at a
/// mode a fifth as high (the constant frequency under the 3000 Hz modal cutoff).
pub const STEPS_PER_PERIOD: f64 = 10.0;

/// The largest time step that resolves `frequency_hz` with [`STEPS_PER_PERIOD`], s.
pub fn max_time_step_s(frequency_hz: f64) -> f64 {
    1.0 / (STEPS_PER_PERIOD * frequency_hz)
}

/// The plan of a run of `model` in these coordinates (one standstill eigen-solve
/// of the wheelset on its track, as [`WheelTrack::new`] makes).
pub fn plan(model: &RotorModel, coordinates: Coordinates) -> Result<RunPlan, Errors> {
    let (_, found) = contacts_of(model)?;
    let on_track = assemble(model)?;
    let dof = on_track.dof();
    let b = crate::rotor::modal::standstill_basis(&on_track)?;
    let hz = |w2: f64| w2.max(0.0).sqrt() / (2.0 * PI);
    let (coordinates, top_mode_hz) = match coordinates {
        Coordinates::Full => {
            let top = b.omega_sq.iter().map(|&w2| hz(w2)).filter(|&f| f <= DEFAULT_MODAL_CUTOFF_HZ).fold(0.0, f64::max);
            (dof, top)
        }
        Coordinates::Modal { max_frequency_hz } => {
            let keep = kept_modes(&b.omega_sq, max_frequency_hz)?;
            (keep.len(), keep.iter().map(|&j| hz(b.omega_sq[j])).fold(0.0, f64::max))
        }
    };
    Ok(RunPlan { dof, coordinates, wheels: found.len(), top_mode_hz })
}

/// Work of one time step in these coordinates, in operations (multiply-adds): the
/// integrator's products and solve with the r × r matrices (about 6 r²), each
/// wheel's contact (about 50) and, on rough rails, the rail's roughness per
/// wheel: a sample read, and its share of the one FFT that made the rail (about
/// 5 log2 M for M samples, so 100 for runs up to 2^20 steps). Measured natively
/// (release, this project's machine): 0.9 µs per step at 16 coordinates on smooth
/// rails, about 1.6e9 operations per second (docs/hardening.md).
pub fn step_operations(plan: &RunPlan, rough_rails: bool) -> f64 {
    let r = plan.coordinates as f64;
    let w = plan.wheels as f64;
    6.0 * r * r + 50.0 * w + if rough_rails { 100.0 * w } else { 0.0 }
}

/// Work of preparing a run ([`WheelTrack::new`]), in operations: the standstill
/// eigen-solve of the n-DOF wheelset and its projections, about 10 n³.
pub fn setup_operations(plan: &RunPlan) -> f64 {
    10.0 * (plan.dof as f64).powi(3)
}
