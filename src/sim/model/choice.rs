//! The enums a user names (a policy, a mode, a variant of Figure 4...): one
//! spelling each, the kebab-case of the serde name, shared by the command
//! line's possible values, `--set` and preset files.
//!
//! Files keep the serde names (`Figure4Literal`), so snapshots and their
//! checksums stay as they were; every variant also carries the kebab-case
//! spelling as a serde alias, and a test holds the two spellings together.

/// An enum whose values a user can name.
pub trait Choice: Copy + PartialEq + Sized + 'static {
    /// Every value, its name and a one-line description.
    const NAMES: &'static [(Self, &'static str, &'static str)];

    /// The value's name.
    fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(v, _, _)| *v == self)
            .map_or("?", |(_, name, _)| name)
    }

    /// The value of a name.
    fn from_name(text: &str) -> Result<Self, String> {
        Self::NAMES
            .iter()
            .find(|(_, name, _)| *name == text)
            .map(|(v, _, _)| *v)
            .ok_or_else(|| format!("'{text}' is not one of: {}", Self::names().join(", ")))
    }

    /// Every name, in order.
    fn names() -> Vec<&'static str> {
        Self::NAMES.iter().map(|(_, name, _)| *name).collect()
    }
}

/// `DontBeOutputNoise` -> `dont-be-output-noise`, `Figure4Literal` ->
/// `figure4-literal`: a hyphen before every upper-case letter but the first.
pub fn kebab(name: &str) -> String {
    let mut out = String::with_capacity(name.len() + 4);
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 {
                out.push('-');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use serde::Serialize;
    use serde::de::DeserializeOwned;

    use std::fmt;

    use super::*;
    use crate::sim::model::agent::alvis::Variant;
    use crate::sim::model::agent::arm::PositionSource;
    use crate::sim::model::agent::policy::Policy;
    use crate::sim::model::agent::recording::Recording;
    use crate::sim::model::body::robot::Kind;
    use crate::sim::model::preset::RunMode;
    use crate::sim::model::reaching::Errors;

    /// The name is the kebab-case of the serde name, and serde takes it back.
    fn one_spelling<T: Choice + Serialize + DeserializeOwned + fmt::Debug>() {
        for (value, name, about) in T::NAMES {
            let serde_name = serde_json::to_value(value).unwrap();
            assert_eq!(kebab(serde_name.as_str().unwrap()), *name);
            let back: T = serde_json::from_value(serde_json::Value::from(*name)).unwrap();
            assert_eq!(back, *value, "{name}");
            assert!(!about.is_empty());
            assert_eq!(T::from_name(name), Ok(*value));
        }
    }

    #[test]
    fn every_named_enum_has_one_spelling() {
        one_spelling::<Policy>();
        one_spelling::<RunMode>();
        one_spelling::<Variant>();
        one_spelling::<PositionSource>();
        one_spelling::<Errors>();
        one_spelling::<Kind>();
        one_spelling::<Recording>();
    }

    #[test]
    fn kebab_case_of_serde_names() {
        assert_eq!(kebab("DontBeOutputNoise"), "dont-be-output-noise");
        assert_eq!(kebab("Figure4Literal"), "figure4-literal");
        assert_eq!(kebab("AllJoints"), "all-joints");
        assert_eq!(kebab("Alvis"), "alvis");
    }

    #[test]
    fn an_unknown_name_lists_the_known_ones() {
        assert_eq!(
            Policy::from_name("greedy"),
            Err("'greedy' is not one of: alvis, random".to_string())
        );
    }
}
