//! Parameter sweeps: the same experiment over the Cartesian product of
//! `--set` values, as a Markdown table. This is how the open values of the
//! presets were chosen.

use std::fmt::Write;

use crate::sim::lab::experiment::{self, Outcome, Plan, Ran};
use crate::sim::model::error::FieldError;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;

use super::summary::Summary;

/// One axis of the grid: a parameter name and its values.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// A `--set` name.
    pub name: String,
    /// The values to try.
    pub values: Vec<String>,
}

impl std::str::FromStr for Axis {
    type Err = String;

    /// `name=v1,v2,v3`.
    fn from_str(s: &str) -> Result<Self, String> {
        let (name, values) = s.split_once('=').ok_or("expected name=v1,v2,...")?;
        let values: Vec<String> = values
            .split(',')
            .map(|v| v.trim().to_string())
            .filter(|v| !v.is_empty())
            .collect();
        if values.is_empty() {
            return Err(format!("{name}: no values"));
        }
        Ok(Self {
            name: name.trim().to_string(),
            values,
        })
    }
}

/// Every combination of the axes' values, as `name=value` lists: the
/// order [`Grid::point`] numbers them in, made all at once.
#[cfg(test)]
fn combinations(axes: &[Axis]) -> Vec<Vec<String>> {
    axes.iter().fold(vec![Vec::new()], |acc, axis| {
        acc.iter()
            .flat_map(|prefix| {
                axis.values.iter().map(move |v| {
                    let mut next = prefix.clone();
                    next.push(format!("{}={v}", axis.name));
                    next
                })
            })
            .collect()
    })
}

/// Fields a grid point cannot vary, and why: the experiment takes them
/// from the base preset once, so a row labelled with another value would
/// have run the base one.
const NOT_AXES: [(&str, &str); 2] = [
    (
        "seed",
        "cannot be a grid axis: every point runs the same repetitions from the base seed (--seed); run one sweep per seed",
    ),
    (
        "network",
        "cannot be a grid axis: the network is loaded once for the whole sweep; run one sweep per network",
    ),
];

/// Refuse an axis that would not vary the run as its rows say.
fn check_axis(axis: &Axis) -> Result<(), FieldError> {
    match NOT_AXES.iter().find(|(name, _)| *name == axis.name) {
        Some((name, why)) => Err(FieldError::new(*name, *why)),
        None => Ok(()),
    }
}

/// The most units (point, repetition) a plan may have: counters stay exact
/// in a float (the README's ranges).
pub const MOST_UNITS: u64 = 1 << 53;

/// The most points a grid may have: a shard file numbers them in 32 bits.
const MOST_POINTS: u64 = u32::MAX as u64;

/// A grid of points, enumerated on demand: its size is known at once and a
/// point is made only when asked for, so a shard of a huge sweep costs what
/// its share costs. Point `i` is the `i`-th of [`combinations`] (the last
/// axis varies fastest).
#[derive(Clone, Copy, Debug)]
pub struct Grid<'a> {
    base: &'a Preset,
    axes: &'a [Axis],
    len: u64,
}

impl<'a> Grid<'a> {
    /// The grid of `axes` over `base`: every axis one that varies what its
    /// rows say, and at most 2^32 - 1 points.
    pub fn new(base: &'a Preset, axes: &'a [Axis]) -> Result<Self, FieldError> {
        axes.iter().try_for_each(check_axis)?;
        let len = axes
            .iter()
            .try_fold(1u64, |n, a| n.checked_mul(a.values.len() as u64))
            .filter(|&n| n <= MOST_POINTS)
            .ok_or_else(|| FieldError::new("--grid", "has more points than a sweep can number (2^32 - 1)"))?;
        Ok(Self { base, axes, len })
    }

    /// How many points.
    pub fn len(&self) -> u64 {
        self.len
    }

    /// The preset every point varies.
    pub fn base(&self) -> &'a Preset {
        self.base
    }

    /// Point `i`'s assignments and preset (`--set`'s checks on each).
    pub fn point(&self, mut i: u64) -> Result<(Vec<String>, Preset), FieldError> {
        let mut assignments = vec![String::new(); self.axes.len()];
        for (slot, axis) in assignments.iter_mut().zip(self.axes).rev() {
            let n = axis.values.len() as u64;
            *slot = format!("{}={}", axis.name, axis.values[(i % n) as usize]);
            i /= n;
        }
        let mut preset = self.base.clone();
        for a in &assignments {
            preset.set(a)?;
        }
        Ok((assignments, preset))
    }
}

/// Check that every combination makes a valid preset before anything runs,
/// and that every axis varies what its rows say.
pub fn presets(base: &Preset, axes: &[Axis]) -> Result<Vec<(Vec<String>, Preset)>, FieldError> {
    let grid = Grid::new(base, axes)?;
    (0..grid.len()).map(|i| grid.point(i)).collect()
}

/// Every (grid point, repetition) of a sweep as a job, point-major: unit
/// `point · reps + rep` is `points[point]` with the repetition's seed.
pub fn jobs(points: &[(Vec<String>, Preset)], plan: &Plan) -> Vec<Preset> {
    points
        .iter()
        .flat_map(|(_, preset)| experiment::jobs(preset, plan))
        .collect()
}

/// Run every point's repetitions together on one pool (no point waits for
/// another's slowest repetition) and return the table. `tick(done, total)`
/// hears the goals done.
pub fn run(
    points: &[(Vec<String>, Preset)],
    net: &FkNet,
    plan: Plan,
    axes: &[Axis],
    tick: &mut dyn FnMut(u64, u64),
) -> String {
    table(points, &outcomes(points, net, plan, tick), axes)
}

/// Every point's outcome, in point order, from one pool (as [`run`]).
pub fn outcomes(
    points: &[(Vec<String>, Preset)],
    net: &FkNet,
    plan: Plan,
    tick: &mut dyn FnMut(u64, u64),
) -> Vec<Outcome> {
    let ran = experiment::run_jobs(&jobs(points, &plan), net, plan.goals, plan.threads, tick);
    let mut results = ran.results.into_iter();
    points
        .iter()
        .map(|_| {
            let reps = results.by_ref().take(plan.reps as usize).collect();
            Outcome::new(
                plan,
                Ran {
                    results: reps,
                    threads: ran.threads,
                    wall: ran.wall,
                },
            )
        })
        .collect()
}

/// The Markdown table: a row per grid point.
pub fn table(points: &[(Vec<String>, Preset)], outcomes: &[Outcome], axes: &[Axis]) -> String {
    let mut header: Vec<String> = axes.iter().map(|a| a.name.clone()).collect();
    header.extend([
        "mean".into(),
        "steady".into(),
        "± 95%".into(),
        "capped".into(),
        "steady / random".into(),
    ]);
    let mut table = format!("| {} |\n|{}\n", header.join(" | "), "---|".repeat(header.len()));
    for ((assignments, preset), outcome) in points.iter().zip(outcomes) {
        let s = Summary::new(preset, outcome);
        let mut cells: Vec<String> = assignments
            .iter()
            .map(|a| a.split_once('=').map_or(a.clone(), |(_, v)| v.to_string()))
            .collect();
        cells.extend([
            format!("{:.1}", s.mean_iterations_per_goal),
            format!("{:.1}", s.steady_iterations_per_goal),
            format!("{:.1}", s.steady_ci95),
            s.capped_goals.to_string(),
            format!("{:.3}", s.steady_over_random),
        ]);
        let _ = writeln!(table, "| {} |", cells.join(" | "));
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_is_the_cartesian_product() {
        let axes: Vec<Axis> = ["a=1,2".parse().unwrap(), "b=x,y,z".parse().unwrap()].into();
        let combos = combinations(&axes);
        assert_eq!(combos.len(), 6);
        assert_eq!(combos[0], ["a=1", "b=x"]);
        assert_eq!(combos[5], ["a=2", "b=z"]);
        assert!("nothing".parse::<Axis>().is_err());
        assert!("a=".parse::<Axis>().is_err());
    }

    #[test]
    fn a_grid_numbers_its_points_as_the_product_without_making_them() {
        let base = Preset::builtin("paper").unwrap();
        let axes: Vec<Axis> = ["alvis.k_r=1,2".parse().unwrap(), "alvis.q=0.1,0.2,0.3".parse().unwrap()].into();
        let grid = Grid::new(&base, &axes).unwrap();
        assert_eq!(grid.len(), 6);
        for (i, combo) in combinations(&axes).iter().enumerate() {
            let (assignments, preset) = grid.point(i as u64).unwrap();
            assert_eq!(&assignments, combo);
            assert_eq!(preset.alvis.k_r, if i < 3 { 1.0 } else { 2.0 });
        }
        // Four axes of a hundred values: numbered at once, never made.
        let values = (1..=100).map(|v| format!("0.{v:03}")).collect::<Vec<_>>().join(",");
        let huge: Vec<Axis> = (0..4).map(|_| format!("alvis.q={values}").parse().unwrap()).collect();
        assert_eq!(Grid::new(&base, &huge).unwrap().len(), 100_000_000);
        let too_many: Vec<Axis> = (0..5).map(|_| format!("alvis.q={values}").parse().unwrap()).collect();
        assert!(Grid::new(&base, &too_many).is_err(), "10^10 points cannot be numbered");
    }
}
