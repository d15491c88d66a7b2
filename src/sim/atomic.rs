//! Writes that cannot lose data: the new contents go to a temporary file in
//! the destination's directory, are flushed to disk, and only then renamed
//! over the destination. A failure at any point leaves an existing file as it
//! was.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use super::error::LoadError;

fn io(path: &Path, action: &'static str, source: std::io::Error) -> LoadError {
    LoadError::Io {
        path: path.to_path_buf(),
        action,
        source,
    }
}

/// Replace `path` with `contents` atomically.
pub fn write(path: &Path, contents: &[u8]) -> Result<(), LoadError> {
    if path.is_dir() {
        return Err(io(
            path,
            "cannot write",
            std::io::Error::new(std::io::ErrorKind::IsADirectory, "the path is a directory"),
        ));
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = (|| {
        let mut file = fs::File::create(&tmp).map_err(|e| io(path, "cannot create a temporary file beside it", e))?;
        file.write_all(contents).map_err(|e| io(path, "cannot write", e))?;
        file.sync_all().map_err(|e| io(path, "cannot flush", e))?;
        fs::rename(&tmp, path).map_err(|e| io(path, "cannot replace", e))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Read a whole file as text.
pub fn read(path: &Path) -> Result<String, LoadError> {
    fs::read_to_string(path).map_err(|e| io(path, "cannot read", e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("alvis-atomic-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.txt");
        write(&path, b"one").unwrap();
        write(&path, b"two").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 1);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_write_names_the_file_and_keeps_nothing_half_written() {
        let dir = std::env::temp_dir().join(format!("alvis-atomic-dir-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let err = write(&dir, b"x").unwrap_err().to_string();
        assert!(err.contains("the path is a directory"), "{err}");
        let missing = dir.join("no/such/dir/file.ron");
        let err = write(&missing, b"x").unwrap_err().to_string();
        assert!(err.starts_with(&missing.display().to_string()), "{err}");
        fs::remove_dir_all(&dir).unwrap();
    }
}
