//! What the explorer shows and in which mode: the latest view from the worker,
//! the help overlay, the load prompt and the status message. Key presses turn
//! into worker commands here, testable without a terminal.

use std::path::PathBuf;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::keys::{Action, action};
use super::view::View;
use super::worker::{Command, Tone, Update};

/// The explorer's state.
#[derive(Clone, Debug, PartialEq)]
// Each flag is an independent piece of what the screen shows.
#[allow(clippy::struct_excessive_bools)]
pub struct App {
    /// The newest view of the run.
    pub view: Option<View>,
    /// Side by side: the newest view of the second run (the random baseline
    /// on the same goals).
    pub partner: Option<View>,
    /// Whether two runs are shown side by side.
    pub side_by_side: bool,
    /// Help overlay open.
    pub help: bool,
    /// The load prompt's text, while it is open.
    pub prompt: Option<String>,
    /// The latest status message.
    pub message: Option<(String, Tone)>,
    /// The user asked to leave.
    pub quit: bool,
    /// Colours on (off under `NO_COLOR`).
    pub color: bool,
    /// While the mouse drags an end of the target arrow: the tail or not.
    pub dragging: Option<bool>,
}

/// What the mouse did, in reaching mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pointer {
    /// The left button went down.
    Press,
    /// The mouse moved with the left button down.
    Drag,
    /// The left button came up.
    Release,
}

impl App {
    /// An explorer with no view yet.
    pub fn new(color: bool) -> Self {
        Self {
            view: None,
            partner: None,
            side_by_side: false,
            help: false,
            prompt: None,
            message: None,
            quit: false,
            color,
            dragging: None,
        }
    }

    /// A mouse event over the screen, with the point of the plane under it
    /// when it is inside the arm pane. In reaching mode a press picks the
    /// nearer end of the target arrow and puts it there; a drag moves it.
    pub fn on_pointer(&mut self, pointer: Pointer, at: Option<(f64, f64)>) -> Option<Command> {
        let reach = self.view.as_ref()?.reach.as_ref()?;
        match (pointer, at) {
            (Pointer::Press, Some(p)) => {
                let dist = |q: (f64, f64)| (q.0 - p.0).hypot(q.1 - p.1);
                let tail = dist(reach.tail) < dist(reach.head);
                self.dragging = Some(tail);
                Some(Command::PlaceArrow { tail, at: p })
            }
            (Pointer::Drag, Some(p)) => self.dragging.map(|tail| Command::PlaceArrow { tail, at: p }),
            (Pointer::Release, _) => {
                self.dragging = None;
                None
            }
            (_, None) => None,
        }
    }

    /// Take in what the second worker sent (side by side).
    pub fn apply_partner(&mut self, update: Update) {
        match update {
            Update::View(view) => self.partner = Some(*view),
            Update::Message(text, tone) => self.message = Some((format!("random: {text}"), tone)),
        }
    }

    /// Take in what the worker sent.
    pub fn apply(&mut self, update: Update) {
        match update {
            Update::View(view) => self.view = Some(*view),
            Update::Message(text, tone) => self.message = Some((text, tone)),
        }
    }

    /// A key press; returns the command for the worker, if any.
    pub fn on_key(&mut self, key: KeyEvent) -> Option<Command> {
        if self.prompt.is_some() {
            return self.on_prompt_key(key);
        }
        let reaching = self.view.as_ref().is_some_and(|v| v.reach.is_some());
        let act = action(key, reaching)?;
        match act {
            Action::Help => {
                self.help = !self.help;
                None
            }
            Action::Quit if self.help && key.code == KeyCode::Esc => {
                self.help = false;
                None
            }
            Action::Quit => {
                self.quit = true;
                Some(Command::Quit)
            }
            // The overlay covers the screen: other keys wait until it closes.
            _ if self.help => None,
            // Side by side the two runs must differ in their policy alone.
            Action::Load | Action::Worker(Command::Load(_) | Command::TogglePolicy | Command::ToggleMode)
                if self.side_by_side =>
            {
                self.message = Some(("not while two runs are side by side".into(), Tone::Info));
                None
            }
            Action::Load => {
                self.prompt = Some(String::new());
                None
            }
            Action::Worker(command) => Some(command),
        }
    }

    fn on_prompt_key(&mut self, key: KeyEvent) -> Option<Command> {
        let text = self.prompt.as_mut()?;
        match key.code {
            KeyCode::Esc => {
                self.prompt = None;
                None
            }
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => {
                self.prompt = None;
                None
            }
            KeyCode::Enter => {
                let path = text.trim().to_string();
                self.prompt = None;
                Some(Command::Load((!path.is_empty()).then(|| PathBuf::from(path))))
            }
            KeyCode::Backspace => {
                text.pop();
                None
            }
            KeyCode::Char(c) => {
                text.push(c);
                None
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(code: KeyCode) -> KeyEvent {
        KeyEvent::new(code, KeyModifiers::NONE)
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
        assert_eq!(app.on_key(key(KeyCode::Char('l'))), None);
        for c in "a/b.ronx".chars() {
            app.on_key(key(KeyCode::Char(c)));
        }
        app.on_key(key(KeyCode::Backspace));
        assert_eq!(app.prompt.as_deref(), Some("a/b.ron"));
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

    #[test]
    fn messages_and_views_are_kept() {
        let mut app = App::new(true);
        app.apply(Update::Message("saved x".into(), Tone::Info));
        assert_eq!(app.message, Some(("saved x".into(), Tone::Info)));
    }
}
