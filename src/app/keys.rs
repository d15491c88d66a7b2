//! Key events to actions, after the conventions of MuJoCo's viewer and
//! terminal simulators. The table [`KEYS`] feeds the help overlay, the footer
//! and the README alike.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::worker::Command;

/// What a key asks for: a command for the simulation worker, or something
/// the explorer does itself.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Action {
    /// Forward to the worker.
    Worker(Command),
    /// Open or close the help overlay.
    Help,
    /// Open the load prompt.
    Load,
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
    let command = match key.code {
        KeyCode::Char(' ') => Command::TogglePause,
        KeyCode::Right | KeyCode::Char('.') => Command::Step,
        KeyCode::Left => Command::StepBack,
        KeyCode::Char('g') => Command::RunToGoal,
        KeyCode::Char('+' | '=') => Command::Faster,
        KeyCode::Char('-') => Command::Slower,
        KeyCode::Char('s') => Command::Save,
        KeyCode::Char('r') => Command::Reset,
        KeyCode::Char('p') => Command::TogglePolicy,
        KeyCode::Char('l') => return Some(Action::Load),
        KeyCode::Char('?' | 'h') | KeyCode::F(1) => return Some(Action::Help),
        KeyCode::Char('q') | KeyCode::Esc => return Some(Action::Quit),
        _ => return None,
    };
    Some(Action::Worker(command))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn press(code: KeyCode) -> Option<Action> {
        action(KeyEvent::new(code, KeyModifiers::NONE))
    }

    #[test]
    fn the_documented_keys_map_as_documented() {
        let worker = |c| Some(Action::Worker(c));
        assert_eq!(press(KeyCode::Char(' ')), worker(Command::TogglePause));
        assert_eq!(press(KeyCode::Right), worker(Command::Step));
        assert_eq!(press(KeyCode::Char('.')), worker(Command::Step));
        assert_eq!(press(KeyCode::Left), worker(Command::StepBack));
        assert_eq!(press(KeyCode::Char('g')), worker(Command::RunToGoal));
        assert_eq!(press(KeyCode::Char('+')), worker(Command::Faster));
        assert_eq!(press(KeyCode::Char('=')), worker(Command::Faster));
        assert_eq!(press(KeyCode::Char('-')), worker(Command::Slower));
        assert_eq!(press(KeyCode::Char('s')), worker(Command::Save));
        assert_eq!(press(KeyCode::Char('r')), worker(Command::Reset));
        assert_eq!(press(KeyCode::Char('p')), worker(Command::TogglePolicy));
        assert_eq!(press(KeyCode::Char('l')), Some(Action::Load));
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
