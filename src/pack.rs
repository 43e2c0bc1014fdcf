//! Message Pack (type 0xF): up to 9 messages in one frame.
//!
//! | byte | field |
//! |---|---|
//! | 0 | message type 0xF / protocol version |
//! | 1 | `single_message_size`, must be 25 |
//! | 2 | `msg_pack_size` n, 1–9 |
//! | 3 … 3 + 25n − 1 | n messages of 25 bytes |
//!
//! Two modes. [`PackMode::Strict`] applies the reference decoder's rules
//! (`decodeMessagePack` + `checkPackContent`) and refuses a pack that breaks
//! one; like the reference, a message inside an accepted pack that fails to
//! decode on its own (an Authentication page 0 whose length is too large) is
//! reported in its entry while the pack is accepted. [`PackMode::Lenient`],
//! for receivers, keeps every message it can decode — reserved types, the
//! native extension, excess counts — and reports each one it could not, with
//! its index and error; it refuses only a header it cannot split into messages.

use crate::wire::Bytes;
use crate::{DecodeError, EncodeError, MESSAGE_SIZE, Message, PackError, ProtocolVersion};

/// Field offsets of the pack header.
#[allow(missing_docs)]
pub mod field {
    pub const HEADER: usize = 0;
    pub const SINGLE_MESSAGE_SIZE: usize = 1;
    pub const MSG_PACK_SIZE: usize = 2;
    pub const MESSAGES: usize = 3;
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0xF;
/// Most messages in one pack (`ODID_PACK_MAX_MESSAGES`).
pub const MAX_MESSAGES: usize = 9;
/// Size of a full pack: 3 + 9·25.
pub const MAX_SIZE: usize = field::MESSAGES + MAX_MESSAGES * MESSAGE_SIZE;

/// How strictly to decode a pack.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PackMode {
    /// The reference rules, exactly.
    Strict,
    /// Keep what can be decoded; report the rest. The default for receivers.
    #[default]
    Lenient,
}

/// Per type, the most messages the reference accepts in one pack
/// (`checkPackContent`; `ODID_BASIC_ID_MAX_MESSAGES` = 2, `ODID_AUTH_MAX_PAGES` = 16).
const MAX_PER_TYPE: [u8; 6] = [2, 1, 16, 1, 1, 1];

/// One message slot of a decoded pack.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PackEntry {
    /// A decoded message.
    Message(Message),
    /// A message that could not be decoded, with its bytes (zero-filled past
    /// the end of a truncated pack). The error is not stored (it would make
    /// every entry, and so every pack, much larger): [`PackEntry::error`]
    /// recomputes it from the bytes, which decode the same way every time.
    Undecodable {
        /// The slot's bytes.
        bytes: Bytes,
        /// How many of the 25 bytes the pack held (25 unless it was cut short).
        present: u8,
    },
}

impl PackEntry {
    /// The message, if it decoded.
    pub fn message(&self) -> Option<&Message> {
        match self {
            PackEntry::Message(m) => Some(m),
            PackEntry::Undecodable { .. } => None,
        }
    }

    /// The error, if it did not.
    pub fn error(&self) -> Option<DecodeError> {
        match self {
            PackEntry::Message(_) => None,
            PackEntry::Undecodable { bytes, present } => undecodable_error(bytes, *present),
        }
    }

    /// The slot's 25 bytes.
    pub fn bytes(&self) -> Bytes {
        match self {
            PackEntry::Message(m) => m.encode(),
            PackEntry::Undecodable { bytes, .. } => *bytes,
        }
    }
}

/// Why an undecodable slot did not decode: cut short, or what
/// [`Message::decode`] says of its bytes (`None` only for a hand-built entry
/// whose 25 bytes do decode).
#[cold]
fn undecodable_error(bytes: &Bytes, present: u8) -> Option<DecodeError> {
    if (present as usize) < MESSAGE_SIZE {
        return Some(DecodeError::Length { expected: MESSAGE_SIZE, actual: present as usize });
    }
    Message::decode(bytes).err()
}

/// Filler of the slots past `len` (never seen: `entries()` stops at `len`).
/// All-zero bytes, so the compiler may fill the nine slots with a `memset`.
const EMPTY: PackEntry = PackEntry::Message(Message::BasicId(crate::BasicId::ZEROS));

/// A decoded or built message pack.
#[derive(Debug, Clone)]
pub struct MessagePack {
    /// Protocol version nibble of the pack header.
    pub protocol_version: ProtocolVersion,
    len: u8,
    entries: [PackEntry; MAX_MESSAGES],
}

impl MessagePack {
    /// Builds a pack, applying the reference encoder's rules
    /// (`encodeMessagePack` / `checkPackContent`): 1–9 messages, standard
    /// types only, at most 2 Basic ID, 1 Location, 16 Authentication,
    /// 1 Self-ID, 1 System, 1 Operator ID.
    pub fn new(messages: &[Message]) -> Result<Self, EncodeError> {
        let pack = Self::new_lenient(messages)?;
        let mut bytes = [0u8; MAX_MESSAGES];
        for (slot, m) in bytes.iter_mut().zip(messages) {
            *slot = m.message_type().code();
        }
        check_content(&bytes[..messages.len()]).map_err(|(index, reason)| EncodeError::BadPack { index, reason })?;
        Ok(pack)
    }

    /// Builds a pack of 1–9 messages of any type (reserved types, the native
    /// extension), which strict decoders refuse.
    pub fn new_lenient(messages: &[Message]) -> Result<Self, EncodeError> {
        if messages.is_empty() || messages.len() > MAX_MESSAGES {
            let count = messages.len().min(255) as u8;
            return Err(EncodeError::BadPack { index: None, reason: PackError::MessageCount { count } });
        }
        let mut entries = [EMPTY; MAX_MESSAGES];
        for (slot, m) in entries.iter_mut().zip(messages) {
            *slot = PackEntry::Message(*m);
        }
        Ok(Self { protocol_version: ProtocolVersion::default(), len: messages.len() as u8, entries })
    }

    /// Decodes a pack from `bytes` (3 + 25·n bytes; trailing padding, as in
    /// BLE 5 frames, is ignored).
    #[inline]
    pub fn decode(bytes: &[u8], mode: PackMode) -> Result<Self, DecodeError> {
        let mut pack = Self::EMPTY;
        pack.decode_into(bytes, mode)?;
        Ok(pack)
    }

    /// A pack of no messages, the starting point of [`MessagePack::decode_into`].
    pub const EMPTY: Self =
        Self { protocol_version: ProtocolVersion::F3411_22, len: 0, entries: [EMPTY; MAX_MESSAGES] };

    /// [`MessagePack::decode`] into an existing value (a receiver's scratch
    /// pack), so nothing is moved: on success `self` holds the pack, on error
    /// it holds no message (`len() == 0`).
    pub fn decode_into(&mut self, bytes: &[u8], mode: PackMode) -> Result<(), DecodeError> {
        self.len = 0;
        let header = match bytes {
            [a, b, c, ..] => [*a, *b, *c],
            _ => return Err(DecodeError::Length { expected: field::MESSAGES, actual: bytes.len() }),
        };
        if header[0] >> 4 != MESSAGE_TYPE {
            return Err(DecodeError::WrongType { expected: MESSAGE_TYPE, actual: header[0] >> 4 });
        }
        let bad = |reason| DecodeError::BadPack { index: None, reason };
        // Reference `decodeMessagePack`: "SingleMessageSize != ODID_MESSAGE_SIZE" fails.
        let size = header[field::SINGLE_MESSAGE_SIZE];
        if size as usize != MESSAGE_SIZE {
            return Err(bad(PackError::MessageSize { size }));
        }
        let count = header[field::MSG_PACK_SIZE];
        // checkPackContent: "MsgPackSize < 1 || MsgPackSize > ODID_PACK_MAX_MESSAGES" fails.
        // A lenient receiver accepts an empty pack (seen in BLE 5 captures).
        if count as usize > MAX_MESSAGES || (mode == PackMode::Strict && count == 0) {
            return Err(bad(PackError::MessageCount { count }));
        }
        let strict = mode == PackMode::Strict;
        let needed = field::MESSAGES + count as usize * MESSAGE_SIZE;
        if strict && bytes.len() < needed {
            return Err(bad(PackError::Truncated { needed, actual: bytes.len() }));
        }
        // One pass: checkPackContent's rules on each type nibble, in order
        // (so the first offending index is reported, as by the reference),
        // then the slot is decoded straight into its entry.
        let mut seen = [0u8; 6];
        let count = (count as usize).min(MAX_MESSAGES);
        for i in 0..count {
            let start = field::MESSAGES + i * MESSAGE_SIZE;
            let entry = &mut self.entries[i];
            let Some(message) = bytes.get(start..start + MESSAGE_SIZE).and_then(|m| m.first_chunk::<MESSAGE_SIZE>())
            else {
                // Only a lenient decode gets here: a pack cut short.
                let rest = bytes.get(start..).unwrap_or(&[]);
                let mut message = [0u8; MESSAGE_SIZE];
                message[..rest.len()].copy_from_slice(rest);
                *entry = PackEntry::Undecodable { bytes: message, present: rest.len() as u8 };
                continue;
            };
            if strict && let Err(reason) = count_type(&mut seen, message[0] >> 4) {
                return Err(DecodeError::BadPack { index: Some(i as u8), reason });
            }
            // Each type's arm stores its own variant straight into the slot.
            Message::decode_into(
                message,
                entry,
                |entry, m| *entry = PackEntry::Message(m),
                |entry, _| *entry = PackEntry::Undecodable { bytes: *message, present: MESSAGE_SIZE as u8 },
            );
        }
        self.protocol_version = ProtocolVersion::from_wire(header[0]);
        self.len = count as u8;
        Ok(())
    }

    /// Number of message slots (the header's n).
    #[inline]
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// True for a pack of no messages (only a lenient decoder produces one).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Every slot, in order.
    pub fn entries(&self) -> &[PackEntry] {
        &self.entries[..self.len as usize]
    }

    /// The decoded messages, in order.
    pub fn messages(&self) -> impl Iterator<Item = &Message> {
        self.entries().iter().filter_map(PackEntry::message)
    }

    /// The slots that did not decode: (index, error).
    pub fn errors(&self) -> impl Iterator<Item = (usize, DecodeError)> + '_ {
        self.entries().iter().enumerate().filter_map(|(i, e)| e.error().map(|err| (i, err)))
    }

    /// Encodes the pack: 3 + 25·n bytes.
    pub fn encode(&self) -> EncodedPack {
        let mut bytes = [0u8; MAX_SIZE];
        bytes[0] = (MESSAGE_TYPE << 4) | self.protocol_version.code();
        bytes[field::SINGLE_MESSAGE_SIZE] = MESSAGE_SIZE as u8;
        bytes[field::MSG_PACK_SIZE] = self.len;
        for (entry, chunk) in self.entries().iter().zip(bytes[field::MESSAGES..].chunks_exact_mut(MESSAGE_SIZE)) {
            chunk.copy_from_slice(&entry.bytes());
        }
        EncodedPack { bytes, len: field::MESSAGES + self.len() * MESSAGE_SIZE }
    }
}

impl PartialEq for MessagePack {
    /// Same header and same slots (the filler past `len` is not compared).
    fn eq(&self, other: &Self) -> bool {
        self.protocol_version == other.protocol_version && self.entries() == other.entries()
    }
}

impl Eq for MessagePack {}

/// `checkPackContent` on the type nibbles of a pack's messages.
fn check_content(types: &[u8]) -> Result<(), (Option<u8>, PackError)> {
    if types.is_empty() || types.len() > MAX_MESSAGES {
        return Err((None, PackError::MessageCount { count: types.len() as u8 }));
    }
    let mut seen = [0u8; 6];
    for (i, &message_type) in types.iter().enumerate() {
        count_type(&mut seen, message_type).map_err(|reason| (Some(i as u8), reason))?;
    }
    Ok(())
}

/// `checkPackContent`'s rule for the next message of a pack, of type
/// `message_type`, given how many of each standard type came before.
#[inline(always)]
fn count_type(seen: &mut [u8; 6], message_type: u8) -> Result<(), PackError> {
    match message_type {
        0xF => Err(PackError::Nested),
        0x6..=0xE => Err(PackError::ReservedType { message_type }),
        _ => {
            let t = usize::from(message_type);
            let (Some(n), Some(&max)) = (seen.get_mut(t), MAX_PER_TYPE.get(t)) else { return Ok(()) };
            *n += 1;
            if *n > max { Err(PackError::TooMany { message_type, max }) } else { Ok(()) }
        }
    }
}

/// An encoded pack: a 228-byte buffer and its used length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EncodedPack {
    bytes: [u8; MAX_SIZE],
    len: usize,
}

impl EncodedPack {
    /// The encoded bytes, 3 + 25·n.
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes[..self.len]
    }

    /// The whole 228-byte pack area, zero-padded (as sent on BLE 5).
    pub fn padded(&self) -> &[u8; MAX_SIZE] {
        &self.bytes
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BasicId, IdType, Location, ReservedMessage, UaType, UasId};
    use proptest::prelude::*;

    fn basic_id() -> Message {
        BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"SN1").unwrap()).into()
    }

    #[test]
    fn strict_rules() {
        let location: Message = Location::default().into();
        let reserved: Message = ReservedMessage::new(0xE, ProtocolVersion::default(), [0; 24]).unwrap().into();
        assert!(MessagePack::new(&[basic_id(), location]).is_ok());
        assert_eq!(
            MessagePack::new(&[location, location]),
            Err(EncodeError::BadPack { index: Some(1), reason: PackError::TooMany { message_type: 1, max: 1 } })
        );
        assert!(MessagePack::new(&[basic_id(), basic_id()]).is_ok());
        assert!(MessagePack::new(&[basic_id(), basic_id(), basic_id()]).is_err());
        assert!(MessagePack::new(&[]).is_err());
        assert!(MessagePack::new(&[location; 10]).is_err());
        let with_reserved = MessagePack::new_lenient(&[location, reserved]).unwrap();
        assert!(MessagePack::new(&[location, reserved]).is_err());
        let bytes = with_reserved.encode();
        assert_eq!(
            MessagePack::decode(bytes.as_bytes(), PackMode::Strict),
            Err(DecodeError::BadPack { index: Some(1), reason: PackError::ReservedType { message_type: 0xE } })
        );
        let lenient = MessagePack::decode(bytes.as_bytes(), PackMode::Lenient).unwrap();
        assert_eq!(lenient.messages().copied().collect::<std::vec::Vec<_>>(), [location, reserved]);
    }

    #[test]
    fn lenient_reports_what_it_cannot_decode() {
        let pack = MessagePack::new(&[basic_id(), Location::default().into()]).unwrap().encode();
        let mut bytes = pack.as_bytes().to_vec();
        bytes[3 + 25] = 0xF2; // second message becomes a nested pack
        assert!(MessagePack::decode(&bytes, PackMode::Strict).is_err());
        let lenient = MessagePack::decode(&bytes, PackMode::Lenient).unwrap();
        assert_eq!(
            lenient.errors().collect::<std::vec::Vec<_>>(),
            [(1, DecodeError::UnknownType { message_type: 0xF })]
        );
        // Truncated: the first message survives, the second is reported.
        let lenient = MessagePack::decode(&pack.as_bytes()[..40], PackMode::Lenient).unwrap();
        assert_eq!(lenient.messages().count(), 1);
        assert_eq!(lenient.errors().next(), Some((1, DecodeError::Length { expected: 25, actual: 12 })));
        assert!(MessagePack::decode(&pack.as_bytes()[..40], PackMode::Strict).is_err());
    }

    #[test]
    fn strict_reports_a_bad_extension_in_its_slot() {
        // A Self-ID marked as the extension (desc 201, "uN", version 1) with
        // the reserved candidate 0: strict accepts the pack (a Self-ID is a
        // standard type) and reports the slot, as it does an Authentication
        // page 0 that breaks its limits.
        let mut bad = [0u8; 25];
        bad[..5].copy_from_slice(&[0x32, 201, b'u', b'N', 0x01]);
        let mut bytes = std::vec![0xF2, 25, 2];
        bytes.extend_from_slice(&basic_id().encode());
        bytes.extend_from_slice(&bad);
        let pack = MessagePack::decode(&bytes, PackMode::Strict).unwrap();
        assert_eq!(pack.messages().count(), 1);
        let errors: std::vec::Vec<_> = pack.errors().collect();
        assert!(matches!(errors[..], [(1, DecodeError::BadExtension { field: "candidate", .. })]), "{errors:?}");
        assert_eq!(pack.encode().as_bytes(), &bytes[..]);
    }

    proptest! {
        #[test]
        fn never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..260), strict: bool) {
            let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
            if let Ok(pack) = MessagePack::decode(&bytes, mode) {
                let encoded = pack.encode();
                let n = encoded.as_bytes().len();
                if bytes.len() >= n {
                    prop_assert_eq!(encoded.as_bytes(), &bytes[..n]);
                }
            }
        }

        /// `decode_into` a reused scratch pack agrees with `decode`, and
        /// holds no message after an error.
        #[test]
        fn decode_into_equals_decode(
            first in proptest::collection::vec(any::<u8>(), 0..260),
            bytes in proptest::collection::vec(any::<u8>(), 0..260),
            strict: bool,
        ) {
            let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
            let mut scratch = MessagePack::EMPTY;
            let _ = scratch.decode_into(&first, PackMode::Lenient);
            match (scratch.decode_into(&bytes, mode), MessagePack::decode(&bytes, mode)) {
                (Ok(()), Ok(pack)) => prop_assert_eq!(&scratch, &pack),
                (Err(a), Err(b)) => {
                    prop_assert_eq!(a, b);
                    prop_assert_eq!(scratch.len(), 0);
                }
                (a, b) => prop_assert!(false, "decode_into {:?} vs decode {:?}", a, b),
            }
        }

        #[test]
        fn valid_packs_round_trip(messages in proptest::collection::vec(proptest::array::uniform25(any::<u8>()), 1..=9)) {
            let mut bytes = std::vec![0xF2, 25, messages.len() as u8];
            for m in &messages {
                bytes.extend_from_slice(m);
            }
            let pack = MessagePack::decode(&bytes, PackMode::Lenient).unwrap();
            let encoded = pack.encode();
            prop_assert_eq!(encoded.as_bytes(), &bytes[..]);
        }
    }
}
