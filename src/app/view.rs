//! The immutable per-frame copy of what the screen shows, made by a scene
//! (in the worker, or in the headless renderer) and sent to the UI whole:
//! the parts every screen shows, and the scene's own.

use super::events::{Ending, Iteration};
use super::live_view::{ParamView, TimelineView};
use super::pace::Speed;
use super::tally::{KeyTimes, Tally};
use crate::sim::model::agent::alvis::Variant;
use crate::sim::model::agent::forces::Forces;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::agent::recording::Recording;
use crate::sim::model::agent::units::{SphericalUnit, radius_for};
use crate::sim::model::body::robot::{Config, Robot};
use crate::sim::model::goals::depth::depth;
use crate::sim::model::goals::keypad::Keypad;
use crate::sim::model::preset::Preset;
use crate::sim::model::reaching::Errors;
use crate::sim::model::run::{GoalRecord, Run, body};

/// Whether the simulation is advancing by itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Stepping at the chosen speed.
    Running,
    /// Waiting for commands.
    Paused,
    /// Running until the current goal is achieved, then pausing.
    ToGoal,
}

/// Which scene is on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneKind {
    /// The ALVIS run (or the random baseline).
    Alvis,
    /// Reaching through the network (Figures 2 and 3).
    Reach,
}

/// How many recent goal times the time-per-goal pane keeps.
pub const RECENT_GOALS: usize = 400;

/// Everything the screen draws.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    /// Preset name.
    pub preset: String,
    /// The robot, for the workspace bounds.
    pub trunk: Robot,
    /// The goals and their regions.
    pub goals: Keypad,
    /// Running, paused or running to the goal.
    pub mode: Mode,
    /// Chosen speed.
    pub speed: Speed,
    /// Measured iterations per second over the last moments.
    pub rate: f64,
    /// What the scene on screen shows.
    pub scene: SceneView,
}

/// The scene's own part of the view.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneView {
    /// The ALVIS run.
    Alvis(Box<AlvisView>),
    /// Reaching (Figures 2 and 3).
    Reach(Box<ReachView>),
}

impl View {
    /// The view of a scene of `preset` at the given pace.
    pub fn new(preset: &Preset, (mode, speed, rate): (Mode, Speed, f64), scene: SceneView) -> Self {
        Self {
            preset: preset.name.clone(),
            trunk: preset.robot.clone(),
            goals: preset.goals.clone(),
            mode,
            speed,
            rate,
            scene,
        }
    }

    /// A paused view outside the explorer (headless rendering and tests).
    pub fn still(preset: &Preset, scene: SceneView) -> Self {
        Self::new(preset, (Mode::Paused, super::pace::DEFAULT_SPEED, 0.0), scene)
    }

    /// Which scene this is.
    pub fn kind(&self) -> SceneKind {
        match self.scene {
            SceneView::Alvis(_) => SceneKind::Alvis,
            SceneView::Reach(_) => SceneKind::Reach,
        }
    }

    /// The ALVIS run's part, when it is on screen.
    pub fn alvis(&self) -> Option<&AlvisView> {
        match &self.scene {
            SceneView::Alvis(alvis) => Some(alvis),
            SceneView::Reach(_) => None,
        }
    }

    /// Reaching's part, when it is on screen.
    pub fn reach(&self) -> Option<&ReachView> {
        match &self.scene {
            SceneView::Reach(reach) => Some(reach),
            SceneView::Alvis(_) => None,
        }
    }

    /// A goal's label.
    pub fn label(&self, goal: usize) -> &str {
        &self.goals.labels[goal]
    }
}

/// One do-be or don't-be unit as drawn: the configuration its output weights
/// encode (a ghost arm), its strength, radius and current activation.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitView {
    /// The unit's output weights w_ix, read as six joint points.
    pub ghost: Config,
    /// Strength s.
    pub strength: f64,
    /// Radius r.
    pub radius: f64,
    /// Activation d at the current position.
    pub activation: f64,
}

impl UnitView {
    fn of(unit: &SphericalUnit, x: &Config) -> Self {
        Self {
            ghost: unit.w_out,
            strength: unit.strength,
            radius: unit.radius,
            activation: unit.activation(x),
        }
    }

    /// The current goal's attractor: its do-be, or in the goals-as-inputs
    /// variant the goal network's desired configuration, drawn as a do-be
    /// whose weights are that configuration.
    fn attractor(run: &Run) -> Self {
        if run.goal_inputs.is_none() {
            return Self::of(&run.alvis.do_be[run.goal as usize], &run.arm.x);
        }
        let (desired, strength) = run.attractor();
        let unit = SphericalUnit {
            w_in: desired,
            w_out: desired,
            strength,
            radius: radius_for(run.preset.alvis.k_s, strength),
        };
        Self::of(&unit, &run.arm.x)
    }
}

/// The ALVIS run as the arm, do-be, don't-be and time-per-goal panes draw it.
#[derive(Clone, Debug, PartialEq)]
pub struct AlvisView {
    /// Controller.
    pub policy: Policy,
    /// Figure 4 reading.
    pub variant: Variant,
    /// Current goal index.
    pub goal: usize,
    /// The real arm.
    pub arm: Config,
    /// Recent tip positions, oldest first.
    pub trail: Vec<(f64, f64)>,
    /// The current goal's do-be (the goal network's output when goals are
    /// inputs).
    pub do_be: UnitView,
    /// True when goals are inputs to the goal network.
    pub goal_network: bool,
    /// The current goal's don't-bes.
    pub dont_bes: Vec<UnitView>,
    /// Index of the winning don't-be (step 2).
    pub winner: usize,
    /// Iterations on the current goal.
    pub iterations_this_goal: u64,
    /// Iterations since the run began.
    pub total_iterations: u64,
    /// Goals achieved.
    pub achieved: u64,
    /// Goals abandoned at the cap.
    pub capped: u64,
    /// Mean iterations per ended goal.
    pub mean_time: Option<f64>,
    /// The most recent goal times, oldest first.
    pub recent_times: Vec<u64>,
    /// The goal number of the first of them (1 for the run's first goal).
    pub recent_first: u64,
    /// The first goals' times (see [`super::tally::FIRST_GOALS`]).
    pub first_times: Vec<u64>,
    /// The preset's random-baseline level.
    pub random_baseline: f64,
    /// How many iterations `←` can still go back.
    pub back_available: u64,
    /// Where the iteration shown is in the whole run.
    pub timeline: TimelineView,
    /// The live parameters, now and in the preset.
    pub params: Vec<ParamView>,
    /// What moves the arm next (none under the random policy).
    pub forces: Option<Forces>,
    /// The whole run's time per goal: (last goal of a bin, its mean).
    pub curve: Vec<(u64, f64)>,
    /// Goals per bin of `curve`.
    pub bin_width: u64,
    /// Each goal's first and later times.
    pub keys: Vec<KeyTimes>,
    /// Under a remedy for the edge of the target (a recording rule other
    /// than step 5.1 as printed): the rule, and how far inside the key the
    /// do-be's recorded tip lies (see [`crate::sim::model::goals::depth`]).
    pub recorded_depth: Option<(Recording, f64)>,
    /// The story of the iteration that led to the state shown, when told.
    pub last: Option<Iteration>,
    /// The newest goal to end.
    pub ending: Option<Ending>,
    /// The success frame: the goal just achieved is shown (its key, its
    /// do-be holding the pose, its don't-bes), not the next one.
    pub success: bool,
}

/// The recording rule and the depth of goal `t`'s recorded tip, when the
/// rule is a remedy.
fn recorded_depth(run: &Run, t: usize) -> Option<(Recording, f64)> {
    let rule = run.preset.alvis.recording;
    (!rule.is_replace()).then(|| (rule, depth(&run.preset.goals, t, &run.alvis.do_be[t].w_out)))
}

impl AlvisView {
    /// The view of `run`, with its tip trail, its goal totals and how far
    /// back stepping can go.
    pub fn of(run: &Run, trail: Vec<(f64, f64)>, tally: &Tally, back_available: u64) -> Self {
        let t = run.goal as usize;
        let x = &run.arm.x;
        let mut view = Self {
            policy: run.policy,
            variant: run.preset.alvis.variant,
            goal: t,
            arm: run.preset.robot.forward(&run.arm.theta),
            trail,
            do_be: UnitView::attractor(run),
            goal_network: run.goal_inputs.is_some(),
            dont_bes: run.alvis.dont_bes(t).iter().map(|u| UnitView::of(u, x)).collect(),
            winner: run.winner(),
            iterations_this_goal: run.iterations_this_goal,
            total_iterations: run.total_iterations,
            achieved: tally.achieved,
            capped: tally.capped,
            mean_time: tally.mean(),
            recent_first: 1,
            recent_times: Vec::new(),
            first_times: tally.first().to_vec(),
            random_baseline: run.preset.random_baseline,
            back_available,
            timeline: TimelineView::default(),
            params: ParamView::rows(&run.preset, &run.preset, &run.preset),
            curve: tally.curve(),
            bin_width: tally.bin_width(),
            keys: tally.keys(run.preset.goals.len()),
            recorded_depth: recorded_depth(run, t),
            forces: (run.policy == Policy::Alvis).then(|| run.forces()),
            last: None,
            ending: None,
            success: false,
        };
        view.recent_upto(&run.history, None);
        view
    }

    /// Show the goal `record` just achieved instead of the next one: the arm
    /// still stands where it succeeded, and goal t's do-be now holds that
    /// pose (step 5.1). With goals as inputs there is no do-be to show, and
    /// the next goal stays on screen.
    pub fn show_success(&mut self, run: &Run, record: GoalRecord) {
        if run.goal_inputs.is_some() {
            return;
        }
        let (t, x) = (record.goal as usize, &run.arm.x);
        self.goal = t;
        self.success = true;
        self.do_be = UnitView::of(&run.alvis.do_be[t], x);
        self.dont_bes = run.alvis.dont_bes(t).iter().map(|u| UnitView::of(u, x)).collect();
        self.winner = run.alvis.winner(t, x);
        self.iterations_this_goal = record.iterations;
        self.recorded_depth = recorded_depth(run, t);
        let body = body(&run.preset, &run.net);
        self.forces =
            (run.policy == Policy::Alvis).then(|| Forces::of(&run.alvis, &run.preset.alvis, &body, &run.arm, t));
    }

    /// A paused run outside the explorer, with the given tip trail.
    pub fn still(run: &Run, trail: Vec<(f64, f64)>) -> View {
        let alvis = Self::of(run, trail, &Tally::of_run(run), 0);
        View::still(&run.preset, SceneView::Alvis(Box::new(alvis)))
    }
}

impl AlvisView {
    /// The recent window: the last [`RECENT_GOALS`] times per goal, oldest
    /// first, of the goals up to goal `upto` (all ended ones without it);
    /// interrupted goals have none and no number.
    pub fn recent_upto(&mut self, history: &[GoalRecord], upto: Option<u64>) {
        let ended = || history.iter().filter(|g| !g.interrupted);
        let count = ended().count();
        let end = upto.map_or(count, |n| count.min(n as usize));
        let start = end.saturating_sub(RECENT_GOALS);
        // Only the window is copied, not every goal's time (a view a frame).
        self.recent_times = ended().skip(start).take(end - start).map(|g| g.iterations).collect();
        self.recent_first = start as u64 + 1;
    }
}

/// The reaching screen (Figures 2 and 3).
#[derive(Clone, Debug, PartialEq)]
pub struct ReachView {
    /// The arrow's head h, for the tip `a`.
    pub head: (f64, f64),
    /// The arrow's tail t, for `b`.
    pub tail: (f64, f64),
    /// The target pose, when the target is one.
    pub pose: Option<Config>,
    /// Which outputs carry errors.
    pub errors: Errors,
    /// The arm now.
    pub arm: Config,
    /// The strobe: the arm after iterations 1, 2, 4, …, 256 (empty when off).
    pub strobe: Vec<Config>,
    /// Iterations since the target changed.
    pub iterations: u32,
    /// The bound on them.
    pub max_iterations: u32,
    /// Distance of `a` from h.
    pub head_error: f64,
    /// Distance of `b` from t.
    pub tail_error: f64,
    /// The largest distance of a targeted point.
    pub worst_error: f64,
    /// Within the tolerance.
    pub converged: bool,
    /// The tolerance.
    pub tolerance: f64,
    /// The scaling constant k.
    pub k: f64,
    /// The largest targeted-point distance after each iteration.
    pub error_history: Vec<f64>,
}

impl ReachView {
    /// In a few words: close enough, stuck at the bound, or still reaching.
    pub fn state(&self) -> &'static str {
        if self.converged {
            "close enough"
        } else if self.iterations >= self.max_iterations {
            "stuck at the bound"
        } else {
            "reaching"
        }
    }
}
