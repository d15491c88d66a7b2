//! What matters in each pane that shows the plane, as a box: the keypad,
//! the arm and the newest tips of its trail in the arm pane; the keypad and the ghost
//! arms in the unit panes; the arm, the arrow, the strobe and the pose when
//! reaching. Never more than all the arm can reach (a unit's weights can
//! wander before they are learned), and never smaller than a fraction of
//! the arm's length, so a folded arm is not blown up to fill the pane.

use super::framing::Pane;
use super::view::{AlvisView, ReachView, SceneView, View};
use super::viewport::Bounds;
use crate::sim::model::agent::forces::Forces;
use crate::sim::model::body::robot::{Config, Kind, POINTS, Robot};
use crate::sim::model::goals::keypad::Keypad;

/// The smallest box side, as a share of the arm's length.
const LEAST: f64 = 0.3;

/// The newest tips of the trail the arm pane keeps in view: the last few
/// moves, which a person stepping follows. The older ones, far apart at
/// the default pace (where one view spans 33 iterations), are drawn where
/// they fall inside and would otherwise hold the box wide.
const FRAMED_TRAIL: usize = 4;

/// The box of what matters in `pane` of `view`.
pub fn target(view: &View, pane: Pane) -> Bounds {
    let keypad = || keypad(&view.goals);
    let found = match (&view.scene, pane) {
        (SceneView::Alvis(a), Pane::Arm | Pane::Partner) => union([
            Some(keypad()),
            around_arm(&a.arm),
            Bounds::around(a.trail.iter().rev().take(FRAMED_TRAIL).copied()),
        ]),
        (SceneView::Alvis(a), Pane::DoBe) => union([Some(keypad()), around_arm(&a.do_be.ghost)]),
        (SceneView::Alvis(a), Pane::DontBe) => {
            union(std::iter::once(Some(keypad())).chain(a.dont_bes.iter().map(|u| around_arm(&u.ghost))))
        }
        (SceneView::Reach(r), _) => reach(r),
    };
    let reach = view.trunk.total_length();
    let limit = reachable(&view.trunk);
    found.unwrap_or(limit).within(&limit).at_least(LEAST * reach)
}

/// The joint points of `arm` that can move: all but the one held at the
/// fixed `anchor`, which no force can move.
pub fn free_points(arm: &Config, anchor: (f64, f64)) -> impl Iterator<Item = usize> + '_ {
    (0..POINTS).filter(move |&i| {
        let p = Robot::point(arm, i);
        (p.0 - anchor.0).hypot(p.1 - anchor.1) > 1e-9
    })
}

/// The longest force on a free joint point of `arm`.
pub fn longest_force(forces: &Forces, arm: &Config, anchor: (f64, f64)) -> f64 {
    free_points(arm, anchor)
        .flat_map(|i| [Robot::point(&forces.pull, i), Robot::point(&forces.push, i)])
        .map(|v| v.0.hypot(v.1))
        .filter(|l| l.is_finite())
        .fold(0.0, f64::max)
}

/// The longest arrow of `alvis` (its arm fixed at `anchor`), none under
/// the random policy.
pub fn arrows(alvis: &AlvisView, anchor: (f64, f64)) -> f64 {
    alvis
        .forces
        .as_ref()
        .map_or(0.0, |f| longest_force(f, &alvis.arm, anchor))
}

fn union(boxes: impl IntoIterator<Item = Option<Bounds>>) -> Option<Bounds> {
    boxes.into_iter().flatten().reduce(|a, b| a.union(&b))
}

fn around_arm(x: &Config) -> Option<Bounds> {
    Bounds::around((0..POINTS).map(|i| Robot::point(x, i)))
}

/// Every key, edge to edge.
pub fn keypad(goals: &Keypad) -> Bounds {
    let corners = goals.regions().flat_map(|r| {
        [
            (r.center.0 - r.half, r.center.1 - r.half),
            (r.center.0 + r.half, r.center.1 + r.half),
        ]
    });
    Bounds::around(corners).unwrap_or(Bounds {
        x: [0.0, 0.0],
        y: [0.0, 0.0],
    })
}

fn reach(r: &ReachView) -> Option<Bounds> {
    let ends = Bounds::around([r.head, r.tail]);
    let poses = std::iter::once(&r.arm).chain(&r.strobe).chain(&r.pose);
    union(std::iter::once(ends).chain(poses.map(around_arm)))
}

/// All the arm can reach. The trunk's first limb leaves its anchor upwards
/// (its angle against the base line is within the joint limits), which
/// bounds how low the rest can hang; the pincer's hands reach round their
/// palm in every direction.
pub fn reachable(trunk: &Robot) -> Bounds {
    let reach = trunk.total_length();
    let (ax, ay) = trunk.anchor;
    let low = match trunk.kind {
        Kind::Trunk => {
            let first = trunk.segment_lengths[0];
            ay + first * trunk.min_angle().sin().min(trunk.max_angle().sin()) - (reach - first)
        }
        Kind::Pincer => ay - reach,
    };
    Bounds {
        x: [ax - reach, ax + reach],
        y: [low, ay + reach],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::framing::Framing;
    use crate::sim::model::preset::Preset;
    use crate::sim::model::run::Run;

    fn view() -> View {
        let preset = Preset::builtin("paper").unwrap();
        let net = preset.builtin_network().unwrap();
        AlvisView::still(&Run::new(preset, net), vec![(0.05, 0.4)])
    }

    #[test]
    fn the_arm_pane_holds_the_keypad_the_arm_and_the_trail() {
        let view = view();
        let b = target(&view, Pane::Arm);
        let alvis = view.alvis().unwrap();
        assert!(b.contains(&keypad(&view.goals)));
        assert!(b.contains(&around_arm(&alvis.arm).unwrap()));
        assert!(b.contains(&Bounds::around([(0.05, 0.4)]).unwrap()));
        // Much smaller than all the arm can reach, which the old pane showed.
        assert!(b.area() < 0.25 * reachable(&view.trunk).area(), "{b:?}");
    }

    #[test]
    fn the_whole_reach_is_reachable() {
        let preset = Preset::builtin("paper").unwrap();
        let limit = reachable(&preset.robot);
        let mut rng = crate::sim::model::rng::SimRng::seed_from(5);
        for _ in 0..5000 {
            let theta = crate::sim::model::net::fk_train::random_angles(&preset.robot, &mut rng);
            let arm = preset.robot.forward(&theta);
            assert!(limit.contains(&around_arm(&arm).unwrap()), "{arm:?} off the limit");
        }
    }

    #[test]
    fn a_framed_pane_keeps_the_arm_in_view_as_it_moves() {
        let preset = Preset::builtin("paper").unwrap();
        let mut rng = crate::sim::model::rng::SimRng::seed_from(9);
        let mut framing = Framing::default();
        let view = view();
        for _ in 0..500 {
            let theta = crate::sim::model::net::fk_train::random_angles(&preset.robot, &mut rng);
            let arm = around_arm(&preset.robot.forward(&theta)).unwrap();
            let wanted = arm.union(&keypad(&view.goals));
            framing.follow(&wanted);
            assert!(framing.bounds(&wanted).contains(&wanted));
        }
    }
}
