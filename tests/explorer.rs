//! The explorer driven as a user drives it, without a terminal: key presses
//! through the app's key table, commands to a real worker thread, and the
//! screen after each step.

mod common;

use std::time::Duration;

use alvis_tui::app::{App, Link, Mode, Options, Speed, Update, View};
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
        let options = Options {
            snapshot_dir: common::temp_dir("explorer-session"),
            paused: true,
            speed: Speed::PerSecond(1),
            allow_edited: false,
            journal: None,
            record: None,
        };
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
