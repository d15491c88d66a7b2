//! Snapshots: the whole state of a run in RON, with a format version first and
//! a checksum of the state, written atomically and validated on load.
//!
//! The checksum is FNV-1a over the compact RON text of the run. Because every
//! finite f64 prints and parses back exactly, re-serialising a loaded run
//! reproduces that text bit for bit, so any silent change to a number — still
//! valid RON — changes the checksum.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::atomic;
use super::error::{FieldError, LoadError};
use super::run::Run;
use super::validate::format_version;

/// The snapshot format this build writes and reads.
pub const SNAPSHOT_FORMAT: u32 = 1;

/// What a snapshot file holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Snapshot {
    /// Always [`SNAPSHOT_FORMAT`].
    pub format_version: u32,
    /// FNV-1a of the compact RON of `run`, as 16 hex digits.
    pub checksum: String,
    /// The run.
    pub run: Run,
}

/// Only the version, read first so that a newer format is named as such
/// rather than as a parse error somewhere inside it.
#[derive(Deserialize)]
#[serde(rename = "Snapshot")]
struct VersionProbe {
    format_version: u32,
}

/// FNV-1a, 64 bits.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The checksum of a run's state.
pub fn checksum(run: &Run) -> String {
    let text = ron::to_string(run).expect("a run always serialises");
    format!("{:016x}", fnv1a(text.as_bytes()))
}

/// The snapshot text of a run.
pub fn to_ron(run: &Run) -> String {
    let snapshot = Snapshot {
        format_version: SNAPSHOT_FORMAT,
        checksum: checksum(run),
        run: run.clone(),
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
    atomic::write(path, checked_text(run, path)?.as_bytes())
}

/// Load and validate a snapshot file.
pub fn load(path: &Path, allow_edited: bool) -> Result<Run, LoadError> {
    parse(&super::input::read_text(path)?, path, allow_edited)
}

/// Parse and validate snapshot text; `path` names it in errors.
pub fn parse(text: &str, path: &Path, allow_edited: bool) -> Result<Run, LoadError> {
    let probe: VersionProbe = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
    format_version(probe.format_version, SNAPSHOT_FORMAT).map_err(|e| LoadError::invalid(path, e))?;
    let snapshot: Snapshot = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
    snapshot
        .run
        .validate()
        .map_err(|e| LoadError::invalid(path, e.under("run")))?;
    if !allow_edited && checksum(&snapshot.run) != snapshot.checksum {
        return Err(LoadError::invalid(
            path,
            FieldError::new(
                "checksum",
                "does not match the state: the file was altered (use --allow-edited to load a hand-edited snapshot)",
            ),
        ));
    }
    Ok(snapshot.run)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::preset::{DEFAULT_PRESET, Preset};

    fn run() -> Run {
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        let mut run = Run::new(preset, net);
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
    fn newer_versions_and_broken_invariants_are_named() {
        let original = run();
        let newer = to_ron(&original).replacen("format_version: 1", "format_version: 9", 1);
        let err = parse(&newer, Path::new("s.ron"), false).unwrap_err().to_string();
        assert!(err.contains("format_version: version 9 is not supported"), "{err}");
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
