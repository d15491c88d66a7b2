//! The explorer's worker, unthrottled, against the headless loop on one
//! core: how much of the headless speed survives the history checkpoints,
//! the tally, the state checks and the views. The headless loop is the one
//! `--headless --steps` runs (`Journal::play`, the trail pushed after every
//! iteration); the bare `Run::step` loop is measured too.
//!
//! The three take turns of [`CHUNK`] iterations each, within one process,
//! so that a shared machine's speed, which drifts by tens of percent over
//! seconds, moves all three alike; each is timed over its own turns, by
//! wall clock and by the process's CPU time. The worker is driven as its
//! thread drives it when unthrottled: [`BATCH`] iterations at a time, and a
//! view built whenever a frame's worth of its own time has passed (its
//! channel, one look per batch, is left out). Prints each round's rates and
//! the median ratios over [`ROUNDS`] rounds.

use std::hint::black_box;
use std::time::{Duration, Instant};

use alvis_tui::app::{Options, Speed, Trail, Worker};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;
use alvis_tui::sim::model::run::journal::Journal;

/// Iterations of one loop's turn.
const CHUNK: u64 = 20_480;
/// Turns each loop takes in a round (about a second of each).
const TURNS: u64 = 60;
/// Rounds.
const ROUNDS: usize = 9;
/// The worker's iterations between two looks at its commands, unthrottled.
const BATCH: u32 = 2048;
/// The worker's frame: a view at most this often.
const FRAME: Duration = Duration::from_millis(33);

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

/// Time spent in one loop's turns, by wall clock and CPU.
#[derive(Clone, Copy, Default)]
struct Spent {
    wall: f64,
    cpu: f64,
}

impl Spent {
    /// Run one turn of `turn`, adding its time.
    fn time(&mut self, turn: impl FnOnce()) {
        let (start, cpu) = (Instant::now(), cpu_seconds());
        turn();
        self.wall += start.elapsed().as_secs_f64();
        self.cpu += cpu_seconds() - cpu;
    }

    /// Millions of iterations a second.
    fn rate(self) -> (f64, f64) {
        let n = (CHUNK * TURNS) as f64 / 1e6;
        (n / self.wall, n / self.cpu)
    }
}

/// The unthrottled worker, as its thread steps it.
struct Explorer {
    worker: Worker,
    since_view: Duration,
}

impl Explorer {
    fn new() -> Self {
        let options = Options {
            snapshot_dir: std::env::temp_dir(),
            paused: false,
            speed: Speed::Unthrottled,
            allow_edited: false,
            journal: None,
            record: None,
            named: None,
        };
        Self {
            worker: Worker::new(fresh(), options),
            since_view: FRAME,
        }
    }

    fn turn(&mut self) {
        for _ in 0..CHUNK / u64::from(BATCH) {
            let start = Instant::now();
            self.worker.advance(BATCH);
            self.since_view += start.elapsed();
            if self.since_view >= FRAME {
                black_box(self.worker.view());
                self.since_view = Duration::ZERO;
            }
        }
    }
}

/// One round: the medians' inputs, worker / `--steps` loop and worker /
/// bare loop, by wall clock and by CPU.
fn round(number: usize) -> [f64; 4] {
    let mut bare = fresh();
    let mut steps = fresh();
    let journal = Journal::of(&steps);
    let (mut next, mut trail) = (0, Trail::default());
    let mut explorer = Explorer::new();
    let mut spent = [Spent::default(); 3];
    for _ in 0..TURNS {
        spent[0].time(|| {
            for _ in 0..CHUNK {
                bare.step();
            }
        });
        spent[1].time(|| {
            let until = steps.total_iterations + CHUNK;
            next = journal.play(&mut steps, next, until, &mut |run| trail.push(run.tip()));
        });
        spent[2].time(|| explorer.turn());
    }
    let [bare, steps, worker] = spent.map(Spent::rate);
    println!(
        "round {number}: bare loop {:.3} M/s ({:.3} per CPU-s), --steps loop {:.3} ({:.3}), worker {:.3} ({:.3})",
        bare.0, bare.1, steps.0, steps.1, worker.0, worker.1
    );
    [
        worker.0 / steps.0,
        worker.1 / steps.1,
        worker.0 / bare.0,
        worker.1 / bare.1,
    ]
}

fn main() {
    // `cargo bench` passes harness flags; this benchmark takes none.
    let mut ratios: [Vec<f64>; 4] = Default::default();
    for number in 1..=ROUNDS {
        for (ratios, ratio) in ratios.iter_mut().zip(round(number)) {
            ratios.push(ratio);
        }
    }
    let names = [
        "--steps loop by wall clock",
        "--steps loop by CPU time",
        "bare loop by wall clock",
        "bare loop by CPU time",
    ];
    for (name, ratios) in names.iter().zip(&mut ratios) {
        ratios.sort_by(f64::total_cmp);
        let (low, high) = (ratios[0], ratios[ROUNDS - 1]);
        println!(
            "worker / {name}, median of {ROUNDS}: {:.1}% (rounds {:.1}-{:.1}%)",
            100.0 * ratios[ROUNDS / 2],
            100.0 * low,
            100.0 * high
        );
    }
}
