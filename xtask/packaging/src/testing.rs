//! The packaged FMUs and systems that tests load, built on demand, so that a plain
//! `cargo test --workspace` passes on a fresh clone.
//!
//! [`fmu`] and [`system`] return paths in one folder:
//! - `$MRSIM_TEST_FMUS` when set: used as it is, nothing is built. `cargo xtask test` sets it to
//!   target/fmus, so its `cargo test` phase runs on the three-platform FMUs it just shipped.
//! - otherwise `<target dir>/test-fmus` (the target dir of `cargo metadata`: CARGO_TARGET_DIR,
//!   `build.target-dir`, or target/): the FMU crates are built for this machine only
//!   (`cargo build --release --lib`: binaries/linux64 on this machine) and packaged there, an
//!   .fmu (and its FMI 3.0 twin fmi3/<name>.fmu, same binary) when it is missing or older
//!   than its library, an .ssp when it is missing or older
//!   than its .ssd or one of its FMUs. target/fmus, what `cargo xtask fmus` ships, is never
//!   written.
//!
//! The work is done once per process (a `OnceLock`: parallel tests of one binary wait for one
//! build). Test binaries running at the same time cannot corrupt each other: cargo's lock
//! serialises their builds and every archive is renamed into place whole. `cargo build` inside
//! a running `cargo test` on the same target dir does not block: cargo releases its build
//! directory lock before it runs the test binaries (checked with cargo 1.95).

use std::ffi::OsString;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use anyhow::{Context, Result, bail};

use crate::is_newer;
use crate::meta::Metadata;
use crate::platform::{AARCH64_LINUX, LINUX64, Platform};
use crate::ssp::{self, System};

/// The platform the tests run on, whose binaries they package (Linux only, like the rest).
const NATIVE: &Platform = if cfg!(target_arch = "aarch64") {
    &AARCH64_LINUX
} else {
    &LINUX64
};

/// The variable naming a folder of already packaged FMUs and systems to test instead.
pub const DIR_VARIABLE: &str = "MRSIM_TEST_FMUS";

/// `<name>.fmu` (a modelIdentifier: first_order, delta_robot, ...), packaged; panics saying
/// why when it cannot be had.
pub fn fmu(name: &str) -> PathBuf {
    try_fmu(name).unwrap_or_else(|why| panic!("{why}"))
}

/// `<name>.ssp`, fmus/systems/<name>.ssd packaged with its FMUs; panics saying why when it
/// cannot be had.
pub fn system(name: &str) -> PathBuf {
    try_file(&format!("{name}.ssp")).unwrap_or_else(|why| panic!("{why}"))
}

/// The FMI 3.0 archive `fmi3/<name>.fmu` (the same binary as [`fmu`]'s), packaged; panics
/// saying why when it cannot be had.
pub fn fmu3(name: &str) -> PathBuf {
    try_file(&format!("fmi3/{name}.fmu")).unwrap_or_else(|why| panic!("{why}"))
}

/// [`fmu`], with the reason as an error instead of a panic.
pub fn try_fmu(name: &str) -> Result<PathBuf, String> {
    try_file(&format!("{name}.fmu"))
}

/// The folder [`fmu`] and [`system`] read, prepared; or why it could not be.
pub fn folder() -> Result<&'static Path, &'static str> {
    static FOLDER: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    FOLDER
        .get_or_init(|| prepare().map_err(|e| format!("{e:#}")))
        .as_ref()
        .map(PathBuf::as_path)
        .map_err(String::as_str)
}

fn try_file(name: &str) -> Result<PathBuf, String> {
    let dir = folder().map_err(|why| format!("{name} for the tests: {why}"))?;
    let path = dir.join(name);
    if path.is_file() {
        return Ok(path);
    }
    Err(match std::env::var_os(DIR_VARIABLE) {
        Some(_) => format!(
            "{} is missing (${DIR_VARIABLE} names {}): run `cargo xtask fmus`, or unset \
             {DIR_VARIABLE} to have the tests build their own",
            path.display(),
            dir.display()
        ),
        None => format!(
            "{} is missing: {name} is neither an FMU crate (fmus/<name>, cdylib) nor a \
             system (fmus/systems/<name>.ssd) of this workspace",
            path.display()
        ),
    })
}

fn prepare() -> Result<PathBuf> {
    if let Some(dir) = std::env::var_os(DIR_VARIABLE) {
        return Ok(dir.into());
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    // cargo sets CARGO for the processes it runs, tests included: the same toolchain builds.
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| OsString::from("cargo"));
    let meta = Metadata::read(&cargo, &root)?;
    let crates = meta.fmu_crates()?;
    let release = meta.target_dir.join("release");
    let dir = meta.target_dir.join("test-fmus");

    let mut build = Command::new(&cargo);
    build
        .current_dir(&meta.root)
        .args(["build", "--release", "--lib"]);
    for c in &crates {
        build.args(["-p", &c.package]);
    }
    let status = build
        .status()
        .with_context(|| format!("cannot start {}", cargo.display()))?;
    if !status.success() {
        bail!(
            "building the FMU crates failed ({status}): `cargo build --release --lib -p {}` \
             says why",
            crates
                .iter()
                .map(|c| c.package.as_str())
                .collect::<Vec<_>>()
                .join(" -p ")
        );
    }

    fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    for c in &crates {
        let so = release.join(NATIVE.library(&c.id));
        let out = dir.join(format!("{}.fmu", c.id));
        let out3 = dir.join("fmi3").join(format!("{}.fmu", c.id));
        if is_newer(&out, &so) && is_newer(&out3, &so) {
            continue;
        }
        let binary = fs::read(&so).with_context(|| format!("cannot read {}", so.display()))?;
        crate::fmu::package3(
            &out3,
            &c.id,
            vec![(NATIVE.fmu_entry3(&c.id), binary.clone())],
            &so,
        )
        .with_context(|| format!("packaging {} failed", out3.display()))?;
        // Scheduled Execution only: no FMI 2.0 interface, the FMI 3.0 archive is both.
        if crate::fmu::fmi3_only(&so)? {
            // Renamed into place whole, as every archive (module doc).
            let part = out.with_extension("fmu.part");
            fs::copy(&out3, &part)
                .and_then(|_| fs::rename(&part, &out))
                .with_context(|| format!("cannot write {}", out.display()))?;
            continue;
        }
        crate::fmu::package(&out, &c.id, vec![(NATIVE.fmu_entry(&c.id), binary)], &so)
            .with_context(|| format!("packaging {} failed", out.display()))?;
    }
    let ids: Vec<&str> = crates.iter().map(|c| c.id.as_str()).collect();
    for ssd in ssp::systems(&meta.root) {
        let system = System::read(&ssd)?;
        let out = dir.join(format!("{}.ssp", system.name));
        let current =
            is_newer(&out, &ssd) && system.fmus.iter().all(|f| is_newer(&out, &dir.join(f)));
        if !current {
            system.package(&ids, &dir, &out)?;
        }
    }
    Ok(dir)
}
