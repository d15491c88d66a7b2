//! What the worker runs: a stack of scenes, the ALVIS run at the bottom and
//! demonstrations opened over it (reaching). The top scene is on screen;
//! a command it does not take is offered to the one below. Each scene has
//! its own commands, stepping and view, and adding one touches no other.

pub mod alvis;
pub mod files;
pub mod reach;
pub mod record;

use super::protocol::{Command, Notice};
use super::view::SceneView;
use crate::sim::model::preset::Preset;

/// One thing the worker can run and show.
pub trait Scene: Send {
    /// The preset whose robot and goals the screen draws.
    fn preset(&self) -> &Preset;

    /// Carry out `command`; `None` when it is not this scene's, so the scene
    /// below may take it.
    fn handle(&mut self, command: &Command) -> Option<Effect>;

    /// Up to `n` iterations; with `to_goal`, stop after the one that
    /// achieves the current goal (a goal given up at the cap goes on).
    fn advance(&mut self, n: u32, to_goal: bool) -> Advanced;

    /// What the screen shows of the scene now.
    fn view(&self) -> SceneView;
}

/// What a command did besides changing the scene's own state.
#[derive(Default)]
pub struct Effect {
    /// What to tell the user.
    pub notice: Option<Notice>,
    /// Stop advancing, so that the user can look (after a load, a step
    /// back).
    pub pause: bool,
    /// A scene to open over this one.
    pub open: Option<Box<dyn Scene>>,
    /// Close this scene, back to the one below.
    pub close: bool,
}

impl Effect {
    /// Done, with nothing to say.
    pub fn quiet() -> Self {
        Self::default()
    }

    /// Done, with a notice.
    pub fn notice(notice: Notice) -> Self {
        Self {
            notice: Some(notice),
            ..Self::default()
        }
    }

    /// Also pause.
    #[must_use]
    pub fn paused(self) -> Self {
        Self { pause: true, ..self }
    }
}

/// How far [`Scene::advance`] went.
#[derive(Clone, Debug, PartialEq)]
pub struct Advanced {
    /// Iterations done.
    pub done: u32,
    /// Whether the current goal was achieved (for reaching: the reach
    /// converged).
    pub ended: bool,
    /// Why the scene stopped short, if its state went bad.
    pub fault: Option<Notice>,
}
