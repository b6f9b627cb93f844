//! The wheel–track run at one speed, as the `transient` command and the page's
//! predicted-polygons panel report it: the named peaks of the first wheel's
//! vertical displacement, its spectrum, contact losses and the time histories as
//! CSV. The contact choice (`paper` or `hertz`) is made here for every edge.
//! Its input, [`SimulationInput`], is the run in km/h and mm with its defaults;
//! the wear input's `simulation` is the same type.

use serde::{Deserialize, Serialize};

use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{clip, count_text, Budget, DIAMETER_MM, ECCENTRICITY_MM, SPEED_KMH, TRANSIENT_BUDGET, WHEEL_LOAD_KN};
use crate::wheelset::CONSTANT_FREQUENCY_MODE;
use wheel_polygon_core::rotor::RotorModel;
use wheel_polygon_core::units::{kmh_to_m_s, mm_to_m};
use wheel_polygon_core::wheel_rail::contact::CreepLaw;
use wheel_polygon_core::wheel_rail::{self, RunPlan, RunSettings};

/// The wheel–track run as people give it: speed in km/h and diameter in mm,
/// beside the core's [`RunSettings`] (SI, flattened into the same JSON object),
/// with the defaults of docs/transient.md. This is the JSON the page, the CLI and
/// the wear input's `simulation` carry; [`SimulationInput::to_core`] gives the
/// core's [`wheel_rail::SimulationInput`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationInput {
    pub speed_kmh: f64,
    pub diameter_mm: f64,
    /// Duration, time step, excitation, contact and coordinates, as the core takes them.
    #[serde(flatten)]
    pub run: RunSettings,
}

impl Default for SimulationInput {
    fn default() -> Self {
        Self { speed_kmh: 300.0, diameter_mm: 920.0, run: RunSettings::default() }
    }
}

/// A `transient` run's wheel eccentricity when none is given, mm: the run on its own
/// needs an excitation to show (docs/transient.md, "Defaults").
pub const RUN_ECCENTRICITY_MM: f64 = 0.1;
/// A `transient` run's rail roughness when none is given, dB re 1 µm (rms); also the
/// level of the run beside each predicted polygon (docs/transient.md, "Defaults").
pub const RUN_RAIL_ROUGHNESS_DB: f64 = 0.0;

impl SimulationInput {
    /// The defaults of a `transient` run: those of [`SimulationInput::default`] (the wear
    /// prediction's) with the wheel [`RUN_ECCENTRICITY_MM`] eccentric on rails rough at
    /// [`RUN_RAIL_ROUGHNESS_DB`].
    pub fn transient_run() -> Self {
        Self::default().with(|r| {
            r.eccentricity_m = mm_to_m(RUN_ECCENTRICITY_MM);
            r.rail_roughness_db = Some(RUN_RAIL_ROUGHNESS_DB);
        })
    }

    /// The same run in SI for the core: km/h → m/s, mm → m.
    pub fn to_core(&self) -> wheel_rail::SimulationInput {
        wheel_rail::SimulationInput { speed_m_s: kmh_to_m_s(self.speed_kmh), diameter_m: mm_to_m(self.diameter_mm), run: self.run.clone() }
    }

    /// This run with other settings (`change` edits a copy of them).
    pub fn with(&self, change: impl FnOnce(&mut RunSettings)) -> Self {
        let mut s = self.clone();
        change(&mut s.run);
        s
    }

    /// Checks the run: the speed and the diameter in km/h and mm ([`SPEED_KMH`],
    /// [`DIAMETER_MM`], fields `speed_kmh` and `diameter_mm`), then the rest as
    /// the core checks it. The core accepts whatever passes here.
    pub fn check(&self) -> Result<(), Errors> {
        SPEED_KMH.check("speed_kmh", self.speed_kmh)?;
        DIAMETER_MM.check("diameter_mm", self.diameter_mm)?;
        wheel_rail::check_run(&self.to_core())
    }

    /// Time steps of the run.
    pub fn steps(&self) -> f64 {
        (self.run.duration_s / self.run.time_step_s).round()
    }

    /// Rotation frequency f2 = v / (π D), Hz.
    fn rotation_frequency_hz(&self) -> f64 {
        wheel_polygon_core::critical::rotation_frequency_hz(kmh_to_m_s(self.speed_kmh), mm_to_m(self.diameter_mm))
    }

    /// Operations of this run planned as `plan` (docs/hardening.md, "Work per job").
    pub fn operations(&self, plan: &RunPlan) -> f64 {
        wheel_rail::setup_operations(plan) + self.steps() * wheel_rail::step_operations(plan, self.run.rail_roughness_db.is_some())
    }

    /// Checks the time step against the modes of `plan` (and the wheel roughness's
    /// orders, when the wheels are rough) and the run's work against `budget`.
    pub fn check_planned(&self, plan: &RunPlan, budget: &Budget) -> Result<(), Errors> {
        let orders = self.run.roughness_level_db.map(|_| (self.run.roughness_max_order, self.rotation_frequency_hz(), 1));
        check_time_step(self.run.time_step_s, plan, orders)?;
        let d = Self::default();
        let field = if d.run.time_step_s / self.run.time_step_s > self.run.duration_s / d.run.duration_s { "time_step_s" } else { "duration_s" };
        let what = format!(
            "this run integrates {} time steps of {} coordinates ({} s at {} s a step)",
            count_text(self.steps()),
            plan.coordinates,
            crate::fields::text(self.run.duration_s),
            self.run.time_step_s
        );
        budget.check(field, self.operations(plan), &what, "shorten the run or lengthen the time step")?;
        Ok(())
    }
}

/// The wheels' mass eccentricity as typed, mm, checked against [`ECCENTRICITY_MM`]
/// (field `eccentricity_mm`), in m for the run.
pub fn eccentricity_m_from_mm(eccentricity_mm: f64) -> Result<f64, Errors> {
    Ok(mm_to_m(ECCENTRICITY_MM.check("eccentricity_mm", eccentricity_mm)?))
}

/// The static wheel load as typed, kN, checked against [`WHEEL_LOAD_KN`] (field
/// `wheel_load_kn`), in N for the run.
pub fn wheel_load_n_from_kn(wheel_load_kn: f64) -> Result<f64, Errors> {
    Ok(WHEEL_LOAD_KN.check("wheel_load_kn", wheel_load_kn)? * 1e3)
}

/// Refuses a time step that cannot resolve the run: the highest mode kept
/// (`plan.top_mode_hz`) and, when given as (highest order, f2 in Hz, lowest order
/// that still makes sense), the highest order's passing frequency, each with
/// [`wheel_rail::STEPS_PER_PERIOD`] steps per period (docs/hardening.md, "Time steps").
pub fn check_time_step(time_step_s: f64, plan: &RunPlan, orders: Option<(u32, f64, u32)>) -> Result<(), Errors> {
    let modes_hz = plan.top_mode_hz;
    let orders_hz = orders.map_or(0.0, |(n, f2, _)| f64::from(n) * f2);
    let need_hz = modes_hz.max(orders_hz);
    if need_hz.is_nan() || need_hz <= 0.0 {
        return Ok(());
    }
    let dt_max = wheel_rail::max_time_step_s(need_hz);
    if time_step_s <= dt_max * (1.0 + 1e-9) {
        return Ok(());
    }
    let what = match orders {
        Some((n, f2, _)) if orders_hz > modes_hz => format!("order {n} at a rotation frequency of {f2:.1} Hz ({orders_hz:.0} Hz)"),
        _ => format!("the highest mode kept ({modes_hz:.0} Hz)"),
    };
    let mut msg = format!(
        "time step must be at most {} s to resolve {what} with {} steps per period (Newmark's period error, (ω Δt)²/12, is then 3.3 %), got {}",
        step_text(dt_max),
        wheel_rail::STEPS_PER_PERIOD,
        wheel_polygon_core::limits::number_text(time_step_s)
    );
    if let Some((_, f2, lowest)) = orders.filter(|_| orders_hz > modes_hz && time_step_s <= wheel_rail::max_time_step_s(modes_hz)) {
        let n_ok = (1.0 / (wheel_rail::STEPS_PER_PERIOD * time_step_s * f2)).floor();
        if n_ok >= f64::from(lowest) {
            msg.push_str(&format!(", or analyse orders up to {n_ok} only"));
        }
    }
    Err(Error::new("time_step_s", msg).into())
}

/// A largest allowed value rounded down to three significant digits ("3.44e-5"),
/// so the number shown passes.
fn step_text(x: f64) -> String {
    let e = 10f64.powf(x.log10().floor() - 2.0);
    format!("{:.2e}", (x / e).floor() * e)
}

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
                wheel_polygon_core::limits::DIAMETER_MM.check("diameter_mm", diameter_mm)?;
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

/// The constant frequency identified from the run (docs/transient.md): the resonance
/// fitted to the left wheel's vertical response with the rails' known roughness as input
/// ([`wheel_rail::identify_resonance`]), beside the mode of the wheelset on its track at
/// the run's speed and creep law ([`wheel_rail::on_track`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConstantFrequency {
    /// The on-track modal solve's constant-frequency mode, Hz, and its damping ratio.
    pub on_track_mode_hz: f64,
    pub on_track_damping_ratio: f64,
    /// The resonance fitted to the response, Hz; None when no fit was possible
    /// (smooth rails, or a run shorter than a rail period).
    pub response_fit_hz: Option<f64>,
    pub response_fit_damping_ratio: Option<f64>,
    /// The largest spectrum bin near the mode (Hann window, parabolic refinement), Hz.
    pub spectrum_peak_hz: Option<f64>,
}

/// The command line's `transient` answer: the named peaks of the left wheel's
/// vertical displacement, contact losses, and the histories as CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransientReport {
    pub rotation_frequency_hz: f64,
    pub time_step_s: f64,
    pub steps: usize,
    pub peaks: Vec<NamedPeak>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constant_frequency: Option<ConstantFrequency>,
    pub contact_losses: usize,
    /// On the flexible track: what it is, and the normal force at the sleeper-passing
    /// frequency v / s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flexible_track: Option<FlexibleTrackRun>,
    /// The first wheel's vertical displacement spectrum up to SPECTRUM_MAX_HZ.
    pub spectrum: SpectrumLine,
    pub csv: String,
}

/// A run on the flexible track of the paper's section 5 (docs/track.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlexibleTrackRun {
    /// The rail ring each wheel rolls along, in words.
    pub track: String,
    pub ring_spans: usize,
    pub rail_modes: usize,
    /// v / s, Hz.
    pub sleeper_passing_hz: f64,
    /// The left wheel's normal force at v / s and 2 v / s, N (amplitude).
    pub sleeper_passing_force_n: f64,
    pub sleeper_passing_2x_force_n: f64,
}

/// Spans of the rail ring of a run on the flexible track.
pub const RUN_RING_SPANS: usize = wheel_polygon_core::track::moving::DEFAULT_RING_SPANS;

/// Amplitude of `x` (its mean removed) at `f_hz`, over the whole number of its periods
/// the record holds (a one-bin DFT, no leakage from the mean).
pub fn amplitude_at_hz(x: &[f64], dt: f64, f_hz: f64) -> f64 {
    let periods = (x.len() as f64 * dt * f_hz).floor();
    let m = ((periods / f_hz / dt).round() as usize).min(x.len());
    if m == 0 || periods < 1.0 {
        return 0.0;
    }
    let mean = x[..m].iter().sum::<f64>() / m as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (k, v) in x[..m].iter().enumerate() {
        let ph = 2.0 * std::f64::consts::PI * f_hz * k as f64 * dt;
        re += (v - mean) * ph.cos();
        im += (v - mean) * ph.sin();
    }
    2.0 * (re * re + im * im).sqrt() / m as f64
}

/// [`transient_report_with_progress`] on the flexible track of `track`: each wheel
/// rolls along its rail, closed into a ring of [`RUN_RING_SPANS`] sleeper spacings
/// (the run may be as long as any other). The rail pads need their damping
/// (`TrackModel::for_runs` is the paper's track with published pads).
pub fn transient_report_on_track(model: &RotorModel, input: &SimulationInput, track: &wheel_polygon_core::track::TrackModel, progress: &mut dyn FnMut(f64)) -> Result<TransientReport, Errors> {
    input.check()?;
    let plan = wheel_rail::plan(model, input.run.coordinates)?;
    report_planned_on(model, input, &plan, &TRANSIENT_BUDGET, track, progress)
}

/// Half-width of the band the constant frequency is fitted in, Hz: ±4 Hz about the
/// on-track mode, or ±4 ζ f when the mode is wider (at least ±6 bins): several
/// half-power widths of the 0.97 Hz-wide mode at 300 km/h (docs/transient.md).
pub const FIT_HALF_BAND_HZ: f64 = wheel_rail::FIT_MIN_HALF_BAND_HZ;

/// Highest frequency kept in a report's spectrum, Hz.
pub const SPECTRUM_MAX_HZ: f64 = 2000.0;

/// Runs the simulation and names the peaks of the first wheel's vertical
/// displacement: the rotation frequency f2, and the constant frequency (the
/// largest peak within ±10 % of the model's constant-frequency mode, or the
/// largest above 5 f2 when the model has no such mode).
pub fn transient_report(model: &RotorModel, input: &SimulationInput) -> Result<TransientReport, Errors> {
    transient_report_with_progress(model, input, &mut |_| {})
}

/// As [`transient_report`], calling `progress` with the fraction of the run done.
pub fn transient_report_with_progress(model: &RotorModel, input: &SimulationInput, progress: &mut dyn FnMut(f64)) -> Result<TransientReport, Errors> {
    input.check()?;
    let plan = wheel_rail::plan(model, input.run.coordinates)?;
    report_planned(model, input, &plan, &TRANSIENT_BUDGET, progress)
}

/// As [`transient_report`] for a run planned as `plan` (a job of several runs
/// plans once), its work checked against `budget`.
pub(crate) fn transient_report_planned(model: &RotorModel, input: &SimulationInput, plan: &RunPlan, budget: &Budget) -> Result<TransientReport, Errors> {
    report_planned(model, input, plan, budget, &mut |_| {})
}

fn report_planned(model: &RotorModel, input: &SimulationInput, plan: &RunPlan, budget: &Budget, progress: &mut dyn FnMut(f64)) -> Result<TransientReport, Errors> {
    input.check()?;
    input.check_planned(plan, budget)?;
    let r = wheel_rail::simulate_with_progress(model, &input.to_core(), progress)?;
    report_of(model, input, r, None, None)
}

/// The flexible track's run (kept apart from [`report_planned`], so that a build without
/// it, the page's module, does not carry the rail ring).
fn report_planned_on(model: &RotorModel, input: &SimulationInput, plan: &RunPlan, budget: &Budget, track: &wheel_polygon_core::track::TrackModel, progress: &mut dyn FnMut(f64)) -> Result<TransientReport, Errors> {
    input.check()?;
    input.check_planned(plan, budget)?;
    let core = input.to_core();
    let r = wheel_rail::simulate_on_track_with_progress(model, &core, track, RUN_RING_SPANS, progress)?;
    let fs = core.speed_m_s / track.sleeper_spacing_m;
    let flexible = FlexibleTrackRun {
        track: track.name.clone(),
        ring_spans: RUN_RING_SPANS,
        rail_modes: r.rail_modes,
        sleeper_passing_hz: fs,
        sleeper_passing_force_n: amplitude_at_hz(&r.normal_force_n[0], r.time_step_s, fs),
        sleeper_passing_2x_force_n: amplitude_at_hz(&r.normal_force_n[0], r.time_step_s, 2.0 * fs),
    };
    // The mode the fit is compared with: with a contact spring of the track file's own
    // (a Hertz contact, say), the wheelset's constant-frequency mode on that contact, one
    // wheelset on this track, rolling at the run's speed (coupled modes); with the model's own
    // spring it is the wheelset's on-track mode, which the coupled solve reproduces.
    let reference = match track.contact_vertical_stiffness_n_m {
        None => None,
        Some(_) => Some(coupled_reference(model, input, track)?),
    };
    report_of(model, input, r, Some(flexible), reference)
}

/// The constant-frequency mode of one wheelset on `track` (its contact spring) rolling at
/// the run's speed: the coupled mode with the largest share of its energy in a wheelset
/// part that is [`CONSTANT_FREQUENCY_MODE`] (the part's mode read back as a key).
fn coupled_reference(model: &RotorModel, input: &SimulationInput, track: &wheel_polygon_core::track::TrackModel) -> Result<ReferenceMode, Errors> {
    let one = wheel_polygon_core::track::TrackModel { wheelsets: 1, ..track.clone() };
    let request = crate::track::CoupledModesInput { speed_kmh: Some(input.speed_kmh), diameter_mm: input.diameter_mm, count: 12, ..crate::track::CoupledModesInput::default() };
    let report = crate::track::coupled_modes(model, &one, &request)?;
    let share = |m: &crate::track::CoupledModeRow| {
        m.parts.iter().filter(|p| wheel_polygon_core::rotor::modal::ModeKey::parse(&p.mode) == Some(CONSTANT_FREQUENCY_MODE)).map(|p| p.energy_fraction).fold(0.0, f64::max)
    };
    report
        .modes
        .iter()
        .filter(|m| share(m) > 0.0)
        .max_by(|a, b| share(a).total_cmp(&share(b)))
        .map(|m| ReferenceMode {
            damped_frequency_hz: m.damped_frequency_hz,
            damping_ratio: m.damping_ratio,
            what: format!("{CONSTANT_FREQUENCY_MODE} of the wheelset on the flexible track through the track file's contact"),
        })
        .ok_or_else(|| Errors::numerical(format!("no coupled mode of the wheelset on this track is named {CONSTANT_FREQUENCY_MODE}: the constant frequency has no mode to be compared with")))
}

/// The mode a run's constant frequency is fitted about and compared with.
struct ReferenceMode {
    damped_frequency_hz: f64,
    damping_ratio: f64,
    what: String,
}

/// The report of a finished run: its named peaks, the constant frequency's fit, the CSV.
fn report_of(model: &RotorModel, input: &SimulationInput, r: wheel_rail::SimulationResult, flexible_track: Option<FlexibleTrackRun>, reference: Option<ReferenceMode>) -> Result<TransientReport, Errors> {
    let s = wheel_polygon_core::spectrum::amplitude_spectrum(&r.vertical_m[0], r.time_step_s)?;
    let f2 = r.rotation_frequency_hz;
    let mut peaks = Vec::new();
    if let Some(p) = wheel_polygon_core::spectrum::peak_between(&s, 0.8 * f2, 1.2 * f2) {
        peaks.push(NamedPeak { frequency_hz: p.frequency_hz, amplitude_m: p.amplitude, kind: PeakKind::Rotation, name: "rotation frequency f2".into() });
    }
    // The constant-frequency mode of the wheelset on its track at this speed and creep law.
    let mode = match reference {
        Some(m) => Some(m),
        None => crate::wheelset::Wheelset::new(model.clone())
            .and_then(|w| w.modes_on_track_with(input.speed_kmh, input.diameter_mm, &input.run.creep, 12, false, true))
            .ok()
            .and_then(|r| r.modes.into_iter().find(|m| m.constant_frequency))
            .map(|m| ReferenceMode { damped_frequency_hz: m.mode.damped_frequency_hz, damping_ratio: m.mode.damping_ratio, what: format!("{CONSTANT_FREQUENCY_MODE} on the track") }),
    };
    let mut constant_frequency = None;
    let (lo, hi, kind, name) = match &mode {
        Some(m) => {
            let f = m.damped_frequency_hz;
            (0.9 * f, 1.1 * f, PeakKind::ConstantFrequency, format!("constant frequency ({}, {f:.2} Hz; fitted to the response)", m.what))
        }
        None => (5.0 * f2, 0.45 / r.time_step_s, PeakKind::HighFrequency, "largest high-frequency peak".to_string()),
    };
    let peak = wheel_polygon_core::spectrum::peak_between(&s, lo, hi);
    if let Some(m) = &mode {
        let fit = wheel_rail::identify_resonance(&input.to_core(), r.wheel_nodes.len(), &r.vertical_m[0], m.damped_frequency_hz, FIT_HALF_BAND_HZ.max(4.0 * m.damping_ratio * m.damped_frequency_hz));
        constant_frequency = Some(ConstantFrequency {
            on_track_mode_hz: m.damped_frequency_hz,
            on_track_damping_ratio: m.damping_ratio,
            response_fit_hz: fit.map(|x| x.frequency_hz),
            response_fit_damping_ratio: fit.map(|x| x.damping_ratio),
            spectrum_peak_hz: peak.as_ref().map(|p| p.frequency_hz),
        });
    }
    if let Some(p) = peak {
        // The constant frequency is the fitted resonance when there is one, not the nearest line.
        let f = constant_frequency.as_ref().and_then(|c| c.response_fit_hz).unwrap_or(p.frequency_hz);
        peaks.push(NamedPeak { frequency_hz: f, amplitude_m: p.amplitude, kind, name });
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
        constant_frequency,
        contact_losses: r.contact_losses.iter().sum(),
        flexible_track,
        csv,
    })
}


#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_run_converts_to_si_and_checks_in_user_units() {
        let s = SimulationInput::default();
        let c = s.to_core();
        assert_eq!((c.speed_m_s, c.diameter_m), (kmh_to_m_s(300.0), 0.92));
        assert!(s.check().is_ok() && wheel_rail::check_input(&c).is_ok());
        let field = |s: SimulationInput| s.check().unwrap_err().0[0].field.clone();
        assert_eq!(field(SimulationInput { speed_kmh: 601.0, ..s.clone() }), "speed_kmh");
        assert_eq!(field(SimulationInput { diameter_mm: 0.92, ..s.clone() }), "diameter_mm");
        assert_eq!(field(s.with(|r| r.time_step_s = 0.0)), "time_step_s");
        // The bounds in km/h and mm pass the core's own check once converted.
        for (v, d) in [(600.0, 300.0), (1.0, 1500.0)] {
            let at = SimulationInput { speed_kmh: v, diameter_mm: d, ..s.clone() };
            assert!(at.check().is_ok() && wheel_rail::check_input(&at.to_core()).is_ok(), "{v} km/h, {d} mm");
        }
        let e = SimulationInput { speed_kmh: 700.0, ..s }.check().unwrap_err();
        assert_eq!(e.0[0].message, "speed must be between 1 and 600 km/h, got 700");
    }

    fn model() -> RotorModel {
        wheel_polygon_core::rotor::wheelset::WheelsetParameters::default().model()
    }

    #[test]
    fn the_estimated_steps_are_the_steps_the_run_takes() {
        let m = model();
        for dt in [2e-5, 3e-5] {
            let s = SimulationInput::default().with(|r| { r.duration_s = 0.01; r.time_step_s = dt; });
            let plan = wheel_rail::plan(&m, s.run.coordinates).unwrap();
            let r = wheel_rail::simulate(&m, &s.to_core()).unwrap();
            // One sample at the start, then one per step.
            assert_eq!(s.steps() as usize + 1, r.vertical_m[0].len(), "{dt} s");
            assert_eq!(plan.coordinates, r.coordinates);
            assert_eq!(plan.wheels, r.vertical_m.len());
        }
    }

    #[test]
    fn a_time_step_must_resolve_the_highest_mode_and_order() {
        let m = model();
        let s = SimulationInput::default();
        let plan = wheel_rail::plan(&m, s.run.coordinates).unwrap();
        assert!(plan.top_mode_hz > 1000.0 && plan.top_mode_hz <= wheel_rail::DEFAULT_MODAL_CUTOFF_HZ, "{plan:?}");
        let dt = wheel_rail::max_time_step_s(plan.top_mode_hz);
        assert!((dt * wheel_rail::STEPS_PER_PERIOD * plan.top_mode_hz - 1.0).abs() < 1e-12);
        assert!(check_time_step(dt, &plan, None).is_ok());
        let e = check_time_step(dt * 1.01, &plan, None).unwrap_err();
        assert_eq!(e.0[0].field, "time_step_s");
        assert!(e.0[0].message.contains("highest mode kept"), "{}", e.0[0].message);
        // Order 60 at f2 = 100 Hz passes at 6 kHz, above the modes: it sets the step.
        let e = check_time_step(dt, &plan, Some((60, 100.0, 10))).unwrap_err();
        assert!(e.0[0].message.contains("order 60") && e.0[0].message.contains("orders up to"), "{}", e.0[0].message);
        assert!(check_time_step(wheel_rail::max_time_step_s(6000.0), &plan, Some((60, 100.0, 10))).is_ok());
        // The default run passes; 1 ms is refused.
        assert!(s.check_planned(&plan, &TRANSIENT_BUDGET).is_ok());
        assert!(s.with(|r| r.time_step_s = 1e-3).check_planned(&plan, &TRANSIENT_BUDGET).is_err());
    }
}
