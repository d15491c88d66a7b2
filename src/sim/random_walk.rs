//! The paper's standard of comparison: "the joint angles are simply changed by
//! uniform random values between q and −q (see Figure 4) on each iteration".

use super::arm::{Arm, Body};
use super::rng::SimRng;
use super::robot::Angles;

/// One iteration of the random baseline: every joint moves by uniform(−q, q),
/// clipped to its limits.
pub fn iterate(body: &Body<'_>, q: f64, arm: &mut Arm, rng: &mut SimRng) {
    let delta = Angles::from_fn(|_, _| rng.symmetric(q));
    arm.move_to(body, body.trunk.clip(&(arm.theta + delta)));
}
