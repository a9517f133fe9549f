//! One .fmu: modelDescription.xml, documentation/index.html and one binary per platform.
//! The FMI 3.0 archive ([`package3`]) holds the same binaries (one library exports fmi2* and
//! fmi3*) under the FMI 3.0 platform folders, with the FMI 3.0 description.
//!
//! The two texts come from the linux64 library itself: every FMU crate exports
//! `fmu_kit_model_description` and `fmu_kit_documentation_html` (fmu-kit's `export_fmi2!`), so
//! the XML always matches the code that was just built.

use std::ffi::{CStr, c_char};
use std::fs;
use std::path::Path;

use anyhow::{Context, Result, bail};
use zip::CompressionMethod;

use crate::archive::write_zip;

/// Writes `out` for the FMU `id`: `binaries` are (entry in the .fmu, bytes) per platform,
/// `linux64_so` the library to read the model description and documentation from (it must be
/// loadable here). Returns the size of the .fmu in bytes.
pub fn package(
    out: &Path,
    id: &str,
    binaries: Vec<(String, Vec<u8>)>,
    linux64_so: &Path,
) -> Result<u64> {
    let (xml, html) = exported_texts(linux64_so, "fmu_kit_model_description")?;
    if !xml.contains(&format!("modelIdentifier=\"{id}\"")) {
        bail!(
            "modelDescription.xml from {} does not declare modelIdentifier=\"{id}\"",
            linux64_so.display()
        );
    }
    let mut entries = binaries;
    entries.push(("documentation/index.html".into(), html.into_bytes()));
    entries.push(("modelDescription.xml".into(), xml.into_bytes()));
    write_zip(out, entries, CompressionMethod::Deflated)?;
    Ok(fs::metadata(out)
        .with_context(|| format!("cannot stat {}", out.display()))?
        .len())
}

/// Writes the FMI 3.0 archive `out` of FMU `id`: `binaries` as for [`package`] but under the
/// FMI 3.0 folders (binaries/x86_64-linux, ...), and `fmu_kit_model_description3`'s XML.
pub fn package3(
    out: &Path,
    id: &str,
    binaries: Vec<(String, Vec<u8>)>,
    linux64_so: &Path,
) -> Result<u64> {
    let (xml, html) = exported_texts(linux64_so, "fmu_kit_model_description3")?;
    if !xml.contains(r#"fmiVersion="3.0""#) || !xml.contains(&format!("modelIdentifier=\"{id}\"")) {
        bail!(
            "the FMI 3.0 modelDescription.xml from {} does not declare fmiVersion 3.0 and modelIdentifier=\"{id}\"",
            linux64_so.display()
        );
    }
    if let Some(parent) = out.parent() {
        fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
    }
    let mut entries = binaries;
    entries.push(("documentation/index.html".into(), html.into_bytes()));
    entries.push(("modelDescription.xml".into(), xml.into_bytes()));
    write_zip(out, entries, CompressionMethod::Deflated)?;
    Ok(fs::metadata(out)
        .with_context(|| format!("cannot stat {}", out.display()))?
        .len())
}

/// Whether the library offers FMI 3.0 only (Scheduled Execution, no CoSimulation element):
/// then it has no FMI 2.0 interface, and its FMI 3.0 archive is also its `<name>.fmu`.
pub fn fmi3_only(linux64_so: &Path) -> Result<bool> {
    let (xml, _) = exported_texts(linux64_so, "fmu_kit_model_description3")?;
    Ok(!xml.contains("<CoSimulation ") && xml.contains("<ScheduledExecution "))
}

/// Calls the text exports of the packaging contract: the model description `xml_symbol`
/// and the documentation.
fn exported_texts(so: &Path, xml_symbol: &str) -> Result<(String, String)> {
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
    Ok((text(xml_symbol)?, text("fmu_kit_documentation_html")?))
}
