//! `--cast FILE.cast`: the explorer's screens as an asciinema v2 recording
//! (<https://docs.asciinema.org/manual/asciicast/v2/>): a JSON header line,
//! then one `[time, "o", text]` event per frame, each frame the `--render`
//! screen of that iteration after a clear. A frame every N iterations, N
//! chosen so that the recording has at most [`FRAMES`] frames a tenth of a
//! second apart: about a minute, whatever the run's length.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::sim::model::error::LoadError;

/// Frames in a recording, at most.
pub(crate) const FRAMES: u64 = 600;
/// Seconds between frames.
const FRAME_SECONDS: f64 = 0.1;
/// Home the cursor and clear the screen before each frame.
const CLEAR: &str = "\u{1b}[H\u{1b}[2J";

/// A recording being written.
pub(crate) struct Cast {
    out: BufWriter<File>,
    path: PathBuf,
    from: u64,
    until: u64,
    every: u64,
    frames: u64,
    failed: Option<std::io::Error>,
}

/// One frame every this many iterations, for a run of `iterations`.
pub(crate) fn every(iterations: u64) -> u64 {
    iterations.div_ceil(FRAMES).max(1)
}

impl Cast {
    /// Start a recording of a `size` screen showing iterations `from` to
    /// `until`.
    pub(crate) fn create(
        path: &Path,
        size: (u16, u16),
        (from, until): (u64, u64),
        title: &str,
    ) -> Result<Self, LoadError> {
        let file = File::create(path).map_err(|e| io(path, "cannot create", e))?;
        let header = serde_json::json!({
            "version": 2,
            "width": size.0,
            "height": size.1,
            "title": title,
            "env": { "TERM": "xterm-256color" },
        });
        let mut cast = Self {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            from,
            until,
            every: every(until - from),
            frames: 0,
            failed: None,
        };
        cast.line(&header.to_string());
        Ok(cast)
    }

    /// Whether iteration `at` gets a frame: every N-th from the start, and
    /// the last.
    pub(crate) fn wants(&self, at: u64) -> bool {
        (at - self.from).is_multiple_of(self.every) || at == self.until
    }

    /// Add a frame: `screen` as `--render` prints it.
    pub(crate) fn frame(&mut self, screen: &str) {
        let text = format!("{CLEAR}{}", screen.replace('\n', "\r\n"));
        let event = serde_json::json!([self.frames as f64 * FRAME_SECONDS, "o", text]);
        self.frames += 1;
        self.line(&event.to_string());
    }

    fn line(&mut self, line: &str) {
        if self.failed.is_none()
            && let Err(e) = writeln!(self.out, "{line}")
        {
            self.failed = Some(e);
        }
    }

    /// Flush the file; the first write that failed, if one did.
    pub(crate) fn finish(mut self) -> Result<(), LoadError> {
        let flushed = self.out.flush();
        match self.failed.take().map_or(flushed, Err) {
            Ok(()) => Ok(()),
            Err(e) => Err(io(&self.path, "cannot write", e)),
        }
    }
}

fn io(path: &Path, action: &'static str, source: std::io::Error) -> LoadError {
    LoadError::Io {
        path: path.to_path_buf(),
        action,
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_few_thousand_iterations_play_in_about_a_minute() {
        assert_eq!(every(3000), 5);
        assert_eq!(every(10), 1);
        let frames = 3000 / every(3000) + 1;
        assert!((frames as f64 * FRAME_SECONDS - 60.0).abs() <= 1.0);
    }
}
