//! The binary as users run it: help, headless output, resume across
//! processes, and refusals of bad input.

use crate::common;

use std::fmt::Write;
use std::fs;

use common::{alvis, stderr, stdout, temp_dir};

#[test]
fn help_text() {
    let dir = temp_dir("help");
    let out = alvis(&["--help"], &dir);
    assert!(out.status.success());
    insta::assert_snapshot!(stdout(&out));
}

/// A JSON summary names the instruction set the kernels ran with, one pulp
/// can dispatch to.
fn names_a_known_simd_level(value: &serde_json::Value) {
    let simd = value["simd"].as_str().expect("the summary names the SIMD level");
    let known = alvis_tui::sim::model::simd::SIMD_LEVELS;
    assert!(known.iter().any(|(_, level)| *level == simd), "{simd}");
}

#[test]
fn json_summary_of_a_small_fixed_run() {
    let dir = temp_dir("json");
    let out = alvis(
        &[
            "--headless",
            "--reps",
            "3",
            "--goals",
            "20",
            "--seed",
            "7",
            "--json",
            "--threads",
            "2",
        ],
        &dir,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let mut value: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    names_a_known_simd_level(&value);
    common::placeholders(&mut value);
    insta::assert_json_snapshot!(value);
}

#[test]
fn the_summary_does_not_depend_on_the_thread_count() {
    let dir = temp_dir("threads");
    let summary = |threads: &str| {
        let out = alvis(
            &[
                "--headless",
                "--reps",
                "4",
                "--goals",
                "15",
                "--json",
                "--threads",
                threads,
            ],
            &dir,
        );
        let mut v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
        for key in ["wall_seconds", "iterations_per_second", "threads"] {
            v.as_object_mut().unwrap().remove(key);
        }
        v
    };
    assert_eq!(summary("1"), summary("3"));
}

#[test]
fn csv_and_svg_outputs() {
    let dir = temp_dir("outputs");
    let out = alvis(
        &[
            "--headless",
            "--reps",
            "2",
            "--goals",
            "30",
            "--out",
            "c.csv",
            "--plot",
            "f.svg",
        ],
        &dir,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = fs::read_to_string(dir.join("c.csv")).unwrap();
    assert_eq!(csv.lines().count(), 31);
    assert!(csv.starts_with("goal,mean,ci95_low,ci95_high\n1,"));
    let svg = fs::read_to_string(dir.join("f.svg")).unwrap();
    assert!(svg.contains("<polyline") && svg.contains("random joint changes"));
}

/// Running 2N iterations straight gives exactly the state of N, save, load
/// in a fresh process, N more.
#[test]
fn resume_across_processes_is_bit_identical() {
    let dir = temp_dir("resume");
    for policy in ["alvis", "random"] {
        let straight = alvis(
            &[
                "--headless",
                "--policy",
                policy,
                "--steps",
                "1234",
                "--save",
                "straight.ron",
            ],
            &dir,
        );
        assert!(straight.status.success(), "{}", stderr(&straight));
        assert!(
            alvis(
                &["--headless", "--policy", policy, "--steps", "617", "--save", "half.ron"],
                &dir
            )
            .status
            .success()
        );
        let resumed = alvis(
            &[
                "--headless",
                "--load",
                "half.ron",
                "--steps",
                "617",
                "--save",
                "resumed.ron",
            ],
            &dir,
        );
        assert!(resumed.status.success(), "{}", stderr(&resumed));
        let a = fs::read(dir.join("straight.ron")).unwrap();
        let b = fs::read(dir.join("resumed.ron")).unwrap();
        assert!(a == b, "{policy}: resumed snapshot differs from the straight run");
    }
}

#[test]
fn headless_render_prints_the_explorer_screen() {
    let dir = temp_dir("render");
    let out = alvis(&["--headless", "--steps", "150", "--render", "--size", "80x24"], &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    let screen = stdout(&out);
    assert_eq!(screen.lines().count(), 24);
    assert!(
        screen.contains("Arm")
            && screen.contains("Do-be")
            && screen.contains("Don't-be")
            && screen.contains("Time/goal"),
        "{screen}"
    );
}

/// Damaged presets, FIFOs, links and a socket for the refusals below.
fn bad_files(dir: &std::path::Path) -> std::os::unix::net::UnixListener {
    let (preset, _) = common::preset("paper");
    let good = ron::ser::to_string_pretty(&preset, ron::ser::PrettyConfig::new()).unwrap();
    fs::write(
        dir.join("trunk-net.ron"),
        alvis_tui::sim::model::preset::BUILTIN_NETWORKS[0].1,
    )
    .unwrap();
    fs::write(dir.join("truncated.ron"), &good[..good.len() / 2]).unwrap();
    fs::write(dir.join("nan.ron"), good.replace("k_r: 1.0", "k_r: NaN")).unwrap();
    fs::write(
        dir.join("unknown-field.ron"),
        good.replace("k_r: 1.0", "k_r: 1.0, k_x: 2.0"),
    )
    .unwrap();
    fs::write(
        dir.join("version.ron"),
        good.replace("format_version: 1", "format_version: 2"),
    )
    .unwrap();
    fs::write(
        dir.join("segments.ron"),
        good.replace("(0.3, 0.25, 0.2, 0.15, 0.1)", "(0.3, 0.25, 0.2, 0.15)"),
    )
    .unwrap();
    fs::write(
        dir.join("other-trunk.ron"),
        good.replace("(0.3, 0.25, 0.2, 0.15, 0.1)", "(0.3, 0.25, 0.2, 0.15, 0.2)"),
    )
    .unwrap();
    fs::write(
        dir.join("snap.ron"),
        "(format_version: 1, checksum: \"0\", run: (preset: (",
    )
    .unwrap();
    fs::write(dir.join("keep.csv"), "precious").unwrap();
    common::fifo(&dir.join("fifo.ron"));
    // Sparse: 300 MiB long, next to nothing on disk.
    fs::File::create(dir.join("big.ron"))
        .unwrap()
        .set_len(300 << 20)
        .unwrap();
    for (sub, network) in [
        ("netfifo", None),
        ("dangling", Some("missing.ron")),
        ("looped", Some("trunk-net.ron")),
    ] {
        fs::create_dir(dir.join(sub)).unwrap();
        fs::write(dir.join(sub).join("p.ron"), &good).unwrap();
        let net = dir.join(sub).join("trunk-net.ron");
        match network {
            Some(target) => std::os::unix::fs::symlink(target, net).unwrap(),
            None => common::fifo(&net),
        }
    }
    std::os::unix::net::UnixListener::bind(dir.join("s.sock")).unwrap()
}

/// Each refusal, named, with its arguments.
fn bad_cases() -> Vec<(&'static str, Vec<&'static str>)> {
    vec![
        ("missing preset file", vec!["--headless", "--preset", "nowhere/p.ron"]),
        ("unknown preset name", vec!["--headless", "--preset", "papr"]),
        ("truncated preset", vec!["--headless", "--preset", "truncated.ron"]),
        ("NaN in preset", vec!["--headless", "--preset", "nan.ron"]),
        ("unknown field", vec!["--headless", "--preset", "unknown-field.ron"]),
        ("newer format", vec!["--headless", "--preset", "version.ron"]),
        ("wrong dimensions", vec!["--headless", "--preset", "segments.ron"]),
        (
            "network for another trunk",
            vec!["--headless", "--preset", "other-trunk.ron"],
        ),
        ("unknown parameter", vec!["--headless", "--set", "alvis.k_x=1"]),
        ("out of range", vec!["--headless", "--set", "alvis.eta=2"]),
        ("not a number", vec!["--headless", "--set", "alvis.q=fast"]),
        (
            "truncated snapshot",
            vec!["--headless", "--steps", "1", "--load", "snap.ron"],
        ),
        (
            "missing snapshot",
            vec!["--headless", "--steps", "1", "--load", "gone.ron"],
        ),
        (
            "unwritable csv",
            vec![
                "--headless",
                "--reps",
                "1",
                "--goals",
                "1",
                "--out",
                "no/such/dir/c.csv",
            ],
        ),
        (
            "csv path is a directory",
            vec!["--headless", "--reps", "1", "--goals", "1", "--out", "."],
        ),
        (
            "bad preset, existing output",
            vec!["--headless", "--preset", "nan.ron", "--out", "keep.csv"],
        ),
        ("FIFO as preset", vec!["--headless", "--preset", "fifo.ron"]),
        ("device as preset", vec!["--headless", "--preset", "/dev/zero"]),
        ("directory as preset", vec!["--headless", "--preset", "."]),
        ("preset above the size limit", vec!["--headless", "--preset", "big.ron"]),
        (
            "FIFO as snapshot",
            vec!["--headless", "--steps", "1", "--load", "fifo.ron"],
        ),
        ("FIFO as network", vec!["--headless", "--preset", "netfifo/p.ron"]),
        (
            "dangling link as network",
            vec!["--headless", "--preset", "dangling/p.ron"],
        ),
        ("link loop as network", vec!["--headless", "--preset", "looped/p.ron"]),
        (
            "control characters in a file name",
            vec!["--headless", "--preset", "\u{1b}]0;owned\u{7}\u{1b}[2J.ron"],
        ),
        ("count too large", vec!["--headless", "--set", "alvis.m=4294967296"]),
        ("huge number", vec!["--headless", "--set", "alvis.q=1e308"]),
        ("infinite centre", vec!["--headless", "--set", "goals.center.x=inf"]),
        (
            "socket as output",
            vec!["--headless", "--reps", "1", "--goals", "1", "--out", "s.sock"],
        ),
        (
            "two outputs on standard output",
            vec!["--headless", "--out", "-", "--plot", "-"],
        ),
        (
            "plot into a missing directory",
            vec!["--headless", "--plot", "no/f.svg"],
        ),
        (
            "snapshot into a missing directory",
            vec!["--headless", "--steps", "100000", "--save", "no/s.ron"],
        ),
        ("network into a missing directory", vec!["train", "--out", "no/n.ron"]),
    ]
}

/// Every refusal: exit code 2, one line on stderr naming the file and the
/// problem, nothing on stdout, and no file clobbered.
#[test]
fn bad_input_is_refused_in_one_line() {
    let dir = temp_dir("bad");
    let _socket = bad_files(&dir);
    let cases = bad_cases();
    let mut report = String::new();
    for (name, args) in cases {
        // A FIFO or a device once hung the loaders; every refusal is at once.
        let out = common::alvis_within(&args, &dir, std::time::Duration::from_secs(30));
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(!err.trim_end().contains(char::is_control), "{name}: {err:?}");
        // The summary is printed whenever the work ran, so an empty stdout
        // shows the refusal came before it.
        assert!(out.stdout.is_empty(), "{name}");
        let _ = write!(report, "{name}:\n  {err}");
    }
    assert_eq!(fs::read_to_string(dir.join("keep.csv")).unwrap(), "precious");
    let report = report.replace(&dir.display().to_string(), "[dir]");
    insta::assert_snapshot!(report);
}

/// The binary refuses damaged snapshots with exit code 2 and one line.
#[test]
fn damaged_snapshots_stop_the_binary_cleanly() {
    let dir = temp_dir("damaged");
    assert!(
        alvis(&["--headless", "--steps", "700", "--save", "good.ron"], &dir)
            .status
            .success()
    );
    let good = fs::read_to_string(dir.join("good.ron")).unwrap();
    let theta = good.find("theta: (").unwrap() + "theta: (".len();
    let damaged = [
        ("truncated.ron", good[..good.len() * 2 / 3].to_string()),
        (
            "flipped.ron",
            good.replacen("format_version: 1", "format_version: 1}", 1),
        ),
        (
            "nan.ron",
            format!(
                "{}NaN{}",
                &good[..theta],
                &good[theta + good[theta..].find(',').unwrap()..]
            ),
        ),
        ("newer.ron", good.replacen("format_version: 1", "format_version: 2", 1)),
        // Still valid RON and a valid run, but not the state the checksum was made of.
        ("altered.ron", good.replacen("seed: 1,", "seed: 2,", 1)),
    ];
    for (name, text) in damaged {
        fs::write(dir.join(name), text).unwrap();
        let out = alvis(
            &["--headless", "--steps", "1", "--load", name, "--save", "good.ron"],
            &dir,
        );
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.starts_with(&format!("alvis-tui: {name}")), "{name}: {err}");
    }
    assert_eq!(
        fs::read_to_string(dir.join("good.ron")).unwrap(),
        good,
        "a failed load must not touch --save's file"
    );
    let edited = alvis(
        &["--headless", "--steps", "1", "--load", "altered.ron", "--allow-edited"],
        &dir,
    );
    assert!(edited.status.success(), "{}", stderr(&edited));
}

#[test]
fn compare_writes_its_table_and_plot() {
    let dir = temp_dir("compare");
    let args = [
        "--headless",
        "--compare",
        "--reps",
        "2",
        "--goals",
        "10",
        "--set",
        "max_iterations_per_goal=500",
    ];
    let out = alvis(&[&args[..], &["--out", "t.md", "--plot", "t.svg"]].concat(), &dir);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = fs::read_to_string(dir.join("t.md")).unwrap();
    assert!(table.starts_with("| run |") && table.contains("ALVIS without do-bes"));
    // The machine's rate is printed, but kept out of the file, so a committed
    // table regenerates byte for byte.
    assert!(!table.contains("iterations/s") && !table.contains(" M |"), "{table}");
    assert!(stdout(&out).contains("| iterations/s |"), "{}", stdout(&out));
    assert_eq!(stdout(&out).matches("| ALVIS").count(), 5);
    let svg = fs::read_to_string(dir.join("t.svg")).unwrap();
    assert_eq!(svg.matches("<polyline").count(), 6);
    let csv = alvis(&[&args[..], &["--out", "t.csv"]].concat(), &dir);
    assert!(csv.status.success());
    assert!(fs::read_to_string(dir.join("t.csv")).unwrap().starts_with("run,mean,"));
}

/// `train` writes a new file in the current directory (so it works outside
/// the checkout) and replaces an existing one, a shipped network above all,
/// only when told to with `--force`.
#[test]
fn train_never_replaces_a_network_by_accident() {
    let dir = common::temp_dir("train-default");
    let out = common::alvis(&["train", "--preset", "pincer", "--steps", "20"], &dir);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let written = fs::read_to_string(dir.join("pincer-net.ron")).unwrap();
    assert!(
        common::stdout(&out).contains("wrote pincer-net.ron"),
        "{}",
        common::stdout(&out)
    );
    // Again: refused in one line before any training, the file untouched.
    let again = common::alvis(&["train", "--preset", "pincer", "--steps", "30"], &dir);
    assert_eq!(again.status.code(), Some(2));
    assert_eq!(
        common::stderr(&again),
        "alvis-tui: pincer-net.ron: exists; pass --force to replace it\n"
    );
    assert!(common::stdout(&again).is_empty());
    assert_eq!(fs::read_to_string(dir.join("pincer-net.ron")).unwrap(), written);
    // The shipped layout: presets/trunk-net.ron is replaced only with --force.
    fs::create_dir_all(dir.join("presets")).unwrap();
    fs::write(dir.join("presets/trunk-net.ron"), "shipped").unwrap();
    let out_shipped = ["train", "--steps", "20", "--out", "presets/trunk-net.ron"];
    let refused = common::alvis(&out_shipped, &dir);
    assert_eq!(refused.status.code(), Some(2), "{}", common::stdout(&refused));
    assert_eq!(
        fs::read_to_string(dir.join("presets/trunk-net.ron")).unwrap(),
        "shipped"
    );
    let forced = common::alvis(&[&out_shipped[..], &["--force"]].concat(), &dir);
    assert!(forced.status.success(), "{}", common::stderr(&forced));
    assert!(
        fs::read_to_string(dir.join("presets/trunk-net.ron"))
            .unwrap()
            .starts_with('(')
    );
    // The default for the trunk is trunk-net.ron here, not in presets/.
    let trunk = common::alvis(&["train", "--steps", "20"], &dir);
    assert!(trunk.status.success(), "{}", common::stderr(&trunk));
    assert!(dir.join("trunk-net.ron").is_file());
}

/// Options that would be silently ignored together are refused by clap
/// (usage on stderr, exit code 2) or, where the preset decides, in one line;
/// the combinations that can work do.
#[test]
fn ignored_option_combinations_are_refused() {
    let dir = temp_dir("combinations");
    let refused: &[&[&str]] = &[
        &["--headless", "--load", "missing.ron", "--reps", "2"],
        &["--headless", "--steps", "5", "--out", "c.csv"],
        &["--headless", "--steps", "5", "--plot", "f.svg"],
        &["--headless", "--steps", "5", "--compare"],
        &["--headless", "--steps", "5", "--render", "--json"],
        &["--headless", "--load", "s.ron", "--seed", "3"],
        &["--headless", "--load", "s.ron", "--set", "alvis.k_r=2"],
        &["--headless", "--load", "s.ron", "--policy", "random"],
        &["--steps", "5"],
        &["--json"],
        &["--allow-edited"],
        &["--headless", "--snapshot-dir", "d"],
        &["--headless", "--size", "80x24"],
        &["train", "--seed", "3"],
        &["--headless", "--preset", "figure2", "--out", "c.csv"],
        &["sweep", "--grid", "alvis.k_r=1", "--mode", "reach"],
        &["--headless", "--generalise", "--per-key"],
        &["--headless", "--generalise", "--shard", "0/2"],
        &["--headless", "--per-key", "--compare"],
        &["--headless", "--generalise", "--policy", "random"],
        &["--headless", "--preset", "figure2", "--per-key"],
        &["--headless", "--preset", "figure3", "--generalise"],
    ];
    for args in refused {
        let out = alvis(args, &dir);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    let missing = alvis(&["--headless", "--load", "missing.ron"], &dir);
    assert_eq!(missing.status.code(), Some(2), "a --load is never ignored");
    assert!(stderr(&missing).starts_with("alvis-tui: missing.ron: cannot read"));
    let json = alvis(&["--headless", "--steps", "50", "--json"], &dir);
    assert!(json.status.success(), "{}", stderr(&json));
    let value: serde_json::Value = serde_json::from_str(&stdout(&json)).unwrap();
    assert_eq!(value["total_iterations"], 50);
    names_a_known_simd_level(&value);
}

/// Counters from a file cannot wrap, and records a run could not have made
/// are refused, with or without --allow-edited.
#[test]
fn impossible_counters_are_refused() {
    let dir = temp_dir("counters");
    assert!(
        alvis(&["--headless", "--steps", "3000", "--save", "s.ron"], &dir)
            .status
            .success()
    );
    let good = fs::read_to_string(dir.join("s.ron")).unwrap();
    let run = alvis_tui::sim::store::snapshot::parse(&good, std::path::Path::new("s.ron"), false).unwrap();
    let total = format!("total_iterations: {}", run.total_iterations);
    let first = run.history[0];
    let record = format!("iterations: {},\n            capped: false", first.iterations);
    assert!(good.contains(&record), "{good}");
    let edits = [
        (
            "wrapping.ron",
            good.replace(&total, &format!("total_iterations: {}", u64::MAX)),
        ),
        (
            "over-cap.ron",
            good.replacen(&record, &record.replace(&first.iterations.to_string(), "20000"), 1),
        ),
    ];
    for (name, text) in edits {
        fs::write(dir.join(name), text).unwrap();
        let out = alvis(&["--headless", "--steps", "1", "--load", name, "--allow-edited"], &dir);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", stderr(&out));
        assert!(
            stderr(&out).starts_with(&format!("alvis-tui: {name}: run.")),
            "{}",
            stderr(&out)
        );
    }
}
