//! Small checks shared by every loader: each returns a [`FieldError`] that
//! names the field and what is wrong.

use super::error::FieldError;

/// A finite number.
pub fn finite(field: &str, v: f64) -> Result<(), FieldError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(FieldError::new(field, format!("must be a finite number, got {v}")))
    }
}

/// A finite number in `lo..=hi`.
pub fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), FieldError> {
    finite(field, v)?;
    between(field, v, lo, hi)
}

/// A value in `lo..=hi`.
fn between<T: Copy + PartialOrd + std::fmt::Display>(field: &str, v: T, lo: T, hi: T) -> Result<(), FieldError> {
    if lo <= v && v <= hi {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be between {lo} and {hi}, got {v}"),
        ))
    }
}

/// A finite number above zero.
pub fn positive(field: &str, v: f64) -> Result<(), FieldError> {
    finite(field, v)?;
    if v > 0.0 {
        Ok(())
    } else {
        Err(FieldError::new(field, format!("must be greater than 0, got {v}")))
    }
}

/// Every number of a list finite.
pub fn all_finite<'a>(field: &str, values: impl IntoIterator<Item = &'a f64>) -> Result<(), FieldError> {
    for (i, v) in values.into_iter().enumerate() {
        if !v.is_finite() {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!("must be a finite number, got {v}"),
            ));
        }
    }
    Ok(())
}

/// A count within bounds.
pub fn count(field: &str, v: u64, lo: u64, hi: u64) -> Result<(), FieldError> {
    between(field, v, lo, hi)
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
