//! Running one peer and reading what it measured: mrsim in-process (the bench_inprocess
//! example) or as a whole process, and peers.py (FMPy, libcosim); each prints one JSON line.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use serde::Deserialize;

use super::results::Outcome;
use super::{STEP, STEP_S, Tools};
use crate::util::shown;

/// Runs `cmd`, returns its stdout's last JSON line, or the reason it failed.
pub fn json_line(cmd: &mut Command) -> Result<String, String> {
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

/// The JSON line of peers.py and of closed_loop_bench: the run times, and a note.
#[derive(Debug, Deserialize, PartialEq)]
pub struct Report {
    pub run_s: Vec<f64>,
    #[serde(default)]
    pub note: String,
}

impl Report {
    pub fn parse(line: &str) -> Result<Report, serde_json::Error> {
        serde_json::from_str(line)
    }
}

/// The JSON line of mrsim's bench_inprocess example (other fields are ignored).
#[derive(Debug, Deserialize, PartialEq)]
struct InProcess {
    load_s: Vec<f64>,
    run_s: Vec<f64>,
    #[serde(default)]
    steps: u64,
    vmhwm_kb: Option<u64>,
}

/// The in-process example on `file`: (load, run) outcomes and the peak RSS.
pub fn inprocess(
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
    let report: InProcess =
        serde_json::from_str(&line).with_context(|| format!("mrsim in-process printed {line}"))?;
    let load = Outcome::Ok {
        runs_s: report.load_s,
        note: "load::load: parse, extract, instantiate".into(),
    };
    let run = Outcome::Ok {
        runs_s: report.run_s,
        note: format!("{} doStep calls per run", report.steps),
    };
    Ok((load, run, report.vmhwm_kb))
}

/// `mrsim run` as a whole process, wall time.
pub fn process(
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
pub fn python_peer(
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
        Ok(line) => match Report::parse(&line) {
            Ok(Report { run_s, note }) => Outcome::Ok {
                runs_s: run_s,
                note,
            },
            Err(e) => Outcome::NotAvailable(format!("peers.py printed {line}: {e}")),
        },
        Err(e) => Outcome::NotAvailable(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reports_are_read_with_either_spacing_and_extra_fields() {
        let line = r#"{"run_s": [1.5, 2e-3], "note":"fmpy 0.3", "ticks":4000}"#;
        assert_eq!(
            Report::parse(line).unwrap(),
            Report {
                run_s: vec![1.5, 2e-3],
                note: "fmpy 0.3".into()
            }
        );
        assert_eq!(Report::parse(r#"{"run_s":[3]}"#).unwrap().note, "");
        assert!(
            Report::parse(r#"{"load_s":[3]}"#).is_err(),
            "run_s is required"
        );
        let mrsim: InProcess = serde_json::from_str(
            r#"{"load_s":[1e-3],"schedule_s":[2e-6],"run_s":[5e-1,4e-1],"steps":4000,"events":1,"samples":2,"components":2,"vmhwm_kb":5120}"#,
        )
        .unwrap();
        assert_eq!(
            mrsim,
            InProcess {
                load_s: vec![1e-3],
                run_s: vec![0.5, 0.4],
                steps: 4000,
                vmhwm_kb: Some(5120)
            }
        );
    }
}
