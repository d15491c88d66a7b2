//! Results across base seeds (`--seeds A..B`): an experiment run once per
//! base seed, each seed's figure computed as one run gives it, and the
//! figures pooled as their mean with a 95% interval over seeds.
//!
//! Why an interval over seeds and not the repetitions pooled: a headline is a
//! figure of one whole experiment (a ratio of two means over 75 repetitions,
//! or a mean over repetitions over the random baseline's on the same seeds),
//! and what a reader needs to know is how far it moves when the experiment is
//! run again on another seed. The spread of the per-seed figures measures
//! exactly that, ratios included, with no assumption about how the ratio's
//! numerator and denominator covary; with few seeds the normal 1.96 would be
//! too narrow, so the half-width is Student's t with n − 1 degrees of
//! freedom times the standard error over seeds.

use std::fmt;
use std::str::FromStr;

use crate::sim::lab::experiment::Estimate;

/// The most base seeds one command runs.
pub const MOST: u64 = 1000;

/// Base seeds `first..=last`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Seeds {
    /// The first base seed.
    pub first: u64,
    /// The last base seed (included).
    pub last: u64,
}

impl FromStr for Seeds {
    type Err = String;

    /// `A..B` with A ≤ B, both included, at most [`MOST`] seeds.
    fn from_str(s: &str) -> Result<Self, String> {
        let parse = |v: &str| v.trim().parse::<u64>().ok();
        match s.split_once("..").map(|(a, b)| (parse(a), parse(b))) {
            Some((Some(first), Some(last))) if first < last && last - first < MOST => Ok(Self { first, last }),
            _ => Err(format!(
                "'{s}' is not A..B with A < B (both included, at most {MOST} seeds), e.g. 1..8"
            )),
        }
    }
}

impl fmt::Display for Seeds {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}..{}", self.first, self.last)
    }
}

impl Seeds {
    /// The seeds in order.
    pub fn iter(self) -> impl Iterator<Item = u64> {
        self.first..=self.last
    }

    /// How many seeds.
    pub fn count(self) -> u64 {
        self.last - self.first + 1
    }
}

/// Student's t at 0.975 for 1 to 30 degrees of freedom.
const T975: [f64; 30] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
    2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
];

/// The mean of per-seed figures and its 95% half-width over seeds
/// (Student's t with n − 1 degrees of freedom; the normal 1.96 past 30).
pub fn across(values: &[f64]) -> Estimate {
    let n = values.len();
    if n < 2 {
        return Estimate {
            mean: values.first().copied().unwrap_or(f64::NAN),
            ci95: f64::NAN,
        };
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let t = T975.get(n - 2).copied().unwrap_or(1.96);
    Estimate {
        mean,
        ci95: t * (var / n as f64).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_is_both_ends_included() {
        let s: Seeds = "1..8".parse().unwrap();
        assert_eq!((s.count(), s.iter().collect::<Vec<_>>()), (8, (1..=8).collect()));
        assert_eq!(s.to_string(), "1..8");
        for bad in ["8..1", "3..3", "1-8", "..8", "0..1000", "a..b"] {
            assert!(bad.parse::<Seeds>().is_err(), "{bad}");
        }
        assert_eq!("0..999".parse::<Seeds>().unwrap().count(), 1000);
    }

    #[test]
    fn the_interval_is_students_t_over_seeds() {
        // Mean 2, sample SD √(2/3) over 4 seeds: 3.182 · √(2/3)/√4.
        let e = across(&[1.0, 2.0, 3.0, 2.0]);
        assert_eq!(e.mean, 2.0);
        let sd = (2.0f64 / 3.0).sqrt();
        assert!((e.ci95 - 3.182 * sd / 2.0).abs() < 1e-12, "{}", e.ci95);
        assert!(across(&[5.0]).ci95.is_nan());
        let many: Vec<f64> = (0..40).map(f64::from).collect();
        assert!((across(&many).ci95 - 1.96 * (many.len() as f64 * 41.0 / 12.0 / 40.0).sqrt()).abs() < 1e-9);
    }
}
