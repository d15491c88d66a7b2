//! Curves and figures pooled over base seeds (`--seeds A..B`): per goal or
//! per bin, the mean of the seeds' own means with the 95% half-width over
//! seeds ([`crate::sim::lab::seeds`]), so a band says how far the curve
//! moves on another seed, as the pooled headline does.

use serde::Serialize;

use super::svg;
use crate::sim::lab::experiment::{Estimate, Outcome};
use crate::sim::lab::seeds::{Seeds, across};

/// Per goal number, the seeds' mean times pooled.
pub fn curve(per_seed: &[&Outcome]) -> Vec<Estimate> {
    let curves: Vec<Vec<Estimate>> = per_seed.iter().map(|o| o.curve()).collect();
    pool(&curves, |e| *e)
}

/// [`Outcome::binned`] of each seed, pooled bin by bin.
pub fn binned(per_seed: &[&Outcome], width: u32) -> Vec<(u32, Estimate)> {
    let bins: Vec<Vec<(u32, Estimate)>> = per_seed.iter().map(|o| o.binned(width)).collect();
    let pooled = pool(&bins, |(_, e)| *e);
    bins.first().map_or_else(Vec::new, |first| {
        first.iter().zip(pooled).map(|((end, _), e)| (*end, e)).collect()
    })
}

/// Element `i` of every seed's sequence, its means pooled.
fn pool<T>(per_seed: &[Vec<T>], estimate: impl Fn(&T) -> Estimate) -> Vec<Estimate> {
    let len = per_seed.iter().map(Vec::len).min().unwrap_or(0);
    (0..len)
        .map(|i| across(&per_seed.iter().map(|s| estimate(&s[i]).mean).collect::<Vec<_>>()))
        .collect()
}

/// Figure 7 pooled over seeds: the pooled curve (binned by ten goals, its
/// band over seeds) and the random baseline's pooled mean as a level.
pub fn figure7(what: &str, seeds: Seeds, per_seed: &[&Outcome], random: Estimate) -> String {
    let (reps, goals) = per_seed.first().map_or((0, 0), |o| (o.plan.reps, o.plan.goals));
    let points = binned(per_seed, 10);
    let label = format!("{what}, seeds {seeds}");
    let level_label = format!("random, same seeds: {:.0}", random.mean);
    let title = format!(
        "Average time per goal, {} seeds x {reps} runs (band: 95% over seeds)",
        seeds.count()
    );
    svg::figure7(
        &title,
        goals,
        &[svg::Series {
            label: &label,
            points: &points,
        }],
        &[svg::Level {
            label: &level_label,
            value: random.mean,
        }],
    )
}

/// A figure pooled over seeds, with each seed's own, as JSON.
#[derive(Serialize)]
pub struct PerSeed<T: Serialize> {
    /// The base seed.
    pub seed: u64,
    /// That seed's figures, as a single run gives them.
    #[serde(flatten)]
    pub figures: T,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::lab::experiment::{Plan, Ran};
    use crate::sim::model::run::GoalRecord;

    fn outcome(times: &[&[u64]]) -> Outcome {
        let record = |(i, t): (usize, &u64)| GoalRecord {
            goal: i as u32,
            iterations: *t,
            capped: false,
            interrupted: false,
        };
        let runs: Vec<Vec<GoalRecord>> = times
            .iter()
            .map(|r| r.iter().enumerate().map(record).collect())
            .collect();
        let plan = Plan {
            reps: runs.len() as u32,
            goals: times[0].len() as u32,
            seed: 1,
            threads: 1,
        };
        let ran = Ran {
            results: runs.into_iter().map(|r| (r, 0)).collect(),
            threads: 1,
            wall: std::time::Duration::ZERO,
        };
        Outcome::new(plan, ran)
    }

    #[test]
    fn a_pooled_point_is_the_mean_of_the_seeds_means_with_their_spread() {
        // Seed means per goal: (10, 30) and (20, 50).
        let (a, b) = (outcome(&[&[5, 20], &[15, 40]]), outcome(&[&[20, 50], &[20, 50]]));
        let c = curve(&[&a, &b]);
        assert_eq!((c[0].mean, c[1].mean), (15.0, 40.0));
        // Two seeds 10 apart: standard error 5, t₁ = 12.706.
        assert!((c[0].ci95 - 12.706 * 5.0).abs() < 1e-9, "{:?}", c[0]);
        let bins = binned(&[&a, &b], 2);
        assert_eq!(bins.len(), 1);
        assert_eq!((bins[0].0, bins[0].1.mean), (2, 27.5));
    }
}
