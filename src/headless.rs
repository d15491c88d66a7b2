//! The headless front end: the Figure 7 experiment, single runs, training and
//! sweeps, writing to stdout and files instead of a terminal screen.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};

use std::collections::VecDeque;

use crate::app::state::App;
use crate::app::view::{ReachView, View, push_trail};
use crate::cli::{HeadlessArgs, SnapshotArgs};
use crate::error::Result;
use crate::report::{compare as comparison, csv, outputs::Outputs, steps::StepsSummary, summary::Summary, svg, sweep};
use crate::setup::Setup;
use crate::sim::experiment::{self, Outcome, Plan};
use crate::sim::fk_train::{self, TrainConfig};
use crate::sim::net_file::{NETWORK_FORMAT, NetworkFile};
use crate::sim::policy::Policy;
use crate::sim::preset::Preset;
use crate::sim::reaching::{self, Reacher};
use crate::sim::run::{Run, body};
use crate::sim::snapshot;
use crate::ui;

/// Worker threads: `--threads`, or every core.
pub fn threads(requested: Option<u32>) -> u32 {
    requested.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get() as u32))
}

fn bar(total: u64, what: &str) -> ProgressBar {
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::new(total)
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:40}] {pos}/{len} {msg} ({eta})")
            .expect("the template is valid")
            .progress_chars("=> "),
    );
    bar.set_prefix(what.to_string());
    bar
}

fn run_with_bar(setup: &Setup, plan: Plan, what: &str) -> Outcome {
    let progress = bar(u64::from(plan.reps) * u64::from(plan.goals), what);
    let outcome = experiment::run(&setup.preset, &setup.net, plan, &mut |done, _| {
        progress.set_position(done);
    });
    progress.finish_and_clear();
    outcome
}

/// `--headless` without `--steps`: the experiment, its summary, CSV and plot.
pub fn experiment(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let plan = Plan {
        reps: args.reps,
        goals: args.goals,
        seed: setup.preset.seed,
        threads: threads(args.threads),
    };
    let outcome = run_with_bar(setup, plan, setup.preset.policy.name());
    let summary = Summary::new(&setup.preset, &outcome);
    let curve = outputs.wanted(0).then(|| csv::curve(&outcome));
    let figure = outputs.wanted(1).then(|| plot(setup, &outcome));
    let text = if args.json {
        format!("{}\n", summary.to_json())
    } else {
        summary.to_text()
    };
    let contents = [
        curve.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}

/// Figure 7: the run's curve, binned by ten goals, against the random
/// baseline run on the same plan, as SVG.
fn plot(setup: &Setup, outcome: &Outcome) -> String {
    let mut random = setup.clone();
    random.preset.policy = Policy::Random;
    let baseline = if setup.preset.policy == Policy::Random {
        outcome.mean_between(1, outcome.plan.goals).mean
    } else {
        let other = run_with_bar(&random, outcome.plan, "random baseline");
        other.mean_between(1, other.plan.goals).mean
    };
    let points = outcome.binned(10);
    let label = format!(
        "{} (preset {}), mean of {} runs",
        setup.preset.policy.name(),
        setup.preset.name,
        outcome.plan.reps
    );
    let level = format!("random joint changes: {baseline:.0}");
    let title = format!(
        "Average time per goal over {} runs (Ackley 1988, Figure 7)",
        outcome.plan.reps
    );
    svg::figure7(
        &title,
        outcome.plan.goals,
        &[svg::Series {
            label: &label,
            points: &points,
        }],
        &[svg::Level {
            label: &level,
            value: baseline,
        }],
    )
}

/// `train`: fit a network to the preset's trunk and write it.
pub fn train(preset: &Preset, out: &Path, steps: u64) -> Result<()> {
    let outputs = Outputs::check(&[Some(out)])?;
    let config = TrainConfig {
        steps,
        ..TrainConfig::default()
    };
    let progress = bar(steps, "training");
    let start = std::time::Instant::now();
    let net = fk_train::train(&preset.robot, &config, &mut |s| progress.set_position(s));
    progress.finish_and_clear();
    let holdout = fk_train::evaluate(&net, &preset.robot, fk_train::holdout_seed(&config), config.holdout);
    // Never write a network this program would refuse to load.
    let accuracy = [
        holdout.mean_tip_error,
        holdout.mean_tip_error_fraction,
        holdout.mean_point_error,
    ];
    net.validate()
        .and_then(|()| crate::sim::validate::all_finite("holdout", accuracy.iter()))
        .map_err(|e| crate::sim::error::LoadError::invalid(out, e.under("net")))?;
    let file = NetworkFile {
        format_version: NETWORK_FORMAT,
        robot: preset.robot.clone(),
        training: config,
        holdout,
        net,
    };
    let written = outputs.finish("", &[Some(file.to_ron().as_bytes())]);
    let wrote = if written.is_ok() {
        format!("; wrote {}", out.display())
    } else {
        String::new()
    };
    outputs.print(&format!(
        "trained {steps} steps in {:.1} s; held-out mean tip error {:.5} ({:.3}% of the arm's length){wrote}\n",
        start.elapsed().as_secs_f64(),
        holdout.mean_tip_error,
        100.0 * holdout.mean_tip_error_fraction,
    ))?;
    Ok(written?)
}

/// `sweep`: the experiment over a grid, as a Markdown table.
pub fn sweep(setup: &Setup, grid: &[sweep::Axis], reps: u32, goals: u32, threads_arg: Option<u32>) -> Result<()> {
    let points = sweep::presets(&setup.preset, grid).map_err(crate::error::Error::Set)?;
    let plan = Plan {
        reps,
        goals,
        seed: setup.preset.seed,
        threads: threads(threads_arg),
    };
    eprintln!("{} grid points x {reps} repetitions x {goals} goals", points.len());
    let table = sweep::run(&points, &setup.net, plan, grid, &mut |row| eprint!("{row}"));
    Ok(Outputs::default().print(&table)?)
}

/// `--headless --steps N`: one run (fresh, or from `--load`), N iterations,
/// then `--save`, and the screen (`--render`) or a one-line summary.
pub fn steps(setup: &Setup, args: &HeadlessArgs, snapshots: &SnapshotArgs) -> Result<()> {
    let outputs = Outputs::check(&[snapshots.save.as_deref()])?;
    let mut run = match &snapshots.load {
        Some(path) => snapshot::load(path, snapshots.allow_edited)?,
        None => Run::new(setup.preset.clone(), setup.net.clone()),
    };
    let n = args.steps.unwrap_or(0);
    let mut trail = VecDeque::new();
    let start = std::time::Instant::now();
    for _ in 0..n {
        let event = run.step();
        run.check_after(&event)?;
        push_trail(&mut trail, run.tip());
    }
    let wall = start.elapsed().as_secs_f64();
    let saved = match outputs.path(0) {
        Some(path) => Some(snapshot::checked_text(&run, path)?),
        None => None,
    };
    let text = if args.render {
        let mut app = App::new(false);
        app.view = Some(View::still(&run, trail.into()));
        ui::render_to_string(&app, args.size.0, args.size.1)
    } else if args.json {
        StepsSummary::new(&run, n, wall).to_json()
    } else {
        StepsSummary::new(&run, n, wall).to_text()
    };
    Ok(outputs.finish(&text, &[saved.as_deref().map(str::as_bytes)])?)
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
pub fn reach(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let preset = &setup.preset;
    let body = body(preset, &setup.net);
    let mut settings = preset.reach.clone();
    if let Some(n) = args.steps {
        settings.max_iterations = n.clamp(1, 1_000_000) as u32;
    }
    let mut reacher = Reacher::new(&body, settings);
    reacher.run_to_end(&body);
    if args.render {
        let mut app = App::new(false);
        let mut view = View::still(&Run::new(preset.clone(), setup.net.clone()), Vec::new());
        view.reach = Some(ReachView::of(&reacher, &preset.robot, true));
        app.view = Some(view);
        return Ok(Outputs::default().print(&ui::render_to_string(&app, args.size.0, args.size.1))?);
    }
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
            "reach on preset '{}' with errors on {:?}: {} after {} iterations; head error {:.4}, tail error {:.4}, worst {:.4} (tolerance {})\n",
            summary.preset,
            reacher.settings.errors,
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

/// `--headless --compare`: every contender on the same plan, as a table.
pub fn compare(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let outputs = Outputs::check(&[args.out.as_deref(), args.plot.as_deref()])?;
    let plan = Plan {
        reps: args.reps,
        goals: args.goals,
        seed: setup.preset.seed,
        threads: threads(args.threads),
    };
    let progress = bar(comparison::CONTENDERS.len() as u64, "comparing");
    let rows = comparison::run(&setup.preset, &setup.net, plan, &mut |name| {
        progress.set_message(name.to_string());
        progress.inc(1);
    });
    progress.finish_and_clear();
    let table = comparison::markdown(&rows);
    let written_table = args.out.as_ref().map(|path| {
        let is_markdown = path.extension().is_some_and(|e| e == "md");
        if is_markdown {
            table.clone()
        } else {
            comparison::csv(&rows)
        }
    });
    let figure = args.plot.as_ref().map(|_| {
        let binned: Vec<_> = rows.iter().map(|r| r.outcome.binned(10)).collect();
        let series: Vec<svg::Series<'_>> = rows
            .iter()
            .zip(&binned)
            .map(|(r, points)| svg::Series { label: r.name, points })
            .collect();
        let title = format!("Average time per goal over {} runs: ALVIS and its ablations", plan.reps);
        svg::figure7(&title, plan.goals, &series, &[])
    });
    let text = if args.json {
        let summaries: Vec<&Summary> = rows.iter().map(|r| &r.summary).collect();
        format!(
            "{}\n",
            serde_json::to_string_pretty(&summaries).expect("summaries always serialise")
        )
    } else {
        format!(
            "{} repetitions x {} goals, seed {}, preset '{}'\n\n{table}",
            plan.reps, plan.goals, plan.seed, setup.preset.name
        )
    };
    let contents = [
        written_table.as_deref().map(str::as_bytes),
        figure.as_deref().map(str::as_bytes),
    ];
    Ok(outputs.finish(&text, &contents)?)
}
