//! What a user may type, and the messages they get when it is out of bounds.
//!
//! Every quantity that crosses an interface (command line, web page, JSON) is
//! checked here, in the user's units, before it reaches the physics. A message
//! names the field in words, the allowed range with its unit, and what was given:
//! "wheel diameter must be between 300 and 1500 mm, got 9200".

use crate::error::Error;

/// The allowed interval of one kind of quantity, in the unit people type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// Words for the quantity, e.g. "wheel diameter".
    pub what: &'static str,
    pub unit: &'static str,
    pub min: f64,
    pub max: f64,
    /// Whether `min` itself is allowed (speeds and frequencies must be above zero).
    pub min_inclusive: bool,
}

/// Wheel rolling-circle diameter. 300–1500 mm covers tram to locomotive wheels.
pub const DIAMETER_MM: Limit = Limit {
    what: "wheel diameter",
    unit: "mm",
    min: 300.0,
    max: 1500.0,
    min_inclusive: true,
};
/// The field that names a wheel diameter in every form, report and error.
pub const DIAMETER_FIELD: &str = "diameter_mm";
/// Running speed. At least 1 km/h, a shunting crawl: slower, no wheel wears a
/// polygon, the order π D f1 / v runs into the tens of thousands (84,823 at 1 km/h
/// on a 1500 mm wheel at 5000 Hz, still a safe whole number) and one revolution of a
/// wheel–track run takes seconds of simulated time. 600 km/h is beyond any
/// wheel-on-rail record (574.8 km/h). docs/hardening.md, "Minimum speed".
pub const SPEED_KMH: Limit = Limit {
    what: "speed",
    unit: "km/h",
    min: 1.0,
    max: 600.0,
    min_inclusive: true,
};
/// Integration time step of a wheel–track run, s: 1e-7 to 1e-3 s (the core's
/// bounds); whether a step resolves the run is checked against the model's modes
/// and the orders asked for (docs/hardening.md, "Time steps").
pub const TIME_STEP_S: Limit = Limit { what: "integration time step", unit: "s", min: 1e-7, max: 1e-3, min_inclusive: true };
/// Simulated time of a wheel–track run, s: above 0, at most 20 s (the core's bounds).
pub const DURATION_S: Limit = Limit { what: "simulated time", unit: "s", min: 0.0, max: 20.0, min_inclusive: false };
/// Static load on each wheel, kN: above 0, at most 500 (a 100 t axle load is 490 kN per wheel).
pub const WHEEL_LOAD_KN: Limit = Limit {
    what: "static wheel load",
    unit: "kN",
    min: 0.0,
    max: 500.0,
    min_inclusive: false,
};
/// The constant frequency f1. Published cases run from about 50 Hz (metro track
/// resonance) to 616 Hz (bogie resonance); 5000 Hz leaves room for any bending mode.
pub const FREQUENCY_HZ: Limit = Limit {
    what: "constant frequency",
    unit: "Hz",
    min: 0.0,
    max: 5000.0,
    min_inclusive: false,
};
/// Half-width of the band around f1 that counts as "on the critical line".
pub const TOLERANCE_HZ: Limit = Limit {
    what: "frequency tolerance",
    unit: "Hz",
    min: 0.0,
    max: 200.0,
    min_inclusive: true,
};
/// The one tolerance rule of every command and panel: the tolerance is within
/// [`TOLERANCE_HZ`] and below the lowest of the constant frequencies it widens
/// (f1 − tolerance must stay above 0 Hz, or every band starts at 0 km/h). Give
/// the frequencies already checked; with none, only the range is checked.
pub fn check_tolerance(field: &str, tolerance_hz: f64, frequencies_hz: &[f64]) -> Result<f64, Error> {
    let t = TOLERANCE_HZ.check(field, tolerance_hz)?;
    match frequencies_hz.iter().copied().filter(|f| f.is_finite()).reduce(f64::min) {
        Some(fmin) if t >= fmin => Err(Error::new(
            field,
            format!("frequency tolerance must be smaller than the constant frequency ({} Hz), got {} Hz", number_text(fmin), number_text(t)),
        )),
        _ => Ok(t),
    }
}
/// Diameter wear per 100,000 km: above 0, at most 100 mm. Measured high-speed
/// wheels lose 0.05–0.06 mm of radius per 10,000 km (about 1–1.2 mm of diameter
/// per 100,000 km; ../shared/reference/domain.md, Hou et al. 2022); 100 mm is a
/// whole wheel life in 100,000 km.
pub const WEAR_RATE_MM_PER_100000KM: Limit = Limit {
    what: "diameter wear rate",
    unit: "mm per 100,000 km",
    min: 0.0,
    max: 100.0,
    min_inclusive: false,
};
/// Polygon orders (lobes per revolution). Field surveys report 1–30; 200 is a hard cap.
pub const ORDER: Limit = Limit {
    what: "polygon order",
    unit: "",
    min: 1.0,
    max: 200.0,
    min_inclusive: true,
};

/// The wheel's mass eccentricity (unbalance) in a wheel–track run. The paper
/// uses 0.1 mm; 10 mm is far beyond any balanced wheelset.
pub const ECCENTRICITY_MM: Limit = Limit {
    what: "mass eccentricity",
    unit: "mm",
    min: 0.0,
    max: 10.0,
    min_inclusive: true,
};
/// A roughness level per order (wheel or rail), dB re 1 µm.
pub const ROUGHNESS_DB: Limit = Limit {
    what: "roughness level",
    unit: "dB re 1 µm",
    min: -60.0,
    max: 40.0,
    min_inclusive: true,
};
/// An alarm level an order's growth is timed to, dB re 1 µm (rms).
pub const ALARM_DB: Limit = Limit { what: "alarm level", unit: "dB re 1 µm", min: -60.0, max: 100.0, min_inclusive: true };
/// The wear coefficient K_w of the paper's equation (2), kg/(N·m).
pub const WEAR_COEFFICIENT: Limit = Limit {
    what: "wear coefficient K_w",
    unit: "kg/(N·m)",
    min: 0.0,
    max: 1e-3,
    min_inclusive: false,
};
/// The wear band width b_w, mm.
pub const BAND_WIDTH_MM: Limit = Limit {
    what: "wear band width",
    unit: "mm",
    min: 0.0,
    max: 200.0,
    min_inclusive: false,
};
/// The mean traction creepage of a run (dimensionless).
pub const TRACTION_CREEPAGE: Limit = Limit {
    what: "traction creepage",
    unit: "",
    min: -0.1,
    max: 0.1,
    min_inclusive: true,
};
/// Distance run in a wear prediction, and its feedback step, km.
pub const DISTANCE_KM: Limit = Limit {
    what: "distance",
    unit: "km",
    min: 0.0,
    max: 2.0e6,
    min_inclusive: false,
};
/// Wheel revolutions simulated in one wear run (per step in feedback).
pub const REVOLUTIONS: Limit = Limit {
    what: "revolutions simulated",
    unit: "",
    min: 1.0,
    max: 400.0,
    min_inclusive: true,
};

/// Largest wheelset model file read (JSON), bytes: a model has tens of elements,
/// a few kilobytes; this leaves room for comments and long names.
pub const MAX_MODEL_FILE_BYTES: usize = 2_000_000;

/// Rejects a model file larger than [`MAX_MODEL_FILE_BYTES`] before it is read.
pub fn check_model_file_size(bytes: f64) -> Result<(), Error> {
    if bytes.is_finite() && bytes >= 0.0 && bytes <= MAX_MODEL_FILE_BYTES as f64 {
        Ok(())
    } else {
        Err(Error::new("model", format!("model file is {bytes} bytes; the limit is {MAX_MODEL_FILE_BYTES}")))
    }
}

/// How many constant frequencies one request may carry.
pub const MAX_FREQUENCIES: usize = 8;

/// Operations (multiply-adds of the solvers) this project's machine does per
/// second natively (release build): measured on the wheel–track run, 1.6e9 both on
/// smooth rails (0.9 µs per step of 16 coordinates) and rough ones (5 µs). The
/// page's WebAssembly in a Worker runs about half as fast (docs/hardening.md,
/// "Work per job"). Used only to say how long a refused job would have taken.
pub const OPERATIONS_PER_SECOND: f64 = 1.6e9;

/// The work one job may do, in the solvers' operations (docs/hardening.md, "Work
/// per job"). Each job estimates its work before it starts and is refused above
/// its budget, with the estimate, the budget and what to change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// The job in words: "wear prediction".
    pub job: &'static str,
    /// Most operations.
    pub max_operations: f64,
}

/// One wear prediction at one speed (`wear`, each polygon's prediction): 4e9
/// operations, about 2.5 s natively. The README's and the page's predictions take
/// at most 3e8; `wear --speed-kmh 1` (1.7e10) and `--time-step-s 1e-7` (1.1e10) are above.
pub const WEAR_BUDGET: Budget = Budget { job: "wear prediction", max_operations: 4e9 };
/// A wear sweep over speeds (`wear-sweep`, the page's sweep): 1.6e10 operations,
/// about 10 s natively. The page's default sweep (111 speeds in paper mode) takes
/// 6.3e9 at 920 mm, 1.03e10 at 1500 mm; the README's feedback sweep in the time
/// domain 2.7e10 (use the frequency engine: 1.2e9).
pub const SWEEP_BUDGET: Budget = Budget { job: "wear sweep", max_operations: 1.6e10 };
/// The page's polygons job: a prediction and a 0.5 s wheel–track run at each of up
/// to 8 speeds, 1.6e10 operations in all (each prediction also within [`WEAR_BUDGET`]).
pub const POLYGONS_BUDGET: Budget = Budget { job: "polygons job", max_operations: 1.6e10 };
/// One wheel–track run (`transient`, the run beside each polygon): 1e10
/// operations, about 6 s natively: the longest run the core allows (20 s of
/// simulated time) at the default step on rough rails is 8e9; its default run,
/// 0.5 s, is 2e8; 20 s at 1e-5 s (1.6e10) is refused. The histories it keeps and
/// writes grow with it (about 200 bytes per step).
pub const TRANSIENT_BUDGET: Budget = Budget { job: "wheel–track run", max_operations: 1e10 };
/// A Campbell diagram or a modes list (`campbell`, `modes`, the wheelset panel):
/// 8e9 operations, about 5 s natively. The README's diagram takes 3e7, the page's
/// panel 4e7; 1000 speeds of 60 modes on a 60-element model 1.1e11.
pub const CAMPBELL_BUDGET: Budget = Budget { job: "Campbell diagram", max_operations: 8e9 };
/// Most rows of a critical-diameter table (`critical-diameters`, the calculator's
/// table): one row per order and constant frequency, at most [`MAX_FREQUENCIES`]
/// frequencies of 200 orders each ([`ORDER`]).
pub const MAX_CRITICAL_DIAMETER_ROWS: usize = MAX_FREQUENCIES * ORDER.max as usize;

/// A large count in words: "987,654", "10.9 million", "1.70e10".
pub fn count_text(x: f64) -> String {
    if !x.is_finite() {
        return fmt_num(x);
    }
    if x < 1e6 {
        let s = format!("{:.0}", x.round());
        let (sign, digits) = s.split_at(if s.starts_with('-') { 1 } else { 0 });
        let mut out = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                out.push(',');
            }
            out.push(c);
        }
        format!("{sign}{out}")
    } else if x < 1e9 {
        format!("{:.3} million", x / 1e6).replace(".000 ", " ")
    } else {
        format!("{x:.2e}")
    }
}

/// Seconds in words, rounded: "0.3 s", "12 s", "6 min".
pub fn seconds_text(s: f64) -> String {
    if s < 10.0 {
        format!("{:.1} s", s)
    } else if s < 120.0 {
        format!("{:.0} s", s)
    } else {
        format!("{:.0} min", s / 60.0)
    }
}

impl Budget {
    /// Refuses `estimate_operations` above the budget: the error (kind
    /// limit_exceeded, on `field`) says `what` the job would do, its operations and
    /// time against the budget's, and `advice`.
    pub fn check(&self, field: &str, estimate_operations: f64, what: &str, advice: &str) -> Result<(), Error> {
        if estimate_operations.is_finite() && estimate_operations <= self.max_operations {
            return Ok(());
        }
        Err(Error::limit(
            field,
            format!(
                "{what}: about {} operations (some {} of computing), more than the {} ({}) one {} may take; {advice}",
                count_text(estimate_operations),
                seconds_text(estimate_operations / OPERATIONS_PER_SECOND),
                count_text(self.max_operations),
                seconds_text(self.max_operations / OPERATIONS_PER_SECOND),
                self.job
            ),
        ))
    }
}

fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 {
            "infinity".to_string()
        } else {
            "-infinity".to_string()
        }
    } else if x != 0.0 && !(1e-6..1e16).contains(&x.abs()) {
        // Huge and tiny values in exponent form ("1e308", "1e-300"), not hundreds of digits.
        format!("{x:e}")
    } else {
        // Shortest representation that round-trips, without a trailing ".0".
        let s = format!("{x}");
        s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
    }
}

/// A number as messages echo it: as [`Limit::check`] does, huge and tiny values in
/// exponent form ("1e308" rather than 309 digits).
pub fn number_text(x: f64) -> String {
    fmt_num(x)
}

impl Limit {
    /// The range as the command line's help gives it, without the unit: "300 to 1500"
    /// (from `min` inclusive), "above 0, at most 5000". Help texts are written from it.
    pub fn help_range(&self) -> String {
        if self.min_inclusive {
            format!("{} to {}", fmt_num(self.min), fmt_num(self.max))
        } else {
            format!("above {}, at most {}", fmt_num(self.min), fmt_num(self.max))
        }
    }

    /// "between 300 and 1500 mm", "above 0 and at most 600 km/h".
    pub fn range_text(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        if self.min_inclusive {
            format!(
                "between {} and {}{unit}",
                fmt_num(self.min),
                fmt_num(self.max)
            )
        } else {
            format!(
                "above {} and at most {}{unit}",
                fmt_num(self.min),
                fmt_num(self.max)
            )
        }
    }

    /// Checks a number against this limit; `field` is the machine name reported back.
    pub fn check(&self, field: &str, value: f64) -> Result<f64, Error> {
        let low_ok = if self.min_inclusive {
            value >= self.min
        } else {
            value > self.min
        };
        if value.is_finite() && low_ok && value <= self.max {
            Ok(value)
        } else {
            Err(Error::new(
                field,
                format!(
                    "{} must be {}, got {}",
                    self.what,
                    self.range_text(),
                    fmt_num(value)
                ),
            ))
        }
    }

    /// Parses text typed by a user ([`parse_number`]: a decimal point or one
    /// decimal comma, "880,5"), then checks it.
    pub fn parse(&self, field: &str, text: &str) -> Result<f64, Error> {
        let t = text.trim();
        if t.is_empty() {
            return Err(Error::new(
                field,
                format!(
                    "{} is missing: enter a number {}",
                    self.what,
                    self.range_text()
                ),
            ));
        }
        let value: f64 = parse_number(t).ok_or_else(|| {
            Error::new(
                field,
                format!(
                    "{} must be a number {}, got '{}'",
                    self.what,
                    self.range_text(),
                    clip(t)
                ),
            )
        })?;
        self.check(field, value)
    }

    /// Parses a whole number (orders) and checks it.
    pub fn parse_integer(&self, field: &str, text: &str) -> Result<u32, Error> {
        let v = self.parse(field, text)?;
        if v.fract() != 0.0 {
            return Err(Error::new(
                field,
                format!(
                    "{} must be a whole number {}, got {}",
                    self.what,
                    self.range_text(),
                    fmt_num(v)
                ),
            ));
        }
        Ok(v as u32)
    }
}

/// Parses "START:STOP:COUNT" (a sweep of speeds, for example "240:350:111"):
/// COUNT evenly spaced values from START up to STOP inclusive. START and STOP are
/// each checked against `limit`, COUNT against `counts` (min, max); with COUNT 1
/// the sweep is START alone. The one rule for every START:STOP:COUNT people type;
/// `plural` names the values in messages ("speeds", "frequencies").
pub fn parse_steps(field: &str, text: &str, limit: &Limit, counts: (usize, usize), example: &str, plural: &str) -> Result<Vec<f64>, Error> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let unit = if limit.unit.is_empty() { String::new() } else { format!(" in {}", limit.unit) };
    if parts.len() != 3 {
        return Err(Error::new(field, format!("give START:STOP:COUNT{unit}, for example {example}, got '{}'", clip(text))));
    }
    let start = limit.parse(field, parts[0])?;
    let stop = limit.parse(field, parts[1])?;
    let (lo, hi) = counts;
    let n: usize = parts[2]
        .parse()
        .map_err(|_| Error::new(field, format!("COUNT must be a whole number from {lo} to {hi}, got '{}'", clip(parts[2]))))?;
    if !(lo..=hi).contains(&n) {
        return Err(Error::new(field, format!("the number of {plural} must be between {lo} and {hi}, got {n}")));
    }
    if n == 1 {
        return Ok(vec![start]);
    }
    if stop <= start {
        return Err(Error::new(
            field,
            format!("the {plural} must rise from START to STOP, got {} to {}{}", fmt_num(start), fmt_num(stop), if limit.unit.is_empty() { String::new() } else { format!(" {}", limit.unit) }),
        ));
    }
    Ok((0..n).map(|i| start + (stop - start) * i as f64 / (n - 1) as f64).collect())
}

/// Reads a number as people type it: Rust's float syntax ("880.5", "1e-4", "-3")
/// or the same with one decimal comma instead of the point ("880,5", "-0,25",
/// "1,5e-3"): one comma, no point, a digit after the comma, only digits and a
/// sign before it; the numeric keypads of German and French phones and their
/// spreadsheets write numbers so. None for anything else, a thousands separator
/// included ("1.234,5", "1,234.5"). Infinities and NaN are read; a [`Limit`]
/// rejects them.
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim();
    if let Ok(v) = t.parse::<f64>() {
        return Some(v);
    }
    let (int, frac) = t.split_once(',')?;
    let digits = int.strip_prefix(['+', '-']).unwrap_or(int);
    if t.contains('.') || frac.contains(',') || !digits.bytes().all(|b| b.is_ascii_digit()) || !frac.starts_with(|c: char| c.is_ascii_digit()) {
        return None;
    }
    format!("{int}.{frac}").parse().ok()
}

/// A list as typed, split by the one rule for every list field (frequencies,
/// speeds, alarm levels): when the text holds a semicolon, semicolons separate the
/// items and a comma is a decimal comma ("580,5; 300"); otherwise commas separate
/// them ("580, 300", "580,300"). Line breaks always separate; items are trimmed
/// and empty ones dropped.
#[derive(Debug, Clone, PartialEq)]
pub struct ListText<'a> {
    pub items: Vec<&'a str>,
    /// Whether semicolons separate (and commas are decimal commas).
    pub by_semicolon: bool,
    text: &'a str,
}

/// Splits a typed list by the rule of [`ListText`].
pub fn split_list(text: &str) -> ListText<'_> {
    let by_semicolon = text.contains(';');
    let sep: &[char] = if by_semicolon { &[';', '\n', '\r'] } else { &[',', '\n', '\r'] };
    let items = text.split(sep).map(str::trim).filter(|p| !p.is_empty()).collect();
    ListText { items, by_semicolon, text }
}

impl ListText<'_> {
    /// The first comma between two digits when commas separate ("580,5"): the digits
    /// either side.
    fn glued(&self) -> Option<(&str, &str)> {
        if self.by_semicolon {
            return None;
        }
        let b = self.text.as_bytes();
        let i = (1..b.len().saturating_sub(1)).find(|&i| b[i] == b',' && b[i - 1].is_ascii_digit() && b[i + 1].is_ascii_digit())?;
        let start = self.text[..i].char_indices().rev().find(|(_, c)| !c.is_ascii_digit()).map_or(0, |(k, c)| k + c.len_utf8());
        let end = self.text[i + 1..].find(|c: char| !c.is_ascii_digit()).map_or(self.text.len(), |k| i + 1 + k);
        Some((&self.text[start..i], &self.text[i + 1..end]))
    }

    /// The list as it reads with a decimal comma at every comma between two digits
    /// and ';' between the items: "580,5; 300".
    fn with_semicolons(&self) -> String {
        let mut items: Vec<String> = Vec::new();
        // Whether the last item ends in a digit right before a comma, with no decimal comma yet.
        let mut open = false;
        for p in self.text.split(',') {
            match items.last_mut() {
                Some(last) if open && p.starts_with(|c: char| c.is_ascii_digit()) => {
                    last.push(',');
                    last.push_str(p.trim_end());
                    open = false;
                }
                _ => {
                    items.push(p.trim().to_string());
                    open = p.ends_with(|c: char| c.is_ascii_digit());
                }
            }
        }
        items.retain(|s| !s.is_empty());
        if items.len() == 1 {
            format!("{};", items[0])
        } else {
            items.join("; ")
        }
    }

    /// When commas separate and one sits between two digits ("580,5"), the advice
    /// for a decimal comma, to end an error about this list with.
    pub fn decimal_comma_advice(&self) -> Option<String> {
        let (a, b) = self.glued()?;
        Some(format!("for a decimal comma, separate values with ';' ({}) or type {a}.{b}", clip(&self.with_semicolons())))
    }

    /// A list that mixes ", " between items with a comma between two digits
    /// ("240, 262,5, 335") cannot be read either way without guessing: the error
    /// that says both readings.
    pub fn ambiguity(&self, field: &str) -> Option<Error> {
        let (a, b) = self.glued()?;
        let spaced = self.text.as_bytes().windows(2).any(|w| w[0] == b',' && (w[1] as char).is_whitespace());
        spaced.then(|| {
            Error::new(
                field,
                format!(
                    "'{a},{b}' could be one value or two: {}; for two values, write {a}, {b}",
                    self.decimal_comma_advice().unwrap_or_default()
                ),
            )
        })
    }

    /// `e` with the decimal-comma advice added when the list, read with decimal
    /// commas ("580,5; 300" for "580,5,300"), is one `reads` accepts: an error that
    /// a decimal comma may have caused.
    pub fn advise(&self, mut e: Error, reads: impl Fn(&str) -> bool) -> Error {
        if let Some(a) = self.decimal_comma_advice().filter(|_| reads(&self.with_semicolons())) {
            e.message = format!("{}; {a}", e.message);
        }
        e
    }
}

/// Parses a list of numbers of one quantity, 1 to `max` of them, by the rule of
/// [`split_list`] (spaces also separate numbers), each checked against `limit`;
/// `plural` names them ("constant frequencies"). An error on a list whose commas
/// could be decimal commas ends with how to type those ([`ListText::advise`]).
pub fn parse_numbers(field: &str, text: &str, limit: &Limit, max: usize, plural: &str) -> Result<Vec<f64>, Error> {
    let list = split_list(text);
    if let Some(e) = list.ambiguity(field) {
        return Err(e);
    }
    let parts: Vec<&str> = list.items.iter().flat_map(|p| p.split_whitespace()).collect();
    if parts.is_empty() {
        return Err(Error::new(
            field,
            format!("{} is missing: enter one or more values {}", limit.what, limit.range_text()),
        ));
    }
    let reads = |t: &str| parse_numbers(field, t, limit, max, plural).is_ok();
    if parts.len() > max {
        let want = if max == 1 { format!("give one {plural}") } else { format!("give 1 to {max} {plural}") };
        return Err(list.advise(Error::new(field, format!("{want}, got {}", parts.len())), reads));
    }
    parts.iter().map(|p| limit.parse(field, p).map_err(|e| list.advise(e, reads))).collect()
}

/// Shortens echoed user text so that a pasted megabyte does not become the message.
pub fn clip(text: &str) -> String {
    const MAX: usize = 40;
    if text.chars().count() <= MAX {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX).collect();
        format!("{head}…")
    }
}

/// An example range people would type for this quantity ("830-920 mm"): the
/// wheel's life for diameters, the danger map's speeds, the paper's orders; else
/// the quantity's own bounds.
fn range_example(limit: &Limit) -> String {
    let (a, b) = match (limit.what, limit.unit) {
        (_, "mm") => ("830", "920"),
        (_, "km/h") => ("200", "380"),
        ("polygon order", _) => ("15", "30"),
        _ => return format!("{}-{}{}", fmt_num(limit.min), fmt_num(limit.max), unit_suffix(limit)),
    };
    format!("{a}-{b}{}", unit_suffix(limit))
}

fn unit_suffix(limit: &Limit) -> String {
    if limit.unit.is_empty() { String::new() } else { format!(" {}", limit.unit) }
}

/// Splits "A-B", "A:B" or "A–B" on the first separator that is not a leading sign.
fn split_range(t: &str) -> Option<(&str, &str)> {
    let (i, c) = t.char_indices().skip(1).find(|&(_, c)| c == '-' || c == ':' || c == '–')?;
    Some((&t[..i], &t[i + c.len_utf8()..]))
}

/// Parses "A-B" or "A:B" (either order allowed; returned low, high) for a range of a
/// quantity, e.g. "830-920" mm. `what` names the range in messages, which give an
/// example with its unit and the allowed bounds of each end.
pub fn parse_range(
    limit: &Limit,
    field: &str,
    what: &str,
    text: &str,
) -> Result<(f64, f64), Error> {
    let t = text.trim();
    let Some((a, b)) = split_range(t) else {
        return Err(Error::new(
            field,
            format!("{what} must be two values FROM-TO like {}, each {}, got '{}'", range_example(limit), limit.range_text(), clip(t)),
        ));
    };
    let a = limit.parse(field, a)?;
    let b = limit.parse(field, b)?;
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    if lo == hi {
        return Err(Error::new(
            field,
            format!("{what} must span more than one value, like {}, got '{}'", range_example(limit), clip(t)),
        ));
    }
    Ok((lo, hi))
}

/// Parses an order range "N-M" (either order, returned low, high) or one order "N"
/// (returned (N, N)): whole numbers within [`ORDER`].
pub fn parse_order_range(field: &str, text: &str) -> Result<(u32, u32), Error> {
    let t = text.trim();
    let whole = |part: &str| -> Result<u32, Error> {
        let v = ORDER.parse(field, part).map_err(|e| Error::new(field, format!("{}; give N or N-M like 15-30", e.message)))?;
        if v.fract() != 0.0 {
            return Err(Error::new(field, format!("polygon orders must be whole numbers {}, like 15-30, got '{}'", ORDER.range_text(), clip(t))));
        }
        Ok(v as u32)
    };
    match split_range(t) {
        None => whole(t).map(|n| (n, n)),
        Some((a, b)) => {
            let (a, b) = (whole(a)?, whole(b)?);
            Ok((a.min(b), a.max(b)))
        }
    }
}

/// Parses a list of constant frequencies such as "580, 300" or "580,5; 300" (the
/// rule of [`split_list`]; spaces also separate), at most [`MAX_FREQUENCIES`].
pub fn parse_frequencies(field: &str, text: &str) -> Result<Vec<f64>, Error> {
    parse_numbers(field, text, &FREQUENCY_HZ, MAX_FREQUENCIES, "constant frequencies")
}

/// One constant frequency, typed where a job takes a single f1 (the fleet table). Read
/// by the same list rule as every f1 field ([`parse_frequencies`]): "580,300" is two
/// frequencies here too, and refused with how to type a decimal comma ("580,3;" or
/// 580.3), never silently 580.3 Hz.
pub fn parse_frequency(field: &str, text: &str) -> Result<f64, Error> {
    parse_numbers(field, text, &FREQUENCY_HZ, 1, "constant frequency").map(|v| v[0])
}

/// Checks a list of frequencies given as numbers (the JSON interface).
pub fn check_frequencies(field: &str, values: &[f64]) -> Result<Vec<f64>, Error> {
    if values.is_empty() || values.len() > MAX_FREQUENCIES {
        return Err(Error::new(
            field,
            format!(
                "give between 1 and {MAX_FREQUENCIES} constant frequencies, got {}",
                values.len()
            ),
        ));
    }
    values
        .iter()
        .map(|&v| FREQUENCY_HZ.check(field, v))
        .collect()
}

#[cfg(test)]
mod tests {

    #[test]
    fn every_start_stop_count_follows_one_rule() {
        let p = |t: &str, counts| parse_steps("speeds", t, &SPEED_KMH, counts, "240:350:111", "speeds");
        assert_eq!(p("240:350:111", (1, 400)).unwrap().len(), 111);
        assert_eq!(p("240:350:111", (1, 400)).unwrap()[1], 241.0);
        assert_eq!(p(" 100 : 300 : 3 ", (2, 10)).unwrap(), vec![100.0, 200.0, 300.0]);
        assert_eq!(p("250:250:1", (1, 10)).unwrap(), vec![250.0]);
        let msg = |t: &str, counts| p(t, counts).unwrap_err().message;
        assert_eq!(msg("240:350", (1, 400)), "give START:STOP:COUNT in km/h, for example 240:350:111, got '240:350'");
        assert_eq!(msg("350:240:10", (1, 400)), "the speeds must rise from START to STOP, got 350 to 240 km/h");
        assert_eq!(msg("240:350:1", (2, 400)), "the number of speeds must be between 2 and 400, got 1");
        assert_eq!(msg("240:350:100000", (1, 400)), "the number of speeds must be between 1 and 400, got 100000");
        assert_eq!(msg("240:350:x", (1, 400)), "COUNT must be a whole number from 1 to 400, got 'x'");
        // START and STOP are each checked against the quantity's range, at once.
        assert_eq!(msg("240:700:10", (1, 400)), "speed must be between 1 and 600 km/h, got 700");
        assert_eq!(msg("a:350:10", (1, 400)), "speed must be a number between 1 and 600 km/h, got 'a'");
        // The field is the error's, never repeated in its message.
        assert!(p("350:240:10", (1, 400)).unwrap_err().field == "speeds");
    }

    use super::*;

    #[test]
    fn message_names_field_range_and_value() {
        let e = DIAMETER_MM.check("diameter_mm", 9200.0).unwrap_err();
        assert_eq!(
            e.message,
            "wheel diameter must be between 300 and 1500 mm, got 9200"
        );
        assert_eq!(e.field, "diameter_mm");
    }

    #[test]
    fn rejects_nan_infinity_zero_negative() {
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -5.0] {
            assert!(SPEED_KMH.check("speed_kmh", v).is_err(), "{v}");
        }
        assert!(SPEED_KMH.check("speed_kmh", 300.0).is_ok());
        assert!(SPEED_KMH.parse("speed_kmh", "NaN").is_err());
        assert!(SPEED_KMH.parse("speed_kmh", "inf").is_err());
        let e = SPEED_KMH.parse("speed_kmh", "abc").unwrap_err();
        assert_eq!(
            e.message,
            "speed must be a number between 1 and 600 km/h, got 'abc'"
        );
        let e = SPEED_KMH.parse("speed_kmh", "  ").unwrap_err();
        assert!(e.message.contains("missing"), "{}", e.message);
    }

    #[test]
    fn ranges_accept_either_order() {
        assert_eq!(
            parse_range(&DIAMETER_MM, "d", "diameter range", "920-830").unwrap(),
            (830.0, 920.0)
        );
        assert_eq!(
            parse_range(&DIAMETER_MM, "d", "diameter range", "830:920").unwrap(),
            (830.0, 920.0)
        );
        assert!(parse_range(&DIAMETER_MM, "d", "diameter range", "830").is_err());
        assert!(parse_range(&DIAMETER_MM, "d", "diameter range", "830-830").is_err());
        assert!(parse_range(&DIAMETER_MM, "d", "diameter range", "100-920").is_err());
    }

    #[test]
    fn the_tolerance_rule_is_its_range_and_below_the_lowest_f1() {
        assert_eq!(check_tolerance("t", 5.0, &[580.0, 300.0]), Ok(5.0));
        assert_eq!(check_tolerance("t", 0.0, &[580.0]), Ok(0.0));
        assert_eq!(check_tolerance("t", 199.0, &[]), Ok(199.0), "no f1 checked: only the range");
        let below = check_tolerance("t", 149.999, &[580.0, 150.0]);
        assert_eq!(below, Ok(149.999), "just below the lowest f1");
        for (t, f, needle) in [
            (150.0, vec![580.0, 150.0], "smaller than the constant frequency (150 Hz), got 150 Hz"),
            (150.0, vec![100.0], "smaller than the constant frequency (100 Hz), got 150 Hz"),
            (250.0, vec![580.0], "between 0 and 200 Hz"),
            (-1.0, vec![580.0], "between 0 and 200 Hz"),
            (f64::NAN, vec![580.0], "frequency tolerance"),
        ] {
            let e = check_tolerance("tolerance_hz", t, &f).unwrap_err();
            assert_eq!(e.field, "tolerance_hz");
            assert!(e.message.contains(needle), "{t} against {f:?}: {}", e.message);
        }
    }

    #[test]
    fn help_ranges_say_the_limits() {
        assert_eq!(DIAMETER_MM.help_range(), "300 to 1500");
        assert_eq!(TOLERANCE_HZ.help_range(), "0 to 200");
        assert_eq!(FREQUENCY_HZ.help_range(), "above 0, at most 5000");
        assert_eq!(ROUGHNESS_DB.help_range(), "-60 to 40");
    }

    #[test]
    fn one_frequency_follows_the_list_rule() {
        // The same text means the same as in a list of f1 (issue 24).
        assert_eq!(parse_frequency("f", "580").unwrap(), 580.0);
        assert_eq!(parse_frequency("f", "580,3;").unwrap(), 580.3);
        assert_eq!(parse_frequency("f", "580.3").unwrap(), 580.3);
        assert_eq!(parse_frequencies("f", "580,300").unwrap(), vec![580.0, 300.0]);
        let e = parse_frequency("frequency_hz", "580,300").unwrap_err();
        assert!(e.message.starts_with("give one constant frequency, got 2; for a decimal comma"), "{}", e.message);
        assert!(e.message.contains("580.300"), "{}", e.message);
        assert!(parse_frequency("f", "").is_err() && parse_frequency("f", "0").is_err() && parse_frequency("f", "580; 300").is_err());
    }

    #[test]
    fn frequency_lists() {
        assert_eq!(
            parse_frequencies("f", "580, 300").unwrap(),
            vec![580.0, 300.0]
        );
        assert!(parse_frequencies("f", "").is_err());
        assert!(parse_frequencies("f", "580, x").is_err());
        assert!(parse_frequencies("f", &"1 ".repeat(9)).is_err());
    }

    #[test]
    fn typed_numbers_take_a_decimal_point_or_one_decimal_comma() {
        for (t, v) in [("880.5", 880.5), ("880,5", 880.5), (" 880,5 ", 880.5), ("-0,25", -0.25), ("+3,0", 3.0), (",5", 0.5), ("1,5e-3", 1.5e-3), ("920", 920.0)] {
            assert_eq!(parse_number(t), Some(v), "{t}");
        }
        for t in ["1.234,5", "1,234.5", "1,2,3", "5,", "a,5", "5,x", "", "1 234"] {
            assert_eq!(parse_number(t), None, "{t}");
        }
        assert_eq!(DIAMETER_MM.parse("diameter_mm", "880,5").unwrap(), 880.5);
        assert_eq!(ORDER.parse_integer("n", "20,0").unwrap(), 20);
        assert_eq!(
            DIAMETER_MM.parse("diameter_mm", "1.234,5").unwrap_err().message,
            "wheel diameter must be a number between 300 and 1500 mm, got '1.234,5'"
        );
        // The rules built on Limit::parse take it too.
        assert_eq!(parse_range(&DIAMETER_MM, "d", "diameter range", "830,5-920").unwrap(), (830.5, 920.0));
        assert_eq!(parse_steps("s", "240,5:250,5:2", &SPEED_KMH, (1, 10), "240:350:111", "speeds").unwrap(), vec![240.5, 250.5]);
    }

    #[test]
    fn lists_split_by_semicolons_when_there_is_one() {
        let l = split_list("580,5; 300\n 250");
        assert_eq!((l.items.clone(), l.by_semicolon), (vec!["580,5", "300", "250"], true));
        let l = split_list("580, 300,250");
        assert_eq!((l.items.clone(), l.by_semicolon), (vec!["580", "300", "250"], false));
        assert_eq!(parse_frequencies("f", "580,5; 300").unwrap(), vec![580.5, 300.0]);
        assert_eq!(parse_frequencies("f", "580,5;").unwrap(), vec![580.5]);
        assert_eq!(parse_frequencies("f", "580,300").unwrap(), vec![580.0, 300.0], "a URL's list");
        assert_eq!(parse_frequencies("f", "580 300").unwrap(), vec![580.0, 300.0]);
        assert_eq!(parse_frequencies("f", "580.5, 300").unwrap(), vec![580.5, 300.0]);
        // A comma list that fails where a decimal comma may be meant says how to type one.
        let e = parse_frequencies("f", "300,0").unwrap_err();
        assert_eq!(
            e.message,
            "constant frequency must be above 0 and at most 5000 Hz, got 0; for a decimal comma, separate values with ';' (300,0;) or type 300.0"
        );
        let e = parse_frequencies("f", "580,5,300,0").unwrap_err();
        assert!(e.message.ends_with("for a decimal comma, separate values with ';' (580,5; 300,0) or type 580.5"), "{}", e.message);
        let e = parse_frequencies("f", &"580,5,".repeat(5)).unwrap_err();
        assert!(e.message.starts_with("give 1 to 8 constant frequencies, got 10; for a decimal comma"), "{}", e.message);
        // Only where the decimal reading would be accepted: not for nine whole values.
        let speeds = |t: &str| parse_numbers("v", t, &SPEED_KMH, 8, "speeds");
        assert_eq!(speeds("100,200,300,400,500,600,700,800,900").unwrap_err().message, "give 1 to 8 speeds, got 9");
        assert!(speeds("262,5,335,0").unwrap_err().message.ends_with("(262,5; 335,0) or type 262.5"), "{}", speeds("262,5,335,0").unwrap_err().message);
        assert_eq!(parse_frequencies("f", "0,0").unwrap_err().message, "constant frequency must be above 0 and at most 5000 Hz, got 0");
        // No advice where no comma sits between digits.
        assert_eq!(parse_frequencies("f", "580, x").unwrap_err().message, "constant frequency must be a number above 0 and at most 5000 Hz, got 'x'");
        // Commas both ways in one list: neither reading is guessed.
        let e = parse_frequencies("f", "580, 300,5").unwrap_err();
        assert_eq!(
            e.message,
            "'300,5' could be one value or two: for a decimal comma, separate values with ';' (580; 300,5) or type 300.5; for two values, write 300, 5"
        );
        assert_eq!(e.field, "f");
        // Any text, none of it ASCII: an answer, never a panic.
        for t in ["µ5,3", "5,3µ, 2", "–1,5, 2", "€,€", ",", ";", "5,", ",5, 1,2"] {
            let _ = parse_frequencies("f", t);
            let _ = parse_numbers("v", t, &SPEED_KMH, 8, "speeds");
        }
        assert!(parse_frequencies("f", "µ5,3").unwrap_err().message.starts_with("constant frequency must be a number"));
    }

    #[test]
    fn integers() {
        assert_eq!(ORDER.parse_integer("n", "20").unwrap(), 20);
        assert!(ORDER.parse_integer("n", "20.5").is_err());
        assert!(ORDER.parse_integer("n", "0").is_err());
    }

    #[test]
    fn long_text_is_clipped() {
        let e = SPEED_KMH
            .parse("speed_kmh", &"x".repeat(10_000))
            .unwrap_err();
        assert!(e.message.len() < 200);
    }
}
