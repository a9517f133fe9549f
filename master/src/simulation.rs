//! [`Simulation`]: mrsim's one front door. The CLI, [`crate::simulate::simulate`], the
//! benchmarks and the tests all go through it (docs/mrsim.md, "Embedding mrsim in a Rust
//! program").
//!
//! A simulation is built from a system file (`.ssd`, `.ssp`, `.fmu`; loaded with its units
//! made in this process or, with [`SimulationBuilder::isolate`], one process each) or from a
//! [`System`] and units you made yourself. It holds the defaults the CLI documents (stop: the
//! file's, else [`DEFAULT_STOP`] s; output interval: the shortest period, else
//! (stop - start)/[`DEFAULT_POINTS`]), records into any [`Recorder`] (memory by default), and
//! runs to the end ([`Simulation::run`]) or in pieces ([`Simulation::step_until`]), reading
//! outputs and setting unconnected inputs by `component.variable` in between. Dropping it, or
//! [`Simulation::stop`], ends the run cleanly: units terminated, recorder finished.

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::sync::Arc;

use crate::archive::Limits;
use crate::fmu::Interface;
use crate::isolate::Isolated;
use crate::load::{
    self, ComponentInfo, InProcess, InterfaceChoice, LoadError, Loaded, ParamOverride, UnitFactory,
    Validated,
};
use crate::rational::Rational;
use crate::recorder::{MemoryRecorder, RecordError, Recorder, Signal, select_signals};
use crate::runner::{RunError, RunOptions, RunStats, Runner};
use crate::schedule::{Algorithm, Schedule, ScheduleError};
use crate::system::{Port, Rate, System, Value, VarType};
use crate::unit::Unit;

/// Stop time when neither the file nor the caller gives one, s (as FMPy).
pub const DEFAULT_STOP: i64 = 1;
/// Output points when nothing is periodic and no output interval is given.
pub const DEFAULT_POINTS: i64 = 500;

/// A parameter text that is not `component.variable=value`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("--param `{}`: {message}", crate::text::shorten(text))]
pub struct ParamTextError {
    /// The text given.
    pub text: String,
    /// What is wrong.
    pub message: String,
}

impl FromStr for ParamOverride {
    type Err = ParamTextError;

    fn from_str(text: &str) -> Result<Self, ParamTextError> {
        let bad = |message: &str| ParamTextError {
            text: text.to_string(),
            message: message.to_string(),
        };
        let (target, value) = text
            .split_once('=')
            .ok_or_else(|| bad("expected component.variable=value"))?;
        let target = target.trim();
        let (component, variable) = target
            .split_once('.')
            .ok_or_else(|| bad("expected component.variable=value (no `.` before `=`)"))?;
        if component.is_empty() || variable.is_empty() {
            return Err(bad("empty component or variable name"));
        }
        Ok(Self {
            component: component.to_string(),
            variable: variable.to_string(),
            value: value.to_string(),
        })
    }
}

/// Why a simulation could not be built, run, read or written. Every message names the file
/// (or the system) and, for run errors, the component, FMI function and time.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The file could not be loaded or a unit not made.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// A parameter text that is not `component.variable=value`.
    #[error(transparent)]
    ParamText(#[from] ParamTextError),
    /// An `--interface` text that is not `component=scheduled-execution|co-simulation`.
    #[error("--interface `{}`: {message}", crate::text::shorten(text))]
    InterfaceText {
        /// The text given.
        text: String,
        /// What is wrong.
        message: String,
    },
    /// Interfaces were chosen for a system built without a file (its FMUs are open already).
    #[error("{}: an interface is chosen when the system file is loaded", file.display())]
    InterfacesWithoutFile {
        /// The system.
        file: PathBuf,
    },
    /// Parameters by name were given for a system built without a file.
    #[error("{}: parameters by name need a system file (set `System` parameters directly)", file.display())]
    ParamsWithoutFile {
        /// The system.
        file: PathBuf,
    },
    /// Nothing is periodic and the default (stop - start)/500 does not fit.
    #[error("{}: give an output interval", file.display())]
    NoOutputInterval {
        /// The system file.
        file: PathBuf,
    },
    /// The schedule could not be built (stop before start, algebraic loop, ...).
    #[error("{}: {source}", file.display())]
    Schedule {
        /// The system file.
        file: PathBuf,
        /// Why.
        source: ScheduleError,
    },
    /// A signal pattern matched nothing.
    #[error("{}: {source}", file.display())]
    Signals {
        /// The system file.
        file: PathBuf,
        /// Which pattern.
        source: RecordError,
    },
    /// The recorder could not be made (the results file could not be created).
    #[error(transparent)]
    Recorder(RecordError),
    /// The run failed (a unit call, the recorder, a NaN output).
    #[error("{}: simulation failed: {source}", file.display())]
    Run {
        /// The system file.
        file: PathBuf,
        /// What failed.
        source: RunError,
    },
    /// `component.variable` names no input or output of the system.
    #[error(
        "`{}` is no input or output of a component (names are component.variable)",
        crate::text::shorten(name)
    )]
    UnknownVariable {
        /// The name given.
        name: String,
    },
    /// Only inputs are set by name.
    #[error("`{}` is an output; only inputs are set", crate::text::shorten(name))]
    NotAnInput {
        /// The name given.
        name: String,
    },
    /// The input is fed by a connection, which would overwrite the value at the next instant.
    #[error(
        "input `{}` is connected to `{}`; only unconnected inputs are set",
        crate::text::shorten(name),
        crate::text::shorten(from)
    )]
    Connected {
        /// The input.
        name: String,
        /// The output feeding it.
        from: String,
    },
    /// A value of another type than the variable's.
    #[error(
        "`{}` is a {expected} variable, given a {given} value",
        crate::text::shorten(name)
    )]
    WrongType {
        /// The variable.
        name: String,
        /// Its type.
        expected: VarType,
        /// The value's type.
        given: VarType,
    },
    /// A Real input set to NaN or an infinity (the FMUs would refuse it mid-run).
    #[error(
        "`{}` = {value}: a Real input must be finite",
        crate::text::shorten(name)
    )]
    NotFinite {
        /// The input.
        name: String,
        /// The value given.
        value: f64,
    },
    /// A communication step that is zero or negative.
    #[error("{}: communication step {step} s is not positive", file.display())]
    BadCommunicationStep {
        /// The system file.
        file: PathBuf,
        /// The step given, s.
        step: Rational,
    },
    /// The run has ended (or failed): nothing more is set.
    #[error("{}: the simulation has ended", file.display())]
    Ended {
        /// The system file.
        file: PathBuf,
    },
}

impl Error {
    /// The exit class of the CLI (README, "Exit codes"): 1 when a run failed, 2 for bad input
    /// (a file, a parameter, a name, a value) found before or between steps.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Run { .. } => 1,
            _ => 2,
        }
    }
}

/// The shortest period, else (stop - start)/[`DEFAULT_POINTS`] (`None` on overflow; 1 s when
/// the stop is not after the start, which the schedule then reports).
pub fn default_interval(system: &System, stop: Rational) -> Option<Rational> {
    let zero = Rational::integer(0);
    let shortest = system
        .components
        .iter()
        .filter_map(|c| match c.rate {
            // A Scheduled Execution component: its shortest clock, not their gcd.
            Rate::Periodic(_) if !c.clocks.is_empty() => c.clocks.iter().copied().min(),
            Rate::Periodic(p) if p > zero => Some(p),
            _ => None,
        })
        .min();
    if shortest.is_some() {
        return shortest;
    }
    let span = stop.checked_sub(system.start_time)?;
    if span <= zero {
        return Some(Rational::integer(1));
    }
    span.checked_div(Rational::integer(DEFAULT_POINTS))
}

/// `system` as a single-rate master runs it: every component steps by `step` (periodic FMUs
/// accept any step and tick on their own clocks inside it, fmu-kit's rule), except FMI 3.0
/// components with input clocks, which are activated at their clocks' ticks and keep their
/// rate. With [`Algorithm::Jacobi`] this is libcosim's and FMPy's exchange, with
/// [`Algorithm::SampleHold`] one that resolves feedthrough within an instant (OMSimulator's);
/// docs/compatibility.md compares them.
pub fn single_rate(
    mut system: System,
    components: &[ComponentInfo],
    step: Rational,
    file: &Path,
) -> Result<System, Error> {
    if step <= Rational::integer(0) {
        return Err(Error::BadCommunicationStep {
            file: file.to_path_buf(),
            step,
        });
    }
    for (i, c) in system.components.iter_mut().enumerate() {
        // A system built in memory has no component infos: nothing of it is clocked.
        if components
            .get(i)
            .is_none_or(|info| info.clock_intervals.is_empty())
        {
            c.rate = Rate::Periodic(step);
        }
    }
    Ok(system)
}

/// The stop (given, else the file's, else [`DEFAULT_STOP`]), the output interval (given, else
/// [`default_interval`]) and the schedule of `system`.
pub fn plan(
    system: &System,
    stop: Option<Rational>,
    output_interval: Option<Rational>,
    algorithm: Algorithm,
    file: &Path,
) -> Result<Schedule, Error> {
    let stop = stop
        .or(system.stop_time)
        .unwrap_or(Rational::integer(DEFAULT_STOP));
    let interval = match output_interval {
        Some(i) => i,
        None => default_interval(system, stop).ok_or_else(|| Error::NoOutputInterval {
            file: file.to_path_buf(),
        })?,
    };
    Schedule::new(system, interval, stop, algorithm).map_err(|source| Error::Schedule {
        file: file.to_path_buf(),
        source,
    })
}

enum Source {
    File(PathBuf),
    Loaded(Loaded),
}

/// How to build a [`Simulation`]; every setting has the CLI's default.
pub struct SimulationBuilder {
    source: Source,
    stop: Option<Rational>,
    output_interval: Option<Rational>,
    algorithm: Algorithm,
    communication_step: Option<Rational>,
    signals: Vec<String>,
    record_none: bool,
    params: Vec<String>,
    overrides: Vec<ParamOverride>,
    interface_texts: Vec<String>,
    interfaces: Vec<InterfaceChoice>,
    isolate: bool,
    call_timeout: Option<std::time::Duration>,
    verbose: bool,
    limits: Limits,
}

impl fmt::Debug for SimulationBuilder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SimulationBuilder")
            .field("stop", &self.stop)
            .field("output_interval", &self.output_interval)
            .field("algorithm", &self.algorithm)
            .field("signals", &self.signals)
            .field("params", &self.params)
            .finish_non_exhaustive()
    }
}

/// A system resolved and scheduled without loading any FMU binary (`mrsim validate`, `info`).
#[derive(Debug)]
pub struct Checked {
    /// The resolved system, its components' FMUs and the loader's warnings.
    pub validated: Validated,
    /// The schedule the run would follow.
    pub schedule: Schedule,
}

impl SimulationBuilder {
    fn new(source: Source) -> Self {
        Self {
            source,
            stop: None,
            output_interval: None,
            algorithm: Algorithm::default(),
            communication_step: None,
            signals: Vec::new(),
            record_none: false,
            params: Vec::new(),
            overrides: Vec::new(),
            interface_texts: Vec::new(),
            interfaces: Vec::new(),
            isolate: false,
            call_timeout: None,
            verbose: false,
            limits: Limits::default(),
        }
    }

    /// Stop time, s. Default: the file's, else [`DEFAULT_STOP`].
    pub fn stop(mut self, stop: Rational) -> Self {
        self.stop = Some(stop);
        self
    }

    /// Output interval, s. Default: the shortest period, else (stop - start)/500.
    pub fn output_interval(mut self, interval: Rational) -> Self {
        self.output_interval = Some(interval);
        self
    }

    /// The co-simulation algorithm. Default: sample-and-hold.
    pub fn algorithm(mut self, algorithm: Algorithm) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// Steps every component on one grid of `step`, as a single-rate master (libcosim at its
    /// base step, FMPy's `simulate_ssp`, OMSimulator) does, to reproduce such a master's
    /// results: see [`single_rate`]. Default: each component at its own rate.
    pub fn communication_step(mut self, step: Rational) -> Self {
        self.communication_step = Some(step);
        self
    }

    /// Signals to record: names or globs (`camera.*`). Default (none given): every output.
    pub fn signals<S: Into<String>>(mut self, patterns: impl IntoIterator<Item = S>) -> Self {
        self.signals.extend(patterns.into_iter().map(Into::into));
        self
    }

    /// Records no signal at all (benchmarks: the runner then reads only connected outputs).
    pub fn record_none(mut self) -> Self {
        self.record_none = true;
        self
    }

    /// Sets parameter (or input start) `target` = `component.variable` to `value`, written as
    /// on the command line (`0.5`, `1/125`, `true`); wins over the file's bindings.
    pub fn param(mut self, target: &str, value: &str) -> Self {
        self.params.push(format!("{target}={value}"));
        self
    }

    /// [`Self::param`] from one `component.variable=value` text (`mrsim run --param`).
    pub fn param_text(mut self, text: &str) -> Self {
        self.params.push(text.to_string());
        self
    }

    /// [`Self::param`] already split.
    pub fn param_override(mut self, o: ParamOverride) -> Self {
        self.overrides.push(o);
        self
    }

    /// Runs each FMU instance in a process of its own (`mrsim run --isolate`). The host is
    /// this program, so it must be the `mrsim` binary.
    pub fn isolate(mut self, isolate: bool) -> Self {
        self.isolate = isolate;
        self
    }

    /// Under [`Self::isolate`]: a unit call that does not return within `timeout` kills its
    /// process and fails the run (zero: wait forever). Default:
    /// 60 s. In-process calls cannot be interrupted; the
    /// CLI's watchdog covers them (docs/reliability.md).
    pub fn call_timeout(mut self, timeout: std::time::Duration) -> Self {
        self.call_timeout = Some(timeout);
        self
    }

    /// Prints fmi2OK-level FMU messages and turns the FMUs' debug logging on (in-process).
    pub fn verbose(mut self, verbose: bool) -> Self {
        self.verbose = verbose;
        self
    }

    /// Archive limits for .fmu and .ssp files.
    pub fn limits(mut self, limits: Limits) -> Self {
        self.limits = limits;
        self
    }

    fn file(&self) -> PathBuf {
        match &self.source {
            Source::File(p) => p.clone(),
            Source::Loaded(l) => l.file.clone(),
        }
    }

    /// Runs `component` with the FMI 3.0 interface `interface` (FMI 3.0 §4 Co-Simulation, §5
    /// Scheduled Execution), for an FMU that offers both; `mrsim run --interface`.
    pub fn interface(mut self, component: &str, interface: Interface) -> Self {
        self.interfaces.push(InterfaceChoice {
            component: component.to_string(),
            interface,
        });
        self
    }

    /// [`Self::interface`] from the text `component=scheduled-execution|co-simulation`,
    /// checked when the system is built.
    pub fn interface_text(mut self, text: &str) -> Self {
        self.interface_texts.push(text.to_string());
        self
    }

    fn interfaces(&self) -> Result<Vec<InterfaceChoice>, Error> {
        let mut all = self.interfaces.clone();
        for t in &self.interface_texts {
            all.push(t.parse().map_err(|message| Error::InterfaceText {
                text: t.clone(),
                message,
            })?);
        }
        if !all.is_empty() && matches!(self.source, Source::Loaded(_)) {
            return Err(Error::InterfacesWithoutFile { file: self.file() });
        }
        Ok(all)
    }

    fn overrides(&self) -> Result<Vec<ParamOverride>, Error> {
        let mut all = self.overrides.clone();
        for p in &self.params {
            all.push(p.parse()?);
        }
        if !all.is_empty() && matches!(self.source, Source::Loaded(_)) {
            return Err(Error::ParamsWithoutFile { file: self.file() });
        }
        Ok(all)
    }

    /// Loads and schedules the system, recording into memory.
    pub fn build(self) -> Result<Simulation, Error> {
        self.build_with(MemoryRecorder::default())
    }

    /// Loads and schedules the system, recording into `recorder`.
    pub fn build_with<R: Recorder>(self, recorder: R) -> Result<Simulation<R>, Error> {
        self.build_with_recorder(|_, _| Ok(recorder))
    }

    /// Loads and schedules the system, then makes the recorder with `make` (given the
    /// system and its schedule), so that nothing (no results file) is created when loading
    /// fails.
    pub fn build_with_recorder<R: Recorder>(
        self,
        make: impl FnOnce(&System, &Schedule) -> Result<R, RecordError>,
    ) -> Result<Simulation<R>, Error> {
        let overrides = self.overrides()?;
        let interfaces = self.interfaces()?;
        let file = self.file();
        let loaded = match self.source {
            Source::File(ref path) => {
                let factory: Box<dyn UnitFactory> = if self.isolate {
                    let isolated = Isolated::new()?;
                    Box::new(match self.call_timeout {
                        Some(t) => isolated.call_timeout((!t.is_zero()).then_some(t)),
                        None => isolated,
                    })
                } else {
                    Box::new(InProcess {
                        verbose: self.verbose,
                    })
                };
                load::load_with(
                    path,
                    &overrides,
                    &interfaces,
                    &self.limits,
                    factory.as_ref(),
                )?
            }
            Source::Loaded(loaded) => loaded,
        };
        let mut loaded = loaded;
        if let Some(step) = self.communication_step {
            loaded.system = single_rate(loaded.system, &loaded.components, step, &file)?;
        }
        let schedule = plan(
            &loaded.system,
            self.stop,
            self.output_interval,
            self.algorithm,
            &file,
        )?;
        let signals = if self.record_none {
            Vec::new()
        } else {
            select_signals(&loaded.system, &self.signals).map_err(|source| Error::Signals {
                file: file.clone(),
                source,
            })?
        };
        let note = if self.signals.is_empty() && !self.record_none {
            crate::recorder::strings_left_out(&loaded.system)
                .map(|n| format!("{}: {n}", file.display()))
        } else {
            None
        };
        let recorder = make(&loaded.system, &schedule).map_err(Error::Recorder)?;
        let mut warnings = loaded.warnings;
        let schedule_warnings = schedule.warnings.iter();
        warnings.extend(schedule_warnings.map(|w| format!("{}: {w}", file.display())));
        let runner = Runner::new(Arc::new(loaded.system), Arc::new(schedule), &signals);
        Ok(Simulation {
            runner,
            units: loaded.units,
            recorder: Some(recorder),
            recording: false,
            ended: false,
            file,
            components: loaded.components,
            warnings,
            note,
        })
    }

    /// Resolves and schedules the system without loading any FMU binary (their presence is
    /// checked): what `mrsim validate` and `mrsim info` show.
    pub fn check(self) -> Result<Checked, Error> {
        let overrides = self.overrides()?;
        let interfaces = self.interfaces()?;
        let file = self.file();
        let validated = match self.source {
            Source::File(ref path) => load::validate_choosing(path, &overrides, &interfaces)?,
            Source::Loaded(loaded) => Validated {
                system: loaded.system,
                components: loaded.components,
                warnings: loaded.warnings,
                file: loaded.file,
            },
        };
        let mut validated = validated;
        if let Some(step) = self.communication_step {
            validated.system = single_rate(validated.system, &validated.components, step, &file)?;
        }
        let schedule = plan(
            &validated.system,
            self.stop,
            self.output_interval,
            self.algorithm,
            &file,
        )?;
        Ok(Checked {
            validated,
            schedule,
        })
    }
}

/// A system with its units, schedule and recorder: run to the end, or step, read and set in
/// between. See the module documentation.
pub struct Simulation<R: Recorder = MemoryRecorder> {
    runner: Runner,
    units: Vec<Box<dyn Unit>>,
    /// `None` only after [`Simulation::into_recorder`].
    recorder: Option<R>,
    /// Started and not yet finished.
    recording: bool,
    /// Ended: at the stop, by `stop`, or after an error; nothing more is stepped or set.
    ended: bool,
    file: PathBuf,
    components: Vec<ComponentInfo>,
    warnings: Vec<String>,
    note: Option<String>,
}

impl Simulation {
    /// Loads `path` (.ssd, .ssp or .fmu) with every default, recording into memory.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, Error> {
        Self::builder(path).build()
    }

    /// A builder for `path` (.ssd, .ssp or .fmu).
    pub fn builder(path: impl AsRef<Path>) -> SimulationBuilder {
        SimulationBuilder::new(Source::File(path.as_ref().to_path_buf()))
    }

    /// A builder for a system you resolved yourself and its units (one per component, same
    /// order). Error messages name it `system `name``.
    pub fn from_system(system: System, units: Vec<Box<dyn Unit>>) -> SimulationBuilder {
        let file = PathBuf::from(format!("system `{}`", system.name));
        Self::from_loaded(Loaded {
            units,
            system,
            components: Vec::new(),
            warnings: Vec::new(),
            file,
        })
    }

    /// A builder for a system already loaded with [`load::load_with`].
    pub fn from_loaded(loaded: Loaded) -> SimulationBuilder {
        SimulationBuilder::new(Source::Loaded(loaded))
    }
}

impl<R: Recorder> Simulation<R> {
    /// The system.
    pub fn system(&self) -> &System {
        self.runner.system()
    }

    /// The schedule (tick, grids, visit order).
    pub fn schedule(&self) -> &Schedule {
        self.runner.schedule()
    }

    /// The recorded signals.
    pub fn signals(&self) -> &[Signal] {
        self.runner.signals()
    }

    /// Per component: its FMU and where its rate came from (empty for [`Simulation::from_system`]).
    pub fn components(&self) -> &[ComponentInfo] {
        &self.components
    }

    /// The system file (or `system `name``).
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// Warnings of the loader and of the schedule (the latter naming the file), one sentence
    /// each.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// When every output is recorded: the String outputs a default recording leaves out.
    pub fn note(&self) -> Option<&str> {
        self.note.as_deref()
    }

    /// What the run did so far (events, steps, rows, FMUs that asked to end it).
    pub fn stats(&self) -> &RunStats {
        self.runner.stats()
    }

    /// The recorder.
    pub fn recorder(&self) -> &R {
        self.recorder
            .as_ref()
            .expect("the recorder is only taken by into_recorder")
    }

    /// Ends the run ([`Self::stop`]) and hands back the recorder.
    pub fn into_recorder(mut self) -> Result<R, Error> {
        let stopped = self.stop();
        let recorder = self
            .recorder
            .take()
            .expect("the recorder is only taken here");
        stopped.map(|_| recorder)
    }

    /// The current simulation time, s: the last instant done (its outputs exchanged and its
    /// row recorded, its steps not taken yet); the start time before the run starts.
    pub fn time(&self) -> f64 {
        self.schedule().time(self.runner.tick())
    }

    /// The current instant in ticks of [`Schedule::tick`] after the start.
    pub fn tick(&self) -> u64 {
        self.runner.tick()
    }

    /// Whether the run has ended (at the stop, when an FMU asked to, by [`Self::stop`], or
    /// after an error).
    pub fn is_ended(&self) -> bool {
        self.ended
    }

    fn run_error(&self, source: RunError) -> Error {
        Error::Run {
            file: self.file.clone(),
            source,
        }
    }

    /// Finishes the recorder once; `result` is the run's, whose error wins.
    fn finish(&mut self, result: Result<(), RunError>) -> Result<(), Error> {
        self.ended = true;
        let finished = if self.recording {
            self.recording = false;
            self.recorder.as_mut().map_or(Ok(()), Recorder::finish)
        } else {
            Ok(())
        };
        result
            .and(finished.map_err(RunError::from))
            .map_err(|e| self.run_error(e))
    }

    fn start(&mut self, options: &mut RunOptions<'_>) -> Result<(), Error> {
        if self.ended || self.runner.is_started() {
            return Ok(());
        }
        let Some(recorder) = self.recorder.as_mut() else {
            return Ok(());
        };
        self.recording = true;
        let r = self.runner.start(&mut self.units, recorder, options);
        if r.is_err() {
            return self.finish(r);
        }
        Ok(())
    }

    /// Advances through every instant up to and including `t` (s, exact) and stops at the
    /// last of them, its outputs exchanged and row recorded, its steps not yet taken: outputs
    /// read now are those at [`Self::time`], inputs set now hold from its steps on. Resumable;
    /// returns true once the run has reached its end (the recorder is then finished).
    pub fn step_until(&mut self, t: Rational) -> Result<bool, Error> {
        self.advance(t, &mut RunOptions::default())
    }

    fn advance(&mut self, t: Rational, options: &mut RunOptions<'_>) -> Result<bool, Error> {
        self.start(options)?;
        if !self.runner.is_running() {
            return Ok(self.ended);
        }
        let until = self.ticks_until(t);
        let Some(recorder) = self.recorder.as_mut() else {
            return Ok(false);
        };
        match self
            .runner
            .advance(&mut self.units, recorder, until, options)
        {
            Ok(true) => self.finish(Ok(())).map(|()| true),
            Ok(false) => Ok(false),
            Err(e) => self.finish(Err(e)).map(|()| false),
        }
    }

    /// `t` as the last tick at or before it (0 before the start, `u64::MAX` past any tick).
    fn ticks_until(&self, t: Rational) -> u64 {
        let s = self.schedule();
        match t.checked_sub(s.start).and_then(|d| d.checked_div(s.tick)) {
            Some(q) if q.num() < 0 => 0,
            Some(q) => u64::try_from(q.num().div_euclid(q.den())).unwrap_or(u64::MAX),
            None if t > s.start => u64::MAX,
            None => 0,
        }
    }

    /// Runs to the end (from wherever the run is) and finishes the recorder.
    pub fn run(&mut self) -> Result<RunStats, Error> {
        self.run_with(RunOptions::default())
    }

    /// [`Self::run`] with pacing and a progress callback.
    pub fn run_with(&mut self, mut options: RunOptions<'_>) -> Result<RunStats, Error> {
        self.start(&mut options)?;
        if self.runner.is_running() {
            let Some(recorder) = self.recorder.as_mut() else {
                return Ok(self.stats().clone());
            };
            let r = self
                .runner
                .advance(&mut self.units, recorder, u64::MAX, &mut options);
            self.finish(r.map(|_| ()))?;
        }
        Ok(self.stats().clone())
    }

    /// Ends the run at the current instant: every unit terminated, the recorder finished (the
    /// rows so far stay valid). Does nothing more once the run has ended.
    pub fn stop(&mut self) -> Result<RunStats, Error> {
        // The rows so far on disk before fmi2Terminate: a hang there loses none.
        let flushed = match self.recorder.as_mut() {
            Some(r) if self.recording && self.runner.is_running() => r.flush(),
            _ => Ok(()),
        };
        let r = self.runner.terminate(&mut self.units);
        self.finish(flushed.map_err(RunError::from).and(r))?;
        Ok(self.stats().clone())
    }

    /// `component.variable` -> (component, variable), trying every dot (component names may
    /// contain dots).
    fn port(&self, name: &str) -> Result<(usize, Option<usize>, Option<usize>), Error> {
        let system = self.system();
        for (i, _) in name.match_indices('.') {
            let (comp, var) = (&name[..i], &name[i + 1..]);
            if let Some(ci) = system.components.iter().position(|c| c.name == comp) {
                let c = &system.components[ci];
                let output = c.outputs.iter().position(|p| p.name == var);
                let input = c.inputs.iter().position(|p| p.name == var);
                if output.is_some() || input.is_some() {
                    return Ok((ci, output, input));
                }
            }
        }
        Err(Error::UnknownVariable {
            name: name.to_string(),
        })
    }

    /// The value of output (or input) `component.variable` at the current instant.
    pub fn get(&mut self, name: &str) -> Result<Value, Error> {
        let r = match self.port(name)? {
            (ci, Some(o), _) => self.runner.output(&mut self.units, ci, o),
            (ci, None, Some(i)) => {
                let port: &Port = &self.system().components[ci].inputs[i];
                let (vr, ty) = (port.vr, port.ty);
                self.units[ci].get_value(vr, ty).map_err(|e| {
                    RunError::Unit(crate::unit::UnitError {
                        time: self.time(),
                        ..e
                    })
                })
            }
            (_, None, None) => {
                return Err(Error::UnknownVariable {
                    name: name.to_string(),
                });
            }
        };
        r.map_err(|e| self.run_error(e))
    }

    /// [`Self::get`] of a Real variable.
    pub fn get_real(&mut self, name: &str) -> Result<f64, Error> {
        match self.get(name)? {
            Value::Real(x) => Ok(x),
            v => Err(Error::WrongType {
                name: name.to_string(),
                expected: v.ty(),
                given: VarType::Real,
            }),
        }
    }

    /// Sets the unconnected input `component.variable` to `value` (of its type): it holds from
    /// the current instant's steps on (before the run: from the start), and a recorded column
    /// of it shows it from the next row.
    pub fn set(&mut self, name: &str, value: impl Into<Value>) -> Result<(), Error> {
        let value = value.into();
        let (ci, output, input) = self.port(name)?;
        let Some(i) = input else {
            debug_assert!(output.is_some());
            return Err(Error::NotAnInput {
                name: name.to_string(),
            });
        };
        let system = self.system();
        let port = &system.components[ci].inputs[i];
        if let Some(c) = system.connections.iter().find(|c| c.to == (ci, i)) {
            let from = &system.components[c.from.0];
            return Err(Error::Connected {
                name: name.to_string(),
                from: format!("{}.{}", from.name, from.outputs[c.from.1].name),
            });
        }
        if port.ty != value.ty() {
            return Err(Error::WrongType {
                name: name.to_string(),
                expected: port.ty,
                given: value.ty(),
            });
        }
        if let Value::Real(x) = value
            && !x.is_finite()
        {
            return Err(Error::NotFinite {
                name: name.to_string(),
                value: x,
            });
        }
        if self.is_ended() {
            return Err(Error::Ended {
                file: self.file.clone(),
            });
        }
        self.runner
            .set_input(&mut self.units, ci, i, &value)
            .map_err(|e| self.run_error(e))
    }
}

impl<R: Recorder> Drop for Simulation<R> {
    /// Ends a run still going as [`Simulation::stop`] does; errors have no one to go to.
    fn drop(&mut self) {
        let _ = self.stop();
    }
}

impl<R: Recorder> fmt::Debug for Simulation<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Simulation")
            .field("file", &self.file)
            .field("system", &self.system().name)
            .field("tick", &self.runner.tick())
            .field("stats", self.stats())
            .finish_non_exhaustive()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_interval_is_the_shortest_period_or_a_500th() {
        let mut sys = System {
            name: "s".into(),
            components: vec![],
            connections: vec![],
            start_time: Rational::integer(0),
            stop_time: None,
        };
        assert_eq!(
            default_interval(&sys, Rational::integer(10)),
            Rational::new(1, 50).ok()
        );
        sys.components.push(crate::system::Component {
            name: "c".into(),
            rate: Rate::Periodic(Rational::new(1, 120).unwrap()),
            inputs: vec![],
            outputs: vec![],
            output_dependencies: vec![],
            parameters: vec![],
            clocks: vec![],
        });
        let mut fast = sys.components[0].clone();
        fast.rate = Rate::Periodic(Rational::new(1, 2000).unwrap());
        sys.components.push(fast);
        assert_eq!(
            default_interval(&sys, Rational::integer(10)),
            Rational::new(1, 2000).ok()
        );
    }

    #[test]
    fn param_texts_parse_or_say_why_not() {
        let p: ParamOverride = "camera.period= 1/125".parse().unwrap();
        assert_eq!(
            (p.component.as_str(), p.variable.as_str()),
            ("camera", "period")
        );
        assert_eq!(p.value, " 1/125");
        let e = "period=1".parse::<ParamOverride>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "--param `period=1`: expected component.variable=value (no `.` before `=`)"
        );
        assert!("a.b".parse::<ParamOverride>().is_err());
        assert!(".b=1".parse::<ParamOverride>().is_err());
    }

    use crate::system::{Component, Connection};
    use crate::unit::{Stepped, UnitError};
    use std::cell::RefCell;
    use std::rc::Rc;

    /// y follows u with time constant 0.5 s (exact per step); vr 0 = u, 1 = y, 2 = a String
    /// input. Logs terminate calls.
    struct Lag {
        u: f64,
        y: f64,
        log: Rc<RefCell<Vec<&'static str>>>,
    }

    impl Unit for Lag {
        fn enter_initialization(&mut self, _: f64, _: Option<f64>) -> Result<(), UnitError> {
            Ok(())
        }
        fn exit_initialization(&mut self) -> Result<(), UnitError> {
            Ok(())
        }
        fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), UnitError> {
            for (o, &vr) in out.iter_mut().zip(vrs) {
                *o = if vr == 0 { self.u } else { self.y };
            }
            Ok(())
        }
        fn set_real(&mut self, _: &[u32], values: &[f64]) -> Result<(), UnitError> {
            self.u = values[0];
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
        fn get_string(&mut self, _: &[u32], _: &mut [String]) -> Result<(), UnitError> {
            Ok(())
        }
        fn set_string(&mut self, _: &[u32], _: &[&str]) -> Result<(), UnitError> {
            Ok(())
        }
        fn do_step(&mut self, _: f64, h: f64) -> Result<Stepped, UnitError> {
            self.y = self.u + (self.y - self.u) * (-h / 0.5).exp();
            Ok(Stepped::Done)
        }
        fn terminate(&mut self) -> Result<(), UnitError> {
            self.log.borrow_mut().push("terminate");
            Ok(())
        }
    }

    type Log = Rc<RefCell<Vec<&'static str>>>;

    /// `a` (period 1/10 s) feeds `b.u` (period 1/4 s); both lags, `a.u` unconnected.
    fn two_lags(log: &Log) -> (System, Vec<Box<dyn Unit>>) {
        let port = |name: &str, vr, ty| Port {
            name: name.into(),
            vr,
            ty,
            unit: None,
        };
        let lag = |name: &str, period| Component {
            name: name.into(),
            rate: Rate::Periodic(period),
            inputs: vec![
                port("u", 0, VarType::Real),
                port("label", 2, VarType::String),
            ],
            outputs: vec![port("y", 1, VarType::Real)],
            output_dependencies: vec![Some(vec![])],
            parameters: vec![],
            clocks: vec![],
        };
        let system = System {
            name: "lags".into(),
            components: vec![
                lag("a", Rational::new(1, 10).unwrap()),
                lag("b", Rational::new(1, 4).unwrap()),
            ],
            connections: vec![Connection {
                from: (0, 0),
                to: (1, 0),
            }],
            start_time: Rational::integer(0),
            stop_time: Some(Rational::integer(2)),
        };
        let unit = || -> Box<dyn Unit> {
            Box::new(Lag {
                u: 0.0,
                y: 0.0,
                log: Rc::clone(log),
            })
        };
        (system, vec![unit(), unit()])
    }

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn stepping_setting_and_running_match_the_closed_form() {
        let log = Log::default();
        let (system, units) = two_lags(&log);
        let mut sim = Simulation::from_system(system, units).build().unwrap();
        // Defaults: the file's stop (2 s), the shortest period as output interval.
        assert_eq!(sim.schedule().stop, Rational::integer(2));
        assert_eq!(sim.schedule().output_interval, r(1, 10));
        assert_eq!(sim.time(), 0.0);
        // 0.33 is no instant: the last one at or before it is 0.3 s.
        assert!(!sim.step_until(r(33, 100)).unwrap());
        assert_eq!(sim.time(), 0.3);
        assert_eq!(sim.get("a.y").unwrap(), Value::Real(0.0));
        sim.set("a.u", 1.0).unwrap();
        // Resumable: 0.3 again is no step; then on to 1.3 s.
        sim.step_until(r(3, 10)).unwrap();
        assert_eq!(sim.time(), 0.3);
        sim.step_until(r(13, 10)).unwrap();
        let a = sim.get_real("a.y").unwrap();
        assert!((a - (1.0 - (-2.0f64).exp())).abs() < 1e-12, "{a}");
        // b.u holds a.y as sampled at b's last point, 1.25 s.
        let b_u = sim.get_real("b.u").unwrap();
        let a_held = 1.0 - (-2.0f64 * 0.9).exp(); // a.y at 1.2 s, sampled and held
        assert!((b_u - a_held).abs() < 1e-12, "{b_u} vs {a_held}");
        let stats = sim.run().unwrap();
        assert!(sim.is_ended());
        assert_eq!(stats.samples, 21);
        let rec = sim.into_recorder().unwrap();
        assert!(rec.finished);
        let a = rec.column("a.y").unwrap();
        assert!((a[20] - (1.0 - (-2.0f64 * 1.7).exp())).abs() < 1e-12);
        assert_eq!(*log.borrow(), ["terminate", "terminate"]);
    }

    #[test]
    fn a_communication_step_steps_every_component_on_one_grid() {
        let log = Log::default();
        let (system, units) = two_lags(&log);
        let mut sim = Simulation::from_system(system, units)
            .algorithm(Algorithm::Jacobi)
            .communication_step(r(1, 20))
            .build()
            .unwrap();
        assert_eq!(sim.schedule().period_ticks, vec![Some(1), Some(1)]);
        sim.set("a.u", 1.0).unwrap();
        sim.step_until(r(19, 20)).unwrap();
        // Jacobi on the 1/20 s grid: b.u is a.y of this instant (at b's own 1/4 s rate it
        // would still hold a.y(0.75)); a.y is the exact lag whatever the step.
        let a = 1.0 - (-2.0f64 * 0.95).exp();
        assert!((sim.get_real("a.y").unwrap() - a).abs() < 1e-12);
        assert!((sim.get_real("b.u").unwrap() - a).abs() < 1e-12);
        let stats = sim.run().unwrap();
        assert_eq!(stats.steps, 2 * 40);

        let (system, units) = two_lags(&log);
        let e = Simulation::from_system(system, units)
            .communication_step(Rational::integer(0))
            .build()
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "system `lags`: communication step 0 s is not positive"
        );
        assert_eq!(e.exit_code(), 2);
    }

    #[test]
    fn names_are_checked_and_errors_typed() {
        let log = Log::default();
        let (system, units) = two_lags(&log);
        let mut sim = Simulation::from_system(system, units).build().unwrap();
        let e = sim.set("a.nothing", 1.0).unwrap_err();
        assert!(matches!(e, Error::UnknownVariable { .. }), "{e}");
        assert!(matches!(sim.get("c.y"), Err(Error::UnknownVariable { .. })));
        let e = sim.set("a.y", 1.0).unwrap_err();
        assert!(matches!(e, Error::NotAnInput { .. }), "{e}");
        let e = sim.set("b.u", 1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "input `b.u` is connected to `a.y`; only unconnected inputs are set"
        );
        let e = sim.set("a.u", 1).unwrap_err();
        assert!(
            matches!(
                e,
                Error::WrongType {
                    expected: VarType::Real,
                    given: VarType::Integer,
                    ..
                }
            ),
            "{e}"
        );
        let e = sim.set("a.u", f64::NAN).unwrap_err();
        assert_eq!(e.to_string(), "`a.u` = NaN: a Real input must be finite");
        assert_eq!((e.exit_code(), sim.is_ended()), (2, false));
        sim.set("a.label", "text").unwrap();
        let e = Simulation::from_system(two_lags(&log).0, Vec::new())
            .param("a.u", "1")
            .build()
            .unwrap_err();
        assert!(matches!(e, Error::ParamsWithoutFile { .. }), "{e}");
        // Units that do not match the system: a run error naming the system.
        let mut bad = Simulation::from_system(two_lags(&log).0, Vec::new())
            .build()
            .unwrap();
        let e = bad.run().unwrap_err();
        assert!(
            e.to_string()
                .starts_with("system `lags`: simulation failed: 0 units"),
            "{e}"
        );
        assert!(bad.is_ended());
    }

    #[test]
    fn stop_and_drop_end_the_run_cleanly() {
        let log = Log::default();
        let (system, units) = two_lags(&log);
        let mut sim = Simulation::from_system(system, units)
            .signals(["a.y"])
            .build()
            .unwrap();
        sim.step_until(r(1, 2)).unwrap();
        sim.stop().unwrap();
        assert!(sim.is_ended());
        assert_eq!(*log.borrow(), ["terminate", "terminate"]);
        // Nothing more happens once ended.
        assert!(sim.step_until(Rational::integer(2)).unwrap());
        assert!(matches!(sim.set("a.u", 1.0), Err(Error::Ended { .. })));
        let rec = sim.into_recorder().unwrap();
        assert!(rec.finished);
        assert_eq!(rec.time.len(), 6);
        assert_eq!(log.borrow().len(), 2);

        let log = Log::default();
        let (system, units) = two_lags(&log);
        let mut sim = Simulation::from_system(system, units).build().unwrap();
        sim.step_until(r(1, 5)).unwrap();
        drop(sim);
        assert_eq!(*log.borrow(), ["terminate", "terminate"]);
    }
}
