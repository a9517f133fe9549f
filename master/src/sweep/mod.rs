//! `mrsim sweep` (docs/sweeps.md): parameter sweeps and Monte Carlo runs of one system.
//!
//! A plan ([`plan`]) expands into numbered variants. Each variant runs in a process of its own
//! (`mrsim sweep run PLAN --index I --out DIR`: locally re-executed by `--jobs N`, or a task of
//! a Slurm array, a Kubernetes Indexed Job, an HTCondor cluster), which writes one row of the
//! table to `DIR/parts/I.csv` and its wall time to `DIR/parts/I.wall`. [`collect`] merges the
//! rows in index order into `DIR/summary.csv` and the times into `DIR/timings.csv`; a local
//! run ends with the same [`collect`], so its table and a scheduler's are the same bytes.

pub mod plan;

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use crate::recorder::{MemoryRecorder, push_field, select_signals};
use crate::simulation::{Error, Simulation};
use crate::text::printable_line;
use plan::{Metric, MetricKind, Plan, PlanError, TRACKING_ERROR, TRACKING_INPUTS, Variant};

/// First line of `DIR/manifest.txt`: the results folder's format.
const MANIFEST: &str = "mrsim sweep results 1";

/// A sweep failure: one line and its exit code (2 bad plan or arguments, 1 otherwise).
#[derive(Debug)]
pub struct SweepError {
    /// Exit code.
    pub code: u8,
    /// The line.
    pub message: String,
}

impl From<PlanError> for SweepError {
    fn from(e: PlanError) -> Self {
        Self {
            code: 2,
            message: e.to_string(),
        }
    }
}

fn io_error(path: &Path, e: std::io::Error) -> SweepError {
    SweepError {
        code: 1,
        message: format!("`{}`: {e}", path.display()),
    }
}

fn bad(message: String) -> SweepError {
    SweepError { code: 2, message }
}

/// Reads and parses the plan file.
pub fn load(file: &Path) -> Result<Plan, SweepError> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| bad(format!("`{}`: cannot read the plan: {e}", file.display())))?;
    Ok(plan::parse(file, &text)?)
}

/// The signals a run records: those the metrics read.
fn recorded_signals(plan: &Plan) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for m in &plan.metrics {
        let names: Vec<&str> = if m.signal == TRACKING_ERROR {
            TRACKING_INPUTS.to_vec()
        } else {
            vec![m.signal.as_str()]
        };
        for n in names {
            if !out.iter().any(|o| o == n) {
                out.push(n.to_string());
            }
        }
    }
    out
}

fn builder(plan: &Plan, variant: &Variant) -> crate::SimulationBuilder {
    let mut b = Simulation::builder(&plan.system).stop(plan.stop);
    if let Some(i) = plan.output_interval {
        b = b.output_interval(i);
    }
    for (name, value) in &plan.fixed {
        b = b.param(name, value);
    }
    for (p, value) in plan.parameters.iter().zip(&variant.values) {
        b = b.param(&p.name, value);
    }
    b.signals(recorded_signals(plan))
}

/// Checks the plan against its system before anything runs: the system loads and schedules,
/// every parameter of the first and last variants exists and takes its value, every metric's
/// signal is a variable of the system. The error names the plan file and the key.
pub fn validate(plan: &Plan, variants: &[Variant]) -> Result<(), SweepError> {
    let file = plan.file.display();
    let ends = [variants.first(), variants.last()];
    for v in ends.into_iter().flatten() {
        let checked = builder(plan, v)
            .signals(Vec::<String>::new())
            .check()
            .map_err(|e| {
                let key = key_of(plan, &e);
                bad(format!("{file}: {key}{e}"))
            })?;
        for m in &plan.metrics {
            let names: Vec<String> = if m.signal == TRACKING_ERROR {
                TRACKING_INPUTS.iter().map(|s| s.to_string()).collect()
            } else {
                vec![m.signal.clone()]
            };
            for n in names {
                if let Err(e) = select_signals(&checked.validated.system, std::slice::from_ref(&n))
                {
                    let i = plan.metrics.iter().position(|q| q == m).unwrap_or(0) + 1;
                    return Err(bad(format!(
                        "{file}: metric[{i}].signal: `{}`{}: {e}",
                        m.signal,
                        if m.signal == TRACKING_ERROR {
                            format!(" needs `{n}`")
                        } else {
                            String::new()
                        }
                    )));
                }
            }
        }
    }
    Ok(())
}

/// The plan key a load error is about, when the error names a parameter of the plan.
fn key_of(plan: &Plan, e: &Error) -> String {
    let text = e.to_string();
    if let Some(i) = plan
        .parameters
        .iter()
        .position(|p| text.contains(&format!("`{}`", p.name)) || text.contains(&p.name))
    {
        return format!("parameter[{}] ({}): ", i + 1, plan.parameters[i].name);
    }
    if let Some((n, _)) = plan.fixed.iter().find(|(n, _)| text.contains(n.as_str())) {
        return format!("fixed.\"{n}\": ");
    }
    "system: ".to_string()
}

/// How a variant ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// The run completed: one value per metric.
    Done(Vec<f64>),
    /// It failed: the exit class (`1` run failed, `2` bad input, `signal 11`) and the line.
    Failed {
        /// Exit class.
        exit: String,
        /// The error line.
        error: String,
    },
}

/// Runs one variant in this process and computes its metrics.
pub fn run_variant(plan: &Plan, variant: &Variant) -> Outcome {
    let run = || -> Result<MemoryRecorder, Error> {
        let mut sim = builder(plan, variant).build()?;
        sim.run()?;
        sim.into_recorder()
    };
    match run() {
        Ok(rec) => Outcome::Done(plan.metrics.iter().map(|m| metric(m, &rec)).collect()),
        Err(e) => Outcome::Failed {
            exit: e.exit_code().to_string(),
            error: printable_line(&e.to_string()),
        },
    }
}

/// The values of `m`'s signal at each sample (the derived [`TRACKING_ERROR`] computed).
fn signal_values(m: &Metric, rec: &MemoryRecorder) -> Vec<f64> {
    let col = |n: &str| rec.column(n).unwrap_or(&[]);
    if m.signal != TRACKING_ERROR {
        return col(&m.signal).to_vec();
    }
    // e = p* - R_CW (p_ball - (P + offset)), p* = (0, 0, 0.35), R_CW = diag(1, -1, -1),
    // offset = (0, 0, -0.05) (physics.md §6.3; tests/interop/test_every_master.py).
    let c: Vec<&[f64]> = TRACKING_INPUTS.iter().map(|n| col(n)).collect();
    let (p_star, r, offset) = ([0.0, 0.0, 0.35], [1.0, -1.0, -1.0], [0.0, 0.0, -0.05]);
    (0..rec.time.len())
        .map(|i| {
            (0..3)
                .map(|j| {
                    let e = p_star[j] - r[j] * (c[3 + j][i] - (c[j][i] + offset[j]));
                    e * e
                })
                .sum::<f64>()
                .sqrt()
        })
        .collect()
}

/// `m` over the samples at t >= `m.after`; NaN when there are none.
pub fn metric(m: &Metric, rec: &MemoryRecorder) -> f64 {
    let x = signal_values(m, rec);
    let t = &rec.time;
    let from = t.partition_point(|&ti| ti < m.after);
    let (t, x) = (&t[from..], &x[from.min(x.len())..]);
    if x.is_empty() {
        return f64::NAN;
    }
    let n = x.len() as f64;
    match m.kind {
        MetricKind::Rms => (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
        MetricKind::Max => x.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        MetricKind::Min => x.iter().copied().fold(f64::INFINITY, f64::min),
        MetricKind::MaxAbs => x.iter().fold(0.0, |a, v| a.max(v.abs())),
        MetricKind::Mean => x.iter().sum::<f64>() / n,
        MetricKind::Final => x[x.len() - 1],
        MetricKind::TimeAbove => t
            .windows(2)
            .zip(x)
            .filter(|(_, v)| **v > m.threshold)
            .map(|(w, _)| w[1] - w[0])
            .sum(),
    }
}

/// The table's header: index, the parameters, the metrics, status, exit, error.
pub fn header(plan: &Plan) -> String {
    let mut line = String::from("index");
    let names = plan.parameters.iter().map(|p| &p.name);
    for name in names.chain(plan.metrics.iter().map(|m| &m.name)) {
        line.push(',');
        push_field(&mut line, name);
    }
    line.push_str(",status,exit,error");
    line
}

/// One row of the table (no line end).
pub fn row(plan: &Plan, variant: &Variant, outcome: &Outcome) -> String {
    let mut line = variant.index.to_string();
    for v in &variant.values {
        line.push(',');
        push_field(&mut line, v);
    }
    match outcome {
        Outcome::Done(values) => {
            for &v in values {
                line.push(',');
                line.push_str(&plan::float_text(v));
            }
            line.push_str(",ok,0,");
        }
        Outcome::Failed { exit, error } => {
            line.push_str(&",".repeat(plan.metrics.len()));
            line.push_str(",failed,");
            push_field(&mut line, exit);
            line.push(',');
            push_field(&mut line, error);
        }
    }
    line
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so a
/// reader sees the old file or the whole new one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    let dir = dir.unwrap_or(Path::new("."));
    let mut tmp = tempfile::Builder::new()
        .prefix(".mrsim-sweep-")
        .tempfile_in(dir)
        .map_err(|e| io_error(dir, e))?;
    tmp.write_all(bytes).map_err(|e| io_error(path, e))?;
    tmp.persist(path).map_err(|e| io_error(path, e.error))?;
    Ok(())
}

fn parts(out: &Path) -> PathBuf {
    out.join("parts")
}

/// The manifest: the format, the number of variants, the header (written by every run of the
/// plan into `out`, the same bytes each time).
fn write_manifest(out: &Path, plan: &Plan, n: usize) -> Result<(), SweepError> {
    std::fs::create_dir_all(parts(out)).map_err(|e| io_error(&parts(out), e))?;
    let text = format!("{MANIFEST}\nvariants {n}\nheader {}\n", header(plan));
    write_atomic(&out.join("manifest.txt"), text.as_bytes())
}

/// Records variant `v`'s row and wall time under `out/parts/`.
fn write_part(
    out: &Path,
    plan: &Plan,
    v: &Variant,
    o: &Outcome,
    wall: f64,
) -> Result<(), SweepError> {
    let dir = parts(out);
    write_atomic(
        &dir.join(format!("{}.wall", v.index)),
        format!("{wall:.6}\n").as_bytes(),
    )?;
    write_atomic(
        &dir.join(format!("{}.csv", v.index)),
        format!("{}\n", row(plan, v, o)).as_bytes(),
    )
}

/// `mrsim sweep run PLAN --index I [--chunk K]`: variants I*K .. I*K+K-1 in this process.
/// Returns how many of them failed (each recorded in its part).
pub fn run_index(plan: &Plan, index: usize, chunk: usize, out: &Path) -> Result<usize, SweepError> {
    let variants = plan::expand(plan);
    let n = variants.len();
    let first = index.checked_mul(chunk).filter(|&f| f < n).ok_or_else(|| {
        bad(format!(
            "--index {index}: the plan has {n} variants, so with --chunk {chunk} the index is 0 to {}",
            n.div_ceil(chunk).saturating_sub(1)
        ))
    })?;
    write_manifest(out, plan, n)?;
    let mut failed = 0;
    for v in &variants[first..(first + chunk).min(n)] {
        let t0 = Instant::now();
        let o = run_variant(plan, v);
        failed += usize::from(matches!(o, Outcome::Failed { .. }));
        write_part(out, plan, v, &o, t0.elapsed().as_secs_f64())?;
    }
    Ok(failed)
}

/// What a local run did.
#[derive(Debug)]
pub struct Summary {
    /// Variants run.
    pub variants: usize,
    /// Of them failed.
    pub failed: usize,
    /// Wall time of the whole sweep, s.
    pub wall: f64,
}

/// `mrsim sweep run PLAN --jobs N --out DIR`: every variant, `jobs` at a time, each in a child
/// process `exe sweep run PLAN --index I --out DIR`; then [`collect`].
pub fn run_local(
    exe: &Path,
    plan: &Plan,
    jobs: usize,
    out: &Path,
    progress: bool,
) -> Result<Summary, SweepError> {
    let variants = plan::expand(plan);
    validate(plan, &variants)?;
    let n = variants.len();
    // A fresh table: no part of an earlier run may be collected into this one.
    let dir = parts(out);
    if dir.exists() {
        std::fs::remove_dir_all(&dir).map_err(|e| io_error(&dir, e))?;
    }
    write_manifest(out, plan, n)?;
    let bar = progress.then(|| {
        let bar = indicatif::ProgressBar::new(n as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} variants, {msg} failed, {elapsed} elapsed, {eta} left",
        ) {
            bar.set_style(style);
        }
        bar.set_message("0");
        bar
    });
    let next = AtomicUsize::new(0);
    let failed = AtomicUsize::new(0);
    let t0 = Instant::now();
    let errors = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, n.max(1)) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(v) = variants.get(i) else { break };
                    match run_child(exe, plan, v, out) {
                        Ok(ok) => {
                            if !ok {
                                failed.fetch_add(1, Ordering::SeqCst);
                            }
                        }
                        Err(e) => errors.lock().unwrap_or_else(|e| e.into_inner()).push(e),
                    }
                    if let Some(bar) = &bar {
                        bar.inc(1);
                        bar.set_message(failed.load(Ordering::SeqCst).to_string());
                    }
                }
            });
        }
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    if let Some(e) = errors.into_inner().unwrap_or_default().into_iter().next() {
        return Err(e);
    }
    collect(out)?;
    Ok(Summary {
        variants: n,
        failed: failed.into_inner(),
        wall: t0.elapsed().as_secs_f64(),
    })
}

/// Runs variant `v` in a child process; when the child left no part (it crashed, was killed),
/// records the failure from its exit status and last error line. `Ok(false)`: it failed.
fn run_child(exe: &Path, plan: &Plan, v: &Variant, out: &Path) -> Result<bool, SweepError> {
    let t0 = Instant::now();
    let output = Command::new(exe)
        .args(["sweep", "run"])
        .arg(&plan.file)
        .arg("--index")
        .arg(v.index.to_string())
        .arg("--out")
        .arg(out)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .map_err(|e| io_error(exe, e))?;
    let part = parts(out).join(format!("{}.csv", v.index));
    if part.exists() {
        return Ok(output.status.success());
    }
    let stderr = String::from_utf8_lossy(&output.stderr);
    let last = stderr
        .lines()
        .rev()
        .find(|l| l.starts_with("mrsim: error: "));
    let (exit, error) = exit_class(&output.status);
    let error = last
        .map(|l| l.trim_start_matches("mrsim: error: ").to_string())
        .unwrap_or(error);
    let o = Outcome::Failed { exit, error };
    write_part(out, plan, v, &o, t0.elapsed().as_secs_f64())?;
    Ok(false)
}

/// The exit class of a child that wrote no part: its code, or the signal that killed it.
fn exit_class(status: &std::process::ExitStatus) -> (String, String) {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (_, Some(sig)) => (
            format!("signal {sig}"),
            format!(
                "the variant's process was killed by signal {sig} ({})",
                crate::guard::signal_name(sig)
            ),
        ),
        (Some(c), _) => (c.to_string(), format!("the variant's process exited {c}")),
        (None, None) => ("unknown".into(), "the variant's process ended".into()),
    }
}

/// What [`collect`] found.
#[derive(Debug)]
pub struct Collected {
    /// Rows in the table.
    pub variants: usize,
    /// Rows with status `failed`.
    pub failed: usize,
    /// Indices with no part (status `missing`).
    pub missing: Vec<usize>,
}

/// `mrsim sweep collect DIR`: `DIR/summary.csv` from the parts, one row per variant in index
/// order (a variant with no part gets status `missing`), and `DIR/timings.csv` (index,wall_s),
/// each written atomically. The table holds no time of day or wall time, so the same plan run
/// anywhere gives the same bytes.
pub fn collect(out: &Path) -> Result<Collected, SweepError> {
    let manifest_path = out.join("manifest.txt");
    let manifest = std::fs::read_to_string(&manifest_path).map_err(|e| {
        bad(format!(
            "`{}`: not a sweep results folder (no manifest.txt: {e})",
            out.display()
        ))
    })?;
    let mut lines = manifest.lines();
    let not_ours = || {
        bad(format!(
            "`{}`: not a manifest mrsim wrote",
            manifest_path.display()
        ))
    };
    if lines.next() != Some(MANIFEST) {
        return Err(not_ours());
    }
    let n: usize = lines
        .next()
        .and_then(|l| l.strip_prefix("variants "))
        .and_then(|l| l.parse().ok())
        .ok_or_else(not_ours)?;
    let header = lines
        .next()
        .and_then(|l| l.strip_prefix("header "))
        .ok_or_else(not_ours)?;
    let columns = header.split(',').count();
    let mut table = format!("{header}\n");
    let mut timings = String::from("index,wall_s\n");
    let (mut failed, mut missing) = (0, Vec::new());
    for i in 0..n {
        let dir = parts(out);
        match std::fs::read_to_string(dir.join(format!("{i}.csv"))) {
            Ok(text) => {
                if !text.starts_with(&format!("{i},")) || !text.ends_with('\n') {
                    return Err(SweepError {
                        code: 1,
                        message: format!(
                            "`{}`: not row {i} of this sweep",
                            dir.join(format!("{i}.csv")).display()
                        ),
                    });
                }
                if text.contains(",failed,") {
                    failed += 1;
                }
                table.push_str(&text);
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                missing.push(i);
                // index, the parameter and metric columns empty, status, exit, error.
                let _ = writeln!(
                    table,
                    "{i}{},missing,,no result (the task did not run or did not finish)",
                    ",".repeat(columns - 4)
                );
            }
            Err(e) => return Err(io_error(&dir.join(format!("{i}.csv")), e)),
        }
        if let Ok(w) = std::fs::read_to_string(dir.join(format!("{i}.wall"))) {
            let _ = writeln!(timings, "{i},{}", w.trim());
        }
    }
    write_table(out, &table)?;
    write_atomic(&out.join("timings.csv"), timings.as_bytes())?;
    Ok(Collected {
        variants: n,
        failed,
        missing,
    })
}

/// Writes the summary table: summary.csv, and the same table typed as summary.parquet.
fn write_table(out: &Path, csv: &str) -> Result<(), SweepError> {
    write_atomic(&out.join("summary.csv"), csv.as_bytes())?;
    let path = out.join("summary.parquet");
    let mut reader = csv::ReaderBuilder::new().from_reader(csv.as_bytes());
    let cells = |r: csv::StringRecord| r.iter().map(str::to_string).collect::<Vec<_>>();
    let parsed = reader.headers().cloned().and_then(|h| {
        let rows = reader
            .records()
            .map(|r| r.map(cells))
            .collect::<Result<Vec<_>, _>>()?;
        Ok((cells(h), rows))
    });
    let bytes = parsed
        .map_err(|e| e.to_string())
        .and_then(|(header, rows)| crate::parquet_file::table_bytes(&header, &rows))
        .map_err(|e| SweepError {
            code: 1,
            message: format!("`{}`: cannot write the table: {e}", path.display()),
        })?;
    write_atomic(&path, &bytes)
}

/// `mrsim sweep plan PLAN --slurm`: an sbatch script of a job array whose task `i` runs
/// variants `i*chunk ..`; `tasks` limits how many run at once (`%M`). Paths are absolute, so
/// the script runs from any folder of the cluster's shared file system.
pub fn slurm_script(
    exe: &Path,
    plan: &Plan,
    out: &Path,
    tasks: Option<usize>,
    chunk: usize,
) -> Result<String, SweepError> {
    let n = plan::variant_count(plan).unwrap_or(0);
    let array = n.div_ceil(chunk);
    let abs = |p: &Path| std::path::absolute(p).map_err(|e| io_error(p, e));
    let (exe, file, out) = (abs(exe)?, abs(&plan.file)?, abs(out)?);
    let quote = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', "'\\''"));
    let limit = tasks.map_or(String::new(), |m| format!("%{m}"));
    Ok(format!(
        "#!/bin/sh\n\
         # mrsim sweep: {n} variants of {plan_file}, {chunk} per task (docs/sweeps.md).\n\
         # Submit: sbatch {script}; then: mrsim sweep collect {out_q}\n\
         #SBATCH --job-name=mrsim-sweep\n\
         #SBATCH --array=0-{last}{limit}\n\
         #SBATCH --ntasks=1\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --output={slurm_out}/%A_%a.out\n\
         exec {exe} sweep run {file} --index \"$SLURM_ARRAY_TASK_ID\" --chunk {chunk} --out {out_q}\n",
        plan_file = plan.file.display(),
        script = quote(&out.join("sweep.sbatch")),
        last = array.saturating_sub(1),
        slurm_out = out.join("slurm").display(),
        exe = quote(&exe),
        file = quote(&file),
        out_q = quote(&out),
    ))
}

/// Writes `DIR/sweep.sbatch` and the manifest; returns the script's path.
pub fn write_slurm(
    exe: &Path,
    plan: &Plan,
    out: &Path,
    tasks: Option<usize>,
    chunk: usize,
) -> Result<PathBuf, SweepError> {
    let variants = plan::expand(plan);
    validate(plan, &variants)?;
    write_manifest(out, plan, variants.len())?;
    std::fs::create_dir_all(out.join("slurm")).map_err(|e| io_error(&out.join("slurm"), e))?;
    let script = slurm_script(exe, plan, out, tasks, chunk)?;
    let path = out.join("sweep.sbatch");
    write_atomic(&path, script.as_bytes())?;
    Ok(path)
}

/// `mrsim sweep plot SUMMARY.csv --x COLUMN --y COLUMN --out FILE.png`: metric `y` of the
/// rows with status `ok` against parameter `x` (median, quartiles, extremes, every run).
pub fn plot(summary: &Path, x: &str, y: &str, out: &Path) -> Result<usize, SweepError> {
    let shown = summary.display();
    if !out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        return Err(bad(format!(
            "--out `{}`: the plot is a .png file",
            out.display()
        )));
    }
    let mut reader = csv::Reader::from_path(summary)
        .map_err(|e| bad(format!("`{shown}`: cannot read the table: {e}")))?;
    let head = reader
        .headers()
        .map_err(|e| bad(format!("`{shown}`: {e}")))?
        .clone();
    let column = |name: &str| {
        head.iter().position(|h| h == name).ok_or_else(|| {
            bad(format!(
                "`{shown}`: no column `{name}` (columns: {})",
                head.iter().collect::<Vec<_>>().join(", ")
            ))
        })
    };
    let (xi, yi, si) = (column(x)?, column(y)?, column("status")?);
    let mut groups: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut runs = 0;
    for record in reader.records() {
        let r = record.map_err(|e| bad(format!("`{shown}`: {e}")))?;
        if r.get(si) != Some("ok") {
            continue;
        }
        let line = r.position().map_or(0, |p| p.line());
        let number = |j: usize, name: &str| {
            r.get(j)
                .and_then(|v| v.parse::<f64>().ok())
                .ok_or_else(|| bad(format!("`{shown}`: line {line}: `{name}` is not a number")))
        };
        let (xv, yv) = (number(xi, x)?, number(yi, y)?);
        // A metric over no samples is NaN: nothing to draw.
        if !(xv.is_finite() && yv.is_finite()) {
            continue;
        }
        runs += 1;
        match groups.iter_mut().find(|(g, _)| *g == xv) {
            Some((_, v)) => v.push(yv),
            None => groups.push((xv, vec![yv])),
        }
    }
    if groups.is_empty() {
        return Err(bad(format!(
            "`{shown}`: no row with status ok and finite `{x}` and `{y}`"
        )));
    }
    groups.sort_by(|a, b| a.0.total_cmp(&b.0));
    let title = format!("{y} against {x} ({runs} runs)");
    crate::plot::plot_spread(out, &title, x, y, &groups).map_err(|e| SweepError {
        code: 1,
        message: e.to_string(),
    })?;
    Ok(runs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recorder::Signal;
    use crate::system::VarType;

    fn rec(time: &[f64], cols: &[(&str, &[f64])]) -> MemoryRecorder {
        MemoryRecorder {
            signals: cols
                .iter()
                .map(|(n, _)| Signal {
                    name: n.to_string(),
                    component: 0,
                    source: crate::recorder::Source::Output(0),
                    ty: VarType::Real,
                    unit: None,
                })
                .collect(),
            time: time.to_vec(),
            columns: cols.iter().map(|(_, c)| c.to_vec()).collect(),
            strings: Vec::new(),
            finished: true,
        }
    }

    fn m(kind: MetricKind, after: f64, threshold: f64) -> Metric {
        Metric {
            name: "m".into(),
            kind,
            signal: "a.y".into(),
            after,
            threshold,
        }
    }

    #[test]
    fn metrics_over_the_samples_after_t0() {
        let r = rec(
            &[0.0, 0.5, 1.0, 1.5, 2.0],
            &[("a.y", &[9.0, 3.0, -4.0, 1.0, 2.0])],
        );
        assert_eq!(
            metric(&m(MetricKind::Rms, 0.5, 0.0), &r),
            (30.0f64 / 4.0).sqrt()
        );
        assert_eq!(metric(&m(MetricKind::Max, 0.5, 0.0), &r), 3.0);
        assert_eq!(metric(&m(MetricKind::Max, 0.0, 0.0), &r), 9.0);
        assert_eq!(metric(&m(MetricKind::Min, 0.0, 0.0), &r), -4.0);
        assert_eq!(metric(&m(MetricKind::MaxAbs, 0.6, 0.0), &r), 4.0);
        assert_eq!(metric(&m(MetricKind::Mean, 0.5, 0.0), &r), 0.5);
        assert_eq!(metric(&m(MetricKind::Final, 0.0, 0.0), &r), 2.0);
        // Above 1.5 at 0 (held to 0.5) and 0.5 (to 1.0); the last sample holds no interval.
        assert_eq!(metric(&m(MetricKind::TimeAbove, 0.0, 1.5), &r), 1.0);
        assert!(metric(&m(MetricKind::Rms, 3.0, 0.0), &r).is_nan());
    }

    #[test]
    fn tracking_error_is_the_camera_frame_error_norm() {
        // Ball exactly at p* in the camera frame: p_ball = P + offset + R_CW p*.
        let (p, b) = ([0.1, 0.2, -0.8], [0.1, 0.2, -0.8 - 0.05 - 0.35]);
        let cols: Vec<(&str, &[f64])> = vec![
            ("delta.P[1]", std::slice::from_ref(&p[0])),
            ("delta.P[2]", std::slice::from_ref(&p[1])),
            ("delta.P[3]", std::slice::from_ref(&p[2])),
            ("ball.p[1]", std::slice::from_ref(&b[0])),
            ("ball.p[2]", std::slice::from_ref(&b[1])),
            ("ball.p[3]", std::slice::from_ref(&b[2])),
        ];
        let mut mm = m(MetricKind::Final, 0.0, 0.0);
        mm.signal = TRACKING_ERROR.into();
        assert!(metric(&mm, &rec(&[0.0], &cols)).abs() < 1e-15);
        // 3 cm off in x and 4 cm in camera z: |e| = 5 cm.
        let b2 = [0.13, 0.2, -0.8 - 0.05 - 0.35 + 0.04];
        let cols2: Vec<(&str, &[f64])> = cols
            .iter()
            .enumerate()
            .map(|(k, (n, c))| {
                (
                    *n,
                    if k < 3 {
                        *c
                    } else {
                        std::slice::from_ref(&b2[k - 3])
                    },
                )
            })
            .collect();
        assert!((metric(&mm, &rec(&[0.0], &cols2)) - 0.05).abs() < 1e-12);
    }

    #[test]
    fn rows_quote_fields_and_leave_failed_metrics_empty() {
        let plan = plan::parse(
            Path::new("p.toml"),
            "system = \"s.ssd\"\nstop = 1\n[[parameter]]\nname = \"a.s\"\nvalues = [\"x,y\"]\n\
             [[metric]]\nname = \"m1\"\nkind = \"max\"\nsignal = \"a.y\"\n\
             [[metric]]\nname = \"m2\"\nkind = \"min\"\nsignal = \"a.y\"\n",
        )
        .unwrap();
        let v = &plan::expand(&plan)[0];
        assert_eq!(header(&plan), "index,a.s,m1,m2,status,exit,error");
        assert_eq!(
            row(&plan, v, &Outcome::Done(vec![0.5, 1e-20])),
            "0,\"x,y\",0.5,1e-20,ok,0,"
        );
        let failed = Outcome::Failed {
            exit: "1".into(),
            error: "s.ssd: simulation failed: \"a\", at t = 1 s".into(),
        };
        assert_eq!(
            row(&plan, v, &failed),
            "0,\"x,y\",,,failed,1,\"s.ssd: simulation failed: \"\"a\"\", at t = 1 s\""
        );
    }
}
