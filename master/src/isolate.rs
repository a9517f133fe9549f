//! `mrsim run --isolate`: every FMU instance lives in a process of its own, so an FMU that
//! crashes (segfault, abort, stack overflow) ends the run with a clear error instead of
//! taking mrsim down with it.
//!
//! mrsim re-executes itself ([`std::env::current_exe`]) as the hidden subcommand
//! `mrsim __unit-host FMU INSTANCE`, which extracts and instantiates one FMU and serves the
//! [`Unit`] calls over its stdin/stdout with a small binary protocol (little-endian):
//!
//! * request: opcode `u8`, then its arguments (`u32` count, `u32` value references, values);
//! * reply: `0` then the values read, or `1` then the error: function `str`, time `f64`,
//!   status `u8`, message `str` (`str` = `u32` length + UTF-8 bytes); a `do_step` reply `0`
//!   carries one byte more, `0` done or `1` terminated by the FMU followed by its
//!   fmi2LastSuccessfulTime `f64` (NaN when unknown);
//! * first of all the host sends one reply to "instantiate": `0`, or `1` and the message.
//!
//! [`IsolatedUnit`] is the parent's side. A host that dies (EOF on its stdout, broken pipe)
//! becomes a [`UnitError`] with status Fatal whose message gives the exit status or signal.
//! Children get a TMPDIR of their own inside mrsim's, removed when the last unit is dropped,
//! so even a crashed child leaves no extraction folder behind. FMUs that print to stdout do
//! not disturb the protocol: the host moves stdout to stderr before loading the FMU.

use std::fs::File;
use std::io::{self, BufReader, BufWriter, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, ExitCode, ExitStatus, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use tempfile::TempDir;

use crate::archive::Limits;
use crate::fmu::{Fmu, FmuUnit};
use crate::load::{ComponentInfo, LoadError, UnitFactory};
use crate::unit::{Status, Stepped, Unit, UnitError};

/// The hidden subcommand that hosts one FMU instance.
pub const HOST_COMMAND: &str = "__unit-host";

/// How long a child may take to exit once its stdin is closed, before it is killed.
const EXIT_GRACE: Duration = Duration::from_secs(5);

/// FMI function names a reply may carry (UnitError wants a `&'static str`).
const FUNCTIONS: [&str; 17] = [
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2GetInteger",
    "fmi2SetInteger",
    "fmi2GetBoolean",
    "fmi2SetBoolean",
    "fmi2DoStep",
    "fmi2GetBooleanStatus",
    "fmi2GetRealStatus",
    "fmi2Terminate",
    "fmi2SetString",
    "fmi2GetString",
    "fmi2Instantiate",
    "fmi2FreeInstance",
];

mod op {
    pub const ENTER_INIT: u8 = 1;
    pub const EXIT_INIT: u8 = 2;
    pub const GET_REAL: u8 = 3;
    pub const SET_REAL: u8 = 4;
    pub const GET_INTEGER: u8 = 5;
    pub const SET_INTEGER: u8 = 6;
    pub const GET_BOOLEAN: u8 = 7;
    pub const SET_BOOLEAN: u8 = 8;
    pub const DO_STEP: u8 = 9;
    pub const TERMINATE: u8 = 10;
    pub const SET_STRING: u8 = 11;
    pub const GET_STRING: u8 = 12;
}

fn status_code(s: Status) -> u8 {
    match s {
        Status::Discard => 0,
        Status::Error => 1,
        Status::Fatal => 2,
        Status::Pending => 3,
        Status::Import => 4,
    }
}

fn status_of(b: u8) -> Status {
    match b {
        0 => Status::Discard,
        1 => Status::Error,
        2 => Status::Fatal,
        3 => Status::Pending,
        _ => Status::Import,
    }
}

// --- wire helpers ---

fn put_u32(w: &mut impl Write, x: u32) -> io::Result<()> {
    w.write_all(&x.to_le_bytes())
}
fn put_f64(w: &mut impl Write, x: f64) -> io::Result<()> {
    w.write_all(&x.to_le_bytes())
}
fn put_str(w: &mut impl Write, s: &str) -> io::Result<()> {
    put_u32(w, u32::try_from(s.len()).unwrap_or(u32::MAX))?;
    w.write_all(&s.as_bytes()[..s.len().min(u32::MAX as usize)])
}
fn put_vrs(w: &mut impl Write, vrs: &[u32]) -> io::Result<()> {
    put_u32(w, u32::try_from(vrs.len()).unwrap_or(u32::MAX))?;
    vrs.iter().try_for_each(|&v| put_u32(w, v))
}

fn get_u8(r: &mut impl Read) -> io::Result<u8> {
    let mut b = [0u8; 1];
    r.read_exact(&mut b)?;
    Ok(b[0])
}
fn get_u32(r: &mut impl Read) -> io::Result<u32> {
    let mut b = [0u8; 4];
    r.read_exact(&mut b)?;
    Ok(u32::from_le_bytes(b))
}
fn get_f64(r: &mut impl Read) -> io::Result<f64> {
    let mut b = [0u8; 8];
    r.read_exact(&mut b)?;
    Ok(f64::from_le_bytes(b))
}
/// Counts and lengths are bounded so a corrupt stream cannot ask for huge allocations.
const MAX_LEN: u32 = 1 << 24;
fn get_len(r: &mut impl Read) -> io::Result<usize> {
    let n = get_u32(r)?;
    if n > MAX_LEN {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "length too large",
        ));
    }
    Ok(n as usize)
}
fn get_str(r: &mut impl Read) -> io::Result<String> {
    let n = get_len(r)?;
    let mut b = vec![0u8; n];
    r.read_exact(&mut b)?;
    Ok(String::from_utf8_lossy(&b).into_owned())
}
fn get_vrs(r: &mut impl Read) -> io::Result<Vec<u32>> {
    let n = get_len(r)?;
    (0..n).map(|_| get_u32(r)).collect()
}

// --- the child ---

/// `mrsim __unit-host FMU INSTANCE`: serves one instance until stdin closes.
pub fn host(fmu_path: &Path, instance: &str) -> ExitCode {
    // The protocol keeps the real stdout; whatever the FMU prints goes to stderr.
    let Some(proto) = take_stdout() else {
        eprintln!("mrsim: error: {HOST_COMMAND}: cannot set up the protocol pipe");
        return ExitCode::from(2);
    };
    let mut out = BufWriter::new(proto);
    let mut inp = BufReader::new(io::stdin().lock());
    let opened = Fmu::open(fmu_path, &Limits::default()).and_then(|mut f| {
        f.load_library()?;
        let f = Arc::new(f);
        FmuUnit::instantiate(&f, instance, false)
    });
    let mut unit = match opened {
        Ok(u) => u,
        Err(e) => {
            let _ = out
                .write_all(&[1])
                .and_then(|()| put_str(&mut out, &e.to_string()))
                .and_then(|()| out.flush());
            return ExitCode::from(2);
        }
    };
    if out.write_all(&[0]).and_then(|()| out.flush()).is_err() {
        return ExitCode::from(1);
    }
    loop {
        let opcode = match get_u8(&mut inp) {
            Ok(o) => o,
            // The parent closed the pipe: free the instance (drop) and leave.
            Err(_) => return ExitCode::SUCCESS,
        };
        if serve(&mut unit, opcode, &mut inp, &mut out)
            .and_then(|()| out.flush())
            .is_err()
        {
            return ExitCode::from(1);
        }
    }
}

/// A duplicate of fd 1 for the protocol, with fd 1 itself pointed at stderr.
#[cfg(unix)]
fn take_stdout() -> Option<File> {
    use std::os::fd::AsFd;
    unsafe extern "C" {
        fn dup2(old: i32, new: i32) -> i32;
    }
    let proto = io::stdout().as_fd().try_clone_to_owned().ok()?;
    // SAFETY: plain POSIX dup2 on the process's own standard descriptors.
    if unsafe { dup2(2, 1) } < 0 {
        return None;
    }
    Some(File::from(proto))
}

#[cfg(not(unix))]
fn take_stdout() -> Option<File> {
    use std::os::windows::io::AsHandle;
    let h = io::stdout().as_handle().try_clone_to_owned().ok()?;
    Some(File::from(h))
}

fn reply_err(out: &mut impl Write, e: &UnitError) -> io::Result<()> {
    out.write_all(&[1])?;
    put_str(out, e.function)?;
    put_f64(out, e.time)?;
    out.write_all(&[status_code(e.status)])?;
    put_str(out, &e.message)
}

/// One request: read its arguments, make the call, write the reply.
fn serve(unit: &mut FmuUnit, opcode: u8, r: &mut impl Read, w: &mut impl Write) -> io::Result<()> {
    let result: Result<(), UnitError> = match opcode {
        op::ENTER_INIT => {
            let start = get_f64(r)?;
            let has_stop = get_u8(r)? != 0;
            let stop = get_f64(r)?;
            unit.enter_initialization(start, has_stop.then_some(stop))
        }
        op::EXIT_INIT => unit.exit_initialization(),
        op::TERMINATE => unit.terminate(),
        op::DO_STEP => {
            let (t, h) = (get_f64(r)?, get_f64(r)?);
            return match unit.do_step(t, h) {
                Ok(Stepped::Done) => w.write_all(&[0, 0]),
                Ok(Stepped::Terminated {
                    last_successful_time,
                }) => {
                    w.write_all(&[0, 1])?;
                    put_f64(w, last_successful_time.unwrap_or(f64::NAN))
                }
                Err(e) => reply_err(w, &e),
            };
        }
        op::GET_REAL => {
            let vrs = get_vrs(r)?;
            let mut v = vec![0.0; vrs.len()];
            return match unit.get_real(&vrs, &mut v) {
                Ok(()) => {
                    w.write_all(&[0])?;
                    v.iter().try_for_each(|&x| put_f64(w, x))
                }
                Err(e) => reply_err(w, &e),
            };
        }
        op::GET_INTEGER => {
            let vrs = get_vrs(r)?;
            let mut v = vec![0; vrs.len()];
            return match unit.get_integer(&vrs, &mut v) {
                Ok(()) => {
                    w.write_all(&[0])?;
                    v.iter().try_for_each(|&x| w.write_all(&x.to_le_bytes()))
                }
                Err(e) => reply_err(w, &e),
            };
        }
        op::GET_BOOLEAN => {
            let vrs = get_vrs(r)?;
            let mut v = vec![false; vrs.len()];
            return match unit.get_boolean(&vrs, &mut v) {
                Ok(()) => {
                    w.write_all(&[0])?;
                    v.iter().try_for_each(|&x| w.write_all(&[u8::from(x)]))
                }
                Err(e) => reply_err(w, &e),
            };
        }
        op::SET_REAL => {
            let vrs = get_vrs(r)?;
            let v: Vec<f64> = (0..vrs.len())
                .map(|_| get_f64(r))
                .collect::<io::Result<_>>()?;
            unit.set_real(&vrs, &v)
        }
        op::SET_INTEGER => {
            let vrs = get_vrs(r)?;
            let v: Vec<i32> = (0..vrs.len())
                .map(|_| get_u32(r).map(|x| x as i32))
                .collect::<io::Result<_>>()?;
            unit.set_integer(&vrs, &v)
        }
        op::SET_BOOLEAN => {
            let vrs = get_vrs(r)?;
            let v: Vec<bool> = (0..vrs.len())
                .map(|_| get_u8(r).map(|x| x != 0))
                .collect::<io::Result<_>>()?;
            unit.set_boolean(&vrs, &v)
        }
        op::GET_STRING => {
            let vrs = get_vrs(r)?;
            let mut v = vec![String::new(); vrs.len()];
            return match unit.get_string(&vrs, &mut v) {
                Ok(()) => {
                    w.write_all(&[0])?;
                    v.iter().try_for_each(|x| put_str(w, x))
                }
                Err(e) => reply_err(w, &e),
            };
        }
        op::SET_STRING => {
            let vrs = get_vrs(r)?;
            let v: Vec<String> = (0..vrs.len())
                .map(|_| get_str(r))
                .collect::<io::Result<_>>()?;
            let refs: Vec<&str> = v.iter().map(String::as_str).collect();
            unit.set_string(&vrs, &refs)
        }
        _ => {
            return Err(io::Error::new(io::ErrorKind::InvalidData, "unknown opcode"));
        }
    };
    match result {
        Ok(()) => w.write_all(&[0]),
        Err(e) => reply_err(w, &e),
    }
}

// --- the parent ---

/// One FMU instance in a child process, as a [`Unit`].
pub struct IsolatedUnit {
    name: String,
    child: Child,
    to: Option<BufWriter<ChildStdin>>,
    from: BufReader<ChildStdout>,
    /// Set once the child is gone: the error every later call returns.
    dead: Option<String>,
    /// The children's TMPDIR; removed after the last unit (and its child) is gone.
    _tmp: Arc<TempDir>,
}

/// How a finished child ended, in words.
fn describe(status: ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(sig) = status.signal() {
            let name = match sig {
                4 => " (SIGILL)",
                6 => " (SIGABRT)",
                7 => " (SIGBUS)",
                8 => " (SIGFPE)",
                9 => " (SIGKILL)",
                11 => " (SIGSEGV)",
                15 => " (SIGTERM)",
                _ => "",
            };
            return format!("the isolated FMU process was killed by signal {sig}{name}");
        }
    }
    match status.code() {
        Some(c) => format!("the isolated FMU process exited with status {c}"),
        None => "the isolated FMU process ended".into(),
    }
}

impl IsolatedUnit {
    /// Starts `mrsim __unit-host fmu name` and waits for its instance.
    fn spawn(exe: &Path, fmu: &Path, name: &str, tmp: &Arc<TempDir>) -> Result<Self, String> {
        let mut child = Command::new(exe)
            .arg(HOST_COMMAND)
            .arg(fmu)
            .arg(name)
            .env("TMPDIR", tmp.path())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
        let (Some(to), Some(from)) = (child.stdin.take(), child.stdout.take()) else {
            let _ = child.kill();
            let _ = child.wait();
            return Err("no pipes to the isolated FMU process".into());
        };
        let mut unit = Self {
            name: name.to_string(),
            child,
            to: Some(BufWriter::new(to)),
            from: BufReader::new(from),
            dead: None,
            _tmp: Arc::clone(tmp),
        };
        match get_u8(&mut unit.from) {
            Ok(0) => Ok(unit),
            Ok(_) => Err(get_str(&mut unit.from).unwrap_or_else(|e| e.to_string())),
            Err(_) => {
                let why = unit.reap();
                Err(format!(
                    "{}: component `{name}`: fmi2Instantiate: {why}",
                    fmu.display()
                ))
            }
        }
    }

    /// The child is gone or unusable: close its stdin, collect its status, describe it.
    fn reap(&mut self) -> String {
        self.to = None;
        let t0 = Instant::now();
        let status = loop {
            match self.child.try_wait() {
                Ok(Some(s)) => break Some(s),
                Ok(None) if t0.elapsed() < EXIT_GRACE => {
                    std::thread::sleep(Duration::from_millis(5))
                }
                _ => {
                    let _ = self.child.kill();
                    break self.child.wait().ok();
                }
            }
        };
        let why = status.map_or_else(|| "the isolated FMU process is gone".into(), describe);
        self.dead = Some(why.clone());
        why
    }

    fn fail(&self, function: &'static str, message: String) -> UnitError {
        UnitError {
            component: self.name.clone(),
            function,
            time: 0.0,
            status: Status::Fatal,
            message,
        }
    }

    /// Sends one request (`write` the arguments after the opcode) and reads the status byte
    /// of the reply; on `Ok` the caller reads the values that follow.
    fn call(
        &mut self,
        function: &'static str,
        opcode: u8,
        write: impl FnOnce(&mut BufWriter<ChildStdin>) -> io::Result<()>,
    ) -> Result<(), UnitError> {
        if let Some(why) = &self.dead {
            return Err(self.fail(function, why.clone()));
        }
        let sent = match self.to.as_mut() {
            Some(w) => w
                .write_all(&[opcode])
                .and_then(|()| write(w))
                .and_then(|()| w.flush()),
            None => Err(io::ErrorKind::BrokenPipe.into()),
        };
        let status = sent.and_then(|()| get_u8(&mut self.from));
        match status {
            Ok(0) => Ok(()),
            Ok(_) => {
                let r = &mut self.from;
                let reply = (|| -> io::Result<UnitError> {
                    let f = get_str(r)?;
                    let time = get_f64(r)?;
                    let status = status_of(get_u8(r)?);
                    let message = get_str(r)?;
                    Ok(UnitError {
                        component: self.name.clone(),
                        function: FUNCTIONS
                            .iter()
                            .find(|n| **n == f)
                            .copied()
                            .unwrap_or(function),
                        time,
                        status,
                        message,
                    })
                })();
                match reply {
                    Ok(e) => Err(e),
                    Err(_) => {
                        let why = self.reap();
                        Err(self.fail(function, why))
                    }
                }
            }
            Err(_) => {
                let why = self.reap();
                Err(self.fail(function, why))
            }
        }
    }

    /// Reads `n` values of `size` bytes after an `Ok` reply.
    fn values<const N: usize>(
        &mut self,
        function: &'static str,
        n: usize,
    ) -> Result<Vec<[u8; N]>, UnitError> {
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let mut b = [0u8; N];
            if self.from.read_exact(&mut b).is_err() {
                let why = self.reap();
                return Err(self.fail(function, why));
            }
            out.push(b);
        }
        Ok(out)
    }

    /// Reads `n` strings after an `Ok` reply.
    fn strings(&mut self, function: &'static str, out: &mut [String]) -> Result<(), UnitError> {
        for o in out {
            match get_str(&mut self.from) {
                Ok(s) => *o = s,
                Err(_) => {
                    let why = self.reap();
                    return Err(self.fail(function, why));
                }
            }
        }
        Ok(())
    }
}

impl Unit for IsolatedUnit {
    fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), UnitError> {
        self.call("fmi2EnterInitializationMode", op::ENTER_INIT, |w| {
            put_f64(w, start)?;
            w.write_all(&[u8::from(stop.is_some())])?;
            put_f64(w, stop.unwrap_or(0.0))
        })
    }
    fn exit_initialization(&mut self) -> Result<(), UnitError> {
        self.call("fmi2ExitInitializationMode", op::EXIT_INIT, |_| Ok(()))
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), UnitError> {
        self.call("fmi2GetReal", op::GET_REAL, |w| put_vrs(w, vrs))?;
        for (o, b) in out
            .iter_mut()
            .zip(self.values::<8>("fmi2GetReal", vrs.len())?)
        {
            *o = f64::from_le_bytes(b);
        }
        Ok(())
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), UnitError> {
        self.call("fmi2SetReal", op::SET_REAL, |w| {
            put_vrs(w, vrs)?;
            values.iter().try_for_each(|&x| put_f64(w, x))
        })
    }
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), UnitError> {
        self.call("fmi2GetInteger", op::GET_INTEGER, |w| put_vrs(w, vrs))?;
        for (o, b) in out
            .iter_mut()
            .zip(self.values::<4>("fmi2GetInteger", vrs.len())?)
        {
            *o = i32::from_le_bytes(b);
        }
        Ok(())
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), UnitError> {
        self.call("fmi2SetInteger", op::SET_INTEGER, |w| {
            put_vrs(w, vrs)?;
            values
                .iter()
                .try_for_each(|&x| w.write_all(&x.to_le_bytes()))
        })
    }
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), UnitError> {
        self.call("fmi2GetBoolean", op::GET_BOOLEAN, |w| put_vrs(w, vrs))?;
        for (o, b) in out
            .iter_mut()
            .zip(self.values::<1>("fmi2GetBoolean", vrs.len())?)
        {
            *o = b[0] != 0;
        }
        Ok(())
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), UnitError> {
        self.call("fmi2SetBoolean", op::SET_BOOLEAN, |w| {
            put_vrs(w, vrs)?;
            values.iter().try_for_each(|&x| w.write_all(&[u8::from(x)]))
        })
    }
    fn get_string(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), UnitError> {
        self.call("fmi2GetString", op::GET_STRING, |w| put_vrs(w, vrs))?;
        self.strings("fmi2GetString", out)
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), UnitError> {
        self.call("fmi2SetString", op::SET_STRING, |w| {
            put_vrs(w, vrs)?;
            values.iter().try_for_each(|s| put_str(w, s))
        })
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<Stepped, UnitError> {
        self.call("fmi2DoStep", op::DO_STEP, |w| {
            put_f64(w, t)?;
            put_f64(w, h)
        })?;
        // `values` returns exactly the count asked for.
        if self.values::<1>("fmi2DoStep", 1)?[0] == [0] {
            return Ok(Stepped::Done);
        }
        let last = f64::from_le_bytes(self.values::<8>("fmi2DoStep", 1)?[0]);
        Ok(Stepped::Terminated {
            last_successful_time: last.is_finite().then_some(last),
        })
    }
    fn terminate(&mut self) -> Result<(), UnitError> {
        self.call("fmi2Terminate", op::TERMINATE, |_| Ok(()))
    }
}

impl Drop for IsolatedUnit {
    fn drop(&mut self) {
        // Closing stdin tells the host to free its instance and exit.
        if self.dead.is_none() {
            self.reap();
        }
    }
}

/// The [`UnitFactory`] of `--isolate`: one `mrsim __unit-host` process per component. The
/// system is resolved in this process without loading any binary; each child opens the
/// component's .fmu itself (for an .ssp, inside the archive's extraction folder, which the
/// loader keeps until every child has its instance).
pub struct Isolated {
    exe: PathBuf,
    /// The children's TMPDIR, shared with every unit and removed after the last one.
    tmp: Arc<TempDir>,
}

impl Isolated {
    /// Hosts units with this program itself ([`std::env::current_exe`]), which must be the
    /// `mrsim` binary (it understands the hidden host subcommand).
    pub fn new() -> Result<Self, LoadError> {
        let exe = std::env::current_exe().map_err(|e| LoadError::Isolation {
            message: format!("--isolate: cannot find mrsim itself: {e}"),
        })?;
        Self::with_host(exe)
    }

    /// Hosts units with the `mrsim` binary `exe`.
    pub fn with_host(exe: PathBuf) -> Result<Self, LoadError> {
        let tmp = tempfile::Builder::new()
            .prefix("mrsim-isolate-")
            .tempdir()
            .map_err(|e| LoadError::Isolation {
                message: format!("--isolate: cannot create a temporary folder: {e}"),
            })?;
        Ok(Self {
            exe,
            tmp: Arc::new(tmp),
        })
    }
}

impl UnitFactory for Isolated {
    fn loads_libraries(&self) -> bool {
        false
    }

    fn instantiate(&self, component: &ComponentInfo) -> Result<Box<dyn Unit>, LoadError> {
        let fmu = &component.fmu;
        let unit = IsolatedUnit::spawn(&self.exe, &fmu.path, &component.name, &self.tmp).map_err(
            |message| LoadError::Isolation {
                // The host names the file it was given; inside an .ssp that is a temporary one.
                message: message
                    .replace(&*fmu.path.to_string_lossy(), &fmu.shown.to_string_lossy()),
            },
        )?;
        Ok(Box::new(unit))
    }
}
