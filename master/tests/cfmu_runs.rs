//! The built `mrsim` binary on the C test FMUs of `tests/interop/cfmu` (compiled here with `cc`
//! against `master/tests/c/fmi2_min.h`, handed to them as "fmi2Functions.h"; skipped with a
//! note when there is no C compiler):
//!
//! - `stair.c` (the Reference FMU Stair's behaviour): an FMU that asks to terminate ends the
//!   run cleanly at the end of its last step, with the rows FMPy writes for Stair; a plain
//!   fmi2Discard is still a failure, with every row before it on disk.
//! - `echo.c` (y = prefix + u, Strings): String to String connections, String parameters from
//!   the .ssd and `--param`, String columns quoted per RFC 4180, and the note a default
//!   recording gives about the String outputs it leaves out.

#[path = "load_util.rs"]
mod util;

use std::path::{Path, PathBuf};
use std::process::Command;

use util::{Entry, run_mrsim, stderr, write_zip};

/// `tests/interop/cfmu`.
fn cfmu_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/interop/cfmu")
}

/// `dir/<model>.fmu` from `tests/interop/cfmu/<model>.c` and `<model>.xml`; None (and a note)
/// without a working C compiler.
fn c_fmu(dir: &Path, model: &str) -> Option<PathBuf> {
    let inc = dir.join("include");
    std::fs::create_dir_all(&inc).expect("include dir");
    std::fs::write(inc.join("fmi2Functions.h"), include_str!("c/fmi2_min.h")).expect("header");
    let so = dir.join(format!("{model}.so"));
    let status = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args([
            "-std=c99", "-Wall", "-Wextra", "-Werror", "-O0", "-shared", "-fPIC",
        ])
        .arg("-I")
        .arg(&inc)
        .arg("-o")
        .arg(&so)
        .arg(cfmu_dir().join(format!("{model}.c")))
        .arg("-lm")
        .status();
    match status {
        Ok(s) if s.success() => {}
        other => {
            eprintln!("skipped: no working C compiler ({other:?})");
            return None;
        }
    }
    let xml = std::fs::read(cfmu_dir().join(format!("{model}.xml"))).expect("model description");
    let bin = std::fs::read(&so).expect("library");
    let fmu = dir.join(format!("{model}.fmu"));
    let lib = format!("binaries/linux64/{model}.so");
    write_zip(
        &fmu,
        &[
            ("modelDescription.xml", Entry::File(&xml)),
            (&lib, Entry::File(&bin)),
        ],
    );
    Some(fmu)
}

/// The lines of `text` that start with `prefix`.
fn lines<'a>(text: &'a str, prefix: &str) -> Vec<&'a str> {
    text.lines().filter(|l| l.starts_with(prefix)).collect()
}

/// Stair's rows as FMPy writes them with its default output interval (the stepSize, 0.2 s):
/// t = k/5 for k = 0..=last, counter = 1 + floor(t) (the counter at a whole second is already
/// the new one), and FMPy's final row at fmi2LastSuccessfulTime = 9 s, counter = 10.
fn stair_rows(last: u32) -> Vec<(f64, i32)> {
    (0..=last)
        .map(|k| (f64::from(k) / 5.0, 1 + (k / 5) as i32))
        .collect()
}

/// `time,stair.counter` rows of a CSV.
fn counter_rows(csv: &Path) -> Vec<(f64, i32)> {
    let text = std::fs::read_to_string(csv).expect("csv");
    assert!(text.ends_with('\n'), "complete rows only");
    let mut it = text.lines();
    assert_eq!(it.next(), Some("time,stair.counter"));
    it.map(|l| {
        let (t, c) = l.split_once(',').expect("two columns");
        (
            t.parse().expect("time"),
            c.parse().expect("integer counter"),
        )
    })
    .collect()
}

#[test]
fn stair_asking_to_terminate_ends_the_run_cleanly_at_9_s() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "stair") else {
        return;
    };
    let fmu = fmu.to_str().expect("utf-8 path");
    for extra in [&[][..], &["--algorithm", "jacobi"][..], &["--isolate"][..]] {
        let mut args = vec!["run", fmu, "--output-interval", "0.2", "--out", "out.csv"];
        args.extend(extra);
        let o = run_mrsim(d.path(), &args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{extra:?}: {err}");
        assert!(lines(&err, "mrsim: error:").is_empty(), "{err}");
        let warnings = lines(&err, "mrsim: warning:");
        let [w] = warnings.as_slice() else {
            panic!("{extra:?}: one warning line expected: {err}")
        };
        for word in [
            "stair.fmu",
            "component `stair` asked to terminate the simulation",
            "fmi2DoStep from t = 8.8 s to 9 s",
            "fmi2Discard",
            "fmi2Terminated = true",
            "fmi2LastSuccessfulTime = 9 s",
            "the run ends at t = 9 s",
        ] {
            assert!(w.contains(word), "{extra:?}: `{word}` missing from: {w}");
        }
        // 0, 0.2, ..., 8.8 on the grid, then the end of the step the FMU completed: the rows
        // FMPy writes for Stair (its last one at fmi2LastSuccessfulTime).
        let rows = counter_rows(&d.path().join("out.csv"));
        assert_eq!(rows, stair_rows(45), "{extra:?}");
        assert_eq!(rows.last(), Some(&(9.0, 10)));
    }
    // With the default output interval (10 s / 500): the Discard comes in the step from 8.98 s,
    // and the last row is again t = 9 s, counter = 10.
    let o = run_mrsim(d.path(), &["run", fmu, "--out", "fine.csv"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let rows = counter_rows(&d.path().join("fine.csv"));
    assert_eq!(rows.len(), 451);
    assert_eq!(rows[449], (8.98, 9));
    assert_eq!(rows[450], (9.0, 10));
}

#[test]
fn stair_discarding_without_terminating_is_a_failure_with_the_rows_before_it() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "stair") else {
        return;
    };
    let fmu = fmu.to_str().expect("utf-8 path");
    for extra in [&[][..], &["--isolate"][..]] {
        let mut args = vec![
            "run",
            fmu,
            "--output-interval",
            "0.2",
            "--param",
            "stair.terminate=false",
            "--out",
            "out.csv",
        ];
        args.extend(extra);
        let o = run_mrsim(d.path(), &args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{extra:?}: {err}");
        let errors = lines(&err, "mrsim: error:");
        let [e] = errors.as_slice() else {
            panic!("{extra:?}: one error line expected: {err}")
        };
        for word in [
            "stair.fmu",
            "simulation failed",
            "component `stair`",
            "fmi2DoStep returned fmi2Discard at t = 8.8 s",
            "counter reached 10 at t = 9 s",
            "fmi2GetBooleanStatus(fmi2Terminated) = false",
            "out.csv",
        ] {
            assert!(e.contains(word), "{extra:?}: `{word}` missing from: {e}");
        }
        assert!(lines(&err, "mrsim: warning:").is_empty(), "{err}");
        // Every row through 8.8 s, the instant whose step failed (kept as `<out>.partial`).
        assert_eq!(
            counter_rows(&d.path().join("out.csv.partial")),
            stair_rows(44),
            "{extra:?}"
        );
    }
}

/// The fields of an RFC 4180 CSV (quoted fields may hold commas, `""` and line breaks).
fn parse_csv(text: &str) -> Vec<Vec<String>> {
    let (mut rows, mut row, mut field) = (Vec::new(), Vec::new(), String::new());
    let mut chars = text.chars().peekable();
    let mut quoted = false;
    while let Some(ch) = chars.next() {
        match (quoted, ch) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => field.push(c),
            (false, '"') if field.is_empty() => quoted = true,
            (false, ',') => row.push(std::mem::take(&mut field)),
            (false, '\n') => {
                row.push(std::mem::take(&mut field));
                rows.push(std::mem::take(&mut row));
            }
            (false, c) => field.push(c),
        }
    }
    assert!(
        !quoted && field.is_empty() && row.is_empty(),
        "complete rows only"
    );
    rows
}

/// a.y = a.prefix + a.u -> b.u, b.y = b.prefix + b.u; a.prefix holds a comma, quotes and a
/// line break (from the .ssd), a.u is set with --param.
fn echo_system(dir: &Path) -> Option<PathBuf> {
    c_fmu(dir, "echo")?;
    let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="echoes"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="echoes">
    <ssd:Elements>
      <ssd:Component name="a" source="echo.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="prefix"><ssv:String value="he said &quot;hi, there&quot;&#10;"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="echo.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5"/>
</ssd:SystemStructureDescription>
"#;
    let p = dir.join("echoes.ssd");
    std::fs::write(&p, ssd).expect("ssd");
    Some(p)
}

#[test]
fn strings_are_connected_set_and_recorded_per_rfc_4180() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(ssd) = echo_system(d.path()) else {
        return;
    };
    let ssd = ssd.to_str().expect("utf-8 path");
    let a_u = "x,\"y\"";
    let a_y = format!("he said \"hi, there\"\n{a_u}");
    let b_y = format!("b: {a_y}");
    for extra in [&[][..], &["--isolate"][..]] {
        let mut args = vec![
            "run",
            ssd,
            "--output-interval",
            "0.25",
            "--param",
            "b.prefix=b: ",
            "--param",
        ];
        let param = format!("a.u={a_u}");
        args.push(&param);
        args.extend(["--signals", "a.y,b.u,b.y,a.u,*.length", "--out", "out.csv"]);
        args.extend(extra);
        let o = run_mrsim(d.path(), &args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{extra:?}: {err}");
        assert!(
            !err.contains("mrsim: info:"),
            "strings were asked for: {err}"
        );
        let text = std::fs::read_to_string(d.path().join("out.csv")).expect("csv");
        // The String fields are quoted (comma, quotes, line break), quotes doubled.
        assert!(
            text.contains("\"he said \"\"hi, there\"\"\nx,\"\"y\"\"\""),
            "{text}"
        );
        let rows = parse_csv(&text);
        assert_eq!(
            rows[0],
            ["time", "a.y", "b.u", "b.y", "a.u", "a.length", "b.length"]
        );
        assert_eq!(rows.len(), 4, "header and t = 0, 0.25, 0.5");
        for (k, row) in rows[1..].iter().enumerate() {
            let t = (k as f64 * 0.25).to_string();
            let (ay, by) = (a_y.len().to_string(), b_y.len().to_string());
            assert_eq!(
                row,
                &[t.as_str(), &a_y, &a_y, &b_y, a_u, &ay, &by],
                "{extra:?}: row {k}"
            );
        }
    }
    // Without --signals: the numbers only, and one note naming the String outputs left out.
    let o = run_mrsim(d.path(), &["run", ssd, "--out", "default.csv"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    let notes = lines(&err, "mrsim: info:");
    assert_eq!(
        notes,
        [format!(
            "mrsim: info: {ssd}: String outputs are recorded only when --signals names them; \
             not recorded: a.y, b.y"
        )]
    );
    let text = std::fs::read_to_string(d.path().join("default.csv")).expect("csv");
    assert_eq!(text.lines().next(), Some("time,a.length,b.length"));
}
