//! The trunk's exact forward kinematics ([`Robot::forward`] for
//! [`Kind::Trunk`]) in every lane: X' of Figure 4 step 4 when the position
//! units are read from the arm. Each lane has its own limbs, so runs of
//! different trunks can share a batch.

use std::f64::consts::PI;

use super::trig::sin_cos;
use super::{Wide, splat, wide, zip};
use crate::sim::model::body::robot::{COORDS, JOINTS, Kind, POINTS, Robot};

/// The trunks of the lanes: limb lengths from the anchor out, and anchors.
#[derive(Clone, Copy, Debug, Default)]
pub struct Trunks {
    /// Limb k's length in every lane.
    pub lengths: [Wide; JOINTS],
    /// The anchor's x and y in every lane.
    pub anchor: [Wide; 2],
}

impl Trunks {
    /// Lane `l` takes `robot`'s geometry.
    pub fn set(&mut self, l: usize, robot: &Robot) {
        debug_assert_eq!(robot.kind, Kind::Trunk);
        for (k, length) in robot.segment_lengths.iter().enumerate() {
            self.lengths[k][l] = *length;
        }
        (self.anchor[0][l], self.anchor[1][l]) = robot.anchor;
    }
}

/// [`Robot::forward`]'s trunk branch in every lane, operation for operation,
/// into `x`: headings accumulated as `h += π − θ` from zero, then each point
/// as the previous one plus `length · (cos h, sin h)`.
#[inline(always)]
fn forward(trunks: &Trunks, theta: &[Wide; JOINTS], x: &mut [Wide; COORDS]) {
    let (mut px, mut py) = (trunks.anchor[0], trunks.anchor[1]);
    x[2 * (POINTS - 1)] = px;
    x[2 * (POINTS - 1) + 1] = py;
    let mut heading = splat(0.0);
    for (k, theta) in theta.iter().enumerate() {
        heading = zip(&heading, theta, |h, t| h + (PI - t));
        let (sin, cos) = sin_cos(&heading);
        let length = &trunks.lengths[k];
        px = wide(|l| px[l] + length[l] * cos[l]);
        py = wide(|l| py[l] + length[l] * sin[l]);
        let point = POINTS - 2 - k;
        x[2 * point] = px;
        x[2 * point + 1] = py;
    }
}

/// `forward` compiled for the CPU's widest vectors, into a buffer the caller
/// owns.
pub struct TrunkForward<'a> {
    /// The lanes' trunks.
    pub trunks: &'a Trunks,
    /// θ per lane.
    pub theta: &'a [Wide; JOINTS],
    /// X' per lane, written.
    pub out: &'a mut [Wide; COORDS],
}

impl pulp::WithSimd for TrunkForward<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        forward(self.trunks, self.theta, self.out);
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::sim::lab::lanes::LANES;
    use crate::sim::model::body::robot::Angles;
    use crate::sim::model::preset::Preset;

    proptest! {
        #[test]
        fn every_lane_is_the_robots_forward_bit_for_bit(
            angles in prop::array::uniform8(prop::array::uniform5(0.0f64..3.2)),
            stretch in prop::array::uniform8(0.5f64..2.0),
        ) {
            let base = Preset::builtin("paper").unwrap();
            let mut trunks = Trunks::default();
            let robots: Vec<Robot> = (0..LANES).map(|l| {
                let mut robot = base.robot.clone();
                robot.segment_lengths[l % JOINTS] *= stretch[l];
                robot.anchor = (stretch[l] - 1.0, 0.5 - stretch[l]);
                trunks.set(l, &robot);
                robot
            }).collect();
            let theta: [Wide; JOINTS] = std::array::from_fn(|j| std::array::from_fn(|l| angles[l][j]));
            let mut x = [splat(f64::NAN); COORDS];
            pulp::Arch::new().dispatch(TrunkForward { trunks: &trunks, theta: &theta, out: &mut x });
            for (l, robot) in robots.iter().enumerate() {
                let expected = robot.forward(&Angles::from(angles[l]));
                for i in 0..COORDS {
                    prop_assert_eq!(x[i][l].to_bits(), expected[i].to_bits());
                }
            }
        }
    }
}
