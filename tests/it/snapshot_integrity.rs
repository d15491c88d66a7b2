//! Snapshots that never lose a run: bit-identical resume at any split point,
//! and a loader that refuses every damaged file without panicking.

use crate::common;

use std::fmt::Write;
use std::path::Path;

use proptest::prelude::*;

use alvis_tui::sim::model::agent::policy::Policy;
use alvis_tui::sim::model::run::Run;
use alvis_tui::sim::store::snapshot;

fn fresh(seed: u64, policy: Policy) -> Run {
    let (mut preset, net) = common::preset("paper");
    preset.seed = seed;
    preset.policy = policy;
    Run::new(preset, net)
}

fn steps(run: &mut Run, n: u64) {
    for _ in 0..n {
        run.step();
    }
}

/// A snapshot mid-search, with some goals behind it.
fn sample_text() -> String {
    let mut run = fresh(3, Policy::Alvis);
    steps(&mut run, 2_500);
    assert!(run.iterations_this_goal > 0 && !run.history.is_empty());
    snapshot::to_ron(&run)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// 2N straight equals N, save, load, N more: every float and the RNG.
    #[test]
    fn resume_is_bit_identical_at_any_split(seed in 0u64..1_000_000, alvis in any::<bool>(), total in 1u64..3_000, split in 0.0f64..1.0) {
        let policy = if alvis { Policy::Alvis } else { Policy::Random };
        let first = (total as f64 * split) as u64;
        let mut straight = fresh(seed, policy);
        steps(&mut straight, total);
        let mut half = fresh(seed, policy);
        steps(&mut half, first);
        let mut resumed = snapshot::parse(&snapshot::to_ron(&half), Path::new("mem"), false).unwrap();
        steps(&mut resumed, total - first);
        prop_assert!(snapshot::to_ron(&resumed) == snapshot::to_ron(&straight));
    }
}

/// One way of damaging a snapshot's text.
#[derive(Clone, Debug)]
enum Damage {
    Truncate(usize),
    FlipByte(usize, u8),
    DeleteLine(usize),
    SwapNumbers(usize, usize),
    ReplaceNumber(usize, &'static str),
}

fn damage() -> impl Strategy<Value = Damage> {
    let weird = prop::sample::select(vec![
        "NaN",
        "inf",
        "-inf",
        "1e308",
        "-1.0",
        "-0.0",
        "1e-320",
        "99999999999",
        "0",
        "\"x\"",
    ]);
    prop_oneof![
        any::<usize>().prop_map(Damage::Truncate),
        (any::<usize>(), 1u8..=255).prop_map(|(p, x)| Damage::FlipByte(p, x)),
        any::<usize>().prop_map(Damage::DeleteLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Damage::SwapNumbers(a, b)),
        (any::<usize>(), weird).prop_map(|(p, w)| Damage::ReplaceNumber(p, w)),
    ]
}

/// Byte ranges of the numeric tokens in `text`.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts =
            bytes[i].is_ascii_digit() || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        if starts && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric() && bytes[i - 1] != b'_') {
            let start = i;
            i += 1;
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || matches!(bytes[i], b'.' | b'-' | b'+')) {
                i += 1;
            }
            spans.push((start, i));
        } else {
            i += 1;
        }
    }
    spans
}

fn apply(text: &str, damage: &Damage) -> Vec<u8> {
    let bytes = text.as_bytes();
    match damage {
        Damage::Truncate(p) => bytes[..p % bytes.len()].to_vec(),
        Damage::FlipByte(p, x) => {
            let mut out = bytes.to_vec();
            out[p % bytes.len()] ^= x;
            out
        }
        Damage::DeleteLine(l) => {
            let lines: Vec<&str> = text.lines().collect();
            let skip = l % lines.len();
            let kept: Vec<&str> = lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != skip)
                .map(|(_, s)| *s)
                .collect();
            kept.join("\n").into_bytes()
        }
        Damage::SwapNumbers(a, b) => {
            let spans = numbers(text);
            let (a, b) = (spans[a % spans.len()], spans[b % spans.len()]);
            let (first, second) = if a.0 <= b.0 { (a, b) } else { (b, a) };
            if first == second {
                return bytes.to_vec();
            }
            let mut out = String::new();
            out.push_str(&text[..first.0]);
            out.push_str(&text[second.0..second.1]);
            out.push_str(&text[first.1..second.0]);
            out.push_str(&text[first.0..first.1]);
            out.push_str(&text[second.1..]);
            out.into_bytes()
        }
        Damage::ReplaceNumber(p, with) => {
            let spans = numbers(text);
            let (s, e) = spans[p % spans.len()];
            format!("{}{with}{}", &text[..s], &text[e..]).into_bytes()
        }
    }
}

fn sample() -> &'static str {
    static TEXT: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    TEXT.get_or_init(sample_text)
}

fn check_loaded(run: &Run) {
    // A loaded run is a valid run: it steps without panicking.
    let mut run = run.clone();
    steps(&mut run, 50);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1_500, ..ProptestConfig::default() })]

    /// Every damaged file is refused with an error naming it, or (when the
    /// damage happens to leave a valid run) loads as a valid run; never a panic.
    #[test]
    fn damaged_snapshots_are_refused_or_valid(damage in damage()) {
        let dir = std::env::temp_dir().join(format!("alvis-damage-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("damaged.ron");
        std::fs::write(&path, apply(sample(), &damage)).unwrap();
        for allow_edited in [false, true] {
            match snapshot::load(&path, allow_edited) {
                Ok(run) => {
                    prop_assert!(run.validate().is_ok());
                    check_loaded(&run);
                }
                Err(e) => {
                    let message = e.to_string();
                    prop_assert!(message.starts_with(&path.display().to_string()), "{}", message);
                    prop_assert!(!message.contains('\n'), "{}", message);
                }
            }
        }
    }
}

#[test]
fn the_checksum_refuses_a_changed_number_unless_edits_are_allowed() {
    let text = sample();
    // 2500 iterations in: change the counter of the current goal's search.
    let run = snapshot::parse(text, Path::new("s.ron"), false).unwrap();
    let edited = text.replace(
        &format!("total_iterations: {}", run.total_iterations),
        &format!("total_iterations: {}", run.total_iterations + 1),
    );
    let edited = edited.replace(
        &format!("iterations_this_goal: {}", run.iterations_this_goal),
        &format!("iterations_this_goal: {}", run.iterations_this_goal + 1),
    );
    let err = snapshot::parse(&edited, Path::new("s.ron"), false)
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("s.ron: checksum"), "{err}");
    let loaded = snapshot::parse(&edited, Path::new("s.ron"), true).unwrap();
    assert_eq!(loaded.iterations_this_goal, run.iterations_this_goal + 1);
}

/// The refusals users meet, as they read them.
#[test]
fn error_messages_for_bad_snapshots() {
    let text = sample();
    let run = snapshot::parse(text, Path::new("s.ron"), false).unwrap();
    let first_strength = format!("strength: {:?}", run.alvis.do_be[0].strength);
    let theta = format!("{:?}", run.arm.theta[0]);
    let cases: Vec<(&str, String)> = vec![
        ("empty file", String::new()),
        ("not RON", "this is not a snapshot".into()),
        ("truncated", text[..text.len() / 3].to_string()),
        (
            "newer format",
            text.replacen("format_version: 1", "format_version: 7", 1),
        ),
        ("NaN angle", text.replacen(&theta, "NaN", 1)),
        ("angle beyond the joint limits", text.replacen(&theta, "3.1", 1)),
        ("negative strength", text.replacen(&first_strength, "strength: -1.0", 1)),
        ("a unit too few", {
            let mut short = run.clone();
            short.alvis.dont_be.pop();
            snapshot::to_ron(&short)
        }),
        (
            "RNG state of the wrong length",
            text.replacen("rng: (\n            s: (", "rng: (\n            s: (1, ", 1),
        ),
        ("all-zero RNG", {
            let mut zero = run.clone();
            zero.rng = ron::from_str("(s: (0, 0, 0, 0))").unwrap();
            snapshot::to_ron(&zero)
        }),
        ("history that does not add up", {
            let mut off = run.clone();
            off.total_iterations += 1;
            snapshot::to_ron(&off)
        }),
        (
            "unknown field",
            text.replacen("\n        goal: ", "\n        goals_done: 3,\n        goal: ", 1),
        ),
    ];
    let mut report = String::new();
    for (name, bad) in cases {
        let message = match snapshot::parse(&bad, Path::new("bad.ron"), true) {
            Ok(_) => "LOADED".to_string(),
            Err(e) => e.to_string(),
        };
        let _ = writeln!(report, "{name}:\n  {message}");
    }
    insta::assert_snapshot!(report);
}

/// Ten million ALVIS iterations with the invariants checked all along, and
/// the snapshot round trip at the end. Run it with `cargo test --release --
/// --ignored soak`.
#[test]
#[ignore = "a soak run of about 15 seconds; run with --ignored"]
fn soak_ten_million_iterations() {
    let mut run = fresh(11, Policy::Alvis);
    let cap = run.preset.alvis.strength_cap;
    for i in 0..10_000_000u64 {
        run.step();
        let t = run.goal as usize;
        assert!(run.preset.robot.is_legal(&run.arm.theta), "angles at {i}");
        assert!(run.arm.x.iter().all(|v| v.is_finite()), "X at {i}");
        assert!(run.alvis.do_be[t].is_valid(cap), "do-be at {i}");
        assert!(
            run.alvis.dont_bes(t).iter().all(|u| u.is_valid(cap)),
            "don't-bes at {i}"
        );
        if i % 100_000 == 0 {
            run.validate().unwrap();
        }
    }
    let text = snapshot::to_ron(&run);
    let restored = snapshot::parse(&text, Path::new("soak.ron"), false).unwrap();
    assert!(restored == run);
    assert_eq!(snapshot::to_ron(&restored), text);
}

/// The trunk's runs and snapshots are pinned: any change to the simulation,
/// its serialisation or its presets that alters a trunk run shows here.
#[test]
fn a_trunk_snapshot_is_pinned() {
    let mut run = fresh(1, Policy::Alvis);
    steps(&mut run, 5_000);
    let text = snapshot::to_ron(&run);
    let digest = format!(
        "{:016x} {} bytes",
        alvis_tui::sim::model::fnv::fnv1a(text.as_bytes()),
        text.len()
    );
    insta::assert_snapshot!(digest);
}
