//! The lock-step kernels against the scalar code they repeat, per
//! repetition-iteration: the network's error channel (forward pass and e(X)
//! back to e(θ)) and the trunk's kinematics.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

use alvis_tui::sim::lab::lanes::kinematics::{TrunkForward, Trunks};
use alvis_tui::sim::lab::lanes::net::JointError;
use alvis_tui::sim::lab::lanes::{LANES, Wide};
use alvis_tui::sim::model::body::robot::{Angles, COORDS, Config, JOINTS};
use alvis_tui::sim::model::net::fk_net::HIDDEN;
use alvis_tui::sim::model::preset::Preset;

fn kernels(c: &mut Criterion) {
    let preset = Preset::builtin("paper").unwrap();
    let net = preset.builtin_network().unwrap();
    let theta: [Wide; JOINTS] =
        std::array::from_fn(|j| std::array::from_fn(|l| 0.4 + 0.3 * j as f64 + 0.05 * l as f64));
    let error: [Wide; COORDS] =
        std::array::from_fn(|k| std::array::from_fn(|l| 0.01 * (k as f64 - 6.0) + 0.001 * l as f64));
    let mut trunks = Trunks::default();
    for l in 0..LANES {
        trunks.set(l, &preset.robot);
    }
    let arch = pulp::Arch::new();
    let (mut e_theta, mut delta, mut x) = ([[0.0; LANES]; JOINTS], [[0.0; LANES]; HIDDEN], [[0.0; LANES]; COORDS]);
    let one = Angles::new(0.4, 0.7, 1.0, 1.3, 1.6);
    let e = Config::from_fn(|k, _| 0.01 * (k as f64 - 6.0));
    let mut group = c.benchmark_group("lanes");
    group.throughput(Throughput::Elements(LANES as u64));
    group.bench_function("error_channel", |b| {
        b.iter(|| {
            arch.dispatch(JointError {
                net: &net,
                theta: std::hint::black_box(&theta),
                error: &error,
                delta: &mut delta,
                out: &mut e_theta,
            });
        });
    });
    group.bench_function("trunk_kinematics", |b| {
        b.iter(|| {
            arch.dispatch(TrunkForward {
                trunks: &trunks,
                theta: std::hint::black_box(&theta),
                out: &mut x,
            });
        });
    });
    group.throughput(Throughput::Elements(1));
    group.bench_function("scalar_error_channel", |b| {
        b.iter(|| net.input_gradient(&net.forward(std::hint::black_box(&one)), &e));
    });
    group.bench_function("scalar_trunk_kinematics", |b| {
        b.iter(|| preset.robot.forward(std::hint::black_box(&one)));
    });
    group.finish();
}

criterion_group!(benches, kernels);
criterion_main!(benches);
