//! The strength traces behind the pincer's diagnosis (docs/results-pincer.md):
//! for each goal of a few repetitions, the do-be's strength s⁺ and
//! the strongest don't-be's strength s⁻ of the goal posed, when the goal is
//! posed and at their peak during its search, how often the winning
//! don't-be pushes harder than the do-be pulls and how often the arm rests
//! with two joints against their limits, summarised over goal ranges.
//!
//! ```sh
//! cargo run --release --example strength_trace -- pincer 8 300 [--set NAME=VALUE ...]
//! ```
//!
//! Steps 5.2/6.2 grow a strength by p/(1+s) a reinforcement, so n failures
//! of one don't-be raise it to about the s with s + s²/2 = n·p⁻: with the
//! paper's p⁻ = 0.03 a unit reaches the cap 5 after 583 failed iterations.

use alvis_tui::sim::lab::experiment::{Plan, rep_seed};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::{Event, Run};

/// One goal as the trace sees it.
#[derive(Default, Clone, Copy)]
struct Goal {
    iterations: f64,
    capped: f64,
    do_be_at_start: f64,
    dont_be_at_start: f64,
    dont_be_peak: f64,
    saturated: f64,
    push_wins: f64,
    at_limit: f64,
}

impl Goal {
    fn add(&mut self, other: &Goal) {
        self.iterations += other.iterations;
        self.capped += other.capped;
        self.do_be_at_start += other.do_be_at_start;
        self.dont_be_at_start += other.dont_be_at_start;
        self.dont_be_peak += other.dont_be_peak;
        self.saturated += other.saturated;
        self.push_wins += other.push_wins;
        self.at_limit += other.at_limit;
    }
}

/// The strongest don't-be of goal `t`, and the do-be's strength.
fn strengths(run: &Run, t: usize) -> (f64, f64) {
    let dont = run.alvis.dont_bes(t).iter().map(|u| u.strength).fold(0.0, f64::max);
    (run.alvis.do_be[t].strength, dont)
}

/// Run one goal to its end, tracing the strengths of its subnetwork.
fn one_goal(run: &mut Run) -> Goal {
    let t = run.goal as usize;
    let cap = run.preset.alvis.strength_cap;
    let (do_be, dont_be) = strengths(run, t);
    let mut goal = Goal {
        do_be_at_start: do_be,
        dont_be_at_start: dont_be,
        dont_be_peak: dont_be,
        ..Goal::default()
    };
    let (mut pushed, mut pinned) = (0u64, 0u64);
    let (lo, hi) = (run.preset.robot.min_angle(), run.preset.robot.max_angle());
    loop {
        pinned += u64::from(run.arm.theta.iter().filter(|t| **t == lo || **t == hi).count() >= 2);
        let (s_plus, _) = strengths(run, t);
        let winner = run.alvis.dont_bes(t)[run.alvis.winner(t, &run.arm.x)].strength;
        pushed += u64::from(winner > s_plus);
        let event = run.step();
        let (_, s_minus) = strengths(run, t);
        goal.dont_be_peak = goal.dont_be_peak.max(s_minus);
        if let Some(record) = event.ended() {
            goal.iterations = record.iterations as f64;
            goal.capped = f64::from(u8::from(matches!(event, Event::Capped(_))));
            goal.saturated = f64::from(u8::from(goal.dont_be_peak >= cap));
            goal.push_wins = pushed as f64 / goal.iterations;
            goal.at_limit = pinned as f64 / goal.iterations;
            return goal;
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset_name = args.first().map_or("pincer", String::as_str);
    let reps: u32 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(8);
    let goals: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(300);
    let mut preset = Preset::builtin(preset_name).expect("the preset loads");
    let sets = args.iter().skip_while(|a| *a != "--set").skip(1).step_by(2);
    for assignment in sets {
        preset.set(assignment).expect("a valid --set");
    }
    let net = preset.builtin_network().expect("the network loads");
    let plan = Plan {
        reps,
        goals: goals as u32,
        seed: preset.seed,
        threads: 1,
    };
    let ranges = [(1, 1), (2, 10), (11, 50), (51, 100), (101, goals)];
    let mut sums = vec![Goal::default(); ranges.len()];
    let mut keys = vec![(0.0_f64, 0.0_f64); preset.goals.len()];
    for rep in 0..reps {
        let mut p = preset.clone();
        p.seed = rep_seed(&plan, rep);
        let mut run = Run::new(p, net.clone());
        for g in 1..=goals {
            let key = run.goal as usize;
            let goal = one_goal(&mut run);
            keys[key].0 += goal.iterations;
            keys[key].1 += 1.0;
            for (sum, (lo, hi)) in sums.iter_mut().zip(ranges) {
                if (lo..=hi).contains(&g) {
                    sum.add(&goal);
                }
            }
        }
    }
    println!("preset {preset_name}, {reps} repetitions x {goals} goals (means per goal)");
    println!(
        "| goals | iterations | capped | s+ when posed | max s- when posed | max s- peak | searches saturating | iterations pushed harder than pulled | iterations with two joints at a limit |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (sum, (lo, hi)) in sums.iter().zip(ranges).filter(|(_, (lo, _))| *lo <= goals) {
        let n = f64::from(reps) * (hi + 1 - lo) as f64;
        println!(
            "| {lo}-{hi} | {:.0} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
            sum.iterations / n,
            sum.capped / n,
            sum.do_be_at_start / n,
            sum.dont_be_at_start / n,
            sum.dont_be_peak / n,
            sum.saturated / n,
            sum.push_wins / n,
            sum.at_limit / n
        );
    }
    let per_key: Vec<String> = keys
        .iter()
        .zip(&preset.goals.labels)
        .map(|((sum, n), label)| format!("{label}: {:.0}", sum / n.max(1.0)))
        .collect();
    println!("\nmean iterations per goal by key: {}", per_key.join(", "));
}
