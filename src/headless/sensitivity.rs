//! `sensitivity`: the study of which open values move the steady ratio
//! (docs/results-sensitivity.md), as a Markdown table and a tornado chart.

use super::{bar, plan};
use crate::cli::{SensitivityArgs, SetupArgs};
use crate::error::{Error, Result};
use crate::report::outputs::Outputs;
use crate::report::sensitivity::pooled::{self, Pooled};
use crate::report::sensitivity::table::{self, Around, Grid};
use crate::report::sensitivity::tornado::{Panel, tornado};
use crate::report::sensitivity::{self as study, DEFAULT_VARY, Measured, Point};
use crate::report::sweep::Axis;
use crate::setup::Setup;
use crate::sim::lab::seeds::Seeds;

/// `sensitivity`: one-at-a-time around each base, the grid over the top
/// two around the first, then the table and the chart; with `--seeds`, the
/// one-at-a-time study on each seed, pooled.
pub(crate) fn sensitivity(setup: &SetupArgs, request: &SensitivityArgs, threads: Option<u32>) -> Result<()> {
    let outputs = Outputs::check(&[request.out.as_deref(), request.plot.as_deref()])?;
    let vary: Vec<Axis> = if request.vary.is_empty() {
        DEFAULT_VARY
            .iter()
            .map(|v| v.parse().expect("the default axes parse"))
            .collect()
    } else {
        request.vary.clone()
    };
    if let Some(seeds) = request.seeds {
        if !request.no_grid {
            return Err(Error::Options(format!(
                "--seeds {seeds} needs --no-grid: the grid's two parameters are one seed's choice"
            )));
        }
        if setup.seed.is_some() {
            return Err(Error::Options(format!(
                "--seed does nothing to `sensitivity --seeds {seeds}`, which runs each base seed of the range"
            )));
        }
        return pooled(setup, request, (&vary, threads), seeds, &outputs);
    }
    let (arounds, bases) = study(setup, request, &vary, threads)?;
    let grid = match (request.no_grid, arounds.first(), bases.first()) {
        (false, Some(first), Some(setup)) => Some(top_two(first, setup, &vary, request, threads)?),
        _ => None,
    };
    let markdown = table::markdown(&arounds, grid.as_ref(), (request.reps, request.goals));
    let swings: Vec<_> = arounds.iter().map(Around::swings).collect();
    let panels: Vec<Panel<'_>> = arounds
        .iter()
        .zip(&swings)
        .map(|(a, s)| Panel {
            name: &a.name,
            base: a.base.ratio(),
            swings: s,
        })
        .collect();
    let chart = outputs.wanted(1).then(|| tornado(&title(request, ""), &panels));
    Ok(outputs.finish(
        &markdown,
        &[Some(markdown.as_bytes()), chart.as_deref().map(str::as_bytes)],
    )?)
}

/// The chart's title; `over` says what was pooled, if anything.
fn title(request: &SensitivityArgs, over: &str) -> String {
    format!(
        "What moves the steady ratio ({} x {} per point{over})",
        request.reps, request.goals
    )
}

/// The one-at-a-time study around every base on `setup`'s seed, and the
/// bases. Every point is checked before any runs.
fn study(
    setup: &SetupArgs,
    request: &SensitivityArgs,
    vary: &[Axis],
    threads: Option<u32>,
) -> Result<(Vec<Around>, Vec<Setup>)> {
    let bases = request
        .around
        .iter()
        .map(|name| base(setup, name))
        .collect::<Result<Vec<Setup>>>()?;
    let mut plans = Vec::new();
    for (name, setup) in request.around.iter().zip(&bases) {
        let mut points = vec![study::base_point(&setup.preset)];
        for axis in vary {
            points.extend(study::one_at_a_time(&setup.preset, axis).map_err(Error::Set)?);
        }
        plans.push((name.clone(), setup, points));
    }
    let arounds = plans
        .into_iter()
        .map(|(name, setup, points)| around(name, setup, points, request, threads))
        .collect();
    Ok((arounds, bases))
}

/// `sensitivity --seeds`: the study on each base seed, its swings pooled.
fn pooled(
    setup: &SetupArgs,
    request: &SensitivityArgs,
    (vary, threads): (&[Axis], Option<u32>),
    seeds: Seeds,
    outputs: &Outputs,
) -> Result<()> {
    let mut per_seed = Vec::new();
    for seed in seeds.iter() {
        let on_seed = SetupArgs {
            preset: setup.preset.clone(),
            seed: Some(seed),
            policy: setup.policy,
            mode: setup.mode,
            set: setup.set.clone(),
        };
        per_seed.push(study(&on_seed, request, vary, threads)?.0);
    }
    let bases: Vec<Pooled<'_>> = request
        .around
        .iter()
        .enumerate()
        .map(|(i, name)| Pooled {
            name,
            per_seed: per_seed.iter().map(|arounds| &arounds[i]).collect(),
        })
        .collect();
    let markdown = pooled::markdown(&bases, seeds, (request.reps, request.goals));
    let swings: Vec<Vec<_>> = bases
        .iter()
        .map(|b| b.swings().into_iter().map(|s| s.of_means).collect())
        .collect();
    let panels: Vec<Panel<'_>> = bases
        .iter()
        .zip(&swings)
        .map(|(b, s)| Panel {
            name: b.name,
            base: b.base().mean,
            swings: s,
        })
        .collect();
    let over = format!(", mean over seeds {seeds}");
    let chart = outputs.wanted(1).then(|| tornado(&title(request, &over), &panels));
    Ok(outputs.finish(
        &markdown,
        &[Some(markdown.as_bytes()), chart.as_deref().map(str::as_bytes)],
    )?)
}

/// A base preset with the command line's `--seed` and `--set`.
fn base(args: &SetupArgs, name: &str) -> Result<Setup> {
    Setup::from_args(&SetupArgs {
        preset: name.to_string(),
        seed: args.seed,
        policy: None,
        mode: args.mode,
        set: args.set.clone(),
    })
}

/// Measure `points` of one base with a progress bar.
fn run(
    setup: &Setup,
    points: Vec<Point>,
    request: &SensitivityArgs,
    threads: Option<u32>,
    what: &str,
) -> Vec<Measured> {
    let plan = plan(setup, request.reps, request.goals, threads);
    // Each point runs twice: ALVIS and the random baseline.
    let total = 2 * points.len() as u64 * u64::from(plan.reps) * u64::from(plan.goals);
    let progress = bar(total, what);
    let measured = study::measure(points, &setup.net, plan, &mut |done, _| progress.set_position(done));
    progress.finish_and_clear();
    measured
}

/// One base's points, measured: the base first, then the rest.
fn around(name: String, setup: &Setup, points: Vec<Point>, request: &SensitivityArgs, threads: Option<u32>) -> Around {
    let mut measured = run(setup, points, request, threads, &format!("around {name}"));
    let base = measured.remove(0);
    Around {
        name,
        base,
        rows: measured,
    }
}

/// The grid over the two parameters that move the first base's ratio most.
fn top_two(
    first: &Around,
    setup: &Setup,
    vary: &[Axis],
    request: &SensitivityArgs,
    threads: Option<u32>,
) -> Result<Grid> {
    let swings = first.swings();
    let axis = |i: usize| swings.get(i).and_then(|s| vary.iter().find(|a| a.name == s.name));
    let (Some(a), Some(b)) = (axis(0), axis(1)) else {
        return Err(Error::Set(crate::sim::model::error::FieldError::new(
            "--vary",
            "the grid needs at least two parameters",
        )));
    };
    let points = study::grid(&setup.preset, a, b).map_err(Error::Set)?;
    Ok(Grid {
        base: first.name.clone(),
        names: (a.name.clone(), b.name.clone()),
        points: run(setup, points, request, threads, "grid"),
    })
}
