//! `alvis-tui merge FILES...`: the shards written by `--shard` combined into
//! exactly what one unsharded run prints and writes: an experiment's summary
//! (text or `--json`), its curve (`--out`) and Figure 7 (`--plot`, which needs
//! the random baseline's shards too, since the unsharded plot runs the
//! baseline on the same seeds), or a sweep's table. Only the wall time and
//! the thread count differ: they are the shards' sums.

use std::path::{Path, PathBuf};
use std::time::Duration;

use super::shard::{End, Header, Kind, Line, Rep, SHARD_FORMAT, ShardError};
use crate::sim::lab::experiment::{Outcome, Plan, Ran, RepResult};
use crate::sim::model::agent::policy::Policy;

/// One shard file, read and checked on its own.
struct ShardFile {
    path: PathBuf,
    header: Header,
    reps: Vec<Rep>,
    end: End,
}

/// Every shard of one run, its repetitions in unit order.
pub(crate) struct Series {
    pub(crate) header: Header,
    results: Vec<RepResult>,
    wall: f64,
    threads: u32,
}

fn problem(path: &Path, text: impl Into<String>) -> ShardError {
    ShardError::File {
        path: path.to_path_buf(),
        problem: text.into(),
    }
}

/// Grid points of a header's run.
fn points(header: &Header) -> u64 {
    header.grid.iter().map(|a| a.values.len() as u64).product()
}

/// Read one file: a header, repetitions, an end line, each consistent.
fn read(path: &Path) -> Result<ShardFile, ShardError> {
    // The hardened reader: a FIFO or a huge file is refused before a byte is read.
    let text = crate::sim::store::input::read_text(path)?;
    let mut lines = text.lines().enumerate().map(|(n, line)| {
        serde_json::from_str::<Line>(line).map_err(|e| problem(path, format!("line {}: not a shard line: {e}", n + 1)))
    });
    let Some(Ok(Line::Header(header))) = lines.next() else {
        return Err(problem(path, "not a shard file: the first line is not a shard header"));
    };
    if header.format_version != SHARD_FORMAT {
        return Err(problem(
            path,
            format!(
                "shard format {}; this build reads {SHARD_FORMAT}",
                header.format_version
            ),
        ));
    }
    header
        .preset
        .validate()
        .map_err(|e| problem(path, format!("header: {e}")))?;
    let (mut reps, mut end) = (Vec::new(), None);
    for line in lines {
        match (line?, &end) {
            (Line::Rep(rep), None) => reps.push(rep),
            (Line::End(e), None) => end = Some(e),
            _ => return Err(problem(path, "a line after the end line, or a second header")),
        }
    }
    let end = end.ok_or_else(|| problem(path, format!("cut short: no end line after {} repetitions", reps.len())))?;
    let file = ShardFile {
        path: path.to_path_buf(),
        header: *header,
        reps,
        end,
    };
    check(&file)?;
    Ok(file)
}

/// Every repetition of a file belongs to its shard, once, with its goals.
fn check(file: &ShardFile) -> Result<(), ShardError> {
    let h = &file.header;
    let units = points(h) * u64::from(h.reps);
    let expected = (0..units).filter(|&u| h.shard.takes(u)).count();
    if file.reps.len() != expected || file.end.reps != expected as u64 {
        return Err(problem(
            &file.path,
            format!(
                "shard {} holds {} repetitions (its end line says {}); it should hold {expected}",
                h.shard,
                file.reps.len(),
                file.end.reps
            ),
        ));
    }
    let mut seen = vec![false; units as usize];
    for r in &file.reps {
        let unit = u64::from(r.point) * u64::from(h.reps) + u64::from(r.rep);
        let fits = r.rep < h.reps && unit < units && h.shard.takes(unit) && !seen[unit as usize];
        let goals = r.goals.len() == h.goals as usize && r.iterations.len() == h.goals as usize;
        if !fits || !goals || r.capped.iter().any(|&c| c >= h.goals) {
            return Err(problem(
                &file.path,
                format!(
                    "repetition {} of point {} does not belong here or lacks goals",
                    r.rep, r.point
                ),
            ));
        }
        seen[unit as usize] = true;
    }
    Ok(())
}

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
    let mut by_index: Vec<Option<&ShardFile>> = vec![None; count as usize];
    for file in files {
        let slot = &mut by_index[file.header.shard.index as usize];
        if let Some(other) = slot {
            return Err(problem(
                &file.path,
                format!("shard {} again (also {})", file.header.shard, other.path.display()),
            ));
        }
        *slot = Some(file);
    }
    let missing: Vec<String> = (0..count)
        .filter(|&i| by_index[i as usize].is_none())
        .map(|i| i.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(ShardError::Set(format!(
            "shards {} of {count} of the {} run are missing",
            missing.join(", "),
            header.preset.policy
        )));
    }
    let units = points(&header) * u64::from(header.reps);
    let mut results: Vec<Option<RepResult>> = vec![None; units as usize];
    for file in files {
        for r in &file.reps {
            results[(u64::from(r.point) * u64::from(header.reps) + u64::from(r.rep)) as usize] = Some(r.result());
        }
    }
    Ok(Series {
        results: results.into_iter().flatten().collect(),
        wall: files.iter().map(|f| f.end.wall_seconds).sum(),
        threads: files.iter().map(|f| f.end.threads).sum(),
        header,
    })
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
    (0..points(h))
        .map(|_| {
            let ran = Ran {
                results: results.by_ref().take(h.reps as usize).collect(),
                threads: series.threads,
                wall: Duration::from_secs_f64(series.wall),
            };
            Outcome::new(plan, ran)
        })
        .collect()
}

/// Read and check every shard file, and sort them into one run and, where
/// given, its random baseline.
pub(crate) fn read_runs(paths: &[PathBuf]) -> Result<(Series, Option<Series>), ShardError> {
    let files = paths.iter().map(|p| read(p)).collect::<Result<Vec<_>, _>>()?;
    runs(&files)
}
