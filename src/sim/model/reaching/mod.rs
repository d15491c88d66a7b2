//! The paper's Figures 2 and 3: the trained network used in reverse as a
//! controller, before ALVIS enters. Errors on chosen outputs are propagated
//! through the network to the joint angles (the algorithm's steps 1-3):
//! e(θ) from the error channel, θ' = θ + k e(θ) clipped to the limits, then the
//! new configuration.
//!
//! Figure 2 puts errors on the first arm section only, towards a target
//! arrow: e(a) = h − a, e(b) = t − b. Figure 3 shows how that can fail —
//! the trunk kinks itself too short — and the text suggests the cure: errors
//! for *all* the joints, a whole target configuration, as a do-be unit gives.

pub(crate) mod inverse;

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::arm::Body;
use crate::sim::model::body::robot::{Angles, Config, JOINTS, POINTS, Robot};
use crate::sim::model::choice::Choice;
use crate::sim::model::error::FieldError;
use crate::sim::model::limits;
use crate::sim::model::validate::{all_finite, at_most, count, in_range, within};

/// Where the arm should go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Target {
    /// A target arrow: head h for the tip `a`, tail t for `b`.
    Arrow {
        /// The head h.
        head: (f64, f64),
        /// The tail t.
        tail: (f64, f64),
    },
    /// A whole reachable configuration, given by its joint angles in degrees;
    /// its `a` and `b` make the arrow.
    Pose {
        /// θ₁..θ₅ in degrees.
        angles_deg: [f64; JOINTS],
    },
}

/// Which outputs carry errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Errors {
    /// Figure 2: the tip `a` and `b` only, towards the arrow.
    #[serde(alias = "arrow")]
    Arrow,
    /// Every joint point towards the target pose (needs a `Pose` target).
    #[serde(alias = "all-joints")]
    AllJoints,
}

impl Choice for Errors {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (Errors::Arrow, "arrow", "errors on a and b towards the arrow (Figure 2)"),
        (
            Errors::AllJoints,
            "all-joints",
            "errors on every joint point of the target pose",
        ),
    ];
}

/// A reaching demonstration, as written in a preset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReachSettings {
    /// Starting joint angles, degrees.
    pub start_deg: [f64; JOINTS],
    /// The target.
    pub target: Target,
    /// Which outputs carry errors.
    pub errors: Errors,
    /// The scaling constant k of θ' = θ + k e(θ).
    pub k: f64,
    /// "Close enough": every targeted point within this distance.
    pub tolerance: f64,
    /// Give up after this many iterations.
    pub max_iterations: u32,
}

impl Default for ReachSettings {
    fn default() -> Self {
        Self {
            start_deg: [90.0; JOINTS],
            target: Target::Arrow {
                head: (-0.2, 0.4),
                tail: (-0.2, 0.3),
            },
            errors: Errors::Arrow,
            k: 1.0,
            tolerance: 0.01,
            max_iterations: 256,
        }
    }
}

/// Desired positions for the points that carry errors, tip first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Desired {
    /// One entry per joint point `a..f`.
    pub points: [Option<(f64, f64)>; POINTS],
}

fn degrees(angles: &[f64; JOINTS]) -> Angles {
    Angles::from_iterator(angles.iter().map(|d| d.to_radians()))
}

impl ReachSettings {
    /// The starting angles, clipped to the limits.
    pub fn start(&self, trunk: &Robot) -> Angles {
        trunk.clip(&degrees(&self.start_deg))
    }

    /// The target configuration, when the target is a pose.
    pub fn pose(&self, trunk: &Robot) -> Option<Config> {
        match &self.target {
            Target::Pose { angles_deg } => Some(trunk.forward(&degrees(angles_deg))),
            Target::Arrow { .. } => None,
        }
    }

    /// The target arrow's head and tail.
    pub fn arrow(&self, trunk: &Robot) -> ((f64, f64), (f64, f64)) {
        match &self.target {
            Target::Arrow { head, tail } => (*head, *tail),
            Target::Pose { angles_deg } => {
                let x = trunk.forward(&degrees(angles_deg));
                (Robot::point(&x, 0), Robot::point(&x, 1))
            }
        }
    }

    /// The points that carry errors, and where they should be.
    pub fn desired(&self, trunk: &Robot) -> Desired {
        let mut points = [None; POINTS];
        if let (Some(x), Errors::AllJoints) = (self.pose(trunk), self.errors) {
            for (i, p) in points.iter_mut().enumerate() {
                *p = Some(Robot::point(&x, i));
            }
        } else {
            let (head, tail) = self.arrow(trunk);
            points[0] = Some(head);
            points[1] = Some(tail);
        }
        Desired { points }
    }

    /// Check every field.
    pub fn validate(&self, trunk: &Robot) -> Result<(), FieldError> {
        all_finite("reach.start_deg", self.start_deg.iter())?;
        match &self.target {
            Target::Arrow { head, tail } => {
                for (name, v) in [
                    ("head.x", head.0),
                    ("head.y", head.1),
                    ("tail.x", tail.0),
                    ("tail.y", tail.1),
                ] {
                    within(&format!("reach.target.{name}"), v, limits::COORDINATE)?;
                }
            }
            Target::Pose { angles_deg } => {
                for (i, a) in angles_deg.iter().enumerate() {
                    in_range(
                        &format!("reach.target.angles_deg[{i}]"),
                        *a,
                        trunk.min_angle_deg,
                        trunk.max_angle_deg,
                    )?;
                }
            }
        }
        if self.errors == Errors::AllJoints && matches!(self.target, Target::Arrow { .. }) {
            return Err(FieldError::new("reach.errors", "AllJoints needs a Pose target"));
        }
        at_most("reach.k", self.k, limits::COORDINATE)?;
        at_most("reach.tolerance", self.tolerance, limits::COORDINATE)?;
        count("reach.max_iterations", u64::from(self.max_iterations), 1, 1_000_000)
    }
}

impl Desired {
    /// Step 1: the output errors, desired minus current on the targeted
    /// points, zero elsewhere.
    pub fn output_error(&self, x: &Config) -> Config {
        let mut e = Config::zeros();
        for (i, p) in self.points.iter().enumerate() {
            if let Some((px, py)) = p {
                e[2 * i] = px - x[2 * i];
                e[2 * i + 1] = py - x[2 * i + 1];
            }
        }
        e
    }

    /// The largest distance of a targeted point from where it should be.
    pub fn worst_distance(&self, x: &Config) -> f64 {
        let e = self.output_error(x);
        (0..POINTS)
            .filter(|i| self.points[*i].is_some())
            .map(|i| e[2 * i].hypot(e[2 * i + 1]))
            .fold(0.0, f64::max)
    }
}

/// Steps 2 and 3 once: backpropagate the output errors to e(θ), move by
/// k e(θ), clip, and sense the new configuration.
pub fn step(body: &Body<'_>, theta: &Angles, x: &Config, desired: &Desired, k: f64) -> (Angles, Config) {
    let e_theta = body
        .net
        .input_gradient(&body.net.forward(theta), &desired.output_error(x));
    let next = body.trunk.clip(&(theta + e_theta * k));
    (next, body.sense(&next))
}

/// The iterations after which the logarithmic strobe draws the arm:
/// 1, 2, 4, …, 256.
pub fn is_strobe_iteration(iteration: u32) -> bool {
    iteration.is_power_of_two() && iteration <= 256
}

/// How a reach ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Outcome {
    /// Iterations taken (the bound, when it did not converge).
    pub iterations: u32,
    /// Whether every targeted point came within the tolerance.
    pub converged: bool,
    /// Distance of the tip `a` from the arrow's head at the end.
    pub head_error: f64,
    /// Distance of `b` from the arrow's tail at the end.
    pub tail_error: f64,
    /// The largest distance of any targeted point at the end.
    pub worst_error: f64,
    /// Final joint angles, degrees.
    pub final_deg: [f64; JOINTS],
}

/// Errors kept for the error chart: plenty for a 256-iteration strobe.
pub const ERROR_HISTORY: usize = 4096;

/// A reach in progress: the arm, the target it is after, and what the
/// strobe and the error chart show since the target last changed.
#[derive(Clone, Debug, PartialEq)]
pub struct Reacher {
    /// The demonstration (its target changes as the user moves the arrow).
    pub settings: ReachSettings,
    /// Current joint angles.
    pub theta: Angles,
    /// Current configuration.
    pub x: Config,
    /// Iterations since the target last changed.
    pub iterations: u32,
    /// The configuration after iterations 1, 2, 4, …, 256.
    pub strobe: Vec<Config>,
    /// The largest targeted-point distance after each iteration.
    pub errors: Vec<f64>,
    desired: Desired,
}

impl Reacher {
    /// A reach from the settings' start.
    pub fn new(body: &Body<'_>, settings: ReachSettings) -> Self {
        let theta = settings.start(body.trunk);
        Self {
            desired: settings.desired(body.trunk),
            x: body.sense(&theta),
            theta,
            settings,
            iterations: 0,
            strobe: Vec::new(),
            errors: Vec::new(),
        }
    }

    /// The largest distance of a targeted point from where it should be.
    pub fn worst_error(&self) -> f64 {
        self.desired.worst_distance(&self.x)
    }

    /// Close enough, or out of iterations: nothing more to do until the
    /// target changes.
    pub fn done(&self) -> bool {
        self.iterations >= self.settings.max_iterations || self.worst_error() <= self.settings.tolerance
    }

    /// One iteration of steps 1-3.
    pub fn step(&mut self, body: &Body<'_>) {
        (self.theta, self.x) = step(body, &self.theta, &self.x, &self.desired, self.settings.k);
        self.iterations += 1;
        if is_strobe_iteration(self.iterations) {
            self.strobe.push(self.x);
        }
        if self.errors.len() < ERROR_HISTORY {
            self.errors.push(self.worst_error());
        }
    }

    /// Step until close enough or the bound.
    pub fn run_to_end(&mut self, body: &Body<'_>) {
        while !self.done() {
            self.step(body);
        }
    }

    /// A new target (or error mode): the strobe and the count start again
    /// from where the arm is now.
    pub fn retarget(&mut self, body: &Body<'_>, target: Target, errors: Errors) {
        self.settings.target = target;
        self.settings.errors = errors;
        self.desired = self.settings.desired(body.trunk);
        self.iterations = 0;
        self.strobe.clear();
        self.errors.clear();
    }

    /// The result so far.
    pub fn outcome(&self, trunk: &Robot) -> Outcome {
        let worst_error = self.worst_error();
        let (head, tail) = self.settings.arrow(trunk);
        let dist = |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).hypot(p.1 - q.1);
        Outcome {
            iterations: self.iterations,
            converged: worst_error <= self.settings.tolerance,
            head_error: dist(Robot::point(&self.x, 0), head),
            tail_error: dist(Robot::point(&self.x, 1), tail),
            worst_error,
            final_deg: std::array::from_fn(|i| self.theta[i].to_degrees()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrow_errors_touch_only_a_and_b() {
        let settings = ReachSettings::default();
        let trunk = Robot::unit_trunk();
        let desired = settings.desired(&trunk);
        let x = Config::from_fn(|i, _| i as f64);
        let e = desired.output_error(&x);
        // e(a_x) = h_x - a_x = -0.2 - 0, e(b_y) = t_y - b_y = 0.3 - 3.
        assert!((e[0] + 0.2).abs() < 1e-15 && (e[1] - (0.4 - 1.0)).abs() < 1e-15);
        assert!((e[2] - (-0.2 - 2.0)).abs() < 1e-15 && (e[3] - (0.3 - 3.0)).abs() < 1e-15);
        assert!(e.iter().skip(4).all(|v| *v == 0.0));
    }

    #[test]
    fn a_pose_target_puts_errors_on_every_point_and_its_arrow_on_a_and_b() {
        let trunk = Robot::unit_trunk();
        let settings = ReachSettings {
            target: Target::Pose {
                angles_deg: [90.0; JOINTS],
            },
            errors: Errors::AllJoints,
            ..ReachSettings::default()
        };
        let desired = settings.desired(&trunk);
        assert!(desired.points.iter().all(Option::is_some));
        let (head, tail) = settings.arrow(&trunk);
        assert!((head.0 - 0.0).abs() < 1e-12 && (head.1 - 1.0).abs() < 1e-12);
        assert!(tail.0.abs() < 1e-12 && tail.1.abs() < 1e-12);
        let arrow_only = ReachSettings {
            errors: Errors::Arrow,
            ..settings
        };
        assert_eq!(
            arrow_only.desired(&trunk).points.iter().filter(|p| p.is_some()).count(),
            2
        );
    }

    #[test]
    fn the_strobe_fires_at_powers_of_two_up_to_256() {
        let fired: Vec<u32> = (1..1000).filter(|i| is_strobe_iteration(*i)).collect();
        assert_eq!(fired, [1, 2, 4, 8, 16, 32, 64, 128, 256]);
    }
}
