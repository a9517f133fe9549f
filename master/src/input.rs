//! Reading input files safely (issue 18, item 2): only regular files (after following
//! symlinks), type checked before opening so a FIFO never blocks, and read through a bounded
//! reader so a device such as /dev/zero, or a file that grows while read, cannot exhaust
//! memory.

use std::fs::{File, OpenOptions};
use std::io::{self, Read};
use std::path::Path;

/// Why a file was refused.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The OS could not stat, open or read it.
    #[error("{0}")]
    Io(#[from] io::Error),
    /// A directory, FIFO, device or socket.
    #[error("not a regular file ({0})")]
    NotRegular(&'static str),
    /// Longer than the limit.
    #[error("more than the limit of {limit} bytes")]
    TooLarge {
        /// The limit, bytes.
        limit: u64,
    },
}

fn kind(ft: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return "a FIFO";
        }
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    if ft.is_dir() {
        "a directory"
    } else {
        "not a file"
    }
}

/// Opens `path` for reading if it is a regular file (symlinks followed). The type is checked
/// before opening (a FIFO would block in open) and again on the open handle; where the
/// platform has it the open is non-blocking too, so a path swapped for a FIFO in between
/// cannot block either.
pub fn open_regular(path: &Path) -> Result<File, InputError> {
    let ft = std::fs::metadata(path)?.file_type();
    if !ft.is_file() {
        return Err(InputError::NotRegular(kind(ft)));
    }
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(any(target_os = "linux", target_os = "macos"))]
    {
        use std::os::unix::fs::OpenOptionsExt;
        // O_NONBLOCK: 0o4000 on Linux, 0x4 on macOS; no effect on reading a regular file.
        const O_NONBLOCK: i32 = if cfg!(target_os = "linux") {
            0o4000
        } else {
            0x4
        };
        options.custom_flags(O_NONBLOCK);
    }
    let file = options.open(path)?;
    let ft = file.metadata()?.file_type();
    if !ft.is_file() {
        return Err(InputError::NotRegular(kind(ft)));
    }
    Ok(file)
}

/// The bytes of the regular file `path`, at most `limit` of them: reading stops one byte past
/// the limit whatever the metadata said.
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, InputError> {
    let file = open_regular(path)?;
    let len = file.metadata()?.len();
    if len > limit {
        return Err(InputError::TooLarge { limit });
    }
    let mut bytes = Vec::with_capacity(len as usize);
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(InputError::TooLarge { limit });
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_devices_and_folders_and_bounds_reads() {
        assert!(matches!(
            read_bounded(Path::new("/dev/zero"), 1 << 20),
            Err(InputError::NotRegular("a character device"))
        ));
        assert!(matches!(
            read_bounded(Path::new("/"), 1 << 20),
            Err(InputError::NotRegular("a directory"))
        ));
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("f");
        std::fs::write(&p, b"0123456789").unwrap();
        assert_eq!(read_bounded(&p, 10).unwrap(), b"0123456789");
        assert!(matches!(
            read_bounded(&p, 9),
            Err(InputError::TooLarge { limit: 9 })
        ));
    }
}
