//! How the time-per-goal pane shows the run: which view, which scale, how
//! large. The UI's own choice; the worker knows only, side by side, the
//! goal both runs have reached, where the recent window ends.

use super::protocol::Command;
use super::view::View;

/// Which view of the time per goal, on which scale, how large.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ChartView {
    /// Recent goals, the whole run, or each key.
    pub mode: ChartMode,
    /// A log10 axis.
    pub log: bool,
    /// The chart takes the panes' whole area.
    pub zoom: bool,
    /// Side by side, the goal the workers were last told the recent
    /// window ends at.
    pub upto: Option<u64>,
}

impl ChartView {
    /// Side by side, the command that ends both runs' recent windows at the
    /// last goal both have ended, when that has moved since it was sent.
    pub fn align(&mut self, view: Option<&View>, partner: Option<&View>) -> Option<Command> {
        let ended = |v: Option<&View>| v.and_then(View::alvis).map(|a| a.achieved + a.capped);
        let shared = ended(view)?.min(ended(partner)?);
        (self.upto != Some(shared)).then(|| {
            self.upto = Some(shared);
            Command::ChartUpTo(shared)
        })
    }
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
