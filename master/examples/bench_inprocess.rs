//! Times mrsim through its library, for `cargo xtask bench`: load (parse, extract,
//! instantiate), schedule (`Simulation` built from the loaded system), then the simulation
//! call `Simulation::run` alone.
//!
//! ```text
//! bench_inprocess SYSTEM --stop S --interval I [--csv OUT --signals a.y,b.y] [--reps N]
//! ```
//! Without `--csv` the recorder is a null one with no signals; an OUT ending in `.parquet` is
//! written as Parquet. Each repetition loads the
//! system afresh (FMU instances cannot be rewound). Prints one JSON object on stdout:
//! `{"load_s":[..],"schedule_s":[..],"run_s":[..],"steps":N,"events":N,"samples":N,
//! "components":N,"vmhwm_kb":N}`; on any failure, one line on stderr and exit code 1 (2 for
//! bad arguments).

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use mrsim::Simulation;
use mrsim::load;
use mrsim::parquet_file::ParquetRecorder;
use mrsim::rational::Rational;
use mrsim::recorder::{CsvRecorder, RecordError, Recorder, Signal};
use mrsim::runner::RunStats;
use mrsim::schedule::Algorithm;

/// Accepts everything, keeps nothing.
struct NullRecorder;

impl Recorder for NullRecorder {
    fn start(&mut self, _: &[Signal]) -> Result<(), RecordError> {
        Ok(())
    }
    fn sample(&mut self, _: f64, values: &[f64], _: &[String]) -> Result<(), RecordError> {
        std::hint::black_box(values);
        Ok(())
    }
    fn finish(&mut self) -> Result<(), RecordError> {
        Ok(())
    }
}

struct Args {
    system: PathBuf,
    stop: Rational,
    interval: Rational,
    csv: Option<PathBuf>,
    signals: Vec<String>,
    reps: usize,
}

fn parse_args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let (mut system, mut stop, mut interval, mut csv, mut signals, mut reps) =
        (None, None, None, None, Vec::new(), 1usize);
    let rational = |flag: &str, v: Option<String>| -> Result<Rational, String> {
        let v = v.ok_or(format!("{flag} needs a value"))?;
        Rational::parse(&v).map_err(|e| format!("{flag} `{v}`: {e}"))
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--stop" => stop = Some(rational("--stop", it.next())?),
            "--interval" => interval = Some(rational("--interval", it.next())?),
            "--csv" => csv = Some(PathBuf::from(it.next().ok_or("--csv needs a path")?)),
            "--signals" => {
                let v = it.next().ok_or("--signals needs a list")?;
                signals = v.split(',').map(str::to_string).collect();
            }
            "--reps" => {
                let v = it.next().ok_or("--reps needs a count")?;
                reps = v
                    .parse()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or(format!("--reps `{v}`: not a positive integer"))?;
            }
            flag if flag.starts_with("--") => return Err(format!("unknown option `{flag}`")),
            file if system.is_none() => system = Some(PathBuf::from(file)),
            extra => return Err(format!("unexpected argument `{extra}`")),
        }
    }
    Ok(Args {
        system: system.ok_or("give the system file")?,
        stop: stop.ok_or("give --stop")?,
        interval: interval.ok_or("give --interval")?,
        csv,
        signals,
        reps,
    })
}

/// Peak resident set size of this process, kB (VmHWM), or 0 where /proc is missing.
fn vmhwm_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        })
        .unwrap_or(0)
}

/// One repetition: (load s, schedule s, run s, stats, components).
fn once(args: &Args) -> Result<(f64, f64, f64, RunStats, usize), String> {
    let t0 = Instant::now();
    let loaded = load::load(&args.system, &[]).map_err(|e| e.to_string())?;
    let t1 = Instant::now();
    let builder = Simulation::from_loaded(loaded)
        .stop(args.stop)
        .output_interval(args.interval)
        .algorithm(Algorithm::SampleHold);
    let csv = args.csv.clone();
    let mut sim = if args.csv.is_some() {
        builder.signals(args.signals.iter().cloned())
    } else {
        builder.record_none()
    }
    .build_with_recorder(
        |system, schedule| -> Result<Box<dyn Recorder>, RecordError> {
            Ok(match &csv {
                Some(p) if p.extension().is_some_and(|e| e == "parquet") => Box::new(
                    ParquetRecorder::create(p, system, schedule.tick, schedule.start)?,
                ),
                Some(p) => Box::new(CsvRecorder::create(p)?),
                None => Box::new(NullRecorder),
            })
        },
    )
    .map_err(|e| e.to_string())?;
    let t2 = Instant::now();
    // The error names the file: `FILE: simulation failed: ...`.
    let stats = sim.run().map_err(|e| e.to_string())?;
    let t3 = Instant::now();
    Ok((
        (t1 - t0).as_secs_f64(),
        (t2 - t1).as_secs_f64(),
        (t3 - t2).as_secs_f64(),
        stats,
        sim.system().components.len(),
    ))
}

fn list(xs: &[f64]) -> String {
    let items: Vec<String> = xs.iter().map(|x| format!("{x:e}")).collect();
    format!("[{}]", items.join(","))
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("bench_inprocess: error: {e}");
            return ExitCode::from(2);
        }
    };
    let (mut load_s, mut sched_s, mut run_s) = (Vec::new(), Vec::new(), Vec::new());
    let mut stats = RunStats::default();
    let mut components = 0;
    for _ in 0..args.reps {
        match once(&args) {
            Ok((l, s, r, st, n)) => {
                components = n;
                load_s.push(l);
                sched_s.push(s);
                run_s.push(r);
                stats = st;
            }
            Err(e) => {
                eprintln!("bench_inprocess: error: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    println!(
        "{{\"load_s\":{},\"schedule_s\":{},\"run_s\":{},\"steps\":{},\"events\":{},\"samples\":{},\"components\":{components},\"vmhwm_kb\":{}}}",
        list(&load_s),
        list(&sched_s),
        list(&run_s),
        stats.steps,
        stats.events,
        stats.samples,
        vmhwm_kb()
    );
    ExitCode::SUCCESS
}
