//! `alvis-tui sensitivity`: the study's table and chart from the binary, on a
//! plan small enough to run in a second.

use crate::common;

use std::fs;

/// The ratio column of the row that starts with `lead`.
fn ratio_of(table: &str, lead: &str) -> f64 {
    let row = table
        .lines()
        .find(|l| l.starts_with(lead))
        .unwrap_or_else(|| panic!("no row {lead}:\n{table}"));
    row.split('|').map(str::trim).nth(7).unwrap().parse().unwrap()
}

/// The random column (mean over every goal) of the row that starts with `lead`.
fn random_of(table: &str, lead: &str) -> f64 {
    let row = table.lines().find(|l| l.starts_with(lead)).unwrap();
    row.split('|').map(str::trim).nth(6).unwrap().parse().unwrap()
}

#[test]
fn the_study_writes_its_table_and_chart() {
    let dir = common::temp_dir("sensitivity");
    let args = [
        "sensitivity",
        "--around",
        "paper",
        "--vary",
        "alvis.k_r=x0.5,x4",
        "--vary",
        "robot.segment_lengths=x1.25",
        "--reps",
        "3",
        "--goals",
        "30",
        "--out",
        "s.md",
        "--plot",
        "s.svg",
    ];
    let out = common::alvis(&args, &dir);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let table = fs::read_to_string(dir.join("s.md")).unwrap();
    assert_eq!(table, common::stdout(&out), "the table is printed as written");
    // One row per point, each ratio its steady state over the random
    // baseline re-run at that point.
    for lead in [
        "| (base) | x1 |",
        "| `k_r` | x0.5 |",
        "| `k_r` | x4 |",
        "| `segment_lengths` | x1.25 |",
    ] {
        assert!(ratio_of(&table, lead) > 0.0, "{lead}");
    }
    // k_r leaves the random walk alone; a longer trunk does not.
    let base = random_of(&table, "| (base) |");
    assert_eq!(base, random_of(&table, "| `k_r` | x4 |"));
    assert_ne!(base, random_of(&table, "| `segment_lengths` |"));
    // The base's baseline is the random policy's own experiment on the same plan.
    let random = common::alvis(
        &[
            "--headless",
            "--policy",
            "random",
            "--reps",
            "3",
            "--goals",
            "30",
            "--json",
        ],
        &dir,
    );
    let json: serde_json::Value = serde_json::from_slice(&random.stdout).unwrap();
    let mean = json["mean_iterations_per_goal"].as_f64().unwrap();
    assert_eq!(format!("{mean:.1}"), format!("{base:.1}"));
    // The grid over the top two: k_r and the segment lengths, 3 x 2 points.
    assert!(table.contains("Grid over"), "{table}");
    let svg = fs::read_to_string(dir.join("s.svg")).unwrap();
    assert_eq!(svg.matches("<rect x=").count(), 2, "a bar per parameter");
    assert!(svg.contains("around paper"));
}

#[test]
fn bad_studies_are_refused_before_any_work() {
    let dir = common::temp_dir("sensitivity-bad");
    for (args, needle) in [
        (&["sensitivity", "--vary", "alvis.variant=x2"][..], "alvis.variant"),
        (&["sensitivity", "--vary", "alvis.eta=x10"][..], "alvis.eta"),
        (&["sensitivity", "--preset", "fast"][..], "--around"),
        (&["sensitivity", "--around", "nothing-such"][..], "nothing-such"),
    ] {
        let out = common::alvis(args, &dir);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = common::stderr(&out);
        assert!(err.contains(needle) && err.lines().count() == 1, "{args:?}: {err}");
    }
}
