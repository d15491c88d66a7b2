//! `alvis-tui merge FILES...`: the shards written by `--shard` combined into
//! exactly what one unsharded run prints and writes: an experiment's summary
//! (text or `--json`), its curve (`--out`) and Figure 7 (`--plot`, which needs
//! the random baseline's shards too, since the unsharded plot runs the
//! baseline on the same seeds), or a sweep's table. Only the wall time and
//! the thread count differ: they are the shards' sums.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Duration;

use super::shard::{Header, Kind, ShardError};
use super::shard_read::{self, ShardFile, problem, units};
use crate::sim::lab::experiment::{Outcome, Plan, Ran, RepResult};
use crate::sim::model::agent::policy::Policy;

/// Every shard of one run, its repetitions in unit order.
pub(crate) struct Series {
    pub(crate) header: Header,
    results: Vec<RepResult>,
    wall: f64,
    threads: u32,
}

/// At most this many missing shards are named; the rest are counted.
const NAMED: usize = 8;

/// The header every shard of the same run shares.
fn run_key(header: &Header) -> Header {
    let mut key = header.clone();
    key.shard.index = 0;
    key
}

/// The shards of one run, complete: every index 0..N exactly once.
fn complete(files: &[&ShardFile]) -> Result<Series, ShardError> {
    let header = run_key(&files[0].header);
    let count = header.shard.count;
    let mut by_index: BTreeMap<u32, &ShardFile> = BTreeMap::new();
    for file in files {
        if let Some(other) = by_index.insert(file.header.shard.index, file) {
            return Err(problem(
                &file.path,
                format!("shard {} again (also {})", file.header.shard, other.path.display()),
            ));
        }
    }
    if by_index.len() as u64 != u64::from(count) {
        return Err(ShardError::Set(missing(&by_index, count, &header)));
    }
    let units = units(&header);
    let mut results: Vec<Option<RepResult>> = vec![None; units as usize];
    for file in files {
        for r in &file.reps {
            results[(u64::from(r.point) * u64::from(header.reps) + u64::from(r.rep)) as usize] = Some(r.result());
        }
    }
    Ok(Series {
        results: results.into_iter().flatten().collect(),
        wall: files.iter().map(|f| f.end.wall_seconds).sum(),
        threads: files.iter().fold(0u32, |n, f| n.saturating_add(f.end.threads)),
        header,
    })
}

/// "missing shard 7 (of 8)", naming at most [`NAMED`] and counting the rest.
fn missing(present: &BTreeMap<u32, &ShardFile>, count: u32, header: &Header) -> String {
    let absent = (0..count).filter(|i| !present.contains_key(i));
    let named: Vec<String> = absent.take(NAMED).map(|i| i.to_string()).collect();
    let gone = u64::from(count) - present.len() as u64;
    let more = gone - named.len() as u64;
    let (noun, tail) = match (gone, more) {
        (1, _) => ("shard", String::new()),
        (_, 0) => ("shards", String::new()),
        _ => ("shards", format!(" and {more} more")),
    };
    format!(
        "missing {noun} {}{tail} (of {count}) of the {} run",
        named.join(", "),
        header.preset.policy
    )
}

/// Group the files into runs: one, or for an experiment its random baseline
/// as a second (sharded in its own way). Returns (the run, the baseline).
fn runs(files: &[ShardFile]) -> Result<(Series, Option<Series>), ShardError> {
    let mut groups: Vec<(Header, Vec<&ShardFile>)> = Vec::new();
    for file in files {
        let key = run_key(&file.header);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push(file),
            None => groups.push((key, vec![file])),
        }
    }
    // The baseline is the same experiment with the random policy.
    let as_random = |h: &Header| {
        let mut key = h.clone();
        key.preset.policy = Policy::Random;
        key.shard.count = 0;
        key
    };
    let baseline_of_first = |h: &Header| {
        groups[0].0.kind == Kind::Experiment
            && as_random(h) == as_random(&groups[0].0)
            && (h.preset.policy == Policy::Random) != (groups[0].0.preset.policy == Policy::Random)
    };
    if let Some((_, stray)) = groups
        .iter()
        .skip(1)
        .find(|(h, _)| groups.len() > 2 || !baseline_of_first(h))
    {
        return Err(problem(
            &stray[0].path,
            format!("not a shard of the same run as {}", files[0].path.display()),
        ));
    }
    let mut series = groups
        .iter()
        .map(|(_, members)| complete(members))
        .collect::<Result<Vec<_>, _>>()?;
    let second = (series.len() == 2).then(|| series.remove(1));
    let first = series.remove(0);
    Ok(match second {
        Some(second) if first.header.preset.policy == Policy::Random => (second, Some(first)),
        second => (first, second),
    })
}

/// The plan and outcomes (one per grid point) of a run.
pub(crate) fn outcomes(series: Series) -> Vec<Outcome> {
    let h = &series.header;
    let plan = Plan {
        reps: h.reps,
        goals: h.goals,
        seed: h.seed,
        threads: series.threads,
    };
    let mut results = series.results.into_iter();
    (0..units(h) / u64::from(h.reps))
        .map(|_| {
            let ran = Ran {
                results: results.by_ref().take(h.reps as usize).collect(),
                threads: series.threads,
                wall: Duration::try_from_secs_f64(series.wall).unwrap_or(Duration::MAX),
            };
            Outcome::new(plan, ran)
        })
        .collect()
}

/// Read and check every shard file, and sort them into one run and, where
/// given, its random baseline.
pub(crate) fn read_runs(paths: &[PathBuf]) -> Result<(Series, Option<Series>), ShardError> {
    let files = paths
        .iter()
        .map(|p| shard_read::read(p))
        .collect::<Result<Vec<_>, _>>()?;
    runs(&files)
}

#[cfg(test)]
#[path = "merge_fuzz.rs"]
mod fuzz;
