//! `--cast`: an asciinema v2 file whose frames are the `--render` screens,
//! and `--record`/`--replay` through the binary.

use crate::common;

use common::{alvis, stderr, stdout, temp_dir};

#[test]
fn a_cast_is_asciinema_v2_and_its_frames_are_the_rendered_screens() {
    let dir = temp_dir("cast");
    let out = alvis(
        &["--headless", "--steps", "1200", "--cast", "run.cast", "--size", "80x24"],
        &dir,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(dir.join("run.cast")).unwrap();
    let mut lines = text.lines();
    let header: serde_json::Value = serde_json::from_str(lines.next().unwrap()).unwrap();
    assert_eq!(
        (
            header["version"].as_u64(),
            header["width"].as_u64(),
            header["height"].as_u64()
        ),
        (Some(2), Some(80), Some(24))
    );
    let events: Vec<(f64, String)> = lines
        .map(|l| {
            let event: (f64, String, String) = serde_json::from_str(l).expect("an event line");
            assert_eq!(event.1, "o");
            (event.0, event.2)
        })
        .collect();
    // 1,200 iterations: a frame every 2, from iteration 0 to 1,200.
    assert_eq!(events.len(), 601);
    assert!(events.windows(2).all(|w| w[1].0 > w[0].0), "times rise");
    for (frame, iteration) in [(0usize, 0u64), (75, 150), (600, 1200)] {
        let steps = iteration.to_string();
        let render = alvis(&["--headless", "--steps", &steps, "--render", "--size", "80x24"], &dir);
        let expected = format!("\u{1b}[H\u{1b}[2J{}", stdout(&render).replace('\n', "\r\n"));
        assert_eq!(events[frame].1, expected, "frame {frame} is iteration {iteration}");
    }
}

#[test]
fn a_headless_replay_saves_what_the_session_reached() {
    let dir = temp_dir("replay-cli");
    let journal = alvis_tui::sim::store::journal_file::read;
    // A session recorded by the library, replayed by the binary.
    let run = common::run("paper");
    let mut timeline =
        alvis_tui::app::Timeline::new(run.clone(), alvis_tui::sim::model::run::journal::Journal::of(&run));
    let mut recorder = alvis_tui::sim::store::journal_file::Recorder::create(&dir.join("s.journal")).unwrap();
    let start = alvis_tui::sim::store::journal_file::Record::start(timeline.journal(), &run.net);
    recorder.write(&start).unwrap();
    for (at, change) in [(300, "alvis.k_r=2"), (800, "alvis.ablation.without_do_bes=true")] {
        while timeline.run().total_iterations < at {
            timeline.step(&mut Vec::new());
        }
        timeline
            .change(alvis_tui::sim::model::run::journal::Change::Set(change.into()))
            .unwrap();
        let entry = timeline.journal().entries.last().unwrap();
        recorder
            .write(&alvis_tui::sim::store::journal_file::Record::change(entry))
            .unwrap();
    }
    let out = alvis(&["--headless", "--replay", "s.journal", "--save", "end.ron"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stdout(&out).contains("iteration 800"), "{}", stdout(&out));
    let saved = std::fs::read_to_string(dir.join("end.ron")).unwrap();
    let expected = alvis_tui::sim::store::snapshot::to_ron_with(timeline.run(), Some(timeline.journal()));
    assert!(saved == expected, "the binary's replay differs from the session");
    assert!(journal(&dir.join("s.journal"), false).is_ok());
    std::fs::write(dir.join("bad.journal"), "Start(format_version: 9)\n").unwrap();
    let out = alvis(&["--headless", "--replay", "bad.journal"], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stderr(&out).lines().count(), 1, "{}", stderr(&out));
}
