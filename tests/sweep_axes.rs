//! Sweep and sensitivity axes take effect or are refused by name: a grid
//! over `seed` or `network` would print rows labelled with values it never
//! ran (every point runs the base seed's repetitions with the one network).

mod common;

use common::{alvis, stderr, temp_dir};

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
        let out = alvis(args, &dir);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}
