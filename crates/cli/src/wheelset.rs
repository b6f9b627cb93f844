//! The wheelset as a rotor: `default-model`, `modes`, `campbell` and
//! `calibrate`, mapped onto [`wheel_polygon_app::wheelset`] (and the core's
//! calibration, which the application layer has no wrapper for).

use clap::Args;
use wheel_polygon_app::wheelset::{self as report, MAX_MODES, SPEED_RPM};
use wheel_polygon_core::limits::{DIAMETER_MM, FREQUENCY_HZ, SPEED_KMH};
use wheel_polygon_core::rotor::modal::MAX_CAMPBELL_SPEEDS;
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;

use crate::common::{emit, model, print_line, required, with_default, Failure};
use wheel_polygon_app::files::JsonFile;

/// Modes listed when `--count` is not given.
const DEFAULT_COUNT: usize = 10;
/// The mode `calibrate` tunes when `--mode` is not given.
const DEFAULT_CALIBRATION_MODE: &str = "vertical bending 3";

fn count_help() -> String {
    with_default(&format!("Number of modes listed, lowest first (1 to {MAX_MODES})"), DEFAULT_COUNT)
}

/// `--count`, a whole number the application layer checks.
fn count(text: Option<&str>) -> Result<usize, Failure> {
    match text {
        Some(t) => t.trim().parse::<usize>().map_err(|_| {
            Failure(format!("--count: number of modes must be a whole number between 1 and {MAX_MODES}, got '{t}'"))
        }),
        None => Ok(DEFAULT_COUNT),
    }
}

pub fn default_model() -> Result<(), Failure> {
    print_line(&WheelsetParameters::default().model().to_json());
    Ok(())
}

#[derive(Args)]
pub struct Modes {
    /// The wheelset model file (JSON, SI units; `wheel-polygon default-model` writes one)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    /// Spin speed, rpm (-100000 to 100000) [default: standstill]
    #[arg(long, value_name = "RPM", allow_hyphen_values = true)]
    speed_rpm: Option<String>,
    #[arg(long, value_name = "KMH", allow_hyphen_values = true, help = format!("Spin from the train speed, km/h ({}), with --diameter-mm; instead of --speed-rpm", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel diameter for --speed-kmh, mm ({})", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    #[arg(long, value_name = "N", allow_hyphen_values = true, help = count_help())]
    count: Option<String>,
    /// Include each mode's shape (displacements at the nodes)
    #[arg(long)]
    shapes: bool,
}

impl Modes {
    /// The train speed (km/h) and diameter (mm) of --speed-kmh with --diameter-mm, if given.
    fn train(&self) -> Result<Option<(f64, f64)>, Failure> {
        match (self.speed_rpm.as_deref(), self.speed_kmh.as_deref()) {
            (None, Some(t)) => {
                let v = SPEED_KMH.parse("speed-kmh", t)?;
                let d = required("modes", "diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref())?;
                Ok(Some((v, d)))
            }
            _ => Ok(None),
        }
    }

    /// Spin speed (rad/s) from --speed-rpm, or --speed-kmh with --diameter-mm; standstill if neither.
    fn spin(&self) -> Result<f64, Failure> {
        if self.diameter_mm.is_some() && self.speed_kmh.is_none() {
            // A value that would be ignored is refused, not dropped.
            return Err(Failure::new(
                "--diameter-mm goes with --speed-kmh (it turns the train speed into the spin speed); without --speed-kmh it is not used",
            ));
        }
        match (self.speed_rpm.as_deref(), self.speed_kmh.as_deref()) {
            (Some(_), Some(_)) => Err(Failure::new("give --speed-rpm or --speed-kmh with --diameter-mm, not both")),
            (Some(t), None) => Ok(SPEED_RPM.parse("speed-rpm", t)? * std::f64::consts::PI / 30.0),
            (None, Some(t)) => {
                let v = SPEED_KMH.parse("speed-kmh", t)?;
                let d = required("modes", "diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref())?;
                Ok(report::spin_from_train(v, d)?)
            }
            (None, None) => Ok(0.0),
        }
    }

    pub fn run(&self) -> Result<(), Failure> {
        let model = model("modes", self.model.as_deref())?;
        let w = self.spin()?;
        let n = count(self.count.as_deref())?;
        // A train speed puts the wheelset on its track (contact springs and creep damping);
        // a spin speed (or none) is the free rotor.
        match self.train()? {
            Some((v, d)) => emit(&report::modes_on_track(&model, v, d, n, self.shapes, true)?),
            None => emit(&report::modes(&model, w, n, self.shapes, true)?),
        }
    }
}

#[derive(Args)]
pub struct Campbell {
    /// The wheelset model file (JSON, SI units)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true,
          help = format!("Spin speeds, rpm: COUNT evenly spaced from START to STOP (COUNT 2 to {MAX_CAMPBELL_SPEEDS})"))]
    speeds_rpm: Option<String>,
    /// Train speeds, km/h, START:STOP:COUNT, with --diameter-mm; instead of --speeds-rpm
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    speeds_kmh: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel diameter for --speeds-kmh, mm ({})", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    #[arg(long, value_name = "N", allow_hyphen_values = true, help = count_help())]
    count: Option<String>,
}

impl Campbell {
    pub fn run(&self) -> Result<(), Failure> {
        let model = model("campbell", self.model.as_deref())?;
        let max = MAX_CAMPBELL_SPEEDS;
        if self.diameter_mm.is_some() && self.speeds_kmh.is_none() {
            return Err(Failure::new(
                "--diameter-mm goes with --speeds-kmh (it turns the train speeds into spin speeds); without --speeds-kmh it is not used",
            ));
        }
        let n = count(self.count.as_deref())?;
        let speeds_rpm = match (self.speeds_rpm.as_deref(), self.speeds_kmh.as_deref()) {
            (Some(t), None) => report::parse_sweep("speeds-rpm", t, &SPEED_RPM, max)?,
            (None, Some(t)) => {
                // Train speeds: the wheelset on its track, the creep damping of each speed.
                let d = required("campbell", "diameter-mm", &DIAMETER_MM, self.diameter_mm.as_deref())?;
                let kmh = report::parse_sweep("speeds-kmh", t, &SPEED_KMH, max)?;
                return emit(&report::campbell_on_track(&model, &kmh, d, n)?);
            }
            _ => {
                return Err(Failure::new(
                    "give --speeds-rpm START:STOP:COUNT, or --speeds-kmh START:STOP:COUNT with --diameter-mm",
                ))
            }
        };
        emit(&report::campbell(&model, &speeds_rpm, n)?)
    }
}

#[derive(Args)]
pub struct Calibrate {
    /// The wheelset model file (JSON, SI units)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    /// The model-file value(s) to tune, as JSON pointers, comma-separated; all are set to one value (e.g. /disks/0/mass_kg,/disks/1/mass_kg) [required]
    #[arg(long, value_name = "POINTER[,POINTER...]", allow_hyphen_values = true)]
    parameter: Option<String>,
    /// Interval searched for the tuned value, in the model file's SI unit, LOW:HIGH [required]
    #[arg(long, value_name = "LOW:HIGH", allow_hyphen_values = true)]
    range: Option<String>,
    #[arg(long, value_name = "LABEL", allow_hyphen_values = true,
          help = with_default("The mode tuned, by its label (as `modes` names it)", format!("'{DEFAULT_CALIBRATION_MODE}'")))]
    mode: Option<String>,
    /// The measured frequency the mode should have at standstill (or rolling, with --on-track-kmh), Hz (above 0, at most 5000); or give --target
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    target_hz: Option<String>,
    /// The constant frequency's named target instead of --target-hz: paper-modal (581.6 Hz at standstill, the paper's beam model) or paper-transient (579.56 Hz rolling at 300 km/h, which the paper's Figure 7 speeds follow); tunes the constant-frequency mode
    #[arg(long, value_name = "paper-modal|paper-transient", allow_hyphen_values = true)]
    target: Option<String>,
    /// With --target-hz: the frequency is the mode's rolling on the track at this speed, km/h (920 mm wheels, the paper's creep law), as service measurements give it
    #[arg(long, value_name = "KMH", allow_hyphen_values = true)]
    on_track_kmh: Option<String>,
}

impl Calibrate {
    pub fn run(&self) -> Result<(), Failure> {
        let model = model("calibrate", self.model.as_deref())?;
        let pointers: Vec<String> = self
            .parameter
            .as_deref()
            .ok_or_else(|| {
                Failure::new("--parameter is missing: name the value to tune as a JSON pointer, e.g. /disks/0/mass_kg")
            })?
            .split(',')
            .map(|p| p.trim().to_string())
            .collect();
        let range = self.range.as_deref().ok_or_else(|| Failure::new("--range is missing: give LOW:HIGH for the tuned value"))?;
        let (lo, hi) = range
            .split_once(':')
            .and_then(|(a, b)| Some((wheel_polygon_core::limits::parse_number(a)?, wheel_polygon_core::limits::parse_number(b)?)))
            .ok_or_else(|| Failure(format!("--range must be LOW:HIGH, got '{range}'")))?;
        use wheel_polygon_app::files::{calibrate_to, F1Target};
        let on_track = self.on_track_kmh.as_deref().map(|t| wheel_polygon_core::limits::SPEED_KMH.parse("on-track-kmh", t)).transpose()?;
        let named = match self.target.as_deref() {
            None => None,
            Some("paper-modal") => Some(F1Target::PaperModal),
            Some("paper-transient") => Some(F1Target::PaperTransient),
            Some(other) => return Err(Failure(format!("--target must be 'paper-modal' or 'paper-transient' (or give --target-hz), got '{}'", wheel_polygon_core::limits::clip(other)))),
        };
        if named.is_some() && (self.target_hz.is_some() || on_track.is_some() || self.mode.is_some()) {
            return Err(Failure::new("--target names the constant frequency and where it holds: leave out --target-hz, --on-track-kmh and --mode"));
        }
        if let Some(t) = named {
            return emit(&calibrate_to(&model, &pointers, t, lo, hi)?);
        }
        let target = required("calibrate", "target-hz", &FREQUENCY_HZ, self.target_hz.as_deref())?;
        if let Some(v) = on_track {
            if self.mode.is_some() {
                return Err(Failure::new("--on-track-kmh tunes the constant-frequency mode: leave out --mode"));
            }
            return emit(&calibrate_to(&model, &pointers, F1Target::Measured { frequency_hz: target, on_track_kmh: Some(v) }, lo, hi)?);
        }
        let label = self.mode.as_deref().unwrap_or(DEFAULT_CALIBRATION_MODE);
        emit(&wheel_polygon_app::files::calibrate(&model, &pointers, label, target, lo, hi)?)
    }
}
