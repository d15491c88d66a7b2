//! The paper's Figure 7 experiment, 75 repetitions x 500 goals, on all cores.

use criterion::{Criterion, criterion_group, criterion_main};

use alvis_tui::sim::lab::experiment::{self, Plan};
use alvis_tui::sim::model::preset::Preset;

fn figure7(c: &mut Criterion) {
    let preset = Preset::builtin("paper").unwrap();
    let net = preset.builtin_network().unwrap();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get() as u32);
    let plan = Plan {
        reps: 75,
        goals: 500,
        seed: 1,
        threads,
    };
    let mut group = c.benchmark_group("experiment");
    group.sample_size(10);
    group.bench_function("paper_75x500", |b| {
        b.iter(|| experiment::run(&preset, &net, plan, &mut |_, _| {}));
    });
    group.finish();
}

criterion_group!(benches, figure7);
criterion_main!(benches);
