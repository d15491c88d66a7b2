//! The goals-as-inputs variant of Figure 4 (`alvis.goals_as=inputs`): one
//! goal network in place of the do-be units. Step 3's pull s⁺(w⁺_t − X)
//! becomes s⁺(G(target, X₀) − X), where G is the goal network, the target is
//! the goal's key centre and X₀ the configuration the goal's search started
//! from. Step 5.1's "recording of previous actual outputs to be used as
//! future desired outputs" becomes a few gradient steps of G(target, X₀)
//! towards the X' that succeeded. The don't-bes stay, one subnetwork per
//! goal, searching as before.
//!
//! Why X₀ and not the X of each step: the training pair must be one the
//! network is asked again, and one success gives one pair, (target, X₀) →
//! X'. Asked with the moving X instead, the network would be queried where
//! it was never trained (every X of the search but the first), and its
//! answer would drift with the arm; with X₀ the desired configuration is
//! fixed for the whole search, as a do-be's w⁺ is.
//!
//! Why one strength s⁺ for the network and not one per goal: a per-goal
//! strength starts at zero for a goal never achieved, so an unseen target
//! would get no pull at all and the network could not help where it is meant
//! to. The network's s⁺ follows the do-be rules (grows by p⁺/(1 + s⁺) on any
//! success, loses p⁻ on every failed iteration), so on a new goal the pull
//! is as strong as the last success left it, and fades as the search fails,
//! handing the arm to the don't-bes, as a do-be's does.

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::alvis::{Ablation, Alvis, AlvisParams};
use crate::sim::model::agent::units::{grown, shrunk};
use crate::sim::model::body::robot::Config;
use crate::sim::model::error::FieldError;
use crate::sim::model::net::goal_net::{GoalNet, input};
use crate::sim::model::rng::{SimRng, derive_seed};
use crate::sim::model::validate::{all_finite, in_range};

/// The index of the goal network's stream among the seed's derived streams:
/// its initial weights come from a stream of their own, so the run's own
/// generator draws exactly what it draws with do-be units, and a local and
/// a goal-network run of one seed start from the same arm and goals.
const STREAM: u64 = u64::MAX - 1;

/// The variant's state: the network, its strength, and X₀.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalInputs {
    /// The goal network G.
    pub net: GoalNet,
    /// The pull's strength s⁺, in [0, cap].
    pub strength: f64,
    /// X₀: the configuration when the current goal was posed.
    pub start: Config,
    /// Trainings undone because they diverged ([`GoalNet::train`]): zero in
    /// a run whose network never did, and left out of its files then.
    #[serde(default, skip_serializing_if = "crate::sim::model::validate::is_zero")]
    pub undone_trainings: u64,
}

/// A goal judged at X' (step 5's test): which goal, the don't-be that won,
/// and whether X' satisfied it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Judged {
    /// The goal t.
    pub goal: usize,
    /// The winning don't-be of step 2.
    pub winner: usize,
    /// Whether X' satisfies goal t.
    pub satisfied: bool,
}

impl GoalInputs {
    /// Step 0 for the variant: random weights from the seed's own stream,
    /// zero strength, X₀ the arm's first configuration.
    pub fn new(seed: u64, x: &Config) -> Self {
        let mut rng = SimRng::seed_from(derive_seed(seed, STREAM));
        Self {
            net: GoalNet::random(&mut rng),
            strength: 0.0,
            start: *x,
            undone_trainings: 0,
        }
    }

    /// G(target, X₀): the desired configuration for a goal whose key centre
    /// is `target`, posed at `start`.
    pub fn desired(&self, target: (f64, f64), start: &Config) -> Config {
        self.net.forward(&input(target, start)).output
    }

    /// Steps 2 and 3 of the variant for goal `t`: the winning don't-be at
    /// `x`, and e = s⁺(G(target, X₀) − x) + s⁻*(x − w⁻*).
    pub fn search(
        &self,
        alvis: &Alvis,
        (t, target, start): (usize, (f64, f64), &Config),
        x: &Config,
        ablation: Ablation,
    ) -> (usize, Config) {
        let winner = alvis.winner(t, x);
        let desired = self.desired(target, start);
        (
            winner,
            alvis.error_towards((&desired, self.strength), t, winner, x, ablation),
        )
    }

    /// Steps 5 and 6 of the variant once goal `t` (key centre `target`) has
    /// been judged at X' = `x`.
    pub fn reinforce(
        &mut self,
        (alvis, params): (&mut Alvis, &AlvisParams),
        judged: Judged,
        target: (f64, f64),
        x: &Config,
        rng: &mut SimRng,
    ) {
        if judged.satisfied {
            self.learn(params, target, x);
            alvis.weaken_dont_bes(params, judged.goal);
        } else {
            alvis.strengthen_winner(params, judged.goal, judged.winner, x, rng);
            // 6.4 on the network's strength.
            self.strength = shrunk(self.strength, params.p_minus);
        }
    }

    /// Steps 5.1 and 5.2 of the variant: G(target, X₀) moves towards X' by
    /// `goal_net.steps` gradient steps of rate `goal_net.rate` (each undone
    /// if it overshoots, see [`GoalNet::train`]), and s⁺ grows.
    pub fn learn(&mut self, params: &AlvisParams, target: (f64, f64), x: &Config) {
        let u = input(target, &self.start);
        let undone = self.net.train(&u, x, (params.goal_net.rate, params.goal_net.steps));
        self.undone_trainings = self.undone_trainings.saturating_add(u64::from(undone));
        self.strength = grown(self.strength, params.p_plus, params.strength_cap);
    }

    /// The state's invariants: valid weights, a strength in [0, cap], a
    /// finite X₀.
    pub fn validate(&self, params: &AlvisParams) -> Result<(), FieldError> {
        self.net.validate().map_err(|e| e.under("net"))?;
        in_range("strength", self.strength, 0.0, params.strength_cap)?;
        all_finite("start", self.start.iter())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::agent::params::{GoalNetParams, GoalsAs};

    fn params() -> AlvisParams {
        AlvisParams {
            xi: 0.0,
            goals_as: GoalsAs::Inputs,
            goal_net: GoalNetParams { rate: 0.5, steps: 1 },
            ..crate::sim::model::agent::alvis::tests::params()
        }
    }

    /// A network that answers with its output biases alone.
    fn constant(b2: Config) -> GoalInputs {
        GoalInputs {
            net: GoalNet {
                w1: nalgebra::SMatrix::zeros(),
                b1: nalgebra::SVector::zeros(),
                w2: nalgebra::SMatrix::zeros(),
                b2,
            },
            strength: 2.0,
            start: Config::zeros(),
            undone_trainings: 0,
        }
    }

    #[test]
    fn step_three_pulls_towards_the_network_and_pushes_from_the_winner() {
        // s⁺ = 2, G = 3, s⁻ = 0.5, w⁻ = 1, x = 2 on coordinate 0:
        // e = 2 (3 − 2) + 0.5 (2 − 1) = 2.5; elsewhere 2 (0 − 0) + 0.
        let mut alvis = Alvis::new(2, &params(), &mut SimRng::seed_from(1));
        alvis.dont_be[0].strength = 0.5;
        alvis.dont_be[0].w_out[0] = 1.0;
        alvis.dont_be[1].w_in = Config::repeat(50.0);
        let mut g = Config::zeros();
        g[0] = 3.0;
        let goal = constant(g);
        let mut x = Config::zeros();
        x[0] = 2.0;
        let (winner, e) = goal.search(&alvis, (0, (0.1, 0.2), &Config::zeros()), &x, Ablation::default());
        assert_eq!(winner, 0);
        assert!((e[0] - 2.5).abs() < 1e-15);
        assert_eq!(e[1], 0.0);
        let pull_only = Ablation {
            without_dont_bes: true,
            ..Ablation::default()
        };
        let (_, e) = goal.search(&alvis, (0, (0.1, 0.2), &Config::zeros()), &x, pull_only);
        assert!((e[0] - 2.0).abs() < 1e-15);
    }

    #[test]
    fn a_success_trains_the_network_strengthens_it_and_weakens_dont_bes() {
        // A constant network, rate 0.5, one step: b2 moves half way to X'
        // (b2 − 0.5 (b2 − x) = 0.5 x for b2 = 0); s⁺ = 2 + 1/3.
        let p = params();
        let mut alvis = Alvis::new(2, &p, &mut SimRng::seed_from(1));
        alvis.dont_be[2].strength = 1.5;
        let mut goal = constant(Config::zeros());
        let x = Config::repeat(0.6);
        let judged = Judged {
            goal: 1,
            winner: 0,
            satisfied: true,
        };
        let before = alvis.do_be.clone();
        goal.reinforce((&mut alvis, &p), judged, (0.1, 0.2), &x, &mut SimRng::seed_from(2));
        assert!(goal.net.b2.iter().all(|b| (b - 0.3).abs() < 1e-15));
        assert!((goal.strength - (2.0 + 1.0 / 3.0)).abs() < 1e-15);
        assert_eq!(alvis.dont_be[2].strength, 0.5); // 5.4: 1.5 − 1
        assert_eq!(alvis.do_be, before, "the do-be units play no part");
    }

    #[test]
    fn a_failure_moves_the_winner_and_weakens_the_network() {
        let p = params();
        let mut alvis = Alvis::new(2, &p, &mut SimRng::seed_from(1));
        let mut goal = constant(Config::zeros());
        let x = Config::repeat(1.0);
        let judged = Judged {
            goal: 0,
            winner: 1,
            satisfied: false,
        };
        goal.reinforce((&mut alvis, &p), judged, (0.1, 0.2), &x, &mut SimRng::seed_from(2));
        // 6.1 with eta = 0.5 and ξ = 0 from zero weights, 6.2 from zero.
        assert_eq!(alvis.dont_be[1].w_out, Config::repeat(0.5));
        assert_eq!(alvis.dont_be[1].strength, 0.25);
        assert_eq!(goal.strength, 1.75); // 6.4: 2 − 0.25
        assert_eq!(goal.net.b2, Config::zeros(), "failures do not train");
        assert_eq!(alvis.do_be[0].strength, 0.0);
    }

    #[test]
    fn the_start_is_the_context_input_and_the_seed_its_own_stream() {
        let a = GoalInputs::new(7, &Config::zeros());
        assert_eq!(a, GoalInputs::new(7, &Config::zeros()));
        assert_ne!(a.net, GoalInputs::new(8, &Config::zeros()).net);
        let (near, far) = (Config::repeat(0.1), Config::repeat(0.4));
        assert_ne!(a.desired((0.0, 0.1), &near), a.desired((0.0, 0.1), &far));
        assert!(a.validate(&params()).is_ok());
        let mut bad = a.clone();
        bad.strength = 6.0;
        assert_eq!(bad.validate(&params()).unwrap_err().field, "strength");
    }
}
