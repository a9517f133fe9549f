//! `cargo xtask fmus`: build every FMU crate for every platform and zip each into
//! target/fmus/<name>.fmu (FMI 2.0) and target/fmus/fmi3/<name>.fmu (FMI 3.0, the same
//! binaries under binaries/x86_64-linux, x86_64-windows, aarch64-linux).
//!
//! An FMU crate is a workspace member under fmus/ whose lib crate-type includes cdylib (the kit
//! and fmus/support are plain rlibs, not FMUs); the cdylib's name is the modelIdentifier. Each
//! .fmu holds one binary per platform of `PLATFORMS` (binaries/linux64, binaries/win64,
//! binaries/aarch64-linux) and one modelDescription.xml: the linux64 library exports
//! `fmu_kit_model_description` and `fmu_kit_documentation_html`, so the XML always comes from
//! the code that was just built, and the same code gives every platform the same GUID (the
//! platform tests instantiate each binary with it). The packaging itself is the crate
//! fmu-packaging (xtask/packaging), which the tests use too.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmu_packaging::platform::{LINUX64, PLATFORMS};

use crate::cross::{self, CrossBuild, Need};
use crate::util::size;
use crate::{Ctx, ssp};

pub use fmu_packaging::meta::FmuCrate;

/// One platform binary must fit in this (issue 17: stripped, no debug info, size-conscious).
/// Was 1 MB until the fmu-kit table rewrite (issue 15) took the win64 DLLs to 1.01-1.03 MB.
pub const MAX_BINARY_BYTES: u64 = 1_250_000;
/// One .fmu with all its binaries must fit in this.
pub const MAX_FMU_BYTES: u64 = 1_500_000;

/// Builds every FMU crate for every platform, packages them, then every system; returns the
/// files written.
pub fn run(ctx: &Ctx) -> Result<Vec<PathBuf>> {
    cross::require(Need::Build)?;
    let crates = fmu_crates(ctx)?;
    for p in PLATFORMS {
        cross::build(ctx, p, &crates)?;
    }
    package_all(ctx)
}

/// Packages the FMU crates already built in target/cross, then every system.
pub fn package_all(ctx: &Ctx) -> Result<Vec<PathBuf>> {
    let crates = fmu_crates(ctx)?;
    let out_dir = ctx.fmu_dir();
    fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create {}", ctx.show(&out_dir)))?;
    // One broken FMU must not hold back the others: package all, then report every failure.
    let mut written = Vec::new();
    let mut failures = Vec::new();
    let mut rows = Vec::new();
    for c in &crates {
        let fmu = out_dir.join(format!("{}.fmu", c.id));
        let fmu3 = out_dir.join("fmi3").join(format!("{}.fmu", c.id));
        match package(ctx, &c.id, &fmu, &fmu3) {
            Ok(sizes) => {
                written.push(fmu);
                written.push(fmu3);
                rows.push((c.id.as_str(), sizes));
            }
            Err(err) => {
                // A stale copy from an earlier run would be tested as if it were current.
                let _ = fs::remove_file(&fmu);
                let _ = fs::remove_file(&fmu3);
                failures.push(format!("packaging {} failed: {err:#}", ctx.show(&fmu)));
            }
        }
    }
    if failures.is_empty() {
        let ids: Vec<&str> = crates.iter().map(|c| c.id.as_str()).collect();
        written.extend(ssp::run(ctx, &ids)?);
    }

    print_sizes(&rows);
    for file in &written {
        let bytes = fs::metadata(file)
            .with_context(|| format!("cannot stat {}", ctx.show(file)))?
            .len();
        println!("{:>10}  {}", size(bytes), ctx.show(file));
        if file.extension().is_some_and(|e| e == "fmu") && bytes > MAX_FMU_BYTES {
            failures.push(format!(
                "{} is {}, over the {} limit for one FMU with all its binaries",
                ctx.show(file),
                size(bytes),
                size(MAX_FMU_BYTES)
            ));
        }
    }
    if !failures.is_empty() {
        bail!("{}", failures.join("\n"));
    }
    Ok(written)
}

/// The sizes of one FMU: each platform binary (in `PLATFORMS` order), then the .fmu.
type Sizes = (Vec<u64>, u64);

/// The per-FMU table (README, "Platforms"), in bytes as util::size shows them.
fn print_sizes(rows: &[(&str, Sizes)]) {
    let mut head = format!("{:<22}", "FMU");
    for p in PLATFORMS {
        head.push_str(&format!("{:>15}", p.folder));
    }
    println!("{head}{:>12}", ".fmu");
    for (id, (binaries, fmu)) in rows {
        let mut line = format!("{id:<22}");
        for b in binaries {
            line.push_str(&format!("{:>15}", size(*b)));
        }
        println!("{line}{:>12}", size(*fmu));
    }
}

/// The workspace members under fmus/ with a cdylib lib target, sorted by name.
pub fn fmu_crates(ctx: &Ctx) -> Result<Vec<FmuCrate>> {
    ctx.meta.fmu_crates()
}

/// Writes `fmu` from the built binaries: modelDescription.xml, one binary per platform, the
/// documentation; and `fmu3`, the FMI 3.0 archive of the same binaries (one library exports
/// both APIs). Every binary must exist and fit in MAX_BINARY_BYTES.
fn package(ctx: &Ctx, id: &str, fmu: &Path, fmu3: &Path) -> Result<Sizes> {
    let mut entries = Vec::new();
    let mut entries3 = Vec::new();
    let mut sizes = Vec::new();
    for p in PLATFORMS {
        let lib = p.built(ctx, id);
        let binary = fs::read(&lib).with_context(|| {
            format!(
                "{}: no binary: cannot read {} (step: cross build)",
                p.folder,
                ctx.show(&lib)
            )
        })?;
        let bytes = binary.len() as u64;
        if bytes > MAX_BINARY_BYTES {
            bail!(
                "{}: {} is {}, over the {} limit for one platform binary",
                p.folder,
                ctx.show(&lib),
                size(bytes),
                size(MAX_BINARY_BYTES)
            );
        }
        sizes.push(bytes);
        entries3.push((p.fmu_entry3(id), binary.clone()));
        entries.push((p.fmu_entry(id), binary));
    }
    let so = LINUX64.built(ctx, id);
    let packed3 = fmu_packaging::fmu::package3(fmu3, id, entries3, &so)?;
    // A Scheduled Execution-only FMU has no FMI 2.0 interface: its one archive is both.
    if fmu_packaging::fmu::fmi3_only(&so)? {
        fs::copy(fmu3, fmu).with_context(|| format!("cannot write {}", ctx.show(fmu)))?;
        return Ok((sizes, packed3));
    }
    let packed = fmu_packaging::fmu::package(fmu, id, entries, &so)?;
    Ok((sizes, packed))
}
