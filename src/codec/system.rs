//! System message (type 0x4): the operator's position, the operating area,
//! the EU classification and the time.
//!
//! | byte | bits | field |
//! |---|---|---|
//! | 0 | 7–4 / 3–0 | message type 0x4 / protocol version |
//! | 1 | 7–5 | reserved |
//! | 1 | 4–2 | `classification_type` |
//! | 1 | 1–0 | `operator_location_type` |
//! | 2–5 | | `operator_latitude` (i32, 1e-7°) |
//! | 6–9 | | `operator_longitude` (i32, 1e-7°) |
//! | 10–11 | | `area_count` (u16) |
//! | 12 | | `area_radius` (u8, 10 m) |
//! | 13–14 | | `area_ceiling` (u16, (m + 1000) / 0.5) |
//! | 15–16 | | `area_floor` |
//! | 17 | 7–4 / 3–0 | `category_eu` / `class_eu` |
//! | 18–19 | | `operator_altitude_geo` |
//! | 20–23 | | `timestamp` (u32, s since 2019-01-01 00:00 UTC) |
//! | 24 | | reserved |

use crate::wire::{Bytes, FieldSpec, get_bits, get_u8, get_u16, get_u32, put_bits, put_u8, put_u16, put_u32};
use crate::{AreaRadius, CategoryEu, ClassEu, ClassificationType, EncodeError, OperatorLocationType, Since2019};

/// Field table (see `spec/fields.csv`).
#[allow(missing_docs)]
pub mod field {
    use super::FieldSpec;
    pub use crate::wire::{MESSAGE_TYPE, PROTOCOL_VERSION};
    pub const OPERATOR_LOCATION_TYPE: FieldSpec = FieldSpec::bits("operator_location_type", 1, 0, 2);
    pub const CLASSIFICATION_TYPE: FieldSpec = FieldSpec::bits("classification_type", 1, 2, 3);
    pub const RESERVED_1: FieldSpec = FieldSpec::bits("reserved_1", 1, 5, 3).reserved();
    pub const OPERATOR_LATITUDE: FieldSpec = FieldSpec::bytes("operator_latitude", 2, 4);
    pub const OPERATOR_LONGITUDE: FieldSpec = FieldSpec::bytes("operator_longitude", 6, 4);
    pub const AREA_COUNT: FieldSpec = FieldSpec::bytes("area_count", 10, 2);
    pub const AREA_RADIUS: FieldSpec = FieldSpec::bytes("area_radius", 12, 1);
    pub const AREA_CEILING: FieldSpec = FieldSpec::bytes("area_ceiling", 13, 2);
    pub const AREA_FLOOR: FieldSpec = FieldSpec::bytes("area_floor", 15, 2);
    pub const CLASS_EU: FieldSpec = FieldSpec::bits("class_eu", 17, 0, 4);
    pub const CATEGORY_EU: FieldSpec = FieldSpec::bits("category_eu", 17, 4, 4);
    pub const OPERATOR_ALTITUDE_GEO: FieldSpec = FieldSpec::bytes("operator_altitude_geo", 18, 2);
    pub const TIMESTAMP: FieldSpec = FieldSpec::bytes("timestamp", 20, 4);
    pub const RESERVED_24: FieldSpec = FieldSpec::bytes("reserved_24", 24, 1).reserved();
    /// Every field, in wire order.
    pub const FIELDS: &[FieldSpec] = &[
        MESSAGE_TYPE,
        PROTOCOL_VERSION,
        OPERATOR_LOCATION_TYPE,
        CLASSIFICATION_TYPE,
        RESERVED_1,
        OPERATOR_LATITUDE,
        OPERATOR_LONGITUDE,
        AREA_COUNT,
        AREA_RADIUS,
        AREA_CEILING,
        AREA_FLOOR,
        CLASS_EU,
        CATEGORY_EU,
        OPERATOR_ALTITUDE_GEO,
        TIMESTAMP,
        RESERVED_24,
    ];
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0x4;

/// Reserved bits of a System message: zero when sent, kept when received.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct SystemReserved {
    bits: u8,
    byte: u8,
}

impl SystemReserved {
    /// The reserved bits: byte 1 bits 5–7 (`bits` ≤ 7) and byte 24.
    pub const fn new(bits: u8, byte: u8) -> Result<Self, EncodeError> {
        if bits > 0x07 {
            return Err(EncodeError::OutOfRange {
                field: field::RESERVED_1.name,
                value: bits as f64,
                min: 0.0,
                max: 7.0,
                unknown: None,
            });
        }
        Ok(Self { bits, byte })
    }

    /// Byte 1 bits 5–7 (0–7).
    pub const fn bits(self) -> u8 {
        self.bits
    }

    /// Byte 24.
    pub const fn byte(self) -> u8 {
        self.byte
    }

    /// True when every reserved bit is zero, as a sender must leave them.
    pub const fn is_zero(self) -> bool {
        self.bits == 0 && self.byte == 0
    }
}

/// A decoded or built System message: its 25-byte wire image, read and
/// written through typed accessors (see [`crate::Location`]). Build one with
/// [`System::default`] and the `with_*` methods.
///
/// ```
/// use ridx::*;
///
/// let system = System::default()
///     .with_operator_location_type(OperatorLocationType::LIVE_GNSS)
///     .with_operator_latitude(Angle::latitude("operator_latitude", 50.8629)?)
///     .with_operator_longitude(Angle::longitude("operator_longitude", 4.6790)?)
///     .with_area_count(1)
///     .with_timestamp(Since2019(250_000_123));
/// let received = System::decode(&system.encode())?;
/// assert_eq!(received.operator_latitude().degrees(), 50.8629);
/// assert_eq!((received.area_count(), received.timestamp()), (1, Since2019(250_000_123)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct System(Bytes);

wire_image!(System, checked by type MESSAGE_TYPE);

impl System {
    /// A System message with only an operator position (and the one area
    /// F3411 requires), as the formats other than F3411 give it: `None`
    /// when either coordinate is out of range.
    pub(crate) fn at_operator_position(
        location_type: OperatorLocationType,
        latitude_deg: f64,
        longitude_deg: f64,
    ) -> Option<System> {
        let latitude = crate::Angle::latitude("operator_latitude", latitude_deg).ok()?;
        let longitude = crate::Angle::longitude("operator_longitude", longitude_deg).ok()?;
        Some(
            System::default()
                .with_operator_location_type(location_type)
                .with_operator_latitude(latitude)
                .with_operator_longitude(longitude)
                .with_area_count(1),
        )
    }

    code_field! {
        /// Source of the operator location.
        operator_location_type / set_operator_location_type / with_operator_location_type: OperatorLocationType =
            field::OPERATOR_LOCATION_TYPE
    }

    code_field! {
        /// Classification region. The EU category and class are carried whatever
        /// its value, as the reference does.
        classification_type / set_classification_type / with_classification_type: ClassificationType =
            field::CLASSIFICATION_TYPE
    }

    angle_field! {
        /// Operator latitude.
        operator_latitude / set_operator_latitude / with_operator_latitude = field::OPERATOR_LATITUDE
    }

    angle_field! {
        /// Operator longitude.
        operator_longitude / set_operator_longitude / with_operator_longitude = field::OPERATOR_LONGITUDE
    }

    wire_field! {
        /// Number of aircraft in the area.
        area_count / set_area_count / with_area_count: u16,
        read |b| get_u16(b, field::AREA_COUNT),
        write |b, v| put_u16(b, field::AREA_COUNT, v)
    }

    wire_field! {
        /// Radius of the operating area.
        area_radius / set_area_radius / with_area_radius: AreaRadius,
        read |b| AreaRadius::from_raw(get_u8(b, field::AREA_RADIUS)),
        write |b, v| put_u8(b, field::AREA_RADIUS, v.raw())
    }

    altitude_field! {
        /// Area ceiling (geodetic).
        area_ceiling / set_area_ceiling / with_area_ceiling = field::AREA_CEILING
    }

    altitude_field! {
        /// Area floor (geodetic).
        area_floor / set_area_floor / with_area_floor = field::AREA_FLOOR
    }

    code_field! {
        /// EU category.
        category_eu / set_category_eu / with_category_eu: CategoryEu = field::CATEGORY_EU
    }

    code_field! {
        /// EU class.
        class_eu / set_class_eu / with_class_eu: ClassEu = field::CLASS_EU
    }

    altitude_field! {
        /// Operator geodetic altitude.
        operator_altitude_geo / set_operator_altitude_geo / with_operator_altitude_geo = field::OPERATOR_ALTITUDE_GEO
    }

    wire_field! {
        /// Time of the message.
        timestamp / set_timestamp / with_timestamp: Since2019,
        read |b| Since2019(get_u32(b, field::TIMESTAMP)),
        write |b, v| put_u32(b, field::TIMESTAMP, v.0)
    }

    wire_field! {
        /// Reserved bits.
        reserved / set_reserved / with_reserved: SystemReserved,
        read |b| SystemReserved { bits: get_bits(b, field::RESERVED_1), byte: get_u8(b, field::RESERVED_24) },
        write |b, v| {
            put_bits(b, field::RESERVED_1, v.bits);
            put_u8(b, field::RESERVED_24, v.byte);
        }
    }
}

impl core::fmt::Debug for System {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("System")
            .field("protocol_version", &self.protocol_version())
            .field("operator_location_type", &self.operator_location_type())
            .field("classification_type", &self.classification_type())
            .field("operator_latitude", &self.operator_latitude())
            .field("operator_longitude", &self.operator_longitude())
            .field("area_count", &self.area_count())
            .field("area_radius", &self.area_radius())
            .field("area_ceiling", &self.area_ceiling())
            .field("area_floor", &self.area_floor())
            .field("category_eu", &self.category_eu())
            .field("class_eu", &self.class_eu())
            .field("operator_altitude_geo", &self.operator_altitude_geo())
            .field("timestamp", &self.timestamp())
            .field("reserved", &self.reserved())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn reserved_bits_are_bounded() {
        assert!(SystemReserved::new(7, 255).is_ok());
        assert!(matches!(
            SystemReserved::new(8, 0),
            Err(EncodeError::OutOfRange { field: "reserved_1", max: 7.0, .. })
        ));
    }

    fn system(mut b: Bytes) -> System {
        b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
        System::decode(&b).unwrap()
    }

    proptest! {
        #[test]
        fn decode_encode_is_identity(mut b in proptest::array::uniform25(any::<u8>())) {
            b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
            prop_assert_eq!(System::decode(&b).unwrap().encode(), b);
        }

        /// Each setter writes its field's bits (the field table's) and no others.
        #[test]
        fn setters_write_only_their_bits(a in proptest::array::uniform25(any::<u8>()), d in proptest::array::uniform25(any::<u8>())) {
            let (a, d) = (system(a), system(d));
            use field::*;
            assert_setter!(a, d, protocol_version / set_protocol_version, [PROTOCOL_VERSION]);
            assert_setter!(a, d, operator_location_type / set_operator_location_type, [OPERATOR_LOCATION_TYPE]);
            assert_setter!(a, d, classification_type / set_classification_type, [CLASSIFICATION_TYPE]);
            assert_setter!(a, d, operator_latitude / set_operator_latitude, [OPERATOR_LATITUDE]);
            assert_setter!(a, d, operator_longitude / set_operator_longitude, [OPERATOR_LONGITUDE]);
            assert_setter!(a, d, area_count / set_area_count, [AREA_COUNT]);
            assert_setter!(a, d, area_radius / set_area_radius, [AREA_RADIUS]);
            assert_setter!(a, d, area_ceiling / set_area_ceiling, [AREA_CEILING]);
            assert_setter!(a, d, area_floor / set_area_floor, [AREA_FLOOR]);
            assert_setter!(a, d, category_eu / set_category_eu, [CATEGORY_EU]);
            assert_setter!(a, d, class_eu / set_class_eu, [CLASS_EU]);
            assert_setter!(a, d, operator_altitude_geo / set_operator_altitude_geo, [OPERATOR_ALTITUDE_GEO]);
            assert_setter!(a, d, timestamp / set_timestamp, [TIMESTAMP]);
            assert_setter!(a, d, reserved / set_reserved, [RESERVED_1, RESERVED_24]);
        }
    }
}
