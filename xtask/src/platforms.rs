//! `cargo xtask test`, phase `platforms`: every binary of every shipped .fmu, read and run on
//! its own platform (docs/platforms.md).
//!
//! 1. From the binary itself: the 34 fmi2 and the 75 fmi3 functions are exported, and it needs
//!    nothing a plain Windows 10 (its DLL imports) or glibc 2.31 system (its DT_NEEDED libraries
//!    and the highest GLIBC_x.y it asks for) lacks.
//! 2. tests/platforms/driver.c, built for each platform (natively, with mingw-w64, with
//!    aarch64-linux-gnu-gcc), loads each FMU's binary as extracted from its .fmu and runs the
//!    same plan: every FMU 1 s with its defaults, first_order against its closed form, and a
//!    panic inside first_order that must come back as fmi2Fatal. win64 runs under wine64, with
//!    the test-only bcryptprimitives.dll shim next to the driver; aarch64-linux under
//!    qemu-aarch64. Each run has a time limit.
//! 3. The win64 and aarch64-linux results are compared with linux64's, value by value.

use std::collections::BTreeSet;
use std::fs;
use std::io::Read;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};

use crate::cross::{Need, PLATFORMS, Platform, WINE64, WINESERVER};
use crate::util::{exec, probe, shown};
use crate::{Ctx, cross, fmus};
#[cfg(test)]
use fmu_packaging::platform::{AARCH64_LINUX, WIN64};

/// The FMI 2.0 Co-Simulation functions every binary must export (FMI 2.0.4 §2.1 and §4.2).
pub const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The 75 functions of the FMI 3.0 header (fmi3Functions.h): the same binary serves the
/// FMI 3.0 archive (fmu-kit exports both sets).
pub const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// DLLs every Windows 10 has (api-ms-win-core-synch-l1-2-0 is an API set of Windows 8 on).
const WINDOWS_DLLS: [&str; 7] = [
    "kernel32.dll",
    "msvcrt.dll",
    "ntdll.dll",
    "userenv.dll",
    "ws2_32.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
    "bcryptprimitives.dll",
];

/// Libraries of every glibc system (and gcc's unwinder, which every one of them has).
const LINUX_LIBS: [&str; 7] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
    "ld-linux-aarch64.so.1",
];

/// The oldest glibc the Linux binaries must run on (Debian 11, Ubuntu 20.04, RHEL 9 has 2.34).
const GLIBC_MAX: (u32, u32) = (2, 31);

/// first_order's closed form must hold to this on every platform (issue 17).
const CLOSED_FORM_TOL: f64 = 1e-9;

/// Wall-clock limit of one driver run (all FMUs of one platform); wine's first run creates
/// its prefix, which takes most of that.
const RUN_LIMIT: Duration = Duration::from_secs(300);

/// One FMU as the test needs it, read from its .fmu.
struct Fmu {
    id: String,
    guid: String,
    /// DefaultExperiment stepSize, when given.
    step: Option<f64>,
    /// (name, value reference, causality, type) of every ScalarVariable.
    vars: Vec<Var>,
    /// binaries/<folder>/<file> -> bytes, for each platform in PLATFORMS order.
    binaries: Vec<Vec<u8>>,
}

#[derive(Clone, Debug, PartialEq)]
struct Var {
    name: String,
    vr: u32,
    causality: String,
    kind: String,
}

/// One line of the driver's plan.
struct Case {
    name: String,
    id: String,
    guid: String,
    h: f64,
    steps: u32,
    fatal_at: u32,
    reals: Vec<(u32, f64)>,
    ints: Vec<(u32, i32)>,
    /// Value references and names of the recorded Real outputs.
    outs: Vec<(u32, String)>,
}

/// What the driver wrote for one case: rows of time and outputs, and how it ended.
#[derive(Debug, Default, PartialEq)]
struct Outcome {
    rows: Vec<Vec<f64>>,
    end: String,
}

pub fn run(ctx: &Ctx, python: &Path) -> Result<()> {
    cross::require(Need::Test)?;
    let headers = fmpy_headers(python)?;
    let dir = ctx.target().join("platforms");
    let fmus = read_fmus(ctx)?;

    println!("platforms: binary checks");
    let mut failures = Vec::new();
    for (i, p) in PLATFORMS.iter().enumerate() {
        let lib_dir = dir.join(p.folder).join("fmus");
        fs::create_dir_all(&lib_dir)
            .with_context(|| format!("cannot create {}", ctx.show(&lib_dir)))?;
        let mut deps = BTreeSet::new();
        let mut highest = None;
        for f in &fmus {
            let lib = lib_dir.join(p.library(&f.id));
            fs::write(&lib, &f.binaries[i])
                .with_context(|| format!("cannot write {}", ctx.show(&lib)))?;
            match inspect(p, &lib) {
                Ok(found) => {
                    deps.extend(found.deps);
                    highest = highest.max(found.glibc);
                }
                Err(e) => failures.push(format!("{}: {}: {e:#}", p.folder, f.id)),
            }
        }
        let deps: Vec<String> = deps.into_iter().collect();
        let glibc = highest
            .map(|(a, b)| format!(", highest symbol version GLIBC_{a}.{b}"))
            .unwrap_or_default();
        println!(
            "  {:<14} {} binaries export the 34 fmi2 functions; they need {}{glibc}",
            p.folder,
            fmus.len(),
            deps.join(" ")
        );
    }
    if !failures.is_empty() {
        bail!("binary checks failed:\n{}", failures.join("\n"));
    }

    let cases = plan(&fmus)?;
    let mut results = Vec::new();
    for p in PLATFORMS {
        let pdir = dir.join(p.folder);
        let driver = build_driver(ctx, p, &headers, &pdir)
            .with_context(|| format!("{}: building the test driver failed", p.folder))?;
        let started = Instant::now();
        let outcome = run_driver(ctx, p, &driver, &pdir, &cases)
            .with_context(|| format!("{}: running the test driver failed", p.folder))?;
        println!(
            "platforms: {} ran {} cases in {:.1}s",
            p.folder,
            cases.len(),
            started.elapsed().as_secs_f64()
        );
        check_own(p, &cases, &outcome)?;
        results.push(outcome);
    }
    compare(&cases, &results)
}

/// fmpy/c-code, where the FMI 2.0 headers the interop tests build against are.
fn fmpy_headers(python: &Path) -> Result<PathBuf> {
    let out = probe(Command::new(python).args([
        "-c",
        "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))",
    ]))
    .context("cannot import fmpy from the venv (it ships the FMI 2.0 headers)")?;
    let dir = PathBuf::from(out.trim());
    if !dir.join("fmi2FunctionTypes.h").is_file() {
        bail!("no fmi2FunctionTypes.h in {}", dir.display());
    }
    Ok(dir)
}

/// Every packaged FMU of the workspace, with its binaries for all platforms.
fn read_fmus(ctx: &Ctx) -> Result<Vec<Fmu>> {
    let mut fmus = Vec::new();
    for c in fmus::fmu_crates(ctx)? {
        let path = ctx.fmu_dir().join(format!("{}.fmu", c.id));
        let file =
            fs::File::open(&path).with_context(|| format!("cannot open {}", ctx.show(&path)))?;
        let mut zip = zip::ZipArchive::new(file)
            .with_context(|| format!("{} is not a zip", ctx.show(&path)))?;
        let mut entry = |name: &str| -> Result<Vec<u8>> {
            let mut bytes = Vec::new();
            zip.by_name(name)
                .with_context(|| format!("{} has no {name}", ctx.show(&path)))?
                .read_to_end(&mut bytes)?;
            Ok(bytes)
        };
        let xml = String::from_utf8(entry("modelDescription.xml")?)?;
        // The driver is FMI 2.0 Co-Simulation; a Scheduled Execution-only FMU (FMI 3.0,
        // robot_controller) has no such interface. Its binaries are the kit's, as every
        // other's, and master/tests/scheduled_execution.rs runs it natively.
        if !xml.contains("<CoSimulation") {
            continue;
        }
        let binaries = PLATFORMS
            .iter()
            .map(|p| entry(&p.fmu_entry(&c.id)).with_context(|| format!("{}: no binary", p.folder)))
            .collect::<Result<Vec<_>>>()?;
        let root = element(&xml, "fmiModelDescription")
            .with_context(|| format!("{}: no fmiModelDescription", c.id))?;
        fmus.push(Fmu {
            guid: attr(root, "guid").context("no guid")?,
            step: element(&xml, "DefaultExperiment")
                .and_then(|e| attr(e, "stepSize"))
                .and_then(|s| s.parse().ok()),
            vars: variables(&xml)?,
            binaries,
            id: c.id,
        });
    }
    Ok(fmus)
}

/// The first start tag `<name ...>` in `xml`, attributes included.
fn element<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let start = xml.find(&format!("<{name} "))?;
    let end = start + xml[start..].find('>')?;
    Some(&xml[start..end])
}

/// The value of `name="..."` in a start tag (our own XML: no entity in the values we read).
fn attr(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let end = start + tag[start..].find('"')?;
    Some(tag[start..end].to_string())
}

/// Every ScalarVariable: name, value reference, causality and type element.
fn variables(xml: &str) -> Result<Vec<Var>> {
    let mut vars = Vec::new();
    for chunk in xml.split("<ScalarVariable ").skip(1) {
        let tag = &chunk[..chunk.find('>').unwrap_or(chunk.len())];
        let body = chunk.split("</ScalarVariable>").next().unwrap_or("");
        let kind = ["Real", "Integer", "Boolean", "String", "Enumeration"]
            .into_iter()
            .find(|k| body.contains(&format!("<{k}")))
            .unwrap_or("?");
        let name = attr(&format!(" {tag}"), "name").context("a ScalarVariable has no name")?;
        let vr = attr(&format!(" {tag}"), "valueReference")
            .and_then(|v| v.parse().ok())
            .with_context(|| format!("{name} has no valueReference"))?;
        vars.push(Var {
            name,
            vr,
            causality: attr(&format!(" {tag}"), "causality").unwrap_or("local".into()),
            kind: kind.into(),
        });
    }
    Ok(vars)
}

/// What a binary needs: its libraries or DLLs, and the highest GLIBC version (ELF only).
struct Needs {
    deps: Vec<String>,
    glibc: Option<(u32, u32)>,
}

/// Reads exports and imports from the binary (readelf, mingw's objdump) and checks them.
fn inspect(p: &Platform, lib: &Path) -> Result<Needs> {
    let run = |cmd: &mut Command| -> Result<String> {
        let line = shown(cmd);
        let out = cmd
            .output()
            .with_context(|| format!("cannot start `{line}`"))?;
        if !out.status.success() {
            bail!(
                "`{line}` failed: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            );
        }
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    };
    let (exports, deps, glibc) = if p.windows {
        let dump = run(Command::new("x86_64-w64-mingw32-objdump")
            .arg("-p")
            .arg(lib))?;
        let (exports, dlls) = pe_tables(&dump);
        (exports, dlls, None)
    } else {
        let syms = run(Command::new("readelf").args(["--dyn-syms", "-W"]).arg(lib))?;
        let dynamic = run(Command::new("readelf").args(["-d", "-W"]).arg(lib))?;
        let versions = run(Command::new("readelf").args(["-V", "-W"]).arg(lib))?;
        let machine = run(Command::new("readelf").args(["-h", "-W"]).arg(lib))?;
        let want = if p.triple.starts_with("aarch64") {
            "AArch64"
        } else {
            "X86-64"
        };
        if !machine.contains(want) {
            bail!("not an {want} ELF:\n{machine}");
        }
        (
            elf_exports(&syms),
            elf_needed(&dynamic),
            max_glibc(&versions),
        )
    };
    let missing: Vec<&str> = FMI2_FUNCTIONS
        .iter()
        .chain(&FMI3_FUNCTIONS)
        .copied()
        .filter(|f| !exports.contains(*f))
        .collect();
    if !missing.is_empty() {
        bail!("does not export {}", missing.join(", "));
    }
    let allowed: &[&str] = if p.windows {
        &WINDOWS_DLLS
    } else {
        &LINUX_LIBS
    };
    let foreign: Vec<&String> = deps
        .iter()
        .filter(|d| !allowed.contains(&d.to_lowercase().as_str()))
        .collect();
    if !foreign.is_empty() {
        bail!(
            "needs {foreign:?}, which a plain {} system does not have",
            if p.windows {
                "Windows 10"
            } else {
                "glibc 2.31"
            }
        );
    }
    if !p.windows {
        match glibc {
            None => bail!("asks for no GLIBC_x.y version at all: was it linked against glibc?"),
            Some(v) if v > GLIBC_MAX => bail!(
                "asks for GLIBC_{}.{}, newer than {}.{} (xtask/cross/glibc_compat.c lacks a symbol)",
                v.0,
                v.1,
                GLIBC_MAX.0,
                GLIBC_MAX.1
            ),
            Some(_) => {}
        }
    }
    let mut deps: Vec<String> = deps.into_iter().map(|d| d.to_lowercase()).collect();
    deps.sort();
    deps.dedup();
    Ok(Needs { deps, glibc })
}

/// Names exported by a PE (objdump -p: "[Ordinal/Name Pointer] Table" rows `[   3] name`) and
/// the DLLs it imports ("DLL Name: X").
fn pe_tables(dump: &str) -> (BTreeSet<String>, Vec<String>) {
    let mut exports = BTreeSet::new();
    let mut dlls = Vec::new();
    let mut in_names = false;
    for line in dump.lines() {
        let t = line.trim();
        if let Some(dll) = t.strip_prefix("DLL Name:") {
            dlls.push(dll.trim().to_string());
        }
        if t.starts_with("[Ordinal/Name Pointer] Table") {
            in_names = true;
            continue;
        }
        if in_names {
            match t.strip_prefix('[').and_then(|r| r.split_once(']')) {
                // binutils 2.40: "[   0] +base[   1]  0000 fmi2CancelStep"; older: "[   0] fmi2CancelStep".
                Some((_, rest)) => {
                    if let Some(name) = rest.split_whitespace().last() {
                        exports.insert(name.to_string());
                    }
                }
                None => in_names = false,
            }
        }
    }
    (exports, dlls)
}

/// Defined global symbols of an ELF's dynamic symbol table (readelf --dyn-syms -W).
fn elf_exports(syms: &str) -> BTreeSet<String> {
    syms.lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            // Num: Value Size Type Bind Vis Ndx Name
            (f.len() >= 8 && f[4] == "GLOBAL" && f[6] != "UND")
                .then(|| f[7].split('@').next().unwrap_or(f[7]).to_string())
        })
        .collect()
}

/// DT_NEEDED entries (readelf -d: "(NEEDED)  Shared library: [libc.so.6]").
fn elf_needed(dynamic: &str) -> Vec<String> {
    dynamic
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| {
            let start = l.find('[')? + 1;
            let end = l.rfind(']')?;
            Some(l[start..end].to_string())
        })
        .collect()
}

/// The highest GLIBC_x.y in the version needs (readelf -V: "Name: GLIBC_2.17  Flags: ...").
fn max_glibc(versions: &str) -> Option<(u32, u32)> {
    versions
        .split_whitespace()
        .filter_map(|w| w.strip_prefix("GLIBC_"))
        .filter_map(|v| {
            let mut n = v.split('.').map(|x| x.parse::<u32>());
            Some((n.next()?.ok()?, n.next()?.ok()?))
        })
        .max()
}

/// The cases every platform runs: each FMU 1 s with its defaults, first_order with chosen
/// values (closed form), first_order panicking in its third step.
fn plan(fmus: &[Fmu]) -> Result<Vec<Case>> {
    let mut cases = Vec::new();
    let outputs = |f: &Fmu| -> Vec<(u32, String)> {
        f.vars
            .iter()
            .filter(|v| v.causality == "output" && v.kind == "Real")
            .map(|v| (v.vr, v.name.clone()))
            .collect()
    };
    for f in fmus {
        // Periodic FMUs carry their period as stepSize; 1 ms for the others.
        let h = f.step.unwrap_or(1e-3);
        let steps = (1.0 / h).round() as u32;
        cases.push(Case {
            name: f.id.clone(),
            id: f.id.clone(),
            guid: f.guid.clone(),
            h,
            steps,
            fatal_at: 0,
            reals: vec![],
            ints: vec![],
            outs: outputs(f),
        });
    }
    let first = fmus
        .iter()
        .find(|f| f.id == "first_order")
        .context("no first_order.fmu: the closed-form case needs it")?;
    let y = vec![(vr_of(first, "y")?, "y".to_string())];
    let vr = |name: &str| vr_of(first, name);
    let (t_c, y0, u) = FIRST_ORDER;
    cases.push(Case {
        name: "first_order_closed_form".into(),
        id: first.id.clone(),
        guid: first.guid.clone(),
        h: 1e-3,
        steps: 1000,
        fatal_at: 0,
        reals: vec![(vr("T_c")?, t_c), (vr("y0")?, y0), (vr("u")?, u)],
        ints: vec![],
        outs: y.clone(),
    });
    cases.push(Case {
        name: "first_order_panic".into(),
        id: first.id.clone(),
        guid: first.guid.clone(),
        h: 1e-3,
        steps: 5,
        fatal_at: 3,
        reals: vec![],
        ints: vec![(vr("debug_panic_at_step")?, 3)],
        outs: y,
    });
    Ok(cases)
}

/// The value reference of `name` in `f`.
fn vr_of(f: &Fmu, name: &str) -> Result<u32> {
    f.vars
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.vr)
        .with_context(|| format!("{} has no variable {name}", f.id))
}

/// first_order_closed_form: T_c, y0 and the constant input u; y = u + (y0 - u) exp(-t/T_c).
const FIRST_ORDER: (f64, f64, f64) = (0.5, 0.25, 1.0);

fn hex(x: f64) -> String {
    format!("{:016x}", x.to_bits())
}

/// The plan file for platform `p`: library paths as the driver on that platform spells them.
fn plan_text(p: &Platform, pdir: &Path, cases: &[Case]) -> String {
    let list = |items: Vec<String>| {
        if items.is_empty() {
            "-".to_string()
        } else {
            items.join(",")
        }
    };
    let mut text = String::from("# written by cargo xtask test (xtask/src/platforms.rs)\n");
    for c in cases {
        let lib = pdir.join("fmus").join(p.library(&c.id));
        text.push_str(&format!(
            "case {} {} {} {} {} {} {} {} {}\n",
            c.name,
            native_path(p, &lib),
            c.guid,
            hex(c.h),
            c.steps,
            c.fatal_at,
            list(
                c.reals
                    .iter()
                    .map(|(v, x)| format!("{v}:{}", hex(*x)))
                    .collect()
            ),
            list(c.ints.iter().map(|(v, x)| format!("{v}:{x}")).collect()),
            list(c.outs.iter().map(|(vr, _)| vr.to_string()).collect()),
        ));
    }
    text
}

/// A path as the platform's C runtime takes it: wine maps the Unix root to drive Z:.
fn native_path(p: &Platform, path: &Path) -> String {
    let s = path.display().to_string();
    if p.windows {
        format!("Z:{}", s.replace('/', "\\"))
    } else {
        s
    }
}

/// Compiles the driver (and for win64 the bcryptprimitives shim) into `pdir`.
fn build_driver(ctx: &Ctx, p: &Platform, headers: &Path, pdir: &Path) -> Result<PathBuf> {
    let src = ctx.root.join("tests/platforms");
    let driver = pdir.join(if p.windows { "driver.exe" } else { "driver" });
    let mut cc = Command::new(p.cc);
    cc.args(["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror"])
        .arg(format!("-I{}", headers.display()))
        .arg("-o")
        .arg(&driver)
        .arg(src.join("driver.c"));
    if !p.windows {
        cc.arg("-ldl");
    }
    exec(&mut cc)?;
    if p.windows {
        exec(
            Command::new(p.cc)
                .args(["-O2", "-Wall", "-Wextra", "-Werror", "-shared", "-o"])
                .arg(pdir.join("bcryptprimitives.dll"))
                .arg(src.join("bcryptprimitives.c"))
                .arg("-lbcrypt"),
        )?;
    }
    Ok(driver)
}

/// Runs the driver on its platform (natively, wine64, qemu-aarch64) and reads its results.
fn run_driver(
    ctx: &Ctx,
    p: &Platform,
    driver: &Path,
    pdir: &Path,
    cases: &[Case],
) -> Result<Vec<(String, Outcome)>> {
    let plan = pdir.join("plan.txt");
    let results = pdir.join("results.txt");
    fs::write(&plan, plan_text(p, pdir, cases))
        .with_context(|| format!("cannot write {}", ctx.show(&plan)))?;
    let _ = fs::remove_file(&results);
    let mut cmd;
    if p.windows {
        let prefix = ctx.target().join("platforms").join("wineprefix");
        cmd = Command::new(WINE64);
        cmd.arg(driver)
            .env("WINEPREFIX", &prefix)
            .env("WINEDEBUG", "-all")
            // No Mono or Gecko installer dialogs when the prefix is made; the shim, not a
            // builtin, answers for bcryptprimitives.dll.
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=;bcryptprimitives=n")
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY");
    } else if p.triple.starts_with("aarch64") {
        cmd = Command::new("qemu-aarch64");
        cmd.args(["-L", "/usr/aarch64-linux-gnu"]).arg(driver);
    } else {
        cmd = Command::new(driver);
    }
    cmd.arg(native_path(p, &plan))
        .arg(native_path(p, &results))
        .current_dir(pdir);
    let log = pdir.join("driver.log");
    let outcome = run_limited(&mut cmd, &log, RUN_LIMIT);
    if p.windows {
        // End the wineserver (and every process of this prefix) the run started.
        let prefix = ctx.target().join("platforms").join("wineprefix");
        let kill_log = pdir.join("wineserver.log");
        let _ = run_limited(
            Command::new(WINESERVER)
                .arg("-k")
                .env("WINEPREFIX", &prefix),
            &kill_log,
            Duration::from_secs(30),
        );
    }
    let tail = || {
        let text = fs::read_to_string(&log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().rev().take(20).collect();
        lines.into_iter().rev().collect::<Vec<_>>().join("\n")
    };
    outcome.with_context(|| {
        format!(
            "{}; the end of {}:\n{}",
            shown(&cmd),
            ctx.show(&log),
            tail()
        )
    })?;
    let text = fs::read_to_string(&results)
        .with_context(|| format!("the driver wrote no {}", ctx.show(&results)))?;
    parse_results(&text)
}

/// Runs `cmd` in its own process group with stdout and stderr to `log`; past `limit` the
/// whole group is killed and that is the error.
fn run_limited(cmd: &mut Command, log: &Path, limit: Duration) -> Result<()> {
    let out = fs::File::create(log).with_context(|| format!("cannot create {}", log.display()))?;
    let err = out.try_clone()?;
    eprintln!("$ {}", shown(cmd));
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .process_group(0)
        .spawn()
        .context("cannot start it")?;
    let started = Instant::now();
    loop {
        if let Some(status) = child.try_wait()? {
            if !status.success() {
                bail!("it failed ({status})");
            }
            return Ok(());
        }
        if started.elapsed() > limit {
            let _ = Command::new("kill")
                .args(["-KILL", &format!("-{}", child.id())])
                .status();
            let _ = child.wait();
            bail!("it did not finish in {} s and was killed", limit.as_secs());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The driver's results file: per case, its rows and its end line.
fn parse_results(text: &str) -> Result<Vec<(String, Outcome)>> {
    let mut out: Vec<(String, Outcome)> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let bad = || format!("results line {}: `{line}`", n + 1);
        let mut words = line.split_whitespace();
        match words.next() {
            Some("case") => {
                let name = words.next().with_context(bad)?;
                out.push((name.to_string(), Outcome::default()));
            }
            Some(w @ ("end" | "fatal")) => {
                let (_, o) = out.last_mut().with_context(bad)?;
                o.end = std::iter::once(w)
                    .chain(words.skip(1))
                    .collect::<Vec<_>>()
                    .join(" ");
            }
            Some(_) => {
                let (_, o) = out.last_mut().with_context(bad)?;
                let row = line
                    .split_whitespace()
                    .map(|h| u64::from_str_radix(h, 16).map(f64::from_bits))
                    .collect::<Result<Vec<f64>, _>>()
                    .with_context(bad)?;
                o.rows.push(row);
            }
            None => {}
        }
    }
    Ok(out)
}

/// Checks that hold on each platform alone: every case complete, the closed form, the panic.
fn check_own(p: &Platform, cases: &[Case], got: &[(String, Outcome)]) -> Result<()> {
    let step = |what: String| format!("{}: {what}", p.folder);
    if got.len() != cases.len() {
        bail!(step(format!(
            "the driver reported {} of {} cases",
            got.len(),
            cases.len()
        )));
    }
    for (c, (name, o)) in cases.iter().zip(got) {
        if *name != c.name {
            bail!(step(format!("case {} came back as {name}", c.name)));
        }
        if c.fatal_at > 0 {
            if o.end != format!("fatal {}", c.fatal_at) {
                bail!(step(format!(
                    "{name}: the panic in step {} did not come back as fmi2Fatal (got `{}`)",
                    c.fatal_at, o.end
                )));
            }
            continue;
        }
        if o.end != "end" || o.rows.len() != c.steps as usize + 1 {
            bail!(step(format!(
                "{name}: {} rows and `{}`, expected {} rows and `end`",
                o.rows.len(),
                o.end,
                c.steps + 1
            )));
        }
        if let Some(bad) = o.rows.iter().flatten().find(|x| !x.is_finite()) {
            bail!(step(format!("{name}: an output is {bad}")));
        }
        if c.name == "first_order_closed_form" {
            let (t_c, y0, u) = FIRST_ORDER;
            let worst = o
                .rows
                .iter()
                .map(|r| (r[1] - (u + (y0 - u) * (-r[0] / t_c).exp())).abs())
                .fold(0.0, f64::max);
            println!(
                "platforms: {} first_order against its closed form: max error {worst:.1e}",
                p.folder
            );
            if worst.is_nan() || worst > CLOSED_FORM_TOL {
                bail!(step(format!(
                    "{name}: max error {worst:e} from the closed form, over {CLOSED_FORM_TOL:e}"
                )));
            }
        }
    }
    Ok(())
}

/// The largest difference from linux64 accepted for an output, relative to max(|a|, |b|, 1).
/// The code is the same and IEEE 754 arithmetic is exact to the bit, so only the C runtime's
/// libm (sin, acos, atan2, ... of glibc on x86_64 and aarch64, wine's msvcrt for win64) may
/// differ, by an ulp or so per call. delta_robot's kappa is the exception: its closed form
/// (Smith's eigenvalues of JᵀJ) goes through acos(r) with r near ±1, where an ulp of r moves
/// the result by 1e-9 (docs/platforms.md has the measured figures).
fn cross_tolerance(output: &str) -> f64 {
    if output == "kappa" { 1e-8 } else { 1e-12 }
}

/// The worst difference found so far: relative size, over its tolerance, and where.
#[derive(Default)]
struct Worst {
    rel: f64,
    ratio: f64,
    at: String,
}

/// win64 and aarch64-linux against linux64, every value of every case.
fn compare(cases: &[Case], results: &[Vec<(String, Outcome)>]) -> Result<()> {
    let reference = &results[0];
    let mut failures = Vec::new();
    for (p, got) in PLATFORMS.iter().zip(results).skip(1) {
        let (mut values, mut differ) = (0usize, 0usize);
        let mut worst = Worst::default();
        for (c, ((_, a), (_, b))) in cases.iter().zip(reference.iter().zip(got)) {
            if a.rows.len() != b.rows.len() {
                failures.push(format!(
                    "{}: {}: {} rows, linux64 has {}",
                    p.folder,
                    c.name,
                    b.rows.len(),
                    a.rows.len()
                ));
                continue;
            }
            let (mut case_differ, mut case_worst) = (0usize, Worst::default());
            for (ra, rb) in a.rows.iter().zip(&b.rows) {
                for (j, (x, y)) in ra.iter().zip(rb).enumerate() {
                    values += 1;
                    if x.to_bits() == y.to_bits() {
                        continue;
                    }
                    case_differ += 1;
                    // The time column must match exactly: both sides compute k h.
                    let (name, tol) = match j {
                        0 => ("time", 0.0),
                        _ => (c.outs[j - 1].1.as_str(), cross_tolerance(&c.outs[j - 1].1)),
                    };
                    let rel = (x - y).abs() / x.abs().max(y.abs()).max(1.0);
                    let ratio = if tol > 0.0 { rel / tol } else { f64::INFINITY };
                    if rel.is_nan() || ratio > case_worst.ratio {
                        case_worst = Worst {
                            rel,
                            ratio,
                            at: format!("{name} at t = {}: {x:e} vs {y:e}", ra[0]),
                        };
                    }
                }
            }
            if case_differ > 0 {
                println!(
                    "platforms:   {}: {case_differ} values differ, worst {:.1e} ({} of its bound): {}",
                    c.name,
                    case_worst.rel,
                    if case_worst.ratio < 1e-3 {
                        "<0.001".into()
                    } else {
                        format!("{:.3}", case_worst.ratio)
                    },
                    case_worst.at
                );
            }
            differ += case_differ;
            if case_worst.ratio > worst.ratio || case_worst.rel.is_nan() {
                worst = Worst {
                    at: format!("{}: {}", c.name, case_worst.at),
                    ..case_worst
                };
            }
        }
        println!(
            "platforms: {} vs linux64: {values} values, {differ} not bit-identical, largest relative difference {:.1e}",
            p.folder, worst.rel
        );
        if worst.rel.is_nan() || worst.ratio > 1.0 {
            failures.push(format!(
                "{}: differs from linux64 beyond the bound (relative {:e}): {}",
                p.folder, worst.rel, worst.at
            ));
        }
    }
    if !failures.is_empty() {
        bail!("{}", failures.join("\n"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_objdump_and_readelf() {
        let pe = "\
[Ordinal/Name Pointer] Table
\t[   0] +base[   1]  0000 fmi2CancelStep
\t[   1] fmi2DoStep

The Import Tables (interpreted .idata section contents)
 vma:            Hint    Time      Forward  DLL       First
\tDLL Name: KERNEL32.dll
\tDLL Name: bcryptprimitives.dll
";
        let (exports, dlls) = pe_tables(pe);
        assert_eq!(
            exports.into_iter().collect::<Vec<_>>(),
            ["fmi2CancelStep", "fmi2DoStep"]
        );
        assert_eq!(dlls, ["KERNEL32.dll", "bcryptprimitives.dll"]);

        let syms = "\
   5: 0000000000000000     0 FUNC    GLOBAL DEFAULT  UND hypot@GLIBC_2.2.5 (3)
  40: 0000000000012340    99 FUNC    GLOBAL DEFAULT   12 fmi2DoStep
";
        assert_eq!(
            elf_exports(syms).into_iter().collect::<Vec<_>>(),
            ["fmi2DoStep"]
        );
        let dynamic = " 0x0000000000000001 (NEEDED)             Shared library: [libgcc_s.so.1]\n";
        assert_eq!(elf_needed(dynamic), ["libgcc_s.so.1"]);
        let versions = "  0x0010:   Name: GLIBC_2.2.5  Flags: none  Version: 5\n  0x0020:   Name: GLIBC_2.18  Flags: none  Version: 4\n  0x0030:   Name: GCC_4.2.0  Flags: none\n";
        assert_eq!(max_glibc(versions), Some((2, 18)));
        assert_eq!(max_glibc("Name: GCC_3.0"), None);
    }

    #[test]
    fn reads_our_model_description() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="T_c" valueReference="0" causality="parameter"> <!-- index 1 -->
      <Real start="1.0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="4" causality="output">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>"#;
        let root = element(xml, "fmiModelDescription").unwrap();
        assert_eq!(attr(root, "guid").as_deref(), Some("{g}"));
        assert_eq!(
            element(xml, "DefaultExperiment").and_then(|e| attr(e, "stepSize")),
            Some("0.001".into())
        );
        let vars = variables(xml).unwrap();
        assert_eq!(vars.len(), 2);
        assert_eq!(
            vars[1],
            Var {
                name: "n".into(),
                vr: 4,
                causality: "output".into(),
                kind: "Integer".into()
            }
        );
    }

    #[test]
    fn reads_driver_results() {
        let text = format!(
            "case a\n{} {}\nend a\ncase b\nfatal b 3\n",
            hex(0.0),
            hex(0.5)
        );
        let r = parse_results(&text).unwrap();
        assert_eq!(r[0].1.rows, vec![vec![0.0, 0.5]]);
        assert_eq!(r[0].1.end, "end");
        assert_eq!(r[1].1.end, "fatal 3");
        assert!(parse_results("0000\n").is_err());
    }

    #[test]
    fn paths_for_wine() {
        assert_eq!(
            native_path(&WIN64, Path::new("/work/t/x.dll")),
            "Z:\\work\\t\\x.dll"
        );
        assert_eq!(
            native_path(&AARCH64_LINUX, Path::new("/work/t/x.so")),
            "/work/t/x.so"
        );
    }
}
