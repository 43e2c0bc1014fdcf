//! The two error types: what a decoder refuses and what an encoder refuses.
//!
//! Both are `Copy` and name the field, the value and the allowed range, so a
//! receiver can log them and a CLI can print them without allocation.

/// Why bytes could not be decoded.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// The input is not as long as the format requires.
    #[error("expected {expected} bytes, got {actual}")]
    Length {
        /// Bytes required.
        expected: usize,
        /// Bytes given.
        actual: usize,
    },
    /// A type-specific decoder was given another message type.
    #[error("expected message type {expected:#x}, got {actual:#x}")]
    WrongType {
        /// The type the decoder handles.
        expected: u8,
        /// The type in byte 0.
        actual: u8,
    },
    /// A message type that is not allowed here (a pack inside a pack, or a
    /// reserved type where only standard ones are accepted).
    #[error("message type {message_type:#x} is not allowed here")]
    UnknownType {
        /// The type nibble of byte 0.
        message_type: u8,
    },
    /// A field holds a value the decoder must refuse.
    #[error("{field} = {value} is outside 0..={max}")]
    OutOfRange {
        /// Field name, as in the spec tables.
        field: &'static str,
        /// The value on the wire.
        value: u32,
        /// Largest allowed value.
        max: u32,
    },
    /// A message pack that breaks a pack rule.
    #[error("bad message pack{}: {reason}", match index { Some(i) => format_index(*i), None => IndexText([0; 16], 0) })]
    BadPack {
        /// Index (0-based) of the offending message, or `None` for the header.
        index: Option<u8>,
        /// What is wrong.
        reason: PackError,
    },
    /// A Candidate extension that breaks a rule of `spec/extension.md`.
    #[error("bad uNMAC extension: {field} = {value} ({rule})")]
    BadExtension {
        /// Field name, as in `spec/extension_fields.csv`.
        field: &'static str,
        /// The value on the wire.
        value: u32,
        /// The rule it breaks.
        rule: ExtensionRule,
    },
}

/// The rule of `spec/extension.md` that a Candidate extension breaks (in
/// [`DecodeError::BadExtension`]); a one-byte code rather than the text, so
/// the error stays small. `Display` gives the text.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ExtensionRule {
    /// "format version must be 1".
    FormatVersion,
    /// "candidate must be 1, 2 or 3".
    Candidate,
    /// "interval code 0 is reserved".
    ReservedInterval,
    /// "candidate 1 sends an upper bound, 2 and 3 the actual size".
    Consistency,
    /// "out of range".
    OutOfRange,
}

impl ExtensionRule {
    /// The rule as text.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::FormatVersion => "format version must be 1",
            Self::Candidate => "candidate must be 1, 2 or 3",
            Self::ReservedInterval => "interval code 0 is reserved",
            Self::Consistency => "candidate 1 sends an upper bound, 2 and 3 the actual size",
            Self::OutOfRange => "out of range",
        }
    }
}

impl core::fmt::Display for ExtensionRule {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Formats " at message N" without allocation (for `Display` of `BadPack`).
struct IndexText([u8; 16], usize);

impl core::fmt::Display for IndexText {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(core::str::from_utf8(&self.0[..self.1]).unwrap_or(""))
    }
}

fn format_index(index: u8) -> IndexText {
    let mut out = [0u8; 16];
    let prefix = b" at message ";
    out[..prefix.len()].copy_from_slice(prefix);
    let mut len = prefix.len();
    if index >= 100 {
        out[len] = b'0' + index / 100;
        len += 1;
    }
    if index >= 10 {
        out[len] = b'0' + (index / 10) % 10;
        len += 1;
    }
    out[len] = b'0' + index % 10;
    IndexText(out, len + 1)
}

/// The rule of the message pack that was broken.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PackError {
    /// `SingleMessageSize` must be 25.
    #[error("single message size {size}, must be 25")]
    MessageSize {
        /// The size byte.
        size: u8,
    },
    /// `MsgPackSize` must be 1..=9.
    #[error("{count} messages, must be 1..=9")]
    MessageCount {
        /// The count byte.
        count: u8,
    },
    /// Fewer bytes than the header announces.
    #[error("header announces {needed} bytes, only {actual} present")]
    Truncated {
        /// 3 + 25·n.
        needed: usize,
        /// Bytes given.
        actual: usize,
    },
    /// A message pack inside a message pack.
    #[error("nested message pack")]
    Nested,
    /// A message type outside 0..=5 (strict mode).
    #[error("message type {message_type:#x} is not a standard message")]
    ReservedType {
        /// The type nibble.
        message_type: u8,
    },
    /// More messages of one type than the reference allows.
    #[error("more than {max} messages of type {message_type:#x}")]
    TooMany {
        /// The type nibble.
        message_type: u8,
        /// How many are allowed.
        max: u8,
    },
}

/// Why a value could not be built or encoded.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum EncodeError {
    /// A value outside the field's range.
    #[error("{field} = {value} is outside {min}..={max}{}", UnknownText(*unknown))]
    OutOfRange {
        /// Field name (the reference C struct field in snake_case).
        field: &'static str,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// The "unknown" sentinel, allowed besides the range.
        unknown: Option<f64>,
    },
    /// NaN or an infinity.
    #[error("{field} is not a finite number")]
    NotFinite {
        /// Field name.
        field: &'static str,
    },
    /// A text or byte field longer than its slot.
    #[error("{field} is {length} bytes long, at most {max} fit")]
    TooLong {
        /// Field name.
        field: &'static str,
        /// Bytes given.
        length: usize,
        /// Bytes available.
        max: usize,
    },
    /// A field the message requires is absent, or combines badly with another.
    #[error("{field}: {reason}")]
    Invalid {
        /// Field name.
        field: &'static str,
        /// What is wrong.
        reason: &'static str,
    },
    /// A message pack that breaks a pack rule.
    #[error("bad message pack{}: {reason}", match index { Some(i) => format_index(*i), None => IndexText([0; 16], 0) })]
    BadPack {
        /// Index (0-based) of the offending message, or `None` for the pack as a whole.
        index: Option<u8>,
        /// What is wrong.
        reason: PackError,
    },
}

struct UnknownText(Option<f64>);

impl core::fmt::Display for UnknownText {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.0 {
            Some(value) => write!(f, " (or exactly {value}, unknown)"),
            None => Ok(()),
        }
    }
}

impl EncodeError {
    /// The name of the field at fault, if the error is about one field.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            EncodeError::OutOfRange { field, .. }
            | EncodeError::NotFinite { field }
            | EncodeError::TooLong { field, .. }
            | EncodeError::Invalid { field, .. } => Some(field),
            EncodeError::BadPack { .. } => None,
        }
    }
}
