//! Recording: which signals, and where their samples go (libcosim's observer, made small).
//!
//! The runner calls a [`Recorder`] with the header once, one row per output instant, and
//! `finish` on every exit path. [`CsvRecorder`] streams FMPy-readable CSV; [`MemoryRecorder`]
//! keeps columns for tests and plots.
//!
//! Floats are printed by `zmij` (shortest round-trip digits, Schubfach/yy), laid out as Rust's
//! `{}` / `{:e}` would: see [`push_f64`].
//!
//! String variables are recorded only when `--signals` names them (by name or glob): the
//! default selection is every non-String output ([`unrecorded_strings`] lists what it leaves
//! out). In the CSV a String field is quoted per RFC 4180 when it holds a comma, a quote, CR or
//! LF, with quotes doubled.

use std::collections::{HashMap, HashSet};

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::system::{System, VarType};

/// Where a recorded value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// Output `index` of the component (its value at the last communication point).
    Output(usize),
    /// Input `index` of the component (the value last set, or its start value).
    Input(usize),
}

/// One recorded column.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// `comp.var`.
    pub name: String,
    /// Component index in the system.
    pub component: usize,
    /// Output or input, by index.
    pub source: Source,
    /// Type (integers and booleans are recorded as numbers, booleans as 0/1; strings as text).
    pub ty: VarType,
    /// Unit, if declared.
    pub unit: Option<String>,
}

/// A recorder failed (the file could not be written) or a signal name matched nothing.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// Writing the results file failed.
    #[error("cannot write `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// `--signals` named something that is not there.
    #[error(
        "signal `{0}` matches no output or input of a component (names are comp.var; globs `*` match outputs)"
    )]
    NoMatch(String),
}

/// Receives the recorded samples (3 calls, in this order: start, sample*, finish).
pub trait Recorder {
    /// Before the first sample: the columns after `time`.
    fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError>;
    /// One row: time, s; one number per signal (NaN for a String signal); and the text of
    /// each String signal, in signal order.
    fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError>;
    /// The same row with its instant as the exact tick count after the start (what the runner
    /// calls); recorders that do not keep the tick leave this to [`Self::sample`].
    fn sample_at(
        &mut self,
        tick: u64,
        time: f64,
        values: &[f64],
        strings: &[String],
    ) -> Result<(), RecordError> {
        let _ = tick;
        self.sample(time, values, strings)
    }
    /// Last call, on every exit path: flush.
    fn finish(&mut self) -> Result<(), RecordError>;
    /// Puts the rows so far where they survive the process (called before fmi2Terminate at
    /// the run's end); more rows may follow. Default: nothing to do.
    fn flush(&mut self) -> Result<(), RecordError> {
        Ok(())
    }
}

/// `*` matches any run of characters; everything else (including `[`) is literal.
pub fn glob_match(pattern: &str, text: &str) -> bool {
    let (p, t) = (pattern.as_bytes(), text.as_bytes());
    let (mut pi, mut ti) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while ti < t.len() {
        if pi < p.len() && p[pi] == b'*' {
            star = Some((pi, ti));
            pi += 1;
        } else if pi < p.len() && p[pi] == t[ti] {
            pi += 1;
            ti += 1;
        } else if let Some((sp, st)) = star {
            pi = sp + 1;
            ti = st + 1;
            star = Some((sp, st + 1));
        } else {
            return false;
        }
    }
    p[pi..].iter().all(|&c| c == b'*')
}

fn signal(system: &System, component: usize, source: Source) -> Signal {
    let c = &system.components[component];
    let port = match source {
        Source::Output(i) => &c.outputs[i],
        Source::Input(i) => &c.inputs[i],
    };
    Signal {
        name: format!("{}.{}", c.name, port.name),
        component,
        source,
        ty: port.ty,
        unit: port.unit.clone(),
    }
}

/// The signals to record: every non-String output when `patterns` is empty; otherwise, in
/// pattern order, the outputs each glob matches (`camera.*`, `delta.theta[*]`), or the output
/// or input an exact `comp.var` names, String ones included. Duplicates are dropped; a pattern
/// matching nothing is an error.
pub fn select_signals(system: &System, patterns: &[String]) -> Result<Vec<Signal>, RecordError> {
    let outputs = || {
        system
            .components
            .iter()
            .enumerate()
            .flat_map(|(ci, c)| (0..c.outputs.len()).map(move |oi| (ci, Source::Output(oi))))
    };
    // Names already selected: a set, so selecting n signals is O(n), not O(n^2).
    let mut out: Vec<Signal> = Vec::new();
    let mut taken: HashSet<String> = HashSet::new();
    let mut push = |s: Signal, out: &mut Vec<Signal>| {
        if taken.insert(s.name.clone()) {
            out.push(s);
        }
    };
    if patterns.is_empty() {
        for (ci, src) in outputs() {
            let s = signal(system, ci, src);
            if s.ty != VarType::String {
                push(s, &mut out);
            }
        }
        return Ok(out);
    }
    let mut exact: Option<HashMap<String, (usize, Source)>> = None;
    for pat in patterns {
        let pat = pat.trim();
        if pat.contains('*') {
            let mut any = false;
            for (ci, src) in outputs() {
                let s = signal(system, ci, src);
                if glob_match(pat, &s.name) {
                    any = true;
                    push(s, &mut out);
                }
            }
            if !any {
                return Err(RecordError::NoMatch(pat.to_string()));
            }
            continue;
        }
        let by_name = exact.get_or_insert_with(|| name_index(system));
        let found = by_name.get(pat).map(|&(ci, src)| signal(system, ci, src));
        match found {
            Some(s) => push(s, &mut out),
            None => return Err(RecordError::NoMatch(pat.to_string())),
        }
    }
    Ok(out)
}

/// `comp.var` -> where it is, for every output and input; on a clash (names with dots) the
/// first component wins, its output before its input, as the linear search did.
fn name_index(system: &System) -> HashMap<String, (usize, Source)> {
    let mut index = HashMap::new();
    for (ci, c) in system.components.iter().enumerate() {
        let outputs = c
            .outputs
            .iter()
            .enumerate()
            .map(|(i, p)| (p, Source::Output(i)));
        let inputs = c
            .inputs
            .iter()
            .enumerate()
            .map(|(i, p)| (p, Source::Input(i)));
        for (p, src) in outputs.chain(inputs) {
            index
                .entry(format!("{}.{}", c.name, p.name))
                .or_insert((ci, src));
        }
    }
    index
}

/// `comp.var` of every String output: what the default selection (no patterns) leaves out.
pub fn unrecorded_strings(system: &System) -> Vec<String> {
    system
        .components
        .iter()
        .flat_map(|c| {
            c.outputs
                .iter()
                .filter(|p| p.ty == VarType::String)
                .map(move |p| format!("{}.{}", c.name, p.name))
        })
        .collect()
}

/// What the default recording leaves out, in one sentence (`None` when nothing).
pub fn strings_left_out(system: &System) -> Option<String> {
    const SHOWN: usize = 4;
    let names = unrecorded_strings(system);
    if names.is_empty() {
        return None;
    }
    let more = match names.len().saturating_sub(SHOWN) {
        0 => String::new(),
        n => format!(" and {n} more"),
    };
    Some(format!(
        "String outputs are recorded only when --signals names them; not recorded: {}{more}",
        names[..names.len().min(SHOWN)].join(", ")
    ))
}

/// Appends `x` in the shortest text that parses back to the same f64: the digits are zmij's,
/// the layout today's (Rust's `{x}` in [1e-5, 1e16) and for 0, `{x:e}` outside, so `1`, `-0`,
/// `0.00001`, `1e16`, `2.5e-7`, `NaN`, `inf`). zmij writes `1.0`, `1e+16` and `1.5e-7` there:
/// only the `.0` and the `+` are dropped, and the digits are moved when its decimal/exponent
/// choice differs from ours.
pub fn push_f64(out: &mut Vec<u8>, x: f64) {
    if !x.is_finite() {
        out.extend_from_slice(match x {
            f64::INFINITY => b"inf",
            f64::NEG_INFINITY => b"-inf",
            _ => b"NaN",
        });
        return;
    }
    let mut buf = zmij::Buffer::new();
    let text = buf.format_finite(x).as_bytes();
    let a = x.abs();
    let decimal = a == 0.0 || (1e-5..1e16).contains(&a);
    let (mantissa, exponent) = match text.iter().position(|&b| b == b'e') {
        Some(e) => (&text[..e], Some(&text[e + 1..])),
        None => (text, None),
    };
    let mantissa = mantissa.strip_suffix(b".0").unwrap_or(mantissa);
    match (exponent, decimal) {
        (None, true) => out.extend_from_slice(mantissa),
        (Some(exp), false) => {
            out.extend_from_slice(mantissa);
            out.push(b'e');
            out.extend_from_slice(exp.strip_prefix(b"+").unwrap_or(exp));
        }
        _ => relayout(out, mantissa, exponent, decimal),
    }
}

/// Writes the number `mantissa` x 10^`exponent` (zmij's text) with the same digits in the
/// other layout: plain decimal when `decimal`, else `d.ddde±n`. Only digits move here; no
/// rounding, so the value is the one zmij printed.
fn relayout(out: &mut Vec<u8>, mantissa: &[u8], exponent: Option<&[u8]>, decimal: bool) {
    let (negative, mantissa) = match mantissa.strip_prefix(b"-") {
        Some(m) => (true, m),
        None => (false, mantissa),
    };
    let exp: i32 = exponent
        .and_then(|e| std::str::from_utf8(e).ok())
        .and_then(|e| e.parse().ok())
        .unwrap_or(0);
    // digits d1 d2 ... dn with the point after `point` of them: value = 0.d1..dn x 10^point.
    let (int, frac) = match mantissa.iter().position(|&b| b == b'.') {
        Some(p) => (&mantissa[..p], &mantissa[p + 1..]),
        None => (mantissa, &[][..]),
    };
    let mut digits: Vec<u8> = int.iter().chain(frac).copied().collect();
    let mut point = int.len() as i32 + exp;
    let lead = digits.iter().take_while(|&&d| d == b'0').count();
    digits.drain(..lead.min(digits.len().saturating_sub(1)));
    point -= lead as i32;
    while digits.len() > 1 && digits.last() == Some(&b'0') {
        digits.pop();
    }
    if negative {
        out.push(b'-');
    }
    if decimal {
        if point <= 0 {
            out.extend_from_slice(b"0.");
            out.extend(std::iter::repeat_n(b'0', (-point) as usize));
            out.extend_from_slice(&digits);
        } else if point as usize >= digits.len() {
            out.extend_from_slice(&digits);
            out.extend(std::iter::repeat_n(b'0', point as usize - digits.len()));
        } else {
            out.extend_from_slice(&digits[..point as usize]);
            out.push(b'.');
            out.extend_from_slice(&digits[point as usize..]);
        }
    } else {
        out.push(digits[0]);
        if digits.len() > 1 {
            out.push(b'.');
            out.extend_from_slice(&digits[1..]);
        }
        out.push(b'e');
        out.extend_from_slice((point - 1).to_string().as_bytes());
    }
}

/// [`push_f64`] onto a String (messages: `load` quotes values with it).
pub fn write_f64(line: &mut String, x: f64) {
    let mut bytes = Vec::with_capacity(32);
    push_f64(&mut bytes, x);
    // push_f64 writes ASCII only.
    line.push_str(std::str::from_utf8(&bytes).unwrap_or("NaN"));
}

/// A CSV field, quoted when it holds a comma, quote or line break (RFC 4180): `R[1,2]`.
pub fn push_field(line: &mut String, field: &str) {
    if field.contains([',', '"', '\n', '\r']) {
        line.push('"');
        line.push_str(&field.replace('"', "\"\""));
        line.push('"');
    } else {
        line.push_str(field);
    }
}

/// [`push_field`] onto bytes.
fn push_field_bytes(line: &mut Vec<u8>, field: &str) {
    if field.contains([',', '"', '\n', '\r']) {
        line.push(b'"');
        for b in field.bytes() {
            if b == b'"' {
                line.push(b'"');
            }
            line.push(b);
        }
        line.push(b'"');
    } else {
        line.extend_from_slice(field.as_bytes());
    }
}

/// Streams `time,comp.var,...` rows to a file. Each row is formatted whole before it is
/// written, and the buffer is flushed by `finish` and on drop, so the file ends with
/// complete rows on every exit path.
#[derive(Debug)]
pub struct CsvRecorder {
    path: PathBuf,
    file: File,
    /// Complete rows not yet written (written whole, so the file always ends with a row).
    buf: Vec<u8>,
    /// Bytes of complete rows in the file.
    committed: u64,
    /// A write failed: the file was cut back to `committed` and takes nothing more.
    failed: bool,
    /// The row being built, reused.
    line: Vec<u8>,
    /// Per signal: whether it is a String one (written as text).
    text: Vec<bool>,
}

/// Rows are written to the file in pieces of about this many bytes.
const CSV_CHUNK: usize = 1 << 16;

impl CsvRecorder {
    /// Creates (truncates) `path`.
    pub fn create(path: &Path) -> Result<Self, RecordError> {
        let file = File::create(path).map_err(|source| RecordError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Self {
            path: path.to_path_buf(),
            file,
            buf: Vec::with_capacity(CSV_CHUNK + 1024),
            committed: 0,
            failed: false,
            line: Vec::with_capacity(1024),
            text: Vec::new(),
        })
    }

    fn io(&self, source: std::io::Error) -> RecordError {
        RecordError::Io {
            path: self.path.clone(),
            source,
        }
    }

    /// Appends the row in `line`, writing the buffered rows when they fill a chunk.
    fn push_line(&mut self) -> Result<(), RecordError> {
        if self.failed {
            return Err(self.io(std::io::Error::other("an earlier write failed")));
        }
        self.buf.extend_from_slice(&self.line);
        if self.buf.len() >= CSV_CHUNK {
            self.write_buffered()?;
        }
        Ok(())
    }

    /// Writes the buffered rows. When the write fails (a full disk), whatever part of them
    /// reached the file is cut off again, so the file ends with its last complete row.
    fn write_buffered(&mut self) -> Result<(), RecordError> {
        if self.failed || self.buf.is_empty() {
            return Ok(());
        }
        match self.file.write_all(&self.buf) {
            Ok(()) => {
                self.committed += self.buf.len() as u64;
                self.buf.clear();
                Ok(())
            }
            Err(e) => {
                self.failed = true;
                // A device or pipe (written in place) cannot be cut; a file can.
                let _ = self.file.set_len(self.committed);
                Err(self.io(e))
            }
        }
    }
}

impl Recorder for CsvRecorder {
    fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError> {
        self.line.clear();
        self.line.extend_from_slice(b"time");
        for s in signals {
            self.line.push(b',');
            push_field_bytes(&mut self.line, &s.name);
        }
        self.text = signals.iter().map(|s| s.ty == VarType::String).collect();
        self.line.push(b'\n');
        self.push_line()
    }

    fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError> {
        self.line.clear();
        push_f64(&mut self.line, time);
        let mut texts = strings.iter();
        for (&v, &text) in values.iter().zip(&self.text) {
            self.line.push(b',');
            if text {
                push_field_bytes(&mut self.line, texts.next().map_or("", String::as_str));
            } else {
                push_f64(&mut self.line, v);
            }
        }
        self.line.push(b'\n');
        self.push_line()
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        self.write_buffered()
    }

    fn flush(&mut self) -> Result<(), RecordError> {
        self.write_buffered()
    }
}

impl Drop for CsvRecorder {
    /// Rows not yet written reach the file, as a `BufWriter` would.
    fn drop(&mut self) {
        let _ = self.write_buffered();
    }
}

/// Keeps every sample in memory: `time[i]` and `columns[j][i]` for signal `j` (NaN for a
/// String signal, whose text is in `strings`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MemoryRecorder {
    /// The signals, as given to `start`.
    pub signals: Vec<Signal>,
    /// Sample times, s.
    pub time: Vec<f64>,
    /// One column per signal.
    pub columns: Vec<Vec<f64>>,
    /// One column per String signal, in signal order.
    pub strings: Vec<Vec<String>>,
    /// Whether `finish` was called.
    pub finished: bool,
}

impl MemoryRecorder {
    /// The column of `name` (`comp.var`), if recorded.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let j = self.signals.iter().position(|s| s.name == name)?;
        Some(&self.columns[j])
    }

    /// The texts of String signal `name`, if recorded.
    pub fn text_column(&self, name: &str) -> Option<&[String]> {
        let n = self
            .signals
            .iter()
            .filter(|s| s.ty == VarType::String)
            .position(|s| s.name == name)?;
        Some(&self.strings[n])
    }
}

impl Recorder for MemoryRecorder {
    fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError> {
        self.signals = signals.to_vec();
        self.columns = vec![Vec::new(); signals.len()];
        let n = signals.iter().filter(|s| s.ty == VarType::String).count();
        self.strings = vec![Vec::new(); n];
        Ok(())
    }

    fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError> {
        self.time.push(time);
        for (c, &v) in self.columns.iter_mut().zip(values) {
            c.push(v);
        }
        for (c, v) in self.strings.iter_mut().zip(strings) {
            c.push(v.clone());
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        self.finished = true;
        Ok(())
    }
}

/// A boxed or borrowed recorder records as the recorder it points to (every method forwarded,
/// so an override of the defaults is kept).
macro_rules! forward_recorder {
    ($($ptr:ty),*) => {$(
        impl<R: Recorder + ?Sized> Recorder for $ptr {
            fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError> {
                (**self).start(signals)
            }
            fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError> {
                (**self).sample(time, values, strings)
            }
            fn sample_at(
                &mut self,
                tick: u64,
                time: f64,
                values: &[f64],
                strings: &[String],
            ) -> Result<(), RecordError> {
                (**self).sample_at(tick, time, values, strings)
            }
            fn finish(&mut self) -> Result<(), RecordError> {
                (**self).finish()
            }
            fn flush(&mut self) -> Result<(), RecordError> {
                (**self).flush()
            }
        }
    )*};
}

forward_recorder!(Box<R>, &mut R);

/// Sends every call to two recorders (a CSV file and memory for the plot); both are always
/// finished, the first error is returned.
pub struct Tee<'a>(pub &'a mut dyn Recorder, pub &'a mut dyn Recorder);

impl Recorder for Tee<'_> {
    fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError> {
        self.0.start(signals)?;
        self.1.start(signals)
    }

    fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError> {
        self.0.sample(time, values, strings)?;
        self.1.sample(time, values, strings)
    }

    fn sample_at(
        &mut self,
        tick: u64,
        time: f64,
        values: &[f64],
        strings: &[String],
    ) -> Result<(), RecordError> {
        self.0.sample_at(tick, time, values, strings)?;
        self.1.sample_at(tick, time, values, strings)
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
    fn flush(&mut self) -> Result<(), RecordError> {
        self.0.flush()?;
        self.1.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rational::Rational;
    use crate::system::{Component, Port, Rate};

    fn port(name: &str, ty: VarType) -> Port {
        Port {
            name: name.into(),
            vr: 0,
            ty,
            unit: Some("rad".into()),
        }
    }

    fn sys() -> System {
        let c = |name: &str| Component {
            name: name.into(),
            rate: Rate::Continuous,
            inputs: vec![port("tau[1]", VarType::Real)],
            outputs: vec![
                port("theta[1]", VarType::Real),
                port("theta[2]", VarType::Real),
                port("singular", VarType::Boolean),
                port("label", VarType::String),
            ],
            output_dependencies: vec![None; 4],
            parameters: vec![],
            clocks: vec![],
        };
        System {
            name: "s".into(),
            components: vec![c("delta"), c("camera")],
            connections: vec![],
            start_time: Rational::integer(0),
            stop_time: None,
        }
    }

    #[test]
    fn globs() {
        assert!(glob_match("camera.*", "camera.u"));
        assert!(glob_match("delta.theta[*]", "delta.theta[2]"));
        assert!(!glob_match("delta.theta[*]", "delta.dtheta[2]"));
        assert!(glob_match("*.y", "a.y") && !glob_match("*.y", "a.yy"));
        assert!(glob_match("a*b*c", "aXXbYc") && !glob_match("a*b*c", "aXXbY"));
    }

    #[test]
    fn selection_by_default_glob_and_exact_name() {
        let s = sys();
        let names = |v: Vec<Signal>| v.into_iter().map(|s| s.name).collect::<Vec<_>>();
        assert_eq!(
            names(select_signals(&s, &[]).unwrap()),
            [
                "delta.theta[1]",
                "delta.theta[2]",
                "delta.singular",
                "camera.theta[1]",
                "camera.theta[2]",
                "camera.singular"
            ]
        );
        let pats = ["camera.theta[*]", "delta.tau[1]", "camera.theta[1]"].map(String::from);
        assert_eq!(
            names(select_signals(&s, &pats).unwrap()),
            ["camera.theta[1]", "camera.theta[2]", "delta.tau[1]"]
        );
        let e = select_signals(&s, &["ball.*".into()]).unwrap_err();
        assert!(e.to_string().contains("`ball.*`"), "{e}");
        let e = select_signals(&s, &["delta.nope".into()]).unwrap_err();
        assert!(e.to_string().contains("`delta.nope`"), "{e}");
        // Strings: left out by default, recorded when named or matched.
        assert_eq!(unrecorded_strings(&s), ["delta.label", "camera.label"]);
        assert_eq!(
            names(select_signals(&s, &["delta.label".into(), "camera.l*".into()]).unwrap()),
            ["delta.label", "camera.label"]
        );
    }

    #[test]
    fn floats_round_trip_and_csv_is_complete() {
        for x in [
            0.1,
            1.0 / 3.0,
            1e-300,
            -2.5e20,
            1.0 / 120.0,
            123456.789,
            f64::MIN_POSITIVE,
        ] {
            let mut s = String::new();
            write_f64(&mut s, x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
        let mut s = String::new();
        write_f64(&mut s, 1.0);
        assert_eq!(s, "1");
        let dir = std::env::temp_dir().join(format!("mrsim-rec-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("r.csv");
        let sigs =
            select_signals(&sys(), &["delta.theta[*]".into(), "delta.singular".into()]).unwrap();
        {
            let mut r = CsvRecorder::create(&path).unwrap();
            r.start(&sigs).unwrap();
            r.sample(0.0, &[1.5, -0.25, 1.0], &[]).unwrap();
            r.sample(1.0 / 120.0, &[2.0, 3.0, 0.0], &[]).unwrap();
            // Dropped without finish: still flushed.
        }
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "time,delta.theta[1],delta.theta[2],delta.singular\n0,1.5,-0.25,1\n\
             0.008333333333333333,2,3,0\n"
        );
        let mut line = String::new();
        push_field(&mut line, "rb.R[1,2]");
        assert_eq!(line, "\"rb.R[1,2]\"");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The formatting before zmij (core::fmt), the reference for the layout.
    fn fmt_reference(x: f64) -> String {
        let a = x.abs();
        if a == 0.0 || (1e-5..1e16).contains(&a) || !a.is_finite() {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    /// Many f64: random bit patterns (fixed seed), subnormals, zeros, integers, extremes and
    /// the neighbours of every power of ten, each with both signs.
    fn many_f64() -> Vec<f64> {
        let mut v = vec![
            0.0,
            1.0,
            0.1,
            0.5,
            1.0 / 3.0,
            1e-5,
            1e16,
            1e15,
            9007199254740993.0,
            123456.789,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::EPSILON,
            f64::from_bits(1),
            f64::from_bits(0x000f_ffff_ffff_ffff),
            1e300,
            1e-300,
            5e-324,
            f64::INFINITY,
            f64::NAN,
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            // xorshift64*: reproducible, no dependency.
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            state.wrapping_mul(0x2545_f491_4f6c_dd1d)
        };
        for _ in 0..200_000 {
            v.push(f64::from_bits(next()));
        }
        for _ in 0..20_000 {
            v.push(f64::from_bits(next() & 0x000f_ffff_ffff_ffff)); // subnormal
            v.push((next() % 100_000_000) as f64); // integer
            v.push((next() >> 11) as f64); // up to 2^53
            v.push((next() % 2_000_000) as f64 / 2000.0); // a 0.5 ms grid time
        }
        for e in -330..=310 {
            let p: f64 = format!("1e{e}").parse().unwrap();
            v.extend([
                p,
                p.next_up(),
                p.next_down(),
                2.5 * p,
                9.999999999999999 * p,
            ]);
        }
        for i in 0..64 {
            v.push(f64::from_bits(1 << i));
            v.push(2f64.powi(i - 32));
        }
        let negated: Vec<f64> = v.iter().map(|x| -x).collect();
        v.extend(negated);
        v
    }

    /// zmij and core::fmt differ only when x lies exactly halfway between two shortest
    /// decimals: zmij (like ryu) takes the even last digit, core::fmt the upper one. Checks
    /// that this is the case: same layout and length, last digits one apart, and x's exact
    /// expansion is the midpoint (their digits and a 5).
    fn assert_tie(x: f64, ours: &str, reference: &str) {
        let why = format!(
            "bits {:#018x}: zmij {ours}, core::fmt {reference}",
            x.to_bits()
        );
        assert_eq!(ours.len(), reference.len(), "{why}");
        let split = |t: &str| {
            let (m, e) = t.split_once('e').unwrap_or((t, ""));
            (m.to_string(), e.to_string())
        };
        let ((m1, e1), (m2, e2)) = (split(ours), split(reference));
        assert_eq!(e1, e2, "{why}");
        assert_eq!(m1[..m1.len() - 1], m2[..m2.len() - 1], "{why}");
        let (d1, d2) = (m1.as_bytes()[m1.len() - 1], m2.as_bytes()[m2.len() - 1]);
        assert_eq!(d1 % 2, 0, "zmij's tie is to even: {why}");
        assert_eq!(d1.abs_diff(d2), 1, "{why}");
        // The exact value: every significant digit (a double has at most 767).
        let exact = format!("{:.800e}", x.abs());
        let (digits, _) = exact.split_once('e').unwrap();
        let digits: String = digits.chars().filter(char::is_ascii_digit).collect();
        let digits = digits.trim_end_matches('0');
        let shortest: String = m1.chars().filter(char::is_ascii_digit).collect();
        let shortest = shortest.trim_start_matches('0');
        let low = shortest[..shortest.len() - 1].to_string() + &(d1.min(d2) as char).to_string();
        assert_eq!(digits, format!("{low}5"), "{why}");
    }

    #[test]
    fn zmij_text_round_trips_and_is_todays_text() {
        let mut line = Vec::new();
        let (mut checked, mut ties) = (0, 0);
        for x in many_f64() {
            line.clear();
            push_f64(&mut line, x);
            let text = std::str::from_utf8(&line).unwrap();
            let back: f64 = text.parse().unwrap();
            if x.is_nan() {
                assert!(back.is_nan(), "{text}");
            } else {
                assert_eq!(back.to_bits(), x.to_bits(), "{x:e} printed as {text}");
            }
            let reference = fmt_reference(x);
            if text != reference {
                assert_tie(x, text, &reference);
                ties += 1;
            }
            checked += 1;
        }
        assert!(checked > 500_000, "{checked}");
        // Ties are rare (about 1 in 10^4 random bit patterns, never in a demo CSV).
        assert!(ties * 1000 < checked, "{ties} ties in {checked}");
        eprintln!("{ties} ties in {checked} values");
        let mut s = String::from("x = ");
        write_f64(&mut s, -2.5e-7);
        assert_eq!(s, "x = -2.5e-7");
    }

    #[test]
    fn relayout_moves_digits_only() {
        let text = |m: &str, e: Option<&str>, decimal| {
            let mut out = Vec::new();
            relayout(&mut out, m.as_bytes(), e.map(str::as_bytes), decimal);
            String::from_utf8(out).unwrap()
        };
        assert_eq!(text("1.5", Some("-5"), true), "0.000015");
        assert_eq!(text("1", Some("15"), true), "1000000000000000");
        assert_eq!(text("-1.25", Some("2"), true), "-125");
        assert_eq!(text("10000000000000000", None, false), "1e16");
        assert_eq!(text("0.0000015", None, false), "1.5e-6");
        assert_eq!(text("-123.45", None, false), "-1.2345e2");
    }

    #[test]
    fn string_fields_are_quoted_per_rfc_4180() {
        let dir = std::env::temp_dir().join(format!("mrsim-rec-str-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.csv");
        let s = sys();
        let sigs = select_signals(&s, &["delta.theta[1]".into(), "delta.label".into()]).unwrap();
        let mut mem = MemoryRecorder::default();
        {
            let mut csv = CsvRecorder::create(&path).unwrap();
            let mut r = Tee(&mut csv, &mut mem);
            r.start(&sigs).unwrap();
            for (t, text) in [(0.0, "plain"), (0.5, "a,b \"c\"\r\nd"), (1.0, "")] {
                r.sample(t, &[t, f64::NAN], &[text.to_string()]).unwrap();
            }
            r.finish().unwrap();
        }
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "time,delta.theta[1],delta.label\n0,0,plain\n\
             0.5,0.5,\"a,b \"\"c\"\"\r\nd\"\n1,1,\n"
        );
        assert_eq!(
            mem.text_column("delta.label").unwrap(),
            ["plain", "a,b \"c\"\r\nd", ""]
        );
        assert!(
            mem.column("delta.label")
                .unwrap()
                .iter()
                .all(|v| v.is_nan())
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
