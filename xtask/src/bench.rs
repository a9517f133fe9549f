//! `cargo xtask bench [--quick]`: release builds, generated first_order and summing_lag systems,
//! mrsim against FMPy and libcosim, robotenis against the monolithic loop, and load/step scaling
//! (a first_order chain and a summing_lag DAG with up to ten inputs per component). Prints a
//! markdown table and writes target/bench/results.json (and results.md).
//!
//! Every timing is the median of several runs made in this one invocation, side by side, so
//! the ratios hold even on a busy machine; absolute times do not. A peer that cannot run
//! (no .venv, no taskset, a peer's own bug) becomes an `n/a: why` cell; mrsim failing is an error.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::util::{exec, probe, shown};
use crate::{Ctx, fmus, setup};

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

/// Targets (issue 10).
const TARGET_US_PER_STEP_CHAIN2: f64 = 0.1;
const TARGET_TAX: f64 = 1.25;
const TARGET_RTF: f64 = 200.0;
const TARGET_LOAD_1000_S: f64 = 2.0;

/// The measured times of one cell, or why there are none.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Ok { runs_s: Vec<f64>, note: String },
    NotAvailable(String),
}

impl Outcome {
    pub fn median(&self) -> Option<f64> {
        match self {
            Outcome::Ok { runs_s, .. } => median(runs_s),
            Outcome::NotAvailable(_) => None,
        }
    }
}

fn median(xs: &[f64]) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    Some(if v.len() % 2 == 1 {
        v[m]
    } else {
        (v[m - 1] + v[m]) / 2.0
    })
}

/// One row of part (a).
#[derive(Debug, Clone)]
pub struct PeerRow {
    pub components: usize,
    pub recording: &'static str,
    pub peer: &'static str,
    /// System steps (communication points), not doStep calls.
    pub steps: u64,
    pub outcome: Outcome,
}

/// Parts (b) and (c).
#[derive(Debug, Clone)]
pub struct Robotenis {
    pub stop_s: f64,
    pub mrsim: Outcome,
    pub monolithic: Outcome,
    pub vmhwm_kb: Option<u64>,
}

/// One row of part (d).
#[derive(Debug, Clone)]
pub struct ScaleRow {
    pub topology: &'static str,
    pub components: usize,
    pub connections: usize,
    pub steps: u64,
    pub load: Outcome,
    pub run: Outcome,
    pub vmhwm_kb: Option<u64>,
}

/// Everything one `cargo xtask bench` measured.
#[derive(Debug, Clone)]
pub struct Results {
    pub machine: String,
    pub date: String,
    pub quick: bool,
    pub stop_s: f64,
    pub reps: usize,
    pub peers: Vec<PeerRow>,
    pub robotenis: Robotenis,
    pub scale_stop_s: f64,
    pub scaling: Vec<ScaleRow>,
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

pub fn run(ctx: &Ctx, quick: bool) -> Result<()> {
    let started = Instant::now();
    setup::check()?;
    // Another FMU failing to package must not stop the first_order benchmarks; robotenis.ssp
    // may then be stale, so part (b) is skipped.
    let packaged = fmus::run(ctx).map(drop).map_err(|e| format!("{e:#}"));
    if let Err(e) = &packaged {
        eprintln!("bench: warning: `cargo xtask fmus` failed, robotenis is skipped: {e}");
    }
    exec(
        Command::new(&ctx.cargo)
            .args(["build", "--release", "-p", "mrsim", "--bin", "mrsim"])
            .args(["--example", "bench_inprocess"])
            .current_dir(&ctx.root),
    )
    .context("building mrsim (release) failed")?;
    exec(
        Command::new(&ctx.cargo)
            .args(["build", "--release", "-p", "models"])
            .args(["--example", "closed_loop_bench"])
            .current_dir(&ctx.root),
    )
    .context("building the monolithic loop (release) failed")?;

    let dir = ctx.target().join("bench");
    fs::create_dir_all(dir.join("out"))
        .with_context(|| format!("cannot create {}", ctx.show(&dir)))?;
    let release = ctx.target().join("release");
    let peers_py = dir.join("peers.py");
    fs::write(&peers_py, include_str!("bench/peers.py"))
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
    let peers = part_a(ctx, &tools, &fmu, stop_s, reps)?;
    let robotenis = part_bc(ctx, &tools, if quick { 1.0 } else { 10.0 }, reps, &packaged)?;
    let scale_stop_s = 1.0;
    let lag = ctx.fmu_dir().join("summing_lag.fmu");
    if !lag.is_file() {
        bail!("{} is missing after `cargo xtask fmus`", ctx.show(&lag));
    }
    let scaling = part_d(ctx, &tools, &fmu, &lag, scale_stop_s, reps)?;
    let results = Results {
        machine: machine(),
        date: probe(Command::new("date").args(["-u", "+%Y-%m-%d %H:%M UTC"]))
            .map(|s| s.trim().to_string())
            .unwrap_or_else(|| "unknown date".into()),
        quick,
        stop_s,
        reps,
        peers,
        robotenis,
        scale_stop_s,
        scaling,
    };
    let md = table(&results);
    println!("{md}");
    let json_path = tools.dir.join("results.json");
    fs::write(&json_path, json(&results))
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

// ---------------------------------------------------------------- systems

/// A connection `(from, to, k)`: c{from}.y -> the k-th input connector of c{to}.
pub type Edge = (usize, usize, usize);

/// An .ssd of `n` first_order instances c0..c{n-1} at 0.5 ms with `edges` (from, to) as
/// y -> u, carrying both mrsim's exact rate and libcosim's base step.
pub fn ssd(name: &str, n: usize, edges: &[(usize, usize)], source: &str) -> String {
    let edges: Vec<Edge> = edges.iter().map(|&(a, b)| (a, b, 0)).collect();
    system(name, n, &["u".to_string()], &edges, source)
}

/// summing_lag's input connectors: u[1]..u[10].
pub fn dag_inputs() -> Vec<String> {
    (1..=DAG_INPUTS).map(|k| format!("u[{k}]")).collect()
}

/// An .ssd of `n` instances of `source` (input connectors `inputs`, output `y`) at 0.5 ms
/// with `edges`, carrying both mrsim's exact rate and libcosim's base step.
pub fn system(name: &str, n: usize, inputs: &[String], edges: &[Edge], source: &str) -> String {
    let mut s = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:dc="urn:delta-cosim:ssp:rate" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="{name}">
  <ssd:System name="{name}">
    <ssd:Elements>
"#
    );
    let connectors: String = inputs
        .iter()
        .map(|u| {
            format!(
                "          <ssd:Connector name=\"{u}\" kind=\"input\"><ssc:Real/></ssd:Connector>\n"
            )
        })
        .collect();
    for i in 0..n {
        let _ = write!(
            s,
            r#"      <ssd:Component name="c{i}" source="{source}">
        <ssd:Connectors>
{connectors}          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:Annotations>
          <ssc:Annotation type="org.delta-cosim.rate"><dc:Rate period="{STEP}"/></ssc:Annotation>
        </ssd:Annotations>
      </ssd:Component>
"#
        );
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for &(a, b, k) in edges {
        let u = &inputs[k];
        let _ = writeln!(
            s,
            r#"      <ssd:Connection startElement="c{a}" startConnector="y" endElement="c{b}" endConnector="{u}"/>"#
        );
    }
    let _ = write!(
        s,
        r#"    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{STEP_S}"/></osp:Algorithm></ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    );
    s
}

pub fn chain_edges(n: usize) -> Vec<(usize, usize)> {
    (1..n).map(|i| (i - 1, i)).collect()
}

/// A random DAG of summing_lag instances: each c_i (i >= 1) gets min(10, i) inputs, fed by
/// distinct earlier components chosen uniformly (fixed seed, so deterministic); u[1]..u[k] take
/// them in increasing order. 1000 components have 55 + 989 * 10 = 9945 connections.
pub fn random_dag_edges(n: usize) -> Vec<Edge> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        // xorshift64*
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11
    };
    let mut edges = Vec::new();
    let mut from = Vec::with_capacity(DAG_INPUTS);
    for i in 1..n {
        from.clear();
        if i <= DAG_INPUTS {
            from.extend(0..i);
        } else {
            while from.len() < DAG_INPUTS {
                let j = next() as usize % i;
                if !from.contains(&j) {
                    from.push(j);
                }
            }
            from.sort_unstable();
        }
        edges.extend(from.iter().enumerate().map(|(k, &j)| (j, i, k)));
    }
    edges
}

/// An .ssp: SystemStructure.ssd and resources/first_order.fmu (stored: the FMU is deflated).
fn write_ssp(out: &Path, ssd: &str, fmu: &[u8]) -> Result<()> {
    use std::io::Write as _;
    use zip::write::SimpleFileOptions;
    let file = fs::File::create(out)?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", opts)?;
    zip.write_all(ssd.as_bytes())?;
    zip.add_directory("resources/", opts)?;
    zip.start_file("resources/first_order.fmu", opts)?;
    zip.write_all(fmu)?;
    zip.finish()?;
    Ok(())
}

fn write_ssd(ctx: &Ctx, path: &Path, text: &str) -> Result<()> {
    fs::write(path, text).with_context(|| format!("cannot write {}", ctx.show(path)))
}

// ---------------------------------------------------------------- running

/// Runs `cmd`, returns its stdout's last JSON line, or the reason it failed.
fn json_line(cmd: &mut Command) -> Result<String, String> {
    let line = shown(cmd);
    eprintln!("$ {line}");
    let out = cmd
        .stdin(Stdio::null())
        .output()
        .map_err(|e| format!("cannot start `{line}`: {e}"))?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        let stderr = String::from_utf8_lossy(&out.stderr);
        let last = stderr
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("");
        return Err(format!("failed ({}): {}", out.status, last.trim()));
    }
    stdout
        .lines()
        .rev()
        .find(|l| l.trim_start().starts_with('{'))
        .map(str::to_string)
        .ok_or_else(|| format!("`{line}` printed no JSON"))
}

/// The numbers of `"key": [..]` in a flat JSON object.
pub fn json_numbers(json: &str, key: &str) -> Option<Vec<f64>> {
    let rest = json_value(json, key)?;
    let inner = rest.strip_prefix('[')?;
    let inner = &inner[..inner.find(']')?];
    inner
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().ok())
        .collect()
}

pub fn json_number(json: &str, key: &str) -> Option<f64> {
    let rest = json_value(json, key)?;
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    rest[..end].trim().parse().ok()
}

fn json_string(json: &str, key: &str) -> Option<String> {
    let rest = json_value(json, key)?.strip_prefix('"')?;
    Some(rest[..rest.find('"')?].to_string())
}

fn json_value<'a>(json: &'a str, key: &str) -> Option<&'a str> {
    let at = json.find(&format!("\"{key}\""))? + key.len() + 2;
    Some(json[at..].trim_start().strip_prefix(':')?.trim_start())
}

/// The in-process example on `file`: (load, run) outcomes and the peak RSS.
fn inprocess(
    tools: &Tools,
    file: &Path,
    stop_s: f64,
    reps: usize,
    csv: Option<(&Path, &str)>,
) -> Result<(Outcome, Outcome, Option<u64>)> {
    let mut cmd = Command::new(&tools.inprocess);
    cmd.arg(file)
        .args(["--stop", &stop_s.to_string(), "--reps", &reps.to_string()]);
    match csv {
        Some((out, signal)) => {
            cmd.args(["--interval", STEP, "--csv"])
                .arg(out)
                .args(["--signals", signal]);
        }
        None => {
            cmd.args(["--interval", &stop_s.to_string()]);
        }
    }
    let line = json_line(&mut cmd).map_err(|e| anyhow::anyhow!("mrsim in-process: {e}"))?;
    let get = |key: &str| {
        json_numbers(&line, key)
            .with_context(|| format!("mrsim in-process printed no `{key}`: {line}"))
    };
    let note = format!(
        "{} doStep calls per run",
        json_number(&line, "steps").unwrap_or(0.0)
    );
    let load = Outcome::Ok {
        runs_s: get("load_s")?,
        note: "load::load: parse, extract, instantiate".into(),
    };
    let run = Outcome::Ok {
        runs_s: get("run_s")?,
        note,
    };
    Ok((load, run, json_number(&line, "vmhwm_kb").map(|k| k as u64)))
}

/// `mrsim run` as a whole process, wall time.
fn process(
    tools: &Tools,
    file: &Path,
    stop_s: f64,
    reps: usize,
    csv: Option<(&Path, &str)>,
) -> Result<Outcome> {
    let mut runs = Vec::new();
    for _ in 0..reps {
        let mut cmd = Command::new(&tools.mrsim);
        cmd.arg("run")
            .arg(file)
            .args(["--stop", &stop_s.to_string()]);
        match csv {
            Some((out, signal)) => {
                cmd.args(["--output-interval", STEP, "--out"])
                    .arg(out)
                    .args(["--signals", signal]);
            }
            None => {
                cmd.args([
                    "--output-interval",
                    &stop_s.to_string(),
                    "--out",
                    "/dev/null",
                ]);
            }
        }
        let line = shown(&cmd);
        eprintln!("$ {line}");
        let t0 = Instant::now();
        let out = cmd
            .stdin(Stdio::null())
            .stderr(Stdio::piped())
            .output()
            .with_context(|| format!("cannot start `{line}`"))?;
        runs.push(t0.elapsed().as_secs_f64());
        if !out.status.success() {
            bail!(
                "`{line}` failed ({}): {}",
                out.status,
                String::from_utf8_lossy(&out.stderr).trim()
            );
        }
    }
    Ok(Outcome::Ok {
        runs_s: runs,
        note: "wall time of the process, load included".into(),
    })
}

/// peers.py in `mode`, optionally under `taskset -c 0`.
#[allow(clippy::too_many_arguments)]
fn python_peer(
    tools: &Tools,
    mode: &str,
    file: &Path,
    n: usize,
    stop_s: f64,
    reps: usize,
    csv: Option<(&Path, &str)>,
    pinned: bool,
) -> Outcome {
    let python = match &tools.python {
        Ok(p) => p,
        Err(why) => return Outcome::NotAvailable(why.clone()),
    };
    if pinned && !tools.taskset {
        return Outcome::NotAvailable("taskset not found".into());
    }
    let mut cmd = if pinned {
        let mut c = Command::new("taskset");
        c.args(["-c", "0"]).arg(python);
        c
    } else {
        Command::new(python)
    };
    cmd.arg(&tools.peers_py).arg(mode).arg(file).args([
        "--n",
        &n.to_string(),
        "--stop",
        &stop_s.to_string(),
        "--step",
        &STEP_S.to_string(),
        "--reps",
        &reps.to_string(),
    ]);
    if let Some((out, signal)) = csv {
        cmd.arg("--csv").arg(out).args(["--signal", signal]);
    }
    match json_line(&mut cmd) {
        Ok(line) => match json_numbers(&line, "run_s") {
            Some(runs_s) => Outcome::Ok {
                runs_s,
                note: json_string(&line, "note").unwrap_or_default(),
            },
            None => Outcome::NotAvailable(format!("peers.py printed no run_s: {line}")),
        },
        Err(e) => Outcome::NotAvailable(e),
    }
}

fn part_a(ctx: &Ctx, tools: &Tools, fmu: &Path, stop_s: f64, reps: usize) -> Result<Vec<PeerRow>> {
    let steps = (stop_s / STEP_S).round() as u64;
    let source = fmu.display().to_string();
    let mut rows = Vec::new();
    for n in CHAINS {
        let name = format!("chain{n}");
        let ssd_path = tools.dir.join(format!("{name}.ssd"));
        write_ssd(ctx, &ssd_path, &ssd(&name, n, &chain_edges(n), &source))?;
        // FMPy's simulate_ssp reads an archive: SystemStructure.ssd + resources/first_order.fmu.
        let ssp_path = tools.dir.join(format!("{name}.ssp"));
        let fmu_bytes = fs::read(fmu).with_context(|| format!("cannot read {}", ctx.show(fmu)))?;
        write_ssp(
            &ssp_path,
            &ssd(&name, n, &chain_edges(n), "resources/first_order.fmu"),
            &fmu_bytes,
        )
        .with_context(|| format!("cannot write {}", ctx.show(&ssp_path)))?;
        let signal = format!("c{}.y", n - 1);
        for recording in RECORDINGS {
            let csv_file = |peer: &str| {
                tools
                    .dir
                    .join("out")
                    .join(format!("{name}-{}.csv", peer.replace([' ', '(', ')'], "_")))
            };
            for peer in PEERS {
                let out = csv_file(peer);
                let csv = (recording != "none").then_some((out.as_path(), signal.as_str()));
                let outcome = match peer {
                    "mrsim in-process" => inprocess(tools, &ssd_path, stop_s, reps, csv)?.1,
                    "mrsim run (process)" => process(tools, &ssd_path, stop_s, reps, csv)?,
                    "FMPy simulate_ssp" => {
                        python_peer(tools, "fmpy_ssp", &ssp_path, n, stop_s, reps, csv, false)
                    }
                    "FMPy FMU2Slave loop" => {
                        python_peer(tools, "fmpy_loop", fmu, n, stop_s, reps, csv, false)
                    }
                    "libcosim" => {
                        python_peer(tools, "libcosim", &ssd_path, n, stop_s, reps, csv, false)
                    }
                    _ => python_peer(tools, "libcosim", &ssd_path, n, stop_s, reps, csv, true),
                };
                rows.push(PeerRow {
                    components: n,
                    recording,
                    peer,
                    steps,
                    outcome,
                });
            }
        }
    }
    Ok(rows)
}

fn part_bc(
    ctx: &Ctx,
    tools: &Tools,
    stop_s: f64,
    reps: usize,
    packaged: &Result<(), String>,
) -> Result<Robotenis> {
    let candidates = [
        ctx.fmu_dir().join("robotenis.ssp"),
        ctx.root.join("fmus").join("systems").join("robotenis.ssd"),
    ];
    let mut robotenis = Robotenis {
        stop_s,
        mrsim: Outcome::NotAvailable(match packaged {
            Ok(()) => "robotenis.ssp missing".into(),
            Err(e) => format!(
                "packaging the FMUs failed: {}",
                e.lines().last().unwrap_or("")
            ),
        }),
        monolithic: Outcome::NotAvailable("not run".into()),
        vmhwm_kb: None,
    };
    let mut mono = Command::new(&tools.monolithic);
    mono.args(["--stop", &stop_s.to_string(), "--reps", &reps.to_string()]);
    robotenis.monolithic = match json_line(&mut mono) {
        Ok(line) => match json_numbers(&line, "run_s") {
            Some(runs_s) => Outcome::Ok {
                runs_s,
                note: "models::closed_loop::run_closed_loop".into(),
            },
            None => bail!("closed_loop_bench printed no run_s: {line}"),
        },
        Err(e) => bail!("the monolithic loop: {e}"),
    };
    let Some(file) = candidates.iter().find(|p| p.is_file() && packaged.is_ok()) else {
        return Ok(robotenis);
    };
    // A failure here is reported in the row: the system is new and owned by others.
    match inprocess(tools, file, stop_s, reps, None) {
        Ok((_, run, hwm)) => {
            robotenis.mrsim = run;
            robotenis.vmhwm_kb = hwm;
        }
        Err(e) => robotenis.mrsim = Outcome::NotAvailable(format!("{}: {e:#}", ctx.show(file))),
    }
    Ok(robotenis)
}

/// Part (d): a first_order chain (`fmu`) and a summing_lag random DAG (`lag`).
fn part_d(
    ctx: &Ctx,
    tools: &Tools,
    fmu: &Path,
    lag: &Path,
    stop_s: f64,
    reps: usize,
) -> Result<Vec<ScaleRow>> {
    let mut rows = Vec::new();
    for topology in TOPOLOGIES {
        for n in SIZES {
            let name = format!("{}{n}", topology.replace(' ', "_"));
            let (text, connections) = if topology == "chain" {
                let edges = chain_edges(n);
                (
                    ssd(&name, n, &edges, &fmu.display().to_string()),
                    edges.len(),
                )
            } else {
                let edges = random_dag_edges(n);
                let source = lag.display().to_string();
                (
                    system(&name, n, &dag_inputs(), &edges, &source),
                    edges.len(),
                )
            };
            let path = tools.dir.join(format!("{name}.ssd"));
            write_ssd(ctx, &path, &text)?;
            let (load, run, hwm) = inprocess(tools, &path, stop_s, reps, None)?;
            rows.push(ScaleRow {
                topology,
                components: n,
                connections,
                steps: (stop_s / STEP_S).round() as u64,
                load,
                run,
                vmhwm_kb: hwm,
            });
        }
    }
    Ok(rows)
}

// ---------------------------------------------------------------- report

fn ms(s: f64) -> String {
    format!("{:.2}", s * 1e3)
}

fn na(o: &Outcome) -> String {
    match o {
        Outcome::NotAvailable(why) => format!("n/a: {}", why.replace('|', "/")),
        Outcome::Ok { .. } => String::new(),
    }
}

/// The markdown report: parts (a), (b)+(c), (d) and the targets. Pure, for the test.
pub fn table(r: &Results) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Benchmarks ({}; {}; {} s simulated at 0.5 ms, median of {}{}).\n",
        r.date,
        r.machine,
        r.stop_s,
        r.reps,
        if r.quick { ", --quick" } else { "" }
    );
    let _ = writeln!(
        s,
        "(a) chains of first_order FMUs: time of the simulation call\n\n\
         | system | recording | peer | time [ms] | us/step | ratio to mrsim in-process |\n\
         |---|---|---|---:|---:|---:|"
    );
    for row in &r.peers {
        let base = r
            .peers
            .iter()
            .find(|b| {
                b.components == row.components && b.recording == row.recording && b.peer == PEERS[0]
            })
            .and_then(|b| b.outcome.median());
        let cells = match row.outcome.median() {
            Some(t) => format!(
                "{} | {:.3} | {}",
                ms(t),
                t * 1e6 / row.steps as f64,
                base.map_or("-".into(), |b| format!("{:.2}", t / b))
            ),
            None => format!("{} | - | -", na(&row.outcome)),
        };
        let _ = writeln!(
            s,
            "| chain of {} | {} | {} | {cells} |",
            row.components, row.recording, row.peer
        );
    }

    let rb = &r.robotenis;
    let _ = writeln!(
        s,
        "\n(b, c) robotenis, {} s simulated\n\n| quantity | value | target |\n|---|---:|---:|",
        rb.stop_s
    );
    let mrsim = rb.mrsim.median();
    let mono = rb.monolithic.median();
    let or_na = |o: &Outcome, v: Option<String>| v.unwrap_or_else(|| na(o));
    let _ = writeln!(
        s,
        "| mrsim in-process time [ms] | {} | |",
        or_na(&rb.mrsim, mrsim.map(ms))
    );
    let _ = writeln!(
        s,
        "| real-time factor | {} | >= {TARGET_RTF} |",
        or_na(&rb.mrsim, mrsim.map(|t| format!("{:.0}", rb.stop_s / t)))
    );
    let _ = writeln!(
        s,
        "| monolithic Rust loop time [ms] | {} | |",
        or_na(&rb.monolithic, mono.map(ms))
    );
    let tax = mrsim.zip(mono).map(|(a, b)| format!("{:.2}", a / b));
    let _ = writeln!(
        s,
        "| co-simulation tax (mrsim / monolithic) | {} | <= {TARGET_TAX} |",
        or_na(&rb.mrsim, tax)
    );
    let _ = writeln!(
        s,
        "| peak memory (VmHWM) [MB] | {} | |",
        or_na(
            &rb.mrsim,
            rb.vmhwm_kb.map(|k| format!("{:.1}", k as f64 / 1024.0))
        )
    );

    let _ = writeln!(
        s,
        "\n(d) scaling, {} s simulated, no recording (chain: first_order; random DAG: summing_lag, \
         each c_i fed by min(10, i) distinct earlier components)\n\n\
         | topology | components | connections | load [ms] | us/step | us/step/component | peak RSS [MB] |\n\
         |---|---:|---:|---:|---:|---:|---:|",
        r.scale_stop_s
    );
    for row in &r.scaling {
        let load = or_na(&row.load, row.load.median().map(ms));
        let (per_step, per_comp) = match row.run.median() {
            Some(t) => {
                let us = t * 1e6 / row.steps as f64;
                (
                    format!("{us:.2}"),
                    format!("{:.3}", us / row.components as f64),
                )
            }
            None => (na(&row.run), "-".into()),
        };
        let rss = row
            .vmhwm_kb
            .map_or("-".into(), |k| format!("{:.1}", k as f64 / 1024.0));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {load} | {per_step} | {per_comp} | {rss} |",
            row.topology, row.components, row.connections
        );
    }

    let _ = writeln!(s, "\nTargets:\n");
    for (what, verdict) in targets(r) {
        let _ = writeln!(s, "- {what}: {verdict}");
    }
    s
}

/// (target, "met"/"MISSED"/"n/a" with the measured value).
pub fn targets(r: &Results) -> Vec<(String, String)> {
    let verdict = |v: Option<f64>, ok: &dyn Fn(f64) -> bool, fmt: &dyn Fn(f64) -> String| match v {
        Some(x) if ok(x) => format!("met ({})", fmt(x)),
        Some(x) => format!("MISSED ({})", fmt(x)),
        None => "n/a".into(),
    };
    let chain2 = r
        .peers
        .iter()
        .find(|p| p.components == 2 && p.recording == "none" && p.peer == PEERS[0])
        .and_then(|p| p.outcome.median().map(|t| t * 1e6 / p.steps as f64));
    let rb = &r.robotenis;
    let mrsim = rb.mrsim.median();
    let tax = mrsim.zip(rb.monolithic.median()).map(|(a, b)| a / b);
    let rtf = mrsim.map(|t| rb.stop_s / t);
    let load1000 = r
        .scaling
        .iter()
        .filter(|s| s.components == 1000)
        .filter_map(|s| s.load.median())
        .reduce(f64::max);
    vec![
        (
            format!(
                "mrsim on the 2-FMU chain, FMI calls included, <= {TARGET_US_PER_STEP_CHAIN2} us/step"
            ),
            verdict(chain2, &|x| x <= TARGET_US_PER_STEP_CHAIN2, &|x| {
                format!("{x:.3} us/step")
            }),
        ),
        (
            format!("co-simulation tax <= {TARGET_TAX}"),
            verdict(tax, &|x| x <= TARGET_TAX, &|x| format!("{x:.2}")),
        ),
        (
            format!("robotenis real-time factor >= {TARGET_RTF}"),
            verdict(rtf, &|x| x >= TARGET_RTF, &|x| format!("{x:.0}")),
        ),
        (
            format!("1000 components load in < {TARGET_LOAD_1000_S} s"),
            verdict(load1000, &|x| x < TARGET_LOAD_1000_S, &|x| {
                format!("{x:.3} s")
            }),
        ),
    ]
}

fn jstr(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn jnum(x: Option<f64>) -> String {
    match x {
        Some(x) if x.is_finite() => format!("{x:e}"),
        _ => "null".into(),
    }
}

fn joutcome(o: &Outcome) -> String {
    match o {
        Outcome::Ok { runs_s, note } => format!(
            "{{\"status\":\"ok\",\"median_s\":{},\"runs_s\":[{}],\"note\":{}}}",
            jnum(median(runs_s)),
            runs_s
                .iter()
                .map(|x| jnum(Some(*x)))
                .collect::<Vec<_>>()
                .join(","),
            jstr(note)
        ),
        Outcome::NotAvailable(why) => {
            format!("{{\"status\":\"n/a\",\"reason\":{}}}", jstr(why))
        }
    }
}

/// target/bench/results.json. Schema (version 1): machine, date, quick, stop_s, reps,
/// peers[{components, recording, peer, steps, us_per_step, ratio_to_inprocess, result}],
/// robotenis{stop_s, mrsim, monolithic, real_time_factor, tax, vmhwm_kb},
/// scale_stop_s, scaling[{topology, components, connections, steps, load, run, us_per_step,
/// vmhwm_kb}], targets[{target, verdict}]; every `result`/`mrsim`/`load`/`run` is
/// {status:"ok", median_s, runs_s, note} or {status:"n/a", reason}.
pub fn json(r: &Results) -> String {
    let mut s = String::from("{\n  \"schema\": 1,\n");
    let _ = writeln!(s, "  \"machine\": {},", jstr(&r.machine));
    let _ = writeln!(s, "  \"date\": {},", jstr(&r.date));
    let _ = writeln!(s, "  \"quick\": {},", r.quick);
    let _ = writeln!(s, "  \"stop_s\": {},", jnum(Some(r.stop_s)));
    let _ = writeln!(s, "  \"reps\": {},", r.reps);
    let peers: Vec<String> = r
        .peers
        .iter()
        .map(|p| {
            let base = r
                .peers
                .iter()
                .find(|b| {
                    b.components == p.components && b.recording == p.recording && b.peer == PEERS[0]
                })
                .and_then(|b| b.outcome.median());
            let t = p.outcome.median();
            format!(
                "    {{\"components\":{},\"recording\":{},\"peer\":{},\"steps\":{},\"us_per_step\":{},\"ratio_to_inprocess\":{},\"result\":{}}}",
                p.components,
                jstr(p.recording),
                jstr(p.peer),
                p.steps,
                jnum(t.map(|t| t * 1e6 / p.steps as f64)),
                jnum(t.zip(base).map(|(t, b)| t / b)),
                joutcome(&p.outcome)
            )
        })
        .collect();
    let _ = writeln!(s, "  \"peers\": [\n{}\n  ],", peers.join(",\n"));
    let rb = &r.robotenis;
    let m = rb.mrsim.median();
    let _ = writeln!(
        s,
        "  \"robotenis\": {{\"stop_s\":{},\"mrsim\":{},\"monolithic\":{},\"real_time_factor\":{},\"tax\":{},\"vmhwm_kb\":{}}},",
        jnum(Some(rb.stop_s)),
        joutcome(&rb.mrsim),
        joutcome(&rb.monolithic),
        jnum(m.map(|t| rb.stop_s / t)),
        jnum(m.zip(rb.monolithic.median()).map(|(a, b)| a / b)),
        rb.vmhwm_kb.map_or("null".into(), |k| k.to_string())
    );
    let _ = writeln!(s, "  \"scale_stop_s\": {},", jnum(Some(r.scale_stop_s)));
    let scaling: Vec<String> = r
        .scaling
        .iter()
        .map(|d| {
            format!(
                "    {{\"topology\":{},\"components\":{},\"connections\":{},\"steps\":{},\"us_per_step\":{},\"vmhwm_kb\":{},\"load\":{},\"run\":{}}}",
                jstr(d.topology),
                d.components,
                d.connections,
                d.steps,
                jnum(d.run.median().map(|t| t * 1e6 / d.steps as f64)),
                d.vmhwm_kb.map_or("null".into(), |k| k.to_string()),
                joutcome(&d.load),
                joutcome(&d.run)
            )
        })
        .collect();
    let _ = writeln!(s, "  \"scaling\": [\n{}\n  ],", scaling.join(",\n"));
    let targets: Vec<String> = targets(r)
        .iter()
        .map(|(t, v)| format!("    {{\"target\":{},\"verdict\":{}}}", jstr(t), jstr(v)))
        .collect();
    let _ = writeln!(s, "  \"targets\": [\n{}\n  ]\n}}", targets.join(",\n"));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(t: f64) -> Outcome {
        Outcome::Ok {
            runs_s: vec![t * 1.1, t, t * 0.9],
            note: String::new(),
        }
    }

    /// The connections part (d) generates.
    fn connections(topology: &str, n: usize) -> usize {
        if topology == "chain" {
            chain_edges(n).len()
        } else {
            random_dag_edges(n).len()
        }
    }

    /// Fake results with the quick run's shape.
    fn fake() -> Results {
        let mut peers = Vec::new();
        for components in CHAINS {
            for recording in RECORDINGS {
                for (i, peer) in PEERS.iter().enumerate() {
                    peers.push(PeerRow {
                        components,
                        recording,
                        peer,
                        steps: 2000,
                        outcome: if i == 2 {
                            Outcome::NotAvailable("simulate_ssp | failed".into())
                        } else {
                            ok(0.001 * (i + 1) as f64)
                        },
                    });
                }
            }
        }
        let mut scaling = Vec::new();
        for topology in TOPOLOGIES {
            for components in SIZES {
                scaling.push(ScaleRow {
                    topology,
                    components,
                    connections: connections(topology, components),
                    steps: 2000,
                    load: ok(1e-4 * components as f64),
                    run: ok(1e-4 * components as f64),
                    vmhwm_kb: Some(4096),
                });
            }
        }
        Results {
            machine: "test CPU".into(),
            date: "2026-12-14".into(),
            quick: true,
            stop_s: 1.0,
            reps: 3,
            peers,
            robotenis: Robotenis {
                stop_s: 1.0,
                mrsim: Outcome::NotAvailable("robotenis.ssp missing".into()),
                monolithic: ok(0.01),
                vmhwm_kb: None,
            },
            scale_stop_s: 1.0,
            scaling,
        }
    }

    #[test]
    fn the_table_has_every_row_and_column() {
        let md = table(&fake());
        for header in [
            "| system | recording | peer | time [ms] | us/step | ratio to mrsim in-process |",
            "| quantity | value | target |",
            "| topology | components | connections | load [ms] | us/step | us/step/component | peak RSS [MB] |",
        ] {
            assert!(md.contains(header), "missing header {header}\n{md}");
        }
        for n in CHAINS {
            for rec in RECORDINGS {
                for peer in PEERS {
                    let row = format!("| chain of {n} | {rec} | {peer} |");
                    assert_eq!(md.matches(&row).count(), 1, "row {row}\n{md}");
                }
            }
        }
        for q in [
            "| mrsim in-process time [ms] |",
            "| real-time factor |",
            "| monolithic Rust loop time [ms] |",
            "| co-simulation tax (mrsim / monolithic) |",
            "| peak memory (VmHWM) [MB] |",
        ] {
            assert!(md.contains(q), "missing {q}\n{md}");
        }
        for t in TOPOLOGIES {
            for n in SIZES {
                assert!(
                    md.contains(&format!("| {t} | {n} | {} |", connections(t, n))),
                    "{t} {n}\n{md}"
                );
            }
        }
        // Every table row has as many cells as its header.
        for block in md.split("\n\n") {
            let lines: Vec<&str> = block.lines().filter(|l| l.starts_with('|')).collect();
            if let Some(head) = lines.first() {
                let cols = head.matches('|').count();
                for l in &lines {
                    assert_eq!(l.matches('|').count(), cols, "{l}");
                }
            }
        }
        assert!(md.contains("n/a: robotenis.ssp missing"));
        assert!(md.contains("| chain of 2 | none | FMPy FMU2Slave loop | 4.00 | 2.000 | 4.00 |"));
        assert_eq!(targets(&fake()).len(), 4);
    }

    #[test]
    fn the_json_has_the_schema() {
        let j = json(&fake());
        for key in [
            "\"schema\": 1",
            "\"machine\"",
            "\"date\"",
            "\"quick\": true",
            "\"peers\"",
            "\"robotenis\"",
            "\"scaling\"",
            "\"targets\"",
            "\"real_time_factor\":null",
            "\"status\":\"n/a\"",
        ] {
            assert!(j.contains(key), "missing {key}\n{j}");
        }
        assert_eq!(
            j.matches("\"peer\":").count(),
            CHAINS.len() * RECORDINGS.len() * PEERS.len()
        );
        assert_eq!(
            j.matches("\"topology\":").count(),
            TOPOLOGIES.len() * SIZES.len()
        );
        // Balanced brackets outside strings: a cheap well-formedness check.
        let (mut depth, mut in_str, mut esc) = (0i32, false, false);
        for c in j.chars() {
            match (in_str, esc, c) {
                (true, true, _) => esc = false,
                (true, false, '\\') => esc = true,
                (true, false, '"') => in_str = false,
                (false, _, '"') => in_str = true,
                (false, _, '{' | '[') => depth += 1,
                (false, _, '}' | ']') => depth -= 1,
                _ => {}
            }
            assert!(depth >= 0);
        }
        assert_eq!(depth, 0);
    }

    #[test]
    fn json_numbers_reads_both_spacings() {
        let line = r#"{"run_s": [1.5, 2e-3], "load_s":[3],"steps":4000}"#;
        assert_eq!(json_numbers(line, "run_s"), Some(vec![1.5, 2e-3]));
        assert_eq!(json_numbers(line, "load_s"), Some(vec![3.0]));
        assert_eq!(json_number(line, "steps"), Some(4000.0));
        assert_eq!(json_numbers(line, "nope"), None);
    }

    #[test]
    fn systems_are_chains_and_dags() {
        assert_eq!(chain_edges(3), [(0, 1), (1, 2)]);
        let text = ssd("s", 3, &chain_edges(3), "x.fmu");
        assert_eq!(text.matches("<ssd:Component ").count(), 3);
        assert_eq!(text.matches("<ssd:Connection ").count(), 2);
        assert_eq!(
            text.matches("<ssd:Connector name=\"u\" kind=\"input\">")
                .count(),
            3
        );
        assert!(text.contains(r#"endElement="c2" endConnector="u"/>"#));
        assert!(text.contains("baseStepSize=\"0.0005\""));
        assert!(text.contains("period=\"1/2000\""));

        let dag = random_dag_edges(1000);
        assert_eq!(dag.len(), 9945);
        assert_eq!(random_dag_edges(1000), dag, "seeded: the same every run");
        assert_eq!(random_dag_edges(100).len(), 55 + 89 * 10);
        assert_eq!(random_dag_edges(10).len(), 45);
        for i in 1..1000 {
            let into: Vec<_> = dag.iter().filter(|e| e.1 == i).collect();
            assert_eq!(into.len(), i.min(DAG_INPUTS), "inputs of c{i}");
            for (k, e) in into.iter().enumerate() {
                assert_eq!(e.2, k, "c{i}: u[1]..u[k] in order");
                assert!(e.0 < i, "c{i} fed by the later c{}", e.0);
            }
            // Distinct sources, in increasing order.
            assert!(into.windows(2).all(|w| w[0].0 < w[1].0), "c{i}: {into:?}");
        }
        // Random, not just the ten predecessors.
        assert!(dag.iter().any(|&(a, b, _)| b > 100 && a < b - 50));
        let text = system(
            "d",
            12,
            &dag_inputs(),
            &random_dag_edges(12),
            "summing_lag.fmu",
        );
        assert_eq!(text.matches("<ssd:Component ").count(), 12);
        assert_eq!(text.matches("<ssd:Connection ").count(), 55 + 10);
        assert_eq!(text.matches("kind=\"input\"").count(), 12 * 10);
        assert!(text.contains(r#"<ssd:Connector name="u[10]" kind="input">"#));
        assert!(text.contains(r#"endElement="c11" endConnector="u[10]"/>"#));
    }
}
