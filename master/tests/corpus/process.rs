//! Process-level corpus cases (docs/reliability.md, "Disk budget" and "Signals, exits and
//! hangs"): the disk budget over an .ssp and its FMUs, signals during a long run, FMUs that call
//! exit(), fork or read stdin, and FMI calls that hang. Same checks as the table in corpus.rs
//! (exit code, one error line with the expected words, CSV complete up to the failure, an empty
//! TMPDIR), plus no `__unit-host` process left behind. Each run has its own TMPDIR.

use super::*;

use std::process::Child;

/// Bound on one run of these cases (a hang case that ends later has not timed out).
const CASE_LIMIT: Duration = Duration::from_secs(60);

/// What a case expects of the run.
struct Expect<'a> {
    code: i32,
    words: &'a [&'a str],
    /// The run started: the CSV must be complete up to this.
    csv: Option<Until>,
}

/// `root/dNAME` and `root/tNAME` (case folder and its TMPDIR), created.
fn folders(root: &Path, name: &str) -> (PathBuf, PathBuf) {
    let (dir, tmp) = (root.join(format!("d{name}")), root.join(format!("t{name}")));
    std::fs::create_dir_all(&dir).expect("case dir");
    std::fs::create_dir_all(&tmp).expect("tmp dir");
    (dir, tmp)
}

/// Starts mrsim in `dir` with TMPDIR = `tmp`, `env` and stdin `stdin`.
fn launch(args: &[String], dir: &Path, tmp: &Path, env: &[(&str, String)], stdin: Stdio) -> Child {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_mrsim"));
    cmd.args(args)
        .current_dir(dir)
        .env("TMPDIR", tmp)
        .stdin(stdin)
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(dir.join("stderr.txt")).expect("stderr file"));
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.spawn().expect("start mrsim")
}

/// Waits for `child` at most CASE_LIMIT (then kills it: a hang).
fn wait(mut child: Child, dir: &Path) -> Result<Outcome, String> {
    use std::os::unix::process::ExitStatusExt;
    let t0 = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        if t0.elapsed() > CASE_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("hang: still running after {CASE_LIMIT:?}"));
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    Ok(Outcome {
        code: status.code(),
        signal: status.signal(),
        stderr: std::fs::read_to_string(dir.join("stderr.txt")).unwrap_or_default(),
        wall: t0.elapsed(),
        // Not watched here: these cases bound time only (CASE_LIMIT).
        peak_kb: 0,
    })
}

/// Processes whose command line mentions `tmp` (hosts of `--isolate` get their folder there).
fn processes_under(tmp: &Path) -> Vec<String> {
    let needle = tmp.to_string_lossy().into_owned();
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").into_iter().flatten().flatten() {
        let cmdline = std::fs::read(e.path().join("cmdline")).unwrap_or_default();
        let text = String::from_utf8_lossy(&cmdline).replace('\0', " ");
        if text.contains(&needle) {
            out.push(format!("{}: {text}", e.file_name().to_string_lossy()));
        }
    }
    out
}

/// `<out>.partial`.
fn partial_of(csv: &Path) -> std::path::PathBuf {
    let mut p = csv.as_os_str().to_owned();
    p.push(".partial");
    p.into()
}

/// The results a running mrsim is writing: `--out` is staged as `.<name>.mrsim-<pid>.tmp` beside
/// it until the run ends.
fn staged_rows(csv: &Path) -> usize {
    let name = csv.file_name().expect("name").to_string_lossy();
    let prefix = format!(".{name}.mrsim-");
    std::fs::read_dir(csv.parent().expect("folder"))
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .map(|e| std::fs::read_to_string(e.path()).map_or(0, |t| t.lines().count()))
        .max()
        .unwrap_or(0)
}

/// The corpus checks on one outcome; the problems found.
fn problems(o: &Outcome, expect: &Expect<'_>, csv: &Path, tmp: &Path) -> Vec<String> {
    let mut p = exit_problems(o, expect.code, expect.words);
    // A failed or interrupted run keeps its rows as `<out>.partial` (docs/reliability.md).
    let partial = partial_of(csv);
    match expect.csv {
        Some(until) => {
            if let Err(e) = check_csv(&partial, until) {
                p.push(e);
            }
        }
        None if csv.exists() || partial.exists() => {
            p.push("a CSV was written although the run never started".into())
        }
        None => {}
    }
    let left: Vec<String> = std::fs::read_dir(tmp)
        .expect("tmp")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect();
    if !left.is_empty() {
        p.push(format!("left behind in TMPDIR: {left:?}"));
    }
    let hosts = processes_under(tmp);
    if !hosts.is_empty() {
        p.push(format!("processes left running: {hosts:?}"));
    }
    p
}

/// Runs `args` (+ `--out out.csv`) with `env` and checks `expect`; the problems, prefixed.
fn case(
    root: &Path,
    name: &str,
    mut args: Vec<String>,
    env: &[(&str, String)],
    expect: &Expect<'_>,
) -> Vec<String> {
    let (dir, tmp) = folders(root, name);
    let csv = dir.join("out.csv");
    args.extend(["--out".into(), s(&csv)]);
    eprintln!("case {name}");
    match wait(launch(&args, &dir, &tmp, env, Stdio::null()), &dir) {
        Ok(o) => problems(&o, expect, &csv, &tmp)
            .into_iter()
            .map(|p| format!("{name}: {p}\n    stderr: {}", o.stderr.trim_end()))
            .collect(),
        Err(e) => vec![format!("{name}: {e}")],
    }
}

/// The C FMU compiled in `mode` as `dir/system.ssd` (component `c`, 1/100 s), or None without a
/// C compiler; the case then is skipped.
fn c_case(dir: &Path, mode: &str) -> Option<Vec<String>> {
    match c_system(dir, mode) {
        Ok(a) => Some(a),
        Err(Need::Skip(why)) => {
            eprintln!("skip {mode}: {why}");
            None
        }
        Err(Need::Fail(why)) => panic!("{why}"),
    }
}

fn assert_none(problems: Vec<String>) {
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// The C FMU of `mode` with an extra resource of `payload` zero bytes (compresses to ~0.1 %).
fn padded_c_fmu(dir: &Path, file: &str, mode: &str, payload: usize) -> Option<PathBuf> {
    let bins = c_binaries().as_ref()?;
    let so = std::fs::read(&bins.iter().find(|(m, _)| *m == mode).expect("mode").1).expect("so");
    let zeros = vec![0u8; payload];
    let p = dir.join(file);
    write_zip(
        &p,
        &[
            ("modelDescription.xml", Entry::File(c_md("").as_bytes())),
            ("binaries/linux64/cfmu.so", Entry::File(&so)),
            ("resources/padding.bin", Entry::File(&zeros)),
        ],
    );
    Some(p)
}

/// Class 3: six FMUs, each inflating to just under the per-archive limit (3.9 MiB of 4 MiB),
/// packed in one small .ssp. With a disk budget of 10 MiB the third FMU is refused before it is
/// written out; with 64 MiB the same archive runs. `--isolate` loads every instance from the one
/// extraction of its FMU file: 12 instances fit a budget of 5 MiB.
#[test]
fn disk_budget_bounds_a_run() {
    let root = tempfile::tempdir().expect("root");
    let (src, _) = folders(root.path(), "src");
    let payload = 4 * 1024 * 1024 - 100 * 1024;
    let mut fmus = Vec::new();
    for i in 0..6 {
        let Some(p) = padded_c_fmu(&src, &format!("c{i}.fmu"), "PLAIN", payload) else {
            eprintln!("skip: no C compiler");
            return;
        };
        fmus.push((
            format!("resources/c{i}.fmu"),
            std::fs::read(p).expect("fmu"),
        ));
    }
    let names: Vec<String> = (0..6).map(|i| format!("c{i}")).collect();
    let r = rate("1/100");
    let comps: Vec<(&str, &str, &str)> = names
        .iter()
        .zip(&fmus)
        .map(|(n, (f, _))| (n.as_str(), f.as_str(), r.as_str()))
        .collect();
    let text = ssd(&comps, &[], "");
    let mut entries: Vec<(&str, Entry<'_>)> =
        vec![("SystemStructure.ssd", Entry::File(text.as_bytes()))];
    entries.extend(fmus.iter().map(|(f, b)| (f.as_str(), Entry::File(b))));
    let ssp = src.join("big.ssp");
    write_zip(&ssp, &entries);
    let size = std::fs::metadata(&ssp).expect("ssp").len();
    eprintln!("big.ssp: {size} bytes, 6 FMUs of {payload} bytes uncompressed padding each");
    assert!(size < 1024 * 1024, "the test archive should be small");

    let limit = |budget: &str| {
        vec![
            ("MRSIM_ARCHIVE_LIMIT", "4M".to_string()),
            ("MRSIM_DISK_BUDGET", budget.to_string()),
        ]
    };
    let mut p = case(
        root.path(),
        "budget",
        run_args(&ssp),
        &limit("10M"),
        &Expect {
            code: 2,
            // The nested FMU is named by its extraction path (issue 18 item 11, load.rs).
            words: &[
                "c2.fmu",
                "disk budget of 10485760 bytes",
                "MRSIM_DISK_BUDGET",
            ],
            csv: None,
        },
    );
    // The refusal is the budget's: raised, the same archive runs.
    let mut ok = run_args(&ssp);
    ok.extend(["--stop".into(), "0.1".into()]);
    let (dir, tmp) = folders(root.path(), "raised");
    let o = wait(launch(&ok, &dir, &tmp, &limit("64M"), Stdio::null()), &dir).expect("runs");
    if o.code != Some(0) {
        p.push(format!("raised budget: exit {:?}: {}", o.code, o.stderr));
    }

    // --isolate: 12 instances of one FMU file, one extraction (3.9 MiB) within 5 MiB.
    let (dir, _) = folders(root.path(), "shared-src");
    padded_c_fmu(&dir, "c.fmu", "PLAIN", payload).expect("fmu");
    let names: Vec<String> = (0..12).map(|i| format!("c{i}")).collect();
    let comps: Vec<(&str, &str, &str)> = names
        .iter()
        .map(|n| (n.as_str(), "c.fmu", r.as_str()))
        .collect();
    let sys = write(&dir, "system.ssd", &ssd(&comps, &[], ""));
    for extra in [None, Some("--isolate")] {
        let mut a = run_args(&sys);
        a.extend(["--stop".into(), "0.5".into()]);
        a.extend(extra.map(String::from));
        let (d, t) = folders(root.path(), &format!("shared{}", extra.is_some()));
        let csv = d.join("out.csv");
        a.extend(["--out".into(), s(&csv)]);
        let o = wait(launch(&a, &d, &t, &limit("5M"), Stdio::null()), &d).expect("runs");
        if o.code != Some(0) {
            p.push(format!(
                "12 instances {extra:?}: exit {:?}: {}",
                o.code, o.stderr
            ));
        } else if let Err(e) = check_csv(&csv, Until::Through(0.5)) {
            p.push(format!("12 instances {extra:?}: {e}"));
        }
        if std::fs::read_dir(&t).expect("tmp").count() != 0 {
            p.push(format!("12 instances {extra:?}: TMPDIR not empty"));
        }
    }
    assert_none(p);
}

/// Class 4: SIGINT, SIGTERM and SIGHUP after the first rows of a long run (1e6 s at 1/100 s),
/// with and without `--isolate`: exit 128 + signal, one line, a CSV of a header and complete
/// rows only, an empty TMPDIR and no host left.
#[test]
fn signals_stop_at_a_complete_row() {
    let root = tempfile::tempdir().expect("root");
    let mut p = Vec::new();
    for (sig, name) in [
        (libc::SIGINT, "SIGINT"),
        (libc::SIGTERM, "SIGTERM"),
        (libc::SIGHUP, "SIGHUP"),
    ] {
        for isolate in [false, true] {
            let label = format!("{name}{}", if isolate { "-isolate" } else { "" });
            let (dir, tmp) = folders(root.path(), &label);
            let Some(mut args) = c_case(&dir, "PLAIN") else {
                return;
            };
            let csv = dir.join("out.csv");
            // 1e8 rows: past the default --max-rows, which a run this long must raise.
            args.extend(
                ["--stop", "1000000", "--max-rows", "1000000000", "--out"].map(String::from),
            );
            args.push(s(&csv));
            if isolate {
                args.push("--isolate".into());
            }
            let child = launch(&args, &dir, &tmp, &[], Stdio::null());
            // The first rows reach the file once the recorder's buffer fills.
            let t0 = Instant::now();
            while staged_rows(&csv) < 2 {
                assert!(t0.elapsed() < CASE_LIMIT, "{label}: no rows appeared");
                std::thread::sleep(Duration::from_millis(10));
            }
            let pid = i32::try_from(child.id()).expect("pid");
            // SAFETY: a signal to our own child.
            assert_eq!(unsafe { libc::kill(pid, sig) }, 0);
            let expect = Expect {
                code: 128 + sig,
                words: &["system.ssd", "interrupted by", name, "out.csv"],
                csv: Some(Until::Before(f64::INFINITY)),
            };
            match wait(child, &dir) {
                Ok(o) => p.extend(
                    problems(&o, &expect, &csv, &tmp)
                        .into_iter()
                        .map(|e| format!("{label}: {e}\n    stderr: {}", o.stderr.trim_end())),
                ),
                Err(e) => p.push(format!("{label}: {e}")),
            }
        }
    }
    assert_none(p);
}

/// Class 5: an FMU calling exit(0) or exit(3) in fmi2DoStep at t = 0.3 s. In-process the exit
/// hook reports it (exit 1, component and call named, CSV flushed through 0.3 s, folders
/// removed); under `--isolate` the host's exit during the call is the error.
#[test]
fn fmu_exit_is_a_failure() {
    let root = tempfile::tempdir().expect("root");
    let mut p = Vec::new();
    for (mode, status) in [("EXIT0", "status 0"), ("EXIT3", "status 3")] {
        let (dir, _) = folders(root.path(), &format!("{mode}-src"));
        let Some(args) = c_case(&dir, mode) else {
            return;
        };
        p.extend(case(
            root.path(),
            mode,
            args.clone(),
            &[],
            &Expect {
                code: 1,
                words: &[
                    "system.ssd",
                    "component `c`",
                    "fmi2DoStep",
                    "t = 0.3 s",
                    "exit()",
                ],
                csv: Some(Until::Through(0.3)),
            },
        ));
        let mut iso = args;
        iso.push("--isolate".into());
        p.extend(case(
            root.path(),
            &format!("{mode}-isolate"),
            iso,
            &[],
            &Expect {
                code: 1,
                words: &[
                    "component `c`",
                    "fmi2DoStep",
                    "t = 0.3 s",
                    status,
                    "during the call",
                ],
                csv: Some(Until::Through(0.3)),
            },
        ));
    }
    assert_none(p);
}

/// Class 6: the protocol has descriptors of its own. A host whose FMU forks a grandchild (which
/// keeps every inherited descriptor open for a minute) and then dies is reported while that
/// grandchild still lives; an FMU that reads stdin, run by an mrsim whose stdin is a pipe that
/// never delivers, does not block the protocol (the host's stdin is /dev/null).
#[test]
fn isolate_protocol_survives_forks_and_stdin() {
    let root = tempfile::tempdir().expect("root");
    let mut p = Vec::new();
    let (dir, tmp) = folders(root.path(), "fork");
    let Some(mut args) = c_case(&dir, "FORK_DIE") else {
        return;
    };
    let csv = dir.join("out.csv");
    args.extend(["--isolate".into(), "--out".into(), s(&csv)]);
    let pidfile = dir.join("grandchild.pid");
    let env = [("MRSIM_TEST_PIDFILE", s(&pidfile))];
    let o = wait(launch(&args, &dir, &tmp, &env, Stdio::null()), &dir).expect("runs");
    let grandchild: i32 = std::fs::read_to_string(&pidfile)
        .expect("the FMU wrote its grandchild's pid")
        .trim()
        .parse()
        .expect("pid");
    // SAFETY: signal 0 only asks whether the process exists.
    let alive = unsafe { libc::kill(grandchild, 0) } == 0;
    // SAFETY: the grandchild is the test FMU's sleeping fork.
    unsafe { libc::kill(grandchild, libc::SIGKILL) };
    // It is gone once its /proc entry has no command line (killed, maybe not yet reaped).
    let t0 = Instant::now();
    while std::fs::read(format!("/proc/{grandchild}/cmdline")).is_ok_and(|c| !c.is_empty())
        && t0.elapsed() < CASE_LIMIT
    {
        std::thread::sleep(Duration::from_millis(10));
    }
    if !alive {
        p.push("mrsim returned only after the grandchild holding the pipe had exited".into());
    }
    let expect = Expect {
        code: 1,
        words: &[
            "component `c`",
            "fmi2DoStep",
            "exited with status 5",
            "during the call",
        ],
        csv: Some(Until::Through(0.3)),
    };
    p.extend(
        problems(&o, &expect, &csv, &tmp)
            .into_iter()
            .map(|e| format!("fork: {e}\n    stderr: {}", o.stderr.trim_end())),
    );

    // stdin: mrsim's is a pipe the test holds open and never writes.
    let (dir, tmp) = folders(root.path(), "stdin");
    let Some(mut args) = c_case(&dir, "READ_STDIN") else {
        return;
    };
    let csv = dir.join("out.csv");
    args.extend(["--isolate".into(), "--out".into(), s(&csv)]);
    let mut child = {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_mrsim"));
        cmd.args(&args)
            .current_dir(&dir)
            .env("TMPDIR", &tmp)
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(dir.join("stderr.txt")).expect("stderr"));
        cmd.spawn().expect("start")
    };
    let held = child.stdin.take();
    let o = wait(child, &dir).expect("runs");
    drop(held);
    if o.code != Some(0) {
        p.push(format!("stdin: exit {:?}: {}", o.code, o.stderr));
    } else if let Err(e) = check_csv(&csv, Until::Through(1.0)) {
        p.push(format!("stdin: {e}"));
    }
    if std::fs::read_dir(&tmp).expect("tmp").count() != 0 {
        p.push("stdin: TMPDIR not empty".into());
    }
    assert_none(p);
}

/// Class 7: fmi2DoStep (at 0.3 s), fmi2Instantiate and fmi2Terminate that never return, with
/// `--call-timeout 1`, in-process and under `--isolate`. Each run must end (CASE_LIMIT bounds
/// it), name the component, the function and the timeout; the CSV is complete through the
/// failing step's instant, and through the stop when fmi2Terminate hangs (flushed before it).
#[test]
fn hanging_calls_time_out() {
    let root = tempfile::tempdir().expect("root");
    let mut p = Vec::new();
    let cases: [(&str, i32, &[&str], Option<Until>); 3] = [
        (
            "HANG_DOSTEP",
            1,
            &["component `c`", "fmi2DoStep", "t = 0.3 s", "1 s"],
            Some(Until::Through(0.3)),
        ),
        (
            "HANG_INSTANTIATE",
            2,
            &["component `c`", "fmi2Instantiate", "1 s"],
            None,
        ),
        (
            "HANG_TERMINATE",
            1,
            &["component `c`", "fmi2Terminate", "1 s"],
            Some(Until::Through(0.5)),
        ),
    ];
    for (mode, code, words, csv) in cases {
        let (dir, _) = folders(root.path(), &format!("{mode}-src"));
        let Some(mut args) = c_case(&dir, mode) else {
            return;
        };
        args.extend(["--stop", "0.5", "--call-timeout", "1"].map(String::from));
        for isolate in [false, true] {
            let mut a = args.clone();
            let mut words = words.to_vec();
            if isolate {
                a.push("--isolate".into());
                words.push("no reply within 1 s");
            } else {
                words.push("no return within 1 s");
            }
            p.extend(case(
                root.path(),
                &format!("{mode}{}", if isolate { "-isolate" } else { "" }),
                a,
                &[],
                &Expect {
                    code,
                    words: &words,
                    csv,
                },
            ));
        }
    }
    assert_none(p);
}

/// Class 4 with a call that never returns: SIGTERM once fmi2DoStep hangs at 0.3 s (no
/// `--call-timeout`). The runner never reaches its safe point; in-process the watchdog flushes
/// and exits 143 after 2 s, under `--isolate` the host is killed after 2 s and the run stops.
/// Both: one line naming the signal, rows through 0.3 s, TMPDIR empty, no host left.
#[test]
fn signal_during_a_hanging_call() {
    let root = tempfile::tempdir().expect("root");
    let mut p = Vec::new();
    for isolate in [false, true] {
        let label = format!("hang-term{}", if isolate { "-isolate" } else { "" });
        let (dir, tmp) = folders(root.path(), &label);
        let Some(mut args) = c_case(&dir, "HANG_DOSTEP") else {
            return;
        };
        let csv = dir.join("out.csv");
        args.extend(["--out".into(), s(&csv)]);
        if isolate {
            args.push("--isolate".into());
        }
        let marker = dir.join("hanging");
        let env = [("MRSIM_TEST_MARKER", s(&marker))];
        let child = launch(&args, &dir, &tmp, &env, Stdio::null());
        let t0 = Instant::now();
        while !marker.exists() {
            assert!(t0.elapsed() < CASE_LIMIT, "{label}: the FMU never hung");
            std::thread::sleep(Duration::from_millis(10));
        }
        let pid = i32::try_from(child.id()).expect("pid");
        // SAFETY: a signal to our own child.
        assert_eq!(unsafe { libc::kill(pid, libc::SIGTERM) }, 0);
        let expect = Expect {
            code: 143,
            words: &["system.ssd", "interrupted by SIGTERM", "out.csv"],
            csv: Some(Until::Through(0.3)),
        };
        match wait(child, &dir) {
            Ok(o) => p.extend(
                problems(&o, &expect, &csv, &tmp)
                    .into_iter()
                    .map(|e| format!("{label}: {e}\n    stderr: {}", o.stderr.trim_end())),
            ),
            Err(e) => p.push(format!("{label}: {e}")),
        }
    }
    assert_none(p);
}
