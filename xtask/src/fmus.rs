//! `cargo xtask fmus`: build every FMU crate for every platform and zip each into
//! target/fmus/<name>.fmu.
//!
//! An FMU crate is a workspace member under fmus/ whose lib crate-type includes cdylib (the kit
//! and fmus/support are plain rlibs, not FMUs); the cdylib's name is the modelIdentifier. Each
//! .fmu holds one binary per platform of `cross::PLATFORMS` (binaries/linux64, binaries/win64,
//! binaries/aarch64-linux) and one modelDescription.xml: the linux64 library exports
//! `fmu_kit_model_description` and `fmu_kit_documentation_html`, so the XML always comes from
//! the code that was just built, and the same code gives every platform the same GUID (the
//! platform tests instantiate each binary with it).

use std::ffi::{CStr, c_char};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::cross::{self, LINUX64, Need, PLATFORMS};
use crate::util::size;
use crate::{Ctx, ssp};

/// One platform binary must fit in this (issue 17: stripped, no debug info, size-conscious).
pub const MAX_BINARY_BYTES: u64 = 1_000_000;
/// One .fmu with all its binaries must fit in this.
pub const MAX_FMU_BYTES: u64 = 1_500_000;

/// An FMU crate: its package name and its modelIdentifier (the cdylib's name).
pub struct FmuCrate {
    pub package: String,
    pub id: String,
}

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
        match package(ctx, &c.id, &fmu) {
            Ok(sizes) => {
                written.push(fmu);
                rows.push((c.id.as_str(), sizes));
            }
            Err(err) => {
                // A stale copy from an earlier run would be tested as if it were current.
                let _ = fs::remove_file(&fmu);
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
    let fmus = ctx.root.join("fmus");
    let mut crates = Vec::new();
    for p in &ctx.meta.packages {
        if !p.dir.starts_with(&fmus) {
            continue;
        }
        let Some(lib) = p.target_of_crate_type("cdylib") else {
            continue;
        };
        crates.push(FmuCrate {
            package: p.name.clone(),
            id: lib.name.clone(),
        });
    }
    if crates.is_empty() {
        bail!("no FMU crates: no workspace member under fmus/ has crate-type cdylib");
    }
    crates.sort_by(|a, b| a.id.cmp(&b.id));
    Ok(crates)
}

/// Writes `fmu` from the built binaries: modelDescription.xml, one binary per platform, the
/// documentation. Every binary must exist and fit in MAX_BINARY_BYTES.
fn package(ctx: &Ctx, id: &str, fmu: &Path) -> Result<Sizes> {
    let mut entries = Vec::new();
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
        entries.push((p.fmu_entry(id), binary));
    }
    let so = LINUX64.built(ctx, id);
    let (xml, html) = exported_texts(&so)?;
    if !xml.contains(&format!("modelIdentifier=\"{id}\"")) {
        bail!(
            "modelDescription.xml from {} does not declare modelIdentifier=\"{id}\"",
            so.display()
        );
    }
    entries.push(("documentation/index.html".into(), html.into_bytes()));
    entries.push(("modelDescription.xml".into(), xml.into_bytes()));
    write_zip(fmu, entries, CompressionMethod::Deflated)?;
    let packed = fs::metadata(fmu)
        .with_context(|| format!("cannot stat {}", fmu.display()))?
        .len();
    Ok((sizes, packed))
}

/// Calls the two text exports of the packaging contract.
fn exported_texts(so: &Path) -> Result<(String, String)> {
    // SAFETY: `so` is an FMU crate of this workspace, built just now; Rust cdylibs run no
    // constructors of their own on load.
    let lib = unsafe { libloading::Library::new(so) }
        .with_context(|| format!("cannot load {}", so.display()))?;
    let text = |symbol: &str| -> Result<String> {
        let name = format!("{symbol}\0");
        // SAFETY: the packaging contract fixes this signature: no arguments, a static C string.
        let f = unsafe { lib.get::<unsafe extern "C" fn() -> *const c_char>(name.as_bytes()) }
            .with_context(|| {
                format!(
                    "{} does not export `{symbol}` (does its lib.rs call export_fmi2!?)",
                    so.display()
                )
            })?;
        // SAFETY: see above; the pointer is checked for null before it is read.
        let ptr = unsafe { f() };
        if ptr.is_null() {
            bail!("`{symbol}` in {} returned NULL", so.display());
        }
        // SAFETY: non-null, NUL-terminated and static per the contract; copied before unload.
        let s = unsafe { CStr::from_ptr(ptr) };
        Ok(s.to_str()
            .with_context(|| format!("`{symbol}` in {} returned non-UTF-8 text", so.display()))?
            .to_owned())
    };
    Ok((
        text("fmu_kit_model_description")?,
        text("fmu_kit_documentation_html")?,
    ))
}

/// Writes a reproducible zip: sorted entries, explicit parent folders, fixed timestamps and
/// modes; `method` for every entry except nested .fmu files, stored as they are zips already.
/// It goes to a temporary file first so readers never see half an archive.
pub fn write_zip(
    out: &Path,
    mut files: Vec<(String, Vec<u8>)>,
    method: CompressionMethod,
) -> Result<()> {
    files.sort_by(|a, b| a.0.cmp(&b.0));
    let mut dirs: Vec<String> = files
        .iter()
        .flat_map(|(name, _)| {
            name.match_indices('/')
                .map(|(i, _)| name[..=i].to_string())
                .collect::<Vec<_>>()
        })
        .collect();
    dirs.sort();
    dirs.dedup();

    let mut tmp = out.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    let file =
        fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
    let mut zip = ZipWriter::new(std::io::BufWriter::new(file));
    let base = SimpleFileOptions::default().last_modified_time(DateTime::default());
    let mut entries: Vec<(&str, Option<&[u8]>)> = dirs.iter().map(|d| (d.as_str(), None)).collect();
    entries.extend(files.iter().map(|(n, b)| (n.as_str(), Some(b.as_slice()))));
    entries.sort_by(|a, b| a.0.cmp(b.0));
    for (name, bytes) in entries {
        match bytes {
            None => zip.add_directory(name, base.unix_permissions(0o755))?,
            Some(bytes) => {
                let mode = if name.ends_with(".so") || name.ends_with(".dll") {
                    0o755
                } else {
                    0o644
                };
                let method = if name.ends_with(".fmu") {
                    CompressionMethod::Stored
                } else {
                    method
                };
                zip.start_file(name, base.compression_method(method).unix_permissions(mode))?;
                zip.write_all(bytes)?;
            }
        }
    }
    zip.finish()?.flush()?;
    fs::rename(&tmp, out)
        .with_context(|| format!("cannot move {} to {}", tmp.display(), out.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zips_are_reproducible_and_sorted() {
        let dir = std::env::temp_dir().join(format!("xtask-zip-test-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let files = || {
            vec![
                ("modelDescription.xml".to_string(), b"<x/>".to_vec()),
                ("binaries/linux64/m.so".to_string(), vec![7; 1000]),
            ]
        };
        let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
        write_zip(&a, files(), CompressionMethod::Deflated).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        let mut reversed = files();
        reversed.reverse();
        write_zip(&b, reversed, CompressionMethod::Deflated).unwrap();
        let bytes = fs::read(&a).unwrap();
        assert_eq!(bytes, fs::read(&b).unwrap());

        let archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        let names: Vec<&str> = archive.file_names().collect();
        assert_eq!(
            names,
            [
                "binaries/",
                "binaries/linux64/",
                "binaries/linux64/m.so",
                "modelDescription.xml"
            ]
        );
        fs::remove_dir_all(&dir).unwrap();
    }
}
