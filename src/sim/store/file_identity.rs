//! Whether two paths name one file, so a command never writes over its own
//! input or writes two outputs into one file (one of them would be lost): an
//! existing regular file is known by its device and inode (links and hard
//! links included), a new one by its canonical directory and name.

use std::fs;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

use super::atomic::dir_of;

/// A file's identity.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Identity {
    /// An existing regular file.
    Inode(u64, u64),
    /// A file not yet made: where it would be.
    New(PathBuf),
}

/// The identity of the regular file `path` names (following links), or of
/// the new file it would make; `None` for devices, FIFOs and standard output,
/// which two outputs may share.
pub fn of(path: &Path) -> Option<Identity> {
    if path.as_os_str() == "-" {
        return None;
    }
    match fs::metadata(path) {
        Ok(m) if m.is_file() => Some(Identity::Inode(m.dev(), m.ino())),
        Ok(_) => None,
        Err(_) => {
            let dir = fs::canonicalize(dir_of(path)).ok()?;
            Some(Identity::New(dir.join(path.file_name()?)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_and_relative_paths_name_one_file() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("a.csv");
        fs::write(&file, "x").unwrap();
        std::os::unix::fs::symlink("a.csv", dir.path().join("link")).unwrap();
        fs::hard_link(&file, dir.path().join("hard")).unwrap();
        let same = |name: &str| of(&dir.path().join(name));
        assert_eq!(same("a.csv"), same("link"));
        assert_eq!(same("a.csv"), same("hard"));
        assert_eq!(same("new.csv"), of(&dir.path().join(".").join("new.csv")));
        assert_ne!(same("a.csv"), same("new.csv"));
        assert_eq!(of(Path::new("/dev/null")), None);
        assert_eq!(of(Path::new("-")), None);
    }
}
