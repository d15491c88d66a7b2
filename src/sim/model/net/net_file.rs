//! The trained network as stored in `presets/`: the weights together with the
//! trunk they were trained for, how they were trained and how accurate they
//! are on held-out angles.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::sim::model::body::robot::Robot;
use crate::sim::model::error::{FieldError, LoadError};
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::net::fk_train::{Accuracy, TrainConfig};
use crate::sim::model::validate::format_version;

/// The network file format this build writes and reads.
pub const NETWORK_FORMAT: u32 = 1;

/// A trained network with its provenance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkFile {
    /// Always [`NETWORK_FORMAT`].
    pub format_version: u32,
    /// The trunk the network was trained on.
    pub robot: Robot,
    /// How it was trained.
    pub training: TrainConfig,
    /// Its error on held-out angles.
    pub holdout: Accuracy,
    /// The weights.
    pub net: FkNet,
}

impl NetworkFile {
    /// Parse and validate network text; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Self, LoadError> {
        let file: Self = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
        format_version(file.format_version, NETWORK_FORMAT).map_err(|e| LoadError::invalid(path, e))?;
        file.net
            .validate()
            .map_err(|e| LoadError::invalid(path, e.under("net")))?;
        Ok(file)
    }

    /// The file's text.
    pub fn to_ron(&self) -> String {
        ron::ser::to_string_pretty(self, ron::ser::PrettyConfig::new().compact_arrays(true))
            .expect("a network always serialises")
    }

    /// Refuse a network trained for another trunk.
    pub fn check_robot(&self, robot: &Robot, path: &Path) -> Result<(), LoadError> {
        if &self.robot == robot {
            Ok(())
        } else {
            Err(LoadError::invalid(
                path,
                FieldError::new(
                    "robot",
                    "the network was trained for a different trunk than the preset's (retrain it with `alvis-tui train`)",
                ),
            ))
        }
    }
}
