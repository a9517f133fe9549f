//! What is measured: (a) first_order chains on every peer, (b, c) robotenis against the
//! monolithic loop, (d) load and step scaling of chains and random DAGs.

use std::fs;
use std::path::Path;
use std::process::Command;

use anyhow::{Context, Result, bail};

use super::peers::{Report, inprocess, json_line, process, python_peer};
use super::results::{Outcome, PeerRow, Robotenis, ScaleRow};
use super::systems::{
    chain_edges, dag_inputs, random_dag_edges, ssd, system, write_ssd, write_ssp,
};
use super::{CHAINS, PEERS, RECORDINGS, SIZES, STEP_S, TOPOLOGIES, Tools};
use crate::Ctx;

pub fn part_a(
    ctx: &Ctx,
    tools: &Tools,
    fmu: &Path,
    stop_s: f64,
    reps: usize,
) -> Result<Vec<PeerRow>> {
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

pub fn part_bc(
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
        Ok(line) => match Report::parse(&line) {
            Ok(report) => Outcome::Ok {
                runs_s: report.run_s,
                note: "models::closed_loop::run_closed_loop".into(),
            },
            Err(e) => bail!("closed_loop_bench printed {line}: {e}"),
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
pub fn part_d(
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
