//! The explorer's snapshots: `s` writes the run into the snapshot directory
//! under a name that says what it is; `l` reads a file back, or the newest
//! in the directory.

use std::path::{Path, PathBuf};

use crate::app::protocol::Notice;
use crate::sim::model::run::Run;
use crate::sim::model::run::journal::Journal;
use crate::sim::store::snapshot::{self, Saved};

/// Where snapshots go and how strictly they are read.
#[derive(Clone, Debug)]
pub struct SnapshotPlace {
    /// Where `s` saves and `l` looks.
    pub dir: PathBuf,
    /// Load snapshots whose checksum does not match.
    pub allow_edited: bool,
}

impl SnapshotPlace {
    /// Save `run` and its journal as `PRESET-POLICY-seedN-iterN.ron`.
    pub fn save(&self, run: &Run, journal: &Journal) -> Notice {
        if let Err(e) = crate::sim::store::destination::ensure_directory(&self.dir) {
            return Notice::SaveFailed(e.to_string());
        }
        let name = format!(
            "{}-{}-seed{}-iter{}.ron",
            run.preset.name, run.policy, run.preset.seed, run.total_iterations
        );
        let path = self.dir.join(name);
        match snapshot::save_with(run, Some(journal), &path) {
            Ok(()) => Notice::Saved(path),
            Err(e) => Notice::SaveFailed(e.to_string()),
        }
    }

    /// The directory's snapshots, newest first (none when it cannot be read).
    pub fn list(&self) -> Vec<PathBuf> {
        by_age(&self.dir).unwrap_or_default()
    }

    /// The run and journal in `path`, or in the newest snapshot of the
    /// directory.
    pub fn load(&self, path: Option<&Path>) -> Result<(PathBuf, Saved), Notice> {
        let path = match path {
            Some(p) => p.to_path_buf(),
            None => newest_snapshot(&self.dir).map_err(Notice::LoadFailed)?,
        };
        let saved = snapshot::load_saved(&path, self.allow_edited).map_err(|e| Notice::LoadFailed(e.to_string()))?;
        Ok((path, saved))
    }
}

/// The most recently modified `.ron` file in `dir`.
fn newest_snapshot(dir: &Path) -> Result<PathBuf, String> {
    let newest = by_age(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .into_iter()
        .next();
    newest.ok_or_else(|| format!("no snapshots in {}", dir.display()))
}

/// The `.ron` files of `dir`, newest first.
fn by_age(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(Result::ok)
        .filter(|e| e.path().extension().is_some_and(|x| x == "ron"))
        .filter_map(|e| Some((e.metadata().ok()?.modified().ok()?, e.path())))
        .collect();
    files.sort_by(|a, b| b.cmp(a));
    Ok(files.into_iter().map(|(_, p)| p).collect())
}
