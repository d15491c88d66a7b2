//! Presets: every parameter of a run, read from RON, validated, and open to
//! `--set name=value` overrides.
//!
//! The shipped presets (`presets/*.ron`) are compiled into the binary, so a
//! name like `paper` works from any directory; a path loads a file instead. A
//! preset names its network file; for a preset loaded from a file the network
//! is looked up beside it first, then among the shipped networks.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::alvis::{AlvisParams, Variant};
use super::arm::PositionSource;
use super::error::{FieldError, LoadError};
use super::fk_net::FkNet;
use super::goals::Keypad;
use super::input;
use super::net_file::NetworkFile;
use super::policy::Policy;
use super::reaching::{Errors, ReachSettings};
use super::robot::Robot;
use super::validate::{count, in_range, positive};

/// The preset format this build reads.
pub const PRESET_FORMAT: u32 = 1;

/// The presets shipped in `presets/`, by name.
pub const BUILTIN_PRESETS: &[(&str, &str)] = &[
    ("paper", include_str!("../../presets/paper.ron")),
    ("figure4-literal", include_str!("../../presets/figure4-literal.ron")),
    ("fast", include_str!("../../presets/fast.ron")),
    ("figure2", include_str!("../../presets/figure2.ron")),
    ("figure3", include_str!("../../presets/figure3.ron")),
    ("pincer", include_str!("../../presets/pincer.ron")),
];

/// The networks shipped in `presets/`, by file name.
pub const BUILTIN_NETWORKS: &[(&str, &str)] = &[
    ("trunk-net.ron", include_str!("../../presets/trunk-net.ron")),
    ("pincer-net.ron", include_str!("../../presets/pincer-net.ron")),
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
}

/// ALVIS, or the network alone reaching for a target (Figures 2 and 3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum RunMode {
    /// The ALVIS loop (or the random baseline).
    #[default]
    Alvis,
    /// Reaching through the network's error channel.
    Reach,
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
            Origin::File(p) => Some(p.parent().unwrap_or(Path::new(".")).join(&self.network))
                .filter(|p| std::fs::symlink_metadata(p).is_ok()),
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
            (PathBuf::from(format!("presets/{}", self.network)), (*text).to_string())
        };
        let file = NetworkFile::parse(&text, &path)?;
        file.check_robot(&self.robot, &path)?;
        Ok(file.net)
    }

    /// Check every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), FieldError> {
        if self.format_version != PRESET_FORMAT {
            return Err(FieldError::new(
                "format_version",
                format!(
                    "version {} is not supported (this build reads {PRESET_FORMAT})",
                    self.format_version
                ),
            ));
        }
        validate_robot(&self.robot)?;
        validate_goals(&self.goals)?;
        validate_alvis(&self.alvis)?;
        count("max_iterations_per_goal", self.max_iterations_per_goal, 1, 100_000_000)?;
        positive("random_baseline", self.random_baseline)?;
        self.reach.validate(&self.robot)
    }

    /// Apply one `name=value` override, then revalidate.
    pub fn set(&mut self, assignment: &str) -> Result<(), FieldError> {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| FieldError::new(assignment, "expected name=value, for example alvis.k_r=2.0"))?;
        let (name, value) = (name.trim(), value.trim());
        let (_, setter) = OVERRIDES
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| FieldError::new(name, format!("unknown parameter; known: {}", override_names())))?;
        setter(self, value).map_err(|problem| FieldError::new(name, problem))?;
        self.validate()
    }
}

fn validate_robot(robot: &Robot) -> Result<(), FieldError> {
    for (i, l) in robot.segment_lengths.iter().enumerate() {
        positive(&format!("robot.segment_lengths[{i}]"), *l)?;
    }
    super::validate::all_finite("robot.anchor", [&robot.anchor.0, &robot.anchor.1])?;
    in_range("robot.min_angle_deg", robot.min_angle_deg, 0.0, 180.0)?;
    in_range("robot.max_angle_deg", robot.max_angle_deg, robot.min_angle_deg, 180.0)
}

fn validate_goals(goals: &Keypad) -> Result<(), FieldError> {
    count("goals.labels", goals.labels.len() as u64, 1, 64)?;
    count("goals.columns", u64::from(goals.columns), 1, 64)?;
    // Named as `--set` names them.
    super::validate::finite("goals.center.x", goals.center.0)?;
    super::validate::finite("goals.center.y", goals.center.1)?;
    positive("goals.pitch", goals.pitch)?;
    in_range("goals.key_size", goals.key_size, f64::MIN_POSITIVE, goals.pitch)
}

fn validate_alvis(a: &AlvisParams) -> Result<(), FieldError> {
    count("alvis.m", u64::from(a.m), 1, 64)?;
    positive("alvis.k_r", a.k_r)?;
    in_range("alvis.q", a.q, f64::MIN_POSITIVE, std::f64::consts::PI)?;
    positive("alvis.k_s", a.k_s)?;
    in_range("alvis.eta", a.eta, 0.0, 1.0)?;
    positive("alvis.p_plus", a.p_plus)?;
    positive("alvis.p_minus", a.p_minus)?;
    in_range("alvis.xi", a.xi, 0.0, 1.0)?;
    positive("alvis.strength_cap", a.strength_cap)?;
    in_range("alvis.init_weight_scale", a.init_weight_scale, 0.0, 100.0)
}

type Setter = fn(&mut Preset, &str) -> Result<(), String>;

// Every setter has the same signature, so this one returns a Result too.
#[allow(clippy::unnecessary_wraps)]
fn put<T>(slot: &mut T, value: T) -> Result<(), String> {
    *slot = value;
    Ok(())
}

fn number(v: &str) -> Result<f64, String> {
    v.parse::<f64>().map_err(|_| format!("'{v}' is not a number"))
}

/// A whole number of type `T` (at most `max`), told apart from one too large.
fn integer<T: std::str::FromStr<Err = std::num::ParseIntError>>(v: &str, max: u64) -> Result<T, String> {
    v.parse::<T>().map_err(|e| match e.kind() {
        std::num::IntErrorKind::PosOverflow => format!("'{v}' is too large (at most {max})"),
        _ => format!("'{v}' is not a whole number"),
    })
}

fn whole(v: &str) -> Result<u64, String> {
    integer(v, u64::MAX)
}

fn flag(v: &str) -> Result<bool, String> {
    v.parse::<bool>().map_err(|_| format!("'{v}' is not true or false"))
}

fn small(v: &str) -> Result<u32, String> {
    integer(v, u64::from(u32::MAX))
}

/// Every overridable parameter. Dotted names mirror the preset file.
const OVERRIDES: &[(&str, Setter)] = &[
    ("seed", |p, v| put(&mut p.seed, whole(v)?)),
    ("policy", |p, v| {
        p.policy = match v {
            "alvis" => Policy::Alvis,
            "random" => Policy::Random,
            _ => return Err(format!("'{v}' is not alvis or random")),
        };
        Ok(())
    }),
    ("max_iterations_per_goal", |p, v| {
        put(&mut p.max_iterations_per_goal, whole(v)?)
    }),
    ("random_baseline", |p, v| put(&mut p.random_baseline, number(v)?)),
    ("position_source", |p, v| {
        p.position_source = match v {
            "arm" | "Arm" => PositionSource::Arm,
            "network" | "Network" => PositionSource::Network,
            _ => return Err(format!("'{v}' is not arm or network")),
        };
        Ok(())
    }),
    ("robot.segment_lengths", |p, v| {
        let parts: Vec<f64> = v
            .trim_matches(['(', ')', '[', ']'])
            .split(',')
            .map(number)
            .collect::<Result<_, _>>()?;
        p.robot.segment_lengths = parts
            .try_into()
            .map_err(|_| "expected five lengths, comma-separated".to_string())?;
        Ok(())
    }),
    ("robot.min_angle_deg", |p, v| {
        put(&mut p.robot.min_angle_deg, number(v)?)
    }),
    ("robot.max_angle_deg", |p, v| {
        put(&mut p.robot.max_angle_deg, number(v)?)
    }),
    ("goals.center.x", |p, v| put(&mut p.goals.center.0, number(v)?)),
    ("goals.center.y", |p, v| put(&mut p.goals.center.1, number(v)?)),
    ("goals.pitch", |p, v| put(&mut p.goals.pitch, number(v)?)),
    ("goals.key_size", |p, v| put(&mut p.goals.key_size, number(v)?)),
    ("alvis.m", |p, v| put(&mut p.alvis.m, small(v)?)),
    ("alvis.k_r", |p, v| put(&mut p.alvis.k_r, number(v)?)),
    ("alvis.q", |p, v| put(&mut p.alvis.q, number(v)?)),
    ("alvis.k_s", |p, v| put(&mut p.alvis.k_s, number(v)?)),
    ("alvis.eta", |p, v| put(&mut p.alvis.eta, number(v)?)),
    ("alvis.p_plus", |p, v| put(&mut p.alvis.p_plus, number(v)?)),
    ("alvis.p_minus", |p, v| put(&mut p.alvis.p_minus, number(v)?)),
    ("alvis.xi", |p, v| put(&mut p.alvis.xi, number(v)?)),
    ("alvis.strength_cap", |p, v| put(&mut p.alvis.strength_cap, number(v)?)),
    ("alvis.init_weight_scale", |p, v| {
        put(&mut p.alvis.init_weight_scale, number(v)?)
    }),
    ("mode", |p, v| {
        p.mode = match v {
            "alvis" => RunMode::Alvis,
            "reach" => RunMode::Reach,
            _ => return Err(format!("'{v}' is not alvis or reach")),
        };
        Ok(())
    }),
    ("reach.k", |p, v| put(&mut p.reach.k, number(v)?)),
    ("reach.tolerance", |p, v| put(&mut p.reach.tolerance, number(v)?)),
    ("reach.max_iterations", |p, v| {
        put(&mut p.reach.max_iterations, small(v)?)
    }),
    ("reach.errors", |p, v| {
        p.reach.errors = match v {
            "arrow" | "Arrow" => Errors::Arrow,
            "all-joints" | "AllJoints" => Errors::AllJoints,
            _ => return Err(format!("'{v}' is not arrow or all-joints")),
        };
        Ok(())
    }),
    ("alvis.ablation.without_dont_bes", |p, v| {
        put(&mut p.alvis.ablation.without_dont_bes, flag(v)?)
    }),
    ("alvis.ablation.without_do_bes", |p, v| {
        put(&mut p.alvis.ablation.without_do_bes, flag(v)?)
    }),
    ("alvis.ablation.exact_jacobian", |p, v| {
        put(&mut p.alvis.ablation.exact_jacobian, flag(v)?)
    }),
    ("alvis.variant", |p, v| {
        p.alvis.variant = match v {
            "Figure4Literal" | "figure4-literal" => Variant::Figure4Literal,
            "DontBeOutputNoise" | "dont-be-output-noise" => Variant::DontBeOutputNoise,
            _ => return Err(format!("'{v}' is not Figure4Literal or DontBeOutputNoise")),
        };
        Ok(())
    }),
];

/// The names `--set` accepts.
pub fn override_names() -> String {
    OVERRIDES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}
