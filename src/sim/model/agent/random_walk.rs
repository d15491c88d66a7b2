//! The paper's standard of comparison: "the joint angles are simply changed by
//! uniform random values between q and −q (see Figure 4) on each iteration".

use crate::sim::model::body::robot::{Angles, Robot};
use crate::sim::model::rng::SimRng;

/// One iteration of the random baseline: every joint moves by uniform(−q, q),
/// clipped to its limits.
pub fn next_angles(trunk: &Robot, q: f64, theta: &Angles, rng: &mut SimRng) -> Angles {
    let delta = Angles::from_fn(|_, _| rng.symmetric(q));
    trunk.clip(&(theta + delta))
}
