//! Where a headless single run starts: a fresh run of the preset, `--load`'s
//! snapshot (with its journal), or `--replay`'s journal from its preset; and
//! how far it goes.

use crate::cli::{HeadlessArgs, SnapshotArgs};
use crate::error::Result;
use crate::setup::Setup;
use crate::sim::model::run::Run;
use crate::sim::model::run::journal::Journal;
use crate::sim::store::journal_file;
use crate::sim::store::snapshot;

/// A run about to be stepped, with its journal and where it stops.
pub(crate) struct Start {
    /// The run.
    pub run: Run,
    /// Its journal, changes ahead included.
    pub journal: Journal,
    /// The entries the run has taken.
    pub next: usize,
    /// The iteration to stop at.
    pub until: u64,
}

impl Start {
    /// The run the arguments name. A replay runs to its last change (or to
    /// iteration `--steps`); anything else `--steps` iterations on.
    pub(crate) fn of(setup: &Setup, args: &HeadlessArgs, snapshots: &SnapshotArgs) -> Result<Self> {
        let steps = args.steps.unwrap_or(0);
        if let Some(path) = &snapshots.replay {
            let replay = journal_file::read(path, snapshots.allow_edited)?;
            if let Some(dropped) = &replay.dropped {
                eprintln!("alvis-tui: {}", crate::report::printable::line(dropped));
            }
            let until = args.steps.unwrap_or_else(|| replay.journal.last_iteration());
            return Ok(Self {
                run: replay.journal.origin(replay.net),
                journal: replay.journal,
                next: 0,
                until,
            });
        }
        let (run, journal) = if let Some(path) = &snapshots.load {
            let saved = snapshot::load_saved(path, snapshots.allow_edited)?;
            let journal = saved.journal.unwrap_or_else(|| Journal::of(&saved.run));
            (saved.run, journal)
        } else {
            let run = Run::new(setup.preset.clone(), setup.net.clone());
            let journal = Journal::of(&run);
            (run, journal)
        };
        Ok(Self {
            next: journal.applied_by(run.total_iterations),
            until: run.total_iterations + steps,
            run,
            journal,
        })
    }
}
