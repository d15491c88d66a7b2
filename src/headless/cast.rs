//! `--cast FILE.cast`: the explorer's screens as an asciinema v2 recording
//! (<https://docs.asciinema.org/manual/asciicast/v2/>): a JSON header line,
//! then one `[time, "o", text]` event per frame, each frame the `--render`
//! screen of that iteration after a clear. A frame every N iterations, N
//! chosen so that the recording has the first screen and at most [`FRAMES`]
//! more, a tenth of a second apart: about a minute, whatever the run's length.

use std::fmt::Write;

/// Frames in a recording after the first, at most.
pub(crate) const FRAMES: u64 = 600;
/// Seconds between frames.
const FRAME_SECONDS: f64 = 0.1;
/// Home the cursor and clear the screen before each frame.
const CLEAR: &str = "\u{1b}[H\u{1b}[2J";

/// A recording being made. It is held in memory (at most [`FRAMES`]
/// screens) and written as every output is, once the run is over, so a
/// recording is complete or absent and an old file survives an interrupted
/// run.
pub(crate) struct Cast {
    text: String,
    from: u64,
    until: u64,
    every: u64,
    frames: u64,
}

/// One frame every this many iterations, for a run of `iterations`.
pub(crate) fn every(iterations: u64) -> u64 {
    iterations.div_ceil(FRAMES).max(1)
}

impl Cast {
    /// Start a recording of a `size` screen showing iterations `from` to
    /// `until`.
    pub(crate) fn new(size: (u16, u16), (from, until): (u64, u64), title: &str) -> Self {
        let header = serde_json::json!({
            "version": 2,
            "width": size.0,
            "height": size.1,
            "title": title,
            "env": { "TERM": "xterm-256color" },
        });
        let mut cast = Self {
            text: String::new(),
            from,
            until,
            every: every(until - from),
            frames: 0,
        };
        cast.line(&header.to_string());
        cast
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
        let _ = writeln!(self.text, "{line}");
    }

    /// The recording's text.
    pub(crate) fn finish(self) -> String {
        self.text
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
