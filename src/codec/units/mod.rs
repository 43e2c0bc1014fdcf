//! Physical values and their wire representations.
//!
//! Each newtype holds the raw wire value, so every value a field can carry
//! (even one the standard calls invalid) decodes and re-encodes unchanged,
//! and a built value encodes infallibly. The constructors from physical units
//! check the ranges the reference encoder checks, plus NaN and infinities,
//! and round exactly as the reference does (`spec/README.md`, "Rounding").
//!
//! What lives where: one file per kind of value — `position.rs` (latitude,
//! longitude, altitude), `speed.rs`, `direction.rs`, `time.rs`, `area.rs` —
//! and [`Reading`] (`reading.rs`), a decoded value with its "unknown"
//! sentinel. `rounding.rs` holds `roundf` and the bit-level float tests the
//! constructors share, `refusal.rs` the errors they give; the unit tests are
//! in `tests.rs`.

mod area;
mod direction;
mod position;
mod reading;
mod refusal;
mod rounding;
mod speed;
#[cfg(test)]
mod tests;
mod time;

pub use area::AreaRadius;
pub use direction::Direction;
pub use position::{Altitude, Angle, Latitude, Longitude};
pub use reading::{
    AltitudeReading, DirectionReading, HorizontalSpeedReading, Reading, TimestampReading, VerticalSpeedReading,
};
pub use speed::{HorizontalSpeed, VerticalSpeed};
pub use time::{Since2019, TenthsAfterHour};
