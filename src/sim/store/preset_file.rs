//! Presets and their networks from files: a preset named by path, or a
//! shipped one by name, and the network beside it. The parsing is the
//! model's ([`Preset::parse`], [`Preset::network_from`]); this is the disk.

use std::path::{Path, PathBuf};

use crate::sim::model::error::{FieldError, LoadError};
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::{BUILTIN_PRESETS, Preset, builtin_names, shipped_network, shipped_preset_path};
use crate::sim::store::input;

/// Where a preset came from, to find its network and name it in errors.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// Compiled in, by name.
    Builtin(&'static str),
    /// A file.
    File(PathBuf),
}

impl Origin {
    /// How errors name it.
    pub fn path(&self) -> PathBuf {
        match self {
            Origin::Builtin(name) => shipped_preset_path(name),
            Origin::File(p) => p.clone(),
        }
    }

    /// Where a network file named by the preset lives: beside a preset
    /// file, or among the shipped ones in `presets/`.
    pub fn network_path(&self, network: &str) -> PathBuf {
        self.path().parent().unwrap_or(Path::new(".")).join(network)
    }
}

/// Load a shipped preset by name, or a preset file by path.
pub fn load(spec: &str) -> Result<(Preset, Origin), LoadError> {
    if let Some((name, _)) = BUILTIN_PRESETS.iter().find(|(n, _)| *n == spec) {
        return Ok((Preset::builtin(name)?, Origin::Builtin(name)));
    }
    let path = PathBuf::from(spec);
    if std::fs::symlink_metadata(&path).is_err() && !spec.contains(['/', '.']) {
        return Err(LoadError::UnknownPreset {
            name: spec.to_string(),
            known: builtin_names(),
        });
    }
    let preset = Preset::parse(&input::read_text(&path)?, &path)?;
    Ok((preset, Origin::File(path)))
}

/// Load the network `preset` names, beside its file or shipped, and check
/// it was trained for this trunk.
pub fn load_network(preset: &Preset, origin: &Origin) -> Result<FkNet, LoadError> {
    // Any entry beside the preset counts, a dangling link too: the reader
    // then says what is wrong with it instead of "no network file".
    let beside = match origin {
        Origin::File(_) => Some(origin.network_path(&preset.network)).filter(|p| std::fs::symlink_metadata(p).is_ok()),
        Origin::Builtin(_) => None,
    };
    if let Some(path) = beside {
        return preset.network_from(&input::read_text(&path)?, &path);
    }
    let text = shipped_network(&preset.network).ok_or_else(|| {
        let problem = format!("no network file '{}' beside the preset or shipped", preset.network);
        LoadError::invalid(origin.path(), FieldError::new("network", problem))
    })?;
    preset.network_from(text, &origin.network_path(&preset.network))
}
