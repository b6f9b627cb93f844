//! The wheelset on the paper's flexible track (section 5): the coupled modes of one
//! case, and the four cases of the paper's Table 3 beside the paper's values. The
//! command line's `default-track` and `coupled-modes`, the module's
//! `coupled_modes` and the Worker's "coupled" job all come here.

use serde::{Deserialize, Serialize};

use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{Limit, DIAMETER_MM, SPEED_KMH};
use wheel_polygon_core::rotor::RotorModel;
use wheel_polygon_core::track::coupled::{Case, Coupled, CoupledShape, ModePart, Rotation};
use wheel_polygon_core::track::receptance::{vertical_receptance, ReceptancePoint, MAX_RECEPTANCE_FREQUENCIES, RECEPTANCE_LENGTH_M};
use wheel_polygon_core::track::{TrackModel, WheelPosition, RUN_FASTENER_DAMPING_N_S_M};
use wheel_polygon_core::units::{kmh_to_m_s, mm_to_m};
use crate::files::JsonFile;

/// Wheel spin given directly, rad/s (the paper's Table 3 turns its wheelset at 180 rad/s).
pub const SPEED_RAD_S: Limit = Limit { what: "wheel spin", unit: "rad/s", min: -2000.0, max: 2000.0, min_inclusive: true };
/// The frequency the listed modes are nearest, Hz.
pub const AROUND_HZ: Limit = Limit { what: "frequency to list the modes around", unit: "Hz", min: 1.0, max: 5000.0, min_inclusive: true };
/// Modes one request may list.
pub const MAX_COUPLED_MODES: usize = 60;
/// Modes listed when not told.
pub const DEFAULT_COUPLED_MODES: usize = 20;
/// The paper's wheel diameter, mm (Table 2).
pub const DEFAULT_DIAMETER_MM: f64 = 920.0;
/// The paper's rotating case, rad/s (Table 3, Figure 9).
pub const PAPER_SPIN_RAD_S: f64 = 180.0;

/// The paper's Table 3, Hz: rigid wheelset on the flexible track; flexible wheelset
/// on a rigid track; both flexible; both flexible, turning at 180 rad/s.
pub const PAPER_TABLE3_HZ: [[f64; 8]; 4] = [
    [519.4, 559.49, 574.77, 593.11, 605.9, 608.93, 622.27, 648.97],
    [567.16, 567.19, 577.74, 578.03, 585.43, 585.45, 748.22, 769.92],
    [565.42, 580.73, 583.07, 584.48, 585.47, 586.78, 591.33, 621.8],
    [565.42, 580.56, 582.93, 584.33, 585.7, 587.0, 591.36, 621.81],
];

/// One request for coupled modes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoupledModesInput {
    #[serde(default)]
    pub case: Case,
    /// Rolling at this train speed (with `diameter_mm`): gyroscopic coupling and the
    /// creep damping of the contact.
    #[serde(default)]
    pub speed_kmh: Option<f64>,
    /// Turning at this spin without rolling (the paper's rotating modal analysis).
    #[serde(default)]
    pub speed_rad_s: Option<f64>,
    #[serde(default = "default_diameter")]
    pub diameter_mm: f64,
    #[serde(default = "default_count")]
    pub count: usize,
    /// List the modes nearest this frequency; none: the wheelset's constant frequency.
    #[serde(default)]
    pub around_hz: Option<f64>,
    /// Include each mode's shape along the axles and the rails.
    #[serde(default)]
    pub shapes: bool,
}

fn default_diameter() -> f64 {
    DEFAULT_DIAMETER_MM
}
fn default_count() -> usize {
    DEFAULT_COUPLED_MODES
}

impl Default for CoupledModesInput {
    fn default() -> Self {
        Self { case: Case::Flexible, speed_kmh: None, speed_rad_s: None, diameter_mm: DEFAULT_DIAMETER_MM, count: DEFAULT_COUPLED_MODES, around_hz: None, shapes: false }
    }
}

/// One row of the coupled mode table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoupledModeRow {
    pub frequency_hz: f64,
    pub damped_frequency_hz: f64,
    pub damping_ratio: f64,
    pub wheelset_energy_fraction: f64,
    pub track_energy_fraction: f64,
    pub label: String,
    pub parts: Vec<ModePart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<CoupledShape>,
}

/// The coupled modes of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoupledModesReport {
    pub case: Case,
    /// What the wheels do, in words ("standstill", "turning at 180 rad/s, not rolling" …).
    pub rotation: String,
    pub spin_rad_s: f64,
    pub contact_damping_n_s_per_m: f64,
    pub around_hz: f64,
    pub wheelsets: u32,
    pub wheel_positions_m: Vec<f64>,
    pub sleepers_m: Vec<f64>,
    pub rail_nodes_m: Vec<f64>,
    pub rail_modes_kept: usize,
    pub coordinates: usize,
    pub modes: Vec<CoupledModeRow>,
    /// The most coupled mode, the one the page shows first: the index in `modes` of the
    /// mode whose smaller energy share (wheelsets or track) is the largest (the first of
    /// equals).
    pub most_coupled: usize,
    /// What the model is and is not (docs/track.md).
    pub basis: String,
}

fn bad(field: &str, m: String) -> Errors {
    Error::new(field, m).into()
}

impl CoupledModesInput {
    /// Checks the fields and gives the rotation they ask for.
    pub fn rotation(&self) -> Result<(Rotation, String), Errors> {
        DIAMETER_MM.check("diameter_mm", self.diameter_mm)?;
        if !(1..=MAX_COUPLED_MODES).contains(&self.count) {
            return Err(bad("count", format!("number of modes must be between 1 and {MAX_COUPLED_MODES}, got {}", self.count)));
        }
        if let Some(f) = self.around_hz {
            AROUND_HZ.check("around_hz", f)?;
        }
        match (self.speed_kmh, self.speed_rad_s) {
            (Some(_), Some(_)) => Err(bad("speed_rad_s", "give a train speed (km/h, with the diameter) or a wheel spin (rad/s), not both".into())),
            (Some(v), None) => {
                SPEED_KMH.check("speed_kmh", v)?;
                let v_m_s = kmh_to_m_s(v);
                let spin = wheel_polygon_core::critical::angular_velocity_rad_s(v_m_s, mm_to_m(self.diameter_mm));
                let creep = crate::wheelset::track_creep_law();
                let c = wheel_polygon_core::wheel_rail::contact_damping_n_s_per_m(&creep, v_m_s);
                Ok((Rotation { spin_rad_s: spin, contact_damping_n_s_per_m: c }, format!("rolling at {v} km/h on {} mm wheels: spin {spin:.1} rad/s and the creep damping {c:.3e} N·s/m of each wheel's contact", self.diameter_mm)))
            }
            (None, Some(w)) => {
                SPEED_RAD_S.check("speed_rad_s", w)?;
                Ok((Rotation { spin_rad_s: w, contact_damping_n_s_per_m: 0.0 }, format!("turning at {w} rad/s without rolling (gyroscopic coupling only, as the paper's rotating case)")))
            }
            (None, None) => Ok((Rotation { spin_rad_s: 0.0, contact_damping_n_s_per_m: 0.0 }, "standstill".into())),
        }
    }
}

/// The coupled system of `model` on `track` for a case (assembled once: the
/// Table 3 comparison reuses one per case).
pub fn coupled_system(model: &RotorModel, track: &TrackModel, case: Case, diameter_mm: f64) -> Result<Coupled, Errors> {
    DIAMETER_MM.check("diameter_mm", diameter_mm)?;
    Coupled::new(model, track, case, 0.5 * mm_to_m(diameter_mm))
}

/// The wheelset's constant-frequency mode (on its track springs), Hz.
fn constant_frequency_hz(model: &RotorModel) -> Result<f64, Errors> {
    crate::wheelset::Wheelset::new(model.clone())?.constant_frequency_hz()
}

/// The coupled modes of `input.case`.
pub fn coupled_modes(model: &RotorModel, track: &TrackModel, input: &CoupledModesInput) -> Result<CoupledModesReport, Errors> {
    let (rotation, words) = input.rotation()?;
    let around = match input.around_hz {
        Some(f) => f,
        None => constant_frequency_hz(model)?,
    };
    let c = coupled_system(model, track, input.case, input.diameter_mm)?;
    let modes = c.modes(&rotation, around, input.count)?;
    let share = |m: &wheel_polygon_core::track::coupled::CoupledMode| m.wheelset_energy_fraction.min(m.track_energy_fraction);
    let most_coupled = (1..modes.len()).fold(0, |best, i| if share(&modes[i]) > share(&modes[best]) { i } else { best });
    Ok(CoupledModesReport {
        case: input.case,
        rotation: words,
        spin_rad_s: rotation.spin_rad_s,
        contact_damping_n_s_per_m: rotation.contact_damping_n_s_per_m,
        around_hz: around,
        wheelsets: track.wheelsets,
        wheel_positions_m: track.wheel_positions_m(),
        sleepers_m: track.sleepers(),
        rail_nodes_m: c.rail_nodes_m().to_vec(),
        rail_modes_kept: c.rail_modes_kept(),
        coordinates: c.coordinates(),
        modes: modes
            .into_iter()
            .map(|m| CoupledModeRow {
                frequency_hz: m.frequency_hz,
                damped_frequency_hz: m.damped_frequency_hz,
                damping_ratio: m.damping_ratio,
                wheelset_energy_fraction: m.wheelset_energy_fraction,
                track_energy_fraction: m.track_energy_fraction,
                label: m.label,
                parts: m.parts,
                shape: input.shapes.then_some(m.shape),
            })
            .collect(),
        most_coupled,
        basis: BASIS.into(),
    })
}

/// What the coupled model is, for reports (docs/track.md has the whole account).
pub const BASIS: &str = "Beam model of the paper's section 5 (docs/track.md): each rail a Timoshenko beam bending vertically and laterally with St Venant twist, on fasteners of finite width over rigid sleepers; the wheelsets' rotor models stand on the rails through their own track springs as vertical contact springs. The paper's model is a solid finite-element model: its rail twists with warping and its wheel webs bend, which a beam model leaves out.";

/// One column of the Table 3 comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table3Column {
    /// "rigid wheelset, flexible track" …
    pub case: String,
    pub paper_hz: Vec<f64>,
    /// The product's modes nearest the paper's 580 Hz band, as many as the paper lists, ascending.
    pub product_hz: Vec<f64>,
    pub product_labels: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table3Report {
    pub columns: Vec<Table3Column>,
    /// Modes of each product column between 565 and 592 Hz (the paper's band of coupled modes).
    pub modes_565_to_592_hz: Vec<usize>,
    pub spin_rad_s: f64,
    pub basis: String,
}

/// The centre of the paper's Table 3 listing, Hz: the constant frequency it seeks.
pub const TABLE3_CENTRE_HZ: f64 = 580.0;

/// The four cases of the paper's Table 3 on `track`, each with the eight modes
/// nearest 580 Hz, beside the paper's columns.
pub fn table3(model: &RotorModel, track: &TrackModel) -> Result<Table3Report, Errors> {
    let cases = [
        ("rigid wheelset, flexible track", Case::RigidWheelset, 0.0),
        ("flexible wheelset, rigid track", Case::RigidTrack, 0.0),
        ("flexible wheelset, flexible track", Case::Flexible, 0.0),
        ("flexible wheelset, flexible track, turning at 180 rad/s", Case::Flexible, PAPER_SPIN_RAD_S),
    ];
    let mut columns = Vec::new();
    let mut band = Vec::new();
    let mut flexible: Option<Coupled> = None;
    for (k, (name, case, spin)) in cases.iter().enumerate() {
        let sys = match (case, flexible.take()) {
            (Case::Flexible, Some(s)) => s,
            _ => coupled_system(model, track, *case, DEFAULT_DIAMETER_MM)?,
        };
        let modes = sys.modes(&Rotation { spin_rad_s: *spin, contact_damping_n_s_per_m: 0.0 }, TABLE3_CENTRE_HZ, PAPER_TABLE3_HZ[k].len())?;
        band.push(modes.iter().filter(|m| (565.0..=592.0).contains(&m.frequency_hz)).count());
        columns.push(Table3Column {
            case: name.to_string(),
            paper_hz: PAPER_TABLE3_HZ[k].to_vec(),
            product_hz: modes.iter().map(|m| m.frequency_hz).collect(),
            product_labels: modes.iter().map(|m| m.label.clone()).collect(),
        });
        if *case == Case::Flexible {
            flexible = Some(sys);
        }
    }
    Ok(Table3Report { columns, modes_565_to_592_hz: band, spin_rad_s: PAPER_SPIN_RAD_S, basis: BASIS.into() })
}

/// Reads a track file (JSON), naming what is wrong.
pub fn read_track_file(bytes: &[u8]) -> Result<TrackModel, Errors> {
    let text = std::str::from_utf8(bytes).map_err(|_| bad("track", "the track file is not UTF-8 text".into()))?;
    TrackModel::from_json(text)
}

/// A receptance's frequencies, Hz (each of START:STOP:COUNT).
pub const RECEPTANCE_HZ: Limit = Limit { what: "frequency", unit: "Hz", min: 1.0, max: 5000.0, min_inclusive: true };
/// The frequencies of a receptance when none are given: 20 Hz to 3 kHz, 300 points.
pub const DEFAULT_RECEPTANCE_HZ: &str = "20:3000:300";

/// One local maximum of the receptance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReceptancePeak {
    pub frequency_hz: f64,
    pub receptance_m_per_n: f64,
}

/// The track's vertical point receptance, as `track-receptance` prints it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReceptanceReport {
    pub track: String,
    pub position: WheelPosition,
    /// The length of free-ended rail solved, m.
    pub rail_length_m: f64,
    /// The pads' vertical damping the receptance used, N·s/m per fastener.
    pub pad_damping_n_s_m: f64,
    /// What was taken beyond the track file, if anything (undamped pads get a run's damping).
    pub note: String,
    pub points: Vec<ReceptancePoint>,
    /// The local maxima of |w/F| among the points, largest first (at most 5): the rail
    /// bouncing on its pads, and at mid-span the pinned–pinned resonance.
    pub peaks: Vec<ReceptancePeak>,
    pub basis: String,
}

/// What a receptance report rests on.
pub const RECEPTANCE_BASIS: &str = "The rail head's vertical displacement per unit vertical force (|w/F| and its phase behind the force), the force harmonic in time at a fixed point: the track file's rail (a Timoshenko beam) on its discrete damped fasteners over rigid sleepers, 30 m of rail with free ends so that waves die out before they return (docs/track.md, \"Receptance\"). Only the rail's vertical plane is solved (it does not couple with the lateral and twist motion).";

/// The vertical receptance of `track` at `position` over the frequencies typed as
/// START:STOP:COUNT in Hz ([`wheel_polygon_core::limits::parse_steps`], field `field`).
pub fn receptance(track: &TrackModel, position: WheelPosition, frequencies: &str, field: &str) -> Result<ReceptanceReport, Errors> {
    let f = wheel_polygon_core::limits::parse_steps(field, frequencies, &RECEPTANCE_HZ, (1, MAX_RECEPTANCE_FREQUENCIES), DEFAULT_RECEPTANCE_HZ, "frequencies")?;
    // Undamped pads (the paper's modal track) would leave 30 m of rail ringing at its own
    // modes: they take the damping a wheel–track run gives them, and the report says so.
    let (track, note) = if track.fastener.vertical_damping_n_s_m > 0.0 {
        (track.clone(), String::new())
    } else {
        let mut t = track.clone();
        t.fastener.vertical_damping_n_s_m = RUN_FASTENER_DAMPING_N_S_M;
        (t, format!("The track file's pads are undamped; the receptance takes {RUN_FASTENER_DAMPING_N_S_M:e} N·s/m per fastener, as a wheel–track run does (Zhai, Wang & Lin 2004)."))
    };
    let track = &track;
    let points = vertical_receptance(track, position, &f)?;
    let r: Vec<f64> = points.iter().map(|p| p.receptance_m_per_n).collect();
    let mut peaks: Vec<ReceptancePeak> = (1..r.len().saturating_sub(1))
        .filter(|&i| r[i] > r[i - 1] && r[i] >= r[i + 1])
        .map(|i| ReceptancePeak { frequency_hz: points[i].frequency_hz, receptance_m_per_n: r[i] })
        .collect();
    wheel_polygon_core::sorting::sort_by(&mut peaks, |a, b| b.receptance_m_per_n.total_cmp(&a.receptance_m_per_n));
    peaks.truncate(5);
    Ok(ReceptanceReport { track: track.name.clone(), position, rail_length_m: RECEPTANCE_LENGTH_M, pad_damping_n_s_m: track.fastener.vertical_damping_n_s_m, note, points, peaks, basis: RECEPTANCE_BASIS.into() })
}

impl ReceptanceReport {
    /// The points as CSV: `frequency_hz,receptance_m_per_n,phase_rad`.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("frequency_hz,receptance_m_per_n,phase_rad\n");
        for p in &self.points {
            s.push_str(&format!("{},{:e},{}\n", p.frequency_hz, p.receptance_m_per_n, p.phase_rad));
        }
        s
    }
}

#[cfg(test)]
mod receptance_tests {
    use super::*;

    #[test]
    fn the_report_lists_the_local_maxima_largest_first_and_its_csv_holds_every_point() {
        // Undamped pads take a run's damping (and say so); a damped track is taken as it is.
        let r = receptance(&TrackModel::default(), WheelPosition::MidSpan, "20:3000:300", "f").unwrap();
        assert_eq!(r.pad_damping_n_s_m, RUN_FASTENER_DAMPING_N_S_M);
        assert!(r.note.contains("undamped"));
        let damped = receptance(&TrackModel::for_runs(), WheelPosition::MidSpan, "20:3000:300", "f").unwrap();
        assert_eq!((damped.note.as_str(), damped.points.clone()), ("", r.points.clone()));
        // Every listed peak is a point larger than both its neighbours, largest first, and
        // no other point is (at most five listed).
        let p = &r.points;
        let maxima: Vec<usize> = (1..p.len() - 1).filter(|&i| p[i].receptance_m_per_n > p[i - 1].receptance_m_per_n && p[i].receptance_m_per_n >= p[i + 1].receptance_m_per_n).collect();
        assert!(!maxima.is_empty() && maxima.len() <= 5, "{maxima:?}");
        assert_eq!(r.peaks.len(), maxima.len());
        for k in &r.peaks {
            let i = p.iter().position(|x| x.frequency_hz == k.frequency_hz).unwrap();
            assert!(maxima.contains(&i) && p[i].receptance_m_per_n == k.receptance_m_per_n, "{k:?}");
        }
        assert!(r.peaks.windows(2).all(|w| w[0].receptance_m_per_n >= w[1].receptance_m_per_n));
        // The pinned–pinned resonance is the largest (docs/track.md: 1,061.5 Hz on a fine grid).
        assert!((1040.0..1080.0).contains(&r.peaks[0].frequency_hz), "{:?}", r.peaks[0]);
        // The first and last points are never peaks, even when they are the largest.
        let falling = receptance(&TrackModel::default(), WheelPosition::MidSpan, "20:500:20", "f").unwrap();
        assert!(falling.peaks.is_empty(), "{:?}", falling.peaks);
        let csv = r.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "frequency_hz,receptance_m_per_n,phase_rad");
        assert_eq!(lines.len(), p.len() + 1);
        let cells: Vec<f64> = lines[1].split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells, vec![p[0].frequency_hz, cells[1], p[0].phase_rad]);
        assert!((cells[1] - p[0].receptance_m_per_n).abs() < 1e-6 * p[0].receptance_m_per_n);
    }
}
