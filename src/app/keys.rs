//! Key events to actions, after the conventions of MuJoCo's viewer and
//! terminal simulators. The table [`KEYS`] feeds the help overlay, the footer
//! and the README alike.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::worker::Command;

/// What a key asks for: a command for the simulation worker, or something
/// the explorer does itself.
#[derive(Clone, Debug, PartialEq)]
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
    ("m", "reaching through the network (Figures 2, 3)"),
    ("? h F1", "this help"),
    ("q Esc ^C", "quit"),
];

/// The keys of reaching mode, where the arrows move the target.
pub const REACH_KEYS: &[(&str, &str)] = &[
    ("← ↑ ↓ →", "move the arrow's head (the tip's target)"),
    ("shift+arrows", "move the arrow's tail (b's target)"),
    ("e", "errors on the arrow / on every joint"),
    ("b", "logarithmic strobe on / off"),
    ("space", "pause / resume"),
    (".", "one iteration (pauses)"),
    ("g", "run until close enough, then pause"),
    ("+ or =, -", "faster, slower"),
    ("r", "restart from the preset's start and target"),
    ("m", "back to ALVIS"),
    ("? h F1", "this help"),
    ("q Esc ^C", "quit"),
];

/// The action of a key press; `reaching` selects reaching mode's keys.
pub fn action(key: KeyEvent, reaching: bool) -> Option<Action> {
    if key.modifiers.contains(KeyModifiers::CONTROL) {
        return matches!(key.code, KeyCode::Char('c')).then_some(Action::Quit);
    }
    if reaching && let Some(command) = reach_command(key) {
        return Some(Action::Worker(command));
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
        KeyCode::Char('m') => Command::ToggleMode,
        KeyCode::Char('l') => return Some(Action::Load),
        KeyCode::Char('?' | 'h') | KeyCode::F(1) => return Some(Action::Help),
        KeyCode::Char('q') | KeyCode::Esc => return Some(Action::Quit),
        _ => return None,
    };
    Some(Action::Worker(command))
}

/// Reaching mode's own keys: the arrows move the target arrow.
fn reach_command(key: KeyEvent) -> Option<Command> {
    let tail = key.modifiers.contains(KeyModifiers::SHIFT);
    let (dx, dy) = match key.code {
        KeyCode::Left => (-1, 0),
        KeyCode::Right => (1, 0),
        KeyCode::Up => (0, 1),
        KeyCode::Down => (0, -1),
        KeyCode::Char('e') => return Some(Command::ToggleErrors),
        KeyCode::Char('b') => return Some(Command::ToggleStrobe),
        _ => return None,
    };
    Some(Command::MoveArrow { tail, dx, dy })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn press(code: KeyCode) -> Option<Action> {
        action(KeyEvent::new(code, KeyModifiers::NONE), false)
    }

    fn reach(code: KeyCode, modifiers: KeyModifiers) -> Option<Action> {
        action(KeyEvent::new(code, modifiers), true)
    }

    #[test]
    fn in_reaching_mode_the_arrows_move_the_target() {
        let none = KeyModifiers::NONE;
        let moved = |tail, dx, dy| Some(Action::Worker(Command::MoveArrow { tail, dx, dy }));
        assert_eq!(reach(KeyCode::Left, none), moved(false, -1, 0));
        assert_eq!(reach(KeyCode::Up, none), moved(false, 0, 1));
        assert_eq!(reach(KeyCode::Right, KeyModifiers::SHIFT), moved(true, 1, 0));
        assert_eq!(reach(KeyCode::Down, KeyModifiers::SHIFT), moved(true, 0, -1));
        assert_eq!(
            reach(KeyCode::Char('e'), none),
            Some(Action::Worker(Command::ToggleErrors))
        );
        assert_eq!(
            reach(KeyCode::Char('b'), none),
            Some(Action::Worker(Command::ToggleStrobe))
        );
        // The other keys keep their meaning.
        assert_eq!(reach(KeyCode::Char('.'), none), Some(Action::Worker(Command::Step)));
        assert_eq!(
            reach(KeyCode::Char('m'), none),
            Some(Action::Worker(Command::ToggleMode))
        );
        assert_eq!(reach(KeyCode::Char('q'), none), Some(Action::Quit));
        // Outside reaching mode the arrows step.
        assert_eq!(press(KeyCode::Left), Some(Action::Worker(Command::StepBack)));
        assert_eq!(press(KeyCode::Char('e')), None);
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
            action(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL), false),
            Some(Action::Quit)
        );
        assert_eq!(press(KeyCode::Char('x')), None);
    }
}
