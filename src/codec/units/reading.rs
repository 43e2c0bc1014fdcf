//! A decoded physical value with its field's "unknown" sentinel.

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
