//! The ALVIS run as the explorer holds it: the run on its whole-run
//! timeline with its journal, the tip's trail and the goal totals; its
//! commands (step back, seek, save, load, reset, and the changes: live
//! parameters, posed goals, policy switches) and the opening of reaching.

use super::files::SnapshotPlace;
use super::reach::ReachScene;
use super::record::Recording;
use super::{Advanced, Effect, Scene};
use crate::app::live_view::{ParamView, TimelineView};
use crate::app::protocol::{Command, Notice, SceneKind, Seek};
use crate::app::tally::Tally;
use crate::app::timeline::Timeline;
use crate::app::trail::Trail;
use crate::app::view::{AlvisView, SceneView};
use crate::sim::journal::{Change, Journal};
use crate::sim::live;
use crate::sim::preset::Preset;
use crate::sim::run::Run;

/// The ALVIS run on screen.
pub struct AlvisScene {
    timeline: Timeline,
    trail: Trail,
    tally: Tally,
    files: SnapshotPlace,
    recording: Recording,
}

impl AlvisScene {
    /// The scene of `run` (a fresh run, or one with its journal), saving to
    /// and loading from `files`.
    pub fn new(run: Run, journal: Option<Journal>, files: SnapshotPlace) -> Self {
        let journal = journal.unwrap_or_else(|| Journal::of(&run));
        Self {
            tally: Tally::of(&run.history),
            timeline: Timeline::new(run, journal),
            trail: Trail::default(),
            files,
            recording: Recording::default(),
        }
    }

    /// The worker's scene: with the journal it was given, recording into
    /// `record` (which the explorer has checked it can create; should that
    /// fail now after all, the run goes on unrecorded).
    pub fn open(run: Run, journal: Option<Journal>, record: Option<&std::path::Path>, files: SnapshotPlace) -> Self {
        let mut scene = Self::new(run, journal, files);
        if let Some(path) = record {
            scene.recording = Recording::to(path, &scene.timeline).unwrap_or_default();
        }
        scene
    }

    /// The run on screen.
    pub fn run(&self) -> &Run {
        self.timeline.run()
    }

    /// Start a new timeline from `run` and its journal (a reset, a load).
    fn restart(&mut self, run: Run, journal: Journal) -> Option<Notice> {
        self.tally = Tally::of(&run.history);
        self.timeline = Timeline::new(run, journal);
        self.trail.clear();
        self.recording.start(&self.timeline)
    }

    fn seek(&mut self, to: Seek) -> Notice {
        match self.timeline.target(to) {
            Some(target) => self.go_to(target),
            None => Notice::NoGoalThere,
        }
    }

    fn go_to(&mut self, target: u64) -> Notice {
        let shown = self.timeline.seek(target, &mut self.trail);
        self.tally = Tally::of(&self.run().history);
        if target < shown {
            return Notice::TimelineStarts(shown);
        }
        Notice::At {
            iteration: shown,
            now: self.timeline.frontier(),
        }
    }

    fn step_back(&mut self) -> Notice {
        let position = self.run().total_iterations;
        if position == 0 {
            return Notice::AtFirstIteration;
        }
        if position == self.timeline.base() {
            return Notice::TimelineStarts(position);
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
            Command::ToggleMode => Effect {
                open: Some(Box::new(ReachScene::new(&self.run().preset, &self.run().net))),
                ..Effect::notice(Notice::Scene(SceneKind::Reach))
            },
            _ => return None,
        })
    }

    fn advance(&mut self, n: u32, to_goal: bool) -> Advanced {
        let mut ended = Vec::new();
        for done in 1..=n {
            let event = self.timeline.step(&mut ended);
            ended.extend(event.ended());
            for record in ended.drain(..) {
                self.tally.add(&record);
            }
            self.trail.push(self.run().tip());
            if let Err(e) = self.run().check_after(&event) {
                return Advanced {
                    done,
                    ended: false,
                    fault: Some(Notice::Stopped(e.to_string())),
                };
            }
            if to_goal && event.ended().is_some() {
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
        let mut view = AlvisView::of(run, self.trail.points(), &self.tally, back);
        view.timeline = TimelineView::of(&self.timeline);
        view.params = ParamView::rows(&run.preset, &self.timeline.journal().start);
        SceneView::Alvis(Box::new(view))
    }
}

#[cfg(test)]
mod tests {
    use std::path::{Path, PathBuf};

    use super::*;
    use crate::app::pace::BATCH;
    use crate::app::protocol::Tone;
    use crate::sim::policy::Policy;
    use crate::sim::preset::DEFAULT_PRESET;

    fn scene(dir: &Path) -> AlvisScene {
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        let files = SnapshotPlace {
            dir: dir.to_path_buf(),
            allow_edited: false,
        };
        AlvisScene::new(Run::new(preset, net), None, files)
    }

    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("alvis-scene-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn notice(effect: Option<Effect>) -> Notice {
        effect.and_then(|e| e.notice).expect("a notice")
    }

    #[test]
    fn step_back_then_forward_shows_the_same_states() {
        let mut s = scene(&temp_dir("back"));
        let mut states = Vec::new();
        for _ in 0..300 {
            s.advance(1, false);
            states.push(s.run().clone());
        }
        // states[i] is the state after i + 1 iterations.
        for i in (250..299).rev() {
            assert_eq!(notice(s.handle(&Command::StepBack)), Notice::BackTo(i as u64 + 1));
            assert!(*s.run() == states[i], "back at iteration {}", i + 1);
        }
        for (i, state) in states.iter().enumerate().skip(251) {
            s.advance(1, false);
            assert!(s.run() == state, "forward at iteration {}", i + 1);
        }
    }

    #[test]
    fn restoring_at_a_revisited_iteration_says_it_branched() {
        let mut s = scene(&temp_dir("restore"));
        s.advance(300, false);
        let set = Command::SetParam("alvis.k_r=2".into());
        assert_eq!(notice(s.handle(&set)), Notice::Set("alvis.k_r=2".into()));
        s.advance(100, false);
        s.handle(&Command::Seek(Seek::Iteration(350)));
        let then = Box::new(Notice::Restored(1));
        assert_eq!(
            notice(s.handle(&Command::RestoreParams)),
            Notice::Branched { at: 350, then }
        );
        assert_eq!(s.run().preset.alvis.k_r, 1.0);
    }

    #[test]
    fn a_reset_undoes_the_live_edits() {
        let mut s = scene(&temp_dir("reset-edits"));
        s.advance(20, false);
        s.handle(&Command::SetParam("alvis.q=0.2".into()));
        s.handle(&Command::Reset);
        let fresh = scene(&temp_dir("reset-fresh"));
        assert!(s.run() == fresh.run(), "the preset's values and iteration 0 again");
    }

    #[test]
    fn running_to_a_goal_stops_right_after_it_ends() {
        let mut s = scene(&temp_dir("goal"));
        let before = s.run().history.len();
        while !s.advance(BATCH, true).ended {}
        assert_eq!(s.run().history.len(), before + 1);
        assert_eq!(s.run().iterations_this_goal, 0);
    }

    #[test]
    fn save_then_load_restores_the_run_and_bad_files_change_nothing() {
        let dir = temp_dir("save");
        let mut s = scene(&dir);
        s.advance(100, false);
        let saved = notice(s.handle(&Command::Save));
        assert_eq!(saved.tone(), Tone::Info, "{saved:?}");
        let kept = s.run().clone();
        s.advance(100, false);
        let effect = s.handle(&Command::Load(None)).unwrap();
        assert!(effect.pause, "a load pauses to be looked at");
        assert!(*s.run() == kept, "the loaded run differs from the saved one");
        let bad = dir.join("zz-bad.ron");
        std::fs::write(&bad, "(format_version: 1, checksum: \"x\", run: (").unwrap();
        let Notice::LoadFailed(reason) = notice(s.handle(&Command::Load(Some(bad)))) else {
            panic!("a bad file is refused");
        };
        assert!(reason.contains("zz-bad.ron"), "{reason}");
        assert!(*s.run() == kept, "a refused file changed the run");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_save_reports_and_keeps_running() {
        let dir = temp_dir("unwritable");
        std::fs::write(&dir, "a file where the directory should be").unwrap();
        let mut s = scene(&dir);
        assert_eq!(notice(s.handle(&Command::Save)).tone(), Tone::Error);
        s.advance(10, false);
        assert_eq!(s.run().total_iterations, 10);
        std::fs::remove_file(&dir).unwrap();
    }

    #[test]
    fn policy_switch_and_reset_keep_the_policy() {
        let mut s = scene(&temp_dir("policy"));
        s.advance(50, false);
        assert_eq!(notice(s.handle(&Command::TogglePolicy)), Notice::Policy(Policy::Random));
        s.handle(&Command::Reset);
        assert_eq!(s.run().total_iterations, 0);
        assert_eq!(s.run().policy, Policy::Random);
    }

    #[test]
    fn a_reset_pair_is_posed_the_same_goals_as_at_launch() {
        let first_goals = |run: &Run| {
            let mut run = run.clone();
            run.preset.max_iterations_per_goal = 1;
            run.run_goals(10);
            run.history.iter().map(|g| g.goal).collect::<Vec<_>>()
        };
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        let files = SnapshotPlace {
            dir: temp_dir("pair"),
            allow_edited: false,
        };
        let mut pair = [Policy::Alvis, Policy::Random].map(|policy| {
            let mut preset = preset.clone();
            preset.policy = policy;
            AlvisScene::new(Run::paired(preset, net.clone()), None, files.clone())
        });
        let launched = first_goals(pair[0].run());
        assert_eq!(first_goals(pair[1].run()), launched);
        for scene in &mut pair {
            scene.advance(500, false);
            scene.handle(&Command::Reset);
        }
        assert_eq!(first_goals(pair[0].run()), launched);
        assert_eq!(first_goals(pair[1].run()), launched);
    }
}
