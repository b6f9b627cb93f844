//! The paper's flexible track: `default-track` and `coupled-modes`, mapped onto
//! [`wheel_polygon_app::track`].

use clap::{Args, ValueEnum};
use wheel_polygon_app::track::{self as report, CoupledModesInput, AROUND_HZ, DEFAULT_COUPLED_MODES, DEFAULT_DIAMETER_MM, DEFAULT_RECEPTANCE_HZ, MAX_COUPLED_MODES, RECEPTANCE_HZ, SPEED_RAD_S};
use wheel_polygon_core::limits::{DIAMETER_MM, SPEED_KMH};
use wheel_polygon_core::track::coupled::Case;
use wheel_polygon_core::track::receptance::MAX_RECEPTANCE_FREQUENCIES;
use wheel_polygon_core::track::{TrackModel, WheelPosition};

use crate::common::{emit, model, print_line, read_limited, with_default, with_path, Failure};
use wheel_polygon_app::files::JsonFile;

pub fn default_track() -> Result<(), Failure> {
    print_line(&TrackModel::default().to_json());
    Ok(())
}

#[derive(Clone, Copy, ValueEnum)]
pub enum CaseArg {
    /// Flexible wheelsets on the flexible track
    Flexible,
    /// Flexible wheelsets, the rails held still
    RigidTrack,
    /// Rigid wheelsets on the flexible track
    RigidWheelset,
}

#[derive(Args)]
pub struct CoupledModes {
    /// The wheelset model file (JSON, SI units; `wheel-polygon default-model` writes one)
    #[arg(value_name = "MODEL.json")]
    model: Option<String>,
    /// The track file (JSON, SI units; `wheel-polygon default-track` writes one) [default: the paper's section 5 track]
    #[arg(long, value_name = "TRACK.json")]
    track: Option<String>,
    /// Which parts are flexible (the paper's Table 3 columns)
    #[arg(long, value_enum, default_value = "flexible")]
    case: CaseArg,
    #[arg(long, value_name = "KMH", allow_hyphen_values = true, help = format!("Rolling at this train speed, km/h ({}), with --diameter-mm: gyroscopic coupling and creep damping", SPEED_KMH.help_range()))]
    speed_kmh: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel diameter, mm ({}) [default: 920]", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    /// Turning at this wheel spin without rolling, rad/s (-2000 to 2000; the paper's Table 3 uses 180)
    #[arg(long, value_name = "RAD_S", allow_hyphen_values = true)]
    speed_rad_s: Option<String>,
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          help = with_default(&format!("Number of modes listed, those nearest --around-hz (1 to {MAX_COUPLED_MODES})"), DEFAULT_COUPLED_MODES))]
    count: Option<String>,
    /// List the modes nearest this frequency, Hz (1 to 5000) [default: the wheelset's constant-frequency mode]
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    around_hz: Option<String>,
    /// Include each mode's shape along the axles and the rails
    #[arg(long)]
    shapes: bool,
    /// Print the four cases of the paper's Table 3 beside the paper's values instead
    #[arg(long)]
    table3: bool,
}

pub fn track(path: Option<&str>) -> Result<TrackModel, Failure> {
    match path {
        None => Ok(TrackModel::default()),
        Some(p) => {
            let bytes = read_limited("--track: ", "track", p, wheel_polygon_core::limits::MAX_MODEL_FILE_BYTES)?;
            report::read_track_file(&bytes).map_err(|e| with_path(p, e))
        }
    }
}

impl CoupledModes {
    pub fn run(&self) -> Result<(), Failure> {
        let model = model("coupled-modes", self.model.as_deref())?;
        let track = track(self.track.as_deref())?;
        if self.table3 {
            if self.speed_kmh.is_some() || self.speed_rad_s.is_some() || self.count.is_some() || self.around_hz.is_some() {
                return Err(Failure::new("--table3 sets its own cases, speeds and modes: leave out --speed-kmh, --speed-rad-s, --count and --around-hz"));
            }
            return emit(&report::table3(&model, &track)?);
        }
        if self.diameter_mm.is_some() && self.speed_kmh.is_none() && self.speed_rad_s.is_some() {
            return Err(Failure::new("--diameter-mm goes with --speed-kmh; --speed-rad-s is the wheel spin itself"));
        }
        let count = match self.count.as_deref() {
            Some(t) => t.trim().parse::<usize>().map_err(|_| {
                Failure(format!("--count: number of modes must be a whole number between 1 and {MAX_COUPLED_MODES}, got '{t}'"))
            })?,
            None => DEFAULT_COUPLED_MODES,
        };
        let input = CoupledModesInput {
            case: match self.case {
                CaseArg::Flexible => Case::Flexible,
                CaseArg::RigidTrack => Case::RigidTrack,
                CaseArg::RigidWheelset => Case::RigidWheelset,
            },
            speed_kmh: self.speed_kmh.as_deref().map(|t| SPEED_KMH.parse("speed-kmh", t)).transpose()?,
            speed_rad_s: self.speed_rad_s.as_deref().map(|t| SPEED_RAD_S.parse("speed-rad-s", t)).transpose()?,
            diameter_mm: self.diameter_mm.as_deref().map(|t| DIAMETER_MM.parse("diameter-mm", t)).transpose()?.unwrap_or(DEFAULT_DIAMETER_MM),
            count,
            around_hz: self.around_hz.as_deref().map(|t| AROUND_HZ.parse("around-hz", t)).transpose()?,
            shapes: self.shapes,
        };
        emit(&report::coupled_modes(&model, &track, &input)?)
    }
}

#[derive(Clone, Copy, ValueEnum)]
pub enum PositionArg {
    /// Halfway between two sleepers
    MidSpan,
    /// Over a sleeper's centre
    OverSleeper,
}

#[derive(Args)]
pub struct TrackReceptance {
    /// The track file (JSON, SI units; `wheel-polygon default-track` writes one) [default: the paper's section 5 track]; undamped pads take a run's 7.5e4 N·s/m
    #[arg(value_name = "TRACK.json")]
    track: Option<String>,
    /// Where on the rail the force acts
    #[arg(long, value_enum, default_value = "mid-span")]
    position: PositionArg,
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true,
          help = with_default(&format!("COUNT frequencies evenly spaced from START to STOP, Hz (each {}; COUNT 1 to {MAX_RECEPTANCE_FREQUENCIES})", RECEPTANCE_HZ.help_range()), DEFAULT_RECEPTANCE_HZ))]
    frequencies_hz: Option<String>,
    /// Write the points as CSV (frequency_hz,receptance_m_per_n,phase_rad) to this file as well
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
}

impl TrackReceptance {
    pub fn run(&self) -> Result<(), Failure> {
        let track = track(self.track.as_deref())?;
        let position = match self.position {
            PositionArg::MidSpan => WheelPosition::MidSpan,
            PositionArg::OverSleeper => WheelPosition::OverSleeper,
        };
        let r = report::receptance(&track, position, self.frequencies_hz.as_deref().unwrap_or(DEFAULT_RECEPTANCE_HZ), "frequencies-hz")?;
        if let Some(path) = &self.csv {
            std::fs::write(path, r.to_csv()).map_err(|e| Failure(format!("--csv: cannot write '{path}': {e}")))?;
        }
        emit(&r)
    }
}
