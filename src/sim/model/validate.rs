//! Small checks shared by every loader: each returns a [`FieldError`] that
//! names the field and what is wrong.

use crate::sim::model::error::FieldError;

/// A number as a message shows it: plainly when that is short, otherwise in
/// scientific notation (`1e308`, not 309 digits; `2.2250738585072014e-308`,
/// not 308 zeros).
pub struct Short(pub f64);

impl std::fmt::Display for Short {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// A finite number.
pub fn finite(field: &str, v: f64) -> Result<(), FieldError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be a finite number, got {}", Short(v)),
        ))
    }
}

/// A finite number in `lo..=hi`.
pub fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), FieldError> {
    finite(field, v)?;
    between(field, [v, lo, hi], |x| Short(x).to_string())
}

/// A value `v` in `lo..=hi`, each shown by `show` in the message.
fn between<T: Copy + PartialOrd>(
    field: &str,
    [v, lo, hi]: [T; 3],
    show: impl Fn(T) -> String,
) -> Result<(), FieldError> {
    if lo <= v && v <= hi {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be between {} and {}, got {}", show(lo), show(hi), show(v)),
        ))
    }
}

/// A finite number above zero.
pub fn positive(field: &str, v: f64) -> Result<(), FieldError> {
    finite(field, v)?;
    if v > 0.0 {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be greater than 0, got {}", Short(v)),
        ))
    }
}

/// A finite number above zero and at most `max`.
pub fn at_most(field: &str, v: f64, max: f64) -> Result<(), FieldError> {
    positive(field, v)?;
    in_range(field, v, 0.0, max)
}

/// A finite number of magnitude at most `max`.
pub fn within(field: &str, v: f64, max: f64) -> Result<(), FieldError> {
    in_range(field, v, -max, max)
}

/// Every number of a list finite.
pub fn all_finite<'a>(field: &str, values: impl IntoIterator<Item = &'a f64>) -> Result<(), FieldError> {
    for (i, v) in values.into_iter().enumerate() {
        if !v.is_finite() {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!("must be a finite number, got {}", Short(*v)),
            ));
        }
    }
    Ok(())
}

/// A count within bounds.
pub fn count(field: &str, v: u64, lo: u64, hi: u64) -> Result<(), FieldError> {
    between(field, [v, lo, hi], |x| x.to_string())
}

/// A file's `format_version` is the one this build reads: the one check every
/// versioned file (preset, network, snapshot) makes first.
pub fn format_version(found: u32, supported: u32) -> Result<(), FieldError> {
    format_version_in(found, supported, supported)
}

/// A format version this build reads: `oldest` to `newest`.
pub fn format_version_in(found: u32, oldest: u32, newest: u32) -> Result<(), FieldError> {
    let reads = if oldest == newest {
        newest.to_string()
    } else {
        format!("{oldest} to {newest}")
    };
    if (oldest..=newest).contains(&found) {
        Ok(())
    } else {
        Err(FieldError::new(
            "format_version",
            format!("version {found} is not supported (this build reads {reads})"),
        ))
    }
}

/// A counter left out of files while it is zero (serde's
/// `skip_serializing_if`), so files of runs that never counted read as before.
#[expect(
    clippy::trivially_copy_pass_by_ref,
    reason = "serde's skip_serializing_if passes a reference"
)]
pub(crate) fn is_zero(n: &u64) -> bool {
    *n == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_numbers_are_printed_short() {
        assert_eq!(Short(f64::MIN_POSITIVE).to_string(), "2.2250738585072014e-308");
        assert_eq!(Short(1e308).to_string(), "1e308");
        assert_eq!(Short(-5e-324).to_string(), "-5e-324");
        assert_eq!(Short(0.01).to_string(), "0.01");
        assert_eq!(Short(176.0).to_string(), "176");
        assert_eq!(Short(f64::NAN).to_string(), "NaN");
        let err = in_range("alvis.q", 4.0, f64::MIN_POSITIVE, std::f64::consts::PI).unwrap_err();
        assert_eq!(
            err.problem,
            "must be between 2.2250738585072014e-308 and 3.141592653589793, got 4"
        );
    }
}
