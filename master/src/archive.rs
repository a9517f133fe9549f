//! `archive`: mrsim's own zip extraction (fmi-notes.md §1 "Extraction"): the zip crate alone keeps relative
//! symlinks that point outside, strips a leading `/` silently and has no size or count limit.
//!
//! Every entry name is checked before anything is written; sizes are counted while streaming, so
//! a header that lies about the uncompressed size does not help a zip bomb.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Read};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use tempfile::TempDir;

/// Why an archive (.fmu, .ssp) could not be extracted. Every message names the archive.
#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: io::Error,
    },
    /// The zip archive (or one entry) is unreadable.
    #[error("{}{}: not a readable zip archive: {message}", archive.display(), entry.as_ref().map(|e| format!(", entry `{e}`")).unwrap_or_default())]
    Zip {
        /// The archive.
        archive: PathBuf,
        /// The entry, if the error concerns one.
        entry: Option<String>,
        /// What the zip reader said.
        message: String,
    },
    /// An entry that would land outside the folder, or a symlink.
    #[error("{}: entry `{entry}` refused: {reason}", archive.display())]
    UnsafeEntry {
        /// The archive.
        archive: PathBuf,
        /// Entry name as stored.
        entry: String,
        /// Why.
        reason: String,
    },
    /// Too many entries or too many uncompressed bytes.
    #[error("{}: refused: {message}", archive.display())]
    Limit {
        /// The archive.
        archive: PathBuf,
        /// Which limit.
        message: String,
    },
}

/// What an archive may contain.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Total uncompressed bytes over all entries.
    pub max_total_bytes: u64,
    /// Number of entries (files and folders).
    pub max_entries: usize,
    /// The disk budget: uncompressed bytes over every extraction of this process (the .ssp,
    /// the FMUs inside it, the FMUs of an .ssd; `--isolate` hosts load from these folders).
    pub max_run_bytes: u64,
}

/// Environment variable that sets [`Limits::max_run_bytes`] (bytes, or with K, M, G suffix).
pub const DISK_BUDGET_VAR: &str = "MRSIM_DISK_BUDGET";
/// Environment variable that sets [`Limits::max_total_bytes`] (bytes, or with K, M, G suffix).
pub const ARCHIVE_LIMIT_VAR: &str = "MRSIM_ARCHIVE_LIMIT";

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_total_bytes: 1 << 30,
            max_entries: 10_000,
            max_run_bytes: 4 << 30,
        }
    }
}

impl Limits {
    /// The defaults, with [`DISK_BUDGET_VAR`] and [`ARCHIVE_LIMIT_VAR`] applied when set.
    pub fn from_env() -> Result<Self, String> {
        let mut l = Self::default();
        for (var, field) in [
            (DISK_BUDGET_VAR, &mut l.max_run_bytes),
            (ARCHIVE_LIMIT_VAR, &mut l.max_total_bytes),
        ] {
            if let Some(v) = std::env::var_os(var) {
                let text = v.to_string_lossy();
                *field = parse_bytes(&text).ok_or_else(|| {
                    format!("{var}=`{text}`: expected a number of bytes (e.g. 8G)")
                })?;
            }
        }
        Ok(l)
    }
}

/// `123`, `64K`, `8M`, `4G` (powers of 1024).
fn parse_bytes(text: &str) -> Option<u64> {
    let t = text.trim();
    let (num, shift) = match t.as_bytes().last()? {
        b'k' | b'K' => (&t[..t.len() - 1], 10),
        b'm' | b'M' => (&t[..t.len() - 1], 20),
        b'g' | b'G' => (&t[..t.len() - 1], 30),
        _ => (t, 0),
    };
    num.trim().parse::<u64>().ok()?.checked_mul(1 << shift)
}

/// Uncompressed bytes extracted by this process so far (folders that still exist).
static EXTRACTED: AtomicU64 = AtomicU64::new(0);

/// Counts `n` bytes against the disk budget; false (nothing counted) when they do not fit.
fn take_budget(n: u64, budget: u64) -> bool {
    EXTRACTED
        .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |used| {
            used.checked_add(n).filter(|&u| u <= budget)
        })
        .is_ok()
}

/// Gives back what a refused (and removed) extraction had counted.
fn return_budget(n: u64) {
    let _ = EXTRACTED.fetch_update(Ordering::SeqCst, Ordering::SeqCst, |u| {
        Some(u.saturating_sub(n))
    });
}

/// Extracts `archive` into a new temporary folder (`$TMPDIR/mrsim-XXXXXX`), removed when the
/// returned [`TempDir`] is dropped (and on every error path here).
pub fn extract(archive: &Path, limits: &Limits) -> Result<TempDir, ArchiveError> {
    let io_err = |source| ArchiveError::Io {
        path: archive.to_path_buf(),
        source,
    };
    let mut file = crate::input::open_regular(archive).map_err(|e| match e {
        crate::input::InputError::Io(source) => io_err(source),
        other => ArchiveError::Zip {
            archive: archive.to_path_buf(),
            entry: None,
            message: other.to_string(),
        },
    })?;
    let declared = declared_entries(&mut file).map_err(io_err)?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| ArchiveError::Zip {
        archive: archive.to_path_buf(),
        entry: None,
        message: e.to_string(),
    })?;
    if zip.len() > limits.max_entries {
        return Err(ArchiveError::Limit {
            archive: archive.to_path_buf(),
            message: format!(
                "{} entries, more than the limit of {}",
                zip.len(),
                limits.max_entries
            ),
        });
    }
    refuse_duplicate_names(archive, declared, zip.len())?;
    let dir = tempfile::Builder::new()
        .prefix("mrsim-")
        .tempdir()
        .map_err(io_err)?;
    crate::guard::track_temp_dir(dir.path());
    let mut counted = 0;
    let result = extract_into(&mut zip, archive, &dir, limits, &mut counted);
    if result.is_err() {
        // The folder goes with `dir`; so does its share of the budget.
        return_budget(counted);
    }
    result.map(|()| dir)
}

/// The entries of `zip` into `dir`; `counted`: bytes taken from the disk budget so far.
fn extract_into(
    zip: &mut zip::ZipArchive<File>,
    archive: &Path,
    dir: &TempDir,
    limits: &Limits,
    counted: &mut u64,
) -> Result<(), ArchiveError> {
    let mut remaining = limits.max_total_bytes;
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| ArchiveError::Zip {
            archive: archive.to_path_buf(),
            entry: Some(format!("#{i}")),
            message: e.to_string(),
        })?;
        let name = entry.name().to_string();
        let refuse = |reason: &str| ArchiveError::UnsafeEntry {
            archive: archive.to_path_buf(),
            entry: name.clone(),
            reason: reason.to_string(),
        };
        if entry.is_symlink() {
            return Err(refuse("symbolic links are not extracted"));
        }
        let rel = safe_relative_path(&name).map_err(&refuse)?;
        let Some(rel) = rel else { continue }; // "./" or similar: nothing to create
        let target = dir.path().join(&rel);
        let write_err = |source: io::Error| ArchiveError::Io {
            path: target.clone(),
            source,
        };
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(write_err)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(write_err)?;
        }
        let mut out = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&target)
            .map_err(|e| {
                if e.kind() == io::ErrorKind::AlreadyExists {
                    refuse("duplicate entry (or a file and a folder of the same name)")
                } else {
                    write_err(e)
                }
            })?;
        // Read one byte past the smaller budget: reaching it means the entry is too large (so
        // no more than that is ever written).
        let run_left = limits
            .max_run_bytes
            .saturating_sub(EXTRACTED.load(Ordering::SeqCst));
        let cap = remaining.min(run_left);
        let copied =
            io::copy(&mut (&mut entry).take(cap + 1), &mut out).map_err(|e| ArchiveError::Zip {
                archive: archive.to_path_buf(),
                entry: Some(name.clone()),
                message: e.to_string(),
            })?;
        if copied > remaining {
            return Err(ArchiveError::Limit {
                archive: archive.to_path_buf(),
                message: format!(
                    "entry `{name}` takes the uncompressed total over the limit of {} bytes \
                     ({ARCHIVE_LIMIT_VAR} raises it)",
                    limits.max_total_bytes
                ),
            });
        }
        remaining -= copied;
        if !take_budget(copied, limits.max_run_bytes) {
            return Err(ArchiveError::Limit {
                archive: archive.to_path_buf(),
                message: format!(
                    "entry `{name}` takes what this run extracted over the disk budget of {} \
                     bytes, counted over the archive, the FMUs inside it and every other FMU \
                     ({DISK_BUDGET_VAR} raises it)",
                    limits.max_run_bytes
                ),
            });
        }
        *counted += copied;
    }
    Ok(())
}

/// The zip crate indexes entries by name, so of two entries with the same name only the last
/// is seen: compare its count with the central directory's own.
fn refuse_duplicate_names(
    archive: &Path,
    declared: Option<u64>,
    seen: usize,
) -> Result<(), ArchiveError> {
    match declared {
        Some(n) if n != seen as u64 => Err(ArchiveError::UnsafeEntry {
            archive: archive.to_path_buf(),
            entry: "(central directory)".into(),
            reason: format!(
                "duplicate entry names: the central directory lists {n} entries but only {seen} \
                 distinct names"
            ),
        }),
        _ => Ok(()),
    }
}

/// The entry count of the end-of-central-directory record (None when absent or zip64, where
/// the zip reader's own checks apply). The file position is left at the start.
fn declared_entries(file: &mut File) -> io::Result<Option<u64>> {
    use std::io::{Seek, SeekFrom};
    const EOCD: [u8; 4] = [0x50, 0x4b, 0x05, 0x06];
    let len = file.metadata()?.len();
    let tail_len = len.min(22 + 65_535);
    file.seek(SeekFrom::Start(len - tail_len))?;
    let mut tail = Vec::with_capacity(tail_len as usize);
    (&mut *file).take(tail_len).read_to_end(&mut tail)?;
    file.seek(SeekFrom::Start(0))?;
    let Some(at) = (0..tail.len().saturating_sub(21))
        .rev()
        .find(|&i| tail[i..i + 4] == EOCD)
    else {
        return Ok(None);
    };
    let total = u16::from_le_bytes([tail[at + 10], tail[at + 11]]);
    Ok((total != 0xFFFF).then_some(u64::from(total)))
}

/// The entry name as a path inside the folder, or why it is refused. `Ok(None)`: the name
/// denotes the folder itself. Backslashes count as separators (archives made on Windows).
pub(crate) fn safe_relative_path(name: &str) -> Result<Option<PathBuf>, &'static str> {
    if name.contains('\0') {
        return Err("the name contains a NUL byte");
    }
    if name.starts_with('/') || name.starts_with('\\') {
        return Err("absolute path");
    }
    let mut out = PathBuf::new();
    for part in name.split(['/', '\\']) {
        match part {
            "" | "." => {}
            ".." => return Err("the path leaves the extraction folder (`..`)"),
            p if p.contains(':') => return Err("drive letter or `:` in a path component"),
            p => {
                // Anything the platform would not read as one plain name (e.g. a prefix).
                let mut comps = Path::new(p).components();
                match (comps.next(), comps.next()) {
                    (Some(Component::Normal(_)), None) => out.push(p),
                    _ => return Err("not a plain relative path"),
                }
            }
        }
    }
    Ok(if out.as_os_str().is_empty() {
        None
    } else {
        Some(out)
    })
}

#[cfg(test)]
mod tests {
    use super::safe_relative_path;

    #[test]
    fn names() {
        assert!(safe_relative_path("../x").is_err());
        assert!(safe_relative_path("resources/../../x").is_err());
        assert!(safe_relative_path("resources/..").is_err());
        assert!(safe_relative_path("/etc/passwd").is_err());
        assert!(safe_relative_path("\\x").is_err());
        assert!(safe_relative_path("C:/x").is_err());
        assert!(safe_relative_path("a\\..\\..\\x").is_err());
        assert_eq!(
            safe_relative_path("binaries/linux64/a.so").unwrap(),
            Some("binaries/linux64/a.so".into())
        );
        assert_eq!(safe_relative_path("./").unwrap(), None);
        assert_eq!(
            safe_relative_path("resources\\a.txt").unwrap(),
            Some("resources/a.txt".into())
        );
    }
}
