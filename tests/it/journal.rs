//! The journal and the whole-run timeline are exact: random sessions of
//! edits, posed goals, policy switches and seeks, recorded and replayed
//! from the file, end in byte-identical snapshots (directly and through a
//! real worker thread); and any iteration sought equals a straight replay
//! to it.

use crate::common;

use std::path::{Path, PathBuf};
use std::time::Duration;

use proptest::prelude::*;

use alvis_tui::app::{AlvisView, Command, Link, Notice, Options, Seek, Speed, Timeline, Trail, Update, Worker};
use alvis_tui::sim::model::run::journal::{Change, Journal};
use alvis_tui::sim::model::run::live::LIVE;
use alvis_tui::sim::store::journal_file;
use alvis_tui::sim::store::snapshot;

/// One thing a user does after some iterations.
#[derive(Clone, Debug)]
enum Act {
    Nudge(usize, bool),
    Pose(u32),
    Policy,
    Back(u64),
}

fn act() -> impl Strategy<Value = (u32, Act)> {
    let act = prop_oneof![
        (0..LIVE.len(), any::<bool>()).prop_map(|(i, up)| Act::Nudge(i, up)),
        (0u32..12).prop_map(Act::Pose),
        Just(Act::Policy),
        (1u64..400).prop_map(Act::Back),
    ];
    (0u32..300, act)
}

/// The command of `act` on the screen `view` shows.
fn command(act: &Act, view: &AlvisView) -> Command {
    match act {
        Act::Nudge(i, up) => Command::SetParam(LIVE[*i].nudged(view.params[*i].value, *up)),
        Act::Pose(goal) => Command::PoseGoal(*goal),
        Act::Policy => Command::TogglePolicy,
        Act::Back(n) => Command::Seek(Seek::Iteration(view.total_iterations.saturating_sub(*n))),
    }
}

/// The worker's options, recording into `record` as the explorer does: the
/// file made and the session of `run` begun before the worker starts.
fn options(dir: &Path, record: &Path, run: &alvis_tui::sim::model::run::Run) -> Options {
    let session = journal_file::Record::session(&alvis_tui::sim::model::run::journal::Journal::of(run), &run.net);
    let recorder = journal_file::Recorder::create(record).unwrap().begin(&session).unwrap();
    Options {
        snapshot_dir: dir.to_path_buf(),
        paused: true,
        speed: Speed::PerSecond(1),
        allow_edited: false,
        journal: None,
        record: Some(std::sync::Arc::new(std::sync::Mutex::new(Some(recorder)))),
        named: None,
    }
}

fn saved(notice: Option<Notice>) -> PathBuf {
    match notice {
        Some(Notice::Saved(path)) => path,
        other => panic!("not saved: {other:?}"),
    }
}

/// The file's journal replayed to `until`, as snapshot text.
fn replayed(record: &Path, until: u64) -> String {
    let replay = journal_file::read(record, false).expect("the recording reads back");
    let run = replay.journal.replay(replay.net, until).expect("it replays");
    snapshot::to_ron_with(&run, Some(&replay.journal))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn a_recorded_session_replays_byte_for_byte(acts in prop::collection::vec(act(), 1..12), tail in 0u32..200) {
        let dir = common::temp_dir("journal-session");
        let record = dir.join("session.journal");
        let run = common::run("paper");
        let mut w = Worker::new(run.clone(), options(&dir, &record, &run));
        for (wait, act) in &acts {
            w.advance(*wait);
            let command = command(act, w.view().alvis().unwrap());
            w.handle(command);
        }
        w.advance(tail);
        let at = w.view().alvis().unwrap().total_iterations;
        let live = std::fs::read_to_string(saved(w.handle(Command::Save))).unwrap();
        prop_assert!(live == replayed(&record, at), "the replay differs from the session");
    }
}

#[test]
fn a_session_through_a_worker_thread_replays_byte_for_byte() {
    let dir = common::temp_dir("journal-thread");
    let record = dir.join("thread.journal");
    let run = common::run("paper");
    let link = Link::spawn(run.clone(), options(&dir, &record, &run)).unwrap();
    let steps = |n: u32| (0..n).map(|_| Command::Step).collect::<Vec<_>>();
    let mut commands = steps(150);
    commands.push(Command::SetParam("alvis.k_r=1.5".into()));
    commands.extend(steps(90));
    commands.push(Command::PoseGoal(3));
    commands.extend(steps(60));
    commands.push(Command::Seek(Seek::Iteration(200)));
    commands.push(Command::TogglePolicy);
    commands.extend(steps(120));
    commands.push(Command::SetParam("alvis.variant=figure4-literal".into()));
    commands.extend(steps(40));
    commands.push(Command::Save);
    for command in commands {
        link.send(command);
    }
    let path = loop {
        let update = link.updates.recv_timeout(Duration::from_secs(60));
        if let Update::Notice(Notice::Saved(path)) = update.expect("the worker answers") {
            break path;
        }
    };
    assert!(link.stop());
    let live = std::fs::read_to_string(path).unwrap();
    assert!(
        live.starts_with("(\n    format_version: 2,"),
        "a run with changes saves format 2"
    );
    assert_eq!(live, replayed(&record, 360));
}

/// A run of 70,000 iterations with changes along it, on its timeline.
fn long_run() -> (Timeline, Journal) {
    let run = common::run("paper");
    let mut timeline = Timeline::new(run.clone(), Journal::of(&run));
    let mut ended = Vec::new();
    for (at, change) in [
        (5_000, Change::Set("alvis.q=0.05".into())),
        (21_000, Change::Pose(7)),
        (
            33_333,
            Change::Policy(alvis_tui::sim::model::agent::policy::Policy::Random),
        ),
        (
            40_000,
            Change::Policy(alvis_tui::sim::model::agent::policy::Policy::Alvis),
        ),
        (52_000, Change::Set("alvis.variant=figure4-literal".into())),
    ] {
        while timeline.run().total_iterations < at {
            timeline.step(&mut ended);
        }
        timeline.change(change).unwrap();
    }
    while timeline.run().total_iterations < 70_000 {
        timeline.step(&mut ended);
    }
    let journal = timeline.journal().clone();
    (timeline, journal)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    #[test]
    fn any_iteration_sought_is_the_straight_run_to_it(targets in prop::collection::vec(0u64..=70_000, 1..4)) {
        static LONG: std::sync::OnceLock<(Timeline, Journal)> = std::sync::OnceLock::new();
        let (timeline, journal) = LONG.get_or_init(long_run);
        let mut timeline = timeline.clone();
        let net = timeline.run().net.clone();
        for k in targets {
            let shown = timeline.seek(k, &mut Trail::default());
            prop_assert_eq!(shown, k);
            let straight = journal.replay(net.clone(), k).unwrap();
            prop_assert!(snapshot::to_ron_with(timeline.run(), Some(journal)) == snapshot::to_ron_with(&straight, Some(journal)), "iteration {}", k);
        }
    }
}
