//! The bad-input corpus (docs/reliability.md): every case is generated here into a fresh
//! folder (FMU zips, C test FMUs compiled with `cc`, .ssd files; no blobs in the repo) and run
//! through the built `mrsim` binary with a timeout and its own TMPDIR. Each case checks:
//! the exit code (1 simulation failed, 2 bad input), exactly one `mrsim: error:` line holding
//! the expected words, no "panicked" on stderr, the CSV (when the run started) complete up
//! to the failure time, and an empty TMPDIR afterwards (no extraction folder left behind).
//!
//! Also: seeded random mutations of a valid .ssd and modelDescription.xml fed to the parsers
//! (no panic, errors are fine), the in-process twin of the cargo-fuzz targets in master/fuzz.

#[path = "load_util.rs"]
mod util;

#[path = "corpus/bomb.rs"]
mod bomb;

#[path = "corpus/hostile.rs"]
mod hostile;
#[path = "corpus/process.rs"]
mod process;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use util::{Entry, md, rate, ssd, var, write_zip};

/// A case that does not end within this is a hang.
const TIMEOUT: Duration = Duration::from_secs(120);

/// The C test FMU; its misbehaviour is picked with `-DMODE_...`.
const C_SOURCE: &str = concat!(include_str!("c/fmi2_min.h"), include_str!("corpus/cfmu.c"));

/// Modes compiled once per test process: (mode, path of the .so); None without a C compiler.
fn c_binaries() -> &'static Option<Vec<(&'static str, PathBuf)>> {
    static BINS: OnceLock<Option<Vec<(&'static str, PathBuf)>>> = OnceLock::new();
    BINS.get_or_init(|| {
        // Under target/ (CARGO_TARGET_TMPDIR), not /tmp: a static is never dropped, so this
        // folder cannot be removed at exit; it is reused (overwritten) by the next run.
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mrsim-corpus-cc");
        std::fs::create_dir_all(&dir).expect("cc dir");
        let src = dir.join("cfmu.c");
        std::fs::write(&src, C_SOURCE).expect("write c");
        let modes = [
            "PLAIN",
            "NULL_INSTANCE",
            "NO_DOSTEP",
            "DISCARD",
            "DISCARD_STATUS_ERROR",
            "ERROR",
            "FATAL",
            "NAN",
            "SEGV",
            // docs/reliability.md, "Signals, exits and hangs" (corpus/process.rs).
            "EXIT0",
            "EXIT3",
            "HANG_DOSTEP",
            "HANG_INSTANTIATE",
            "HANG_TERMINATE",
            "FORK_DIE",
            "READ_STDIN",
        ];
        let mut out = Vec::new();
        for mode in modes {
            let so = dir.join(format!("cfmu_{mode}.so"));
            let status = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
                .args(["-shared", "-fPIC", "-O0", "-o"])
                .arg(&so)
                .arg(&src)
                .arg(format!("-DMODE_{mode}"))
                .arg("-lm")
                .status();
            match status {
                Ok(s) if s.success() => out.push((mode, so)),
                other => {
                    eprintln!("C test FMUs skipped: no working C compiler ({other:?})");
                    return None;
                }
            }
        }
        Some(out)
    })
}

/// Why a case could not be set up.
enum Need {
    /// Not available here (no C compiler): the case is skipped with a note.
    Skip(String),
    /// A prerequisite the developer must build: the case fails with this message.
    Fail(String),
}

type Setup = Result<Vec<String>, Need>;

/// The C FMU's variables: u (Real input), n (Integer input), y (Real output), m (Integer output).
fn c_md(dependencies_of_y: &str) -> String {
    md(
        "cfmu",
        r#"canHandleVariableCommunicationStepSize="true""#,
        "",
        &[
            var("u", 0, "input", "Real"),
            var("n", 1, "input", "Integer"),
            var("y", 2, "output", "Real"),
            var("m", 3, "output", "Integer"),
        ],
        &format!(
            r#"<Unknown index="3" dependencies="{dependencies_of_y}"/><Unknown index="4" dependencies=""/>"#
        ),
    )
}

/// `dir/file`: the C FMU compiled in `mode` with model description `xml`.
fn c_fmu(dir: &Path, file: &str, mode: &str, xml: &str) -> Result<PathBuf, Need> {
    let Some(bins) = c_binaries() else {
        return Err(Need::Skip("no C compiler".into()));
    };
    let so = &bins.iter().find(|(m, _)| *m == mode).expect("mode").1;
    let bin = std::fs::read(so).expect("read so");
    let p = dir.join(file);
    write_zip(
        &p,
        &[
            ("modelDescription.xml", Entry::File(xml.as_bytes())),
            ("binaries/linux64/cfmu.so", Entry::File(&bin)),
        ],
    );
    Ok(p)
}

/// `dir/system.ssd` with one C FMU component `c` at 1/100 s, compiled in `mode`.
fn c_system(dir: &Path, mode: &str) -> Setup {
    c_fmu(dir, "c.fmu", mode, &c_md(""))?;
    let text = ssd(&[("c", "c.fmu", &rate("1/100"))], &[], "");
    Ok(run_args(&write(dir, "system.ssd", &text)))
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

fn run_args(file: &Path) -> Vec<String> {
    vec!["run".into(), s(file)]
}

/// NAME.fmu, packaged when missing or stale (fmu_packaging::testing), or a failure saying
/// why not.
fn built_fmu(name: &str) -> Result<PathBuf, Need> {
    fmu_packaging::testing::try_fmu(name).map_err(Need::Fail)
}

/// A copy of first_order.fmu as `dir/fo.fmu`.
fn first_order(dir: &Path) -> Result<PathBuf, Need> {
    let p = dir.join("fo.fmu");
    std::fs::copy(built_fmu("first_order")?, &p).expect("copy");
    Ok(p)
}

/// `dir/system.ssd` of two first_order components a, b at 1/100 s and these connections.
fn fo_system(dir: &Path, connections: &[(&str, &str, &str, &str)]) -> Setup {
    first_order(dir)?;
    let r = rate("1/100");
    let text = ssd(&[("a", "fo.fmu", &r), ("b", "fo.fmu", &r)], connections, "");
    Ok(run_args(&write(dir, "system.ssd", &text)))
}

/// An FMU of this model description and an empty binary (the XML is refused before loading).
fn xml_fmu(dir: &Path, xml: &str) -> Setup {
    let p = util::fake_fmu(dir, "bad.fmu", "bad", xml);
    Ok(run_args(&p))
}

/// The usual variables of the XML cases, with `line` in place of the output.
fn md_with(line: &str, outputs: &str) -> String {
    md(
        "bad",
        r#"canHandleVariableCommunicationStepSize="true""#,
        "",
        &[var("u", 0, "input", "Real"), line.to_string()],
        outputs,
    )
}

/// first_order.fmu repacked with `edit` applied to its modelDescription.xml.
fn repacked_first_order(dir: &Path, edit: impl Fn(&str) -> String) -> Result<PathBuf, Need> {
    use std::io::Read;
    let src = built_fmu("first_order")?;
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&src).expect("open")).expect("zip");
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for i in 0..zip.len() {
        let mut e = zip.by_index(i).expect("entry");
        if e.is_dir() {
            continue;
        }
        let mut bytes = Vec::new();
        e.read_to_end(&mut bytes).expect("read entry");
        if e.name() == "modelDescription.xml" {
            bytes = edit(&String::from_utf8(bytes).expect("utf8")).into_bytes();
        }
        files.push((e.name().to_string(), bytes));
    }
    let p = dir.join("edited.fmu");
    let entries: Vec<(&str, Entry<'_>)> = files
        .iter()
        .map(|(n, b)| (n.as_str(), Entry::File(b)))
        .collect();
    write_zip(&p, &entries);
    Ok(p)
}

/// One corpus case.
struct Case {
    name: &'static str,
    make: fn(&Path) -> Setup,
    /// Expected exit code.
    code: i32,
    /// Words the one `mrsim: error:` line must contain.
    words: &'static [&'static str],
    /// The run started and failed: the CSV must be complete and end where this says.
    fails_at: Option<Until>,
}

/// Where the CSV of a failed run ends.
#[derive(Clone, Copy)]
enum Until {
    /// Before this time (s): the failure was in the exchange at that instant (or at t = 0).
    Before(f64),
    /// At this time (s): the failure was in a step from that instant, whose row was complete.
    Through(f64),
}

fn cases() -> Vec<Case> {
    vec![
        // --- FMU archives ---
        Case {
            name: "zip entry escaping the folder",
            make: |d| {
                let p = d.join("escape.fmu");
                write_zip(
                    &p,
                    &[
                        ("modelDescription.xml", Entry::File(md_simple_bytes())),
                        ("resources/../../evil.txt", Entry::File(b"x")),
                    ],
                );
                Ok(run_args(&p))
            },
            code: 2,
            words: &["escape.fmu", "resources/../../evil.txt", "refused", ".."],
            fails_at: None,
        },
        Case {
            name: "zip entry with an absolute path",
            make: |d| {
                let p = d.join("absolute.fmu");
                write_zip(
                    &p,
                    &[
                        ("modelDescription.xml", Entry::File(md_simple_bytes())),
                        ("/tmp/evil.txt", Entry::File(b"x")),
                    ],
                );
                Ok(run_args(&p))
            },
            code: 2,
            words: &["absolute.fmu", "/tmp/evil.txt", "absolute path"],
            fails_at: None,
        },
        Case {
            name: "zip bomb: a 2 GB entry from 12 MB, size declared",
            make: |d| {
                let p = d.join("bomb.fmu");
                bomb::write_bomb(&p, "resources/zeros.bin", bomb::BOMB_BYTES as u32);
                Ok(run_args(&p))
            },
            code: 2,
            words: &["bomb.fmu", "resources/zeros.bin", "limit"],
            fails_at: None,
        },
        Case {
            name: "zip bomb: a 2 GB entry whose header says 1000 bytes",
            make: |d| {
                let p = d.join("liar.fmu");
                bomb::write_bomb(&p, "resources/zeros.bin", 1000);
                Ok(run_args(&p))
            },
            code: 2,
            words: &["liar.fmu", "resources/zeros.bin"],
            fails_at: None,
        },
        Case {
            name: "no binary for this platform",
            make: |d| {
                let p = d.join("windows.fmu");
                write_zip(
                    &p,
                    &[
                        ("modelDescription.xml", Entry::File(md_simple_bytes())),
                        ("binaries/win64/m.dll", Entry::File(b"MZ")),
                    ],
                );
                Ok(run_args(&p))
            },
            code: 2,
            words: &[
                "windows.fmu",
                "no binary for this platform",
                "binaries/win64",
            ],
            fails_at: None,
        },
        Case {
            name: "binary without fmi2DoStep",
            make: |d| {
                let p = c_fmu(d, "nostep.fmu", "NO_DOSTEP", &c_md(""))?;
                Ok(run_args(&p))
            },
            code: 2,
            words: &["cfmu.so", "fmi2DoStep", "missing"],
            fails_at: None,
        },
        Case {
            name: "wrong GUID (first_order refuses it in fmi2Instantiate)",
            make: |d| {
                let p = repacked_first_order(d, |xml| {
                    let at = xml.find("guid=\"{").expect("guid") + 7;
                    format!("{}0{}", &xml[..at], &xml[at + 1..])
                })?;
                Ok(run_args(&p))
            },
            code: 2,
            words: &[
                "edited.fmu",
                "component `first_order`",
                "fmi2Instantiate",
                "GUID",
            ],
            fails_at: None,
        },
        // --- modelDescription.xml ---
        Case {
            name: "modelDescription.xml not well-formed",
            make: |d| {
                xml_fmu(
                    d,
                    r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0"><CoSimulation"#,
                )
            },
            code: 2,
            words: &["bad.fmu", "modelDescription.xml", "malformed XML"],
            fails_at: None,
        },
        Case {
            name: "ScalarVariable without valueReference",
            make: |d| {
                xml_fmu(
                    d,
                    &md_with(
                        r#"<ScalarVariable name="y" causality="output"><Real/></ScalarVariable>"#,
                        "",
                    ),
                )
            },
            code: 2,
            words: &["bad.fmu", "modelDescription.xml", "`y`", "valueReference"],
            fails_at: None,
        },
        Case {
            name: "causality=\"bogus\"",
            make: |d| {
                xml_fmu(
                    d,
                    &md_with(
                        r#"<ScalarVariable name="y" valueReference="1" causality="bogus"><Real/></ScalarVariable>"#,
                        "",
                    ),
                )
            },
            code: 2,
            words: &["bad.fmu", "`y`", "causality", "bogus"],
            fails_at: None,
        },
        Case {
            name: "duplicate variable names",
            make: |d| xml_fmu(d, &md_with(&var("u", 1, "input", "Real"), "")),
            code: 2,
            words: &["bad.fmu", "`u`", "duplicate"],
            fails_at: None,
        },
        Case {
            name: "ModelStructure index out of range",
            make: |d| {
                xml_fmu(
                    d,
                    &md_with(
                        &var("y", 1, "output", "Real"),
                        r#"<Unknown index="99" dependencies=""/>"#,
                    ),
                )
            },
            code: 2,
            words: &["bad.fmu", "modelDescription.xml", "99"],
            fails_at: None,
        },
        // --- misbehaving C FMUs ---
        Case {
            name: "fmi2Instantiate returns NULL",
            make: |d| c_system(d, "NULL_INSTANCE"),
            code: 2,
            words: &[
                "c.fmu",
                "component `c`",
                "fmi2Instantiate",
                "no licence for c",
            ],
            fails_at: None,
        },
        Case {
            name: "fmi2DoStep returns fmi2Discard at t = 0.3 s",
            make: |d| c_system(d, "DISCARD"),
            code: 1,
            words: &[
                "system.ssd",
                "component `c`",
                "fmi2DoStep",
                "fmi2Discard",
                "t = 0.3 s",
                "does not export fmi2GetBooleanStatus, so mrsim takes it as not terminated",
            ],
            fails_at: Some(Until::Through(0.3)),
        },
        Case {
            name: "fmi2DoStep returns fmi2Discard, fmi2GetBooleanStatus fails",
            make: |d| c_system(d, "DISCARD_STATUS_ERROR"),
            code: 1,
            words: &[
                "component `c`",
                "fmi2DoStep returned fmi2Discard at t = 0.3 s",
                "fmi2GetBooleanStatus(fmi2Terminated) returned fmi2Error (status 3 unavailable), \
                 so mrsim takes the FMU as not terminated",
            ],
            fails_at: Some(Until::Through(0.3)),
        },
        Case {
            name: "fmi2DoStep returns fmi2Error at t = 0.3 s",
            make: |d| c_system(d, "ERROR"),
            code: 1,
            words: &[
                "system.ssd",
                "component `c`",
                "fmi2DoStep",
                "fmi2Error",
                "t = 0.3 s",
                "solver diverged",
            ],
            fails_at: Some(Until::Through(0.3)),
        },
        Case {
            name: "fmi2DoStep returns fmi2Fatal at t = 0.3 s",
            make: |d| c_system(d, "FATAL"),
            code: 1,
            words: &[
                "system.ssd",
                "component `c`",
                "fmi2DoStep",
                "fmi2Fatal",
                "t = 0.3 s",
                "memory corrupted",
            ],
            fails_at: Some(Until::Through(0.3)),
        },
        Case {
            name: "an output turns NaN at t = 0.3 s",
            make: |d| c_system(d, "NAN"),
            code: 1,
            words: &[
                "system.ssd",
                "component `c`",
                "`y`",
                "NaN",
                "fmi2GetReal",
                "t = 0.3 s",
            ],
            fails_at: Some(Until::Before(0.3)),
        },
        Case {
            name: "fmi2DoStep segfaults at t = 0.3 s, --isolate",
            make: |d| {
                let mut a = c_system(d, "SEGV")?;
                a.push("--isolate".into());
                Ok(a)
            },
            code: 1,
            words: &[
                "system.ssd",
                "component `c`",
                "fmi2DoStep",
                "signal 11",
                "SIGSEGV",
                "t = 0.3 s",
            ],
            fails_at: Some(Until::Through(0.3)),
        },
        Case {
            name: "first_order panics in step 30 (debug_panic_at_step)",
            make: |d| {
                let mut a = fo_system(d, &[("a", "y", "b", "u")])?;
                a.extend(["--param".into(), "a.debug_panic_at_step=30".into()]);
                Ok(a)
            },
            code: 1,
            words: &[
                "system.ssd",
                "component `a`",
                "fmi2DoStep",
                "fmi2Fatal",
                "panic",
                "t = 0.29 s",
            ],
            fails_at: Some(Until::Through(0.29)),
        },
        // --- .ssd ---
        Case {
            name: "connection to an unknown component",
            make: |d| fo_system(d, &[("a", "y", "ghost", "u")]),
            code: 2,
            words: &["system.ssd", "ssd:Connection", "unknown component `ghost`"],
            fails_at: None,
        },
        Case {
            name: "wrong connector name",
            make: |d| fo_system(d, &[("a", "yy", "b", "u")]),
            code: 2,
            words: &["system.ssd", "component `a`", "no variable `yy`"],
            fails_at: None,
        },
        Case {
            name: "input to input",
            make: |d| fo_system(d, &[("a", "u", "b", "u")]),
            code: 2,
            words: &[
                "system.ssd",
                "causality",
                "`a.u` is input",
                "`b.u` is input",
            ],
            fails_at: None,
        },
        Case {
            name: "Real output to Integer input",
            make: |d| {
                c_fmu(d, "c.fmu", "PLAIN", &c_md(""))?;
                let r = rate("1/100");
                let text = ssd(
                    &[("a", "c.fmu", &r), ("b", "c.fmu", &r)],
                    &[("a", "y", "b", "n")],
                    "",
                );
                Ok(run_args(&write(d, "system.ssd", &text)))
            },
            code: 2,
            words: &[
                "system.ssd",
                "type mismatch",
                "Real output to Integer input",
            ],
            fails_at: None,
        },
        Case {
            name: "cycle through direct feedthrough",
            make: |d| {
                c_fmu(d, "c.fmu", "PLAIN", &c_md("1"))?;
                let r = rate("1/100");
                let text = ssd(
                    &[("a", "c.fmu", &r), ("b", "c.fmu", &r)],
                    &[("a", "y", "b", "u"), ("b", "y", "a", "u")],
                    "",
                );
                Ok(run_args(&write(d, "system.ssd", &text)))
            },
            code: 2,
            words: &["system.ssd", "algebraic loop", "a.y", "b.y"],
            fails_at: None,
        },
        Case {
            name: "period 0",
            make: |d| {
                first_order(d)?;
                let text = ssd(&[("a", "fo.fmu", &rate("0"))], &[], "");
                Ok(run_args(&write(d, "system.ssd", &text)))
            },
            code: 2,
            words: &["system.ssd", "`a`", "period"],
            fails_at: None,
        },
        Case {
            name: "stop before start",
            make: |d| {
                first_order(d)?;
                let text = ssd(&[("a", "fo.fmu", &rate("1/100"))], &[], "").replace(
                    r#"startTime="0" stopTime="1""#,
                    r#"startTime="2" stopTime="1""#,
                );
                Ok(run_args(&write(d, "system.ssd", &text)))
            },
            code: 2,
            words: &["system.ssd", "stop time 1 s is before start time 2 s"],
            fails_at: None,
        },
        // --- parameters our FMUs refuse at initialisation ---
        Case {
            name: "first_order T_c = -1",
            make: |d| {
                let mut a = fo_system(d, &[("a", "y", "b", "u")])?;
                a.extend(["--param".into(), "a.T_c=-1".into()]);
                Ok(a)
            },
            code: 1,
            words: &["system.ssd", "component `a`", "T_c", "-1", "t = 0 s"],
            fails_at: Some(Until::Before(0.0)),
        },
        Case {
            name: "delta_robot m_p = -1",
            make: |d| {
                let p = d.join("delta.fmu");
                std::fs::copy(built_fmu("delta_robot")?, &p).expect("copy");
                let mut a = run_args(&p);
                a.extend([
                    "--stop".into(),
                    "0.1".into(),
                    "--param".into(),
                    "delta_robot.m_p=-1".into(),
                ]);
                Ok(a)
            },
            code: 1,
            words: &[
                "delta.fmu",
                "component `delta_robot`",
                "m_p",
                "-1",
                "t = 0 s",
            ],
            fails_at: Some(Until::Before(0.0)),
        },
        Case {
            name: "delta_robot b = 0",
            make: |d| {
                let p = d.join("delta.fmu");
                std::fs::copy(built_fmu("delta_robot")?, &p).expect("copy");
                let mut a = run_args(&p);
                a.extend([
                    "--stop".into(),
                    "0.1".into(),
                    "--param".into(),
                    "delta_robot.b=0".into(),
                ]);
                Ok(a)
            },
            code: 1,
            words: &[
                "delta.fmu",
                "component `delta_robot`",
                "parameter b = 0",
                "t = 0 s",
            ],
            fails_at: Some(Until::Before(0.0)),
        },
    ]
}

fn md_simple_bytes() -> &'static [u8] {
    static MD: OnceLock<String> = OnceLock::new();
    MD.get_or_init(|| util::md_simple("m")).as_bytes()
}

/// The checks every corpus case makes of how mrsim ended: the exit code, no panic, and one
/// `mrsim: error:` line holding every one of `words`.
fn exit_problems(o: &Outcome, code: i32, words: &[&str]) -> Vec<String> {
    let mut problems = Vec::new();
    if o.code != Some(code) {
        problems.push(format!(
            "exit code {:?} (signal {:?}), expected {code}",
            o.code, o.signal
        ));
    }
    if o.stderr.contains("panicked") {
        problems.push("stderr contains `panicked`".into());
    }
    let errors: Vec<&str> = o
        .stderr
        .lines()
        .filter(|l| l.starts_with("mrsim: error:"))
        .collect();
    match errors.as_slice() {
        [line] => {
            eprintln!("     {line}");
            for w in words {
                if !line.contains(w) {
                    problems.push(format!("`{w}` missing from the error line"));
                }
            }
        }
        _ => problems.push(format!("{} `mrsim: error:` lines", errors.len())),
    }
    problems
}

/// What one run of the binary gave.
struct Outcome {
    code: Option<i32>,
    signal: Option<i32>,
    stderr: String,
    /// Wall time of the run.
    wall: Duration,
    /// Peak resident set (VmHWM of /proc/PID/status, polled while it runs), kB.
    peak_kb: u64,
}

/// Time and memory an amplification case may take: generous limits that a regression (an
/// expansion, a quadratic loop, an unbounded read) would exceed by orders of magnitude.
#[derive(Clone, Copy)]
struct Bound {
    wall: Duration,
    rss_mb: u64,
}

/// VmHWM of a running process, kB (0 when unreadable: gone, or not Linux).
fn peak_rss_kb(pid: u32) -> u64 {
    std::fs::read_to_string(format!("/proc/{pid}/status"))
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        })
        .unwrap_or(0)
}

/// Runs mrsim in `dir` with TMPDIR = `tmp`, killing it after TIMEOUT.
fn run_mrsim(args: &[String], dir: &Path, tmp: &Path) -> Result<Outcome, String> {
    let err_path = dir.join("stderr.txt");
    let mut child = Command::new(env!("CARGO_BIN_EXE_mrsim"))
        .args(args)
        .current_dir(dir)
        .env("TMPDIR", tmp)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&err_path).expect("stderr file"))
        .spawn()
        .map_err(|e| format!("cannot start mrsim: {e}"))?;
    let t0 = Instant::now();
    let mut peak_kb = 0;
    let status = loop {
        peak_kb = peak_kb.max(peak_rss_kb(child.id()));
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        if t0.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("hang: still running after {TIMEOUT:?}"));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    use std::os::unix::process::ExitStatusExt;
    Ok(Outcome {
        code: status.code(),
        signal: status.signal(),
        stderr: std::fs::read_to_string(&err_path).unwrap_or_default(),
        wall: t0.elapsed(),
        peak_kb,
    })
}

/// The CSV is complete: a header, rows that end in a newline and have every column, numeric
/// times increasing and ending where `until` says.
fn check_csv(path: &Path, until: Until) -> Result<usize, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if !text.ends_with('\n') {
        return Err("the CSV does not end with a complete row".into());
    }
    let mut lines = text.lines();
    let header = lines.next().ok_or("the CSV has no header")?;
    let columns = header.split(',').count();
    if !header.starts_with("time,") && header != "time" {
        return Err(format!("bad header `{header}`"));
    }
    let mut last = f64::NEG_INFINITY;
    let mut rows = 0;
    for (i, line) in lines.enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != columns {
            return Err(format!("row {i} has {} of {columns} columns", fields.len()));
        }
        for f in &fields {
            f.parse::<f64>()
                .map_err(|_| format!("row {i}: `{f}` is not a number"))?;
        }
        let t: f64 = fields[0].parse().expect("checked");
        if t <= last {
            return Err(format!("row {i}: time {t} after {last}"));
        }
        last = t;
        rows += 1;
    }
    match until {
        Until::Before(t) if rows > 0 && last >= t - 1e-12 => Err(format!(
            "last row at t = {last} s, not before the failure at {t} s"
        )),
        Until::Through(t) if (last - t).abs() > 1e-12 => Err(format!(
            "last row at t = {last} s, not at {t} s, the instant whose step failed"
        )),
        _ => Ok(rows),
    }
}

/// Runs one case; Ok(None) when skipped. With a bound, the run's wall time and peak RSS
/// must stay under it.
fn check(
    case: &Case,
    root: &Path,
    n: usize,
    bound: Option<Bound>,
) -> Result<Option<String>, String> {
    let dir = root.join(format!("case{n}"));
    let tmp = root.join(format!("tmp{n}"));
    std::fs::create_dir_all(&dir).expect("case dir");
    std::fs::create_dir_all(&tmp).expect("tmp dir");
    let mut args = match (case.make)(&dir) {
        Ok(a) => a,
        Err(Need::Skip(why)) => return Ok(Some(why)),
        Err(Need::Fail(why)) => return Err(why),
    };
    let csv = dir.join("out.csv");
    // A failed run keeps its rows as `<out>.partial` (docs/reliability.md).
    let partial = dir.join("out.csv.partial");
    if args[0] == "run" && !args.iter().any(|a| a == "--out") {
        args.extend(["--out".into(), s(&csv)]);
    }
    let o = run_mrsim(&args, &dir, &tmp)?;
    let mut problems = Vec::new();
    if let Some(b) = bound {
        if o.wall > b.wall {
            problems.push(format!(
                "took {:?}, more than the bound {:?}",
                o.wall, b.wall
            ));
        }
        if o.peak_kb > b.rss_mb * 1024 {
            problems.push(format!(
                "peak RSS {} MB, more than the bound {} MB",
                o.peak_kb / 1024,
                b.rss_mb
            ));
        }
        eprintln!(
            "     measured: {:.2} s wall, {:.1} MB peak RSS",
            o.wall.as_secs_f64(),
            o.peak_kb as f64 / 1024.0
        );
    }
    problems.extend(exit_problems(&o, case.code, case.words));
    if let Some(t) = case.fails_at {
        if let Err(e) = check_csv(&partial, t) {
            problems.push(e);
        }
    } else if csv.exists() || partial.exists() {
        problems.push("a CSV was written although the run never started".into());
    }
    let stray: Vec<String> = std::fs::read_dir(&dir)
        .expect("case dir")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    if !stray.is_empty() {
        problems.push(format!("temporary results left: {stray:?}"));
    }
    let left: Vec<String> = std::fs::read_dir(&tmp)
        .expect("tmp")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect();
    if !left.is_empty() {
        problems.push(format!("left behind in TMPDIR: {left:?}"));
    }
    if problems.is_empty() {
        Ok(None)
    } else {
        Err(format!(
            "{}\n    stderr: {}",
            problems.join("; "),
            o.stderr.trim_end().replace('\n', "\n            ")
        ))
    }
}

#[test]
fn bad_input_corpus() {
    let root = tempfile::tempdir().expect("root");
    let only = std::env::var("CORPUS_CASE").ok();
    let mut failures = Vec::new();
    let all = cases()
        .into_iter()
        .map(|c| (c, None))
        .chain(hostile::cases());
    for (n, (case, bound)) in all.enumerate() {
        let case = &case;
        if only.as_deref().is_some_and(|o| !case.name.contains(o)) {
            continue;
        }
        let t0 = Instant::now();
        match check(case, root.path(), n, bound) {
            Ok(None) => eprintln!("ok   {} ({:.1} s)", case.name, t0.elapsed().as_secs_f64()),
            Ok(Some(why)) => eprintln!("skip {}: {why}", case.name),
            Err(e) => {
                eprintln!("FAIL {}: {e}", case.name);
                failures.push(format!("{}: {e}", case.name));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} corpus cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Without --isolate a segfaulting FMU takes mrsim down (the reason --isolate exists).
#[test]
fn segfault_without_isolate_kills_mrsim() {
    let root = tempfile::tempdir().expect("root");
    let (dir, tmp) = (root.path().join("d"), root.path().join("t"));
    std::fs::create_dir_all(&dir).expect("dir");
    std::fs::create_dir_all(&tmp).expect("tmp");
    let args = match c_system(&dir, "SEGV") {
        Ok(a) => a,
        Err(_) => return,
    };
    let o = run_mrsim(&args, &dir, &tmp).expect("runs");
    assert!(
        o.signal.is_some(),
        "expected death by signal, got {:?}: {}",
        o.code,
        o.stderr
    );
}

/// --isolate gives the same CSV as the in-process run and leaves nothing in TMPDIR.
#[test]
fn isolate_matches_in_process() {
    let root = tempfile::tempdir().expect("root");
    let mut csvs = Vec::new();
    for (n, extra) in [None, Some("--isolate")].into_iter().enumerate() {
        let (dir, tmp) = (
            root.path().join(format!("d{n}")),
            root.path().join(format!("t{n}")),
        );
        std::fs::create_dir_all(&dir).expect("dir");
        std::fs::create_dir_all(&tmp).expect("tmp");
        let mut args = match fo_system(&dir, &[("a", "y", "b", "u")]) {
            Ok(a) => a,
            Err(Need::Skip(_)) => return,
            Err(Need::Fail(why)) => panic!("{why}"),
        };
        args.extend(
            [
                "--param",
                "a.y0=1",
                "--param",
                "b.T_c=0.2",
                "--out",
                "out.csv",
            ]
            .map(String::from),
        );
        args.extend(extra.map(String::from));
        let o = run_mrsim(&args, &dir, &tmp).expect("runs");
        assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
        assert_eq!(
            std::fs::read_dir(&tmp).expect("tmp").count(),
            0,
            "TMPDIR not empty"
        );
        csvs.push(std::fs::read_to_string(dir.join("out.csv")).expect("csv"));
    }
    assert_eq!(csvs[0], csvs[1]);
    assert!(csvs[0].lines().count() > 100);
}

/// xorshift64*: a tiny seeded generator (the runs are reproducible).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Tokens that reach the parsers' corners: markup, entities, odd numbers, names.
const TOKENS: &[&str] = &[
    "<",
    ">",
    "/>",
    "\"",
    "'",
    "&",
    "&amp;",
    "&#0;",
    "&#xFFFFFF;",
    "<![CDATA[",
    "]]>",
    "<!--",
    "-->",
    "<?xml",
    "<!DOCTYPE x [<!ENTITY a \"aaaa\">]>",
    "-1",
    "0",
    "1e309",
    "NaN",
    "inf",
    "-0",
    "4294967296",
    "99999999999999999999",
    "1/0",
    "0.1",
    "\u{0}",
    "\u{feff}",
    "é",
    " index=\"0\"",
    " valueReference=\"7\"",
    " causality=\"output\"",
    " dependencies=\"1 2 99\"",
    "<ScalarVariable name=\"z\" valueReference=\"1\"><Real/></ScalarVariable>",
    "<ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"a\" endConnector=\"u\"/>",
    " period=\"0\"",
    " period=\"1/3\"",
    " stopTime=\"-1\"",
    "ssd:",
    "ssv:",
    "dc:",
];

/// One to four random edits of `seed`.
fn mutate(rng: &mut Rng, seed: &[u8]) -> Vec<u8> {
    let mut v = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(v.len() + 1);
        match rng.below(6) {
            0 if !v.is_empty() => {
                let i = at.min(v.len() - 1);
                v[i] ^= 1 << rng.below(8);
            }
            1 => {
                let end = (at + rng.below(64)).min(v.len());
                v.drain(at..end);
            }
            2 => {
                let end = (at + rng.below(256)).min(v.len());
                let chunk = v[at..end].to_vec();
                let to = rng.below(v.len() + 1);
                v.splice(to..to, chunk);
            }
            3 => v.truncate(at),
            _ => {
                let t = TOKENS[rng.below(TOKENS.len())].as_bytes();
                v.splice(at..at, t.iter().copied());
            }
        }
    }
    v
}

/// Feeds `n` mutations of each seed to `parse`; panics (not errors) are collected.
fn fuzz(name: &str, seeds: &[Vec<u8>], n: usize, mut parse: impl FnMut(&[u8])) {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ name.len() as u64);
    let mut panics = Vec::new();
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for i in 0..n {
        let input = mutate(&mut rng, &seeds[i % seeds.len()]);
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| parse(&input)));
        if let Err(p) = r {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            panics.push(format!(
                "#{i}: {msg}: {:?}",
                String::from_utf8_lossy(&input)
            ));
        }
    }
    std::panic::set_hook(hook);
    assert!(
        panics.is_empty(),
        "{name}: {} panics, first: {}",
        panics.len(),
        panics[0]
    );
}

#[test]
fn mutated_model_descriptions_do_not_panic() {
    let mut seeds = vec![
        util::md_simple("m").into_bytes(),
        c_md("1").into_bytes(),
        format!("<?xml version=\"1.0\"?>{}", "<a>".repeat(100_000)).into_bytes(),
    ];
    if let Ok(p) = built_fmu("first_order") {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(p).expect("open")).expect("zip");
        let mut xml = Vec::new();
        std::io::Read::read_to_end(
            &mut zip.by_name("modelDescription.xml").expect("md"),
            &mut xml,
        )
        .expect("read");
        seeds.push(xml);
    }
    let file = Path::new("fuzz/modelDescription.xml");
    fuzz("modelDescription.xml", &seeds, 4000, |bytes| {
        let _ = mrsim::fmu::ModelDescription::parse(&String::from_utf8_lossy(bytes), file);
    });
}

#[test]
fn mutated_ssds_do_not_panic() {
    let dir = tempfile::tempdir().expect("dir");
    let params = r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters><ssv:Parameter name="a.T_c"><ssv:Real value="0.5"/></ssv:Parameter><ssv:Parameter name="b.n"><ssv:Integer value="3"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#;
    let seeds = vec![
        ssd(
            &[
                ("a", "fo.fmu", &rate("1/100")),
                ("b", "c.fmu", &util::osp_hint("0.01")),
            ],
            &[("a", "y", "b", "u"), ("b", "y", "a", "u")],
            params,
        )
        .into_bytes(),
        ssd(&[("x", "x.fmu", "")], &[], "").into_bytes(),
    ];
    let path = dir.path().join("system.ssd");
    fuzz("ssd", &seeds, 3000, |bytes| {
        std::fs::write(&path, bytes).expect("write");
        let _ = mrsim::ssp::read_ssd(&path);
    });
}

/// `--isolate` on an .ssp: the children open FMUs that live in the archive's extraction
/// folder, which must outlive their start; results equal the in-process run, byte for byte.
#[test]
fn isolate_runs_an_ssp_like_in_process() {
    let ssp = fmu_packaging::testing::system("observers");
    let root = tempfile::tempdir().expect("root");
    let mut csvs = Vec::new();
    for (n, extra) in [None, Some("--isolate")].into_iter().enumerate() {
        let (dir, tmp) = (
            root.path().join(format!("d{n}")),
            root.path().join(format!("t{n}")),
        );
        std::fs::create_dir_all(&dir).expect("dir");
        std::fs::create_dir_all(&tmp).expect("tmp");
        let mut args: Vec<String> = [
            "run",
            ssp.to_str().expect("utf-8 path"),
            "--stop",
            "0.05",
            "--signals",
            "riemannian.e_R,body.omega[*]",
            "--out",
            "out.csv",
        ]
        .map(String::from)
        .to_vec();
        args.extend(extra.map(String::from));
        let o = run_mrsim(&args, &dir, &tmp).expect("runs");
        assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
        assert_eq!(
            std::fs::read_dir(&tmp).expect("tmp").count(),
            0,
            "leftover in TMPDIR"
        );
        csvs.push(std::fs::read(dir.join("out.csv")).expect("csv"));
    }
    assert_eq!(csvs[0], csvs[1]);
}
