//! The candidate a sender implements and the airframe kind it fixes.

use super::ExtensionError;

/// What the airframe size field means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum AirframeKind {
    /// An upper bound (Candidate 1): the airframe is at most this large.
    UpperBound = 0,
    /// The actual largest dimension (Candidates 2 and 3).
    Actual = 1,
}

/// Which of the paper's three Remote ID candidates the sender implements,
/// i.e. what a receiver may rely on (spec §"What a receiver may rely on").
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(u8)]
pub enum Candidate {
    /// Upper-bound airframe size, actual position error and speed.
    One = 1,
    /// Actual airframe size, position error and speed.
    Two = 2,
    /// As Two, and the Location message's direction and speed are the
    /// track over ground, usable for a direction-dependent radius.
    Three = 3,
}

impl Candidate {
    /// From the 2-bit code; 0 (reserved) and anything above 3 are errors.
    pub const fn from_code(code: u8) -> Result<Self, ExtensionError> {
        match code {
            1 => Ok(Self::One),
            2 => Ok(Self::Two),
            3 => Ok(Self::Three),
            _ => Err(ExtensionError::ReservedCandidate),
        }
    }

    /// The 2-bit code.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The airframe kind this candidate sends: an upper bound for
    /// Candidate 1, the actual size for Candidates 2 and 3.
    pub const fn airframe_kind(self) -> AirframeKind {
        match self {
            Self::One => AirframeKind::UpperBound,
            Self::Two | Self::Three => AirframeKind::Actual,
        }
    }

    /// Whether the Location's direction and speed are declared to be the
    /// track over ground (Candidate 3 only).
    pub const fn declares_track(self) -> bool {
        matches!(self, Self::Three)
    }
}
