//! Each lane's repetition's own generator, side by side: xoshiro256++ as
//! [`SimRng`] runs it, one state word per lane in each of the four, so that
//! step 6.1's twelve draws of ξ come from every failing lane at once. A lane
//! draws only where its mask is set: the others keep their state, as their
//! repetitions, stepped alone, would not have drawn.

use super::{Bits, LANES, Wide};
use crate::sim::model::rng::SimRng;

/// Which lanes take part in a lane-wise step.
pub(crate) type Mask = [bool; LANES];

/// The generators of the lanes: `s[k][l]` is word k of lane l's state.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct LaneRng {
    s: [[u64; LANES]; 4],
}

impl LaneRng {
    /// Lane `l` takes `rng`'s state.
    pub fn load(&mut self, l: usize, rng: &SimRng) {
        for (word, value) in self.s.iter_mut().zip(rng.state()) {
            word[l] = value;
        }
    }

    /// Lane `l`'s generator, as far as it has drawn.
    pub fn get(&self, l: usize) -> SimRng {
        SimRng::from_state(self.s.map(|word| word[l]))
    }

    /// [`SimRng::next_u64`] in the lanes of `mask`: the ++ scrambler of
    /// s₀ and s₃, then the state's xor-shift step (kept where the mask is
    /// clear).
    #[inline(always)]
    fn next_u64(&mut self, mask: &Bits) -> [u64; LANES] {
        let [s0, s1, s2, s3] = &mut self.s;
        let mut out = [0; LANES];
        for l in 0..LANES {
            out[l] = s0[l].wrapping_add(s3[l]).rotate_left(23).wrapping_add(s0[l]);
            let t = s1[l] << 17;
            let n2 = s2[l] ^ s0[l];
            let n3 = s3[l] ^ s1[l];
            let n1 = s1[l] ^ n2;
            let n0 = s0[l] ^ n3;
            let (take, keep) = (mask[l], !mask[l]);
            s0[l] = (n0 & take) | (s0[l] & keep);
            s1[l] = (n1 & take) | (s1[l] & keep);
            s2[l] = ((n2 ^ t) & take) | (s2[l] & keep);
            s3[l] = (n3.rotate_left(45) & take) | (s3[l] & keep);
        }
        out
    }

    /// [`SimRng::symmetric`] in the lanes of `mask`: uniform in
    /// [−half, half) from the next word's top 53 bits (other lanes: their
    /// state kept, the value meaningless).
    #[inline(always)]
    pub fn symmetric(&mut self, mask: &Bits, half: &Wide) -> Wide {
        let words = self.next_u64(mask);
        let mut out = [0.0; LANES];
        for l in 0..LANES {
            let unit = (words[l] >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
            let (lo, hi) = (-half[l], half[l]);
            out[l] = lo + (hi - lo) * unit;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    proptest! {
        #[test]
        fn every_lane_draws_as_its_generator_alone(
            seeds in prop::array::uniform8(any::<u64>()),
            masks in prop::collection::vec(prop::array::uniform8(any::<bool>()), 1..40),
        ) {
            let mut alone: Vec<SimRng> = seeds.iter().map(|&s| SimRng::seed_from(s)).collect();
            let mut lanes = LaneRng::default();
            for (l, rng) in alone.iter().enumerate() {
                lanes.load(l, rng);
            }
            let half = std::array::from_fn(|l| 0.01 * (l + 1) as f64);
            for mask in &masks {
                let drawn = lanes.symmetric(&crate::sim::lab::lanes::bits(mask), &half);
                for l in (0..LANES).filter(|&l| mask[l]) {
                    prop_assert_eq!(drawn[l].to_bits(), alone[l].symmetric(half[l]).to_bits());
                }
            }
            for (l, rng) in alone.iter().enumerate() {
                prop_assert_eq!(&lanes.get(l), rng, "lane {}", l);
            }
        }
    }
}
