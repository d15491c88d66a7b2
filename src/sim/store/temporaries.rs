//! The temporary files of writes in progress. Each is created beside its
//! destination with a random part in its name and `O_EXCL` (so no planted
//! file or link is ever followed), named short enough that any destination
//! name fits (`.` + at most 24 bytes of the destination's name + `.` + six
//! random characters + `.alvis-tmp`), and locked while in use.
//!
//! One is removed on every error path (dropping it), on SIGINT, SIGTERM,
//! SIGHUP and SIGQUIT (through [`while_removed`], called by the signal
//! handler), and, when SIGKILL or a power cut left one behind, by the next
//! write in the same directory (whatever its destination: the explorer's
//! saves take a new name each time): a leftover is recognised by its name,
//! its owner, its age and its lock, which no live writer has released.

use std::ffi::OsStr;
use std::fs::{self, File, OpenOptions, Permissions};
use std::io;
use std::os::unix::fs::{MetadataExt, OpenOptionsExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, PoisonError};
use std::time::Duration;

use rustix::fs::{FlockOperation, OFlags, flock};
use tempfile::NamedTempFile;

/// Every temporary name ends so.
const SUFFIX: &str = ".alvis-tmp";
/// Bytes of the destination's name kept in the temporary's name.
const NAME_PART: usize = 24;
/// Random characters in the name.
const RANDOM: usize = 6;

/// The temporaries of this process that are open now.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn live() -> MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Bytes of a long name kept before its hash.
const LONG_PART: usize = NAME_PART - 9;

/// The start of every temporary name for a destination called `name`: the
/// name itself when short, else its start, `~` and eight hex digits of its
/// FNV-1a, so that two destinations never share one (their writers would
/// take each other for one writing the same file).
fn prefix(name: &OsStr) -> String {
    let text = name.to_string_lossy();
    if text.len() <= NAME_PART {
        return format!(".{text}.");
    }
    let mut end = LONG_PART;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    let hash = crate::sim::model::fnv::fnv1a(name.as_encoded_bytes()) as u32;
    format!(".{}~{hash:08x}.", &text[..end])
}

/// True when `entry` is named as a temporary of some destination:
/// `.` + a name part + `.` + the random part + the suffix.
fn is_temporary_name(entry: &OsStr) -> bool {
    entry.to_str().is_some_and(|e| {
        let Some(rest) = e.strip_suffix(SUFFIX) else {
            return false;
        };
        let Some(name_end) = rest.len().checked_sub(RANDOM + 1) else {
            return false;
        };
        let (head, random) = rest.split_at(name_end);
        e.starts_with('.')
            && (2..=1 + NAME_PART).contains(&head.len())
            && random.starts_with('.')
            && random[1..].bytes().all(|b| b.is_ascii_alphanumeric())
    })
}

/// True when `entry` is named as a temporary of a destination with `prefix`.
fn is_named_for(entry: &OsStr, prefix: &str) -> bool {
    is_temporary_name(entry)
        && entry
            .to_str()
            .is_some_and(|e| e.len() == prefix.len() + RANDOM + SUFFIX.len() && e.starts_with(prefix))
}

/// An open, locked temporary file, removed when dropped unless persisted.
pub struct Temporary {
    file: Option<NamedTempFile>,
}

impl Temporary {
    /// A new temporary in `dir` for the destination `name`, readable and
    /// writable as a new file made by `File::create` would be (the umask
    /// applies).
    pub fn create(dir: &Path, name: &OsStr) -> io::Result<Self> {
        let prefix = prefix(name);
        let file = tempfile::Builder::new()
            .prefix(&prefix)
            .suffix(SUFFIX)
            .rand_bytes(RANDOM)
            .permissions(Permissions::from_mode(0o666))
            .tempfile_in(dir)?;
        flock(file.as_file(), FlockOperation::NonBlockingLockExclusive)?;
        live().push(file.path().to_path_buf());
        Ok(Self { file: Some(file) })
    }

    /// The open file.
    pub fn file(&self) -> &File {
        self.file.as_ref().expect("present until persisted").as_file()
    }

    /// Rename the temporary over `target`. The list of live temporaries stays
    /// locked meanwhile, so a signal handler that is removing them cannot
    /// race the rename.
    pub fn persist(mut self, target: &Path) -> io::Result<()> {
        let mut live = live();
        let file = self.file.take().expect("present until persisted");
        let path = file.path().to_path_buf();
        let result = file.persist(target).map(drop).map_err(|e| e.error);
        live.retain(|p| p != &path);
        result
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        if let Some(file) = self.file.take() {
            let path = file.path().to_path_buf();
            drop(file);
            live().retain(|p| p != &path);
        }
    }
}

/// A temporary younger than this may be a live writer's between its
/// creation and its lock, so it is never taken for a leftover.
const STALE_AFTER: Duration = Duration::from_secs(10);

/// A leftover temporary: named as ours for this destination, a regular file
/// with this owner, old enough to have been locked, and not locked by any
/// writer.
fn is_stale(path: &Path, owner: u32) -> bool {
    let flags = (OFlags::NOFOLLOW | OFlags::NONBLOCK).bits() as i32;
    let Ok(file) = OpenOptions::new().read(true).custom_flags(flags).open(path) else {
        return false;
    };
    let old = |m: &fs::Metadata| {
        m.modified()
            .is_ok_and(|t| t.elapsed().is_ok_and(|age| age >= STALE_AFTER))
    };
    let ours = file
        .metadata()
        .is_ok_and(|m| m.is_file() && m.uid() == owner && old(&m));
    ours && flock(&file, FlockOperation::NonBlockingLockExclusive).is_ok()
}

/// Whether another writer holds a temporary of the destination `name` in
/// `dir` now (its lock taken), besides `mine`: two processes never write
/// one file at once.
pub fn another_writer(dir: &Path, name: &OsStr, mine: &Temporary) -> bool {
    let prefix = prefix(name);
    let mine = mine
        .file
        .as_ref()
        .and_then(|f| f.path().file_name().map(OsStr::to_os_string));
    let Ok(entries) = fs::read_dir(dir) else {
        return false;
    };
    entries.filter_map(Result::ok).any(|entry| {
        let entry_name = entry.file_name();
        is_named_for(&entry_name, &prefix) && Some(&entry_name) != mine.as_ref() && is_held(&entry.path())
    })
}

/// Whether a live writer holds `path`'s lock.
fn is_held(path: &Path) -> bool {
    let flags = (OFlags::NOFOLLOW | OFlags::NONBLOCK).bits() as i32;
    OpenOptions::new()
        .read(true)
        .custom_flags(flags)
        .open(path)
        .is_ok_and(|file| flock(&file, FlockOperation::NonBlockingLockShared).is_err())
}

/// Remove the leftover temporaries in `dir`, of any destination, those owned
/// by `owner` that no live writer holds.
pub fn remove_stale(dir: &Path, owner: u32) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.filter_map(Result::ok) {
        let path = entry.path();
        if is_temporary_name(&entry.file_name()) && is_stale(&path, owner) {
            let _ = fs::remove_file(&path);
        }
    }
}

/// Remove every live temporary of this process, then run `then` while no
/// write can complete: the signal handler ends the process in `then`.
pub fn while_removed<T>(then: impl FnOnce() -> T) -> T {
    let live = live();
    for path in live.iter() {
        let _ = fs::remove_file(path);
    }
    let result = then();
    drop(live);
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn names_are_short_and_recognised() {
        let long = "x".repeat(250);
        assert_eq!(prefix(OsStr::new(&long)).len(), 1 + NAME_PART + 1);
        // A multi-byte character is never cut in half; a long name ends in
        // its hash.
        let accented = prefix(OsStr::new(&"é".repeat(20)));
        assert!(accented.starts_with(&format!(".{}~", "é".repeat(7))), "{accented}");
        assert!(accented.len() <= 1 + NAME_PART + 1);
        assert_eq!(prefix(OsStr::new(&"é".repeat(12))), format!(".{}.", "é".repeat(12)));
        let p = prefix(OsStr::new("fig7.csv"));
        assert!(is_named_for(OsStr::new(".fig7.csv.a1B2c3.alvis-tmp"), &p));
        assert!(!is_named_for(OsStr::new(".fig7.csv.a1B2c.alvis-tmp"), &p));
        assert!(!is_named_for(OsStr::new(".fig7.csv.a1B2c3.tmp"), &p));
        assert!(!is_named_for(OsStr::new(".other.a1B2c3.alvis-tmp"), &p));
    }

    #[test]
    fn a_dropped_temporary_is_removed_and_a_persisted_one_renamed() {
        let dir = tempfile::tempdir().unwrap();
        let temp = Temporary::create(dir.path(), OsStr::new("a.txt")).unwrap();
        assert_eq!(names(dir.path()).len(), 1);
        assert!(live().contains(&temp.file.as_ref().unwrap().path().to_path_buf()));
        drop(temp);
        assert!(names(dir.path()).is_empty());
        let temp = Temporary::create(dir.path(), OsStr::new("a.txt")).unwrap();
        let path = temp.file.as_ref().unwrap().path().to_path_buf();
        temp.persist(&dir.path().join("a.txt")).unwrap();
        assert_eq!(names(dir.path()), ["a.txt"]);
        assert!(!live().contains(&path));
    }

    #[test]
    fn only_old_unlocked_leftovers_are_removed_whatever_their_destination() {
        let dir = tempfile::tempdir().unwrap();
        let past = std::time::SystemTime::now() - 2 * STALE_AFTER;
        let plant = |name: &str, old: bool| {
            let path = dir.path().join(name);
            fs::write(&path, "half").unwrap();
            if old {
                File::options()
                    .write(true)
                    .open(&path)
                    .unwrap()
                    .set_modified(past)
                    .unwrap();
            }
        };
        plant(".a.txt.Zz9Yy8.alvis-tmp", true);
        // Another destination's leftover (the explorer's saves take new names).
        plant(".paper-alvis-seed1-iter12.Qq1Rr2.alvis-tmp", true);
        // A fresh one may be a writer's that has not locked it yet.
        plant(".a.txt.Xx7Ww6.alvis-tmp", false);
        // Not named as a temporary.
        plant(".a.txt.Zz9Yy8.tmp", true);
        let held = Temporary::create(dir.path(), OsStr::new("a.txt")).unwrap();
        let owner = held.file().metadata().unwrap().uid();
        remove_stale(dir.path(), owner);
        let left = names(dir.path());
        assert!(!left.contains(&".a.txt.Zz9Yy8.alvis-tmp".to_string()), "{left:?}");
        assert!(!left.iter().any(|n| n.starts_with(".paper")), "{left:?}");
        assert!(left.contains(&".a.txt.Xx7Ww6.alvis-tmp".to_string()), "{left:?}");
        assert!(left.contains(&".a.txt.Zz9Yy8.tmp".to_string()), "{left:?}");
        assert_eq!(left.len(), 3, "the live temporary stays: {left:?}");
        assert!(held.file.as_ref().unwrap().path().exists());
    }

    #[test]
    fn a_destination_being_written_is_refused_to_a_second_writer() {
        let dir = tempfile::tempdir().unwrap();
        let first = Temporary::create(dir.path(), OsStr::new("out.csv")).unwrap();
        let second = Temporary::create(dir.path(), OsStr::new("out.csv")).unwrap();
        assert!(another_writer(dir.path(), OsStr::new("out.csv"), &second));
        // Another file, even one whose name starts the same, is no conflict.
        let other = Temporary::create(dir.path(), OsStr::new("out.csv.bak")).unwrap();
        assert!(!another_writer(dir.path(), OsStr::new("out.csv.bak"), &other));
        drop(first);
        assert!(!another_writer(dir.path(), OsStr::new("out.csv"), &second));
        // Long names that share their first 24 bytes have temporaries apart.
        let a = OsStr::new("figure7-paper-seed1-reps75-a.csv");
        let b = OsStr::new("figure7-paper-seed1-reps75-b.csv");
        assert_ne!(prefix(a), prefix(b));
        assert!(prefix(a).len() <= NAME_PART + 2);
        let ta = Temporary::create(dir.path(), a).unwrap();
        let tb = Temporary::create(dir.path(), b).unwrap();
        assert!(!another_writer(dir.path(), a, &ta) && !another_writer(dir.path(), b, &tb));
    }

    #[test]
    fn a_planted_link_named_as_a_leftover_is_neither_followed_nor_removed() {
        let dir = tempfile::tempdir().unwrap();
        let victim = dir.path().join("victim");
        fs::write(&victim, "keep").unwrap();
        let planted = dir.path().join(".a.txt.Zz9Yy8.alvis-tmp");
        std::os::unix::fs::symlink(&victim, &planted).unwrap();
        remove_stale(dir.path(), fs::metadata(&victim).unwrap().uid());
        assert!(fs::symlink_metadata(&planted).is_ok());
        assert_eq!(fs::read_to_string(&victim).unwrap(), "keep");
    }
}
