//! The batched runner against the scalar loop, one core: repetition-
//! iterations per second for the `paper` preset at 75 repetitions (the
//! issue's target: at least 5 M/s), and for `figure4-literal`, whose
//! per-iteration time should stay within 1.2x of `paper`'s.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

use alvis_tui::sim::lab::experiment::{self, Plan};
use alvis_tui::sim::model::preset::Preset;

/// Goals per repetition: enough for the learned regime, short enough for a
/// benchmark sample.
const GOALS: u32 = 40;

fn one_core(c: &mut Criterion) {
    let mut group = c.benchmark_group("batched");
    group.sample_size(10);
    for name in ["paper", "figure4-literal"] {
        let preset = Preset::builtin(name).unwrap();
        let net = preset.builtin_network().unwrap();
        let plan = Plan {
            reps: 75,
            goals: GOALS,
            seed: 1,
            threads: 1,
        };
        let iterations = experiment::run(&preset, &net, plan, &mut |_, _| {}).total_iterations;
        group.throughput(Throughput::Elements(iterations));
        group.bench_function(format!("{name}_75_reps_one_core"), |b| {
            b.iter(|| experiment::run(&preset, &net, plan, &mut |_, _| {}));
        });
    }
    group.finish();
}

criterion_group!(benches, one_core);
criterion_main!(benches);
