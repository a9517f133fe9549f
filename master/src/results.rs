//! Results files read back (`mrsim plot results.csv`): mrsim's CSV (RFC 4180: `time` first,
//! then one column per signal; a column that is not all numbers is a String signal) into a
//! [`MemoryRecorder`]. CSV carries no units, so a plot of it has one panel per component; a
//! Parquet file ([`crate::parquet_file::read`]) carries them, so its plot is the run's.

use std::path::{Path, PathBuf};

use crate::recorder::{MemoryRecorder, Signal, Source};
use crate::system::VarType;

/// Largest results file read (the whole file is held in memory).
pub const MAX_BYTES: u64 = 4 << 30;

/// A results file that could not be read, naming the file and, where known, the line.
#[derive(Debug, thiserror::Error)]
pub enum ResultsError {
    /// Not a results format mrsim reads.
    #[error("`{}`: not a results file mrsim reads (.csv, .parquet): {why}", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// Why.
        why: String,
    },
    /// It could not be read.
    #[error("`{}`: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: crate::input::InputError,
    },
    /// A malformed row.
    #[error("`{}` line {line}: {why}", path.display())]
    Row {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// Why.
        why: String,
    },
}

/// Reads a results CSV written by `mrsim run` (or any CSV whose first column is time).
pub fn read(path: &Path) -> Result<MemoryRecorder, ResultsError> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        Some("csv") => {}
        Some("parquet") => {
            return crate::parquet_file::read(path).map_err(|why| ResultsError::Format {
                path: path.to_path_buf(),
                why,
            });
        }
        _ => {
            return Err(ResultsError::Format {
                path: path.to_path_buf(),
                why: "the extension must be .csv or .parquet".into(),
            });
        }
    }
    let bytes =
        crate::input::read_bounded(path, MAX_BYTES).map_err(|source| ResultsError::Read {
            path: path.to_path_buf(),
            source,
        })?;
    parse(path, &bytes)
}

fn parse(path: &Path, bytes: &[u8]) -> Result<MemoryRecorder, ResultsError> {
    let row_err = |line: u64, why: String| ResultsError::Row {
        path: path.to_path_buf(),
        line,
        why,
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(false)
        .from_reader(bytes);
    let header = reader
        .headers()
        .map_err(|e| row_err(1, e.to_string()))?
        .clone();
    if header.get(0) != Some("time") {
        return Err(ResultsError::Format {
            path: path.to_path_buf(),
            why: "its first column is not `time`".into(),
        });
    }
    let names: Vec<String> = header.iter().skip(1).map(str::to_string).collect();
    let mut time = Vec::new();
    let mut cells: Vec<Vec<String>> = vec![Vec::new(); names.len()];
    for (i, record) in reader.records().enumerate() {
        let line = i as u64 + 2;
        let record = record.map_err(|e| row_err(line, e.to_string()))?;
        let t: f64 = record
            .get(0)
            .unwrap_or("")
            .parse()
            .map_err(|_| row_err(line, format!("time `{}` is not a number", &record[0])))?;
        time.push(t);
        for (j, cell) in record.iter().skip(1).enumerate() {
            cells[j].push(cell.to_string());
        }
    }
    let mut rec = MemoryRecorder {
        time,
        ..MemoryRecorder::default()
    };
    let mut components: Vec<String> = Vec::new();
    for (name, column) in names.into_iter().zip(cells) {
        let numbers: Option<Vec<f64>> = column.iter().map(|c| c.parse().ok()).collect();
        let comp = name.split('.').next().unwrap_or(&name).to_string();
        let component = component_index(&mut components, comp);
        let (ty, values) = match numbers {
            Some(v) => (VarType::Real, v),
            None => {
                let n = column.len();
                rec.strings.push(column);
                (VarType::String, vec![f64::NAN; n])
            }
        };
        rec.signals.push(Signal {
            name,
            component,
            source: Source::Output(0),
            ty,
            unit: None,
        });
        rec.columns.push(values);
    }
    rec.finished = true;
    Ok(rec)
}

/// The index of component `comp` in `components`, appended when new (first-seen order).
pub(crate) fn component_index(components: &mut Vec<String>, comp: String) -> usize {
    components
        .iter()
        .position(|c| *c == comp)
        .unwrap_or_else(|| {
            components.push(comp);
            components.len() - 1
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_mrsims_csv_with_quoted_names_and_strings() {
        let text = "time,a.x,\"b.R[1,2]\",c.s\n0,1.5,-0,\"x, y\"\n0.5,2,1e-300,z\n";
        let rec = parse(Path::new("r.csv"), text.as_bytes()).unwrap();
        assert_eq!(rec.time, [0.0, 0.5]);
        assert_eq!(rec.column("a.x").unwrap(), [1.5, 2.0]);
        assert_eq!(rec.column("b.R[1,2]").unwrap(), [-0.0, 1e-300]);
        assert_eq!(rec.signals[2].ty, VarType::String);
        assert_eq!(rec.text_column("c.s").unwrap(), ["x, y", "z"]);
        assert_eq!(rec.signals[1].component, 1);
    }

    #[test]
    fn bad_files_name_the_file_and_line() {
        let e = parse(Path::new("r.csv"), b"t,a\n0,1\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "`r.csv`: not a results file mrsim reads (.csv, .parquet): its first column is not `time`"
        );
        let e = parse(Path::new("r.csv"), b"time,a\n0,1\nx,2\n").unwrap_err();
        assert_eq!(e.to_string(), "`r.csv` line 3: time `x` is not a number");
        let e = parse(Path::new("r.csv"), b"time,a\n0,1,2\n").unwrap_err();
        assert!(e.to_string().starts_with("`r.csv` line 2: "), "{e}");
        let e = read(Path::new("r.txt")).unwrap_err();
        assert!(e.to_string().contains("the extension must be .csv"), "{e}");
    }
}
