//! A small reader for mrsim's results CSV: RFC 4180 fields (quoted names such as
//! `"body.R[1,2]"`, `""` for a quote inside quotes, CRLF or LF records), numeric values.

use anyhow::{Context, Result, bail};

/// A results table: the header names and one column of numbers per name.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// Reads `text` (the whole file); `source` names it in error messages.
    pub fn parse(text: &str, source: &str) -> Result<Table> {
        let mut records = records(text).with_context(|| format!("{source}: not valid CSV"))?;
        if records.is_empty() {
            bail!("{source}: the file is empty (no header)");
        }
        let names = records.remove(0);
        let mut columns = vec![Vec::with_capacity(records.len()); names.len()];
        for (i, record) in records.iter().enumerate() {
            // Line 1 is the header; this is correct as long as no field holds a newline,
            // which mrsim never writes.
            let line = i + 2;
            if record.len() != names.len() {
                bail!(
                    "{source}:{line}: {} fields, but the header has {}",
                    record.len(),
                    names.len()
                );
            }
            for ((field, name), column) in record.iter().zip(&names).zip(&mut columns) {
                let value = field.trim().parse::<f64>().map_err(|_| {
                    anyhow::anyhow!("{source}:{line}: `{name}` is `{field}`, not a number")
                })?;
                column.push(value);
            }
        }
        Ok(Table { names, columns })
    }

    /// The column called `name`, or an error listing what the file has.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .and_then(|i| self.columns.get(i))
            .map(Vec::as_slice)
            .ok_or_else(|| {
                anyhow::anyhow!(
                    "no column `{name}` in the results (it has {})",
                    self.names.join(", ")
                )
            })
    }

    /// The `time` column.
    pub fn time(&self) -> Result<&[f64]> {
        self.column("time")
    }
}

/// Splits `text` into records of fields. A blank last line is not a record.
fn records(text: &str) -> Result<Vec<Vec<String>>> {
    let mut out = Vec::new();
    let mut record: Vec<String> = Vec::new();
    let mut field = String::new();
    // Whether the current record has anything yet (so "\n\n" at the end adds nothing).
    let mut started = false;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if field.is_empty() => {
                started = true;
                // A quoted field: up to the closing quote; `""` is one quote.
                loop {
                    match chars.next() {
                        Some('"') if chars.peek() == Some(&'"') => {
                            chars.next();
                            field.push('"');
                        }
                        Some('"') => break,
                        Some(ch) => field.push(ch),
                        None => bail!("a quoted field is not closed"),
                    }
                }
                match chars.peek() {
                    None | Some(',' | '\r' | '\n') => {}
                    Some(ch) => bail!("`{ch}` after the closing quote of `\"{field}\"`"),
                }
            }
            ',' => {
                started = true;
                record.push(std::mem::take(&mut field));
            }
            '\r' if chars.peek() == Some(&'\n') => {}
            '\n' => {
                if started {
                    record.push(std::mem::take(&mut field));
                    out.push(std::mem::take(&mut record));
                }
                started = false;
            }
            ch => {
                started = true;
                field.push(ch);
            }
        }
    }
    if started {
        record.push(field);
        out.push(record);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_headers_and_crlf() {
        let text = "time,\"body.R[1,2]\",\"a \"\"b\"\"\"\r\n0,1.5,-2\r\n0.5,NaN,3e-3\r\n";
        let t = Table::parse(text, "t.csv").unwrap();
        assert_eq!(t.names, ["time", "body.R[1,2]", "a \"b\""]);
        assert_eq!(t.time().unwrap(), [0.0, 0.5]);
        assert_eq!(t.column("a \"b\"").unwrap(), [-2.0, 3e-3]);
        assert!(t.column("body.R[1,2]").unwrap()[1].is_nan());
    }

    #[test]
    fn no_trailing_newline_and_empty_fields() {
        let t = Table::parse("time,x\n1,2", "t.csv").unwrap();
        assert_eq!(t.columns, [vec![1.0], vec![2.0]]);
        assert_eq!(records("a,,\n").unwrap(), [vec!["a", "", ""]]);
    }

    #[test]
    fn errors_name_the_place() {
        let e = Table::parse("time,x\n0,1\n1\n", "r.csv").unwrap_err();
        assert_eq!(e.to_string(), "r.csv:3: 1 fields, but the header has 2");
        let e = Table::parse("time,x\n0,abc\n", "r.csv").unwrap_err();
        assert_eq!(e.to_string(), "r.csv:2: `x` is `abc`, not a number");
        let e = Table::parse("\"time,x\n", "r.csv").unwrap_err();
        assert!(format!("{e:#}").contains("not closed"), "{e:#}");
        assert!(Table::parse("", "r.csv").is_err());
        let t = Table::parse("time\n0\n", "r.csv").unwrap();
        let e = t.column("y").unwrap_err();
        assert_eq!(e.to_string(), "no column `y` in the results (it has time)");
    }
}
