//! `--headless --steps N`: one run without a terminal, and a reaching
//! preset's reach: a one-line summary, JSON, or the explorer's screen.

use super::cast::Cast;
use super::replay::Start;
use crate::app::{AlvisView, App, ReachScene, Trail};
use crate::cli::{HeadlessArgs, SnapshotArgs};
use crate::error::Result;
use crate::report::outputs::Outputs;
use crate::report::steps::StepsSummary;
use crate::setup::Setup;
use crate::sim::model::choice::Choice;
use crate::sim::model::reaching;
use crate::sim::store::snapshot;
use crate::ui;

/// `--headless --steps N` or `--replay FILE`: one run (fresh, from `--load`
/// or replayed), then `--save`, and the screen (`--render`) or a one-line
/// summary; `--cast` records the screens on the way.
pub(crate) fn steps(setup: &Setup, args: &HeadlessArgs, snapshots: &SnapshotArgs) -> Result<()> {
    let inputs: Vec<&std::path::Path> = [&snapshots.load, &snapshots.replay]
        .into_iter()
        .flatten()
        .map(std::path::PathBuf::as_path)
        .collect();
    let outputs = Outputs::check_apart(&[snapshots.save.as_deref(), args.cast.as_deref()], &inputs)?;
    let Start {
        mut run,
        journal,
        next,
        until,
    } = Start::of(setup, args, snapshots)?;
    let n = until - run.total_iterations;
    let mut trail = Trail::default();
    let title = format!("alvis-tui: preset '{}', seed {}", run.preset.name, run.preset.seed);
    let mut cast = outputs
        .wanted(1)
        .then(|| Cast::new(args.size, (run.total_iterations, until), &title));
    let mut film = |run: &crate::sim::model::run::Run, trail: &Trail| {
        if let Some(cast) = cast.as_mut().filter(|c| c.wants(run.total_iterations)) {
            cast.frame(&screen(AlvisView::still(run, trail.points()), args));
        }
    };
    film(&run, &trail);
    let start = std::time::Instant::now();
    journal.play(&mut run, next, until, &mut |run| {
        trail.push(run.tip());
        film(run, &trail);
    });
    let wall = start.elapsed().as_secs_f64();
    let cast = cast.map(Cast::finish);
    // Nothing bad is printed as if it were fine, nor saved.
    run.check_all()?;
    let saved = outputs.wanted(0).then(|| snapshot::to_ron_with(&run, Some(&journal)));
    let text = if args.render {
        screen(AlvisView::still(&run, trail.points()), args)
    } else if args.json {
        StepsSummary::new(&run, n, wall).to_json()
    } else {
        StepsSummary::new(&run, n, wall).to_text()
    };
    let contents = [saved.as_deref().map(str::as_bytes), cast.as_deref().map(str::as_bytes)];
    Ok(outputs.finish(&text, &contents)?)
}

/// What `--headless` prints for a reach.
#[derive(serde::Serialize)]
struct ReachSummary<'a> {
    preset: &'a str,
    errors: String,
    k: f64,
    tolerance: f64,
    max_iterations: u32,
    #[serde(flatten)]
    outcome: reaching::Outcome,
}

/// A reaching preset headless: run to close enough or the bound (`--steps`
/// sets the bound), then the outcome, or the strobe screen with `--render`.
pub(crate) fn reach(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let mut preset = setup.preset.clone();
    if let Some(n) = args.steps {
        preset.reach.max_iterations = n.clamp(1, 1_000_000) as u32;
    }
    let mut scene = ReachScene::new(&preset, &setup.net);
    scene.run_to_end();
    if args.render {
        return Ok(Outputs::default().print(&screen(scene.still(), args))?);
    }
    let reacher = &scene.reacher;
    let summary = ReachSummary {
        preset: &preset.name,
        errors: format!("{:?}", reacher.settings.errors),
        k: reacher.settings.k,
        tolerance: reacher.settings.tolerance,
        max_iterations: reacher.settings.max_iterations,
        outcome: reacher.outcome(&preset.robot),
    };
    let text = if args.json {
        format!(
            "{}\n",
            serde_json::to_string_pretty(&summary).expect("a summary always serialises")
        )
    } else {
        let o = &summary.outcome;
        format!(
            "reach on preset '{}' with errors on {}: {} after {} iterations; head error {:.4}, tail error {:.4}, worst {:.4} (tolerance {})\n",
            summary.preset,
            Choice::name(reacher.settings.errors),
            if o.converged {
                "close enough"
            } else {
                "not close enough"
            },
            o.iterations,
            o.head_error,
            o.tail_error,
            o.worst_error,
            summary.tolerance,
        )
    };
    Ok(Outputs::default().print(&text)?)
}

/// The explorer's screen for `view`, as text, at `--size`.
fn screen(view: crate::app::View, args: &HeadlessArgs) -> String {
    let mut app = App::new(false);
    app.view = Some(view);
    ui::render_to_string(&app, args.size.0, args.size.1)
}
