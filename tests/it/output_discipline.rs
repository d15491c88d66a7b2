//! One output discipline for every file a command writes, `--cast` and
//! `--record` included: checked before the work, never an input of the same
//! command nor another of its outputs, `-` for standard output, written
//! through a temporary and a rename (complete or absent), devices as for
//! `--out`; a journal never overwrites a file.

use crate::common;

use common::{alvis, stderr, stdout, temp_dir};

/// `args` must exit 2 with one line containing `expected`.
fn refused(args: &[&str], dir: &std::path::Path, expected: &str) {
    let out = alvis(args, dir);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(expected), "{args:?}: {err}");
}

#[test]
fn a_cast_never_replaces_an_input_or_another_output() {
    let dir = temp_dir("discipline-cast");
    let made = alvis(&["--headless", "--steps", "30", "--save", "s.ron"], &dir);
    assert!(made.status.success(), "{}", stderr(&made));
    let snapshot = std::fs::read(dir.join("s.ron")).unwrap();
    refused(
        &["--headless", "--load", "s.ron", "--steps", "10", "--cast", "s.ron"],
        &dir,
        "s.ron: cannot write: it is also an input of this command",
    );
    refused(
        &["--headless", "--steps", "10", "--cast", "f", "--save", "./f"],
        &dir,
        "f: cannot write: it is the same file as the output './f'",
    );
    refused(
        &["--headless", "--steps", "10", "--cast", "/dev/loop0"],
        &dir,
        "it is a block device",
    );
    assert_eq!(std::fs::read(dir.join("s.ron")).unwrap(), snapshot);
    assert!(!dir.join("f").exists());
}

#[test]
fn a_cast_to_dash_is_standard_output_and_a_file_is_replaced_whole() {
    let dir = temp_dir("discipline-dash");
    let out = alvis(&["--headless", "--steps", "20", "--cast", "-"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stdout(&out).lines().next().is_some_and(|l| l.contains("\"version\":2")),
        "{}",
        stdout(&out)
    );
    assert!(
        stderr(&out).contains("20 iterations"),
        "the summary moves to stderr: {}",
        stderr(&out)
    );
    assert!(!dir.join("-").exists(), "a file named '-'");
    std::fs::write(dir.join("old.cast"), "old").unwrap();
    std::os::unix::fs::symlink("old.cast", dir.join("link.cast")).unwrap();
    let out = alvis(&["--headless", "--steps", "20", "--cast", "link.cast"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    let cast = std::fs::read_to_string(dir.join("old.cast")).unwrap();
    assert!(cast.starts_with("{\"env\"") && cast.ends_with("]\n"), "{cast}");
    let leftovers = std::fs::read_dir(&dir).unwrap().filter_map(Result::ok);
    assert!(
        leftovers
            .into_iter()
            .all(|e| !e.file_name().to_string_lossy().ends_with(".alvis-tmp"))
    );
}

#[test]
fn two_outputs_naming_one_file_are_refused_in_every_command() {
    let dir = temp_dir("discipline-two");
    refused(
        &["--headless", "--reps", "1", "--goals", "2", "--out", "f", "--plot", "f"],
        &dir,
        "f: cannot write: it is the same file as the output 'f'",
    );
    assert!(!dir.join("f").exists());
}
