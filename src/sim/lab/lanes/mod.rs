//! Repetitions in lock-step: [`LANES`] independent runs advanced together,
//! their angles, positions and errors side by side (structure of arrays), so
//! that the network's matrix-vector products of Figure 4 step 4 become small
//! matrix-matrix products that the CPU's vector units execute a lane per run.
//!
//! # Why every lane gives the scalar path's bits
//! A lane is one repetition, never a share of one: each lane performs exactly
//! the sequence of `f64` operations the scalar path performs for that run, in
//! the same order, so IEEE 754 rounds each one identically. Concretely:
//! - the products follow nalgebra's own loops operation for operation
//!   ([`net`] says which order each uses); no partial sum is regrouped;
//! - Rust never contracts `a * b + c` into a fused multiply-add, and neither
//!   does the vectoriser, so enabling AVX2 or AVX-512 changes only how many
//!   lanes one instruction computes;
//! - `sqrt` and `/` are correctly rounded in every instruction set, and the
//!   sine and cosine of the kinematics are the `libm` crate's own algorithm
//!   run lane-wise (`trig`), with the scalar function for any lane outside
//!   the range that port covers;
//! - steps 2, 3 and 6 of a plain lane ([`plain`]: do-be units, X from a
//!   trunk, e(θ) from the network) run in lanes on its current goal's units
//!   ([`units`]), with the scalar rules' own operations and order, the winner
//!   the first on a tie, and the draws from the lane's own generator in the
//!   scalar order ([`rng`]: a lane that does not draw keeps its state);
//! - everything rare or branchy (a goal's end with its step 5 and next goal,
//!   the goal network, the exact Jacobian, the pincer, the random policy)
//!   runs per lane through the scalar code itself, on the lane's own
//!   [`Run`](crate::sim::model::run::Run), written back from the lanes first.
//!
//! The batched and the scalar path are compared bit for bit over seeds,
//! presets, policies and ablations (`tests` in `batch`).
//!
//! # Dispatch
//! The kernels are plain loops over `[f64; LANES]`, compiled inside
//! [`pulp::Arch::dispatch`], which runs them in a function built for the best
//! instruction set the CPU reports at run time (AVX-512, AVX2, or none). The
//! crate's `unsafe_code = "forbid"` stands: the one unsafe step, calling a
//! function compiled for features that were detected, lives inside `pulp`.

// The kernels must be inlined into the function `pulp` compiles for the
// detected instruction set: a call that is not inlined runs code built for the
// baseline CPU, unvectorised.
#![allow(clippy::inline_always)]

pub(crate) mod batch;
pub mod kinematics;
pub mod net;
pub(crate) mod plain;
pub(crate) mod rng;
pub(crate) mod trig;
pub(crate) mod units;

/// Repetitions advanced together: one AVX-512 register of `f64`, two AVX2
/// registers.
pub const LANES: usize = 8;

/// One `f64` per lane.
pub type Wide = [f64; LANES];

/// The same value in every lane.
#[inline(always)]
pub(crate) const fn splat(v: f64) -> Wide {
    [v; LANES]
}

/// Lane `l` is `f(l)`. (A plain loop: `std::array::from_fn` leaves calls
/// that are not inlined into the vectorised code.)
#[inline(always)]
pub(crate) fn wide(f: impl Fn(usize) -> f64) -> Wide {
    let mut out = [0.0; LANES];
    for (l, out) in out.iter_mut().enumerate() {
        *out = f(l);
    }
    out
}

/// Lane-wise `f`.
#[inline(always)]
pub(crate) fn map(a: &Wide, f: impl Fn(f64) -> f64) -> Wide {
    wide(|l| f(a[l]))
}

/// Lane-wise `f` of two operands.
#[inline(always)]
pub(crate) fn zip(a: &Wide, b: &Wide, f: impl Fn(f64, f64) -> f64) -> Wide {
    wide(|l| f(a[l], b[l]))
}

/// A lane-wise choice as whole-word masks (all ones: take the first), which
/// the vectoriser turns into bitwise blends where a `bool` would branch.
pub(crate) type Bits = [u64; LANES];

/// The masks of `take`.
#[inline(always)]
pub(crate) fn bits(take: &[bool; LANES]) -> Bits {
    let mut out = [0; LANES];
    for (out, take) in out.iter_mut().zip(take) {
        *out = 0u64.wrapping_sub(u64::from(*take));
    }
    out
}

/// Lane-wise `if take { a } else { b }`, bit for bit either operand.
#[inline(always)]
pub(crate) fn select(take: &Bits, a: &Wide, b: &Wide) -> Wide {
    wide(|l| f64::from_bits((a[l].to_bits() & take[l]) | (b[l].to_bits() & !take[l])))
}
