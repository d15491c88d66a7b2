//! The paper's Figure 7 experiment: many independent repetitions, each run
//! from a fresh network until a number of goals have been achieved, and the
//! time-per-goal averaged over repetitions.
//!
//! Repetition `i` runs with seed `derive_seed(seed, i)` and its result is
//! stored at index `i`, so the outcome does not depend on how many threads run
//! or which thread ran which repetition.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use crate::sim::lab::handoff::Handoff;
use crate::sim::lab::lanes::batch::{Batch, Slot};
use crate::sim::lab::pool::{self, Stop};
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::model::rng::derive_seed;
use crate::sim::model::run::{GoalRecord, Run};

/// What to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Plan {
    /// Independent repetitions (the paper: 75).
    pub reps: u32,
    /// Goals per repetition (the paper: 500).
    pub goals: u32,
    /// Base seed; repetition seeds derive from it.
    pub seed: u64,
    /// Worker threads.
    pub threads: u32,
}

/// Everything an experiment produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The plan that ran (with the number of threads that did run it).
    pub plan: Plan,
    /// Per repetition, every goal's record, in order.
    pub runs: Vec<Vec<GoalRecord>>,
    /// Iterations over all repetitions.
    pub total_iterations: u64,
    /// Wall-clock time, from the start of the work to the end of the last
    /// repetition.
    pub wall: Duration,
}

/// Worker threads: those asked for, or every core.
pub fn threads(requested: Option<u32>) -> u32 {
    requested.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get() as u32))
}

/// The most units (repetitions, or grid points' repetitions) one process
/// runs at once: each holds its preset and its goal records until the plan
/// ends, so a larger plan is refused and sharded instead.
pub const MOST_HELD: u32 = 1 << 20;

/// The repetition seed of a plan.
pub fn rep_seed(plan: &Plan, rep: u32) -> u64 {
    derive_seed(plan.seed, u64::from(rep))
}

/// Run one repetition to completion, alone, through the scalar loop (the
/// reference the lock-step lanes are tested against).
pub fn run_rep(preset: &Preset, net: &FkNet, plan: &Plan, rep: u32) -> Run {
    let mut preset = preset.clone();
    preset.seed = rep_seed(plan, rep);
    let mut run = Run::new(preset, net.clone());
    run.run_goals(plan.goals as usize);
    run
}

/// One repetition's goal records and iteration count.
pub type RepResult = (Vec<GoalRecord>, u64);

/// What a set of repetitions produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Ran {
    /// Per job, in job order.
    pub results: Vec<RepResult>,
    /// The worker threads that ran (at least one: the caller).
    pub threads: u32,
    /// From the start of the work to the end of the last repetition.
    pub wall: Duration,
}

/// What a repetition keeps besides its records: for each goal that ended,
/// what `watch` reads of the run just after (the per-key report reads the
/// goal's do-be there).
pub type Watch<'a, T> = &'a (dyn Fn(&Run) -> T + Sync);

/// One repetition's result and what was watched of it.
type Watched<T> = (RepResult, Vec<T>);

/// A run passed between workers, with its job and what was watched of it.
type Passed<T> = (Slot, Vec<T>);

/// What the workers share: the next job, progress, the results by job, and
/// the runs passed on at the end.
struct Shared<T> {
    next: AtomicUsize,
    goals_done: AtomicU64,
    results: Mutex<Vec<Option<Watched<T>>>>,
    handoff: Handoff<Passed<T>>,
}

/// One worker: repetitions in lock-step, a finished lane taking the next
/// repetition, until none is left (or another worker has panicked); then
/// half its runs to a worker left without any, or runs from one
/// ([`Handoff`]).
fn lock_step<T: Send>(
    jobs: &[Preset],
    net: &FkNet,
    (goals, watch): (u32, Watch<'_, T>),
    shared: &Shared<T>,
    stop: &Stop,
) {
    let mut batch = Batch::new(net);
    let mut watched: BTreeMap<usize, Vec<T>> = BTreeMap::new();
    let mut more = true;
    shared.handoff.join();
    loop {
        while let (true, Some(lane)) = (more, batch.free_lane()) {
            let job = shared.next.fetch_add(1, Ordering::Relaxed);
            match jobs.get(job) {
                Some(preset) => batch.insert(lane, job, Run::new(preset.clone(), net.clone())),
                None => more = false,
            }
        }
        if batch.is_empty() && !stop.requested() {
            let Some(passed) = shared.handoff.wait(stop) else {
                return;
            };
            for (slot, kept) in passed {
                let lane = batch.free_lane().expect("at most half a batch is passed");
                watched.insert(slot.job, kept);
                batch.insert(lane, slot.job, slot.run);
            }
        }
        if stop.requested() {
            return;
        }
        let ended = batch.step();
        if ended > 0 {
            shared.goals_done.fetch_add(u64::from(ended), Ordering::Relaxed);
            for slot in batch.ended() {
                let kept = watched.entry(slot.job).or_default();
                if kept.len() < slot.run.history.len() {
                    kept.push(watch(&slot.run));
                }
            }
        }
        for slot in batch.take(|run| run.history.len() >= goals as usize) {
            let kept = watched.remove(&slot.job).unwrap_or_default();
            let mut results = shared.results.lock().unwrap_or_else(PoisonError::into_inner);
            results[slot.job] = Some(((slot.run.history, slot.run.total_iterations), kept));
        }
        if !more && shared.handoff.wanted() {
            pass_half(&mut batch, &mut watched, &shared.handoff);
        }
    }
}

/// Half the runs of `batch` (rounded down) offered to a waiting worker,
/// taken back if none waits any more.
fn pass_half<T>(batch: &mut Batch, watched: &mut BTreeMap<usize, Vec<T>>, handoff: &Handoff<Passed<T>>) {
    let left = std::cell::Cell::new(batch.len() / 2);
    if left.get() == 0 {
        return;
    }
    let taken = batch.take(|_| left.replace(left.get().saturating_sub(1)) > 0);
    let passed = taken.into_iter().map(|slot| {
        let kept = watched.remove(&slot.job).unwrap_or_default();
        (slot, kept)
    });
    if let Some(back) = handoff.offer(passed.collect()) {
        for (slot, kept) in back {
            let lane = batch.free_lane().expect("the lanes just freed");
            watched.insert(slot.job, kept);
            batch.insert(lane, slot.job, slot.run);
        }
    }
}

/// Run every job (a preset with its repetition's seed) for `goals` goals on
/// up to `threads` threads, each advancing its repetitions in lock-step
/// lanes. `tick(goals_done, goals_total)` is called from the calling thread a
/// few times a second and once at the end.
pub fn run_jobs(jobs: &[Preset], net: &FkNet, goals: u32, threads: u32, tick: &mut dyn FnMut(u64, u64)) -> Ran {
    run_jobs_watching(jobs, net, (goals, &|_| ()), threads, tick).0
}

/// [`run_jobs`], keeping besides each repetition's records what `watch`
/// reads after each of its goals ended, in goal order.
pub fn run_jobs_watching<T: Send>(
    jobs: &[Preset],
    net: &FkNet,
    (goals, watch): (u32, Watch<'_, T>),
    threads: u32,
    tick: &mut dyn FnMut(u64, u64),
) -> (Ran, Vec<Vec<T>>) {
    let start = Instant::now();
    let shared = Shared {
        next: AtomicUsize::new(0),
        goals_done: AtomicU64::new(0),
        results: Mutex::new((0..jobs.len()).map(|_| None).collect()),
        handoff: Handoff::default(),
    };
    let total = jobs.len() as u64 * u64::from(goals);
    let threads = pool::run(
        threads.clamp(1, (jobs.len() as u32).max(1)),
        &|stop| lock_step(jobs, net, (goals, watch), &shared, stop),
        &mut || tick(shared.goals_done.load(Ordering::Relaxed).min(total), total),
    );
    let wall = start.elapsed();
    let results = shared.results.into_inner().unwrap_or_else(PoisonError::into_inner);
    let (results, watched) = results.into_iter().flatten().unzip();
    let ran = Ran {
        results,
        threads: threads.max(1),
        wall,
    };
    (ran, watched)
}

/// The jobs of a plan: `preset` with each repetition's seed.
pub fn jobs(preset: &Preset, plan: &Plan) -> Vec<Preset> {
    (0..plan.reps).map(|rep| job(preset, plan, rep)).collect()
}

/// Repetition `rep` of `preset` under `plan`: the preset with its seed.
pub fn job(preset: &Preset, plan: &Plan, rep: u32) -> Preset {
    Preset {
        seed: rep_seed(plan, rep),
        ..preset.clone()
    }
}

/// Run the plan on `plan.threads` threads (see [`run_jobs`]).
pub fn run(preset: &Preset, net: &FkNet, plan: Plan, tick: &mut dyn FnMut(u64, u64)) -> Outcome {
    let ran = run_jobs(&jobs(preset, &plan), net, plan.goals, plan.threads, tick);
    Outcome::new(plan, ran)
}

/// Mean and 95% confidence half-width of a sample.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Estimate {
    /// Sample mean.
    pub mean: f64,
    /// 1.96 standard errors.
    pub ci95: f64,
}

/// Mean and normal-approximation 95% half-width.
pub fn estimate(values: &[f64]) -> Estimate {
    let n = values.len() as f64;
    if values.is_empty() {
        return Estimate {
            mean: f64::NAN,
            ci95: f64::NAN,
        };
    }
    let mean = values.iter().sum::<f64>() / n;
    let var = if values.len() > 1 {
        values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Estimate {
        mean,
        ci95: 1.96 * (var / n).sqrt(),
    }
}

impl Outcome {
    /// The outcome of a plan's repetitions, in repetition order.
    pub fn new(plan: Plan, ran: Ran) -> Self {
        let (runs, iterations): (Vec<_>, Vec<u64>) = ran.results.into_iter().unzip();
        Self {
            plan: Plan {
                threads: ran.threads,
                ..plan
            },
            runs,
            total_iterations: iterations.iter().sum(),
            wall: ran.wall,
        }
    }

    /// The first goal (one-based) of the steady state: after the first fifth
    /// of the goals, so goals 101-500 of the paper's 500.
    pub fn steady_from(&self) -> u32 {
        self.plan.goals / 5 + 1
    }

    /// Per goal number, the mean time over repetitions with its 95% band.
    pub fn curve(&self) -> Vec<Estimate> {
        (0..self.plan.goals as usize)
            .map(|g| estimate(&self.runs.iter().map(|r| r[g].iterations as f64).collect::<Vec<_>>()))
            .collect()
    }

    /// The curve averaged over consecutive bins of `width` goals.
    pub fn binned(&self, width: u32) -> Vec<(u32, Estimate)> {
        let width = width.max(1) as usize;
        (0..self.plan.goals as usize)
            .step_by(width)
            .map(|start| {
                let end = (start + width).min(self.plan.goals as usize);
                let per_rep: Vec<f64> = self
                    .runs
                    .iter()
                    .map(|r| r[start..end].iter().map(|g| g.iterations as f64).sum::<f64>() / (end - start) as f64)
                    .collect();
                (end as u32, estimate(&per_rep))
            })
            .collect()
    }

    /// Mean iterations per goal over goals `from..=to` (one-based), with a 95%
    /// band over repetitions.
    pub fn mean_between(&self, from: u32, to: u32) -> Estimate {
        let (a, b) = ((from.max(1) - 1) as usize, (to as usize).min(self.plan.goals as usize));
        let per_rep: Vec<f64> = self
            .runs
            .iter()
            .map(|r| r[a..b].iter().map(|g| g.iterations as f64).sum::<f64>() / (b - a).max(1) as f64)
            .collect();
        estimate(&per_rep)
    }

    /// Goals abandoned at the iteration cap.
    pub fn capped_goals(&self) -> u64 {
        self.runs.iter().flatten().filter(|g| g.capped).count() as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::lab::pool::Stop;
    use crate::sim::model::preset::DEFAULT_PRESET;

    fn paper() -> (Preset, FkNet) {
        let preset = Preset::builtin(DEFAULT_PRESET).unwrap();
        let net = preset.builtin_network().unwrap();
        (preset, net)
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let (preset, net) = paper();
        let plan = |threads| Plan {
            reps: 4,
            goals: 10,
            seed: 5,
            threads,
        };
        let one = run(&preset, &net, plan(1), &mut |_, _| {});
        let three = run(&preset, &net, plan(3), &mut |_, _| {});
        assert_eq!(one.runs, three.runs);
        assert_eq!(one.total_iterations, three.total_iterations);
        let other = run(&preset, &net, Plan { seed: 6, ..plan(2) }, &mut |_, _| {});
        assert_ne!(one.runs, other.runs);
    }

    #[test]
    fn lock_step_repetitions_are_the_scalar_runs() {
        let (base, net) = paper();
        for preset in [
            base.clone(),
            Preset {
                policy: crate::sim::model::agent::policy::Policy::Random,
                ..base.clone()
            },
            Preset::builtin("figure4-literal").unwrap(),
        ] {
            // More repetitions than lanes, so finished lanes take new ones.
            let plan = Plan {
                reps: 11,
                goals: 7,
                seed: 9,
                threads: 2,
            };
            let outcome = run(&preset, &net, plan, &mut |_, _| {});
            let mut total = 0;
            for rep in 0..plan.reps {
                let alone = run_rep(&preset, &net, &plan, rep);
                assert_eq!(outcome.runs[rep as usize], alone.history, "{} rep {rep}", preset.name);
                total += alone.total_iterations;
            }
            assert_eq!(outcome.total_iterations, total);
        }
    }

    /// Step `batch` until every run has `goals` goals; their histories by job.
    fn finish(mut batch: Batch, goals: usize) -> BTreeMap<usize, Vec<GoalRecord>> {
        let mut done = BTreeMap::new();
        while !batch.is_empty() {
            batch.step();
            for slot in batch.take(|run| run.history.len() >= goals) {
                done.insert(slot.job, slot.run.history);
            }
        }
        done
    }

    #[test]
    fn runs_passed_to_an_idle_worker_end_as_alone() {
        let (preset, net) = paper();
        let plan = Plan {
            reps: 7,
            goals: 6,
            seed: 3,
            threads: 2,
        };
        let mut batch = Batch::new(&net);
        let mut watched = BTreeMap::new();
        for (job, preset) in jobs(&preset, &plan).into_iter().enumerate() {
            batch.insert(job, job, Run::new(preset, net.clone()));
            watched.insert(job, vec![job]);
        }
        for _ in 0..700 {
            batch.step();
        }
        let (handoff, stop) = (Handoff::default(), Stop::default());
        handoff.join();
        handoff.join();
        let passed = std::thread::scope(|scope| {
            let waiter = scope.spawn(|| handoff.wait(&stop));
            while !handoff.wanted() {
                std::thread::yield_now();
            }
            pass_half(&mut batch, &mut watched, &handoff);
            waiter.join().unwrap().expect("an offer")
        });
        assert_eq!((passed.len(), batch.len(), watched.len()), (3, 4, 4));
        let mut other = Batch::new(&net);
        for (slot, kept) in passed {
            assert_eq!(kept, vec![slot.job], "a run's watch goes with it");
            other.insert(other.free_lane().unwrap(), slot.job, slot.run);
        }
        let mut ended = finish(batch, plan.goals as usize);
        ended.append(&mut finish(other, plan.goals as usize));
        assert_eq!(ended.len(), plan.reps as usize);
        for (job, history) in ended {
            assert_eq!(history, run_rep(&preset, &net, &plan, job as u32).history, "job {job}");
        }
    }

    #[test]
    fn estimates_follow_the_textbook() {
        let e = estimate(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.mean, 2.5);
        // sd = sqrt(5/3), se = sd / 2.
        assert!((e.ci95 - 1.96 * (5.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-12);
    }
}
