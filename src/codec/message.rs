//! One 25-byte message of any type, and the top-level [`decode`].

use crate::extension::{Carriage, Extension};
use crate::pack::{MessagePack, PackMode};
use crate::wire::{self, Bytes};
use crate::{Authentication, BasicId, DecodeError, Location, OperatorId, ProtocolVersion, SelfId, System};

/// Message type nibble (byte 0, bits 4–7).
///
/// ```
/// use ridx::{DescType, Message, MessageType, SelfId};
///
/// let bytes = Message::from(SelfId::from_text(DescType::TEXT, b"Survey flight")?).encode();
/// let message = Message::decode(&bytes)?;
/// assert_eq!(message.message_type(), MessageType::SelfId);
/// match message {
///     Message::SelfId(self_id) => assert_eq!(self_id.text(), b"Survey flight"),
///     other => panic!("{other:?}"),
/// }
/// assert_eq!(message.encode(), bytes);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MessageType {
    /// 0x0.
    BasicId,
    /// 0x1.
    Location,
    /// 0x2.
    Authentication,
    /// 0x3.
    SelfId,
    /// 0x4.
    System,
    /// 0x5.
    OperatorId,
    /// 0x6–0xE, reserved by the standard.
    Reserved(u8),
    /// 0xF.
    MessagePack,
}

impl MessageType {
    /// The type of a message from its first byte.
    pub const fn of(byte0: u8) -> Self {
        match byte0 >> 4 {
            0x0 => Self::BasicId,
            0x1 => Self::Location,
            0x2 => Self::Authentication,
            0x3 => Self::SelfId,
            0x4 => Self::System,
            0x5 => Self::OperatorId,
            0xF => Self::MessagePack,
            other => Self::Reserved(other),
        }
    }

    /// The nibble.
    pub const fn code(self) -> u8 {
        match self {
            Self::BasicId => 0x0,
            Self::Location => 0x1,
            Self::Authentication => 0x2,
            Self::SelfId => 0x3,
            Self::System => 0x4,
            Self::OperatorId => 0x5,
            Self::Reserved(code) => code,
            Self::MessagePack => 0xF,
        }
    }

    /// The JSON name (`"basic_id"`, …), or `None` for reserved types.
    pub const fn name(self) -> Option<&'static str> {
        match self {
            Self::BasicId => Some("basic_id"),
            Self::Location => Some("location"),
            Self::Authentication => Some("authentication"),
            Self::SelfId => Some("self_id"),
            Self::System => Some("system"),
            Self::OperatorId => Some("operator_id"),
            Self::Reserved(_) => None,
            Self::MessagePack => Some("message_pack"),
        }
    }
}

/// A message of a reserved type (0x6–0xE), kept whole: its 25 bytes.
///
/// ```
/// use ridx::{Message, MessageType, ProtocolVersion, ReservedMessage};
///
/// let reserved = ReservedMessage::new(0x9, ProtocolVersion::F3411_22, [0xAB; 24])?;
/// let message = Message::decode(&Message::from(reserved).encode())?;
/// assert_eq!(message.message_type(), MessageType::Reserved(0x9));
/// assert_eq!(message, Message::Reserved(reserved));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct ReservedMessage(Bytes);

impl ReservedMessage {
    /// A reserved message; `message_type` must be 0x6–0xE.
    pub fn new(
        message_type: u8,
        protocol_version: ProtocolVersion,
        payload: [u8; 24],
    ) -> Result<Self, crate::EncodeError> {
        if !(0x6..=0xE).contains(&message_type) {
            return Err(crate::EncodeError::OutOfRange {
                field: "message_type",
                value: message_type as f64,
                min: 6.0,
                max: 14.0,
                unknown: None,
            });
        }
        let mut b = [0u8; 25];
        b[0] = wire::header(message_type, protocol_version);
        b[1..].copy_from_slice(&payload);
        Ok(Self(b))
    }

    /// The type nibble, 0x6–0xE.
    pub const fn message_type(&self) -> u8 {
        self.0[0] >> 4
    }

    protocol_version_field!();

    /// Bytes 1–24.
    pub fn payload(&self) -> &[u8; 24] {
        let [_, payload @ ..] = &self.0;
        payload
    }

    #[inline(always)]
    const fn encode(&self) -> Bytes {
        self.0
    }
}

impl core::fmt::Debug for ReservedMessage {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("ReservedMessage")
            .field("message_type", &self.message_type())
            .field("protocol_version", &self.protocol_version())
            .field("payload", self.payload())
            .finish()
    }
}

/// Which [`Message`] variant 25 bytes decode to ([`Message::decode`]'s
/// rules). A pack keeps the kind of each slot beside its bytes and builds
/// the value when read, without a second check ([`Message::from_checked`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Kind {
    BasicId,
    Location,
    Authentication,
    SelfId,
    System,
    OperatorId,
    Reserved,
    Extension,
}

impl Kind {
    /// Checks `bytes` as [`Message::decode`] does and says which variant
    /// they are.
    #[inline(always)]
    pub(crate) fn of(bytes: &Bytes) -> Result<Self, DecodeError> {
        by_kind!(bytes, |kind| kind)
    }
}

/// The decoding rules of every type, once: in each arm, `$then` is
/// evaluated with `$kind` bound to that arm's (constant) [`Kind`], so each
/// use compiles to arms specialised to their variant. Only an
/// Authentication page 0 (`decodeAuthMessage`'s limits), a native extension
/// (type 0xE) with a bad body (spec/extension.md §5) and a nested pack are
/// refused; every other type keeps every value.
macro_rules! by_kind {
    ($bytes:ident, |$kind:ident| $then:expr) => {
        match $bytes[0] >> 4 {
            0x0 => Ok({
                let $kind = Kind::BasicId;
                $then
            }),
            0x1 => Ok({
                let $kind = Kind::Location;
                $then
            }),
            0x2 => Authentication::check_page($bytes).map(|()| {
                let $kind = Kind::Authentication;
                $then
            }),
            // spec/extension.md §5: in the Self-ID carriage a body that breaks
            // a rule means "ordinary Self-ID" (as the reference decodes it);
            // in the native one, "not a message this receiver understands".
            0x3 if Extension::is_marked($bytes) && Extension::body_is_valid($bytes) => Ok({
                let $kind = Kind::Extension;
                $then
            }),
            0xE if Extension::is_marked($bytes) => Extension::check_body($bytes).map(|()| {
                let $kind = Kind::Extension;
                $then
            }),
            0x3 => Ok({
                let $kind = Kind::SelfId;
                $then
            }),
            0x4 => Ok({
                let $kind = Kind::System;
                $then
            }),
            0x5 => Ok({
                let $kind = Kind::OperatorId;
                $then
            }),
            0xF => Err(DecodeError::UnknownType { message_type: 0xF }),
            _ => Ok({
                let $kind = Kind::Reserved;
                $then
            }),
        }
    };
}
use by_kind;

/// Any single 25-byte message.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Message {
    /// Type 0x0.
    BasicId(BasicId),
    /// Type 0x1.
    Location(Location),
    /// Type 0x2.
    Authentication(Authentication),
    /// Type 0x3.
    SelfId(SelfId),
    /// Type 0x4.
    System(System),
    /// Type 0x5.
    OperatorId(OperatorId),
    /// Types 0x6–0xE, kept whole.
    Reserved(ReservedMessage),
    /// The uNMAC extension (`spec/extension.md`), in a Self-ID or as type 0xE.
    Extension(Extension),
}

impl Message {
    /// Decodes one message. A message pack (type 0xF) is refused with
    /// `UnknownType { message_type: 0xF }`: use [`decode`] or [`MessagePack`].
    #[inline(always)]
    pub fn decode(bytes: &Bytes) -> Result<Self, DecodeError> {
        // Each arm builds its own variant: a decode that first settled on a
        // `Kind` and then built the value from it took about 4× as long.
        by_kind!(bytes, |kind| Self::from_checked(kind, bytes))
    }

    /// The message of bytes that [`Kind::of`] classified as `kind`.
    #[inline(always)]
    pub(crate) const fn from_checked(kind: Kind, bytes: &Bytes) -> Self {
        match kind {
            Kind::BasicId => Self::BasicId(BasicId::from_checked(bytes)),
            Kind::Location => Self::Location(Location::from_checked(bytes)),
            Kind::Authentication => Self::Authentication(Authentication::from_checked(bytes)),
            Kind::SelfId => Self::SelfId(SelfId::from_checked(bytes)),
            Kind::System => Self::System(System::from_checked(bytes)),
            Kind::OperatorId => Self::OperatorId(OperatorId::from_checked(bytes)),
            Kind::Reserved => Self::Reserved(ReservedMessage(*bytes)),
            Kind::Extension => Self::Extension(Extension::from_checked(bytes)),
        }
    }

    /// The variant this message is.
    #[inline(always)]
    pub(crate) const fn kind(&self) -> Kind {
        match self {
            Self::BasicId(_) => Kind::BasicId,
            Self::Location(_) => Kind::Location,
            Self::Authentication(_) => Kind::Authentication,
            Self::SelfId(_) => Kind::SelfId,
            Self::System(_) => Kind::System,
            Self::OperatorId(_) => Kind::OperatorId,
            Self::Reserved(_) => Kind::Reserved,
            Self::Extension(_) => Kind::Extension,
        }
    }

    /// Decodes one message from a slice that must be exactly 25 bytes.
    #[inline]
    pub fn decode_slice(bytes: &[u8]) -> Result<Self, DecodeError> {
        let array: &Bytes =
            bytes.try_into().map_err(|_| DecodeError::Length { expected: crate::MESSAGE_SIZE, actual: bytes.len() })?;
        Self::decode(array)
    }

    /// Encodes the message.
    #[inline]
    pub fn encode(&self) -> Bytes {
        match self {
            Self::BasicId(m) => m.encode(),
            Self::Location(m) => m.encode(),
            Self::Authentication(m) => m.encode(),
            Self::SelfId(m) => m.encode(),
            Self::System(m) => m.encode(),
            Self::OperatorId(m) => m.encode(),
            Self::Reserved(m) => m.encode(),
            Self::Extension(m) => m.encode(),
        }
    }

    /// The message's type.
    pub const fn message_type(&self) -> MessageType {
        match self {
            Self::BasicId(_) => MessageType::BasicId,
            Self::Location(_) => MessageType::Location,
            Self::Authentication(_) => MessageType::Authentication,
            Self::SelfId(_) => MessageType::SelfId,
            Self::System(_) => MessageType::System,
            Self::OperatorId(_) => MessageType::OperatorId,
            Self::Reserved(m) => MessageType::Reserved(m.message_type()),
            Self::Extension(m) => match m.carriage() {
                Carriage::SelfId => MessageType::SelfId,
                Carriage::Native => MessageType::Reserved(crate::extension::NATIVE_MESSAGE_TYPE),
            },
        }
    }

    /// The message's protocol version.
    pub const fn protocol_version(&self) -> ProtocolVersion {
        match self {
            Self::BasicId(m) => m.protocol_version(),
            Self::Location(m) => m.protocol_version(),
            Self::Authentication(m) => m.protocol_version(),
            Self::SelfId(m) => m.protocol_version(),
            Self::System(m) => m.protocol_version(),
            Self::OperatorId(m) => m.protocol_version(),
            Self::Reserved(m) => m.protocol_version(),
            Self::Extension(m) => m.protocol_version(),
        }
    }
}

macro_rules! impl_from {
    ($($variant:ident),*) => {$(
        impl From<$variant> for Message {
            fn from(m: $variant) -> Self {
                Self::$variant(m)
            }
        }
    )*};
}
impl_from!(BasicId, Location, Authentication, SelfId, System, OperatorId);

impl From<Extension> for Message {
    fn from(m: Extension) -> Self {
        Self::Extension(m)
    }
}

impl From<ReservedMessage> for Message {
    fn from(m: ReservedMessage) -> Self {
        Self::Reserved(m)
    }
}

/// What a Remote ID payload holds: one message or a pack of them.
#[allow(clippy::large_enum_variant)] // no_std: no Box; a pack is 9 messages by value
#[derive(Debug, Clone, PartialEq)]
pub enum Payload {
    /// A single message.
    Message(Message),
    /// A message pack.
    Pack(MessagePack),
}

/// Decodes a single message (exactly 25 bytes) or a message pack (type 0xF:
/// 3 + 25·n bytes; trailing padding is not part of it, and is reported by
/// [`MessagePack::notice`]). Packs are decoded in lenient mode, as a
/// receiver wants; use [`MessagePack::decode`] to choose.
///
/// ```
/// use ridx::{Location, Message, MessagePack, PackNotice, Payload};
///
/// let location: Message = Location::default().into();
/// assert_eq!(ridx::decode(&location.encode())?, Payload::Message(location));
/// // A pack as BLE 5 sends it, padded to 228 bytes: the padding is reported.
/// let pack = MessagePack::new(&[location])?.encode();
/// let Payload::Pack(received) = ridx::decode(pack.padded())? else { panic!("a pack") };
/// assert_eq!(received.messages().collect::<Vec<_>>(), [location]);
/// assert_eq!(received.notice(), Some(PackNotice::Trailing { bytes: 228 - 28 }));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// A single message is decoded in line (the work of [`Message::decode`] and
/// a length check); a pack, or any other length, goes out of line, so the
/// single message path does not carry the pack decoder with it. Each arm
/// builds its `Payload::Message` in place: wrapping the result of
/// [`Message::decode`] instead made the compiler move the 25 bytes through
/// six general registers rather than two 16-byte copies (53 against 30
/// instructions per Location).
#[inline]
pub fn decode(bytes: &[u8]) -> Result<Payload, DecodeError> {
    match <&Bytes>::try_from(bytes) {
        Ok(array) if array[0] >> 4 != crate::pack::MESSAGE_TYPE => {
            by_kind!(array, |kind| Payload::Message(Message::from_checked(kind, array)))
        }
        _ => decode_pack_or_other_length(bytes),
    }
}

/// [`decode`] of a pack (type 0xF), or of a message that is not 25 bytes.
#[inline(never)]
fn decode_pack_or_other_length(bytes: &[u8]) -> Result<Payload, DecodeError> {
    match bytes.first() {
        Some(byte0) if byte0 >> 4 == crate::pack::MESSAGE_TYPE => {
            MessagePack::decode(bytes, PackMode::Lenient).map(Payload::Pack)
        }
        _ => Err(DecodeError::Length { expected: crate::MESSAGE_SIZE, actual: bytes.len() }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn no_panic_and_round_trip(b in proptest::array::uniform25(any::<u8>())) {
            match Message::decode(&b) {
                Ok(m) => {
                    prop_assert_eq!(m.encode(), b);
                    prop_assert_eq!(m.message_type().code(), b[0] >> 4);
                }
                Err(DecodeError::UnknownType { message_type: 0xF }) => prop_assert_eq!(b[0] >> 4, 0xF),
                Err(DecodeError::OutOfRange { .. }) => prop_assert_eq!(b[0] >> 4, 0x2),
                Err(DecodeError::BadExtension { .. }) => {
                    prop_assert!(Extension::is_marked(&b));
                    prop_assert_eq!(b[0] >> 4, crate::extension::NATIVE_MESSAGE_TYPE);
                }
                Err(e) => prop_assert!(false, "unexpected {e:?}"),
            }
        }

        #[test]
        fn decode_never_panics(b in proptest::collection::vec(any::<u8>(), 0..300)) {
            let _ = decode(&b);
        }
    }

    #[test]
    fn reserved_types_are_kept() {
        let mut b = [0x5Au8; 25];
        b[0] = 0x91;
        let m = Message::decode(&b).unwrap();
        assert_eq!(m.message_type(), MessageType::Reserved(9));
        assert_eq!(m.encode(), b);
        assert!(ReservedMessage::new(5, ProtocolVersion::default(), [0; 24]).is_err());
    }
}
