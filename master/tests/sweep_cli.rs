//! `mrsim sweep` from the command line (docs/sweeps.md) on a 2-chain of first_order FMUs:
//! a local run with --jobs 2 whose failing variants are recorded without stopping the others,
//! the same table from --index tasks and `collect` (what a Slurm array does), the sbatch
//! script, and bad plans refused before anything runs with one line and exit 2.
//!
//! first_order: y' = (u - y)/T_c, exact over each step with u held, so with u = 0 the first
//! lag's output at t is y0 exp(-t/T_c) (the product of the steps' factors, to round-off).

use std::path::Path;

#[path = "load_util.rs"]
mod util;
use util::{error_lines, mrsim};

/// a -> b, both at 1/100 s, stop 1 s, beside a copy of first_order.fmu.
fn chain(dir: &Path) {
    std::fs::copy(
        fmu_packaging::testing::fmu("first_order"),
        dir.join("first_order.fmu"),
    )
    .unwrap();
    let comp = |name: &str| {
        format!(
            r#"      <ssd:Component name="{name}" source="first_order.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:Annotations><ssc:Annotation type="org.delta-cosim.rate"><dc:Rate period="1/100"/></ssc:Annotation></ssd:Annotations>
      </ssd:Component>
"#
        )
    };
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="chain"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:dc="urn:delta-cosim:ssp:rate">
  <ssd:System name="chain">
    <ssd:Elements>
{}{}    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#,
        comp("a"),
        comp("b")
    );
    std::fs::write(dir.join("chain.ssd"), ssd).unwrap();
}

/// 3 time constants x 2 panic steps (0: none; 30: first_order's test hook panics inside step
/// 30, the step from t = 0.29 s): 6 variants, 3 of which fail.
const PLAN: &str = r#"
system = "chain.ssd"
stop = 1
[fixed]
"a.y0" = 1
[[parameter]]
name = "a.T_c"
values = [0.5, 1, 2]
[[parameter]]
name = "b.debug_panic_at_step"
values = [0, 30]
[[metric]]
name = "a_final"
kind = "final"
signal = "a.y"
[[metric]]
name = "b_max"
kind = "max"
signal = "b.y"
[[metric]]
name = "a_above"
kind = "time_above"
signal = "a.y"
threshold = 0.5
"#;

#[test]
fn a_local_sweep_with_two_jobs_records_failures_and_equals_the_collected_tasks() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    chain(d);
    std::fs::write(d.join("plan.toml"), PLAN).unwrap();
    let o = mrsim(&["sweep", "validate", "plan.toml"], d);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        String::from_utf8_lossy(&o.stdout),
        "plan.toml: 6 variants, 3 metrics: ok\n"
    );

    let o = mrsim(
        &["sweep", "run", "plan.toml", "--jobs", "2", "--out", "local"],
        d,
    );
    // Three variants failed: exit 1, one line; the others ran and the table is written.
    assert_eq!(o.status.code(), Some(1));
    let lines = error_lines(&o);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].contains("3 of 6 variants failed") && lines[0].contains("local/summary.csv"),
        "{}",
        lines[0]
    );
    let table = std::fs::read_to_string(d.join("local/summary.csv")).unwrap();
    let rows: Vec<Vec<String>> = csv::Reader::from_reader(table.as_bytes())
        .records()
        .map(|r| r.unwrap().iter().map(str::to_string).collect())
        .collect();
    assert!(table.starts_with(
        "index,a.T_c,b.debug_panic_at_step,a_final,b_max,a_above,status,exit,error\n"
    ));
    assert_eq!(rows.len(), 6);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], i.to_string(), "rows in index order");
        let t_c: f64 = ["0.5", "1", "2"][i / 2].parse().unwrap();
        assert_eq!(r[1], ["0.5", "1", "2"][i / 2]);
        if i % 2 == 0 {
            assert_eq!(&r[6..], ["ok", "0", ""], "{r:?}");
            let final_a: f64 = r[3].parse().unwrap();
            assert!((final_a - (-1.0 / t_c).exp()).abs() < 1e-12, "{r:?}");
            // b lags a: below a's start, above 0.
            let b_max: f64 = r[4].parse().unwrap();
            assert!(b_max > 0.0 && b_max < 1.0, "{r:?}");
            // a.y = exp(-t/T_c) > 0.5 while t < T_c ln 2, on the 1/100 s grid.
            let above: f64 = r[5].parse().unwrap();
            let want = (((t_c * 2f64.ln()) * 100.0).ceil() / 100.0).min(1.0);
            assert!((above - want).abs() < 1e-9, "{above} vs {want}");
        } else {
            assert_eq!(&r[3..6], ["", "", ""]);
            assert_eq!(&r[6..8], ["failed", "1"], "{r:?}");
            for word in ["chain.ssd", "`b`", "fmi2DoStep", "t = 0.29 s"] {
                assert!(r[8].contains(word), "`{word}` not in {}", r[8]);
            }
        }
    }
    let timings = std::fs::read_to_string(d.join("local/timings.csv")).unwrap();
    assert_eq!(timings.lines().count(), 7);
    assert!(timings.starts_with("index,wall_s\n0,"));

    // As a scheduler runs it: task i runs variants 2i, 2i+1; then collect. Same bytes.
    for i in 0..3 {
        let o = mrsim(
            &[
                "sweep",
                "run",
                "plan.toml",
                "--index",
                &i.to_string(),
                "--chunk",
                "2",
                "--out",
                "tasks",
            ],
            d,
        );
        // Each task holds one failing variant: recorded, and the task exits 1.
        assert_eq!(o.status.code(), Some(1));
        assert_eq!(error_lines(&o).len(), 1);
    }
    let o = mrsim(&["sweep", "collect", "tasks"], d);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read(d.join("tasks/summary.csv")).unwrap(),
        table.as_bytes(),
        "collected tasks = local run, byte for byte"
    );
    let parquet = |dir: &str| std::fs::read(d.join(dir).join("summary.parquet")).unwrap();
    assert_eq!(parquet("tasks"), parquet("local"), "summary.parquet too");

    // A task that never ran: its row is `missing` and collect says which (exit 1).
    std::fs::remove_file(d.join("tasks/parts/4.csv")).unwrap();
    let o = mrsim(&["sweep", "collect", "tasks"], d);
    assert_eq!(o.status.code(), Some(1));
    assert!(error_lines(&o)[0].contains("no result for variant(s) 4"));
    let t = std::fs::read_to_string(d.join("tasks/summary.csv")).unwrap();
    assert!(t.contains("\n4,,,,,,missing,,"), "{t}");

    // An index past the plan is bad input.
    let o = mrsim(
        &[
            "sweep",
            "run",
            "plan.toml",
            "--index",
            "6",
            "--out",
            "tasks",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(error_lines(&o)[0].contains("the plan has 6 variants"));
}

#[test]
fn the_sbatch_script_is_a_job_array_of_index_tasks() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    chain(d);
    std::fs::write(d.join("plan.toml"), PLAN).unwrap();
    let o = mrsim(
        &[
            "sweep",
            "plan",
            "plan.toml",
            "--slurm",
            "--tasks",
            "2",
            "--chunk",
            "4",
            "--out",
            "out",
        ],
        d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let script = std::fs::read_to_string(d.join("out/sweep.sbatch")).unwrap();
    assert!(script.starts_with("#!/bin/sh\n"));
    // 6 variants, 4 per task: tasks 0 and 1, at most 2 at once.
    assert!(script.contains("\n#SBATCH --array=0-1%2\n"), "{script}");
    assert!(
        script.contains("sweep run ")
            && script.contains("--index \"$SLURM_ARRAY_TASK_ID\" --chunk 4 --out "),
        "{script}"
    );
    // Without --slurm: the variants, one line each.
    let o = mrsim(&["sweep", "plan", "plan.toml"], d);
    let list = String::from_utf8_lossy(&o.stdout);
    assert_eq!(list.lines().count(), 7);
    assert_eq!(list.lines().nth(6), Some("5,2,30"));
}

#[test]
fn bad_plans_fail_before_running_with_one_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    chain(d);
    let cases: &[(&str, &str, &str)] = &[
        ("a.T_c", "b.T_cc", "plan.toml: parameter[1] (b.T_cc): "),
        (
            "values = [0.5, 1, 2]",
            "range = { from = 2, to = 1 }",
            "plan.toml: parameter[1].range: empty range: from 2 > to 1",
        ),
        (
            "values = [0.5, 1, 2]",
            "distribution = { normal = [1, 0] }",
            "plan.toml: parameter[1].distribution.normal: sigma 0 must be positive",
        ),
        (
            "signal = \"b.y\"",
            "signal = \"b.z\"",
            "plan.toml: metric[2].signal: `b.z`",
        ),
        (
            "system = \"chain.ssd\"",
            "system = \"nope.ssd\"",
            "plan.toml: system: ",
        ),
        (
            "kind = \"max\"",
            "kind = \"median\"",
            "plan.toml: metric[2].kind: unknown kind",
        ),
    ];
    for (from, to, want) in cases {
        let text = PLAN.replacen(from, to, 1);
        assert_ne!(text, PLAN);
        std::fs::write(d.join("plan.toml"), text).unwrap();
        for args in [
            &["sweep", "run", "plan.toml", "--jobs", "2", "--out", "out"][..],
            &["sweep", "validate", "plan.toml"][..],
            &["sweep", "plan", "plan.toml", "--slurm", "--out", "out"][..],
        ] {
            let o = mrsim(args, d);
            assert_eq!(o.status.code(), Some(2), "{to}: {args:?}");
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(err.lines().count(), 1, "one line: {err}");
            assert!(
                err.starts_with(&format!("mrsim: error: {want}")),
                "{err}\nwanted: {want}"
            );
        }
        assert!(!d.join("out").exists(), "{to}: nothing ran");
    }
    let o = mrsim(&["sweep", "run", "missing.toml"], d);
    assert_eq!(o.status.code(), Some(2));
    assert!(error_lines(&o)[0].contains("missing.toml"));
}

/// A summary table as `mrsim sweep run` writes it: 3 speeds x 4 seeds, one failed row.
const SUMMARY: &str = "index,s,seed,e,status,exit,error\n\
    0,0.5,1,0.001,ok,0,\n1,0.5,2,0.002,ok,0,\n2,0.5,3,0.003,ok,0,\n3,0.5,4,,failed,1,\"x, y\"\n\
    4,1,1,0.004,ok,0,\n5,1,2,0.005,ok,0,\n6,1,3,0.006,ok,0,\n7,1,4,0.007,ok,0,\n\
    8,2,1,0.008,ok,0,\n9,2,2,0.009,ok,0,\n10,2,3,0.01,ok,0,\n11,2,4,0.011,ok,0,\n";

#[test]
fn sweep_plot_writes_a_png_of_the_ok_rows() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("summary.csv"), SUMMARY).unwrap();
    let o = mrsim(
        &[
            "sweep",
            "plot",
            "summary.csv",
            "--x",
            "s",
            "--y",
            "e",
            "--out",
            "e.png",
        ],
        d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The failed row is left out.
    assert_eq!(String::from_utf8_lossy(&o.stdout), "11 runs: e.png\n");
    let png = std::fs::read(d.join("e.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
    assert_eq!((&png[12..16], be(16), be(20)), (&b"IHDR"[..], 900, 600));
}

#[test]
fn sweep_plot_bad_input_is_one_error_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("summary.csv"), SUMMARY).unwrap();
    let failed_only: String = SUMMARY
        .lines()
        .enumerate()
        .filter(|(i, l)| *i == 0 || l.contains(",failed,"))
        .map(|(_, l)| format!("{l}\n"))
        .collect();
    std::fs::write(d.join("failed.csv"), failed_only).unwrap();
    std::fs::write(
        d.join("text.csv"),
        SUMMARY.replace("0,0.5,1,0.001", "0,fast,1,0.001"),
    )
    .unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["summary.csv", "--x", "s", "--y", "nope", "--out", "p.png"],
            "`summary.csv`: no column `nope` (columns: index, s, seed, e, status, exit, error)",
        ),
        (
            &["failed.csv", "--x", "s", "--y", "e", "--out", "p.png"],
            "`failed.csv`: no row with status ok",
        ),
        (
            &["summary.csv", "--x", "s", "--y", "e", "--out", "p.svg"],
            "--out `p.svg`: the plot is a .png file",
        ),
        (
            &[
                "summary.csv",
                "--x",
                "s",
                "--y",
                "e",
                "--out",
                "summary.csv",
            ],
            "--out `summary.csv`: the plot is a .png file",
        ),
        (
            &["text.csv", "--x", "s", "--y", "e", "--out", "p.png"],
            "`text.csv`: line 2: `s` is not a number",
        ),
        (
            &["missing.csv", "--x", "s", "--y", "e", "--out", "p.png"],
            "`missing.csv`: cannot read the table",
        ),
    ];
    for (args, want) in cases {
        let o = mrsim(&[&["sweep", "plot"][..], args].concat(), d);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "one line: {err}");
        assert!(
            err.starts_with(&format!("mrsim: error: {want}")),
            "{err}\nwanted: {want}"
        );
        assert!(!d.join("p.png").exists() && !d.join("p.svg").exists());
    }
    assert_eq!(
        std::fs::read_to_string(d.join("summary.csv")).unwrap(),
        SUMMARY
    );
}
