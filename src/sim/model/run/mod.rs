//! One run: the arm, the policy that moves it, the random generator, the
//! counters and the time-per-goal history. [`Run::step`] is one iteration of
//! the paper's loop; everything a run is serialises, so a run can be saved and
//! resumed bit for bit.

pub(crate) mod bins;
pub(crate) mod checks;
pub(crate) mod edits;
pub(crate) mod finite;
mod fold;
pub(crate) mod goal_inputs;
pub mod journal;
pub mod live;
mod records;

pub use records::{Event, GoalRecord};

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::alvis::Alvis;
use crate::sim::model::agent::arm::{Arm, Body};
use crate::sim::model::agent::goal_inputs::{GoalInputs, Judged};
use crate::sim::model::agent::params::GoalsAs;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::agent::random_walk;
use crate::sim::model::body::robot::{Angles, Config};
use crate::sim::model::goals::schedule;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::net::fk_train::random_angles;
use crate::sim::model::preset::Preset;
use crate::sim::model::rng::SimRng;
use crate::sim::model::run::bins::GoalBins;

/// The whole state of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// Every parameter.
    pub preset: Preset,
    /// The trained θ → X network.
    pub net: FkNet,
    /// The controller now moving the arm.
    pub policy: Policy,
    /// The ALVIS network (kept while the random policy runs, so switching
    /// back resumes what was learned).
    pub alvis: Alvis,
    /// The arm.
    pub arm: Arm,
    /// The current goal t.
    pub goal: u32,
    /// Iterations spent on the current goal.
    pub iterations_this_goal: u64,
    /// Iterations since the run began.
    pub total_iterations: u64,
    /// Every goal ended so far, in order.
    pub history: Vec<GoalRecord>,
    /// The run's random generator.
    pub rng: SimRng,
    /// When set, goals come from this generator instead of `rng`, so that
    /// two runs with the same seed see the same goal sequence whatever else
    /// they draw (the explorer's side-by-side comparison).
    #[serde(default)]
    pub goal_stream: Option<SimRng>,
    /// The oldest goals, folded into bins once the explorer has kept
    /// [`crate::sim::model::run::bins::KEEP`] records; absent from files while empty.
    #[serde(default, skip_serializing_if = "GoalBins::is_empty")]
    pub folded: GoalBins,
    /// The goal network when goals are inputs, absent from files otherwise;
    /// boxed, as the explorer keeps many checkpoints of a run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_inputs: Option<Box<GoalInputs>>,
}

/// The parts of a preset and network an iteration reads.
pub fn body<'a>(preset: &'a Preset, net: &'a FkNet) -> Body<'a> {
    Body {
        trunk: &preset.robot,
        net,
        source: preset.position_source,
    }
}

impl Run {
    /// Figure 4 step 0 (units with small random weights, a random legal θ),
    /// then step 1 (the first goal), all from the preset's seed.
    pub fn new(preset: Preset, net: FkNet) -> Self {
        let mut rng = SimRng::seed_from(preset.seed);
        let alvis = Alvis::new(preset.goals.len(), &preset.alvis, &mut rng);
        let theta = random_angles(&preset.robot, &mut rng);
        let arm = Arm::at(&body(&preset, &net), theta);
        let goal_inputs =
            (preset.alvis.goals_as == GoalsAs::Inputs).then(|| Box::new(GoalInputs::new(preset.seed, &arm.x)));
        let goal = schedule::step_one(preset.schedule.as_ref(), 0, preset.goals.len() as u32, &mut rng);
        Self {
            policy: preset.policy,
            preset,
            net,
            alvis,
            arm,
            goal,
            iterations_this_goal: 0,
            total_iterations: 0,
            history: Vec::new(),
            rng,
            goal_stream: None,
            folded: GoalBins::default(),
            goal_inputs,
        }
    }

    /// A run whose goals come from a stream of their own, seeded from the
    /// preset's seed: two paired runs of one preset and seed (ALVIS and the
    /// random baseline, say) are posed the same goals in the same order.
    pub fn paired(preset: Preset, net: FkNet) -> Self {
        let mut run = Self::new(preset, net);
        run.goal_stream = Some(SimRng::seed_from(crate::sim::model::rng::derive_seed(
            run.preset.seed,
            u64::MAX,
        )));
        run.goal = run.next_goal();
        run
    }

    /// Step 1: choose the next goal at random.
    fn next_goal(&mut self) -> u32 {
        let n = self.preset.goals.len() as u32;
        let ended = self.goals_ended();
        let stream = match &mut self.goal_stream {
            Some(stream) => stream,
            None => &mut self.rng,
        };
        schedule::step_one(self.preset.schedule.as_ref(), ended, n, stream)
    }

    /// One iteration of the current policy, then the bookkeeping of a goal's
    /// end: step 5.5's "go to step 1", or abandonment at the cap.
    pub fn step(&mut self) -> Event {
        let (theta, winner) = match self.policy {
            Policy::Alvis => {
                let (winner, error) = self.search();
                let body = body(&self.preset, &self.net);
                let e_theta = Alvis::joint_error(&body, &self.arm.theta, &error, self.preset.alvis.ablation);
                (self.next_angles(&e_theta), Some(winner))
            }
            Policy::Random => (self.random_angles(), None),
        };
        let x = body(&self.preset, &self.net).sense(&theta);
        self.settle(winner, Arm { theta, x })
    }

    /// ALVIS's steps 2 and 3 for the current goal: the winning don't-be and
    /// the error it forms with the do-be.
    pub(crate) fn search(&self) -> (usize, Config) {
        let (t, ablation) = (self.goal as usize, self.preset.alvis.ablation);
        match &self.goal_inputs {
            None => self.alvis.search(t, &self.arm.x, ablation),
            Some(g) => g.search(
                &self.alvis,
                (t, self.target(), self.goal_start()),
                &self.arm.x,
                ablation,
            ),
        }
    }

    /// The random baseline's move.
    pub(crate) fn random_angles(&mut self) -> Angles {
        random_walk::next_angles(&self.preset.robot, self.preset.alvis.q, &self.arm.theta, &mut self.rng)
    }

    /// ALVIS's step 4 once the joint error e(θ) is known: the new angles.
    pub(crate) fn next_angles(&self, e_theta: &Angles) -> Angles {
        Alvis::next_angles(
            &self.preset.alvis,
            &body(&self.preset, &self.net),
            &self.arm.theta,
            e_theta,
        )
    }

    /// The arm moved to `arm`: judge the goal on the real arm, reinforce
    /// (ALVIS's steps 5 and 6, with the don't-be that won), then the
    /// bookkeeping.
    pub(crate) fn settle(&mut self, winner: Option<usize>, arm: Arm) -> Event {
        self.record_goal_start();
        self.arm = arm;
        let t = self.goal as usize;
        let satisfied = self
            .preset
            .goals
            .satisfied(t, &self.arm.real(&body(&self.preset, &self.net)));
        match winner {
            Some(winner) if self.goal_inputs.is_some() => {
                self.reinforce_goal_inputs(Judged {
                    goal: t,
                    winner,
                    satisfied,
                });
            }
            Some(winner) => {
                let goals = &self.preset.goals;
                let depth = |x: &Config| crate::sim::model::goals::depth::depth(goals, t, x);
                let judged = satisfied.then_some(&depth as &dyn Fn(&Config) -> f64);
                self.alvis
                    .reinforce(&self.preset.alvis, (t, winner), judged, &self.arm.x, &mut self.rng);
            }
            None => {}
        }
        self.conclude(satisfied)
    }

    /// The bookkeeping after one iteration: count it, and when the goal was
    /// satisfied or hit the cap, record it and choose the next (step 1).
    pub(crate) fn conclude(&mut self, satisfied: bool) -> Event {
        self.iterations_this_goal += 1;
        self.total_iterations += 1;
        let capped = !satisfied && self.iterations_this_goal >= self.preset.max_iterations_per_goal;
        if !satisfied && !capped {
            return Event::Searching;
        }
        let record = GoalRecord {
            goal: self.goal,
            iterations: self.iterations_this_goal,
            capped,
            interrupted: false,
        };
        self.history.push(record);
        self.iterations_this_goal = 0;
        self.goal = self.next_goal();
        if capped {
            Event::Capped(record)
        } else {
            Event::Achieved(record)
        }
    }

    /// A copy of everything but the goal history, which only ever grows by
    /// appending: a checkpoint keeps its length instead of a copy of it.
    #[must_use]
    pub fn without_history(&self) -> Run {
        Run {
            preset: self.preset.clone(),
            net: self.net.clone(),
            policy: self.policy,
            alvis: self.alvis.clone(),
            arm: self.arm.clone(),
            goal: self.goal,
            iterations_this_goal: self.iterations_this_goal,
            total_iterations: self.total_iterations,
            history: Vec::new(),
            rng: self.rng.clone(),
            goal_stream: self.goal_stream.clone(),
            folded: self.folded.clone(),
            goal_inputs: self.goal_inputs.clone(),
        }
    }

    /// The real tip `a` of the arm now (no extra kinematics when X is read
    /// from the arm).
    pub fn tip(&self) -> (f64, f64) {
        self.arm.real_tip(&body(&self.preset, &self.net))
    }

    /// The winning don't-be of the current goal at the current position
    /// (step 2), as the explorer shows it.
    pub fn winner(&self) -> usize {
        self.alvis.winner(self.goal as usize, &self.arm.x)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::sim::model::preset::DEFAULT_PRESET;

    /// A fresh run of the default preset with its shipped network.
    pub(crate) fn fresh() -> Run {
        let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        Run::new(preset, net)
    }

    /// A fresh run of the default preset under `policy` from `seed`.
    pub(crate) fn run(policy: Policy, seed: u64) -> Run {
        let mut preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        preset.seed = seed;
        preset.policy = policy;
        Run::new(preset, net)
    }

    #[test]
    fn same_seed_same_run_different_seed_different_run() {
        for policy in [Policy::Alvis, Policy::Random] {
            let mut a = run(policy, 3);
            let mut b = run(policy, 3);
            let mut c = run(policy, 4);
            for _ in 0..3000 {
                a.step();
                b.step();
                c.step();
            }
            assert_eq!(a, b);
            assert_ne!(a.arm, c.arm);
        }
    }

    #[test]
    fn counters_and_history_agree() {
        let mut r = run(Policy::Alvis, 9);
        r.run_goals(20);
        let sum: u64 = r.history.iter().map(|g| g.iterations).sum();
        assert_eq!(sum + r.iterations_this_goal, r.total_iterations);
        assert!(r.preset.robot.is_legal(&r.arm.theta));
        assert!(r.alvis.validate(r.preset.goals.len(), &r.preset.alvis).is_ok());
    }

    #[test]
    fn achieving_a_goal_records_the_tip_in_its_do_be() {
        let mut r = run(Policy::Alvis, 2);
        loop {
            let goal = r.goal as usize;
            if let Event::Achieved(rec) = r.step() {
                assert_eq!(rec.goal as usize, goal);
                assert_eq!(r.alvis.do_be[goal].w_out, r.arm.x);
                assert!(r.alvis.do_be[goal].strength > 0.0);
                break;
            }
        }
    }

    #[test]
    fn paired_runs_are_posed_the_same_goals() {
        let mut alvis = Run::paired(run(Policy::Alvis, 5).preset, run(Policy::Alvis, 5).net);
        let mut random = run(Policy::Random, 5);
        random = Run::paired(random.preset, random.net);
        alvis.run_goals(30);
        random.run_goals(30);
        let goals = |r: &Run| r.history.iter().map(|g| g.goal).collect::<Vec<_>>();
        assert_eq!(goals(&alvis), goals(&random));
        assert_ne!(alvis.history, random.history, "but they take different times");
        // Unpaired runs draw goals from their one generator, as before.
        assert!(run(Policy::Alvis, 5).goal_stream.is_none());
    }

    #[test]
    fn a_goal_is_abandoned_at_the_cap() {
        let mut r = run(Policy::Random, 1);
        r.preset.max_iterations_per_goal = 1;
        let event = r.step();
        let rec = event.ended().expect("a cap of one ends every goal");
        assert_eq!(rec.iterations, 1);
        assert_eq!(matches!(event, Event::Capped(_)), rec.capped);
    }
}
