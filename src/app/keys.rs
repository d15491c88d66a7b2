//! Key events to actions, after the conventions of MuJoCo's viewer and
//! terminal simulators. The table [`KEYS`] feeds the help overlay, the footer
//! and the README alike.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// What a key asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Pause or resume.
    TogglePause,
    /// One iteration forward.
    Step,
    /// One iteration back.
    StepBack,
    /// Run until the next goal is achieved, then pause.
    RunToGoal,
    /// Faster.
    Faster,
    /// Slower.
    Slower,
    /// Save a snapshot.
    Save,
    /// Open the load prompt.
    Load,
    /// Reset the run.
    Reset,
    /// Switch policy.
    TogglePolicy,
    /// Open or close the help overlay.
    Help,
    /// Leave.
    Quit,
}

/// The key table: keys as shown, and what they do.
pub const KEYS: &[(&str, &str)] = &[
    ("space", "pause / resume"),
    ("→ or .", "one iteration forward (pauses)"),
    ("←", "one iteration back (pauses)"),
    ("g", "run until the next goal is achieved, then pause"),
    ("+ or =", "faster (1, 10, 100, 1000 /s, max)"),
    ("-", "slower"),
    ("s", "save a snapshot into the snapshot directory"),
    ("l", "load a snapshot (Enter: newest, or type a path)"),
    ("r", "reset the run (same preset and seed)"),
    ("p", "switch policy ALVIS / random"),
    ("? h F1", "this help"),
    ("q Esc ^C", "quit"),
];

/// The action of a key press in the main view.
pub fn action(key: KeyEvent) -> Option<Action> {
    if key.modifiers.contains(KeyModifiers::CONTROL) {
        return matches!(key.code, KeyCode::Char('c')).then_some(Action::Quit);
    }
    Some(match key.code {
        KeyCode::Char(' ') => Action::TogglePause,
        KeyCode::Right | KeyCode::Char('.') => Action::Step,
        KeyCode::Left => Action::StepBack,
        KeyCode::Char('g') => Action::RunToGoal,
        KeyCode::Char('+' | '=') => Action::Faster,
        KeyCode::Char('-') => Action::Slower,
        KeyCode::Char('s') => Action::Save,
        KeyCode::Char('l') => Action::Load,
        KeyCode::Char('r') => Action::Reset,
        KeyCode::Char('p') => Action::TogglePolicy,
        KeyCode::Char('?' | 'h') | KeyCode::F(1) => Action::Help,
        KeyCode::Char('q') | KeyCode::Esc => Action::Quit,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn press(code: KeyCode) -> Option<Action> {
        action(KeyEvent::new(code, KeyModifiers::NONE))
    }

    #[test]
    fn the_documented_keys_map_as_documented() {
        assert_eq!(press(KeyCode::Char(' ')), Some(Action::TogglePause));
        assert_eq!(press(KeyCode::Right), Some(Action::Step));
        assert_eq!(press(KeyCode::Char('.')), Some(Action::Step));
        assert_eq!(press(KeyCode::Left), Some(Action::StepBack));
        assert_eq!(press(KeyCode::Char('g')), Some(Action::RunToGoal));
        assert_eq!(press(KeyCode::Char('+')), Some(Action::Faster));
        assert_eq!(press(KeyCode::Char('=')), Some(Action::Faster));
        assert_eq!(press(KeyCode::Char('-')), Some(Action::Slower));
        assert_eq!(press(KeyCode::Char('s')), Some(Action::Save));
        assert_eq!(press(KeyCode::Char('l')), Some(Action::Load));
        assert_eq!(press(KeyCode::Char('r')), Some(Action::Reset));
        assert_eq!(press(KeyCode::Char('p')), Some(Action::TogglePolicy));
        for k in [KeyCode::Char('?'), KeyCode::Char('h'), KeyCode::F(1)] {
            assert_eq!(press(k), Some(Action::Help));
        }
        assert_eq!(press(KeyCode::Char('q')), Some(Action::Quit));
        assert_eq!(press(KeyCode::Esc), Some(Action::Quit));
        assert_eq!(
            action(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL)),
            Some(Action::Quit)
        );
        assert_eq!(press(KeyCode::Char('x')), None);
    }
}
