//! The ranges a run's arithmetic survives, which validation enforces on every
//! preset and loaded snapshot (`--allow-edited` skips only the checksum).
//!
//! The shipped presets sit far inside them (strength cap 5, k_s 1, a trunk of
//! length 1 within a unit of the origin). The bounds follow from where a
//! value enters the arithmetic:
//! - A radius is k_s / max(.1, s) with s in [0, cap] (steps 5.3-6.4): with k_s
//!   and the cap within [`K_S`] and [`STRENGTH`] it stays between 1e-12 and
//!   1e7, so it neither overflows to infinity (k_s = 1e308) nor underflows to
//!   zero (k_s = 5e-324), which made the activation 0/0.
//! - Step 3's error is a strength times a distance: a cap of 1e308 times a
//!   weight of 100 overflowed to infinity and the error channel then made
//!   NaN of inf − inf. Strengths (and p⁺, p⁻, which set them) below
//!   [`STRENGTH`] and weights below [`WEIGHT`] keep it below 1e18, and the
//!   backpropagated e(θ) far below the largest f64. Step 4 clips k_r e(θ) to
//!   ±q, so k_r needs no bound of its own: an infinite product clips to q.
//! - Positions (the anchor, the keypad, reaching targets) within
//!   [`COORDINATE`] and limbs within [`SEGMENT`] keep every point, distance
//!   and trained output finite; a trunk of infinite total length trained into
//!   a NaN network, and a subnormal one into an infinite tip-error fraction.
//! - Counters below [`ITERATIONS`] cannot wrap when one is added, and are
//!   exact as f64 in means and rates.
//!
//! A unit's weights can drift: ξ ≤ 1 moves them at most one unit per
//! iteration, so a legitimate run needs 1e12 iterations (eight days
//! unthrottled, far longer in fact) before [`WEIGHT`] could refuse its save.

/// Largest strength cap, p⁺ and p⁻.
pub const STRENGTH: f64 = 1e6;
/// Smallest and largest k_s.
pub const K_S: (f64, f64) = (1e-6, 1e6);
/// Largest magnitude of a unit's weight in a loaded run.
pub const WEIGHT: f64 = 1e12;
/// Largest magnitude of a position, a key pitch or size, a reaching
/// tolerance, and of the reaching gain k.
pub const COORDINATE: f64 = 1e6;
/// Shortest and longest limb.
pub const SEGMENT: (f64, f64) = (1e-6, 1e3);
/// Largest iteration count a run may reach: 2^53.
pub const ITERATIONS: u64 = 1 << 53;
/// The random baseline is a mean time per goal: at least one iteration, and
/// at most the largest per-goal cap.
pub const BASELINE: (f64, f64) = (1.0, 1e8);
