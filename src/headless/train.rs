//! `train`: fit the forward-kinematics network to the preset's robot and
//! write it, by default over the preset's own network file.

use std::path::Path;

use crate::error::Result;
use crate::sim::atomic;
use crate::sim::fk_train::{self, TrainConfig};
use crate::sim::net_file::{NETWORK_FORMAT, NetworkFile};
use crate::sim::preset::Preset;

use super::bar;

/// `train`: fit a network to the preset's trunk and write it.
pub(crate) fn train(preset: &Preset, out: &Path, steps: u64) -> Result<()> {
    // Fail before the training, not after it, when the output cannot be written.
    let dir = out
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        let source = std::io::Error::new(std::io::ErrorKind::NotFound, "its directory does not exist");
        return Err(crate::sim::error::LoadError::Io {
            path: out.to_path_buf(),
            action: "cannot write",
            source,
        }
        .into());
    }
    let config = TrainConfig {
        steps,
        ..TrainConfig::default()
    };
    let progress = bar(steps, "training");
    let start = std::time::Instant::now();
    let net = fk_train::train(&preset.robot, &config, &mut |s| progress.set_position(s));
    progress.finish_and_clear();
    let holdout = fk_train::evaluate(&net, &preset.robot, fk_train::holdout_seed(&config), config.holdout);
    let file = NetworkFile {
        format_version: NETWORK_FORMAT,
        robot: preset.robot.clone(),
        training: config,
        holdout,
        net,
    };
    atomic::write(out, file.to_ron().as_bytes())?;
    println!(
        "trained {steps} steps in {:.1} s; held-out mean tip error {:.5} ({:.3}% of the arm's length); wrote {}",
        start.elapsed().as_secs_f64(),
        holdout.mean_tip_error,
        100.0 * holdout.mean_tip_error_fraction,
        out.display()
    );
    Ok(())
}
