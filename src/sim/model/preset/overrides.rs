//! `--set name=value`: any field of a preset, named by its dotted path in the
//! preset file, with the value read by the type that deserialises that field.
//!
//! The preset becomes a `serde_json` tree (exact for every `f64` and `u64`),
//! the node at the path is replaced by the value's text read as RON, and the
//! tree is deserialised back into a [`Preset`]: each field's own type, serde's
//! own messages and the preset's validation decide what is accepted, so no
//! table of names and parsers can drift from the schema.
//!
//! Paths: `alvis.k_r`; an element of a list or pair by its index
//! (`robot.segment_lengths.2`) or, in a point, by `x` and `y`
//! (`goals.center.x`). A whole list, point or target is set in RON:
//! `robot.segment_lengths=[0.2,0.2,0.2,0.2,0.2]`, `robot.anchor=(0.1,0)`,
//! `reach.target=Arrow(head:(0.1,0.5),tail:(0,0.4))`. Named values take their
//! command-line spelling (`alvis.variant=figure4-literal`).

use serde_json::Value;

use crate::sim::model::choice::kebab;
use crate::sim::model::error::FieldError;
use crate::sim::model::preset::Preset;

/// The preset with `assignment` (`name=value`) applied and validated.
pub fn apply(preset: &Preset, assignment: &str) -> Result<Preset, FieldError> {
    let (name, text) = assignment
        .split_once('=')
        .ok_or_else(|| FieldError::new(assignment, "expected name=value, for example alvis.k_r=2.0"))?;
    let (name, text) = (name.trim(), text.trim());
    let mut tree = serde_json::to_value(preset).expect("a preset always serialises");
    let slot = node(&mut tree, name).ok_or_else(|| unknown(name))?;
    *slot = value_of(text, slot).map_err(|problem| FieldError::new(name, problem))?;
    let changed: Preset = serde_json::from_value(tree).map_err(|e| {
        let message = e.to_string();
        if message.starts_with("unknown field") {
            unknown(name)
        } else {
            FieldError::new(name, spelled_as_on_the_command_line(&message))
        }
    })?;
    changed.validate()?;
    Ok(changed)
}

/// Every name `--set` takes, sorted, from the preset types themselves.
pub fn names() -> Vec<String> {
    super::schema::names()
}

/// An unknown name, with the nearest known one when it is close (a typo)
/// and every known one.
fn unknown(name: &str) -> FieldError {
    let known = names();
    let nearest = known
        .iter()
        .map(|k| (edit_distance(name, k), k))
        .min()
        .filter(|(d, _)| *d <= 2.max(name.len() / 4))
        .map_or(String::new(), |(_, k)| format!(" (did you mean {k}?)"));
    FieldError::new(name, format!("unknown parameter{nearest}; known: {}", known.join(", ")))
}

/// Levenshtein distance, in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substituted = diagonal + usize::from(ca != *cb);
            diagonal = row[j + 1];
            row[j + 1] = substituted.min(row[j] + 1).min(diagonal + 1);
        }
    }
    row[b.len()]
}

/// The node a dotted path names; a missing field of a struct is added (as
/// null when last, else as a struct with no fields given), for serde to
/// accept as a field left at its default or refuse.
fn node<'a>(tree: &'a mut Value, path: &str) -> Option<&'a mut Value> {
    let mut parts = path.split('.').peekable();
    let mut at = tree;
    while let Some(part) = parts.next() {
        let last = parts.peek().is_none();
        at = match at {
            Value::Object(fields) if is_struct(fields) => {
                if !fields.contains_key(part) {
                    let missing = if last {
                        Value::Null
                    } else {
                        Value::Object(serde_json::Map::new())
                    };
                    fields.insert(part.to_string(), missing);
                }
                fields.get_mut(part)?
            }
            Value::Array(items) => {
                let i = match (part, items.len()) {
                    ("x", 2) => 0,
                    ("y", 2) => 1,
                    _ => part.parse::<usize>().ok()?,
                };
                items.get_mut(i)?
            }
            _ => return None,
        };
    }
    Some(at)
}

/// A struct's fields, as opposed to an enum variant with data (`{"Pose":
/// {...}}`), which is set whole.
fn is_struct(fields: &serde_json::Map<String, Value>) -> bool {
    !(fields.len() == 1 && fields.keys().all(|k| k.starts_with(|c: char| c.is_ascii_uppercase())))
}

/// The value's text as the tree node it replaces: RON for numbers, lists,
/// points and variants with data; a name for a named value or a string.
/// The most of a refused value a message repeats.
const QUOTED: usize = 48;

/// A refused value, its start only when it is long, so that the message
/// stays one readable line.
fn elided(text: &str) -> String {
    let n = text.chars().count();
    if n <= QUOTED {
        text.to_string()
    } else {
        let start: String = text.chars().take(QUOTED).collect();
        format!("{start}… ({n} characters)")
    }
}

/// [`elided`] in quotes.
fn quoted(text: &str) -> String {
    format!("'{}'", elided(text))
}

fn value_of(text: &str, old: &Value) -> Result<Value, String> {
    if let Ok(number) = ron::from_str::<f64>(text)
        && !number.is_finite()
    {
        return Err(format!("must be a finite number, got {}", elided(text)));
    }
    if let Some((variant, data)) = variant_with_data(text) {
        let data = ron::from_str::<Value>(data).map_err(|e| format!("{} is not valid: {}", quoted(text), e.code))?;
        return Ok(Value::Object([(variant.to_string(), data)].into_iter().collect()));
    }
    if is_bare_name(text) {
        if old.is_number() {
            return Err(format!("{} is not a number", quoted(text)));
        }
        return Ok(Value::String(text.to_string()));
    }
    let ron_text = if old.is_array() && !text.starts_with(['[', '(']) {
        format!("[{text}]")
    } else {
        text.to_string()
    };
    match ron::from_str::<Value>(&ron_text) {
        Ok(value) => Ok(value),
        // A string field takes any text as it stands.
        Err(_) if old.is_string() => Ok(Value::String(text.to_string())),
        Err(e) => Err(format!("{} is not a value of this field: {}", quoted(text), e.code)),
    }
}

/// A named value (`figure4-literal`, `random`) rather than a number or a
/// structure; `true` and `false` are booleans.
fn is_bare_name(text: &str) -> bool {
    text.starts_with(|c: char| c.is_ascii_alphabetic())
        && text.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        && !matches!(text, "true" | "false" | "inf" | "NaN")
}

/// `Arrow(head: ..)` -> (`Arrow`, `(head: ..)`).
fn variant_with_data(text: &str) -> Option<(&str, &str)> {
    let open = text.find('(')?;
    let (name, data) = text.split_at(open);
    let is_name = name.starts_with(|c: char| c.is_ascii_uppercase()) && name.chars().all(|c| c.is_ascii_alphanumeric());
    is_name.then_some((name, data))
}

/// Serde names variants as files spell them (`Figure4Literal`); the user
/// typed the command line's spelling, so the message uses that.
/// Serde lists each variant under its name and its alias; say each once.
fn spelled_as_on_the_command_line(message: &str) -> String {
    if !message.starts_with("unknown variant") {
        return message.to_string();
    }
    let quoted: Vec<&str> = message.split('`').skip(1).step_by(2).collect();
    let Some((given, expected)) = quoted.split_first() else {
        return message.to_string();
    };
    let mut names: Vec<String> = Vec::new();
    for name in expected.iter().map(|n| kebab(n)) {
        if !names.contains(&name) {
            names.push(name);
        }
    }
    let names: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    let list = match names.as_slice() {
        [one] => one.clone(),
        [a, b] => format!("{a} or {b}"),
        _ => format!("one of {}", names.join(", ")),
    };
    format!("unknown variant `{given}`, expected {list}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::agent::alvis::Variant;
    use crate::sim::model::agent::policy::Policy;
    use crate::sim::model::body::robot::Kind;
    use crate::sim::model::preset::BUILTIN_PRESETS;
    use crate::sim::model::reaching::{Errors, Target};

    fn paper() -> Preset {
        Preset::builtin("paper").unwrap()
    }

    fn set(preset: &Preset, assignment: &str) -> Result<Preset, String> {
        apply(preset, assignment).map_err(|e| e.to_string())
    }

    #[test]
    fn a_long_refused_value_is_quoted_by_its_start() {
        let long = "x".repeat(3000);
        let e = set(&paper(), &format!("alvis.k_r={long}")).unwrap_err();
        assert!(e.len() < 140 && e.contains("(3000 characters)"), "{e}");
        assert_eq!(
            set(&paper(), "alvis.k_r=abc").unwrap_err(),
            "alvis.k_r: 'abc' is not a number"
        );
    }

    #[test]
    fn numbers_names_lists_points_and_targets() {
        let p = paper();
        assert_eq!(set(&p, "alvis.k_r=2").unwrap().alvis.k_r, 2.0);
        assert_eq!(set(&p, "alvis.q = 0.1").unwrap().alvis.q, 0.1);
        assert_eq!(set(&p, "policy=random").unwrap().policy, Policy::Random);
        assert_eq!(
            set(&p, "alvis.variant=figure4-literal").unwrap().alvis.variant,
            Variant::Figure4Literal
        );
        let figure3 = Preset::builtin("figure3").unwrap();
        assert_eq!(set(&figure3, "reach.errors=arrow").unwrap().reach.errors, Errors::Arrow);
        assert_eq!(
            set(&figure3, "reach.errors=all-joints").unwrap().reach.errors,
            Errors::AllJoints
        );
        let lengths = set(&p, "robot.segment_lengths=0.1,0.2,0.3,0.4,0.5").unwrap();
        assert_eq!(lengths.robot.segment_lengths, [0.1, 0.2, 0.3, 0.4, 0.5]);
        assert_eq!(
            set(&p, "robot.segment_lengths.2=0.25").unwrap().robot.segment_lengths[2],
            0.25
        );
        assert_eq!(set(&p, "robot.anchor=(0.5, -0.25)").unwrap().robot.anchor, (0.5, -0.25));
        assert_eq!(set(&p, "goals.center.y=0.625").unwrap().goals.center.1, 0.625);
        assert_eq!(set(&p, "robot.kind=pincer").unwrap().robot.kind, Kind::Pincer);
        assert!(set(&p, "goals.both_hands=true").unwrap().goals.both_hands);
        let target = set(&p, "reach.target=Arrow(head: (0.1, 0.5), tail: (0, 0.4))").unwrap();
        assert_eq!(
            target.reach.target,
            Target::Arrow {
                head: (0.1, 0.5),
                tail: (0.0, 0.4)
            }
        );
        assert_eq!(set(&p, "name=my own").unwrap().name, "my own");
        assert_eq!(set(&p, "seed=18446744073709551615").unwrap().seed, u64::MAX);
    }

    #[test]
    fn refusals_name_the_field_and_the_problem() {
        let p = paper();
        let err = set(&p, "alvis.kr=2").unwrap_err();
        assert!(
            err.starts_with("alvis.kr: unknown parameter (did you mean alvis.k_r?); known: "),
            "{err}"
        );
        assert!(err.contains("robot.kind") && err.contains("goals.both_hands"), "{err}");
        assert_eq!(
            set(&p, "alvis.m=4294967296").unwrap_err(),
            "alvis.m: invalid value: integer `4294967296`, expected u32"
        );
        assert_eq!(
            set(&p, "policy=greedy").unwrap_err(),
            "policy: unknown variant `greedy`, expected `alvis` or `random`"
        );
        assert_eq!(
            set(&p, "alvis.q=inf").unwrap_err(),
            "alvis.q: must be a finite number, got inf"
        );
        assert!(
            set(&p, "alvis.k_r=-1")
                .unwrap_err()
                .starts_with("alvis.k_r: must be greater than 0")
        );
        assert!(set(&p, "alvis.k_r").unwrap_err().contains("expected name=value"));
        assert!(
            set(&p, "robot.segment_lengths=1,2")
                .unwrap_err()
                .starts_with("robot.segment_lengths: ")
        );
    }

    /// Values for the names no shipped preset writes (each at its default).
    const UNWRITTEN: &[(&str, &str)] = &[
        ("alvis.goals_as", "inputs"),
        ("alvis.goal_net.rate", "0.25"),
        ("alvis.goal_net.steps", "20"),
        ("alvis.recording", "inside-margin"),
        ("alvis.record_margin", "0.25"),
        ("alvis.record_rate", "0.75"),
        ("goals.extra", "[(0.5, 0.5)]"),
        ("schedule", "(training_goals: 10, held_out: [0])"),
    ];

    /// Every listed name is taken: set to its own value in each shipped
    /// preset that writes it (which then changes nothing), or, for a field
    /// none writes, to the value above.
    #[test]
    fn every_listed_name_is_accepted() {
        let presets: Vec<Preset> = BUILTIN_PRESETS
            .iter()
            .map(|(n, _)| Preset::builtin(n).unwrap())
            .collect();
        for field in names() {
            let mut tried = false;
            for preset in &presets {
                let tree = serde_json::to_value(preset).unwrap();
                let Some(current) = node(&mut tree.clone(), &field).filter(|v| !v.is_null()).cloned() else {
                    continue;
                };
                let text = ron_text(&current);
                let same = set(preset, &format!("{field}={text}"));
                assert_eq!(same.as_ref(), Ok(preset), "{}: {field}={text}", preset.name);
                tried = true;
            }
            if let Some((_, text)) = UNWRITTEN.iter().find(|(n, _)| *n == field) {
                let changed = set(&presets[0], &format!("{field}={text}"));
                assert!(
                    changed.as_ref().is_ok_and(|p| p != &presets[0]),
                    "{field}={text}: {changed:?}"
                );
                tried = true;
            }
            assert!(
                tried,
                "{field} is listed but no test value sets it: add one to UNWRITTEN"
            );
        }
    }

    /// Every name the preset types accept is listed: at the root and in every
    /// struct on a listed path, serde's own refusal of an unknown field says
    /// which fields it takes, and each is listed (or leads to listed names).
    #[test]
    fn every_accepted_name_is_listed() {
        let listed = names();
        let listed_or_leads_to = |name: &str| listed.iter().any(|n| n == name || n.starts_with(&format!("{name}.")));
        let mut structs: Vec<String> = vec![String::new()];
        for name in &listed {
            let parts: Vec<&str> = name.split('.').collect();
            structs.extend((1..parts.len()).map(|k| parts[..k].join(".")));
        }
        structs.sort();
        structs.dedup();
        for prefix in structs {
            let bogus = if prefix.is_empty() {
                "no_such_field".to_string()
            } else {
                format!("{prefix}.no_such_field")
            };
            let mut tree = serde_json::to_value(paper()).unwrap();
            *node(&mut tree, &bogus).unwrap() = Value::from(1);
            let message = serde_json::from_value::<Preset>(tree).unwrap_err().to_string();
            assert!(
                message.starts_with("unknown field `no_such_field`"),
                "{bogus}: {message}"
            );
            let expected = message.split_once("expected").unwrap().1;
            for field in expected.split('`').skip(1).step_by(2) {
                let full = if prefix.is_empty() {
                    field.to_string()
                } else {
                    format!("{prefix}.{field}")
                };
                assert!(listed_or_leads_to(&full), "{full} is accepted but not listed");
            }
        }
    }

    #[test]
    fn a_near_miss_is_named() {
        let err = set(&paper(), "alvis.recordin=replace").unwrap_err();
        assert!(
            err.starts_with("alvis.recordin: unknown parameter (did you mean alvis.recording?); known: "),
            "{err}"
        );
        let far = set(&paper(), "colour=blue").unwrap_err();
        assert!(far.starts_with("colour: unknown parameter; known: "), "{far}");
        assert_eq!(edit_distance("k_r", "kr"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("flaw", "lawn"), 2);
    }

    /// A tree node written back as the RON a user would type.
    fn ron_text(value: &Value) -> String {
        match value {
            Value::Array(items) => format!("[{}]", items.iter().map(ron_text).collect::<Vec<_>>().join(",")),
            Value::Object(fields) if !is_struct(fields) => {
                let (variant, data) = fields.iter().next().unwrap();
                format!("{variant}{}", ron_text(data))
            }
            Value::Object(fields) => format!(
                "({})",
                fields
                    .iter()
                    .map(|(k, v)| format!("{k}:{}", ron_text(v)))
                    .collect::<Vec<_>>()
                    .join(",")
            ),
            Value::String(s)
                if s.starts_with(|c: char| c.is_ascii_alphabetic()) && s.chars().all(|c| c.is_ascii_alphanumeric()) =>
            {
                s.clone()
            }
            Value::String(s) => format!("{s:?}"),
            other => other.to_string(),
        }
    }
}
