//! The parameters a run may change while it goes: those Figure 4 reads on
//! every iteration (k_r, q, η, p⁺, p⁻, ξ, the strength cap), the reading of
//! the figure, the position source, the ablations and step 5.1's recording
//! rule. What a run fixed at
//! step 0 (the unit counts, the goals, the trunk, the seed) is not among
//! them. Each is changed by the same `name=value` text `--set` takes, so it
//! is validated by the same code with the same words.

use crate::sim::model::choice::Choice;
use crate::sim::model::error::FieldError;
use crate::sim::model::preset::Preset;

/// A parameter's value as the panel shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// A number.
    Number(f64),
    /// One of a few named values, and the names in order.
    Named(&'static str, &'static [&'static str]),
}

impl Value {
    /// The text `--set` takes for it (every `f64` prints and parses back
    /// exactly).
    pub fn text(self) -> String {
        match self {
            Value::Number(v) => format!("{v}"),
            Value::Named(name, _) => name.to_string(),
        }
    }
}

/// One live parameter.
#[derive(Debug)]
pub struct Live {
    /// Its `--set` name.
    pub name: &'static str,
    /// What a number moves by per `+` or `-` (named values step through
    /// their names).
    pub step: f64,
    read: fn(&Preset) -> Value,
}

const BOOLS: &[&str] = &["false", "true"];
const VARIANTS: &[&str] = &["figure4-literal", "dont-be-output-noise"];
const SOURCES: &[&str] = &["arm", "network"];
const RECORDINGS: &[&str] = &["replace", "inside-margin", "move-towards"];

fn flag(on: bool) -> Value {
    Value::Named(BOOLS[usize::from(on)], BOOLS)
}

/// Every live parameter, in the panel's order.
pub static LIVE: &[Live] = &[
    Live {
        name: "alvis.k_r",
        step: 0.1,
        read: |p| Value::Number(p.alvis.k_r),
    },
    Live {
        name: "alvis.q",
        step: 0.01,
        read: |p| Value::Number(p.alvis.q),
    },
    Live {
        name: "alvis.eta",
        step: 0.05,
        read: |p| Value::Number(p.alvis.eta),
    },
    Live {
        name: "alvis.p_plus",
        step: 0.1,
        read: |p| Value::Number(p.alvis.p_plus),
    },
    Live {
        name: "alvis.p_minus",
        step: 0.05,
        read: |p| Value::Number(p.alvis.p_minus),
    },
    Live {
        name: "alvis.xi",
        step: 0.005,
        read: |p| Value::Number(p.alvis.xi),
    },
    Live {
        name: "alvis.strength_cap",
        step: 0.5,
        read: |p| Value::Number(p.alvis.strength_cap),
    },
    Live {
        name: "alvis.variant",
        step: 1.0,
        read: |p| Value::Named(p.alvis.variant.name(), VARIANTS),
    },
    Live {
        name: "position_source",
        step: 1.0,
        read: |p| Value::Named(p.position_source.name(), SOURCES),
    },
    Live {
        name: "alvis.ablation.without_dont_bes",
        step: 1.0,
        read: |p| flag(p.alvis.ablation.without_dont_bes),
    },
    Live {
        name: "alvis.ablation.without_do_bes",
        step: 1.0,
        read: |p| flag(p.alvis.ablation.without_do_bes),
    },
    Live {
        name: "alvis.ablation.exact_jacobian",
        step: 1.0,
        read: |p| flag(p.alvis.ablation.exact_jacobian),
    },
    Live {
        name: "alvis.recording",
        step: 1.0,
        read: |p| Value::Named(p.alvis.recording.name(), RECORDINGS),
    },
];

/// The goal network's live parameters, shown after [`LIVE`] only when goals
/// are inputs.
pub static GOAL_NET: &[Live] = &[
    Live {
        name: "alvis.goal_net.rate",
        step: 0.05,
        read: |p| Value::Number(p.alvis.goal_net.rate),
    },
    Live {
        name: "alvis.goal_net.steps",
        step: 1.0,
        read: |p| Value::Number(f64::from(p.alvis.goal_net.steps)),
    },
];

/// Every live parameter, [`LIVE`] then [`GOAL_NET`].
pub fn all() -> impl Iterator<Item = &'static Live> {
    LIVE.iter().chain(GOAL_NET)
}

/// The live parameters the panel shows for a run of `preset`, in order:
/// the goal network's only when goals are inputs, after the others, so a
/// row's index is its index in [`all`] either way.
pub fn shown(preset: &Preset) -> impl Iterator<Item = &'static Live> {
    let rows = if preset.alvis.goals_as.is_units() {
        0
    } else {
        GOAL_NET.len()
    };
    LIVE.iter().chain(&GOAL_NET[..rows])
}

/// The panel's row `i` (see [`shown`]).
pub fn row(i: usize) -> Option<&'static Live> {
    all().nth(i)
}

impl Live {
    /// The parameter's value in `preset`.
    pub fn value(&self, preset: &Preset) -> Value {
        (self.read)(preset)
    }

    /// The assignment one step up (or down) from `value`: a number by
    /// [`Live::step`], rounded to the step's grid so that repeated steps
    /// stay readable; a name to the next (or previous) one, round.
    pub fn nudged(&self, value: Value, up: bool) -> String {
        let text = match value {
            Value::Number(v) => {
                let steps = (v / self.step).round() + if up { 1.0 } else { -1.0 };
                // Printing at the step's precision keeps 0.1 + 0.2 from
                // showing as 0.30000000000000004.
                let digits = (-self.step.log10()).ceil().max(0.0) as usize;
                let rounded: f64 = format!("{:.digits$}", steps * self.step)
                    .parse()
                    .expect("a printed number parses");
                Value::Number(rounded).text()
            }
            Value::Named(name, names) => {
                let i = names.iter().position(|n| *n == name).unwrap_or(0);
                let next = if up { i + 1 } else { i + names.len() - 1 } % names.len();
                names[next].to_string()
            }
        };
        format!("{}={text}", self.name)
    }
}

/// The live parameter named `name`.
pub fn find(name: &str) -> Option<&'static Live> {
    all().find(|l| l.name == name)
}

/// Check that `assignment` names a live parameter (the rest of the checking
/// is `--set`'s).
pub fn check(assignment: &str) -> Result<(), FieldError> {
    let name = assignment.split_once('=').map_or(assignment, |(n, _)| n).trim();
    if find(name).is_some() {
        return Ok(());
    }
    let names: Vec<&str> = all().map(|l| l.name).collect();
    Err(FieldError::new(
        name,
        format!(
            "cannot change while the run goes; live parameters: {}",
            names.join(", ")
        ),
    ))
}

/// The assignments that bring every live parameter of `now` back to its
/// value in `preset`, in the panel's order.
pub fn restoring(now: &Preset, preset: &Preset) -> Vec<String> {
    all()
        .filter(|l| l.value(now) != l.value(preset))
        .map(|l| format!("{}={}", l.name, l.value(preset).text()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::agent::alvis::Variant;
    use crate::sim::model::agent::arm::PositionSource;
    use crate::sim::model::preset::DEFAULT_PRESET;

    fn preset() -> Preset {
        Preset::builtin(DEFAULT_PRESET).unwrap()
    }

    #[test]
    fn every_live_name_is_a_set_name_and_reads_back_what_was_set() {
        let mut p = preset();
        for live in all() {
            let up = live.nudged(live.value(&p), true);
            p.set(&up).unwrap_or_else(|e| panic!("{up}: {e}"));
            assert_eq!(format!("{}={}", live.name, live.value(&p).text()), up);
        }
        assert!(VARIANTS.iter().all(|v| Variant::from_name(v).is_ok()));
        assert!(SOURCES.iter().all(|v| PositionSource::from_name(v).is_ok()));
        assert_eq!(
            RECORDINGS,
            crate::sim::model::agent::recording::Recording::names().as_slice()
        );
    }

    #[test]
    fn the_goal_networks_rows_show_only_when_goals_are_inputs() {
        let mut p = preset();
        assert_eq!(shown(&p).count(), LIVE.len());
        p.set("alvis.goals_as=inputs").unwrap();
        let names: Vec<&str> = shown(&p).map(|l| l.name).collect();
        assert_eq!(names[LIVE.len()..], ["alvis.goal_net.rate", "alvis.goal_net.steps"]);
        assert_eq!(row(LIVE.len()).unwrap().name, "alvis.goal_net.rate");
    }

    #[test]
    fn steps_stay_on_the_grid_and_names_go_round() {
        let k_r = find("alvis.k_r").unwrap();
        assert_eq!(k_r.nudged(Value::Number(0.2), true), "alvis.k_r=0.3");
        assert_eq!(k_r.nudged(Value::Number(0.1), false), "alvis.k_r=0");
        let variant = find("alvis.variant").unwrap();
        assert_eq!(
            variant.nudged(Value::Named("dont-be-output-noise", VARIANTS), true),
            "alvis.variant=figure4-literal"
        );
        assert_eq!(
            variant.nudged(Value::Named("figure4-literal", VARIANTS), false),
            "alvis.variant=dont-be-output-noise"
        );
    }

    #[test]
    fn only_live_names_pass_and_restoring_undoes_changes() {
        assert!(check("alvis.k_r=2").is_ok());
        let err = check("alvis.m=3").unwrap_err();
        assert_eq!(err.field, "alvis.m");
        let original = preset();
        let mut p = original.clone();
        p.set("alvis.q=0.2").unwrap();
        p.set("alvis.variant=figure4-literal").unwrap();
        let back = restoring(&p, &original);
        assert_eq!(back.len(), 2, "{back:?}");
        for a in &back {
            p.set(a).unwrap();
        }
        assert_eq!(p, original);
    }
}
