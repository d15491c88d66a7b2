//! Shard files as trustworthy as snapshots: `merge` refuses in one line,
//! quickly and within a bounded memory, every header or record no run of
//! this build could have written, every edit (a checksum), every missing,
//! empty or cut shard by name; it checks everything before it writes
//! anything, never writes over an input, escapes text from the files, and
//! a closed standard output is one line and exit 2.

use crate::common;

use std::path::Path;
use std::time::Duration;

use alvis_tui::sim::model::fnv::fnv1a;
use common::{alvis, alvis_within, stderr, stdout, temp_dir};

/// Write shards 0..n of a small experiment to `s{i}.jsonl`.
fn shards(dir: &Path, n: u32, extra: &[&str]) -> Vec<String> {
    (0..n)
        .map(|i| {
            let part = format!("{i}/{n}");
            let mut args = vec!["--headless", "--reps", "4", "--goals", "3", "--shard", &part];
            args.extend(extra);
            let out = alvis(&args, dir);
            assert!(out.status.success(), "{}", stderr(&out));
            let name = format!("s{i}.jsonl");
            std::fs::write(dir.join(&name), out.stdout).unwrap();
            name
        })
        .collect()
}

/// The text with its end line's checksum recomputed, as a careful forger
/// (or a build with another format) would leave it.
fn reseal(text: &str) -> String {
    let body_end = text.trim_end().rfind('\n').map_or(0, |i| i + 1);
    let (body, end) = text.split_at(body_end);
    let mut end: serde_json::Value = serde_json::from_str(end).unwrap();
    end["end"]["checksum"] = format!("{:016x}", fnv1a(body.as_bytes())).into();
    format!("{body}{end}\n")
}

/// `s1.jsonl` with `edit` applied to its JSON lines, resealed, as `name`.
fn forge(dir: &Path, name: &str, edit: impl Fn(&mut Vec<serde_json::Value>)) {
    forge_from(dir, "s1.jsonl", name, edit);
}

/// `from` with `edit` applied to its JSON lines, resealed, as `name`.
fn forge_from(dir: &Path, from: &str, name: &str, edit: impl Fn(&mut Vec<serde_json::Value>)) {
    let text = std::fs::read_to_string(dir.join(from)).unwrap();
    let mut lines: Vec<serde_json::Value> = text.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    edit(&mut lines);
    let joined: String = lines.iter().map(|l| l.to_string() + "\n").collect();
    std::fs::write(dir.join(name), reseal(&joined)).unwrap();
}

/// `merge s0.jsonl FILE` must end within seconds, exit 2 and print one
/// line containing `expected`.
fn refused(dir: &Path, args: &[&str], expected: &str) {
    let out = alvis_within(args, dir, Duration::from_secs(20));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.len() < 400, "{args:?}: a long line: {} bytes", err.len());
    assert!(err.contains(expected), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}");
}

#[test]
fn headers_no_run_makes_are_refused_fast_in_one_line() {
    let dir = temp_dir("trust-header");
    shards(&dir, 2, &[]);
    let set = |field: &'static str, value: serde_json::Value| {
        move |l: &mut Vec<serde_json::Value>| l[0]["header"][field] = value.clone()
    };
    forge(&dir, "reps.jsonl", set("reps", 4_294_967_295u32.into()));
    forge(&dir, "reps0.jsonl", set("reps", 0.into()));
    forge(&dir, "goals0.jsonl", set("goals", 0.into()));
    forge(&dir, "build.jsonl", set("program", "alvis-tui 0.0.9".into()));
    forge(&dir, "index.jsonl", |l| l[0]["header"]["shard"]["index"] = 5.into());
    let cases = [
        ("reps.jsonl", "it should hold 2147483647"),
        ("reps0.jsonl", "reps 0 and goals 3 must both be at least 1"),
        ("goals0.jsonl", "reps 4 and goals 0"),
        ("build.jsonl", "written by 'alvis-tui 0.0.9'"),
        ("index.jsonl", "shard 5/2 is not I/N"),
    ];
    for (file, expected) in cases {
        refused(&dir, &["merge", "s0.jsonl", file], &format!("{file}: "));
        refused(&dir, &["merge", "s0.jsonl", file], expected);
    }
}

#[test]
fn a_huge_shard_count_is_refused_by_naming_a_few_missing_shards() {
    let dir = temp_dir("trust-count");
    let out = alvis(
        &["--headless", "--reps", "2", "--goals", "2", "--shard", "0/4294967295"],
        &dir,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    std::fs::write(dir.join("big.jsonl"), out.stdout).unwrap();
    refused(
        &dir,
        &["merge", "big.jsonl"],
        "missing shards 1, 2, 3, 4, 5, 6, 7, 8 and 4294967286 more (of 4294967295) of the alvis run",
    );
}

#[test]
fn records_no_run_makes_are_refused() {
    let dir = temp_dir("trust-records");
    shards(&dir, 2, &[]);
    let iterations =
        |value: serde_json::Value| move |l: &mut Vec<serde_json::Value>| l[1]["rep"]["iterations"][0] = value.clone();
    forge(&dir, "huge.jsonl", iterations(1_000_000_000u64.into()));
    forge(&dir, "zero.jsonl", iterations(0.into()));
    forge(&dir, "max.jsonl", |l| {
        l[1]["rep"]["iterations"][0] = u64::MAX.into();
        l[1]["rep"]["iterations"][1] = u64::MAX.into();
    });
    forge(&dir, "capped.jsonl", |l| l[1]["rep"]["capped"] = serde_json::json!([1]));
    forge(&dir, "twice.jsonl", |l| {
        l[1]["rep"]["capped"] = serde_json::json!([2, 2]);
    });
    forge(&dir, "key.jsonl", |l| l[1]["rep"]["goals"][0] = 12.into());
    forge(&dir, "wall.jsonl", |l| l[3]["end"]["wall_seconds"] = (-1.0).into());
    forge(&dir, "wall_big.jsonl", |l| l[3]["end"]["wall_seconds"] = 1e300.into());
    forge(&dir, "threads.jsonl", |l| l[3]["end"]["threads"] = 0.into());
    let cases = [
        (
            "huge.jsonl",
            "goal 1 took 1000000000 iterations, which no run with a cap of 10000",
        ),
        ("zero.jsonl", "goal 1 took 0 iterations"),
        ("max.jsonl", "goal 1 took 18446744073709551615 iterations"),
        ("capped.jsonl", "and is marked capped"),
        ("twice.jsonl", "capped positions are not increasing"),
        ("key.jsonl", "goal 12, but the preset has 12 goals"),
        ("wall.jsonl", "wall time -1.0 s"),
        ("wall_big.jsonl", "wall time 1e300 s"),
        ("threads.jsonl", "threads 0 out of range"),
    ];
    for (file, expected) in cases {
        refused(&dir, &["merge", "s0.jsonl", file], expected);
    }
}

#[test]
fn edited_empty_and_cut_shards_are_named() {
    let dir = temp_dir("trust-edited");
    shards(&dir, 2, &[]);
    let text = std::fs::read_to_string(dir.join("s1.jsonl")).unwrap();
    let digit = text.find("\"iterations\":[").unwrap() + 14;
    let mut edited = text.clone().into_bytes();
    edited[digit] = if edited[digit] == b'1' { b'2' } else { b'1' };
    std::fs::write(dir.join("edited.jsonl"), edited).unwrap();
    std::fs::write(dir.join("empty.jsonl"), "").unwrap();
    std::fs::write(dir.join("cut.jsonl"), &text[..text.len() / 2]).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    std::fs::write(dir.join("noend.jsonl"), lines[..lines.len() - 1].join("\n") + "\n").unwrap();
    let cases = [
        ("edited.jsonl", "edited.jsonl: checksum mismatch"),
        ("empty.jsonl", "empty.jsonl: empty (0 bytes)"),
        ("cut.jsonl", "(cut short: it has no line end)"),
        ("noend.jsonl", "noend.jsonl: cut short: no end line after 2 repetitions"),
    ];
    for (file, expected) in cases {
        refused(&dir, &["merge", "s0.jsonl", file], expected);
    }
    refused(&dir, &["merge", "s0.jsonl"], "missing shard 1 (of 2) of the alvis run");
}

#[test]
fn merge_checks_everything_before_it_writes_and_never_writes_over_an_input() {
    let dir = temp_dir("trust-order");
    shards(&dir, 2, &[]);
    let before = std::fs::read(dir.join("s0.jsonl")).unwrap();
    refused(
        &dir,
        &[
            "merge", "s0.jsonl", "s1.jsonl", "--out", "late.csv", "--plot", "late.svg",
        ],
        "--plot needs the random baseline",
    );
    assert!(!dir.join("late.csv").exists(), "written before the refusal");
    refused(
        &dir,
        &["merge", "s0.jsonl", "s1.jsonl", "--out", "s0.jsonl"],
        "s0.jsonl: cannot write: it is also an input of this command",
    );
    assert_eq!(std::fs::read(dir.join("s0.jsonl")).unwrap(), before);
    let random = shards(&dir, 1, &["--policy", "random"]);
    std::fs::rename(dir.join(&random[0]), dir.join("r0.jsonl")).unwrap();
    std::fs::write(dir.join("s0.jsonl"), &before).unwrap();
    refused(
        &dir,
        &[
            "merge", "s0.jsonl", "s1.jsonl", "r0.jsonl", "--out", "f", "--plot", "./f",
        ],
        "./f: cannot write: it is the same file as the output 'f'",
    );
    assert!(!dir.join("f").exists());
}

#[test]
fn text_from_shards_is_escaped_and_a_closed_stdout_is_one_line() {
    let dir = temp_dir("trust-text");
    shards(&dir, 2, &[]);
    let evil = "evil\u{1b}]0;owned\u{7}\u{1b}[2J";
    let rename = |l: &mut Vec<serde_json::Value>| l[0]["header"]["preset"]["name"] = evil.into();
    forge_from(&dir, "s0.jsonl", "e0.jsonl", rename);
    forge_from(&dir, "s1.jsonl", "e1.jsonl", rename);
    let out = alvis(&["merge", "e0.jsonl", "e1.jsonl"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    let printed = stdout(&out);
    assert!(!printed.contains('\u{1b}') && !printed.contains('\u{7}'), "{printed:?}");
    assert!(printed.contains("evil\\u{1b}]0;owned\\u{7}"), "{printed}");

    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_alvis-tui"))
        .args(["merge", "e0.jsonl", "e1.jsonl"])
        .current_dir(&dir)
        .stdout(writer)
        .output()
        .unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("standard output"), "{err}");
}
