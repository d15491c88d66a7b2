//! What kind of file a path names, in the words an error message uses. Every
//! loader and writer asks this before it opens anything, because opening a
//! FIFO blocks and reading a device may never end.

use std::fs::{self, FileType};
use std::io;
use std::os::unix::fs::FileTypeExt;
use std::path::Path;

use crate::sim::model::error::FileProblem;

/// The kinds of directory entry a reader or writer tells apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A regular file: the only thing read, and the only thing replaced.
    Regular,
    /// A directory.
    Directory,
    /// A symbolic link (seen only without following it).
    Symlink,
    /// A named pipe: written in place, never read.
    Fifo,
    /// A character device such as `/dev/null` or a terminal: written in
    /// place, never read.
    CharDevice,
    /// A block device: neither read nor written.
    BlockDevice,
    /// A Unix socket: neither read nor written.
    Socket,
}

impl FileKind {
    /// The kind of a file type.
    pub fn of(t: FileType) -> Self {
        if t.is_file() {
            FileKind::Regular
        } else if t.is_dir() {
            FileKind::Directory
        } else if t.is_symlink() {
            FileKind::Symlink
        } else if t.is_fifo() {
            FileKind::Fifo
        } else if t.is_char_device() {
            FileKind::CharDevice
        } else if t.is_block_device() {
            FileKind::BlockDevice
        } else {
            FileKind::Socket
        }
    }

    /// The kind with its article, as in "it is a FIFO".
    pub fn described(self) -> &'static str {
        match self {
            FileKind::Regular => "a regular file",
            FileKind::Directory => "a directory",
            FileKind::Symlink => "a symbolic link",
            FileKind::Fifo => "a FIFO",
            FileKind::CharDevice => "a character device",
            FileKind::BlockDevice => "a block device",
            FileKind::Socket => "a socket",
        }
    }

    /// True for the kinds written in place rather than replaced.
    pub fn is_stream(self) -> bool {
        matches!(self, FileKind::Fifo | FileKind::CharDevice)
    }
}

/// The clearer reason behind an error from following `path`: a dangling
/// symbolic link or a loop of them, which the system reports as "not found"
/// and "too many levels".
pub fn link_problem(path: &Path, error: &io::Error) -> Option<FileProblem> {
    if error.raw_os_error() == Some(rustix::io::Errno::LOOP.raw_os_error()) {
        return Some(FileProblem::LinkLoop);
    }
    let is_link = fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if error.kind() == io::ErrorKind::NotFound && is_link {
        return Some(FileProblem::DanglingLink(fs::read_link(path).unwrap_or_default()));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_common_kinds_are_told_apart() {
        let kind = |p: &str| FileKind::of(std::fs::symlink_metadata(p).unwrap().file_type());
        assert_eq!(kind("/dev/null"), FileKind::CharDevice);
        assert_eq!(kind("/"), FileKind::Directory);
        // Tests run in the package root, where file!() names this file.
        assert_eq!(kind(file!()), FileKind::Regular);
        assert!(FileKind::CharDevice.is_stream() && FileKind::Fifo.is_stream());
        assert!(!FileKind::Directory.is_stream() && !FileKind::Socket.is_stream());
    }

    #[test]
    fn dangling_links_and_loops_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let (dangling, looped) = (dir.path().join("d"), dir.path().join("l"));
        std::os::unix::fs::symlink("nowhere", &dangling).unwrap();
        std::os::unix::fs::symlink("l", &looped).unwrap();
        let problem = |p: &Path| link_problem(p, &fs::metadata(p).unwrap_err());
        assert_eq!(problem(&dangling), Some(FileProblem::DanglingLink("nowhere".into())));
        assert_eq!(problem(&looped), Some(FileProblem::LinkLoop));
        assert_eq!(problem(&dir.path().join("absent")), None);
    }
}
