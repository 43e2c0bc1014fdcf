//! Operator ID message (type 0x5): the operator's registration.
//!
//! | byte | field |
//! |---|---|
//! | 0 | message type 0x5 / protocol version |
//! | 1 | `operator_id_type` (0 operator ID, 201–255 private use) |
//! | 2–21 | `operator_id`, 20 bytes of text, NUL-padded |
//! | 22–24 | reserved |

use crate::wire::{self, Bytes, FieldSpec};
use crate::{EncodeError, OperatorIdType};

/// Field table (see `spec/fields.csv`).
#[allow(missing_docs)]
pub mod field {
    use super::FieldSpec;
    pub use crate::wire::{MESSAGE_TYPE, PROTOCOL_VERSION};
    pub const OPERATOR_ID_TYPE: FieldSpec = FieldSpec::bytes("operator_id_type", 1, 1);
    pub const OPERATOR_ID: FieldSpec = FieldSpec::bytes("operator_id", 2, 20);
    pub const RESERVED: FieldSpec = FieldSpec::bytes("reserved", 22, 3).reserved();
    /// Every field, in wire order.
    pub const FIELDS: &[FieldSpec] = &[MESSAGE_TYPE, PROTOCOL_VERSION, OPERATOR_ID_TYPE, OPERATOR_ID, RESERVED];
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0x5;

/// A decoded or built Operator ID message: its 25-byte wire image, read and
/// written through typed accessors (see [`crate::Location`]).
///
/// ```
/// use ridx::{OperatorId, OperatorIdType};
///
/// let operator_id = OperatorId::from_text(OperatorIdType::OPERATOR_ID, b"BEL-OP-0042XYZ")?;
/// let received = OperatorId::decode(&operator_id.encode())?;
/// assert_eq!(received.text(), b"BEL-OP-0042XYZ");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct OperatorId(Bytes);

wire_image!(OperatorId, checked by type MESSAGE_TYPE);

impl OperatorId {
    /// An Operator ID from text, as `strncpy` (at most 20 bytes).
    pub fn from_text(operator_id_type: OperatorIdType, text: &[u8]) -> Result<Self, EncodeError> {
        Ok(Self::EMPTY.with_operator_id_type(operator_id_type).with_operator_id(wire::text_slot("operator_id", text)?))
    }

    /// The ID text (bytes before the first NUL).
    pub fn text(&self) -> &[u8] {
        let f = field::OPERATOR_ID;
        wire::until_nul(&self.0[f.byte..f.byte + f.len()])
    }

    wire_field! {
        /// Operator ID type.
        operator_id_type / set_operator_id_type / with_operator_id_type: OperatorIdType,
        read |b| OperatorIdType::from_wire(wire::get_u8(b, field::OPERATOR_ID_TYPE)),
        write |b, v| wire::put_u8(b, field::OPERATOR_ID_TYPE, v.code())
    }

    wire_field! {
        /// The 20 ID bytes as sent (text up to the first NUL).
        operator_id / set_operator_id / with_operator_id: [u8; 20],
        read |b| wire::get_array(b, field::OPERATOR_ID),
        write |b, v| wire::put_array(b, field::OPERATOR_ID, &v)
    }

    wire_field! {
        /// Reserved bytes 22–24 (zero when sent; kept when received).
        reserved / set_reserved / with_reserved: [u8; 3],
        read |b| wire::get_array(b, field::RESERVED),
        write |b, v| wire::put_array(b, field::RESERVED, &v)
    }
}

impl core::fmt::Debug for OperatorId {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("OperatorId")
            .field("protocol_version", &self.protocol_version())
            .field("operator_id_type", &self.operator_id_type())
            .field("operator_id", &self.operator_id())
            .field("reserved", &self.reserved())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capture_example() {
        // odid_wifi_sample.pcap frame 2: Operator ID "GBR-OP-123ABCD", version 0.
        let mut b = [0u8; 25];
        b[0] = 0x50;
        b[2..16].copy_from_slice(b"GBR-OP-123ABCD");
        let m = OperatorId::decode(&b).unwrap();
        assert_eq!(m.text(), b"GBR-OP-123ABCD");
        assert_eq!(m.protocol_version().code(), 0);
        assert_eq!(m.encode(), b);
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
            let (a, d) = (OperatorId::decode(&a).unwrap(), OperatorId::decode(&d).unwrap());
            assert_setter!(a, d, protocol_version / set_protocol_version, [field::PROTOCOL_VERSION]);
            assert_setter!(a, d, operator_id_type / set_operator_id_type, [field::OPERATOR_ID_TYPE]);
            assert_setter!(a, d, operator_id / set_operator_id, [field::OPERATOR_ID]);
            assert_setter!(a, d, reserved / set_reserved, [field::RESERVED]);
        }
    }
}
