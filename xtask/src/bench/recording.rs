//! Part (f), issue 19: the cost of recording. Whole `mrsim run` processes on the 2-FMU
//! first_order chain, 100 s at 0.5 ms: one row against every output at every step (200,001
//! rows of time and two outputs) to CSV and to Parquet, interleaved per repetition so every
//! variant sees the same load; and the peak RSS of robotenis recording every output to
//! Parquet for two run lengths (flat memory: row groups are streamed).

use std::fmt::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};

use super::peers::inprocess;
use super::results::median;
use super::systems::{chain_edges, ssd, write_ssd};
use super::{STEP, STEP_S, Tools};
use crate::Ctx;
use crate::util::shown;

const STOP_S: f64 = 100.0;
pub const TARGET_US_PER_ROW: f64 = 0.3;
pub const TARGET_CSV_RATIO: f64 = 3.0;

/// Part (f)'s markdown: the table, its two targets, and the Parquet peak RSS.
pub fn part_f(ctx: &Ctx, tools: &Tools, fmu: &Path, reps: usize, quick: bool) -> Result<String> {
    let ssd_path = tools.dir.join("chain2-recording.ssd");
    write_ssd(
        ctx,
        &ssd_path,
        &ssd("chain2", 2, &chain_edges(2), &fmu.display().to_string()),
    )?;
    let out = |name: &str| tools.dir.join("out").join(name).display().to_string();
    let stop = STOP_S.to_string();
    let variants: [(&str, [String; 4]); 3] = [
        (
            "one row",
            [
                "--output-interval".into(),
                stop.clone(),
                "--out".into(),
                out("e-one.csv"),
            ],
        ),
        (
            "every output, CSV",
            [
                "--output-interval".into(),
                STEP.into(),
                "--out".into(),
                out("e-all.csv"),
            ],
        ),
        (
            "every output, Parquet",
            [
                "--output-interval".into(),
                STEP.into(),
                "--out".into(),
                out("e-all.parquet"),
            ],
        ),
    ];
    let mut runs = vec![Vec::new(); variants.len()];
    for _ in 0..reps {
        for (v, (_, args)) in variants.iter().enumerate() {
            let mut cmd = Command::new(&tools.mrsim);
            cmd.arg("run")
                .arg(&ssd_path)
                .args(["--stop", &stop])
                .args(args);
            let line = shown(&cmd);
            let t0 = Instant::now();
            let o = cmd
                .stdin(Stdio::null())
                .stderr(Stdio::piped())
                .output()
                .with_context(|| format!("cannot start `{line}`"))?;
            runs[v].push(t0.elapsed().as_secs_f64());
            if !o.status.success() {
                bail!(
                    "`{line}` failed ({}): {}",
                    o.status,
                    String::from_utf8_lossy(&o.stderr).trim()
                );
            }
        }
    }
    let rows = (STOP_S / STEP_S).round() as u64 + 1;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n(f) recording cost: `mrsim run` on the 2-FMU first_order chain, {STOP_S} s at 0.5 ms \
         ({rows} rows of time and 2 outputs), whole process, median of {reps}\n\n\
         | recording | time [ms] | added per row [us] | ratio to one row | file [MB] |\n\
         |---|---:|---:|---:|---:|"
    );
    let base = median(&runs[0]).unwrap_or(f64::NAN);
    let mut verdicts = Vec::new();
    for ((name, args), r) in variants.iter().zip(&runs) {
        let t = median(r).unwrap_or(f64::NAN);
        let per_row = (t - base) * 1e6 / rows as f64;
        let size = std::fs::metadata(&args[3]).map_or(f64::NAN, |m| m.len() as f64 / 1e6);
        let added = if *name == "one row" {
            "-".to_string()
        } else {
            format!("{per_row:.3}")
        };
        let _ = writeln!(
            s,
            "| {name} | {:.1} | {added} | {:.2} | {size:.2} |",
            t * 1e3,
            t / base
        );
        if *name == "every output, CSV" {
            let ok = |met: bool| if met { "met" } else { "MISSED" };
            verdicts.push(format!(
                "- recording every output to CSV adds <= {TARGET_US_PER_ROW} us/row: {} ({per_row:.3} us/row)",
                ok(per_row <= TARGET_US_PER_ROW)
            ));
            verdicts.push(format!(
                "- the CSV run within {TARGET_CSV_RATIO}x of the one-row run: {} ({:.2}x)",
                ok(t / base <= TARGET_CSV_RATIO),
                t / base
            ));
        }
    }
    let _ = writeln!(s, "\nTargets (f):\n\n{}", verdicts.join("\n"));

    // Peak RSS: robotenis, every output to Parquet at 0.5 ms, a short and a long run.
    let robotenis = ctx.fmu_dir().join("robotenis.ssp");
    if !robotenis.is_file() {
        let _ = writeln!(
            s,
            "\nParquet peak RSS: n/a ({} missing)",
            ctx.show(&robotenis)
        );
        return Ok(s);
    }
    let lengths: [f64; 2] = if quick { [10.0, 60.0] } else { [60.0, 3600.0] };
    let _ = writeln!(
        s,
        "\nParquet peak RSS, robotenis recording every output (about 80 columns) at 0.5 ms, \
         mrsim in-process:\n\n| simulated [s] | rows | peak RSS [MB] | file [MB] | run [s] |\n|---:|---:|---:|---:|---:|"
    );
    for stop_s in lengths {
        let file = tools
            .dir
            .join("out")
            .join(format!("e-robotenis-{stop_s}.parquet"));
        let (_, run, hwm) = inprocess(tools, &robotenis, stop_s, 1, Some((&file, "*")))?;
        let size = std::fs::metadata(&file).map_or(f64::NAN, |m| m.len() as f64 / 1e6);
        let _ = writeln!(
            s,
            "| {stop_s} | {} | {} | {size:.1} | {} |",
            (stop_s / STEP_S).round() as u64 + 1,
            hwm.map_or("n/a".into(), |kb| format!("{:.1}", kb as f64 / 1024.0)),
            run.median().map_or("n/a".into(), |t| format!("{t:.1}")),
        );
        let _ = std::fs::remove_file(&file);
    }
    Ok(s)
}
