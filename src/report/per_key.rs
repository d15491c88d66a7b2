//! The edge of the target, per key: each key's steady time per goal, how far
//! inside the key its do-be's recorded tip lies, and how often a key that
//! had been achieved quickly takes a very long search again (a "relapse",
//! the Discussion's "a very long search for a goal that had previously been
//! rapidly achieved").
//!
//! A **relapse** is a presentation of a key in the steady state (goals
//! `steady_from..=goals` of a repetition) that takes more than
//! [`RELAPSE_FACTOR`] times the key's median time per goal, in a repetition
//! that has already achieved the same key at least once in at most that
//! median (a fast success). The median is over every steady-state
//! presentation of the key in every repetition; a capped goal counts at the
//! cap.

use serde::Serialize;

use crate::sim::lab::experiment::Outcome;
use crate::sim::lab::recorded::Recorded;
use crate::sim::model::agent::alvis::AlvisParams;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::agent::recording::Recording;
use crate::sim::model::choice::Choice;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::GoalRecord;

/// A relapse takes more than this many times its key's median.
pub const RELAPSE_FACTOR: f64 = 10.0;

/// A recorded tip this close to its key's edge (a depth below it) counts as
/// on the edge.
pub const EDGE_DEPTH: f64 = 0.2;

/// One key in numbers. Field names are the `--json` keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KeyStats {
    /// The key's label.
    pub label: String,
    /// Its steady-state presentations over all repetitions.
    pub presentations: u64,
    /// Their mean time per goal.
    pub steady_iterations_per_goal: f64,
    /// Their median time per goal.
    pub median: f64,
    /// Relapses among them.
    pub relapses: u64,
    /// Relapses over presentations.
    pub relapse_rate: f64,
    /// The share of the key's steady-state iterations spent in relapses.
    pub relapse_share_of_time: f64,
    /// The mean depth of the do-be's recorded tip when the key was posed.
    pub depth_when_posed: f64,
    /// The share of presentations posed with the recorded tip on the edge.
    pub posed_on_edge: f64,
    /// The mean depth of the recorded tip at the end of the repetitions.
    pub final_depth: f64,
    /// The recorded tip at the end of each repetition (for the heat map).
    #[serde(skip)]
    pub final_tips: Vec<(f64, f64)>,
}

/// Relapses of presentations posed with the recorded tip on the edge or deeper.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ByDepth {
    /// Presentations posed with the recorded tip on the edge.
    pub on_edge: u64,
    /// Relapses among them.
    pub on_edge_relapses: u64,
    /// Presentations posed with the tip deeper.
    pub deeper: u64,
    /// Relapses among them.
    pub deeper_relapses: u64,
}

/// The per-key report of one experiment.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PerKey {
    /// The preset's name.
    pub preset: String,
    /// Step 5.1's rule, with its margin or rate.
    pub recording: String,
    /// The negative reinforcement p⁻, which wears the do-be down during a search.
    pub p_minus: f64,
    /// Repetitions, goals and base seed.
    pub reps: u32,
    /// Goals per repetition.
    pub goals: u32,
    /// Base seed.
    pub seed: u64,
    /// First goal of the steady state (one-based).
    pub steady_from_goal: u32,
    /// Every key.
    pub keys: Vec<KeyStats>,
    /// All keys together (its label "all").
    pub all: KeyStats,
    /// Relapses by where the recorded tip was when the key was posed.
    pub by_depth: ByDepth,
}

/// One steady-state presentation: its record and the depth its do-be was
/// posed with (none before the key was first recorded).
struct Posed {
    record: GoalRecord,
    depth: Option<f64>,
    relapse: bool,
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Per key, the median of its steady-state times.
fn medians(outcome: &Outcome, keys: usize) -> Vec<f64> {
    let from = (outcome.steady_from() - 1) as usize;
    (0..keys)
        .map(|k| {
            let times = outcome.runs.iter().flat_map(|r| &r[from..]);
            median(
                times
                    .filter(|g| g.goal as usize == k)
                    .map(|g| g.iterations as f64)
                    .collect(),
            )
        })
        .collect()
}

/// Every steady-state presentation of one repetition, judged; `records`
/// says whether a success records the do-be (not under the random policy).
fn posed(rep: &[GoalRecord], (recorded, records): (&[Recorded], bool), from: usize, medians: &[f64]) -> Vec<Posed> {
    let mut last_depth = vec![None; medians.len()];
    let mut fast = vec![false; medians.len()];
    let mut out = Vec::new();
    for (i, (record, after)) in rep.iter().zip(recorded).enumerate() {
        let k = record.goal as usize;
        let time = record.iterations as f64;
        if i >= from {
            let relapse = fast[k] && time > RELAPSE_FACTOR * medians[k];
            out.push(Posed {
                record: *record,
                depth: last_depth[k],
                relapse,
            });
        }
        fast[k] |= !record.capped && time <= medians[k];
        last_depth[k] = (records && (!record.capped || last_depth[k].is_some())).then_some(after.depth);
    }
    out
}

/// The numbers of a set of presentations, and the final tips given.
fn stats(label: &str, posed: &[&Posed], final_tips: Vec<(f64, f64)>, final_depths: &[f64]) -> KeyStats {
    let n = posed.len() as f64;
    let time: f64 = posed.iter().map(|p| p.record.iterations as f64).sum();
    let relapsed: Vec<_> = posed.iter().filter(|p| p.relapse).collect();
    let relapse_time: f64 = relapsed.iter().map(|p| p.record.iterations as f64).sum();
    let depths: Vec<f64> = posed.iter().filter_map(|p| p.depth).collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    KeyStats {
        label: label.to_string(),
        presentations: posed.len() as u64,
        steady_iterations_per_goal: time / n,
        median: median(posed.iter().map(|p| p.record.iterations as f64).collect()),
        relapses: relapsed.len() as u64,
        relapse_rate: relapsed.len() as f64 / n,
        relapse_share_of_time: relapse_time / time,
        depth_when_posed: mean(&depths),
        posed_on_edge: depths.iter().filter(|d| **d < EDGE_DEPTH).count() as f64 / depths.len() as f64,
        final_depth: mean(final_depths),
        final_tips,
    }
}

impl PerKey {
    /// The report of an experiment of `preset` and its recorded do-bes.
    pub fn new(preset: &Preset, outcome: &Outcome, recorded: &[Vec<Recorded>]) -> Self {
        let keys = preset.goals.len();
        let records = preset.policy == Policy::Alvis;
        let medians = medians(outcome, keys);
        let from = (outcome.steady_from() - 1) as usize;
        let all: Vec<Posed> = outcome
            .runs
            .iter()
            .zip(recorded)
            .flat_map(|(rep, rec)| posed(rep, (rec, records), from, &medians))
            .collect();
        let finals: Vec<Vec<Recorded>> = (0..keys)
            .map(|k| {
                recorded
                    .iter()
                    .zip(&outcome.runs)
                    .filter_map(|(rec, rep)| last_of(k, rep, rec).filter(|_| records))
                    .collect()
            })
            .collect();
        let key_stats = (0..keys).map(|k| {
            let mine: Vec<&Posed> = all.iter().filter(|p| p.record.goal as usize == k).collect();
            let depths: Vec<f64> = finals[k].iter().map(|r| r.depth).collect();
            stats(
                &preset.goals.labels[k],
                &mine,
                finals[k].iter().map(|r| r.tip).collect(),
                &depths,
            )
        });
        let every: Vec<&Posed> = all.iter().collect();
        let final_depths: Vec<f64> = finals.iter().flatten().map(|r| r.depth).collect();
        Self {
            preset: preset.name.clone(),
            recording: recording(&preset.alvis),
            p_minus: preset.alvis.p_minus,
            reps: outcome.plan.reps,
            goals: outcome.plan.goals,
            seed: outcome.plan.seed,
            steady_from_goal: outcome.steady_from(),
            keys: key_stats.collect(),
            all: stats("all", &every, Vec::new(), &final_depths),
            by_depth: by_depth(&all),
        }
    }
}

/// Step 5.1's rule as the reports name it: `replace`, `inside-margin 0.5`.
fn recording(alvis: &AlvisParams) -> String {
    let name = alvis.recording.name();
    match alvis.recording {
        Recording::Replace => name.to_string(),
        Recording::InsideMargin => format!("{name} {}", alvis.record_margin),
        Recording::MoveTowards => format!("{name} {}", alvis.record_rate),
    }
}

/// The do-be of key `k` after its last presentation in a repetition.
fn last_of(k: usize, rep: &[GoalRecord], recorded: &[Recorded]) -> Option<Recorded> {
    let last = rep.iter().rposition(|g| g.goal as usize == k)?;
    Some(recorded[last])
}

fn by_depth(all: &[Posed]) -> ByDepth {
    let mut b = ByDepth::default();
    for p in all {
        let Some(depth) = p.depth else { continue };
        let relapse = u64::from(p.relapse);
        if depth < EDGE_DEPTH {
            b.on_edge += 1;
            b.on_edge_relapses += relapse;
        } else {
            b.deeper += 1;
            b.deeper_relapses += relapse;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;
    use crate::sim::lab::experiment::Plan;

    fn record((goal, iterations): (u32, u64)) -> GoalRecord {
        GoalRecord {
            goal,
            iterations,
            capped: false,
            interrupted: false,
        }
    }

    /// One repetition of `times` (key, iterations) on the first `keys` keys
    /// of `preset`, each goal's do-be left where `depth(i)` says.
    fn report(mut preset: Preset, keys: usize, times: &[(u32, u64)], depth: fn(usize) -> f64) -> PerKey {
        preset.goals.labels.truncate(keys);
        let recorded: Vec<Recorded> = (0..times.len())
            .map(|i| Recorded {
                tip: (i as f64, 0.0),
                depth: depth(i),
            })
            .collect();
        let outcome = Outcome {
            plan: Plan {
                reps: 1,
                goals: times.len() as u32,
                seed: 0,
                threads: 1,
            },
            runs: vec![times.iter().copied().map(record).collect()],
            total_iterations: times.iter().map(|t| t.1).sum(),
            wall: Duration::ZERO,
        };
        PerKey::new(&preset, &outcome, &[recorded])
    }

    fn paper() -> Preset {
        Preset::builtin("paper").unwrap()
    }

    /// Ten goals on two keys (the steady state from goal 3), each goal's
    /// do-be left at depth index / 10.
    fn two_keys() -> PerKey {
        let times = [
            (0, 4),
            (1, 50),
            (0, 6),
            (0, 4),
            (1, 20),
            (0, 80),
            (1, 30),
            (0, 5),
            (1, 400),
            (1, 25),
        ];
        report(paper(), 2, &times, |i| i as f64 / 10.0)
    }

    #[test]
    fn a_slow_goal_after_a_fast_success_is_a_relapse() {
        let r = two_keys();
        let (a, b) = (&r.keys[0], &r.keys[1]);
        // Key 1, steady: 6 4 80 5, median 5.5; 80 > 55 after the fast 4 of goal 1.
        assert_eq!((a.presentations, a.median, a.relapses), (4, 5.5, 1));
        assert_eq!(a.steady_iterations_per_goal, 95.0 / 4.0);
        assert_eq!(a.relapse_share_of_time, 80.0 / 95.0);
        // Key 2, steady: 20 30 400 25, median 27.5; 400 > 275 after the fast 20.
        assert_eq!((b.presentations, b.median, b.relapses), (4, 27.5, 1));
        assert_eq!(r.all.relapses, 2);
        assert_eq!(r.all.relapse_rate, 0.25);
    }

    #[test]
    fn depths_are_those_the_key_was_posed_with() {
        let r = two_keys();
        // Key 1 posed after goals 1, 3, 4, 6 (depths 0, .2, .3, .5); key 2 after 2, 5, 7, 9.
        assert!((r.keys[0].depth_when_posed - 0.25).abs() < 1e-12);
        assert!((r.keys[1].depth_when_posed - 0.475).abs() < 1e-12);
        assert_eq!(r.keys[0].posed_on_edge, 0.25);
        assert_eq!((r.keys[0].final_depth, r.keys[1].final_depth), (0.7, 0.9));
        assert_eq!(r.keys[1].final_tips, vec![(9.0, 0.0)]);
        let d = r.by_depth;
        assert_eq!(
            (d.on_edge, d.on_edge_relapses, d.deeper, d.deeper_relapses),
            (2, 0, 6, 2)
        );
    }

    #[test]
    fn without_a_fast_success_first_a_slow_goal_is_no_relapse() {
        // Learning 50; steady 900, 10, 12, 11: median 11.5, and 900 came before any fast success.
        let times = [(0, 50), (0, 900), (0, 10), (0, 12), (0, 11)];
        assert_eq!(report(paper(), 1, &times, |_| 0.5).all.relapses, 0);
    }

    #[test]
    fn the_random_policy_records_no_do_be() {
        let mut preset = paper();
        preset.policy = Policy::Random;
        let r = report(preset, 1, &[(0, 5), (0, 6), (0, 7), (0, 8), (0, 9)], |_| -4.0);
        assert!(r.all.depth_when_posed.is_nan() && r.keys[0].final_tips.is_empty());
        assert_eq!(r.by_depth, ByDepth::default());
    }
}
