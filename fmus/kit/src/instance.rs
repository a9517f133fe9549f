//! One instance per fmi2Instantiate, holding everything (no globals): the state machine, the
//! known values, the model, time, logger. FMU state get/set/serialize live here too.
//! Everything here is safe Rust on slices; `export.rs` turns C pointers into those slices.

use crate::clock::TickClock;
use crate::log::{Level, Logger};
use crate::model::{Model, StateReader, StateWriter, Values};
use crate::state::State;
use crate::sys;
use crate::table::{Causality, Value, VarType, Variability, Variable};

mod scheduled;
pub(crate) use scheduled::{Callbacks, Se};

pub(crate) type Status = sys::fmi2Status;
pub(crate) const OK: Status = sys::fmi2Status_fmi2OK;
pub(crate) const DISCARD: Status = sys::fmi2Status_fmi2Discard;
pub(crate) const ERROR: Status = sys::fmi2Status_fmi2Error;
pub(crate) const FATAL: Status = sys::fmi2Status_fmi2Fatal;

/// Relative tolerance on the communication point (against the FMU's own time).
pub const TIME_TOLERANCE: f64 = 1e-9;

/// A tick of a periodic model is due at a communication point t when it is at most this
/// fraction of the period after t: a master's float time (40000 steps of 0.001 s, or a
/// remainder step of 1e-15 s) reaches the tick instead of leaving a remainder tick.
pub const TICK_TOLERANCE: f64 = 1e-6;

/// The communication period: the value of the period parameter the table names
/// (`ModelInfo::period_parameter`), else the table's; `None` for a continuous model.
/// (`Model::new` has checked the parameter.)
fn period<M: Model>(values: &Values) -> Option<f64> {
    let param = M::INFO
        .period_parameter
        .and_then(|name| M::VARIABLES.iter().find(|v| v.name() == name));
    match param {
        Some(v) => Some(values.real(v.vr)),
        None => M::INFO.period(),
    }
}

const STATE_MAGIC: &[u8; 8] = b"DCFMUKIT";
const STATE_FORMAT: u64 = 3;

/// `%.17g` of C: 17 significant digits, trailing zeros removed.
pub fn g17(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let trim = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s.to_owned()
        }
    };
    // C's rule: the exponent X of the %e form at precision 16 picks fixed or exponent form.
    let e_form = format!("{x:.16e}");
    let (mant, exp) = e_form.split_once('e').unwrap_or((&e_form, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-4..17).contains(&exp) {
        trim(&format!("{:.*}", (16 - exp) as usize, x))
    } else {
        format!(
            "{}e{}{:02}",
            trim(mant),
            if exp < 0 { '-' } else { '+' },
            exp.abs()
        )
    }
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "a parameter",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
        Causality::Local => "a local variable",
        Causality::Independent => "the independent variable",
    }
}

fn value_text(v: Value) -> String {
    match v {
        Value::Real(x) => g17(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// Saved FMU state (fmi2GetFMUstate). `tag` identifies the model type.
#[derive(Clone)]
pub(crate) struct Snapshot<M> {
    tag: u64,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
    ticks: Option<Ticks>,
    held: Option<M>,
}

/// The tick clock of a periodic instance: tick k at t_start + k T (exact, see [`TickClock`])
/// and the index of the next tick to execute.
#[derive(Clone, Copy)]
struct Ticks {
    clock: TickClock,
    next: u64,
}

impl Ticks {
    /// Is tick k at or before `t`, within the tolerance?
    fn due(&self, k: u64, t: f64) -> bool {
        self.clock.time(k) <= t + TICK_TOLERANCE * self.clock.period()
    }
    /// Is `t` tick k, within the tolerance?
    fn at(&self, k: u64, t: f64) -> bool {
        (self.clock.time(k) - t).abs() <= TICK_TOLERANCE * self.clock.period()
    }
}

/// An input entry declared `zero_is_unset` (first value reference, length, name).
#[derive(Clone, Copy)]
struct ZeroEntry {
    first: u32,
    len: u32,
    name: &'static str,
}

/// `Ref::zero` of a value reference outside every `zero_is_unset` entry.
const NO_ZERO: u8 = u8::MAX;

/// The start-time window of the "not yet propagated" rule ([`crate::Variable::zero_is_unset`]):
/// open from fmi2ExitInitializationMode to the first fmi2DoStep.
#[derive(Clone)]
struct StartWindow {
    /// The knowns at fmi2ExitInitializationMode (start values, or what the master set in
    /// initialisation mode; an all-zero `zero_is_unset` entry back at its start values): what
    /// the initial outputs of a held tick are computed from.
    init: Values,
    /// The warning was logged.
    warned: bool,
}

/// One FMU instance.
pub(crate) struct Instance<M: Model> {
    pub(crate) log: Logger,
    pub(crate) state: State,
    tag: u64,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
    /// Periodic models only: the tick clock (built with the model).
    ticks: Option<Ticks>,
    /// Periodic models between ticks: the model as it was when the last tick's outputs were
    /// read, i.e. the outputs held until the next tick (`None` on a tick).
    held: Option<M>,
    /// A step other than one period was logged (once per instance).
    noted_step: bool,
    /// The `zero_is_unset` inputs of `M` (empty for most models).
    zero: Box<[ZeroEntry]>,
    /// Per entry of `zero`: the master has set one of its elements to a non-zero value.
    zero_seen: Box<[bool]>,
    /// Open at the start time only (see [`StartWindow`]); `None` when `zero` is empty.
    window: Option<Box<StartWindow>>,
    /// The initial outputs, shown to reads after a start-time tick was held until the master
    /// sets an input or steps again.
    start_hold: Option<M>,
    outputs_dirty: bool,
    /// What fmi2Get*/fmi2Set* need to know, by value reference (dense; holes are unknown).
    refs: Box<[Ref]>,
    /// FMI 3.0 instances only.
    pub(crate) fmi3: Option<Fmi3>,
}

/// What an FMI 3.0 instance adds (FMI 3.0 §4.2.1: eventModeUsed; the clock of `xml3`).
pub(crate) struct Fmi3 {
    /// The importer handles event mode: a periodic model ticks at fmi3UpdateDiscreteStates
    /// after fmi3SetClock, and fmi3DoStep only advances time. Else ticks run in fmi3DoStep
    /// as in FMI 2.0.
    pub(crate) event_mode_used: bool,
    /// The input clock was activated in this event mode and its tick has not run yet.
    pub(crate) clock_active: bool,
    /// The value references FMI 3.0 adds (time, clock).
    pub(crate) extra: crate::xml3::Extra,
    /// By FMI 3.0 value reference: the number of scalars of the variable (0: no variable;
    /// an array's vr is its first element's, see `xml3`).
    lens: Box<[u32]>,
    /// Scheduled Execution instances only (fmi3InstantiateScheduledExecution).
    pub(crate) se: Option<Box<Se>>,
}

/// How fmi2Get* reads a value reference.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Read {
    /// Not in the table.
    Unknown,
    /// A parameter or input: from the kit's [`Values`].
    Known,
    /// The independent variable: the instance's time.
    Time,
    /// An output, local or calculated parameter: from the model, outputs made current first.
    Model,
}

/// Whether (and how) fmi2Set* may write a value reference.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Write {
    /// Not settable (output, local, calculated parameter, independent).
    No,
    /// An input.
    Input,
    /// A parameter that may be set after initialisation (tunable, and any other non-fixed).
    Tunable,
    /// A fixed parameter: not after initialisation.
    Fixed,
}

/// The precomputed facts about one value reference (8 bytes; built once at instantiation).
#[derive(Clone, Copy)]
struct Ref {
    ty: VarType,
    read: Read,
    write: Write,
    /// Position in `M::VARIABLES` (for messages).
    var: u32,
    /// Index of its `zero_is_unset` entry, or [`NO_ZERO`].
    zero: u8,
}

const UNKNOWN: Ref = Ref {
    ty: VarType::Real,
    read: Read::Unknown,
    write: Write::No,
    var: u32::MAX,
    zero: NO_ZERO,
};

fn refs_of(vars: &[Variable]) -> Box<[Ref]> {
    let len = vars.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
    let mut refs = vec![UNKNOWN; len];
    let zero = zero_entries(vars);
    // A duplicate value reference (refused by the table checks) resolves to the last entry.
    for (i, v) in vars.iter().enumerate() {
        refs[v.vr as usize] = Ref {
            ty: v.ty,
            read: match v.causality {
                Causality::Parameter | Causality::Input => Read::Known,
                Causality::Independent => Read::Time,
                _ => Read::Model,
            },
            write: match (v.causality, v.variability) {
                (Causality::Input, _) => Write::Input,
                (Causality::Parameter, Variability::Fixed) => Write::Fixed,
                (Causality::Parameter, _) => Write::Tunable,
                _ => Write::No,
            },
            var: i as u32,
            zero: zero
                .iter()
                .position(|z| v.zero_unset && (z.first..z.first + z.len).contains(&v.vr))
                .map_or(NO_ZERO, |k| k as u8),
        };
    }
    refs.into_boxed_slice()
}

/// The `zero_is_unset` entries of a table (validated: fewer than 255, Real inputs).
fn zero_entries(vars: &[Variable]) -> Box<[ZeroEntry]> {
    vars.iter()
        .filter(|v| v.zero_unset && v.element == 0)
        .map(|v| ZeroEntry {
            first: v.vr,
            len: v.len(),
            name: v.name,
        })
        .collect()
}

/// One of the three FMI scalar types as fmi2Get*/fmi2Set* pass it (`C`) and as the kit
/// stores it ([`Value`]).
pub(crate) trait Scalar {
    /// The table type.
    const TY: VarType;
    /// The C type of the arrays.
    type C: Copy;
    /// A stored known as `C` (a value of another type cannot be stored: see `set`).
    fn from_value(v: Value) -> Self::C;
    /// The model's value of `vr`.
    fn from_model<M: Model>(m: &M, vr: u32) -> Option<Self::C>;
    /// A `C` value as stored.
    fn to_value(c: Self::C) -> Value;
    /// fmi2SetReal refuses NaN and Inf.
    fn finite(c: Self::C) -> bool;
}

/// fmi2Real.
pub(crate) struct Real;
/// fmi2Integer.
pub(crate) struct Integer;
/// fmi2Boolean.
pub(crate) struct Boolean;

impl Scalar for Real {
    const TY: VarType = VarType::Real;
    type C = f64;
    #[inline]
    fn from_value(v: Value) -> f64 {
        if let Value::Real(x) = v { x } else { f64::NAN }
    }
    #[inline]
    fn from_model<M: Model>(m: &M, vr: u32) -> Option<f64> {
        match m.get(vr)? {
            Value::Real(x) => Some(x),
            _ => None,
        }
    }
    #[inline]
    fn to_value(c: f64) -> Value {
        Value::Real(c)
    }
    #[inline]
    fn finite(c: f64) -> bool {
        c.is_finite()
    }
}

impl Scalar for Integer {
    const TY: VarType = VarType::Integer;
    type C = i32;
    #[inline]
    fn from_value(v: Value) -> i32 {
        if let Value::Integer(x) = v { x } else { 0 }
    }
    #[inline]
    fn from_model<M: Model>(m: &M, vr: u32) -> Option<i32> {
        match m.get(vr)? {
            Value::Integer(i) => Some(i),
            _ => None,
        }
    }
    #[inline]
    fn to_value(c: i32) -> Value {
        Value::Integer(c)
    }
    #[inline]
    fn finite(_: i32) -> bool {
        true
    }
}

impl Scalar for Boolean {
    const TY: VarType = VarType::Boolean;
    type C = sys::fmi2Boolean;
    #[inline]
    fn from_value(v: Value) -> sys::fmi2Boolean {
        matches!(v, Value::Boolean(true)) as sys::fmi2Boolean
    }
    #[inline]
    fn from_model<M: Model>(m: &M, vr: u32) -> Option<sys::fmi2Boolean> {
        match m.get(vr)? {
            Value::Boolean(b) => Some(b as sys::fmi2Boolean),
            _ => None,
        }
    }
    /// Any non-zero value is true.
    #[inline]
    fn to_value(c: sys::fmi2Boolean) -> Value {
        Value::Boolean(c != 0)
    }
    #[inline]
    fn finite(_: sys::fmi2Boolean) -> bool {
        true
    }
}

/// fmi3Boolean (C `bool`), read as its byte: any non-zero byte is true, so a bad byte from
/// the importer is never a Rust `bool` with an invalid value.
pub(crate) struct Boolean3;

impl Scalar for Boolean3 {
    const TY: VarType = VarType::Boolean;
    type C = u8;
    #[inline]
    fn from_value(v: Value) -> u8 {
        matches!(v, Value::Boolean(true)) as u8
    }
    #[inline]
    fn from_model<M: Model>(m: &M, vr: u32) -> Option<u8> {
        match m.get(vr)? {
            Value::Boolean(b) => Some(b as u8),
            _ => None,
        }
    }
    #[inline]
    fn to_value(c: u8) -> Value {
        Value::Boolean(c != 0)
    }
    #[inline]
    fn finite(_: u8) -> bool {
        true
    }
}

/// Bit-for-bit equality (a changed sign of zero is a change).
#[inline]
fn same(a: Option<Value>, b: Value) -> bool {
    match (a, b) {
        (Some(Value::Real(x)), Value::Real(y)) => x.to_bits() == y.to_bits(),
        (Some(Value::Integer(x)), Value::Integer(y)) => x == y,
        (Some(Value::Boolean(x)), Value::Boolean(y)) => x == y,
        _ => false,
    }
}

impl<M: Model> Instance<M> {
    pub(crate) fn new(log: Logger, tag: u64) -> Self {
        let vars = M::VARIABLES;
        Instance {
            log,
            state: State::Instantiated,
            tag,
            time: M::INFO.start_time,
            start_time: M::INFO.start_time,
            stop_time: None,
            values: Values::from_starts(vars),
            model: None,
            ticks: None,
            held: None,
            noted_step: false,
            zero: zero_entries(vars),
            zero_seen: vec![false; zero_entries(vars).len()].into_boxed_slice(),
            window: None,
            start_hold: None,
            outputs_dirty: true,
            refs: refs_of(vars),
            fmi3: None,
        }
    }

    /// The first `zero_is_unset` input that is exactly 0.0 in every element and that the
    /// master never set non-zero.
    fn unpropagated(&self) -> Option<ZeroEntry> {
        let zero = |vr| matches!(self.values.get(vr), Some(Value::Real(x)) if x == 0.0);
        self.zero
            .iter()
            .zip(&self.zero_seen)
            .find(|(z, seen)| !**seen && (z.first..z.first + z.len).all(zero))
            .map(|(z, _)| *z)
    }

    /// The rule of [`crate::Variable::zero_is_unset`] at communication point `t`: at the start
    /// time (the window is open until the first fmi2DoStep) with an input not yet propagated,
    /// the knowns of initialisation (for the initial outputs), and the warning (once).
    fn unpropagated_at_start(&mut self, t: f64) -> Option<Values> {
        let on_start =
            (t - self.start_time).abs() <= TIME_TOLERANCE * (1.0 + self.start_time.abs());
        if self.window.is_none() || !on_start {
            return None;
        }
        let z = self.unpropagated()?;
        let w = self.window.as_mut()?;
        if !w.warned {
            w.warned = true;
            let msg = format!(
                "input {name} is 0 in every element at the start time t = {t}, \
                 before the master set any valid value: taken as not yet propagated (the FMI \
                 default 0, not the connected outputs' initial values): the tick at t = {t} \
                 is held and the outputs keep their initial values until the next tick. At a \
                 later tick the same input is rejected as invalid",
                name = z.name,
                t = g17(t)
            );
            self.log.log(Level::Warning, &msg);
        }
        Some(w.init.clone())
    }

    /// The outputs a read in initialisation mode shows: the model's outputs from the knowns
    /// of initialisation at the current point, on a copy of the model.
    fn initial_outputs(&self, init: &Values) -> Result<M, crate::ModelError> {
        let mut m = self.model.clone().ok_or("no model (internal error)")?;
        let now = self.ticks.map_or(self.time, |k| k.clock.time(k.next));
        m.outputs(init, now)?;
        Ok(m)
    }

    /// A read at the start time, before the first fmi2DoStep, with an input not yet
    /// propagated: the initial outputs are shown (`start_hold`).
    fn hold_if_unpropagated(&mut self, func: &str) -> Result<(), Status> {
        if self.window.is_none() || self.start_hold.is_some() || self.state != State::StepComplete {
            return Ok(());
        }
        let Some(init) = self.unpropagated_at_start(self.time) else {
            return Ok(());
        };
        match self.initial_outputs(&init) {
            Ok(m) => {
                self.start_hold = Some(m);
                Ok(())
            }
            Err(e) => Err(self.model_failed(format!("{func}: {e}"))),
        }
    }

    /// The master set `v` into `vr`: a non-zero element of a `zero_is_unset` input is a
    /// valid value seen.
    #[inline]
    fn note_set(&mut self, vr: u32, v: Value) {
        let z = self.entry(vr).zero;
        if z != NO_ZERO && !matches!(v, Value::Real(x) if x == 0.0) {
            self.zero_seen[z as usize] = true;
        }
    }

    /// An FMI 3.0 instance: the refs gain the added `time` variable.
    pub(crate) fn new3(log: Logger, tag: u64, event_mode_used: bool) -> Self {
        let mut inst = Self::new(log, tag);
        let vars = M::VARIABLES;
        let extra = crate::xml3::extra(&M::INFO, vars);
        let last_partition = extra
            .partitions
            .map(|first| first + M::INFO.partitions.len() as u32 - 1);
        let top = [extra.time, extra.clock, last_partition]
            .into_iter()
            .flatten()
            .max();
        let len = top.map_or(inst.refs.len(), |t| (t as usize + 1).max(inst.refs.len()));
        let mut refs = inst.refs.to_vec();
        refs.resize(len, UNKNOWN);
        let mut lens = vec![0u32; len];
        for e in crate::xml3::entries(vars).unwrap_or_default() {
            lens[e.var.vr as usize] = e.var.len();
        }
        if let Some(t) = extra.time {
            refs[t as usize] = Ref {
                ty: VarType::Real,
                read: Read::Time,
                write: Write::No,
                var: u32::MAX,
                zero: NO_ZERO,
            };
            lens[t as usize] = 1;
        }
        inst.refs = refs.into_boxed_slice();
        inst.fmi3 = Some(Fmi3 {
            event_mode_used,
            clock_active: false,
            extra,
            lens: lens.into_boxed_slice(),
            se: None,
        });
        inst
    }

    /// "fmi2" or "fmi3", for messages.
    pub(crate) fn api(&self) -> &'static str {
        if self.fmi3.is_some() { "fmi3" } else { "fmi2" }
    }

    /// Step mode (FMI 2.0 step complete) or event mode: after initialisation, before the end.
    fn initialized(&self) -> bool {
        matches!(
            self.state,
            State::StepComplete | State::EventMode | State::ClockActivation
        )
    }

    /// FMI 3.0: the scalar (FMI 2.0) value references of the variables `vrs`, arrays expanded
    /// row-major; they must make exactly `n_values` values (FMI 3.0 §2.2.6.2).
    pub(crate) fn expand3(
        &self,
        func: &str,
        vrs: &[u32],
        n_values: usize,
    ) -> Result<Vec<u32>, Status> {
        let Some(f3) = self.fmi3.as_ref() else {
            return Err(self.fail(format!("{func}: not an FMI 3.0 instance")));
        };
        let mut out = Vec::with_capacity(n_values.min(vrs.len() * 9));
        for &vr in vrs {
            let n = f3.lens.get(vr as usize).copied().unwrap_or(0);
            if n == 0 {
                return Err(self.unknown3(func, vr));
            }
            out.extend(vr..vr + n);
            if out.len() > n_values {
                break;
            }
        }
        if out.len() != n_values {
            let sum: u64 = vrs
                .iter()
                .map(|&vr| f3.lens.get(vr as usize).copied().unwrap_or(0) as u64)
                .sum();
            return Err(self.fail(format!(
                "{func}: nValues = {n_values}, but the {} variables hold {sum} values (arrays count their elements)",
                vrs.len()
            )));
        }
        Ok(out)
    }

    #[cold]
    #[inline(never)]
    fn unknown3(&self, func: &str, vr: u32) -> Status {
        let inner = M::VARIABLES
            .iter()
            .find(|v| v.vr == vr && v.element != 0)
            .map(|v| {
                format!(
                    " (it is element {} of array {}, whose FMI 3.0 value reference is {})",
                    v.name(),
                    v.name,
                    v.vr - v.element
                )
            })
            .unwrap_or_default();
        let clock = self
            .fmi3
            .as_ref()
            .and_then(|f| f.extra.clock)
            .filter(|&c| c == vr)
            .map(|_| " (it is the clock: use fmi3GetClock/fmi3SetClock)")
            .unwrap_or_default();
        self.fail(format!(
            "{func}: unknown value reference {vr}{inner}{clock}"
        ))
    }

    /// Log an error and return fmi2Error.
    pub(crate) fn fail(&self, msg: impl AsRef<str>) -> Status {
        self.log.log(Level::Error, msg.as_ref());
        ERROR
    }

    /// Log an OK-level message (only shown with debug logging on).
    pub(crate) fn info(&self, msg: impl AsRef<str>) {
        self.log.log(Level::Ok, msg.as_ref());
    }

    /// A model error after initialisation: the instance moves to state error.
    fn model_failed(&mut self, msg: String) -> Status {
        self.state = State::Error;
        self.fail(format!("{msg} (the instance is now in state error)"))
    }

    /// The facts about `vr` (`UNKNOWN` when it is not in the table).
    #[inline]
    fn entry(&self, vr: u32) -> Ref {
        self.refs.get(vr as usize).copied().unwrap_or(UNKNOWN)
    }

    /// fmi2Error for a value reference that is unknown or of another type than `ty`.
    #[cold]
    #[inline(never)]
    fn bad_ref(&self, func: &str, vr: u32, ty: VarType) -> Status {
        let e = self.entry(vr);
        let Some(var) = M::VARIABLES
            .get(e.var as usize)
            .filter(|_| e.read != Read::Unknown)
        else {
            return self.fail(format!("{func}: unknown value reference {vr}"));
        };
        self.fail(format!(
            "{func}: variable {} (vr {vr}) is of type {}, not {}",
            var.name(),
            type_name(var.ty),
            type_name(ty)
        ))
    }

    fn build_model(&mut self, func: &str) -> Result<(), String> {
        let mut m = M::new(&self.values).map_err(|e| format!("{func}: {e}"))?;
        m.initialize(&self.values, self.start_time)
            .map_err(|e| format!("{func}: {e}"))?;
        self.ticks = period::<M>(&self.values).map(|p| {
            let mut clock = TickClock::new(p);
            clock.t_start = self.start_time;
            Ticks { clock, next: 0 }
        });
        self.held = None;
        self.model = Some(m);
        self.outputs_dirty = true;
        Ok(())
    }

    /// Make the model's outputs current (build it first when read during initialisation).
    fn refresh_outputs(&mut self, func: &str, var: &Variable) -> Result<(), (String, bool)> {
        if self.model.is_none() {
            if self.state != State::InitializationMode {
                return Err((
                    format!(
                        "{func}: variable {} has no value yet (no model was built)",
                        var.name
                    ),
                    false,
                ));
            }
            self.build_model(func).map_err(|e| (e, false))?;
        }
        let now = self.ticks.map_or(self.time, |k| k.clock.time(k.next));
        if self.outputs_dirty
            && let Some(m) = self.model.as_mut()
        {
            m.outputs(&self.values, now)
                .map_err(|e| (format!("{func}: {e}"), true))?;
            self.outputs_dirty = false;
        }
        Ok(())
    }

    /// fmi2Error (or, for a failing `outputs`, state error) for a read of `vr` that found
    /// no value; `refresh` says whether making the outputs current failed (with that error).
    #[cold]
    #[inline(never)]
    fn read_failed(&mut self, func: &str, vr: u32, refresh: Option<(String, bool)>) -> Status {
        let var = &M::VARIABLES[self.entry(vr).var as usize];
        match refresh {
            Some((e, true)) => self.model_failed(e),
            Some((e, false)) => self.fail(e),
            None if var.is_settable() => self.fail(format!("{func}: {} has no value", var.name())),
            None if self.model.is_none() => self.fail(format!("{func}: no model")),
            None => self.fail(format!(
                "{func}: the model gives no value for variable {} (vr {})",
                var.name(),
                var.vr
            )),
        }
    }

    /// fmi2Get*: the values of `vrs` into `out` (as long as `vrs`), in order; the first bad
    /// value reference fails the call. The model's outputs are made current at most once per
    /// call, before the first output is read.
    #[inline]
    pub(crate) fn get<T: Scalar>(&mut self, func: &str, vrs: &[u32], out: &mut [T::C]) -> Status {
        let mut current = false;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let e = self.entry(vr);
            if e.read == Read::Unknown || e.ty != T::TY {
                return self.bad_ref(func, vr, T::TY);
            }
            *o = match e.read {
                Read::Known => match self.values.get(vr) {
                    Some(v) => T::from_value(v),
                    None => return self.read_failed(func, vr, None),
                },
                Read::Time => T::from_value(Value::Real(self.time)),
                _ => {
                    if !current {
                        if let Err(status) = self.hold_if_unpropagated(func) {
                            return status;
                        }
                        if self.held.is_none() && self.start_hold.is_none() {
                            let var = &M::VARIABLES[e.var as usize];
                            if let Err(err) = self.refresh_outputs(func, var) {
                                return self.read_failed(func, vr, Some(err));
                            }
                        }
                        current = true;
                    }
                    let model = self
                        .start_hold
                        .as_ref()
                        .or(self.held.as_ref())
                        .or(self.model.as_ref());
                    match model.and_then(|m| T::from_model(m, vr)) {
                        Some(x) => x,
                        None => return self.read_failed(func, vr, None),
                    }
                }
            };
        }
        OK
    }

    /// fmi2Error for a value that `set` refuses (settability, fixed after initialisation,
    /// finiteness), in the order `check_set` used to test them.
    #[cold]
    #[inline(never)]
    fn bad_set(&self, func: &str, vr: u32, v: Value) -> Status {
        let Some(var) = M::VARIABLES.get(self.entry(vr).var as usize) else {
            // FMI 3.0's added `time` (xml3.rs).
            return self.fail(format!(
                "{func}: variable time (vr {vr}) is the independent variable and cannot be set"
            ));
        };
        if !var.is_settable() {
            return self.fail(format!(
                "{func}: variable {} (vr {}) is {} and cannot be set",
                var.name(),
                var.vr,
                causality_name(var.causality)
            ));
        }
        if let Value::Real(x) = v
            && !x.is_finite()
            && !(self.initialized() && self.entry(vr).write == Write::Fixed)
        {
            return self.fail(format!(
                "{func}: variable {} (vr {}): value {} is not finite",
                var.name(),
                var.vr,
                g17(x)
            ));
        }
        self.fail(format!(
            "{func}: variable {} (vr {}) is a fixed parameter and cannot be set after initialization (value {})",
            var.name(),
            var.vr,
            value_text(v)
        ))
    }

    /// fmi2Set*: all values are checked before any is applied. In step-complete mode, an
    /// input set to the value it has (bit for bit) leaves the outputs current.
    #[inline]
    pub(crate) fn set<T: Scalar>(&mut self, func: &str, vrs: &[u32], vals: &[T::C]) -> Status {
        let mut inputs_only = true;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let e = self.entry(vr);
            if e.read == Read::Unknown || e.ty != T::TY {
                return self.bad_ref(func, vr, T::TY);
            }
            let ok = match e.write {
                Write::Input => true,
                Write::Tunable => {
                    inputs_only = false;
                    true
                }
                Write::Fixed => {
                    inputs_only = false;
                    !self.initialized()
                }
                Write::No => false,
            };
            if !ok || !T::finite(x) {
                return self.bad_set(func, vr, T::to_value(x));
            }
        }
        if self.start_hold.is_some() && self.state == State::StepComplete {
            // The master propagates: reads after a held start-time tick are live again.
            self.start_hold = None;
        }
        if inputs_only && self.initialized() {
            for (&vr, &x) in vrs.iter().zip(vals) {
                let v = T::to_value(x);
                self.note_set(vr, v);
                if let Some(slot) = self.values.slot_mut(vr)
                    && !same(*slot, v)
                {
                    *slot = Some(v);
                    self.outputs_dirty = true;
                }
            }
            return OK;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            let e = self.entry(vr);
            let v = T::to_value(x);
            let old = self.values.get(vr);
            self.note_set(vr, v);
            self.values.set(vr, v);
            self.outputs_dirty = true;
            match self.state {
                // Knowns changed: a model built early for reading outputs is stale.
                State::InitializationMode => self.model = None,
                State::StepComplete | State::EventMode | State::ClockActivation
                    if e.write != Write::Input =>
                {
                    let Some(m) = self.model.as_mut() else {
                        continue;
                    };
                    if let Err(err) = m.tune(&self.values, vr) {
                        if let Some(old) = old {
                            self.values.set(vr, old);
                        }
                        let name = M::VARIABLES[e.var as usize].name();
                        return self.fail(format!(
                            "{func}: variable {name} rejected value {}: {err}",
                            value_text(v)
                        ));
                    }
                }
                _ => {}
            }
        }
        OK
    }

    pub(crate) fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() || stop.is_some_and(|s| !s.is_finite() || s < start) {
            return self.fail(format!(
                "{}: need a finite startTime <= stopTime, got startTime {} and stopTime {}",
                if self.fmi3.is_some() {
                    "fmi3EnterInitializationMode"
                } else {
                    "fmi2SetupExperiment"
                },
                g17(start),
                stop.map_or("undefined".to_owned(), g17)
            ));
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        OK
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Status {
        self.state = State::InitializationMode;
        OK
    }

    /// The model is built here (from the final parameter values) unless an output read in
    /// initialisation mode built it already; a bad parameter fails here with the model's
    /// message, and the instance stays in initialisation mode.
    pub(crate) fn exit_initialization_mode(&mut self) -> Status {
        if self.model.is_none()
            && let Err(e) = self.build_model(&format!("{}ExitInitializationMode", self.api()))
        {
            return self.fail(e);
        }
        self.time = self.start_time;
        // FMI 3.0 §2.3.4: with eventModeUsed the instance goes to event mode, else step mode;
        // Scheduled Execution goes to clock activation mode (§5.2.2).
        self.state = match self.fmi3 {
            Some(Fmi3 { se: Some(_), .. }) => {
                self.start_clocks();
                State::ClockActivation
            }
            Some(Fmi3 {
                event_mode_used: true,
                ..
            }) => State::EventMode,
            _ => State::StepComplete,
        };
        if !self.zero.is_empty() {
            // The initial outputs if the start-time rule holds a tick (`Variable::zero_is_unset`)
            // come from the knowns now, an all-zero such input back at its start values.
            let mut init = self.values.clone();
            let starts = Values::from_starts(M::VARIABLES);
            let all_zero = |v: &Values, z: &ZeroEntry| {
                (z.first..z.first + z.len)
                    .all(|vr| matches!(v.get(vr), Some(Value::Real(x)) if x == 0.0))
            };
            let unset: Vec<ZeroEntry> = self
                .zero
                .iter()
                .filter(|z| all_zero(&init, z))
                .copied()
                .collect();
            for z in unset {
                for vr in z.first..z.first + z.len {
                    if let Some(s) = starts.get(vr) {
                        init.set(vr, s);
                    }
                }
            }
            self.window = Some(Box::new(StartWindow {
                init,
                warned: false,
            }));
        }
        self.info(format!(
            "{}ExitInitializationMode: initialized at t = {} ({})",
            self.api(),
            g17(self.time),
            self.state
        ));
        OK
    }

    pub(crate) fn terminate(&mut self) -> Status {
        self.state = State::Terminated;
        OK
    }

    pub(crate) fn reset(&mut self) -> Status {
        self.state = State::Instantiated;
        self.start_time = M::INFO.start_time;
        self.time = self.start_time;
        self.stop_time = None;
        self.values = Values::from_starts(M::VARIABLES);
        self.model = None;
        self.ticks = None;
        self.held = None;
        self.zero_seen.fill(false);
        self.window = None;
        self.start_hold = None;
        self.outputs_dirty = true;
        if let Some(f3) = self.fmi3.as_mut() {
            f3.clock_active = false;
            if let Some(se) = f3.se.as_mut() {
                se.reset();
            }
        }
        self.info(format!("{}Reset: back to state instantiated", self.api()));
        OK
    }

    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Status {
        let f = &format!("{}DoStep", self.api());
        // `h > 0 && h.is_finite()` in two comparisons (NaN fails both).
        if !(h > 0.0 && h <= f64::MAX) {
            return self.fail(format!(
                "{f}: communication step size must be > 0 and finite, but was {}",
                g17(h)
            ));
        }
        // NaN fails the comparison, and an infinite t differs from the finite time by more
        // than the tolerance: `!t.is_finite() || |t - time| > tol` in one test.
        let on_time = (t - self.time).abs() <= TIME_TOLERANCE * (1.0 + self.time.abs());
        if !on_time {
            return self.fail(format!(
                "{f}: communication point {} is not the current time {} of the FMU",
                g17(t),
                g17(self.time)
            ));
        }
        if self.model.is_none() {
            return self.fail(format!("{f}: no model (internal error)"));
        }
        // `Variable::zero_is_unset`: only the first step can start at the start time.
        self.start_hold = None;
        let event_mode = self.event_mode_used();
        let init = if event_mode {
            None
        } else {
            self.unpropagated_at_start(t)
        };
        self.window = None;
        let result = match (init, self.ticks) {
            // With FMI 3.0 event mode the ticks run at fmi3UpdateDiscreteStates (`run_tick`).
            (_, Some(_)) if event_mode => Ok(()),
            (Some(init), Some(ticks)) => self.hold_start_ticks(&init, ticks, t, h),
            (_, Some(ticks)) => self.step_ticks(ticks, t, h),
            (_, None) => self.step_model(t, h),
        };
        if let Err(e) = result {
            return self.model_failed(format!(
                "{f}: step from t = {} by h = {}: {e}",
                g17(t),
                g17(h)
            ));
        }
        // Time comes from the master's communication points, never accumulated here.
        self.time = t + h;
        self.outputs_dirty = true;
        OK
    }

    fn step_model(&mut self, t: f64, h: f64) -> Result<(), crate::ModelError> {
        match self.model.as_mut() {
            Some(m) => m.step(&self.values, t, h),
            None => Ok(()),
        }
    }

    /// A periodic model from the communication point t: every tick t_k <= t not executed yet
    /// runs now, in order, with the inputs set for this step (`Model::step(values, t_k, T)`),
    /// i.e. each tick samples at the first communication point at or after it. A step of
    /// exactly one period from a tick is the model's single call with the master's t and h.
    /// Until the next tick is due the outputs are those of the last tick as read before its
    /// update (a zero-order hold); at a point where a tick is due they are live.
    fn step_ticks(&mut self, mut ticks: Ticks, t: f64, h: f64) -> Result<(), crate::ModelError> {
        let end = t + h;
        if ticks.at(ticks.next, t) && ticks.at(ticks.next + 1, end) {
            self.held = None;
            self.step_model(t, h)?;
            ticks.next += 1;
            self.ticks = Some(ticks);
            return Ok(());
        }
        let period = ticks.clock.period();
        if !self.noted_step {
            self.noted_step = true;
            self.info(format!(
                "{}DoStep: step size {} is not the period {} s of this periodic FMU; it samples \
                 on its own clock t_k = t_start + k T: each tick runs at the first communication \
                 point at or after it, with the inputs set there, and outputs are held between \
                 ticks (logged once)",
                self.api(),
                g17(h),
                g17(period)
            ));
        }
        // Ticks due at this communication point: every t_k <= t not executed yet (a tick that
        // fell inside the previous step is sampled now, with the inputs set for this step).
        let mut last = None;
        while ticks.due(ticks.next, t) {
            let k = ticks.next;
            let Some(model) = self.model.as_mut() else {
                break;
            };
            if !ticks.due(k + 1, t) {
                // What a master reads until the next tick: the outputs of this sample, as read
                // before its update (a zero-order hold of tick k).
                model.outputs(&self.values, ticks.clock.time(k))?;
                last = Some(model.clone());
            }
            let t_k = if ticks.at(k, t) {
                t
            } else {
                ticks.clock.time(k)
            };
            model.step(&self.values, t_k, period)?;
            ticks.next = k + 1;
            self.ticks = Some(ticks);
        }
        if ticks.due(ticks.next, end) {
            // A tick is due at the end of the step: its sample is read live there.
            self.held = None;
        } else if last.is_some() {
            self.held = last;
        }
        Ok(())
    }

    /// The start-time tick(s) with an input not yet propagated (`Variable::zero_is_unset`)
    /// are held: the model does not run them (no sample is taken of inputs the master has
    /// not set), the outputs stay the initial ones (from the knowns of initialisation), shown
    /// to reads until the master sets an input or steps again, and held until the next tick.
    fn hold_start_ticks(
        &mut self,
        init: &Values,
        mut ticks: Ticks,
        t: f64,
        h: f64,
    ) -> Result<(), crate::ModelError> {
        let initial = self.initial_outputs(init)?;
        while ticks.due(ticks.next, t) {
            ticks.next += 1;
        }
        self.ticks = Some(ticks);
        self.held = (!ticks.due(ticks.next, t + h)).then(|| initial.clone());
        self.start_hold = Some(initial);
        Ok(())
    }

    // ---- FMI 3.0 event mode and clock (FMI 3.0 §2.2.9, §4.2.2) ----

    fn clock_vr(&self) -> Option<u32> {
        self.fmi3.as_ref().and_then(|f| f.extra.clock)
    }

    fn event_mode_used(&self) -> bool {
        self.fmi3.as_ref().is_some_and(|f| f.event_mode_used)
    }

    /// Checks that `vrs` name the clock only.
    fn check_clock_vrs(&self, func: &str, vrs: &[u32]) -> Result<(), Status> {
        let clock = self.clock_vr();
        match vrs.iter().find(|&&vr| Some(vr) != clock) {
            Some(&vr) => Err(self.fail(match clock {
                Some(c) => {
                    format!("{func}: value reference {vr} is not a clock (the clock is {c})")
                }
                None => format!("{func}: value reference {vr} is not a clock (this FMU has none)"),
            })),
            None => Ok(()),
        }
    }

    /// fmi3SetClock: activating the input clock must happen at the next tick t_k (a periodic
    /// clock: FMI 3.0 §2.2.9.3); its outputs are live from here until fmi3UpdateDiscreteStates.
    pub(crate) fn set_clock(&mut self, func: &str, vrs: &[u32], active: &[u8]) -> Status {
        if let Err(s) = self.check_clock_vrs(func, vrs) {
            return s;
        }
        let Some(&on) = active.last() else {
            return OK;
        };
        if on == 0 {
            if let Some(f) = self.fmi3.as_mut() {
                f.clock_active = false;
            }
            return OK;
        }
        let Some(ticks) = self.ticks else {
            return self.fail(format!("{func}: no model (internal error)"));
        };
        if !ticks.at(ticks.next, self.time) {
            return self.fail(format!(
                "{func}: the clock is activated at t = {}, but its next activation (tick {}) is at t = {} (periodic, interval {} s)",
                g17(self.time),
                ticks.next,
                g17(ticks.clock.time(ticks.next)),
                g17(ticks.clock.period())
            ));
        }
        if let Some(f) = self.fmi3.as_mut() {
            f.clock_active = true;
        }
        self.held = None;
        self.outputs_dirty = true;
        OK
    }

    /// fmi3GetClock: whether the input clock is active (not yet updated) now.
    pub(crate) fn get_clock(&self, func: &str, vrs: &[u32], out: &mut [u8]) -> Status {
        if let Err(s) = self.check_clock_vrs(func, vrs) {
            return s;
        }
        let on = self.fmi3.as_ref().is_some_and(|f| f.clock_active);
        out.fill(on as u8);
        OK
    }

    /// The tick of an active clock: outputs of tick k from the inputs set (read live so far),
    /// then the model's step over one period; the outputs stay those of tick k (held) until
    /// the next activation. Returns the time of the next tick.
    fn run_tick(&mut self, func: &str) -> Result<Option<f64>, Status> {
        let Some(mut ticks) = self.ticks else {
            return Ok(None);
        };
        let active = self.fmi3.as_ref().is_some_and(|f| f.clock_active);
        if active {
            let k = ticks.next;
            // The tick's own time, as the FMI 2.0 path gets it from the master's communication
            // point: t_start + k T rounded once, not the previous point plus h (the importer
            // activates the clock exactly there, `activate`).
            let t_k = ticks.clock.time(k);
            let period = ticks.clock.period();
            let result = (|| {
                let values = &self.values;
                let Some(model) = self.model.as_mut() else {
                    return Ok(None);
                };
                if self.outputs_dirty {
                    model.outputs(values, ticks.clock.time(k))?;
                }
                let before = model.clone();
                model.step(values, t_k, period)?;
                Ok(Some(before))
            })();
            match result {
                Ok(before) => self.held = before,
                Err(e) => {
                    let e: crate::ModelError = e;
                    return Err(
                        self.model_failed(format!("{func}: tick {k} at t = {}: {e}", g17(t_k)))
                    );
                }
            }
            ticks.next = k + 1;
            self.ticks = Some(ticks);
            self.outputs_dirty = true;
            if let Some(f) = self.fmi3.as_mut() {
                f.clock_active = false;
            }
        }
        Ok(Some(ticks.clock.time(ticks.next)))
    }

    /// fmi3UpdateDiscreteStates: runs the tick of an active clock; the next event is the next
    /// tick (periodic models) or none.
    pub(crate) fn update_discrete_states(&mut self, func: &str) -> Result<Option<f64>, Status> {
        self.run_tick(func)
    }

    /// fmi3EnterEventMode: only when the importer said it uses event mode.
    pub(crate) fn enter_event_mode(&mut self, func: &str) -> Status {
        if !self.event_mode_used() {
            return self.fail(format!(
                "{func}: the instance was created with eventModeUsed = false"
            ));
        }
        self.state = State::EventMode;
        OK
    }

    /// fmi3EnterStepMode: a clock activated but not updated ticks now.
    pub(crate) fn enter_step_mode(&mut self, func: &str) -> Status {
        if let Err(s) = self.run_tick(func) {
            return s;
        }
        self.state = State::StepComplete;
        OK
    }

    /// fmi3DoStep. Without event mode: as fmi2DoStep (ticks inside the step). With it: time
    /// only, outputs held; a step must not pass a tick that has not run (the importer
    /// activates the clock there), and `eventHandlingNeeded` is the next tick at t + h.
    pub(crate) fn do_step3(&mut self, t: f64, h: f64) -> (Status, bool) {
        let f = "fmi3DoStep";
        let Some(ticks) = self.ticks.filter(|_| self.event_mode_used()) else {
            return (self.do_step(t, h), false);
        };
        let k = ticks.next;
        let t_k = ticks.clock.time(k);
        let past_tick = ticks.due(k, t) || t_k < t + h - TICK_TOLERANCE * ticks.clock.period();
        if past_tick && (t - self.time).abs() <= TIME_TOLERANCE * (1.0 + self.time.abs()) {
            return (
                self.fail(format!(
                    "{f}: the step from t = {} by h = {} passes tick {k} of the clock at t = {}, which has not been activated (with eventModeUsed the importer enters event mode there and calls fmi3SetClock)",
                    g17(t),
                    g17(h),
                    g17(t_k)
                )),
                false,
            );
        }
        // No tick is due inside [t, t + h): time moves, outputs stay held.
        let status = self.do_step(t, h);
        let due = self.ticks.is_some_and(|n| n.at(n.next, self.time));
        (status, status == OK && due)
    }

    /// fmi3GetInterval*/fmi3GetShift* of the clock: (interval in s, exact fraction if any,
    /// qualifier changed?). Constant: unchanged always; fixed (a period parameter): changed in
    /// initialisation mode, where the importer learns it (FMI 3.0 §2.2.9.4, qualifiers).
    #[allow(clippy::type_complexity)]
    pub(crate) fn interval(
        &self,
        func: &str,
        vrs: &[u32],
    ) -> Result<(f64, Option<(u64, u64)>, bool), Status> {
        if let [vr] = vrs
            && let Some((seconds, fraction)) = self.partition_interval(*vr)
        {
            return Ok((seconds, fraction, false));
        }
        self.check_clock_vrs(func, vrs)?;
        let crate::table::Rate::Periodic(p) = M::INFO.rate else {
            return Err(self.fail(format!("{func}: this FMU has no clock")));
        };
        if M::INFO.period_parameter.is_none() {
            return Ok((p.seconds(), Some((p.num, p.den)), false));
        }
        let t = period::<M>(&self.values).unwrap_or(f64::NAN);
        if !(t > 0.0 && t.is_finite()) {
            return Err(self.fail(format!(
                "{func}: the period parameter {} is {}, not a positive interval",
                M::INFO.period_parameter.unwrap_or(""),
                g17(t)
            )));
        }
        Ok((
            t,
            crate::exact_fraction(t),
            self.state == State::InitializationMode,
        ))
    }

    pub(crate) fn last_successful_time(&self) -> f64 {
        self.time
    }

    // ---- FMU state ----

    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            tag: self.tag,
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.clone(),
            model: self.model.clone(),
            ticks: self.ticks,
            held: self.held.clone(),
        }
    }

    pub(crate) fn restore(&mut self, s: &Snapshot<M>) -> Result<(), String> {
        if s.tag != self.tag {
            return Err("the FMU state belongs to a different FMU".to_owned());
        }
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.values = s.values.clone();
        self.model = s.model.clone();
        self.ticks = s.ticks;
        self.held = s.held.clone();
        // Not part of the FMU state: after a restore the start-time rule no longer applies.
        self.window = None;
        self.start_hold = None;
        self.outputs_dirty = true;
        Ok(())
    }

    pub(crate) fn serialize(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.bytes(STATE_MAGIC);
        w.u64(STATE_FORMAT);
        w.u64(s.tag);
        w.bytes(&[s.state.to_u8()]);
        w.f64(s.time);
        w.f64(s.start_time);
        w.bool(s.stop_time.is_some());
        w.f64(s.stop_time.unwrap_or(0.0));
        w.u64(s.values.slots().len() as u64);
        for slot in s.values.slots() {
            match *slot {
                None => w.bytes(&[0]),
                Some(Value::Real(x)) => {
                    w.bytes(&[1]);
                    w.f64(x)
                }
                Some(Value::Integer(i)) => {
                    w.bytes(&[2]);
                    w.i32(i)
                }
                Some(Value::Boolean(b)) => {
                    w.bytes(&[3]);
                    w.bool(b)
                }
            }
        }
        for m in [&s.model, &s.held] {
            w.bool(m.is_some());
            if let Some(m) = m {
                let mut mw = StateWriter::new();
                crate::Persist::save(&m.state(), &mut mw);
                let bytes = mw.into_bytes();
                w.u64(bytes.len() as u64);
                w.bytes(&bytes);
            }
        }
        w.u64(s.ticks.map_or(0, |t| t.next));
        w.into_bytes()
    }

    pub(crate) fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let mut r = StateReader::new(bytes);
        let e = |e: crate::ModelError| e.0;
        if r.bytes(8).map_err(e)? != STATE_MAGIC {
            return Err("not a serialized delta-cosim FMU state".to_owned());
        }
        let format = r.u64().map_err(e)?;
        if format != STATE_FORMAT {
            return Err(format!(
                "serialized state format {format}, expected {STATE_FORMAT}"
            ));
        }
        let tag = r.u64().map_err(e)?;
        if tag != self.tag {
            return Err(
                "the serialized state belongs to a different FMU (GUID differs)".to_owned(),
            );
        }
        let b = r.bytes(1).map_err(e)?[0];
        let state = State::from_u8(b).ok_or_else(|| format!("bad state byte {b}"))?;
        let time = r.f64().map_err(e)?;
        let start_time = r.f64().map_err(e)?;
        let has_stop = r.bool().map_err(e)?;
        let stop = r.f64().map_err(e)?;
        let template = Values::from_starts(M::VARIABLES);
        let n = r.u64().map_err(e)?;
        if n != template.slots().len() as u64 {
            return Err(format!(
                "serialized state has {n} value slots, this FMU {}",
                template.slots().len()
            ));
        }
        let mut slots = Vec::with_capacity(template.slots().len());
        for want in template.slots() {
            let kind = r.bytes(1).map_err(e)?[0];
            let v = match kind {
                0 => None,
                1 => Some(Value::Real(r.f64().map_err(e)?)),
                2 => Some(Value::Integer(r.i32().map_err(e)?)),
                3 => Some(Value::Boolean(r.bool().map_err(e)?)),
                k => return Err(format!("bad value kind {k}")),
            };
            if v.map(|v| v.ty()) != want.map(|w| w.ty()) {
                return Err("serialized values do not match this FMU's variable table".to_owned());
            }
            slots.push(v);
        }
        let values = Values::from_slots(slots);
        let mut read_model = || -> Result<Option<M>, String> {
            if !r.bool().map_err(e)? {
                return Ok(None);
            }
            let len = r.u64().map_err(e)?;
            if len > r.remaining() as u64 {
                return Err(format!("model state of {len} bytes is truncated"));
            }
            let mut mr = StateReader::new(r.bytes(len as usize).map_err(e)?);
            let mut m = M::new(&values).map_err(e)?;
            let state = <M::State as crate::Persist>::load(&mut mr).map_err(e)?;
            m.restore(state).map_err(e)?;
            if mr.remaining() != 0 {
                return Err(format!(
                    "{} unread bytes after the model state",
                    mr.remaining()
                ));
            }
            Ok(Some(m))
        };
        let model = read_model()?;
        let held = read_model()?;
        if held.is_some() && model.is_none() {
            return Err("serialized state holds outputs but no model".to_owned());
        }
        let next = r.u64().map_err(e)?;
        let ticks = model.as_ref().and(period::<M>(&values)).map(|p| {
            let mut clock = TickClock::new(p);
            clock.t_start = start_time;
            Ticks { clock, next }
        });
        if r.remaining() != 0 {
            return Err(format!(
                "{} unread bytes after the FMU state",
                r.remaining()
            ));
        }
        Ok(Snapshot {
            tag,
            state,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            values,
            model,
            ticks,
            held,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::g17;

    #[test]
    fn g17_matches_printf() {
        assert_eq!(g17(1.0 / 120.0), "0.0083333333333333332");
        assert_eq!(g17(0.01), "0.01");
        assert_eq!(g17(1.0), "1");
        assert_eq!(g17(0.0), "0");
        assert_eq!(g17(1e20), "1e+20");
        assert_eq!(g17(1.5e-7), "1.4999999999999999e-07");
        assert_eq!(g17(f64::NAN), "NaN");
        assert_eq!(g17(0.1), "0.10000000000000001");
        assert_eq!(g17(123.456), "123.456");
    }
}
