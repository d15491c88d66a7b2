//! The sensitivity study pooled over base seeds (`sensitivity --seeds A..B`):
//! each seed's study as one run gives it, then per base the swing of each
//! parameter (highest over lowest ratio) as the mean of the seeds' own
//! swings with a 95% interval over seeds ([`crate::sim::lab::seeds`]), and
//! every point's ratio pooled the same way.

use std::fmt::Write;

use super::table::Around;
use super::{BASE, Swing, extremes, swings};
use crate::report::summary::counted;
use crate::sim::lab::experiment::Estimate;
use crate::sim::lab::seeds::{Seeds, across};

/// One base over every seed: `per_seed[i]` is seed `i`'s study of it.
pub struct Pooled<'a> {
    /// The base preset's name.
    pub name: &'a str,
    /// Per seed, that seed's points around the base.
    pub per_seed: Vec<&'a Around>,
}

/// A parameter's pooled swing: its per-seed factors and the extremes of its
/// pooled point ratios.
pub struct PooledSwing {
    /// The swing over the pooled point ratios (for the ranking's levels and
    /// the chart).
    pub of_means: Swing,
    /// The mean of the seeds' own highest / lowest, with its interval.
    pub factor: Estimate,
    /// Each seed's own highest / lowest.
    pub per_seed: Vec<f64>,
    /// The pooled ratios at its lowest and highest level.
    pub low: Estimate,
    /// See `low`.
    pub high: Estimate,
}

impl Pooled<'_> {
    /// The base's own ratio, pooled.
    pub fn base(&self) -> Estimate {
        across(&self.per_seed.iter().map(|a| a.base.ratio()).collect::<Vec<_>>())
    }

    /// Point `i`'s ratio (the rows' order, which every seed shares), pooled.
    fn point(&self, i: usize) -> Estimate {
        across(&self.per_seed.iter().map(|a| a.rows[i].ratio()).collect::<Vec<_>>())
    }

    /// The pooled ratio of `name` at `label` (the base's at [`BASE`]).
    fn at(&self, name: &str, label: &str) -> Estimate {
        let first = self.per_seed[0];
        first
            .rows
            .iter()
            .position(|m| {
                m.point
                    .levels
                    .first()
                    .is_some_and(|(n, l)| n == name && l.label == label)
            })
            .map_or_else(|| self.base(), |i| self.point(i))
    }

    /// Every parameter's pooled swing, largest pooled factor first.
    pub fn swings(&self) -> Vec<PooledSwing> {
        let own: Vec<Vec<Swing>> = self.per_seed.iter().map(|a| a.swings()).collect();
        let first = self.per_seed[0];
        let means: Vec<(String, String, f64)> = first
            .rows
            .iter()
            .enumerate()
            .filter_map(|(i, m)| {
                Some((
                    m.point.levels.first()?.0.clone(),
                    m.point.levels[0].1.label.clone(),
                    self.point(i).mean,
                ))
            })
            .collect();
        let mut out: Vec<PooledSwing> = swings(first.base.ratio(), &first.rows)
            .into_iter()
            .map(|s| {
                let values = means
                    .iter()
                    .filter(|(n, ..)| *n == s.name)
                    .map(|(_, l, v)| (l.clone(), *v))
                    .chain([(BASE.to_string(), self.base().mean)]);
                let (low, high) = extremes(values);
                let per_seed: Vec<f64> = own
                    .iter()
                    .filter_map(|sw| sw.iter().find(|x| x.name == s.name).map(Swing::factor))
                    .collect();
                PooledSwing {
                    low: self.at(&s.name, &low.0),
                    high: self.at(&s.name, &high.0),
                    of_means: Swing {
                        name: s.name,
                        low,
                        high,
                    },
                    factor: across(&per_seed),
                    per_seed,
                }
            })
            .collect();
        out.sort_by(|a, b| b.factor.mean.total_cmp(&a.factor.mean));
        out
    }
}

fn shown(e: Estimate, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", e.mean, e.ci95)
}

/// The pooled ranking around each base, then every base's per-seed swings.
pub fn markdown(bases: &[Pooled<'_>], seeds: Seeds, (reps, goals): (u32, u32)) -> String {
    let mut s = format!(
        "# What moves the steady ratio, over base seeds {seeds}\n\nThe study of `alvis-tui sensitivity` (docs/results-sensitivity.md) on each of {} base seeds, \
         {reps} repetitions x {goals} goals per point, one at a time (no grid). Pooled: the mean of the seeds' figures ± the 95% half-width over seeds \
         (Student's t, {} of freedom); \"highest / lowest\" is each seed's own swing, pooled, and ranks the parameters; lowest and highest are the \
         levels whose pooled ratio is lowest and highest.\n",
        seeds.count(),
        counted(seeds.count() - 1, "degree")
    );
    for base in bases {
        let _ = write!(
            s,
            "\nAround `{}` (ratio {}):\n\n| parameter | lowest | highest | highest / lowest |\n|---|---|---|---|\n",
            base.name,
            shown(base.base(), 3)
        );
        let swings = base.swings();
        for p in &swings {
            let _ = writeln!(
                s,
                "| `{}` | {} ({}) | {} ({}) | **{}** |",
                p.of_means.name,
                shown(p.low, 3),
                p.of_means.low.0,
                shown(p.high, 3),
                p.of_means.high.0,
                shown(p.factor, 2)
            );
        }
        let _ = write!(
            s,
            "\nhighest / lowest per seed around `{}`:\n\n| parameter |",
            base.name
        );
        for seed in seeds.iter() {
            let _ = write!(s, " seed {seed} |");
        }
        let _ = writeln!(s, "\n|---|{}", "---|".repeat(seeds.count() as usize));
        for p in &swings {
            let cells: Vec<String> = p.per_seed.iter().map(|f| format!("{f:.2}")).collect();
            let _ = writeln!(s, "| `{}` | {} |", p.of_means.name, cells.join(" | "));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::super::{Measured, Point, vary::Level};
    use super::*;
    use crate::sim::model::preset::Preset;

    fn m(level: Option<&str>, steady: f64) -> Measured {
        Measured {
            point: Point {
                levels: level
                    .map(|l| {
                        let level = Level {
                            label: l.to_string(),
                            value: l.to_string(),
                        };
                        ("alvis.k_r".to_string(), level)
                    })
                    .into_iter()
                    .collect(),
                preset: Preset::builtin("paper").unwrap(),
            },
            steady: Estimate {
                mean: steady,
                ci95: 1.0,
            },
            random: 100.0,
            capped: 0,
        }
    }

    fn around(base: f64, half: f64, double: f64) -> Around {
        Around {
            name: "paper".into(),
            base: m(None, base),
            rows: vec![m(Some("x0.5"), half), m(Some("x2"), double)],
        }
    }

    #[test]
    fn the_swing_is_each_seeds_own_pooled_and_the_levels_the_pooled_points() {
        // Seed 1: 0.2..0.8 (4x); seed 2: 0.3..0.6 (2x).
        let (a, b) = (around(50.0, 80.0, 20.0), around(40.0, 60.0, 30.0));
        let pooled = Pooled {
            name: "paper",
            per_seed: vec![&a, &b],
        };
        let swing = &pooled.swings()[0];
        assert_eq!(swing.per_seed, vec![4.0, 2.0]);
        assert_eq!(swing.factor.mean, 3.0);
        // Standard error √2/√2 = 1 over two seeds: t₁ = 12.706.
        assert!((swing.factor.ci95 - 12.706).abs() < 1e-9, "{}", swing.factor.ci95);
        assert_eq!(
            (swing.of_means.low.0.as_str(), swing.of_means.high.0.as_str()),
            ("x2", "x0.5")
        );
        assert!((swing.low.mean - 0.25).abs() < 1e-12 && (swing.high.mean - 0.7).abs() < 1e-12);
        let text = markdown(&[pooled], "1..2".parse().unwrap(), (3, 40));
        assert!(
            text.contains("| `alvis.k_r` | 0.250 ± 0.635 (x2) | 0.700 ± 1.271 (x0.5) | **3.00 ± 12.71** |"),
            "{text}"
        );
        assert!(text.contains("| `alvis.k_r` | 4.00 | 2.00 |"), "{text}");
    }
}
