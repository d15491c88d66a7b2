//! The simulation's one source of randomness.
//!
//! Every draw the paper asks for (step 0's random weights and angles, step 1's
//! goal, step 6.1's noise ξ, the baseline's joint changes) goes through
//! [`SimRng`]. The generator is xoshiro256++ and the mapping from its 64-bit
//! words to floats and indices is written out here rather than borrowed from
//! `rand`'s distributions, whose value streams are allowed to change between
//! versions: a seed must name the same run on any machine, forever.

use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// A portable, serialisable pseudo-random generator.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct SimRng(Xoshiro256PlusPlus);

impl SimRng {
    /// A generator seeded from one number.
    pub fn seed_from(seed: u64) -> Self {
        Self(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    /// The next raw 64-bit word.
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in `[0, 1)` with 53 bits of precision.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in `[-half_width, half_width)`: the paper's "uniform random
    /// variable between ±q".
    pub fn symmetric(&mut self, half_width: f64) -> f64 {
        self.uniform(-half_width, half_width)
    }

    /// Uniform integer in `0..n` by Lemire's multiply-shift (bias below 2^-32 for
    /// the small `n` used here). `n` must be positive.
    pub fn below(&mut self, n: u32) -> u32 {
        debug_assert!(n > 0);
        ((u128::from(self.next_u64()) * u128::from(n)) >> 64) as u32
    }

    /// The generator's four state words, as xoshiro256++ names them (s₀..s₃):
    /// what a lane-wise copy of the generator starts from. Read through the
    /// generator's own serialised form, its only view of the state; rare
    /// (once a goal per repetition in lock-step), so the cost does not count.
    pub(crate) fn state(&self) -> [u64; 4] {
        #[derive(Deserialize)]
        struct Words {
            s: [u64; 4],
        }
        let tree = serde_json::to_value(&self.0).expect("a generator always serialises");
        serde_json::from_value::<Words>(tree)
            .expect("xoshiro256++ is four words")
            .s
    }

    /// The generator in state `s` (from [`SimRng::state`], perhaps advanced
    /// elsewhere by the same algorithm). `s` must not be all zeros.
    pub(crate) fn from_state(s: [u64; 4]) -> Self {
        debug_assert!(s.iter().any(|&w| w != 0), "xoshiro's all-zero state");
        let mut seed = [0u8; 32];
        for (bytes, word) in seed.chunks_exact_mut(8).zip(s) {
            bytes.copy_from_slice(&word.to_le_bytes());
        }
        Self(Xoshiro256PlusPlus::from_seed(seed))
    }

    /// True when the generator's state is usable: xoshiro's all-zero state only
    /// ever produces zeros, so a snapshot carrying it has been tampered with.
    pub fn is_valid(&self) -> bool {
        let mut probe = self.clone();
        (0..4).any(|_| probe.next_u64() != 0)
    }
}

/// The seed of repetition `index` of an experiment with base seed `base`
/// (SplitMix64 of the pair): each repetition gets its own well-separated
/// stream, and the mapping does not depend on how repetitions are scheduled.
pub fn derive_seed(base: u64, index: u64) -> u64 {
    let mut z = base ^ index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A golden test: if this fails, every seeded run in the project has
    /// changed, and every recorded result and snapshot with it. The pinned
    /// words were checked against an independent implementation of
    /// SplitMix64 seeding and xoshiro256++ (Blackman and Vigna).
    #[test]
    fn first_draws_are_pinned() {
        let mut rng = SimRng::seed_from(1);
        let words: Vec<u64> = (0..3).map(|_| rng.next_u64()).collect();
        insta::assert_debug_snapshot!(words);
        let mut rng = SimRng::seed_from(1);
        let expected = (words[0] >> 11) as f64 / (1u64 << 53) as f64;
        assert_eq!(rng.unit().to_bits(), expected.to_bits());
    }

    #[test]
    fn the_state_read_out_is_the_generator() {
        let mut rng = SimRng::seed_from(11);
        rng.next_u64();
        let mut copy = SimRng::from_state(rng.state());
        assert_eq!(copy, rng);
        assert_eq!(copy.next_u64(), rng.next_u64());
        assert_ne!(rng.state(), SimRng::seed_from(11).state());
    }

    #[test]
    fn unit_and_below_stay_in_range() {
        let mut rng = SimRng::seed_from(7);
        for _ in 0..10_000 {
            let u = rng.unit();
            assert!((0.0..1.0).contains(&u));
            assert!(rng.below(12) < 12);
            let s = rng.symmetric(0.01);
            assert!((-0.01..0.01).contains(&s));
        }
    }

    #[test]
    fn below_covers_every_value_evenly() {
        let mut rng = SimRng::seed_from(3);
        let mut counts = [0u32; 12];
        for _ in 0..120_000 {
            counts[rng.below(12) as usize] += 1;
        }
        for c in counts {
            assert!((9_500..10_500).contains(&c), "{counts:?}");
        }
    }

    #[test]
    fn derived_seeds_are_pinned() {
        // SplitMix64 of (base, index), worked out independently of this
        // code; a change here re-seeds every repetition of every experiment.
        assert_eq!(derive_seed(1, 0), 0xe4d9_7177_1b65_2c20);
        assert_eq!(derive_seed(1, 1), 0xbeeb_8da1_658e_ec67);
        assert_eq!(derive_seed(2, 0), 0x9758_35de_1c97_56ce);
        // The explorer's side-by-side goal stream.
        assert_eq!(derive_seed(1, u64::MAX), 0x5692_161d_100b_05e5);
    }

    #[test]
    fn zero_state_is_invalid() {
        let zero: SimRng = ron::from_str("(s:(0,0,0,0))").unwrap();
        assert!(!zero.is_valid());
        assert!(SimRng::seed_from(0).is_valid());
    }
}
