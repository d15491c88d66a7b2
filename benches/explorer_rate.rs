//! The explorer's worker, unthrottled, against the bare simulation on one
//! core: how much of the headless speed survives the view publishing, the
//! history checkpoints and the trail. Prints both rates and their ratio.

use std::sync::mpsc;
use std::time::{Duration, Instant};

use alvis_tui::app::{Command, Options, Speed, Update, Worker};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;

const SECONDS: f64 = 3.0;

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
    let mut last = 0;
    // The UI side: take every view as the explorer would, ~30 times a second.
    while start.elapsed().as_secs_f64() < SECONDS {
        std::thread::sleep(Duration::from_millis(33));
        for update in updates.try_iter() {
            if let Update::View(view) = update {
                last = view.alvis().map_or(last, |a| a.total_iterations);
            }
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    commands.send(Command::Quit).unwrap();
    handle.join().unwrap();
    last as f64 / elapsed
}

fn main() {
    // `cargo bench` passes harness flags; this benchmark takes none.
    let headless = headless_rate();
    let worker = worker_rate();
    println!("headless, one core:      {:.3} M iterations/s", headless / 1e6);
    println!("explorer worker, max:    {:.3} M iterations/s", worker / 1e6);
    println!("worker / headless:       {:.1}%", 100.0 * worker / headless);
}
