//! Plain lanes: ALVIS runs whose whole iteration the lanes cover (do-be
//! units, a trunk, X read from it or from the network's forward pass, e(θ)
//! through the network's error channel), so
//! that steps 2 to 6 run in lanes and a run's state stays in them between
//! the ends of its goals. A goal's end (achieved or capped), and anything
//! else, takes the scalar code on the run itself, written back first.

use super::rng::{LaneRng, Mask};
use super::units::{GoalUnits, M_MAX, Rules};
use super::{LANES, Wide};
use crate::sim::model::agent::arm::PositionSource;
use crate::sim::model::agent::params::{GoalsAs, Variant};
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::body::robot::{COORDS, JOINTS, Kind};
use crate::sim::model::run::Run;

/// True when every step of `run` has a lane-wise form: ALVIS with do-be
/// units and at most [`M_MAX`] don't-bes, a trunk (X from its kinematics or
/// from the network's forward pass, the goal judged at the real tip), e(θ)
/// from the network, and one hand.
pub(crate) fn is_plain(run: &Run) -> bool {
    let (preset, alvis) = (&run.preset, &run.preset.alvis);
    run.policy == Policy::Alvis
        && run.goal_inputs.is_none()
        && alvis.goals_as == GoalsAs::Units
        && !alvis.ablation.exact_jacobian
        && (1..=M_MAX).contains(&(alvis.m as usize))
        && preset.robot.kind == Kind::Trunk
        && !preset.goals.both_hands
}

/// Step 4's move and the goal's key in every lane.
#[derive(Clone, Copy, Debug, Default)]
struct Reach {
    /// k_r and q.
    k_r: Wide,
    q: Wide,
    /// The joint limits, radians.
    lo: Wide,
    hi: Wide,
    /// The current goal's key: centre and half side.
    center: [Wide; 2],
    half: Wide,
}

/// The plain lanes' state: which lanes are plain, their current goal's
/// units, their rules and their generators.
#[derive(Clone, Debug, Default)]
pub(crate) struct Plain {
    /// The lanes whose runs are plain and held here.
    pub on: Mask,
    /// Of those, the lanes whose X is the network's estimate.
    estimated: Mask,
    units: GoalUnits,
    rules: Rules,
    reach: Reach,
    rng: LaneRng,
}

impl Plain {
    /// Lane `l` takes `run`'s rules, its current goal's units and key, and
    /// its generator: from here on the lane holds them.
    pub fn load(&mut self, l: usize, run: &Run) {
        let (alvis, t) = (&run.preset.alvis, run.goal as usize);
        let rules = &mut self.rules;
        let word = |on: bool| 0u64.wrapping_sub(u64::from(on));
        rules.pull[l] = word(!alvis.ablation.without_do_bes);
        rules.push[l] = word(!alvis.ablation.without_dont_bes);
        rules.output_noise[l] = word(alvis.variant == Variant::DontBeOutputNoise);
        (rules.eta[l], rules.p_minus[l], rules.cap[l]) = (alvis.eta, alvis.p_minus, alvis.strength_cap);
        (rules.k_s[l], rules.xi[l]) = (alvis.k_s, alvis.xi);
        let reach = &mut self.reach;
        (reach.k_r[l], reach.q[l]) = (alvis.k_r, alvis.q);
        (reach.lo[l], reach.hi[l]) = (run.preset.robot.min_angle(), run.preset.robot.max_angle());
        let key = run.preset.goals.region(t);
        (reach.center[0][l], reach.center[1][l], reach.half[l]) = (key.center.0, key.center.1, key.half);
        self.estimated[l] = run.preset.position_source == PositionSource::Network;
        self.units.load(l, &run.alvis, t);
        self.rng.load(l, &run.rng);
        self.on[l] = true;
    }

    /// The plain lanes whose X is the network's estimate, judged at the
    /// real tip.
    pub fn estimated(&self) -> Mask {
        std::array::from_fn(|l| self.on[l] && self.estimated[l])
    }

    /// Lane `l`'s units and generator back into `run`.
    pub fn store(&self, l: usize, run: &mut Run) {
        self.units.store(l, &mut run.alvis, run.goal as usize);
        run.rng = self.rng.get(l);
    }

    /// Steps 2 and 3 in every lane at `x`: the winning don't-bes, and e(X)
    /// into `error`.
    #[inline(always)]
    pub fn search(&mut self, x: &[Wide; COORDS], error: &mut [Wide; COORDS]) -> [usize; LANES] {
        let winners = self.units.compete(x);
        self.units.error(x, &self.rules, error);
        winners
    }

    /// Step 4 in every lane, [`Alvis::next_angles`]: θ' = clip(θ + min(q,
    /// max(−q, k_r e(θ)))).
    ///
    /// [`Alvis::next_angles`]: crate::sim::model::agent::alvis::Alvis::next_angles
    /// Every lane is computed (the others' are overwritten by their own
    /// step), with `f64::clamp`'s two comparisons written out: its check of
    /// the bounds would keep the loop from being vectorised.
    #[inline(always)]
    pub fn next_angles(&self, theta: &[Wide; JOINTS], e_theta: &[Wide; JOINTS], out: &mut [Wide; JOINTS]) {
        let r = &self.reach;
        let clamp = |v: f64, lo: f64, hi: f64| {
            let v = if v < lo { lo } else { v };
            if v > hi { hi } else { v }
        };
        for j in 0..JOINTS {
            for l in 0..LANES {
                let step = clamp(r.k_r[l] * e_theta[j][l], -r.q[l], r.q[l]);
                out[j][l] = clamp(theta[j][l] + step, r.lo[l], r.hi[l]);
            }
        }
    }

    /// Step 5's test in every lane, [`Keypad::satisfied`] for one hand: the
    /// real tip in the current goal's key, edges included.
    ///
    /// [`Keypad::satisfied`]: crate::sim::model::goals::keypad::Keypad::satisfied
    pub fn satisfied(&self, tip: &[Wide; 2]) -> Mask {
        let r = &self.reach;
        let mut inside = [false; LANES];
        for (l, inside) in inside.iter_mut().enumerate() {
            *inside =
                (tip[0][l] - r.center[0][l]).abs() <= r.half[l] && (tip[1][l] - r.center[1][l]).abs() <= r.half[l];
        }
        inside
    }
}

/// Steps 2 and 3 of the plain lanes compiled for the CPU's widest vectors.
pub(crate) struct Search<'a> {
    /// The lanes.
    pub plain: &'a mut Plain,
    /// X per lane.
    pub x: &'a [Wide; COORDS],
    /// e(X) per lane, written.
    pub error: &'a mut [Wide; COORDS],
}

impl pulp::WithSimd for Search<'_> {
    type Output = [usize; LANES];

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> Self::Output {
        self.plain.search(self.x, self.error)
    }
}

/// Step 4 of the plain lanes compiled for the CPU's widest vectors.
pub(crate) struct NextAngles<'a> {
    /// The lanes.
    pub plain: &'a Plain,
    /// θ and e(θ) per lane.
    pub theta: &'a [Wide; JOINTS],
    pub e_theta: &'a [Wide; JOINTS],
    /// θ' per lane, written.
    pub out: &'a mut [Wide; JOINTS],
}

impl pulp::WithSimd for NextAngles<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        self.plain.next_angles(self.theta, self.e_theta, self.out);
    }
}

/// Step 6 in the plain lanes of `failed`, compiled for the CPU's widest
/// vectors.
pub(crate) struct Reinforce<'a> {
    /// The lanes.
    pub plain: &'a mut Plain,
    /// The lanes whose goal was not achieved.
    pub failed: Mask,
    /// X' per lane.
    pub x: &'a [Wide; COORDS],
}

impl pulp::WithSimd for Reinforce<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        let Plain { units, rules, rng, .. } = self.plain;
        units.reinforce_negative(self.failed, self.x, rules, rng);
    }
}
