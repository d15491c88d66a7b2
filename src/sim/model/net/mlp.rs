//! The shape both of the learned maps share: one hidden layer of algebraic
//! sigmoids σ(z) = z / √(1 + z²) and linear outputs. The forward-kinematics
//! network of Figure 2 is the 5-60-12 one (`fk_net.rs`); the goals-as-inputs
//! variant's goal network the 14-16-12 one (`goal_net.rs`). Written once, so
//! the two cannot drift apart: the same operations in the same order, which
//! IEEE 754 rounds exactly, so a network gives the same bits everywhere.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::sim::model::error::FieldError;
use crate::sim::model::rng::SimRng;

/// An I-H-O network's weights and biases.
///
/// Aligned to a cache line, so that wherever a run lives (on the stack in
/// the headless loop, on the heap in the explorer's worker) every matrix
/// starts on a 32-byte boundary (the FK network's columns are 480 and 96
/// bytes) and the error channel's vector loads never straddle two lines.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[repr(align(64))]
pub struct Mlp<const I: usize, const H: usize, const O: usize> {
    /// Input-to-hidden weights (column-major).
    pub w1: SMatrix<f64, H, I>,
    /// Hidden biases.
    pub b1: SVector<f64, H>,
    /// Hidden-to-output weights (column-major).
    pub w2: SMatrix<f64, O, H>,
    /// Output biases.
    pub b2: SVector<f64, O>,
}

/// What one forward pass leaves behind for the backward pass.
#[derive(Clone, Debug, PartialEq)]
pub struct Pass<const H: usize, const O: usize> {
    /// `1 / √(1 + z²)` per hidden unit: σ(z) = z·s and σ'(z) = s³.
    pub slope_root: SVector<f64, H>,
    /// Hidden activations σ(z).
    pub hidden: SVector<f64, H>,
    /// Output activations (linear).
    pub output: SVector<f64, O>,
}

/// The gradient of ½|output − target|² with respect to every weight.
#[derive(Clone, Debug, PartialEq)]
pub struct Gradient<const I: usize, const H: usize, const O: usize> {
    /// ∂/∂w1.
    pub w1: SMatrix<f64, H, I>,
    /// ∂/∂b1.
    pub b1: SVector<f64, H>,
    /// ∂/∂w2.
    pub w2: SMatrix<f64, O, H>,
    /// ∂/∂b2.
    pub b2: SVector<f64, O>,
}

impl<const I: usize, const H: usize, const O: usize> Mlp<I, H, O> {
    /// Step 0's small random weights: input weights in ±1, hidden biases in
    /// ±`bias`, output weights in ±1/√H, output biases zero, drawn in that
    /// order.
    pub fn random_with(rng: &mut SimRng, bias: f64) -> Self {
        let w1 = SMatrix::from_fn(|_, _| rng.symmetric(1.0));
        let b1 = SVector::from_fn(|_, _| rng.symmetric(bias));
        let scale = 1.0 / (H as f64).sqrt();
        let w2 = SMatrix::from_fn(|_, _| rng.symmetric(scale));
        Self {
            w1,
            b1,
            w2,
            b2: SVector::zeros(),
        }
    }

    /// Forward propagation of activations.
    pub fn forward(&self, u: &SVector<f64, I>) -> Pass<H, O> {
        let mut z = self.b1;
        z.gemv(1.0, &self.w1, u, 1.0);
        let slope_root = z.map(|z| 1.0 / (1.0 + z * z).sqrt());
        let hidden = z.component_mul(&slope_root);
        let mut output = self.b2;
        output.gemv(1.0, &self.w2, &hidden, 1.0);
        Pass {
            slope_root,
            hidden,
            output,
        }
    }

    /// The error arriving at the hidden units' net inputs from an error at
    /// the outputs.
    pub(crate) fn hidden_delta(&self, fwd: &Pass<H, O>, output_error: &SVector<f64, O>) -> SVector<f64, H> {
        let back = self.w2.tr_mul(output_error);
        back.zip_map(&fwd.slope_root, |b, s| b * s * s * s)
    }

    /// The error channel run backwards: an output error propagated through
    /// the weights to the inputs, Jᵀ e for the network's Jacobian J at the
    /// point of `fwd`. The weights do not change.
    pub fn input_gradient(&self, fwd: &Pass<H, O>, output_error: &SVector<f64, O>) -> SVector<f64, I> {
        self.w1.tr_mul(&self.hidden_delta(fwd, output_error))
    }

    /// Backpropagation of ½|output − `target`|² from the pass `fwd` at `u`.
    pub fn gradient(&self, u: &SVector<f64, I>, fwd: &Pass<H, O>, target: &SVector<f64, O>) -> Gradient<I, H, O> {
        let delta_out = fwd.output - target;
        let delta_hidden = self.hidden_delta(fwd, &delta_out);
        Gradient {
            w1: delta_hidden * u.transpose(),
            b1: delta_hidden,
            w2: delta_out * fwd.hidden.transpose(),
            b2: delta_out,
        }
    }

    fn blocks(&self) -> [&[f64]; 4] {
        [
            self.w1.as_slice(),
            self.b1.as_slice(),
            self.w2.as_slice(),
            self.b2.as_slice(),
        ]
    }

    /// True when every weight and bias is a finite number.
    pub fn is_finite(&self) -> bool {
        self.blocks().iter().all(|b| b.iter().all(|v| v.is_finite()))
    }

    /// The invariant a network keeps: every weight finite, and within
    /// [`crate::sim::model::limits::WEIGHT`] so that the error channel cannot overflow
    /// (trained weights are a few units).
    pub fn validate(&self) -> Result<(), FieldError> {
        if !self.is_finite() {
            return Err(FieldError::whole("contains a NaN or infinite weight"));
        }
        let limit = crate::sim::model::limits::WEIGHT;
        if self.blocks().iter().any(|b| b.iter().any(|v| v.abs() > limit)) {
            return Err(FieldError::whole(format!(
                "contains a weight above {limit:e} in magnitude"
            )));
        }
        Ok(())
    }
}
