//! Part (e): `mrsim sweep run` on this machine (issue 21), variants per second at --jobs 1
//! and --jobs 2 on the 2-chain of first_order and on robotenis 3 s, and the speedup of 2 jobs.
//!
//! Each timing is the wall time of the whole `mrsim sweep run` process (validation, one child
//! process per variant, collect), as a user sees it. The --jobs 1 and --jobs 2 runs alternate
//! within each repetition, so a change of the machine's load hits both alike; the load average
//! before and after is reported with the figures, because on a shared machine it decides them.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};

use super::results::{Outcome, median};
use super::systems::{chain_edges, ssd, write_ssd};
use crate::Ctx;
use crate::util::shown;

/// The --jobs values timed, in table order.
pub const JOBS: [usize; 2] = [1, 2];
/// Speedup of --jobs 2 over --jobs 1 the issue asks for on 2 cores.
pub const TARGET_SPEEDUP: f64 = 1.6;
/// Variants of each plan.
const CHAIN_VARIANTS: usize = 32;
const ROBOTENIS_VARIANTS: usize = 16;
const ROBOTENIS_STOP_S: f64 = 3.0;

/// One row: a plan at one --jobs.
#[derive(Debug, Clone)]
pub struct SweepRow {
    pub system: String,
    pub variants: usize,
    pub jobs: usize,
    /// Wall time of each whole sweep, s.
    pub wall: Outcome,
    /// CPU time (user + system) of each sweep's processes, s; empty when unknown.
    pub cpu_s: Vec<f64>,
}

impl SweepRow {
    pub fn variants_per_s(&self) -> Option<f64> {
        self.wall.median().map(|t| self.variants as f64 / t)
    }
}

/// What part (e) measured.
#[derive(Debug, Clone)]
pub struct SweepPart {
    pub rows: Vec<SweepRow>,
    pub cores: usize,
    /// /proc/loadavg's 1, 5 and 15 minute averages before and after the part.
    pub load_before: String,
    pub load_after: String,
}

impl SweepPart {
    /// Variants/s at --jobs 2 over --jobs 1 for `system`.
    pub fn speedup(&self, system: &str) -> Option<f64> {
        let vps = |jobs| {
            self.rows
                .iter()
                .find(|r| r.system == system && r.jobs == jobs)
                .and_then(SweepRow::variants_per_s)
        };
        vps(2).zip(vps(1)).map(|(b, a)| b / a)
    }

    /// The systems, in table order.
    pub fn systems(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for r in &self.rows {
            if !out.contains(&r.system.as_str()) {
                out.push(&r.system);
            }
        }
        out
    }
}

fn loadavg() -> String {
    fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "unknown".into())
}

fn chain_plan(ssd: &Path, stop_s: f64) -> String {
    format!(
        "# cargo xtask bench, part (e): a 2-chain of first_order, {CHAIN_VARIANTS} time constants.\n\
         system = \"{}\"\nstop = {stop_s}\n\
         [fixed]\n\"c0.y0\" = 1\n\
         [[parameter]]\nname = \"c0.T_c\"\nrange = {{ from = 0.5, to = 2, count = {CHAIN_VARIANTS} }}\n\
         [[metric]]\nname = \"y_final\"\nkind = \"final\"\nsignal = \"c1.y\"\n\
         [[metric]]\nname = \"y_max\"\nkind = \"max\"\nsignal = \"c1.y\"\n",
        ssd.display()
    )
}

fn robotenis_plan(system: &Path) -> String {
    format!(
        "# cargo xtask bench, part (e): robotenis, {ROBOTENIS_VARIANTS} camera noise seeds.\n\
         system = \"{}\"\nstop = {ROBOTENIS_STOP_S}\n\
         [fixed]\n\"camera.noise\" = true\n\
         [[parameter]]\nname = \"camera.seed\"\nrange = {{ from = 1, to = {ROBOTENIS_VARIANTS} }}\n\
         [[metric]]\nname = \"rms_error\"\nkind = \"rms\"\nsignal = \"tracking_error\"\nafter = 1\n",
        system.display()
    )
}

/// CPU seconds of this process's reaped descendants (/proc/self/stat cutime + cstime): a
/// process's time is added to its parent's when it is waited for, so this includes every
/// variant's process. None off Linux.
fn children_cpu_s() -> Option<f64> {
    let stat = fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the `(comm)`, which may hold spaces: state is field 3, cutime 16, cstime 17.
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(13)?.parse::<f64>().ok()? + f.get(14)?.parse::<f64>().ok()?;
    // USER_HZ is 100 on every Linux ABI.
    Some(ticks / 100.0)
}

/// `mrsim sweep run PLAN --jobs N --out OUT`: its wall time and CPU time (user + system of it
/// and the variants' processes); a failed variant is an error.
fn time_sweep(mrsim: &Path, plan: &Path, jobs: usize, out: &Path) -> Result<(f64, Option<f64>)> {
    let mut cmd = Command::new(mrsim);
    cmd.args(["sweep", "run"])
        .arg(plan)
        .args(["--jobs", &jobs.to_string(), "--out"])
        .arg(out);
    let line = shown(&cmd);
    eprintln!("$ {line}");
    let (t0, cpu0) = (Instant::now(), children_cpu_s());
    let o = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .with_context(|| format!("cannot start `{line}`"))?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = cpu0.zip(children_cpu_s()).map(|(a, b)| b - a);
    if !o.status.success() {
        let err = String::from_utf8_lossy(&o.stderr);
        bail!("`{line}` failed ({}): {}", o.status, err.trim());
    }
    Ok((wall, cpu))
}

/// Part (e). `robotenis`: the packaged system, or why there is none (its rows are n/a).
pub fn part_e(
    ctx: &Ctx,
    mrsim: &Path,
    dir: &Path,
    first_order: &Path,
    robotenis: Result<&Path, String>,
    chain_stop_s: f64,
    reps: usize,
) -> Result<SweepPart> {
    let dir = dir.join("sweep");
    fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", ctx.show(&dir)))?;
    let chain = dir.join("chain2.ssd");
    let source = first_order.display().to_string();
    write_ssd(ctx, &chain, &ssd("chain2", 2, &chain_edges(2), &source))?;
    let mut plans = vec![(
        format!("chain of 2 (first_order), {chain_stop_s} s"),
        CHAIN_VARIANTS,
        Ok(chain_plan(&chain, chain_stop_s)),
    )];
    plans.push((
        format!("robotenis, {ROBOTENIS_STOP_S} s"),
        ROBOTENIS_VARIANTS,
        robotenis.map(robotenis_plan),
    ));
    let load_before = loadavg();
    let mut rows = Vec::new();
    for (k, (system, variants, plan)) in plans.into_iter().enumerate() {
        let plan = match plan {
            Ok(text) => {
                let path = dir.join(format!("plan{k}.toml"));
                fs::write(&path, text)
                    .with_context(|| format!("cannot write {}", ctx.show(&path)))?;
                path
            }
            Err(why) => {
                for jobs in JOBS {
                    rows.push(SweepRow {
                        system: system.clone(),
                        variants,
                        jobs,
                        wall: Outcome::NotAvailable(why.clone()),
                        cpu_s: Vec::new(),
                    });
                }
                continue;
            }
        };
        let (mut walls, mut cpus) = (vec![Vec::new(); JOBS.len()], vec![Vec::new(); JOBS.len()]);
        for _ in 0..reps {
            for (j, jobs) in JOBS.iter().enumerate() {
                let out = dir.join(format!("out{k}-jobs{jobs}"));
                let (wall, cpu) = time_sweep(mrsim, &plan, *jobs, &out)?;
                walls[j].push(wall);
                cpus[j].extend(cpu);
            }
        }
        // Both --jobs values must compute the same table, or the speedup compares unlike runs.
        let table = |jobs: usize| fs::read(dir.join(format!("out{k}-jobs{jobs}/summary.csv")));
        if table(1)? != table(2)? {
            bail!("{system}: --jobs 1 and --jobs 2 wrote different tables");
        }
        for ((jobs, runs_s), cpu_s) in JOBS.into_iter().zip(walls).zip(cpus) {
            rows.push(SweepRow {
                system: system.clone(),
                variants,
                jobs,
                wall: Outcome::Ok {
                    runs_s,
                    note: "wall time of `mrsim sweep run`".into(),
                },
                cpu_s,
            });
        }
    }
    Ok(SweepPart {
        rows,
        cores: std::thread::available_parallelism().map_or(0, |n| n.get()),
        load_before,
        load_after: loadavg(),
    })
}

/// The markdown of part (e): the table, the load, the target.
pub fn table(p: &SweepPart, reps: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "(e) `mrsim sweep run` on this machine: each variant in its own process (load, run, \
         metrics); wall time of the whole sweep and CPU time of its processes (user + system), \
         median of {reps}; CPU / wall below --jobs means the processes waited for a core\n\n\
         | system | variants | --jobs | wall [s] | CPU [s] | CPU / wall | variants/s | speedup over --jobs 1 |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|"
    );
    for r in &p.rows {
        let (wall, vps) = match (r.wall.median(), &r.wall) {
            (Some(t), _) => (format!("{t:.3}"), format!("{:.1}", r.variants as f64 / t)),
            (None, Outcome::NotAvailable(why)) => {
                (format!("n/a: {}", why.replace('|', "/")), "-".into())
            }
            (None, _) => ("-".into(), "-".into()),
        };
        let cpu = median(&r.cpu_s);
        let busy = cpu
            .zip(r.wall.median())
            .map_or("-".into(), |(c, w)| format!("{:.2}", c / w));
        let cpu = cpu.map_or("-".into(), |c| format!("{c:.2}"));
        let speedup = match r.jobs {
            1 => "1.00".to_string(),
            _ => p
                .speedup(&r.system)
                .map_or("-".into(), |x| format!("{x:.2}")),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {wall} | {cpu} | {busy} | {vps} | {speedup} |",
            r.system, r.variants, r.jobs
        );
    }
    let _ = writeln!(
        s,
        "\nLoad average (1, 5, 15 min) before: {}, after: {} ({} cores).\n",
        p.load_before, p.load_after, p.cores
    );
    let verdicts: Vec<String> = p
        .systems()
        .iter()
        .map(|sys| match p.speedup(sys) {
            Some(x) if x >= TARGET_SPEEDUP => format!("{sys}: met ({x:.2})"),
            Some(x) => format!("{sys}: MISSED ({x:.2})"),
            None => format!("{sys}: n/a"),
        })
        .collect();
    let _ = writeln!(
        s,
        "- speedup of --jobs 2 over --jobs 1 >= {TARGET_SPEEDUP}: {}",
        verdicts.join("; ")
    );
    s
}

/// Wall times (all) and variants/s (median) per row, for results.json.
pub fn json(p: &SweepPart) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = p
        .rows
        .iter()
        .map(|r| {
            let runs = match &r.wall {
                Outcome::Ok { runs_s, .. } => runs_s.clone(),
                Outcome::NotAvailable(_) => Vec::new(),
            };
            serde_json::json!({
                "system": r.system,
                "variants": r.variants,
                "jobs": r.jobs,
                "wall_runs_s": runs,
                "wall_median_s": median(&runs),
                "cpu_runs_s": r.cpu_s,
                "cpu_median_s": median(&r.cpu_s),
                "variants_per_s": r.variants_per_s(),
                "speedup": if r.jobs == 1 { Some(1.0) } else { p.speedup(&r.system) },
                "not_available": match &r.wall {
                    Outcome::NotAvailable(why) => Some(why.as_str()),
                    Outcome::Ok { .. } => None,
                },
            })
        })
        .collect();
    serde_json::json!({
        "cores": p.cores,
        "load_before": p.load_before,
        "load_after": p.load_after,
        "rows": rows,
    })
}

#[cfg(test)]
pub fn fake() -> SweepPart {
    let row = |system: &str, jobs: usize, t: f64| SweepRow {
        system: system.into(),
        variants: 32,
        jobs,
        wall: Outcome::Ok {
            runs_s: vec![t * 1.1, t, t * 0.9],
            note: String::new(),
        },
        cpu_s: vec![0.8 * t],
    };
    SweepPart {
        rows: vec![
            row("chain", 1, 1.0),
            row("chain", 2, 0.5),
            row("robotenis", 1, 2.0),
            SweepRow {
                wall: Outcome::NotAvailable("no robotenis.ssp".into()),
                cpu_s: Vec::new(),
                ..row("robotenis", 2, 0.0)
            },
        ],
        cores: 2,
        load_before: "0.50 0.40 0.30".into(),
        load_after: "1.50 0.60 0.35".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variants_per_second_and_speedup_from_the_medians() {
        let p = fake();
        assert_eq!(p.rows[0].variants_per_s(), Some(32.0));
        assert_eq!(p.speedup("chain"), Some(2.0));
        assert_eq!(p.speedup("robotenis"), None);
        let md = table(&p, 3);
        for row in [
            "| chain | 32 | 1 | 1.000 | 0.80 | 0.80 | 32.0 | 1.00 |",
            "| chain | 32 | 2 | 0.500 | 0.40 | 0.80 | 64.0 | 2.00 |",
            "| robotenis | 32 | 2 | n/a: no robotenis.ssp | - | - | - | - |",
        ] {
            assert!(md.contains(row), "{row}\n{md}");
        }
        assert!(md.contains("before: 0.50 0.40 0.30, after: 1.50 0.60 0.35 (2 cores)"));
        assert!(
            md.contains(">= 1.6: chain: met (2.00); robotenis: n/a"),
            "{md}"
        );
        let j = json(&p);
        assert_eq!(j["rows"][1]["speedup"], 2.0);
        assert_eq!(j["rows"][3]["not_available"], "no robotenis.ssp");
        assert!(j["rows"][3]["variants_per_s"].is_null());
        assert_eq!(j["rows"][0]["cpu_median_s"], 0.8);
        if cfg!(target_os = "linux") {
            assert!(children_cpu_s().is_some_and(|c| c >= 0.0));
        }
    }
}
