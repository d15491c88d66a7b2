//! The thread that owns the simulation. Commands arrive on one channel; views
//! and messages leave on another, a view at most once per frame (never one per
//! iteration). The worker never waits on the UI: it stops when the UI's end of
//! either channel is gone.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::time::{Duration, Instant};

use super::history::History;
use super::view::{Extras, Mode, ReachView, Speed, Tally, View, push_trail};
use crate::sim::preset::RunMode;
use crate::sim::reaching::{Errors, Reacher, Target};
use crate::sim::run::body;
use crate::sim::run::{Event, Run};
use crate::sim::snapshot;

/// What the UI asks of the worker.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Pause if running, run if paused.
    TogglePause,
    /// One iteration forward (pauses first).
    Step,
    /// One iteration back (pauses first).
    StepBack,
    /// Run until the current goal is achieved, then pause.
    RunToGoal,
    /// Up the speed ladder.
    Faster,
    /// Down the speed ladder.
    Slower,
    /// Save a snapshot into the snapshot directory.
    Save,
    /// Load the newest snapshot in the directory, or the given file.
    Load(Option<PathBuf>),
    /// Start the run again from its preset and seed.
    Reset,
    /// Switch between ALVIS and the random baseline.
    TogglePolicy,
    /// Switch between the ALVIS run and reaching (Figures 2 and 3).
    ToggleMode,
    /// Reaching: move one end of the target arrow by steps of [`ARROW_STEP`].
    MoveArrow {
        /// The tail (`b`'s target) rather than the head (`a`'s).
        tail: bool,
        /// Steps right (negative: left).
        dx: i8,
        /// Steps up (negative: down).
        dy: i8,
    },
    /// Reaching: put one end of the target arrow at a point (a mouse press
    /// or drag).
    PlaceArrow {
        /// The tail rather than the head.
        tail: bool,
        /// Where.
        at: (f64, f64),
    },
    /// Reaching: errors on the arrow only, or on every joint of the pose.
    ToggleErrors,
    /// Reaching: show or hide the logarithmic strobe.
    ToggleStrobe,
    /// Stop the thread.
    Quit,
}

/// How a message should look.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tone {
    /// Something happened as asked.
    Info,
    /// Something went wrong; nothing changed.
    Error,
}

/// What the worker tells the UI.
#[derive(Clone, Debug, PartialEq)]
pub enum Update {
    /// The latest state of the run.
    View(Box<View>),
    /// A line for the status bar.
    Message(String, Tone),
}

/// The worker's settings.
#[derive(Clone, Debug)]
pub struct Options {
    /// Where `s` saves and `l` looks.
    pub snapshot_dir: PathBuf,
    /// Start paused.
    pub paused: bool,
    /// Starting speed.
    pub speed: Speed,
    /// Checking snapshots' checksums.
    pub allow_edited: bool,
}

const FRAME: Duration = Duration::from_millis(33);
/// How far one key press moves an end of the target arrow.
pub const ARROW_STEP: f64 = 0.02;
const BATCH: u32 = 2048;

/// The simulation side of the explorer.
pub struct Worker {
    run: Run,
    history: History,
    trail: VecDeque<(f64, f64)>,
    tally: Tally,
    reach: Option<Reacher>,
    strobe: bool,
    mode: Mode,
    speed: Speed,
    options: Options,
    rate: RateMeter,
    budget: f64,
    last_tick: Instant,
}

/// Iterations per second over the last second or so.
struct RateMeter {
    since: Instant,
    count: u64,
    rate: f64,
}

impl RateMeter {
    fn add(&mut self, n: u64) {
        self.count += n;
        let elapsed = self.since.elapsed();
        if elapsed >= Duration::from_millis(500) {
            self.rate = self.count as f64 / elapsed.as_secs_f64();
            self.count = 0;
            self.since = Instant::now();
        }
    }
}

impl Worker {
    /// A worker for `run`.
    pub fn new(run: Run, options: Options) -> Self {
        let mut history = History::default();
        history.restart(&run);
        let tally = Tally::of(&run.history);
        let reach = (run.preset.mode == RunMode::Reach)
            .then(|| Reacher::new(&body(&run.preset, &run.net), run.preset.reach.clone()));
        Self {
            run,
            history,
            trail: VecDeque::new(),
            tally,
            reach,
            strobe: true,
            mode: if options.paused { Mode::Paused } else { Mode::Running },
            speed: options.speed,
            options,
            rate: RateMeter {
                since: Instant::now(),
                count: 0,
                rate: 0.0,
            },
            budget: 0.0,
            last_tick: Instant::now(),
        }
    }

    /// The run as it stands.
    pub fn run(&self) -> &Run {
        &self.run
    }

    /// The view of the current state.
    pub fn view(&self) -> View {
        let back = self.history.earliest().map_or(0, |e| self.run.total_iterations - e);
        let mut view = View::of(
            &self.run,
            Extras {
                trail: self.trail.iter().copied().collect(),
                mode: self.mode,
                speed: self.speed,
                rate: if self.mode == Mode::Paused { 0.0 } else { self.rate.rate },
                back_available: back,
                tally: self.tally,
            },
        );
        view.reach = self
            .reach
            .as_ref()
            .map(|r| ReachView::of(r, &self.run.preset.robot, self.strobe));
        view
    }

    /// Whether the reaching demonstration, not the ALVIS run, is on.
    pub fn reaching(&self) -> bool {
        self.reach.is_some()
    }

    /// The reach in progress, if reaching.
    pub fn reacher(&self) -> Option<&Reacher> {
        self.reach.as_ref()
    }

    fn step_once(&mut self) -> Event {
        let event = self.run.step();
        if let Some(record) = event.ended() {
            self.tally.add(&record);
        }
        self.history.record(&self.run);
        push_trail(&mut self.trail, self.run.tip());
        event
    }

    /// Advance by up to `n` iterations; stops early (and pauses) when running
    /// to a goal and one ends.
    pub fn advance(&mut self, n: u32) -> u32 {
        if let Some(reacher) = self.reach.as_mut() {
            let body = body(&self.run.preset, &self.run.net);
            let mut done = 0;
            while done < n && !reacher.done() {
                reacher.step(&body);
                done += 1;
            }
            if reacher.done() && self.mode == Mode::ToGoal {
                self.mode = Mode::Paused;
            }
            return done;
        }
        for done in 0..n {
            let ended = self.step_once().ended().is_some();
            if ended && self.mode == Mode::ToGoal {
                self.mode = Mode::Paused;
                return done + 1;
            }
        }
        n
    }

    fn restart(&mut self, run: Run) {
        self.run = run;
        self.history.restart(&self.run);
        self.trail.clear();
        self.tally = Tally::of(&self.run.history);
    }

    /// Carry out one command; the reply, if any, is a status message.
    pub fn handle(&mut self, command: Command) -> Option<(String, Tone)> {
        match command {
            Command::TogglePause => {
                self.mode = if self.mode == Mode::Paused {
                    Mode::Running
                } else {
                    Mode::Paused
                };
                self.last_tick = Instant::now();
                None
            }
            Command::Step => {
                self.mode = Mode::Paused;
                self.advance(1);
                None
            }
            Command::StepBack if self.reaching() => {
                Some(("stepping back is for the ALVIS run (m switches)".into(), Tone::Info))
            }
            Command::StepBack => {
                self.mode = Mode::Paused;
                Some(self.step_back())
            }
            Command::RunToGoal => {
                self.mode = Mode::ToGoal;
                self.last_tick = Instant::now();
                None
            }
            Command::Faster => {
                self.speed = self.speed.faster();
                None
            }
            Command::Slower => {
                self.speed = self.speed.slower();
                None
            }
            Command::Save => Some(self.save()),
            Command::Load(path) => Some(self.load(path)),
            Command::Reset if self.reaching() => {
                let body = body(&self.run.preset, &self.run.net);
                self.reach = Some(Reacher::new(&body, self.run.preset.reach.clone()));
                Some(("reach restarted: the preset's start and target".into(), Tone::Info))
            }
            Command::Reset => {
                let mut preset = self.run.preset.clone();
                preset.policy = self.run.policy;
                self.restart(Run::new(preset, self.run.net.clone()));
                Some((
                    format!(
                        "reset: preset '{}', seed {}",
                        self.run.preset.name, self.run.preset.seed
                    ),
                    Tone::Info,
                ))
            }
            Command::TogglePolicy => {
                self.run.policy = self.run.policy.toggled();
                self.history.restart(&self.run);
                Some((format!("policy: {}", self.run.policy), Tone::Info))
            }
            Command::ToggleMode => {
                self.reach = match self.reach {
                    Some(_) => None,
                    None => Some(Reacher::new(
                        &body(&self.run.preset, &self.run.net),
                        self.run.preset.reach.clone(),
                    )),
                };
                self.last_tick = Instant::now();
                let mode = if self.reaching() {
                    "reaching through the network (Figures 2 and 3)"
                } else {
                    "ALVIS"
                };
                Some((format!("mode: {mode}"), Tone::Info))
            }
            Command::MoveArrow { tail, dx, dy } => {
                let step = (f64::from(dx) * ARROW_STEP, f64::from(dy) * ARROW_STEP);
                self.shift_arrow(tail, |p| (p.0 + step.0, p.1 + step.1))
            }
            Command::PlaceArrow { tail, at } => {
                if at.0.is_finite() && at.1.is_finite() {
                    self.shift_arrow(tail, |_| at)
                } else {
                    None
                }
            }
            Command::ToggleErrors => Some(self.toggle_errors()),
            Command::ToggleStrobe => {
                self.strobe = !self.strobe;
                None
            }
            Command::Quit => None,
        }
    }

    /// Move one end of the arrow to `to(end)`; the target becomes an arrow.
    fn shift_arrow(&mut self, tail: bool, to: impl Fn((f64, f64)) -> (f64, f64)) -> Option<(String, Tone)> {
        let body = body(&self.run.preset, &self.run.net);
        let reacher = self.reach.as_mut()?;
        let (mut head, mut tail_point) = reacher.settings.arrow(body.trunk);
        let end = if tail { &mut tail_point } else { &mut head };
        *end = to(*end);
        let was = reacher.settings.errors;
        reacher.retarget(&body, Target::Arrow { head, tail: tail_point }, Errors::Arrow);
        (was == Errors::AllJoints).then(|| ("a moved arrow has no pose: errors on the arrow only".into(), Tone::Info))
    }

    fn toggle_errors(&mut self) -> (String, Tone) {
        let body = body(&self.run.preset, &self.run.net);
        let Some(reacher) = self.reach.as_mut() else {
            return ("errors are for reaching (m switches)".into(), Tone::Info);
        };
        if !matches!(reacher.settings.target, Target::Pose { .. }) {
            return (
                "errors on every joint need a target pose: r restores the preset's".into(),
                Tone::Info,
            );
        }
        let errors = match reacher.settings.errors {
            Errors::Arrow => Errors::AllJoints,
            Errors::AllJoints => Errors::Arrow,
        };
        reacher.retarget(&body, reacher.settings.target.clone(), errors);
        (
            format!(
                "errors: {}",
                if errors == Errors::Arrow {
                    "the arrow (a and b)"
                } else {
                    "every joint of the pose"
                }
            ),
            Tone::Info,
        )
    }

    fn step_back(&mut self) -> (String, Tone) {
        let Some(target) = self.run.total_iterations.checked_sub(1) else {
            return ("already at the first iteration".into(), Tone::Info);
        };
        match self.history.replay(target, &self.run.history) {
            Some(replay) => {
                self.run = replay.run;
                self.trail = replay.trail;
                self.tally = Tally::of(&self.run.history);
                (format!("back to iteration {target}"), Tone::Info)
            }
            None => (
                "no further back: history starts at the last reset, load or policy switch, or 2,304+ iterations ago"
                    .into(),
                Tone::Info,
            ),
        }
    }

    fn save(&self) -> (String, Tone) {
        let dir = &self.options.snapshot_dir;
        if let Err(e) = std::fs::create_dir_all(dir) {
            return (format!("save failed: {}: {e}", dir.display()), Tone::Error);
        }
        let run = &self.run;
        let name = format!(
            "{}-{}-seed{}-iter{}.ron",
            run.preset.name, run.policy, run.preset.seed, run.total_iterations
        );
        let path = dir.join(name);
        match snapshot::save(&self.run, &path) {
            Ok(()) => (format!("saved {}", path.display()), Tone::Info),
            Err(e) => (format!("save failed: {e}"), Tone::Error),
        }
    }

    fn load(&mut self, path: Option<PathBuf>) -> (String, Tone) {
        let path = match path.map_or_else(|| newest_snapshot(&self.options.snapshot_dir), Ok) {
            Ok(p) => p,
            Err(message) => return (message, Tone::Error),
        };
        match snapshot::load(&path, self.options.allow_edited) {
            Ok(run) => {
                let replaced = run.preset.name != self.run.preset.name || run.preset != self.run.preset;
                let note = if replaced {
                    format!(" (its own preset '{}' replaces the current one)", run.preset.name)
                } else {
                    String::new()
                };
                self.restart(run);
                self.mode = Mode::Paused;
                (format!("loaded {}{note}", path.display()), Tone::Info)
            }
            Err(e) => (format!("load failed: {e}"), Tone::Error),
        }
    }

    /// How many iterations the current speed allows now.
    fn due(&mut self) -> u32 {
        let now = Instant::now();
        let elapsed = now.duration_since(self.last_tick).as_secs_f64();
        self.last_tick = now;
        match self.speed {
            Speed::Unthrottled => BATCH,
            Speed::PerSecond(rate) => {
                self.budget = (self.budget + elapsed * f64::from(rate)).min(f64::from(rate).max(1.0));
                let n = self.budget.floor();
                self.budget -= n;
                n as u32
            }
        }
    }

    /// The thread's loop: until Quit or until the UI is gone.
    pub fn serve(mut self, commands: &Receiver<Command>, updates: &Sender<Update>) {
        let mut last_view = Instant::now().checked_sub(FRAME).unwrap_or_else(Instant::now);
        let mut dirty = true;
        loop {
            let command = if self.mode == Mode::Paused {
                match commands.recv_timeout(FRAME) {
                    Ok(c) => Some(c),
                    Err(RecvTimeoutError::Timeout) => None,
                    Err(RecvTimeoutError::Disconnected) => return,
                }
            } else {
                match commands.try_recv() {
                    Ok(c) => Some(c),
                    Err(TryRecvError::Empty) => None,
                    Err(TryRecvError::Disconnected) => return,
                }
            };
            if let Some(command) = command {
                if command == Command::Quit {
                    return;
                }
                if let Some((text, tone)) = self.handle(command)
                    && updates.send(Update::Message(text, tone)).is_err()
                {
                    return;
                }
                dirty = true;
            }
            if self.mode != Mode::Paused {
                let n = self.due();
                let done = self.advance(n);
                self.rate.add(u64::from(done));
                dirty |= done > 0;
                if n == 0 {
                    std::thread::sleep(Duration::from_millis(2));
                }
            }
            if dirty && (self.mode == Mode::Paused || last_view.elapsed() >= FRAME) {
                if updates.send(Update::View(Box::new(self.view()))).is_err() {
                    return;
                }
                last_view = Instant::now();
                dirty = false;
            }
        }
    }
}

/// The most recently modified `.ron` file in `dir`.
pub fn newest_snapshot(dir: &Path) -> Result<PathBuf, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("load failed: {}: {e}", dir.display()))?;
    entries
        .filter_map(Result::ok)
        .filter(|e| e.path().extension().is_some_and(|x| x == "ron"))
        .filter_map(|e| Some((e.metadata().ok()?.modified().ok()?, e.path())))
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| format!("load failed: no snapshots in {}", dir.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::preset::{DEFAULT_PRESET, Preset};

    fn worker(dir: &Path) -> Worker {
        let (preset, origin) = Preset::load(DEFAULT_PRESET).unwrap();
        let net = preset.load_network(&origin).unwrap();
        Worker::new(
            Run::new(preset, net),
            Options {
                snapshot_dir: dir.to_path_buf(),
                paused: true,
                speed: Speed::PerSecond(10),
                allow_edited: false,
            },
        )
    }

    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("alvis-worker-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn step_back_then_forward_shows_the_same_states() {
        let mut w = worker(&temp_dir("back"));
        let mut views = Vec::new();
        for _ in 0..300 {
            w.handle(Command::Step);
            views.push(w.run().clone());
        }
        // views[i] is the state after i + 1 iterations.
        for i in (250..299).rev() {
            w.handle(Command::StepBack);
            assert!(w.run() == &views[i], "back at iteration {}", i + 1);
        }
        for (i, view) in views.iter().enumerate().skip(251) {
            w.handle(Command::Step);
            assert!(w.run() == view, "forward at iteration {}", i + 1);
        }
    }

    #[test]
    fn run_to_goal_pauses_right_after_a_goal_ends() {
        let mut w = worker(&temp_dir("goal"));
        w.handle(Command::RunToGoal);
        let before = w.run().history.len();
        while w.mode == Mode::ToGoal {
            w.advance(BATCH);
        }
        assert_eq!(w.run().history.len(), before + 1);
        assert_eq!(w.run().iterations_this_goal, 0);
    }

    #[test]
    fn save_then_load_restores_the_run_and_bad_files_change_nothing() {
        let dir = temp_dir("save");
        let mut w = worker(&dir);
        w.advance(100);
        let (msg, tone) = w.handle(Command::Save).unwrap();
        assert_eq!(tone, Tone::Info, "{msg}");
        let saved = w.run().clone();
        w.advance(100);
        let (msg, tone) = w.handle(Command::Load(None)).unwrap();
        assert_eq!(tone, Tone::Info, "{msg}");
        assert!(w.run() == &saved, "the loaded run differs from the saved one");
        let bad = dir.join("zz-bad.ron");
        std::fs::write(&bad, "(format_version: 1, checksum: \"x\", run: (").unwrap();
        let (msg, tone) = w.handle(Command::Load(Some(bad))).unwrap();
        assert_eq!(tone, Tone::Error);
        assert!(msg.contains("zz-bad.ron"), "{msg}");
        assert!(w.run() == &saved, "the loaded run differs from the saved one");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_save_reports_and_keeps_running() {
        let dir = temp_dir("unwritable");
        std::fs::write(&dir, "a file where the directory should be").unwrap();
        let mut w = worker(&dir);
        let (msg, tone) = w.handle(Command::Save).unwrap();
        assert_eq!(tone, Tone::Error, "{msg}");
        w.advance(10);
        assert_eq!(w.run().total_iterations, 10);
        std::fs::remove_file(&dir).unwrap();
    }

    #[test]
    fn policy_switch_and_reset() {
        let mut w = worker(&temp_dir("policy"));
        w.advance(50);
        w.handle(Command::TogglePolicy);
        assert_eq!(w.run().policy, crate::sim::policy::Policy::Random);
        w.handle(Command::Reset);
        assert_eq!(w.run().total_iterations, 0);
        assert_eq!(w.run().policy, crate::sim::policy::Policy::Random);
    }
}
