//! One iteration of each policy, and training the network to 1% accuracy.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};

use alvis_tui::sim::model::agent::policy::Policy;
use alvis_tui::sim::model::net::fk_train::{self, TrainConfig};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;

fn warm_run(policy: Policy) -> Run {
    let mut preset = Preset::builtin("paper").unwrap();
    let net = preset.builtin_network().unwrap();
    preset.policy = policy;
    let mut run = Run::new(preset, net);
    // Past the first goals, where the units carry real strengths.
    run.run_goals(50);
    run
}

fn iteration(c: &mut Criterion) {
    let mut group = c.benchmark_group("iteration");
    group.throughput(Throughput::Elements(1));
    for policy in [Policy::Alvis, Policy::Random] {
        let mut run = warm_run(policy);
        group.bench_function(policy.name(), |b| b.iter(|| run.step()));
    }
    group.finish();
}

fn training(c: &mut Criterion) {
    let preset = Preset::builtin("paper").unwrap();
    let mut group = c.benchmark_group("training");
    group.sample_size(10);
    group.bench_function("to_the_shipped_accuracy", |b| {
        b.iter_batched(
            TrainConfig::default,
            |config| fk_train::train(&preset.robot, &config, &mut |_| {}),
            BatchSize::PerIteration,
        );
    });
    group.finish();
}

criterion_group!(benches, iteration, training);
criterion_main!(benches);
