//! Physical values and their wire representations.
//!
//! Each newtype holds the raw wire value, so every value a field can carry
//! (even one the standard calls invalid) decodes and re-encodes unchanged,
//! and a built value encodes infallibly. The constructors from physical units
//! check the ranges the reference encoder checks, plus NaN and infinities,
//! and round exactly as the reference does (`spec/README.md`, "Rounding").

use crate::error::EncodeError;

/// `roundf`: round to nearest, half away from zero, in binary32.
#[inline]
pub(crate) fn round_f32(x: f32) -> f32 {
    // |x| ≥ 2^23 is already an integer (or NaN/inf, never passed here).
    if x.is_nan() || x.abs() >= 8_388_608.0 {
        return x;
    }
    let truncated = x as i32 as f32;
    let fraction = x - truncated; // exact for |x| < 2^23
    if fraction >= 0.5 {
        truncated + 1.0
    } else if fraction <= -0.5 {
        truncated - 1.0
    } else {
        truncated
    }
}

/// `round`: round to nearest, half away from zero, in binary64.
#[inline]
pub(crate) fn round_f64(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= 4_503_599_627_370_496.0 {
        return x;
    }
    let truncated = x as i64 as f64;
    let fraction = x - truncated;
    if fraction >= 0.5 {
        truncated + 1.0
    } else if fraction <= -0.5 {
        truncated - 1.0
    } else {
        truncated
    }
}

fn finite32(field: &'static str, x: f32) -> Result<f32, EncodeError> {
    if x.is_finite() { Ok(x) } else { Err(EncodeError::NotFinite { field }) }
}

fn finite64(field: &'static str, x: f64) -> Result<f64, EncodeError> {
    if x.is_finite() { Ok(x) } else { Err(EncodeError::NotFinite { field }) }
}

fn range_error(field: &'static str, value: f64, min: f64, max: f64, unknown: Option<f64>) -> EncodeError {
    EncodeError::OutOfRange { field, value, min, max, unknown }
}

/// A latitude or longitude in units of 1e-7 degree (signed 32-bit on the wire).
///
/// 0 (with the other coordinate 0) means unknown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Angle(i32);

/// A latitude, 1e-7 degree.
pub type Latitude = Angle;
/// A longitude, 1e-7 degree.
pub type Longitude = Angle;

impl Angle {
    /// Latitude from degrees in [-90, 90]: `round(deg·1e7)` in binary64, as `encodeLatLon`.
    pub fn latitude(field: &'static str, degrees: f64) -> Result<Self, EncodeError> {
        Self::checked(field, degrees, 90.0)
    }

    /// Longitude from degrees in [-180, 180].
    pub fn longitude(field: &'static str, degrees: f64) -> Result<Self, EncodeError> {
        Self::checked(field, degrees, 180.0)
    }

    fn checked(field: &'static str, degrees: f64, limit: f64) -> Result<Self, EncodeError> {
        let degrees = finite64(field, degrees)?;
        if !(-limit..=limit).contains(&degrees) {
            return Err(range_error(field, degrees, -limit, limit, None));
        }
        // |round(180·1e7)| = 1.8e9 < 2^31: no clamp is ever reached.
        Ok(Self(round_f64(degrees * 1e7) as i32))
    }

    /// The raw value, 1e-7 degree.
    pub const fn from_raw(raw: i32) -> Self {
        Self(raw)
    }

    /// The raw value, 1e-7 degree.
    pub const fn raw(self) -> i32 {
        self.0
    }

    /// Degrees, as `decodeLatLon` (`raw / 1e7` in binary64).
    pub fn degrees(self) -> f64 {
        self.0 as f64 / 10_000_000.0
    }
}

/// An altitude, height, area ceiling or floor: `(metres + 1000) / 0.5` as u16.
///
/// Raw 0 is −1000 m, the reference's "invalid/unknown" (`INV_ALT`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Altitude(u16);

impl Altitude {
    /// Unknown (−1000 m on the wire).
    pub const UNKNOWN: Self = Self(0);
    /// Lowest encodable altitude, m (the reference's range check).
    pub const MIN_METRES: f32 = -1000.0;
    /// Highest encodable altitude, m.
    pub const MAX_METRES: f32 = 31767.5;

    /// From metres in [−1000, 31767.5]: `roundf((m + 1000) / 0.5)` in binary32,
    /// as `encodeAltitude`.
    pub fn from_metres(field: &'static str, metres: f32) -> Result<Self, EncodeError> {
        let metres = finite32(field, metres)?;
        if !(Self::MIN_METRES..=Self::MAX_METRES).contains(&metres) {
            return Err(range_error(field, metres as f64, Self::MIN_METRES as f64, Self::MAX_METRES as f64, None));
        }
        let raw = round_f32((metres + 1000.0) / 0.5);
        Ok(Self(raw.clamp(0.0, 65535.0) as u16))
    }

    /// The raw value.
    pub const fn from_raw(raw: u16) -> Self {
        Self(raw)
    }

    /// The raw value.
    pub const fn raw(self) -> u16 {
        self.0
    }

    /// Metres (`raw·0.5 − 1000` in binary32), or `None` when unknown.
    pub fn metres(self) -> Option<f32> {
        if self.0 == 0 { None } else { Some(self.wire_metres()) }
    }

    /// Metres including the sentinel: −1000 when unknown (the reference's float).
    pub fn wire_metres(self) -> f32 {
        self.0 as f32 * 0.5 - 1000.0
    }
}

/// Ground speed: a u8 and the multiplier bit (Location byte 1 bit 0, byte 3).
///
/// Multiplier 0: raw·0.25 m/s (0..63.75); multiplier 1: raw·0.75 + 63.75 m/s.
/// Multiplier 1 with raw 255 is 255 m/s, "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HorizontalSpeed {
    raw: u8,
    multiplier: bool,
}

impl HorizontalSpeed {
    /// Unknown (255 m/s).
    pub const UNKNOWN: Self = Self { raw: 255, multiplier: true };
    /// Highest encodable speed, m/s.
    pub const MAX_METRES_PER_SECOND: f32 = 254.25;

    /// From m/s in [0, 254.25] or exactly 255 (unknown), as `encodeSpeedHorizontal`.
    pub fn from_metres_per_second(metres_per_second: f32) -> Result<Self, EncodeError> {
        const FIELD: &str = "speed_horizontal";
        let speed = finite32(FIELD, metres_per_second)?;
        if speed == 255.0 {
            return Ok(Self::UNKNOWN);
        }
        if !(0.0..=Self::MAX_METRES_PER_SECOND).contains(&speed) {
            return Err(range_error(FIELD, speed as f64, 0.0, 254.25, Some(255.0)));
        }
        // The reference adds 0.5 and truncates here (not roundf); for
        // non-negative values that is half away from zero too, and this
        // reproduces its binary32 arithmetic exactly.
        if speed <= 255.0 * 0.25 {
            Ok(Self { raw: (speed / 0.25 + 0.5) as u8, multiplier: false })
        } else {
            let raw = ((speed - 255.0 * 0.25) / 0.75 + 0.5) as i32;
            Ok(Self { raw: raw.clamp(0, 255) as u8, multiplier: true })
        }
    }

    /// From the raw byte and the multiplier bit.
    pub const fn from_raw(raw: u8, multiplier: bool) -> Self {
        Self { raw, multiplier }
    }

    /// The raw byte.
    pub const fn raw(self) -> u8 {
        self.raw
    }

    /// The multiplier bit.
    pub const fn multiplier(self) -> bool {
        self.multiplier
    }

    /// m/s, or `None` when unknown.
    pub fn metres_per_second(self) -> Option<f32> {
        if self == Self::UNKNOWN { None } else { Some(self.wire_metres_per_second()) }
    }

    /// m/s including the sentinel (255 when unknown), as `decodeSpeedHorizontal`.
    pub fn wire_metres_per_second(self) -> f32 {
        if self.multiplier { self.raw as f32 * 0.75 + 255.0 * 0.25 } else { self.raw as f32 * 0.25 }
    }
}

/// Vertical speed, signed 0.5 m/s steps (Location byte 4). 63 m/s (raw 126)
/// is "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct VerticalSpeed(i8);

impl VerticalSpeed {
    /// Unknown (63 m/s).
    pub const UNKNOWN: Self = Self(126);
    /// Largest encodable magnitude, m/s.
    pub const MAX_METRES_PER_SECOND: f32 = 62.0;

    /// From m/s in [−62, 62] or exactly 63 (unknown): `roundf(v / 0.5)`.
    pub fn from_metres_per_second(metres_per_second: f32) -> Result<Self, EncodeError> {
        const FIELD: &str = "speed_vertical";
        let speed = finite32(FIELD, metres_per_second)?;
        if speed == 63.0 {
            return Ok(Self::UNKNOWN);
        }
        if !(-62.0..=62.0).contains(&speed) {
            return Err(range_error(FIELD, speed as f64, -62.0, 62.0, Some(63.0)));
        }
        Ok(Self(round_f32(speed / 0.5).clamp(-128.0, 127.0) as i8))
    }

    /// From the raw byte.
    pub const fn from_raw(raw: i8) -> Self {
        Self(raw)
    }

    /// The raw byte.
    pub const fn raw(self) -> i8 {
        self.0
    }

    /// m/s, or `None` when unknown.
    pub fn metres_per_second(self) -> Option<f32> {
        if self == Self::UNKNOWN { None } else { Some(self.wire_metres_per_second()) }
    }

    /// m/s including the sentinel.
    pub fn wire_metres_per_second(self) -> f32 {
        self.0 as f32 * 0.5
    }
}

/// Direction of travel over ground, clockwise from true north: a u8 and the
/// east/west bit (Location byte 1 bit 1, byte 2). Value = raw + 180·west.
/// 361° is "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Direction {
    raw: u8,
    west: bool,
}

impl Direction {
    /// Unknown (361°).
    pub const UNKNOWN: Self = Self { raw: 181, west: true };

    /// From degrees in [0, 360] or exactly 361 (unknown), as `encodeDirection`:
    /// `roundf`, 360 → 0, below 180 east, otherwise west with raw = d − 180.
    pub fn from_degrees(degrees: f32) -> Result<Self, EncodeError> {
        const FIELD: &str = "direction";
        let degrees = finite32(FIELD, degrees)?;
        if degrees == 361.0 {
            return Ok(Self::UNKNOWN);
        }
        if !(0.0..=360.0).contains(&degrees) {
            return Err(range_error(FIELD, degrees as f64, 0.0, 360.0, Some(361.0)));
        }
        let mut rounded = round_f32(degrees) as u16;
        if rounded == 360 {
            rounded = 0;
        }
        Ok(if rounded < 180 {
            Self { raw: rounded as u8, west: false }
        } else {
            Self { raw: (rounded - 180) as u8, west: true }
        })
    }

    /// From the raw byte and the E/W bit.
    pub const fn from_raw(raw: u8, west: bool) -> Self {
        Self { raw, west }
    }

    /// The raw byte.
    pub const fn raw(self) -> u8 {
        self.raw
    }

    /// The E/W bit (true: 180° is added).
    pub const fn west(self) -> bool {
        self.west
    }

    /// Degrees, or `None` when unknown. Values above 360 other than 361 can
    /// be on the wire (raw up to 255 with the W bit: 435°); they are returned
    /// as they are, as the reference does.
    pub fn degrees(self) -> Option<f32> {
        if self == Self::UNKNOWN { None } else { Some(self.wire_degrees()) }
    }

    /// Degrees including the sentinel.
    pub fn wire_degrees(self) -> f32 {
        self.raw as f32 + if self.west { 180.0 } else { 0.0 }
    }
}

/// Time of the Location fix, tenths of a second after the full hour (u16).
/// 0xFFFF is "unknown".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct TenthsAfterHour(u16);

impl TenthsAfterHour {
    /// Unknown (0xFFFF, 65535 s in the reference's float).
    pub const UNKNOWN: Self = Self(0xFFFF);

    /// From seconds in [0, 3600] or exactly 65535 (unknown): `roundf(s·10)`.
    pub fn from_seconds(seconds: f32) -> Result<Self, EncodeError> {
        const FIELD: &str = "timestamp";
        let seconds = finite32(FIELD, seconds)?;
        if seconds == 65535.0 {
            return Ok(Self::UNKNOWN);
        }
        if !(0.0..=3600.0).contains(&seconds) {
            return Err(range_error(FIELD, seconds as f64, 0.0, 3600.0, Some(65535.0)));
        }
        Ok(Self(round_f32(seconds * 10.0).clamp(0.0, 36000.0) as u16))
    }

    /// From the raw value.
    pub const fn from_raw(raw: u16) -> Self {
        Self(raw)
    }

    /// The raw value.
    pub const fn raw(self) -> u16 {
        self.0
    }

    /// Seconds after the hour, or `None` when unknown. Raw values above 36000
    /// are returned as they are (`raw / 10`), as the reference does.
    pub fn seconds(self) -> Option<f32> {
        if self == Self::UNKNOWN { None } else { Some(self.0 as f32 / 10.0) }
    }
}

/// Operating area radius, 10 m steps (System byte 12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct AreaRadius(u8);

impl AreaRadius {
    /// Largest encodable radius, m.
    pub const MAX_METRES: u32 = 2550;

    /// From whole metres ≤ 2550: `radius / 10` with integer division, as
    /// `encodeAreaRadius` (2549 → 2540 m).
    pub fn from_metres(metres: u32) -> Result<Self, EncodeError> {
        if metres > Self::MAX_METRES {
            return Err(range_error("area_radius", metres as f64, 0.0, 2550.0, None));
        }
        Ok(Self((metres / 10) as u8))
    }

    /// From the raw byte.
    pub const fn from_raw(raw: u8) -> Self {
        Self(raw)
    }

    /// The raw byte.
    pub const fn raw(self) -> u8 {
        self.0
    }

    /// Metres.
    pub const fn metres(self) -> u16 {
        self.0 as u16 * 10
    }
}

/// Seconds since 2019-01-01 00:00:00 UTC (System and Authentication timestamps).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, PartialOrd, Ord)]
pub struct Since2019(pub u32);

impl Since2019 {
    /// Unix time of 2019-01-01 00:00:00 UTC.
    pub const EPOCH_UNIX: u64 = 1_546_300_800;

    /// Seconds since the Unix epoch.
    pub const fn unix_seconds(self) -> u64 {
        self.0 as u64 + Self::EPOCH_UNIX
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn rounding_is_half_away_from_zero() {
        assert_eq!(round_f32(0.5), 1.0);
        assert_eq!(round_f32(-0.5), -1.0);
        assert_eq!(round_f32(1.4999999), 1.0);
        assert_eq!(round_f32(2.5), 3.0);
        assert_eq!(round_f64(0.5), 1.0);
        assert_eq!(round_f64(-1.5), -2.0);
        assert_eq!(round_f64(0.49999999999999994), 0.0);
        assert_eq!(round_f64(-2.5), -3.0);
    }

    #[test]
    fn reference_examples() {
        // Each line is an example from the reference vectors' README.
        assert_eq!(Angle::latitude("latitude", 5e-8).unwrap().raw(), 1);
        assert_eq!(Angle::latitude("latitude", -1.5e-7).unwrap().raw(), -2);
        for (metres, back) in [(100.3, 100.5), (100.2, 100.0), (-0.1, 0.0), (31767.4, 31767.5)] {
            assert_eq!(Altitude::from_metres("height", metres).unwrap().wire_metres(), back);
        }
        assert_eq!(HorizontalSpeed::from_metres_per_second(255.0).unwrap(), HorizontalSpeed::from_raw(255, true));
        assert_eq!(HorizontalSpeed::from_metres_per_second(254.25).unwrap(), HorizontalSpeed::from_raw(254, true));
        let just_above = HorizontalSpeed::from_metres_per_second(64.0).unwrap();
        assert_eq!((just_above.raw(), just_above.multiplier()), (0, true));
        assert_eq!(just_above.wire_metres_per_second(), 63.75);
        assert_eq!(VerticalSpeed::from_metres_per_second(1.3).unwrap().wire_metres_per_second(), 1.5);
        assert_eq!(VerticalSpeed::from_metres_per_second(-1.3).unwrap().wire_metres_per_second(), -1.5);
        assert_eq!(VerticalSpeed::from_metres_per_second(0.2).unwrap().wire_metres_per_second(), 0.0);
        assert_eq!(VerticalSpeed::from_metres_per_second(63.0).unwrap().raw(), 126);
        assert_eq!(Direction::from_degrees(360.0).unwrap(), Direction::from_raw(0, false));
        assert_eq!(Direction::from_degrees(359.5).unwrap(), Direction::from_raw(0, false));
        assert_eq!(Direction::from_degrees(179.5).unwrap(), Direction::from_raw(0, true));
        assert_eq!(Direction::from_degrees(361.0).unwrap(), Direction::from_raw(181, true));
        assert_eq!(Direction::from_raw(255, true).wire_degrees(), 435.0);
        assert_eq!(TenthsAfterHour::from_seconds(3599.95).unwrap().raw(), 36000);
        assert_eq!(TenthsAfterHour::from_seconds(0.05).unwrap().raw(), 1);
        assert_eq!(TenthsAfterHour::from_raw(65534).seconds(), Some(6553.4));
        assert_eq!(AreaRadius::from_metres(2549).unwrap().metres(), 2540);
    }

    #[test]
    fn refusals_name_the_field() {
        let e = Direction::from_degrees(360.5).unwrap_err();
        assert_eq!(e.field(), Some("direction"));
        assert!(matches!(
            Altitude::from_metres("altitude_geo", f32::NAN),
            Err(EncodeError::NotFinite { field: "altitude_geo" })
        ));
        assert!(HorizontalSpeed::from_metres_per_second(254.5).is_err());
        assert!(VerticalSpeed::from_metres_per_second(62.5).is_err());
        assert!(TenthsAfterHour::from_seconds(3600.5).is_err());
        assert!(Angle::longitude("longitude", 180.000001).is_err());
        assert!(AreaRadius::from_metres(2551).is_err());
    }

    proptest! {
        #[test]
        fn round_f32_matches_std(x in -1.0e7f32..1.0e7) {
            prop_assert_eq!(round_f32(x), x.round());
        }

        #[test]
        fn round_f64_matches_std(x in -1.0e12f64..1.0e12) {
            prop_assert_eq!(round_f64(x), x.round());
        }

        #[test]
        fn altitude_within_half_step(m in -1000.0f32..=31767.5) {
            let a = Altitude::from_metres("altitude_geo", m).unwrap();
            prop_assert!((a.wire_metres() - m).abs() <= 0.25 + m.abs() * 1e-6);
        }

        #[test]
        fn speed_within_step(s in 0.0f32..=254.25) {
            let v = HorizontalSpeed::from_metres_per_second(s).unwrap();
            let step = if s <= 63.75 { 0.125 } else { 0.375 };
            prop_assert!((v.wire_metres_per_second() - s).abs() <= step + 1e-4);
        }
    }
}
