//! The explorer's worker, unthrottled, against the bare simulation on one
//! core: how much of the headless speed survives the view publishing, the
//! history checkpoints and the trail. Prints both rates and their ratio in
//! each of [`ROUNDS`] rounds, the two measured back to back so that a
//! neighbour's load on a shared machine falls on both alike, and the median
//! ratio.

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

fn headless_rate() -> f64 {
    let mut run = fresh();
    let start = Instant::now();
    while start.elapsed().as_secs_f64() < SECONDS {
        for _ in 0..4096 {
            run.step();
        }
    }
    run.total_iterations as f64 / start.elapsed().as_secs_f64()
}

fn worker_rate() -> f64 {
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
    let mut first: Option<(Instant, u64)> = None;
    let mut last: Option<(Instant, u64)> = None;
    while start.elapsed().as_secs_f64() < SECONDS {
        if let Ok(Update::View(view)) = updates.recv_timeout(Duration::from_millis(100)) {
            let seen = (Instant::now(), view.alvis().map_or(0, |a| a.total_iterations));
            first.get_or_insert(seen);
            last = Some(seen);
        }
    }
    commands.send(Command::Quit).unwrap();
    handle.join().unwrap();
    let ((t0, i0), (t1, i1)) = (first.expect("views came"), last.expect("views came"));
    (i1 - i0) as f64 / (t1 - t0).as_secs_f64()
}

fn main() {
    // `cargo bench` passes harness flags; this benchmark takes none.
    let mut ratios = Vec::new();
    for round in 1..=ROUNDS {
        let headless = headless_rate();
        let worker = worker_rate();
        ratios.push(worker / headless);
        println!(
            "round {round}: headless {:.3} M/s, worker {:.3} M/s, {:.1}%",
            headless / 1e6,
            worker / 1e6,
            100.0 * worker / headless
        );
    }
    ratios.sort_by(f64::total_cmp);
    println!(
        "worker / headless, median of {ROUNDS}: {:.1}%",
        100.0 * ratios[ROUNDS / 2]
    );
}
