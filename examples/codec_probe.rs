//! A probe for instruction counts: each of the codec's physical-value paths
//! (the benches of `benches/codec.rs`) in its own never-inlined function,
//! called 100,000 times. Criterion's times swing on this class of machine;
//! instruction counts do not:
//!
//! ```text
//! cargo build --release --example codec_probe
//! valgrind --tool=callgrind --callgrind-out-file=probe.out target/release/examples/codec_probe
//! callgrind_annotate --inclusive=yes probe.out | grep '=> .*codec_probe::'
//! ```
//!
//! Each line's count divided by 100,000 is the instructions of one call.

use std::hint::black_box;

use ridx::wire::Bytes;
use ridx::{
    Altitude, Angle, DecodeError, Direction, EncodeError, HorizontalSpeed, Location, LocationValues, Message, PackMode,
    PackView, Payload, TenthsAfterHour, VerticalSpeed,
};

/// The benches' Location (`benches/codec.rs`, `LOCATION`).
const LOCATION: &str = "12e1a7fe845cddd1eb6ed1b4b6ffffffffffff2c33633e0d00";
const CALLS: usize = 100_000;

fn unhex(s: &str) -> Vec<u8> {
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).expect("hex")).collect()
}

#[inline(never)]
fn encode_from_physical_values(v: &LocationValues) -> Result<Location, EncodeError> {
    Location::from_values(v)
}

#[inline(never)]
fn encode_by_constructors(v: &LocationValues) -> Result<Bytes, EncodeError> {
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

#[inline(never)]
fn decode_to_physical_values(b: &Bytes) -> Result<LocationValues, DecodeError> {
    LocationValues::decode(b)
}

#[inline(never)]
fn decode_lazy(b: &Bytes) -> Result<Location, DecodeError> {
    Location::decode(b)
}

#[inline(never)]
fn message_decode(b: &Bytes) -> Result<Message, DecodeError> {
    Message::decode(b)
}

#[inline(never)]
fn ridx_decode(b: &[u8]) -> Result<Payload, DecodeError> {
    ridx::decode(b)
}

/// `pack9/decode_every_message_and_location_values`.
#[inline(never)]
fn pack9_every_message(bytes: &[u8]) {
    let Ok(pack) = PackView::decode(bytes, PackMode::Lenient) else { return };
    for message in pack.messages() {
        if let Message::Location(location) = &message {
            black_box(&location.values());
        }
        black_box(&message);
    }
}

fn main() {
    let bytes: Bytes = unhex(LOCATION).try_into().expect("25 bytes");
    let values = LocationValues::decode(&bytes).expect("a Location");
    let pack = unhex(concat!(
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
    ));
    for _ in 0..CALLS {
        black_box(&encode_from_physical_values(black_box(&values)));
    }
    for _ in 0..CALLS {
        black_box(&encode_by_constructors(black_box(&values)));
    }
    for _ in 0..CALLS {
        black_box(&decode_to_physical_values(black_box(&bytes)));
    }
    for _ in 0..CALLS {
        black_box(&decode_lazy(black_box(&bytes)));
    }
    for _ in 0..CALLS {
        black_box(&message_decode(black_box(&bytes)));
    }
    for _ in 0..CALLS {
        black_box(&ridx_decode(black_box(&bytes[..])));
    }
    for _ in 0..CALLS {
        pack9_every_message(black_box(&pack));
    }
}
