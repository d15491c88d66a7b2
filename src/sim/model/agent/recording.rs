//! How a success is recorded in the do-be (Figure 4, step 5.1), and two
//! remedies for the paper's "most irritating" behaviour as named variants.
//!
//! Step 5.1 copies X' into the do-be the moment the tip enters the key, so
//! the recorded tip lies where the arm came in: near the edge. The Discussion:
//! "ALVIS learns to hit the very edge of the target region ... The resulting
//! interference occasionally causes a very long search for a goal that had
//! previously been rapidly achieved." The remedies keep the paper's rules
//! and change only which configuration the do-be holds.

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::units::SphericalUnit;
use crate::sim::model::body::robot::Config;
use crate::sim::model::choice::Choice;
use crate::sim::model::error::FieldError;
use crate::sim::model::validate::{at_most, in_range};

/// Which rule step 5.1 uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Recording {
    /// Step 5.1 as printed: w⁺ ← X' on every success.
    #[default]
    #[serde(alias = "replace")]
    Replace,
    /// Remedy (a): record X' only when its tip lies at least `record_margin`
    /// inside the key, or deeper than the tip already recorded; otherwise keep
    /// the old weights (steps 5.2–5.4 still strengthen the do-be).
    #[serde(alias = "inside-margin")]
    InsideMargin,
    /// Remedy (b): move the do-be towards each later success,
    /// w⁺ ← w⁺ + `record_rate`·(X' − w⁺), as step 6.1 moves a don't-be
    /// towards a failure.
    #[serde(alias = "move-towards")]
    MoveTowards,
}

impl Choice for Recording {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (
            Recording::Replace,
            "replace",
            "step 5.1 as printed: record every success",
        ),
        (
            Recording::InsideMargin,
            "inside-margin",
            "record a success only a margin inside the key, or deeper than the last",
        ),
        (
            Recording::MoveTowards,
            "move-towards",
            "move the do-be towards each later success, as 6.1 moves a don't-be",
        ),
    ];
}

impl Recording {
    /// True for step 5.1 as printed (left out of preset files).
    // serde's `skip_serializing_if` hands the value by reference.
    #[allow(clippy::trivially_copy_pass_by_ref)]
    pub fn is_replace(&self) -> bool {
        *self == Recording::Replace
    }
}

/// The default `record_margin`: halfway from the edge to the centre.
pub fn default_margin() -> f64 {
    0.5
}

/// The default `record_rate`.
pub fn default_rate() -> f64 {
    0.5
}

/// True when `v` is the default margin (left out of preset files).
// serde's `skip_serializing_if` hands the value by reference.
#[allow(clippy::trivially_copy_pass_by_ref)]
pub fn is_default_margin(v: &f64) -> bool {
    v.to_bits() == default_margin().to_bits()
}

/// True when `v` is the default rate (left out of preset files).
// serde's `skip_serializing_if` hands the value by reference.
#[allow(clippy::trivially_copy_pass_by_ref)]
pub fn is_default_rate(v: &f64) -> bool {
    v.to_bits() == default_rate().to_bits()
}

/// The admissible values: a margin in [0, 1] (a depth, as a fraction of the
/// half-width), a rate in (0, 1] (1 moves all the way, as step 5.1).
pub fn validate(margin: f64, rate: f64) -> Result<(), FieldError> {
    in_range("record_margin", margin, 0.0, 1.0)?;
    at_most("record_rate", rate, 1.0)
}

/// Step 5.1 under `rule` for a do-be whose goal has just been satisfied at
/// X' = `x`; `depth` gives a configuration's depth in the goal's keys (see
/// [`crate::sim::model::goals::depth::depth`]).
///
/// Under both remedies a do-be whose recorded tip is not in its key (step 0's
/// small random weights: every tip near the origin) records X' outright, so
/// a first success is recorded as printed.
pub fn record(
    unit: &mut SphericalUnit,
    (rule, margin, rate): (Recording, f64, f64),
    x: &Config,
    depth: &dyn Fn(&Config) -> f64,
) {
    match rule {
        Recording::Replace => unit.record(x),
        Recording::InsideMargin => {
            let new = depth(x);
            if new >= margin || new > depth(&unit.w_out) {
                unit.record(x);
            }
        }
        Recording::MoveTowards if depth(&unit.w_out) < 0.0 => unit.record(x),
        Recording::MoveTowards => {
            unit.w_out += rate * (x - unit.w_out);
            unit.w_in += rate * (x - unit.w_in);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit whose tip sits at `tip`, every other coordinate at 1.
    fn unit_at(tip: f64) -> SphericalUnit {
        let mut w = Config::repeat(1.0);
        w[0] = tip;
        SphericalUnit {
            w_in: w,
            w_out: w,
            strength: 2.0,
            radius: 0.5,
        }
    }

    /// A one-dimensional key: depth 1 − |x₀| (the centre at 0, the edges at ±1).
    fn depth(x: &Config) -> f64 {
        1.0 - x[0].abs()
    }

    fn success(tip: f64) -> Config {
        let mut x = Config::repeat(3.0);
        x[0] = tip;
        x
    }

    #[test]
    fn replace_records_every_success() {
        let mut u = unit_at(0.0);
        record(&mut u, (Recording::Replace, 0.5, 0.5), &success(0.9), &depth);
        assert_eq!((u.w_in, u.w_out), (success(0.9), success(0.9)));
        assert_eq!(u.strength, 2.0, "5.1 leaves the strength to 5.2");
    }

    #[test]
    fn inside_margin_records_deep_successes_or_deeper_than_the_last() {
        let rule = (Recording::InsideMargin, 0.5, 0.5);
        // The old tip at depth 0.2 (x₀ = 0.8); a success at depth 0.1 is shallower: kept.
        let mut u = unit_at(0.8);
        record(&mut u, rule, &success(-0.9), &depth);
        assert_eq!(u, unit_at(0.8));
        // Depth 0.3: not a margin in, but deeper than 0.2: recorded.
        record(&mut u, rule, &success(-0.7), &depth);
        assert_eq!(u.w_out, success(-0.7));
        // From a centred tip (depth 1), depth 0.5 is the margin itself: recorded.
        let mut u = unit_at(0.0);
        record(&mut u, rule, &success(0.5), &depth);
        assert_eq!(u.w_in, success(0.5));
        // A tip outside the key (depth -1) takes any success.
        let mut u = unit_at(2.0);
        record(&mut u, rule, &success(0.95), &depth);
        assert_eq!(u.w_out, success(0.95));
    }

    #[test]
    fn move_towards_goes_a_fraction_of_the_way() {
        // rate 0.25 from w = (0.8, 1, ...) to X' = (-0.4, 3, ...):
        // tip 0.8 + 0.25 (-0.4 - 0.8) = 0.5, the rest 1 + 0.25 (3 - 1) = 1.5.
        let mut u = unit_at(0.8);
        record(&mut u, (Recording::MoveTowards, 0.5, 0.25), &success(-0.4), &depth);
        for w in [u.w_in, u.w_out] {
            assert!((w[0] - 0.5).abs() < 1e-15);
            assert!(w.iter().skip(1).all(|v| (v - 1.5).abs() < 1e-15));
        }
        // A do-be not yet in its key records outright.
        let mut u = unit_at(-1.5);
        record(&mut u, (Recording::MoveTowards, 0.5, 0.25), &success(0.2), &depth);
        assert_eq!(u.w_out, success(0.2));
    }

    #[test]
    fn the_rule_is_set_by_name_and_left_out_of_files_at_its_default() {
        use crate::sim::model::preset::Preset;
        let paper = Preset::builtin("paper").unwrap();
        let text = ron::to_string(&paper).unwrap();
        assert!(!text.contains("record"), "step 5.1 as printed writes nothing new");
        let mut p = paper.clone();
        p.set("alvis.recording=move-towards").unwrap();
        p.set("alvis.record_rate=0.25").unwrap();
        p.set("alvis.record_margin=0.75").unwrap();
        let (a, m, r) = (p.alvis.recording, p.alvis.record_margin, p.alvis.record_rate);
        assert_eq!((a, m, r), (Recording::MoveTowards, 0.75, 0.25));
        let back: Preset = ron::from_str(&ron::to_string(&p).unwrap()).unwrap();
        assert_eq!(back, p);
        let err = p.set("alvis.recording=edge").unwrap_err().to_string();
        assert!(err.contains("`inside-margin`"), "{err}");
        let err = p.set("alvis.record_margin=-0.1").unwrap_err();
        assert_eq!(err.field, "alvis.record_margin");
    }

    #[test]
    fn ranges_are_checked() {
        assert!(validate(0.0, 1.0).is_ok());
        assert!(validate(1.0, 0.01).is_ok());
        assert_eq!(validate(1.5, 0.5).unwrap_err().field, "record_margin");
        assert_eq!(validate(0.5, 0.0).unwrap_err().field, "record_rate");
        assert_eq!(validate(0.5, f64::NAN).unwrap_err().field, "record_rate");
    }
}
