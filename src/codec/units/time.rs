//! Timestamps: tenths after the hour (Location) and seconds since 2019 (System, Authentication).

use core::ops::RangeInclusive;

use super::refusal::unknown_or_refused;
use super::rounding::round_nonnegative_f32;
use crate::error::EncodeError;

/// Time of the Location fix, tenths of a second after the full hour (u16).
/// 0xFFFF is "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct TenthsAfterHour(u16);

impl TenthsAfterHour {
    /// Unknown (0xFFFF, 65535 s in the reference's float).
    pub const UNKNOWN: Self = Self(0xFFFF);

    /// From seconds in [0, 3600] or exactly 65535 (unknown): `roundf(s·10)`.
    #[inline]
    pub fn from_seconds(seconds: f32) -> Result<Self, EncodeError> {
        if !Self::RANGE.contains(&seconds) {
            return Self::outside_range(seconds);
        }
        Ok(Self::from_in_range(seconds))
    }

    /// The range [`TenthsAfterHour::from_seconds`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = 0.0..=3600.0;

    /// [`TenthsAfterHour::from_seconds`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(seconds: f32) -> Self {
        // s·10 ≤ 36000 (rounding is monotonic and 36000 is exact): the
        // reference's clamp is never reached.
        Self(round_nonnegative_f32(seconds * 10.0) as u16)
    }

    /// `from_seconds` outside [0, 3600]: the sentinel 65535 or a refusal.
    #[inline(always)]
    fn outside_range(seconds: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("timestamp", seconds, 0.0, 3600.0, 65535.0).map(|()| Self::UNKNOWN)
    }

    /// From the raw value.
    pub const fn from_raw(raw: u16) -> Self {
        Self(raw)
    }

    /// The raw value.
    pub const fn raw(self) -> u16 {
        self.0
    }

    /// Seconds after the hour, or `None` when unknown. Raw values above 36000
    /// are returned as they are (`raw / 10`), as the reference does.
    #[inline]
    pub fn seconds(self) -> Option<f32> {
        // Off Arm the reference's division itself: one `divss`, which runs
        // beside the rest (on a Cortex-M4F a `vdiv.f32` is 14 cycles and
        // the table form below is cheaper).
        let seconds = if cfg!(target_arch = "arm") { tenths_to_seconds(self.0) } else { self.0 as f32 / 10.0 };
        (self != Self::UNKNOWN).then_some(seconds)
    }
}

/// `raw / 10.0f` in binary32 without the division: whole seconds plus the
/// tenths' own binary32 value. A test holds it equal to the division for
/// every u16; the integer division by 10 is a multiply and a shift.
#[inline(always)]
pub(super) fn tenths_to_seconds(raw: u16) -> f32 {
    /// `t / 10.0f` for t in 0..10.
    const TENTHS: [f32; 10] = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];
    let (whole, tenths) = (raw / 10, usize::from(raw % 10));
    whole as f32 + TENTHS.get(tenths).copied().unwrap_or(0.0)
}

/// Seconds since 2019-01-01 00:00:00 UTC (System and Authentication timestamps).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, PartialOrd, Ord)]
pub struct Since2019(pub u32);

impl Since2019 {
    /// Unix time of 2019-01-01 00:00:00 UTC.
    pub const EPOCH_UNIX: u64 = 1_546_300_800;

    /// Seconds since the Unix epoch.
    pub const fn unix_seconds(self) -> u64 {
        self.0 as u64 + Self::EPOCH_UNIX
    }
}
