//! The parameters of Figure 4 and their admissible values: the unit counts,
//! gains and reinforcements the paper names (k_r, q, k_s, η, p⁺, p⁻, ξ), the
//! reading of the figure that runs, and the ablations.

use serde::{Deserialize, Serialize};

use crate::sim::model::agent::recording::{self, Recording};
use crate::sim::model::choice::Choice;
use crate::sim::model::error::FieldError;
pub use crate::sim::model::goals::inputs_params::{GoalNetParams, GoalsAs};
use crate::sim::model::limits;
use crate::sim::model::validate::{at_most, count, in_range, positive};

/// Which reading of Figure 4 runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Variant {
    /// Figure 4 exactly as printed (with the evident w⁺ → w⁻ reading of step
    /// 6.1). The noise ξ reaches only the winner's input weights, so its push
    /// s⁻(x − w⁻) fades as it catches up with the arm, and once the arm rests
    /// against its joint limits the search stalls.
    #[serde(alias = "figure4-literal")]
    Figure4Literal,
    /// Deviation: step 6.1 adds the same ξ to the winning don't-be's output
    /// weights as well, so the repeller never sits exactly on the arm and the
    /// search keeps moving, as the paper's prose describes.
    #[serde(alias = "dont-be-output-noise")]
    DontBeOutputNoise,
}

impl Choice for Variant {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (
            Variant::Figure4Literal,
            "figure4-literal",
            "Figure 4 exactly as printed",
        ),
        (
            Variant::DontBeOutputNoise,
            "dont-be-output-noise",
            "step 6.1's noise on the winning don't-be's output weights too",
        ),
    ];
}

/// The parameters of Figure 4.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AlvisParams {
    /// Don't-be units per goal (the paper: 4).
    pub m: u32,
    /// Gain from e(θ) to the joint change (step 4).
    pub k_r: f64,
    /// Largest joint change per iteration, radians (step 4; also the random
    /// baseline's step).
    pub q: f64,
    /// Radius scale: r = k_s / max(.1, s).
    pub k_s: f64,
    /// Rate at which the winning don't-be moves to the arm (step 6.1).
    pub eta: f64,
    /// Positive reinforcement p⁺ (step 5).
    pub p_plus: f64,
    /// Negative reinforcement p⁻ (step 6).
    pub p_minus: f64,
    /// Half-width of the uniform noise ξ of step 6.1 (the paper: 0.01).
    pub xi: f64,
    /// Strength cap (the paper: 5).
    pub strength_cap: f64,
    /// Half-width of step 0's "small random values" for all weights.
    pub init_weight_scale: f64,
    /// Literal Figure 4, or the named deviation.
    pub variant: Variant,
    /// Parts of ALVIS left out or replaced, to see which part does the work.
    #[serde(default)]
    pub ablation: Ablation,
    /// Goals as local do-be units (Figure 4) or as inputs to one goal network
    /// (the Discussion's alternative); left out of files at the default.
    #[serde(default, skip_serializing_if = "GoalsAs::is_units")]
    pub goals_as: GoalsAs,
    /// How the goal network learns (read only when goals are inputs).
    #[serde(default, skip_serializing_if = "GoalNetParams::is_default")]
    pub goal_net: GoalNetParams,
    /// How step 5.1 records a success: as printed, or a remedy for hitting
    /// the very edge of the key (see [`crate::sim::model::agent::recording`]).
    #[serde(default, skip_serializing_if = "Recording::is_replace")]
    pub recording: Recording,
    /// `inside-margin`'s margin: the depth in the key, as a fraction of the
    /// half-width, at which a success is always recorded.
    #[serde(
        default = "recording::default_margin",
        skip_serializing_if = "recording::is_default_margin"
    )]
    pub record_margin: f64,
    /// `move-towards`'s rate: the fraction of the way to each success.
    #[serde(
        default = "recording::default_rate",
        skip_serializing_if = "recording::is_default_rate"
    )]
    pub record_rate: f64,
}

/// Ablations: ALVIS with a part left out or replaced. All off is Figure 4.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ablation {
    /// No repeller term in the error: pure attractors.
    #[serde(default)]
    pub without_dont_bes: bool,
    /// No attractor term in the error: pure inhibitory search.
    #[serde(default)]
    pub without_do_bes: bool,
    /// The arm's exact Jacobian in place of the network's error channel.
    #[serde(default)]
    pub exact_jacobian: bool,
}

impl AlvisParams {
    /// Check every parameter; the error names the first bad one.
    pub fn validate(&self) -> Result<(), FieldError> {
        count("m", u64::from(self.m), 1, 64)?;
        positive("k_r", self.k_r)?;
        in_range("q", self.q, f64::MIN_POSITIVE, std::f64::consts::PI)?;
        // The bounds of what the arithmetic survives: see `limits`.
        in_range("k_s", self.k_s, limits::K_S.0, limits::K_S.1)?;
        in_range("eta", self.eta, 0.0, 1.0)?;
        at_most("p_plus", self.p_plus, limits::STRENGTH)?;
        at_most("p_minus", self.p_minus, limits::STRENGTH)?;
        in_range("xi", self.xi, 0.0, 1.0)?;
        at_most("strength_cap", self.strength_cap, limits::STRENGTH)?;
        in_range("init_weight_scale", self.init_weight_scale, 0.0, 100.0)?;
        self.goal_net.validate().map_err(|e| e.under("goal_net"))?;
        if !self.goals_as.is_units() && !self.recording.is_replace() {
            // Step 5.1 then trains the goal network: there is no do-be to record in.
            return Err(FieldError::new(
                "recording",
                "applies to do-be units; with goals_as=inputs the goal network learns each success",
            ));
        }
        recording::validate(self.record_margin, self.record_rate)
    }
}

#[cfg(test)]
mod tests {
    use crate::sim::model::preset::Preset;

    #[test]
    fn a_recording_rule_needs_do_be_units() {
        let mut preset = Preset::builtin("paper").unwrap();
        preset.set("alvis.recording=inside-margin").unwrap();
        let err = preset.set("alvis.goals_as=inputs").unwrap_err();
        assert!(err.to_string().contains("recording"), "{err}");
        preset.set("alvis.recording=replace").unwrap();
        preset.set("alvis.goals_as=inputs").unwrap();
    }
}
