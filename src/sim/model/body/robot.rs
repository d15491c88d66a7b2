//! The planar five-joint "trunk" robot of the paper's Figure 1, and the
//! two-handed "pincer" of Ackley's expanded version (see [`Kind::Pincer`]).
//!
//! # Angle convention
//! Each joint angle θᵢ is the interior angle between the two limbs the joint
//! connects, limited to 4°..176° (paper, "Forward and inverse kinematics"), so
//! 180° would be straight and the trunk always curls the same way, like a
//! trunk. Joint 1 sits at the anchor `f` and is measured against a fixed base
//! line that leaves the anchor towards −x; joints 2..5 sit at `e`, `d`, `c`
//! and `b`. Walking out from the anchor, every joint turns the heading
//! counter-clockwise by π − θᵢ, so the heading of limb k is
//! `Σ_{j≤k} (π − θⱼ)` and the first limb leaves the anchor into the upper
//! half-plane.
//!
//! # Points and coordinates
//! The configuration vector X holds six (x, y) pairs in the paper's order,
//! `a` (the tip) first and `f` (the anchor, constant) last: `[a_x, a_y, b_x,
//! b_y, …, f_x, f_y]`. The first arm section is `a`–`b`.
//! Segment lengths are listed from the anchor outwards: `f–e, e–d, d–c, c–b,
//! b–a`.
//!
//! # The pincer
//! The same six points and five angles, anchored in the middle: the limb
//! `c`–`d` is a palm pivoting about its midpoint at the anchor, and two
//! two-limb fingers end in the hands `a` and `f`, so no point is fixed (the
//! paper: "with the trunk robot (though not with the 'pincer') f_x and f_y have
//! constant values"). θ₁ orients the palm as the trunk's first joint orients
//! its first limb (c→d heads π − θ₁); θ₂ and θ₃ are the interior angles at `d`
//! and `e`, turning counter-clockwise; θ₄ and θ₅ those at `c` and `b`,
//! turning clockwise, so that both fingers curl to the same side and close
//! like a claw. Its segment lengths are listed palm first: `c–d, d–e, e–f,
//! c–b, b–a`. The network keeps its 5 inputs and 12 outputs: the body changes
//! the kinematics, not the sizes.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

pub use crate::sim::model::body::kind::Kind;
use crate::sim::model::error::FieldError;
use crate::sim::model::limits;
use crate::sim::model::validate::{in_range, within};

/// Number of joints (and network inputs).
pub const JOINTS: usize = 5;
/// Number of joint points `a..f`.
pub const POINTS: usize = 6;
/// Number of configuration coordinates (and network outputs).
pub const COORDS: usize = 2 * POINTS;

/// Joint angles θ in radians, θ₁ at the anchor.
pub type Angles = SVector<f64, JOINTS>;
/// A configuration X: the six joint points, tip first.
pub type Config = SVector<f64, COORDS>;
/// ∂X/∂θ.
pub type Jacobian = SMatrix<f64, COORDS, JOINTS>;

/// The robot's body, geometry and joint limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Robot {
    /// The trunk (left out of files) or the pincer.
    #[serde(default, skip_serializing_if = "Kind::is_trunk")]
    pub kind: Kind,
    /// Limb lengths: for the trunk from the anchor outwards, f–e, e–d, d–c,
    /// c–b, b–a; for the pincer palm first, c–d, d–e, e–f, c–b, b–a.
    pub segment_lengths: [f64; JOINTS],
    /// Position of the anchor `f`.
    pub anchor: (f64, f64),
    /// Smallest joint angle, degrees (the paper: 4).
    pub min_angle_deg: f64,
    /// Largest joint angle, degrees (the paper: 176).
    pub max_angle_deg: f64,
}

impl Robot {
    /// Check the geometry and the joint limits.
    pub fn validate(&self) -> Result<(), FieldError> {
        for (i, l) in self.segment_lengths.iter().enumerate() {
            in_range(
                &format!("segment_lengths[{i}]"),
                *l,
                limits::SEGMENT.0,
                limits::SEGMENT.1,
            )?;
        }
        within("anchor.x", self.anchor.0, limits::COORDINATE)?;
        within("anchor.y", self.anchor.1, limits::COORDINATE)?;
        in_range("min_angle_deg", self.min_angle_deg, 0.0, 180.0)?;
        in_range("max_angle_deg", self.max_angle_deg, self.min_angle_deg, 180.0)
    }

    /// Smallest legal angle v⁻ in radians.
    pub fn min_angle(&self) -> f64 {
        self.min_angle_deg.to_radians()
    }

    /// Largest legal angle v⁺ in radians.
    pub fn max_angle(&self) -> f64 {
        self.max_angle_deg.to_radians()
    }

    /// Total length of the arm: the reach of a straightened trunk.
    pub fn total_length(&self) -> f64 {
        self.segment_lengths.iter().sum()
    }

    /// Clip every angle against `[v⁻, v⁺]` (Figure 4 step 4).
    pub fn clip(&self, theta: &Angles) -> Angles {
        let (lo, hi) = (self.min_angle(), self.max_angle());
        theta.map(|t| t.clamp(lo, hi))
    }

    /// True when every angle is finite and within the limits.
    pub fn is_legal(&self, theta: &Angles) -> bool {
        let (lo, hi) = (self.min_angle(), self.max_angle());
        theta.iter().all(|t| t.is_finite() && (lo..=hi).contains(t))
    }

    /// Headings of the five limbs, anchor outwards.
    fn headings(theta: &Angles) -> [f64; JOINTS] {
        let mut heading = 0.0;
        let mut out = [0.0; JOINTS];
        for (h, t) in out.iter_mut().zip(theta.iter()) {
            heading += std::f64::consts::PI - t;
            *h = heading;
        }
        out
    }

    /// Exact forward kinematics: the configuration X for angles θ.
    ///
    /// Trigonometry goes through the `libm` crate, a software implementation,
    /// so the same angles give the same bits on every platform.
    pub fn forward(&self, theta: &Angles) -> Config {
        match self.kind {
            Kind::Trunk => self.trunk_forward(theta),
            Kind::Pincer => self.pincer_forward(theta),
        }
    }

    /// The pincer's kinematics (module docs).
    fn pincer_forward(&self, theta: &Angles) -> Config {
        use std::f64::consts::PI;
        let [palm, de, ef, cb, ba] = self.segment_lengths;
        let step = |p: (f64, f64), length: f64, heading: f64| {
            (p.0 + length * libm::cos(heading), p.1 + length * libm::sin(heading))
        };
        let palm_heading = PI - theta[0];
        let d = step(self.anchor, palm / 2.0, palm_heading);
        let c = step(self.anchor, -palm / 2.0, palm_heading);
        let de_heading = palm_heading + (PI - theta[1]);
        let e = step(d, de, de_heading);
        let f = step(e, ef, de_heading + (PI - theta[2]));
        let cb_heading = palm_heading + theta[3];
        let b = step(c, cb, cb_heading);
        let a = step(b, ba, cb_heading - (PI - theta[4]));
        Config::from_iterator([a, b, c, d, e, f].into_iter().flat_map(|(x, y)| [x, y]))
    }

    /// The trunk's kinematics (module docs).
    fn trunk_forward(&self, theta: &Angles) -> Config {
        let mut x = Config::zeros();
        let (mut px, mut py) = self.anchor;
        x[2 * (POINTS - 1)] = px;
        x[2 * (POINTS - 1) + 1] = py;
        for (k, h) in Self::headings(theta).iter().enumerate() {
            px += self.segment_lengths[k] * libm::cos(*h);
            py += self.segment_lengths[k] * libm::sin(*h);
            let point = POINTS - 2 - k;
            x[2 * point] = px;
            x[2 * point + 1] = py;
        }
        x
    }

    /// The Jacobian ∂X/∂θ of [`Robot::forward`]: analytic for the trunk,
    /// central differences for the pincer.
    pub fn jacobian(&self, theta: &Angles) -> Jacobian {
        match self.kind {
            Kind::Trunk => self.trunk_jacobian(theta),
            Kind::Pincer => self.numeric_jacobian(theta),
        }
    }

    /// Central differences with a step of 1e-6 radians.
    fn numeric_jacobian(&self, theta: &Angles) -> Jacobian {
        const H: f64 = 1e-6;
        let mut jac = Jacobian::zeros();
        for j in 0..JOINTS {
            let (mut up, mut down) = (*theta, *theta);
            up[j] += H;
            down[j] -= H;
            jac.set_column(j, &((self.forward(&up) - self.forward(&down)) / (2.0 * H)));
        }
        jac
    }

    /// The trunk's analytic Jacobian. Raising θⱼ turns every limb from j
    /// outwards clockwise, so a point beyond joint j moves by
    /// Σ Lₖ (sin hₖ, −cos hₖ) over the limbs k ≥ j that lead to it.
    ///
    /// Each heading's sine and cosine are taken once (five of each, not the
    /// thirty-five the sums use: they were 61% of a run with the exact
    /// Jacobian); the sums and their order are unchanged.
    fn trunk_jacobian(&self, theta: &Angles) -> Jacobian {
        let headings = Self::headings(theta);
        let (sin, cos) = (headings.map(libm::sin), headings.map(libm::cos));
        let mut jac = Jacobian::zeros();
        for point in 0..POINTS - 1 {
            let limbs = POINTS - 1 - point;
            for j in 0..limbs {
                for k in j..limbs {
                    jac[(2 * point, j)] += self.segment_lengths[k] * sin[k];
                    jac[(2 * point + 1, j)] -= self.segment_lengths[k] * cos[k];
                }
            }
        }
        jac
    }

    /// The tip `a` of a configuration.
    pub fn tip(x: &Config) -> (f64, f64) {
        (x[0], x[1])
    }

    /// Point `i` (0 = `a`, 5 = `f`) of a configuration.
    pub fn point(x: &Config, i: usize) -> (f64, f64) {
        (x[2 * i], x[2 * i + 1])
    }
}

#[cfg(test)]
impl Robot {
    /// A trunk of five unit limbs at the origin, for worked examples.
    pub(crate) fn unit_trunk() -> Robot {
        Robot {
            kind: Kind::Trunk,
            segment_lengths: [1.0; JOINTS],
            anchor: (0.0, 0.0),
            min_angle_deg: 4.0,
            max_angle_deg: 176.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Names of the joint points in configuration order.
    const POINT_NAMES: [char; POINTS] = ['a', 'b', 'c', 'd', 'e', 'f'];

    fn unit_trunk() -> Robot {
        Robot::unit_trunk()
    }

    fn deg(values: [f64; JOINTS]) -> Angles {
        Angles::from_iterator(values.iter().map(|d| d.to_radians()))
    }

    fn assert_point(x: &Config, i: usize, expected: (f64, f64)) {
        let (px, py) = Robot::point(x, i);
        assert!(
            (px - expected.0).abs() < 1e-12 && (py - expected.1).abs() < 1e-12,
            "point {}: ({px}, {py}) != {expected:?}",
            POINT_NAMES[i]
        );
    }

    #[test]
    fn right_angles_trace_a_square_spiral() {
        // Every turn is 90° counter-clockwise: up, left, down, right, up.
        let x = unit_trunk().forward(&deg([90.0; JOINTS]));
        assert_point(&x, 5, (0.0, 0.0));
        assert_point(&x, 4, (0.0, 1.0));
        assert_point(&x, 3, (-1.0, 1.0));
        assert_point(&x, 2, (-1.0, 0.0));
        assert_point(&x, 1, (0.0, 0.0));
        assert_point(&x, 0, (0.0, 1.0));
    }

    #[test]
    fn obtuse_first_joint_leans_right_and_the_rest_curl_left() {
        // θ1 = 150° turns 30°: heading 30°. θ2 = 120° turns 60° more: 90°.
        let trunk = Robot {
            segment_lengths: [2.0, 1.0, 1.0, 1.0, 0.5],
            anchor: (1.0, -1.0),
            ..unit_trunk()
        };
        let x = trunk.forward(&deg([150.0, 120.0, 180.0, 180.0, 90.0]));
        let s3 = 3f64.sqrt();
        assert_point(&x, 4, (1.0 + s3, 0.0));
        assert_point(&x, 3, (1.0 + s3, 1.0));
        assert_point(&x, 1, (1.0 + s3, 3.0));
        // The last 90° joint turns the tip section to point along -x.
        assert_point(&x, 0, (0.5 + s3, 3.0));
    }

    #[test]
    fn limb_lengths_are_preserved() {
        let trunk = Robot {
            segment_lengths: [0.3, 0.25, 0.2, 0.15, 0.1],
            ..unit_trunk()
        };
        let x = trunk.forward(&deg([17.0, 44.0, 91.0, 133.0, 170.0]));
        for k in 0..JOINTS {
            let (ox, oy) = Robot::point(&x, POINTS - 1 - k);
            let (nx, ny) = Robot::point(&x, POINTS - 2 - k);
            let length = (nx - ox).hypot(ny - oy);
            assert!((length - trunk.segment_lengths[k]).abs() < 1e-12);
        }
    }

    #[test]
    fn clip_respects_the_joint_limits() {
        let trunk = unit_trunk();
        let clipped = trunk.clip(&Angles::new(0.0, 3.2, 1.0, -1.0, 4.0));
        assert_eq!(clipped[0], 4f64.to_radians());
        assert_eq!(clipped[1], 176f64.to_radians());
        assert_eq!(clipped[2], 1.0);
        assert!(trunk.is_legal(&clipped));
        assert!(!trunk.is_legal(&Angles::new(0.0, 1.0, 1.0, 1.0, 1.0)));
        assert!(!trunk.is_legal(&Angles::new(f64::NAN, 1.0, 1.0, 1.0, 1.0)));
    }

    #[test]
    fn the_pincer_is_a_claw_on_a_palm() {
        // Palm vertical (θ1 = 90°): c below d around the anchor. Every other
        // joint at 90°: the d finger goes left then down, the c finger left
        // then up.
        let pincer = Robot {
            kind: Kind::Pincer,
            segment_lengths: [2.0, 1.0, 1.0, 1.0, 1.0],
            ..unit_trunk()
        };
        let x = pincer.forward(&deg([90.0; JOINTS]));
        assert_point(&x, 3, (0.0, 1.0));
        assert_point(&x, 2, (0.0, -1.0));
        assert_point(&x, 4, (-1.0, 1.0));
        assert_point(&x, 5, (-1.0, 0.0));
        assert_point(&x, 1, (-1.0, -1.0));
        assert_point(&x, 0, (-1.0, 0.0));
        // Both hands move: nothing is fixed.
        let other = pincer.forward(&deg([60.0, 120.0, 100.0, 80.0, 140.0]));
        for i in 0..POINTS {
            assert_ne!(Robot::point(&x, i), Robot::point(&other, i));
        }
    }

    #[test]
    fn the_pincer_jacobian_matches_its_kinematics() {
        let pincer = Robot {
            kind: Kind::Pincer,
            segment_lengths: [0.2, 0.25, 0.2, 0.25, 0.2],
            ..unit_trunk()
        };
        let theta = deg([37.0, 101.0, 66.0, 150.0, 12.0]);
        let jac = pincer.jacobian(&theta);
        // A small move agrees with the first-order prediction.
        let dtheta = Angles::repeat(1e-4);
        let predicted = pincer.forward(&theta) + jac * dtheta;
        assert!((pincer.forward(&(theta + dtheta)) - predicted).norm() < 1e-7);
    }

    #[test]
    fn jacobian_matches_central_differences() {
        let trunk = Robot {
            segment_lengths: [0.3, 0.25, 0.2, 0.15, 0.1],
            ..unit_trunk()
        };
        let theta = deg([37.0, 101.0, 66.0, 150.0, 12.0]);
        let jac = trunk.jacobian(&theta);
        let h = 1e-6;
        for j in 0..JOINTS {
            let mut up = theta;
            let mut down = theta;
            up[j] += h;
            down[j] -= h;
            let numeric = (trunk.forward(&up) - trunk.forward(&down)) / (2.0 * h);
            for i in 0..COORDS {
                assert!((numeric[i] - jac[(i, j)]).abs() < 1e-8, "d x{i} / d theta{j}");
            }
        }
    }
}
