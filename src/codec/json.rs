// Why one file of ~830 lines: the JSON view of every message side by side, one struct per message
// over shared helpers and one tagged enum, so a reader compares the shapes; the unit tests are short.
//! JSON views of the messages (feature `serde`).
//!
//! Field names are the reference C struct names in snake_case; every object
//! carries `message_type` (`"basic_id"`, …, an integer for reserved types)
//! and `protocol_version`. Enum values are the reference constant names
//! (`"helicopter_or_multirotor"`), an unassigned code is its integer; unknown
//! sentinels are `null`. Text fields hold the bytes before the first NUL, each
//! byte as the code point of the same value; binary UAS IDs, authentication
//! data and reserved payloads are lowercase hex.
//!
//! A view is built from a message with `From`, and turned back into a
//! message with `TryFrom`, which checks every value as the physical
//! constructors do and names the field at fault.

use alloc::string::String;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

use crate::extension::{Carriage, Extension, ExtensionBody, ExtensionError};
use crate::pack::{PackEntry, PackNotice};
use crate::{
    Altitude, Angle, AreaRadius, AuthPage, AuthType, Authentication, BasicId, CategoryEu, ClassEu, ClassificationType,
    DecodeError, DescType, Direction, EncodeError, HeightType, HorizontalAccuracy, HorizontalSpeed, IdType, Location,
    Message, MessagePack, OperatorId, OperatorIdType, OperatorLocationType, PackError, ProtocolVersion,
    ReservedMessage, SelfId, Since2019, SpeedAccuracy, Status, System, TenthsAfterHour, TimestampAccuracy, UaType,
    UasId, VerticalAccuracy, VerticalSpeed,
};

/// An enum value in JSON: the constant's name, or the integer code.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Code {
    /// A name such as `"aeroplane"`.
    Name(String),
    /// An integer code.
    Number(i64),
}

macro_rules! code_conversions {
    ($($t:ty),*) => {$(
        impl From<$t> for Code {
            fn from(v: $t) -> Self {
                match v.name() {
                    Some(name) => Code::Name(name.into()),
                    None => Code::Number(v.code() as i64),
                }
            }
        }
        impl TryFrom<&Code> for $t {
            type Error = EncodeError;
            fn try_from(c: &Code) -> Result<Self, EncodeError> {
                match c {
                    Code::Number(n) => <$t>::try_from_i64(*n),
                    Code::Name(name) => <$t>::from_name(name).ok_or(EncodeError::Invalid {
                        field: <$t>::FIELD,
                        reason: "not a name of this enumeration (see spec/enums.json)",
                    }),
                }
            }
        }
    )*};
}
code_conversions!(
    UaType,
    IdType,
    Status,
    HeightType,
    HorizontalAccuracy,
    VerticalAccuracy,
    SpeedAccuracy,
    TimestampAccuracy,
    AuthType,
    DescType,
    OperatorIdType,
    OperatorLocationType,
    ClassificationType,
    CategoryEu,
    ClassEu
);

/// Bytes as a string of code points U+0000–U+00FF.
pub fn latin1(bytes: &[u8]) -> String {
    bytes.iter().map(|&b| b as char).collect()
}

/// The inverse of [`latin1`]; refuses code points above U+00FF.
pub fn from_latin1(field: &'static str, text: &str) -> Result<Vec<u8>, EncodeError> {
    text.chars()
        .map(|c| u8::try_from(c as u32).map_err(|_| EncodeError::Invalid { field, reason: "code point above U+00FF" }))
        .collect()
}

/// Lowercase hex.
pub fn hex(bytes: &[u8]) -> String {
    const DIGITS: &[u8; 16] = b"0123456789abcdef";
    let mut out = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        out.push(DIGITS[(b >> 4) as usize] as char);
        out.push(DIGITS[(b & 15) as usize] as char);
    }
    out
}

/// Parses hex (either case) into exactly `N` bytes.
pub fn from_hex<const N: usize>(field: &'static str, text: &str) -> Result<[u8; N], EncodeError> {
    let bytes = parse_hex(text).ok_or(EncodeError::Invalid { field, reason: "not hexadecimal" })?;
    bytes.try_into().map_err(|v: Vec<u8>| EncodeError::TooLong { field, length: v.len(), max: N })
}

/// Parses hex of any even length (whitespace is not allowed).
pub fn parse_hex(text: &str) -> Option<Vec<u8>> {
    let digits = text.as_bytes();
    if !digits.len().is_multiple_of(2) {
        return None;
    }
    digits
        .chunks_exact(2)
        .map(|pair| {
            let digit = |c: u8| (c as char).to_digit(16);
            Some((digit(pair[0])? * 16 + digit(pair[1])?) as u8)
        })
        .collect()
}

fn version(v: Option<i64>) -> Result<ProtocolVersion, EncodeError> {
    v.map_or(Ok(ProtocolVersion::default()), ProtocolVersion::try_from_i64)
}

fn int_in<T: TryFrom<i64>>(field: &'static str, value: i64, max: i64) -> Result<T, EncodeError> {
    T::try_from(value).ok().filter(|_| (0..=max).contains(&value)).ok_or(EncodeError::OutOfRange {
        field,
        value: value as f64,
        min: 0.0,
        max: max as f64,
        unknown: None,
    })
}

fn tag() -> &'static str {
    ""
}

/// JSON of a Basic ID message.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BasicIdJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub ua_type: Code,
    pub id_type: Code,
    /// Text for ID types 1 and 2, hex of the 20 bytes otherwise.
    pub uas_id: String,
}

impl From<&BasicId> for BasicIdJson {
    fn from(m: &BasicId) -> Self {
        Self {
            message_type: "basic_id",
            protocol_version: Some(m.protocol_version().code() as i64),
            ua_type: m.ua_type().into(),
            id_type: m.id_type().into(),
            uas_id: if m.id_type().is_text() { latin1(m.uas_id_text()) } else { hex(&m.uas_id().0) },
        }
    }
}

impl TryFrom<&BasicIdJson> for BasicId {
    type Error = EncodeError;
    fn try_from(j: &BasicIdJson) -> Result<Self, EncodeError> {
        let id_type = IdType::try_from(&j.id_type)?;
        let uas_id = if id_type.is_text() {
            UasId::from_text(&from_latin1("uas_id", &j.uas_id)?)?
        } else {
            UasId(from_hex("uas_id", &j.uas_id)?)
        };
        Ok(BasicId::default()
            .with_protocol_version(version(j.protocol_version)?)
            .with_id_type(id_type)
            .with_ua_type(UaType::try_from(&j.ua_type)?)
            .with_uas_id(uas_id)
            .with_reserved([0; 3]))
    }
}

/// JSON of a Location message. Unknown values are `null`.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LocationJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub status: Code,
    pub direction: Option<f32>,
    pub speed_horizontal: Option<f32>,
    pub speed_vertical: Option<f32>,
    pub latitude: f64,
    pub longitude: f64,
    pub altitude_baro: Option<f32>,
    pub altitude_geo: Option<f32>,
    pub height_type: Code,
    pub height: Option<f32>,
    pub horiz_accuracy: Code,
    pub vert_accuracy: Code,
    pub baro_accuracy: Code,
    pub speed_accuracy: Code,
    pub ts_accuracy: Code,
    pub timestamp: Option<f32>,
}

impl From<&Location> for LocationJson {
    fn from(m: &Location) -> Self {
        Self {
            message_type: "location",
            protocol_version: Some(m.protocol_version().code() as i64),
            status: m.status().into(),
            direction: m.direction().degrees(),
            // The decoded speed, as the reference computes it. 63.75 m/s has
            // two wire forms, multiplier 0 / raw 255 and multiplier 1 / raw 0
            // (what the encoder writes for 63.75 < v < 64.125); both are 63.75
            // here, which builds the first (spec/README.md §3).
            speed_horizontal: m.speed_horizontal().metres_per_second(),
            speed_vertical: m.speed_vertical().metres_per_second(),
            latitude: m.latitude().degrees(),
            longitude: m.longitude().degrees(),
            altitude_baro: m.altitude_baro().metres(),
            altitude_geo: m.altitude_geo().metres(),
            height_type: m.height_type().into(),
            height: m.height().metres(),
            horiz_accuracy: m.horiz_accuracy().into(),
            vert_accuracy: m.vert_accuracy().into(),
            baro_accuracy: m.baro_accuracy().into(),
            speed_accuracy: m.speed_accuracy().into(),
            ts_accuracy: m.ts_accuracy().into(),
            timestamp: m.timestamp().seconds(),
        }
    }
}

fn altitude(field: &'static str, v: Option<f32>) -> Result<Altitude, EncodeError> {
    v.map_or(Ok(Altitude::UNKNOWN), |m| Altitude::from_metres(field, m))
}

impl TryFrom<&LocationJson> for Location {
    type Error = EncodeError;
    fn try_from(j: &LocationJson) -> Result<Self, EncodeError> {
        Ok(Location::default()
            .with_protocol_version(version(j.protocol_version)?)
            .with_status((&j.status).try_into()?)
            .with_height_type((&j.height_type).try_into()?)
            .with_direction(j.direction.map_or(Ok(Direction::UNKNOWN), Direction::from_degrees)?)
            .with_speed_horizontal(
                j.speed_horizontal.map_or(Ok(HorizontalSpeed::UNKNOWN), HorizontalSpeed::from_metres_per_second)?,
            )
            .with_speed_vertical(
                j.speed_vertical.map_or(Ok(VerticalSpeed::UNKNOWN), VerticalSpeed::from_metres_per_second)?,
            )
            .with_latitude(Angle::latitude("latitude", j.latitude)?)
            .with_longitude(Angle::longitude("longitude", j.longitude)?)
            .with_altitude_baro(altitude("altitude_baro", j.altitude_baro)?)
            .with_altitude_geo(altitude("altitude_geo", j.altitude_geo)?)
            .with_height(altitude("height", j.height)?)
            .with_horiz_accuracy((&j.horiz_accuracy).try_into()?)
            .with_vert_accuracy((&j.vert_accuracy).try_into()?)
            .with_baro_accuracy(VerticalAccuracy::try_from(&j.baro_accuracy).map_err(|e| rename(e, "baro_accuracy"))?)
            .with_speed_accuracy((&j.speed_accuracy).try_into()?)
            .with_timestamp(j.timestamp.map_or(Ok(TenthsAfterHour::UNKNOWN), TenthsAfterHour::from_seconds)?)
            .with_ts_accuracy((&j.ts_accuracy).try_into()?)
            .with_reserved(Default::default()))
    }
}

fn rename(e: EncodeError, to: &'static str) -> EncodeError {
    match e {
        EncodeError::OutOfRange { value, min, max, unknown, .. } => {
            EncodeError::OutOfRange { field: to, value, min, max, unknown }
        }
        EncodeError::Invalid { reason, .. } => EncodeError::Invalid { field: to, reason },
        other => other,
    }
}

/// JSON of an Authentication page. `last_page_index`, `length` and
/// `timestamp` appear on page 0 only; `auth_data` is hex (17 bytes on page 0,
/// 23 on the others).
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AuthenticationJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub auth_type: Code,
    pub data_page: i64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub last_page_index: Option<i64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<i64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timestamp: Option<i64>,
    pub auth_data: String,
}

impl From<&Authentication> for AuthenticationJson {
    fn from(m: &Authentication) -> Self {
        let header = m.page().header();
        let (last_page_index, length, timestamp) = (
            header.map(|h| h.last_page_index as i64),
            header.map(|h| h.length as i64),
            header.map(|h| h.timestamp.0 as i64),
        );
        Self {
            message_type: "authentication",
            protocol_version: Some(m.protocol_version().code() as i64),
            auth_type: m.auth_type().into(),
            data_page: m.page().number() as i64,
            last_page_index,
            length,
            timestamp,
            auth_data: hex(m.page().data()),
        }
    }
}

impl TryFrom<&AuthenticationJson> for Authentication {
    type Error = EncodeError;
    fn try_from(j: &AuthenticationJson) -> Result<Self, EncodeError> {
        let page_number: u8 = int_in("data_page", j.data_page, 15)?;
        let page = if page_number == 0 {
            let missing = |field| EncodeError::Invalid { field, reason: "required on page 0" };
            AuthPage::first(
                int_in("last_page_index", j.last_page_index.ok_or(missing("last_page_index"))?, 255)?,
                int_in("length", j.length.ok_or(missing("length"))?, 255)?,
                Since2019(int_in("timestamp", j.timestamp.ok_or(missing("timestamp"))?, u32::MAX as i64)?),
                from_hex("auth_data", &j.auth_data)?,
            )?
        } else {
            AuthPage::other(page_number, from_hex("auth_data", &j.auth_data)?)?
        };
        Ok(Authentication::new((&j.auth_type).try_into()?, page).with_protocol_version(version(j.protocol_version)?))
    }
}

/// JSON of a Self-ID message.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SelfIdJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub desc_type: Code,
    pub desc: String,
    /// Only for a Self-ID bearing the uNMAC extension's marker (description
    /// type 201, `"uN"`) whose body breaks a rule: why it is an ordinary
    /// Self-ID and not the extension ([`SelfId::extension`]). A note, not an
    /// error; ignored when building.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extension_error: Option<ExtensionErrorJson>,
}

/// Why a body marked as the uNMAC extension is not one (spec/extension.md
/// §5): the field, its value on the wire and the rule's text.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExtensionErrorJson {
    pub field: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<u32>,
    pub message: String,
}

impl From<&ExtensionError> for ExtensionErrorJson {
    fn from(e: &ExtensionError) -> Self {
        let value = match *e {
            ExtensionError::UnknownVersion { version } => Some(u32::from(version)),
            ExtensionError::ReservedCandidate | ExtensionError::ReservedInterval => Some(0),
            ExtensionError::Inconsistent { airframe_kind, .. } => Some(airframe_kind as u32),
            ExtensionError::RawOutOfRange { raw, .. } => Some(u32::from(raw)),
            _ => None,
        };
        Self { field: e.field().into(), value, message: alloc::format!("{e}") }
    }
}

impl From<&SelfId> for SelfIdJson {
    fn from(m: &SelfId) -> Self {
        Self {
            message_type: "self_id",
            protocol_version: Some(m.protocol_version().code() as i64),
            desc_type: m.desc_type().into(),
            desc: latin1(m.text()),
            extension_error: m.extension().and_then(Result::err).as_ref().map(ExtensionErrorJson::from),
        }
    }
}

impl TryFrom<&SelfIdJson> for SelfId {
    type Error = EncodeError;
    fn try_from(j: &SelfIdJson) -> Result<Self, EncodeError> {
        let mut m = SelfId::from_text((&j.desc_type).try_into()?, &from_latin1("desc", &j.desc)?)?;
        m.set_protocol_version(version(j.protocol_version)?);
        Ok(m)
    }
}

/// JSON of a System message.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SystemJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub operator_location_type: Code,
    pub classification_type: Code,
    pub operator_latitude: f64,
    pub operator_longitude: f64,
    pub area_count: i64,
    /// Metres (multiples of 10).
    pub area_radius: i64,
    pub area_ceiling: Option<f32>,
    pub area_floor: Option<f32>,
    pub category_eu: Code,
    pub class_eu: Code,
    pub operator_altitude_geo: Option<f32>,
    /// Seconds since 2019-01-01 00:00:00 UTC.
    pub timestamp: i64,
}

impl From<&System> for SystemJson {
    fn from(m: &System) -> Self {
        Self {
            message_type: "system",
            protocol_version: Some(m.protocol_version().code() as i64),
            operator_location_type: m.operator_location_type().into(),
            classification_type: m.classification_type().into(),
            operator_latitude: m.operator_latitude().degrees(),
            operator_longitude: m.operator_longitude().degrees(),
            area_count: m.area_count() as i64,
            area_radius: m.area_radius().metres() as i64,
            area_ceiling: m.area_ceiling().metres(),
            area_floor: m.area_floor().metres(),
            category_eu: m.category_eu().into(),
            class_eu: m.class_eu().into(),
            operator_altitude_geo: m.operator_altitude_geo().metres(),
            timestamp: m.timestamp().0 as i64,
        }
    }
}

impl TryFrom<&SystemJson> for System {
    type Error = EncodeError;
    fn try_from(j: &SystemJson) -> Result<Self, EncodeError> {
        Ok(System::default()
            .with_protocol_version(version(j.protocol_version)?)
            .with_operator_location_type((&j.operator_location_type).try_into()?)
            .with_classification_type((&j.classification_type).try_into()?)
            .with_operator_latitude(Angle::latitude("operator_latitude", j.operator_latitude)?)
            .with_operator_longitude(Angle::longitude("operator_longitude", j.operator_longitude)?)
            .with_area_count(int_in("area_count", j.area_count, u16::MAX as i64)?)
            .with_area_radius(AreaRadius::from_metres(int_in("area_radius", j.area_radius, u32::MAX as i64)?)?)
            .with_area_ceiling(altitude("area_ceiling", j.area_ceiling)?)
            .with_area_floor(altitude("area_floor", j.area_floor)?)
            .with_category_eu((&j.category_eu).try_into()?)
            .with_class_eu((&j.class_eu).try_into()?)
            .with_operator_altitude_geo(altitude("operator_altitude_geo", j.operator_altitude_geo)?)
            .with_timestamp(Since2019(int_in("timestamp", j.timestamp, u32::MAX as i64)?)))
    }
}

/// JSON of an Operator ID message.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OperatorIdJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub operator_id_type: Code,
    pub operator_id: String,
}

impl From<&OperatorId> for OperatorIdJson {
    fn from(m: &OperatorId) -> Self {
        Self {
            message_type: "operator_id",
            protocol_version: Some(m.protocol_version().code() as i64),
            operator_id_type: m.operator_id_type().into(),
            operator_id: latin1(m.text()),
        }
    }
}

impl TryFrom<&OperatorIdJson> for OperatorId {
    type Error = EncodeError;
    fn try_from(j: &OperatorIdJson) -> Result<Self, EncodeError> {
        let mut m =
            OperatorId::from_text((&j.operator_id_type).try_into()?, &from_latin1("operator_id", &j.operator_id)?)?;
        m.set_protocol_version(version(j.protocol_version)?);
        Ok(m)
    }
}

/// JSON of a message of a reserved type: its type as an integer and bytes 1–24 in hex.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReservedJson {
    pub message_type: u8,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub payload: String,
}

impl From<&ReservedMessage> for ReservedJson {
    fn from(m: &ReservedMessage) -> Self {
        Self {
            message_type: m.message_type(),
            protocol_version: Some(m.protocol_version().code() as i64),
            payload: hex(m.payload()),
        }
    }
}

impl TryFrom<&ReservedJson> for ReservedMessage {
    type Error = EncodeError;
    fn try_from(j: &ReservedJson) -> Result<Self, EncodeError> {
        let protocol_version = match j.protocol_version {
            None => ProtocolVersion::default(),
            Some(v) => ProtocolVersion::from_wire(int_in::<u8>("protocol_version", v, 15)?),
        };
        ReservedMessage::new(j.message_type, protocol_version, from_hex("payload", &j.payload)?)
    }
}

/// JSON of a uNMAC extension message: `carriage` (`"self_id"` or
/// `"native"`) and the body's fields in physical units (`spec/extension.md`).
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExtensionJson {
    #[serde(skip_deserializing, default = "tag")]
    pub message_type: &'static str,
    #[serde(default)]
    pub protocol_version: Option<i64>,
    pub carriage: Carriage,
    #[serde(flatten)]
    pub body: ExtensionBody,
}

impl From<&Extension> for ExtensionJson {
    fn from(m: &Extension) -> Self {
        Self {
            message_type: "unmac_extension",
            protocol_version: Some(m.protocol_version().code() as i64),
            carriage: m.carriage(),
            body: m.body(),
        }
    }
}

impl TryFrom<&ExtensionJson> for Extension {
    type Error = EncodeError;
    fn try_from(j: &ExtensionJson) -> Result<Self, EncodeError> {
        Ok(Extension::new(j.carriage, j.body).with_protocol_version(version(j.protocol_version)?))
    }
}

/// The JSON of any single message.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MessageJson {
    BasicId(BasicIdJson),
    Location(LocationJson),
    Authentication(AuthenticationJson),
    SelfId(SelfIdJson),
    System(SystemJson),
    OperatorId(OperatorIdJson),
    Reserved(ReservedJson),
    Extension(ExtensionJson),
}

impl From<&Message> for MessageJson {
    fn from(m: &Message) -> Self {
        match m {
            Message::BasicId(m) => Self::BasicId(m.into()),
            Message::Location(m) => Self::Location(m.into()),
            Message::Authentication(m) => Self::Authentication(m.into()),
            Message::SelfId(m) => Self::SelfId(m.into()),
            Message::System(m) => Self::System(m.into()),
            Message::OperatorId(m) => Self::OperatorId(m.into()),
            Message::Reserved(m) => Self::Reserved(m.into()),
            Message::Extension(m) => Self::Extension(m.into()),
        }
    }
}

impl TryFrom<&MessageJson> for Message {
    type Error = EncodeError;
    fn try_from(j: &MessageJson) -> Result<Self, EncodeError> {
        Ok(match j {
            MessageJson::BasicId(j) => Message::BasicId(j.try_into()?),
            MessageJson::Location(j) => Message::Location(j.try_into()?),
            MessageJson::Authentication(j) => Message::Authentication(j.try_into()?),
            MessageJson::SelfId(j) => Message::SelfId(j.try_into()?),
            MessageJson::System(j) => Message::System(j.try_into()?),
            MessageJson::OperatorId(j) => Message::OperatorId(j.try_into()?),
            MessageJson::Reserved(j) => Message::Reserved(j.try_into()?),
            MessageJson::Extension(j) => Message::Extension(j.try_into()?),
        })
    }
}

/// One slot of a pack in JSON: a message, or the error and bytes of one that
/// did not decode.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum PackEntryJson {
    Message(MessageJson),
    Undecodable { error: ErrorJson, hex: String },
}

/// JSON of a message pack. `truncated` and `trailing_bytes` appear only
/// when the input said something besides its messages ([`MessagePack::notice`]).
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MessagePackJson {
    pub message_type: &'static str,
    pub protocol_version: i64,
    pub messages: Vec<PackEntryJson>,
    /// The header declared more messages than the input held; `messages`
    /// are the ones it held.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub truncated: Option<TruncatedJson>,
    /// Bytes after the declared messages, not part of the pack.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trailing_bytes: Option<usize>,
}

/// [`PackNotice::Truncated`] in JSON.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TruncatedJson {
    pub declared: u8,
    pub held: u8,
    pub partial_bytes: u8,
}

impl From<&MessagePack> for MessagePackJson {
    fn from(p: &MessagePack) -> Self {
        let (truncated, trailing_bytes) = match p.notice() {
            None => (None, None),
            Some(PackNotice::Truncated { declared, held, partial_bytes }) => {
                (Some(TruncatedJson { declared, held, partial_bytes }), None)
            }
            Some(PackNotice::Trailing { bytes }) => (None, Some(bytes)),
        };
        Self {
            message_type: "message_pack",
            protocol_version: p.protocol_version.code() as i64,
            truncated,
            trailing_bytes,
            messages: p
                .entries()
                .map(|e| match e {
                    PackEntry::Message(m) => PackEntryJson::Message((&m).into()),
                    PackEntry::Undecodable { bytes, .. } => match e.error() {
                        Some(error) => PackEntryJson::Undecodable { error: ErrorJson::from(&error), hex: hex(&bytes) },
                        // Only a hand-built entry holds 25 bytes that decode: show what they hold.
                        None => match Message::decode(&bytes) {
                            Ok(m) => PackEntryJson::Message((&m).into()),
                            Err(error) => {
                                PackEntryJson::Undecodable { error: ErrorJson::from(&error), hex: hex(&bytes) }
                            }
                        },
                    },
                })
                .collect(),
        }
    }
}

/// An error in JSON: its kind, the field, the value and the allowed range
/// where there are ones, and the message. Keys are written in the order
/// declared here, and every number in one form: an integral value as an
/// integer (`25`, `400`), any other as the shortest decimal that round-trips
/// (`400.5`) — a length is never `25.0` in one error and `25` in another.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorJson {
    pub kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "error_number")]
    pub value: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "error_number")]
    pub min: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "error_number")]
    pub max: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "error_number")]
    pub unknown: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub index: Option<u8>,
    pub message: String,
}

/// A number of an error object: integral values (within ±2⁵³, where every
/// integer is exact) as integers, others as they are.
fn error_number<S: serde::Serializer>(value: &Option<f64>, serializer: S) -> Result<S::Ok, S::Error> {
    const EXACT: f64 = 9_007_199_254_740_992.0; // 2^53
    match *value {
        Some(v) if (-EXACT..=EXACT).contains(&v) && v == v as i64 as f64 => serializer.serialize_i64(v as i64),
        Some(v) => serializer.serialize_f64(v),
        None => serializer.serialize_none(),
    }
}

impl ErrorJson {
    /// An error of `kind` with only a message.
    pub fn other(kind: &'static str, message: String) -> Self {
        Self { kind, field: None, value: None, min: None, max: None, unknown: None, index: None, message }
    }
}

fn pack_reason(reason: &PackError) -> (&'static str, Option<f64>, Option<f64>) {
    match *reason {
        PackError::MessageSize { size } => ("single_message_size", Some(size as f64), Some(25.0)),
        PackError::MessageCount { count } => ("msg_pack_size", Some(count as f64), Some(9.0)),
        PackError::Truncated { needed, actual } => ("length", Some(actual as f64), Some(needed as f64)),
        PackError::Nested => ("message_type", Some(15.0), Some(5.0)),
        PackError::ReservedType { message_type } => ("message_type", Some(message_type as f64), Some(5.0)),
        PackError::TooMany { max, .. } => ("message_type", None, Some(max as f64)),
    }
}

impl From<&DecodeError> for ErrorJson {
    fn from(e: &DecodeError) -> Self {
        let mut j = Self::other("decode", alloc::format!("{e}"));
        match *e {
            DecodeError::Length { expected, actual } => {
                (j.field, j.value, j.min, j.max) =
                    (Some("length"), Some(actual as f64), Some(expected as f64), Some(expected as f64))
            }
            DecodeError::WrongType { expected, actual } => {
                (j.field, j.value, j.max) = (Some("message_type"), Some(actual as f64), Some(expected as f64))
            }
            DecodeError::UnknownType { message_type } => {
                (j.field, j.value) = (Some("message_type"), Some(message_type as f64))
            }
            DecodeError::OutOfRange { field, value, max } => {
                (j.field, j.value, j.min, j.max) = (Some(field), Some(value as f64), Some(0.0), Some(max as f64))
            }
            DecodeError::BadPack { index, reason } => {
                let (field, value, max) = pack_reason(&reason);
                (j.field, j.value, j.max, j.index) = (Some(field), value, max, index)
            }
            DecodeError::BadExtension { field, value, .. } => (j.field, j.value) = (Some(field), Some(value as f64)),
        }
        j
    }
}

impl From<&EncodeError> for ErrorJson {
    fn from(e: &EncodeError) -> Self {
        let mut j = Self::other("encode", alloc::format!("{e}"));
        j.field = e.field();
        match *e {
            EncodeError::OutOfRange { value, min, max, unknown, .. } => {
                (j.value, j.min, j.max, j.unknown) = (Some(value), Some(min), Some(max), unknown)
            }
            EncodeError::TooLong { length, max, .. } => (j.value, j.max) = (Some(length as f64), Some(max as f64)),
            EncodeError::BadPack { index, reason } => {
                let (field, value, max) = pack_reason(&reason);
                (j.field, j.value, j.max, j.index) = (Some(field), value, max, index)
            }
            _ => {}
        }
        j
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PackMode;

    /// A pack cut short is shown with the messages it held and a
    /// `truncated` note; bytes after a pack are counted, not shown.
    #[test]
    fn pack_notices_are_in_the_json() {
        let location: Message = Location::default().into();
        let full = MessagePack::new(&[location, SelfId::EMPTY.into()]).unwrap().encode();
        let cut = MessagePack::decode(&full.as_bytes()[..3 + 25 + 7], PackMode::Lenient).unwrap();
        let json = serde_json::to_value(MessagePackJson::from(&cut)).unwrap();
        assert_eq!(json["messages"].as_array().unwrap().len(), 1);
        assert_eq!(json["truncated"], serde_json::json!({"declared": 2, "held": 1, "partial_bytes": 7}));
        assert!(json.get("trailing_bytes").is_none());
        let padded = MessagePack::decode(full.padded(), PackMode::Lenient).unwrap();
        let json = serde_json::to_value(MessagePackJson::from(&padded)).unwrap();
        assert_eq!(json["trailing_bytes"], crate::pack::MAX_SIZE - full.as_bytes().len());
        assert!(json.get("truncated").is_none());
        let whole = MessagePack::decode(full.as_bytes(), PackMode::Lenient).unwrap();
        let json = serde_json::to_value(MessagePackJson::from(&whole)).unwrap();
        assert!(json.get("truncated").is_none() && json.get("trailing_bytes").is_none());
    }

    /// A Self-ID marked as the extension with a broken body is shown as the
    /// Self-ID it is, with the broken extension as a note beside it.
    #[test]
    fn a_broken_extension_is_a_note_beside_the_self_id() {
        let mut bytes = Extension::new(Carriage::SelfId, ExtensionBody::new(crate::extension::Candidate::One)).encode();
        bytes[11..13].fill(0); // interval code 0: reserved
        let message = Message::decode(&bytes).unwrap();
        let json = serde_json::to_value(MessageJson::from(&message)).unwrap();
        assert_eq!(json["message_type"], "self_id");
        assert_eq!(
            json["extension_error"],
            serde_json::json!({"field": "interval", "value": 0, "message": alloc::format!("{}", ExtensionError::ReservedInterval)})
        );
        // Plain text has no note, and the note is ignored when building.
        let plain = serde_json::to_value(MessageJson::from(&Message::from(SelfId::EMPTY))).unwrap();
        assert!(plain.get("extension_error").is_none());
        let view: SelfIdJson = serde_json::from_value(json).unwrap();
        assert_eq!(SelfId::try_from(&view).unwrap().desc_type(), DescType::try_from_i64(201).unwrap());
    }
}
