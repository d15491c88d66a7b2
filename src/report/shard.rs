//! Sweeps past one machine: `--shard I/N` runs a deterministic share of an
//! experiment's repetitions, or of a sweep's (grid point, repetition) pairs,
//! and prints it as JSON lines; `alvis-tui merge` (see [`super::merge`])
//! combines the shards into exactly the summary, CSV, plot or table that one
//! unsharded run prints.
//!
//! # The share
//! Unit `u = point · reps + rep`, the points in the grid's order (an
//! experiment has one point). Shard I of N runs the units with u mod N = I.
//! A repetition's seed depends only on the base seed and its number, so a
//! unit gives the same goal records whichever shard, machine or thread runs
//! it.
//!
//! # The file
//! One JSON object per line: `{"header": …}` first (the program and its
//! version, the preset, the plan, the grid, the shard, a digest of the
//! network), then `{"rep": …}` per repetition, then `{"end": …}` with the
//! count, the wall time, the threads and an FNV-1a checksum of every byte
//! before the end line. A file that lacks its end line was cut short, and
//! one whose checksum disagrees was edited: merge refuses both.

use std::path::PathBuf;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::sweep::Axis;
use crate::sim::lab::experiment::RepResult;
use crate::sim::model::fnv::fnv1a;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::GoalRecord;

/// The shard file format this build writes and reads.
pub const SHARD_FORMAT: u32 = 2;

/// The program that wrote a shard: shards of two versions are not merged,
/// since a repetition's records depend on the build's arithmetic.
pub const PROGRAM: &str = concat!("alvis-tui ", env!("CARGO_PKG_VERSION"));

/// Share `index` of `count` (counting from zero, as Slurm's array index and
/// a Kubernetes Indexed Job's completion index do).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shard {
    /// Which share, `0..count`.
    pub index: u32,
    /// How many shares.
    pub count: u32,
}

impl FromStr for Shard {
    type Err = String;

    /// `I/N` with 0 ≤ I < N.
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let parse = |v: &str| v.trim().parse::<u32>().ok();
        match s.split_once('/').map(|(i, n)| (parse(i), parse(n))) {
            Some((Some(index), Some(count))) if index < count => Ok(Self { index, count }),
            _ => Err(format!("'{s}' is not I/N with 0 <= I < N, e.g. 0/10")),
        }
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl Shard {
    /// True when unit `unit` belongs to this shard.
    pub fn takes(self, unit: u64) -> bool {
        unit % u64::from(self.count) == u64::from(self.index)
    }

    /// The units of `0..total` this shard takes, in order, without
    /// enumerating the others.
    pub fn units(self, total: u64) -> impl Iterator<Item = u64> {
        (u64::from(self.index)..total).step_by(self.count as usize)
    }
}

/// What a shard file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// `--headless`: one preset's repetitions.
    Experiment,
    /// `sweep`: every grid point's repetitions.
    Sweep,
}

/// A shard file's first line: everything merge checks the shards agree on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    /// Always [`SHARD_FORMAT`].
    pub format_version: u32,
    /// Always [`PROGRAM`].
    pub program: String,
    /// Experiment or sweep.
    pub kind: Kind,
    /// Which share this file is.
    pub shard: Shard,
    /// Repetitions per point.
    pub reps: u32,
    /// Goals per repetition.
    pub goals: u32,
    /// Base seed.
    pub seed: u64,
    /// FNV-1a of the network's weights, as hex.
    pub network: String,
    /// The sweep's axes (empty for an experiment).
    pub grid: Vec<Axis>,
    /// The preset (a sweep's base preset).
    pub preset: Preset,
}

/// One repetition's goal records.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
// `rep` is the file format's field name.
#[allow(clippy::struct_field_names)]
pub struct Rep {
    /// Grid point (0 for an experiment).
    pub point: u32,
    /// Repetition.
    pub rep: u32,
    /// Each goal's index, in order.
    pub goals: Vec<u32>,
    /// Each goal's iterations.
    pub iterations: Vec<u64>,
    /// Positions (in `goals`) of the goals abandoned at the cap.
    pub capped: Vec<u32>,
}

/// A shard file's last line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct End {
    /// Repetitions written.
    pub reps: u64,
    /// The shard's wall time.
    pub wall_seconds: f64,
    /// The shard's worker threads.
    pub threads: u32,
    /// FNV-1a (hex) of the file's bytes before this line.
    pub checksum: String,
}

/// One line of a shard file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Line {
    /// The first line.
    Header(Box<Header>),
    /// A repetition.
    Rep(Rep),
    /// The last line.
    End(End),
}

/// Why a shard could not be run, written or merged.
#[derive(Debug, thiserror::Error)]
pub enum ShardError {
    /// An option that does not go with `--shard`.
    #[error("--shard {0}")]
    Usage(&'static str),
    /// Standard output could not be written.
    #[error("standard output: {0}")]
    Write(std::io::Error),
    /// A shard file is unusable.
    #[error("{path}: {problem}")]
    File {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        problem: String,
    },
    /// The files do not make up whole runs.
    #[error("merge: {0}")]
    Set(String),
    /// A shard file could not be read.
    #[error(transparent)]
    Read(#[from] crate::sim::model::error::LoadError),
}

/// FNV-1a of a network's weights and biases, as hex.
pub fn network_digest(net: &FkNet) -> String {
    let words = net
        .w1
        .iter()
        .chain(net.b1.iter())
        .chain(net.w2.iter())
        .chain(net.b2.iter());
    let bytes: Vec<u8> = words.flat_map(|w| w.to_le_bytes()).collect();
    format!("{:016x}", fnv1a(&bytes))
}

impl Rep {
    /// The record of unit (`point`, `rep`).
    pub fn new(point: u32, rep: u32, history: &[GoalRecord]) -> Self {
        Self {
            point,
            rep,
            goals: history.iter().map(|g| g.goal).collect(),
            iterations: history.iter().map(|g| g.iterations).collect(),
            capped: (0..history.len() as u32)
                .filter(|&i| history[i as usize].capped)
                .collect(),
        }
    }

    /// The goal records and iteration count, as the experiment holds them.
    pub fn result(&self) -> RepResult {
        let history: Vec<GoalRecord> = self
            .goals
            .iter()
            .zip(&self.iterations)
            .enumerate()
            .map(|(i, (&goal, &iterations))| GoalRecord {
                goal,
                iterations,
                capped: self.capped.binary_search(&(i as u32)).is_ok(),
                interrupted: false,
            })
            .collect();
        let total = history.iter().map(|g| g.iterations).sum();
        (history, total)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_split_the_units() {
        assert_eq!("3/10".parse(), Ok(Shard { index: 3, count: 10 }));
        for bad in ["10/10", "1", "a/2", "1/0", "-1/3"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        let shards: Vec<Shard> = (0..4).map(|index| Shard { index, count: 4 }).collect();
        for unit in 0..40 {
            assert_eq!(shards.iter().filter(|s| s.takes(unit)).count(), 1);
        }
    }

    #[test]
    fn a_repetition_survives_its_line() {
        let history = [
            GoalRecord {
                goal: 3,
                iterations: 10,
                capped: false,
                interrupted: false,
            },
            GoalRecord {
                goal: 7,
                iterations: 10_000,
                capped: true,
                interrupted: false,
            },
        ];
        let line = serde_json::to_string(&Line::Rep(Rep::new(2, 5, &history))).unwrap();
        let Line::Rep(rep) = serde_json::from_str(&line).unwrap() else {
            panic!("not a repetition: {line}")
        };
        assert_eq!((rep.point, rep.rep), (2, 5));
        assert_eq!(rep.result(), (history.to_vec(), 10_010));
    }
}
