//! Ground speed and vertical speed.

use core::ops::RangeInclusive;

use super::refusal::unknown_or_refused;
use super::rounding::round_f32;
use crate::error::EncodeError;

/// Ground speed: a u8 and the multiplier bit (Location byte 1 bit 0, byte 3).
///
/// Multiplier 0: raw·0.25 m/s (0..63.75); multiplier 1: raw·0.75 + 63.75 m/s.
/// Multiplier 1 with raw 255 is 255 m/s, "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HorizontalSpeed {
    raw: u8,
    multiplier: bool,
}

impl HorizontalSpeed {
    /// Unknown (255 m/s).
    pub const UNKNOWN: Self = Self { raw: 255, multiplier: true };
    /// Highest encodable speed, m/s.
    pub const MAX_METRES_PER_SECOND: f32 = 254.25;

    /// From m/s in [0, 254.25] or exactly 255 (unknown), as `encodeSpeedHorizontal`.
    #[inline]
    pub fn from_metres_per_second(metres_per_second: f32) -> Result<Self, EncodeError> {
        let speed = metres_per_second;
        if !Self::RANGE.contains(&speed) {
            return Self::outside_range(speed);
        }
        Ok(Self::from_in_range(speed))
    }

    /// The range [`HorizontalSpeed::from_metres_per_second`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = 0.0..=Self::MAX_METRES_PER_SECOND;

    /// [`HorizontalSpeed::from_metres_per_second`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(speed: f32) -> Self {
        // The reference adds 0.5 and truncates here (not roundf); for
        // non-negative values that is half away from zero too, and this
        // reproduces its binary32 arithmetic exactly.
        if speed <= 255.0 * 0.25 {
            Self { raw: (speed / 0.25 + 0.5) as u8, multiplier: false }
        } else {
            // The reference divides by 0.75; multiplying by 4/3 gives the
            // same raw byte for every binary32 in (63.75, 254.25] (a test
            // tries all 16.7 million) at a fraction of a division's cost.
            // At most 254, so no clamp.
            Self { raw: ((speed - 255.0 * 0.25) * (4.0 / 3.0) + 0.5) as u8, multiplier: true }
        }
    }

    /// `from_metres_per_second` outside [0, 254.25]: the sentinel 255 or a refusal.
    #[inline(always)]
    fn outside_range(speed: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("speed_horizontal", speed, 0.0, Self::MAX_METRES_PER_SECOND, 255.0).map(|()| Self::UNKNOWN)
    }

    /// From the raw byte and the multiplier bit.
    pub const fn from_raw(raw: u8, multiplier: bool) -> Self {
        Self { raw, multiplier }
    }

    /// The raw byte.
    pub const fn raw(self) -> u8 {
        self.raw
    }

    /// The multiplier bit.
    pub const fn multiplier(self) -> bool {
        self.multiplier
    }

    /// m/s, or `None` when unknown.
    #[inline]
    pub fn metres_per_second(self) -> Option<f32> {
        // One test of the raw byte and the bit together, no branch on either.
        let unknown = (self.raw == Self::UNKNOWN.raw) & self.multiplier;
        (!unknown).then_some(self.wire_metres_per_second())
    }

    /// m/s including the sentinel (255 when unknown), as `decodeSpeedHorizontal`.
    #[inline]
    pub fn wire_metres_per_second(self) -> f32 {
        // Both branches of the reference as one: `raw·0.25 + 0` is `raw·0.25`
        // exactly (a non-negative binary32 plus +0 is itself), so a selected
        // scale and offset give its binary32 results without a branch.
        let (scale, offset) = Self::scale_and_offset(self.multiplier);
        self.raw as f32 * scale + offset
    }

    /// m/s = raw·scale + offset, by the multiplier bit.
    #[inline(always)]
    pub(crate) const fn scale_and_offset(multiplier: bool) -> (f32, f32) {
        if multiplier { (0.75, 255.0 * 0.25) } else { (0.25, 0.0) }
    }
}

/// Vertical speed, signed 0.5 m/s steps (Location byte 4). 63 m/s (raw 126)
/// is "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct VerticalSpeed(i8);

impl VerticalSpeed {
    /// Unknown (63 m/s).
    pub const UNKNOWN: Self = Self(126);
    /// Largest encodable magnitude, m/s.
    pub const MAX_METRES_PER_SECOND: f32 = 62.0;

    /// From m/s in [−62, 62] or exactly 63 (unknown): `roundf(v / 0.5)`.
    #[inline]
    pub fn from_metres_per_second(metres_per_second: f32) -> Result<Self, EncodeError> {
        let speed = metres_per_second;
        if !Self::RANGE.contains(&speed) {
            return Self::outside_range(speed);
        }
        Ok(Self::from_in_range(speed))
    }

    /// The range [`VerticalSpeed::from_metres_per_second`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = -Self::MAX_METRES_PER_SECOND..=Self::MAX_METRES_PER_SECOND;

    /// [`VerticalSpeed::from_metres_per_second`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(speed: f32) -> Self {
        // |v / 0.5| ≤ 124 (exact): the reference's clamp to i8 is never reached.
        Self(round_f32(speed / 0.5) as i8)
    }

    /// `from_metres_per_second` outside [−62, 62]: the sentinel 63 or a refusal.
    #[inline(always)]
    fn outside_range(speed: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("speed_vertical", speed, -62.0, 62.0, 63.0).map(|()| Self::UNKNOWN)
    }

    /// From the raw byte.
    pub const fn from_raw(raw: i8) -> Self {
        Self(raw)
    }

    /// The raw byte.
    pub const fn raw(self) -> i8 {
        self.0
    }

    /// m/s, or `None` when unknown.
    #[inline]
    pub fn metres_per_second(self) -> Option<f32> {
        if self == Self::UNKNOWN { None } else { Some(self.wire_metres_per_second()) }
    }

    /// m/s including the sentinel.
    #[inline]
    pub fn wire_metres_per_second(self) -> f32 {
        self.0 as f32 * 0.5
    }
}
