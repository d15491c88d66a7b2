//! `--headless --shard I/N` and `sweep --shard I/N`: run this shard's units
//! and print them as the shard file ([`crate::report::shard`] has the format
//! and the share).

use std::io::Write;

use crate::cli::HeadlessArgs;
use crate::error::Result;
use crate::report::progress::bar;
use crate::report::shard::{End, Header, Kind, Line, PROGRAM, Rep, SHARD_FORMAT, Shard, ShardError, network_digest};
use crate::report::sweep::{Axis, Grid, MOST_UNITS};
use crate::setup::Setup;
use crate::sim::lab::experiment::{self, Plan, threads};
use crate::sim::model::fnv::fnv1a;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;

/// `--headless --shard I/N`: this shard's repetitions of the experiment.
pub(crate) fn experiment(setup: &Setup, args: &HeadlessArgs, shard: Shard) -> Result<()> {
    if args.out.is_some() || args.plot.is_some() || args.json || args.compare {
        return Err(ShardError::Usage(
            "prints JSON lines: --out, --plot and --json belong to `alvis-tui merge`, and --compare is not sharded",
        )
        .into());
    }
    let plan = Plan {
        reps: args.reps,
        goals: args.goals,
        seed: setup.preset.seed,
        threads: threads(args.threads),
    };
    let grid = Grid::new(&setup.preset, &[]).map_err(crate::error::Error::Set)?;
    write(Kind::Experiment, grid, &[], &setup.net, plan, shard)
}

/// `sweep --shard I/N`: this shard's (grid point, repetition) pairs.
pub(crate) fn sweep(setup: &Setup, grid: &[Axis], plan: Plan, shard: Shard) -> Result<()> {
    let points = Grid::new(&setup.preset, grid).map_err(crate::error::Error::Set)?;
    write(Kind::Sweep, points, grid, &setup.net, plan, shard)
}

/// This shard's units of `grid` (point-major: unit `point · reps + rep`),
/// each made only when taken, so memory and start-up follow the share, not
/// the plan; every one checked before any runs.
fn jobs(grid: Grid<'_>, plan: &Plan, shard: Shard) -> Result<(Vec<u64>, Vec<Preset>)> {
    let reps = u64::from(plan.reps);
    let total = grid
        .len()
        .checked_mul(reps)
        .filter(|&n| n <= MOST_UNITS)
        .ok_or(ShardError::Usage(
            "the plan has more units than a shard can index (2^53)",
        ))?;
    let share = total
        .saturating_sub(u64::from(shard.index))
        .div_ceil(u64::from(shard.count));
    held(share, "this shard's share")?;
    let mine: Vec<u64> = shard.units(total).collect();
    let mut point: Option<(u64, Preset)> = None;
    let mut jobs = Vec::with_capacity(mine.len());
    for &u in &mine {
        if point.as_ref().is_none_or(|(p, _)| *p != u / reps) {
            let (_, preset) = grid.point(u / reps).map_err(crate::error::Error::Set)?;
            point = Some((u / reps, preset));
        }
        let base = &point.as_ref().expect("just made").1;
        jobs.push(experiment::job(base, plan, (u % reps) as u32));
    }
    Ok((mine, jobs))
}

/// Refuse `units` (what `whose` would run at once) beyond what one process
/// holds.
pub(crate) fn held(units: u64, whose: &str) -> Result<()> {
    if units > u64::from(experiment::MOST_HELD) {
        return Err(crate::error::Error::Options(format!(
            "{whose} is {units} repetitions, more than one process runs at once ({}): shard it (--shard I/N)",
            experiment::MOST_HELD
        )));
    }
    Ok(())
}

/// Run this shard's units of `grid` and print the file.
fn write(kind: Kind, grid: Grid<'_>, axes: &[Axis], net: &FkNet, plan: Plan, shard: Shard) -> Result<()> {
    let base = grid.base();
    let (mine, jobs) = jobs(grid, &plan, shard)?;
    let progress = bar(jobs.len() as u64 * u64::from(plan.goals), &format!("shard {shard}"));
    let ran = experiment::run_jobs(&jobs, net, plan.goals, plan.threads, &mut |done, _| {
        progress.set_position(done);
    });
    progress.finish_and_clear();
    let header = Header {
        format_version: SHARD_FORMAT,
        program: PROGRAM.into(),
        kind,
        shard,
        reps: plan.reps,
        goals: plan.goals,
        seed: plan.seed,
        network: network_digest(net),
        grid: axes.to_vec(),
        preset: base.clone(),
    };
    let reps = u64::from(plan.reps);
    let mut text = String::new();
    let mut push = |line: &Line| {
        text.push_str(&serde_json::to_string(line).expect("a shard line always serialises"));
        text.push('\n');
    };
    push(&Line::Header(Box::new(header)));
    for (&u, (history, _)) in mine.iter().zip(&ran.results) {
        // Within u32: a grid has at most u32::MAX points, a plan as many reps.
        push(&Line::Rep(Rep::new((u / reps) as u32, (u % reps) as u32, history)));
    }
    // The checksum covers every byte before the end line.
    let checksum = format!("{:016x}", fnv1a(text.as_bytes()));
    let end = Line::End(End {
        reps: mine.len() as u64,
        wall_seconds: ran.wall.as_secs_f64(),
        threads: ran.threads,
        checksum,
    });
    text.push_str(&serde_json::to_string(&end).expect("a shard line always serialises"));
    text.push('\n');
    std::io::stdout()
        .lock()
        .write_all(text.as_bytes())
        .map_err(|e| ShardError::Write(e).into())
}
