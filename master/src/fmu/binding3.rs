//! The FMI 3.0 Co-Simulation binary: fmi-sys's `Fmi3Binding` (libloading inside), mrsim's
//! logger, and [`Fmi3Unit`], one FMI 3.0 Co-Simulation instance per component.
//!
//! Status policy, as for FMI 2.0 (`binding.rs`; FMI 3.0 §2.2.3): fmi3OK passes, fmi3Warning is
//! printed and passes, fmi3Discard, fmi3Error and fmi3Fatal become a [`UnitError`] with the
//! FMU's last message; after fmi3Error only fmi3FreeInstance is called, after fmi3Fatal nothing
//! on any instance of the FMU (instance and callbacks leaked, library never unloaded).
//! terminateSimulation = true from fmi3DoStep or fmi3UpdateDiscreteStates is the FMU asking to
//! end the run ([`Stepped::Terminated`]); afterwards only getters and fmi3Terminate are called.
//!
//! Values: the runner's value references are mrsim's element indices
//! (`model_description3.rs`); each call reads or writes whole FMU variables (an array in one
//! call, FMI 3.0 §2.2.6.1) and picks the elements asked for.
//!
//! Clocks (FMI 3.0 §2.2.8, §4.2): an FMU with input clocks and hasEventMode is instantiated with
//! eventModeUsed = true and stepped by the runner at its clock rate (the gcd of its clocks'
//! intervals and shifts, [`clock_period`]). At each of its communication points it is put in
//! Event Mode (fmi3EnterEventMode, except at the start, where fmi3ExitInitializationMode leaves
//! it there) and the clocks due at that point are activated (fmi3SetClock); the runner then sets
//! inputs and reads outputs as at any point (set and get in Event Mode resolve feedthrough), and
//! `do_step` ends the event: fmi3UpdateDiscreteStates until discreteStatesNeedUpdate is false,
//! fmi3EnterStepMode, fmi3DoStep. Clocked variables are touched only while one of their clocks
//! is active (FMI 3.0 §2.2.6.2): otherwise a read returns the value read at the last activation
//! and a write is dropped (the runner writes every input again at the next point).
//! Which clocks are due is exact: the n-th point is at n times the rate after the start, and a
//! clock is due when that minus its shift is a non-negative multiple of its interval.

use std::collections::HashMap;
use std::ffi::{CString, c_char, c_uint, c_void};
use std::mem::ManuallyDrop;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use fmi_sys::fmi3 as sys;

use super::binding::{Env, mrsim_fmu_log, text};
use super::model_description3::{Fmi3Description, Fmi3Type, clock_period};
use super::{Fmu, FmuError, Fp};
use crate::rational::Rational;
use crate::unit::{Request, Status, Stepped, Unit, UnitError};

functions!(
    Fmi3Binding;
    required:
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    fmi3FreeInstance: fmi3FreeInstanceTYPE,
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    fmi3Terminate: fmi3TerminateTYPE,
    fmi3DoStep: fmi3DoStepTYPE;
    // Needed only by FMUs with variables of these types, or with clocks.
    optional:
    fmi3GetFloat64: fmi3GetFloat64TYPE,
    fmi3SetFloat64: fmi3SetFloat64TYPE,
    fmi3GetFloat32: fmi3GetFloat32TYPE,
    fmi3SetFloat32: fmi3SetFloat32TYPE,
    fmi3GetInt8: fmi3GetInt8TYPE,
    fmi3SetInt8: fmi3SetInt8TYPE,
    fmi3GetUInt8: fmi3GetUInt8TYPE,
    fmi3SetUInt8: fmi3SetUInt8TYPE,
    fmi3GetInt16: fmi3GetInt16TYPE,
    fmi3SetInt16: fmi3SetInt16TYPE,
    fmi3GetUInt16: fmi3GetUInt16TYPE,
    fmi3SetUInt16: fmi3SetUInt16TYPE,
    fmi3GetInt32: fmi3GetInt32TYPE,
    fmi3SetInt32: fmi3SetInt32TYPE,
    fmi3GetUInt32: fmi3GetUInt32TYPE,
    fmi3SetUInt32: fmi3SetUInt32TYPE,
    fmi3GetInt64: fmi3GetInt64TYPE,
    fmi3SetInt64: fmi3SetInt64TYPE,
    fmi3GetUInt64: fmi3GetUInt64TYPE,
    fmi3SetUInt64: fmi3SetUInt64TYPE,
    fmi3GetBoolean: fmi3GetBooleanTYPE,
    fmi3SetBoolean: fmi3SetBooleanTYPE,
    fmi3GetString: fmi3GetStringTYPE,
    fmi3SetString: fmi3SetStringTYPE,
    fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    fmi3SetClock: fmi3SetClockTYPE,
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
);

/// clockUpdate of Scheduled Execution: mrsim activates only time-based input clocks, which
/// never call it (FMI 3.0 §5.2.1: output and triggered clocks do).
unsafe extern "C" fn mrsim_clock_update(_env: sys::fmi3InstanceEnvironment) {}
/// lockPreemption / unlockPreemption: mrsim activates one partition at a time, in one thread,
/// so there is nothing to lock.
unsafe extern "C" fn mrsim_no_preemption() {}

/// A loaded FMI 3.0 library with its functions.
pub struct Library3 {
    fns: Fns,
    binding: ManuallyDrop<sys::Fmi3Binding>,
    /// Set when an instance returned fmi3Fatal: nothing is called any more, nothing unloaded.
    poisoned: Arc<AtomicBool>,
}

impl Library3 {
    /// dlopens `binary` and looks up every function mrsim calls.
    pub(crate) fn load(binary: &Path, shown: &Path, fmu: &Path) -> Result<Self, FmuError> {
        // SAFETY: loading a library runs its initialisers; that is what importing an FMU means.
        let binding = unsafe { sys::Fmi3Binding::new(binary) }.map_err(|e| FmuError::Library {
            fmu: fmu.to_path_buf(),
            library: shown.to_path_buf(),
            message: e.to_string(),
        })?;
        let fns = Fns::lookup(&binding, shown)?;
        Ok(Self {
            fns,
            binding: ManuallyDrop::new(binding),
            poisoned: Arc::new(AtomicBool::new(false)),
        })
    }
}

impl Drop for Library3 {
    fn drop(&mut self) {
        if !self.poisoned.load(Ordering::Relaxed) {
            // SAFETY: dropped once; every instance holds an Arc to the Fmu owning this library.
            unsafe { ManuallyDrop::drop(&mut self.binding) };
        }
    }
}

/// FMI 3.0 logMessage callback (not variadic: the message is already formatted).
///
/// # Safety
/// As [`mrsim_fmu_log`]: `env` is NULL or the `Env` given at instantiation.
unsafe extern "C" fn mrsim_fmu3_log(
    env: *mut c_void,
    status: c_uint,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: forwarded unchanged; fmi3Status numbers OK..Fatal as fmi2Status does.
    unsafe { mrsim_fmu_log(env, std::ptr::null(), status, category, message) }
}

/// Where the instance is in the FMI 3.0 Co-Simulation state machine, as far as mrsim cares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Instantiated,
    Initialization,
    /// Event Mode; `updated` once fmi3UpdateDiscreteStates deactivated the clocks.
    Event {
        updated: bool,
    },
    Step,
    /// The FMU asked to terminate: getters and fmi3Terminate only.
    Ended,
    Terminated,
    Failed,
    Fatal,
}

/// Elements of one FMU type picked from a call's value references.
#[derive(Default)]
struct Plan {
    /// FMU value references, each once.
    vrs: Vec<u32>,
    /// Values they serialize to.
    total: usize,
    /// (index in the call, position in the serialized values).
    picks: Vec<(usize, usize)>,
    /// (variable index, position of its first value), one per entry of `vrs`.
    vars: Vec<(usize, usize)>,
}

/// A value type of the FMI 3.0 setters, kept as f64 in the shadow of the inputs (exact for
/// every value mrsim can set: f64, f32 and i32 values, booleans as 0/1).
trait Shadowed: Copy {
    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
}
macro_rules! shadowed {
    ($($t:ty),*) => {$(
        impl Shadowed for $t {
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
        }
    )*};
}
shadowed!(f64, f32, i8, u8, i16, u16, i32, u32, i64, u64);
impl Shadowed for bool {
    fn from_f64(x: f64) -> Self {
        x != 0.0
    }
    fn to_f64(self) -> f64 {
        f64::from(u8::from(self))
    }
}

/// One FMI 3.0 Co-Simulation instance of an [`Fmu`].
pub struct Fmi3Unit {
    inst: sys::fmi3Instance,
    fns: Fns,
    mode: Mode,
    time: f64,
    warnings: u32,
    name: String,
    slot: usize,
    poisoned: Arc<AtomicBool>,
    env: *mut Env,
    event_mode: bool,
    /// Input clocks: (value reference, interval, shift).
    clocks: Vec<(u32, Rational, Rational)>,
    /// The clock rate ([`clock_period`]).
    period: Option<Rational>,
    /// Clocks whose interval is asked of the FMU: (index in `clocks`, vr, supportsFraction).
    from_fmu: Vec<(usize, u32, bool)>,
    /// Communication points passed (0 at the start).
    point: i64,
    /// Scheduled Execution (FMI 3.0 §5): the clocks in activation order at one instant
    /// (priority, then file order), as indices into `clocks`; `None` for Co-Simulation.
    partitions: Option<Vec<usize>>,
    /// The start time, s: activation times are start + n * rate, rounded once.
    start: f64,
    /// The next point's Event Mode is still to be entered.
    pending: bool,
    /// Per clock: active in the current Event Mode.
    active: Vec<bool>,
    /// Last value read of each clocked element (numbers as f64: exact for every i32).
    held: HashMap<u32, f64>,
    held_str: HashMap<u32, String>,
    /// Per input or parameter variable set so far: its values (see [`Shadowed`]).
    shadow: HashMap<usize, Vec<f64>>,
    _strings: [CString; 3],
    fmu: Arc<Fmu>,
}

impl Fmi3Unit {
    /// fmi3InstantiateCoSimulation (not visible, earlyReturnAllowed = false, no intermediate
    /// update; eventModeUsed = true when the FMU has clocks and hasEventMode).
    ///
    /// `scheduled` are the clock intervals the runner schedules (one per clock, as
    /// [`crate::load::ComponentInfo::clock_intervals`]); empty: the description's.
    pub fn instantiate(
        fmu: &Arc<Fmu>,
        component: &str,
        verbose: bool,
        scheduled: &[Rational],
    ) -> Result<Self, FmuError> {
        let inst_err = |message: String| FmuError::Instantiate {
            fmu: fmu.shown.clone(),
            component: component.to_string(),
            message,
        };
        let lib = fmu
            .library3()
            .ok_or_else(|| inst_err("the FMU's library is not loaded".into()))?;
        let d = fmi3(fmu);
        let event_mode = d.event_mode_used();
        if d.scheduled {
            for (name, present) in [
                (
                    "fmi3InstantiateScheduledExecution",
                    lib.fns.fmi3InstantiateScheduledExecution.is_some(),
                ),
                (
                    "fmi3ActivateModelPartition",
                    lib.fns.fmi3ActivateModelPartition.is_some(),
                ),
            ] {
                if !present {
                    return Err(inst_err(format!(
                        "the FMU offers Scheduled Execution only, but does not export {name}"
                    )));
                }
            }
        }
        if event_mode {
            let f = &lib.fns;
            for (name, present) in [
                ("fmi3EnterEventMode", f.fmi3EnterEventMode.is_some()),
                ("fmi3EnterStepMode", f.fmi3EnterStepMode.is_some()),
                (
                    "fmi3UpdateDiscreteStates",
                    f.fmi3UpdateDiscreteStates.is_some(),
                ),
                ("fmi3SetClock", f.fmi3SetClock.is_some()),
            ] {
                if !present {
                    return Err(inst_err(format!(
                        "the FMU has clocks and hasEventMode, but does not export {name}"
                    )));
                }
            }
        }
        let cstr = |what: &str, s: &str| {
            CString::new(s).map_err(|_| inst_err(format!("the {what} contains a NUL byte")))
        };
        let name = cstr("component name", component)?;
        let token = cstr("instantiationToken", &fmu.model.guid)?;
        // FMI 3.0 §4.2.1: an absolute path with a trailing separator.
        let mut res = fmu.dir().join("resources");
        res = res.canonicalize().unwrap_or(res);
        let mut res = res.to_string_lossy().into_owned();
        res.push('/');
        let res = cstr("resource path", &res)?;
        let env = Box::into_raw(Box::new(Env::new(component, verbose)));
        let slot = crate::guard::register_component(component);
        let instantiate = if d.scheduled {
            "fmi3InstantiateScheduledExecution"
        } else {
            "fmi3InstantiateCoSimulation"
        };
        let inst = match lib.fns.fmi3InstantiateScheduledExecution {
            // SAFETY: the strings live in the unit; `env` until after fmi3FreeInstance; the
            // callbacks are plain functions.
            Some(f) if d.scheduled => crate::guard::in_call(slot, instantiate, 0.0, || unsafe {
                f(
                    name.as_ptr(),
                    token.as_ptr(),
                    res.as_ptr(),
                    false,
                    verbose,
                    env.cast(),
                    Some(mrsim_fmu3_log),
                    Some(mrsim_clock_update),
                    Some(mrsim_no_preemption),
                    Some(mrsim_no_preemption),
                )
            }),
            // SAFETY: as above.
            _ => crate::guard::in_call(slot, instantiate, 0.0, || unsafe {
                (lib.fns.fmi3InstantiateCoSimulation)(
                    name.as_ptr(),
                    token.as_ptr(),
                    res.as_ptr(),
                    false,
                    verbose,
                    event_mode,
                    false,
                    std::ptr::null(),
                    0,
                    env.cast(),
                    Some(mrsim_fmu3_log),
                    None,
                )
            }),
        };
        if inst.is_null() {
            // SAFETY: no instance, so the FMU keeps no pointer to `env`.
            let env = unsafe { Box::from_raw(env) };
            let said = env
                .last
                .lock()
                .ok()
                .and_then(|mut l| l.take())
                .map(|s| s.text);
            return Err(inst_err(match said {
                Some(m) => format!("{instantiate} returned NULL: {m}"),
                None => format!("{instantiate} returned NULL (the FMU logged no reason)"),
            }));
        }
        let mut d = d.clone();
        if scheduled.len() == d.clocks.len() {
            for (c, &x) in d.clocks.iter_mut().zip(scheduled) {
                c.interval = x;
            }
        }
        let clocks: Vec<_> = d
            .clocks
            .iter()
            .map(|c| (c.vr, c.interval, c.shift))
            .collect();
        // Fixed clocks whose interval the FMU computes from a parameter: asked for in
        // Initialization Mode (FMI 3.0 §2.2.8.3) and checked against the schedule.
        let from_fmu: Vec<(usize, u32, bool)> = d
            .clocks
            .iter()
            .enumerate()
            .filter(|(_, c)| c.parameter.is_some())
            .map(|(k, c)| (k, c.vr, c.supports_fraction))
            .collect();
        let partitions = d.scheduled.then(|| {
            let mut order: Vec<usize> = (0..d.clocks.len()).collect();
            order.sort_by_key(|&k| (d.clocks[k].priority.unwrap_or(u32::MAX), k));
            order
        });
        Ok(Self {
            inst,
            partitions,
            start: 0.0,
            fns: lib.fns,
            mode: Mode::Instantiated,
            time: 0.0,
            warnings: 0,
            name: component.to_string(),
            slot,
            poisoned: Arc::clone(&lib.poisoned),
            env,
            event_mode,
            active: vec![false; clocks.len()],
            period: clock_period(&d),
            clocks,
            from_fmu,
            point: 0,
            pending: false,
            held: HashMap::new(),
            held_str: HashMap::new(),
            shadow: HashMap::new(),
            _strings: [name, token, res],
            fmu: Arc::clone(fmu),
        })
    }

    /// The component name.
    pub fn name(&self) -> &str {
        &self.name
    }

    fn desc(&self) -> &Fmi3Description {
        fmi3(&self.fmu)
    }

    fn env(&self) -> &Env {
        // SAFETY: `env` came from Box::into_raw and is freed only in Drop.
        unsafe { &*self.env }
    }

    #[cold]
    fn error(&self, function: &'static str, status: Status, message: String) -> UnitError {
        UnitError {
            component: self.name.clone(),
            function,
            time: self.time,
            status,
            message,
        }
    }

    /// Refuses what the state machine no longer allows; marks the start of a call; enters the
    /// pending Event Mode first.
    fn usable(&mut self, function: &'static str) -> Result<(), UnitError> {
        let env = self.env();
        env.call_start
            .store(env.count.load(Ordering::Relaxed), Ordering::Relaxed);
        if self.mode == Mode::Fatal || self.poisoned.load(Ordering::Relaxed) {
            self.mode = Mode::Fatal;
            return Err(self.error(
                function,
                Status::Fatal,
                "not called: this FMU returned fmi3Fatal earlier".into(),
            ));
        }
        if self.mode == Mode::Failed {
            return Err(self.error(
                function,
                Status::Error,
                "not called: this instance returned fmi3Error earlier".into(),
            ));
        }
        if self.pending && self.partitions.is_some() {
            // Scheduled Execution: the inputs are set first, the partitions run before the
            // first read (or the time moves on).
            if function.starts_with("fmi3Get") || function == "fmi3DoStep" {
                self.pending = false;
                self.activate_due()?;
            }
        } else if self.pending && function != "fmi3Terminate" {
            self.pending = false;
            self.enter_event()?;
        }
        Ok(())
    }

    /// Scheduled Execution: fmi3ActivateModelPartition for each clock due at the current
    /// point, in priority order, at its exact time (start + n * rate, rounded once).
    fn activate_due(&mut self) -> Result<(), UnitError> {
        const F: &str = "fmi3ActivateModelPartition";
        let (Some(order), Some(p)) = (self.partitions.clone(), self.period) else {
            return Ok(());
        };
        let f = self
            .fns
            .fmi3ActivateModelPartition
            .ok_or_else(|| self.missing(F))?;
        let Some(now) = p.checked_mul(Rational::integer(self.point)) else {
            return Err(self.error(
                F,
                Status::Import,
                format!(
                    "not called: point {} overflows the clock rate {p} s",
                    self.point
                ),
            ));
        };
        let t = self.start + now.to_f64();
        for k in order {
            let (vr, interval, shift) = self.clocks[k];
            let due = now
                .checked_sub(shift)
                .filter(|d| d.num() >= 0)
                .and_then(|d| d.ratio_integer(interval))
                .is_some();
            if !due {
                continue;
            }
            let (slot, inst) = (self.slot, self.inst);
            // SAFETY: `inst` is live.
            let s = crate::guard::in_call(slot, F, t, || unsafe { f(inst, vr, t) });
            self.check(F, s)?;
        }
        Ok(())
    }

    fn last_message(&self) -> String {
        let env = self.env();
        let start = env.call_start.load(Ordering::Relaxed);
        env.last
            .lock()
            .ok()
            .and_then(|l| l.as_ref().filter(|s| s.seq > start).map(|s| s.text.clone()))
            .unwrap_or_else(|| "the FMU logged no message".into())
    }

    fn check(&mut self, function: &'static str, s: sys::fmi3Status) -> Result<(), UnitError> {
        match s {
            sys::fmi3Status_fmi3OK => Ok(()),
            sys::fmi3Status_fmi3Warning => {
                // As for FMI 2.0: the FMU's own warning was printed by the logger; say
                // something only when it logged nothing, and not endlessly.
                let env = self.env();
                let said =
                    env.count.load(Ordering::Relaxed) > env.call_start.load(Ordering::Relaxed);
                if !said && self.warnings < MAX_WARNINGS {
                    self.warnings += 1;
                    let more = if self.warnings == MAX_WARNINGS {
                        " (further silent warnings of this instance are not reported)"
                    } else {
                        ""
                    };
                    eprintln!(
                        "[{}] {function} returned fmi3Warning at t = {} s{more}",
                        crate::text::escape_control(&self.name),
                        self.time
                    );
                }
                Ok(())
            }
            other => {
                let st = match other {
                    sys::fmi3Status_fmi3Discard => Status::Discard,
                    sys::fmi3Status_fmi3Error => Status::Error,
                    sys::fmi3Status_fmi3Fatal => Status::Fatal,
                    _ => Status::Import,
                };
                match st {
                    Status::Fatal => {
                        self.mode = Mode::Fatal;
                        self.poisoned.store(true, Ordering::Relaxed);
                    }
                    Status::Error | Status::Import => self.mode = Mode::Failed,
                    _ => {}
                }
                let mut m = self.last_message();
                if st == Status::Import {
                    m = format!("(status value {other}, not an fmi3Status) {m}");
                }
                Err(self.error(function, st, m))
            }
        }
    }

    fn missing(&self, function: &'static str) -> UnitError {
        self.error(
            function,
            Status::Import,
            format!("the FMU does not export {function}, which its variables need"),
        )
    }

    /// Whether clock `vr` is active now.
    fn clock_active(&self, vr: u32) -> bool {
        matches!(self.mode, Mode::Event { updated: false })
            && self
                .clocks
                .iter()
                .zip(&self.active)
                .any(|(c, &a)| a && c.0 == vr)
    }

    /// Whether the variable of element `e` may be touched now (module doc, Clocks).
    fn reachable(&self, var: usize) -> bool {
        let v = &self.desc().variables[var];
        !self.event_mode
            || v.clocks.is_empty()
            || matches!(self.mode, Mode::Initialization | Mode::Instantiated)
            || v.clocks.iter().any(|&c| self.clock_active(c))
    }

    /// The elements of `es` of FMU type `ty`, and (for reads) the unreachable ones of that
    /// type, whose indices go to `held`.
    fn plan(
        &self,
        function: &'static str,
        es: &[u32],
        ty: Fmi3Type,
        held: &mut Vec<usize>,
    ) -> Result<Plan, UnitError> {
        let d = self.desc();
        let mut plan = Plan::default();
        let mut base: HashMap<usize, usize> = HashMap::new();
        for (i, &e) in es.iter().enumerate() {
            let Some(el) = d.elements.get(e as usize) else {
                return Err(self.error(
                    function,
                    Status::Import,
                    format!("no variable has mrsim reference {e} (a bug in the caller)"),
                ));
            };
            let v = &d.variables[el.var];
            if v.ty != ty {
                continue;
            }
            if !self.reachable(el.var) {
                held.push(i);
                continue;
            }
            let b = *base.entry(el.var).or_insert_with(|| {
                plan.vrs.push(v.vr);
                plan.vars.push((el.var, plan.total));
                plan.total += v.len();
                plan.total - v.len()
            });
            plan.picks.push((i, b + el.offset));
        }
        Ok(plan)
    }

    fn element_name(&self, e: u32) -> String {
        self.fmu
            .model
            .variables
            .get(e as usize)
            .map_or_else(|| format!("#{e}"), |v| v.name.clone())
    }

    fn range(&self, function: &'static str, e: u32, value: String) -> UnitError {
        self.error(
            function,
            Status::Import,
            format!(
                "`{}` = {value} does not fit its type (mrsim's Integer is 32-bit)",
                self.element_name(e)
            ),
        )
    }

    /// fmi3EnterEventMode (unless already there) and fmi3SetClock for the clocks due at the
    /// current point.
    fn enter_event(&mut self) -> Result<(), UnitError> {
        if !matches!(self.mode, Mode::Event { .. }) {
            let f = self
                .fns
                .fmi3EnterEventMode
                .ok_or_else(|| self.missing("fmi3EnterEventMode"))?;
            let (slot, time, inst) = (self.slot, self.time, self.inst);
            // SAFETY: `inst` is live.
            let s = crate::guard::in_call(slot, "fmi3EnterEventMode", time, || unsafe { f(inst) });
            self.check("fmi3EnterEventMode", s)?;
        }
        self.mode = Mode::Event { updated: false };
        let Some(p) = self.period else {
            return Ok(());
        };
        let now = p.checked_mul(Rational::integer(self.point));
        let mut due = Vec::new();
        for (k, &(vr, interval, shift)) in self.clocks.iter().enumerate() {
            let on = now
                .and_then(|x| x.checked_sub(shift))
                .filter(|d| d.num() >= 0)
                .and_then(|d| d.ratio_integer(interval))
                .is_some();
            self.active[k] = on;
            if on {
                due.push(vr);
            }
        }
        if due.is_empty() {
            return Ok(());
        }
        let f = self
            .fns
            .fmi3SetClock
            .ok_or_else(|| self.missing("fmi3SetClock"))?;
        let on = vec![true; due.len()];
        let (slot, time, inst) = (self.slot, self.time, self.inst);
        // SAFETY: `inst` is live; both arrays have due.len() elements.
        let s = crate::guard::in_call(slot, "fmi3SetClock", time, || unsafe {
            f(inst, due.as_ptr(), due.len(), on.as_ptr())
        });
        self.check("fmi3SetClock", s)
    }

    /// In Initialization Mode, with the parameters set: each clock whose interval a parameter
    /// sets must have the interval mrsim schedules (fmi3GetIntervalFraction when the clock
    /// supportsFraction, else fmi3GetIntervalDecimal read as the simplest fraction).
    fn check_intervals(&mut self) -> Result<(), UnitError> {
        for &(k, vr, fraction) in &self.from_fmu.clone() {
            let want = self.clocks[k].1;
            let (slot, inst, time) = (self.slot, self.inst, self.time);
            let (got, how) = if fraction {
                const F: &str = "fmi3GetIntervalFraction";
                let f = self
                    .fns
                    .fmi3GetIntervalFraction
                    .ok_or_else(|| self.missing(F))?;
                let (mut c, mut r, mut q) = (0u64, 0u64, 0);
                // SAFETY: `inst` is live; one value reference, one slot per out-array.
                let s = crate::guard::in_call(slot, F, time, || unsafe {
                    f(inst, &vr, 1, &mut c, &mut r, &mut q)
                });
                self.check(F, s)?;
                let got = i64::try_from(c)
                    .ok()
                    .zip(i64::try_from(r).ok())
                    .and_then(|(c, r)| Rational::new(c, r).ok());
                (got, format!("{F} gives {c}/{r} s"))
            } else {
                const F: &str = "fmi3GetIntervalDecimal";
                let f = self
                    .fns
                    .fmi3GetIntervalDecimal
                    .ok_or_else(|| self.missing(F))?;
                let (mut x, mut q) = (0.0, 0);
                // SAFETY: `inst` is live; one value reference, one slot per out-array.
                let s = crate::guard::in_call(slot, F, time, || unsafe {
                    f(inst, &vr, 1, &mut x, &mut q)
                });
                self.check(F, s)?;
                let got = (x.is_finite() && x > 0.0)
                    .then(|| Rational::from_f64(x, super::model_description3::MAX_DEN).ok())
                    .flatten();
                (got, format!("{F} gives {x} s"))
            };
            if got != Some(want) {
                let d = fmi3(&self.fmu);
                let c = &d.clocks[k];
                let param = c
                    .parameter
                    .map(|j| self.fmu.model.variables[j].name.clone())
                    .unwrap_or_default();
                return Err(self.error(
                    "fmi3ExitInitializationMode",
                    Status::Import,
                    format!(
                        "not called: clock `{}`: {how} in Initialization Mode, but mrsim \
                         schedules it every {want} s from parameter `{param}`",
                        c.name
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Ends the Event Mode of a step's start: fmi3UpdateDiscreteStates until no update is
    /// needed, then fmi3EnterStepMode. `Some` when the FMU asked to terminate.
    fn leave_event(&mut self, t: f64) -> Result<Option<Stepped>, UnitError> {
        let f = self
            .fns
            .fmi3UpdateDiscreteStates
            .ok_or_else(|| self.missing("fmi3UpdateDiscreteStates"))?;
        for _ in 0..MAX_EVENT_ITERATIONS {
            let (mut again, mut end, mut a, mut b, mut c) = (false, false, false, false, false);
            let mut next = 0.0;
            let (slot, inst) = (self.slot, self.inst);
            // SAFETY: `inst` is live; every out-argument points to a local.
            let s = crate::guard::in_call(slot, "fmi3UpdateDiscreteStates", t, || unsafe {
                f(
                    inst, &mut again, &mut end, &mut a, &mut b, &mut c, &mut next,
                )
            });
            self.check("fmi3UpdateDiscreteStates", s)?;
            self.mode = Mode::Event { updated: true };
            if end {
                self.mode = Mode::Ended;
                return Ok(Some(Stepped::Terminated {
                    last_successful_time: Some(t),
                    request: Request::Fmi3UpdateDiscreteStates,
                }));
            }
            if !again {
                let f = self
                    .fns
                    .fmi3EnterStepMode
                    .ok_or_else(|| self.missing("fmi3EnterStepMode"))?;
                // SAFETY: `inst` is live.
                let s = crate::guard::in_call(slot, "fmi3EnterStepMode", t, || unsafe { f(inst) });
                self.check("fmi3EnterStepMode", s)?;
                self.mode = Mode::Step;
                return Ok(None);
            }
        }
        Err(self.error(
            "fmi3UpdateDiscreteStates",
            Status::Import,
            format!(
                "discreteStatesNeedUpdate still true after {MAX_EVENT_ITERATIONS} iterations at \
                 one instant"
            ),
        ))
    }
}

/// Printed silent fmi3Warning returns per instance.
const MAX_WARNINGS: u32 = 10;

/// Event iterations allowed at one instant before mrsim gives up (a runaway FMU must not hang).
const MAX_EVENT_ITERATIONS: usize = 1000;

fn fmi3(fmu: &Fmu) -> &Fmi3Description {
    fmu.model
        .fmi3
        .as_deref()
        .expect("an FMI 3.0 unit is made from an FMI 3.0 model description")
}

/// Reads the elements of one FMU integer type into `$out` (range-checked to i32).
macro_rules! get_ints {
    ($self:ident, $F:expr, $es:ident, $out:ident, $held:ident, $($ty:ident => $f:ident: $t:ty),*) => {$(
        let plan = $self.plan($F, $es, Fmi3Type::$ty, &mut $held)?;
        if !plan.vrs.is_empty() {
            let get = $self.fns.$f.ok_or_else(|| $self.missing(stringify!($f)))?;
            let mut buf: Vec<$t> = vec![<$t>::default(); plan.total];
            let (slot, time, inst) = ($self.slot, $self.time, $self.inst);
            // SAFETY: `inst` is live; `buf` holds plan.total values, the sizes of plan.vrs.
            let s = crate::guard::in_call(slot, stringify!($f), time, || unsafe {
                get(inst, plan.vrs.as_ptr(), plan.vrs.len(), buf.as_mut_ptr(), buf.len())
            });
            $self.check(stringify!($f), s)?;
            for &(i, pos) in &plan.picks {
                let x = buf[pos];
                $out[i] = i32::try_from(x).map_err(|_| $self.range(stringify!($f), $es[i], x.to_string()))?;
            }
        }
    )*};
}

/// Writes the elements of one FMU integer type from `$vals` (range-checked).
macro_rules! set_ints {
    ($self:ident, $F:expr, $es:ident, $vals:ident, $($ty:ident => $f:ident: $t:ty),*) => {$(
        let mut dropped = Vec::new();
        let plan = $self.plan($F, $es, Fmi3Type::$ty, &mut dropped)?;
        if !plan.vrs.is_empty() {
            let set = $self.fns.$f.ok_or_else(|| $self.missing(stringify!($f)))?;
            let mut buf = $self.whole::<$t>(&plan);
            for &(i, pos) in &plan.picks {
                buf[pos] = <$t>::try_from($vals[i]).map_err(|_| $self.range(stringify!($f), $es[i], $vals[i].to_string()))?;
            }
            let (slot, time, inst) = ($self.slot, $self.time, $self.inst);
            // SAFETY: `inst` is live; `buf` holds plan.total values.
            let s = crate::guard::in_call(slot, stringify!($f), time, || unsafe {
                set(inst, plan.vrs.as_ptr(), plan.vrs.len(), buf.as_ptr(), buf.len())
            });
            $self.check(stringify!($f), s)?;
            $self.wrote(&plan, &buf);
        }
    )*};
}

impl Fmi3Unit {
    /// A buffer for whole variables being written (FMI 3.0 sets an array whole): the values
    /// last set, or the start values, of the elements this call does not set.
    fn whole<T: Shadowed>(&mut self, plan: &Plan) -> Vec<T> {
        let mut buf = Vec::with_capacity(plan.total);
        for &(var, _) in &plan.vars {
            let values = self.shadow_of(var);
            buf.extend(values.iter().map(|&x| T::from_f64(x)));
        }
        buf
    }

    /// Remembers what a successful set wrote.
    fn wrote<T: Shadowed>(&mut self, plan: &Plan, buf: &[T]) {
        for &(var, at) in &plan.vars {
            let n = self.desc().variables[var].len();
            let values: Vec<f64> = buf[at..at + n].iter().map(|x| x.to_f64()).collect();
            self.shadow.insert(var, values);
        }
    }

    /// The values of input or parameter `var` as last set, else its start values.
    fn shadow_of(&mut self, var: usize) -> &[f64] {
        if !self.shadow.contains_key(&var) {
            let d = fmi3(&self.fmu);
            let n = d.variables[var].len();
            let first = d.elements.iter().position(|e| e.var == var).unwrap_or(0);
            let values = (first..first + n)
                .map(|e| {
                    let start = self
                        .fmu
                        .model
                        .variables
                        .get(e)
                        .and_then(|v| v.start.as_deref());
                    match start.map(str::trim) {
                        Some("true") => 1.0,
                        Some("false") | None => 0.0,
                        Some(s) => s.parse().unwrap_or(0.0),
                    }
                })
                .collect();
            self.shadow.insert(var, values);
        }
        &self.shadow[&var]
    }

    /// Strings are not shadowed: an array of them is set whole or not at all.
    fn whole_strings(
        &self,
        function: &'static str,
        plan: &Plan,
        es: &[u32],
    ) -> Result<Vec<CString>, UnitError> {
        if plan.picks.len() != plan.total {
            return Err(self.error(
                function,
                Status::Import,
                format!(
                    "{} of the {} elements of a String array are set: mrsim sets String arrays \
                     whole (`{}`)",
                    plan.picks.len(),
                    plan.total,
                    self.element_name(es[plan.picks.first().map_or(0, |p| p.0)])
                ),
            ));
        }
        Ok(vec![CString::default(); plan.total])
    }

    fn remember(&mut self, es: &[u32], picks: &[(usize, usize)], value: impl Fn(usize) -> f64) {
        let d = self.desc();
        let clocked: Vec<u32> = picks
            .iter()
            .map(|&(i, _)| es[i])
            .filter(|&e| {
                d.elements
                    .get(e as usize)
                    .is_some_and(|el| !d.variables[el.var].clocks.is_empty())
            })
            .collect();
        if clocked.is_empty() {
            return;
        }
        for &(i, _) in picks {
            if clocked.contains(&es[i]) {
                self.held.insert(es[i], value(i));
            }
        }
    }
}

impl Unit for Fmi3Unit {
    fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), UnitError> {
        const F: &str = "fmi3EnterInitializationMode";
        self.usable(F)?;
        self.time = start;
        self.start = start;
        let (slot, inst, f) = (self.slot, self.inst, self.fns.fmi3EnterInitializationMode);
        // SAFETY: `inst` is live.
        let s = crate::guard::in_call(slot, F, start, || unsafe {
            f(inst, false, 0.0, start, stop.is_some(), stop.unwrap_or(0.0))
        });
        self.check(F, s)?;
        self.mode = Mode::Initialization;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), UnitError> {
        const F: &str = "fmi3ExitInitializationMode";
        self.usable(F)?;
        let (slot, inst, f, t) = (
            self.slot,
            self.inst,
            self.fns.fmi3ExitInitializationMode,
            self.time,
        );
        self.check_intervals()?;
        // SAFETY: `inst` is live.
        let s = crate::guard::in_call(slot, F, t, || unsafe { f(inst) });
        self.check(F, s)?;
        if self.event_mode {
            // FMI 3.0 §4.2.1: with eventModeUsed the FMU is now in Event Mode at the start.
            self.mode = Mode::Event { updated: false };
            self.enter_event()?;
        } else {
            // Scheduled Execution: Clock Activation Mode, the start's partitions pending.
            self.mode = Mode::Step;
            self.pending = self.partitions.is_some();
        }
        Ok(())
    }

    fn get_real(&mut self, es: &[u32], out: &mut [f64]) -> Result<(), UnitError> {
        const F: &str = "fmi3GetFloat64";
        self.usable(F)?;
        let mut held = Vec::new();
        for ty in [Fmi3Type::Float64, Fmi3Type::Float32] {
            let plan = self.plan(F, es, ty, &mut held)?;
            if plan.vrs.is_empty() {
                continue;
            }
            let (slot, time, inst) = (self.slot, self.time, self.inst);
            if ty == Fmi3Type::Float64 {
                let get = self.fns.fmi3GetFloat64.ok_or_else(|| self.missing(F))?;
                let mut buf = vec![0.0f64; plan.total];
                // SAFETY: `inst` is live; `buf` holds plan.total values.
                let s = crate::guard::in_call(slot, F, time, || unsafe {
                    get(
                        inst,
                        plan.vrs.as_ptr(),
                        plan.vrs.len(),
                        buf.as_mut_ptr(),
                        buf.len(),
                    )
                });
                self.check(F, s)?;
                for &(i, pos) in &plan.picks {
                    out[i] = buf[pos];
                }
            } else {
                const G: &str = "fmi3GetFloat32";
                let get = self.fns.fmi3GetFloat32.ok_or_else(|| self.missing(G))?;
                let mut buf = vec![0.0f32; plan.total];
                // SAFETY: as above.
                let s = crate::guard::in_call(slot, G, time, || unsafe {
                    get(
                        inst,
                        plan.vrs.as_ptr(),
                        plan.vrs.len(),
                        buf.as_mut_ptr(),
                        buf.len(),
                    )
                });
                self.check(G, s)?;
                for &(i, pos) in &plan.picks {
                    out[i] = f64::from(buf[pos]);
                }
            }
            let vals: Vec<f64> = out.to_vec();
            self.remember(es, &plan.picks, |i| vals[i]);
        }
        for i in held {
            out[i] = self.held.get(&es[i]).copied().unwrap_or(f64::NAN);
        }
        Ok(())
    }

    fn set_real(&mut self, es: &[u32], values: &[f64]) -> Result<(), UnitError> {
        const F: &str = "fmi3SetFloat64";
        self.usable(F)?;
        for ty in [Fmi3Type::Float64, Fmi3Type::Float32] {
            let mut dropped = Vec::new();
            let plan = self.plan(F, es, ty, &mut dropped)?;
            if plan.vrs.is_empty() {
                continue;
            }
            let (slot, time, inst) = (self.slot, self.time, self.inst);
            if ty == Fmi3Type::Float64 {
                let set = self.fns.fmi3SetFloat64.ok_or_else(|| self.missing(F))?;
                let mut buf = self.whole::<f64>(&plan);
                for &(i, pos) in &plan.picks {
                    buf[pos] = values[i];
                }
                // SAFETY: `inst` is live; `buf` holds plan.total values.
                let s = crate::guard::in_call(slot, F, time, || unsafe {
                    set(
                        inst,
                        plan.vrs.as_ptr(),
                        plan.vrs.len(),
                        buf.as_ptr(),
                        buf.len(),
                    )
                });
                self.check(F, s)?;
                self.wrote(&plan, &buf);
            } else {
                const G: &str = "fmi3SetFloat32";
                let set = self.fns.fmi3SetFloat32.ok_or_else(|| self.missing(G))?;
                let mut buf = self.whole::<f32>(&plan);
                for &(i, pos) in &plan.picks {
                    buf[pos] = values[i] as f32;
                }
                // SAFETY: as above.
                let s = crate::guard::in_call(slot, G, time, || unsafe {
                    set(
                        inst,
                        plan.vrs.as_ptr(),
                        plan.vrs.len(),
                        buf.as_ptr(),
                        buf.len(),
                    )
                });
                self.check(G, s)?;
                self.wrote(&plan, &buf);
            }
        }
        Ok(())
    }

    fn get_integer(&mut self, es: &[u32], out: &mut [i32]) -> Result<(), UnitError> {
        const F: &str = "fmi3GetInt32";
        self.usable(F)?;
        let mut held = Vec::new();
        get_ints!(self, F, es, out, held,
            Int8 => fmi3GetInt8: i8, UInt8 => fmi3GetUInt8: u8, Int16 => fmi3GetInt16: i16,
            UInt16 => fmi3GetUInt16: u16, Int32 => fmi3GetInt32: i32, UInt32 => fmi3GetUInt32: u32,
            Int64 => fmi3GetInt64: i64, UInt64 => fmi3GetUInt64: u64,
            Enumeration => fmi3GetInt64: i64);
        let all: Vec<(usize, usize)> = (0..es.len())
            .filter(|i| !held.contains(i))
            .map(|i| (i, 0))
            .collect();
        let vals: Vec<f64> = out.iter().map(|&x| f64::from(x)).collect();
        self.remember(es, &all, |i| vals[i]);
        for i in held {
            out[i] = self.held.get(&es[i]).map_or(0, |&x| x as i32);
        }
        Ok(())
    }

    fn set_integer(&mut self, es: &[u32], values: &[i32]) -> Result<(), UnitError> {
        const F: &str = "fmi3SetInt32";
        self.usable(F)?;
        set_ints!(self, F, es, values,
            Int8 => fmi3SetInt8: i8, UInt8 => fmi3SetUInt8: u8, Int16 => fmi3SetInt16: i16,
            UInt16 => fmi3SetUInt16: u16, Int32 => fmi3SetInt32: i32, UInt32 => fmi3SetUInt32: u32,
            Int64 => fmi3SetInt64: i64, UInt64 => fmi3SetUInt64: u64,
            Enumeration => fmi3SetInt64: i64);
        Ok(())
    }

    fn get_boolean(&mut self, es: &[u32], out: &mut [bool]) -> Result<(), UnitError> {
        const F: &str = "fmi3GetBoolean";
        self.usable(F)?;
        let mut held = Vec::new();
        let plan = self.plan(F, es, Fmi3Type::Boolean, &mut held)?;
        if !plan.vrs.is_empty() {
            let get = self.fns.fmi3GetBoolean.ok_or_else(|| self.missing(F))?;
            let mut buf = vec![false; plan.total];
            let (slot, time, inst) = (self.slot, self.time, self.inst);
            // SAFETY: `inst` is live; `buf` holds plan.total values.
            let s = crate::guard::in_call(slot, F, time, || unsafe {
                get(
                    inst,
                    plan.vrs.as_ptr(),
                    plan.vrs.len(),
                    buf.as_mut_ptr(),
                    buf.len(),
                )
            });
            self.check(F, s)?;
            for &(i, pos) in &plan.picks {
                out[i] = buf[pos];
            }
            let vals: Vec<f64> = out.iter().map(|&b| f64::from(u8::from(b))).collect();
            self.remember(es, &plan.picks, |i| vals[i]);
        }
        for i in held {
            out[i] = self.held.get(&es[i]).is_some_and(|&x| x != 0.0);
        }
        Ok(())
    }

    fn set_boolean(&mut self, es: &[u32], values: &[bool]) -> Result<(), UnitError> {
        const F: &str = "fmi3SetBoolean";
        self.usable(F)?;
        let mut dropped = Vec::new();
        let plan = self.plan(F, es, Fmi3Type::Boolean, &mut dropped)?;
        if plan.vrs.is_empty() {
            return Ok(());
        }
        let set = self.fns.fmi3SetBoolean.ok_or_else(|| self.missing(F))?;
        let mut buf = self.whole::<bool>(&plan);
        for &(i, pos) in &plan.picks {
            buf[pos] = values[i];
        }
        let (slot, time, inst) = (self.slot, self.time, self.inst);
        // SAFETY: `inst` is live; `buf` holds plan.total values.
        let s = crate::guard::in_call(slot, F, time, || unsafe {
            set(
                inst,
                plan.vrs.as_ptr(),
                plan.vrs.len(),
                buf.as_ptr(),
                buf.len(),
            )
        });
        self.check(F, s)?;
        self.wrote(&plan, &buf);
        Ok(())
    }

    fn get_string(&mut self, es: &[u32], out: &mut [String]) -> Result<(), UnitError> {
        const F: &str = "fmi3GetString";
        self.usable(F)?;
        let mut held = Vec::new();
        let plan = self.plan(F, es, Fmi3Type::String, &mut held)?;
        if !plan.vrs.is_empty() {
            let get = self.fns.fmi3GetString.ok_or_else(|| self.missing(F))?;
            let mut buf: Vec<sys::fmi3String> = vec![std::ptr::null(); plan.total];
            let (slot, time, inst) = (self.slot, self.time, self.inst);
            // SAFETY: `inst` is live; `buf` holds plan.total pointers.
            let s = crate::guard::in_call(slot, F, time, || unsafe {
                get(
                    inst,
                    plan.vrs.as_ptr(),
                    plan.vrs.len(),
                    buf.as_mut_ptr(),
                    buf.len(),
                )
            });
            self.check(F, s)?;
            for &(i, pos) in &plan.picks {
                if buf[pos].is_null() {
                    return Err(self.error(
                        F,
                        Status::Import,
                        format!(
                            "the FMU returned a NULL string for `{}`",
                            self.element_name(es[i])
                        ),
                    ));
                }
                out[i].clear();
                // SAFETY: a NUL-terminated string, valid until the FMU's next call.
                out[i].push_str(&unsafe { text(buf[pos]) });
                let clocked = {
                    let d = self.desc();
                    !d.variables[d.elements[es[i] as usize].var]
                        .clocks
                        .is_empty()
                };
                if clocked {
                    self.held_str.insert(es[i], out[i].clone());
                }
            }
        }
        for i in held {
            out[i] = self.held_str.get(&es[i]).cloned().unwrap_or_default();
        }
        Ok(())
    }

    fn set_string(&mut self, es: &[u32], values: &[&str]) -> Result<(), UnitError> {
        const F: &str = "fmi3SetString";
        self.usable(F)?;
        let mut dropped = Vec::new();
        let plan = self.plan(F, es, Fmi3Type::String, &mut dropped)?;
        if plan.vrs.is_empty() {
            return Ok(());
        }
        let set = self.fns.fmi3SetString.ok_or_else(|| self.missing(F))?;
        let mut owned: Vec<CString> = self.whole_strings(F, &plan, es)?;
        for &(i, pos) in &plan.picks {
            owned[pos] = CString::new(values[i]).map_err(|_| {
                self.error(
                    F,
                    Status::Import,
                    "a string value contains a NUL byte".into(),
                )
            })?;
        }
        let ptrs: Vec<sys::fmi3String> = owned.iter().map(|s| s.as_ptr()).collect();
        let (slot, time, inst) = (self.slot, self.time, self.inst);
        // SAFETY: `inst` is live; `ptrs` holds plan.total strings that outlive the call.
        let s = crate::guard::in_call(slot, F, time, || unsafe {
            set(
                inst,
                plan.vrs.as_ptr(),
                plan.vrs.len(),
                ptrs.as_ptr(),
                ptrs.len(),
            )
        });
        self.check(F, s)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Stepped, UnitError> {
        const F: &str = "fmi3DoStep";
        self.usable(F)?;
        if self.mode == Mode::Ended {
            return Err(self.error(
                F,
                Status::Import,
                "not called: the FMU asked to terminate (a bug in the caller)".into(),
            ));
        }
        self.time = t;
        if let (Some(_), Some(p)) = (&self.partitions, self.period) {
            // Scheduled Execution has no fmi3DoStep: the next point's partitions are pending.
            // The runner steps it from tick to tick of its clocks, so the point (in clock-rate
            // units) is recovered from the end time, which is exact to far below one unit.
            self.time = t + h;
            self.point = ((self.time - self.start) / p.to_f64()).round() as i64;
            self.pending = true;
            return Ok(Stepped::Done);
        }
        if matches!(self.mode, Mode::Event { .. })
            && let Some(end) = self.leave_event(t)?
        {
            return Ok(end);
        }
        let (mut event, mut end, mut early) = (false, false, false);
        let mut last = f64::NAN;
        let (slot, inst, f) = (self.slot, self.inst, self.fns.fmi3DoStep);
        // SAFETY: `inst` is live; every out-argument points to a local.
        let s = crate::guard::in_call(slot, F, t, || unsafe {
            f(
                inst, t, h, true, &mut event, &mut end, &mut early, &mut last,
            )
        });
        if s == sys::fmi3Status_fmi3Discard && end {
            // The values are undefined after fmi3Discard: no lastSuccessfulTime.
            self.mode = Mode::Ended;
            return Ok(Stepped::Terminated {
                last_successful_time: None,
                request: Request::Fmi3DoStep,
            });
        }
        self.check(F, s)?;
        if end {
            self.mode = Mode::Ended;
            return Ok(Stepped::Terminated {
                last_successful_time: last.is_finite().then_some(last),
                request: Request::Fmi3DoStep,
            });
        }
        self.time = t + h;
        self.point += 1;
        // The next communication point is an event (module doc); eventHandlingNeeded is
        // handled there too.
        self.pending = self.event_mode;
        Ok(Stepped::Done)
    }

    fn terminate(&mut self) -> Result<(), UnitError> {
        if !matches!(self.mode, Mode::Event { .. } | Mode::Step | Mode::Ended)
            || self.poisoned.load(Ordering::Relaxed)
        {
            return Ok(());
        }
        self.pending = false;
        const F: &str = "fmi3Terminate";
        self.usable(F)?;
        let (slot, inst, f, t) = (self.slot, self.inst, self.fns.fmi3Terminate, self.time);
        // SAFETY: `inst` is live.
        let s = crate::guard::in_call(slot, F, t, || unsafe { f(inst) });
        self.check(F, s)?;
        self.mode = Mode::Terminated;
        Ok(())
    }
}

impl Drop for Fmi3Unit {
    fn drop(&mut self) {
        if self.mode == Mode::Fatal || self.poisoned.load(Ordering::Relaxed) {
            return; // leaked on purpose (module doc)
        }
        // SAFETY: `inst` is live and freed once; afterwards the FMU holds no pointer to `env`.
        unsafe {
            let (free, inst) = (self.fns.fmi3FreeInstance, self.inst);
            crate::guard::in_call(self.slot, "fmi3FreeInstance", self.time, || free(inst));
            drop(Box::from_raw(self.env));
        }
    }
}

impl std::fmt::Debug for Fmi3Unit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmi3Unit")
            .field("name", &self.name)
            .field("mode", &self.mode)
            .field("fmu", &self.fmu.path)
            .finish_non_exhaustive()
    }
}
