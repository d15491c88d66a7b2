//! Random parameter sets, extreme finite values included, through short
//! runs: each is refused at validation or runs to a state that passes every
//! check a load makes; through the binary, a run that did go bad would stop
//! with exit 2 naming the problem. Never a NaN written, never a success with
//! a state the program would refuse to load.

use crate::common;

use std::path::Path;

use std::sync::atomic::{AtomicU32, Ordering};

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;
use alvis_tui::sim::store::snapshot;

/// The edges of the validated ranges and the extremes of the f64 range.
const EXTREMES: [f64; 19] = [
    5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    1e-100,
    1e-12,
    1e-6,
    1e-3,
    0.0,
    1.0,
    100.0,
    1e3,
    1e6,
    1e12,
    1e100,
    1e300,
    1e308,
    f64::MAX,
    -1.0,
    -1e308,
];

/// The fields drawn, with their usual ranges.
const FIELDS: [(&str, f64, f64); 13] = [
    ("alvis.k_r", 0.0, 1e3),
    ("alvis.q", 0.0, std::f64::consts::PI),
    ("alvis.k_s", 0.0, 10.0),
    ("alvis.eta", 0.0, 1.0),
    ("alvis.p_plus", 0.0, 10.0),
    ("alvis.p_minus", 0.0, 10.0),
    ("alvis.xi", 0.0, 1.0),
    ("alvis.strength_cap", 0.0, 100.0),
    ("alvis.init_weight_scale", 0.0, 100.0),
    ("goals.center.x", -1.0, 1.0),
    ("goals.pitch", 0.05, 1.0),
    ("goals.key_size", 0.0, 0.05),
    ("random_baseline", 1.0, 1e3),
];

/// Every field in its usual range, then one to three of them extreme (or
/// any finite number).
fn values() -> impl Strategy<Value = Vec<f64>> {
    let usual: Vec<_> = FIELDS.iter().map(|(_, lo, hi)| *lo..*hi).collect();
    let extreme = prop_oneof![
        4 => prop::sample::select(EXTREMES.to_vec()),
        1 => any::<f64>().prop_filter("finite", |v| v.is_finite()),
    ];
    let overrides = prop::collection::vec((0..FIELDS.len(), extreme), 1..=3);
    (usual, overrides).prop_map(|(mut values, overrides)| {
        for (i, v) in overrides {
            values[i] = v;
        }
        values
    })
}

/// The paper's preset with the drawn values.
fn preset() -> impl Strategy<Value = Preset> {
    (values(), any::<bool>(), 1u32..8).prop_map(|(v, random, m)| {
        let (mut p, _) = common::preset("paper");
        let a = &mut p.alvis;
        (a.k_r, a.q, a.k_s, a.eta, a.p_plus, a.p_minus, a.xi) = (v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
        (a.strength_cap, a.init_weight_scale, a.m) = (v[7], v[8], m);
        (p.goals.center.0, p.goals.pitch, p.goals.key_size, p.random_baseline) = (v[9], v[10], v[11], v[12]);
        if random {
            p.policy = alvis_tui::sim::model::agent::policy::Policy::Random;
        }
        p
    })
}

/// One parameter set through 3,000 iterations; whether it passed validation.
fn refused_or_valid(preset: Preset) -> Result<bool, TestCaseError> {
    if preset.validate().is_err() {
        return Ok(false);
    }
    let (_, net) = common::preset("paper");
    let mut run = Run::new(preset, net);
    for _ in 0..3_000 {
        let event = run.step();
        // The validated ranges keep the arithmetic finite: a validated set
        // never trips the checks (the experiment relies on it).
        let checked = run.check_after(&event);
        prop_assert!(checked.is_ok(), "validated, then {:?}", checked);
    }
    let text = snapshot::checked_text(&run, Path::new("s.ron"));
    prop_assert!(text.is_ok(), "{:?}", text);
    let loaded = snapshot::parse(&text.unwrap(), Path::new("s.ron"), false);
    prop_assert!(loaded.is_ok(), "{:?}", loaded);
    Ok(true)
}

#[test]
fn a_random_parameter_set_is_refused_or_stays_valid() {
    let validated = AtomicU32::new(0);
    let mut runner = TestRunner::new(Config {
        cases: 400,
        ..Config::default()
    });
    runner
        .run(&preset(), |preset| {
            if refused_or_valid(preset)? {
                validated.fetch_add(1, Ordering::Relaxed);
            }
            Ok(())
        })
        .unwrap();
    // Enough sets pass validation for the runs to mean something.
    let validated = validated.into_inner();
    assert!(validated >= 80, "only {validated} of 400 sets passed validation");
}

/// The same through the binary: exit 0 only with a snapshot that loads,
/// exit 2 with one line naming the field or the parameters.
#[test]
fn the_binary_never_saves_a_run_it_would_refuse() {
    let dir = common::temp_dir("parameters");
    let mut runner = TestRunner::deterministic();
    for case in 0..24 {
        let values = values().new_tree(&mut runner).unwrap().current();
        let sets: Vec<String> = FIELDS
            .iter()
            .zip(values)
            .map(|((n, ..), v)| format!("{n}={v:e}"))
            .collect();
        let mut args = vec!["--headless", "--steps", "2000", "--save", "s.ron"];
        for set in &sets {
            args.extend(["--set", set]);
        }
        let _ = std::fs::remove_file(dir.join("s.ron"));
        let out = common::alvis(&args, &dir);
        let err = common::stderr(&out);
        match out.status.code() {
            Some(0) => {
                let loaded = snapshot::load(&dir.join("s.ron"), false);
                assert!(loaded.is_ok(), "case {case} {sets:?}: {loaded:?}");
            }
            Some(2) => {
                assert_eq!(err.lines().count(), 1, "case {case} {sets:?}: {err}");
                assert!(!dir.join("s.ron").exists(), "case {case} {sets:?}: written anyway");
            }
            other => panic!("case {case} {sets:?}: exit {other:?}: {err}"),
        }
    }
}
