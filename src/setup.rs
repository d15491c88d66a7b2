//! Turning the command line's preset choice into a preset and its network.

use crate::cli::SetupArgs;
use crate::error::{Error, Result};
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::preset::Preset;
use crate::sim::store::preset_file::{self, Origin};

/// A loaded, overridden and validated preset with its network.
#[derive(Clone, Debug)]
pub struct Setup {
    /// The preset after --seed, --policy and --set.
    pub preset: Preset,
    /// The preset as named, before them.
    pub named: Preset,
    /// Its trained network.
    pub net: FkNet,
}

impl Setup {
    /// Load `--preset`, apply the overrides in order, load the network.
    pub fn from_args(args: &SetupArgs) -> Result<Self> {
        let (named, origin) = preset_file::load(&args.preset)?;
        let preset = Self::overridden(named.clone(), args)?;
        let net = preset_file::load_network(&preset, &origin)?;
        Ok(Self { preset, named, net })
    }

    /// Load `--preset` and apply the overrides, without the network (which
    /// `train` is about to make).
    pub fn preset_from_args(args: &SetupArgs) -> Result<(Preset, Origin)> {
        let (named, origin) = preset_file::load(&args.preset)?;
        Ok((Self::overridden(named, args)?, origin))
    }

    /// `preset` after --seed, --policy, --mode and --set, in that order.
    fn overridden(mut preset: Preset, args: &SetupArgs) -> Result<Preset> {
        if let Some(seed) = args.seed {
            preset.seed = seed;
        }
        if let Some(policy) = args.policy {
            preset.policy = policy;
        }
        if let Some(mode) = args.mode {
            preset.mode = mode;
        }
        for assignment in &args.set {
            preset.set(assignment).map_err(Error::Set)?;
        }
        Ok(preset)
    }
}
