//! What an iteration did, as the screen can tell it: the winning don't-be
//! of step 2 against the others, the move of step 4 and its clips, and the
//! reinforcement of step 5 or 6, read off the run just before and just
//! after the iteration. Nothing here changes the run; the scene asks for a
//! story only of the iteration whose result is on screen, and of each goal
//! that ends, so the loop pays almost nothing for it.

use crate::sim::model::agent::forces::Forces;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::body::robot::{Angles, Config, JOINTS};
use crate::sim::model::run::{Event, GoalRecord, Run};

/// How a goal ended, for the message line.
#[derive(Clone, Debug, PartialEq)]
pub struct Ending {
    /// The goal's label.
    pub label: String,
    /// Its record: how long it took, achieved or abandoned at the cap.
    pub record: GoalRecord,
    /// The iteration at which it ended.
    pub at: u64,
    /// What learned from it.
    pub learner: Learner,
    /// The do-be's strength before and after (step 5.2, or 6.4 at the cap).
    pub strength: (f64, f64),
}

/// What keeps a success: the do-be of step 5.1 (recording it exactly, or by
/// a remedy), the goal network, or nothing (the random baseline).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Learner {
    /// The do-be takes the pose as step 5.1 prints.
    DoBe,
    /// The do-be moves towards the pose (a recording remedy).
    DoBeRemedy,
    /// The goal network is trained towards it.
    GoalNetwork,
    /// The random baseline learns nothing.
    Nothing,
}

/// The winning don't-be of step 2 and what step 6 did to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    /// Its number in the goal's subnetwork (from 0).
    pub winner: usize,
    /// Its activation d at the arm before the move.
    pub activation: f64,
    /// The strongest of the others, (number, activation), when m > 1.
    pub runner_up: Option<(usize, f64)>,
    /// Its strength before and after the iteration.
    pub strength: (f64, f64),
    /// How far its output weights moved (step 6.1: η of the way to X').
    pub moved: f64,
}

/// One iteration of Figure 4, as the screen says it.
#[derive(Clone, Debug, PartialEq)]
pub struct Iteration {
    /// The iteration's number (counted from 1).
    pub at: u64,
    /// The goal it worked on, by label.
    pub label: String,
    /// Under ALVIS, the winning don't-be; none under the random baseline.
    pub push: Option<Push>,
    /// The do-be's strength before and after: s⁺ > 0 before means it pulled.
    pub pull: (f64, f64),
    /// How far the tip moved.
    pub moved: f64,
    /// The largest joint change |Δθ|.
    pub largest: f64,
    /// Joints whose k_r·e(θ) was cut at ±q (step 4).
    pub clipped: usize,
    /// Joints stopped at a joint limit.
    pub at_limit: usize,
    /// The goal ended with it.
    pub ending: Option<Ending>,
}

impl Iteration {
    /// ALVIS moved no joint: the literal reading's stall.
    pub fn stalled(&self) -> bool {
        self.push.is_some() && self.largest == 0.0 && self.ending.is_none()
    }
}

/// The run just before an iteration, as much as its story needs.
#[derive(Clone, Debug)]
pub struct Before {
    goal: usize,
    theta: Angles,
    tip: (f64, f64),
    strength: f64,
    /// Each don't-be's activation, strength and output weights.
    dont_bes: Vec<(f64, f64, Config)>,
    forces: Option<Forces>,
}

impl Before {
    /// Everything a story reads, before `run` steps.
    pub fn of(run: &Run) -> Self {
        let t = run.goal as usize;
        let alvis = run.policy == Policy::Alvis;
        let dont_bes = run
            .alvis
            .dont_bes(t)
            .iter()
            .map(|u| (u.activation(&run.arm.x), u.strength, u.w_out))
            .collect();
        let forces = alvis.then(|| run.forces());
        Self {
            goal: t,
            theta: run.arm.theta,
            tip: run.tip(),
            strength: attractor_strength(run, t),
            dont_bes,
            forces,
        }
    }

    /// The story of the iteration from here to `run`, which ended as `event`.
    pub fn told(&self, run: &Run, event: &Event) -> Iteration {
        let delta = run.arm.theta - self.theta;
        let tip = run.tip();
        let intended = self.forces.as_ref().map(|f| f.delta);
        Iteration {
            at: run.total_iterations,
            label: run.preset.goals.labels[self.goal].clone(),
            push: self.forces.as_ref().map(|f| self.push(run, f.winner)),
            pull: (self.strength, attractor_strength(run, self.goal)),
            moved: (tip.0 - self.tip.0).hypot(tip.1 - self.tip.1),
            largest: delta.amax(),
            clipped: self
                .forces
                .as_ref()
                .map_or(0, |f| (0..JOINTS).filter(|&j| f.clipped(j)).count()),
            at_limit: intended.map_or(0, |d| (0..JOINTS).filter(|&j| delta[j] != d[j]).count()),
            ending: event.ended().map(|record| ending(run, record, self.strength)),
        }
    }

    fn push(&self, run: &Run, winner: usize) -> Push {
        let (activation, strength, w_out) = self.dont_bes[winner];
        let after = &run.alvis.dont_bes(self.goal)[winner];
        let runner_up = self
            .dont_bes
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != winner)
            .max_by(|a, b| a.1.0.total_cmp(&b.1.0))
            .map(|(i, d)| (i, d.0));
        Push {
            winner,
            activation,
            runner_up,
            strength: (strength, after.strength),
            moved: (after.w_out - w_out).norm(),
        }
    }
}

/// The strength of goal `t`'s attractor: its do-be's, or the goal
/// network's.
fn attractor_strength(run: &Run, t: usize) -> f64 {
    run.goal_inputs
        .as_ref()
        .map_or(run.alvis.do_be[t].strength, |g| g.strength)
}

/// The ending of `record` in `run` just after it, the attractor's strength
/// having been `before`.
pub fn ending(run: &Run, record: GoalRecord, before: f64) -> Ending {
    let t = record.goal as usize;
    let learner = match run.policy {
        Policy::Random => Learner::Nothing,
        Policy::Alvis if run.goal_inputs.is_some() => Learner::GoalNetwork,
        Policy::Alvis if run.preset.alvis.recording.is_replace() => Learner::DoBe,
        Policy::Alvis => Learner::DoBeRemedy,
    };
    Ending {
        label: run.preset.goals.labels[t].clone(),
        record,
        at: run.total_iterations,
        learner,
        strength: (before, attractor_strength(run, t)),
    }
}

/// The strength of the current goal's attractor, read before each
/// iteration so that an ending can say how it changed.
pub fn strength_now(run: &Run) -> f64 {
    attractor_strength(run, run.goal as usize)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::run::tests::run;

    #[test]
    fn a_story_says_who_won_how_far_it_moved_and_how_the_strengths_changed() {
        let mut r = run(Policy::Alvis, 2);
        for _ in 0..40 {
            r.step();
        }
        let before = Before::of(&r);
        let winner = r.winner();
        let event = r.step();
        let story = before.told(&r, &event);
        let push = story.push.expect("ALVIS has a winner");
        assert_eq!(push.winner, winner);
        assert_eq!(story.at, 41);
        if event.ended().is_none() {
            assert!(push.strength.1 > push.strength.0, "step 6.2 strengthens the winner");
            assert!(push.moved > 0.0, "step 6.1 moves it");
            assert!(push.runner_up.is_some_and(|(i, d)| i != winner && d <= push.activation));
        }
        assert!(story.largest > 0.0 && story.moved > 0.0 && !story.stalled());
    }

    #[test]
    fn an_achieved_goal_tells_its_time_and_the_do_be_s_new_strength() {
        let mut r = run(Policy::Alvis, 2);
        loop {
            let before = Before::of(&r);
            let event = r.step();
            if let Event::Achieved(record) = event {
                let ending = before.told(&r, &event).ending.expect("it ended");
                assert_eq!(ending.record, record);
                assert_eq!(ending.learner, Learner::DoBe);
                assert_eq!(ending.strength.1, r.alvis.do_be[record.goal as usize].strength);
                assert!(ending.strength.1 > ending.strength.0);
                break;
            }
        }
    }
}
