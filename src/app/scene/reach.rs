//! Reaching through the network (Figures 2 and 3), opened over the ALVIS
//! run: the target arrow the arrow keys and the mouse move, errors on the
//! arrow or on every joint of a pose, the logarithmic strobe.

use super::{Advanced, Effect, Scene};
use crate::app::protocol::{Command, Notice};
use crate::app::view::SceneKind;
use crate::app::view::{ReachView, SceneView, View};
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::model::reaching::inverse;
use crate::sim::model::reaching::{Errors, ReachSettings, Reacher, Target};
use crate::sim::model::run::body;

/// How far one key press moves an end of the target arrow.
pub const ARROW_STEP: f64 = 0.02;

/// A reach in progress, with what it needs to step.
pub struct ReachScene {
    preset: Preset,
    net: FkNet,
    pub(crate) reacher: Reacher,
    strobe: bool,
}

impl ReachScene {
    /// A reach of `preset`'s demonstration through `net`, from its start.
    pub fn new(preset: &Preset, net: &FkNet) -> Self {
        let reacher = Reacher::new(&body(preset, net), preset.reach.clone());
        Self {
            preset: preset.clone(),
            net: net.clone(),
            reacher,
            strobe: true,
        }
    }

    /// Retarget to `target` with `errors`, the strobe and count restarting.
    fn retarget(&mut self, target: Target, errors: Errors) {
        self.reacher.retarget(&body(&self.preset, &self.net), target, errors);
    }

    /// Move one end of the arrow to `to(end)`; the target becomes an arrow.
    fn shift_arrow(&mut self, tail: bool, to: impl Fn((f64, f64)) -> (f64, f64)) -> Effect {
        let (mut head, mut tail_point) = self.reacher.settings.arrow(&self.preset.robot);
        let end = if tail { &mut tail_point } else { &mut head };
        *end = to(*end);
        let was = self.reacher.settings.errors;
        self.retarget(Target::Arrow { head, tail: tail_point }, Errors::Arrow);
        if was == Errors::AllJoints {
            Effect::notice(Notice::ArrowHasNoPose)
        } else {
            Effect::quiet()
        }
    }

    /// The other error mode, from the preset's start: on an arrow, errors
    /// on every joint aim at a pose that puts `a` and `b` on it.
    fn toggle_errors(&mut self) -> Notice {
        let settings = &self.reacher.settings;
        let errors = match settings.errors {
            Errors::Arrow => Errors::AllJoints,
            Errors::AllJoints => Errors::Arrow,
        };
        let target = if errors == Errors::AllJoints {
            match inverse::as_pose(&self.preset.robot, settings) {
                Some(pose) => pose,
                None => return Notice::NoPoseForArrow,
            }
        } else {
            settings.target.clone()
        };
        let settings = ReachSettings {
            target,
            errors,
            ..settings.clone()
        };
        self.reacher = Reacher::new(&body(&self.preset, &self.net), settings);
        Notice::Errors(errors)
    }

    /// The view of the reach now.
    pub fn reach_view(&self) -> ReachView {
        let trunk = &self.preset.robot;
        let reacher = &self.reacher;
        let (head, tail) = reacher.settings.arrow(trunk);
        let outcome = reacher.outcome(trunk);
        ReachView {
            head,
            tail,
            pose: reacher.settings.pose(trunk),
            errors: reacher.settings.errors,
            arm: trunk.forward(&reacher.theta),
            strobe: if self.strobe {
                reacher.strobe.clone()
            } else {
                Vec::new()
            },
            iterations: reacher.iterations,
            max_iterations: reacher.settings.max_iterations,
            head_error: outcome.head_error,
            tail_error: outcome.tail_error,
            worst_error: outcome.worst_error,
            converged: outcome.converged,
            tolerance: reacher.settings.tolerance,
            k: reacher.settings.k,
            error_history: reacher.errors.clone(),
        }
    }

    /// Reach until close enough or the bound (headless).
    pub fn run_to_end(&mut self) {
        self.reacher.run_to_end(&body(&self.preset, &self.net));
    }

    /// The paused screen's view of the reach (headless rendering).
    pub fn still(&self) -> View {
        View::still(&self.preset, self.view())
    }
}

impl Scene for ReachScene {
    fn preset(&self) -> &Preset {
        &self.preset
    }

    fn handle(&mut self, command: &Command) -> Option<Effect> {
        Some(match command {
            Command::StepBack => Effect::notice(Notice::NotWhileReaching),
            Command::Reset => {
                self.reacher = Reacher::new(&body(&self.preset, &self.net), self.preset.reach.clone());
                Effect::notice(Notice::ReachRestarted)
            }
            Command::ToggleMode => Effect {
                close: true,
                ..Effect::notice(Notice::Scene(SceneKind::Alvis))
            },
            Command::MoveArrow { tail, dx, dy } => {
                let step = (f64::from(*dx) * ARROW_STEP, f64::from(*dy) * ARROW_STEP);
                self.shift_arrow(*tail, |p| (p.0 + step.0, p.1 + step.1))
            }
            Command::PlaceArrow { tail, at } if at.0.is_finite() && at.1.is_finite() => {
                let at = *at;
                self.shift_arrow(*tail, |_| at)
            }
            Command::PlaceArrow { .. } => Effect::quiet(),
            Command::ToggleErrors => Effect::notice(self.toggle_errors()),
            Command::ToggleStrobe => {
                self.strobe = !self.strobe;
                Effect::quiet()
            }
            _ => return None,
        })
    }

    fn advance(&mut self, n: u32, _to_goal: bool) -> Advanced {
        let body = body(&self.preset, &self.net);
        let mut done = 0;
        while done < n && !self.reacher.done() {
            self.reacher.step(&body);
            done += 1;
        }
        Advanced {
            done,
            ended: self.reacher.done(),
            fault: None,
        }
    }

    fn view(&self) -> SceneView {
        SceneView::Reach(Box::new(self.reach_view()))
    }
}
