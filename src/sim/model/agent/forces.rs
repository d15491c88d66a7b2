//! Why the arm moves: step 3's error split into the do-be's pull s⁺(w⁺ − x)
//! and the winning don't-be's push s⁻(x − w⁻), each run back through the
//! error channel to the joints, and step 4's clipped move. The network is
//! linear in the error, so the two joint parts add up to the e(θ) the move
//! uses (to rounding).

use crate::sim::model::agent::alvis::{Alvis, AlvisParams, limited_step};
use crate::sim::model::agent::arm::{Arm, Body};
use crate::sim::model::body::robot::{Angles, Config};

/// The forces on the arm at its current position, for goal `t`.
#[derive(Clone, Debug, PartialEq)]
pub struct Forces {
    /// The winning don't-be of step 2.
    pub winner: usize,
    /// s⁺(w⁺ − x): towards the do-be's recorded success (zero when ablated).
    pub pull: Config,
    /// s⁻(x − w⁻): away from the winning don't-be (zero when ablated).
    pub push: Config,
    /// k_r · e(θ) of the pull alone.
    pub joint_pull: Angles,
    /// k_r · e(θ) of the push alone.
    pub joint_push: Angles,
    /// k_r · e(θ) of the whole error, as the move uses it.
    pub joint: Angles,
    /// Step 4's Δθ: the joint change clipped at ±q.
    pub delta: Angles,
    /// q, the clip.
    pub q: f64,
}

impl Forces {
    /// Steps 2 to 4 at the arm's position, without moving it.
    pub fn of(alvis: &Alvis, params: &AlvisParams, body: &Body<'_>, arm: &Arm, t: usize) -> Self {
        let attract = &alvis.do_be[t];
        Self::towards(alvis, params, (body, arm), t, (&attract.w_out, attract.strength))
    }

    /// The forces with the attractor `(desired, s⁺)` given: the do-be's, or
    /// the goal network's in the goals-as-inputs variant.
    pub fn towards(
        alvis: &Alvis,
        params: &AlvisParams,
        (body, arm): (&Body<'_>, &Arm),
        t: usize,
        (desired, strength): (&Config, f64),
    ) -> Self {
        let ablation = params.ablation;
        let winner = alvis.winner(t, &arm.x);
        let error = alvis.error_towards((desired, strength), t, winner, &arm.x, ablation);
        let repel = &alvis.dont_bes(t)[winner];
        let pull = if ablation.without_do_bes {
            Config::zeros()
        } else {
            (desired - arm.x) * strength
        };
        let push = if ablation.without_dont_bes {
            Config::zeros()
        } else {
            (arm.x - repel.w_out) * repel.strength
        };
        let through = |e: &Config| Alvis::joint_error(body, &arm.theta, e, ablation) * params.k_r;
        let e_theta = Alvis::joint_error(body, &arm.theta, &error, ablation);
        Self {
            winner,
            joint_pull: through(&pull),
            joint_push: through(&push),
            joint: e_theta * params.k_r,
            delta: limited_step(&e_theta, params.k_r, params.q),
            pull,
            push,
            q: params.q,
        }
    }

    /// Whether joint `j`'s change was cut at ±q.
    pub fn clipped(&self, j: usize) -> bool {
        self.joint[j].abs() > self.q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::preset::Preset;
    use crate::sim::model::run::{Run, body};

    fn grown(name: &str, goals: usize) -> Run {
        let preset = Preset::builtin(name).unwrap();
        let net = preset.builtin_network().unwrap();
        let mut run = Run::new(preset, net);
        run.run_goals(goals);
        for _ in 0..37 {
            run.step();
        }
        run
    }

    #[test]
    fn pull_and_push_add_up_to_the_error_and_the_move() {
        for name in ["paper", "fast", "figure4-literal"] {
            let mut run = grown(name, 30);
            let t = run.goal as usize;
            let b = body(&run.preset, &run.net);
            let forces = Forces::of(&run.alvis, &run.preset.alvis, &b, &run.arm, t);
            let error = run.alvis.error(t, forces.winner, &run.arm.x, run.preset.alvis.ablation);
            assert_eq!(
                forces.pull + forces.push,
                error,
                "{name}: the error is the two parts, bit for bit"
            );
            for j in 0..5 {
                let sum = forces.joint_pull[j] + forces.joint_push[j];
                assert!(
                    (sum - forces.joint[j]).abs() <= 1e-12 * (1.0 + forces.joint[j].abs()),
                    "{name} joint {j}"
                );
                assert!(forces.delta[j].abs() <= forces.q);
                assert_eq!(
                    forces.clipped(j),
                    forces.delta[j].abs() == forces.q && forces.joint[j].abs() > forces.q
                );
            }
            // The move the next iteration makes is exactly Δθ (clipped at the joint limits).
            let before = run.arm.theta;
            run.step();
            let expected = run.preset.robot.clip(&(before + forces.delta));
            assert_eq!(run.arm.theta, expected, "{name}: the move is Δθ");
        }
    }

    #[test]
    fn an_ablated_term_exerts_no_force() {
        let mut run = grown("paper", 10);
        run.preset.alvis.ablation.without_dont_bes = true;
        let b = body(&run.preset, &run.net);
        let forces = Forces::of(&run.alvis, &run.preset.alvis, &b, &run.arm, run.goal as usize);
        assert_eq!(forces.push, Config::zeros());
        assert_eq!(forces.joint_push, Angles::zeros());
    }
}
