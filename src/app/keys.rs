//! Where a key press goes: to the overlay or prompt that has the keys, if it
//! takes the key, else to the screen's key table, if the overlay lets it
//! through ([`passes`]). Both come from the tables in `app/bindings/`, so the
//! footer's keys are the keys that act.

use crossterm::event::KeyEvent;

use super::bindings::{Action, Edit, Lookup, Overlay, edit_for, lookup, passes};
use super::prompt::{Outcome, Prompt};
use super::protocol::{Command, Notice, Screen};
use super::state::App;

impl App {
    /// What has the keys before the screen's table, if anything: the load
    /// prompt, the help, then the go-to prompt and the panel (which belong
    /// to the ALVIS screen).
    pub fn overlay(&self) -> Option<Overlay> {
        let live = self.screen() == Screen::Alvis;
        if self.prompt.is_some() {
            Some(Overlay::Load)
        } else if self.help {
            Some(Overlay::Help)
        } else if self.goto.is_some() && live {
            Some(Overlay::GoTo)
        } else {
            match &self.panel {
                Some(panel) if live && panel.typing.is_some() => Some(Overlay::Typing),
                Some(_) if live => Some(Overlay::Panel),
                _ => None,
            }
        }
    }

    /// A key press; returns the command for the worker, if any.
    pub fn on_key(&mut self, key: KeyEvent) -> Option<Command> {
        if self.screen() != Screen::Alvis {
            self.panel = None;
            self.goto = None;
        }
        let overlay = self.overlay();
        if let Some((overlay, edit)) = overlay.and_then(|o| Some((o, edit_for(o, &key)?))) {
            return self.on_edit(overlay, edit, key);
        }
        let screen = self.screen();
        let action = match lookup(&key, screen) {
            Lookup::Acts(action) if overlay.is_none_or(|o| passes(o, &action)) => action,
            Lookup::Elsewhere if overlay.is_none() => {
                self.tell(Notice::NotOnThisScreen(screen));
                return None;
            }
            _ => return None,
        };
        self.act(action)
    }

    /// A key the overlay on show takes.
    fn on_edit(&mut self, overlay: Overlay, edit: Edit, key: KeyEvent) -> Option<Command> {
        match overlay {
            Overlay::Help => {
                self.on_help_edit(edit);
                None
            }
            Overlay::Load => self.on_prompt_edit(edit, key),
            Overlay::Panel => self.on_panel_edit(edit),
            Overlay::Typing => self.on_typing_edit(edit, key),
            Overlay::GoTo => self.on_goto_edit(edit, key),
        }
    }

    /// Carry out a key's action; the command for the worker, if any.
    fn act(&mut self, action: Action) -> Option<Command> {
        match action {
            Action::Help => {
                self.help = true;
                None
            }
            Action::Close => {
                self.chart.zoom = false;
                None
            }
            Action::Quit => {
                self.quit = true;
                Some(Command::Quit)
            }
            Action::Suspend => {
                self.suspend = true;
                None
            }
            Action::Load => {
                self.prompt = Some(Prompt::default());
                Some(Command::ListSnapshots)
            }
            Action::Pose(label) => self.pose(&label.to_string()),
            Action::Panel => {
                self.panel = Some(super::panel::Panel::default());
                None
            }
            Action::GoTo => {
                self.goto = Some(String::new());
                None
            }
            Action::Chart => {
                self.chart.mode = self.chart.mode.next();
                None
            }
            Action::LogScale => {
                self.chart.log = !self.chart.log;
                None
            }
            Action::Zoom => {
                self.chart.zoom = !self.chart.zoom;
                None
            }
            Action::Lens(lens) => {
                self.frames.lens_all(lens);
                None
            }
            Action::Worker(command) => Some(command),
        }
    }

    /// The command posing the goal labelled `label`, if the preset has one.
    fn pose(&mut self, label: &str) -> Option<Command> {
        let goals = &self.view.as_ref()?.goals;
        let goal = goals.labels.iter().position(|l| l == label);
        if goal.is_none() {
            self.tell(Notice::NoSuchGoal(label.to_string()));
        }
        goal.map(|g| Command::PoseGoal(g as u32))
    }

    /// The help's own keys: a page turned, a scroll, or closing it.
    fn on_help_edit(&mut self, edit: Edit) {
        match edit {
            Edit::TurnPage => {
                self.help_page = 1 - self.help_page.min(1);
                self.help_scroll = 0;
            }
            Edit::Scroll(rows) => self.scroll_help(rows),
            Edit::Close => self.help = false,
            _ => {}
        }
    }

    /// Scroll the help by `rows` (the wheel, the keys); the overlay keeps
    /// it within its text when it draws (see `ui::clamp_help`).
    pub fn scroll_help(&mut self, rows: i16) {
        self.help_scroll = self.help_scroll.saturating_add_signed(rows);
    }

    fn on_prompt_edit(&mut self, edit: Edit, key: KeyEvent) -> Option<Command> {
        match self.prompt.as_mut()?.edit(edit, key) {
            Outcome::Open => None,
            Outcome::Cancelled => {
                self.prompt = None;
                None
            }
            Outcome::Load(path) => {
                self.prompt = None;
                Some(Command::Load(path))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

    use super::*;
    use crate::app::bindings::{Key, OVERLAY_KEYS};
    use crate::app::panel::Panel;
    use crate::app::view::AlvisView;
    use crate::sim::model::preset::Preset;
    use crate::sim::model::run::Run;

    fn key(code: KeyCode) -> KeyEvent {
        KeyEvent::new(code, KeyModifiers::NONE)
    }

    /// A key event that `key` matches.
    fn event(key: Key) -> KeyEvent {
        match key {
            Key::Char(c) => KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE),
            Key::Text => KeyEvent::new(KeyCode::Char('7'), KeyModifiers::NONE),
            Key::Code(code) | Key::Plain(code) => KeyEvent::new(code, KeyModifiers::NONE),
            Key::Shifted(code) => KeyEvent::new(code, KeyModifiers::SHIFT),
            Key::Ctrl(c) => KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL),
            Key::Alt(code) => KeyEvent::new(code, KeyModifiers::ALT),
        }
    }

    /// The explorer on a still `paper` run with `overlay` open, part way
    /// through what it shows (a scrolled help, a second row or file picked,
    /// text typed), so that every key of the overlay has something to do.
    fn app_in(overlay: Overlay) -> App {
        let preset = Preset::builtin("paper").unwrap();
        let net = preset.builtin_network().unwrap();
        let mut app = App::new(false);
        app.view = Some(AlvisView::still(&Run::new(preset, net), Vec::new()));
        let panel = |typing: Option<&str>| Panel {
            selected: 1,
            typing: typing.map(str::to_string),
        };
        match overlay {
            Overlay::Help => {
                app.help = true;
                app.help_scroll = 20;
            }
            Overlay::Panel => app.panel = Some(panel(None)),
            Overlay::Typing => app.panel = Some(panel(Some("0.5"))),
            Overlay::GoTo => app.goto = Some("12".into()),
            Overlay::Load => {
                let mut prompt = Prompt::typed("a.ron");
                prompt.files = vec!["new.ron".into(), "mid.ron".into(), "old.ron".into()];
                prompt.pick = 1;
                app.prompt = Some(prompt);
            }
        }
        assert_eq!(app.overlay(), Some(overlay));
        app
    }

    /// What is being edited: the help's page and scroll, the pick, the text.
    fn edited(app: &App) -> (usize, u16, Option<usize>, Option<String>) {
        let pick = app
            .prompt
            .as_ref()
            .map(|p| p.pick)
            .or(app.panel.as_ref().map(|p| p.selected));
        let text = (app.prompt.as_ref().map(|p| p.text.clone()))
            .or(app.goto.clone())
            .or(app.panel.as_ref().and_then(|p| p.typing.clone()));
        (app.help_page, app.help_scroll, pick, text)
    }

    #[test]
    fn every_key_an_overlay_lists_does_what_its_row_says_there() {
        for (overlay, rows) in OVERLAY_KEYS {
            for (key, edit) in rows.iter().flat_map(|r| r.acts) {
                let mut app = app_in(*overlay);
                let before = edited(&app);
                let command = app.on_key(event(*key));
                let after = edited(&app);
                let why = format!("{key:?} in {overlay:?}: {edit:?}, got {command:?}");
                let done = match edit {
                    // A value typed in the panel goes back to the panel.
                    Edit::Close => app.overlay() != Some(*overlay) && command.is_none(),
                    Edit::Enter => app.overlay() != Some(*overlay) && command.is_some(),
                    Edit::Nudge(_) => matches!(command, Some(Command::SetParam(_))),
                    Edit::Restore => command == Some(Command::RestoreParams),
                    Edit::Retype => app.overlay() == Some(Overlay::Typing),
                    Edit::TurnPage => after.0 != before.0,
                    Edit::Scroll(_) => after.1 != before.1,
                    Edit::Pick(_) => after.2 != before.2,
                    Edit::Erase | Edit::Text => after.3.map(|t| t.len()) != before.3.map(|t| t.len()),
                };
                assert!(done, "{why}");
                assert!(!app.quit, "{why}");
            }
        }
    }

    #[test]
    fn an_overlay_passes_on_only_what_its_footer_lists_after_its_own_keys() {
        let space = key(KeyCode::Char(' '));
        let q = key(KeyCode::Char('q'));
        let mut panel = app_in(Overlay::Panel);
        assert_eq!(
            panel.on_key(space),
            Some(Command::TogglePause),
            "the run goes on under the panel"
        );
        let mut help = app_in(Overlay::Help);
        assert_eq!(help.on_key(space), None, "the help covers the run");
        assert_eq!(help.on_key(q), Some(Command::Quit));
        for overlay in [Overlay::Typing, Overlay::GoTo, Overlay::Load] {
            let mut app = app_in(overlay);
            assert_eq!(app.on_key(q), None, "{overlay:?} types q");
            assert_eq!(app.on_key(key(KeyCode::F(5))), None, "{overlay:?} passes nothing");
            assert!(!app.quit);
        }
    }

    #[test]
    fn keys_become_commands() {
        let mut app = App::new(true);
        assert_eq!(app.on_key(key(KeyCode::Char(' '))), Some(Command::TogglePause));
        assert_eq!(app.on_key(key(KeyCode::Right)), Some(Command::Step));
        assert_eq!(app.on_key(key(KeyCode::Left)), Some(Command::StepBack));
        assert_eq!(app.on_key(key(KeyCode::Char('s'))), Some(Command::Save));
        assert!(!app.quit);
        assert_eq!(app.on_key(key(KeyCode::Char('q'))), Some(Command::Quit));
        assert!(app.quit);
    }

    #[test]
    fn help_overlay_swallows_keys_until_closed() {
        let mut app = App::new(true);
        assert_eq!(app.on_key(key(KeyCode::Char('?'))), None);
        assert!(app.help);
        assert_eq!(app.on_key(key(KeyCode::Char(' '))), None);
        assert_eq!(app.on_key(key(KeyCode::Esc)), None);
        assert!(!app.help && !app.quit);
        app.on_key(key(KeyCode::F(1)));
        assert_eq!(app.on_key(key(KeyCode::Char('q'))), Some(Command::Quit));
    }

    #[test]
    fn the_load_prompt_takes_a_path_or_nothing() {
        let mut app = App::new(true);
        assert_eq!(app.on_key(key(KeyCode::Char('l'))), Some(Command::ListSnapshots));
        for c in "a/b.ronx".chars() {
            app.on_key(key(KeyCode::Char(c)));
        }
        app.on_key(key(KeyCode::Backspace));
        assert_eq!(app.prompt.as_ref().map(|p| p.text.as_str()), Some("a/b.ron"));
        assert_eq!(
            app.on_key(key(KeyCode::Enter)),
            Some(Command::Load(Some("a/b.ron".into())))
        );
        app.on_key(key(KeyCode::Char('l')));
        assert_eq!(app.on_key(key(KeyCode::Enter)), Some(Command::Load(None)));
        app.on_key(key(KeyCode::Char('l')));
        assert_eq!(app.on_key(key(KeyCode::Char('q'))), None);
        assert_eq!(app.on_key(key(KeyCode::Esc)), None);
        assert_eq!(app.prompt, None);
        assert!(!app.quit);
    }
}
