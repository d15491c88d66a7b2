//! `--headless --steps N`: one run without a terminal, and a reaching
//! preset's reach: a one-line summary, JSON, or the explorer's screen.

use super::cast::Cast;
use super::replay::Start;
use crate::app::{AlvisView, App, ReachScene, Trail};
use crate::cli::{HeadlessArgs, SnapshotArgs};
use crate::error::Result;
use crate::setup::Setup;
use crate::sim::choice::Choice;
use crate::sim::reaching;
use crate::sim::snapshot;
use crate::ui;

/// `--headless --steps N` or `--replay FILE`: one run (fresh, from `--load`
/// or replayed), then `--save`, and the screen (`--render`) or a one-line
/// summary; `--cast` records the screens on the way.
pub(crate) fn steps(setup: &Setup, args: &HeadlessArgs, snapshots: &SnapshotArgs) -> Result<()> {
    let Start {
        mut run,
        journal,
        next,
        until,
    } = Start::of(setup, args, snapshots)?;
    let n = until - run.total_iterations;
    let mut trail = Trail::default();
    let title = format!("alvis-tui: preset '{}', seed {}", run.preset.name, run.preset.seed);
    let mut cast = match &args.cast {
        Some(path) => Some(Cast::create(path, args.size, (run.total_iterations, until), &title)?),
        None => None,
    };
    let mut film = |run: &crate::sim::run::Run, trail: &Trail| {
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
    if let Some(cast) = cast {
        cast.finish()?;
    }
    if let Some(path) = &snapshots.save {
        snapshot::save_with(&run, Some(&journal), path)?;
    }
    let view = AlvisView::still(&run, trail.points());
    if args.render {
        print!("{}", screen(view, args));
    } else {
        let alvis = view.alvis().expect("an ALVIS view");
        println!(
            "{} on preset '{}': iteration {}, goals achieved {} ({} capped), mean time per goal {}, current goal \"touch {}\" for {} iterations ({:.2} M iterations/s)",
            run.policy,
            run.preset.name,
            run.total_iterations,
            alvis.achieved,
            alvis.capped,
            alvis.mean_time.map_or("-".into(), |m| format!("{m:.1}")),
            view.label(alvis.goal),
            run.iterations_this_goal,
            n as f64 / wall.max(1e-9) / 1e6,
        );
    }
    Ok(())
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
pub(crate) fn reach(setup: &Setup, args: &HeadlessArgs) {
    let mut preset = setup.preset.clone();
    if let Some(n) = args.steps {
        preset.reach.max_iterations = n.clamp(1, 1_000_000) as u32;
    }
    let mut scene = ReachScene::new(&preset, &setup.net);
    scene.run_to_end();
    if args.render {
        print!("{}", screen(scene.still(), args));
        return;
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
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&summary).expect("a summary always serialises")
        );
    } else {
        let o = &summary.outcome;
        println!(
            "reach on preset '{}' with errors on {}: {} after {} iterations; head error {:.4}, tail error {:.4}, worst {:.4} (tolerance {})",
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
        );
    }
}

/// The explorer's screen for `view`, as text, at `--size`.
fn screen(view: crate::app::View, args: &HeadlessArgs) -> String {
    let mut app = App::new(false);
    app.view = Some(view);
    ui::render_to_string(&app, args.size.0, args.size.1)
}
