//! A run's state checked for finiteness where it can go bad, cheaply: after
//! each goal (the arm, the units of the goal that just ended, the only ones
//! its search changed, and the goal network if there is one), every [`CHECK_EVERY`] iterations of one long
//! goal, and in full before every save. The validated ranges
//! ([`crate::sim::model::limits`]) keep the arithmetic finite, so a failed check means a
//! range let through a value it should not have: the run stops with the
//! parameters named rather than carrying NaN into its summary or a snapshot.

use crate::sim::model::error::{FieldError, NonFinite};
use crate::sim::model::run::{Event, Run};
use crate::sim::model::validate::Short;

/// Iterations of one goal between two checks.
pub const CHECK_EVERY: u64 = 1 << 16;

impl Run {
    /// Step until `goals` goals have ended (achieved or capped).
    ///
    /// # Panics
    /// When the state stops being finite: the validated ranges rule that
    /// out, so it is a bug, reported with the run's parameters.
    pub fn run_goals(&mut self, goals: usize) {
        if let Err(e) = self.run_goals_checked(goals) {
            panic!("{e} (validation should have refused these parameters)");
        }
    }

    /// Step until `goals` goals have ended, checking the state as
    /// [`Run::check_after`] does; stops at the first failed check.
    pub fn run_goals_checked(&mut self, goals: usize) -> Result<(), NonFinite> {
        while self.history.len() < goals {
            let event = self.step();
            self.check_after(&event)?;
        }
        Ok(())
    }

    fn non_finite(&self, problem: FieldError) -> NonFinite {
        let a = &self.preset.alvis;
        let parameters = [
            ("k_r", a.k_r),
            ("q", a.q),
            ("k_s", a.k_s),
            ("eta", a.eta),
            ("p_plus", a.p_plus),
            ("p_minus", a.p_minus),
            ("xi", a.xi),
            ("strength_cap", a.strength_cap),
            ("init_weight_scale", a.init_weight_scale),
        ]
        .map(|(name, v)| format!("alvis.{name}={}", Short(v)))
        .join(", ");
        NonFinite {
            iteration: self.total_iterations,
            problem,
            parameters,
        }
    }

    /// The arm and goal `t`'s units.
    fn check_goal(&self, t: usize) -> Result<(), NonFinite> {
        let cap = self.preset.alvis.strength_cap;
        if !self.arm.theta.iter().chain(self.arm.x.iter()).all(|v| v.is_finite()) {
            return Err(self.non_finite(FieldError::new("arm", "is not finite")));
        }
        let m = self.alvis.m();
        let units = std::iter::once((format!("alvis.do_be[{t}]"), &self.alvis.do_be[t]))
            .chain((0..m).map(|i| (format!("alvis.dont_be[{}]", t * m + i), &self.alvis.dont_be[t * m + i])));
        for (name, unit) in units {
            if !unit.is_valid(cap) {
                return Err(self.non_finite(FieldError::new(name, "is not finite or out of range")));
            }
        }
        match &self.goal_inputs {
            Some(g) => g
                .net
                .validate()
                .map_err(|e| self.non_finite(e.under("goal_inputs.net"))),
            None => Ok(()),
        }
    }

    /// The check due after the step that returned `event`: the goal that
    /// ended, or the current goal every [`CHECK_EVERY`] of its iterations.
    pub fn check_after(&self, event: &Event) -> Result<(), NonFinite> {
        match event.ended() {
            Some(record) => self.check_goal(record.goal as usize),
            None if self.iterations_this_goal.is_multiple_of(CHECK_EVERY) => self.check_goal(self.goal as usize),
            None => Ok(()),
        }
    }

    /// Everything a load would check, before a save: a run is never written
    /// in a state that the program would then refuse to load.
    pub fn check_all(&self) -> Result<(), NonFinite> {
        self.validate().map_err(|e| self.non_finite(e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::sim::model::run::tests::fresh as run;

    #[test]
    fn a_healthy_run_passes_every_check() {
        let mut run = run();
        for _ in 0..5_000 {
            let event = run.step();
            run.check_after(&event).unwrap();
        }
        run.check_all().unwrap();
    }

    #[test]
    fn a_bad_unit_is_caught_when_its_goal_ends_or_its_search_is_long() {
        let mut run = run();
        let t = run.goal as usize;
        let bad = t * run.alvis.m() + 1;
        run.alvis.dont_be[bad].w_in[3] = f64::NAN;
        let ended = |goal| {
            Event::Capped(crate::sim::model::run::GoalRecord {
                goal,
                iterations: 1,
                capped: true,
                interrupted: false,
            })
        };
        let other = (t as u32 + 1) % run.preset.goals.len() as u32;
        assert!(
            run.check_after(&ended(other)).is_ok(),
            "only the ended goal's units are read"
        );
        let message = run.check_after(&ended(t as u32)).unwrap_err().to_string();
        let unit = format!("alvis.dont_be[{bad}]: is not finite or out of range");
        assert!(message.contains(&unit), "{message}");
        assert!(
            message.contains("with alvis.k_r=1, alvis.q=0.155, alvis.k_s=1,"),
            "{message}"
        );
        run.iterations_this_goal = CHECK_EVERY - 1;
        assert!(run.check_after(&Event::Searching).is_ok());
        run.iterations_this_goal = CHECK_EVERY;
        assert!(run.check_after(&Event::Searching).is_err());
        assert!(run.check_all().is_err());
        run.alvis.dont_be[bad].w_in[3] = 0.0;
        let mut variant = run.clone();
        variant.goal_inputs = Some(Box::new(crate::sim::model::agent::goal_inputs::GoalInputs::new(
            1, &run.arm.x,
        )));
        assert!(variant.check_after(&ended(other)).is_ok());
        variant.goal_inputs.as_mut().unwrap().net.w2[(2, 3)] = f64::INFINITY;
        let message = variant.check_after(&ended(other)).unwrap_err().to_string();
        assert!(message.contains("(goal_inputs.net: contains a NaN"), "{message}");
        run.arm.x[0] = f64::INFINITY;
        assert!(
            run.check_after(&ended(other))
                .unwrap_err()
                .to_string()
                .contains("(arm: is not finite)")
        );
    }
}
