//! The one key table, after the conventions of MuJoCo's viewer and terminal
//! simulators. Each row is a binding: the screens it acts on, its keys as
//! shown and as matched, what it does, and its words for the help overlay,
//! the footer and the guide. The key dispatch, the help, the footer,
//! `--help` and the key tables of docs/explorer.md all come from [`BINDINGS`].

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

mod overlays;
mod table;

#[cfg(test)]
pub use overlays::OVERLAY_KEYS;
pub use overlays::{Edit, edit_for, own_keys, passes};
pub use table::BINDINGS;

use super::framing::Lens;
use super::protocol::{Command, Screen};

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
    /// Pose the goal whose key bears this label.
    Pose(char),
    /// Open the live parameter panel.
    Panel,
    /// Open the go-to prompt (an iteration or a goal).
    GoTo,
    /// The next view of the time per goal.
    Chart,
    /// Linear or log scale for the time per goal.
    LogScale,
    /// The time per goal over the panes, or back.
    Zoom,
    /// Zoom the panes that show the plane, or fit them again.
    Lens(Lens),
    /// Close the help or the zoomed chart.
    Close,
    /// Stop to the shell, as `^Z` does outside raw mode (`fg` brings it back).
    Suspend,
    /// Leave.
    Quit,
}

/// A key as matched. Letters match whatever Shift says (terminals send `?`
/// with or without it); Control matches only in [`Key::Ctrl`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A character.
    Char(char),
    /// A named key, with or without Shift.
    Code(KeyCode),
    /// A named key without Shift.
    Plain(KeyCode),
    /// A named key with Shift.
    Shifted(KeyCode),
    /// Control and a letter.
    Ctrl(char),
    /// Alt and a named key.
    Alt(KeyCode),
    /// Any character without Control or Alt: text, in a line being typed.
    Text,
}

impl Key {
    fn matches(self, key: &KeyEvent) -> bool {
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        let shift = key.modifiers.contains(KeyModifiers::SHIFT);
        let alt = key.modifiers.contains(KeyModifiers::ALT);
        match self {
            Key::Ctrl(c) => ctrl && key.code == KeyCode::Char(c),
            Key::Alt(code) => alt && !ctrl && key.code == code,
            _ if ctrl || alt => false,
            Key::Char(c) => key.code == KeyCode::Char(c),
            Key::Text => matches!(key.code, KeyCode::Char(_)),
            Key::Code(code) => key.code == code,
            Key::Plain(code) => key.code == code && !shift,
            Key::Shifted(code) => key.code == code && shift,
        }
    }
}

/// One row of the key table.
#[derive(Debug)]
pub struct Binding {
    /// The screens where the keys act (and are listed).
    pub screens: &'static [Screen],
    /// The keys as the help shows them.
    pub keys: &'static str,
    /// What they do, as the help says it.
    pub help: &'static str,
    /// Its entry in the footer on a wide screen.
    pub footer: Option<&'static str>,
    /// Its entry in the footer on a narrow screen.
    pub short: Option<&'static str>,
    /// The keys as matched, and what each does.
    pub acts: &'static [(Key, Action)],
}

/// What a key press means on a screen.
#[derive(Clone, Debug, PartialEq)]
pub enum Lookup {
    /// This.
    Acts(Action),
    /// Nothing here, but the key acts on another screen.
    Elsewhere,
    /// Nothing anywhere.
    Unbound,
}

/// The rows of `screen`, in order.
pub fn rows(screen: Screen) -> impl Iterator<Item = &'static Binding> {
    BINDINGS.iter().filter(move |b| b.screens.contains(&screen))
}

/// What `key` does on `screen`.
pub fn lookup(key: &KeyEvent, screen: Screen) -> Lookup {
    let action_in = |b: &'static Binding| b.acts.iter().find(|(k, _)| k.matches(key)).map(|(_, a)| a);
    if let Some(action) = rows(screen).find_map(action_in) {
        return Lookup::Acts(action.clone());
    }
    if BINDINGS.iter().any(|b| action_in(b).is_some()) {
        Lookup::Elsewhere
    } else {
        Lookup::Unbound
    }
}

/// What takes the keys before the screen's table: an overlay or a prompt.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overlay {
    /// The help.
    Help,
    /// The live parameter panel.
    Panel,
    /// A value being typed in the panel.
    Typing,
    /// The go-to prompt.
    GoTo,
    /// The load prompt.
    Load,
}

/// The footer in `width` columns where `overlay` (if any) takes the keys
/// on `screen`: the overlay's own keys, then the screen's that still act
/// there.
pub fn footer_in(screen: Screen, overlay: Option<Overlay>, width: u16) -> String {
    let Some(overlay) = overlay else {
        return footer(screen, width);
    };
    let mut text = format!(" {}", own_keys(overlay));
    let passed: Vec<&str> = rows(screen)
        .filter(|b| overlays::passes_row(overlay, b))
        .filter_map(|b| b.short)
        .collect();
    if !passed.is_empty() {
        text.push_str(" │ ");
        text.push_str(&passed.join(" "));
    }
    text.chars().take(width as usize).collect()
}

/// The footer of `screen` in `width` columns: the long form when it fits,
/// else the short one, dropping entries before the last two (help, quit)
/// until it fits.
pub fn footer(screen: Screen, width: u16) -> String {
    let join = |entries: &[&str], sep: &str| format!(" {}", entries.join(sep));
    let long: Vec<&str> = rows(screen).filter_map(|b| b.footer).collect();
    if join(&long, " · ").chars().count() <= width as usize {
        return join(&long, " · ");
    }
    let mut short: Vec<&str> = rows(screen).filter_map(|b| b.short).collect();
    while join(&short, " ").chars().count() > width as usize && short.len() > 2 {
        short.remove(short.len() - 3);
    }
    join(&short, " ")
}

/// The keys of `screen` as a Markdown table, as docs/explorer.md shows them.
#[cfg(test)]
fn markdown(screen: Screen) -> String {
    use std::fmt::Write;
    let mut out = String::from("| key | action |\n|---|---|\n");
    for b in rows(screen) {
        let _ = writeln!(out, "| `{}` | {} |", b.keys, b.help);
    }
    out
}

/// The overlays' own keys as a Markdown table, as docs/explorer.md shows
/// them.
#[cfg(test)]
fn overlay_markdown() -> String {
    use std::fmt::Write;
    let mut out = String::from("| open | keys |\n|---|---|\n");
    for (overlay, _) in OVERLAY_KEYS {
        let name = match overlay {
            Overlay::Help => "the help (`?`)",
            Overlay::Panel => "the parameter panel (`Tab`)",
            Overlay::Typing => "a value being typed in the panel (`Enter`)",
            Overlay::GoTo => "the go-to prompt (`t`)",
            Overlay::Load => "the load prompt (`l`)",
        };
        let _ = writeln!(out, "| {name} | {} |", own_keys(*overlay));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::table::{arrow, worker};
    use super::*;
    use crate::app::protocol::ArrowEnd;

    fn act(code: KeyCode, modifiers: KeyModifiers, screen: Screen) -> Lookup {
        lookup(&KeyEvent::new(code, modifiers), screen)
    }

    #[test]
    fn every_key_acts_once_per_screen() {
        for screen in [Screen::Alvis, Screen::Reach, Screen::Compare] {
            let mut seen: Vec<Key> = Vec::new();
            for (key, _) in rows(screen).flat_map(|b| b.acts) {
                assert!(!seen.contains(key), "{key:?} twice on {screen:?}");
                seen.push(*key);
            }
        }
    }

    #[test]
    fn every_key_acts_once_per_overlay() {
        for (overlay, rows) in OVERLAY_KEYS {
            let mut seen: Vec<Key> = Vec::new();
            for (key, _) in rows.iter().flat_map(|r| r.acts) {
                assert!(!seen.contains(key), "{key:?} twice in {overlay:?}");
                seen.push(*key);
            }
        }
    }

    #[test]
    fn arrows_step_in_the_run_and_move_the_target_when_reaching() {
        let none = KeyModifiers::NONE;
        let shift = KeyModifiers::SHIFT;
        assert_eq!(
            act(KeyCode::Left, none, Screen::Alvis),
            Lookup::Acts(worker(Command::StepBack))
        );
        assert_eq!(
            act(KeyCode::Left, shift, Screen::Alvis),
            Lookup::Acts(worker(Command::StepBack))
        );
        assert_eq!(
            act(KeyCode::Left, none, Screen::Reach),
            Lookup::Acts(arrow(ArrowEnd::Head, -1, 0))
        );
        assert_eq!(
            act(KeyCode::Down, shift, Screen::Reach),
            Lookup::Acts(arrow(ArrowEnd::Tail, 0, -1))
        );
        assert_eq!(
            act(KeyCode::Up, KeyModifiers::ALT, Screen::Reach),
            Lookup::Acts(arrow(ArrowEnd::Both, 0, 1))
        );
        assert_eq!(
            act(KeyCode::Char('?'), shift, Screen::Reach),
            Lookup::Acts(Action::Help)
        );
        assert_eq!(
            act(KeyCode::Char('c'), KeyModifiers::CONTROL, Screen::Compare),
            Lookup::Acts(Action::Quit)
        );
        assert_eq!(
            act(KeyCode::Char('s'), KeyModifiers::CONTROL, Screen::Alvis),
            Lookup::Unbound
        );
    }

    #[test]
    fn keys_of_another_screen_are_told_apart_from_unbound_ones() {
        assert_eq!(
            act(KeyCode::Char('e'), KeyModifiers::NONE, Screen::Alvis),
            Lookup::Elsewhere
        );
        assert_eq!(
            act(KeyCode::Char('p'), KeyModifiers::NONE, Screen::Compare),
            Lookup::Elsewhere
        );
        assert_eq!(
            act(KeyCode::Char('x'), KeyModifiers::NONE, Screen::Alvis),
            Lookup::Unbound
        );
    }

    #[test]
    fn footers_come_from_the_table() {
        assert_eq!(
            footer(Screen::Alvis, 80),
            " ␣:pause →←:step g:goal +-:speed s:save l:load r:reset c:chart ?:help q:quit"
        );
        assert_eq!(
            footer(Screen::Reach, 120),
            " arrows: head · shift+arrows: tail · e errors · b strobe · space pause · . step · r restart · m ALVIS · ? help · q quit"
        );
        assert_eq!(
            footer(Screen::Compare, 120),
            " space pause · → step · ← back · g to goal · +/- speed · s save both · r reset · 0-9*# pose · c chart · ? help · q quit"
        );
        assert!(
            footer(Screen::Alvis, 200).contains("0-9*# pose · c chart · p policy · Tab params · t go to · m reaching")
        );
        let panel = footer_in(Screen::Alvis, Some(Overlay::Panel), 120);
        assert!(
            panel.starts_with(" ↑↓ pick · +/- change") && panel.contains("␣:pause"),
            "{panel}"
        );
        assert!(
            !panel.contains("speed"),
            "in the panel + and - change the value: {panel}"
        );
        assert!(footer_in(Screen::Alvis, Some(Overlay::Help), 120).contains("wheel scroll"));
    }

    #[test]
    fn the_guide_key_tables_are_the_table() {
        let readme = include_str!("../../../docs/explorer.md");
        for (table, name) in [
            (markdown(Screen::Alvis), "alvis"),
            (markdown(Screen::Reach), "reach"),
            (markdown(Screen::Compare), "compare"),
            (overlay_markdown(), "overlays"),
        ] {
            let open = format!("<!-- keys:{name} -->\n");
            let close = format!("<!-- /keys:{name} -->");
            let start = readme.find(&open).expect("docs/explorer.md marks each key table") + open.len();
            let end = readme[start..].find(&close).expect("each key table is closed") + start;
            let expected = table;
            assert_eq!(
                &readme[start..end],
                expected,
                "docs/explorer.md key table '{name}' differs from src/app/bindings/; it should read:\n{expected}"
            );
        }
    }
}
