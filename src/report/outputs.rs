//! The files one headless command writes. Every destination is checked
//! before the work starts, so a bad path costs nothing; after the work, every
//! output is attempted even when one fails, and the summary is printed in any
//! case, so a failed write loses nothing that was computed.
//!
//! `-` sends an output to standard output; the summary then goes to standard
//! error, so the pipe carries the output alone. Only one output can be `-`.

use std::io::Write;
use std::path::Path;

use crate::report::printable;
use crate::sim::model::error::{FileProblem, LoadError};
use crate::sim::store::destination::Destination;
use crate::sim::store::file_identity;

/// Checked destinations, in the order the command names them.
#[derive(Debug, Default)]
pub struct Outputs {
    destinations: Vec<Option<Destination>>,
}

impl Outputs {
    /// Check each given path; `None` is an output not asked for. No two
    /// may name one file.
    pub fn check(paths: &[Option<&Path>]) -> Result<Self, LoadError> {
        Self::check_apart(paths, &[])
    }

    /// Each path checked on its own.
    fn check_each(paths: &[Option<&Path>]) -> Result<Self, LoadError> {
        let destinations = paths
            .iter()
            .map(|p| Destination::check_optional(*p))
            .collect::<Result<Vec<_>, _>>()?;
        let to_stdout = destinations.iter().flatten().filter(|d| **d == Destination::Stdout);
        if to_stdout.count() > 1 {
            return Err(LoadError::file("-", FileProblem::TwoStdouts));
        }
        Ok(Self { destinations })
    }

    /// [`Outputs::check`], and no output names the same file as another
    /// output or as one of `inputs` (a command never writes over what it
    /// reads, and never loses one output to another).
    pub fn check_apart(paths: &[Option<&Path>], inputs: &[&Path]) -> Result<Self, LoadError> {
        let outputs = Self::check_each(paths)?;
        let inputs: Vec<_> = inputs.iter().filter_map(|p| file_identity::of(p)).collect();
        let mut earlier: Vec<(file_identity::Identity, &Path)> = Vec::new();
        for d in outputs.destinations.iter().flatten() {
            let Destination::File { path, target } = d else {
                continue;
            };
            let Some(id) = file_identity::of(target) else { continue };
            if inputs.contains(&id) {
                return Err(LoadError::file(path, FileProblem::SameAsInput));
            }
            if let Some((_, other)) = earlier.iter().find(|(e, _)| *e == id) {
                return Err(LoadError::file(path, FileProblem::SameAsOutput(other.to_path_buf())));
            }
            earlier.push((id, path));
        }
        Ok(outputs)
    }

    /// Whether output `i` was asked for (so the command need not make it).
    pub fn wanted(&self, i: usize) -> bool {
        self.destinations.get(i).is_some_and(Option::is_some)
    }

    fn summary_to_stderr(&self) -> bool {
        self.destinations.iter().flatten().any(|d| *d == Destination::Stdout)
    }

    /// Write each output that was asked for (`contents[i]` for destination
    /// `i`), then print `summary` with control characters escaped. Returns
    /// the first failure, after everything else was done.
    pub fn finish(&self, summary: &str, contents: &[Option<&[u8]>]) -> Result<(), LoadError> {
        let mut first_error = None;
        for (destination, bytes) in self.destinations.iter().zip(contents) {
            if let (Some(d), Some(bytes)) = (destination, bytes)
                && let Err(e) = d.write(bytes)
            {
                first_error.get_or_insert(e);
            }
        }
        if let Err(e) = self.print(summary) {
            first_error.get_or_insert(e);
        }
        first_error.map_or(Ok(()), Err)
    }

    /// Print `summary` where it belongs (standard output unless an output
    /// took it), escaping control characters from files.
    pub fn print(&self, summary: &str) -> Result<(), LoadError> {
        let text = printable::text(summary);
        let written = if self.summary_to_stderr() {
            std::io::stderr().lock().write_all(text.as_bytes())
        } else {
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes()).and_then(|()| out.flush())
        };
        written.map_err(|source| LoadError::Io {
            path: "standard output".into(),
            action: "cannot print the summary",
            source,
        })
    }
}

#[cfg(test)]
mod tests {
    use std::fs;

    use super::*;

    #[test]
    fn every_path_is_checked_before_anything_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let good = dir.path().join("c.csv");
        let bad = dir.path().join("missing/f.svg");
        let err = Outputs::check(&[Some(&good), Some(&bad)]).unwrap_err().to_string();
        assert!(err.contains("missing' does not exist"), "{err}");
        assert!(!good.exists());
        let dash = Path::new("-");
        let err = Outputs::check(&[Some(dash), None, Some(dash)]).unwrap_err().to_string();
        assert_eq!(err, "-: only one output can be standard output ('-')");
    }

    #[test]
    fn a_failed_write_does_not_stop_the_others() {
        let dir = tempfile::tempdir().unwrap();
        let good = dir.path().join("c.csv");
        let outputs = Outputs::check(&[Some(Path::new("/dev/full")), None, Some(&good)]).unwrap();
        assert!(outputs.wanted(0) && !outputs.wanted(1) && outputs.wanted(2));
        let err = outputs
            .finish("", &[Some(b"a"), None, Some(b"b")])
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("/dev/full: cannot write"), "{err}");
        assert_eq!(fs::read_to_string(&good).unwrap(), "b");
    }
}
