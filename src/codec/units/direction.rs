//! Direction of travel over ground.

use core::ops::RangeInclusive;

use super::refusal::unknown_or_refused;
use super::rounding::BELOW_HALF;
use crate::error::EncodeError;

/// Direction of travel over ground, clockwise from true north: a u8 and the
/// east/west bit (Location byte 1 bit 1, byte 2). Value = raw + 180·west.
/// 361° is "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Direction {
    raw: u8,
    west: bool,
}

impl Direction {
    /// Unknown (361°).
    pub const UNKNOWN: Self = Self { raw: 181, west: true };

    /// From degrees in [0, 360] or exactly 361 (unknown), as `encodeDirection`:
    /// `roundf`, 360 → 0, below 180 east, otherwise west with raw = d − 180.
    #[inline]
    pub fn from_degrees(degrees: f32) -> Result<Self, EncodeError> {
        if !Self::RANGE.contains(&degrees) {
            return Self::outside_range(degrees);
        }
        Ok(Self::from_in_range(degrees))
    }

    /// The range [`Direction::from_degrees`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = 0.0..=360.0;

    /// [`Direction::from_degrees`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(degrees: f32) -> Self {
        // 0..=360, then 360 → 0; no branch: selects the compiler turns into
        // conditional moves.
        // roundf(d) = trunc(d + ½) for d ≥ 0, the sum in binary32, but at
        // d = ½ − 2⁻²⁵, whose sum rounds up to 1 (see `altitude_rounding_is_roundf`'s
        // argument in `Altitude::from_in_range`).
        let rounded = i32::from((degrees + 0.5) as u16) - i32::from(degrees.to_bits() == BELOW_HALF);
        let rounded = if rounded == 360 { 0 } else { rounded };
        let west = rounded >= 180;
        Self { raw: (rounded - if west { 180 } else { 0 }) as u8, west }
    }

    /// `from_degrees` outside [0, 360]: the sentinel 361 or a refusal.
    #[inline(always)]
    fn outside_range(degrees: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("direction", degrees, 0.0, 360.0, 361.0).map(|()| Self::UNKNOWN)
    }

    /// From the raw byte and the E/W bit.
    pub const fn from_raw(raw: u8, west: bool) -> Self {
        Self { raw, west }
    }

    /// The raw byte.
    pub const fn raw(self) -> u8 {
        self.raw
    }

    /// The E/W bit (true: 180° is added).
    pub const fn west(self) -> bool {
        self.west
    }

    /// Degrees, or `None` when unknown. Values above 360 other than 361 can
    /// be on the wire (raw up to 255 with the W bit: 435°); they are returned
    /// as they are, as the reference does.
    #[inline]
    pub fn degrees(self) -> Option<f32> {
        // 361 is raw 181 with the W bit and nothing else: one integer test.
        let degrees = self.wire_integer_degrees();
        (degrees != 361).then_some(degrees as f32)
    }

    /// raw + 180·W.
    #[inline(always)]
    const fn wire_integer_degrees(self) -> u16 {
        self.raw as u16 + 180 * self.west as u16
    }

    /// Degrees including the sentinel.
    #[inline]
    pub fn wire_degrees(self) -> f32 {
        // raw + 180·W in integers, then one conversion: the same binary32 as
        // the reference's float addition (both are exact below 2^24).
        self.wire_integer_degrees() as f32
    }
}
