//! The per-key report of the edge of the target as text, CSV and, for a
//! comparison of recording rules, one table of every contender's relapses
//! and one of their per-key times.

use std::fmt::Write;

use super::per_key::{EDGE_DEPTH, KeyStats, PerKey, RELAPSE_FACTOR};
use super::summary::counted;

/// A share as a percentage; a dash where there is nothing to share (no
/// do-be recorded under the random policy). No "-0.0%": a share is never
/// below nothing.
pub(super) fn percent(v: f64) -> String {
    if v.is_nan() {
        "-".to_string()
    } else {
        format!("{:.1}%", (100.0 * v).max(0.0) + 0.0)
    }
}

/// `v` to `places` places, or a dash where there is none (a key never
/// posed has no time per goal, a do-be never recorded no depth).
pub(super) fn decimal(v: f64, places: usize) -> String {
    if v.is_nan() {
        "-".to_string()
    } else {
        format!("{v:.places$}")
    }
}

fn depth(v: f64) -> String {
    decimal(v, 2)
}

fn text_row(s: &KeyStats) -> String {
    format!(
        "  {:<5} {:>6} {:>9} {:>7} {:>8} {:>7} {:>8} {:>8} {:>8} {:>8}\n",
        s.label,
        s.presentations,
        decimal(s.steady_iterations_per_goal, 1),
        decimal(s.median, 1),
        s.relapses,
        percent(s.relapse_rate),
        percent(s.relapse_share_of_time),
        depth(s.depth_when_posed),
        percent(s.posed_on_edge),
        depth(s.final_depth)
    )
}

/// The definition of a relapse and of the edge, as the reports print it.
pub fn definitions() -> String {
    format!(
        "relapse: a steady-state goal taking more than {RELAPSE_FACTOR}x its key's median, in a repetition \
         that had achieved that key within its median before.\ndepth: how far inside its key the do-be's \
         recorded tip lies (1 centre, 0 edge); on the edge: depth below {EDGE_DEPTH}.\n"
    )
}

/// The report for people.
pub fn text(r: &PerKey) -> String {
    let mut out = format!(
        "per key, preset '{}' (recording {}, p_minus {}): {} x {}, seed {}; steady state goals {}-{}\n\n",
        r.preset,
        r.recording,
        r.p_minus,
        counted(u64::from(r.reps), "repetition"),
        counted(u64::from(r.goals), "goal"),
        r.seed,
        r.steady_from_goal,
        r.goals
    );
    out.push_str("  key    goals  per goal  median relapses    rate  of time    depth  on edge    final\n");
    for s in r.keys.iter().chain([&r.all]) {
        out.push_str(&text_row(s));
    }
    let d = &r.by_depth;
    let rate = |n: u64, of: u64| percent(n as f64 / of as f64);
    let _ = writeln!(
        out,
        "\nrelapses posed with the recorded tip on the edge: {} ({} of {}); deeper: {} ({} of {})",
        rate(d.on_edge_relapses, d.on_edge),
        d.on_edge_relapses,
        d.on_edge,
        rate(d.deeper_relapses, d.deeper),
        d.deeper_relapses,
        d.deeper
    );
    out.push_str(&definitions());
    out
}

/// The report as CSV, a row per key and one for all.
pub fn csv(r: &PerKey) -> String {
    let mut out = String::from(
        "key,presentations,steady,median,relapses,relapse_rate,relapse_share_of_time,depth_when_posed,posed_on_edge,final_depth\n",
    );
    for s in r.keys.iter().chain([&r.all]) {
        let _ = writeln!(
            out,
            "{},{},{:.3},{:.1},{},{:.5},{:.5},{:.4},{:.4},{:.4}",
            s.label,
            s.presentations,
            s.steady_iterations_per_goal,
            s.median,
            s.relapses,
            s.relapse_rate,
            s.relapse_share_of_time,
            s.depth_when_posed,
            s.posed_on_edge,
            s.final_depth
        );
    }
    out
}

/// A comparison of contenders: their relapses and depths, then each key's
/// steady time per goal (and relapse rate) under each.
pub fn comparison(rows: &[(&str, &PerKey)]) -> String {
    let mut out = String::from(
        "| run | relapses | relapse rate | time in relapses | depth when posed | posed on the edge | final depth |\n|---|---|---|---|---|---|---|\n",
    );
    for (name, r) in rows {
        let a = &r.all;
        let _ = writeln!(
            out,
            "| {name} | {} | {} | {} | {:.2} | {} | {:.2} |",
            a.relapses,
            percent(a.relapse_rate),
            percent(a.relapse_share_of_time),
            a.depth_when_posed,
            percent(a.posed_on_edge),
            a.final_depth
        );
    }
    out.push_str("\nSteady time per goal (relapse rate) per key:\n\n| key |");
    for (name, _) in rows {
        let _ = write!(out, " {name} |");
    }
    let _ = writeln!(out, "\n|---|{}", "---|".repeat(rows.len()));
    let keys = rows.first().map_or(0, |(_, r)| r.keys.len());
    for k in 0..keys {
        let _ = write!(out, "| {} |", rows[0].1.keys[k].label);
        for (_, r) in rows {
            let s = &r.keys[k];
            let _ = write!(
                out,
                " {:.1} ({}) |",
                s.steady_iterations_per_goal,
                percent(s.relapse_rate)
            );
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_is_a_dash_and_no_share_is_negative() {
        assert_eq!(percent(-0.0), "0.0%");
        assert_eq!(percent(0.25), "25.0%");
        assert_eq!(percent(f64::NAN), "-");
        assert_eq!(decimal(f64::NAN, 1), "-");
        assert_eq!(decimal(933.0, 1), "933.0");
    }
}
