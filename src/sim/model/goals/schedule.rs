//! Step 1 with a schedule, for the generalisation experiment of the
//! goals-as-inputs variant: goals drawn only from the training goals for a
//! first stretch, then from all, so that the held-out goals are first posed
//! to a network trained without them.

use serde::{Deserialize, Serialize};

use crate::sim::model::error::FieldError;
use crate::sim::model::rng::SimRng;
use crate::sim::model::validate::count;

/// Which goals step 1 may choose, by the number of goals ended so far.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Schedule {
    /// Goals ended before a held-out goal may be posed.
    pub training_goals: u32,
    /// Goals (indices, ascending) never posed during training.
    pub held_out: Vec<u32>,
}

/// Step 1 after `ended` goals of `n`: by the schedule when there is one,
/// else uniform, as Figure 4.
pub fn step_one(schedule: Option<&Schedule>, ended: usize, n: u32, rng: &mut SimRng) -> u32 {
    match schedule {
        Some(schedule) => schedule.draw(ended, n, rng),
        None => rng.below(n),
    }
}

impl Schedule {
    /// Step 1 after `ended` goals of `n`: uniform over the training goals
    /// while training lasts, then over all `n`.
    pub fn draw(&self, ended: usize, n: u32, rng: &mut SimRng) -> u32 {
        if ended >= self.training_goals as usize {
            return rng.below(n);
        }
        // The k-th goal that is not held out, without a list: held-out goals
        // are ascending, so each one at or below the candidate shifts it on.
        let mut goal = rng.below(n - self.held_out.len() as u32);
        for &h in &self.held_out {
            if h <= goal {
                goal += 1;
            }
        }
        goal
    }

    /// True when goal `goal` is one of the held-out goals.
    pub fn is_held_out(&self, goal: u32) -> bool {
        self.held_out.contains(&goal)
    }

    /// The held-out goals name goals of the `n`, ascending, and leave one
    /// to train on.
    pub fn validate(&self, n: usize) -> Result<(), FieldError> {
        count("held_out", self.held_out.len() as u64, 0, n as u64 - 1)?;
        let ascending = self.held_out.windows(2).all(|w| w[0] < w[1]);
        if !ascending || self.held_out.iter().any(|&g| g as usize >= n) {
            return Err(FieldError::new(
                "held_out",
                format!("needs distinct goal indices below {n}, in ascending order"),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn training_draws_skip_the_held_out_goals_then_all_are_drawn() {
        let schedule = Schedule {
            training_goals: 5,
            held_out: vec![0, 2, 4, 9],
        };
        let mut rng = SimRng::seed_from(3);
        let mut seen = [0u32; 12];
        for _ in 0..2000 {
            seen[schedule.draw(4, 12, &mut rng) as usize] += 1;
        }
        for g in 0..12 {
            assert_eq!(seen[g] == 0, schedule.is_held_out(g as u32), "goal {g}: {seen:?}");
        }
        let after: Vec<u32> = (0..500).map(|_| schedule.draw(5, 12, &mut rng)).collect();
        assert!((0..12).all(|g| after.contains(&g)));
    }

    #[test]
    fn held_out_goals_are_checked() {
        let ok = Schedule {
            training_goals: 1,
            held_out: vec![1, 3],
        };
        assert!(ok.validate(4).is_ok());
        for held_out in [vec![3, 1], vec![1, 1], vec![4], vec![0, 1, 2, 3]] {
            let bad = Schedule { held_out, ..ok.clone() };
            assert_eq!(bad.validate(4).unwrap_err().field, "held_out");
        }
    }
}
