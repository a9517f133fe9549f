//! One call from a system file to recorded columns in memory: what tests, benchmarks and
//! other Rust programs use instead of the CLI (same loader, schedule and runner).

use std::path::Path;

use crate::load::{self, ParamOverride};
use crate::rational::Rational;
use crate::recorder::{MemoryRecorder, select_signals};
use crate::runner::{RunOptions, RunStats, Runner};
use crate::schedule::{Algorithm, Schedule};

/// What to run: defaults as the CLI (`--stop` from the file, output interval = shortest period).
#[derive(Debug, Clone, Default)]
pub struct SimulateOptions {
    /// Stop time, s; `None` = the file's, else 1 s.
    pub stop: Option<Rational>,
    /// Output interval, s; `None` = the shortest period, else (stop - start)/500.
    pub output_interval: Option<Rational>,
    /// Algorithm.
    pub algorithm: Algorithm,
    /// Signals (names or globs); empty = every output.
    pub signals: Vec<String>,
    /// Parameter overrides, applied after the file's bindings.
    pub params: Vec<ParamOverride>,
}

/// Recorded columns and what the run did.
#[derive(Debug)]
pub struct Simulated {
    /// The recorded columns.
    pub results: MemoryRecorder,
    /// Counts of events, steps and samples.
    pub stats: RunStats,
    /// Warnings of the loader and the schedule, FMUs that asked to end the run, and the
    /// String outputs a default recording leaves out.
    pub warnings: Vec<String>,
}

/// Loads `path` (.ssd, .ssp or .fmu), runs it and returns the recorded columns. On failure the
/// message names the file and, for run errors, the component, FMI function and time.
pub fn simulate(path: &Path, options: &SimulateOptions) -> Result<Simulated, String> {
    let file = path.display();
    let loaded = load::load(path, &options.params).map_err(|e| e.to_string())?;
    let system = &loaded.system;
    let stop = options
        .stop
        .or(system.stop_time)
        .unwrap_or(Rational::integer(crate::cli::DEFAULT_STOP));
    let interval = match options.output_interval {
        Some(i) => i,
        None => crate::cli::default_interval(system, stop)
            .ok_or_else(|| format!("{file}: give an output interval"))?,
    };
    let schedule = Schedule::new(system, interval, stop, options.algorithm)
        .map_err(|e| format!("{file}: {e}"))?;
    let signals = select_signals(system, &options.signals).map_err(|e| format!("{file}: {e}"))?;
    let mut results = MemoryRecorder::default();
    let mut units = loaded.units;
    let stats = Runner::new(system, &schedule, &signals)
        .run(&mut units, &mut results, RunOptions::default())
        .map_err(|e| format!("{file}: simulation failed: {e}"))?;
    let mut warnings = loaded.warnings.clone();
    warnings.extend(schedule.warnings.iter().cloned());
    warnings.extend(stats.terminations.iter().map(|t| format!("{file}: {t}")));
    if options.signals.is_empty()
        && let Some(note) = crate::recorder::strings_left_out(system)
    {
        warnings.push(format!("{file}: {note}"));
    }
    Ok(Simulated {
        results,
        stats,
        warnings,
    })
}
