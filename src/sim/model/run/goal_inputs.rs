//! A run's side of the goals-as-inputs variant (see
//! [`crate::sim::model::agent::goal_inputs`]): the goal network's inputs for the current goal,
//! X₀'s bookkeeping, and steps 5 and 6 with the network in place of the
//! do-be.

use crate::sim::model::agent::forces::Forces;
use crate::sim::model::agent::goal_inputs::Judged;
use crate::sim::model::body::robot::Config;
use crate::sim::model::run::{Run, body};

impl Run {
    /// The current goal's key centre: the goal network's target input.
    pub fn target(&self) -> (f64, f64) {
        self.preset.goals.region(self.goal as usize).center
    }

    /// X₀ of the current goal, the goal network's context input: the
    /// configuration now, before the goal's first iteration (however the
    /// goal was posed), and the one recorded then afterwards.
    pub fn goal_start(&self) -> &Config {
        match &self.goal_inputs {
            Some(g) if self.iterations_this_goal > 0 => &g.start,
            _ => &self.arm.x,
        }
    }

    /// The goal network's desired configuration for the current goal, as
    /// step 3 pulls towards it and the explorer draws it (none with do-be
    /// units).
    pub fn desired(&self) -> Option<Config> {
        let g = self.goal_inputs.as_ref()?;
        Some(g.desired(self.target(), self.goal_start()))
    }

    /// Step 3's attractor for the current goal, (desired, s⁺): the goal
    /// network's, or the do-be's w⁺ and strength.
    pub fn attractor(&self) -> (Config, f64) {
        if let (Some(g), Some(desired)) = (&self.goal_inputs, self.desired()) {
            return (desired, g.strength);
        }
        let do_be = &self.alvis.do_be[self.goal as usize];
        (do_be.w_out, do_be.strength)
    }

    /// Why the arm moves next (step 3's error split into the pull towards
    /// [`Run::attractor`] and the winning don't-be's push).
    pub fn forces(&self) -> Forces {
        let (desired, strength) = self.attractor();
        let body = body(&self.preset, &self.net);
        Forces::towards(
            &self.alvis,
            &self.preset.alvis,
            (&body, &self.arm),
            self.goal as usize,
            (&desired, strength),
        )
    }

    /// Before the arm first moves on a goal, X₀ is the configuration it
    /// moves from (a no-op without the goal network).
    pub(crate) fn record_goal_start(&mut self) {
        if self.iterations_this_goal == 0
            && let Some(g) = &mut self.goal_inputs
        {
            g.start = self.arm.x;
        }
    }

    /// Steps 5 and 6 of the variant for the goal just judged at the arm.
    pub(crate) fn reinforce_goal_inputs(&mut self, judged: Judged) {
        let target = self.target();
        if let Some(g) = &mut self.goal_inputs {
            let units = (&mut self.alvis, &self.preset.alvis);
            g.reinforce(units, judged, target, &self.arm.x, &mut self.rng);
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::sim::model::agent::params::GoalsAs;
    use crate::sim::model::preset::{DEFAULT_PRESET, Preset};
    use crate::sim::model::run::{Event, Run};

    fn run(goals_as: GoalsAs) -> Run {
        let mut preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        preset.alvis.goals_as = goals_as;
        Run::new(preset, net)
    }

    #[test]
    fn the_pull_is_the_network_at_the_goals_start_and_a_success_trains_it() {
        let mut r = run(GoalsAs::Inputs);
        let start = r.arm.x;
        assert_eq!(r.goal_start(), &start);
        r.step();
        assert_eq!(r.goal_inputs.as_ref().unwrap().start, start);
        assert_eq!(r.goal_start(), &start, "X₀ stays while the goal is searched");
        let desired = r.desired().unwrap();
        assert_eq!(desired, r.goal_inputs.as_ref().unwrap().desired(r.target(), &start));
        loop {
            let before = r.goal_inputs.clone().unwrap();
            if let Event::Achieved(_) = r.step() {
                let after = r.goal_inputs.as_ref().unwrap();
                assert_ne!(after.net, before.net);
                assert!(after.strength > before.strength);
                // The next goal's X₀ is where this one ended.
                assert_eq!(r.goal_start(), &r.arm.x);
                break;
            }
        }
        assert!(run(GoalsAs::Units).desired().is_none());
    }
}
