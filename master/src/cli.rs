//! The `mrsim` command line: parse, call the library, report. Exit codes: 0 done, 1 the
//! simulation failed, 2 bad input. Every error is one line `mrsim: error: ...`.

use std::ffi::OsString;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

use clap::{Parser, Subcommand, ValueEnum};

use crate::parquet_file::ParquetRecorder;
use crate::plot;
use crate::rational::Rational;
use crate::recorder::{CsvRecorder, MemoryRecorder, RecordError, Recorder, Signal};
use crate::runner::RunOptions;
use crate::schedule::Algorithm;
use crate::simulation::{Checked, Error, Simulation, SimulationBuilder};
use crate::system::{Port, Rate};
use crate::text::{escape_control, printable_line};

/// Events listed by `mrsim info` at most.
const INFO_EVENTS: usize = 200;

/// mrsim: exact multi-rate co-simulation of FMI 2.0 and 3.0 FMUs.
#[derive(Debug, Parser)]
#[command(name = "mrsim", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate a system (.ssd, .ssp) or a single FMU and write the results as CSV.
    Run(RunArgs),
    /// Print components, variables, rates, tick, hyperperiod and one hyperperiod's schedule.
    Info(FileArgs),
    /// Load the file and build its schedule (wiring, rates, algebraic loops), then stop.
    Validate(FileArgs),
    /// Plot a results file (`mrsim run`'s CSV) as a PNG or as an interactive HTML page.
    Plot(PlotArgs),
    /// Parameter sweeps and Monte Carlo runs of one system (docs/sweeps.md).
    #[command(subcommand)]
    Sweep(SweepCommand),
    /// Internal (`--isolate`): host one FMU instance, serving calls over two descriptors.
    #[command(name = "__unit-host", hide = true)]
    UnitHost(HostArgs),
}

#[derive(Debug, clap::Args)]
struct FileArgs {
    /// SYSTEM.ssd, SYSTEM.ssp or MODEL.fmu.
    file: PathBuf,
    /// Stop time, s (exact: 10, 0.5, 1/3). Default: the file's, else 1 s.
    #[arg(long, value_parser = parse_rational)]
    stop: Option<Rational>,
    /// Output interval, s. Default: the shortest period, else (stop - start)/500.
    #[arg(long, value_parser = parse_rational)]
    output_interval: Option<Rational>,
    /// Parameter override `comp.var=value` (repeatable; wins over the file's bindings).
    #[arg(long = "param", value_name = "COMP.VAR=VALUE")]
    params: Vec<String>,
    /// FMI 3.0 interface of a component whose FMU offers both: `comp=scheduled-execution` or
    /// `comp=co-simulation` (repeatable). Default: Co-Simulation when offered.
    #[arg(long = "interface", value_name = "COMP=INTERFACE")]
    interfaces: Vec<String>,
}

#[derive(Debug, clap::Args)]
struct PlotArgs {
    /// RESULTS.csv, as `mrsim run` writes it.
    results: PathBuf,
    /// Signals to plot, comma-separated names or globs (`delta.P[*],ball.*`). Default: all.
    #[arg(long)]
    signals: Option<String>,
    /// The plot: FILE.png (as `run --plot`) or FILE.html (as `run --report`, signals only).
    #[arg(long)]
    out: PathBuf,
}

#[derive(Debug, clap::Args)]
struct RunArgs {
    #[command(flatten)]
    file: FileArgs,
    /// Results file: CSV (`time,comp.var,...`) or Parquet, by extension (.csv, .parquet).
    #[arg(long, default_value = "results.csv")]
    out: PathBuf,
    /// Results format, whatever the extension of --out.
    #[arg(long, value_enum)]
    format: Option<FormatArg>,
    /// Also write a PNG plot of the recorded signals.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Plot only these of the recorded signals (names or globs); default: all of them.
    #[arg(long, requires = "plot")]
    plot_signals: Option<String>,
    /// Also write a self-contained HTML report (system, warnings, timing, interactive plots).
    #[arg(long, value_name = "FILE.html")]
    report: Option<PathBuf>,
    /// Signals to record, comma-separated names or globs (`camera.*,delta.theta[*]`).
    /// Default: every output.
    #[arg(long)]
    signals: Option<String>,
    /// Co-simulation algorithm.
    #[arg(long, value_enum, default_value_t = AlgorithmArg::SampleHold)]
    algorithm: AlgorithmArg,
    /// Step every component by this one step (s, `1/2000` or `0.0005`), as a single-rate
    /// master does; periodic FMUs tick on their own clocks inside it. Default: each
    /// component at its own rate (exact multi-rate).
    #[arg(long, value_name = "SECONDS", value_parser = parse_rational)]
    communication_step: Option<Rational>,
    /// Do not run ahead of wall-clock time.
    #[arg(long)]
    realtime: bool,
    /// Run each FMU in its own process, so a crashing FMU ends the run with an error.
    #[arg(long)]
    isolate: bool,
    /// Seconds an FMI call may take (0: no limit). Under --isolate the host is killed and the
    /// run fails (default 60); in-process mrsim flushes the results and exits 1, the call
    /// itself cannot be interrupted (default: no limit).
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    call_timeout: Option<std::time::Duration>,
    /// Refuse a run whose schedule has more events (component steps and output instants).
    #[arg(long, default_value_t = DEFAULT_MAX_EVENTS, value_name = "N")]
    max_events: u64,
    /// Refuse a run that would write more result rows.
    #[arg(long, default_value_t = DEFAULT_MAX_ROWS, value_name = "N")]
    max_rows: u64,
}

fn parse_seconds(s: &str) -> Result<std::time::Duration, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a number of seconds"))?;
    std::time::Duration::try_from_secs_f64(x).map_err(|_| format!("`{s}`: not a duration"))
}

#[derive(Debug, Subcommand)]
enum SweepCommand {
    /// Run the plan's variants on this machine (--jobs at a time), or one task's (--index).
    Run(SweepRunArgs),
    /// Write the sbatch script of a Slurm job array (--slurm), or list the variants.
    Plan(SweepPlanArgs),
    /// Merge the per-task results in DIR into DIR/summary.csv and DIR/timings.csv.
    Collect {
        /// The results folder (`--out` of `sweep run` and `sweep plan`).
        dir: PathBuf,
    },
    /// Plot a metric of a summary table against a parameter (median and spread), as PNG.
    Plot {
        /// DIR/summary.csv.
        summary: PathBuf,
        /// The parameter column (x axis).
        #[arg(long)]
        x: String,
        /// The metric column (y axis).
        #[arg(long)]
        y: String,
        /// FILE.png.
        #[arg(long)]
        out: PathBuf,
    },
    /// Check the plan against its system; nothing is run.
    Validate {
        /// PLAN.toml.
        plan: PathBuf,
    },
}

#[derive(Debug, clap::Args)]
struct SweepRunArgs {
    /// PLAN.toml.
    plan: PathBuf,
    /// Variants run at once, each in a process of its own (default: the number of CPUs).
    #[arg(long, conflicts_with = "index")]
    jobs: Option<usize>,
    /// Run only task I (variants I*chunk .. I*chunk+chunk-1) in this process: a Slurm array
    /// task ($SLURM_ARRAY_TASK_ID), a Kubernetes Indexed Job ($JOB_COMPLETION_INDEX), an
    /// HTCondor job ($(Process)).
    #[arg(long, value_name = "I")]
    index: Option<usize>,
    /// Variants per task with --index.
    #[arg(long, default_value_t = 1, value_name = "K", requires = "index")]
    chunk: usize,
    /// The results folder.
    #[arg(long, default_value = "sweep")]
    out: PathBuf,
}

#[derive(Debug, clap::Args)]
struct SweepPlanArgs {
    /// PLAN.toml.
    plan: PathBuf,
    /// Write OUT/sweep.sbatch: a job array, one task per --chunk variants.
    #[arg(long)]
    slurm: bool,
    /// Array tasks running at once (`--array=0-N%M`); default: no limit.
    #[arg(long, value_name = "M", requires = "slurm")]
    tasks: Option<usize>,
    /// Variants per array task.
    #[arg(long, default_value_t = 1, value_name = "K")]
    chunk: usize,
    /// The results folder the tasks write to.
    #[arg(long, default_value = "sweep")]
    out: PathBuf,
}

/// The hidden host subcommand's arguments (see `isolate`).
#[derive(Debug, clap::Args)]
struct HostArgs {
    /// The folder mrsim extracted the FMU to.
    #[arg(long)]
    dir: PathBuf,
    /// Descriptor of the request pipe.
    #[arg(long)]
    requests: i32,
    /// Descriptor of the reply pipe.
    #[arg(long)]
    replies: i32,
    /// The FMI 3.0 clock intervals as scheduled, one per clock (`1/120,1/2000`).
    #[arg(long, value_delimiter = ',')]
    clocks: Vec<String>,
    /// The FMI 3.0 interface chosen (`--interface` of `run`).
    #[arg(long)]
    interface: Option<String>,
    fmu: PathBuf,
    instance: String,
}

/// Default `--max-events`: about an hour of stepping at the rates mrsim reaches.
const DEFAULT_MAX_EVENTS: u64 = 1_000_000_000;
/// Default `--max-rows`: a CSV of some GB per recorded column.
const DEFAULT_MAX_ROWS: u64 = 100_000_000;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum FormatArg {
    /// Comma-separated text (RFC 4180), FMPy-readable.
    Csv,
    /// Apache Parquet: typed columns, the exact tick, units in the metadata.
    Parquet,
}

/// `--format`, else the extension of `--out`: `.parquet` is Parquet; `.csv`, or no extension
/// (`/dev/null`, a pipe), is CSV; anything else is bad input.
fn results_format(out: &Path, format: Option<FormatArg>) -> Result<FormatArg, Failure> {
    if let Some(f) = format {
        return Ok(f);
    }
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        None | Some("csv") => Ok(FormatArg::Csv),
        Some("parquet") => Ok(FormatArg::Parquet),
        Some(other) => Err(bad_input(format!(
            "--out `{}`: unknown results format `.{other}` (use .csv or .parquet, or --format csv|parquet)",
            out.display()
        ))),
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum AlgorithmArg {
    /// Exact multi-rate sample-and-hold, feedthrough resolved within each instant.
    SampleHold,
    /// libcosim-like: all outputs, all inputs, all steps; one step of delay per feedthrough.
    Jacobi,
}

fn parse_rational(s: &str) -> Result<Rational, String> {
    Rational::parse(s).map_err(|e| e.to_string())
}

/// A failure: its exit code and its one-line message.
struct Failure {
    code: u8,
    message: String,
}

fn bad_input(message: impl Into<String>) -> Failure {
    Failure {
        code: 2,
        message: message.into(),
    }
}

/// Runs the command line `args` (including the program name) and returns the exit code.
pub fn main_with_args(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help, --version.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("bad arguments");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            eprintln!("mrsim: error: {first} (see `mrsim --help`)");
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Run(args) => run(&args),
        Command::Info(args) => info(&args),
        Command::Validate(args) => validate(&args),
        Command::Plot(args) => plot_results(&args),
        Command::Sweep(command) => sweep(&command),
        Command::UnitHost(h) => {
            let clock_intervals = match h
                .clocks
                .iter()
                .map(|c| crate::rational::Rational::parse(c))
                .collect::<Result<Vec<_>, _>>()
            {
                Ok(v) => v,
                Err(e) => {
                    eprintln!("mrsim: error: --clocks: {e}");
                    return ExitCode::from(2);
                }
            };
            let interface = match h.interface.as_deref().map(str::parse).transpose() {
                Ok(i) => i,
                Err(e) => {
                    eprintln!("mrsim: error: --interface: {e}");
                    return ExitCode::from(2);
                }
            };
            return crate::isolate::host(&crate::isolate::HostArgs {
                interface,
                fmu: &h.fmu,
                dir: &h.dir,
                instance: &h.instance,
                requests: h.requests,
                replies: h.replies,
                clock_intervals: &clock_intervals,
            });
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("mrsim: error: {}", printable_line(&f.message));
            ExitCode::from(f.code)
        }
    }
}

/// The process's command line.
pub fn main() -> ExitCode {
    main_with_args(std::env::args_os())
}

/// Splits `a.x,b.R[1,2]` at commas outside brackets.
fn split_signals(s: &str) -> Vec<String> {
    let mut out = Vec::new();
    let (mut depth, mut cur) = (0i32, String::new());
    for ch in s.chars() {
        match ch {
            '[' => depth += 1,
            ']' => depth -= 1,
            ',' if depth <= 0 => {
                out.push(std::mem::take(&mut cur));
                continue;
            }
            _ => {}
        }
        cur.push(ch);
    }
    out.push(cur);
    out.into_iter()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

/// The simulation of `args`: the file, `--stop`, `--output-interval`, `--param`.
fn builder(args: &FileArgs) -> SimulationBuilder {
    let mut b = Simulation::builder(&args.file);
    if let Some(stop) = args.stop {
        b = b.stop(stop);
    }
    if let Some(interval) = args.output_interval {
        b = b.output_interval(interval);
    }
    for p in &args.params {
        b = b.param_text(p);
    }
    for i in &args.interfaces {
        b = b.interface_text(i);
    }
    b
}

/// Exit code and line of a failure: 1 when the run failed, 2 for bad input.
fn failure(e: Error, out: Option<&Path>) -> Failure {
    let message = match (&e, out) {
        (Error::Run { .. }, Some(out)) => {
            format!("{e} (results so far are in `{}`)", out.display())
        }
        (Error::NoOutputInterval { file }, _) => {
            format!("{}: give --output-interval", file.display())
        }
        _ => e.to_string(),
    };
    Failure {
        code: e.exit_code(),
        message,
    }
}

/// The results file, and the columns in memory too when a plot or report is drawn (as `Tee`:
/// both get every call and are both finished; the first error is returned).
/// The file is shared with [`crate::guard`], which finishes it when the process must end inside
/// an FMI call (an FMU's exit(), a call timeout).
struct Output {
    file: SharedResults,
    memory: Option<MemoryRecorder>,
}

/// The results file being written.
enum ResultsFile {
    Csv(CsvRecorder),
    /// Boxed: it buffers a row group.
    Parquet(Box<ParquetRecorder>),
}

impl ResultsFile {
    fn get(&mut self) -> &mut dyn Recorder {
        match self {
            ResultsFile::Csv(r) => r,
            ResultsFile::Parquet(r) => r.as_mut(),
        }
    }
}

type SharedResults = Arc<Mutex<ResultsFile>>;

fn results(shared: &SharedResults) -> std::sync::MutexGuard<'_, ResultsFile> {
    shared.lock().unwrap_or_else(|e| e.into_inner())
}

impl Recorder for Output {
    fn start(&mut self, signals: &[Signal]) -> Result<(), RecordError> {
        results(&self.file).get().start(signals)?;
        self.memory.as_mut().map_or(Ok(()), |m| m.start(signals))
    }

    fn sample(&mut self, time: f64, values: &[f64], strings: &[String]) -> Result<(), RecordError> {
        results(&self.file).get().sample(time, values, strings)?;
        self.memory
            .as_mut()
            .map_or(Ok(()), |m| m.sample(time, values, strings))
    }

    fn sample_at(
        &mut self,
        tick: u64,
        time: f64,
        values: &[f64],
        strings: &[String],
    ) -> Result<(), RecordError> {
        results(&self.file)
            .get()
            .sample_at(tick, time, values, strings)?;
        self.memory
            .as_mut()
            .map_or(Ok(()), |m| m.sample(time, values, strings))
    }

    fn finish(&mut self) -> Result<(), RecordError> {
        let a = results(&self.file).get().finish();
        let b = self.memory.as_mut().map_or(Ok(()), Recorder::finish);
        a.and(b)
    }

    fn flush(&mut self) -> Result<(), RecordError> {
        results(&self.file).get().flush()
    }
}

/// What [`crate::guard`] calls to save the complete rows: finishes the CSV and keeps it locked
/// (the process ends right after; no row may follow).
fn emergency_flush(
    shared: SharedResults,
    temp: PathBuf,
    partial: PathBuf,
) -> Box<dyn FnMut() + Send> {
    Box::new(move || {
        let t0 = std::time::Instant::now();
        while t0.elapsed() < std::time::Duration::from_secs(1) {
            if let Ok(mut c) = shared.try_lock() {
                let _ = c.get().finish();
                std::mem::forget(c);
                // As a failed run: the rows so far under `<out>.partial` (StagedOutput).
                let _ = std::fs::rename(&temp, &partial);
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
    })
}

/// A run ended by a signal: exit code 128 + its number, one line.
fn interrupted(signal: i32, e: &Error, file: &Path, out: &Path) -> Failure {
    let at = match e {
        Error::Run {
            source: crate::runner::RunError::Interrupted { time, .. },
            ..
        } => format!(" at t = {time} s"),
        // A call the signal cut short (an --isolate host that did not answer).
        Error::Run {
            source: crate::runner::RunError::Unit(u),
            ..
        } => format!(
            " in {} of component `{}` at t = {} s",
            u.function, u.component, u.time
        ),
        _ => String::new(),
    };
    Failure {
        code: u8::try_from(crate::guard::exit_code(signal)).unwrap_or(1),
        message: format!(
            "{}: interrupted by {}{at}; stopped at the last complete row (results so far are in `{}`)",
            file.display(),
            crate::guard::signal_name(signal),
            out.display()
        ),
    }
}

fn run(args: &RunArgs) -> Result<(), Failure> {
    let file = &args.file.file;
    let algorithm = match args.algorithm {
        AlgorithmArg::SampleHold => Algorithm::SampleHold,
        AlgorithmArg::Jacobi => Algorithm::Jacobi,
    };
    let patterns = args
        .signals
        .as_deref()
        .map(split_signals)
        .unwrap_or_default();
    refuse_outputs_named_like_inputs(args, &[])?;
    let format = results_format(&args.out, args.format)?;
    let mut staged = StagedOutput::beside(&args.out);
    crate::guard::install();
    let results = format!(
        " (results so far are in `{}`)",
        staged.partial_path().display()
    );
    crate::guard::set_context(file.display().to_string(), String::new(), None);
    if !args.isolate {
        crate::guard::start_watchdog(args.call_timeout.filter(|t| !t.is_zero()));
    }
    let limits = crate::archive::Limits::from_env().map_err(bad_input)?;
    let mut b = builder(&args.file)
        .limits(limits)
        .algorithm(algorithm)
        .signals(patterns)
        .isolate(args.isolate);
    if let Some(h) = args.communication_step {
        b = b.communication_step(h);
    }
    if let Some(t) = args.call_timeout {
        b = b.call_timeout(t);
    }
    let mut shared = None;
    let mut sim = b
        .build_with_recorder(|system, schedule| {
            let file = Arc::new(Mutex::new(match format {
                FormatArg::Csv => ResultsFile::Csv(CsvRecorder::create(staged.temp())?),
                FormatArg::Parquet => ResultsFile::Parquet(Box::new(ParquetRecorder::create(
                    staged.temp(),
                    system,
                    schedule.tick,
                    schedule.start,
                )?)),
            }));
            shared = Some(Arc::clone(&file));
            Ok(Output {
                file,
                memory: (args.plot.is_some() || args.report.is_some())
                    .then(MemoryRecorder::default),
            })
        })
        .map_err(|e| failure(e, None))?;
    if let Some(shared) = shared {
        crate::guard::set_context(
            file.display().to_string(),
            results,
            Some(emergency_flush(
                shared,
                staged.temp().to_path_buf(),
                staged.partial_path(),
            )),
        );
    }
    let fmus: Vec<&Path> = sim
        .components()
        .iter()
        .map(|c| c.fmu.path.as_path())
        .collect();
    refuse_outputs_named_like_inputs(args, &fmus)?;
    refuse_large_schedules(args, sim.schedule())?;
    warn_all(sim.warnings());
    if let Some(note) = sim.note() {
        eprintln!("mrsim: info: {}", printable_line(note));
    }

    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(1000);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {percent:>3}% t = {msg} s, {elapsed} elapsed, {eta} left",
        ) {
            bar.set_style(style);
        }
        bar
    });
    let mut progress = |t: f64, done: f64| {
        if let Some(bar) = &bar {
            bar.set_position((done * 1000.0) as u64);
            bar.set_message(format!("{t:.3}"));
        }
    };
    let options = RunOptions {
        realtime: args.realtime,
        progress: Some(&mut progress),
        interrupt: Some(&crate::guard::SIGNAL),
    };
    let wall = std::time::Instant::now();
    let result = sim.run_with(options);
    let wall = wall.elapsed();
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    // Unit, recorder and setup failures all mean the simulation did not complete: the rows
    // so far are kept as `<out>.partial`, any earlier `<out>` is left alone.
    let signal = crate::guard::SIGNAL.load(std::sync::atomic::Ordering::SeqCst);
    let stats = match result {
        Ok(stats) => stats,
        Err(e) => {
            // Units terminated and freed, hosts reaped, extraction folders removed, the CSV
            // flushed before it is renamed.
            drop(sim);
            let partial = staged.keep_partial();
            return Err(if signal != 0 {
                interrupted(signal, &e, file, &partial)
            } else {
                failure(e, Some(&partial))
            });
        }
    };
    // An FMU that asked to end the run ended it cleanly: one warning line each.
    for t in &stats.terminations {
        eprintln!(
            "mrsim: warning: {}",
            printable_line(&format!("{}: {t}", file.display()))
        );
    }
    let report = args
        .report
        .as_ref()
        .map(|_| run_report(&sim, &stats, wall, algorithm));
    let output = match sim.into_recorder() {
        Ok(output) => output,
        Err(e) => return Err(failure(e, Some(&staged.keep_partial()))),
    };
    staged.commit()?;
    let Some(mut memory) = output.memory else {
        return Ok(());
    };
    if let (Some(path), Some(report)) = (&args.report, report) {
        crate::report::write(path, &report, &memory).map_err(|e| Failure {
            code: 1,
            message: e.to_string(),
        })?;
    }
    if let Some(png) = &args.plot {
        if let Some(patterns) = args.plot_signals.as_deref().map(split_signals) {
            keep_columns(&mut memory, &patterns);
        }
        plot::plot(png, &memory).map_err(|e| Failure {
            code: 1,
            message: e.to_string(),
        })?;
    }
    Ok(())
}

fn sweep_failure(e: crate::sweep::SweepError) -> Failure {
    Failure {
        code: e.code,
        message: e.message,
    }
}

/// `mrsim sweep ...` (docs/sweeps.md).
fn sweep(command: &SweepCommand) -> Result<(), Failure> {
    use crate::sweep;
    let exe = || {
        std::env::current_exe().map_err(|e| Failure {
            code: 1,
            message: format!("cannot find the mrsim binary to run the variants: {e}"),
        })
    };
    match command {
        SweepCommand::Run(args) => {
            let plan = sweep::load(&args.plan).map_err(sweep_failure)?;
            if args.chunk == 0 {
                return Err(bad_input("--chunk must be at least 1"));
            }
            if let Some(index) = args.index {
                let failed =
                    sweep::run_index(&plan, index, args.chunk, &args.out).map_err(sweep_failure)?;
                return if failed == 0 {
                    Ok(())
                } else {
                    Err(Failure {
                        code: 1,
                        message: format!(
                            "{}: task {index}: {failed} variant(s) failed (recorded in `{}`)",
                            args.plan.display(),
                            args.out.join("parts").display()
                        ),
                    })
                };
            }
            let jobs = args.jobs.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
            });
            if jobs == 0 {
                return Err(bad_input("--jobs must be at least 1"));
            }
            let s = sweep::run_local(
                &exe()?,
                &plan,
                jobs,
                &args.out,
                std::io::stderr().is_terminal(),
            )
            .map_err(sweep_failure)?;
            let table = args.out.join("summary.csv");
            println!(
                "{} variants in {:.2} s ({:.2} per second, --jobs {jobs}): {}",
                s.variants,
                s.wall,
                s.variants as f64 / s.wall.max(1e-9),
                table.display()
            );
            if s.failed > 0 {
                return Err(Failure {
                    code: 1,
                    message: format!(
                        "{}: {} of {} variants failed (status, exit and error in `{}`)",
                        args.plan.display(),
                        s.failed,
                        s.variants,
                        table.display()
                    ),
                });
            }
            Ok(())
        }
        SweepCommand::Plan(args) => {
            let plan = sweep::load(&args.plan).map_err(sweep_failure)?;
            if args.chunk == 0 {
                return Err(bad_input("--chunk must be at least 1"));
            }
            if args.tasks == Some(0) {
                return Err(bad_input("--tasks must be at least 1"));
            }
            if args.slurm {
                let path = sweep::write_slurm(&exe()?, &plan, &args.out, args.tasks, args.chunk)
                    .map_err(sweep_failure)?;
                println!("{}", path.display());
                return Ok(());
            }
            let variants = sweep::plan::expand(&plan);
            sweep::validate(&plan, &variants).map_err(sweep_failure)?;
            let mut text = String::from("index");
            for p in &plan.parameters {
                text.push(',');
                crate::recorder::push_field(&mut text, &p.name);
            }
            text.push('\n');
            for v in &variants {
                text += &v.index.to_string();
                for x in &v.values {
                    text.push(',');
                    crate::recorder::push_field(&mut text, x);
                }
                text.push('\n');
            }
            print!("{text}");
            Ok(())
        }
        SweepCommand::Collect { dir } => {
            let c = sweep::collect(dir).map_err(sweep_failure)?;
            println!(
                "{} variants, {} failed, {} missing: {}",
                c.variants,
                c.failed,
                c.missing.len(),
                dir.join("summary.csv").display()
            );
            if !c.missing.is_empty() {
                let shown: Vec<String> = c.missing.iter().take(10).map(usize::to_string).collect();
                return Err(Failure {
                    code: 1,
                    message: format!(
                        "`{}`: no result for variant(s) {}{}",
                        dir.display(),
                        shown.join(", "),
                        if c.missing.len() > 10 { ", ..." } else { "" }
                    ),
                });
            }
            Ok(())
        }
        SweepCommand::Plot { summary, x, y, out } => {
            let runs = sweep::plot(summary, x, y, out).map_err(sweep_failure)?;
            println!("{runs} runs: {}", out.display());
            Ok(())
        }
        SweepCommand::Validate { plan } => {
            let p = sweep::load(plan).map_err(sweep_failure)?;
            let variants = sweep::plan::expand(&p);
            sweep::validate(&p, &variants).map_err(sweep_failure)?;
            println!(
                "{}: {} variants, {} metrics: ok",
                plan.display(),
                variants.len(),
                p.metrics.len()
            );
            Ok(())
        }
    }
}

/// The report's text of a finished run: the system as `mrsim info` shows it, the warnings
/// (loader, schedule, FMUs that ended the run) and the timing.
fn run_report<R: Recorder>(
    sim: &crate::Simulation<R>,
    stats: &crate::runner::RunStats,
    wall: std::time::Duration,
    algorithm: Algorithm,
) -> crate::report::Report {
    let (system, schedule) = (sim.system(), sim.schedule());
    let mut facts = vec![
        ("start".to_string(), seconds(schedule.start)),
        ("stop".to_string(), seconds(schedule.stop)),
        (
            "output interval".to_string(),
            seconds(schedule.output_interval),
        ),
        ("tick".to_string(), seconds(schedule.tick)),
        (
            "hyperperiod".to_string(),
            schedule
                .hyperperiod
                .map_or_else(|| "none (no periodic component)".to_string(), seconds),
        ),
        (
            "algorithm".to_string(),
            match algorithm {
                Algorithm::SampleHold => "sample-hold (exact multi-rate)",
                Algorithm::Jacobi => "jacobi",
            }
            .to_string(),
        ),
        (
            "connections".to_string(),
            system.connections.len().to_string(),
        ),
    ];
    if let Some(note) = sim.note() {
        facts.push(("note".to_string(), note.to_string()));
    }
    let components = system
        .components
        .iter()
        .zip(sim.components())
        .map(|(c, info)| {
            let rate = match c.rate {
                Rate::Continuous => "continuous".to_string(),
                Rate::Periodic(p) => format!("periodic, period {}", seconds(p)),
            };
            [
                c.name.clone(),
                rate,
                info.rate_source.clone(),
                info.fmu.shown.display().to_string(),
            ]
        })
        .collect();
    let mut warnings = sim.warnings().to_vec();
    warnings.extend(schedule.warnings.iter().cloned());
    warnings.extend(stats.terminations.iter().map(|t| t.to_string()));
    let secs = wall.as_secs_f64();
    let timing = vec![
        ("wall time".to_string(), format!("{secs:.3} s")),
        (
            "simulated per wall second".to_string(),
            format!(
                "{:.1} s",
                (schedule.stop.to_f64() - schedule.start.to_f64()) / secs.max(1e-9)
            ),
        ),
        ("event instants".to_string(), stats.events.to_string()),
        ("FMU steps".to_string(), stats.steps.to_string()),
        ("rows".to_string(), stats.samples.to_string()),
    ];
    crate::report::Report {
        title: system.name.clone(),
        source: sim.file().display().to_string(),
        facts,
        components,
        warnings,
        timing,
    }
}

/// `mrsim plot`: the results file read back, the signals asked for, a PNG or an HTML page.
fn plot_results(args: &PlotArgs) -> Result<(), Failure> {
    enum Kind {
        Png,
        Html,
    }
    let kind = match args
        .out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .as_deref()
    {
        Some("png") => Kind::Png,
        Some("html" | "htm") => Kind::Html,
        _ => {
            return Err(bad_input(format!(
                "--out `{}`: the plot is a .png or an .html file",
                args.out.display()
            )));
        }
    };
    if let (Ok(a), Ok(b)) = (args.out.canonicalize(), args.results.canonicalize())
        && a == b
    {
        return Err(bad_input(format!(
            "--out `{}`: refused: it is the results file",
            args.out.display()
        )));
    }
    let mut memory = crate::results::read(&args.results).map_err(|e| bad_input(e.to_string()))?;
    if let Some(patterns) = args.signals.as_deref().map(split_signals) {
        for p in &patterns {
            if !memory
                .signals
                .iter()
                .any(|s| crate::recorder::glob_match(p, &s.name))
            {
                return Err(bad_input(format!(
                    "`{}`: no signal matches `{p}` (it has {} signals, e.g. {})",
                    args.results.display(),
                    memory.signals.len(),
                    memory
                        .signals
                        .iter()
                        .take(3)
                        .map(|s| s.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
        }
        keep_columns(&mut memory, &patterns);
    }
    if memory
        .signals
        .iter()
        .all(|s| s.ty == crate::system::VarType::String)
    {
        return Err(bad_input(format!(
            "`{}`: no numeric signal to plot",
            args.results.display()
        )));
    }
    let done = match kind {
        Kind::Png => plot::plot(&args.out, &memory).map_err(|e| e.to_string()),
        Kind::Html => {
            let rows = memory.time.len();
            let span = match (memory.time.first(), memory.time.last()) {
                (Some(a), Some(b)) => format!("{a} s to {b} s"),
                _ => "no rows".to_string(),
            };
            let report = crate::report::Report {
                title: args
                    .results
                    .file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
                source: args.results.display().to_string(),
                facts: vec![
                    ("rows".into(), rows.to_string()),
                    ("time".into(), span),
                    (
                        "units".into(),
                        "not in a CSV: one panel per component".into(),
                    ),
                ],
                ..crate::report::Report::default()
            };
            crate::report::write(&args.out, &report, &memory).map_err(|e| e.to_string())
        }
    };
    done.map_err(|message| Failure { code: 1, message })
}

/// `theta[1], theta[2], theta[3]` -> `theta[1..3]`; other names unchanged, comma-separated.
fn compact(names: &[&str]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < names.len() {
        let base = names[i].split_once('[').map(|(b, _)| b);
        let mut j = i + 1;
        while base.is_some() && j < names.len() && names[j].split_once('[').map(|(b, _)| b) == base
        {
            j += 1;
        }
        match (base, j - i) {
            (Some(b), n) if n > 1 => {
                let last = names[j - 1]
                    .rsplit_once('[')
                    .map_or("", |(_, r)| r.trim_end_matches(']'));
                let first = names[i]
                    .rsplit_once('[')
                    .map_or("", |(_, r)| r.trim_end_matches(']'));
                out.push(format!("{b}[{first}..{last}]"));
            }
            _ => out.push(names[i].to_string()),
        }
        i = j;
    }
    out.join(", ")
}

/// Keeps the recorded columns whose names match one of `patterns` (for `--plot-signals`).
fn keep_columns(memory: &mut crate::recorder::MemoryRecorder, patterns: &[String]) {
    let keep: Vec<bool> = memory
        .signals
        .iter()
        .map(|s| {
            patterns
                .iter()
                .any(|p| crate::recorder::glob_match(p, &s.name))
        })
        .collect();
    let mut k = keep.iter();
    memory.signals.retain(|_| *k.next().unwrap_or(&false));
    let mut k = keep.iter();
    memory.columns.retain(|_| *k.next().unwrap_or(&false));
}

fn warn_all(warnings: &[String]) {
    for w in warnings {
        eprintln!("mrsim: warning: {}", printable_line(w));
    }
}

/// Results written under a temporary name in the folder of `--out` (so two runs sharing an
/// `--out` never write into one file) and renamed into place by [`StagedOutput::commit`]
/// when the run succeeded; a failed run leaves them as `<out>.partial`
/// ([`StagedOutput::keep_partial`]); dropped uncommitted (nothing simulated), they are removed.
/// Whatever recorder the CLI makes writes to [`StagedOutput::temp`].
struct StagedOutput {
    out: PathBuf,
    temp: PathBuf,
    settled: bool,
    /// `--out` is a device or FIFO (`/dev/null`, a pipe): written in place, never renamed
    /// onto (as root a rename would replace the device node with a regular file) nor removed.
    direct: bool,
}

impl StagedOutput {
    fn beside(out: &Path) -> Self {
        let direct = std::fs::metadata(out).is_ok_and(|m| !m.is_file() && !m.is_dir());
        if direct {
            return Self {
                out: out.to_path_buf(),
                temp: out.to_path_buf(),
                settled: false,
                direct,
            };
        }
        let name = out
            .file_name()
            .map_or_else(|| "results".into(), |n| n.to_string_lossy().into_owned());
        let temp = out.with_file_name(format!(".{name}.mrsim-{}.tmp", std::process::id()));
        Self {
            out: out.to_path_buf(),
            temp,
            settled: false,
            direct,
        }
    }

    fn temp(&self) -> &Path {
        &self.temp
    }

    /// `<out>.partial` (`--out` itself when it is written in place).
    fn partial_path(&self) -> PathBuf {
        if self.direct {
            return self.out.clone();
        }
        let mut p = self.out.clone().into_os_string();
        p.push(".partial");
        PathBuf::from(p)
    }

    /// Renames the results to `<out>.partial` and returns that name (the temporary one if the
    /// rename failed, or if nothing was written).
    fn keep_partial(&mut self) -> PathBuf {
        self.settled = true;
        if self.direct {
            return self.out.clone();
        }
        let partial = self.partial_path();
        match std::fs::rename(&self.temp, &partial) {
            Ok(()) => partial,
            Err(_) => self.temp.clone(),
        }
    }

    fn commit(&mut self) -> Result<(), Failure> {
        self.settled = true;
        if self.direct {
            return Ok(());
        }
        std::fs::rename(&self.temp, &self.out).map_err(|e| Failure {
            code: 1,
            message: format!(
                "cannot rename the results `{}` to `{}`: {e}",
                self.temp.display(),
                self.out.display()
            ),
        })?;
        // A `.partial` of an earlier failed run would now be misleading.
        let _ = std::fs::remove_file(self.partial_path());
        Ok(())
    }
}

impl Drop for StagedOutput {
    fn drop(&mut self) {
        if !self.settled && !self.direct {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// Extensions of the files a system is made of: an output with one is refused outright,
/// which also covers the .ssv files a system references.
const INPUT_EXTENSIONS: [&str; 5] = ["ssd", "ssp", "ssv", "fmu", "xml"];

/// Refuses an `--out` or `--plot` that is the system file, one of `fmus`, or named like an
/// input (same file after resolving symlinks and `..`).
fn refuse_outputs_named_like_inputs(args: &RunArgs, fmus: &[&Path]) -> Result<(), Failure> {
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    let outputs = std::iter::once(("--out", args.out.as_path()))
        .chain(args.plot.as_deref().map(|p| ("--plot", p)))
        .chain(args.report.as_deref().map(|p| ("--report", p)));
    for (flag, out) in outputs {
        if out.is_dir() {
            return Err(bad_input(format!(
                "{flag} `{}`: refused: it is a directory",
                out.display()
            )));
        }
        let ext = out
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        if let Some(ext) = ext.filter(|e| INPUT_EXTENSIONS.contains(&e.as_str())) {
            return Err(bad_input(format!(
                "{flag} `{}`: refused: a .{ext} name is for inputs, not results",
                out.display()
            )));
        }
        let inputs = std::iter::once(args.file.file.as_path()).chain(fmus.iter().copied());
        for input in inputs {
            if same(out, input) {
                return Err(bad_input(format!(
                    "{flag} `{}`: refused: it is the input `{}`",
                    out.display(),
                    input.display()
                )));
            }
        }
    }
    if let Some(plot) = &args.plot
        && same(plot, &args.out)
    {
        return Err(bad_input(format!(
            "--plot `{}`: refused: it is also the --out file",
            plot.display()
        )));
    }
    if let Some(report) = &args.report {
        let html = report
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
        if !html {
            return Err(bad_input(format!(
                "--report `{}`: the report is HTML: name it .html",
                report.display()
            )));
        }
        if same(report, &args.out) || args.plot.as_deref().is_some_and(|p| same(report, p)) {
            return Err(bad_input(format!(
                "--report `{}`: refused: it is also the --out or --plot file",
                report.display()
            )));
        }
    }
    Ok(())
}

/// Refuses a schedule with more events or rows than `--max-events` / `--max-rows` (exit 2),
/// counted exactly from its ticks before anything runs: one event per period of each periodic
/// component plus one per output instant (an upper bound of the instants), one row per
/// output instant plus the stop.
fn refuse_large_schedules(
    args: &RunArgs,
    schedule: &crate::schedule::Schedule,
) -> Result<(), Failure> {
    let ticks = u128::from(schedule.stop_ticks);
    let rows = ticks / u128::from(schedule.output_ticks.max(1)) + 2;
    let steps: u128 = schedule
        .period_ticks
        .iter()
        .flatten()
        .map(|&p| ticks / u128::from(p.max(1)))
        .sum();
    let events = steps + rows;
    let file = args.file.file.display();
    if rows > u128::from(args.max_rows) {
        return Err(bad_input(format!(
            "{file}: refused: the output interval {} s gives {rows} rows from {} s to {} s, \
             more than --max-rows {} (raise it, or give a longer --output-interval)",
            schedule.output_interval, schedule.start, schedule.stop, args.max_rows
        )));
    }
    if events > u128::from(args.max_events) {
        return Err(bad_input(format!(
            "{file}: refused: the schedule has {events} events from {} s to {} s (tick {} s), \
             more than --max-events {} (raise it if you mean it)",
            schedule.start, schedule.stop, schedule.tick, args.max_events
        )));
    }
    Ok(())
}

/// A name from a file, with its control characters escaped (and shortened), for `info`.
fn esc(name: &str) -> String {
    escape_control(&crate::text::shorten(name))
}

fn port_list(ports: &[Port]) -> String {
    let mut s = String::new();
    for (i, p) in ports.iter().enumerate() {
        if i > 0 {
            s.push_str(", ");
        }
        s.push_str(&esc(&p.name));
        if let Some(u) = &p.unit {
            let _ = write!(s, " [{}]", esc(u));
        }
    }
    if s.is_empty() {
        s.push('-');
    }
    s
}

fn seconds(r: Rational) -> String {
    if r.den() == 1 {
        format!("{r} s")
    } else {
        format!("{r} s = {} s", r.to_f64())
    }
}

/// `mrsim validate` and `mrsim info`: resolved and scheduled, no binary loaded; warnings
/// printed.
fn check(args: &FileArgs) -> Result<Checked, Failure> {
    let checked = builder(args).check().map_err(|e| failure(e, None))?;
    warn_all(&checked.validated.warnings);
    for w in &checked.schedule.warnings {
        let line = format!("{}: {w}", args.file.display());
        eprintln!("mrsim: warning: {}", printable_line(&line));
    }
    Ok(checked)
}

fn info(args: &FileArgs) -> Result<(), Failure> {
    let file = &args.file;
    let Checked {
        validated: loaded,
        schedule,
    } = check(args)?;
    let system = &loaded.system;
    let mut out = String::new();
    let _ = writeln!(out, "system `{}` ({})", esc(&system.name), file.display());
    let _ = writeln!(
        out,
        "start {}, stop {}, output interval {}",
        seconds(schedule.start),
        seconds(schedule.stop),
        seconds(schedule.output_interval)
    );
    let _ = writeln!(out, "components:");
    for (i, c) in system.components.iter().enumerate() {
        let rate = match c.rate {
            Rate::Continuous => "continuous".to_string(),
            Rate::Periodic(p) => format!("periodic, period {}", seconds(p)),
        };
        let (fmu, from) = loaded.components.get(i).map_or((String::new(), ""), |ci| {
            let shown = ci.fmu.shown.display().to_string();
            // FMI 3.0 FMUs say so, the interface they run with, and whether mrsim drives
            // their clocks in Event Mode.
            let shown = match ci.fmu.model.fmi3.as_deref() {
                Some(d) if d.scheduled => format!("{shown}, FMI 3.0 Scheduled Execution"),
                Some(d) if d.event_mode_used() => {
                    format!("{shown}, FMI 3.0 Co-Simulation, Event Mode")
                }
                Some(_) => format!("{shown}, FMI 3.0 Co-Simulation"),
                None => shown,
            };
            (shown, ci.rate_source.as_str())
        });
        let _ = writeln!(out, "  {}: {rate} (from {from}; {fmu})", esc(&c.name));
        let _ = writeln!(out, "    inputs:  {}", port_list(&c.inputs));
        let _ = writeln!(out, "    outputs: {}", port_list(&c.outputs));
        let params: Vec<Port> = c.parameters.iter().map(|(p, _)| p.clone()).collect();
        if !params.is_empty() {
            let _ = writeln!(out, "    parameters set: {}", port_list(&params));
        }
    }
    let _ = writeln!(out, "connections:");
    for conn in &system.connections {
        let (a, b) = (
            &system.components[conn.from.0],
            &system.components[conn.to.0],
        );
        let _ = writeln!(
            out,
            "  {}.{} -> {}.{}",
            esc(&a.name),
            esc(&a.outputs[conn.from.1].name),
            esc(&b.name),
            esc(&b.inputs[conn.to.1].name)
        );
    }
    let _ = writeln!(out, "tick: {}", seconds(schedule.tick));
    match schedule.hyperperiod {
        Some(h) => {
            let _ = writeln!(out, "hyperperiod: {}", seconds(h));
        }
        None => {
            let _ = writeln!(out, "hyperperiod: none (no periodic component)");
        }
    }
    let order: Vec<String> = schedule
        .order
        .iter()
        .map(|&c| esc(&system.components[c].name))
        .collect();
    let _ = writeln!(out, "visit order: {}", order.join(", "));
    // Step 1 port by port: which outputs each visit reads (a component may appear twice).
    let _ = writeln!(
        out,
        "outputs read at each instant, in order (feedthrough resolved per port):"
    );
    for v in &schedule.visits {
        let c = &system.components[v.component];
        if v.outputs.is_empty() {
            continue;
        }
        let names: Vec<&str> = v
            .outputs
            .iter()
            .map(|&o| c.outputs[o].name.as_str())
            .collect();
        let after = if v.inputs.is_empty() {
            String::new()
        } else {
            let ins: Vec<&str> = v
                .inputs
                .iter()
                .map(|&i| c.inputs[i].name.as_str())
                .collect();
            format!(" after setting {}", compact(&ins))
        };
        let _ = writeln!(out, "  {}: {}{after}", esc(&c.name), compact(&names));
    }
    let events = schedule.events(INFO_EVENTS);
    let _ = writeln!(
        out,
        "schedule of one hyperperiod ({} events{}): time [s] (tick): components stepping, in visit order",
        events.len(),
        if events.len() >= INFO_EVENTS {
            ", first ones only"
        } else {
            ""
        }
    );
    for (k, who) in &events {
        let names: Vec<String> = who
            .iter()
            .map(|&c| esc(&system.components[c].name))
            .collect();
        let rec = if schedule.is_output(*k) {
            " (recorded)"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "  {} ({k}): {}{rec}",
            schedule.time(*k),
            if names.is_empty() {
                "-".to_string()
            } else {
                names.join(", ")
            }
        );
    }
    // Names are escaped where they are written; paths and the rest here.
    for line in out.lines() {
        println!("{}", escape_control(line));
    }
    Ok(())
}

fn validate(args: &FileArgs) -> Result<(), Failure> {
    let file = &args.file;
    let Checked {
        validated: loaded,
        schedule,
    } = check(args)?;
    let system = &loaded.system;
    println!(
        "{}: ok: {} components, {} connections, tick {} s",
        escape_control(&file.display().to_string()),
        system.components.len(),
        system.connections.len(),
        schedule.tick
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signals_split_outside_brackets() {
        assert_eq!(
            split_signals("a.x, rb.R[1,2],camera.*,"),
            ["a.x", "rb.R[1,2]", "camera.*"]
        );
    }

    #[test]
    fn a_device_out_is_written_in_place_never_renamed_onto() {
        let null = StagedOutput::beside(Path::new("/dev/null"));
        assert!(null.direct);
        assert_eq!(null.temp(), Path::new("/dev/null"));
        assert_eq!(null.partial_path(), Path::new("/dev/null"));
        let file = StagedOutput::beside(Path::new("/nonexistent-dir/results.csv"));
        assert!(!file.direct);
        assert_ne!(file.temp(), Path::new("/nonexistent-dir/results.csv"));
    }

    #[test]
    fn usage_errors_exit_2() {
        let code = main_with_args(["mrsim", "run"].map(OsString::from));
        assert_eq!(code, ExitCode::from(2));
        let code = main_with_args(["mrsim", "--version"].map(OsString::from));
        assert_eq!(code, ExitCode::SUCCESS);
    }
}
