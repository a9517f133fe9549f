//! The built `mrsim` binary on the C test FMUs of `tests/interop/cfmu` (compiled here with `cc`
//! against `master/tests/c/fmi2_min.h`, handed to them as "fmi2Functions.h"; skipped with a
//! note when there is no C compiler):
//!
//! - `stair.c` (the Reference FMU Stair's behaviour): an FMU that asks to terminate ends the
//!   run cleanly at the end of its last step, with the rows FMPy writes for Stair; a plain
//!   fmi2Discard is still a failure, with every row before it on disk.

#[path = "load_util.rs"]
mod util;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use util::{Entry, write_zip};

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

fn mrsim(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mrsim"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the mrsim binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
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
        let o = mrsim(d.path(), &args);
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
    let o = mrsim(d.path(), &["run", fmu, "--out", "fine.csv"]);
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
        let o = mrsim(d.path(), &args);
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
        // Every row through 8.8 s, the instant whose step failed.
        assert_eq!(
            counter_rows(&d.path().join("out.csv")),
            stair_rows(44),
            "{extra:?}"
        );
    }
}
