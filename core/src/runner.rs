//! The execution: owns the tick counter and drives the units per the [`Schedule`]
//! (architecture.md, "mrsim", steps 1-5; libcosim's execution, made small).
//!
//! Every buffer (value references, values, source slots) is built once in [`Runner::new`];
//! an event only copies values between them and calls the units, so the hot loop does not
//! allocate.
//!
//! An instant's row is recorded after its exchange (steps 1-3) and before its steps, so a step
//! that fails from t keeps the row at t. An FMU that ends its step with fmi2Discard and
//! fmi2Terminated = true ([`Stepped::Terminated`]) moves the run's end to the end of that step
//! when its fmi2LastSuccessfulTime says it completed the step, else to t: the other components
//! run on to the end (continuous ones step exactly to it), the terminated one is held and gets
//! no more inputs or steps, and the end gets a row, as a stop time does ([`Termination`]).

use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use crate::recorder::{RecordError, Recorder, Signal, Source};
use crate::schedule::{Algorithm, Schedule};
use crate::system::{System, Value, VarType};
use crate::unit::{Request, Stepped, Unit, UnitError};

/// Why a run stopped early.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A unit call failed (component, function, time inside).
    #[error(transparent)]
    Unit(#[from] UnitError),
    /// The recorder could not write.
    #[error(transparent)]
    Record(#[from] RecordError),
    /// The units handed in do not match the system.
    #[error("{0}")]
    Setup(String),
    /// An output read as NaN: a simulation failure even when the FMU returned fmi2OK.
    #[error(
        "component `{component}`: output `{variable}` is NaN (read with fmi2GetReal at t = {time} s)"
    )]
    NotANumber {
        /// Component name.
        component: String,
        /// Output variable name.
        variable: String,
        /// Simulation time of the read, s.
        time: f64,
    },
    /// [`RunOptions::interrupt`] became nonzero: the run stopped at an instant, its row done;
    /// [`Runner::terminate`] still ends it cleanly.
    #[error("interrupted ({code}) at t = {time} s")]
    Interrupted {
        /// The interrupt's value.
        code: i32,
        /// The last instant done, s.
        time: f64,
    },
}

/// The first NaN among `values` (read from outputs `vrs` of `component`) as an error.
#[inline]
fn nan_check(
    system: &System,
    component: usize,
    vrs: &[u32],
    values: &[f64],
    time: f64,
) -> Result<(), RunError> {
    if values.iter().any(|v| v.is_nan()) {
        return Err(not_a_number(system, component, vrs, values, time));
    }
    Ok(())
}

#[cold]
#[inline(never)]
fn not_a_number(
    system: &System,
    component: usize,
    vrs: &[u32],
    values: &[f64],
    time: f64,
) -> RunError {
    let j = values.iter().position(|v| v.is_nan()).unwrap_or(0);
    let c = &system.components[component];
    let variable = c
        .outputs
        .iter()
        .find(|p| p.vr == vrs[j])
        .map_or_else(|| format!("valueReference {}", vrs[j]), |p| p.name.clone());
    RunError::NotANumber {
        component: c.name.clone(),
        variable,
        time,
    }
}

/// Options that do not change the results.
#[derive(Default)]
pub struct RunOptions<'a> {
    /// Pace the run so that simulated time does not run ahead of wall-clock time.
    pub realtime: bool,
    /// Called at every recorded instant with (time s, fraction of the run done).
    pub progress: Option<&'a mut dyn FnMut(f64, f64)>,
    /// Checked between events: nonzero (e.g. the number of a signal received) stops the run
    /// at the next instant with [`RunError::Interrupted`] carrying the value.
    pub interrupt: Option<&'a std::sync::atomic::AtomicI32>,
}

/// What a finished run did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunStats {
    /// Event instants visited.
    pub events: u64,
    /// `do_step` calls.
    pub steps: u64,
    /// Rows recorded.
    pub samples: u64,
    /// FMUs that asked to end the run, in the order they did; empty when it ran to the stop.
    pub terminations: Vec<Termination>,
}

/// An FMU asked to end the simulation: its fmi2DoStep from `step_start` to `step_end`
/// returned fmi2Discard and fmi2GetBooleanStatus(fmi2Terminated) said true.
#[derive(Debug, Clone, PartialEq)]
pub struct Termination {
    /// Component name.
    pub component: String,
    /// Start of the step, s.
    pub step_start: f64,
    /// End of the step as asked, s.
    pub step_end: f64,
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime), if the FMU gave one.
    pub last_successful_time: Option<f64>,
    /// Where this request put the end of the run, s: `step_end` when the FMU completed the
    /// step (see [`completed_step`]), else `step_start`.
    pub end: f64,
    /// Which call asked.
    pub request: Request,
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let c = &self.component;
        match self.request {
            Request::Fmi2Discard => {}
            Request::Fmi3UpdateDiscreteStates => {
                return write!(
                    f,
                    "component `{c}` asked to terminate the simulation: fmi3UpdateDiscreteStates \
                     at t = {} s returned terminateSimulation = true; the run ends at t = {} s",
                    self.step_start, self.end
                );
            }
            Request::Fmi3DoStep => {
                write!(
                    f,
                    "component `{c}` asked to terminate the simulation: fmi3DoStep from t = {} s \
                     to {} s returned terminateSimulation = true (",
                    self.step_start, self.step_end
                )?;
                match self.last_successful_time {
                    Some(ts) if self.end == self.step_end => {
                        write!(f, "lastSuccessfulTime = {ts} s")?
                    }
                    Some(ts) => write!(
                        f,
                        "lastSuccessfulTime = {ts} s, short of the step's end, so its last \
                         complete instant is t = {} s",
                        self.end
                    )?,
                    None => write!(
                        f,
                        "no lastSuccessfulTime, so its last complete instant is t = {} s",
                        self.end
                    )?,
                }
                return write!(f, "); the run ends at t = {} s", self.end);
            }
        }
        write!(
            f,
            "component `{c}` asked to terminate the simulation: fmi2DoStep from t = {} s to {} s \
             returned fmi2Discard with fmi2Terminated = true (",
            self.step_start, self.step_end
        )?;
        match self.last_successful_time {
            Some(ts) if self.end == self.step_end => write!(f, "fmi2LastSuccessfulTime = {ts} s")?,
            Some(ts) => write!(
                f,
                "fmi2LastSuccessfulTime = {ts} s, short of the step's end, so its last complete \
                 instant is t = {} s",
                self.end
            )?,
            None => write!(
                f,
                "no fmi2LastSuccessfulTime, so its last complete instant is t = {} s",
                self.end
            )?,
        }
        write!(f, "); the run ends at t = {} s", self.end)
    }
}

/// Whether an FMU that reports `last_successful_time` completed its step to `step_end` (of
/// length `h`): equal up to float round-off (a billionth of the step, or 8 ulp of the time).
pub fn completed_step(last_successful_time: Option<f64>, step_end: f64, h: f64) -> bool {
    let eps = 1e-9 * h + 8.0 * f64::EPSILON * step_end.abs();
    last_successful_time.is_some_and(|ts| ts >= step_end - eps)
}

/// Values of one type moved into a unit in one call: value references, values, and for each
/// value the slot of the output it comes from.
#[derive(Debug, Default)]
struct Batch<T> {
    vrs: Vec<u32>,
    vals: Vec<T>,
    src: Vec<usize>,
}

impl<T: Clone> Batch<T> {
    fn fill(&mut self, store: &[T]) {
        for (v, &s) in self.vals.iter_mut().zip(&self.src) {
            v.clone_from(&store[s]);
        }
    }
}

/// The four typed batches of one set of inputs.
#[derive(Debug, Default)]
struct Inputs {
    real: Batch<f64>,
    int: Batch<i32>,
    boolean: Batch<bool>,
    string: Batch<String>,
}

impl Inputs {
    /// Fills the batches from the store and sets them; an empty set costs four compares.
    #[inline(always)]
    fn set(&mut self, unit: &mut dyn Unit, store: &Store) -> Result<(), UnitError> {
        if self.real.vrs.is_empty()
            && self.int.vrs.is_empty()
            && self.boolean.vrs.is_empty()
            && self.string.vrs.is_empty()
        {
            return Ok(());
        }
        self.set_some(unit, store)
    }

    /// Empties the value references, so `set` does nothing while the values last set stay.
    fn clear(&mut self) {
        self.real.vrs.clear();
        self.int.vrs.clear();
        self.boolean.vrs.clear();
        self.string.vrs.clear();
    }

    #[inline(never)]
    fn set_some(&mut self, unit: &mut dyn Unit, store: &Store) -> Result<(), UnitError> {
        if !self.real.vrs.is_empty() {
            self.real.fill(&store.real);
            unit.set_real(&self.real.vrs, &self.real.vals)?;
        }
        if !self.int.vrs.is_empty() {
            self.int.fill(&store.int);
            unit.set_integer(&self.int.vrs, &self.int.vals)?;
        }
        if !self.boolean.vrs.is_empty() {
            self.boolean.fill(&store.boolean);
            unit.set_boolean(&self.boolean.vrs, &self.boolean.vals)?;
        }
        if !self.string.vrs.is_empty() {
            self.string.fill(&store.string);
            let values: Vec<&str> = self.string.vals.iter().map(String::as_str).collect();
            unit.set_string(&self.string.vrs, &values)?;
        }
        Ok(())
    }
}

/// Latest output values of every component, by type; each component owns a contiguous range.
#[derive(Debug, Default)]
struct Store {
    real: Vec<f64>,
    int: Vec<i32>,
    boolean: Vec<bool>,
    string: Vec<String>,
}

/// The output value references of one component and where its values live in the store.
#[derive(Debug, Default)]
struct Outputs {
    real: (Vec<u32>, usize),
    int: (Vec<u32>, usize),
    boolean: (Vec<u32>, usize),
    string: (Vec<u32>, usize),
}

/// Where a recorded value is read from.
#[derive(Debug, Clone, Copy)]
enum Slot {
    Real(usize),
    Int(usize),
    Bool(usize),
    Str(usize),
    /// Connected input: (component, index) in its `all` batch of the type.
    InReal(usize, usize),
    InInt(usize, usize),
    InBool(usize, usize),
    InStr(usize, usize),
    /// Unconnected input: read once after initialisation.
    Const(usize),
    ConstStr(usize),
}

#[derive(Debug)]
struct Comp {
    name: String,
    outputs: Outputs,
    /// Every connected input: set after all outputs are read (step 3).
    all: Inputs,
}

/// Output value references of one visit and the store slots their values go to.
#[derive(Debug, Default)]
struct Reads<T> {
    vrs: Vec<u32>,
    slots: Vec<usize>,
    scratch: Vec<T>,
}

impl<T: Clone> Reads<T> {
    fn push(&mut self, vr: u32, slot: usize, zero: T) {
        self.vrs.push(vr);
        self.slots.push(slot);
        self.scratch.push(zero);
    }

    fn scatter(&self, store: &mut [T]) {
        for (&slot, v) in self.slots.iter().zip(&self.scratch) {
            store[slot].clone_from(v);
        }
    }
}

/// One visit of step 1 (see [`crate::schedule::Visit`]): inputs to set, outputs to read.
#[derive(Debug)]
struct VisitBatch {
    component: usize,
    inputs: Inputs,
    real: Reads<f64>,
    int: Reads<i32>,
    boolean: Reads<bool>,
    string: Reads<String>,
}

/// Where a run is: not started, at an instant (its exchange and row done, its steps not yet
/// taken), ended (units terminated), or failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Ready,
    Running,
    Done,
    Failed,
}

/// A prepared run of one system: buffers sized once, then [`Runner::run`], or
/// [`Runner::start`], [`Runner::advance`] as often as wanted, and the recorder's finish.
///
/// The runner owns its system and schedule (shared by `Arc`), so it can live beside the units
/// in a type that also owns the units, such as `mrsim::Simulation`.
pub struct Runner {
    system: Arc<System>,
    schedule: Arc<Schedule>,
    phase: Phase,
    /// The current instant (tick), its place on the output grid, the grid's next point.
    k: u64,
    on_grid: bool,
    next_output: u64,
    /// Wall-clock time of the start, for `RunOptions::realtime`.
    wall0: Instant,
    /// Per component and output: its store slot, and whether the runner keeps it current
    /// (read at every instant the component takes part in).
    out_slot: Vec<Vec<usize>>,
    used: Vec<Vec<bool>>,
    comps: Vec<Comp>,
    store: Store,
    signals: Vec<Signal>,
    slots: Vec<Slot>,
    /// Unconnected recorded inputs: (component, vr, type) and their values (numbers; strings).
    consts: Vec<(usize, u32, VarType)>,
    const_vals: Vec<f64>,
    const_strs: Vec<String>,
    /// One recorded row: a number per signal (NaN for a String one), a text per String one.
    row: Vec<f64>,
    text_row: Vec<String>,
    visits: Vec<VisitBatch>,
    active: Vec<usize>,
    is_active: Vec<bool>,
    /// Per component: the next tick at which it takes part (`Schedule::next_part` of its last
    /// point), so an event needs no grid arithmetic to find who takes part.
    next: Vec<u64>,
    /// Per component: its period in ticks (`None`: continuous) and that period in s.
    period: Vec<Option<(u64, f64)>>,
    /// The run's last tick: the schedule's stop, or earlier when an FMU asked to terminate.
    stop: u64,
    stats: RunStats,
}

/// Fills in what the runner knows better than the unit: the simulation time of the call, and
/// the component when the unit left it empty.
fn at(mut e: UnitError, component: &str, time: f64) -> UnitError {
    e.time = time;
    if e.component.is_empty() {
        e.component = component.to_string();
    }
    e
}

impl Runner {
    /// Prepares the buffers for `system` run per `schedule`, recording `signals`.
    pub fn new(system_arc: Arc<System>, schedule_arc: Arc<Schedule>, signals: &[Signal]) -> Self {
        let (system, schedule) = (&*system_arc, &*schedule_arc);
        let mut store = Store::default();
        let mut comps = Vec::with_capacity(system.components.len());
        // Output slot of (component, output index) in its type's store.
        let mut out_slot: Vec<Vec<usize>> = Vec::with_capacity(system.components.len());
        for c in &system.components {
            let mut o = Outputs {
                real: (Vec::new(), store.real.len()),
                int: (Vec::new(), store.int.len()),
                boolean: (Vec::new(), store.boolean.len()),
                string: (Vec::new(), store.string.len()),
            };
            let mut slots = Vec::with_capacity(c.outputs.len());
            for p in &c.outputs {
                let slot = match p.ty {
                    VarType::Real => {
                        o.real.0.push(p.vr);
                        store.real.push(0.0);
                        store.real.len() - 1
                    }
                    VarType::Integer => {
                        o.int.0.push(p.vr);
                        store.int.push(0);
                        store.int.len() - 1
                    }
                    VarType::Boolean => {
                        o.boolean.0.push(p.vr);
                        store.boolean.push(false);
                        store.boolean.len() - 1
                    }
                    VarType::String => {
                        o.string.0.push(p.vr);
                        store.string.push(String::new());
                        store.string.len() - 1
                    }
                };
                slots.push(slot);
            }
            out_slot.push(slots);
            comps.push(Comp {
                name: c.name.clone(),
                outputs: o,
                all: Inputs::default(),
            });
        }
        // Per input (component, input index): its position in the `all` batch of its type.
        let mut in_slot: Vec<Vec<Option<usize>>> = system
            .components
            .iter()
            .map(|c| vec![None; c.inputs.len()])
            .collect();
        for conn in &system.connections {
            let (dst, input) = conn.to;
            let port = &system.components[dst].inputs[input];
            let src = out_slot[conn.from.0][conn.from.1];
            let all = &mut comps[dst].all;
            in_slot[dst][input] = match port.ty {
                VarType::Real => Some(push(&mut all.real, port.vr, src, 0.0)),
                VarType::Integer => Some(push(&mut all.int, port.vr, src, 0)),
                VarType::Boolean => Some(push(&mut all.boolean, port.vr, src, false)),
                VarType::String => Some(push(&mut all.string, port.vr, src, String::new())),
            };
        }
        // Step 1, port by port: each visit sets its connected inputs, then reads its outputs.
        // Step 1 reads only outputs someone uses (a connection's source or a recorded signal):
        // an output nobody reads costs the FMU its computation (e.g. the plant's kappa).
        let mut used: Vec<Vec<bool>> = system
            .components
            .iter()
            .map(|c| vec![false; c.outputs.len()])
            .collect();
        for conn in &system.connections {
            used[conn.from.0][conn.from.1] = true;
        }
        for sig in signals {
            if let Source::Output(o) = sig.source {
                used[sig.component][o] = true;
            }
        }
        let visits = schedule
            .visits
            .iter()
            .map(|v| {
                let comp = &system.components[v.component];
                let mut b = VisitBatch {
                    component: v.component,
                    inputs: Inputs::default(),
                    real: Reads::default(),
                    int: Reads::default(),
                    boolean: Reads::default(),
                    string: Reads::default(),
                };
                for conn in system
                    .connections
                    .iter()
                    .filter(|c| c.to.0 == v.component && v.inputs.contains(&c.to.1))
                {
                    let port = &comp.inputs[conn.to.1];
                    let src = out_slot[conn.from.0][conn.from.1];
                    match port.ty {
                        VarType::Real => _ = push(&mut b.inputs.real, port.vr, src, 0.0),
                        VarType::Integer => _ = push(&mut b.inputs.int, port.vr, src, 0),
                        VarType::Boolean => _ = push(&mut b.inputs.boolean, port.vr, src, false),
                        VarType::String => {
                            _ = push(&mut b.inputs.string, port.vr, src, String::new())
                        }
                    }
                }
                for &o in v.outputs.iter().filter(|&&o| used[v.component][o]) {
                    let port = &comp.outputs[o];
                    let slot = out_slot[v.component][o];
                    match port.ty {
                        VarType::Real => b.real.push(port.vr, slot, 0.0),
                        VarType::Integer => b.int.push(port.vr, slot, 0),
                        VarType::Boolean => b.boolean.push(port.vr, slot, false),
                        VarType::String => b.string.push(port.vr, slot, String::new()),
                    }
                }
                b
            })
            .collect();
        let mut consts = Vec::new();
        let slots = signals
            .iter()
            .map(|s| {
                let c = &system.components[s.component];
                match s.source {
                    Source::Output(o) => match s.ty {
                        VarType::Integer => Slot::Int(out_slot[s.component][o]),
                        VarType::Boolean => Slot::Bool(out_slot[s.component][o]),
                        VarType::String => Slot::Str(out_slot[s.component][o]),
                        VarType::Real => Slot::Real(out_slot[s.component][o]),
                    },
                    Source::Input(i) => match (in_slot[s.component][i], s.ty) {
                        (Some(p), VarType::Integer) => Slot::InInt(s.component, p),
                        (Some(p), VarType::Boolean) => Slot::InBool(s.component, p),
                        (Some(p), VarType::String) => Slot::InStr(s.component, p),
                        (Some(p), VarType::Real) => Slot::InReal(s.component, p),
                        (None, ty) => {
                            consts.push((s.component, c.inputs[i].vr, ty));
                            if ty == VarType::String {
                                Slot::ConstStr(consts.len() - 1)
                            } else {
                                Slot::Const(consts.len() - 1)
                            }
                        }
                    },
                }
            })
            .collect();
        let strings = signals.iter().filter(|s| s.ty == VarType::String).count();
        Self {
            phase: Phase::Ready,
            k: 0,
            on_grid: false,
            next_output: 0,
            wall0: Instant::now(),
            out_slot,
            used,
            comps,
            store,
            signals: signals.to_vec(),
            slots,
            const_vals: vec![0.0; consts.len()],
            const_strs: vec![String::new(); consts.len()],
            consts,
            row: vec![0.0; signals.len()],
            text_row: vec![String::new(); strings],
            visits,
            active: Vec::with_capacity(system.components.len()),
            next: vec![0; system.components.len()],
            // A component with partition clocks steps from tick to tick of its clocks, as a
            // continuous one from event to event (`Schedule::next_part`).
            period: schedule
                .period_ticks
                .iter()
                .zip(&system.components)
                .map(|(p, c)| {
                    p.filter(|_| c.clocks.is_empty())
                        .map(|p| (p, schedule.duration(p)))
                })
                .collect(),
            is_active: vec![false; system.components.len()],
            stop: schedule.stop_ticks,
            stats: RunStats::default(),
            system: system_arc,
            schedule: schedule_arc,
        }
    }

    /// The system run.
    pub fn system(&self) -> &Arc<System> {
        &self.system
    }

    /// The schedule followed.
    pub fn schedule(&self) -> &Arc<Schedule> {
        &self.schedule
    }

    /// The signals recorded.
    pub fn signals(&self) -> &[Signal] {
        &self.signals
    }

    /// The current instant, in ticks after the start: after [`Self::start`] and each
    /// [`Self::advance`], the last instant whose exchange and row are done (its steps are not
    /// taken yet); after the end, the run's last instant.
    pub fn tick(&self) -> u64 {
        self.k
    }

    /// The run's last tick: the schedule's stop, or earlier once an FMU asked to terminate.
    pub fn stop_tick(&self) -> u64 {
        self.stop
    }

    /// Whether [`Self::start`] was called.
    pub fn is_started(&self) -> bool {
        self.phase != Phase::Ready
    }

    /// Whether [`Self::start`] succeeded and the run has neither ended nor failed.
    pub fn is_running(&self) -> bool {
        self.phase == Phase::Running
    }

    /// Whether the run reached its end (every unit terminated).
    pub fn is_done(&self) -> bool {
        self.phase == Phase::Done
    }

    /// What the run did so far.
    pub fn stats(&self) -> &RunStats {
        &self.stats
    }

    /// Runs from start to stop: parameters, initialisation, the events, terminate. The recorder
    /// is started first and finished on every exit path, so the rows written stay valid. On a
    /// unit error the run stops and the error names the component, function and time.
    ///
    /// The same as [`Self::start`], [`Self::advance`] to the end, then `recorder.finish()`.
    pub fn run(
        &mut self,
        units: &mut [Box<dyn Unit>],
        recorder: &mut dyn Recorder,
        mut options: RunOptions<'_>,
    ) -> Result<RunStats, RunError> {
        self.check_units(units)?;
        let result = self
            .start(units, recorder, &mut options)
            .and_then(|()| self.advance(units, recorder, u64::MAX, &mut options));
        let finished = recorder.finish();
        result?;
        finished?;
        Ok(std::mem::take(&mut self.stats))
    }

    fn check_units(&self, units: &[Box<dyn Unit>]) -> Result<(), RunError> {
        if units.len() != self.comps.len() {
            return Err(RunError::Setup(format!(
                "{} units for the {} components of system `{}`",
                units.len(),
                self.comps.len(),
                self.system.name
            )));
        }
        Ok(())
    }

    /// Starts the recorder, sets the parameters, initialises the units and does the first
    /// instant (exchange and row at the start time). The recorder is not finished here, on
    /// any path: that is the caller's, once, after the last [`Self::advance`].
    pub fn start(
        &mut self,
        units: &mut [Box<dyn Unit>],
        recorder: &mut dyn Recorder,
        options: &mut RunOptions<'_>,
    ) -> Result<(), RunError> {
        self.check_units(units)?;
        if self.phase != Phase::Ready {
            return Err(RunError::Setup("the run was already started".into()));
        }
        self.phase = Phase::Failed;
        recorder.start(&self.signals)?;
        self.initialize(units)?;
        self.wall0 = Instant::now();
        // Every component takes part at tick 0; the output grid's next point.
        self.next.iter_mut().for_each(|n| *n = 0);
        self.stop = self.schedule.stop_ticks;
        self.next_output = 0;
        self.k = 0;
        self.event(units, recorder, options)?;
        self.phase = Phase::Running;
        Ok(())
    }

    /// Steps on from the current instant through every instant up to tick `until` (relative
    /// to the start; `u64::MAX`: to the end) and stops at the last of them, its exchange and
    /// row done, its steps not taken. At the run's end every unit is terminated and `Ok(true)`
    /// is returned. After an error the run is over ([`Self::is_running`] is false).
    pub fn advance(
        &mut self,
        units: &mut [Box<dyn Unit>],
        recorder: &mut dyn Recorder,
        until: u64,
        options: &mut RunOptions<'_>,
    ) -> Result<bool, RunError> {
        match self.phase {
            Phase::Running => {}
            Phase::Done => return Ok(true),
            Phase::Ready | Phase::Failed => {
                return Err(RunError::Setup(
                    "the run is not started or has failed".into(),
                ));
            }
        }
        self.check_units(units)?;
        let result = self.events(units, recorder, until, options);
        self.phase = match result {
            Ok(true) => Phase::Done,
            // Interrupted at an instant: the units are fine and still to be terminated.
            Ok(false) | Err(RunError::Interrupted { .. }) => Phase::Running,
            Err(_) => Phase::Failed,
        };
        result
    }

    /// Ends a run early at the current instant: fmi2Terminate on every unit. Rows recorded so
    /// far stay as they are; the recorder is the caller's to finish.
    pub fn terminate(&mut self, units: &mut [Box<dyn Unit>]) -> Result<(), RunError> {
        if self.phase != Phase::Running {
            return Ok(());
        }
        self.phase = Phase::Failed;
        let t = self.schedule.time(self.k);
        for (unit, c) in units.iter_mut().zip(&self.comps) {
            unit.terminate().map_err(|e| at(e, &c.name, t))?;
        }
        self.phase = Phase::Done;
        Ok(())
    }

    /// The events after the current one through `until`: from each instant its steps, then
    /// the next instant's exchange and row (architecture.md, "mrsim", steps 1-5).
    fn events(
        &mut self,
        units: &mut [Box<dyn Unit>],
        recorder: &mut dyn Recorder,
        until: u64,
        options: &mut RunOptions<'_>,
    ) -> Result<bool, RunError> {
        loop {
            let k = self.k;
            if k >= self.stop {
                break;
            }
            // Pause at the last instant <= until (the next event is known before the steps).
            if until != u64::MAX
                && self
                    .schedule
                    .next_event(k)
                    .is_none_or(|n| n.min(self.stop) > until)
            {
                return Ok(false);
            }
            let t = self.schedule.time(k);
            if let Some(code) = options.interrupt.map(|f| f.load(Ordering::Relaxed))
                && code != 0
            {
                return Err(RunError::Interrupted { code, time: t });
            }
            self.step_active(units, k, t)?;
            if self.stop == k {
                // An FMU terminated without completing its step from t: t is the end.
                if !self.on_grid {
                    self.record(recorder, t)?;
                }
                break;
            }
            // `Schedule::next_event`: every point of every grid is some component's next
            // point or the output grid's, and the stop is always an event.
            let next = self
                .next
                .iter()
                .fold(self.next_output.min(self.stop), |m, &n| m.min(n));
            debug_assert_eq!(
                Some(next),
                self.schedule.next_event(k).map(|n| n.min(self.stop))
            );
            self.k = next;
            self.event(units, recorder, options)?;
        }
        // Every row on disk before fmi2Terminate: a hang there loses none.
        recorder.flush()?;
        let t = self.schedule.time(self.stop);
        for (unit, c) in units.iter_mut().zip(&self.comps) {
            unit.terminate().map_err(|e| at(e, &c.name, t))?;
        }
        Ok(true)
    }

    /// One instant's exchange (steps 1-3) and, on the output grid or at the end, its row
    /// (step 5; before the steps: a step that fails from t leaves the row at t on disk).
    fn event(
        &mut self,
        units: &mut [Box<dyn Unit>],
        recorder: &mut dyn Recorder,
        options: &mut RunOptions<'_>,
    ) -> Result<(), RunError> {
        let k = self.k;
        let t = self.schedule.time(k);
        if options.realtime {
            let ahead = Duration::from_secs_f64(self.schedule.duration(k))
                .saturating_sub(self.wall0.elapsed());
            if ahead > Duration::from_micros(500) {
                std::thread::sleep(ahead);
            }
        }
        self.exchange(units, k, t)?;
        self.stats.events += 1;
        // `Schedule::is_output`, incrementally.
        self.on_grid = k == self.next_output;
        if self.on_grid {
            self.next_output = self.next_output.saturating_add(self.schedule.output_ticks);
        }
        if self.on_grid || k == self.stop {
            debug_assert!(self.schedule.is_output(k) || k == self.stop);
            self.record(recorder, t)?;
            if let Some(p) = options.progress.as_mut() {
                p(t, k as f64 / self.schedule.stop_ticks as f64);
            }
        }
        Ok(())
    }

    /// The value of output `output` of component `component` at the current instant: as the
    /// runner last read it when it keeps it current (connected or recorded outputs), else
    /// read from the unit now (for a periodic unit between its points, its value at the end
    /// of the step it has taken).
    pub fn output(
        &self,
        units: &mut [Box<dyn Unit>],
        component: usize,
        output: usize,
    ) -> Result<Value, RunError> {
        let port = &self.system.components[component].outputs[output];
        let slot = self.out_slot[component][output];
        if self.used[component][output] && self.phase != Phase::Ready {
            return Ok(match port.ty {
                VarType::Real => Value::Real(self.store.real[slot]),
                VarType::Integer => Value::Integer(self.store.int[slot]),
                VarType::Boolean => Value::Boolean(self.store.boolean[slot]),
                VarType::String => Value::String(self.store.string[slot].clone()),
            });
        }
        let t = self.schedule.time(self.k);
        units[component]
            .get_value(port.vr, port.ty)
            .map_err(|e| RunError::Unit(at(e, &self.comps[component].name, t)))
    }

    /// Sets input `input` of component `component`, which no connection feeds, to `value`
    /// (of the input's type): it holds from the current instant's steps on, and a recorded
    /// column of it shows it from the next row.
    pub fn set_input(
        &mut self,
        units: &mut [Box<dyn Unit>],
        component: usize,
        input: usize,
        value: &Value,
    ) -> Result<(), RunError> {
        let port = &self.system.components[component].inputs[input];
        let t = self.schedule.time(self.k);
        units[component]
            .set_value(port.vr, value)
            .map_err(|e| at(e, &self.comps[component].name, t))?;
        // Recorded unconnected inputs are read once after initialisation: keep them current.
        for (j, &(c, cvr, _)) in self.consts.iter().enumerate() {
            if c == component && cvr == port.vr {
                match value {
                    Value::Real(v) => self.const_vals[j] = *v,
                    Value::Integer(v) => self.const_vals[j] = f64::from(*v),
                    Value::Boolean(v) => self.const_vals[j] = f64::from(u8::from(*v)),
                    Value::String(v) => self.const_strs[j].clone_from(v),
                }
            }
        }
        Ok(())
    }

    /// Parameters, enter initialisation, outputs propagated in visit order (steps 1 and 3 at
    /// the start time) so initial outputs are consistent, exit initialisation.
    fn initialize(&mut self, units: &mut [Box<dyn Unit>]) -> Result<(), RunError> {
        let t0 = self.schedule.time(0);
        let stop = self.schedule.time(self.schedule.stop_ticks);
        for (i, unit) in units.iter_mut().enumerate() {
            let comp = &self.system.components[i];
            // The one place parameter values are set (the loader only resolves them).
            for (port, value) in &comp.parameters {
                unit.set_value(port.vr, value)
                    .map_err(|e| at(e, &comp.name, t0))?;
            }
            unit.enter_initialization(t0, Some(stop))
                .map_err(|e| at(e, &comp.name, t0))?;
        }
        for i in 0..units.len() {
            self.read_outputs(units, i, t0)?;
        }
        self.is_active.iter_mut().for_each(|a| *a = true);
        self.visit(units, t0)?;
        for (unit, c) in units.iter_mut().zip(&mut self.comps) {
            c.all
                .set(unit.as_mut(), &self.store)
                .map_err(|e| at(e, &c.name, t0))?;
        }
        for (unit, c) in units.iter_mut().zip(&self.comps) {
            unit.exit_initialization().map_err(|e| at(e, &c.name, t0))?;
        }
        for (j, &(comp, vr, ty)) in self.consts.iter().enumerate() {
            let unit = units[comp].as_mut();
            let name = &self.comps[comp].name;
            self.const_vals[j] = match ty {
                VarType::Integer => {
                    let mut v = [0];
                    unit.get_integer(&[vr], &mut v)
                        .map_err(|e| at(e, name, t0))?;
                    f64::from(v[0])
                }
                VarType::Boolean => {
                    let mut v = [false];
                    unit.get_boolean(&[vr], &mut v)
                        .map_err(|e| at(e, name, t0))?;
                    f64::from(u8::from(v[0]))
                }
                VarType::String => {
                    let mut v = [String::new()];
                    unit.get_string(&[vr], &mut v)
                        .map_err(|e| at(e, name, t0))?;
                    let [v] = v;
                    self.const_strs[j] = v;
                    f64::NAN
                }
                VarType::Real => {
                    let mut v = [0.0];
                    unit.get_real(&[vr], &mut v).map_err(|e| at(e, name, t0))?;
                    v[0]
                }
            };
        }
        Ok(())
    }

    /// Reads every output of component `i` into the store.
    fn read_outputs(
        &mut self,
        units: &mut [Box<dyn Unit>],
        i: usize,
        t: f64,
    ) -> Result<(), RunError> {
        let o = &self.comps[i].outputs;
        let unit = units[i].as_mut();
        let err = |e| at(e, &self.comps[i].name, t);
        if !o.real.0.is_empty() {
            let r = o.real.1..o.real.1 + o.real.0.len();
            unit.get_real(&o.real.0, &mut self.store.real[r.clone()])
                .map_err(err)?;
            nan_check(&self.system, i, &o.real.0, &self.store.real[r], t)?;
        }
        if !o.int.0.is_empty() {
            let r = o.int.1..o.int.1 + o.int.0.len();
            unit.get_integer(&o.int.0, &mut self.store.int[r])
                .map_err(err)?;
        }
        if !o.boolean.0.is_empty() {
            let r = o.boolean.1..o.boolean.1 + o.boolean.0.len();
            unit.get_boolean(&o.boolean.0, &mut self.store.boolean[r])
                .map_err(err)?;
        }
        if !o.string.0.is_empty() {
            let r = o.string.1..o.string.1 + o.string.0.len();
            unit.get_string(&o.string.0, &mut self.store.string[r])
                .map_err(err)?;
        }
        Ok(())
    }

    /// The components at a communication point at tick `k`, in visit order.
    fn collect_active(&mut self, k: u64) {
        let sched = &*self.schedule;
        self.active.clear();
        for &c in &sched.order {
            // The same as `sched.takes_part(c, k)`: events visit every tick at which some
            // component takes part, so c's next point is never skipped (an end moved by a
            // terminating FMU is a point of every continuous component, as the stop is).
            let on = self.next[c] == k;
            debug_assert!(on == sched.takes_part(c, k) || k == self.stop);
            self.is_active[c] = on;
            if on {
                self.active.push(c);
            }
        }
    }

    /// Step 1 for the active components: the visits in feedthrough order, each setting the
    /// inputs its outputs depend on from the current values of their sources, then reading
    /// those outputs.
    fn visit(&mut self, units: &mut [Box<dyn Unit>], t: f64) -> Result<(), RunError> {
        let system = &*self.system;
        for v in &mut self.visits {
            if !self.is_active[v.component] {
                continue;
            }
            let unit = units[v.component].as_mut();
            let name = &self.comps[v.component].name;
            let err = |e| at(e, name, t);
            v.inputs.set(unit, &self.store).map_err(err)?;
            if !v.real.vrs.is_empty() {
                unit.get_real(&v.real.vrs, &mut v.real.scratch)
                    .map_err(err)?;
                nan_check(system, v.component, &v.real.vrs, &v.real.scratch, t)?;
                v.real.scatter(&mut self.store.real);
            }
            if !v.int.vrs.is_empty() {
                unit.get_integer(&v.int.vrs, &mut v.int.scratch)
                    .map_err(err)?;
                v.int.scatter(&mut self.store.int);
            }
            if !v.boolean.vrs.is_empty() {
                unit.get_boolean(&v.boolean.vrs, &mut v.boolean.scratch)
                    .map_err(err)?;
                v.boolean.scatter(&mut self.store.boolean);
            }
            if !v.string.vrs.is_empty() {
                unit.get_string(&v.string.vrs, &mut v.string.scratch)
                    .map_err(err)?;
                v.string.scatter(&mut self.store.string);
            }
        }
        Ok(())
    }

    /// Steps 1-3 of one instant: who takes part, their outputs (sample-and-hold: in
    /// feedthrough order, an output read after the inputs it depends on; jacobi: all outputs
    /// as they are), then every input set from the final values at t.
    fn exchange(&mut self, units: &mut [Box<dyn Unit>], k: u64, t: f64) -> Result<(), RunError> {
        self.collect_active(k);
        match self.schedule.algorithm {
            Algorithm::SampleHold => self.visit(units, t)?,
            Algorithm::Jacobi => {
                for n in 0..self.active.len() {
                    self.read_outputs(units, self.active[n], t)?;
                }
            }
        }
        self.set_all_inputs(units, t)
    }

    fn set_all_inputs(&mut self, units: &mut [Box<dyn Unit>], t: f64) -> Result<(), RunError> {
        for &i in &self.active {
            let c = &mut self.comps[i];
            c.all
                .set(units[i].as_mut(), &self.store)
                .map_err(|e| at(e, &c.name, t))?;
        }
        Ok(())
    }

    /// Steps each active component to its next communication point (periodic: one period;
    /// continuous: the next event it takes part in, or the run's end if that is sooner); none
    /// steps beyond the run's end. A component that asks to terminate is [`Self::halt`]ed.
    fn step_active(&mut self, units: &mut [Box<dyn Unit>], k: u64, t: f64) -> Result<(), RunError> {
        for n in 0..self.active.len() {
            let i = self.active[n];
            let (next, h) = match self.period[i] {
                // Active, so k is a multiple of p: `next_part` without the division, and the
                // step is one period (a saturated `next` lies beyond the stop).
                Some((p, h)) => (k.saturating_add(p), h),
                None => {
                    let next = self.schedule.next_part(i, k).min(self.stop);
                    (next, self.schedule.duration(next.saturating_sub(k)))
                }
            };
            debug_assert_eq!(next, self.schedule.next_part(i, k).min(next));
            self.next[i] = next;
            if next > self.stop {
                continue;
            }
            debug_assert_eq!(h.to_bits(), self.schedule.duration(next - k).to_bits());
            let stepped = units[i]
                .do_step(t, h)
                .map_err(|e| at(e, &self.comps[i].name, t))?;
            self.stats.steps += 1;
            if let Stepped::Terminated {
                last_successful_time,
                request,
            } = stepped
            {
                self.halt(i, k, next, last_successful_time, request);
            }
        }
        Ok(())
    }

    /// Component `i` asked to terminate in its step from tick `k` to `next`: the run now ends
    /// at `next` if it completed that step, else at `k` (or earlier, if another one asked
    /// first). Its input batches are emptied, so `Inputs::set` skips it while the values last
    /// set stay recordable: after fmi2Discard the FMU takes only getters and fmi2Terminate.
    #[cold]
    fn halt(
        &mut self,
        i: usize,
        k: u64,
        next: u64,
        last_successful_time: Option<f64>,
        request: Request,
    ) {
        let sched = &*self.schedule;
        let (t, t_end) = (sched.time(k), sched.time(next));
        let end = if completed_step(last_successful_time, t_end, sched.duration(next - k)) {
            next
        } else {
            k
        };
        self.stop = self.stop.min(end);
        self.comps[i].all.clear();
        for v in self.visits.iter_mut().filter(|v| v.component == i) {
            v.inputs.clear();
        }
        self.stats.terminations.push(Termination {
            component: self.comps[i].name.clone(),
            step_start: t,
            step_end: t_end,
            last_successful_time,
            end: sched.time(end),
            request,
        });
    }

    fn record(&mut self, recorder: &mut dyn Recorder, t: f64) -> Result<(), RunError> {
        // The n-th String signal's text goes to text_row[n]; its number is NaN.
        let mut n = 0;
        let mut text = |s: &String| {
            self.text_row[n].clone_from(s);
            n += 1;
            f64::NAN
        };
        for (v, slot) in self.row.iter_mut().zip(&self.slots) {
            *v = match *slot {
                Slot::Real(s) => self.store.real[s],
                Slot::Int(s) => f64::from(self.store.int[s]),
                Slot::Bool(s) => f64::from(u8::from(self.store.boolean[s])),
                Slot::Str(s) => text(&self.store.string[s]),
                Slot::InReal(c, p) => self.comps[c].all.real.vals[p],
                Slot::InInt(c, p) => f64::from(self.comps[c].all.int.vals[p]),
                Slot::InBool(c, p) => f64::from(u8::from(self.comps[c].all.boolean.vals[p])),
                Slot::InStr(c, p) => text(&self.comps[c].all.string.vals[p]),
                Slot::Const(j) => self.const_vals[j],
                Slot::ConstStr(j) => text(&self.const_strs[j]),
            };
        }
        recorder.sample_at(self.k, t, &self.row, &self.text_row)?;
        self.stats.samples += 1;
        Ok(())
    }
}

/// Appends one value to a batch; returns its position.
fn push<T>(b: &mut Batch<T>, vr: u32, src: usize, zero: T) -> usize {
    b.vrs.push(vr);
    b.vals.push(zero);
    b.src.push(src);
    b.vrs.len() - 1
}

#[cfg(test)]
mod tests {
    //! The runner against closure-built mock units (libcosim's mock_slave), no FMU file.
    use super::*;
    use crate::rational::Rational;
    use crate::recorder::{CsvRecorder, MemoryRecorder, select_signals};
    use crate::system::{Component, Connection, Port, Rate};
    use crate::unit::Status;
    use std::cell::RefCell;
    use std::rc::Rc;

    type Outputs = Box<dyn Fn(&[f64], &[f64]) -> Vec<f64>>;
    type Step = Box<dyn FnMut(f64, f64, &[f64], &mut [f64]) -> Result<Stepped, String>>;
    /// Calls seen by every mock: (component, function, t, h, inputs at the call).
    type Log = Rc<RefCell<Vec<(String, &'static str, f64, f64, Vec<f64>)>>>;

    /// Inputs are vr 0.., outputs vr 100..; `outputs(u, x)` is evaluated at every get, so an
    /// output that reads `u` has direct feedthrough. After its step returned
    /// `Stepped::Terminated` it refuses steps and inputs, as an FMU in stepFailed does.
    struct Mock {
        name: String,
        terminated: bool,
        text: String,
        u: Vec<f64>,
        x: Vec<f64>,
        outputs: Outputs,
        step: Step,
        log: Log,
    }

    impl Mock {
        fn err(&self, function: &'static str, t: f64, message: String) -> UnitError {
            UnitError {
                component: self.name.clone(),
                function,
                time: t,
                status: Status::Error,
                message,
            }
        }
    }

    impl Unit for Mock {
        fn enter_initialization(&mut self, _: f64, _: Option<f64>) -> Result<(), UnitError> {
            Ok(())
        }
        fn exit_initialization(&mut self) -> Result<(), UnitError> {
            Ok(())
        }
        fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), UnitError> {
            let y = (self.outputs)(&self.u, &self.x);
            for (o, &vr) in out.iter_mut().zip(vrs) {
                *o = if vr >= 100 {
                    y[vr as usize - 100]
                } else {
                    self.u[vr as usize]
                };
            }
            Ok(())
        }
        fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), UnitError> {
            if self.terminated {
                return Err(self.err("fmi2SetReal", f64::NAN, "after termination".into()));
            }
            for (&vr, &v) in vrs.iter().zip(values) {
                match vr {
                    0..100 => self.u[vr as usize] = v,
                    // Parameters: vr 200.. set the initial state.
                    _ => self.x[vr as usize - 200] = v,
                }
            }
            Ok(())
        }
        fn get_integer(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), UnitError> {
            Ok(())
        }
        fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), UnitError> {
            Ok(())
        }
        fn get_boolean(&mut self, _: &[u32], _: &mut [bool]) -> Result<(), UnitError> {
            Ok(())
        }
        fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<(), UnitError> {
            Ok(())
        }
        /// String input vr 300 (start ""), String output vr 400 = `name<input>`.
        fn get_string(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), UnitError> {
            for (o, &vr) in out.iter_mut().zip(vrs) {
                *o = match vr {
                    300 => self.text.clone(),
                    _ => format!("{}<{}>", self.name, self.text),
                };
            }
            Ok(())
        }
        fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), UnitError> {
            if let Some((_, v)) = vrs.iter().zip(values).find(|(vr, _)| **vr == 300) {
                self.text = v.to_string();
            }
            Ok(())
        }
        fn do_step(&mut self, t: f64, h: f64) -> Result<Stepped, UnitError> {
            if self.terminated {
                return Err(self.err("fmi2DoStep", t, "after termination".into()));
            }
            self.log
                .borrow_mut()
                .push((self.name.clone(), "fmi2DoStep", t, h, self.u.clone()));
            let r = (self.step)(t, h, &self.u, &mut self.x);
            self.terminated = matches!(r, Ok(Stepped::Terminated { .. }));
            r.map_err(|m| self.err("fmi2DoStep", t, m))
        }
        fn terminate(&mut self) -> Result<(), UnitError> {
            Ok(())
        }
    }

    fn port(name: &str, vr: u32) -> Port {
        Port {
            name: name.into(),
            vr,
            ty: VarType::Real,
            unit: None,
        }
    }

    /// A component spec: name, rate, input count, output count, dependencies per output,
    /// state size, outputs and step closures.
    struct Spec {
        name: &'static str,
        rate: Rate,
        inputs: usize,
        deps: Vec<Option<Vec<usize>>>,
        x0: Vec<f64>,
        outputs: Outputs,
        step: Step,
    }

    type Link = ((usize, usize), (usize, usize));

    fn build(specs: Vec<Spec>, links: &[Link], log: &Log) -> (System, Vec<Box<dyn Unit>>) {
        let mut comps = Vec::new();
        let mut units: Vec<Box<dyn Unit>> = Vec::new();
        for s in specs {
            comps.push(Component {
                name: s.name.into(),
                rate: s.rate,
                inputs: (0..s.inputs)
                    .map(|i| port(&format!("u{i}"), i as u32))
                    .collect(),
                outputs: (0..s.deps.len())
                    .map(|i| port(&format!("y{i}"), 100 + i as u32))
                    .collect(),
                output_dependencies: s.deps,
                parameters: vec![],
                clocks: vec![],
            });
            units.push(Box::new(Mock {
                name: s.name.into(),
                terminated: false,
                text: String::new(),
                u: vec![0.0; s.inputs],
                x: s.x0,
                outputs: s.outputs,
                step: s.step,
                log: log.clone(),
            }));
        }
        let sys = System {
            name: "mock".into(),
            components: comps,
            connections: links
                .iter()
                .map(|&(from, to)| Connection { from, to })
                .collect(),
            start_time: Rational::integer(0),
            stop_time: None,
        };
        (sys, units)
    }

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    /// Output y0 = state x0; each step sets x0 to the step's end time (no feedthrough).
    fn clock(name: &'static str, rate: Rate) -> Spec {
        Spec {
            name,
            rate,
            inputs: 1,
            deps: vec![Some(vec![])],
            x0: vec![0.0],
            outputs: Box::new(|_, x| vec![x[0]]),
            step: Box::new(|t, h, _, x| {
                x[0] = t + h;
                Ok(Stepped::Done)
            }),
        }
    }

    fn run_mem(
        sys: &System,
        units: &mut [Box<dyn Unit>],
        out: Rational,
        stop: Rational,
        alg: Algorithm,
    ) -> Result<MemoryRecorder, Box<(RunError, MemoryRecorder)>> {
        let sched = Schedule::new(sys, out, stop, alg).unwrap();
        let signals = select_signals(sys, &[]).unwrap();
        let mut rec = MemoryRecorder::default();
        let mut runner = Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &signals);
        match runner.run(units, &mut rec, RunOptions::default()) {
            Ok(_) => Ok(rec),
            Err(e) => Err(Box::new((e, rec))),
        }
    }

    #[test]
    fn two_unit_chain_matches_the_discrete_solution() {
        // a: y = time of its last communication point; b: x += h * u (forward Euler).
        let log = Log::default();
        let integ = Spec {
            name: "b",
            rate: Rate::Periodic(r(1, 10)),
            inputs: 1,
            deps: vec![Some(vec![])],
            x0: vec![0.0],
            outputs: Box::new(|_, x| vec![x[0]]),
            step: Box::new(|_, h, u, x| {
                x[0] += h * u[0];
                Ok(Stepped::Done)
            }),
        };
        let (sys, mut units) = build(
            vec![clock("a", Rate::Periodic(r(1, 10))), integ],
            &[((0, 0), (1, 0))],
            &log,
        );
        let rec = run_mem(
            &sys,
            &mut units,
            r(1, 10),
            Rational::integer(2),
            Algorithm::SampleHold,
        )
        .unwrap();
        assert!(rec.finished);
        assert_eq!(rec.time.len(), 21);
        let b = rec.column("b.y0").unwrap();
        for (n, &y) in b.iter().enumerate() {
            // x_n = h^2 n (n - 1) / 2
            let exact = 0.01 * (n * n.saturating_sub(1)) as f64 / 2.0;
            assert!((y - exact).abs() < 1e-12, "n = {n}: {y} vs {exact}");
        }
        assert_eq!(rec.time[3].to_bits(), 0.3f64.to_bits());
    }

    #[test]
    fn slow_unit_samples_the_fast_one_at_exact_multiples_of_1_120() {
        let log = Log::default();
        // fast: y0 = number of steps taken (exact), at 1/2000 s.
        let fast = Spec {
            name: "fast",
            rate: Rate::Periodic(r(1, 2000)),
            inputs: 1,
            deps: vec![Some(vec![])],
            x0: vec![0.0],
            outputs: Box::new(|_, x| vec![x[0]]),
            step: Box::new(|_, _, _, x| {
                x[0] += 1.0;
                Ok(Stepped::Done)
            }),
        };
        let (sys, mut units) = build(
            vec![fast, clock("slow", Rate::Periodic(r(1, 120)))],
            &[((0, 0), (1, 0)), ((1, 0), (0, 0))],
            &log,
        );
        run_mem(
            &sys,
            &mut units,
            r(1, 120),
            Rational::integer(1),
            Algorithm::SampleHold,
        )
        .unwrap();
        let log = log.borrow();
        let slow: Vec<_> = log.iter().filter(|e| e.0 == "slow").collect();
        assert_eq!(slow.len(), 120);
        for (k, (_, _, t, h, u)) in slow.iter().enumerate() {
            assert_eq!(t.to_bits(), (k as f64 / 120.0).to_bits(), "k = {k}");
            assert_eq!(h.to_bits(), (1.0f64 / 120.0).to_bits());
            // The fast unit's output held from its last point at or before k/120.
            assert_eq!(u[0], (50 * k / 3) as f64, "k = {k}");
        }
        let fast_steps = log.iter().filter(|e| e.0 == "fast").count();
        assert_eq!(fast_steps, 2000);
    }

    /// a: y = time (no feedthrough); b: y = 2 u (declared feedthrough).
    fn feedthrough_pair(log: &Log) -> (System, Vec<Box<dyn Unit>>) {
        let double = Spec {
            name: "b",
            rate: Rate::Periodic(r(1, 10)),
            inputs: 1,
            deps: vec![Some(vec![0])],
            x0: vec![],
            outputs: Box::new(|u, _| vec![2.0 * u[0]]),
            step: Box::new(|_, _, _, _| Ok(Stepped::Done)),
        };
        let mut a = clock("a", Rate::Periodic(r(1, 10)));
        a.x0 = vec![5.0];
        a.step = Box::new(|t, h, _, x| {
            x[0] = 5.0 + t + h;
            Ok(Stepped::Done)
        });
        // Listed b first so the file order is not the visit order.
        build(vec![double, a], &[((1, 0), (0, 0))], log)
    }

    #[test]
    fn jacobi_lags_sample_hold_by_exactly_one_step() {
        let log = Log::default();
        let (sys, mut units) = feedthrough_pair(&log);
        let sh = run_mem(
            &sys,
            &mut units,
            r(1, 10),
            Rational::integer(1),
            Algorithm::SampleHold,
        )
        .unwrap();
        let (sys, mut units) = feedthrough_pair(&log);
        let ja = run_mem(
            &sys,
            &mut units,
            r(1, 10),
            Rational::integer(1),
            Algorithm::Jacobi,
        )
        .unwrap();
        let (s, j) = (sh.column("b.y0").unwrap(), ja.column("b.y0").unwrap());
        let a = sh.column("a.y0").unwrap();
        assert_eq!(a, ja.column("a.y0").unwrap());
        // Initialisation propagated a's start value through b in both.
        assert_eq!((s[0], j[0]), (10.0, 10.0));
        for n in 0..s.len() {
            assert_eq!(
                s[n],
                2.0 * a[n],
                "sample-hold resolves b within the instant"
            );
        }
        for n in 1..s.len() {
            assert_eq!(j[n], s[n - 1], "jacobi: one step of delay at n = {n}");
        }
    }

    #[test]
    fn failure_in_the_step_from_0_3_keeps_the_rows_through_0_3() {
        let log = Log::default();
        let mut a = clock("a", Rate::Periodic(r(1, 10)));
        a.step = Box::new(|t, h, _, x| {
            if t >= 0.3 - 1e-12 {
                return Err("diverged".into());
            }
            x[0] = t + h;
            Ok(Stepped::Done)
        });
        let (sys, mut units) = build(vec![a], &[], &log);
        let (e, rec) = *run_mem(
            &sys,
            &mut units,
            r(1, 10),
            Rational::integer(1),
            Algorithm::SampleHold,
        )
        .unwrap_err();
        assert!(rec.finished);
        // The row at 0.3 was complete before the step from 0.3 failed.
        assert_eq!(rec.time, vec![0.0, 0.1, 0.2, 0.3]);
        let RunError::Unit(u) = &e else { panic!("{e}") };
        assert_eq!(
            (u.component.as_str(), u.function, u.time),
            ("a", "fmi2DoStep", 0.3)
        );
        assert!(e.to_string().contains("diverged"), "{e}");

        // The same to a CSV file: header and four complete rows on disk.
        let (sys, mut units) = build(
            vec![{
                let mut a = clock("a", Rate::Periodic(r(1, 10)));
                a.step = Box::new(|t, h, _, x| {
                    if t >= 0.3 - 1e-12 {
                        return Err("diverged".into());
                    }
                    x[0] = t + h;
                    Ok(Stepped::Done)
                });
                a
            }],
            &[],
            &log,
        );
        let dir = std::env::temp_dir().join(format!("mrsim-runner-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("fail.csv");
        let sched =
            Schedule::new(&sys, r(1, 10), Rational::integer(1), Algorithm::SampleHold).unwrap();
        let signals = select_signals(&sys, &[]).unwrap();
        let mut csv = CsvRecorder::create(&path).unwrap();
        let res = Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &signals).run(
            &mut units,
            &mut csv,
            RunOptions::default(),
        );
        assert!(res.is_err());
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "time,a.y0\n0,0\n0.1,0.1\n0.2,0.2\n0.3,0.30000000000000004\n"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn continuous_units_step_between_the_events_they_take_part_in() {
        let log = Log::default();
        // plant (continuous) <-> ctrl (1/2000 s); lonely (continuous), recorded every 1/1000 s.
        let plant = Spec {
            name: "plant",
            rate: Rate::Continuous,
            inputs: 1,
            deps: vec![Some(vec![])],
            x0: vec![0.0],
            outputs: Box::new(|_, x| vec![x[0]]),
            step: Box::new(|_, h, u, x| {
                x[0] += h * u[0];
                Ok(Stepped::Done)
            }),
        };
        let (sys, mut units) = build(
            vec![
                plant,
                clock("ctrl", Rate::Periodic(r(1, 2000))),
                clock("lonely", Rate::Continuous),
            ],
            &[((0, 0), (1, 0)), ((1, 0), (0, 0))],
            &log,
        );
        let rec = run_mem(
            &sys,
            &mut units,
            r(1, 1000),
            r(1, 100),
            Algorithm::SampleHold,
        )
        .unwrap();
        assert_eq!(rec.time.len(), 11);
        let log = log.borrow();
        let hs =
            |name: &str| -> Vec<f64> { log.iter().filter(|e| e.0 == name).map(|e| e.3).collect() };
        assert_eq!(hs("plant"), vec![0.0005; 20]);
        assert_eq!(hs("lonely"), vec![0.001; 10]);
        // lonely's output on the grid is the end of its last step: exactly the grid time.
        let lonely = rec.column("lonely.y0").unwrap();
        assert_eq!(lonely[4].to_bits(), (0.003f64 + 0.001).to_bits());
    }

    /// a (1/10 s) asks to terminate in its step from 0.5 s and reports `last` as its
    /// fmi2LastSuccessfulTime; b (continuous, fed by a) integrates a's output; c (1/4 s) has a
    /// grid of its own.
    fn terminating(last: Option<f64>, log: &Log) -> (System, Vec<Box<dyn Unit>>) {
        let mut a = clock("a", Rate::Periodic(r(1, 10)));
        a.step = Box::new(move |t, h, _, x| {
            x[0] = t + h;
            Ok(if t >= 0.5 - 1e-12 {
                Stepped::Terminated {
                    last_successful_time: last,
                    request: Request::Fmi2Discard,
                }
            } else {
                Stepped::Done
            })
        });
        let b = Spec {
            name: "b",
            rate: Rate::Continuous,
            inputs: 1,
            deps: vec![Some(vec![])],
            x0: vec![0.0],
            outputs: Box::new(|_, x| vec![x[0]]),
            step: Box::new(|_, h, u, x| {
                x[0] += h * u[0];
                Ok(Stepped::Done)
            }),
        };
        build(
            vec![a, b, clock("c", Rate::Periodic(r(1, 4)))],
            &[((0, 0), (1, 0))],
            log,
        )
    }

    #[test]
    fn an_fmu_that_terminates_after_completing_its_step_ends_the_run_at_the_step_end() {
        for alg in [Algorithm::SampleHold, Algorithm::Jacobi] {
            let log = Log::default();
            let (sys, mut units) = terminating(Some(0.6), &log);
            let sched = Schedule::new(&sys, r(1, 10), Rational::integer(1), alg).unwrap();
            let signals = select_signals(&sys, &[]).unwrap();
            let mut rec = MemoryRecorder::default();
            let stats = Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &signals)
                .run(&mut units, &mut rec, RunOptions::default())
                .unwrap();
            let tenths: Vec<f64> = (0..=6).map(|n| n as f64 / 10.0).collect();
            assert!(rec.finished);
            assert_eq!(
                rec.time, tenths,
                "{alg:?}: every row through the step's end"
            );
            let a = rec.column("a.y0").unwrap();
            assert!(
                a.iter().zip(&tenths).all(|(y, t)| (y - t).abs() < 1e-12),
                "{a:?}"
            );
            // c is held from its last point (0.5 s) at the end.
            assert_eq!(rec.column("c.y0").unwrap()[6], 0.5, "{alg:?}");
            if alg == Algorithm::SampleHold {
                // b (forward Euler of a's output, resolved within each instant) reached 0.6 s.
                let b = rec.column("b.y0").unwrap()[6];
                assert!((b - 0.15).abs() < 1e-12, "{b}");
            }
            let [term] = stats.terminations.as_slice() else {
                panic!("{:?}", stats.terminations)
            };
            assert_eq!(
                (
                    term.component.as_str(),
                    term.step_start,
                    term.step_end,
                    term.end
                ),
                ("a", 0.5, 0.6, 0.6)
            );
            let text = term.to_string();
            for w in [
                "component `a` asked to terminate",
                "fmi2DoStep from t = 0.5 s to 0.6 s",
                "fmi2Terminated = true",
                "fmi2LastSuccessfulTime = 0.6 s",
                "the run ends at t = 0.6 s",
            ] {
                assert!(text.contains(w), "`{w}` missing from: {text}");
            }
            // No step starts at or after the end; a got no call after its request (the mock
            // refuses them).
            assert!(log.borrow().iter().all(|e| e.2 < 0.6 - 1e-12));
            assert_eq!(log.borrow().iter().filter(|e| e.0 == "a").count(), 6);
        }
    }

    #[test]
    fn an_fmu_that_terminates_short_of_its_step_end_ends_the_run_at_the_step_start() {
        for (last, interval, rows) in [
            (Some(0.55), r(1, 10), vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5]),
            (None, r(1, 10), vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5]),
            // 0.5 s is off the output grid: the end gets a row, as a stop time does.
            (None, r(1, 5), vec![0.0, 0.2, 0.4, 0.5]),
            (Some(0.6), r(1, 5), vec![0.0, 0.2, 0.4, 0.6]),
        ] {
            let log = Log::default();
            let (sys, mut units) = terminating(last, &log);
            let sched =
                Schedule::new(&sys, interval, Rational::integer(1), Algorithm::SampleHold).unwrap();
            let mut rec = MemoryRecorder::default();
            let stats = Runner::new(
                Arc::new(sys.clone()),
                Arc::new(sched.clone()),
                &select_signals(&sys, &[]).unwrap(),
            )
            .run(&mut units, &mut rec, RunOptions::default())
            .unwrap();
            assert_eq!(rec.time, rows, "last = {last:?}, interval {interval}");
            let end = *rows.last().unwrap();
            assert_eq!(stats.terminations[0].end, end);
            let text = stats.terminations[0].to_string();
            assert!(
                text.ends_with(&format!("the run ends at t = {end} s")),
                "{text}"
            );
            if end == 0.5 {
                assert!(
                    text.contains("last complete instant is t = 0.5 s"),
                    "{text}"
                );
            }
        }
    }

    #[test]
    fn termination_lines_name_the_fmi_call_that_asked() {
        let t = |request, last| Termination {
            component: "c".into(),
            step_start: 8.8,
            step_end: 9.0,
            last_successful_time: last,
            end: if last.is_some() { 9.0 } else { 8.8 },
            request,
        };
        assert_eq!(
            t(Request::Fmi3DoStep, Some(9.0)).to_string(),
            "component `c` asked to terminate the simulation: fmi3DoStep from t = 8.8 s to 9 s \
             returned terminateSimulation = true (lastSuccessfulTime = 9 s); the run ends at \
             t = 9 s"
        );
        assert_eq!(
            t(Request::Fmi3UpdateDiscreteStates, None).to_string(),
            "component `c` asked to terminate the simulation: fmi3UpdateDiscreteStates at t = \
             8.8 s returned terminateSimulation = true; the run ends at t = 8.8 s"
        );
        assert!(
            t(Request::Fmi2Discard, Some(9.0))
                .to_string()
                .contains("fmi2DoStep from t = 8.8 s to 9 s returned fmi2Discard")
        );
    }

    #[test]
    fn completed_step_allows_round_off_only() {
        assert!(completed_step(Some(9.0), 9.0, 0.2));
        assert!(completed_step(Some(9.0 - 1e-15), 9.0, 0.2));
        assert!(completed_step(Some(9.1), 9.0, 0.2));
        assert!(!completed_step(Some(8.99), 9.0, 0.2));
        assert!(!completed_step(None, 9.0, 0.2));
    }

    #[test]
    fn strings_flow_through_connections_within_the_instant_and_are_recorded() {
        // a and b at 1/10 s, each with String input `s` and String output `t` = name<s> (direct
        // feedthrough); a.t -> b.s, and a.s unconnected (its start value, "").
        let log = Log::default();
        let (mut sys, mut units) = build(
            vec![
                clock("a", Rate::Periodic(r(1, 10))),
                clock("b", Rate::Periodic(r(1, 10))),
            ],
            &[],
            &log,
        );
        let text = |name: &str, vr| Port {
            ty: VarType::String,
            ..port(name, vr)
        };
        for c in &mut sys.components {
            c.inputs.push(text("s", 300));
            c.outputs.push(text("t", 400));
            c.output_dependencies.push(Some(vec![1]));
        }
        sys.components[1].parameters = vec![(text("s", 300), Value::String("set".into()))];
        sys.connections.push(Connection {
            from: (0, 1),
            to: (1, 1),
        });
        let sched = Schedule::new(&sys, r(1, 10), r(2, 10), Algorithm::SampleHold).unwrap();
        let names = ["b.t", "a.y0", "b.s", "a.s", "a.t"].map(String::from);
        let signals = select_signals(&sys, &names).unwrap();
        let mut rec = MemoryRecorder::default();
        Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &signals)
            .run(&mut units, &mut rec, RunOptions::default())
            .unwrap();
        assert_eq!(rec.time, [0.0, 0.1, 0.2]);
        assert_eq!(rec.text_column("a.t").unwrap(), ["a<>"; 3]);
        assert_eq!(rec.text_column("b.s").unwrap(), ["a<>"; 3]);
        assert_eq!(
            rec.text_column("b.t").unwrap(),
            ["b<a<>>"; 3],
            "resolved in the instant"
        );
        assert_eq!(rec.text_column("a.s").unwrap(), [""; 3]);
        assert_eq!(rec.column("a.y0").unwrap()[0], 0.0);
        assert!(rec.column("b.t").unwrap().iter().all(|v| v.is_nan()));
        // Without names, strings are left out.
        assert!(
            select_signals(&sys, &[])
                .unwrap()
                .iter()
                .all(|s| s.ty != VarType::String)
        );
    }

    #[test]
    fn parameters_are_set_before_initialisation_and_inputs_recordable() {
        let log = Log::default();
        let (mut sys, mut units) = build(vec![clock("a", Rate::Periodic(r(1, 10)))], &[], &log);
        sys.components[0].parameters = vec![(port("x0", 200), Value::Real(7.0))];
        let sched = Schedule::new(&sys, r(1, 10), r(1, 10), Algorithm::SampleHold).unwrap();
        let signals = select_signals(&sys, &["a.y0".into(), "a.u0".into()]).unwrap();
        let mut rec = MemoryRecorder::default();
        let stats = Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &signals)
            .run(&mut units, &mut rec, RunOptions::default())
            .unwrap();
        assert_eq!(rec.column("a.y0").unwrap(), [7.0, 0.1]);
        assert_eq!(rec.column("a.u0").unwrap(), [0.0, 0.0]);
        assert_eq!(
            stats,
            RunStats {
                events: 2,
                steps: 1,
                samples: 2,
                terminations: vec![],
            }
        );
    }

    #[test]
    fn realtime_paces_and_progress_reports() {
        let log = Log::default();
        let (sys, mut units) = build(vec![clock("a", Rate::Periodic(r(1, 100)))], &[], &log);
        let sched = Schedule::new(&sys, r(1, 100), r(1, 20), Algorithm::SampleHold).unwrap();
        let mut seen = Vec::new();
        let mut progress = |t: f64, f: f64| seen.push((t, f));
        let t0 = Instant::now();
        Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &[])
            .run(
                &mut units,
                &mut MemoryRecorder::default(),
                RunOptions {
                    realtime: true,
                    progress: Some(&mut progress),
                    interrupt: None,
                },
            )
            .unwrap();
        assert!(t0.elapsed() >= Duration::from_millis(45));
        assert_eq!(seen.len(), 6);
        assert_eq!(seen.last(), Some(&(0.05, 1.0)));
    }

    #[test]
    fn runs_are_deterministic() {
        let go = || {
            let log = Log::default();
            let (sys, mut units) = feedthrough_pair(&log);
            run_mem(
                &sys,
                &mut units,
                r(1, 30),
                Rational::integer(3),
                Algorithm::SampleHold,
            )
            .unwrap()
        };
        assert_eq!(go(), go());
    }

    #[test]
    fn a_run_in_pieces_makes_the_same_calls_and_rows_as_one_run() {
        // Continuous and periodic units, an output grid of its own: pauses at event ticks,
        // between them, before the start and past the stop.
        let specs = |log: &Log| {
            let mut cont = clock("c", Rate::Continuous);
            cont.inputs = 1;
            cont.deps = vec![Some(vec![0])];
            cont.outputs = Box::new(|u, x| vec![u[0] + x[0]]);
            cont.step = Box::new(|_, h, u, x| {
                x[0] += h * u[0];
                Ok(Stepped::Done)
            });
            build(
                vec![clock("a", Rate::Periodic(r(1, 7))), cont],
                &[((0, 0), (1, 0))],
                log,
            )
        };
        let (whole_log, piece_log) = (Log::default(), Log::default());
        let (sys, mut units) = specs(&whole_log);
        let whole = run_mem(&sys, &mut units, r(1, 5), r(2, 1), Algorithm::SampleHold).unwrap();

        let (sys, mut units) = specs(&piece_log);
        let sched = Schedule::new(&sys, r(1, 5), r(2, 1), Algorithm::SampleHold).unwrap();
        let signals = select_signals(&sys, &[]).unwrap();
        let mut runner = Runner::new(Arc::new(sys.clone()), Arc::new(sched.clone()), &signals);
        let mut rec = MemoryRecorder::default();
        let mut options = RunOptions::default();
        runner.start(&mut units, &mut rec, &mut options).unwrap();
        assert_eq!(runner.tick(), 0);
        let mut last = 0;
        for until in [0, 3, 5, 5, 17, 20, 21, 34, 60, 69, u64::MAX - 1] {
            let done = runner
                .advance(&mut units, &mut rec, until, &mut options)
                .unwrap();
            // The last instant at or before `until` (the tick is 1/35 s; events at multiples
            // of 5 (a) and 7 (output grid)).
            let expect = (0..=until.min(sched.stop_ticks))
                .rev()
                .find(|k| k % 5 == 0 || k % 7 == 0 || *k == sched.stop_ticks)
                .unwrap();
            assert_eq!(runner.tick(), expect, "until {until}");
            assert!(runner.tick() >= last);
            last = runner.tick();
            assert_eq!(done, expect == sched.stop_ticks, "until {until}");
        }
        assert!(runner.is_done());
        rec.finish().unwrap();
        assert_eq!(rec, whole);
        assert_eq!(*piece_log.borrow(), *whole_log.borrow());
    }

    #[test]
    fn inputs_set_between_steps_hold_from_that_instant_and_are_recorded() {
        let log = Log::default();
        let mut integ = clock("b", Rate::Periodic(r(1, 10)));
        integ.inputs = 1;
        integ.step = Box::new(|_, h, u, x| {
            x[0] += h * u[0];
            Ok(Stepped::Done)
        });
        let (sys, mut units) = build(vec![integ], &[], &log);
        let sched = Schedule::new(&sys, r(1, 10), r(1, 1), Algorithm::SampleHold).unwrap();
        let signals = select_signals(&sys, &["b.*".into(), "b.u0".into()]).unwrap();
        let mut runner = Runner::new(Arc::new(sys), Arc::new(sched), &signals);
        let mut rec = MemoryRecorder::default();
        let mut options = RunOptions::default();
        runner.start(&mut units, &mut rec, &mut options).unwrap();
        runner
            .advance(&mut units, &mut rec, 4, &mut options)
            .unwrap();
        runner
            .set_input(&mut units, 0, 0, &Value::Real(2.0))
            .unwrap();
        assert_eq!(runner.output(&mut units, 0, 0).unwrap(), Value::Real(0.0));
        runner
            .advance(&mut units, &mut rec, 6, &mut options)
            .unwrap();
        // Steps from 0.4 and 0.5 with u = 2: x(0.6) = 2 * 0.2.
        let Value::Real(x) = runner.output(&mut units, 0, 0).unwrap() else {
            panic!("a Real output")
        };
        assert!((x - 0.4).abs() < 1e-12, "{x}");
        runner.terminate(&mut units).unwrap();
        assert!(runner.is_done());
        rec.finish().unwrap();
        assert_eq!(rec.time.len(), 7);
        assert_eq!(
            rec.column("b.u0").unwrap(),
            [0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 2.0]
        );
    }
}
