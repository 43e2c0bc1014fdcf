//! Latitude, longitude and altitude.

use core::ops::RangeInclusive;

use super::refusal::{refused_f32, refused_f64};
use super::rounding::{round_f64, within_f64};
use crate::error::EncodeError;

/// A latitude or longitude in units of 1e-7 degree (signed 32-bit on the wire).
///
/// 0 (with the other coordinate 0) means unknown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Angle(i32);

/// A latitude, 1e-7 degree.
pub type Latitude = Angle;
/// A longitude, 1e-7 degree.
pub type Longitude = Angle;

impl Angle {
    /// Latitude from degrees in [-90, 90]: `round(deg·1e7)` in binary64, as `encodeLatLon`.
    #[inline]
    pub fn latitude(field: &'static str, degrees: f64) -> Result<Self, EncodeError> {
        Self::checked(field, degrees, 90.0)
    }

    /// Longitude from degrees in [-180, 180].
    #[inline]
    pub fn longitude(field: &'static str, degrees: f64) -> Result<Self, EncodeError> {
        Self::checked(field, degrees, 180.0)
    }

    #[inline(always)]
    fn checked(field: &'static str, degrees: f64, limit: f64) -> Result<Self, EncodeError> {
        // One test refuses NaN, infinities and values outside ±limit.
        if !within_f64(degrees, limit) {
            return Err(refused_f64(field, degrees, limit));
        }
        Ok(Self::from_in_range(degrees))
    }

    /// True for what [`Angle::latitude`] accepts: |degrees| ≤ 90.
    #[inline(always)]
    pub(crate) fn encodable_latitude(degrees: f64) -> bool {
        within_f64(degrees, 90.0)
    }

    /// True for what [`Angle::longitude`] accepts: |degrees| ≤ 180.
    #[inline(always)]
    pub(crate) fn encodable_longitude(degrees: f64) -> bool {
        within_f64(degrees, 180.0)
    }

    /// The constructors' value of degrees they accept.
    #[inline(always)]
    pub(crate) fn from_in_range(degrees: f64) -> Self {
        // |round(180·1e7)| = 1.8e9 < 2^31: no clamp is ever reached.
        Self(round_f64(degrees * 1e7))
    }

    /// The raw value, 1e-7 degree.
    pub const fn from_raw(raw: i32) -> Self {
        Self(raw)
    }

    /// The raw value, 1e-7 degree.
    pub const fn raw(self) -> i32 {
        self.0
    }

    /// Degrees, as `decodeLatLon` (`raw / 1e7` in binary64).
    #[inline]
    pub fn degrees(self) -> f64 {
        self.0 as f64 / 10_000_000.0
    }
}

/// An altitude, height, area ceiling or floor: `(metres + 1000) / 0.5` as u16.
///
/// Raw 0 is −1000 m, the reference's "invalid/unknown" (`INV_ALT`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Altitude(u16);

impl Altitude {
    /// Unknown (−1000 m on the wire).
    pub const UNKNOWN: Self = Self(0);
    /// Lowest encodable altitude, m (the reference's range check).
    pub const MIN_METRES: f32 = -1000.0;
    /// Highest encodable altitude, m.
    pub const MAX_METRES: f32 = 31767.5;

    /// From metres in [−1000, 31767.5]: `roundf((m + 1000) / 0.5)` in binary32,
    /// as `encodeAltitude`.
    #[inline]
    pub fn from_metres(field: &'static str, metres: f32) -> Result<Self, EncodeError> {
        // NaN fails the range test too; the refusal says which it was.
        if !Self::RANGE.contains(&metres) {
            return Err(refused_f32(field, metres, Self::MIN_METRES, Self::MAX_METRES, None));
        }
        Ok(Self::from_in_range(metres))
    }

    /// The range [`Altitude::from_metres`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = Self::MIN_METRES..=Self::MAX_METRES;

    /// [`Altitude::from_metres`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(metres: f32) -> Self {
        // y = (m + 1000) / 0.5 is in [0, 65535] (the reference's clamp is
        // never reached; / 0.5 is exact), and roundf(y) = trunc(y + ½) with
        // the sum in binary32: the sum is exact, or rounds without crossing
        // an integer, for every y ≥ 0 but ½ − 2⁻²⁵, and that y is not an
        // altitude's (m + 1000 is a multiple of 2⁻¹⁵ here). One add and a
        // conversion instead of the magic-number rounding and its tie test;
        // `altitude_rounding_is_roundf` holds it at every float near −1000
        // and at every half step.
        Self::from_offset_metres(metres + Self::OFFSET_METRES)
    }

    /// [`Altitude::from_in_range`] of `m + 1000` (in [0, 32767.5]).
    #[inline(always)]
    pub(crate) fn from_offset_metres(offset: f32) -> Self {
        Self((offset / 0.5 + 0.5) as u16)
    }

    /// `m + 1000`: the metres above the lowest encodable altitude.
    pub(crate) const OFFSET_METRES: f32 = -Self::MIN_METRES;

    /// The raw value.
    pub const fn from_raw(raw: u16) -> Self {
        Self(raw)
    }

    /// The raw value.
    pub const fn raw(self) -> u16 {
        self.0
    }

    /// Metres (`raw·0.5 − 1000` in binary32), or `None` when unknown.
    #[inline]
    pub fn metres(self) -> Option<f32> {
        if self.0 == 0 { None } else { Some(self.wire_metres()) }
    }

    /// Metres including the sentinel: −1000 when unknown (the reference's float).
    #[inline]
    pub fn wire_metres(self) -> f32 {
        self.0 as f32 * 0.5 - 1000.0
    }
}
