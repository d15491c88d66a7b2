//! Journals validated like presets: every `Set` value checked by `--set`'s
//! own code, `at` within 2^53 and in order, unknown fields refused, and a
//! torn last line (the crash case) reported while the complete records
//! before it replay.

use crate::common;

use std::path::Path;
use std::time::Duration;

use common::{alvis, alvis_within, stderr, temp_dir};

/// A journal of a fresh paper run with `lines` after its start record,
/// each with its checksum, as the program writes them.
fn journal(dir: &Path, name: &str, lines: &[&str]) {
    use alvis_tui::sim::store::journal_file::{Record, sealed};
    let run = common::run("paper");
    let journal = alvis_tui::sim::model::run::journal::Journal::of(&run);
    let start = Record::start(&journal, &run.net);
    let mut text = sealed(&ron::to_string(&start).unwrap()) + "\n";
    for line in lines {
        text += &sealed(line);
        text += "\n";
    }
    std::fs::write(dir.join(name), text).unwrap();
}

#[test]
fn bad_values_far_iterations_and_unknown_fields_are_refused() {
    let dir = temp_dir("journal-checks");
    let cases = [
        ("Change(at: 10, change: Set(\"alvis.k_r=NaN\"))", "entries[0].change"),
        ("Change(at: 10, change: Set(\"alvis.k_r=-1\"))", "alvis.k_r"),
        ("Change(at: 10, change: Set(\"alvis.k_r=abc\"))", "alvis.k_r"),
        ("Change(at: 10, change: Set(\"alvis.q=0\"))", "alvis.q"),
        ("Change(at: 18446744073709551615, change: Pose(2))", "is above 2^53"),
        ("Change(at: 9007199254740993, change: Pose(2))", "is above 2^53"),
        ("Change(at: 10, change: Pose(2), extra: 1)", "extra"),
    ];
    for (i, (line, expected)) in cases.iter().enumerate() {
        let name = format!("j{i}.journal");
        journal(&dir, &name, &[line]);
        let out = alvis_within(&["--headless", "--replay", &name], &dir, Duration::from_secs(20));
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{line}: {err}");
        assert_eq!(err.lines().count(), 1, "{line}: {err}");
        assert!(err.contains(&name) && err.contains(expected), "{line}: {err}");
    }
    let err = stderr(&common::refused(&["--headless", "--steps", "9007199254740993"], &dir));
    assert!(err.contains("9007199254740993 is not in 0..=9007199254740992"), "{err}");
}

#[test]
fn a_torn_last_line_is_reported_and_the_rest_replays() {
    let dir = temp_dir("journal-torn");
    journal(&dir, "whole.journal", &["Change(at: 120, change: Pose(4))"]);
    let mut torn = std::fs::read_to_string(dir.join("whole.journal")).unwrap();
    torn += "Change(at";
    std::fs::write(dir.join("torn.journal"), torn).unwrap();
    let whole = alvis(&["--headless", "--replay", "whole.journal", "--save", "w.ron"], &dir);
    assert!(whole.status.success(), "{}", stderr(&whole));
    let out = alvis(&["--headless", "--replay", "torn.journal", "--save", "t.ron"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("torn.journal: line 3 is cut short (the recording stopped while writing it): replaying the 2 complete records before it"),
        "{}",
        stderr(&out)
    );
    assert_eq!(
        std::fs::read(dir.join("t.ron")).unwrap(),
        std::fs::read(dir.join("w.ron")).unwrap()
    );
}

#[test]
fn an_edited_journal_is_refused_and_allow_edited_replays_it() {
    let dir = temp_dir("journal-edited");
    journal(&dir, "j.journal", &["Change(at: 120, change: Set(\"alvis.k_r=2\"))"]);
    let text = std::fs::read_to_string(dir.join("j.journal")).unwrap();
    std::fs::write(dir.join("j.journal"), text.replace("k_r=2", "k_r=3")).unwrap();
    let err = stderr(&common::refused(&["--headless", "--replay", "j.journal"], &dir));
    assert!(
        err.contains("j.journal") && err.contains("line 2") && err.contains("was edited"),
        "{err}"
    );
    let out = alvis(&["--headless", "--replay", "j.journal", "--allow-edited"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
}
