//! The values a sensitivity study gives one parameter: `x0.5` scales the
//! base preset's value (every element of a list, such as the segment
//! lengths), anything else is a value as `--set` takes it.

use serde_json::Value;

use crate::report::sweep::Axis;
use crate::sim::model::error::FieldError;
use crate::sim::model::preset::Preset;

/// One value of a varied parameter, resolved against a base preset.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// As the user wrote it (`x0.5`, `8`): the table's and the plot's label.
    pub label: String,
    /// The `--set` value it stands for at this base (`0.5`, `[0.15,...]`).
    pub value: String,
}

/// The factor `x0.5` (or `×0.5`) stands for, if the text is one.
pub(crate) fn factor(text: &str) -> Option<f64> {
    let rest = text.strip_prefix('x').or_else(|| text.strip_prefix('×'))?;
    rest.parse::<f64>().ok().filter(|f| f.is_finite() && *f >= 0.0)
}

/// The node a dotted `--set` path names in a preset's tree (`x` and `y` are
/// a pair's elements, numbers a list's).
fn node<'a>(tree: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(tree, |at, part| match at {
        Value::Object(fields) => fields.get(part),
        Value::Array(items) => {
            let index = match part {
                "x" => 0,
                "y" => 1,
                _ => part.parse().ok()?,
            };
            items.get(index)
        }
        _ => None,
    })
}

/// `value` times `by`, written as `--set` reads it: integers (counts such
/// as `m`) rounded and kept at least 1, lists element by element.
fn times(value: &Value, by: f64) -> Option<String> {
    match value {
        Value::Number(n) if n.is_u64() => Some(((n.as_f64()? * by).round().max(1.0) as u64).to_string()),
        Value::Number(n) => Some(format!("{}", n.as_f64()? * by)),
        Value::Array(items) => {
            let scaled: Option<Vec<String>> = items.iter().map(|v| times(v, by)).collect();
            Some(format!("[{}]", scaled?.join(",")))
        }
        _ => None,
    }
}

/// A value's size for ordering a grid: the number, or a list's first.
pub(crate) fn magnitude(value: &str) -> f64 {
    let first = value
        .trim_start_matches(['[', '('])
        .split([',', ']', ')'])
        .next()
        .unwrap_or("");
    first.trim().parse().unwrap_or(f64::NAN)
}

/// A value as the tables show it: every number to at most six decimals
/// (`0.11624999999999999`, three quarters of 0.155, is shown `0.11625`;
/// the run used the value itself).
pub(crate) fn shown(value: &str) -> String {
    let number = |t: &str| match t.parse::<f64>() {
        Ok(v) if t.contains('.') => {
            let fixed = format!("{v:.6}");
            fixed.trim_end_matches('0').trim_end_matches('.').to_string()
        }
        _ => t.to_string(),
    };
    let mut out = String::new();
    let mut token = String::new();
    for c in value.chars() {
        if matches!(c, '[' | ']' | '(' | ')' | ',') {
            out.push_str(&number(&token));
            token.clear();
            out.push(c);
        } else {
            token.push(c);
        }
    }
    out.push_str(&number(&token));
    out
}

/// Resolve an axis's values against `base`, checking that each makes a
/// valid preset.
pub fn levels(base: &Preset, axis: &Axis) -> Result<Vec<Level>, FieldError> {
    let tree = serde_json::to_value(base).expect("a preset always serialises");
    axis.values
        .iter()
        .map(|label| {
            let value = match factor(label) {
                Some(by) => node(&tree, &axis.name).and_then(|v| times(v, by)).ok_or_else(|| {
                    FieldError::new(&axis.name, "a factor (x0.5) needs a number or a list of numbers")
                })?,
                None => label.clone(),
            };
            base.clone().set(&format!("{}={value}", axis.name))?;
            Ok(Level {
                label: label.clone(),
                value,
            })
        })
        .collect()
}

/// The axis with its values resolved against `base`, as [`crate::report::sweep`] runs it.
pub fn resolved(base: &Preset, axis: &Axis) -> Result<(Axis, Vec<Level>), FieldError> {
    let levels = levels(base, axis)?;
    let values = levels.iter().map(|l| l.value.clone()).collect();
    Ok((
        Axis {
            name: axis.name.clone(),
            values,
        },
        levels,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Preset {
        Preset::builtin("paper").unwrap()
    }

    fn axis(text: &str) -> Axis {
        text.parse().unwrap()
    }

    #[test]
    fn factors_scale_the_base_value() {
        assert_eq!(factor("x0.25"), Some(0.25));
        assert_eq!(factor("×4"), Some(4.0));
        assert_eq!(factor("0.25"), None);
        assert_eq!(factor("x-1"), None);
        let levels = levels(&paper(), &axis("alvis.k_r=x0.5,x4,3")).unwrap();
        let values: Vec<&str> = levels.iter().map(|l| l.value.as_str()).collect();
        // paper's k_r is 1: halved, quadrupled, and an absolute value.
        assert_eq!(values, ["0.5", "4", "3"]);
        assert_eq!(levels[0].label, "x0.5");
        assert_eq!(magnitude("0.5"), 0.5);
        assert_eq!(magnitude("[0.6,0.5]"), 0.6);
        assert!(magnitude("figure4-literal").is_nan());
        assert_eq!(shown("0.11624999999999999"), "0.11625");
        assert_eq!(shown("[0.24,0.16000000000000003,2]"), "[0.24,0.16,2]");
        assert_eq!(shown("4"), "4");
        assert_eq!(shown("figure4-literal"), "figure4-literal");
    }

    #[test]
    fn counts_round_and_lists_scale_every_element() {
        // m = 4: a quarter is 1, a third rounds to 1, never 0.
        let m = levels(&paper(), &axis("alvis.m=x0.25,x0.1,x2")).unwrap();
        assert_eq!(m.iter().map(|l| l.value.as_str()).collect::<Vec<_>>(), ["1", "1", "8"]);
        let lengths = levels(&paper(), &axis("robot.segment_lengths=x2")).unwrap();
        assert_eq!(lengths[0].value, "[0.6,0.5,0.4,0.3,0.2]");
        let mut p = paper();
        p.set(&format!("robot.segment_lengths={}", lengths[0].value)).unwrap();
        assert_eq!(p.robot.segment_lengths, [0.6, 0.5, 0.4, 0.3, 0.2]);
        let x = levels(&paper(), &axis("goals.center.x=x3")).unwrap();
        assert!((x[0].value.parse::<f64>().unwrap() + 0.3).abs() < 1e-12);
    }

    #[test]
    fn bad_values_are_refused_before_any_work() {
        assert!(levels(&paper(), &axis("alvis.variant=x2")).is_err());
        assert!(levels(&paper(), &axis("alvis.nothing=x2")).is_err());
        assert!(levels(&paper(), &axis("alvis.eta=x100")).is_err(), "eta is at most 1");
    }
}
