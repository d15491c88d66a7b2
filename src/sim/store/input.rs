//! The one reader behind every loader (preset, network, snapshot). It refuses
//! anything but a regular file before reading a byte: a FIFO would block the
//! reading thread forever (in the explorer, the simulation thread), and a
//! device such as `/dev/zero` never ends. It also refuses a file larger than
//! [`READ_LIMIT`] before allocating for it.

use std::fs::{self, File, OpenOptions};
use std::io::Read;
use std::os::unix::fs::OpenOptionsExt;
use std::path::Path;

use crate::sim::model::error::{FileProblem, LoadError};
use crate::sim::store::file_kind::{FileKind, link_problem};

/// The largest file a loader reads: 256 MiB. The largest file the program
/// writes, a snapshot with the goal history at its bound, is far smaller.
pub const READ_LIMIT: u64 = 256 << 20;

fn io_error(path: &Path, source: std::io::Error) -> LoadError {
    match link_problem(path, &source) {
        Some(problem) => LoadError::file(path, problem),
        None => LoadError::Io {
            path: path.to_path_buf(),
            action: "cannot read",
            source,
        },
    }
}

fn regular(path: &Path, kind: FileKind) -> Result<(), LoadError> {
    if kind == FileKind::Regular {
        Ok(())
    } else {
        Err(LoadError::file(path, FileProblem::NotRegular(kind.described())))
    }
}

/// Open `path` for reading if it is a regular file. The kind is checked
/// before opening, and again on the open file: opening without blocking
/// means a path swapped for a FIFO in between is refused rather than waited
/// on.
fn open_regular(path: &Path) -> Result<File, LoadError> {
    let before = fs::metadata(path).map_err(|e| io_error(path, e))?;
    regular(path, FileKind::of(before.file_type()))?;
    let nonblocking = rustix::fs::OFlags::NONBLOCK.bits() as i32;
    let file = OpenOptions::new()
        .read(true)
        .custom_flags(nonblocking)
        .open(path)
        .map_err(|e| io_error(path, e))?;
    let after = file.metadata().map_err(|e| io_error(path, e))?;
    regular(path, FileKind::of(after.file_type()))?;
    Ok(file)
}

/// Read a whole regular file of at most `limit` bytes as UTF-8 text.
fn read_limited(path: &Path, limit: u64) -> Result<String, LoadError> {
    let file = open_regular(path)?;
    let too_large = |size| LoadError::file(path, FileProblem::TooLarge { size, limit });
    let size = file.metadata().map_err(|e| io_error(path, e))?.len();
    if size > limit {
        return Err(too_large(size));
    }
    let mut bytes = Vec::with_capacity(size as usize);
    // One byte past the limit tells a file that grew since its size was read.
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io_error(path, e))?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|_| LoadError::file(path, FileProblem::NotText))
}

/// Read a preset, network or snapshot file as text.
pub fn read_text(path: &Path) -> Result<String, LoadError> {
    read_limited(path, READ_LIMIT)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(path: &Path, limit: u64) -> String {
        read_limited(path, limit).unwrap_err().to_string()
    }

    #[test]
    fn reads_a_regular_file_through_a_link() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("p.ron");
        fs::write(&file, "(a: 1)").unwrap();
        let link = dir.path().join("link.ron");
        std::os::unix::fs::symlink("p.ron", &link).unwrap();
        assert_eq!(read_text(&link).unwrap(), "(a: 1)");
    }

    #[test]
    fn fifos_devices_and_directories_are_refused_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("f.ron");
        rustix::fs::mkfifoat(rustix::fs::CWD, &fifo, rustix::fs::Mode::from_raw_mode(0o600)).unwrap();
        // No writer ever opens the FIFO: a blocking read would hang this test.
        assert!(refusal(&fifo, READ_LIMIT).ends_with("cannot read: it is a FIFO, not a regular file"));
        let zero = refusal(Path::new("/dev/zero"), READ_LIMIT);
        assert_eq!(
            zero,
            "/dev/zero: cannot read: it is a character device, not a regular file"
        );
        assert!(refusal(dir.path(), READ_LIMIT).ends_with("it is a directory, not a regular file"));
    }

    #[test]
    fn a_file_above_the_limit_is_refused_before_it_is_read() {
        let dir = tempfile::tempdir().unwrap();
        let big = dir.path().join("big.ron");
        fs::write(&big, "x".repeat(2048)).unwrap();
        assert_eq!(read_limited(&big, 2048).unwrap().len(), 2048);
        let err = refusal(&big, 1024);
        assert!(
            err.ends_with("cannot read: it is 2048 bytes, above the limit of 1024 bytes (0 MiB)"),
            "{err}"
        );
        let message = LoadError::file(
            "x",
            FileProblem::TooLarge {
                size: 1,
                limit: READ_LIMIT,
            },
        )
        .to_string();
        assert!(message.contains("(256 MiB)"), "{message}");
    }

    #[test]
    fn missing_files_links_and_binary_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let dangling = dir.path().join("d.ron");
        std::os::unix::fs::symlink("gone.ron", &dangling).unwrap();
        assert!(refusal(&dangling, READ_LIMIT).ends_with("is a symbolic link to 'gone.ron', which does not exist"));
        let looped = dir.path().join("l.ron");
        std::os::unix::fs::symlink("l.ron", &looped).unwrap();
        assert!(refusal(&looped, READ_LIMIT).ends_with("is a loop of symbolic links"));
        let missing = refusal(&dir.path().join("none.ron"), READ_LIMIT);
        assert!(
            missing.ends_with("none.ron: cannot read: No such file or directory (os error 2)"),
            "{missing}"
        );
        let binary = dir.path().join("b.ron");
        fs::write(&binary, [0xff, 0xfe]).unwrap();
        assert!(refusal(&binary, READ_LIMIT).ends_with("cannot read: it is not UTF-8 text"));
    }
}
