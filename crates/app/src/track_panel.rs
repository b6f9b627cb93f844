//! The page's "Track" section of the wheelset panel: its form (case, rotation,
//! modes listed), read into a [`CoupledModesInput`] with errors named by the form's
//! keys, and the mode-shape chart's size and geometry. The solve itself is
//! [`crate::track`]'s; the Worker's "coupled" job calls it through the module.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::fields::Field;
use crate::track::{CoupledModesInput, CoupledModesReport, DEFAULT_COUPLED_MODES, MAX_COUPLED_MODES, PAPER_SPIN_RAD_S, SPEED_RAD_S};
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::Limit;
use wheel_polygon_core::track::coupled::Case;

/// The form's keys: the inputs' ids on the page and the `field` of their errors.
pub const FORM_CASE: &str = "track_case";
pub const FORM_ROTATION: &str = "track_rotation";
pub const FORM_SPIN: &str = "track_speed_rad_s";
pub const FORM_COUNT: &str = "track_count";
pub const FORM_KEYS: [&str; 4] = [FORM_CASE, FORM_ROTATION, FORM_SPIN, FORM_COUNT];

/// Modes listed, as a form limit.
pub const COUNT: Limit = Limit { what: "number of modes", unit: "", min: 1.0, max: MAX_COUPLED_MODES as f64, min_inclusive: true };

/// The mode-shape chart's height over its width (two panels: axles above, rails below).
pub const SHAPE_ASPECT: f64 = 0.8;

/// The Track section's fields.
pub fn fields() -> Vec<Field> {
    vec![
        Field::choice(FORM_CASE, "Case", "flexible", &[("flexible", "Flexible wheelset, flexible track"), ("rigid_track", "Flexible wheelset, rigid track"), ("rigid_wheelset", "Rigid wheelset, flexible track")]),
        Field::choice(FORM_ROTATION, "Rotation", "standstill", &[("standstill", "Standstill"), ("spin", "Turning at a wheel spin (not rolling)"), ("speed", "Rolling at the calculator's speed and diameter")]),
        Field::number(FORM_SPIN, "Wheel spin", &SPEED_RAD_S, crate::fields::text(PAPER_SPIN_RAD_S)).hint("used when turning"),
        Field::number(FORM_COUNT, "Modes listed", &COUNT, DEFAULT_COUPLED_MODES.to_string()).integer().unit("modes").hint("nearest the constant frequency"),
    ]
}

/// A form field's name in the core's input, as the form names it.
fn form_key(field: &str) -> String {
    match field {
        "case" => FORM_CASE.into(),
        "speed_rad_s" => FORM_SPIN.into(),
        "count" => FORM_COUNT.into(),
        other => other.into(),
    }
}

/// Reads the form (`form`: its text by key; a key not given takes its default) with
/// the calculator's `speed_kmh` and `diameter_mm` (used when rolling; the diameter
/// sets the wheel radius in every case). Errors name the form's keys, or the
/// calculator's for its speed and diameter.
pub fn read_form(form: &BTreeMap<String, String>, speed_kmh: Option<f64>, diameter_mm: Option<f64>) -> Result<CoupledModesInput, Errors> {
    let get = |k: &str| form.get(k).map(|s| s.trim()).filter(|s| !s.is_empty());
    let mut errors = Vec::new();
    let case = match get(FORM_CASE).unwrap_or("flexible") {
        "flexible" => Case::Flexible,
        "rigid_track" => Case::RigidTrack,
        "rigid_wheelset" => Case::RigidWheelset,
        other => {
            errors.push(Error::new(FORM_CASE, format!("the case must be flexible, rigid_track or rigid_wheelset, got '{}'", wheel_polygon_core::limits::clip(other))));
            Case::Flexible
        }
    };
    let count = match get(FORM_COUNT) {
        None => DEFAULT_COUPLED_MODES,
        Some(t) => COUNT.parse_integer(FORM_COUNT, t).map(|n| n as usize).unwrap_or_else(|e| {
            errors.push(e);
            DEFAULT_COUPLED_MODES
        }),
    };
    let mut input = CoupledModesInput { case, count, shapes: true, ..CoupledModesInput::default() };
    if let Some(d) = diameter_mm {
        input.diameter_mm = d;
    }
    match get(FORM_ROTATION).unwrap_or("standstill") {
        "standstill" => {}
        "spin" => match get(FORM_SPIN) {
            None => errors.push(Error::new(FORM_SPIN, "give the wheel spin in rad/s (or choose another rotation)")),
            Some(t) => match SPEED_RAD_S.parse(FORM_SPIN, t) {
                Ok(w) => input.speed_rad_s = Some(w),
                Err(e) => errors.push(e),
            },
        },
        "speed" => match speed_kmh {
            Some(v) => input.speed_kmh = Some(v),
            None => errors.push(Error::new("speed_kmh", "correct the calculator's train speed above first: the rolling case uses it")),
        },
        other => errors.push(Error::new(FORM_ROTATION, format!("the rotation must be standstill, spin or speed, got '{}'", wheel_polygon_core::limits::clip(other)))),
    }
    if !errors.is_empty() {
        return Err(Errors(errors));
    }
    input.rotation().map_err(|e| Errors(e.0.into_iter().map(|x| Error { field: form_key(&x.field), ..x }).collect()))?;
    Ok(input)
}

/// Where the mode-shape chart puts each shape's values: the wheelset's nodes along
/// its axle and the rails' nodes, wheels and sleepers along the track, m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShapeGeometry {
    pub axle_nodes_m: Vec<f64>,
    pub rail_nodes_m: Vec<f64>,
    pub wheel_positions_m: Vec<f64>,
    pub sleepers_m: Vec<f64>,
}

impl ShapeGeometry {
    pub fn new(axle_nodes_m: Vec<f64>, report: &CoupledModesReport) -> Self {
        Self {
            axle_nodes_m,
            rail_nodes_m: report.rail_nodes_m.clone(),
            wheel_positions_m: report.wheel_positions_m.clone(),
            sleepers_m: report.sleepers_m.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn form(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
        pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
    }

    #[test]
    fn reads_the_form_and_names_its_fields() {
        let i = read_form(&form(&[(FORM_CASE, "rigid_track"), (FORM_ROTATION, "spin"), (FORM_SPIN, "180"), (FORM_COUNT, "8")]), Some(300.0), Some(920.0)).unwrap();
        assert_eq!((i.case, i.speed_rad_s, i.speed_kmh, i.count, i.shapes), (Case::RigidTrack, Some(180.0), None, 8, true));
        let i = read_form(&form(&[(FORM_ROTATION, "speed")]), Some(300.0), Some(880.0)).unwrap();
        assert_eq!((i.speed_kmh, i.diameter_mm), (Some(300.0), 880.0));
        let e = read_form(&form(&[(FORM_ROTATION, "spin"), (FORM_SPIN, "5000"), (FORM_COUNT, "0")]), None, None).unwrap_err();
        let fields: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(fields, [FORM_COUNT, FORM_SPIN]);
        let e = read_form(&form(&[(FORM_ROTATION, "speed")]), None, None).unwrap_err();
        assert_eq!(e.0[0].field, "speed_kmh");
    }
}

/// The receptance form's keys.
pub const FORM_RECEPTANCE_POSITION: &str = "track_receptance_position";
pub const FORM_RECEPTANCE_HZ: &str = "track_receptance_hz";
pub const RECEPTANCE_FORM_KEYS: [&str; 2] = [FORM_RECEPTANCE_POSITION, FORM_RECEPTANCE_HZ];

/// The receptance form's fields: where the force acts and the frequencies.
pub fn receptance_fields() -> Vec<Field> {
    vec![
        Field::choice(FORM_RECEPTANCE_POSITION, "Force at", "mid_span", &[("mid_span", "Mid-span (between sleepers)"), ("over_sleeper", "Over a sleeper")]),
        Field::number(FORM_RECEPTANCE_HZ, "Frequencies", &crate::track::RECEPTANCE_HZ, crate::track::DEFAULT_RECEPTANCE_HZ.into())
            .hint("START:STOP:COUNT")
            .list(),
    ]
}

/// The receptance of `track` for the page's receptance form, errors named by its keys.
pub fn receptance_of_form(track: &wheel_polygon_core::track::TrackModel, form: &BTreeMap<String, String>) -> Result<crate::track::ReceptanceReport, Errors> {
    use wheel_polygon_core::track::WheelPosition;
    let get = |k: &str| form.get(k).map(|s| s.trim()).filter(|s| !s.is_empty());
    let position = match get(FORM_RECEPTANCE_POSITION).unwrap_or("mid_span") {
        "mid_span" => WheelPosition::MidSpan,
        "over_sleeper" => WheelPosition::OverSleeper,
        other => {
            return Err(Error::new(FORM_RECEPTANCE_POSITION, format!("the position must be mid_span or over_sleeper, got '{}'", wheel_polygon_core::limits::clip(other))).into());
        }
    };
    crate::track::receptance(track, position, get(FORM_RECEPTANCE_HZ).unwrap_or(crate::track::DEFAULT_RECEPTANCE_HZ), FORM_RECEPTANCE_HZ)
}

#[cfg(test)]
mod receptance_form_tests {
    use super::*;

    #[test]
    fn the_receptance_form_reads_its_fields_and_names_them_in_errors() {
        let t = wheel_polygon_core::track::TrackModel::default();
        let form = |p: &str, f: &str| BTreeMap::from([(FORM_RECEPTANCE_POSITION.to_string(), p.to_string()), (FORM_RECEPTANCE_HZ.to_string(), f.to_string())]);
        let r = receptance_of_form(&t, &form("over_sleeper", "100:200:3")).unwrap();
        assert_eq!((r.position, r.points.len()), (wheel_polygon_core::track::WheelPosition::OverSleeper, 3));
        assert_eq!(receptance_of_form(&t, &form("", "")).unwrap().points.len(), 300);
        assert_eq!(receptance_of_form(&t, &form("middle", "100:200:3")).unwrap_err().0[0].field, FORM_RECEPTANCE_POSITION);
        for bad in ["200:100:3", "0:100:3", "1:2", "100:200:0", "100,5:200:3x"] {
            assert_eq!(receptance_of_form(&t, &form("mid_span", bad)).unwrap_err().0[0].field, FORM_RECEPTANCE_HZ, "{bad}");
        }
        // A decimal comma is read as everywhere (limits::parse_steps).
        assert_eq!(receptance_of_form(&t, &form("mid_span", "100,5:200:2")).unwrap().points[0].frequency_hz, 100.5);
        let keys: Vec<&str> = receptance_fields().iter().map(|f| f.key).collect();
        assert_eq!(keys, RECEPTANCE_FORM_KEYS);
    }
}
