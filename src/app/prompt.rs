//! The load prompt: type a path, or pick one of the snapshot directory's
//! files, newest first, with the arrow keys.

use std::path::PathBuf;

use crossterm::event::{KeyCode, KeyEvent};

use super::bindings::{Edit, Overlay, edit_for};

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

    /// Take a key, as the load prompt's rows say (`app/bindings/overlays.rs`).
    pub fn key(&mut self, key: KeyEvent) -> Outcome {
        edit_for(Overlay::Load, &key).map_or(Outcome::Open, |edit| self.edit(edit, key))
    }

    /// What one of the prompt's keys does.
    pub(crate) fn edit(&mut self, edit: Edit, key: KeyEvent) -> Outcome {
        match (edit, key.code) {
            (Edit::Close, _) => return Outcome::Cancelled,
            (Edit::Enter, _) => return Outcome::Load(self.chosen()),
            (Edit::Pick(step), _) => {
                let last = self.files.len().saturating_sub(1);
                self.pick = self.pick.saturating_add_signed(step as isize).min(last);
            }
            (Edit::Erase, _) => {
                self.text.pop();
            }
            (Edit::Text, KeyCode::Char(c)) => self.text.push(c),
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
    use crossterm::event::KeyModifiers;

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
