//! The live parameter panel, the timeline bar and a branch notice, as
//! users see them at two sizes, driven through the key table.

use crate::common;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use alvis_tui::app::{App, Command, Update, Worker};
use alvis_tui::ui::render_to_string;

struct Explorer {
    app: App,
    worker: Worker,
}

impl Explorer {
    fn new() -> Self {
        let mut explorer = Self {
            app: App::new(false),
            worker: Worker::new(common::run("paper"), common::paused_options("live")),
        };
        explorer.show();
        explorer
    }

    fn show(&mut self) {
        self.app.apply(Update::View(Box::new(self.worker.view())), false);
    }

    fn send(&mut self, command: Command) {
        if let Some(notice) = self.worker.handle(command) {
            self.app.apply(Update::Notice(notice), false);
        }
        self.show();
    }

    fn key(&mut self, code: KeyCode) {
        if let Some(command) = self.app.on_key(KeyEvent::new(code, KeyModifiers::NONE)) {
            self.send(command);
        }
    }

    fn type_text(&mut self, text: &str) {
        for c in text.chars() {
            self.key(KeyCode::Char(c));
        }
    }

    fn snapshot(&self, name: &str) {
        for (w, h) in [(80, 24), (120, 40)] {
            insta::assert_snapshot!(format!("{name}_{w}x{h}"), render_to_string(&self.app, w, h));
        }
    }
}

#[test]
fn the_panel_the_timeline_bar_and_a_branch() {
    let mut e = Explorer::new();
    e.worker.advance(3_000);
    e.show();
    e.key(KeyCode::Tab);
    e.key(KeyCode::Char('+'));
    for _ in 0..7 {
        e.key(KeyCode::Down);
    }
    e.key(KeyCode::Char('+'));
    e.key(KeyCode::Up);
    e.key(KeyCode::Enter);
    for _ in 0..4 {
        e.key(KeyCode::Backspace);
    }
    e.type_text("-1");
    e.key(KeyCode::Enter);
    let params = &e.app.view.as_ref().unwrap().alvis().unwrap().params;
    assert_eq!(params.iter().filter(|p| p.changed()).count(), 2, "k_r and the variant");
    e.snapshot("panel");
    e.key(KeyCode::Char('d'));
    let params = &e.app.view.as_ref().unwrap().alvis().unwrap().params;
    assert!(params.iter().all(|p| !p.changed()), "d brings back the preset's values");
    e.key(KeyCode::Char('k'));
    e.key(KeyCode::Char('+'));
    e.key(KeyCode::Esc);
    assert!(e.app.panel.is_none() && !e.app.quit, "Esc closes the panel");
    e.key(KeyCode::Char('t'));
    e.type_text("1,200");
    e.key(KeyCode::Enter);
    e.key(KeyCode::Char(']'));
    e.snapshot("timeline");
    e.key(KeyCode::Char('4'));
    e.snapshot("branch");
    let view = e.app.view.as_ref().unwrap().alvis().unwrap();
    assert_eq!(view.timeline.now, view.total_iterations, "the branch starts here");
}

/// A run begun with `--set` says so in the status, as a live change does,
/// and the panel still restores the values it began with.
#[test]
fn a_run_begun_with_set_is_starred_in_the_status() {
    let (named, net) = common::preset("paper");
    let mut preset = named.clone();
    preset.set("alvis.k_r=4").expect("an accepted value");
    let options = alvis_tui::app::Options {
        named: Some(named),
        ..common::paused_options("live-set")
    };
    let mut explorer = Explorer {
        app: App::new(false),
        worker: Worker::new(alvis_tui::sim::model::run::Run::new(preset, net), options),
    };
    explorer.show();
    let screen = render_to_string(&explorer.app, 120, 40);
    assert!(screen.contains("paper*, k_r = 4"), "{screen}");
    // Unstarred once the value is back at the named preset's.
    explorer.send(Command::SetParam("alvis.k_r=1".into()));
    let screen = render_to_string(&explorer.app, 120, 40);
    assert!(!screen.contains("paper*"), "{screen}");
}
