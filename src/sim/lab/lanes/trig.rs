//! Sine and cosine of every lane, bit for bit the `libm` crate's `sin` and
//! `cos` (which the kinematics use, so that angles give the same bits on every
//! platform).
//!
//! This is libm's own algorithm (FreeBSD's `k_sin`, `k_cos` and the fast and
//! "medium" branches of `rem_pio2`), written so that every lane runs the same
//! floating-point operations: each branch's integer test on the argument's
//! high word becomes a per-lane choice of which result to keep, and the
//! floating-point sequence of each branch is unchanged. One shared argument
//! reduction serves both functions, as in libm's `sincos`. Lanes libm would
//! send elsewhere (|x| below 2⁻²⁶, at or above 2²⁰·π/2, infinite or NaN) are
//! handed to libm itself.

use super::{LANES, Wide};

const TO_INT: f64 = 1.5 / f64::EPSILON;
const INV_PIO2: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1);

const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);

const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);

/// Lane-wise `if take { a } else { b }`, kept branch-free so that the lane
/// loop stays vectorised.
#[inline(always)]
fn pick(take: bool, a: f64, b: f64) -> f64 {
    if take { a } else { b }
}

/// The exponent field of `x`'s high word.
#[inline(always)]
fn exponent(x: f64) -> i32 {
    (x.to_bits() >> 52) as i32 & 0x7ff
}

/// One further round of the medium reduction (2nd or 3rd) from `t`:
/// (r, w, y0).
#[inline(always)]
fn round(f_n: f64, t: f64, part: f64, tail: f64) -> (f64, f64, f64) {
    let w = f_n * part;
    let r = t - w;
    let w = f_n * tail - ((t - r) - w);
    (r, w, r - w)
}

/// The medium branch of `rem_pio2`, every round computed and the right one
/// kept: (n, y0, y1).
#[inline(always)]
fn medium(x: f64) -> (f64, f64, f64) {
    let f_n = (x * INV_PIO2 + TO_INT) - TO_INT;
    let r1 = x - f_n * PIO2_1;
    let w1 = f_n * PIO2_1T;
    let y01 = r1 - w1;
    let (r2, w2, y02) = round(f_n, r1, PIO2_2, PIO2_2T);
    let (r3, w3, y03) = round(f_n, r2, PIO2_3, PIO2_3T);
    let ex = exponent(x);
    let second = ex - exponent(y01) > 16;
    let third = second && ex - exponent(y02) > 49;
    let r = pick(third, r3, pick(second, r2, r1));
    let w = pick(third, w3, pick(second, w2, w1));
    let y0 = pick(third, y03, pick(second, y02, y01));
    (f_n, y0, (r - y0) - w)
}

/// libm's `k_sin` (the plain form when `unreduced`, else the one with the
/// tail y) and `k_cos`.
#[inline(always)]
fn kernels(x: f64, y: f64, unreduced: bool) -> (f64, f64) {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    let plain = x + v * (S1 + z * r);
    let with_tail = x - ((z * (0.5 * y - v * r) - y) - v * S1);
    let rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let wc = 1.0 - hz;
    let cos = wc + (((1.0 - wc) - hz) + (z * rc - x * y));
    (pick(unreduced, plain, with_tail), cos)
}

/// libm's `sin(x)` and `cos(x)` from one reduction, and whether `x` lies
/// outside this port (|x| < 2⁻²⁶, |x| ≥ 2²⁰·π/2, inf, NaN: libm's to do).
#[inline(always)]
fn sin_cos_one(x: f64) -> (f64, f64, bool) {
    let ix = (x.to_bits() >> 32) as u32 & 0x7fff_ffff;
    let outside = !(0x3e50_0000..0x4139_21fb).contains(&ix);
    let unreduced = ix <= 0x3fe9_21fb;
    // rem_pio2's fast branch subtracts k·π/2 in two pieces up to 9π/4,
    // except near multiples of π/2, where it cancels and goes "medium".
    let cancels = (ix <= 0x400f_6a7a && ix & 0xfffff == 0x921fb) || ix == 0x4012_d97c || ix == 0x4019_21fb;
    let fast = !unreduced && !cancels && ix <= 0x401c_463b;
    let multiple =
        1.0 + pick(ix > 0x4002_d97c, 1.0, 0.0) + pick(ix > 0x400f_6a7a, 1.0, 0.0) + pick(ix > 0x4015_fdbc, 1.0, 0.0);
    let k = pick(fast, pick(x.is_sign_negative(), -multiple, multiple), 0.0);
    // With k = 0 (no reduction) this leaves y0 = x and y1 = +0.
    let z = x - k * PIO2_1;
    let fy0 = z - k * PIO2_1T;
    let fy1 = (z - fy0) - k * PIO2_1T;
    let (mn, my0, my1) = medium(x);
    let is_medium = !unreduced && !fast;
    let n = pick(is_medium, mn, k);
    let (s, c) = kernels(pick(is_medium, my0, fy0), pick(is_medium, my1, fy1), unreduced);
    // Quadrant n mod 4: (s, c), (c, −s), (−s, −c), (−c, s).
    let q = n as i32 & 3;
    let sin = pick(q & 1 == 1, c, s);
    let cos = pick(q & 1 == 1, s, c);
    (pick(q >= 2, -sin, sin), pick(q == 1 || q == 2, -cos, cos), outside)
}

/// `(libm::sin(x), libm::cos(x))` in every lane.
#[inline(always)]
pub(crate) fn sin_cos(x: &Wide) -> (Wide, Wide) {
    let mut sin = [0.0; LANES];
    let mut cos = [0.0; LANES];
    let mut outside = [false; LANES];
    for l in 0..LANES {
        (sin[l], cos[l], outside[l]) = sin_cos_one(x[l]);
    }
    if outside.iter().any(|&o| o) {
        for l in (0..LANES).filter(|&l| outside[l]) {
            (sin[l], cos[l]) = (libm::sin(x[l]), libm::cos(x[l]));
        }
    }
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    fn check(x: Wide) -> Result<(), TestCaseError> {
        let (s, c) = sin_cos(&x);
        for l in 0..LANES {
            prop_assert_eq!(s[l].to_bits(), libm::sin(x[l]).to_bits(), "sin({:e})", x[l]);
            prop_assert_eq!(c[l].to_bits(), libm::cos(x[l]).to_bits(), "cos({:e})", x[l]);
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn the_trunks_headings_match_libm(x in prop::array::uniform8(0.0f64..16.0)) {
            check(x)?;
        }

        #[test]
        fn every_magnitude_and_sign_matches_libm(m in prop::array::uniform8(-1.0f64..1.0), e in prop::array::uniform8(-40i32..30)) {
            check(std::array::from_fn(|l| m[l] * 2f64.powi(e[l])))?;
        }

        #[test]
        fn multiples_of_a_quarter_turn_match_libm(k in prop::array::uniform8(-2000i32..2000), ulps in prop::array::uniform8(-3i64..4)) {
            // Where the reduction cancels: k·π/2 to within a few units in the last place.
            check(std::array::from_fn(|l| {
                let x = f64::from(k[l]) * std::f64::consts::FRAC_PI_2;
                f64::from_bits(x.to_bits().wrapping_add_signed(ulps[l]))
            }))?;
        }
    }

    #[test]
    fn special_values_go_to_libm() {
        let x = [0.0, -0.0, f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, 5e-324, 1e-9];
        let (s, c) = sin_cos(&x);
        for l in 0..LANES {
            assert_eq!(s[l].to_bits(), libm::sin(x[l]).to_bits(), "{}", x[l]);
            assert_eq!(c[l].to_bits(), libm::cos(x[l]).to_bits(), "{}", x[l]);
        }
    }
}
