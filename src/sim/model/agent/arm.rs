//! The arm as the agent knows it: joint angles θ and the current position
//! units X (Figure 4's x₁..x_h).

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::sim::model::body::robot::{Angles, Config, Robot};
use crate::sim::model::choice::Choice;
use crate::sim::model::error::FieldError;
use crate::sim::model::net::fk_net::FkNet;
use crate::sim::model::validate::all_finite;

/// Where the current position units X come from.
///
/// Figure 4 step 4 says "forward propagate to produce a new configuration X'":
/// read literally, X is the network's prediction. The paper's environment,
/// though, reinforces the real arm. `Arm` reads X from the exact kinematics
/// (the robot senses its body); `Network` reads it from the network's forward
/// pass. Goal satisfaction is always judged on the real tip: reinforcement is
/// the environment's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PositionSource {
    /// X from the exact forward kinematics of the trunk.
    #[serde(alias = "arm")]
    Arm,
    /// X from the network's forward pass.
    #[serde(alias = "network")]
    Network,
}

impl Choice for PositionSource {
    const NAMES: &'static [(Self, &'static str, &'static str)] = &[
        (PositionSource::Arm, "arm", "X from the exact forward kinematics"),
        (PositionSource::Network, "network", "X from the network's forward pass"),
    ];
}

/// The fixed parts of the world an agent acts in.
#[derive(Clone, Copy, Debug)]
pub struct Body<'a> {
    /// The robot.
    pub trunk: &'a Robot,
    /// The trained θ → X network.
    pub net: &'a FkNet,
    /// Where X comes from.
    pub source: PositionSource,
}

impl Body<'_> {
    /// The position units X for angles θ.
    pub fn sense(&self, theta: &Angles) -> Config {
        match self.source {
            PositionSource::Arm => self.trunk.forward(theta),
            PositionSource::Network => self.net.forward(theta).output,
        }
    }
}

/// Joint angles and the position units they produce.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arm {
    /// Joint angles θ, radians, within the limits.
    pub theta: Angles,
    /// Current position units X.
    pub x: Config,
}

impl Arm {
    /// The arm at angles θ, sensed through `body`.
    pub fn at(body: &Body<'_>, theta: Angles) -> Self {
        Self {
            x: body.sense(&theta),
            theta,
        }
    }

    /// The arm's invariants: legal angles, and X what the body senses there.
    pub fn validate(&self, body: &Body<'_>) -> Result<(), FieldError> {
        if !body.trunk.is_legal(&self.theta) {
            return Err(FieldError::new(
                "theta",
                "angles must be finite and within the joint limits",
            ));
        }
        all_finite("x", self.x.iter())?;
        if self.x != body.sense(&self.theta) {
            return Err(FieldError::new("x", "is not the configuration of run.arm.theta"));
        }
        Ok(())
    }

    /// Move to θ' (already clipped) and sense the new X'.
    pub fn move_to(&mut self, body: &Body<'_>, theta: Angles) {
        *self = Self::at(body, theta);
    }

    /// The real configuration, which decides whether a goal is satisfied
    /// (borrowed when X already is the real arm).
    pub fn real(&self, body: &Body<'_>) -> Cow<'_, Config> {
        match body.source {
            PositionSource::Arm => Cow::Borrowed(&self.x),
            PositionSource::Network => Cow::Owned(body.trunk.forward(&self.theta)),
        }
    }

    /// The real tip.
    pub fn real_tip(&self, body: &Body<'_>) -> (f64, f64) {
        Robot::tip(&self.real(body))
    }
}
