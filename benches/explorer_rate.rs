//! The explorer's worker, unthrottled, against the headless loop on one
//! core: how much of the headless speed survives the view publishing, the
//! history checkpoints and the tally. The headless loop is the one
//! `--headless --steps` runs (`Journal::play`, the trail pushed after every
//! iteration); the bare `Run::step` loop is measured too. Prints the rates
//! in each of [`ROUNDS`] rounds, the three measured back to back, and the
//! median ratios: by wall clock, and by the process's CPU time (which a
//! neighbour's load on a shared machine leaves alone: the worker's own cost
//! is what this measures).

use std::sync::mpsc;
use std::time::{Duration, Instant};

use alvis_tui::app::{Command, Options, Speed, Trail, Update, Worker};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;
use alvis_tui::sim::model::run::journal::Journal;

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

/// The rates of `step`, called for 4,096 iterations at a time, over
/// [`SECONDS`].
fn loop_rate(mut step: impl FnMut(&mut Run), mut run: Run) -> Rates {
    let (start, cpu) = (Instant::now(), cpu_seconds());
    while start.elapsed().as_secs_f64() < SECONDS {
        step(&mut run);
    }
    let n = run.total_iterations as f64;
    Rates {
        wall: n / start.elapsed().as_secs_f64(),
        cpu: n / (cpu_seconds() - cpu),
    }
}

/// `--headless --steps`'s loop.
fn steps_rate() -> Rates {
    let run = fresh();
    let journal = Journal::of(&run);
    let (mut next, mut trail) = (0, Trail::default());
    loop_rate(
        move |run| {
            let until = run.total_iterations + 4096;
            next = journal.play(run, next, until, &mut |run| trail.push(run.tip()));
        },
        run,
    )
}

/// The bare simulation.
fn bare_rate() -> Rates {
    loop_rate(
        |run| {
            for _ in 0..4096 {
                run.step();
            }
        },
        fresh(),
    )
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
    let mut ratios: [Vec<f64>; 4] = Default::default();
    for round in 1..=ROUNDS {
        let (steps, bare, worker) = (steps_rate(), bare_rate(), worker_rate());
        for (ratios, ratio) in ratios.iter_mut().zip([
            worker.wall / steps.wall,
            worker.cpu / steps.cpu,
            worker.wall / bare.wall,
            worker.cpu / bare.cpu,
        ]) {
            ratios.push(ratio);
        }
        println!(
            "round {round}: --steps loop {:.3} M/s ({:.3} per CPU-s), bare loop {:.3} M/s ({:.3}), worker {:.3} M/s ({:.3})",
            steps.wall / 1e6,
            steps.cpu / 1e6,
            bare.wall / 1e6,
            bare.cpu / 1e6,
            worker.wall / 1e6,
            worker.cpu / 1e6,
        );
    }
    let names = [
        "--steps loop by wall clock",
        "--steps loop by CPU time",
        "bare loop by wall clock",
        "bare loop by CPU time",
    ];
    for (name, ratios) in names.iter().zip(&mut ratios) {
        ratios.sort_by(f64::total_cmp);
        println!(
            "worker / {name}, median of {ROUNDS}: {:.1}%",
            100.0 * ratios[ROUNDS / 2]
        );
    }
}
