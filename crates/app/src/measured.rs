//! Measured out-of-roundness: a wheel's radial deviation around its
//! circumference (../shared/reference/domain.md, "Measured out-of-roundness").
//!
//! Read a CSV of `angle_deg,deviation_um` (or `arc_mm,deviation_um` with the
//! diameter given), one or more revolutions, rows in any order, extra columns as
//! further measuring tracks. Per order n the Fourier coefficient c_n of each
//! revolution, c_n = (1/M) Σ r_k e^(−i n θ_k) on evenly spaced samples (the trapezoidal
//! rule on the samples' own positions when they are uneven), averaged over the
//! revolutions with the mean removed, gives the amplitude A_n = 2|c_n| (zero-to-peak), the phase (r = A cos(nθ + φ)),
//! and the level L_n = 20 log10((A_n/√2) / 1 µm) in dB re 1 µm (rms convention;
//! an amplitude convention reads 3.01 dB higher).


use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::fields::{text, Field};
use wheel_polygon_core::error::{Error, Errors};
pub use wheel_polygon_core::measured::{level_db, BandLevel, OrderLevel, GRID_POINTS, LEVEL_FLOOR_DB, MAX_ORDER};
use wheel_polygon_core::measured::{bands, orders_of_revolutions, resample, OrderAnalyser};
use wheel_polygon_core::limits::{clip, parse_number, split_list, Limit, DIAMETER_MM};
use crate::table;

pub const MAX_REVOLUTIONS: usize = 100;
/// Samples count as evenly spaced when each lies within this fraction of a step of its
/// place on an even grid: rounding to the precision written (3 decimals of a radian at 720
/// samples per turn is 5.7 % of a step) passes, a device's uneven spacing does not. A
/// position error of a tenth of a step moves order n's phase by at most n × 0.1 × 2π/M, so
/// an order below a quarter of the samples' Nyquist order changes by under 1.2 % even when
/// every error points one way (docs/measured.md, "Even and uneven samples").
pub const UNIFORM_TOLERANCE: f64 = 0.1;
/// Largest radial deviation a profile may hold, µm (±10 mm): ten times the deepest
/// wheel flat a vehicle keeps running with, far beyond any out-of-roundness, and
/// small enough that no sum of a profile overflows (docs/inputs.md, "Profile").
pub const MAX_DEVIATION_UM: f64 = 10_000.0;
/// Most degrees a profile's positions may go on past its whole revolutions, the
/// overlap of a measuring device that records 0–365° (docs/inputs.md): such samples
/// repeat places already measured and are dropped with a note; more is refused
/// (half a revolution more is not an overlap but a partial revolution, or arc
/// lengths on too small a diameter).
pub const MAX_OVERLAP_DEG: f64 = 45.0;
/// Most degrees a profile's positions may span: [`MAX_REVOLUTIONS`] turns.
pub const MAX_SPAN_DEG: f64 = 360.0 * MAX_REVOLUTIONS as f64;
const FIELD: &str = "profile";

/// How the position around the wheel is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Position {
    AngleDeg,
    AngleRad,
    ArcMm,
}

impl Position {
    fn column(self) -> &'static str {
        match self {
            Position::AngleDeg => "angle_deg",
            Position::AngleRad => "angle_rad",
            Position::ArcMm => "arc_mm",
        }
    }
}

/// A measured profile as read: positions in degrees and one series per track.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasuredProfile {
    pub position: Position,
    pub tracks: Vec<String>,
    /// Angle of each sample, degrees, as the file gives it (converted from
    /// radians or arc length; it may start below zero: −180 … 180).
    pub angles_deg: Vec<f64>,
    /// deviations_um`[track][sample]`, µm (a `…_mm` column converted).
    pub deviations_um: Vec<Vec<f64>>,
    /// Things the reader did that a user should know (e.g. a closing point).
    pub notes: Vec<String>,
    /// The wheel diameter arc lengths were turned into angles with, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arc_diameter_mm: Option<f64>,
}

fn bad(msg: String) -> Errors {
    Error::new(FIELD, msg).into()
}

/// The header a profile file is asked for in messages.
const PROFILE_HEADER: &str =
    "angle_deg,deviation_um (or angle_rad / arc_mm for the position, deviation_mm for millimetres; every further column with a unit µm or mm is a further track)";

/// Names of a deviation column that lacks its unit: such a column is an error, not ignored.
const DEVIATION_WORDS: [&str; 6] = ["deviation", "dev", "track", "runout", "radius", "r"];

/// Lengths that are not a deviation (a constant diameter column of a device's
/// export): ignored with a note even with a unit µm or mm.
const NOT_DEVIATIONS: [&str; 4] = ["diameter", "wheel_diameter", "circumference", "wavelength"];

/// The unit of a deviation column's name: µm (1) or mm (1000 µm), or None.
fn deviation_scale(key: &str) -> Option<f64> {
    let unit = key.rsplit('_').next().unwrap_or(key);
    if key == unit {
        return None;
    }
    match unit {
        "um" | "micron" | "microns" => Some(1.0),
        "mm" => Some(1000.0),
        _ => None,
    }
}

/// Parses a profile CSV file's bytes (or text: anything that is bytes).
/// `diameter_mm` is needed when positions are arc lengths. Spreadsheet exports are
/// read as [`table`] describes (encodings, semicolons or tabs with decimal
/// commas, quotes, a units row); a file that fails gives at most
/// [`table::MAX_LINE_ERRORS`] line errors, the count of the rest and the likely
/// cause, all under the field `profile`.
///
/// Columns are chosen by name (docs/inputs.md, "Profile"): the position is
/// `angle_deg`, `angle_rad` or `arc_mm` (the first of these the header has; the
/// others are ignored with a note); every other column whose name ends in a
/// length unit, µm (`deviation_um`, `Deviation (µm)`) or mm (`deviation_mm`,
/// read ×1000), is a measuring track; a deviation-like name without a unit
/// (`deviation`) is an error asking for the unit; any other column (`sample`,
/// `temperature_c`) is ignored with a note.
pub fn parse_csv(bytes: impl AsRef<[u8]>, diameter_mm: Option<f64>) -> Result<MeasuredProfile, Errors> {
    let (t, mut problems) = table::parse(FIELD, "profile", bytes)?;
    let mut notes = t.notes.clone();
    let positions = [Position::AngleDeg, Position::AngleRad, Position::ArcMm];
    let mut found = Vec::new();
    for p in positions {
        if let Some(i) = t.column(p.column())? {
            found.push((p, i));
        }
    }
    let Some(&(position, pos_col)) = found.first() else {
        if let Some(i) = t.keys.iter().position(|k| k == "angle" || k == "arc" || k == "position") {
            return Err(bad(format!(
                "line {}: column '{}' has no unit: name it angle_deg (degrees), angle_rad (radians) or arc_mm (arc length, mm)",
                t.header_line,
                clip(&t.columns[i])
            )));
        }
        return Err(t.missing("position column 'angle_deg', 'angle_rad' or 'arc_mm'", &["angle_deg", "arc_mm", "deviation_um"], PROFILE_HEADER));
    };
    for &(p, i) in &found[1..] {
        notes.push(format!("column '{}' ({}) is ignored: the position is read from '{}'", clip(&t.columns[i]), p.column(), clip(&t.columns[pos_col])));
    }
    let mut track_cols: Vec<(usize, f64)> = Vec::new();
    for (i, key) in t.keys.iter().enumerate() {
        if found.iter().any(|&(_, c)| c == i) {
            continue;
        }
        let other = NOT_DEVIATIONS.iter().any(|w| key.starts_with(w));
        if let Some(scale) = deviation_scale(key).filter(|_| !other) {
            t.unique(i)?;
            track_cols.push((i, scale));
        } else if DEVIATION_WORDS.contains(&key.as_str()) || key.starts_with("deviation") || key.starts_with("track") {
            return Err(bad(format!(
                "line {}: column '{}' has no unit: name it {key}_um (µm) or {key}_mm (mm), or add a units row under the header",
                t.header_line,
                clip(&t.columns[i])
            )));
        } else if !key.is_empty() {
            notes.push(format!(
                "column '{}' is ignored: neither a position (angle_deg, angle_rad, arc_mm) nor a deviation with a unit (…_um, …_mm)",
                clip(&t.columns[i])
            ));
        }
    }
    if track_cols.is_empty() {
        return Err(bad(format!(
            "line {}: the header has no deviation column with a unit (found: {}): name it deviation_um (µm) or deviation_mm (mm)",
            t.header_line,
            clip(&t.columns.join(","))
        )));
    }
    for &(i, scale) in &track_cols {
        if scale != 1.0 {
            notes.push(format!("column '{}' is in mm: read as µm (×1000)", clip(&t.columns[i])));
        }
    }
    let circumference_mm = match (position, diameter_mm) {
        (Position::ArcMm, None) => {
            return Err(bad("positions are arc lengths (arc_mm): give the wheel diameter to turn them into angles".into()))
        }
        (_, Some(d)) => Some(std::f64::consts::PI * DIAMETER_MM.check("diameter_mm", d)?),
        _ => None,
    };
    if t.rows.is_empty() && problems.is_empty() {
        return Err(bad("the profile has a header but no rows".into()));
    }
    let unit = match position {
        Position::AngleDeg => "°",
        Position::AngleRad => " rad",
        Position::ArcMm => " mm",
    };
    let to_deg = |pos: f64| match (position, circumference_mm) {
        (Position::ArcMm, Some(c)) => pos / c * 360.0,
        (Position::AngleRad, _) => pos.to_degrees(),
        _ => pos,
    };
    let from_deg = |deg: f64| match (position, circumference_mm) {
        (Position::ArcMm, Some(c)) => deg / 360.0 * c,
        (Position::AngleRad, _) => deg.to_radians(),
        _ => deg,
    };
    let (lo, hi) = (from_deg(-360.0), from_deg(MAX_SPAN_DEG));
    let mut angles = Vec::with_capacity(t.rows.len());
    let mut devs = vec![Vec::with_capacity(t.rows.len()); track_cols.len()];
    let mut seen: std::collections::BTreeMap<u64, u64> = std::collections::BTreeMap::new();
    let mut first_angle: Option<f64> = None;
    'rows: for row in &t.rows {
        let mut num = |i: usize| -> Option<f64> {
            let c = row.cells[i].as_str();
            match parse_number(c) {
                Some(v) if v.is_finite() => Some(v),
                _ => {
                    let m = if c.is_empty() {
                        format!("column '{}' is empty", t.columns[i])
                    } else {
                        format!("column '{}': '{}' is not a number", t.columns[i], clip(c))
                    };
                    problems.cell(row.line, &t.columns[i], c, m);
                    None
                }
            }
        };
        let Some(pos) = num(pos_col) else { continue };
        let mut vals = Vec::with_capacity(track_cols.len());
        for &(c, scale) in &track_cols {
            let Some(v) = num(c) else { continue 'rows };
            let um = v * scale;
            if um.abs() > MAX_DEVIATION_UM {
                let shown = if scale == 1.0 { format!("{} µm", clip(&row.cells[c])) } else { format!("{} mm", clip(&row.cells[c])) };
                problems.line(
                    row.line,
                    format!(
                        "column '{}': a deviation must lie within ±{} mm (±{MAX_DEVIATION_UM} µm), got {shown}: is it the radius itself, or in another unit than the column's name says?",
                        t.columns[c],
                        MAX_DEVIATION_UM / 1000.0
                    ),
                );
                continue 'rows;
            }
            vals.push(um);
        }
        // −0 and 0 are the same place.
        let angle = to_deg(pos) + 0.0;
        if !(-360.0..=MAX_SPAN_DEG).contains(&angle) || !angle.is_finite() {
            problems.line(
                row.line,
                format!("position {}{unit} is outside {}{unit} … {}{unit} (−1 to {MAX_REVOLUTIONS} revolutions)", clip(&row.cells[pos_col]), fmt_g(lo), fmt_g(hi)),
            );
            continue;
        }
        if let Some(first) = seen.insert(angle.to_bits(), row.line) {
            problems.line(row.line, format!("position {} repeats line {first} (the same place twice): delete one of the rows", clip(&row.cells[pos_col])));
            continue;
        }
        first_angle = Some(first_angle.map_or(angle, |a: f64| a.min(angle)));
        angles.push(angle);
        for (k, v) in vals.into_iter().enumerate() {
            devs[k].push(v);
        }
    }
    problems.finish(&t)?;
    if let Some(min) = first_angle {
        let max = angles.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if max - min > MAX_SPAN_DEG + 1e-9 {
            return Err(bad(format!(
                "the positions span {}{unit} ({:.0}°), more than {MAX_REVOLUTIONS} revolutions, the limit",
                fmt_g(from_deg(max) - from_deg(min)),
                max - min
            )));
        }
    }
    Ok(MeasuredProfile {
        position,
        tracks: track_cols.iter().map(|&(i, _)| t.columns[i].clone()).collect(),
        angles_deg: angles,
        deviations_um: devs,
        notes,
        arc_diameter_mm: if position == Position::ArcMm { diameter_mm } else { None },
    })
}

/// A number as a message shows it: at most 4 significant decimals, no trailing zeros.
fn fmt_g(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackSpectrum {
    pub track: String,
    pub orders: Vec<OrderLevel>,
    /// Peak-to-peak of the averaged, mean-free profile, µm.
    pub runout_um: f64,
    pub bands: Vec<BandLevel>,
    /// The averaged, mean-free profile on the uniform grid, µm.
    pub profile_um: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectrumReport {
    /// The first track's results, at the top for the command line's contract.
    pub orders: Vec<OrderLevel>,
    pub runout_um: f64,
    pub bands: Vec<BandLevel>,
    pub revolutions: usize,
    pub samples: usize,
    pub grid_points: usize,
    pub diameter_mm: Option<f64>,
    pub convention: String,
    pub tracks: Vec<TrackSpectrum>,
    pub notes: Vec<String>,
}

/// The widest gap between the samples of one revolution, degrees.
struct Gap {
    deg: f64,
    from: f64,
    to: f64,
    /// The typical spacing of the revolution's samples.
    median_step: f64,
}

/// What a profile that does not cover its revolution suggests about its positions.
fn coverage_hint(profile: &MeasuredProfile, a0: f64) -> String {
    let a1 = profile.angles_deg.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    match (profile.position, profile.arc_diameter_mm) {
        (Position::ArcMm, Some(d)) => {
            let c = std::f64::consts::PI * d;
            format!(
                " (the arc lengths run from {} to {} mm; at the diameter given, {} mm, one revolution is {} mm: check the diameter)",
                fmt_g(a0 / 360.0 * c),
                fmt_g(a1 / 360.0 * c),
                fmt_g(d),
                fmt_g(c)
            )
        }
        (Position::AngleDeg, _) if a1 - a0 <= 6.3 && a1 > 3.0 => {
            format!(" (the angles run from {} to {} only: are they radians? name the column angle_rad)", fmt_g(a0), fmt_g(a1))
        }
        _ => String::new(),
    }
}

/// Spectrum of every track of a measured profile.
pub fn spectrum(profile: &MeasuredProfile, max_order: u32, diameter_mm: Option<f64>) -> Result<SpectrumReport, Errors> {
    if !(1..=MAX_ORDER).contains(&max_order) {
        return Err(Error::new("max_order", format!("the highest order must be between 1 and {MAX_ORDER}, got {max_order}")).into());
    }
    if let Some(d) = diameter_mm {
        DIAMETER_MM.check("diameter_mm", d)?;
    }
    let mut notes = profile.notes.clone();
    if profile.angles_deg.is_empty() || profile.deviations_um.iter().any(|d| d.len() != profile.angles_deg.len()) {
        return Err(bad("the profile has no samples".into()));
    }
    // Revolution k holds the angles a0 + [360 k, 360 (k + 1)), a0 the smallest
    // angle (0 for most files, −180 for a −180 … 180 export).
    let a0 = profile.angles_deg.iter().copied().fold(f64::INFINITY, f64::min);
    let rev_of = |a: f64| ((a - a0) / 360.0).floor().clamp(0.0, MAX_REVOLUTIONS as f64 + 1.0) as usize;
    let mut revs = profile.angles_deg.iter().map(|&a| rev_of(a)).max().unwrap_or(0) + 1;
    let mut per_rev: Vec<Vec<usize>> = vec![Vec::new(); revs];
    for (i, &a) in profile.angles_deg.iter().enumerate() {
        per_rev[rev_of(a)].push(i);
    }
    // The place on the wheel, 0 ≤ θ < 360°, and the widest gap between the places
    // of a revolution's samples (the wrap from the last to the first included).
    let place = |a: f64| {
        let p = a.rem_euclid(360.0);
        if p >= 360.0 { 0.0 } else { p }
    };
    let gap_of = |idx: &[usize]| -> Gap {
        let mut p: Vec<f64> = idx.iter().map(|&i| place(profile.angles_deg[i])).collect();
        wheel_polygon_core::sorting::sort_by(&mut p, f64::total_cmp);
        let mut g = Gap { deg: 360.0 + p[0] - p[p.len() - 1], from: p[p.len() - 1], to: p[0], median_step: 0.0 };
        let mut steps: Vec<f64> = p.windows(2).map(|w| w[1] - w[0]).collect();
        for w in p.windows(2) {
            if w[1] - w[0] > g.deg {
                g = Gap { deg: w[1] - w[0], from: w[0], to: w[1], median_step: 0.0 };
            }
        }
        steps.push(360.0 + p[0] - p[p.len() - 1]);
        wheel_polygon_core::sorting::sort_by(&mut steps, f64::total_cmp);
        g.median_step = steps[steps.len() / 2];
        g
    };
    // Resolving order N needs no gap wider than half its wavelength, 180°/N.
    let max_gap = 180.0 / f64::from(max_order);
    // A last revolution that does not cover the wheel repeats the start of the
    // first (a device's overlap past 360°, a closing point): dropped, with a note.
    if revs > 1 && gap_of(&per_rev[revs - 1]).deg > max_gap {
        let last = per_rev.pop().unwrap_or_default();
        revs -= 1;
        let start = a0 + 360.0 * revs as f64;
        let (lo, hi) = last.iter().map(|&i| profile.angles_deg[i]).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), a| (l.min(a), h.max(a)));
        let past = hi - start;
        let hint = if profile.position == Position::ArcMm { coverage_hint(profile, a0) } else { String::new() };
        if past > MAX_OVERLAP_DEG {
            return Err(bad(format!(
                "the positions go on {}° past {revs} whole revolution{} (to {}°, the first at {}°), more than a measuring device's overlap ({MAX_OVERLAP_DEG}° at most){hint}: give whole revolutions",
                fmt_g(past),
                if revs == 1 { "" } else { "s" },
                fmt_g(hi),
                fmt_g(a0)
            )));
        }
        if last.len() == 1 && lo == start {
            notes.push(format!("the sample at {}° closes revolution {revs}: the same place as {}°, not counted again", fmt_g(start), fmt_g(a0)));
        } else {
            let s = if last.len() == 1 { "" } else { "s" };
            notes.push(format!(
                "the {} sample{s} from {}° to {}° go on past {revs} whole revolution{} (the same places as from {}°: a measuring device's overlap) and are dropped{hint}",
                last.len(),
                fmt_g(lo),
                fmt_g(hi),
                if revs == 1 { "" } else { "s" },
                fmt_g(a0)
            ));
        }
    }
    let need = (2 * max_order as usize + 1).max(8);
    for (k, idx) in per_rev.iter().enumerate() {
        if idx.len() < need {
            return Err(bad(format!(
                "revolution {} has {} samples; resolving order {max_order} needs at least {need} per revolution",
                k + 1,
                idx.len()
            )));
        }
        let g = gap_of(idx);
        if g.deg > max_gap {
            let can = (180.0 / g.deg).floor();
            let lower = if can >= 1.0 { format!(", or analyse orders up to {can} only") } else { String::new() };
            return Err(bad(format!(
                "revolution {} does not cover the wheel: its samples cover {}° of 360°, the largest gap is {}° (from {}° to {}°); resolving order {max_order} needs no gap wider than {}° (half its wavelength){}: give a whole revolution{lower}",
                k + 1,
                fmt_g(360.0 - g.deg),
                fmt_g(g.deg),
                fmt_g(g.from),
                fmt_g(g.to),
                fmt_g(max_gap),
                coverage_hint(profile, a0)
            )));
        }
        if g.deg > 3.0 * g.median_step && g.deg > 1.0 {
            notes.push(format!(
                "revolution {} has a gap of {}° from {}° to {}° (the samples are otherwise {}° apart): interpolated across",
                k + 1,
                fmt_g(g.deg),
                fmt_g(g.from),
                fmt_g(g.to),
                fmt_g(g.median_step)
            ));
        }
    }
    // Each revolution's samples, by their place on the wheel, sorted.
    let rev_samples = |t: usize| -> Vec<Vec<(f64, f64)>> {
        per_rev
            .iter()
            .map(|idx| {
                let mut s: Vec<(f64, f64)> = idx.iter().map(|&i| (place(profile.angles_deg[i]), profile.deviations_um[t][i])).collect();
                wheel_polygon_core::sorting::sort_by(&mut s, |a, b| a.0.total_cmp(&b.0));
                s
            })
            .collect()
    };
    // Evenly spaced samples, the same places in every revolution, are used as they are:
    // the DFT on them is exact. "Evenly" within UNIFORM_TOLERANCE of a step, so positions
    // rounded to the precision written (radians or arc lengths to a few decimals, an
    // encoder's angles to 4 decimals) count as even. Otherwise each revolution's orders come
    // from its samples as they are (`coefficients_of_samples`), never from a grid they were
    // interpolated onto: a coarser grid would fold roughness above its Nyquist order onto
    // the polygon orders.
    let first = rev_samples(0);
    let uniform = first.iter().all(|s| s.len() == first[0].len()) && first.iter().all(|s| {
        let n = s.len() as f64;
        let tol = UNIFORM_TOLERANCE * 360.0 / n;
        s.iter().enumerate().all(|(i, p)| (p.0 - first[0][0].0 - 360.0 * i as f64 / n).abs() <= tol)
    });
    let (points, offset) = if uniform { (first[0].len(), first[0][0].0) } else { (GRID_POINTS, 0.0) };
    if uniform {
        notes.push(format!("samples are uniform ({points} per revolution): used as they are, no resampling"));
    } else {
        notes.push(format!(
            "samples are unevenly spaced: each order from the samples at their own positions (trapezoidal rule); the plotted profile is interpolated onto {GRID_POINTS} points per revolution"
        ));
    }
    let analyser = OrderAnalyser::new(points);
    let mut tracks = Vec::new();
    for (t, name) in profile.tracks.iter().enumerate() {
        let mut avg = vec![0.0; points];
        let revolutions = rev_samples(t);
        // The orders of uneven samples: each revolution's coefficients, averaged.
        let uneven = if uniform { Vec::new() } else { orders_of_revolutions(&revolutions, MAX_ORDER, diameter_mm) };
        for mut s in revolutions {
            let grid = if uniform { s.iter().map(|p| p.1).collect() } else { resample(&mut s) };
            for (g, v) in avg.iter_mut().zip(grid) {
                *g += v / revs as f64;
            }
        }
        let mean = avg.iter().sum::<f64>() / points as f64;
        for v in avg.iter_mut() {
            *v -= mean;
        }
        let all = if uniform {
            analyser.orders(&avg, u32::MAX, offset, diameter_mm)
        } else {
            uneven
        };
        let runout = avg.iter().copied().fold(f64::NEG_INFINITY, f64::max) - avg.iter().copied().fold(f64::INFINITY, f64::min);
        tracks.push(TrackSpectrum {
            track: name.clone(),
            orders: all[..(max_order as usize).min(all.len())].to_vec(),
            runout_um: runout,
            bands: diameter_mm.map(|d| bands(&all, d)).unwrap_or_default(),
            profile_um: avg,
        });
    }
    if diameter_mm.is_none() {
        notes.push("no wheel diameter given: wavelengths and one-third-octave bands are left out".into());
    }
    let first = tracks.first().cloned().ok_or_else(|| bad("the profile has no deviation column".into()))?;
    Ok(SpectrumReport {
        orders: first.orders,
        runout_um: first.runout_um,
        bands: first.bands,
        revolutions: revs,
        samples: profile.angles_deg.len(),
        grid_points: points,
        diameter_mm,
        convention: "amplitude_um: zero-to-peak; level_db: 20 log10(rms / 1 µm), rms = amplitude / √2 (an amplitude convention reads 3.01 dB higher); runout_um: peak-to-peak of the averaged profile".into(),
        tracks,
        notes,
    })
}

/// An operator's own alarm level for a band of orders.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Alarm {
    pub order_min: u32,
    pub order_max: u32,
    pub level_db: f64,
}

/// An order above its alarm level.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Exceedance {
    pub order: u32,
    pub level_db: f64,
    pub alarm_db: f64,
    pub excess_db: f64,
}

/// Parses alarm levels like "15-25: 20; 1-5: 30" (orders: dB re 1 µm), the items
/// separated by the rule of every list ([`split_list`]): with a semicolon in the
/// text, semicolons separate and a level may have a decimal comma ("15-25: 20,5;
/// 1-5: 30"); without one, commas separate ("15-25: 20, 1-5: 30").
pub fn parse_alarms(text: &str) -> Result<Vec<Alarm>, Errors> {
    let list = split_list(text);
    let mut out = Vec::new();
    for part in list.items.iter().copied() {
        let reads = |t: &str| parse_alarms(t).is_ok();
        let bad = || Errors::from(list.advise(Error::new("alarms", format!("alarm levels look like '15-25: 20' (orders: dB), got '{}'", clip(part))), reads));
        let (orders, level) = part.split_once(':').ok_or_else(bad)?;
        let (a, b) = match orders.trim().split_once('-') {
            Some((a, b)) => (a.trim(), b.trim()),
            None => (orders.trim(), orders.trim()),
        };
        let (a, b): (u32, u32) = (a.parse().map_err(|_| bad())?, b.parse().map_err(|_| bad())?);
        let level = parse_number(level).ok_or_else(bad)?;
        if a == 0 || b < a || b > MAX_ORDER || !level.is_finite() || !(-60.0..=100.0).contains(&level) {
            return Err(list
                .advise(
                    Error::new(
                        "alarms",
                        format!("alarm '{}': orders must run 1 … {MAX_ORDER} upwards and the level lie between −60 and 100 dB", clip(part)),
                    ),
                    reads,
                )
                .into());
        }
        out.push(Alarm { order_min: a, order_max: b, level_db: level });
    }
    Ok(out)
}

/// Refuses alarms on orders the analysis does not reach: an alarm on orders above
/// `max_order` would never sound, so its silence would read as "no exceedance".
/// `max_order_name` names the input that sets the highest order
/// (`--max-order`, "the highest order").
pub fn check_alarms(alarms: &[Alarm], max_order: u32, max_order_name: &str) -> Result<(), Error> {
    match alarms.iter().find(|a| a.order_max > max_order) {
        None => Ok(()),
        Some(a) => {
            let orders = if a.order_min == a.order_max { format!("order {}", a.order_min) } else { format!("orders {}-{}", a.order_min, a.order_max) };
            Err(Error::new(
                "alarms",
                format!(
                    "the alarm on {orders} ({} dB) reaches above the orders analysed, 1 to {max_order} ({max_order_name} {max_order}): raise {max_order_name} to at least {} (at most {MAX_ORDER}) or keep the alarm's orders within 1-{max_order}",
                    fmt_g(a.level_db),
                    a.order_max
                ),
            ))
        }
    }
}

/// Orders whose level is above the operator's alarm for them.
pub fn exceedances(orders: &[OrderLevel], alarms: &[Alarm]) -> Vec<Exceedance> {
    orders
        .iter()
        .filter_map(|o| {
            let alarm = alarms
                .iter()
                .filter(|a| (a.order_min..=a.order_max).contains(&o.order))
                .map(|a| a.level_db)
                .fold(f64::INFINITY, f64::min);
            (o.level_db > alarm).then_some(Exceedance { order: o.order, level_db: o.level_db, alarm_db: alarm, excess_db: o.level_db - alarm })
        })
        .collect()
}

impl SpectrumReport {
    /// The first track's orders as CSV.
    pub fn orders_csv(&self) -> String {
        let mut s = format!("# {}\norder,wavelength_mm,amplitude_um,phase_rad,level_db\n", self.convention);
        for o in &self.orders {
            let w = o.wavelength_mm.map(|w| format!("{w:.2}")).unwrap_or_default();
            s.push_str(&format!("{},{w},{:.4},{:.4},{:.2}\n", o.order, o.amplitude_um, o.phase_rad, o.level_db));
        }
        s
    }
}

/// An order the calculator predicts at the measured wheel's diameter and the
/// cruise speed: the nearest whole order of f1 / f2 for each constant frequency.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PredictedOrder {
    pub order: u32,
    pub frequency_hz: f64,
    /// m = f1 / f2 itself.
    pub exact_order: f64,
    /// "on", "near" or "clear", as the calculator's verdict (app::decisions).
    pub status: crate::calculator::Status,
}

/// The calculator's orders for the measured wheel (its own diameter, the
/// calculator's speed, frequencies and tolerance).
pub fn predicted_orders(input: &crate::calculator::CalculatorInput, wheel_diameter_mm: f64) -> Result<Vec<PredictedOrder>, Errors> {
    let at = crate::calculator::CalculatorInput { diameter_mm: wheel_diameter_mm, ..input.clone() };
    let r = crate::calculator::calculate(&at)?;
    Ok(r.verdicts
        .iter()
        .map(|v| PredictedOrder { order: v.order.analysis.nearest_order, frequency_hz: v.order.analysis.frequency_hz, exact_order: v.order.analysis.order, status: v.status })
        .collect())
}

// ---- The measured-wheel job as the page's form gives it ----------------------

/// Highest order listed when none is given.
pub const DEFAULT_MAX_ORDER: u32 = 60;
/// The measured wheel's order-spectrum chart: height over width (the page's chart box,
/// [`crate::plot::chart_box`], keeps it within the sides every chart accepts).
pub const SPECTRUM_ASPECT: f64 = 0.5;
/// The deviation-over-angle chart: height over width.
pub const LINE_ASPECT: f64 = 0.5;
/// The alarm levels the page's form starts with: examples to edit, not a standard
/// (docs/measured.md).
pub const DEFAULT_ALARMS: &str = "15-30: 20; 1-5: 30";
/// The form's keys: the inputs' ids on the page and the `field` of their errors.
pub const FORM_DIAMETER: &str = "profile_diameter_mm";
pub const FORM_MAX_ORDER: &str = "profile_max_order";
pub const FORM_ALARMS: &str = "profile_alarms";

/// The highest order as a limit people type against.
pub const MAX_ORDER_LIMIT: Limit = Limit { what: "highest order", unit: "lobes", min: 1.0, max: MAX_ORDER as f64, min_inclusive: true };

/// The measured-wheel form's fields; the wheel's diameter starts at `diameter_mm`
/// (the calculator's, so the two agree until the user says otherwise).
pub fn fields(diameter_mm: f64) -> Vec<Field> {
    vec![
        Field::number(FORM_DIAMETER, "This wheel's diameter", &DIAMETER_MM, text(diameter_mm)),
        Field::number(FORM_MAX_ORDER, "Highest order", &MAX_ORDER_LIMIT, DEFAULT_MAX_ORDER.to_string()).integer(),
        Field {
            key: FORM_ALARMS,
            label: "Your alarm levels",
            hint: "",
            unit: "",
            default: DEFAULT_ALARMS.to_string(),
            min: None,
            max: None,
            range: format!("FROM-TO: LEVEL; …, orders 1 to {MAX_ORDER}, levels −60 to 100 dB re 1 µm (with ';' between alarms a level may have a decimal comma: 15-30: 20,5)"),
            optional: false,
            integer: false,
            list: true,
            choices: Vec::new(),
        }
        .optional("orders: dB re 1 µm, alarms separated by ';' (a level may have a decimal comma); your own, not a standard; blank: none"),
    ]
}

/// What the measured-wheel form says, read and checked.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileForm {
    pub diameter_mm: f64,
    pub max_order: u32,
    pub alarms: Vec<Alarm>,
}

impl ProfileForm {
    /// Reads the form's text by key ([`FORM_DIAMETER`], [`FORM_MAX_ORDER`],
    /// [`FORM_ALARMS`]; a missing key is its default, except the diameter), with
    /// every bad field reported by its key.
    pub fn read(form: &BTreeMap<String, String>) -> Result<Self, Errors> {
        let get = |k: &str| form.get(k).map(|s| s.trim().to_string());
        let mut errors = Vec::new();
        let diameter_mm = DIAMETER_MM.parse(FORM_DIAMETER, &get(FORM_DIAMETER).unwrap_or_default()).unwrap_or_else(|e| {
            errors.push(e);
            f64::NAN
        });
        let max_order = match get(FORM_MAX_ORDER) {
            None => DEFAULT_MAX_ORDER,
            Some(t) => MAX_ORDER_LIMIT.parse_integer(FORM_MAX_ORDER, &t).unwrap_or_else(|e| {
                errors.push(e);
                DEFAULT_MAX_ORDER
            }),
        };
        // Alarms are checked against the highest order only when it was read.
        let max_order_read = errors.iter().all(|e| e.field != FORM_MAX_ORDER);
        let alarms = match parse_alarms(&get(FORM_ALARMS).unwrap_or_else(|| DEFAULT_ALARMS.to_string())) {
            Ok(a) => {
                if let Err(e) = check_alarms(&a, max_order, "the highest order") {
                    if max_order_read {
                        errors.push(Error { field: FORM_ALARMS.to_string(), ..e });
                    }
                }
                a
            }
            Err(e) => {
                errors.extend(e.0.into_iter().map(|x| Error { field: FORM_ALARMS.to_string(), ..x }));
                Vec::new()
            }
        };
        if errors.is_empty() {
            Ok(Self { diameter_mm, max_order, alarms })
        } else {
            Err(Errors(errors))
        }
    }
}

/// One measured wheel analysed: its spectrum, the calculator's orders for it, the
/// alarms and the orders above them (the charts are drawn from these by the edge).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileAnalysis {
    pub spectrum: SpectrumReport,
    pub predicted: Vec<PredictedOrder>,
    pub alarms: Vec<Alarm>,
    pub exceedances: Vec<Exceedance>,
    pub orders_csv: String,
}

/// The measured-wheel job: the profile file's bytes (at most [`table::MAX_BYTES`], checked by the reader),
/// the form, and the calculator's input for the predicted orders.
pub fn analyse(bytes: impl AsRef<[u8]>, form: &ProfileForm, calculator: &crate::calculator::CalculatorInput) -> Result<ProfileAnalysis, Errors> {
    let measured = parse_csv(bytes, Some(form.diameter_mm))?;
    let spectrum = spectrum(&measured, form.max_order, Some(form.diameter_mm))?;
    let predicted = predicted_orders(calculator, form.diameter_mm)?;
    let exceedances = exceedances(&spectrum.orders, &form.alarms);
    let orders_csv = spectrum.orders_csv();
    Ok(ProfileAnalysis { spectrum, predicted, alarms: form.alarms.clone(), exceedances, orders_csv })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_follow_the_rms_convention() {
        // domain.md: 20 dB = 10 µm rms = 14.1 µm amplitude.
        assert!((level_db(14.142_135_6 / std::f64::consts::SQRT_2) - 20.0).abs() < 1e-6);
        assert_eq!(level_db(0.0), LEVEL_FLOOR_DB);
    }

    #[test]
    fn resampling_is_exact_on_the_grid_and_periodic() {
        let mut s: Vec<(f64, f64)> = (0..GRID_POINTS).rev().map(|k| (k as f64 * 0.5, k as f64)).collect();
        let g = resample(&mut s);
        assert_eq!(g[10], 10.0);
        // Sparse samples: halfway between 350° and 10° (wrapping) at 0°.
        let mut s = vec![(10.0, 2.0), (180.0, 0.0), (350.0, 0.0)];
        let g = resample(&mut s);
        assert!((g[0] - 1.0).abs() < 1e-12, "{}", g[0]);
        // And between samples: 90° is 80/170 of the way from 2 at 10° to 0 at 180°.
        assert!((g[180] - (2.0 - 2.0 * 80.0 / 170.0)).abs() < 1e-12, "{}", g[180]);
        assert!((g[700] - 0.0).abs() < 1e-12 && (g[710] - 0.5).abs() < 1e-12, "{} {}", g[700], g[710]);
        // Irregular samples of cos 3θ: every grid value within linear interpolation's
        // error bound h² max|f''| / 8 (h the widest gap, f'' = 9 cos 3θ).
        let angles: Vec<f64> = (0..97).map(|i| 1.3 + 3.7 * i as f64 + 0.9 * ((i * 7) % 5) as f64 / 5.0).collect();
        let h = angles.windows(2).map(|w| w[1] - w[0]).fold(360.0 + angles[0] - angles[96], f64::max).to_radians();
        let mut s: Vec<(f64, f64)> = angles.iter().map(|a| (*a, (3.0 * a.to_radians()).cos())).collect();
        let g = resample(&mut s);
        for (k, v) in g.iter().enumerate() {
            let exact = (3.0 * (k as f64 * 0.5).to_radians()).cos();
            assert!((v - exact).abs() <= h * h * 9.0 / 8.0, "grid point {k}: {v} against {exact}");
        }
    }

    fn form(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
        pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
    }

    #[test]
    fn the_form_reads_by_key_with_every_error_named() {
        let f = ProfileForm::read(&form(&[(FORM_DIAMETER, " 915 "), (FORM_MAX_ORDER, "40"), (FORM_ALARMS, "15-30: 20")])).unwrap();
        assert_eq!((f.diameter_mm, f.max_order, f.alarms.len()), (915.0, 40, 1));
        // Missing order and alarms take the defaults; blank alarms mean none.
        let f = ProfileForm::read(&form(&[(FORM_DIAMETER, "900")])).unwrap();
        assert_eq!((f.max_order, f.alarms.len()), (DEFAULT_MAX_ORDER, 2));
        assert!(ProfileForm::read(&form(&[(FORM_DIAMETER, "900"), (FORM_ALARMS, " ")])).unwrap().alarms.is_empty());
        // Three bad fields, three errors, each by its key.
        let e = ProfileForm::read(&form(&[(FORM_DIAMETER, "9000"), (FORM_MAX_ORDER, "40.5"), (FORM_ALARMS, "x")])).unwrap_err();
        let keys: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(keys, [FORM_DIAMETER, FORM_MAX_ORDER, FORM_ALARMS]);
        assert!(e.0[0].message.contains("between 300 and 1500 mm"), "{}", e.0[0].message);
        let e = ProfileForm::read(&form(&[(FORM_DIAMETER, "900"), (FORM_MAX_ORDER, &(MAX_ORDER + 1).to_string())])).unwrap_err();
        assert_eq!(e.0[0].field, FORM_MAX_ORDER);
        assert!(ProfileForm::read(&form(&[(FORM_MAX_ORDER, "20")])).is_err(), "the diameter has no default");
        // An alarm above the highest order could never sound: refused under the alarms' key,
        // but only when the highest order itself was read.
        let e = ProfileForm::read(&form(&[(FORM_DIAMETER, "900"), (FORM_MAX_ORDER, "10"), (FORM_ALARMS, "15-30: 0")])).unwrap_err();
        assert_eq!(e.0.len(), 1);
        assert_eq!(e.0[0].field, FORM_ALARMS);
        assert!(e.0[0].message.contains("orders 15-30 (0 dB) reaches above the orders analysed, 1 to 10"), "{}", e.0[0].message);
        let e = ProfileForm::read(&form(&[(FORM_DIAMETER, "900"), (FORM_MAX_ORDER, "x"), (FORM_ALARMS, "15-30: 0")])).unwrap_err();
        let keys: Vec<&str> = e.0.iter().map(|x| x.field.as_str()).collect();
        assert_eq!(keys, [FORM_MAX_ORDER]);
    }

    #[test]
    fn the_catalogue_starts_where_the_reader_does() {
        let f = fields(915.0);
        let map: BTreeMap<String, String> = f.iter().map(|x| (x.key.to_string(), x.default.clone())).collect();
        let read = ProfileForm::read(&map).unwrap();
        assert_eq!((read.diameter_mm, read.max_order), (915.0, DEFAULT_MAX_ORDER));
        assert_eq!(read.alarms, parse_alarms(DEFAULT_ALARMS).unwrap());
        assert_eq!(f[1].max, Some(MAX_ORDER as f64));
        assert!(f[1].integer && f[2].optional);
    }

    #[test]
    fn analysis_finds_a_polygon_and_its_alarm() {
        // A 20-lobed wheel of 14.14 µm amplitude: 20 dB re 1 µm rms at order 20.
        let rows: Vec<String> = (0..720)
            .map(|k| {
                let a = k as f64 * 0.5;
                format!("{a},{}", 14.142_135_6 * (20.0 * a.to_radians()).cos())
            })
            .collect();
        let text = format!("angle_deg,deviation_um\n{}\n", rows.join("\n"));
        let pf = ProfileForm::read(&form(&[(FORM_DIAMETER, "915"), (FORM_ALARMS, "15-25: 19.5")])).unwrap();
        let calc = crate::calculator::CalculatorInput::default();
        let a = analyse(&text, &pf, &calc).unwrap();
        let o20 = a.spectrum.orders.iter().find(|o| o.order == 20).unwrap();
        assert!((o20.level_db - 20.0).abs() < 1e-6, "{}", o20.level_db);
        assert_eq!(a.exceedances.len(), 1);
        assert_eq!(a.exceedances[0].order, 20);
        assert!((a.exceedances[0].excess_db - 0.5).abs() < 1e-6);
        // The calculator's order for this wheel at 300 km/h and 580 Hz: π 0.915 580 / 83.33 = 20.0.
        assert_eq!(a.predicted[0].order, 20);
        assert!(a.orders_csv.lines().nth(21).unwrap().starts_with("20,"));
    }

    #[test]
    fn alarms_parse_and_apply() {
        let a = parse_alarms("15-25: 20; 3: 30").unwrap();
        assert_eq!(a.len(), 2);
        let o = vec![
            OrderLevel { order: 3, amplitude_um: 1.0, phase_rad: 0.0, level_db: 31.0, wavelength_mm: None },
            OrderLevel { order: 20, amplitude_um: 1.0, phase_rad: 0.0, level_db: 19.0, wavelength_mm: None },
        ];
        let e = exceedances(&o, &a);
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].order, 3);
        assert!(parse_alarms("x").is_err());
        assert!(parse_alarms("25-15: 20").is_err());
    }

    #[test]
    fn alarms_and_the_form_take_decimal_commas_by_the_list_rule() {
        // ';' separates: a level may have a decimal comma.
        assert_eq!(parse_alarms("15-25: 20,5; 3: 30").unwrap()[0].level_db, 20.5);
        // No ';': commas separate alarms.
        let a = parse_alarms("15-25: 20, 3: 30").unwrap();
        assert_eq!((a.len(), a[1].order_min, a[1].level_db), (2, 3, 30.0));
        let e = parse_alarms("15-25: 20,5").unwrap_err();
        assert_eq!(
            e.0[0].message,
            "alarm levels look like '15-25: 20' (orders: dB), got '5'; for a decimal comma, separate values with ';' (15-25: 20,5;) or type 20.5"
        );
        let f = ProfileForm::read(&form(&[(FORM_DIAMETER, "915,5"), (FORM_ALARMS, "15-30: 19,5;")])).unwrap();
        assert_eq!((f.diameter_mm, f.alarms[0].level_db), (915.5, 19.5));
        let hint = fields(915.0)[2].hint;
        assert!(hint.contains("separated by ';'") && hint.contains("decimal comma"), "{hint}");
    }
}

/// Polar plots draw the deviation × k on the wheel's outline; unless told, k makes
/// the largest deviation this fraction of the radius.
pub const POLAR_PEAK_FRACTION: f64 = 0.15;

/// The exaggeration that draws a largest deviation of `peak_um` on a wheel of
/// `diameter_mm` at [`POLAR_PEAK_FRACTION`] of the radius.
pub fn exaggeration_for(peak_um: f64, diameter_mm: f64) -> f64 {
    POLAR_PEAK_FRACTION * diameter_mm * 500.0 / peak_um.abs().max(1e-9)
}

/// The factor as people read it: 1500, 2.4e6.
pub fn exaggeration_text(k: f64) -> String {
    if k < 1e5 {
        format!("{k:.0}")
    } else {
        format!("{k:.1e}")
    }
}
