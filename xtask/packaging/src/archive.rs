//! Reproducible zips (.fmu and .ssp), written to a temporary file and renamed into place.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{Context, Result};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Writes a reproducible zip: sorted entries, explicit parent folders, fixed timestamps and
/// modes; `method` for every entry except nested .fmu files, stored as they are zips already.
/// It goes to a temporary file of this process first and is renamed over `out`, so readers
/// (another test binary, say) never see half an archive and two writers never mix theirs.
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

    let tmp = temporary(out);
    let written = (|| -> Result<()> {
        let file =
            fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
        let mut zip = ZipWriter::new(std::io::BufWriter::new(file));
        let base = SimpleFileOptions::default().last_modified_time(DateTime::default());
        let mut entries: Vec<(&str, Option<&[u8]>)> =
            dirs.iter().map(|d| (d.as_str(), None)).collect();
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
            .with_context(|| format!("cannot move {} to {}", tmp.display(), out.display()))
    })();
    if written.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    written
}

/// `<out>.<pid>-<n>.tmp`: unique to this process and call, next to `out` (same file system,
/// so the rename is atomic).
fn temporary(out: &Path) -> PathBuf {
    static CALLS: AtomicU64 = AtomicU64::new(0);
    let mut tmp = out.as_os_str().to_owned();
    tmp.push(format!(
        ".{}-{}.tmp",
        std::process::id(),
        CALLS.fetch_add(1, Ordering::Relaxed)
    ));
    PathBuf::from(tmp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zips_are_reproducible_and_sorted() {
        let dir = std::env::temp_dir().join(format!("fmu-packaging-zip-{}", std::process::id()));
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
        let left: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(left.len(), 2, "no temporary file is left behind: {left:?}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_write_leaves_nothing_behind() {
        let dir = std::env::temp_dir().join(format!("fmu-packaging-fail-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        // The target is a non-empty folder: the rename fails, the temporary file goes.
        let out = dir.join("x.fmu");
        fs::create_dir_all(out.join("inside")).unwrap();
        let err = write_zip(&out, vec![("a".into(), vec![1])], CompressionMethod::Stored);
        assert!(err.is_err());
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(names, ["x.fmu"]);
        fs::remove_dir_all(&dir).unwrap();
    }
}
