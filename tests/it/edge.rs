//! The edge of the target (issue 14): `--per-key`'s table, JSON, CSV and
//! heat map, `--compare --contenders edge`, and the do-be pane under a
//! recording remedy.

use crate::common;

use std::fs;

use alvis_tui::app::{AlvisView, App};
use alvis_tui::sim::model::run::Event;
use alvis_tui::ui::render_to_string;
use common::{alvis, stderr, stdout, temp_dir};

const SMALL: [&str; 7] = [
    "--headless",
    "--reps",
    "3",
    "--goals",
    "40",
    "--set",
    "max_iterations_per_goal=2000",
];

#[test]
fn per_key_prints_a_row_per_key_and_writes_csv_and_a_heat_map() {
    let dir = temp_dir("per-key");
    let extra = ["--per-key", "--out", "k.csv", "--plot-keys", "k.svg"];
    let out = alvis(&[&SMALL[..], &extra[..]].concat(), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.starts_with("per key, preset 'paper' (recording replace, p_minus 0.03): 3 repetitions x 40 goals"));
    assert!(
        text.contains("\n  all ") && text.contains("relapse: a steady-state goal"),
        "{text}"
    );
    let csv = fs::read_to_string(dir.join("k.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 12 + 1);
    assert!(csv.lines().last().unwrap().starts_with("all,96,"), "{csv}");
    let svg = fs::read_to_string(dir.join("k.svg")).unwrap();
    // Two keypads of twelve keys, each with a dot per repetition that achieved it.
    assert_eq!(svg.matches(r##"stroke="#555555""##).count(), 24);
    assert!(svg.contains("relapse rate") && svg.contains("anchor"));
    assert!(svg.matches("<circle").count() > 24);
}

#[test]
fn the_random_baseline_has_relapses_but_no_recorded_tips() {
    let dir = temp_dir("per-key-random");
    let out = alvis(&[&SMALL[..], &["--per-key", "--policy", "random"][..]].concat(), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        !text.contains("NaN") && text.contains("on the edge: - (0 of 0)"),
        "{text}"
    );
}

#[test]
fn per_key_json_and_its_numbers_agree_with_the_summary() {
    let dir = temp_dir("per-key-json");
    let json = alvis(&[&SMALL[..], &["--per-key", "--json"][..]].concat(), &dir);
    assert!(json.status.success(), "{}", stderr(&json));
    let report: serde_json::Value = serde_json::from_str(&stdout(&json)).unwrap();
    let summary = alvis(&[&SMALL[..], &["--json"][..]].concat(), &dir);
    let summary: serde_json::Value = serde_json::from_str(&stdout(&summary)).unwrap();
    let all = &report["all"];
    let steady = summary["steady_iterations_per_goal"].as_f64().unwrap();
    assert!((all["steady_iterations_per_goal"].as_f64().unwrap() - steady).abs() < 1e-9);
    assert_eq!(report["keys"].as_array().unwrap().len(), 12);
    let posed: u64 = report["keys"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k["presentations"].as_u64().unwrap())
        .sum();
    assert_eq!(posed, all["presentations"].as_u64().unwrap());
    assert!(report["by_depth"]["on_edge"].is_u64());
}

#[test]
fn the_edge_contenders_add_the_per_key_tables_and_the_default_does_not() {
    let dir = temp_dir("compare-edge");
    let edge = alvis(&[&SMALL[..], &["--compare", "--contenders", "edge"][..]].concat(), &dir);
    assert!(edge.status.success(), "{}", stderr(&edge));
    let text = stdout(&edge);
    assert!(
        text.contains("| move-towards 0.5 |") && text.contains("| run | relapses |"),
        "{text}"
    );
    assert!(text.contains("Steady time per goal (relapse rate) per key"));
    let default = alvis(&[&SMALL[..], &["--compare"][..]].concat(), &dir);
    let text = stdout(&default);
    assert!(
        text.contains("ALVIS without do-bes") && !text.contains("relapse"),
        "{text}"
    );
    let refused = alvis(&["--compare", "--contenders", "edge"], &dir);
    assert!(!refused.status.success());
}

#[test]
fn the_do_be_pane_shows_the_depth_of_its_tip_under_a_remedy() {
    let mut run = common::run("paper");
    run.preset.set("alvis.recording=move-towards").unwrap();
    // Until a goal is achieved and the next one has been achieved before.
    loop {
        if let Event::Achieved(_) = run.step()
            && run.history.iter().filter(|g| g.goal == run.goal && !g.capped).count() > 1
        {
            break;
        }
    }
    let mut app = App::new(false);
    app.view = Some(AlvisView::still(&run, Vec::new()));
    let screen = render_to_string(&app, 120, 40);
    assert!(screen.contains("· tip depth 0."), "{screen}");
    insta::assert_snapshot!("do_be_pane_under_move_towards_120x40", screen);
}
