//! Errors of the simulation core. Each names the file it concerns, so the
//! reporting layer can print it as one line.

use std::path::PathBuf;

/// A problem with one field of a loaded or overridden value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct FieldError {
    /// Dotted path of the field, as in `alvis.k_r`.
    pub field: String,
    /// What is wrong with it.
    pub problem: String,
}

impl FieldError {
    /// A problem with `field`.
    pub fn new(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// A problem with the value as a whole, before its owner names it.
    pub fn whole(problem: impl Into<String>) -> Self {
        Self::new("", problem)
    }

    /// The same problem, named from the enclosing value: `k_r` under
    /// `alvis` is `alvis.k_r` (and the whole value is `alvis`).
    #[must_use]
    pub fn under(self, owner: &str) -> Self {
        let field = if self.field.is_empty() {
            owner.to_string()
        } else if self.field.starts_with('[') {
            format!("{owner}{}", self.field)
        } else {
            format!("{owner}.{}", self.field)
        };
        Self {
            field,
            problem: self.problem,
        }
    }
}

/// A run whose state stopped being finite (or valid).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("the run's state became invalid by iteration {iteration} ({problem}) with {parameters}")]
pub struct NonFinite {
    /// The run's iteration count when the check failed.
    pub iteration: u64,
    /// The first bad part of the state.
    pub problem: FieldError,
    /// Figure 4's parameters of the run, as `--set` takes them.
    pub parameters: String,
}

/// Why a preset, network or snapshot could not be loaded or saved.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read or written.
    #[error("{path}: {action}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What was being attempted.
        action: &'static str,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// The text is not valid RON for the expected shape.
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// One-based line of the problem.
        line: usize,
        /// One-based column of the problem.
        column: usize,
        /// The parser's message.
        message: String,
    },
    /// The file parsed but a value in it is unusable.
    #[error("{path}: {error}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The field and its problem.
        error: FieldError,
    },
    /// A file that is not read or written as it stands: a FIFO, a link loop,
    /// a file too large, a directory in the way.
    #[error("{path}: {problem}")]
    File {
        /// The file, as given.
        path: PathBuf,
        /// What is wrong with it.
        problem: FileProblem,
    },
    /// A run not saved because its state would not load again.
    #[error("{path}: not saved: {error}")]
    Unsaved {
        /// The destination.
        path: PathBuf,
        /// What is wrong with the state.
        error: crate::sim::model::error::NonFinite,
    },
    /// A preset name that is neither built in nor a file.
    #[error("no preset named '{name}' (built in: {known}), and no file of that name")]
    UnknownPreset {
        /// What was asked for.
        name: String,
        /// The built-in names.
        known: String,
    },
}

/// Why a file is refused before any byte of it is read or written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FileProblem {
    /// Reading anything but a regular file could block (a FIFO) or never end
    /// (`/dev/zero`).
    #[error("cannot read: it is {0}, not a regular file")]
    NotRegular(&'static str),
    /// Writing: only regular files are replaced and only character devices
    /// and FIFOs written in place.
    #[error("cannot write: it is {0} (only a regular file, a character device or a FIFO can be written)")]
    NotWritable(&'static str),
    /// Larger than a loader reads.
    #[error("cannot read: it is {size} bytes, above the limit of {limit} bytes ({} MiB)", limit >> 20)]
    TooLarge {
        /// The file's size.
        size: u64,
        /// The limit.
        limit: u64,
    },
    /// A symbolic link whose target is missing.
    #[error("is a symbolic link to '{}', which does not exist", .0.display())]
    DanglingLink(PathBuf),
    /// Symbolic links that lead back to themselves (or too many of them).
    #[error("is a loop of symbolic links")]
    LinkLoop,
    /// The directory a new file would go into is missing.
    #[error("cannot write: its directory '{}' does not exist", .0.display())]
    NoDirectory(PathBuf),
    /// The directory a new file would go into is not one.
    #[error("cannot write: '{}' is not a directory", .0.display())]
    NotADirectory(PathBuf),
    /// The text is not UTF-8.
    #[error("cannot read: it is not UTF-8 text")]
    NotText,
    /// An output that would replace one of the command's inputs.
    #[error("cannot write: it is also an input of this command")]
    SameAsInput,
    /// Two outputs naming one file: one would be lost.
    #[error("cannot write: it is the same file as the output '{}'", .0.display())]
    SameAsOutput(PathBuf),
    /// `--record` into a regular file that is already there.
    #[error("cannot record: it already exists (a journal is never overwritten; choose a new name)")]
    JournalExists,
    /// A file another process holds locked while it writes it.
    #[error("cannot write: another process is writing it")]
    Busy,
    /// `--record -`: standard output is the explorer's screen.
    #[error("cannot record to standard output: the explorer draws on it")]
    RecordToScreen,
    /// A file that only an explicit `--force` may replace (a trained network).
    #[error("exists; pass --force to replace it")]
    Exists,
    /// Two outputs cannot share standard output.
    #[error("only one output can be standard output ('-')")]
    TwoStdouts,
}

impl LoadError {
    /// A refused file.
    pub fn file(path: impl Into<PathBuf>, problem: FileProblem) -> Self {
        Self::File {
            path: path.into(),
            problem,
        }
    }

    /// Attach a file to a field error.
    pub fn invalid(path: impl Into<PathBuf>, error: FieldError) -> Self {
        Self::Invalid {
            path: path.into(),
            error,
        }
    }

    /// Attach a file to a RON error, keeping its line and column.
    pub fn parse(path: impl Into<PathBuf>, error: &ron::error::SpannedError) -> Self {
        Self::Parse {
            path: path.into(),
            line: error.span.start.line,
            column: error.span.start.col,
            message: error.code.to_string(),
        }
    }
}
