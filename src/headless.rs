//! The headless front end: the Figure 7 experiment, single runs, training and
//! sweeps, writing to stdout and files instead of a terminal screen.

use std::path::Path;

use std::collections::VecDeque;

use crate::app::state::App;
use crate::app::view::{ReachView, View, push_trail};
use crate::cli::{HeadlessArgs, SnapshotArgs};
use crate::error::Result;
use crate::report::progress::bar;
use crate::report::shard::{self, Shard};
use crate::report::{compare as comparison, csv, figure7, summary::Summary, svg, sweep};
use crate::setup::Setup;
use crate::sim::experiment::{self, Outcome, Plan};
use crate::sim::fk_train::{self, TrainConfig};
use crate::sim::net_file::{NETWORK_FORMAT, NetworkFile};
use crate::sim::policy::Policy;
use crate::sim::preset::Preset;
use crate::sim::reaching::{self, Reacher};
use crate::sim::run::{Run, body};
use crate::sim::{atomic, snapshot};
use crate::ui;

/// Worker threads: `--threads`, or every core.
pub fn threads(requested: Option<u32>) -> u32 {
    requested.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get() as u32))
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
    let plan = Plan {
        reps: args.reps,
        goals: args.goals,
        seed: setup.preset.seed,
        threads: threads(args.threads),
    };
    let outcome = run_with_bar(setup, plan, setup.preset.policy.name());
    let summary = Summary::new(&setup.preset, &outcome);
    if let Some(path) = &args.out {
        atomic::write(path, csv::curve(&outcome).as_bytes())?;
    }
    if let Some(path) = &args.plot {
        plot(setup, &outcome, path)?;
    }
    if args.json {
        println!("{}", summary.to_json());
    } else {
        print!("{}", summary.to_text());
    }
    Ok(())
}

/// Figure 7: the run's curve against the random baseline run on the same plan.
fn plot(setup: &Setup, outcome: &Outcome, path: &Path) -> Result<()> {
    let mut random = setup.clone();
    random.preset.policy = Policy::Random;
    let other = (setup.preset.policy != Policy::Random).then(|| run_with_bar(&random, outcome.plan, "random baseline"));
    let svg = figure7::plot(&setup.preset, outcome, other.as_ref().unwrap_or(outcome));
    Ok(atomic::write(path, svg.as_bytes())?)
}

/// `train`: fit a network to the preset's trunk and write it.
pub fn train(preset: &Preset, out: &Path, steps: u64) -> Result<()> {
    // Fail before the training, not after it, when the output cannot be written.
    let dir = out
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        let source = std::io::Error::new(std::io::ErrorKind::NotFound, "its directory does not exist");
        return Err(crate::sim::error::LoadError::Io {
            path: out.to_path_buf(),
            action: "cannot write",
            source,
        }
        .into());
    }
    let config = TrainConfig {
        steps,
        ..TrainConfig::default()
    };
    let progress = bar(steps, "training");
    let start = std::time::Instant::now();
    let net = fk_train::train(&preset.robot, &config, &mut |s| progress.set_position(s));
    progress.finish_and_clear();
    let holdout = fk_train::evaluate(&net, &preset.robot, fk_train::holdout_seed(&config), config.holdout);
    let file = NetworkFile {
        format_version: NETWORK_FORMAT,
        robot: preset.robot.clone(),
        training: config,
        holdout,
        net,
    };
    atomic::write(out, file.to_ron().as_bytes())?;
    println!(
        "trained {steps} steps in {:.1} s; held-out mean tip error {:.5} ({:.3}% of the arm's length); wrote {}",
        start.elapsed().as_secs_f64(),
        holdout.mean_tip_error,
        100.0 * holdout.mean_tip_error_fraction,
        out.display()
    );
    Ok(())
}

/// `sweep`: the experiment over a grid, as a Markdown table (with `--shard`,
/// one shard's repetitions as JSON lines).
pub fn sweep(
    setup: &Setup,
    grid: &[sweep::Axis],
    reps: u32,
    goals: u32,
    threads_arg: Option<u32>,
    part: Option<Shard>,
) -> Result<()> {
    let points = sweep::presets(&setup.preset, grid).map_err(crate::error::Error::Set)?;
    let plan = Plan {
        reps,
        goals,
        seed: setup.preset.seed,
        threads: threads(threads_arg),
    };
    if let Some(part) = part {
        return shard::sweep(setup, grid, plan, part);
    }
    eprintln!("{} grid points x {reps} repetitions x {goals} goals", points.len());
    let progress = bar(points.len() as u64 * u64::from(reps) * u64::from(goals), "sweep");
    let table = sweep::run(&points, &setup.net, plan, grid, &mut |done, _| {
        progress.set_position(done);
    });
    progress.finish_and_clear();
    print!("{table}");
    Ok(())
}

/// `--headless --steps N`: one run (fresh, or from `--load`), N iterations,
/// then `--save`, and the screen (`--render`) or a one-line summary.
pub fn steps(setup: &Setup, args: &HeadlessArgs, snapshots: &SnapshotArgs) -> Result<()> {
    let mut run = match &snapshots.load {
        Some(path) => snapshot::load(path, snapshots.allow_edited)?,
        None => Run::new(setup.preset.clone(), setup.net.clone()),
    };
    let n = args.steps.unwrap_or(0);
    let mut trail = VecDeque::new();
    let start = std::time::Instant::now();
    for _ in 0..n {
        run.step();
        push_trail(&mut trail, run.tip());
    }
    let wall = start.elapsed().as_secs_f64();
    if let Some(path) = &snapshots.save {
        snapshot::save(&run, path)?;
    }
    let view = View::still(&run, trail.into());
    if args.render {
        let mut app = App::new(false);
        app.view = Some(view);
        print!("{}", ui::render_to_string(&app, args.size.0, args.size.1));
    } else {
        println!(
            "{} on preset '{}': iteration {}, goals achieved {} ({} capped), mean time per goal {}, current goal \"touch {}\" for {} iterations ({:.2} M iterations/s)",
            run.policy,
            run.preset.name,
            run.total_iterations,
            view.achieved,
            view.capped,
            view.mean_time.map_or("-".into(), |m| format!("{m:.1}")),
            view.goal_label(),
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
        print!("{}", ui::render_to_string(&app, args.size.0, args.size.1));
        return Ok(());
    }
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
            "reach on preset '{}' with errors on {:?}: {} after {} iterations; head error {:.4}, tail error {:.4}, worst {:.4} (tolerance {})",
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
        );
    }
    Ok(())
}

/// `--headless --compare`: every contender on the same plan, as a table.
pub fn compare(setup: &Setup, args: &HeadlessArgs) -> Result<()> {
    let plan = Plan {
        reps: args.reps,
        goals: args.goals,
        seed: setup.preset.seed,
        threads: threads(args.threads),
    };
    let total = comparison::CONTENDERS.len() as u64 * u64::from(plan.reps) * u64::from(plan.goals);
    let progress = bar(total, "comparing");
    let rows = comparison::run(&setup.preset, &setup.net, plan, &mut |name, done, _| {
        progress.set_message(name.to_string());
        progress.set_position(done);
    });
    progress.finish_and_clear();
    let table = comparison::markdown(&rows);
    if let Some(path) = &args.out {
        let is_markdown = path.extension().is_some_and(|e| e == "md");
        let text = if is_markdown {
            table.clone()
        } else {
            comparison::csv(&rows)
        };
        atomic::write(path, text.as_bytes())?;
    }
    if let Some(path) = &args.plot {
        let binned: Vec<_> = rows.iter().map(|r| r.outcome.binned(10)).collect();
        let series: Vec<svg::Series<'_>> = rows
            .iter()
            .zip(&binned)
            .map(|(r, points)| svg::Series { label: r.name, points })
            .collect();
        let title = format!("Average time per goal over {} runs: ALVIS and its ablations", plan.reps);
        atomic::write(path, svg::figure7(&title, plan.goals, &series, &[]).as_bytes())?;
    }
    if args.json {
        let summaries: Vec<&Summary> = rows.iter().map(|r| &r.summary).collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&summaries).expect("summaries always serialise")
        );
    } else {
        println!(
            "{} repetitions x {} goals, seed {}, preset '{}'\n",
            plan.reps, plan.goals, plan.seed, setup.preset.name
        );
        print!("{table}");
    }
    Ok(())
}
