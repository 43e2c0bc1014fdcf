//! DJI DroneID: the flight-telemetry and user-entered records DJI aircraft
//! broadcast, as the security research that documented them published them.
//! Decoding only; what is not understood is reported as bytes, never read.
//!
//! # Sources
//!
//! - Kismet's `dot11_ie_221_dji_droneid` parser (layout by Freek van Tienen
//!   and Jan Dumon), for the Wi-Fi beacon vendor IE of older aircraft
//!   (OUI 26:37:12) and record version 1.
//! - Department 13, "Anatomy of DJI's Drone Identification Implementation"
//!   (2017), which both cite for the coordinate scale.
//! - The public receiver of "Drone Security and the Mysterious Case of DJI's
//!   DroneID" (NDSS 2023, RUB-SysSec/DroneSecurity, `droneid_packet.py`) for
//!   the 91-byte payloads demodulated from OcuSync and record version 2.
//!
//! # Wi-Fi vendor IE body (after the OUI)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | vendor type (0x58 in published frames) |
//! | 1 | 2 | not documented (0x62 0x13 in published frames): reported as bytes |
//! | 3 | 1 | subcommand: 0x10 flight telemetry, 0x11 user-entered information |
//! | 4 | … | the record |
//!
//! # Flight telemetry record (little-endian)
//!
//! | offset | bytes | field | version 1 | version 2 |
//! |---|---|---|---|---|
//! | 0 | 1 | version | 1 | 2 |
//! | 1 | 2 | sequence number | ✓ | ✓ |
//! | 3 | 2 | state flags | ✓ | ✓ |
//! | 5 | 16 | serial number, ASCII, zero-padded | ✓ | ✓ |
//! | 21 | 4 | longitude, raw / 174533 = degrees (radians × 10⁷) | ✓ | ✓ |
//! | 25 | 4 | latitude, as longitude | ✓ | ✓ |
//! | 29 | 2 | altitude (signed) | ✓ | ✓ |
//! | 31 | 2 | height (signed) | ✓ | ✓ |
//! | 33 | 6 | velocity north, east, up (signed, unit not published: raw) | ✓ | ✓ |
//! | 39 | 6 / 2 | v1: pitch, roll, yaw (centidegrees); v2: one angle (raw) | ✓ | ✓ |
//! | v2 41 | 8 | v2: GPS time, ms since the Unix epoch | — | ✓ |
//! | v2 49 | 8 | v2: pilot (app) latitude, longitude | — | ✓ |
//! | 45 / 57 | 8 | home longitude, latitude | ✓ | ✓ |
//! | 53 / 65 | 1 | product type | ✓ | ✓ |
//! | 54 / 66 | 1 | UUID length | ✓ | ✓ |
//! | 55 / 67 | n / 20 | UUID: v1 as long as its length, v2 a 20-byte field | ✓ | ✓ |
//!
//! Altitude and height: Kismet shows the Wi-Fi record's values as metres;
//! the NDSS receiver divides the OcuSync values by 3.281 (feet). The raw
//! values are given, and [`FlightTelemetry::altitude_m`] follows each
//! source for its carrier. State flags, bit by bit as Kismet reads them:
//! 0 serial valid, 1 privacy disabled, 2 home point set, 3 UUID set,
//! 4 motors on, 5 in air, 6 GPS valid, 7 altitude valid, 8 height valid,
//! 9 horizontal velocity valid, 10 vertical velocity valid, 11 pitch/roll
//! valid; the others are not documented.
//!
//! # User-entered record (subcommand 0x11, Kismet)
//!
//! serial number (16), drone ID length (1), drone ID (10), purpose length
//! (1), purpose (the rest). DJI aircraft have been seen to send lengths
//! beyond the fields; the text is cut to what is there and the length byte
//! is reported as sent.
//!
//! # OcuSync payload (91 bytes)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | packet length |
//! | 1 | 1 | not documented (raw) |
//! | 2 | 87 | a version-2 flight telemetry record |
//! | 89 | 2 | CRC-16, little-endian: reflected polynomial 0x1021, initial 0x3692, over bytes 0..89 |
//!
//! A bad CRC is reported ([`OcuSyncPayload::crc_ok`]); [`OcuSyncPayload::decode_checked`]
//! refuses it.

/// Subcommand of a flight telemetry record.
pub const SUBCOMMAND_FLIGHT_TELEMETRY: u8 = 0x10;
/// Subcommand of a user-entered record.
pub const SUBCOMMAND_USER_ENTERED: u8 = 0x11;
/// The coordinate scale the sources publish: raw / 174533 = degrees.
pub const COORDINATE_SCALE: f64 = 174_533.0;
/// Size of an OcuSync DroneID payload.
pub const OCUSYNC_PAYLOAD_SIZE: usize = 91;
/// CRC-16 of the OcuSync payload: initial register.
pub const OCUSYNC_CRC_INIT: u16 = 0x3692;
/// CRC-16 of the OcuSync payload: the polynomial 0x1021, bit-reversed.
const OCUSYNC_CRC_REFLECTED_POLY: u16 = 0x8408;

/// Byte offsets of the flight telemetry record.
mod field {
    pub const VERSION: usize = 0;
    pub const SEQUENCE: usize = 1;
    pub const STATE: usize = 3;
    pub const SERIAL: core::ops::Range<usize> = 5..21;
    pub const LONGITUDE: usize = 21;
    pub const LATITUDE: usize = 25;
    pub const ALTITUDE: usize = 29;
    pub const HEIGHT: usize = 31;
    pub const V_NORTH: usize = 33;
    pub const V_EAST: usize = 35;
    pub const V_UP: usize = 37;
    pub const ANGLES: usize = 39;
    pub const V1_HOME: usize = 45;
    pub const V2_GPS_TIME: usize = 41;
    pub const V2_APP: usize = 49;
    pub const V2_HOME: usize = 57;
    pub const V1_SIZE_BEFORE_UUID: usize = 55;
    pub const V2_SIZE: usize = 87;
    pub const V2_UUID_FIELD: usize = 20;
}

/// What is wrong with DroneID bytes.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum DjiError {
    /// The input ends before a field.
    #[error("DJI DroneID {what}: needs {needed} bytes, {have} given")]
    Truncated {
        /// The structure or field.
        what: &'static str,
        /// Bytes it needs.
        needed: usize,
        /// Bytes given.
        have: usize,
    },
    /// A record version the sources do not describe.
    #[error("DJI DroneID flight telemetry version {version} (1 and 2 are published)")]
    UnknownVersion {
        /// The version byte.
        version: u8,
    },
    /// A subcommand the sources do not describe.
    #[error("DJI DroneID subcommand {subcommand:#04x} (0x10 and 0x11 are published)")]
    UnknownSubcommand {
        /// The subcommand byte.
        subcommand: u8,
    },
    /// An OcuSync payload whose CRC does not match.
    #[error("DJI DroneID OcuSync CRC {received:#06x}, computed {computed:#06x}")]
    BadCrc {
        /// The CRC in the payload.
        received: u16,
        /// The CRC of its bytes.
        computed: u16,
    },
}

/// A coordinate as sent: raw / 174533 = degrees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Coordinate(pub i32);

impl Coordinate {
    /// Degrees, by the published scale.
    pub fn degrees(self) -> f64 {
        f64::from(self.0) / COORDINATE_SCALE
    }
}

/// Where a record came from: the altitude's unit differs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Carrier {
    /// Wi-Fi beacon vendor IE (Kismet: metres).
    WifiBeacon,
    /// OcuSync, demodulated (NDSS receiver: feet).
    OcuSync,
}

/// The version-dependent part of a flight telemetry record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VersionFields {
    /// Version 1: attitude in centidegrees.
    V1 {
        /// Pitch, centidegrees.
        pitch: i16,
        /// Roll, centidegrees.
        roll: i16,
        /// Yaw, centidegrees.
        yaw: i16,
    },
    /// Version 2: one angle, the GPS time and the pilot's position.
    V2 {
        /// An angle (the NDSS receiver's `d_1_angle`; unit not published).
        angle_raw: i16,
        /// GPS time, ms since the Unix epoch.
        gps_time_ms: u64,
        /// Pilot (app) latitude.
        app_latitude: Coordinate,
        /// Pilot (app) longitude.
        app_longitude: Coordinate,
    },
}

/// A flight telemetry record (subcommand 0x10; the OcuSync payload's body).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FlightTelemetry<'a> {
    /// Where it came from.
    pub carrier: Carrier,
    /// 1 or 2.
    pub version: u8,
    /// Sequence number.
    pub sequence: u16,
    /// State flags (module docs).
    pub state: u16,
    /// Serial number field (16 bytes, zero-padded).
    pub serial: [u8; 16],
    /// Longitude.
    pub longitude: Coordinate,
    /// Latitude.
    pub latitude: Coordinate,
    /// Altitude, raw.
    pub altitude_raw: i16,
    /// Height, raw.
    pub height_raw: i16,
    /// Velocity north, east, up, raw.
    pub velocity_raw: [i16; 3],
    /// Version-dependent fields.
    pub version_fields: VersionFields,
    /// Home longitude.
    pub home_longitude: Coordinate,
    /// Home latitude.
    pub home_latitude: Coordinate,
    /// Product type (the sources' table names it: 16 Mavic Pro, 24 Mavic Air, …).
    pub product_type: u8,
    /// The UUID length byte, as sent.
    pub uuid_len: u8,
    /// The UUID bytes: v1 as many as the length byte says; v2 the 20-byte field.
    pub uuid_field: &'a [u8],
    /// Bytes after the record (not documented).
    pub trailing: &'a [u8],
}

/// State flag bits (module docs, Kismet's reading).
pub mod state {
    /// Serial number valid.
    pub const SERIAL_VALID: u16 = 0x0001;
    /// Home point set.
    pub const HOME_SET: u16 = 0x0004;
    /// Motors on.
    pub const MOTOR_ON: u16 = 0x0010;
    /// In the air.
    pub const IN_AIR: u16 = 0x0020;
    /// GPS position valid.
    pub const GPS_VALID: u16 = 0x0040;
    /// Altitude valid.
    pub const ALTITUDE_VALID: u16 = 0x0080;
    /// Height valid.
    pub const HEIGHT_VALID: u16 = 0x0100;
}

fn i16_at(bytes: &[u8], at: usize) -> i16 {
    bytes.get(at..at + 2).and_then(|b| b.try_into().ok()).map_or(0, i16::from_le_bytes)
}

fn i32_at(bytes: &[u8], at: usize) -> i32 {
    bytes.get(at..at + 4).and_then(|b| b.try_into().ok()).map_or(0, i32::from_le_bytes)
}

fn need(bytes: &[u8], needed: usize, what: &'static str) -> Result<(), DjiError> {
    if bytes.len() < needed {
        return Err(DjiError::Truncated { what, needed, have: bytes.len() });
    }
    Ok(())
}

impl<'a> FlightTelemetry<'a> {
    /// Decodes a flight telemetry record (from its version byte).
    pub fn decode(record: &'a [u8], carrier: Carrier) -> Result<Self, DjiError> {
        need(record, 1, "flight telemetry version")?;
        let version = record.get(field::VERSION).copied().unwrap_or(0);
        let (version_fields, home, uuid_at, uuid_len_byte) = match version {
            1 => {
                need(record, field::V1_SIZE_BEFORE_UUID, "flight telemetry record, version 1")?;
                let fields = VersionFields::V1 {
                    pitch: i16_at(record, field::ANGLES),
                    roll: i16_at(record, field::ANGLES + 2),
                    yaw: i16_at(record, field::ANGLES + 4),
                };
                (fields, field::V1_HOME, field::V1_SIZE_BEFORE_UUID, field::V1_SIZE_BEFORE_UUID - 1)
            }
            2 => {
                need(record, field::V2_SIZE, "flight telemetry record, version 2")?;
                let gps = record.get(field::V2_GPS_TIME..field::V2_GPS_TIME + 8).and_then(|b| b.try_into().ok());
                let fields = VersionFields::V2 {
                    angle_raw: i16_at(record, field::ANGLES),
                    gps_time_ms: gps.map_or(0, u64::from_le_bytes),
                    app_latitude: Coordinate(i32_at(record, field::V2_APP)),
                    app_longitude: Coordinate(i32_at(record, field::V2_APP + 4)),
                };
                (
                    fields,
                    field::V2_HOME,
                    field::V2_SIZE - field::V2_UUID_FIELD,
                    field::V2_SIZE - field::V2_UUID_FIELD - 1,
                )
            }
            version => return Err(DjiError::UnknownVersion { version }),
        };
        let uuid_len = record.get(uuid_len_byte).copied().unwrap_or(0);
        let uuid_end = if version == 1 { uuid_at + usize::from(uuid_len) } else { field::V2_SIZE };
        need(record, uuid_end, "flight telemetry UUID")?;
        let mut serial = [0u8; 16];
        serial.copy_from_slice(record.get(field::SERIAL).unwrap_or(&[0; 16]));
        Ok(FlightTelemetry {
            carrier,
            version,
            sequence: i16_at(record, field::SEQUENCE) as u16,
            state: i16_at(record, field::STATE) as u16,
            serial,
            longitude: Coordinate(i32_at(record, field::LONGITUDE)),
            latitude: Coordinate(i32_at(record, field::LATITUDE)),
            altitude_raw: i16_at(record, field::ALTITUDE),
            height_raw: i16_at(record, field::HEIGHT),
            velocity_raw: [i16_at(record, field::V_NORTH), i16_at(record, field::V_EAST), i16_at(record, field::V_UP)],
            version_fields,
            home_longitude: Coordinate(i32_at(record, home)),
            home_latitude: Coordinate(i32_at(record, home + 4)),
            product_type: record.get(uuid_len_byte - 1).copied().unwrap_or(0),
            uuid_len,
            uuid_field: record.get(uuid_at..uuid_end).unwrap_or(&[]),
            trailing: record.get(uuid_end..).unwrap_or(&[]),
        })
    }

    /// The serial number: the field before its zero padding.
    pub fn serial_number(&self) -> &[u8] {
        until_zero(&self.serial)
    }

    /// The UUID as the length byte says, cut to the field.
    pub fn uuid(&self) -> &[u8] {
        self.uuid_field.get(..usize::from(self.uuid_len)).unwrap_or(self.uuid_field)
    }

    /// Altitude in metres as the carrier's source reads it (module docs).
    pub fn altitude_m(&self) -> f64 {
        self.metres(self.altitude_raw)
    }

    /// Height in metres as the carrier's source reads it.
    pub fn height_m(&self) -> f64 {
        self.metres(self.height_raw)
    }

    fn metres(&self, raw: i16) -> f64 {
        match self.carrier {
            Carrier::WifiBeacon => f64::from(raw),
            Carrier::OcuSync => f64::from(raw) / 3.281,
        }
    }

    /// The F3411 messages this record says: Basic ID (serial number, when
    /// the serial-valid flag is set and it fits), Location (when the GPS flag
    /// is set), System at the pilot's position (version 2, when not 0/0).
    pub fn as_f3411(&self) -> AsF3411 {
        use crate::{
            Altitude, Angle, BasicId, HeightType, IdType, Location, OperatorLocationType, System, UaType, UasId,
        };
        let serial = self.serial_number();
        let basic_id = (self.state & state::SERIAL_VALID != 0 && !serial.is_empty())
            .then(|| UasId::from_text(serial).ok())
            .flatten()
            .map(|id| BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, id));
        let location = (self.state & state::GPS_VALID != 0)
            .then(|| {
                let lat = Angle::latitude("latitude", self.latitude.degrees()).ok()?;
                let lon = Angle::longitude("longitude", self.longitude.degrees()).ok()?;
                let mut location = Location::default().with_latitude(lat).with_longitude(lon);
                if self.state & state::HEIGHT_VALID != 0
                    && let Ok(height) = Altitude::from_metres("height", self.height_m() as f32)
                {
                    location = location.with_height_type(HeightType::OVER_TAKEOFF).with_height(height);
                }
                Some(location)
            })
            .flatten();
        let system = match self.version_fields {
            VersionFields::V2 { app_latitude, app_longitude, .. } if app_latitude.0 != 0 || app_longitude.0 != 0 => {
                System::at_operator_position(
                    OperatorLocationType::LIVE_GNSS,
                    app_latitude.degrees(),
                    app_longitude.degrees(),
                )
            }
            _ => None,
        };
        AsF3411 { basic_id, location, system }
    }
}

fn until_zero(bytes: &[u8]) -> &[u8] {
    let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
    bytes.get(..end).unwrap_or(&[])
}

/// The F3411 messages a DroneID record says.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AsF3411 {
    /// Basic ID with the serial number.
    pub basic_id: Option<crate::BasicId>,
    /// Location (no altitude: its datum is not published).
    pub location: Option<crate::Location>,
    /// System at the pilot's position.
    pub system: Option<crate::System>,
}

impl AsF3411 {
    /// The messages there are, Basic ID first.
    pub fn messages(&self) -> impl Iterator<Item = crate::Message> {
        let basic = self.basic_id.map(crate::Message::from);
        let location = self.location.map(crate::Message::from);
        let system = self.system.map(crate::Message::from);
        basic.into_iter().chain(location).chain(system)
    }
}

/// A user-entered record (subcommand 0x11).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UserEntered<'a> {
    /// Serial number field.
    pub serial: [u8; 16],
    /// The drone ID length byte, as sent.
    pub drone_id_len: u8,
    /// The 10-byte drone ID field.
    pub drone_id_field: &'a [u8],
    /// The purpose length byte, as sent (0 when the record ends before it).
    pub purpose_len: u8,
    /// The purpose field: the rest of the record.
    pub purpose_field: &'a [u8],
}

impl<'a> UserEntered<'a> {
    /// Decodes the record after its subcommand.
    pub fn decode(record: &'a [u8]) -> Result<Self, DjiError> {
        need(record, 16 + 1 + 10, "user-entered record")?;
        let mut serial = [0u8; 16];
        serial.copy_from_slice(record.get(..16).unwrap_or(&[0; 16]));
        Ok(UserEntered {
            serial,
            drone_id_len: record.get(16).copied().unwrap_or(0),
            drone_id_field: record.get(17..27).unwrap_or(&[]),
            purpose_len: record.get(27).copied().unwrap_or(0),
            purpose_field: record.get(28..).unwrap_or(&[]),
        })
    }

    /// The serial number before its padding.
    pub fn serial_number(&self) -> &[u8] {
        until_zero(&self.serial)
    }

    /// The drone ID, cut to its length byte and to the field.
    pub fn drone_id(&self) -> &[u8] {
        self.drone_id_field.get(..usize::from(self.drone_id_len)).unwrap_or(self.drone_id_field)
    }

    /// The purpose, cut to its length byte and to what was sent.
    pub fn purpose(&self) -> &[u8] {
        self.purpose_field.get(..usize::from(self.purpose_len)).unwrap_or(self.purpose_field)
    }
}

/// The record of a Wi-Fi DroneID vendor IE.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WifiRecord<'a> {
    /// Subcommand 0x10.
    FlightTelemetry(FlightTelemetry<'a>),
    /// Subcommand 0x11.
    UserEntered(UserEntered<'a>),
}

/// A Wi-Fi beacon's DroneID vendor IE (the body after OUI 26:37:12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WifiDroneId<'a> {
    /// The vendor type byte.
    pub vendor_type: u8,
    /// Two bytes the sources do not document.
    pub undocumented: [u8; 2],
    /// The record.
    pub record: WifiRecord<'a>,
}

impl<'a> WifiDroneId<'a> {
    /// Decodes the vendor IE body after the OUI.
    ///
    /// ```
    /// use ridx::dji::{WifiDroneId, WifiRecord};
    ///
    /// // Vendor type 0x58, two undocumented bytes, user-entered record.
    /// let mut body = vec![0x58, 0x62, 0x13, 0x11];
    /// body.extend_from_slice(b"SERIAL0123456789");
    /// body.push(4);
    /// body.extend_from_slice(b"ID-1\0\0\0\0\0\0");
    /// body.push(5);
    /// body.extend_from_slice(b"Photo");
    /// let WifiRecord::UserEntered(record) = WifiDroneId::decode(&body)?.record else { panic!() };
    /// assert_eq!((record.drone_id(), record.purpose()), (&b"ID-1"[..], &b"Photo"[..]));
    /// # Ok::<(), ridx::dji::DjiError>(())
    /// ```
    pub fn decode(body: &'a [u8]) -> Result<Self, DjiError> {
        need(body, 4, "vendor IE header")?;
        let (vendor_type, undocumented, subcommand) = match *body {
            [vendor_type, a, b, subcommand, ..] => (vendor_type, [a, b], subcommand),
            _ => return Err(DjiError::Truncated { what: "vendor IE header", needed: 4, have: body.len() }),
        };
        let record = body.get(4..).unwrap_or(&[]);
        let record = match subcommand {
            SUBCOMMAND_FLIGHT_TELEMETRY => {
                WifiRecord::FlightTelemetry(FlightTelemetry::decode(record, Carrier::WifiBeacon)?)
            }
            SUBCOMMAND_USER_ENTERED => WifiRecord::UserEntered(UserEntered::decode(record)?),
            subcommand => return Err(DjiError::UnknownSubcommand { subcommand }),
        };
        Ok(WifiDroneId { vendor_type, undocumented, record })
    }

    /// The serial number of either record.
    pub fn serial_number(&self) -> Option<&[u8]> {
        let serial = match &self.record {
            WifiRecord::FlightTelemetry(t) => t.serial_number(),
            WifiRecord::UserEntered(u) => u.serial_number(),
        };
        (!serial.is_empty()).then_some(serial)
    }

    /// The F3411 messages the record says (none for a user-entered record).
    pub fn as_f3411(&self) -> AsF3411 {
        match &self.record {
            WifiRecord::FlightTelemetry(t) => t.as_f3411(),
            WifiRecord::UserEntered(_) => AsF3411::default(),
        }
    }
}

/// The CRC-16 of an OcuSync payload's first 89 bytes (module docs).
pub fn ocusync_crc(bytes: &[u8]) -> u16 {
    let mut register = OCUSYNC_CRC_INIT;
    for &byte in bytes {
        register ^= u16::from(byte);
        for _ in 0..8 {
            register = if register & 1 != 0 { (register >> 1) ^ OCUSYNC_CRC_REFLECTED_POLY } else { register >> 1 };
        }
    }
    register
}

/// A 91-byte DroneID payload as the NDSS 2023 receiver demodulates it from OcuSync.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OcuSyncPayload<'a> {
    /// Byte 0, the packet length.
    pub packet_len: u8,
    /// Byte 1 (not documented).
    pub undocumented: u8,
    /// Bytes 2..89, a version-2 flight telemetry record.
    pub telemetry: FlightTelemetry<'a>,
    /// The CRC in the payload.
    pub crc_received: u16,
    /// The CRC of its bytes.
    pub crc_computed: u16,
}

impl<'a> OcuSyncPayload<'a> {
    /// Decodes a payload (exactly 91 bytes; more are refused as not one
    /// payload). The CRC is checked and reported, not enforced.
    pub fn decode(payload: &'a [u8]) -> Result<Self, DjiError> {
        if payload.len() != OCUSYNC_PAYLOAD_SIZE {
            return Err(DjiError::Truncated {
                what: "OcuSync payload (91 bytes)",
                needed: OCUSYNC_PAYLOAD_SIZE,
                have: payload.len(),
            });
        }
        let body = payload.get(..OCUSYNC_PAYLOAD_SIZE - 2).unwrap_or(&[]);
        let crc_received =
            payload.get(OCUSYNC_PAYLOAD_SIZE - 2..).and_then(|b| b.try_into().ok()).map_or(0, u16::from_le_bytes);
        let telemetry = FlightTelemetry::decode(body.get(2..).unwrap_or(&[]), Carrier::OcuSync)?;
        Ok(OcuSyncPayload {
            packet_len: payload.first().copied().unwrap_or(0),
            undocumented: payload.get(1).copied().unwrap_or(0),
            telemetry,
            crc_received,
            crc_computed: ocusync_crc(body),
        })
    }

    /// [`decode`](Self::decode), refusing a bad CRC.
    pub fn decode_checked(payload: &'a [u8]) -> Result<Self, DjiError> {
        let decoded = Self::decode(payload)?;
        if !decoded.crc_ok() {
            return Err(DjiError::BadCrc { received: decoded.crc_received, computed: decoded.crc_computed });
        }
        Ok(decoded)
    }

    /// Whether the CRC matches.
    pub fn crc_ok(&self) -> bool {
        self.crc_received == self.crc_computed
    }
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use proptest::prelude::*;
    use std::vec::Vec;

    /// The telemetry IE body of a DJI Mavic (no GPS fix), as captured and
    /// published in llorencroma/DJIDroneIDspoofer `replay_mavic.py`
    /// ("Captured from DJI MAVIC"); tests/data/README.md.
    pub(crate) const MAVIC_TELEMETRY: &[u8] = b"Xb\x13\x10\x02M\x063\x1f0K1CG6G3AH8V2M\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\xef\xff\x0c\x00\x00\x00\x00\x00\x00\x00\xb0C\x85\xb3\xa0(v\x01\x00\x00E\x89|\x00\xcc=\x14\x00\x00\x00\x00\x00\x00\x00\x00\x00\x18\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00";

    #[test]
    fn published_mavic_telemetry() {
        let ie = WifiDroneId::decode(MAVIC_TELEMETRY).unwrap();
        assert_eq!((ie.vendor_type, ie.undocumented), (0x58, [0x62, 0x13]));
        let WifiRecord::FlightTelemetry(t) = ie.record else { panic!("telemetry") };
        assert_eq!((t.version, t.sequence, t.state), (2, 0x064D, 0x1F33));
        assert_eq!(t.serial_number(), b"0K1CG6G3AH8V2M");
        assert_eq!((t.latitude.0, t.longitude.0, t.altitude_raw, t.height_raw), (0, 0, -17, 12));
        assert_eq!(t.product_type, 24); // Mavic Air in the sources' table
        let VersionFields::V2 { gps_time_ms, app_latitude, app_longitude, .. } = t.version_fields else { panic!("v2") };
        assert_eq!(gps_time_ms, 1_606_999_389_061); // 2020-12-03
        // The pilot in Switzerland: 46.76° N, 7.60° E.
        assert!((app_latitude.degrees() - 46.763).abs() < 0.001, "{}", app_latitude.degrees());
        assert!((app_longitude.degrees() - 7.600).abs() < 0.001, "{}", app_longitude.degrees());
        assert_eq!((t.uuid_len, t.uuid()), (0, &b""[..]));
        // GPS flag 0x40 clear (no fix): no Location; serial valid: a Basic ID.
        let f3411 = ie.as_f3411();
        assert!(f3411.location.is_none());
        assert_eq!(f3411.basic_id.unwrap().uas_id_text(), b"0K1CG6G3AH8V2M");
        assert!(f3411.system.is_some());
    }

    /// A real OcuSync DroneID payload, demodulated and published as hex in a
    /// public MATLAB decoding script (`hex_known`; tests/data/README.md). Its
    /// CRC was computed by whoever captured it, not here.
    const PUBLISHED_OCUSYNC: &str = "5810024D00071D334E33424A393430313230344A44000000000000000000003E00000000000700FAFF2BDC371CC3509C010000CB225500CCCE5C0000000000000000003A133139383835373531313131373735323332303000F438";

    #[test]
    fn published_ocusync_payload() {
        let bytes: Vec<u8> = (0..PUBLISHED_OCUSYNC.len())
            .step_by(2)
            .map(|i| u8::from_str_radix(&PUBLISHED_OCUSYNC[i..i + 2], 16).unwrap())
            .collect();
        let payload = OcuSyncPayload::decode_checked(&bytes).unwrap();
        assert_eq!((payload.packet_len, payload.crc_received), (0x58, 0x38F4));
        let t = payload.telemetry;
        assert_eq!((t.version, t.sequence, t.state), (2, 77, 0x1D07));
        assert_eq!(t.serial_number(), b"3N3BJ9401204JD");
        assert_eq!((t.product_type, t.uuid_len, t.uuid()), (58, 19, &b"1988575111177523200"[..])); // 58: Mavic Air 2
        assert_eq!((t.altitude_raw, t.height_raw, t.velocity_raw), (62, 0, [0, 7, -6]));
        let VersionFields::V2 { gps_time_ms, app_latitude, app_longitude, .. } = t.version_fields else { panic!("v2") };
        assert_eq!(gps_time_ms, 1_770_881_489_975);
        assert!((app_latitude.degrees() - 31.968).abs() < 0.001 && (app_longitude.degrees() - 34.849).abs() < 0.001);
        // No GPS fix on the aircraft (flag 0x40 clear, position 0/0): no Location.
        assert_eq!((t.latitude.0, t.longitude.0), (0, 0));
        assert!(t.as_f3411().location.is_none());
    }

    fn ocusync(record: &[u8]) -> Vec<u8> {
        let mut payload = std::vec![0x58, 0x10];
        payload.extend_from_slice(record);
        let crc = ocusync_crc(&payload);
        payload.extend_from_slice(&crc.to_le_bytes());
        payload
    }

    #[test]
    fn ocusync_payload_and_its_crc() {
        let record = &MAVIC_TELEMETRY[4..];
        let payload = ocusync(record);
        assert_eq!(payload.len(), 91);
        let decoded = OcuSyncPayload::decode_checked(&payload).unwrap();
        assert!(decoded.crc_ok());
        assert_eq!(decoded.telemetry.serial_number(), b"0K1CG6G3AH8V2M");
        assert!((decoded.telemetry.height_m() - 12.0 / 3.281).abs() < 1e-9);
        let mut bad = payload.clone();
        bad[30] ^= 0x01;
        let decoded = OcuSyncPayload::decode(&bad).unwrap();
        assert!(!decoded.crc_ok());
        assert!(matches!(OcuSyncPayload::decode_checked(&bad), Err(DjiError::BadCrc { .. })));
        assert!(matches!(OcuSyncPayload::decode(&payload[..90]), Err(DjiError::Truncated { .. })));
        // The CRC: reflected 0x1021 from 0x3692, the definition bit by bit on a known input.
        assert_eq!(ocusync_crc(&[]), 0x3692);
    }

    #[test]
    fn version_1_and_errors() {
        let mut record = std::vec![1u8, 5, 0, 0x41, 0];
        record.extend_from_slice(b"SN-V1\0\0\0\0\0\0\0\0\0\0\0");
        record.extend_from_slice(&(1_000_000i32).to_le_bytes()); // lon
        record.extend_from_slice(&(8_000_000i32).to_le_bytes()); // lat
        record.extend_from_slice(&[0; 4 + 6 + 6 + 8]);
        record.extend_from_slice(&[16, 3]);
        record.extend_from_slice(b"abc");
        let t = FlightTelemetry::decode(&record, Carrier::WifiBeacon).unwrap();
        assert_eq!((t.version, t.product_type, t.uuid()), (1, 16, &b"abc"[..]));
        assert!((t.latitude.degrees() - 8_000_000.0 / 174_533.0).abs() < 1e-12);
        assert!(t.as_f3411().location.is_some());
        assert!(matches!(
            FlightTelemetry::decode(&record[..record.len() - 1], Carrier::WifiBeacon),
            Err(DjiError::Truncated { what: "flight telemetry UUID", .. })
        ));
        record[0] = 3;
        assert_eq!(FlightTelemetry::decode(&record, Carrier::WifiBeacon), Err(DjiError::UnknownVersion { version: 3 }));
        assert_eq!(WifiDroneId::decode(&[0x58, 0, 0, 0x12]), Err(DjiError::UnknownSubcommand { subcommand: 0x12 }));
    }

    proptest! {
        #[test]
        fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..200)) {
            let _ = WifiDroneId::decode(&bytes).map(|d| d.as_f3411());
            let _ = OcuSyncPayload::decode(&bytes);
            let mut payload = bytes.clone();
            payload.resize(91, 0);
            if let Ok(decoded) = OcuSyncPayload::decode(&payload) {
                prop_assert_eq!(decoded.crc_ok(), decoded.crc_received == ocusync_crc(&payload[..89]));
            }
        }

        #[test]
        fn a_single_bit_error_breaks_the_crc(record in proptest::collection::vec(any::<u8>(), 87), bit in 0usize..(89 * 8)) {
            let mut record = record;
            record[0] = 2;
            let mut payload = ocusync(&record);
            prop_assert!(OcuSyncPayload::decode(&payload).unwrap().crc_ok());
            payload[bit / 8] ^= 1 << (bit % 8);
            if let Ok(decoded) = OcuSyncPayload::decode(&payload) {
                prop_assert!(!decoded.crc_ok());
            }
        }
    }
}
