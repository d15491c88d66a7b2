//! How the time-per-goal pane shows the run: which view, which scale, how
//! large. The UI's own choice; the worker knows nothing of it.

/// Which view of the time per goal, on which scale, how large.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ChartView {
    /// Recent goals, the whole run, or each key.
    pub mode: ChartMode,
    /// A log10 axis.
    pub log: bool,
    /// The chart takes the panes' whole area.
    pub zoom: bool,
}

/// The views of the time-per-goal pane, in the order `c` cycles them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ChartMode {
    /// The last goals: each goal's time and a moving average.
    #[default]
    Recent,
    /// The first goals, where learning happens, the same way.
    First,
    /// The whole run in bins, as Figure 7.
    Whole,
    /// Each key's first and later times, on the keypad.
    Keys,
}

impl ChartMode {
    /// The next view.
    #[must_use]
    pub fn next(self) -> Self {
        match self {
            ChartMode::Recent => ChartMode::First,
            ChartMode::First => ChartMode::Whole,
            ChartMode::Whole => ChartMode::Keys,
            ChartMode::Keys => ChartMode::Recent,
        }
    }
}
