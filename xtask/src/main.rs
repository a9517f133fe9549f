//! `cargo xtask <task>`: the build steps cargo cannot express (see matklad's cargo-xtask).
//!
//! One module per task; this file only parses the command line and dispatches.

mod bench;
mod cross;
mod demo;
mod fmus;
mod platforms;
mod python;
mod setup;
mod slurm;
mod ssp;
mod sweep_demo;
mod test;
mod util;

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use fmu_packaging::meta::Metadata;

const USAGE: &str = "\
usage: cargo xtask <task>

tasks:
  fmus       check the set-up, build every FMU crate for linux64, win64 and aarch64-linux
             (profile fmu, in target/cross), package target/fmus/<name>.fmu and
             target/fmus/<system>.ssp for each fmus/systems/*.ssd
  test       fmus, then `cargo test --workspace`, then a sweep as a Slurm job array
             (slurm-test), then the Python package's wheel (maturin,
             installed into .venv) and the Python interop tests (pytest in .venv), then the
             platform tests (binary checks, win64 under wine64, aarch64-linux
             under qemu-aarch64)
  platforms  fmus, then the platform tests alone
  demo       build everything (release) and run the demo
  bench      [--quick] [--sweep] [--recording] time mrsim against FMPy and libcosim
             (release), the cost of recording, and `mrsim sweep run` at --jobs 1 and 2;
             target/bench/results.json. --recording: only part (f), CSV and Parquet, on the
             FMUs already packaged (target/bench/recording.md); --sweep: only part (e), the
             sweep (target/bench/sweep.md)
  slurm-test the `slurm` phase of `test` alone: a single-node Slurm (slurm-wlm and munge,
             installed when missing) runs a sweep as a job array; its table must equal the
             local run's (docs/sweeps.md)
  sweep-demo robotenis Monte Carlo (4 ball speeds x 16 camera noise seeds, 3 s each):
             target/sweep-demo/summary.csv and a plot of tracking error against speed
  help       print this message

exit codes: 0 done, 1 a step failed, 2 the machine lacks something (the message says what)";

/// A missing prerequisite the user must fix: exit code 2 instead of 1.
#[derive(Debug)]
pub struct SetupError(pub String);

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SetupError {}

/// What every task needs: where the workspace is, which cargo, where it builds.
pub struct Ctx {
    pub root: PathBuf,
    pub cargo: OsString,
    pub meta: Metadata,
}

impl Ctx {
    fn new() -> Result<Ctx> {
        let root = project_root();
        // `cargo run` tells us which cargo started us; prefer it over whatever is on PATH.
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let meta = Metadata::read(&cargo, &root)?;
        Ok(Ctx { root, cargo, meta })
    }

    /// The target dir cargo really uses (CARGO_TARGET_DIR, config, or <root>/target).
    pub fn target(&self) -> &Path {
        &self.meta.target_dir
    }

    /// target/fmus: where packaged .fmu and .ssp files go.
    pub fn fmu_dir(&self) -> PathBuf {
        self.target().join("fmus")
    }

    /// A path relative to the root when it is inside it, for shorter messages.
    pub fn show(&self, path: &Path) -> String {
        path.strip_prefix(&self.root)
            .unwrap_or(path)
            .display()
            .to_string()
    }
}

fn project_root() -> PathBuf {
    // xtask/ sits directly under the workspace root.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

fn dispatch(args: &[String]) -> Result<()> {
    let task = args.first().map(String::as_str).unwrap_or("help");
    let bench_flag = |a: &&String| {
        task == "bench" && ["--quick", "--sweep", "--recording"].contains(&a.as_str())
    };
    if let Some(extra) = args[args.len().min(1)..].iter().find(|a| !bench_flag(a)) {
        anyhow::bail!(SetupError(format!(
            "unexpected argument `{extra}`\n\n{USAGE}"
        )));
    }
    match task {
        "help" | "-h" | "--help" => {
            println!("{USAGE}");
            Ok(())
        }
        "fmus" => {
            let ctx = Ctx::new()?;
            setup::check()?;
            fmus::run(&ctx).map(drop)
        }
        "test" => test::run(&Ctx::new()?),
        "platforms" => {
            let ctx = Ctx::new()?;
            setup::check()?;
            cross::require(cross::Need::Test)?;
            fmus::run(&ctx)?;
            platforms::run(&ctx, &setup::venv(&ctx)?)
        }
        "demo" => demo::run(&Ctx::new()?),
        "bench" if args.iter().any(|a| a == "--recording") => bench::run_recording(&Ctx::new()?),
        "bench" => bench::run(
            &Ctx::new()?,
            args.iter().any(|a| a == "--quick"),
            args.iter().any(|a| a == "--sweep"),
        ),
        "slurm-test" => slurm::run(&Ctx::new()?),
        "sweep-demo" => sweep_demo::run(&Ctx::new()?),
        other => anyhow::bail!(SetupError(format!("unknown task `{other}`\n\n{USAGE}"))),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match dispatch(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            let setup = err
                .chain()
                .any(|e| e.downcast_ref::<SetupError>().is_some());
            ExitCode::from(if setup { 2 } else { 1 })
        }
    }
}
