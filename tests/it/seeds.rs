//! `--seeds A..B`: each seed's row is that seed's own run, the pooled row
//! their mean, and ratios are to the random baseline run on the same seed.

use crate::common;

use common::{alvis, stderr, stdout, temp_dir};

fn ok(args: &[&str], dir: &std::path::Path) -> String {
    let out = alvis(args, dir);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    stdout(&out)
}

fn json(args: &[&str], dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&ok(args, dir)).unwrap()
}

const SMALL: [&str; 6] = ["--reps", "3", "--goals", "8", "--threads", "1"];

#[test]
fn each_seeds_row_is_its_own_run_and_the_pooled_row_their_mean() {
    let dir = temp_dir("seeds-experiment");
    let pooled = ok(&[&["--headless", "--seeds", "2..4"], &SMALL[..]].concat(), &dir);
    let mut ratios = Vec::new();
    for seed in ["2", "3", "4"] {
        let run = |policy| {
            json(
                &[
                    &["--headless", "--json", "--seed", seed, "--policy", policy],
                    &SMALL[..],
                ]
                .concat(),
                &dir,
            )
        };
        let (a, r) = (run("alvis"), run("random"));
        let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
        let ratio = f(&a, "steady_iterations_per_goal") / f(&r, "mean_iterations_per_goal");
        let row = format!(
            "| {seed} | {:.1} ± {:.1} | {:.1} ± {:.1} | {ratio:.3} |",
            f(&a, "steady_iterations_per_goal"),
            f(&a, "steady_ci95"),
            f(&r, "mean_iterations_per_goal"),
            f(&r, "mean_ci95")
        );
        assert!(pooled.contains(&row), "{row} in\n{pooled}");
        ratios.push(ratio);
    }
    let mean = ratios.iter().sum::<f64>() / 3.0;
    assert!(pooled.contains(&format!("| **{mean:.3} ± ")), "{mean} in\n{pooled}");
    assert!(pooled.contains("(Student's t, 2 degrees of freedom)"), "{pooled}");
}

/// The ratio column of a generalisation table, row by row.
fn ratio_column(table: &str) -> Vec<String> {
    table
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| targets"))
        .map(|l| l.trim_end_matches(" |").rsplit(" | ").next().unwrap().to_string())
        .collect()
}

#[test]
fn the_generalisation_per_seed_ratios_are_each_seeds_own_table() {
    let dir = temp_dir("seeds-generalise");
    let small = ["--reps", "3", "--goals", "20", "--threads", "1"];
    let pooled = ok(
        &[&["--headless", "--generalise", "--seeds", "1..2"], &small[..]].concat(),
        &dir,
    );
    let per_seed = pooled.split("network / local per seed:").nth(1).unwrap();
    let rows: Vec<Vec<&str>> = per_seed
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| targets"))
        .map(|l| l.trim_end_matches(" |").split(" | ").skip(1).collect())
        .collect();
    for (column, seed) in ["1", "2"].iter().enumerate() {
        let own = ok(
            &[&["--headless", "--generalise", "--seed", seed], &small[..]].concat(),
            &dir,
        );
        let mine: Vec<String> = rows.iter().map(|r| r[column].to_string()).collect();
        assert_eq!(mine, ratio_column(&own), "seed {seed}:\n{pooled}\n{own}");
    }
}

#[test]
fn a_bad_range_or_a_command_without_seeds_is_refused_in_one_line() {
    let dir = temp_dir("seeds-refused");
    for args in [
        &["--headless", "--seeds", "3..1"][..],
        &["--headless", "--seeds", "1..8", "--seed", "2"],
        &["--headless", "--per-key", "--seeds", "1..8", "--plot-keys", "k.svg"],
        &["sweep", "--grid", "alvis.k_r=1", "--seeds", "1..8"],
    ] {
        let out = alvis(args, &dir);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stdout(&out).is_empty(), "{args:?}");
    }
}

/// The "highest / lowest" column of a single run's ranking, per parameter.
fn own_factors(table: &str) -> Vec<(String, String)> {
    table
        .lines()
        .filter(|l| l.starts_with("| `alvis."))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            (cells[1].to_string(), cells[4].to_string())
        })
        .collect()
}

#[test]
fn the_pooled_sensitivity_per_seed_swings_are_each_seeds_own_study() {
    let dir = temp_dir("seeds-sensitivity");
    let study = [
        "--around",
        "paper",
        "--vary",
        "alvis.k_r=x0.5,x2",
        "--vary",
        "alvis.m=1,8",
        "--reps",
        "2",
        "--goals",
        "20",
        "--threads",
        "1",
        "--no-grid",
    ];
    let pooled = ok(&[&["sensitivity", "--seeds", "1..2"], &study[..]].concat(), &dir);
    let per_seed = pooled.split("highest / lowest per seed").nth(1).unwrap();
    let mut means = Vec::new();
    for (column, seed) in ["1", "2"].iter().enumerate() {
        let own = ok(&[&["sensitivity", "--seed", seed], &study[..]].concat(), &dir);
        for (name, factor) in own_factors(&own) {
            let row = per_seed
                .lines()
                .find(|l| l.starts_with(&format!("| {name} |")))
                .unwrap();
            assert_eq!(
                row.split(" | ").nth(1 + column).unwrap().trim_end_matches(" |"),
                factor,
                "seed {seed} {name}:\n{pooled}"
            );
            means.push((name, factor.parse::<f64>().unwrap()));
        }
    }
    // The pooled factor is the mean of the two seeds' own.
    let k_r: Vec<f64> = means
        .iter()
        .filter(|(n, _)| n == "`alvis.k_r`")
        .map(|(_, f)| *f)
        .collect();
    let mean = format!("**{:.2} ± ", f64::midpoint(k_r[0], k_r[1]));
    assert!(pooled.contains(&mean), "{mean} in\n{pooled}");
    for refused in [
        &["sensitivity", "--seeds", "1..2"][..],
        &["sensitivity", "--seeds", "1..2", "--no-grid", "--seed", "3"],
    ] {
        let out = alvis(refused, &dir);
        assert_eq!(out.status.code(), Some(2), "{refused:?}");
        assert_eq!(stderr(&out).lines().count(), 1, "{refused:?}: {}", stderr(&out));
    }
}

/// The timing and machine fields of one summary, for a redaction.
fn redacted(value: &mut serde_json::Value) {
    for field in ["wall_seconds", "iterations_per_second", "simd"] {
        value[field] = serde_json::Value::Null;
    }
}

#[test]
fn the_pooled_json_has_the_pooled_figures_and_each_seeds_own_summaries() {
    let dir = temp_dir("seeds-json");
    let mut value = json(
        &[&["--headless", "--seeds", "2..3", "--json"], &SMALL[..]].concat(),
        &dir,
    );
    for (i, seed) in ["2", "3"].iter().enumerate() {
        for policy in ["alvis", "random"] {
            let args = [
                &["--headless", "--json", "--seed", seed, "--policy", policy],
                &SMALL[..],
            ]
            .concat();
            let (mut own, mut pooled) = (json(&args, &dir), value["per_seed"][i][policy].clone());
            redacted(&mut own);
            redacted(&mut pooled);
            assert_eq!(pooled, own, "seed {seed} {policy}");
        }
    }
    for seed in value["per_seed"].as_array_mut().expect("a list of seeds") {
        seed.as_object_mut()
            .expect("a seed's runs")
            .values_mut()
            .for_each(common::placeholders);
    }
    insta::assert_json_snapshot!(value);
}

/// The `mean` column of a curve CSV.
fn means(csv: &str) -> Vec<f64> {
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn the_pooled_curve_is_the_mean_of_the_seeds_curves_and_is_drawn_with_its_band() {
    let dir = temp_dir("seeds-curve");
    let run = |extra: &[&str]| ok(&[&["--headless"], extra, &SMALL[..]].concat(), &dir);
    let text = run(&["--seeds", "2..3", "--out", "pooled.csv", "--plot", "pooled.svg"]);
    assert!(text.contains("| pooled |"), "{text}");
    run(&["--seed", "2", "--out", "2.csv"]);
    run(&["--seed", "3", "--out", "3.csv"]);
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let (pooled, a, b) = (means(&read("pooled.csv")), means(&read("2.csv")), means(&read("3.csv")));
    assert_eq!(pooled.len(), 8);
    for (g, p) in pooled.iter().enumerate() {
        assert!(
            (p - f64::midpoint(a[g], b[g])).abs() < 0.0011,
            "goal {}: {p} against {} and {}",
            g + 1,
            a[g],
            b[g]
        );
    }
    let low: Vec<f64> = read("pooled.csv")
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    assert!(low.iter().zip(&pooled).any(|(l, m)| l < m), "a band over seeds");
    let svg = read("pooled.svg");
    assert!(
        svg.contains("band: 95% over seeds") && svg.contains("random, same seeds: "),
        "{svg}"
    );
}

#[test]
fn the_pooled_comparison_and_generalisation_write_their_tables_json_and_plots() {
    let dir = temp_dir("seeds-outputs");
    let text = ok(
        &[
            &[
                "--headless",
                "--compare",
                "--seeds",
                "1..2",
                "--out",
                "c.md",
                "--plot",
                "c.svg",
            ],
            &SMALL[..],
        ]
        .concat(),
        &dir,
    );
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    assert!(
        text.contains(&read("c.md")),
        "the written table is the printed one:\n{text}"
    );
    assert!(read("c.svg").contains("2 seeds x 3 runs: ALVIS and its ablations"));
    ok(
        &[
            &["--headless", "--compare", "--seeds", "1..2", "--out", "c.csv"],
            &SMALL[..],
        ]
        .concat(),
        &dir,
    );
    assert_eq!(read("c.csv").lines().count(), 1 + 6, "{}", read("c.csv"));
    let all = json(
        &[&["--headless", "--compare", "--seeds", "1..2", "--json"], &SMALL[..]].concat(),
        &dir,
    );
    let all = all.as_array().unwrap();
    assert_eq!(all.len(), 6);
    let alvis = all.iter().find(|c| c["run"] == "ALVIS").unwrap();
    assert_eq!(alvis["per_seed"].as_array().unwrap().len(), 2);
    assert_eq!(alvis["steady_minus_alvis"]["mean"], 0.0);
    let small = ["--reps", "3", "--goals", "20", "--threads", "1"];
    let generalise = |extra: &[&str]| {
        ok(
            &[&["--headless", "--generalise", "--seeds", "1..2"], extra, &small[..]].concat(),
            &dir,
        )
    };
    let text = generalise(&["--out", "g.md", "--plot", "g.svg"]);
    assert!(
        text.contains(&read("g.md")) && read("g.md").starts_with("| targets |"),
        "{text}"
    );
    assert!(read("g.svg").contains("95% intervals over seeds"));
    let value: serde_json::Value = serde_json::from_str(&generalise(&["--json"])).unwrap();
    let rows = value["pooled"].as_array().unwrap();
    assert_eq!(rows[0]["network_over_local_per_seed"].as_array().unwrap().len(), 2);
    assert_eq!(value["per_seed"][1]["seed"], 2);
}

#[test]
fn the_pooled_edge_tables_are_the_mean_of_each_seeds_per_key_report() {
    let dir = temp_dir("seeds-edge");
    let small = ["--reps", "3", "--goals", "30", "--threads", "1"];
    let pooled = ok(
        &[
            &["--headless", "--compare", "--contenders", "edge", "--seeds", "1..2"],
            &small[..],
        ]
        .concat(),
        &dir,
    );
    let reports = per_key_reports(&small, &dir);
    let mean = |f: &dyn Fn(&serde_json::Value) -> f64| f64::midpoint(f(&reports[0]), f(&reports[1]));
    let all = |field: &'static str| move |r: &serde_json::Value| r["all"][field].as_f64().unwrap();
    let row = pooled
        .lines()
        .find(|l| l.starts_with("| ALVIS | ") && l.contains('%'))
        .unwrap();
    let cells: Vec<&str> = row.split(" | ").collect();
    assert!(
        cells[4].starts_with(&format!("{:.2} ± ", mean(&all("depth_when_posed")))),
        "{row}"
    );
    assert!(
        cells[5].starts_with(&format!("{:.1}% ± ", 100.0 * mean(&all("posed_on_edge")))),
        "{row}"
    );
    // Key "5", ALVIS's column: steady time per goal pooled.
    let key = |r: &serde_json::Value| r["keys"][4]["steady_iterations_per_goal"].as_f64().unwrap();
    let five = pooled.lines().find(|l| l.starts_with("| 5 | ")).unwrap();
    assert!(five.starts_with(&format!("| 5 | {:.1} ± ", mean(&key))), "{five}");
}

/// `--per-key --json` on seeds 1 and 2 alone, each with `small`'s size.
fn per_key_reports(small: &[&str], dir: &std::path::Path) -> Vec<serde_json::Value> {
    ["1", "2"]
        .iter()
        .map(|seed| {
            json(
                &[&["--headless", "--per-key", "--json", "--seed", seed], small].concat(),
                dir,
            )
        })
        .collect()
}

#[test]
fn the_pooled_per_key_report_is_the_mean_of_each_seeds_own() {
    let dir = temp_dir("seeds-per-key");
    let small = ["--reps", "3", "--goals", "30", "--threads", "1"];
    let base = ["--headless", "--per-key", "--seeds", "1..2"];
    let pooled = json(&[&base[..], &["--json", "--out", "k.csv"], &small[..]].concat(), &dir);
    let own = per_key_reports(&small, &dir);
    for (i, report) in own.iter().enumerate() {
        assert_eq!(&pooled["per_seed"][i]["keys"], &report["keys"], "seed {}", i + 1);
    }
    let keys = pooled["pooled"].as_array().unwrap();
    assert_eq!(keys.len(), 13);
    assert_eq!(keys[12]["label"], "all");
    for (field, key) in [
        ("depth_when_posed", 12),
        ("steady_iterations_per_goal", 4),
        ("median", 0),
    ] {
        let of = |r: &serde_json::Value| {
            if key == 12 {
                r["all"][field].as_f64()
            } else {
                r["keys"][key][field].as_f64()
            }
        };
        let mean = f64::midpoint(of(&own[0]).unwrap(), of(&own[1]).unwrap());
        assert_eq!(keys[key][field]["mean"].as_f64().unwrap(), mean, "{field} of key {key}");
    }
    let csv = std::fs::read_to_string(dir.join("k.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 13, "{csv}");
    let text = ok(&[&base[..], &small[..]].concat(), &dir);
    assert!(
        text.contains("| all | ") && text.contains("(Student's t, 1 degree of freedom)"),
        "{text}"
    );
}
