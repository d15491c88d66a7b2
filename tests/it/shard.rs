//! Sweeps past one machine: shards run apart and merged give exactly what
//! one unsharded run gives, byte for byte (the wall time and thread count
//! aside), and broken shard sets are refused in one line.

use crate::common;

use std::path::Path;

use common::{alvis, stderr, stdout, temp_dir};

/// Run the binary in `dir`, failing the test unless it succeeds.
fn ok(args: &[&str], dir: &Path) -> String {
    let out = alvis(args, dir);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    stdout(&out)
}

/// The summary without what depends on the machine and the shards' layout.
fn without_timing(text: &str) -> String {
    text.lines()
        .filter(|l| {
            ![
                "total iterations",
                "\"wall_seconds\"",
                "\"iterations_per_second\"",
                "\"threads\"",
                // The machine the whole run ran on; a merge does not say.
                "\"simd\"",
            ]
            .iter()
            .any(|k| l.contains(k))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Write shards 0..n of `args` (plus `--shard i/n`) to `prefix{i}.jsonl`.
fn shards(args: &[&str], n: u32, prefix: &str, dir: &Path) -> Vec<String> {
    (0..n)
        .map(|i| {
            let part = format!("{i}/{n}");
            let mut full = args.to_vec();
            full.extend(["--shard", &part]);
            let name = format!("{prefix}{i}.jsonl");
            std::fs::write(dir.join(&name), ok(&full, dir)).unwrap();
            name
        })
        .collect()
}

#[test]
fn a_sharded_experiment_merges_into_the_unsharded_one() {
    let dir = temp_dir("shard-experiment");
    let plan = [
        "--headless",
        "--reps",
        "7",
        "--goals",
        "6",
        "--seed",
        "4",
        "--threads",
        "2",
    ];
    let whole_json = ok(
        &[&plan[..], &["--json", "--out", "whole.csv", "--plot", "whole.svg"]].concat(),
        &dir,
    );
    let whole_text = ok(&plan, &dir);
    let mut files = shards(&plan, 3, "alvis-", &dir);
    files.extend(shards(
        &[&plan[..], &["--policy", "random"]].concat(),
        4,
        "random-",
        &dir,
    ));
    let refs: Vec<&str> = files.iter().map(String::as_str).collect();
    let merged_json = ok(
        &[
            &["merge"],
            &refs[..],
            &["--json", "--out", "merged.csv", "--plot", "merged.svg"],
        ]
        .concat(),
        &dir,
    );
    let merged_text = ok(&[&["merge"], &refs[..3]].concat(), &dir);
    let read = |name: &str| std::fs::read(dir.join(name)).unwrap();
    assert_eq!(read("whole.csv"), read("merged.csv"));
    assert_eq!(read("whole.svg"), read("merged.svg"));
    assert_eq!(without_timing(&whole_json), without_timing(&merged_json));
    assert_eq!(without_timing(&whole_text), without_timing(&merged_text));
    assert!(merged_text.contains("total iterations"));
}

#[test]
fn a_sharded_sweep_merges_into_the_unsharded_table() {
    let dir = temp_dir("shard-sweep");
    let sweep = [
        "sweep",
        "--grid",
        "alvis.k_r=0.5,2",
        "--grid",
        "alvis.eta=0.3,0.5",
        "--reps",
        "3",
        "--goals",
        "5",
    ];
    let whole = ok(&sweep, &dir);
    let files = shards(&sweep, 5, "sweep-", &dir);
    let refs: Vec<&str> = files.iter().map(String::as_str).collect();
    assert_eq!(ok(&[&["merge"], &refs[..]].concat(), &dir), whole);
    assert_eq!(whole.lines().count(), 6, "a header, a rule and four points:\n{whole}");
}

#[test]
fn broken_shard_sets_are_refused_in_one_line() {
    let dir = temp_dir("shard-broken");
    let plan = ["--headless", "--reps", "4", "--goals", "3"];
    let files = shards(&plan, 2, "s", &dir);
    let text = std::fs::read_to_string(dir.join(&files[1])).unwrap();
    let cut: Vec<&str> = text.lines().collect();
    std::fs::write(dir.join("cut.jsonl"), cut[..cut.len() - 1].join("\n")).unwrap();
    std::fs::write(dir.join("junk.jsonl"), "{\"header\": 3}\n").unwrap();
    let cases: [(&[&str], &str); 6] = [
        (&["merge", "s0.jsonl"], "missing shard 1 (of 2)"),
        (&["merge", "s0.jsonl", "cut.jsonl"], "cut.jsonl: cut short"),
        (&["merge", "s0.jsonl", "s0.jsonl", "s1.jsonl"], "again"),
        (&["merge", "s0.jsonl", "junk.jsonl"], "junk.jsonl: not a shard file"),
        (&["merge", "s0.jsonl", "s1.jsonl", "--plot", "p.svg"], "random baseline"),
        (
            &["--headless", "--shard", "0/2", "--out", "x.csv"],
            "--out does nothing to a shard",
        ),
    ];
    for (args, expected) in cases {
        let err = stderr(&common::refused(args, &dir));
        assert!(err.contains(expected), "{args:?}: {err}");
    }
    assert!(!dir.join("x.csv").exists() && !dir.join("p.svg").exists());
}
