//! A pose for a target arrow, solved with the arm's exact kinematics: the
//! reaching of Figure 2 with the true Jacobian in place of the network's
//! error channel, from several starts, so that errors on every joint have a
//! pose to aim at whatever arrow the user drew.

use crate::sim::model::body::robot::{Angles, COORDS, Config, JOINTS, Robot};
use crate::sim::model::reaching::{ReachSettings, Target};

/// Iterations per start.
const ITERATIONS: usize = 4000;

/// Joint angles in degrees that put `a` on `head` and `b` on `tail` within
/// `tolerance`, if a descent from the settings' start or a few spread-out
/// starts finds them.
pub fn pose_for_arrow(
    trunk: &Robot,
    settings: &ReachSettings,
    head: (f64, f64),
    tail: (f64, f64),
) -> Option<[f64; JOINTS]> {
    let starts = [
        settings.start(trunk),
        spread(trunk, 0.3),
        spread(trunk, 0.5),
        spread(trunk, 0.7),
    ];
    starts
        .into_iter()
        .find_map(|start| descend(trunk, start, (head, tail), settings.tolerance))
        .map(|theta| std::array::from_fn(|j| theta[j].to_degrees()))
}

/// Every joint at fraction `f` of its range.
fn spread(trunk: &Robot, f: f64) -> Angles {
    Angles::repeat(trunk.min_angle() + f * (trunk.max_angle() - trunk.min_angle()))
}

/// Gradient descent on the distance of `a` and `b` from the arrow.
fn descend(trunk: &Robot, mut theta: Angles, (head, tail): ((f64, f64), (f64, f64)), tolerance: f64) -> Option<Angles> {
    for _ in 0..ITERATIONS {
        let x = trunk.forward(&theta);
        let mut error = Config::zeros();
        error[0] = head.0 - x[0];
        error[1] = head.1 - x[1];
        error[2] = tail.0 - x[2];
        error[3] = tail.1 - x[3];
        let worst = error[0].hypot(error[1]).max(error[2].hypot(error[3]));
        if worst <= tolerance / 2.0 {
            return Some(theta);
        }
        theta = trunk.clip(&(theta + trunk.jacobian(&theta).tr_mul(&error)));
    }
    debug_assert_eq!(COORDS, 12);
    None
}

/// The settings' target as a pose, when it is an arrow a pose reaches.
pub fn as_pose(trunk: &Robot, settings: &ReachSettings) -> Option<Target> {
    match &settings.target {
        Target::Pose { .. } => Some(settings.target.clone()),
        Target::Arrow { head, tail } => {
            pose_for_arrow(trunk, settings, *head, *tail).map(|angles_deg| Target::Pose { angles_deg })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::preset::Preset;

    #[test]
    fn the_paper_arrow_has_a_pose_and_an_unreachable_one_has_none() {
        let preset = Preset::builtin("paper").unwrap();
        let Target::Arrow { head, tail } = preset.reach.target else {
            panic!("the paper preset aims at an arrow");
        };
        let deg = pose_for_arrow(&preset.robot, &preset.reach, head, tail).expect("a pose reaches it");
        let x = preset
            .robot
            .forward(&Angles::from_iterator(deg.iter().map(|d| d.to_radians())));
        assert!((x[0] - head.0).hypot(x[1] - head.1) <= preset.reach.tolerance);
        assert!((x[2] - tail.0).hypot(x[3] - tail.1) <= preset.reach.tolerance);
        assert_eq!(
            pose_for_arrow(&preset.robot, &preset.reach, (5.0, 5.0), (5.0, 4.9)),
            None
        );
    }
}
