//! The ALVIS run as the explorer holds it: the run itself, the checkpoints
//! that let it step back, the tip's trail and the goal totals; its commands
//! (step back, save, load, reset, policy) and the opening of reaching.

use super::files::SnapshotPlace;
use super::reach::ReachScene;
use super::{Advanced, Effect, Scene};
use crate::app::history::{History, REACH};
use crate::app::protocol::{Command, Notice, SceneKind};
use crate::app::tally::Tally;
use crate::app::trail::Trail;
use crate::app::view::{AlvisView, SceneView};
use crate::sim::preset::Preset;
use crate::sim::run::Run;

/// The ALVIS run on screen.
pub struct AlvisScene {
    pub(crate) run: Run,
    history: History,
    trail: Trail,
    tally: Tally,
    files: SnapshotPlace,
}

impl AlvisScene {
    /// The scene of `run`, saving to and loading from `files`.
    pub fn new(run: Run, files: SnapshotPlace) -> Self {
        let mut scene = Self {
            history: History::default(),
            trail: Trail::default(),
            tally: Tally::default(),
            files,
            run,
        };
        scene.restart(None);
        scene
    }

    /// Start a new stretch: the checkpoints, trail and totals of `run` (or
    /// of the run as it is), because stepping back across a change other
    /// than stepping would not reproduce it.
    fn restart(&mut self, run: Option<Run>) {
        if let Some(run) = run {
            self.run = run;
        }
        self.history.restart(&self.run);
        self.trail.clear();
        self.tally = Tally::of(&self.run.history);
    }

    fn step_back(&mut self) -> Notice {
        let Some(target) = self.run.total_iterations.checked_sub(1) else {
            return Notice::AtFirstIteration;
        };
        match self.history.replay(target, &self.run.history) {
            Some(replay) => {
                self.run = replay.run;
                self.trail = replay.trail;
                self.tally = Tally::of(&self.run.history);
                Notice::BackTo(target)
            }
            None => Notice::NoFurtherBack { reach: REACH },
        }
    }

    /// Step 1 by the user's choice; stepping back starts again from here,
    /// since replaying would not pose the goal again.
    fn pose(&mut self, goal: u32) -> Effect {
        let labels = &self.run.preset.goals.labels;
        let Some(label) = labels.get(goal as usize).cloned() else {
            return Effect::notice(Notice::NoSuchGoal(goal.to_string()));
        };
        if let Some(record) = self.run.pose(goal) {
            self.tally.add(&record);
        }
        self.history.restart(&self.run);
        Effect::notice(Notice::Posed(label))
    }

    fn load(&mut self, path: Option<&std::path::Path>) -> Effect {
        match self.files.load(path) {
            Ok((path, run)) => {
                let own_preset = (run.preset != self.run.preset).then(|| run.preset.name.clone());
                self.restart(Some(run));
                Effect::notice(Notice::Loaded { path, own_preset }).paused()
            }
            Err(notice) => Effect::notice(notice),
        }
    }
}

impl Scene for AlvisScene {
    fn preset(&self) -> &Preset {
        &self.run.preset
    }

    fn handle(&mut self, command: &Command) -> Option<Effect> {
        Some(match command {
            Command::StepBack => Effect::notice(self.step_back()).paused(),
            Command::Save => Effect::notice(self.files.save(&self.run)),
            Command::Load(path) => self.load(path.as_deref()),
            Command::ListSnapshots => Effect::notice(Notice::Snapshots(self.files.list())),
            Command::Reset => {
                self.restart(Some(self.run.restarted()));
                let preset = &self.run.preset;
                Effect::notice(Notice::Reset {
                    preset: preset.name.clone(),
                    seed: preset.seed,
                })
            }
            Command::PoseGoal(goal) => self.pose(*goal),
            Command::TogglePolicy => {
                self.run.policy = self.run.policy.toggled();
                self.history.restart(&self.run);
                Effect::notice(Notice::Policy(self.run.policy))
            }
            Command::ToggleMode => Effect {
                open: Some(Box::new(ReachScene::new(&self.run.preset, &self.run.net))),
                ..Effect::notice(Notice::Scene(SceneKind::Reach))
            },
            _ => return None,
        })
    }

    fn advance(&mut self, n: u32, to_goal: bool) -> Advanced {
        for done in 1..=n {
            let event = self.run.step();
            if let Some(record) = event.ended() {
                self.tally.add(&record);
            }
            self.history.record(&self.run);
            self.trail.push(self.run.tip());
            if to_goal && event.ended().is_some() {
                return Advanced { done, ended: true };
            }
        }
        Advanced { done: n, ended: false }
    }

    fn view(&self) -> SceneView {
        let back = self.history.earliest().map_or(0, |e| self.run.total_iterations - e);
        SceneView::Alvis(Box::new(AlvisView::of(
            &self.run,
            self.trail.points(),
            &self.tally,
            back,
        )))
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
        AlvisScene::new(Run::new(preset, net), files)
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
            states.push(s.run.clone());
        }
        // states[i] is the state after i + 1 iterations.
        for i in (250..299).rev() {
            assert_eq!(notice(s.handle(&Command::StepBack)), Notice::BackTo(i as u64 + 1));
            assert!(s.run == states[i], "back at iteration {}", i + 1);
        }
        for (i, state) in states.iter().enumerate().skip(251) {
            s.advance(1, false);
            assert!(&s.run == state, "forward at iteration {}", i + 1);
        }
    }

    #[test]
    fn running_to_a_goal_stops_right_after_it_ends() {
        let mut s = scene(&temp_dir("goal"));
        let before = s.run.history.len();
        while !s.advance(BATCH, true).ended {}
        assert_eq!(s.run.history.len(), before + 1);
        assert_eq!(s.run.iterations_this_goal, 0);
    }

    #[test]
    fn save_then_load_restores_the_run_and_bad_files_change_nothing() {
        let dir = temp_dir("save");
        let mut s = scene(&dir);
        s.advance(100, false);
        let saved = notice(s.handle(&Command::Save));
        assert_eq!(saved.tone(), Tone::Info, "{saved:?}");
        let kept = s.run.clone();
        s.advance(100, false);
        let effect = s.handle(&Command::Load(None)).unwrap();
        assert!(effect.pause, "a load pauses to be looked at");
        assert!(s.run == kept, "the loaded run differs from the saved one");
        let bad = dir.join("zz-bad.ron");
        std::fs::write(&bad, "(format_version: 1, checksum: \"x\", run: (").unwrap();
        let Notice::LoadFailed(reason) = notice(s.handle(&Command::Load(Some(bad)))) else {
            panic!("a bad file is refused");
        };
        assert!(reason.contains("zz-bad.ron"), "{reason}");
        assert!(s.run == kept, "a refused file changed the run");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_save_reports_and_keeps_running() {
        let dir = temp_dir("unwritable");
        std::fs::write(&dir, "a file where the directory should be").unwrap();
        let mut s = scene(&dir);
        assert_eq!(notice(s.handle(&Command::Save)).tone(), Tone::Error);
        s.advance(10, false);
        assert_eq!(s.run.total_iterations, 10);
        std::fs::remove_file(&dir).unwrap();
    }

    #[test]
    fn policy_switch_and_reset_keep_the_policy() {
        let mut s = scene(&temp_dir("policy"));
        s.advance(50, false);
        assert_eq!(notice(s.handle(&Command::TogglePolicy)), Notice::Policy(Policy::Random));
        s.handle(&Command::Reset);
        assert_eq!(s.run.total_iterations, 0);
        assert_eq!(s.run.policy, Policy::Random);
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
            AlvisScene::new(Run::paired(preset, net.clone()), files.clone())
        });
        let launched = first_goals(&pair[0].run);
        assert_eq!(first_goals(&pair[1].run), launched);
        for scene in &mut pair {
            scene.advance(500, false);
            scene.handle(&Command::Reset);
        }
        assert_eq!(first_goals(&pair[0].run), launched);
        assert_eq!(first_goals(&pair[1].run), launched);
    }
}
