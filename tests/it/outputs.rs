//! Where the binary's outputs go: `-`, devices, FIFOs, links, file modes,
//! long names, and what is kept when a write fails. (The refusals are in
//! `cli.rs`.)

use crate::common;

use std::fs;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::Path;

use common::{alvis, stderr, stdout, temp_dir};

const SMALL: [&str; 5] = ["--headless", "--reps", "1", "--goals", "5"];

fn with(extra: &[&str]) -> Vec<String> {
    SMALL.iter().chain(extra).map(|s| (*s).to_string()).collect()
}

fn run(args: &[String], dir: &Path) -> std::process::Output {
    alvis(&args.iter().map(String::as_str).collect::<Vec<_>>(), dir)
}

#[test]
fn dash_is_standard_output_and_the_summary_moves_to_stderr() {
    let dir = temp_dir("dash");
    let out = run(&with(&["--out", "-"]), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stdout(&out).starts_with("goal,mean,ci95_low,ci95_high\n1,"));
    assert_eq!(stdout(&out).lines().count(), 6);
    assert!(stderr(&out).contains("mean time per goal"));
    let saved = alvis(&["--headless", "--steps", "40", "--save", "-"], &dir);
    assert!(saved.status.success(), "{}", stderr(&saved));
    let run = alvis_tui::sim::store::snapshot::parse(&stdout(&saved), Path::new("-"), false).unwrap();
    assert_eq!(run.total_iterations, 40);
    assert!(stderr(&saved).contains("iteration 40"));
    assert_eq!(fs::read_dir(&dir).unwrap().count(), 0, "nothing written beside");
}

#[test]
fn devices_and_fifos_are_written_in_place_never_replaced() {
    let dir = temp_dir("devices");
    let out = run(&with(&["--out", "/dev/null", "--plot", "/dev/null"]), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(fs::metadata("/dev/null").unwrap().file_type().is_char_device());
    let fifo = dir.join("curve.csv");
    common::fifo(&fifo);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
    };
    let out = run(&with(&["--out", "curve.csv"]), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(reader.join().unwrap().starts_with("goal,mean"));
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo(), "still a FIFO");
}

#[test]
fn a_failed_write_still_prints_the_summary_and_keeps_the_other_outputs() {
    let dir = temp_dir("full");
    let out = run(&with(&["--out", "/dev/full", "--plot", "f.svg"]), &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(stdout(&out).contains("mean time per goal"), "{}", stdout(&out));
    assert_eq!(
        stderr(&out),
        "alvis-tui: /dev/full: cannot write: No space left on device (os error 28)\n"
    );
    assert!(fs::read_to_string(dir.join("f.svg")).unwrap().contains("<svg"));
    assert!(fs::metadata("/dev/full").unwrap().file_type().is_char_device());
    let trained = alvis(&["train", "--steps", "10", "--out", "/dev/full"], &dir);
    assert_eq!(trained.status.code(), Some(2));
    assert!(stdout(&trained).starts_with("trained 10 steps"), "{}", stdout(&trained));
    assert!(!stdout(&trained).contains("wrote"));
}

#[test]
fn a_replaced_file_keeps_its_mode_and_its_links() {
    let dir = temp_dir("modes");
    fs::write(dir.join("real.ron"), "old").unwrap();
    fs::set_permissions(dir.join("real.ron"), fs::Permissions::from_mode(0o600)).unwrap();
    std::os::unix::fs::symlink("real.ron", dir.join("link.ron")).unwrap();
    std::os::unix::fs::symlink("made.ron", dir.join("dangling.ron")).unwrap();
    for save in ["link.ron", "dangling.ron"] {
        let out = alvis(&["--headless", "--steps", "10", "--save", save], &dir);
        assert!(out.status.success(), "{save}: {}", stderr(&out));
        assert!(fs::symlink_metadata(dir.join(save)).unwrap().file_type().is_symlink());
    }
    let mode = fs::metadata(dir.join("real.ron")).unwrap().permissions().mode();
    assert_eq!(mode & 0o777, 0o600);
    for file in ["real.ron", "made.ron"] {
        assert!(
            fs::read_to_string(dir.join(file))
                .unwrap()
                .starts_with("(\n    format_version: 1")
        );
    }
    assert_eq!(fs::read_dir(&dir).unwrap().count(), 4, "no temporary left");
}

#[test]
fn a_name_of_250_bytes_is_written() {
    let dir = temp_dir("long");
    let name = format!("{}.csv", "n".repeat(246));
    let out = run(&with(&["--out", &name]), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(fs::read_to_string(dir.join(&name)).unwrap().starts_with("goal,"));
}

#[test]
fn control_characters_from_a_preset_are_escaped_on_stdout() {
    let dir = temp_dir("escapes");
    let (mut preset, _) = common::preset("paper");
    preset.name = "evil\u{1b}[2J\u{1b}]0;title\u{7}".into();
    let text = ron::ser::to_string_pretty(&preset, ron::ser::PrettyConfig::new()).unwrap();
    fs::write(dir.join("evil.ron"), text).unwrap();
    fs::write(
        dir.join("trunk-net.ron"),
        alvis_tui::sim::model::preset::BUILTIN_NETWORKS[0].1,
    )
    .unwrap();
    let experiment = with(&["--preset", "evil.ron"]);
    let json = with(&["--preset", "evil.ron", "--json"]);
    let steps: Vec<String> = ["--headless", "--preset", "evil.ron", "--steps", "5"]
        .map(String::from)
        .into();
    for args in [experiment, json, steps] {
        let out = run(&args, &dir);
        assert!(out.status.success(), "{}", stderr(&out));
        let printed = stdout(&out);
        assert!(!printed.contains(['\u{1b}', '\u{7}']), "{args:?}: {printed:?}");
        assert!(
            printed.contains("evil\\u{1b}[2J") || printed.contains("evil\\u001b[2J"),
            "{printed}"
        );
    }
}
