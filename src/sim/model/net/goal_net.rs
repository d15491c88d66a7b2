//! The goal network of the goals-as-inputs variant: the target (a key's
//! centre, two numbers) and the configuration the search started from (X,
//! twelve numbers) in, the desired configuration (twelve numbers) out. It
//! stands where Figure 4 has one do-be per goal, so that goals need not be
//! "enumerable at network definition time" (the Discussion).
//!
//! The hidden units use the forward-kinematics network's algebraic sigmoid
//! σ(z) = z / √(1 + z²) for the same reason (every operation rounds exactly,
//! so the bits are the same everywhere); the outputs are linear.

use nalgebra::SVector;

use crate::sim::model::body::robot::{COORDS, Config};
use crate::sim::model::net::mlp::Mlp;
use crate::sim::model::rng::SimRng;

/// Inputs: the target's two coordinates, then the twelve of X.
pub const INPUTS: usize = 2 + COORDS;
/// Hidden units.
pub const HIDDEN: usize = 16;

/// The network's input vector.
pub type Input = SVector<f64, INPUTS>;

/// The 14-16-12 network (the algorithm of [`crate::sim::model::net::mlp`]).
pub type GoalNet = Mlp<INPUTS, HIDDEN, COORDS>;

/// The network's input for target `target` from configuration `x`.
pub fn input(target: (f64, f64), x: &Config) -> Input {
    Input::from_fn(|i, _| match i {
        0 => target.0,
        1 => target.1,
        _ => x[i - 2],
    })
}

impl GoalNet {
    /// Step 0's "small random values" for this network: input weights and
    /// biases in ±1 (inputs are coordinates of an arm of length about 1, so
    /// the hidden units' knees fall inside their range), output weights in
    /// ±1/√hidden, output biases zero.
    pub fn random(rng: &mut SimRng) -> Self {
        Self::random_with(rng, 1.0)
    }

    /// ½|G(u) − `target`|², the squared distance a training step reduces.
    pub fn loss(&self, u: &Input, target: &Config) -> f64 {
        0.5 * (self.forward(u).output - target).norm_squared()
    }

    /// One plain gradient step of rate `rate` towards output `target` at `u`.
    pub fn train_step(&mut self, u: &Input, target: &Config, rate: f64) {
        let g = self.gradient(u, &self.forward(u), target);
        self.w1 -= g.w1 * rate;
        self.b1 -= g.b1 * rate;
        self.w2 -= g.w2 * rate;
        self.b2 -= g.b2 * rate;
    }

    /// Step 5.1 of the variant: `steps` gradient steps of rate `rate`
    /// towards `target` at `u`, kept only if together they did not raise the
    /// loss and left every weight within [`Mlp::validate`]'s bound; if they
    /// did, they are undone and taken again at half the rate, at most
    /// [`RETRIES`] times (then the network stays as it was). Returns how many
    /// times they were undone.
    ///
    /// Why a check and not a smaller rate: on one pair the output error of a
    /// step is multiplied by about 1 − rate·λ, where λ ≥ 1 + |h|² (the
    /// output layer's part; the hidden layer's adds to it) and |h|² reaches
    /// [`HIDDEN`] as the hidden units saturate. The steps converge only while
    /// rate·λ < 2, so no rate above 2/17 is safe for every state of the
    /// network, and the default 0.3 is safe only while |h|² < 5.7: a network
    /// that starts saturated (seed 2's repetition 37) multiplied its error by
    /// about 4 a step until the weights overflowed. Why the steps together
    /// and not each: single steps of a converging training do overshoot a
    /// little now and then (seed 1's runs do), and they are the rule as
    /// published; only a training that ends further from X' than it began
    /// has diverged.
    pub fn train(&mut self, u: &Input, target: &Config, (rate, steps): (f64, u32)) -> u32 {
        let loss = self.loss(u, target);
        let before = self.clone();
        let mut rate = rate;
        for undone in 0..RETRIES {
            for _ in 0..steps {
                self.train_step(u, target, rate);
            }
            if self.loss(u, target) <= loss && self.validate().is_ok() {
                return undone;
            }
            *self = before.clone();
            rate *= 0.5;
        }
        RETRIES
    }
}

/// How many times a diverging training is halved before it is given up:
/// 2⁻¹⁰ of the largest rate validation accepts is below 2/17 · 2⁻⁶, far
/// inside the stable range whatever the hidden units' state.
pub const RETRIES: u32 = 10;

#[cfg(test)]
mod tests {
    use super::*;

    fn zero() -> GoalNet {
        GoalNet {
            w1: nalgebra::SMatrix::zeros(),
            b1: SVector::zeros(),
            w2: nalgebra::SMatrix::zeros(),
            b2: Config::zeros(),
        }
    }

    fn loss(net: &GoalNet, u: &Input, target: &Config) -> f64 {
        net.loss(u, target)
    }

    #[test]
    fn forward_on_a_hand_made_net() {
        // One hidden unit with z = 1 + 2·(target x = 0.5) = 2: σ(2) = 2/√5;
        // output 3 reads it with weight 3 and bias 0.25.
        let mut net = zero();
        net.b1[0] = 1.0;
        net.w1[(0, 0)] = 2.0;
        net.w2[(3, 0)] = 3.0;
        net.b2[3] = 0.25;
        let fwd = net.forward(&input((0.5, -7.0), &Config::repeat(9.0)));
        assert!((fwd.hidden[0] - 2.0 / 5f64.sqrt()).abs() < 1e-15);
        assert!((fwd.output[3] - (0.25 + 6.0 / 5f64.sqrt())).abs() < 1e-15);
        assert_eq!(fwd.output[0], 0.0);
        assert_eq!(fwd.hidden[1], 0.0);
    }

    #[test]
    fn the_input_is_the_target_then_x() {
        let x = Config::from_fn(|i, _| i as f64);
        let u = input((0.1, 0.2), &x);
        assert_eq!((u[0], u[1], u[2], u[13]), (0.1, 0.2, 0.0, 11.0));
    }

    #[test]
    fn gradient_matches_central_differences() {
        let mut rng = SimRng::seed_from(3);
        let net = GoalNet::random(&mut rng);
        let u = Input::from_fn(|_, _| rng.symmetric(1.0));
        let target = Config::from_fn(|_, _| rng.symmetric(1.0));
        let g = net.gradient(&u, &net.forward(&u), &target);
        let h = 1e-6;
        let check = |analytic: f64, nudge: &dyn Fn(&mut GoalNet, f64)| {
            let (mut up, mut down) = (net.clone(), net.clone());
            nudge(&mut up, h);
            nudge(&mut down, -h);
            let numeric = (loss(&up, &u, &target) - loss(&down, &u, &target)) / (2.0 * h);
            assert!(
                (numeric - analytic).abs() < 1e-7 * (1.0 + numeric.abs()),
                "{numeric} vs {analytic}"
            );
        };
        for (r, c) in [(0, 0), (5, 3), (15, 13), (7, 1)] {
            check(g.w1[(r, c)], &|n, d| n.w1[(r, c)] += d);
        }
        for (r, c) in [(0, 0), (11, 15), (4, 9)] {
            check(g.w2[(r, c)], &|n, d| n.w2[(r, c)] += d);
        }
        for i in [0, 9, 15] {
            check(g.b1[i], &|n, d| n.b1[i] += d);
        }
        for i in [0, 6, 11] {
            check(g.b2[i], &|n, d| n.b2[i] += d);
        }
    }

    #[test]
    fn one_training_step_by_hand() {
        // One hidden unit, z = b1 = 1: s = 1/√2, h = 1/√2; output 0 reads it
        // with weight 1, target 0, so δ_out = 1/√2 and δ_hidden = δ_out · s³
        // = 1/4. With rate 0.1: w2 = 1 − 0.1 · δ_out · h = 0.95, b2 = −0.1/√2,
        // b1 = 1 − 0.025, w1(0, j) = −0.025 u_j.
        let mut net = zero();
        net.b1[0] = 1.0;
        net.w2[(0, 0)] = 1.0;
        let u = input((0.4, -0.8), &Config::zeros());
        net.train_step(&u, &Config::zeros(), 0.1);
        assert!((net.w2[(0, 0)] - 0.95).abs() < 1e-15);
        assert!((net.b2[0] + 0.1 / 2f64.sqrt()).abs() < 1e-15);
        assert!((net.b1[0] - 0.975).abs() < 1e-15);
        assert!((net.w1[(0, 0)] + 0.01).abs() < 1e-15);
        assert!((net.w1[(0, 1)] - 0.02).abs() < 1e-15);
        // Units without a path to the error are untouched.
        assert_eq!((net.b1[1], net.w2[(1, 0)], net.b2[1]), (0.0, 0.0, 0.0));
    }

    /// A network whose input weights are scaled by `gain`: at gain 4 and
    /// more most hidden units sit on their knees' far side, |h|² near 16.
    fn saturated(seed: u64, gain: f64) -> GoalNet {
        let mut net = GoalNet::random(&mut SimRng::seed_from(seed));
        net.w1 *= gain;
        net.b1 *= gain;
        net
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]
        /// At every rate validation accepts, on fresh and saturated networks
        /// alike, a training never ends further from its target than it began,
        /// and leaves a network that would load.
        #[test]
        fn training_cannot_diverge_at_an_accepted_rate(
            rate in f64::MIN_POSITIVE..=0.5,
            seed in 0u64..1000,
            gain in 1.0..8.0f64,
            steps in 1u32..=30,
        ) {
            let mut net = saturated(seed, gain);
            let mut rng = SimRng::seed_from(seed ^ 0x5eed);
            let u = Input::from_fn(|_, _| rng.symmetric(1.0));
            let target = Config::from_fn(|_, _| rng.symmetric(1.0));
            let before = net.loss(&u, &target);
            let undone = net.train(&u, &target, (rate, steps));
            let after = net.loss(&u, &target);
            proptest::prop_assert!(after <= before, "{before} -> {after} at rate {rate}");
            proptest::prop_assert!(net.validate().is_ok());
            proptest::prop_assert!(undone < RETRIES, "a training was given up at rate {rate}");
        }
    }

    #[test]
    fn a_diverging_training_is_undone_and_taken_again_at_half_the_rate() {
        // Saturated, |h|² ≈ 16: rate 0.45 multiplies the error by about
        // 1 − 0.45 · 17 ≈ −6.7 a step; 0.45/4 < 2/17 converges.
        let (mut net, mut plain) = (saturated(4, 6.0), saturated(4, 6.0));
        let u = input((0.1, 0.3), &Config::repeat(0.2));
        let target = Config::repeat(0.3);
        for _ in 0..30 {
            plain.train_step(&u, &target, 0.45);
        }
        assert!(
            plain.loss(&u, &target) > 1e6 * net.loss(&u, &target),
            "the plain rule diverges"
        );
        let before = net.loss(&u, &target);
        assert_eq!(net.train(&u, &target, (0.45, 30)), 2);
        assert!(net.loss(&u, &target) < 1e-6 * before);
        // What a training at a quarter of the rate does in the first place.
        let mut quarter = saturated(4, 6.0);
        assert_eq!(quarter.train(&u, &target, (0.45 / 4.0, 30)), 0);
        assert_eq!(quarter, net);
    }

    #[test]
    fn training_steps_bring_the_output_to_the_target() {
        let mut rng = SimRng::seed_from(8);
        let mut net = GoalNet::random(&mut rng);
        let u = input((0.1, 0.3), &Config::from_fn(|_, _| rng.symmetric(0.5)));
        let target = Config::from_fn(|_, _| rng.symmetric(0.5));
        let before = loss(&net, &u, &target);
        for _ in 0..50 {
            net.train_step(&u, &target, 0.1);
        }
        assert!(loss(&net, &u, &target) < 0.01 * before);
        assert!(net.validate().is_ok());
        net.b2[0] = f64::NAN;
        assert!(net.validate().is_err());
    }
}
