//! `cargo xtask test`: everything CI runs, in order, with the time each phase took.
//!
//! The FMUs are packaged first because pytest loads them and the Rust integration tests are
//! pointed at them ($MRSIM_TEST_FMUS, fmu_packaging::testing); the platform tests come last,
//! as they need the FMI headers of the venv's fmpy.

use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};

use crate::cross::{self, Need};
use crate::util::exec;
use crate::{Ctx, fmus, platforms, python, setup, slurm};

pub fn run(ctx: &Ctx) -> Result<()> {
    let mut python = PathBuf::new();
    let mut browser = PathBuf::new();
    let mut phases: Vec<(&str, Duration)> = Vec::new();
    let mut phase = |name: &'static str, f: &mut dyn FnMut() -> Result<()>| -> Result<()> {
        let start = Instant::now();
        let result = f();
        phases.push((name, start.elapsed()));
        result.with_context(|| format!("phase `{name}` failed"))
    };
    let result = (|| {
        phase("setup", &mut setup::check)?;
        phase("cross toolchain", &mut || cross::require(Need::Test))?;
        phase("fmus", &mut || build(ctx))?;
        phase("cargo test", &mut || {
            // On the three-platform FMUs just packaged, as shipped; without the variable the
            // tests would build and package native copies of their own (target/test-fmus).
            exec(
                with_env(ctx, Command::new(&ctx.cargo).args(["test", "--workspace"]))
                    .env(fmu_packaging::testing::DIR_VARIABLE, ctx.fmu_dir()),
            )
        })?;
        // A sweep as a Slurm job array against the same sweep run locally (docs/sweeps.md).
        phase("slurm", &mut || slurm::run(ctx))?;
        phase("venv", &mut || setup::venv(ctx).map(|p| python = p))?;
        phase("wheel", &mut || python::wheel(ctx, &python).map(drop))?;
        phase("browser", &mut || setup::chromium().map(|b| browser = b))?;
        // -rs: each skipped test prints its reason (OMSimulator cannot be had here).
        phase("pytest", &mut || {
            exec(
                with_env(
                    ctx,
                    Command::new(&python).args(["-m", "pytest", "tests/interop", "-q", "-rs"]),
                )
                .env("CHROMIUM", &browser),
            )
        })?;
        phase("platforms", &mut || platforms::run(ctx, &python))
    })();
    let total: Duration = phases.iter().map(|(_, d)| *d).sum();
    let times: Vec<String> = phases
        .iter()
        .map(|(n, d)| format!("{n} {:.1}s", d.as_secs_f64()))
        .collect();
    let verdict = if result.is_ok() { "passed" } else { "FAILED" };
    println!(
        "xtask test {verdict} in {:.1}s: {}",
        total.as_secs_f64(),
        times.join(", ")
    );
    result
}

/// The FMUs and systems, plus the mrsim binary the interop tests drive.
pub fn build(ctx: &Ctx) -> Result<()> {
    fmus::run(ctx)?;
    if mrsim_bin(ctx).is_some() {
        exec(
            Command::new(&ctx.cargo)
                .args(["build", "--release", "-p", "mrsim"])
                .current_dir(&ctx.root),
        )?;
    }
    Ok(())
}

/// target/release/<mrsim's bin>, when the mrsim crate has a binary target.
pub fn mrsim_bin(ctx: &Ctx) -> Option<PathBuf> {
    let bin = ctx
        .meta
        .packages
        .iter()
        .find(|p| p.name == "mrsim")?
        .target("bin")?;
    Some(ctx.target().join("release").join(&bin.name))
}

/// Runs from the root with FMU_DIR (packaged FMUs) and MRSIM (the master's binary) set.
pub fn with_env<'a>(ctx: &Ctx, cmd: &'a mut Command) -> &'a mut Command {
    cmd.current_dir(&ctx.root).env("FMU_DIR", ctx.fmu_dir());
    if let Some(bin) = mrsim_bin(ctx) {
        cmd.env("MRSIM", bin);
    }
    cmd
}
