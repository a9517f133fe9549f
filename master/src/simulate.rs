//! One call from a system file to recorded columns in memory: a convenience over
//! [`Simulation`] with the CLI's defaults (same loader, schedule and runner).

use std::path::Path;

use crate::load::ParamOverride;
use crate::rational::Rational;
use crate::recorder::MemoryRecorder;
use crate::runner::RunStats;
use crate::schedule::Algorithm;
use crate::simulation::{Error, Simulation};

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
/// error names the file and, for run errors, the component, FMI function and time.
pub fn simulate(path: &Path, options: &SimulateOptions) -> Result<Simulated, Error> {
    let mut builder = Simulation::builder(path)
        .algorithm(options.algorithm)
        .signals(options.signals.iter().cloned());
    if let Some(stop) = options.stop {
        builder = builder.stop(stop);
    }
    if let Some(interval) = options.output_interval {
        builder = builder.output_interval(interval);
    }
    for p in &options.params {
        builder = builder.param_override(p.clone());
    }
    let mut sim = builder.build()?;
    let stats = sim.run()?;
    let file = path.display();
    let mut warnings = sim.warnings().to_vec();
    warnings.extend(stats.terminations.iter().map(|t| format!("{file}: {t}")));
    warnings.extend(sim.note().map(str::to_string));
    Ok(Simulated {
        results: sim.into_recorder()?,
        stats,
        warnings,
    })
}
