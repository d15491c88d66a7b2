//! A batch: up to [`LANES`] runs that share one network, advanced one
//! iteration at a time together. Each iteration has three phases: the new
//! angles θ' of every lane (ALVIS's network error channel in lanes), the new
//! position units X' (the trunk's kinematics or the network's forward pass in
//! lanes), and the judgement and reinforcement, per lane through the scalar
//! code. A lane whose run needs something the lanes do not cover (the exact
//! Jacobian, the pincer's body) takes the scalar step for that part.

use super::kinematics::{TrunkForward, Trunks, gather_angles};
use super::net::{JointError, Predict};
use super::{LANES, Wide, splat};
use crate::sim::model::agent::alvis::Alvis;
use crate::sim::model::agent::arm::{Arm, PositionSource};
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::body::robot::{Angles, COORDS, JOINTS, Kind};
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::run::{Event, Run, body};

/// With this few runs or fewer, stepping each alone is cheaper than the
/// eight-lane kernels (`cargo bench --bench lanes`: eight lanes of the error
/// channel cost about three scalar passes).
const SCALAR_BELOW: usize = 2;

/// A run in a lane, with the caller's name for it.
pub(crate) struct Slot {
    /// The caller's job number.
    pub job: usize,
    /// The run.
    pub run: Run,
}

/// Up to [`LANES`] runs in lock-step.
pub(crate) struct Batch<'n> {
    net: &'n FkNet,
    arch: pulp::Arch,
    slots: [Option<Slot>; LANES],
    trunks: Trunks,
}

/// Lane `l` of wide values as a nalgebra vector.
fn lane<const N: usize>(v: &[Wide; N], l: usize) -> nalgebra::SVector<f64, N> {
    nalgebra::SVector::from_fn(|i, _| v[i][l])
}

/// Put a vector into lane `l`.
fn put<const N: usize>(v: &mut [Wide; N], l: usize, value: &nalgebra::SVector<f64, N>) {
    for (i, v) in v.iter_mut().enumerate() {
        v[l] = value[i];
    }
}

/// True when the run's e(θ) comes from the network's error channel.
fn through_network(run: &Run) -> bool {
    run.policy == Policy::Alvis && !run.preset.alvis.ablation.exact_jacobian
}

impl<'n> Batch<'n> {
    /// An empty batch whose runs all use `net`.
    pub fn new(net: &'n FkNet) -> Self {
        Self {
            net,
            arch: *crate::sim::model::simd::ARCH,
            slots: std::array::from_fn(|_| None),
            trunks: Trunks::default(),
        }
    }

    /// The first lane without a run.
    pub fn free_lane(&self) -> Option<usize> {
        self.slots.iter().position(Option::is_none)
    }

    /// True when no lane has a run.
    pub fn is_empty(&self) -> bool {
        self.slots.iter().all(Option::is_none)
    }

    /// Put a run into free lane `l`. The lanes compute with the batch's
    /// network, so the run must carry the same one.
    pub fn insert(&mut self, l: usize, job: usize, run: Run) {
        assert!(self.slots[l].is_none(), "lane {l} is taken");
        assert!(run.net == *self.net, "a batch's runs share one network");
        // A zero error returns +0 only through finite weights (see next_angles).
        assert!(self.net.is_finite(), "a run's network is finite");
        if run.preset.robot.kind == Kind::Trunk {
            self.trunks.set(l, &run.preset.robot);
        }
        self.slots[l] = Some(Slot { job, run });
    }

    /// The runs in the lanes.
    pub fn slots(&self) -> impl Iterator<Item = &Slot> {
        self.slots.iter().flatten()
    }

    /// Take out every run for which `done` holds, freeing its lane.
    pub fn take(&mut self, done: impl Fn(&Run) -> bool) -> Vec<Slot> {
        self.slots
            .iter_mut()
            .filter(|s| s.as_ref().is_some_and(|s| done(&s.run)))
            .filter_map(Option::take)
            .collect()
    }

    /// One iteration of every run; returns how many goals ended.
    pub fn step(&mut self) -> u32 {
        if self.slots.iter().flatten().count() <= SCALAR_BELOW {
            let runs = self.slots.iter_mut().flatten().map(|s| &mut s.run);
            return runs.map(|run| u32::from(run.step() != Event::Searching)).sum();
        }
        let (theta, winners) = self.next_angles();
        let x = self.positions(&theta);
        let mut ended = 0;
        for (l, slot) in self.slots.iter_mut().enumerate() {
            let (Some(slot), Some(theta)) = (slot, theta[l]) else {
                continue;
            };
            let event = slot.run.settle(winners[l], Arm { theta, x: lane(&x, l) });
            ended += u32::from(event != Event::Searching);
        }
        ended
    }

    /// Steps 2 and 3, each lane alone, in the lanes that go through the
    /// network's error channel: the winners, and θ and e(X) side by side.
    /// (Gathering every lane's units into lanes cost more than the
    /// competition it would vectorise: measured 20% slower overall.)
    fn search(&self) -> ([Option<usize>; LANES], [Wide; JOINTS], [Wide; COORDS]) {
        let mut theta = [splat(0.0); JOINTS];
        let mut error = [splat(0.0); COORDS];
        let mut winners = [None; LANES];
        for (l, slot) in self.slots.iter().enumerate() {
            if let Some(Slot { run, .. }) = slot.as_ref().filter(|s| through_network(&s.run)) {
                let (winner, e) = run.search();
                winners[l] = Some(winner);
                put(&mut theta, l, &run.arm.theta);
                put(&mut error, l, &e);
            }
        }
        (winners, theta, error)
    }

    /// Phase one: θ' of every lane, and the don't-be that won in ALVIS lanes.
    fn next_angles(&mut self) -> ([Option<Angles>; LANES], [Option<usize>; LANES]) {
        let (winners, theta, error) = self.search();
        let mut winners = winners;
        // An error of zeros (of either sign) comes back through the channel
        // as +0 exactly: every product is a zero, and nalgebra's sums start
        // from +0, to which adding a zero of either sign gives +0. Runs
        // without don't-bes, and stalled literal runs, spend most iterations
        // there.
        let silent = error.iter().flatten().all(|&e| e == 0.0);
        let e_theta = if winners.iter().any(Option::is_some) && !silent {
            self.arch.dispatch(JointError {
                net: self.net,
                theta: &theta,
                error: &error,
            })
        } else {
            [splat(0.0); JOINTS]
        };
        let mut next = [None; LANES];
        for (l, slot) in self.slots.iter_mut().enumerate() {
            let Some(Slot { run, .. }) = slot else { continue };
            next[l] = Some(match run.policy {
                Policy::Random => run.random_angles(),
                Policy::Alvis if winners[l].is_some() => run.next_angles(&lane(&e_theta, l)),
                Policy::Alvis => {
                    let (winner, e) = run.search();
                    winners[l] = Some(winner);
                    let body = body(&run.preset, &run.net);
                    run.next_angles(&Alvis::joint_error(
                        &body,
                        &run.arm.theta,
                        &e,
                        run.preset.alvis.ablation,
                    ))
                }
            });
        }
        (next, winners)
    }

    /// Phase two: X' of every lane at its θ', from the trunk's kinematics
    /// or the network in lanes, or alone for a body the lanes do not cover.
    fn positions(&self, next: &[Option<Angles>; LANES]) -> [Wide; COORDS] {
        let theta = gather_angles(next);
        let runs = self.slots.each_ref().map(|s| s.as_ref().map(|s| &s.run));
        // A run whose angles did not change keeps its X: X is always the
        // sensing of θ (a run in a batch starts from Run::new and every step
        // senses its new θ), and sensing is a function of θ's bits. Runs
        // without don't-bes, and stalled literal runs, stand still so.
        let still: [bool; LANES] = std::array::from_fn(|l| match (runs[l], next[l]) {
            (Some(run), Some(t)) => t
                .iter()
                .zip(run.arm.theta.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            _ => true,
        });
        let sensed = |r: &Run| (r.preset.position_source, r.preset.robot.kind);
        let moving = |source: PositionSource| {
            runs.iter()
                .zip(&still)
                .any(|(r, still)| !still && r.is_some_and(|r| r.preset.position_source == source))
        };
        let mut x = [splat(0.0); COORDS];
        if moving(PositionSource::Arm) {
            x = self.arch.dispatch(TrunkForward {
                trunks: &self.trunks,
                theta: &theta,
            });
        }
        let predicted = moving(PositionSource::Network).then(|| {
            self.arch.dispatch(Predict {
                net: self.net,
                theta: &theta,
            })
        });
        for (l, (run, next)) in runs.iter().zip(next).enumerate() {
            let (Some(run), Some(t)) = (run, next) else { continue };
            match (still[l], sensed(run), &predicted) {
                (true, _, _) => put(&mut x, l, &run.arm.x),
                (false, (PositionSource::Arm, Kind::Trunk), _) => {}
                (false, (PositionSource::Network, _), Some(p)) => put(&mut x, l, &lane(p, l)),
                _ => put(&mut x, l, &body(&run.preset, &run.net).sense(t)),
            }
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::sim::model::agent::recording::Recording;
    use crate::sim::model::preset::Preset;

    /// A shipped preset changed the way a comparison or a sweep changes it.
    fn variant(name: &str, choice: u8, seed: u64) -> (Preset, FkNet) {
        let mut preset = Preset::builtin(name).unwrap();
        let net = preset.builtin_network().unwrap();
        preset.seed = seed;
        let ablation = &mut preset.alvis.ablation;
        match choice % 10 {
            0 => {}
            1 => preset.policy = Policy::Random,
            2 => ablation.without_dont_bes = true,
            3 => ablation.without_do_bes = true,
            4 => ablation.exact_jacobian = true,
            5 => preset.position_source = PositionSource::Network,
            6 => preset.robot.segment_lengths[4] *= 1.5,
            // Fewer don't-bes: lanes with unequal subnetworks search alone.
            7 => preset.alvis.m = 3,
            // The remedies for the edge of the target change step 5.1 only.
            8 => preset.alvis.recording = Recording::InsideMargin,
            _ => {
                preset.alvis.recording = Recording::MoveTowards;
                preset.alvis.record_rate = 0.3;
            }
        }
        // The fourth bit: goals as inputs to the goal network, on top.
        if choice & 8 != 0 {
            preset.alvis.goals_as = crate::sim::model::agent::params::GoalsAs::Inputs;
        }
        (preset, net)
    }

    /// Runs of one batch, each also stepped alone; every state, goal record
    /// and random word must agree after every few iterations.
    fn lock_step_equals_alone(name: &str, choices: [u8; LANES], seed: u64, steps: usize) -> Result<(), TestCaseError> {
        let runs: Vec<Run> = (0..LANES)
            .map(|l| {
                let (preset, net) = variant(name, choices[l], seed.wrapping_add(l as u64));
                Run::new(preset, net)
            })
            .collect();
        let net = runs[0].net.clone();
        let mut alone = runs.clone();
        let mut batch = Batch::new(&net);
        for (l, run) in runs.into_iter().enumerate() {
            batch.insert(l, l, run);
        }
        for step in 1..=steps {
            batch.step();
            for run in &mut alone {
                run.step();
            }
            if step % 97 == 0 || step == steps {
                for (l, slot) in batch.slots.iter().enumerate() {
                    let lane = &slot.as_ref().unwrap().run;
                    prop_assert_eq!(
                        ron::to_string(lane).unwrap(),
                        ron::to_string(&alone[l]).unwrap(),
                        "lane {} after {} steps",
                        l,
                        step
                    );
                }
            }
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(12))]

        #[test]
        fn every_lane_is_the_scalar_run_bit_for_bit(
            name in prop::sample::select(vec!["paper", "figure4-literal", "fast"]),
            choices in prop::array::uniform8(any::<u8>()),
            seed in any::<u64>(),
        ) {
            lock_step_equals_alone(name, choices, seed, 400)?;
        }
    }

    #[test]
    fn runs_without_dont_bes_skip_the_channel_as_alone() {
        // Every strength starts at zero: the error is zero until a first success.
        lock_step_equals_alone("paper", [2; LANES], 5, 800).unwrap();
    }

    #[test]
    fn the_recording_remedies_run_in_lanes_as_alone() {
        // Long enough for every lane to achieve goals, so step 5.1's rule runs.
        lock_step_equals_alone("paper", [8, 9, 8, 9, 0, 8, 9, 1], 7, 3000).unwrap();
        lock_step_equals_alone("fast", [8, 9, 8, 9, 8, 9, 8, 9], 2, 600).unwrap();
    }

    #[test]
    fn the_pincer_runs_in_lanes_as_alone() {
        lock_step_equals_alone("pincer", [0, 1, 4, 5, 0, 1, 4, 5], 3, 300).unwrap();
    }

    #[test]
    fn the_goal_network_runs_in_lanes_as_alone() {
        // Long enough for many successes, so that the network trains in lanes.
        lock_step_equals_alone("paper", [8, 9, 10, 11, 12, 13, 14, 15], 7, 4000).unwrap();
        lock_step_equals_alone("fast", [8, 8, 8, 8, 12, 12, 13, 13], 2, 3000).unwrap();
    }

    #[test]
    fn a_long_literal_run_stays_identical() {
        // Past the point where the literal rule's output weights decay towards zero.
        lock_step_equals_alone("figure4-literal", [0; LANES], 11, 6000).unwrap();
    }
}
