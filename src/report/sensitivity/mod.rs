//! The sensitivity study (docs/results-sensitivity.md): which of the values the
//! paper leaves open move Figure 7's steady ratio, steady time per goal over
//! the random baseline, most. Each parameter is varied one at a time around
//! a base preset, then a coarse grid covers the two that move it most.
//!
//! A point's ratio is ALVIS's steady state (goals 101-500 of 500) over the
//! random baseline's mean time per goal, the baseline re-run at the same
//! point on the same seeds: `q` and the segment lengths change the random
//! walk too, and for every other parameter the re-run costs little.

pub mod pooled;
pub mod table;
pub mod tornado;
pub mod vary;

use crate::sim::lab::experiment::{Estimate, Outcome, Plan};
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;

use super::sweep::{self, Axis};
use vary::Level;

/// The nine parameters of the study and their values, as `--vary` takes
/// them: factors of the base value, counts as values.
pub const DEFAULT_VARY: &[&str] = &[
    "alvis.k_r=x0.25,x0.5,x2,x4",
    "alvis.q=x0.5,x0.75,x1.5,x2",
    "alvis.eta=x0.25,x0.5,x1.5,x2",
    "alvis.p_plus=x0.25,x0.5,x2,x4",
    "alvis.p_minus=x0.25,x0.5,x2,x4",
    "alvis.m=1,2,8,16",
    "alvis.xi=x0.25,x0.5,x2,x4",
    "alvis.init_weight_scale=x0.25,x0.5,x2,x4",
    "robot.segment_lengths=x0.8,x0.9,x1.1,x1.25",
];

/// The label of the base value in every table and plot.
pub const BASE: &str = "x1";

/// One point of the study: a base preset with some parameters changed.
#[derive(Clone, Debug)]
pub struct Point {
    /// The level of each changed parameter, as `(name, level)`.
    pub levels: Vec<(String, Level)>,
    /// The preset that runs.
    pub preset: Preset,
}

/// A point and what it measured.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The point.
    pub point: Point,
    /// ALVIS's steady-state time per goal.
    pub steady: Estimate,
    /// The random baseline's mean time per goal at this point.
    pub random: f64,
    /// ALVIS's goals abandoned at the cap.
    pub capped: u64,
}

impl Measured {
    /// Steady time per goal over the random baseline at the same point.
    pub fn ratio(&self) -> f64 {
        ratio(self.steady.mean, self.random)
    }
}

/// The steady ratio (module docs).
pub fn ratio(steady: f64, random: f64) -> f64 {
    steady / random
}

/// The points of one parameter's values around `base`, its base value
/// first among them.
pub fn one_at_a_time(base: &Preset, axis: &Axis) -> Result<Vec<Point>, crate::sim::model::error::FieldError> {
    let (resolved, levels) = vary::resolved(base, axis)?;
    let presets = sweep::presets(base, &[resolved])?;
    Ok(presets
        .into_iter()
        .zip(levels)
        .map(|((_, preset), level)| Point {
            levels: vec![(axis.name.clone(), level)],
            preset,
        })
        .collect())
}

/// The base preset itself, as a point.
pub fn base_point(base: &Preset) -> Point {
    Point {
        levels: Vec::new(),
        preset: base.clone(),
    }
}

/// Every combination of two parameters' values (each with its base value).
pub fn grid(base: &Preset, a: &Axis, b: &Axis) -> Result<Vec<Point>, crate::sim::model::error::FieldError> {
    let with_base = |axis: &Axis| -> Result<Axis, crate::sim::model::error::FieldError> {
        let values = std::iter::once(BASE.to_string()).chain(axis.values.iter().cloned());
        let mut levels = vary::levels(
            base,
            &Axis {
                name: axis.name.clone(),
                values: values.collect(),
            },
        )?;
        levels.sort_by(|x, y| vary::magnitude(&x.value).total_cmp(&vary::magnitude(&y.value)));
        Ok(Axis {
            name: axis.name.clone(),
            values: levels.into_iter().map(|l| l.label).collect(),
        })
    };
    let (a, b) = (with_base(a)?, with_base(b)?);
    let (ra, la) = vary::resolved(base, &a)?;
    let (rb, lb) = vary::resolved(base, &b)?;
    let presets = sweep::presets(base, &[ra, rb])?;
    let pairs = la.iter().flat_map(|x| lb.iter().map(move |y| (x.clone(), y.clone())));
    Ok(presets
        .into_iter()
        .zip(pairs)
        .map(|((_, preset), (x, y))| Point {
            levels: vec![(a.name.clone(), x), (b.name.clone(), y)],
            preset,
        })
        .collect())
}

/// Run every point with ALVIS and with the random policy on the same plan,
/// all on one pool. `tick(done, total)` hears the goals done.
pub fn measure(points: Vec<Point>, net: &FkNet, plan: Plan, tick: &mut dyn FnMut(u64, u64)) -> Vec<Measured> {
    let twin = |p: &Point, policy: Policy| {
        (
            Vec::new(),
            Preset {
                policy,
                ..p.preset.clone()
            },
        )
    };
    let runs: Vec<(Vec<String>, Preset)> = points
        .iter()
        .map(|p| twin(p, Policy::Alvis))
        .chain(points.iter().map(|p| twin(p, Policy::Random)))
        .collect();
    let outcomes = sweep::outcomes(&runs, net, plan, tick);
    let (alvis, random) = outcomes.split_at(points.len());
    points
        .into_iter()
        .zip(alvis.iter().zip(random))
        .map(|(point, (a, r))| measured(point, a, r))
        .collect()
}

fn measured(point: Point, alvis: &Outcome, random: &Outcome) -> Measured {
    let goals = alvis.plan.goals;
    Measured {
        point,
        steady: alvis.mean_between(alvis.steady_from(), goals),
        random: random.mean_between(1, goals).mean,
        capped: alvis.capped_goals(),
    }
}

/// How far one parameter moves the ratio around one base.
#[derive(Clone, Debug, PartialEq)]
pub struct Swing {
    /// The parameter's `--set` name.
    pub name: String,
    /// The lowest ratio and the level that gave it.
    pub low: (String, f64),
    /// The highest ratio and the level that gave it.
    pub high: (String, f64),
}

impl Swing {
    /// Highest over lowest ratio: the measure parameters are ranked by, since
    /// the ratios of different bases differ by orders of magnitude.
    pub fn factor(&self) -> f64 {
        self.high.1 / self.low.1
    }
}

/// The swing of each parameter (the base ratio counted as one of its
/// values), largest first. `rows` are one base's points.
pub fn swings(base_ratio: f64, rows: &[Measured]) -> Vec<Swing> {
    let mut names: Vec<&str> = rows
        .iter()
        .filter_map(|m| m.point.levels.first().map(|(n, _)| n.as_str()))
        .collect();
    names.dedup();
    let mut out: Vec<Swing> = names
        .into_iter()
        .map(|name| {
            let values = rows
                .iter()
                .filter(|m| m.point.levels.len() == 1 && m.point.levels[0].0 == name)
                .map(|m| (m.point.levels[0].1.label.clone(), m.ratio()))
                .chain(std::iter::once((BASE.to_string(), base_ratio)));
            let (low, high) = extremes(values);
            Swing {
                name: name.to_string(),
                low,
                high,
            }
        })
        .collect();
    out.sort_by(|a, b| b.factor().total_cmp(&a.factor()));
    out
}

/// The lowest and highest of labelled values (the first on a tie).
fn extremes(values: impl Iterator<Item = (String, f64)>) -> ((String, f64), (String, f64)) {
    let mut low = (String::new(), f64::INFINITY);
    let mut high = (String::new(), f64::NEG_INFINITY);
    for (label, v) in values {
        if v < low.1 {
            low = (label.clone(), v);
        }
        if v > high.1 {
            high = (label, v);
        }
    }
    (low, high)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(name: &str, label: &str, steady: f64, random: f64) -> Measured {
        Measured {
            point: Point {
                levels: vec![(
                    name.into(),
                    Level {
                        label: label.into(),
                        value: label.into(),
                    },
                )],
                preset: Preset::builtin("paper").unwrap(),
            },
            steady: Estimate {
                mean: steady,
                ci95: 0.0,
            },
            random,
            capped: 0,
        }
    }

    #[test]
    fn the_ratio_is_over_the_random_baseline_at_the_same_point() {
        // 300 steady against a baseline of 500 re-run at the point: 0.6,
        // whatever the base's baseline was.
        assert_eq!(row("a", "x2", 300.0, 500.0).ratio(), 0.6);
        assert_eq!(ratio(150.0, 600.0), 0.25);
    }

    #[test]
    fn swings_rank_parameters_by_highest_over_lowest() {
        let rows = [
            row("a", "x0.5", 120.0, 400.0), // 0.3
            row("a", "x2", 360.0, 400.0),   // 0.9
            row("b", "1", 240.0, 400.0),    // 0.6
            row("b", "8", 800.0, 400.0),    // 2.0
        ];
        let s = swings(0.5, &rows);
        assert_eq!(s.len(), 2);
        // b: 0.5 (the base) to 2.0, four-fold; a: 0.3 to 0.9, three-fold.
        assert_eq!(s[0].name, "b");
        assert_eq!(s[0].low, (BASE.to_string(), 0.5));
        assert_eq!(s[0].high, ("8".to_string(), 2.0));
        assert!((s[0].factor() - 4.0).abs() < 1e-12);
        assert_eq!(s[1].low.0, "x0.5");
        assert!((s[1].factor() - 3.0).abs() < 1e-12);
    }

    #[test]
    fn the_grid_covers_both_axes_with_their_base_values() {
        let paper = Preset::builtin("paper").unwrap();
        let a: Axis = "alvis.k_r=x0.5,x2".parse().unwrap();
        let b: Axis = "alvis.m=2".parse().unwrap();
        let points = grid(&paper, &a, &b).unwrap();
        assert_eq!(points.len(), 3 * 2);
        // In increasing order of value: k_r 0.5, 1, 2; m 2, 4.
        assert_eq!(points[0].levels[0].1.label, "x0.5");
        assert_eq!(points[3].preset.alvis, paper.alvis);
        let last = &points[5].preset.alvis;
        assert_eq!((last.k_r, last.m), (2.0, 4));
        assert_eq!(points[4].preset.alvis.m, 2);
        assert_eq!(points[5].levels[0].1.label, "x2");
        let ones = one_at_a_time(&paper, &a).unwrap();
        assert_eq!(ones.iter().map(|p| p.preset.alvis.k_r).collect::<Vec<_>>(), [0.5, 2.0]);
    }
}
