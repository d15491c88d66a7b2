//! A run's side of the goals-as-inputs variant (see
//! [`super::goal_inputs`]): the goal network's inputs for the current goal,
//! X₀'s bookkeeping, and steps 5 and 6 with the network in place of the
//! do-be.

use super::goal_inputs::Judged;
use super::robot::Config;
use super::run::Run;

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
