//! The per-key report of the edge of the target pooled over base seeds
//! (`--per-key --seeds`, `--compare --contenders edge --seeds`): each seed's
//! report as one run gives it (its own keys' medians, its own relapses),
//! then every figure the mean of the seeds' own with its 95% interval over
//! seeds ([`crate::sim::lab::seeds`]).

use std::fmt::Write;

use serde::Serialize;

use super::per_key::{KeyStats, PerKey};
use super::per_key_table::{decimal, percent};
use crate::sim::lab::experiment::Estimate;
use crate::sim::lab::seeds::across;

/// One key (or all) over every seed. Field names are the `--json` keys.
#[derive(Clone, Debug, Serialize)]
pub struct PooledKey {
    /// The key's label, or "all".
    pub label: String,
    /// Steady-state presentations.
    pub presentations: Estimate,
    /// Steady time per goal.
    pub steady_iterations_per_goal: Estimate,
    /// The key's median time per goal.
    pub median: Estimate,
    /// Relapses.
    pub relapses: Estimate,
    /// Relapses over presentations.
    pub relapse_rate: Estimate,
    /// Steady time spent in relapses.
    pub relapse_share_of_time: Estimate,
    /// Mean depth of the recorded tip when posed.
    pub depth_when_posed: Estimate,
    /// Share posed with the tip on the edge.
    pub posed_on_edge: Estimate,
    /// Mean depth at the end of each run.
    pub final_depth: Estimate,
    /// The relapse rate of presentations posed on the edge (all keys only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on_edge_relapse_rate: Option<Estimate>,
    /// The relapse rate of presentations posed deeper (all keys only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub deeper_relapse_rate: Option<Estimate>,
}

/// Every key of the seeds' reports pooled, then all keys together.
pub fn pooled(seeds: &[&PerKey]) -> Vec<PooledKey> {
    let keys = seeds.first().map_or(0, |r| r.keys.len());
    let mut out: Vec<PooledKey> = (0..keys).map(|k| key(seeds, &|r| &r.keys[k])).collect();
    let mut all = key(seeds, &|r| &r.all);
    let share = |n: fn(&PerKey) -> (u64, u64)| {
        across(
            &seeds
                .iter()
                .map(|r| n(r))
                .map(|(a, b)| a as f64 / b as f64)
                .collect::<Vec<_>>(),
        )
    };
    all.on_edge_relapse_rate = Some(share(|r| (r.by_depth.on_edge_relapses, r.by_depth.on_edge)));
    all.deeper_relapse_rate = Some(share(|r| (r.by_depth.deeper_relapses, r.by_depth.deeper)));
    out.push(all);
    out
}

fn key(seeds: &[&PerKey], of: &dyn Fn(&PerKey) -> &KeyStats) -> PooledKey {
    let pool = |f: fn(&KeyStats) -> f64| across(&seeds.iter().map(|r| f(of(r))).collect::<Vec<_>>());
    PooledKey {
        label: seeds.first().map_or_else(String::new, |r| of(r).label.clone()),
        presentations: pool(|s| s.presentations as f64),
        steady_iterations_per_goal: pool(|s| s.steady_iterations_per_goal),
        median: pool(|s| s.median),
        relapses: pool(|s| s.relapses as f64),
        relapse_rate: pool(|s| s.relapse_rate),
        relapse_share_of_time: pool(|s| s.relapse_share_of_time),
        depth_when_posed: pool(|s| s.depth_when_posed),
        posed_on_edge: pool(|s| s.posed_on_edge),
        final_depth: pool(|s| s.final_depth),
        on_edge_relapse_rate: None,
        deeper_relapse_rate: None,
    }
}

/// The pooled report as a Markdown table, a row per key and one for all,
/// then the relapses by depth.
pub fn markdown(keys: &[PooledKey]) -> String {
    let mut out = String::from(
        "| key | goals | steady per goal | median | relapses | relapse rate | time in relapses | depth when posed | posed on the edge | final depth |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for k in keys {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            k.label,
            decimal_across(k.presentations, 0),
            decimal_across(k.steady_iterations_per_goal, 1),
            decimal_across(k.median, 1),
            decimal_across(k.relapses, 0),
            percent_across(k.relapse_rate),
            percent_across(k.relapse_share_of_time),
            decimal_across(k.depth_when_posed, 2),
            percent_across(k.posed_on_edge),
            decimal_across(k.final_depth, 2)
        );
    }
    if let Some(all) = keys.last()
        && let (Some(edge), Some(deeper)) = (all.on_edge_relapse_rate, all.deeper_relapse_rate)
    {
        let _ = writeln!(
            out,
            "\nRelapses of goals posed with the recorded tip on the edge: {}; deeper: {}.",
            percent_across(edge),
            percent_across(deeper)
        );
    }
    out
}

/// The pooled report as CSV: each figure's mean and half-width.
pub fn csv(keys: &[PooledKey]) -> String {
    let names = [
        "presentations",
        "steady",
        "median",
        "relapses",
        "relapse_rate",
        "relapse_share_of_time",
        "depth_when_posed",
        "posed_on_edge",
        "final_depth",
    ];
    let mut out = String::from("key");
    for n in names {
        let _ = write!(out, ",{n}_mean,{n}_ci95");
    }
    out.push('\n');
    for k in keys {
        let _ = write!(out, "{}", k.label);
        for e in [
            k.presentations,
            k.steady_iterations_per_goal,
            k.median,
            k.relapses,
            k.relapse_rate,
            k.relapse_share_of_time,
            k.depth_when_posed,
            k.posed_on_edge,
            k.final_depth,
        ] {
            let _ = write!(out, ",{:.5},{:.5}", e.mean, e.ci95);
        }
        out.push('\n');
    }
    out
}

/// An estimate of a share as `mean% ± half-width`, a dash for none.
fn percent_across(e: Estimate) -> String {
    if e.mean.is_nan() {
        "-".to_string()
    } else {
        format!("{} ± {:.1}", percent(e.mean), 100.0 * e.ci95)
    }
}

/// An estimate as `mean ± half-width` to `places` places, a dash for none.
fn decimal_across(e: Estimate, places: usize) -> String {
    if e.mean.is_nan() {
        "-".to_string()
    } else {
        format!("{} ± {:.places$}", decimal(e.mean, places), e.ci95)
    }
}

/// [`super::per_key_table::comparison`] pooled over base seeds: each contender's reports, one a
/// seed, and every figure the mean of the seeds' own with its 95% interval
/// over seeds ([`crate::sim::lab::seeds`]).
pub fn comparison(rows: &[(&str, Vec<&PerKey>)]) -> String {
    let mut out = String::from(
        "| run | relapses | relapse rate | time in relapses | depth when posed | posed on the edge | final depth |\n|---|---|---|---|---|---|---|\n",
    );
    for (name, seeds) in rows {
        let of = |f: &dyn Fn(&KeyStats) -> f64| across(&seeds.iter().map(|r| f(&r.all)).collect::<Vec<_>>());
        let _ = writeln!(
            out,
            "| {name} | {} | {} | {} | {} | {} | {} |",
            decimal_across(of(&|a| a.relapses as f64), 0),
            percent_across(of(&|a| a.relapse_rate)),
            percent_across(of(&|a| a.relapse_share_of_time)),
            decimal_across(of(&|a| a.depth_when_posed), 2),
            percent_across(of(&|a| a.posed_on_edge)),
            decimal_across(of(&|a| a.final_depth), 2)
        );
    }
    out.push_str("\nSteady time per goal (relapse rate) per key, each pooled over seeds:\n\n| key |");
    for (name, _) in rows {
        let _ = write!(out, " {name} |");
    }
    let _ = writeln!(out, "\n|---|{}", "---|".repeat(rows.len()));
    let keys = rows.first().and_then(|(_, s)| s.first()).map_or(0, |r| r.keys.len());
    for k in 0..keys {
        let _ = write!(out, "| {} |", rows[0].1[0].keys[k].label);
        for (_, seeds) in rows {
            let of = |f: &dyn Fn(&KeyStats) -> f64| across(&seeds.iter().map(|r| f(&r.keys[k])).collect::<Vec<_>>());
            let _ = write!(
                out,
                " {} ({}) |",
                decimal_across(of(&|s| s.steady_iterations_per_goal), 1),
                percent_across(of(&|s| s.relapse_rate))
            );
        }
        out.push('\n');
    }
    out
}
