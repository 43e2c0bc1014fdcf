// Why one file of ~910 lines: one format per file (STYLE.md): the message pack, read into a value
// or in place (`PackView`) by the same rules; about 680 lines of code, the rest its unit tests.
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
//! reported in its entry while the pack is accepted. (A Self-ID marked as the
//! uNMAC extension whose body breaks a rule is not such a message: it is an
//! ordinary Self-ID, as the reference decodes it.) [`PackMode::Lenient`],
//! for receivers, keeps every message it can decode — reserved types, the
//! native extension, excess counts — and reports each one it could not, with
//! its index and error; it refuses only a header it cannot split into messages.
//!
//! Neither mode invents a byte: a lenient pack whose header declares more
//! messages than the input holds is the messages it did hold, with a
//! [`PackNotice::Truncated`] saying how many were declared; bytes after the
//! declared messages (BLE 5 padding, or anything else) are not part of the
//! pack and are reported as [`PackNotice::Trailing`]. [`MessagePack::encode`]
//! writes the messages the pack holds, never more.

use crate::message::Kind;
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

/// What a decoded pack's length said besides its messages
/// ([`MessagePack::notice`]). Not an error: the pack decoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PackNotice {
    /// (Lenient mode only; strict refuses it as [`PackError::Truncated`].)
    /// The header declared more messages than the input held: the pack holds
    /// the `held` whole ones, and no slot was made up for the rest.
    Truncated {
        /// The header's `msg_pack_size`.
        declared: u8,
        /// Whole messages the input held, the pack's [`MessagePack::len`].
        held: u8,
        /// Bytes of the next message that the input held (0–24), dropped.
        partial_bytes: u8,
    },
    /// Bytes after the declared messages, not part of the pack.
    Trailing {
        /// How many.
        bytes: usize,
    },
}

/// One message slot of a decoded pack.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PackEntry {
    /// A decoded message.
    Message(Message),
    /// A message that could not be decoded, with its bytes. The error is not stored (it would make
    /// every entry, and so every pack, much larger): [`PackEntry::error`]
    /// recomputes it from the bytes, which decode the same way every time.
    Undecodable {
        /// The slot's bytes.
        bytes: Bytes,
        /// How many of the 25 bytes the pack held: 25 in a decoded pack
        /// (which holds whole messages only, see [`PackNotice::Truncated`]);
        /// a hand-built entry may say fewer.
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

/// A decoded or built message pack.
///
/// Kept as the wire has it: each slot's 25 bytes, beside the kind of
/// message its bytes were checked to be (or none: undecodable). Decoding
/// checks the header and classifies the nine type nibbles, then copies the
/// slots; the [`PackEntry`] values are built when read, without a second check.
///
/// ```
/// use ridx::{BasicId, IdType, Location, Message, MessagePack, PackMode, UaType, UasId};
///
/// let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"SN1").unwrap());
/// let pack = MessagePack::new(&[basic_id.into(), Location::default().into()]).unwrap();
/// let bytes = pack.encode();
/// assert_eq!(bytes.as_bytes().len(), 3 + 2 * 25);
///
/// let received = MessagePack::decode(bytes.as_bytes(), PackMode::Strict).unwrap();
/// assert_eq!(received.messages().next(), Some(Message::BasicId(basic_id)));
/// assert_eq!(received.notice(), None);
/// ```
#[derive(Clone)]
pub struct MessagePack {
    /// Protocol version nibble of the pack header.
    pub protocol_version: ProtocolVersion,
    /// Messages held.
    len: u8,
    /// The header's count (≥ `len`; more only for a truncated lenient pack).
    declared: u8,
    /// Message bytes the decoded pack held: 25·`len`, plus those of a
    /// message cut short.
    present: u8,
    /// Input bytes after the declared messages.
    trailing: usize,
    kinds: [Option<Kind>; MAX_MESSAGES],
    slots: [Bytes; MAX_MESSAGES],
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
        // new_lenient refused more than nine; the min says so to the optimiser (no panic path).
        check_content(&bytes[..messages.len().min(MAX_MESSAGES)])
            .map_err(|(index, reason)| EncodeError::BadPack { index, reason })?;
        Ok(pack)
    }

    /// Builds a pack of 1–9 messages of any type (reserved types, the native
    /// extension), which strict decoders refuse.
    pub fn new_lenient(messages: &[Message]) -> Result<Self, EncodeError> {
        if messages.is_empty() || messages.len() > MAX_MESSAGES {
            let count = messages.len().min(255) as u8;
            return Err(EncodeError::BadPack { index: None, reason: PackError::MessageCount { count } });
        }
        // Built in place, slot by slot (not copied from `EMPTY`, which a
        // firmware image would carry as 237 bytes of constants).
        let len = messages.len() as u8;
        Ok(Self {
            protocol_version: ProtocolVersion::F3411_22,
            len,
            declared: len,
            present: (messages.len() * MESSAGE_SIZE) as u8,
            trailing: 0,
            kinds: core::array::from_fn(|i| messages.get(i).map(Message::kind)),
            slots: core::array::from_fn(|i| messages.get(i).map_or([0; MESSAGE_SIZE], Message::encode)),
        })
    }

    /// Decodes a pack from `bytes` (3 + 25·n bytes; trailing bytes, as the
    /// padding of BLE 5 frames, are not part of it and are reported by
    /// [`MessagePack::notice`], as is a lenient pack cut short).
    #[inline]
    pub fn decode(bytes: &[u8], mode: PackMode) -> Result<Self, DecodeError> {
        let mut kinds = [None; MAX_MESSAGES];
        let mut slots = [[0; MESSAGE_SIZE]; MAX_MESSAGES];
        let header = decode_slots(bytes, mode, &mut kinds, &mut slots)?;
        Ok(Self {
            protocol_version: header.protocol_version,
            len: header.held,
            declared: header.declared,
            present: header.present,
            trailing: header.trailing,
            kinds,
            slots,
        })
    }

    /// A pack of no messages, the starting point of [`MessagePack::decode_into`].
    pub const EMPTY: Self = Self {
        protocol_version: ProtocolVersion::F3411_22,
        len: 0,
        declared: 0,
        present: 0,
        trailing: 0,
        kinds: [None; MAX_MESSAGES],
        slots: [[0; MESSAGE_SIZE]; MAX_MESSAGES],
    };

    /// [`MessagePack::decode`] into an existing value (a receiver's scratch
    /// pack), so nothing is moved: on success `self` holds the pack, on error
    /// it holds no message (`len() == 0`).
    pub fn decode_into(&mut self, bytes: &[u8], mode: PackMode) -> Result<(), DecodeError> {
        self.len = 0;
        let header = decode_slots(bytes, mode, &mut self.kinds, &mut self.slots)?;
        self.protocol_version = header.protocol_version;
        self.len = header.held;
        self.declared = header.declared;
        self.present = header.present;
        self.trailing = header.trailing;
        Ok(())
    }

    /// Number of message slots the pack holds: the header's n, unless a
    /// lenient decode found fewer ([`PackNotice::Truncated`]).
    #[inline]
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// The header's message count n, which [`MessagePack::len`] is unless
    /// the input was cut short.
    pub fn declared_len(&self) -> usize {
        self.declared as usize
    }

    /// What the input's length said besides the messages: cut short
    /// (lenient only), or bytes after the pack. `None` for an input of
    /// exactly 3 + 25·n bytes, and for a built pack.
    pub fn notice(&self) -> Option<PackNotice> {
        if self.declared > self.len {
            let partial_bytes = (self.present as usize).saturating_sub(self.len() * MESSAGE_SIZE) as u8;
            Some(PackNotice::Truncated { declared: self.declared, held: self.len, partial_bytes })
        } else if self.trailing > 0 {
            Some(PackNotice::Trailing { bytes: self.trailing })
        } else {
            None
        }
    }

    /// True for a pack of no messages (only a lenient decoder produces one).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The slot at `index`, if the pack has one there.
    pub fn entry(&self, index: usize) -> Option<PackEntry> {
        (index < self.len()).then(|| self.slot(index))
    }

    /// Every slot, in order.
    pub fn entries(&self) -> impl ExactSizeIterator<Item = PackEntry> + DoubleEndedIterator + '_ {
        (0..self.len()).map(|i| self.slot(i))
    }

    /// The decoded messages, in order.
    pub fn messages(&self) -> impl DoubleEndedIterator<Item = Message> + '_ {
        let slots = self.kinds.iter().zip(&self.slots).take(self.len());
        slots.filter_map(|(kind, bytes)| kind.map(|kind| Message::from_checked(kind, bytes)))
    }

    /// The slots that did not decode: (index, error).
    pub fn errors(&self) -> impl Iterator<Item = (usize, DecodeError)> + '_ {
        self.entries().enumerate().filter_map(|(i, e)| e.error().map(|err| (i, err)))
    }

    /// Slot `i` (< `len`) as a value.
    #[inline]
    fn slot(&self, i: usize) -> PackEntry {
        // i < len ≤ 9; the min proves it to the optimiser (no panic path).
        let i = i.min(MAX_MESSAGES - 1);
        match self.kinds[i] {
            Some(kind) => PackEntry::Message(Message::from_checked(kind, &self.slots[i])),
            None => {
                let present = (self.present as usize).saturating_sub(i * MESSAGE_SIZE).min(MESSAGE_SIZE);
                PackEntry::Undecodable { bytes: self.slots[i], present: present as u8 }
            }
        }
    }

    /// Encodes the pack: 3 + 25·n bytes, n = [`MessagePack::len`] (the
    /// messages held; a truncated pack's missing ones are not made up).
    pub fn encode(&self) -> EncodedPack {
        let mut bytes = [0u8; MAX_SIZE];
        bytes[0] = (MESSAGE_TYPE << 4) | self.protocol_version.code();
        bytes[field::SINGLE_MESSAGE_SIZE] = MESSAGE_SIZE as u8;
        bytes[field::MSG_PACK_SIZE] = self.len;
        // len ≤ 9 by construction; the min proves it to the optimiser, so
        // neither slice below has a panic path (the firmware image checks).
        let messages = self.slots[..self.len().min(MAX_MESSAGES)].as_flattened();
        let len = field::MESSAGES + messages.len();
        bytes[field::MESSAGES..len].copy_from_slice(messages);
        EncodedPack { bytes, len }
    }
}

impl PartialEq for MessagePack {
    /// Same header and same slots (the filler past `len`, and the
    /// [`MessagePack::notice`] of a decoded pack, are not compared).
    fn eq(&self, other: &Self) -> bool {
        self.protocol_version == other.protocol_version && self.entries().eq(other.entries())
    }
}

impl Eq for MessagePack {}

impl core::fmt::Debug for MessagePack {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        struct Entries<'a>(&'a MessagePack);
        impl core::fmt::Debug for Entries<'_> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_list().entries(self.0.entries()).finish()
            }
        }
        f.debug_struct("MessagePack")
            .field("protocol_version", &self.protocol_version)
            .field("entries", &Entries(self))
            .finish()
    }
}

/// A pack decoded in place: the header checked and every slot classified by
/// its own decoding rules, as [`MessagePack::decode`] does, but the messages
/// left in the input instead of copied into a value. What a receiver that
/// reads each frame once wants: reading a message builds it from its slot's
/// checked bytes, with no second check.
///
/// ```
/// use ridx::{Location, Message, MessagePack, PackMode, PackView};
///
/// let location: Message = Location::default().into();
/// let bytes = MessagePack::new(&[location])?.encode();
/// let view = PackView::decode(bytes.as_bytes(), PackMode::Strict)?;
/// assert_eq!(view.messages().collect::<Vec<_>>(), [location]);
/// assert_eq!(view.to_pack(), MessagePack::decode(bytes.as_bytes(), PackMode::Strict)?);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct PackView<'a> {
    header: Header,
    kinds: [Option<Kind>; MAX_MESSAGES],
    /// The whole slots held, `header.held` of them.
    slots: &'a [Bytes],
}

impl<'a> PackView<'a> {
    /// Decodes a pack in place: the rules, modes and notices of
    /// [`MessagePack::decode`].
    #[inline]
    pub fn decode(bytes: &'a [u8], mode: PackMode) -> Result<Self, DecodeError> {
        let mut kinds = [None; MAX_MESSAGES];
        let (header, slots) = classify_slots(bytes, mode, &mut kinds)?;
        Ok(Self { header, kinds, slots })
    }

    /// Protocol version nibble of the pack header.
    pub fn protocol_version(&self) -> ProtocolVersion {
        self.header.protocol_version
    }

    /// Number of message slots held ([`MessagePack::len`]).
    #[inline]
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// True for a pack of no messages (only a lenient decoder produces one).
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// The decoded messages, in order ([`MessagePack::messages`]).
    #[inline]
    pub fn messages(&self) -> impl DoubleEndedIterator<Item = Message> + '_ {
        let slots = self.slots.iter().zip(&self.kinds);
        slots.filter_map(|(bytes, kind)| Some(Message::from_checked((*kind)?, bytes)))
    }

    /// Every slot, in order ([`MessagePack::entries`]).
    pub fn entries(&self) -> impl ExactSizeIterator<Item = PackEntry> + DoubleEndedIterator + 'a {
        let kinds = self.kinds;
        self.slots.iter().zip(kinds).map(|(bytes, kind)| match kind {
            Some(kind) => PackEntry::Message(Message::from_checked(kind, bytes)),
            // Only whole slots are held: every byte is present.
            None => PackEntry::Undecodable { bytes: *bytes, present: MESSAGE_SIZE as u8 },
        })
    }

    /// What the input's length said besides the messages ([`MessagePack::notice`]).
    pub fn notice(&self) -> Option<PackNotice> {
        self.owned_header().notice()
    }

    /// The owned pack ([`MessagePack::decode`] of the same bytes).
    pub fn to_pack(&self) -> MessagePack {
        let mut pack = self.owned_header();
        pack.kinds = self.kinds;
        for (slot, bytes) in pack.slots.iter_mut().zip(self.slots) {
            *slot = *bytes;
        }
        pack
    }

    fn owned_header(&self) -> MessagePack {
        MessagePack {
            protocol_version: self.header.protocol_version,
            len: self.header.held,
            declared: self.header.declared,
            present: self.header.present,
            trailing: self.header.trailing,
            ..MessagePack::EMPTY
        }
    }
}

/// What [`check_header`] found.
#[derive(Debug, Clone, Copy)]
struct Header {
    protocol_version: ProtocolVersion,
    /// Slots the header declares, 0–9.
    declared: u8,
    /// Whole slots the input holds, at most `declared`.
    held: u8,
    /// Message bytes present, at most 25·`declared`.
    present: u8,
    /// Input bytes after the declared slots.
    trailing: usize,
}

/// The pack header's rules (reference `decodeMessagePack`), and in strict
/// mode `checkPackContent`'s count and length rules.
#[inline(always)]
fn check_header(bytes: &[u8], mode: PackMode) -> Result<Header, DecodeError> {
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
    let count = count as usize;
    let needed = field::MESSAGES + count * MESSAGE_SIZE;
    if mode == PackMode::Strict && bytes.len() < needed {
        return Err(bad(PackError::Truncated { needed, actual: bytes.len() }));
    }
    let present = (bytes.len() - field::MESSAGES).min(count * MESSAGE_SIZE);
    Ok(Header {
        protocol_version: ProtocolVersion::from_wire(header[0]),
        declared: count as u8,
        held: (present / MESSAGE_SIZE) as u8,
        present: present as u8,
        trailing: bytes.len().saturating_sub(needed),
    })
}

/// The header's rules, then each slot's kind: the whole slots the bytes
/// hold (fewer than declared in lenient mode only; a message cut short is
/// not one), left where they are.
#[inline(always)]
fn classify_slots<'a>(
    bytes: &'a [u8],
    mode: PackMode,
    kinds: &mut [Option<Kind>; MAX_MESSAGES],
) -> Result<(Header, &'a [Bytes]), DecodeError> {
    let header = check_header(bytes, mode)?;
    let (whole, _) = bytes[field::MESSAGES..].as_chunks::<MESSAGE_SIZE>();
    let whole = &whole[..whole.len().min(usize::from(header.held))];
    classify(whole, mode, kinds)?;
    Ok((header, whole))
}

/// [`classify_slots`], then each slot's bytes copied: the decoder of
/// [`MessagePack::decode`] and [`MessagePack::decode_into`], each of which
/// gets its own copy, writing where its result lives.
#[inline(always)]
fn decode_slots(
    bytes: &[u8],
    mode: PackMode,
    kinds: &mut [Option<Kind>; MAX_MESSAGES],
    slots: &mut [Bytes; MAX_MESSAGES],
) -> Result<Header, DecodeError> {
    let (header, whole) = classify_slots(bytes, mode, kinds)?;
    // Fixed-size copies rather than `copy_from_slice` of the used slots: the
    // firmware image (opt-level s) keeps that function's length-mismatch
    // panic out of line, and this links no panic at all. A full pack is one
    // 225-byte copy; a shorter one, slot by slot, indexed (a `zip` of the
    // two slices compiles at opt-level s to a loop calling `memmove`, which
    // links compiler-builtins' 1.5 KiB `memmove` into the image).
    if let Ok(all) = <&[Bytes; MAX_MESSAGES]>::try_from(whole) {
        *slots = *all;
    } else {
        for (i, slot) in slots.iter_mut().enumerate() {
            if let Some(message) = whole.get(i) {
                *slot = *message;
            }
        }
    }
    Ok(header)
}

/// Per type nibble, the kind of a slot of that type unless the type is in
/// [`CHECKED_TYPES`]: [`Kind::of`] without looking past byte 0 (a test holds
/// the two equal). `None`: a nested pack.
const KIND_OF_TYPE: [Option<Kind>; 16] = {
    let mut kinds = [Some(Kind::Reserved); 16];
    kinds[0x0] = Some(Kind::BasicId);
    kinds[0x1] = Some(Kind::Location);
    kinds[0x2] = Some(Kind::Authentication);
    kinds[0x3] = Some(Kind::SelfId);
    kinds[0x4] = Some(Kind::System);
    kinds[0x5] = Some(Kind::OperatorId);
    kinds[0xF] = None;
    kinds
};

/// Types whose slots [`Kind::of`] must read further: Authentication (page
/// 0's limits), Self-ID and 0xE (either may be the extension).
const CHECKED_TYPES: u16 = 1 << 0x2 | 1 << 0x3 | 1 << 0xE;

/// Types a strict pack refuses: reserved 0x6–0xE and a nested pack 0xF.
const NON_STANDARD_TYPES: u16 = !0x3F;

/// One message of type t in the per-type byte counters of [`classify`]
/// (bytes 0–5; a non-standard type is caught by [`NON_STANDARD_TYPES`]).
const COUNT_ONE: [u64; 16] = {
    let mut one = [0u64; 16];
    let mut t = 0;
    while t < MAX_PER_TYPE.len() {
        one[t] = 1 << (8 * t);
        t += 1;
    }
    one
};

/// Added to the counters, sets bit 7 of type t's byte iff its count
/// exceeds `MAX_PER_TYPE[t]` (counts are at most 9: no carry between bytes).
const OVER_LIMIT: u64 = {
    let mut add = 0u64;
    let mut t = 0;
    while t < MAX_PER_TYPE.len() {
        add |= (0x7F - MAX_PER_TYPE[t] as u64) << (8 * t);
        t += 1;
    }
    add
};

/// The kind of each slot of `messages` (each slot's own decoding rules; a
/// slot that fails them is `None`), after checkPackContent's rules in
/// strict mode. One pass: the strict rules are counted on the side and
/// checked once, after it; only the types that need it are read past byte 0.
#[inline(always)]
fn classify(messages: &[Bytes], mode: PackMode, kinds: &mut [Option<Kind>; MAX_MESSAGES]) -> Result<(), DecodeError> {
    let mut types = 0u16;
    let mut counts = 0u64;
    for (kind, message) in kinds.iter_mut().zip(messages) {
        let t = usize::from(message[0] >> 4);
        types |= 1 << t;
        counts += COUNT_ONE[t];
        *kind = if CHECKED_TYPES >> t & 1 == 0 { KIND_OF_TYPE[t] } else { Kind::of(message).ok() };
    }
    if mode == PackMode::Strict
        && (types & NON_STANDARD_TYPES != 0 || (counts + OVER_LIMIT) & 0x8080_8080_8080_8080 != 0)
    {
        first_offence(messages)?;
    }
    Ok(())
}

/// [`check_content`] on the slots' type nibbles, for the first offending
/// index and its reason (as the reference reports them).
#[cold]
fn first_offence(messages: &[Bytes]) -> Result<(), DecodeError> {
    let mut types = [0u8; MAX_MESSAGES];
    for (t, message) in types.iter_mut().zip(messages) {
        *t = message[0] >> 4;
    }
    check_content(&types[..messages.len().min(MAX_MESSAGES)])
        .map_err(|(index, reason)| DecodeError::BadPack { index, reason })
}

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
        // len ≤ MAX_SIZE by construction; the min spares the panic path.
        &self.bytes[..self.len.min(MAX_SIZE)]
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
    fn a_pack_is_its_slots_and_a_byte_per_slot() {
        // Header (version, n held, n declared, bytes present), nine kinds,
        // nine 25-byte slots, and the trailing byte count (aligned).
        let unaligned = 4 + MAX_MESSAGES + MAX_MESSAGES * MESSAGE_SIZE + core::mem::size_of::<usize>();
        assert_eq!(core::mem::size_of::<MessagePack>(), unaligned.next_multiple_of(core::mem::align_of::<usize>()));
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
        assert_eq!(lenient.messages().collect::<std::vec::Vec<_>>(), [location, reserved]);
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
        assert!(MessagePack::decode(&pack.as_bytes()[..40], PackMode::Strict).is_err());
    }

    /// A pack that declares more messages than it holds is the messages it
    /// held and a notice saying so; nothing is invented, so encoding it
    /// writes no byte the input did not have.
    #[test]
    fn a_truncated_pack_holds_what_it_held_and_says_so() {
        let location: Message = Location::default().into();
        let system: Message = crate::System::default().into();
        let full = MessagePack::new(&[basic_id(), location, system]).unwrap().encode();
        let cut = &full.as_bytes()[..3 + 25 + 12];
        let lenient = MessagePack::decode(cut, PackMode::Lenient).unwrap();
        assert_eq!(lenient.len(), 1);
        assert_eq!(lenient.declared_len(), 3);
        assert_eq!(lenient.messages().collect::<std::vec::Vec<_>>(), [basic_id()]);
        assert_eq!(lenient.errors().count(), 0);
        assert_eq!(lenient.notice(), Some(PackNotice::Truncated { declared: 3, held: 1, partial_bytes: 12 }));
        let mut held = std::vec![0xF2, 25, 1];
        held.extend_from_slice(&basic_id().encode());
        assert_eq!(lenient.encode().as_bytes(), &held[..]);
        // Only the header: nothing held, nothing written back.
        let empty = MessagePack::decode(&full.as_bytes()[..3], PackMode::Lenient).unwrap();
        assert_eq!((empty.len(), empty.encode().as_bytes()), (0, &[0xF2, 25, 0][..]));
        assert_eq!(empty.notice(), Some(PackNotice::Truncated { declared: 3, held: 0, partial_bytes: 0 }));
        // The whole pack: no notice.
        assert_eq!(MessagePack::decode(full.as_bytes(), PackMode::Lenient).unwrap().notice(), None);
    }

    /// Bytes after the declared messages (BLE 5 padding, or anything else)
    /// are not part of the pack, and are reported, in both modes.
    #[test]
    fn trailing_bytes_are_reported() {
        let full = MessagePack::new(&[basic_id()]).unwrap().encode();
        let mut long = full.as_bytes().to_vec();
        long.extend_from_slice(&[0xAA; 5]);
        for mode in [PackMode::Strict, PackMode::Lenient] {
            let pack = MessagePack::decode(&long, mode).unwrap();
            assert_eq!(pack.notice(), Some(PackNotice::Trailing { bytes: 5 }));
            assert_eq!(pack.encode().as_bytes(), full.as_bytes());
            let mut scratch = MessagePack::EMPTY;
            scratch.decode_into(&long, mode).unwrap();
            assert_eq!(scratch.notice(), Some(PackNotice::Trailing { bytes: 5 }));
        }
        let padded = MessagePack::decode(full.padded(), PackMode::Strict).unwrap();
        assert_eq!(padded.notice(), Some(PackNotice::Trailing { bytes: MAX_SIZE - 28 }));
    }

    #[test]
    fn a_bad_extension_in_a_self_id_slot_is_a_self_id() {
        // A Self-ID marked as the extension (desc 201, "uN", version 1) with
        // the reserved candidate 0 is an ordinary Self-ID (spec/extension.md
        // §5), as the reference decodes it: the slot decodes, in both modes.
        let mut bad = [0u8; 25];
        bad[..5].copy_from_slice(&[0x32, 201, b'u', b'N', 0x01]);
        let mut bytes = std::vec![0xF2, 25, 2];
        bytes.extend_from_slice(&basic_id().encode());
        bytes.extend_from_slice(&bad);
        for mode in [PackMode::Strict, PackMode::Lenient] {
            let pack = MessagePack::decode(&bytes, mode).unwrap();
            assert_eq!(pack.errors().count(), 0);
            let Some(Message::SelfId(self_id)) = pack.messages().nth(1) else { panic!("{pack:?}") };
            assert_eq!(self_id.extension(), Some(Err(crate::extension::ExtensionError::ReservedCandidate)));
            assert_eq!(pack.encode().as_bytes(), &bytes[..]);
        }
    }

    proptest! {
        /// The borrowed decode is the owned one.
        #[test]
        fn view_is_decode(bytes in proptest::collection::vec(any::<u8>(), 0..260), strict: bool, pack_header: bool) {
            let mut bytes = bytes;
            if pack_header && bytes.len() >= 3 {
                bytes[0] = 0xF2;
                bytes[1] = 25;
                bytes[2] %= 10;
            }
            let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
            match (PackView::decode(&bytes, mode), MessagePack::decode(&bytes, mode)) {
                (Ok(view), Ok(pack)) => {
                    prop_assert_eq!(view.len(), pack.len());
                    prop_assert_eq!(view.notice(), pack.notice());
                    prop_assert!(view.messages().eq(pack.messages()));
                    prop_assert!(view.entries().eq(pack.entries()));
                    prop_assert_eq!(view.to_pack(), pack);
                }
                (Err(a), Err(b)) => prop_assert_eq!(a, b),
                (a, b) => prop_assert!(false, "view {:?} vs decode {:?}", a, b),
            }
        }

        /// The table that spares `classify` a call per slot is `Kind::of`
        /// for every type that is not looked at further.
        #[test]
        fn kind_table_is_kind_of(bytes in proptest::array::uniform25(any::<u8>())) {
            let t = usize::from(bytes[0] >> 4);
            if CHECKED_TYPES >> t & 1 == 0 {
                prop_assert_eq!(KIND_OF_TYPE[t], Kind::of(&bytes).ok());
            }
        }

        /// The counters `classify` checks once after its pass refuse exactly
        /// the type sequences `checkPackContent` refuses, and the index and
        /// reason reported are its own.
        #[test]
        fn counted_rules_are_check_content(types in proptest::collection::vec(0u8..16, 1..=9)) {
            let messages: std::vec::Vec<Bytes> = types.iter().map(|t| {
                let mut m = [0u8; MESSAGE_SIZE];
                m[0] = t << 4 | 2;
                m
            }).collect();
            let mut kinds = [None; MAX_MESSAGES];
            let ours = classify(&messages, PackMode::Strict, &mut kinds);
            let reference = check_content(&types).map_err(|(index, reason)| DecodeError::BadPack { index, reason });
            prop_assert_eq!(ours, reference);
            prop_assert!(classify(&messages, PackMode::Lenient, &mut kinds).is_ok());
        }

        #[test]
        fn never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..260), strict: bool) {
            let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
            if let Ok(pack) = MessagePack::decode(&bytes, mode) {
                // No byte is made up: the encoding is the input's header with
                // the count of messages held, then the input's bytes.
                let encoded = pack.encode();
                let encoded = encoded.as_bytes();
                prop_assert!(encoded.len() <= bytes.len());
                prop_assert_eq!(&encoded[..2], &bytes[..2]);
                prop_assert_eq!(usize::from(encoded[2]), pack.len());
                prop_assert_eq!(&encoded[3..], &bytes[3..encoded.len()]);
                let accounted = match pack.notice() {
                    None => encoded.len(),
                    Some(PackNotice::Trailing { bytes }) => encoded.len() + bytes,
                    Some(PackNotice::Truncated { declared, held, partial_bytes }) => {
                        prop_assert_eq!(mode, PackMode::Lenient);
                        prop_assert_eq!((usize::from(declared), usize::from(held)), (pack.declared_len(), pack.len()));
                        prop_assert!(declared > held && partial_bytes < 25);
                        encoded.len() + usize::from(partial_bytes)
                    }
                };
                prop_assert_eq!(accounted, bytes.len(), "every input byte is held or reported");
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
