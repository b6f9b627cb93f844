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
/// Running speed. Above zero; 600 km/h is beyond any wheel-on-rail record (574.8 km/h).
pub const SPEED_KMH: Limit = Limit {
    what: "speed",
    unit: "km/h",
    min: 0.0,
    max: 600.0,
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

fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 {
            "infinity".to_string()
        } else {
            "-infinity".to_string()
        }
    } else {
        // Shortest representation that round-trips, without a trailing ".0".
        let s = format!("{x}");
        s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
    }
}

impl Limit {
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

    /// Parses text typed by a user, then checks it.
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
        let value: f64 = t.parse().map_err(|_| {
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
/// the sweep is START alone. The one rule for every START:STOP:COUNT people type.
pub fn parse_steps(field: &str, text: &str, limit: &Limit, counts: (usize, usize), example: &str) -> Result<Vec<f64>, Error> {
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
        return Err(Error::new(field, format!("the number of speeds must be between {lo} and {hi}, got {n}")));
    }
    if n == 1 {
        return Ok(vec![start]);
    }
    if stop <= start {
        return Err(Error::new(
            field,
            format!("the speeds must rise from START to STOP, got {} to {}{}", fmt_num(start), fmt_num(stop), if limit.unit.is_empty() { String::new() } else { format!(" {}", limit.unit) }),
        ));
    }
    Ok((0..n).map(|i| start + (stop - start) * i as f64 / (n - 1) as f64).collect())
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

/// Parses "A-B" or "A:B" (either order allowed; returned low, high) for a range of a
/// quantity, e.g. "830-920" mm. `what` names the range in messages.
pub fn parse_range(
    limit: &Limit,
    field: &str,
    what: &str,
    text: &str,
) -> Result<(f64, f64), Error> {
    let t = text.trim();
    // Split on the first '-' or ':' that is not a leading sign.
    let split = t
        .char_indices()
        .skip(1)
        .find(|&(_, c)| c == '-' || c == ':' || c == '–')
        .map(|(i, c)| (i, c.len_utf8()));
    let Some((i, w)) = split else {
        return Err(Error::new(
            field,
            format!(
                "{what} must be two values like 830-920 ({}), got '{}'",
                limit.unit,
                clip(t)
            ),
        ));
    };
    let a = limit.parse(field, &t[..i])?;
    let b = limit.parse(field, &t[i + w..])?;
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    if lo == hi {
        return Err(Error::new(
            field,
            format!("{what} must span more than one value, got {}", clip(t)),
        ));
    }
    Ok((lo, hi))
}

/// Parses a list of constant frequencies such as "580, 300" (commas, semicolons or spaces).
pub fn parse_frequencies(field: &str, text: &str) -> Result<Vec<f64>, Error> {
    let parts: Vec<&str> = text
        .split([',', ';', ' ', '\t', '\n'])
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .collect();
    if parts.is_empty() {
        return Err(Error::new(
            field,
            format!(
                "constant frequency is missing: enter one or more values {}",
                FREQUENCY_HZ.range_text()
            ),
        ));
    }
    if parts.len() > MAX_FREQUENCIES {
        return Err(Error::new(
            field,
            format!(
                "at most {MAX_FREQUENCIES} constant frequencies at once, got {}",
                parts.len()
            ),
        ));
    }
    parts.iter().map(|p| FREQUENCY_HZ.parse(field, p)).collect()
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
        let p = |t: &str, counts| parse_steps("speeds", t, &SPEED_KMH, counts, "240:350:111");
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
        assert_eq!(msg("240:700:10", (1, 400)), "speed must be above 0 and at most 600 km/h, got 700");
        assert_eq!(msg("a:350:10", (1, 400)), "speed must be a number above 0 and at most 600 km/h, got 'a'");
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
            "speed must be a number above 0 and at most 600 km/h, got 'abc'"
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
