//! The explorer's screens, drawn by the same render functions into a
//! `TestBackend`, at the sizes users run.

use crate::common;

use alvis_tui::app::{AlvisView, App, Notice, Screen, TRAIL, Trail, Update};
use alvis_tui::sim::model::run::{Event, Run};
use alvis_tui::ui::render_to_string;

fn app_of(run: &Run, trail: Vec<(f64, f64)>) -> App {
    let mut app = App::new(false);
    app.view = Some(AlvisView::still(run, trail));
    app
}

/// Step the paper run `n` times, or until a goal is achieved.
fn advance(n: u64, stop_at_goal: bool) -> (Run, Vec<(f64, f64)>) {
    let mut run = common::run("paper");
    let mut trail = Trail::default();
    for _ in 0..n {
        let event = run.step();
        trail.push(run.tip());
        if stop_at_goal && matches!(event, Event::Achieved(_)) {
            break;
        }
    }
    assert!(trail.points().len() <= TRAIL);
    (run, trail.points())
}

#[test]
fn screens_at_two_sizes() {
    let start = advance(0, false);
    let mid = advance(150, false);
    assert!(mid.0.iterations_this_goal > 0 && mid.0.history.is_empty(), "mid-search");
    let goal = advance(100_000, true);
    assert_eq!(goal.0.history.len(), 1);
    assert_eq!(goal.0.iterations_this_goal, 0);
    for (w, h) in [(80, 24), (120, 40)] {
        for (name, (run, trail)) in [("start", &start), ("mid_search", &mid), ("after_goal", &goal)] {
            let screen = render_to_string(&app_of(run, trail.clone()), w, h);
            insta::assert_snapshot!(format!("{name}_{w}x{h}"), screen);
        }
    }
}

#[test]
fn help_overlay() {
    let (run, trail) = advance(150, false);
    let mut app = app_of(&run, trail);
    app.help = true;
    insta::assert_snapshot!(render_to_string(&app, 80, 24));
}

#[test]
fn load_prompt_and_error_message() {
    let (run, trail) = advance(150, false);
    let mut app = app_of(&run, trail);
    app.prompt = Some(alvis_tui::app::Prompt::typed("snapshots/old.ron"));
    let prompt = render_to_string(&app, 100, 30);
    assert!(
        prompt.contains("load snapshot") && prompt.contains("snapshots/old.ron"),
        "{prompt}"
    );
    app.prompt = None;
    app.apply(Update::Notice(Notice::LoadFailed("x.ron: cannot read".into())), false);
    assert!(render_to_string(&app, 100, 30).contains("load failed: x.ron: cannot read"));
}

#[test]
fn too_small_terminal() {
    let (run, trail) = advance(10, false);
    let screen = render_to_string(&app_of(&run, trail), 50, 15);
    insta::assert_snapshot!(screen);
}

#[test]
fn every_size_from_tiny_to_large_renders_without_panicking() {
    let (run, trail) = advance(3_000, false);
    let app = app_of(&run, trail);
    for w in [1, 10, 59, 60, 61, 80, 133, 200] {
        for h in [1, 5, 17, 18, 19, 24, 50, 60] {
            let screen = render_to_string(&app, w, h);
            assert_eq!(screen.lines().count(), h as usize);
        }
    }
}

#[test]
fn a_run_with_nan_weights_still_renders() {
    let (mut run, trail) = advance(200, false);
    let t = run.goal as usize;
    run.alvis.do_be[t].w_out[0] = f64::NAN;
    run.alvis.dont_be[t * 4].w_out[3] = f64::INFINITY;
    let screen = render_to_string(&app_of(&run, trail), 80, 24);
    assert!(screen.contains("Do-be"));
}

#[test]
fn side_by_side_on_the_same_goals() {
    use alvis_tui::app::Command;
    use alvis_tui::sim::model::agent::policy::Policy;
    use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    let paired = |policy| {
        let (mut preset, net) = common::preset("paper");
        preset.policy = policy;
        let mut run = Run::paired(preset, net);
        for _ in 0..3_000 {
            run.step();
        }
        run
    };
    let (alvis, random) = (paired(Policy::Alvis), paired(Policy::Random));
    let mut app = App::new(false);
    app.side_by_side = true;
    app.apply(Update::View(Box::new(AlvisView::still(&alvis, Vec::new()))), false);
    app.apply(Update::View(Box::new(AlvisView::still(&random, Vec::new()))), true);
    insta::assert_snapshot!(render_to_string(&app, 120, 40));
    // What would make the two runs differ in more than their policy is refused.
    let key = |c| KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE);
    assert_eq!(app.on_key(key('p')), None);
    assert_eq!(app.on_key(key('l')), None);
    assert_eq!(app.notice(), Some(&Notice::NotOnThisScreen(Screen::Compare)));
    assert!(render_to_string(&app, 120, 40).contains(" not while two runs are side by side"));
    assert_eq!(app.on_key(key(' ')), Some(Command::TogglePause));
    app.apply(Update::Notice(Notice::Saved("x".into())), true);
    assert!(render_to_string(&app, 120, 40).contains(" random: saved x"));
}
