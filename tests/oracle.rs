//! A second, declarative model of every message, written with deku, held
//! equal to the hand-written codec. Only this test uses deku; the library
//! never does.
//!
//! The model reads as `spec/fields.csv`: each struct, variant and field is a
//! row, in wire order. Bit order: deku reads bits MSB-first within a byte by
//! default (the first field declared would take bits 7…); every model here is
//! `bit_order = "lsb"`, so, as in the table, the first field declared in a
//! byte takes bit 0. Multi-byte integers are `endian = "little"`.
//!
//! The one decoding rule of the standard messages is mirrored with deku's
//! `assert`: Authentication page 0 needs `last_page_index` < 16 and
//! `length` ≤ 17 + 23·`last_page_index`. A type nibble of 0xF has no variant,
//! as `Message::decode` refuses a pack.
//!
//! The uNMAC extension (`spec/extension_fields.csv`, both carriages) is its
//! own model, [`ExtensionWire`]: the marker is checked with `assert`s, the
//! body is read raw and spec §5's rules are applied in their order, so the
//! model says which rule a body breaks. [`Model`] puts the two together as a
//! receiver reads a message: an intact marked body is the extension, a broken
//! one an ordinary Self-ID (Self-ID carriage) or refused (native carriage).

mod common;
// The spec tables read with csv and bitvec (only these two tests use them).
#[path = "common/table.rs"]
mod table;

use common::{fields_of, raw};
use deku::ctx::{Endian, Order};
use deku::prelude::*;
use ridx::extension::{
    self, AirframeKind, AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, ExtensionError,
    PositionError,
};
use ridx::location::LocationReserved;
use ridx::*;

/// One 25-byte message.
///
/// | byte | bits | field |
/// |---|---|---|
/// | 0 | 0–3 | `protocol_version` |
/// | 0 | 4–7 | `message_type`: selects the body |
/// | 1–24 | | the body |
#[derive(Debug, Clone, PartialEq, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb", endian = "little")]
struct Wire {
    #[deku(bits = 4)]
    protocol_version: u8,
    #[deku(bits = 4)]
    message_type: u8,
    #[deku(ctx = "*message_type")]
    body: Body,
}

/// Bytes 1–24 of a message, by type.
#[derive(Debug, Clone, PartialEq, DekuRead, DekuWrite)]
#[deku(ctx = "endian: Endian, order: Order, message_type: u8", id = "message_type")]
#[deku(endian = "endian", bit_order = "order")]
enum Body {
    /// Basic ID (0x0).
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 1 | 0 | 4 | `ua_type` |
    /// | 1 | 4 | 4 | `id_type` |
    /// | 2 | 0 | 160 | `uas_id` |
    /// | 22 | 0 | 24 | `reserved` |
    #[deku(id = 0x0)]
    BasicId {
        #[deku(bits = 4)]
        ua_type: u8,
        #[deku(bits = 4)]
        id_type: u8,
        uas_id: [u8; 20],
        reserved: [u8; 3],
    },
    /// Location/Vector (0x1).
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 1 | 0 | 1 | `speed_mult` |
    /// | 1 | 1 | 1 | `ew_direction` |
    /// | 1 | 2 | 1 | `height_type` |
    /// | 1 | 3 | 1 | `reserved_1` |
    /// | 1 | 4 | 4 | `status` |
    /// | 2 | 0 | 8 | `direction` (u8) |
    /// | 3 | 0 | 8 | `speed_horizontal` (u8) |
    /// | 4 | 0 | 8 | `speed_vertical` (i8) |
    /// | 5 | 0 | 32 | `latitude` (i32le) |
    /// | 9 | 0 | 32 | `longitude` (i32le) |
    /// | 13 | 0 | 16 | `altitude_baro` (u16le) |
    /// | 15 | 0 | 16 | `altitude_geo` (u16le) |
    /// | 17 | 0 | 16 | `height` (u16le) |
    /// | 19 | 0 | 4 | `horiz_accuracy` |
    /// | 19 | 4 | 4 | `vert_accuracy` |
    /// | 20 | 0 | 4 | `speed_accuracy` |
    /// | 20 | 4 | 4 | `baro_accuracy` |
    /// | 21 | 0 | 16 | `timestamp` (u16le) |
    /// | 23 | 0 | 4 | `ts_accuracy` |
    /// | 23 | 4 | 4 | `reserved_23` |
    /// | 24 | 0 | 8 | `reserved_24` |
    #[deku(id = 0x1)]
    Location {
        #[deku(bits = 1)]
        speed_mult: u8,
        #[deku(bits = 1)]
        ew_direction: u8,
        #[deku(bits = 1)]
        height_type: u8,
        #[deku(bits = 1)]
        reserved_1: u8,
        #[deku(bits = 4)]
        status: u8,
        direction: u8,
        speed_horizontal: u8,
        speed_vertical: i8,
        latitude: i32,
        longitude: i32,
        altitude_baro: u16,
        altitude_geo: u16,
        height: u16,
        #[deku(bits = 4)]
        horiz_accuracy: u8,
        #[deku(bits = 4)]
        vert_accuracy: u8,
        #[deku(bits = 4)]
        speed_accuracy: u8,
        #[deku(bits = 4)]
        baro_accuracy: u8,
        timestamp: u16,
        #[deku(bits = 4)]
        ts_accuracy: u8,
        #[deku(bits = 4)]
        reserved_23: u8,
        reserved_24: u8,
    },
    /// Authentication (0x2).
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 1 | 0 | 4 | `data_page`: selects the page layout |
    /// | 1 | 4 | 4 | `auth_type` |
    /// | 2–24 | | | the page |
    #[deku(id = 0x2)]
    Authentication {
        #[deku(bits = 4)]
        data_page: u8,
        #[deku(bits = 4)]
        auth_type: u8,
        #[deku(ctx = "*data_page")]
        page: AuthPage,
    },
    /// Self-ID (0x3).
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 1 | 0 | 8 | `desc_type` |
    /// | 2 | 0 | 184 | `desc` |
    #[deku(id = 0x3)]
    SelfId { desc_type: u8, desc: [u8; 23] },
    /// System (0x4).
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 1 | 0 | 2 | `operator_location_type` |
    /// | 1 | 2 | 3 | `classification_type` |
    /// | 1 | 5 | 3 | `reserved_1` |
    /// | 2 | 0 | 32 | `operator_latitude` (i32le) |
    /// | 6 | 0 | 32 | `operator_longitude` (i32le) |
    /// | 10 | 0 | 16 | `area_count` (u16le) |
    /// | 12 | 0 | 8 | `area_radius` (u8) |
    /// | 13 | 0 | 16 | `area_ceiling` (u16le) |
    /// | 15 | 0 | 16 | `area_floor` (u16le) |
    /// | 17 | 0 | 4 | `class_eu` |
    /// | 17 | 4 | 4 | `category_eu` |
    /// | 18 | 0 | 16 | `operator_altitude_geo` (u16le) |
    /// | 20 | 0 | 32 | `timestamp` (u32le) |
    /// | 24 | 0 | 8 | `reserved_24` |
    #[deku(id = 0x4)]
    System {
        #[deku(bits = 2)]
        operator_location_type: u8,
        #[deku(bits = 3)]
        classification_type: u8,
        #[deku(bits = 3)]
        reserved_1: u8,
        operator_latitude: i32,
        operator_longitude: i32,
        area_count: u16,
        area_radius: u8,
        area_ceiling: u16,
        area_floor: u16,
        #[deku(bits = 4)]
        class_eu: u8,
        #[deku(bits = 4)]
        category_eu: u8,
        operator_altitude_geo: u16,
        timestamp: u32,
        reserved_24: u8,
    },
    /// Operator ID (0x5).
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 1 | 0 | 8 | `operator_id_type` |
    /// | 2 | 0 | 160 | `operator_id` |
    /// | 22 | 0 | 24 | `reserved` |
    #[deku(id = 0x5)]
    OperatorId { operator_id_type: u8, operator_id: [u8; 20], reserved: [u8; 3] },
    /// Reserved types 0x6–0xE: bytes 1–24 kept whole.
    #[deku(id_pat = "0x6..=0xE")]
    Reserved { payload: [u8; 24] },
}

/// Bytes 2–24 of an Authentication message, by `data_page`.
#[derive(Debug, Clone, PartialEq, DekuRead, DekuWrite)]
#[deku(ctx = "endian: Endian, order: Order, data_page: u8", id = "data_page")]
#[deku(endian = "endian", bit_order = "order")]
enum AuthPage {
    /// Page 0.
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 2 | 0 | 8 | `last_page_index`, < 16 |
    /// | 3 | 0 | 8 | `length`, ≤ 17 + 23·`last_page_index` |
    /// | 4 | 0 | 32 | `timestamp` (u32le) |
    /// | 8 | 0 | 136 | `auth_data` |
    #[deku(id = 0)]
    First {
        #[deku(assert = "*last_page_index < 16")]
        last_page_index: u8,
        #[deku(assert = "u32::from(*length) <= 17 + 23 * u32::from(*last_page_index)")]
        length: u8,
        timestamp: u32,
        auth_data: [u8; 17],
    },
    /// Pages 1–15.
    ///
    /// | byte | bit | width | field |
    /// |---|---|---|---|
    /// | 2 | 0 | 184 | `auth_data` |
    #[deku(id_pat = "1..=15")]
    Other { auth_data: [u8; 23] },
}

/// A message pack's header.
///
/// | byte | bit | width | field |
/// |---|---|---|---|
/// | 0 | 0 | 4 | `protocol_version` |
/// | 0 | 4 | 4 | `message_type`, 0xF |
/// | 1 | 0 | 8 | `single_message_size`, 25 |
/// | 2 | 0 | 8 | `msg_pack_size` n, ≤ 9 (0 is accepted by a lenient receiver) |
#[derive(Debug, Clone, PartialEq, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb", endian = "little")]
struct PackHeader {
    #[deku(bits = 4)]
    protocol_version: u8,
    #[deku(bits = 4, assert_eq = "0xF")]
    message_type: u8,
    #[deku(assert_eq = "25")]
    single_message_size: u8,
    #[deku(assert = "*msg_pack_size <= 9")]
    msg_pack_size: u8,
}

/// A message pack: [`PackHeader`]'s fields, then n messages of 25 bytes
/// (byte 3 on).
#[derive(Debug, Clone, PartialEq, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb", endian = "little")]
struct PackWire {
    #[deku(bits = 4)]
    protocol_version: u8,
    #[deku(bits = 4, assert_eq = "0xF")]
    message_type: u8,
    #[deku(assert_eq = "25")]
    single_message_size: u8,
    #[deku(assert = "*msg_pack_size <= 9")]
    msg_pack_size: u8,
    #[deku(count = "*msg_pack_size")]
    messages: Vec<[u8; 25]>,
}

/// The uNMAC extension in either carriage: `spec/extension_fields.csv`,
/// tables `unmac_self_id` and `unmac_native`, which have the same rows but
/// the type. deku checks the marker (type 0x3 or 0xE, description type 201,
/// `"uN"`) with `assert`s and reads the body raw; [`ExtensionWire::broken_rule`]
/// applies the checks of `spec/extension.md` §5 in their order.
///
/// | byte | bit | width | field |
/// |---|---|---|---|
/// | 0 | 0 | 4 | `protocol_version` |
/// | 0 | 4 | 4 | `message_type`: 0x3 (Self-ID carriage) or 0xE (native) |
/// | 1 | 0 | 8 | `desc_type`, 0xC9 |
/// | 2 | 0 | 16 | `magic`, `"uN"` |
/// | 4 | 0 | 4 | `format_version` |
/// | 4 | 4 | 2 | `candidate` |
/// | 4 | 6 | 1 | `airframe_kind` |
/// | 4 | 7 | 1 | `reserved_flag` |
/// | 5 | 0 | 16 | `airframe_size` (u16le, cm) |
/// | 7 | 0 | 16 | `horizontal_error` (u16le, mm) |
/// | 9 | 0 | 16 | `vertical_error` (u16le, mm) |
/// | 11 | 0 | 16 | `interval` (u16le, 125 µs) |
/// | 13 | 0 | 16 | `location_timestamp` (u16le) |
/// | 15 | 0 | 16 | `uas_id_check` (u16le) |
/// | 17 | 0 | 64 | `reserved` |
#[derive(Debug, Clone, PartialEq, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb", endian = "little")]
struct ExtensionWire {
    #[deku(bits = 4)]
    protocol_version: u8,
    #[deku(bits = 4, assert = "*message_type == 0x3 || *message_type == 0xE")]
    message_type: u8,
    #[deku(assert_eq = "0xC9")]
    desc_type: u8,
    #[deku(assert_eq = "*b\"uN\"")]
    magic: [u8; 2],
    #[deku(bits = 4)]
    format_version: u8,
    #[deku(bits = 2)]
    candidate: u8,
    #[deku(bits = 1)]
    airframe_kind: u8,
    #[deku(bits = 1)]
    reserved_flag: u8,
    airframe_size: u16,
    horizontal_error: u16,
    vertical_error: u16,
    interval: u16,
    location_timestamp: u16,
    uas_id_check: u16,
    reserved: [u8; 8],
}

/// 0xFFFF: "unknown" in the size, error and interval fields.
const UNKNOWN: u16 = 0xFFFF;

fn airframe_kind_of(bit: u8) -> AirframeKind {
    if bit == 0 { AirframeKind::UpperBound } else { AirframeKind::Actual }
}

impl ExtensionWire {
    fn read(bytes: &[u8; 25]) -> Result<Self, DekuError> {
        let ((rest, bit), wire) = ExtensionWire::from_bytes((bytes, 0))?;
        assert!(rest.is_empty() && bit == 0, "the model reads exactly 25 bytes");
        Ok(wire)
    }

    /// Spec §5's table, in its order: version ≠ 1, candidate 0, kind that
    /// is not the candidate's (0 for Candidate 1, 1 for 2 and 3), Δt code 0.
    fn broken_rule(&self) -> Option<ExtensionError> {
        if self.format_version != 1 {
            return Some(ExtensionError::UnknownVersion { version: self.format_version });
        }
        if self.candidate == 0 {
            return Some(ExtensionError::ReservedCandidate);
        }
        let expected = u8::from(self.candidate != 1);
        if self.airframe_kind != expected {
            return Some(ExtensionError::Inconsistent {
                candidate: self.candidate,
                airframe_kind: airframe_kind_of(self.airframe_kind),
                expected: airframe_kind_of(expected),
            });
        }
        (self.interval == 0).then_some(ExtensionError::ReservedInterval)
    }

    /// The table name and (name, raw value) pairs, in the CSV's row order.
    fn fields(&self) -> (&'static str, Vec<(&'static str, String)>) {
        let table = if self.message_type == 0x3 { "unmac_self_id" } else { "unmac_native" };
        (
            table,
            vec![
                ("protocol_version", raw(self.protocol_version)),
                ("message_type", raw(self.message_type)),
                ("desc_type", raw(self.desc_type)),
                ("magic", raw(self.magic)),
                ("format_version", raw(self.format_version)),
                ("candidate", raw(self.candidate)),
                ("airframe_kind", raw(self.airframe_kind)),
                ("reserved_flag", raw(self.reserved_flag)),
                ("airframe_size", raw(self.airframe_size)),
                ("horizontal_error", raw(self.horizontal_error)),
                ("vertical_error", raw(self.vertical_error)),
                ("interval", raw(self.interval)),
                ("location_timestamp", raw(self.location_timestamp)),
                ("uas_id_check", raw(self.uas_id_check)),
                ("reserved", raw(self.reserved)),
            ],
        )
    }

    /// The same extension built from the model's raw fields with the public
    /// constructors (not with the decoder); `None` if it breaks a rule.
    fn to_ridx(&self) -> Option<Extension> {
        if self.broken_rule().is_some() {
            return None;
        }
        let known = |raw: u16| (raw != UNKNOWN).then_some(raw);
        let body = ExtensionBody {
            candidate: Candidate::from_code(self.candidate).unwrap(),
            airframe_size: known(self.airframe_size).map(|cm| AirframeSize::from_cm(cm).unwrap()),
            horizontal_error: known(self.horizontal_error).map(|mm| PositionError::from_mm(mm).unwrap()),
            vertical_error: known(self.vertical_error).map(|mm| PositionError::from_mm(mm).unwrap()),
            interval: known(self.interval).map(|units| BroadcastInterval::from_units(units).unwrap()),
            location_timestamp: self.location_timestamp,
            uas_id_check: self.uas_id_check,
            reserved_flag: self.reserved_flag == 1,
            reserved: self.reserved,
        };
        let carriage = if self.message_type == 0x3 { Carriage::SelfId } else { Carriage::Native };
        let version = ProtocolVersion::new(self.protocol_version).expect("builders take versions 0–2");
        Some(Extension::new(carriage, body).with_protocol_version(version))
    }
}

/// An extension's fields as the codec gives them, through its accessors
/// (never from bytes), named and ordered as [`ExtensionWire::fields`].
fn extension_fields(e: &Extension) -> (&'static str, Vec<(&'static str, String)>) {
    let b = e.body();
    let (table, message_type) = match e.carriage() {
        Carriage::SelfId => ("unmac_self_id", extension::SELF_ID_MESSAGE_TYPE),
        Carriage::Native => ("unmac_native", extension::NATIVE_MESSAGE_TYPE),
    };
    let code = |v: Option<u16>| v.unwrap_or(UNKNOWN);
    (
        table,
        vec![
            ("protocol_version", raw(e.protocol_version().code())),
            ("message_type", raw(message_type)),
            ("desc_type", raw(extension::MARKER[0])),
            ("magic", raw([extension::MARKER[1], extension::MARKER[2]])),
            ("format_version", raw(extension::FORMAT_VERSION)),
            ("candidate", raw(b.candidate.code())),
            ("airframe_kind", raw(b.airframe_kind() as u8)),
            ("reserved_flag", raw(u8::from(b.reserved_flag))),
            ("airframe_size", raw(code(b.airframe_size.map(AirframeSize::cm)))),
            ("horizontal_error", raw(code(b.horizontal_error.map(PositionError::mm)))),
            ("vertical_error", raw(code(b.vertical_error.map(PositionError::mm)))),
            ("interval", raw(code(b.interval.map(BroadcastInterval::units)))),
            ("location_timestamp", raw(b.location_timestamp)),
            ("uas_id_check", raw(b.uas_id_check)),
            ("reserved", raw(b.reserved)),
        ],
    )
}

/// The model of any one message: the extension where its marker and its
/// rules say so (spec/extension.md §2, §5), else the standard messages.
#[derive(Debug)]
enum Model {
    Standard(Wire),
    Extension(ExtensionWire),
}

impl Model {
    /// A marked body that keeps the rules is the extension; a broken one is
    /// an ordinary Self-ID in the Self-ID carriage, and refused in the
    /// native one unless its version is unknown (then it is not marked: a
    /// reserved message).
    fn read(bytes: &[u8; 25]) -> Result<Self, DekuError> {
        if let Ok(extension) = ExtensionWire::read(bytes) {
            match extension.broken_rule() {
                None => return Ok(Model::Extension(extension)),
                Some(ExtensionError::UnknownVersion { .. }) => {}
                Some(_) if extension.message_type == 0xE => {
                    return Err(DekuError::Assertion("a native extension that breaks a rule".into()));
                }
                Some(_) => {}
            }
        }
        Wire::read(bytes).map(Model::Standard)
    }

    fn fields(&self) -> (&'static str, Vec<(&'static str, String)>) {
        match self {
            Model::Standard(w) => w.fields(),
            Model::Extension(e) => e.fields(),
        }
    }
}

/// A decoded message's fields, compared with [`Model::fields`].
fn codec_fields(m: &Message) -> (&'static str, Vec<(&'static str, String)>) {
    match m {
        Message::Extension(e) => extension_fields(e),
        other => fields_of(other),
    }
}

impl Wire {
    fn read(bytes: &[u8; 25]) -> Result<Self, DekuError> {
        let ((rest, bit), wire) = Wire::from_bytes((bytes, 0))?;
        assert!(rest.is_empty() && bit == 0, "the model reads exactly 25 bytes");
        Ok(wire)
    }

    /// The table name and (name, raw value) pairs, as `common::fields_of`.
    fn fields(&self) -> (&'static str, Vec<(&'static str, String)>) {
        let mut out = vec![("message_type", raw(self.message_type)), ("protocol_version", raw(self.protocol_version))];
        let table = match &self.body {
            Body::BasicId { ua_type, id_type, uas_id, reserved } => {
                out.extend([("ua_type", raw(ua_type)), ("id_type", raw(id_type))]);
                out.extend([("uas_id", raw(uas_id)), ("reserved", raw(reserved))]);
                "basic_id"
            }
            Body::Location {
                speed_mult,
                ew_direction,
                height_type,
                reserved_1,
                status,
                direction,
                speed_horizontal,
                speed_vertical,
                latitude,
                longitude,
                altitude_baro,
                altitude_geo,
                height,
                horiz_accuracy,
                vert_accuracy,
                speed_accuracy,
                baro_accuracy,
                timestamp,
                ts_accuracy,
                reserved_23,
                reserved_24,
            } => {
                out.extend([
                    ("speed_mult", raw(speed_mult)),
                    ("ew_direction", raw(ew_direction)),
                    ("height_type", raw(height_type)),
                    ("reserved_1", raw(reserved_1)),
                    ("status", raw(status)),
                    ("direction", raw(direction)),
                    ("speed_horizontal", raw(speed_horizontal)),
                    ("speed_vertical", raw(speed_vertical)),
                    ("latitude", raw(latitude)),
                    ("longitude", raw(longitude)),
                    ("altitude_baro", raw(altitude_baro)),
                    ("altitude_geo", raw(altitude_geo)),
                    ("height", raw(height)),
                    ("horiz_accuracy", raw(horiz_accuracy)),
                    ("vert_accuracy", raw(vert_accuracy)),
                    ("speed_accuracy", raw(speed_accuracy)),
                    ("baro_accuracy", raw(baro_accuracy)),
                    ("timestamp", raw(timestamp)),
                    ("ts_accuracy", raw(ts_accuracy)),
                    ("reserved_23", raw(reserved_23)),
                    ("reserved_24", raw(reserved_24)),
                ]);
                "location"
            }
            Body::Authentication { data_page, auth_type, page } => {
                out.extend([("data_page", raw(data_page)), ("auth_type", raw(auth_type))]);
                match page {
                    AuthPage::First { last_page_index, length, timestamp, auth_data } => {
                        out.extend([("last_page_index", raw(last_page_index)), ("length", raw(length))]);
                        out.extend([("timestamp", raw(timestamp)), ("auth_data", raw(auth_data))]);
                        "authentication_page_0"
                    }
                    AuthPage::Other { auth_data } => {
                        out.push(("auth_data", raw(auth_data)));
                        "authentication_page_n"
                    }
                }
            }
            Body::SelfId { desc_type, desc } => {
                out.extend([("desc_type", raw(desc_type)), ("desc", raw(desc))]);
                "self_id"
            }
            Body::System {
                operator_location_type,
                classification_type,
                reserved_1,
                operator_latitude,
                operator_longitude,
                area_count,
                area_radius,
                area_ceiling,
                area_floor,
                class_eu,
                category_eu,
                operator_altitude_geo,
                timestamp,
                reserved_24,
            } => {
                out.extend([
                    ("operator_location_type", raw(operator_location_type)),
                    ("classification_type", raw(classification_type)),
                    ("reserved_1", raw(reserved_1)),
                    ("operator_latitude", raw(operator_latitude)),
                    ("operator_longitude", raw(operator_longitude)),
                    ("area_count", raw(area_count)),
                    ("area_radius", raw(area_radius)),
                    ("area_ceiling", raw(area_ceiling)),
                    ("area_floor", raw(area_floor)),
                    ("class_eu", raw(class_eu)),
                    ("category_eu", raw(category_eu)),
                    ("operator_altitude_geo", raw(operator_altitude_geo)),
                    ("timestamp", raw(timestamp)),
                    ("reserved_24", raw(reserved_24)),
                ]);
                "system"
            }
            Body::OperatorId { operator_id_type, operator_id, reserved } => {
                out.extend([("operator_id_type", raw(operator_id_type)), ("operator_id", raw(operator_id))]);
                out.push(("reserved", raw(reserved)));
                "operator_id"
            }
            Body::Reserved { payload } => {
                out.push(("payload", raw(payload)));
                "reserved_message"
            }
        };
        (table, out)
    }

    /// The same message built as a ridx typed value from the model's raw
    /// fields with the public constructors (not with the decoder).
    fn to_ridx(&self) -> Message {
        let version = ProtocolVersion::new(self.protocol_version).expect("builders take versions 0–2");
        match self.body.clone() {
            Body::BasicId { ua_type, id_type, uas_id, reserved } => BasicId::default()
                .with_protocol_version(version)
                .with_id_type(IdType::new(id_type).unwrap())
                .with_ua_type(UaType::new(ua_type).unwrap())
                .with_uas_id(UasId(uas_id))
                .with_reserved(reserved)
                .into(),
            Body::Location {
                speed_mult,
                ew_direction,
                height_type,
                reserved_1,
                status,
                direction,
                speed_horizontal,
                speed_vertical,
                latitude,
                longitude,
                altitude_baro,
                altitude_geo,
                height,
                horiz_accuracy,
                vert_accuracy,
                speed_accuracy,
                baro_accuracy,
                timestamp,
                ts_accuracy,
                reserved_23,
                reserved_24,
            } => Location::default()
                .with_protocol_version(version)
                .with_status(Status::new(status).unwrap())
                .with_height_type(HeightType::new(height_type).unwrap())
                .with_direction(Direction::from_raw(direction, ew_direction == 1))
                .with_speed_horizontal(HorizontalSpeed::from_raw(speed_horizontal, speed_mult == 1))
                .with_speed_vertical(VerticalSpeed::from_raw(speed_vertical))
                .with_latitude(Angle::from_raw(latitude))
                .with_longitude(Angle::from_raw(longitude))
                .with_altitude_baro(Altitude::from_raw(altitude_baro))
                .with_altitude_geo(Altitude::from_raw(altitude_geo))
                .with_height(Altitude::from_raw(height))
                .with_horiz_accuracy(HorizontalAccuracy::new(horiz_accuracy).unwrap())
                .with_vert_accuracy(VerticalAccuracy::new(vert_accuracy).unwrap())
                .with_baro_accuracy(VerticalAccuracy::new(baro_accuracy).unwrap())
                .with_speed_accuracy(SpeedAccuracy::new(speed_accuracy).unwrap())
                .with_timestamp(TenthsAfterHour::from_raw(timestamp))
                .with_ts_accuracy(TimestampAccuracy::new(ts_accuracy).unwrap())
                .with_reserved(LocationReserved::new(reserved_1 == 1, reserved_23, reserved_24).unwrap())
                .into(),
            Body::Authentication { data_page, auth_type, page } => {
                let page = match page {
                    AuthPage::First { last_page_index, length, timestamp, auth_data } => {
                        ridx::AuthPage::first(last_page_index, length, Since2019(timestamp), auth_data).unwrap()
                    }
                    AuthPage::Other { auth_data } => ridx::AuthPage::other(data_page, auth_data).unwrap(),
                };
                Authentication::new(AuthType::new(auth_type).unwrap(), page).with_protocol_version(version).into()
            }
            Body::SelfId { desc_type, desc } => SelfId::default()
                .with_protocol_version(version)
                .with_desc_type(DescType::new(desc_type).unwrap())
                .with_desc(desc)
                .into(),
            Body::System {
                operator_location_type,
                classification_type,
                reserved_1,
                operator_latitude,
                operator_longitude,
                area_count,
                area_radius,
                area_ceiling,
                area_floor,
                class_eu,
                category_eu,
                operator_altitude_geo,
                timestamp,
                reserved_24,
            } => System::default()
                .with_protocol_version(version)
                .with_operator_location_type(OperatorLocationType::new(operator_location_type).unwrap())
                .with_classification_type(ClassificationType::new(classification_type).unwrap())
                .with_operator_latitude(Angle::from_raw(operator_latitude))
                .with_operator_longitude(Angle::from_raw(operator_longitude))
                .with_area_count(area_count)
                .with_area_radius(AreaRadius::from_raw(area_radius))
                .with_area_ceiling(Altitude::from_raw(area_ceiling))
                .with_area_floor(Altitude::from_raw(area_floor))
                .with_category_eu(CategoryEu::new(category_eu).unwrap())
                .with_class_eu(ClassEu::new(class_eu).unwrap())
                .with_operator_altitude_geo(Altitude::from_raw(operator_altitude_geo))
                .with_timestamp(Since2019(timestamp))
                .with_reserved(ridx::SystemReserved::new(reserved_1, reserved_24).unwrap())
                .into(),
            Body::OperatorId { operator_id_type, operator_id, reserved } => OperatorId::default()
                .with_protocol_version(version)
                .with_operator_id_type(OperatorIdType::new(operator_id_type).unwrap())
                .with_operator_id(operator_id)
                .with_reserved(reserved)
                .into(),
            Body::Reserved { payload } => ReservedMessage::new(self.message_type, version, payload).unwrap().into(),
        }
    }
}

/// The random inputs, the properties that hold the codec to the model, and the known-bytes tests.
#[path = "oracle/checks.rs"]
mod checks;
