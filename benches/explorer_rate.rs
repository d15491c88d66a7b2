//! The explorer's worker, unthrottled, against the bare simulation on one
//! core: how much of the headless speed survives the view publishing, the
//! history checkpoints and the trail. Prints both rates and their ratio in
//! each of [`ROUNDS`] rounds, the two measured back to back, and the median
//! ratios: by wall clock, and by the process's CPU time (which a
//! neighbour's load on a shared machine leaves alone: the worker's own cost
//! is what this measures).

use std::sync::mpsc;
use std::time::{Duration, Instant};

use alvis_tui::app::{Command, Options, Speed, Update, Worker};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;

const SECONDS: f64 = 2.0;

/// Rounds of the two measurements.
const ROUNDS: usize = 7;

fn fresh() -> Run {
    let preset = Preset::builtin("paper").unwrap();
    let net = preset.builtin_network().unwrap();
    Run::new(preset, net)
}

/// The process's CPU time so far, in seconds.
fn cpu_seconds() -> f64 {
    let t = rustix::time::clock_gettime(rustix::time::ClockId::ProcessCPUTime);
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

/// Iterations per second of wall clock and per second of CPU time.
#[derive(Clone, Copy)]
struct Rates {
    wall: f64,
    cpu: f64,
}

fn headless_rate() -> Rates {
    let mut run = fresh();
    let (start, cpu) = (Instant::now(), cpu_seconds());
    while start.elapsed().as_secs_f64() < SECONDS {
        for _ in 0..4096 {
            run.step();
        }
    }
    let n = run.total_iterations as f64;
    Rates {
        wall: n / start.elapsed().as_secs_f64(),
        cpu: n / (cpu_seconds() - cpu),
    }
}

fn worker_rate() -> Rates {
    let worker = Worker::new(
        fresh(),
        Options {
            snapshot_dir: std::env::temp_dir(),
            paused: false,
            speed: Speed::Unthrottled,
            allow_edited: false,
            journal: None,
            record: None,
            named: None,
        },
    );
    let (commands, command_rx) = mpsc::channel();
    let (update_tx, updates) = mpsc::channel();
    let handle = std::thread::spawn(move || worker.serve(&command_rx, &update_tx));
    let start = Instant::now();
    // The rate between the first view and the last, each stamped as it
    // arrives: a view is up to a frame old when read, and that lag cancels.
    let mut first: Option<(Instant, f64, u64)> = None;
    let mut last: Option<(Instant, f64, u64)> = None;
    while start.elapsed().as_secs_f64() < SECONDS {
        if let Ok(Update::View(view)) = updates.recv_timeout(Duration::from_millis(100)) {
            let seen = (
                Instant::now(),
                cpu_seconds(),
                view.alvis().map_or(0, |a| a.total_iterations),
            );
            first.get_or_insert(seen);
            last = Some(seen);
        }
    }
    commands.send(Command::Quit).unwrap();
    handle.join().unwrap();
    let ((t0, c0, i0), (t1, c1, i1)) = (first.expect("views came"), last.expect("views came"));
    let n = (i1 - i0) as f64;
    Rates {
        wall: n / (t1 - t0).as_secs_f64(),
        cpu: n / (c1 - c0),
    }
}

fn main() {
    // `cargo bench` passes harness flags; this benchmark takes none.
    let (mut wall, mut cpu) = (Vec::new(), Vec::new());
    for round in 1..=ROUNDS {
        let (headless, worker) = (headless_rate(), worker_rate());
        wall.push(worker.wall / headless.wall);
        cpu.push(worker.cpu / headless.cpu);
        println!(
            "round {round}: headless {:.3} M/s ({:.3} per CPU-s), worker {:.3} M/s ({:.3} per CPU-s)",
            headless.wall / 1e6,
            headless.cpu / 1e6,
            worker.wall / 1e6,
            worker.cpu / 1e6,
        );
    }
    for (name, ratios) in [("wall clock", &mut wall), ("CPU time", &mut cpu)] {
        ratios.sort_by(f64::total_cmp);
        println!(
            "worker / headless by {name}, median of {ROUNDS}: {:.1}%",
            100.0 * ratios[ROUNDS / 2]
        );
    }
}
