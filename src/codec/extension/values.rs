//! The bounded physical values of the body, each checked once when built.

use super::ExtensionError;

/// Round a finite `scaled >= 0` half away from zero.
///
/// `(x + 0.5) as u32` is wrong for x = 0.499_999_999_999_999_94 (the sum
/// rounds up to 1.0), so split off the integer part instead: for
/// `scaled < 2^32` both the truncation and the subtraction are exact.
pub(super) fn round_half_away(scaled: f64) -> u32 {
    let whole = scaled as u32; // saturating truncation; callers keep scaled < 65535
    let frac = scaled - f64::from(whole);
    if frac >= 0.5 { whole.saturating_add(1) } else { whole }
}

/// Quantise `value` (physical unit) to a raw code in `min_raw..=max_raw`,
/// with `per_unit` codes per physical unit.
///
/// Spec §"Encoding rules": NaN, ±∞ and negative values are rejected; the
/// value is multiplied by `per_unit` in f64 and rounded half away from zero;
/// a value whose code falls outside the range is an error, never clipped.
fn quantise(field: &'static str, value: f64, per_unit: f64, min_raw: u16, max_raw: u16) -> Result<u16, ExtensionError> {
    let err = ExtensionError::OutOfRange {
        field,
        value,
        min: f64::from(min_raw) / per_unit,
        max: f64::from(max_raw) / per_unit,
    };
    // NaN fails `is_finite`; -0.0 is not `< 0.0`, so it is accepted as zero.
    if !value.is_finite() || value < 0.0 {
        return Err(err);
    }
    let scaled = value * per_unit;
    if scaled >= f64::from(max_raw) + 0.5 {
        return Err(err);
    }
    let raw = round_half_away(scaled);
    if raw < u32::from(min_raw) {
        return Err(err);
    }
    // raw <= max_raw <= u16::MAX by the check above.
    u16::try_from(raw).map_err(|_| err)
}

pub(super) const fn check_raw(field: &'static str, raw: u16, min: u16, max: u16) -> Result<u16, ExtensionError> {
    if raw < min || raw > max { Err(ExtensionError::RawOutOfRange { field, raw, min, max }) } else { Ok(raw) }
}

/// Largest dimension of the airframe, 0..=655.34 m in 1 cm steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct AirframeSize(pub(super) u16);

impl AirframeSize {
    /// Largest code: 65534 cm = 655.34 m (65535 means unknown).
    pub const MAX_CM: u16 = 0xFFFE;

    /// From centimetres, `0..=65534`.
    pub const fn from_cm(cm: u16) -> Result<Self, ExtensionError> {
        match check_raw("airframe_size", cm, 0, Self::MAX_CM) {
            Ok(v) => Ok(Self(v)),
            Err(e) => Err(e),
        }
    }

    /// From metres, rounded half away from zero to 1 cm. NaN, infinities,
    /// negative values and values that round above 655.34 m are errors.
    pub fn from_metres(metres: f64) -> Result<Self, ExtensionError> {
        quantise("airframe_size", metres, 100.0, 0, Self::MAX_CM).map(Self)
    }

    /// The code in centimetres.
    pub const fn cm(self) -> u16 {
        self.0
    }

    /// The size in metres.
    pub fn metres(self) -> f64 {
        f64::from(self.0) / 100.0
    }
}

/// A 1-σ position error, 0..=65.534 m in 1 mm steps (spec §"Position
/// error" says what σ means and how to convert a receiver's figure).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct PositionError(pub(super) u16);

impl PositionError {
    /// Largest code: 65534 mm = 65.534 m (65535 means unknown).
    pub const MAX_MM: u16 = 0xFFFE;

    /// From millimetres, `0..=65534`.
    pub const fn from_mm(mm: u16) -> Result<Self, ExtensionError> {
        match check_raw("position_error", mm, 0, Self::MAX_MM) {
            Ok(v) => Ok(Self(v)),
            Err(e) => Err(e),
        }
    }

    /// From metres, rounded half away from zero to 1 mm. NaN, infinities,
    /// negative values and values that round above 65.534 m are errors
    /// (spec §"Position error": an error too large to send is the sender's
    /// decision, not the codec's).
    pub fn from_metres(metres: f64) -> Result<Self, ExtensionError> {
        quantise("position_error", metres, 1000.0, 0, Self::MAX_MM).map(Self)
    }

    /// The code in millimetres.
    pub const fn mm(self) -> u16 {
        self.0
    }

    /// The error in metres.
    pub fn metres(self) -> f64 {
        f64::from(self.0) / 1000.0
    }
}

/// The interval Δt between Location updates (= broadcasts), 125 µs to
/// 8.19175 s in 125 µs steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct BroadcastInterval(pub(super) u16);

impl BroadcastInterval {
    /// Codes per second (1 code = 125 µs).
    pub const UNITS_PER_SECOND: u32 = 8000;
    /// Smallest code: 1 = 125 µs (0 is reserved).
    pub const MIN_UNITS: u16 = 1;
    /// Largest code: 65534 = 8.19175 s (65535 means unknown).
    pub const MAX_UNITS: u16 = 0xFFFE;

    /// From 125 µs units, `1..=65534`.
    pub const fn from_units(units: u16) -> Result<Self, ExtensionError> {
        match check_raw("interval", units, Self::MIN_UNITS, Self::MAX_UNITS) {
            Ok(v) => Ok(Self(v)),
            Err(e) => Err(e),
        }
    }

    /// From seconds, rounded half away from zero to 125 µs. A value that
    /// rounds to code 0 (below 62.5 µs) or above 65534 is an error.
    pub fn from_seconds(seconds: f64) -> Result<Self, ExtensionError> {
        quantise("interval", seconds, f64::from(Self::UNITS_PER_SECOND), Self::MIN_UNITS, Self::MAX_UNITS).map(Self)
    }

    /// The code in 125 µs units.
    pub const fn units(self) -> u16 {
        self.0
    }

    /// The interval in seconds.
    pub fn seconds(self) -> f64 {
        f64::from(self.0) / f64::from(Self::UNITS_PER_SECOND)
    }
}
