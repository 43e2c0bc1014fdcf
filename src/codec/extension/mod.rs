//! The uNMAC extension body (format version 1): airframe size, position
//! error, broadcast interval Δt and the links that pair it with an aircraft.
//!
//! What lives where: this file holds the constants and the named-offset
//! table ([`field`]); `values.rs` the bounded newtypes, `candidate.rs` the
//! candidate and airframe kind, `body.rs` the body's decode and encode,
//! `carriage.rs` the 25-byte [`Extension`] message and its two carriages,
//! `uas_id_check.rs` the CRC that ties a body to a Basic ID, `error.rs` the
//! errors, `serde_repr.rs` the JSON shape; the unit tests are in `tests.rs`.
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

use core::ops::Range;

mod body;
mod candidate;
mod carriage;
mod error;
#[cfg(feature = "serde")]
mod serde_repr;
mod uas_id_check;
mod values;

pub use body::ExtensionBody;
pub use candidate::{AirframeKind, Candidate};
pub use carriage::{Carriage, Extension};
pub use error::ExtensionError;
pub use uas_id_check::{crc16_ccitt_false, uas_id_check};
pub use values::{AirframeSize, BroadcastInterval, PositionError};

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

#[cfg(test)]
mod tests;
