//! The tip's recent positions, which the arm pane draws as a fading trail.

use std::collections::VecDeque;

/// How many tip positions the trail keeps.
pub const TRAIL: usize = 24;

/// The last [`TRAIL`] tip positions, oldest first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trail(VecDeque<(f64, f64)>);

impl Trail {
    /// Append a tip, forgetting the oldest beyond [`TRAIL`].
    pub fn push(&mut self, tip: (f64, f64)) {
        if self.0.len() == TRAIL {
            self.0.pop_front();
        }
        self.0.push_back(tip);
    }

    /// Forget every tip.
    pub fn clear(&mut self) {
        self.0.clear();
    }

    /// The tips, oldest first.
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.0.iter().copied().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trail_is_bounded() {
        let mut trail = Trail::default();
        for i in 0..100 {
            trail.push((f64::from(i), 0.0));
        }
        let points = trail.points();
        assert_eq!(points.len(), TRAIL);
        assert_eq!(points.last(), Some(&(99.0, 0.0)));
    }
}
