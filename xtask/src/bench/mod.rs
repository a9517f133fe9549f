//! `cargo xtask bench [--quick] [--sweep]`: release builds, generated first_order and summing_lag
//! systems, mrsim against FMPy and libcosim, robotenis against the monolithic loop, load/step
//! scaling (a first_order chain and a summing_lag DAG with up to ten inputs per component) and
//! `mrsim sweep run` at --jobs 1 and 2. Prints a markdown table and writes
//! target/bench/results.json (and results.md). `--sweep` runs the sweep part alone and writes
//! target/bench/sweep.md.
//!
//! Every timing is the median of several runs made in this one invocation, side by side, so
//! the ratios hold even on a busy machine; absolute times do not. A peer that cannot run
//! (no .venv, no taskset, a peer's own bug) becomes an `n/a: why` cell; mrsim failing is an error.
//!
//! - `systems`: the generated .ssd/.ssp files (chains, random DAGs).
//! - `peers`: running one peer (mrsim in-process or as a process, peers.py) and reading the
//!   JSON line it prints.
//! - `cases`: what is measured: parts (a), (b, c) and (d); `recording`: part (f).
//! - `sweep`: part (f), variants per second of `mrsim sweep run`.
//! - `results`: the measured data and target/bench/results.json.
//! - `report`: the markdown table and the targets.

mod cases;
mod peers;
mod recording;
mod report;
mod results;
mod sweep;
mod systems;

use std::fs;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::util::{exec, probe};
use crate::{Ctx, fmus, setup};

use results::Results;

/// The generated systems' step (first_order's and summing_lag's), s, and the same as an exact
/// fraction for mrsim.
const STEP_S: f64 = 0.0005;
const STEP: &str = "1/2000";

/// The peers of part (a), in table order.
pub const PEERS: [&str; 6] = [
    "mrsim in-process",
    "mrsim run (process)",
    "FMPy simulate_ssp",
    "FMPy FMU2Slave loop",
    "libcosim",
    "libcosim taskset -c 0",
];
/// Chains of part (a).
pub const CHAINS: [usize; 2] = [2, 10];
/// Recording variants of part (a).
pub const RECORDINGS: [&str; 2] = ["none", "csv 1 signal"];
/// Sizes of part (d).
pub const SIZES: [usize; 3] = [10, 100, 1000];
/// Topologies of part (d).
pub const TOPOLOGIES: [&str; 2] = ["chain", "random DAG"];
/// Inputs per component of the random DAG: summing_lag's u[1]..u[10].
pub const DAG_INPUTS: usize = 10;

/// `cargo xtask bench --recording`: part (f) alone (robotenis 1 min and 1 h), on the FMUs already in
/// target/fmus (`cargo xtask fmus`).
pub fn run_recording(ctx: &Ctx) -> Result<()> {
    build_mrsim(ctx)?;
    let dir = bench_dir(ctx)?;
    let release = ctx.target().join("release");
    let tools = Tools {
        mrsim: release.join("mrsim"),
        inprocess: release.join("examples").join("bench_inprocess"),
        monolithic: PathBuf::new(),
        python: Err("not used".into()),
        peers_py: PathBuf::new(),
        taskset: false,
        dir,
    };
    let fmu = ctx.fmu_dir().join("first_order.fmu");
    if !fmu.is_file() {
        bail!("{} is missing: run `cargo xtask fmus`", ctx.show(&fmu));
    }
    let md = recording::part_f(ctx, &tools, &fmu, 5, false)?;
    println!("{md}");
    let path = tools.dir.join("recording.md");
    fs::write(&path, &md).with_context(|| format!("cannot write {}", ctx.show(&path)))?;
    Ok(())
}

/// The release mrsim and its in-process bench example.
fn build_mrsim(ctx: &Ctx) -> Result<()> {
    exec(
        Command::new(&ctx.cargo)
            .args(["build", "--release", "-p", "mrsim", "--bin", "mrsim"])
            .args(["--example", "bench_inprocess"])
            .current_dir(&ctx.root),
    )
    .context("building mrsim (release) failed")
}

/// target/bench, with its `out` folder for the runs' results files.
fn bench_dir(ctx: &Ctx) -> Result<PathBuf> {
    let dir = ctx.target().join("bench");
    fs::create_dir_all(dir.join("out"))
        .with_context(|| format!("cannot create {}", ctx.show(&dir)))?;
    Ok(dir)
}

/// What the runs need: the binaries, python, the generated files.
struct Tools {
    mrsim: PathBuf,
    inprocess: PathBuf,
    monolithic: PathBuf,
    python: Result<PathBuf, String>,
    peers_py: PathBuf,
    taskset: bool,
    dir: PathBuf,
}

pub fn run(ctx: &Ctx, quick: bool, sweep_only: bool) -> Result<()> {
    let started = Instant::now();
    if sweep_only {
        return sweep_alone(ctx, quick);
    }
    setup::check()?;
    // Another FMU failing to package must not stop the first_order benchmarks; robotenis.ssp
    // may then be stale, so part (b) is skipped.
    let packaged = fmus::run(ctx).map(drop).map_err(|e| format!("{e:#}"));
    if let Err(e) = &packaged {
        eprintln!("bench: warning: `cargo xtask fmus` failed, robotenis is skipped: {e}");
    }
    build_mrsim(ctx)?;
    exec(
        Command::new(&ctx.cargo)
            .args(["build", "--release", "-p", "models"])
            .args(["--example", "closed_loop_bench"])
            .current_dir(&ctx.root),
    )
    .context("building the monolithic loop (release) failed")?;

    let dir = bench_dir(ctx)?;
    let release = ctx.target().join("release");
    let peers_py = dir.join("peers.py");
    fs::write(&peers_py, include_str!("peers.py"))
        .with_context(|| format!("cannot write {}", ctx.show(&peers_py)))?;
    let tools = Tools {
        mrsim: release.join("mrsim"),
        inprocess: release.join("examples").join("bench_inprocess"),
        monolithic: release.join("examples").join("closed_loop_bench"),
        python: find_python(ctx),
        peers_py,
        taskset: probe(Command::new("taskset").arg("--version")).is_some(),
        dir,
    };
    for bin in [&tools.mrsim, &tools.inprocess, &tools.monolithic] {
        if !bin.is_file() {
            bail!("{} is missing after the release build", ctx.show(bin));
        }
    }
    if let Err(why) = &tools.python {
        eprintln!("bench: warning: the Python peers are skipped: {why}");
    }
    let fmu = ctx.fmu_dir().join("first_order.fmu");
    if !fmu.is_file() {
        bail!("{} is missing after `cargo xtask fmus`", ctx.show(&fmu));
    }

    let (stop_s, reps) = if quick { (1.0, 3) } else { (10.0, 5) };
    let peers = cases::part_a(ctx, &tools, &fmu, stop_s, reps)?;
    let robotenis = cases::part_bc(ctx, &tools, if quick { 1.0 } else { 10.0 }, reps, &packaged)?;
    let scale_stop_s = 1.0;
    let lag = ctx.fmu_dir().join("summing_lag.fmu");
    if !lag.is_file() {
        bail!("{} is missing after `cargo xtask fmus`", ctx.show(&lag));
    }
    let scaling = cases::part_d(ctx, &tools, &fmu, &lag, scale_stop_s, reps)?;
    let rb_file = ctx.fmu_dir().join("robotenis.ssp");
    let rb = match &packaged {
        Ok(()) if rb_file.is_file() => Ok(rb_file.as_path()),
        Ok(()) => Err("robotenis.ssp missing".to_string()),
        Err(e) => Err(format!(
            "packaging the FMUs failed: {}",
            e.lines().last().unwrap_or("")
        )),
    };
    let sweep = sweep::part_e(ctx, &tools.mrsim, &tools.dir, &fmu, rb, stop_s, reps)?;
    let results = Results {
        machine: machine(),
        date: date(),
        quick,
        stop_s,
        reps,
        peers,
        robotenis,
        scale_stop_s,
        scaling,
        sweep: Some(sweep),
    };
    let mut md = report::table(&results);
    md.push_str(&recording::part_f(ctx, &tools, &fmu, reps, quick)?);
    println!("{md}");
    let json_path = tools.dir.join("results.json");
    fs::write(&json_path, results::json(&results)?)
        .with_context(|| format!("cannot write {}", ctx.show(&json_path)))?;
    let md_path = tools.dir.join("results.md");
    fs::write(&md_path, &md).with_context(|| format!("cannot write {}", ctx.show(&md_path)))?;
    eprintln!(
        "bench: wrote {} and {} in {:.0} s",
        ctx.show(&json_path),
        ctx.show(&md_path),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// `cargo xtask bench --sweep`: part (e) alone, on this machine's FMUs (target/fmus when
/// packaged, else the tests' native ones), printed and written to target/bench/sweep.md.
fn sweep_alone(ctx: &Ctx, quick: bool) -> Result<()> {
    exec(
        Command::new(&ctx.cargo)
            .args(["build", "--release", "-p", "mrsim", "--bin", "mrsim"])
            .current_dir(&ctx.root),
    )
    .context("building mrsim (release) failed")?;
    let mrsim = ctx.target().join("release").join("mrsim");
    let packaged = |name: &str| {
        let shipped = ctx.fmu_dir().join(name);
        if shipped.is_file() {
            return Ok(shipped);
        }
        fmu_packaging::testing::folder()
            .map(|d| d.join(name))
            .map_err(|e| format!("{name}: {e}"))
    };
    let fmu = packaged("first_order.fmu").map_err(anyhow::Error::msg)?;
    let rb = packaged("robotenis.ssp");
    let dir = ctx.target().join("bench");
    let (stop_s, reps) = if quick { (1.0, 3) } else { (10.0, 5) };
    let part = sweep::part_e(
        ctx,
        &mrsim,
        &dir,
        &fmu,
        rb.as_deref().map_err(Clone::clone),
        stop_s,
        reps,
    )?;
    let md = format!(
        "Benchmarks, sweep part ({}; {}).\n\n{}",
        date(),
        machine(),
        sweep::table(&part, reps)
    );
    println!("{md}");
    let md_path = dir.join("sweep.md");
    fs::write(&md_path, &md).with_context(|| format!("cannot write {}", ctx.show(&md_path)))?;
    eprintln!("bench: wrote {}", ctx.show(&md_path));
    Ok(())
}

fn date() -> String {
    probe(Command::new("date").args(["-u", "+%Y-%m-%d %H:%M UTC"]))
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|| "unknown date".into())
}

/// .venv/bin/python, else $BENCH_PYTHON, else why not.
fn find_python(ctx: &Ctx) -> Result<PathBuf, String> {
    let venv = ctx.root.join(".venv").join("bin").join("python");
    if venv.is_file() {
        return Ok(venv);
    }
    if let Some(p) = std::env::var_os("BENCH_PYTHON") {
        return Ok(PathBuf::from(p));
    }
    Err("no .venv (run `cargo xtask test` once to create it, or set BENCH_PYTHON)".into())
}

fn machine() -> String {
    let cpu = fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("model name"))
                .map(|v| v.trim_start_matches([' ', '\t', ':']).to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let os = probe(Command::new("uname").args(["-sr"]))
        .map(|s| s.trim().to_string())
        .unwrap_or_default();
    format!("{cpu}, {cores} cores available, {os}")
}
