//! Events the screen tells: a success shown on its own frame with its
//! message, `g` stopping there and never on a goal given up, the literal
//! stall said in words, and single steps that narrate Figure 4, at the
//! sizes users run (rendered without colour, as under `NO_COLOR`).

use crate::common;

use alvis_tui::app::{App, Command, Mode, Options, Speed, Update, View, Worker};
use alvis_tui::sim::model::agent::policy::Policy;
use alvis_tui::sim::model::run::Run;
use alvis_tui::ui::render_to_string;

const SIZES: [(u16, u16); 3] = [(80, 24), (120, 40), (200, 60)];

fn worker(run: Run) -> Worker {
    let options = Options {
        speed: Speed::PerSecond(10),
        ..common::paused_options("events")
    };
    Worker::new(run, options)
}

/// `g`, then the worker until it pauses.
fn to_goal(w: &mut Worker) {
    w.handle(Command::RunToGoal);
    while w.view().mode == Mode::ToGoal {
        w.advance(2048);
    }
}

/// The app after it has taken in `view`, as the explorer would.
fn app_seeing(view: View) -> App {
    let mut app = App::new(false);
    app.apply(Update::View(Box::new(view)), false);
    app
}

#[test]
fn g_stops_on_the_success_frame_and_says_what_was_learnt() {
    let mut run = common::run("paper");
    run.run_goals(30);
    let mut w = worker(run);
    to_goal(&mut w);
    let view = w.view();
    let alvis = view.alvis().unwrap();
    let ending = alvis.ending.clone().expect("a goal ended");
    assert!(alvis.success && !ending.record.capped, "the frame of the success");
    assert_eq!(alvis.goal, ending.record.goal as usize, "the touched goal is shown");
    assert_eq!(alvis.iterations_this_goal, ending.record.iterations);
    assert_eq!(alvis.do_be.ghost, alvis.arm, "the do-be now holds the pose on screen");
    let app = app_seeing(view.clone());
    for (w_, h) in SIZES {
        let screen = render_to_string(&app, w_, h);
        let label = &ending.label;
        assert!(screen.contains(&format!("touched \"{label}\" ✓")), "{screen}");
        assert!(screen.contains(&format!("touched {label} in ")), "{screen}");
        insta::assert_snapshot!(format!("success_{w_}x{h}"), screen);
    }
    // The next step leaves the success frame for the next goal.
    w.handle(Command::Step);
    assert!(!w.view().alvis().unwrap().success);
}

#[test]
fn g_never_stops_on_a_goal_given_up() {
    let (mut preset, net) = common::preset("paper");
    preset.policy = Policy::Random;
    preset.max_iterations_per_goal = 60;
    let mut w = worker(Run::new(preset, net));
    to_goal(&mut w);
    let alvis = w.view().alvis().unwrap().clone();
    assert!(alvis.capped > 0, "goals were given up on the way");
    assert_eq!(alvis.achieved, 1, "it stopped on the first success");
    assert!(alvis.success);
    // A goal given up says so.
    let mut w = {
        let (mut preset, net) = common::preset("paper");
        preset.policy = Policy::Random;
        preset.max_iterations_per_goal = 1;
        worker(Run::new(preset, net))
    };
    w.handle(Command::Step);
    let app = app_seeing(w.view());
    let screen = render_to_string(&app, 120, 40);
    assert!(
        screen.contains("gave up on") && screen.contains("after 1 iterations"),
        "{screen}"
    );
}

#[test]
fn single_steps_narrate_the_winner_the_move_and_the_strengths() {
    let mut run = common::run("paper");
    run.run_goals(5);
    let mut w = worker(run);
    let mut winners = Vec::new();
    for _ in 0..10 {
        w.handle(Command::Step);
        let story = w.view().alvis().unwrap().last.clone().expect("a step is told");
        winners.push(story.push.expect("ALVIS pushes").winner);
    }
    let app = app_seeing(w.view());
    for (w_, h) in SIZES {
        let screen = render_to_string(&app, w_, h);
        assert!(screen.contains("won step 2"), "{screen}");
        insta::assert_snapshot!(format!("step_{w_}x{h}"), screen);
    }
    // Stepping back tells the iteration it lands on.
    let at = w.view().alvis().unwrap().total_iterations;
    w.handle(Command::StepBack);
    let story = w.view().alvis().unwrap().last.clone().expect("told after a step back");
    assert_eq!(story.at, at - 1);
}

#[test]
fn the_literal_stall_says_why_on_screen() {
    let mut run = common::run("figure4-literal");
    let mut stalled = false;
    for _ in 0..200_000 {
        run.step();
        let mut w = worker(run.clone());
        w.handle(Command::Step);
        let last = w.view().alvis().unwrap().last.clone().unwrap();
        if last.stalled() {
            let screen = render_to_string(&app_seeing(w.view()), 120, 40);
            assert!(
                screen.contains("stalled: the winning don't-be's output weights"),
                "{screen}"
            );
            stalled = true;
            break;
        }
        for _ in 0..999 {
            run.step();
        }
    }
    assert!(stalled, "figure4-literal stalls");
}
