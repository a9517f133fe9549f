//! A tiny FMU written in C and compiled here with `cc` (skipped when no C compiler is found):
//! the C logger shim (printf arguments, long messages), NULL from fmi2Instantiate, a missing
//! symbol, and the status policy (Warning passes; Discard, Error, Fatal, bad values fail).

#[path = "load_util.rs"]
mod util;

use std::path::{Path, PathBuf};
use std::process::Command;

use mrsim::fmu::FmuError;
use mrsim::load::{LoadError, load};
use mrsim::unit::Status;
use util::*;

const C_FMU: &str = concat!(
    include_str!("c/fmi2_min.h"),
    r#"
#include <stdlib.h>
#include <string.h>
typedef struct { const fmi2CallbackFunctions *cb; char name[64]; double t; } Inst;
static int live = 0;
#define LOG(i, st, cat, ...) (i)->cb->logger((i)->cb->componentEnvironment, (i)->name, st, cat, __VA_ARGS__)

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
  if (strcmp(name, "refuse") == 0) {
    cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
               "refusing instance %s: code %d, resources %s", name, 42, res);
    return NULL;
  }
  Inst *i = cb->allocateMemory(1, sizeof(Inst));
  i->cb = cb;
  strncpy(i->name, name, 63);
  live++;
  return i;
}
void fmi2FreeInstance(fmi2Component c) { Inst *i = c; live--; i->cb->freeMemory(i); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, double b, double t0, fmi2Boolean d, double e) { return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, double *v) {
  Inst *i = c;
  for (size_t k = 0; k < n; k++) v[k] = vr[k] == 0 ? i->t : (double)live;
  return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, const double *v) { return fmi2OK; }
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, int *v) {
  for (size_t k = 0; k < n; k++) v[k] = 7;
  return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, const int *v) { return fmi2OK; }
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Boolean *v) {
  for (size_t k = 0; k < n; k++) v[k] = (int)(vr[k] % 2);
  return fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Boolean *v) { return fmi2OK; }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2String *v) { return fmi2OK; }
#ifndef NO_DOSTEP
fmi2Status fmi2DoStep(fmi2Component c, double t, double h, fmi2Boolean no) {
  Inst *i = c;
  if (h > 1.0) { LOG(i, fmi2Error, "logStatusError", "step size %g > %d at t=%g", h, 1, t); return fmi2Error; }
  if (h == 0.5) { LOG(i, fmi2Fatal, "logStatusFatal", "fatal: %s", "boom"); return fmi2Fatal; }
  if (h == 0.25) { LOG(i, fmi2Warning, "logStatusWarning", "careful: %.2f", h); i->t = t + h; return fmi2Warning; }
  if (h == 0.125) { char big[3001]; memset(big, 'x', 3000); big[3000] = 0;
                    LOG(i, fmi2Discard, "logStatusDiscard", "long %s end", big); return fmi2Discard; }
  if (h == 0.0625) return (fmi2Status)17;
  i->t = t + h;
  return fmi2OK;
}
#endif
"#
);

/// Builds cfmu.fmu in `dir` (with `-D<define>` if given); None without a C compiler.
fn c_fmu(dir: &Path, file: &str, define: Option<&str>) -> Option<PathBuf> {
    let src = dir.join("cfmu.c");
    std::fs::write(&src, C_FMU).expect("write c");
    let so = dir.join(format!("{file}.so"));
    let mut cmd = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()));
    cmd.args(["-shared", "-fPIC", "-O0", "-o"])
        .arg(&so)
        .arg(&src);
    if let Some(d) = define {
        cmd.arg(format!("-D{d}"));
    }
    match cmd.status() {
        Ok(s) if s.success() => {}
        other => {
            eprintln!("skipped: no working C compiler ({other:?})");
            return None;
        }
    }
    let bin = std::fs::read(&so).expect("read so");
    let xml = md(
        "cfmu",
        r#"canHandleVariableCommunicationStepSize="true""#,
        "",
        &[
            var("t", 0, "output", "Real"),
            var("live", 1, "output", "Real"),
            var("s", 2, "parameter", "String"),
        ],
        "",
    );
    let p = dir.join(file);
    write_zip(
        &p,
        &[
            ("modelDescription.xml", Entry::File(xml.as_bytes())),
            ("binaries/linux64/cfmu.so", Entry::File(&bin)),
        ],
    );
    Some(p)
}

fn two(dir: &Path, fmu: &Path, names: [&str; 2]) -> PathBuf {
    let src = fmu.to_string_lossy().into_owned();
    let p = dir.join("two.ssd");
    std::fs::write(
        &p,
        ssd(&[(names[0], &src, ""), (names[1], &src, "")], &[], ""),
    )
    .expect("ssd");
    p
}

#[test]
fn status_policy_and_messages() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "cfmu.fmu", None) else {
        return;
    };
    let mut l = load(
        &two(d.path(), &fmu, ["a", "b"]),
        &["a.s=hello".parse().expect("p")],
    )
    .expect("load");
    assert_eq!(
        l.system.components[0].parameters.len(),
        1,
        "String parameters are set by the runner, like the others"
    );
    l.units[0]
        .set_string(&[2], &["hello"])
        .expect("fmi2SetString");
    let mut v = [0.0; 2];
    l.units[0].get_real(&[0, 1], &mut v).expect("get");
    assert_eq!(v[1], 2.0, "two live instances");
    let mut b = [true; 70];
    let vrs: Vec<u32> = (0..70).collect();
    l.units[0]
        .get_boolean(&vrs, &mut b)
        .expect("booleans in chunks");
    assert!(b.iter().enumerate().all(|(k, x)| *x == (k % 2 == 1)));
    l.units[0].set_boolean(&vrs, &b).expect("set booleans");
    let u = &mut l.units[0];
    u.enter_initialization(0.0, Some(10.0)).expect("init");
    u.exit_initialization().expect("exit");
    u.do_step(0.0, 0.25).expect("fmi2Warning passes");
    let e = u.do_step(0.25, 0.125).expect_err("discard");
    println!("{e}");
    assert_eq!(e.status, Status::Discard);
    assert!(
        e.message.starts_with("long xxx") && e.message.contains("x end; "),
        "long message kept whole"
    );
    assert!(
        e.message.ends_with(
            "the FMU does not export fmi2GetBooleanStatus, so mrsim takes it as not terminated"
        ),
        "{e}"
    );
    let e = u.do_step(0.25, 0.0625).expect_err("bad status");
    println!("{e}");
    assert!(e.message.contains("status value 17"), "{e}");
    let e = l.units[1].do_step(0.0, 2.0).expect_err("error");
    println!("{e}");
    assert_eq!(
        (e.status, e.component.as_str(), e.function, e.time),
        (Status::Error, "b", "fmi2DoStep", 0.0)
    );
    assert!(
        e.message.contains("step size 2 > 1 at t=0"),
        "printf arguments formatted: {e}"
    );
    let e = l.units[1]
        .do_step(0.0, 0.1)
        .expect_err("no call after fmi2Error");
    assert!(e.message.contains("returned fmi2Error earlier"), "{e}");
    l.units[1]
        .terminate()
        .expect("terminate after error is skipped");
    drop(l);
}

#[test]
fn fatal_poisons_every_instance_of_the_fmu() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "cfmu.fmu", None) else {
        return;
    };
    let mut l = load(&two(d.path(), &fmu, ["a", "b"]), &[]).expect("load");
    let e = l.units[0].do_step(0.0, 0.5).expect_err("fatal");
    println!("{e}");
    assert_eq!(e.status, Status::Fatal);
    assert!(e.message.contains("fatal: boom"), "{e}");
    let mut v = [0.0];
    let e = l.units[1]
        .get_real(&[0], &mut v)
        .expect_err("other instance refused");
    assert_eq!(e.status, Status::Fatal);
    assert!(l.units[1].terminate().is_ok());
    drop(l); // no fmi2FreeInstance, library kept mapped: must not crash
}

#[test]
fn free_instance_on_drop() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "cfmu.fmu", None) else {
        return;
    };
    let mut l = load(&two(d.path(), &fmu, ["a", "b"]), &[]).expect("load");
    let b = l.units.pop().expect("b");
    drop(b);
    let mut v = [0.0];
    l.units[0].get_real(&[1], &mut v).expect("get");
    assert_eq!(v[0], 1.0, "b was freed");
}

#[test]
fn instantiate_null_names_component_and_message() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "cfmu.fmu", None) else {
        return;
    };
    let e = load(&two(d.path(), &fmu, ["ok", "refuse"]), &[]).expect_err("NULL");
    println!("{e}");
    assert!(
        matches!(&e, LoadError::Fmu(FmuError::Instantiate { component, .. }) if component == "refuse"),
        "{e:?}"
    );
    let s = e.to_string();
    assert!(
        s.contains(
            "fmi2Instantiate returned NULL: refusing instance refuse: code 42, resources file:///"
        ),
        "{s}"
    );
}

#[test]
fn missing_symbol_is_named() {
    let d = tempfile::tempdir().expect("tmp");
    let Some(fmu) = c_fmu(d.path(), "nostep.fmu", Some("NO_DOSTEP")) else {
        return;
    };
    let e = load(&fmu, &[]).expect_err("no fmi2DoStep");
    println!("{e}");
    assert!(
        matches!(
            e,
            LoadError::Fmu(FmuError::Symbol {
                symbol: "fmi2DoStep",
                ..
            })
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("cfmu.so"), "{e}");
}
