//! The uNMAC extension body (format version 1): airframe size, position
//! error, broadcast interval Δt and the links that pair it with an aircraft.
//!
//! The normative text is `spec/extension.md`; the bit table is
//! `spec/extension_fields.csv` (checked by `tests/extension_spec.rs`).
//!
//! The body is 21 bytes. It sits at bytes 4–24 of a 25-byte Remote ID
//! message in both carriages, behind a header byte and the three [`MARKER`]
//! bytes:
//!
//! ```text
//! byte   0            1      2    3    4 ............................ 24
//!      +------------+------+----+----+--------------------------------+
//!      | type|proto | 0xC9 | 'u'| 'N'| body (this module)             |
//!      +------------+------+----+----+--------------------------------+
//!        type 0x3 (Self-ID, compatible) or 0xE (native)
//! ```
//!
//! Body, little-endian, bit 0 = least significant:
//!
//! | byte  | field |
//! |-------|-------|
//! | 4     | bits 0–3 format version (1), bits 4–5 candidate (1–3), bit 6 airframe kind, bit 7 reserved |
//! | 5–6   | airframe size, 1 cm, 0xFFFF unknown |
//! | 7–8   | horizontal position error 1-σ, 1 mm, 0xFFFF unknown |
//! | 9–10  | vertical position error 1-σ, 1 mm, 0xFFFF unknown |
//! | 11–12 | broadcast interval Δt, 125 µs, 0 reserved, 0xFFFF unknown |
//! | 13–14 | raw TimeStamp of the Location message qualified |
//! | 15–16 | CRC-16/CCITT-FALSE of the Basic ID's 20 UAS ID bytes |
//! | 17–24 | reserved, zero when sent, kept when received |
//!
//! No-panic contract: every function in this module is total. Decoding
//! takes a fixed-size array, so there is no length to check; all indices
//! are compile-time constants checked below against [`BODY_LEN`].
//!
//! Bounded values are newtypes checked once when built
//! ([`AirframeSize`], [`PositionError`], [`BroadcastInterval`]), so
//! [`ExtensionBody::encode_into`] cannot fail. The airframe kind bit is not
//! a separate field of [`ExtensionBody`]: the candidate determines it
//! (spec §"What a receiver may rely on"), so a body with a contradicting
//! pair cannot be built, only received (and rejected as
//! [`ExtensionError::Inconsistent`]).

use crate::wire::Bytes;
use core::ops::Range;

/// Bytes 1–3 of both carriages: Self-ID description type 201 (0xC9), then
/// the ASCII magic `"uN"`.
pub const MARKER: [u8; 3] = [SELF_ID_DESC_TYPE, b'u', b'N'];

/// Message type of the native carriage: 0xE, the top of the range 0x6–0xE
/// that F3411-22a leaves reserved (spec §"Carriages").
pub const NATIVE_MESSAGE_TYPE: u8 = 0xE;

/// Message type of the compatible carriage: a standard Self-ID message.
pub const SELF_ID_MESSAGE_TYPE: u8 = 0x3;

/// Self-ID description type of the compatible carriage: 201, the first
/// value of the private-use range 201–255.
pub const SELF_ID_DESC_TYPE: u8 = 201;

/// The format version this module reads and writes.
pub const FORMAT_VERSION: u8 = 1;

/// Length of the body in bytes (message bytes 4–24).
pub const BODY_LEN: usize = 21;

/// The value of a 16-bit field that means "unknown" (or, for
/// [`field::LOCATION_TIMESTAMP`], "that Location carries no timestamp").
pub const UNKNOWN_U16: u16 = 0xFFFF;

/// Byte offsets and bit positions of every field, relative to the start of
/// the 25-byte message (not the body). Public because the carriage code and
/// the executable spec table (`tests/extension_spec.rs`) both need them.
pub mod field {
    use core::ops::Range;

    /// Field = a range of bytes.
    pub type Field = Range<usize>;

    /// Message type (bits 4–7) and protocol version (bits 0–3).
    pub const HEADER: usize = 0;
    /// Self-ID description type, 201 in both carriages.
    pub const DESC_TYPE: usize = 1;
    /// ASCII `"uN"`.
    pub const MAGIC: Field = 2..4;
    /// The 21-byte body.
    pub const BODY: Field = 4..25;

    /// Format version, candidate, airframe kind and a reserved bit.
    pub const VERSION_CANDIDATE: usize = 4;
    /// Bits 0–3 of [`VERSION_CANDIDATE`].
    pub const VERSION_SHIFT: u8 = 0;
    /// Width of the format version.
    pub const VERSION_BITS: u8 = 4;
    /// Bits 4–5 of [`VERSION_CANDIDATE`].
    pub const CANDIDATE_SHIFT: u8 = 4;
    /// Width of the candidate.
    pub const CANDIDATE_BITS: u8 = 2;
    /// Bit 6 of [`VERSION_CANDIDATE`].
    pub const AIRFRAME_KIND_SHIFT: u8 = 6;
    /// Bit 7 of [`VERSION_CANDIDATE`]: reserved.
    pub const RESERVED_FLAG_SHIFT: u8 = 7;

    /// Airframe size, u16, 1 cm.
    pub const AIRFRAME_SIZE: Field = 5..7;
    /// Horizontal position error 1-σ, u16, 1 mm.
    pub const HORIZONTAL_ERROR: Field = 7..9;
    /// Vertical position error 1-σ, u16, 1 mm.
    pub const VERTICAL_ERROR: Field = 9..11;
    /// Broadcast interval Δt, u16, 125 µs.
    pub const INTERVAL: Field = 11..13;
    /// Raw TimeStamp of the Location message this body qualifies.
    pub const LOCATION_TIMESTAMP: Field = 13..15;
    /// CRC-16/CCITT-FALSE over the Basic ID's UAS ID.
    pub const UAS_ID_CHECK: Field = 15..17;
    /// Reserved for future fields.
    pub const RESERVED: Field = 17..25;
}

// The body's fields tile message bytes 4..25 with no gap and no overlap.
const _: () = {
    assert!(field::BODY.end - field::BODY.start == BODY_LEN);
    assert!(field::VERSION_CANDIDATE == field::BODY.start);
    assert!(field::AIRFRAME_SIZE.start == field::VERSION_CANDIDATE + 1);
    assert!(field::HORIZONTAL_ERROR.start == field::AIRFRAME_SIZE.end);
    assert!(field::VERTICAL_ERROR.start == field::HORIZONTAL_ERROR.end);
    assert!(field::INTERVAL.start == field::VERTICAL_ERROR.end);
    assert!(field::LOCATION_TIMESTAMP.start == field::INTERVAL.end);
    assert!(field::UAS_ID_CHECK.start == field::LOCATION_TIMESTAMP.end);
    assert!(field::RESERVED.start == field::UAS_ID_CHECK.end);
    assert!(field::RESERVED.end == field::BODY.end);
    assert!(field::RESERVED.end - field::RESERVED.start == 8);
};

/// Index into the body of a message offset.
const fn at(message_offset: usize) -> usize {
    message_offset - field::BODY.start
}

fn get_u16(body: &[u8; BODY_LEN], f: Range<usize>) -> u16 {
    u16::from_le_bytes([body[at(f.start)], body[at(f.start) + 1]])
}

fn put_u16(body: &mut [u8; BODY_LEN], f: Range<usize>, v: u16) {
    let [lo, hi] = v.to_le_bytes();
    body[at(f.start)] = lo;
    body[at(f.start) + 1] = hi;
}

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

/// Round a finite `scaled >= 0` half away from zero.
///
/// `(x + 0.5) as u32` is wrong for x = 0.499_999_999_999_999_94 (the sum
/// rounds up to 1.0), so split off the integer part instead: for
/// `scaled < 2^32` both the truncation and the subtraction are exact.
fn round_half_away(scaled: f64) -> u32 {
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

const fn check_raw(field: &'static str, raw: u16, min: u16, max: u16) -> Result<u16, ExtensionError> {
    if raw < min || raw > max { Err(ExtensionError::RawOutOfRange { field, raw, min, max }) } else { Ok(raw) }
}

/// Largest dimension of the airframe, 0..=655.34 m in 1 cm steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct AirframeSize(u16);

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
pub struct PositionError(u16);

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
pub struct BroadcastInterval(u16);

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

/// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no
/// reflection, no final XOR. Check value: 0x29B1 for `"123456789"`.
pub const fn crc16_ccitt_false(data: &[u8]) -> u16 {
    let mut crc: u16 = 0xFFFF;
    let mut i = 0;
    while i < data.len() {
        crc ^= (data[i] as u16) << 8;
        let mut bit = 0;
        while bit < 8 {
            crc = if crc & 0x8000 != 0 { (crc << 1) ^ 0x1021 } else { crc << 1 };
            bit += 1;
        }
        i += 1;
    }
    crc
}

/// The UAS ID check of bytes 15–16: CRC-16/CCITT-FALSE over the 20 UAS ID
/// bytes of the aircraft's Basic ID message (its bytes 2–21), padding
/// included.
pub const fn uas_id_check(uas_id: &[u8; 20]) -> u16 {
    crc16_ccitt_false(uas_id)
}

/// The 21-byte extension body, format version 1.
///
/// `None` stands for the "unknown" code 0xFFFF of a field.
///
/// ```
/// use ridx::extension::{BroadcastInterval, Candidate, ExtensionBody, ExtensionError};
///
/// let body = ExtensionBody { interval: Some(BroadcastInterval::from_seconds(0.02)?), ..ExtensionBody::new(Candidate::One) };
/// let bytes = body.encode(); // message bytes 4–24
/// assert_eq!(bytes[0], 0x11); // version 1, candidate 1, upper bound
/// assert_eq!(ExtensionBody::decode(&bytes), Ok(body));
/// let mut reserved = bytes;
/// reserved[0] = 0x01; // candidate 0
/// assert_eq!(ExtensionBody::decode(&reserved), Err(ExtensionError::ReservedCandidate));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "serde_repr::BodyRepr", into = "serde_repr::BodyRepr"))]
pub struct ExtensionBody {
    /// Which candidate; it also fixes the airframe kind bit.
    pub candidate: Candidate,
    /// Airframe size: an upper bound (Candidate 1) or actual (2, 3).
    pub airframe_size: Option<AirframeSize>,
    /// Horizontal position error, 1-σ.
    pub horizontal_error: Option<PositionError>,
    /// Vertical position error, 1-σ.
    pub vertical_error: Option<PositionError>,
    /// Location update / broadcast interval Δt.
    pub interval: Option<BroadcastInterval>,
    /// Raw TimeStamp (1/10 s after the hour) of the Location message this
    /// body qualifies, 0xFFFF when that Location has none. Compared, never
    /// interpreted, so any value is kept.
    pub location_timestamp: u16,
    /// [`uas_id_check`] of the aircraft's Basic ID.
    pub uas_id_check: u16,
    /// Bit 7 of byte 4: reserved, sent as 0, kept when received.
    pub reserved_flag: bool,
    /// Bytes 17–24: reserved, sent as zeros, kept when received.
    pub reserved: [u8; 8],
}

impl ExtensionBody {
    /// A body for `candidate` with every value unknown, no Location
    /// timestamp and a zero UAS ID check.
    pub const fn new(candidate: Candidate) -> Self {
        Self {
            candidate,
            airframe_size: None,
            horizontal_error: None,
            vertical_error: None,
            interval: None,
            location_timestamp: UNKNOWN_U16,
            uas_id_check: 0,
            reserved_flag: false,
            reserved: [0; 8],
        }
    }

    /// The airframe kind sent, fixed by the candidate.
    pub const fn airframe_kind(&self) -> AirframeKind {
        self.candidate.airframe_kind()
    }

    /// The Location timestamp in tenths of a second after the hour, or
    /// `None` for 0xFFFF.
    pub const fn location_timestamp_tenths(&self) -> Option<u16> {
        if self.location_timestamp == UNKNOWN_U16 { None } else { Some(self.location_timestamp) }
    }

    /// Write the body to message bytes 4–24.
    pub fn encode_into(&self, out: &mut [u8; BODY_LEN]) {
        let b4 = (FORMAT_VERSION << field::VERSION_SHIFT)
            | (self.candidate.code() << field::CANDIDATE_SHIFT)
            | ((self.airframe_kind() as u8) << field::AIRFRAME_KIND_SHIFT)
            | (u8::from(self.reserved_flag) << field::RESERVED_FLAG_SHIFT);
        out[at(field::VERSION_CANDIDATE)] = b4;
        let size = self.airframe_size.map_or(UNKNOWN_U16, AirframeSize::cm);
        put_u16(out, field::AIRFRAME_SIZE, size);
        let h = self.horizontal_error.map_or(UNKNOWN_U16, PositionError::mm);
        put_u16(out, field::HORIZONTAL_ERROR, h);
        let v = self.vertical_error.map_or(UNKNOWN_U16, PositionError::mm);
        put_u16(out, field::VERTICAL_ERROR, v);
        let dt = self.interval.map_or(UNKNOWN_U16, BroadcastInterval::units);
        put_u16(out, field::INTERVAL, dt);
        put_u16(out, field::LOCATION_TIMESTAMP, self.location_timestamp);
        put_u16(out, field::UAS_ID_CHECK, self.uas_id_check);
        out[at(field::RESERVED.start)..at(field::RESERVED.end)].copy_from_slice(&self.reserved);
    }

    /// The body as 21 bytes.
    pub fn encode(&self) -> [u8; BODY_LEN] {
        let mut out = [0; BODY_LEN];
        self.encode_into(&mut out);
        out
    }

    /// Read message bytes 4–24.
    ///
    /// Checks, in this order: format version, candidate, airframe kind
    /// against the candidate, interval code 0. Everything else decodes.
    pub fn decode(body: &[u8; BODY_LEN]) -> Result<Self, ExtensionError> {
        let b4 = body[at(field::VERSION_CANDIDATE)];
        let bits = |shift: u8, width: u8| (b4 >> shift) & ((1u8 << width) - 1);

        // Spec: "bits 0–3 format version (this is version 1; 0 and 2–15
        // reserved → decode error UnknownVersion)".
        let version = bits(field::VERSION_SHIFT, field::VERSION_BITS);
        if version != FORMAT_VERSION {
            return Err(ExtensionError::UnknownVersion { version });
        }
        // Spec: "bits 4–5 candidate (1, 2, 3; 0 reserved → error)".
        let code = bits(field::CANDIDATE_SHIFT, field::CANDIDATE_BITS);
        let candidate = Candidate::from_code(code)?;
        // Spec: "Candidate 1 airframe is an upper bound (airframe kind must
        // be 0), 2 and 3 the actual size (kind 1)".
        let airframe_kind =
            if bits(field::AIRFRAME_KIND_SHIFT, 1) == 0 { AirframeKind::UpperBound } else { AirframeKind::Actual };
        let expected = candidate.airframe_kind();
        if airframe_kind != expected {
            return Err(ExtensionError::Inconsistent { candidate: code, airframe_kind, expected });
        }
        // Spec: "bit 7 reserved (0)" — ignored but kept, like bytes 17–24.
        let reserved_flag = bits(field::RESERVED_FLAG_SHIFT, 1) != 0;

        let known = |raw: u16| (raw != UNKNOWN_U16).then_some(raw);
        // 0..=65534 are all valid sizes and errors; 0xFFFF = unknown.
        let airframe_size = known(get_u16(body, field::AIRFRAME_SIZE)).map(AirframeSize);
        let horizontal_error = known(get_u16(body, field::HORIZONTAL_ERROR)).map(PositionError);
        let vertical_error = known(get_u16(body, field::VERTICAL_ERROR)).map(PositionError);
        // Spec: "0 reserved (invalid → decode error); 0xFFFF = unknown".
        let interval = match get_u16(body, field::INTERVAL) {
            0 => return Err(ExtensionError::ReservedInterval),
            raw => known(raw).map(BroadcastInterval),
        };
        let mut reserved = [0; 8];
        reserved.copy_from_slice(&body[at(field::RESERVED.start)..at(field::RESERVED.end)]);
        Ok(Self {
            candidate,
            airframe_size,
            horizontal_error,
            vertical_error,
            interval,
            location_timestamp: get_u16(body, field::LOCATION_TIMESTAMP),
            uas_id_check: get_u16(body, field::UAS_ID_CHECK),
            reserved_flag,
            reserved,
        })
    }
}

/// Which message carries the extension body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Carriage {
    /// A Self-ID message (type 3) with description type 201 and magic `"uN"`:
    /// legacy receivers and strict pack decoders accept it.
    SelfId,
    /// Message type 0xE: for next-generation receivers; strict pack decoders
    /// refuse a pack that holds it.
    Native,
}

/// A uNMAC extension message: the body and the message that carries it.
///
/// Like the standard messages, the value is its 25-byte wire image (checked
/// once, when decoded or built): [`Extension::body`] reads the fields.
///
/// ```
/// use ridx::Message;
/// use ridx::extension::{AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, PositionError};
///
/// let body = ExtensionBody {
///     airframe_size: Some(AirframeSize::from_metres(0.92)?),
///     horizontal_error: Some(PositionError::from_metres(1.9)?),
///     interval: Some(BroadcastInterval::from_seconds(0.1)?),
///     ..ExtensionBody::new(Candidate::Two)
/// };
/// let bytes = Extension::new(Carriage::SelfId, body).encode();
/// // A legacy receiver sees a Self-ID of description type 201; ridx sees the extension.
/// assert_eq!((bytes[0] >> 4, bytes[1]), (0x3, 201));
/// let Message::Extension(received) = Message::decode(&bytes)? else { panic!("the extension") };
/// assert_eq!(received.body(), body);
/// assert_eq!(received.body().horizontal_error.map(PositionError::metres), Some(1.9));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Extension(Bytes);

wire_image!(Extension);

impl Extension {
    /// An extension in the given carriage with protocol version 2.
    pub fn new(carriage: Carriage, body: ExtensionBody) -> Self {
        let mut b = [0u8; 25];
        let message_type = match carriage {
            Carriage::SelfId => SELF_ID_MESSAGE_TYPE,
            Carriage::Native => NATIVE_MESSAGE_TYPE,
        };
        b[field::HEADER] = (message_type << 4) | crate::ProtocolVersion::F3411_22.code();
        b[field::DESC_TYPE] = MARKER[0];
        b[field::MAGIC].copy_from_slice(&MARKER[1..]);
        let mut out = [0u8; BODY_LEN];
        body.encode_into(&mut out);
        b[field::BODY].copy_from_slice(&out);
        Self(b)
    }

    /// True if `bytes` is marked as an extension that this decoder reads:
    /// spec §2, "type 3 **and** byte 1 is 201 **and** bytes 2–3 are "uN"
    /// **and** the body's format version is known (1)" (type 0xE for the
    /// native carriage). Anything else is ordinary Self-ID or reserved content.
    #[inline]
    pub fn is_marked(bytes: &[u8; 25]) -> bool {
        let message_type = bytes[field::HEADER] >> 4;
        (message_type == SELF_ID_MESSAGE_TYPE || message_type == NATIVE_MESSAGE_TYPE)
            && bytes[field::DESC_TYPE] == MARKER[0]
            && bytes[field::MAGIC.start] == MARKER[1]
            && bytes[field::MAGIC.start + 1] == MARKER[2]
            && (bytes[field::VERSION_CANDIDATE] >> field::VERSION_SHIFT) & 0x0F == FORMAT_VERSION
    }

    /// Decodes a marked message (see [`Extension::is_marked`]). A marked
    /// message whose body breaks a rule is refused with
    /// `DecodeError::BadExtension` naming the field. ([`crate::Message::decode`]
    /// decodes such a message in the Self-ID carriage as the ordinary Self-ID
    /// it is, spec §5, and [`crate::SelfId::extension`] gives the reason.)
    pub fn decode(bytes: &[u8; 25]) -> Result<Self, crate::DecodeError> {
        if !Self::is_marked(bytes) {
            return Err(crate::DecodeError::WrongType { expected: SELF_ID_MESSAGE_TYPE, actual: bytes[0] >> 4 });
        }
        Self::check_body(bytes)?;
        Ok(Self(*bytes))
    }

    /// The extension that the bytes of a Self-ID carry: `None` unless bytes
    /// 1–3 are the [`MARKER`], else the extension or why its body is not one.
    pub(crate) fn carried_by_self_id(bytes: &Bytes) -> Option<Result<Self, ExtensionError>> {
        if bytes[field::DESC_TYPE] != MARKER[0] || bytes[field::MAGIC] != MARKER[1..] {
            return None;
        }
        Some(ExtensionBody::decode(Self::body_bytes(bytes)).map(|_| Self(*bytes)))
    }

    /// Whether the body of a marked message keeps every rule (spec §5).
    #[inline]
    pub(crate) fn body_is_valid(bytes: &Bytes) -> bool {
        ExtensionBody::decode(Self::body_bytes(bytes)).is_ok()
    }

    /// The body rules of [`Extension::decode`], for a marked message.
    pub(crate) fn check_body(bytes: &[u8; 25]) -> Result<(), crate::DecodeError> {
        ExtensionBody::decode(Self::body_bytes(bytes)).map_err(|e| crate::DecodeError::BadExtension {
            field: e.field(),
            value: match e {
                ExtensionError::UnknownVersion { version } => version as u32,
                ExtensionError::Inconsistent { candidate, .. } => candidate as u32,
                ExtensionError::RawOutOfRange { raw, .. } => raw as u32,
                _ => 0,
            },
            rule: match e {
                ExtensionError::UnknownVersion { .. } => crate::ExtensionRule::FormatVersion,
                ExtensionError::ReservedCandidate => crate::ExtensionRule::Candidate,
                ExtensionError::ReservedInterval => crate::ExtensionRule::ReservedInterval,
                ExtensionError::Inconsistent { .. } => crate::ExtensionRule::Consistency,
                _ => crate::ExtensionRule::OutOfRange,
            },
        })?;
        Ok(())
    }

    fn body_bytes(bytes: &Bytes) -> &[u8; BODY_LEN] {
        // field::BODY is bytes 4–24.
        let [_, _, _, _, body @ ..] = bytes;
        body
    }

    /// The carrying message.
    pub const fn carriage(&self) -> Carriage {
        if self.0[field::HEADER] >> 4 == NATIVE_MESSAGE_TYPE { Carriage::Native } else { Carriage::SelfId }
    }

    /// The extension's fields.
    pub fn body(&self) -> ExtensionBody {
        match ExtensionBody::decode(Self::body_bytes(&self.0)) {
            Ok(body) => body,
            // Unreachable: the bytes were checked when the value was built.
            Err(_) => ExtensionBody::new(Candidate::One),
        }
    }

    /// Replaces the body.
    pub fn set_body(&mut self, body: ExtensionBody) {
        let mut out = [0u8; BODY_LEN];
        body.encode_into(&mut out);
        self.0[field::BODY].copy_from_slice(&out);
    }

    /// This extension with its body replaced.
    #[must_use]
    pub fn with_body(mut self, body: ExtensionBody) -> Self {
        self.set_body(body);
        self
    }

    /// `spec/extension.md` §4: the extension qualifies `location` of the
    /// aircraft whose Basic ID is `basic_id` only if it names that Location's
    /// raw timestamp and the CRC of that UAS ID.
    pub fn qualifies(&self, location: &crate::Location, basic_id: &crate::BasicId) -> bool {
        let body = Self::body_bytes(&self.0);
        get_u16(body, field::LOCATION_TIMESTAMP) == location.timestamp().raw()
            && get_u16(body, field::UAS_ID_CHECK) == uas_id_check(&basic_id.uas_id().0)
    }
}

impl core::fmt::Debug for Extension {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Extension")
            .field("carriage", &self.carriage())
            .field("protocol_version", &self.protocol_version())
            .field("body", &self.body())
            .finish()
    }
}

#[cfg(feature = "serde")]
mod serde_repr {
    //! The JSON shape: physical units, `null` for unknown.
    use super::*;

    #[derive(serde::Serialize, serde::Deserialize)]
    pub struct BodyRepr {
        version: u8,
        candidate: u8,
        airframe_kind: AirframeKind,
        airframe_size_m: Option<f64>,
        horizontal_error_m: Option<f64>,
        vertical_error_m: Option<f64>,
        interval_s: Option<f64>,
        location_timestamp: Option<u16>,
        uas_id_check: u16,
        reserved_flag: bool,
        reserved: [u8; 8],
    }

    impl From<ExtensionBody> for BodyRepr {
        fn from(b: ExtensionBody) -> Self {
            Self {
                version: FORMAT_VERSION,
                candidate: b.candidate.code(),
                airframe_kind: b.airframe_kind(),
                airframe_size_m: b.airframe_size.map(AirframeSize::metres),
                horizontal_error_m: b.horizontal_error.map(PositionError::metres),
                vertical_error_m: b.vertical_error.map(PositionError::metres),
                interval_s: b.interval.map(BroadcastInterval::seconds),
                location_timestamp: b.location_timestamp_tenths(),
                uas_id_check: b.uas_id_check,
                reserved_flag: b.reserved_flag,
                reserved: b.reserved,
            }
        }
    }

    impl TryFrom<BodyRepr> for ExtensionBody {
        type Error = ExtensionError;

        fn try_from(r: BodyRepr) -> Result<Self, ExtensionError> {
            if r.version != FORMAT_VERSION {
                return Err(ExtensionError::UnknownVersion { version: r.version });
            }
            let candidate = Candidate::from_code(r.candidate)?;
            let expected = candidate.airframe_kind();
            if r.airframe_kind != expected {
                return Err(ExtensionError::Inconsistent {
                    candidate: r.candidate,
                    airframe_kind: r.airframe_kind,
                    expected,
                });
            }
            let location_timestamp = match r.location_timestamp {
                None => UNKNOWN_U16,
                Some(t) => check_raw("location_timestamp", t, 0, UNKNOWN_U16 - 1)?,
            };
            Ok(Self {
                candidate,
                airframe_size: r.airframe_size_m.map(AirframeSize::from_metres).transpose()?,
                horizontal_error: r.horizontal_error_m.map(PositionError::from_metres).transpose()?,
                vertical_error: r.vertical_error_m.map(PositionError::from_metres).transpose()?,
                interval: r.interval_s.map(BroadcastInterval::from_seconds).transpose()?,
                location_timestamp,
                uas_id_check: r.uas_id_check,
                reserved_flag: r.reserved_flag,
                reserved: r.reserved,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn crc_check_value() {
        // The catalogue check value of CRC-16/CCITT-FALSE.
        assert_eq!(crc16_ccitt_false(b"123456789"), 0x29B1);
        assert_eq!(crc16_ccitt_false(b""), 0xFFFF);
        let mut id = [0u8; 20];
        id[..9].copy_from_slice(b"123456789");
        // Padding counts: the 20-byte check differs from the 9-byte one.
        assert_ne!(uas_id_check(&id), 0x29B1);
    }

    #[test]
    fn known_bytes() {
        // Candidate 2, 0.35 m, 1.9 m / 3.5 m error, Δt = 100 ms,
        // Location TimeStamp 12345 (0x3039), check 0xBEEF.
        let body = ExtensionBody {
            candidate: Candidate::Two,
            airframe_size: Some(AirframeSize::from_metres(0.35).unwrap()),
            horizontal_error: Some(PositionError::from_metres(1.9).unwrap()),
            vertical_error: Some(PositionError::from_metres(3.5).unwrap()),
            interval: Some(BroadcastInterval::from_seconds(0.1).unwrap()),
            location_timestamp: 12345,
            uas_id_check: 0xBEEF,
            reserved_flag: false,
            reserved: [0; 8],
        };
        let bytes = body.encode();
        // byte 4 = version 1 | candidate 2 << 4 | actual << 6 = 0x61.
        // 35 cm = 0x0023; 1900 mm = 0x076C; 3500 mm = 0x0DAC;
        // 0.1 s = 800 units = 0x0320.
        assert_eq!(
            bytes,
            [0x61, 0x23, 0x00, 0x6C, 0x07, 0xAC, 0x0D, 0x20, 0x03, 0x39, 0x30, 0xEF, 0xBE, 0, 0, 0, 0, 0, 0, 0, 0]
        );
        assert_eq!(ExtensionBody::decode(&bytes), Ok(body));
    }

    #[test]
    fn unknowns_are_ffff() {
        let bytes = ExtensionBody::new(Candidate::One).encode();
        assert_eq!(bytes[0], 0x11);
        // Message bytes 5–14 (body 1–10): size, errors, Δt, timestamp.
        assert!(bytes[1..11].iter().all(|&b| b == 0xFF));
        assert_eq!(&bytes[11..], &[0; 10]);
    }

    #[test]
    fn decode_errors() {
        let good = ExtensionBody::new(Candidate::Three).encode();
        for version in (0..16u8).filter(|&v| v != 1) {
            let mut b = good;
            b[0] = (b[0] & 0xF0) | version;
            assert_eq!(ExtensionBody::decode(&b), Err(ExtensionError::UnknownVersion { version }));
        }
        let mut b = good;
        b[0] = 0x41; // candidate 0, actual
        assert_eq!(ExtensionBody::decode(&b), Err(ExtensionError::ReservedCandidate));
        let mut b = good;
        b[0] = 0x31; // candidate 3, upper bound
        assert_eq!(
            ExtensionBody::decode(&b),
            Err(ExtensionError::Inconsistent {
                candidate: 3,
                airframe_kind: AirframeKind::UpperBound,
                expected: AirframeKind::Actual
            })
        );
        let mut b = ExtensionBody::new(Candidate::One).encode();
        b[0] = 0x51; // candidate 1, actual
        assert!(matches!(ExtensionBody::decode(&b), Err(ExtensionError::Inconsistent { candidate: 1, .. })));
        let mut b = good;
        b[7] = 0;
        b[8] = 0;
        assert_eq!(ExtensionBody::decode(&b), Err(ExtensionError::ReservedInterval));
    }

    #[test]
    fn reserved_content_is_kept() {
        let mut b = ExtensionBody::new(Candidate::Two).encode();
        b[0] |= 0x80;
        b[13..].copy_from_slice(&[1, 2, 3, 4, 5, 6, 7, 8]);
        let body = ExtensionBody::decode(&b).unwrap();
        assert!(body.reserved_flag);
        assert_eq!(body.reserved, [1, 2, 3, 4, 5, 6, 7, 8]);
        assert_eq!(body.encode(), b);
    }

    #[test]
    fn metres_rounding_and_limits() {
        let m = |x| AirframeSize::from_metres(x).map(AirframeSize::cm);
        assert_eq!(m(0.0), Ok(0));
        assert_eq!(m(-0.0), Ok(0));
        assert_eq!(m(0.004_999), Ok(0));
        assert_eq!(m(0.005), Ok(1)); // 0.005 * 100 = 0.5 exactly in f64: half away from zero
        assert_eq!(m(655.34), Ok(65534));
        assert_eq!(m(655.344), Ok(65534));
        assert!(m(655.345).is_err()); // would round to the "unknown" code
        assert!(m(655.35).is_err());
        assert!(m(-0.001).is_err());
        assert!(m(f64::NAN).is_err());
        assert!(m(f64::INFINITY).is_err());
        assert!(m(f64::NEG_INFINITY).is_err());
        assert_eq!(
            AirframeSize::from_metres(700.0),
            Err(ExtensionError::OutOfRange { field: "airframe_size", value: 700.0, min: 0.0, max: 655.34 })
        );
        // The classic (x + 0.5) trap: 0.49999999999999994 must round down.
        assert_eq!(round_half_away(0.499_999_999_999_999_94), 0);
        assert_eq!(round_half_away(2.5), 3);

        let p = |x| PositionError::from_metres(x).map(PositionError::mm);
        assert_eq!(p(65.534), Ok(65534));
        assert!(p(65.535).is_err());
        assert!(p(100.0).is_err());
        assert_eq!(p(1.0), Ok(1000));
    }

    #[test]
    fn interval_rounding_and_limits() {
        let i = |x| BroadcastInterval::from_seconds(x).map(BroadcastInterval::units);
        assert_eq!(i(0.000_125), Ok(1)); // 5G NR sidelink
        assert_eq!(i(5.0), Ok(40000)); // LoRa
        assert_eq!(i(8.191_75), Ok(65534));
        assert!(i(8.2).is_err());
        assert!(i(0.0).is_err());
        assert!(i(0.000_062_4).is_err()); // rounds to the reserved code 0
        assert_eq!(i(0.000_062_5), Ok(1)); // exactly half a unit: away from zero
        assert_eq!(i(0.016), Ok(128)); // Wi-Fi SSID
        assert_eq!(
            BroadcastInterval::from_units(0),
            Err(ExtensionError::RawOutOfRange { field: "interval", raw: 0, min: 1, max: 65534 })
        );
        assert!(BroadcastInterval::from_units(0xFFFF).is_err());
        assert!(AirframeSize::from_cm(0xFFFF).is_err());
        assert!(PositionError::from_mm(0xFFFF).is_err());
        // Resolution argument of the spec: worst rounding is half a unit.
        assert_eq!(0.5 / f64::from(BroadcastInterval::UNITS_PER_SECOND), 62.5e-6);
    }

    #[test]
    fn candidate_rules() {
        assert_eq!(Candidate::One.airframe_kind(), AirframeKind::UpperBound);
        assert_eq!(Candidate::Two.airframe_kind(), AirframeKind::Actual);
        assert_eq!(Candidate::Three.airframe_kind(), AirframeKind::Actual);
        assert!(Candidate::Three.declares_track());
        assert!(!Candidate::Two.declares_track());
        assert_eq!(Candidate::from_code(0), Err(ExtensionError::ReservedCandidate));
        assert_eq!(Candidate::from_code(4), Err(ExtensionError::ReservedCandidate));
    }

    fn candidate() -> impl Strategy<Value = Candidate> {
        prop_oneof![Just(Candidate::One), Just(Candidate::Two), Just(Candidate::Three)]
    }

    fn body() -> impl Strategy<Value = ExtensionBody> {
        (
            candidate(),
            proptest::option::of(0..=AirframeSize::MAX_CM),
            proptest::option::of(0..=PositionError::MAX_MM),
            proptest::option::of(0..=PositionError::MAX_MM),
            proptest::option::of(1..=BroadcastInterval::MAX_UNITS),
            any::<u16>(),
            any::<u16>(),
            any::<bool>(),
            any::<[u8; 8]>(),
        )
            .prop_map(|(c, a, h, v, i, ts, crc, flag, reserved)| ExtensionBody {
                candidate: c,
                airframe_size: a.map(|x| AirframeSize::from_cm(x).unwrap()),
                horizontal_error: h.map(|x| PositionError::from_mm(x).unwrap()),
                vertical_error: v.map(|x| PositionError::from_mm(x).unwrap()),
                interval: i.map(|x| BroadcastInterval::from_units(x).unwrap()),
                location_timestamp: ts,
                uas_id_check: crc,
                reserved_flag: flag,
                reserved,
            })
    }

    proptest! {
        #[test]
        fn value_round_trip(b in body()) {
            prop_assert_eq!(ExtensionBody::decode(&b.encode()), Ok(b));
        }

        #[test]
        fn canonical_bytes_round_trip(b in body()) {
            // Every valid byte string is canonical: decode then encode gives it back.
            let bytes = b.encode();
            let again = ExtensionBody::decode(&bytes).unwrap().encode();
            prop_assert_eq!(again, bytes);
        }

        #[test]
        fn arbitrary_bytes_never_panic(bytes in any::<[u8; BODY_LEN]>()) {
            if let Ok(b) = ExtensionBody::decode(&bytes) {
                // Nothing is lost: reserved content is kept.
                prop_assert_eq!(b.encode(), bytes);
            }
        }

        #[test]
        fn arbitrary_bytes_with_valid_header(mut bytes in any::<[u8; BODY_LEN]>(), c in candidate()) {
            bytes[0] = (bytes[0] & 0x80) | 1 | (c.code() << 4) | ((c.airframe_kind() as u8) << 6);
            match ExtensionBody::decode(&bytes) {
                Ok(b) => prop_assert_eq!(b.encode(), bytes),
                Err(e) => prop_assert_eq!(e, ExtensionError::ReservedInterval),
            }
        }

        #[test]
        fn metres_round_trip(cm in 0..=AirframeSize::MAX_CM, mm in 0..=PositionError::MAX_MM,
                             units in 1..=BroadcastInterval::MAX_UNITS) {
            let a = AirframeSize::from_cm(cm).unwrap();
            prop_assert_eq!(AirframeSize::from_metres(a.metres()), Ok(a));
            let p = PositionError::from_mm(mm).unwrap();
            prop_assert_eq!(PositionError::from_metres(p.metres()), Ok(p));
            let i = BroadcastInterval::from_units(units).unwrap();
            prop_assert_eq!(BroadcastInterval::from_seconds(i.seconds()), Ok(i));
        }

        #[test]
        fn from_metres_never_panics(x in any::<f64>()) {
            let _ = AirframeSize::from_metres(x);
            let _ = PositionError::from_metres(x);
            let _ = BroadcastInterval::from_seconds(x);
        }

        #[test]
        fn rounding_error_is_at_most_half_a_unit(x in 0.0..655.34f64) {
            let a = AirframeSize::from_metres(x).unwrap();
            prop_assert!((a.metres() - x).abs() <= 0.005 + 1e-12);
        }
    }

    #[cfg(feature = "serde")]
    #[test]
    fn serde_shape() {
        let mut b = ExtensionBody::new(Candidate::One);
        b.airframe_size = Some(AirframeSize::from_metres(7.5).unwrap());
        b.interval = Some(BroadcastInterval::from_seconds(0.02).unwrap());
        b.location_timestamp = 100;
        let json = serde_json::to_value(b).unwrap();
        assert_eq!(
            json,
            serde_json::json!({
                "version": 1, "candidate": 1, "airframe_kind": "upper_bound",
                "airframe_size_m": 7.5, "horizontal_error_m": null, "vertical_error_m": null,
                "interval_s": 0.02, "location_timestamp": 100, "uas_id_check": 0,
                "reserved_flag": false, "reserved": [0, 0, 0, 0, 0, 0, 0, 0]
            })
        );
        let back: ExtensionBody = serde_json::from_value(json).unwrap();
        assert_eq!(back, b);
        let bad = serde_json::json!({
            "version": 1, "candidate": 2, "airframe_kind": "upper_bound",
            "airframe_size_m": null, "horizontal_error_m": null, "vertical_error_m": null,
            "interval_s": null, "location_timestamp": null, "uas_id_check": 0,
            "reserved_flag": false, "reserved": [0, 0, 0, 0, 0, 0, 0, 0]
        });
        assert!(serde_json::from_value::<ExtensionBody>(bad).is_err());
    }

    #[cfg(feature = "serde")]
    proptest! {
        #[test]
        fn serde_round_trip(b in body()) {
            let json = serde_json::to_string(&b).unwrap();
            let back: ExtensionBody = serde_json::from_str(&json).unwrap();
            prop_assert_eq!(back, b);
        }
    }
}
