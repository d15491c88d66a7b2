//! Option combinations that clap cannot refuse because they depend on the
//! preset (a reaching preset ignores the experiment's outputs) or on a
//! subcommand that takes no notice of a global option. Each is refused with
//! one line and exit code 2 instead of being silently ignored.

use crate::cli::{Cli, Command};
use crate::error::{Error, Result};
use crate::sim::model::preset::{Preset, RunMode};

fn refuse(option: &str, reason: &str) -> Result<()> {
    Err(Error::Options(format!("{option} {reason}")))
}

/// Refuse global options that a subcommand would ignore.
pub fn check_command(cli: &Cli) -> Result<()> {
    let setup = &cli.setup;
    match &cli.command {
        Some(Command::Train { .. }) => {
            for (given, option) in [
                (setup.seed.is_some(), "--seed"),
                (setup.policy.is_some(), "--policy"),
                (setup.mode.is_some(), "--mode"),
            ] {
                if given {
                    return refuse(option, "does nothing to `train`, which uses only the preset's robot");
                }
            }
            Ok(())
        }
        Some(Command::Sweep { .. }) if setup.mode.is_some() => refuse(
            "--mode",
            "does nothing to `sweep`, which always runs the ALVIS experiment",
        ),
        Some(Command::Sensitivity(_)) => sensitivity(cli),
        _ => Ok(()),
    }
}

/// `sensitivity` takes its bases from `--around` and runs both policies in
/// one process.
fn sensitivity(cli: &Cli) -> Result<()> {
    let setup = &cli.setup;
    if setup.preset != crate::sim::model::preset::DEFAULT_PRESET {
        return refuse(
            "--preset",
            "does nothing to `sensitivity`: name the base presets with --around",
        );
    }
    for (given, option) in [
        (setup.policy.is_some(), "--policy"),
        (setup.mode.is_some(), "--mode"),
        (cli.shard.shard.is_some(), "--shard"),
    ] {
        if given {
            return refuse(
                option,
                "does nothing to `sensitivity`, which runs ALVIS and the random baseline at every point",
            );
        }
    }
    Ok(())
}

/// Refuse a comparison it cannot make, and headless outputs that a preset
/// in reaching mode would ignore.
pub fn check_run(cli: &Cli, preset: &Preset) -> Result<()> {
    let h = &cli.headless;
    if h.compare && cli.setup.policy.is_some() {
        return refuse(
            "--policy",
            "does nothing to --compare, which runs both policies (and, headless, every ablation)",
        );
    }
    if h.generalise && cli.setup.policy.is_some() {
        return refuse(
            "--policy",
            "does nothing to --generalise, which runs local ALVIS and the goal network",
        );
    }
    if h.compare && preset.mode == RunMode::Reach {
        return refuse(
            "--compare",
            &format!(
                "compares ALVIS runs; preset '{}' is a reaching demonstration",
                preset.name
            ),
        );
    }
    if !h.headless || preset.mode != RunMode::Reach {
        return Ok(());
    }
    for (given, option) in [
        (h.out.is_some(), "--out"),
        (h.plot.is_some(), "--plot"),
        (h.compare, "--compare"),
        (h.per_key, "--per-key"),
        (h.generalise, "--generalise"),
        (cli.snapshot.save.is_some(), "--save"),
    ] {
        if given {
            return refuse(option, "does nothing in reaching mode (use --json or --render)");
        }
    }
    Ok(())
}
