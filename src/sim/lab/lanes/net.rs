//! The forward-kinematics network's two passes for `LANES` runs that share
//! one network: [`FkNet::forward`] (Figure 4 step 4's "forward propagate",
//! and X' when it is read from the network) and [`FkNet::input_gradient`]
//! (step 4's error channel run backwards, e(X) → e(θ)).
//!
//! # nalgebra's order, which every lane repeats
//! - `z.gemv(1.0, &w, &x, 1.0)`, the forward pass: column by column, each
//!   element as `z_i = (1·w_ij)·x_j + 1·z_i`. Both products by one are exact,
//!   so each `z_i` is `w_ij·x_j + z_i` for j = 0, 1, … in turn, starting from
//!   the bias; which element goes first does not matter, only each element's
//!   own sequence does.
//! - `w.tr_mul(&v)`, the error channel: one `dot` per column of `w`; see
//!   `dot`. No `mul_add` anywhere.
//! - The activation's `1 / √(1 + z²)` and σ'(z) = s·s·s are elementwise, left
//!   to right, in [`FkNet::forward`] and `hidden_delta` and here alike.

use super::{Wide, map, splat, zip};
use crate::sim::model::body::robot::{COORDS, JOINTS};
use crate::sim::model::net::fk_net::{FkNet, HIDDEN};

/// nalgebra's `dot` (`Matrix::dotx`) of one column of N > 4 rows, whose
/// products `term(i)` are already formed: eight partial sums, the k-th over
/// rows k, k + 8, k + 16, … of the whole blocks of eight; a total that adds
/// (s₀ + s₄), (s₁ + s₅), (s₂ + s₆) and (s₃ + s₇) in turn to a zero; then the
/// rows left over, one at a time.
///
/// nalgebra starts each partial sum at zero too. That addition is left out
/// here, and the result is the same to the bit: `0 + p` differs from `p` only
/// for p = −0, a partial sum that differs only in the sign of a zero stays so
/// while it is zero and becomes identical once a non-zero term arrives, so
/// does a pair of such sums, and the total's first addition, `0 + pair`,
/// turns a zero of either sign into +0. From there on the total is never −0
/// (round-to-nearest gives +0 for an exact cancellation), so adding a zero of
/// either sign leaves it unchanged. The test below checks it on signed zeros.
#[inline(always)]
pub(crate) fn dot<const N: usize>(term: impl Fn(usize) -> Wide) -> Wide {
    const {
        assert!(
            N >= 8,
            "nalgebra special-cases two to four rows; five to seven would not start a block"
        );
    };
    let mut acc = [splat(0.0); 8];
    for (k, acc) in acc.iter_mut().enumerate() {
        *acc = term(k);
    }
    for block in 1..N / 8 {
        for (k, acc) in acc.iter_mut().enumerate() {
            let p = term(8 * block + k);
            *acc = zip(acc, &p, |a, p| a + p);
        }
    }
    let mut total = splat(0.0);
    for (a, b) in [(0, 4), (1, 5), (2, 6), (3, 7)] {
        let pair = zip(&acc[a], &acc[b], |a, b| a + b);
        total = zip(&total, &pair, |t, p| t + p);
    }
    for i in (N / 8) * 8..N {
        let p = term(i);
        total = zip(&total, &p, |t, p| t + p);
    }
    total
}

/// A shared weight times every lane.
#[inline(always)]
fn scale(w: f64, v: &Wide) -> Wide {
    map(v, |v| w * v)
}

/// Hidden unit `i`'s net input z = b₁ + W₁θ, column after column.
#[inline(always)]
fn net_input(net: &FkNet, theta: &[Wide; JOINTS], i: usize) -> Wide {
    let mut z = splat(net.b1[i]);
    for (j, theta) in theta.iter().enumerate() {
        let w = net.w1[(i, j)];
        z = zip(theta, &z, |t, z| w * t + z);
    }
    z
}

/// `1 / √(1 + z²)`: σ(z) = z·s and σ'(z) = s³.
#[inline(always)]
fn slope_root(z: &Wide) -> Wide {
    map(z, |z| 1.0 / (1.0 + z * z).sqrt())
}

/// [`FkNet::forward`]'s output, the predicted configuration, in every lane.
#[inline(always)]
pub(crate) fn predict(net: &FkNet, theta: &[Wide; JOINTS]) -> [Wide; COORDS] {
    let mut hidden = [splat(0.0); HIDDEN];
    for (i, h) in hidden.iter_mut().enumerate() {
        let z = net_input(net, theta, i);
        *h = zip(&z, &slope_root(&z), |z, s| z * s);
    }
    let mut out = [splat(0.0); COORDS];
    for (k, out) in out.iter_mut().enumerate() {
        *out = splat(net.b2[k]);
        for (i, h) in hidden.iter().enumerate() {
            let w = net.w2[(k, i)];
            *out = zip(h, out, |h, o| w * h + o);
        }
    }
    out
}

/// [`FkNet::input_gradient`] at θ for the output error e(X), in every lane,
/// into `grad`; `delta` holds the hidden layer's δ between the two passes.
#[inline(always)]
pub(crate) fn input_gradient(
    net: &FkNet,
    (theta, error): (&[Wide; JOINTS], &[Wide; COORDS]),
    delta: &mut [Wide; HIDDEN],
    grad: &mut [Wide; JOINTS],
) {
    // The net inputs first, then each unit's square root and division one
    // unit ahead of its products: the divider's work for unit i + 1 waits on
    // nothing the products of unit i compute, so the two overlap (issue 21).
    for (i, z) in delta.iter_mut().enumerate() {
        *z = net_input(net, theta, i);
    }
    let mut ahead = slope_root(&delta[0]);
    for i in 0..HIDDEN {
        let s = ahead;
        if i + 1 < HIDDEN {
            ahead = slope_root(&delta[i + 1]);
        }
        let back = dot::<COORDS>(|k| scale(net.w2[(k, i)], &error[k]));
        delta[i] = zip(&back, &s, |b, s| b * s * s * s);
    }
    for (j, grad) in grad.iter_mut().enumerate() {
        *grad = dot::<HIDDEN>(|i| scale(net.w1[(i, j)], &delta[i]));
    }
}

/// `input_gradient` compiled for the CPU's widest vectors, into buffers the
/// caller owns (nothing zeroed, nothing returned by value).
pub struct JointError<'a> {
    /// The shared network.
    pub net: &'a FkNet,
    /// θ per lane.
    pub theta: &'a [Wide; JOINTS],
    /// e(X) per lane.
    pub error: &'a [Wide; COORDS],
    /// The hidden layer's δ, scratch.
    pub delta: &'a mut [Wide; HIDDEN],
    /// e(θ) per lane, written.
    pub out: &'a mut [Wide; JOINTS],
}

impl pulp::WithSimd for JointError<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        input_gradient(self.net, (self.theta, self.error), self.delta, self.out);
    }
}

/// `predict` compiled for the CPU's widest vectors.
pub struct Predict<'a> {
    /// The shared network.
    pub net: &'a FkNet,
    /// θ per lane.
    pub theta: &'a [Wide; JOINTS],
    /// X' per lane, written.
    pub out: &'a mut [Wide; COORDS],
}

impl pulp::WithSimd for Predict<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        *self.out = predict(self.net, self.theta);
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::sim::lab::lanes::LANES;
    use crate::sim::model::body::robot::{Angles, Config};
    use crate::sim::model::rng::SimRng;

    /// Lane `l` of wide values as a nalgebra vector.
    fn lane<const N: usize>(v: &[Wide; N], l: usize) -> nalgebra::SVector<f64, N> {
        nalgebra::SVector::from_fn(|i, _| v[i][l])
    }

    fn bits(v: &Wide) -> [u64; LANES] {
        v.map(f64::to_bits)
    }

    fn lanes(f: impl Fn(usize) -> f64) -> [u64; LANES] {
        std::array::from_fn(|l| f(l).to_bits())
    }

    /// Values in ±`scale`, a fraction `zeros` of them exact zeros of either
    /// sign, where sums can lose or keep a sign.
    fn wide<const N: usize>(rng: &mut SimRng, scale: f64, zeros: f64) -> [Wide; N] {
        std::array::from_fn(|_| {
            std::array::from_fn(|_| {
                let v = rng.symmetric(scale);
                if rng.unit() < zeros { 0.0f64.copysign(v) } else { v }
            })
        })
    }

    #[test]
    fn every_pattern_of_signed_zeros_sums_as_in_nalgebra() {
        let signed = |bit: u32| if bit == 1 { -0.0 } else { 0.0 };
        let ones = [splat(1.0); COORDS];
        for base in (0..1u32 << COORDS).step_by(LANES) {
            let a: [Wide; COORDS] =
                std::array::from_fn(|i| std::array::from_fn(|l| signed((base + l as u32) >> i & 1)));
            let short = dot::<COORDS>(|i| zip(&a[i], &ones[i], |x, y| x * y));
            assert_eq!(bits(&short), lanes(|l| lane(&a, l).dot(&lane(&ones, l))));
        }
    }

    proptest! {
        #[test]
        fn dot_is_nalgebras_bit_for_bit(seed in any::<u64>(), zeros in prop::sample::select(vec![0.0, 0.2, 0.6, 0.9, 1.0])) {
            let mut rng = SimRng::seed_from(seed);
            let (a, b) = (wide::<60>(&mut rng, 3.0, zeros), wide::<60>(&mut rng, 1e-3, zeros));
            let wide_dot = dot::<60>(|i| zip(&a[i], &b[i], |x, y| x * y));
            let (c, d) = (wide::<12>(&mut rng, 1.0, zeros), wide::<12>(&mut rng, 1.0, zeros));
            let short = dot::<12>(|i| zip(&c[i], &d[i], |x, y| x * y));
            prop_assert_eq!(bits(&wide_dot), lanes(|l| lane(&a, l).dot(&lane(&b, l))));
            prop_assert_eq!(bits(&short), lanes(|l| lane(&c, l).dot(&lane(&d, l))));
        }

        #[test]
        fn zeros_of_any_signs_sum_as_in_nalgebra(patterns in prop::array::uniform8(any::<u64>())) {
            let signed = |bit: bool| if bit { -0.0 } else { 0.0 };
            let a: [Wide; 60] = std::array::from_fn(|i| std::array::from_fn(|l| signed(patterns[l] >> i & 1 == 1)));
            let ones = [splat(1.0); 60];
            let wide_dot = dot::<60>(|i| zip(&a[i], &ones[i], |x, y| x * y));
            prop_assert_eq!(bits(&wide_dot), lanes(|l| lane(&a, l).dot(&lane(&ones, l))));
        }

        #[test]
        fn both_passes_are_the_networks_bit_for_bit(seed in any::<u64>()) {
            let mut rng = SimRng::seed_from(seed);
            let net = FkNet::random(&mut rng);
            let theta: [Wide; JOINTS] = std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(0.0, 3.1)));
            let error = wide::<COORDS>(&mut rng, 2.0, 0.1);
            let (mut grad, mut out, mut delta) = ([splat(0.0); JOINTS], [splat(0.0); COORDS], [splat(0.0); HIDDEN]);
            let arch = pulp::Arch::new();
            arch.dispatch(JointError { net: &net, theta: &theta, error: &error, delta: &mut delta, out: &mut grad });
            arch.dispatch(Predict { net: &net, theta: &theta, out: &mut out });
            for l in 0..LANES {
                let (t, e): (Angles, Config) = (lane(&theta, l), lane(&error, l));
                let fwd = net.forward(&t);
                prop_assert_eq!(lane(&out, l).map(f64::to_bits), fwd.output.map(f64::to_bits));
                let expected = net.input_gradient(&fwd, &e);
                prop_assert_eq!(lane(&grad, l).map(f64::to_bits), expected.map(f64::to_bits));
            }
        }
    }
}
