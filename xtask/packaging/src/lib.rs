//! Packaging FMUs and systems: the one copy of this code, used by `cargo xtask fmus` (three
//! platforms, shipped in target/fmus) and by the tests (`testing`: linux64 only, built on
//! demand into target/test-fmus).
//!
//! - [`meta`]: the workspace as `cargo metadata` sees it (members, targets, dependencies, the
//!   target dir cargo really uses).
//! - [`platform`]: the platforms an .fmu ships and their folder and file names.
//! - [`archive`]: reproducible zips, moved into place atomically.
//! - [`fmu`]: an .fmu from built binaries and the texts the linux64 library exports.
//! - [`ssp`]: an .ssp from an .ssd and the packaged FMUs it names.
//! - [`testing`]: the packaged FMUs and systems for `cargo test`, built when missing or stale.

pub mod archive;
pub mod fmu;
pub mod meta;
pub mod platform;
pub mod ssp;
pub mod testing;

use std::fs;
use std::path::Path;

/// True when `a` exists and is at least as new as `b` (both must exist).
pub fn is_newer(a: &Path, b: &Path) -> bool {
    let mtime = |p: &Path| fs::metadata(p).and_then(|m| m.modified()).ok();
    matches!((mtime(a), mtime(b)), (Some(a), Some(b)) if a >= b)
}
