//! Reading the small numeric CSV files people bring (profiles, fleets, field
//! records), and the one way a file that fails is reported (docs/inputs.md).
//!
//! **Bytes to text** ([`decode`]). The readers take the file's bytes: UTF-8 with
//! or without a byte-order mark, UTF-16 with its mark (little- or big-endian;
//! without one when every other byte of the start is zero), and a file that is
//! not valid UTF-8 as Windows-1252 (which holds Latin-1: `°`, `µ` of an old
//! Excel or a measuring device's export), with a note saying so. CR, LF and CRLF
//! line ends all count as line ends, and line numbers are the file's.
//!
//! **What is read.** A header line naming the columns, then rows, read by the
//! `csv` crate (RFC 4180: a cell in double quotes may hold the delimiter, `""` is
//! a quote, a quoted cell may span lines). The columns are separated by commas,
//! semicolons or tabs: the one of the three the header holds most often outside
//! quotes (ties: tab, then semicolon), or the one an Excel `sep=;` first line
//! names. A number may have a decimal comma instead of a point (`0,5`,
//! [`wheel_polygon_core::limits::parse_number`]): in a semicolon or tab file, and in a quoted
//! cell of a comma file; an unquoted `0,5` in a comma file is two cells, and the
//! report says so. Accepted as a spreadsheet writes them: blank lines and lines
//! of empty cells (`;;`), lines starting with `#` (before the header; after it,
//! only one that is not a row: an unquoted ID `#12` is data), trailing empty columns (`;;`
//! at the end of every line), and one units row right after the header
//! (`deg;µm`: no number in it, every cell a unit), which is skipped and noted,
//! its units added to the names of the columns that have none (`Angle` over `°`
//! is `angle_deg`). Column names are matched ignoring case, and spaces, hyphens
//! and brackets around a unit: `Diameter [mm]` is `diameter_mm`, `Speed (km/h)`
//! is `speed_kmh`, `Angle [°]` is `angle_deg`, `µm` is `um`. Two columns of the
//! same matched name are an error when the reader uses that name
//! ([`Table::column`]): never the first of them silently.
//!
//! **What a failed file says** ([`FileErrors`]): at most [`MAX_LINE_ERRORS`]
//! line errors (the first, with the file's own 1-based line numbers), then
//! "… and N more lines with errors", then one sentence on the likely cause when
//! the errors show one: decimal commas in a comma file, a thousands separator,
//! units in the cells, text in a numeric column, empty cells, rows that do not
//! match the header, a missing or misspelt header, columns separated by spaces.
//! Every error carries the reader's field (`profile`, `fleet`, `records`), so the
//! page shows them under the file.

use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{clip, parse_number};

/// Largest file accepted, in bytes.
pub const MAX_BYTES: usize = 10 * 1024 * 1024;
/// Most data rows accepted.
pub const MAX_ROWS: usize = 200_000;
/// Line errors a failed file lists; the rest are counted.
pub const MAX_LINE_ERRORS: usize = 5;

/// A parsed table: the header's column names (trimmed, lower case) and the data
/// rows, each with its line number.
#[derive(Debug, Clone)]
pub struct Table {
    pub columns: Vec<String>,
    /// The columns' names as compared ([`normalise`]), with a units row's unit
    /// added to a name that has none.
    pub keys: Vec<String>,
    pub rows: Vec<Row>,
    /// The column delimiter found: ',', ';' or '\t'.
    pub delimiter: char,
    /// The header's line in the file.
    pub header_line: u64,
    /// What the reader did that a user should know (a units row skipped, the
    /// file read as Windows-1252).
    pub notes: Vec<String>,
    field: String,
    /// Values in the first row that did not match the header's width, if any.
    first_row_width: Option<usize>,
}

#[derive(Debug, Clone)]
pub struct Row {
    pub line: u64,
    pub cells: Vec<String>,
}

/// A column name as compared: lower case; spaces, hyphens, dots and brackets
/// as one '_'; '/' dropped; µ as u, ° as deg. `Diameter [mm]` is `diameter_mm`,
/// `Speed (km/h)` is `speed_kmh`, `Angle [°]` is `angle_deg`.
pub fn normalise(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        match c {
            ' ' | '-' | '.' | '_' | '\u{a0}' | '[' | ']' | '(' | ')' | '{' | '}' => {
                if !out.is_empty() && !out.ends_with('_') {
                    out.push('_');
                }
            }
            '/' => {}
            'µ' | 'μ' => out.push('u'),
            '°' => out.push_str("deg"),
            c => out.extend(c.to_lowercase()),
        }
    }
    out.trim_end_matches('_').to_string()
}

/// Edit distance of two short names (for a misspelt column).
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, &cb) in b.iter().enumerate() {
            cur.push((prev[j] + usize::from(ca != cb)).min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

impl Table {
    /// Index of a column by name (see [`normalise`]), if the header has it (the
    /// first, when two have the name: [`Table::column`] refuses that).
    pub fn find(&self, name: &str) -> Option<usize> {
        let want = normalise(name);
        self.columns.iter().position(|c| c == name).or_else(|| self.keys.iter().position(|c| *c == want))
    }

    /// Index of the column named `name`, if any; an error naming both columns when
    /// two have that name once normalised (`Order` and `order`, `diameter_mm` and
    /// `Diameter [mm]`): the reader cannot tell which one is meant.
    pub fn column(&self, name: &str) -> Result<Option<usize>, Errors> {
        let Some(i) = self.find(name) else { return Ok(None) };
        self.unique(i)?;
        Ok(Some(i))
    }

    /// Ok when no other column has column `i`'s name; otherwise the error naming both.
    pub fn unique(&self, i: usize) -> Result<(), Errors> {
        match (0..self.keys.len()).find(|&j| j != i && !self.keys[i].is_empty() && self.keys[j] == self.keys[i]) {
            None => Ok(()),
            Some(j) => {
                let (a, b) = (i.min(j), i.max(j));
                Err(Error::new(
                    &self.field,
                    format!(
                        "line {}: columns {} ('{}') and {} ('{}') both name '{}': delete or rename one (the file does not say which to use)",
                        self.header_line,
                        a + 1,
                        clip(&self.columns[a]),
                        b + 1,
                        clip(&self.columns[b]),
                        clip(&self.keys[a])
                    ),
                )
                .into())
            }
        }
    }

    /// A units row's cells: each unit is added to the name of a column that does
    /// not end in it already (`angle` over `°` is `angle_deg`).
    fn apply_units(&mut self, units: &[String]) {
        for (key, unit) in self.keys.iter_mut().zip(units) {
            let u = normalise(unit);
            if !u.is_empty() && *key != u && !key.ends_with(&format!("_{u}")) {
                *key = if key.is_empty() { u } else { format!("{key}_{u}") };
            }
        }
    }

    /// Indices of required columns, or one error naming every missing one, what the
    /// header has, `expected` (the header wanted, "wheel_id,diameter_mm,speed_kmh")
    /// and the likely cause.
    pub fn require(&self, names: &[&str], expected: &str) -> Result<Vec<usize>, Errors> {
        let found: Vec<Option<usize>> = names.iter().map(|n| self.column(n)).collect::<Result<_, _>>()?;
        if found.iter().all(Option::is_some) {
            return Ok(found.into_iter().flatten().collect());
        }
        let missing: Vec<&str> = names.iter().zip(&found).filter(|(_, f)| f.is_none()).map(|(n, _)| *n).collect();
        let list: Vec<String> = missing.iter().map(|n| format!("'{n}'")).collect();
        let s = if missing.len() == 1 { "" } else { "s" };
        Err(self.missing(&format!("column{s} {}", list.join(", ")), &missing, expected))
    }

    /// The error for a header without `wanted` (words: "a column 'angle_deg' or
    /// 'arc_mm'"), whose names are `names`, with what it has and the likely cause.
    pub fn missing(&self, wanted: &str, names: &[&str], expected: &str) -> Errors {
        let mut e = vec![Error::new(
            &self.field,
            format!(
                "line {}: the header has no {wanted} (found: {}); expected {expected}",
                self.header_line,
                clip(&joined(&self.columns, self.delimiter))
            ),
        )];
        if let Some(cause) = self.header_cause(names) {
            e.push(Error::new(&self.field, cause));
        }
        Errors(e)
    }

    /// Why the header lacks a column, when it shows.
    fn header_cause(&self, names: &[&str]) -> Option<String> {
        if !self.columns.is_empty() && self.columns.iter().all(|c| parse_number(c).is_some()) {
            return Some(format!(
                "Likely cause: the file has no header line: line {} holds numbers, but the first line must name the columns.",
                self.header_line
            ));
        }
        if self.columns.len() == 1 {
            let h = &self.columns[0];
            if self.first_row_width.is_some_and(|n| n > 1) {
                return Some(format!(
                    "Likely cause: line {} ('{}') is read as the header but names one column while the rows have more: is it a title? The header must be the first line that is not blank or a '#' comment.",
                    self.header_line,
                    clip(h)
                ));
            }
            if h.contains('|') {
                return Some("Likely cause: the columns are separated by '|': separate them with commas, semicolons or tabs.".into());
            }
            if h.split_whitespace().count() > 1 {
                return Some("Likely cause: the columns are separated by spaces: separate them with commas, semicolons or tabs.".into());
            }
        }
        for n in names {
            let want = normalise(n);
            if let Some(c) = self.columns.iter().find(|c| {
                let have = normalise(c);
                // A column that is one of the names wanted is not a misspelling of another.
                !have.is_empty() && !names.iter().any(|m| normalise(m) == have) && distance(&have, &want) <= 2.max(want.chars().count() / 5)
            }) {
                return Some(format!("Likely cause: a misspelt column name: '{}' for '{n}'?", clip(c)));
            }
        }
        None
    }
}

/// Column names as a message shows them: joined by the file's delimiter (a tab as ", ").
fn joined(columns: &[String], delimiter: char) -> String {
    if delimiter == '\t' {
        columns.join(", ")
    } else {
        columns.join(&delimiter.to_string())
    }
}

/// Rejects a table file of `bytes` before it is read: `what` names the file.
pub fn check_size(field: &str, what: &str, bytes: f64) -> Result<(), Error> {
    if bytes.is_finite() && bytes >= 0.0 && bytes <= MAX_BYTES as f64 {
        Ok(())
    } else {
        Err(Error::new(field, format!("{what} file is {bytes} bytes; the limit is {MAX_BYTES} bytes")))
    }
}

/// The delimiter of a header line: the most frequent of tab, ';' and ',' outside
/// quotes (ties: tab, then ';'); ',' when it has none.
fn delimiter_of(header: &str) -> char {
    let mut quoted = false;
    let (mut tabs, mut semis, mut commas) = (0, 0, 0);
    for c in header.chars() {
        match c {
            '"' => quoted = !quoted,
            '\t' if !quoted => tabs += 1,
            ';' if !quoted => semis += 1,
            ',' if !quoted => commas += 1,
            _ => {}
        }
    }
    if tabs > 0 && tabs >= semis && tabs >= commas {
        '\t'
    } else if semis > 0 && semis >= commas {
        ';'
    } else {
        ','
    }
}

/// Windows-1252's characters for the bytes 0x80–0x9F, as the WHATWG Encoding
/// Standard maps them (index-windows-1252; the five bytes it leaves undefined map
/// to the C1 control of the same number, as browsers do). Every other byte is
/// the Unicode character of the same number (ISO-8859-1).
const WINDOWS_1252_80_9F: [char; 32] = [
    '\u{20AC}', '\u{0081}', '\u{201A}', '\u{0192}', '\u{201E}', '\u{2026}', '\u{2020}', '\u{2021}', '\u{02C6}', '\u{2030}', '\u{0160}',
    '\u{2039}', '\u{0152}', '\u{008D}', '\u{017D}', '\u{008F}', '\u{0090}', '\u{2018}', '\u{2019}', '\u{201C}', '\u{201D}', '\u{2022}',
    '\u{2013}', '\u{2014}', '\u{02DC}', '\u{2122}', '\u{0161}', '\u{203A}', '\u{0153}', '\u{009D}', '\u{017E}', '\u{0178}',
];

/// Bytes read as Windows-1252 (which includes Latin-1's printable characters).
fn windows_1252(bytes: &[u8]) -> String {
    bytes
        .iter()
        .map(|&b| if (0x80..0xA0).contains(&b) { WINDOWS_1252_80_9F[usize::from(b - 0x80)] } else { char::from(b) })
        .collect()
}

/// UTF-16 code units, little- or big-endian; an unpaired surrogate or an odd last
/// byte reads as U+FFFD (a cell holding it is then "not a number").
fn utf16(bytes: &[u8], little_endian: bool) -> String {
    let units = bytes.chunks(2).map(|c| match (c, little_endian) {
        ([a, b], true) => u16::from_le_bytes([*a, *b]),
        ([a, b], false) => u16::from_be_bytes([*a, *b]),
        _ => 0xFFFD,
    });
    char::decode_utf16(units).map(|r| r.unwrap_or('\u{FFFD}')).collect()
}

/// Whether bytes without a byte-order mark look like UTF-16 text: among the first
/// 200 bytes, every other one zero (ASCII text in UTF-16). Some(true) little-endian.
fn utf16_without_bom(bytes: &[u8]) -> Option<bool> {
    let head = &bytes[..bytes.len().min(200) & !1];
    if head.len() < 4 {
        return None;
    }
    let zeros = |odd: usize| head.iter().skip(odd).step_by(2).filter(|&&b| b == 0).count();
    let half = head.len() / 2;
    if zeros(1) * 10 >= half * 9 && zeros(0) == 0 {
        Some(true)
    } else if zeros(0) * 10 >= half * 9 && zeros(1) == 0 {
        Some(false)
    } else {
        None
    }
}

/// A file's bytes as text, and how they were read when it was not plain UTF-8:
/// UTF-8 with or without a byte-order mark; UTF-16 little- or big-endian with its
/// mark (Excel's "Unicode text"), or without one when every other byte of its
/// start is zero; anything else that is not valid UTF-8 as Windows-1252, the
/// Western-European code page Excel and older measuring software write (its
/// printable characters include all of Latin-1's: ° µ ä é). No library: the
/// standard library's UTF-8 and UTF-16 decoders and the 32-entry WHATWG table
/// above (docs/inputs.md, "Encodings"). `what` names the file ("profile"), and
/// the error is under `field`. Too large a file is refused before it is decoded.
pub fn decode<'a>(field: &str, what: &str, bytes: &'a [u8]) -> Result<(std::borrow::Cow<'a, str>, Option<String>), Errors> {
    use std::borrow::Cow;
    check_size(field, what, bytes.len() as f64)?;
    let (text, note): (Cow<str>, Option<String>) = if let Some(rest) = bytes.strip_prefix(b"\xEF\xBB\xBF") {
        match std::str::from_utf8(rest) {
            Ok(t) => (Cow::Borrowed(t), None),
            Err(e) => {
                return Err(Error::new(
                    field,
                    format!(
                        "the {what} file starts with UTF-8's byte-order mark but byte {} is not UTF-8: save it again as 'CSV UTF-8'",
                        e.valid_up_to() + 4
                    ),
                )
                .into())
            }
        }
    } else if let Some(rest) = bytes.strip_prefix(b"\xFF\xFE") {
        (Cow::Owned(utf16(rest, true)), Some("the file is UTF-16 (little-endian) text: read as such".to_string()))
    } else if let Some(rest) = bytes.strip_prefix(b"\xFE\xFF") {
        (Cow::Owned(utf16(rest, false)), Some("the file is UTF-16 (big-endian) text: read as such".to_string()))
    } else if let Some(le) = utf16_without_bom(bytes) {
        let order = if le { "little" } else { "big" };
        (Cow::Owned(utf16(bytes, le)), Some(format!("the file is UTF-16 ({order}-endian) text without a byte-order mark: read as such")))
    } else {
        match std::str::from_utf8(bytes) {
            Ok(t) => (Cow::Borrowed(t), None),
            Err(e) => (
                Cow::Owned(windows_1252(bytes)),
                Some(format!("the file is not UTF-8 (byte {} is not): read as Windows-1252 (Latin-1)", e.valid_up_to() + 1)),
            ),
        }
    };
    let text = match text {
        Cow::Borrowed(t) => Cow::Borrowed(t.strip_prefix('\u{feff}').unwrap_or(t)),
        Cow::Owned(t) => Cow::Owned(t.strip_prefix('\u{feff}').map(str::to_string).unwrap_or(t)),
    };
    // UTF-16 bytes that reached here as text already decoded as UTF-8 (a caller's
    // `file.text()`): the mark became two U+FFFD and every other character a NUL.
    if text.starts_with("\u{fffd}\u{fffd}") || text.chars().take(200).filter(|&c| c == '\0').count() > 2 {
        return Err(Error::new(
            field,
            format!("the {what} file is UTF-16 text (Excel's 'Unicode text') read as UTF-8: give the file's bytes, or save it as 'CSV UTF-8' or 'CSV (semicolon separated)'"),
        )
        .into());
    }
    Ok((text, note))
}

/// Whether a cell reads as a unit: `mm`, `[deg]`, `(µm)`, `km/h`, `°`, `dB`, `m/s²`
/// (ASCII letters and a few signs: no Unicode tables in the wasm module for this).
fn looks_like_unit(cell: &str) -> bool {
    let c = cell.trim().trim_start_matches(['[', '(']).trim_end_matches([']', ')']).trim();
    !c.is_empty()
        && c.chars().count() <= 12
        && parse_number(c).is_none()
        && c.chars().next().is_some_and(|f| !f.is_ascii_digit())
        && c.chars().all(|x| x.is_ascii_alphabetic() || "µμΩ°%/·*^²³-_ .123".contains(x))
}

/// Parses a CSV file's bytes (see the module's notes). `what` names the file in
/// messages ("field records"). Rows whose width does not match the header are
/// left out of the table and reported in the returned [`FileErrors`], where the
/// reader adds its own complaints before [`FileErrors::finish`]. A file that
/// cannot be read at all (empty, too large) is an error at once.
pub fn parse(field: &str, what: &str, bytes: impl AsRef<[u8]>) -> Result<(Table, FileErrors), Errors> {
    let (text, encoding_note) = decode(field, what, bytes.as_ref())?;
    // One line end, so that the CSV reader's line numbers are the file's whatever
    // ends it uses (it counts '\n' only): CRLF and a lone CR become LF.
    let text = text.replace("\r\n", "\n").replace('\r', "\n");
    let mut lines: Vec<&str> = text.split('\n').collect();
    let mut problems = FileErrors::new(field, what);
    // Comments and the Excel `sep=` line are blanked (the reader skips empty lines
    // and the numbering stays the file's); the header line gives the delimiter.
    let mut forced: Option<char> = None;
    let mut header_raw: Option<&str> = None;
    let mut blanked = vec![false; lines.len()];
    for (i, raw) in lines.iter().enumerate() {
        if header_raw.is_some() {
            break;
        }
        let body = raw.trim_matches(|c: char| c.is_whitespace() && c != '\t');
        if body.starts_with('#') {
            blanked[i] = true;
            continue;
        }
        if body.trim().is_empty() || header_raw.is_some() {
            continue;
        }
        if forced.is_none() {
            if let Some(d) = body.strip_prefix("sep=").and_then(|d| d.chars().next()) {
                forced = Some(d);
                blanked[i] = true;
                continue;
            }
        }
        header_raw = Some(body);
    }
    let Some(header_raw) = header_raw else {
        return Err(Error::new(field, format!("the {what} file is empty: expected a header line and rows")).into());
    };
    let delimiter = forced.unwrap_or_else(|| delimiter_of(header_raw));
    for (l, b) in lines.iter_mut().zip(&blanked) {
        if *b {
            *l = "";
        }
    }
    let cleaned = lines.join("\n");
    let newlines: Vec<usize> = cleaned.bytes().enumerate().filter(|&(_, b)| b == b'\n').map(|(i, _)| i).collect();
    let mut records = Records::new(cleaned.as_bytes(), u8::try_from(delimiter).unwrap_or(b','));
    let mut table: Option<Table> = None;
    let mut units_checked = false;
    while let Some((start, record)) = records.next_record() {
        // The record's first line: the reader starts where the previous record
        // ended, so the blank lines before this one are skipped here.
        let line = {
            let start = start.min(cleaned.len());
            let skip = cleaned.as_bytes()[start..].iter().take_while(|&&b| b == b'\n').count();
            1 + newlines.partition_point(|&n| n < start + skip) as u64
        };
        let mut cells: Vec<String> = record.into_iter().map(|c| c.trim().to_string()).collect();
        if cells.iter().all(String::is_empty) {
            continue;
        }
        let Some(t) = table.as_mut() else {
            let mut columns: Vec<String> = cells.into_iter().map(|c| c.to_lowercase()).collect();
            while columns.len() > 1 && columns.last().is_some_and(String::is_empty) {
                columns.pop();
            }
            let keys = columns.iter().map(|c| normalise(c)).collect();
            let mut notes = Vec::new();
            notes.extend(encoding_note.clone());
            table = Some(Table {
                columns,
                keys,
                rows: Vec::new(),
                delimiter,
                header_line: line,
                notes,
                field: field.to_string(),
                first_row_width: None,
            });
            continue;
        };
        let width = t.columns.len();
        if cells.len() > width && cells[width..].iter().all(String::is_empty) {
            cells.truncate(width);
        }
        // After the header, a line starting with '#' is a comment only when it is
        // not a row: a wheel ID '#12' that a CSV writer left unquoted is data.
        if cells.len() != width && cells.first().is_some_and(|c| c.starts_with('#')) {
            if !t.notes.iter().any(|n| n.ends_with("skipped as comments")) {
                t.notes.push(format!("line {line} and any later line that starts with '#' and is not a row are skipped as comments"));
            }
            continue;
        }
        if !units_checked {
            units_checked = true;
            if cells.len() == width && cells.iter().all(|c| c.is_empty() || looks_like_unit(c)) {
                t.notes.push(format!("line {line} ({}) is read as a units row and skipped", clip(&cells.join(" "))));
                t.apply_units(&cells);
                continue;
            }
        }
        if cells.len() != width {
            t.first_row_width.get_or_insert(cells.len());
            let body = lines.get((line as usize).wrapping_sub(1)).copied().unwrap_or_default();
            problems.width(line, &t.columns, t.delimiter, &cells, body);
            continue;
        }
        if t.rows.len() == MAX_ROWS {
            return Err(Error::limit(field, format!("{what} has more than {MAX_ROWS} rows; the limit is {MAX_ROWS}")).into());
        }
        t.rows.push(Row { line, cells });
    }
    let Some(table) = table else {
        return Err(Error::new(field, format!("the {what} file is empty: expected a header line and rows")).into());
    };
    Ok((table, problems))
}

/// The records of CSV text, read by `csv-core`, the `csv` crate's own RFC 4180
/// parser (the `csv` crate's reader adds I/O, error types and serde on top of it,
/// ≈ 20 KB of the page's gzipped module, none of which reading a file held in
/// memory needs). A cell in quotes may hold the delimiter, a line break or `""`.
struct Records<'a> {
    input: &'a [u8],
    pos: usize,
    reader: csv_core::Reader,
    out: Vec<u8>,
    ends: Vec<usize>,
}

impl<'a> Records<'a> {
    fn new(input: &'a [u8], delimiter: u8) -> Self {
        let reader = csv_core::ReaderBuilder::new().delimiter(delimiter).build();
        Self { input, pos: 0, reader, out: vec![0; 4096], ends: vec![0; 64] }
    }

    /// The next record: the byte it starts at (the end of the one before) and its
    /// cells; None at the end of the text.
    fn next_record(&mut self) -> Option<(usize, Vec<String>)> {
        use csv_core::ReadRecordResult::{End, InputEmpty, OutputEndsFull, OutputFull, Record};
        let start = self.pos;
        let (mut nout, mut nends) = (0, 0);
        loop {
            let (res, nin, o, e) = self.reader.read_record(&self.input[self.pos..], &mut self.out[nout..], &mut self.ends[nends..]);
            self.pos += nin;
            nout += o;
            nends += e;
            match res {
                // The text is all there: an empty input next tells the reader it ended.
                InputEmpty => {}
                OutputFull => self.out.resize(self.out.len() * 2, 0),
                OutputEndsFull => self.ends.resize(self.ends.len() * 2, 0),
                Record => {
                    let mut from = 0;
                    let cells = self.ends[..nends]
                        .iter()
                        .map(|&end| {
                            let c = String::from_utf8_lossy(&self.out[from..end]).into_owned();
                            from = end;
                            c
                        })
                        .collect();
                    return Some((start, cells));
                }
                End => return None,
            }
        }
    }
}

/// What a cell that failed shows about the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// An unquoted decimal comma in a comma file: the row has more cells than the header.
    SplitDecimal,
    /// The row has another number of cells than the header.
    Width,
    /// `1.234,5`, `1,234.5`, `1 234,5`.
    Thousands,
    /// `915 mm`.
    Unit,
    /// Text where a number belongs.
    Text,
    Empty,
}

#[derive(Debug, Clone)]
struct Sample {
    line: u64,
    column: String,
    cell: String,
}

/// The problems found reading one file. The first [`MAX_LINE_ERRORS`] errors (by
/// line) are kept as they are, the others counted by line, and what they show
/// about the file is tallied, so that a file failing on every one of 200,000 lines
/// costs a few counters and gives a short answer ([`FileErrors::finish`]).
#[derive(Debug, Clone)]
pub struct FileErrors {
    field: String,
    what: String,
    /// (line, message), at most MAX_LINE_ERRORS, the lowest lines.
    shown: Vec<(u64, String)>,
    /// Lines with errors (each reader reports its lines in order).
    lines: usize,
    last_line: Option<u64>,
    counts: Vec<(Kind, usize, Sample)>,
    /// Width errors: the header's width and the widths found (one value when all agree).
    widths: Option<(usize, Option<usize>)>,
}

impl FileErrors {
    pub fn new(field: &str, what: &str) -> Self {
        Self { field: field.to_string(), what: what.to_string(), shown: Vec::new(), lines: 0, last_line: None, counts: Vec::new(), widths: None }
    }

    pub fn is_empty(&self) -> bool {
        self.lines == 0
    }

    /// Lines with errors so far.
    pub fn lines(&self) -> usize {
        self.lines
    }

    /// A problem on `line` of the file; `message` without the "line N: " prefix.
    pub fn line(&mut self, line: u64, message: impl Into<String>) {
        if self.last_line != Some(line) {
            self.lines += 1;
            self.last_line = Some(line);
        }
        if self.shown.len() < MAX_LINE_ERRORS || self.shown.last().is_some_and(|(l, _)| *l > line) {
            let at = self.shown.partition_point(|(l, _)| *l <= line);
            self.shown.insert(at, (line, message.into()));
            self.shown.truncate(MAX_LINE_ERRORS);
        }
    }

    /// A cell of `column` that could not be read as `message` says; the cell's text
    /// tells the likely cause.
    pub fn cell(&mut self, line: u64, column: &str, cell: &str, message: impl Into<String>) {
        let kind = classify(cell);
        if let Some(kind) = kind {
            self.tally(kind, line, column, cell);
        }
        self.line(line, message);
    }

    fn tally(&mut self, kind: Kind, line: u64, column: &str, cell: &str) {
        match self.counts.iter_mut().find(|(k, _, s)| *k == kind && (kind != Kind::Text && kind != Kind::Empty || s.column == column)) {
            Some((_, n, _)) => *n += 1,
            None => self.counts.push((kind, 1, Sample { line, column: column.to_string(), cell: clip(cell) })),
        }
    }

    /// A row of `cells` where the header names `columns`.
    fn width(&mut self, line: u64, columns: &[String], delimiter: char, cells: &[String], body: &str) {
        let (want, found) = (columns.len(), cells.len());
        let split_decimal = delimiter == ',' && found > want && has_digit_comma_digit(body);
        self.tally(if split_decimal { Kind::SplitDecimal } else { Kind::Width }, line, "", body);
        self.widths = Some(match self.widths {
            None => (want, Some(found)),
            Some((w, Some(f))) if f == found => (w, Some(f)),
            Some((w, _)) => (w, None),
        });
        let d = if delimiter == '\t' { "tab".to_string() } else { format!("'{delimiter}'") };
        self.line(line, format!("expected {want} values ({}) separated by {d}, found {found}", clip(&joined(columns, delimiter))));
    }

    /// Ok when nothing was reported; otherwise the errors: the first
    /// [`MAX_LINE_ERRORS`] line errors, "… and N more lines with errors", and the
    /// likely cause when one shows.
    pub fn finish(self, table: &Table) -> Result<(), Errors> {
        if self.lines == 0 {
            return Ok(());
        }
        let mut out: Vec<Error> = self.shown.iter().map(|(l, m)| Error::new(&self.field, format!("line {l}: {m}"))).collect();
        let shown_lines = {
            let mut l: Vec<u64> = self.shown.iter().map(|(l, _)| *l).collect();
            l.dedup();
            l.len()
        };
        let more = self.lines.saturating_sub(shown_lines);
        if more > 0 {
            let s = if more == 1 { "line" } else { "lines" };
            out.push(Error::new(&self.field, format!("… and {more} more {s} with errors")));
        }
        if let Some(cause) = self.cause(table) {
            out.push(Error::new(&self.field, cause));
        }
        Err(Errors(out))
    }

    /// The likely cause: the kind of problem on the most lines, when it explains
    /// at least half of them. A number cut in two by a comma, a thousands separator
    /// or a unit in a cell is the cause even on one line; text, an empty cell or a
    /// row of another width only when it repeats (one is a typo).
    fn cause(&self, table: &Table) -> Option<String> {
        let (kind, n, s) = self
            .counts
            .iter()
            .find(|(k, _, _)| *k == Kind::SplitDecimal)
            .or_else(|| self.counts.iter().max_by_key(|(_, n, _)| *n))?;
        let repeats = matches!(kind, Kind::SplitDecimal | Kind::Thousands | Kind::Unit) || *n >= 2;
        if !repeats || *kind != Kind::SplitDecimal && 2 * n < self.lines {
            return None;
        }
        let what = &self.what;
        Some(match kind {
            Kind::SplitDecimal => format!(
                "Likely cause: the file has decimal commas and commas between the columns too, so each number is cut in two (line {}: '{}'). Save it with ';' between the columns (the CSV of a German or French spreadsheet) or with decimal points.",
                s.line, s.cell
            ),
            Kind::Width => match self.widths {
                Some((want, Some(found))) => format!(
                    "Likely cause: the header names {want} columns but the rows have {found} values: check the header line (line {}) and that the columns are separated by {}.",
                    table.header_line,
                    if table.delimiter == '\t' { "tabs".to_string() } else { format!("'{}'", table.delimiter) }
                ),
                _ => return None,
            },
            Kind::Thousands => format!(
                "Likely cause: numbers with a thousands separator ('{}' on line {}): save the {what} file without thousands separators.",
                s.cell, s.line
            ),
            Kind::Unit => format!(
                "Likely cause: the cells hold a unit after the number ('{}' in column '{}'): only the number belongs in the cell, the column's name gives the unit.",
                s.cell, s.column
            ),
            Kind::Text => format!(
                "Likely cause: column '{}' holds text, not numbers ('{}' on line {}): check that the header names the columns in the order of the data.",
                s.column, s.cell, s.line
            ),
            Kind::Empty => format!("Likely cause: column '{}' is empty on {n} lines: fill it in or delete those rows.", s.column),
        })
    }
}

/// Whether a line holds a comma between two digits.
pub(crate) fn has_digit_comma_digit(text: &str) -> bool {
    let b = text.as_bytes();
    (1..b.len().saturating_sub(1)).any(|i| b[i] == b',' && b[i - 1].is_ascii_digit() && b[i + 1].is_ascii_digit())
}

/// What a cell that is not an acceptable number looks like (None: it is a number,
/// so its value was the problem).
fn classify(cell: &str) -> Option<Kind> {
    let c = cell.trim();
    if c.is_empty() {
        return Some(Kind::Empty);
    }
    if parse_number(c).is_some() {
        return None;
    }
    let digits_and_marks = c.chars().all(|x| x.is_ascii_digit() || ".,'  \u{a0}\u{202f}+-".contains(x));
    if digits_and_marks && c.chars().any(|x| x.is_ascii_digit()) {
        return Some(Kind::Thousands);
    }
    let num_end = c.find(|x: char| !(x.is_ascii_digit() || ".,+-eE".contains(x))).unwrap_or(c.len());
    if num_end > 0 && parse_number(&c[..num_end]).is_some() && looks_like_unit(&c[num_end..]) {
        return Some(Kind::Unit);
    }
    Some(Kind::Text)
}

/// At most [`MAX_LINE_ERRORS`] of a file's `errors` (a model file's checks), then
/// "… and N more problems in the `what` file" under `field`: the short answer of
/// [`FileErrors`] for problems that are not by line.
pub fn capped(field: &str, what: &str, errors: Errors) -> Errors {
    let n = errors.0.len();
    if n <= MAX_LINE_ERRORS + 1 {
        return errors;
    }
    let mut out: Vec<Error> = errors.0.into_iter().take(MAX_LINE_ERRORS).collect();
    let more = n - MAX_LINE_ERRORS;
    out.push(Error::new(field, format!("… and {more} more problems in the {what} file")));
    Errors(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> Table {
        let (t, p) = parse("f", "x", text).unwrap();
        p.finish(&t).unwrap();
        t
    }

    #[test]
    fn reads_header_rows_and_line_numbers() {
        let t = table("\u{feff}# comment\r\na, B\r\n\r\n1,2\r\n3,4\r\n");
        assert_eq!(t.columns, vec!["a", "b"]);
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.rows[0].line, 4);
        assert_eq!(t.rows[1].cells, vec!["3", "4"]);
        assert_eq!(t.header_line, 2);
    }

    #[test]
    fn wrong_width_names_the_line() {
        let (t, p) = parse("f", "x", "a,b\n1,2\n3\n").unwrap();
        let e = p.finish(&t).unwrap_err();
        assert_eq!(e.0[0].message, "line 3: expected 2 values (a,b) separated by ',', found 1");
        assert_eq!(e.0[0].field, "f");
    }

    #[test]
    fn semicolons_tabs_quotes_and_spreadsheet_leftovers() {
        let t = table("a;b\n\"1\";2\n");
        assert_eq!(t.rows[0].cells, vec!["1", "2"]);
        // A German export: sep= line, units row, trailing empty columns, empty rows, CR ends.
        let t = table("sep=;\r\"Angle [°]\";\"Deviation [µm]\";;\rdeg;µm;;\r0,0;1,5;;\r;;;\r\"0,5\";\"1;7\";;\r");
        assert_eq!(t.delimiter, ';');
        assert_eq!(t.columns, vec!["angle [°]", "deviation [µm]"]);
        assert_eq!(t.find("angle_deg"), Some(0));
        assert_eq!(t.find("deviation_um"), Some(1));
        assert_eq!(t.find("deviation"), None);
        for (name, key) in [("Diameter [mm]", "diameter_mm"), ("Speed (km/h)", "speed_kmh"), ("Wheel ID", "wheel_id"), ("measured-level dB", "measured_level_db")] {
            assert_eq!(normalise(name), key);
        }
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.rows[1].cells, vec!["0,5", "1;7"]);
        assert!(t.notes[0].starts_with("line 3 (deg µm) is read as a units row"), "{:?}", t.notes);
        let t = table("a\tb\n1,5\t2\n");
        assert_eq!((t.delimiter, t.rows[0].cells.clone()), ('\t', vec!["1,5".to_string(), "2".to_string()]));
        // A quoted decimal comma in a comma file is one cell; "" is a quote.
        let t = table("id,b\n\"x \"\"1\"\"\",\"2,5\"\n");
        assert_eq!(t.rows[0].cells, vec!["x \"1\"", "2,5"]);
        // A first row with numbers is data, not units.
        assert!(table("a;b\n1;mm\n").notes.is_empty());
    }

    #[test]
    fn empty_is_an_error() {
        assert!(parse("f", "x", "").is_err());
        assert!(parse("f", "x", "\n\n# only comments\n").is_err());
        let e = parse("f", "x", "\u{fffd}\u{fffd}a\0,\0b\0").unwrap_err();
        assert!(e.0[0].message.contains("UTF-16"), "{e}");
    }

    #[test]
    fn many_failed_lines_give_five_a_count_and_the_cause() {
        // Decimal commas in a comma file: every row has four cells.
        let text = format!("a,b\n{}", (0..720).map(|k| format!("{},5,1,{}\n", k, k % 10)).collect::<String>());
        let (t, p) = parse("profile", "profile", &text).unwrap();
        let e = p.finish(&t).unwrap_err();
        assert_eq!(e.0.len(), 7, "{e}");
        assert!(e.0.iter().all(|x| x.field == "profile"));
        assert_eq!(e.0[5].message, "… and 715 more lines with errors");
        assert!(e.0[6].message.contains("decimal commas and commas between the columns"), "{}", e.0[6].message);
        assert!(e.to_string().len() < 1000, "{}", e.to_string().len());
    }

    #[test]
    fn the_first_lines_are_shown_whatever_order_they_are_reported_in() {
        let (t, mut p) = parse("f", "x", "a,b\n1,2\n3,4\n").unwrap();
        for l in [10, 11, 12, 13, 14, 15, 2, 3] {
            p.line(l, "bad");
        }
        let e = p.finish(&t).unwrap_err();
        let lines: Vec<&str> = e.0.iter().map(|x| x.message.as_str()).collect();
        assert_eq!(lines, ["line 2: bad", "line 3: bad", "line 10: bad", "line 11: bad", "line 12: bad", "… and 3 more lines with errors"]);
    }

    #[test]
    fn causes_from_the_cells() {
        let cause = |cells: &[&str]| {
            let (t, mut p) = parse("f", "x", "a,b\n1,2\n").unwrap();
            for (i, c) in cells.iter().enumerate() {
                p.cell(i as u64 + 2, "b", c, "bad");
            }
            p.finish(&t).unwrap_err().0.last().unwrap().message.clone()
        };
        assert!(cause(&["1.234,5", "2.345,0"]).contains("thousands separator ('1.234,5'"));
        assert!(cause(&["915 mm", "916 mm"]).contains("unit after the number ('915 mm' in column 'b')"));
        assert!(cause(&["n/a", "x"]).contains("column 'b' holds text"));
        assert!(cause(&["", ""]).contains("column 'b' is empty on 2 lines"));
        // One text cell is a typo, one thousands separator is a habit.
        assert_eq!(cause(&["oops"]), "line 2: bad");
        assert!(cause(&["1.234,5"]).starts_with("Likely cause: numbers with a thousands separator"));
        // A value out of range shows no cause.
        assert_eq!(cause(&["9200"]), "line 2: bad");
    }

    #[test]
    fn header_causes() {
        let missing = |text: &str| {
            let (t, _) = parse("f", "x", text).unwrap();
            let e = t.require(&["angle_deg", "deviation_um"], "angle_deg,deviation_um").unwrap_err();
            e.to_string()
        };
        assert!(missing("0,1.5\n1,1.7\n").contains("no header line"), "{}", missing("0,1.5\n1,1.7\n"));
        assert!(missing("angle_deg deviation_um\n0 1\n").contains("separated by spaces"));
        assert!(missing("Messung Rad 3\n0,1\n").contains("is it a title?"));
        assert!(missing("Messung\n0,1\n").contains("is it a title?"));
        assert!(missing("angle_deg|deviation_um\n0|1\n").contains("separated by '|'"));
        let m = missing("angel_deg,deviation_um\n0,1\n");
        assert!(m.starts_with("line 1: the header has no column 'angle_deg' (found: angel_deg,deviation_um); expected angle_deg,deviation_um"), "{m}");
        assert!(m.contains("misspelt column name: 'angel_deg' for 'angle_deg'?"), "{m}");
        // A column that is one of the names wanted is no misspelling ('deviation_um' for 'deviation_um'?).
        let m = missing("deviation_um,x\n1,2\n");
        assert!(!m.contains("misspelt"), "{m}");
    }

    #[test]
    fn model_style_errors_are_capped() {
        let many = Errors((0..20).map(|i| Error::new(&format!("shaft[{i}].length_m"), "bad")).collect());
        let c = capped("model", "model", many);
        assert_eq!(c.0.len(), 6);
        assert_eq!(c.0[5].message, "… and 15 more problems in the model file");
        let few = Errors((0..6).map(|_| Error::new("x", "bad")).collect());
        assert_eq!(capped("model", "model", few).0.len(), 6);
    }
}
