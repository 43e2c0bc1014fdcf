// Why one file of ~840 lines: one message per file (STYLE.md), and the Location is the one with
// seven physical fields; about 590 lines are its code and offset table, the rest its unit tests.
//! Location/Vector message (type 0x1): where the aircraft is and how it moves.
//!
//! | byte | bits | field |
//! |---|---|---|
//! | 0 | 7–4 / 3–0 | message type 0x1 / protocol version |
//! | 1 | 7–4 | `status` |
//! | 1 | 3 | reserved |
//! | 1 | 2 | `height_type` |
//! | 1 | 1 | `ew_direction` (180° added to `direction`) |
//! | 1 | 0 | `speed_mult` (0.25 m/s steps, or 0.75 m/s steps above 63.75 m/s) |
//! | 2 | | `direction` (u8) |
//! | 3 | | `speed_horizontal` (u8) |
//! | 4 | | `speed_vertical` (i8, 0.5 m/s) |
//! | 5–8 | | `latitude` (i32, 1e-7°) |
//! | 9–12 | | `longitude` (i32, 1e-7°) |
//! | 13–14 | | `altitude_baro` (u16, (m + 1000) / 0.5) |
//! | 15–16 | | `altitude_geo` |
//! | 17–18 | | `height` |
//! | 19 | 7–4 / 3–0 | `vert_accuracy` / `horiz_accuracy` |
//! | 20 | 7–4 / 3–0 | `baro_accuracy` / `speed_accuracy` |
//! | 21–22 | | `timestamp` (u16, 1/10 s after the hour) |
//! | 23 | 7–4 / 3–0 | reserved / `ts_accuracy` |
//! | 24 | | reserved |

use crate::wire::{Bytes, FieldSpec, get_bits, get_flag, get_u8, get_u16, get_u32, put_bits, put_u8, put_u16};
use crate::{
    Altitude, AltitudeReading, Angle, Direction, DirectionReading, EncodeError, HeightType, HorizontalAccuracy,
    HorizontalSpeed, HorizontalSpeedReading, SpeedAccuracy, Status, TenthsAfterHour, TimestampAccuracy,
    TimestampReading, VerticalAccuracy, VerticalSpeed, VerticalSpeedReading,
};

/// Field table (see `spec/fields.csv`).
#[allow(missing_docs)]
pub mod field {
    use super::FieldSpec;
    pub use crate::wire::{MESSAGE_TYPE, PROTOCOL_VERSION};
    pub const STATUS: FieldSpec = FieldSpec::bits("status", 1, 4, 4);
    pub const RESERVED_1: FieldSpec = FieldSpec::bits("reserved_1", 1, 3, 1).reserved();
    pub const HEIGHT_TYPE: FieldSpec = FieldSpec::bits("height_type", 1, 2, 1);
    pub const EW_DIRECTION: FieldSpec = FieldSpec::bits("ew_direction", 1, 1, 1);
    pub const SPEED_MULT: FieldSpec = FieldSpec::bits("speed_mult", 1, 0, 1);
    pub const DIRECTION: FieldSpec = FieldSpec::bytes("direction", 2, 1);
    pub const SPEED_HORIZONTAL: FieldSpec = FieldSpec::bytes("speed_horizontal", 3, 1);
    pub const SPEED_VERTICAL: FieldSpec = FieldSpec::bytes("speed_vertical", 4, 1);
    pub const LATITUDE: FieldSpec = FieldSpec::bytes("latitude", 5, 4);
    pub const LONGITUDE: FieldSpec = FieldSpec::bytes("longitude", 9, 4);
    pub const ALTITUDE_BARO: FieldSpec = FieldSpec::bytes("altitude_baro", 13, 2);
    pub const ALTITUDE_GEO: FieldSpec = FieldSpec::bytes("altitude_geo", 15, 2);
    pub const HEIGHT: FieldSpec = FieldSpec::bytes("height", 17, 2);
    pub const VERT_ACCURACY: FieldSpec = FieldSpec::bits("vert_accuracy", 19, 4, 4);
    pub const HORIZ_ACCURACY: FieldSpec = FieldSpec::bits("horiz_accuracy", 19, 0, 4);
    pub const BARO_ACCURACY: FieldSpec = FieldSpec::bits("baro_accuracy", 20, 4, 4);
    pub const SPEED_ACCURACY: FieldSpec = FieldSpec::bits("speed_accuracy", 20, 0, 4);
    pub const TIMESTAMP: FieldSpec = FieldSpec::bytes("timestamp", 21, 2);
    pub const RESERVED_23: FieldSpec = FieldSpec::bits("reserved_23", 23, 4, 4).reserved();
    pub const TS_ACCURACY: FieldSpec = FieldSpec::bits("ts_accuracy", 23, 0, 4);
    pub const RESERVED_24: FieldSpec = FieldSpec::bytes("reserved_24", 24, 1).reserved();
    /// Every field, in wire order.
    pub const FIELDS: &[FieldSpec] = &[
        MESSAGE_TYPE,
        PROTOCOL_VERSION,
        SPEED_MULT,
        EW_DIRECTION,
        HEIGHT_TYPE,
        RESERVED_1,
        STATUS,
        DIRECTION,
        SPEED_HORIZONTAL,
        SPEED_VERTICAL,
        LATITUDE,
        LONGITUDE,
        ALTITUDE_BARO,
        ALTITUDE_GEO,
        HEIGHT,
        HORIZ_ACCURACY,
        VERT_ACCURACY,
        SPEED_ACCURACY,
        BARO_ACCURACY,
        TIMESTAMP,
        TS_ACCURACY,
        RESERVED_23,
        RESERVED_24,
    ];
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0x1;

/// Reserved bits of a Location message: zero when sent, kept when received.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct LocationReserved {
    flag: bool,
    nibble: u8,
    byte: u8,
}

impl LocationReserved {
    /// The reserved bits: byte 1 bit 3, byte 23 bits 4–7 (`nibble` ≤ 15), byte 24.
    pub const fn new(flag: bool, nibble: u8, byte: u8) -> Result<Self, EncodeError> {
        if nibble > 0x0F {
            return Err(EncodeError::OutOfRange {
                field: field::RESERVED_23.name,
                value: nibble as f64,
                min: 0.0,
                max: 15.0,
                unknown: None,
            });
        }
        Ok(Self { flag, nibble, byte })
    }

    /// Byte 1 bit 3.
    pub const fn flag(self) -> bool {
        self.flag
    }

    /// Byte 23 bits 4–7 (0–15).
    pub const fn nibble(self) -> u8 {
        self.nibble
    }

    /// Byte 24.
    pub const fn byte(self) -> u8 {
        self.byte
    }

    /// True when every reserved bit is zero, as a sender must leave them.
    pub const fn is_zero(self) -> bool {
        !self.flag && self.nibble == 0 && self.byte == 0
    }
}

/// A decoded or built Location/Vector message.
///
/// The value is its 25-byte wire image: decoding checks the type nibble and
/// copies the bytes, encoding copies them back, and each field is read or
/// written through its accessor (a few shifts and masks, inlined). Every
/// field of a decoded message is kept, reserved bits included. Build one with
/// [`Location::default`] and the `with_*` methods.
///
/// ```
/// use ridx::*;
///
/// let location = Location::default()
///     .with_status(Status::AIRBORNE)
///     .with_latitude(Angle::latitude("latitude", 52.0116)?)
///     .with_longitude(Angle::longitude("longitude", 4.3571)?)
///     .with_altitude_geo(Altitude::from_metres("altitude_geo", 120.0)?)
///     .with_direction(Direction::from_degrees(271.0)?)
///     .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(12.5)?)
///     .with_timestamp(TenthsAfterHour::from_seconds(612.3)?);
/// let received = Location::decode(&location.encode())?;
/// assert_eq!(received.latitude().degrees(), 52.0116);
/// assert_eq!(received.speed_horizontal().metres_per_second(), Some(12.5));
/// assert_eq!(received.direction().degrees(), Some(271.0));
/// assert_eq!(received.altitude_baro().metres(), None); // raw 0 is "unknown"
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Location(Bytes);

wire_image!(Location, checked by type MESSAGE_TYPE);

impl Location {
    code_field! {
        /// Operational status.
        status / set_status / with_status: Status = field::STATUS
    }

    code_field! {
        /// What `height` is measured from.
        height_type / set_height_type / with_height_type: HeightType = field::HEIGHT_TYPE
    }

    wire_field! {
        /// Direction of travel over ground (with the E/W bit).
        direction / set_direction / with_direction: Direction,
        read |b| Direction::from_raw(get_u8(b, field::DIRECTION), get_flag(b, field::EW_DIRECTION)),
        write |b, v| {
            put_bits(b, field::EW_DIRECTION, v.west() as u8);
            put_u8(b, field::DIRECTION, v.raw());
        }
    }

    wire_field! {
        /// Ground speed (with the multiplier bit).
        speed_horizontal / set_speed_horizontal / with_speed_horizontal: HorizontalSpeed,
        read |b| HorizontalSpeed::from_raw(get_u8(b, field::SPEED_HORIZONTAL), get_flag(b, field::SPEED_MULT)),
        write |b, v| {
            put_bits(b, field::SPEED_MULT, v.multiplier() as u8);
            put_u8(b, field::SPEED_HORIZONTAL, v.raw());
        }
    }

    wire_field! {
        /// Vertical speed, up positive.
        speed_vertical / set_speed_vertical / with_speed_vertical: VerticalSpeed,
        read |b| VerticalSpeed::from_raw(get_u8(b, field::SPEED_VERTICAL) as i8),
        write |b, v| put_u8(b, field::SPEED_VERTICAL, v.raw() as u8)
    }

    angle_field! {
        /// Latitude.
        latitude / set_latitude / with_latitude = field::LATITUDE
    }

    angle_field! {
        /// Longitude.
        longitude / set_longitude / with_longitude = field::LONGITUDE
    }

    altitude_field! {
        /// Barometric pressure altitude.
        altitude_baro / set_altitude_baro / with_altitude_baro = field::ALTITUDE_BARO
    }

    altitude_field! {
        /// Geodetic (WGS-84 HAE) altitude.
        altitude_geo / set_altitude_geo / with_altitude_geo = field::ALTITUDE_GEO
    }

    altitude_field! {
        /// Height above take-off or ground.
        height / set_height / with_height = field::HEIGHT
    }

    code_field! {
        /// Horizontal accuracy class.
        horiz_accuracy / set_horiz_accuracy / with_horiz_accuracy: HorizontalAccuracy = field::HORIZ_ACCURACY
    }

    code_field! {
        /// Geodetic altitude accuracy class.
        vert_accuracy / set_vert_accuracy / with_vert_accuracy: VerticalAccuracy = field::VERT_ACCURACY
    }

    code_field! {
        /// Barometric altitude accuracy class.
        baro_accuracy / set_baro_accuracy / with_baro_accuracy: VerticalAccuracy = field::BARO_ACCURACY
    }

    code_field! {
        /// Speed accuracy class.
        speed_accuracy / set_speed_accuracy / with_speed_accuracy: SpeedAccuracy = field::SPEED_ACCURACY
    }

    wire_field! {
        /// Time of the fix, after the full hour.
        timestamp / set_timestamp / with_timestamp: TenthsAfterHour,
        read |b| TenthsAfterHour::from_raw(get_u16(b, field::TIMESTAMP)),
        write |b, v| put_u16(b, field::TIMESTAMP, v.raw())
    }

    code_field! {
        /// Timestamp accuracy class.
        ts_accuracy / set_ts_accuracy / with_ts_accuracy: TimestampAccuracy = field::TS_ACCURACY
    }

    wire_field! {
        /// Reserved bits.
        reserved / set_reserved / with_reserved: LocationReserved,
        read |b| LocationReserved {
            flag: get_flag(b, field::RESERVED_1),
            nibble: get_bits(b, field::RESERVED_23),
            byte: get_u8(b, field::RESERVED_24),
        },
        write |b, v| {
            put_bits(b, field::RESERVED_1, v.flag as u8);
            put_bits(b, field::RESERVED_23, v.nibble);
            put_u8(b, field::RESERVED_24, v.byte);
        }
    }
}

/// Every field of a Location in physical units and enumeration codes: what
/// a receiver reads ([`Location::values`]) and what a transmitter holds
/// ([`Location::from_values`]), the reference's `ODID_Location_data`.
///
/// Each value is bit for bit the reference's `decodeLocationMessage`:
/// latitude and longitude `raw / 1e7` in binary64, everything else in
/// binary32, an unknown value as the field's sentinel ([`crate::Reading`]).
///
/// ```
/// use ridx::*;
///
/// let mut values = LocationValues::default(); // every field as an all-zero Location decodes
/// values.latitude = 52.0116;
/// values.longitude = 4.3571;
/// values.direction = DirectionReading::new(271.0);
/// values.speed_horizontal = HorizontalSpeedReading::new(12.5);
/// values.altitude_geo = AltitudeReading::new(120.0);
/// let location = Location::from_values(&values)?;
/// let received = Location::decode(&location.encode())?.values();
/// assert_eq!(received.direction.get(), Some(271.0));
/// assert_eq!(received.altitude_baro.get(), None); // −1000 m: unknown
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
// In declaration order: the seven readings side by side, stored with two
// vector writes.
#[repr(C)]
pub struct LocationValues {
    /// Degrees ([`Location::latitude`]).
    pub latitude: f64,
    /// Degrees ([`Location::longitude`]).
    pub longitude: f64,
    /// Degrees ([`Direction::degrees`]).
    pub direction: DirectionReading,
    /// m/s ([`HorizontalSpeed::metres_per_second`]).
    pub speed_horizontal: HorizontalSpeedReading,
    /// m/s, up positive ([`VerticalSpeed::metres_per_second`]).
    pub speed_vertical: VerticalSpeedReading,
    /// Metres ([`crate::Altitude::metres`]).
    pub altitude_baro: AltitudeReading,
    /// Metres.
    pub altitude_geo: AltitudeReading,
    /// Metres.
    pub height: AltitudeReading,
    /// Seconds after the hour ([`TenthsAfterHour::seconds`]).
    pub timestamp: TimestampReading,
    /// Operational status.
    pub status: Status,
    /// What `height` is measured from.
    pub height_type: HeightType,
    /// Horizontal accuracy class.
    pub horiz_accuracy: HorizontalAccuracy,
    /// Geodetic altitude accuracy class.
    pub vert_accuracy: VerticalAccuracy,
    /// Barometric altitude accuracy class.
    pub baro_accuracy: VerticalAccuracy,
    /// Speed accuracy class.
    pub speed_accuracy: SpeedAccuracy,
    /// Timestamp accuracy class.
    pub ts_accuracy: TimestampAccuracy,
}

impl Default for LocationValues {
    /// The values of [`Location::EMPTY`] (every field zero on the wire):
    /// 0 for the angles, speeds and timestamp, unknown altitudes.
    fn default() -> Self {
        Location::EMPTY.values()
    }
}

impl Location {
    /// Every field as a physical value or a code, in one pass over the bytes
    /// (what `decodeLocationMessage` fills in): the same values as the
    /// per-field accessors, without building each unit type on the way.
    ///
    /// ```
    /// use ridx::*;
    ///
    /// let location = Location::default()
    ///     .with_altitude_geo(Altitude::from_metres("altitude_geo", 120.0)?)
    ///     .with_direction(Direction::from_degrees(271.0)?);
    /// let values = location.values();
    /// assert_eq!(values.altitude_geo.get(), Some(120.0));
    /// assert_eq!(values.direction.get(), Some(271.0));
    /// assert_eq!(values.altitude_baro.get(), None); // raw 0 is "unknown"
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[inline]
    pub fn values(&self) -> LocationValues {
        LocationValues::of(&self.0)
    }

    /// A Location from physical values and codes, with every range check
    /// and the rounding of the unit constructors ([`Direction::from_degrees`],
    /// [`Angle::latitude`], …): what `encodeLocationMessage` does. A field's
    /// sentinel encodes as "unknown"; the reserved bits are zero.
    ///
    /// All nine values are checked first (one integer compare each), and
    /// then rounded and written without a second check. A sentinel or a
    /// refused value takes the constructors' way instead: the same bytes,
    /// and the error, when there is one, is the constructors' for the first
    /// refused field in wire order (direction, speeds, latitude, longitude,
    /// altitudes, height, timestamp).
    #[inline]
    pub fn from_values(values: &LocationValues) -> Result<Self, EncodeError> {
        let v = values;
        let (direction, speed, vertical) = (v.direction.wire(), v.speed_horizontal.wire(), v.speed_vertical.wire());
        let (baro, geo, height, seconds) =
            (v.altitude_baro.wire(), v.altitude_geo.wire(), v.height.wire(), v.timestamp.wire());
        // Inside every range: the fast path, one compare and branch a
        // field, all taken the same way. The tests may refuse more than the
        // ranges do (−0, say), never less: whatever they refuse (a sentinel,
        // a refusal, −0) goes the constructors' way, out of line, which
        // gives the same bytes or the error.
        let offsets = [baro, geo, height].map(|m| m + Altitude::OFFSET_METRES);
        let usual = below(direction, *Direction::RANGE.end())
            && below(speed, *HorizontalSpeed::RANGE.end())
            && below(vertical.abs(), *VerticalSpeed::RANGE.end())
            && Angle::encodable_latitude(v.latitude)
            && Angle::encodable_longitude(v.longitude)
            // m in [−1000, 31767.5] exactly when m + 1000 in binary32 is in
            // [0, 32767.5]: below −1000 the sum is exact and negative, and
            // above the range it is above 32767.5 (exact up to 32768).
            && offsets.iter().all(|&y| below(y, *Altitude::RANGE.end() + Altitude::OFFSET_METRES))
            && below(seconds, *TenthsAfterHour::RANGE.end());
        if !usual {
            return Self::from_unusual_values(v);
        }
        Ok(Self::EMPTY
            .with_status(v.status)
            .with_height_type(v.height_type)
            .with_direction(Direction::from_in_range(direction))
            .with_speed_horizontal(HorizontalSpeed::from_in_range(speed))
            .with_speed_vertical(VerticalSpeed::from_in_range(vertical))
            .with_latitude(Angle::from_in_range(v.latitude))
            .with_longitude(Angle::from_in_range(v.longitude))
            .with_altitude_baro(Altitude::from_offset_metres(offsets[0]))
            .with_altitude_geo(Altitude::from_offset_metres(offsets[1]))
            .with_height(Altitude::from_offset_metres(offsets[2]))
            .with_horiz_accuracy(v.horiz_accuracy)
            .with_vert_accuracy(v.vert_accuracy)
            .with_baro_accuracy(v.baro_accuracy)
            .with_speed_accuracy(v.speed_accuracy)
            .with_timestamp(TenthsAfterHour::from_in_range(seconds))
            .with_ts_accuracy(v.ts_accuracy))
    }

    /// [`Location::from_values`] where a value is a sentinel or is refused:
    /// the unit constructors and the setters, field by field.
    #[cold]
    #[inline(never)]
    fn from_unusual_values(v: &LocationValues) -> Result<Self, EncodeError> {
        Ok(Self::EMPTY
            .with_status(v.status)
            .with_height_type(v.height_type)
            .with_direction(Direction::from_degrees(v.direction.wire())?)
            .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(v.speed_horizontal.wire())?)
            .with_speed_vertical(VerticalSpeed::from_metres_per_second(v.speed_vertical.wire())?)
            .with_latitude(Angle::latitude("latitude", v.latitude)?)
            .with_longitude(Angle::longitude("longitude", v.longitude)?)
            .with_altitude_baro(Altitude::from_metres("altitude_baro", v.altitude_baro.wire())?)
            .with_altitude_geo(Altitude::from_metres("altitude_geo", v.altitude_geo.wire())?)
            .with_height(Altitude::from_metres("height", v.height.wire())?)
            .with_horiz_accuracy(v.horiz_accuracy)
            .with_vert_accuracy(v.vert_accuracy)
            .with_baro_accuracy(v.baro_accuracy)
            .with_speed_accuracy(v.speed_accuracy)
            .with_timestamp(TenthsAfterHour::from_seconds(v.timestamp.wire())?)
            .with_ts_accuracy(v.ts_accuracy))
    }
}

impl LocationValues {
    /// Decodes a Location straight to its values: [`Location::decode`] and
    /// [`Location::values`] in one step, reading the input once.
    ///
    /// ```
    /// use ridx::*;
    ///
    /// let bytes = Location::default().with_direction(Direction::from_degrees(90.0)?).encode();
    /// assert_eq!(LocationValues::decode(&bytes)?.direction.get(), Some(90.0));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[inline]
    pub fn decode(bytes: &Bytes) -> Result<Self, crate::DecodeError> {
        let actual = get_bits(bytes, field::MESSAGE_TYPE);
        if actual != MESSAGE_TYPE {
            return Err(wrong_type(actual));
        }
        Ok(Self::of(bytes))
    }

    /// [`LocationValues::decode`] into `self`, as `decodeLocationMessage`
    /// fills the caller's struct: a receiver's loop keeps one value and
    /// nothing is moved. On an error `self` is left as it was.
    ///
    /// ```
    /// use ridx::*;
    ///
    /// let mut values = LocationValues::default();
    /// let bytes = Location::default().with_status(Status::AIRBORNE).encode();
    /// values.decode_into(&bytes)?;
    /// assert_eq!(values.status, Status::AIRBORNE);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[inline]
    pub fn decode_into(&mut self, bytes: &Bytes) -> Result<(), crate::DecodeError> {
        let actual = get_bits(bytes, field::MESSAGE_TYPE);
        if actual != MESSAGE_TYPE {
            return Err(wrong_type(actual));
        }
        *self = Self::of(bytes);
        Ok(())
    }

    /// The values of a Location's bytes (its type nibble is not read).
    #[inline(always)]
    fn of(b: &Bytes) -> Self {
        // Byte by byte, as the accessors read: a message just copied into
        // place (a decode's result) is then read back without the wider
        // loads that straddle its stores (a version reading four u64 words
        // ran 2× slower for that store-forwarding stall, and a pack's
        // message loop 1.5×).
        let west = u16::from(get_flag(b, field::EW_DIRECTION));
        let multiplier = u16::from(get_flag(b, field::SPEED_MULT));
        // Direction as raw + 180·W in integers, then one exact conversion.
        let direction = u16::from(get_u8(b, field::DIRECTION)) + 180 * west;
        // Ground speed in quarter metres per second, exactly: raw, or
        // 3·raw + 255 with the multiplier (raw·0.75 + 63.75 = (3·raw + 255)/4),
        // so both of the reference's branches are one conversion and one
        // exact multiplication.
        let speed = u16::from(get_u8(b, field::SPEED_HORIZONTAL));
        let quarters = speed + multiplier * (2 * speed + 255);
        let altitude = |f: FieldSpec| AltitudeReading::new(crate::Altitude::from_raw(get_u16(b, f)).wire_metres());
        let timestamp = get_u16(b, field::TIMESTAMP);
        LocationValues {
            latitude: Angle::from_raw(get_u32(b, field::LATITUDE) as i32).degrees(),
            longitude: Angle::from_raw(get_u32(b, field::LONGITUDE) as i32).degrees(),
            direction: DirectionReading::new(f32::from(direction)),
            speed_horizontal: HorizontalSpeedReading::new(f32::from(quarters) * 0.25),
            speed_vertical: VerticalSpeedReading::new(
                VerticalSpeed::from_raw(get_u8(b, field::SPEED_VERTICAL) as i8).wire_metres_per_second(),
            ),
            altitude_baro: altitude(field::ALTITUDE_BARO),
            altitude_geo: altitude(field::ALTITUDE_GEO),
            height: altitude(field::HEIGHT),
            // The reference's INV_TIMESTAMP is 65535.0, not 6553.5.
            timestamp: match TenthsAfterHour::from_raw(timestamp).seconds() {
                Some(seconds) => TimestampReading::new(seconds),
                None => TimestampReading::UNKNOWN,
            },
            status: Status::from_wire(get_bits(b, field::STATUS)),
            height_type: HeightType::from_wire(get_bits(b, field::HEIGHT_TYPE)),
            horiz_accuracy: HorizontalAccuracy::from_wire(get_bits(b, field::HORIZ_ACCURACY)),
            vert_accuracy: VerticalAccuracy::from_wire(get_bits(b, field::VERT_ACCURACY)),
            baro_accuracy: VerticalAccuracy::from_wire(get_bits(b, field::BARO_ACCURACY)),
            speed_accuracy: SpeedAccuracy::from_wire(get_bits(b, field::SPEED_ACCURACY)),
            ts_accuracy: TimestampAccuracy::from_wire(get_bits(b, field::TS_ACCURACY)),
        }
    }
}

/// `0 ≤ x ≤ max` for a positive `max`, from the bits: positive binary32
/// values order as their bit patterns, and every other one (a negative
/// value, −0 included, or a NaN) has the sign bit or lies above +∞.
#[inline(always)]
fn below(x: f32, max: f32) -> bool {
    x.to_bits() <= max.to_bits()
}

// `from_values` tests each range as `below(x, end)` (`below(|v|, end)` for
// vertical speed, `below(m + 1000, end + 1000)` for an altitude): the ranges
// must start where those tests assume.
const _: () = assert!(
    *Direction::RANGE.start() == 0.0
        && *HorizontalSpeed::RANGE.start() == 0.0
        && *VerticalSpeed::RANGE.start() == -*VerticalSpeed::RANGE.end()
        && *Altitude::RANGE.start() == -Altitude::OFFSET_METRES
        && *TenthsAfterHour::RANGE.start() == 0.0
);

/// [`LocationValues::decode`]'s refusal, out of line.
#[cold]
#[inline(never)]
fn wrong_type(actual: u8) -> crate::DecodeError {
    crate::DecodeError::WrongType { expected: MESSAGE_TYPE, actual }
}

impl core::fmt::Debug for Location {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Location")
            .field("protocol_version", &self.protocol_version())
            .field("status", &self.status())
            .field("height_type", &self.height_type())
            .field("direction", &self.direction())
            .field("speed_horizontal", &self.speed_horizontal())
            .field("speed_vertical", &self.speed_vertical())
            .field("latitude", &self.latitude())
            .field("longitude", &self.longitude())
            .field("altitude_baro", &self.altitude_baro())
            .field("altitude_geo", &self.altitude_geo())
            .field("height", &self.height())
            .field("horiz_accuracy", &self.horiz_accuracy())
            .field("vert_accuracy", &self.vert_accuracy())
            .field("baro_accuracy", &self.baro_accuracy())
            .field("speed_accuracy", &self.speed_accuracy())
            .field("timestamp", &self.timestamp())
            .field("ts_accuracy", &self.ts_accuracy())
            .field("reserved", &self.reserved())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DecodeError;
    use proptest::prelude::*;

    #[test]
    fn unknown_values_are_typed() {
        let m = Location::default()
            .with_direction(Direction::UNKNOWN)
            .with_speed_horizontal(HorizontalSpeed::UNKNOWN)
            .with_speed_vertical(VerticalSpeed::UNKNOWN)
            .with_altitude_geo(Altitude::UNKNOWN)
            .with_timestamp(TenthsAfterHour::UNKNOWN);
        let back = Location::decode(&m.encode()).unwrap();
        assert_eq!(back.direction().degrees(), None);
        assert_eq!(back.speed_horizontal().metres_per_second(), None);
        assert_eq!(back.speed_vertical().metres_per_second(), None);
        assert_eq!(back.altitude_geo().metres(), None);
        assert_eq!(back.timestamp().seconds(), None);
        assert_eq!(back, m);
    }

    #[test]
    fn wrong_type_is_refused() {
        let mut b = Location::default().encode();
        b[0] = 0x02;
        assert_eq!(Location::decode(&b), Err(DecodeError::WrongType { expected: 1, actual: 0 }));
    }

    #[test]
    fn reserved_bits_are_bounded() {
        assert!(LocationReserved::new(true, 15, 255).is_ok());
        assert!(matches!(
            LocationReserved::new(false, 16, 0),
            Err(EncodeError::OutOfRange { field: "reserved_23", max: 15.0, .. })
        ));
    }

    fn location(mut b: Bytes) -> Location {
        b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
        Location::decode(&b).unwrap()
    }

    /// A binary32 a field accepts: inside its range (its ends and halves
    /// included) or its sentinel.
    fn accepted_f32(min: f32, max: f32, sentinel: f32) -> impl Strategy<Value = f32> {
        prop_oneof![
            6 => min..=max,
            1 => Just(min),
            1 => Just(max),
            1 => Just(sentinel),
            1 => ((min * 2.0) as i32..=(max * 2.0) as i32).prop_map(|n| n as f32 * 0.5),
        ]
    }

    /// Any binary32, near the edges of the fields' ranges often: the ends
    /// and their neighbours, the sentinels, halves, NaN and infinities.
    fn wild_f32() -> impl Strategy<Value = f32> {
        let edges = [0.0f32, 360.0, 361.0, 254.25, 255.0, -62.0, 62.0, 63.0, -1000.0, 31767.5, 3600.0, 65535.0];
        prop_oneof![
            3 => (proptest::sample::select(edges.to_vec()), -3i32..=3)
                .prop_map(|(x, k)| f32::from_bits(x.to_bits().wrapping_add_signed(k))),
            1 => (-4000i32..140_000).prop_map(|n| n as f32 * 0.5),
            1 => prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY), Just(-0.0f32)],
            1 => any::<f32>(),
        ]
    }

    fn wild_f64() -> impl Strategy<Value = f64> {
        prop_oneof![
            (proptest::sample::select(vec![90.0f64, -90.0, 180.0, -180.0]), -3i64..=3)
                .prop_map(|(x, k)| f64::from_bits(x.to_bits().wrapping_add_signed(k))),
            prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
            any::<f64>(),
        ]
    }

    /// Values every field of which is accepted, and in half the cases one
    /// field (of the nine checked) replaced by a wild value.
    fn location_values() -> impl Strategy<Value = LocationValues> {
        let floats = (
            accepted_f32(0.0, 360.0, 361.0),
            accepted_f32(0.0, 254.25, 255.0),
            accepted_f32(-62.0, 62.0, 63.0),
            accepted_f32(-1000.0, 31767.5, -1000.0),
            accepted_f32(-1000.0, 31767.5, -1000.0),
            accepted_f32(-1000.0, 31767.5, -1000.0),
            accepted_f32(0.0, 3600.0, 65535.0),
        );
        let angles = (-90.0f64..=90.0, -180.0f64..=180.0);
        let codes = proptest::array::uniform7(0u8..16);
        let wild = proptest::option::of((0usize..9, wild_f32(), wild_f64()));
        (floats, angles, codes, wild).prop_map(|((d, s, vs, ab, ag, h, t), (lat, lon), c, wild)| {
            let mut v = LocationValues {
                latitude: lat,
                longitude: lon,
                direction: DirectionReading::new(d),
                speed_horizontal: HorizontalSpeedReading::new(s),
                speed_vertical: VerticalSpeedReading::new(vs),
                altitude_baro: AltitudeReading::new(ab),
                altitude_geo: AltitudeReading::new(ag),
                height: AltitudeReading::new(h),
                timestamp: TimestampReading::new(t),
                status: Status::from_wire(c[0]),
                height_type: HeightType::from_wire(c[1]),
                horiz_accuracy: HorizontalAccuracy::from_wire(c[2]),
                vert_accuracy: VerticalAccuracy::from_wire(c[3]),
                baro_accuracy: VerticalAccuracy::from_wire(c[4]),
                speed_accuracy: SpeedAccuracy::from_wire(c[5]),
                ts_accuracy: TimestampAccuracy::from_wire(c[6]),
            };
            match wild {
                Some((0, x, _)) => v.direction = DirectionReading::new(x),
                Some((1, x, _)) => v.speed_horizontal = HorizontalSpeedReading::new(x),
                Some((2, x, _)) => v.speed_vertical = VerticalSpeedReading::new(x),
                Some((3, _, x)) => v.latitude = x,
                Some((4, _, x)) => v.longitude = x,
                Some((5, x, _)) => v.altitude_baro = AltitudeReading::new(x),
                Some((6, x, _)) => v.altitude_geo = AltitudeReading::new(x),
                Some((7, x, _)) => v.height = AltitudeReading::new(x),
                Some((_, x, _)) => v.timestamp = TimestampReading::new(x),
                None => {}
            }
            v
        })
    }

    #[test]
    fn sentinels_encode_as_unknown() {
        let v = LocationValues {
            direction: DirectionReading::UNKNOWN,
            speed_horizontal: HorizontalSpeedReading::UNKNOWN,
            speed_vertical: VerticalSpeedReading::UNKNOWN,
            altitude_geo: AltitudeReading::UNKNOWN,
            timestamp: TimestampReading::UNKNOWN,
            ..LocationValues::default()
        };
        let m = Location::from_values(&v).unwrap();
        assert_eq!(m.direction(), Direction::UNKNOWN);
        assert_eq!(m.speed_horizontal(), HorizontalSpeed::UNKNOWN);
        assert_eq!(m.speed_vertical(), VerticalSpeed::UNKNOWN);
        assert_eq!(m.altitude_geo(), Altitude::UNKNOWN);
        assert_eq!(m.timestamp(), TenthsAfterHour::UNKNOWN);
        assert_eq!(m.values(), v);
        assert_eq!(m.values().timestamp.get(), None);
    }

    #[test]
    fn refusal_names_the_first_field_in_wire_order() {
        let v = LocationValues {
            speed_vertical: VerticalSpeedReading::new(62.5),
            height: AltitudeReading::new(f32::NAN),
            ..LocationValues::default()
        };
        assert!(matches!(
            Location::from_values(&v),
            Err(EncodeError::OutOfRange { field: "speed_vertical", max: 62.0, .. })
        ));
        let v = LocationValues { height: AltitudeReading::new(f32::NAN), ..LocationValues::default() };
        assert_eq!(Location::from_values(&v), Err(EncodeError::NotFinite { field: "height" }));
    }

    proptest! {
        #[test]
        fn decode_encode_is_identity(mut b in proptest::array::uniform25(any::<u8>())) {
            b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
            prop_assert_eq!(Location::decode(&b).unwrap().encode(), b);
        }

        /// `values()` is the per-field accessors, bit for bit: each reading's
        /// value is the accessor's, and its wire form the reference's float.
        #[test]
        fn values_are_the_accessors(b in proptest::array::uniform25(any::<u8>())) {
            let m = location(b);
            let v = m.values();
            let bits = |x: Option<f32>| x.map(f32::to_bits);
            prop_assert_eq!(v.latitude.to_bits(), m.latitude().degrees().to_bits());
            prop_assert_eq!(v.longitude.to_bits(), m.longitude().degrees().to_bits());
            prop_assert_eq!(bits(v.direction.get()), bits(m.direction().degrees()));
            prop_assert_eq!(bits(v.speed_horizontal.get()), bits(m.speed_horizontal().metres_per_second()));
            prop_assert_eq!(bits(v.speed_vertical.get()), bits(m.speed_vertical().metres_per_second()));
            prop_assert_eq!(bits(v.altitude_baro.get()), bits(m.altitude_baro().metres()));
            prop_assert_eq!(bits(v.altitude_geo.get()), bits(m.altitude_geo().metres()));
            prop_assert_eq!(bits(v.height.get()), bits(m.height().metres()));
            prop_assert_eq!(bits(v.timestamp.get()), bits(m.timestamp().seconds()));
            prop_assert_eq!(v.direction.wire().to_bits(), m.direction().wire_degrees().to_bits());
            prop_assert_eq!(v.speed_horizontal.wire().to_bits(), m.speed_horizontal().wire_metres_per_second().to_bits());
            prop_assert_eq!(v.speed_vertical.wire().to_bits(), m.speed_vertical().wire_metres_per_second().to_bits());
            prop_assert_eq!(v.altitude_geo.wire().to_bits(), m.altitude_geo().wire_metres().to_bits());
            prop_assert_eq!(v.timestamp.wire().to_bits(), m.timestamp().seconds().unwrap_or(65535.0).to_bits());
            prop_assert_eq!(
                (v.status, v.height_type, v.horiz_accuracy, v.vert_accuracy),
                (m.status(), m.height_type(), m.horiz_accuracy(), m.vert_accuracy())
            );
            prop_assert_eq!(
                (v.baro_accuracy, v.speed_accuracy, v.ts_accuracy),
                (m.baro_accuracy(), m.speed_accuracy(), m.ts_accuracy())
            );
        }

        /// `from_values` is the nine unit constructors and the setters
        /// (its out-of-line path, which takes every value there): the same
        /// bytes, or the same error, for any values at all.
        #[test]
        fn from_values_is_the_constructors(v in location_values()) {
            prop_assert_eq!(Location::from_values(&v), Location::from_unusual_values(&v));
        }

        /// A decoded Location's values encode back to themselves whenever
        /// they are encodable (decoding is exact, and encoding rounds a
        /// decoded value to itself), but for 360°, which the reference
        /// sends as 0°.
        #[test]
        fn values_round_trip(b in proptest::array::uniform25(any::<u8>())) {
            let mut v = location(b).values();
            if let Ok(back) = Location::from_values(&v) {
                if v.direction.wire() == 360.0 {
                    v.direction = DirectionReading::new(0.0);
                }
                prop_assert_eq!(back.values(), v);
                prop_assert!(back.reserved().is_zero());
            }
        }
        /// Each setter writes its field's bits (the field table's) and no others.
        #[test]
        fn setters_write_only_their_bits(a in proptest::array::uniform25(any::<u8>()), d in proptest::array::uniform25(any::<u8>())) {
            let (a, d) = (location(a), location(d));
            use field::*;
            assert_setter!(a, d, protocol_version / set_protocol_version, [PROTOCOL_VERSION]);
            assert_setter!(a, d, status / set_status, [STATUS]);
            assert_setter!(a, d, height_type / set_height_type, [HEIGHT_TYPE]);
            assert_setter!(a, d, direction / set_direction, [DIRECTION, EW_DIRECTION]);
            assert_setter!(a, d, speed_horizontal / set_speed_horizontal, [SPEED_HORIZONTAL, SPEED_MULT]);
            assert_setter!(a, d, speed_vertical / set_speed_vertical, [SPEED_VERTICAL]);
            assert_setter!(a, d, latitude / set_latitude, [LATITUDE]);
            assert_setter!(a, d, longitude / set_longitude, [LONGITUDE]);
            assert_setter!(a, d, altitude_baro / set_altitude_baro, [ALTITUDE_BARO]);
            assert_setter!(a, d, altitude_geo / set_altitude_geo, [ALTITUDE_GEO]);
            assert_setter!(a, d, height / set_height, [HEIGHT]);
            assert_setter!(a, d, horiz_accuracy / set_horiz_accuracy, [HORIZ_ACCURACY]);
            assert_setter!(a, d, vert_accuracy / set_vert_accuracy, [VERT_ACCURACY]);
            assert_setter!(a, d, baro_accuracy / set_baro_accuracy, [BARO_ACCURACY]);
            assert_setter!(a, d, speed_accuracy / set_speed_accuracy, [SPEED_ACCURACY]);
            assert_setter!(a, d, timestamp / set_timestamp, [TIMESTAMP]);
            assert_setter!(a, d, ts_accuracy / set_ts_accuracy, [TS_ACCURACY]);
            assert_setter!(a, d, reserved / set_reserved, [RESERVED_1, RESERVED_23, RESERVED_24]);
        }
    }
}
