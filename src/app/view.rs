//! The immutable per-frame copy of what the panes draw, made by the worker
//! (or by the headless renderer) from a run, and sent to the UI whole.

use std::collections::VecDeque;

use crate::sim::alvis::Variant;
use crate::sim::goals::Keypad;
use crate::sim::policy::Policy;
use crate::sim::reaching::{Errors, Reacher};
use crate::sim::robot::{Config, Robot};
use crate::sim::run::{GoalRecord, Run};
use crate::sim::units::SphericalUnit;

/// How many tip positions the fading trail keeps.
pub const TRAIL: usize = 24;
/// How many recent goal times the time-per-goal pane keeps.
pub const RECENT_GOALS: usize = 400;

/// One do-be or don't-be unit as drawn: the configuration its output weights
/// encode (a ghost arm), its strength, radius and current activation.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitView {
    /// The unit's output weights w_ix, read as six joint points.
    pub ghost: Config,
    /// Strength s.
    pub strength: f64,
    /// Radius r.
    pub radius: f64,
    /// Activation d at the current position.
    pub activation: f64,
}

impl UnitView {
    fn of(unit: &SphericalUnit, x: &Config) -> Self {
        Self {
            ghost: unit.w_out,
            strength: unit.strength,
            radius: unit.radius,
            activation: unit.activation(x),
        }
    }
}

/// Simulation speed: iterations per second, or as fast as possible.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Speed {
    /// At most this many iterations per second.
    PerSecond(u32),
    /// As fast as the worker can go.
    Unthrottled,
}

/// The speed ladder of `+` and `-`.
pub const SPEEDS: [Speed; 5] = [
    Speed::PerSecond(1),
    Speed::PerSecond(10),
    Speed::PerSecond(100),
    Speed::PerSecond(1000),
    Speed::Unthrottled,
];

impl Speed {
    fn index(self) -> usize {
        SPEEDS.iter().position(|s| *s == self).unwrap_or(SPEEDS.len() - 1)
    }

    /// One step up the ladder.
    #[must_use]
    pub fn faster(self) -> Self {
        SPEEDS[(self.index() + 1).min(SPEEDS.len() - 1)]
    }

    /// One step down the ladder.
    #[must_use]
    pub fn slower(self) -> Self {
        SPEEDS[self.index().saturating_sub(1)]
    }

    /// As the status line shows it.
    pub fn label(self) -> String {
        match self {
            Speed::PerSecond(n) => format!("{n}/s"),
            Speed::Unthrottled => "max".to_string(),
        }
    }
}

/// Whether the simulation is advancing by itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Stepping at the chosen speed.
    Running,
    /// Waiting for commands.
    Paused,
    /// Running until the current goal is achieved, then pausing.
    ToGoal,
}

/// Everything the panes draw.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    /// Preset name.
    pub preset: String,
    /// Controller.
    pub policy: Policy,
    /// Figure 4 reading.
    pub variant: Variant,
    /// The robot, for the workspace bounds.
    pub trunk: Robot,
    /// The goals and their regions.
    pub goals: Keypad,
    /// Current goal index.
    pub goal: usize,
    /// The real arm.
    pub arm: Config,
    /// Recent tip positions, oldest first.
    pub trail: Vec<(f64, f64)>,
    /// The current goal's do-be.
    pub do_be: UnitView,
    /// The current goal's don't-bes.
    pub dont_bes: Vec<UnitView>,
    /// Index of the winning don't-be (step 2).
    pub winner: usize,
    /// Iterations on the current goal.
    pub iterations_this_goal: u64,
    /// Iterations since the run began.
    pub total_iterations: u64,
    /// Goals achieved.
    pub achieved: u64,
    /// Goals abandoned at the cap.
    pub capped: u64,
    /// Mean iterations per ended goal.
    pub mean_time: Option<f64>,
    /// The most recent goal times, oldest first.
    pub recent_times: Vec<u64>,
    /// The preset's random-baseline level.
    pub random_baseline: f64,
    /// The preset's iteration cap.
    pub cap: u64,
    /// Running, paused or running to the goal.
    pub mode: Mode,
    /// Chosen speed.
    pub speed: Speed,
    /// Measured iterations per second over the last moments.
    pub rate: f64,
    /// How many iterations `←` can still go back.
    pub back_available: u64,
    /// In reaching mode, what the reaching screen draws instead.
    pub reach: Option<ReachView>,
}

/// The reaching screen (Figures 2 and 3).
#[derive(Clone, Debug, PartialEq)]
pub struct ReachView {
    /// The arrow's head h, for the tip `a`.
    pub head: (f64, f64),
    /// The arrow's tail t, for `b`.
    pub tail: (f64, f64),
    /// The target pose, when the target is one.
    pub pose: Option<Config>,
    /// Which outputs carry errors.
    pub errors: Errors,
    /// The arm now.
    pub arm: Config,
    /// The strobe: the arm after iterations 1, 2, 4, …, 256 (empty when off).
    pub strobe: Vec<Config>,
    /// Iterations since the target changed.
    pub iterations: u32,
    /// The bound on them.
    pub max_iterations: u32,
    /// Distance of `a` from h.
    pub head_error: f64,
    /// Distance of `b` from t.
    pub tail_error: f64,
    /// The largest distance of a targeted point.
    pub worst_error: f64,
    /// Within the tolerance.
    pub converged: bool,
    /// The tolerance.
    pub tolerance: f64,
    /// The scaling constant k.
    pub k: f64,
    /// The largest targeted-point distance after each iteration.
    pub error_history: Vec<f64>,
}

impl ReachView {
    /// In a few words: close enough, stuck at the bound, or still reaching.
    pub fn state(&self) -> &'static str {
        if self.converged {
            "close enough"
        } else if self.iterations >= self.max_iterations {
            "stuck at the bound"
        } else {
            "reaching"
        }
    }

    /// The view of a reach, with or without its strobe.
    pub fn of(reacher: &Reacher, trunk: &Robot, strobe: bool) -> Self {
        let (head, tail) = reacher.settings.arrow(trunk);
        let outcome = reacher.outcome(trunk);
        Self {
            head,
            tail,
            pose: reacher.settings.pose(trunk),
            errors: reacher.settings.errors,
            arm: trunk.forward(&reacher.theta),
            strobe: if strobe { reacher.strobe.clone() } else { Vec::new() },
            iterations: reacher.iterations,
            max_iterations: reacher.settings.max_iterations,
            head_error: outcome.head_error,
            tail_error: outcome.tail_error,
            worst_error: outcome.worst_error,
            converged: outcome.converged,
            tolerance: reacher.settings.tolerance,
            k: reacher.settings.k,
            error_history: reacher.errors.clone(),
        }
    }
}

/// Running totals over a run's goal history, kept up to date one goal at a
/// time so that a frame never rescans a long history.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Goals achieved.
    pub achieved: u64,
    /// Goals abandoned at the cap.
    pub capped: u64,
    /// Iterations spent on ended goals.
    pub spent: u64,
}

impl Tally {
    /// The totals of a whole history.
    pub fn of(history: &[GoalRecord]) -> Self {
        let mut tally = Self::default();
        for record in history {
            tally.add(record);
        }
        tally
    }

    /// The totals of a whole run, its folded goals included.
    pub fn of_run(run: &Run) -> Self {
        let mut tally = Self::of(&run.history);
        if let Some(folded) = run.folded.total() {
            tally.achieved += folded.goals - folded.capped;
            tally.capped += folded.capped;
            tally.spent += folded.iterations;
        }
        tally
    }

    /// Count one more ended goal.
    pub fn add(&mut self, record: &GoalRecord) {
        if record.capped {
            self.capped += 1;
        } else {
            self.achieved += 1;
        }
        self.spent += record.iterations;
    }

    /// Mean iterations per ended goal.
    pub fn mean(&self) -> Option<f64> {
        let ended = self.achieved + self.capped;
        (ended > 0).then(|| self.spent as f64 / ended as f64)
    }
}

/// What the worker (or the headless renderer) knows beyond the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Extras {
    /// Recent tips, oldest first.
    pub trail: Vec<(f64, f64)>,
    /// Mode.
    pub mode: Mode,
    /// Speed.
    pub speed: Speed,
    /// Measured rate.
    pub rate: f64,
    /// Steps back available.
    pub back_available: u64,
    /// Totals over the goal history.
    pub tally: Tally,
}

/// Append a tip to a bounded trail.
pub fn push_trail(trail: &mut VecDeque<(f64, f64)>, tip: (f64, f64)) {
    if trail.len() == TRAIL {
        trail.pop_front();
    }
    trail.push_back(tip);
}

impl View {
    /// The view of `run` now.
    pub fn of(run: &Run, extras: Extras) -> Self {
        let t = run.goal as usize;
        let x = &run.arm.x;
        let arm = run.preset.robot.forward(&run.arm.theta);
        let recent_from = run.history.len().saturating_sub(RECENT_GOALS);
        Self {
            preset: run.preset.name.clone(),
            policy: run.policy,
            variant: run.preset.alvis.variant,
            trunk: run.preset.robot.clone(),
            goals: run.preset.goals.clone(),
            goal: t,
            arm,
            trail: extras.trail,
            do_be: UnitView::of(&run.alvis.do_be[t], x),
            dont_bes: run.alvis.dont_bes(t).iter().map(|u| UnitView::of(u, x)).collect(),
            winner: run.winner(),
            iterations_this_goal: run.iterations_this_goal,
            total_iterations: run.total_iterations,
            achieved: extras.tally.achieved,
            capped: extras.tally.capped,
            mean_time: extras.tally.mean(),
            recent_times: run.history[recent_from..].iter().map(|g| g.iterations).collect(),
            random_baseline: run.preset.random_baseline,
            cap: run.preset.max_iterations_per_goal,
            mode: extras.mode,
            speed: extras.speed,
            rate: extras.rate,
            back_available: extras.back_available,
            reach: None,
        }
    }

    /// The view of a paused run outside the explorer (headless rendering and
    /// tests), with the given tip trail.
    pub fn still(run: &Run, trail: Vec<(f64, f64)>) -> Self {
        Self::of(
            run,
            Extras {
                trail,
                mode: Mode::Paused,
                speed: Speed::PerSecond(100),
                rate: 0.0,
                back_available: 0,
                tally: Tally::of_run(run),
            },
        )
    }

    /// The current goal's label.
    pub fn goal_label(&self) -> &str {
        &self.goals.labels[self.goal]
    }

    /// The real tip.
    pub fn tip(&self) -> (f64, f64) {
        Robot::tip(&self.arm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_speed_ladder_stops_at_both_ends() {
        assert_eq!(Speed::PerSecond(1).slower(), Speed::PerSecond(1));
        assert_eq!(Speed::PerSecond(1).faster(), Speed::PerSecond(10));
        assert_eq!(Speed::PerSecond(1000).faster(), Speed::Unthrottled);
        assert_eq!(Speed::Unthrottled.faster(), Speed::Unthrottled);
        assert_eq!(Speed::Unthrottled.slower(), Speed::PerSecond(1000));
    }

    #[test]
    fn the_trail_is_bounded() {
        let mut trail = VecDeque::new();
        for i in 0..100 {
            push_trail(&mut trail, (f64::from(i), 0.0));
        }
        assert_eq!(trail.len(), TRAIL);
        assert_eq!(trail.back(), Some(&(99.0, 0.0)));
    }
}
