//! Seeking in a run of ten million iterations: the worst case re-simulates
//! from the sparse checkpoint before the target, fewer than the spacing
//! (131,072 iterations at this length). Building the run takes a while
//! (ten million iterations, once); `SEEK_ITERATIONS` makes it shorter.

use criterion::{Criterion, criterion_group, criterion_main};

use alvis_tui::app::{Timeline, Trail};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;
use alvis_tui::sim::model::run::journal::{Change, Journal};

fn long_timeline(iterations: u64) -> Timeline {
    let preset = Preset::builtin("paper").unwrap();
    let net = preset.builtin_network().unwrap();
    let run = Run::new(preset, net);
    let mut timeline = Timeline::new(run.clone(), Journal::of(&run));
    let mut ended = Vec::new();
    while timeline.run().total_iterations < iterations {
        if timeline.run().total_iterations == iterations / 2 {
            timeline.change(Change::Set("alvis.k_r=1.2".into())).unwrap();
        }
        timeline.step(&mut ended);
    }
    timeline
}

fn seek(c: &mut Criterion) {
    let iterations = std::env::var("SEEK_ITERATIONS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000_000u64);
    let timeline = long_timeline(iterations);
    eprintln!("{} checkpoints over {iterations} iterations", timeline.checkpoints());
    let mut group = c.benchmark_group("seek");
    group.sample_size(10);
    // Just before a sparse checkpoint: the longest re-simulation.
    let mut t = timeline.clone();
    group.bench_function("worst case, far from the screen", |b| {
        let mut k = 0u64;
        b.iter(|| {
            k = (k + 2_654_435_761) % iterations;
            let target = (k | 0x1_ffff).min(iterations - 1);
            t.seek(target, &mut Trail::default())
        });
    });
    group.bench_function("to now and back to the first iteration", |b| {
        b.iter(|| {
            t.seek(0, &mut Trail::default());
            t.seek(iterations, &mut Trail::default())
        });
    });
    group.finish();
}

criterion_group!(benches, seek);
criterion_main!(benches);
