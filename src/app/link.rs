//! A worker on its own thread and the two channels to it: what the explorer
//! (and the tests that drive it without a terminal) hold.

use std::sync::mpsc::{self, Receiver, Sender};
use std::thread::JoinHandle;

use super::protocol::{Command, Update};
use super::worker::{Options, Worker};
use crate::sim::model::run::Run;

/// A simulation thread and its channels.
pub struct Link {
    commands: Sender<Command>,
    /// What the worker sends.
    pub updates: Receiver<Update>,
    handle: JoinHandle<()>,
}

impl Link {
    /// Start a worker for `run` on a thread of its own.
    pub fn spawn(run: Run, options: Options) -> std::io::Result<Self> {
        let worker = Worker::new(run, options);
        let (commands, command_rx) = mpsc::channel();
        let (update_tx, updates) = mpsc::channel();
        let handle = std::thread::Builder::new()
            .name("alvis-sim".into())
            .spawn(move || worker.serve(&command_rx, &update_tx))?;
        Ok(Self {
            commands,
            updates,
            handle,
        })
    }

    /// Send a command. A worker that is gone shows up as a closed update
    /// channel, so the send's own failure says nothing new.
    pub fn send(&self, command: Command) {
        let _ = self.commands.send(command);
    }

    /// Ask the worker to stop and wait for it; `false` if it panicked.
    pub fn stop(self) -> bool {
        self.send(Command::Quit);
        drop(self.commands);
        self.handle.join().is_ok()
    }
}
