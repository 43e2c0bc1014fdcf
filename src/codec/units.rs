//! Physical values and their wire representations.
//!
//! Each newtype holds the raw wire value, so every value a field can carry
//! (even one the standard calls invalid) decodes and re-encodes unchanged,
//! and a built value encodes infallibly. The constructors from physical units
//! check the ranges the reference encoder checks, plus NaN and infinities,
//! and round exactly as the reference does (`spec/README.md`, "Rounding").

use core::ops::RangeInclusive;

use crate::error::EncodeError;

// `roundf` in two forms, the same function (tests hold both equal to
// `f32::round`): where a float-to-integer conversion saturates in hardware
// (Arm: one `vcvt`), truncate and look at the fraction; elsewhere (x86, where
// Rust's saturating `as` costs a compare and two selects) add a magic number.

/// `roundf` of `x` as an integer: to nearest, half away from zero, for
/// |x| < 2^22 (every caller's range check bounds it far below). Single
/// precision only, so a Cortex-M4F does it in its FPU.
#[inline(always)]
pub(crate) fn round_f32(x: f32) -> i32 {
    if cfg!(target_arch = "arm") { round_f32_truncating(x) } else { round_f32_magic(x) }
}

/// [`round_f32`] of an `x` the caller has checked is in [0, 2^23) (one
/// comparison fewer).
#[inline(always)]
pub(crate) fn round_nonnegative_f32(x: f32) -> i32 {
    if cfg!(target_arch = "arm") { round_nonnegative_f32_truncating(x) } else { round_nonnegative_f32_magic(x) }
}

/// ½ − 2⁻²⁵: the one binary32 y ≥ 0 where `trunc(y + ½)` (the sum in
/// binary32) is not `roundf(y)`: the sum rounds up to 1.
pub(crate) const BELOW_HALF: u32 = 0x3EFF_FFFF;

/// 2^23: added to a binary32 in [0, 2^23), it leaves the value rounded to an
/// integer (ties to even, the FPU's default mode) in the low significand bits.
const ROUNDING_F32: f32 = 8_388_608.0;

/// Half away from zero is the sign of `x` times the magnitude rounded half
/// up: [`round_nonnegative_f32_magic`] of |x| (|x| < 2^22 < 2^23), then the
/// sign put back with two integer operations. No float-to-integer
/// conversion, and one tie test instead of one per sign.
#[inline(always)]
fn round_f32_magic(x: f32) -> i32 {
    let magnitude = round_nonnegative_f32_magic(x.abs());
    let negative = (x.to_bits() as i32) >> 31; // 0, or −1 for a negative x (−0 too: 0 either way)
    (magnitude ^ negative) - negative
}

/// [`round_f32_magic`] for x in [0, 2^23): a tie is rounded down to even or already up.
#[inline(always)]
fn round_nonnegative_f32_magic(x: f32) -> i32 {
    let shifted = x + ROUNDING_F32;
    let nearest_even = shifted.to_bits() as i32 - ROUNDING_F32.to_bits() as i32;
    nearest_even + (x - (shifted - ROUNDING_F32) == 0.5) as i32
}

/// The integer part is exact, and so is the fraction `x − trunc(x)`; a
/// fraction of ½ or more moves one away from zero.
#[inline(always)]
fn round_f32_truncating(x: f32) -> i32 {
    let truncated = x as i32;
    let fraction = x - truncated as f32;
    truncated + (fraction >= 0.5) as i32 - (fraction <= -0.5) as i32
}

/// [`round_f32_truncating`] for x ≥ 0.
#[inline(always)]
fn round_nonnegative_f32_truncating(x: f32) -> i32 {
    let truncated = x as i32;
    truncated + (x - truncated as f32 >= 0.5) as i32
}

/// `round` (binary64, half away from zero) of `x` as an integer, for
/// |x| < 2^31 (a caller's range check ensures it). On Arm from the bits with
/// integer operations (a Cortex-M4F has no double-precision unit: no
/// soft-float add or compare is linked); elsewhere with the magic-number add
/// of [`round_f32_magic`] in binary64 (fewer instructions there). Tests hold
/// both equal to `f64::round`.
#[inline(always)]
pub(crate) fn round_f64(x: f64) -> i32 {
    if cfg!(target_arch = "arm") { round_f64_from_bits(x) } else { round_f64_magic(x) }
}

/// [`round_f32_magic`] in binary64: the magnitude rounded half up with the
/// 2^52 add (|x| < 2^31 ≪ 2^52), then the sign put back.
#[inline(always)]
fn round_f64_magic(x: f64) -> i32 {
    const MAGIC: f64 = 4_503_599_627_370_496.0; // 2^52
    let magnitude = x.abs();
    let shifted = magnitude + MAGIC;
    let nearest_even = (shifted.to_bits() - MAGIC.to_bits()) as i32;
    let magnitude = nearest_even + (magnitude - (shifted - MAGIC) == 0.5) as i32;
    let negative = ((x.to_bits() as i64) >> 63) as i32;
    (magnitude ^ negative) - negative
}

/// [`round_f64`] from the bits alone: integer shifts and one add, no floating
/// point (a Cortex-M4F has no double-precision unit; this spares it the
/// soft-float conversion and comparison routines).
///
/// |x| = m·2^(e−52) with the 53-bit significand m; adding half of the last
/// kept bit and shifting it out is floor(|x| + ½), the magnitude rounded half
/// away from zero. |x| < 2^31 gives e ≤ 30, so the shift is ≥ 22 (a caller's
/// range check ensures it); it is capped at 63, where every |x| < ½ (zero
/// included) gives 0.
#[inline(always)]
fn round_f64_from_bits(x: f64) -> i32 {
    const SIGNIFICAND: u64 = (1 << 52) - 1;
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7FF) as i32 - 1023;
    let significand = (bits & SIGNIFICAND) | (1 << 52);
    let shift = (52 - exponent).min(63) as u32;
    let magnitude = ((significand + (1 << (shift - 1))) >> shift) as i32;
    if bits >> 63 != 0 { -magnitude } else { magnitude }
}

/// |x| ≤ `limit` (a positive finite constant) from the bits: positive
/// binary64 values order as their bit patterns, and a NaN's or an
/// infinity's magnitude bits are above every finite value's.
#[inline(always)]
fn within_f64(x: f64, limit: f64) -> bool {
    x.to_bits() & !(1 << 63) <= limit.to_bits()
}

/// True unless `x` is NaN or infinite, from the bits (no float comparison).
fn is_finite_f64(x: f64) -> bool {
    const EXPONENT: u64 = 0x7FF << 52;
    x.to_bits() & EXPONENT != EXPONENT
}

/// `x` as binary64, exactly (as `x as f64`), built from its bits: the
/// refusals carry f64 values, and this keeps the soft-float `__aeabi_f2d`
/// out of a Cortex-M4F image (tests hold it equal to `as f64` for every
/// exponent, subnormals included).
fn widen(x: f32) -> f64 {
    let bits = x.to_bits();
    let sign = u64::from(bits >> 31) << 63;
    let exponent = (bits >> 23) & 0xFF;
    let fraction = u64::from(bits & 0x7F_FFFF);
    let magnitude = match exponent {
        0 if fraction == 0 => 0,
        // Subnormal: fraction·2^−149; its top bit p becomes the implicit one.
        0 => {
            let top = 63 - fraction.leading_zeros();
            let exponent = u64::from(top) + 1023 - 149;
            (exponent << 52) | ((fraction << (52 - top)) & ((1 << 52) - 1))
        }
        0xFF => (0x7FF << 52) | (fraction << 29),
        _ => ((u64::from(exponent) + 1023 - 127) << 52) | (fraction << 29),
    };
    f64::from_bits(sign | magnitude)
}

/// The refusal of a binary32 `x` outside [`min`, `max`] (NaN and infinities
/// included): `NotFinite` or `OutOfRange`. Out of line and cold, so each
/// constructor's checked path is one range test.
#[cold]
#[inline(never)]
fn refused_f32(field: &'static str, x: f32, min: f32, max: f32, unknown: Option<f32>) -> EncodeError {
    if x.is_finite() {
        EncodeError::OutOfRange {
            field,
            value: widen(x),
            min: widen(min),
            max: widen(max),
            unknown: unknown.map(widen),
        }
    } else {
        EncodeError::NotFinite { field }
    }
}

/// Outside the range: `Ok` for exactly the field's "unknown" sentinel,
/// else [`refused_f32`]. One cold function for every constructor that has
/// a sentinel (a firmware image carries it once).
#[cold]
#[inline(never)]
fn unknown_or_refused(field: &'static str, x: f32, min: f32, max: f32, unknown: f32) -> Result<(), EncodeError> {
    if x == unknown { Ok(()) } else { Err(refused_f32(field, x, min, max, Some(unknown))) }
}

/// [`refused_f32`] for a binary64 latitude or longitude.
#[cold]
#[inline(never)]
fn refused_f64(field: &'static str, x: f64, limit: f64) -> EncodeError {
    if is_finite_f64(x) {
        EncodeError::OutOfRange { field, value: x, min: -limit, max: limit, unknown: None }
    } else {
        EncodeError::NotFinite { field }
    }
}

fn range_error(field: &'static str, value: f64, min: f64, max: f64, unknown: Option<f64>) -> EncodeError {
    EncodeError::OutOfRange { field, value, min, max, unknown }
}

/// A physical value as the reference's decoder gives it: a binary32 that is
/// the field's "unknown" sentinel when the aircraft did not know the value
/// (361° for direction, 255 m/s for ground speed, 63 m/s for vertical speed,
/// −1000 m for an altitude, 65535 s for the timestamp), whose bit pattern is
/// `UNKNOWN_BITS`.
///
/// It is `Option<f32>` in the four bytes of the reference's `float`: the
/// sentinel is tested when the value is read ([`Reading::get`]), not when
/// it is decoded, so a decode is the reference's arithmetic and nothing more,
/// and a struct of readings is stored with a few wide writes. No decoded
/// value but the unknown one equals its field's sentinel (each sentinel is
/// one wire value's image, and distinct wire values give distinct floats).
/// When encoding, the sentinel is read as "unknown", as the reference's
/// encoder does, and every other value, NaN included, is range-checked.
///
/// ```
/// use ridx::*;
///
/// let known = DirectionReading::new(271.0);
/// assert_eq!(known.get(), Some(271.0));
/// assert_eq!(DirectionReading::UNKNOWN.get(), None);
/// assert_eq!(DirectionReading::UNKNOWN.wire(), 361.0); // the reference's float
/// assert_eq!(DirectionReading::from(None::<f32>), DirectionReading::UNKNOWN);
/// ```
#[derive(Clone, Copy, PartialEq)]
#[repr(transparent)]
pub struct Reading<const UNKNOWN_BITS: u32>(f32);

/// Direction over ground, degrees; 361 is unknown.
pub type DirectionReading = Reading<{ f32::to_bits(361.0) }>;
/// Ground speed, m/s; 255 is unknown.
pub type HorizontalSpeedReading = Reading<{ f32::to_bits(255.0) }>;
/// Vertical speed, m/s, up positive; 63 is unknown.
pub type VerticalSpeedReading = Reading<{ f32::to_bits(63.0) }>;
/// An altitude or height, m; −1000 is unknown.
pub type AltitudeReading = Reading<{ f32::to_bits(-1000.0) }>;
/// Seconds after the hour; 65535 is unknown (the reference's `INV_TIMESTAMP`).
pub type TimestampReading = Reading<{ f32::to_bits(65535.0) }>;

impl<const UNKNOWN_BITS: u32> Reading<UNKNOWN_BITS> {
    /// The field's "unknown": its sentinel.
    pub const UNKNOWN: Self = Self(f32::from_bits(UNKNOWN_BITS));

    /// A value as it is (an encoder range-checks it; the sentinel is "unknown").
    #[inline(always)]
    pub const fn new(value: f32) -> Self {
        Self(value)
    }

    /// The value, or `None` for the field's sentinel.
    #[inline(always)]
    pub fn get(self) -> Option<f32> {
        (self.0.to_bits() != UNKNOWN_BITS).then_some(self.0)
    }

    /// True unless the value is the field's sentinel.
    #[inline(always)]
    pub fn is_known(self) -> bool {
        self.0.to_bits() != UNKNOWN_BITS
    }

    /// The value including the sentinel: the reference's `float`.
    #[inline(always)]
    pub const fn wire(self) -> f32 {
        self.0
    }
}

impl<const UNKNOWN_BITS: u32> From<Option<f32>> for Reading<UNKNOWN_BITS> {
    fn from(value: Option<f32>) -> Self {
        value.map_or(Self::UNKNOWN, Self)
    }
}

impl<const UNKNOWN_BITS: u32> From<Reading<UNKNOWN_BITS>> for Option<f32> {
    fn from(reading: Reading<UNKNOWN_BITS>) -> Self {
        reading.get()
    }
}

impl<const UNKNOWN_BITS: u32> core::fmt::Debug for Reading<UNKNOWN_BITS> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.get() {
            Some(value) => value.fmt(f),
            None => f.write_str("unknown"),
        }
    }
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
    #[inline]
    pub fn latitude(field: &'static str, degrees: f64) -> Result<Self, EncodeError> {
        Self::checked(field, degrees, 90.0)
    }

    /// Longitude from degrees in [-180, 180].
    #[inline]
    pub fn longitude(field: &'static str, degrees: f64) -> Result<Self, EncodeError> {
        Self::checked(field, degrees, 180.0)
    }

    #[inline(always)]
    fn checked(field: &'static str, degrees: f64, limit: f64) -> Result<Self, EncodeError> {
        // One test refuses NaN, infinities and values outside ±limit.
        if !within_f64(degrees, limit) {
            return Err(refused_f64(field, degrees, limit));
        }
        Ok(Self::from_in_range(degrees))
    }

    /// True for what [`Angle::latitude`] accepts: |degrees| ≤ 90.
    #[inline(always)]
    pub(crate) fn encodable_latitude(degrees: f64) -> bool {
        within_f64(degrees, 90.0)
    }

    /// True for what [`Angle::longitude`] accepts: |degrees| ≤ 180.
    #[inline(always)]
    pub(crate) fn encodable_longitude(degrees: f64) -> bool {
        within_f64(degrees, 180.0)
    }

    /// The constructors' value of degrees they accept.
    #[inline(always)]
    pub(crate) fn from_in_range(degrees: f64) -> Self {
        // |round(180·1e7)| = 1.8e9 < 2^31: no clamp is ever reached.
        Self(round_f64(degrees * 1e7))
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
    #[inline]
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
    #[inline]
    pub fn from_metres(field: &'static str, metres: f32) -> Result<Self, EncodeError> {
        // NaN fails the range test too; the refusal says which it was.
        if !Self::RANGE.contains(&metres) {
            return Err(refused_f32(field, metres, Self::MIN_METRES, Self::MAX_METRES, None));
        }
        Ok(Self::from_in_range(metres))
    }

    /// The range [`Altitude::from_metres`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = Self::MIN_METRES..=Self::MAX_METRES;

    /// [`Altitude::from_metres`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(metres: f32) -> Self {
        // y = (m + 1000) / 0.5 is in [0, 65535] (the reference's clamp is
        // never reached; / 0.5 is exact), and roundf(y) = trunc(y + ½) with
        // the sum in binary32: the sum is exact, or rounds without crossing
        // an integer, for every y ≥ 0 but ½ − 2⁻²⁵, and that y is not an
        // altitude's (m + 1000 is a multiple of 2⁻¹⁵ here). One add and a
        // conversion instead of the magic-number rounding and its tie test;
        // `altitude_rounding_is_roundf` holds it at every float near −1000
        // and at every half step.
        Self::from_offset_metres(metres + Self::OFFSET_METRES)
    }

    /// [`Altitude::from_in_range`] of `m + 1000` (in [0, 32767.5]).
    #[inline(always)]
    pub(crate) fn from_offset_metres(offset: f32) -> Self {
        Self((offset / 0.5 + 0.5) as u16)
    }

    /// `m + 1000`: the metres above the lowest encodable altitude.
    pub(crate) const OFFSET_METRES: f32 = -Self::MIN_METRES;

    /// The raw value.
    pub const fn from_raw(raw: u16) -> Self {
        Self(raw)
    }

    /// The raw value.
    pub const fn raw(self) -> u16 {
        self.0
    }

    /// Metres (`raw·0.5 − 1000` in binary32), or `None` when unknown.
    #[inline]
    pub fn metres(self) -> Option<f32> {
        if self.0 == 0 { None } else { Some(self.wire_metres()) }
    }

    /// Metres including the sentinel: −1000 when unknown (the reference's float).
    #[inline]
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
    #[inline]
    pub fn from_metres_per_second(metres_per_second: f32) -> Result<Self, EncodeError> {
        let speed = metres_per_second;
        if !Self::RANGE.contains(&speed) {
            return Self::outside_range(speed);
        }
        Ok(Self::from_in_range(speed))
    }

    /// The range [`HorizontalSpeed::from_metres_per_second`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = 0.0..=Self::MAX_METRES_PER_SECOND;

    /// [`HorizontalSpeed::from_metres_per_second`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(speed: f32) -> Self {
        // The reference adds 0.5 and truncates here (not roundf); for
        // non-negative values that is half away from zero too, and this
        // reproduces its binary32 arithmetic exactly.
        if speed <= 255.0 * 0.25 {
            Self { raw: (speed / 0.25 + 0.5) as u8, multiplier: false }
        } else {
            // The reference divides by 0.75; multiplying by 4/3 gives the
            // same raw byte for every binary32 in (63.75, 254.25] (a test
            // tries all 16.7 million) at a fraction of a division's cost.
            // At most 254, so no clamp.
            Self { raw: ((speed - 255.0 * 0.25) * (4.0 / 3.0) + 0.5) as u8, multiplier: true }
        }
    }

    /// `from_metres_per_second` outside [0, 254.25]: the sentinel 255 or a refusal.
    #[inline(always)]
    fn outside_range(speed: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("speed_horizontal", speed, 0.0, Self::MAX_METRES_PER_SECOND, 255.0).map(|()| Self::UNKNOWN)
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
    #[inline]
    pub fn metres_per_second(self) -> Option<f32> {
        // One test of the raw byte and the bit together, no branch on either.
        let unknown = (self.raw == Self::UNKNOWN.raw) & self.multiplier;
        (!unknown).then_some(self.wire_metres_per_second())
    }

    /// m/s including the sentinel (255 when unknown), as `decodeSpeedHorizontal`.
    #[inline]
    pub fn wire_metres_per_second(self) -> f32 {
        // Both branches of the reference as one: `raw·0.25 + 0` is `raw·0.25`
        // exactly (a non-negative binary32 plus +0 is itself), so a selected
        // scale and offset give its binary32 results without a branch.
        let (scale, offset) = Self::scale_and_offset(self.multiplier);
        self.raw as f32 * scale + offset
    }

    /// m/s = raw·scale + offset, by the multiplier bit.
    #[inline(always)]
    pub(crate) const fn scale_and_offset(multiplier: bool) -> (f32, f32) {
        if multiplier { (0.75, 255.0 * 0.25) } else { (0.25, 0.0) }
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
    #[inline]
    pub fn from_metres_per_second(metres_per_second: f32) -> Result<Self, EncodeError> {
        let speed = metres_per_second;
        if !Self::RANGE.contains(&speed) {
            return Self::outside_range(speed);
        }
        Ok(Self::from_in_range(speed))
    }

    /// The range [`VerticalSpeed::from_metres_per_second`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = -Self::MAX_METRES_PER_SECOND..=Self::MAX_METRES_PER_SECOND;

    /// [`VerticalSpeed::from_metres_per_second`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(speed: f32) -> Self {
        // |v / 0.5| ≤ 124 (exact): the reference's clamp to i8 is never reached.
        Self(round_f32(speed / 0.5) as i8)
    }

    /// `from_metres_per_second` outside [−62, 62]: the sentinel 63 or a refusal.
    #[inline(always)]
    fn outside_range(speed: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("speed_vertical", speed, -62.0, 62.0, 63.0).map(|()| Self::UNKNOWN)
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
    #[inline]
    pub fn metres_per_second(self) -> Option<f32> {
        if self == Self::UNKNOWN { None } else { Some(self.wire_metres_per_second()) }
    }

    /// m/s including the sentinel.
    #[inline]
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
    #[inline]
    pub fn from_degrees(degrees: f32) -> Result<Self, EncodeError> {
        if !Self::RANGE.contains(&degrees) {
            return Self::outside_range(degrees);
        }
        Ok(Self::from_in_range(degrees))
    }

    /// The range [`Direction::from_degrees`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = 0.0..=360.0;

    /// [`Direction::from_degrees`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(degrees: f32) -> Self {
        // 0..=360, then 360 → 0; no branch: selects the compiler turns into
        // conditional moves.
        // roundf(d) = trunc(d + ½) for d ≥ 0, the sum in binary32, but at
        // d = ½ − 2⁻²⁵, whose sum rounds up to 1 (see `altitude_rounding_is_roundf`'s
        // argument in `Altitude::from_in_range`).
        let rounded = i32::from((degrees + 0.5) as u16) - i32::from(degrees.to_bits() == BELOW_HALF);
        let rounded = if rounded == 360 { 0 } else { rounded };
        let west = rounded >= 180;
        Self { raw: (rounded - if west { 180 } else { 0 }) as u8, west }
    }

    /// `from_degrees` outside [0, 360]: the sentinel 361 or a refusal.
    #[inline(always)]
    fn outside_range(degrees: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("direction", degrees, 0.0, 360.0, 361.0).map(|()| Self::UNKNOWN)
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
    #[inline]
    pub fn degrees(self) -> Option<f32> {
        // 361 is raw 181 with the W bit and nothing else: one integer test.
        let degrees = self.wire_integer_degrees();
        (degrees != 361).then_some(degrees as f32)
    }

    /// raw + 180·W.
    #[inline(always)]
    const fn wire_integer_degrees(self) -> u16 {
        self.raw as u16 + 180 * self.west as u16
    }

    /// Degrees including the sentinel.
    #[inline]
    pub fn wire_degrees(self) -> f32 {
        // raw + 180·W in integers, then one conversion: the same binary32 as
        // the reference's float addition (both are exact below 2^24).
        self.wire_integer_degrees() as f32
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
    #[inline]
    pub fn from_seconds(seconds: f32) -> Result<Self, EncodeError> {
        if !Self::RANGE.contains(&seconds) {
            return Self::outside_range(seconds);
        }
        Ok(Self::from_in_range(seconds))
    }

    /// The range [`TenthsAfterHour::from_seconds`] accepts (besides its sentinel).
    pub(crate) const RANGE: RangeInclusive<f32> = 0.0..=3600.0;

    /// [`TenthsAfterHour::from_seconds`] of a value in [`Self::RANGE`].
    #[inline(always)]
    pub(crate) fn from_in_range(seconds: f32) -> Self {
        // s·10 ≤ 36000 (rounding is monotonic and 36000 is exact): the
        // reference's clamp is never reached.
        Self(round_nonnegative_f32(seconds * 10.0) as u16)
    }

    /// `from_seconds` outside [0, 3600]: the sentinel 65535 or a refusal.
    #[inline(always)]
    fn outside_range(seconds: f32) -> Result<Self, EncodeError> {
        unknown_or_refused("timestamp", seconds, 0.0, 3600.0, 65535.0).map(|()| Self::UNKNOWN)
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
    #[inline]
    pub fn seconds(self) -> Option<f32> {
        // Off Arm the reference's division itself: one `divss`, which runs
        // beside the rest (on a Cortex-M4F a `vdiv.f32` is 14 cycles and
        // the table form below is cheaper).
        let seconds = if cfg!(target_arch = "arm") { tenths_to_seconds(self.0) } else { self.0 as f32 / 10.0 };
        (self != Self::UNKNOWN).then_some(seconds)
    }
}

/// `raw / 10.0f` in binary32 without the division: whole seconds plus the
/// tenths' own binary32 value. A test holds it equal to the division for
/// every u16; the integer division by 10 is a multiply and a shift.
#[inline(always)]
fn tenths_to_seconds(raw: u16) -> f32 {
    /// `t / 10.0f` for t in 0..10.
    const TENTHS: [f32; 10] = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];
    let (whole, tenths) = (raw / 10, usize::from(raw % 10));
    whole as f32 + TENTHS.get(tenths).copied().unwrap_or(0.0)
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
        assert_eq!(round_f32(0.5), 1);
        assert_eq!(round_f32(-0.5), -1);
        assert_eq!(round_f32(1.4999999), 1);
        assert_eq!(round_f32(2.5), 3);
        assert_eq!(round_f32(0.49999997), 0);
        assert_eq!(round_nonnegative_f32(0.49999997), 0);
        for round in [round_nonnegative_f32_magic, round_nonnegative_f32_truncating] {
            assert_eq!(round(0.49999997), 0);
            assert_eq!(round(8_388_607.5), 8_388_608);
        }
        for round in [round_f32_magic, round_f32_truncating] {
            assert_eq!(round(-4_194_303.5), -4_194_304);
            assert_eq!(round(-2.5), -3);
            assert_eq!(round(3.5), 4);
        }
        for round in [round_f64_magic, round_f64_from_bits] {
            assert_eq!(round(0.5), 1);
            assert_eq!(round(-1.5), -2);
            assert_eq!(round(0.49999999999999994), 0);
            assert_eq!(round(-2.5), -3);
            assert_eq!(round(3.5), 4);
            assert_eq!(round(0.0), 0);
            assert_eq!(round(-0.0), 0);
            assert_eq!(round(1.8e9), 1_800_000_000);
            assert_eq!(round(-1_799_999_999.5), -1_800_000_000);
            assert_eq!(round(f64::MIN_POSITIVE), 0);
        }
    }

    /// The signed roundings against `round` at every half-integer of
    /// magnitude below 2^20 and the two binary32 / binary64 neighbours on
    /// each side (where a rounding can go wrong), both signs.
    #[test]
    fn signed_rounding_at_every_half_below_2_20() {
        for n in 0..1i32 << 20 {
            for sign in [1.0f32, -1.0] {
                let half = sign * (n as f32 + 0.5);
                for ulps in -2i32..=2 {
                    let x = f32::from_bits((half.to_bits() as i32 + ulps) as u32);
                    assert_eq!(round_f32_magic(x) as f32, x.round(), "{x:e}");
                    let wide = f64::from_bits((f64::from(half).to_bits() as i64 + i64::from(ulps)) as u64);
                    assert_eq!(round_f64_magic(wide) as f64, wide.round(), "{wide:e}");
                }
            }
        }
    }

    /// The reference's `decodeTimeStamp` division, for every raw value: the
    /// table form (Arm) and `seconds` (the division itself elsewhere).
    #[test]
    fn tenths_are_the_division_for_every_u16() {
        for raw in 0..=u16::MAX {
            let division = raw as f32 / 10.0;
            assert_eq!(tenths_to_seconds(raw).to_bits(), division.to_bits(), "raw {raw}");
            let seconds = TenthsAfterHour::from_raw(raw).seconds();
            assert_eq!(seconds.map(f32::to_bits), (raw != 0xFFFF).then_some(division.to_bits()), "raw {raw}");
        }
    }

    /// Direction's `trunc(d + ½)`, but at ½ − 2⁻²⁵, is `roundf(d)`: at every
    /// binary32 from ¼ to 2 (below ¼ the sum stays under ¾; from 1 up it
    /// cannot cross an integer) and within three ulps of every half degree.
    #[test]
    fn direction_rounding_is_roundf() {
        let reference = |d: f32| match d.round() as u16 {
            360 => (0, false),
            r if r >= 180 => ((r - 180) as u8, true),
            r => (r as u8, false),
        };
        let low = (0.25f32.to_bits()..=2.0f32.to_bits()).map(f32::from_bits);
        let halves = (0..=720u32).flat_map(|n| {
            let tie = n as f32 * 0.5;
            (-3..=3).map(move |k| f32::from_bits(tie.to_bits().wrapping_add_signed(k)))
        });
        for d in low.chain(halves).filter(|d| Direction::RANGE.contains(d)) {
            let ours = Direction::from_degrees(d).unwrap();
            assert_eq!((ours.raw(), ours.west()), reference(d), "{d}");
        }
        assert_eq!(Direction::from_degrees(f32::from_bits(BELOW_HALF)).unwrap().raw(), 0);
    }

    /// Altitude's `trunc(y + ½)` is `roundf(y)`: at every binary32 in
    /// [−1000, −999] (y below 2, where a sum could cross 1) and within three
    /// ulps of every half step of the range.
    #[test]
    fn altitude_rounding_is_roundf() {
        let reference = |m: f32| ((m + 1000.0) / 0.5).round() as u16;
        let near_minimum = ((-999.0f32).to_bits()..=(-1000.0f32).to_bits()).map(f32::from_bits);
        let halves = (0..=65535u32).flat_map(|n| {
            let tie = (n as f32 + 0.5) * 0.5 - 1000.0;
            (-3..=3).map(move |k| f32::from_bits(tie.to_bits().wrapping_add_signed(k)))
        });
        for m in near_minimum.chain(halves).filter(|m| Altitude::RANGE.contains(m)) {
            assert_eq!(Altitude::from_metres("height", m).unwrap().raw(), reference(m), "{m}");
        }
    }

    /// The reference's `(s − 63.75f) / 0.75f + 0.5f` truncated, for every
    /// binary32 speed the multiplier-1 branch takes: (63.75, 254.25].
    #[test]
    fn speed_multiply_is_the_division_for_every_f32() {
        let (first, last) = (63.75f32.to_bits() + 1, 254.25f32.to_bits());
        for bits in first..=last {
            let speed = f32::from_bits(bits);
            let reference = ((speed - 63.75) / 0.75 + 0.5) as i32;
            let ours = HorizontalSpeed::from_metres_per_second(speed).unwrap();
            assert!(ours.multiplier());
            assert_eq!(i32::from(ours.raw()), reference.clamp(0, 255), "speed {speed}");
        }
    }

    #[test]
    fn widen_is_as_f64() {
        for x in [0.0f32, -0.0, 1.0, -254.5, f32::MIN_POSITIVE, -1e-45, 1.1754942e-38, f32::MAX, f32::INFINITY] {
            assert_eq!(widen(x).to_bits(), (x as f64).to_bits(), "{x:e}");
        }
        assert!(widen(f32::NAN).is_nan());
        for bits in 1..0x80_0000u32 {
            let x = f32::from_bits(bits); // every positive subnormal
            assert_eq!(widen(x).to_bits(), (x as f64).to_bits(), "{x:e}");
        }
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
        fn round_f32_matches_std(x in -4.0e6f32..4.0e6) {
            prop_assert_eq!(round_f32_magic(x) as f32, x.round());
            prop_assert_eq!(round_f32_truncating(x) as f32, x.round());
            if x >= 0.0 {
                prop_assert_eq!(round_nonnegative_f32_magic(x) as f32, x.round());
                prop_assert_eq!(round_nonnegative_f32_truncating(x) as f32, x.round());
            }
        }

        #[test]
        fn round_f32_matches_std_near_halves(n in -100_000i32..100_000, ulps in -3i32..=3) {
            let half = n as f32 + 0.5;
            let x = f32::from_bits((half.to_bits() as i32 + ulps) as u32);
            prop_assert_eq!(round_f32_magic(x) as f32, x.round());
            prop_assert_eq!(round_f32_truncating(x) as f32, x.round());
            if x >= 0.0 {
                prop_assert_eq!(round_nonnegative_f32_magic(x) as f32, x.round());
                prop_assert_eq!(round_nonnegative_f32_truncating(x) as f32, x.round());
            }
        }

        #[test]
        fn round_f64_matches_std(x in -2.1e9f64..2.1e9) {
            prop_assert_eq!(round_f64_magic(x) as f64, x.round());
            prop_assert_eq!(round_f64_from_bits(x) as f64, x.round());
        }

        #[test]
        fn round_f64_matches_std_near_halves(n in -2_000_000_000i64..2_000_000_000, ulps in -3i64..=3) {
            let half = n as f64 + 0.5;
            let x = f64::from_bits((half.to_bits() as i64 + ulps) as u64);
            prop_assert_eq!(round_f64_magic(x) as f64, x.round());
            prop_assert_eq!(round_f64_from_bits(x) as f64, x.round());
        }

        #[test]
        fn widen_matches_as_f64(bits: u32) {
            let x = f32::from_bits(bits);
            prop_assume!(!x.is_nan());
            prop_assert_eq!(widen(x).to_bits(), (x as f64).to_bits());
        }

        /// Each constructor's raw value is the reference encoder's, written
        /// out as its C does it (binary32 `roundf`, binary64 `round`).
        #[test]
        fn constructors_are_the_reference_formulas(any: f32, near in -1100.0f32..3700.0, wide in -180.0f64..=180.0) {
            for x in [any, near] {
            if (-1000.0..=31767.5).contains(&x) {
                let reference = ((x + 1000.0) / 0.5).round().clamp(0.0, 65535.0) as u16;
                prop_assert_eq!(Altitude::from_metres("height", x).unwrap().raw(), reference);
            }
            if (0.0..=360.0).contains(&x) {
                let rounded = match x.round() as u16 { 360 => 0, r => r };
                let reference = if rounded < 180 { (rounded as u8, false) } else { ((rounded - 180) as u8, true) };
                let ours = Direction::from_degrees(x).unwrap();
                prop_assert_eq!((ours.raw(), ours.west()), reference);
            }
            if (0.0..=63.75).contains(&x) {
                let ours = HorizontalSpeed::from_metres_per_second(x).unwrap();
                prop_assert_eq!((ours.raw(), ours.multiplier()), ((x / 0.25 + 0.5) as u8, false));
            }
            if (-62.0..=62.0).contains(&x) {
                let reference = (x / 0.5).round().clamp(-128.0, 127.0) as i8;
                prop_assert_eq!(VerticalSpeed::from_metres_per_second(x).unwrap().raw(), reference);
            }
            if (0.0..=3600.0).contains(&x) {
                let reference = (x * 10.0).round().clamp(0.0, 36000.0) as u16;
                prop_assert_eq!(TenthsAfterHour::from_seconds(x).unwrap().raw(), reference);
            }
            }
            let reference = (wide * 1e7).round() as i64 as i32;
            prop_assert_eq!(Angle::longitude("longitude", wide).unwrap().raw(), reference);
            if (-90.0..=90.0).contains(&wide) {
                prop_assert_eq!(Angle::latitude("latitude", wide).unwrap().raw(), reference);
            }
        }

        /// Every constructor refuses exactly what the reference's checks
        /// refuse, naming NaN and infinities as such.
        #[test]
        fn refusals_match_the_checks(x: f32) {
            let direction = Direction::from_degrees(x);
            prop_assert_eq!(direction.is_ok(), (0.0..=360.0).contains(&x) || x == 361.0);
            if !x.is_finite() {
                prop_assert!(matches!(direction, Err(EncodeError::NotFinite { field: "direction" })), "NaN or infinity");
            } else if let Err(EncodeError::OutOfRange { value, .. }) = direction {
                prop_assert_eq!(value, x as f64);
            }
            prop_assert_eq!(Altitude::from_metres("height", x).is_ok(), (-1000.0..=31767.5).contains(&x));
            prop_assert_eq!(HorizontalSpeed::from_metres_per_second(x).is_ok(), (0.0..=254.25).contains(&x) || x == 255.0);
            prop_assert_eq!(VerticalSpeed::from_metres_per_second(x).is_ok(), (-62.0..=62.0).contains(&x) || x == 63.0);
            prop_assert_eq!(TenthsAfterHour::from_seconds(x).is_ok(), (0.0..=3600.0).contains(&x) || x == 65535.0);
            let latitude = Angle::latitude("latitude", x as f64);
            prop_assert_eq!(latitude.is_ok(), (-90.0..=90.0).contains(&x));
            if !x.is_finite() {
                prop_assert!(matches!(latitude, Err(EncodeError::NotFinite { field: "latitude" })), "NaN or infinity");
            }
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
