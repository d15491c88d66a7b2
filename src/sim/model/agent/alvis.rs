//! ALVIS, Figure 4: one do-be and m competitive don't-be units per goal, their
//! outputs combined into an error on the position units, that error run back
//! through the forward-kinematics network into a joint move, and the
//! reinforcement rules of steps 5 and 6.

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::arm::Body;
pub use crate::sim::model::agent::params::{Ablation, AlvisParams, GoalNetParams, GoalsAs, Variant};
use crate::sim::model::agent::units::SphericalUnit;
use crate::sim::model::body::robot::{Angles, Config};
use crate::sim::model::error::FieldError;
use crate::sim::model::rng::SimRng;

/// The ALVIS network: a do-be/don't-be subnetwork per goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Alvis {
    /// d⁺_t for each goal t.
    pub do_be: Vec<SphericalUnit>,
    /// d⁻_t1..d⁻_tm for each goal t, goal-major.
    pub dont_be: Vec<SphericalUnit>,
}

/// Step 4's move: Δθᵢ = min(q, max(−q, k_r e(θᵢ))).
pub fn limited_step(e_theta: &Angles, k_r: f64, q: f64) -> Angles {
    e_theta.map(|e| (k_r * e).clamp(-q, q))
}

impl Alvis {
    /// Step 0: every strength zero, every weight a small random value.
    pub fn new(goals: usize, params: &AlvisParams, rng: &mut SimRng) -> Self {
        let mut unit = || SphericalUnit::random(rng, params.init_weight_scale, params.k_s);
        let do_be = (0..goals).map(|_| unit()).collect();
        let dont_be = (0..goals * params.m as usize).map(|_| unit()).collect();
        Self { do_be, dont_be }
    }

    /// Don't-be units per goal.
    pub fn m(&self) -> usize {
        self.dont_be.len() / self.do_be.len().max(1)
    }

    /// The don't-be subnetwork of goal `t`.
    pub fn dont_bes(&self, t: usize) -> &[SphericalUnit] {
        let m = self.m();
        &self.dont_be[t * m..(t + 1) * m]
    }

    fn dont_be_mut(&mut self, t: usize, i: usize) -> &mut SphericalUnit {
        let m = self.m();
        &mut self.dont_be[t * m + i]
    }

    /// Step 2's competition: the don't-be of goal `t` with the largest
    /// activation at `x` (the first, on a tie).
    pub fn winner(&self, t: usize, x: &Config) -> usize {
        let mut best = (0, f64::NEG_INFINITY);
        for (i, unit) in self.dont_bes(t).iter().enumerate() {
            let d = unit.activation(x);
            if d > best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    /// Step 3: e(xᵢ) = s⁺(w⁺ᵢ − xᵢ) + s⁻*(xᵢ − w⁻*ᵢ): pulled towards the do-be's
    /// recorded success, pushed away from the winning don't-be. An ablation
    /// leaves out one term or both.
    pub fn error(&self, t: usize, winner: usize, x: &Config, ablation: Ablation) -> Config {
        let attract = &self.do_be[t];
        self.error_towards((&attract.w_out, attract.strength), t, winner, x, ablation)
    }

    /// Step 3 with the attractor given: e(xᵢ) = s⁺(desiredᵢ − xᵢ) + s⁻*(xᵢ −
    /// w⁻*ᵢ) for `(desired, s⁺)`, the do-be's or the goal network's.
    pub fn error_towards(
        &self,
        (desired, strength): (&Config, f64),
        t: usize,
        winner: usize,
        x: &Config,
        ablation: Ablation,
    ) -> Config {
        let repel = &self.dont_bes(t)[winner];
        let pull = || (desired - x) * strength;
        let push = || (x - repel.w_out) * repel.strength;
        match (ablation.without_do_bes, ablation.without_dont_bes) {
            (false, false) => pull() + push(),
            (false, true) => pull(),
            (true, false) => push(),
            (true, true) => Config::zeros(),
        }
    }

    /// Step 4's e(θ): the error run back through the network's error channel
    /// or, as an ablation, through the arm's exact Jacobian.
    pub fn joint_error(body: &Body<'_>, theta: &Angles, error: &Config, ablation: Ablation) -> Angles {
        if ablation.exact_jacobian {
            body.trunk.jacobian(theta).tr_mul(error)
        } else {
            body.net.error_channel(theta, error)
        }
    }

    /// Steps 2 and 3 for goal `t`: the winning don't-be at `x` and the error
    /// it forms with the do-be.
    pub fn search(&self, t: usize, x: &Config, ablation: Ablation) -> (usize, Config) {
        let winner = self.winner(t, x);
        (winner, self.error(t, winner, x, ablation))
    }

    /// Step 4's new angles θ' = clip(θ + Δθ) for the joint error e(θ).
    pub fn next_angles(params: &AlvisParams, body: &Body<'_>, theta: &Angles, e_theta: &Angles) -> Angles {
        body.trunk.clip(&(theta + limited_step(e_theta, params.k_r, params.q)))
    }

    /// Steps 5 and 6 for goal `t` once the arm stands at X' and the goal has
    /// been judged: reinforce the do-be (step 5) or the winning don't-be (step
    /// 6). `satisfied` carries the depth of a configuration in the goal's keys
    /// when the goal was achieved (see [`crate::sim::model::goals::depth::depth`]).
    pub fn reinforce(
        &mut self,
        params: &AlvisParams,
        (t, winner): (usize, usize),
        satisfied: Option<&dyn Fn(&Config) -> f64>,
        x: &Config,
        rng: &mut SimRng,
    ) {
        match satisfied {
            Some(depth) => self.reinforce_positive(params, t, x, depth),
            None => self.reinforce_negative(params, t, winner, x, rng),
        }
    }

    /// Step 5.1–5.4: record X' in the do-be (by the preset's recording rule),
    /// strengthen it, weaken every don't-be of the goal.
    pub fn reinforce_positive(&mut self, params: &AlvisParams, t: usize, x: &Config, depth: &dyn Fn(&Config) -> f64) {
        let do_be = &mut self.do_be[t];
        let rule = (params.recording, params.record_margin, params.record_rate);
        crate::sim::model::agent::recording::record(do_be, rule, x, depth);
        do_be.grow(params.p_plus, params.strength_cap, params.k_s);
        self.weaken_dont_bes(params, t);
    }

    /// Step 5.4: every don't-be of goal `t` loses p⁺ of strength.
    pub fn weaken_dont_bes(&mut self, params: &AlvisParams, t: usize) {
        for i in 0..self.m() {
            self.dont_be_mut(t, i).shrink(params.p_plus, params.k_s);
        }
    }

    /// Step 6.1–6.4: the winning don't-be moves towards X' (with noise ξ) and
    /// gains strength; the do-be loses strength.
    pub fn reinforce_negative(&mut self, params: &AlvisParams, t: usize, winner: usize, x: &Config, rng: &mut SimRng) {
        self.strengthen_winner(params, t, winner, x, rng);
        self.do_be[t].shrink(params.p_minus, params.k_s);
    }

    /// Step 6.1–6.3: the winning don't-be of goal `t` moves towards X' (with
    /// noise ξ) and gains strength.
    pub fn strengthen_winner(&mut self, params: &AlvisParams, t: usize, winner: usize, x: &Config, rng: &mut SimRng) {
        let xi = Config::from_fn(|_, _| rng.symmetric(params.xi));
        let output_noise = params.variant == Variant::DontBeOutputNoise;
        let unit = self.dont_be_mut(t, winner);
        unit.track(x, params.eta, &xi, output_noise);
        unit.grow(params.p_minus, params.strength_cap, params.k_s);
    }

    /// The network's invariants for `goals` goals and `params`: one do-be
    /// and m don't-bes per goal, each with finite weights, a strength in
    /// [0, cap] and a positive radius.
    pub fn validate(&self, goals: usize, params: &AlvisParams) -> Result<(), FieldError> {
        let m = params.m as usize;
        if self.do_be.len() != goals {
            return Err(FieldError::new(
                "do_be",
                format!("has {} units, the preset has {goals} goals", self.do_be.len()),
            ));
        }
        if self.dont_be.len() != goals * m {
            return Err(FieldError::new(
                "dont_be",
                format!("has {} units, the preset needs {goals} goals x {m}", self.dont_be.len()),
            ));
        }
        let cap = params.strength_cap;
        for (name, units) in [("do_be", &self.do_be), ("dont_be", &self.dont_be)] {
            if let Some(i) = units.iter().position(|u| !u.is_valid(cap)) {
                return Err(FieldError::new(
                    format!("{name}[{i}]"),
                    format!(
                        "needs finite weights within ±{:e}, a strength in [0, {}] and a positive finite radius",
                        crate::sim::model::limits::WEIGHT,
                        crate::sim::model::validate::Short(cap)
                    ),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::sim::model::agent::recording::Recording;
    use crate::sim::model::agent::units::radius_for;

    /// Figure 4's parameters for the tiny worked cases: two don't-bes.
    pub(crate) fn params() -> AlvisParams {
        AlvisParams {
            m: 2,
            k_r: 1.0,
            q: 0.1,
            k_s: 0.5,
            eta: 0.5,
            p_plus: 1.0,
            p_minus: 0.25,
            xi: 0.01,
            strength_cap: 5.0,
            init_weight_scale: 0.0,
            variant: Variant::Figure4Literal,
            ablation: Ablation::default(),
            goals_as: GoalsAs::Units,
            goal_net: GoalNetParams::default(),
            recording: Recording::Replace,
            record_margin: 0.5,
            record_rate: 0.5,
        }
    }

    fn tiny() -> Alvis {
        Alvis::new(2, &params(), &mut SimRng::seed_from(1))
    }

    #[test]
    fn initial_state_follows_step_zero() {
        let mut p = params();
        p.init_weight_scale = 0.01;
        let net = Alvis::new(3, &p, &mut SimRng::seed_from(1));
        assert_eq!((net.do_be.len(), net.dont_be.len(), net.m()), (3, 6, 2));
        for u in net.do_be.iter().chain(&net.dont_be) {
            assert_eq!(u.strength, 0.0);
            assert_eq!(u.radius, 5.0);
            assert!(u.w_in.iter().chain(u.w_out.iter()).all(|w| w.abs() <= 0.01));
        }
        assert_ne!(net.do_be[0].w_in, net.do_be[1].w_in);
    }

    #[test]
    fn the_nearest_or_widest_dont_be_wins() {
        let mut net = tiny();
        let x = Config::zeros();
        net.dont_be[2].w_in = Config::repeat(1.0);
        net.dont_be[3].w_in = Config::repeat(2.0);
        assert_eq!(net.winner(1, &x), 0);
        // A larger radius makes the farther unit respond more strongly.
        net.dont_be[3].radius = 100.0;
        assert_eq!(net.winner(1, &x), 1);
        // Goal 0's units play no part in goal 1's competition.
        net.dont_be[0].w_in = Config::zeros();
        assert_eq!(net.winner(1, &x), 1);
    }

    #[test]
    fn error_combines_attraction_and_repulsion() {
        // Step 3 on one coordinate: s⁺ = 2, w⁺ = 3, s⁻ = 0.5, w⁻ = 1, x = 2:
        // e = 2 (3 - 2) + 0.5 (2 - 1) = 2.5.
        let mut net = tiny();
        net.do_be[0].strength = 2.0;
        net.do_be[0].w_out[0] = 3.0;
        net.dont_be[1].strength = 0.5;
        net.dont_be[1].w_out[0] = 1.0;
        let mut x = Config::zeros();
        x[0] = 2.0;
        let e = net.error(0, 1, &x, Ablation::default());
        assert!((e[0] - 2.5).abs() < 1e-15);
        assert_eq!(e[1], 0.0);
        // Ablations leave out a term: 2 (3 - 2) without don't-bes, 0.5 (2 - 1) without do-bes.
        let pull_only = net.error(
            0,
            1,
            &x,
            Ablation {
                without_dont_bes: true,
                ..Ablation::default()
            },
        );
        assert!((pull_only[0] - 2.0).abs() < 1e-15);
        let push_only = net.error(
            0,
            1,
            &x,
            Ablation {
                without_do_bes: true,
                ..Ablation::default()
            },
        );
        assert!((push_only[0] - 0.5).abs() < 1e-15);
        let neither = Ablation {
            without_do_bes: true,
            without_dont_bes: true,
            exact_jacobian: false,
        };
        assert_eq!(net.error(0, 1, &x, neither), Config::zeros());
    }

    #[test]
    fn move_is_scaled_by_k_r_and_clipped_at_q() {
        let step = limited_step(&Angles::new(0.05, -0.05, 1.0, -1.0, 0.0), 2.0, 0.15);
        assert_eq!(step, Angles::new(0.1, -0.1, 0.15, -0.15, 0.0));
    }

    #[test]
    fn positive_reinforcement_records_strengthens_and_weakens_dont_bes() {
        let mut net = tiny();
        net.dont_be[2].strength = 1.5;
        net.dont_be[3].strength = 0.5;
        let x = Config::repeat(0.7);
        net.reinforce_positive(&params(), 1, &x, &|_| {
            unreachable!("step 5.1 as printed needs no depth")
        });
        assert_eq!(net.do_be[1].w_in, x);
        assert_eq!(net.do_be[1].w_out, x);
        assert_eq!(net.do_be[1].strength, 1.0); // 5.2: 0 + 1 / (1 + 0)
        assert_eq!(net.do_be[1].radius, 0.5); // 5.3: 0.5 / 1
        assert_eq!(net.dont_be[2].strength, 0.5); // 5.4: 1.5 - 1
        assert_eq!(net.dont_be[2].radius, 1.0);
        assert_eq!(net.dont_be[3].strength, 0.0); // 5.4: max(0, 0.5 - 1)
        assert_eq!(net.dont_be[3].radius, radius_for(0.5, 0.0));
        // Goal 0 is untouched.
        assert_eq!(net.do_be[0].strength, 0.0);
    }

    #[test]
    fn a_remedy_changes_only_what_step_5_1_records() {
        // The tip's depth 1 - |x₀|; the do-be of goal 1 records at depth 0.6,
        // then succeeds at depth 0.1 (x₀ = 0.9) with a margin of 0.5.
        let depth = |x: &Config| 1.0 - x[0].abs();
        let mut p = params();
        p.recording = Recording::InsideMargin;
        let mut net = tiny();
        net.dont_be[2].strength = 1.5;
        let deep = Config::repeat(0.4);
        net.reinforce_positive(&p, 1, &deep, &depth);
        assert_eq!(net.do_be[1].w_out, deep, "a margin inside: recorded");
        net.reinforce_positive(&p, 1, &Config::repeat(0.9), &depth);
        assert_eq!(net.do_be[1].w_out, deep, "shallower and under the margin: kept");
        assert_eq!(net.do_be[1].strength, 1.5); // 5.2 still: 1 + 1 / (1 + 1)
        assert_eq!(net.dont_be[2].strength, 0.0); // 5.4 still: max(0, 1.5 - 1 - 1)
        // Moving towards it at rate 0.5: 0.4 + 0.5 (0.9 - 0.4) = 0.65.
        p.recording = Recording::MoveTowards;
        net.reinforce_positive(&p, 1, &Config::repeat(0.9), &depth);
        assert_eq!(net.do_be[1].w_in, Config::repeat(0.65));
        assert_eq!(net.do_be[1].w_out, Config::repeat(0.65));
    }

    #[test]
    fn negative_reinforcement_moves_and_strengthens_the_winner_only() {
        let mut net = tiny();
        net.do_be[0].strength = 1.0;
        let x = Config::repeat(1.0);
        let before = net.dont_be[1].clone();
        net.reinforce_negative(&params(), 0, 1, &x, &mut SimRng::seed_from(5));
        let after = &net.dont_be[1];
        for i in 0..12 {
            // 6.1 with eta = 0.5 from zero weights: w_ix = 0.5, w_xi = 0.5 + ξ.
            assert_eq!(after.w_out[i], 0.5);
            let xi = after.w_in[i] - 0.5;
            assert!(xi.abs() <= 0.01 && xi != 0.0);
        }
        assert_eq!(after.strength, 0.25); // 6.2: 0 + 0.25 / 1
        assert_eq!(after.radius, 2.0); // 6.3: 0.5 / 0.25
        assert_eq!(net.do_be[0].strength, 0.75); // 6.4: 1 - 0.25
        assert!((net.do_be[0].radius - 0.5 / 0.75).abs() < 1e-15);
        assert_eq!(net.dont_be[0], tiny().dont_be[0]);
        assert_ne!(before, *after);
    }

    #[test]
    fn the_deviation_adds_the_same_noise_to_the_output_weights() {
        let mut literal = tiny();
        let mut deviated = tiny();
        let mut p = params();
        let x = Config::repeat(1.0);
        literal.reinforce_negative(&p, 0, 0, &x, &mut SimRng::seed_from(5));
        p.variant = Variant::DontBeOutputNoise;
        deviated.reinforce_negative(&p, 0, 0, &x, &mut SimRng::seed_from(5));
        let (l, d) = (&literal.dont_be[0], &deviated.dont_be[0]);
        assert_eq!(l.w_in, d.w_in);
        assert_eq!(d.w_out - l.w_out, d.w_in - l.w_out);
    }
}
