//! Figure 4 step 4's error channel for one run: e(X) at the outputs run
//! back to e(θ) at the inputs, [`Mlp::input_gradient`] at the forward pass
//! of θ, computed without the parts that pass throws away. The channel needs
//! only each hidden unit's slope; the hidden activations and the 12x60
//! output layer are left out (X comes from the arm, or from its own forward
//! pass at the new angles).
//!
//! # The same bits as nalgebra
//! Every hidden unit is computed with the operations nalgebra performs for
//! it, in its order, so the loops over the 60 units can run in vector
//! registers without changing a bit (no sum is regrouped, no FMA is
//! written, and pulp only chooses how many units one instruction computes):
//! - the net input `z.gemv(1.0, &w1, &u, 1.0)`: from the bias, column after
//!   column, `z_i = z_i + w_ij·u_j` (nalgebra's products by one are exact);
//! - the slope `1 / √(1 + z²)` and σ'(z)·back = back·s·s·s, left to right;
//! - each `tr_mul`, one `dot` per column: [`dot`].

// The kernels must be inlined into the function `pulp` compiles for the
// detected instruction set: a call that is not inlined runs code built for the
// baseline CPU, unvectorised.
#![allow(clippy::inline_always)]

use nalgebra::SVector;

use crate::sim::model::net::mlp::Mlp;
use crate::sim::model::simd::ARCH;

/// `acc += a ⊙ b` over eight rows, in the CPU's vectors: each row's own
/// product and sum, as in `dot`'s partial sums.
#[inline(always)]
fn add_products<S: pulp::Simd>(simd: S, acc: &mut [f64; 8], a: &[f64; 8], b: &[f64; 8]) {
    let (acc_v, acc_rest) = S::as_mut_simd_f64s(acc);
    let ((a_v, a_rest), (b_v, b_rest)) = (S::as_simd_f64s(a), S::as_simd_f64s(b));
    for ((acc, a), b) in acc_v.iter_mut().zip(a_v).zip(b_v) {
        *acc = simd.add_f64s(*acc, simd.mul_f64s(*a, *b));
    }
    for ((acc, a), b) in acc_rest.iter_mut().zip(a_rest).zip(b_rest) {
        *acc += a * b;
    }
}

/// nalgebra's `dot` (`Matrix::dotx`) of a column `a` of N ≥ 8 rows with `b`:
/// eight partial sums from zero, the k-th over rows k, k + 8, … of the whole
/// blocks of eight; a total from zero that adds (s₀ + s₄), (s₁ + s₅),
/// (s₂ + s₆), (s₃ + s₇); then the rows left over, one at a time.
#[inline(always)]
fn dot<S: pulp::Simd, const N: usize>(simd: S, a: &[f64], b: &[f64; N]) -> f64 {
    const {
        assert!(N >= 8, "nalgebra special-cases two to four rows");
    };
    let (a_blocks, a_rest) = a[..N].as_chunks::<8>();
    let (b_blocks, b_rest) = b.as_chunks::<8>();
    let mut acc = [0.0; 8];
    for (a, b) in a_blocks.iter().zip(b_blocks) {
        add_products(simd, &mut acc, a, b);
    }
    let mut total = 0.0;
    for k in 0..4 {
        total += acc[k] + acc[k + 4];
    }
    for (a, b) in a_rest.iter().zip(b_rest) {
        total += a * b;
    }
    total
}

/// Hidden units whose back-pass sums run side by side: one AVX2 register of
/// `f64` (an AVX-512 register holds two such groups, SSE2 and NEON half of
/// one, and `pulp::Scalar` runs them one after the other, all with the same
/// bits).
const UNITS: usize = 4;

/// [`dot`] of [`UNITS`] consecutive columns of `w` (N rows each, as stored)
/// with one `b`: the same operations for every column, first the products as
/// they lie in memory, then the sums across columns, so that each operation
/// computes the four columns at once.
#[inline(always)]
fn dots<const N: usize>(w: &[f64], b: &[f64; N]) -> [f64; UNITS] {
    let mut product = [[0.0; N]; UNITS];
    for (product, column) in product.iter_mut().zip(w.chunks_exact(N)) {
        for ((p, w), b) in product.iter_mut().zip(column).zip(b) {
            *p = w * b;
        }
    }
    let mut acc = [[0.0; UNITS]; 8];
    for block in 0..N / 8 {
        for (k, acc) in acc.iter_mut().enumerate() {
            for (acc, product) in acc.iter_mut().zip(&product) {
                *acc += product[8 * block + k];
            }
        }
    }
    let mut total = [0.0; UNITS];
    for k in 0..4 {
        for (u, total) in total.iter_mut().enumerate() {
            *total += acc[k][u] + acc[k + 4][u];
        }
    }
    for i in (N / 8) * 8..N {
        for (total, product) in total.iter_mut().zip(&product) {
            *total += product[i];
        }
    }
    total
}

/// The channel's arithmetic, inlined into the function `pulp` compiled for
/// the CPU's instruction set.
#[inline(always)]
fn channel<S: pulp::Simd, const I: usize, const H: usize, const O: usize>(
    simd: S,
    net: &Mlp<I, H, O>,
    u: &[f64; I],
    error: &[f64; O],
) -> [f64; I] {
    let (w1, w2) = (net.w1.as_slice(), net.w2.as_slice());
    let mut z: [f64; H] = net.b1.into();
    for (column, u) in w1.chunks_exact(H).zip(u) {
        for (z, w) in z.iter_mut().zip(column) {
            *z += w * u;
        }
    }
    let slope = z.map(|z| 1.0 / (1.0 + z * z).sqrt());
    let mut back = [0.0; H];
    let whole = H / UNITS * UNITS;
    for (back, w) in back[..whole].chunks_exact_mut(UNITS).zip(w2.chunks_exact(UNITS * O)) {
        back.copy_from_slice(&dots::<O>(w, error));
    }
    for (back, column) in back[whole..].iter_mut().zip(w2[whole * O..].chunks_exact(O)) {
        *back = dot::<S, O>(simd, column, error);
    }
    let mut delta = [0.0; H];
    for ((delta, back), s) in delta.iter_mut().zip(&back).zip(&slope) {
        *delta = back * s * s * s;
    }
    let mut grad = [0.0; I];
    for (grad, column) in grad.iter_mut().zip(w1.chunks_exact(H)) {
        *grad = dot::<S, H>(simd, column, &delta);
    }
    grad
}

/// [`channel`] for one network and one error, as a kernel for `pulp`.
struct Channel<'a, const I: usize, const H: usize, const O: usize> {
    net: &'a Mlp<I, H, O>,
    u: [f64; I],
    error: [f64; O],
}

impl<const I: usize, const H: usize, const O: usize> pulp::WithSimd for Channel<'_, I, H, O> {
    type Output = [f64; I];

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> Self::Output {
        channel(simd, self.net, &self.u, &self.error)
    }
}

impl<const I: usize, const H: usize, const O: usize> Mlp<I, H, O> {
    /// Jᵀ e for the network's Jacobian J at `u`: [`Mlp::input_gradient`] of
    /// the forward pass at `u`, to the bit, without the output layer.
    pub fn error_channel(&self, u: &SVector<f64, I>, error: &SVector<f64, O>) -> SVector<f64, I> {
        let kernel = Channel {
            net: self,
            u: (*u).into(),
            error: (*error).into(),
        };
        ARCH.dispatch(kernel).into()
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::sim::model::body::robot::{Angles, Config};
    use crate::sim::model::net::fk_net::FkNet;
    use crate::sim::model::rng::SimRng;

    /// A value in ±`scale`, or a zero of either sign with probability `zeros`
    /// (where sums keep or lose a sign).
    fn value(rng: &mut SimRng, scale: f64, zeros: f64) -> f64 {
        let v = rng.symmetric(scale);
        if rng.unit() < zeros { 0.0f64.copysign(v) } else { v }
    }

    fn bits<const N: usize>(v: &SVector<f64, N>) -> [u64; N] {
        std::array::from_fn(|i| v[i].to_bits())
    }

    proptest! {
        #[test]
        fn the_channel_is_the_networks_bit_for_bit(
            seed in any::<u64>(),
            zeros in prop::sample::select(vec![0.0, 0.3, 1.0]),
            spread in prop::sample::select(vec![1.0, 1e-3, 30.0]),
        ) {
            let mut rng = SimRng::seed_from(seed);
            let mut net = FkNet::random(&mut rng);
            net.w2 *= spread;
            let theta = Angles::from_fn(|_, _| rng.uniform(0.0, 3.2));
            let error = Config::from_fn(|_, _| value(&mut rng, 2.0, zeros));
            let expected = net.input_gradient(&net.forward(&theta), &error);
            prop_assert_eq!(bits(&net.error_channel(&theta, &error)), bits(&expected));
            // Every instruction set pulp can dispatch to here gives the same bits.
            let kernel = || Channel { net: &net, u: theta.into(), error: error.into() };
            let scalar = pulp::WithSimd::with_simd(kernel(), pulp::Scalar::new());
            prop_assert_eq!(scalar.map(f64::to_bits), bits(&expected));
            #[cfg(target_arch = "x86_64")]
            {
                if let Some(v3) = pulp::x86::V3::try_new() {
                    prop_assert_eq!(pulp::Arch::V3(v3).dispatch(kernel()).map(f64::to_bits), bits(&expected));
                }
                if let Some(v4) = pulp::x86::V4::try_new() {
                    prop_assert_eq!(pulp::Arch::V4(v4).dispatch(kernel()).map(f64::to_bits), bits(&expected));
                }
            }
        }
    }
}
