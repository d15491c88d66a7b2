//! The shard reader and merge over damaged inputs: byte flips, cuts,
//! insertions, extreme numbers, lost and repeated lines, each with the
//! checksum left stale or recomputed (a careful forger). Nothing may panic
//! or allocate for a header's claims; an edit the checksum covers is always
//! refused; whatever is accepted merges into finite figures. CI runs the
//! default number of cases; `PROPTEST_CASES=200000 cargo test --lib
//! merge::fuzz` runs it for longer.

use proptest::prelude::*;

use super::*;
use crate::report::shard::{End, Line, PROGRAM, Rep, SHARD_FORMAT, Shard};
use crate::report::{csv, summary::Summary};
use crate::sim::model::fnv::fnv1a;
use crate::sim::model::preset::Preset;

/// A valid shard `index` of 2 of a 4-repetition, 3-goal experiment.
fn valid(index: u32) -> String {
    let header = Header {
        format_version: SHARD_FORMAT,
        program: PROGRAM.into(),
        kind: Kind::Experiment,
        shard: Shard { index, count: 2 },
        reps: 4,
        goals: 3,
        seed: 1,
        network: "0123456789abcdef".into(),
        grid: Vec::new(),
        preset: Preset::builtin("paper").unwrap(),
    };
    let mut text = serde_json::to_string(&Line::Header(Box::new(header))).unwrap() + "\n";
    for rep in [index, index + 2] {
        let line = Line::Rep(Rep {
            point: 0,
            rep,
            goals: vec![0, 5, 11],
            iterations: vec![7, 10_000, 420 + u64::from(rep)],
            capped: vec![1],
        });
        text += &(serde_json::to_string(&line).unwrap() + "\n");
    }
    seal(&text, 0.25)
}

/// `body` and an end line with its checksum.
fn seal(body: &str, wall_seconds: f64) -> String {
    let end = Line::End(End {
        reps: 2,
        wall_seconds,
        threads: 1,
        checksum: format!("{:016x}", fnv1a(body.as_bytes())),
    });
    format!("{body}{}\n", serde_json::to_string(&end).unwrap())
}

/// The text before the end line, and the end line.
fn split(text: &str) -> (&str, &str) {
    let cut = text.trim_end_matches('\n').rfind('\n').map_or(0, |i| i + 1);
    text.split_at(cut)
}

const EXTREMES: [&str; 9] = [
    "18446744073709551615",
    "4294967296",
    "-1",
    "0",
    "1e309",
    "NaN",
    "9007199254740993",
    "\"\\u001b[2J\"",
    "[]",
];

#[derive(Clone, Debug)]
enum Damage {
    Flip(usize, u8),
    Cut(usize),
    Insert(usize, u8),
    Number(usize, usize),
    DropLine(usize),
    RepeatLine(usize),
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Damage::Flip(p, b)),
        any::<usize>().prop_map(Damage::Cut),
        (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Damage::Insert(p, b)),
        (any::<usize>(), 0..EXTREMES.len()).prop_map(|(p, e)| Damage::Number(p, e)),
        any::<usize>().prop_map(Damage::DropLine),
        any::<usize>().prop_map(Damage::RepeatLine),
    ]
}

/// `text` damaged; bytes that are no longer UTF-8 are what `read_text` refuses.
fn apply(text: &str, d: &Damage) -> String {
    let mut bytes = text.as_bytes().to_vec();
    let at = |p: usize| p % (bytes.len() + 1);
    let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
    match *d {
        Damage::Flip(p, b) => {
            let i = at(p).min(bytes.len() - 1);
            bytes[i] = b;
        }
        Damage::Cut(p) => bytes.truncate(at(p)),
        Damage::Insert(p, b) => bytes.insert(at(p), b),
        Damage::Number(p, e) => {
            // Replace the run of digits at or after p with an extreme value.
            let start = (at(p)..bytes.len())
                .find(|&i| bytes[i].is_ascii_digit())
                .unwrap_or(bytes.len());
            let end = (start..bytes.len())
                .find(|&i| !bytes[i].is_ascii_digit())
                .unwrap_or(bytes.len());
            bytes.splice(start..end, EXTREMES[e].bytes());
        }
        Damage::DropLine(p) => {
            lines.remove(p % lines.len());
            return lines.concat();
        }
        Damage::RepeatLine(p) => {
            let i = p % lines.len();
            lines.insert(i, lines[i]);
            return lines.concat();
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Merge shard 0 and the damaged shard 1 the way `merge` does, to text.
fn merge(damaged: &str) -> std::result::Result<String, ShardError> {
    let path = std::path::Path::new("s1.jsonl");
    let files = [
        shard_read::parse(std::path::Path::new("s0.jsonl"), &valid(0))?,
        shard_read::parse(path, damaged)?,
    ];
    let (main, _) = runs(&files)?;
    let preset = main.header.preset.clone();
    let outcome = outcomes(main).remove(0);
    let summary = Summary::new(&preset, &outcome);
    Ok(format!(
        "{}{}{}",
        summary.to_text(),
        summary.to_json(),
        csv::curve(&outcome)
    ))
}

#[test]
fn the_undamaged_shards_merge() {
    let text = merge(&valid(1)).unwrap();
    assert!(text.contains("paper"), "{text}");
}

/// 512 cases, or `PROPTEST_CASES`.
fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok());
    ProptestConfig::with_cases(cases.unwrap_or(512))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn damaged_shards_never_panic_and_stale_checksums_are_refused(
        d in damage(),
        reseal in any::<bool>(),
    ) {
        let original = valid(1);
        let mut text = apply(&original, &d);
        let (body, end) = split(&text);
        let body_changed = !original.starts_with(body) || body.len() != split(&original).0.len();
        if reseal && end.starts_with("{\"end\"") && end.ends_with('\n') {
            text = seal(body, 0.5);
        }
        let result = merge(&text);
        if !reseal && body_changed && text != original {
            prop_assert!(result.is_err(), "{d:?} accepted:\n{text}");
        }
        if let Ok(out) = result {
            prop_assert!(!out.contains("NaN") && !out.contains("inf"), "{d:?}: {out}");
        }
    }
}
