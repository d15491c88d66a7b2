//! The ALVIS run as the explorer holds it: the run on its whole-run
//! timeline with its journal, the tip's trail and the goal totals; its
//! commands (step back, seek, save, load, reset, and the changes: live
//! parameters, posed goals, policy switches) and the opening of reaching.

use super::files::SnapshotPlace;
use super::reach::ReachScene;
use super::record::JournalRecording;
use super::{Advanced, Effect, Scene};
use crate::app::events::{Before, Ending, Iteration, ending, strength_now};
use crate::app::live_view::{ParamView, TimelineView};
use crate::app::protocol::{Command, Notice};
use crate::app::tally::Tally;
use crate::app::timeline::Seek;
use crate::app::timeline::Timeline;
use crate::app::trail::Trail;
use crate::app::view::SceneKind;
use crate::app::view::{AlvisView, SceneView};
use crate::sim::model::preset::Preset;
use crate::sim::model::run::journal::{Change, Journal};
use crate::sim::model::run::live;
use crate::sim::model::run::{Event, Run};
use crate::sim::store::journal_file::Recorder;

/// The ALVIS run on screen.
pub struct AlvisScene {
    timeline: Timeline,
    trail: Trail,
    tally: Tally,
    files: SnapshotPlace,
    recording: JournalRecording,
    /// The story of the iteration whose result is on screen, if it was told.
    last: Option<Iteration>,
    /// The newest goal to end, for the message line and the success frame.
    ending: Option<Ending>,
    /// The preset as named before `--set`, while the run is the one the
    /// command line began.
    named: Option<crate::sim::model::preset::Preset>,
    /// Side by side, the goal the chart's recent window ends at.
    chart_upto: Option<u64>,
}

impl AlvisScene {
    /// The scene of `run` (a fresh run, or one with its journal), saving to
    /// and loading from `files`.
    pub fn new(run: Run, journal: Option<Journal>, files: SnapshotPlace) -> Self {
        let journal = journal.unwrap_or_else(|| Journal::of(&run));
        let timeline = Timeline::new(run, journal);
        Self {
            tally: timeline.tally(),
            timeline,
            trail: Trail::default(),
            files,
            recording: JournalRecording::default(),
            last: None,
            ending: None,
            named: None,
            chart_upto: None,
        }
    }

    /// Told against `named` (the preset before `--set`) rather than the
    /// preset the run started from.
    #[must_use]
    pub fn named(mut self, named: Option<crate::sim::model::preset::Preset>) -> Self {
        self.named = named;
        self
    }

    /// The worker's scene: with the journal it was given, recording into
    /// `record` (which the explorer opened and began with this session).
    pub fn open(run: Run, journal: Option<Journal>, record: Option<Recorder>, files: SnapshotPlace) -> Self {
        let mut scene = Self::new(run, journal, files);
        if let Some(recorder) = record {
            scene.recording = JournalRecording::resume(recorder);
        }
        scene
    }

    /// The run on screen.
    pub fn run(&self) -> &Run {
        self.timeline.run()
    }

    /// Start a new timeline from `run` and its journal (a reset, a load).
    fn restart(&mut self, run: Run, journal: Journal) -> Option<Notice> {
        self.timeline = Timeline::new(run, journal);
        self.tally = self.timeline.tally();
        self.trail.clear();
        self.forget();
        self.recording.start(&self.timeline)
    }

    /// The stories no longer match the screen (a restart, a change).
    fn forget(&mut self) {
        self.last = None;
        self.ending = None;
    }

    /// One iteration on the timeline, told; the goals it ended go into
    /// `ended`.
    fn step_told(&mut self, ended: &mut Vec<crate::sim::model::run::GoalRecord>) -> Event {
        let before = Before::of(self.run());
        let event = self.timeline.step(ended);
        let story = before.told(self.run(), &event);
        self.ending = story.ending.clone().or(self.ending.take());
        self.last = Some(story);
        self.trail.push(self.run().tip());
        event
    }

    fn seek(&mut self, to: Seek) -> Notice {
        match self.timeline.target(to) {
            Some(target) => self.go_to(target),
            None => Notice::NoGoalThere,
        }
    }

    /// Show iteration `target`, its story told: the one before it
    /// replayed, then it.
    fn go_to(&mut self, target: u64) -> Notice {
        let (base, frontier) = (self.timeline.base(), self.timeline.frontier());
        let shown = target.clamp(base, frontier);
        self.forget();
        if shown > base {
            self.timeline.seek(shown - 1, &mut self.trail);
            self.step_told(&mut Vec::new());
        } else {
            self.timeline.seek(shown, &mut self.trail);
        }
        self.tally = self.timeline.tally();
        if target < shown {
            return self.timeline_starts(shown);
        }
        Notice::At {
            iteration: shown,
            now: self.timeline.frontier(),
        }
    }

    fn timeline_starts(&self, at: u64) -> Notice {
        Notice::TimelineStarts {
            at,
            folded: self.timeline.has_folded(),
        }
    }

    fn step_back(&mut self) -> Notice {
        let position = self.run().total_iterations;
        if position == 0 {
            return Notice::AtFirstIteration;
        }
        if position == self.timeline.base() {
            return self.timeline_starts(position);
        }
        self.go_to(position - 1);
        Notice::BackTo(position - 1)
    }

    /// A change through the journal, said as `done` says it (or refused in
    /// `--set`'s words), and recorded.
    fn change(&mut self, change: Change, done: Notice) -> Notice {
        let changed = match self.timeline.change(change) {
            Ok(changed) => changed,
            Err(e) => return Notice::Refused(e.to_string()),
        };
        self.forget();
        if let Some(record) = changed.ended {
            self.tally.add(&record);
        }
        if let Some(failed) = self.recording.change(&self.timeline, changed.branched) {
            return failed;
        }
        if changed.branched {
            let at = self.run().total_iterations;
            return Notice::Branched {
                at,
                then: Box::new(done),
            };
        }
        done
    }

    /// Step 1 by the user's choice.
    fn pose(&mut self, goal: u32) -> Notice {
        let Some(label) = self.run().preset.goals.labels.get(goal as usize).cloned() else {
            return Notice::NoSuchGoal(goal.to_string());
        };
        self.change(Change::Pose(goal), Notice::Posed(label))
    }

    /// Every live parameter back to the preset's value, one change each;
    /// a branch, a refusal or a failed recording, if one came, is what the
    /// user hears of.
    fn restore_params(&mut self) -> Notice {
        let assignments = live::restoring(&self.run().preset, &self.timeline.journal().start);
        let done = Notice::Restored(assignments.len());
        let mut heard = done.clone();
        for assignment in assignments {
            let notice = self.change(Change::Set(assignment), done.clone());
            if heard == done {
                heard = notice;
            }
        }
        heard
    }

    fn load(&mut self, path: Option<&std::path::Path>) -> Effect {
        match self.files.load(path) {
            Ok((path, saved)) => {
                let own_preset = (saved.run.preset != self.run().preset).then(|| saved.run.preset.name.clone());
                let journal = saved.journal.unwrap_or_else(|| Journal::of(&saved.run));
                // Another run: told against the preset it started from.
                self.named = None;
                let failed = self.restart(saved.run, journal);
                Effect::notice(failed.unwrap_or(Notice::Loaded { path, own_preset })).paused()
            }
            Err(notice) => Effect::notice(notice),
        }
    }

    /// The run again from the preset it started from (live edits undone),
    /// under the policy now in force, with an empty journal.
    fn reset(&mut self) -> Notice {
        let mut start = self.timeline.journal().clone();
        start.start.policy = self.run().policy;
        start.entries.clear();
        start.begins = 0;
        let run = start.origin(self.run().net.clone());
        let journal = Journal::of(&run);
        let (preset, seed) = (run.preset.name.clone(), run.preset.seed);
        self.restart(run, journal).unwrap_or(Notice::Reset { preset, seed })
    }
}

impl Scene for AlvisScene {
    fn preset(&self) -> &Preset {
        &self.run().preset
    }

    fn handle(&mut self, command: &Command) -> Option<Effect> {
        Some(match command {
            Command::StepBack => Effect::notice(self.step_back()).paused(),
            Command::Seek(to) => Effect::notice(self.seek(*to)).paused(),
            Command::Save => Effect::notice(self.files.save(self.run(), self.timeline.journal())),
            Command::Load(path) => self.load(path.as_deref()),
            Command::ListSnapshots => Effect::notice(Notice::Snapshots(self.files.list())),
            Command::Reset => Effect::notice(self.reset()),
            Command::PoseGoal(goal) => Effect::notice(self.pose(*goal)),
            Command::TogglePolicy => {
                let policy = self.run().policy.toggled();
                Effect::notice(self.change(Change::Policy(policy), Notice::Policy(policy)))
            }
            Command::SetParam(assignment) => {
                let done = Notice::Set(assignment.clone());
                Effect::notice(self.change(Change::Set(assignment.clone()), done))
            }
            Command::RestoreParams => Effect::notice(self.restore_params()),
            Command::ChartUpTo(goal) => {
                self.chart_upto = Some(*goal);
                Effect::quiet()
            }
            Command::ToggleMode => Effect {
                open: Some(Box::new(ReachScene::new(&self.run().preset, &self.run().net))),
                ..Effect::notice(Notice::Scene(SceneKind::Reach))
            },
            _ => return None,
        })
    }

    /// Up to `n` iterations; the last is told, and so is every goal's end.
    /// Running to a goal stops on a success, never on a goal given up.
    fn advance(&mut self, n: u32, to_goal: bool) -> Advanced {
        let mut ended = Vec::new();
        for done in 1..=n {
            let event = if done == n {
                self.step_told(&mut ended)
            } else {
                let strength = strength_now(self.run());
                let event = self.timeline.step(&mut ended);
                if let Some(record) = event.ended() {
                    self.ending = Some(ending(self.run(), record, strength));
                }
                self.trail.push(self.run().tip());
                event
            };
            ended.extend(event.ended());
            for record in ended.drain(..) {
                self.tally.add(&record);
            }
            if let Err(e) = self.run().check_after(&event) {
                return Advanced {
                    done,
                    ended: false,
                    fault: Some(Notice::Stopped(e.to_string())),
                };
            }
            if to_goal && matches!(event, Event::Achieved(_)) {
                return Advanced {
                    done,
                    ended: true,
                    fault: None,
                };
            }
        }
        Advanced {
            done: n,
            ended: false,
            fault: None,
        }
    }

    fn view(&self) -> SceneView {
        let run = self.run();
        let back = run.total_iterations - self.timeline.base();
        let now = run.total_iterations;
        let mut view = AlvisView::of(run, self.trail.points(), &self.tally, back);
        if self.chart_upto.is_some() {
            view.recent_upto(&run.history, self.chart_upto);
        }
        view.last = self.last.clone().filter(|l| l.at == now);
        view.ending.clone_from(&self.ending);
        if let Some(success) = self.ending.as_ref().filter(|e| e.at == now && !e.record.capped) {
            view.show_success(run, success.record);
        }
        view.timeline = TimelineView::of(&self.timeline);
        let start = &self.timeline.journal().start;
        view.params = ParamView::rows(&run.preset, start, self.named.as_ref().unwrap_or(start));
        SceneView::Alvis(Box::new(view))
    }
}

#[cfg(test)]
mod tests;
