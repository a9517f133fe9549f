//! Systems: each fmus/systems/<system>.ssd becomes target/fmus/<system>.ssp, holding
//! SystemStructure.ssd and resources/<fmu>.fmu, with each component's `source` rewritten to
//! the copy inside the archive (fmu_packaging::ssp). No .ssd files: nothing to do.

use std::path::PathBuf;

use anyhow::{Context, Result};
use fmu_packaging::ssp::{System, systems};

use crate::Ctx;

/// Packages every system; `fmus` are the modelIdentifiers packaged in this run.
pub fn run(ctx: &Ctx, fmus: &[&str]) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for ssd in systems(&ctx.root) {
        let system = System::read(&ssd).with_context(|| ctx.show(&ssd))?;
        let out = ctx.fmu_dir().join(format!("{}.ssp", system.name));
        system.package(fmus, &ctx.fmu_dir(), &out)?;
        written.push(out);
    }
    Ok(written)
}
