//! Presets: every parameter of a run, read from RON, validated, and open to
//! `--set name=value` overrides.
//!
//! The shipped presets (`presets/*.ron`) are compiled into the binary, so a
//! name like `paper` works from any directory; a path loads a file instead. A
//! preset names its network file; for a preset loaded from a file the network
//! is looked up beside it first, then among the shipped networks.

pub mod overrides;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::alvis::AlvisParams;
use crate::sim::model::agent::arm::PositionSource;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::body::robot::Robot;
use crate::sim::model::choice::Choice;
use crate::sim::model::error::{FieldError, LoadError};
use crate::sim::model::goals::keypad::Keypad;
use crate::sim::model::goals::schedule::Schedule;
use crate::sim::model::limits;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::reaching::ReachSettings;
use crate::sim::model::validate::{count, format_version, in_range};
use crate::sim::store::input;
use crate::sim::store::net_file::NetworkFile;

/// The preset format this build reads.
pub const PRESET_FORMAT: u32 = 1;

/// The presets shipped in `presets/`, by name.
pub const BUILTIN_PRESETS: &[(&str, &str)] = &[
    ("paper", include_str!("../../../../presets/paper.ron")),
    (
        "figure4-literal",
        include_str!("../../../../presets/figure4-literal.ron"),
    ),
    ("fast", include_str!("../../../../presets/fast.ron")),
    ("figure2", include_str!("../../../../presets/figure2.ron")),
    ("figure3", include_str!("../../../../presets/figure3.ron")),
    ("pincer", include_str!("../../../../presets/pincer.ron")),
];

/// The networks shipped in `presets/`, by file name.
pub const BUILTIN_NETWORKS: &[(&str, &str)] = &[
    ("trunk-net.ron", include_str!("../../../../presets/trunk-net.ron")),
    ("pincer-net.ron", include_str!("../../../../presets/pincer-net.ron")),
];

/// The default preset.
pub const DEFAULT_PRESET: &str = "paper";

/// Every parameter of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    /// Always [`PRESET_FORMAT`].
    pub format_version: u32,
    /// Short name, shown in the explorer and reports.
    pub name: String,
    /// Seed of the run's random generator.
    pub seed: u64,
    /// The controller.
    pub policy: Policy,
    /// The trunk robot.
    pub robot: Robot,
    /// The goals and their target regions.
    pub goals: Keypad,
    /// Figure 4's parameters.
    pub alvis: AlvisParams,
    /// Where the position units X come from.
    pub position_source: PositionSource,
    /// A goal not achieved within this many iterations is abandoned and
    /// counted as capped: a safety bound, always reported.
    pub max_iterations_per_goal: u64,
    /// The random baseline's measured mean iterations per goal on this
    /// environment, drawn as the reference level.
    pub random_baseline: f64,
    /// File name of the trained network.
    pub network: String,
    /// What the explorer and `--headless` start with.
    #[serde(default)]
    pub mode: RunMode,
    /// The reaching demonstration of Figures 2 and 3.
    #[serde(default)]
    pub reach: ReachSettings,
    /// Step 1's schedule: training goals first, held-out goals later (the
    /// generalisation experiment); left out of files when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub schedule: Option<Schedule>,
}

/// ALVIS, or the network alone reaching for a target (Figures 2 and 3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum RunMode {
    /// The ALVIS loop (or the random baseline).
    #[default]
    #[serde(alias = "alvis")]
    Alvis,
    /// Reaching through the network's error channel.
    #[serde(alias = "reach")]
    Reach,
}

impl Choice for RunMode {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (RunMode::Alvis, "alvis", "The ALVIS loop"),
        (
            RunMode::Reach,
            "reach",
            "The network alone reaching for a target arrow (Figures 2 and 3)",
        ),
    ];
}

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
            Origin::Builtin(name) => PathBuf::from(format!("presets/{name}.ron")),
            Origin::File(p) => p.clone(),
        }
    }

    /// Where a network file named by the preset lives: beside a preset
    /// file, or among the shipped ones in `presets/`.
    pub fn network_path(&self, network: &str) -> PathBuf {
        self.path().parent().unwrap_or(Path::new(".")).join(network)
    }
}

/// The names of the shipped presets, comma-separated.
pub fn builtin_names() -> String {
    BUILTIN_PRESETS.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

impl Preset {
    /// Parse and validate preset text.
    pub fn parse(text: &str, path: &Path) -> Result<Self, LoadError> {
        let preset: Self = ron::from_str(text).map_err(|e| LoadError::parse(path, &e))?;
        preset.validate().map_err(|e| LoadError::invalid(path, e))?;
        Ok(preset)
    }

    /// Load a shipped preset by name, or a preset file by path.
    pub fn load(spec: &str) -> Result<(Self, Origin), LoadError> {
        if let Some((name, text)) = BUILTIN_PRESETS.iter().find(|(n, _)| *n == spec) {
            let origin = Origin::Builtin(name);
            return Ok((Self::parse(text, &origin.path())?, origin));
        }
        let path = PathBuf::from(spec);
        if std::fs::symlink_metadata(&path).is_err() && !spec.contains(['/', '.']) {
            return Err(LoadError::UnknownPreset {
                name: spec.to_string(),
                known: builtin_names(),
            });
        }
        let preset = Self::parse(&input::read_text(&path)?, &path)?;
        Ok((preset, Origin::File(path)))
    }

    /// Load this preset's network and check it was trained for this trunk.
    pub fn load_network(&self, origin: &Origin) -> Result<FkNet, LoadError> {
        // Any entry beside the preset counts, a dangling link too: the reader
        // then says what is wrong with it instead of "no network file".
        let beside = match origin {
            Origin::File(_) => {
                Some(origin.network_path(&self.network)).filter(|p| std::fs::symlink_metadata(p).is_ok())
            }
            Origin::Builtin(_) => None,
        };
        let (path, text) = if let Some(path) = beside {
            let text = input::read_text(&path)?;
            (path, text)
        } else {
            let (_, text) = BUILTIN_NETWORKS
                .iter()
                .find(|(n, _)| *n == self.network)
                .ok_or_else(|| {
                    let problem = format!("no network file '{}' beside the preset or shipped", self.network);
                    LoadError::invalid(origin.path(), FieldError::new("network", problem))
                })?;
            (origin.network_path(&self.network), (*text).to_string())
        };
        let file = NetworkFile::parse(&text, &path)?;
        file.check_robot(&self.robot, &path)?;
        Ok(file.net)
    }

    /// Check every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), FieldError> {
        format_version(self.format_version, PRESET_FORMAT)?;
        self.robot.validate().map_err(|e| e.under("robot"))?;
        self.goals.validate().map_err(|e| e.under("goals"))?;
        self.alvis.validate().map_err(|e| e.under("alvis"))?;
        count("max_iterations_per_goal", self.max_iterations_per_goal, 1, 100_000_000)?;
        in_range(
            "random_baseline",
            self.random_baseline,
            limits::BASELINE.0,
            limits::BASELINE.1,
        )?;
        if let Some(schedule) = &self.schedule {
            schedule.validate(self.goals.len()).map_err(|e| e.under("schedule"))?;
        }
        self.reach.validate(&self.robot)
    }

    /// Apply one `name=value` override (any field, by its path in the preset
    /// file), then revalidate; on an error the preset is unchanged.
    pub fn set(&mut self, assignment: &str) -> Result<(), FieldError> {
        *self = overrides::apply(self, assignment)?;
        Ok(())
    }
}
