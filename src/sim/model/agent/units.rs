//! Do-be and don't-be units: the spherical units of Burr & Hanson (1987) with
//! ALVIS's strength parameter, and the update rules of Figure 4 steps 5 and 6
//! that act on one unit.

use serde::{Deserialize, Serialize};

use crate::sim::model::body::robot::Config;
use crate::sim::model::rng::SimRng;

/// A spherical unit with its incoming weights `w_xi` (where it responds), its
/// outgoing weights `w_ix` (where it pulls or pushes the arm), its strength
/// `s` (how much say it has) and its radius `r` (how fast its response decays).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphericalUnit {
    /// Incoming weights w_xi, compared with the current position.
    pub w_in: Config,
    /// Outgoing weights w_ix, the position the unit's error term refers to.
    pub w_out: Config,
    /// Strength s, in [0, cap].
    pub strength: f64,
    /// Radius r, positive.
    pub radius: f64,
}

/// The radius that belongs to a strength: r = k_s / max(.1, s)
/// (steps 5.3, 5.4, 6.3, 6.4).
pub fn radius_for(k_s: f64, strength: f64) -> f64 {
    k_s / strength.max(0.1)
}

/// A strength after reinforcement p: s' = min(cap, s + p / (1 + s))
/// (steps 5.2 and 6.2).
pub fn grown(strength: f64, p: f64, cap: f64) -> f64 {
    cap.min(strength + p / (1.0 + strength))
}

/// A strength after the opposite reinforcement p: s' = max(0, s − p)
/// (steps 5.4 and 6.4).
pub fn shrunk(strength: f64, p: f64) -> f64 {
    (strength - p).max(0.0)
}

/// `v`, or a zero of its sign when `v` is subnormal (below
/// `f64::MIN_POSITIVE` in magnitude).
///
/// Why: in the printed rule (no noise on the output weights) a winning
/// don't-be's output weight for a coordinate that is exactly zero, as the
/// trunk's anchor coordinates are, decays by (1 − η) each time it wins, down
/// into the subnormal range, where it sticks at ±5e-324. The error channel
/// would then add subnormals every iteration, and on x86 each such addition
/// takes a microcode assist: `figure4-literal` ran 3-6 times slower per
/// iteration than `paper`. A subnormal weight is too small to move anything:
/// added to any number of the size the simulation holds (above 1e-290, or an
/// exact zero) it changes no bit, so flushing it changes no normal value and
/// no goal record. No normal value is ever flushed.
pub fn flush_subnormal(v: f64) -> f64 {
    if v.abs() < f64::MIN_POSITIVE {
        0.0f64.copysign(v)
    } else {
        v
    }
}

impl SphericalUnit {
    /// A fresh unit (step 0): small random weights in ±`scale`, zero strength,
    /// and the radius that zero strength implies.
    pub fn random(rng: &mut SimRng, scale: f64, k_s: f64) -> Self {
        Self {
            w_in: Config::from_fn(|_, _| rng.symmetric(scale)),
            w_out: Config::from_fn(|_, _| rng.symmetric(scale)),
            strength: 0.0,
            radius: radius_for(k_s, 0.0),
        }
    }

    /// The spherical response d = 1 / (1 + |x − w_x| / r) (step 2): one where
    /// the input matches the weights, falling with distance.
    pub fn activation(&self, x: &Config) -> f64 {
        1.0 / (1.0 + (x - self.w_in).norm() / self.radius)
    }

    /// Logarithmic growth under reinforcement: s' = min(cap, s + p / (1 + s)),
    /// then the radius follows (steps 5.2–5.3 for a do-be, 6.2–6.3 for a
    /// don't-be).
    pub fn grow(&mut self, p: f64, cap: f64, k_s: f64) {
        self.strength = grown(self.strength, p, cap);
        self.radius = radius_for(k_s, self.strength);
    }

    /// Linear decay under the opposite reinforcement: s' = max(0, s − p), then
    /// the radius follows (step 5.4 for don't-bes, 6.4 for the do-be).
    pub fn shrink(&mut self, p: f64, k_s: f64) {
        self.strength = shrunk(self.strength, p);
        self.radius = radius_for(k_s, self.strength);
    }

    /// Record a success (step 5.1): both weight vectors become the
    /// configuration that satisfied the goal.
    pub fn record(&mut self, x: &Config) {
        self.w_in = *x;
        self.w_out = *x;
    }

    /// Move towards a failure (step 6.1): w_ix' = w_ix + η(x' − w_ix) and
    /// w_xi' = w_xi + ξ + η(x' − w_xi).
    ///
    /// The figure prints the second rule with w⁺_xi inside the parentheses;
    /// the unit being updated is the don't-be, and every other rule moves a
    /// weight towards x' from its own value, so we read it as w⁻_xi.
    ///
    /// With `xi_on_output` the same noise ξ is also added to w_ix: the named
    /// deviation [`crate::sim::model::agent::alvis::Variant::DontBeOutputNoise`].
    ///
    /// Output weights moved without noise that land below the smallest normal
    /// `f64` are flushed to zero (see [`flush_subnormal`]). Weights that take
    /// the noise ξ are not: a uniform draw in ±0.01 keeps them out of the
    /// subnormal range, and the check would cost the default preset's loop.
    pub fn track(&mut self, x: &Config, eta: f64, xi: &Config, xi_on_output: bool) {
        self.w_out += eta * (x - self.w_out);
        if xi_on_output {
            self.w_out += xi;
        } else {
            self.w_out.apply(|w| *w = flush_subnormal(*w));
        }
        self.w_in += xi + eta * (x - self.w_in);
    }

    /// True when weights are finite and within [`crate::sim::model::limits::WEIGHT`],
    /// strength in [0, cap] and radius positive.
    pub fn is_valid(&self, cap: f64) -> bool {
        let limit = crate::sim::model::limits::WEIGHT;
        self.w_in.iter().chain(self.w_out.iter()).all(|v| v.abs() <= limit)
            && (0.0..=cap).contains(&self.strength)
            && self.radius.is_finite()
            && self.radius > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> SphericalUnit {
        SphericalUnit {
            w_in: Config::zeros(),
            w_out: Config::zeros(),
            strength: 0.0,
            radius: 2.0,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn activation_is_one_at_the_weights_and_half_at_one_radius() {
        let u = unit();
        assert_eq!(u.activation(&Config::zeros()), 1.0);
        // |x - w| = 5 (a 3-4-5 triangle) with r = 2: d = 1 / (1 + 2.5).
        let mut x = Config::zeros();
        x[0] = 3.0;
        x[1] = 4.0;
        assert!(close(u.activation(&x), 1.0 / 3.5));
        let mut wide = u.clone();
        wide.radius = 5.0;
        assert!(close(wide.activation(&x), 0.5));
    }

    #[test]
    fn growth_is_logarithmic_and_capped_at_five() {
        // Step 5.2 / 6.2 with p = 1 and k_s = 0.5.
        let mut u = unit();
        u.grow(1.0, 5.0, 0.5);
        assert!(close(u.strength, 1.0)); // 0 + 1/(1+0)
        assert!(close(u.radius, 0.5)); // 0.5 / max(.1, 1)
        u.grow(1.0, 5.0, 0.5);
        assert!(close(u.strength, 1.5)); // 1 + 1/2
        u.grow(1.0, 5.0, 0.5);
        assert!(close(u.strength, 1.9)); // 1.5 + 1/2.5
        assert!(close(u.radius, 0.5 / 1.9));
        u.strength = 4.9;
        u.grow(1.0, 5.0, 0.5);
        assert_eq!(u.strength, 5.0); // 4.9 + 1/5.9 > 5
    }

    #[test]
    fn shrink_is_linear_floored_at_zero_and_the_radius_at_a_tenth() {
        // Step 5.4 / 6.4 with p = 0.3 and k_s = 0.5.
        let mut u = unit();
        u.strength = 0.7;
        u.shrink(0.3, 0.5);
        assert!(close(u.strength, 0.4));
        assert!(close(u.radius, 1.25));
        u.shrink(0.3, 0.5);
        assert!(close(u.strength, 0.1));
        u.shrink(0.3, 0.5);
        assert_eq!(u.strength, 0.0);
        assert!(close(u.radius, 5.0)); // 0.5 / max(.1, 0)
    }

    #[test]
    fn only_subnormal_weights_are_flushed() {
        assert_eq!(flush_subnormal(f64::MIN_POSITIVE), f64::MIN_POSITIVE);
        assert_eq!(flush_subnormal(-f64::MIN_POSITIVE), -f64::MIN_POSITIVE);
        assert_eq!(flush_subnormal(5e-324).to_bits(), 0.0f64.to_bits());
        assert_eq!(flush_subnormal(-1e-310).to_bits(), (-0.0f64).to_bits());
        assert_eq!(flush_subnormal(0.3), 0.3);
        // The printed rule's decay towards a zero coordinate ends at zero,
        // not stuck at the smallest subnormal.
        let mut u = unit();
        u.w_out[11] = 1.0;
        for _ in 0..3000 {
            u.track(&Config::zeros(), 0.3, &Config::zeros(), false);
            assert!(u.w_out[11] == 0.0 || u.w_out[11].is_normal());
        }
        assert_eq!(u.w_out[11], 0.0);
    }

    #[test]
    fn record_copies_the_configuration_into_both_weight_vectors() {
        let mut u = unit();
        let x = Config::from_fn(|i, _| i as f64);
        u.record(&x);
        assert_eq!(u.w_in, x);
        assert_eq!(u.w_out, x);
    }

    #[test]
    fn track_moves_a_fraction_eta_with_noise_on_the_input_side_only() {
        // Step 6.1 with eta = 0.25, x' = 4 everywhere, ξ = 0.01 on component 0.
        let mut u = unit();
        u.w_in[0] = 2.0;
        u.w_out[0] = 2.0;
        let x = Config::repeat(4.0);
        let mut xi = Config::zeros();
        xi[0] = 0.01;
        u.track(&x, 0.25, &xi, false);
        assert!(close(u.w_out[0], 2.5)); // 2 + .25 (4 - 2)
        assert!(close(u.w_in[0], 2.51)); // 2 + .01 + .25 (4 - 2)
        assert!(close(u.w_out[1], 1.0)); // 0 + .25 (4 - 0)
        assert!(close(u.w_in[1], 1.0));
        // The deviation adds the same ξ to the output weights too.
        let mut v = unit();
        v.w_out[0] = 2.0;
        v.track(&x, 0.25, &xi, true);
        assert!(close(v.w_out[0], 2.51));
    }
}
