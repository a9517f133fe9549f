//! `mrsim` on whole systems of first_order FMUs that each test writes as an .ssd beside a copy
//! of the packaged first_order.fmu (`util::packaged_fmu`). The built binary is run
//! as a user would run it: exit codes, stderr, the CSV on disk.
//!
//! first_order: y' = (u - y)/T_c, exact over each step with u held:
//! y(t + h) = u + (y(t) - u) exp(-h/T_c); parameters T_c, y0; input u; output y with no
//! feedthrough.

#[path = "load_util.rs"]
mod util;

use std::path::{Path, PathBuf};

use util::{mrsim, packaged_fmu, stderr};

/// A fresh folder holding a copy of first_order.fmu, removed when dropped (nothing is left
/// in /tmp).
fn workdir(name: &str) -> Workdir {
    let dir = tempfile::Builder::new()
        .prefix(&format!("mrsim-it-{name}-"))
        .tempdir()
        .unwrap();
    std::fs::copy(
        packaged_fmu("first_order"),
        dir.path().join("first_order.fmu"),
    )
    .unwrap();
    Workdir(dir)
}

/// A test's folder: a path, removed on drop.
struct Workdir(tempfile::TempDir);

impl std::ops::Deref for Workdir {
    type Target = Path;
    fn deref(&self) -> &Path {
        self.0.path()
    }
}

/// One first_order instance: name, period annotation, parameters.
struct C<'a> {
    name: &'a str,
    period: Option<&'a str>,
    params: &'a [(&'a str, &'a str)],
}

fn c<'a>(name: &'a str, period: Option<&'a str>, params: &'a [(&'a str, &'a str)]) -> C<'a> {
    C {
        name,
        period,
        params,
    }
}

/// An .ssd of first_order components; connections are (from, connector, to, connector).
fn ssd(components: &[C], connections: &[(&str, &str, &str, &str)], experiment: &str) -> String {
    let mut s = String::from(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="test"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:dc="urn:delta-cosim:ssp:rate">
  <ssd:System name="test">
    <ssd:Elements>
"#,
    );
    for comp in components {
        s += &format!(
            r#"      <ssd:Component name="{}" source="first_order.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
"#,
            comp.name
        );
        if !comp.params.is_empty() {
            s += "        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>\n";
            s += "          <ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n";
            for (n, v) in comp.params {
                s += &format!(
                    "            <ssv:Parameter name=\"{n}\"><ssv:Real value=\"{v}\"/></ssv:Parameter>\n"
                );
            }
            s += "          </ssv:Parameters></ssv:ParameterSet>\n";
            s += "        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n";
        }
        if let Some(p) = comp.period {
            s += &format!(
                "        <ssd:Annotations><ssc:Annotation type=\"org.delta-cosim.rate\">\
                 <dc:Rate period=\"{p}\"/></ssc:Annotation></ssd:Annotations>\n"
            );
        }
        s += "      </ssd:Component>\n";
    }
    s += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for (a, ac, b, bc) in connections {
        s += &format!(
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{ac}\" \
             endElement=\"{b}\" endConnector=\"{bc}\"/>\n"
        );
    }
    s += "    </ssd:Connections>\n  </ssd:System>\n";
    s += &format!("  <ssd:DefaultExperiment {experiment}/>\n");
    s += "</ssd:SystemStructureDescription>\n";
    s
}

fn write_ssd(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("system.ssd");
    std::fs::write(&path, text).unwrap();
    path
}

/// A parsed results CSV: column names and rows.
struct Csv {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Csv {
    fn read(path: &Path) -> Csv {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let names = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        Csv { names, rows }
    }

    fn col(&self, name: &str) -> Vec<f64> {
        let j = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.names));
        self.rows.iter().map(|r| r[j]).collect()
    }
}

fn run_ok(dir: &Path, args: &[&str]) -> Csv {
    let o = mrsim(args, dir);
    assert!(o.status.success(), "mrsim {args:?}: {}", stderr(&o));
    let out = args
        .iter()
        .position(|a| *a == "--out")
        .map(|i| args[i + 1])
        .unwrap_or("results.csv");
    Csv::read(&dir.join(out))
}

#[test]
fn chain_at_one_rate_matches_the_discrete_solution() {
    let dir = workdir("chain");
    let text = ssd(
        &[
            c("a", Some("1/100"), &[("T_c", "0.5"), ("y0", "1")]),
            c("b", Some("1/100"), &[("T_c", "0.2"), ("y0", "0")]),
        ],
        &[("a", "y", "b", "u")],
        r#"startTime="0" stopTime="2""#,
    );
    let ssd = write_ssd(&dir, &text);
    let csv = run_ok(
        &dir,
        &[
            "run",
            ssd.to_str().unwrap(),
            "--signals",
            "a.y,b.y,a.u,b.u",
            "--output-interval",
            "1/100",
        ],
    );
    let (t, a, b, ua, ub) = (
        csv.col("time"),
        csv.col("a.y"),
        csv.col("b.y"),
        csv.col("a.u"),
        csv.col("b.u"),
    );
    assert_eq!(t.len(), 201);
    let h = 0.01f64;
    let (ea, eb) = ((-h / 0.5).exp(), (-h / 0.2).exp());
    let (mut xa, mut xb) = (1.0f64, 0.0f64);
    for n in 0..t.len() {
        assert_eq!(t[n].to_bits(), (n as f64 / 100.0).to_bits());
        assert!((a[n] - xa).abs() < 1e-12, "a at n = {n}: {} vs {xa}", a[n]);
        assert!((b[n] - xb).abs() < 1e-12, "b at n = {n}: {} vs {xb}", b[n]);
        assert_eq!(ub[n], a[n], "b's input is a's output at the same instant");
        // a's input is unconnected: its start value throughout.
        let u = ua[0];
        (xa, xb) = (u + (xa - u) * ea, xa + (xb - xa) * eb);
        assert_eq!(ua[n], u);
    }
}

#[test]
fn fast_and_slow_rates_sample_at_exact_instants() {
    let dir = workdir("multirate");
    let text = ssd(
        &[
            c("fast", Some("0.0005"), &[("T_c", "0.05"), ("y0", "1")]),
            c("slow", Some("1/120"), &[("T_c", "0.03"), ("y0", "0")]),
        ],
        &[("fast", "y", "slow", "u")],
        r#"startTime="0" stopTime="0.5""#,
    );
    let ssd = write_ssd(&dir, &text);
    let csv = run_ok(
        &dir,
        &[
            "run",
            ssd.to_str().unwrap(),
            "--output-interval",
            "1/6000",
            "--signals",
            "fast.y,slow.u,slow.y",
        ],
    );
    let (t, fy, su, sy) = (
        csv.col("time"),
        csv.col("fast.y"),
        csv.col("slow.u"),
        csv.col("slow.y"),
    );
    assert_eq!(t.len(), 3001);
    let es = (-(1.0f64 / 120.0) / 0.03).exp();
    let mut s = 0.0f64;
    for k in 0..=60 {
        let row = 50 * k;
        // The slow component's sample times are exactly k/120 s, to the last bit.
        assert_eq!(t[row].to_bits(), (k as f64 / 120.0).to_bits(), "k = {k}");
        // Its input is the fast component's output at that instant ...
        assert_eq!(su[row], fy[row], "k = {k}");
        // ... held until its next point, while the fast output moves on.
        for r in row..(row + 50).min(t.len()) {
            assert_eq!(su[r], su[row]);
        }
        assert!((sy[row] - s).abs() < 1e-12, "slow.y at k = {k}");
        s = su[row] + (s - su[row]) * es;
    }
    // The fast output is held between its own points (every 3 ticks) and moves at each.
    assert_eq!(fy[1], fy[0]);
    assert_eq!(fy[2], fy[0]);
    assert!(fy[3] < fy[0]);
}

#[test]
fn jacobi_equals_sample_hold_without_feedthrough_and_runs_are_deterministic() {
    let dir = workdir("jacobi");
    let text = ssd(
        &[
            c("fast", Some("1/2000"), &[("T_c", "0.05"), ("y0", "1")]),
            c("slow", Some("1/120"), &[("T_c", "0.03")]),
            c("back", Some("1/120"), &[("T_c", "0.01")]),
        ],
        &[("fast", "y", "slow", "u"), ("slow", "y", "back", "u")],
        r#"startTime="0" stopTime="0.25""#,
    );
    let ssd = write_ssd(&dir, &text);
    let ssd = ssd.to_str().unwrap();
    let bytes = |args: &[&str]| {
        let o = mrsim(args, &dir);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read(dir.join(args[args.len() - 1])).unwrap()
    };
    let sh1 = bytes(&["run", ssd, "--out", "sh1.csv"]);
    let sh2 = bytes(&["run", ssd, "--out", "sh2.csv"]);
    let ja = bytes(&["run", ssd, "--algorithm", "jacobi", "--out", "ja.csv"]);
    assert_eq!(sh1, sh2, "same inputs, same bytes");
    // first_order has no direct feedthrough, so no path gains a step of delay under jacobi:
    // the two algorithms agree exactly (the mock tests in runner.rs show the one-step lag
    // on a feedthrough path).
    assert_eq!(sh1, ja);
}

/// Runs `mrsim validate` and `mrsim run` on a bad system: exit code 2, one `mrsim: error:`
/// line naming every word of `names`.
fn assert_bad(name: &str, text: &str, names: &[&str]) {
    let dir = workdir(name);
    let ssd = write_ssd(&dir, text);
    for cmd in ["validate", "run"] {
        let o = mrsim(&[cmd, ssd.to_str().unwrap()], &dir);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name} ({cmd}): {err}");
        let line = err
            .lines()
            .find(|l| l.starts_with("mrsim: error: "))
            .unwrap_or_else(|| panic!("{name}: no error line in {err}"));
        for n in names {
            assert!(line.contains(n), "{name}: `{n}` not in: {line}");
        }
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn bad_systems_are_named_and_exit_2() {
    let exp = r#"startTime="0" stopTime="1""#;
    let two = |p: Option<&'static str>| {
        vec![
            c("a", p, &[]),
            c("b", Some("1/100"), &[]),
            c("c", Some("1/100"), &[]),
        ]
    };
    assert_bad(
        "unknown-component",
        &ssd(&two(None), &[("nope", "y", "b", "u")], exp),
        &["nope"],
    );
    assert_bad(
        "wrong-connector",
        &ssd(&two(None), &[("a", "zzz", "b", "u")], exp),
        &["zzz"],
    );
    assert_bad(
        "input-to-input",
        &ssd(&two(None), &[("a", "u", "b", "u")], exp),
        &["a", "u"],
    );
    assert_bad(
        "period-0",
        &ssd(&two(Some("0")), &[("a", "y", "b", "u")], exp),
        &["a", "period"],
    );
    assert_bad(
        "stop-before-start",
        &ssd(&two(None), &[], r#"startTime="1" stopTime="0.5""#),
        &["stop"],
    );
    assert_bad(
        "two-sources",
        &ssd(
            &two(None),
            &[("a", "y", "c", "u"), ("b", "y", "c", "u")],
            exp,
        ),
        &["c", "u"],
    );
}

#[test]
fn missing_file_and_bad_arguments_exit_2() {
    let dir = workdir("args");
    let o = mrsim(&["run", "does-not-exist.ssd"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does-not-exist.ssd"), "{}", stderr(&o));
    let o = mrsim(&["run", "x.ssd", "--stop", "soon"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with("mrsim: error: "), "{}", stderr(&o));
}

#[test]
fn info_prints_tick_and_hyperperiod() {
    let dir = workdir("info");
    let text = ssd(
        &[
            c("joint", Some("1/2000"), &[]),
            c("camera", Some("1/120"), &[]),
        ],
        &[("joint", "y", "camera", "u"), ("camera", "y", "joint", "u")],
        r#"startTime="0" stopTime="1""#,
    );
    let ssd = write_ssd(&dir, &text);
    let o = mrsim(&["info", ssd.to_str().unwrap()], &dir);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.contains("tick: 1/6000 s"), "{out}");
    assert!(out.contains("hyperperiod: 1/40 s = 0.025 s"), "{out}");
    assert!(out.contains("0.008333333333333333 (50): camera\n"), "{out}");
    let o = mrsim(&["validate", ssd.to_str().unwrap()], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn plot_and_param_override() {
    let dir = workdir("plot");
    let text = ssd(
        &[c("a", Some("1/100"), &[("T_c", "0.5"), ("y0", "1")])],
        &[],
        r#"startTime="0" stopTime="1""#,
    );
    let ssd = write_ssd(&dir, &text);
    let csv = run_ok(
        &dir,
        &[
            "run",
            ssd.to_str().unwrap(),
            "--param",
            "a.y0=3",
            "--plot",
            "p.png",
        ],
    );
    assert_eq!(csv.col("a.y")[0], 3.0);
    let png = std::fs::read(dir.join("p.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn a_failing_fmu_exits_1_and_keeps_the_rows_through_the_failing_instant() {
    let dir = workdir("fail");
    let text = ssd(
        &[
            c("a", Some("1/100"), &[("T_c", "0.5"), ("y0", "1")]),
            c("b", Some("1/100"), &[]),
        ],
        &[("a", "y", "b", "u")],
        r#"startTime="0" stopTime="1""#,
    );
    let ssd = write_ssd(&dir, &text);
    // first_order's test hook: panic inside step number 30 (the step from t = 0.29 s).
    let o = mrsim(
        &[
            "run",
            ssd.to_str().unwrap(),
            "--param",
            "a.debug_panic_at_step=30",
        ],
        &dir,
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    let line = err
        .lines()
        .find(|l| l.starts_with("mrsim: error: "))
        .unwrap_or_else(|| panic!("no error line in {err}"));
    for word in [
        "system.ssd",
        "`a`",
        "fmi2DoStep",
        "t = 0.29 s",
        "results.csv",
    ] {
        assert!(line.contains(word), "`{word}` not in: {line}");
    }
    // A failed run keeps its rows as `<out>.partial` (docs/reliability.md).
    let text = std::fs::read_to_string(dir.join("results.csv.partial")).unwrap();
    assert!(text.ends_with('\n'), "complete rows only");
    let csv = Csv::read(&dir.join("results.csv.partial"));
    // The row at 0.29 s was complete before the step from it failed.
    assert_eq!(csv.rows.len(), 30, "rows 0 .. 0.29 s");
    assert!(csv.rows.iter().all(|r| r.len() == 3));
    assert_eq!(csv.col("time")[29], 0.29);
}
