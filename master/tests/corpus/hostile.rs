//! Issue 18's classes (docs/reliability.md, "Hostile input"): XML with a DTD, files that are
//! not regular files, amplification (wide systems, tiny periods), outputs that are inputs,
//! control characters in names, dotted component names, names inside archives, duplicate
//! zip entries. Generated here like the rest of the corpus; the amplification cases carry
//! time and memory bounds.

use std::path::Path;
use std::time::Duration;

use super::util::{Entry, md, rate, ssd, var, write_zip};
use super::{
    Bound, Case, Need, Setup, Until, c_fmu, first_order, repacked_first_order, run_args, s, write,
    xml_fmu,
};

/// The bound of the amplification cases: generous (a debug build on a busy 2-core machine),
/// yet orders of magnitude below what the defects took (minutes, GBs).
const SMALL: Bound = Bound {
    wall: Duration::from_secs(20),
    rss_mb: 200,
};

/// A 10-level billion-laughs DTD (10^10 expansions of `lol` if expanded).
fn laughs() -> String {
    let mut d = String::from("<!DOCTYPE lolz [\n<!ENTITY lol0 \"lol\">\n");
    for i in 1..=10 {
        let refs = format!("&lol{};", i - 1).repeat(10);
        d.push_str(&format!("<!ENTITY lol{i} \"{refs}\">\n"));
    }
    d.push_str("]>");
    d
}

/// `xml` with `dtd` as its second line (after the XML declaration).
fn with_dtd(xml: &str, dtd: &str) -> String {
    let (decl, rest) = xml.split_once('\n').expect("declaration line");
    format!("{decl}\n{dtd}\n{rest}")
}

/// `dir/system.ssd`: one first_order `a` at 1/100 s, with `dtd` and `name` as system name.
fn fo_ssd_with_dtd(dir: &Path, dtd: &str, name: &str) -> Setup {
    first_order(dir)?;
    let text = ssd(&[("a", "fo.fmu", &rate("1/100"))], &[], "").replace(
        r#"version="1.0" name="sys""#,
        &format!(r#"version="1.0" name="{name}""#),
    );
    Ok(run_args(&write(dir, "system.ssd", &with_dtd(&text, dtd))))
}

/// A symlink `dir/name` to `target`.
fn symlink(dir: &Path, name: &str, target: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::os::unix::fs::symlink(target, &p).expect("symlink");
    p
}

/// A FIFO `dir/name` (nobody ever writes to it: opening it for reading would block).
fn fifo(dir: &Path, name: &str) -> Result<std::path::PathBuf, Need> {
    let p = dir.join(name);
    match std::process::Command::new("mkfifo").arg(&p).status() {
        Ok(st) if st.success() => Ok(p),
        other => Err(Need::Skip(format!("no mkfifo ({other:?})"))),
    }
}

/// `dir/system.ssd` with first_order `a` whose source is `source`.
fn source_ssd(dir: &Path, source: &str) -> Setup {
    let text = ssd(&[("a", source, &rate("1/100"))], &[], "");
    Ok(run_args(&write(dir, "system.ssd", &text)))
}

/// `dir/system.ssd` with first_order `a` bound to the parameter set `p.ssv`.
fn ssv_ssd(dir: &Path) -> Setup {
    first_order(dir)?;
    let binding = format!(
        r#"{}<ssd:ParameterBindings><ssd:ParameterBinding source="p.ssv"/></ssd:ParameterBindings>"#,
        rate("1/100")
    );
    let text = ssd(&[("a", "fo.fmu", &binding)], &[], "");
    Ok(run_args(&write(dir, "system.ssd", &text)))
}

const SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p"><ssv:Parameters><ssv:Parameter name="T_c"><ssv:Real value="0.5"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>"#;

/// The C FMU (vr 0 = u, every other Real vr reads as time; vr 2 is NaN from 0.3 s in mode
/// NAN) with `n` Real outputs y0.. (vr 2..).
fn wide_md(n: usize) -> String {
    let mut vars = vec![
        var("u", 0, "input", "Real"),
        var("n", 1, "input", "Integer"),
    ];
    let mut outputs = String::new();
    for k in 0..n {
        vars.push(var(&format!("y{k}"), 2 + k as u32, "output", "Real"));
        outputs.push_str(&format!(r#"<Unknown index="{}" dependencies=""/>"#, k + 3));
    }
    md(
        "cfmu",
        r#"canHandleVariableCommunicationStepSize="true""#,
        "",
        &vars,
        &outputs,
    )
}

/// `dir/name.ssp` holding `ssd_text` and `fmus` (name in resources/, bytes).
fn ssp(dir: &Path, name: &str, ssd_text: &str, fmus: &[(&str, &[u8])]) -> std::path::PathBuf {
    let p = dir.join(name);
    let names: Vec<String> = fmus.iter().map(|(n, _)| format!("resources/{n}")).collect();
    let mut entries = vec![("SystemStructure.ssd", Entry::File(ssd_text.as_bytes()))];
    for ((_, bytes), n) in fmus.iter().zip(&names) {
        entries.push((n.as_str(), Entry::File(bytes)));
    }
    write_zip(&p, &entries);
    p
}

fn case(
    name: &'static str,
    make: fn(&Path) -> Setup,
    code: i32,
    words: &'static [&'static str],
    fails_at: Option<Until>,
) -> Case {
    Case {
        name,
        make,
        code,
        words,
        fails_at,
    }
}

/// Issue 18's cases; `Some(bound)` for the amplification ones.
pub(super) fn cases() -> Vec<(Case, Option<Bound>)> {
    let dtd_words: &'static [&'static str] = &["system.ssd", "line 2", "DOCTYPE", "refused"];
    vec![
        // --- 1. XML with a document type declaration ---
        (
            case(
                "xml: billion laughs in an .ssd",
                |d| fo_ssd_with_dtd(d, &laughs(), "&lol10;"),
                2,
                dtd_words,
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "xml: quadratic blowup in an .ssd",
                |d| {
                    let dtd = format!("<!DOCTYPE x [<!ENTITY a \"{}\">]>", "a".repeat(50_000));
                    first_order(d)?;
                    let text = ssd(&[("a", "fo.fmu", &rate("1/100"))], &[], "");
                    let text = with_dtd(&text, &dtd).replace(
                        "<ssd:Connections>",
                        &format!(
                            "<ssd:Annotations>{}</ssd:Annotations><ssd:Connections>",
                            "&a;".repeat(20_000)
                        ),
                    );
                    Ok(run_args(&write(d, "system.ssd", &text)))
                },
                2,
                dtd_words,
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "xml: attribute expansion in an .ssd",
                |d| {
                    let dtd = format!("<!DOCTYPE x [<!ENTITY a \"{}\">]>", "A".repeat(10_000));
                    fo_ssd_with_dtd(d, &dtd, &"&a;".repeat(30_000))
                },
                2,
                dtd_words,
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "xml: external entity in an .ssd",
                |d| {
                    fo_ssd_with_dtd(
                        d,
                        r#"<!DOCTYPE x [<!ENTITY e SYSTEM "file:///etc/passwd"><!ENTITY % p SYSTEM "http://127.0.0.1:9/x.dtd"> %p;]>"#,
                        "&e;",
                    )
                },
                2,
                dtd_words,
                None,
            ),
            None,
        ),
        (
            case(
                "xml: DTD in the .ssd of an .ssp",
                |d| {
                    let fo = std::fs::read(first_order(d)?).expect("read fo");
                    let text = ssd(&[("a", "resources/fo.fmu", &rate("1/100"))], &[], "");
                    let p = ssp(
                        d,
                        "sys.ssp",
                        &with_dtd(&text, &laughs()),
                        &[("fo.fmu", &fo)],
                    );
                    Ok(run_args(&p))
                },
                2,
                &["sys.ssp!/SystemStructure.ssd", "line 2", "DOCTYPE"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "xml: DTD in an .ssv",
                |d| {
                    write(d, "p.ssv", &with_dtd(SSV, &laughs()));
                    ssv_ssd(d)
                },
                2,
                &["p.ssv", "line 2", "DOCTYPE"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "xml: billion laughs in a modelDescription.xml",
                |d| {
                    let xml = util_md().replace(r#"modelName="bad""#, r#"modelName="&lol10;""#);
                    xml_fmu(d, &with_dtd(&xml, &laughs()))
                },
                2,
                &["bad.fmu/modelDescription.xml", "line 2", "DOCTYPE"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "xml: external entity in a modelDescription.xml",
                |d| {
                    let xml = util_md().replace(r#"modelName="bad""#, r#"modelName="&e;""#);
                    let dtd = r#"<!DOCTYPE x [<!ENTITY e SYSTEM "/etc/passwd">]>"#;
                    xml_fmu(d, &with_dtd(&xml, dtd))
                },
                2,
                &["bad.fmu/modelDescription.xml", "line 2", "DOCTYPE"],
                None,
            ),
            None,
        ),
        // --- 2. files that are not regular files ---
        (
            case(
                "special: the .ssd is a symlink to /dev/zero",
                |d| Ok(run_args(&symlink(d, "zero.ssd", "/dev/zero"))),
                2,
                &["zero.ssd", "not a regular file", "character device"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "special: the .ssd is a FIFO",
                |d| Ok(run_args(&fifo(d, "fifo.ssd")?)),
                2,
                &["fifo.ssd", "not a regular file", "FIFO"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "special: the .ssd is a directory",
                |d| {
                    let p = d.join("folder.ssd");
                    std::fs::create_dir(&p).expect("mkdir");
                    Ok(run_args(&p))
                },
                2,
                &["folder.ssd", "not a regular file", "directory"],
                None,
            ),
            None,
        ),
        (
            case(
                "special: the .fmu given is a FIFO",
                |d| Ok(run_args(&fifo(d, "pipe.fmu")?)),
                2,
                &["pipe.fmu", "not a regular file", "FIFO"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "special: a source is a symlink to /dev/zero",
                |d| {
                    symlink(d, "zero.fmu", "/dev/zero");
                    source_ssd(d, "zero.fmu")
                },
                2,
                &["zero.fmu", "not a regular file", "character device"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "special: a source is a FIFO",
                |d| {
                    fifo(d, "pipe.fmu")?;
                    source_ssd(d, "pipe.fmu")
                },
                2,
                &["pipe.fmu", "not a regular file", "FIFO"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "special: an .ssv is a symlink to /dev/zero",
                |d| {
                    symlink(d, "p.ssv", "/dev/zero");
                    ssv_ssd(d)
                },
                2,
                &["p.ssv", "not a regular file", "character device"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "special: an .ssv is a FIFO",
                |d| {
                    fifo(d, "p.ssv")?;
                    ssv_ssd(d)
                },
                2,
                &["p.ssv", "not a regular file", "FIFO"],
                None,
            ),
            Some(SMALL),
        ),
        // --- 8. bounds on work and output ---
        (
            case(
                "bounds: 50 000 outputs recorded",
                |d| {
                    let p = c_fmu(d, "wide.fmu", "NAN", &wide_md(50_000))?;
                    let mut a = run_args(&p);
                    a.extend(["--stop", "0.5", "--output-interval", "0.1"].map(String::from));
                    Ok(a)
                },
                1,
                &["wide.fmu", "y0", "NaN", "t = 0.3 s"],
                Some(Until::Before(0.3)),
            ),
            // Linear: about 20 s and 70 MB in a debug build; the quadratic selection and
            // dependency lookups took minutes, the buffering XML reader 4 times the memory.
            Some(Bound {
                wall: Duration::from_secs(100),
                rss_mb: 300,
            }),
        ),
        (
            case(
                "bounds: a modelDescription.xml of 800 000 variables",
                |d| {
                    // 56 MB, under the 64 MB file limit.
                    let vars: Vec<String> = (0..800_000)
                        .map(|k| {
                            format!(r#"<ScalarVariable name="p{k}" valueReference="{k}"><Real/></ScalarVariable>"#)
                        })
                        .collect();
                    let xml = md("bad", "", "", &vars, "");
                    xml_fmu(d, &xml)
                },
                2,
                &[
                    "bad.fmu/modelDescription.xml",
                    "800000 ScalarVariables",
                    "limit",
                ],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "bounds: a component name of 1 MB is echoed shortened",
                |d| {
                    first_order(d)?;
                    let name = "n".repeat(1 << 20);
                    let text = ssd(
                        &[(&name, "fo.fmu", &rate("1/100"))],
                        &[(&name, "y", "ghost", "u")],
                        "",
                    );
                    Ok(run_args(&write(d, "system.ssd", &text)))
                },
                2,
                &[
                    "system.ssd",
                    "nnnn… (1048608 bytes)",
                    "bytes)",
                    "unknown component `ghost`",
                ],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "bounds: a period of 1e-18 s",
                |d| {
                    first_order(d)?;
                    let text = ssd(&[("a", "fo.fmu", &rate("1e-18"))], &[], "");
                    let mut a = run_args(&write(d, "system.ssd", &text));
                    a.extend(["--output-interval", "0.1"].map(String::from));
                    Ok(a)
                },
                2,
                &["system.ssd", "events", "more than --max-events 1000000000"],
                None,
            ),
            Some(SMALL),
        ),
        (
            case(
                "bounds: an output interval of 1e-12 s",
                |d| {
                    let mut a = super::fo_system(d, &[])?;
                    a.extend(["--output-interval", "1e-12"].map(String::from));
                    Ok(a)
                },
                2,
                &["system.ssd", "rows", "more than --max-rows 100000000"],
                None,
            ),
            Some(SMALL),
        ),
        // --- 9. output safety ---
        (
            case(
                "output: --out is the .ssd",
                |d| {
                    let mut a = super::fo_system(d, &[])?;
                    let ssd = a[1].clone();
                    a.extend(["--out".into(), ssd]);
                    Ok(a)
                },
                2,
                &["--out", "system.ssd", "refused"],
                None,
            ),
            None,
        ),
        (
            case(
                "output: --out is a symlink to the .fmu a system uses",
                |d| {
                    let mut a = super::fo_system(d, &[])?;
                    let link = symlink(d, "results.csv", "fo.fmu");
                    a.extend(["--out".into(), s(&link)]);
                    Ok(a)
                },
                2,
                &[
                    "--out",
                    "results.csv",
                    "refused",
                    "it is the input",
                    "fo.fmu",
                ],
                None,
            ),
            None,
        ),
        (
            case(
                "output: --plot is the .ssd",
                |d| {
                    let mut a = super::fo_system(d, &[])?;
                    let ssd = a[1].clone();
                    a.extend(["--plot".into(), ssd]);
                    Ok(a)
                },
                2,
                &["--plot", "system.ssd", "refused"],
                None,
            ),
            None,
        ),
        // --- 10. control characters ---
        (
            case(
                "text: a newline in a component name",
                |d| {
                    first_order(d)?;
                    // A newline, a bidi override (U+202E) and a C1 control (U+0085).
                    let name = "a&#10;mrsim: error: forged&#8238;x&#133;";
                    let text = ssd(
                        &[(name, "fo.fmu", &rate("1/100"))],
                        &[(name, "y", "ghost", "u")],
                        "",
                    );
                    Ok(run_args(&write(d, "system.ssd", &text)))
                },
                2,
                &[
                    "a\\nmrsim: error: forged\\u{202e}x\\u{85}",
                    "unknown component `ghost`",
                ],
                None,
            ),
            None,
        ),
        (
            case(
                "text: a newline in an FMU's log message",
                |d| {
                    super::c_fmu(d, "c.fmu", "NULL_INSTANCE", &super::c_md(""))?;
                    let name = "c&#10;mrsim: error: forged";
                    let text = ssd(&[(name, "c.fmu", &rate("1/100"))], &[], "");
                    Ok(run_args(&write(d, "system.ssd", &text)))
                },
                2,
                &["no licence for c\\nmrsim: error: forged"],
                None,
            ),
            None,
        ),
        // --- 11. smaller ones ---
        (
            case(
                "param: a component name with a dot",
                |d| {
                    first_order(d)?;
                    let text = ssd(&[("a.b", "fo.fmu", &rate("1/100"))], &[], "");
                    let mut a = run_args(&write(d, "system.ssd", &text));
                    a.extend(["--param", "a.b.T_c=-1"].map(String::from));
                    Ok(a)
                },
                1,
                &["component `a.b`", "T_c", "-1", "t = 0 s"],
                Some(Until::Before(0.0)),
            ),
            None,
        ),
        (
            case(
                "archive: --isolate on an .ssp names the FMU inside it",
                |d| {
                    let edited = repacked_first_order(d, |xml| {
                        let start = xml.find("guid=\"").expect("guid") + 6;
                        let end = start + xml[start..].find('"').expect("end");
                        format!(
                            "{}{{00000000-0000-0000-0000-000000000001}}{}",
                            &xml[..start],
                            &xml[end..]
                        )
                    })?;
                    let bytes = std::fs::read(edited).expect("read");
                    let text = ssd(&[("a", "resources/edited.fmu", &rate("1/100"))], &[], "");
                    let mut a = run_args(&ssp(d, "sys.ssp", &text, &[("edited.fmu", &bytes)]));
                    a.push("--isolate".into());
                    Ok(a)
                },
                2,
                &[
                    "sys.ssp!/resources/edited.fmu",
                    "component `a`",
                    "fmi2Instantiate",
                ],
                None,
            ),
            None,
        ),
        (
            case(
                "archive: duplicate entry names",
                |d| {
                    let p = d.join("dup.fmu");
                    write_zip(
                        &p,
                        &[
                            (
                                "modelDescription.xml",
                                Entry::File(super::md_simple_bytes()),
                            ),
                            ("resources/a.txt", Entry::File(b"first")),
                            ("resources/b.txt", Entry::File(b"second")),
                        ],
                    );
                    // Rename the second entry to the first's name, in both its headers.
                    let mut bytes = std::fs::read(&p).expect("read");
                    let (from, to) = (b"resources/b.txt", b"resources/a.txt");
                    let mut i = 0;
                    while let Some(at) = bytes[i..].windows(from.len()).position(|w| w == from) {
                        bytes[i + at..i + at + from.len()].copy_from_slice(to);
                        i += at + from.len();
                    }
                    std::fs::write(&p, bytes).expect("write");
                    Ok(run_args(&p))
                },
                2,
                &["dup.fmu", "duplicate entry names"],
                None,
            ),
            None,
        ),
    ]
}

/// The XML cases' model description (two variables).
fn util_md() -> String {
    super::md_with(&var("y", 1, "output", "Real"), r#"<Unknown index="2"/>"#)
}

/// A failed run leaves an earlier `--out` as it was and keeps its own rows as
/// `<out>.partial`; a later successful run replaces `--out` and removes the `.partial`.
#[test]
fn a_failed_run_keeps_the_previous_results_and_names_its_partial_file() {
    let root = tempfile::tempdir().expect("root");
    let (dir, tmp) = (root.path().join("d"), root.path().join("t"));
    std::fs::create_dir_all(&dir).expect("dir");
    std::fs::create_dir_all(&tmp).expect("tmp");
    let args = match super::fo_system(&dir, &[]) {
        Ok(a) => a,
        Err(Need::Skip(_)) => return,
        Err(Need::Fail(why)) => panic!("{why}"),
    };
    let out = dir.join("out.csv");
    std::fs::write(&out, "earlier results\n").expect("write");
    let mut failing = args.clone();
    failing.extend(["--param", "a.T_c=-1", "--out", "out.csv"].map(String::from));
    let o = super::run_mrsim(&failing, &dir, &tmp).expect("runs");
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(
        o.stderr.contains("results so far are in `out.csv.partial`"),
        "{}",
        o.stderr
    );
    assert_eq!(
        std::fs::read_to_string(&out).expect("out"),
        "earlier results\n"
    );
    assert!(dir.join("out.csv.partial").is_file());
    let mut fine = args;
    fine.extend(["--out", "out.csv"].map(String::from));
    let o = super::run_mrsim(&fine, &dir, &tmp).expect("runs");
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(
        std::fs::read_to_string(&out)
            .expect("out")
            .starts_with("time,")
    );
    assert!(
        !dir.join("out.csv.partial").exists(),
        "stale .partial removed"
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporary results left: {left:?}");
}

/// MRSIM_FONT naming /dev/zero or a FIFO is refused at once (no endless read, no block).
#[test]
fn a_font_that_is_not_a_regular_file_is_refused() {
    let root = tempfile::tempdir().expect("root");
    let dir = root.path().join("d");
    std::fs::create_dir_all(&dir).expect("dir");
    let args = match super::fo_system(&dir, &[]) {
        Ok(a) => a,
        Err(Need::Skip(_)) => return,
        Err(Need::Fail(why)) => panic!("{why}"),
    };
    let fifo_path = match fifo(&dir, "font.ttf") {
        Ok(p) => p,
        Err(_) => return,
    };
    for (font, words) in [
        ("/dev/zero".into(), "character device"),
        (fifo_path, "FIFO"),
    ] {
        let mut a = args.clone();
        a.extend(["--plot", "p.png"].map(String::from));
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_mrsim"))
            .args(&a)
            .current_dir(&dir)
            .env("MRSIM_FONT", &font)
            .env("TMPDIR", root.path())
            .stdin(std::process::Stdio::null())
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        let line = err
            .lines()
            .find(|l| l.starts_with("mrsim: error:"))
            .unwrap_or_else(|| panic!("no error line: {err}"));
        assert!(
            line.contains("MRSIM_FONT") && line.contains(words),
            "{line}"
        );
    }
}
