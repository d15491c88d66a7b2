//! The summary of a Figure 7 experiment, as text for people and JSON for
//! scripts.

use std::fmt::Write;

use serde::Serialize;

use crate::sim::lab::experiment::Outcome;
use crate::sim::model::preset::Preset;

/// One experiment in numbers. Field names are the `--json` keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// `alvis` or `random`.
    pub policy: String,
    /// The preset's name.
    pub preset: String,
    /// The Figure 4 reading (`Figure4Literal` or `DontBeOutputNoise`).
    pub variant: String,
    /// Repetitions.
    pub reps: u32,
    /// Goals per repetition.
    pub goals: u32,
    /// Base seed.
    pub seed: u64,
    /// Mean iterations per goal over every goal of every repetition.
    pub mean_iterations_per_goal: f64,
    /// 95% half-width of that mean over repetitions.
    pub mean_ci95: f64,
    /// Mean over the first tenth of the goals: the learning phase.
    pub early_iterations_per_goal: f64,
    /// First goal counted in the steady state (one-based).
    pub steady_from_goal: u32,
    /// Mean iterations per goal from `steady_from_goal` on.
    pub steady_iterations_per_goal: f64,
    /// 95% half-width of the steady mean over repetitions.
    pub steady_ci95: f64,
    /// Goals abandoned at the iteration cap (counted in the means at the cap).
    pub capped_goals: u64,
    /// The preset's iteration cap per goal.
    pub cap: u64,
    /// The preset's recorded random-baseline level.
    pub random_baseline: f64,
    /// Steady state over the random-baseline level.
    pub steady_over_random: f64,
    /// Iterations over all repetitions.
    pub total_iterations: u64,
    /// Iterations per second of wall time.
    pub iterations_per_second: f64,
    /// Wall time in seconds.
    pub wall_seconds: f64,
    /// Worker threads.
    pub threads: u32,
    /// The instruction set the kernels ran with on this machine
    /// ([`crate::sim::model::simd::SIMD_LEVELS`]); none for a merge of shards
    /// that may have run elsewhere.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub simd: Option<&'static str>,
}

impl Summary {
    /// Summarise an outcome of `preset`.
    pub fn new(preset: &Preset, outcome: &Outcome) -> Self {
        let goals = outcome.plan.goals;
        let all = outcome.mean_between(1, goals);
        let steady = outcome.mean_between(outcome.steady_from(), goals);
        let wall = outcome.wall.as_secs_f64();
        Self {
            policy: preset.policy.name().to_string(),
            preset: preset.name.clone(),
            variant: format!("{:?}", preset.alvis.variant),
            reps: outcome.plan.reps,
            goals,
            seed: outcome.plan.seed,
            mean_iterations_per_goal: all.mean,
            mean_ci95: all.ci95,
            early_iterations_per_goal: outcome.mean_between(1, (goals / 10).max(1)).mean,
            steady_from_goal: outcome.steady_from(),
            steady_iterations_per_goal: steady.mean,
            steady_ci95: steady.ci95,
            capped_goals: outcome.capped_goals(),
            cap: preset.max_iterations_per_goal,
            random_baseline: preset.random_baseline,
            steady_over_random: steady.mean / preset.random_baseline,
            total_iterations: outcome.total_iterations,
            iterations_per_second: outcome.total_iterations as f64 / wall.max(1e-9),
            wall_seconds: wall,
            threads: outcome.plan.threads,
            simd: Some(crate::sim::model::simd::simd_level()),
        }
    }

    /// The summary as one JSON object.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serialises")
    }

    /// The summary for people.
    pub fn to_text(&self) -> String {
        let total_goals = u64::from(self.reps) * u64::from(self.goals);
        let variant = if self.policy == "alvis" {
            format!(" ({})", self.variant)
        } else {
            String::new()
        };
        let rows = [
            (
                "mean time per goal".to_string(),
                format!(
                    "{:.1} ± {:.1} iterations",
                    self.mean_iterations_per_goal, self.mean_ci95
                ),
            ),
            (
                format!("first {} goals", (self.goals / 10).max(1)),
                format!("{:.1}", self.early_iterations_per_goal),
            ),
            (
                format!("steady state (goals {}-{})", self.steady_from_goal, self.goals),
                format!(
                    "{:.1} ± {:.1}, {:.2} x the random baseline of {}",
                    self.steady_iterations_per_goal, self.steady_ci95, self.steady_over_random, self.random_baseline
                ),
            ),
            (
                "capped goals".to_string(),
                format!(
                    "{} of {total_goals} (cap {} iterations per goal)",
                    self.capped_goals, self.cap
                ),
            ),
            (
                "total iterations".to_string(),
                format!(
                    "{} in {:.2} s on {} ({:.2} M iterations/s)",
                    self.total_iterations,
                    self.wall_seconds,
                    counted(u64::from(self.threads), "thread"),
                    self.iterations_per_second / 1e6
                ),
            ),
        ];
        let mut text = format!(
            "{} on preset '{}'{variant}: {} x {}, seed {}\n",
            self.policy,
            self.preset,
            counted(u64::from(self.reps), "repetition"),
            counted(u64::from(self.goals), "goal"),
            self.seed
        );
        for (label, value) in rows {
            let _ = writeln!(text, "  {label:<30} {value}");
        }
        text
    }
}

/// `1 repetition`, `75 repetitions`.
pub fn counted(n: u64, thing: &str) -> String {
    if n == 1 {
        format!("1 {thing}")
    } else {
        format!("{n} {thing}s")
    }
}
