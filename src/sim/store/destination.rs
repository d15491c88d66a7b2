//! Where an output goes, decided before any work is done: standard output
//! (`-`), a character device or FIFO (written in place, never replaced), or a
//! regular file, new or existing, at the end of any symbolic links (replaced
//! atomically by [`crate::sim::store::atomic`]). A directory, a socket or a block device
//! is refused, as is a file whose directory is missing or not writable.

use std::fs::{self, OpenOptions};
use std::io::{self, Write};
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};

use crate::sim::model::error::{FileProblem, LoadError};
use crate::sim::store::atomic::{self, dir_of, io_error};
use crate::sim::store::file_kind::FileKind;
use crate::sim::store::temporaries::Temporary;

/// Links followed before giving up, as the kernel does (`MAXSYMLINKS`).
const MAX_LINKS: usize = 40;

/// A checked destination.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Destination {
    /// `-`: standard output.
    Stdout,
    /// An existing character device or FIFO, opened and written in place.
    Stream(PathBuf),
    /// A regular file, replaced (or created) atomically.
    File {
        /// The path as given, for messages.
        path: PathBuf,
        /// Where its symbolic links end: the file actually replaced.
        target: PathBuf,
    },
}

/// Check `path` as a destination, then write `contents` to it.
pub fn write(path: &Path, contents: &[u8]) -> Result<(), LoadError> {
    Destination::check(path)?.write(contents)
}

/// Follow `path` through symbolic links to the entry they end at, which
/// need not exist (a dangling link names the file to create).
fn resolve(path: &Path) -> Result<PathBuf, LoadError> {
    let mut current = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let next = fs::read_link(&current).map_err(|e| io_error(path, "cannot write", e))?;
                current = dir_of(&current).join(next);
            }
            _ => return Ok(current),
        }
    }
    Err(LoadError::file(path, FileProblem::LinkLoop))
}

/// The directory of a new or replaced file must exist and take a new file:
/// a temporary made and removed at once proves both.
fn check_directory(path: &Path, target: &Path) -> Result<(), LoadError> {
    let dir = dir_of(target);
    match fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => return Err(LoadError::file(path, FileProblem::NotADirectory(dir.to_path_buf()))),
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            return Err(LoadError::file(path, FileProblem::NoDirectory(dir.to_path_buf())));
        }
        Err(e) => return Err(io_error(path, "cannot write", e)),
    }
    let name = target.file_name().unwrap_or(path.as_os_str());
    Temporary::create(dir, name)
        .map(drop)
        .map_err(|e| io_error(path, "cannot write into its directory", e))
}

/// Make sure `dir` is a directory, creating it (and its parents) if missing.
pub fn ensure_directory(dir: &Path) -> Result<(), LoadError> {
    match fs::metadata(dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => Err(LoadError::file(dir, FileProblem::NotADirectory(dir.to_path_buf()))),
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            fs::create_dir_all(dir).map_err(|e| io_error(dir, "cannot create the directory", e))
        }
        Err(e) => Err(io_error(dir, "cannot use the directory", e)),
    }
}

impl Destination {
    /// Decide where `path` goes, refusing what cannot be written.
    pub fn check(path: &Path) -> Result<Self, LoadError> {
        if path.as_os_str() == "-" {
            return Ok(Self::Stdout);
        }
        let target = resolve(path)?;
        let kind = match fs::symlink_metadata(&target) {
            Ok(m) => Some(FileKind::of(m.file_type())),
            // A missing file, or a file where its directory should be: the
            // directory check below names the problem.
            Err(e) if matches!(e.kind(), io::ErrorKind::NotFound | io::ErrorKind::NotADirectory) => None,
            Err(e) => return Err(io_error(path, "cannot write", e)),
        };
        match kind {
            Some(k) if k.is_stream() => Ok(Self::Stream(path.to_path_buf())),
            Some(FileKind::Regular) | None => {
                check_directory(path, &target)?;
                Ok(Self::File {
                    path: path.to_path_buf(),
                    target,
                })
            }
            Some(k) => Err(LoadError::file(path, FileProblem::NotWritable(k.described()))),
        }
    }

    /// [`Destination::check`] for an optional path.
    pub fn check_optional(path: Option<&Path>) -> Result<Option<Self>, LoadError> {
        path.map(Self::check).transpose()
    }

    /// The path as given (`-` for standard output).
    pub fn path(&self) -> &Path {
        match self {
            Self::Stdout => Path::new("-"),
            Self::Stream(path) | Self::File { path, .. } => path,
        }
    }

    /// Write `contents`: to standard output, into the device or FIFO, or
    /// atomically over the file (an existing file survives any failure).
    pub fn write(&self, contents: &[u8]) -> Result<(), LoadError> {
        match self {
            Self::Stdout => {
                let mut out = io::stdout().lock();
                out.write_all(contents)
                    .and_then(|()| out.flush())
                    .map_err(|e| io_error(self.path(), "cannot write", e))
            }
            Self::Stream(path) => {
                // Never make a terminal opened here the controlling one.
                let noctty = rustix::fs::OFlags::NOCTTY.bits() as i32;
                let mut stream = OpenOptions::new()
                    .write(true)
                    .custom_flags(noctty)
                    .open(path)
                    .map_err(|e| io_error(path, "cannot open", e))?;
                stream
                    .write_all(contents)
                    .and_then(|()| stream.flush())
                    .map_err(|e| io_error(path, "cannot write", e))
            }
            Self::File { path, target } => atomic::replace(path, target, contents),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(path: &Path) -> String {
        Destination::check(path).unwrap_err().to_string()
    }

    #[test]
    fn each_kind_of_destination_is_told_apart() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(Destination::check(Path::new("-")).unwrap(), Destination::Stdout);
        let null = Path::new("/dev/null");
        assert_eq!(Destination::check(null).unwrap(), Destination::Stream(null.into()));
        let fifo = dir.path().join("fifo");
        rustix::fs::mkfifoat(rustix::fs::CWD, &fifo, rustix::fs::Mode::from_raw_mode(0o600)).unwrap();
        assert_eq!(Destination::check(&fifo).unwrap(), Destination::Stream(fifo.clone()));
        let new = dir.path().join("new.csv");
        let checked = Destination::check(&new).unwrap();
        assert_eq!(
            checked,
            Destination::File {
                path: new.clone(),
                target: new.clone()
            }
        );
        assert_eq!(
            fs::read_dir(dir.path()).unwrap().count(),
            1,
            "the check leaves nothing behind"
        );
    }

    #[test]
    fn links_are_followed_to_their_target_even_when_it_is_missing() {
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("link.csv");
        std::os::unix::fs::symlink("sub/real.csv", &link).unwrap();
        fs::create_dir(dir.path().join("sub")).unwrap();
        let target = dir.path().join("sub/real.csv");
        assert_eq!(
            Destination::check(&link).unwrap(),
            Destination::File {
                path: link.clone(),
                target: target.clone()
            }
        );
        fs::write(&target, "old").unwrap();
        let chained = dir.path().join("chained.csv");
        std::os::unix::fs::symlink("link.csv", &chained).unwrap();
        assert_eq!(
            Destination::check(&chained).unwrap(),
            Destination::File { path: chained, target }
        );
        let looped = dir.path().join("loop.csv");
        std::os::unix::fs::symlink("loop.csv", &looped).unwrap();
        assert!(refusal(&looped).ends_with("loop.csv: is a loop of symbolic links"));
    }

    #[test]
    fn directories_sockets_and_missing_directories_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        assert!(refusal(dir.path()).ends_with(
            "cannot write: it is a directory (only a regular file, a character device or a FIFO can be written)"
        ));
        let socket = dir.path().join("s.sock");
        let _listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
        assert!(refusal(&socket).contains("it is a socket"));
        let missing = dir.path().join("no/x.csv");
        assert!(
            refusal(&missing).ends_with("/no' does not exist"),
            "{}",
            refusal(&missing)
        );
        let file = dir.path().join("f");
        fs::write(&file, "").unwrap();
        assert!(refusal(&file.join("x.csv")).ends_with("/f' is not a directory"));
        let err = ensure_directory(&file).unwrap_err().to_string();
        assert!(err.ends_with("/f' is not a directory"), "{err}");
        ensure_directory(&dir.path().join("a/b")).unwrap();
        ensure_directory(&dir.path().join("a/b")).unwrap();
    }
}
