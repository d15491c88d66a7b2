//! Figures 2 and 3: the network used in reverse as a controller.

use crate::common;

use alvis_tui::app::{App, ArrowEnd, Command, Options, Pane, ReachScene, ReachView, Speed, Spot, Worker};
use alvis_tui::sim::model::reaching::{Errors, Reacher};
use alvis_tui::sim::model::run::{Run, body};
use alvis_tui::ui::render_to_string;

fn reach(name: &str, errors: Option<Errors>) -> (alvis_tui::sim::model::preset::Preset, Reacher) {
    let (mut preset, net) = common::preset(name);
    if let Some(e) = errors {
        preset.reach.errors = e;
    }
    let body = body(&preset, &net);
    let mut reacher = Reacher::new(&body, preset.reach.clone());
    reacher.run_to_end(&body);
    (preset, reacher)
}

#[test]
fn the_reaching_presets_share_the_paper_environment() {
    let (paper, _) = common::preset("paper");
    for name in ["figure2", "figure3"] {
        let (p, _) = common::preset(name);
        assert_eq!(
            (&p.robot, &p.goals, &p.alvis, p.random_baseline),
            (&paper.robot, &paper.goals, &paper.alvis, paper.random_baseline)
        );
    }
}

#[test]
fn figure2_converges_on_its_arrow_within_the_strobe() {
    let (preset, reacher) = reach("figure2", None);
    let outcome = reacher.outcome(&preset.robot);
    assert!(outcome.converged, "{outcome:?}");
    assert!(outcome.iterations <= 256 && outcome.iterations > 100, "{outcome:?}");
    assert!(outcome.head_error <= 0.01 && outcome.tail_error <= 0.01);
    // The strobe holds the arm after 1, 2, 4, ..., 128 (it converged before 256).
    assert_eq!(reacher.strobe.len(), 8);
}

#[test]
fn figure3_kinks_with_tip_errors_and_reaches_with_all_joints() {
    let (preset, kinked) = reach("figure3", Some(Errors::Arrow));
    let stuck = kinked.outcome(&preset.robot);
    assert!(!stuck.converged && stuck.worst_error > 0.1, "{stuck:?}");
    assert_eq!(stuck.iterations, preset.reach.max_iterations);
    // Kinked: theta_3 closed against its limit, as in the paper's figure.
    assert!(
        (stuck.final_deg[2] - preset.robot.min_angle_deg).abs() < 1e-9,
        "{stuck:?}"
    );
    // Stuck, not slow: the last thousand iterations gained almost nothing.
    let errors = &kinked.errors;
    assert!(errors[errors.len() - 1000] - errors[errors.len() - 1] < 0.005);
    let (_, whole) = reach("figure3", Some(Errors::AllJoints));
    let reached = whole.outcome(&preset.robot);
    assert!(reached.converged, "{reached:?}");
    assert!(reached.head_error <= 0.01 && reached.tail_error <= 0.01);
}

fn strobe_screen(name: &str, w: u16, h: u16) -> String {
    let (preset, net) = common::preset(name);
    let mut scene = ReachScene::new(&preset, &net);
    scene.run_to_end();
    let mut app = App::new(false);
    app.view = Some(scene.still());
    render_to_string(&app, w, h)
}

#[test]
fn strobe_screens() {
    insta::assert_snapshot!("figure2_120x40", strobe_screen("figure2", 120, 40));
    insta::assert_snapshot!("figure3_100x30", strobe_screen("figure3", 100, 30));
    insta::assert_snapshot!("figure2_80x24", strobe_screen("figure2", 80, 24));
}

fn worker() -> Worker {
    let (preset, net) = common::preset("figure3");
    Worker::new(
        Run::new(preset, net),
        Options {
            snapshot_dir: std::env::temp_dir(),
            paused: true,
            speed: Speed::PerSecond(100),
            allow_edited: false,
            journal: None,
            record: None,
            named: None,
        },
    )
}

#[test]
fn the_reaching_mode_follows_the_keys() {
    let mut w = worker();
    let reach = |w: &Worker| -> ReachView { w.view().reach().cloned().expect("reaching") };
    assert!(w.view().reach().is_some(), "figure3 starts in reaching mode");
    w.handle(Command::Step);
    assert_eq!(reach(&w).iterations, 1);
    // e: all joints; moving the arrow makes it an arrow target again.
    w.handle(Command::ToggleErrors);
    assert_eq!(reach(&w).errors, Errors::AllJoints);
    let before = reach(&w);
    w.handle(Command::MoveArrow {
        end: ArrowEnd::Head,
        dx: 1,
        dy: -1,
    });
    let after = reach(&w);
    assert!((after.head.0 - before.head.0 - 0.02).abs() < 1e-12 && (after.head.1 - before.head.1 + 0.02).abs() < 1e-12);
    assert_eq!(after.tail, before.tail);
    assert_eq!(after.errors, Errors::Arrow);
    assert_eq!(after.iterations, 0, "a new target restarts the count and the strobe");
    assert_eq!(after.pose, None, "an arrow target has no pose");
    w.handle(Command::MoveArrow {
        end: ArrowEnd::Tail,
        dx: 0,
        dy: 2,
    });
    assert!((reach(&w).tail.1 - before.tail.1 - 0.04).abs() < 1e-12);
    // alt+arrows move the whole arrow: its length and direction are kept.
    let (head, tail) = (reach(&w).head, reach(&w).tail);
    w.handle(Command::MoveArrow {
        end: ArrowEnd::Both,
        dx: -1,
        dy: 1,
    });
    let moved = reach(&w);
    for (now, was) in [(moved.head, head), (moved.tail, tail)] {
        assert!((now.0 - was.0 + 0.02).abs() < 1e-12 && (now.1 - was.1 - 0.02).abs() < 1e-12);
    }
    // The arm follows.
    let error = reach(&w).worst_error;
    for _ in 0..50 {
        w.handle(Command::Step);
    }
    assert!(reach(&w).worst_error < error);
    // b hides the strobe; r brings the preset's target back; m leaves.
    w.handle(Command::ToggleStrobe);
    assert!(reach(&w).strobe.is_empty());
    w.handle(Command::Reset);
    assert!(reach(&w).pose.is_some(), "the preset's target is a pose");
    w.handle(Command::ToggleMode);
    assert!(w.view().reach().is_none() && w.view().alvis().is_some());
}

#[test]
fn headless_json_for_figure2() {
    let dir = common::temp_dir("reach-json");
    let out = common::alvis(&["--headless", "--preset", "figure2", "--json"], &dir);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let value: serde_json::Value = serde_json::from_str(&common::stdout(&out)).unwrap();
    assert_eq!(value["converged"], true);
    insta::assert_json_snapshot!(value);
}

#[test]
fn the_mouse_picks_the_nearer_end_and_drags_it() {
    use alvis_tui::app::Pointer;
    let mut w = worker();
    let mut app = App::new(false);
    app.view = Some(w.view());
    let reach = app.view.as_ref().unwrap().reach().cloned().unwrap();
    let near_tail = (reach.tail.0 + 0.01, reach.tail.1);
    let spot = |at| {
        Some(Spot {
            pane: Pane::Arm,
            at,
            key: None,
        })
    };
    let press = app.on_pointer(Pointer::Press, spot(near_tail)).unwrap();
    assert_eq!(
        press,
        Command::PlaceArrow {
            tail: true,
            at: near_tail
        }
    );
    w.handle(press);
    let drag = app.on_pointer(Pointer::Drag, spot((0.1, 0.2))).unwrap();
    w.handle(drag);
    assert_eq!(w.view().reach().unwrap().tail, (0.1, 0.2));
    assert_eq!(w.view().reach().unwrap().head, reach.head);
    assert_eq!(app.on_pointer(Pointer::Release, None), None);
    assert_eq!(
        app.on_pointer(Pointer::Drag, spot((0.3, 0.3))),
        None,
        "no drag after release"
    );
    assert_eq!(app.on_pointer(Pointer::Press, None), None, "outside the arm pane");
    // In ALVIS mode a press off the keys does nothing.
    w.handle(Command::ToggleMode);
    app.view = Some(w.view());
    assert_eq!(app.on_pointer(Pointer::Press, spot((9.0, 9.0))), None);
}

#[test]
fn screen_cells_map_onto_the_arm_pane() {
    use alvis_tui::app::Pointer;
    use alvis_tui::ui::spot_at;
    use ratatui::layout::Rect;
    let w = worker();
    let mut app = App::new(false);
    app.view = Some(w.view());
    let screen = Rect::new(0, 0, 100, 30);
    let at = |app: &App, column, row| spot_at(screen, app, column, row).map(|s| s.at);
    // The borders and the info pane are not the arm pane.
    assert_eq!(at(&app, 0, 0), None);
    assert_eq!(at(&app, 90, 5), None);
    let left = at(&app, 1, 10).unwrap();
    let right = at(&app, 60, 10).unwrap();
    let up = at(&app, 30, 1).unwrap();
    let down = at(&app, 30, 18).unwrap();
    assert!(left.0 < right.0 && (left.1 - right.1).abs() < 1e-12);
    assert!(up.1 > down.1 && (up.0 - down.0).abs() < 1e-12);
    // Side by side a press poses nothing, but the wheel zooms.
    app.side_by_side = true;
    let spot = spot_at(screen, &app, 30, 10);
    assert!(spot.is_some());
    assert_eq!(
        app.on_pointer(Pointer::Press, spot),
        None,
        "side by side nothing is pointed at"
    );
}
