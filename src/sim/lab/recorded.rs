//! Where each goal's do-be holds its recorded success, goal by goal through
//! an experiment: the measurement behind the Discussion's "ALVIS learns to
//! hit the very edge of the target region".

use crate::sim::lab::experiment::{Outcome, Plan, jobs, run_jobs_watching};
use crate::sim::model::body::robot::Robot;
use crate::sim::model::goals::depth::depth;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::model::run::Run;

/// The do-be of a goal that just ended: the tip `a` of its recorded
/// configuration w⁺ and that configuration's depth in the goal's keys.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recorded {
    /// The tip of w⁺.
    pub tip: (f64, f64),
    /// Its depth (see [`crate::sim::model::goals::depth`]): 1 at the key's centre, 0 on its edge.
    pub depth: f64,
}

impl Recorded {
    /// The do-be of the goal `run` has just ended (its last record).
    pub fn of_last_goal(run: &Run) -> Self {
        let goal = run.history.last().map_or(run.goal, |r| r.goal) as usize;
        let w = &run.alvis.do_be[goal].w_out;
        Self {
            tip: Robot::tip(w),
            depth: depth(&run.preset.goals, goal, w),
        }
    }
}

/// The experiment of `plan` (as [`crate::sim::lab::experiment::run`]), with, per
/// repetition and goal, the goal's do-be just after the goal ended.
pub fn run(preset: &Preset, net: &FkNet, plan: Plan, tick: &mut dyn FnMut(u64, u64)) -> (Outcome, Vec<Vec<Recorded>>) {
    let (ran, recorded) = run_jobs_watching(
        &jobs(preset, &plan),
        net,
        (plan.goals, &Recorded::of_last_goal),
        plan.threads,
        tick,
    );
    (Outcome::new(plan, ran), recorded)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::lab::experiment::run_rep;
    use crate::sim::model::run::Event;

    #[test]
    fn each_goal_keeps_its_do_be_as_a_scalar_run_leaves_it() {
        let preset = Preset::builtin("paper").unwrap();
        let net = preset.builtin_network().unwrap();
        let plan = Plan {
            reps: 3,
            goals: 12,
            seed: 4,
            threads: 2,
        };
        let (outcome, recorded) = run(&preset, &net, plan, &mut |_, _| {});
        for rep in 0..plan.reps {
            let mut alone = run_rep(&preset, &net, &Plan { goals: 0, ..plan }, rep);
            let mut expected = Vec::new();
            while alone.history.len() < plan.goals as usize {
                if let Event::Achieved(_) | Event::Capped(_) = alone.step() {
                    expected.push(Recorded::of_last_goal(&alone));
                }
            }
            assert_eq!(recorded[rep as usize], expected, "rep {rep}");
            assert_eq!(outcome.runs[rep as usize], alone.history);
        }
        // Step 5.1 as printed records the tip that entered the key: never outside it.
        let achieved = outcome.runs.iter().flatten().zip(recorded.iter().flatten());
        for (record, r) in achieved.filter(|(g, _)| !g.capped) {
            assert!((0.0..=1.0).contains(&r.depth), "goal {} depth {}", record.goal, r.depth);
        }
    }
}
