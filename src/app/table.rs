//! Reading the small numeric CSV files people bring: a header line naming the
//! columns, then rows. Blank lines and lines starting with '#' are skipped, a
//! UTF-8 byte-order mark and CRLF line ends are accepted, and every complaint
//! carries the 1-based line number of the file as the user sees it.

use crate::error::Error;
use crate::limits::clip;

/// Largest file accepted, in bytes.
pub const MAX_BYTES: usize = 10 * 1024 * 1024;
/// Most data rows accepted.
pub const MAX_ROWS: usize = 200_000;

/// A parsed table: the header's column names (trimmed, lower case) and the data
/// rows, each with its line number.
#[derive(Debug, Clone)]
pub struct Table {
    pub columns: Vec<String>,
    pub rows: Vec<Row>,
}

#[derive(Debug, Clone)]
pub struct Row {
    pub line: u64,
    pub cells: Vec<String>,
}

impl Table {
    /// Index of a required column, or an error that lists what the file has.
    pub fn column(&self, field: &str, name: &str) -> Result<usize, Error> {
        self.columns.iter().position(|c| c == name).ok_or_else(|| {
            Error::new(
                field,
                format!(
                    "line 1: the header has no column '{name}' (found: {})",
                    clip(&self.columns.join(","))
                ),
            )
        })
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

/// Parses CSV text. `what` names the file in messages ("field records").
///
/// The delimiter is a comma, or a semicolon when the header line has semicolons
/// and no commas. Cells are trimmed and may be wrapped in double quotes.
pub fn parse(field: &str, what: &str, text: &str) -> Result<Table, Error> {
    check_size(field, what, text.len() as f64)?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut columns: Option<Vec<String>> = None;
    let mut delimiter = ',';
    let mut rows = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i as u64 + 1;
        let body = raw.trim();
        if body.is_empty() || body.starts_with('#') {
            continue;
        }
        match &columns {
            None => {
                if body.contains(';') && !body.contains(',') {
                    delimiter = ';';
                }
                columns = Some(
                    split(body, delimiter)
                        .map(|c| c.to_ascii_lowercase())
                        .collect(),
                );
            }
            Some(cols) => {
                let cells: Vec<String> = split(body, delimiter).collect();
                if cells.len() != cols.len() {
                    return Err(Error::new(
                        field,
                        format!(
                            "line {line}: expected {} values ({}), found {}",
                            cols.len(),
                            clip(&cols.join(",")),
                            cells.len()
                        ),
                    ));
                }
                if rows.len() == MAX_ROWS {
                    return Err(Error::new(
                        field,
                        format!("{what} has more than {MAX_ROWS} rows; the limit is {MAX_ROWS}"),
                    ));
                }
                rows.push(Row { line, cells });
            }
        }
    }
    let Some(columns) = columns else {
        return Err(Error::new(
            field,
            format!("the {what} file is empty: expected a header line and rows"),
        ));
    };
    Ok(Table { columns, rows })
}

fn split(line: &str, delimiter: char) -> impl Iterator<Item = String> + '_ {
    line.split(delimiter).map(|c| {
        let c = c.trim();
        c.strip_prefix('"')
            .and_then(|c| c.strip_suffix('"'))
            .unwrap_or(c)
            .trim()
            .to_string()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_header_rows_and_line_numbers() {
        let t = parse("f", "x", "\u{feff}# comment\r\na, B\r\n\r\n1,2\r\n3,4\r\n").unwrap();
        assert_eq!(t.columns, vec!["a", "b"]);
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.rows[0].line, 4);
        assert_eq!(t.rows[1].cells, vec!["3", "4"]);
    }

    #[test]
    fn wrong_width_names_the_line() {
        let e = parse("f", "x", "a,b\n1,2\n3\n").unwrap_err();
        assert_eq!(e.message, "line 3: expected 2 values (a,b), found 1");
    }

    #[test]
    fn semicolons_and_quotes() {
        let t = parse("f", "x", "a;b\n\"1\";2\n").unwrap();
        assert_eq!(t.rows[0].cells, vec!["1", "2"]);
    }

    #[test]
    fn empty_is_an_error() {
        assert!(parse("f", "x", "").is_err());
        assert!(parse("f", "x", "\n\n# only comments\n").is_err());
    }
}
