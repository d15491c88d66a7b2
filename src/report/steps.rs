//! The summary of one headless run (`--headless --steps N`), as a line for
//! people and, with `--json`, one JSON object for scripts.

use serde::Serialize;

use crate::sim::model::run::Run;

/// One run in numbers. Field names are the `--json` keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepsSummary {
    /// `alvis` or `random`.
    pub policy: String,
    /// The preset's name.
    pub preset: String,
    /// Iterations since the run began.
    pub total_iterations: u64,
    /// Goals achieved.
    pub goals_achieved: u64,
    /// Goals abandoned at the cap.
    pub goals_capped: u64,
    /// Mean iterations per ended goal (none before the first ends).
    pub mean_iterations_per_goal: Option<f64>,
    /// The current goal's label.
    pub current_goal: String,
    /// Iterations spent on it so far.
    pub iterations_this_goal: u64,
    /// Iterations this process ran, per second of wall time.
    pub iterations_per_second: f64,
    /// The instruction set the error channel ran with here
    /// ([`crate::sim::model::simd::SIMD_LEVELS`]).
    pub simd: &'static str,
}

impl StepsSummary {
    /// Summarise `run` after `steps` iterations in `wall` seconds.
    pub fn new(run: &Run, steps: u64, wall: f64) -> Self {
        let folded = run.folded.total().unwrap_or_default();
        let capped = folded.capped + run.history.iter().filter(|g| g.capped).count() as u64;
        let ended = folded.goals + run.history.len() as u64;
        let spent = folded.iterations + run.history.iter().map(|g| g.iterations).sum::<u64>();
        Self {
            policy: run.policy.name().to_string(),
            preset: run.preset.name.clone(),
            total_iterations: run.total_iterations,
            goals_achieved: ended - capped,
            goals_capped: capped,
            mean_iterations_per_goal: (ended > 0).then(|| spent as f64 / ended as f64),
            current_goal: run.preset.goals.labels[run.goal as usize].clone(),
            iterations_this_goal: run.iterations_this_goal,
            iterations_per_second: steps as f64 / wall.max(1e-9),
            simd: crate::sim::model::simd::simd_level(),
        }
    }

    /// The summary as one JSON object and a line break.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serialises") + "\n"
    }

    /// The summary as one line.
    pub fn to_text(&self) -> String {
        format!(
            "{} on preset '{}': iteration {}, goals achieved {} ({} capped), mean time per goal {}, current goal \"touch {}\" for {} iterations ({:.2} M iterations/s)\n",
            self.policy,
            self.preset,
            self.total_iterations,
            self.goals_achieved,
            self.goals_capped,
            self.mean_iterations_per_goal.map_or("-".into(), |m| format!("{m:.1}")),
            self.current_goal,
            self.iterations_this_goal,
            self.iterations_per_second / 1e6,
        )
    }
}
