//! `--seeds A..B` on `--headless`, `--headless --generalise`,
//! `--headless --compare` and `--headless --per-key`: the experiment once per base seed, each seed's
//! headline figures as one run gives them, and their mean with a 95%
//! interval over seeds (see [`crate::sim::lab::seeds`] for why over seeds).

mod compare;
mod experiment;
mod generalise;
mod per_key;

pub(crate) use compare::compare;
pub(crate) use experiment::experiment;
pub(crate) use generalise::generalise;
pub(crate) use per_key::per_key;

use std::path::Path;

use crate::report::summary::counted;
use crate::setup::Setup;
use crate::sim::lab::experiment::Estimate;
use crate::sim::lab::seeds::Seeds;

/// `setup` with base seed `seed`.
fn on_seed(setup: &Setup, seed: u64) -> Setup {
    let mut s = setup.clone();
    s.preset.seed = seed;
    s
}

/// An estimate as `mean ± half-width` with `digits` decimals.
fn shown(e: Estimate, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", e.mean, e.ci95)
}

/// The line that says what the pooled row is.
fn pooled_note(seeds: Seeds) -> String {
    format!(
        "pooled: the mean of the {} seeds' figures ± the 95% half-width over seeds (Student's t, {} of freedom)",
        seeds.count(),
        counted(seeds.count() - 1, "degree")
    )
}

/// A ratio or an estimate that could not be formed (a class of target never
/// posed in so few goals) as `-`.
fn finite_or_dash(text: String, value: f64) -> String {
    if value.is_finite() { text } else { "-".to_string() }
}

/// Whether `--out` asks for the table in Markdown (`.md`) rather than CSV,
/// as the single-seed commands decide.
fn is_markdown(path: &Path) -> bool {
    path.extension().is_some_and(|e| e == "md")
}
