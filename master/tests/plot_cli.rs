//! `mrsim plot` and `mrsim run --report` from the command line: the files they write and the
//! one-line errors (exit 2) for bad input. The report in a browser: tests/interop/test_report.py.

use std::process::Command;

#[path = "load_util.rs"]
mod util;
use util::{error_line, mrsim};

const CSV: &str =
    "time,a.x,a.on,\"b.R[1,2]\",b.label\n0,0,0,1,start\n0.5,0.25,1,0.5,\"x, y\"\n1,1,1,0,end\n";

#[test]
fn plot_writes_html_and_png_from_a_results_csv() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("r.csv"), CSV).unwrap();
    let o = mrsim(&["plot", "r.csv", "--out", "p.html"], dir.path());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(dir.path().join("p.html")).unwrap();
    // Three curves (the String column is not one), one panel per component (CSV has no units).
    assert_eq!(html.matches("\"values\":").count(), 3);
    assert!(html.contains("{\"title\":\"a\"") && html.contains("{\"title\":\"b\""));
    assert!(html.contains("b.R[1,2]"));
    let o = mrsim(
        &["plot", "r.csv", "--signals", "a.*", "--out", "p.html"],
        dir.path(),
    );
    assert!(o.status.success());
    let html = std::fs::read_to_string(dir.path().join("p.html")).unwrap();
    assert_eq!(html.matches("\"values\":").count(), 2);
    // PNG needs a font; without one the error says so (exit 1), never a panic.
    let o = mrsim(&["plot", "r.csv", "--out", "p.png"], dir.path());
    if o.status.success() {
        let png = std::fs::read(dir.path().join("p.png")).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    } else {
        assert_eq!(o.status.code(), Some(1));
        assert!(error_line(&o).contains("font"), "{}", error_line(&o));
    }
}

#[test]
fn plot_bad_input_is_one_error_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("r.csv"), CSV).unwrap();
    std::fs::write(dir.path().join("r.txt"), CSV).unwrap();
    std::fs::write(dir.path().join("csv.parquet"), CSV).unwrap();
    std::fs::write(dir.path().join("bad.csv"), "time,a\n0,1\nzero,2\n").unwrap();
    std::fs::write(dir.path().join("notime.csv"), "t,a\n0,1\n").unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["plot", "r.txt", "--out", "p.html"],
            "`r.txt`: not a results file mrsim reads (.csv, .parquet): the extension must be .csv or .parquet",
        ),
        (
            &["plot", "csv.parquet", "--out", "p.html"],
            "`csv.parquet`: not a results file mrsim reads (.csv, .parquet): ",
        ),
        (
            &["plot", "r.csv", "--out", "p.svg"],
            "--out `p.svg`: the plot is a .png or an .html file",
        ),
        (
            &["plot", "r.csv", "--signals", "c.*", "--out", "p.html"],
            "`r.csv`: no signal matches `c.*`",
        ),
        (
            &["plot", "bad.csv", "--out", "p.html"],
            "`bad.csv` line 3: time `zero` is not a number",
        ),
        (
            &["plot", "notime.csv", "--out", "p.html"],
            "its first column is not `time`",
        ),
        (
            &["plot", "missing.csv", "--out", "p.html"],
            "`missing.csv`: ",
        ),
        (
            &["plot", "r.csv", "--out", "r.csv"],
            "--out `r.csv`: the plot is a .png or an .html file",
        ),
    ];
    for (args, expected) in cases {
        let o = mrsim(args, dir.path());
        assert_eq!(
            o.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let line = error_line(&o);
        assert!(line.contains(expected), "{args:?}: {line}");
    }
    assert!(
        !dir.path().join("p.html").exists(),
        "nothing written on bad input"
    );
}

#[test]
fn run_report_needs_an_html_name() {
    let dir = tempfile::tempdir().unwrap();
    let o = mrsim(&["run", "nothing.ssd", "--report", "r.txt"], dir.path());
    assert_eq!(o.status.code(), Some(2));
    let line = error_line(&o);
    // Checked before the system is even read.
    assert!(
        line.ends_with("--report `r.txt`: the report is HTML: name it .html"),
        "{line}"
    );
}

/// `--out` a FIFO (as `/dev/null` or a pipe): written in place; no temporary file is renamed
/// onto it (as root that would replace a device node with a regular file).
#[test]
fn run_writes_a_fifo_out_in_place() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("rows.csv");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("skipped: mkfifo is not available here");
        return;
    }
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    let fmu = fmu_packaging::testing::fmu("first_order");
    let o = mrsim(
        &[
            "run",
            fmu.to_str().unwrap(),
            "--stop",
            "1",
            "--out",
            fifo.to_str().unwrap(),
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = reader.join().unwrap();
    assert!(text.starts_with("time,"), "{text}");
    assert_eq!(
        text.lines().count(),
        502,
        "a row per interval (1/500 s) plus the stop"
    );
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::metadata(&fifo).unwrap().file_type().is_fifo(),
        "still a FIFO"
    );
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        [std::ffi::OsString::from("rows.csv")],
        "no temporary or .partial file"
    );
}
