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
use super::run::{Run, body};
use super::validate::all_finite;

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

/// Save a run to `path` atomically: an existing file survives any failure.
pub fn save(run: &Run, path: &Path) -> Result<(), LoadError> {
    atomic::write(path, to_ron(run).as_bytes())
}

/// Load and validate a snapshot file.
pub fn load(path: &Path, allow_edited: bool) -> Result<Run, LoadError> {
    parse(&super::input::read_text(path)?, path, allow_edited)
}

/// Parse and validate snapshot text; `path` names it in errors.
pub fn parse(text: &str, path: &Path, allow_edited: bool) -> Result<Run, LoadError> {
    let probe: VersionProbe = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
    if probe.format_version != SNAPSHOT_FORMAT {
        return Err(LoadError::invalid(
            path,
            FieldError::new(
                "format_version",
                format!(
                    "version {} is not supported (this build reads {SNAPSHOT_FORMAT})",
                    probe.format_version
                ),
            ),
        ));
    }
    let snapshot: Snapshot = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
    validate(&snapshot.run).map_err(|e| LoadError::invalid(path, e))?;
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

/// Every invariant a run keeps, checked on a loaded one.
pub fn validate(run: &Run) -> Result<(), FieldError> {
    let preset = &run.preset;
    preset
        .validate()
        .map_err(|e| FieldError::new(format!("run.preset.{}", e.field), e.problem))?;
    if !run.net.is_finite() {
        return Err(FieldError::new("run.net", "contains a NaN or infinite weight"));
    }
    let goals = preset.goals.len();
    let m = preset.alvis.m as usize;
    if run.alvis.do_be.len() != goals {
        return Err(FieldError::new(
            "run.alvis.do_be",
            format!("has {} units, the preset has {goals} goals", run.alvis.do_be.len()),
        ));
    }
    if run.alvis.dont_be.len() != goals * m {
        return Err(FieldError::new(
            "run.alvis.dont_be",
            format!(
                "has {} units, the preset needs {goals} goals x {m}",
                run.alvis.dont_be.len()
            ),
        ));
    }
    let cap = preset.alvis.strength_cap;
    for (name, units) in [("do_be", &run.alvis.do_be), ("dont_be", &run.alvis.dont_be)] {
        if let Some(i) = units.iter().position(|u| !u.is_valid(cap)) {
            return Err(FieldError::new(
                format!("run.alvis.{name}[{i}]"),
                format!("needs finite weights, a strength in [0, {cap}] and a positive radius"),
            ));
        }
    }
    if !preset.robot.is_legal(&run.arm.theta) {
        return Err(FieldError::new(
            "run.arm.theta",
            "angles must be finite and within the joint limits",
        ));
    }
    all_finite("run.arm.x", run.arm.x.iter())?;
    if run.arm.x != body(preset, &run.net).sense(&run.arm.theta) {
        return Err(FieldError::new(
            "run.arm.x",
            "is not the configuration of run.arm.theta",
        ));
    }
    if run.goal as usize >= goals {
        return Err(FieldError::new(
            "run.goal",
            format!("{} is not one of the {goals} goals", run.goal),
        ));
    }
    if let Some(i) = run.history.iter().position(|g| g.goal as usize >= goals) {
        return Err(FieldError::new(
            format!("run.history[{i}].goal"),
            format!("is not one of the {goals} goals"),
        ));
    }
    if run.iterations_this_goal >= preset.max_iterations_per_goal {
        return Err(FieldError::new(
            "run.iterations_this_goal",
            "is past the preset's iteration cap",
        ));
    }
    let recorded = run
        .history
        .iter()
        .try_fold(run.iterations_this_goal, |acc, g| acc.checked_add(g.iterations));
    if recorded != Some(run.total_iterations) {
        return Err(FieldError::new(
            "run.total_iterations",
            "does not equal the iterations in the history plus the current goal's",
        ));
    }
    if run.goal_stream.as_ref().is_some_and(|g| !g.is_valid()) {
        return Err(FieldError::new(
            "run.goal_stream",
            "is the all-zero state, which xoshiro256++ cannot leave",
        ));
    }
    if !run.rng.is_valid() {
        return Err(FieldError::new(
            "run.rng",
            "is the all-zero state, which xoshiro256++ cannot leave",
        ));
    }
    Ok(())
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
        assert_eq!(validate(&bad).unwrap_err().field, "run.goal");
        let mut bad = original.clone();
        bad.alvis.dont_be.pop();
        assert_eq!(validate(&bad).unwrap_err().field, "run.alvis.dont_be");
        let mut bad = original;
        bad.arm.theta[2] = 0.0;
        assert_eq!(validate(&bad).unwrap_err().field, "run.arm.theta");
    }
}
