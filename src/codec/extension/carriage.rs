//! The 25-byte extension message and the two carriages it travels in.

use super::{
    BODY_LEN, Candidate, ExtensionBody, ExtensionError, FORMAT_VERSION, MARKER, NATIVE_MESSAGE_TYPE,
    SELF_ID_MESSAGE_TYPE, field, get_u16, uas_id_check,
};
use crate::wire::Bytes;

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
