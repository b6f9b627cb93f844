//! Predicted polygons as a user job: one prediction, the same at several speeds
//! (a wear prediction and a wheel–track run per speed, for the page's polar plots
//! and displacement spectra), and speed sweeps, each run one speed per call so a
//! Web Worker can report progress and be cancelled between speeds; the speed
//! lists people type; the CSV exports.

use serde::{Deserialize, Serialize};

use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::number_text;
use wheel_polygon_core::rotor::RotorModel;
use wheel_polygon_core::wear::{Engine, Evolution};

pub use crate::prediction::{describe_law, predict, predict_with_progress, GrowthStep, WearInput, WearReport, DEFAULT_SPEED_SPREAD_KMH, SPEED_SPREAD_KMH};

fn bad(field: &str, msg: impl Into<String>) -> Errors {
    Error::new(field, msg).into()
}

/// A sweep's inputs: speeds START:STOP:COUNT and one wear prediction per speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepInput {
    pub speeds_kmh: Vec<f64>,
    pub wear: WearInput,
}

/// Most speeds in one sweep.
pub const MAX_SWEEP_SPEEDS: usize = 400;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepReport {
    pub speeds_kmh: Vec<f64>,
    pub dominant_order: Vec<u32>,
    pub dominant_amplitude_um: Vec<f64>,
    /// Amplitude of orders 1 … max_order at each speed (first wheel), µm: the heat map.
    pub amplitudes_um: Vec<Vec<f64>>,
    pub max_order: u32,
    /// The dominant order is the largest of orders dominant_min_order … max_order.
    #[serde(default)]
    pub dominant_min_order: u32,
    pub diameter_mm: f64,
    pub mode: Evolution,
    pub engine: Engine,
    pub law: String,
    pub distance_km: f64,
    pub notes: Vec<String>,
    /// Feedback: whether each speed's profile stayed inside the linear model over
    /// the whole distance (false: the loop stopped at the model's limit, and that
    /// speed's dominant order and amplitudes are those of the last step within the
    /// model, before `distance_run_km`, not a prediction at `distance_km`). Always true
    /// in paper mode.
    #[serde(default)]
    pub within_model: Vec<bool>,
    /// Distance each speed's loop ran, km.
    #[serde(default)]
    pub distance_run_km: Vec<f64>,
    /// Feedback: each order's growth rate at each speed, dB per 10,000 km
    /// ([`crate::prediction::OrderGrowth`]); empty in paper mode.
    #[serde(default)]
    pub growth_db_per_10000km: Vec<Vec<f64>>,
}

/// Speeds from "START:STOP:COUNT" (km/h), by the rule every sweep follows
/// ([`wheel_polygon_core::limits::parse_steps`]); COUNT 1 to [`MAX_SWEEP_SPEEDS`].
pub fn parse_speed_range(text: &str) -> Result<Vec<f64>, Errors> {
    Ok(wheel_polygon_core::limits::parse_steps("speeds_kmh", text, &wheel_polygon_core::limits::SPEED_KMH, (1, MAX_SWEEP_SPEEDS), "240:350:111", "speeds")?)
}

/// Speeds from `from_kmh` to `to_kmh` every `step_kmh` (the last one included when it lands on `to_kmh`).
pub fn speeds_by_step(from_kmh: f64, to_kmh: f64, step_kmh: f64) -> Result<Vec<f64>, Errors> {
    wheel_polygon_core::limits::SPEED_KMH.check("sweep_from_kmh", from_kmh)?;
    wheel_polygon_core::limits::SPEED_KMH.check("sweep_to_kmh", to_kmh)?;
    if to_kmh <= from_kmh {
        return Err(bad("sweep_to_kmh", format!("the sweep must end above where it starts ({} km/h), got {} km/h", number_text(from_kmh), number_text(to_kmh))));
    }
    if !(step_kmh.is_finite() && step_kmh > 0.0) {
        return Err(bad("sweep_step_kmh", format!("the speed step must be above 0 km/h, got {}", number_text(step_kmh))));
    }
    let n = ((to_kmh - from_kmh) / step_kmh + 1e-9).floor() as usize + 1;
    if n > MAX_SWEEP_SPEEDS {
        return Err(bad("sweep_step_kmh", format!("{n} speeds is more than the {MAX_SWEEP_SPEEDS} a sweep may have: lengthen the step")));
    }
    Ok((0..n).map(|k| from_kmh + step_kmh * k as f64).collect())
}

/// Predicted profiles side by side: `angle_deg`, then one column per prediction.
pub fn profiles_csv(reports: &[WearReport]) -> Result<String, Errors> {
    let Some(first) = reports.first() else { return Err(bad("reports", "no predictions to export")) };
    let m = first.profile_um.len();
    if reports.iter().any(|r| r.profile_um.len() != m) {
        return Err(bad("reports", "the predictions have different numbers of bins"));
    }
    let mut out = String::from("angle_deg");
    for r in reports {
        out.push_str(&format!(",deviation_um_{:.1}kmh_{}", r.speed_kmh, match r.mode { Evolution::Paper => "paper", Evolution::Feedback => "feedback" }));
    }
    out.push('\n');
    for k in 0..m {
        out.push_str(&format!("{:.4}", 360.0 * k as f64 / m as f64));
        for r in reports {
            out.push_str(&format!(",{:.6e}", r.profile_um[k]));
        }
        out.push('\n');
    }
    Ok(out)
}

/// A sweep as CSV: speed, dominant order, its amplitude, and every order's amplitude (µm).
pub fn sweep_csv(r: &SweepReport) -> String {
    let rates = r.growth_db_per_10000km.len() == r.dominant_order.len() && !r.growth_db_per_10000km.is_empty();
    let mut out = String::from("speed_kmh,dominant_order,dominant_amplitude_um,within_model,distance_run_km");
    for n in 1..=r.max_order {
        out.push_str(&format!(",order{n}_amplitude_um"));
    }
    if rates {
        for n in 1..=r.max_order {
            out.push_str(&format!(",order{n}_growth_db_per_10000km"));
        }
    }
    out.push('\n');
    for i in 0..r.dominant_order.len() {
        let within = r.within_model.get(i).copied().unwrap_or(true);
        let run = r.distance_run_km.get(i).copied().unwrap_or(r.distance_km);
        out.push_str(&format!("{:.3},{},{:.6e},{within},{run}", r.speeds_kmh[i], r.dominant_order[i], r.dominant_amplitude_um[i]));
        for a in &r.amplitudes_um[i] {
            out.push_str(&format!(",{a:.6e}"));
        }
        if rates {
            for g in &r.growth_db_per_10000km[i] {
                out.push_str(&format!(",{g:.4}"));
            }
        }
        out.push('\n');
    }
    out
}

/// A wear sweep that runs one speed per call, so a Web Worker can report
/// progress and be cancelled between speeds.
pub struct Sweep {
    model: RotorModel,
    input: SweepInput,
    plan: wheel_polygon_core::wheel_rail::RunPlan,
    next: usize,
    report: SweepReport,
}

impl Sweep {
    pub fn new(model: &RotorModel, input: &SweepInput) -> Result<Self, Errors> {
        let n = input.speeds_kmh.len();
        if n == 0 || n > MAX_SWEEP_SPEEDS {
            return Err(bad("speeds_kmh", format!("a sweep has 1 to {MAX_SWEEP_SPEEDS} speeds, got {n}")));
        }
        for &v in &input.speeds_kmh {
            wheel_polygon_core::limits::SPEED_KMH.check("speeds_kmh", v)?;
        }
        model.validate()?;
        input.wear.check()?;
        let plan = crate::prediction::check_sweep(model, &input.wear, &input.speeds_kmh)?;
        let w = &input.wear;
        Ok(Self {
            model: model.clone(),
            input: input.clone(),
            plan,
            next: 0,
            report: SweepReport {
                speeds_kmh: input.speeds_kmh.clone(),
                dominant_order: Vec::with_capacity(n),
                dominant_amplitude_um: Vec::with_capacity(n),
                amplitudes_um: Vec::with_capacity(n),
                max_order: w.settings.max_order,
                dominant_min_order: w.settings.dominant_min_order,
                diameter_mm: w.simulation.diameter_mm,
                mode: w.settings.mode,
                engine: if w.settings.mode == Evolution::Paper { Engine::TimeDomain } else { w.settings.engine },
                law: describe_law(&w.settings.law),
                distance_km: 0.0,
                notes: Vec::new(),
                within_model: Vec::with_capacity(n),
                distance_run_km: Vec::with_capacity(n),
                growth_db_per_10000km: Vec::new(),
            },
        })
    }

    pub fn len(&self) -> usize {
        self.input.speeds_kmh.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn done(&self) -> usize {
        self.next
    }

    /// Computes the next speed; false once every speed is done.
    pub fn step(&mut self) -> Result<bool, Errors> {
        let Some(&v) = self.input.speeds_kmh.get(self.next) else { return Ok(false) };
        let mut w = self.input.wear.clone();
        w.simulation.speed_kmh = v;
        let r = crate::prediction::predict_planned(&self.model, &w, &self.plan, &mut |_| true, false)?;
        self.report.dominant_order.push(r.dominant_order);
        self.report.dominant_amplitude_um.push(r.dominant_amplitude_um);
        // The heat map at the headline's step: the last within the linear model when the
        // loop left it (a step outside the model is not a prediction).
        let headline = crate::prediction::headline_step(&r.growth);
        self.report.amplitudes_um.push(headline.map(|g| g.amplitudes_um.clone()).unwrap_or_else(|| r.orders.iter().map(|o| o.amplitude_um).collect()));
        self.report.distance_km = self.input.wear.distance_km.unwrap_or(r.distance_km).max(r.distance_km);
        self.report.within_model.push(r.growth.iter().all(|g| g.within_model));
        self.report.distance_run_km.push(r.distance_km);
        if !r.order_growth.is_empty() {
            self.report.growth_db_per_10000km.push(r.order_growth.iter().map(|o| o.growth_db_per_10000km).collect());
        }
        for n in r.notes.into_iter() {
            // Notes that hold at every speed once, the others with their speed.
            let general = n.starts_with("frequency-domain growth") || n.starts_with("Δr =");
            // `within_model` and `distance_run_km` say per speed where the headline is from.
            if n.starts_with("the dominant order and amplitude reported") {
                continue;
            }
            let note = if general { n } else { format!("{v:.1} km/h: {n}") };
            if self.report.notes.len() < 20 && !self.report.notes.contains(&note) {
                self.report.notes.push(note);
            }
        }
        self.next += 1;
        Ok(self.next < self.len())
    }

    pub fn report(&self) -> &SweepReport {
        &self.report
    }
}

/// Runs a whole sweep.
pub fn sweep(model: &RotorModel, input: &SweepInput) -> Result<SweepReport, Errors> {
    let mut s = Sweep::new(model, input)?;
    while s.step()? {}
    Ok(s.report.clone())
}


#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweep_ranges_parse() {
        assert_eq!(parse_speed_range("240:350:111").unwrap().len(), 111);
        assert_eq!(parse_speed_range("240:350:111").unwrap()[1], 241.0);
        for bad in ["240:350", "350:240:10", "a:b:c", "240:350:0", "240:350:100000"] {
            assert!(parse_speed_range(bad).is_err(), "{bad}");
        }
    }
}
