//! `--record FILE`: the ALVIS scene's journal written to a file as it
//! grows, one line per change, so that `--replay FILE` can run the session
//! again. A write that fails stops the recording and says why; the run goes
//! on.

use std::path::Path;

use crate::app::protocol::Notice;
use crate::app::timeline::Timeline;
use crate::sim::model::error::LoadError;
use crate::sim::store::journal_file::{Record, Recorder};

/// The recording, while there is one.
#[derive(Debug, Default)]
pub struct JournalRecording(Option<Recorder>);

impl JournalRecording {
    /// Record into `path` (created empty), starting with `timeline`'s session.
    pub fn to(path: &Path, timeline: &Timeline) -> Result<Self, LoadError> {
        let mut recording = Self(Some(Recorder::create(path)?));
        match recording.start(timeline) {
            Some(Notice::RecordFailed(reason)) => Err(LoadError::Io {
                path: path.to_path_buf(),
                action: "cannot write",
                source: std::io::Error::other(reason),
            }),
            _ => Ok(recording),
        }
    }

    /// A session begins (launch, reset, load): its start and the changes
    /// it already has. A journal that continues a snapshot saved without
    /// one cannot be replayed, so the recording stops.
    pub fn start(&mut self, timeline: &Timeline) -> Option<Notice> {
        let journal = timeline.journal();
        if self.0.is_some() && journal.begins > 0 {
            self.0 = None;
            return Some(Notice::RecordFailed(
                "the loaded snapshot has no journal to replay it from".into(),
            ));
        }
        let records = std::iter::once(Record::start(journal, &timeline.run().net))
            .chain(journal.entries.iter().map(Record::change))
            .collect::<Vec<_>>();
        self.write(&records)
    }

    /// The timeline's newest change, after a branch when it made one.
    pub fn change(&mut self, timeline: &Timeline, branched: bool) -> Option<Notice> {
        let entry = timeline.journal().entries.last()?;
        let mut records = Vec::with_capacity(2);
        if branched {
            records.push(Record::Branch { at: entry.at });
        }
        records.push(Record::change(entry));
        self.write(&records)
    }

    fn write(&mut self, records: &[Record]) -> Option<Notice> {
        let recorder = self.0.as_mut()?;
        let failed = records.iter().find_map(|r| recorder.write(r).err())?;
        self.0 = None;
        Some(Notice::RecordFailed(failed.to_string()))
    }
}
