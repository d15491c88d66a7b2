use std::path::{Path, PathBuf};

use super::*;
use crate::app::pace::BATCH;
use crate::app::protocol::Tone;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::preset::DEFAULT_PRESET;

fn scene(dir: &Path) -> AlvisScene {
    let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
    let net = preset.builtin_network().unwrap();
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
    let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
    let net = preset.builtin_network().unwrap();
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
