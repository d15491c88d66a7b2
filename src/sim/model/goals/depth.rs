//! How far inside its key a tip lies: the measure behind the paper's "most
//! irritating" behaviour, "ALVIS learns to hit the very edge of the target
//! region" (Discussion).
//!
//! The depth of a point in a square key is its distance from the key's
//! nearest edge over the key's half-width, signed: 1 at the centre, 0 on the
//! edge, negative outside (outside, the Chebyshev distance, so a corner and an
//! edge the same distance out read the same).

use crate::sim::model::body::robot::{Config, POINTS};
use crate::sim::model::goals::keypad::{Keypad, Region};

impl Region {
    /// The depth of `p` in the square: (half − max(|dx|, |dy|)) / half.
    pub fn depth(&self, p: (f64, f64)) -> f64 {
        let off = (p.0 - self.center.0).abs().max((p.1 - self.center.1).abs());
        (self.half - off) / self.half
    }
}

/// The depth of configuration `x` in goal `goal`'s keys: the tip `a`'s in
/// its key, and with both hands the smaller of that and `f`'s in the
/// opposite key. A goal is satisfied exactly when this is at least zero.
pub fn depth(goals: &Keypad, goal: usize, x: &Config) -> f64 {
    let point = |i: usize| (x[2 * i], x[2 * i + 1]);
    goals
        .keys(goal)
        .zip([0, POINTS - 1])
        .map(|(key, i)| goals.region(key).depth(point(i)))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pad(both_hands: bool) -> Keypad {
        Keypad {
            center: (0.0, 0.0),
            pitch: 0.2,
            key_size: 0.1,
            columns: 3,
            labels: (0..12).map(|i| i.to_string()).collect(),
            both_hands,
            extra: Vec::new(),
        }
    }

    fn at(points: &[(usize, (f64, f64))]) -> Config {
        let mut x = Config::zeros();
        for &(i, (px, py)) in points {
            x[2 * i] = px;
            x[2 * i + 1] = py;
        }
        x
    }

    #[test]
    fn depth_is_one_at_the_centre_zero_on_the_edge_and_negative_outside() {
        // Key 4 ("5") of a 0.2 grid centred on the origin: centre (0, 0.1), half 0.05.
        let key = pad(false).region(4);
        assert!((key.depth((0.0, 0.1)) - 1.0).abs() < 1e-12);
        assert!((key.depth((0.025, 0.1)) - 0.5).abs() < 1e-12); // 0.025 from the edge
        assert!((key.depth((0.01, 0.14)) - 0.2).abs() < 1e-12); // the nearer edge counts
        assert!(key.depth((0.05, 0.1)).abs() < 1e-12);
        assert!((key.depth((0.075, 0.125)) + 0.5).abs() < 1e-12);
        assert!((key.depth((0.075, 0.175)) + 0.5).abs() < 1e-12, "corner as edge");
    }

    #[test]
    fn a_configuration_is_as_deep_as_its_shallowest_hand() {
        let trunk = pad(false);
        let x = at(&[(0, (0.0, 0.11))]);
        assert!((depth(&trunk, 4, &x) - 0.8).abs() < 1e-12);
        assert!(depth(&trunk, 3, &x) < 0.0);
        // Both hands: a in key 4 (depth 0.8), f in key 7 (centre (0, -0.1)) at depth 0.4.
        let pincer = pad(true);
        let x = at(&[(0, (0.0, 0.11)), (POINTS - 1, (0.03, -0.1))]);
        assert!((depth(&pincer, 4, &x) - 0.4).abs() < 1e-12);
        assert_eq!(depth(&pincer, 4, &x) >= 0.0, pincer.satisfied(4, &x));
    }
}
