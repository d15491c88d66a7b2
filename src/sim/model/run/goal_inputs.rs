//! A run's side of the goals-as-inputs variant (see
//! [`crate::sim::model::goals::inputs`]): the goal network's inputs for the current goal,
//! X₀'s bookkeeping, and steps 5 and 6 with the network in place of the
//! do-be.

use crate::sim::model::body::robot::Config;
use crate::sim::model::goals::inputs::Judged;
use crate::sim::model::run::Run;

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
    use std::path::Path;

    use crate::sim::lab::generalise;
    use crate::sim::model::agent::params::GoalsAs;
    use crate::sim::model::preset::{DEFAULT_PRESET, Preset};
    use crate::sim::model::run::{Event, Run};
    use crate::sim::store::snapshot::{parse, to_ron};

    fn run(goals_as: GoalsAs) -> Run {
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        Run::new(generalise::preset(&preset, 20, goals_as), net)
    }

    #[test]
    fn a_goal_network_run_round_trips_and_resumes_identically() {
        let mut original = run(GoalsAs::Inputs);
        original.run_goals(25);
        for _ in 0..100 {
            original.step();
        }
        let text = to_ron(&original);
        assert!(text.contains("goals_as: Inputs") && text.contains("goal_inputs: Some"));
        let mut restored = parse(&text, Path::new("mem"), false).unwrap();
        assert_eq!(restored, original);
        for _ in 0..2000 {
            original.step();
            restored.step();
        }
        assert_eq!(to_ron(&restored), to_ron(&original));
    }

    #[test]
    fn figure_four_runs_write_none_of_the_variant() {
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        let text = to_ron(&Run::new(preset, net));
        for field in ["goals_as", "goal_net", "goal_inputs", "schedule", "extra"] {
            assert!(!text.contains(field), "{field}");
        }
        // A goal network without goals as inputs (or none with) is refused.
        let mut bad = run(GoalsAs::Units);
        bad.goal_inputs = run(GoalsAs::Inputs).goal_inputs;
        assert_eq!(bad.validate().unwrap_err().field, "goal_inputs");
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
