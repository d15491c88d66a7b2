//! What the explorer's two threads say to each other: [`Command`]s from the
//! UI to the simulation worker, [`Update`]s back. Neither side imports the
//! other to speak; both import this. The worker reports in typed
//! [`Notice`]s and the UI words them, so no prose is built beside the
//! simulation.

use std::path::PathBuf;

use super::events::Ending;
use super::timeline::Seek;
use super::view::{SceneKind, View};
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::reaching::Errors;

/// What the UI asks of the worker.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Pause if running, run if paused.
    TogglePause,
    /// One iteration forward (pauses first).
    Step,
    /// One iteration back (pauses first).
    StepBack,
    /// Run until the current goal is achieved, then pause.
    RunToGoal,
    /// Up the speed ladder.
    Faster,
    /// Down the speed ladder.
    Slower,
    /// Save a snapshot into the snapshot directory.
    Save,
    /// Load the newest snapshot in the directory, or the given file.
    Load(Option<PathBuf>),
    /// List the snapshot directory, newest first, for the load prompt.
    ListSnapshots,
    /// Start the run again from its preset and seed.
    Reset,
    /// Switch between ALVIS and the random baseline.
    TogglePolicy,
    /// Pose goal `t` now (step 1 with the choice made by the user).
    PoseGoal(u32),
    /// Open reaching (Figures 2 and 3) over the ALVIS run, or close it.
    ToggleMode,
    /// Reaching: move one end of the target arrow by steps of
    /// the reaching scene's `ARROW_STEP`.
    MoveArrow {
        /// The head (`a`'s target), the tail (`b`'s) or the whole arrow.
        end: ArrowEnd,
        /// Steps right (negative: left).
        dx: i8,
        /// Steps up (negative: down).
        dy: i8,
    },
    /// Reaching: put one end of the target arrow at a point (a mouse press
    /// or drag).
    PlaceArrow {
        /// The tail rather than the head.
        tail: bool,
        /// Where.
        at: (f64, f64),
    },
    /// Reaching: errors on the arrow only, or on every joint of the pose.
    ToggleErrors,
    /// Reaching: show or hide the logarithmic strobe.
    ToggleStrobe,
    /// Show another iteration of the run (the whole-run timeline).
    Seek(Seek),
    /// Change a live parameter, as `--set` takes it (`alvis.k_r=2`).
    SetParam(String),
    /// Every live parameter back to the preset's value.
    RestoreParams,
    /// Side by side: end the time per goal's recent window at this goal,
    /// the last both runs have ended, so that the faster run's goal n is
    /// drawn against the slower's goal n however far ahead it is.
    ChartUpTo(u64),
    /// Stop the thread.
    Quit,
}

/// Which end of the target arrow a key moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrowEnd {
    /// The head h, the tip's target.
    Head,
    /// The tail t, `b`'s target.
    Tail,
    /// Head and tail together, the arrow's length and direction kept.
    Both,
}

/// What the worker tells the UI.
#[derive(Clone, Debug, PartialEq)]
pub enum Update {
    /// The latest state of the run.
    View(Box<View>),
    /// Something to tell the user.
    Notice(Notice),
}

/// How a notice should look.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tone {
    /// Something happened as asked.
    Info,
    /// Something went wrong; nothing changed.
    Error,
}

/// Something the user should hear about, as data: the UI words it.
#[derive(Clone, Debug, PartialEq)]
pub enum Notice {
    /// A snapshot was written.
    Saved(PathBuf),
    /// A snapshot could not be written; the reason as the failing layer
    /// words it.
    SaveFailed(String),
    /// A snapshot was loaded; `own_preset` names its preset when that
    /// replaced the one running.
    Loaded {
        /// The file.
        path: PathBuf,
        /// The snapshot's preset, when it differs from the one running.
        own_preset: Option<String>,
    },
    /// The run's state went bad (a non-finite or out-of-range value): it
    /// stopped, paused, and says why.
    Stopped(String),
    /// A snapshot could not be loaded; nothing changed.
    LoadFailed(String),
    /// The snapshot directory's files, newest first (for the load prompt,
    /// not the message line).
    Snapshots(Vec<PathBuf>),
    /// The run started again.
    Reset {
        /// Its preset.
        preset: String,
        /// Its seed.
        seed: u64,
    },
    /// The policy now moving the arm.
    Policy(Policy),
    /// The goal now posed, by its label.
    Posed(String),
    /// A key or click that names no goal of this preset.
    NoSuchGoal(String),
    /// The scene now on screen.
    Scene(SceneKind),
    /// Stepping back at iteration 0.
    AtFirstIteration,
    /// Stepped back to this iteration.
    BackTo(u64),
    /// Stepping back past where the timeline begins: a loaded snapshot, or
    /// the first state whose goal records are all kept (`folded`: older
    /// goals were folded to bound the memory).
    TimelineStarts {
        /// The first iteration that can be revisited.
        at: u64,
        /// The start is there because older goals were folded.
        folded: bool,
    },
    /// Showing an iteration of the run; `now` is the furthest reached.
    At {
        /// The iteration shown.
        iteration: u64,
        /// The furthest.
        now: u64,
    },
    /// No goal ended before (or after) the iteration shown.
    NoGoalThere,
    /// A live parameter now has this value (`alvis.k_r=2`).
    Set(String),
    /// A change refused, in the words `--set` would use.
    Refused(String),
    /// This many live parameters went back to the preset's values.
    Restored(usize),
    /// A change at a revisited iteration dropped the future after it.
    Branched {
        /// Where the new branch starts.
        at: u64,
        /// What the change was.
        then: Box<Notice>,
    },
    /// The session's journal file could not be written; recording stopped.
    RecordFailed(String),
    /// A command of the ALVIS run given while reaching.
    NotWhileReaching,
    /// A key of one screen pressed on another.
    NotOnThisScreen(Screen),
    /// `^Z` with no job-control shell to continue the explorer.
    CannotSuspend,
    /// The go-to prompt's text (its start) is neither an iteration nor a goal.
    NotATarget(String),
    /// Reaching restarted from the preset's start and target.
    ReachRestarted,
    /// A moved arrow has no pose, so errors went back to the arrow.
    ArrowHasNoPose,
    /// No pose puts `a` and `b` on the arrow, so errors stay on it.
    NoPoseForArrow,
    /// Which outputs now carry errors.
    Errors(Errors),
    /// A goal was achieved or given up at the cap.
    Ended(Ending),
}

impl Notice {
    /// Failures stand out; everything else is information.
    pub fn tone(&self) -> Tone {
        match self {
            Notice::SaveFailed(_)
            | Notice::LoadFailed(_)
            | Notice::Refused(_)
            | Notice::RecordFailed(_)
            | Notice::Stopped(_)
            | Notice::NotATarget(_) => Tone::Error,
            _ => Tone::Info,
        }
    }

    /// Whether the notice still holds with iteration `now` on screen: one
    /// that names the iteration shown goes when another is shown, one that
    /// tells of a goal's end goes when the screen is back before it.
    pub fn holds_at(&self, now: u64) -> bool {
        match self {
            Notice::BackTo(at) | Notice::At { iteration: at, .. } | Notice::TimelineStarts { at, .. } => *at == now,
            Notice::AtFirstIteration => now == 0,
            Notice::Ended(ending) => ending.at <= now,
            _ => true,
        }
    }
}

/// The screens the explorer shows, each with its own keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Screen {
    /// The ALVIS run: arm, do-be, don't-bes, time per goal.
    Alvis,
    /// Reaching through the network.
    Reach,
    /// ALVIS and the random baseline side by side (`--compare`).
    Compare,
}
