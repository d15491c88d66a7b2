//! The rows of the key table, in the order the help lists them. A row acts
//! on the screens it names; where a key says something different on another
//! screen (`.` steps, `r` restarts reaching), that screen has its own row.

use crossterm::event::KeyCode;

use super::{Action, Binding, Key};
use crate::app::framing::Lens;
use crate::app::protocol::{ArrowEnd, Command, Screen};
use crate::app::timeline::Seek;

const ALL: &[Screen] = &[Screen::Alvis, Screen::Reach, Screen::Compare];
const RUNS: &[Screen] = &[Screen::Alvis, Screen::Compare];
const ALVIS: &[Screen] = &[Screen::Alvis];
const REACH: &[Screen] = &[Screen::Reach];
const COMPARE: &[Screen] = &[Screen::Compare];

pub(super) const fn worker(command: Command) -> Action {
    Action::Worker(command)
}

pub(super) const fn arrow(end: ArrowEnd, dx: i8, dy: i8) -> Action {
    Action::Worker(Command::MoveArrow { end, dx, dy })
}

/// Every key of the explorer, in the order the help lists them.
pub static BINDINGS: &[Binding] = &[
    Binding {
        screens: REACH,
        keys: "← ↑ ↓ →",
        help: "move the arrow's head (the tip's target)",
        footer: Some("arrows: head"),
        short: Some("←↑↓→:head"),
        acts: &[
            (Key::Plain(KeyCode::Left), arrow(ArrowEnd::Head, -1, 0)),
            (Key::Plain(KeyCode::Right), arrow(ArrowEnd::Head, 1, 0)),
            (Key::Plain(KeyCode::Up), arrow(ArrowEnd::Head, 0, 1)),
            (Key::Plain(KeyCode::Down), arrow(ArrowEnd::Head, 0, -1)),
        ],
    },
    Binding {
        screens: REACH,
        keys: "shift+arrows",
        help: "move the arrow's tail (b's target)",
        footer: Some("shift+arrows: tail"),
        short: Some("⇧←↑↓→:tail"),
        acts: &[
            (Key::Shifted(KeyCode::Left), arrow(ArrowEnd::Tail, -1, 0)),
            (Key::Shifted(KeyCode::Right), arrow(ArrowEnd::Tail, 1, 0)),
            (Key::Shifted(KeyCode::Up), arrow(ArrowEnd::Tail, 0, 1)),
            (Key::Shifted(KeyCode::Down), arrow(ArrowEnd::Tail, 0, -1)),
        ],
    },
    Binding {
        screens: REACH,
        keys: "alt+arrows",
        help: "move the whole arrow, head and tail together",
        footer: None,
        short: None,
        acts: &[
            (Key::Alt(KeyCode::Left), arrow(ArrowEnd::Both, -1, 0)),
            (Key::Alt(KeyCode::Right), arrow(ArrowEnd::Both, 1, 0)),
            (Key::Alt(KeyCode::Up), arrow(ArrowEnd::Both, 0, 1)),
            (Key::Alt(KeyCode::Down), arrow(ArrowEnd::Both, 0, -1)),
        ],
    },
    Binding {
        screens: REACH,
        keys: "e",
        help: "errors on the arrow / on every joint",
        footer: Some("e errors"),
        short: Some("e:errors"),
        acts: &[(Key::Char('e'), worker(Command::ToggleErrors))],
    },
    Binding {
        screens: REACH,
        keys: "b",
        help: "logarithmic strobe on / off",
        footer: Some("b strobe"),
        short: Some("b:strobe"),
        acts: &[(Key::Char('b'), worker(Command::ToggleStrobe))],
    },
    Binding {
        screens: ALL,
        keys: "space",
        help: "pause / resume",
        footer: Some("space pause"),
        short: Some("␣:pause"),
        acts: &[(Key::Char(' '), worker(Command::TogglePause))],
    },
    Binding {
        screens: RUNS,
        keys: "→ or .",
        help: "one iteration forward (pauses)",
        footer: Some("→ step"),
        short: Some("→←:step"),
        acts: &[
            (Key::Code(KeyCode::Right), worker(Command::Step)),
            (Key::Char('.'), worker(Command::Step)),
        ],
    },
    Binding {
        screens: REACH,
        keys: ".",
        help: "one iteration (pauses)",
        footer: Some(". step"),
        short: Some(".:step"),
        acts: &[(Key::Char('.'), worker(Command::Step))],
    },
    Binding {
        screens: RUNS,
        keys: "←",
        help: "one iteration back (pauses)",
        footer: Some("← back"),
        short: None,
        acts: &[(Key::Code(KeyCode::Left), worker(Command::StepBack))],
    },
    Binding {
        screens: RUNS,
        keys: "g",
        help: "run until the next goal is achieved, then pause",
        footer: Some("g to goal"),
        short: Some("g:goal"),
        acts: &[(Key::Char('g'), worker(Command::RunToGoal))],
    },
    Binding {
        screens: REACH,
        keys: "g",
        help: "run until close enough, then pause",
        footer: None,
        short: None,
        acts: &[(Key::Char('g'), worker(Command::RunToGoal))],
    },
    Binding {
        screens: RUNS,
        keys: "+ or =",
        help: "faster (1, 10, 100, 1k, 10k, 100k /s, max)",
        footer: Some("+/- speed"),
        short: Some("+-:speed"),
        acts: &[
            (Key::Char('+'), worker(Command::Faster)),
            (Key::Char('='), worker(Command::Faster)),
        ],
    },
    Binding {
        screens: RUNS,
        keys: "-",
        help: "slower",
        footer: None,
        short: None,
        acts: &[(Key::Char('-'), worker(Command::Slower))],
    },
    Binding {
        screens: REACH,
        keys: "+ or =, -",
        help: "faster, slower",
        footer: None,
        short: None,
        acts: &[
            (Key::Char('+'), worker(Command::Faster)),
            (Key::Char('='), worker(Command::Faster)),
            (Key::Char('-'), worker(Command::Slower)),
        ],
    },
    Binding {
        screens: ALVIS,
        keys: "s",
        help: "save a snapshot into the snapshot directory",
        footer: Some("s save"),
        short: Some("s:save"),
        acts: &[(Key::Char('s'), worker(Command::Save))],
    },
    Binding {
        screens: COMPARE,
        keys: "s",
        help: "save both runs' snapshots",
        footer: Some("s save both"),
        short: Some("s:save"),
        acts: &[(Key::Char('s'), worker(Command::Save))],
    },
    Binding {
        screens: ALVIS,
        keys: "l",
        help: "load a snapshot (Enter: newest, or type a path)",
        footer: Some("l load"),
        short: Some("l:load"),
        acts: &[(Key::Char('l'), Action::Load)],
    },
    Binding {
        screens: RUNS,
        keys: "r",
        help: "reset the run (same preset and seed)",
        footer: Some("r reset"),
        short: Some("r:reset"),
        acts: &[(Key::Char('r'), worker(Command::Reset))],
    },
    Binding {
        screens: REACH,
        keys: "r",
        help: "restart from the preset's start and target",
        footer: Some("r restart"),
        short: None,
        acts: &[(Key::Char('r'), worker(Command::Reset))],
    },
    Binding {
        screens: RUNS,
        keys: "0-9 * #",
        help: "pose that key's goal now (step 1, chosen by you)",
        footer: Some("0-9*# pose"),
        short: None,
        acts: &[
            (Key::Char('1'), Action::Pose('1')),
            (Key::Char('2'), Action::Pose('2')),
            (Key::Char('3'), Action::Pose('3')),
            (Key::Char('4'), Action::Pose('4')),
            (Key::Char('5'), Action::Pose('5')),
            (Key::Char('6'), Action::Pose('6')),
            (Key::Char('7'), Action::Pose('7')),
            (Key::Char('8'), Action::Pose('8')),
            (Key::Char('9'), Action::Pose('9')),
            (Key::Char('*'), Action::Pose('*')),
            (Key::Char('0'), Action::Pose('0')),
            (Key::Char('#'), Action::Pose('#')),
        ],
    },
    Binding {
        screens: RUNS,
        keys: "c",
        help: "time per goal: recent goals / first goals / whole run / by key",
        footer: Some("c chart"),
        short: Some("c:chart"),
        acts: &[(Key::Char('c'), Action::Chart)],
    },
    Binding {
        screens: RUNS,
        keys: "L",
        help: "time per goal on a log / linear scale",
        footer: None,
        short: None,
        acts: &[(Key::Char('L'), Action::LogScale)],
    },
    Binding {
        screens: ALVIS,
        keys: "z",
        help: "zoom: the time per goal over the whole screen, or back",
        footer: None,
        short: None,
        acts: &[(Key::Char('z'), Action::Zoom)],
    },
    Binding {
        screens: ALL,
        keys: "i o f",
        help: "zoom in, out, fit again (the wheel zooms the pane under it)",
        footer: None,
        short: None,
        acts: &[
            (Key::Char('i'), Action::Lens(Lens::In)),
            (Key::Char('o'), Action::Lens(Lens::Out)),
            (Key::Char('f'), Action::Lens(Lens::Fit)),
        ],
    },
    Binding {
        screens: ALVIS,
        keys: "p",
        help: "switch policy ALVIS / random",
        footer: Some("p policy"),
        short: Some("p:policy"),
        acts: &[(Key::Char('p'), worker(Command::TogglePolicy))],
    },
    Binding {
        screens: ALVIS,
        keys: "Tab",
        help: "live parameters: change them while it runs",
        footer: Some("Tab params"),
        short: Some("Tab:params"),
        acts: &[(Key::Code(KeyCode::Tab), Action::Panel)],
    },
    Binding {
        screens: ALVIS,
        keys: "Home End [ ]",
        help: "first iteration, now; previous / next goal's end",
        footer: None,
        short: None,
        acts: &[
            (Key::Code(KeyCode::Home), worker(Command::Seek(Seek::First))),
            (Key::Code(KeyCode::End), worker(Command::Seek(Seek::Now))),
            (Key::Char('['), worker(Command::Seek(Seek::PreviousGoal))),
            (Key::Char(']'), worker(Command::Seek(Seek::NextGoal))),
        ],
    },
    Binding {
        screens: ALVIS,
        keys: "t",
        help: "go to an iteration (1234) or a goal's end (g12)",
        footer: Some("t go to"),
        short: None,
        acts: &[(Key::Char('t'), Action::GoTo)],
    },
    Binding {
        screens: ALVIS,
        keys: "m",
        help: "reaching through the network (Figures 2, 3)",
        footer: Some("m reaching"),
        short: None,
        acts: &[(Key::Char('m'), worker(Command::ToggleMode))],
    },
    Binding {
        screens: REACH,
        keys: "m",
        help: "back to ALVIS",
        footer: Some("m ALVIS"),
        short: Some("m:ALVIS"),
        acts: &[(Key::Char('m'), worker(Command::ToggleMode))],
    },
    Binding {
        screens: ALL,
        keys: "? h F1",
        help: "this help",
        footer: Some("? help"),
        short: Some("?:help"),
        acts: &[
            (Key::Char('?'), Action::Help),
            (Key::Char('h'), Action::Help),
            (Key::Code(KeyCode::F(1)), Action::Help),
        ],
    },
    Binding {
        screens: ALL,
        keys: "Esc",
        help: "close the help, the zoomed chart or the prompt (never quits)",
        footer: None,
        short: None,
        acts: &[(Key::Code(KeyCode::Esc), Action::Close)],
    },
    Binding {
        screens: ALL,
        keys: "^Z",
        help: "suspend to the shell; fg brings the explorer back",
        footer: None,
        short: None,
        acts: &[(Key::Ctrl('z'), Action::Suspend)],
    },
    Binding {
        screens: RUNS,
        keys: "q ^C",
        help: "quit",
        footer: Some("q quit"),
        short: Some("q:quit"),
        acts: QUIT,
    },
    // Reaching's narrow footer has no room for quitting.
    Binding {
        screens: REACH,
        keys: "q ^C",
        help: "quit",
        footer: Some("q quit"),
        short: None,
        acts: QUIT,
    },
];

const QUIT: &[(Key, Action)] = &[(Key::Char('q'), Action::Quit), (Key::Ctrl('c'), Action::Quit)];
