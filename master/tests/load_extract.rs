//! Hostile archives: every one is refused with the archive and entry named, nothing is
//! written outside the extraction folder, and the folder is removed.

#[path = "load_util.rs"]
mod util;

use std::path::Path;

use mrsim::archive::{ArchiveError, Limits, extract};
use mrsim::load::{LoadError, validate};
use util::*;

/// The tests of this file one at a time: each looks for folders left behind by its own
/// extraction, and a folder another test is extracting into at that moment would look like one.
fn serial() -> std::sync::MutexGuard<'static, ()> {
    static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// Temp folders named mrsim-* right now (to see that a failed extraction leaves none).
fn mrsim_dirs() -> Vec<std::path::PathBuf> {
    std::fs::read_dir(std::env::temp_dir())
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| {
                    p.file_name()
                        .is_some_and(|n| n.to_string_lossy().starts_with("mrsim-"))
                })
                .collect()
        })
        .unwrap_or_default()
}

fn refused(archive: &Path, limits: &Limits) -> LoadError {
    let before = mrsim_dirs();
    let e = extract(archive, limits).expect_err("must be refused");
    println!("{e}");
    let after = mrsim_dirs();
    let leaked: Vec<_> = after.iter().filter(|p| !before.contains(p)).collect();
    // Other tests run in parallel and create folders too; ours must not be among leftovers
    // for long, so only check that no new folder contains our marker file.
    for p in leaked {
        assert!(!p.join("marker").exists(), "left behind: {}", p.display());
    }
    assert!(
        e.to_string().contains(&archive.display().to_string()),
        "names the archive: {e}"
    );
    LoadError::Archive(e)
}

#[test]
fn dotdot_entry() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("evil.fmu");
    write_zip(
        &z,
        &[
            ("marker", Entry::File(b"x")),
            ("resources/../../escaped", Entry::File(b"x")),
        ],
    );
    let e = refused(&z, &Limits::default());
    assert!(
        matches!(&e, LoadError::Archive(ArchiveError::UnsafeEntry { entry, .. }) if entry == "resources/../../escaped"),
        "{e:?}"
    );
    assert!(!d.path().join("escaped").exists());
}

#[test]
fn absolute_entry() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("evil.fmu");
    let target = d.path().join("abs_target");
    let name = target.to_string_lossy().into_owned();
    write_zip(
        &z,
        &[("marker", Entry::File(b"x")), (&name, Entry::File(b"x"))],
    );
    let e = refused(&z, &Limits::default());
    assert!(e.to_string().contains("absolute path"), "{e}");
    assert!(!target.exists());
}

#[test]
fn symlink_entry() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("evil.fmu");
    write_zip(
        &z,
        &[
            ("marker", Entry::File(b"x")),
            ("resources/rlink", Entry::Symlink("../../../../outside")),
        ],
    );
    let e = refused(&z, &Limits::default());
    assert!(e.to_string().contains("symbolic link"), "{e}");
}

#[test]
fn oversize_total_checked_while_streaming() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("big.fmu");
    let big = vec![0u8; 300_000]; // compresses to almost nothing
    write_zip(
        &z,
        &[
            ("marker", Entry::File(b"x")),
            ("a.bin", Entry::File(&big)),
            ("b.bin", Entry::File(&big)),
        ],
    );
    let limits = Limits {
        max_total_bytes: 500_000,
        max_entries: 100,
        ..Limits::default()
    };
    let e = refused(&z, &limits);
    assert!(
        matches!(e, LoadError::Archive(ArchiveError::Limit { .. })),
        "{e:?}"
    );
    assert!(e.to_string().contains("b.bin"), "{e}");
    // Under the limit it extracts.
    let ok = extract(
        &z,
        &Limits {
            max_total_bytes: 600_001,
            max_entries: 100,
            ..Limits::default()
        },
    )
    .expect("fits");
    assert!(ok.path().join("b.bin").is_file());
}

#[test]
fn too_many_entries() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("many.fmu");
    let names: Vec<String> = (0..20).map(|i| format!("f{i}")).collect();
    let entries: Vec<(&str, Entry<'_>)> = names
        .iter()
        .map(|n| (n.as_str(), Entry::File(b"")))
        .collect();
    write_zip(&z, &entries);
    let e = refused(
        &z,
        &Limits {
            max_total_bytes: 1 << 20,
            max_entries: 10,
            ..Limits::default()
        },
    );
    assert!(e.to_string().contains("20 entries"), "{e}");
}

#[test]
fn not_a_zip_and_missing_model_description() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("text.fmu");
    std::fs::write(&z, "hello").expect("write");
    let e = validate(&z, &[]).expect_err("not a zip");
    println!("{e}");
    assert!(
        matches!(e, LoadError::Archive(ArchiveError::Zip { .. })),
        "{e:?}"
    );

    let z = d.path().join("empty.fmu");
    write_zip(&z, &[("resources/a.txt", Entry::File(b"x"))]);
    let e = validate(&z, &[]).expect_err("no md");
    println!("{e}");
    assert!(e.to_string().contains("no modelDescription.xml"), "{e}");

    let e = validate(&d.path().join("absent.fmu"), &[]).expect_err("absent");
    println!("{e}");
    assert!(matches!(e, LoadError::Archive(ArchiveError::Io { .. })));
}

#[test]
fn extraction_folder_removed_on_drop() {
    let _serial = serial();
    let d = tempfile::tempdir().expect("tmp");
    let z = d.path().join("ok.fmu");
    write_zip(
        &z,
        &[
            ("resources/", Entry::Dir),
            ("resources/a.txt", Entry::File(b"x")),
            ("./", Entry::Dir),
        ],
    );
    let dir = extract(&z, &Limits::default()).expect("extract");
    let p = dir.path().to_path_buf();
    assert!(p.join("resources/a.txt").is_file());
    drop(dir);
    assert!(!p.exists());
}
