//! Figure 4's steps 2 and 3 in every lane, as [`Alvis::search`] computes
//! them: the competition among the don't-bes of each lane's current goal
//! (spherical activations d = 1 / (1 + |x − w| / r), the first largest wins)
//! and the error e(X) = s⁺(w⁺ − x) + s⁻(x − w⁻) it forms with the do-be.
//!
//! The norm is nalgebra's: √(0 + dot(x − w, x − w)) with [`dot`]'s order.

use super::net::dot;
use super::{LANES, Wide, splat, wide, zip};
use crate::sim::alvis::{Ablation, Alvis};
use crate::sim::robot::{COORDS, Config};
use crate::sim::units::SphericalUnit;

/// What one lane's search reads.
#[derive(Clone, Copy)]
pub(crate) struct Lane<'a> {
    /// The current position units X.
    pub x: &'a Config,
    /// The ALVIS network.
    pub alvis: &'a Alvis,
    /// The current goal.
    pub goal: usize,
    /// Terms left out of the error.
    pub ablation: Ablation,
}

/// The output weights and strength (`output`) or the input weights and
/// radius of every lane's unit `pick(lane index, lane)` (zero in empty lanes).
#[inline(always)]
fn gather<'a>(
    lanes: &[Option<Lane<'a>>; LANES],
    pick: impl Fn(usize, &Lane<'a>) -> &'a SphericalUnit,
    output: bool,
) -> ([Wide; COORDS], Wide) {
    let mut w = [splat(0.0); COORDS];
    let mut scalar = splat(0.0);
    for (l, lane) in lanes.iter().enumerate() {
        let Some(lane) = lane else { continue };
        let unit = pick(l, lane);
        let weights = if output { &unit.w_out } else { &unit.w_in };
        for (k, w) in w.iter_mut().enumerate() {
            w[l] = weights[k];
        }
        scalar[l] = if output { unit.strength } else { unit.radius };
    }
    (w, scalar)
}

/// [`SphericalUnit::activation`] of every lane's unit.
#[inline(always)]
fn activation(x: &[Wide; COORDS], w_in: &[Wide; COORDS], radius: &Wide) -> Wide {
    let mut d = [splat(0.0); COORDS];
    for (k, d) in d.iter_mut().enumerate() {
        *d = zip(&x[k], &w_in[k], |x, w| x - w);
    }
    let squares = dot::<COORDS>(|k| zip(&d[k], &d[k], |a, b| a * b));
    wide(|l| 1.0 / (1.0 + (0.0 + squares[l]).sqrt() / radius[l]))
}

/// The winner of every lane (all lanes' goals have `m` don't-bes), and the
/// error of every lane.
#[inline(always)]
fn search(lanes: &[Option<Lane<'_>>; LANES], m: usize) -> ([usize; LANES], [Wide; COORDS]) {
    let mut x = [splat(0.0); COORDS];
    for (l, lane) in lanes.iter().enumerate() {
        if let Some(lane) = lane {
            for (k, x) in x.iter_mut().enumerate() {
                x[l] = lane.x[k];
            }
        }
    }
    let mut winner = [0; LANES];
    let mut best = splat(f64::NEG_INFINITY);
    for i in 0..m {
        let (w_in, radius) = gather(lanes, |_, lane| &lane.alvis.dont_bes(lane.goal)[i], false);
        let d = activation(&x, &w_in, &radius);
        for l in 0..LANES {
            if d[l] > best[l] {
                (winner[l], best[l]) = (i, d[l]);
            }
        }
    }
    let (attract, s_plus) = gather(lanes, |_, lane| &lane.alvis.do_be[lane.goal], true);
    let (repel, s_minus) = gather(lanes, |l, lane| &lane.alvis.dont_bes(lane.goal)[winner[l]], true);
    let mut error = [splat(0.0); COORDS];
    for (k, error) in error.iter_mut().enumerate() {
        let pull = wide(|l| (attract[k][l] - x[k][l]) * s_plus[l]);
        let push = wide(|l| (x[k][l] - repel[k][l]) * s_minus[l]);
        *error = wide(
            |l| match lanes[l].map(|lane| (lane.ablation.without_do_bes, lane.ablation.without_dont_bes)) {
                Some((false, false)) => pull[l] + push[l],
                Some((false, true)) => pull[l],
                Some((true, false)) => push[l],
                _ => 0.0,
            },
        );
    }
    (winner, error)
}

/// [`search`] compiled for the CPU's widest vectors.
pub(crate) struct Search<'s, 'a> {
    /// The lanes that search (`None`: no ALVIS run through the network).
    pub lanes: &'s [Option<Lane<'a>>; LANES],
    /// Don't-bes per goal, the same in every searching lane.
    pub m: usize,
}

impl pulp::WithSimd for Search<'_, '_> {
    type Output = ([usize; LANES], [Wide; COORDS]);

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> Self::Output {
        search(self.lanes, self.m)
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::sim::preset::Preset;
    use crate::sim::rng::SimRng;

    proptest! {
        #[test]
        fn every_lane_is_alvis_search_bit_for_bit(seed in any::<u64>(), ablations in prop::array::uniform8(0u8..4)) {
            let (preset, _) = Preset::load("paper").unwrap();
            let mut rng = SimRng::seed_from(seed);
            let nets: Vec<(Alvis, Config, usize)> = (0..LANES).map(|_| {
                let mut alvis = Alvis::new(12, &preset.alvis, &mut rng);
                for unit in alvis.do_be.iter_mut().chain(alvis.dont_be.iter_mut()) {
                    unit.w_in = Config::from_fn(|_, _| rng.symmetric(0.5));
                    unit.w_out = Config::from_fn(|_, _| rng.symmetric(0.5));
                    unit.strength = rng.uniform(0.0, 5.0);
                    unit.radius = rng.uniform(0.1, 10.0);
                }
                (alvis, Config::from_fn(|_, _| rng.symmetric(0.6)), rng.below(12) as usize)
            }).collect();
            let ablation = |a: u8| Ablation { without_do_bes: a & 1 == 1, without_dont_bes: a & 2 == 2, exact_jacobian: false };
            let lanes: [Option<Lane<'_>>; LANES] = std::array::from_fn(|l| {
                let (alvis, x, goal) = &nets[l];
                Some(Lane { x, alvis, goal: *goal, ablation: ablation(ablations[l]) })
            });
            let (winners, error) = pulp::Arch::new().dispatch(Search { lanes: &lanes, m: 4 });
            for (l, (alvis, x, goal)) in nets.iter().enumerate() {
                let (winner, e) = alvis.search(*goal, x, ablation(ablations[l]));
                prop_assert_eq!(winners[l], winner);
                for k in 0..COORDS {
                    prop_assert_eq!(error[k][l].to_bits(), e[k].to_bits());
                }
            }
        }
    }
}
