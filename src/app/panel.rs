//! The parameter panel and the go-to prompt on the UI side: which row is
//! picked, the value being typed, the iteration being typed, and the keys
//! they take. A key they do not take goes on to the key table, so the run
//! can be paused, stepped and watched with the panel open.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::live_view::ParamView;
use super::prompt::is_chord;
use super::protocol::{Command, Notice, Screen};
use super::state::App;
use super::timeline::Seek;
use crate::sim::model::run::live;

/// The most characters a paste types into a line.
pub const PASTE_LIMIT: usize = 4096;

/// The panel's state while it is open.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Panel {
    /// The picked row.
    pub selected: usize,
    /// The value being typed for it, after Enter.
    pub typing: Option<String>,
}

/// What a key did to the panel or the prompt.
pub(crate) enum Taken {
    /// Taken, with this for the worker.
    Command(Option<Command>),
    /// Not theirs: on to the key table.
    Pass,
}

impl App {
    /// A key for the go-to prompt or the panel, when one is open (they
    /// belong to the ALVIS screen and close when it is not on show).
    /// A paste (with bracketed paste, one event however large): its
    /// printable characters, up to [`PASTE_LIMIT`], typed into the line
    /// being edited, if one is; otherwise nothing, so pasted text never acts
    /// as keys.
    pub fn on_paste(&mut self, text: &str) {
        let typing =
            self.prompt.is_some() || self.goto.is_some() || self.panel.as_ref().is_some_and(|p| p.typing.is_some());
        if typing {
            for c in text.chars().filter(|c| !c.is_control()).take(PASTE_LIMIT) {
                let _ = self.on_key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
            }
        }
    }

    pub(crate) fn on_live_key(&mut self, key: KeyEvent) -> Taken {
        if self.screen() != Screen::Alvis {
            self.panel = None;
            self.goto = None;
            Taken::Pass
        } else if self.goto.is_some() {
            self.on_goto_key(key)
        } else if self.panel.is_some() {
            self.on_panel_key(key)
        } else {
            Taken::Pass
        }
    }

    fn params(&self) -> &[ParamView] {
        self.view.as_ref().and_then(|v| v.alvis()).map_or(&[], |a| &a.params)
    }

    fn on_panel_key(&mut self, key: KeyEvent) -> Taken {
        let rows = self.params().len();
        let Some(panel) = self.panel.as_mut() else {
            return Taken::Pass;
        };
        if let Some(text) = panel.typing.as_mut() {
            let done = match edit(text, key) {
                Edited::Typing => return Taken::Command(None),
                Edited::Dropped => None,
                Edited::Done(value) => Some(value),
            };
            panel.typing = None;
            let Some(live) = live::row(panel.selected) else {
                return Taken::Command(None);
            };
            let name = live.name;
            return Taken::Command(done.map(|value| Command::SetParam(format!("{name}={}", value.trim()))));
        }
        let command = match key.code {
            KeyCode::Esc | KeyCode::Tab => {
                self.panel = None;
                None
            }
            KeyCode::Up | KeyCode::Char('k') => {
                panel.selected = (panel.selected + rows.max(1) - 1) % rows.max(1);
                None
            }
            KeyCode::Down | KeyCode::Char('j') => {
                panel.selected = (panel.selected + 1) % rows.max(1);
                None
            }
            KeyCode::Char(c @ ('+' | '=' | '-')) => {
                let selected = panel.selected;
                let value = self.params().get(selected).map(|p| p.value);
                let live = live::row(selected);
                value
                    .zip(live)
                    .map(|(v, live)| Command::SetParam(live.nudged(v, c != '-')))
            }
            KeyCode::Enter => {
                let selected = panel.selected;
                let value = self.params().get(selected).map(|p| p.value.text());
                if let Some(panel) = self.panel.as_mut() {
                    panel.typing = value;
                }
                None
            }
            KeyCode::Char('d') => Some(Command::RestoreParams),
            _ => return Taken::Pass,
        };
        Taken::Command(command)
    }

    fn on_goto_key(&mut self, key: KeyEvent) -> Taken {
        let Some(text) = self.goto.as_mut() else {
            return Taken::Pass;
        };
        let done = match edit(text, key) {
            Edited::Typing => return Taken::Command(None),
            Edited::Dropped => None,
            Edited::Done(text) if text.trim().is_empty() => None,
            Edited::Done(text) => {
                let Some(seek) = target(&text) else {
                    // Left open with the text, to be mended, and said why.
                    self.tell(Notice::NotATarget(text.chars().take(TOLD).collect()));
                    self.goto = Some(text);
                    return Taken::Command(None);
                };
                Some(seek)
            }
        };
        self.goto = None;
        Taken::Command(done.map(Command::Seek))
    }
}

/// The most of a refused line the message repeats.
const TOLD: usize = 40;

/// Where a line being typed is.
enum Edited {
    /// Still being typed.
    Typing,
    /// Entered.
    Done(String),
    /// Dropped with Esc or Ctrl-C.
    Dropped,
}

/// A key for a line being typed.
fn edit(text: &mut String, key: KeyEvent) -> Edited {
    match key.code {
        KeyCode::Enter => Edited::Done(std::mem::take(text)),
        KeyCode::Esc => Edited::Dropped,
        KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => Edited::Dropped,
        KeyCode::Backspace => {
            text.pop();
            Edited::Typing
        }
        KeyCode::Char(c) if !is_chord(key) => {
            text.push(c);
            Edited::Typing
        }
        _ => Edited::Typing,
    }
}

/// `1234` is an iteration, `g12` the end of the twelfth goal; thousands
/// may be grouped (`1,234` or `1_234`).
fn target(text: &str) -> Option<Seek> {
    let text = text.trim();
    let (goal, number) = match text.strip_prefix(['g', 'G']) {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let digits: String = number.chars().filter(|c| !matches!(c, ',' | '_' | ' ')).collect();
    let n: u64 = digits.parse().ok()?;
    Some(if goal {
        Seek::Goal(n as usize)
    } else {
        Seek::Iteration(n)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unreadable_target_keeps_the_prompt_open_and_says_why() {
        let mut app = App::new(false);
        app.goto = Some("twelve".into());
        let enter = KeyEvent::new(KeyCode::Enter, KeyModifiers::NONE);
        assert_eq!(app.on_key(enter), None);
        assert_eq!(app.goto.as_deref(), Some("twelve"), "left open to be mended");
        assert_eq!(app.notice(), Some(&Notice::NotATarget("twelve".into())));
        app.goto = Some("g12".into());
        assert_eq!(app.on_key(enter), Some(Command::Seek(Seek::Goal(12))));
        assert_eq!(app.goto, None);
    }

    #[test]
    fn iterations_and_goals_are_typed_as_numbers() {
        assert_eq!(target("1,234"), Some(Seek::Iteration(1234)));
        assert_eq!(target(" g12 "), Some(Seek::Goal(12)));
        assert_eq!(target("twelve"), None);
    }

    #[test]
    fn a_paste_types_into_a_prompt_and_never_acts_as_keys() {
        let mut app = App::new(false);
        app.on_paste("q\u{1b}[2J");
        assert!(
            !app.quit && app.prompt.is_none(),
            "a paste outside a prompt does nothing"
        );
        app.prompt = Some(super::super::Prompt::default());
        app.on_paste(&"a/b.ron\n".repeat(1000));
        let typed = &app.prompt.as_ref().unwrap().text;
        assert_eq!(typed.len(), PASTE_LIMIT);
        assert!(typed.starts_with("a/b.rona/b.ron") && !typed.contains('\n'));
        let mut text = String::new();
        let chord = KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL);
        assert!(matches!(edit(&mut text, chord), Edited::Typing));
        assert_eq!(text, "", "Ctrl+U is not text");
    }
}
