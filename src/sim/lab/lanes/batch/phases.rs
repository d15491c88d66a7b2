//! The phases of one lock-step iteration: steps 2 and 3 (the winners and
//! e(X)), the error channel e(X) → e(θ), step 4 (θ'), the position units X',
//! and steps 5 and 6 with the bookkeeping.

use super::{Batch, Slot, lane, put, through_network};
use crate::sim::lab::lanes::kinematics::TrunkForward;
use crate::sim::lab::lanes::net::{JointError, Predict};
use crate::sim::lab::lanes::plain::{NextAngles, Reinforce, Search};
use crate::sim::lab::lanes::rng::Mask;
use crate::sim::lab::lanes::{LANES, Wide, bits, select, splat};
use crate::sim::model::agent::alvis::Alvis;
use crate::sim::model::agent::arm::{Arm, PositionSource};
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::body::robot::{COORDS, Config, JOINTS, Kind};
use crate::sim::model::run::{Event, body};

/// The lanes whose angles did not change, bit for bit.
fn standing(next: &[Wide; JOINTS], theta: &[Wide; JOINTS]) -> Mask {
    let mut moved = [0u64; LANES];
    for (next, theta) in next.iter().zip(theta) {
        for l in 0..LANES {
            moved[l] |= next[l].to_bits() ^ theta[l].to_bits();
        }
    }
    moved.map(|m| m == 0)
}

/// Every lane that stands still keeps its X, in one blend (an empty lane's
/// values are never read).
fn keep_standing(x_next: &mut [Wide; COORDS], x: &[Wide; COORDS], still: Mask) {
    if still.iter().any(|&s| s) {
        let keep = bits(&still);
        for (next, x) in x_next.iter_mut().zip(x) {
            *next = select(&keep, x, next);
        }
    }
}

impl Batch<'_> {
    /// Steps 2 and 3 in the lanes that go through the network's error
    /// channel: the plain lanes together, the others each alone. e(X) of
    /// every other lane is zero.
    pub(super) fn search(&mut self) -> [Option<usize>; LANES] {
        let v = &mut *self.values;
        let plain = self.plain.on;
        let in_lanes = if plain.iter().any(|&p| p) {
            self.arch.dispatch(Search {
                plain: &mut self.plain,
                x: &v.x,
                error: &mut v.error,
            })
        } else {
            [0; LANES]
        };
        let mut winners = [None; LANES];
        for (l, slot) in self.slots.iter().enumerate() {
            match slot.as_ref().map(|s| &s.run) {
                _ if plain[l] => winners[l] = Some(in_lanes[l]),
                Some(run) if through_network(run) => {
                    let (winner, e) = run.search();
                    winners[l] = Some(winner);
                    put(&mut v.error, l, &e);
                }
                _ => put(&mut v.error, l, &Config::zeros()),
            }
        }
        winners
    }

    /// Step 4's e(θ) through the network's error channel in every lane.
    pub(super) fn channel(&mut self, winners: &[Option<usize>; LANES]) {
        let v = &mut *self.values;
        // An error of zeros (of either sign) comes back through the channel
        // as +0 exactly: every product is a zero, and nalgebra's sums start
        // from +0, to which adding a zero of either sign gives +0. Runs
        // without don't-bes, and stalled literal runs, spend most iterations
        // there.
        // (Folded without a branch: an early exit per element cost 15% of
        // such a run's bookkeeping. A zero of either sign is the one value
        // whose bits shifted left by one are all zero.)
        let silent = v.error.iter().flatten().fold(0u64, |any, e| any | e.to_bits() << 1) == 0;
        if winners.iter().any(Option::is_some) && !silent {
            self.arch.dispatch(JointError {
                net: self.net,
                theta: &v.theta,
                error: &v.error,
                delta: &mut v.delta,
                out: &mut v.e_theta,
            });
        } else {
            v.e_theta = [splat(0.0); _];
        }
    }

    /// Step 4, θ' of every lane: the plain lanes together, the others each
    /// alone (an ALVIS run off the network also finds its winner here).
    pub(super) fn next_angles(&mut self, winners: &mut [Option<usize>; LANES]) {
        let v = &mut *self.values;
        self.arch.dispatch(NextAngles {
            plain: &self.plain,
            theta: &v.theta,
            e_theta: &v.e_theta,
            out: &mut v.next,
        });
        for (l, slot) in self.slots.iter_mut().enumerate() {
            let Some(Slot { run, .. }) = slot.as_mut().filter(|_| !self.plain.on[l]) else {
                continue;
            };
            let next = match run.policy {
                Policy::Random => run.random_angles(),
                Policy::Alvis if winners[l].is_some() => run.next_angles(&lane(&v.e_theta, l)),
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
            };
            put(&mut v.next, l, &next);
        }
    }

    /// X' of every lane at its θ', from the trunk's kinematics or the network
    /// in lanes, or alone for a body the lanes do not cover.
    pub(super) fn positions(&mut self) {
        let estimated = self.plain.estimated();
        let v = &mut *self.values;
        // A run whose angles did not change keeps its X: X is always the
        // sensing of θ (a run in a batch starts from Run::new and every step
        // senses its new θ), and sensing is a function of θ's bits. Runs
        // without don't-bes, and stalled literal runs, stand still so.
        let still = standing(&v.next, &v.theta);
        let runs = self.slots.each_ref().map(|s| s.as_ref().map(|s| &s.run));
        let moving = |source: PositionSource| {
            (0..LANES).any(|l| !still[l] && runs[l].is_some_and(|r| r.preset.position_source == source))
        };
        // A plain lane whose X comes from the network is judged at its real
        // tip, the trunk's at θ' (standing still or not).
        let judged = estimated.iter().any(|&e| e);
        if moving(PositionSource::Arm) || judged {
            self.arch.dispatch(TrunkForward {
                trunks: &self.trunks,
                theta: &v.next,
                out: &mut v.x_next,
            });
        }
        if judged {
            v.tip = [v.x_next[0], v.x_next[1]];
        }
        v.judged = judged;
        let predicted = moving(PositionSource::Network);
        if predicted {
            self.arch.dispatch(Predict {
                net: self.net,
                theta: &v.next,
                out: &mut v.predicted,
            });
        }
        keep_standing(&mut v.x_next, &v.x, still);
        for (l, run) in runs.iter().enumerate() {
            let Some(run) = run else { continue };
            let sensed = (run.preset.position_source, run.preset.robot.kind);
            match (still[l], sensed) {
                (true, _) | (false, (PositionSource::Arm, Kind::Trunk)) => {}
                (false, (PositionSource::Network, _)) if predicted => {
                    for (next, p) in v.x_next.iter_mut().zip(&v.predicted) {
                        next[l] = p[l];
                    }
                }
                _ => put(&mut v.x_next, l, &body(&run.preset, &run.net).sense(&lane(&v.next, l))),
            }
        }
        if judged {
            let keep = bits(&estimated);
            v.tip = [0, 1].map(|i| select(&keep, &v.tip[i], &v.x_next[i]));
        }
    }

    /// Steps 5 and 6 and the bookkeeping: a plain lane whose goal goes on
    /// reinforces in lanes; a goal's end, and every other lane, takes the
    /// scalar code on the run. θ' and X' become θ and X.
    pub(super) fn settle(&mut self, winners: &[Option<usize>; LANES]) -> u32 {
        let v = &self.values;
        let tip = if v.judged { &v.tip } else { &[v.x_next[0], v.x_next[1]] };
        let satisfied = self.plain.satisfied(tip);
        let mut failed = [false; LANES];
        let mut ended = 0;
        for l in 0..LANES {
            let Some(slot) = self.slots[l].as_mut() else { continue };
            let run = &mut slot.run;
            if self.plain.on[l] && !satisfied[l] && run.iterations_this_goal + 1 < run.preset.max_iterations_per_goal {
                failed[l] = true;
                let event = run.conclude(false);
                debug_assert_eq!(event, Event::Searching);
                continue;
            }
            self.ended[l] = self.settle_alone(l, winners[l]);
            ended += u32::from(self.ended[l]);
        }
        if failed.iter().any(|&f| f) {
            self.arch.dispatch(Reinforce {
                plain: &mut self.plain,
                failed,
                x: &self.values.x_next,
            });
        }
        // Copied, not swapped: every step writes θ' and X' of every lane
        // that has a run before reading them, and a copy moves half the bytes.
        let v = &mut *self.values;
        v.theta = v.next;
        v.x = v.x_next;
        ended
    }

    /// Lane `l`'s steps 5 and 6 and bookkeeping on its run, the lanes' state
    /// written back first and, for a plain run, taken again after (its next
    /// goal's units). True when the goal ended.
    fn settle_alone(&mut self, l: usize, winner: Option<usize>) -> bool {
        let plain = self.plain.on[l];
        self.store(l);
        let v = &self.values;
        let arm = Arm {
            theta: lane(&v.next, l),
            x: lane(&v.x_next, l),
        };
        let Some(Slot { run, .. }) = self.slots[l].as_mut() else {
            return false;
        };
        let event = run.settle(winner, arm);
        if plain {
            self.plain.load(l, run);
        }
        event != Event::Searching
    }
}
