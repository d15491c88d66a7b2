//! What the explorer's user does to a run besides stepping it: pose a goal
//! by hand (step 1 with the user's choice), or start it again as launched.

use crate::sim::model::run::{GoalRecord, Run};

impl Run {
    /// A fresh run of the same preset, seed and goal pairing, under the
    /// policy now in force: what the explorer's reset starts again from.
    #[must_use]
    pub fn restarted(&self) -> Run {
        let mut preset = self.preset.clone();
        preset.policy = self.policy;
        if self.goal_stream.is_some() {
            Run::paired(preset, self.net.clone())
        } else {
            Run::new(preset, self.net.clone())
        }
    }

    /// Step 1 with the choice made by the user: goal `goal` (an index of the
    /// preset's goals) from now on, without a draw. The goal it replaces is
    /// recorded as interrupted when it had taken any iterations.
    pub fn pose(&mut self, goal: u32) -> Option<GoalRecord> {
        debug_assert!(
            (goal as usize) < self.preset.goals.len(),
            "posed goal {goal} is not a goal"
        );
        let record = (self.iterations_this_goal > 0).then_some(GoalRecord {
            goal: self.goal,
            iterations: self.iterations_this_goal,
            capped: false,
            interrupted: true,
        });
        if let Some(record) = record {
            self.history.push(record);
        }
        self.iterations_this_goal = 0;
        self.goal = goal;
        record
    }
}

#[cfg(test)]
mod tests {
    use crate::sim::model::agent::policy::Policy;
    use crate::sim::model::run::tests::run;

    #[test]
    fn a_posed_goal_interrupts_the_current_one_without_a_draw() {
        let mut r = run(Policy::Alvis, 3);
        r.pose(4);
        assert!(r.history.is_empty(), "nothing was spent on the goal yet");
        for _ in 0..10 {
            r.step();
        }
        let rng = r.rng.clone();
        let record = r.pose(7).expect("ten iterations were spent");
        assert_eq!(
            (record.goal, record.iterations, record.interrupted, record.capped),
            (4, 10, true, false)
        );
        assert_eq!((r.goal, r.iterations_this_goal, r.total_iterations), (7, 0, 10));
        assert_eq!(r.rng, rng, "posing draws nothing");
        assert!(r.validate().is_ok(), "the counters still add up");
    }
}
