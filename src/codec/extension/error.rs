//! What can go wrong building or decoding an extension body.

use super::AirframeKind;

/// Everything that can go wrong building or decoding an extension body.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ExtensionError {
    /// A physical value is NaN, infinite, negative, or rounds outside the
    /// representable range `min..=max` (in the field's physical unit).
    #[error("{field} = {value} is outside the representable range {min}..={max}")]
    OutOfRange {
        /// Field name as in `spec/extension_fields.csv` (`position_error`
        /// for either error field: the newtype does not know which).
        field: &'static str,
        /// The value given, in the field's physical unit.
        value: f64,
        /// Smallest representable value.
        min: f64,
        /// Largest representable value.
        max: f64,
    },
    /// A raw code is outside `min..=max` (the reserved or "unknown" codes
    /// cannot be used to build a known value).
    #[error("{field} raw code {raw} is outside {min}..={max}")]
    RawOutOfRange {
        /// Field name as in `spec/extension_fields.csv` (`position_error`
        /// for either error field).
        field: &'static str,
        /// The raw code given.
        raw: u16,
        /// Smallest allowed raw code.
        min: u16,
        /// Largest allowed raw code.
        max: u16,
    },
    /// The format version is not 1 (0 and 2–15 are reserved).
    #[error("unknown extension format version {version} (this decoder reads version 1)")]
    UnknownVersion {
        /// The 4-bit version received.
        version: u8,
    },
    /// Candidate code 0 is reserved.
    #[error("candidate 0 is reserved (allowed: 1, 2, 3)")]
    ReservedCandidate,
    /// Broadcast interval code 0 is reserved.
    #[error("broadcast interval code 0 is reserved (allowed: 1..=65534, 65535 = unknown)")]
    ReservedInterval,
    /// The airframe kind contradicts the candidate: Candidate 1 sends an
    /// upper bound, Candidates 2 and 3 the actual size.
    #[error("candidate {candidate} requires airframe kind {expected:?}, got {airframe_kind:?}")]
    Inconsistent {
        /// Candidate code received (1–3).
        candidate: u8,
        /// Airframe kind received.
        airframe_kind: AirframeKind,
        /// Airframe kind that candidate requires.
        expected: AirframeKind,
    },
}

impl ExtensionError {
    /// The spec-table name of the field the error is about. For
    /// [`ExtensionError::Inconsistent`] (which involves two fields) this is
    /// `"airframe_kind"`.
    pub const fn field(&self) -> &'static str {
        match self {
            Self::OutOfRange { field, .. } | Self::RawOutOfRange { field, .. } => field,
            Self::UnknownVersion { .. } => "format_version",
            Self::ReservedCandidate => "candidate",
            Self::ReservedInterval => "interval",
            Self::Inconsistent { .. } => "airframe_kind",
        }
    }
}
