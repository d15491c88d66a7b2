//! `--record FILE`: the ALVIS scene's journal written to a file as it
//! grows, one line per change, so that `--replay FILE` can run the session
//! again. A write that fails stops the recording and says why; the run goes
//! on.

use crate::app::protocol::Notice;
use crate::app::timeline::Timeline;
use crate::sim::store::journal_file::{Record, Recorder};

/// The recording, while there is one.
#[derive(Debug, Default)]
pub struct JournalRecording(Option<Recorder>);

impl JournalRecording {
    /// Go on recording into `recorder`, which holds the session's first
    /// records already (the explorer wrote them before it took the terminal).
    pub fn resume(recorder: Recorder) -> Self {
        Self(Some(recorder))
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
        self.write(&Record::session(journal, &timeline.run().net))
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
