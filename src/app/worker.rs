//! The thread that owns the simulation: it receives commands, advances the
//! scene on top of its stack at the chosen pace, and sends a view at most
//! once per frame (never one per iteration). It never waits on the UI and
//! stops when the UI's end of either channel is gone.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::time::{Duration, Instant};

use super::pace::{Pacer, RateMeter, Speed};
use super::protocol::{Command, Notice, Update};
use super::scene::alvis::AlvisScene;
use super::scene::files::SnapshotPlace;
use super::scene::{Effect, Scene};
use super::view::Mode;
use super::view::View;
use crate::sim::model::preset::RunMode;
use crate::sim::model::run::Run;
use crate::sim::model::run::journal::Journal;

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
    /// The run's journal (a loaded snapshot's, or `--replay`'s).
    pub journal: Option<Journal>,
    /// Where `--record` writes the journal as it grows: opened and begun
    /// by the explorer, taken by the first worker (a side-by-side baseline
    /// is not recorded).
    pub record: Option<SharedRecorder>,
    /// The preset as named on the command line, before `--set`, when the
    /// run is fresh: the status stars what differs from it.
    pub named: Option<crate::sim::model::preset::Preset>,
}

/// A recorder handed to whichever worker takes it first.
pub type SharedRecorder = std::sync::Arc<std::sync::Mutex<Option<crate::sim::store::journal_file::Recorder>>>;

const FRAME: Duration = Duration::from_millis(33);

/// The simulation side of the explorer.
pub struct Worker {
    /// The ALVIS run at the bottom, demonstrations opened over it on top.
    scenes: Vec<Box<dyn Scene>>,
    mode: Mode,
    speed: Speed,
    pacer: Pacer,
    rate: RateMeter,
    /// Why the scene stopped, to tell the UI once.
    fault: Option<Notice>,
}

impl Worker {
    /// A worker for `run`, opening its preset's starting scene.
    pub fn new(run: Run, options: Options) -> Self {
        let reach = run.preset.mode == RunMode::Reach;
        let files = SnapshotPlace {
            dir: options.snapshot_dir,
            allow_edited: options.allow_edited,
        };
        let mut worker = Self {
            scenes: vec![Box::new(
                AlvisScene::open(
                    run,
                    options.journal,
                    options
                        .record
                        .and_then(|r| r.lock().unwrap_or_else(std::sync::PoisonError::into_inner).take()),
                    files,
                )
                .named(options.named),
            )],
            mode: if options.paused { Mode::Paused } else { Mode::Running },
            speed: options.speed,
            pacer: Pacer::default(),
            rate: RateMeter::default(),
            fault: None,
        };
        if reach {
            worker.handle(Command::ToggleMode);
        }
        worker
    }

    fn top(&self) -> &dyn Scene {
        self.scenes.last().expect("the ALVIS scene is never closed").as_ref()
    }

    /// The view of the scene on screen.
    pub fn view(&self) -> View {
        let rate = if self.mode == Mode::Paused {
            0.0
        } else {
            self.rate.rate()
        };
        let top = self.top();
        View::new(top.preset(), (self.mode, self.speed, rate), top.view())
    }

    /// Advance the scene on screen by up to `n` iterations; when running to
    /// a goal, stop (and pause) once it ends.
    pub fn advance(&mut self, n: u32) -> u32 {
        let to_goal = self.mode == Mode::ToGoal;
        let scene = self.scenes.last_mut().expect("the ALVIS scene is never closed");
        let advanced = scene.advance(n, to_goal);
        if (to_goal && advanced.ended) || advanced.fault.is_some() {
            self.mode = Mode::Paused;
        }
        if advanced.fault.is_some() {
            self.fault = advanced.fault;
        }
        advanced.done
    }

    /// Carry out one command: the pace here, everything else by the top
    /// scene that takes it.
    pub fn handle(&mut self, command: Command) -> Option<Notice> {
        match command {
            Command::TogglePause => self.set_mode(if self.mode == Mode::Paused {
                Mode::Running
            } else {
                Mode::Paused
            }),
            Command::Step => {
                self.mode = Mode::Paused;
                self.advance(1);
            }
            Command::RunToGoal => self.set_mode(Mode::ToGoal),
            Command::Faster => self.speed = self.speed.faster(),
            Command::Slower => self.speed = self.speed.slower(),
            Command::Quit => {}
            command => {
                let effect = self.scenes.iter_mut().rev().find_map(|s| s.handle(&command))?;
                return self.apply(effect);
            }
        }
        None
    }

    fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
        self.pacer.restart();
    }

    fn apply(&mut self, effect: Effect) -> Option<Notice> {
        if effect.pause {
            self.mode = Mode::Paused;
        }
        if let Some(scene) = effect.open {
            self.scenes.push(scene);
            self.pacer.restart();
        }
        if effect.close && self.scenes.len() > 1 {
            self.scenes.pop();
            self.pacer.restart();
        }
        effect.notice
    }

    /// The thread's loop: until Quit or until the UI is gone.
    pub fn serve(mut self, commands: &Receiver<Command>, updates: &Sender<Update>) {
        let mut last_view = Instant::now().checked_sub(FRAME).unwrap_or_else(Instant::now);
        let mut dirty = true;
        loop {
            let Ok(command) = self.next_command(commands) else {
                return;
            };
            if let Some(command) = command {
                if command == Command::Quit {
                    return;
                }
                if let Some(notice) = self.handle(command)
                    && updates.send(Update::Notice(notice)).is_err()
                {
                    return;
                }
                dirty = true;
            }
            if self.mode != Mode::Paused {
                // Running to a goal goes as fast as it can, whatever the speed.
                let speed = if self.mode == Mode::ToGoal {
                    Speed::Unthrottled
                } else {
                    self.speed
                };
                let n = self.pacer.due(speed);
                let done = self.advance(n);
                if let Some(notice) = self.fault.take()
                    && updates.send(Update::Notice(notice)).is_err()
                {
                    return;
                }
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

    /// The next command, if any: waiting up to a frame while paused, not at
    /// all while running. `Err` when the UI is gone.
    fn next_command(&self, commands: &Receiver<Command>) -> Result<Option<Command>, ()> {
        if self.mode == Mode::Paused {
            match commands.recv_timeout(FRAME) {
                Ok(c) => Ok(Some(c)),
                Err(RecvTimeoutError::Timeout) => Ok(None),
                Err(RecvTimeoutError::Disconnected) => Err(()),
            }
        } else {
            match commands.try_recv() {
                Ok(c) => Ok(Some(c)),
                Err(TryRecvError::Empty) => Ok(None),
                Err(TryRecvError::Disconnected) => Err(()),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::view::SceneKind;
    use crate::sim::model::preset::Preset;
    use crate::sim::model::reaching::Errors;

    fn worker(preset: &str) -> Worker {
        let preset = Preset::builtin(preset).unwrap();
        let net = preset.builtin_network().unwrap();
        let options = Options {
            snapshot_dir: std::env::temp_dir(),
            paused: true,
            speed: Speed::PerSecond(10),
            allow_edited: false,
            journal: None,
            record: None,
            named: None,
        };
        Worker::new(Run::new(preset, net), options)
    }

    #[test]
    fn reaching_opens_over_the_run_and_closes_back_to_it() {
        let mut w = worker("paper");
        for _ in 0..5 {
            w.handle(Command::Step);
        }
        assert_eq!(w.handle(Command::ToggleMode), Some(Notice::Scene(SceneKind::Reach)));
        assert_eq!(w.view().kind(), SceneKind::Reach);
        assert_eq!(w.handle(Command::StepBack), Some(Notice::NotWhileReaching));
        w.handle(Command::Step);
        assert_eq!(w.view().reach().unwrap().iterations, 1);
        assert_eq!(w.handle(Command::ToggleMode), Some(Notice::Scene(SceneKind::Alvis)));
        assert_eq!(w.view().alvis().unwrap().total_iterations, 5, "the run waited");
        assert_eq!(w.handle(Command::StepBack), Some(Notice::BackTo(4)));
    }

    #[test]
    fn a_reaching_preset_starts_reaching() {
        let mut w = worker("figure3");
        assert_eq!(w.view().kind(), SceneKind::Reach);
        assert_eq!(w.handle(Command::ToggleErrors), Some(Notice::Errors(Errors::AllJoints)));
        w.mode = Mode::ToGoal;
        while w.mode == Mode::ToGoal {
            w.advance(64);
        }
        assert!(w.view().reach().unwrap().converged, "errors on every joint reach it");
    }

    #[test]
    fn errors_on_every_joint_work_on_an_arrow_and_restart_from_the_start() {
        let mut w = worker("paper");
        w.handle(Command::ToggleMode);
        assert_eq!(w.handle(Command::ToggleErrors), Some(Notice::Errors(Errors::AllJoints)));
        assert!(
            w.view().reach().unwrap().pose.is_some(),
            "the arrow's pose is the target"
        );
        let mut figure3 = worker("figure3");
        figure3.handle(Command::Step);
        figure3.handle(Command::ToggleErrors);
        assert_eq!(figure3.view().reach().unwrap().iterations, 0, "from the preset's start");
        figure3.mode = Mode::ToGoal;
        while figure3.mode == Mode::ToGoal {
            figure3.advance(64);
        }
        // docs/paper.md's figure: errors on every joint reach figure3's target in 552.
        assert_eq!(figure3.view().reach().unwrap().iterations, 552);
    }

    #[test]
    fn the_pace_commands_change_the_mode_and_the_speed() {
        let mut w = worker("paper");
        w.handle(Command::TogglePause);
        assert_eq!(w.view().mode, Mode::Running);
        w.handle(Command::Faster);
        assert_eq!(w.view().speed, Speed::PerSecond(100));
        w.handle(Command::RunToGoal);
        assert_eq!(w.view().mode, Mode::ToGoal);
        w.handle(Command::Step);
        assert_eq!(w.view().mode, Mode::Paused);
    }
}
