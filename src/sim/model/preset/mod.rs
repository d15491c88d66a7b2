//! Presets: every parameter of a run, read from RON, validated, and open to
//! `--set name=value` overrides.
//!
//! The shipped presets (`presets/*.ron`) are compiled into the binary, so a
//! name like `paper` works from any directory; a path loads a file instead. A
//! preset names its network file; for a preset loaded from a file the network
//! is looked up beside it first, then among the shipped networks.

pub(crate) mod overrides;
pub(crate) mod schema;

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
use crate::sim::model::net::net_file::NetworkFile;
use crate::sim::model::reaching::ReachSettings;
use crate::sim::model::validate::{count, format_version, in_range};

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

/// The text of the shipped preset `name`.
pub fn shipped_preset(name: &str) -> Option<&'static str> {
    BUILTIN_PRESETS.iter().find(|(n, _)| *n == name).map(|(_, text)| *text)
}

/// The text of the shipped network file `name`.
pub fn shipped_network(name: &str) -> Option<&'static str> {
    BUILTIN_NETWORKS.iter().find(|(n, _)| *n == name).map(|(_, text)| *text)
}

/// How errors name a shipped file: where it lives in the checkout.
pub fn shipped_path(file: &str) -> PathBuf {
    Path::new("presets").join(file)
}

/// How errors name the shipped preset `name`.
pub fn shipped_preset_path(name: &str) -> PathBuf {
    shipped_path(&format!("{name}.ron"))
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

    /// A shipped preset by name: loading without a disk (files are
    /// `sim::store`'s).
    pub fn builtin(name: &str) -> Result<Self, LoadError> {
        let text = shipped_preset(name).ok_or_else(|| LoadError::UnknownPreset {
            name: name.to_string(),
            known: builtin_names(),
        })?;
        Self::parse(text, &shipped_preset_path(name))
    }

    /// The shipped network this preset names, checked against its trunk.
    pub fn builtin_network(&self) -> Result<FkNet, LoadError> {
        let path = shipped_path(&self.network);
        let text = shipped_network(&self.network).ok_or_else(|| {
            let problem = format!("no shipped network file '{}'", self.network);
            LoadError::invalid(&path, FieldError::new("network", problem))
        })?;
        self.network_from(text, &path)
    }

    /// Network file text, parsed and checked: it was trained for this
    /// preset's trunk.
    pub fn network_from(&self, text: &str, path: &Path) -> Result<FkNet, LoadError> {
        let file = NetworkFile::parse(text, path)?;
        file.check_robot(&self.robot, path)?;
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
