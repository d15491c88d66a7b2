//! Reading one shard file as warily as a snapshot: every line parsed, every
//! header field and record range-checked against what a run of this build
//! can make, the checksum verified, and memory spent only on what the file
//! holds, never on what its header claims.

use std::path::{Path, PathBuf};

use super::shard::{End, Header, Line, PROGRAM, Rep, SHARD_FORMAT, ShardError};
use crate::sim::model::fnv::fnv1a;
use crate::sim::model::run::GoalRecord;

/// The longest wall time a shard may report: a thousand years.
const WALL_SECONDS: f64 = 3.2e10;

/// One shard file, read and checked on its own.
pub(super) struct ShardFile {
    /// The file, as named.
    pub path: PathBuf,
    /// Its first line.
    pub header: Header,
    /// Its repetitions, in file order.
    pub reps: Vec<Rep>,
    /// Its last line.
    pub end: End,
}

pub(super) fn problem(path: &Path, text: impl Into<String>) -> ShardError {
    ShardError::File {
        path: path.to_path_buf(),
        problem: text.into(),
    }
}

/// Grid points of a header's run (the product of its axes' lengths), if it
/// can be counted at all.
pub(super) fn points(header: &Header) -> Option<u64> {
    header
        .grid
        .iter()
        .try_fold(1u64, |n, a| n.checked_mul(a.values.len() as u64))
}

/// (Grid point, repetition) units of a header's run.
pub(super) fn units(header: &Header) -> u64 {
    // `header_problem` has refused a run too large to count.
    points(header).unwrap_or(0) * u64::from(header.reps)
}

/// How many of `units` units shard `index` of `count` runs: those with
/// u mod count = index.
fn share(units: u64, index: u32, count: u32) -> u64 {
    let (count, index) = (u64::from(count), u64::from(index));
    units / count + u64::from(index < units % count)
}

/// Read one file: a header, repetitions, an end line, each consistent.
pub(super) fn read(path: &Path) -> Result<ShardFile, ShardError> {
    // The hardened reader: a FIFO or a huge file is refused before a byte is read.
    let text = crate::sim::store::input::read_text(path)?;
    parse(path, &text)
}

/// [`read`] on text already read.
pub(super) fn parse(path: &Path, text: &str) -> Result<ShardFile, ShardError> {
    if text.is_empty() {
        return Err(problem(
            path,
            "empty (0 bytes): its shard never ran, or the file was truncated",
        ));
    }
    let mut lines = text.split_inclusive('\n').enumerate();
    let mut body_len = 0;
    let mut line_of = |(n, line): (usize, &str)| -> Result<(Line, usize), ShardError> {
        let parsed = serde_json::from_str::<Line>(line).map_err(|e| {
            let cut = if line.ends_with('\n') {
                ""
            } else {
                " (cut short: it has no line end)"
            };
            problem(path, format!("line {}: not a shard line{cut}: {e}", n + 1))
        });
        let start = body_len;
        body_len += line.len();
        Ok((parsed?, start))
    };
    let header = match lines.next().map(&mut line_of) {
        Some(Ok((Line::Header(header), _))) => *header,
        Some(Err(ShardError::File { problem: p, .. })) if text.starts_with("{\"header\"") => {
            return Err(problem(
                path,
                format!("not a shard file: the first line is not a shard header ({p})"),
            ));
        }
        _ => return Err(problem(path, "not a shard file: the first line is not a shard header")),
    };
    header_problem(&header).map_err(|p| problem(path, format!("header: {p}")))?;
    let (mut reps, mut end) = (Vec::new(), None);
    for item in lines {
        match (line_of(item)?, &end) {
            ((Line::Rep(rep), _), None) => reps.push(rep),
            ((Line::End(e), start), None) => end = Some((e, start)),
            _ => return Err(problem(path, "a line after the end line, or a second header")),
        }
    }
    let cut = || problem(path, format!("cut short: no end line after {} repetitions", reps.len()));
    let (end, start) = end.ok_or_else(cut)?;
    if end.checksum != format!("{:016x}", fnv1a(&text.as_bytes()[..start])) {
        return Err(problem(
            path,
            "checksum mismatch: the file was edited or damaged after it was written",
        ));
    }
    let file = ShardFile {
        path: path.to_path_buf(),
        header,
        reps,
        end,
    };
    check(&file).map_err(|p| problem(path, p))?;
    Ok(file)
}

/// What is wrong with a header, if anything: a run this build could not
/// have made, or one too large to count.
fn header_problem(h: &Header) -> Result<(), String> {
    if h.format_version != SHARD_FORMAT {
        return Err(format!(
            "shard format {}; this build reads {SHARD_FORMAT}",
            h.format_version
        ));
    }
    if h.program != PROGRAM {
        return Err(format!(
            "written by '{}'; this is {PROGRAM}, and shards of two builds are not merged",
            h.program
        ));
    }
    if h.shard.index >= h.shard.count {
        return Err(format!("shard {} is not I/N with 0 <= I < N", h.shard));
    }
    if h.reps == 0 || h.goals == 0 {
        return Err(format!("reps {} and goals {} must both be at least 1", h.reps, h.goals));
    }
    if h.network.len() != 16 || !h.network.bytes().all(|b| b.is_ascii_hexdigit()) {
        return Err("network digest is not 16 hex digits".into());
    }
    let units = points(h).and_then(|p| p.checked_mul(u64::from(h.reps)));
    if !units.is_some_and(|u| u > 0 && u <= crate::sim::model::limits::ITERATIONS) {
        return Err("the grid times the repetitions is empty or above 2^53 units".into());
    }
    h.preset.validate().map_err(|e| e.to_string())
}

/// Every repetition of a file belongs to its shard, once, with goal records
/// a run of its preset could make, and the end line agrees.
fn check(file: &ShardFile) -> Result<(), String> {
    let h = &file.header;
    let units = units(h);
    let expected = share(units, h.shard.index, h.shard.count);
    if file.reps.len() as u64 != expected || file.end.reps != expected {
        return Err(format!(
            "shard {} holds {} repetitions (its end line says {}); it should hold {expected}",
            h.shard,
            file.reps.len(),
            file.end.reps
        ));
    }
    let wall = file.end.wall_seconds;
    if !(0.0..=WALL_SECONDS).contains(&wall) || file.end.threads == 0 {
        return Err(format!(
            "end line: wall time {wall:?} s or threads {} out of range",
            file.end.threads
        ));
    }
    // Shard I's units are I, I + N, I + 2N, ...: slot u / N, at most `expected`.
    let mut seen = vec![false; expected as usize];
    for r in &file.reps {
        let unit = u64::from(r.point) * u64::from(h.reps) + u64::from(r.rep);
        let slot = (unit / u64::from(h.shard.count)) as usize;
        let fits = r.rep < h.reps && unit < units && h.shard.takes(unit) && !seen[slot];
        if !fits {
            return Err(format!(
                "repetition {} of point {} does not belong to shard {}, or comes twice",
                r.rep, r.point, h.shard
            ));
        }
        seen[slot] = true;
        rep_problem(r, h).map_err(|p| format!("repetition {} of point {}: {p}", r.rep, r.point))?;
    }
    Ok(())
}

/// What is wrong with one repetition's goal records, if anything.
fn rep_problem(r: &Rep, h: &Header) -> Result<(), String> {
    let goals = h.goals as usize;
    if r.goals.len() != goals || r.iterations.len() != goals {
        return Err(format!(
            "{} goals and {} iteration counts, not {goals}",
            r.goals.len(),
            r.iterations.len()
        ));
    }
    if r.capped.windows(2).any(|w| w[0] >= w[1]) || r.capped.last().is_some_and(|&c| c >= h.goals) {
        return Err("the capped positions are not increasing goal positions".into());
    }
    let keys = h.preset.goals.len();
    if let Some(&g) = r.goals.iter().find(|&&g| g as usize >= keys) {
        return Err(format!("goal {g}, but the preset has {keys} goals"));
    }
    let cap = h.preset.max_iterations_per_goal;
    let capped = |i: usize| r.capped.binary_search(&(i as u32)).is_ok();
    let record = |i: usize| GoalRecord {
        goal: r.goals[i],
        iterations: r.iterations[i],
        capped: capped(i),
        interrupted: false,
    };
    match (0..goals).map(record).enumerate().find(|(_, g)| !g.is_possible(cap)) {
        None => Ok(()),
        Some((i, g)) => Err(format!(
            "goal {} took {} iterations{}, which no run with a cap of {cap} makes",
            i + 1,
            g.iterations,
            if g.capped { " and is marked capped" } else { "" }
        )),
    }
}
