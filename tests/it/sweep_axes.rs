//! Sweep and sensitivity axes take effect or are refused by name: a grid
//! over `seed` or `network` would print rows labelled with values it never
//! ran (every point runs the base seed's repetitions with the one network).

use crate::common;

use common::{stderr, temp_dir};

#[test]
fn axes_that_would_not_vary_the_run_are_refused() {
    let dir = temp_dir("sweep-axes");
    let cases: [(&[&str], &str); 4] = [
        (
            &["sweep", "--grid", "seed=1,2", "--reps", "1", "--goals", "1"],
            "seed: cannot be a grid axis",
        ),
        (
            &[
                "sweep",
                "--grid",
                "network=trunk-net.ron,pincer-net.ron",
                "--reps",
                "1",
                "--goals",
                "1",
            ],
            "network: cannot be a grid axis",
        ),
        (
            &[
                "sweep",
                "--grid",
                "alvis.k_r=1,2",
                "--grid",
                "seed=3",
                "--shard",
                "0/2",
                "--reps",
                "1",
                "--goals",
                "1",
            ],
            "seed: cannot be a grid axis",
        ),
        (
            &["sensitivity", "--vary", "seed=x2", "--reps", "1", "--goals", "1"],
            "seed: cannot be a grid axis",
        ),
    ];
    for (args, expected) in cases {
        let out = common::refused(args, &dir);
        let err = stderr(&out);
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

/// A plan one process cannot hold is refused in one line before any work,
/// never an abort allocating terabytes.
#[test]
fn a_plan_too_large_for_one_process_is_refused() {
    let dir = common::temp_dir("too-large");
    let many = |n: usize, scale: f64| {
        (1..=n)
            .map(|v| format!("{:.7}", v as f64 * scale))
            .collect::<Vec<_>>()
            .join(",")
    };
    let q = format!("alvis.q={}", many(1100, 1e-4));
    let eta = format!("alvis.eta={}", many(1000, 1e-4));
    for args in [
        vec!["--headless", "--reps", "4294967295", "--goals", "1"],
        vec!["--headless", "--reps", "4294967295", "--goals", "1", "--shard", "0/1"],
        vec!["sweep", "--grid", &q, "--grid", &eta, "--reps", "1", "--goals", "1"],
        vec![
            "sweep", "--grid", &q, "--grid", &eta, "--reps", "1", "--goals", "1", "--shard", "0/1",
        ],
    ] {
        common::refused(&args, &dir);
    }
}
