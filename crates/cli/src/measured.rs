//! Measured wheels: `spectrum` (one wheel's profile file) and `fleet` (a table
//! of wheels), mapped onto [`wheel_polygon_app::measured`] and
//! [`wheel_polygon_app::fleet`].

use clap::Args;
use wheel_polygon_app::calculator::DEFAULT_FREQUENCY_HZ;
use wheel_polygon_app::fleet;
use wheel_polygon_app::measured as profile;
use wheel_polygon_core::limits::{parse_frequency, DIAMETER_MM, SPEED_KMH, TOLERANCE_HZ};

use crate::common::{emit, optional, read_text, to_json, with_default, with_path, Failure};

#[derive(Args)]
pub struct Spectrum {
    /// The measured profile (- for standard input): CSV with a position column angle_deg, angle_rad or arc_mm and deviation columns by name, deviation_um or deviation_mm (further ones are further tracks)
    #[arg(value_name = "PROFILE.csv")]
    profile: Option<String>,
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          help = with_default(&format!("Highest polygon order listed (1 to {})", profile::MAX_ORDER), profile::DEFAULT_MAX_ORDER))]
    max_order: Option<String>,
    #[arg(long, value_name = "MM", allow_hyphen_values = true, help = format!("Wheel diameter, mm ({}): needed for arc_mm positions, and adds wavelengths and bands [default: none]", DIAMETER_MM.help_range()))]
    diameter_mm: Option<String>,
    /// Alarm levels by order band, dB re 1 µm: 'FROM-TO: LEVEL' separated by ';' (e.g. '15-25: 20,5; 1-5: 30') or by ',' [default: none]
    #[arg(long, value_name = "BANDS", allow_hyphen_values = true)]
    alarms: Option<String>,
}

impl Spectrum {
    pub fn run(&self) -> Result<(), Failure> {
        let max_order = match self.max_order.as_deref() {
            Some(t) => t.trim().parse::<u32>().map_err(|_| {
                Failure(format!("--max-order must be a whole number between 1 and {}, got '{t}'", profile::MAX_ORDER))
            })?,
            None => profile::DEFAULT_MAX_ORDER,
        };
        if !(1..=profile::MAX_ORDER).contains(&max_order) {
            return Err(Failure(format!("--max-order must be between 1 and {}, got {max_order}", profile::MAX_ORDER)));
        }
        let diameter = match self.diameter_mm.as_deref() {
            Some(t) => Some(DIAMETER_MM.parse("diameter-mm", t)?),
            None => None,
        };
        let alarms = match self.alarms.as_deref() {
            Some(a) => {
                let alarms = profile::parse_alarms(a)?;
                profile::check_alarms(&alarms, max_order, "--max-order")?;
                Some(alarms)
            }
            None => None,
        };
        let (path, bytes) = read_text("spectrum", "profile", self.profile.as_deref())?;
        let measured = profile::parse_csv(&bytes, diameter).map_err(|e| with_path(&path, e))?;
        // The coverage of the file's positions is the file's problem: named by its path, not an option.
        let report = profile::spectrum(&measured, max_order, diameter)
            .map_err(|e| if e.0.iter().all(|x| x.field == "profile") { with_path(&path, e) } else { e.into() })?;
        let mut out = to_json(&report)?;
        // The resampled profiles (720 points a track) stay out of the command line's answer.
        if let Some(tracks) = out.get_mut("tracks").and_then(|t| t.as_array_mut()) {
            for t in tracks {
                if let Some(obj) = t.as_object_mut() {
                    obj.remove("profile_um");
                }
            }
        }
        if let Some(alarms) = alarms {
            out["alarms"] = serde_json::to_value(&alarms).unwrap_or_default();
            out["exceedances"] = serde_json::to_value(profile::exceedances(&report.orders, &alarms)).unwrap_or_default();
        }
        emit(&out)
    }
}

#[derive(Args)]
pub struct Fleet {
    /// The fleet table (- for standard input): CSV with the columns wheel_id,diameter_mm,speed_kmh[,measured_order,measured_level_db]
    #[arg(value_name = "FLEET.csv")]
    fleet: Option<String>,
    #[arg(long, value_name = "HZ", allow_hyphen_values = true,
          help = with_default(&format!("Constant frequency f1, Hz ({})", wheel_polygon_core::limits::FREQUENCY_HZ.help_range()), DEFAULT_FREQUENCY_HZ))]
    frequency_hz: Option<String>,
    #[arg(long, value_name = "HZ", allow_hyphen_values = true,
          help = with_default(&format!("Half-width of the band around f1 each wheel's status (on, near, clear) is judged against, Hz ({})", TOLERANCE_HZ.help_range()), fleet::DEFAULT_TOLERANCE_HZ))]
    tolerance_hz: Option<String>,
    #[arg(long, value_name = "FROM:TO:COUNT", allow_hyphen_values = true,
          help = format!("Candidate cruise speeds for the speed advice, km/h (each {}): COUNT (1 to {}) evenly spaced from FROM up to TO, e.g. 200:350:31, or one speed; adds speed_advice to the output [default: none]", SPEED_KMH.help_range(), fleet::MAX_ADVICE_SPEEDS))]
    speeds_kmh: Option<String>,
}

impl Fleet {
    pub fn run(&self) -> Result<(), Failure> {
        let (path, bytes) = read_text("fleet", "fleet", self.fleet.as_deref())?;
        // One f1, read by the list rule of every f1 option (`580,300` is two, refused).
        let f = match self.frequency_hz.as_deref() {
            Some(t) => parse_frequency("frequency-hz", t)?,
            None => DEFAULT_FREQUENCY_HZ,
        };
        let tol = optional("tolerance-hz", &TOLERANCE_HZ, self.tolerance_hz.as_deref(), fleet::DEFAULT_TOLERANCE_HZ)?;
        // The options before the file is parsed: a bad grid is answered without reading 100,000 wheels.
        let grid = self.speeds_kmh.as_deref().map(fleet::SpeedGrid::parse).transpose()?;
        let wheels = fleet::parse_csv(&bytes).map_err(|e| with_path(&path, e))?;
        let report = fleet::fleet_at(&wheels, f, tol)?;
        let Some(grid) = grid else { return emit(&report) };
        // The report's fields in their order, then the advice.
        #[derive(serde::Serialize)]
        struct Out<'a> {
            #[serde(flatten)]
            report: &'a fleet::FleetReport,
            speed_advice: fleet::SpeedAdvice,
        }
        emit(&Out { report: &report, speed_advice: fleet::speed_advice(&wheels, f, tol, grid)? })
    }
}
