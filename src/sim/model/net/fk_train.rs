//! Training the forward-kinematics network on random legal joint angles: the
//! environment as teacher (paper, "Introduction"). Plain backprop of the
//! squared configuration error, with Adam steps and a learning rate that decays
//! geometrically, on a fresh batch of random angles at every step.

use serde::{Deserialize, Serialize};

use crate::sim::model::body::robot::{Angles, Config, Robot};
use crate::sim::model::net::fk_net::{FkNet, Hidden, W1, W2};
use crate::sim::model::rng::SimRng;

/// How a network is trained.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    /// Seed of the initial weights and the training angles.
    pub seed: u64,
    /// Adam steps.
    pub steps: u64,
    /// Random configurations per step.
    pub batch: u32,
    /// Learning rate at the first step.
    pub lr_start: f64,
    /// Learning rate at the last step.
    pub lr_end: f64,
    /// Held-out configurations for the reported error.
    pub holdout: u32,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            seed: 1,
            steps: 200_000,
            batch: 16,
            lr_start: 3e-3,
            lr_end: 3e-6,
            holdout: 5_000,
        }
    }
}

/// How well a network predicts the arm on angles it never saw.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Accuracy {
    /// Mean distance between predicted and true tip `a`.
    pub mean_tip_error: f64,
    /// The same, as a fraction of the arm's total length.
    pub mean_tip_error_fraction: f64,
    /// Mean distance over all six points.
    pub mean_point_error: f64,
}

/// Legal angles drawn uniformly from the joint ranges.
pub fn random_angles(trunk: &Robot, rng: &mut SimRng) -> Angles {
    let (lo, hi) = (trunk.min_angle(), trunk.max_angle());
    Angles::from_fn(|_, _| rng.uniform(lo, hi))
}

/// Measure `net` against the true arm on `count` random angles from `seed`.
pub fn evaluate(net: &FkNet, trunk: &Robot, seed: u64, count: u32) -> Accuracy {
    let mut rng = SimRng::seed_from(seed);
    let (mut tip, mut points) = (0.0, 0.0);
    for _ in 0..count {
        let theta = random_angles(trunk, &mut rng);
        let diff = net.forward(&theta).output - trunk.forward(&theta);
        tip += diff[0].hypot(diff[1]);
        points += (0..6).map(|p| diff[2 * p].hypot(diff[2 * p + 1])).sum::<f64>() / 6.0;
    }
    let n = f64::from(count.max(1));
    Accuracy {
        mean_tip_error: tip / n,
        mean_tip_error_fraction: tip / n / trunk.total_length(),
        mean_point_error: points / n,
    }
}

/// The held-out angles use a seed of their own, so that no training draw can
/// coincide with them.
pub fn holdout_seed(config: &TrainConfig) -> u64 {
    config.seed ^ 0x0048_4f4c_444f_5554
}

/// Adam's first and second moment estimates, shaped like the gradients.
struct Moments {
    m: Grads,
    v: Grads,
}

/// One Adam update over a flat slice of parameters.
fn adam(param: &mut [f64], grad: &[f64], m: &mut [f64], v: &mut [f64], lr: f64, t: f64) {
    const BETA1: f64 = 0.9;
    const BETA2: f64 = 0.999;
    let c1 = 1.0 - BETA1.powf(t);
    let c2 = 1.0 - BETA2.powf(t);
    for (((p, g), m), v) in param.iter_mut().zip(grad).zip(m.iter_mut()).zip(v.iter_mut()) {
        *m = BETA1 * *m + (1.0 - BETA1) * g;
        *v = BETA2 * *v + (1.0 - BETA2) * g * g;
        *p -= lr * (*m / c1) / ((*v / c2).sqrt() + 1e-12);
    }
}

/// Gradients of the batch loss for every parameter block.
#[derive(Clone)]
struct Grads {
    w1: W1,
    b1: Hidden,
    w2: W2,
    b2: Config,
}

impl Grads {
    fn zeros() -> Self {
        Self {
            w1: W1::zeros(),
            b1: Hidden::zeros(),
            w2: W2::zeros(),
            b2: Config::zeros(),
        }
    }

    /// The four parameter blocks of a network, as flat slices.
    fn blocks_of(net: &mut FkNet) -> [&mut [f64]; 4] {
        [
            net.w1.as_mut_slice(),
            net.b1.as_mut_slice(),
            net.w2.as_mut_slice(),
            net.b2.as_mut_slice(),
        ]
    }

    /// The same blocks of the gradients.
    fn blocks(&self) -> [&[f64]; 4] {
        [
            self.w1.as_slice(),
            self.b1.as_slice(),
            self.w2.as_slice(),
            self.b2.as_slice(),
        ]
    }

    /// The same blocks, mutable.
    fn blocks_mut(&mut self) -> [&mut [f64]; 4] {
        [
            self.w1.as_mut_slice(),
            self.b1.as_mut_slice(),
            self.w2.as_mut_slice(),
            self.b2.as_mut_slice(),
        ]
    }

    /// Add the gradient of ½|net(θ) − target|² for one example.
    fn accumulate(&mut self, net: &FkNet, theta: &Angles, target: &Config) {
        let fwd = net.forward(theta);
        let out_delta = fwd.output - target;
        let hidden_delta = net.hidden_delta(&fwd, &out_delta);
        self.b2 += out_delta;
        self.w2.ger(1.0, &out_delta, &fwd.hidden, 1.0);
        self.b1 += hidden_delta;
        self.w1.ger(1.0, &hidden_delta, theta, 1.0);
    }
}

/// Train a fresh network for `trunk`. `progress` is told the steps done so
/// far, every thousand steps and at the end.
pub fn train(trunk: &Robot, config: &TrainConfig, progress: &mut dyn FnMut(u64)) -> FkNet {
    let mut rng = SimRng::seed_from(config.seed);
    let mut net = FkNet::random(&mut rng);
    let zero = Grads::zeros();
    let mut moments = Moments {
        m: zero.clone(),
        v: zero.clone(),
    };
    let decay = (config.lr_end / config.lr_start).powf(1.0 / config.steps.max(1) as f64);
    let mut lr = config.lr_start;
    for step in 1..=config.steps {
        let mut grads = zero.clone();
        for _ in 0..config.batch {
            let theta = random_angles(trunk, &mut rng);
            grads.accumulate(&net, &theta, &trunk.forward(&theta));
        }
        let t = step as f64;
        // Adam is invariant to the gradient's scale, so the batch sum needs no
        // division by the batch size.
        let blocks = Grads::blocks_of(&mut net);
        let (m, v) = (moments.m.blocks_mut(), moments.v.blocks_mut());
        for (((p, g), m), v) in blocks.into_iter().zip(grads.blocks()).zip(m).zip(v) {
            adam(p, g, m, v, lr, t);
        }
        lr *= decay;
        if step % 1000 == 0 || step == config.steps {
            progress(step);
        }
    }
    net
}
