//! Field records of observed polygons (diameter, speed, order), as typed on the
//! page or read from a CSV file with the header `diameter_mm,speed_kmh,order`.

use wheel_polygon_core::critical::FieldRecord;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{DIAMETER_MM, ORDER, SPEED_KMH};
use crate::table;
use wheel_polygon_core::units::{kmh_to_m_s, mm_to_m};

/// The header a records file must have (columns in any order, extra columns ignored).
pub const HEADER: &str = "diameter_mm,speed_kmh,order";

/// One record as the user gave it, with the line it came from.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RecordInput {
    pub diameter_mm: f64,
    pub speed_kmh: f64,
    pub order: u32,
}

impl RecordInput {
    pub fn to_si(self) -> FieldRecord {
        FieldRecord {
            diameter_m: mm_to_m(self.diameter_mm),
            speed_m_s: kmh_to_m_s(self.speed_kmh),
            order: self.order,
        }
    }

    /// Checks one record's values; `place` prefixes the message ("line 3: ").
    pub fn validate(&self, field: &str, place: &str) -> Result<(), Error> {
        let at = |e: Error| Error::new(field, format!("{place}{}", e.message));
        DIAMETER_MM.check(field, self.diameter_mm).map_err(at)?;
        SPEED_KMH.check(field, self.speed_kmh).map_err(at)?;
        ORDER.check(field, f64::from(self.order)).map_err(at)?;
        Ok(())
    }
}

/// Parses a records CSV file's bytes (or text), a spreadsheet's export too
/// ([`table`]); two columns of one name (`order` and `Order`) are an error naming
/// both. A file that fails gives at most [`table::MAX_LINE_ERRORS`] line errors,
/// the count of the rest and the likely cause, each under `field`.
pub fn parse_csv(field: &str, bytes: impl AsRef<[u8]>) -> Result<Vec<RecordInput>, Errors> {
    let (t, mut problems) = table::parse(field, "field records", bytes)?;
    let cols = t.require(&["diameter_mm", "speed_kmh", "order"], HEADER)?;
    let (id, iv, io) = (cols[0], cols[1], cols[2]);
    if t.rows.is_empty() && problems.is_empty() {
        return Err(Error::new(field, "field records have a header but no records").into());
    }
    let mut out = Vec::with_capacity(t.rows.len());
    for row in &t.rows {
        let read = || -> Result<RecordInput, (usize, Error)> {
            Ok(RecordInput {
                diameter_mm: DIAMETER_MM.parse(field, &row.cells[id]).map_err(|e| (id, e))?,
                speed_kmh: SPEED_KMH.parse(field, &row.cells[iv]).map_err(|e| (iv, e))?,
                order: ORDER.parse_integer(field, &row.cells[io]).map_err(|e| (io, e))?,
            })
        };
        match read() {
            Ok(r) => out.push(r),
            Err((i, e)) => problems.cell(row.line, &t.columns[i], &row.cells[i], e.message),
        }
    }
    problems.finish(&t)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_with_any_column_order() {
        let r = parse_csv("r", "order,speed_kmh,diameter_mm\n20,300,915\n").unwrap();
        assert_eq!(
            r,
            vec![RecordInput {
                diameter_mm: 915.0,
                speed_kmh: 300.0,
                order: 20
            }]
        );
    }

    #[test]
    fn errors_carry_line_numbers() {
        let e =
            parse_csv("r", "diameter_mm,speed_kmh,order\n915,300,20\n875,abc,19\n").unwrap_err().0.remove(0);
        assert!(
            e.message.starts_with("line 3: speed must be a number"),
            "{}",
            e.message
        );
        let e = parse_csv("r", "diameter_mm,speed_kmh,order\n9200,300,20\n").unwrap_err().0.remove(0);
        assert_eq!(
            e.message,
            "line 2: wheel diameter must be between 300 and 1500 mm, got 9200"
        );
        let e = parse_csv("r", "diameter_mm,speed_kmh,order\n915,300,20.5\n").unwrap_err().0.remove(0);
        assert!(
            e.message
                .starts_with("line 2: polygon order must be a whole number"),
            "{}",
            e.message
        );
        let e = parse_csv("r", "diameter,speed_kmh,order\n915,300,20\n").unwrap_err().0.remove(0);
        assert!(
            e.message.contains("no column 'diameter_mm'"),
            "{}",
            e.message
        );
        let e = parse_csv("r", "diameter_mm,speed_kmh,order\n").unwrap_err().0.remove(0);
        assert!(e.message.contains("no records"), "{}", e.message);
    }
}
