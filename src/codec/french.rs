//! The French electronic-signalling beacon ("signalement électronique à
//! distance", arrêté du 27 décembre 2019): the TLVs a drone above 800 g sends
//! in France, decoded and encoded bit-exact. `spec/french_fields.csv` is the
//! normative table; `tests/french_spec.rs` holds this file to it.
//!
//! It is a codec, not a transport: the same TLV string is what the
//! reference C library's `frdid_build` writes and what its
//! `frdid_wifi_build_beacon_frame` puts in a Wi-Fi beacon's vendor IE
//! (`DD len 6A 5C 35 01 TLVs`, OUI 6A:5C:35 of the SGDSN, type 1;
//! [`crate::transport::wifi::find_vendor_broadcast`] finds it). There is no
//! message counter and no check value.
//!
//! # TLVs
//!
//! Each TLV is `type (1) length (1) value`; values are big-endian, signed ones
//! two's complement.
//!
//! | type | length | field | unit | range |
//! |---|---|---|---|---|
//! | 1 | 1 | protocol version | — | 1 |
//! | 2 | 30 | French identifier: manufacturer (3), model (3), serial (24) | ASCII, zero-padded | any bytes |
//! | 3 | 0–255 | ANSI/CTA-2063 serial number | ASCII | any bytes |
//! | 4 | 4 | latitude | 10⁻⁵ degree | −90°..=90° |
//! | 5 | 4 | longitude | 10⁻⁵ degree | −180°..=180° |
//! | 6 | 2 | altitude above mean sea level | metre | i16 |
//! | 7 | 2 | height above the take-off point | metre | i16 |
//! | 8 | 4 | take-off latitude | 10⁻⁵ degree | −90°..=90° |
//! | 9 | 4 | take-off longitude | 10⁻⁵ degree | −180°..=180° |
//! | 10 | 1 | horizontal speed | m/s | 0..=255 |
//! | 11 | 2 | true course | degree | 0..=359 |
//!
//! Every TLV may be absent (the reference leaves out a position of 0/0, an
//! altitude of −1000 m, a speed of 255 and a course of 361); each appears at
//! most once. A type this table does not define is kept as bytes
//! ([`FrenchRemoteId::unknown`]), never interpreted. The encoder writes
//! the TLVs in type order, as the reference does, then the unknown ones.

use crate::{
    Altitude, Angle, BasicId, Direction, HeightType, HorizontalSpeed, IdType, Location, Message, OperatorLocationType,
    System, UaType, UasId,
};

/// TLV type codes and value lengths (`spec/french_fields.csv`).
pub mod tlv {
    /// Protocol version.
    pub const VERSION: u8 = 1;
    /// French identifier (30 bytes).
    pub const FRENCH_ID: u8 = 2;
    /// ANSI/CTA-2063 serial number (variable).
    pub const ANSI_CTA_2063_ID: u8 = 3;
    /// Latitude.
    pub const LATITUDE: u8 = 4;
    /// Longitude.
    pub const LONGITUDE: u8 = 5;
    /// Altitude above mean sea level.
    pub const ALTITUDE: u8 = 6;
    /// Height above the take-off point.
    pub const HEIGHT: u8 = 7;
    /// Take-off latitude.
    pub const TAKEOFF_LATITUDE: u8 = 8;
    /// Take-off longitude.
    pub const TAKEOFF_LONGITUDE: u8 = 9;
    /// Horizontal speed.
    pub const HORIZONTAL_SPEED: u8 = 10;
    /// True course.
    pub const TRUE_COURSE: u8 = 11;

    /// The value length of a defined type; None for the variable-length
    /// ANSI id and for undefined types.
    pub const fn fixed_length(kind: u8) -> Option<usize> {
        match kind {
            VERSION | HORIZONTAL_SPEED => Some(1),
            FRENCH_ID => Some(super::FRENCH_ID_SIZE),
            LATITUDE | LONGITUDE | TAKEOFF_LATITUDE | TAKEOFF_LONGITUDE => Some(4),
            ALTITUDE | HEIGHT | TRUE_COURSE => Some(2),
            _ => None,
        }
    }

    /// The field name of a defined type, as in `spec/french_fields.csv`.
    pub const fn name(kind: u8) -> Option<&'static str> {
        Some(match kind {
            VERSION => "version",
            FRENCH_ID => "french_id",
            ANSI_CTA_2063_ID => "ansi_cta2063_id",
            LATITUDE => "latitude",
            LONGITUDE => "longitude",
            ALTITUDE => "altitude",
            HEIGHT => "height",
            TAKEOFF_LATITUDE => "takeoff_latitude",
            TAKEOFF_LONGITUDE => "takeoff_longitude",
            HORIZONTAL_SPEED => "horizontal_speed",
            TRUE_COURSE => "true_course",
            _ => return None,
        })
    }
}

/// Size of the French identifier.
pub const FRENCH_ID_SIZE: usize = 30;
/// The only protocol version defined.
pub const PROTOCOL_VERSION: u8 = 1;
/// OUI of the vendor IE (SGDSN).
pub const OUI: [u8; 3] = [0x6A, 0x5C, 0x35];
/// OUI type of the vendor IE.
pub const OUI_TYPE: u8 = 0x01;
/// Largest latitude, 10⁻⁵ degree.
pub const MAX_LATITUDE: i32 = 9_000_000;
/// Largest longitude, 10⁻⁵ degree.
pub const MAX_LONGITUDE: i32 = 18_000_000;
/// Largest true course, degrees.
pub const MAX_COURSE: u16 = 359;

/// What is wrong with French TLVs, or with a value given to build them.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum FrenchError {
    /// The input ends inside a TLV.
    #[error("French TLV {kind}: needs {needed} bytes, {have} left")]
    Truncated {
        /// The TLV type (0 when the type byte itself is missing).
        kind: u8,
        /// Bytes it needs.
        needed: usize,
        /// Bytes there are.
        have: usize,
    },
    /// A defined TLV whose length is not its type's.
    #[error("French TLV {field} (type {kind}): length {length}, the type has {expected}")]
    BadLength {
        /// Field name.
        field: &'static str,
        /// The TLV type.
        kind: u8,
        /// The length byte.
        length: u8,
        /// The length the type has.
        expected: u8,
    },
    /// A TLV type that appears twice.
    #[error("French TLV {field} (type {kind}) appears twice")]
    Duplicate {
        /// Field name.
        field: &'static str,
        /// The TLV type.
        kind: u8,
    },
    /// A value outside its range.
    #[error("French {field} = {value} is outside {min}..={max}")]
    OutOfRange {
        /// Field name.
        field: &'static str,
        /// The value (raw units: 10⁻⁵ degree, degree, …).
        value: i64,
        /// Smallest allowed.
        min: i64,
        /// Largest allowed.
        max: i64,
    },
    /// A protocol version other than 1.
    #[error("French protocol version {version} (only 1 is defined)")]
    UnsupportedVersion {
        /// The version byte.
        version: u8,
    },
    /// The ANSI id given to the encoder is longer than a TLV holds.
    #[error("French ANSI/CTA-2063 id of {length} bytes (a TLV holds at most 255)")]
    AnsiIdTooLong {
        /// Its length.
        length: usize,
    },
    /// The output buffer is too small.
    #[error("output buffer too small: needs {needed} bytes, has {have}")]
    BufferTooSmall {
        /// Bytes needed.
        needed: usize,
        /// Bytes there are.
        have: usize,
    },
}

/// A latitude in 10⁻⁵ degree, −90°..=90°.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Latitude(i32);

/// A longitude in 10⁻⁵ degree, −180°..=180°.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Longitude(i32);

macro_rules! coordinate {
    ($name:ident, $max:ident, $what:literal) => {
        impl $name {
            /// From 10⁻⁵ degree; out of range is an error naming `field`.
            pub const fn try_new(field: &'static str, raw: i32) -> Result<Self, FrenchError> {
                if raw < -$max || raw > $max {
                    return Err(FrenchError::OutOfRange {
                        field,
                        value: raw as i64,
                        min: -($max as i64),
                        max: $max as i64,
                    });
                }
                Ok($name(raw))
            }

            /// From degrees, rounded to the nearest 10⁻⁵ degree (the
            /// reference's `trunc(1e5·x + 0.5)` differs for negative values,
            /// `../shared/design/C_API.md`).
            pub fn from_degrees(field: &'static str, degrees: f64) -> Result<Self, FrenchError> {
                let raw = degrees * 1e5;
                let magnitude = if raw < 0.0 { -raw } else { raw };
                if raw.is_nan() || magnitude > $max as f64 + 0.5 {
                    return Err(FrenchError::OutOfRange {
                        field,
                        value: if raw.is_nan() { 0 } else { raw as i64 },
                        min: -($max as i64),
                        max: $max as i64,
                    });
                }
                // |raw| ≤ max + 0.5 fits i32; round half away from zero.
                let rounded = if raw < 0.0 { -((-raw + 0.5) as i64) } else { (raw + 0.5) as i64 };
                Self::try_new(field, rounded as i32)
            }

            /// 10⁻⁵ degree.
            pub const fn raw(self) -> i32 {
                self.0
            }

            #[doc = concat!("Degrees of ", $what, ".")]
            pub fn degrees(self) -> f64 {
                f64::from(self.0) / 1e5
            }
        }
    };
}
coordinate!(Latitude, MAX_LATITUDE, "latitude");
coordinate!(Longitude, MAX_LONGITUDE, "longitude");

/// A true course in whole degrees, 0..=359.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Course(u16);

impl Course {
    /// From degrees; above 359 is an error.
    pub const fn try_new(degrees: u16) -> Result<Self, FrenchError> {
        if degrees > MAX_COURSE {
            return Err(FrenchError::OutOfRange {
                field: "true_course",
                value: degrees as i64,
                min: 0,
                max: MAX_COURSE as i64,
            });
        }
        Ok(Course(degrees))
    }

    /// Degrees.
    pub const fn degrees(self) -> u16 {
        self.0
    }
}

/// The 30-byte French identifier: manufacturer trigram (3), model (3),
/// serial number (24), zero-padded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrenchId(pub [u8; FRENCH_ID_SIZE]);

impl FrenchId {
    /// From text: up to 30 bytes, zero-padded (longer text is cut, as the
    /// reference's `strncpy` cuts it).
    pub fn from_text(text: &[u8]) -> Self {
        let mut id = [0u8; FRENCH_ID_SIZE];
        for (slot, byte) in id.iter_mut().zip(text) {
            *slot = *byte;
        }
        FrenchId(id)
    }

    /// The bytes before the zero padding.
    pub fn text(&self) -> &[u8] {
        let end = self.0.iter().rposition(|&b| b != 0).map_or(0, |i| i + 1);
        self.0.get(..end).unwrap_or(&[])
    }

    /// Bytes 0..3: the manufacturer trigram.
    pub fn manufacturer(&self) -> &[u8] {
        self.0.get(0..3).unwrap_or(&[])
    }

    /// Bytes 3..6: the model.
    pub fn model(&self) -> &[u8] {
        self.0.get(3..6).unwrap_or(&[])
    }

    /// Bytes 6..30: the serial number (padding included).
    pub fn serial(&self) -> &[u8] {
        self.0.get(6..).unwrap_or(&[])
    }
}

/// TLVs of types this table does not define, as they were received.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct UnknownTlvs<'a> {
    /// The whole TLV string they were found in (walked again on iteration).
    area: &'a [u8],
}

impl<'a> UnknownTlvs<'a> {
    /// None.
    pub const NONE: UnknownTlvs<'static> = UnknownTlvs { area: &[] };

    /// `(type, value)` of each undefined TLV, in order.
    pub fn iter(&self) -> impl Iterator<Item = (u8, &'a [u8])> + 'a {
        walk(self.area).filter_map(Result::ok).filter(|(kind, _)| tlv::name(*kind).is_none())
    }

    /// How many there are.
    pub fn len(&self) -> usize {
        self.iter().count()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.iter().next().is_none()
    }
}

/// Walks `type length value` triples.
fn walk(area: &[u8]) -> impl Iterator<Item = Result<(u8, &[u8]), FrenchError>> {
    let mut rest = area;
    let mut failed = false;
    core::iter::from_fn(move || {
        if rest.is_empty() || failed {
            return None;
        }
        let item = match rest {
            [kind] => Err(FrenchError::Truncated { kind: *kind, needed: 1, have: 0 }),
            [kind, length, tail @ ..] => match tail.split_at_checked(usize::from(*length)) {
                Some((value, after)) => {
                    rest = after;
                    Ok((*kind, value))
                }
                None => Err(FrenchError::Truncated { kind: *kind, needed: usize::from(*length), have: tail.len() }),
            },
            [] => return None,
        };
        failed = item.is_err();
        Some(item)
    })
}

/// One French beacon's content. Every field is optional (absent from the TLVs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrenchRemoteId<'a> {
    /// TLV 1: the protocol version (1 when present).
    pub version: Option<u8>,
    /// TLV 2: the French identifier.
    pub french_id: Option<FrenchId>,
    /// TLV 3: the ANSI/CTA-2063 serial number.
    pub ansi_cta2063_id: Option<&'a [u8]>,
    /// TLV 4: latitude.
    pub latitude: Option<Latitude>,
    /// TLV 5: longitude.
    pub longitude: Option<Longitude>,
    /// TLV 6: altitude above mean sea level, metres.
    pub altitude_m: Option<i16>,
    /// TLV 7: height above the take-off point, metres.
    pub height_m: Option<i16>,
    /// TLV 8: take-off latitude.
    pub takeoff_latitude: Option<Latitude>,
    /// TLV 9: take-off longitude.
    pub takeoff_longitude: Option<Longitude>,
    /// TLV 10: horizontal speed, m/s.
    pub speed_m_s: Option<u8>,
    /// TLV 11: true course.
    pub course: Option<Course>,
    /// TLVs of undefined types.
    pub unknown: UnknownTlvs<'a>,
}

impl<'a> FrenchRemoteId<'a> {
    /// Decodes a TLV string (the vendor IE after `6A 5C 35 01`).
    ///
    /// ```
    /// use ridx::french::FrenchRemoteId;
    ///
    /// // Version 1, latitude 48.85837°, true course 270°.
    /// let tlvs = [0x01, 0x01, 0x01, 0x04, 0x04, 0x00, 0x4A, 0x8D, 0x4D, 0x0B, 0x02, 0x01, 0x0E];
    /// let beacon = FrenchRemoteId::decode(&tlvs)?;
    /// assert_eq!(beacon.latitude.map(|l| l.degrees()), Some(48.85837));
    /// assert_eq!(beacon.course.map(|c| c.degrees()), Some(270));
    /// let mut out = [0u8; 64];
    /// let n = beacon.encode(&mut out)?;
    /// assert_eq!(&out[..n], &tlvs);
    /// assert!(FrenchRemoteId::decode(&[0x0B, 0x02, 0x01, 0x68]).is_err()); // 360°
    /// # Ok::<(), ridx::french::FrenchError>(())
    /// ```
    pub fn decode(tlvs: &'a [u8]) -> Result<Self, FrenchError> {
        let mut out = FrenchRemoteId { unknown: UnknownTlvs { area: tlvs }, ..FrenchRemoteId::default() };
        let mut seen = 0u16;
        for item in walk(tlvs) {
            let (kind, value) = item?;
            let Some(field) = tlv::name(kind) else { continue };
            // spec/french_fields.csv: each defined TLV at most once.
            if seen & (1 << kind) != 0 {
                return Err(FrenchError::Duplicate { field, kind });
            }
            seen |= 1 << kind;
            if let Some(expected) = tlv::fixed_length(kind)
                && value.len() != expected
            {
                return Err(FrenchError::BadLength {
                    field,
                    kind,
                    length: value.len() as u8,
                    expected: expected as u8,
                });
            }
            let be32 = || value.try_into().map(i32::from_be_bytes).unwrap_or(0);
            let be16 = || value.try_into().map(i16::from_be_bytes).unwrap_or(0);
            match kind {
                tlv::VERSION => {
                    let version = value.first().copied().unwrap_or(0);
                    // The arrêté defines version 1 only.
                    if version != PROTOCOL_VERSION {
                        return Err(FrenchError::UnsupportedVersion { version });
                    }
                    out.version = Some(version);
                }
                tlv::FRENCH_ID => out.french_id = value.try_into().ok().map(FrenchId),
                tlv::ANSI_CTA_2063_ID => out.ansi_cta2063_id = Some(value),
                tlv::LATITUDE => out.latitude = Some(Latitude::try_new(field, be32())?),
                tlv::LONGITUDE => out.longitude = Some(Longitude::try_new(field, be32())?),
                tlv::ALTITUDE => out.altitude_m = Some(be16()),
                tlv::HEIGHT => out.height_m = Some(be16()),
                tlv::TAKEOFF_LATITUDE => out.takeoff_latitude = Some(Latitude::try_new(field, be32())?),
                tlv::TAKEOFF_LONGITUDE => out.takeoff_longitude = Some(Longitude::try_new(field, be32())?),
                tlv::HORIZONTAL_SPEED => out.speed_m_s = value.first().copied(),
                tlv::TRUE_COURSE => out.course = Some(Course::try_new(be16() as u16)?),
                _ => {}
            }
        }
        Ok(out)
    }

    /// Bytes [`encode`](Self::encode) writes.
    pub fn encoded_len(&self) -> usize {
        let fixed = |present: bool, kind: u8| if present { 2 + tlv::fixed_length(kind).unwrap_or(0) } else { 0 };
        fixed(self.version.is_some(), tlv::VERSION)
            + fixed(self.french_id.is_some(), tlv::FRENCH_ID)
            + self.ansi_cta2063_id.map_or(0, |id| 2 + id.len())
            + fixed(self.latitude.is_some(), tlv::LATITUDE)
            + fixed(self.longitude.is_some(), tlv::LONGITUDE)
            + fixed(self.altitude_m.is_some(), tlv::ALTITUDE)
            + fixed(self.height_m.is_some(), tlv::HEIGHT)
            + fixed(self.takeoff_latitude.is_some(), tlv::TAKEOFF_LATITUDE)
            + fixed(self.takeoff_longitude.is_some(), tlv::TAKEOFF_LONGITUDE)
            + fixed(self.speed_m_s.is_some(), tlv::HORIZONTAL_SPEED)
            + fixed(self.course.is_some(), tlv::TRUE_COURSE)
            + self.unknown.iter().map(|(_, v)| 2 + v.len()).sum::<usize>()
    }

    /// Writes the TLVs in type order (the reference's order), then the
    /// undefined ones as received; returns the length.
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, FrenchError> {
        if let Some(id) = self.ansi_cta2063_id
            && id.len() > usize::from(u8::MAX)
        {
            return Err(FrenchError::AnsiIdTooLong { length: id.len() });
        }
        let needed = self.encoded_len();
        if out.len() < needed {
            return Err(FrenchError::BufferTooSmall { needed, have: out.len() });
        }
        let mut at = 0usize;
        let mut put = |kind: u8, value: &[u8]| {
            let end = at + 2 + value.len();
            if let Some(slot) = out.get_mut(at..end) {
                if let [k, l, rest @ ..] = slot {
                    *k = kind;
                    *l = value.len() as u8;
                    rest.copy_from_slice(value);
                }
                at = end;
            }
        };
        if let Some(version) = self.version {
            put(tlv::VERSION, &[version]);
        }
        if let Some(id) = &self.french_id {
            put(tlv::FRENCH_ID, &id.0);
        }
        if let Some(id) = self.ansi_cta2063_id {
            put(tlv::ANSI_CTA_2063_ID, id);
        }
        if let Some(v) = self.latitude {
            put(tlv::LATITUDE, &v.raw().to_be_bytes());
        }
        if let Some(v) = self.longitude {
            put(tlv::LONGITUDE, &v.raw().to_be_bytes());
        }
        if let Some(v) = self.altitude_m {
            put(tlv::ALTITUDE, &v.to_be_bytes());
        }
        if let Some(v) = self.height_m {
            put(tlv::HEIGHT, &v.to_be_bytes());
        }
        if let Some(v) = self.takeoff_latitude {
            put(tlv::TAKEOFF_LATITUDE, &v.raw().to_be_bytes());
        }
        if let Some(v) = self.takeoff_longitude {
            put(tlv::TAKEOFF_LONGITUDE, &v.raw().to_be_bytes());
        }
        if let Some(v) = self.speed_m_s {
            put(tlv::HORIZONTAL_SPEED, &[v]);
        }
        if let Some(v) = self.course {
            put(tlv::TRUE_COURSE, &v.degrees().to_be_bytes());
        }
        for (kind, value) in self.unknown.iter() {
            put(kind, value);
        }
        Ok(needed)
    }
}

/// The F3411 messages a French beacon says, for a receiver that tracks both
/// (the tracker files them under [`crate::transport::Transport::WifiFrench`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AsF3411 {
    /// Basic ID, serial number = the ANSI/CTA-2063 id (when present, 1–20
    /// bytes): the identity an F3411 broadcast of the same aircraft carries.
    pub basic_id: Option<BasicId>,
    /// Location: position, height over take-off, speed, course (when the
    /// position is present). The French altitude is above mean sea level,
    /// F3411's geodetic altitude is above the WGS-84 ellipsoid: it is not
    /// copied (the geoid is some 50 m off in France), it stays unknown.
    pub location: Option<Location>,
    /// System: operator location type take-off, at the take-off point (when
    /// both take-off coordinates are present).
    pub system: Option<System>,
}

impl AsF3411 {
    /// The messages there are, Basic ID first.
    pub fn messages(&self) -> impl Iterator<Item = Message> {
        let basic = self.basic_id.map(Message::from);
        let location = self.location.map(Message::from);
        let system = self.system.map(Message::from);
        basic.into_iter().chain(location).chain(system)
    }
}

impl FrenchRemoteId<'_> {
    /// The F3411 messages this beacon says ([`AsF3411`]).
    pub fn as_f3411(&self) -> AsF3411 {
        let basic_id = self
            .ansi_cta2063_id
            .filter(|id| !id.is_empty())
            .and_then(|id| UasId::from_text(id).ok())
            .map(|id| BasicId::new(IdType::SERIAL_NUMBER, UaType::NONE, id));
        let location = match (self.latitude, self.longitude) {
            (Some(latitude), Some(longitude)) => {
                // 10⁻⁵ degree is a whole number of F3411's 10⁻⁷ degree: exact.
                let mut location = Location::default();
                if let (Ok(lat), Ok(lon)) = (
                    Angle::latitude("latitude", latitude.degrees()),
                    Angle::longitude("longitude", longitude.degrees()),
                ) {
                    location = location.with_latitude(lat).with_longitude(lon);
                }
                if let Some(height) = self.height_m.and_then(|h| Altitude::from_metres("height", f32::from(h)).ok()) {
                    location = location.with_height_type(HeightType::OVER_TAKEOFF).with_height(height);
                }
                // 255 m/s is beyond F3411's 254.25 m/s (and the reference's "unknown").
                if let Some(speed) =
                    self.speed_m_s.and_then(|v| HorizontalSpeed::from_metres_per_second(f32::from(v)).ok())
                {
                    location = location.with_speed_horizontal(speed);
                }
                if let Some(direction) = self.course.and_then(|c| Direction::from_degrees(f32::from(c.degrees())).ok())
                {
                    location = location.with_direction(direction);
                }
                Some(location)
            }
            _ => None,
        };
        let system = match (self.takeoff_latitude, self.takeoff_longitude) {
            (Some(latitude), Some(longitude)) => {
                System::at_operator_position(OperatorLocationType::TAKEOFF, latitude.degrees(), longitude.degrees())
            }
            _ => None,
        };
        AsF3411 { basic_id, location, system }
    }
}

#[cfg(test)]
mod tests;
