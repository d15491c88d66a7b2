//! The keys the overlays and prompts take before the key table, one list of
//! rows per overlay. Their dispatch (the help in `app/state.rs`, the panel
//! and the lines typed in `app/panel.rs`, the load prompt in
//! `app/prompt.rs`), their footers, their titles and the guide's table all
//! come from [`OVERLAY_KEYS`], so a key an overlay lists is a key it takes.

use crossterm::event::{KeyCode, KeyEvent};

use super::{Action, Binding, Key, Overlay};

/// Rows Page Up and Page Down scroll the help.
const HELP_PAGE: i16 = 8;

/// What a key does in an overlay or in a line being typed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edit {
    /// The help's other page.
    TurnPage,
    /// Scroll the help by this many rows (down is positive).
    Scroll(i16),
    /// Move the pick one row down (positive) or up.
    Pick(i8),
    /// Nudge the picked parameter a step up (`true`) or down.
    Nudge(bool),
    /// Type a value for the picked parameter.
    Retype,
    /// Every parameter back to the preset's value.
    Restore,
    /// Enter what was typed or picked.
    Enter,
    /// Close, dropping what was typed.
    Close,
    /// Remove the last character typed.
    Erase,
    /// Type the key's character.
    Text,
}

/// One row of an overlay's keys.
#[derive(Debug)]
pub struct OverlayRow {
    /// The keys as shown, with what they do (in the footer, the title and
    /// the guide).
    pub words: &'static str,
    /// The keys as matched, and what each does.
    pub acts: &'static [(Key, Edit)],
}

const fn row(words: &'static str, acts: &'static [(Key, Edit)]) -> OverlayRow {
    OverlayRow { words, acts }
}

const CLOSE: &[(Key, Edit)] = &[(Key::Code(KeyCode::Esc), Edit::Close), (Key::Ctrl('c'), Edit::Close)];
const ERASE: OverlayRow = row("Backspace erase", &[(Key::Code(KeyCode::Backspace), Edit::Erase)]);

/// Each overlay's keys, in the order its footer lists them.
pub static OVERLAY_KEYS: &[(Overlay, &[OverlayRow])] = &[
    (
        Overlay::Help,
        &[
            row(
                "Tab other page",
                &[
                    (Key::Code(KeyCode::Tab), Edit::TurnPage),
                    (Key::Code(KeyCode::BackTab), Edit::TurnPage),
                ],
            ),
            row(
                "↑↓ PgUp PgDn or wheel scroll",
                &[
                    (Key::Code(KeyCode::Up), Edit::Scroll(-1)),
                    (Key::Code(KeyCode::Down), Edit::Scroll(1)),
                    (Key::Code(KeyCode::PageUp), Edit::Scroll(-HELP_PAGE)),
                    (Key::Code(KeyCode::PageDown), Edit::Scroll(HELP_PAGE)),
                ],
            ),
            row(
                "Esc ? close",
                &[
                    (Key::Code(KeyCode::Esc), Edit::Close),
                    (Key::Char('?'), Edit::Close),
                    (Key::Char('h'), Edit::Close),
                    (Key::Code(KeyCode::F(1)), Edit::Close),
                ],
            ),
        ],
    ),
    (
        Overlay::Panel,
        &[
            row(
                "↑↓ pick",
                &[
                    (Key::Code(KeyCode::Up), Edit::Pick(-1)),
                    (Key::Char('k'), Edit::Pick(-1)),
                    (Key::Code(KeyCode::Down), Edit::Pick(1)),
                    (Key::Char('j'), Edit::Pick(1)),
                ],
            ),
            row(
                "+/- change",
                &[
                    (Key::Char('+'), Edit::Nudge(true)),
                    (Key::Char('='), Edit::Nudge(true)),
                    (Key::Char('-'), Edit::Nudge(false)),
                ],
            ),
            row("Enter type", &[(Key::Code(KeyCode::Enter), Edit::Retype)]),
            row("d preset's", &[(Key::Char('d'), Edit::Restore)]),
            row(
                "Esc/Tab close",
                &[
                    (Key::Code(KeyCode::Esc), Edit::Close),
                    (Key::Code(KeyCode::Tab), Edit::Close),
                ],
            ),
        ],
    ),
    (
        Overlay::Typing,
        &[
            row("type a value", &[(Key::Text, Edit::Text)]),
            row("Enter set", &[(Key::Code(KeyCode::Enter), Edit::Enter)]),
            row("Esc drop", CLOSE),
            ERASE,
        ],
    ),
    (
        Overlay::GoTo,
        &[
            row("type an iteration (1234) or a goal (g12)", &[(Key::Text, Edit::Text)]),
            row("Enter go", &[(Key::Code(KeyCode::Enter), Edit::Enter)]),
            row("Esc drop", CLOSE),
            ERASE,
        ],
    ),
    (
        Overlay::Load,
        &[
            row("type a path", &[(Key::Text, Edit::Text)]),
            row(
                "↑↓ pick a file",
                &[
                    (Key::Code(KeyCode::Up), Edit::Pick(-1)),
                    (Key::Code(KeyCode::Down), Edit::Pick(1)),
                ],
            ),
            row("Enter load", &[(Key::Code(KeyCode::Enter), Edit::Enter)]),
            row("Esc cancel", CLOSE),
            ERASE,
        ],
    ),
];

/// The rows of `overlay`.
fn overlay_rows(overlay: Overlay) -> &'static [OverlayRow] {
    OVERLAY_KEYS
        .iter()
        .find(|(o, _)| *o == overlay)
        .map_or(&[], |(_, rows)| *rows)
}

/// What `key` does in `overlay`, if the overlay takes it.
pub fn edit_for(overlay: Overlay, key: &KeyEvent) -> Option<Edit> {
    overlay_rows(overlay)
        .iter()
        .flat_map(|r| r.acts)
        .find(|(k, _)| k.matches(key))
        .map(|(_, edit)| *edit)
}

/// Whether a key-table action still acts while `overlay` has the keys and
/// does not take the key itself: the help covers the screen, so only
/// quitting and suspending reach through it; the panel passes the rest, so
/// the run can be paused and stepped with it open; a line being typed
/// takes every key.
pub fn passes(overlay: Overlay, action: &Action) -> bool {
    match overlay {
        Overlay::Help => matches!(action, Action::Quit | Action::Suspend),
        Overlay::Panel => true,
        Overlay::Typing | Overlay::GoTo | Overlay::Load => false,
    }
}

/// Whether every key of the key-table row `binding` still acts under
/// `overlay` (the footer lists it after the overlay's own keys).
pub(super) fn passes_row(overlay: Overlay, binding: &Binding) -> bool {
    let taken = |key: &Key| overlay_rows(overlay).iter().flat_map(|r| r.acts).any(|(k, _)| k == key);
    binding
        .acts
        .iter()
        .all(|(key, action)| passes(overlay, action) && !taken(key))
}

/// The overlay's own keys in one line, as its footer and title show them.
pub fn own_keys(overlay: Overlay) -> String {
    let words: Vec<&str> = overlay_rows(overlay).iter().map(|r| r.words).collect();
    words.join(" · ")
}
