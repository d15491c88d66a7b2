//! How hard each goal is for blind search: the fraction of uniformly random
//! legal joint vectors that satisfy it (docs/results-pincer.md).
//! A random walk needs at least about the inverse of this many iterations
//! however large its steps, so it bounds the random baseline from below.
//!
//! ```sh
//! cargo run --release --example goal_odds -- pincer [--set NAME=VALUE ...]
//! ```

use alvis_tui::sim::model::body::robot::{Angles, JOINTS};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::rng::SimRng;

fn main() {
    const SAMPLES: u32 = 2_000_000;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut preset = Preset::builtin(args.first().map_or("pincer", String::as_str)).expect("the preset loads");
    for assignment in args.iter().skip_while(|a| *a != "--set").skip(1).step_by(2) {
        preset.set(assignment).expect("a valid --set");
    }
    let (robot, pad) = (&preset.robot, &preset.goals);
    let mut hits = vec![0u32; pad.len()];
    let mut rng = SimRng::seed_from(1);
    for _ in 0..SAMPLES {
        let theta = Angles::from_fn(|_, _| rng.uniform(robot.min_angle(), robot.max_angle()));
        let x = robot.forward(&theta);
        for (g, hit) in hits.iter_mut().enumerate() {
            *hit += u32::from(pad.satisfied(g, &x));
        }
    }
    let odds: Vec<String> = hits
        .iter()
        .zip(&pad.labels)
        .map(|(h, label)| format!("{label}: 1 in {:.0}", f64::from(SAMPLES) / f64::from((*h).max(1))))
        .collect();
    let any: u32 = hits.iter().sum();
    println!("{JOINTS} joints, {SAMPLES} random legal configurations");
    println!("{}", odds.join(", "));
    println!(
        "mean over goals: 1 in {:.0}",
        f64::from(SAMPLES) * pad.len() as f64 / f64::from(any.max(1))
    );
}
