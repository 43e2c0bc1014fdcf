//! Self-ID message (type 0x3): the operator's description of the flight.
//!
//! | byte | field |
//! |---|---|
//! | 0 | message type 0x3 / protocol version |
//! | 1 | `desc_type` (0 text, 1 emergency, 2 extended status, 201–255 private use) |
//! | 2–24 | `desc`, 23 bytes of text, NUL-padded |

use crate::wire::{self, Bytes, FieldSpec};
use crate::{DescType, EncodeError};

/// Field table (see `spec/fields.csv`).
#[allow(missing_docs)]
pub mod field {
    use super::FieldSpec;
    pub use crate::wire::{MESSAGE_TYPE, PROTOCOL_VERSION};
    pub const DESC_TYPE: FieldSpec = FieldSpec::bytes("desc_type", 1, 1);
    pub const DESC: FieldSpec = FieldSpec::bytes("desc", 2, 23);
    /// Every field, in wire order.
    pub const FIELDS: &[FieldSpec] = &[MESSAGE_TYPE, PROTOCOL_VERSION, DESC_TYPE, DESC];
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0x3;

/// A decoded or built Self-ID message: its 25-byte wire image, read and
/// written through typed accessors (see [`crate::Location`]).
///
/// ```
/// use ridx::{DescType, SelfId};
///
/// let self_id = SelfId::from_text(DescType::TEXT, b"Power line survey")?;
/// let received = SelfId::decode(&self_id.encode())?;
/// assert_eq!((received.desc_type(), received.text()), (DescType::TEXT, &b"Power line survey"[..]));
/// assert_eq!(received.extension(), None); // not the uNMAC extension's carriage
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct SelfId(Bytes);

wire_image!(SelfId, checked by type MESSAGE_TYPE);

impl SelfId {
    /// A Self-ID from text, as `strncpy` (at most 23 bytes).
    pub fn from_text(desc_type: DescType, text: &[u8]) -> Result<Self, EncodeError> {
        Ok(Self::EMPTY.with_desc_type(desc_type).with_desc(wire::text_slot("desc", text)?))
    }

    /// The uNMAC extension this Self-ID carries (`spec/extension.md`), if it
    /// bears the extension's marker (description type 201, then `"uN"`):
    /// `Some(Ok(_))` for an intact one, `Some(Err(reason))` for one whose
    /// body breaks a rule of spec §5. [`crate::Message::decode`] gives an
    /// intact one as [`crate::Message::Extension`], so a decoded
    /// [`crate::Message::SelfId`] bearing the marker always has a reason here:
    /// it is an ordinary Self-ID, as the reference decodes it, and this is the
    /// note beside it.
    ///
    /// ```
    /// use ridx::extension::{Candidate, Carriage, Extension, ExtensionBody, ExtensionError};
    /// use ridx::Message;
    ///
    /// let mut bytes = Extension::new(Carriage::SelfId, ExtensionBody::new(Candidate::Two)).encode();
    /// bytes[4] &= !0x30; // candidate 0: reserved
    /// let Ok(Message::SelfId(self_id)) = Message::decode(&bytes) else { panic!() };
    /// assert_eq!(self_id.extension(), Some(Err(ExtensionError::ReservedCandidate)));
    /// ```
    pub fn extension(&self) -> Option<Result<crate::extension::Extension, crate::extension::ExtensionError>> {
        crate::extension::Extension::carried_by_self_id(&self.0)
    }

    /// The description text (bytes before the first NUL).
    pub fn text(&self) -> &[u8] {
        wire::until_nul(&self.0[field::DESC.byte..])
    }

    wire_field! {
        /// Description type.
        desc_type / set_desc_type / with_desc_type: DescType,
        read |b| DescType::from_wire(wire::get_u8(b, field::DESC_TYPE)),
        write |b, v| wire::put_u8(b, field::DESC_TYPE, v.code())
    }

    wire_field! {
        /// The 23 description bytes as sent (text up to the first NUL).
        desc / set_desc / with_desc: [u8; 23],
        read |b| wire::get_array(b, field::DESC),
        write |b, v| wire::put_array(b, field::DESC, &v)
    }
}

impl core::fmt::Debug for SelfId {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("SelfId")
            .field("protocol_version", &self.protocol_version())
            .field("desc_type", &self.desc_type())
            .field("desc", &self.desc())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_round_trip() {
        let m = SelfId::from_text(DescType::TEXT, b"Survey flight").unwrap();
        let back = SelfId::decode(&m.encode()).unwrap();
        assert_eq!(back.text(), b"Survey flight");
        assert!(SelfId::from_text(DescType::TEXT, &[b'x'; 24]).is_err());
        assert_eq!(SelfId::from_text(DescType::TEXT, &[b'x'; 23]).unwrap().text().len(), 23);
    }

    proptest::proptest! {
        /// Each setter writes its field's bits (the field table's) and no others.
        #[test]
        fn setters_write_only_their_bits(
            mut a in proptest::array::uniform25(proptest::prelude::any::<u8>()),
            mut d in proptest::array::uniform25(proptest::prelude::any::<u8>()),
        ) {
            a[0] = (a[0] & 0x0F) | (MESSAGE_TYPE << 4);
            d[0] = (d[0] & 0x0F) | (MESSAGE_TYPE << 4);
            let (a, d) = (SelfId::decode(&a).unwrap(), SelfId::decode(&d).unwrap());
            assert_setter!(a, d, protocol_version / set_protocol_version, [field::PROTOCOL_VERSION]);
            assert_setter!(a, d, desc_type / set_desc_type, [field::DESC_TYPE]);
            assert_setter!(a, d, desc / set_desc, [field::DESC]);
        }
    }
}
