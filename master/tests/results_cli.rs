//! Results files from the command line when the disk refuses them (issue 19): a run whose
//! results file hits a size limit (RLIMIT_FSIZE, as a full disk: every write past it fails)
//! ends with one error line and exit 1, and leaves `<out>.partial` readable up to the
//! failure: CSV with complete rows, Parquet a valid file of its complete row groups.

use std::path::Path;
use std::process::{Command, Output};

#[path = "load_util.rs"]
mod util;
use util::error_line;

/// `mrsim args` in `dir` with files limited to `kib` KiB (SIGXFSZ ignored, so a write past
/// the limit fails with EFBIG instead of killing the process).
fn mrsim_limited(dir: &Path, kib: u64, args: &[&str]) -> Output {
    Command::new("bash")
        .arg("-c")
        .arg(format!("trap '' XFSZ; ulimit -f {kib}; exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_mrsim"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("bash runs")
}

#[test]
fn a_full_disk_keeps_every_complete_row_and_row_group() {
    let ssp = fmu_packaging::testing::system("observers");
    let ssp = ssp.to_str().expect("utf-8");
    let dir = tempfile::tempdir().expect("tmp");
    // At 1 ms the CSV meets its 12 MiB limit after about 11,000 rows (1.1 kB a row); the
    // Parquet limit lets one row group (62,601 rows, about 35 MB) through and stops the second.
    for (out, stop, limit_kib) in [("r.csv", "40", 12 << 10), ("r.parquet", "100", 40 << 10)] {
        let o = mrsim_limited(
            dir.path(),
            limit_kib,
            &["run", ssp, "--stop", stop, "--out", out],
        );
        assert_eq!(
            o.status.code(),
            Some(1),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let line = error_line(&o);
        assert!(
            line.contains("cannot write") && line.contains(".partial"),
            "{line}"
        );
        assert!(!dir.path().join(out).exists());
        let partial = dir.path().join(format!("{out}.partial"));
        let size = std::fs::metadata(&partial).expect("partial").len();
        assert!(size <= limit_kib << 10, "{size}");
        // Read back as `mrsim plot` does: the rows up to the failure, in order.
        let rec = mrsim::results::read(&rename_for_reading(&partial, out)).expect("readable");
        let n = rec.time.len();
        assert!(n > 1000 && n < 100_001, "{out}: {n} rows");
        if out == "r.parquet" {
            assert_eq!(
                n,
                mrsim::parquet_file::group_rows(rec.columns.len()),
                "one row group"
            );
        }
        assert!(rec.time.windows(2).all(|w| w[1] > w[0]));
        assert!((rec.time[n - 1] - (n - 1) as f64 / 1000.0).abs() < 1e-9);
        let row_lengths_equal = rec.columns.iter().all(|c| c.len() == n);
        assert!(row_lengths_equal, "{out}: a column is short");
        println!("{out}: {n} rows, {size} bytes kept after the failure");
    }
}

/// `r.csv.partial` as `r.partial.csv` (the reader goes by extension).
fn rename_for_reading(partial: &Path, out: &str) -> std::path::PathBuf {
    let ext = Path::new(out)
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("csv");
    let to = partial.with_file_name(format!("partial.{ext}"));
    std::fs::rename(partial, &to).expect("rename");
    to
}
