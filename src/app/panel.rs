//! The parameter panel and the go-to prompt on the UI side: which row is
//! picked, the value being typed, the iteration being typed, and the keys
//! they take. A key they do not take goes on to the key table, so the run
//! can be paused, stepped and watched with the panel open.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::bindings::{Edit, Overlay};
use super::live_view::ParamView;
use super::protocol::{Command, Notice};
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

impl App {
    /// A paste (with bracketed paste, one event however large): its
    /// printable characters, up to [`PASTE_LIMIT`], typed into the line
    /// being edited, if one is; otherwise nothing, so pasted text never acts
    /// as keys.
    pub fn on_paste(&mut self, text: &str) {
        if matches!(self.overlay(), Some(Overlay::Load | Overlay::GoTo | Overlay::Typing)) {
            for c in text.chars().filter(|c| !c.is_control()).take(PASTE_LIMIT) {
                let _ = self.on_key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
            }
        }
    }

    fn params(&self) -> &[ParamView] {
        self.view.as_ref().and_then(|v| v.alvis()).map_or(&[], |a| &a.params)
    }

    /// A key the panel takes (see `app/bindings/overlays.rs`).
    pub(crate) fn on_panel_edit(&mut self, edit: Edit) -> Option<Command> {
        let rows = self.params().len().max(1);
        let selected = self.panel.as_ref()?.selected;
        match edit {
            Edit::Close => self.panel = None,
            Edit::Pick(step) => {
                let next = (selected + rows).saturating_add_signed(step as isize) % rows;
                self.panel.as_mut()?.selected = next;
            }
            Edit::Nudge(up) => {
                let value = self.params().get(selected)?.value;
                return Some(Command::SetParam(live::row(selected)?.nudged(value, up)));
            }
            Edit::Retype => {
                let value = self.params().get(selected).map(|p| p.value.text());
                self.panel.as_mut()?.typing = value;
            }
            Edit::Restore => return Some(Command::RestoreParams),
            _ => {}
        }
        None
    }

    /// A key for the value being typed in the panel.
    pub(crate) fn on_typing_edit(&mut self, edit: Edit, key: KeyEvent) -> Option<Command> {
        let panel = self.panel.as_mut()?;
        let text = panel.typing.as_mut()?;
        let done = match typed(text, edit, key) {
            Edited::Typing => return None,
            Edited::Dropped => None,
            Edited::Done(value) => Some(value),
        };
        panel.typing = None;
        let name = live::row(panel.selected)?.name;
        done.map(|value| Command::SetParam(format!("{name}={}", value.trim())))
    }

    /// A key for the go-to prompt's line.
    pub(crate) fn on_goto_edit(&mut self, edit: Edit, key: KeyEvent) -> Option<Command> {
        let text = self.goto.as_mut()?;
        let seek = match typed(text, edit, key) {
            Edited::Typing => return None,
            Edited::Dropped => None,
            Edited::Done(text) if text.trim().is_empty() => None,
            Edited::Done(text) => {
                let Some(seek) = target(&text) else {
                    // Left open with the text, to be mended, and said why.
                    self.tell(Notice::NotATarget(text.chars().take(TOLD).collect()));
                    self.goto = Some(text);
                    return None;
                };
                Some(seek)
            }
        };
        self.goto = None;
        seek.map(Command::Seek)
    }
}

/// The most of a refused line the message repeats.
const TOLD: usize = 40;

/// A key for a line being typed: the text as it stands after it.
enum Edited {
    /// Still being typed.
    Typing,
    /// Entered.
    Done(String),
    /// Dropped with Esc or Ctrl-C.
    Dropped,
}

/// What `edit` (from `key`) does to a line being typed.
fn typed(text: &mut String, edit: Edit, key: KeyEvent) -> Edited {
    match (edit, key.code) {
        (Edit::Enter, _) => Edited::Done(std::mem::take(text)),
        (Edit::Close, _) => Edited::Dropped,
        (Edit::Erase, _) => {
            text.pop();
            Edited::Typing
        }
        (Edit::Text, KeyCode::Char(c)) => {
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
        app.prompt = Some(super::super::Prompt::default());
        let chord = KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL);
        assert_eq!(app.on_key(chord), None);
        assert_eq!(app.prompt.as_ref().unwrap().text, "", "Ctrl+U is not text");
    }
}
