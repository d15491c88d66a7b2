//! Writes that cannot lose data: the new contents go to a temporary file in
//! the destination's directory (see [`crate::sim::store::temporaries`]), are flushed to
//! disk, and only then renamed over the destination. A failure at any point
//! leaves an existing file as it was and no temporary behind. The replaced
//! file keeps its permission bits and, where the system allows, its owner
//! and group; hard links to the old file keep the old contents.

use std::fs::{self, File, Metadata};
use std::io::{self, Write};
use std::os::unix::fs::MetadataExt;
use std::path::Path;

use crate::sim::model::error::LoadError;
use crate::sim::store::temporaries::{self, Temporary};

/// An I/O failure on `path`, saying what was being attempted.
pub(crate) fn io_error(path: &Path, action: &'static str, source: io::Error) -> LoadError {
    LoadError::Io {
        path: path.to_path_buf(),
        action,
        source,
    }
}

/// The directory a file is in (`.` for a bare name).
pub(crate) fn dir_of(path: &Path) -> &Path {
    path.parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// Give the temporary the mode, owner and group of the file it replaces.
/// The owner goes first, because changing it clears set-id bits.
fn keep_attributes(file: &File, old: &Metadata) -> std::io::Result<()> {
    let new = file.metadata()?;
    if (new.uid(), new.gid()) != (old.uid(), old.gid()) {
        // Only root may give a file away; anyone else's copy becomes theirs,
        // as an editor's would.
        let _ = std::os::unix::fs::fchown(file, Some(old.uid()), Some(old.gid()));
    }
    file.set_permissions(old.permissions())
}

/// Replace the regular file `target` (named `path` in messages) with
/// `contents`, or create it.
pub fn replace(path: &Path, target: &Path, contents: &[u8]) -> Result<(), LoadError> {
    let dir = dir_of(target);
    let name = target.file_name().unwrap_or(path.as_os_str());
    let old = fs::metadata(target).ok().filter(Metadata::is_file);
    let temp =
        Temporary::create(dir, name).map_err(|e| io_error(path, "cannot create a temporary file beside it", e))?;
    let owner = temp
        .file()
        .metadata()
        .map_err(|e| io_error(path, "cannot write", e))?
        .uid();
    if temporaries::another_writer(dir, name, &temp) {
        return Err(LoadError::file(path, crate::sim::model::error::FileProblem::Busy));
    }
    temporaries::remove_stale(dir, owner);
    if let Some(old) = &old {
        keep_attributes(temp.file(), old).map_err(|e| io_error(path, "cannot keep its mode", e))?;
    }
    let mut file = temp.file();
    file.write_all(contents)
        .map_err(|e| io_error(path, "cannot write", e))?;
    file.sync_all().map_err(|e| io_error(path, "cannot flush", e))?;
    temp.persist(target).map_err(|e| io_error(path, "cannot replace", e))?;
    // The rename is durable once the directory is; a directory that cannot be
    // synced (some network file systems) still holds the renamed file.
    if let Ok(dir) = File::open(dir) {
        let _ = dir.sync_all();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use std::os::unix::fs::{FileTypeExt, PermissionsExt};

    use super::*;
    use crate::sim::store::destination::write;

    fn entries(dir: &Path) -> usize {
        fs::read_dir(dir).unwrap().count()
    }

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write(&path, b"one").unwrap();
        write(&path, b"two").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(entries(dir.path()), 1);
    }

    #[test]
    fn the_mode_is_kept_and_a_link_is_written_through() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.ron");
        fs::write(&real, "old").unwrap();
        fs::set_permissions(&real, fs::Permissions::from_mode(0o600)).unwrap();
        let link = dir.path().join("link.ron");
        std::os::unix::fs::symlink("real.ron", &link).unwrap();
        write(&link, b"new").unwrap();
        assert!(fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        assert_eq!(fs::metadata(&real).unwrap().permissions().mode() & 0o7777, 0o600);
        assert_eq!(entries(dir.path()), 2);
    }

    #[test]
    fn a_long_name_fits_and_devices_are_written_in_place() {
        let dir = tempfile::tempdir().unwrap();
        let long = dir.path().join("n".repeat(250));
        write(&long, b"x").unwrap();
        assert_eq!(fs::read_to_string(&long).unwrap(), "x");
        write(Path::new("/dev/null"), b"discarded").unwrap();
        assert!(fs::metadata("/dev/null").unwrap().file_type().is_char_device());
        let full = write(Path::new("/dev/full"), b"x").unwrap_err().to_string();
        assert!(
            full.starts_with("/dev/full: cannot write: No space left on device"),
            "{full}"
        );
        assert!(
            !fs::metadata("/dev/full").unwrap().is_file(),
            "a device is never replaced"
        );
    }

    #[test]
    fn a_leftover_of_a_killed_writer_is_removed_by_the_next_write() {
        let dir = tempfile::tempdir().unwrap();
        let leftover = dir.path().join(".s.ron.Ab12Cd.alvis-tmp");
        fs::write(&leftover, "half a snapshot").unwrap();
        // Killed a minute ago: old enough not to be a live writer's.
        let past = std::time::SystemTime::now() - std::time::Duration::from_secs(60);
        File::options()
            .write(true)
            .open(&leftover)
            .unwrap()
            .set_modified(past)
            .unwrap();
        write(&dir.path().join("s.ron"), b"whole").unwrap();
        assert!(!leftover.exists());
        assert_eq!(entries(dir.path()), 1);
    }
}
