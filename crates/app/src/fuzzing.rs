//! Fuzzing harnesses: each takes arbitrary bytes, feeds them to one of the
//! library's readers and whatever runs on what it reads, and throws the results
//! away. None of them may panic, whatever the bytes: every error must come back as
//! an `Errors`. The cargo-fuzz targets in `fuzz/` call these, and
//! tests/fuzz_corpus.rs replays the kept corpus through them in `cargo test`
//! (docs/hardening.md).
//!
//! Each harness bounds its own work so that one execution stays fast: the
//! readers' own limits (60 shaft elements, 10 MiB files) do most of it.

use std::sync::OnceLock;

use wheel_polygon_core::rotor::modal::{ModalSolver, Solver};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::rotor::{assemble, RotorModel};
use crate::wear::WearInput;
use wheel_polygon_core::wear::{Engine, Evolution};
use crate::files::JsonFile;

/// Degrees of freedom up to which the model harness also runs the full
/// state-space solve (its 2n × 2n Schur form is the slow path).
const FULL_SOLVE_MAX_DOF: usize = 48;

/// Degrees of freedom up to which the model harness also builds the modes
/// report (a Campbell lead-in of several solves); larger models get the two
/// direct solves only, so one execution stays well under a second.
const REPORT_MAX_DOF: usize = 100;

/// Most time steps a wear run may take in the wear harness.
pub const WEAR_MAX_STEPS: f64 = 20_000.0;

/// Most distance steps of a time-domain feedback run in the wear harness.
pub const WEAR_MAX_DISTANCE_STEPS: f64 = 8.0;

fn text(data: &[u8]) -> Option<&str> {
    std::str::from_utf8(data).ok()
}

/// Bytes → `model_table::read_model_file` (its decoding: a byte-order mark, UTF-16)
/// → `RotorModel::from_json` → validate → assemble → the lowest
/// modes at standstill and at speed, as the page's model tab runs them.
pub fn model_file(data: &[u8]) {
    if let Some(t) = text(data) {
        let _ = RotorModel::from_json(t);
    }
    let Ok(model) = crate::model_table::read_model_file(data) else { return };
    let _ = model.validate();
    let _ = model.to_json();
    let table = crate::model_table::ModelTable::from_model(&model);
    let _ = table.to_model();
    let Ok(asm) = assemble(&model) else { return };
    let Ok(solver) = ModalSolver::new(&asm) else { return };
    let _ = solver.modes(0.0, 4, Solver::Reduced(usize::MAX));
    let _ = solver.modes(300.0, 4, Solver::Reduced(usize::MAX));
    if asm.dof() <= FULL_SOLVE_MAX_DOF {
        let _ = solver.modes(300.0, 4, Solver::Full);
    }
    if asm.dof() <= REPORT_MAX_DOF {
        let _ = crate::wheelset::modes(&model, 0.0, 4, true, true);
        let _ = crate::wheelset::modes(&model, 300.0, 4, true, true);
    }
}

/// Bytes → `profile::parse_csv` (the bytes as a file gives them: any encoding; angles alone, and with a diameter for
/// arc lengths) → `profile::spectrum` at a low and the highest order.
pub fn profile_csv(data: &[u8]) {
    use crate::measured::{parse_csv, spectrum, MAX_ORDER};
    for diameter in [None, Some(920.0)] {
        let Ok(p) = parse_csv(data, diameter) else { continue };
        for max_order in [30, MAX_ORDER] {
            if let Ok(report) = spectrum(&p, max_order, diameter) {
                let _ = report.orders_csv();
            }
        }
    }
}

/// Bytes → `records::parse_csv` (any encoding) → each record's checks → the f1 estimate.
pub fn records_csv(data: &[u8]) {
    let Ok(records) = crate::records::parse_csv("records", data) else { return };
    for (i, r) in records.iter().enumerate() {
        let _ = r.validate("records", &format!("record {}: ", i + 1));
        let _ = r.to_si();
    }
    let _ = crate::calculator::estimate(&records);
}

/// Bytes → `fleet::parse_csv` (any encoding) → `fleet::fleet` → sorted, filtered
/// views and the CSV, which must read back to the same wheels.
pub fn fleet_csv(data: &[u8]) {
    let Ok(wheels) = crate::fleet::parse_csv(data) else { return };
    for f1 in [580.0, 5000.0] {
        let Ok(report) = crate::fleet::fleet(&wheels, f1) else { continue };
        for key in ["risk", "wheel_id", "margin_mm", "next_critical_diameter_mm", "order"] {
            let _ = report.view(key, true, "", 50);
        }
        let _ = report.view("risk", false, "a", 10);
        let csv = report.to_csv();
        let mut back = crate::fleet::parse_csv(&csv).expect("the fleet's export reads back");
        let mut ranked: Vec<crate::fleet::WheelInput> = report
            .wheels
            .iter()
            .map(|w| crate::fleet::WheelInput {
                wheel_id: w.wheel_id.clone(),
                diameter_mm: w.diameter_mm,
                speed_kmh: w.speed_kmh,
                measured_order: w.measured_order,
                measured_level_db: w.measured_level_db,
            })
            .collect();
        wheel_polygon_core::sorting::sort_by(&mut back, |a, b| a.wheel_id.cmp(&b.wheel_id));
        wheel_polygon_core::sorting::sort_by(&mut ranked, |a, b| a.wheel_id.cmp(&b.wheel_id));
        assert_eq!(back, ranked, "the fleet's export reads back unchanged");
    }
}

/// Bytes → `table::parse` (decoding, delimiter, quotes, units row) → every
/// column looked up by name, every cell read as a number, the errors finished.
pub fn table_bytes(data: &[u8]) {
    let Ok((t, mut problems)) = crate::table::parse("table", "table", data) else { return };
    for c in &t.columns {
        let _ = t.column(c);
    }
    let _ = t.require(&["angle_deg", "deviation_um"], "angle_deg,deviation_um");
    for row in &t.rows {
        for (i, c) in row.cells.iter().enumerate() {
            if wheel_polygon_core::limits::parse_number(c).is_none() {
                problems.cell(row.line, &t.columns[i], c, "not a number");
            }
        }
    }
    let _ = problems.finish(&t);
}

fn default_model() -> &'static RotorModel {
    static MODEL: OnceLock<RotorModel> = OnceLock::new();
    MODEL.get_or_init(|| WheelsetParameters::default().model())
}

/// Time steps the wear prediction of `input` would take (an estimate from its
/// speed, diameter and revolutions), or None where the input is rejected anyway.
fn wear_steps(input: &WearInput) -> Option<f64> {
    let s = &input.simulation;
    if !(s.speed_kmh.is_finite() && s.speed_kmh > 0.0 && s.diameter_mm.is_finite() && s.diameter_mm > 0.0 && s.run.time_step_s > 0.0) {
        return None;
    }
    let per_rev = input.steps_per_revolution();
    let revs = match input.settings.mode {
        Evolution::Paper => (input.settings.settle_revolutions + input.settings.revolutions) as f64,
        // The frequency engine takes no time steps; its distance steps are cheap
        // and bounded by the input's own check (at most 200).
        Evolution::Feedback if input.settings.engine == Engine::Frequency => 0.0,
        Evolution::Feedback => {
            let distance_steps = (input.distance_km.unwrap_or(input.step_km) / input.step_km).ceil().max(1.0);
            if distance_steps.is_nan() || distance_steps > WEAR_MAX_DISTANCE_STEPS {
                // Too many steps, or a step the input's check rejects: let it.
                return if input.step_km.is_finite() && input.step_km > 0.0 { Some(f64::INFINITY) } else { None };
            }
            input.settings.settle_revolutions as f64 + distance_steps * input.settings.revolutions as f64
        }
    };
    Some(per_rev * revs)
}

/// Bytes → UTF-8 → `app::wear::WearInput` (serde_json) → `app::wear::predict` on the default
/// wheelset, with at most 2 revolutions (and 2 settling), a time step of at
/// least 0.1 ms, and runs estimated above `WEAR_MAX_STEPS` steps skipped.
pub fn wear_input_json(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(mut input) = serde_json::from_str::<WearInput>(t) else { return };
    input.settings.revolutions = input.settings.revolutions.min(2);
    input.settings.settle_revolutions = input.settings.settle_revolutions.min(2);
    input.simulation.run.time_step_s = input.simulation.run.time_step_s.max(1e-4);
    if wear_steps(&input).is_some_and(|n| n.is_nan() || n > WEAR_MAX_STEPS) {
        return;
    }
    let _ = crate::wear::predict(default_model(), &input);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harnesses_take_garbage_and_good_input() {
        for f in [model_file, profile_csv, records_csv, fleet_csv, wear_input_json, table_bytes] {
            f(b"");
            f(b"\xff\xfe");
            f(b"{}");
        }
        model_file(default_model().to_json().as_bytes());
        records_csv(b"diameter_mm,speed_kmh,order\n920,262,23\n");
        fleet_csv(b"wheel_id,diameter_mm,speed_kmh\nA1,920,300\n");
    }

    #[test]
    fn long_wear_runs_are_skipped() {
        let mut w = WearInput::paper();
        w.simulation.speed_kmh = 1.0;
        w.simulation.run.time_step_s = 1e-4;
        assert!(wear_steps(&w).unwrap() > WEAR_MAX_STEPS);
        let w = WearInput::paper().with(|r| { r.revolutions = 1; r.settle_revolutions = 0; });
        let mut w = w;
        w.simulation.run.time_step_s = 1e-4;
        assert!(wear_steps(&w).unwrap() < WEAR_MAX_STEPS);
    }
}
