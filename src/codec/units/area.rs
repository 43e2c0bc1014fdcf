//! The operating area radius.

use super::refusal::range_error;
use crate::error::EncodeError;

/// Operating area radius, 10 m steps (System byte 12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct AreaRadius(u8);

impl AreaRadius {
    /// Largest encodable radius, m.
    pub const MAX_METRES: u32 = 2550;

    /// From whole metres ≤ 2550: `radius / 10` with integer division, as
    /// `encodeAreaRadius` (2549 → 2540 m).
    pub fn from_metres(metres: u32) -> Result<Self, EncodeError> {
        if metres > Self::MAX_METRES {
            return Err(range_error("area_radius", metres as f64, 0.0, 2550.0, None));
        }
        Ok(Self((metres / 10) as u8))
    }

    /// From the raw byte.
    pub const fn from_raw(raw: u8) -> Self {
        Self(raw)
    }

    /// The raw byte.
    pub const fn raw(self) -> u8 {
        self.0
    }

    /// Metres.
    pub const fn metres(self) -> u16 {
        self.0 as u16 * 10
    }
}
