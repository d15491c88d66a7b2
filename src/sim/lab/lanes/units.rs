//! The current goal's do-be and m don't-bes of every lane, side by side, and
//! Figure 4's steps 2, 3 and 6 on them in lanes: the competition (step 2),
//! the error on the position units (step 3) and the failure's reinforcement
//! (step 6.1-6.4). A lane's units are gathered when its goal begins and
//! written back when it ends (or the run is read), so between the two the
//! lanes hold the only current copy.
//!
//! Every lane performs the scalar code's operations in its order:
//! [`SphericalUnit::activation`] is `1 / (1 + √(Σ(x − w)²) / r)` with the
//! sum in nalgebra's `dot` order (a norm's squares are never −0, so its
//! `0 + dot` is the dot itself); the winner is the first unit with the
//! largest activation; the rules of step 6 are [`SphericalUnit::track`],
//! [`grown`], [`shrunk`] and [`radius_for`] themselves, lane by lane.

use super::net::dot;
use super::rng::{LaneRng, Mask};
use super::{Bits, LANES, Wide, bits, select, splat, wide};
use crate::sim::model::agent::alvis::Alvis;
use crate::sim::model::agent::units::{SphericalUnit, flush_subnormal, grown, radius_for, shrunk};
use crate::sim::model::body::robot::COORDS;

/// The most don't-bes per goal the lanes hold; a preset with more searches
/// alone.
pub(crate) const M_MAX: usize = 8;

/// One unit in every lane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Unit {
    w_in: [Wide; COORDS],
    w_out: [Wide; COORDS],
    strength: Wide,
    radius: Wide,
}

impl Default for Unit {
    /// An empty lane's unit: a radius of one keeps its arithmetic finite.
    fn default() -> Self {
        Self {
            w_in: [splat(0.0); COORDS],
            w_out: [splat(0.0); COORDS],
            strength: splat(0.0),
            radius: splat(1.0),
        }
    }
}

impl Unit {
    fn load(&mut self, l: usize, unit: &SphericalUnit) {
        for i in 0..COORDS {
            self.w_in[i][l] = unit.w_in[i];
            self.w_out[i][l] = unit.w_out[i];
        }
        self.strength[l] = unit.strength;
        self.radius[l] = unit.radius;
    }

    fn store(&self, l: usize, unit: &mut SphericalUnit) {
        for i in 0..COORDS {
            unit.w_in[i] = self.w_in[i][l];
            unit.w_out[i] = self.w_out[i][l];
        }
        unit.strength = self.strength[l];
        unit.radius = self.radius[l];
    }

    /// `from`'s weights and strength in lane `l`.
    #[inline(always)]
    fn copy_lane(&mut self, l: usize, from: &Unit) {
        for i in 0..COORDS {
            self.w_in[i][l] = from.w_in[i][l];
            self.w_out[i][l] = from.w_out[i][l];
        }
        self.strength[l] = from.strength[l];
    }

    /// [`SphericalUnit::activation`] at `x` in every lane.
    #[inline(always)]
    fn activation(&self, x: &[Wide; COORDS]) -> Wide {
        let norm_squared = dot::<COORDS>(|i| {
            let mut d = [0.0; LANES];
            for l in 0..LANES {
                let v = x[i][l] - self.w_in[i][l];
                d[l] = v * v;
            }
            d
        });
        let mut d = [0.0; LANES];
        for l in 0..LANES {
            d[l] = 1.0 / (1.0 + norm_squared[l].sqrt() / self.radius[l]);
        }
        d
    }
}

/// The parameters of steps 3 and 6 in every lane.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Rules {
    /// Step 3's pull towards the do-be (no ablation of do-bes).
    pub pull: Bits,
    /// Step 3's push from the winning don't-be (no ablation of don't-bes).
    pub push: Bits,
    /// The deviation's ξ on the winner's output weights too.
    pub output_noise: Bits,
    /// η, p⁻, the strength cap, k_s and ξ's half-width.
    pub eta: Wide,
    pub p_minus: Wide,
    pub cap: Wide,
    pub k_s: Wide,
    pub xi: Wide,
}

/// Every lane's current goal's units.
#[derive(Clone, Debug, Default)]
pub(crate) struct GoalUnits {
    do_be: Unit,
    dont_be: [Unit; M_MAX],
    m: [usize; LANES],
    /// The don't-be that won in each lane, gathered by step 2 for steps 3
    /// and 6.
    won: Unit,
    winners: [u64; LANES],
}

impl GoalUnits {
    /// Lane `l` takes goal `t`'s units of `alvis`. A lane's units past its m
    /// get a radius of NaN: their activation is NaN, which never wins.
    pub fn load(&mut self, l: usize, alvis: &Alvis, t: usize) {
        self.do_be.load(l, &alvis.do_be[t]);
        let units = alvis.dont_bes(t);
        debug_assert!(units.len() <= M_MAX);
        for (u, lanes) in self.dont_be.iter_mut().enumerate() {
            match units.get(u) {
                Some(unit) => lanes.load(l, unit),
                None => lanes.radius[l] = f64::NAN,
            }
        }
        self.m[l] = units.len();
    }

    /// Lane `l`'s units back into goal `t`'s of `alvis`.
    pub fn store(&self, l: usize, alvis: &mut Alvis, t: usize) {
        self.do_be.store(l, &mut alvis.do_be[t]);
        let m = alvis.m();
        for (i, lanes) in self.dont_be.iter().enumerate().take(m) {
            lanes.store(l, &mut alvis.dont_be[t * m + i]);
        }
    }

    /// The most don't-bes any lane has.
    fn m_max(&self) -> usize {
        self.m.iter().copied().max().unwrap_or(0)
    }

    /// Step 2, [`Alvis::winner`] in every lane: the first don't-be with the
    /// largest activation at `x`, gathered into `won`.
    #[inline(always)]
    pub fn compete(&mut self, x: &[Wide; COORDS]) -> [usize; LANES] {
        let (mut best, mut index) = (splat(f64::NEG_INFINITY), [0u64; LANES]);
        for (u, unit) in self.dont_be.iter().enumerate().take(self.m_max()) {
            let d = unit.activation(x);
            for l in 0..LANES {
                let take = d[l] > best[l];
                best[l] = if take { d[l] } else { best[l] };
                index[l] = if take { u as u64 } else { index[l] };
            }
        }
        self.winners = index;
        // Copied lane by lane: blending every unit into place costs more.
        // (The winner's radius is not copied: step 6 sets it anew.)
        for (l, &u) in index.iter().enumerate() {
            self.won.copy_lane(l, &self.dont_be[u as usize]);
        }
        index.map(|u| u as usize)
    }

    /// Step 3, [`Alvis::error`] in every lane for the don't-bes that won:
    /// s⁺(w⁺ − x) + s⁻*(x − w⁻*), or the one term an ablation leaves.
    #[inline(always)]
    pub fn error(&self, x: &[Wide; COORDS], rules: &Rules, out: &mut [Wide; COORDS]) {
        let (attract, repel) = (&self.do_be, &self.won);
        let both = wide_bits(|l| rules.pull[l] & rules.push[l]);
        for (i, out) in out.iter_mut().enumerate() {
            let pull = wide(|l| (attract.w_out[i][l] - x[i][l]) * attract.strength[l]);
            let push = wide(|l| (x[i][l] - repel.w_out[i][l]) * repel.strength[l]);
            let sum = wide(|l| pull[l] + push[l]);
            let one = select(&rules.pull, &pull, &select(&rules.push, &push, &splat(0.0)));
            *out = select(&both, &sum, &one);
        }
    }

    /// Step 6.1-6.4 in the lanes of `failed`, [`Alvis::reinforce_negative`]
    /// for the don't-bes step 2 chose: ξ drawn from each lane's generator,
    /// the winner tracks X' and grows, the do-be shrinks.
    #[inline(always)]
    pub fn reinforce_negative(&mut self, failed: Mask, x: &[Wide; COORDS], rules: &Rules, rng: &mut LaneRng) {
        let failed = bits(&failed);
        let mut xi = [splat(0.0); COORDS];
        for xi in &mut xi {
            *xi = rng.symmetric(&failed, &rules.xi);
        }
        let won = &mut self.won;
        track(won, x, &xi, rules);
        for l in 0..LANES {
            won.strength[l] = grown(won.strength[l], rules.p_minus[l], rules.cap[l]);
            won.radius[l] = radius_for(rules.k_s[l], won.strength[l]);
        }
        let do_be = &mut self.do_be;
        let strength = wide(|l| shrunk(do_be.strength[l], rules.p_minus[l]));
        let radius = wide(|l| radius_for(rules.k_s[l], strength[l]));
        do_be.strength = select(&failed, &strength, &do_be.strength);
        do_be.radius = select(&failed, &radius, &do_be.radius);
        for (l, &u) in self.winners.iter().enumerate().filter(|&(l, _)| failed[l] != 0) {
            let unit = &mut self.dont_be[u as usize];
            unit.copy_lane(l, &self.won);
            unit.radius[l] = self.won.radius[l];
        }
    }
}

/// Lane `l`'s mask is `f(l)`.
#[inline(always)]
fn wide_bits(f: impl Fn(usize) -> u64) -> Bits {
    let mut out = [0; LANES];
    for (l, out) in out.iter_mut().enumerate() {
        *out = f(l);
    }
    out
}

/// [`SphericalUnit::track`] in every lane.
#[inline(always)]
fn track(unit: &mut Unit, x: &[Wide; COORDS], xi: &[Wide; COORDS], rules: &Rules) {
    for i in 0..COORDS {
        let moved = wide(|l| unit.w_out[i][l] + rules.eta[l] * (x[i][l] - unit.w_out[i][l]));
        let noisy = wide(|l| moved[l] + xi[i][l]);
        unit.w_out[i] = select(&rules.output_noise, &noisy, &wide(|l| flush_subnormal(moved[l])));
        unit.w_in[i] = wide(|l| unit.w_in[i][l] + (xi[i][l] + rules.eta[l] * (x[i][l] - unit.w_in[i][l])));
    }
}
