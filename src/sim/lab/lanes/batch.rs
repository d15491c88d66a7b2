//! A batch: up to [`LANES`] runs that share one network, advanced one
//! iteration at a time together. Each iteration has three phases: the new
//! angles θ' of every lane (steps 2 and 3, then the network's error channel
//! and step 4, in lanes), the new position units X' (the trunk's kinematics or
//! the network's forward pass in lanes), and the judgement and reinforcement
//! (steps 5 and 6). θ and X stay in the batch's lanes across iterations; a
//! plain run's units and generator too ([`plain`](super::plain)), so that
//! only a goal's end, or a reader, takes them back into the run. A lane whose
//! run needs something the lanes do not cover (the exact Jacobian, the
//! pincer's body, the goal network, the random policy) takes the scalar code
//! for that part, on its run.

mod phases;

use super::kinematics::Trunks;
use super::plain::{Plain, is_plain};
use super::rng::Mask;
use super::{LANES, Wide, splat};
use crate::sim::model::agent::arm::Arm;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::body::robot::{COORDS, JOINTS, Kind};
use crate::sim::model::net::fk_net::{FkNet, HIDDEN};
use crate::sim::model::run::{Event, Run};

/// With this few runs or fewer, stepping each alone is cheaper than the
/// eight lanes: since the single run's own error channel (issue 21) a batch
/// step costs about as much as four runs stepped alone (`alvis-tui
/// --headless --threads 1 --goals 300`, by CPU time: three runs 0.13 s alone
/// against 0.16 s in lanes; four, over 1,500 goals, 1.02 s against 0.94 s).
const SCALAR_BELOW: usize = 3;

/// A run in a lane, with the caller's name for it.
pub(crate) struct Slot {
    /// The caller's job number.
    pub job: usize,
    /// The run.
    pub run: Run,
}

/// The lanes' values, owned by the batch so that no kernel returns or zeroes
/// them: θ and X now, θ' and X' being formed, e(X), e(θ) and the scratch.
struct Values {
    theta: [Wide; JOINTS],
    x: [Wide; COORDS],
    next: [Wide; JOINTS],
    x_next: [Wide; COORDS],
    error: [Wide; COORDS],
    e_theta: [Wide; JOINTS],
    delta: [Wide; HIDDEN],
    predicted: [Wide; COORDS],
    /// With a plain lane whose X' is the network's estimate (`judged`), the
    /// real tip at θ' of every lane, step 5's judge; else X' itself judges.
    tip: [Wide; 2],
    judged: bool,
}

impl Default for Values {
    fn default() -> Self {
        Self {
            theta: [splat(0.0); JOINTS],
            x: [splat(0.0); COORDS],
            next: [splat(0.0); JOINTS],
            x_next: [splat(0.0); COORDS],
            error: [splat(0.0); COORDS],
            e_theta: [splat(0.0); JOINTS],
            delta: [splat(0.0); HIDDEN],
            predicted: [splat(0.0); COORDS],
            tip: [splat(0.0); 2],
            judged: false,
        }
    }
}

/// Up to [`LANES`] runs in lock-step.
pub(crate) struct Batch<'n> {
    net: &'n FkNet,
    arch: pulp::Arch,
    slots: [Option<Slot>; LANES],
    trunks: Trunks,
    /// The lanes whose θ and X are in `values` (a plain lane's only current
    /// copy; any other's equal to its run's).
    loaded: Mask,
    plain: Box<Plain>,
    values: Box<Values>,
    /// The lanes whose goal ended in the last step.
    ended: Mask,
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
            loaded: [false; LANES],
            plain: Box::default(),
            values: Box::default(),
            ended: [false; LANES],
        }
    }

    /// The first lane without a run.
    pub fn free_lane(&self) -> Option<usize> {
        self.slots.iter().position(Option::is_none)
    }

    /// How many lanes have a run.
    pub fn len(&self) -> usize {
        self.slots.iter().flatten().count()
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
        self.loaded[l] = false;
        self.plain.on[l] = false;
    }

    /// The runs in the lanes, each brought up to date (the tests' view: the
    /// experiments read only runs whose goal just ended, see [`Batch::ended`]).
    #[cfg(test)]
    pub fn slots(&mut self) -> impl Iterator<Item = &Slot> {
        for l in 0..LANES {
            self.store(l);
        }
        self.slots.iter().flatten()
    }

    /// The runs whose goal ended in the last step (up to date: a goal's end
    /// takes a run out of the lanes).
    pub fn ended(&self) -> impl Iterator<Item = &Slot> {
        self.slots
            .iter()
            .zip(self.ended)
            .filter_map(|(s, ended)| s.as_ref().filter(|_| ended))
    }

    /// Take out every run for which `done` holds, freeing its lane.
    pub fn take(&mut self, done: impl Fn(&Run) -> bool) -> Vec<Slot> {
        let mut taken = Vec::new();
        for l in 0..LANES {
            if self.slots[l].as_ref().is_some_and(|s| done(&s.run)) {
                self.release(l);
                taken.extend(self.slots[l].take());
            }
        }
        taken
    }

    /// Lane `l`'s state back into its run, if the lanes hold it.
    fn store(&mut self, l: usize) {
        let Some(slot) = self.slots[l].as_mut().filter(|_| self.loaded[l]) else {
            return;
        };
        if self.plain.on[l] {
            self.plain.store(l, &mut slot.run);
            let v = &self.values;
            slot.run.arm = Arm {
                theta: lane(&v.theta, l),
                x: lane(&v.x, l),
            };
        }
    }

    /// Lane `l`'s state back into its run, which holds it from now on.
    fn release(&mut self, l: usize) {
        self.store(l);
        self.loaded[l] = false;
        self.plain.on[l] = false;
    }

    /// Lane `l` takes its run's θ and X, and a plain run's units.
    fn load(&mut self, l: usize) {
        let Some(Slot { run, .. }) = &self.slots[l] else { return };
        put(&mut self.values.theta, l, &run.arm.theta);
        put(&mut self.values.x, l, &run.arm.x);
        if is_plain(run) {
            self.plain.load(l, run);
        }
        self.loaded[l] = true;
    }

    /// One iteration of every run; returns how many goals ended.
    pub fn step(&mut self) -> u32 {
        self.ended = [false; LANES];
        if self.len() <= SCALAR_BELOW {
            for l in 0..LANES {
                self.release(l);
            }
            let mut ended = 0;
            for (slot, flag) in self.slots.iter_mut().zip(&mut self.ended) {
                if let Some(slot) = slot {
                    *flag = slot.run.step() != Event::Searching;
                    ended += u32::from(*flag);
                }
            }
            return ended;
        }
        for l in 0..LANES {
            if self.slots[l].is_some() && !self.loaded[l] {
                self.load(l);
            }
        }
        let mut winners = self.search();
        self.channel(&winners);
        self.next_angles(&mut winners);
        self.positions();
        self.settle(&winners)
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::sim::model::agent::arm::PositionSource;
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
            // Fewer don't-bes, or more than the lanes hold (that run searches alone).
            7 => preset.alvis.m = if seed.is_multiple_of(2) { 3 } else { 9 },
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
                for (l, slot) in batch.slots().enumerate() {
                    let lane = &slot.run;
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
    fn plain_runs_are_held_in_the_lanes_and_the_others_are_not() {
        // The lock-step tests above pass whichever path a lane takes: this
        // one says which it takes. 0: paper; 1: random; 4: exact Jacobian;
        // 8: the goal network; 2, 3: ablations, 5: X from the network and
        // 18: a remedy of step 5.1 (all four still plain).
        let choices = [0, 1, 2, 3, 4, 5, 18, 8];
        let net = variant("paper", 0, 1).1;
        let mut batch = Batch::new(&net);
        for (l, &choice) in choices.iter().enumerate() {
            let (preset, net) = variant("paper", choice, 3 + l as u64);
            batch.insert(l, l, Run::new(preset, net));
        }
        for _ in 0..50 {
            batch.step();
        }
        let expected = choices.map(|c| matches!(c, 0 | 2 | 3 | 5 | 18));
        assert_eq!(batch.plain.on, expected);
        assert_eq!(batch.loaded, [true; LANES]);
    }

    #[test]
    fn runs_with_x_from_the_network_are_judged_at_the_real_tip_as_alone() {
        // Long enough for goals to be achieved, the network's X' and the real
        // tip differing (and mixed with runs whose X is the real one).
        lock_step_equals_alone("fast", [5; LANES], 4, 1500).unwrap();
        lock_step_equals_alone("paper", [5, 0, 5, 5, 0, 5, 5, 5], 6, 3000).unwrap();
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
