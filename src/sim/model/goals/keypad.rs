//! The goals: a set of stimuli, each tied to a target region of the plane
//! (Figure 4, step 0: "a set G of goals and a mapping from G to regions of
//! space"). The default layout is a telephone keypad, twelve square keys in a
//! 3 × 4 grid, after the paper's goals "touch 5", "touch 3" and "touch *".
//! A goal is satisfied when the tip `a` lies inside its key.

use serde::{Deserialize, Serialize};

use crate::sim::model::body::robot::{Config, POINTS};
use crate::sim::model::error::FieldError;
use crate::sim::model::limits;
use crate::sim::model::validate::{at_most, count, in_range, within};

/// A rectangular grid of square keys, as written in a preset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Keypad {
    /// Centre of the whole grid.
    pub center: (f64, f64),
    /// Distance between the centres of neighbouring keys.
    pub pitch: f64,
    /// Side of each square key (at most the pitch, so keys never overlap,
    /// unless goals need both hands).
    pub key_size: f64,
    /// Keys per row.
    pub columns: u32,
    /// One label per key, in reading order (left to right, top to bottom).
    pub labels: Vec<String>,
    /// For the two-handed pincer: goal g asks for the hand `a` in key g and
    /// the hand `f` in the key opposite, n − 1 − g (left out of trunk files).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub both_hands: bool,
    /// Targets beyond the grid, each a square of `key_size` centred at its
    /// point, after the grid's keys in goal order (the last labels name
    /// them); they may overlap keys. Left out of files while empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub extra: Vec<(f64, f64)>,
}

/// One target region: an axis-aligned square.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// Centre of the square.
    pub center: (f64, f64),
    /// Half the side.
    pub half: f64,
}

impl Region {
    /// True when `p` lies inside the square (edges included).
    pub fn contains(&self, p: (f64, f64)) -> bool {
        (p.0 - self.center.0).abs() <= self.half && (p.1 - self.center.1).abs() <= self.half
    }
}

impl Keypad {
    /// Check the layout: some goals, a grid, keys that do not overlap.
    pub fn validate(&self) -> Result<(), FieldError> {
        count("labels", self.labels.len() as u64, 1, 64)?;
        count("columns", u64::from(self.columns), 1, 64)?;
        // Named as `--set` names them.
        within("center.x", self.center.0, limits::COORDINATE)?;
        within("center.y", self.center.1, limits::COORDINATE)?;
        at_most("pitch", self.pitch, limits::COORDINATE)?;
        in_range("key_size", self.key_size, f64::MIN_POSITIVE, self.largest_key())?;
        self.validate_extra()
    }

    /// The extra targets leave at least one key in the grid, lie within the
    /// coordinate bound, and are not asked for by both hands.
    fn validate_extra(&self) -> Result<(), FieldError> {
        if self.extra.is_empty() {
            return Ok(());
        }
        if self.extra.len() >= self.labels.len() || self.both_hands {
            return Err(FieldError::new(
                "extra",
                "needs fewer targets than labels (a label each and a grid key), and one hand",
            ));
        }
        for (i, p) in self.extra.iter().enumerate() {
            within(&format!("extra.{i}.x"), p.0, limits::COORDINATE)?;
            within(&format!("extra.{i}.y"), p.1, limits::COORDINATE)?;
        }
        Ok(())
    }

    /// The keys of the grid (the goals before the extra targets).
    pub fn grid_len(&self) -> usize {
        self.labels.len() - self.extra.len().min(self.labels.len())
    }

    /// The largest key the layout takes: one key a hand keeps to the pitch,
    /// so keys never overlap; a two-handed goal is told apart by its pair of
    /// keys and which hand goes where, so its keys may overlap (the pincer's
    /// calibration needs keys larger than the pitch: docs/results-pincer.md).
    fn largest_key(&self) -> f64 {
        if self.both_hands {
            limits::COORDINATE
        } else {
            self.pitch
        }
    }

    /// The number of goals n = |G|.
    pub fn len(&self) -> usize {
        self.labels.len()
    }

    /// True when there are no goals (a preset validation error).
    pub fn is_empty(&self) -> bool {
        self.labels.is_empty()
    }

    /// Rows of the grid.
    pub fn rows(&self) -> u32 {
        (self.grid_len() as u32).div_ceil(self.columns.max(1))
    }

    /// The region of goal `goal`.
    pub fn region(&self, goal: usize) -> Region {
        if let Some(&center) = goal.checked_sub(self.grid_len()).and_then(|i| self.extra.get(i)) {
            return Region {
                center,
                half: self.key_size / 2.0,
            };
        }
        let columns = self.columns.max(1) as usize;
        let (row, col) = (goal / columns, goal % columns);
        let width = (columns - 1) as f64 * self.pitch;
        let height = f64::from(self.rows() - 1) * self.pitch;
        Region {
            center: (
                self.center.0 - width / 2.0 + col as f64 * self.pitch,
                self.center.1 + height / 2.0 - row as f64 * self.pitch,
            ),
            half: self.key_size / 2.0,
        }
    }

    /// Every region in goal order.
    pub fn regions(&self) -> impl Iterator<Item = Region> + '_ {
        (0..self.len()).map(|g| self.region(g))
    }

    /// The keys goal `goal` asks for: its own, and with both hands the
    /// opposite one too.
    pub fn keys(&self, goal: usize) -> impl Iterator<Item = usize> {
        let opposite = self.both_hands.then(|| self.len() - 1 - goal);
        std::iter::once(goal).chain(opposite)
    }

    /// The goal whose key contains `p`, if any (a click on the keypad).
    pub fn goal_at(&self, p: (f64, f64)) -> Option<usize> {
        (0..self.len()).find(|&g| self.region(g).contains(p))
    }

    /// Whether a configuration satisfies goal `goal` (Figure 4, step 5): the
    /// tip `a` in its key, and with both hands `f` in the opposite key.
    pub fn satisfied(&self, goal: usize, x: &Config) -> bool {
        let in_key = |key: usize, point: usize| self.region(key).contains((x[2 * point], x[2 * point + 1]));
        in_key(goal, 0) && (!self.both_hands || in_key(self.len() - 1 - goal, POINTS - 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The keypad's labels in reading order.
    const KEYPAD_LABELS: [&str; 12] = ["1", "2", "3", "4", "5", "6", "7", "8", "9", "*", "0", "#"];

    fn keypad() -> Keypad {
        Keypad {
            center: (0.0, 1.0),
            pitch: 0.2,
            key_size: 0.1,
            columns: 3,
            labels: KEYPAD_LABELS.iter().map(|s| (*s).to_string()).collect(),
            both_hands: false,
            extra: Vec::new(),
        }
    }

    fn tip_at(p: (f64, f64)) -> Config {
        let mut x = Config::zeros();
        x[0] = p.0;
        x[1] = p.1;
        x
    }

    #[test]
    fn keys_lie_on_a_telephone_grid() {
        let pad = keypad();
        assert_eq!(pad.rows(), 4);
        let one = pad.region(0);
        assert!((one.center.0 + 0.2).abs() < 1e-12 && (one.center.1 - 1.3).abs() < 1e-12);
        let five = pad.region(4);
        assert!(five.center.0.abs() < 1e-12 && (five.center.1 - 1.1).abs() < 1e-12);
        let hash = pad.region(11);
        assert!((hash.center.0 - 0.2).abs() < 1e-12 && (hash.center.1 - 0.7).abs() < 1e-12);
    }

    #[test]
    fn satisfied_only_inside_the_key() {
        let pad = keypad();
        assert!(pad.satisfied(4, &tip_at((0.0, 1.1))));
        assert!(pad.satisfied(4, &tip_at((0.049, 1.149))));
        assert!(!pad.satisfied(4, &tip_at((0.051, 1.1))));
        assert!(!pad.satisfied(3, &tip_at((0.0, 1.1))));
        assert_eq!(pad.goal_at((0.0, 1.1)), Some(4));
        assert_eq!(pad.goal_at((0.2, 0.7)), Some(11));
        assert_eq!(pad.goal_at((0.1, 0.7)), None);
    }

    #[test]
    fn only_two_handed_keys_may_overlap() {
        let big = Keypad {
            key_size: 0.3,
            ..keypad()
        };
        // One hand: a key larger than the pitch (0.2) would overlap its
        // neighbours and is refused; two hands tell goals apart by the pair.
        assert!(big.validate().is_err());
        let two = Keypad {
            both_hands: true,
            ..big
        };
        assert!(two.validate().is_ok());
        assert!(two.satisfied(4, &{
            let mut x = tip_at(two.region(4).center);
            (x[10], x[11]) = two.region(7).center;
            x
        }));
        assert!(Keypad { key_size: 0.0, ..two }.validate().is_err());
    }

    #[test]
    fn both_hands_need_the_opposite_key_too() {
        let pad = Keypad {
            both_hands: true,
            ..keypad()
        };
        // Goal "1" (key 0): a in key 1, f in key # (11).
        assert_eq!(pad.keys(0).collect::<Vec<_>>(), [0, 11]);
        let mut x = tip_at(pad.region(0).center);
        assert!(!pad.satisfied(0, &x));
        let hash = pad.region(11).center;
        x[10] = hash.0;
        x[11] = hash.1;
        assert!(pad.satisfied(0, &x));
        assert!(!pad.satisfied(1, &x));
        assert_eq!(keypad().keys(0).collect::<Vec<_>>(), [0]);
    }

    #[test]
    fn extra_targets_follow_the_grid() {
        let mut pad = keypad();
        pad.labels.push("a".into());
        pad.extra.push((0.1, 1.2));
        assert!(pad.validate().is_ok());
        assert_eq!((pad.len(), pad.grid_len(), pad.rows()), (13, 12, 4));
        assert_eq!(pad.region(12).center, (0.1, 1.2));
        assert_eq!(pad.region(11), keypad().region(11));
        assert!(pad.satisfied(12, &tip_at((0.14, 1.16))));
        pad.extra.push((1e9, 0.0));
        assert_eq!(pad.validate().unwrap_err().field, "extra.1.x");
        pad.extra = vec![(0.0, 0.0); 13];
        assert_eq!(pad.validate().unwrap_err().field, "extra");
    }
}
