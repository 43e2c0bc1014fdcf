//! Named fields of a 25-byte message and the accessors that read and write them.
//!
//! Every message file declares its fields as `FieldSpec` constants (byte
//! offset, first bit, width in bits; byte 0 is sent first, bit 0 is the least
//! significant) and lists them in a `FIELDS` table. The decoders and encoders
//! use those constants and nothing else, and `tests/spec_table.rs` holds the
//! tables equal to `spec/fields.csv`. All indices are constants below 25 into
//! `[u8; 25]`, so no accessor can panic.

use crate::MESSAGE_SIZE;

/// One field of a message: where it is and how wide.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FieldSpec {
    /// Name, as in `spec/fields.csv` (the reference C field in snake_case).
    pub name: &'static str,
    /// First byte.
    pub byte: usize,
    /// First bit within that byte (0 = least significant).
    pub bit: u8,
    /// Width in bits.
    pub width: u16,
    /// True for reserved bits: zero when sent, kept when received.
    pub reserved: bool,
}

impl FieldSpec {
    /// A field of `width` bits inside one byte.
    pub const fn bits(name: &'static str, byte: usize, bit: u8, width: u16) -> Self {
        Self { name, byte, bit, width, reserved: false }
    }

    /// A field of whole bytes (little-endian when numeric).
    pub const fn bytes(name: &'static str, byte: usize, len: usize) -> Self {
        Self { name, byte, bit: 0, width: (len * 8) as u16, reserved: false }
    }

    /// The same field, marked reserved.
    pub const fn reserved(self) -> Self {
        Self { reserved: true, ..self }
    }

    /// Number of whole bytes (for byte fields).
    pub const fn len(&self) -> usize {
        self.width as usize / 8
    }

    /// True for a zero-width field (never the case in a table).
    pub const fn is_empty(&self) -> bool {
        self.width == 0
    }

    const fn mask(&self) -> u8 {
        ((1u16 << self.width) - 1) as u8
    }
}

/// The message type nibble, byte 0 bits 4–7 (common to all messages).
pub const MESSAGE_TYPE: FieldSpec = FieldSpec::bits("message_type", 0, 4, 4);
/// The protocol version nibble, byte 0 bits 0–3 (common to all messages).
pub const PROTOCOL_VERSION: FieldSpec = FieldSpec::bits("protocol_version", 0, 0, 4);

/// A message buffer.
pub type Bytes = [u8; MESSAGE_SIZE];

#[inline(always)]
pub(crate) const fn get_bits(b: &Bytes, f: FieldSpec) -> u8 {
    (b[f.byte] >> f.bit) & f.mask()
}

#[inline(always)]
pub(crate) const fn get_flag(b: &Bytes, f: FieldSpec) -> bool {
    get_bits(b, f) != 0
}

#[inline(always)]
pub(crate) fn put_bits(b: &mut Bytes, f: FieldSpec, value: u8) {
    let mask = f.mask() << f.bit;
    b[f.byte] = (b[f.byte] & !mask) | ((value << f.bit) & mask);
}

#[inline(always)]
pub(crate) const fn get_u8(b: &Bytes, f: FieldSpec) -> u8 {
    b[f.byte]
}

#[inline(always)]
pub(crate) fn put_u8(b: &mut Bytes, f: FieldSpec, value: u8) {
    b[f.byte] = value;
}

#[inline(always)]
pub(crate) const fn get_u16(b: &Bytes, f: FieldSpec) -> u16 {
    u16::from_le_bytes([b[f.byte], b[f.byte + 1]])
}

#[inline(always)]
pub(crate) fn put_u16(b: &mut Bytes, f: FieldSpec, value: u16) {
    let [lo, hi] = value.to_le_bytes();
    b[f.byte] = lo;
    b[f.byte + 1] = hi;
}

#[inline(always)]
pub(crate) const fn get_u32(b: &Bytes, f: FieldSpec) -> u32 {
    u32::from_le_bytes([b[f.byte], b[f.byte + 1], b[f.byte + 2], b[f.byte + 3]])
}

#[inline(always)]
pub(crate) fn put_u32(b: &mut Bytes, f: FieldSpec, value: u32) {
    let le = value.to_le_bytes();
    b[f.byte] = le[0];
    b[f.byte + 1] = le[1];
    b[f.byte + 2] = le[2];
    b[f.byte + 3] = le[3];
}

/// Copies a byte field into an array of its exact length (one block copy).
#[inline(always)]
pub(crate) const fn get_array<const N: usize>(b: &Bytes, f: FieldSpec) -> [u8; N] {
    match b.split_at(f.byte).1.first_chunk::<N>() {
        Some(field) => *field,
        None => [0; N], // unreachable: every field table row lies inside the 25 bytes
    }
}

#[inline(always)]
pub(crate) fn put_array<const N: usize>(b: &mut Bytes, f: FieldSpec, value: &[u8; N]) {
    b[f.byte..f.byte + N].copy_from_slice(value);
}

/// Refuses a message whose type nibble is not `expected` (the only check
/// the reference's type-specific decoders make).
#[inline(always)]
pub(crate) fn expect_type(b: &Bytes, expected: u8) -> Result<(), crate::DecodeError> {
    let actual = get_bits(b, MESSAGE_TYPE);
    if actual == expected { Ok(()) } else { Err(crate::DecodeError::WrongType { expected, actual }) }
}

/// Byte 0: type and version.
#[inline(always)]
pub(crate) const fn header(message_type: u8, version: crate::ProtocolVersion) -> u8 {
    (message_type << 4) | version.code()
}

/// The bytes of `text` up to (not including) the first NUL.
pub fn until_nul(text: &[u8]) -> &[u8] {
    match text.iter().position(|&c| c == 0) {
        Some(end) => text.get(..end).unwrap_or(text),
        None => text,
    }
}

/// `strncpy` into a fixed slot: the bytes of `text` up to its first NUL,
/// then zeros. Refuses text longer than the slot.
pub(crate) fn text_slot<const N: usize>(field: &'static str, text: &[u8]) -> Result<[u8; N], crate::EncodeError> {
    let text = until_nul(text);
    if text.len() > N {
        return Err(crate::EncodeError::TooLong { field, length: text.len(), max: N });
    }
    let mut out = [0u8; N];
    for (slot, byte) in out.iter_mut().zip(text) {
        *slot = *byte;
    }
    Ok(out)
}

/// Test support: copies the bits of field `f` from `src` into `dst`.
#[cfg(test)]
pub(crate) fn copy_field(dst: &mut Bytes, src: &Bytes, f: FieldSpec) {
    let start = f.byte * 8 + f.bit as usize;
    for bit in start..start + f.width as usize {
        let (byte, shift) = (bit / 8, bit % 8);
        dst[byte] = (dst[byte] & !(1 << shift)) | (src[byte] & (1 << shift));
    }
}
