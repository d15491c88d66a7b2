//! `train`: fit the forward-kinematics network to the preset's robot and
//! write it to a new file: an existing one (a shipped network above all) is
//! replaced only with `--force`.

use std::path::Path;

use super::bar;
use crate::error::Result;
use crate::report::outputs::Outputs;
use crate::sim::model::error::{FileProblem, LoadError};
use crate::sim::model::net::fk_train::{self, TrainConfig};
use crate::sim::model::net::net_file::{NETWORK_FORMAT, NetworkFile};
use crate::sim::model::preset::Preset;
use crate::sim::model::validate::all_finite;

/// `train`: fit a network to the preset's trunk and write it.
pub(crate) fn train(preset: &Preset, out: &Path, steps: u64, force: bool) -> Result<()> {
    // Fail before the training, not after it, when the output cannot be written.
    let outputs = Outputs::check(&[Some(out)])?;
    if !force && std::fs::metadata(out).is_ok_and(|m| m.is_file()) {
        return Err(LoadError::file(out, FileProblem::Exists).into());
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
    // Never write a network this program would refuse to load.
    let accuracy = [
        holdout.mean_tip_error,
        holdout.mean_tip_error_fraction,
        holdout.mean_point_error,
    ];
    net.validate()
        .and_then(|()| all_finite("holdout", accuracy.iter()))
        .map_err(|e| LoadError::invalid(out, e.under("net")))?;
    let file = NetworkFile {
        format_version: NETWORK_FORMAT,
        robot: preset.robot.clone(),
        training: config,
        holdout,
        net,
    };
    let written = outputs.finish("", &[Some(file.to_ron().as_bytes())]);
    let wrote = if written.is_ok() {
        format!("; wrote {}", out.display())
    } else {
        String::new()
    };
    outputs.print(&format!(
        "trained {steps} steps in {:.1} s; held-out mean tip error {:.5} ({:.3}% of the arm's length){wrote}\n",
        start.elapsed().as_secs_f64(),
        holdout.mean_tip_error,
        100.0 * holdout.mean_tip_error_fraction,
    ))?;
    Ok(written?)
}
