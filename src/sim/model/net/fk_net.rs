//! The forward-kinematics network of the paper's second section: five
//! real-valued inputs (the joint angles in radians), sixty hidden units in one
//! layer, twelve linear outputs (the six joint points).
//!
//! Its reverse use is the heart of ALVIS: [`FkNet::input_gradient`] runs the
//! error channel from the outputs all the way back to the inputs, turning an
//! output-space error e(X) into a joint-space error e(θ) (Figure 2's algorithm,
//! step 2; Figure 4's step 4).
//!
//! # Hidden activation
//! The paper does not name its squashing function. We use the algebraic
//! sigmoid σ(z) = z / √(1 + z²): smooth, bounded in (−1, 1), and built only
//! from operations IEEE 754 rounds exactly (+, ×, ÷, √), so that a trained
//! network gives the same bits on every machine — `exp` and `tanh` come from
//! the platform's maths library and may differ in the last place. It is also
//! several times cheaper than `exp`, which matters in a loop that runs a
//! million times a second.

use nalgebra::{SMatrix, SVector};

use crate::sim::model::body::robot::{COORDS, JOINTS};
use crate::sim::model::net::mlp::{Mlp, Pass};
use crate::sim::model::rng::SimRng;

/// Hidden units (the paper: sixty).
pub const HIDDEN: usize = 60;

/// Input-to-hidden weights.
pub type W1 = SMatrix<f64, HIDDEN, JOINTS>;
/// Hidden-to-output weights.
pub type W2 = SMatrix<f64, COORDS, HIDDEN>;
/// A hidden-layer vector.
pub type Hidden = SVector<f64, HIDDEN>;

/// The 5-60-12 network (the algorithm of [`crate::sim::model::net::mlp`]).
pub type FkNet = Mlp<JOINTS, HIDDEN, COORDS>;

/// What one forward pass leaves behind for the backward pass.
pub type Forward = Pass<HIDDEN, COORDS>;

impl FkNet {
    /// A network with small random weights, ready for training.
    pub fn random(rng: &mut SimRng) -> Self {
        // Inputs span about three radians: weights of order one put the hidden
        // units' knees inside the input range.
        Self::random_with(rng, 2.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::body::robot::{Angles, Config};

    #[test]
    fn input_gradient_matches_central_differences() {
        let mut rng = SimRng::seed_from(11);
        let net = FkNet::random(&mut rng);
        let theta = Angles::new(0.3, 1.2, 2.9, 0.8, 1.9);
        let error = Config::from_fn(|_, _| rng.symmetric(1.0));
        let analytic = net.input_gradient(&net.forward(&theta), &error);
        // e(θ) is the gradient of e(X)·X with e(X) held fixed.
        let h = 1e-6;
        for j in 0..JOINTS {
            let mut up = theta;
            let mut down = theta;
            up[j] += h;
            down[j] -= h;
            let numeric = (net.forward(&up).output - net.forward(&down).output).dot(&error) / (2.0 * h);
            assert!(
                (numeric - analytic[j]).abs() < 1e-7 * (1.0 + numeric.abs()),
                "joint {j}: {numeric} vs {}",
                analytic[j]
            );
        }
    }

    #[test]
    fn a_zero_error_comes_back_as_plus_zero() {
        // The lanes skip the channel for an all-zero error on this ground.
        let mut rng = SimRng::seed_from(4);
        let net = FkNet::random(&mut rng);
        for _ in 0..200 {
            let theta = Angles::from_fn(|_, _| rng.uniform(0.0, 3.2));
            let zeros = Config::from_fn(|_, _| if rng.unit() < 0.5 { -0.0 } else { 0.0 });
            let e_theta = net.input_gradient(&net.forward(&theta), &zeros);
            assert!(e_theta.iter().all(|e| e.to_bits() == 0), "{e_theta:?}");
        }
    }

    #[test]
    fn activation_is_bounded_and_odd() {
        let mut net = FkNet::random(&mut SimRng::seed_from(2));
        net.w1.fill(0.0);
        net.b1 = Hidden::from_fn(|i, _| i as f64 - 30.0);
        let fwd = net.forward(&Angles::zeros());
        for (i, h) in fwd.hidden.iter().enumerate() {
            let z = i as f64 - 30.0;
            assert!(h.abs() < 1.0);
            assert!((h - z / (1.0 + z * z).sqrt()).abs() < 1e-15);
        }
        assert_eq!(fwd.hidden[30], 0.0);
        assert_eq!(fwd.hidden[29], -fwd.hidden[31]);
    }
}
