//! The load prompt: type a path, or pick one of the snapshot directory's
//! files, newest first, with the arrow keys.

use std::path::PathBuf;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// Ctrl or Alt with a letter: a command chord, never text to insert.
pub(crate) fn is_chord(key: KeyEvent) -> bool {
    key.modifiers.intersects(KeyModifiers::CONTROL | KeyModifiers::ALT)
}

/// The prompt's state while it is open.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Prompt {
    /// What was typed.
    pub text: String,
    /// The snapshot directory's files, newest first, as the worker listed
    /// them.
    pub files: Vec<PathBuf>,
    /// Which file is picked.
    pub pick: usize,
}

/// What a key did to the prompt.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Still open.
    Open,
    /// Closed without loading.
    Cancelled,
    /// Load this (the newest snapshot when nothing was typed or listed).
    Load(Option<PathBuf>),
}

impl Prompt {
    /// A prompt with `text` already typed.
    pub fn typed(text: &str) -> Self {
        Self {
            text: text.to_string(),
            ..Self::default()
        }
    }

    /// Take a key.
    pub fn key(&mut self, key: KeyEvent) -> Outcome {
        match key.code {
            KeyCode::Esc => return Outcome::Cancelled,
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => return Outcome::Cancelled,
            KeyCode::Enter => return Outcome::Load(self.chosen()),
            KeyCode::Up => self.pick = self.pick.saturating_sub(1),
            KeyCode::Down => self.pick = (self.pick + 1).min(self.files.len().saturating_sub(1)),
            KeyCode::Backspace => {
                self.text.pop();
            }
            KeyCode::Char(c) if !is_chord(key) => self.text.push(c),
            _ => {}
        }
        Outcome::Open
    }

    /// A typed path wins over the picked file.
    fn chosen(&self) -> Option<PathBuf> {
        let typed = self.text.trim();
        if typed.is_empty() {
            self.files.get(self.pick).cloned()
        } else {
            Some(PathBuf::from(typed))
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
    fn a_typed_path_wins_over_the_picked_file() {
        let mut p = Prompt {
            files: vec!["new.ron".into(), "old.ron".into()],
            ..Prompt::default()
        };
        p.key(key(KeyCode::Down));
        p.key(key(KeyCode::Down));
        assert_eq!(
            p.clone().key(key(KeyCode::Enter)),
            Outcome::Load(Some("old.ron".into()))
        );
        for c in "x.ron".chars() {
            p.key(key(KeyCode::Char(c)));
        }
        assert_eq!(p.key(key(KeyCode::Enter)), Outcome::Load(Some("x.ron".into())));
        assert_eq!(Prompt::default().key(key(KeyCode::Enter)), Outcome::Load(None));
        assert_eq!(Prompt::default().key(key(KeyCode::Esc)), Outcome::Cancelled);
        let mut p = Prompt::default();
        p.key(KeyEvent::new(KeyCode::Char('w'), KeyModifiers::CONTROL));
        p.key(KeyEvent::new(KeyCode::Char('x'), KeyModifiers::ALT));
        assert_eq!(p.text, "", "a chord is not text");
    }
}
