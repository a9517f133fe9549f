//! `mrsim run --isolate`: every FMU instance lives in a process of its own, so an FMU that
//! crashes (segfault, abort, stack overflow) ends the run with a clear error instead of
//! taking mrsim down with it.
//!
//! mrsim re-executes itself ([`std::env::current_exe`]) as the hidden subcommand
//! `mrsim __unit-host --dir DIR --requests R --replies W FMU INSTANCE`, which instantiates one
//! FMU from the folder mrsim already extracted it to (one extraction per FMU file, shared by
//! every instance and counted once in the disk budget) and serves the [`Unit`] calls over two
//! pipes of their own, descriptors R and W (the host's stdin is /dev/null and its stdout goes
//! to mrsim's stderr, so an FMU that reads stdin or prints cannot disturb the protocol). The
//! protocol is small and binary (little-endian):
//!
//! * request: opcode `u8`, then its arguments (`u32` count, `u32` value references, values);
//! * reply: `0` then the values read, or `1` then the error: function `str`, time `f64`,
//!   status `u8`, message `str` (`str` = `u32` length + UTF-8 bytes); a `do_step` reply `0`
//!   carries one byte more, `0` done or `1` terminated by the FMU followed by its
//!   fmi2LastSuccessfulTime `f64` (NaN when unknown);
//! * first of all the host sends one reply to "instantiate": `0`, or `1` and the message.
//!
//! [`IsolatedUnit`] is the parent's side. It never waits on the pipe alone: it polls the pipe
//! in slices of 20 ms and looks at the host itself (waitpid) in between, so a host that exits
//! is seen even when a grandchild it forked keeps the pipe open; a call that takes longer than
//! the call timeout kills the host. Either becomes a [`UnitError`] with status Fatal whose
//! message gives the exit status or signal, or the time waited. Children get a TMPDIR of their
//! own inside mrsim's, removed when the last unit is dropped, so even a crashed child leaves no
//! folder behind; they ignore SIGINT and SIGHUP (mrsim stops them itself) and are killed by the
//! kernel if mrsim dies (PR_SET_PDEATHSIG).

use std::fs::File;
use std::io::{self, BufReader, BufWriter, Read, Write};
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd, RawFd};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitCode, ExitStatus, Stdio};
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use tempfile::TempDir;

use crate::fmu::Fmu;
use crate::load::{ComponentInfo, LoadError, UnitFactory};
use crate::unit::{Request, Status, Stepped, Unit, UnitError};

/// The hidden subcommand that hosts one FMU instance.
pub const HOST_COMMAND: &str = "__unit-host";

/// How long a child may take to exit once its stdin is closed, before it is killed.
const EXIT_GRACE: Duration = Duration::from_secs(5);

use crate::guard::FUNCTIONS;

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

/// Where the host finds its FMU and its protocol (the hidden subcommand's arguments).
pub struct HostArgs<'a> {
    /// The .fmu (for messages).
    pub fmu: &'a Path,
    /// The folder mrsim extracted it to.
    pub dir: &'a Path,
    /// The instance name.
    pub instance: &'a str,
    /// Descriptor the requests arrive on.
    pub requests: RawFd,
    /// Descriptor the replies go to.
    pub replies: RawFd,
    /// The FMI 3.0 clock intervals as scheduled ([`ComponentInfo::clock_intervals`]).
    pub clock_intervals: &'a [crate::rational::Rational],
    /// The FMI 3.0 interface the component chose (`None`: the description's default).
    pub interface: Option<crate::fmu::Interface>,
}

/// `mrsim __unit-host ...`: serves one instance until the request pipe closes.
pub fn host(args: &HostArgs<'_>) -> ExitCode {
    crate::guard::host_setup();
    // SAFETY: the parent passes these two descriptors open and owned by nobody else here;
    // they are closed on exec (an FMU that runs a program does not hand them on).
    let (req, rep) = unsafe {
        libc::fcntl(args.requests, libc::F_SETFD, libc::FD_CLOEXEC);
        libc::fcntl(args.replies, libc::F_SETFD, libc::FD_CLOEXEC);
        (
            File::from_raw_fd(args.requests),
            File::from_raw_fd(args.replies),
        )
    };
    let mut out = BufWriter::new(rep);
    let mut inp = BufReader::new(req);
    let opened = Fmu::open_extracted(args.fmu, args.dir, args.interface).and_then(|mut f| {
        f.load_library()?;
        let f = Arc::new(f);
        crate::fmu::instantiate(&f, args.instance, false, args.clock_intervals)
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
        if serve(unit.as_mut(), opcode, &mut inp, &mut out)
            .and_then(|()| out.flush())
            .is_err()
        {
            return ExitCode::from(1);
        }
    }
}

fn reply_err(out: &mut impl Write, e: &UnitError) -> io::Result<()> {
    out.write_all(&[1])?;
    put_str(out, e.function)?;
    put_f64(out, e.time)?;
    out.write_all(&[status_code(e.status)])?;
    put_str(out, &e.message)
}

/// One request: read its arguments, make the call, write the reply.
fn serve(unit: &mut dyn Unit, opcode: u8, r: &mut impl Read, w: &mut impl Write) -> io::Result<()> {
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
                    request,
                }) => {
                    w.write_all(&[0, 1 + request as u8])?;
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

/// Why a wait for the host's reply ended without one.
#[derive(Debug, Clone, Copy)]
enum Gone {
    /// The host process exited (or was killed).
    Exited,
    /// The call took longer than the call timeout.
    TimedOut(Duration),
    /// mrsim received a signal and the host did not answer within the grace.
    Interrupted,
}

/// After a signal the host gets this long to answer a call, then it is killed.
const INTERRUPT_GRACE: Duration = Duration::from_secs(2);

/// The reply pipe, read only when poll says so; between 20 ms slices the host process itself
/// is checked (waitpid), then the call's deadline and mrsim's signal flag.
struct Replies {
    pipe: File,
    child: Child,
    timeout: Option<Duration>,
    /// Of the call in progress.
    started: Instant,
    interrupted_at: Option<Instant>,
    gone: Option<Gone>,
}

impl Replies {
    fn poll(&self, ms: i32) -> io::Result<bool> {
        let mut p = libc::pollfd {
            fd: self.pipe.as_raw_fd(),
            events: libc::POLLIN,
            revents: 0,
        };
        // SAFETY: one valid pollfd.
        let r = unsafe { libc::poll(&mut p, 1, ms) };
        if r < 0 {
            let e = io::Error::last_os_error();
            return if e.kind() == io::ErrorKind::Interrupted {
                Ok(false)
            } else {
                Err(e)
            };
        }
        Ok(r > 0)
    }
}

impl Read for Replies {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        if self.gone.is_some() {
            return Err(io::Error::other("the isolated FMU process is gone"));
        }
        loop {
            if self.poll(20)? {
                return self.pipe.read(buf);
            }
            let gone = if matches!(self.child.try_wait(), Ok(Some(_)) | Err(_)) {
                // What it wrote before exiting is still read.
                if self.poll(0)? {
                    return self.pipe.read(buf);
                }
                Some(Gone::Exited)
            } else if let Some(t) = self.timeout.filter(|t| self.started.elapsed() > *t) {
                Some(Gone::TimedOut(t))
            } else if crate::guard::SIGNAL.load(Ordering::Relaxed) != 0 {
                let at = *self.interrupted_at.get_or_insert_with(Instant::now);
                (at.elapsed() > INTERRUPT_GRACE).then_some(Gone::Interrupted)
            } else {
                None
            };
            if let Some(g) = gone {
                self.gone = Some(g);
                return Err(io::Error::other("no reply from the isolated FMU process"));
            }
        }
    }
}

/// One FMU instance in a child process, as a [`Unit`].
pub struct IsolatedUnit {
    name: String,
    to: Option<BufWriter<File>>,
    from: BufReader<Replies>,
    /// Set once the child is gone: the error every later call returns.
    dead: Option<String>,
    /// The extraction folder the host loads from; kept until the host is gone.
    _fmu: Arc<Fmu>,
    /// The children's TMPDIR; removed after the last unit (and its child) is gone.
    _tmp: Arc<TempDir>,
}

/// How a finished child ended, in words.
fn describe(status: ExitStatus) -> String {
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
    match status.code() {
        Some(c) => format!("the isolated FMU process exited with status {c}"),
        None => "the isolated FMU process ended".into(),
    }
}

/// A pipe whose both ends are closed on exec: (read end, write end).
fn pipe() -> io::Result<(OwnedFd, OwnedFd)> {
    let mut fds = [0; 2];
    // SAFETY: pipe2 fills two descriptors, which we then own.
    if unsafe { libc::pipe2(fds.as_mut_ptr(), libc::O_CLOEXEC) } < 0 {
        return Err(io::Error::last_os_error());
    }
    // SAFETY: both are fresh descriptors owned by nobody else.
    Ok(unsafe { (OwnedFd::from_raw_fd(fds[0]), OwnedFd::from_raw_fd(fds[1])) })
}

impl IsolatedUnit {
    /// Starts the host of component `name` of `fmu` and waits for its instance.
    fn spawn(
        exe: &Path,
        fmu: &Arc<Fmu>,
        name: &str,
        clocks: &[crate::rational::Rational],
        tmp: &Arc<TempDir>,
        timeout: Option<Duration>,
    ) -> Result<Self, String> {
        let (req_r, req_w) = pipe().map_err(|e| format!("--isolate: pipe: {e}"))?;
        let (rep_r, rep_w) = pipe().map_err(|e| format!("--isolate: pipe: {e}"))?;
        let (child_in, child_out) = (req_r.as_raw_fd(), rep_w.as_raw_fd());
        // The host's stdout is a copy of mrsim's stderr. SAFETY: plain dup of fd 2.
        let stdout = unsafe { libc::dup(2) };
        let stdout = if stdout >= 0 {
            // SAFETY: a fresh descriptor from dup.
            Stdio::from(unsafe { OwnedFd::from_raw_fd(stdout) })
        } else {
            Stdio::null()
        };
        let mut cmd = Command::new(exe);
        cmd.arg(HOST_COMMAND)
            .arg("--dir")
            .arg(fmu.dir())
            .arg("--requests")
            .arg(child_in.to_string())
            .arg("--replies")
            .arg(child_out.to_string());
        if !clocks.is_empty() {
            let list: Vec<String> = clocks.iter().map(ToString::to_string).collect();
            cmd.arg("--clocks").arg(list.join(","));
        }
        if let Some(i) = fmu.interface {
            cmd.arg("--interface").arg(i.name());
        }
        cmd.arg(&fmu.path)
            .arg(name)
            .env("TMPDIR", tmp.path())
            .stdin(Stdio::null())
            .stdout(stdout)
            .stderr(Stdio::inherit());
        // SAFETY: only fcntl between fork and exec (async-signal-safe): the host's two protocol
        // descriptors are kept open across exec, every other one of ours is closed on exec.
        unsafe {
            cmd.pre_exec(move || {
                for fd in [child_in, child_out] {
                    if libc::fcntl(fd, libc::F_SETFD, 0) < 0 {
                        return Err(io::Error::last_os_error());
                    }
                }
                Ok(())
            });
        }
        let child = cmd
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
        drop((req_r, rep_w));
        let mut unit = Self {
            name: name.to_string(),
            to: Some(BufWriter::new(File::from(req_w))),
            from: BufReader::new(Replies {
                pipe: File::from(rep_r),
                child,
                timeout,
                started: Instant::now(),
                interrupted_at: None,
                gone: None,
            }),
            dead: None,
            _fmu: Arc::clone(fmu),
            _tmp: Arc::clone(tmp),
        };
        match get_u8(&mut unit.from) {
            Ok(0) => Ok(unit),
            Ok(_) => Err(get_str(&mut unit.from).unwrap_or_else(|e| e.to_string())),
            Err(_) => {
                let why = unit.reap(true);
                Err(format!(
                    "{}: component `{name}`: fmi2Instantiate: {why}",
                    fmu.path.display()
                ))
            }
        }
    }

    fn child(&mut self) -> &mut Child {
        &mut self.from.get_mut().child
    }

    /// The child is gone or unusable: close its pipe, collect its status (killing it at once
    /// when it timed out or mrsim is stopping, after a grace otherwise), describe it.
    fn reap(&mut self, in_call: bool) -> String {
        self.to = None;
        let gone = self.from.get_ref().gone;
        let grace = match gone {
            Some(Gone::TimedOut(_) | Gone::Interrupted) => Duration::ZERO,
            _ if crate::guard::SIGNAL.load(Ordering::Relaxed) != 0 => INTERRUPT_GRACE,
            _ => EXIT_GRACE,
        };
        let t0 = Instant::now();
        let status = loop {
            match self.child().try_wait() {
                Ok(Some(s)) => break Some(s),
                Ok(None) if t0.elapsed() < grace => std::thread::sleep(Duration::from_millis(5)),
                _ => {
                    let _ = self.child().kill();
                    break self.child().wait().ok();
                }
            }
        };
        let ended = status.map_or_else(|| "the isolated FMU process is gone".into(), describe);
        let why = match gone {
            Some(Gone::TimedOut(t)) => format!(
                "no reply within {} s (call timeout, --call-timeout): the isolated FMU process \
                 was killed",
                t.as_secs_f64()
            ),
            Some(Gone::Interrupted) => {
                "mrsim was interrupted and the isolated FMU process did not answer: it was \
                 killed"
                    .into()
            }
            Some(Gone::Exited) | None if in_call => format!("{ended} during the call"),
            _ => ended,
        };
        self.dead = Some(why.clone());
        why
    }

    /// The FMI 3.0 name of an FMI 2.0 call (the protocol's opcodes are named as FMI 2.0's) when
    /// the host runs an FMI 3.0 FMU.
    fn versioned(&self, function: &'static str) -> &'static str {
        if self._fmu.model.fmi3.is_none() {
            return function;
        }
        match function {
            "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "fmi3EnterInitializationMode",
            "fmi2ExitInitializationMode" => "fmi3ExitInitializationMode",
            "fmi2GetReal" => "fmi3GetFloat64",
            "fmi2SetReal" => "fmi3SetFloat64",
            "fmi2GetInteger" => "fmi3GetInt32",
            "fmi2SetInteger" => "fmi3SetInt32",
            "fmi2GetBoolean" => "fmi3GetBoolean",
            "fmi2SetBoolean" => "fmi3SetBoolean",
            "fmi2GetString" => "fmi3GetString",
            "fmi2SetString" => "fmi3SetString",
            "fmi2DoStep" => "fmi3DoStep",
            "fmi2Terminate" => "fmi3Terminate",
            "fmi2Instantiate" => "fmi3InstantiateCoSimulation",
            "fmi2FreeInstance" => "fmi3FreeInstance",
            other => other,
        }
    }

    fn fail(&self, function: &'static str, message: String) -> UnitError {
        UnitError {
            component: self.name.clone(),
            function: self.versioned(function),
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
        write: impl FnOnce(&mut BufWriter<File>) -> io::Result<()>,
    ) -> Result<(), UnitError> {
        if let Some(why) = &self.dead {
            return Err(self.fail(function, why.clone()));
        }
        {
            let r = self.from.get_mut();
            r.started = Instant::now();
            r.interrupted_at = None;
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
                let fallback = self.versioned(function);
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
                            .unwrap_or(fallback),
                        time,
                        status,
                        message,
                    })
                })();
                match reply {
                    Ok(e) => Err(e),
                    Err(_) => {
                        let why = self.reap(true);
                        Err(self.fail(function, why))
                    }
                }
            }
            Err(_) => {
                let why = self.reap(true);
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
                let why = self.reap(true);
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
                    let why = self.reap(true);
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
        let request = match self.values::<1>("fmi2DoStep", 1)?[0] {
            [0] => return Ok(Stepped::Done),
            [2] => Request::Fmi3DoStep,
            [3] => Request::Fmi3UpdateDiscreteStates,
            _ => Request::Fmi2Discard,
        };
        let last = f64::from_le_bytes(self.values::<8>("fmi2DoStep", 1)?[0]);
        Ok(Stepped::Terminated {
            last_successful_time: last.is_finite().then_some(last),
            request,
        })
    }
    fn terminate(&mut self) -> Result<(), UnitError> {
        self.call("fmi2Terminate", op::TERMINATE, |_| Ok(()))
    }
}

impl Drop for IsolatedUnit {
    fn drop(&mut self) {
        // Closing the request pipe tells the host to free its instance and exit.
        if self.dead.is_none() {
            self.reap(false);
        }
    }
}

/// Default call timeout under `--isolate`: a call that has not returned after a minute is
/// taken as a hang.
pub const DEFAULT_CALL_TIMEOUT: Duration = Duration::from_secs(60);

/// The [`UnitFactory`] of `--isolate`: one `mrsim __unit-host` process per component. The
/// system is resolved in this process without loading any binary; each child loads the
/// component's FMU from the folder this process extracted it to (one per FMU file).
pub struct Isolated {
    exe: PathBuf,
    /// The children's TMPDIR, shared with every unit and removed after the last one.
    tmp: Arc<TempDir>,
    timeout: Option<Duration>,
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
        crate::guard::track_temp_dir(tmp.path());
        Ok(Self {
            exe,
            tmp: Arc::new(tmp),
            timeout: Some(DEFAULT_CALL_TIMEOUT),
        })
    }

    /// A call that does not return within `timeout` kills its host (`None`: wait forever).
    /// Default: [`DEFAULT_CALL_TIMEOUT`].
    pub fn call_timeout(mut self, timeout: Option<Duration>) -> Self {
        self.timeout = timeout;
        self
    }
}

impl UnitFactory for Isolated {
    fn loads_libraries(&self) -> bool {
        false
    }

    fn instantiate(&self, component: &ComponentInfo) -> Result<Box<dyn Unit>, LoadError> {
        let fmu = &component.fmu;
        let unit = IsolatedUnit::spawn(
            &self.exe,
            fmu,
            &component.name,
            &component.clock_intervals,
            &self.tmp,
            self.timeout,
        )
        .map_err(|message| LoadError::Isolation {
            // The host names the file it was given; inside an .ssp that is a temporary one.
            message: message.replace(&*fmu.path.to_string_lossy(), &fmu.shown.to_string_lossy()),
        })?;
        Ok(Box::new(unit))
    }
}
