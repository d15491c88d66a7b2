//! The goals-as-inputs variant in the explorer and on the command line: the
//! goal network's pane (its desired configuration as a ghost arm), its live
//! rows, and the generalisation experiment's outputs.

use crate::common;

use alvis_tui::app::{AlvisView, App, Panel};
use std::path::Path;

use alvis_tui::sim::lab::generalise;
use alvis_tui::sim::model::agent::params::GoalsAs;
use alvis_tui::sim::model::run::{Event, Run};
use alvis_tui::sim::store::snapshot::{parse, to_ron};
use alvis_tui::ui::render_to_string;

/// The paper run with goals as inputs, after `goals` achieved goals and
/// `more` iterations of the next.
fn variant(goals: usize, more: u64) -> Run {
    let (mut preset, net) = common::preset("paper");
    preset.set("alvis.goals_as=inputs").unwrap();
    let mut run = Run::new(preset, net);
    let mut achieved = 0;
    while achieved < goals {
        if let Event::Achieved(_) = run.step() {
            achieved += 1;
        }
    }
    for _ in 0..more {
        run.step();
    }
    run
}

fn app_of(run: &Run) -> App {
    let mut app = App::new(false);
    app.view = Some(AlvisView::still(run, Vec::new()));
    app
}

#[test]
fn the_do_be_pane_shows_the_goal_networks_desired_configuration() {
    let run = variant(5, 10);
    let app = app_of(&run);
    let view = app.view.as_ref().and_then(|v| v.alvis()).unwrap();
    assert!(view.goal_network);
    assert_eq!(Some(view.do_be.ghost), run.desired());
    assert_eq!(view.do_be.strength, run.goal_inputs.as_ref().unwrap().strength);
    let screen = render_to_string(&app, 120, 40);
    assert!(screen.contains("Goal network"), "{screen}");
    insta::assert_snapshot!("goal_network_120x40", screen);
}

#[test]
fn the_live_panel_lists_the_goal_networks_parameters() {
    let mut app = app_of(&variant(1, 0));
    app.panel = Some(Panel::default());
    let screen = render_to_string(&app, 120, 40);
    assert!(
        screen.contains("alvis.goal_net.rate") && screen.contains("alvis.goal_net.steps"),
        "{screen}"
    );
    insta::assert_snapshot!("goal_network_panel_120x40", screen);
    // Figure 4's run has neither row.
    let mut plain = app_of(&common::run("paper"));
    plain.panel = Some(Panel::default());
    assert!(!render_to_string(&plain, 120, 40).contains("goal_net"));
}

#[test]
fn the_generalisation_experiment_writes_its_table_and_plot() {
    let dir = common::temp_dir("generalise");
    let out = common::alvis(
        &[
            "--headless",
            "--generalise",
            "--reps",
            "3",
            "--goals",
            "40",
            "--out",
            "g.md",
            "--plot",
            "g.svg",
        ],
        &dir,
    );
    assert!(out.status.success(), "{}", common::stderr(&out));
    let text = common::stdout(&out);
    assert!(text.contains("training on 24 goals"), "{text}");
    let table = std::fs::read_to_string(dir.join("g.md")).unwrap();
    assert_eq!(table.lines().count(), 2 + 9, "{table}");
    assert!(table.contains("held-out keys \"3\" \"5\" \"*\", first time"));
    let svg = std::fs::read_to_string(dir.join("g.svg")).unwrap();
    assert_eq!(svg.matches("<svg").count(), 3, "two panels in one document");
    let json = common::alvis(
        &["--headless", "--generalise", "--reps", "2", "--goals", "20", "--json"],
        &dir,
    );
    let rows: serde_json::Value = serde_json::from_str(&common::stdout(&json)).unwrap();
    assert_eq!(rows.as_array().unwrap().len(), 9);
    assert!(rows[1]["network"]["mean"].is_number());
}

/// Too few goals to train: the training phase has no row, nothing reads
/// "goals 1-0" or "-0", and the CSV leaves what was never posed empty.
#[test]
fn a_run_too_short_to_train_says_so_without_empty_phases() {
    let dir = common::temp_dir("generalise-short");
    let args = [
        "--headless",
        "--generalise",
        "--reps",
        "2",
        "--goals",
        "1",
        "--out",
        "g.csv",
    ];
    let out = common::alvis(&args, &dir);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let text = common::stdout(&out);
    assert!(!text.contains("1-0") && !text.contains("-0 ±"), "{text}");
    assert!(text.contains("goals 1-1 |"), "{text}");
    let csv = std::fs::read_to_string(dir.join("g.csv")).unwrap();
    assert!(!csv.contains("NaN") && csv.contains(",,0,,,0,"), "{csv}");
}

/// A run of the generalisation experiment's preset (20 training goals).
fn experiment_run(goals_as: GoalsAs) -> Run {
    let (preset, net) = common::preset("paper");
    Run::new(generalise::preset(&preset, 20, goals_as), net)
}

#[test]
fn a_goal_network_run_round_trips_and_resumes_identically() {
    let mut original = experiment_run(GoalsAs::Inputs);
    original.run_goals(25);
    for _ in 0..100 {
        original.step();
    }
    let text = to_ron(&original);
    assert!(text.contains("goals_as: Inputs") && text.contains("goal_inputs: Some"));
    let mut restored = parse(&text, Path::new("mem"), false).unwrap();
    assert_eq!(restored, original);
    for _ in 0..2000 {
        original.step();
        restored.step();
    }
    assert_eq!(to_ron(&restored), to_ron(&original));
}

#[test]
fn figure_four_runs_write_none_of_the_variant() {
    let (preset, net) = common::preset("paper");
    let text = to_ron(&Run::new(preset, net));
    for field in ["goals_as", "goal_net", "goal_inputs", "schedule", "extra"] {
        assert!(!text.contains(field), "{field}");
    }
    // A goal network without goals as inputs (or none with) is refused.
    let mut bad = experiment_run(GoalsAs::Units);
    bad.goal_inputs = experiment_run(GoalsAs::Inputs).goal_inputs;
    assert_eq!(bad.validate().unwrap_err().field, "goal_inputs");
}
