//! The paper's claims, checked on the shipped presets.

use crate::common;

use alvis_tui::sim::lab::experiment::{self, Plan};
use alvis_tui::sim::model::agent::policy::Policy;
use alvis_tui::sim::model::net::fk_train::{self, TrainConfig, evaluate, holdout_seed};
use alvis_tui::sim::model::net::net_file::NetworkFile;
use alvis_tui::sim::model::preset::BUILTIN_NETWORKS;
use alvis_tui::sim::model::run::Run;

fn plan(reps: u32, goals: u32) -> Plan {
    Plan {
        reps,
        goals,
        seed: 1,
        threads: 2,
    }
}

#[test]
fn the_shipped_network_is_accurate_to_one_percent_of_the_arm() {
    let (_, text) = BUILTIN_NETWORKS[0];
    let file = NetworkFile::parse(text, "presets/trunk-net.ron".as_ref()).unwrap();
    let accuracy = evaluate(&file.net, &file.robot, holdout_seed(&file.training), 5_000);
    assert!(accuracy.mean_tip_error_fraction < 0.01, "{accuracy:?}");
    // The file's recorded accuracy is the one measured here.
    assert_eq!(accuracy, file.holdout);
}

#[test]
fn training_is_seeded_and_reduces_the_error() {
    let (preset, _) = common::preset("paper");
    let config = TrainConfig {
        steps: 2_000,
        ..TrainConfig::default()
    };
    let a = fk_train::train(&preset.robot, &config, &mut |_| {});
    let b = fk_train::train(&preset.robot, &config, &mut |_| {});
    assert_eq!(a, b);
    let untrained = fk_train::train(
        &preset.robot,
        &TrainConfig {
            steps: 0,
            ..config.clone()
        },
        &mut |_| {},
    );
    let before = evaluate(&untrained, &preset.robot, 9, 500).mean_point_error;
    let after = evaluate(&a, &preset.robot, 9, 500).mean_point_error;
    assert!(after < before / 3.0, "{before} -> {after}");
}

#[test]
fn later_goals_take_fewer_iterations_than_the_first() {
    let (preset, net) = common::preset("paper");
    let outcome = experiment::run(&preset, &net, plan(8, 60), &mut |_, _| {});
    let first = outcome.mean_between(1, 10).mean;
    let last = outcome.mean_between(41, 60).mean;
    assert!(last < 0.8 * first, "first 10 goals {first:.0}, goals 41-60 {last:.0}");
}

/// Figure 7: about 300 against 490 in the paper. The paper preset must reach
/// at most 0.65 of the random baseline, after a rapid decline.
#[test]
fn the_paper_preset_reproduces_figure_7() {
    let (preset, net) = common::preset("paper");
    let outcome = experiment::run(&preset, &net, plan(75, 500), &mut |_, _| {});
    let early = outcome.mean_between(1, 50).mean;
    let steady = outcome.mean_between(101, 500).mean;
    assert!(steady <= 0.65 * preset.random_baseline, "steady {steady:.1}");
    assert!(early > 1.3 * steady, "early {early:.1}, steady {steady:.1}");
}

/// The preset's recorded baseline level is what the random policy measures.
#[test]
fn the_random_baseline_is_calibrated_to_the_paper() {
    let (mut preset, net) = common::preset("paper");
    preset.policy = Policy::Random;
    let outcome = experiment::run(&preset, &net, plan(75, 500), &mut |_, _| {});
    let mean = outcome.mean_between(1, 500).mean;
    assert!((mean - preset.random_baseline).abs() < 0.05, "measured {mean}");
    assert!((mean - 490.0).abs() < 49.0, "the paper's 490 ± 10%: {mean}");
    assert_eq!(outcome.capped_goals(), 0);
}

/// Figure 4 as printed stalls; the named deviation does not.
#[test]
fn the_literal_figure_stalls_and_the_deviation_keeps_searching() {
    let capped = |name: &str| {
        let (mut preset, net) = common::preset(name);
        preset.max_iterations_per_goal = 3_000;
        experiment::run(&preset, &net, plan(4, 10), &mut |_, _| {}).capped_goals()
    };
    assert!(capped("figure4-literal") >= 20, "most of 40 goals should stall");
    assert!(capped("paper") <= 4);
}

/// k_s is shared by every unit of a subnetwork, so it cancels out of the
/// don't-be competition; the do-be's radius never enters the error.
#[test]
fn k_s_changes_radii_only() {
    let (preset, net) = common::preset("paper");
    let mut other = preset.clone();
    other.alvis.k_s = 3.7;
    let mut a = Run::new(preset, net.clone());
    let mut b = Run::new(other, net);
    for _ in 0..20_000 {
        a.step();
        b.step();
    }
    assert_eq!(a.arm, b.arm);
    assert_eq!(a.history, b.history);
    assert_eq!(a.rng, b.rng);
    assert_ne!(a.alvis.dont_be[0].radius, b.alvis.dont_be[0].radius);
}

#[test]
fn the_fast_preset_beats_the_paper_by_far() {
    let (preset, net) = common::preset("fast");
    let outcome = experiment::run(&preset, &net, plan(10, 200), &mut |_, _| {});
    let steady = outcome.mean_between(41, 200).mean;
    assert!(steady < 0.1 * preset.random_baseline, "steady {steady:.1}");
}

#[test]
fn position_units_can_come_from_the_network() {
    let (mut preset, net) = common::preset("paper");
    preset.set("position_source=network").unwrap();
    let mut run = Run::new(preset, net.clone());
    run.run_goals(5);
    assert_eq!(run.arm.x, net.forward(&run.arm.theta).output);
}

/// Ablations, each by its defining behaviour.
mod ablations {
    use super::common;
    use alvis_tui::sim::model::agent::alvis::{Ablation, Alvis};
    use alvis_tui::sim::model::body::robot::Config;
    use alvis_tui::sim::model::run::{Run, body};

    fn strong_units(run: &mut Run) {
        let t = run.goal as usize;
        run.alvis.do_be[t].strength = 2.0;
        run.alvis.do_be[t].w_out = Config::repeat(0.3);
        for i in 0..4 {
            run.alvis.dont_be[t * 4 + i].strength = 3.0;
        }
    }

    #[test]
    fn without_dont_bes_no_repeller_enters_the_error() {
        let mut run = common::run("paper");
        strong_units(&mut run);
        let t = run.goal as usize;
        let winner = run.winner();
        let ablation = Ablation {
            without_dont_bes: true,
            ..Ablation::default()
        };
        let e = run.alvis.error(t, winner, &run.arm.x, ablation);
        let pull = (run.alvis.do_be[t].w_out - run.arm.x) * 2.0;
        assert_eq!(e, pull);
        // With every strength at zero nothing moves: pure attractors cannot search.
        let mut frozen = common::run("paper");
        frozen.preset.alvis.ablation = ablation;
        let start = frozen.arm.clone();
        for _ in 0..500 {
            frozen.step();
        }
        assert!(frozen.history.is_empty() && frozen.arm == start);
    }

    #[test]
    fn without_do_bes_no_attractor_enters_the_error() {
        let mut run = common::run("paper");
        strong_units(&mut run);
        let t = run.goal as usize;
        let winner = run.winner();
        let e = run.alvis.error(
            t,
            winner,
            &run.arm.x,
            Ablation {
                without_do_bes: true,
                ..Ablation::default()
            },
        );
        let push = (run.arm.x - run.alvis.dont_bes(t)[winner].w_out) * 3.0;
        assert_eq!(e, push);
    }

    #[test]
    fn the_exact_jacobian_replaces_the_error_channel() {
        let run = common::run("paper");
        let body = body(&run.preset, &run.net);
        let e = Config::from_fn(|i, _| 0.1 * i as f64 - 0.5);
        let exact = Alvis::joint_error(
            &body,
            &run.arm.theta,
            &e,
            Ablation {
                exact_jacobian: true,
                ..Ablation::default()
            },
        );
        assert_eq!(exact, run.preset.robot.jacobian(&run.arm.theta).tr_mul(&e));
        let learned = Alvis::joint_error(&body, &run.arm.theta, &e, Ablation::default());
        assert_eq!(learned, run.net.input_gradient(&run.net.forward(&run.arm.theta), &e));
        // The trained network's error channel points the same way as the arm's own.
        assert!(exact.dot(&learned) > 0.9 * exact.norm() * learned.norm());
    }

    #[test]
    fn the_comparison_finds_alvis_faster_than_random() {
        use alvis_tui::compare;
        use alvis_tui::sim::lab::experiment::Plan;
        let (mut preset, net) = common::preset("paper");
        // A short bound keeps the frozen ablation from dominating the test's time.
        preset.max_iterations_per_goal = 2_000;
        let rows = compare::run(
            &preset,
            &net,
            Plan {
                reps: 12,
                goals: 120,
                seed: 1,
                threads: 2,
            },
            &mut |_, _, _| {},
        );
        let get = |name: &str| &rows.iter().find(|r| r.name == name).unwrap().summary;
        let (diff, _, differs) = compare::difference(get("random joint changes"), get("ALVIS"));
        assert!(diff > 0.0 && differs, "random minus ALVIS: {diff}");
        assert!(get("ALVIS without don't-bes").capped_goals > 1_000);
        let table = compare::markdown(&rows, true);
        assert_eq!(table.lines().count(), 2 + compare::CONTENDERS.len());
        // The file's table is the same without the machine's rate.
        let file = compare::markdown(&rows, false);
        assert_eq!(file.lines().count(), table.lines().count());
        assert!(table.contains("iterations/s") && !file.contains("iterations/s"));
    }
}

/// The two-handed pincer runs on the same ALVIS, with its own network.
mod pincer {
    use super::common;
    use alvis_tui::sim::model::body::robot::{Kind, Robot};
    use alvis_tui::sim::model::net::fk_train::{evaluate, holdout_seed};
    use alvis_tui::sim::model::net::net_file::NetworkFile;
    use alvis_tui::sim::model::preset::BUILTIN_NETWORKS;
    use alvis_tui::sim::model::run::Run;

    #[test]
    fn its_network_is_accurate_and_refused_for_the_trunk() {
        let (_, text) = BUILTIN_NETWORKS.iter().find(|(n, _)| *n == "pincer-net.ron").unwrap();
        let file = NetworkFile::parse(text, "presets/pincer-net.ron".as_ref()).unwrap();
        assert_eq!(file.robot.kind, Kind::Pincer);
        let accuracy = evaluate(&file.net, &file.robot, holdout_seed(&file.training), 5_000);
        assert!(accuracy.mean_tip_error_fraction < 0.01, "{accuracy:?}");
        let (trunk, _) = common::preset("paper");
        assert!(file.check_robot(&trunk.robot, "x".as_ref()).is_err());
    }

    #[test]
    fn both_hands_move_and_goals_need_both() {
        let mut run = common::run("pincer");
        let start = run.arm.x;
        run.run_goals(3);
        let (a0, f0) = (Robot::point(&start, 0), Robot::point(&start, 5));
        let (a1, f1) = (Robot::point(&run.arm.x, 0), Robot::point(&run.arm.x, 5));
        assert!(a0 != a1 && f0 != f1, "both hands move");
        // Every achieved goal had a in its key and f in the opposite one:
        // replay and check at each achievement.
        let mut replay = common::run("pincer");
        while replay.history.len() < 3 {
            let goal = replay.goal as usize;
            if let alvis_tui::sim::model::run::Event::Achieved(_) = replay.step() {
                let keys = &replay.preset.goals;
                let x = replay.arm.x;
                assert!(keys.region(goal).contains(Robot::point(&x, 0)));
                assert!(keys.region(keys.len() - 1 - goal).contains(Robot::point(&x, 5)));
            }
        }
        assert_eq!(replay.history, run.history);
        let _: &Run = &run;
    }
}

/// The explorer's first minute, headless: the iterations its starting speed
/// allows in 60 s of the default preset, from its seed. The chart's mean
/// line must by then be clearly (a fifth or more) below the random
/// baseline's.
#[test]
fn learning_shows_within_the_first_minute_at_the_default_speed() {
    use alvis_tui::app::{DEFAULT_SPEED, Speed, Tally};
    use alvis_tui::sim::model::preset::DEFAULT_PRESET;
    let Speed::PerSecond(per_second) = DEFAULT_SPEED else {
        panic!("the explorer starts at a speed it can keep");
    };
    let mut run = common::run(DEFAULT_PRESET);
    for _ in 0..u64::from(per_second) * 60 {
        run.step();
    }
    let tally = Tally::of_run(&run);
    let mean = tally.mean().expect("goals ended within the minute");
    let baseline = run.preset.random_baseline;
    assert!(
        mean < 0.8 * baseline,
        "after the first minute's {} iterations the mean is {mean:.0}, the random baseline {baseline:.0}",
        run.total_iterations
    );
    assert!(
        tally.achieved >= 50,
        "{} goals achieved: enough to read a mean",
        tally.achieved
    );
}
