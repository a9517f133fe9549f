//! The architecture's invariants (docs/architecture.md) as plain tests, the way rust-analyzer's
//! tidy tests keep theirs: which workspace crate may depend on which (from `cargo metadata`),
//! and what the FMU crates' sources may contain. Every failure names the crate or the file and
//! the rule it breaks.
//!
//! Dependencies: normal and build dependencies are checked; dev-dependencies are not (tests may
//! reach across the layers on purpose: tests/ compares mrsim's runs with `models`, mrsim's
//! tests package FMUs with fmu-packaging). "Depends on nothing FMI" is checked on the declared
//! dependencies; with no workspace crate allowed below the core, only a crates.io crate pulling
//! FMI in could break it transitively.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use fmu_packaging::meta::{Metadata, Package};

/// What a workspace member is, and so what it may depend on.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    /// `models`: the physics and control, plain Rust.
    Physics,
    /// `mrsim-core`: rational time, system, schedule, unit, runner, recorder; FMI-free.
    Core,
    /// `mrsim`: archives, FMU loading, SSP, the CLI, on top of the core.
    Master,
    /// `fmu-kit`: the one place that knows the FMI 2.0 C API on the export side.
    Kit,
    /// `fmu-support`: helpers shared by the FMU crates (not an FMU).
    Support,
    /// An FMU crate: a member under fmus/ with a cdylib target (xtask packages exactly these).
    Fmu,
    /// `mrsim-python`: the Python extension, a binding over mrsim's front door.
    Binding,
    /// Test and build tooling: tests, xtask, fmu-packaging. Unrestricted.
    Tooling,
}

use Role::*;

/// Every workspace member that is not an FMU crate, by package name.
const CRATES: &[(&str, Role)] = &[
    ("models", Physics),
    ("mrsim-core", Core),
    ("mrsim", Master),
    ("mrsim-python", Binding),
    ("fmu-kit", Kit),
    ("fmu-support", Support),
    ("tests", Tooling),
    ("xtask", Tooling),
    ("fmu-packaging", Tooling),
];

/// The crates.io crates that are FMI's (import or export side), or zip/XML, which only the
/// FMU-loading layer needs.
const FMI: &[&str] = &["fmi", "fmi-sys", "libloading", "zip", "serde-xml-rs"];

impl Role {
    /// The roles of the workspace crates a crate of this role may depend on; None: any.
    fn may_use(self) -> Option<&'static [Role]> {
        Some(match self {
            Physics | Core | Kit => &[],
            Master => &[Core],
            Binding => &[Master, Core],
            Support => &[Kit, Physics],
            Fmu => &[Kit, Support, Physics],
            Tooling => return None,
        })
    }

    /// The crates.io crates a crate of this role must not depend on, and why.
    fn must_not_use(self) -> (&'static [&'static str], &'static str) {
        match self {
            Core => (FMI, "the core is FMI-free"),
            Fmu | Support => (
                &["fmi", "fmi-sys", "libloading"],
                "only fmu-kit knows the FMI C API on the export side",
            ),
            _ => (&[], ""),
        }
    }
}

fn metadata() -> Metadata {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    Metadata::read(&cargo, &root).unwrap_or_else(|e| panic!("{e:#}"))
}

/// A member under fmus/ with a cdylib target.
fn is_fmu_crate(meta: &Metadata, p: &Package) -> bool {
    p.dir().starts_with(meta.root.join("fmus")) && p.target_of_crate_type("cdylib").is_some()
}

/// The role of every member the table knows, and a message for each one it does not.
fn roles(meta: &Metadata) -> (Vec<(&Package, Role)>, Vec<String>) {
    let mut known = Vec::new();
    let mut unknown = Vec::new();
    for p in &meta.packages {
        if is_fmu_crate(meta, p) {
            known.push((p, Fmu));
        } else if let Some(&(_, role)) = CRATES.iter().find(|(n, _)| *n == p.name) {
            known.push((p, role));
        } else {
            unknown.push(format!(
                "{} ({}): a workspace member the architecture does not know: classify it in \
                 CRATES of tests/tests/architecture.rs (or make it an FMU crate: fmus/<name> \
                 with crate-type cdylib)",
                p.name,
                p.manifest_path.display()
            ));
        }
    }
    (known, unknown)
}

#[test]
fn every_member_is_classified() {
    let meta = metadata();
    let (_, unknown) = roles(&meta);
    assert!(unknown.is_empty(), "{}", unknown.join("\n"));
}

#[test]
fn every_classified_crate_is_a_member() {
    let meta = metadata();
    let missing: Vec<String> = CRATES
        .iter()
        .filter(|(name, _)| !meta.packages.iter().any(|p| p.name == *name))
        .map(|(name, role)| {
            format!(
                "{name} ({role:?}) is in the architecture's table (CRATES of \
                 tests/tests/architecture.rs) but not a workspace member: add the crate or take \
                 it out of the table"
            )
        })
        .collect();
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

#[test]
fn dependencies_point_down_the_layers() {
    let meta = metadata();
    // Unclassified members are every_member_is_classified's to report.
    let (roles, _) = roles(&meta);
    let role_of = |name: &str| roles.iter().find(|(p, _)| p.name == name).map(|r| r.1);
    let mut broken = String::new();
    for (p, role) in &roles {
        let (banned, why) = role.must_not_use();
        for d in p
            .dependencies
            .iter()
            .filter(|d| d.kind.as_deref() != Some("dev"))
        {
            let kind = d.kind.as_deref().unwrap_or("normal");
            if d.path.is_some() {
                let Some(allowed) = role.may_use() else {
                    continue;
                };
                match role_of(&d.name) {
                    Some(to) if allowed.contains(&to) => {}
                    to => {
                        let _ = writeln!(
                            broken,
                            "{} ({role:?}, {}): {kind} dependency on the workspace crate {} \
                             ({}); a {role:?} crate may depend on {}",
                            p.name,
                            p.manifest_path.display(),
                            d.name,
                            to.map_or("unclassified".into(), |r| format!("{r:?}")),
                            if allowed.is_empty() {
                                "no workspace crate".into()
                            } else {
                                format!("{allowed:?} only")
                            }
                        );
                    }
                }
            } else if banned.contains(&d.name.as_str()) {
                let _ = writeln!(
                    broken,
                    "{} ({role:?}, {}): {kind} dependency on {}: {why} (none of {banned:?})",
                    p.name,
                    p.manifest_path.display(),
                    d.name
                );
            }
        }
    }
    assert!(broken.is_empty(), "{broken}");
}

/// The .rs files under `dir`, recursively, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(listing) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in listing.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The members under fmus/ other than fmu-kit: the FMU crates and fmu-support.
fn export_side(meta: &Metadata) -> Vec<&Package> {
    let fmus = meta.root.join("fmus");
    let side: Vec<&Package> = meta
        .packages
        .iter()
        .filter(|p| p.dir().starts_with(&fmus) && p.name != "fmu-kit")
        .collect();
    assert!(
        side.iter().any(|p| is_fmu_crate(meta, p)),
        "no FMU crate found under {}",
        fmus.display()
    );
    side
}

#[test]
fn fmu_crates_have_no_unsafe_and_no_extern_c() {
    let meta = metadata();
    let mut broken = String::new();
    let mut files = 0;
    for p in export_side(&meta) {
        for file in rust_files(&p.dir().join("src")) {
            files += 1;
            let code = code_only(&std::fs::read_to_string(&file).expect("read"));
            for (line, what) in forbidden_code(&code) {
                let _ = writeln!(
                    broken,
                    "{}:{line}: {what} in {}: FMU crates are safe Rust; the unsafe export side \
                     is fmu-kit's (fmus/kit)",
                    file.display(),
                    p.name
                );
            }
        }
    }
    assert!(files > 0, "no sources found under fmus/*/src");
    assert!(broken.is_empty(), "{broken}");
}

/// An FMU crate is its variable table and calls into `models` (style.md): its lib.rs stays
/// at most this long; a longer one has model logic that belongs in `models` or fmu-kit.
const FMU_LIB_MAX_LINES: usize = 250;
/// A composite FMU (fmus/robot_controller: five FMUs' models as two model partitions) has no
/// model logic either, but its table re-exports every output of the five and its wiring names
/// each connection of their chain.
const COMPOSITE_MAX_LINES: usize = 360;

#[test]
fn fmu_crates_are_thin_adapters() {
    let meta = metadata();
    let mut broken = String::new();
    let crates: Vec<&Package> = meta
        .packages
        .iter()
        .filter(|p| is_fmu_crate(&meta, p))
        .collect();
    assert!(!crates.is_empty(), "no FMU crate found");
    for p in crates {
        // An FMU crate whose model other FMUs compile in keeps the adapter in src/model.rs
        // (its lib.rs is the export line); a composite compiles such models in.
        let model = p.dir().join("src/model.rs");
        let lib = if model.is_file() {
            model
        } else {
            p.dir().join("src/lib.rs")
        };
        let text = std::fs::read_to_string(&lib).expect("read lib.rs");
        let lines = text.lines().count();
        let max = if text.contains("#[path = \"../../") {
            COMPOSITE_MAX_LINES
        } else {
            FMU_LIB_MAX_LINES
        };
        if lines > max {
            let _ = writeln!(
                broken,
                "{}: {lines} lines (at most {max}): move model logic to models, \
                 FMI plumbing to fmu-kit",
                lib.display()
            );
        }
    }
    assert!(broken.is_empty(), "{broken}");
}

#[test]
fn only_fmu_kit_names_fmi_sys_on_the_export_side() {
    let meta = metadata();
    let mut broken = String::new();
    for p in export_side(&meta) {
        for d in p.dependencies.iter().filter(|d| d.name == "fmi-sys") {
            let _ = writeln!(
                broken,
                "{}: {} depends on fmi-sys ({}): only fmu-kit names fmi-sys on the export side",
                p.manifest_path.display(),
                p.name,
                d.kind.as_deref().unwrap_or("normal")
            );
        }
        for file in rust_files(p.dir()) {
            let code = code_only(&std::fs::read_to_string(&file).expect("read"));
            for line in word_lines(&code, "fmi_sys") {
                let _ = writeln!(
                    broken,
                    "{}:{line}: names fmi_sys: only fmu-kit names fmi_sys on the export side",
                    file.display()
                );
            }
        }
    }
    assert!(broken.is_empty(), "{broken}");
}

/// `unsafe` and `extern "..."` in code (comments and literals already blanked): (line, what).
fn forbidden_code(code: &str) -> Vec<(usize, &'static str)> {
    let mut found: Vec<(usize, &'static str)> = word_lines(code, "unsafe")
        .into_iter()
        .map(|l| (l, "`unsafe`"))
        .collect();
    for (i, _) in code.match_indices("extern") {
        let word = is_word_at(code, i, "extern");
        if word && code[i + 6..].trim_start().starts_with('"') {
            found.push((line_of(code, i), "`extern \"…\"`"));
        }
    }
    found.sort();
    found
}

/// The 1-based lines on which `word` occurs as a whole identifier.
fn word_lines(code: &str, word: &str) -> Vec<usize> {
    code.match_indices(word)
        .filter(|(i, _)| is_word_at(code, *i, word))
        .map(|(i, _)| line_of(code, i))
        .collect()
}

fn is_word_at(code: &str, i: usize, word: &str) -> bool {
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    !code[..i].chars().next_back().is_some_and(ident)
        && !code[i + word.len()..].chars().next().is_some_and(ident)
}

fn line_of(code: &str, i: usize) -> usize {
    code[..i].matches('\n').count() + 1
}

/// `src` with comments and the contents of string and char literals replaced by spaces (line
/// breaks kept, so lines still count right); quotes stay, so `extern "C"` reads `extern " "`.
fn code_only(src: &str) -> String {
    let s: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < s.len() {
        let c = s[i];
        let next = s.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < s.len() && s[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < s.len() {
                if s[i] == '/' && s.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if s[i] == '*' && s.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(s[i]));
                    i += 1;
                }
            }
        } else if c == 'r' && !prev_ident_except_prefix(&s, i) && matches!(next, Some('"' | '#')) {
            // A raw string r"…", r#"…"#, also br/cr: the prefix letter was pushed already.
            let mut j = i + 1;
            while s.get(j) == Some(&'#') {
                j += 1;
            }
            if s.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            let hashes = j - i - 1;
            out.extend(&s[i..=j]);
            i = j + 1;
            while i < s.len() {
                if s[i] == '"' && (1..=hashes).all(|k| s.get(i + k) == Some(&'#')) {
                    out.extend(&s[i..=i + hashes]);
                    i += hashes + 1;
                    break;
                }
                out.push(blank(s[i]));
                i += 1;
            }
        } else if c == '"' {
            out.push('"');
            i += 1;
            while i < s.len() && s[i] != '"' {
                if s[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < s.len() {
                    out.push(blank(s[i]));
                    i += 1;
                }
            }
            if i < s.len() {
                out.push('"');
                i += 1;
            }
        } else if c == '\'' && !prev_ident_except_prefix(&s, i) {
            // A char literal ('x', '\n', '\u{..}'), else a lifetime or label: left as it is.
            let end = if next == Some('\\') {
                (i + 3..s.len()).find(|&k| s[k] == '\'')
            } else {
                (s.get(i + 2) == Some(&'\'')).then_some(i + 2)
            };
            match end {
                Some(e) => {
                    out.push('\'');
                    out.extend(std::iter::repeat_n(' ', e - i - 1));
                    out.push('\'');
                    i = e + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Whether `s[i]` continues an identifier other than a literal's prefix b or c (br"…", b'x').
fn prev_ident_except_prefix(s: &[char], i: usize) -> bool {
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    match i.checked_sub(1).map(|k| s[k]) {
        Some('b' | 'c') => i >= 2 && ident(s[i - 2]),
        Some(p) => ident(p),
        None => false,
    }
}

#[test]
fn the_source_scanner_sees_code_only() {
    let src = r##"
// unsafe in a comment
/* unsafe /* nested */ unsafe */
/// doc: extern "C" fn
let a = "unsafe extern \"C\" fmi_sys";
let b = r#"unsafe "quoted" fmi_sys"#;
let c = br"unsafe"; let d = b'"'; let u = '\u{1F600}';
let q = '"'; let e = '\''; fn f<'a>(x: &'a str) {}
unsafe { f() }
extern "C" fn g() {}
extern crate fmi_sys;
let not_unsafe_ident = unsafe_fn;
"##;
    let code = code_only(src);
    assert_eq!(code.lines().count(), src.lines().count(), "{code}");
    assert_eq!(
        forbidden_code(&code),
        [(9, "`unsafe`"), (10, "`extern \"…\"`")],
        "{code}"
    );
    assert_eq!(word_lines(&code, "fmi_sys"), [11]);
    assert!(
        code.contains("fn f<'a>(x: &'a str)"),
        "lifetimes stay: {code}"
    );
}
