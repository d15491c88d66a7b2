//! The generalisation experiment of the goals-as-inputs variant: train on
//! nine keys, then pose the other three and targets between keys, and time
//! the first presentation of each, for Figure 4's local ALVIS (which must
//! search every new goal from scratch) and for the goal network.
//!
//! The held-out keys are the three the paper names ("touch 5", "touch 3",
//! "touch *"): one in the middle of the pad, two at opposite corners. The
//! targets between keys are the grid's interior corners, each where four
//! keys meet, a key-sized square centred there. Every target keeps its own
//! don't-be subnetwork, fresh when it is first posed, in both contenders:
//! what differs is only the pull, a fresh do-be (strength zero) or the goal
//! network.

use crate::sim::lab::experiment::{Estimate, Outcome, estimate};
use crate::sim::model::agent::params::GoalsAs;
use crate::sim::model::goals::keypad::Keypad;
use crate::sim::model::goals::schedule::Schedule;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::GoalRecord;

/// The held-out keys, by index in a telephone keypad: "3", "5" and "*".
pub const HELD_OUT_KEYS: [u32; 3] = [2, 4, 9];

/// Which kind of target a goal is in the experiment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// A key posed during training.
    Trained,
    /// A key held out of training.
    HeldOut,
    /// A target between keys, held out of training.
    Between,
}

/// The grid's interior corners, each labelled by the keys on its diagonal
/// ("1/5" lies where keys 1, 2, 4 and 5 meet).
pub fn between(pad: &Keypad) -> Vec<((f64, f64), String)> {
    let (columns, rows) = (pad.columns as usize, pad.rows() as usize);
    let mut out = Vec::new();
    for row in 0..rows.saturating_sub(1) {
        for col in 0..columns.saturating_sub(1) {
            let (a, d) = (row * columns + col, (row + 1) * columns + col + 1);
            let (pa, pd) = (pad.region(a).center, pad.region(d).center);
            let center = (f64::midpoint(pa.0, pd.0), f64::midpoint(pa.1, pd.1));
            out.push((center, format!("{}/{}", pad.labels[a], pad.labels[d])));
        }
    }
    out
}

/// The experiment's preset from `base` (a twelve-key trunk preset): the
/// targets between keys appended, the held-out keys and those targets left
/// out of the first `training_goals` goals, goals as `goals_as`.
pub fn preset(base: &Preset, training_goals: u32, goals_as: GoalsAs) -> Preset {
    let mut preset = base.clone();
    let grid = preset.goals.len() as u32;
    for (center, label) in between(&base.goals) {
        preset.goals.extra.push(center);
        preset.goals.labels.push(label);
    }
    let extra = grid..preset.goals.len() as u32;
    preset.schedule = Some(Schedule {
        training_goals,
        held_out: HELD_OUT_KEYS.iter().copied().chain(extra).collect(),
    });
    preset.alvis.goals_as = goals_as;
    preset
}

/// The class of goal `goal` in an experiment preset.
pub fn class(preset: &Preset, goal: u32) -> Class {
    let held_out = preset.schedule.as_ref().is_some_and(|s| s.is_held_out(goal));
    match (held_out, goal as usize >= preset.goals.grid_len()) {
        (false, _) => Class::Trained,
        (true, false) => Class::HeldOut,
        (true, true) => Class::Between,
    }
}

/// A run's first presentation of `goal` after its first `after` goals.
fn first(run: &[GoalRecord], goal: u32, after: usize) -> Option<&GoalRecord> {
    run.iter().skip(after).find(|r| r.goal == goal)
}

/// The first presentations of some goals over the repetitions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstVisits {
    /// Per repetition, the mean time of the goals' first presentations;
    /// its mean over repetitions and 95% half-width.
    pub time: Estimate,
    /// First presentations abandoned at the cap (their time is the cap).
    pub capped: u64,
    /// First presentations counted.
    pub visits: u64,
    /// Goal-repetition pairs never presented after `after` goals.
    pub missing: u64,
}

/// Time to the first success (or the cap) of each of `goals`, first posed
/// after the first `after` goals, averaged over the goals per repetition.
pub fn first_visits(outcome: &Outcome, goals: &[u32], after: usize) -> FirstVisits {
    let (mut capped, mut visits, mut missing) = (0, 0, 0);
    let mut per_rep = Vec::new();
    for run in &outcome.runs {
        let found: Vec<&GoalRecord> = goals.iter().filter_map(|&g| first(run, g, after)).collect();
        missing += (goals.len() - found.len()) as u64;
        visits += found.len() as u64;
        capped += found.iter().filter(|r| r.capped).count() as u64;
        if !found.is_empty() {
            per_rep.push(found.iter().map(|r| r.iterations as f64).sum::<f64>() / found.len() as f64);
        }
    }
    FirstVisits {
        time: estimate(&per_rep),
        capped,
        visits,
        missing,
    }
}

/// The goals of `preset` in class `class`.
pub fn goals_of(preset: &Preset, class: Class) -> Vec<u32> {
    (0..preset.goals.len() as u32)
        .filter(|&g| self::class(preset, g) == class)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::lab::experiment::{Plan, Ran};
    use crate::sim::model::preset::DEFAULT_PRESET;

    fn paper() -> Preset {
        Preset::builtin(DEFAULT_PRESET).unwrap()
    }

    #[test]
    fn the_between_targets_are_the_interior_corners() {
        let pad = paper().goals;
        let b = between(&pad);
        assert_eq!(b.len(), 6);
        // Keys 1 and 5 are centred at (-0.25, 0.325) and (-0.1, 0.175).
        let ((x, y), label) = &b[0];
        assert!((x + 0.175).abs() < 1e-12 && (y - 0.25).abs() < 1e-12, "{x} {y}");
        assert_eq!(label, "1/5");
        assert_eq!(b[5].1, "8/#");
    }

    #[test]
    fn the_preset_holds_out_three_keys_and_the_between_targets() {
        let p = preset(&paper(), 30, GoalsAs::Inputs);
        assert!(p.validate().is_ok());
        assert_eq!(p.goals.len(), 18);
        assert_eq!(goals_of(&p, Class::HeldOut), HELD_OUT_KEYS);
        assert_eq!(goals_of(&p, Class::Between), (12..18).collect::<Vec<_>>());
        assert_eq!(goals_of(&p, Class::Trained).len(), 9);
        assert_eq!(p.goals.region(12).center, between(&paper().goals)[0].0);
    }

    #[test]
    fn the_repetition_whose_goal_network_blew_up_now_trains() {
        // Seed 2's repetition 37 started saturated: at rate 0.3 its first
        // training overflowed the weights and every later goal was capped;
        // at 0.45 (which validation accepts) likewise.
        let base = paper();
        let plan = Plan {
            reps: 38,
            goals: 12,
            seed: 2,
            threads: 1,
        };
        for rate in [0.3, 0.45] {
            let mut p = preset(&base, 300, GoalsAs::Inputs);
            p.alvis.goal_net.rate = rate;
            p.seed = crate::sim::lab::experiment::rep_seed(&plan, 37);
            let mut run = crate::sim::model::run::Run::new(p, base.builtin_network().unwrap());
            run.run_goals_checked(plan.goals as usize).unwrap();
            run.check_all().unwrap();
            assert!(run.history.iter().all(|r| !r.capped), "rate {rate}");
            assert!(run.goal_inputs.as_ref().unwrap().undone_trainings > 0, "rate {rate}");
        }
    }

    #[test]
    fn first_visits_take_each_goals_first_time_after_training() {
        let rec = |goal, iterations, capped| GoalRecord {
            goal,
            iterations,
            capped,
            interrupted: false,
        };
        let runs = vec![
            vec![rec(1, 5, false), rec(2, 100, false), rec(2, 7, false), rec(3, 40, true)],
            vec![rec(2, 900, false), rec(2, 60, false), rec(1, 8, false)],
        ];
        let plan = Plan {
            reps: 2,
            goals: 3,
            seed: 1,
            threads: 1,
        };
        let ran = Ran {
            results: runs.into_iter().map(|r| (r, 0)).collect(),
            threads: 1,
            wall: std::time::Duration::ZERO,
        };
        let outcome = Outcome::new(plan, ran);
        // After one goal: rep 0 sees 2 first at 100 and 3 at 40 (capped);
        // rep 1 sees 2 at 60 and never 3.
        let v = first_visits(&outcome, &[2, 3], 1);
        assert_eq!((v.visits, v.capped, v.missing), (3, 1, 1));
        assert_eq!(v.time.mean, 65.0);
    }
}
