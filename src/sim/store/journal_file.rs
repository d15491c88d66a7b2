//! The journal as a file that grows as the session goes (`--record`) and
//! plays it again (`--replay`): one RON record per line, each appended and
//! flushed when it happens, so a crash loses nothing already done. Each
//! record ends in a RON comment with the FNV-1a checksum of its text, so an
//! edit is detected as a snapshot's is (`--allow-edited` reads it anyway);
//! format 1 files, written before, carry none.
//!
//! ```text
//! Start(format_version: 2, net: "8c0f…", start: (…the preset…), paired: false) // fnv1a 3f0c…
//! Change(at: 1200, change: Set("alvis.k_r=2")) // fnv1a 91d2…
//! Change(at: 1450, change: Pose(4)) // fnv1a 0b7e…
//! Branch(at: 1300) // fnv1a 5a11…
//! Change(at: 1300, change: Policy(Random)) // fnv1a c4e9…
//! ```
//! `Branch(at)` drops every change after `at` (the user went back to `at`
//! and changed something there); a later `Start` (a reset) begins again.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::sim::model::error::{FieldError, FileProblem, LoadError};
use crate::sim::model::fnv::fnv1a;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::journal::{Change, Entry, Journal};
use crate::sim::model::validate::format_version_in;
use crate::sim::store::destination::Destination;
use crate::sim::store::preset_file::{self, Origin};

/// The journal file format this build writes; it reads this and the
/// format before it, whose records carry no checksum.
pub const JOURNAL_FORMAT: u32 = 2;

/// What separates a record from its checksum on a line.
const MARK: &str = " // fnv1a ";

/// A record's line: its text and the checksum of that text.
fn line_of(record: &Record) -> String {
    sealed(&ron::to_string(record).expect("a record always serialises")) + "\n"
}

/// `text` with its checksum, as a line of a journal ends (without the
/// newline).
pub fn sealed(text: &str) -> String {
    format!("{text}{MARK}{:016x}", fnv1a(text.as_bytes()))
}

/// Whether a line's record matches its checksum: `None` where it has none.
fn checked(line: &str) -> Option<bool> {
    let (text, sum) = line.rsplit_once(MARK)?;
    Some(sum.trim() == format!("{:016x}", fnv1a(text.as_bytes())))
}

/// One line of a journal file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Record {
    /// A session begins: the run's preset and the network it ran with.
    Start {
        /// Always [`JOURNAL_FORMAT`].
        format_version: u32,
        /// FNV-1a of the network's compact RON, to refuse another one.
        net: String,
        /// The preset, its policy the one launched.
        start: Box<Preset>,
        /// Goals from a stream of their own.
        paired: bool,
    },
    /// A change at an iteration.
    Change {
        /// The iteration.
        at: u64,
        /// What changed.
        change: Change,
    },
    /// Every change after `at` is void.
    Branch {
        /// Where the run branched.
        at: u64,
    },
}

/// The checksum a journal file names its network by.
pub fn net_digest(net: &FkNet) -> String {
    let text = ron::to_string(net).expect("a network always serialises");
    format!("{:016x}", fnv1a(text.as_bytes()))
}

impl Record {
    /// The record that starts a session of `journal` run with `net`.
    pub fn start(journal: &Journal, net: &FkNet) -> Self {
        Record::Start {
            format_version: JOURNAL_FORMAT,
            net: net_digest(net),
            start: Box::new(journal.start.clone()),
            paired: journal.paired,
        }
    }

    /// A session's first records: its start and the changes it already has.
    pub fn session(journal: &Journal, net: &FkNet) -> Vec<Self> {
        std::iter::once(Self::start(journal, net))
            .chain(journal.entries.iter().map(Self::change))
            .collect()
    }

    /// The record of an entry.
    pub fn change(entry: &Entry) -> Self {
        Record::Change {
            at: entry.at,
            change: entry.change.clone(),
        }
    }
}

/// An open journal file, appended to line by line.
#[derive(Debug)]
pub struct Recorder {
    file: File,
    path: PathBuf,
    /// Made by this recorder (not a device or FIFO written in place).
    new_file: bool,
}

impl Recorder {
    /// Open `path` for a new recording, checked as every output is: never an
    /// existing regular file (a journal is never overwritten, and two
    /// sessions never mix in one: the file is made with `O_EXCL` and locked
    /// while recording), a character device or FIFO written in place, never
    /// standard output (the explorer draws on it).
    pub fn create(path: &Path) -> Result<Self, LoadError> {
        let new_file = match Destination::check(path)? {
            Destination::Stdout => return Err(LoadError::file(path, FileProblem::RecordToScreen)),
            Destination::Stream(_) => false,
            Destination::File { .. } => true,
        };
        let file = OpenOptions::new()
            .append(true)
            .create_new(new_file)
            .custom_flags(rustix::fs::OFlags::NOCTTY.bits() as i32)
            .open(path)
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::AlreadyExists => LoadError::file(path, FileProblem::JournalExists),
                _ => io(path, "cannot create", e),
            })?;
        if new_file && rustix::fs::flock(&file, rustix::fs::FlockOperation::NonBlockingLockExclusive).is_err() {
            return Err(LoadError::file(path, FileProblem::Busy));
        }
        Ok(Self {
            file,
            path: path.to_path_buf(),
            new_file,
        })
    }

    /// Write a session's first records; should that fail, remove the file
    /// this recorder made, so a failed start leaves nothing behind.
    pub fn begin(mut self, records: &[Record]) -> Result<Self, LoadError> {
        let written = records.iter().try_for_each(|r| self.write(r));
        let synced = written.and_then(|()| self.file.sync_data().map_err(|e| io(&self.path, "cannot write", e)));
        match synced {
            Ok(()) => Ok(self),
            Err(e) => {
                if self.new_file {
                    let _ = std::fs::remove_file(&self.path);
                }
                Err(e)
            }
        }
    }

    /// Append one record and flush it to the operating system.
    pub fn write(&mut self, record: &Record) -> Result<(), LoadError> {
        let line = line_of(record);
        self.file
            .write_all(line.as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| io(&self.path, "cannot write", e))
    }
}

fn io(path: &Path, action: &'static str, source: std::io::Error) -> LoadError {
    LoadError::Io {
        path: path.to_path_buf(),
        action,
        source,
    }
}

/// A journal read back, with the network it must run with.
#[derive(Clone, Debug)]
pub struct Replay {
    /// The journal of the file's last session.
    pub journal: Journal,
    /// Its network.
    pub net: FkNet,
    /// What was left out, if anything: a last line cut short.
    pub dropped: Option<String>,
}

/// Why a line's record is not the one written, if it is not: its checksum
/// does not match, or a format 2 session's line has none. `edited` allows
/// both, as `--allow-edited` does for snapshots.
fn unwritten(line: &str, record: &Record, checksummed: bool, edited: bool) -> Option<&'static str> {
    let required = match record {
        Record::Start { format_version, .. } => *format_version >= 2,
        _ => checksummed,
    };
    match checked(line) {
        _ if edited => None,
        Some(false) => Some("was edited: its checksum does not match (--allow-edited replays it anyway)"),
        None if required => Some("has no checksum, which format 2 records carry (--allow-edited replays it anyway)"),
        _ => None,
    }
}

/// Read a journal file: the last session in it, with its network (found
/// beside the file or among the shipped ones) checked against the recorded
/// one; `edited` reads records whose checksums do not match.
pub fn read(path: &Path, edited: bool) -> Result<Replay, LoadError> {
    let text = super::input::read_text(path)?;
    let mut session: Option<(String, Journal)> = None;
    let mut checksummed = false;
    let mut dropped = None;
    let lines: Vec<(usize, &str)> = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()).collect();
    for (k, &(i, line)) in lines.iter().enumerate() {
        // The crash case: the session ended while its last record was being
        // written (cut in its text or in its checksum). Everything before it
        // is replayed.
        let torn = k + 1 == lines.len() && k > 0 && !text.ends_with('\n');
        let record = match ron::from_str::<Record>(line) {
            Ok(record) => match unwritten(line, &record, checksummed, edited) {
                None => record,
                Some(_) if torn => {
                    dropped = Some(cut_short(path, i, k));
                    break;
                }
                Some(problem) => {
                    return Err(LoadError::invalid(
                        path,
                        FieldError::new(format!("line {}", i + 1), problem),
                    ));
                }
            },
            Err(_) if torn => {
                dropped = Some(cut_short(path, i, k));
                break;
            }
            Err(e) => {
                let mut error = LoadError::parse(path, &e);
                if let LoadError::Parse { line, .. } = &mut error {
                    *line = i + 1;
                }
                return Err(error);
            }
        };
        if let Record::Start { format_version, .. } = &record {
            checksummed = *format_version >= 2;
        }
        let at_line = |e: FieldError| LoadError::invalid(path, e.under(&format!("line {}", i + 1)));
        take(&mut session, record).map_err(at_line)?;
    }
    let (digest, journal) =
        session.ok_or_else(|| LoadError::invalid(path, FieldError::whole("has no Start record")))?;
    journal.validate().map_err(|e| LoadError::invalid(path, e))?;
    let net = preset_file::load_network(&journal.start, &Origin::File(path.to_path_buf()))?;
    if net_digest(&net) != digest {
        let problem = format!(
            "the network '{}' found for it is not the one it was recorded with",
            journal.start.network
        );
        return Err(LoadError::invalid(path, FieldError::new("net", problem)));
    }
    Ok(Replay { journal, net, dropped })
}

/// What a replay says of a last line cut short (line `i`, after `k` records).
fn cut_short(path: &Path, i: usize, k: usize) -> String {
    format!(
        "{}: line {} is cut short (the recording stopped while writing it): replaying the {k} complete records before it",
        path.display(),
        i + 1
    )
}

/// Fold one record into the session read so far.
fn take(session: &mut Option<(String, Journal)>, record: Record) -> Result<(), FieldError> {
    match (record, session.as_mut()) {
        (
            Record::Start {
                format_version: v,
                net,
                start,
                paired,
            },
            _,
        ) => {
            format_version_in(v, 1, JOURNAL_FORMAT)?;
            let journal = Journal {
                start: *start,
                paired,
                begins: 0,
                entries: Vec::new(),
            };
            *session = Some((net, journal));
        }
        (Record::Change { at, change }, Some((_, journal))) => journal.entries.push(Entry { at, change }),
        (Record::Branch { at }, Some((_, journal))) => journal.branch(at),
        (_, None) => return Err(FieldError::whole("comes before the Start record")),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::agent::policy::Policy;
    use crate::sim::model::preset::DEFAULT_PRESET;
    use crate::sim::model::run::Run;

    fn temp(name: &str) -> PathBuf {
        std::env::temp_dir().join(format!("alvis-journal-{name}-{}.ron", std::process::id()))
    }

    #[test]
    fn an_edited_record_is_refused_unless_edits_are_allowed() {
        let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        let journal = Journal::of(&Run::new(preset, net.clone()));
        let path = temp("edited");
        let start = line_of(&Record::start(&journal, &net));
        let change = line_of(&Record::Change {
            at: 10,
            change: Change::Set("alvis.q=0.05".into()),
        });
        std::fs::write(&path, format!("{start}{change}")).unwrap();
        assert_eq!(read(&path, false).unwrap().journal.entries.len(), 1);
        // One digit changed, the checksum kept.
        std::fs::write(&path, format!("{start}{}", change.replace("0.05", "0.06"))).unwrap();
        let err = read(&path, false).unwrap_err().to_string();
        assert!(err.contains("line 2") && err.contains("was edited"), "{err}");
        let edited = read(&path, true).unwrap();
        assert_eq!(edited.journal.entries[0].change, Change::Set("alvis.q=0.06".into()));
        // A format 2 record without its checksum is refused; cut inside the
        // checksum at the end, it is the crash case.
        let bare = change.split(MARK).next().unwrap().to_string();
        std::fs::write(&path, format!("{start}{bare}\n")).unwrap();
        assert!(read(&path, false).unwrap_err().to_string().contains("has no checksum"));
        std::fs::write(&path, format!("{start}{}", &change[..change.len() - 5])).unwrap();
        let torn = read(&path, false).unwrap();
        assert!(torn.dropped.is_some() && torn.journal.entries.is_empty());
        // Format 1, written before checksums, reads without them.
        let old = start
            .split(MARK)
            .next()
            .unwrap()
            .replace("format_version:2", "format_version:1");
        std::fs::write(&path, format!("{old}\n{bare}\n")).unwrap();
        assert_eq!(read(&path, false).unwrap().journal.entries.len(), 1);
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn a_recorded_session_reads_back_with_its_branches() {
        let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        let journal = Journal::of(&Run::new(preset, net.clone()));
        let path = temp("ok");
        let _ = std::fs::remove_file(&path);
        let mut recorder = Recorder::create(&path).unwrap();
        let entry = |at, change| Record::Change { at, change };
        for record in [
            Record::start(&journal, &net),
            entry(10, Change::Pose(2)),
            entry(30, Change::Set("alvis.q=0.05".into())),
            Record::Branch { at: 20 },
            entry(20, Change::Policy(Policy::Random)),
        ] {
            recorder.write(&record).unwrap();
        }
        let replay = read(&path, false).unwrap();
        assert_eq!(
            replay.journal.entries,
            [
                Entry {
                    at: 10,
                    change: Change::Pose(2)
                },
                Entry {
                    at: 20,
                    change: Change::Policy(Policy::Random)
                },
            ]
        );
        assert_eq!(replay.net, net);
        std::fs::write(&path, "Change(at: 1, change: Pose(2))\n").unwrap();
        let err = read(&path, false).unwrap_err().to_string();
        assert!(err.ends_with("line 1: comes before the Start record"), "{err}");
        std::fs::write(&path, "Start(\n").unwrap();
        let err = read(&path, false).unwrap_err().to_string();
        assert!(err.starts_with(&format!("{}:1:", path.display())), "{err}");
        std::fs::remove_file(&path).unwrap();
    }

    #[test]
    fn a_recording_never_overwrites_never_mixes_and_fails_at_its_start() {
        let dir = tempfile::tempdir().unwrap();
        let notes = dir.path().join("notes.txt");
        std::fs::write(&notes, "keep me").unwrap();
        let refusal = |p: &Path| Recorder::create(p).unwrap_err().to_string();
        assert!(refusal(&notes).ends_with(
            "notes.txt: cannot record: it already exists (a journal is never overwritten; choose a new name)"
        ));
        assert_eq!(std::fs::read_to_string(&notes).unwrap(), "keep me");
        // A second session into the same new file is refused, not mixed in.
        let journal = dir.path().join("j.journal");
        let first = Recorder::create(&journal).unwrap();
        assert!(refusal(&journal).contains("already exists"));
        drop(first);
        assert_eq!(
            refusal(Path::new("-")),
            "-: cannot record to standard output: the explorer draws on it"
        );
        assert!(refusal(dir.path()).contains("it is a directory"));
        let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        let session = Record::session(&Journal::of(&Run::new(preset, net.clone())), &net);
        let full = Recorder::create(Path::new("/dev/full")).unwrap().begin(&session);
        assert!(full.unwrap_err().to_string().starts_with("/dev/full: cannot write"));
        let fresh = dir.path().join("k.journal");
        Recorder::create(&fresh).unwrap().begin(&session).unwrap();
        assert_eq!(read(&fresh, false).unwrap().net, net);
    }
}
