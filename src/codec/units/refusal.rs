//! The errors a constructor gives for a value it refuses, out of line.

use super::rounding::{is_finite_f64, widen};
use crate::error::EncodeError;

/// The refusal of a binary32 `x` outside [`min`, `max`] (NaN and infinities
/// included): `NotFinite` or `OutOfRange`. Out of line and cold, so each
/// constructor's checked path is one range test.
#[cold]
#[inline(never)]
pub(super) fn refused_f32(field: &'static str, x: f32, min: f32, max: f32, unknown: Option<f32>) -> EncodeError {
    if x.is_finite() {
        EncodeError::OutOfRange {
            field,
            value: widen(x),
            min: widen(min),
            max: widen(max),
            unknown: unknown.map(widen),
        }
    } else {
        EncodeError::NotFinite { field }
    }
}

/// Outside the range: `Ok` for exactly the field's "unknown" sentinel,
/// else [`refused_f32`]. One cold function for every constructor that has
/// a sentinel (a firmware image carries it once).
#[cold]
#[inline(never)]
pub(super) fn unknown_or_refused(
    field: &'static str,
    x: f32,
    min: f32,
    max: f32,
    unknown: f32,
) -> Result<(), EncodeError> {
    if x == unknown { Ok(()) } else { Err(refused_f32(field, x, min, max, Some(unknown))) }
}

/// [`refused_f32`] for a binary64 latitude or longitude.
#[cold]
#[inline(never)]
pub(super) fn refused_f64(field: &'static str, x: f64, limit: f64) -> EncodeError {
    if is_finite_f64(x) {
        EncodeError::OutOfRange { field, value: x, min: -limit, max: limit, unknown: None }
    } else {
        EncodeError::NotFinite { field }
    }
}

pub(super) fn range_error(field: &'static str, value: f64, min: f64, max: f64, unknown: Option<f64>) -> EncodeError {
    EncodeError::OutOfRange { field, value, min, max, unknown }
}
