//! Parquet results (`--out results.parquet`), written and read back with the `parquet` crate of
//! Apache Arrow's Rust project (its column API: the `arrow` feature costs most of a release
//! build on a 2-core machine and adds nothing here).
//!
//! Columns: `time` (DOUBLE, s), `tick` (INT64, the exact instant count after the start: time =
//! start + tick x `mrsim.tick`), then one per signal: DOUBLE for Real, INT32 for Integer,
//! BOOLEAN for Boolean, UTF-8 BYTE_ARRAY for String. File key-value metadata: `mrsim.system`,
//! `mrsim.start` and `mrsim.tick` (exact rationals such as `1/6000`), and `mrsim.columns`, a
//! JSON array with each signal's `name`, `component`, `variable`, `type` and `unit` (null when
//! undeclared); pyarrow shows them as `schema.metadata`.
//!
//! Rows are buffered and written one row group at a time ([`group_rows`]: about 32 MiB of
//! values), so memory is one row group plus the footer's metadata, which grows with the
//! number of row groups (measured: docs/benchmarks.md part (f)); larger groups mean fewer. `finish` (every exit path, and drop)
//! writes the buffered rows and the footer. When a write fails (a full disk), the file is cut
//! back to the last complete row group and given a footer for those groups: it stays a valid
//! Parquet file of every row up to the failed group.

use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use parquet::basic::{LogicalType, Repetition, Type as Physical};
use parquet::data_type::ByteArray;
use parquet::errors::ParquetError;
use parquet::file::metadata::{
    FileMetaData, KeyValue, ParquetMetaData, ParquetMetaDataWriter, RowGroupMetaData,
};
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::{SchemaDescriptor, Type, TypePtr};

use crate::rational::Rational;
use crate::recorder::{MemoryRecorder, RecordError, Recorder, Signal};
use crate::system::{System, VarType};

/// Bytes of buffered values per row group, about. With 8 MiB, a 1 h robotenis run peaked at
/// 94 MB (the writer's per-row-group metadata); with 32 MiB at 57 MB, 41 MB for 1 min.
const GROUP_BYTES: usize = 32 << 20;

/// Rows per row group for `columns` value columns: about [`GROUP_BYTES`] of values, at least
/// 1024 rows and at most 1 Mi rows.
pub fn group_rows(columns: usize) -> usize {
    (GROUP_BYTES / (8 * (columns + 2))).clamp(1024, 1 << 20)
}

/// One signal's buffered values.
enum Column {
    Real(Vec<f64>),
    Int(Vec<i32>),
    Bool(Vec<bool>),
    Text(Vec<ByteArray>),
}

/// Streams rows to a Parquet file.
pub struct ParquetRecorder {
    path: PathBuf,
    /// Until `start`.
    file: Option<File>,
    writer: Option<SerializedFileWriter<File>>,
    schema: Option<TypePtr>,
    /// Per component index: its name.
    components: Vec<String>,
    metadata: Vec<KeyValue>,
    time: Vec<f64>,
    tick: Vec<i64>,
    columns: Vec<Column>,
    /// Rows buffered before a row group is written.
    rows_per_group: usize,
    /// The tick length, s (for rows given without their tick).
    tick_s: Option<f64>,
    /// Row groups written completely, and the file length after the last of them.
    groups: Vec<RowGroupMetaData>,
    good_len: u64,
    rows_done: i64,
    finished: bool,
}

impl std::fmt::Debug for ParquetRecorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ParquetRecorder")
            .field("path", &self.path)
            .finish_non_exhaustive()
    }
}

impl ParquetRecorder {
    /// Creates (truncates) `path` for the results of `system`, whose run has this tick and
    /// start time.
    pub fn create(
        path: &Path,
        system: &System,
        tick: Rational,
        start: Rational,
    ) -> Result<Self, RecordError> {
        let file = File::create(path).map_err(|source| RecordError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Self {
            path: path.to_path_buf(),
            file: Some(file),
            writer: None,
            schema: None,
            components: system.components.iter().map(|c| c.name.clone()).collect(),
            metadata: vec![
                KeyValue::new("mrsim.system".into(), system.name.clone()),
                KeyValue::new("mrsim.start".into(), start.to_string()),
                KeyValue::new("mrsim.tick".into(), tick.to_string()),
            ],
            time: Vec::new(),
            tick: Vec::new(),
            columns: Vec::new(),
            rows_per_group: group_rows(0),
            tick_s: Some(tick.to_f64()),
            groups: Vec::new(),
            good_len: 0,
            rows_done: 0,
            finished: false,
        })
    }

    fn io(&self, e: impl Into<std::io::Error>) -> RecordError {
        RecordError::Io {
            path: self.path.clone(),
            source: e.into(),
        }
    }

    fn pq(&self, e: ParquetError) -> RecordError {
        self.io(std::io::Error::other(e))
    }

    /// Writes the buffered rows as one row group.
    fn write_group(&mut self) -> Result<(), RecordError> {
        if self.time.is_empty() {
            return Ok(());
        }
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        let result = (|| -> Result<(), ParquetError> {
            let mut group = writer.next_row_group()?;
            let mut n = 0;
            while let Some(mut col) = group.next_column()? {
                use parquet::column::writer::ColumnWriter as W;
                match (n, col.untyped()) {
                    (0, W::DoubleColumnWriter(w)) => w.write_batch(&self.time, None, None)?,
                    (1, W::Int64ColumnWriter(w)) => w.write_batch(&self.tick, None, None)?,
                    (j, w) => match (&self.columns[j - 2], w) {
                        (Column::Real(v), W::DoubleColumnWriter(w)) => {
                            w.write_batch(v, None, None)?
                        }
                        (Column::Int(v), W::Int32ColumnWriter(w)) => {
                            w.write_batch(v, None, None)?
                        }
                        (Column::Bool(v), W::BoolColumnWriter(w)) => {
                            w.write_batch(v, None, None)?
                        }
                        (Column::Text(v), W::ByteArrayColumnWriter(w)) => {
                            w.write_batch(v, None, None)?
                        }
                        _ => return Err(ParquetError::General("column type mismatch".into())),
                    },
                };
                col.close()?;
                n += 1;
            }
            group.close()?;
            Ok(())
        })();
        if let Err(e) = result {
            return Err(self.fail(e));
        }
        let writer = self.writer.as_mut().expect("writer");
        if let Err(e) = writer.flush() {
            return Err(self.fail(ParquetError::External(Box::new(e))));
        }
        self.good_len = writer.bytes_written() as u64;
        self.groups = writer.flushed_row_groups().to_vec();
        self.rows_done += self.time.len() as i64;
        self.time.clear();
        self.tick.clear();
        for c in &mut self.columns {
            match c {
                Column::Real(v) => v.clear(),
                Column::Int(v) => v.clear(),
                Column::Bool(v) => v.clear(),
                Column::Text(v) => v.clear(),
            }
        }
        Ok(())
    }

    /// After a failed write: the file cut back to the last complete row group, with a footer
    /// for the groups before it (best effort: the disk may refuse even that). Returns the
    /// write's error.
    fn fail(&mut self, e: ParquetError) -> RecordError {
        let err = self.pq(e);
        self.finished = true;
        // Dropped first: its buffer (part of the failed group) may still reach the file.
        drop(self.writer.take());
        if let Some(schema) = self.schema.clone() {
            let _ = std::fs::OpenOptions::new()
                .write(true)
                .open(&self.path)
                .and_then(|mut file| self.write_footer(&mut file, schema));
        }
        err
    }

    fn write_footer(&self, file: &mut File, schema: TypePtr) -> std::io::Result<()> {
        file.set_len(self.good_len)?;
        file.seek(SeekFrom::Start(self.good_len))?;
        let meta = FileMetaData::new(
            1,
            self.rows_done,
            Some(format!("mrsim {}", env!("CARGO_PKG_VERSION"))),
            Some(self.metadata.clone()),
            Arc::new(SchemaDescriptor::new(schema)),
            None,
        );
        let meta = ParquetMetaData::new(meta, self.groups.clone());
        let mut out = BufWriter::new(&mut *file);
        ParquetMetaDataWriter::new(&mut out, &meta)
            .finish()
            .map_err(std::io::Error::other)?;
        out.flush()?;
        drop(out);
        file.sync_data()
    }
}

fn required(name: &str, ty: Physical) -> Result<TypePtr, ParquetError> {
    Ok(Arc::new(
        Type::primitive_type_builder(name, ty)
            .with_repetition(Repetition::REQUIRED)
            .build()?,
    ))
}

fn string_column(name: &str) -> Result<TypePtr, ParquetError> {
    Ok(Arc::new(
        Type::primitive_type_builder(name, Physical::BYTE_ARRAY)
            .with_repetition(Repetition::REQUIRED)
            .with_logical_type(Some(LogicalType::String))
            .build()?,
    ))
}

/// `s` as a JSON string literal.
fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

impl Recorder for ParquetRecorder {
    fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError> {
        let mut fields = vec![
            required("time", Physical::DOUBLE).map_err(|e| self.pq(e))?,
            required("tick", Physical::INT64).map_err(|e| self.pq(e))?,
        ];
        let mut described = Vec::with_capacity(signals.len());
        for s in signals {
            let (field, column, ty) = match s.ty {
                VarType::Real => (
                    required(&s.name, Physical::DOUBLE),
                    Column::Real(Vec::new()),
                    "Real",
                ),
                VarType::Integer => (
                    required(&s.name, Physical::INT32),
                    Column::Int(Vec::new()),
                    "Integer",
                ),
                VarType::Boolean => (
                    required(&s.name, Physical::BOOLEAN),
                    Column::Bool(Vec::new()),
                    "Boolean",
                ),
                VarType::String => (string_column(&s.name), Column::Text(Vec::new()), "String"),
            };
            fields.push(field.map_err(|e| self.pq(e))?);
            self.columns.push(column);
            let component = self
                .components
                .get(s.component)
                .cloned()
                .unwrap_or_default();
            let variable = s
                .name
                .strip_prefix(&component)
                .and_then(|v| v.strip_prefix('.'))
                .unwrap_or(&s.name);
            described.push(format!(
                "{{\"name\":{},\"component\":{},\"variable\":{},\"type\":\"{ty}\",\"unit\":{}}}",
                json_string(&s.name),
                json_string(&component),
                json_string(variable),
                s.unit.as_deref().map_or("null".into(), json_string)
            ));
        }
        self.metadata.push(KeyValue::new(
            "mrsim.columns".into(),
            format!("[{}]", described.join(",")),
        ));
        let schema = Arc::new(
            Type::group_type_builder("mrsim")
                .with_fields(fields)
                .build()
                .map_err(|e| self.pq(e))?,
        );
        self.rows_per_group = group_rows(signals.len());
        let props = WriterProperties::builder()
            .set_created_by(format!("mrsim {}", env!("CARGO_PKG_VERSION")))
            .set_key_value_metadata(Some(self.metadata.clone()))
            .set_max_row_group_size(self.rows_per_group)
            // Row-group min/max only: page statistics and the offset index are kept in
            // memory per page until the footer, and a results file is read whole.
            .set_statistics_enabled(EnabledStatistics::Chunk)
            .set_offset_index_disabled(true)
            .build();
        let file = self
            .file
            .take()
            .ok_or_else(|| self.io(std::io::Error::other("the recorder was started twice")))?;
        let writer = SerializedFileWriter::new(file, Arc::clone(&schema), Arc::new(props))
            .map_err(|e| self.pq(e))?;
        self.good_len = writer.bytes_written() as u64;
        self.schema = Some(schema);
        self.writer = Some(writer);
        Ok(())
    }

    fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError> {
        // Without its tick (a caller other than the runner): the nearest count of ticks.
        let tick = self
            .tick_s
            .map_or(0, |dt| (time / dt).round().max(0.0) as u64);
        self.sample_at(tick, time, values, strings)
    }

    fn sample_at(
        &mut self,
        tick: u64,
        time: f64,
        values: &[f64],
        strings: &[String],
    ) -> Result<(), RecordError> {
        if self.finished {
            return Err(self.io(std::io::Error::other("the results file is closed")));
        }
        self.time.push(time);
        self.tick.push(i64::try_from(tick).unwrap_or(i64::MAX));
        let mut texts = strings.iter();
        for (c, &x) in self.columns.iter_mut().zip(values) {
            match c {
                Column::Real(v) => v.push(x),
                // Integers and booleans come as exact numbers (recorder.rs).
                Column::Int(v) => v.push(x as i32),
                Column::Bool(v) => v.push(x != 0.0),
                Column::Text(v) => v.push(ByteArray::from(
                    texts.next().map_or("", String::as_str).as_bytes().to_vec(),
                )),
            }
        }
        if self.time.len() >= self.rows_per_group {
            self.write_group()?;
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        if self.finished {
            return Ok(());
        }
        if self.writer.is_none() {
            // Never started (the run failed before its first row): an empty file stays.
            self.finished = true;
            return Ok(());
        }
        self.write_group()?;
        let Some(mut writer) = self.writer.take() else {
            return Ok(());
        };
        if let Err(e) = writer.finish() {
            self.writer = Some(writer);
            return Err(self.fail(e));
        }
        self.finished = true;
        writer.inner().sync_data().map_err(|e| self.io(e))
    }

    fn flush(&mut self) -> Result<(), RecordError> {
        // Rows reach the file a row group at a time; a footer only at the end.
        Ok(())
    }
}

impl Drop for ParquetRecorder {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

/// One entry of `mrsim.columns`.
#[derive(serde::Deserialize)]
struct Described {
    name: String,
    component: String,
    unit: Option<String>,
}

/// Reads a Parquet results file (as [`ParquetRecorder`] writes it, or any file whose first
/// column is a DOUBLE `time`) into memory; the units come from `mrsim.columns` when present.
pub fn read(path: &Path) -> Result<MemoryRecorder, String> {
    use parquet::column::reader::ColumnReader as R;
    use parquet::file::reader::{FileReader, SerializedFileReader};

    let file = File::open(path).map_err(|e| e.to_string())?;
    let reader = SerializedFileReader::new(file).map_err(|e| format!("not Parquet: {e}"))?;
    let meta = reader.metadata();
    let descr = meta.file_metadata().schema_descr();
    let names: Vec<String> = descr
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    if names.first().map(String::as_str) != Some("time")
        || descr.column(0).physical_type() != Physical::DOUBLE
    {
        return Err("its first column is not a DOUBLE `time`".into());
    }
    let described: Vec<Described> = meta
        .file_metadata()
        .key_value_metadata()
        .and_then(|kv| kv.iter().find(|k| k.key == "mrsim.columns"))
        .and_then(|k| k.value.as_deref())
        .map(serde_json::from_str)
        .transpose()
        .map_err(|e| format!("metadata `mrsim.columns`: {e}"))?
        .unwrap_or_default();
    // Value columns: every column but `time` and mrsim's `tick`.
    let value_columns: Vec<usize> = (1..names.len())
        .filter(|&i| !(i == 1 && names[i] == "tick"))
        .collect();
    let mut rec = MemoryRecorder::default();
    let mut components: Vec<String> = Vec::new();
    for &i in &value_columns {
        let name = names[i].clone();
        let d = described.iter().find(|d| d.name == name);
        let comp = d.map_or_else(
            || name.split('.').next().unwrap_or(&name).to_string(),
            |d| d.component.clone(),
        );
        let component = crate::results::component_index(&mut components, comp);
        let ty = match descr.column(i).physical_type() {
            Physical::DOUBLE | Physical::FLOAT => VarType::Real,
            Physical::INT32 | Physical::INT64 => VarType::Integer,
            Physical::BOOLEAN => VarType::Boolean,
            Physical::BYTE_ARRAY => VarType::String,
            other => return Err(format!("column `{name}`: type {other} is not read")),
        };
        if ty == VarType::String {
            rec.strings.push(Vec::new());
        }
        rec.signals.push(Signal {
            name,
            component,
            source: crate::recorder::Source::Output(0),
            ty,
            unit: d.and_then(|d| d.unit.clone()),
        });
        rec.columns.push(Vec::new());
    }
    let err = |name: &str, e: ParquetError| format!("column `{name}`: {e}");
    for g in 0..reader.num_row_groups() {
        let group = reader.get_row_group(g).map_err(|e| e.to_string())?;
        let rows = usize::try_from(group.metadata().num_rows()).unwrap_or(0);
        let mut string_index = 0;
        for (j, i) in std::iter::once(0)
            .chain(value_columns.iter().copied())
            .enumerate()
        {
            let name = &names[i];
            let column = group.get_column_reader(i).map_err(|e| err(name, e))?;
            let mut numbers: Vec<f64> = Vec::with_capacity(rows);
            match column {
                R::DoubleColumnReader(mut r) => {
                    r.read_records(rows, None, None, &mut numbers)
                        .map_err(|e| err(name, e))?;
                }
                R::FloatColumnReader(mut r) => {
                    let mut v = Vec::with_capacity(rows);
                    r.read_records(rows, None, None, &mut v)
                        .map_err(|e| err(name, e))?;
                    numbers.extend(v.into_iter().map(f64::from));
                }
                R::Int32ColumnReader(mut r) => {
                    let mut v = Vec::with_capacity(rows);
                    r.read_records(rows, None, None, &mut v)
                        .map_err(|e| err(name, e))?;
                    numbers.extend(v.into_iter().map(f64::from));
                }
                R::Int64ColumnReader(mut r) => {
                    let mut v = Vec::with_capacity(rows);
                    r.read_records(rows, None, None, &mut v)
                        .map_err(|e| err(name, e))?;
                    numbers.extend(v.into_iter().map(|x| x as f64));
                }
                R::BoolColumnReader(mut r) => {
                    let mut v = Vec::with_capacity(rows);
                    r.read_records(rows, None, None, &mut v)
                        .map_err(|e| err(name, e))?;
                    numbers.extend(v.into_iter().map(|b| f64::from(u8::from(b))));
                }
                R::ByteArrayColumnReader(mut r) => {
                    let mut v: Vec<ByteArray> = Vec::with_capacity(rows);
                    r.read_records(rows, None, None, &mut v)
                        .map_err(|e| err(name, e))?;
                    numbers.resize(v.len(), f64::NAN);
                    rec.strings[string_index].extend(
                        v.iter()
                            .map(|b| String::from_utf8_lossy(b.data()).into_owned()),
                    );
                    string_index += 1;
                }
                R::FixedLenByteArrayColumnReader(_) | R::Int96ColumnReader(_) => {
                    return Err(format!("column `{name}`: its type is not read"));
                }
            }
            if numbers.len() != rows {
                return Err(format!(
                    "column `{name}`: {} values in a row group of {rows} rows (optional columns are not read)",
                    numbers.len()
                ));
            }
            if j == 0 {
                rec.time.extend(numbers);
            } else {
                rec.columns[j - 1].extend(numbers);
            }
        }
    }
    rec.finished = true;
    Ok(rec)
}

/// Cell `j` of a row; a short row's missing cells are empty.
fn cell(r: &[String], j: usize) -> &str {
    r.get(j).map_or("", String::as_str)
}

/// A table of text cells (a sweep's summary.csv) as Parquet bytes, one row group. Each column
/// is typed from its cells: INT64 when every non-empty cell is an integer, DOUBLE when every
/// one is a number, else UTF-8 (also when all are empty); empty cells are nulls (a failed
/// variant has no metrics).
pub fn table_bytes(header: &[String], rows: &[Vec<String>]) -> Result<Vec<u8>, String> {
    enum Kind {
        Int,
        Real,
        Text,
    }
    let kinds: Vec<Kind> = (0..header.len())
        .map(|j| {
            let mut cells = rows.iter().map(|r| cell(r, j)).filter(|c| !c.is_empty());
            // A column with no value says nothing of its type: text (a sweep's `error`).
            if cells.clone().next().is_none() {
                Kind::Text
            } else if cells.clone().all(|c| c.parse::<i64>().is_ok()) {
                Kind::Int
            } else if cells.all(|c| c.parse::<f64>().is_ok()) {
                Kind::Real
            } else {
                Kind::Text
            }
        })
        .collect();
    let pq = |e: ParquetError| e.to_string();
    let fields = header
        .iter()
        .zip(&kinds)
        .map(|(name, kind)| {
            let (physical, logical) = match kind {
                Kind::Int => (Physical::INT64, None),
                Kind::Real => (Physical::DOUBLE, None),
                Kind::Text => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
            };
            Type::primitive_type_builder(name, physical)
                .with_repetition(Repetition::OPTIONAL)
                .with_logical_type(logical)
                .build()
                .map(Arc::new)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(pq)?;
    let schema = Arc::new(
        Type::group_type_builder("summary")
            .with_fields(fields)
            .build()
            .map_err(pq)?,
    );
    let props = WriterProperties::builder()
        .set_created_by(format!("mrsim {}", env!("CARGO_PKG_VERSION")))
        .build();
    let mut writer = SerializedFileWriter::new(Vec::new(), schema, Arc::new(props)).map_err(pq)?;
    let mut group = writer.next_row_group().map_err(pq)?;
    let mut j = 0;
    while let Some(mut col) = group.next_column().map_err(pq)? {
        use parquet::column::writer::ColumnWriter as W;
        let cells: Vec<&str> = rows.iter().map(|r| cell(r, j)).collect();
        let levels: Vec<i16> = cells.iter().map(|c| i16::from(!c.is_empty())).collect();
        let present = cells.iter().filter(|c| !c.is_empty());
        // Parsed as the column's kind was found from these very cells.
        match col.untyped() {
            W::Int64ColumnWriter(w) => {
                let v: Vec<i64> = present.map(|c| c.parse().unwrap_or_default()).collect();
                w.write_batch(&v, Some(&levels), None)
            }
            W::DoubleColumnWriter(w) => {
                let v: Vec<f64> = present.map(|c| c.parse().unwrap_or_default()).collect();
                w.write_batch(&v, Some(&levels), None)
            }
            W::ByteArrayColumnWriter(w) => {
                let v: Vec<ByteArray> = present.map(|c| ByteArray::from(*c)).collect();
                w.write_batch(&v, Some(&levels), None)
            }
            _ => Err(ParquetError::General("column type mismatch".into())),
        }
        .map_err(pq)?;
        col.close().map_err(pq)?;
        j += 1;
    }
    group.close().map_err(pq)?;
    writer.into_inner().map_err(pq)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recorder::Source;
    use crate::system::Component;

    fn signal(name: &str, component: usize, ty: VarType, unit: Option<&str>) -> Signal {
        Signal {
            name: name.into(),
            component,
            source: Source::Output(0),
            ty,
            unit: unit.map(str::to_string),
        }
    }

    fn system() -> System {
        let comp = |name: &str| Component {
            name: name.into(),
            rate: crate::system::Rate::Continuous,
            inputs: vec![],
            outputs: vec![],
            output_dependencies: vec![],
            parameters: vec![],
            clocks: vec![],
        };
        System {
            name: "s".into(),
            components: vec![comp("a"), comp("b")],
            connections: vec![],
            start_time: Rational::integer(0),
            stop_time: None,
        }
    }

    fn signals() -> Vec<Signal> {
        vec![
            signal("a.x", 0, VarType::Real, Some("m")),
            signal("a.n", 0, VarType::Integer, None),
            signal("b.on", 1, VarType::Boolean, None),
            signal("b.label", 1, VarType::String, None),
        ]
    }

    /// Rows 0..n at tick k / 100 s: x = k/7, n = k - 3, on = k odd, label `"k"`, with a comma.
    fn write(path: &Path, n: u64) -> ParquetRecorder {
        let tick = Rational::new(1, 100).unwrap();
        let mut r = ParquetRecorder::create(path, &system(), tick, Rational::integer(0)).unwrap();
        r.start(&signals()).unwrap();
        for k in 0..n {
            let values = [k as f64 / 7.0, k as f64 - 3.0, (k % 2) as f64, f64::NAN];
            r.sample_at(k, k as f64 / 100.0, &values, &[format!("\"{k}\", ok")])
                .unwrap();
        }
        r
    }

    #[test]
    fn typed_columns_units_and_ticks_read_back_exactly() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.parquet");
        let mut r = write(&path, 5);
        r.finish().unwrap();
        let back = read(&path).unwrap();
        let names: Vec<&str> = back.signals.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["a.x", "a.n", "b.on", "b.label"]);
        let types: Vec<VarType> = back.signals.iter().map(|s| s.ty).collect();
        assert_eq!(
            types,
            [
                VarType::Real,
                VarType::Integer,
                VarType::Boolean,
                VarType::String
            ]
        );
        assert_eq!(back.signals[0].unit.as_deref(), Some("m"));
        assert_eq!(back.signals[1].unit, None);
        assert_eq!(
            (back.signals[2].component, back.signals[3].component),
            (1, 1)
        );
        assert_eq!(back.time, [0.0, 0.01, 0.02, 0.03, 0.04]);
        let x: Vec<u64> = back.columns[0].iter().map(|v| v.to_bits()).collect();
        let want: Vec<u64> = (0..5).map(|k| (k as f64 / 7.0).to_bits()).collect();
        assert_eq!(x, want);
        assert_eq!(back.columns[1], [-3.0, -2.0, -1.0, 0.0, 1.0]);
        assert_eq!(back.columns[2], [0.0, 1.0, 0.0, 1.0, 0.0]);
        assert_eq!(back.strings[0][4], "\"4\", ok");
    }

    #[test]
    fn long_runs_are_row_groups_of_bounded_size() {
        assert_eq!(group_rows(4), GROUP_BYTES / 48);
        assert_eq!(group_rows(100_000), 1024);
        assert_eq!(group_rows(0), 1 << 20);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.parquet");
        let n = 2 * group_rows(4) as u64 + 17;
        let mut r = write(&path, n);
        // Only the open group is buffered.
        assert_eq!(r.time.len(), 17);
        r.finish().unwrap();
        use parquet::file::reader::{FileReader, SerializedFileReader};
        let f = SerializedFileReader::new(File::open(&path).unwrap()).unwrap();
        assert_eq!(f.num_row_groups(), 3);
        assert_eq!(f.metadata().file_metadata().num_rows(), n as i64);
        let back = read(&path).unwrap();
        assert_eq!(back.time.len() as u64, n);
        assert_eq!(back.columns[1][n as usize - 1], n as f64 - 4.0);
    }

    #[test]
    fn a_failed_write_leaves_the_complete_row_groups_readable() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.parquet");
        let n = group_rows(4) as u64 + 10;
        let mut r = write(&path, n);
        // A write that fails as a full disk would: the open group is lost, the first stays.
        let e = r.fail(ParquetError::General("no space left on device".into()));
        assert!(e.to_string().contains("no space left"), "{e}");
        assert!(r.sample_at(n, 1.0, &[0.0; 4], &[String::new()]).is_err());
        r.finish().unwrap();
        let back = read(&path).unwrap();
        assert_eq!(back.time.len(), group_rows(4));
        assert_eq!(back.strings[0][5], "\"5\", ok");
    }

    #[test]
    fn metadata_names_the_system_tick_and_columns() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.parquet");
        write(&path, 2).finish().unwrap();
        use parquet::file::reader::{FileReader, SerializedFileReader};
        let f = SerializedFileReader::new(File::open(&path).unwrap()).unwrap();
        let kv: Vec<(String, String)> = f
            .metadata()
            .file_metadata()
            .key_value_metadata()
            .unwrap()
            .iter()
            .map(|k| (k.key.clone(), k.value.clone().unwrap_or_default()))
            .collect();
        let get = |key: &str| kv.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str());
        assert_eq!(get("mrsim.system"), Some("s"));
        assert_eq!(get("mrsim.tick"), Some("1/100"));
        assert_eq!(get("mrsim.start"), Some("0"));
        let columns: serde_json::Value =
            serde_json::from_str(get("mrsim.columns").unwrap()).unwrap();
        assert_eq!(
            columns[0],
            serde_json::json!({"name": "a.x", "component": "a", "variable": "x", "type": "Real", "unit": "m"})
        );
        assert_eq!(columns[3]["type"], "String");
        assert_eq!(columns[3]["unit"], serde_json::Value::Null);
    }

    #[test]
    fn a_sweep_table_is_typed_with_nulls_for_empty_cells() {
        let header: Vec<String> = ["index", "gain", "rms", "status", "error", "note"]
            .map(String::from)
            .into();
        let row = |c: [&str; 6]| c.map(String::from).to_vec();
        let rows = vec![
            row(["0", "0.5", "0.0031", "ok", "", ""]),
            row(["1", "2", "", "failed", "exit 1: bad", ""]),
        ];
        let bytes = table_bytes(&header, &rows).unwrap();
        use parquet::file::reader::{FileReader, SerializedFileReader};
        use parquet::record::Field;
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("s.parquet"), bytes).unwrap();
        let f =
            SerializedFileReader::new(File::open(dir.path().join("s.parquet")).unwrap()).unwrap();
        let types: Vec<Physical> = f
            .metadata()
            .file_metadata()
            .schema_descr()
            .columns()
            .iter()
            .map(|c| c.physical_type())
            .collect();
        use Physical::*;
        assert_eq!(
            types,
            [INT64, DOUBLE, DOUBLE, BYTE_ARRAY, BYTE_ARRAY, BYTE_ARRAY]
        );
        let rows: Vec<_> = f.get_row_iter(None).unwrap().map(|r| r.unwrap()).collect();
        let fields: Vec<Vec<Field>> = rows
            .iter()
            .map(|r| r.get_column_iter().map(|(_, v)| v.clone()).collect())
            .collect();
        assert_eq!(fields[0][2], Field::Double(0.0031));
        assert_eq!(fields[1][2], Field::Null);
        assert_eq!(fields[1][1], Field::Double(2.0));
        assert_eq!(fields[1][4], Field::Str("exit 1: bad".into()));
        assert_eq!(fields[0][4], Field::Null);
    }
}
