//! Basic ID message (type 0x0): the aircraft's identity.
//!
//! | byte | bits | field |
//! |---|---|---|
//! | 0 | 7–4 / 3–0 | message type 0x0 / protocol version |
//! | 1 | 7–4 | `id_type` |
//! | 1 | 3–0 | `ua_type` |
//! | 2–21 | | `uas_id`, 20 bytes (text for ID types 1, 2; binary otherwise) |
//! | 22–24 | | reserved |

use crate::wire::{self, Bytes, FieldSpec};
use crate::{EncodeError, IdType, UaType};

/// Field table (see `spec/fields.csv`).
pub mod field {
    use super::FieldSpec;
    pub use crate::wire::{MESSAGE_TYPE, PROTOCOL_VERSION};
    /// ID type, byte 1 bits 4–7.
    pub const ID_TYPE: FieldSpec = FieldSpec::bits("id_type", 1, 4, 4);
    /// UA type, byte 1 bits 0–3.
    pub const UA_TYPE: FieldSpec = FieldSpec::bits("ua_type", 1, 0, 4);
    /// UAS ID, bytes 2–21.
    pub const UAS_ID: FieldSpec = FieldSpec::bytes("uas_id", 2, 20);
    /// Reserved, bytes 22–24.
    pub const RESERVED: FieldSpec = FieldSpec::bytes("reserved", 22, 3).reserved();
    /// Every field, in wire order.
    pub const FIELDS: &[FieldSpec] = &[MESSAGE_TYPE, PROTOCOL_VERSION, UA_TYPE, ID_TYPE, UAS_ID, RESERVED];
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0x0;

/// The 20 bytes of a UAS ID.
///
/// Text IDs (serial number, CAA registration) are ASCII, NUL-padded; the
/// bytes are kept exactly as received, so bytes after a NUL survive a round
/// trip through the library (not through JSON, which holds the text).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct UasId(pub [u8; 20]);

impl UasId {
    /// A text ID, as `strncpy`: up to the first NUL, then zeros; at most 20 bytes.
    pub fn from_text(text: &[u8]) -> Result<Self, EncodeError> {
        wire::text_slot("uas_id", text).map(Self)
    }

    /// The bytes before the first NUL (the text of a text ID).
    pub fn text(&self) -> &[u8] {
        wire::until_nul(&self.0)
    }
}

/// A decoded or built Basic ID message: its 25-byte wire image, read and
/// written through typed accessors (see [`crate::Location`]).
///
/// ```
/// use ridx::{BasicId, IdType, UaType, UasId};
///
/// let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"1581F5FKD229400B")?);
/// let received = BasicId::decode(&basic_id.encode())?;
/// assert_eq!(received.id_type(), IdType::SERIAL_NUMBER);
/// assert_eq!(received.uas_id_text(), b"1581F5FKD229400B");
/// assert!(UasId::from_text(&[b'x'; 21]).is_err()); // 20 bytes at most
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct BasicId(Bytes);

wire_image!(BasicId, checked by type MESSAGE_TYPE);

impl BasicId {
    /// A Basic ID with reserved bytes zero and protocol version 2.
    pub fn new(id_type: IdType, ua_type: UaType, uas_id: UasId) -> Self {
        Self::EMPTY.with_id_type(id_type).with_ua_type(ua_type).with_uas_id(uas_id)
    }

    code_field! {
        /// ID type.
        id_type / set_id_type / with_id_type: IdType = field::ID_TYPE
    }

    code_field! {
        /// UA type.
        ua_type / set_ua_type / with_ua_type: UaType = field::UA_TYPE
    }

    wire_field! {
        /// The ID.
        uas_id / set_uas_id / with_uas_id: UasId,
        read |b| UasId(wire::get_array(b, field::UAS_ID)),
        write |b, v| wire::put_array(b, field::UAS_ID, &v.0)
    }

    /// The UAS ID's bytes before the first NUL (the text of a text ID), read
    /// in place: `uas_id().text()` without the copy.
    pub fn uas_id_text(&self) -> &[u8] {
        let f = field::UAS_ID;
        wire::until_nul(&self.0[f.byte..f.byte + f.len()])
    }

    wire_field! {
        /// Reserved bytes 22–24 (zero when sent; kept when received).
        reserved / set_reserved / with_reserved: [u8; 3],
        read |b| wire::get_array(b, field::RESERVED),
        write |b, v| wire::put_array(b, field::RESERVED, &v)
    }
}

impl core::fmt::Debug for BasicId {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("BasicId")
            .field("protocol_version", &self.protocol_version())
            .field("id_type", &self.id_type())
            .field("ua_type", &self.ua_type())
            .field("uas_id", &self.uas_id())
            .field("reserved", &self.reserved())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn serial_number_example() {
        // TRANSPORTS.md's synthetic BLE frame: Basic ID "jMTLSp5vX|wiJ6".
        let hex = b"\x02\x1ejMTLSp5vX|wiJ6\0\0\0\0\0\0\0\0\0";
        let m = BasicId::decode(hex).unwrap();
        assert_eq!(m.id_type(), IdType::SERIAL_NUMBER);
        assert_eq!(m.ua_type(), UaType::GROUND_OBSTACLE);
        assert_eq!(m.uas_id_text(), b"jMTLSp5vX|wiJ6");
        assert_eq!(m.protocol_version().code(), 2);
        assert_eq!(&m.encode(), hex);
    }

    #[test]
    fn too_long_text_is_refused() {
        assert_eq!(UasId::from_text(&[b'A'; 21]), Err(EncodeError::TooLong { field: "uas_id", length: 21, max: 20 }));
        assert_eq!(UasId::from_text(b"AB\0CD").unwrap().0[..4], *b"AB\0\0");
    }

    proptest! {
        #[test]
        fn decode_encode_is_identity(mut b in proptest::array::uniform25(any::<u8>())) {
            b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
            prop_assert_eq!(BasicId::decode(&b).unwrap().encode(), b);
        }

        /// Each setter writes its field's bits (the field table's) and no others.
        #[test]
        fn setters_write_only_their_bits(mut a in proptest::array::uniform25(any::<u8>()), mut d in proptest::array::uniform25(any::<u8>())) {
            a[0] &= 0x0F;
            d[0] &= 0x0F;
            let (a, d) = (BasicId::decode(&a).unwrap(), BasicId::decode(&d).unwrap());
            assert_setter!(a, d, protocol_version / set_protocol_version, [field::PROTOCOL_VERSION]);
            assert_setter!(a, d, id_type / set_id_type, [field::ID_TYPE]);
            assert_setter!(a, d, ua_type / set_ua_type, [field::UA_TYPE]);
            assert_setter!(a, d, uas_id / set_uas_id, [field::UAS_ID]);
            assert_setter!(a, d, reserved / set_reserved, [field::RESERVED]);
            let id = a.uas_id();
            prop_assert_eq!(a.uas_id_text(), id.text());
        }
    }
}
