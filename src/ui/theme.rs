//! Colours from the terminal's own palette (the sixteen named colours), and
//! none at all under `NO_COLOR`.

use ratatui::style::{Color, Modifier, Style};

/// The colours of the explorer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Theme {
    color: bool,
}

impl Theme {
    /// Colours on or off.
    pub fn new(color: bool) -> Self {
        Self { color }
    }

    fn pick(self, c: Color) -> Color {
        if self.color { c } else { Color::Reset }
    }

    /// The arm.
    pub fn arm(self) -> Color {
        self.pick(Color::Cyan)
    }
    /// The arm's limbs by turns: the arm's colour and a second one.
    pub fn limbs(self) -> (Color, Color) {
        (self.arm(), self.pick(Color::LightBlue))
    }
    /// A key's label: the terminal's own foreground, readable on light and
    /// dark backgrounds alike.
    #[allow(clippy::unused_self)]
    pub fn key_label(self) -> Style {
        Style::new().fg(Color::Reset)
    }
    /// The current goal's label: dark on the goal's colour, or in reverse
    /// video without colour.
    pub fn goal_label(self) -> Style {
        if self.color {
            Style::new()
                .fg(Color::Black)
                .bg(self.goal())
                .add_modifier(Modifier::BOLD)
        } else {
            Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
        }
    }
    /// A losing don't-be's ghost arm and its row in the table, one colour
    /// per unit by turns.
    pub fn unit(self, i: usize) -> Color {
        const UNITS: [Color; 4] = [Color::Magenta, Color::LightBlue, Color::LightMagenta, Color::Blue];
        self.pick(UNITS[i % UNITS.len()])
    }
    /// Target keys.
    pub fn key(self) -> Color {
        self.pick(Color::DarkGray)
    }
    /// The current goal's key.
    pub fn goal(self) -> Color {
        self.pick(Color::Yellow)
    }
    /// The do-be's ghost arm.
    pub fn do_be(self) -> Color {
        self.pick(Color::Green)
    }
    /// A losing don't-be (the chart's first-goal marks).
    pub fn dont_be(self) -> Color {
        self.pick(Color::Magenta)
    }
    /// The winning don't-be's ghost arm.
    pub fn winner(self) -> Color {
        self.pick(Color::LightRed)
    }
    /// The tip trail, oldest to newest: the newer two in the terminal's
    /// own foreground, where a fixed white would vanish on a light
    /// background (age shows in how dense the dots are).
    pub fn trail(self, age: usize) -> Color {
        if age == 0 {
            self.pick(Color::DarkGray)
        } else {
            Color::Reset
        }
    }
    /// The random-baseline level.
    pub fn baseline(self) -> Color {
        self.pick(Color::Red)
    }
    /// Text that stands out.
    // Asked of the theme like every other style, so that call sites need
    // not know which styles depend on colour.
    #[allow(clippy::unused_self)]
    pub fn strong(self) -> Style {
        Style::new().add_modifier(Modifier::BOLD)
    }
    /// An error message.
    pub fn error(self) -> Style {
        Style::new().fg(self.pick(Color::LightRed)).add_modifier(Modifier::BOLD)
    }
    /// Secondary text.
    pub fn dim(self) -> Style {
        if self.color {
            Style::new().fg(Color::DarkGray)
        } else {
            Style::new()
        }
    }
}
