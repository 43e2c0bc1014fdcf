//! The inputs and the constructor-chain encode that `benches/codec.rs` and
//! `examples/codec_probe.rs` share (one included by path into the other's
//! crate: a bench and an example are separate crates).

use ridx::wire::Bytes;
use ridx::{
    Altitude, Angle, Direction, EncodeError, HorizontalSpeed, Location, LocationValues, TenthsAfterHour, VerticalSpeed,
};

/// A non-trivial Location round-trip vector (`tests/data/reference_dev.jsonl`).
pub const LOCATION: &str = "12e1a7fe845cddd1eb6ed1b4b6ffffffffffff2c33633e0d00";

/// A 9-message pack that the strict (reference) rules accept.
pub const PACK_9: &str = concat!(
    "f21909",
    "22aa541e9253250ee02467000000000000000000000000000032",
    "fb3138455156535a714f672f2646543943466e313939723022",
    "3896f5459eee144031086c688e9ce6c2623fafc46618d57d42",
    "047cf1672affffffff3b1fe455c128b45048ea000000000052",
    "003078416e46416b4972344b4856354b3a34395c3300000012",
    "221200008348dafa10bf1f11687014b1a9301858a5330f0002",
    "1336474a354f484b57784630616e3239515745550000000022",
    "5c9bf30c582df33e88f66d58ac973d386d1d66d1ca92221d02",
    "325b38346b34454433533230482a524a3700000000000000",
);

/// The bytes of a hex string.
pub fn unhex(s: &str) -> Vec<u8> {
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).expect("hex")).collect()
}

/// The work `encodeLocationMessage` does, field by field, as a user writes
/// it: every physical value range-checked and rounded by its unit
/// constructor, then written by its setter.
#[inline(always)]
pub fn encode_by_constructors(v: &LocationValues) -> Result<Bytes, EncodeError> {
    Ok(Location::default()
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
        .with_ts_accuracy(v.ts_accuracy)
        .encode())
}
