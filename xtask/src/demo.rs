//! `cargo xtask demo`: build everything (release), package, and run one showcase.
//!
//! The showcase is one function; `DEMO` names it. When fmus/systems/robotenis.ssd exists, add
//! a `robotenis` function that runs `mrsim run target/fmus/robotenis.ssp` and point `DEMO` at it.

use std::fs;
use std::process::Command;

use anyhow::{Context, Result};

use crate::util::exec;
use crate::{Ctx, fmus, setup};

/// The showcase that `cargo xtask demo` runs after building.
const DEMO: fn(&Ctx) -> Result<()> = first_order;

pub fn run(ctx: &Ctx) -> Result<()> {
    setup::check()?;
    let mut build = Command::new(&ctx.cargo);
    build
        .args(["build", "--release", "--workspace", "--exclude", "xtask"])
        .current_dir(&ctx.root);
    exec(&mut build).context("building the workspace (release) failed")?;
    // Built above with the whole workspace; a build of the FMU crates alone would resolve
    // dependency features differently and recompile them.
    fmus::package_all(ctx)?;
    DEMO(ctx)
}

/// first_order.fmu through FMPy: y(t) against the closed form 2 + (1 - 2) exp(-t / 0.5).
fn first_order(ctx: &Ctx) -> Result<()> {
    let python = setup::venv(ctx)?;
    let fmu = ctx.fmu_dir().join("first_order.fmu");
    // A file rather than `-c`, so the echoed command line stays one line.
    let script = ctx.target().join("xtask").join("demo_first_order.py");
    fs::create_dir_all(script.parent().unwrap_or(ctx.target()))
        .and_then(|()| fs::write(&script, include_str!("demo_first_order.py")))
        .with_context(|| format!("cannot write {}", ctx.show(&script)))?;
    let mut cmd = Command::new(python);
    cmd.arg(&script).arg(&fmu).current_dir(&ctx.root);
    exec(&mut cmd).context("the first_order demo failed")
}
