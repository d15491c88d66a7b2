//! Snapshots: the whole state of a run in RON, with a format version first and
//! a checksum of the state, written atomically and validated on load.
//!
//! The checksum is FNV-1a over the compact RON text of the run. Because every
//! finite f64 prints and parses back exactly, re-serialising a loaded run
//! reproduces that text bit for bit, so any silent change to a number — still
//! valid RON — changes the checksum.
//!
//! Format 2 adds the run's [`Journal`] (what the user changed and when),
//! covered by the checksum too. A run with nothing in its journal is
//! written as format 1, byte for byte what builds before the journal wrote
//! and still read, so plain runs and their pinned digests are unchanged.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::sim::model::error::{FieldError, LoadError};
use crate::sim::model::fnv::fnv1a;
use crate::sim::model::run::Run;
use crate::sim::model::run::journal::Journal;
use crate::sim::model::validate::format_version_in;
use crate::sim::store::destination;

/// The snapshot format this build writes when the run has a journal.
pub const SNAPSHOT_FORMAT: u32 = 2;
/// The format of a run without one, the oldest this build reads.
pub const PLAIN_FORMAT: u32 = 1;

/// What a snapshot file holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Snapshot {
    /// [`SNAPSHOT_FORMAT`] with a journal, [`PLAIN_FORMAT`] without.
    pub format_version: u32,
    /// FNV-1a of the compact RON of `run` (then of `journal`), as 16 hex
    /// digits.
    pub checksum: String,
    /// The run.
    pub run: Run,
    /// What the user changed in it, and when (format 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub journal: Option<Journal>,
}

/// A loaded snapshot: the run and its journal, if it has one.
#[derive(Clone, Debug, PartialEq)]
pub struct Saved {
    /// The run.
    pub run: Run,
    /// Its journal (none in format 1).
    pub journal: Option<Journal>,
}

/// Only the version, read when a file does not parse, so that a newer
/// format is named as such rather than as a parse error somewhere inside it.
#[derive(Deserialize)]
#[serde(rename = "Snapshot")]
struct VersionProbe {
    format_version: u32,
}

/// The checksum of a run's state.
pub fn checksum(run: &Run) -> String {
    checksum_with(run, None)
}

/// The checksum of a run's state and its journal.
fn checksum_with(run: &Run, journal: Option<&Journal>) -> String {
    let mut text = ron::to_string(run).expect("a run always serialises");
    if let Some(journal) = journal {
        text.push_str(&ron::to_string(journal).expect("a journal always serialises"));
    }
    format!("{:016x}", fnv1a(text.as_bytes()))
}

/// The snapshot text of a run without a journal.
pub fn to_ron(run: &Run) -> String {
    to_ron_with(run, None)
}

/// The snapshot text of a run and its journal (format 1 when the journal
/// holds nothing).
pub fn to_ron_with(run: &Run, journal: Option<&Journal>) -> String {
    let journal = journal.filter(|j| !j.is_empty());
    let snapshot = Snapshot {
        format_version: if journal.is_some() {
            SNAPSHOT_FORMAT
        } else {
            PLAIN_FORMAT
        },
        checksum: checksum_with(run, journal),
        run: run.clone(),
        journal: journal.cloned(),
    };
    ron::ser::to_string_pretty(&snapshot, ron::ser::PrettyConfig::new().compact_arrays(true))
        .expect("a run always serialises")
}

/// The text to save of a run whose state passes every check a load makes
/// (`path` names the destination in errors): nothing is written that the
/// program would then refuse to load.
pub fn checked_text(run: &Run, path: &Path) -> Result<String, LoadError> {
    run.check_all().map_err(|error| LoadError::Unsaved {
        path: path.to_path_buf(),
        error,
    })?;
    Ok(to_ron(run))
}

/// Save a run to `path` atomically: an existing file survives any failure.
pub fn save(run: &Run, path: &Path) -> Result<(), LoadError> {
    save_with(run, None, path)
}

/// Save a run and its journal to `path` atomically, when its state passes
/// every check a load makes.
pub fn save_with(run: &Run, journal: Option<&Journal>, path: &Path) -> Result<(), LoadError> {
    run.check_all().map_err(|error| LoadError::Unsaved {
        path: path.to_path_buf(),
        error,
    })?;
    destination::write(path, to_ron_with(run, journal).as_bytes())
}

/// Load and validate a snapshot file.
pub fn load(path: &Path, allow_edited: bool) -> Result<Run, LoadError> {
    parse(&crate::sim::store::input::read_text(path)?, path, allow_edited)
}

/// Load and validate a snapshot file with its journal.
pub fn load_saved(path: &Path, allow_edited: bool) -> Result<Saved, LoadError> {
    read(&crate::sim::store::input::read_text(path)?, path, allow_edited)
}

/// Parse and validate snapshot text; `path` names it in errors.
pub fn parse(text: &str, path: &Path, allow_edited: bool) -> Result<Run, LoadError> {
    read(text, path, allow_edited).map(|saved| saved.run)
}

/// The snapshot in `text`, its version one this build reads. A file that
/// parses is read once; only one that does not is read again for its
/// version alone, and the error is then the one reading the version first
/// would give (the version's parse error, then the version, then the
/// whole file's parse error).
fn parse_snapshot(text: &str, path: &Path) -> Result<Snapshot, LoadError> {
    let supported =
        |version| format_version_in(version, PLAIN_FORMAT, SNAPSHOT_FORMAT).map_err(|e| LoadError::invalid(path, e));
    match ron::from_str::<Snapshot>(text) {
        Ok(snapshot) => supported(snapshot.format_version).map(|()| snapshot),
        Err(whole) => {
            let probe: VersionProbe = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
            supported(probe.format_version)?;
            Err(LoadError::parse(path, &whole))
        }
    }
}

/// Parse and validate snapshot text with its journal.
pub fn read(text: &str, path: &Path, allow_edited: bool) -> Result<Saved, LoadError> {
    let snapshot = parse_snapshot(text, path)?;
    snapshot
        .run
        .validate()
        .map_err(|e| LoadError::invalid(path, e.under("run")))?;
    if (snapshot.format_version == SNAPSHOT_FORMAT) != snapshot.journal.is_some() {
        return Err(LoadError::invalid(
            path,
            FieldError::new("journal", "a format 2 snapshot holds a journal and a format 1 one none"),
        ));
    }
    if let Some(journal) = &snapshot.journal {
        journal
            .validate()
            .map_err(|e| LoadError::invalid(path, e.under("journal")))?;
    }
    if !allow_edited && checksum_with(&snapshot.run, snapshot.journal.as_ref()) != snapshot.checksum {
        return Err(LoadError::invalid(
            path,
            FieldError::new(
                "checksum",
                "does not match the state: the file was altered (use --allow-edited to load a hand-edited snapshot)",
            ),
        ));
    }
    Ok(Saved {
        run: snapshot.run,
        journal: snapshot.journal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run() -> Run {
        let mut run = crate::sim::model::run::tests::fresh();
        for _ in 0..777 {
            run.step();
        }
        run
    }

    #[test]
    fn a_round_trip_is_exact_and_resumes_identically() {
        let mut original = run();
        let mut restored = parse(&to_ron(&original), Path::new("mem"), false).unwrap();
        assert_eq!(restored, original);
        for _ in 0..500 {
            original.step();
            restored.step();
        }
        assert_eq!(to_ron(&restored), to_ron(&original));
    }

    #[test]
    fn an_altered_number_is_caught_by_the_checksum() {
        let original = run();
        let text = to_ron(&original);
        assert!(parse(&text, Path::new("mem"), false).is_ok());
        let mut tampered = original.clone();
        tampered.alvis.do_be[0].strength = 0.5;
        let forged = to_ron(&tampered).replace(&checksum(&tampered), &checksum(&original));
        let err = parse(&forged, Path::new("s.ron"), false).unwrap_err().to_string();
        assert!(err.starts_with("s.ron: checksum"), "{err}");
        assert!(parse(&forged, Path::new("s.ron"), true).is_ok());
    }

    #[test]
    fn a_journal_makes_format_2_and_its_checksum_covers_the_journal() {
        use crate::sim::model::run::journal::{Change, Entry, Journal, apply};
        let mut run = run();
        let mut journal = Journal::of(&Run::new(run.preset.clone(), run.net.clone()));
        assert!(
            to_ron_with(&run, Some(&journal)) == to_ron(&run),
            "an empty journal is format 1"
        );
        let change = Change::Set("alvis.eta=0.5".into());
        apply(&mut run, &change).unwrap();
        journal.entries.push(Entry {
            at: run.total_iterations,
            change,
        });
        let text = to_ron_with(&run, Some(&journal));
        assert!(text.contains("format_version: 2"));
        let saved = read(&text, Path::new("mem"), false).unwrap();
        assert_eq!(
            (saved.run.preset.alvis.eta, saved.journal.as_ref()),
            (0.5, Some(&journal))
        );
        let forged = text.replacen("alvis.eta=0.5", "alvis.eta=0.6", 1);
        let err = read(&forged, Path::new("s.ron"), false).unwrap_err().to_string();
        assert!(err.starts_with("s.ron: checksum"), "{err}");
        let plain = text.replacen("format_version: 2", "format_version: 1", 1);
        let err = read(&plain, Path::new("s.ron"), true).unwrap_err().to_string();
        assert!(err.starts_with("s.ron: journal"), "{err}");
    }

    #[test]
    fn newer_versions_and_broken_invariants_are_named() {
        let original = run();
        let newer = to_ron(&original).replacen("format_version: 1", "format_version: 9", 1);
        let err = parse(&newer, Path::new("s.ron"), false).unwrap_err().to_string();
        assert!(err.contains("format_version: version 9 is not supported"), "{err}");
        // Read once when it parses, the version still comes first when it
        // does not: a newer format is named, not a field it added.
        let changed = newer.replacen("checksum:", "signature:", 1);
        let err = parse(&changed, Path::new("s.ron"), false).unwrap_err().to_string();
        assert!(err.contains("format_version: version 9 is not supported"), "{err}");
        let old = to_ron(&original).replacen("checksum:", "signature:", 1);
        let err = parse(&old, Path::new("s.ron"), false).unwrap_err().to_string();
        assert!(err.contains("signature"), "a known version's parse error: {err}");
        let mut bad = original.clone();
        bad.goal = 99;
        assert_eq!(bad.validate().unwrap_err().field, "goal");
        let mut bad = original.clone();
        bad.alvis.dont_be.pop();
        assert_eq!(bad.validate().unwrap_err().field, "alvis.dont_be");
        let mut bad = original;
        bad.arm.theta[2] = 0.0;
        assert_eq!(bad.validate().unwrap_err().field, "arm.theta");
    }
}
