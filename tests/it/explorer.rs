//! The explorer driven as a user drives it, without a terminal: key presses
//! through the app's key table, commands to a real worker thread, and the
//! screen after each step.

use crate::common;

use std::time::Duration;

use alvis_tui::app::{App, Link, Mode, Speed, Update, View};
use alvis_tui::ui::render_to_string;
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// An explorer on the paper preset, paused at the slowest speed (so that
/// running for a moment does no iteration), and its worker.
struct Session {
    app: App,
    link: Link,
}

impl Session {
    fn start() -> Self {
        let options = common::paused_options("explorer-session");
        let mut session = Self {
            app: App::new(false),
            link: Link::spawn(common::run("paper"), options).expect("a thread starts"),
        };
        session.settle(|_| true);
        session
    }

    /// Take in updates until a view satisfies `done`.
    fn settle(&mut self, done: impl Fn(&View) -> bool) {
        loop {
            let update = self
                .link
                .updates
                .recv_timeout(Duration::from_secs(60))
                .expect("the worker answers");
            let is_view = matches!(update, Update::View(_));
            self.app.apply(update, false);
            if is_view && self.app.view.as_ref().is_some_and(&done) {
                return;
            }
        }
    }

    /// Press a key; when it becomes a command, wait for the worker's view
    /// that satisfies `done`.
    fn press(&mut self, code: KeyCode, done: impl Fn(&View) -> bool) {
        if let Some(command) = self.app.on_key(KeyEvent::new(code, KeyModifiers::NONE)) {
            self.link.send(command);
            self.settle(done);
        }
    }

    fn screen(&self) -> String {
        render_to_string(&self.app, 80, 24)
    }
}

fn paused(view: &View) -> bool {
    view.mode == Mode::Paused
}

fn iteration(view: &View) -> u64 {
    view.alvis().map_or(0, |a| a.total_iterations)
}

#[test]
fn start_pause_step_back_help_and_a_goal() {
    let mut s = Session::start();
    insta::assert_snapshot!("1_start", s.screen());
    s.press(KeyCode::Char(' '), |v| v.mode == Mode::Running);
    s.press(KeyCode::Char(' '), paused);
    insta::assert_snapshot!("2_paused_again", s.screen());
    s.press(KeyCode::Right, |v| iteration(v) == 1);
    s.press(KeyCode::Right, |v| iteration(v) == 2);
    insta::assert_snapshot!("3_two_steps", s.screen());
    s.press(KeyCode::Left, |v| iteration(v) == 1);
    insta::assert_snapshot!("4_one_step_back", s.screen());
    s.press(KeyCode::Char('?'), |_| true);
    insta::assert_snapshot!("5_help", s.screen());
    s.press(KeyCode::Esc, |_| true);
    assert!(!s.app.help && !s.app.quit, "Esc closes the help");
    for _ in 0..4 {
        s.press(KeyCode::Char('+'), |_| true);
    }
    s.press(KeyCode::Char('g'), |v| {
        paused(v) && v.alvis().is_some_and(|a| a.achieved == 1)
    });
    insta::assert_snapshot!("6_goal_reached", s.screen());
    let quit = s.app.on_key(KeyEvent::new(KeyCode::Char('q'), KeyModifiers::NONE));
    assert!(s.app.quit && quit.is_some());
    assert!(s.link.stop(), "the worker stops cleanly");
}

#[test]
fn posing_a_goal_interrupts_the_one_searched_for_and_notices_expire() {
    let mut s = Session::start();
    s.press(KeyCode::Right, |v| iteration(v) == 1);
    s.press(KeyCode::Right, |v| iteration(v) == 2);
    // The run starts on "touch 5"; "3" poses goal "touch 3" now, and the
    // interrupted goal is recorded as such.
    assert_eq!(
        s.app
            .view
            .as_ref()
            .map(|v| v.label(v.alvis().unwrap().goal).to_string()),
        Some("5".into())
    );
    s.press(KeyCode::Char('3'), |v| {
        v.alvis().is_some_and(|a| a.iterations_this_goal == 0)
    });
    let view = s.app.view.clone().unwrap();
    let alvis = view.alvis().unwrap();
    assert_eq!(view.label(alvis.goal), "3");
    assert_eq!((alvis.achieved, alvis.capped), (0, 0), "an interrupted goal is neither");
    assert!(alvis.recent_times.is_empty(), "and takes no time per goal");
    assert!(s.screen().contains("goal posed: \"touch 3\""), "{}", s.screen());
    // The notice goes after its time.
    let later = s.app.messages[0].since + alvis_tui::app::MESSAGE_TIME;
    assert!(s.app.expire(later));
    assert!(!s.screen().contains("goal posed"));
    // + climbs the ladder to 100k and then unthrottled.
    for _ in 0..5 {
        s.press(KeyCode::Char('+'), |_| true);
    }
    assert_eq!(s.app.view.as_ref().unwrap().speed, Speed::PerSecond(100_000));
    s.press(KeyCode::Char('+'), |v| v.speed == Speed::Unthrottled);
    let quit = s.app.on_key(KeyEvent::new(KeyCode::Char('q'), KeyModifiers::NONE));
    assert!(quit.is_some() && s.link.stop());
}
